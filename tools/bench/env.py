"""Environment steps per second, and the share of the wall time outside the compiled step."""
from __future__ import annotations

import time

import gymnasium as gym
import numpy as np

from tether_env import ENV_ID
from tether_env.core import entry_point
from tether_env.core.integrate import advance
from tether_env.env import TetherLibrationEnv
from tether_env.tasks import task

from .common import REPEATS


def _runner(actions, seed):
    """``run(env, record=None) -> wall s``: the pre-drawn ``actions`` from a seeded reset, resetting at
    episode ends; ``record`` receives each step's applied controls (what the integrator got: with the
    wave-absorbing law the attachment velocity is the law's, not the action's) and whether the episode
    ended."""
    def run(e, record=None):
        e.reset(seed=seed)
        t0 = time.perf_counter()
        for k in range(len(actions)):
            _, _, term, trunc, _ = e.step(actions[k])
            if record is not None:
                record.append((e.unwrapped._buf.applied.copy(), term or trunc))
            if term or trunc:
                e.reset()
        return time.perf_counter() - t0
    return run


def _compiled_step_timer(env, actions, record, seed):
    """The same steps as bare calls of the simulator's compiled environment step (the environment's
    own kernel configuration and buffers), from the same states: ``timer() -> s`` inside the calls."""
    as_float64 = actions.astype(np.float64)
    cfg, buf = env._kernel_cfg, env._buf

    def compiled_step():
        total = 0.0
        env.reset(seed=seed)
        for k in range(len(actions)):
            sim = env.sim
            a = as_float64[k]
            t0 = time.perf_counter()
            sim.env_step(cfg, buf, a)
            total += time.perf_counter() - t0
            if record[k][1]:
                env.reset()
        return total
    return compiled_step


def _integrator_timer(env, record, seed):
    """The flexible model's integrator alone, replaying the recorded controls: ``timer() -> s``."""
    cfg = env.config
    sim = env.sim
    # the resolved entry point, as the environment calls its kernel (numba's per-call type dispatch
    # on NamedTuple arguments costs several microseconds)
    advance_kernel = entry_point(advance, sim.state, sim.work, sim.kernel_params, cfg.n_substeps, cfg.time_step,
                                 0.0, 0.0, 0.0, 0.0)

    def integrator():
        total = 0.0
        env.reset(seed=seed)
        for k in range(len(record)):
            s = env.sim
            c = record[k][0]
            c0, c1, c2, c3 = float(c[0]), float(c[1]), float(c[2]), float(c[3])
            t0 = time.perf_counter()
            advance_kernel(s.state, s.work, s.kernel_params, cfg.n_substeps, cfg.time_step, c0, c1, c2, c3)
            total += time.perf_counter() - t0
            if record[k][1]:
                env.reset()
        return total
    return integrator


def benchmark_env(n_steps: int = 10000, control_dt: float = 1.0, seed: int = 0, repeats: int = REPEATS,
                  **kwargs) -> dict:
    """Steps per second of ``TetherLibration-v0`` and the share of wall time outside compiled code.

    ``n_steps`` pre-drawn random actions, resetting at episode ends: through the raw environment
    (the rate), through ``gym.make`` (wrappers included), and the same steps as bare calls of the
    compiled step and (flexible model) of the integrator alone (replaying the recorded controls),
    so that the share of the wall time spent outside each is known. They are timed in turn,
    ``repeats`` rounds, and each keeps its best round: on a shared machine the speed drifts over
    seconds, and timing them side by side keeps their ratios meaningful.
    """
    env = TetherLibrationEnv(control_dt=control_dt, **kwargs)
    made = gym.make(ENV_ID, control_dt=control_dt, **kwargs)
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1.0, 1.0, size=(n_steps, env.action_space.shape[0])).astype(np.float32)
    run = _runner(actions, seed)
    timers = {"env": lambda: run(env), "gym_make": lambda: run(made)}
    record = []
    run(env, record)  # the controls each step applied (same seed and actions: the same every run)
    timers["kernel"] = _compiled_step_timer(env, actions, record, seed)
    if env.config.model == "flexible":
        timers["physics"] = _integrator_timer(env, record, seed)
    for f in timers.values():  # warm-up (cache load / compilation)
        f()
    best = {name: float("inf") for name in timers}
    for _ in range(repeats):
        for name, f in timers.items():
            best[name] = min(best[name], f())
    wall = best["env"]
    out = {"model": env.config.model, "task": env.config.task, "control_dt": control_dt, "n_steps": n_steps,
           "steps_per_s": n_steps / wall, "us_per_step": 1e6 * wall / n_steps,
           "steps_per_s_gym_make": n_steps / best["gym_make"],
           "kernel_us_per_step": 1e6 * best["kernel"] / n_steps,
           "overhead_share": max(0.0, 1.0 - best["kernel"] / wall)}
    if "physics" in best:
        out["physics_us_per_step"] = 1e6 * best["physics"] / n_steps
        out["overhead_share_vs_physics"] = max(0.0, 1.0 - best["physics"] / wall)
    made.close()
    env.close()
    return out


ENV_KEYS = ("steps_per_s", "us_per_step", "kernel_us_per_step", "physics_us_per_step", "overhead_share",
            "overhead_share_vs_physics", "steps_per_s_gym_make")
SPEED_TASK = "stationkeeping"  # the task whose regime the speed goal names: its actuators, at 1 s decisions


def section_env(results, quick):
    """Environment steps per second (default configuration, random actions) and overhead share; the same in the
    stationkeeping task's configuration (current only, wave-absorbing attachment: the reel locked) at 1 s
    decisions."""
    n = 2000 if quick else 10000
    r = benchmark_env(n_steps=n, control_dt=1.0)
    results["env"] = {k: r[k] for k in ENV_KEYS if k in r}
    kwargs = {k: v for k, v in task(SPEED_TASK).env_kwargs().items() if k != "control_dt"}
    r = benchmark_env(n_steps=n, control_dt=1.0, **kwargs)
    results["env"]["task"] = {"name": SPEED_TASK, "env_kwargs": {k: (list(v) if isinstance(v, tuple) else v)
                                                                  for k, v in kwargs.items()},
                              **{k: r[k] for k in ENV_KEYS if k in r}}
