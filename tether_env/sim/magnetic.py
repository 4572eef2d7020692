"""Geomagnetic field at the mother satellite, in the orbital frame (Section II.C).

The models and their equations are documented with the kernels in :mod:`tether_env.core.field`;
this module evaluates them for a :class:`~tether_env.sim.params.TetherParams`.
"""
from __future__ import annotations

import numpy as np

from ..core.field import field_at_time, field_nontilted, field_tilted  # noqa: F401  (the public names)
from .params import TetherParams, kernel_params


def magnetic_field(time_s, tether: TetherParams) -> np.ndarray:
    """Field at the mother satellite in the orbital frame [T].

    Args:
        time_s: time since the epoch of ``tether`` [s]; a scalar or an array.
        tether: the system parameters (orbit, dipole model).

    Returns:
        Array of shape ``(3,)`` for a scalar time, else ``(len(time_s), 3)``.
    """
    kp = kernel_params(tether)
    t = np.asarray(time_s, dtype=float)
    if t.ndim == 0:
        return np.array(field_at_time(float(t), kp))
    return np.array([field_at_time(float(ti), kp) for ti in t.ravel()])
