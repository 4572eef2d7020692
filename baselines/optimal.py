"""Optimal-control bounds on the rigid-rod model: what full knowledge of the state and the field allows.

A learned agent or a feedback law is judged against the best *open-loop* control history that
the rigid model (Section II.A, Eqs. 1-14, Eq. 13 with the sign corrected as in the physics notes)
admits from the same initial state, under the same actuator limits: if an agent's cost is far
above this value, the agent is poor; if it is close, nothing can do much better.

Method: direct multiple shooting (CasADi, IPOPT).

* Time is the nondimensional ``tau = w t`` of Eqs. 1-3 [rad]. The horizon is cut into segments
  of ``segment_s`` seconds (the last one shorter when the horizon is not a multiple); on each the
  controls are constant (current ``I`` [A]; the deployer tension ``T`` [N] when the reel is not
  locked), and the state is carried by ``substeps`` classical RK4 steps of the right-hand side
  of Eqs. 1-3, written here again in CasADi symbols from the paper (the numba kernels of
  :mod:`tether_env.sim.rigid` are not called): the mass parameters of Eqs. 4-5, the generalized
  forces of Eq. 12 and of Eq. 13 with the corrected sign
  ``Q_phi = +(I l^2/2)(B_y cos theta - B_x sin theta)``, uniform current ``I* = I`` (Eq. 14).
* Field at the mother satellite: the non-tilted dipole of Eqs. 21-23 (``f = u0 + tau``) or the
  tilted dipole with Earth rotation of the physics notes, section 3, as ``TetherParams.dipole``
  says.
* Decision variables: the state at every segment boundary and the controls of every segment;
  the state continuity across boundaries is an equality constraint. The libration costs
  ``J_theta = 1/2 int theta^2 d tau`` and ``J_phi = 1/2 int phi^2 d tau`` (Eqs. 43-44) are
  integrated by the same RK4 steps as quadratures; ``J_I = 1/2 int I^2 d tau`` (Eq. 46) is exact
  for piecewise-constant currents: ``1/2 sum_k I_k^2 h_k``.

What the number means. IPOPT returns a *local* optimum of a nonconvex problem, and the controls are
restricted to be piecewise constant, so the value is an achievable cost (the controls are replayed
through :class:`tether_env.sim.rigid.RigidSimulator` and give it back), an upper estimate of the true
optimum. That it is close to the optimum is checked, not assumed: the solve is restarted from
several initial guesses (zero current, the reference law's history, the history plus noise) and
the segments are refined (60 s -> 30 s); the results state how much the value moves
(:func:`stationkeeping_study`). It is warm-started from the reference law's own control history
averaged over each segment, and never returned worse than that starting point, so the bound is
never above the reference law's piecewise-constant version.

Tasks:

* :func:`stationkeeping_bound` -- Case 2 (reel locked, current only, ``|I| <= current_limit``):
  minimise ``J_theta + J_phi`` over the episode subject to ``J_I <= `` a budget, by default the
  ``J_I`` the reference law (:class:`baselines.policy.ReferenceController` on
  :class:`tether_env.sim.rigid.RigidSimulator`, control every 1 s, as ``baselines/reproduce.py`` runs
  it) spends from the same initial state.
* :func:`retrieval_bound` -- Case 3 retrieval (tension and current): the least time to reach
  the target length (0.4 km), or the least length after a fixed horizon, with
  ``|theta|, |phi| <= angle_limit`` at the segment boundaries, ``T`` in ``[0, T_max]``,
  ``|I| <= I_max`` and the deployer's reel-speed limit.

Both are built on :class:`ShootingProblem`, which takes any objective and constraints on the node
states, the controls (optionally held over several nodes) and (optionally free) horizon.

The benchmark's bounds (:func:`task_bound`, one per task and held-out seed; ``agents.evaluate
--task`` reads them from ``data/bounds/bounds_<task>.json``):

* The episode is the one ``tether_env.env.make_env(task).reset(seed)`` starts: its initial
  state (read from the reset's info) and its system (``env.unwrapped.sim.tether``, drawn by the
  reset for ``robust_stationkeeping``), the policies' control ranges (the total current
  ``mission + [-I_max, I_max]`` within ``+-I_max``; the tension channel's ``[0, 34.9 N]``) and
  its horizon (the env's steps). Full knowledge: no sensor noise, no actuator lag.
* Nodes at the environment's samples (every ``control_dt``) and controls held one control step
  (60 s for the current-only tasks, 10 s for the deployment: the bound optimises over exactly the
  controls the agents have, and the reference's own commands are a point of it), so ``J_theta``,
  ``J_phi`` and ``J_I`` are the environment's own trapezoids on its samples. The minimum-time
  retrieval has equal free-length segments of about 60 s (:func:`retrieval_bound`).
* Objectives and constraints follow the task (:func:`task_bound`): least ``J_theta + J_phi``
  within the reference's ``J_I`` on that seed (stationkeeping, robust_stationkeeping,
  deployment), most drag impulse ``-int F_y dt`` (electrodynamic), least time to 0.44 km
  (retrieval); the success conditions the reference met on the seed hold at the nodes.
* Checks per seed: the solution replayed in the task's environment on the rigid model gives the
  optimiser's costs back (``replay_error``; the reel tasks' length, unstable open loop as
  ``exp(sqrt(3) w t)``, is tracked by a small feedback, :func:`controls_policy`); never worse than
  its warm start when that is feasible; on a few seeds other warm starts and a finer hold
  (:func:`trust_checks`). The controls replayed on the flexible model are reported as information.

Replay tolerance (``REPLAY_RTOL`` = 1e-4, relative): measured differences between CasADi's costs
and the replay on :class:`tether_env.sim.rigid.RigidSimulator` (RK4 at <= 0.85 s, trapezoid on 1 s
samples) are ~1e-9 for the Case 2 bounds over 20 rad and ~2e-5 for the minimum-time retrieval
(segments of ~44 s, RK4 steps of ~5 s, down to 0.4 km). With the benchmark's 60 s retrieval
segments (RK4 steps of ~6.7 s) the final length differs by up to 1.5e-4 (7 cm at 0.44 km; 9 of 50
seeds above 1e-4): the optimiser's RK4 step, measured on seed 1000047 -- halving it gives 4.2e-5
and moves the time to target by 5e-6 relative. The retrieval's final length is therefore held to
``RETRIEVAL_LENGTH_RTOL`` = 2e-4 (0.1 m, against the 40 m tolerance of the task).

Commands (the measurements of the four Case 2 initial states, with the checks; the benchmark's
bounds of one task, ``--backend ray`` to fan out on a cluster)::

    nice -n 19 python -m baselines.optimal [--retrieval] [--quick] [--out FILE.json]
    nice -n 19 python -m baselines.optimal --task NAME --seeds 50 --checks 3 --out data/bounds/bounds_NAME.json
"""
from __future__ import annotations

import argparse
import json
import math
import os
import time
from dataclasses import dataclass, field

import numpy as np

from tether_env.paths import BOUNDS_DIR, PROJECT_DIR
from tether_env.sim.params import DEFAULT_CONTROL_DT, InitialConditions, NumericsParams, TetherParams, check_real

N_STATE = 6  # [theta, theta', phi, phi', lambda, lambda']
DEFAULT_SUBSTEP_RAD = 0.01  # largest RK4 step inside a segment [rad of w t] (8.5 s for Table 1)
WARM_STARTS = ("reference", "zero", "reference+noise")
REPLAY_RTOL = 1e-4  # relative agreement demanded between CasADi's costs and the replay's
RETRIEVAL_LENGTH_RTOL = 2e-4  # the minimum-time retrieval's final length (60 s segments: see above)


def _casadi():
    try:
        import casadi
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("baselines.optimal needs CasADi: pip install 'casadi>=3.6' (extra 'optimal')") from exc
    return casadi


# ------------------------------------------------------------------------------------------------
# the model in CasADi symbols
# ------------------------------------------------------------------------------------------------
def field_expr(ca, tau, tether: TetherParams):
    """Field at the mother satellite ``(B_x, B_y, B_z)`` [T] at ``tau = w t`` (CasADi expressions).

    ``"nontilted"``: Eqs. 21-23 with ``f = u0 + tau``. ``"tilted"``: the physics notes, section 3,
    with ``u = u0 + tau`` and the pole's right ascension ``a_m = a_m0 + (w_E / w) tau``.
    """
    b0 = tether.field_scale
    inc = math.radians(tether.inclination_deg)
    u = math.radians(tether.initial_latitude_argument_deg) + tau
    if tether.dipole == "nontilted":
        return -2.0 * b0 * ca.sin(u) * math.sin(inc), b0 * ca.cos(u) * math.sin(inc), b0 * math.cos(inc) + 0.0 * tau
    b = math.radians(tether.dipole_tilt_deg)
    da = (math.radians(tether.dipole_right_ascension_deg) + tether.earth_rotation_rate / tether.orbit_rate * tau
          - math.radians(tether.node_deg))
    p = math.sin(b) * ca.cos(da)
    q = math.cos(b) * math.sin(inc) + math.sin(b) * math.cos(inc) * ca.sin(da)
    return (-2.0 * b0 * (p * ca.cos(u) + q * ca.sin(u)), b0 * (-p * ca.sin(u) + q * ca.cos(u)),
            b0 * (math.cos(b) * math.cos(inc) - math.sin(b) * math.sin(inc) * ca.sin(da)))


def rigid_rhs_expr(ca, x, current, tension, tau, tether: TetherParams, locked: bool):
    """``d x / d tau`` of Eqs. 1-3 (CasADi), ``x = [theta, theta', phi, phi', lambda, lambda']``.

    ``current`` [A], ``tension`` [N] (ignored when ``locked``: then ``lambda'' = 0``). The
    generalized forces divided by ``(m2 + m_t/3) l^2 w^2`` (Eqs. 1-2), with ``l = lambda L_f``:

        Q_theta / (..) = I/2 cos phi [sin phi (B_x cos theta + B_y sin theta) - B_z cos phi] / ((m2 + m_t/3) w^2)
        Q_phi   / (..) = +I/2 (B_y cos theta - B_x sin theta) / ((m2 + m_t/3) w^2)        (Eq. 13 corrected)

    ``u = T / ((m2 + m_t) L_f w^2)`` in Eq. 3; ``m_t = rho lambda L_f`` (Eq. 5); Gammas of Eq. 4.
    """
    th, thd, ph, phd, lam, lamd = (x[k] for k in range(N_STATE))
    m2 = tether.subsatellite_mass
    lf = tether.full_length
    w2 = tether.orbit_rate ** 2
    mt = tether.linear_density * lf * lam
    g1 = (m2 + mt / 2.0) / (m2 + mt / 3.0)
    g2 = mt / (2.0 * (m2 + mt))
    g3 = (m2 + mt / 2.0) / (m2 + mt)
    bx, by, bz = field_expr(ca, tau, tether)
    st, ct, sp, cp = ca.sin(th), ca.cos(th), ca.sin(ph), ca.cos(ph)
    scale = 0.5 * current / ((m2 + mt / 3.0) * w2)  # (I l^2 / 2) / ((m2 + m_t/3) l^2 w^2)
    q_th = scale * cp * (sp * (bx * ct + by * st) - bz * cp)
    q_ph = scale * (by * ct - bx * st)
    ratio = lamd / lam
    thdd = 2.0 * (thd + 1.0) * (phd * sp / cp - g1 * ratio) - 3.0 * st * ct + q_th / (cp * cp)  # Eq. 1
    phdd = -2.0 * g1 * ratio * phd - ((thd + 1.0) ** 2 + 3.0 * ct * ct) * sp * cp + q_ph  # Eq. 2
    if locked:
        lamdd = 0.0 * lam
    else:
        u = tension / ((m2 + mt) * lf * w2)
        bracket = phd * phd + (thd + 1.0) ** 2 * cp * cp + 3.0 * ct * ct * cp * cp - 1.0
        lamdd = -g2 * lamd * lamd / lam + g3 * lam * bracket - u  # Eq. 3
    return ca.vertcat(thd, thdd, phd, phdd, lamd, lamdd)


def segment_function(tether: TetherParams, locked: bool, substeps: int, impulse: bool = False):
    """CasADi ``F(x0, u, tau0, h) -> (x1, J_theta, J_phi[, impulse_y])`` over one segment of ``h`` rad.

    ``u = [I]`` (locked reel) or ``[I, T]`` [A, N], held constant; ``substeps`` RK4 steps of
    ``h / substeps``; the field is evaluated at each stage time. ``J_theta``, ``J_phi`` are the
    segment's ``1/2 int theta^2 d tau`` and ``1/2 int phi^2 d tau`` (RK4 quadratures). With
    ``impulse``, also ``impulse_y = int F_y dt`` [N s], the along-track component of the Lorentz
    resultant ``F = I l (t x B)`` on the rod (``t = (cos theta cos phi, sin theta cos phi, sin phi)``,
    ``l = lambda L_f``) over the segment, by the same quadrature; ``-impulse_y`` is the drag impulse.
    """
    ca = _casadi()
    nu = 1 if locked else 2
    x0 = ca.SX.sym("x0", N_STATE)
    u = ca.SX.sym("u", nu)
    tau0 = ca.SX.sym("tau0")
    h = ca.SX.sym("h")
    current = u[0]
    tension = 0.0 if locked else u[1]
    lf_over_w = tether.full_length / tether.orbit_rate

    def f(xa, tau):
        x = xa[:N_STATE]
        dx = rigid_rhs_expr(ca, x, current, tension, tau, tether, locked)
        if not impulse:
            return ca.vertcat(dx, 0.5 * x[0] ** 2, 0.5 * x[2] ** 2)
        bx, _, bz = field_expr(ca, tau, tether)
        fy = current * x[4] * (ca.sin(x[2]) * bx - ca.cos(x[0]) * ca.cos(x[2]) * bz)  # per L_f; dt = d tau / w
        return ca.vertcat(dx, 0.5 * x[0] ** 2, 0.5 * x[2] ** 2, lf_over_w * fy)

    nq = 3 if impulse else 2
    xa = ca.vertcat(x0, ca.DM.zeros(nq))
    dt = h / substeps
    for k in range(substeps):
        t = tau0 + k * dt
        k1 = f(xa, t)
        k2 = f(xa + 0.5 * dt * k1, t + 0.5 * dt)
        k3 = f(xa + 0.5 * dt * k2, t + 0.5 * dt)
        k4 = f(xa + dt * k3, t + dt)
        xa = xa + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    outs = [xa[:N_STATE], xa[N_STATE], xa[N_STATE + 1]]
    names = ["x1", "J_theta", "J_phi"]
    if impulse:
        outs.append(xa[N_STATE + 2])
        names.append("impulse_y")
    return ca.Function("segment", [x0, u, tau0, h], outs, ["x0", "u", "tau0", "h"], names)


def segment_times(horizon_s: float, segment_s: float) -> np.ndarray:
    """Segment boundaries [s]: ``0, segment_s, 2 segment_s, ..., horizon_s`` (the last one shorter)."""
    n_full = int(math.floor(horizon_s / segment_s + 1e-9))
    times = [k * segment_s for k in range(n_full + 1)]
    if horizon_s - times[-1] > 1e-6 * segment_s:
        times.append(horizon_s)
    else:
        times[-1] = horizon_s
    return np.asarray(times, dtype=float)


def initial_state_array(initial: InitialConditions) -> np.ndarray:
    return np.array([initial.theta, initial.theta_rate, initial.phi, initial.phi_rate, initial.length_ratio,
                     initial.length_ratio_rate], dtype=float)


# ------------------------------------------------------------------------------------------------
# the shooting problem
# ------------------------------------------------------------------------------------------------
class ShootingProblem:
    """Direct multiple shooting on the rigid model with piecewise-constant controls.

    Args:
        tether: system parameters (orbit rate, masses, field, limits) [SI].
        initial: initial state (Table 1 notation).
        times: segment boundaries [s], increasing from 0 (:func:`segment_times`). With
            ``free_time`` they fix the number of segments and their relative lengths only.
        locked: reel locked (``lambda' = 0``, controls ``[I]``) or tension-driven (``[I, T]``).
        substeps: RK4 steps per segment, one number or one per segment; default
            ``ceil(longest segment in rad / 0.01)`` (with ``free_time``, the longest segment that
            ``max_duration_rad`` allows).
        free_time: the horizon is a decision variable ``T`` [rad of ``w t``], within
            ``(0, max_duration_rad]``; segment ``k`` lasts ``T (t_{k+1} - t_k) / t_N``.
        max_duration_rad: upper bound on ``T`` (``free_time`` only; default the horizon of ``times``).
        control_index: for each of the ``N`` segments, the control column acting on it
            (non-decreasing integers from 0, every column used): several consecutive shooting
            segments can share one held control (nodes every ``control_dt``, controls held for a
            multiple of it). Default: one column per segment.
        mission_current: current [A] that ``J_I`` does not count: ``J_I`` is that of ``I - mission_current``
            (row 0 of ``U`` is the total current flowing).
        current_weights: the ``d tau`` [rad] weighting each column's ``(I - mission_current)^2`` in
            ``J_I = 1/2 sum_c w_c (I_c - mission_current)^2``; default the column's duration (exact for
            the zero-order hold).

    After construction: ``X`` (6 x (N+1) node states), ``U`` (nu x C controls, ``C`` columns) and,
    with ``free_time``, ``T`` are CasADi MX symbols; ``J_theta``, ``J_phi`` (RK4 quadratures),
    ``J_theta_nodes``, ``J_phi_nodes`` (trapezoid on the nodes, as the environment's metrics are
    computed from its samples), ``J_I`` the cost expressions (rad^2 rad, A^2 rad) and
    ``impulse_y`` the along-track Lorentz impulse ``int F_y dt`` [N s]. Bounds on nodes and
    controls are the arrays ``lbx_X``, ``ubx_X`` (6 x (N+1)), ``lbx_U``, ``ubx_U`` (nu x C),
    ``T_bounds``; add general constraints with :meth:`add_constraint` and solve with :meth:`solve`.
    """

    def __init__(self, tether: TetherParams, initial: InitialConditions, times, locked: bool,
                 substeps: int | None = None, free_time: bool = False, max_duration_rad: float | None = None,
                 control_index=None, mission_current: float = 0.0, current_weights=None):
        ca = _casadi()
        self.ca = ca
        self.tether = tether
        self.initial = initial
        self.locked = bool(locked)
        self.free_time = bool(free_time)
        self.times = np.asarray(times, dtype=float)
        w = tether.orbit_rate
        self.tau = self.times * w
        self.h = np.diff(self.tau)
        self.n = len(self.h)
        self.nu = 1 if self.locked else 2
        if control_index is None:
            control_index = np.arange(self.n)
        control_index = np.asarray(control_index, dtype=int)
        if (control_index.shape != (self.n,) or control_index[0] != 0 or np.any(np.diff(control_index) < 0)
                or np.any(np.diff(control_index) > 1)):
            raise ValueError(f"control_index must hold {self.n} non-decreasing column numbers from 0 without gaps")
        self.control_index = control_index
        self.nc = int(control_index[-1]) + 1
        self.identity_controls = bool(self.nc == self.n)
        self.mission_current = float(mission_current)
        self.fractions = self.h / self.tau[-1]
        if max_duration_rad is None:
            max_duration_rad = float(self.tau[-1])
        self.T_bounds = (1e-6 * max_duration_rad, float(max_duration_rad)) if self.free_time else None
        longest = float(np.max(self.fractions)) * max_duration_rad if self.free_time else float(np.max(self.h))
        if substeps is None:
            substeps = max(1, int(math.ceil(longest / DEFAULT_SUBSTEP_RAD - 1e-9)))
        per_segment = np.broadcast_to(np.asarray(substeps, dtype=int), (self.n,)).copy()
        if np.any(per_segment < 1):
            raise ValueError("substeps must be >= 1 (an integer, or one per segment)")
        self.substeps_per_segment = per_segment
        self.substeps = int(per_segment.max())
        self._segments = {int(k): segment_function(tether, self.locked, int(k), impulse=True)
                          for k in np.unique(per_segment)}
        self.segment = self._segments[self.substeps]
        self.X = ca.MX.sym("X", N_STATE, self.n + 1)
        self.U = ca.MX.sym("U", self.nu, self.nc)
        if self.free_time:
            self.T = ca.MX.sym("T")
            h_row = self.T * ca.DM(self.fractions).T
            tau_row = self.T * ca.DM(np.concatenate([[0.0], np.cumsum(self.fractions)[:-1]])).T
        else:
            self.T = None
            h_row = ca.DM(self.h).T
            tau_row = ca.DM(self.tau[:-1]).T
        u_seg = self.U if self.identity_controls else self.U[:, [int(c) for c in control_index]]
        # one mapped segment function per run of segments with the same number of RK4 substeps
        runs = np.flatnonzero(np.r_[True, np.diff(per_segment) != 0, True])
        pieces = []
        for a, b in zip(runs[:-1], runs[1:]):
            fmap = self._segments[int(per_segment[a])].map(int(b - a))
            cols = slice(int(a), int(b))
            pieces.append(fmap(self.X[:, cols], u_seg[:, cols], tau_row[:, cols], h_row[:, cols]))
        x1, jth, jph, imp = (ca.horzcat(*[pc[i] for pc in pieces]) for i in range(4))
        self.defects = x1 - self.X[:, 1:]
        self.J_theta = ca.sum2(jth)
        self.J_phi = ca.sum2(jph)
        self.impulse_y = ca.sum2(imp)
        th2 = self.X[0, :] ** 2
        ph2 = self.X[2, :] ** 2
        self.J_theta_nodes = 0.25 * ca.sum2((th2[:-1] + th2[1:]) * h_row)
        self.J_phi_nodes = 0.25 * ca.sum2((ph2[:-1] + ph2[1:]) * h_row)
        if current_weights is None:
            col = np.zeros((self.n, self.nc))
            col[np.arange(self.n), control_index] = 1.0
            w_row = h_row @ ca.DM(col)
        else:
            cw = np.asarray(current_weights, dtype=float)
            if cw.shape != (self.nc,) or self.free_time:
                raise ValueError(f"current_weights must hold {self.nc} weights [rad] (fixed horizon only)")
            w_row = ca.DM(cw).T
        self.J_I = 0.5 * ca.sum2((self.U[0, :] - self.mission_current) ** 2 * w_row)
        self._current_weights = None if current_weights is None else np.asarray(current_weights, dtype=float)
        self._evaluate = None
        self._g = []
        self._lbg = []
        self._ubg = []
        self.x0 = initial_state_array(initial)
        if self.locked:
            self.x0[5] = 0.0  # the reel is locked: lambda' = 0 (as RigidSimulator does)
        # bounds on the decision variables: the initial node fixed, lambda > 0 elsewhere
        self.lbx_X = np.full((N_STATE, self.n + 1), -np.inf)
        self.ubx_X = np.full((N_STATE, self.n + 1), np.inf)
        self.lbx_X[:, 0] = self.ubx_X[:, 0] = self.x0
        self.lbx_X[4, 1:] = 1e-3  # lambda > 0 (Eqs. 1-3 are singular at zero length)
        if self.locked:  # the length does not move
            self.lbx_X[4, :] = self.ubx_X[4, :] = self.x0[4]
            self.lbx_X[5, :] = self.ubx_X[5, :] = 0.0
        ilim = tether.current_limit
        self.lbx_U = np.full((self.nu, self.nc), -ilim)
        self.ubx_U = np.full((self.nu, self.nc), ilim)
        if not self.locked:
            self.lbx_U[1, :] = 0.0
            self.ubx_U[1, :] = tether.tension_limit

    # -- constraints ---------------------------------------------------------------------------
    def add_constraint(self, expr, low, high):
        """``low <= expr <= high`` (``expr`` a CasADi expression in ``X``, ``U``, ``T``; bounds broadcast)."""
        expr = self.ca.vec(expr)
        self._g.append(expr)
        self._lbg.append(np.broadcast_to(np.asarray(low, float), (expr.numel(),)).copy())
        self._ubg.append(np.broadcast_to(np.asarray(high, float), (expr.numel(),)).copy())

    # -- numerical helpers ---------------------------------------------------------------------
    def grid(self, horizon_rad: float | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Segment start times and lengths [rad] (for a horizon ``horizon_rad`` with ``free_time``)."""
        if not self.free_time or horizon_rad is None:
            return self.tau[:-1], self.h
        h = horizon_rad * self.fractions
        return np.concatenate([[0.0], np.cumsum(h)[:-1]]), h

    def rollout(self, controls, horizon_rad: float | None = None) -> tuple[np.ndarray, float, float]:
        """Node states (6 x (N+1)), ``J_theta``, ``J_phi`` of a control history (nu x C) with CasADi's RK4."""
        r = self.rollout_full(controls, horizon_rad)
        return r["states"], r["J_theta"], r["J_phi"]

    def rollout_full(self, controls, horizon_rad: float | None = None) -> dict:
        """Single shooting of a control history (nu x C) with CasADi's RK4: a dict of ``states``
        (6 x (N+1)), ``J_theta``, ``J_phi`` (quadratures), ``J_theta_nodes``, ``J_phi_nodes``
        (trapezoid on the nodes), ``impulse_y`` [N s] and ``J_I``; costs are ``inf`` (and the last
        sound state is held) when the run diverges."""
        controls = np.asarray(controls, dtype=float).reshape(self.nu, self.nc)
        tau0, h = self.grid(horizon_rad)
        xs = np.empty((N_STATE, self.n + 1))
        xs[:, 0] = self.x0
        jth = jph = imp = 0.0
        for k in range(self.n):
            seg = self._segments[int(self.substeps_per_segment[k])]
            x1, a, b, c = seg(xs[:, k], controls[:, self.control_index[k]], tau0[k], h[k])
            xs[:, k + 1] = np.asarray(x1).ravel()
            jth += float(a)
            jph += float(b)
            imp += float(c)
            if not np.all(np.isfinite(xs[:, k + 1])) or xs[4, k + 1] <= 0.0:
                xs[:, k + 1:] = xs[:, [k]]  # a diverging guess: hold the last sound state
                jth = jph = imp = math.inf
                break
        th2, ph2 = xs[0] ** 2, xs[2] ** 2
        out = {"states": xs, "J_theta": jth, "J_phi": jph, "impulse_y": imp,
               "J_theta_nodes": 0.25 * float(np.sum((th2[:-1] + th2[1:]) * h)),
               "J_phi_nodes": 0.25 * float(np.sum((ph2[:-1] + ph2[1:]) * h)),
               "J_I": self.current_cost(controls, horizon_rad)}
        if not math.isfinite(jth):
            out["J_theta_nodes"] = out["J_phi_nodes"] = math.inf
        return out

    def evaluate(self, controls, states) -> dict:
        """The costs of a multiple-shooting point (controls nu x C, node states 6 x (N+1)) and its defects.

        Returns ``J_theta_nodes``, ``J_phi_nodes`` (trapezoid on the nodes), ``J_theta``, ``J_phi``,
        ``impulse_y`` (quadratures from each node), ``J_I`` and ``max_defect`` (largest
        ``|F(X_k, U_k) - X_{k+1}|`` over the segments, nondimensional state units). Fixed horizon only.
        """
        ca = self.ca
        if self._evaluate is None:
            self._evaluate = ca.Function("evaluate", [self.X, self.U], [
                ca.mmax(ca.fabs(self.defects)) if self.n else ca.DM(0.0), self.J_theta_nodes, self.J_phi_nodes,
                self.J_theta, self.J_phi, self.impulse_y, self.J_I])
        vals = [float(v) for v in self._evaluate(np.asarray(states, dtype=float).reshape(N_STATE, self.n + 1),
                                                 np.asarray(controls, dtype=float).reshape(self.nu, self.nc))]
        keys = ("max_defect", "J_theta_nodes", "J_phi_nodes", "J_theta", "J_phi", "impulse_y", "J_I")
        out = dict(zip(keys, vals))
        out["states"] = np.asarray(states, dtype=float).reshape(N_STATE, self.n + 1)
        return out

    def column_weights(self, horizon_rad: float | None = None) -> np.ndarray:
        """The ``d tau`` [rad] each control column's squared control current is weighted with in ``J_I``."""
        if self._current_weights is not None:
            return self._current_weights
        return np.bincount(self.control_index, weights=self.grid(horizon_rad)[1], minlength=self.nc)

    def current_cost(self, controls, horizon_rad: float | None = None) -> float:
        """``J_I = 1/2 sum_c w_c (I_c - mission_current)^2`` [A^2 rad] of a control history (exact
        for the zero-order hold with the default weights)."""
        controls = np.asarray(controls, dtype=float).reshape(self.nu, self.nc)
        return 0.5 * float(np.sum((controls[0] - self.mission_current) ** 2 * self.column_weights(horizon_rad)))

    # -- solve ---------------------------------------------------------------------------------
    def solve(self, objective, guess_controls, ipopt_options: dict | None = None, guess_states=None,
              guess_horizon_rad: float | None = None):
        """Minimise ``objective`` from a guess (controls nu x C; node states by rollout unless given).

        Returns a dict: ``controls`` (nu x C), ``states`` (6 x (N+1)), ``horizon_rad``,
        ``objective``, ``J_theta``, ``J_phi``, ``J_I``, ``impulse_y``, ``status`` (IPOPT's return status),
        ``success``, ``iterations``, ``solve_s`` (wall-clock time of the NLP solve [s]),
        ``max_defect``.
        """
        ca = self.ca
        guess = np.clip(np.asarray(guess_controls, dtype=float).reshape(self.nu, self.nc), self.lbx_U, self.ubx_U)
        if guess_horizon_rad is None:
            guess_horizon_rad = float(self.tau[-1])
        if guess_states is None:
            xs, _, _ = self.rollout(guess, guess_horizon_rad)
        else:
            xs = np.asarray(guess_states, dtype=float).reshape(N_STATE, self.n + 1)
        xs = np.clip(xs, self.lbx_X, self.ubx_X)
        parts = [self.X, self.U] + ([self.T] if self.free_time else [])
        w = ca.veccat(*parts)
        g = ca.vertcat(ca.vec(self.defects), *self._g)
        lbg = np.concatenate([np.zeros(N_STATE * self.n), *self._lbg])
        ubg = np.concatenate([np.zeros(N_STATE * self.n), *self._ubg])
        lbx = [self.lbx_X.ravel(order="F"), self.lbx_U.ravel(order="F")]
        ubx = [self.ubx_X.ravel(order="F"), self.ubx_U.ravel(order="F")]
        w0 = [xs.ravel(order="F"), guess.ravel(order="F")]
        if self.free_time:
            lbx.append([self.T_bounds[0]])
            ubx.append([self.T_bounds[1]])
            w0.append([min(max(guess_horizon_rad, self.T_bounds[0]), self.T_bounds[1])])
        lbx, ubx, w0 = (np.concatenate(v) for v in (lbx, ubx, w0))
        opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.sb": "yes", "ipopt.max_iter": 3000,
                "ipopt.tol": 1e-10, "ipopt.acceptable_tol": 1e-8, "ipopt.mu_strategy": "adaptive"}
        opts.update({f"ipopt.{k}" if not k.startswith(("ipopt.", "print_time")) else k: v
                     for k, v in (ipopt_options or {}).items()})
        outputs = ca.Function("outputs", [w], [objective, self.J_theta, self.J_phi, self.J_I, self.impulse_y])
        solver = ca.nlpsol("shooting", "ipopt", {"x": w, "f": objective, "g": g}, opts)
        t0 = time.perf_counter()
        sol = solver(x0=w0, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
        solve_s = time.perf_counter() - t0
        stats = solver.stats()
        wopt = np.asarray(sol["x"]).ravel()
        nx = N_STATE * (self.n + 1)
        states = wopt[:nx].reshape((N_STATE, self.n + 1), order="F")
        controls = wopt[nx:nx + self.nu * self.nc].reshape((self.nu, self.nc), order="F")
        horizon = float(wopt[-1]) if self.free_time else float(self.tau[-1])
        obj, jth, jph, ji, imp = (float(v) for v in outputs(wopt))
        gval = np.asarray(sol["g"]).ravel()
        return {"controls": controls, "states": states, "horizon_rad": horizon, "objective": obj, "J_theta": jth,
                "J_phi": jph, "J_I": ji, "impulse_y": imp, "status": str(stats.get("return_status")),
                "success": bool(stats.get("success")), "iterations": int(stats.get("iter_count", -1)),
                "solve_s": solve_s, "max_defect": float(np.max(np.abs(gval[:N_STATE * self.n]))) if self.n else 0.0}


# ------------------------------------------------------------------------------------------------
# the reference law and the replay on the project's simulator
# ------------------------------------------------------------------------------------------------
def reference_run(task_name: str, initial: InitialConditions, tether: TetherParams, duration_s: float,
                  numerics: NumericsParams | None = None, control_dt: float = DEFAULT_CONTROL_DT) -> dict:
    """The reference law on :class:`tether_env.sim.rigid.RigidSimulator`, as ``baselines/reproduce.py`` runs it.

    :class:`baselines.policy.ReferenceController` with the task's Table 1 gains, no wave
    absorption, ``length_rate_source="reel"``, a decision every ``control_dt`` [s] for
    ``round(duration_s / control_dt)`` steps. The current recorded at sample ``k`` is the one
    applied over the interval that ends there (the first sample carries the first command).

    Returns ``{"history", "applied_current" [A per interval], "applied_tension" [N or None per
    interval], "control_dt", "horizon_s", "costs"}``; ``costs`` from
    :func:`tether_env.sim.analysis.libration_costs` plus ``J_I_exact`` (``1/2 sum I^2 dtau`` of the
    zero-order hold) and ``status``.
    """
    from tether_env.sim.analysis import libration_costs
    from tether_env.sim.rigid import RigidSimulator

    from .mission_function import gains_for
    from .policy import ReferenceController

    sim = RigidSimulator(tether, numerics, initial)
    ctl = ReferenceController(tether, gains_for(task_name), wave_absorbing=False, length_rate_source="reel")
    n_steps = int(round(duration_s / control_dt))
    applied, tensions = [], []
    rows = [sim.measure()]
    m = rows[0]
    status = "ok"
    for _ in range(n_steps):
        c = ctl(m)
        applied.append(float(np.clip(c.current, -tether.current_limit, tether.current_limit)))
        tensions.append(None if c.tension is None else float(min(max(c.tension, 0.0), tether.tension_limit)))
        st = sim.advance(control_dt, c.current, c.tension)
        if not st.ok:
            status = st.reason
            break
        m = sim.measure()
        rows.append(m)
    from tether_env.sim.simulation import history_from_rows

    hist = history_from_rows(rows, sim.status)
    hist["current"] = np.array([applied[0] if applied else 0.0] + applied[: len(rows) - 1])
    costs = libration_costs(hist, tether.orbit_rate)
    costs["J_I_exact"] = 0.5 * float(np.sum(np.square(applied))) * control_dt * tether.orbit_rate
    costs["status"] = status
    return {"history": hist, "applied_current": np.asarray(applied), "applied_tension": tensions,
            "control_dt": control_dt, "horizon_s": n_steps * control_dt, "costs": costs}


def segment_average(values, control_dt: float, times) -> np.ndarray:
    """Average over each segment ``[times[k], times[k+1]]`` of a zero-order-hold signal.

    ``values[j]`` holds over ``[j dt, (j+1) dt)``; exact (the running integral is piecewise linear).
    """
    values = np.asarray(values, dtype=float)
    grid = np.arange(len(values) + 1) * control_dt
    cum = np.concatenate([[0.0], np.cumsum(values * control_dt)])
    c = np.interp(times, grid, cum)
    return np.diff(c) / np.diff(times)


def replay_rigid(controls, times, initial: InitialConditions, tether: TetherParams,
                 numerics: NumericsParams | None = None, locked: bool = True, record_dt: float = DEFAULT_CONTROL_DT) -> dict:
    """Replay piecewise-constant controls through :class:`tether_env.sim.rigid.RigidSimulator`.

    Args:
        controls: ``(nu, N)`` or ``(N,)``: the current [A] of each segment, and the tension [N]
            as a second row when the reel is not locked.
        times: the ``N + 1`` segment boundaries [s].
        initial, tether, numerics: the simulator's.
        locked: reel locked (``tension=None``) on every segment.
        record_dt: each segment is advanced in equal pieces of at most this [s], with the same
            control, and measured after each (the samples of the cost integrals).

    Returns ``{"history", "costs", "status", "final_state"}``: ``costs`` from
    :func:`tether_env.sim.analysis.libration_costs` (trapezoid on the samples) plus ``J_I_exact``
    (``1/2 sum I_k^2 h_k``) and ``final_length_m``.
    """
    from tether_env.sim.analysis import libration_costs
    from tether_env.sim.rigid import RigidSimulator
    from tether_env.sim.simulation import history_from_rows

    times = np.asarray(times, dtype=float)
    n = len(times) - 1
    controls = np.asarray(controls, dtype=float)
    controls = controls.reshape(1 if controls.ndim == 1 else controls.shape[0], n)
    sim = RigidSimulator(tether, numerics, initial)
    rows = [sim.measure()]
    cur = [float(controls[0, 0])]
    status = "ok"
    for k in range(n):
        dur = times[k + 1] - times[k]
        pieces = max(1, int(math.ceil(dur / record_dt - 1e-9)))
        tension = None if locked else float(controls[1, k])
        for _ in range(pieces):
            st = sim.advance(dur / pieces, float(controls[0, k]), tension)
            if not st.ok:
                status = st.reason
                break
            rows.append(sim.measure())
            cur.append(float(controls[0, k]))
        if status != "ok":
            break
    hist = history_from_rows(rows, sim.status)
    hist["current"] = np.asarray(cur)
    costs = libration_costs(hist, tether.orbit_rate)
    costs["J_I_exact"] = 0.5 * float(np.sum(controls[0] ** 2 * np.diff(times))) * tether.orbit_rate
    costs["final_length_m"] = float(hist["length"][-1])
    return {"history": hist, "costs": costs, "status": status, "final_state": sim.state.copy()}


# ------------------------------------------------------------------------------------------------
# results
# ------------------------------------------------------------------------------------------------
@dataclass
class BoundResult:
    """An optimal-control bound and the evidence that goes with it.

    Attributes:
        J_theta, J_phi: ``1/2 int theta^2 d(w t)``, ``1/2 int phi^2 d(w t)`` (Eqs. 43-44) of the
            optimal controls [rad^2 rad], from CasADi's RK4.
        J_I: ``1/2 int I^2 d(w t)`` (Eq. 46) [A^2 rad], exact for the piecewise-constant current.
        controls: ``(nu, N)``: current [A] per segment (row 0), tension [N] (row 1, when driven).
        times: ``N + 1`` segment boundaries [s].
        solve_s: wall-clock time of the IPOPT solve [s] (model building and replay excluded).
        replay_costs: the same costs from :func:`replay_rigid` (the project's simulator).
        status: IPOPT's return status (``"Solve_Succeeded"``, ...), with ``"; warm start kept"``
            appended when the optimiser ended above the warm start and the warm start was returned.
        current_budget: the ``J_I`` bound imposed [A^2 rad] (``None``: no budget).
        reference: the reference law's costs at 1 s (:func:`reference_run`), if it was run.
        warm_start: name of the initial guess; ``warm_start_costs`` its ``J_theta``, ``J_phi``,
            ``J_I`` (CasADi rollout) and ``objective``.
        objective: value of the minimised objective.
        states: node states ``(6, N + 1)`` (nondimensional, Table 1 notation).
        iterations, substeps: IPOPT iterations; RK4 steps per segment.
        extra: task-specific values (e.g. ``final_length_m`` for retrieval).
    """

    J_theta: float
    J_phi: float
    J_I: float
    controls: np.ndarray
    times: np.ndarray
    solve_s: float
    replay_costs: dict
    status: str
    current_budget: float | None = None
    reference: dict | None = None
    warm_start: str = "reference"
    warm_start_costs: dict = field(default_factory=dict)
    objective: float = float("nan")
    states: np.ndarray | None = None
    iterations: int = -1
    substeps: int = 0
    extra: dict = field(default_factory=dict)

    @property
    def J_phi_theta(self) -> float:
        """``J_theta + J_phi`` [rad^2 rad] (Eq. 45)."""
        return self.J_theta + self.J_phi

    @property
    def replay_error(self) -> float:
        """Largest relative difference of ``J_theta + J_phi``, ``J_theta``... between CasADi and the replay.

        Relative to ``max(|CasADi value|, 1e-12)`` for ``J_phi_theta`` and ``J_I``; for
        ``J_theta`` and ``J_phi`` separately relative to ``J_phi_theta`` (a small ``J_theta``
        carries no relative precision of its own).
        """
        r = self.replay_costs
        tot = max(abs(self.J_phi_theta), 1e-12)
        errs = [abs(r["J_phi_theta"] - self.J_phi_theta) / tot, abs(r["J_theta"] - self.J_theta) / tot,
                abs(r["J_phi"] - self.J_phi) / tot, abs(r["J_I_exact"] - self.J_I) / max(abs(self.J_I), 1e-12)]
        return float(max(errs))

    def summary(self) -> dict:
        """JSON-friendly numbers (no arrays)."""
        out = {"J_theta": self.J_theta, "J_phi": self.J_phi, "J_phi_theta": self.J_phi_theta, "J_I": self.J_I,
               "current_budget": self.current_budget, "objective": self.objective, "status": self.status,
               "solve_s": self.solve_s, "iterations": self.iterations, "segments": len(self.times) - 1,
               "segment_s": float(self.times[1] - self.times[0]) if len(self.times) > 1 else None,
               "substeps": self.substeps, "warm_start": self.warm_start, "warm_start_costs": self.warm_start_costs,
               "replay_costs": {k: v for k, v in self.replay_costs.items() if isinstance(v, (int, float, str))},
               "replay_error": self.replay_error, **self.extra}
        if self.reference is not None:
            out["reference"] = {k: v for k, v in self.reference.items() if isinstance(v, (int, float, str))}
        return out


# ------------------------------------------------------------------------------------------------
# input checks
# ------------------------------------------------------------------------------------------------
def _check_common(initial, tether, duration_rad, segment_s, substeps, max_duration=100.0):
    if not isinstance(initial, InitialConditions):
        raise ValueError(f"initial must be a tether_env.sim.params.InitialConditions, got {type(initial).__name__}")
    if not isinstance(tether, TetherParams):
        raise ValueError(f"tether must be a tether_env.sim.params.TetherParams, got {type(tether).__name__}")
    duration_rad = check_real("duration_rad", duration_rad, 0.0, max_duration, low_open=True)
    horizon_s = duration_rad / tether.orbit_rate
    segment_s = check_real("segment_s", segment_s, 1.0, horizon_s)
    if substeps is not None:
        if isinstance(substeps, bool) or not isinstance(substeps, (int, np.integer)) or not 1 <= substeps <= 1000:
            raise ValueError(f"substeps must be an integer in [1, 1000] or None, got {substeps!r}")
    return duration_rad, segment_s


def _admissible_current(controls, problem: "ShootingProblem", budget: float) -> np.ndarray:
    """``controls`` with the current scaled down (factor in (0, 1]) so that ``J_I <= budget`` exactly."""
    ji = problem.current_cost(controls)
    if ji > budget:
        controls = controls.copy()
        controls[0] *= math.sqrt(budget / ji) * (1.0 - 1e-12)
    return controls


def _guess(name_or_array, problem: ShootingProblem, ref_controls, noise_a: float, seed: int):
    """Initial control guess ``(nu, N)`` and its name."""
    if not isinstance(name_or_array, str):
        arr = np.asarray(name_or_array, dtype=float)
        if arr.size != problem.nu * problem.nc or not np.all(np.isfinite(arr)):
            raise ValueError(f"warm_start as an array must hold {problem.nu * problem.nc} finite numbers "
                             f"(controls per segment), got shape {arr.shape}")
        return arr.reshape(problem.nu, problem.nc), "array"
    if name_or_array not in WARM_STARTS:
        raise ValueError(f"warm_start must be one of {', '.join(repr(w) for w in WARM_STARTS)} or an array, "
                         f"got {name_or_array!r}")
    if name_or_array == "zero":
        g = np.zeros((problem.nu, problem.nc))
        if not problem.locked:
            g[1] = ref_controls[1] if ref_controls is not None else 0.0
        return g, "zero"
    g = np.array(ref_controls, dtype=float, copy=True)
    if name_or_array == "reference+noise":
        rng = np.random.default_rng(seed)
        g[0] = g[0] + noise_a * rng.standard_normal(problem.nc)
    return g, name_or_array


# ------------------------------------------------------------------------------------------------
# stationkeeping (Case 2)
# ------------------------------------------------------------------------------------------------
def stationkeeping_bound(initial: InitialConditions, tether: TetherParams | None = None, duration_rad: float = 20.0,
                         segment_s: float = 60.0, current_budget: float | None = None, warm_start="reference",
                         substeps: int | None = None, noise_a: float = 0.3, seed: int = 0,
                         numerics: NumericsParams | None = None, control_dt: float = DEFAULT_CONTROL_DT,
                         reference: dict | None = None, replay: bool = True,
                         ipopt_options: dict | None = None) -> BoundResult:
    """Least ``J_theta + J_phi`` the locked-reel rigid model allows with a current budget (Case 2).

    Minimise ``J_theta + J_phi = 1/2 int (theta^2 + phi^2) d(w t)`` (Eqs. 43-45) over the
    horizon, subject to Eqs. 1-3 (reel locked, ``lambda' = 0``), ``|I| <= tether.current_limit``
    and ``J_I = 1/2 int I^2 d(w t) <= current_budget`` (Eq. 46), with the current constant on
    segments of ``segment_s`` seconds.

    Args:
        initial: initial state (Table 1 notation; ``lambda'`` is set to 0: the reel is locked).
        tether: system (default Table 1).
        duration_rad: horizon in ``w t`` [rad], in (0, 100]; the horizon is
            ``round(duration_rad / w / control_dt) * control_dt`` seconds, the reference's.
        segment_s: control segment [s], in [1, horizon].
        current_budget: ``J_I`` bound [A^2 rad], ``>= 0``; ``None``: the ``J_I`` of the reference
            law from the same initial state (:func:`reference_run`, ``costs["J_I"]``);
            ``math.inf``: no budget, only ``|I| <= current_limit``.
        warm_start: ``"reference"`` (the reference law's current averaged over each segment),
            ``"zero"``, ``"reference+noise"`` (plus Gaussian noise of ``noise_a`` [A], ``seed``),
            or an array of ``N`` currents [A].
        substeps: RK4 steps per segment (default: steps of at most 0.01 rad).
        numerics: for the replay and the reference run (only the tumble angle matters).
        control_dt: the reference law's sampling interval [s].
        reference: a :func:`reference_run` result to reuse (same initial state and horizon).
        replay: replay the result through :class:`tether_env.sim.rigid.RigidSimulator`.
        ipopt_options: extra IPOPT options (``{"max_iter": 500}``...).

    Returns a :class:`BoundResult`. The optimiser's controls are clipped to their bounds and, if
    ``J_I`` exceeds the budget by IPOPT's tolerance (~1e-8 relative), scaled down to meet it
    exactly; the costs are those of a rollout of the returned controls. The result is compared with
    the warm start (evaluated on the same CasADi model): if it is not better, the warm start is
    returned and ``status`` says so.
    """
    tether = tether or TetherParams()
    duration_rad, segment_s = _check_common(initial, tether, duration_rad, segment_s, substeps)
    if current_budget is not None and not (isinstance(current_budget, (float, int)) and current_budget == math.inf):
        current_budget = check_real("current_budget", current_budget, 0.0)
    check_real("noise_a", noise_a, 0.0, 10.0)
    if isinstance(warm_start, str) and warm_start not in WARM_STARTS:
        raise ValueError(f"warm_start must be one of {', '.join(repr(w) for w in WARM_STARTS)} or an array, "
                         f"got {warm_start!r}")
    control_dt = check_real("control_dt", control_dt, 0.0, 600.0, low_open=True)
    w = tether.orbit_rate
    horizon_s = round(duration_rad / w / control_dt) * control_dt
    need_ref = current_budget is None or (isinstance(warm_start, str) and warm_start != "zero")
    if reference is None and need_ref:
        reference = reference_run("stationkeeping", initial, tether, horizon_s, numerics, control_dt)
    if current_budget is None:
        current_budget = float(reference["costs"]["J_I"])
    times = segment_times(horizon_s, segment_s)
    prob = ShootingProblem(tether, initial, times, locked=True, substeps=substeps)
    ref_controls = None
    if reference is not None:
        ref_controls = segment_average(reference["applied_current"], reference["control_dt"], times)[None, :]
    guess, guess_name = _guess(warm_start, prob, ref_controls, noise_a, seed)
    if current_budget < math.inf:
        prob.add_constraint(prob.J_I, -np.inf, current_budget)
    objective = prob.J_theta + prob.J_phi
    sol = prob.solve(objective, guess, ipopt_options)
    g_clip = np.clip(guess, prob.lbx_U, prob.ubx_U)
    if guess_name != "array":  # an averaged reference spends at most its budget (Jensen); keep it so
        g_clip = _admissible_current(g_clip, prob, current_budget)
    _, gth, gph = prob.rollout(g_clip)
    gi = prob.current_cost(g_clip)
    ws_costs = {"J_theta": gth, "J_phi": gph, "J_phi_theta": gth + gph, "J_I": gi, "objective": gth + gph}
    status = sol["status"]
    # The optimiser's point, made exactly admissible: controls clipped to their bounds (IPOPT
    # relaxes bounds by ~1e-8), the current scaled by a factor in (0, 1] if J_I exceeds the budget
    # by IPOPT's tolerance, and the costs evaluated by a rollout of these controls (single
    # shooting, so that states and costs belong to the returned controls even with defects left).
    controls = _admissible_current(np.clip(sol["controls"], prob.lbx_U, prob.ubx_U), prob, current_budget)
    states, jth, jph = prob.rollout(controls)
    ji = prob.current_cost(controls)
    if gi <= current_budget and jth + jph > gth + gph:  # never worse than a feasible warm start
        controls = g_clip
        states, jth, jph = prob.rollout(g_clip)
        ji = gi
        status += "; warm start kept"
    replay_costs = {}
    if replay:
        replay_costs = replay_rigid(controls, times, initial, tether, numerics, locked=True)["costs"]
    return BoundResult(J_theta=jth, J_phi=jph, J_I=ji, controls=controls, times=times, solve_s=sol["solve_s"],
                       replay_costs=replay_costs, status=status, current_budget=current_budget,
                       reference=None if reference is None else reference["costs"], warm_start=guess_name,
                       warm_start_costs=ws_costs, objective=jth + jph, states=states,
                       iterations=sol["iterations"], substeps=prob.substeps)


# ------------------------------------------------------------------------------------------------
# retrieval (Case 3): tension and current
# ------------------------------------------------------------------------------------------------
RETRIEVAL_OBJECTIVES = ("time", "final_length")


def reference_nodes(reference: dict, times, tether: TetherParams) -> np.ndarray:
    """The reference run's state ``(6, N + 1)`` at the segment boundaries ``times`` [s] (Table 1 notation).

    Linear interpolation of its 1 s samples (exact at whole seconds); after an early stop the
    last state is held.
    """
    h = reference["history"]
    w = tether.orbit_rate
    lf = tether.full_length
    cols = (h["theta"], h["theta_rate"] / w, h["phi"], h["phi_rate"] / w, h["length"] / lf, h["length_rate"] / (lf * w))
    return np.array([np.interp(times, h["time_s"], c) for c in cols])


def _retrieval_problem(tether, initial, times, angle_limit, target, vmax_nd, current_budget, substeps,
                       free_time=False, max_duration_rad=None, tension_max=None):
    prob = ShootingProblem(tether, initial, times, locked=False, substeps=substeps, free_time=free_time,
                           max_duration_rad=max_duration_rad)
    if tension_max is not None:
        prob.ubx_U[1, :] = tension_max
    for row in (0, 2):  # |theta|, |phi| <= angle_limit at every node after the first
        prob.lbx_X[row, 1:] = -angle_limit
        prob.ubx_X[row, 1:] = angle_limit
    prob.lbx_X[4, 1:] = target  # the length does not go below the target
    prob.lbx_X[5, 1:] = -vmax_nd  # the deployer's reel-speed limit
    prob.ubx_X[5, 1:] = vmax_nd
    if current_budget < math.inf:
        prob.add_constraint(prob.J_I, -np.inf, current_budget)
    return prob


def retrieval_bound(initial: InitialConditions | None = None, tether: TetherParams | None = None,
                    duration_rad: float = 20.0, segment_s: float = 60.0, objective: str = "time",
                    target_length_ratio: float | None = None, angle_limit_deg: float = 60.0,
                    reel_speed_limit: float | None = None, current_budget: float = math.inf,
                    warm_start="reference", substeps: int | None = None, numerics: NumericsParams | None = None,
                    control_dt: float = DEFAULT_CONTROL_DT, reference: dict | None = None, replay: bool = True,
                    ipopt_options: dict | None = None, tension_max: float | None = None) -> BoundResult:
    """Fastest or deepest retrieval the rigid model allows under libration limits (Case 3).

    Controls per segment: current ``|I| <= tether.current_limit`` [A] and deployer tension
    ``T`` in ``[0, tension_max]`` [N] (default ``tether.tension_limit``; Eq. 3,
    ``u = T / ((m2 + m_t) L_f w^2)``). At every segment boundary: ``|theta|, |phi| <= angle_limit_deg``, ``lambda >= target_length_ratio`` and
    ``|dl/dt| <= reel_speed_limit``; optionally ``J_I <= current_budget`` (Eq. 46).

    Objectives:

    * ``"final_length"``: minimise ``lambda`` at the end of the fixed horizon ``duration_rad``
      (it cannot go below the target; reaching it says the target is reachable in that time).
    * ``"time"``: minimise the time to reach ``lambda = target_length_ratio``. Solved in two
      stages: the mean length ``1/tau_f int lambda d tau`` over the fixed horizon is minimised
      first (which brings the length down as early as the limits allow); its first node at the
      target fixes the number of segments of the second stage, a free-horizon problem (segments
      of equal length ``T / N``, about ``segment_s``) with ``lambda_N = target`` and the time
      ``T`` minimised, warm-started from the first stage. If the first stage does not reach the
      target, its result is returned and ``status`` says so.

    Args:
        initial: initial state (default: the ``retrieval`` task's, {0, 0, 15 deg, 0, 1, 0}).
        tether: system (default Table 1).
        duration_rad: horizon (``"final_length"``) or longest allowed time (``"time"``) [rad of
            ``w t``], in (0, 100].
        segment_s: control segment [s], in [1, horizon].
        target_length_ratio: ``lambda`` target, in (0, initial lambda); default the task's 0.02 (0.4 km).
        angle_limit_deg: libration limit, in (0, 90] deg.
        reel_speed_limit: [m/s], > 0; default ``tether.reel_speed_limit``; ``math.inf``: none
            (the rigid simulator itself does not limit the reel speed).
        current_budget: ``J_I`` bound [A^2 rad], ``>= 0``; ``math.inf`` (default): none.
        warm_start: ``"reference"`` (the reference law's controls averaged over each segment and
            its states at the boundaries), ``"zero"`` (its tension, no current) or
            ``"reference+noise"``.
        substeps, numerics, control_dt, reference, replay, ipopt_options: as in
            :func:`stationkeeping_bound` (the reference is the ``retrieval`` task's law).
        tension_max: the largest deployer tension [N], in (0, ``tether.tension_limit``]; default
            ``tether.tension_limit`` (the benchmark passes its tension channel's top, 34.9 N).

    Returns a :class:`BoundResult` whose ``extra`` holds ``final_length_m``,
    ``time_to_target_s`` (first boundary at the target, ``None`` if not reached),
    ``reached_target`` and, after a replay, ``replay_final_length_m``, ``replay_max_theta_deg``,
    ``replay_max_phi_deg`` (largest angles over the 1 s samples, between the boundaries too).
    The reference's ``final_length_m`` and ``time_to_target_s`` are in ``reference``.
    """
    from tether_env.tasks import task as get_task

    spec = get_task("retrieval")
    initial = spec.initial if initial is None else initial
    tether = tether or TetherParams()
    duration_rad, segment_s = _check_common(initial, tether, duration_rad, segment_s, substeps)
    if objective not in RETRIEVAL_OBJECTIVES:
        raise ValueError(f"objective must be one of {', '.join(repr(o) for o in RETRIEVAL_OBJECTIVES)}, "
                         f"got {objective!r}")
    target = spec.target_length_ratio if target_length_ratio is None else target_length_ratio
    target = check_real("target_length_ratio", target, 0.0, initial.length_ratio, low_open=True, high_open=True)
    angle_limit = math.radians(check_real("angle_limit_deg", angle_limit_deg, 0.0, 90.0, low_open=True))
    if reel_speed_limit is None:
        reel_speed_limit = tether.reel_speed_limit
    if not (isinstance(reel_speed_limit, (float, int)) and reel_speed_limit == math.inf):
        reel_speed_limit = check_real("reel_speed_limit", reel_speed_limit, 0.0, low_open=True)
    if not (isinstance(current_budget, (float, int)) and current_budget == math.inf):
        current_budget = check_real("current_budget", current_budget, 0.0)
    if isinstance(warm_start, str) and warm_start not in WARM_STARTS:
        raise ValueError(f"warm_start must be one of {', '.join(repr(w) for w in WARM_STARTS)}, got {warm_start!r}")
    if not isinstance(warm_start, str):
        raise ValueError("warm_start must be one of 'reference', 'zero', 'reference+noise' for a retrieval")
    control_dt = check_real("control_dt", control_dt, 0.0, 600.0, low_open=True)
    tension_max = tether.tension_limit if tension_max is None else check_real(
        "tension_max", tension_max, 0.0, tether.tension_limit, low_open=True)
    w = tether.orbit_rate
    lf = tether.full_length
    vmax_nd = reel_speed_limit / (lf * w)
    horizon_s = round(duration_rad / w / control_dt) * control_dt
    if reference is None:
        reference = reference_run("retrieval", initial, tether, horizon_s, numerics, control_dt)
    ref_costs = dict(reference["costs"])
    ref_len = reference["history"]["length"]
    ref_costs["final_length_m"] = float(ref_len[-1])
    hit = np.nonzero(ref_len <= target * lf)[0]
    ref_costs["time_to_target_s"] = float(reference["history"]["time_s"][hit[0]]) if len(hit) else None
    times = segment_times(horizon_s, segment_s)
    prob = _retrieval_problem(tether, initial, times, angle_limit, target, vmax_nd, current_budget, substeps,
                              tension_max=tension_max)
    tensions = np.array([np.nan if t is None else t for t in reference["applied_tension"]], dtype=float)
    ref_controls = np.vstack([segment_average(reference["applied_current"], reference["control_dt"], times),
                              segment_average(np.nan_to_num(tensions), reference["control_dt"], times)])
    guess, guess_name = _guess(warm_start, prob, ref_controls, 0.3, 0)
    guess_states = reference_nodes(reference, times, tether)
    if objective == "final_length":
        stage_obj = prob.X[4, -1]
    else:  # mean length over the horizon: the first stage of the minimum-time problem
        stage_obj = prob.ca.sum2(0.5 * (prob.X[4, :-1] + prob.X[4, 1:]) * prob.ca.DM(prob.h).T) / float(prob.tau[-1])
    sol = prob.solve(stage_obj, guess, ipopt_options, guess_states=guess_states)
    status = sol["status"]
    solve_s = sol["solve_s"]
    iterations = sol["iterations"]
    final_prob, final_sol, final_times = prob, sol, times
    reached = np.nonzero(sol["states"][4] <= target * (1.0 + 1e-6))[0]
    if objective == "time":
        if len(reached) == 0:
            status += "; target not reached within duration_rad"
        else:
            n2 = int(reached[0])
            t_guess = float(prob.tau[n2])
            t2 = segment_times(float(times[n2]), float(times[n2]) / n2)  # n2 equal segments
            prob2 = _retrieval_problem(tether, initial, t2, angle_limit, target, vmax_nd, current_budget, substeps,
                                       free_time=True, max_duration_rad=min(duration_rad, 1.25 * t_guess),
                                       tension_max=tension_max)
            prob2.lbx_X[4, -1] = prob2.ubx_X[4, -1] = target
            sol2 = prob2.solve(prob2.T, sol["controls"][:, :n2], ipopt_options, guess_states=sol["states"][:, :n2 + 1],
                               guess_horizon_rad=t_guess)
            solve_s += sol2["solve_s"]
            iterations += sol2["iterations"]
            status = f"stage 1: {status}; stage 2: {sol2['status']}"
            if sol2["max_defect"] < 1e-6 and sol2["horizon_rad"] <= t_guess * (1.0 + 1e-9):
                final_prob, final_sol = prob2, sol2
                final_times = np.concatenate([[0.0], np.cumsum(prob2.grid(sol2["horizon_rad"])[1])]) / w
            else:  # the second stage did not improve on the first: keep the first, cut at the target
                status += "; stage 1 kept"
                final_sol = {**sol, "controls": sol["controls"][:, :n2], "states": sol["states"][:, :n2 + 1]}
                final_times = times[:n2 + 1]
    controls = np.array(final_sol["controls"], dtype=float, copy=True)
    controls[0] = np.clip(controls[0], -tether.current_limit, tether.current_limit)
    controls[1] = np.clip(controls[1], 0.0, tension_max)
    states = final_sol["states"]
    at_target = np.nonzero(states[4] <= target * (1.0 + 1e-6))[0]
    extra = {"objective_name": objective, "target_length_ratio": target, "angle_limit_deg": float(angle_limit_deg),
             "reel_speed_limit": reel_speed_limit, "final_length_m": float(states[4, -1] * lf),
             "reached_target": bool(len(at_target)),
             "time_to_target_s": float(final_times[at_target[0]]) if len(at_target) else None,
             "max_defect": final_sol["max_defect"]}
    replay_costs = {}
    if replay:
        rep = replay_rigid(controls, final_times, initial, tether, numerics, locked=False)
        replay_costs = rep["costs"]
        h = rep["history"]
        extra["replay_final_length_m"] = float(h["length"][-1])
        extra["replay_max_theta_deg"] = float(np.degrees(np.max(np.abs(h["theta"]))))
        extra["replay_max_phi_deg"] = float(np.degrees(np.max(np.abs(h["phi"]))))
        extra["replay_status"] = rep["status"]
    ji = 0.5 * float(np.sum(controls[0] ** 2 * np.diff(final_times))) * w
    return BoundResult(J_theta=final_sol["J_theta"], J_phi=final_sol["J_phi"], J_I=ji, controls=controls,
                       times=final_times, solve_s=solve_s, replay_costs=replay_costs, status=status,
                       current_budget=current_budget, reference=ref_costs, warm_start=guess_name,
                       objective=final_sol["objective"], states=states, iterations=iterations,
                       substeps=final_prob.substeps, extra=extra)


# ------------------------------------------------------------------------------------------------
# the benchmark's bounds: one per task and held-out seed
# ------------------------------------------------------------------------------------------------
BENCHMARK_SEGMENT_S = 60.0  # control hold of the bounds [s]: the current-only tasks' control_dt, 6 of the reel tasks'
BOUND_NAME = "optimal_rigid"  # the bound's row in agents.evaluate
DATA_DIR = BOUNDS_DIR  # the shipped bounds (tether_env.paths)
ANGLE_MARGIN = 1e-6  # rad: node constraints are imposed this far inside the success criterion's angle limits
LENGTH_MARGIN = 1e-3  # m: and this far inside its length tolerance
FEASIBILITY_TOL = 1e-7  # rad (angles) and relative (length, J_I): what a rollout may exceed a limit by
HISTORY_KEYS = ("time_s", "theta", "phi", "theta_rate", "phi_rate", "length", "length_rate", "current",
                "control_current", "tension", "deflection", "impulse")
BOUND_METRICS = ("J_theta", "J_phi", "J_phi_theta", "J_I", "max_angle_deg", "final_angle_deg", "final_length_m",
                 "time_to_target_rad", "drag_impulse_Ns")


def bound_data_path(task_name: str) -> str:
    """Where the shipped bounds of ``task_name`` live: ``data/bounds/bounds_<task>.json``."""
    return os.path.join(DATA_DIR, f"bounds_{task_name}.json")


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
    from tether_env.env import make_env
    from tether_env.tasks import task as get_task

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
    from tether_env.core.envstep import map_action
    from tether_env.tasks import episode_metrics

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
    from tether_env.env import make_env

    from .policy import ReferencePolicy

    over = dict(overrides or {})
    if model != "flexible":
        over["model"] = model
    env = make_env(task_name, **over)
    try:
        pol = ReferencePolicy(env)
        return run_env_episode(env, seed, lambda obs, info, k: pol.predict(obs)[0])
    finally:
        env.close()


TRACKING_BANDWIDTH = 5.0  # closed-loop length bandwidth of the tracking replay, in units of the orbit rate
TRACKING_DAMPING = 0.7


def default_segment_s(task_name: str) -> float:
    """The bound's control hold for a task [s]: its ``control_dt`` (60 s current only, 10 s with
    the reel), so that the bound optimises over the controls the policies have; for the
    minimum-time retrieval :data:`BENCHMARK_SEGMENT_S` (60 s: the free-horizon problem has equal
    segments, which cannot be whole control steps; refining them is one of the trust checks)."""
    from tether_env.tasks import task as get_task

    spec = get_task(task_name)
    if spec.primary_metric == "time_to_target_rad":
        return BENCHMARK_SEGMENT_S
    return float(spec.env_kwargs()["control_dt"])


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
    from tether_env.env import make_env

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


def _task_grid(case: SeedCase, segment_s: float, node_dt: float | None):
    """Node times [s] (every ``node_dt``, default ``control_dt``), each shooting segment's control
    column (controls held ``segment_s``), and ``J_I``'s column weights [rad] (the environment's
    trapezoid on its samples when the nodes are its steps, else the exact hold)."""
    node_dt = case.control_dt if node_dt is None else float(node_dt)
    ratio = segment_s / node_dt
    if abs(ratio - round(ratio)) > 1e-9 or round(ratio) < 1:
        raise ValueError(f"segment_s must be a whole multiple of the node interval {node_dt:g} s, got {segment_s!r}")
    horizon = case.horizon_s
    n = int(round(horizon / node_dt))
    if abs(n * node_dt - horizon) > 1e-6:
        raise ValueError(f"the node interval {node_dt:g} s must divide the episode ({horizon:g} s)")
    times = np.arange(n + 1) * node_dt
    index = np.floor(times[:-1] / segment_s + 1e-9).astype(int)
    weights = None
    if node_dt == case.control_dt:
        h = np.full(n, node_dt * case.tether.orbit_rate)
        h[-1] *= 0.5  # the env's trapezoid: the reset sample carries no control current, the last sample half
        weights = np.bincount(index, weights=h, minlength=index[-1] + 1)
    return times, index, weights


SUCCESS_CONDITIONS = ("max_angle", "final_angle", "final_length")


def imposed_conditions(task_name: str, reference_metrics: dict) -> tuple[str, ...]:
    """The success conditions of the task (``max_angle``, ``final_angle``, ``final_length``) that the
    reference met on this episode: the bound is held to those (so that the reference's own controls
    stay a feasible point, and a horizon too short for the task still has a bound). Deflection
    limits do not apply to the rigid model; a reach-by length condition is the retrieval's objective."""
    from tether_env.tasks import task as get_task

    spec = get_task(task_name)
    succ = spec.success
    m = reference_metrics
    out = []
    if succ.max_angle_deg is not None and m["max_angle_deg"] <= succ.max_angle_deg:
        out.append("max_angle")
    if succ.final_angle_deg is not None and m["final_angle_deg"] <= succ.final_angle_deg:
        out.append("final_angle")
    if (succ.length_tolerance_m is not None and succ.reach_by_rad is None
            and abs(m["final_length_m"] - spec.target_length) <= succ.length_tolerance_m):
        out.append("final_length")
    return tuple(out)


def _constraint_violation(case: SeedCase, roll: dict, budget: float, imposed=SUCCESS_CONDITIONS) -> float:
    """Largest excess of a rollout over the task's limits (rad for angles, relative for length and ``J_I``);
    ``imposed``: the success conditions checked (:func:`imposed_conditions`)."""
    from tether_env.tasks import task as get_task

    succ = get_task(case.task).success
    xs = roll["states"]
    if not np.all(np.isfinite(xs)) or not math.isfinite(roll["J_theta"]):
        return math.inf
    ang = np.maximum(np.abs(xs[0]), np.abs(xs[2]))
    v = [0.0]
    if succ.max_angle_deg is not None and "max_angle" in imposed:
        v.append(float(np.max(ang[1:])) - math.radians(succ.max_angle_deg))
    if succ.final_angle_deg is not None and "final_angle" in imposed:
        v.append(float(ang[-1]) - math.radians(succ.final_angle_deg))
    lf = case.tether.full_length
    if succ.length_tolerance_m is not None and succ.reach_by_rad is None and "final_length" in imposed:
        target = get_task(case.task).target_length_ratio * lf
        v.append((abs(xs[4, -1] * lf - target) - succ.length_tolerance_m) / succ.length_tolerance_m)
    if not case.locked:
        vmax = case.tether.reel_speed_limit / (lf * case.tether.orbit_rate)
        v.append(float(np.max(np.abs(xs[5, 1:])) - vmax) / vmax)
        v.append(float(np.max(xs[4]) - 1.0))
    if budget < math.inf:
        v.append((roll["J_I"] - budget) / max(budget, 1e-12))
    return float(max(v))


def _objective_value(primary: str, roll: dict) -> float:
    """The minimised value of a rollout: ``J_theta + J_phi`` on the nodes, or the along-track impulse (minus the drag)."""
    if primary == "drag_impulse_Ns":
        return roll["impulse_y"]
    return roll["J_theta_nodes"] + roll["J_phi_nodes"]


def task_bound(task_name: str, seed: int, segment_s: float | None = None, overrides: dict | None = None,
               warm_start="reference", noise_a: float = 0.3, noise_seed: int = 0, node_dt: float | None = None,
               reference: dict | None = None, replay: bool = True, flexible_replay: bool = True,
               ipopt_options: dict | None = None, keep_controls: bool = True) -> dict:
    """The bound of one benchmark episode: the best open-loop controls of the rigid model from the
    episode's initial state, in the episode's system, with the policies' actuator ranges.

    What is optimised depends on the task's primary metric (:mod:`tether_env.tasks`):

    * ``J_phi_theta`` (stationkeeping, robust_stationkeeping, deployment): minimise ``J_theta + J_phi``
      (the environment's trapezoid on its samples) with ``J_I`` at most what the reference policy
      spends on this seed in the benchmark environment, and the success criterion's angle limits
      (throughout, at the node times, and at the end) and, for the deployment, the final length
      within its tolerance of the target, ``lambda <= 1`` and the reel-speed limit;
    * ``drag_impulse_Ns`` (electrodynamic): maximise ``-int F_y dt`` with the total current (mission
      current plus control) in the range the current channel reaches, the angle limits of the
      success criterion (``|theta|, |phi| <= 30 deg`` throughout, ``<= 2 deg`` at the end);
    * ``time_to_target_rad`` (retrieval): the least time to come within the tolerance of the target
      length (0.4 km + 40 m) with ``|theta|, |phi| <= 60 deg`` (:func:`retrieval_bound`).

    The nodes are the environment's samples (every ``node_dt``, default ``control_dt``) and the
    controls are held ``segment_s`` (a multiple of it); the actuators are ideal (no lag) and the
    state is known. The solve is warm-started from the reference policy's own commands on this seed
    (averaged over each hold) or from ``warm_start`` (``"zero"``, ``"reference+noise"``); the result is
    never worse than the warm start when the warm start is feasible: that start is returned if the
    optimiser ends above it (``status`` says so).

    Returns a JSON-friendly dict: ``metrics`` (the controls replayed in the task's environment on
    the rigid model: :func:`tether_env.tasks.episode_metrics`), ``nlp`` (the optimiser's values),
    ``replay_error`` (largest relative difference between the two), ``flexible_open_loop`` (the
    controls replayed open loop on the flexible model), ``reference`` (the reference policy's
    metrics in the benchmark environment), ``warm_start_value``, ``status``, ``solve_s``,
    ``wall_s``, ``initial``, ``system``, ``controls`` (rounded to 9 digits) and ``times``.
    """
    from tether_env.tasks import task as get_task

    t_wall = time.perf_counter()
    spec = get_task(task_name)
    segment_s = default_segment_s(spec.name) if segment_s is None else float(segment_s)
    case = seed_case(spec.name, seed, overrides)
    if reference is None:
        reference = reference_episode(spec.name, seed, overrides)
    ref_metrics = reference["metrics"]
    if spec.primary_metric == "time_to_target_rad":
        out = _retrieval_task_bound(case, reference, segment_s, warm_start, replay, flexible_replay, ipopt_options)
    else:
        out = _fixed_horizon_task_bound(case, reference, segment_s, warm_start, noise_a, noise_seed, node_dt, replay,
                                        flexible_replay, ipopt_options)
    out.update({"task": spec.name, "seed": int(seed), "segment_s": float(segment_s),
                "primary_metric": spec.primary_metric, "maximize": spec.maximize,
                "reference": _plain(ref_metrics), "initial": initial_state_array(case.initial).tolist(),
                "system": _system_summary(case.tether), "wall_s": time.perf_counter() - t_wall,
                "actuator_lag_ignored_s": case.actuator_lag_s})
    if not keep_controls:
        out.pop("controls", None)
        out.pop("times", None)
    return out


def _history_summary(h: dict, digits: int = 7) -> dict:
    """The time histories a plot of the bound needs (``time_s``, ``theta``, ``phi`` [rad], ``current`` (total,
    [A]), ``length`` [m]; ``deflection`` when recorded), rounded, as lists."""
    out = {}
    for k in ("time_s", "theta", "phi", "current", "length", "deflection"):
        if k in h:
            out[k] = [float(f"{x:.{digits}g}") for x in np.asarray(h[k], dtype=float).ravel()]
    if "deflection" in out:
        out["deflection"] = np.asarray(out["deflection"]).reshape(-1, 2).tolist()
    return out


def _plain(d: dict) -> dict:
    return {k: (bool(v) if isinstance(v, (bool, np.bool_)) else float(v) if isinstance(v, (int, float, np.floating))
                else v) for k, v in d.items() if isinstance(v, (bool, int, float, str, np.floating, np.bool_))}


def _system_summary(t: TetherParams) -> dict:
    keys = ("subsatellite_mass", "linear_density", "axial_stiffness", "dipole", "dipole_tilt_deg",
            "dipole_right_ascension_deg", "node_deg", "inclination_deg")
    return {k: getattr(t, k) for k in keys}


def _round_list(a, digits: int = 9):
    return [[float(f"{x:.{digits}g}") for x in row] for row in np.atleast_2d(np.asarray(a, dtype=float))]


DEFECT_TOL = 1e-6  # largest shooting defect (nondimensional state) of a point counted as a trajectory of the model


def _node_states(history: dict, times, tether: TetherParams) -> np.ndarray:
    """A recorded episode's state ``(6, N + 1)`` at the node times [s] (Table 1 notation; linear
    interpolation of the samples, the last one held after an early end)."""
    w, lf = tether.orbit_rate, tether.full_length
    cols = (history["theta"], history["theta_rate"] / w, history["phi"], history["phi_rate"] / w,
            history["length"] / lf, history["length_rate"] / (lf * w))
    return np.array([np.interp(times, history["time_s"], c) for c in cols])


def _column_average(values, control_dt: float, edges) -> np.ndarray:
    return segment_average(values, control_dt, edges)


NLP_RESOLUTION = 0.05  # largest h * inverse_time_scale of the bound's RK4 substeps (RigidSimulator uses 0.1)
MIN_TENSION_N = 0.01  # the bound's smallest deployer tension: the env ends an episode after 60 s at zero tension


def resolved_substeps(tether: TetherParams, times, states, controls_per_segment, locked: bool,
                      resolution: float = NLP_RESOLUTION) -> np.ndarray:
    """RK4 substeps per segment so that ``h s <= resolution`` at both ends of every segment.

    ``s`` is :func:`tether_env.core.rigid.inverse_time_scale` of the node state (rates, relative length
    rate, accelerations) under the segment's controls ``(nu, N)``; never fewer than the default
    ``ceil(h / 0.01 rad)``. A deployment from 0.4 km at 15 m/s has ``s`` ~ 32 /rad at the start
    (8 substeps of a 10 s segment) and ~1 after a few minutes (2 substeps).
    """
    from tether_env.sim.params import kernel_params
    from tether_env.core.rigid import inverse_time_scale, rigid_rhs

    kp = kernel_params(tether)
    w = tether.orbit_rate
    times = np.asarray(times, dtype=float)
    h = np.diff(times) * w
    u = np.asarray(controls_per_segment, dtype=float).reshape(-1, len(h))
    out = np.empty(len(h), dtype=int)
    d = np.empty(N_STATE)
    for k in range(len(h)):
        scale = 0.0
        for j in (k, k + 1):
            x = np.array(states[:, j], dtype=float)
            x[4] = max(x[4], 1e-6)
            rigid_rhs(x, d, float(u[0, k]), 0.0 if locked else float(u[1, k]), bool(locked), float(times[j]), kp)
            scale = max(scale, inverse_time_scale(x, d))
        n_default = int(math.ceil(h[k] / DEFAULT_SUBSTEP_RAD - 1e-9))
        n_res = int(math.ceil(h[k] * scale / resolution - 1e-9)) if math.isfinite(scale) else 1000
        out[k] = max(1, n_default, min(n_res, 1000))
    return out


def _fixed_horizon_task_bound(case, reference, segment_s, warm_start, noise_a, noise_seed, node_dt, replay,
                              flexible_replay, ipopt_options) -> dict:
    from tether_env.tasks import task as get_task

    spec = get_task(case.task)
    succ = spec.success
    primary = spec.primary_metric
    times, index, weights = _task_grid(case, segment_s, node_dt)
    lf = case.tether.full_length
    budget = math.inf if primary == "drag_impulse_Ns" else float(reference["metrics"]["J_I"])
    imposed = imposed_conditions(case.task, reference["metrics"])

    def build(substeps):
        prob = ShootingProblem(case.tether, case.initial, times, locked=case.locked, control_index=index,
                               mission_current=case.mission_current, current_weights=weights, substeps=substeps)
        prob.lbx_U[0, :], prob.ubx_U[0, :] = case.current_range
        if not case.locked:
            prob.lbx_U[1, :] = MIN_TENSION_N
            prob.ubx_U[1, :] = case.tension_max
        if "max_angle" in imposed:
            lim = math.radians(succ.max_angle_deg) - ANGLE_MARGIN
            for row in (0, 2):
                prob.lbx_X[row, 1:] = np.maximum(prob.lbx_X[row, 1:], -lim)
                prob.ubx_X[row, 1:] = np.minimum(prob.ubx_X[row, 1:], lim)
        if "final_angle" in imposed:
            lim = math.radians(succ.final_angle_deg) - ANGLE_MARGIN
            for row in (0, 2):
                prob.lbx_X[row, -1] = max(prob.lbx_X[row, -1], -lim)
                prob.ubx_X[row, -1] = min(prob.ubx_X[row, -1], lim)
        if not case.locked:
            vmax = case.tether.reel_speed_limit / (lf * case.tether.orbit_rate)
            prob.lbx_X[5, 1:] = -vmax * (1.0 - 1e-9)
            prob.ubx_X[5, 1:] = vmax * (1.0 - 1e-9)
            prob.ubx_X[4, 1:] = 1.0  # the deployer holds L_f
            if "final_length" in imposed:
                tol = succ.length_tolerance_m - LENGTH_MARGIN
                prob.lbx_X[4, -1] = (spec.target_length - tol) / lf
                prob.ubx_X[4, -1] = min(1.0, (spec.target_length + tol) / lf)
        if primary == "drag_impulse_Ns":
            objective = prob.impulse_y / max(abs(reference["metrics"]["drag_impulse_Ns"]), 1.0)
        else:
            prob.add_constraint(prob.J_I, -np.inf, budget)
            objective = prob.J_theta_nodes + prob.J_phi_nodes
        return prob, objective

    col_edges = np.concatenate([[0.0], times[1:][np.r_[np.diff(index) > 0, True]]])

    def commands_on_columns(run):
        cmd = run["commands"]
        total = np.clip(case.mission_current + cmd[:, 0], -case.tether.current_limit, case.tether.current_limit)
        rows = [_column_average(total, case.control_dt, col_edges)]
        if not case.locked:
            rows.append(_column_average(np.maximum(cmd[:, 1], 0.0), case.control_dt, col_edges))
        return np.vstack(rows)

    # The warm start. With the reel locked the model is stable and the reference's own commands in
    # the benchmark environment, rolled out on the rigid model, are a trajectory of it. With the
    # reel the length grows like exp(sqrt(3) w t) open loop, so a 20 rad rollout of recorded
    # commands goes anywhere; the reference policy is then run closed loop on the rigid model
    # (the task's env with model="rigid") and its commands and states are the warm start.
    if case.locked:
        ws_run = None
        ref_controls = commands_on_columns(reference)
        ref_states = None
    else:
        ws_run = reference_episode(case.task, case.seed, case.replay_overrides(), model="rigid")
        ref_controls = commands_on_columns(ws_run)
        ref_states = _node_states(ws_run["history"], times, case.tether)
    substeps = None  # the default: steps of at most 0.01 rad (8.5 s), enough at fixed length
    if not case.locked:  # resolve the fast start of a short tether (see resolved_substeps)
        substeps = resolved_substeps(case.tether, times, ref_states, ref_controls[:, index], case.locked)
    prob, objective = build(substeps)
    guess, guess_name = _guess(warm_start, prob, ref_controls, noise_a, noise_seed)
    if warm_start == "zero":
        guess[0] = np.clip(case.mission_current, *case.current_range)
    sol = prob.solve(objective, guess, ipopt_options, guess_states=ref_states)
    solve_s, iterations, passes = sol["solve_s"], sol["iterations"], 1
    while not case.locked and passes < 3:  # the optimum may move faster than the warm start did
        need = resolved_substeps(case.tether, times, sol["states"], sol["controls"][:, index], case.locked)
        if np.all(need <= prob.substeps_per_segment):
            break
        prob, objective = build(np.maximum(need, prob.substeps_per_segment))
        sol = prob.solve(objective, sol["controls"], ipopt_options, guess_states=sol["states"])
        solve_s += sol["solve_s"]
        iterations += sol["iterations"]
        passes += 1
    def admissible(u):
        u = np.clip(u, prob.lbx_U, prob.ubx_U)
        if budget < math.inf and prob.current_cost(u) > budget:
            u = u.copy()
            u[0] = case.mission_current + (u[0] - case.mission_current) * math.sqrt(
                budget / prob.current_cost(u)) * (1.0 - 1e-12)
        return u

    def assess(u, x):
        """Costs of a candidate: its rollout (reel locked) or its multiple-shooting point (reel)."""
        if case.locked or x is None:
            x = prob.rollout_full(u)["states"]
        ev = prob.evaluate(u, x)
        viol = _constraint_violation(case, ev, budget, imposed)
        if ev["max_defect"] > DEFECT_TOL:
            viol = max(viol, math.inf if not math.isfinite(ev["max_defect"]) else ev["max_defect"])
        return ev, viol

    cand = admissible(sol["controls"])
    ev, viol = assess(cand, sol["states"])
    ws = admissible(ref_controls if guess_name != "zero" else guess)
    ws_ev, ws_viol = assess(ws, ref_states if guess_name != "zero" else None)
    status = sol["status"]
    value, ws_value = _objective_value(primary, ev), _objective_value(primary, ws_ev)
    if ws_viol <= FEASIBILITY_TOL and (viol > FEASIBILITY_TOL or value > ws_value):
        cand, ev, viol, value = ws, ws_ev, ws_viol, ws_value
        status += "; warm start kept"
    if ws_viol <= FEASIBILITY_TOL:
        assert value <= ws_value, "the bound must never be worse than its feasible warm start"
    xs = ev["states"]
    nlp = {"J_theta": ev["J_theta_nodes"], "J_phi": ev["J_phi_nodes"],
           "J_phi_theta": ev["J_theta_nodes"] + ev["J_phi_nodes"], "J_I": ev["J_I"],
           "J_theta_integral": ev["J_theta"], "J_phi_integral": ev["J_phi"], "drag_impulse_Ns": -ev["impulse_y"],
           "max_angle_deg": math.degrees(float(np.max(np.maximum(np.abs(xs[0]), np.abs(xs[2]))))),
           "final_angle_deg": math.degrees(max(abs(xs[0, -1]), abs(xs[2, -1]))),
           "final_length_m": float(xs[4, -1] * lf), "objective": value, "max_defect": ev["max_defect"]}
    out = {"status": status, "ipopt_success": sol["success"], "iterations": iterations, "solve_passes": passes,
           "solve_s": solve_s, "max_defect": ev["max_defect"], "constraint_violation": viol,
           "feasible": bool(viol <= FEASIBILITY_TOL), "current_budget": budget if budget < math.inf else None,
           "imposed_conditions": list(imposed), "warm_start": guess_name, "warm_start_source": "reference commands in the benchmark env" if case.locked
           else "reference policy closed loop on the rigid model",
           "warm_start_value": ws_value, "warm_start_feasible": bool(ws_viol <= FEASIBILITY_TOL),
           "warm_start_nlp": {"J_phi_theta": ws_ev["J_theta_nodes"] + ws_ev["J_phi_nodes"], "J_I": ws_ev["J_I"],
                              "drag_impulse_Ns": -ws_ev["impulse_y"], "max_defect": ws_ev["max_defect"]},
           "nlp": nlp, "segments": int(prob.nc), "nodes": int(prob.n), "substeps": prob.substeps,
           "rk4_steps": int(prob.substeps_per_segment.sum()),
           "controls": _round_list(cand), "times": [float(t) for t in col_edges]}
    if ws_run is not None:
        out["reference_rigid"] = _plain(ws_run["metrics"])
    track = None
    if not case.locked:  # the planned length at the start of every step (the nodes are the steps)
        step_t = np.arange(case.n_steps) * case.control_dt
        track = (np.interp(step_t, times, xs[4]), np.interp(step_t, times, xs[5]))
        out["replay_tracking"] = {"bandwidth_per_orbit_rate": TRACKING_BANDWIDTH, "damping": TRACKING_DAMPING}
    if replay:
        rep = replay_in_env(case, cand, col_edges, "rigid", track=track)
        m = rep["metrics"]
        out["metrics"] = _plain(m)
        tot = max(abs(nlp["J_phi_theta"]), 1e-12)
        errs = {"J_phi_theta": abs(m["J_phi_theta"] - nlp["J_phi_theta"]) / tot,
                "J_theta": abs(m["J_theta"] - nlp["J_theta"]) / tot, "J_phi": abs(m["J_phi"] - nlp["J_phi"]) / tot,
                "J_I": abs(m["J_I"] - nlp["J_I"]) / max(abs(nlp["J_I"]), 1e-12),
                "drag_impulse_Ns": abs(m["drag_impulse_Ns"] - nlp["drag_impulse_Ns"])
                / max(abs(nlp["drag_impulse_Ns"]), 1.0)}
        out["replay_errors"] = errs
        out["replay_error"] = float(max(errs.values()))
        out["replay_terminated"] = rep["terminated"]
        out["replay_max_tracking_correction_N"] = rep["max_tracking_correction_N"]
        out["history"] = _history_summary(rep["history"])
    else:
        out["metrics"] = {k: nlp[k] for k in BOUND_METRICS if k in nlp}
        cur = np.concatenate([[case.mission_current], cand[0, index]])
        out["history"] = _history_summary({"time_s": times, "theta": xs[0], "phi": xs[2], "length": xs[4] * lf,
                                           "current": cur})
    if flexible_replay:
        fl = replay_in_env(case, cand, col_edges, "flexible", track=track)
        out["flexible_open_loop"] = _plain(fl["metrics"])
        out["flexible_open_loop"]["max_tracking_correction_N"] = fl["max_tracking_correction_N"]
    return out


def _retrieval_task_bound(case, reference, segment_s, warm_start, replay, flexible_replay, ipopt_options) -> dict:
    from tether_env.tasks import task as get_task

    spec = get_task(case.task)
    succ = spec.success
    lf = case.tether.full_length
    w = case.tether.orbit_rate
    target = (spec.target_length + succ.length_tolerance_m - LENGTH_MARGIN) / lf
    h = reference["history"]
    cmd = reference["commands"]
    ref = {"history": {k: h[k] for k in ("time_s", "theta", "theta_rate", "phi", "phi_rate", "length", "length_rate")},
           "applied_current": cmd[:, 0], "applied_tension": [None if t < 0 else float(t) for t in cmd[:, 1]],
           "control_dt": case.control_dt, "costs": {k: v for k, v in reference["metrics"].items()
                                                    if k in ("J_theta", "J_phi", "J_phi_theta", "J_I")}}
    duration = case.horizon_s * w  # the episode; at most the success criterion's reach-by time
    if succ.reach_by_rad is not None:
        duration = min(duration, succ.reach_by_rad)
    r = retrieval_bound(case.initial, case.tether, duration_rad=duration, segment_s=segment_s, objective="time",
                        target_length_ratio=target, angle_limit_deg=succ.max_angle_deg - math.degrees(ANGLE_MARGIN),
                        warm_start=warm_start, control_dt=case.control_dt, reference=ref, replay=replay,
                        ipopt_options=ipopt_options, tension_max=case.tension_max)
    e = r.extra
    t_s = e["time_to_target_s"]
    nlp = {"time_to_target_rad": None if t_s is None else t_s * w, "J_I": r.J_I, "final_length_m": e["final_length_m"],
           "max_angle_deg": math.degrees(float(np.max(np.abs(r.states[[0, 2]])))),
           "J_theta_integral": r.J_theta, "J_phi_integral": r.J_phi}
    out = {"status": r.status, "ipopt_success": "Solve_Succeeded" in r.status.split("stage 2:")[-1],
           "iterations": r.iterations, "solve_s": r.solve_s, "max_defect": e["max_defect"],
           "reached_target": e["reached_target"], "warm_start": r.warm_start, "nlp": nlp,
           "segments": int(r.controls.shape[1]), "substeps": r.substeps,
           "controls": _round_list(r.controls), "times": [float(t) for t in r.times]}
    metrics = {"time_to_target_rad": nlp["time_to_target_rad"] if e["reached_target"] else None, "J_I": r.J_I}
    if replay:
        out["replay_error"] = r.replay_error
        max_angle = max(e["replay_max_theta_deg"], e["replay_max_phi_deg"])
        end_len = e["replay_final_length_m"]
        ok = (e["reached_target"] and max_angle <= succ.max_angle_deg
              and abs(end_len - spec.target_length) <= succ.length_tolerance_m)
        metrics.update({"max_angle_deg": max_angle, "final_length_m": end_len, "success": bool(ok)})
        out["replay_errors"] = {"J_phi_theta": r.replay_error,
                                "final_length_m": abs(end_len - e["final_length_m"]) / succ.length_tolerance_m}
        out["replay_error"] = float(max(out["replay_errors"].values()))
    out["metrics"] = metrics
    cur = np.concatenate([[case.mission_current], r.controls[0]])
    out["history"] = _history_summary({"time_s": r.times, "theta": r.states[0], "phi": r.states[2],
                                       "length": r.states[4] * lf, "current": cur})
    out["feasible"] = bool(e["reached_target"])
    out["warm_start_value"] = reference["metrics"]["time_to_target_rad"]
    if flexible_replay and e["reached_target"]:
        steps = int(math.ceil(r.times[-1] / case.control_dt - 1e-9))
        step_t = np.arange(steps) * case.control_dt
        track = (np.interp(step_t, r.times, r.states[4]), np.interp(step_t, r.times, r.states[5]))
        fl = replay_in_env(case, r.controls, r.times, "flexible", max_steps=steps, track=track)
        fh = fl["history"]
        lens = fh["length"]
        close = np.abs(lens - spec.target_length) <= succ.length_tolerance_m
        out["flexible_open_loop"] = {
            "steps": steps, "terminated": fl["terminated"], "length_at_bound_time_m": float(lens[-1]),
            "min_length_m": float(np.min(lens)),
            "time_to_target_rad": float(fh["time_s"][np.argmax(close)] * w) if close.any() else None,
            "max_angle_deg": float(np.degrees(max(np.abs(fh["theta"]).max(), np.abs(fh["phi"]).max()))),
            "max_deflection_m": float(np.hypot(fh["deflection"][:, 0], fh["deflection"][:, 1]).max()),
            "max_tracking_correction_N": fl["max_tracking_correction_N"], "reason": fl["reason"]}
    return out


def _bound_job(item) -> dict:
    """:func:`task_bound` of one ``(task, seed, kwargs)`` item (for :func:`tether_env.parallel.run_cases`)."""
    import warnings

    task_name, seed, kwargs = item
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            return task_bound(task_name, seed, **kwargs)
        except Exception as exc:  # noqa: BLE001 - one failed seed is reported, not fatal for the others
            return {"task": task_name, "seed": int(seed), "status": f"error: {type(exc).__name__}: {exc}",
                    "feasible": False}


CONTROLS_KEPT_MAX = 1000  # control histories longer than this many numbers are kept for the first seeds only
CONTROLS_KEPT_SEEDS = 5


def compute_task_bounds(task_name: str, seeds, segment_s: float | None = None, overrides: dict | None = None,
                        backend: str = "local", workers: int | None = None, address: str | None = None,
                        progress: bool = True, **kwargs) -> dict:
    """:func:`task_bound` for every seed (one job each, through :func:`tether_env.parallel.run_cases`).

    Returns ``{"task", "env_kwargs", "segment_s", "seeds": {str(seed): record}, "compute": {...}}``.
    """
    from tether_env.env import prebuild_cache
    from tether_env.parallel import run_cases
    from tether_env.tasks import task as get_task

    spec = get_task(task_name)
    segment_s = default_segment_s(spec.name) if segment_s is None else float(segment_s)
    seeds = [int(s) for s in seeds]
    kw = {"segment_s": segment_s, "overrides": dict(overrides or {}), **kwargs}
    t0 = time.perf_counter()
    recs = run_cases(_bound_job, [(spec.name, s, kw) for s in seeds], prepare=prebuild_cache, backend=backend, workers=workers,
                     address=address, progress=progress, desc=f"bounds {spec.name}")
    wall = time.perf_counter() - t0
    for k, r in enumerate(recs):
        if spec.primary_metric != "time_to_target_rad":
            r.pop("times", None)  # the columns are k * segment_s, the last one ending at the episode's end
        if "controls" in r and np.asarray(r["controls"]).size > CONTROLS_KEPT_MAX and k >= CONTROLS_KEPT_SEEDS:
            r.pop("controls")
        if k > 0:
            r.pop("history", None)  # the first seed's, for the benchmark's figure
    return {"task": spec.name, "env_kwargs": _jsonable(spec.env_kwargs(**(overrides or {}))), "segment_s": segment_s,
            "bound_name": BOUND_NAME, "seeds": {str(r["seed"]): r for r in recs},
            "compute": {"wall_s": wall, "backend": backend, "workers": workers or os.cpu_count(),
                        "solve_s_total": float(sum(r.get("solve_s", 0.0) for r in recs)),
                        "job_s_total": float(sum(r.get("wall_s", 0.0) for r in recs))}}


def _jsonable(obj):
    """``obj`` as JSON gives it back (tuples as lists)."""
    return json.loads(json.dumps(obj))


def trust_checks(task_name: str, seeds, segment_s: float | None = None, refine_s: float | None = None,
                 overrides: dict | None = None, progress: bool = True) -> dict:
    """How far the bound is from the true optimum, on a few seeds: other warm starts and a finer hold.

    For each seed: the bound from the reference's commands (as shipped), from zero control current
    and from the commands plus noise (``noise_a`` 0.3 A); and from the reference's commands with
    the controls held ``refine_s`` (default half of ``segment_s``; 0: no refinement; below the
    task's ``control_dt`` the nodes go to ``refine_s`` too, and the refined value is compared as
    the exact integral, not the trapezoid on the environment's samples). Values are the objective (``J_theta + J_phi``, the drag impulse, the time to target).
    ``start_spread``: (worst - best) / best over the starts; ``refinement_change``: (refined - bound) / bound.
    """
    from tether_env.tasks import task as get_task

    spec = get_task(task_name)
    segment_s = default_segment_s(spec.name) if segment_s is None else float(segment_s)
    refine_s = segment_s / 2.0 if refine_s is None else refine_s
    out = {"segment_s": segment_s, "refine_s": refine_s, "seeds": {}}
    key = spec.primary_metric

    def value(rec, integral=False):
        n = rec.get("nlp", {})
        if key == "J_phi_theta" and integral:
            return n["J_theta_integral"] + n["J_phi_integral"]
        return n.get(key)

    for seed in seeds:
        ref = reference_episode(spec.name, seed, overrides)
        starts = ("reference", "zero", "reference+noise") if key != "time_to_target_rad" else ("reference", "zero")
        runs = {s: task_bound(spec.name, seed, segment_s, overrides, warm_start=s, reference=ref,
                              flexible_replay=False, keep_controls=False) for s in starts}
        case = seed_case(spec.name, seed, overrides)
        node_dt = None
        if refine_s and refine_s < case.control_dt:
            node_dt = refine_s
        if refine_s:
            runs["refined"] = task_bound(spec.name, seed, refine_s, overrides, reference=ref, node_dt=node_dt,
                                         replay=node_dt is None, flexible_replay=False, keep_controls=False)
        vals = {s: value(r) for s, r in runs.items() if s != "refined" and value(r) is not None}
        sign = -1.0 if spec.maximize else 1.0
        best = min(vals.values(), key=lambda v: sign * v)
        worst = max(vals.values(), key=lambda v: sign * v)
        coarse_int = value(runs["reference"], integral=True)
        fine = value(runs["refined"], integral=node_dt is not None) if refine_s else None
        base = coarse_int if node_dt is not None else value(runs["reference"])
        entry = {"values": vals, "best_start": min(vals, key=lambda s: sign * vals[s]),
                 "start_spread": abs(worst - best) / abs(best) if best else None,
                 "refined_value": fine, "refinement_change": (fine - base) / abs(base) if (fine is not None and base) else None,
                 "refined_compared_with": (f"exact integral of the {segment_s:g} s bound" if node_dt is not None
                                           else "bound"),
                 "solve_s": {s: r.get("solve_s") for s, r in runs.items()},
                 "status": {s: r.get("status") for s, r in runs.items()}}
        out["seeds"][str(seed)] = entry
        if progress:
            print(f"{spec.name} seed {seed}: starts {vals}, spread {entry['start_spread']}, refined {fine} "
                  f"({entry['refinement_change']})", flush=True)
    return out


def write_bounds(data: dict, path: str, command: str) -> None:
    """Write the bounds of one task as JSON (``command``: how to recompute them)."""
    data = dict(data)
    data["command"] = command
    data["code_commit"] = _git_head()
    data["definition"] = (f"{BOUND_NAME}: per held-out seed, the best open-loop controls of the rigid model "
                          f"(baselines.optimal.task_bound) from the seed's initial state in the seed's system, "
                          f"controls held {data['segment_s']:g} s, actuators ideal; 'metrics' are the controls "
                          f"replayed in the task's environment on the rigid model")
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as fh:
        fh.write(compact_json(data))
        fh.write("\n")


_NUMBER_LIST = None


def compact_json(obj) -> str:
    """``json.dumps(obj, indent=1)`` with every list of numbers on one line (control histories stay short)."""
    import re

    global _NUMBER_LIST
    if _NUMBER_LIST is None:
        num = r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?|null|NaN|-?Infinity"
        _NUMBER_LIST = re.compile(r"\[\s*((?:" + num + r")(?:,\s*(?:" + num + r"))*)\s*\]")
    text = json.dumps(obj, indent=1, default=_json_default)
    return _NUMBER_LIST.sub(lambda m: "[" + ", ".join(x.strip() for x in m.group(1).split(",")) + "]", text)


def _git_head() -> str | None:
    """The repository's HEAD commit (``None`` outside a git checkout)."""
    import subprocess

    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], cwd=PROJECT_DIR, capture_output=True,
                              text=True, timeout=10, check=True).stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def _json_default(o):
    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.floating):
        return float(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.bool_):
        return bool(o)
    raise TypeError(f"not JSON serializable: {type(o).__name__}")


def load_bounds(task_name: str, path: str | None = None) -> dict | None:
    """The shipped bounds of ``task_name`` (``None`` if there are none)."""
    path = path or bound_data_path(task_name)
    if not os.path.exists(path):
        return None
    with open(path) as fh:
        return json.load(fh)


def bounds_summary_markdown(task_names, n_heldout: int = 50) -> str:
    """A Markdown table of the shipped bounds of ``task_names``: the feasible seeds among the first
    ``n_heldout`` held-out ones, how the bound compares with the reference, the replay agreement,
    the trust checks and the compute time."""
    head = ("| task | held-out seeds | primary metric | bound (rigid model) / reference (benchmark env) | seeds where the bound is worse | "
            "largest replay error | start spread | refinement change | controls on the flexible model: success "
            "| compute |\n|---|---|---|---|---|---|---|---|---|---|")
    rows = [head]
    for name in task_names:
        data = load_bounds(name)
        if data is None:
            rows.append(f"| `{name}` | not computed | | | | | | | | |")
            continue
        recs = [r for r in data["seeds"].values() if r.get("feasible", True) and "metrics" in r]
        key = recs[0]["primary_metric"] if recs else "?"
        maximize = bool(recs[0]["maximize"]) if recs else False
        bound = np.array([r["metrics"][key] for r in recs])
        ref = np.array([r["reference"][key] for r in recs])
        worse = int(np.sum(bound < ref - 1e-12) if maximize else np.sum(bound > ref + 1e-12))
        checks = data.get("checks", {}).get("seeds", {})
        spread = max((c.get("start_spread", 0.0) for c in checks.values()), default=float("nan"))
        refine = [c.get("refinement_change") for c in checks.values() if c.get("refinement_change") is not None]
        flex = [bool(r["flexible_open_loop"].get("success")) for r in recs if "flexible_open_loop" in r]
        comp = data.get("compute", {})
        refine_text = (f"{100 * min(refine):+.2f} to {100 * max(refine):+.2f} %" if refine else "–")
        rows.append(
            f"| `{name}` | {len(recs)} of {n_heldout} | {key} ({'higher' if maximize else 'lower'}) | "
            f"{bound.mean() / ref.mean():.4f} | {worse} | {max(r['replay_error'] for r in recs):.1e} | "
            f"{spread:.1e} ({len(checks)} seed{'' if len(checks) == 1 else 's'}) | {refine_text} | "
            f"{sum(flex)}/{len(flex)} | "
            f"{comp.get('wall_s', float('nan')) / 60:.0f} min, {comp.get('workers', '?')} "
            f"worker{'' if comp.get('workers') == 1 else 's'} |")
    return "\n".join(rows)


# ------------------------------------------------------------------------------------------------
# the Case 2 study: bound vs reference, with the trust checks
# ------------------------------------------------------------------------------------------------
def case2_initial_states() -> dict[str, InitialConditions]:
    """Case 2's nominal initial state {0, 0, 10 deg, 0, 1, 0} and three perturbed ones."""
    d = InitialConditions.from_degrees
    return {"nominal": d(0.0, 0.0, 10.0, 0.0, 1.0, 0.0), "phi8": d(0.0, 0.0, 8.0, 0.0, 1.0, 0.0),
            "phi12": d(0.0, 0.0, 12.0, 0.0, 1.0, 0.0), "theta2": d(2.0, 0.0, 10.0, 0.0, 1.0, 0.0)}


def stationkeeping_study(initials: dict | None = None, tether: TetherParams | None = None, duration_rad: float = 20.0,
                         segment_s: float = 60.0, refine_s: float = 30.0, noise_seeds=(0, 1), noise_a: float = 0.3,
                         progress: bool = True) -> dict:
    """For each initial state: the reference law at 1 s against the bound, with the trust checks.

    Per state: the reference run (:func:`reference_run`); the bound on ``segment_s`` segments from
    the reference's averaged history, from zero current and from the history plus noise (one per
    seed); the bound on ``refine_s`` segments from the reference's history averaged on them and
    from the best ``segment_s`` optimum (each segment split). The reported ``bound`` is the best
    ``J_theta + J_phi`` on ``segment_s`` segments; ``start_spread`` is (worst - best) / best over
    the starts; ``refinement_change`` is (best on ``refine_s`` - bound) / bound. Every solution is
    replayed on :class:`tether_env.sim.rigid.RigidSimulator` (``replay_error``).
    """
    tether = tether or TetherParams()
    initials = initials or case2_initial_states()
    w = tether.orbit_rate
    horizon_s = round(duration_rad / w / DEFAULT_CONTROL_DT) * DEFAULT_CONTROL_DT
    out = {"duration_rad": duration_rad, "horizon_s": horizon_s, "segment_s": segment_s, "refine_s": refine_s,
           "noise_a": noise_a, "states": {}}
    for name, ic in initials.items():
        t0 = time.perf_counter()
        ref = reference_run("stationkeeping", ic, tether, horizon_s)
        ref_s = time.perf_counter() - t0
        runs = {}
        common = dict(duration_rad=duration_rad, reference=ref)
        runs["reference"] = stationkeeping_bound(ic, tether, segment_s=segment_s, warm_start="reference", **common)
        runs["zero"] = stationkeeping_bound(ic, tether, segment_s=segment_s, warm_start="zero", **common)
        for seed in noise_seeds:
            runs[f"noise{seed}"] = stationkeeping_bound(ic, tether, segment_s=segment_s, warm_start="reference+noise",
                                                        noise_a=noise_a, seed=seed, **common)
        coarse = {k: r.J_phi_theta for k, r in runs.items()}
        best_key = min(coarse, key=coarse.get)
        best = runs[best_key]
        fine_ref = stationkeeping_bound(ic, tether, segment_s=refine_s, warm_start="reference", **common)
        fine_times = segment_times(horizon_s, refine_s)
        mid = 0.5 * (fine_times[1:] + fine_times[:-1])
        split = best.controls[0, np.clip(np.searchsorted(best.times, mid) - 1, 0, best.controls.shape[1] - 1)]
        fine_best = stationkeeping_bound(ic, tether, segment_s=refine_s, warm_start=split, **common)
        runs["refined_reference"] = fine_ref
        runs["refined_from_best"] = fine_best
        bound = best.J_phi_theta
        fine = min(fine_ref.J_phi_theta, fine_best.J_phi_theta)
        rc = ref["costs"]
        entry = {
            "initial": [ic.theta, ic.theta_rate, ic.phi, ic.phi_rate, ic.length_ratio, ic.length_ratio_rate],
            "reference": {k: v for k, v in rc.items()}, "reference_run_s": ref_s,
            "reference_piecewise": best.warm_start_costs if best.warm_start == "reference" else
            runs["reference"].warm_start_costs,
            "bound": bound, "bound_J_theta": best.J_theta, "bound_J_phi": best.J_phi, "bound_J_I": best.J_I,
            "best_start": best_key, "ratio_bound_to_reference": bound / rc["J_phi_theta"],
            "start_spread": (max(coarse.values()) - bound) / bound,
            "refined_bound": fine, "refinement_change": (fine - bound) / bound,
            "max_replay_error": max(r.replay_error for r in runs.values()),
            "runs": {k: r.summary() for k, r in runs.items()},
        }
        out["states"][name] = entry
        if progress:
            print(f"{name}: reference J_phi_theta {rc['J_phi_theta']:.6g} J_I {rc['J_I']:.6g}; bound {bound:.6g} "
                  f"(ratio {entry['ratio_bound_to_reference']:.4f}, start spread {entry['start_spread']:.2e}, "
                  f"refinement {entry['refinement_change']:+.2e}, replay error {entry['max_replay_error']:.1e}, "
                  f"solve {best.solve_s:.1f} s)", flush=True)
    return out


def study_markdown(study: dict) -> str:
    """The study as a Markdown table."""
    seg, fine = f"{study['segment_s']:g} s", f"{study['refine_s']:g} s"
    rows = [f"| initial state | reference J_th+J_ph | reference J_I | reference, {seg} averaged | bound J_th+J_ph | "
            f"bound J_I | bound / reference | spread over starts | refined ({fine}) change | max replay error | "
            "solve [s] (per start) |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, e in study["states"].items():
        solves = ", ".join(f"{k} {v['solve_s']:.1f}" for k, v in e["runs"].items())
        rows.append(f"| {name} | {e['reference']['J_phi_theta']:.6f} | {e['reference']['J_I']:.4f} | "
                    f"{e['reference_piecewise']['J_phi_theta']:.6f} | {e['bound']:.6f} | {e['bound_J_I']:.4f} | "
                    f"{e['ratio_bound_to_reference']:.4f} | {e['start_spread']:.2e} | {e['refinement_change']:+.2e} | "
                    f"{e['max_replay_error']:.1e} | {solves} |")
    return "\n".join(rows)


def retrieval_study(tether: TetherParams | None = None, duration_rad: float = 20.0, segment_s: float = 60.0,
                    refine_s: float = 30.0, angle_limit_deg: float = 60.0, progress: bool = True) -> dict:
    """Minimum time to retrieve to 0.4 km (Case 3) against the reference law, with the same checks.

    The reference law's length after ``duration_rad`` and its time to the target (if reached);
    the minimum-time bound on ``segment_s`` segments from the reference's history and from zero
    current, and on ``refine_s`` segments; each replayed on the rigid simulator.
    """
    tether = tether or TetherParams()
    from tether_env.tasks import task as get_task

    ic = get_task("retrieval").initial
    w = tether.orbit_rate
    horizon_s = round(duration_rad / w / DEFAULT_CONTROL_DT) * DEFAULT_CONTROL_DT
    ref = reference_run("retrieval", ic, tether, horizon_s)
    kw = dict(duration_rad=duration_rad, angle_limit_deg=angle_limit_deg, reference=ref, objective="time")
    runs = {"reference": retrieval_bound(ic, tether, segment_s=segment_s, warm_start="reference", **kw),
            "zero": retrieval_bound(ic, tether, segment_s=segment_s, warm_start="zero", **kw),
            "refined_reference": retrieval_bound(ic, tether, segment_s=refine_s, warm_start="reference", **kw)}
    t_coarse = [r.extra["time_to_target_s"] for k, r in runs.items() if not k.startswith("refined")]
    t_coarse = [t for t in t_coarse if t is not None]
    best = min(t_coarse) if t_coarse else None
    fine = runs["refined_reference"].extra["time_to_target_s"]
    out = {"duration_rad": duration_rad, "segment_s": segment_s, "refine_s": refine_s,
           "angle_limit_deg": angle_limit_deg, "reference": runs["reference"].reference,
           "bound_time_to_target_s": best,
           "start_spread": (max(t_coarse) - best) / best if best else None,
           "refinement_change": (fine - best) / best if (best and fine) else None,
           "runs": {k: r.summary() for k, r in runs.items()}}
    if progress:
        for k, r in runs.items():
            e = r.extra
            print(f"retrieval {k}: time to {e['target_length_ratio'] * tether.full_length:g} m "
                  f"{e['time_to_target_s']} s ({r.status}); replay final length {e.get('replay_final_length_m')} m, "
                  f"max |theta| {e.get('replay_max_theta_deg'):.2f} deg, max |phi| {e.get('replay_max_phi_deg'):.2f} deg, "
                  f"replay error {r.replay_error:.1e}, solve {r.solve_s:.1f} s", flush=True)
        print(f"reference: {out['reference']['final_length_m']:.0f} m after {duration_rad:g} rad, time to target "
              f"{out['reference']['time_to_target_s']}", flush=True)
    return out


def _check_job(item) -> dict:
    """:func:`trust_checks` of one ``(task, seed, kwargs)`` item (for :func:`tether_env.parallel.run_cases`)."""
    import warnings

    task_name, seed, kwargs = item
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return trust_checks(task_name, [seed], progress=False, **kwargs)["seeds"][str(seed)]


def bounds_main(args) -> dict:
    """``python -m baselines.optimal --task NAME ...``: the bounds of held-out seeds, written as JSON."""
    from tether_env.env import parse_env_kwargs
    from agents.evaluate import HELDOUT_SEED0
    from tether_env.env import prebuild_cache
    from tether_env.parallel import run_cases
    from tether_env.tasks import task as get_task

    spec = get_task(args.task)
    overrides = parse_env_kwargs(args.env_kwargs)
    seed0 = HELDOUT_SEED0 if args.seed0 is None else args.seed0
    seeds = [seed0 + k for k in range(args.seeds)]
    out = args.out or bound_data_path(spec.name)
    segment_s = default_segment_s(spec.name) if args.segment_s is None else args.segment_s
    old = load_bounds(spec.name, out) if args.resume else None
    if old is not None and (old.get("env_kwargs") != _jsonable(spec.env_kwargs(**overrides))
                            or old.get("segment_s") != segment_s):
        raise SystemExit(f"{out} holds bounds for other env kwargs or segments; not resuming")
    todo = [s for s in seeds if old is None or str(s) not in old["seeds"]
            or str(old["seeds"][str(s)].get("status", "")).startswith("error")]
    t0 = time.perf_counter()
    data = compute_task_bounds(spec.name, todo, segment_s, overrides, backend=args.backend, workers=args.workers,
                               address=args.address, flexible_replay=not args.no_flexible)
    if old is not None:
        merged = dict(old["seeds"])
        merged.update(data["seeds"])
        data["seeds"] = {str(s): merged[str(s)] for s in sorted(int(k) for k in merged)}
        c = old.get("compute", {})
        data["compute"]["wall_s"] += c.get("wall_s", 0.0)
        data["compute"]["solve_s_total"] += c.get("solve_s_total", 0.0)
        data["compute"]["job_s_total"] += c.get("job_s_total", 0.0)
        if "checks" in old and not args.checks:
            data["checks"] = old["checks"]
    if args.checks:
        kw = {"segment_s": segment_s, "overrides": overrides}
        if args.refine_s is not None:
            kw["refine_s"] = args.refine_s
        check_seeds = seeds[: args.checks]
        t1 = time.perf_counter()
        res = run_cases(_check_job, [(spec.name, s, kw) for s in check_seeds], prepare=prebuild_cache, backend=args.backend,
                        workers=args.workers, address=args.address, desc=f"checks {spec.name}")
        opts = f"--checks {args.checks}" + (f" --refine-s {args.refine_s:g}" if args.refine_s is not None else "")
        data["checks"] = {"segment_s": segment_s, "refine_s": kw.get("refine_s", segment_s / 2.0), "options": opts,
                          "seeds": {str(s): r for s, r in zip(check_seeds, res)}, "wall_s": time.perf_counter() - t1}
    data["compute"]["this_run_wall_s"] = time.perf_counter() - t0
    parts = [f"python -m baselines.optimal --task {spec.name} --seeds {args.seeds}"]
    if seed0 != HELDOUT_SEED0:
        parts.append(f"--seed0 {seed0}")
    if args.segment_s is not None:
        parts.append(f"--segment-s {args.segment_s:g}")
    if "checks" in data and data["checks"].get("options"):
        parts.append(data["checks"]["options"])
    if args.env_kwargs:
        parts.append("--env-kwargs " + " ".join(args.env_kwargs))
    parts.append(f"--out {os.path.relpath(out) if not os.path.isabs(args.out or '') else out}")
    write_bounds(data, out, " ".join(parts))
    summary = bounds_summary(data)
    print(summary)
    return data


def bounds_summary(data: dict) -> str:
    """A few lines on a bounds file: seeds, bound against the reference, replay agreement, compute time."""
    from tether_env.tasks import task as get_task

    spec = get_task(data["task"])
    key = spec.primary_metric
    recs = [r for r in data["seeds"].values() if "metrics" in r and r["metrics"].get(key) is not None]
    lines = [f"{data['task']}: bounds on {len(recs)} of {len(data['seeds'])} seeds ({key}, "
             f"{'larger' if spec.maximize else 'smaller'} is better)"]
    if recs:
        b = np.array([r["metrics"][key] for r in recs])
        ref = np.array([r["reference"][key] for r in recs])
        worse = int(np.sum(b < ref) if spec.maximize else np.sum(b > ref))
        rep = max(r.get("replay_error", 0.0) for r in recs)
        lines.append(f"  bound mean {b.mean():.6g} (std {b.std():.3g}), reference mean {ref.mean():.6g}, "
                     f"ratio of means {b.mean() / ref.mean():.4f}; seeds where the bound is worse than the "
                     f"reference: {worse}; largest replay error {rep:.2e}")
        fl = [r["flexible_open_loop"].get(key) for r in recs if "flexible_open_loop" in r]
        fl = [v for v in fl if v is not None]
        if fl:
            lines.append(f"  the controls on the flexible model: mean {np.mean(fl):.6g}, success "
                         f"{sum(bool(r['flexible_open_loop'].get('success')) for r in recs)}/{len(recs)}")
    c = data.get("compute", {})
    lines.append(f"  compute: {c.get('wall_s', 0.0):.0f} s wall ({c.get('workers')} workers), solves "
                 f"{c.get('solve_s_total', 0.0):.0f} s, jobs {c.get('job_s_total', 0.0):.0f} s")
    if "checks" in data:
        for sd, e in data["checks"]["seeds"].items():
            lines.append(f"  check seed {sd}: start spread {e.get('start_spread')}, refinement change "
                         f"{e.get('refinement_change')} ({e.get('refined_compared_with')})")
    return "\n".join(lines)


def main(argv=None) -> dict:
    parser = argparse.ArgumentParser(
        prog="python -m baselines.optimal",
        description="Optimal-control bounds on the rigid model: the benchmark's per-seed bounds (--task), or the "
                    "Case 2 study against the reference law (no --task)")
    parser.add_argument("--task", default=None, help="benchmark task: compute its bounds for held-out seeds")
    parser.add_argument("--seeds", type=int, default=50, help="with --task: how many held-out seeds")
    parser.add_argument("--seed0", type=int, default=None, help="with --task: first seed (default the held-out 1000000)")
    parser.add_argument("--segment-s", type=float, default=None,
                        help="with --task: control hold [s] (default the task's control_dt; 60 s for retrieval)")
    parser.add_argument("--checks", type=int, default=0,
                        help="with --task: trust checks (other warm starts, finer hold) on the first K seeds")
    parser.add_argument("--refine-s", type=float, default=None, help="with --checks: the finer hold [s]")
    parser.add_argument("--env-kwargs", nargs="*", default=None, help="with --task: overrides, key=value")
    parser.add_argument("--resume", action="store_true", help="with --task: keep the seeds already in --out")
    parser.add_argument("--no-flexible", action="store_true", help="with --task: skip the replay on the flexible model")
    parser.add_argument("--backend", default="local", choices=("local", "ray"))
    parser.add_argument("--address", default=None, help="Ray cluster address (--backend ray)")
    parser.add_argument("--workers", type=int, default=None, help="local worker processes (default: every core)")
    parser.add_argument("--quick", action="store_true", help="2 rad with 120 s segments (a smoke test, not the numbers)")
    parser.add_argument("--retrieval", action="store_true", help="also the minimum-time retrieval to 0.4 km")
    parser.add_argument("--out", default=None, help="write the JSON here (with --task: default "
                        "data/bounds/bounds_<task>.json)")
    args = parser.parse_args(argv)
    if args.task is not None:
        try:
            return bounds_main(args)
        except ValueError as e:
            parser.error(str(e))
    kw = dict(duration_rad=2.0, segment_s=120.0, refine_s=60.0) if args.quick else {}
    t0 = time.perf_counter()
    study = stationkeeping_study(**kw)
    study["wall_s"] = time.perf_counter() - t0
    print(study_markdown(study))
    if args.retrieval:
        t1 = time.perf_counter()
        study["retrieval"] = retrieval_study(**kw)
        study["retrieval"]["wall_s"] = time.perf_counter() - t1
    study["wall_s"] = time.perf_counter() - t0
    print(f"wall time {study['wall_s']:.0f} s")
    if args.out:
        with open(args.out, "w") as fh:
            json.dump(study, fh, indent=1)
    return study


if __name__ == "__main__":
    main()
