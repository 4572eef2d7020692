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


VEC_KINDS = ("auto", "dummy", "subproc", "batched")


def vec_failure_penalty(venv, penalty: float):
    """:class:`FailurePenalty` for a ``VecEnv``: ``reward -= penalty`` where a copy terminated early."""
    from stable_baselines3.common.vec_env import VecEnvWrapper

    class VecFailurePenalty(VecEnvWrapper):
        def reset(self):
            return self.venv.reset()

        def step_wait(self):
            obs, rewards, dones, infos = self.venv.step_wait()
            rewards = rewards.copy()
            for i, info in enumerate(infos):
                if dones[i] and not info.get("TimeLimit.truncated", False):
                    rewards[i] -= penalty
            return obs, rewards, dones, infos

    return VecFailurePenalty(venv)


def make_vec_env(env_id: str, n_envs: int = 1, env_kwargs: dict[str, Any] | None = None,
                 residual: dict[str, Any] | None = None, seed: int | None = None, monitor_dir: str | None = None,
                 subprocess: bool | None = None, failure_penalty: float = 0.0, vec: str = "auto"):
    """``n_envs`` monitored envs as a Stable-Baselines3 ``VecEnv``.

    ``vec``: ``"batched"`` -- one compiled call steps all copies (``tether_env.make_sb3_vec``,
    ``VecMonitor``, the residual and penalty wrappers applied to the batch); ``"subproc"`` --
    ``SubprocVecEnv``; ``"dummy"`` -- ``DummyVecEnv``; ``"auto"`` -- ``SubprocVecEnv`` when
    ``n_envs > 1`` (or as ``subprocess`` says), else ``DummyVecEnv``. Env ``i`` gets reset seed
    ``seed + i`` (applied at its first reset; later episodes continue its RNG).
    """
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv

    if vec not in VEC_KINDS:
        raise ValueError(f"vec must be one of {', '.join(repr(v) for v in VEC_KINDS)}, got {vec!r}")
    if isinstance(n_envs, bool) or not isinstance(n_envs, int) or n_envs < 1:
        raise ValueError(f"n_envs must be an integer >= 1, got {n_envs!r}")
    if monitor_dir:
        os.makedirs(monitor_dir, exist_ok=True)
    if vec == "batched":
        from stable_baselines3.common.vec_env import VecMonitor

        import tether_env

        if canonical_env_id(env_id) != canonical_env_id("TetherLibration-v0"):
            raise ValueError(f"vec='batched' needs env_id 'TetherLibration-v0', got {env_id!r}")
        venv = tether_env.make_sb3_vec(n_envs, **(env_kwargs or {}))
        if residual:
            from .residual import vec_residual

            venv = vec_residual(venv, **residual)
        venv = VecMonitor(venv, filename=os.path.join(monitor_dir, "batched") if monitor_dir else None)
        if failure_penalty:
            venv = vec_failure_penalty(venv, failure_penalty)
        venv.action_space.seed(seed)
    else:
        fns = [env_factory(env_id, env_kwargs, residual, seed, monitor_dir, i, failure_penalty)
               for i in range(n_envs)]
        use_sub = {"subproc": True, "dummy": False}.get(vec, (n_envs > 1) if subprocess is None else subprocess)
        venv = SubprocVecEnv(fns) if use_sub else DummyVecEnv(fns)
    if seed is not None:
        venv.seed(seed)
    return venv
