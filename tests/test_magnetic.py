"""Geomagnetic field (Section II.C), checked against Eq. 20 evaluated independently."""
from __future__ import annotations

import math

import numpy as np
import pytest

from tether_env.sim.magnetic import field_nontilted, field_tilted, magnetic_field
from tether_env.sim.params import NumericsParams, TetherParams


def r1(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def r3(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def eq20_orbital(u, inc, node, b0, tilt, a_m):
    """Eq. (20) in inertial axes, projected on the orbital frame.

    The columns of ``C = R3(Omega) R1(i) R3(u)`` are the orbital axes in inertial axes:
    ``i = u_r`` (radial), ``j`` along-track, ``k`` orbit normal.
    """
    c = r3(node) @ r1(inc) @ r3(u)
    u_r = c[:, 0]
    u_m = np.array([math.sin(tilt) * math.cos(a_m), math.sin(tilt) * math.sin(a_m), math.cos(tilt)])
    b_inertial = b0 * (u_m - 3.0 * (u_m @ u_r) * u_r)
    return c.T @ b_inertial


def test_orbital_frame_axes():
    c = r3(0.3) @ r1(0.9) @ r3(1.1)
    # j is the direction of motion: d u_r / du
    h = 1e-6
    dur = ((r3(0.3) @ r1(0.9) @ r3(1.1 + h))[:, 0] - (r3(0.3) @ r1(0.9) @ r3(1.1 - h))[:, 0]) / (2 * h)
    np.testing.assert_allclose(dur, c[:, 1], atol=1e-9)
    np.testing.assert_allclose(np.cross(c[:, 0], c[:, 1]), c[:, 2], atol=1e-15)


def test_fields_match_eq20():
    rng = np.random.default_rng(3)
    b0 = 2.8e-5
    for _ in range(50):
        u, node, a_m = rng.uniform(-2 * math.pi, 2 * math.pi, 3)
        inc = rng.uniform(0.0, math.pi)
        tilt = rng.uniform(0.0, 0.5 * math.pi)
        ref = eq20_orbital(u, inc, node, b0, tilt, a_m)
        got = np.array(field_tilted(u, inc, node, b0, tilt, a_m))
        np.testing.assert_allclose(got, ref, rtol=1e-12, atol=1e-12 * b0)
        ref0 = eq20_orbital(u, inc, node, b0, 0.0, a_m)
        np.testing.assert_allclose(np.array(field_nontilted(u, inc, b0)), ref0, rtol=1e-12, atol=1e-12 * b0)
        np.testing.assert_allclose(np.array(field_tilted(u, inc, node, b0, 0.0, a_m)),
                                   np.array(field_nontilted(u, inc, b0)), rtol=1e-13, atol=1e-14 * b0)


def test_field_magnitude_at_magnetic_equator_and_pole():
    b0 = 2.8e-5
    # non-tilted, polar orbit: u = 0 on the equator, u = 90 deg over the pole
    assert np.linalg.norm(field_nontilted(0.0, 0.5 * math.pi, b0)) == pytest.approx(b0, rel=1e-14)
    assert np.linalg.norm(field_nontilted(0.5 * math.pi, 0.5 * math.pi, b0)) == pytest.approx(2 * b0, rel=1e-14)
    # tilted: the orbit with node a_m - 90 deg and inclination 90 deg - b passes over the
    # magnetic pole at u = 90 deg and crosses the magnetic equator at u = 0
    tilt, a_m = math.radians(10.3), math.radians(209.0)
    node, inc = a_m - 0.5 * math.pi, 0.5 * math.pi - tilt
    assert np.linalg.norm(field_tilted(0.0, inc, node, b0, tilt, a_m)) == pytest.approx(b0, rel=1e-13)
    assert np.linalg.norm(field_tilted(0.5 * math.pi, inc, node, b0, tilt, a_m)) == pytest.approx(2 * b0, rel=1e-13)


def test_magnetic_field_tilted_uses_earth_rotation():
    tether = TetherParams(dipole="tilted", node_deg=20.0, initial_latitude_argument_deg=30.0)
    t = 3000.0
    u = math.radians(30.0) + tether.orbit_rate * t
    a_m = math.radians(tether.dipole_right_ascension_deg) + tether.earth_rotation_rate * t
    ref = eq20_orbital(u, math.radians(tether.inclination_deg), math.radians(20.0), tether.field_scale,
                       math.radians(tether.dipole_tilt_deg), a_m)
    np.testing.assert_allclose(magnetic_field(t, tether), ref, rtol=1e-12, atol=1e-12 * tether.field_scale)
    # and not the frozen pole
    frozen = eq20_orbital(u, math.radians(tether.inclination_deg), math.radians(20.0), tether.field_scale,
                          math.radians(tether.dipole_tilt_deg), math.radians(tether.dipole_right_ascension_deg))
    assert np.max(np.abs(magnetic_field(t, tether) - frozen)) > 1e-3 * tether.field_scale
    # array input
    arr = magnetic_field(np.array([0.0, t]), tether)
    assert arr.shape == (2, 3)
    np.testing.assert_allclose(arr[1], ref, rtol=1e-12, atol=1e-12 * tether.field_scale)
    # non-tilted default: Eqs. 21-23 with f = w t
    base = TetherParams()
    f = base.orbit_rate * t
    i = math.radians(base.inclination_deg)
    b0 = base.field_scale
    np.testing.assert_allclose(magnetic_field(t, base),
                               [-2 * b0 * math.sin(f) * math.sin(i), b0 * math.cos(f) * math.sin(i), b0 * math.cos(i)],
                               rtol=1e-12)


@pytest.mark.parametrize("kwargs, pattern", [
    ({"full_length": -5.0}, r"full_length must be in \[100, 1e\+06\]"),
    ({"inclination_deg": 200.0}, r"inclination_deg must be in \[0, 180\]"),
    ({"subsatellite_mass": 0.0}, r"subsatellite_mass must be in \(0, 1e\+06\]"),
    ({"current_limit": float("nan")}, r"current_limit must be in"),
    ({"dipole": "quadrupole"}, r"dipole must be one of"),
])
def test_tether_params_validation(kwargs, pattern):
    with pytest.raises(ValueError, match=pattern):
        TetherParams(**kwargs)


def test_numerics_params_validation():
    with pytest.raises(ValueError, match=r"n_elements must be an integer in \[2, 2000\]"):
        NumericsParams(n_elements=1)
    with pytest.raises(ValueError, match="time_step"):
        NumericsParams(time_step=-0.1)
