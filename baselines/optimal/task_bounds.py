"""The benchmark's bounds: one per task and held-out seed (:func:`task_bound`).

The episode is the one ``tether_env.env.make_env(task).reset(seed)`` starts (:func:`seed_case`).
Nodes at the environment's samples (every ``control_dt``) and controls held one control step (60 s
for the current-only tasks, 10 s for the deployment: the bound optimises over exactly the controls
the agents have, and the reference's own commands are a point of it), so ``J_theta``, ``J_phi``
and ``J_I`` are the environment's own trapezoids on its samples. The minimum-time retrieval has
equal free-length segments of about 60 s (:func:`baselines.optimal.problems.retrieval_bound`).
"""
from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from tether_env.core.rigid import inverse_time_scale, rigid_rhs
from tether_env.sim.params import TetherParams, kernel_params
from tether_env.tasks import Task
from tether_env.tasks import task as get_task

from .cases import (
    MIN_TENSION_N, TRACKING_BANDWIDTH, TRACKING_DAMPING, SeedCase, reference_episode, replay_in_env, seed_case,
)
from .constraints import (
    ANGLE_MARGIN, FEASIBILITY_TOL, LENGTH_MARGIN, constraint_violation, impose_success_conditions, imposed_conditions,
)
from .model import DEFAULT_SUBSTEP_RAD, N_STATE, initial_state_array
from .problems import initial_guess, retrieval_bound
from .replay import segment_average
from .shooting import ShootingProblem

BENCHMARK_SEGMENT_S = 60.0  # control hold of the bounds [s]: the current-only tasks' control_dt, 6 of the reel tasks'
BOUND_METRICS = ("J_theta", "J_phi", "J_phi_theta", "J_I", "max_angle_deg", "final_angle_deg", "final_length_m",
                 "time_to_target_rad", "drag_impulse_Ns")
DEFECT_TOL = 1e-6  # largest shooting defect (nondimensional state) of a point counted as a trajectory of the model
NLP_RESOLUTION = 0.05  # largest h * inverse_time_scale of the bound's RK4 substeps (RigidSimulator uses 0.1)


def default_segment_s(task_name: str) -> float:
    """The bound's control hold for a task [s]: its ``control_dt`` (60 s current only, 10 s with
    the reel), so that the bound optimises over the controls the policies have; for the
    minimum-time retrieval :data:`BENCHMARK_SEGMENT_S` (60 s: the free-horizon problem has equal
    segments, which cannot be whole control steps; refining them is one of the trust checks)."""
    spec = get_task(task_name)
    if spec.primary_metric == "time_to_target_rad":
        return BENCHMARK_SEGMENT_S
    return float(spec.env_kwargs()["control_dt"])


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


def _objective_value(primary: str, roll: dict) -> float:
    """The minimised value of a rollout: ``J_theta + J_phi`` on the nodes, or the along-track impulse (minus the drag)."""
    if primary == "drag_impulse_Ns":
        return roll["impulse_y"]
    return roll["J_theta_nodes"] + roll["J_phi_nodes"]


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


def _node_states(history: dict, times, tether: TetherParams) -> np.ndarray:
    """A recorded episode's state ``(6, N + 1)`` at the node times [s] (Table 1 notation; linear
    interpolation of the samples, the last one held after an early end)."""
    w, lf = tether.orbit_rate, tether.full_length
    cols = (history["theta"], history["theta_rate"] / w, history["phi"], history["phi_rate"] / w,
            history["length"] / lf, history["length_rate"] / (lf * w))
    return np.array([np.interp(times, history["time_s"], c) for c in cols])


def _column_average(values, control_dt: float, edges) -> np.ndarray:
    return segment_average(values, control_dt, edges)


def resolved_substeps(tether: TetherParams, times, states, controls_per_segment, locked: bool,
                      resolution: float = NLP_RESOLUTION) -> np.ndarray:
    """RK4 substeps per segment so that ``h s <= resolution`` at both ends of every segment.

    ``s`` is :func:`tether_env.core.rigid.inverse_time_scale` of the node state (rates, relative length
    rate, accelerations) under the segment's controls ``(nu, N)``; never fewer than the default
    ``ceil(h / 0.01 rad)``. A deployment from 0.4 km at 15 m/s has ``s`` ~ 32 /rad at the start
    (8 substeps of a 10 s segment) and ~1 after a few minutes (2 substeps).
    """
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


# ------------------------------------------------------------------------------------------------
# the fixed-horizon tasks: stationkeeping, robust_stationkeeping, electrodynamic, deployment
# ------------------------------------------------------------------------------------------------
@dataclass
class _FixedHorizon:
    """One fixed-horizon bound's problem data: the node times [s], each segment's control column,
    ``J_I``'s column weights [rad], the column edges [s], the ``J_I`` budget [A^2 rad] and the
    imposed success conditions (:func:`imposed_conditions`)."""

    case: SeedCase
    spec: Task
    times: np.ndarray
    index: np.ndarray
    weights: np.ndarray | None
    col_edges: np.ndarray
    budget: float
    imposed: tuple
    reference_metrics: dict

    @classmethod
    def setup(cls, case: SeedCase, reference: dict, segment_s: float, node_dt: float | None) -> "_FixedHorizon":
        spec = get_task(case.task)
        times, index, weights = _task_grid(case, segment_s, node_dt)
        budget = math.inf if spec.primary_metric == "drag_impulse_Ns" else float(reference["metrics"]["J_I"])
        imposed = imposed_conditions(case.task, reference)
        col_edges = np.concatenate([[0.0], times[1:][np.r_[np.diff(index) > 0, True]]])
        return cls(case, spec, times, index, weights, col_edges, budget, imposed, reference["metrics"])

    def build(self, substeps):
        """The shooting problem and its objective, with ``substeps`` RK4 steps per segment."""
        case, spec = self.case, self.spec
        lf = case.tether.full_length
        prob = ShootingProblem(case.tether, case.initial, self.times, locked=case.locked, control_index=self.index,
                               mission_current=case.mission_current, current_weights=self.weights, substeps=substeps)
        prob.lbx_U[0, :], prob.ubx_U[0, :] = case.current_range
        if not case.locked:
            prob.lbx_U[1, :] = MIN_TENSION_N
            prob.ubx_U[1, :] = case.tension_max
        if not case.locked:
            vmax = case.tether.reel_speed_limit / (lf * case.tether.orbit_rate)
            prob.lbx_X[5, 1:] = -vmax * (1.0 - 1e-9)
            prob.ubx_X[5, 1:] = vmax * (1.0 - 1e-9)
            prob.ubx_X[4, 1:] = 1.0  # the deployer holds L_f
        impose_success_conditions(prob, spec, self.imposed, lf, reel=not case.locked)
        if spec.primary_metric == "drag_impulse_Ns":
            objective = prob.impulse_y / max(abs(self.reference_metrics["drag_impulse_Ns"]), 1.0)
        else:
            prob.add_constraint(prob.J_I, -np.inf, self.budget)
            objective = prob.J_theta_nodes + prob.J_phi_nodes
        return prob, objective

    def commands_on_columns(self, run: dict) -> np.ndarray:
        """A recorded run's commands (total current [A], tension [N]) averaged over each control column."""
        case = self.case
        cmd = run["commands"]
        total = np.clip(case.mission_current + cmd[:, 0], -case.tether.current_limit, case.tether.current_limit)
        rows = [_column_average(total, case.control_dt, self.col_edges)]
        if not case.locked:
            rows.append(_column_average(np.maximum(cmd[:, 1], 0.0), case.control_dt, self.col_edges))
        return np.vstack(rows)

    def warm_start(self, reference: dict):
        """``(run, controls, node states)`` of the warm start.

        With the reel locked the model is stable and the reference's own commands in the benchmark
        environment, rolled out on the rigid model, are a trajectory of it (no run, no states). With
        the reel the length grows like exp(sqrt(3) w t) open loop, so a 20 rad rollout of recorded
        commands goes anywhere; the reference policy is then run closed loop on the rigid model (the
        task's env with model="rigid") and its commands and states are the warm start.
        """
        case = self.case
        if case.locked:
            return None, self.commands_on_columns(reference), None
        ws_run = reference_episode(case.task, case.seed, case.replay_overrides(), model="rigid")
        return ws_run, self.commands_on_columns(ws_run), _node_states(ws_run["history"], self.times, case.tether)

    def solve(self, warm_start, noise_a, noise_seed, ipopt_options, ref_controls, ref_states) -> dict:
        """Solve from the warm start; with the reel, solve again with more RK4 substeps while the
        optimum moves faster than the substeps resolve (at most three passes). Returns ``problem``,
        ``solution``, ``guess``, ``guess_name``, ``solve_s``, ``iterations``, ``passes``."""
        case, times, index = self.case, self.times, self.index
        substeps = None  # the default: steps of at most 0.01 rad (8.5 s), enough at fixed length
        if not case.locked:  # resolve the fast start of a short tether (see resolved_substeps)
            substeps = resolved_substeps(case.tether, times, ref_states, ref_controls[:, index], case.locked)
        prob, objective = self.build(substeps)
        guess, guess_name = initial_guess(warm_start, prob, ref_controls, noise_a, noise_seed)
        if warm_start == "zero":
            guess[0] = np.clip(case.mission_current, *case.current_range)
        sol = prob.solve(objective, guess, ipopt_options, guess_states=ref_states)
        solve_s, iterations, passes = sol["solve_s"], sol["iterations"], 1
        while not case.locked and passes < 3:  # the optimum may move faster than the warm start did
            need = resolved_substeps(case.tether, times, sol["states"], sol["controls"][:, index], case.locked)
            if np.all(need <= prob.substeps_per_segment):
                break
            prob, objective = self.build(np.maximum(need, prob.substeps_per_segment))
            sol = prob.solve(objective, sol["controls"], ipopt_options, guess_states=sol["states"])
            solve_s += sol["solve_s"]
            iterations += sol["iterations"]
            passes += 1
        return {"problem": prob, "solution": sol, "guess": guess, "guess_name": guess_name, "solve_s": solve_s,
                "iterations": iterations, "passes": passes}

    def admissible(self, prob: ShootingProblem, u) -> np.ndarray:
        """Controls clipped to their bounds, the control current scaled down to meet the ``J_I`` budget."""
        budget, case = self.budget, self.case
        u = np.clip(u, prob.lbx_U, prob.ubx_U)
        if budget < math.inf and prob.current_cost(u) > budget:
            u = u.copy()
            u[0] = case.mission_current + (u[0] - case.mission_current) * math.sqrt(
                budget / prob.current_cost(u)) * (1.0 - 1e-12)
        return u

    def assess(self, prob: ShootingProblem, u, x):
        """Costs of a candidate: its rollout (reel locked) or its multiple-shooting point (reel)."""
        if self.case.locked or x is None:
            x = prob.rollout_full(u)["states"]
        ev = prob.evaluate(u, x)
        viol = constraint_violation(self.case, ev, self.budget, self.imposed)
        if ev["max_defect"] > DEFECT_TOL:
            viol = max(viol, math.inf if not math.isfinite(ev["max_defect"]) else ev["max_defect"])
        return ev, viol


def _fixed_horizon_task_bound(case, reference, segment_s, warm_start, noise_a, noise_seed, node_dt, replay,
                              flexible_replay, ipopt_options) -> dict:
    """:func:`task_bound` of a fixed-horizon task: solved, never worse than a feasible warm start,
    replayed in the task's environment (``replay``, ``flexible_replay``)."""
    fh = _FixedHorizon.setup(case, reference, segment_s, node_dt)
    primary = fh.spec.primary_metric
    ws_run, ref_controls, ref_states = fh.warm_start(reference)
    run = fh.solve(warm_start, noise_a, noise_seed, ipopt_options, ref_controls, ref_states)
    prob, sol, guess_name = run["problem"], run["solution"], run["guess_name"]
    cand = fh.admissible(prob, sol["controls"])
    ev, viol = fh.assess(prob, cand, sol["states"])
    ws = fh.admissible(prob, ref_controls if guess_name != "zero" else run["guess"])
    ws_ev, ws_viol = fh.assess(prob, ws, ref_states if guess_name != "zero" else None)
    status = sol["status"]
    value, ws_value = _objective_value(primary, ev), _objective_value(primary, ws_ev)
    if ws_viol <= FEASIBILITY_TOL and (viol > FEASIBILITY_TOL or value > ws_value):
        cand, ev, viol, value = ws, ws_ev, ws_viol, ws_value
        status += "; warm start kept"
    if ws_viol <= FEASIBILITY_TOL:
        assert value <= ws_value, "the bound must never be worse than its feasible warm start"
    nlp = _nlp_values(ev, value, case.tether.full_length)
    out = {"status": status, "ipopt_success": sol["success"], "iterations": run["iterations"],
           "solve_passes": run["passes"], "solve_s": run["solve_s"], "max_defect": ev["max_defect"],
           "constraint_violation": viol, "feasible": bool(viol <= FEASIBILITY_TOL),
           "current_budget": fh.budget if fh.budget < math.inf else None, "imposed_conditions": list(fh.imposed),
           "warm_start": guess_name, "warm_start_source": "reference commands in the benchmark env" if case.locked
           else "reference policy closed loop on the rigid model",
           "warm_start_value": ws_value, "warm_start_feasible": bool(ws_viol <= FEASIBILITY_TOL),
           "warm_start_nlp": {"J_phi_theta": ws_ev["J_theta_nodes"] + ws_ev["J_phi_nodes"], "J_I": ws_ev["J_I"],
                              "drag_impulse_Ns": -ws_ev["impulse_y"], "max_defect": ws_ev["max_defect"]},
           "nlp": nlp, "segments": int(prob.nc), "nodes": int(prob.n), "substeps": prob.substeps,
           "rk4_steps": int(prob.substeps_per_segment.sum()),
           "controls": _round_list(cand), "times": [float(t) for t in fh.col_edges]}
    if ws_run is not None:
        out["reference_rigid"] = _plain(ws_run["metrics"])
    _add_fixed_horizon_replays(out, fh, cand, ev["states"], nlp, replay, flexible_replay)
    return out


def _nlp_values(ev: dict, value: float, full_length: float) -> dict:
    """The optimiser's values of a candidate (:meth:`ShootingProblem.evaluate`), named as the metrics."""
    xs = ev["states"]
    return {"J_theta": ev["J_theta_nodes"], "J_phi": ev["J_phi_nodes"],
            "J_phi_theta": ev["J_theta_nodes"] + ev["J_phi_nodes"], "J_I": ev["J_I"],
            "J_theta_integral": ev["J_theta"], "J_phi_integral": ev["J_phi"], "drag_impulse_Ns": -ev["impulse_y"],
            "max_angle_deg": math.degrees(float(np.max(np.maximum(np.abs(xs[0]), np.abs(xs[2]))))),
            "final_angle_deg": math.degrees(max(abs(xs[0, -1]), abs(xs[2, -1]))),
            "final_length_m": float(xs[4, -1] * full_length), "objective": value, "max_defect": ev["max_defect"]}


def _add_fixed_horizon_replays(out: dict, fh: _FixedHorizon, cand, xs, nlp: dict, replay: bool,
                               flexible_replay: bool) -> None:
    """The controls ``cand`` replayed in the task's environment on the rigid model (``metrics``,
    ``replay_errors``; else the optimiser's values) and on the flexible one (``flexible_open_loop``);
    with the reel, the planned length ``xs[4]`` is tracked (:func:`controls_policy`)."""
    case, times = fh.case, fh.times
    lf = case.tether.full_length
    track = None
    if not case.locked:  # the planned length at the start of every step (the nodes are the steps)
        step_t = np.arange(case.n_steps) * case.control_dt
        track = (np.interp(step_t, times, xs[4]), np.interp(step_t, times, xs[5]))
        out["replay_tracking"] = {"bandwidth_per_orbit_rate": TRACKING_BANDWIDTH, "damping": TRACKING_DAMPING}
    if replay:
        rep = replay_in_env(case, cand, fh.col_edges, "rigid", track=track)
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
        cur = np.concatenate([[case.mission_current], cand[0, fh.index]])
        out["history"] = _history_summary({"time_s": times, "theta": xs[0], "phi": xs[2], "length": xs[4] * lf,
                                           "current": cur})
    if flexible_replay:
        fl = replay_in_env(case, cand, fh.col_edges, "flexible", track=track)
        out["flexible_open_loop"] = _plain(fl["metrics"])
        out["flexible_open_loop"]["max_tracking_correction_N"] = fl["max_tracking_correction_N"]


# ------------------------------------------------------------------------------------------------
# the retrieval: the least time to the target (retrieval_bound)
# ------------------------------------------------------------------------------------------------
def _retrieval_task_bound(case, reference, segment_s, warm_start, replay, flexible_replay, ipopt_options) -> dict:
    """:func:`task_bound` of the retrieval: :func:`retrieval_bound` to the far edge of the length
    tolerance, the angle limit :data:`ANGLE_MARGIN` inside the criterion's, replayed on the rigid
    model and (``flexible_replay``) flown on the flexible one with the planned length tracked."""
    spec = get_task(case.task)
    crit = spec.success
    limits = crit.path_limits()
    tol = limits["length_tolerance_m"]
    lf = case.tether.full_length
    w = case.tether.orbit_rate
    target = (spec.target_length + tol - LENGTH_MARGIN) / lf
    h = reference["history"]
    cmd = reference["commands"]
    ref = {"history": {k: h[k] for k in ("time_s", "theta", "theta_rate", "phi", "phi_rate", "length", "length_rate")},
           "applied_current": cmd[:, 0], "applied_tension": [None if t < 0 else float(t) for t in cmd[:, 1]],
           "control_dt": case.control_dt, "costs": {k: v for k, v in reference["metrics"].items()
                                                    if k in ("J_theta", "J_phi", "J_phi_theta", "J_I")}}
    duration = case.horizon_s * w  # the episode; at most the success criterion's reach-by time
    if limits["reach_by_rad"] is not None:
        duration = min(duration, limits["reach_by_rad"])
    # retrieval_bound takes its angle limit in degrees: the criterion's own, less the margin
    r = retrieval_bound(case.initial, case.tether, duration_rad=duration, segment_s=segment_s, objective="time",
                        target_length_ratio=target, angle_limit_deg=crit.max_angle_deg - math.degrees(ANGLE_MARGIN),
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
        h = r.replay_history  # judged by the criterion: the limits held, the length arrived at the end
        ok = (e["reached_target"] and not np.any(crit.angle_broken(h["theta"], h["phi"]))
              and bool(crit.arrived(end_len, spec.target_length)))
        metrics.update({"max_angle_deg": max_angle, "final_length_m": end_len, "success": bool(ok)})
        out["replay_errors"] = {"J_phi_theta": r.replay_error,
                                "final_length_m": abs(end_len - e["final_length_m"]) / tol}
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
        close = crit.arrived(lens, spec.target_length)
        out["flexible_open_loop"] = {
            "steps": steps, "terminated": fl["terminated"], "length_at_bound_time_m": float(lens[-1]),
            "min_length_m": float(np.min(lens)),
            "time_to_target_rad": float(fh["time_s"][np.argmax(close)] * w) if close.any() else None,
            "max_angle_deg": float(np.degrees(max(np.abs(fh["theta"]).max(), np.abs(fh["phi"]).max()))),
            "max_deflection_m": float(np.hypot(fh["deflection"][:, 0], fh["deflection"][:, 1]).max()),
            "max_tracking_correction_N": fl["max_tracking_correction_N"], "reason": fl["reason"]}
    return out
