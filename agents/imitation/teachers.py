"""The feedback teachers' demonstrations: a law of :data:`agents.residual.BASES` run closed loop in the
agent's environment (:func:`record_teacher_demonstrations`), DAgger rounds in which the clone
(:class:`ClonedActor`) flies while the teacher labels (:func:`record_dagger_demonstrations`), and the
receding-horizon teacher's plans, every node a (state, time) -> control row
(:func:`record_plan_demonstrations`, :func:`plan_rows`).
"""
from __future__ import annotations

import copy

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.torch_layers import FlattenExtractor

from tether_env import ENV_ID
from tether_env.env import prebuild_cache
from tether_env.env.spaces import OBS_NAMES
from tether_env.parallel import run_cases

from agents.algos import canonical_env_id
from agents.envs import observation_indices
from agents.residual import _channels, compose_action, make_reference

from .demonstrations import (Demonstrations, _agent_env_kwargs, _check_action_residual, _demonstrations,
                             _record_episode)


def _teacher_one(item):
    seed, teacher, env_id, env_kwargs, residual_kwargs, time_feature, teacher_options = item
    env = gym.make(canonical_env_id(env_id), **env_kwargs)
    try:
        raw = env.unwrapped
        base = make_reference(env, base=(residual_kwargs or {}).get("base", "reference"))
        law = make_reference(env, base=teacher, **teacher_options)
        channels = _channels(list(raw.config.action_names), (residual_kwargs or {}).get("channels"))

        def act(obs, info, k):
            return law.predict(obs, episode_start=np.array([k == 0]), deterministic=True)[0]

        obs, ref, opt, metrics = _record_episode(env, seed, act, base, channels, time_feature)
    finally:
        env.close()
    return obs, ref, opt, {"seed": int(seed), "replay": metrics, "reference": None}


class ClonedActor:
    """The deterministic action of an SB3 ``ActorCriticPolicy`` (``predict(..., deterministic=True)``)
    behind its ``VecNormalize`` observation statistics, as a picklable function of what the agent
    observes (for the worker processes of :func:`record_dagger_demonstrations`).

    Args:
        policy: the actor-critic policy (flat observations, no features extractor of its own).
        normalize: the agent's ``VecNormalize`` or ``None``; its statistics are copied here.
    """

    def __init__(self, policy, normalize=None):
        if not isinstance(policy, ActorCriticPolicy) or not isinstance(policy.pi_features_extractor, FlattenExtractor):
            raise ValueError("ClonedActor takes an actor-critic policy on flat observations (PPO, A2C 'MlpPolicy'), "
                             f"got {type(policy).__name__}")
        self.net = copy.deepcopy(policy.mlp_extractor.policy_net).cpu().eval()
        self.head = copy.deepcopy(policy.action_net).cpu().eval()
        self.low, self.high = policy.action_space.low, policy.action_space.high
        self.stats = None
        if normalize is not None and normalize.norm_obs:
            self.stats = (np.copy(normalize.obs_rms.mean), np.copy(normalize.obs_rms.var), float(normalize.clip_obs),
                          float(normalize.epsilon))

    def __call__(self, observation) -> np.ndarray:
        x = np.asarray(observation)
        if self.stats is not None:  # as VecNormalize.normalize_obs
            mean, var, clip, eps = self.stats
            x = np.clip((x - mean) / np.sqrt(var + eps), -clip, clip)
        with torch.no_grad():
            out = self.head(self.net(torch.as_tensor(np.asarray(x, dtype=np.float32)[None])))[0].numpy()
        return np.clip(out, self.low, self.high)


def _dagger_one(item):
    seed, teacher, actor, env_id, env_kwargs, residual_kwargs, time_feature, teacher_options = item
    torch.set_num_threads(1)
    env = gym.make(canonical_env_id(env_id), **env_kwargs)
    try:
        raw = env.unwrapped
        residual = residual_kwargs is not None
        base = make_reference(env, base=(residual_kwargs or {}).get("base", "reference"))
        law = make_reference(env, base=teacher, **teacher_options)
        channels = _channels(list(raw.config.action_names), (residual_kwargs or {}).get("channels"))
        low, high = env.action_space.low, env.action_space.high
        obs_dim = env.observation_space.shape[0]

        def act(seen, info, k):  # the clone, composed as agents.residual.ResidualWrapper does
            if not residual:
                return actor(seen)
            a_ref = np.clip(np.asarray(base.predict(seen[:obs_dim], deterministic=True)[0], dtype=np.float64), low, high)
            return compose_action(a_ref, actor(seen), channels, float(residual_kwargs["scale"]), low, high)

        def label(obs, info, k):
            return law.predict(obs, episode_start=np.array([k == 0]), deterministic=True)[0]

        obs, ref, opt, metrics = _record_episode(env, seed, act, base, channels, time_feature, label=label)
    finally:
        env.close()
    return obs, ref, opt, {"seed": int(seed), "replay": metrics, "reference": None}


def record_dagger_demonstrations(task_name: str, seeds, teacher: str, actor: ClonedActor,
                                 env_id: str = ENV_ID, env_kwargs: dict | None = None,
                                 residual_kwargs: dict | None = None, time_feature: bool = False,
                                 workers: int | None = None, progress: bool = True,
                                 teacher_options: dict | None = None) -> "Demonstrations":
    """DAgger's data: the clone ``actor`` (composed with the base policy as the residual agent is,
    ``residual_kwargs``; ``None``: the actor's action is the whole action) flies each of ``seeds``
    in ``gym.make(env_id, **env_kwargs)`` while the feedback law ``teacher`` sees the same
    observations; every decision is recorded with the teacher's action as the target
    (:class:`Demonstrations`; ``metrics``: the clone's episodes); ``env_kwargs=None``: the task's
    benchmark configuration; ``teacher_options``: keywords of the teacher's constructor."""
    _check_action_residual(residual_kwargs)
    env_kwargs = _agent_env_kwargs(task_name, env_kwargs)
    res = None if residual_kwargs is None else dict(residual_kwargs)
    items = [(int(s), teacher, actor, env_id, env_kwargs, res, bool(time_feature), dict(teacher_options or {}))
             for s in seeds]
    out = run_cases(_dagger_one, items, prepare=prebuild_cache, workers=workers, progress=progress,
                    desc=f"the clone flying, the {teacher} labelling")
    return _demonstrations(out, env_kwargs)


# The observation entries a node of a receding-horizon plan determines: the rigid state (Table 1:
# angles, rates, length and its rate; the rigid tether's deployed length is its range) at the node,
# and the entries that depend on the time alone (the field and the orbit phase along the orbit,
# the task's target). Not the flexible shape, the tension, the current or the attachment's motion.
PLAN_ENTRIES = ("length", "length_rate", "theta", "phi", "theta_rate", "phi_rate", "field_x", "field_y", "field_z",
                "sin_phase", "cos_phase", "target_length", "range", "range_rate")


class _PlanLog:
    """The receding-horizon law as ``act(obs, info, k)`` (its action), keeping every observation it was
    given and every plan it flew (each converged plan, once)."""

    def __init__(self, law):
        self.law, self.observations, self.plans = law, [], []

    def __call__(self, obs, info, k):
        a = self.law.predict(obs, episode_start=np.array([k == 0]), deterministic=True)[0]
        self.observations.append(np.array(obs, dtype=np.float64))
        if self.law.plan is not None and (not self.plans or self.law.plan is not self.plans[-1]):
            self.plans.append(self.law.plan)
        return a


def plan_rows(plans, observations, config, channels, entries, time_feature: bool):
    """The demonstrations of receding-horizon ``plans`` (:func:`baselines.receding_horizon.retrieval_plan`
    results) flown in an episode whose observations were ``observations`` (one a decision).

    Every node ``j`` of a plan (time ``t_j``, rigid state ``x_j``, control ``u_j`` held to the next
    node) is a row: by the principle of optimality ``u_j`` is the plan's optimal control from
    ``x_j`` at ``t_j``, so the rows are a function of (state, time), as the flown actions (the
    plan fixed at its solution, up to ``replan_steps`` decisions earlier, plus the tracking of
    it) are not. The row's observation is the decision's nearest ``t_j`` with the
    :data:`PLAN_ENTRIES` of the state replaced by ``x_j``'s (in the codec's scales), restricted to
    ``entries``, and the time left ``1 - t_j / (max_steps control_dt)`` with ``time_feature``;
    its target is the action asking for ``u_j`` (current relative to the mission current, the
    tension encoded at the node's length), on ``channels``. Nodes past the episode's last
    decision are left out (the time-only entries are not known there).

    Returns ``(observations (N, d) float32, targets (N, k))``.
    """
    codec = config.codec
    w, lf = codec.tether.orbit_rate, codec.tether.full_length
    scales = codec.observation_scales()
    dt = float(config.control_dt)
    end_s = float(config.max_steps) * dt
    index = np.arange(len(OBS_NAMES)) if entries is None else observation_indices(entries)
    at = {name: OBS_NAMES.index(name) for name in ("length", "length_rate", "theta", "phi", "theta_rate", "phi_rate",
                                                   "range", "range_rate")}
    rows_obs, rows_opt = [], []
    for plan in plans:
        times, states, controls = plan["times"], plan["states"], plan["controls"]
        for j in range(controls.shape[1]):
            k = int(round(float(times[j]) / dt))
            if k >= len(observations):
                break
            theta, theta_rate, phi, phi_rate, lam, lam_rate = (float(v) for v in states[:, j])
            si = {"theta": theta, "theta_rate": theta_rate * w, "phi": phi, "phi_rate": phi_rate * w,
                  "range": lam * lf, "length": lam * lf, "range_rate": lam_rate * lf * w,
                  "length_rate": lam_rate * lf * w}
            x = np.array(observations[k], dtype=np.float64)
            for name, value in si.items():
                x[at[name]] = value / scales[at[name]]
            seen = x[index]
            if time_feature:
                seen = np.append(seen, max(0.0, 1.0 - float(times[j]) / end_s))
            a = codec.action_from_controls(float(controls[0, j]) - float(config.mission_current),
                                           float(controls[1, j]), (0.0, 0.0), lam * lf)
            rows_obs.append(np.asarray(seen, dtype=np.float32))
            rows_opt.append(np.asarray(a, dtype=np.float64)[channels])
    return np.array(rows_obs, dtype=np.float32).reshape(-1, len(index) + int(time_feature)), \
        np.array(rows_opt).reshape(-1, len(channels))


def _plans_one(item):
    seed, actor, env_id, env_kwargs, time_feature, entries, teacher_options = item
    torch.set_num_threads(1)
    env = gym.make(canonical_env_id(env_id), **env_kwargs)
    try:
        raw = env.unwrapped
        base = make_reference(env, base="reference")  # for _record_episode's base column (unused here)
        log = _PlanLog(make_reference(env, base="receding_horizon", **teacher_options))
        channels = _channels(list(raw.config.action_names), None)
        if actor is None:  # the teacher flies
            metrics = _record_episode(env, seed, log, base, channels, time_feature, entries=entries)[3]
        else:  # the clone flies, the teacher plans from its states on its own schedule
            metrics = _record_episode(env, seed, lambda seen, info, k: actor(seen), base, channels, time_feature,
                                      label=log, entries=entries)[3]
        obs, opt = plan_rows(log.plans, log.observations, raw.config, channels, entries, time_feature)
    finally:
        env.close()
    return obs, np.zeros_like(opt), opt, {"seed": int(seed), "replay": metrics, "reference": None,
                                          "plans": len(log.plans)}


def record_plan_demonstrations(task_name: str, seeds, actor: "ClonedActor | None" = None,
                               env_id: str = ENV_ID, env_kwargs: dict | None = None,
                               time_feature: bool = True, entries=PLAN_ENTRIES, workers: int | None = None,
                               progress: bool = True, teacher_options: dict | None = None) -> "Demonstrations":
    """The receding-horizon teacher's plans as demonstrations (:func:`plan_rows`; ``labels: plans``).

    On each of ``seeds`` in ``gym.make(env_id, **env_kwargs)`` (``None``: the task's benchmark
    configuration) the teacher (:class:`baselines.receding_horizon.RecedingHorizonRetrieval`) flies
    the episode, or with ``actor`` (DAgger) the clone flies it, seeing the observation's
    ``entries`` and the time left, while the teacher plans from the clone's states on its own
    schedule. ``reference`` is zero (the agent's action is the whole action); ``metrics``: the
    flown episodes', with the number of plans. ``teacher_options``: keywords of the teacher's
    constructor (:class:`baselines.receding_horizon.RecedingHorizonOptions` fields).
    """
    if not entries or not set(entries) <= set(PLAN_ENTRIES):
        raise ValueError(f"plan demonstrations determine only the observation entries {', '.join(PLAN_ENTRIES)}: "
                         f"observation_entries must be some of them, got {entries!r}")
    env_kwargs = _agent_env_kwargs(task_name, env_kwargs)
    items = [(int(s), actor, env_id, env_kwargs, bool(time_feature), list(entries), dict(teacher_options or {}))
             for s in seeds]
    who = "the receding-horizon teacher" if actor is None else "the clone flying, the receding-horizon planning"
    return _demonstrations(run_cases(_plans_one, items, prepare=prebuild_cache, workers=workers, progress=progress, desc=who), env_kwargs)


def record_teacher_demonstrations(task_name: str, seeds, teacher: str, env_id: str = ENV_ID,
                                  env_kwargs: dict | None = None, residual_kwargs: dict | None = None,
                                  time_feature: bool = False, workers: int | None = None,
                                  progress: bool = True, teacher_options: dict | None = None) -> Demonstrations:
    """Run the feedback law ``teacher`` (a name of :data:`agents.residual.BASES`) closed loop in
    ``gym.make(env_id, **env_kwargs)`` (the agent's environment) on each of ``seeds`` and record
    every decision (:class:`Demonstrations`; ``optimal`` holds the teacher's actions, ``metrics``
    each teacher episode's). Base policy, channels and time feature as in :func:`record_demonstrations`;
    ``env_kwargs=None``: the task's benchmark configuration; ``teacher_options``: keywords of the
    teacher's constructor."""
    _check_action_residual(residual_kwargs)
    env_kwargs = _agent_env_kwargs(task_name, env_kwargs)
    items = [(int(s), teacher, env_id, env_kwargs, dict(residual_kwargs or {}), bool(time_feature),
              dict(teacher_options or {})) for s in seeds]
    out = run_cases(_teacher_one, items, prepare=prebuild_cache, workers=workers, progress=progress, desc=f"running the {teacher} teacher")
    return _demonstrations(out, env_kwargs)
