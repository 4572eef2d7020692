"""The task's success rule as the optimiser's constraints, and how far a rollout is from them.

The rule is :class:`tether_env.tasks.SuccessCriterion`'s, not restated here: the limits come from
:meth:`~tether_env.tasks.SuccessCriterion.path_limits` (rad, m) and whether a trajectory breaks
one is the criterion's own predicate (``angle_broken``, ``final_broken``, ``arrived``). The solver
adds its own tolerances, documented below:

* the bound of a fixed-horizon task holds the success conditions the reference met on the episode
  (:func:`imposed_conditions`) at the node times after the start (the start is given), with the
  node bounds :data:`ANGLE_MARGIN` inside the angle limits and :data:`LENGTH_MARGIN` inside the
  length tolerance (:func:`impose_success_conditions`; IPOPT may relax a bound by ~1e-8);
* a rollout counts as feasible when no excess (:func:`success_excess`, :func:`constraint_terms`) is above
  :data:`FEASIBILITY_TOL` (:func:`constraint_violation`).

Deflection limits do not apply to the rigid model; a reach-by length condition is the retrieval's
objective (:func:`baselines.optimal.problems.retrieval_bound`), not a constraint.
"""
from __future__ import annotations

import math

import numpy as np

from tether_env.tasks import SuccessCriterion, Task
from tether_env.tasks import task as get_task

from .cases import SeedCase
from .shooting import ShootingProblem

ANGLE_MARGIN = 1e-6  # rad: node constraints are imposed this far inside the success criterion's angle limits
LENGTH_MARGIN = 1e-3  # m: and this far inside its length tolerance
FEASIBILITY_TOL = 1e-7  # rad (angles) and relative (length, J_I): what a rollout may exceed a limit by
SUCCESS_CONDITIONS = ("max_angle", "final_angle", "final_length")
_SMALLEST_EXCESS = math.ulp(0.0)  # the excess of a limit the criterion calls broken at the limit itself


def applicable_conditions(criterion: SuccessCriterion) -> tuple[str, ...]:
    """The conditions of :data:`SUCCESS_CONDITIONS` that ``criterion`` sets and a fixed horizon can hold:
    ``max_angle``, ``final_angle``, and ``final_length`` when the length is judged at the end."""
    limits = criterion.path_limits()
    out = []
    if limits["max_angle_rad"] is not None:
        out.append("max_angle")
    if limits["final_angle_rad"] is not None:
        out.append("final_angle")
    if limits["length_tolerance_m"] is not None and limits["reach_by_rad"] is None:
        out.append("final_length")
    return tuple(out)


def broken_conditions(criterion: SuccessCriterion, theta, phi, length, target_length: float) -> dict:
    """Per applicable condition (:func:`applicable_conditions`), whether the samples ``theta``, ``phi``
    [rad] and ``length`` [m] break it, by the criterion's predicates: ``max_angle`` --
    ``angle_broken`` at any sample; ``final_angle`` -- ``final_broken`` at the last; ``final_length``
    -- not ``arrived`` at ``target_length`` [m] at the last."""
    theta = np.asarray(theta, dtype=float)
    phi = np.asarray(phi, dtype=float)
    out = {}
    for name in applicable_conditions(criterion):
        if name == "max_angle":
            out[name] = bool(np.any(criterion.angle_broken(theta, phi)))
        elif name == "final_angle":
            out[name] = bool(criterion.final_broken(theta[-1], phi[-1]))
        else:
            out[name] = not bool(criterion.arrived(np.asarray(length, dtype=float)[-1], target_length))
    return out


def imposed_conditions(task_name: str, reference: dict) -> tuple[str, ...]:
    """The success conditions of the task (``max_angle``, ``final_angle``, ``final_length``) that the
    reference met on this episode: the bound is held to those (so that the reference's own controls
    stay a feasible point, and a horizon too short for the task still has a bound).

    ``reference``: the reference's recorded episode (:func:`baselines.optimal.cases.reference_episode`),
    whose ``history`` the criterion judges (:func:`broken_conditions`)."""
    if not isinstance(reference, dict) or "history" not in reference:
        raise ValueError("reference must be a recorded episode with a 'history' (baselines.optimal.reference_episode), "
                         f"got {type(reference).__name__}" + (f" with keys {sorted(reference)}"
                                                               if isinstance(reference, dict) else ""))
    spec = get_task(task_name)
    h = reference["history"]
    broken = broken_conditions(spec.success, h["theta"], h["phi"], h["length"], spec.target_length)
    return tuple(name for name, b in broken.items() if not b)


def impose_success_conditions(prob: ShootingProblem, spec: Task, imposed, full_length: float, reel: bool) -> None:
    """Bound the nodes of ``prob`` by the ``imposed`` conditions of ``spec``'s criterion: ``|theta|,
    |phi|`` after the start within the angle limit less :data:`ANGLE_MARGIN`, at the end within the
    final-angle limit less it; with the ``reel``, the last length within the tolerance less
    :data:`LENGTH_MARGIN` of the target (``full_length`` [m], ``lambda <= 1``: call this after the
    reel's own bounds). Conditions the criterion does not set are ignored."""
    limits = spec.success.path_limits()
    imposed = set(imposed) & set(applicable_conditions(spec.success))
    if "max_angle" in imposed:
        lim = limits["max_angle_rad"] - ANGLE_MARGIN
        for row in (0, 2):
            prob.lbx_X[row, 1:] = np.maximum(prob.lbx_X[row, 1:], -lim)
            prob.ubx_X[row, 1:] = np.minimum(prob.ubx_X[row, 1:], lim)
    if "final_angle" in imposed:
        lim = limits["final_angle_rad"] - ANGLE_MARGIN
        for row in (0, 2):
            prob.lbx_X[row, -1] = max(prob.lbx_X[row, -1], -lim)
            prob.ubx_X[row, -1] = min(prob.ubx_X[row, -1], lim)
    if reel and "final_length" in imposed:
        tol = limits["length_tolerance_m"] - LENGTH_MARGIN
        prob.lbx_X[4, -1] = (spec.target_length - tol) / full_length
        prob.ubx_X[4, -1] = min(1.0, (spec.target_length + tol) / full_length)


def _signed(excess: float, broken: bool) -> float:
    """``excess`` with the criterion's verdict as its sign: positive exactly when ``broken``. The
    criterion judges in its own units (degrees), the excess is in radians: the two differ only in the
    last bit at the limit, where the criterion decides."""
    if broken:
        return excess if excess > 0.0 else _SMALLEST_EXCESS
    return excess if excess <= 0.0 else 0.0


def success_excess(criterion: SuccessCriterion, states, target_length: float, full_length: float,
                   imposed=SUCCESS_CONDITIONS) -> dict:
    """Each ``imposed`` success condition's excess in the node states ``states`` (6 x (N+1), Table 1
    notation): ``max_angle`` [rad] over the nodes after the start, ``final_angle`` [rad] at the last,
    ``final_length`` (relative to the tolerance) at the last, from ``target_length`` [m] with
    ``lambda`` in units of ``full_length`` [m]. Positive exactly when the criterion says the nodes
    after the start break the condition (:func:`broken_conditions`)."""
    xs = np.asarray(states, dtype=float)
    limits = criterion.path_limits()
    ang = np.maximum(np.abs(xs[0]), np.abs(xs[2]))
    broken = broken_conditions(criterion, xs[0, 1:], xs[2, 1:], xs[4, 1:] * full_length, target_length)
    terms = {}
    if "max_angle" in broken and "max_angle" in imposed:
        terms["max_angle"] = _signed(float(np.max(ang[1:])) - limits["max_angle_rad"], broken["max_angle"])
    if "final_angle" in broken and "final_angle" in imposed:
        terms["final_angle"] = _signed(float(ang[-1]) - limits["final_angle_rad"], broken["final_angle"])
    if "final_length" in broken and "final_length" in imposed:
        tol = limits["length_tolerance_m"]
        terms["final_length"] = _signed((abs(xs[4, -1] * full_length - target_length) - tol) / tol,
                                        broken["final_length"])
    return terms


def constraint_terms(case: SeedCase, roll: dict, budget: float, imposed=SUCCESS_CONDITIONS) -> dict:
    """Each limit's excess in a rollout (``roll``: ``states`` 6 x (N+1) at the nodes, ``J_I``): the
    ``imposed`` success conditions of the task (:func:`success_excess`), and with the reel
    ``reel_speed`` (relative) and ``full_length`` (``lambda - 1``), and ``current_budget``
    (relative) when ``budget`` [A^2 rad] is finite."""
    spec = get_task(case.task)
    xs = roll["states"]
    lf = case.tether.full_length
    terms = success_excess(spec.success, xs, spec.target_length_ratio * lf, lf, imposed)
    if not case.locked:
        vmax = case.tether.reel_speed_limit / (lf * case.tether.orbit_rate)
        terms["reel_speed"] = float(np.max(np.abs(xs[5, 1:])) - vmax) / vmax
        terms["full_length"] = float(np.max(xs[4]) - 1.0)
    if budget < math.inf:
        terms["current_budget"] = (roll["J_I"] - budget) / max(budget, 1e-12)
    return terms


def constraint_violation(case: SeedCase, roll: dict, budget: float, imposed=SUCCESS_CONDITIONS) -> float:
    """Largest excess of a rollout over the task's limits (:func:`constraint_terms`: rad for angles,
    relative for length and ``J_I``; 0 when none is exceeded; ``inf`` for a diverged rollout);
    ``imposed``: the success conditions checked (:func:`imposed_conditions`)."""
    xs = roll["states"]
    if not np.all(np.isfinite(xs)) or not math.isfinite(roll["J_theta"]):
        return math.inf
    return float(max([0.0, *constraint_terms(case, roll, budget, imposed).values()]))
