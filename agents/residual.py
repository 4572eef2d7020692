"""Residual mode: the agent learns a correction added to the reference policy's action.

``action_env = clip(ref_action + scale * agent_action, -1, 1)`` where ``ref_action`` is
``baselines.ReferencePolicy(env, wave_absorbing=True).predict(obs, deterministic=True)`` on the
observation the agent sees. A zero agent action reproduces the reference policy exactly, so
training starts from the reference's score and only has to find improvements.
"""
from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces


def make_reference(env, wave_absorbing: bool = True, **gain_overrides):
    """``baselines.ReferencePolicy(env, wave_absorbing=..., **gain_overrides)``."""
    from baselines.policy import ReferencePolicy

    return ReferencePolicy(env, wave_absorbing=wave_absorbing, **gain_overrides)


class ResidualWrapper(gym.Wrapper):
    """``action_env = clip(ref_action + scale * agent_action, -1, 1)`` around the reference policy.

    Args:
        env: the environment (``TetherLibration-v0``, possibly wrapped).
        scale: factor on the agent's action (the agent's own action space stays ``[-1, 1]``).
        wave_absorbing: reference with the wave-absorbing attachment law.
        include_reference: append the reference action to the observation (the agent sees
            what it corrects); the observation space grows by the action size.
        reference_kwargs: gain overrides passed to ``ReferencePolicy``.
        channels: names of the action channels the agent corrects (``env.unwrapped.config.action_names``,
            e.g. ``["tension", "attach_vy", "attach_vz"]``); the others follow the reference exactly.
            Default: all. The agent's action space has one entry per corrected channel.

    ``info["reference_action"]`` and ``info["applied_action"]`` hold the two actions of the step.
    """

    def __init__(self, env: gym.Env, scale: float = 0.3, wave_absorbing: bool = True,
                 include_reference: bool = False, reference_kwargs: dict | None = None, channels=None):
        super().__init__(env)
        if not np.isfinite(scale) or scale <= 0:
            raise ValueError(f"scale must be > 0, got {scale!r}")
        self.scale = float(scale)
        self.include_reference = bool(include_reference)
        self.reference = make_reference(env, wave_absorbing=wave_absorbing, **(reference_kwargs or {}))
        self._low = env.action_space.low.astype(np.float64)
        self._high = env.action_space.high.astype(np.float64)
        n = env.action_space.shape[0]
        names = tuple(env.unwrapped.config.action_names)
        if channels is None:
            self.channels = np.arange(n)
        else:
            bad = [c for c in channels if c not in names]
            if bad or not channels:
                raise ValueError(f"channels must be a non-empty subset of {names}, got {channels!r}")
            self.channels = np.array([names.index(c) for c in channels])
        self.channel_names = tuple(names[i] for i in self.channels)
        self.action_space = spaces.Box(-1.0, 1.0, (len(self.channels),), dtype=np.float32)
        if self.include_reference:
            ob = env.observation_space
            low = np.concatenate([ob.low, -np.ones(n, dtype=ob.dtype)])
            high = np.concatenate([ob.high, np.ones(n, dtype=ob.dtype)])
            self.observation_space = spaces.Box(low, high, dtype=ob.dtype)
        self._obs = None
        self._ref = np.zeros(n)
        self._ref_state = None
        self._episode_start = True

    def _reference_action(self, obs):
        act, self._ref_state = self.reference.predict(obs, state=self._ref_state,
                                                      episode_start=np.array([self._episode_start]),
                                                      deterministic=True)
        self._episode_start = False
        return np.clip(np.asarray(act, dtype=np.float64).reshape(self._low.shape), self._low, self._high)

    def _augment(self, obs):
        if not self.include_reference:
            return obs
        return np.concatenate([obs, self._ref.astype(obs.dtype)])

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self._obs = obs
        self._ref_state = None
        self._episode_start = True
        self._ref = self._reference_action(obs)
        return self._augment(obs), info

    def step(self, action):
        a = np.clip(np.asarray(action, dtype=np.float64).reshape(self.action_space.shape), -1.0, 1.0)
        applied = self._ref.copy()
        applied[self.channels] += self.scale * a
        applied = np.clip(applied, self._low, self._high)
        obs, reward, terminated, truncated, info = self.env.step(applied.astype(np.float32))
        info["reference_action"] = self._ref
        info["applied_action"] = applied
        self._obs = obs
        if not (terminated or truncated):
            self._ref = self._reference_action(obs)
        return self._augment(obs), reward, terminated, truncated, info
