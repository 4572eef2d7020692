"""The batched environment against the single one and ``SubprocVecEnv`` (steps per second)."""
from __future__ import annotations

import time

import numba
import numpy as np
from stable_baselines3.common.vec_env import SubprocVecEnv

import tether_env
from tether_env.env import TetherLibrationEnv

from .common import REPEATS


def benchmark_vector(sizes=(1, 8, 64, 256), subproc_sizes=(2, 8), steps_per_copy: int = 200, settle_steps: int = 300,
                     single_episodes: int = 16, control_dt: float = 1.0, seed: int = 0, repeats: int = REPEATS) -> dict:
    """Environment steps per second: the batched env at each size (all threads and one) and
    ``SubprocVecEnv`` of single envs, each against the single env, with uniform random actions.

    Like for like: every copy, batched or single, starts from a reset, takes ``settle_steps``
    untimed random steps (under random actions Newton takes 3.9 iterations a step over the first
    10 steps after a reset and 8 from about the 100th on, once the tether is slack and
    snapping), then ``steps_per_copy`` timed ones; the single
    environment does this for ``single_episodes`` episodes a round. The machine is shared and its
    speed drifts over seconds, so each row times its candidates and the single environment in
    turn, ``repeats`` rounds, keeps each one's best round and states its ratios against the single
    environment timed beside it.
    """
    rng = np.random.default_rng(seed)
    kw = {"control_dt": control_dt}
    env = TetherLibrationEnv(**kw)
    steps = settle_steps + steps_per_copy

    def single_round(r):
        actions = rng.uniform(-1, 1, (single_episodes, steps, 4)).astype(np.float32)
        wall = 0.0
        for e in range(single_episodes):
            env.reset(seed=seed + 1000 * r + e)
            for k in range(steps):
                if k == settle_steps:
                    t0 = time.perf_counter()
                _, _, te, tr, _ = env.step(actions[e, k])
                if te or tr:
                    env.reset()
            wall += time.perf_counter() - t0
        return single_episodes * steps_per_copy / wall

    def vec_round(venv, n, n_timed=steps_per_copy):
        def run(r):
            actions = rng.uniform(-1, 1, (settle_steps + n_timed, n, 4)).astype(np.float32)
            venv.seed(seed + 1000 * r)
            venv.reset()
            for a in actions[:settle_steps]:
                venv.step(a)
            t0 = time.perf_counter()
            for a in actions[settle_steps:]:
                venv.step(a)
            return n * n_timed / (time.perf_counter() - t0)
        return run

    def timed(candidates):
        """``{name: steps/s}``, the best of ``repeats`` rounds, the candidates in turn each round."""
        best = {name: 0.0 for name in candidates}
        for r in range(repeats):
            for name, run in candidates.items():
                best[name] = max(best[name], run(r))
        return best

    single_round(repeats)  # warm (cache load), on seeds the rounds do not use
    out = {"control_dt": control_dt, "threads": numba.get_num_threads(), "steps_per_copy": steps_per_copy,
           "settle_steps": settle_steps}
    rows = {}
    for n in sizes:
        venv = tether_env.make_sb3_vec(n, **kw)
        run = vec_round(venv, n)
        venv.reset()
        venv.step(np.zeros((n, 4), dtype=np.float32))  # warm (cache load, parallel pool start)
        r = timed({"single": single_round, "batched": run})
        threads = numba.get_num_threads()
        numba.set_num_threads(1)
        try:
            r1 = timed({"single": single_round, "batched_1_thread": run})
        finally:
            numba.set_num_threads(threads)
        venv.close()
        rows[n] = {"n_envs": n, "single": r["single"], "batched": r["batched"],
                   "single_1_thread": r1["single"], "batched_1_thread": r1["batched_1_thread"]}
    for n in subproc_sizes:
        venv = SubprocVecEnv([lambda: TetherLibrationEnv(**kw) for _ in range(n)])
        r = timed({"single": single_round, "subproc": vec_round(venv, n, max(10, steps_per_copy // 4))})
        venv.close()
        row = rows.setdefault(n, {"n_envs": n})
        row["subproc"] = r["subproc"]
        row["single_subproc"] = r["single"]
    out["rows"] = [rows[k] for k in sorted(rows)]
    out["single"] = max(max(v for k, v in row.items() if k.startswith("single")) for row in out["rows"])
    return out


def section_vector(results, quick):
    """Batched environment against the single one and SubprocVecEnv."""
    if quick:
        results["vector"] = benchmark_vector(sizes=(1, 8, 64), steps_per_copy=50, settle_steps=50, single_episodes=4)
    else:
        results["vector"] = benchmark_vector()
