"""The classic optimal-control bounds against the reference law: Case 2 stationkeeping, Case 3 retrieval.

* :func:`stationkeeping_bound` -- Case 2 (reel locked, current only, ``|I| <= current_limit``):
  minimise ``J_theta + J_phi`` over the episode subject to ``J_I <= `` a budget, by default the
  ``J_I`` the reference law (:func:`baselines.optimal.replay.reference_run`) spends from the same
  initial state.
* :func:`retrieval_bound` -- Case 3 retrieval (tension and current): the least time to reach the
  target length (0.4 km), or the least length after a fixed horizon, with
  ``|theta|, |phi| <= angle_limit`` at the segment boundaries, ``T`` in ``[0, T_max]``,
  ``|I| <= I_max`` and the deployer's reel-speed limit.

Both are warm-started from the reference law's own control history averaged over each segment
(:func:`initial_guess`) and built on :class:`baselines.optimal.shooting.ShootingProblem`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from tether_env.sim.params import DEFAULT_CONTROL_DT, InitialConditions, NumericsParams, TetherParams, check_real
from tether_env.tasks import task as get_task

from .model import segment_times
from .replay import BoundResult, reference_run, replay_rigid, segment_average
from .shooting import ShootingProblem

WARM_STARTS = ("reference", "zero", "reference+noise")


# ------------------------------------------------------------------------------------------------
# input checks and warm starts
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


def initial_guess(name_or_array, problem: ShootingProblem, ref_controls, noise_a: float, seed: int):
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
    guess, guess_name = initial_guess(warm_start, prob, ref_controls, noise_a, seed)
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
    spec = get_task("retrieval")
    initial = spec.initial if initial is None else initial
    tether = tether or TetherParams()
    duration_rad, segment_s = _check_common(initial, tether, duration_rad, segment_s, substeps)
    limits, control_dt = _retrieval_limits(spec, initial, tether, objective, target_length_ratio, angle_limit_deg,
                                           reel_speed_limit, current_budget, warm_start, control_dt, tension_max,
                                           substeps)
    w = tether.orbit_rate
    horizon_s = round(duration_rad / w / control_dt) * control_dt
    if reference is None:
        reference = reference_run("retrieval", initial, tether, horizon_s, numerics, control_dt)
    ref_costs = _reference_retrieval_costs(reference, limits.target * tether.full_length)
    times = segment_times(horizon_s, segment_s)
    prob = limits.problem(tether, initial, times)
    tensions = np.array([np.nan if t is None else t for t in reference["applied_tension"]], dtype=float)
    ref_controls = np.vstack([segment_average(reference["applied_current"], reference["control_dt"], times),
                              segment_average(np.nan_to_num(tensions), reference["control_dt"], times)])
    guess, guess_name = initial_guess(warm_start, prob, ref_controls, 0.3, 0)
    guess_states = reference_nodes(reference, times, tether)
    if objective == "final_length":
        stage_obj = prob.X[4, -1]
    else:  # mean length over the horizon: the first stage of the minimum-time problem
        stage_obj = prob.ca.sum2(0.5 * (prob.X[4, :-1] + prob.X[4, 1:]) * prob.ca.DM(prob.h).T) / float(prob.tau[-1])
    sol = prob.solve(stage_obj, guess, ipopt_options, guess_states=guess_states)
    stage = _Stage(prob, sol, times, sol["status"], sol["solve_s"], sol["iterations"])
    if objective == "time":
        stage = _minimum_time_stage(stage, limits, tether, initial, duration_rad, ipopt_options)
    return _retrieval_result(stage, limits, tether, initial, numerics, objective, angle_limit_deg, replay, ref_costs,
                             guess_name)


@dataclass(frozen=True)
class _RetrievalLimits:
    """The checked limits of a retrieval problem: ``angle_limit`` [rad], ``target`` (``lambda``),
    ``reel_speed_limit`` [m/s] and ``vmax_nd`` (it over ``L_f w``), ``current_budget`` [A^2 rad],
    ``tension_max`` [N], ``substeps`` (RK4 steps per segment, ``None``: the default)."""

    angle_limit: float
    target: float
    reel_speed_limit: float
    vmax_nd: float
    current_budget: float
    tension_max: float
    substeps: int | None

    def problem(self, tether, initial, times, free_time=False, max_duration_rad=None) -> ShootingProblem:
        """:func:`_retrieval_problem` with these limits."""
        return _retrieval_problem(tether, initial, times, self.angle_limit, self.target, self.vmax_nd,
                                  self.current_budget, self.substeps, free_time=free_time,
                                  max_duration_rad=max_duration_rad, tension_max=self.tension_max)


def _retrieval_limits(spec, initial, tether, objective, target_length_ratio, angle_limit_deg, reel_speed_limit,
                      current_budget, warm_start, control_dt, tension_max, substeps):
    """:func:`retrieval_bound`'s arguments checked (``ValueError`` naming the first bad one):
    ``(_RetrievalLimits, control_dt)``."""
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
    vmax_nd = reel_speed_limit / (tether.full_length * tether.orbit_rate)
    return _RetrievalLimits(angle_limit, target, reel_speed_limit, vmax_nd, current_budget, tension_max,
                            substeps), control_dt


def _reference_retrieval_costs(reference: dict, target_m: float) -> dict:
    """The reference run's costs with its ``final_length_m`` and ``time_to_target_s`` (first sample
    at or below ``target_m`` [m]; ``None`` if never)."""
    ref_costs = dict(reference["costs"])
    ref_len = reference["history"]["length"]
    ref_costs["final_length_m"] = float(ref_len[-1])
    hit = np.nonzero(ref_len <= target_m)[0]
    ref_costs["time_to_target_s"] = float(reference["history"]["time_s"][hit[0]]) if len(hit) else None
    return ref_costs


@dataclass
class _Stage:
    """A solved retrieval stage: the problem, IPOPT's solution, the node times [s], and the status,
    solve time [s] and iterations summed over the stages so far."""

    problem: ShootingProblem
    solution: dict
    times: np.ndarray
    status: str
    solve_s: float
    iterations: int


def _minimum_time_stage(stage: _Stage, limits: _RetrievalLimits, tether, initial, duration_rad,
                        ipopt_options) -> _Stage:
    """The second stage of the minimum-time retrieval (:func:`retrieval_bound`): from the first node
    of ``stage`` at the target, ``n2`` equal free-length segments with ``lambda_N = target`` and the
    time minimised; the first stage cut at the target when the second does not improve on it."""
    prob, sol, times = stage.problem, stage.solution, stage.times
    target = limits.target
    reached = np.nonzero(sol["states"][4] <= target * (1.0 + 1e-6))[0]
    if len(reached) == 0:
        return _Stage(prob, sol, times, stage.status + "; target not reached within duration_rad", stage.solve_s,
                      stage.iterations)
    n2 = int(reached[0])
    t_guess = float(prob.tau[n2])
    t2 = segment_times(float(times[n2]), float(times[n2]) / n2)  # n2 equal segments
    prob2 = limits.problem(tether, initial, t2, free_time=True, max_duration_rad=min(duration_rad, 1.25 * t_guess))
    prob2.lbx_X[4, -1] = prob2.ubx_X[4, -1] = target
    sol2 = prob2.solve(prob2.T, sol["controls"][:, :n2], ipopt_options, guess_states=sol["states"][:, :n2 + 1],
                       guess_horizon_rad=t_guess)
    solve_s = stage.solve_s + sol2["solve_s"]
    iterations = stage.iterations + sol2["iterations"]
    status = f"stage 1: {stage.status}; stage 2: {sol2['status']}"
    if sol2["max_defect"] < 1e-6 and sol2["horizon_rad"] <= t_guess * (1.0 + 1e-9):
        final_times = np.concatenate([[0.0], np.cumsum(prob2.grid(sol2["horizon_rad"])[1])]) / tether.orbit_rate
        return _Stage(prob2, sol2, final_times, status, solve_s, iterations)
    # the second stage did not improve on the first: keep the first, cut at the target
    cut = {**sol, "controls": sol["controls"][:, :n2], "states": sol["states"][:, :n2 + 1]}
    return _Stage(prob, cut, times[:n2 + 1], status + "; stage 1 kept", solve_s, iterations)


def _retrieval_result(stage: _Stage, limits: _RetrievalLimits, tether, initial, numerics, objective,
                      angle_limit_deg, replay: bool, ref_costs: dict, guess_name: str) -> BoundResult:
    """The :class:`BoundResult` of the last stage: controls clipped to their bounds, the target's
    first node, and (``replay``) the replay on the rigid simulator; ``ref_costs`` the reference's
    costs, ``guess_name`` the warm start's name."""
    final_sol, final_times = stage.solution, stage.times
    w, lf = tether.orbit_rate, tether.full_length
    controls = np.array(final_sol["controls"], dtype=float, copy=True)
    controls[0] = np.clip(controls[0], -tether.current_limit, tether.current_limit)
    controls[1] = np.clip(controls[1], 0.0, limits.tension_max)
    states = final_sol["states"]
    at_target = np.nonzero(states[4] <= limits.target * (1.0 + 1e-6))[0]
    extra = {"objective_name": objective, "target_length_ratio": limits.target,
             "angle_limit_deg": float(angle_limit_deg), "reel_speed_limit": limits.reel_speed_limit,
             "final_length_m": float(states[4, -1] * lf), "reached_target": bool(len(at_target)),
             "time_to_target_s": float(final_times[at_target[0]]) if len(at_target) else None,
             "max_defect": final_sol["max_defect"]}
    replay_costs = {}
    replay_history = None
    if replay:
        rep = replay_rigid(controls, final_times, initial, tether, numerics, locked=False)
        replay_costs = rep["costs"]
        h = replay_history = rep["history"]
        extra["replay_final_length_m"] = float(h["length"][-1])
        extra["replay_max_theta_deg"] = float(np.degrees(np.max(np.abs(h["theta"]))))
        extra["replay_max_phi_deg"] = float(np.degrees(np.max(np.abs(h["phi"]))))
        extra["replay_status"] = rep["status"]
    ji = 0.5 * float(np.sum(controls[0] ** 2 * np.diff(final_times))) * w
    return BoundResult(J_theta=final_sol["J_theta"], J_phi=final_sol["J_phi"], J_I=ji, controls=controls,
                       times=final_times, solve_s=stage.solve_s, replay_costs=replay_costs, status=stage.status,
                       current_budget=limits.current_budget, reference=ref_costs, warm_start=guess_name,
                       objective=final_sol["objective"], states=states,
                       iterations=stage.iterations, substeps=stage.problem.substeps, extra=extra,
                       replay_history=replay_history)
