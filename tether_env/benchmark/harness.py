"""Seeded episodes of a policy, and running many of them on every core (or Ray).

:class:`EpisodeJob` is the unit of work: one policy (its factory), one environment configuration
(``gym.make`` kwargs), one reset seed. :func:`run_episode` runs it on the plain environment and
returns the episode's metrics (:func:`tether_env.tasks.episode_metrics`, plus ``return``,
``steps``, ``failed``, ``termination_reason``, ``seed`` and, when asked, the time histories).
:func:`run_jobs` runs a list of jobs -- any picklable objects with a ``run()`` method, so that
other layers can add their own (the optimal-control bounds do) to the same worker pool.
"""
from __future__ import annotations

import warnings
from dataclasses import dataclass, field
from typing import Any, Sequence

import gymnasium as gym
import numpy as np

from ..env import ENV_ID, prebuild_cache
from ..parallel import run_cases
from ..tasks import added_tasks, ensure_registered, episode_metrics
from .policies import build_policy

RECORDED = ("time_s", "theta", "phi", "current", "control_current", "length", "tension")  # per-step scalars
RECORDED_VECTORS = ("deflection", "offset", "impulse")  # per-step arrays


@dataclass(frozen=True)
class EpisodeJob:
    """One seeded episode of one policy (picklable: the unit of work a backend runs).

    Attributes:
        policy: the row name the episode counts for.
        factory: ``factory(config) -> policy`` (or ``"module:attribute"``): see
            :mod:`tether_env.benchmark.policies`.
        env_kwargs: the environment's ``gym.make`` kwargs.
        seed: the reset seed.
        keep_history: return the per-step time histories too (``"history"``).
        tasks: the tasks this process added to the registry (``register_task``), for a worker
            process to add too (filled in when the job is made).
    """

    policy: str
    factory: Any
    env_kwargs: dict = field(default_factory=dict)
    seed: int = 0
    keep_history: bool = False
    tasks: tuple = field(default_factory=added_tasks)

    def run(self) -> dict:
        return run_episode(self)


def record(info: dict, history: dict) -> None:
    """Append one ``info`` to the per-step histories (lists, keyed as the info)."""
    for k in RECORDED:
        if k in info:
            history.setdefault(k, []).append(float(info[k]))
    for k in RECORDED_VECTORS:
        if k in info:
            history.setdefault(k, []).append(np.asarray(info[k], dtype=float).copy())


def run_episode(job: EpisodeJob) -> dict:
    """The metrics of one :class:`EpisodeJob`, run in this process (see the module docstring).

    The policy sees the environment's observation and its actions go to the environment as they
    are: a policy that needs more (observation statistics, a residual base law, a time feature)
    carries it inside its ``predict``. ``episode_start`` is true at the first step only.
    """
    ensure_registered(job.tasks)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        env = gym.make(ENV_ID, **job.env_kwargs)
        try:
            config = env.unwrapped.config
            policy = build_policy(job.factory, config)
            obs, info = env.reset(seed=int(job.seed))
            history: dict[str, list] = {}
            record(info, history)
            total, steps, state, start = 0.0, 0, None, True
            terminated = truncated = False
            while not (terminated or truncated):
                action, state = policy.predict(obs, state=state, episode_start=np.array([start]),
                                               deterministic=True)
                start = False
                obs, reward, terminated, truncated, info = env.step(action)
                total += float(reward)
                steps += 1
                record(info, history)
        finally:
            env.close()
    arrays = {k: np.asarray(v, dtype=float) for k, v in history.items()}
    out = episode_metrics(arrays, config.task_spec, bool(terminated))
    out.update({"return": total, "steps": steps, "failed": bool(terminated),
                "termination_reason": info.get("termination_reason") if terminated else None, "seed": int(job.seed)})
    if job.keep_history:
        out["history"] = arrays
    return out


def _run(job):
    return job.run()


def run_jobs(jobs: Sequence[Any], backend: str = "local", workers: int | None = None, address: str | None = None,
             progress: bool = True, desc: str = "episodes") -> list:
    """``[job.run() for job in jobs]`` on local worker processes or Ray tasks
    (:func:`tether_env.parallel.run_cases`; the numba cache is built first)."""
    return run_cases(_run, jobs, backend=backend, workers=workers, address=address, progress=progress, desc=desc,
                     prepare=prebuild_cache)
