r"""Energy-consistent implicit integrator of the continuum model (the default; :mod:`.explicit` is the other).

Scheme (one step ``t0 -> t1 = t0 + dt``; nodes ``1..n`` free, node 0 the prescribed attachment)
------------------------------------------------------------------------------------------------
Implicit midpoint for positions and velocities, ``x1 - x0 = dt (v0 + v1)/2``, with the unknowns
``x1`` (3n numbers) and ``v1 = 2 (x1 - x0)/dt - v0``::

    m_i (v1 - v0)/dt = F_el,i + m_i w^2 (3 xm, 0, -zm) + 2 m_i w (vm_y, -vm_x, 0)
                       + F_L,i(xm) + F_flux,i                         (xm, vm: midpoint values)

* Elastic force: the Gonzalez discrete gradient of each element energy
  ``V(l, h) = EA (l - h)_+^2 / (2 h)``: element ``j`` pulls with ``G_j = S_j (d0 + d1)/(l0 + l1)``,
  ``S_j = (V(l1) - V(l0))/(l1 - l0)``, written in closed form per slack/taut case (no division by
  a small ``l1 - l0``, no fallback needed), so that ``G_j . (d1 - d0) = V(l1) - V(l0)`` exactly.
  ``V`` is C1 in ``l``, so ``S`` is continuous across slack/taut switches.
* Gravity gradient at the midpoint (quadratic potential: the midpoint force is its exact discrete
  gradient), Coriolis at ``vm = (x1 - x0)/dt`` (no work), Lorentz force ``I d_mid x B(t_mid)``
  (element 1 wholly on node 1, the others half to each end), its work ``F_L . (x1 - x0)``.
* Attachment: node 0 moves linearly from ``s0(t0)`` to ``s0(t1)`` (offset-limit logic of
  :func:`.continuum.move_attachment`), its work ``-G_1 . (s0(t1) - s0(t0))``.
* Reel (tension servo, inside the implicit solve): element 1's natural length at ``t1`` is
  ``h1(t1) = |d_1(t1)| / (1 + T_c/EA)`` (the end-of-step tension is the command), limited to
  ``+-v_max dt`` of travel, the full length and ``h**/4`` (as :func:`.continuum.reel_servo`), and varies
  linearly over the step. Element 1 then uses the Gonzalez discrete gradient of ``V`` in the two
  variables ``z = (l, h)``: ``Q = grad V(z_mid) + [dV - grad V(z_mid).dz] dz/|dz|^2``, so
  ``Q_l dl + Q_h dh = dV`` exactly; it is exact along constant-strain paths (what the servo
  produces) and reduces to the closed-form difference quotient when ``dh = 0``. (A symmetric
  average of the two one-variable quotients was tried first: it evaluates the energy at the
  fictitious states ``(l0, h1)``, ``(l1, h0)``, which for a reel travel of metres per step are
  tens of N of spurious tension and let Newton converge to a spurious root.) ``Q_l`` is the
  tension on node 1, ``Q_h dh`` the reel's elastic work. Node 1 carries the step-mean mass
  ``(m1(h1_0) + m1(h1_1))/2`` and the momentum-flux force ``-(rho/2) r^2 e_mid`` with
  ``r = dh/dt``; the kinetic and potential energy carried by the mass change,
  ``dm ((|v0|^2+|v1|^2)/4 + (u0+u1)/2)``, and the flux work ``F_flux . dx_1`` are reel work.
  So ``J(t1) - J(t0)`` equals the booked works up to the Newton tolerance, in every regime.
* Kelvin-Voigt damping (optional): ``S_d = eta (l1/h1 - l0/h0)/dt`` (the step's strain rate;
  ``(l1 - l0)/(dt h)`` for an element of fixed natural length) added to ``S`` while taut, the total
  kept ``>= 0``; its work ``-S_d (l1 - l0)`` is booked as damping work.

Newton on ``x1`` with the 3x3-block-tridiagonal Jacobian (block Thomas, O(n)); the mass-change
and flux terms of node 1 are left out of the Jacobian (relative size ~1e-3; they only make the
convergence linear at that rate while the reel runs). Safeguards: Armijo backtracking on the
mass-weighted residual norm, and, if Newton still fails (``max_iter`` or non-finite), the step
is redone as two half steps (down to ``dt/64``), the attachment moving linearly throughout.
With the reel locked, the first Newton step from the predictor is taken whole (only a non-finite
residual is backtracked): when the attachment moves at every step (the wave-absorbing law at 1 s
decisions), that step raises the residual of the element-scale waves it excites in most steps,
and halving it cost a pass without saving an iteration (10,000 random-current steps: 5.82
iterations and 0.63 backtracks a step with the halving, 5.73 and none without; no solve failed
either way). With the reel running the check stays on the first step too, which keeps
reel-running results bit-identical; what taking that step whole would do there could not be
told from round-off: the swing law's retrieval on a tuning seed at 1 s reaches the target at
18.3 rad with the check, at 20.0 rad (too late) without it, and at 16.6 rad with the check and a
100 times tighter Newton tolerance (16.7 rad converged, at 1/16 s).
Stopping rule: ``|dx|_inf <= tol`` or, from the second iteration, the contraction estimate
``theta/(1-theta) |dx| <= tol`` with ``theta = |dx_k|/|dx_{k-1}|`` (Hairer-Wanner).

Reel events (:func:`.reel_events.next_reel_event`): where the deployer element's natural length stops being smooth
within a step (the servo reaching the commanded tension after running at its speed limit, an element
insertion or removal at ``h*`` / ``h**``, the reel reaching the full length or its floor), the step is
ended at the event and continued after it, so that no event is taken up to a step late (that made the
deployed length first order in ``dt``: 7 m after a 2,000 s deployment at 1 s, 0.13 m with the events
located; docs/physics/accuracy.md). The tumbling/non-finite checks and the failure restore are those of
the explicit integrator, after each step. The force element 1 exerted over the last step (its
discrete-gradient tension) is kept in ``aux[AUX_TENSION_MEAN]``: the deployer's tension sensor
reads this step mean (:func:`.sensors.measure`), the load that the momentum balance of the step
uses. With 1 s steps the end-of-step strain of a slack/taut switching element aliases the axial
waves the step does not resolve; the step mean does not.

The element energy, its difference quotients and the deployer element's discrete gradient are
in :mod:`.gradients`.

Newton tolerance and iteration limit come from ``kp.newton_tolerance`` and
``kp.newton_max_iterations`` (``params.NumericsParams``); ``work.solver`` accumulates statistics
(layout ``SV_*``) from the simulator's last reset.
"""
from __future__ import annotations

import math
import warnings

from numba import njit

from .continuum import (
    backup_state, manage_elements, move_attachment, node_masses, restore_state, step_status,
)
from .field import field_at_time
from .reel_events import JUMP_FRACTION, MIN_SEGMENT_S, MAX_SEGMENTS, next_reel_event
from . import gradients
from .gradients import dq_length, element_scalar, interior_scalar, reel_discrete_gradient
from .state import (
    AUX_IMPULSE_X, AUX_IMPULSE_Y, AUX_IMPULSE_Z, AUX_REEL_RATE, AUX_TENSION_MEAN, AUX_TENSION_VALID, AUX_TIME, AUX_W_ATTACH, AUX_W_DAMPING,
    AUX_W_LORENTZ, AUX_W_REEL, K_D0, K_DX, K_L0, K_W, K_X1, K_Y, SV_BACKTRACKS, SV_FAILS, SV_HALVINGS,
    SV_ITERS, SV_LIMIT, SV_MAX_SEEN, SV_STEPS,
)
from .status import STATUS_NEWTON, STATUS_NONFINITE, STATUS_OK, STATUS_WORK

MAX_HALVINGS = 6  # a failed step is redone in halves, down to dt / 2**MAX_HALVINGS

_MOVED = ("servo_length", "REEL_DG_FLOOR")  # now in .gradients


def __getattr__(name):
    if name in _MOVED:
        warnings.warn(f"tether_env.core.implicit.{name} is now tether_env.core.gradients.{name}", DeprecationWarning,
                      stacklevel=2)
        return getattr(gradients, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


# ---------------------------------------------------------------------------------------------
# Newton pieces
# ---------------------------------------------------------------------------------------------
@njit(cache=True)
def _gk(ax, ay, az, l0, dx, dy, dz, l1, s, ds):
    """Element force ``G = s (d0 + d1)/(l0 + l1)`` and ``K = dG/dd1`` (``ds = ds/dl1``)."""
    inv_sum = 1.0 / (l0 + l1)
    ex = (ax + dx) * inv_sum
    ey = (ay + dy) * inv_sum
    ez = (az + dz) * inv_sum
    beta = s * inv_sum
    gam = (ds - beta) / l1 if l1 > 0.0 else 0.0
    gx = gam * ex
    gy = gam * ey
    gz = gam * ez
    return (s * ex, s * ey, s * ez,
            beta + gx * dx, gx * dy, gx * dz,
            gy * dx, beta + gy * dy, gy * dz,
            gz * dx, gz * dy, beta + gz * dz)


# Unlike the kernels around it, this one takes the arrays themselves: it runs once per Newton
# iteration, and passing the two containers (14 arrays, each reference-counted per call) made the
# implicit orbit 3.5 % slower (measured).
@njit(cache=True)
def _newton_pass(pos, vel, natural, n, dt, current, bx, by, bz, tension_cmd, deployed_others, m10, kp, mass, wk):
    """Residual, Jacobian and forward block-Thomas sweep at the iterate ``x1`` in one pass.

    Element ``i+1`` is evaluated while node ``i`` is assembled; the factors ``W_i, y_i`` of
    ``J dx = -R`` go to ``wk`` (``work.newton``); ``mass`` holds the node masses at the step's
    start. Returns ``(sum |R_i|^2/m_i, h1_end)``.
    """
    w = kp.omega
    w2 = w * w
    ea = kp.ea
    eta = kp.axial_damping
    inv_dt = 1.0 / dt
    c4 = 0.25 * current
    q01 = c4 * bz  # C/4 with C = I [[0, Bz, -By], [-Bz, 0, Bx], [By, -Bx, 0]]
    q02 = -c4 * by
    q12 = c4 * bx
    # ---- element 1 ----
    dx = wk[1, K_X1] - wk[0, K_X1]
    dy = wk[1, K_X1 + 1] - wk[0, K_X1 + 1]
    dz = wk[1, K_X1 + 2] - wk[0, K_X1 + 2]
    l1 = math.sqrt(dx * dx + dy * dy + dz * dz)
    ax = wk[1, K_D0]
    ay = wk[1, K_D0 + 1]
    az = wk[1, K_D0 + 2]
    l0 = wk[1, K_L0]
    s, ds, h1e, _qh = element_scalar(1, l0, l1, natural[1], dt, tension_cmd, deployed_others, kp)
    gcx, gcy, gcz, kc00, kc01, kc02, kc10, kc11, kc12, kc20, kc21, kc22 = _gk(ax, ay, az, l0, dx, dy, dz, l1, s, ds)
    mx = 0.5 * (ax + dx)
    my = 0.5 * (ay + dy)
    mz = 0.5 * (az + dz)
    # node-1 load carried from element 1: whole Lorentz force plus the momentum flux
    lcx = current * (my * bz - mz * by)
    lcy = current * (mz * bx - mx * bz)
    lcz = current * (mx * by - my * bx)
    r = (h1e - natural[1]) * inv_dt
    if r != 0.0:
        dm = math.sqrt(mx * mx + my * my + mz * mz)
        if dm > 0.0:
            g = -0.5 * kp.rho * r * r / dm
            lcx += g * mx
            lcy += g * my
            lcz += g * mz
    m1_mid = m10 + 0.5 * kp.rho * (h1e - natural[1])
    phi = 0.0
    wp00 = wp01 = wp02 = wp10 = wp11 = wp12 = wp20 = wp21 = wp22 = 0.0
    yp0 = yp1 = yp2 = 0.0
    for i in range(1, n + 1):
        # ---- element i+1 (between nodes i and i+1) ----
        if i < n:
            dx = wk[i + 1, K_X1] - wk[i, K_X1]
            dy = wk[i + 1, K_X1 + 1] - wk[i, K_X1 + 1]
            dz = wk[i + 1, K_X1 + 2] - wk[i, K_X1 + 2]
            l1 = math.sqrt(dx * dx + dy * dy + dz * dz)
            ax = wk[i + 1, K_D0]
            ay = wk[i + 1, K_D0 + 1]
            az = wk[i + 1, K_D0 + 2]
            l0 = wk[i + 1, K_L0]
            s, ds = interior_scalar(l0, l1, natural[i + 1], dt, ea, eta)
            gnx, gny, gnz, kn00, kn01, kn02, kn10, kn11, kn12, kn20, kn21, kn22 = _gk(ax, ay, az, l0, dx, dy, dz,
                                                                                      l1, s, ds)
            mx = 0.25 * (ax + dx)  # half of the midpoint element vector: each end gets half the load
            my = 0.25 * (ay + dy)
            mz = 0.25 * (az + dz)
            lnx = current * (my * bz - mz * by)
            lny = current * (mz * bx - mx * bz)
            lnz = current * (mx * by - my * bx)
        else:
            gnx = gny = gnz = 0.0
            kn00 = kn01 = kn02 = kn10 = kn11 = kn12 = kn20 = kn21 = kn22 = 0.0
            lnx = lny = lnz = 0.0
        # ---- node i ----
        m = m1_mid if i == 1 else mass[i]
        x0 = pos[i, 0]
        y0 = pos[i, 1]
        z0 = pos[i, 2]
        xa = wk[i, K_X1]
        ya = wk[i, K_X1 + 1]
        za = wk[i, K_X1 + 2]
        f0 = gnx - gcx + lcx + lnx + m * (1.5 * w2 * (x0 + xa) + 2.0 * w * (ya - y0) * inv_dt)
        f1 = gny - gcy + lcy + lny - m * 2.0 * w * (xa - x0) * inv_dt
        f2 = gnz - gcz + lcz + lnz - m * 0.5 * w2 * (z0 + za)
        a = 2.0 * m * inv_dt * inv_dt
        r0 = a * (xa - x0 - dt * vel[i, 0]) - f0
        r1 = a * (ya - y0 - dt * vel[i, 1]) - f1
        r2 = a * (za - z0 - dt * vel[i, 2]) - f2
        phi += (r0 * r0 + r1 * r1 + r2 * r2) / m
        cc = 2.0 * m * w * inv_dt
        b00 = kc00 + kn00 + a - 1.5 * m * w2
        b01 = kc01 + kn01 - cc
        b02 = kc02 + kn02
        b10 = kc10 + kn10 + cc
        b11 = kc11 + kn11 + a
        b12 = kc12 + kn12
        b20 = kc20 + kn20
        b21 = kc21 + kn21
        b22 = kc22 + kn22 + a + 0.5 * m * w2
        # Lorentz diagonal: node 1: -C/2 (n == 1) or -C/4; node n >= 2: -C/4; interior: 0
        if i == 1 or i == n:
            ld = -2.0 if n == 1 else -1.0
            b01 += ld * q01
            b10 -= ld * q01
            b02 += ld * q02
            b20 -= ld * q02
            b12 += ld * q12
            b21 -= ld * q12
        rr0 = -r0
        rr1 = -r1
        rr2 = -r2
        if i > 1:
            # A_i = -K_i + C/4
            a00 = -kc00
            a01 = -kc01 + q01
            a02 = -kc02 + q02
            a10 = -kc10 - q01
            a11 = -kc11
            a12 = -kc12 + q12
            a20 = -kc20 - q02
            a21 = -kc21 - q12
            a22 = -kc22
            b00 -= a00 * wp00 + a01 * wp10 + a02 * wp20
            b01 -= a00 * wp01 + a01 * wp11 + a02 * wp21
            b02 -= a00 * wp02 + a01 * wp12 + a02 * wp22
            b10 -= a10 * wp00 + a11 * wp10 + a12 * wp20
            b11 -= a10 * wp01 + a11 * wp11 + a12 * wp21
            b12 -= a10 * wp02 + a11 * wp12 + a12 * wp22
            b20 -= a20 * wp00 + a21 * wp10 + a22 * wp20
            b21 -= a20 * wp01 + a21 * wp11 + a22 * wp21
            b22 -= a20 * wp02 + a21 * wp12 + a22 * wp22
            rr0 -= a00 * yp0 + a01 * yp1 + a02 * yp2
            rr1 -= a10 * yp0 + a11 * yp1 + a12 * yp2
            rr2 -= a20 * yp0 + a21 * yp1 + a22 * yp2
        c00 = b11 * b22 - b12 * b21
        c01 = b02 * b21 - b01 * b22
        c02 = b01 * b12 - b02 * b11
        c10 = b12 * b20 - b10 * b22
        c11 = b00 * b22 - b02 * b20
        c12 = b02 * b10 - b00 * b12
        c20 = b10 * b21 - b11 * b20
        c21 = b01 * b20 - b00 * b21
        c22 = b00 * b11 - b01 * b10
        idet = 1.0 / (b00 * c00 + b01 * c10 + b02 * c20)
        c00 *= idet
        c01 *= idet
        c02 *= idet
        c10 *= idet
        c11 *= idet
        c12 *= idet
        c20 *= idet
        c21 *= idet
        c22 *= idet
        yp0 = c00 * rr0 + c01 * rr1 + c02 * rr2
        yp1 = c10 * rr0 + c11 * rr1 + c12 * rr2
        yp2 = c20 * rr0 + c21 * rr1 + c22 * rr2
        wk[i, K_Y] = yp0
        wk[i, K_Y + 1] = yp1
        wk[i, K_Y + 2] = yp2
        if i < n:
            # C_i = -K_{i+1} - C/4; W_i = B'^-1 C_i
            e00 = -kn00
            e01 = -kn01 - q01
            e02 = -kn02 - q02
            e10 = -kn10 + q01
            e11 = -kn11
            e12 = -kn12 - q12
            e20 = -kn20 + q02
            e21 = -kn21 + q12
            e22 = -kn22
            wp00 = c00 * e00 + c01 * e10 + c02 * e20
            wp01 = c00 * e01 + c01 * e11 + c02 * e21
            wp02 = c00 * e02 + c01 * e12 + c02 * e22
            wp10 = c10 * e00 + c11 * e10 + c12 * e20
            wp11 = c10 * e01 + c11 * e11 + c12 * e21
            wp12 = c10 * e02 + c11 * e12 + c12 * e22
            wp20 = c20 * e00 + c21 * e10 + c22 * e20
            wp21 = c20 * e01 + c21 * e11 + c22 * e21
            wp22 = c20 * e02 + c21 * e12 + c22 * e22
            wk[i, K_W] = wp00
            wk[i, K_W + 1] = wp01
            wk[i, K_W + 2] = wp02
            wk[i, K_W + 3] = wp10
            wk[i, K_W + 4] = wp11
            wk[i, K_W + 5] = wp12
            wk[i, K_W + 6] = wp20
            wk[i, K_W + 7] = wp21
            wk[i, K_W + 8] = wp22
        # shift element i+1 -> "current"
        gcx = gnx
        gcy = gny
        gcz = gnz
        kc00 = kn00
        kc01 = kn01
        kc02 = kn02
        kc10 = kn10
        kc11 = kn11
        kc12 = kn12
        kc20 = kn20
        kc21 = kn21
        kc22 = kn22
        lcx = lnx
        lcy = lny
        lcz = lnz
    return phi, h1e


@njit(cache=True)
def _back_substitute(n, wk):
    """``dx_n = y_n``, ``dx_i = y_i - W_i dx_{i+1}``; adds ``dx`` to ``x1``; returns ``max |dx|``."""
    d0 = wk[n, K_Y]
    d1 = wk[n, K_Y + 1]
    d2 = wk[n, K_Y + 2]
    big = max(abs(d0), abs(d1), abs(d2))
    wk[n, K_DX] = d0
    wk[n, K_DX + 1] = d1
    wk[n, K_DX + 2] = d2
    for i in range(n - 1, 0, -1):
        e0 = wk[i, K_Y] - (wk[i, K_W] * d0 + wk[i, K_W + 1] * d1 + wk[i, K_W + 2] * d2)
        e1 = wk[i, K_Y + 1] - (wk[i, K_W + 3] * d0 + wk[i, K_W + 4] * d1 + wk[i, K_W + 5] * d2)
        e2 = wk[i, K_Y + 2] - (wk[i, K_W + 6] * d0 + wk[i, K_W + 7] * d1 + wk[i, K_W + 8] * d2)
        wk[i, K_DX] = e0
        wk[i, K_DX + 1] = e1
        wk[i, K_DX + 2] = e2
        big = max(big, abs(e0), abs(e1), abs(e2))
        d0 = e0
        d1 = e1
        d2 = e2
    for i in range(1, n + 1):
        wk[i, K_X1] += wk[i, K_DX]
        wk[i, K_X1 + 1] += wk[i, K_DX + 1]
        wk[i, K_X1 + 2] += wk[i, K_DX + 2]
    return big


@njit(cache=True)
def _step_back(n, wk, frac):
    """``x1 -= frac dx`` (backtracking along the last Newton direction)."""
    for i in range(1, n + 1):
        wk[i, K_X1] -= frac * wk[i, K_DX]
        wk[i, K_X1 + 1] -= frac * wk[i, K_DX + 1]
        wk[i, K_X1 + 2] -= frac * wk[i, K_DX + 2]


@njit(cache=True)
def implicit_step(state, work, kp, dt, t0, s1y, s1z, current, tension_cmd):
    """One implicit step of ``dt`` from ``state`` (see the module docstring); ``work`` is scratch
    (its ``solver`` statistics accumulate).

    ``state.pos[0]`` is the attachment point at ``t0``; it moves linearly to ``(pos[0, 0], s1y, s1z)``.
    On success the state (and ``pos[0]``, ``natural[1]``) is overwritten, the works are added to
    ``state.aux`` and ``(True, dh1/dt)`` is returned; on failure nothing changes and ``(False, 0)``.
    """
    pos, vel, natural, aux = state.pos, state.vel, state.natural, state.aux
    n = state.n_deployed[0]
    mass, wk, solver = work.mass, work.newton, work.solver
    tol = kp.newton_tolerance
    max_iter = kp.newton_max_iterations
    bx, by, bz = field_at_time(t0 + 0.5 * dt, kp)
    node_masses(natural, n, kp, mass)
    locked = tension_cmd < 0.0
    deployed_others = 0.0
    for j in range(2, n + 1):
        deployed_others += natural[j]
    h10 = natural[1]
    m10 = mass[1]
    # start geometry and predictor x1 = x0 + dt v0
    wk[0, K_X1] = pos[0, 0]
    wk[0, K_X1 + 1] = s1y
    wk[0, K_X1 + 2] = s1z
    for j in range(1, n + 1):
        ax = pos[j, 0] - pos[j - 1, 0]
        ay = pos[j, 1] - pos[j - 1, 1]
        az = pos[j, 2] - pos[j - 1, 2]
        wk[j, K_D0] = ax
        wk[j, K_D0 + 1] = ay
        wk[j, K_D0 + 2] = az
        wk[j, K_L0] = math.sqrt(ax * ax + ay * ay + az * az)
        wk[j, K_X1] = pos[j, 0] + dt * vel[j, 0]
        wk[j, K_X1 + 1] = pos[j, 1] + dt * vel[j, 1]
        wk[j, K_X1 + 2] = pos[j, 2] + dt * vel[j, 2]
    it = 0
    lam = 1.0
    phi_old = 0.0
    dprev = 0.0
    ok = False
    nback = 0
    while True:
        phi, h1e = _newton_pass(pos, vel, natural, n, dt, current, bx, by, bz, tension_cmd, deployed_others, m10, kp,
                                mass, wk)
        if it > 0 and lam > 1.0 / 64.0 and (not math.isfinite(phi) or ((it > 1 or not locked) and
                phi > (1.0 - 1e-4 * lam) * phi_old and lam * dprev > 1e-7)):
            # Armijo backtracking along the last Newton direction; with the reel locked the first
            # step from the predictor is taken whole (see the module docstring)
            _step_back(n, wk, 0.5 * lam)
            lam *= 0.5
            nback += 1
            continue
        if not math.isfinite(phi):
            break
        phi_old = phi
        dnorm = _back_substitute(n, wk)
        if not math.isfinite(dnorm):
            break
        lam = 1.0
        it += 1
        if dnorm <= tol:
            ok = True
            break
        if it >= 2 and dnorm < dprev:
            theta = dnorm / dprev
            if theta / (1.0 - theta) * dnorm <= tol:
                ok = True
                break
        dprev = dnorm
        if it >= max_iter:
            break
    solver[SV_ITERS] += it
    solver[SV_BACKTRACKS] += nback
    if it > solver[SV_MAX_SEEN]:
        solver[SV_MAX_SEEN] = it
    if not ok:
        solver[SV_FAILS] += 1
        return False, 0.0
    solver[SV_STEPS] += 1
    # ---- works at the converged x1 ----
    ea = kp.ea
    w_l = 0.0
    for j in range(1, n + 1):
        # Lorentz force of element j at the midpoint, I d_mid x B; element 1 all on node 1
        mx = 0.5 * (wk[j, K_D0] + wk[j, K_X1] - wk[j - 1, K_X1])
        my = 0.5 * (wk[j, K_D0 + 1] + wk[j, K_X1 + 1] - wk[j - 1, K_X1 + 1])
        mz = 0.5 * (wk[j, K_D0 + 2] + wk[j, K_X1 + 2] - wk[j - 1, K_X1 + 2])
        fx = current * (my * bz - mz * by)
        fy = current * (mz * bx - mx * bz)
        fz = current * (mx * by - my * bx)
        ux = wk[j, K_X1] - pos[j, 0]
        uy = wk[j, K_X1 + 1] - pos[j, 1]
        uz = wk[j, K_X1 + 2] - pos[j, 2]
        if j == 1:
            w_l += fx * ux + fy * uy + fz * uz
        else:
            ux += wk[j - 1, K_X1] - pos[j - 1, 0]
            uy += wk[j - 1, K_X1 + 1] - pos[j - 1, 1]
            uz += wk[j - 1, K_X1 + 2] - pos[j - 1, 2]
            w_l += 0.5 * (fx * ux + fy * uy + fz * uz)
    # element 1 at the solution: attachment work, reel work
    ax = wk[1, K_D0]
    ay = wk[1, K_D0 + 1]
    az = wk[1, K_D0 + 2]
    l0 = wk[1, K_L0]
    dx = wk[1, K_X1] - wk[0, K_X1]
    dy = wk[1, K_X1 + 1] - wk[0, K_X1 + 1]
    dz = wk[1, K_X1 + 2] - wk[0, K_X1 + 2]
    l1 = math.sqrt(dx * dx + dy * dy + dz * dz)
    s1, _ds, h1e, qh = element_scalar(1, l0, l1, h10, dt, tension_cmd, deployed_others, kp)
    sc = s1 / (l0 + l1)
    w_att = -sc * ((ay + dy) * (s1y - pos[0, 1]) + (az + dz) * (s1z - pos[0, 2]))
    w_reel = 0.0
    dh = h1e - h10
    if not locked:
        w_reel += qh * dh
        r = dh / dt
        mx = 0.5 * (ax + dx)
        my = 0.5 * (ay + dy)
        mz = 0.5 * (az + dz)
        dm = math.sqrt(mx * mx + my * my + mz * mz)
        if r != 0.0 and dm > 0.0:
            g = -0.5 * kp.rho * r * r / dm
            w_reel += g * (mx * (wk[1, K_X1] - pos[1, 0]) + my * (wk[1, K_X1 + 1] - pos[1, 1])
                           + mz * (wk[1, K_X1 + 2] - pos[1, 2]))
    w_damp = 0.0
    if kp.axial_damping > 0.0:
        for j in range(1, n + 1):
            dx = wk[j, K_X1] - wk[j - 1, K_X1]
            dy = wk[j, K_X1 + 1] - wk[j - 1, K_X1 + 1]
            dz = wk[j, K_X1 + 2] - wk[j - 1, K_X1 + 2]
            l1 = math.sqrt(dx * dx + dy * dy + dz * dz)
            l0 = wk[j, K_L0]
            h = natural[j]
            s, _ds, he, _qh = element_scalar(j, l0, l1, h, dt, tension_cmd, deployed_others, kp)
            if j == 1 and not locked:
                q, _a, _b = reel_discrete_gradient(l0, l1, h, he, 0.0, ea)
            else:
                q, _a, _b = dq_length(l0, l1, h, ea)
            w_damp -= (s - q) * (l1 - l0)
    # ---- commit ----
    x_00 = pos[0, 0]  # chord at the start of the step (for the impulse)
    y_00 = pos[0, 1]
    z_00 = pos[0, 2]
    x_n0 = pos[n, 0]
    y_n0 = pos[n, 1]
    z_n0 = pos[n, 2]
    w2 = kp.omega * kp.omega
    two_over = 2.0 / dt
    v0sq = vel[1, 0] ** 2 + vel[1, 1] ** 2 + vel[1, 2] ** 2
    u0 = -0.5 * w2 * (3.0 * pos[1, 0] ** 2 - pos[1, 2] ** 2)
    for j in range(1, n + 1):
        for c in range(3):
            x1 = wk[j, K_X1 + c]
            vel[j, c] = two_over * (x1 - pos[j, c]) - vel[j, c]
            pos[j, c] = x1
    pos[0, 1] = s1y
    pos[0, 2] = s1z
    if not locked:
        dmass = kp.rho * dh
        v1sq = vel[1, 0] ** 2 + vel[1, 1] ** 2 + vel[1, 2] ** 2
        u1 = -0.5 * w2 * (3.0 * pos[1, 0] ** 2 - pos[1, 2] ** 2)
        w_reel += dmass * (0.25 * (v0sq + v1sq) + 0.5 * (u0 + u1))
        natural[1] = h1e
    aux[AUX_TENSION_MEAN] = s1
    aux[AUX_TENSION_VALID] = 1.0
    # impulse of the Lorentz force: its resultant I (chord at mid-step) x B(t_mid) over the step
    cx = 0.5 * (pos[n, 0] - pos[0, 0] + x_n0 - x_00)
    cy = 0.5 * (pos[n, 1] - s1y + y_n0 - y_00)
    cz = 0.5 * (pos[n, 2] - s1z + z_n0 - z_00)
    aux[AUX_IMPULSE_X] += dt * current * (cy * bz - cz * by)
    aux[AUX_IMPULSE_Y] += dt * current * (cz * bx - cx * bz)
    aux[AUX_IMPULSE_Z] += dt * current * (cx * by - cy * bx)
    aux[AUX_W_LORENTZ] += w_l
    aux[AUX_W_ATTACH] += w_att
    aux[AUX_W_REEL] += w_reel
    aux[AUX_W_DAMPING] += w_damp
    return True, dh / dt


@njit(cache=True)
def _advance_span(state, work, kp, dt, t, a, b, oy, oz, ny, nz, current, tension_cmd):
    """The part ``[a, b]`` (fractions of the step ``dt`` from ``t``) as one implicit step, redone as
    halves on failure (down to 1/2**MAX_HALVINGS of the part); the attachment moves linearly from
    ``(oy, oz)`` at the step's start to ``(ny, nz)`` at its end. Returns ``(ok, reel travel [m],
    impulse of element 1's step-mean tension [N s])``."""
    solver = work.solver
    span_dt = (b - a) * dt
    ticks = 1 << MAX_HALVINGS
    done = 0
    level = 0
    moved = 0.0
    impulse = 0.0
    while done < ticks:
        span = ticks >> level
        h = span_dt * span / ticks
        f1 = a + (b - a) * (done + span) / ticks
        ok, rate = implicit_step(state, work, kp, h, t + a * dt + span_dt * done / ticks, oy + f1 * (ny - oy),
                                 oz + f1 * (nz - oz), current, tension_cmd)
        if ok:
            done += span
            moved += rate * h
            impulse += state.aux[AUX_TENSION_MEAN] * h
            if level > 0 and done % (span << 1) == 0:
                level -= 1  # back to the coarser sub-step once on its grid
        else:
            level += 1
            solver[SV_HALVINGS] += 1
            if level > MAX_HALVINGS:
                return False, moved, impulse
        if solver[SV_LIMIT] > 0.0 and solver[SV_ITERS] + solver[SV_BACKTRACKS] > solver[SV_LIMIT]:
            return False, moved, impulse  # the iterations the caller allows are used up
    return True, moved, impulse


@njit(cache=True)
def advance_implicit(state, work, kp, n_steps, dt, current, tension_cmd, att_vy, att_vz):
    """Advance the continuum model by ``n_steps`` implicit steps of ``dt`` under constant controls.

    Same arguments, state layout, ``aux`` accumulators, status codes, attachment limit logic,
    reel servo semantics, element insertion/removal and failure restore as
    :func:`.explicit.advance_explicit`. A step whose Newton solve fails is redone as two half
    steps (recursively, to ``dt/64``); if that fails too the status is ``STATUS_NEWTON`` and the
    state is restored to the one at the start of the call (finite: a failed solve commits nothing).
    With ``work.solver[SV_LIMIT] > 0`` the call stops the same way, with ``STATUS_WORK``, once the
    Newton iterations and backtracking passes counted in ``work.solver`` (``SV_ITERS +
    SV_BACKTRACKS``) exceed it (a bound on the work).
    A step with the reel running ends early at each reel event (:func:`.reel_events.next_reel_event`).
    """
    pos, aux = state.pos, state.aux
    solver = work.solver
    n_total = kp.n_total
    backup_state(state, work)
    backup_n = state.n_deployed[0]
    backup_time = aux[AUX_TIME]
    backup_rate = aux[AUX_REEL_RATE]
    lim = kp.offset_limit
    reel_locked = tension_cmd < 0.0
    t = aux[AUX_TIME]
    reel_rate = aux[AUX_REEL_RATE]
    if reel_locked:
        reel_rate = 0.0
    status = STATUS_OK
    margin = min(MIN_SEGMENT_S, 0.25 * dt) / dt  # the shortest part of a step, as a fraction of it
    jump_max = max(margin * dt, JUMP_FRACTION * dt)  # reel catch-ups shorter than this are taken at once
    for step in range(n_steps):
        oy = pos[0, 1]
        oz = pos[0, 2]
        # prescribed attachment motion over the step (offset-limit logic of the explicit kernel)
        move_attachment(state, att_vy, att_vz, dt, lim)
        ny = pos[0, 1]
        nz = pos[0, 2]
        pos[0, 1] = oy
        pos[0, 2] = oz
        # the step, ended early at each reel event (next_reel_event)
        a = 0.0
        moved = 0.0
        impulse = 0.0
        ok = True
        for seg in range(MAX_SEGMENTS):
            b = 1.0
            if not reel_locked and seg < MAX_SEGMENTS - 1:
                tau = next_reel_event(state, work, kp, (1.0 - a) * dt, margin * dt, jump_max, tension_cmd,
                                      (ny - oy) / dt, (nz - oz) / dt)
                if tau > 0.0:
                    b = a + tau / dt
            ok, moved_s, impulse_s = _advance_span(state, work, kp, dt, t, a, b, oy, oz, ny, nz, current, tension_cmd)
            moved += moved_s
            impulse += impulse_s
            if not ok or b >= 1.0:
                break
            a = b
        if not ok:
            over = solver[SV_LIMIT] > 0.0 and solver[SV_ITERS] + solver[SV_BACKTRACKS] > solver[SV_LIMIT]
            status = STATUS_WORK if over else STATUS_NEWTON
            break
        if a > 0.0:
            aux[AUX_TENSION_MEAN] = impulse / dt  # the step's mean, over its parts
        pos[0, 1] = ny
        pos[0, 2] = nz
        if not reel_locked:
            reel_rate = moved / dt
            manage_elements(state, work, kp, 0.0, 1 if moved > 0.0 else -1)
        t += dt
        status = step_status(state, kp, 0.0)
        if status != STATUS_OK:
            break
    if status == STATUS_NONFINITE or status == STATUS_NEWTON or status == STATUS_WORK:
        restore_state(state, work, n_total, backup_n)
        aux[AUX_REEL_RATE] = backup_rate
        aux[AUX_TIME] = backup_time
        aux[AUX_TENSION_VALID] = 0.0
        return status, t
    aux[AUX_TIME] = t
    aux[AUX_REEL_RATE] = reel_rate
    return status, t
