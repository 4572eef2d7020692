r"""Receding-horizon retrieval: the rigid model's optimal plan, re-solved from the flexible tether's state.

A baseline for the ``retrieval`` task (20 km -> 0.4 km in 20 rad). The minimum-time bound
(:func:`baselines.optimal.retrieval_bound`) tells how soon the rigid model can reach the target;
its bang-bang controls fail on the flexible tether on every held-out seed (slack tether, bowing
past the deflection limit). Flown open loop, a calmer plan fails too: it reels in and out in
step with the out-of-plane swing, and once the flexible tether's swing drifts from the plan's
phase by a few degrees the same reel motion pumps it instead of damping it. Re-planning from
the measured state every few minutes keeps the plan in phase. Every ``replan_steps`` decisions:

1. **Plan** on the rigid model (Eqs. 1-3, :class:`baselines.optimal.ShootingProblem`, multiple
   shooting, IPOPT) from the observed state to the episode's end, controls held ``segment_s``:

   ``min J_theta + J_phi + smoothing sum_k (T_{k+1} - T_k)^2 + current_weight J_I``

   with ``|theta|, |phi| <= angle_limit_deg`` at every node, ``l <= L_f``, the length at least
   ``target - length_margin_m`` everywhere and at most ``target + length_margin_m`` from
   ``arrive_by_rad`` on (or one radian from now, if that is later), ``|dl/dt|`` within the reel
   speed, the current within its limit and the tension between ``tension_min`` and the
   channel's top and at least ``plan_tension_floor`` times ``3 m_2 w^2 l`` (the rigid
   equilibrium tension: a tether that is let go goes slack).
2. **Fly** the plan: its current, and its tension plus a length feedback
   ``(m_2 + m_t) L_f w^2 (k_p (lambda - lambda_plan) + k_d (lambda' - lambda'_plan))`` with
   ``k_p = 3 + b^2``, ``k_d = 2 zeta b`` (``b = tracking_bandwidth``, the ``3`` cancels the
   gravity-gradient growth of the length), floored at ``tracking_tension_floor T_eq(l)``.

The state is the observation's (angles, rates, the subsatellite's range and range rate, entries
20-21); the clock is the number of decisions since the episode began, so the policy is stateful
(:meth:`RecedingHorizonRetrieval.reset`, or ``episode_start`` in :meth:`~RecedingHorizonRetrieval.predict`).
A plan that does not converge (a multiple-shooting defect above ``1e-5``) is dropped and the
previous one is kept; before the first plan, the swing law (:mod:`baselines.swing_retrieval`).
With ``late_arrive_by_rad`` an unconverged plan is first solved again with that later arrival
(off by default: a state too late for the nominal arrival, such as a lagging clone's, otherwise
gets no plan). A plan from a state later than a radian before the episode's end has no arrival
in its horizon, so it may hold the length short of the target; ``final_arrive_by_rad`` (off by
default) keeps an arrival by that time in every plan.

The options below were set by hand on tuning seeds 20000-20009, with the first plan warm-started
from a rigid-model run of the swing law: 10 of 10 reached 0.4 km, at 14.1-15.0 rad, within 23-42
deg; re-planning every 60 decisions with 180 s holds reached 2 of 4. The first plan here starts
from an exponential retrieval instead (seeds 20000 and 20005: at the target by 16.3 and 16.0 rad).
On the held-out seeds (``python -m agents.evaluate --task retrieval``): 50 of 50, 15.1 +- 0.4 rad.
It costs about 3.5 s of IPOPT a plan, 56 plans an episode (3-4 min an episode on one core here).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from tether_env.sim.params import InitialConditions, param, validate_fields

from ._config import config_of
from .optimal import MIN_TENSION_N, ShootingProblem, length_tracking_correction
from .swing_retrieval import SwingRetrievalPolicy, reel_law_setup

DEFECT_TOL = 1e-5  # largest multiple-shooting defect of a plan that is flown (nondimensional state)


@dataclass(frozen=True)
class RecedingHorizonOptions:
    """Options of :class:`RecedingHorizonRetrieval` (module docstring)."""

    arrive_by_rad: float = param(15.0, "time by which the plan must be at the target, ``w t``", 0.0, 100.0,
                                 low_open=True, unit="rad")
    angle_limit_deg: float = param(40.0, "the plan's libration limit ``|theta|, |phi|``", 0.0, 90.0, low_open=True,
                                   unit="deg")
    length_margin_m: float = param(30.0, "half-width of the length band the plan must reach", 0.0, None,
                                   low_open=True, unit="m")
    tension_min: float = param(0.3, "least tension the plan may ask for", 0.0, None, unit="N")
    plan_tension_floor: float = param(0.3, "least planned tension, times ``3 m_2 w^2 l``", 0.0, 1.0)
    tracking_tension_floor: float = param(0.3, "least flown tension, times ``T_eq(l)``", 0.0, 1.0)
    segment_s: float = param(120.0, "control hold of the plan", 1.0, None, unit="s")
    replan_steps: int = param(30, "decisions between plans", 1, None)
    smoothing: float = param(1e-3, "weight of the squared tension steps between holds", 0.0, None, unit="1/N^2")
    current_weight: float = param(1e-3, "weight of ``J_I`` in the plan's objective", 0.0, None, unit="1/A^2")
    tracking_bandwidth: float = param(5.0, "``b``, the length feedback's bandwidth, in units of ``w``", 0.0, None,
                                      low_open=True)
    tracking_damping: float = param(0.7, "``zeta``, the length feedback's damping ratio", 0.0, None)
    max_iterations: int = param(200, "IPOPT iterations a plan", 1, None)
    late_arrive_by_rad: float | None = param(None, "when the plan to the target by ``arrive_by_rad`` does not "
                                             "converge, one to the target by this later time (``None``: none, the "
                                             "previous plan is kept)", 0.0, 100.0, low_open=True, optional=True,
                                             unit="rad")
    final_arrive_by_rad: float | None = param(None, "the latest arrival, however late the state: a plan from within "
                                              "a radian of it must be at the target by then (``None``: one radian "
                                              "after the state, which past the episode's end asks for no arrival at "
                                              "all)", 0.0, 100.0, low_open=True, optional=True, unit="rad")

    def __post_init__(self):
        validate_fields(self)
        if self.late_arrive_by_rad is not None and self.late_arrive_by_rad <= self.arrive_by_rad:
            raise ValueError(f"late_arrive_by_rad must be later than arrive_by_rad ({self.arrive_by_rad} rad), "
                             f"got {self.late_arrive_by_rad}")
        latest = max(self.arrive_by_rad, self.late_arrive_by_rad or 0.0)
        if self.final_arrive_by_rad is not None and self.final_arrive_by_rad < latest:
            raise ValueError(f"final_arrive_by_rad must be at least arrive_by_rad and late_arrive_by_rad "
                             f"({latest} rad), got {self.final_arrive_by_rad}")

    def replace(self, **changes) -> "RecedingHorizonOptions":
        return replace(self, **changes)


def retrieval_plan(tether, initial: InitialConditions, start_s: float, end_s: float, target_length: float,
                   tension_max: float, options: RecedingHorizonOptions, guess: dict | None = None) -> dict:
    """One plan of the rigid model from ``initial`` at time ``start_s`` to ``end_s`` [s] (module docstring, step 1).

    ``guess``: a previous plan (its ``times``, ``states``, ``controls`` are interpolated onto this
    plan's grid and held beyond its end); ``None``: an exponential retrieval reaching the target
    at ``arrive_by_rad`` with no current and the equilibrium tension.

    Returns ``{"times"`` (``N + 1`` node times [s]), ``"states"`` (``6 x (N + 1)``, Table 1
    notation: ``theta, theta', phi, phi', lambda, lambda'``), ``"controls"`` (``2 x N``: current
    [A], tension [N]), ``"converged"``, ``"status"``, ``"iterations"``, ``"solve_s"``, ``"max_defect"``}.
    """
    w, lf = tether.orbit_rate, tether.full_length
    span = float(end_s) - float(start_s)
    n = max(1, int(round(span / options.segment_s)))
    times = float(start_s) + np.linspace(0.0, span, n + 1)
    prob = ShootingProblem(tether, initial, times, locked=False)
    tau = prob.tau
    low = (target_length - options.length_margin_m) / lf
    high = (target_length + options.length_margin_m) / lf
    limit = math.radians(options.angle_limit_deg)
    for row in (0, 2):
        prob.lbx_X[row, 1:] = -limit
        prob.ubx_X[row, 1:] = limit
    prob.lbx_X[4, 1:] = low
    prob.ubx_X[4, 1:] = 1.0
    arrive = max(options.arrive_by_rad, tau[0] + 1.0)  # behind schedule: one radian to get there
    if options.final_arrive_by_rad is not None:  # ... but by the latest arrival, however late
        arrive = min(arrive, options.final_arrive_by_rad)
    prob.ubx_X[4, 1:][tau[1:] >= arrive] = high
    speed = tether.reel_speed_limit / (lf * w)
    prob.lbx_X[5, 1:] = -speed
    prob.ubx_X[5, 1:] = speed
    prob.lbx_U[1, :] = options.tension_min
    prob.ubx_U[1, :] = tension_max
    ca = prob.ca
    if options.plan_tension_floor > 0.0:
        rigid_equilibrium = 3.0 * tether.subsatellite_mass * w * w * lf  # per unit lambda [N]
        prob.add_constraint(prob.U[1, :] - options.plan_tension_floor * rigid_equilibrium * prob.X[4, :-1], 0.0,
                            np.inf)
    steps = prob.U[1, 1:] - prob.U[1, :-1]
    objective = prob.J_theta + prob.J_phi + options.smoothing * ca.sumsqr(steps) + options.current_weight * prob.J_I
    mid = 0.5 * (times[:-1] + times[1:])
    if guess is None:
        lam0 = initial.length_ratio
        rate = math.log(lam0 / low) / max(arrive - tau[0], 1e-3)
        lam = np.maximum(lam0 * np.exp(-rate * (tau - tau[0])), low)
        gx = np.zeros((6, n + 1))
        gx[4] = lam
        gx[5] = np.where(lam > low, -rate * lam, 0.0)
        gu = np.vstack([np.zeros(n), 3.0 * tether.subsatellite_mass * w * w * lf * 0.5 * (lam[:-1] + lam[1:])])
    else:
        gx = np.array([np.interp(times, guess["times"], r) for r in guess["states"]])
        gmid = 0.5 * (guess["times"][:-1] + guess["times"][1:])
        gu = np.array([np.interp(mid, gmid, r) for r in guess["controls"]])
    gx[:, 0] = prob.x0
    sol = prob.solve(objective, gu, {"max_iter": int(options.max_iterations), "tol": 1e-6, "acceptable_tol": 1e-4},
                     guess_states=gx)
    ok = bool(np.isfinite(sol["max_defect"]) and sol["max_defect"] < DEFECT_TOL
              and np.all(np.isfinite(sol["controls"])) and np.all(np.isfinite(sol["states"])))
    return {"times": times, "states": sol["states"], "controls": sol["controls"], "converged": ok,
            "status": sol["status"], "iterations": sol["iterations"], "solve_s": sol["solve_s"],
            "max_defect": sol["max_defect"]}


class RecedingHorizonRetrieval:
    """:func:`retrieval_plan` re-solved every ``replan_steps`` decisions and flown with a length
    feedback (module docstring), on ``TetherLibration-v0`` observations (SB3 ``predict`` interface).

    Args:
        config: the configuration (:class:`tether_env.EnvConfig`, ``env.unwrapped.config``) of an
            environment with the ``current`` and ``tension`` actuators (the ``retrieval`` task's). An
            environment is still accepted, with a ``DeprecationWarning``.
        **options: fields of :class:`RecedingHorizonOptions`.

    Stateful: the clock counts the decisions since :meth:`reset` (or an ``episode_start``);
    ``plans`` records each plan's ``(step, converged, iterations, solve_s)``. A state outside the
    rigid model's domain (the ranges of :class:`tether_env.sim.params.InitialConditions`, which a
    tumbling tether's rate can leave) is not planned from: it is recorded as an unconverged plan of
    0 iterations, and the last plan (before any, the swing law) is flown on.
    """

    def __init__(self, config, **options):
        config = config_of(config, "RecedingHorizonRetrieval")
        self.options = reel_law_setup(self, config, RecedingHorizonOptions, options, "option")
        self.control_dt = float(self.config.control_dt)
        self.end_s = float(self.config.max_steps) * self.control_dt
        self.mission_current = float(self.config.mission_current)
        self._fallback = SwingRetrievalPolicy(config)
        self.reset()

    def reset(self):
        """Start a new episode: the clock at zero, no plan."""
        self.step = 0
        self.plan = None
        self.plans = []

    def _state(self, d) -> InitialConditions:
        w, lf = self.tether.orbit_rate, self.tether.full_length
        return InitialConditions(float(d["theta"]), float(d["theta_rate"]) / w, float(d["phi"]),
                                 float(d["phi_rate"]) / w, min(float(d["range"]) / lf, 1.0),
                                 float(d["range_rate"]) / (lf * w))

    def controls(self, obs) -> tuple[float, float]:
        """``(current [A], tension [N])`` at this decision (advances the clock, re-plans when due)."""
        o = self.options
        t = self.tether
        w, lf = t.orbit_rate, t.full_length
        d = self.codec.decode(obs)
        k = self.step
        self.step += 1
        now = k * self.control_dt
        if k % o.replan_steps == 0 and self.end_s - now > 2.0 * o.segment_s:
            try:
                state = self._state(d)
            except ValueError:  # outside the rigid model's domain (a tumbling tether): no plan from here
                state = None
                self.plans.append((k, False, 0, 0.0))
        else:
            state = None
        if state is not None:
            new = retrieval_plan(t, state, now, self.end_s, self.target_length, self.codec.tension_max, o,
                                 guess=self.plan)
            self.plans.append((k, new["converged"], new["iterations"], new["solve_s"]))
            if not new["converged"] and o.late_arrive_by_rad is not None:  # too late for the nominal arrival
                late = o.replace(arrive_by_rad=o.late_arrive_by_rad, late_arrive_by_rad=None)
                new = retrieval_plan(t, state, now, self.end_s, self.target_length, self.codec.tension_max, late,
                                     guess=self.plan)
                self.plans.append((k, new["converged"], new["iterations"], new["solve_s"]))
            if new["converged"]:
                self.plan = new
        if self.plan is None:
            return self._fallback.controls(obs)
        p = self.plan
        j = int(np.clip(np.searchsorted(p["times"], now + 0.5 * self.control_dt) - 1, 0, p["controls"].shape[1] - 1))
        current, tension = float(p["controls"][0, j]), float(p["controls"][1, j])
        lam, lam_rate = float(d["range"]) / lf, float(d["range_rate"]) / (lf * w)
        mass = t.subsatellite_mass + t.linear_density * float(d["range"])
        tension += length_tracking_correction(mass, lf, w, lam - np.interp(now, p["times"], p["states"][4]),
                                              lam_rate - np.interp(now, p["times"], p["states"][5]),
                                              o.tracking_bandwidth, o.tracking_damping)
        floor = o.tracking_tension_floor * self.codec.equilibrium_tension(max(float(d["range"]), 1e-9))
        return current, min(max(tension, floor, MIN_TENSION_N), self.codec.tension_max)

    def action(self, obs) -> np.ndarray:
        """The action (float32) for one observation vector (advances the clock)."""
        current, tension = self.controls(obs)
        return self._fallback._encode(obs, current - self.mission_current, tension)

    def predict(self, observation, state=None, episode_start=None, deterministic: bool = True):
        """SB3 interface for one environment: ``(action, state)``; an ``episode_start`` that is set resets the clock."""
        obs = np.asarray(observation, dtype=float)
        if obs.ndim > 1 and obs.shape[0] != 1:
            raise ValueError(f"RecedingHorizonRetrieval keeps one episode's clock: it takes one observation, "
                             f"got shape {obs.shape}")
        if episode_start is not None and bool(np.any(episode_start)) and self.step > 0:
            self.reset()
        a = self.action(obs.reshape(-1))
        return (a[None] if obs.ndim > 1 else a), state

    def __call__(self, observation):
        return self.predict(observation)[0]

