"""PPO training throughput of ``train.py`` with ``SubprocVecEnv`` and the batched environment."""
from __future__ import annotations

import contextlib
import io
import tempfile

import train as train_script  # the repository root is on sys.path (tools/benchmark.py puts it there)


def benchmark_training(configs=((2, "subproc"), (2, "batched"), (16, "batched"), (64, "batched")),
                       total_timesteps: int = 65536, residual=(False, True), seed: int = 0) -> dict:
    """PPO training throughput of ``train.py`` (its default entry: control_dt = 2 s, n_steps 1024 a copy).

    One ``train.train`` run per (n_envs, vec, residual), no evaluations (``eval_freq=0``,
    ``eval_episodes=0``, ``final_episodes=0``): environment steps done per wall second of
    ``model.learn`` (rollouts and PPO updates), each run in a temporary directory.
    """
    rows = []
    for n_envs, vec in configs:
        for res in residual:
            with tempfile.TemporaryDirectory() as out:
                cfg = train_script.TrainConfig(algo="ppo", n_envs=n_envs, vec=vec, residual=res,
                                               total_timesteps=total_timesteps, eval_freq=0, eval_episodes=0,
                                               final_episodes=0, checkpoint_freq=0, tensorboard=False,
                                               progress_bar=False, seed=seed, out=out)
                with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
                    c = train_script.train(cfg)
            rows.append({"n_envs": n_envs, "vec": vec, "residual": res, "steps": c["timesteps_done"],
                         "learn_s": c["learn_wall_time_s"], "steps_per_s": c["steps_per_s"]})
    return {"algo": "ppo", "control_dt": 2.0, "rows": rows}


def section_training(results, quick):
    """PPO training throughput (train.py's default entry) with SubprocVecEnv and the batched env."""
    if quick:
        results["training"] = benchmark_training(configs=((2, "subproc"), (64, "batched")), total_timesteps=16384,
                                                 residual=(False,))
    else:
        results["training"] = benchmark_training()
