"""State containers of the continuum model, passed whole to the kernels.

A :class:`FlexibleState` is what the model *is* at an instant; a :class:`FlexibleWork` holds the
scratch arrays a kernel needs. Both are ``typing.NamedTuple`` s of NumPy arrays: numba passes them
as one argument, caches the kernels that take them, and they pickle. All arrays are sized for the
total element count ``N`` plus one spare row, so that an insertion at ``n = N - 1`` never writes
out of bounds; rows above the deployed count ``n`` are zero.
"""
from __future__ import annotations

from typing import NamedTuple

import numpy as np

# Layout of ``FlexibleState.aux``.
AUX_TIME = 0  # simulated time [s]
AUX_REEL_RATE = 1  # dh_1/dt [m/s]
AUX_W_LORENTZ = 2  # accumulated work of the Lorentz force [J]
AUX_W_ATTACH = 3  # accumulated work of the moving attachment point [J]
AUX_W_REEL = 4  # accumulated reel work (pay-out against tension, mass flux) [J]
AUX_W_EVENTS = 5  # accumulated jumps of J at element insertion/removal [J]
AUX_N_EVENTS = 6  # number of insertions + removals
AUX_W_DAMPING = 7  # accumulated work of the axial material damping [J] (<= 0)
AUX_TENSION_MEAN = 8  # tension at the deployer averaged over the last implicit step [N]
AUX_TENSION_VALID = 9  # 1 when AUX_TENSION_MEAN holds the last step's mean (the implicit integrator sets it)
AUX_IMPULSE_X, AUX_IMPULSE_Y, AUX_IMPULSE_Z = 10, 11, 12  # accumulated impulse of the Lorentz force [N s]
AUX_SIZE = 13

# Layout of a row of ``FlexibleWork.newton`` (node j): the Newton iterate x1, element j's start
# vector d0 and length l0, the block-Thomas factors W_j (3x3) and y_j, the Newton update dx_j.
K_X1, K_D0, K_L0, K_W, K_Y, K_DX = 0, 3, 6, 7, 16, 19
NEWTON_SIZE = 22
# Layout of ``FlexibleWork.solver``: statistics of the implicit integrator's Newton solves, and
# SV_LIMIT: the count of Newton iterations (SV_ITERS) at which an advance stops (0: no limit; the
# environment's step sets it, to bound a step's work). The step-size control (``core.adaptive``) keeps
# its accepted and rejected trial steps, the steps it took at its floor without meeting the tolerance,
# and its next step [s] (0: none yet) there too.
SV_ITERS, SV_STEPS, SV_HALVINGS, SV_MAX_SEEN, SV_BACKTRACKS, SV_FAILS, SV_LIMIT = range(7)
SV_ACCEPTED, SV_REJECTED, SV_AT_FLOOR, SV_NEXT_STEP = range(7, 11)
SOLVER_SIZE = 11


class FlexibleState(NamedTuple):
    """The continuum model's state (modified in place by the kernels).

    Attributes:
        pos: node positions ``(N+2, 3)`` [m] in the orbital frame; row 0 is the attachment point.
        vel: node velocities ``(N+2, 3)`` [m/s]; row 0 is the attachment point's.
        natural: natural (unstretched) element lengths ``(N+2,)`` [m]; entry ``j`` is element
            ``j`` (joining nodes ``j-1`` and ``j``), entry 0 is unused.
        n_deployed: int64 array ``[n]``, the number of deployed elements.
        aux: time, reel rate and work accumulators (layout ``AUX_*``).
    """

    pos: np.ndarray
    vel: np.ndarray
    natural: np.ndarray
    n_deployed: np.ndarray
    aux: np.ndarray


class FlexibleWork(NamedTuple):
    """Scratch arrays of the kernels (their contents are meaningless between calls).

    Attributes:
        acc: node accelerations ``(N+2, 3)`` [m/s^2].
        mass: lumped node masses ``(N+2,)`` [kg].
        tension: element tensions ``(N+2,)`` [N]; entry 0 receives the damping power [W].
        lorentz: node Lorentz forces ``(N+2, 3)`` [N].
        backup_pos, backup_vel, backup_nat: the state at the start of an advance, restored on
            failure so that no non-finite value is ever left behind.
        newton: the implicit integrator's per-node Newton rows ``(N+2, NEWTON_SIZE)``.
        solver: its statistics (``SV_*``; they accumulate from the simulator's reset, which zeroes them)
            and the iteration limit ``SV_LIMIT``.
    """

    acc: np.ndarray
    mass: np.ndarray
    tension: np.ndarray
    lorentz: np.ndarray
    backup_pos: np.ndarray
    backup_vel: np.ndarray
    backup_nat: np.ndarray
    newton: np.ndarray
    solver: np.ndarray


def new_state(n_elements: int) -> FlexibleState:
    """A zero state sized for ``n_elements`` elements in all."""
    rows = n_elements + 2
    return FlexibleState(np.zeros((rows, 3)), np.zeros((rows, 3)), np.zeros(rows), np.zeros(1, dtype=np.int64),
                         np.zeros(AUX_SIZE))


def new_work(n_elements: int) -> FlexibleWork:
    """Scratch arrays for a state of ``n_elements`` elements."""
    rows = n_elements + 2
    return FlexibleWork(np.zeros((rows, 3)), np.zeros(rows), np.zeros(rows), np.zeros((rows, 3)),
                        np.zeros((rows, 3)), np.zeros((rows, 3)), np.zeros(rows), np.zeros((rows, NEWTON_SIZE)),
                        np.zeros(SOLVER_SIZE))
