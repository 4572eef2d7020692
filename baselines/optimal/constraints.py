"""The task's success conditions as the optimiser's constraints, and how far a rollout is from them.

The bound of a fixed-horizon task holds the success conditions the reference met on the episode
(:func:`imposed_conditions`) at the node times, :data:`ANGLE_MARGIN` inside the angle limits and
:data:`LENGTH_MARGIN` inside the length tolerance; a rollout counts as feasible when it exceeds no
limit by more than :data:`FEASIBILITY_TOL` (:func:`constraint_violation`).
"""
from __future__ import annotations

import math

import numpy as np

from tether_env.tasks import task as get_task

from .cases import SeedCase

ANGLE_MARGIN = 1e-6  # rad: node constraints are imposed this far inside the success criterion's angle limits
LENGTH_MARGIN = 1e-3  # m: and this far inside its length tolerance
FEASIBILITY_TOL = 1e-7  # rad (angles) and relative (length, J_I): what a rollout may exceed a limit by
SUCCESS_CONDITIONS = ("max_angle", "final_angle", "final_length")


def imposed_conditions(task_name: str, reference_metrics: dict) -> tuple[str, ...]:
    """The success conditions of the task (``max_angle``, ``final_angle``, ``final_length``) that the
    reference met on this episode: the bound is held to those (so that the reference's own controls
    stay a feasible point, and a horizon too short for the task still has a bound). Deflection
    limits do not apply to the rigid model; a reach-by length condition is the retrieval's objective."""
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


def constraint_violation(case: SeedCase, roll: dict, budget: float, imposed=SUCCESS_CONDITIONS) -> float:
    """Largest excess of a rollout over the task's limits (rad for angles, relative for length and ``J_I``);
    ``imposed``: the success conditions checked (:func:`imposed_conditions`)."""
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
