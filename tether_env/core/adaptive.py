"""Step-size control of the implicit integrator by step doubling.

With ``kp.rtol > 0`` an advance over ``n_steps * dt`` is not taken in steps of ``dt`` but in steps
``h <= dt`` that the local error chooses (Hairer, Norsett & Wanner, *Solving Ordinary Differential
Equations I*, Sec. II.4, "step doubling"): each trial step is taken once whole and once as two
halves from the same state. For the second-order midpoint rule the halves' local error is about
a third of the difference of the two results (``tests/test_adaptive.py`` checks this against a
converged step). The difference is measured in the node positions [m], the node velocities times
the step [m] (the position error they make over the next step) and the deployed length [m], the
nodes matched from the subsatellite (so that an element inserted or removed in one result and
not the other does not count as an error), against ``atol + rtol * l`` with ``l`` the deployed
length: ``rtol`` is a tolerance on the *local* error of a step, as in ``scipy.integrate.solve_ivp``,
not on the error of a whole run. A trial within it is accepted (the halves' result, not an
extrapolation: that would spoil the midpoint rule's energy consistency) and the next step grows
by up to :data:`GROW_MAX`; one beyond it is redone smaller. The step never exceeds ``dt`` (the
user's ``time_step`` is the largest step) and never falls below ``dt * FLOOR_FRACTION``: a step at
the floor is accepted even when its error is beyond the tolerance, and counted in
``work.solver[SV_AT_FLOOR]``.

Everything else (the attachment limits, the reel events, element insertion and removal, the
status codes and the restore on failure) is :func:`.implicit.advance_implicit`'s, which takes
each trial. The next step is kept in ``work.solver[SV_NEXT_STEP]`` from one call to the next.
What it buys and costs on the benchmark's cases: ``docs/physics/accuracy.md``.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .implicit import advance_implicit
from .state import (
    AUX_TIME, SV_ACCEPTED, SV_AT_FLOOR, SV_BACKTRACKS, SV_ITERS, SV_LIMIT, SV_NEXT_STEP, SV_REJECTED,
)
from .status import STATUS_NEWTON, STATUS_NONFINITE, STATUS_OK, STATUS_WORK

ORDER = 2  # of the implicit midpoint rule
SAFETY = 0.9  # the next step aims at this fraction of the tolerance's step
GROW_MAX = 2.0  # the step grows by at most this factor after an accepted trial
SHRINK_MIN = 0.25  # and shrinks by at most this factor after a rejected one
FLOOR_FRACTION = 1.0 / 1024.0  # the smallest step, as a fraction of ``dt``


@njit(cache=True)
def _save(state, pos, vel, natural, aux):
    """Copy the whole state (every row, the aux accumulators) into the given arrays; return ``n``."""
    pos[:, :] = state.pos
    vel[:, :] = state.vel
    natural[:] = state.natural
    aux[:] = state.aux
    return state.n_deployed[0]


@njit(cache=True)
def _load(state, pos, vel, natural, aux, n):
    """Put back a state saved by :func:`_save`."""
    state.pos[:, :] = pos
    state.vel[:, :] = vel
    state.natural[:] = natural
    state.aux[:] = aux
    state.n_deployed[0] = n


@njit(cache=True)
def _deployed_length(natural, n):
    """The summed natural lengths of elements ``1..n`` [m]."""
    length = 0.0
    for j in range(1, n + 1):
        length += natural[j]
    return length


@njit(cache=True)
def error_ratio(state, whole_pos, whole_vel, whole_length, whole_n, rtol, atol, step):
    """The halves' estimated local error over the tolerance: ``max |x_halves - x_whole| / (2**p - 1)``
    over the node positions and the velocities times ``step`` (nodes matched from the subsatellite) and
    the deployed length, divided by ``atol + rtol * l`` (``l`` the halves' deployed length [m])."""
    n = state.n_deployed[0]
    pos = state.pos
    length = _deployed_length(state.natural, n)
    diff = abs(length - whole_length)
    for k in range(min(n, whole_n)):  # node n - k of the halves is node whole_n - k of the whole step
        a = n - k
        b = whole_n - k
        dx = pos[a, 0] - whole_pos[b, 0]
        dy = pos[a, 1] - whole_pos[b, 1]
        dz = pos[a, 2] - whole_pos[b, 2]
        d = math.sqrt(dx * dx + dy * dy + dz * dz)
        if d > diff:
            diff = d
        dx = state.vel[a, 0] - whole_vel[b, 0]
        dy = state.vel[a, 1] - whole_vel[b, 1]
        dz = state.vel[a, 2] - whole_vel[b, 2]
        d = step * math.sqrt(dx * dx + dy * dy + dz * dz)  # the position error it makes over the next step
        if d > diff:
            diff = d
    return diff / (2.0 ** ORDER - 1.0) / (atol + rtol * length)


@njit(cache=True)
def advance_adaptive(state, work, kp, n_steps, dt, current, tension_cmd, att_vy, att_vz):
    """Advance the continuum model by ``n_steps * dt`` under constant controls in steps the local
    error chooses (module docstring); arguments, return value and failure semantics as
    :func:`.implicit.advance_implicit` (on failure the state is the one at the start of the call)."""
    solver = work.solver
    rows = state.pos.shape[0]
    start_pos, start_vel = np.empty((rows, 3)), np.empty((rows, 3))
    start_nat, start_aux = np.empty(rows), np.empty(state.aux.shape[0])
    trial_pos, trial_vel = np.empty((rows, 3)), np.empty((rows, 3))
    trial_nat, trial_aux = np.empty(rows), np.empty(state.aux.shape[0])
    whole_pos, whole_vel = np.empty((rows, 3)), np.empty((rows, 3))
    start_n = _save(state, start_pos, start_vel, start_nat, start_aux)
    t0 = state.aux[AUX_TIME]
    span = n_steps * dt
    floor = dt * FLOOR_FRACTION
    h = solver[SV_NEXT_STEP]
    if not h > 0.0 or h > dt:
        h = dt
    done = 0.0
    status = STATUS_OK
    while status == STATUS_OK and done < span:
        remaining = span - done
        last = h >= remaining - 1e-9 * dt  # this trial ends the span (its end set exactly below)
        step = remaining if last else h
        trial_n = _save(state, trial_pos, trial_vel, trial_nat, trial_aux)
        whole_status, _ = advance_implicit(state, work, kp, 1, step, current, tension_cmd, att_vy, att_vz)
        whole_n = state.n_deployed[0]
        whole_pos[:, :] = state.pos
        whole_vel[:, :] = state.vel
        whole_length = _deployed_length(state.natural, whole_n)
        _load(state, trial_pos, trial_vel, trial_nat, trial_aux, trial_n)
        if whole_status == STATUS_WORK:
            status = STATUS_WORK
            break
        half_status, _ = advance_implicit(state, work, kp, 2, 0.5 * step, current, tension_cmd, att_vy, att_vz)
        if half_status == STATUS_WORK:
            status = STATUS_WORK
            break
        failed = (whole_status == STATUS_NEWTON or whole_status == STATUS_NONFINITE
                  or half_status == STATUS_NEWTON or half_status == STATUS_NONFINITE)
        ratio = np.inf if failed else error_ratio(state, whole_pos, whole_vel, whole_length, whole_n, kp.rtol, kp.atol,
                                                       step)
        if ratio <= 1.0 or step <= floor * (1.0 + 1e-12):
            if failed:
                status = half_status if half_status != STATUS_OK else whole_status
                break
            if ratio > 1.0:
                solver[SV_AT_FLOOR] += 1
            solver[SV_ACCEPTED] += 1
            done = span if last else done + step
            status = half_status  # a physical stop (tumbling, runaway) ends the advance here
            grow = GROW_MAX if ratio == 0.0 else min(GROW_MAX, SAFETY * ratio ** (-1.0 / (ORDER + 1)))
            if not (step < h and grow >= GROW_MAX):  # a sliver the span's end cut short says little
                h = min(dt, max(floor, step * grow))
        else:
            solver[SV_REJECTED] += 1
            _load(state, trial_pos, trial_vel, trial_nat, trial_aux, trial_n)
            shrink = SHRINK_MIN if ratio == np.inf else max(SHRINK_MIN, SAFETY * ratio ** (-1.0 / (ORDER + 1)))
            h = max(floor, step * shrink)
        if solver[SV_LIMIT] > 0.0 and solver[SV_ITERS] + solver[SV_BACKTRACKS] > solver[SV_LIMIT]:
            status = STATUS_WORK
            break
    solver[SV_NEXT_STEP] = h
    if status == STATUS_NEWTON or status == STATUS_NONFINITE or status == STATUS_WORK:
        _load(state, start_pos, start_vel, start_nat, start_aux, start_n)
        return status, t0
    if status == STATUS_OK:
        state.aux[AUX_TIME] = t0 + span  # the sum of the steps, rounded to the span the caller asked for
    return status, state.aux[AUX_TIME]
