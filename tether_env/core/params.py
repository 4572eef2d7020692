"""The kernels' parameters: one NamedTuple of plain floats and ints (numba caches and pickles it well).

Built from the validated dataclasses of :mod:`tether_env.sim.params` by
:func:`tether_env.sim.params.kernel_params`; units are SI, angles in rad.
"""
from __future__ import annotations

from typing import NamedTuple


class KernelParams(NamedTuple):
    """Plain-float parameters for the numba kernels (derived from the dataclasses)."""

    omega: float  # orbit rate w [rad/s]
    rho: float  # linear density [kg/m]
    ea: float  # axial stiffness EA [N]
    axial_damping: float  # Kelvin-Voigt damping eta [N s]
    m2: float  # subsatellite mass [kg]
    full_length: float  # L_f [m]
    element_length: float  # h = L_f / N [m]
    n_total: int  # N
    insert_length: float  # h* [m]
    remove_length: float  # h** [m]
    field_scale: float  # mu_m / R^3 [T]
    inclination: float  # [rad]
    node: float  # [rad]
    latitude_argument0: float  # [rad]
    tilted: int  # 0 non-tilted (Eqs. 21-23), 1 tilted with Earth rotation
    dipole_tilt: float  # [rad]
    dipole_ra0: float  # [rad]
    earth_rate: float  # [rad/s]
    current_limit: float  # [A]
    offset_limit: float  # [m]
    attachment_speed_limit: float  # [m/s]
    tension_limit: float  # [N]
    reel_speed_limit: float  # [m/s]
    cos_tumble: float  # cosine of the tumble angle
    integrator: int  # 0 explicit, 1 implicit (core.integrate)
    newton_tolerance: float  # [m]
    newton_max_iterations: int
    rtol: float  # step-doubling tolerance, relative to the deployed length (0: fixed steps; core.adaptive)
    atol: float  # its absolute part [m]
