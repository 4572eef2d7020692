"""Geomagnetic field kernels: the field at the mother satellite, in the orbital frame (Section II.C).

Orbital frame: ``i`` local vertical (radial, outward), ``j`` along-track, ``k`` orbit normal.
The field is taken at the mother satellite and constant along the tether (as in the paper).

* Non-tilted dipole, Eqs. 21-23, with ``f`` the argument of latitude::

      B_x = -2 B0 sin f sin i,   B_y = B0 cos f sin i,   B_z = B0 cos i,   B0 = mu_m / R^3

* Tilted dipole with Earth rotation, from Eq. 20 ``B = B0 [u_m - 3 (u_m . u_r) u_r]`` with the
  boreal-pole axis ``u_m = [sin b cos a_m, sin b sin a_m, cos b]`` in inertial axes,
  ``a_m(t) = a_m0 + w_E t``, node ``Omega`` and, with ``p = sin b cos(a_m - Omega)`` and
  ``q = cos b sin i + sin b cos i sin(a_m - Omega)`` (physics notes, section 3)::

      B_x = -2 B0 (p cos u + q sin u)
      B_y =    B0 (-p sin u + q cos u)
      B_z =    B0 (cos b cos i - sin b sin i sin(a_m - Omega))

  Zero tilt gives Eqs. 21-23 exactly; ``tests/test_magnetic.py`` checks both against Eq. 20
  evaluated with explicit rotation matrices.

The kernels are small pure functions of plain floats returning tuples (no allocation).
"""
from __future__ import annotations

import math

from numba import njit


@njit(cache=True)
def field_nontilted(latitude_argument, inclination, field_scale):
    """Non-tilted dipole field (Eqs. 21-23) [T] as ``(B_x, B_y, B_z)``.

    Args:
        latitude_argument: ``f = u0 + w t`` [rad].
        inclination: orbit inclination ``i`` [rad].
        field_scale: ``mu_m / R^3`` [T].
    """
    si = math.sin(inclination)
    return (
        -2.0 * field_scale * math.sin(latitude_argument) * si,
        field_scale * math.cos(latitude_argument) * si,
        field_scale * math.cos(inclination),
    )


@njit(cache=True)
def field_tilted(latitude_argument, inclination, node, field_scale, tilt, pole_right_ascension):
    """Tilted dipole field (Eq. 20 projected on the orbital frame) [T] as ``(B_x, B_y, B_z)``.

    Args:
        latitude_argument: ``u`` [rad].
        inclination: ``i`` [rad].
        node: right ascension of the ascending node ``Omega`` [rad].
        field_scale: ``mu_m / R^3`` [T].
        tilt: dipole tilt ``b`` [rad].
        pole_right_ascension: ``a_m`` of the boreal pole at this instant [rad].
    """
    sb = math.sin(tilt)
    cb = math.cos(tilt)
    si = math.sin(inclination)
    ci = math.cos(inclination)
    da = pole_right_ascension - node
    p = sb * math.cos(da)
    q = cb * si + sb * ci * math.sin(da)
    su = math.sin(latitude_argument)
    cu = math.cos(latitude_argument)
    return (
        -2.0 * field_scale * (p * cu + q * su),
        field_scale * (-p * su + q * cu),
        field_scale * (cb * ci - sb * si * math.sin(da)),
    )


@njit(cache=True)
def field_at_time(time_s, kp):
    """Field at the mother satellite at time ``time_s`` [s] for kernel parameters ``kp`` [T]."""
    u = kp.latitude_argument0 + kp.omega * time_s
    if kp.tilted == 1:
        return field_tilted(u, kp.inclination, kp.node, kp.field_scale, kp.dipole_tilt,
                            kp.dipole_ra0 + kp.earth_rate * time_s)
    return field_nontilted(u, kp.inclination, kp.field_scale)
