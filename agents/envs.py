"""Environment construction shared by training, loading and the benchmark.

Workers of ``SubprocVecEnv`` (forkserver/spawn) build their environment with
``gym.make("tether_env:TetherLibration-v0", ...)``: the ``module:`` prefix imports
``tether_env`` (and so registers the id) in the fresh process.
"""
from __future__ import annotations

import dataclasses
import functools
import os
import warnings
from typing import Any

import gymnasium as gym
import numpy as np
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecEnvWrapper, VecMonitor

import tether_env
from tether_env import ENV_ID
from tether_env.env.spaces import ANGLE_SCALE, OBS_NAMES
from tether_env.tasks import SuccessCriterion
from tether_env.tasks import task as get_task

from .algos import canonical_env_id
from .residual import ResidualWrapper, vec_residual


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


def final_angle_cost(criterion, penalty: float, task_name: str | None = None):
    """The training-time final-angle cost of a task whose success criterion (``criterion``, a
    :class:`~tether_env.tasks.SuccessCriterion` with ``final_angle_deg``) bounds the final libration
    angle: ``cost(theta, phi) = penalty * max(0, (a_T - a_lim / 2) / (a_lim / 2))`` with
    ``a_T = max(|theta|, |phi|)`` [rad] at the end and ``a_lim`` the criterion's limit.

    Zero up to half the limit (where the criterion with half the limit,
    :meth:`~tether_env.tasks.SuccessCriterion.final_broken`, still holds), ``penalty`` at the limit
    (the cost of a failure, as :class:`FailurePenalty`'s), linear beyond: the learner aims inside
    the criterion with a margin instead of at its edge. Shared by :class:`FinalAnglePenalty` and
    :func:`vec_final_angle_penalty`; ``task_name`` names the task in the error for a criterion without
    ``final_angle_deg``.
    """
    limit = getattr(criterion, "final_angle_deg", None)
    if limit is None:
        raise ValueError("final_angle_penalty needs a task whose success criterion has final_angle_deg "
                         f"(task {task_name!r} has none)")
    half_limit = 0.5 * float(np.radians(limit))
    margin = dataclasses.replace(criterion, final_angle_deg=0.5 * float(limit))  # the rule at half the limit

    def cost(theta, phi) -> float:
        if not margin.final_broken(theta, phi):
            return 0.0
        final = max(abs(float(theta)), abs(float(phi)))
        return float(penalty) * max(0.0, (final - half_limit) / half_limit)

    cost.margin = margin
    return cost


class FinalAnglePenalty(gym.Wrapper):
    """Training-time shaping: at the time limit, ``reward -= cost(theta, phi)`` with
    :func:`final_angle_cost` of the environment's task. Applied outside ``Monitor``; needs the
    task's criterion. :func:`vec_final_angle_penalty` is the same for a ``VecEnv``.
    """

    def __init__(self, env: gym.Env, penalty: float):
        super().__init__(env)
        spec = getattr(getattr(env.unwrapped, "config", None), "task_spec", None)
        self.penalty = float(penalty)
        self.cost = final_angle_cost(getattr(spec, "success", None), self.penalty, getattr(spec, "name", None))
        self.margin = self.cost.margin

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        if truncated and not terminated:
            reward = float(reward) - self.cost(info["theta"], info["phi"])
        return obs, reward, terminated, truncated, info


class TimeFeature(gym.Wrapper, gym.utils.RecordConstructorArgs):
    """The observation gains one last entry, the fraction of the episode still to come,
    ``1 - k / max_steps`` after ``k`` steps (1 at the reset, 0 at the time limit).

    Without it a fixed-horizon task is not Markov for the learner: the same state calls for a
    different action one orbit before the end (where the task's final-angle criterion applies)
    than at the start (Pardo et al. 2018, "Time limits in reinforcement learning"; rl-zoo3's
    ``TimeFeatureWrapper`` does the same). ``max_steps`` is the environment's own,
    ``env.unwrapped.config.max_steps``.

    ``time_limit_terminal`` (training only): the episode's end at the time limit is reported as a
    termination (``terminated=True``), not a truncation. With the time in the state the episode
    is a finite-horizon problem, and the learner must not bootstrap beyond its end; the evaluation
    keeps the environment's own flags (a termination there is a failure).
    """

    def __init__(self, env: gym.Env, time_limit_terminal: bool = False):
        gym.utils.RecordConstructorArgs.__init__(self, time_limit_terminal=time_limit_terminal)
        gym.Wrapper.__init__(self, env)
        max_steps = getattr(getattr(env.unwrapped, "config", None), "max_steps", None)
        if not isinstance(max_steps, (int, np.integer)) or max_steps < 1:
            raise ValueError(f"TimeFeature needs an environment with config.max_steps >= 1, got {max_steps!r}")
        self.max_steps = int(max_steps)
        self.time_limit_terminal = bool(time_limit_terminal)
        box = env.observation_space
        self.observation_space = gym.spaces.Box(np.append(box.low, 0.0).astype(box.dtype),
                                                np.append(box.high, 1.0).astype(box.dtype), dtype=box.dtype)
        self._steps = 0

    def _observe(self, obs):
        remaining = max(0.0, 1.0 - self._steps / self.max_steps)
        return np.append(obs, remaining).astype(self.observation_space.dtype)

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self._steps = 0
        return self._observe(obs), info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        self._steps += 1
        if self.time_limit_terminal and truncated and not terminated:
            terminated, truncated = True, False
        return self._observe(obs), reward, terminated, truncated, info


class ObservationEntries(gym.ObservationWrapper, gym.utils.RecordConstructorArgs):
    """The agent observes only the named entries of the observation (``tether_env.env.spaces.OBS_NAMES``),
    in the observation's own order.

    For an agent fitted on data that determine only some entries: the receding-horizon plans'
    nodes (``agents.imitation``, ``labels: plans``) give the rigid state (angles, rates, range and
    range rate) and the time, not the tether's flexible shape or the attachment point's motion.
    """

    def __init__(self, env: gym.Env, entries):
        gym.utils.RecordConstructorArgs.__init__(self, entries=list(entries))
        gym.ObservationWrapper.__init__(self, env)
        self.index = observation_indices(entries)
        box = env.observation_space
        self.observation_space = gym.spaces.Box(box.low[self.index], box.high[self.index], dtype=box.dtype)

    def observation(self, observation):
        return np.asarray(observation)[self.index]


def observation_indices(entries) -> np.ndarray:
    """Indices of the named observation entries (checked: known names, each once, at least one), in the
    observation's order."""
    if isinstance(entries, str) or not entries:
        raise ValueError(f"observation_entries must be a non-empty list of observation entry names "
                         f"({', '.join(OBS_NAMES)}), got {entries!r}")
    bad = [e for e in entries if e not in OBS_NAMES]
    if bad or len(set(entries)) != len(entries):
        raise ValueError(f"observation_entries: {'unknown entries ' + repr(bad) if bad else 'an entry named twice'}; "
                         f"the entries are {', '.join(OBS_NAMES)}")
    return np.array(sorted(OBS_NAMES.index(e) for e in entries), dtype=np.int64)


def _build_env(env_id: str, env_kwargs: dict[str, Any], residual: dict[str, Any] | None, seed: int | None,
               monitor_file: str | None, monitor: bool = True, failure_penalty: float = 0.0,
               time_feature: bool = False, time_limit_terminal: bool = False,
               final_angle_penalty: float = 0.0, observation_entries=None) -> gym.Env:
    env = gym.make(canonical_env_id(env_id), **(env_kwargs or {}))
    if residual:
        env = ResidualWrapper(env, **residual)
    if observation_entries:  # outside the residual: its base policy observes everything
        env = ObservationEntries(env, observation_entries)
    if monitor:
        env = Monitor(env, filename=monitor_file)
    if failure_penalty:
        env = FailurePenalty(env, failure_penalty)
    if final_angle_penalty:
        env = FinalAnglePenalty(env, final_angle_penalty)
    if time_feature:  # outermost: the monitor and the failure penalty see the environment's own flags
        env = TimeFeature(env, time_limit_terminal)
    if seed is not None:
        env.action_space.seed(seed)
    return env


def env_factory(env_id: str, env_kwargs: dict[str, Any] | None = None, residual: dict[str, Any] | None = None,
                seed: int | None = None, monitor_dir: str | None = None, rank: int = 0, failure_penalty: float = 0.0,
                time_feature: bool = False, time_limit_terminal: bool = False, final_angle_penalty: float = 0.0,
                observation_entries=None):
    """A picklable thunk building ``gym.make(env_id, **env_kwargs)`` wrapped in, from the inside out,
    ``[ResidualWrapper]``, ``[ObservationEntries]``, ``Monitor``, ``[FailurePenalty]``, ``[FinalAnglePenalty]``,
    ``[TimeFeature]``."""
    monitor_file = os.path.join(monitor_dir, f"{rank}") if monitor_dir else None
    return functools.partial(_build_env, env_id, dict(env_kwargs or {}), dict(residual) if residual else None,
                             None if seed is None else seed + rank, monitor_file, True, float(failure_penalty),
                             bool(time_feature), bool(time_limit_terminal), float(final_angle_penalty),
                             list(observation_entries) if observation_entries else None)


VEC_KINDS = ("auto", "dummy", "subproc", "batched")


def _vec_episode_end_cost(venv, name: str, cost):
    """A ``VecEnv`` wrapper subtracting ``cost(info, time_limit)`` from the reward of each copy whose
    episode ends at this step (``time_limit``: it ended by the time limit, not by a failure)."""
    class _EpisodeEndCost(VecEnvWrapper):
        def reset(self):
            return self.venv.reset()

        def step_wait(self):
            obs, rewards, dones, infos = self.venv.step_wait()
            rewards = rewards.copy()
            for i, info in enumerate(infos):
                if dones[i]:
                    rewards[i] -= cost(info, bool(info.get("TimeLimit.truncated", False)))
            return obs, rewards, dones, infos

    _EpisodeEndCost.__name__ = _EpisodeEndCost.__qualname__ = name
    return _EpisodeEndCost(venv)


def vec_failure_penalty(venv, penalty: float):
    """:class:`FailurePenalty` for a ``VecEnv``: ``reward -= penalty`` where a copy terminated early."""
    return _vec_episode_end_cost(venv, "VecFailurePenalty", lambda info, time_limit: 0.0 if time_limit else penalty)


def vec_final_length_penalty(venv, penalty: float, criterion):
    """Training-time shaping for a task whose success criterion (``criterion``, a
    :class:`~tether_env.tasks.SuccessCriterion` with ``length_tolerance_m``) bounds the final length
    (deployment): where a copy reaches the time limit, ``reward -= penalty * max(0, (e - tol/2) / (tol/2))``
    with ``e = |length - target_length|`` from the step's info and ``tol`` the criterion's
    ``length_tolerance_m``: nothing where the criterion with half the tolerance has the length
    arrived (:meth:`~tether_env.tasks.SuccessCriterion.arrived`), the cost of a failure (as
    :func:`vec_failure_penalty`'s) at the tolerance, linear beyond. A ``VecEnv`` wrapper, so it
    works with every ``vec`` kind."""
    if isinstance(criterion, (int, float)):  # the former signature's tolerance [m]
        warnings.warn("vec_final_length_penalty(venv, penalty, tolerance_m) is deprecated: pass the task's "
                      "SuccessCriterion", DeprecationWarning, stacklevel=2)
        criterion = SuccessCriterion(length_tolerance_m=float(criterion))
    tol = criterion.length_tolerance_m
    if tol is None:
        raise ValueError("final_length_penalty needs a success criterion with a length tolerance")
    half = 0.5 * float(tol)
    margin = dataclasses.replace(criterion, length_tolerance_m=half)  # the rule at half the tolerance

    def cost(info, time_limit):
        if not time_limit or margin.arrived(info["length"], float(info["target_length"])):
            return 0.0
        miss = abs(float(info["length"]) - float(info["target_length"]))
        return penalty * max(0.0, (miss - half) / half)

    return _vec_episode_end_cost(venv, "VecFinalLengthPenalty", cost)


def vec_final_angle_penalty(venv, penalty: float, criterion, task_name: str | None = None):
    """:class:`FinalAnglePenalty` for a ``VecEnv`` (so also the batched env): where a copy reaches
    the time limit, ``reward -= cost(theta, phi)`` with :func:`final_angle_cost` of ``criterion``
    (the task's :class:`~tether_env.tasks.SuccessCriterion`) and the step's info (training only)."""
    cost = final_angle_cost(criterion, penalty, task_name)
    return _vec_episode_end_cost(venv, "VecFinalAnglePenalty",
                                 lambda info, time_limit: cost(info["theta"], info["phi"]) if time_limit else 0.0)


def success_cost_flags(criterion, info, reached: bool, broken: bool) -> tuple[bool, bool]:
    """The flags of :func:`vec_success_cost` after one step: ``(reached, broken)`` from those before
    it and the step's ``info`` (``theta``, ``phi``, ``deflection``, ``length``, ``target_length``),
    by the task's rule (:class:`~tether_env.tasks.SuccessCriterion`): ``broken`` once a path limit is
    broken (:meth:`~tether_env.tasks.SuccessCriterion.limit_broken`), for the rest of the episode;
    ``reached`` once the length has arrived (:meth:`~tether_env.tasks.SuccessCriterion.arrived`)
    with no limit broken up to then, as the time to the target of
    :func:`tether_env.tasks.episode_metrics` counts it (:meth:`~tether_env.tasks.SuccessCriterion.arrival_mask`)."""
    if broken:
        return reached, True
    if criterion.limit_broken(info["theta"], info["phi"], info["deflection"]):
        return reached, True
    if reached:
        return True, False
    return bool(criterion.arrived(info["length"], float(info["target_length"]))), False


def vec_success_cost(venv, spec, time_weight: float, limit_penalty: float, step_rad: float,
                     episode_steps: int | None = None):
    """Training-time costs that follow a task's success criterion (``spec.success``) and its
    time-to-target metric: ``reward -= time_weight * step_rad`` every step until the length first
    comes within the criterion's tolerance of the target, and ``reward -= limit_penalty`` once, at
    the step where a libration angle or the midpoint deflection first breaks the criterion's limit
    (the episode goes on; the success is lost). Per copy, reset with its episode. ``step_rad`` is
    one decision in ``w t``. With ``episode_steps`` (the episode's decisions), an episode that ends
    early (a termination, not the time limit) before reaching the target is also charged the time
    cost of the decisions it did not take, as the metric counts an episode that never arrives: ending
    early is then never cheaper in time than going on. A ``VecEnv`` wrapper, so it works with every
    ``vec`` kind."""
    crit = spec.success
    if crit.length_tolerance_m is None:
        raise ValueError(f"time_to_target_cost needs a task whose success criterion has a length tolerance "
                         f"(task {spec.name!r} has none)")

    class VecSuccessCost(VecEnvWrapper):
        def reset(self):
            self.reached = np.zeros(self.num_envs, dtype=bool)
            self.broken = np.zeros(self.num_envs, dtype=bool)
            self.steps = np.zeros(self.num_envs, dtype=np.int64)
            return self.venv.reset()

        def step_wait(self):
            obs, rewards, dones, infos = self.venv.step_wait()
            rewards = rewards.copy()
            for i, info in enumerate(infos):
                reached, broken = success_cost_flags(crit, info, bool(self.reached[i]), bool(self.broken[i]))
                if broken and not self.broken[i]:
                    rewards[i] -= limit_penalty
                elif not (broken or self.reached[i] or reached):
                    rewards[i] -= time_weight * step_rad
                self.reached[i], self.broken[i] = reached, broken
                self.steps[i] += 1
                if dones[i]:
                    early = not info.get("TimeLimit.truncated", False)
                    if episode_steps is not None and early and not reached:
                        rewards[i] -= time_weight * step_rad * max(0, episode_steps - int(self.steps[i]))
                    self.reached[i] = self.broken[i] = False
                    self.steps[i] = 0
            return obs, rewards, dones, infos

    return VecSuccessCost(venv)


_ANGLE_ENTRIES = tuple(OBS_NAMES.index(n) for n in ("theta", "phi", "theta_rate", "phi_rate"))


def _angles(obs):
    """``theta, phi, theta', phi'`` [rad; rates in ``d/d(w t)``] of observations ``obs`` (``(n, 22)``, the
    env's scaled vector; entries beyond the 22nd, such as :class:`TimeFeature`'s, are ignored)."""
    o = np.asarray(obs, dtype=np.float64)
    o = (o.reshape(1, -1) if o.ndim == 1 else o)[:, : len(OBS_NAMES)]
    # the observation divides angles by ANGLE_SCALE and rates by ANGLE_SCALE * w (tether_env.env.spaces)
    return tuple(ANGLE_SCALE * o[:, i] for i in _ANGLE_ENTRIES)


def _roll_energy(phi, phi_rate):
    return 0.5 * (phi_rate ** 2 + 4.0 * phi ** 2)


def out_of_plane_energy(obs) -> np.ndarray:
    """The linearised out-of-plane libration energy ``1/2 (phi'^2 + 4 phi^2)`` [rad^2] of observations
    ``obs`` (as :func:`libration_energy`): the roll part, which the current excites through the field's
    inclination."""
    _, ph, _, phr = _angles(obs)
    return _roll_energy(ph, phr)


def libration_energy(obs) -> np.ndarray:
    """The linearised libration energy of observations ``obs`` (``(n, 22)``, the env's scaled vector;
    entries beyond the 22nd, such as :class:`TimeFeature`'s, are ignored) [rad^2]:
    ``1/2 (theta'^2 + 3 theta^2) + 1/2 (phi'^2 + 4 phi^2)``, rates in ``d/d(w t)``.

    The small-angle rigid dumbbell on a circular orbit has ``theta'' + 3 theta = 0`` and
    ``phi'' + 4 phi = 0`` (rigid-body pitch and roll frequencies ``sqrt(3) w`` and ``2 w``):
    this is their sum of conserved energies, which only the control changes.
    """
    th, ph, thr, phr = _angles(obs)  # decoded once: the shaping calls this at every training step
    return 0.5 * (thr ** 2 + 3.0 * th ** 2) + _roll_energy(ph, phr)


def length_error(obs) -> np.ndarray:
    """``|l - l_target| / L_f`` of observations ``obs`` (``(n, 22)``, the env's scaled vector; entries
    beyond the 22nd are ignored): the distance of the deployed length from the task's target, in units
    of the full length."""
    o = np.asarray(obs, dtype=np.float64)
    o = (o.reshape(1, -1) if o.ndim == 1 else o)[:, : len(OBS_NAMES)]
    # both entries are divided by the full length L_f (tether_env.env.spaces)
    return np.abs(o[:, OBS_NAMES.index("length")] - o[:, OBS_NAMES.index("target_length")])


def vec_potential_shaping(venv, potential, gamma: float):
    """Potential-based shaping (Ng, Harada & Russell 1999): ``reward += gamma Phi(s') - Phi(s)`` with
    ``Phi = potential(obs)`` (a function of the ``(n, 22)`` observations, one value per copy).

    Training-time only, applied below ``VecNormalize`` on the env's own observations. The shaping
    terms of an episode telescope, so the optimal policy of the discounted problem is unchanged;
    what changes is when the credit arrives. At an episode's end ``s'`` is the terminal observation.
    """
    class VecPotentialShaping(VecEnvWrapper):
        def reset(self):
            obs = self.venv.reset()
            self.potential = potential(obs)
            return obs

        def step_wait(self):
            obs, rewards, dones, infos = self.venv.step_wait()
            nxt = obs.copy()
            for k in np.flatnonzero(dones):
                nxt[k] = infos[k]["terminal_observation"]
            after = potential(nxt)
            rewards = (rewards + gamma * after - self.potential).astype(rewards.dtype)
            self.potential = np.where(dones, potential(obs), after)
            return obs, rewards, dones, infos

    return VecPotentialShaping(venv)


def vec_libration_shaping(venv, weight: float, gamma: float):
    """:func:`vec_potential_shaping` with ``Phi(s) = -weight * libration_energy(s)``.

    A current that damps the libration lowers the energy within the step, so the credit for it
    arrives at once instead of over the following periods.
    """
    return vec_potential_shaping(venv, lambda obs: -weight * libration_energy(obs), gamma)


def vec_out_of_plane_shaping(venv, weight: float, gamma: float):
    """:func:`vec_potential_shaping` with ``Phi(s) = -weight * out_of_plane_energy(s)``: beside
    :func:`vec_libration_shaping`, a price on the roll energy alone, which with the episode's end terminal
    is a terminal cost on the final out-of-plane energy (the amplitude, whatever the phase)."""
    return vec_potential_shaping(venv, lambda obs: -weight * out_of_plane_energy(obs), gamma)


def vec_length_shaping(venv, weight: float, gamma: float):
    """:func:`vec_potential_shaping` with ``Phi(s) = -weight * length_error(s)``.

    Every metre reeled towards the target pays ``weight / L_f`` at once (less the discount's
    ``(1 - gamma) Phi``), and a metre reeled away costs as much: the progress of a deployment or a
    retrieval is credited in the step that makes it, and the total over an episode is only the
    difference between its first and its last potential.
    """
    return vec_potential_shaping(venv, lambda obs: -weight * length_error(obs), gamma)


def vec_time_feature(venv, max_steps: int, time_limit_terminal: bool = False):
    """:class:`TimeFeature` for a ``VecEnv`` (the batched env): each copy's observation gains the
    fraction of its episode still to come, ``1 - k / max_steps`` after ``k`` steps (1 at a reset,
    also in the reset observation that replaces a finished episode's; the finished episode's
    ``terminal_observation`` carries its own count). ``time_limit_terminal`` (training only): a copy's
    end at the time limit is reported as a termination (``TimeLimit.truncated`` set to ``False``, so
    the learner does not bootstrap beyond the end). Outermost below ``VecNormalize``: the wrappers
    inside it see the environment's own flags and observations."""
    if isinstance(max_steps, bool) or not isinstance(max_steps, (int, np.integer)) or max_steps < 1:
        raise ValueError(f"max_steps must be an integer number of steps >= 1, got {max_steps!r}")
    box = venv.observation_space
    space = gym.spaces.Box(np.append(box.low, 0.0).astype(box.dtype), np.append(box.high, 1.0).astype(box.dtype),
                           dtype=box.dtype)

    class VecTimeFeature(VecEnvWrapper):
        def __init__(self):
            super().__init__(venv, observation_space=space)
            self.steps = np.zeros(self.num_envs, dtype=np.int64)

        def _remaining(self, steps):
            return np.maximum(0.0, 1.0 - steps / max_steps)

        def reset(self):
            self.steps[:] = 0
            obs = self.venv.reset()
            return np.column_stack([obs, self._remaining(self.steps)]).astype(space.dtype)

        def step_wait(self):
            obs, rewards, dones, infos = self.venv.step_wait()
            self.steps += 1
            for i in np.flatnonzero(dones):
                info = infos[i]
                info["terminal_observation"] = np.append(info["terminal_observation"],
                                                         self._remaining(self.steps[i])).astype(space.dtype)
                if time_limit_terminal:
                    info["TimeLimit.truncated"] = False
            self.steps[dones] = 0
            return np.column_stack([obs, self._remaining(self.steps)]).astype(space.dtype), rewards, dones, infos

    return VecTimeFeature()


def make_vec_env(env_id: str, n_envs: int = 1, env_kwargs: dict[str, Any] | None = None,
                 residual: dict[str, Any] | None = None, seed: int | None = None, monitor_dir: str | None = None,
                 subprocess: bool | None = None, failure_penalty: float = 0.0, vec: str = "auto",
                 libration_shaping: float = 0.0, gamma: float = 0.99, time_feature: bool = False,
                 time_limit_terminal: bool = False, final_angle_penalty: float = 0.0,
                 final_length_penalty: float = 0.0, time_to_target_cost: float = 0.0, limit_penalty: float = 0.0,
                 observation_entries=None, early_end_time_cost: bool = False, length_shaping: float = 0.0,
                 out_of_plane_shaping: float = 0.0):
    """``n_envs`` monitored envs as a Stable-Baselines3 ``VecEnv``.

    ``observation_entries``: the agent observes only these entries (:class:`ObservationEntries`).

    ``time_to_target_cost`` or ``limit_penalty`` > 0 adds :func:`vec_success_cost` for the task's
    success criterion (training only); ``early_end_time_cost`` charges an early end the time cost of
    the decisions left (its ``episode_steps``).

    ``final_angle_penalty`` > 0 adds :class:`FinalAnglePenalty` (:func:`vec_final_angle_penalty`
    with ``vec="batched"``; training only);
    ``final_length_penalty`` > 0 adds :func:`vec_final_length_penalty` with the tolerance of the
    task's success criterion (training only; not with ``time_limit_terminal``, which hides the
    time limit from it).

    ``time_feature`` appends :class:`TimeFeature`'s remaining-time entry to the observation
    (:func:`vec_time_feature` with ``vec="batched"``); ``time_limit_terminal`` (training only) makes
    its time limit a termination.

    ``libration_shaping`` > 0 adds :func:`vec_libration_shaping` with that weight and ``gamma``
    (outside the monitor: the recorded returns stay the environment's own); ``length_shaping`` > 0
    likewise :func:`vec_length_shaping`, and ``out_of_plane_shaping`` > 0 :func:`vec_out_of_plane_shaping`.

    ``vec``: ``"batched"`` -- one compiled call steps all copies (``tether_env.make_sb3_vec``,
    ``VecMonitor``, the residual and penalty wrappers applied to the batch); ``"subproc"`` --
    ``SubprocVecEnv``; ``"dummy"`` -- ``DummyVecEnv``; ``"auto"`` -- ``SubprocVecEnv`` when
    ``n_envs > 1`` (or as ``subprocess`` says), else ``DummyVecEnv``. Env ``i`` gets reset seed
    ``seed + i`` (applied at its first reset; later episodes continue its RNG).
    """
    if vec not in VEC_KINDS:
        raise ValueError(f"vec must be one of {', '.join(repr(v) for v in VEC_KINDS)}, got {vec!r}")
    if isinstance(n_envs, bool) or not isinstance(n_envs, int) or n_envs < 1:
        raise ValueError(f"n_envs must be an integer >= 1, got {n_envs!r}")
    if monitor_dir:
        os.makedirs(monitor_dir, exist_ok=True)
    if (libration_shaping or length_shaping or out_of_plane_shaping) and observation_entries:
        raise ValueError("libration_shaping, out_of_plane_shaping and length_shaping read the env's whole "
                         "observation; they do not combine with observation_entries")
    if time_limit_terminal and not time_feature:
        raise ValueError("time_limit_terminal needs time_feature: without the time in the observation the "
                         "episode's end is not a state the learner can see")
    if vec == "batched":
        if observation_entries:
            raise ValueError("observation_entries are not available with vec='batched'; use vec='dummy' or 'subproc'")

        if canonical_env_id(env_id) != canonical_env_id(ENV_ID):
            raise ValueError(f"vec='batched' needs env_id {ENV_ID!r}, got {env_id!r}")
        venv = tether_env.make_sb3_vec(n_envs, **(env_kwargs or {}))
        if residual:
            venv = vec_residual(venv, **residual)
        venv = VecMonitor(venv, filename=os.path.join(monitor_dir, "batched") if monitor_dir else None)
        if failure_penalty:
            venv = vec_failure_penalty(venv, failure_penalty)
        if final_angle_penalty:
            spec = get_task((env_kwargs or {}).get("task", "stationkeeping"))
            venv = vec_final_angle_penalty(venv, float(final_angle_penalty), spec.success, spec.name)
        venv.action_space.seed(seed)
    else:
        if observation_entries:
            observation_indices(observation_entries)  # checked here, not in a worker
        fns = [env_factory(env_id, env_kwargs, residual, seed, monitor_dir, i, failure_penalty, time_feature,
                           time_limit_terminal, final_angle_penalty, observation_entries) for i in range(n_envs)]
        use_sub = {"subproc": True, "dummy": False}.get(vec, (n_envs > 1) if subprocess is None else subprocess)
        venv = SubprocVecEnv(fns) if use_sub else DummyVecEnv(fns)
    if final_length_penalty:
        spec = get_task((env_kwargs or {}).get("task", "stationkeeping"))
        if spec.success.length_tolerance_m is None:
            raise ValueError(f"final_length_penalty needs a task whose success criterion has a length tolerance "
                             f"(task {spec.name!r} has none)")
        if time_limit_terminal and vec != "batched":  # the batch's time feature is outside the penalty
            raise ValueError("final_length_penalty does not combine with time_limit_terminal outside vec='batched' "
                             "(the time limit is then reported as a termination)")
        venv = vec_final_length_penalty(venv, float(final_length_penalty), spec.success)
    if time_to_target_cost or limit_penalty:
        spec = get_task((env_kwargs or {}).get("task", "stationkeeping"))
        config = venv.get_attr("config", [0])[0]
        step_rad = float(config.control_dt) * float(config.tether.orbit_rate)
        venv = vec_success_cost(venv, spec, float(time_to_target_cost), float(limit_penalty), step_rad,
                                int(config.max_steps) if early_end_time_cost else None)
    if libration_shaping:
        venv = vec_libration_shaping(venv, float(libration_shaping), float(gamma))
    if out_of_plane_shaping:
        venv = vec_out_of_plane_shaping(venv, float(out_of_plane_shaping), float(gamma))
    if length_shaping:
        venv = vec_length_shaping(venv, float(length_shaping), float(gamma))
    if vec == "batched" and time_feature:
        venv = vec_time_feature(venv, int(venv.get_attr("config", [0])[0].max_steps), time_limit_terminal)
    if seed is not None:
        venv.seed(seed)
    return venv
