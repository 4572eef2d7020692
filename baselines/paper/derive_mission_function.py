"""Symbolic derivation of the mission-function law (development check; rerun with
``python -m baselines.paper.derive_mission_function``).

Differentiates the mission function of Eq. 24 along the rigid model *as implemented* in
``tether_env/sim/rigid.py`` (Eqs. 1-3, masses of Eqs. 4-5, generalized forces Eq. 12 and the
sign-corrected Eq. 13) and checks that

1. ``M'`` is affine in the two controls, ``M' = lam' (A - k4 u) + I C`` (no other dependence
   on ``u`` or ``I``),
2. ``A`` equals the corrected bracket of Eq. 25 used by :mod:`baselines.mission_function`
   (the printed one differs by ``2 (k2/lam + lam) P``; physics notes, errata for Eqs. 25-26),
3. ``C = varphi / (2 (m2 + m_t/3) w^2)`` with ``varphi`` of Eq. 29,
4. with ``u`` and ``I`` of :func:`baselines.mission_function.control_law_nd` substituted, the
   closed loop gives exactly ``M' = -k3 lam'^2 - k5 varphi^2`` (Eq. 28).

Prints the closed-form bracket and exits non-zero if any check fails.
"""
from __future__ import annotations

import sys

import sympy as sp


def derive():
    th, thd, ph, phd, lam, lamd = sp.symbols("theta theta_d phi phi_d lambda lambda_d", real=True)
    lam_c, k1, k2, k3, k4, k5 = sp.symbols("lambda_c k1 k2 k3 k4 k5", real=True)
    u, cur = sp.symbols("u I", real=True)
    bx, by, bz = sp.symbols("B_x B_y B_z", real=True)
    m2, rho, lf, w = sp.symbols("m2 rho L_f omega", positive=True)

    # Eqs. 4-5 (tether_env.core.rigid.mass_parameters)
    mt = rho * lam * lf
    g1 = (m2 + mt / 2) / (m2 + mt / 3)
    g2 = mt / (2 * (m2 + mt))
    g3 = (m2 + mt / 2) / (m2 + mt)
    length = lam * lf
    # Eq. 12 and corrected Eq. 13 as in rigid.generalized_forces
    half = cur * length**2 / 2
    q_th = half * sp.cos(ph) * (sp.sin(ph) * (bx * sp.cos(th) + by * sp.sin(th)) - bz * sp.cos(ph))
    q_ph = half * (by * sp.cos(th) - bx * sp.sin(th))
    inertia_w2 = (m2 + mt / 3) * length**2 * w**2
    bracket = phd**2 + (thd + 1) ** 2 * sp.cos(ph) ** 2 + 3 * sp.cos(th) ** 2 * sp.cos(ph) ** 2 - 1
    # Eqs. 1-3 as in rigid.rigid_rhs
    thdd = 2 * (thd + 1) * (phd * sp.tan(ph) - g1 * lamd / lam) - 3 * sp.sin(th) * sp.cos(th) \
        + q_th / (inertia_w2 * sp.cos(ph) ** 2)
    phdd = -2 * g1 * (lamd / lam) * phd - ((thd + 1) ** 2 + 3 * sp.cos(th) ** 2) * sp.sin(ph) * sp.cos(ph) \
        + q_ph / inertia_w2
    lamdd = -g2 * lamd**2 / lam + g3 * lam * bracket - u

    # Eq. 24
    big_h = phd**2 + 4 * sp.sin(ph) ** 2 + (thd**2 + 3 * sp.sin(th) ** 2) * sp.cos(ph) ** 2
    mission = k1 * (lam - lam_c) ** 2 / 2 + (k2 + lam**2) * big_h / 2 + k4 * lamd**2 / 2
    state = [th, thd, ph, phd, lam, lamd]
    rates = [thd, thdd, phd, phdd, lamd, lamdd]
    m_dot = sum(sp.diff(mission, x) * dx for x, dx in zip(state, rates))

    # 1. affine in (u, I), and no cross dependence
    ok = True
    msgs = []
    if sp.simplify(sp.diff(m_dot, u, 2)) != 0 or sp.simplify(sp.diff(m_dot, cur, 2)) != 0 \
            or sp.simplify(sp.diff(m_dot, u, cur)) != 0:
        ok = False
        msgs.append("M' is not affine in (u, I)")
    coef_u = sp.simplify(sp.diff(m_dot, u))
    if sp.simplify(coef_u + k4 * lamd) != 0:
        ok = False
        msgs.append(f"dM'/du = {coef_u}, expected -k4 lam'")
    coef_i = sp.diff(m_dot, cur)
    rest = sp.expand(m_dot - coef_u * u - coef_i * cur)

    # 2. the corrected bracket of Eq. 25
    p_term = phd**2 + (thd**2 + thd) * sp.cos(ph) ** 2
    a_expected = (k1 * (lam - lam_c) - lam * (1 - k4 * g3) * bracket + 3 * lam - k4 * g2 * lamd**2 / lam
                  - 2 * (k2 / lam) * g1 * p_term - 2 * lam * (g1 - 1) * p_term)
    a_printed = (k1 * (lam - lam_c) - lam * (1 - k4 * g3) * bracket + 3 * lam - k4 * g2 * lamd**2 / lam
                 - 2 * (k2 / lam) * (g1 + 1) * p_term - 2 * lam * g1 * p_term)
    diff_a = sp.simplify(sp.expand_trig(rest - lamd * a_expected))
    if diff_a != 0:
        ok = False
        msgs.append(f"lambda' bracket differs from the corrected Eq. 25 by {diff_a}")
    printed_gap = sp.simplify(sp.expand_trig(lamd * (a_expected - a_printed)))
    printed_gap_expected = 2 * (k2 / lam + lam) * p_term * lamd
    if sp.simplify(printed_gap - printed_gap_expected) != 0:
        ok = False
        msgs.append(f"gap to the printed Eq. 25: {printed_gap}")

    # 3. current coefficient
    e1 = bx * sp.cos(th) + by * sp.sin(th)
    e2 = bz * sp.cos(ph) ** 2
    e3 = by * sp.cos(th) - bx * sp.sin(th)
    varphi = (k2 + lam**2) * (thd * (e1 * sp.sin(ph) * sp.cos(ph) - e2) + phd * e3)
    c_expected = varphi / (2 * (m2 + mt / 3) * w**2)
    if sp.simplify(coef_i - c_expected) != 0:
        ok = False
        msgs.append(f"dM'/dI = {sp.simplify(coef_i)}, expected {c_expected}")

    # 4. closed loop with the law implemented in baselines.mission_function
    u_law = (a_expected + k3 * lamd) / k4
    i_law = -2 * k5 * (m2 + mt / 3) * w**2 * varphi
    closed = sp.simplify(sp.expand_trig(m_dot.subs({u: u_law, cur: i_law}) - (-k3 * lamd**2 - k5 * varphi**2)))
    if closed != 0:
        ok = False
        msgs.append(f"closed loop residual {closed}")
    return ok, msgs, a_expected


def main() -> int:
    ok, msgs, a = derive()
    print("M' = lam' (A - k4 u) + I varphi / (2 (m2 + m_t/3) w^2), with")
    print("A =", a)
    if ok:
        print("all checks passed: closed loop M' = -k3 lam'^2 - k5 varphi^2 (Eq. 28)")
        return 0
    for m in msgs:
        print("FAILED:", m)
    return 1


if __name__ == "__main__":
    sys.exit(main())
