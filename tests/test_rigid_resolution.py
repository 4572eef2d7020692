"""Rigid-rod kernel: steps that resolve the state's own time scales (tether_env.core.rigid.advance_rigid).

Every check compares with an independent fact: bounds a learner may rely on, plain fixed-step
RK4 written here in NumPy, and the Jacobi constant of Hill's equations.
"""
from __future__ import annotations

import math

import gymnasium as gym
import numpy as np
import pytest

import tether_env  # noqa: F401  (registers the environment)
from tether_env.sim.params import InitialConditions, NumericsParams, TetherParams, kernel_params
from tether_env.core.rigid import DTAU_MAX, DTAU_MIN, RESOLUTION, advance_rigid, inverse_time_scale, rigid_rhs
from tether_env.sim.rigid import UNRESOLVED_REASON, RigidSimulator
from tether_env.sim.simulation import STATUS_OK, STATUS_TUMBLING, STATUS_UNRESOLVED

TETHER = TetherParams()
W = TETHER.orbit_rate
BOUND = 1e12  # no float handed to a learner may be larger in magnitude
REPRODUCER = {"theta_deg": 0, "theta_rate": -0.0117, "phi_deg": 0, "phi_rate": 0.0117, "length_m": 0.001,
              "length_rate_mps": 20.0}


def _floats(x):
    """All floats in an obs / info structure, flattened."""
    if isinstance(x, dict):
        return [v for k in x for v in _floats(x[k])]
    if isinstance(x, (np.ndarray, list, tuple)):
        return [float(v) for v in np.asarray(x, dtype=float).ravel()]
    if isinstance(x, (bool, str)) or x is None:
        return []
    return [float(x)]


def _assert_moderate(obs, reward, info, where):
    values = _floats(obs) + [reward] + _floats(info)
    bad = [v for v in values if not (math.isfinite(v) and abs(v) < BOUND)]
    assert not bad, f"{where}: non-finite or huge values {bad[:5]} in obs/reward/info {info}"


# --- the divergence found by fuzzing -------------------------------------------------------------
def test_reproducer_ends_cleanly_with_moderate_values():
    env = gym.make("TetherLibration-v0", model="rigid", control_dt=600.0)
    obs, info = env.reset(options={"initial": dict(REPRODUCER)})
    _assert_moderate(obs, 0.0, info, "reset")
    obs, reward, terminated, truncated, info = env.step([0, 1, -1, 1])
    _assert_moderate(obs, reward, info, "step")
    assert terminated and not truncated
    assert UNRESOLVED_REASON in info["termination_reason"]  # 1 mm at 20 m/s: l / (dl/dt) = 50 us
    assert info["length"] > 0.0
    # from 1 m the same start is resolved: it pays out, comes back under the 34.9 N, spins up as
    # it closes in (angular momentum) and tumbles, a few minutes in
    obs, info = env.reset(options={"initial": dict(REPRODUCER, length_m=1.0)})
    obs, reward, terminated, truncated, info = env.step([0, 1, -1, 1])
    _assert_moderate(obs, reward, info, "step from 1 m")
    assert terminated and "tumbling" in info["termination_reason"]
    assert 100.0 < info["time_s"] < 600.0
    env.close()


def test_measure_after_a_reel_in_to_zero_length_is_finite_and_moderate():
    # a 20 m tether reeled in at 20 m/s (lambda' = -0.85) under the full tension limit: the length
    # goes to zero within a second; the run stops before, with lambda > 0 and moderate values
    ic = InitialConditions.from_si(TETHER, 5.0, 1e-3, 5.0, -1e-3, 20.0, -20.0)
    sim = RigidSimulator(TETHER, NumericsParams(), ic)
    st = sim.advance(600.0, current=1.75, tension=TETHER.tension_limit)
    assert not st.ok and st.code == STATUS_UNRESOLVED and st.reason == UNRESOLVED_REASON
    assert 0.0 < st.time_s < 2.0
    assert np.all(np.isfinite(sim.state)) and sim.state[4] > 0.0
    m = sim.measure()
    assert m.time_s == st.time_s
    for name, v in m.as_dict().items():
        assert np.all(np.isfinite(v)) and np.all(np.abs(v) < BOUND), (name, v)
    assert m.length < 1.0  # it did get close to the deployer


def test_unresolvable_state_stops_without_a_step_and_work_is_bounded():
    kp = kernel_params(TETHER)
    # |lambda'| / lambda = 1.7e7 per rad: a substep of RESOLUTION / 1.7e7 < DTAU_MIN would be needed
    state = np.array([0.0, 0.0, 0.0, 0.0, 5e-8, -0.85])
    assert RESOLUTION / (0.85 / 5e-8) < DTAU_MIN
    before = state.copy()
    code, t = advance_rigid(state, 12.5, 1000, DTAU_MAX, 0.0, 0.0, False, kp)
    assert code == STATUS_UNRESOLVED and t == 12.5
    assert np.array_equal(state, before)
    # a 600 s interval that hits the singularity costs at most 2 DTAU_MAX / DTAU_MIN + 1 substeps
    # per step; in practice the approach is geometric and takes milliseconds
    state = np.array([0.0, 0.0, 0.0, 0.0, 1e-3, -1.0])
    code, t = advance_rigid(state, 0.0, 707, 600.0 * W / 707, 0.0, 0.0, False, kp._replace(cos_tumble=-2.0))
    assert code == STATUS_UNRESOLVED and 0.0 < t < 600.0 and state[4] > 0.0


# --- fuzz: whatever the start and the actions, a learner sees finite, moderate numbers -------------
def _edge(rng, low, high):
    r = rng.random()
    if r < 0.3:
        return low
    if r < 0.6:
        return high
    if r < 0.7:
        return 0.0 if low < 0.0 < high else low
    return float(rng.uniform(low, high))


def test_fuzz_rigid_env_edge_starts_stay_finite_and_moderate():
    rng = np.random.default_rng(20240607)
    ended = {}
    for case in range(200):
        r = rng.random()
        if r < 0.25:
            control_dt = 600.0
        elif r < 0.35:
            control_dt = 0.05
        else:
            control_dt = float(math.exp(rng.uniform(math.log(0.05), math.log(600.0))))
        r = rng.random()
        length_m = 0.001 if r < 0.35 else 20_000.0 if r < 0.55 else float(10 ** rng.uniform(-3.0, 4.3))
        initial = {
            "theta_deg": _edge(rng, -89.0, 89.0), "phi_deg": _edge(rng, -89.0, 89.0),
            "theta_rate": _edge(rng, -0.0117, 0.0117), "phi_rate": _edge(rng, -0.0117, 0.0117),
            "length_m": length_m,
            "length_rate_mps": _edge(rng, -20.0, 20.0),
        }
        env = gym.make("TetherLibration-v0", model="rigid", control_dt=control_dt)
        obs, info = env.reset(seed=case, options={"initial": initial})
        where = f"case {case}: control_dt={control_dt:g}, {initial}"
        _assert_moderate(obs, 0.0, info, where)
        for k in range(4):
            action = rng.choice([-1.0, 1.0], size=env.action_space.shape) if rng.random() < 0.5 else \
                rng.uniform(-1.0, 1.0, size=env.action_space.shape)
            obs, reward, terminated, truncated, info = env.step(action)
            _assert_moderate(obs, reward, info, f"{where}, step {k}")
            assert info["length"] > 0.0, where
            if terminated:
                assert info["termination_reason"], where
                ended[info["termination_reason"]] = ended.get(info["termination_reason"], 0) + 1
            if terminated or truncated:
                break
        env.close()
    print(f"200 fuzz cases; terminations: {ended}")
    # the fuzz does reach both the tumble and the unresolvable singularity
    assert UNRESOLVED_REASON in ended and any("tumbling" in reason for reason in ended)


# --- resolved runs are plain fixed-step RK4 ------------------------------------------------------
def _fixed_step_rk4(state, time_s, n_steps, dtau, current, tension, fixed_length, kp):
    """Classical RK4 with a fixed step, in NumPy (same operation order as the kernel's steps)."""
    state = np.array(state, dtype=float)
    k1, k2, k3, k4 = (np.empty(6) for _ in range(4))
    dt_s = dtau / kp.omega
    for n in range(n_steps):
        t = time_s + n * dt_s
        rigid_rhs(state, k1, current, tension, fixed_length, t, kp)
        rigid_rhs(state + 0.5 * dtau * k1, k2, current, tension, fixed_length, t + 0.5 * dt_s, kp)
        rigid_rhs(state + 0.5 * dtau * k2, k3, current, tension, fixed_length, t + 0.5 * dt_s, kp)
        rigid_rhs(state + dtau * k3, k4, current, tension, fixed_length, t + dt_s, kp)
        state = state + dtau / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    return state


# Table 1 initial states {theta, theta', phi, phi', lambda, lambda'} (deg, Table 1 rates)
TABLE1 = {
    "case1": InitialConditions.from_degrees(10.0, 0.0, 10.0, 0.0, 1.0, 0.0),
    "case2": InitialConditions.from_degrees(0.0, 0.0, 10.0, 0.0, 1.0, 0.0),
    "deployment": InitialConditions.from_degrees(0.0, 0.0, 30.0, 0.0, 0.02, 15.0 / (TETHER.full_length * W)),
    "retrieval": InitialConditions.from_degrees(0.0, 0.0, 15.0, 0.0, 1.0, 0.0),
}


@pytest.mark.parametrize("name, current, tension_factor", [
    ("case1", 1.75, None), ("case2", -1.0, None), ("deployment", 0.5, 0.3), ("retrieval", 1.0, 1.1),
])
def test_resolved_runs_are_bit_identical_to_fixed_step_rk4(name, current, tension_factor):
    kp = kernel_params(TETHER)
    ic = TABLE1[name]
    state = np.array([ic.theta, ic.theta_rate, ic.phi, ic.phi_rate, ic.length_ratio, ic.length_ratio_rate])
    t_eq = 3.0 * W**2 * ic.length_ratio * TETHER.full_length * TETHER.subsatellite_mass
    tension = 0.0 if tension_factor is None else tension_factor * t_eq
    fixed = tension_factor is None
    n = 2000  # 2 rad of orbit at DTAU_MAX; 0.3 T_eq pays out from 0.4 km at 15 m/s
    ref = _fixed_step_rk4(state, 0.0, n, DTAU_MAX, current, tension, fixed, kp)
    # the fixed step resolves these runs with a wide margin: no substep is taken
    peak = 0.0
    s = state.copy()
    k1 = np.empty(6)
    for _ in range(n // 100):
        rigid_rhs(s, k1, current, tension, fixed, 0.0, kp)
        peak = max(peak, DTAU_MAX * inverse_time_scale(s, k1))
        advance_rigid(s, 0.0, 100, DTAU_MAX, current, tension, fixed, kp)
    assert peak < 0.5 * RESOLUTION
    got = state.copy()
    code, t = advance_rigid(got, 0.0, n, DTAU_MAX, current, tension, fixed, kp)
    assert code == STATUS_OK
    assert t == n * (DTAU_MAX / kp.omega)
    assert got.tobytes() == ref.tobytes()


# --- unresolved by the fixed step, resolved by the substeps ---------------------------------------
def _hill_jacobi(s):
    """Jacobi constant of Hill's equations in the rigid model's spherical coordinates (per unit mass,
    nondimensional): ``1/2 [lambda'^2 + lambda^2 (phi'^2 + theta'^2 cos^2 phi)]
    - 1/2 lambda^2 (3 cos^2 theta cos^2 phi - sin^2 phi)``."""
    th, thd, ph, phd, lam, lamd = s
    cp2 = math.cos(ph) ** 2
    kinetic = 0.5 * (lamd**2 + lam**2 * (phd**2 + thd**2 * cp2))
    return kinetic - 0.5 * lam**2 * (3.0 * math.cos(th) ** 2 * cp2 - math.sin(ph) ** 2)


def _fixed_step_advance(s, n, dtau, kp):
    return _fixed_step_rk4(s, 0.0, n, dtau, 0.0, 0.0, False, kp)


def test_close_flyby_conserves_the_hill_jacobi_constant():
    # With a massless tether (Gamma_1 = Gamma_3 = 1, Gamma_2 = 0), no tension and no current, Eqs.
    # 1-3 are Hill's equations of the free subsatellite: its Jacobi constant is conserved. The
    # subsatellite falls from 1 km at 23.5 m/s and passes the deployer at ~20 m with theta' ~ 1e3,
    # far beyond what the fixed step resolves (DTAU_MAX * 1e3 = 1).
    kp = kernel_params(TetherParams(linear_density=1e-12), NumericsParams(tumble_angle_deg=180.0))
    s0 = np.array([0.0, -0.6, 0.1, 0.0, 0.05, -1.0])
    c0 = _hill_jacobi(s0)
    n = 200  # 0.2 rad: in and out again
    s = s0.copy()
    code, t = advance_rigid(s, 0.0, n, DTAU_MAX, 0.0, 0.0, False, kp)
    assert code == STATUS_OK
    drift = abs(_hill_jacobi(s) / c0 - 1.0)
    print(f"relative Jacobi drift through the flyby: {drift:.1e}")
    assert drift < 1e-5  # measured 4.2e-6 (1.2e-7 with RESOLUTION / 2)
    assert s[4] > 0.1 and abs(s[0]) > 2.5  # it came back out, on the other side
    # the same run with the fixed step is wrong by percent: the test above can fail
    bad = _fixed_step_advance(s0, n, DTAU_MAX, kp)
    assert abs(_hill_jacobi(bad) / c0 - 1.0) > 1e-2
    # and the substeps converge to a fixed-step run fine enough for the whole flyby
    fine = _fixed_step_advance(s0, 200 * 30, DTAU_MAX / 30, kp)
    assert np.allclose(s, fine, rtol=1e-4, atol=1e-6)


def test_tumbling_is_detected_on_a_resolved_step():
    # a fast spin at fixed length: each substep turns the tether by at most RESOLUTION rad, so the
    # tumble is caught within RESOLUTION of the tumble angle (a step of DTAU_MAX turns it by 2.9 rad)
    kp = kernel_params(TETHER)
    s = np.array([0.0, 2900.0, 0.0, 0.0, 1.0, 0.0])
    code, t = advance_rigid(s, 0.0, 100, DTAU_MAX, 0.0, 0.0, True, kp)
    assert code == STATUS_TUMBLING
    assert math.pi / 2 < abs(s[0]) < math.pi / 2 + RESOLUTION
    assert 0.0 < t < DTAU_MAX / kp.omega
