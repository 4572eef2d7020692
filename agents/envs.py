"""Environment construction shared by training, loading and the benchmark.

Workers of ``SubprocVecEnv`` (forkserver/spawn) build their environment with
``gym.make("tether_env:TetherLibration-v0", ...)``: the ``module:`` prefix imports
``tether_env`` (and so registers the id) in the fresh process.
"""
from __future__ import annotations

import functools
import os
from typing import Any

import gymnasium as gym

from .algos import canonical_env_id


class FailurePenalty(gym.Wrapper):
    """Training-time shaping: ``reward -= penalty`` on an early termination (a failure).

    The environment's per-step reward is a cost (negative), so without a penalty ending an
    episode early by a failure *raises* the return: a learner is rewarded for failing. Applied
    outside ``Monitor``, so the recorded returns stay the environment's own.
    """

    def __init__(self, env: gym.Env, penalty: float):
        super().__init__(env)
        self.penalty = float(penalty)

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        if terminated:
            reward = float(reward) - self.penalty
        return obs, reward, terminated, truncated, info


def _build_env(env_id: str, env_kwargs: dict[str, Any], residual: dict[str, Any] | None, seed: int | None,
               monitor_file: str | None, monitor: bool = True, failure_penalty: float = 0.0) -> gym.Env:
    from stable_baselines3.common.monitor import Monitor

    env = gym.make(canonical_env_id(env_id), **(env_kwargs or {}))
    if residual:
        from .residual import ResidualWrapper

        env = ResidualWrapper(env, **residual)
    if monitor:
        env = Monitor(env, filename=monitor_file)
    if failure_penalty:
        env = FailurePenalty(env, failure_penalty)
    if seed is not None:
        env.action_space.seed(seed)
    return env


def env_factory(env_id: str, env_kwargs: dict[str, Any] | None = None, residual: dict[str, Any] | None = None,
                seed: int | None = None, monitor_dir: str | None = None, rank: int = 0, failure_penalty: float = 0.0):
    """A picklable thunk building ``Monitor([ResidualWrapper](gym.make(env_id, **env_kwargs)))``."""
    monitor_file = os.path.join(monitor_dir, f"{rank}") if monitor_dir else None
    return functools.partial(_build_env, env_id, dict(env_kwargs or {}), dict(residual) if residual else None,
                             None if seed is None else seed + rank, monitor_file, True, float(failure_penalty))


def make_vec_env(env_id: str, n_envs: int = 1, env_kwargs: dict[str, Any] | None = None,
                 residual: dict[str, Any] | None = None, seed: int | None = None, monitor_dir: str | None = None,
                 subprocess: bool | None = None, failure_penalty: float = 0.0):
    """``n_envs`` Monitor-wrapped envs in a ``SubprocVecEnv`` (``n_envs > 1``) or ``DummyVecEnv``.

    Env ``i`` gets reset seed ``seed + i`` (applied at its first reset; later episodes continue its RNG).
    """
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    if monitor_dir:
        os.makedirs(monitor_dir, exist_ok=True)
    fns = [env_factory(env_id, env_kwargs, residual, seed, monitor_dir, i, failure_penalty) for i in range(n_envs)]
    use_sub = (n_envs > 1) if subprocess is None else subprocess
    venv = SubprocVecEnv(fns) if use_sub else DummyVecEnv(fns)
    if seed is not None:
        venv.seed(seed)
    return venv
