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
  :mod:`tether_env.rigid` are not called): the mass parameters of Eqs. 4-5, the generalized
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
through :class:`tether_env.rigid.RigidSimulator` and give it back), an upper estimate of the true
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
  :class:`tether_env.rigid.RigidSimulator`, control every 1 s, as ``baselines/reproduce.py`` runs
  it) spends from the same initial state.
* :func:`retrieval_bound` -- Case 3 retrieval (tension and current): the least time to reach
  the target length (0.4 km), or the least length after a fixed horizon, with
  ``|theta|, |phi| <= angle_limit`` at the segment boundaries, ``T`` in ``[0, T_max]``,
  ``|I| <= I_max`` and the deployer's reel-speed limit.

Both are built on :class:`ShootingProblem`, which takes any objective and constraints on the node
states, the controls and (optionally free) horizon; a deployment (final-length error, minimum
time) is the same few lines.

Replay tolerance (``REPLAY_RTOL`` = 1e-4, relative): measured differences between CasADi's costs
and the replay on :class:`tether_env.rigid.RigidSimulator` (RK4 at <= 0.85 s, trapezoid on 1 s
samples) are ~1e-9 for the Case 2 bounds over 20 rad and ~2e-5 for the minimum-time retrieval
(segments of ~44 s, RK4 steps of ~5 s, down to 0.4 km).

Command (the measurements of the four Case 2 initial states, with the checks)::

    nice -n 19 python -m baselines.optimal [--retrieval] [--quick] [--out FILE.json]
"""
from __future__ import annotations

import argparse
import json
import math
import time
from dataclasses import dataclass, field

import numpy as np

from tether_env.params import DEFAULT_CONTROL_DT, InitialConditions, NumericsParams, TetherParams, check_real

N_STATE = 6  # [theta, theta', phi, phi', lambda, lambda']
DEFAULT_SUBSTEP_RAD = 0.01  # largest RK4 step inside a segment [rad of w t] (8.5 s for Table 1)
WARM_STARTS = ("reference", "zero", "reference+noise")
REPLAY_RTOL = 1e-4  # relative agreement demanded between CasADi's costs and the replay's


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


def segment_function(tether: TetherParams, locked: bool, substeps: int):
    """CasADi ``F(x0, u, tau0, h) -> (x1, J_theta, J_phi)`` over one segment of ``h`` rad.

    ``u = [I]`` (locked reel) or ``[I, T]`` [A, N], held constant; ``substeps`` RK4 steps of
    ``h / substeps``; the field is evaluated at each stage time. ``J_theta``, ``J_phi`` are the
    segment's ``1/2 int theta^2 d tau`` and ``1/2 int phi^2 d tau`` (RK4 quadratures).
    """
    ca = _casadi()
    nu = 1 if locked else 2
    x0 = ca.SX.sym("x0", N_STATE)
    u = ca.SX.sym("u", nu)
    tau0 = ca.SX.sym("tau0")
    h = ca.SX.sym("h")
    current = u[0]
    tension = 0.0 if locked else u[1]

    def f(xa, tau):
        x = xa[:N_STATE]
        dx = rigid_rhs_expr(ca, x, current, tension, tau, tether, locked)
        return ca.vertcat(dx, 0.5 * x[0] ** 2, 0.5 * x[2] ** 2)

    xa = ca.vertcat(x0, 0.0, 0.0)
    dt = h / substeps
    for k in range(substeps):
        t = tau0 + k * dt
        k1 = f(xa, t)
        k2 = f(xa + 0.5 * dt * k1, t + 0.5 * dt)
        k3 = f(xa + 0.5 * dt * k2, t + 0.5 * dt)
        k4 = f(xa + dt * k3, t + dt)
        xa = xa + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return ca.Function("segment", [x0, u, tau0, h], [xa[:N_STATE], xa[N_STATE], xa[N_STATE + 1]],
                       ["x0", "u", "tau0", "h"], ["x1", "J_theta", "J_phi"])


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
        substeps: RK4 steps per segment; default ``ceil(longest segment in rad / 0.01)`` (with
            ``free_time``, the longest segment that ``max_duration_rad`` allows).
        free_time: the horizon is a decision variable ``T`` [rad of ``w t``], within
            ``(0, max_duration_rad]``; segment ``k`` lasts ``T (t_{k+1} - t_k) / t_N``.
        max_duration_rad: upper bound on ``T`` (``free_time`` only; default the horizon of ``times``).

    After construction: ``X`` (6 x (N+1) node states), ``U`` (nu x N controls) and, with
    ``free_time``, ``T`` are CasADi MX symbols; ``J_theta``, ``J_phi``, ``J_I`` the cost
    expressions (rad^2 rad, A^2 rad). Bounds on nodes and controls are the arrays ``lbx_X``,
    ``ubx_X`` (6 x (N+1)), ``lbx_U``, ``ubx_U`` (nu x N), ``T_bounds``; add general constraints
    with :meth:`add_constraint` and solve with :meth:`solve`.
    """

    def __init__(self, tether: TetherParams, initial: InitialConditions, times, locked: bool,
                 substeps: int | None = None, free_time: bool = False, max_duration_rad: float | None = None):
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
        self.fractions = self.h / self.tau[-1]
        if max_duration_rad is None:
            max_duration_rad = float(self.tau[-1])
        self.T_bounds = (1e-6 * max_duration_rad, float(max_duration_rad)) if self.free_time else None
        longest = float(np.max(self.fractions)) * max_duration_rad if self.free_time else float(np.max(self.h))
        if substeps is None:
            substeps = max(1, int(math.ceil(longest / DEFAULT_SUBSTEP_RAD - 1e-9)))
        self.substeps = int(substeps)
        self.segment = segment_function(tether, self.locked, self.substeps)
        self.X = ca.MX.sym("X", N_STATE, self.n + 1)
        self.U = ca.MX.sym("U", self.nu, self.n)
        if self.free_time:
            self.T = ca.MX.sym("T")
            h_row = self.T * ca.DM(self.fractions).T
            tau_row = self.T * ca.DM(np.concatenate([[0.0], np.cumsum(self.fractions)[:-1]])).T
        else:
            self.T = None
            h_row = ca.DM(self.h).T
            tau_row = ca.DM(self.tau[:-1]).T
        fmap = self.segment.map(self.n)
        x1, jth, jph = fmap(self.X[:, :-1], self.U, tau_row, h_row)
        self.defects = x1 - self.X[:, 1:]
        self.J_theta = ca.sum2(jth)
        self.J_phi = ca.sum2(jph)
        self.J_I = 0.5 * ca.sum2(self.U[0, :] ** 2 * h_row)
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
        self.lbx_U = np.full((self.nu, self.n), -ilim)
        self.ubx_U = np.full((self.nu, self.n), ilim)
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
        """Node states (6 x (N+1)), ``J_theta``, ``J_phi`` of a control history (nu x N) with CasADi's RK4."""
        controls = np.asarray(controls, dtype=float).reshape(self.nu, self.n)
        tau0, h = self.grid(horizon_rad)
        xs = np.empty((N_STATE, self.n + 1))
        xs[:, 0] = self.x0
        jth = jph = 0.0
        for k in range(self.n):
            x1, a, b = self.segment(xs[:, k], controls[:, k], tau0[k], h[k])
            xs[:, k + 1] = np.asarray(x1).ravel()
            jth += float(a)
            jph += float(b)
            if not np.all(np.isfinite(xs[:, k + 1])) or xs[4, k + 1] <= 0.0:
                xs[:, k + 1:] = xs[:, [k]]  # a diverging guess: hold the last sound state
                jth = jph = math.inf
                break
        return xs, jth, jph

    def current_cost(self, controls, horizon_rad: float | None = None) -> float:
        """Exact ``J_I = 1/2 sum I_k^2 h_k`` [A^2 rad] of a control history."""
        controls = np.asarray(controls, dtype=float).reshape(self.nu, self.n)
        return 0.5 * float(np.sum(controls[0] ** 2 * self.grid(horizon_rad)[1]))

    # -- solve ---------------------------------------------------------------------------------
    def solve(self, objective, guess_controls, ipopt_options: dict | None = None, guess_states=None,
              guess_horizon_rad: float | None = None):
        """Minimise ``objective`` from a guess (controls nu x N; node states by rollout unless given).

        Returns a dict: ``controls`` (nu x N), ``states`` (6 x (N+1)), ``horizon_rad``,
        ``objective``, ``J_theta``, ``J_phi``, ``J_I``, ``status`` (IPOPT's return status),
        ``success``, ``iterations``, ``solve_s`` (wall-clock time of the NLP solve [s]),
        ``max_defect``.
        """
        ca = self.ca
        guess = np.clip(np.asarray(guess_controls, dtype=float).reshape(self.nu, self.n), self.lbx_U, self.ubx_U)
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
        outputs = ca.Function("outputs", [w], [objective, self.J_theta, self.J_phi, self.J_I])
        solver = ca.nlpsol("shooting", "ipopt", {"x": w, "f": objective, "g": g}, opts)
        t0 = time.perf_counter()
        sol = solver(x0=w0, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
        solve_s = time.perf_counter() - t0
        stats = solver.stats()
        wopt = np.asarray(sol["x"]).ravel()
        nx = N_STATE * (self.n + 1)
        states = wopt[:nx].reshape((N_STATE, self.n + 1), order="F")
        controls = wopt[nx:nx + self.nu * self.n].reshape((self.nu, self.n), order="F")
        horizon = float(wopt[-1]) if self.free_time else float(self.tau[-1])
        obj, jth, jph, ji = (float(v) for v in outputs(wopt))
        gval = np.asarray(sol["g"]).ravel()
        return {"controls": controls, "states": states, "horizon_rad": horizon, "objective": obj, "J_theta": jth,
                "J_phi": jph, "J_I": ji, "status": str(stats.get("return_status")),
                "success": bool(stats.get("success")), "iterations": int(stats.get("iter_count", -1)),
                "solve_s": solve_s, "max_defect": float(np.max(np.abs(gval[:N_STATE * self.n]))) if self.n else 0.0}


# ------------------------------------------------------------------------------------------------
# the reference law and the replay on the project's simulator
# ------------------------------------------------------------------------------------------------
def reference_run(task_name: str, initial: InitialConditions, tether: TetherParams, duration_s: float,
                  numerics: NumericsParams | None = None, control_dt: float = DEFAULT_CONTROL_DT) -> dict:
    """The reference law on :class:`tether_env.rigid.RigidSimulator`, as ``baselines/reproduce.py`` runs it.

    :class:`baselines.policy.ReferenceController` with the task's Table 1 gains, no wave
    absorption, ``length_rate_source="reel"``, a decision every ``control_dt`` [s] for
    ``round(duration_s / control_dt)`` steps. The current recorded at sample ``k`` is the one
    applied over the interval that ends there (the first sample carries the first command).

    Returns ``{"history", "applied_current" [A per interval], "applied_tension" [N or None per
    interval], "control_dt", "horizon_s", "costs"}``; ``costs`` from
    :func:`tether_env.analysis.libration_costs` plus ``J_I_exact`` (``1/2 sum I^2 dtau`` of the
    zero-order hold) and ``status``.
    """
    from tether_env.analysis import libration_costs
    from tether_env.rigid import RigidSimulator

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
    from tether_env.simulation import history_from_rows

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
    """Replay piecewise-constant controls through :class:`tether_env.rigid.RigidSimulator`.

    Args:
        controls: ``(nu, N)`` or ``(N,)``: the current [A] of each segment, and the tension [N]
            as a second row when the reel is not locked.
        times: the ``N + 1`` segment boundaries [s].
        initial, tether, numerics: the simulator's.
        locked: reel locked (``tension=None``) on every segment.
        record_dt: each segment is advanced in equal pieces of at most this [s], with the same
            control, and measured after each (the samples of the cost integrals).

    Returns ``{"history", "costs", "status", "final_state"}``: ``costs`` from
    :func:`tether_env.analysis.libration_costs` (trapezoid on the samples) plus ``J_I_exact``
    (``1/2 sum I_k^2 h_k``) and ``final_length_m``.
    """
    from tether_env.analysis import libration_costs
    from tether_env.rigid import RigidSimulator
    from tether_env.simulation import history_from_rows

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
        raise ValueError(f"initial must be a tether_env.params.InitialConditions, got {type(initial).__name__}")
    if not isinstance(tether, TetherParams):
        raise ValueError(f"tether must be a tether_env.params.TetherParams, got {type(tether).__name__}")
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
        if arr.size != problem.nu * problem.n or not np.all(np.isfinite(arr)):
            raise ValueError(f"warm_start as an array must hold {problem.nu * problem.n} finite numbers "
                             f"(controls per segment), got shape {arr.shape}")
        return arr.reshape(problem.nu, problem.n), "array"
    if name_or_array not in WARM_STARTS:
        raise ValueError(f"warm_start must be one of {', '.join(repr(w) for w in WARM_STARTS)} or an array, "
                         f"got {name_or_array!r}")
    if name_or_array == "zero":
        g = np.zeros((problem.nu, problem.n))
        if not problem.locked:
            g[1] = ref_controls[1] if ref_controls is not None else 0.0
        return g, "zero"
    g = np.array(ref_controls, dtype=float, copy=True)
    if name_or_array == "reference+noise":
        rng = np.random.default_rng(seed)
        g[0] = g[0] + noise_a * rng.standard_normal(problem.n)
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
        replay: replay the result through :class:`tether_env.rigid.RigidSimulator`.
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
                       free_time=False, max_duration_rad=None):
    prob = ShootingProblem(tether, initial, times, locked=False, substeps=substeps, free_time=free_time,
                           max_duration_rad=max_duration_rad)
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
                    ipopt_options: dict | None = None) -> BoundResult:
    """Fastest or deepest retrieval the rigid model allows under libration limits (Case 3).

    Controls per segment: current ``|I| <= tether.current_limit`` [A] and deployer tension
    ``T`` in ``[0, tether.tension_limit]`` [N] (Eq. 3, ``u = T / ((m2 + m_t) L_f w^2)``). At every
    segment boundary: ``|theta|, |phi| <= angle_limit_deg``, ``lambda >= target_length_ratio`` and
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
    prob = _retrieval_problem(tether, initial, times, angle_limit, target, vmax_nd, current_budget, substeps)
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
                                       free_time=True, max_duration_rad=min(duration_rad, 1.25 * t_guess))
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
    controls[1] = np.clip(controls[1], 0.0, tether.tension_limit)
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
    replayed on :class:`tether_env.rigid.RigidSimulator` (``replay_error``).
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


def main(argv=None) -> dict:
    parser = argparse.ArgumentParser(description="Optimal-control bound for Case 2 stationkeeping vs the reference law")
    parser.add_argument("--quick", action="store_true", help="2 rad with 120 s segments (a smoke test, not the numbers)")
    parser.add_argument("--retrieval", action="store_true", help="also the minimum-time retrieval to 0.4 km")
    parser.add_argument("--out", default=None, help="write the study as JSON here")
    args = parser.parse_args(argv)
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
