r"""Independent plain-NumPy reference of the flexible (lumped-mass) tether model.

Written from the equations of the ``tether_env.sim.flexible`` module docstring, not from its numba
loops, and deliberately vectorized in a different way (``np.diff`` over the node positions,
``np.cross`` for the element Lorentz loads, slicing to assemble element forces on the nodes).
Nothing is imported from ``tether_env.sim.flexible``; the geomagnetic field is Eq. 20 evaluated with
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
        stretch_rate = np.einsum("ij,ij->i", e, np.diff(np.asarray(vel, dtype=float)[: n + 1], axis=0))
        stretch_rate[0] -= length[0] * reel_rate / h[0]  # eps = l/h - 1 and element 1's h moves with the reel
        strain_rate = stretch_rate / h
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


# ---------------------------------------------------------------------------------------------
# the implicit scheme (tether_env.core.implicit): one step, solved with a finite-difference Newton
# ---------------------------------------------------------------------------------------------
# Written from the equations of the ``core.implicit`` module docstring, not from its numba loops:
# the residual is assembled with ``np.diff`` / ``np.cross`` / slicing, the node masses and the
# field come from ``naive_masses`` / ``naive_field`` above, and the nonlinear system is solved by
# Newton's method with a *finite-difference* dense Jacobian and ``np.linalg.solve`` (no analytic
# derivative code is shared with the kernel), iterated until the residual stops decreasing. The
# converged root is what the kernel must reproduce to round-off.
#
#     x1 - x0 = dt (v0 + v1)/2,
#     R(x1) = (2 M / dt^2)(x1 - x0 - dt v0) - F(x0, x1) = 0,
#     F = F_el (discrete gradient) + gravity gradient (x_mid) + Coriolis (v_mid)
#         + Lorentz (x_mid, t_mid) + momentum flux on node 1 (reel active).

def _v(l, h, ea):
    return 0.5 * ea * np.maximum(l - h, 0.0) ** 2 / h


def dq_length_np(l0, l1, h, ea):
    """``(V(l1) - V(l0))/(l1 - l0)`` per element, vectorized, by slack/taut case."""
    a = l1 - h
    b = l0 - h
    c = 0.5 * ea / h
    out = np.zeros_like(l1)
    both = (a > 0) & (b > 0)
    out[both] = (c * (a + b))[both]
    only1 = (a > 0) & ~(b > 0)
    out[only1] = (c * a * a / (a - b))[only1]
    only0 = ~(a > 0) & (b > 0)
    out[only0] = (c * b * b / (b - a))[only0]
    return out


def reel_dg_np(l0, l1, h0, h1, ea, floor=1e-6):
    """Gonzalez discrete gradient ``(Q_l, Q_h)`` of ``V(l, h)`` (scalar; the formula of the docstring)."""
    lm, hm = 0.5 * (l0 + l1), 0.5 * (h0 + h1)
    e = max(lm - hm, 0.0)
    gl = ea * e / hm
    gh = 0.5 * ea * (1.0 - lm * lm / (hm * hm)) if e > 0 else 0.0
    dz = np.array([l1 - l0, h1 - h0])
    p2 = float(dz @ dz)
    if p2 <= floor * floor:
        return gl, gh
    c = (float(_v(np.array(l1), h1, ea) - _v(np.array(l0), h0, ea)) - gl * dz[0] - gh * dz[1]) / p2
    return gl + c * dz[0], gh + c * dz[1]


def servo_np(l1, h0, dt, tension_cmd, others, tether, numerics):
    """End-of-step deployer length (tension = command, reel-speed / full-length / minimum limits)."""
    h_target = l1 / (1.0 + tension_cmd / tether.axial_stiffness)
    dh = np.clip(h_target - h0, -tether.reel_speed_limit * dt, tether.reel_speed_limit * dt)
    dh = min(dh, tether.full_length - others - h0)
    h_min = 0.25 * numerics.remove_ratio * tether.full_length / numerics.n_elements
    return max(h0 + dh, h_min)


class StepModel:
    """Residual, works and solution of one implicit step (all arrays rows 0..n, row 0 attachment)."""

    def __init__(self, pos, vel, natural, n, dt, t0, s1, current, tension_cmd, tether, numerics):
        self.x0 = np.array(pos[: n + 1], dtype=float)
        self.v0 = np.array(vel[: n + 1], dtype=float)
        self.h = np.array(natural[: n + 1], dtype=float)
        self.n, self.dt, self.current, self.tc = n, dt, current, tension_cmd
        self.tether, self.numerics = tether, numerics
        self.s1 = np.array(s1, dtype=float)
        self.w = math.sqrt(tether.mu_earth / tether.orbit_radius ** 3)
        self.B = naive_field(t0 + 0.5 * dt, tether)
        self.m0 = naive_masses(self.h, n, tether)
        self.d0 = np.diff(self.x0, axis=0)
        self.l0 = np.linalg.norm(self.d0, axis=1)
        self.reel = tension_cmd >= 0.0
        self.others = float(self.h[2:].sum())

    def parts(self, x1free):
        """Everything at the iterate ``x1`` (free nodes 1..n as an (n, 3) array)."""
        t, ea, rho = self.tether, self.tether.axial_stiffness, self.tether.linear_density
        x1 = np.vstack([self.s1[None, :], x1free])
        d1 = np.diff(x1, axis=0)
        l1 = np.linalg.norm(d1, axis=1)
        hh = self.h[1:].copy()
        s = dq_length_np(self.l0, l1, hh, ea)
        h1e = self.h[1]
        qh = 0.0
        if self.reel:
            h1e = servo_np(l1[0], self.h[1], self.dt, self.tc, self.others, t, self.numerics)
            s[0], qh = reel_dg_np(self.l0[0], l1[0], self.h[1], h1e, ea)
        s_el = s.copy()
        eta = t.axial_damping
        if eta > 0:
            h_end = hh.copy()
            h_end[0] = h1e
            sd = np.where(s > 0, eta * (l1 / h_end - self.l0 / hh) / self.dt, 0.0)  # the step's strain rate
            s = np.where(s > 0, np.maximum(s + sd, 0.0), s)
        G = s[:, None] * (self.d0 + d1) / (self.l0 + l1)[:, None]  # element pulls its ends together
        n = self.n
        F = np.zeros((n + 1, 3))
        F[1:] -= G
        F[:-1] += G
        dmid = 0.5 * (self.d0 + d1)
        lor_el = self.current * np.cross(dmid, self.B[None, :])
        FL = np.zeros((n + 1, 3))
        FL[1:] += 0.5 * lor_el
        FL[:-1] += 0.5 * lor_el
        FL[1] += FL[0]
        FL[0] = 0.0
        m = self.m0.copy()
        m[1] += 0.5 * rho * (h1e - self.h[1])  # step-mean mass of node 1
        xm = 0.5 * (self.x0 + x1)
        vm = (x1 - self.x0) / self.dt
        w = self.w
        Fgg = m[:, None] * w * w * np.stack([3 * xm[:, 0], 0 * xm[:, 0], -xm[:, 2]], axis=1)
        Fcor = -2.0 * m[:, None] * np.cross(np.array([0.0, 0.0, w])[None, :], vm)
        Fflux = np.zeros((n + 1, 3))
        if self.reel:
            r = (h1e - self.h[1]) / self.dt
            Fflux[1] = -0.5 * rho * r * r * dmid[0] / np.linalg.norm(dmid[0])
        Ftot = F + FL + Fgg + Fcor + Fflux
        R = (2.0 * m[:, None] / self.dt ** 2) * (x1 - self.x0 - self.dt * self.v0) - Ftot
        return dict(x1=x1, R=R[1:], G=G, FL=FL, Fflux=Fflux, h1e=h1e, qh=qh, s=s, s_el=s_el, l1=l1, m=m)

    def residual(self, x1free):
        return self.parts(x1free)["R"].ravel()

    def solve(self, max_iter=60, fd=1e-6):
        """Newton with a central finite-difference Jacobian until the residual stops decreasing."""
        n = self.n
        x = (self.x0[1:] + self.dt * self.v0[1:]).copy()
        best = None
        for _ in range(max_iter):
            r = self.residual(x)
            nr = np.linalg.norm(r)
            if best is not None and nr >= best[0] * 0.999 and nr < 1e-6:
                break
            if best is None or nr < best[0]:
                best = (nr, x.copy())
            J = np.empty((3 * n, 3 * n))
            xf = x.ravel()
            for k in range(3 * n):
                e = np.zeros(3 * n)
                e[k] = fd
                J[:, k] = (self.residual((xf + e).reshape(n, 3)) - self.residual((xf - e).reshape(n, 3))) / (2 * fd)
            dx = np.linalg.solve(J, -r)
            lam = 1.0
            while lam > 1e-3 and np.linalg.norm(self.residual(x + lam * dx.reshape(n, 3))) > (1 - 1e-4 * lam) * nr \
                    and nr > 1e-6:
                lam *= 0.5
            x = x + lam * dx.reshape(n, 3)
        return best[1]

    def commit(self, x1free):
        """End state and works booked by the step: returns a dict like the kernel's effects."""
        p = self.parts(x1free)
        x1 = p["x1"]
        dx = x1 - self.x0
        v1 = 2.0 * dx / self.dt - self.v0
        v1[0] = (self.s1 - self.x0[0]) / self.dt
        w_l = float(np.sum(p["FL"][1:] * dx[1:]))
        w_att = float(-p["G"][0] @ (self.s1 - self.x0[0]))
        w_reel = 0.0
        natural = self.h.copy()
        if self.reel:
            dh = p["h1e"] - self.h[1]
            w_reel += p["qh"] * dh + float(p["Fflux"][1] @ dx[1])
            rho = self.tether.linear_density
            w2 = self.w ** 2
            u0 = -0.5 * w2 * (3 * self.x0[1, 0] ** 2 - self.x0[1, 2] ** 2)
            u1 = -0.5 * w2 * (3 * x1[1, 0] ** 2 - x1[1, 2] ** 2)
            w_reel += rho * dh * (0.25 * (self.v0[1] @ self.v0[1] + v1[1] @ v1[1]) + 0.5 * (u0 + u1))
            natural[1] = p["h1e"]
        w_damp = float(-np.sum((p["s"] - p["s_el"]) * (p["l1"] - self.l0)))
        return dict(pos=x1, vel=v1, natural=natural, w_lorentz=w_l, w_attach=w_att, w_reel=w_reel,
                    w_damping=w_damp, reel_rate=(natural[1] - self.h[1]) / self.dt)


def naive_implicit_step(pos, vel, natural, n, dt, t0, s1, current, tension_cmd, tether, numerics):
    """One implicit step in NumPy; ``s1`` is the attachment position at ``t0 + dt``."""
    model = StepModel(pos, vel, natural, n, dt, t0, s1, current, tension_cmd, tether, numerics)
    return model.commit(model.solve())
