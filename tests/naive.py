r"""Independent plain-NumPy reference of the flexible (lumped-mass) tether model.

Written from the equations of the ``tether_env.flexible`` module docstring, not from its numba
loops, and deliberately vectorized in a different way (``np.diff`` over the node positions,
``np.cross`` for the element Lorentz loads, slicing to assemble element forces on the nodes).
Nothing is imported from ``tether_env.flexible``; the geomagnetic field is Eq. 20 evaluated with
explicit rotation matrices (which reduces to Eqs. 21-23 for zero tilt).

Model (nodes ``0..n``, node 0 the prescribed attachment point, element ``j`` joins ``j-1`` and ``j``)::

    m_j a_j = T_{j+1} e_{j+1} - T_j e_j + m_j w^2 (3 x_j, 0, -z_j) - 2 m_j w k x v_j
              + I (d_j x B)/2 + I (d_{j+1} x B)/2          (element 1 wholly on node 1)
              - (rho/2) rate^2 e_1                        (node 1 only)
    T_j = EA max(|d_j|/h_j - 1, 0),  d_j = r_j - r_{j-1},  e_j = d_j/|d_j|
    m_1 = rho (h_1 + h_2/2),  m_j = rho (h_j + h_{j+1})/2,  m_n = m2 + rho h_n/2  (n = 1: m2 + rho h_1)
"""
from __future__ import annotations

import math

import numpy as np


# ---------------------------------------------------------------------------------------------
# geomagnetic field: Eq. 20 in inertial axes, projected on the orbital frame
# ---------------------------------------------------------------------------------------------
def _rot1(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def _rot3(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def naive_field(time_s, tether):
    """Field at the mother satellite in the orbital frame ``(i radial, j along-track, k normal)`` [T].

    ``B = (mu_m/R^3) [u_m - 3 (u_m . u_r) u_r]`` with ``u_m`` the boreal-pole axis: along the
    Earth's axis for the non-tilted dipole (Eqs. 21-23), tilted by ``b`` and turning with the
    Earth (right ascension ``a_m0 + w_E t``) otherwise.
    """
    w = math.sqrt(tether.mu_earth / tether.orbit_radius**3)
    b0 = tether.dipole_strength / tether.orbit_radius**3
    u = math.radians(tether.initial_latitude_argument_deg) + w * time_s
    inc = math.radians(tether.inclination_deg)
    node = math.radians(tether.node_deg)
    frame = _rot3(node) @ _rot1(inc) @ _rot3(u)  # columns: orbital axes in inertial axes
    if tether.dipole == "tilted":
        b = math.radians(tether.dipole_tilt_deg)
        a_m = math.radians(tether.dipole_right_ascension_deg) + tether.earth_rotation_rate * time_s
        u_m = np.array([math.sin(b) * math.cos(a_m), math.sin(b) * math.sin(a_m), math.cos(b)])
    else:
        u_m = np.array([0.0, 0.0, 1.0])
    u_r = frame[:, 0]
    return frame.T @ (b0 * (u_m - 3.0 * np.dot(u_m, u_r) * u_r))


# ---------------------------------------------------------------------------------------------
# lumped model
# ---------------------------------------------------------------------------------------------
def naive_masses(natural, n, tether):
    """Node masses ``(n+1,)`` [kg], entry 0 zero (attachment)."""
    rho = tether.linear_density
    h = np.asarray(natural, dtype=float)[1:n + 1]  # h_1..h_n
    m = np.zeros(n + 1)
    # each element gives half its mass to each end ...
    m[1:] += 0.5 * rho * h
    m[:-1] += 0.5 * rho * h
    # ... except element 1, lumped wholly at node 1 (the attachment has no degree of freedom)
    m[1] += m[0]
    m[0] = 0.0
    m[n] += tether.subsatellite_mass
    return m


def _elements(pos, natural, n, tether):
    """Element vectors ``d (n, 3)``, lengths ``(n,)`` and tensions ``(n,)`` for elements 1..n."""
    r = np.asarray(pos, dtype=float)[: n + 1]
    d = np.diff(r, axis=0)
    length = np.linalg.norm(d, axis=1)
    h = np.asarray(natural, dtype=float)[1:n + 1]
    tension = tether.axial_stiffness * np.maximum(length / h - 1.0, 0.0)
    return d, length, tension


def naive_forces(pos, natural, n, current, field, reel_rate, tether, vel=None):
    """Node forces ``(n+1, 3)`` [N] (all but Coriolis); row 0 zero.

    With ``vel`` and ``tether.axial_damping > 0`` the taut elements add the Kelvin-Voigt term
    ``eta * d(eps)/dt``, the total kept >= 0.
    """
    r = np.asarray(pos, dtype=float)[: n + 1]
    w = math.sqrt(tether.mu_earth / tether.orbit_radius**3)
    m = naive_masses(natural, n, tether)
    d, length, tension = _elements(pos, natural, n, tether)
    safe = np.where(length > 0.0, length, 1.0)
    e = np.where((length > 0.0)[:, None], d / safe[:, None], 0.0)  # unit tangents e_1..e_n
    if vel is not None and tether.axial_damping > 0.0:
        h = np.asarray(natural, dtype=float)[1:n + 1]
        strain_rate = np.einsum("ij,ij->i", e, np.diff(np.asarray(vel, dtype=float)[: n + 1], axis=0)) / h
        taut = tension > 0.0
        tension = np.where(taut, np.maximum(tension + tether.axial_damping * strain_rate, 0.0), 0.0)
    te = tension[:, None] * e  # T_j e_j
    force = np.zeros((n + 1, 3))
    # tension: node j gets T_{j+1} e_{j+1} - T_j e_j
    force[1:] -= te
    force[:-1] += te
    # gravity gradient
    force[:, 0] += 3.0 * w * w * m * r[:, 0]
    force[:, 2] -= w * w * m * r[:, 2]
    # Lorentz: I d_j x B, half to each end node, element 1 all on node 1
    lor = current * np.cross(d, np.asarray(field, dtype=float)[None, :])
    force[1:] += 0.5 * lor
    force[:-1] += 0.5 * lor
    force[1] += 0.5 * lor[0]  # the half that would have gone to the attachment
    # reel momentum flux on node 1
    force[1] -= 0.5 * tether.linear_density * reel_rate**2 * e[0]
    force[0] = 0.0
    return force, m


def naive_accelerations(pos, natural, n, current, time_s, reel_rate, tether, vel=None):
    """Accelerations ``(n+1, 3)`` without Coriolis [m/s^2]; row 0 zero."""
    force, m = naive_forces(pos, natural, n, current, naive_field(time_s, tether), reel_rate, tether, vel)
    acc = np.zeros_like(force)
    acc[1:] = force[1:] / m[1:, None]
    return acc


def naive_rhs(pos, vel, natural, n, current, time_s, reel_rate, tether, numerics=None):
    """Right-hand side ``(dpos, dvel)``, each ``(n+1, 3)``, row 0 zero (attachment prescribed)."""
    w = math.sqrt(tether.mu_earth / tether.orbit_radius**3)
    v = np.asarray(vel, dtype=float)[: n + 1]
    acc = naive_accelerations(pos, natural, n, current, time_s, reel_rate, tether, vel)
    omega = np.array([0.0, 0.0, w])
    dvel = acc - 2.0 * np.cross(omega[None, :], v)
    dpos = v.copy()
    dpos[0] = 0.0
    dvel[0] = 0.0
    return dpos, dvel


def naive_jacobi(pos, vel, natural, n, tether, numerics=None):
    """Discrete Jacobi integral [J] (physics notes 2.3, lumped masses).

    ``J = sum 1/2 m_j |v_j|^2 - (w^2/2) sum m_j (3 x_j^2 - z_j^2) + sum 1/2 EA h_j eps_j^2 [eps_j > 0]``.
    """
    w = math.sqrt(tether.mu_earth / tether.orbit_radius**3)
    r = np.asarray(pos, dtype=float)[: n + 1]
    v = np.asarray(vel, dtype=float)[: n + 1]
    m = naive_masses(natural, n, tether)
    kinetic = 0.5 * np.dot(m, np.einsum("ij,ij->i", v, v))
    potential = -0.5 * w * w * np.dot(m, 3.0 * r[:, 0] ** 2 - r[:, 2] ** 2)
    _, length, _ = _elements(pos, natural, n, tether)
    h = np.asarray(natural, dtype=float)[1:n + 1]
    eps = np.maximum(length / h - 1.0, 0.0)
    elastic = 0.5 * tether.axial_stiffness * np.dot(h, eps * eps)
    return float(kinetic + potential + elastic)


def coriolis_flow(pos, vel, dt, w):
    """Exact flow of ``r' = v, v' = -2 w k x v`` for ``dt`` (rotation of the in-plane velocity)."""
    big = 2.0 * w
    c, s = math.cos(big * dt), math.sin(big * dt)
    # velocity: v(t) = R(-2 w t) v0 in the x-y plane
    rot = np.array([[c, s], [-s, c]])
    # position: integral of the rotation, (1/2w) [[sin, 1 - cos], [-(1 - cos), sin]]
    integ = np.array([[s, 1.0 - c], [-(1.0 - c), s]]) / big
    new_pos = pos.copy()
    new_vel = vel.copy()
    new_pos[:, :2] += vel[:, :2] @ integ.T
    new_pos[:, 2] += vel[:, 2] * dt
    new_vel[:, :2] = vel[:, :2] @ rot.T
    return new_pos, new_vel


def naive_step(pos, vel, natural, n, dt, current, time_s, tether, numerics=None):
    """One Strang step (half kick, exact drift + Coriolis, half kick), locked reel, fixed attachment.

    Returns new ``(pos, vel)`` of shape ``(n+1, 3)``; row 0 (attachment) is kept as given, its
    velocity set to zero (fixed attachment).
    """
    w = math.sqrt(tether.mu_earth / tether.orbit_radius**3)
    p = np.array(pos[: n + 1], dtype=float)
    v = np.array(vel[: n + 1], dtype=float)
    v[0] = 0.0
    v[1:] += 0.5 * dt * naive_accelerations(p, natural, n, current, time_s, 0.0, tether)[1:]
    p1, v1 = coriolis_flow(p[1:], v[1:], dt, w)
    p[1:] = p1
    v[1:] = v1
    v[1:] += 0.5 * dt * naive_accelerations(p, natural, n, current, time_s + dt, 0.0, tether)[1:]
    return p, v
