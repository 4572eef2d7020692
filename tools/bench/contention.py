"""The batched environment against the single one with CPU-bound neighbours on the machine.

Three trainings side by side, or Ray workers, share the cores with the batch: its parallel kernel
then waits for its slowest thread. This section starts 0, 1 and 2 neighbour processes that spin on
the CPU (plain Python loops, for the whole measurement) and times the single environment and the
batched one (:func:`tether_env.make_sb3_vec`, 64 copies) in turn beside them.
"""
from __future__ import annotations

import subprocess
import sys
import time

import numpy as np

import tether_env
from tether_env.env import TetherLibrationEnv

from .common import REPEATS

_NEIGHBOUR = "while True:\n    pass\n"  # a CPU-bound neighbour: one core's worth of load while it runs


def _neighbours(k: int) -> list:
    return [subprocess.Popen([sys.executable, "-c", _NEIGHBOUR]) for _ in range(k)]


def _stop(procs) -> None:
    for p in procs:  # only the processes started here, by their handle
        p.kill()
        p.wait()


def benchmark_contention(n_envs: int = 64, neighbours=(0, 1, 2), steps: int = 100, settle_steps: int = 100,
                         single_steps: int = 2000, control_dt: float = 1.0, seed: int = 0,
                         repeats: int = REPEATS) -> dict:
    """Steps per second of the single environment and of ``n_envs`` batched copies with ``k`` CPU-bound
    neighbour processes, for each ``k`` of ``neighbours``: each the best of ``repeats`` rounds, the two
    timed in turn in every round (uniform random actions, after ``settle_steps`` untimed steps)."""
    rng = np.random.default_rng(seed)
    kw = {"control_dt": control_dt}
    env = TetherLibrationEnv(**kw)
    venv = tether_env.make_sb3_vec(n_envs, **kw)

    def single():
        env.reset(seed=seed)
        actions = rng.uniform(-1, 1, (settle_steps + single_steps, 4)).astype(np.float32)
        wall = 0.0
        for k, a in enumerate(actions):
            t0 = time.perf_counter()
            _, _, te, tr, _ = env.step(a)
            if k >= settle_steps:
                wall += time.perf_counter() - t0
            if te or tr:
                env.reset()
        return single_steps / wall

    def batched():
        venv.seed(seed)
        venv.reset()
        actions = rng.uniform(-1, 1, (settle_steps + steps, n_envs, 4)).astype(np.float32)
        for a in actions[:settle_steps]:
            venv.step(a)
        t0 = time.perf_counter()
        for a in actions[settle_steps:]:
            venv.step(a)
        return n_envs * steps / (time.perf_counter() - t0)

    single()  # warm: cache loads, the parallel pool starts
    batched()
    rows = []
    for k in neighbours:
        procs = _neighbours(k)
        try:
            time.sleep(0.5)  # the neighbours running
            best = {"single": 0.0, "batched": 0.0}
            for _ in range(repeats):
                best["single"] = max(best["single"], single())
                best["batched"] = max(best["batched"], batched())
        finally:
            _stop(procs)
        rows.append({"neighbours": k, **best, "ratio": best["batched"] / best["single"],
                     "parallel_chosen": bool(venv._batch.threads.parallel)})
    venv.close()
    return {"n_envs": n_envs, "control_dt": control_dt, "steps": steps, "settle_steps": settle_steps, "rows": rows}


def section_contention(results, quick):
    """The batched environment (64 copies) against the single one with 0, 1 and 2 CPU-bound neighbours."""
    if quick:
        results["contention"] = benchmark_contention(steps=30, settle_steps=30, single_steps=500, repeats=2)
    else:
        results["contention"] = benchmark_contention()
