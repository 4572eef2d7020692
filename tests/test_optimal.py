"""Optimal-control bound (baselines.optimal): model, bound <= reference, replay, budget, inputs;
the benchmark's per-seed bounds (task_bound) and the shipped ones (data/bounds).

Short horizons (2 rad, 120 s segments; a few decisions of the benchmark tasks) keep the file
fast; the full 20 rad study is ``python -m baselines.optimal`` (and the ``slow`` tests), the
shipped bounds ``python -m baselines.optimal --task NAME --seeds 50``.
"""
from __future__ import annotations

import json
import math

import casadi as ca
import numpy as np
import pytest

from baselines.optimal import (
    BOUND_NAME, REPLAY_RTOL, RETRIEVAL_LENGTH_RTOL, ShootingProblem, case2_initial_states, field_expr, initial_state_array, load_bounds,
    reference_run, replay_rigid, retrieval_bound, rigid_rhs_expr, seed_case, segment_average, segment_function,
    segment_times, stationkeeping_bound, task_bound,
)
from tether_env.core.field import field_at_time
from tether_env.sim.params import InitialConditions, TetherParams, kernel_params
from tether_env.sim.rigid import RigidSimulator
from tether_env.core.rigid import rigid_rhs
from tether_env.env import make_env
from tether_env.tasks import benchmark_tasks, task
from tether_env.tasks.seeds import HELDOUT

TETHER = TetherParams()
W = TETHER.orbit_rate
DURATION = 2.0  # rad
SEGMENT = 120.0  # s
HORIZON_S = round(DURATION / W)


# --- the CasADi model against the project's numba model ---------------------------------------------
@pytest.mark.parametrize("dipole", ["nontilted", "tilted"])
@pytest.mark.parametrize("locked", [True, False])
def test_casadi_rhs_matches_numba_rhs(dipole, locked):
    """Eqs. 1-3 written again in CasADi agree with tether_env.core.rigid.rigid_rhs at random states."""
    tether = TETHER.replace(dipole=dipole, initial_latitude_argument_deg=30.0, node_deg=20.0)
    kp = kernel_params(tether)
    x = ca.SX.sym("x", 6)
    cur, ten, tau = ca.SX.sym("I"), ca.SX.sym("T"), ca.SX.sym("tau")
    f = ca.Function("f", [x, cur, ten, tau], [rigid_rhs_expr(ca, x, cur, ten, tau, tether, locked)])
    b = ca.Function("b", [tau], [ca.vertcat(*field_expr(ca, tau, tether))])
    rng = np.random.default_rng(3)
    for _ in range(20):
        s = np.array([rng.uniform(-1, 1), rng.uniform(-0.5, 0.5), rng.uniform(-1, 1), rng.uniform(-0.5, 0.5),
                      rng.uniform(0.05, 1.0), 0.0 if locked else rng.uniform(-0.5, 0.5)])
        i, t, ts = rng.uniform(-1.75, 1.75), rng.uniform(0.0, 200.0), rng.uniform(0.0, 20000.0)
        out = np.empty(6)
        rigid_rhs(s, out, i, t, locked, ts, kp)
        np.testing.assert_allclose(np.asarray(f(s, i, t, ts * W)).ravel(), out, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(np.asarray(b(ts * W)).ravel(), field_at_time(ts, kp), rtol=1e-12, atol=1e-20)


def test_segment_matches_rigid_simulator():
    """One 120 s segment of CasADi's RK4 lands where RigidSimulator.advance lands, tension driven."""
    ic = InitialConditions.from_degrees(5.0, 0.1, 10.0, -0.05, 0.8, -0.1)
    fseg = segment_function(TETHER, locked=False, substeps=15)
    x1, _, _ = fseg(np.array([ic.theta, ic.theta_rate, ic.phi, ic.phi_rate, ic.length_ratio, ic.length_ratio_rate]),
                    [0.7, 25.0], 300.0 * W, 120.0 * W)
    sim = RigidSimulator(TETHER, initial=ic)
    sim.set_state(sim.state, time_s=300.0)
    sim.advance(120.0, 0.7, 25.0)
    np.testing.assert_allclose(np.asarray(x1).ravel(), sim.state, rtol=1e-7, atol=1e-9)  # RK4 at 8 s vs 0.85 s


def test_segment_helpers():
    t = segment_times(1000.0, 300.0)
    np.testing.assert_allclose(t, [0.0, 300.0, 600.0, 900.0, 1000.0])
    np.testing.assert_allclose(segment_times(900.0, 300.0), [0.0, 300.0, 600.0, 900.0])
    vals = np.array([1.0, 2.0, 3.0, 4.0])  # zero-order hold, 1 s each
    np.testing.assert_allclose(segment_average(vals, 1.0, [0.0, 1.5, 4.0]), [(1.0 + 0.5 * 2.0) / 1.5, (1.0 + 3 + 4) / 2.5])


# --- the bound ------------------------------------------------------------------------------------
STATES = {k: v for k, v in case2_initial_states().items() if k in ("nominal", "phi8", "theta2")}


@pytest.fixture(scope="module")
def references():
    return {k: reference_run("stationkeeping", ic, TETHER, HORIZON_S) for k, ic in STATES.items()}


@pytest.fixture(scope="module")
def bounds(references):
    return {k: stationkeeping_bound(ic, TETHER, duration_rad=DURATION, segment_s=SEGMENT, reference=references[k])
            for k, ic in STATES.items()}


@pytest.mark.parametrize("name", list(STATES))
def test_bound_below_reference(name, bounds, references):
    """The bound beats the reference at 1 s and its own piecewise-constant version, within its J_I."""
    r = bounds[name]
    ref = references[name]["costs"]
    assert r.status.startswith("Solve_Succeeded"), r.status
    assert r.current_budget == pytest.approx(ref["J_I"], rel=1e-15)
    assert r.J_I <= r.current_budget * (1.0 + 1e-12)
    assert r.J_phi_theta <= r.warm_start_costs["J_phi_theta"]
    assert r.J_phi_theta < ref["J_phi_theta"]
    assert np.all(np.abs(r.controls) <= TETHER.current_limit)


@pytest.mark.parametrize("name", list(STATES))
def test_replay_agrees(name, bounds):
    """The optimal controls replayed on RigidSimulator give CasADi's costs back."""
    r = bounds[name]
    assert r.replay_error < REPLAY_RTOL
    assert r.replay_costs["J_phi_theta"] == pytest.approx(r.J_phi_theta, rel=1e-5)
    assert r.replay_costs["J_I_exact"] == pytest.approx(r.J_I, rel=1e-12)


def test_replay_of_constant_current_matches_simulator_run():
    """replay_rigid with one control history equals RigidSimulator.run under the same hold."""
    ic = STATES["nominal"]
    times = segment_times(600.0, 120.0)
    rep = replay_rigid(np.full(len(times) - 1, 0.5), times, ic, TETHER)
    sim = RigidSimulator(TETHER, initial=ic)
    from tether_env.sim.simulation import Controls

    hist = sim.run(600.0, controls=Controls(current=0.5), control_dt=1.0)
    np.testing.assert_allclose(rep["history"]["phi"][-1], hist["phi"][-1], rtol=1e-12)
    np.testing.assert_allclose(rep["costs"]["J_I_exact"], 0.5 * 0.25 * 600.0 * W, rtol=1e-12)


def test_budget_is_respected_and_binds(references):
    """A smaller budget is met exactly and costs more libration; zero budget is the free motion."""
    ic = STATES["nominal"]
    ref = references["nominal"]
    full = stationkeeping_bound(ic, TETHER, duration_rad=DURATION, segment_s=SEGMENT, reference=ref, replay=False)
    half = stationkeeping_bound(ic, TETHER, duration_rad=DURATION, segment_s=SEGMENT, reference=ref, replay=False,
                                current_budget=0.5 * ref["costs"]["J_I"])
    assert half.J_I <= 0.5 * ref["costs"]["J_I"] * (1.0 + 1e-12)
    assert half.J_phi_theta > full.J_phi_theta
    zero = stationkeeping_bound(ic, TETHER, duration_rad=DURATION, segment_s=SEGMENT, current_budget=0.0,
                                warm_start="zero", replay=False)
    assert zero.J_I == pytest.approx(0.0, abs=1e-12)
    free = replay_rigid(np.zeros(len(zero.times) - 1), zero.times, ic, TETHER)["costs"]
    assert zero.J_phi_theta == pytest.approx(free["J_phi_theta"], rel=1e-5)


def test_starts_agree(references):
    """Zero current and the noisy reference reach the optimum the reference's history reaches."""
    ic = STATES["nominal"]
    ref = references["nominal"]
    kw = dict(duration_rad=DURATION, segment_s=SEGMENT, reference=ref, replay=False)
    vals = [stationkeeping_bound(ic, TETHER, warm_start=w, **kw).J_phi_theta for w in ("reference", "zero",
                                                                                        "reference+noise")]
    assert max(vals) - min(vals) <= 1e-6 * min(vals)


@pytest.mark.parametrize("kwargs, words", [
    (dict(duration_rad=-1.0), ["duration_rad", "(0, 100]"]),
    (dict(duration_rad=float("nan")), ["duration_rad", "(0, 100]"]),
    (dict(segment_s=0.5), ["segment_s", "[1,"]),
    (dict(segment_s=1e6), ["segment_s", "[1,"]),
    (dict(current_budget=-1.0), ["current_budget", "[0, +inf)"]),
    (dict(warm_start="best"), ["warm_start", "'reference', 'zero', 'reference+noise'"]),
    (dict(warm_start=np.zeros(3)), ["warm_start", "15"]),
    (dict(substeps=0), ["substeps", "[1, 1000]"]),
    (dict(noise_a=-0.1), ["noise_a", "[0, 10]"]),
    (dict(initial=(0, 0, 0.17, 0, 1, 0)), ["initial", "InitialConditions"]),
])
def test_bad_input_names_parameter_and_range(kwargs, words):
    args = dict(initial=STATES["nominal"], tether=TETHER, duration_rad=DURATION, segment_s=SEGMENT,
                current_budget=1.0)
    args.update(kwargs)
    with pytest.raises(ValueError) as err:
        stationkeeping_bound(**args)
    for w in words:
        assert w in str(err.value), str(err.value)


def test_shooting_problem_rollout_consistent():
    """The node-state rollout and the mapped defects agree: zero defects on a rollout."""
    times = segment_times(600.0, 120.0)
    p = ShootingProblem(TETHER, STATES["nominal"], times, locked=True)
    u = np.array([[0.3, -0.5, 1.0, 0.0, -1.75]])
    xs, jth, jph = p.rollout(u)
    d = ca.Function("d", [p.X, p.U], [p.defects, p.J_theta, p.J_phi])
    defects, a, b = d(xs, u)
    assert float(ca.mmax(ca.fabs(defects))) < 1e-13
    assert float(a) == pytest.approx(jth, rel=1e-12) and float(b) == pytest.approx(jph, rel=1e-12)
    assert p.current_cost(u) == pytest.approx(0.5 * np.sum(u[0] ** 2) * 120.0 * W, rel=1e-12)


# --- retrieval -------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def retrieval_reference():
    return reference_run("retrieval", task("retrieval").initial, TETHER, HORIZON_S)


def test_retrieval_deepest_within_limits(retrieval_reference):
    """Over 2 rad the bound retrieves far deeper than the law, with every limit held and replayed."""
    r = retrieval_bound(duration_rad=DURATION, segment_s=SEGMENT, objective="final_length",
                        reference=retrieval_reference)
    assert r.status == "Solve_Succeeded", r.status
    assert r.extra["final_length_m"] < 0.5 * r.reference["final_length_m"]
    lim = math.radians(60.0)
    assert np.all(np.abs(r.states[[0, 2]]) <= lim * (1 + 1e-6))
    assert np.all(np.abs(r.states[5]) * TETHER.full_length * W <= TETHER.reel_speed_limit * (1 + 1e-6))
    assert np.all((r.controls[1] >= 0.0) & (r.controls[1] <= TETHER.tension_limit))
    assert np.all(np.abs(r.controls[0]) <= TETHER.current_limit)
    assert r.replay_error < REPLAY_RTOL
    assert r.extra["replay_final_length_m"] == pytest.approx(r.extra["final_length_m"], abs=0.1)
    assert r.extra["replay_max_theta_deg"] < 60.01 and r.extra["replay_max_phi_deg"] < 60.01


def test_retrieval_minimum_time_respects_reel_speed(retrieval_reference):
    """Half the length in the least time: reached, and no faster than the reel-speed limit allows."""
    r = retrieval_bound(duration_rad=DURATION, segment_s=SEGMENT, objective="time", target_length_ratio=0.5,
                        reference=retrieval_reference)
    assert "stage 2: Solve_Succeeded" in r.status, r.status
    assert r.extra["reached_target"]
    t = r.extra["time_to_target_s"]
    assert t == pytest.approx(r.times[-1], rel=1e-12)
    assert 0.5 * TETHER.full_length / TETHER.reel_speed_limit <= t < HORIZON_S
    assert r.reference["time_to_target_s"] is None  # the law is still above 10 km after 2 rad
    assert r.extra["replay_final_length_m"] == pytest.approx(0.5 * TETHER.full_length, abs=0.1)


@pytest.mark.parametrize("kwargs, words", [
    (dict(objective="fast"), ["objective", "'time', 'final_length'"]),
    (dict(angle_limit_deg=0.0), ["angle_limit_deg", "(0, 90]"]),
    (dict(target_length_ratio=1.5), ["target_length_ratio", "(0, 1)"]),
    (dict(reel_speed_limit=-1.0), ["reel_speed_limit", "(0, +inf)"]),
    (dict(current_budget=-2.0), ["current_budget", "[0, +inf)"]),
])
def test_retrieval_bad_input(kwargs, words):
    with pytest.raises(ValueError) as err:
        retrieval_bound(duration_rad=DURATION, segment_s=SEGMENT, **kwargs)
    for w in words:
        assert w in str(err.value), str(err.value)


@pytest.mark.slow
def test_full_case2_bound_below_reference():
    """Case 2 nominal over 20 rad with 60 s segments (about 30 s): bound < reference, replay agrees."""
    ic = STATES["nominal"]
    r = stationkeeping_bound(ic, TETHER)
    assert r.J_phi_theta < r.reference["J_phi_theta"]
    assert r.J_I <= r.current_budget * (1.0 + 1e-12)
    assert r.replay_error < REPLAY_RTOL
    assert math.isfinite(r.solve_s)


# --- the benchmark's bounds (baselines.optimal.task_bound, data/bounds) ---------------------------
SEED0 = HELDOUT.first


@pytest.mark.parametrize("name", benchmark_tasks())
def test_bound_initial_state_is_the_envs(name):
    """The bound starts where make_env(name).reset(seed) starts, in the system that reset drew."""
    systems = []
    for seed in (SEED0, SEED0 + 7):
        case = seed_case(name, seed)
        env = make_env(name)
        _, info = env.reset(seed=seed)
        tether = env.unwrapped.sim.tether
        w, lf = tether.orbit_rate, tether.full_length
        want = [info["theta"], info["theta_rate"] / w, info["phi"], info["phi_rate"] / w, info["length"] / lf,
                info["length_rate"] / (lf * w)]
        np.testing.assert_allclose(initial_state_array(case.initial), want, rtol=1e-12, atol=1e-15)
        assert case.tether == tether
        renv = make_env(name, model="rigid")  # the replay's environment starts there too
        _, rinfo = renv.reset(seed=seed)
        assert renv.unwrapped.sim.tether == tether
        for k in ("theta", "phi", "theta_rate", "phi_rate", "length", "length_rate"):
            assert rinfo[k] == pytest.approx(info[k], rel=1e-12, abs=1e-15)
        p = ShootingProblem(case.tether, case.initial, [0.0, 60.0], locked=case.locked)
        np.testing.assert_allclose(p.x0[:4], want[:4], rtol=1e-12, atol=1e-15)
        systems.append(case.tether)
    if name == "robust_stationkeeping":
        assert systems[0].subsatellite_mass != systems[1].subsatellite_mass  # drawn per episode


def test_held_controls_and_node_costs():
    """Controls held over several nodes: rollout, multiple-shooting evaluation and costs agree."""
    times = np.arange(0.0, 601.0, 60.0)
    index = np.arange(10) // 3  # 180 s holds, the last one 60 s
    p = ShootingProblem(TETHER, STATES["nominal"], times, locked=True, control_index=index, mission_current=0.5)
    assert p.nc == 4
    u = np.array([[0.3, -0.5, 1.0, -1.75]])
    r = p.rollout_full(u)
    ev = p.evaluate(u, r["states"])
    assert ev["max_defect"] < 1e-13
    th2 = r["states"][0] ** 2
    assert ev["J_theta_nodes"] == pytest.approx(0.25 * np.sum((th2[1:] + th2[:-1]) * 60.0 * W), rel=1e-12)
    assert ev["J_theta"] == pytest.approx(r["J_theta"], rel=1e-12)
    assert ev["J_phi_nodes"] == pytest.approx(ev["J_phi"], rel=1e-3)  # trapezoid at 60 s vs the integral
    want = 0.5 * np.sum((u[0] - 0.5) ** 2 * np.array([180.0, 180.0, 180.0, 60.0]) * W)
    assert p.current_cost(u) == pytest.approx(want, rel=1e-12) and ev["J_I"] == pytest.approx(want, rel=1e-12)
    same = p.rollout_full(np.repeat(u, [3, 3, 3, 1], axis=1)[:, :4])  # a different history: different states
    assert not np.allclose(same["states"], r["states"])


TINY_TASKS = {"stationkeeping": 0.3, "robust_stationkeeping": 0.3, "electrodynamic": 0.3, "deployment": 0.15}


@pytest.mark.parametrize("name", list(TINY_TASKS))
def test_tiny_task_bound(name):
    """A few decisions of each fixed-horizon task: solved, replayed, never worse than the reference."""
    spec = task(name)
    r = task_bound(name, SEED0, overrides={"duration": TINY_TASKS[name]})
    assert r["feasible"] and r["ipopt_success"], r["status"]
    assert r["replay_error"] < REPLAY_RTOL
    key = spec.primary_metric
    sign = -1.0 if spec.maximize else 1.0
    assert sign * (r["metrics"][key] - r["reference"][key]) <= 0.0
    if r["current_budget"] is not None:  # exactly in the model; the env's float32 actions round the current
        assert r["nlp"]["J_I"] <= r["current_budget"] * (1 + 1e-12)
        assert r["metrics"]["J_I"] <= r["current_budget"] * (1 + 1e-6)
    assert r["segment_s"] == spec.env_kwargs()["control_dt"]
    assert "flexible_open_loop" in r and "history" in r


def test_tiny_retrieval_not_reached():
    """An episode shorter than the fastest retrieval has no bound (not reached), and says so."""
    r = task_bound("retrieval", SEED0, overrides={"duration": 0.5}, flexible_replay=False)
    assert not r["feasible"] and "not reached" in r["status"]


SHIPPED = [n for n in benchmark_tasks() if load_bounds(n) is not None]


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_bounds_consistent(name):
    """Every shipped bound: this task's kwargs, at least 10 seeds, feasible, replayed, never worse than the reference."""
    data = load_bounds(name)
    spec = task(name)
    assert data["env_kwargs"] == json.loads(json.dumps(spec.env_kwargs()))
    assert data["bound_name"] == BOUND_NAME and "python -m baselines.optimal --task " + name in data["command"]
    seeds = sorted(int(s) for s in data["seeds"])
    assert len(seeds) >= 10 and seeds[:10] == list(range(SEED0, SEED0 + 10))
    key = spec.primary_metric
    sign = -1.0 if spec.maximize else 1.0
    for s, r in data["seeds"].items():
        assert r["feasible"], (s, r["status"])
        for k, err in r["replay_errors"].items():
            tol = RETRIEVAL_LENGTH_RTOL if (name == "retrieval" and k == "final_length_m") else REPLAY_RTOL
            assert err < tol, (s, k, err)
        assert r["replay_error"] == max(r["replay_errors"].values())
        assert sign * (r["metrics"][key] - r["reference"][key]) <= 0.0, s
        assert r["solve_s"] > 0.0
    case = seed_case(name, seeds[1])
    np.testing.assert_allclose(data["seeds"][str(seeds[1])]["initial"], initial_state_array(case.initial),
                               rtol=1e-12, atol=1e-15)


@pytest.mark.slow  # tens of seconds on 2 cores: the slow tier, which .ci/run also runs
@pytest.mark.skipif("stationkeeping" not in SHIPPED, reason="no shipped stationkeeping bounds")
def test_shipped_stationkeeping_bounds_recomputed():
    """Two seeds solved again give the shipped values (about 30 s)."""
    data = load_bounds("stationkeeping")
    for seed in (SEED0, SEED0 + 1):
        old = data["seeds"][str(seed)]
        new = task_bound("stationkeeping", seed, flexible_replay=False)
        for k in ("J_theta", "J_phi", "J_phi_theta", "J_I", "final_angle_deg", "drag_impulse_Ns"):
            assert new["metrics"][k] == pytest.approx(old["metrics"][k], rel=1e-7, abs=1e-12), k
        assert new["reference"]["J_phi_theta"] == old["reference"]["J_phi_theta"]


@pytest.mark.slow
@pytest.mark.parametrize("name", [n for n in SHIPPED if n != "stationkeeping"])
def test_shipped_bounds_recomputed_slow(name):
    """The first seed of the other tasks solved again (30 s to 5 min each)."""
    data = load_bounds(name)
    old = data["seeds"][str(SEED0)]
    new = task_bound(name, SEED0, flexible_replay=False)
    key = task(name).primary_metric
    # rel 2e-6: the bound's current budget is the reference's J_I on the flexible model, which moved by 1e-5 when
    # the integrator began to locate the reel's events within a step (deployment: the bound by 1.1e-6); the
    # shipped reel-task bounds were solved before
    assert new["metrics"][key] == pytest.approx(old["metrics"][key], rel=2e-6)


def test_bounds_summary_table():
    """The README's bounds table: one row per task, the held-out coverage and bound/reference from the files."""
    from baselines.optimal import bounds_summary_markdown

    rows = bounds_summary_markdown(["stationkeeping", "retrieval"]).splitlines()
    assert len(rows) == 4 and rows[2].startswith("| `stationkeeping` |")
    data = load_bounds("stationkeeping")
    recs = list(data["seeds"].values())
    ratio = np.mean([r["metrics"]["J_phi_theta"] for r in recs]) / np.mean([r["reference"]["J_phi_theta"] for r in recs])
    cells = [c.strip() for c in rows[2].split("|")]
    assert cells[2] == f"{len(recs)} of 50" and float(cells[4]) == pytest.approx(ratio, abs=1e-4) and ratio < 1.0
    assert cells[5] == "0"  # no seed where the bound is worse
