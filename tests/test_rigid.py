"""Rigid-rod model (Section II.A): every check compares with an independent value."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

from tether_env.sim.params import InitialConditions, NumericsParams, TetherParams, kernel_params
from tether_env.sim.rigid import RigidSimulator
from tether_env.core.rigid import advance_rigid, generalized_forces, rigid_rhs
from tether_env.sim.simulation import STATUS_UNRESOLVED, SimulationError

TETHER = TetherParams()
W = TETHER.orbit_rate


def invariant_e(theta, theta_rate, phi, phi_rate):
    """Notes item 2.2: E = phi'^2 + 4 sin^2 phi + (theta'^2 + 3 sin^2 theta) cos^2 phi."""
    return phi_rate**2 + 4.0 * math.sin(phi) ** 2 + (theta_rate**2 + 3.0 * math.sin(theta) ** 2) * math.cos(phi) ** 2


# --- Eqs. 11-13 ---------------------------------------------------------------------------------
def _position(q, r, orbit_radius):
    """Eq. (9): R = (R + r cos th cos ph) i + r sin th cos ph j + r sin ph k."""
    th, ph = q
    return np.array([orbit_radius + r * math.cos(th) * math.cos(ph), r * math.sin(th) * math.cos(ph), r * math.sin(ph)])


def _dposition(q, j, r, orbit_radius, h=1e-3):
    """dR/dq_j by a 5-point central finite difference of Eq. (9)."""
    def at(d):
        qq = list(q)
        qq[j] += d
        return _position(qq, r, orbit_radius)
    return (-at(2 * h) + 8 * at(h) - 8 * at(-h) + at(-2 * h)) / (12 * h)


def _quadrature_forces(theta, phi, length, current, b):
    """Eq. (11) by quadrature: Q_j = int_0^l I (t x B) . dR/dq_j dr, t from Eq. (8)."""
    t = np.array([math.cos(theta) * math.cos(phi), math.sin(theta) * math.cos(phi), math.sin(phi)])
    txb = np.cross(t, b)
    out = []
    for j in range(2):
        val, _ = quad(lambda r: current * txb @ _dposition((theta, phi), j, r, TETHER.orbit_radius), 0.0, length,
                      epsabs=0.0, epsrel=1e-11)
        out.append(val)
    return out


def test_generalized_forces_match_quadrature_of_eq11():
    rng = np.random.default_rng(1)
    for _ in range(20):
        theta, phi = rng.uniform(-1.4, 1.4, 2)
        length = rng.uniform(100.0, 20_000.0)
        current = rng.uniform(-2.0, 2.0)
        b = rng.normal(size=3) * 3e-5
        got = generalized_forces(theta, phi, length, current, *b)
        ref = _quadrature_forces(theta, phi, length, current, b)
        scale = abs(current) * length**2 / 2 * np.linalg.norm(b)
        np.testing.assert_allclose(got, ref, rtol=1e-8, atol=1e-10 * scale)
    # The printed Eq. 13 sign is wrong (notes, errata): with B = B_y j at theta = phi = 0 the
    # quadrature gives Q_phi = +I l^2 B_y / 2.
    ref = _quadrature_forces(0.0, 0.0, 1000.0, 1.0, np.array([0.0, 1e-5, 0.0]))
    assert ref[1] > 0
    assert generalized_forces(0.0, 0.0, 1000.0, 1.0, 0.0, 1e-5, 0.0)[1] == pytest.approx(ref[1], rel=1e-10)


# --- free librations -------------------------------------------------------------------------------
def _zero_crossing_period(t, x):
    """Mean period from the upward zero crossings (linear interpolation)."""
    idx = np.nonzero((x[:-1] < 0) & (x[1:] >= 0))[0]
    tc = t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])
    assert len(tc) >= 3
    return float(np.mean(np.diff(tc)))


@pytest.mark.parametrize("plane, expected_s", [("in", 2 * math.pi / (math.sqrt(3) * W)), ("out", 2 * math.pi / (2 * W))])
def test_small_libration_periods(plane, expected_s):
    # 3081 s in plane, 2668 s out of plane (notes item 2.1)
    assert expected_s == pytest.approx(3081.0 if plane == "in" else 2668.0, abs=1.0)
    ic = InitialConditions.from_degrees(theta_deg=1.0) if plane == "in" else InitialConditions.from_degrees(phi_deg=1.0)
    sim = RigidSimulator(TETHER, NumericsParams(), ic)
    hist = sim.run(4.2 * expected_s, control_dt=5.0)
    x = hist["theta"] if plane == "in" else hist["phi"]
    period = _zero_crossing_period(hist["time_s"], x)
    print(f"{plane}-plane period: {period:.2f} s (linear {expected_s:.2f} s)")
    assert period == pytest.approx(expected_s, rel=0.01)
    assert period == pytest.approx(expected_s, rel=1e-3)  # measured 7e-5 (in), 6e-5 (out) at 1 deg


def test_invariant_e_conserved_fixed_length_no_current():
    ic = InitialConditions.from_degrees(10.0, 0.0, 10.0, 0.0, 1.0, 0.0)
    sim = RigidSimulator(TETHER, NumericsParams(), ic)
    e0 = invariant_e(*sim.state[:4])
    drift = 0.0
    for _ in range(40):
        sim.advance(0.5 / W)  # 40 x 0.5 rad = 20 rad of orbit
        drift = max(drift, abs(invariant_e(*sim.state[:4]) / e0 - 1.0))
    print(f"max relative drift of E over 20 rad: {drift:.2e}")
    assert sim.status.ok
    assert drift < 1e-8
    # the motion is not trivial
    assert abs(sim.state[0]) + abs(sim.state[2]) > 0.01


def test_energy_relation_to_jacobi_integral():
    # With J of notes item 2.3 for a straight rod, E = 2 J / (I_r w^2) + 3. The notes (item 2.2)
    # say "twice the Jacobi integral plus 4": the constant depends on the zero of the potential;
    # with the potential -(w^2/2) int rho (3x^2 - z^2) ds the vertical equilibrium has
    # 2J/(I_r w^2) = -3, so the offset to E (which is 0 there) is 3, not 4.
    rng = np.random.default_rng(7)
    for _ in range(10):
        th, ph = rng.uniform(-1.2, 1.2, 2)
        thd, phd = rng.uniform(-1.0, 1.0, 2)
        lam = rng.uniform(0.05, 1.0)
        sim = RigidSimulator(TETHER, NumericsParams(), InitialConditions(th, thd, ph, phd, lam, 0.0))
        m = sim.measure()
        mt = TETHER.linear_density * lam * TETHER.full_length
        ir = (TETHER.subsatellite_mass + mt / 3.0) * (lam * TETHER.full_length) ** 2
        assert invariant_e(th, thd, ph, phd) == pytest.approx(2.0 * m.energy / (ir * W**2) + 3.0, rel=1e-12, abs=1e-12)
        assert invariant_e(th, thd, ph, phd) != pytest.approx(2.0 * m.energy / (ir * W**2) + 4.0, rel=1e-6)


def test_equatorial_orbit_current_cannot_excite_phi():
    tether = TETHER.replace(inclination_deg=0.0, dipole="nontilted")
    sim = RigidSimulator(tether, NumericsParams(), InitialConditions.from_degrees(theta_deg=5.0))
    ref = RigidSimulator(tether, NumericsParams(), InitialConditions.from_degrees(theta_deg=5.0))
    max_phi = 0.0
    for k in range(40):
        current = 1.75 if (k // 3) % 2 == 0 else -1.75
        sim.advance(400.0, current=current)
        ref.advance(400.0)
        max_phi = max(max_phi, abs(sim.state[2]), abs(sim.state[3]))
    assert sim.status.ok
    assert max_phi < 1e-12
    assert abs(sim.state[0] - ref.state[0]) > 1e-3  # theta responds to the current
    print(f"max |phi|,|phi'| = {max_phi:.1e}; theta difference {abs(sim.state[0] - ref.state[0]):.3f} rad")


def test_equilibrium_tension_holds_length():
    # notes item 2.4: T(0) = 3 w^2 L (m2 + mt/2) = 17.47 N at 20 km (continuum statics)
    mt = TETHER.tether_mass
    t_eq = 3.0 * W**2 * TETHER.full_length * (TETHER.subsatellite_mass + mt / 2.0)
    assert t_eq == pytest.approx(17.47, rel=5e-3)
    kp = kernel_params(TETHER)
    out = np.empty(6)
    state = np.array([0.0, 0.0, 0.0, 0.0, 1.0, 0.0])
    rigid_rhs(state, out, 0.0, t_eq, False, 0.0, kp)
    assert np.all(np.abs(out) < 1e-12)
    rigid_rhs(state, out, 0.0, 0.9 * t_eq, False, 0.0, kp)
    assert out[5] > 0.0  # a slacker reel lets the gravity gradient deploy the tether
    # through the simulator: the length stays put at t_eq, grows at 0.9 t_eq
    sim = RigidSimulator(TETHER, NumericsParams(), InitialConditions())
    sim.advance(1000.0, tension=t_eq)
    assert abs(sim.state[4] - 1.0) < 1e-12 and abs(sim.state[5]) < 1e-12
    sim = RigidSimulator(TETHER, NumericsParams(), InitialConditions(length_ratio=0.5))
    sim.advance(1000.0, tension=0.9 * 3.0 * W**2 * 10_000.0 * (TETHER.subsatellite_mass + mt / 4.0))
    assert sim.state[4] > 0.5 and sim.state[5] > 0.0
    # locked reel: the constraint tension equals the equilibrium tension
    sim = RigidSimulator(TETHER, NumericsParams(), InitialConditions())
    assert sim.measure().tension == pytest.approx(t_eq, rel=1e-12)


def test_bad_inputs_raise_value_error_naming_the_parameter():
    sim = RigidSimulator(TETHER, NumericsParams(), InitialConditions())
    with pytest.raises(ValueError, match="duration_s"):
        sim.advance(-1.0)
    with pytest.raises(ValueError, match="current"):
        sim.advance(1.0, current=float("nan"))
    with pytest.raises(ValueError, match="current"):
        sim.advance(1.0, current=float("inf"))
    with pytest.raises(ValueError, match="tension"):
        sim.advance(1.0, tension=-1.0)
    with pytest.raises(ValueError, match="state"):
        sim.set_state([0.0, 0.0, 0.0, 0.0, -1.0, 0.0])
    assert sim.status.ok


def test_tumbling_stops_with_status_and_finite_measurement():
    sim = RigidSimulator(TETHER, NumericsParams(), InitialConditions(theta_rate=10.0))
    st = sim.advance(2000.0)
    assert not st.ok
    assert "tumbling" in st.reason
    assert 0.0 < st.time_s < 2000.0
    m = sim.measure()
    for name, v in m.as_dict().items():
        assert np.all(np.isfinite(v)), name
    assert m.time_s == pytest.approx(st.time_s)
    with pytest.raises(SimulationError):
        sim.advance(1.0)


def test_nonfinite_state_is_restored():
    kp = kernel_params(TETHER)._replace(cos_tumble=-2.0)  # no tumble check
    state = np.array([0.0, 0.0, 0.0, 0.0, 1e-3, -1.0])  # reeling in fast through zero length
    code, t = advance_rigid(state, 0.0, 10_000, 1e-3, 0.0, 0.0, False, kp)
    assert code == STATUS_UNRESOLVED  # the resolved steps stop before the length reaches zero
    assert np.all(np.isfinite(state)) and state[4] > 0.0
    assert 0.0 < t < 10_000 * 1e-3 / kp.omega
