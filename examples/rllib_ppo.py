"""RLlib's PPO (new API stack) on TetherLibration-v0, with batched env runners.

    python examples/rllib_ppo.py                                   # 3 iterations on a local Ray instance
    python examples/rllib_ppo.py --iterations 100 --env-runners 2 --envs-per-runner 16 --env-kwargs duration=5
    python examples/rllib_ppo.py --address ray://head:10001        # on a running Ray cluster

Each env runner steps ``--envs-per-runner`` copies of the environment in one compiled call: RLlib
builds its vector env with ``gym.make_vec("tether_env:TetherLibration-v0", num_envs=N,
vectorization_mode="vector_entry_point", **env_config)``, which is the batched
:class:`tether_env.env.vector.TetherLibrationVectorEnv` (next-step autoreset, as RLlib expects).
After each training iteration the mean return of the episodes that ended in it is printed
(``env_runners/episode_return_mean``: the environment's raw reward, a cost, so higher is better);
at the end the trained policy (its deterministic action) runs one episode on the training-time
evaluation seed ``tether_env.tasks.seeds.EVALUATION.first`` and that episode's return is printed.

Needs ``pip install -e ".[ray]"``. The default environment is short (``duration`` 0.5 rad of
orbit at 2 s control steps, about 220 steps per episode) so that the example finishes in a
minute or two; pass ``--env-kwargs`` for the real task (e.g. ``duration=20``).
"""
from __future__ import annotations

import argparse
import json
import logging
import math
import os
import sys
import time

import gymnasium as gym
import numpy as np
import torch

import tether_env
from tether_env.env import parse_env_kwargs, prebuild_cache
from tether_env.parallel import _check_reachable
from tether_env.tasks import seeds

ENV_ID = f"tether_env:{tether_env.ENV_ID}"  # the module prefix makes every env runner import tether_env
DEFAULT_ENV_CONFIG = {"control_dt": 2.0, "duration": 0.5}


def build_config(env_config: dict, env_runners: int = 1, envs_per_runner: int = 4, train_batch: int = 2000,
                 minibatch: int = 250, epochs: int = 5, lr: float = 3e-4, gamma: float = 0.99,
                 seed: int = seeds.TRAINING.first):
    """The ``PPOConfig``: ``env_runners`` remote runners of ``envs_per_runner`` batched copies each.

    ``train_batch`` environment steps per iteration (over all runners), SGD in ``minibatch``-step
    minibatches for ``epochs`` passes, Adam step size ``lr``, discount ``gamma``.
    """
    from ray.rllib.algorithms.ppo import PPOConfig  # optional: the 'ray' extra

    return (
        PPOConfig()
        .environment(ENV_ID, env_config=dict(env_config))
        .env_runners(num_env_runners=env_runners, num_envs_per_env_runner=envs_per_runner,
                     gym_env_vectorize_mode="vector_entry_point", num_cpus_per_env_runner=1)
        .learners(num_learners=0)  # the learner in this process
        .training(train_batch_size_per_learner=train_batch, minibatch_size=minibatch, num_epochs=epochs, lr=lr,
                  gamma=gamma)
        .debugging(seed=seed, log_level="ERROR")
        .api_stack(enable_rl_module_and_learner=True, enable_env_runner_and_connector_v2=True)
    )


def _vector_env(runner) -> str:
    """What an env runner steps: the class of its vector env and the number of copies."""
    env = runner.env.unwrapped if hasattr(runner.env, "unwrapped") else runner.env
    return f"{type(env).__name__} x {runner.num_envs}"


def evaluate(module, env_config: dict, seed: int) -> tuple[float, int, bool]:
    """One episode of ``module``'s deterministic action on ``seed``: (return, steps, terminated early)."""
    from ray.rllib.core.columns import Columns  # optional: the 'ray' extra

    env = gym.make(ENV_ID, **env_config)
    dist_cls = module.get_inference_action_dist_cls()
    obs, _ = env.reset(seed=seed)
    total, steps, terminated, truncated = 0.0, 0, False, False
    while not (terminated or truncated):
        with torch.no_grad():
            out = module.forward_inference({Columns.OBS: torch.as_tensor(obs[None], dtype=torch.float32)})
        action = dist_cls.from_logits(out[Columns.ACTION_DIST_INPUTS]).to_deterministic().sample()[0].numpy()
        action = np.clip(action, env.action_space.low, env.action_space.high)
        obs, reward, terminated, truncated, _ = env.step(action)
        total += float(reward)
        steps += 1
    env.close()
    return total, steps, bool(terminated)


def _connect(address: str | None, num_cpus: int | None):
    import ray  # optional: the 'ray' extra

    if ray.is_initialized():
        return ray
    os.environ.setdefault("RAY_BACKEND_LOG_LEVEL", "fatal")  # Ray's C++ core: no notes on the console
    kwargs = {"include_dashboard": False, "log_to_driver": False, "logging_level": logging.ERROR}
    if address is None:
        kwargs["num_cpus"] = num_cpus or os.cpu_count() or 1
    else:
        kwargs["address"] = address
    ray.init(**kwargs)
    return ray


def main(argv=None) -> dict:
    """Train, print each iteration's episode return and the final evaluation; returns them."""
    p = argparse.ArgumentParser(prog="python examples/rllib_ppo.py", description=__doc__.split("\n\n")[0])
    p.add_argument("--iterations", type=int, default=3, help="training iterations (default 3)")
    p.add_argument("--env-runners", type=int, default=1, help="remote env runners, one CPU each (default 1)")
    p.add_argument("--envs-per-runner", type=int, default=4,
                   help="batched environment copies per env runner (default 4)")
    p.add_argument("--train-batch", type=int, default=2000, help="environment steps per iteration (default 2000)")
    p.add_argument("--minibatch", type=int, default=250, help="SGD minibatch, steps (default 250)")
    p.add_argument("--epochs", type=int, default=5, help="SGD passes over each batch (default 5)")
    p.add_argument("--lr", type=float, default=3e-4, help="learning rate (default 3e-4)")
    p.add_argument("--env-kwargs", nargs="*", default=[], metavar="JSON|KEY=VALUE",
                   help=f"env kwargs over the example's {json.dumps(DEFAULT_ENV_CONFIG)}")
    p.add_argument("--seed", type=int, default=seeds.TRAINING.first,
                   help=f"RLlib seed (default {seeds.TRAINING.first})")
    p.add_argument("--address", default=None,
                   help="Ray cluster to use (auto, host:port or ray://host:10001); default: a local Ray instance")
    p.add_argument("--num-cpus", type=int, default=None, help="CPUs of the local Ray instance (default: all)")
    p.add_argument("--no-eval", action="store_true", help="skip the final evaluation episode")
    args = p.parse_args(argv)
    for opt, v in (("--iterations", args.iterations), ("--envs-per-runner", args.envs_per_runner),
                   ("--train-batch", args.train_batch), ("--minibatch", args.minibatch), ("--epochs", args.epochs)):
        if v < 1:
            p.error(f"{opt} must be >= 1, got {v}")
    if args.env_runners < 0:
        p.error(f"--env-runners must be >= 0, got {args.env_runners}")
    if args.minibatch > args.train_batch:
        p.error(f"--minibatch ({args.minibatch}) must not exceed --train-batch ({args.train_batch})")
    if args.address is not None:  # before Ray starts: an unreachable cluster fails in seconds
        try:
            _check_reachable(args.address)
        except (ConnectionError, ValueError) as e:
            p.error(f"--address {args.address}: {e}")
    try:
        import ray.rllib  # noqa: F401
    except ImportError as e:
        p.error(f"needs RLlib ({e}): pip install -e \".[ray]\"")
    try:
        env_config = {**DEFAULT_ENV_CONFIG, **parse_env_kwargs(args.env_kwargs)}
    except ValueError as e:
        p.error(f"--env-kwargs: {e}")
    try:  # a bad kwarg fails here, with the environment's message, not inside an env runner
        gym.make(ENV_ID, **env_config).close()
    except (TypeError, ValueError) as e:
        p.error(f"--env-kwargs: {e}")
    prebuild_cache()  # env runners started together then read the numba cache instead of compiling
    try:
        _connect(args.address, args.num_cpus)
    except Exception as e:  # noqa: BLE001 - Ray raises several types for a cluster it cannot join
        where = "a local Ray instance" if args.address is None else f"the Ray cluster at --address {args.address}"
        p.error(f"cannot start or reach {where}: {type(e).__name__}: {e}")

    logging.getLogger("ray.rllib").setLevel(logging.ERROR)  # e.g. the note that the new API stack is the default
    config = build_config(env_config, args.env_runners, args.envs_per_runner, args.train_batch, args.minibatch,
                          args.epochs, args.lr, seed=args.seed)
    algo = config.build_algo()
    returns = []
    t0 = time.time()
    try:
        envs = algo.env_runner_group.foreach_env_runner(_vector_env, local_env_runner=args.env_runners == 0)
        print(f"env runners: {', '.join(envs)}; env config {json.dumps(env_config)}", flush=True)
        for i in range(args.iterations):
            result = algo.train()
            runners = result.get("env_runners", {})
            ret = runners.get("episode_return_mean", math.nan)
            returns.append(float(ret) if ret is not None else math.nan)
            print(f"iteration {i + 1}/{args.iterations}: episode return mean {returns[-1]:.5g} "
                  f"({runners.get('num_episodes', 0)} episodes ended, "
                  f"{int(runners.get('num_env_steps_sampled_lifetime', 0))} env steps, {time.time() - t0:.0f} s)",
                  flush=True)
        out = {"iteration_returns": returns, "env_config": env_config, "wall_s": time.time() - t0}
        if not args.no_eval:
            ret, steps, failed = evaluate(algo.get_module(), env_config, seeds.EVALUATION.first)
            print(f"evaluation (deterministic, seed {seeds.EVALUATION.first}): episode return {ret:.5g} over {steps} steps"
                  f"{' (terminated early)' if failed else ''}", flush=True)
            out.update({"eval_return": ret, "eval_steps": steps, "eval_terminated": failed})
    finally:
        algo.stop()
    return out


if __name__ == "__main__":
    main()
    sys.exit(0)
