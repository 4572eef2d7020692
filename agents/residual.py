"""Residual mode: the agent learns a correction added to the reference policy's action (or another base's).

``action_env = clip(ref_action + scale * agent_action, -1, 1)`` where ``ref_action`` is
``baselines.ReferencePolicy(env.unwrapped.config, wave_absorbing=True).predict(obs, deterministic=True)``
on the observation the agent sees. A zero agent action reproduces the reference policy exactly, so
training starts from the reference's score and only has to find improvements.
"""
from __future__ import annotations

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from baselines.controllers import CONTROLLERS, env_config, make_controller
from tether_env.env import EnvConfig

BASES = tuple(CONTROLLERS)  # the policies a residual agent can correct (baselines.controllers)


def make_reference(env, wave_absorbing: bool = True, base: str = "reference", **gain_overrides):
    """The policy a residual agent corrects, for the environment ``env`` (gym env, wrapper or SB3
    VecEnv) or its configuration (:class:`tether_env.EnvConfig`): :func:`baselines.controllers.make_controller`
    of ``base`` on that configuration.
    ``"reference"``: ``baselines.ReferencePolicy(config, wave_absorbing=..., **gain_overrides)``;
    ``"swing_retrieval"``: ``baselines.swing_retrieval.SwingRetrievalPolicy(config, **gain_overrides)``
    (the retrieval task's wave absorption runs inside the env step, so ``wave_absorbing`` does not
    apply to it, nor to ``"receding_horizon"``)."""
    if base not in BASES:
        raise ValueError(f"base must be one of {', '.join(repr(b) for b in BASES)}, got {base!r}")
    options = dict(gain_overrides)
    if base == "reference":
        options["wave_absorbing"] = wave_absorbing
    return make_controller(base, env if isinstance(env, EnvConfig) else env_config(env), **options)


def compose_action(reference, agent, channels, scale, low, high):
    """``clip(reference + scale * clip(agent, -1, 1) on channels, low, high)`` (float64).

    ``reference`` is ``(n,)`` or ``(B, n)``; ``agent`` has one entry per corrected channel.
    """
    a = np.clip(agent, -1.0, 1.0)
    applied = np.array(reference, dtype=np.float64, copy=True)
    applied[..., channels] += scale * a
    return np.clip(applied, low, high)


def _channels(names, channels):
    """Indices of the corrected ``channels`` among the action ``names`` (all when ``None``)."""
    if channels is None:
        return np.arange(len(names))
    bad = [c for c in channels if c not in names]
    if bad or not channels:
        raise ValueError(f"channels must be a non-empty subset of {names}, got {channels!r}")
    return np.array([names.index(c) for c in channels])


class ResidualWrapper(gym.Wrapper):
    """``action_env = clip(ref_action + scale * agent_action, -1, 1)`` around the reference policy.

    Args:
        env: the environment (``TetherLibration-v0``, possibly wrapped).
        scale: factor on the agent's action (the agent's own action space stays ``[-1, 1]``).
        wave_absorbing: reference with the wave-absorbing attachment law.
        base: the policy corrected (:func:`make_reference`): ``"reference"`` or ``"swing_retrieval"``.
        compose: ``"action"`` (the composition above) or ``"law"``: the agent adjusts the base law's
            own terms, ``base.adjusted_action(obs, scale * agent_action)`` (a base with
            ``ADJUSTMENTS``: the swing retrieval law's reel rate and current); ``channels`` then
            does not apply.
        include_reference: append the reference action to the observation (the agent sees
            what it corrects); the observation space grows by the action size.
        reference_kwargs: gain overrides passed to ``ReferencePolicy``.
        channels: names of the action channels the agent corrects (``env.unwrapped.config.action_names``,
            e.g. ``["tension", "attach_vy", "attach_vz"]``); the others follow the reference exactly.
            Default: all. The agent's action space has one entry per corrected channel.

    ``info["reference_action"]`` and ``info["applied_action"]`` hold the two actions of the step.
    """

    def __init__(self, env: gym.Env, scale: float = 0.3, wave_absorbing: bool = True,
                 include_reference: bool = False, reference_kwargs: dict | None = None, channels=None,
                 base: str = "reference", compose: str = "action"):
        super().__init__(env)
        if not np.isfinite(scale) or scale <= 0:
            raise ValueError(f"scale must be > 0, got {scale!r}")
        self.scale = float(scale)
        self.include_reference = bool(include_reference)
        self.reference = make_reference(env, wave_absorbing=wave_absorbing, base=base, **(reference_kwargs or {}))
        self._low = env.action_space.low.astype(np.float64)
        self._high = env.action_space.high.astype(np.float64)
        n = env.action_space.shape[0]
        names = tuple(env.unwrapped.config.action_names)
        self.compose = _check_compose(compose, self.reference, channels)
        self.channels = _channels(names, channels)
        self.channel_names = tuple(names[i] for i in self.channels)
        if self.compose == "law":
            self.channel_names = tuple(self.reference.ADJUSTMENTS)
        self.action_space = spaces.Box(-1.0, 1.0, (len(self.channel_names),), dtype=np.float32)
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
        a = np.asarray(action, dtype=np.float64).reshape(self.action_space.shape)
        if self.compose == "law":
            applied = np.clip(self.reference.adjusted_action(self._obs, self.scale * np.clip(a, -1.0, 1.0)),
                              self._low, self._high).astype(np.float64)
        else:
            applied = compose_action(self._ref, a, self.channels, self.scale, self._low, self._high)
        obs, reward, terminated, truncated, info = self.env.step(applied.astype(np.float32))
        info["reference_action"] = self._ref
        info["applied_action"] = applied
        self._obs = obs
        if not (terminated or truncated):
            self._ref = self._reference_action(obs)
        return self._augment(obs), reward, terminated, truncated, info


def _check_compose(compose, reference, channels):
    if compose not in ("action", "law"):
        raise ValueError(f"compose must be 'action' or 'law', got {compose!r}")
    if compose == "law":
        if not hasattr(reference, "ADJUSTMENTS"):
            raise ValueError(f"compose='law' needs a base law with adjustable terms (the swing retrieval law); "
                             f"{type(reference).__name__} has none")
        if channels is not None:
            raise ValueError("channels do not apply with compose='law' (the agent adjusts the law's own terms)")
    return compose


def vec_residual(venv, scale: float = 0.3, wave_absorbing: bool = True, include_reference: bool = False,
                 reference_kwargs: dict | None = None, channels=None, base: str = "reference",
                 compose: str = "action"):
    """:class:`ResidualWrapper` for a whole Stable-Baselines3 ``VecEnv`` (e.g. ``tether_env.make_sb3_vec``).

    The same composition (:func:`compose_action`) and reference, applied to every copy; with
    SB3's same-step reset the reference of a finished copy is computed on its reset observation.
    """
    from stable_baselines3.common.vec_env import VecEnvWrapper  # on use only: stable_baselines3 imports torch

    class VecResidual(VecEnvWrapper):
        def __init__(self):
            if not np.isfinite(scale) or scale <= 0:
                raise ValueError(f"scale must be > 0, got {scale!r}")
            self.scale = float(scale)
            self.include_reference = bool(include_reference)
            self.reference = make_reference(venv, wave_absorbing=wave_absorbing, base=base,
                                            **(reference_kwargs or {}))
            names = tuple(venv.get_attr("config", [0])[0].action_names)
            self.compose = _check_compose(compose, self.reference, channels)
            self.channels = _channels(names, channels)
            self.channel_names = tuple(names[i] for i in self.channels)
            if self.compose == "law":
                self.channel_names = tuple(self.reference.ADJUSTMENTS)
            self._low = venv.action_space.low.astype(np.float64)
            self._high = venv.action_space.high.astype(np.float64)
            ob = venv.observation_space
            if self.include_reference:
                n = len(names)
                ob = spaces.Box(np.concatenate([ob.low, -np.ones(n, dtype=ob.dtype)]),
                                np.concatenate([ob.high, np.ones(n, dtype=ob.dtype)]), dtype=ob.dtype)
            super().__init__(venv, observation_space=ob,
                             action_space=spaces.Box(-1.0, 1.0, (len(self.channel_names),), dtype=np.float32))
            self._ref = None
            self._obs = None

        def _reference(self, obs):
            act, _ = self.reference.predict(obs, deterministic=True)
            return np.clip(np.asarray(act, dtype=np.float64).reshape(obs.shape[0], -1), self._low, self._high)

        def _augment(self, obs, ref):
            return np.concatenate([obs, ref.astype(obs.dtype)], axis=-1) if self.include_reference else obs

        def reset(self):
            obs = self.venv.reset()
            self._obs = obs
            self._ref = self._reference(obs)
            return self._augment(obs, self._ref)

        def step_async(self, actions):
            a = np.asarray(actions, dtype=np.float64).reshape(self.num_envs, -1)
            if self.compose == "law":
                adj = self.scale * np.clip(a, -1.0, 1.0)
                self._applied = np.clip(np.stack([self.reference.adjusted_action(o, d) for o, d in zip(self._obs, adj)]),
                                        self._low, self._high).astype(np.float64)
            else:
                self._applied = compose_action(self._ref, a, self.channels, self.scale, self._low, self._high)
            self.venv.step_async(self._applied.astype(np.float32))

        def step_wait(self):
            obs, rewards, dones, infos = self.venv.step_wait()
            for i, info in enumerate(infos):
                info["reference_action"] = self._ref[i]
                info["applied_action"] = self._applied[i]
                if "terminal_observation" in info:
                    info["terminal_observation"] = self._augment(info["terminal_observation"][None], self._ref[i:i + 1])[0]
            self._obs = obs
            self._ref = self._reference(obs)
            return self._augment(obs, self._ref), rewards, dones, infos

    return VecResidual()
