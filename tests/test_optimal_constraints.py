"""One success rule: the optimiser's constraints (baselines.optimal.constraints) and the task's
criterion (tether_env.tasks.SuccessCriterion) agree about which trajectories break which limit.

The trajectories are the reference policy's, recorded in each fixed-horizon task's environment on
the rigid model, in the optimiser's node representation (the last sample of a short episode brought
within the final conditions); one sample at a time is moved to a limit,
a few units in the last place around it, and a nanoradian or a nanometre either side. The
criterion judges the samples after the start (the bound cannot change its given start).
"""
from __future__ import annotations

import math

import numpy as np
import pytest

from baselines.optimal import (
    ANGLE_MARGIN, FEASIBILITY_TOL, LENGTH_MARGIN, SUCCESS_CONDITIONS, ShootingProblem, constraint_terms,
    constraint_violation, impose_success_conditions, imposed_conditions, reference_episode, seed_case, success_excess,
)
from tether_env.tasks import SuccessCriterion, task
from tether_env.tasks.seeds import HELDOUT

TASKS = ("stationkeeping", "electrodynamic", "deployment")  # robust_stationkeeping has stationkeeping's criterion
OVERRIDES = {"duration": 0.3}


@pytest.fixture(scope="module", params=TASKS)
def recorded(request):
    """``(case, times [s], node states 6 x (N+1))`` of the reference's rigid-model episode."""
    name = request.param
    case = seed_case(name, HELDOUT.first, OVERRIDES)
    h = reference_episode(name, HELDOUT.first, OVERRIDES, model="rigid")["history"]
    w, lf = case.tether.orbit_rate, case.tether.full_length
    states = np.array([h["theta"], h["theta_rate"] / w, h["phi"], h["phi_rate"] / w, h["length"] / lf,
                       h["length_rate"] / (lf * w)])
    # a short episode ends before it settles: its last sample brought within the final conditions
    spec = task(name)
    final = spec.success.path_limits()["final_angle_rad"]
    if final is not None:
        states[[0, 2], -1] *= 0.5 * final / max(np.max(np.abs(states[[0, 2], -1])), final)
    if spec.success.length_tolerance_m is not None:
        states[4, -1] = spec.target_length_ratio
    return case, np.asarray(h["time_s"], dtype=float), states


def _around(value: float, step: float) -> list[float]:
    """``value``, three units in the last place either side, and ``step`` either side."""
    out = [value - step, value, value + step]
    up = down = value
    for _ in range(3):
        up, down = np.nextafter(up, math.inf), np.nextafter(down, -math.inf)
        out += [float(up), float(down)]
    return out


def _verdicts(case, times, xs):
    """The criterion's verdict per condition on the samples after the start, and its ``evaluate``."""
    spec = task(case.task)
    crit = spec.success
    lf = case.tether.full_length
    target = spec.target_length_ratio * lf
    th, ph, length = xs[0, 1:], xs[2, 1:], xs[4, 1:] * lf
    out = {}
    if crit.max_angle_deg is not None:
        out["max_angle"] = bool(crit.limit_broken(th, ph, np.zeros(th.shape + (2,))).any())
    if crit.final_angle_deg is not None:
        out["final_angle"] = crit.final_broken(th[-1], ph[-1])
    if crit.length_tolerance_m is not None and crit.reach_by_rad is None:
        out["final_length"] = not bool(crit.arrived(length[-1], target))
    history = {"time_s": times[1:], "theta": th, "phi": ph, "length": length, "deflection": np.zeros((len(th), 2))}
    success, _ = crit.evaluate(history, target, case.tether.orbit_rate, False)
    return out, success


def _variants(case, xs):
    """``(description, states)``: one sample moved to each limit and around it."""
    spec = task(case.task)
    limits = spec.success.path_limits()
    n = xs.shape[1]
    mid = n // 2
    lf = case.tether.full_length
    if limits["max_angle_rad"] is not None:
        for value in _around(limits["max_angle_rad"], 1e-9):
            for row, sign in ((0, 1.0), (2, -1.0)):
                x = xs.copy()
                x[row, mid] = sign * value
                yield f"max_angle row {row} at {value!r}", x
    if limits["final_angle_rad"] is not None:
        for value in _around(limits["final_angle_rad"], 1e-9):
            for row, sign in ((0, -1.0), (2, 1.0)):
                x = xs.copy()
                x[row, -1] = sign * value
                yield f"final_angle row {row} at {value!r}", x
    if limits["length_tolerance_m"] is not None and limits["reach_by_rad"] is None:
        target = spec.target_length_ratio * lf
        for edge in (target - limits["length_tolerance_m"], target + limits["length_tolerance_m"]):
            for lam in _around(edge / lf, 1e-9 / lf):
                x = xs.copy()
                x[4, -1] = lam
                yield f"final_length at {lam * lf!r} m", x


def test_recorded_trajectories_meet_the_limits(recorded):
    """The variants start from trajectories that break nothing (so each variant breaks one limit at most)."""
    case, times, xs = recorded
    verdicts, success = _verdicts(case, times, xs)
    assert verdicts and not any(verdicts.values()) and success, (case.task, verdicts)
    terms = constraint_terms(case, {"states": xs, "J_I": 0.0}, math.inf)
    assert all(terms[c] <= 0.0 for c in verdicts)


def test_constraints_and_criterion_agree_at_and_beyond_the_limits(recorded):
    case, times, xs = recorded
    count = {True: 0, False: 0}
    for what, x in _variants(case, xs):
        verdicts, success = _verdicts(case, times, x)
        terms = constraint_terms(case, {"states": x, "J_I": 0.0}, math.inf, SUCCESS_CONDITIONS)
        for cond, broken in verdicts.items():
            assert (terms[cond] > 0.0) == broken, (case.task, what, cond, terms[cond], broken)
            count[broken] += 1
        assert success == all(terms[c] <= 0.0 for c in verdicts), (case.task, what)
        # the reference's own trajectory: the conditions it meets are the ones the bound is held to
        h = {"theta": x[0, 1:], "phi": x[2, 1:], "length": x[4, 1:] * case.tether.full_length}
        assert imposed_conditions(case.task, {"history": h}) == tuple(c for c, b in verdicts.items() if not b)
    assert count[True] and count[False]  # both sides of every limit were reached


def test_violation_is_the_excess_beyond_the_tolerance(recorded):
    """A micro-radian beyond the angle limit: that excess, above the feasibility tolerance, and only
    when the condition is imposed; a diverged rollout: an infinite violation."""
    case, _, xs = recorded
    limits = task(case.task).success.path_limits()
    roll = {"states": xs.copy(), "J_I": 0.0, "J_theta": 0.0}
    roll["states"][2, xs.shape[1] // 2] = limits["max_angle_rad"] + 1e-6
    assert constraint_terms(case, roll, math.inf)["max_angle"] == pytest.approx(1e-6, rel=1e-6)
    assert constraint_violation(case, roll, math.inf) >= constraint_terms(case, roll, math.inf)["max_angle"]
    assert constraint_violation(case, roll, math.inf) > FEASIBILITY_TOL
    assert "max_angle" not in constraint_terms(case, roll, math.inf, imposed=("final_angle", "final_length"))
    roll["states"][2, 3] = math.nan
    assert constraint_violation(case, roll, math.inf) == math.inf


def test_node_bounds_are_the_criterions_limits_less_the_margins(recorded):
    case, times, _ = recorded
    spec = task(case.task)
    limits = spec.success.path_limits()
    lf = case.tether.full_length
    prob = ShootingProblem(case.tether, case.initial, times[:4], locked=case.locked)
    impose_success_conditions(prob, spec, SUCCESS_CONDITIONS, lf, reel=not case.locked)
    for row in (0, 2):
        assert prob.lbx_X[row, 0] == prob.ubx_X[row, 0] == prob.x0[row]  # the start is given
        if limits["max_angle_rad"] is not None:
            assert np.all(prob.ubx_X[row, 1:-1] == limits["max_angle_rad"] - ANGLE_MARGIN)
            assert np.all(prob.lbx_X[row, 1:-1] == -(limits["max_angle_rad"] - ANGLE_MARGIN))
        final = [v for v in (limits["max_angle_rad"], limits["final_angle_rad"]) if v is not None]
        assert prob.ubx_X[row, -1] == min(final) - ANGLE_MARGIN
    if not case.locked and limits["length_tolerance_m"] is not None:
        tol = limits["length_tolerance_m"] - LENGTH_MARGIN
        assert prob.lbx_X[4, -1] * lf == pytest.approx(spec.target_length - tol, rel=1e-15)
        assert prob.ubx_X[4, -1] == min(1.0, (spec.target_length + tol) / lf)


@pytest.mark.parametrize("limit_deg", [0.5, 1.0, 2.0, 3.0, 7.0, 20.0, 30.0, 45.0, 57.0, 60.0, 89.0])
def test_excess_has_the_criterions_sign_for_any_limit(limit_deg):
    """Whatever the limits, the excess is positive exactly where the criterion (judging in degrees)
    calls a limit broken: at the limit in radians, a few units in the last place either side."""
    crit = SuccessCriterion(max_angle_deg=limit_deg, final_angle_deg=0.5 * limit_deg, length_tolerance_m=limit_deg)
    full, target = 20000.0, 400.0 + limit_deg
    limits = crit.path_limits()
    base = np.zeros((6, 4))
    base[4] = 0.5
    base[4, -1] = target / full
    seen = set()
    cases = (("max_angle", 0, 1, limits["max_angle_rad"]), ("max_angle", 2, 2, limits["max_angle_rad"]),
             ("final_angle", 2, 3, limits["final_angle_rad"]))
    for cond, row, col, edge in cases:
        for value in _around(edge, 1e-12):
            x = base.copy()
            x[row, col] = value
            broken = crit.angle_broken(x[0, 1:], x[2, 1:]).any() if cond == "max_angle" else crit.final_broken(
                x[0, -1], x[2, -1])
            assert (success_excess(crit, x, target, full)[cond] > 0.0) == bool(broken), (cond, value)
            seen.add((cond, bool(broken)))
    for lam in _around((target + limits["length_tolerance_m"]) / full, 1e-12):
        x = base.copy()
        x[4, -1] = lam
        broken = not crit.arrived(lam * full, target)
        assert (success_excess(crit, x, target, full)["final_length"] > 0.0) == broken, lam
        seen.add(("final_length", broken))
    assert len(seen) == 6  # each condition met and broken


def test_imposed_conditions_needs_a_recorded_episode():
    with pytest.raises(ValueError, match="reference must be a recorded episode"):
        imposed_conditions("stationkeeping", {"max_angle_deg": 10.0})
