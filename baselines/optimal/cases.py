"""The benchmark's episodes as the bounds see them: one held-out seed's start, recorded runs, replays.

* :class:`SeedCase`, :func:`seed_case` -- the initial state, the system and the control ranges
  ``make_env(task).reset(seed)`` gives (full knowledge: no sensor noise, no actuator lag);
* :func:`run_env_episode`, :func:`reference_episode` -- one recorded episode of a policy (the
  reference policy) in the benchmark environment;
* :func:`controls_policy`, :func:`replay_in_env` -- piecewise-constant physical controls flown in
  the task's environment, the reel tasks' length held by a small feedback
  (:func:`length_tracking_correction`: open loop the length grows like ``exp(sqrt(3) w t)``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tether_env.core.envstep import map_action
from tether_env.env import make_env
from tether_env.sim.params import InitialConditions, TetherParams
from tether_env.tasks import episode_metrics
from tether_env.tasks import task as get_task

from ..policy import ReferencePolicy

HISTORY_KEYS = ("time_s", "theta", "phi", "theta_rate", "phi_rate", "length", "length_rate", "current",
                "control_current", "tension", "deflection", "impulse")
TRACKING_BANDWIDTH = 5.0  # closed-loop length bandwidth of the tracking replay, in units of the orbit rate
TRACKING_DAMPING = 0.7
MIN_TENSION_N = 0.01  # the bound's smallest deployer tension: the env ends an episode after 60 s at zero tension


@dataclass(frozen=True)
class SeedCase:
    """One held-out episode as the benchmark environment starts it, and the controls a policy has there.

    Attributes:
        task: the task name; ``seed``: the reset seed.
        env_kwargs: the environment kwargs (``task(name).env_kwargs(**overrides)``).
        overrides: the kwargs given on top of the task's benchmark kwargs.
        initial: the initial state read from ``make_env(task, **overrides).reset(seed=seed)``'s info
            (``theta``, ``phi`` [rad]; their rates / ``w``; length / ``L_f``, clipped to 1; length rate / ``(L_f w)``).
        tether: the episode's system, ``env.unwrapped.sim.tether`` after that reset (drawn anew by the
            reset when the task randomizes it).
        control_dt: the environment's decision interval [s]; ``n_steps``: decisions of an episode.
        mission_current: the current that always flows [A]; ``current_range``: the total current the
            current channel can reach, ``[mission - I_max, mission + I_max]`` within ``+-I_max`` [A].
        locked: the reel is locked (no tension actuator); ``tension_max``: the tension channel's top [N].
        actuator_lag_s: the task's actuator lag [s] (the bounds treat the actuators as ideal).
    """

    task: str
    seed: int
    env_kwargs: dict
    overrides: dict
    initial: InitialConditions
    tether: TetherParams
    control_dt: float
    n_steps: int
    mission_current: float
    current_range: tuple
    locked: bool
    tension_max: float
    actuator_lag_s: float

    @property
    def horizon_s(self) -> float:
        """Episode length [s]: ``n_steps control_dt``."""
        return self.n_steps * self.control_dt

    def replay_overrides(self) -> dict:
        """Kwargs for replaying a bound's controls: the task's, with the actuators ideal (no lag) as the bound has them."""
        return {**self.overrides, **({"actuator_lag_s": 0.0} if self.actuator_lag_s else {})}


def seed_case(task_name: str, seed: int, overrides: dict | None = None) -> SeedCase:
    """The :class:`SeedCase` of held-out ``seed`` in the benchmark environment of ``task_name``."""
    overrides = dict(overrides or {})
    spec = get_task(task_name)
    kwargs = spec.env_kwargs(**overrides)
    env = make_env(spec.name, **overrides)
    try:
        _, info = env.reset(seed=int(seed))
        raw = env.unwrapped
        tether = raw.sim.tether
        cfg = raw.config
    finally:
        env.close()
    w, lf = tether.orbit_rate, tether.full_length
    initial = InitialConditions(float(info["theta"]), float(info["theta_rate"]) / w, float(info["phi"]),
                                float(info["phi_rate"]) / w, min(float(info["length"]) / lf, 1.0),
                                float(info["length_rate"]) / (lf * w))
    ilim = tether.current_limit
    m = float(cfg.mission_current)
    return SeedCase(task=spec.name, seed=int(seed), env_kwargs=kwargs, overrides=overrides, initial=initial,
                    tether=tether, control_dt=float(cfg.control_dt), n_steps=int(cfg.max_steps), mission_current=m,
                    current_range=(max(-ilim, m - ilim), min(ilim, m + ilim)), locked="tension" not in cfg.actuators,
                    tension_max=float(min(cfg.full_action_tension, tether.tension_limit)),
                    actuator_lag_s=float(cfg.actuator_lag_s))


def run_env_episode(env, seed: int, policy, max_steps: int | None = None) -> dict:
    """One episode of a ``TetherLibration-v0`` env from ``reset(seed=seed)``, recorded.

    ``policy(observation, info, k) -> action`` (``info``: the latest one, whose ``length`` the
    tension channel refers to). Stops at the episode's end or after ``max_steps`` steps.

    Returns ``{"history"`` (arrays of :data:`HISTORY_KEYS`, reset sample first), ``"commands"``
    (``(n, 2)``: the control current [A] and the tension [N, -1 when locked] each action asked
    for, by the environment's own action map), ``"terminated"``, ``"reason"``, ``"return"``,
    ``"metrics"`` (:func:`tether_env.tasks.episode_metrics`)``}``.
    """
    obs, info = env.reset(seed=int(seed))
    cfg = env.unwrapped.config
    kcfg = cfg.kernel_config()
    hist = {k: [np.copy(info[k])] for k in HISTORY_KEYS}
    commands = []
    ctrl = np.zeros(4)
    terminated = truncated = False
    total = 0.0
    reason = None
    k = 0
    while not (terminated or truncated) and (max_steps is None or k < max_steps):
        a = np.asarray(policy(obs, info, k), dtype=np.float32)
        map_action(a.astype(np.float64), float(info["length"]), kcfg, ctrl)
        commands.append((float(ctrl[0]), float(ctrl[1])))
        obs, r, terminated, truncated, info = env.step(a)
        total += float(r)
        for key in HISTORY_KEYS:
            hist[key].append(np.copy(info[key]))
        k += 1
        if terminated:
            reason = info.get("termination_reason")
    history = {key: np.asarray(v, dtype=float) for key, v in hist.items()}
    return {"history": history, "commands": np.asarray(commands, dtype=float).reshape(-1, 2),
            "terminated": bool(terminated), "reason": reason, "return": total,
            "metrics": episode_metrics(history, cfg.task_spec, bool(terminated))}


def reference_episode(task_name: str, seed: int, overrides: dict | None = None, model: str = "flexible") -> dict:
    """:class:`baselines.policy.ReferencePolicy` on one episode of the benchmark env (:func:`run_env_episode`)."""
    over = dict(overrides or {})
    if model != "flexible":
        over["model"] = model
    env = make_env(task_name, **over)
    try:
        pol = ReferencePolicy(env.unwrapped.config)
        return run_env_episode(env, seed, lambda obs, info, k: pol.predict(obs)[0])
    finally:
        env.close()


def length_tracking_correction(mass: float, full_length: float, omega: float, length_error: float,
                               rate_error: float, bandwidth: float = TRACKING_BANDWIDTH,
                               damping: float = TRACKING_DAMPING) -> float:
    """Tension correction [N] that holds a planned length: ``mass L_f w^2 (k_p e + k_d e')`` with
    ``k_p = 3 + b^2``, ``k_d = 2 zeta b`` (``b`` = ``bandwidth`` in units of ``w``, ``zeta`` =
    ``damping``; the ``3`` cancels the gravity-gradient growth of the length, Eq. 3), ``e`` and
    ``e'`` the errors of ``lambda`` and ``lambda'`` from the plan, ``mass`` [kg] the subsatellite's
    and the tether's."""
    kp, kd = 3.0 + bandwidth ** 2, 2.0 * damping * bandwidth
    return mass * full_length * omega * omega * (kp * length_error + kd * rate_error)


def controls_policy(case: SeedCase, controls, times, codec, track=None):
    """``policy(obs, info, k)`` applying piecewise-constant physical controls.

    ``controls`` ``(nu, C)``: total current [A] (row 0) and tension [N] (row 1 unless locked) on
    the intervals ``times`` (``C + 1`` boundaries [s]); step ``k`` gets the controls' average over
    ``[k dt, (k+1) dt]`` (exact when the boundaries are steps), after the last boundary the last
    ones. The action asks for ``I - mission_current`` and the tension at the length of the step's start.

    ``track``: ``(lambda, lambda')`` of a planned trajectory at the start of every step (arrays of
    ``n_steps``): the tension then also feeds back the length error, ``T = T_plan + (m2 + m_t) L_f
    w^2 (k_p (lambda - lambda_plan) + k_d (lambda' - lambda'_plan))`` with ``k_p = 3 + b^2``,
    ``k_d = 2 zeta b`` (``b`` = :data:`TRACKING_BANDWIDTH`, ``zeta`` = :data:`TRACKING_DAMPING`;
    the ``3`` cancels the gravity-gradient growth of the length, Eq. 3), ``lambda'`` from the
    subsatellite's range rate (observation entry 21, as the reference policy uses). The length's
    open-loop dynamics grow like ``exp(sqrt(3) w t)``: over 20 rad a replay without feedback
    amplifies round-off by ~1e15. The current stays open loop. ``policy.corrections`` collects the
    tension corrections [N].
    """
    controls = np.asarray(controls, dtype=float)
    controls = controls.reshape(-1, len(times) - 1)
    dt = case.control_dt
    horizon = float(times[-1])
    steps = int(math.ceil(horizon / dt - 1e-9))
    edges = np.minimum(np.arange(steps + 1) * dt, horizon)
    per_step = np.empty((controls.shape[0], steps))
    for r in range(controls.shape[0]):
        cum = np.concatenate([[0.0], np.cumsum(controls[r] * np.diff(times))])
        c = np.interp(edges, times, cum)
        per_step[r] = np.diff(c) / np.maximum(np.diff(edges), 1e-300)
    t = case.tether
    w, lf = t.orbit_rate, t.full_length
    corrections = []

    def policy(obs, info, k):
        j = min(k, steps - 1)
        tension = None
        if not case.locked:
            tension = float(per_step[1, j])
            if track is not None and k < len(track[0]):
                lam = float(info["length"]) / lf
                lam_rate = float(codec.decode(obs)["range_rate"]) / (lf * w)
                mt = t.linear_density * lam * lf
                dtn = length_tracking_correction(t.subsatellite_mass + mt, lf, w, lam - track[0][k],
                                                 lam_rate - track[1][k])
                corrections.append(dtn)
                tension = min(max(tension + dtn, MIN_TENSION_N), case.tension_max)
        return codec.action_from_controls(float(per_step[0, j]) - case.mission_current, tension, (0.0, 0.0),
                                          float(info["length"]))

    policy.corrections = corrections
    return policy


def replay_in_env(case: SeedCase, controls, times, model: str, max_steps: int | None = None, track=None) -> dict:
    """:func:`run_env_episode` of the bound's controls in the task's environment, ``model``
    ``"rigid"`` (the project's :class:`tether_env.sim.rigid.RigidSimulator` behind the env: the replay
    check) or ``"flexible"`` (what the controls give on the continuum model); the actuators ideal
    (:meth:`SeedCase.replay_overrides`); ``track``: see :func:`controls_policy`. The result has
    ``max_tracking_correction_N`` (0 without tracking)."""
    over = case.replay_overrides()
    if model != "flexible":
        over["model"] = model
    env = make_env(case.task, **over)
    try:
        pol = controls_policy(case, controls, times, env.unwrapped.config.codec, track=track)
        out = run_env_episode(env, case.seed, pol, max_steps=max_steps)
    finally:
        env.close()
    out["max_tracking_correction_N"] = float(np.max(np.abs(pol.corrections))) if pol.corrections else 0.0
    return out
