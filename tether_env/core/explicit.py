"""Explicit integrator of the continuum model: Strang splitting, one force evaluation per step.

Half kick with the position-dependent forces; the exact flow of drift plus Coriolis for ``dt``
(a rotation of the in-plane velocity at ``-2w``); reel update; half kick. It is second order and
time reversible, and with fixed length and no current it conserves the Jacobi integral up to a
bounded ``O(dt^2)`` oscillation (no drift). The step is limited by the axial waves
(``params.stable_time_step_limit``).
"""
from __future__ import annotations

import math

from numba import njit

from .continuum import (
    attachment_work, backup_state, compute_accelerations, flux_power, lorentz_power, lorentz_resultant,
    manage_elements, move_attachment, reel_servo, restore_state, step_status,
)
from .field import field_at_time
from .state import (
    AUX_IMPULSE_X, AUX_IMPULSE_Y, AUX_IMPULSE_Z, AUX_REEL_RATE, AUX_TIME, AUX_W_ATTACH, AUX_W_DAMPING,
    AUX_W_LORENTZ, AUX_W_REEL,
)
from .status import STATUS_NONFINITE, STATUS_OK


@njit(cache=True, inline='always')
def _drift(state, dt, cw, sw, s_over, c_over):
    """Exact flow of ``dr/dt = v, dv/dt = -2 w k x v`` for ``dt`` (nodes 1..n, in place)."""
    pos, vel = state.pos, state.vel
    n = state.n_deployed[0]
    for j in range(1, n + 1):
        vx = vel[j, 0]
        vy = vel[j, 1]
        pos[j, 0] += vx * s_over + vy * c_over
        pos[j, 1] += -vx * c_over + vy * s_over
        pos[j, 2] += vel[j, 2] * dt
        vel[j, 0] = vx * cw + vy * sw
        vel[j, 1] = -vx * sw + vy * cw


@njit(cache=True, inline='always')
def _kick(state, work, half):
    """Half kick ``v += half a`` (nodes 1..n, in place) with the accelerations in ``work.acc``."""
    vel, acc = state.vel, work.acc
    n = state.n_deployed[0]
    for j in range(1, n + 1):
        vel[j, 0] += half * acc[j, 0]
        vel[j, 1] += half * acc[j, 1]
        vel[j, 2] += half * acc[j, 2]


@njit(cache=True, inline='always')
def _kick_and_lorentz_power(state, work, half):
    """Half kick, then the power of the Lorentz forces at the new velocities [W] (one pass)."""
    vel, acc, lorentz = state.vel, work.acc, work.lorentz
    n = state.n_deployed[0]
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
def advance_explicit(state, work, kp, n_steps, dt, current, tension_cmd, att_vy, att_vz):
    """Advance the continuum model by ``n_steps`` steps of ``dt`` under constant controls.

    One step is ``K(dt/2) D(dt) R K(dt/2)``: the kick ``K`` (position-dependent forces), the
    drift ``D`` (exact drift + Coriolis flow, attachment motion) and, with an active reel, the
    servo ``R`` that sets ``h_1`` from the new positions (:func:`reel_servo`) before the forces are
    evaluated; one force evaluation per step (first-same-as-last), second order.

    Args:
        state: :class:`~.state.FlexibleState`, modified in place.
        work: :class:`~.state.FlexibleWork`; on failure the state is restored from its backup
            arrays to the one at the start of the call, so that no NaN is ever left behind.
        kp: ``params.KernelParams``.
        n_steps, dt: number of steps and step [s].
        current: tether current [A] (already limited by the caller).
        tension_cmd: tension commanded at the deployer [N]; negative locks the reel.
        att_vy, att_vz: commanded attachment velocity [m/s].

    Returns:
        ``(status, time_s)``: a :mod:`.status` code and the time it refers to.
    """
    pos, natural, n_arr, aux = state.pos, state.natural, state.n_deployed, state.aux
    tension = work.tension
    n_total = kp.n_total
    backup_state(state, work)
    backup_n = n_arr[0]
    backup_time = aux[AUX_TIME]
    backup_rate = aux[AUX_REEL_RATE]

    big_w = 2.0 * kp.omega  # Coriolis rotation rate of the in-plane velocity
    half = 0.5 * dt
    cw = math.cos(big_w * dt)
    sw = math.sin(big_w * dt)
    s_over = sw / big_w
    c_over = (1.0 - cw) / big_w
    ea = kp.ea
    rho = kp.rho
    lim = kp.offset_limit
    reel_locked = tension_cmd < 0.0
    t = aux[AUX_TIME]
    reel_rate = aux[AUX_REEL_RATE]
    if reel_locked:
        reel_rate = 0.0

    bx, by, bz = field_at_time(t, kp)
    compute_accelerations(state, work, kp, current, bx, by, bz, reel_rate)
    p_lor_old = lorentz_power(state, work)
    f_old_x, f_old_y, f_old_z = lorentz_resultant(state, current, bx, by, bz)
    p_damp_old = tension[0]
    p_reel_old = flux_power(state, reel_rate, rho)
    status = STATUS_OK
    for step in range(n_steps):
        _kick(state, work, half)
        x1 = pos[1, 0]
        y1 = pos[1, 1] - pos[0, 1]
        z1 = pos[1, 2] - pos[0, 2]
        _drift(state, dt, cw, sw, s_over, c_over)
        dy, dz = move_attachment(state, att_vy, att_vz, dt, lim)
        # time-centred attachment work: element 1 at mid-step
        aux[AUX_W_ATTACH] += attachment_work(
            0.5 * (pos[1, 0] + x1) - pos[0, 0], 0.5 * (pos[1, 1] - pos[0, 1] + y1),
            0.5 * (pos[1, 2] - pos[0, 2] + z1), natural[1], dy, dz, ea)
        if not reel_locked:
            reel_rate = reel_servo(state, kp, dt, tension_cmd) / dt
            # element management (rare): insertion / removal, with the jump of J recorded
            manage_elements(state, work, kp)
        t += dt
        bx, by, bz = field_at_time(t, kp)
        total = compute_accelerations(state, work, kp, current, bx, by, bz, reel_rate)
        p_lor = _kick_and_lorentz_power(state, work, half)
        aux[AUX_W_LORENTZ] += half * (p_lor + p_lor_old)
        p_lor_old = p_lor
        f_x, f_y, f_z = lorentz_resultant(state, current, bx, by, bz)
        aux[AUX_IMPULSE_X] += half * (f_x + f_old_x)
        aux[AUX_IMPULSE_Y] += half * (f_y + f_old_y)
        aux[AUX_IMPULSE_Z] += half * (f_z + f_old_z)
        f_old_x, f_old_y, f_old_z = f_x, f_y, f_z
        p_reel = flux_power(state, reel_rate, rho)
        if kp.axial_damping > 0.0:
            aux[AUX_W_DAMPING] += half * (tension[0] + p_damp_old)
            p_damp_old = tension[0]
        aux[AUX_W_REEL] += half * (p_reel + p_reel_old)
        p_reel_old = p_reel
        # failure checks: non-finite state, tumbling chord
        status = step_status(state, kp, total)
        if status != STATUS_OK:
            break
    if status == STATUS_NONFINITE:
        restore_state(state, work, n_total, backup_n)
        aux[AUX_REEL_RATE] = backup_rate
        aux[AUX_TIME] = backup_time
        return status, t
    aux[AUX_TIME] = t
    aux[AUX_REEL_RATE] = reel_rate
    return status, t
