"""A trained agent as a policy of the benchmark's protocol: the environment's observation in, its action out.

Training puts things around a model: a residual base law whose action the agent corrects
(:class:`agents.residual.ResidualWrapper`), a subset of the observation
(:class:`agents.envs.ObservationEntries`), the remaining time (:class:`agents.envs.TimeFeature`)
and the frozen observation statistics (``VecNormalize``). :class:`AgentPolicy` does the same on the
policy's side, in the same order and with the same arithmetic, so that the harness
(:mod:`tether_env.benchmark`) runs an agent on the plain environment and gets the actions the
wrapped environment would have given it.

``functools.partial(agent_policy, path)`` is the picklable factory of a saved agent.
"""
from __future__ import annotations

import functools

import numpy as np
import torch as th
from gymnasium import spaces

from tether_env.env import EnvConfig

from .envs import observation_indices
from .io import LoadedAgent, load_agent
from .residual import _channels, _check_compose, compose_action, make_reference

_LOADED: dict[str, LoadedAgent] = {}  # agents already loaded in this process, by path


def is_recurrent(model) -> bool:
    """Whether ``model``'s policy keeps a hidden state between steps (sb3-contrib's ``RecurrentPPO``)."""
    return hasattr(model.policy, "lstm_actor")


def model_predictor(model):
    """``predict(obs_batch) -> actions`` doing what ``model.predict(obs, deterministic=True)`` does
    (SB3's ``BasePolicy.predict``), with the policy put in evaluation mode once instead of every step."""
    policy = model.policy
    policy.set_training_mode(False)
    space = policy.action_space

    def predict(obs):
        obs_tensor, _ = policy.obs_to_tensor(obs)
        with th.no_grad():
            actions = policy._predict(obs_tensor, deterministic=True)
        actions = actions.cpu().numpy().reshape((-1, *space.shape))
        if isinstance(space, spaces.Box):
            actions = policy.unscale_action(actions) if policy.squash_output else np.clip(actions, space.low,
                                                                                          space.high)
        return actions

    return predict


class AgentPolicy:
    """A loaded agent acting on ``TetherLibration-v0`` observations of the configuration ``config``.

    ``predict`` is stateful within an episode (the time feature's step count, a stateful base law, a recurrent
    policy's LSTM state): an ``episode_start`` that is set starts a new episode.
    """

    def __init__(self, agent: LoadedAgent, config: EnvConfig):
        cfg = agent.config
        self.agent = agent
        self.recurrent = is_recurrent(agent.model)
        self.predict_batch = None if self.recurrent else model_predictor(agent.model)
        self._hidden = None  # a recurrent policy's LSTM state within the episode
        self.normalization = agent.normalization
        self.entries = observation_indices(cfg["observation_entries"]) if cfg.get("observation_entries") else None
        self.max_steps = config.max_steps if cfg.get("time_feature") else None
        residual = agent.residual
        self.residual = None
        if residual:
            options = dict(residual)
            base = make_reference(config, wave_absorbing=options.get("wave_absorbing", True),
                                  base=options.get("base", "reference"), **(options.get("reference_kwargs") or {}))
            action_space = config.action_space
            names = tuple(config.action_names)
            compose = _check_compose(options.get("compose", "action"), base, options.get("channels"))
            self.residual = {"base": base, "scale": float(options.get("scale", 0.3)), "compose": compose,
                             "channels": _channels(names, options.get("channels")),
                             "include_reference": bool(options.get("include_reference", False)),
                             "low": action_space.low.astype(np.float64),
                             "high": action_space.high.astype(np.float64)}
        self._steps = 0
        self._base_state = None
        self._first = True

    def _reference(self, obs):
        r = self.residual
        act, self._base_state = r["base"].predict(obs, state=self._base_state, episode_start=np.array([self._first]),
                                                  deterministic=True)
        return np.clip(np.asarray(act, dtype=np.float64).reshape(r["low"].shape), r["low"], r["high"])

    def _observe(self, obs, ref):
        """The observation the model saw in training: augmented, selected, timed, normalised (in that order)."""
        if ref is not None and self.residual["include_reference"]:
            obs = np.concatenate([obs, ref.astype(obs.dtype)])
        if self.entries is not None:
            obs = np.asarray(obs)[self.entries]
        if self.max_steps is not None:
            remaining = max(0.0, 1.0 - self._steps / self.max_steps)
            obs = np.append(obs, remaining).astype(np.float32)
        batch = obs[None]
        return self.normalization.normalize_obs(batch) if self.normalization is not None else batch

    def _applied(self, obs, ref, a):
        r = self.residual
        a = np.asarray(a, dtype=np.float64).reshape(-1)
        if r["compose"] == "law":
            adj = r["scale"] * np.clip(a, -1.0, 1.0)
            return np.clip(r["base"].adjusted_action(obs, adj), r["low"], r["high"]).astype(np.float64)
        return compose_action(ref, a, r["channels"], r["scale"], r["low"], r["high"])

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        if episode_start is not None and bool(np.any(episode_start)):
            self._steps, self._base_state, self._first = 0, None, True
        obs = np.asarray(observation)
        ref = self._reference(obs) if self.residual is not None else None
        start = self._first
        self._first = False
        if self.recurrent:  # the LSTM state is carried from step to step and cleared at an episode's start
            batch, self._hidden = self.agent.model.predict(self._observe(obs, ref), state=None if start else self._hidden,
                                                           episode_start=np.array([start]), deterministic=True)
            action = batch[0]
        else:
            action = self.predict_batch(self._observe(obs, ref))[0]
        if self.residual is not None:
            action = self._applied(obs, ref, action)
        self._steps += 1
        return np.asarray(action).astype(np.float32), state


def _one_torch_thread():
    """One torch thread per worker: the workers already use every core (and a small MLP gains nothing)."""
    th.set_num_threads(1)


def agent_policy(path: str, config: EnvConfig) -> AgentPolicy:
    """The saved agent at ``path`` (loaded once per process) acting in the configuration ``config``."""
    agent = _LOADED.get(path)
    if agent is None:
        _one_torch_thread()
        agent = _LOADED[path] = load_agent(path)
    return AgentPolicy(agent, config)


def agent_factory(path: str):
    """The picklable factory ``factory(config) -> AgentPolicy`` of the saved agent at ``path``."""
    return functools.partial(agent_policy, path)
