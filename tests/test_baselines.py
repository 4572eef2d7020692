"""Reference controllers: Lyapunov identity, wave absorption, bow correction, policy."""
from __future__ import annotations

import math

import numpy as np
import pytest

from baselines.mission_function import (
    MissionFunctionLaw, control_law_nd, gains_for, mission_function, mission_rate, tension_scale,
)
from baselines.policy import ReferenceController
from baselines.wave_absorbing import eq40_tension, static_bow_angles, transverse_lorentz_force
from tether_env.sim.flexible import FlexibleSimulator
from tether_env.sim.params import InitialConditions, TetherParams, kernel_params
from tether_env.tasks import task
from tether_env.sim.rigid import RigidSimulator
from tether_env.core.rigid import rigid_rhs
from tether_env import ENV_ID

TETHER = TetherParams()
KP = kernel_params(TETHER)
W = TETHER.orbit_rate


# --- Lyapunov identity ---------------------------------------------------------------------------
def _grad_m(state, g):
    """Gradient of Eq. 24 written out by hand (independent of the law's closed form)."""
    th, thd, ph, phd, lam, lamd = state
    a = g.k2 + lam * lam
    cp2 = math.cos(ph) ** 2
    h = phd**2 + 4 * math.sin(ph) ** 2 + (thd**2 + 3 * math.sin(th) ** 2) * cp2
    sc = math.sin(ph) * math.cos(ph)
    return np.array([
        0.5 * a * 6 * math.sin(th) * math.cos(th) * cp2,
        a * thd * cp2,
        0.5 * a * (8 * sc - 2 * (thd**2 + 3 * math.sin(th) ** 2) * sc),
        a * phd,
        g.k1 * (lam - g.target_length_ratio) + lam * h,
        g.k4 * lamd,
    ])


def _m_dot_from_rhs(state, time_s, current, tension, gains):
    """dM/dtau by the chain rule: the hand-written gradient of M times the simulator's own RHS."""
    rhs = np.empty(6)
    rigid_rhs(np.asarray(state, float), rhs, current, tension, False, time_s, KP)
    return float(_grad_m(np.asarray(state, float), gains) @ rhs)


def test_gradient_of_m_matches_finite_differences():
    g = gains_for("retrieval")
    s = np.array([0.2, -0.1, 0.3, 0.2, 0.7, -0.1])
    num = np.empty(6)
    for k in range(6):
        sp, sm = s.copy(), s.copy()
        sp[k] += 1e-6
        sm[k] -= 1e-6
        num[k] = (mission_function(sp, g) - mission_function(sm, g)) / 2e-6
    np.testing.assert_allclose(_grad_m(s, g), num, rtol=1e-7, atol=1e-9)


@pytest.mark.parametrize("scenario", ["deployment", "retrieval"])
def test_lyapunov_identity_at_random_states(scenario):
    """With unsaturated controls the rigid closed loop gives M' = -k3 lam'^2 - k5 varphi^2 (Eq. 28)."""
    rng = np.random.default_rng(7)
    g = gains_for(scenario)
    from baselines.mission_function import varphi
    from tether_env.sim.magnetic import field_at_time

    n_checked = 0
    for _ in range(40):
        state = np.array([rng.uniform(-0.6, 0.6), rng.uniform(-0.5, 0.5), rng.uniform(-0.6, 0.6),
                          rng.uniform(-0.5, 0.5), rng.uniform(0.05, 1.0), rng.uniform(-0.5, 0.5)])
        t = rng.uniform(0.0, 20000.0)
        b = np.array(field_at_time(t, KP))
        u, cur = control_law_nd(state, b, g, TETHER)
        tension = u * tension_scale(state[4], TETHER)
        if u <= 0.0:  # the rigid RHS clamps a negative tension: that is the saturated case
            continue
        m_dot = _m_dot_from_rhs(state, t, cur, tension, g)
        expected = -g.k3 * state[5] ** 2 - g.k5 * varphi(state, b, g) ** 2
        scale = abs(g.k3 * state[5] ** 2) + abs(g.k5 * varphi(state, b, g) ** 2)
        assert m_dot == pytest.approx(expected, rel=1e-9, abs=1e-12 * max(scale, 1e-3))
        # and the closed form agrees with the independent chain rule
        assert mission_rate(state, b, u, cur, g, TETHER) == pytest.approx(m_dot, rel=1e-9, abs=1e-12)
        n_checked += 1
    assert n_checked >= 20


def test_printed_eq25_would_break_the_identity():
    """The printed Eq. 26 (errata) leaves a residual 2 (k2/lam + lam) P lam' in M'."""
    g = gains_for("retrieval")
    state = np.array([0.1, 0.2, 0.2, -0.1, 0.6, -0.2])
    b = np.array([1e-5, 2e-5, 1.5e-5])
    u, cur = control_law_nd(state, b, g, TETHER)
    th, thd, ph, phd, lam, lamd = state
    p = phd**2 + (thd**2 + thd) * math.cos(ph) ** 2
    mt = TETHER.linear_density * lam * TETHER.full_length
    g1 = (TETHER.subsatellite_mass + mt / 2) / (TETHER.subsatellite_mass + mt / 3)
    # printed: A_printed = A - 2 (k2/lam) P - 2 lam P  =>  u_printed = u - 2 (k2/lam + lam) P / k4
    u_printed = u - 2 * (g.k2 / lam + lam) * p / g.k4
    del g1
    m_dot_printed = _m_dot_from_rhs(state, 0.0, cur, u_printed * tension_scale(lam, TETHER), g)
    m_dot = _m_dot_from_rhs(state, 0.0, cur, u * tension_scale(lam, TETHER), g)
    assert m_dot_printed - m_dot == pytest.approx(2 * (g.k2 / lam + lam) * p * lamd, rel=1e-6)


def test_current_saturation_keeps_m_dot_negative():
    rng = np.random.default_rng(3)
    g = gains_for("case2")
    law = MissionFunctionLaw(TETHER, g)
    for _ in range(50):
        state = np.array([rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3),
                          rng.uniform(-0.3, 0.3), 1.0, 0.0])
        b = rng.normal(size=3) * 3e-5
        cur, u = law.command_nd(state, b)
        assert abs(cur) <= TETHER.current_limit + 1e-12
        assert u is None
        assert mission_rate(state, b, 0.0, cur, g, TETHER) <= 1e-15


@pytest.mark.parametrize("scenario", ["deployment", "retrieval"])
def test_mission_function_non_increasing_along_rigid_runs(scenario):
    p = task(scenario)
    g = gains_for(scenario)
    sim = RigidSimulator(p.tether, p.numerics, p.initial)
    ctl = ReferenceController(p.tether, g, wave_absorbing=False, length_rate_source="reel")
    m = sim.measure()
    checked = 0
    for _ in range(int(20.0 / W)):
        st0 = sim.state.copy()
        c = ctl(m)
        sim.advance(1.0, c.current, c.tension)
        m = sim.measure()
        if c.tension is not None and 0.0 < c.tension < p.tether.tension_limit and abs(c.current) < p.tether.current_limit:
            # M may only rise through the zero-order hold of the 1 s interval (O(dt^2) of M')
            dm = mission_function(sim.state, g) - mission_function(st0, g)
            assert dm <= 1e-9, dm
            checked += 1
    assert checked > 1000


def test_fixed_length_cases_lock_the_reel():
    for sc in ("case1", "case2", "stationkeeping"):
        assert not gains_for(sc).tension_control
        law = MissionFunctionLaw(TETHER, gains_for(sc))
        cur, ten = law.command(0.1, 1e-4, 0.1, 1e-4, 20_000.0, 3.0, (1e-5, 2e-5, 1e-5))
        assert ten is None
    with pytest.raises(ValueError):
        MissionFunctionLaw(TETHER, gains_for("case2"), tension_enabled=True)


def test_tension_clipped_at_zero_and_limit():
    law = MissionFunctionLaw(TETHER, gains_for("deployment"))
    # paying out far too fast: huge tension, clipped at the limit
    _, t_hi = law.command(0.0, 0.0, 0.0, 0.0, 1000.0, 200.0, (0.0, 0.0, 2e-5))
    assert t_hi == pytest.approx(TETHER.tension_limit)
    # reeling in fast at the target: negative u, clipped at zero
    _, t_lo = law.command(0.0, 0.0, 0.0, 0.0, 20000.0, -200.0, (0.0, 0.0, 2e-5))
    assert t_lo == 0.0


# --- equatorial orbit --------------------------------------------------------------------------
def test_equatorial_orbit_no_out_of_plane_authority():
    """i = 0, non-tilted dipole: e3 = 0, phi stays 0 and the in-plane libration is still damped."""
    t = TETHER.replace(inclination_deg=0.0)
    sim = RigidSimulator(t, initial=InitialConditions.from_degrees(10.0, 0.0, 0.0, 0.0, 1.0, 0.0))
    ctl = ReferenceController(t, gains_for("case1"), wave_absorbing=False, length_rate_source="reel")
    h = sim.run(20.0 / W, controller=ctl, control_dt=1.0, record_every=10.0)
    assert h["status"].ok
    assert np.max(np.abs(h["phi"])) < 1e-12
    assert np.all(np.isfinite(h["current"])) and np.max(np.abs(h["current"])) <= t.current_limit
    assert abs(h["theta"][-1]) < 0.2 * math.radians(10.0)
    # with an out-of-plane libration the law has no torque on it (Q_phi = 0 for any current): the
    # amplitude does not grow and decays only through the nonlinear coupling to the damped theta
    from tether_env.core.rigid import generalized_forces

    sim = RigidSimulator(t, initial=InitialConditions.from_degrees(0.0, 0.0, 10.0, 0.0, 1.0, 0.0))
    ctl = ReferenceController(t, gains_for("case1"), wave_absorbing=False, length_rate_source="reel")
    h = sim.run(20.0 / W, controller=ctl, control_dt=1.0, record_every=10.0)
    assert h["status"].ok
    amp = np.max(np.abs(h["phi"][-300:]))
    assert 0.9 * math.radians(10.0) <= amp <= math.radians(10.0) * 1.0001
    assert np.max(np.abs(h["current"])) <= t.current_limit
    for k in range(0, len(h["phi"]), 50):
        q_phi = generalized_forces(h["theta"][k], h["phi"][k], 20000.0, t.current_limit, *h["field"][k])[1]
        assert abs(q_phi) < 1e-18


# --- wave absorption ------------------------------------------------------------------------------
def _pulse_sim(amplitude=3.0, width=4000.0, centre=10000.0):
    """Vertical tether, reel locked, with a half-sine pulse in y travelling towards the attachment."""
    sim = FlexibleSimulator(TETHER, initial=InitialConditions())
    pos = sim.node_positions()
    vel = sim.node_velocities()
    s = sim.arc_lengths()
    x = (s - centre) / width
    shape = np.where(np.abs(x) < 0.5, amplitude * np.cos(math.pi * x) ** 2, 0.0)
    dshape = np.where(np.abs(x) < 0.5, -amplitude * math.pi / width * np.sin(2 * math.pi * x), 0.0)
    tension = eq40_tension(0.0, 0.0, 0.0, 0.0, TETHER.full_length, TETHER)
    c = math.sqrt(tension / TETHER.linear_density)
    pos[:, 1] += shape
    vel[:, 1] += c * dshape  # w(s, t) = f(s + c t): moves towards s = 0
    sim.set_nodes(pos, vel)
    return sim, c


def _transverse_energy(sim, e_ref):
    return sim.energy() - e_ref


@pytest.mark.parametrize("gain, remaining_max, remaining_min", [("c", 0.10, 0.0), (0.0, 10.0, 0.9)])
def test_travelling_pulse_absorbed_with_k_c_reflected_with_k0(gain, remaining_max, remaining_min):
    ref = FlexibleSimulator(TETHER, initial=InitialConditions())
    e_ref = ref.energy()
    sim, c = _pulse_sim()
    e0 = _transverse_energy(sim, e_ref)
    ctl = ReferenceController(TETHER, gains_for("case2"), current=False, wave_absorbing=gain != 0.0, wave_gain=gain)
    round_trip = 2 * TETHER.full_length / c
    m = sim.measure()
    for _ in range(int(round_trip + 20)):
        cc = ctl(m)
        sim.advance(1.0, 0.0, None, cc.attachment_velocity)
        m = sim.measure()
    frac = _transverse_energy(sim, e_ref) / e0
    assert remaining_min <= frac <= remaining_max, frac


def test_constant_current_steady_attachment_angle_and_rest():
    """0.5 A, K = 50: the angle settles at +asin(F_w / 2 T0) (not its negative) and the attachment rests."""
    sim = FlexibleSimulator(TETHER, initial=InitialConditions())
    ctl = ReferenceController(TETHER, gains_for("case2"), current=0.5, wave_absorbing=True, wave_gain=50.0)
    m = sim.measure()
    angles, bows, speeds = [], [], []
    for k in range(3000):
        c = ctl(m)
        sim.advance(1.0, c.current, c.tension, c.attachment_velocity)
        m = sim.measure()
        if k >= 2400:
            t0 = eq40_tension(m.theta, m.theta_rate / W, m.phi, m.phi_rate / W, m.length, TETHER)
            bows.append(static_bow_angles(0.5, m.length, m.theta, m.phi, m.field, t0))
            angles.append(m.attachment_angle.copy())
            speeds.append(np.hypot(*m.offset_rate))
    angles = np.array(angles)
    bows = np.array(bows)
    # in plane the load is steady (B_z): compare directly
    assert np.mean(angles[:, 0]) == pytest.approx(np.mean(bows[:, 0]), rel=0.05)
    assert np.sign(np.mean(angles[:, 0])) == np.sign(np.mean(bows[:, 0])) != 0
    # out of plane the load turns with the orbit: track it
    assert np.max(np.abs(angles[:, 1] - bows[:, 1])) < 0.05 * np.max(np.abs(bows[:, 1])) + 1e-4
    # at rest: speed two orders below the law's scale K |bow|
    assert np.max(speeds) < 0.02 * 50.0 * np.max(np.abs(bows))


def test_force_directions_match_the_simulator():
    """F_w of the law equals the simulator's resultant Lorentz force projected on e_th, e_ph."""
    sim = FlexibleSimulator(TETHER, initial=InitialConditions.from_degrees(12.0, 0.0, -7.0, 0.0))
    sim.advance(0.0, 1.0)
    from tether_env.core.continuum import compute_accelerations

    b = np.array([1.1e-5, -2.3e-5, 1.7e-5])
    n = sim.n_deployed
    acc = np.zeros_like(sim.work.acc)
    lor = np.zeros_like(sim.work.lorentz)
    s = sim.state
    work = sim.work._replace(acc=acc, mass=sim.work.mass.copy(), tension=sim.work.tension.copy(), lorentz=lor)
    compute_accelerations(s, work, sim.kp, 1.0, *b, 0.0)
    total = lor[1: n + 1].sum(axis=0)
    m = sim.measure()
    th, ph = m.theta, m.phi
    e_th = np.array([-math.sin(th), math.cos(th), 0.0])
    e_ph = np.array([-math.sin(ph) * math.cos(th), -math.sin(ph) * math.sin(th), math.cos(ph)])
    f_in, f_out = transverse_lorentz_force(1.0, m.chord_length, th, ph, b)
    assert f_in == pytest.approx(total @ e_th, rel=1e-9)
    assert f_out == pytest.approx(total @ e_ph, rel=1e-9)


# --- environment policy ---------------------------------------------------------------------------
def _env_costs(env, policy, initial, n_steps):
    obs, _ = env.reset(seed=0, options={"initial": initial})
    th, ph, cur = [0.0], [0.0], [0.0]
    i = env.unwrapped.sim.measure() if env.unwrapped.config.model == "flexible" else None
    del i
    th[0] = initial["theta_deg"] * math.pi / 180
    ph[0] = initial["phi_deg"] * math.pi / 180
    for _ in range(n_steps):
        a, _ = policy.predict(obs)
        obs, _, term, trunc, info = env.step(a)
        th.append(info["theta"])
        ph.append(info["phi"])
        cur.append(info["current"])
        if term or trunc:
            break
    tau = np.arange(len(th)) * W * env.unwrapped.config.control_dt
    j = lambda y: float(0.5 * np.sum(0.5 * (np.asarray(y[1:]) ** 2 + np.asarray(y[:-1]) ** 2) * np.diff(tau)))
    cur[0] = cur[1]
    return j(th), j(ph), j(cur)


def _direct_costs(model, scenario, n_steps, inclination=51.2, wave=True):
    from baselines.paper.reproduce import run_spec

    spec = dict(case="test", name="t", model=model, task=scenario,
                gains=scenario, wave=wave, duration_s=float(n_steps), inclination=inclination)
    s = run_spec(spec)["summary"]
    return s["J_theta"], s["J_phi"], s["J_I"]


@pytest.mark.parametrize("scenario,actuators,wave", [
    ("stationkeeping", ("current", "offset"), True),
    ("deployment", ("current", "tension", "offset"), True),
    ("retrieval", ("current", "tension", "offset"), True),
])
@pytest.mark.parametrize("model", ["rigid", "flexible"])
def test_reference_policy_matches_direct_reproduction(model, scenario, actuators, wave):
    """The policy sees only the observation; the direct run the simulator's measurements."""
    import gymnasium as gym

    from baselines.policy import ReferencePolicy

    n = 3000
    env = gym.make(ENV_ID, model=model, task=scenario, actuators=actuators)
    pol = ReferencePolicy(env.unwrapped.config)
    p = task(scenario)
    ic = p.initial
    w = p.tether.orbit_rate
    initial = {"theta_deg": math.degrees(ic.theta), "theta_rate": 0.0, "phi_deg": math.degrees(ic.phi),
               "phi_rate": 0.0, "length_m": ic.length_ratio * p.tether.full_length,
               "length_rate_mps": ic.length_ratio_rate * p.tether.full_length * w}
    got = _env_costs(env, pol, initial, n)
    ref = _direct_costs(model, scenario, n, wave=wave)
    np.testing.assert_allclose(got, ref, rtol=0.05)


def test_reference_policy_predict_shapes_and_evaluate_policy():
    import gymnasium as gym
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.evaluation import evaluate_policy

    from baselines.policy import ReferencePolicy

    env = gym.make(ENV_ID, model="rigid", duration=0.5)
    pol = ReferencePolicy(env.unwrapped.config)
    obs, _ = env.reset(seed=1)
    a, st = pol.predict(obs)
    assert a.shape == env.action_space.shape and st is None
    a2, _ = pol.predict(np.stack([obs, obs]))
    assert a2.shape == (2,) + env.action_space.shape
    np.testing.assert_allclose(a2[0], a)
    venv = make_vec_env(ENV_ID, n_envs=2, env_kwargs=dict(model="rigid", duration=0.5))
    mean, std = evaluate_policy(pol, venv, n_eval_episodes=2, warn=False)
    assert math.isfinite(mean)
    for acts in (("current",), ("offset",), ("tension",), ("current", "tension", "offset")):
        for sc in ("stationkeeping", "deployment", "retrieval"):
            e = gym.make(ENV_ID, model="flexible", task=sc, actuators=acts, duration=0.05)
            p = ReferencePolicy(e.unwrapped.config)
            o, _ = e.reset(seed=0)
            for _ in range(3):
                act, _ = p.predict(o)
                assert act.shape == e.action_space.shape and np.all(np.abs(act) <= 1.0)
                o, *_ = e.step(act)


# --- reproduction command -------------------------------------------------------------------------
def test_reproduce_smoke(tmp_path):
    """The quick reproduction (1 rad of Case 1, the first seconds of the free waves) already shows two of
    the paper's facts: the current effort is least at 51.2 deg of the inclinations run (Fig. 3b, the
    non-tilted dipole), and the wave-absorbing gain K = c moves the attachment point to its 10 m limit
    while K = 0 leaves it fixed (Fig. 5); it writes its summary, claims and figures."""
    import json

    from baselines.paper.reproduce import main

    assert main(["case1", "waves", "--quick", "--out", str(tmp_path), "--workers", "1"]) == 0
    runs = json.loads((tmp_path / "summary.json").read_text())["runs"]
    i = {k: runs[f"case1_nontilted_i{k}"]["J_I"] for k in ("0", "51.2", "90")}
    assert i["51.2"] < min(i["0"], i["90"])
    for plane in ("in", "out"):
        assert runs[f"waves_{plane}_K0"]["max_offset_m"] == 0.0
        assert runs[f"waves_{plane}_Kc"]["max_offset_m"] == pytest.approx(10.0)
    assert (tmp_path / "claims.md").exists() and (tmp_path / "fig03_case1_costs.png").exists()


@pytest.mark.slow
def test_full_reproduction(tmp_path):
    from baselines.paper.reproduce import run_all

    res = run_all(("case2",), str(tmp_path), progress=False)
    assert res["runs"]["case2_wa"]["unstable_at"] is None


# --- controllers built from the environment's configuration; the registry ------------------------
def test_controllers_take_the_config_and_an_env_with_a_deprecation_warning():
    """The same actions from the configuration as from the environment (gym env, wrapper, VecEnv),
    which still works with a DeprecationWarning; the spaces are the environment's own."""
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv

    from baselines.policy import ReferencePolicy
    from baselines.receding_horizon import RecedingHorizonRetrieval
    from baselines.swing_retrieval import SwingRetrievalPolicy

    for cls, name in ((ReferencePolicy, "deployment"), (SwingRetrievalPolicy, "retrieval"),
                      (RecedingHorizonRetrieval, "retrieval")):
        kwargs = {**task(name).env_kwargs(), "model": "rigid"}
        env = gym.make(ENV_ID, **kwargs)
        obs, _ = env.reset(seed=3)
        law = cls(env.unwrapped.config)
        assert law.observation_space == env.observation_space and law.action_space == env.action_space
        for given in (env, env.unwrapped, DummyVecEnv([lambda: gym.make(ENV_ID, **kwargs)])):
            with pytest.warns(DeprecationWarning, match=f"{cls.__name__}\\(env, ...\\) is deprecated"):
                old = cls(given)
            assert old.config == law.config
            if cls is not RecedingHorizonRetrieval:  # its action is a plan solved by IPOPT: seconds a call
                np.testing.assert_array_equal(old.predict(obs)[0], law.predict(obs)[0])
        with pytest.raises(ValueError, match="config must be a tether_env.EnvConfig"):
            cls({"task": name})


def test_controller_registry():
    """Every controller by name, built from a configuration by a picklable factory; where each is scored."""
    import functools
    import pickle

    from baselines.controllers import CONTROLLERS, Controller, controller, make_controller, register_controller
    from baselines.controllers import scored_controllers
    from baselines.policy import ReferencePolicy
    from baselines.receding_horizon import RecedingHorizonRetrieval
    from baselines.swing_retrieval import SwingRetrievalPolicy
    from tether_env.env import EnvConfig

    assert {n: c.factory for n, c in CONTROLLERS.items()} == {
        "reference": ReferencePolicy, "swing_retrieval": SwingRetrievalPolicy,
        "receding_horizon": RecedingHorizonRetrieval}
    assert all(c.name == n and c.description for n, c in CONTROLLERS.items())
    assert [n for n, c in CONTROLLERS.items() if c.slow] == ["receding_horizon"]
    assert controller("reference").tasks is None  # the yardstick: scored on every task
    assert scored_controllers("retrieval") == ("swing_retrieval", "receding_horizon")
    assert scored_controllers("stationkeeping") == ()
    config = EnvConfig.from_kwargs(task="stationkeeping", actuators=("current", "offset"))
    for wave in (True, False):
        factory = pickle.loads(pickle.dumps(functools.partial(make_controller, "reference", wave_absorbing=wave)))
        law = factory(config)
        assert isinstance(law, ReferencePolicy) and (law.controller.wave is not None) == wave
    assert make_controller("reference", config, k1=0.5).gains.k1 == 0.5
    with pytest.raises(ValueError, match="controller must be one of 'reference', 'swing_retrieval'"):
        make_controller("mission", config)
    with pytest.raises(ValueError, match="registered already"):
        register_controller(Controller("reference", ReferencePolicy, "again"))


def test_old_reproduction_modules_forward_with_a_deprecation_warning():
    import importlib
    import sys

    from baselines.paper import findings, report, reproduce

    moved = (("baselines.reproduce", reproduce, "run_all"), ("baselines.reproduce_report", report, "claims_markdown"),
             ("baselines.findings", findings, "FINDINGS"))
    for old, new, name in moved:
        sys.modules.pop(old, None)
        with pytest.warns(DeprecationWarning, match=f"{old} is deprecated"):
            module = importlib.import_module(old)
        assert getattr(module, name) is getattr(new, name)
