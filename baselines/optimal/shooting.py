"""Direct multiple shooting on the rigid model (CasADi, IPOPT): :class:`ShootingProblem`.

The state at every segment boundary and the controls of every segment (piecewise constant, held
over one or several segments) are the decision variables; the state continuity across the
boundaries is an equality constraint; objectives and further constraints are any CasADi
expressions of the nodes, the controls and (optionally free) the horizon.
"""
from __future__ import annotations

import math
import time

import numpy as np

from tether_env.sim.params import InitialConditions, TetherParams

from .model import DEFAULT_SUBSTEP_RAD, N_STATE, import_casadi, initial_state_array, segment_function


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
        ca = import_casadi()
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
        self._set_default_bounds(initial, tether)

    def _set_default_bounds(self, initial: InitialConditions, tether: TetherParams) -> None:
        """``x0`` and the bounds on the decision variables: the initial node fixed, ``lambda > 0``
        elsewhere (the length fixed with the reel locked), the current within ``current_limit`` [A]
        and the tension within ``[0, tension_limit]`` [N]."""
        self.x0 = initial_state_array(initial)
        if self.locked:
            self.x0[5] = 0.0  # the reel is locked: lambda' = 0 (as RigidSimulator does)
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
