"""The wave-absorbing law of the attachment point (Section III.B, Eqs. 36-42), compiled.

For each transverse direction ``e`` of the chord the attachment point moves along ``e`` with
``v_e = K [alpha_e - asin(F_e / (2 T0))]`` (Eq. 39); ``alpha_e`` is the tether's angle at the
attachment measured from the chord, ``F_e = I l (t x B) . e`` the Lorentz force on the straight
tether projected on the same direction (Eqs. 41-42 with the signs derived from ``I l (t x B)``),
``T0`` the tension command or Eq. 40, ``K`` Table 1's schedule (50 m/s below 1 A, ``50/|I|``
above). :mod:`baselines.wave_absorbing` documents the derivation and wraps these functions for
the reference controller; the environment's two-time-scale option runs them inside its step.
"""
from __future__ import annotations

import math

from numba import njit

SCHEDULE_GAIN = 50.0  # m/s (Table 1)
SCHEDULE_CURRENT = 1.0  # A (Table 1)


@njit(cache=True)
def schedule_gain(current):
    """Table 1's gain ``K`` [m/s] at the current ``I`` [A]: 50 if ``|I| < 1 A`` else ``50/|I|``."""
    a = abs(current)
    return SCHEDULE_GAIN if a < SCHEDULE_CURRENT else SCHEDULE_GAIN / a


@njit(cache=True)
def eq40_tension(theta, theta_rate_nd, phi, phi_rate_nd, length, m2, rho, omega):
    """Eq. 40 [N]: ``(m2 + m_t/2) w^2 l Bk`` with the rates nondimensional (``d/d(w t)``); 0 if negative."""
    mt = rho * length
    cp2 = math.cos(phi) ** 2
    bk = phi_rate_nd ** 2 + (theta_rate_nd + 1.0) ** 2 * cp2 + 3.0 * math.cos(theta) ** 2 * cp2 - 1.0
    return max((m2 + 0.5 * mt) * omega ** 2 * length * bk, 0.0)


@njit(cache=True)
def transverse_lorentz_force(current, length, theta, phi, bx, by, bz):
    """``(F_in, F_out)`` [N]: ``I l (t x B)`` projected on ``e_th`` and ``e_ph`` (Eqs. 41-42, corrected)."""
    st = math.sin(theta)
    ct = math.cos(theta)
    sp = math.sin(phi)
    cp = math.cos(phi)
    il = current * length
    return il * (sp * (bx * ct + by * st) - bz * cp), il * (by * ct - bx * st)


@njit(cache=True)
def _bow(f, t0):
    return math.asin(min(max(f / (2.0 * t0), -1.0), 1.0))


@njit(cache=True)
def bow_angles(current, length, theta, phi, bx, by, bz, t0):
    """``asin(F_e / 2 T0)`` in the two directions [rad]: the end slopes of the static bow (0 if ``T0 <= 0``)."""
    if t0 <= 0.0:
        return 0.0, 0.0
    f_in, f_out = transverse_lorentz_force(current, length, theta, phi, bx, by, bz)
    return _bow(f_in, t0), _bow(f_out, t0)


@njit(cache=True)
def attachment_velocity(angle_in, angle_out, current, theta, phi, length, bx, by, bz, t0, gain, bow_correction,
                        speed_limit):
    """``(v_y, v_z)`` [m/s] of Eq. 39 with the gain ``K`` [m/s], clipped to ``+-speed_limit``.

    The transverse velocities ``(v_in, v_out)`` along ``e_th`` and ``e_ph`` are converted to the
    attachment velocity in the ``j``-``k`` plane whose projections they are.
    """
    b_in = 0.0
    b_out = 0.0
    if bow_correction:
        b_in, b_out = bow_angles(current, length, theta, phi, bx, by, bz, t0)
    v_in = gain * (angle_in - b_in)
    v_out = gain * (angle_out - b_out)
    st = math.sin(theta)
    ct = math.cos(theta)
    sp = math.sin(phi)
    cp = math.cos(phi)
    vy = v_in / ct
    vz = (v_out + vy * sp * st) / cp
    return min(max(vy, -speed_limit), speed_limit), min(max(vz, -speed_limit), speed_limit)
