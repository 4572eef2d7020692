"""Reel events within an implicit step: where the deployer element's natural length stops being smooth.

:func:`.implicit.advance_implicit` ends a step at each event :func:`next_reel_event` finds (the
servo reaching the commanded tension after running at its speed limit, an element insertion or
removal, the reel's end stops), so that none is taken up to a step late.
"""
from __future__ import annotations

import math

from numba import njit

from .continuum import jacobi_integral, manage_elements, node_masses
from .state import AUX_W_REEL

MIN_SEGMENT_S = 1e-3  # s: no step is ended at an event closer than this to either end (nor closer than a quarter
# step): shorter steps would add rounding noise (the velocity update 2 (x1 - x0)/dt - v0 loses digits as dt
# shrinks); a reel event sooner than this is taken at once
MAX_SEGMENTS = 8  # events located within one step, at most
JUMP_FRACTION = 1.0 / 16.0  # a reel catch-up shorter than this fraction of the step is taken at once


@njit(cache=True)
def _catch_up_jump(state, work, kp, l0, h_new, tau):
    """Set the deployer element's natural length to ``h_new`` at once, in place of a reel ramp of ``tau``
    seconds at full speed: node 1 gets the impulse ``(T_new - T_old) tau / 2`` along element 1 by which the
    ramp's tension (rising linearly) falls short of the new one's over ``tau``, so that the two agree to
    ``O(tau^2)``. The Jacobi integral's change is booked as reel work."""
    pos, vel, natural, aux = state.pos, state.vel, state.natural, state.aux
    j_before = jacobi_integral(state, work, kp)
    t_old = max(kp.ea * (l0 / natural[1] - 1.0), 0.0)
    t_new = max(kp.ea * (l0 / h_new - 1.0), 0.0)
    natural[1] = h_new
    node_masses(natural, state.n_deployed[0], kp, work.mass)
    g = 0.5 * (t_new - t_old) * tau / (work.mass[1] * l0)
    for c in range(3):
        vel[1, c] += g * (pos[1, c] - pos[0, c])
    aux[AUX_W_REEL] += jacobi_integral(state, work, kp) - j_before


@njit(cache=True)
def next_reel_event(state, work, kp, remaining, min_seg, jump_max, tension_cmd, att_vy, att_vz):
    """Time [s] to the next event of the reel, between ``min_seg`` and ``remaining - min_seg`` seconds, or 0.

    The events are the points where the deployer element's natural length ``h_1(t)`` stops being
    smooth: (1) the tension servo is ideal up to its speed limit ``v_max``, so a step that starts
    with element 1 away from the commanded tension ``T_c`` (a new command, a removed element, the
    start of a run) has the reel run at ``+-v_max`` until ``h_1 = |d_1| / (1 + T_c/EA)``, then
    track it; (2) ``h_1`` crosses ``h*`` or ``h**`` (element insertion, removal); (3) the deployed
    length reaches ``L_f`` or ``h_1`` its floor ``h**/4`` (the reel stops). A step across one of
    them is only first order (the servo's end-of-step constraint and the linear ``h_1`` inside the
    step average the two sides, an insertion late by up to a step), so :func:`advance_implicit`
    ends a step at each. Times come from the geometry and the rates now (the reel rate: tracking
    ``k dl_1/dt`` or ``+-v_max``). A catch-up shorter than ``jump_max`` is taken here at once
    (:func:`_catch_up_jump`), an element event due within ``min_seg`` by :func:`.continuum.manage_elements`
    (an insertion only while the reel pays out, a removal only while it reels in: the element
    left by an event at its threshold sits at the other threshold).
    """
    pos, vel, natural = state.pos, state.vel, state.natural
    for _ in range(4):
        n = state.n_deployed[0]
        ex = pos[1, 0] - pos[0, 0]
        ey = pos[1, 1] - pos[0, 1]
        ez = pos[1, 2] - pos[0, 2]
        l0 = math.sqrt(ex * ex + ey * ey + ez * ez)
        if not l0 > 0.0:
            return 0.0
        k = 1.0 / (1.0 + tension_cmd / kp.ea)
        others = 0.0
        for j in range(2, n + 1):
            others += natural[j]
        h0 = natural[1]
        h_min = 0.25 * kp.remove_length
        h_max = kp.full_length - others
        target = max(min(l0 * k, h_max), h_min)
        v = kp.reel_speed_limit
        ldot = (ex * vel[1, 0] + ey * (vel[1, 1] - att_vy) + ez * (vel[1, 2] - att_vz)) / l0
        rate = k * ldot  # tracking
        delta = target - h0
        if delta != 0.0:
            closing = v - rate if delta > 0.0 else v + rate
            tau = abs(delta) / closing if closing > 0.0 else math.inf
            if tau < jump_max:
                _catch_up_jump(state, work, kp, l0, target, tau)
                continue
            if tau < remaining - min_seg:
                return tau
            rate = v if delta > 0.0 else -v  # saturated throughout
        rate = max(min(rate, v), -v)
        # element events: due within min_seg (or passed) -> now; else their time
        if n < kp.n_total and rate > 0.0 and h0 + rate * min_seg >= kp.insert_length:
            manage_elements(state, work, kp, max(kp.insert_length - h0, 0.0) + 1e-9, 1)
            continue
        if n > 1 and rate < 0.0 and h0 + rate * min_seg <= kp.remove_length:
            manage_elements(state, work, kp, max(h0 - kp.remove_length, 0.0) + 1e-9, -1)
            continue
        tau = math.inf
        if rate > 0.0 and h0 < h_max:
            tau = (h_max - h0) / rate
            if n < kp.n_total:
                tau = min(tau, (kp.insert_length - h0) / rate)
        elif rate < 0.0 and h0 > h_min:
            tau = (h0 - h_min) / -rate
            if n > 1:
                tau = min(tau, (h0 - kp.remove_length) / -rate)
        return tau if min_seg <= tau < remaining - min_seg else 0.0
    return 0.0
