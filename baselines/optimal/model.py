"""The rigid-rod model in CasADi symbols: Eqs. 1-3, the field at the mother satellite, one RK4 segment.

Written again from the paper (the numba kernels of :mod:`tether_env.core.rigid` are not called):
the mass parameters of Eqs. 4-5, the generalized forces of Eq. 12 and of Eq. 13 with the corrected
sign ``Q_phi = +(I l^2/2)(B_y cos theta - B_x sin theta)``, uniform current ``I* = I`` (Eq. 14);
the field of Eqs. 21-23 or the tilted dipole with Earth rotation (physics notes, section 3).
"""
from __future__ import annotations

import math

import numpy as np

from tether_env.sim.params import InitialConditions, TetherParams

N_STATE = 6  # [theta, theta', phi, phi', lambda, lambda']
DEFAULT_SUBSTEP_RAD = 0.01  # largest RK4 step inside a segment [rad of w t] (8.5 s for Table 1)


def import_casadi():
    """The ``casadi`` module (an ``ImportError`` naming the extra to install when it is missing)."""
    try:
        import casadi  # optional: the 'optimal' extra
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise ImportError("baselines.optimal needs CasADi: pip install 'casadi>=3.6' (extra 'optimal')") from exc
    return casadi


def field_expr(ca, tau, tether: TetherParams):
    """Field at the mother satellite ``(B_x, B_y, B_z)`` [T] at ``tau = w t`` (CasADi expressions).

    ``"nontilted"``: Eqs. 21-23 with ``f = u0 + tau``. ``"tilted"``: the physics notes, section 3,
    with ``u = u0 + tau`` and the pole's right ascension ``a_m = a_m0 + (w_E / w) tau``.
    """
    b0 = tether.field_scale
    inc = math.radians(tether.inclination_deg)
    u = math.radians(tether.initial_latitude_argument_deg) + tau
    if tether.dipole == "nontilted":
        return -2.0 * b0 * ca.sin(u) * math.sin(inc), b0 * ca.cos(u) * math.sin(inc), b0 * math.cos(inc) + 0.0 * tau
    b = math.radians(tether.dipole_tilt_deg)
    da = (math.radians(tether.dipole_right_ascension_deg) + tether.earth_rotation_rate / tether.orbit_rate * tau
          - math.radians(tether.node_deg))
    p = math.sin(b) * ca.cos(da)
    q = math.cos(b) * math.sin(inc) + math.sin(b) * math.cos(inc) * ca.sin(da)
    return (-2.0 * b0 * (p * ca.cos(u) + q * ca.sin(u)), b0 * (-p * ca.sin(u) + q * ca.cos(u)),
            b0 * (math.cos(b) * math.cos(inc) - math.sin(b) * math.sin(inc) * ca.sin(da)))


def rigid_rhs_expr(ca, x, current, tension, tau, tether: TetherParams, locked: bool):
    """``d x / d tau`` of Eqs. 1-3 (CasADi), ``x = [theta, theta', phi, phi', lambda, lambda']``.

    ``current`` [A], ``tension`` [N] (ignored when ``locked``: then ``lambda'' = 0``). The
    generalized forces divided by ``(m2 + m_t/3) l^2 w^2`` (Eqs. 1-2), with ``l = lambda L_f``:

        Q_theta / (..) = I/2 cos phi [sin phi (B_x cos theta + B_y sin theta) - B_z cos phi] / ((m2 + m_t/3) w^2)
        Q_phi   / (..) = +I/2 (B_y cos theta - B_x sin theta) / ((m2 + m_t/3) w^2)        (Eq. 13 corrected)

    ``u = T / ((m2 + m_t) L_f w^2)`` in Eq. 3; ``m_t = rho lambda L_f`` (Eq. 5); Gammas of Eq. 4.
    """
    th, thd, ph, phd, lam, lamd = (x[k] for k in range(N_STATE))
    m2 = tether.subsatellite_mass
    lf = tether.full_length
    w2 = tether.orbit_rate ** 2
    mt = tether.linear_density * lf * lam
    g1 = (m2 + mt / 2.0) / (m2 + mt / 3.0)
    g2 = mt / (2.0 * (m2 + mt))
    g3 = (m2 + mt / 2.0) / (m2 + mt)
    bx, by, bz = field_expr(ca, tau, tether)
    st, ct, sp, cp = ca.sin(th), ca.cos(th), ca.sin(ph), ca.cos(ph)
    scale = 0.5 * current / ((m2 + mt / 3.0) * w2)  # (I l^2 / 2) / ((m2 + m_t/3) l^2 w^2)
    q_th = scale * cp * (sp * (bx * ct + by * st) - bz * cp)
    q_ph = scale * (by * ct - bx * st)
    ratio = lamd / lam
    thdd = 2.0 * (thd + 1.0) * (phd * sp / cp - g1 * ratio) - 3.0 * st * ct + q_th / (cp * cp)  # Eq. 1
    phdd = -2.0 * g1 * ratio * phd - ((thd + 1.0) ** 2 + 3.0 * ct * ct) * sp * cp + q_ph  # Eq. 2
    if locked:
        lamdd = 0.0 * lam
    else:
        u = tension / ((m2 + mt) * lf * w2)
        bracket = phd * phd + (thd + 1.0) ** 2 * cp * cp + 3.0 * ct * ct * cp * cp - 1.0
        lamdd = -g2 * lamd * lamd / lam + g3 * lam * bracket - u  # Eq. 3
    return ca.vertcat(thd, thdd, phd, phdd, lamd, lamdd)


def segment_function(tether: TetherParams, locked: bool, substeps: int, impulse: bool = False):
    """CasADi ``F(x0, u, tau0, h) -> (x1, J_theta, J_phi[, impulse_y])`` over one segment of ``h`` rad.

    ``u = [I]`` (locked reel) or ``[I, T]`` [A, N], held constant; ``substeps`` RK4 steps of
    ``h / substeps``; the field is evaluated at each stage time. ``J_theta``, ``J_phi`` are the
    segment's ``1/2 int theta^2 d tau`` and ``1/2 int phi^2 d tau`` (RK4 quadratures). With
    ``impulse``, also ``impulse_y = int F_y dt`` [N s], the along-track component of the Lorentz
    resultant ``F = I l (t x B)`` on the rod (``t = (cos theta cos phi, sin theta cos phi, sin phi)``,
    ``l = lambda L_f``) over the segment, by the same quadrature; ``-impulse_y`` is the drag impulse.
    """
    ca = import_casadi()
    nu = 1 if locked else 2
    x0 = ca.SX.sym("x0", N_STATE)
    u = ca.SX.sym("u", nu)
    tau0 = ca.SX.sym("tau0")
    h = ca.SX.sym("h")
    current = u[0]
    tension = 0.0 if locked else u[1]
    lf_over_w = tether.full_length / tether.orbit_rate

    def f(xa, tau):
        x = xa[:N_STATE]
        dx = rigid_rhs_expr(ca, x, current, tension, tau, tether, locked)
        if not impulse:
            return ca.vertcat(dx, 0.5 * x[0] ** 2, 0.5 * x[2] ** 2)
        bx, _, bz = field_expr(ca, tau, tether)
        fy = current * x[4] * (ca.sin(x[2]) * bx - ca.cos(x[0]) * ca.cos(x[2]) * bz)  # per L_f; dt = d tau / w
        return ca.vertcat(dx, 0.5 * x[0] ** 2, 0.5 * x[2] ** 2, lf_over_w * fy)

    nq = 3 if impulse else 2
    xa = ca.vertcat(x0, ca.DM.zeros(nq))
    dt = h / substeps
    for k in range(substeps):
        t = tau0 + k * dt
        k1 = f(xa, t)
        k2 = f(xa + 0.5 * dt * k1, t + 0.5 * dt)
        k3 = f(xa + 0.5 * dt * k2, t + 0.5 * dt)
        k4 = f(xa + dt * k3, t + dt)
        xa = xa + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    outs = [xa[:N_STATE], xa[N_STATE], xa[N_STATE + 1]]
    names = ["x1", "J_theta", "J_phi"]
    if impulse:
        outs.append(xa[N_STATE + 2])
        names.append("impulse_y")
    return ca.Function("segment", [x0, u, tau0, h], outs, ["x0", "u", "tau0", "h"], names)


def segment_times(horizon_s: float, segment_s: float) -> np.ndarray:
    """Segment boundaries [s]: ``0, segment_s, 2 segment_s, ..., horizon_s`` (the last one shorter)."""
    n_full = int(math.floor(horizon_s / segment_s + 1e-9))
    times = [k * segment_s for k in range(n_full + 1)]
    if horizon_s - times[-1] > 1e-6 * segment_s:
        times.append(horizon_s)
    else:
        times[-1] = horizon_s
    return np.asarray(times, dtype=float)


def initial_state_array(initial: InitialConditions) -> np.ndarray:
    """``[theta, theta', phi, phi', lambda, lambda']`` of an initial state (Table 1 notation, the node order)."""
    return np.array([initial.theta, initial.theta_rate, initial.phi, initial.phi_rate, initial.length_ratio,
                     initial.length_ratio_rate], dtype=float)
