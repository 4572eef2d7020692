"""The integrator the kernel parameters choose: implicit (default; with ``kp.rtol > 0`` in steps the
local error chooses, :mod:`.adaptive`) or explicit."""
from __future__ import annotations

from numba import njit

from .adaptive import advance_adaptive
from .explicit import advance_explicit
from .implicit import advance_implicit

EXPLICIT, IMPLICIT = 0, 1  # values of ``KernelParams.integrator``


@njit(cache=True)
def advance(state, work, kp, n_steps, dt, current, tension_cmd, att_vy, att_vz):
    """Advance by ``n_steps`` steps of ``dt`` with the integrator ``kp.integrator`` names (the
    implicit one with ``kp.rtol > 0``: over ``n_steps * dt`` in steps of at most ``dt``).

    Arguments and return value as :func:`.explicit.advance_explicit` and
    :func:`.implicit.advance_implicit`.
    """
    if kp.integrator == IMPLICIT:
        if kp.rtol > 0.0:
            return advance_adaptive(state, work, kp, n_steps, dt, current, tension_cmd, att_vy, att_vz)
        return advance_implicit(state, work, kp, n_steps, dt, current, tension_cmd, att_vy, att_vz)
    return advance_explicit(state, work, kp, n_steps, dt, current, tension_cmd, att_vy, att_vz)
