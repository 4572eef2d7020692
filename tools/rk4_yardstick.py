"""A minimal explicit RK4 kernel of the same lumped-mass model: the speed yardstick of the benchmark.

Fixed attachment, locked reel, constant current, no bookkeeping, no checks: one fused force
routine (tension, gravity gradient, Coriolis, Lorentz with element 1 lumped on node 1) and the
classical four-stage Runge-Kutta update. RK4 is stable for ``dt * omega_max < 2 sqrt 2``; the
axial grid mode of the 45-element chain has ``omega_max = 2 c / h = 28.5 rad/s``, so its edge is
0.099 s. ``tools/benchmark.py`` compares the simulated time per wall second of the package's
integrators with this kernel run at that edge, in the same process.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from tether_env.core.field import field_at_time


@njit(cache=True)
def _rhs(pos, vel, natural, mass, n, current, bx, by, bz, ea, w, dpos, dvel):
    w2 = w * w
    for j in range(1, n + 1):
        m = mass[j]
        dvel[j, 0] = 3.0 * w2 * pos[j, 0] * m + 2.0 * w * vel[j, 1] * m
        dvel[j, 1] = -2.0 * w * vel[j, 0] * m
        dvel[j, 2] = -w2 * pos[j, 2] * m
        dpos[j, 0] = vel[j, 0]
        dpos[j, 1] = vel[j, 1]
        dpos[j, 2] = vel[j, 2]
    for j in range(1, n + 1):
        dx = pos[j, 0] - pos[j - 1, 0]
        dy = pos[j, 1] - pos[j - 1, 1]
        dz = pos[j, 2] - pos[j - 1, 2]
        d = math.sqrt(dx * dx + dy * dy + dz * dz)
        t = ea * (d / natural[j] - 1.0)
        f = t / d if t > 0.0 else 0.0
        fx = current * (dy * bz - dz * by)
        fy = current * (dz * bx - dx * bz)
        fz = current * (dx * by - dy * bx)
        if j > 1:
            dvel[j, 0] += 0.5 * fx - f * dx
            dvel[j, 1] += 0.5 * fy - f * dy
            dvel[j, 2] += 0.5 * fz - f * dz
            dvel[j - 1, 0] += 0.5 * fx + f * dx
            dvel[j - 1, 1] += 0.5 * fy + f * dy
            dvel[j - 1, 2] += 0.5 * fz + f * dz
        else:
            dvel[1, 0] += fx - f * dx
            dvel[1, 1] += fy - f * dy
            dvel[1, 2] += fz - f * dz
    for j in range(1, n + 1):
        inv = 1.0 / mass[j]
        dvel[j, 0] *= inv
        dvel[j, 1] *= inv
        dvel[j, 2] *= inv


@njit(cache=True)
def advance_rk4(pos, vel, natural, mass, n, n_steps, dt, t0, current, kp, work):
    """``n_steps`` RK4 steps; ``work`` is a (10, N+2, 3) scratch array. Returns the end time."""
    ea = kp.ea
    w = kp.omega
    k1p, k1v, k2p, k2v, k3p, k3v, k4p, k4v, tp, tv = (work[0], work[1], work[2], work[3], work[4], work[5],
                                                      work[6], work[7], work[8], work[9])
    for c in range(3):
        tp[0, c] = pos[0, c]
    t = t0
    for _ in range(n_steps):
        bx, by, bz = field_at_time(t, kp)
        _rhs(pos, vel, natural, mass, n, current, bx, by, bz, ea, w, k1p, k1v)
        bx, by, bz = field_at_time(t + 0.5 * dt, kp)
        for j in range(1, n + 1):
            for c in range(3):
                tp[j, c] = pos[j, c] + 0.5 * dt * k1p[j, c]
                tv[j, c] = vel[j, c] + 0.5 * dt * k1v[j, c]
        _rhs(tp, tv, natural, mass, n, current, bx, by, bz, ea, w, k2p, k2v)
        for j in range(1, n + 1):
            for c in range(3):
                tp[j, c] = pos[j, c] + 0.5 * dt * k2p[j, c]
                tv[j, c] = vel[j, c] + 0.5 * dt * k2v[j, c]
        _rhs(tp, tv, natural, mass, n, current, bx, by, bz, ea, w, k3p, k3v)
        bx, by, bz = field_at_time(t + dt, kp)
        for j in range(1, n + 1):
            for c in range(3):
                tp[j, c] = pos[j, c] + dt * k3p[j, c]
                tv[j, c] = vel[j, c] + dt * k3v[j, c]
        _rhs(tp, tv, natural, mass, n, current, bx, by, bz, ea, w, k4p, k4v)
        s = dt / 6.0
        for j in range(1, n + 1):
            for c in range(3):
                pos[j, c] += s * (k1p[j, c] + 2.0 * k2p[j, c] + 2.0 * k3p[j, c] + k4p[j, c])
                vel[j, c] += s * (k1v[j, c] + 2.0 * k2v[j, c] + 2.0 * k3v[j, c] + k4v[j, c])
        t += dt
    return t
