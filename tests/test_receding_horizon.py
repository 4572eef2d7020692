"""The receding-horizon retrieval (baselines.receding_horizon) against the project's rigid simulator.

Independent facts: a plan (CasADi's RK4 on Eqs. 1-3) is a trajectory of the project's own rigid
simulator (tether_env.sim.rigid) under the plan's controls, and it keeps the constraints it was given;
flown in the rigid environment with its length feedback, the environment follows the plan; the
clock re-plans on schedule and restarts with an episode; before any plan has converged the
policy is the swing law. The retrieval on the flexible tether is scored by the benchmark
(``python -m agents.evaluate --task retrieval``), which is too long for a unit test.
"""
import math

import numpy as np
import pytest

from baselines.optimal import replay_rigid
from baselines.receding_horizon import RecedingHorizonOptions, RecedingHorizonRetrieval, retrieval_plan
from baselines.swing_retrieval import SwingRetrievalPolicy
from tether_env.sim.rigid import RigidSimulator
from tether_env.env import make_env
from tether_env.tasks.seeds import TUNING

SEED = TUNING.first  # a tuning seed of the options


@pytest.fixture(scope="module")
def first_plan():
    env = make_env("retrieval")
    policy = RecedingHorizonRetrieval(env.unwrapped.config)
    obs, _ = env.reset(seed=SEED)
    initial = policy._state(policy.codec.decode(obs))
    plans = [retrieval_plan(policy.tether, initial, 0.0, policy.end_s, policy.target_length,
                            policy.codec.tension_max, policy.options) for _ in range(2)]
    env.close()
    return policy, initial, plans


@pytest.mark.slow  # tens of seconds on 2 cores: the slow tier, which .ci/run also runs
def test_a_plan_is_a_trajectory_of_the_rigid_simulator_within_its_constraints(first_plan):
    policy, initial, (plan, again) = first_plan
    assert plan["converged"], plan["status"]
    for key in ("times", "states", "controls"):  # deterministic: the same plan bit for bit
        assert np.array_equal(plan[key], again[key])
    t, o = policy.tether, policy.options
    w, lf = t.orbit_rate, t.full_length
    tau = plan["times"] * w
    x, u = plan["states"], plan["controls"]
    # the open-loop length is unstable (exp(sqrt(3) w t)), so the comparison covers the first 3 rad
    # (a plan is flown for 0.35 rad before the next one)
    early = np.nonzero(tau <= 3.0)[0]
    rep = replay_rigid(u[:, early[:-1]], plan["times"][early], initial, t, locked=False)
    assert rep["status"] == "ok"
    h = rep["history"]
    nodes = np.searchsorted(h["time_s"], plan["times"][early] - 1e-6)
    assert np.max(np.abs(h["theta"][nodes] - x[0, early])) < 1e-3
    assert np.max(np.abs(h["phi"][nodes] - x[2, early])) < 1e-3
    assert np.max(np.abs(h["length"][nodes] - x[4, early] * lf)) < 5.0
    # the constraints: angles, the arrival band from arrive_by_rad on, the tension floor
    limit = math.radians(o.angle_limit_deg)
    assert np.max(np.abs(x[[0, 2], 1:])) <= limit + 1e-6
    late = tau >= o.arrive_by_rad
    assert np.all(np.abs(x[4, late] * lf - policy.target_length) <= o.length_margin_m + 1e-3)
    assert x[4, 0] * lf > 19000.0 and np.all(x[4] <= 1.0 + 1e-9)
    floor = o.plan_tension_floor * 3.0 * t.subsatellite_mass * w * w * lf * x[4, :-1]
    assert np.all(u[1] >= floor - 1e-6) and np.all(u[1] >= o.tension_min - 1e-6)
    assert np.all(np.abs(u[0]) <= t.current_limit + 1e-6)  # IPOPT's bound tolerance (the env clips the action)


@pytest.mark.slow  # tens of seconds on 2 cores: the slow tier, which .ci/run also runs
def test_flown_on_the_rigid_model_the_environment_follows_the_plan():
    env = make_env("retrieval", model="rigid")
    policy = RecedingHorizonRetrieval(env.unwrapped.config, replan_steps=10 ** 6)  # the first plan only
    obs, info = env.reset(seed=SEED)
    lf, w = policy.tether.full_length, policy.tether.orbit_rate
    errors = []
    for _ in range(150):  # 1500 s, 1.8 rad
        a, _ = policy.predict(obs)
        obs, _r, terminated, truncated, info = env.step(a)
        assert not (terminated or truncated)
        p = policy.plan
        d = policy.codec.decode(obs)
        now = info["time_s"]
        errors.append((d["range"] - np.interp(now, p["times"], p["states"][4]) * lf,
                       d["theta"] - np.interp(now, p["times"], p["states"][0]),
                       d["phi"] - np.interp(now, p["times"], p["states"][2])))
    env.close()
    errors = np.abs(np.array(errors))
    assert len(policy.plans) == 1 and policy.plans[0][1]
    # m of 17-20 km: the length feedback holds the plan (open loop, errors grow like exp(sqrt(3) w t))
    assert errors[:, 0].max() < 50.0
    assert errors[:, 1:].max() < math.radians(0.5)
    assert info["length"] < 0.9 * 20000.0  # it did retrieve
    assert info["time_s"] * w == pytest.approx(150 * policy.control_dt * w)


def test_the_clock_replans_on_schedule_restarts_with_an_episode_and_falls_back_to_the_swing_law():
    env = make_env("retrieval", model="rigid")
    policy = RecedingHorizonRetrieval(env.unwrapped.config, replan_steps=5, max_iterations=1)  # plans that never converge
    law = SwingRetrievalPolicy(env.unwrapped.config)
    obs, _ = env.reset(seed=SEED)
    for k in range(11):
        a, _ = policy.predict(obs, episode_start=np.array([k == 0]))
        assert policy.plan is None
        assert np.array_equal(a, law.predict(obs)[0])
        obs, *_ = env.step(a)
    assert [p[0] for p in policy.plans] == [0, 5, 10]
    assert not any(p[1] for p in policy.plans)
    obs, _ = env.reset(seed=SEED + 1)
    policy.predict(obs, episode_start=np.array([True]))
    assert policy.step == 1 and [p[0] for p in policy.plans] == [0]
    env.close()


def test_a_state_outside_the_rigid_models_domain_is_not_planned_from():
    """A tumbling tether's rate (theta' beyond 10 w, outside InitialConditions' range): no plan is
    solved from it, it is recorded as an unconverged plan of 0 iterations, and the policy flies the
    swing law (no plan yet), as it does when a plan fails; the next due state in the domain is planned
    from again."""
    from tether_env.env.spaces import OBS_NAMES, OBSERVATION

    env = make_env("retrieval", model="rigid")
    policy = RecedingHorizonRetrieval(env.unwrapped.config, replan_steps=2, max_iterations=1)
    law = SwingRetrievalPolicy(env.unwrapped.config)
    obs, _ = env.reset(seed=SEED)
    k = OBS_NAMES.index("theta_rate")
    per_unit = math.prod(policy.codec.scale_values[f] for f in OBSERVATION[k].scale)
    wild = np.array(obs, dtype=np.float64)
    wild[k] = 11.0 * policy.tether.orbit_rate / per_unit  # 11 w
    assert policy.codec.decode(wild)["theta_rate"] == pytest.approx(11.0 * policy.tether.orbit_rate)
    a, _ = policy.predict(wild)
    assert policy.plans == [(0, False, 0, 0.0)] and policy.plan is None
    assert np.array_equal(a, law.predict(wild)[0])
    policy.predict(obs)  # step 1: not due
    policy.predict(obs)  # step 2: due, in the domain: a plan is solved (1 iteration, not converged)
    assert [p[0] for p in policy.plans] == [0, 2] and policy.plans[1][2] >= 1
    env.close()


def test_bad_options_and_environments_are_refused_with_the_parameter_named():
    env = make_env("retrieval")
    with pytest.raises(ValueError, match="angle_limit_deg"):
        RecedingHorizonRetrieval(env.unwrapped.config, angle_limit_deg=120.0)
    with pytest.raises(ValueError, match="replan_steps"):
        RecedingHorizonOptions(replan_steps=0)
    with pytest.raises(ValueError, match="unknown option"):
        RecedingHorizonRetrieval(env.unwrapped.config, horizon=3)
    policy = RecedingHorizonRetrieval(env.unwrapped.config)
    obs, _ = env.reset(seed=SEED)
    with pytest.raises(ValueError, match="one observation"):
        policy.predict(np.stack([obs, obs]))
    env.close()
    other = make_env("stationkeeping")
    with pytest.raises(ValueError, match="tension"):
        RecedingHorizonRetrieval(other.unwrapped.config)
    other.close()


@pytest.mark.parametrize("smoothing, current_tol, tension_tol", [(0.0, 2e-3, 0.035), (1e-3, 0.1, 0.15)])
def test_a_plans_tail_is_the_plan_from_its_node(smoothing, current_tol, tension_tol):
    """The principle of optimality, on which the plan demonstrations (``agents.imitation``, ``labels:
    plans``) rest: re-solved from the state a plan predicts at one of its nodes, at that node's time,
    the plan's remaining controls come back, so a node's control is a function of (state, time).
    Exact without the smoothing term; with it (the default, 1e-3) the tail problem lacks the one
    step ``(T_j - T_{j-1})^2`` across the node, which moves its first controls a little."""
    from tether_env.sim.params import InitialConditions

    env = make_env("retrieval")
    policy = RecedingHorizonRetrieval(env.unwrapped.config)
    obs, _ = env.reset(seed=SEED)
    options = policy.options.replace(smoothing=smoothing)
    end_s, j = 2400.0, 5  # 20 holds of 120 s, the tail from the sixth node
    args = (policy.target_length, policy.codec.tension_max, options)
    full = retrieval_plan(policy.tether, policy._state(policy.codec.decode(obs)), 0.0, end_s, *args)
    node = InitialConditions(*(float(v) for v in full["states"][:, j]))
    tail = retrieval_plan(policy.tether, node, float(full["times"][j]), end_s, *args)
    env.close()
    assert full["converged"] and tail["converged"]
    np.testing.assert_allclose(tail["times"], full["times"][j:], rtol=0, atol=1e-9)
    assert np.max(np.abs(tail["controls"][0] - full["controls"][0, j:])) < current_tol  # [A]
    assert np.max(np.abs(tail["controls"][1] - full["controls"][1, j:])) < tension_tol  # [N], 0.1 % of the top
    if smoothing == 0.0:
        assert np.max(np.abs(tail["states"] - full["states"][:, j:])) < 1e-3  # nondimensional (Table 1)


@pytest.mark.slow
def test_a_state_too_late_for_the_arrival_gets_the_late_arrivals_plan():
    """The clock at 11.7 rad with the tether still at 20 km: the target by 15 rad within 40 deg is out
    of reach (the rigid model needs 5.5 rad at 30 deg, tether_env.tasks), no plan converges and the
    swing law flies; with ``late_arrive_by_rad`` the second solve is a trajectory of the project's
    rigid simulator that keeps the limits and reaches the band by 19 rad, and it is flown."""
    env = make_env("retrieval", model="rigid")
    obs, _ = env.reset(seed=SEED)
    step = 990  # a re-planning decision (a multiple of replan_steps)
    nominal = RecedingHorizonRetrieval(env.unwrapped.config, max_iterations=100)
    nominal.step = step
    assert nominal.controls(obs) == SwingRetrievalPolicy(env.unwrapped.config).controls(obs)
    assert [p[:2] for p in nominal.plans] == [(step, False)] and nominal.plan is None

    policy = RecedingHorizonRetrieval(env.unwrapped.config, max_iterations=100, late_arrive_by_rad=19.0)
    policy.step = step
    current, tension = policy.controls(obs)
    assert [p[:2] for p in policy.plans] == [(step, False), (step, True)]
    plan, t, o = policy.plan, policy.tether, policy.options
    w, lf = t.orbit_rate, t.full_length
    tau, x, u = plan["times"] * w, plan["states"], plan["controls"]
    assert tau[0] == pytest.approx(step * policy.control_dt * w)
    assert np.max(np.abs(x[[0, 2], 1:])) <= math.radians(o.angle_limit_deg) + 1e-6
    assert np.all(np.abs(x[4, tau >= 19.0] * lf - policy.target_length) <= o.length_margin_m + 1e-3)
    assert np.interp(15.0, tau, x[4]) * lf > 1000.0  # far from the target at the nominal arrival
    assert current == pytest.approx(u[0, 0])
    # the plan's first 2 rad replayed through the project's rigid simulator, its clock at the plan's start
    sim = RigidSimulator(t, None, policy._state(policy.codec.decode(obs)))
    sim.set_state(sim.state.copy(), time_s=float(plan["times"][0]))
    for j in range(int(np.sum(tau < tau[0] + 2.0))):
        for _ in range(12):  # 10 s pieces of the 120 s hold
            assert sim.advance((plan["times"][j + 1] - plan["times"][j]) / 12, float(u[0, j]), float(u[1, j])).ok
        assert abs(sim.state[4] - x[4, j + 1]) * lf < 5.0
        assert np.max(np.abs(sim.state[[0, 2]] - x[[0, 2], j + 1])) < 1e-3
    with pytest.raises(ValueError, match="late_arrive_by_rad must be later than arrive_by_rad"):
        RecedingHorizonOptions(late_arrive_by_rad=12.0)
    env.close()


def test_a_plan_from_the_last_radian_arrives_by_the_final_arrival():
    """From 520 m at 19.3 rad, the arrival one radian later lies past the episode's end (20 rad): the
    plan asks for no arrival and the length ends short of the target (what a lagging clone's late
    states were labelled with); with ``final_arrive_by_rad`` 19.6 the plan is in the band from then
    on, within its limits."""
    from tether_env.sim.params import InitialConditions

    env = make_env("retrieval")
    policy = RecedingHorizonRetrieval(env.unwrapped.config)
    env.close()
    t = policy.tether
    w, lf = t.orbit_rate, t.full_length
    state = InitialConditions(theta=0.05, theta_rate=0.0, phi=0.05, phi_rate=0.0, length_ratio=520.0 / lf,
                              length_ratio_rate=0.0)
    lengths = {}
    for final in (None, 19.6):
        o = RecedingHorizonOptions(late_arrive_by_rad=19.0, final_arrive_by_rad=final)
        plan = retrieval_plan(t, state, 19.3 / w, policy.end_s, policy.target_length, policy.codec.tension_max, o)
        assert plan["converged"], plan["status"]
        tau, x = plan["times"] * w, plan["states"]
        assert np.max(np.abs(x[[0, 2], 1:])) <= math.radians(o.angle_limit_deg) + 1e-6
        lengths[final] = (tau, x[4] * lf)
    tau, length = lengths[None]
    assert length[-1] > policy.target_length + 40.0  # short of the task's band at the end
    tau, length = lengths[19.6]
    assert np.all(np.abs(length[tau >= 19.6] - policy.target_length) <= RecedingHorizonOptions().length_margin_m + 1e-3)
    with pytest.raises(ValueError, match="final_arrive_by_rad must be at least"):
        RecedingHorizonOptions(late_arrive_by_rad=19.0, final_arrive_by_rad=18.0)
