"""Mission-function law for tension and current (Section III.A, Eqs. 24-29), corrected.

Nondimensional rigid-rod state ``s = [theta, theta', phi, phi', lam, lam']`` (``()' = d/d(w t)``,
``lam = l / L_f``), field ``B = (B_x, B_y, B_z)`` [T] at the mother satellite. The mission function
(Eq. 24) is

    M = 1/2 k1 (lam - lam_c)^2 + 1/2 (k2 + lam^2) H + 1/2 k4 lam'^2,
    H = phi'^2 + 4 sin^2 phi + (theta'^2 + 3 sin^2 theta) cos^2 phi.

Along the rigid model as implemented in ``tether_env/sim/rigid.py`` (Eqs. 1-3, Eq. 12, Eq. 13 with
the corrected sign) its derivative is (``baselines/paper/derive_mission_function.py`` checks this
symbolically)::

    M' = lam' (A - k4 u) + I varphi / (2 (m2 + m_t/3) w^2)
    A  = k1 (lam - lam_c) - lam (1 - k4 G3) Bk + 3 lam - k4 G2 lam'^2/lam
         - 2 (k2/lam) G1 P - 2 lam (G1 - 1) P
    Bk = phi'^2 + (theta'+1)^2 cos^2 phi + 3 cos^2 theta cos^2 phi - 1      (bracket of Eq. 3)
    P  = phi'^2 + (theta'^2 + theta') cos^2 phi
    varphi = (k2 + lam^2) [theta' (e1 sin phi cos phi - e2) + phi' e3]      (Eq. 29)
    e1 = B_x cos theta + B_y sin theta,  e2 = B_z cos^2 phi,  e3 = B_y cos theta - B_x sin theta

The printed Eq. 25 has ``-2 (k2/lam)(G1 + 1) P - 2 lam G1 P`` instead of the last two terms
(physics notes, errata). The law

    u = (A + k3 lam') / k4,        I = -2 k5 (m2 + m_t/3) w^2 varphi   (SI: I in A, B in T, w in rad/s)

gives the closed loop ``M' = -k3 lam'^2 - k5 varphi^2`` (Eq. 28). The tension is
``T = u (m2 + m_t) L_f w^2`` [N]. Saturations: the current is clipped to ``+-I_max`` (a scaling by
a factor in (0, 1], so its term stays ``<= 0``); the tension is clipped to ``[0, T_max]`` (which
can break ``M' <= 0``: a tether cannot push). ``k4 = 0`` (Cases 1 and 2, fixed length) means no
tension control: the reel is locked (``tension=None``), ``lam' = 0`` and ``M' = -k5 varphi^2``.

The law uses only sensor quantities: the libration angles and rates of the chord, the deployed
length and its rate, and the field measured at the mother satellite.
"""
from __future__ import annotations

import math
import numpy as np

from tether_env.sim.params import TetherParams
from tether_env.core.rigid import mass_parameters
from tether_env.sim.simulation import Controls
from tether_env.tasks import MissionGains, task


def gains_for(task_name: str, **overrides) -> MissionGains:
    """The Table 1 gains of a task (``case1``, ``stationkeeping``/``case2``, ``deployment``, ``retrieval``).

    They live with the task in :mod:`tether_env.tasks` (``task(name).reference_gains``).
    """
    g = task(task_name).reference_gains
    return g.replace(**overrides) if overrides else g


# ------------------------------------------------------------------------------------------------
# pieces of the law (plain floats)
# ------------------------------------------------------------------------------------------------
def mission_function(state, gains: MissionGains) -> float:
    """``M`` of Eq. 24 at the nondimensional state ``[theta, theta', phi, phi', lam, lam']``."""
    th, thd, ph, phd, lam, lamd = (float(x) for x in state)
    h = phd * phd + 4.0 * math.sin(ph) ** 2 + (thd * thd + 3.0 * math.sin(th) ** 2) * math.cos(ph) ** 2
    return (0.5 * gains.k1 * (lam - gains.target_length_ratio) ** 2 + 0.5 * (gains.k2 + lam * lam) * h
            + 0.5 * gains.k4 * lamd * lamd)


def varphi(state, field, gains: MissionGains) -> float:
    """``varphi`` of Eq. 29 [T] (field in T)."""
    th, thd, ph, phd, lam, _ = (float(x) for x in state)
    bx, by, bz = (float(b) for b in field)
    st, ct, sph, cph = math.sin(th), math.cos(th), math.sin(ph), math.cos(ph)
    e1 = bx * ct + by * st
    e2 = bz * cph * cph
    e3 = by * ct - bx * st
    return (gains.k2 + lam * lam) * (thd * (e1 * sph * cph - e2) + phd * e3)


def length_bracket_a(state, gains: MissionGains, tether: TetherParams) -> float:
    """``A``, the coefficient of ``lam'`` in ``M'`` without the ``-k4 u`` term (corrected Eq. 25)."""
    th, thd, ph, phd, lam, lamd = (float(x) for x in state)
    _, g1, g2, g3 = mass_parameters(lam, tether.linear_density, tether.full_length, tether.subsatellite_mass)
    cp2 = math.cos(ph) ** 2
    bk = phd * phd + (thd + 1.0) ** 2 * cp2 + 3.0 * math.cos(th) ** 2 * cp2 - 1.0
    p = phd * phd + (thd * thd + thd) * cp2
    return (gains.k1 * (lam - gains.target_length_ratio) - lam * (1.0 - gains.k4 * g3) * bk + 3.0 * lam
            - gains.k4 * g2 * lamd * lamd / lam - 2.0 * (gains.k2 / lam) * g1 * p - 2.0 * lam * (g1 - 1.0) * p)


def mission_rate(state, field, u: float, current: float, gains: MissionGains, tether: TetherParams) -> float:
    """The closed form ``M' = lam' (A - k4 u) + I varphi / (2 (m2 + m_t/3) w^2)`` for given controls.

    ``u`` is the nondimensional tension of Eq. 3 (ignored when ``lam' = 0``), ``current`` in A.
    """
    lam, lamd = float(state[4]), float(state[5])
    mt = tether.linear_density * lam * tether.full_length
    w = tether.orbit_rate
    out = current * varphi(state, field, gains) / (2.0 * (tether.subsatellite_mass + mt / 3.0) * w * w)
    if lamd != 0.0:
        out += lamd * (length_bracket_a(state, gains, tether) - gains.k4 * u)
    return out


def control_law_nd(state, field, gains: MissionGains, tether: TetherParams):
    """Unsaturated law: ``(u, I)`` with ``u`` nondimensional (``None`` if ``k4 = 0``) and ``I`` in A."""
    lam, lamd = float(state[4]), float(state[5])
    mt = tether.linear_density * lam * tether.full_length
    w = tether.orbit_rate
    current = -2.0 * gains.k5 * (tether.subsatellite_mass + mt / 3.0) * w * w * varphi(state, field, gains)
    u = None
    if gains.tension_control:
        u = (length_bracket_a(state, gains, tether) + gains.k3 * lamd) / gains.k4
    return u, current


def tension_scale(lam: float, tether: TetherParams) -> float:
    """``(m2 + m_t) L_f w^2`` [N]: ``T = u`` times this (Eq. 3)."""
    mt = tether.linear_density * lam * tether.full_length
    return (tether.subsatellite_mass + mt) * tether.full_length * tether.orbit_rate ** 2


def nondimensional_state(theta, theta_rate, phi, phi_rate, length, length_rate, tether: TetherParams) -> np.ndarray:
    """SI sensor values (rad, rad/s, m, m/s) to ``[theta, theta', phi, phi', lam, lam']``."""
    w = tether.orbit_rate
    lf = tether.full_length
    return np.array([theta, theta_rate / w, phi, phi_rate / w, length / lf, length_rate / (lf * w)], dtype=float)


class MissionFunctionLaw:
    """The saturated mission-function law in SI units.

    Args:
        tether: system parameters (orbit rate, masses, limits).
        gains: :class:`MissionGains` (e.g. ``gains_for("deployment")``).
        current_enabled: command a current (else 0 A).
        tension_enabled: command a tension; default ``gains.tension_control`` (``k4 > 0``). With
            ``k4 = 0`` tension control is impossible (``ValueError``).
        current_limit, tension_limit: saturations [A], [N]; default the tether's limits.

    ``law.command(theta, theta_rate, phi, phi_rate, length, length_rate, field)`` returns
    ``(current [A], tension [N] or None)``; ``law(measurements)`` returns a
    :class:`tether_env.Controls` (attachment fixed).
    """

    def __init__(self, tether: TetherParams, gains: MissionGains, current_enabled: bool = True,
                 tension_enabled: bool | None = None, current_limit: float | None = None,
                 tension_limit: float | None = None):
        self.tether = tether
        self.gains = gains
        self.current_enabled = bool(current_enabled)
        if tension_enabled is None:
            tension_enabled = gains.tension_control
        if tension_enabled and not gains.tension_control:
            raise ValueError("tension control needs k4 > 0 (with k4 = 0 the reel is locked)")
        self.tension_enabled = bool(tension_enabled)
        self.current_limit = tether.current_limit if current_limit is None else float(current_limit)
        self.tension_limit = tether.tension_limit if tension_limit is None else float(tension_limit)
        self.last_unsaturated = (None, 0.0)

    def command_nd(self, state, field):
        """``(current [A], u or None)`` after saturation, from the nondimensional state."""
        u, cur = control_law_nd(state, field, self.gains, self.tether)
        self.last_unsaturated = (u, cur)
        current = float(np.clip(cur, -self.current_limit, self.current_limit)) if self.current_enabled else 0.0
        if not self.tension_enabled:
            return current, None
        scale = tension_scale(float(state[4]), self.tether)
        u = min(max(u, 0.0), self.tension_limit / scale)
        return current, u

    def command(self, theta, theta_rate, phi, phi_rate, length, length_rate, field):
        """``(current [A], tension [N] or None)`` from SI sensor values."""
        state = nondimensional_state(theta, theta_rate, phi, phi_rate, length, length_rate, self.tether)
        if not self.tension_enabled:
            state[5] = 0.0  # reel locked: lam' = 0 exactly
        current, u = self.command_nd(state, field)
        if u is None:
            return current, None
        return current, u * tension_scale(float(state[4]), self.tether)

    def __call__(self, m) -> Controls:
        current, tension = self.command(m.theta, m.theta_rate, m.phi, m.phi_rate, m.length, m.length_rate, m.field)
        return Controls(current=current, tension=tension)
