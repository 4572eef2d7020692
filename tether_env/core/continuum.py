r"""The continuum model of the tether (Section II.B, Eqs. 15-19): forces, energy, boundaries.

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

Energy bookkeeping: the integrators accumulate the work of the Lorentz force, of the moving
attachment (``-T(0) . s0_t``), of the reel (``dh_1 * dJ/dh_1`` plus the flux force) and the jumps of
the Jacobi integral at element insertion/removal, so that
``J(t) - J(0) = W_lorentz + W_attachment + W_reel + W_events + W_damping`` (physics notes, item 2.3).

The integrators that advance this model in time are in :mod:`.explicit`.
"""
from __future__ import annotations

import math

from numba import njit

from .field import field_at_time
from .state import AUX_N_EVENTS, AUX_W_EVENTS, AUX_W_REEL
from .status import DIVERGED_LENGTH, STATUS_DIVERGED, STATUS_NONFINITE, STATUS_OK, STATUS_TUMBLING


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
def compute_accelerations(state, work, kp, current, bx, by, bz, reel_rate):
    """Accelerations of nodes ``1..n`` [m/s^2] from every force but Coriolis, into ``work.acc``.

    Args:
        state: the :class:`~.state.FlexibleState`: node positions (row 0 the attachment point),
            velocities (for the axial material damping only: ``T = EA eps + eta d(eps)/dt`` while
            taut, never below zero; ``eta = kp.axial_damping``), natural element lengths (entry j
            for element j), the deployed count ``n``.
        work: the :class:`~.state.FlexibleWork`; written: ``acc`` (N+1, 3) [m/s^2], ``mass``
            the node masses [kg], ``tension`` the element tensions [N] (``tension[0]``: the power
            of the damping forces on the nodes [W]; ``<= 0`` with the reel locked, while with the
            reel running element 1's includes the work its damping tension does at the reel),
            ``lorentz`` the node Lorentz forces [N].
        kp: ``params.KernelParams``.
        current: tether current [A]; bx, by, bz: magnetic field [T].
        reel_rate: dh_1/dt [m/s] for the momentum-flux force on node 1 and element 1's strain rate.

    Returns:
        Sum of the element lengths [m] (non-finite if the state is).
    """
    pos, vel, natural = state.pos, state.vel, state.natural
    n = state.n_deployed[0]
    acc, mass, tension, lorentz = work.acc, work.mass, work.tension, work.lorentz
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
            # Kelvin-Voigt: eta * strain rate, d(eps)/dt = ddot / h_j - |d_j| (dh_j/dt) / h_j^2 with
            # ddot = d_j . (v_j - v_{j-1}) / |d_j|; only element 1's natural length moves (the reel)
            ddot = (dx * (vel[j, 0] - vel[j - 1, 0]) + dy * (vel[j, 1] - vel[j - 1, 1])
                    + dz * (vel[j, 2] - vel[j - 1, 2])) / d
            stretch_rate = ddot - d * reel_rate / h if j == 1 else ddot
            td = eta * stretch_rate / h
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
def flexible_rhs(state, work, kp, current, time_s, reel_rate, dpos, dvel):
    """Full right-hand side of the discretized Eqs. 16-19 (with Coriolis), for testing.

    Writes ``dpos = vel`` and ``dvel`` (nodes 1..n; row 0 untouched) in place. The magnetic
    field is evaluated at ``time_s``. ``work`` as in :func:`compute_accelerations`.
    """
    bx, by, bz = field_at_time(time_s, kp)
    compute_accelerations(state, work, kp, current, bx, by, bz, reel_rate)
    vel, acc = state.vel, work.acc
    n = state.n_deployed[0]
    two_w = 2.0 * kp.omega
    for j in range(1, n + 1):
        dpos[j, 0] = vel[j, 0]
        dpos[j, 1] = vel[j, 1]
        dpos[j, 2] = vel[j, 2]
        dvel[j, 0] = acc[j, 0] + two_w * vel[j, 1]
        dvel[j, 1] = acc[j, 1] - two_w * vel[j, 0]
        dvel[j, 2] = acc[j, 2]


@njit(cache=True)
def jacobi_integral(state, work, kp):
    """Jacobi integral of the discretized tether [J] (physics notes, item 2.3).

    ``J = sum 1/2 m_j |v_j|^2 - (w^2/2) sum m_j (3 x_j^2 - z_j^2) + sum 1/2 EA h_j eps_j^2 [eps_j > 0]``
    with ``eps_j = |d_j|/h_j - 1``. ``work.mass`` receives the node masses.
    """
    pos, vel, natural = state.pos, state.vel, state.natural
    n = state.n_deployed[0]
    mass = work.mass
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
def insert_element(state, kp):
    """Split the deployer element (see the module docstring); ``state.n_deployed`` grows by one."""
    pos, vel, natural, n_arr = state.pos, state.vel, state.natural, state.n_deployed
    n = n_arr[0]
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
    n_arr[0] = n + 1


@njit(cache=True)
def remove_element(state, work, kp):
    """Merge the deployer element with its neighbour; ``state.n_deployed`` shrinks by one."""
    pos, vel, natural, n_arr = state.pos, state.vel, state.natural, state.n_deployed
    n = n_arr[0]
    mass = work.mass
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
    n_arr[0] = n - 1




@njit(cache=True, inline='always')
def move_attachment(state, vy, vz, dt, lim):
    """Move the attachment point for ``dt``; only outward motion stops at the offset limit.

    Returns the displacement ``(dy, dz)`` [m]; the effective velocity goes into ``state.vel[0]``.
    """
    pos, vel = state.pos, state.vel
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
def attachment_work(ex, ey, ez, h1, dy, dz, ea):
    """``-T(0) . ds0`` [J] for an attachment displacement ``(0, dy, dz)``.

    ``(ex, ey, ez)`` is element 1 (node 1 minus attachment) [m], ``h1`` its natural length [m].
    """
    d1 = math.sqrt(ex * ex + ey * ey + ez * ez)
    t1 = ea * (d1 / h1 - 1.0)
    if t1 > 0.0 and d1 > 0.0:
        return -t1 / d1 * (ey * dy + ez * dz)
    return 0.0


@njit(cache=True)
def reel_servo(state, kp, dt, tension_cmd):
    """The deployer after a step: an ideal tension servo with a reel-speed limit.

    The natural length of element 1 becomes ``h_target = |d_1| / (1 + T_c/EA)``, the length at
    which Hooke's law gives the commanded tension ``T_c``, provided that needs no more than
    ``v_max dt`` of reel travel (otherwise the reel runs at ``+-v_max``). The total natural length
    never exceeds ``L_f`` and the last element never gets shorter than ``h**/4``. Applied to the
    positions just before each force evaluation, so every kick sees element 1 at ``T_c``.

    Adds the exact change of ``J`` with ``h_1`` at frozen states (node 1's mass grows by
    ``rho dh``; element 1's elastic energy changes) to the reel work. Returns ``dh`` [m].
    """
    pos, vel, natural, aux = state.pos, state.vel, state.natural, state.aux
    n = state.n_deployed[0]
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


@njit(cache=True, inline='always')
def flux_power(state, rate, rho):
    """Power of the momentum-flux force ``-(rho/2) rate^2 e_1`` on node 1 [W]."""
    if rate == 0.0:
        return 0.0
    pos, vel = state.pos, state.vel
    ex = pos[1, 0] - pos[0, 0]
    ey = pos[1, 1] - pos[0, 1]
    ez = pos[1, 2] - pos[0, 2]
    d1 = math.sqrt(ex * ex + ey * ey + ez * ez)
    if d1 == 0.0:
        return 0.0
    return -0.5 * rho * rate * rate * (ex * vel[1, 0] + ey * vel[1, 1] + ez * vel[1, 2]) / d1


@njit(cache=True, inline='always')
def lorentz_power(state, work):
    """Power of the node Lorentz forces ``work.lorentz`` at the node velocities [W]."""
    lorentz, vel = work.lorentz, state.vel
    n = state.n_deployed[0]
    p = 0.0
    for j in range(1, n + 1):
        p += lorentz[j, 0] * vel[j, 0] + lorentz[j, 1] * vel[j, 1] + lorentz[j, 2] * vel[j, 2]
    return p




@njit(cache=True)
def equilibrium_tension(length, omega, m2, rho):
    """Tension at the deployer of a tether hanging on the local vertical [N] (notes 2.4, Eq. 40).

    ``T(0) = 3 w^2 l (m2 + rho l / 2)`` for a deployed length ``l`` [m], orbit rate ``w`` [rad/s],
    subsatellite mass ``m2`` [kg] and density ``rho`` [kg/m]; 17.47 N for Table 1.
    """
    return 3.0 * omega * omega * length * (m2 + 0.5 * rho * length)


@njit(cache=True, inline='always')
def lorentz_resultant(state, current, bx, by, bz):
    """Resultant Lorentz force on the tether [N]: ``I (r_n - s0) x B`` (the element forces sum to it)."""
    pos = state.pos
    n = state.n_deployed[0]
    dx = pos[n, 0] - pos[0, 0]
    dy = pos[n, 1] - pos[0, 1]
    dz = pos[n, 2] - pos[0, 2]
    return current * (dy * bz - dz * by), current * (dz * bx - dx * bz), current * (dx * by - dy * bx)


@njit(cache=True)
def manage_elements(state, work, kp, reach=0.0, direction=0):
    """Insert or remove the deployer element when its natural length crosses ``h*`` or ``h**``.

    ``reach`` [m] widens both thresholds (for an event due within a moment, taken now);
    ``direction`` > 0 allows only an insertion (the reel paying out), < 0 only a removal, 0 both:
    an element removed where its length meets ``h**`` leaves one of length ``h*``, which must not
    be split again unless the reel pays out. The jump of the Jacobi integral is booked in
    ``state.aux`` (``AUX_W_EVENTS``, ``AUX_N_EVENTS``); ``state.n_deployed`` is updated.
    ``work.mass`` is used as scratch.
    """
    natural, aux = state.natural, state.aux
    n = state.n_deployed[0]
    if natural[1] > kp.insert_length - reach and n < kp.n_total and direction >= 0:
        j_before = jacobi_integral(state, work, kp)
        insert_element(state, kp)
        aux[AUX_W_EVENTS] += jacobi_integral(state, work, kp) - j_before
        aux[AUX_N_EVENTS] += 1.0
    elif natural[1] < kp.remove_length + reach and n > 1 and direction <= 0:
        j_before = jacobi_integral(state, work, kp)
        remove_element(state, work, kp)
        aux[AUX_W_EVENTS] += jacobi_integral(state, work, kp) - j_before
        aux[AUX_N_EVENTS] += 1.0


@njit(cache=True, inline='always')
def step_status(state, kp, total):
    """``STATUS_NONFINITE`` if the chord, the tip velocity or ``total`` is not finite,
    ``STATUS_DIVERGED`` if the chord or ``total`` (the summed element lengths, or 0) exceeds
    ``DIVERGED_LENGTH`` full lengths, ``STATUS_TUMBLING`` if the chord is beyond the tumble angle
    from the local vertical, else OK."""
    pos, vel = state.pos, state.vel
    n = state.n_deployed[0]
    cx = pos[n, 0] - pos[0, 0]
    cy = pos[n, 1] - pos[0, 1]
    cz = pos[n, 2] - pos[0, 2]
    chord = math.sqrt(cx * cx + cy * cy + cz * cz)
    if not (math.isfinite(total) and math.isfinite(chord) and math.isfinite(vel[n, 0] + vel[n, 1] + vel[n, 2])):
        return STATUS_NONFINITE
    runaway = DIVERGED_LENGTH * kp.full_length
    if chord > runaway or total > runaway:
        return STATUS_DIVERGED
    if cx < kp.cos_tumble * chord:
        return STATUS_TUMBLING
    return STATUS_OK


@njit(cache=True)
def backup_state(state, work):
    """Copy rows ``0..n`` of the state into the backup arrays of ``work`` (see :func:`restore_state`)."""
    pos, vel, natural = state.pos, state.vel, state.natural
    n = state.n_deployed[0]
    backup_pos, backup_vel, backup_nat = work.backup_pos, work.backup_vel, work.backup_nat
    for j in range(n + 1):
        backup_nat[j] = natural[j]
        for c in range(3):
            backup_pos[j, c] = pos[j, c]
            backup_vel[j, c] = vel[j, c]


@njit(cache=True)
def restore_state(state, work, n_total, backup_n):
    """Put back the state saved by :func:`backup_state` (``backup_n`` deployed elements), zero above
    up to row ``n_total``; ``state.n_deployed`` becomes ``backup_n``."""
    pos, vel, natural = state.pos, state.vel, state.natural
    backup_pos, backup_vel, backup_nat = work.backup_pos, work.backup_vel, work.backup_nat
    state.n_deployed[0] = backup_n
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
