r"""Flexible continuum model of the tether (Section II.B, Eqs. 15-19), in numba.

Discretization
--------------
The tether's arc length (natural, unstretched coordinate ``s``) is divided into elements;
node 0 is the attachment point ``s0(t)`` on the mother satellite (Eq. 18), nodes ``1..n`` are
material points, node ``n`` is the subsatellite (Eq. 19). Element ``j`` joins nodes ``j-1`` and
``j`` and has natural length ``h_j``. Central finite differences of Eq. 16 on this grid are the
lumped-mass form implemented here::

    m_j dv_j/dt = T_{j+1} e_{j+1} - T_j e_j                      (dT/ds, Eq. 17 corrected)
                  + m_j w^2 (3 x_j, 0, -z_j)                    (gravity gradient, Eq. 16)
                  - 2 m_j w k x v_j                              (Coriolis, Eq. 16)
                  + I (d_j x B)/2 + I (d_{j+1} x B)/2            (Lorentz force I r' x B ds)

with ``d_j = r_j - r_{j-1}``, ``e_j = d_j/|d_j|`` and the tension of Hooke's law along the
tangent, zero when slack (physics notes, erratum for Eq. 17)::

    T_j = EA max(|d_j| / h_j - 1, 0).

Node masses are ``m_j = rho (h_j + h_{j+1})/2``; the deployer element's mass and Lorentz load
are lumped wholly at node 1 (the attachment has no degree of freedom), so the nodes carry the
whole tether mass ``rho sum h_j`` and the resultant Lorentz force is exactly
``I (r_n - s0) x B``; the subsatellite node has ``m2 + rho h_n/2``.

Deployment and retrieval (variable number of elements, Section II.B)
-------------------------------------------------------------------
A constant total of ``N`` elements of natural length ``h = L_f/N`` including those inside the
deployer. Only the deployer element (element 1) changes length. The deployer is an ideal tension
servo with a reel-speed limit ``v_max``: with a commanded tension ``T_c``, after every step it
sets the natural length of element 1 to ``h_1 = |d_1| / (1 + T_c/EA)``, at which Hooke's law gives
``T_c``, as long as that needs no more than ``v_max dt`` of reel travel (beyond, the reel runs at
``+-v_max``). So every force evaluation sees the commanded tension at the deployer. This is the input the
rigid model takes (the tension ``u`` of Eq. 3). A locked reel keeps ``h_1`` fixed. The total
natural length never exceeds ``L_f``. Material reeled out or in exerts on node 1 the
momentum-flux force ``-(rho/2) (dh_1/dt)^2 e_1`` of the rigid model's ``-Gamma_2 lambda'^2/lambda``
term (Eq. 3), so that the two models agree for a stiff tether.

When ``h_1 > h*`` (``insert_ratio * h``) and elements remain in the deployer, element 1 splits
into an outer element of length ``h`` and a new deployer element ``h_1 - h``. The new node lies on
the straight element 1 at the fraction ``(h_1 - h)/h_1`` (continuity of tension: both parts get
the same strain); its velocity keeps the along-tether component of node 1's velocity relative
to the attachment and scales the swing (transverse) component by that fraction (the angular
velocity of the tether at the attachment is kept). When ``h_1 < h**`` element 1 merges with
element 2; the merged node keeps node 2's position and the pair's momentum.

Integration
-----------
Strang splitting, one force evaluation per step: half kick with the position-dependent forces;
the exact flow of drift plus Coriolis for ``dt`` (a rotation of the in-plane velocity at ``-2w``);
reel update; half kick. It is second order and time reversible, and with fixed length and no
current it conserves the Jacobi integral up to a bounded ``O(dt^2)`` oscillation (no drift).
The step is limited by the axial waves (``params.stable_time_step_limit``).

Energy bookkeeping: the kernel accumulates the work of the Lorentz force, of the moving
attachment (``-T(0) . s0_t``), of the reel (``dh_1 * dJ/dh_1`` plus the flux force) and the jumps of
the Jacobi integral at element insertion/removal, so that
``J(t) - J(0) = W_lorentz + W_attachment + W_reel + W_events`` (physics notes, item 2.3).
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .magnetic import field_at_time
from .simulation import STATUS_NONFINITE, STATUS_OK, STATUS_TUMBLING

# Layout of the ``aux`` float array (modified in place by the kernels).
AUX_TIME = 0  # simulated time [s]
AUX_REEL_RATE = 1  # dh_1/dt [m/s]
AUX_W_LORENTZ = 2  # accumulated work of the Lorentz force [J]
AUX_W_ATTACH = 3  # accumulated work of the moving attachment point [J]
AUX_W_REEL = 4  # accumulated reel work (pay-out against tension, mass flux) [J]
AUX_W_EVENTS = 5  # accumulated jumps of J at element insertion/removal [J]
AUX_N_EVENTS = 6  # number of insertions + removals
AUX_W_DAMPING = 7  # accumulated work of the axial material damping [J] (<= 0)
AUX_SIZE = 8

# Layout of the measurement vector written by ``measure_kernel``.
M_TIME, M_THETA, M_PHI, M_THETA_RATE, M_PHI_RATE = 0, 1, 2, 3, 4
M_LENGTH, M_LENGTH_RATE, M_TENSION = 5, 6, 7
M_OFFSET_Y, M_OFFSET_Z, M_OFFSET_RATE_Y, M_OFFSET_RATE_Z = 8, 9, 10, 11
M_ANGLE_IN, M_ANGLE_OUT, M_DEFL_IN, M_DEFL_OUT = 12, 13, 14, 15
M_ENERGY, M_BX, M_BY, M_BZ, M_N, M_CHORD, M_RANGE_RATE = 16, 17, 18, 19, 20, 21, 22
MEASURE_SIZE = 23


@njit(cache=True)
def node_masses(natural, n, kp, mass):
    """Lumped node masses [kg] into ``mass`` (modified in place); see the module docstring."""
    rho = kp.rho
    mass[0] = 0.0
    if n == 1:
        mass[1] = kp.m2 + rho * natural[1]
        return
    mass[1] = rho * (natural[1] + 0.5 * natural[2])
    for j in range(2, n):
        mass[j] = 0.5 * rho * (natural[j] + natural[j + 1])
    mass[n] = kp.m2 + 0.5 * rho * natural[n]


@njit(cache=True)
def compute_accelerations(pos, vel, natural, n, current, bx, by, bz, reel_rate, kp, acc, mass, tension, lorentz):
    """Accelerations of nodes ``1..n`` [m/s^2] from every force but Coriolis.

    Args:
        pos: node positions (N+1, 3) [m]; row 0 is the attachment point.
        vel: node velocities (N+1, 3) [m/s], for the axial material damping only
            (``T = EA eps + eta d(eps)/dt`` while taut, never below zero; ``eta = kp.axial_damping``).
        natural: natural element lengths (N+1,) [m]; entry j for element j (entry 0 unused).
        n: number of deployed elements.
        current: tether current [A]; bx, by, bz: magnetic field [T].
        reel_rate: dh_1/dt [m/s] for the momentum-flux force on node 1.
        kp: ``params.KernelParams``.
        acc, mass, tension, lorentz: work arrays (modified in place): accelerations (N+1, 3),
            node masses (N+1,), element tensions (N+1,) [N], node Lorentz forces (N+1, 3) [N].
            ``tension[0]`` receives the power of the damping forces [W] (``<= 0``).

    Returns:
        Sum of the element lengths [m] (non-finite if the state is).
    """
    node_masses(natural, n, kp, mass)
    ea = kp.ea
    w2 = kp.omega * kp.omega
    for j in range(1, n + 1):
        m = mass[j]
        acc[j, 0] = 3.0 * w2 * pos[j, 0] * m
        acc[j, 1] = 0.0
        acc[j, 2] = -w2 * pos[j, 2] * m
        lorentz[j, 0] = 0.0
        lorentz[j, 1] = 0.0
        lorentz[j, 2] = 0.0
    total = 0.0
    eta = kp.axial_damping
    damping_power = 0.0
    for j in range(1, n + 1):
        dx = pos[j, 0] - pos[j - 1, 0]
        dy = pos[j, 1] - pos[j - 1, 1]
        dz = pos[j, 2] - pos[j - 1, 2]
        d = math.sqrt(dx * dx + dy * dy + dz * dz)
        total += d
        h = natural[j]
        t = ea * (d / h - 1.0)
        if t < 0.0:
            t = 0.0
        elif eta > 0.0 and d > 0.0:
            # Kelvin-Voigt: eta * strain rate, d(eps)/dt = (d_j . (v_j - v_{j-1})) / (|d_j| h_j)
            ddot = (dx * (vel[j, 0] - vel[j - 1, 0]) + dy * (vel[j, 1] - vel[j - 1, 1])
                    + dz * (vel[j, 2] - vel[j - 1, 2])) / d
            td = eta * ddot / h
            if t + td < 0.0:
                td = -t
            t += td
            damping_power -= td * ddot
        tension[j] = t
        if d > 0.0:
            f = t / d
        else:
            f = 0.0
        # element j pulls node j towards node j-1 and node j-1 towards node j
        acc[j, 0] -= f * dx
        acc[j, 1] -= f * dy
        acc[j, 2] -= f * dz
        if j > 1:
            acc[j - 1, 0] += f * dx
            acc[j - 1, 1] += f * dy
            acc[j - 1, 2] += f * dz
        # Lorentz force of element j: I d_j x B, half to each end (all of element 1 to node 1)
        fx = current * (dy * bz - dz * by)
        fy = current * (dz * bx - dx * bz)
        fz = current * (dx * by - dy * bx)
        if j > 1:
            lorentz[j, 0] += 0.5 * fx
            lorentz[j, 1] += 0.5 * fy
            lorentz[j, 2] += 0.5 * fz
            lorentz[j - 1, 0] += 0.5 * fx
            lorentz[j - 1, 1] += 0.5 * fy
            lorentz[j - 1, 2] += 0.5 * fz
        else:
            lorentz[1, 0] += fx
            lorentz[1, 1] += fy
            lorentz[1, 2] += fz
    # momentum flux of the reeled material on node 1 (towards the deployer)
    if reel_rate != 0.0:
        dx = pos[1, 0] - pos[0, 0]
        dy = pos[1, 1] - pos[0, 1]
        dz = pos[1, 2] - pos[0, 2]
        d = math.sqrt(dx * dx + dy * dy + dz * dz)
        if d > 0.0:
            g = 0.5 * kp.rho * reel_rate * reel_rate / d
            acc[1, 0] -= g * dx
            acc[1, 1] -= g * dy
            acc[1, 2] -= g * dz
    tension[0] = damping_power
    for j in range(1, n + 1):
        inv = 1.0 / mass[j]
        acc[j, 0] = (acc[j, 0] + lorentz[j, 0]) * inv
        acc[j, 1] = (acc[j, 1] + lorentz[j, 1]) * inv
        acc[j, 2] = (acc[j, 2] + lorentz[j, 2]) * inv
    return total


@njit(cache=True)
def flexible_rhs(pos, vel, natural, n, current, time_s, reel_rate, kp, dpos, dvel, acc, mass, tension, lorentz):
    """Full right-hand side of the discretized Eqs. 16-19 (with Coriolis), for testing.

    Writes ``dpos = vel`` and ``dvel`` (nodes 1..n; row 0 untouched) in place. The magnetic
    field is evaluated at ``time_s``. Work arrays as in :func:`compute_accelerations`.
    """
    bx, by, bz = field_at_time(time_s, kp)
    compute_accelerations(pos, vel, natural, n, current, bx, by, bz, reel_rate, kp, acc, mass, tension, lorentz)
    two_w = 2.0 * kp.omega
    for j in range(1, n + 1):
        dpos[j, 0] = vel[j, 0]
        dpos[j, 1] = vel[j, 1]
        dpos[j, 2] = vel[j, 2]
        dvel[j, 0] = acc[j, 0] + two_w * vel[j, 1]
        dvel[j, 1] = acc[j, 1] - two_w * vel[j, 0]
        dvel[j, 2] = acc[j, 2]


@njit(cache=True)
def jacobi_integral(pos, vel, natural, n, kp, mass):
    """Jacobi integral of the discretized tether [J] (physics notes, item 2.3).

    ``J = sum 1/2 m_j |v_j|^2 - (w^2/2) sum m_j (3 x_j^2 - z_j^2) + sum 1/2 EA h_j eps_j^2 [eps_j > 0]``
    with ``eps_j = |d_j|/h_j - 1``. ``mass`` is a work array (modified in place).
    """
    node_masses(natural, n, kp, mass)
    w2 = kp.omega * kp.omega
    e = 0.0
    for j in range(1, n + 1):
        v2 = vel[j, 0] ** 2 + vel[j, 1] ** 2 + vel[j, 2] ** 2
        e += 0.5 * mass[j] * v2 - 0.5 * w2 * mass[j] * (3.0 * pos[j, 0] ** 2 - pos[j, 2] ** 2)
        dx = pos[j, 0] - pos[j - 1, 0]
        dy = pos[j, 1] - pos[j - 1, 1]
        dz = pos[j, 2] - pos[j - 1, 2]
        eps = math.sqrt(dx * dx + dy * dy + dz * dz) / natural[j] - 1.0
        if eps > 0.0:
            e += 0.5 * kp.ea * natural[j] * eps * eps
    return e


@njit(cache=True)
def _insert_element(pos, vel, natural, n, kp):
    """Split the deployer element (see the module docstring). Returns the new ``n``."""
    h = kp.element_length
    h1 = natural[1]
    frac = (h1 - h) / h1
    for j in range(n, 0, -1):
        for c in range(3):
            pos[j + 1, c] = pos[j, c]
            vel[j + 1, c] = vel[j, c]
        natural[j + 1] = natural[j]
    natural[2] = h
    natural[1] = h1 - h
    # old node 1 is now node 2
    ex = pos[2, 0] - pos[0, 0]
    ey = pos[2, 1] - pos[0, 1]
    ez = pos[2, 2] - pos[0, 2]
    d = math.sqrt(ex * ex + ey * ey + ez * ez)
    if d > 0.0:
        ex /= d
        ey /= d
        ez /= d
    rvx = vel[2, 0] - vel[0, 0]
    rvy = vel[2, 1] - vel[0, 1]
    rvz = vel[2, 2] - vel[0, 2]
    along = rvx * ex + rvy * ey + rvz * ez
    sx = rvx - along * ex
    sy = rvy - along * ey
    sz = rvz - along * ez
    pos[1, 0] = pos[0, 0] + frac * (pos[2, 0] - pos[0, 0])
    pos[1, 1] = pos[0, 1] + frac * (pos[2, 1] - pos[0, 1])
    pos[1, 2] = pos[0, 2] + frac * (pos[2, 2] - pos[0, 2])
    vel[1, 0] = vel[0, 0] + along * ex + frac * sx
    vel[1, 1] = vel[0, 1] + along * ey + frac * sy
    vel[1, 2] = vel[0, 2] + along * ez + frac * sz
    return n + 1


@njit(cache=True)
def _remove_element(pos, vel, natural, n, kp, mass):
    """Merge the deployer element with its neighbour. Returns the new ``n``."""
    node_masses(natural, n, kp, mass)
    m1 = mass[1]
    m2 = mass[2]
    for c in range(3):
        vel[2, c] = (m1 * vel[1, c] + m2 * vel[2, c]) / (m1 + m2)
    h1 = natural[1] + natural[2]
    for j in range(1, n):
        for c in range(3):
            pos[j, c] = pos[j + 1, c]
            vel[j, c] = vel[j + 1, c]
        natural[j] = natural[j + 1]
    natural[1] = h1
    natural[n] = 0.0
    for c in range(3):
        pos[n, c] = 0.0
        vel[n, c] = 0.0
    return n - 1


@njit(cache=True)
def _drift(pos, vel, n, dt, cw, sw, s_over, c_over):
    """Exact flow of ``dr/dt = v, dv/dt = -2 w k x v`` for ``dt`` (nodes 1..n, in place)."""
    for j in range(1, n + 1):
        vx = vel[j, 0]
        vy = vel[j, 1]
        pos[j, 0] += vx * s_over + vy * c_over
        pos[j, 1] += -vx * c_over + vy * s_over
        pos[j, 2] += vel[j, 2] * dt
        vel[j, 0] = vx * cw + vy * sw
        vel[j, 1] = -vx * sw + vy * cw


@njit(cache=True)
def _kick(vel, acc, n, half):
    for j in range(1, n + 1):
        vel[j, 0] += half * acc[j, 0]
        vel[j, 1] += half * acc[j, 1]
        vel[j, 2] += half * acc[j, 2]


@njit(cache=True)
def _kick_and_lorentz_power(vel, acc, lorentz, n, half):
    """Half kick, then the power of the Lorentz forces at the new velocities [W] (one pass)."""
    p = 0.0
    for j in range(1, n + 1):
        vx = vel[j, 0] + half * acc[j, 0]
        vy = vel[j, 1] + half * acc[j, 1]
        vz = vel[j, 2] + half * acc[j, 2]
        vel[j, 0] = vx
        vel[j, 1] = vy
        vel[j, 2] = vz
        p += lorentz[j, 0] * vx + lorentz[j, 1] * vy + lorentz[j, 2] * vz
    return p


@njit(cache=True)
def _move_attachment(pos, vel, vy, vz, dt, lim):
    """Move the attachment point for ``dt``; only outward motion stops at the offset limit.

    Returns the displacement ``(dy, dz)`` [m]; the effective velocity goes into ``vel[0]``.
    """
    old_y = pos[0, 1]
    old_z = pos[0, 2]
    new_y = old_y + vy * dt
    new_z = old_z + vz * dt
    if new_y > lim and vy > 0.0:
        new_y = max(old_y, lim)
    if new_y < -lim and vy < 0.0:
        new_y = min(old_y, -lim)
    if new_z > lim and vz > 0.0:
        new_z = max(old_z, lim)
    if new_z < -lim and vz < 0.0:
        new_z = min(old_z, -lim)
    pos[0, 1] = new_y
    pos[0, 2] = new_z
    vel[0, 1] = (new_y - old_y) / dt
    vel[0, 2] = (new_z - old_z) / dt
    return new_y - old_y, new_z - old_z


@njit(cache=True)
def _attachment_work(ex, ey, ez, h1, dy, dz, ea):
    """``-T(0) . ds0`` [J] for an attachment displacement ``(0, dy, dz)``.

    ``(ex, ey, ez)`` is element 1 (node 1 minus attachment) [m], ``h1`` its natural length [m].
    """
    d1 = math.sqrt(ex * ex + ey * ey + ez * ez)
    t1 = ea * (d1 / h1 - 1.0)
    if t1 > 0.0 and d1 > 0.0:
        return -t1 / d1 * (ey * dy + ez * dz)
    return 0.0


@njit(cache=True)
def _reel(pos, vel, natural, n, dt, tension_cmd, kp, aux):
    """The deployer after a step: an ideal tension servo with a reel-speed limit.

    The natural length of element 1 becomes ``h_target = |d_1| / (1 + T_c/EA)``, the length at
    which Hooke's law gives the commanded tension ``T_c``, provided that needs no more than
    ``v_max dt`` of reel travel (otherwise the reel runs at ``+-v_max``). The total natural length
    never exceeds ``L_f`` and the last element never gets shorter than ``h**/4``. Applied to the
    positions just before each force evaluation, so every kick sees element 1 at ``T_c``.

    Adds the exact change of ``J`` with ``h_1`` at frozen states (node 1's mass grows by
    ``rho dh``; element 1's elastic energy changes) to the reel work. Returns ``dh`` [m].
    """
    ea = kp.ea
    ex = pos[1, 0] - pos[0, 0]
    ey = pos[1, 1] - pos[0, 1]
    ez = pos[1, 2] - pos[0, 2]
    d1 = math.sqrt(ex * ex + ey * ey + ez * ez)
    h1 = natural[1]
    dh = d1 / (1.0 + tension_cmd / ea) - h1
    travel = kp.reel_speed_limit * dt
    if dh > travel:
        dh = travel
    elif dh < -travel:
        dh = -travel
    deployed = 0.0
    for j in range(1, n + 1):
        deployed += natural[j]
    if deployed + dh > kp.full_length:
        dh = kp.full_length - deployed
    h_min = 0.25 * kp.remove_length
    if h1 + dh < h_min:
        dh = h_min - h1
    if dh != 0.0:
        # Work of the deployer: paying out dh at the strain it leaves element 1 with costs
        # dJ/dh_1 = rho (v1^2/2 + potential) - T (1 + eps/2) (node 1's mass grows by rho dh; the
        # brake absorbs T dh). Not the frozen-state difference of the elastic energy: the drift
        # over-stretches element 1 by about dh in every step, and that is a splitting artefact
        # that the next kick undoes, not energy the reel takes.
        v2 = vel[1, 0] ** 2 + vel[1, 1] ** 2 + vel[1, 2] ** 2
        pot = -0.5 * kp.omega * kp.omega * (3.0 * pos[1, 0] ** 2 - pos[1, 2] ** 2)
        natural[1] = h1 + dh
        eps = d1 / natural[1] - 1.0
        elastic = 0.0
        if eps > 0.0:
            elastic = -ea * eps * (1.0 + 0.5 * eps)
        aux[AUX_W_REEL] += dh * (kp.rho * (0.5 * v2 + pot) + elastic)
    return dh


@njit(cache=True)
def _flux_power(pos, vel, rate, rho):
    """Power of the momentum-flux force ``-(rho/2) rate^2 e_1`` on node 1 [W]."""
    if rate == 0.0:
        return 0.0
    ex = pos[1, 0] - pos[0, 0]
    ey = pos[1, 1] - pos[0, 1]
    ez = pos[1, 2] - pos[0, 2]
    d1 = math.sqrt(ex * ex + ey * ey + ez * ez)
    if d1 == 0.0:
        return 0.0
    return -0.5 * rho * rate * rate * (ex * vel[1, 0] + ey * vel[1, 1] + ez * vel[1, 2]) / d1


@njit(cache=True)
def _lorentz_power(lorentz, vel, n):
    p = 0.0
    for j in range(1, n + 1):
        p += lorentz[j, 0] * vel[j, 0] + lorentz[j, 1] * vel[j, 1] + lorentz[j, 2] * vel[j, 2]
    return p


@njit(cache=True)
def advance_flexible(pos, vel, natural, n_arr, aux, n_steps, dt, current, tension_cmd,
                     att_vy, att_vz, kp, acc, mass, tension, lorentz, backup_pos, backup_vel, backup_nat):
    """Advance the continuum model by ``n_steps`` steps of ``dt`` under constant controls.

    One step is ``K(dt/2) D(dt) R K(dt/2)``: the kick ``K`` (position-dependent forces), the
    drift ``D`` (exact drift + Coriolis flow, attachment motion) and, with an active reel, the
    servo ``R`` that sets ``h_1`` from the new positions (:func:`_reel`) before the forces are
    evaluated; one force evaluation per step (first-same-as-last), second order.

    Args:
        pos, vel: node positions and velocities (N+2, 3) [m, m/s], row 0 the attachment point;
            modified in place.
        natural: natural element lengths (N+2,) [m]; modified in place.
        n_arr: int64 array ``[n]`` (deployed elements); modified in place.
        aux: float array of length ``AUX_SIZE`` (time, reel rate, work accumulators); modified.
        n_steps, dt: number of steps and step [s].
        current: tether current [A] (already limited by the caller).
        tension_cmd: tension commanded at the deployer [N]; negative locks the reel.
        att_vy, att_vz: commanded attachment velocity [m/s].
        kp: ``params.KernelParams``.
        acc, mass, tension, lorentz: work arrays (see :func:`compute_accelerations`).
        backup_pos, backup_vel, backup_nat: work arrays; on failure the state is restored to the
            one at the start of the call, so that no NaN is ever left behind.

    Returns:
        ``(status, time_s)``: a ``simulation.STATUS_*`` code and the time it refers to.
    """
    n = n_arr[0]
    n_total = kp.n_total
    for j in range(n + 1):
        backup_nat[j] = natural[j]
        for c in range(3):
            backup_pos[j, c] = pos[j, c]
            backup_vel[j, c] = vel[j, c]
    backup_n = n
    backup_time = aux[AUX_TIME]
    backup_rate = aux[AUX_REEL_RATE]

    big_w = 2.0 * kp.omega  # Coriolis rotation rate of the in-plane velocity
    half = 0.5 * dt
    cw = math.cos(big_w * dt)
    sw = math.sin(big_w * dt)
    s_over = sw / big_w
    c_over = (1.0 - cw) / big_w
    cw2 = math.cos(big_w * half)
    sw2 = math.sin(big_w * half)
    s_over2 = sw2 / big_w
    c_over2 = (1.0 - cw2) / big_w
    ea = kp.ea
    rho = kp.rho
    lim = kp.offset_limit
    reel_locked = tension_cmd < 0.0
    t = aux[AUX_TIME]
    reel_rate = aux[AUX_REEL_RATE]
    if reel_locked:
        reel_rate = 0.0

    bx, by, bz = field_at_time(t, kp)
    compute_accelerations(pos, vel, natural, n, current, bx, by, bz, reel_rate, kp, acc, mass, tension, lorentz)
    p_lor_old = _lorentz_power(lorentz, vel, n)
    p_damp_old = tension[0]
    p_reel_old = _flux_power(pos, vel, reel_rate, rho)
    status = STATUS_OK
    for step in range(n_steps):
        _kick(vel, acc, n, half)
        x1 = pos[1, 0]
        y1 = pos[1, 1] - pos[0, 1]
        z1 = pos[1, 2] - pos[0, 2]
        _drift(pos, vel, n, dt, cw, sw, s_over, c_over)
        dy, dz = _move_attachment(pos, vel, att_vy, att_vz, dt, lim)
        # time-centred attachment work: element 1 at mid-step
        aux[AUX_W_ATTACH] += _attachment_work(
            0.5 * (pos[1, 0] + x1) - pos[0, 0], 0.5 * (pos[1, 1] - pos[0, 1] + y1),
            0.5 * (pos[1, 2] - pos[0, 2] + z1), natural[1], dy, dz, ea)
        if not reel_locked:
            reel_rate = _reel(pos, vel, natural, n, dt, tension_cmd, kp, aux) / dt
            # element management (rare): insertion / removal, with the jump of J recorded
            if natural[1] > kp.insert_length and n < n_total:
                j_before = jacobi_integral(pos, vel, natural, n, kp, mass)
                n = _insert_element(pos, vel, natural, n, kp)
                aux[AUX_W_EVENTS] += jacobi_integral(pos, vel, natural, n, kp, mass) - j_before
                aux[AUX_N_EVENTS] += 1.0
            elif natural[1] < kp.remove_length and n > 1:
                j_before = jacobi_integral(pos, vel, natural, n, kp, mass)
                n = _remove_element(pos, vel, natural, n, kp, mass)
                aux[AUX_W_EVENTS] += jacobi_integral(pos, vel, natural, n, kp, mass) - j_before
                aux[AUX_N_EVENTS] += 1.0
        t += dt
        bx, by, bz = field_at_time(t, kp)
        total = compute_accelerations(pos, vel, natural, n, current, bx, by, bz, reel_rate, kp, acc, mass, tension,
                                      lorentz)
        p_lor = _kick_and_lorentz_power(vel, acc, lorentz, n, half)
        aux[AUX_W_LORENTZ] += half * (p_lor + p_lor_old)
        p_lor_old = p_lor
        p_reel = _flux_power(pos, vel, reel_rate, rho)
        if kp.axial_damping > 0.0:
            aux[AUX_W_DAMPING] += half * (tension[0] + p_damp_old)
            p_damp_old = tension[0]
        aux[AUX_W_REEL] += half * (p_reel + p_reel_old)
        p_reel_old = p_reel
        # failure checks: non-finite state, tumbling chord
        cx = pos[n, 0] - pos[0, 0]
        cy = pos[n, 1] - pos[0, 1]
        cz = pos[n, 2] - pos[0, 2]
        chord = math.sqrt(cx * cx + cy * cy + cz * cz)
        if not (math.isfinite(total) and math.isfinite(chord) and math.isfinite(vel[n, 0] + vel[n, 1] + vel[n, 2])):
            status = STATUS_NONFINITE
            break
        if cx < kp.cos_tumble * chord:
            status = STATUS_TUMBLING
            break
    if status == STATUS_NONFINITE:
        for j in range(n_total + 1):
            natural[j] = 0.0
            for c in range(3):
                pos[j, c] = 0.0
                vel[j, c] = 0.0
        for j in range(backup_n + 1):
            natural[j] = backup_nat[j]
            for c in range(3):
                pos[j, c] = backup_pos[j, c]
                vel[j, c] = backup_vel[j, c]
        n_arr[0] = backup_n
        aux[AUX_REEL_RATE] = backup_rate
        aux[AUX_TIME] = backup_time
        return status, t
    n_arr[0] = n
    aux[AUX_TIME] = t
    aux[AUX_REEL_RATE] = reel_rate
    return status, t


@njit(cache=True)
def measure_kernel(pos, vel, natural, n, aux, kp, mass, out):
    """Sensor measurements into ``out`` (length ``MEASURE_SIZE``, SI units; modified in place).

    Libration angles from the chord ``d = r_n - s0`` (Eq. 9 convention): ``theta =
    atan2(d_y, d_x)``, ``phi = atan2(d_z, sqrt(d_x^2 + d_y^2))``. Transverse directions of the chord:
    in-plane ``e_th = (-sin th, cos th, 0)``, out-of-plane ``e_ph = (-sin ph cos th, -sin ph sin th,
    cos ph)``. The attachment angle is the angle of element 1 from the chord in those directions;
    the deflection is the midpoint (half the deployed natural length) projected on them.
    """
    dx = pos[n, 0] - pos[0, 0]
    dy = pos[n, 1] - pos[0, 1]
    dz = pos[n, 2] - pos[0, 2]
    vx = vel[n, 0] - vel[0, 0]
    vy = vel[n, 1] - vel[0, 1]
    vz = vel[n, 2] - vel[0, 2]
    rxy2 = dx * dx + dy * dy
    rxy = math.sqrt(rxy2)
    r2 = rxy2 + dz * dz
    chord = math.sqrt(r2)
    theta = math.atan2(dy, dx)
    phi = math.atan2(dz, rxy)
    out[M_TIME] = aux[AUX_TIME]
    out[M_THETA] = theta
    out[M_PHI] = phi
    out[M_THETA_RATE] = (dx * vy - dy * vx) / rxy2
    out[M_PHI_RATE] = (vz * rxy2 - dz * (dx * vx + dy * vy)) / (r2 * rxy)
    length = 0.0
    for j in range(1, n + 1):
        length += natural[j]
    out[M_LENGTH] = length
    out[M_LENGTH_RATE] = aux[AUX_REEL_RATE]
    ex = pos[1, 0] - pos[0, 0]
    ey = pos[1, 1] - pos[0, 1]
    ez = pos[1, 2] - pos[0, 2]
    d1 = math.sqrt(ex * ex + ey * ey + ez * ez)
    t1 = kp.ea * (d1 / natural[1] - 1.0)
    out[M_TENSION] = t1 if t1 > 0.0 else 0.0
    out[M_OFFSET_Y] = pos[0, 1]
    out[M_OFFSET_Z] = pos[0, 2]
    out[M_OFFSET_RATE_Y] = vel[0, 1]
    out[M_OFFSET_RATE_Z] = vel[0, 2]
    st = math.sin(theta)
    ct = math.cos(theta)
    sp = math.sin(phi)
    cp = math.cos(phi)
    cx = dx / chord
    cy = dy / chord
    cz = dz / chord
    # element 1 against the chord
    along = (ex * cx + ey * cy + ez * cz) / d1
    t_in = (-ex * st + ey * ct) / d1
    t_out = (-ex * sp * ct - ey * sp * st + ez * cp) / d1
    out[M_ANGLE_IN] = math.atan2(t_in, along)
    out[M_ANGLE_OUT] = math.atan2(t_out, along)
    # midpoint by natural arc length
    half = 0.5 * length
    acc_len = 0.0
    mx = pos[n, 0]
    my = pos[n, 1]
    mz = pos[n, 2]
    for j in range(1, n + 1):
        if acc_len + natural[j] >= half:
            f = (half - acc_len) / natural[j]
            mx = pos[j - 1, 0] + f * (pos[j, 0] - pos[j - 1, 0])
            my = pos[j - 1, 1] + f * (pos[j, 1] - pos[j - 1, 1])
            mz = pos[j - 1, 2] + f * (pos[j, 2] - pos[j - 1, 2])
            break
        acc_len += natural[j]
    mx -= pos[0, 0]
    my -= pos[0, 1]
    mz -= pos[0, 2]
    out[M_DEFL_IN] = -mx * st + my * ct
    out[M_DEFL_OUT] = -mx * sp * ct - my * sp * st + mz * cp
    out[M_ENERGY] = jacobi_integral(pos, vel, natural, n, kp, mass)
    bx, by, bz = field_at_time(aux[AUX_TIME], kp)
    out[M_BX] = bx
    out[M_BY] = by
    out[M_BZ] = bz
    out[M_N] = n
    out[M_CHORD] = chord
    out[M_RANGE_RATE] = (dx * vx + dy * vy + dz * vz) / chord


# ---------------------------------------------------------------------------------------------
# Python layer
# ---------------------------------------------------------------------------------------------
from .params import (  # noqa: E402  (kept below the kernels on purpose: the kernels need none of it)
    InitialConditions,
    NumericsParams,
    TetherParams,
    default_time_step,
    kernel_params,
)
from .simulation import Measurements, Simulator  # noqa: E402


def straight_tether_state(tether: TetherParams, numerics: NumericsParams, initial: InitialConditions):
    """Nodes on the straight chord given by ``initial`` (Table 1 form), statically stretched.

    The natural length ``lambda L_f`` is split into elements of ``h = L_f/N`` with the deployer
    element ``h_1`` taking the remainder (``h** <= h_1 < h + h**``). Element tensions are the
    quasi-static ones of a straight tether in the rotating frame, ``T_j = a sum_{k>=j} m_k r_k`` with
    ``a = w^2 [phi'^2 + (theta'+1)^2 cos^2 phi + 3 cos^2 theta cos^2 phi - 1]`` (the bracket of
    Eq. 40), which at the vertical is the exact discrete equilibrium (physics notes, item 2.4).
    Velocities are those of the rigid rotation ``theta', phi'`` plus the pay-out rate along the chord.

    Returns:
        ``(pos, vel, natural, n, reel_rate)`` with arrays sized for ``N`` elements.
    """
    kp = kernel_params(tether, numerics)
    N = numerics.n_elements
    h = kp.element_length
    w = kp.omega
    length = initial.length_ratio * tether.full_length
    n = max(1, int(math.ceil(length / h - 1e-9)))
    h1 = length - (n - 1) * h
    if h1 < kp.remove_length and n > 1:
        n -= 1
        h1 += h
    natural = np.zeros(N + 1)
    natural[1] = h1
    natural[2:n + 1] = h
    th, ph = initial.theta, initial.phi
    thr, phr = initial.theta_rate, initial.phi_rate
    e = np.array([math.cos(th) * math.cos(ph), math.sin(th) * math.cos(ph), math.sin(ph)])
    e_th = np.array([-math.sin(th) * math.cos(ph), math.cos(th) * math.cos(ph), 0.0])
    e_ph = np.array([-math.cos(th) * math.sin(ph), -math.sin(th) * math.sin(ph), math.cos(ph)])
    bracket = phr**2 + (thr + 1.0) ** 2 * math.cos(ph) ** 2 + 3.0 * math.cos(th) ** 2 * math.cos(ph) ** 2 - 1.0
    a = w * w * max(bracket, 0.0)
    mass = np.zeros(N + 1)
    node_masses(natural, n, kp, mass)
    radius = np.cumsum(natural[: n + 1])  # unstretched first guess
    for _ in range(4):  # fixed point: stretch depends on tension depends on radius
        load = mass[: n + 1] * a * radius
        load[0] = 0.0
        tens = np.cumsum(load[::-1])[::-1]  # T_j = sum_{k >= j} m_k a r_k
        stretched = natural[: n + 1] * (1.0 + tens / tether.axial_stiffness)
        stretched[0] = 0.0
        radius = np.cumsum(stretched)
    pos = np.zeros((N + 1, 3))
    vel = np.zeros((N + 1, 3))
    rate = initial.length_ratio_rate * tether.full_length * w
    pos[: n + 1] = radius[:, None] * e[None, :]
    vel[1: n + 1] = (radius[1:, None] * w * (thr * e_th + phr * e_ph)[None, :]) + rate * e[None, :]
    return pos, vel, natural, n, rate


class FlexibleSimulator(Simulator):
    """The continuum model (Eqs. 15-19) with deployment, a movable attachment and current.

    Args:
        tether: physical parameters (``params.TetherParams``).
        numerics: element count, time step, element management (``params.NumericsParams``).
        initial: ``{theta, theta', phi, phi', lambda, lambda'}`` (``params.InitialConditions``).

    The time step is ``numerics.time_step`` or ``params.default_time_step`` (0.8 of the
    stability limit of the axial waves). ``advance`` runs whole steps and a last partial step
    so that any duration is honoured exactly.
    """

    model_name = "flexible"

    def __init__(self, tether=None, numerics=None, initial=None):
        super().__init__(tether, numerics, initial)
        self.kp = kernel_params(self.tether, self.numerics)
        self.dt = float(self.numerics.time_step or default_time_step(self.tether, self.numerics))
        N = self.numerics.n_elements
        self._acc = np.zeros((N + 2, 3))
        self._mass = np.zeros(N + 2)
        self._tension = np.zeros(N + 2)
        self._lorentz = np.zeros((N + 2, 3))
        self._bpos = np.zeros((N + 2, 3))
        self._bvel = np.zeros((N + 2, 3))
        self._bnat = np.zeros(N + 2)
        self._meas = np.zeros(MEASURE_SIZE)
        self.reset(self.initial)

    def reset(self, initial: InitialConditions | None = None):
        """Put the tether straight along the chord of ``initial`` (see :func:`straight_tether_state`)."""
        from .simulation import RunStatus

        self.initial = initial or self.initial
        pos, vel, natural, n, rate = straight_tether_state(self.tether, self.numerics, self.initial)
        N = self.numerics.n_elements
        # one spare row so that an insertion at n == N - 1 never writes out of bounds; arrays are
        # reset in place, so references to them (the environment keeps some) stay valid
        if not hasattr(self, "pos"):
            self.pos = np.zeros((N + 2, 3))
            self.vel = np.zeros((N + 2, 3))
            self.natural = np.zeros(N + 2)
            self.n_arr = np.zeros(1, dtype=np.int64)
            self.aux = np.zeros(AUX_SIZE)
        self.pos[:] = 0.0
        self.vel[:] = 0.0
        self.natural[:] = 0.0
        self.aux[:] = 0.0
        self.pos[: N + 1] = pos
        self.vel[: N + 1] = vel
        self.natural[: N + 1] = natural
        self.n_arr[0] = n
        self.aux[AUX_REEL_RATE] = rate
        self.time_s = 0.0
        self.status = RunStatus()
        self.energy0 = self.energy()

    # -- state access --------------------------------------------------------------------
    @property
    def n_deployed(self) -> int:
        return int(self.n_arr[0])

    def node_positions(self) -> np.ndarray:
        """Copy of the node positions ``(n+1, 3)`` [m], row 0 the attachment point."""
        return self.pos[: self.n_deployed + 1].copy()

    def node_velocities(self) -> np.ndarray:
        return self.vel[: self.n_deployed + 1].copy()

    def set_nodes(self, positions, velocities):
        """Overwrite node positions/velocities (rows 0..n) [m, m/s], e.g. to start a wave."""
        n = self.n_deployed
        positions = np.asarray(positions, dtype=float)
        velocities = np.asarray(velocities, dtype=float)
        if positions.shape != (n + 1, 3) or velocities.shape != (n + 1, 3):
            raise ValueError(f"positions and velocities must have shape ({n + 1}, 3), got {positions.shape}, {velocities.shape}")
        if not (np.all(np.isfinite(positions)) and np.all(np.isfinite(velocities))):
            raise ValueError("positions and velocities must be finite")
        self.pos[: n + 1] = positions
        self.vel[: n + 1] = velocities
        self.energy0 = self.energy()

    def scale_stretch(self, fraction: float):
        """Scale every node's axial stretch along x by ``fraction`` (0: unstretched), at rest.

        Starting from the straight static state this rings the longitudinal modes about the
        equilibrium; ``fraction = 0.5`` keeps the tether taut throughout.
        """
        pos = self.node_positions()
        unstretched = np.cumsum(self.natural[: self.n_deployed + 1])
        pos[:, 0] = unstretched + fraction * (pos[:, 0] - unstretched)
        pos[:, 1:] = 0.0
        self.set_nodes(pos, np.zeros_like(pos))

    def add_transverse_shape(self, amplitude: float, component: int, half_waves: int = 1):
        """Add ``amplitude sin(half_waves pi s / l)`` [m] to the y (``component=1``) or z (2) coordinate.

        ``s`` is the natural arc length from the attachment; the half sine is nearly the first
        string mode of a tether with a heavy subsatellite (notes 2.5).
        """
        if component not in (1, 2):
            raise ValueError(f"component must be 1 (y, in-plane) or 2 (z, out-of-plane), got {component!r}")
        pos = self.node_positions()
        s = np.concatenate([[0.0], np.cumsum(self.natural[1: self.n_deployed + 1])])
        pos[:, component] += amplitude * np.sin(half_waves * np.pi * s / s[-1])
        self.set_nodes(pos, self.node_velocities())

    def energy(self) -> float:
        """Jacobi integral [J] (physics notes 2.3)."""
        return float(jacobi_integral(self.pos, self.vel, self.natural, self.n_deployed, self.kp, self._mass))

    def energy_budget(self) -> dict:
        """Works accumulated since the last reset [J] and the change of ``J`` they explain."""
        w = {
            "lorentz": float(self.aux[AUX_W_LORENTZ]),
            "attachment": float(self.aux[AUX_W_ATTACH]),
            "reel": float(self.aux[AUX_W_REEL]),
            "events": float(self.aux[AUX_W_EVENTS]),
            "damping": float(self.aux[AUX_W_DAMPING]),
        }
        w["delta_energy"] = self.energy() - self.energy0
        w["residual"] = w["delta_energy"] - (w["lorentz"] + w["attachment"] + w["reel"] + w["events"] + w["damping"])
        w["n_events"] = int(self.aux[AUX_N_EVENTS])
        return w

    def total_mass(self) -> float:
        """Mass carried by the nodes [kg]: subsatellite plus the deployed tether."""
        node_masses(self.natural, self.n_deployed, self.kp, self._mass)
        return float(self._mass[1: self.n_deployed + 1].sum())

    # -- dynamics ------------------------------------------------------------------------
    def _kernel(self, n_steps, dt, c):
        tension = -1.0 if c.tension is None else float(c.tension)
        return advance_flexible(
            self.pos, self.vel, self.natural, self.n_arr, self.aux, n_steps, dt, float(c.current), tension,
            float(c.attachment_velocity[0]), float(c.attachment_velocity[1]), self.kp,
            self._acc, self._mass, self._tension, self._lorentz, self._bpos, self._bvel, self._bnat,
        )

    def _advance(self, duration_s, controls):
        # equal steps no longer than self.dt: a trailing sliver of a step would be inaccurate
        n_steps = max(1, int(math.ceil(duration_s / self.dt - 1e-9)))
        status, t = self._kernel(n_steps, duration_s / n_steps, controls)
        self.time_s = float(self.aux[AUX_TIME])
        return status, float(t)

    def measure_array(self) -> np.ndarray:
        """The raw measurement vector (layout ``M_*``); a view, overwritten by the next call."""
        measure_kernel(self.pos, self.vel, self.natural, self.n_deployed, self.aux,
                       self.kp, self._mass, self._meas)
        return self._meas

    def measure(self) -> Measurements:
        m = self.measure_array()
        return Measurements(
            time_s=float(m[M_TIME]), theta=float(m[M_THETA]), phi=float(m[M_PHI]),
            theta_rate=float(m[M_THETA_RATE]), phi_rate=float(m[M_PHI_RATE]),
            length=float(m[M_LENGTH]), length_rate=float(m[M_LENGTH_RATE]), tension=float(m[M_TENSION]),
            current=float(self.controls.current),
            offset=m[M_OFFSET_Y:M_OFFSET_Z + 1].copy(), offset_rate=m[M_OFFSET_RATE_Y:M_OFFSET_RATE_Z + 1].copy(),
            attachment_angle=m[M_ANGLE_IN:M_ANGLE_OUT + 1].copy(), deflection=m[M_DEFL_IN:M_DEFL_OUT + 1].copy(),
            energy=float(m[M_ENERGY]), field=m[M_BX:M_BZ + 1].copy(), n_deployed=int(m[M_N]),
            chord_length=float(m[M_CHORD]), range_rate=float(m[M_RANGE_RATE]),
        )
