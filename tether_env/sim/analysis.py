"""Small analysis helpers: analytic reference values and signal measurements.

The analytic values are those of the physics notes' section 2, written from the
parameters (not from the simulators), so that tests and the verification table compare the
simulators with something independent of them.
"""
from __future__ import annotations

import math

import numpy as np

from ..core.continuum import equilibrium_tension as equilibrium_tension_kernel
from .params import TetherParams


def equilibrium_tension(tether: TetherParams, length: float | None = None) -> float:
    """Tension at the deployer of a tether hanging on the local vertical [N] (notes 2.4).

    ``T(0) = 3 w^2 l (m2 + rho l / 2)``; 17.47 N for Table 1.
    """
    length = tether.full_length if length is None else length
    return float(equilibrium_tension_kernel(length, tether.orbit_rate, tether.subsatellite_mass, tether.linear_density))


def libration_frequencies(tether: TetherParams) -> tuple[float, float]:
    """Small-libration angular frequencies ``(sqrt(3) w, 2 w)`` [rad/s] (notes 2.1)."""
    w = tether.orbit_rate
    return math.sqrt(3.0) * w, 2.0 * w


def longitudinal_frequency(tether: TetherParams) -> float:
    """``sqrt(EA / (L (m2 + mt/3)) + 3 w^2)`` [rad/s] (notes 2.6)."""
    w = tether.orbit_rate
    return math.sqrt(tether.axial_stiffness / (tether.full_length * (tether.subsatellite_mass + tether.tether_mass / 3.0))
                     + 3.0 * w * w)


def transverse_mode_frequency(tether: TetherParams, mode: int = 1) -> float:
    """String mode with the subsatellite at the tip: ``kL tan(kL) = mt/m2``, ``omega = k c`` [rad/s].

    ``mode = 1`` is the root just above ``pi`` (the first string mode, 0.0210 rad/s for Table 1;
    the root below ``pi/2`` is the pendulum-like libration itself). ``c = sqrt(T/rho)`` with the
    mean of the tensions at the deployer and at the tip (notes 2.5).
    """
    from scipy.optimize import brentq  # optional: scipy is not a dependency of the package

    ratio = tether.tether_mass / tether.subsatellite_mass
    kl = brentq(lambda x: x * math.tan(x) - ratio, mode * math.pi + 1e-12, (mode + 0.5) * math.pi - 1e-9)
    w = tether.orbit_rate
    tip = 3.0 * w * w * tether.subsatellite_mass * tether.full_length
    c = math.sqrt(0.5 * (equilibrium_tension(tether) + tip) / tether.linear_density)
    return kl * c / tether.full_length


def crossing_period(t, x) -> float:
    """Mean period of a signal from its linearly interpolated zero crossings (mean removed)."""
    t = np.asarray(t, dtype=float)
    x = np.asarray(x, dtype=float) - np.mean(x)
    i = np.where(np.diff(np.sign(x)) != 0)[0]
    if len(i) < 3:
        raise ValueError("need at least three zero crossings to measure a period")
    tc = t[i] - x[i] * (t[i + 1] - t[i]) / (x[i + 1] - x[i])
    return 2.0 * float(np.mean(np.diff(tc)))


def spectral_peak(x, dt: float, low: float = 0.0) -> float:
    """Angular frequency [rad/s] of the largest peak above ``low`` (Hann window, 16x zero padding)."""
    x = np.asarray(x, dtype=float)
    x = (x - x.mean()) * np.hanning(len(x))
    n = 16 * len(x)
    f = np.fft.rfftfreq(n, dt) * 2.0 * np.pi
    s = np.abs(np.fft.rfft(x, n=n))
    s[f < low] = 0.0
    return float(f[np.argmax(s)])


def cost_integral(x, tau) -> float:
    """``1/2 int x^2 d(w t)``, the cost functions of Eqs. 43-46, by the trapezoid rule on the samples
    ``x`` at the nondimensional times ``tau`` [rad] (0 for fewer than two samples)."""
    x = np.asarray(x, dtype=float)
    tau = np.asarray(tau, dtype=float)
    if len(tau) < 2:
        return 0.0
    return 0.5 * float(np.sum(0.5 * (x[1:] ** 2 + x[:-1] ** 2) * np.diff(tau)))


def libration_costs(history: dict, omega: float) -> dict:
    """Cost functions of Eqs. 43-46 over a recorded history (:func:`cost_integral`, ``dt`` in ``w t``).

    ``J_phi = 1/2 int phi^2``, ``J_theta = 1/2 int theta^2``, ``J_phi_theta = J_phi + J_theta``,
    ``J_I = 1/2 int I^2`` of the ``current`` samples [A].
    """
    tau = np.asarray(history["time_s"], dtype=float) * omega
    j_phi = cost_integral(history["phi"], tau)
    j_theta = cost_integral(history["theta"], tau)
    return {"J_theta": j_theta, "J_phi": j_phi, "J_phi_theta": j_phi + j_theta,
            "J_I": cost_integral(history["current"], tau)}


def libration_history(sim, current: float = 0.3, duration: float | None = None, samples: int = 100) -> np.ndarray:
    """Advance ``sim`` for ``duration`` [s] (default one orbit) at constant ``current`` [A]; return
    ``(samples, 2)`` of ``(theta, phi)`` [rad] at equal intervals (for convergence studies)."""
    duration = duration or sim.tether.orbit_period
    out = np.empty((samples, 2))
    for k in range(samples):
        sim.advance(duration / samples, current=current)
        m = sim.measure()
        out[k] = m.theta, m.phi
    return out


def short_circuit_current(inclination_deg: float, conductivity: float = 3.5e7, diameter: float = 0.7e-3,
                          motional_field_equator: float = 0.215) -> float:
    """Ideal bare-tether current ``I_max = E_m sigma A`` [A] (Eq. 30), ``E_m = 0.215 cos i`` V/m.

    Aluminium (3.5e7 S/m), 0.7 mm diameter: 1.81 A at 51.2 deg (the paper caps it at 1.75 A).
    """
    area = math.pi * diameter**2 / 4.0
    return motional_field_equator * math.cos(math.radians(inclination_deg)) * conductivity * area
