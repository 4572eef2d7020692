"""The integrator the kernel parameters choose: implicit (default) or explicit."""
from __future__ import annotations

from numba import njit

from .explicit import advance_explicit
from .implicit import advance_implicit

EXPLICIT, IMPLICIT = 0, 1  # values of ``KernelParams.integrator``


@njit(cache=True)
def advance(state, work, kp, n_steps, dt, current, tension_cmd, att_vy, att_vz):
    """Advance by ``n_steps`` steps of ``dt`` with the integrator ``kp.integrator`` names.

    Arguments and return value as :func:`.explicit.advance_explicit` and
    :func:`.implicit.advance_implicit`.
    """
    if kp.integrator == IMPLICIT:
        return advance_implicit(state, work, kp, n_steps, dt, current, tension_cmd, att_vy, att_vz)
    return advance_explicit(state, work, kp, n_steps, dt, current, tension_cmd, att_vy, att_vz)
