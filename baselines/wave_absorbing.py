"""Wave-absorbing law for the attachment point (Section III.B, Eqs. 36-42), in and out of plane.

For each transverse direction ``e`` of the chord (the straight line from the attachment point to
the subsatellite) the attachment point moves along ``e`` with the velocity (Eq. 39)

    v_e = K [alpha_e - asin(F_e / (2 T0))]

* ``alpha_e``: the tether's angle at the attachment point measured from the chord in direction
  ``e`` (the sensor ``Measurements.attachment_angle``; physics notes, errata for Eqs. 36-39: the
  waves are those superimposed on the rigid-body mode, not the absolute slope).
* ``F_e = I l (t x B) . e``: the Lorentz force on the straight tether (``t`` the chord direction,
  Eq. 8) projected on the same directions the angle uses, in-plane
  ``e_th = (-sin th, cos th, 0)`` and out-of-plane ``e_ph = (-sin ph cos th, -sin ph sin th, cos ph)``::

      F_in  = I l [sin ph (B_x cos th + B_y sin th) - B_z cos ph]      (printed Eq. 41 has +B_z)
      F_out = I l (B_y cos th - B_x sin th)                            (printed Eq. 42 has the opposite sign)

  A uniform load ``F_e`` on a string at tension ``T0`` bows it into a parabola whose end slopes,
  measured from the chord, are ``F_e / (2 T0)`` towards the load; so at steady state the measured
  angle is ``+asin(F_e / 2 T0)`` and the attachment point is at rest (checked by a constant-current
  run, ``tests/test_baselines.py``).
* ``T0``: the tension command when the deployer controls the tension, else Eq. 40,
  ``T0 = (m2 + m_t/2) w^2 l [phi'^2 + (theta'+1)^2 cos^2 phi + 3 cos^2 theta cos^2 phi - 1]``.
* ``K``: Table 1's schedule ``K = 50 m/s`` if ``|I| < 1 A`` else ``50/|I|``; or ``K = c =
  sqrt(T0 / rho)`` (perfect absorption, Eq. 37); or a constant.

The commanded transverse velocities ``(v_in, v_out)`` are converted to the attachment velocity
``(v_y, v_z)`` in the orbital frame (the attachment moves in the ``j``-``k`` plane) whose projections
on ``e_th`` and ``e_ph`` are ``v_in`` and ``v_out``; at small angles ``v_y = v_in``, ``v_z = v_out``.
The offset limit (10 m) is applied by the simulator, which stops only outward motion (errata
for Eq. 38).
"""
from __future__ import annotations

import math

from tether_env.sim.params import TetherParams

from tether_env.core.wavelaw import SCHEDULE_CURRENT, SCHEDULE_GAIN  # noqa: F401  (Table 1)
from tether_env.core.wavelaw import attachment_velocity, schedule_gain
from tether_env.core.wavelaw import bow_angles as _bow_angles
from tether_env.core.wavelaw import transverse_lorentz_force as _force
from tether_env.core.wavelaw import eq40_tension as _eq40


def transverse_lorentz_force(current: float, length: float, theta: float, phi: float, field):
    """``(F_in, F_out)`` [N]: ``I l (t x B)`` projected on ``e_th`` and ``e_ph``."""
    bx, by, bz = (float(b) for b in field)
    return _force(float(current), float(length), float(theta), float(phi), bx, by, bz)


def eq40_tension(theta, theta_rate_nd, phi, phi_rate_nd, length, tether: TetherParams) -> float:
    """Eq. 40 [N]: ``(m2 + m_t/2) w^2 l Bk`` with rates nondimensional; 0 if negative."""
    return float(_eq40(float(theta), float(theta_rate_nd), float(phi), float(phi_rate_nd), float(length),
                       float(tether.subsatellite_mass), float(tether.linear_density), tether.orbit_rate))


def wave_gain(mode, current: float, t0: float, tether: TetherParams) -> float:
    """Gain ``K`` [m/s]: ``"schedule"`` (Table 1), ``"c"`` (``sqrt(T0/rho)``) or a number."""
    if mode == "schedule":
        return float(schedule_gain(float(current)))
    if mode == "c":
        return math.sqrt(max(t0, 0.0) / tether.linear_density)
    k = float(mode)
    if not math.isfinite(k) or k < 0.0:
        raise ValueError(f"gain must be 'schedule', 'c' or a finite number >= 0, got {mode!r}")
    return k


def static_bow_angles(current, length, theta, phi, field, t0):
    """``asin(F_e / 2 T0)`` for the two directions [rad] (argument clipped to [-1, 1])."""
    bx, by, bz = (float(b) for b in field)
    return _bow_angles(float(current), float(length), float(theta), float(phi), bx, by, bz, float(t0))


class WaveAbsorbingLaw:
    """Eq. 39 in both transverse directions.

    Args:
        tether: system parameters.
        gain: ``"schedule"`` (Table 1, default), ``"c"`` or a constant [m/s].
        bow_correction: subtract ``asin(F_e / 2 T0)`` (Eq. 39); ``False`` gives Eq. 36.
        speed_limit: clip of each velocity component [m/s]; default the tether's limit.

    ``law.velocity(attachment_angle, current, theta, phi, length, field, t0)`` returns ``(v_y, v_z)``.
    """

    def __init__(self, tether: TetherParams, gain="schedule", bow_correction: bool = True,
                 speed_limit: float | None = None):
        self.tether = tether
        wave_gain(gain, 0.0, 1.0, tether)  # validate
        self.gain = gain
        self.bow_correction = bool(bow_correction)
        self.speed_limit = tether.attachment_speed_limit if speed_limit is None else float(speed_limit)
        self.last_gain = 0.0

    def velocity(self, attachment_angle, current, theta, phi, length, field, t0):
        k = wave_gain(self.gain, current, t0, self.tether)
        self.last_gain = k
        bx, by, bz = (float(b) for b in field)
        return attachment_velocity(float(attachment_angle[0]), float(attachment_angle[1]), float(current),
                                   float(theta), float(phi), float(length), bx, by, bz, float(t0), k,
                                   self.bow_correction, self.speed_limit)
