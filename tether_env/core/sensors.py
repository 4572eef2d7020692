"""The measurement vector: what sensors at the deployer and on the subsatellite give.

:func:`measure` writes the entries of the ``M_*`` layout below (SI units) from a
:class:`~.state.FlexibleState`; :class:`tether_env.sim.simulation.Measurements` is its Python face.
"""
from __future__ import annotations

import math

from numba import njit

from .continuum import jacobi_integral
from .field import field_at_time
from .state import AUX_REEL_RATE, AUX_TENSION_MEAN, AUX_TENSION_VALID, AUX_TIME

# Layout of the measurement vector.
M_TIME, M_THETA, M_PHI, M_THETA_RATE, M_PHI_RATE = 0, 1, 2, 3, 4
M_LENGTH, M_LENGTH_RATE, M_TENSION = 5, 6, 7
M_OFFSET_Y, M_OFFSET_Z, M_OFFSET_RATE_Y, M_OFFSET_RATE_Z = 8, 9, 10, 11
M_ANGLE_IN, M_ANGLE_OUT, M_DEFL_IN, M_DEFL_OUT = 12, 13, 14, 15
M_ENERGY, M_BX, M_BY, M_BZ, M_N, M_CHORD, M_RANGE_RATE = 16, 17, 18, 19, 20, 21, 22
MEASURE_SIZE = 23


@njit(cache=True)
def deployer_tension(state, kp):
    """Tension at the deployer [N]: the last implicit step's mean load of element 1 when there is
    one (``AUX_TENSION_VALID``, see :mod:`.implicit`), else Hooke's law on element 1 now (zero when
    slack)."""
    pos, _, natural, _, aux = state
    if aux[AUX_TENSION_VALID] > 0.0:
        return aux[AUX_TENSION_MEAN]
    ex = pos[1, 0] - pos[0, 0]
    ey = pos[1, 1] - pos[0, 1]
    ez = pos[1, 2] - pos[0, 2]
    t1 = kp.ea * (math.sqrt(ex * ex + ey * ey + ez * ez) / natural[1] - 1.0)
    return t1 if t1 > 0.0 else 0.0


@njit(cache=True)
def measure(state, work, kp, out):
    """Sensor measurements into ``out`` (length ``MEASURE_SIZE``, SI units; modified in place).

    Libration angles from the chord ``d = r_n - s0`` (Eq. 9 convention): ``theta =
    atan2(d_y, d_x)``, ``phi = atan2(d_z, sqrt(d_x^2 + d_y^2))``. Transverse directions of the chord:
    in-plane ``e_th = (-sin th, cos th, 0)``, out-of-plane ``e_ph = (-sin ph cos th, -sin ph sin th,
    cos ph)``. The attachment angle is the angle of element 1 from the chord in those directions;
    the deflection is the midpoint (half the deployed natural length) projected on them. The
    tension at the deployer is the last implicit step's mean when there is one
    (``AUX_TENSION_VALID``), else Hooke's law on element 1 now. ``work.mass`` is used as
    scratch; ``out`` may be longer than ``MEASURE_SIZE``.
    """
    pos, vel, natural, n_arr, aux = state
    n = n_arr[0]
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
    out[M_TENSION] = deployer_tension(state, kp)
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
    out[M_ENERGY] = jacobi_integral(state, work, kp)
    bx, by, bz = field_at_time(aux[AUX_TIME], kp)
    out[M_BX] = bx
    out[M_BY] = by
    out[M_BZ] = bz
    out[M_N] = n
    out[M_CHORD] = chord
    out[M_RANGE_RATE] = (dx * vx + dy * vy + dz * vz) / chord
