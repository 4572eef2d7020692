"""The numba continuum kernels and the explicit integrator against the plain-NumPy reference ``tether_env/sim/numpy_reference.py``
(the implicit integrator's step is checked in ``tests/test_implicit.py``)."""
from __future__ import annotations

import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(__file__))

from tether_env.sim.numpy_reference import naive_jacobi, naive_rhs, naive_step  # noqa: E402

from tether_env.sim import flexible  # noqa: E402
from tether_env.core import continuum  # noqa: E402
from tether_env.core.state import AUX_SIZE, FlexibleState, new_work  # noqa: E402
from tether_env.sim.params import InitialConditions, NumericsParams, TetherParams, kernel_params  # noqa: E402

RTOL_RHS = 1e-12
RTOL_TRAJ = 1e-9

# largest relative differences seen, reported at the end of the module's tests


def rel(a, b):
    ref = np.linalg.norm(b)
    return float(np.linalg.norm(np.asarray(a) - np.asarray(b)) / (ref if ref > 0 else 1.0))


def random_state(rng, tether, numerics, n):
    """A perturbed straight stretched tether with ``n`` deployed elements; some elements slack."""
    N = numerics.n_elements
    h = tether.full_length / N
    # a length that gives n elements (deployer element between h** and h + h**)
    length = (n - 1) * h + rng.uniform(0.6, 1.4) * h
    length = min(length, tether.full_length)
    ic = InitialConditions(theta=rng.uniform(-0.5, 0.5), theta_rate=rng.uniform(-0.3, 0.3),
                           phi=rng.uniform(-0.5, 0.5), phi_rate=rng.uniform(-0.3, 0.3),
                           length_ratio=length / tether.full_length, length_ratio_rate=rng.uniform(-0.5, 0.5))
    pos, vel, natural, n0, rate = flexible.straight_tether_state(tether, numerics, ic)
    assert n0 == n, (n0, n)
    pos = pos.copy()
    vel = vel.copy()
    # random offsets of the attachment and the nodes (a few m transverse, some strain changes)
    pos[0, 1:] = rng.uniform(-10.0, 10.0, 2)
    scale = 10.0 ** rng.uniform(-2.0, 0.5)  # from 1 cm (mostly taut) to 3 m (many slack)
    pos[1:n + 1] += rng.normal(0.0, scale, (n, 3))
    vel[1:n + 1] += rng.normal(0.0, 0.5, (n, 3))
    # make some elements slack: compress them by shortening their natural length's span
    n_slack = rng.integers(0, max(1, n // 3) + 1)
    for j in rng.choice(np.arange(1, n + 1), size=min(n_slack, n), replace=False):
        natural[j] *= 1.0 + rng.uniform(0.002, 0.02)  # longer natural length -> compressed element
    return pos, vel, natural, n, rate


def containers(pos, vel, natural, n, N):
    """The kernels' state and work containers around the arrays of a state with ``n`` elements."""
    return FlexibleState(pos, vel, natural, np.array([n], dtype=np.int64), np.zeros(AUX_SIZE)), new_work(N)


def kernel_rhs(pos, vel, natural, n, current, time_s, reel_rate, kp, N):
    dpos = np.zeros((N + 1, 3))
    dvel = np.zeros((N + 1, 3))
    state, work = containers(pos, vel, natural, n, N)
    continuum.flexible_rhs(state, work, kp, current, time_s, reel_rate, dpos, dvel)
    return dpos[: n + 1], dvel[: n + 1], work.tension[1: n + 1]


CONFIGS = [(N, dipole, 0.0) for N in (45, 7) for dipole in ("nontilted", "tilted")] + [(45, "nontilted", 3000.0)]


@pytest.mark.parametrize("N,dipole,damping", CONFIGS)
def test_rhs_matches_naive(N, dipole, damping):
    rng = np.random.default_rng(1000 * N + (dipole == "tilted"))
    tether = TetherParams(dipole=dipole, axial_damping=damping)
    numerics = NumericsParams(n_elements=N)
    kp = kernel_params(tether, numerics)
    ns = sorted({1, 2, 3, N - 1, N} | set(int(k) for k in rng.integers(1, N + 1, 6)))
    n_slack_total = 0
    for n in ns:
        for _ in range(3):
            pos, vel, natural, n, _ = random_state(rng, tether, numerics, n)
            current = rng.uniform(-1.75, 1.75)
            time_s = rng.uniform(0.0, 6.0e4)
            reel_rate = rng.choice([0.0, rng.uniform(-50.0, 50.0)])
            dpos, dvel, tension = kernel_rhs(pos, vel, natural, n, current, time_s, reel_rate, kp, N)
            rdpos, rdvel = naive_rhs(pos, vel, natural, n, current, time_s, reel_rate, tether, numerics)
            assert rdpos.shape == rdvel.shape == (n + 1, 3)
            assert np.all(rdpos[0] == 0.0) and np.all(rdvel[0] == 0.0)
            e_pos, e_vel = rel(dpos, rdpos), rel(dvel, rdvel)
            assert e_pos <= RTOL_RHS, (n, e_pos)
            assert e_vel <= RTOL_RHS, (n, e_vel)
            n_slack_total += int(np.sum(tension == 0.0))
    assert n_slack_total > 0  # the max(., 0) branch was exercised


def test_rhs_terms_isolated():
    """Each term alone (tension / gravity / Lorentz / flux) agrees, so no error hides behind another."""
    rng = np.random.default_rng(7)
    N = 7
    numerics = NumericsParams(n_elements=N)
    for tether in (TetherParams(), TetherParams(dipole="tilted", axial_stiffness=1.0, linear_density=1e-3)):
        kp = kernel_params(tether, numerics)
        for n in (1, 2, N):
            pos, vel, natural, n, _ = random_state(rng, tether, numerics, n)
            for current, reel in ((0.0, 0.0), (1.5, 0.0), (0.0, 30.0), (-1.2, -20.0)):
                dpos, dvel, _ = kernel_rhs(pos, vel, natural, n, current, 1234.5, reel, kp, N)
                rdpos, rdvel = naive_rhs(pos, vel, natural, n, current, 1234.5, reel, tether, numerics)
                assert rel(dvel, rdvel) <= RTOL_RHS
                # Lorentz and flux contributions by difference
                if current != 0.0 or reel != 0.0:
                    d0 = kernel_rhs(pos, vel, natural, n, 0.0, 1234.5, 0.0, kp, N)[1]
                    r0 = naive_rhs(pos, vel, natural, n, 0.0, 1234.5, 0.0, tether, numerics)[1]
                    assert rel(dvel - d0, rdvel - r0) <= 1e-9


def test_resultant_lorentz_force():
    """Sum over nodes of m_j (a_j with current - a_j without) = I (r_n - s0) x B (module docstring)."""
    from tether_env.sim.numpy_reference import naive_field, naive_masses

    rng = np.random.default_rng(3)
    tether = TetherParams(dipole="tilted")
    numerics = NumericsParams(n_elements=45)
    kp = kernel_params(tether, numerics)
    for n in (1, 2, 20, 45):
        pos, vel, natural, n, _ = random_state(rng, tether, numerics, n)
        d1 = kernel_rhs(pos, vel, natural, n, 1.3, 500.0, 0.0, kp, 45)[1]
        d0 = kernel_rhs(pos, vel, natural, n, 0.0, 500.0, 0.0, kp, 45)[1]
        m = naive_masses(natural, n, tether)
        total = (m[:, None] * (d1 - d0)).sum(axis=0)
        expect = 1.3 * np.cross(pos[n] - pos[0], naive_field(500.0, tether))
        assert rel(total, expect) < 1e-9


@pytest.mark.parametrize("N", [45, 7])
def test_jacobi_matches_naive(N):
    rng = np.random.default_rng(N)
    tether = TetherParams()
    numerics = NumericsParams(n_elements=N)
    kp = kernel_params(tether, numerics)
    mass = np.zeros(N + 1)
    for n in sorted({1, 2, N // 2, N}):
        for _ in range(3):
            pos, vel, natural, n, _ = random_state(rng, tether, numerics, n)
            j_kernel = continuum.jacobi_integral(*containers(pos, vel, natural, n, N), kp)
            j_ref = naive_jacobi(pos, vel, natural, n, tether, numerics)
            e = abs(j_kernel - j_ref) / abs(j_ref)
            assert e <= RTOL_RHS, (n, j_kernel, j_ref)
            # kernel node masses sum to the whole deployed tether plus m2
            continuum.node_masses(natural, n, kp, mass)
            assert math.isclose(mass[1:n + 1].sum(), tether.subsatellite_mass + tether.linear_density
                                * natural[1:n + 1].sum(), rel_tol=1e-14)


def _trajectory_errors(tether, pos_noise, vel_noise, n_steps, seed=11):
    sim = flexible.FlexibleSimulator(tether=tether, numerics=NumericsParams(integrator="explicit"),
                                     initial=InitialConditions.from_degrees(theta_deg=5.0, phi_deg=8.0))
    n = sim.n_deployed
    rng = np.random.default_rng(seed)
    pos = sim.node_positions()
    vel = sim.node_velocities()
    pos[1:] += rng.normal(0.0, pos_noise, (n, 3))
    vel[1:] += rng.normal(0.0, vel_noise, (n, 3))
    sim.set_nodes(pos, vel)
    natural = sim.state.natural.copy()
    dt = sim.dt
    st = sim.advance(n_steps * dt, current=1.0)
    assert st.ok and sim.n_deployed == n
    assert math.isclose(sim.time_s, n_steps * dt, rel_tol=1e-12)
    p, v = pos.copy(), vel.copy()
    for k in range(n_steps):
        p, v = naive_step(p, v, natural, n, dt, 1.0, k * dt, tether, sim.numerics)
    e_pos = rel(sim.node_positions(), p)
    e_vel = rel(sim.node_velocities(), v)
    return e_pos, e_vel, sim


@pytest.mark.parametrize("dipole", ["nontilted", "tilted"])
def test_trajectory_matches_naive(dipole):
    """200 steps of FlexibleSimulator.advance (reel locked, 1 A) against repeated naive_step.

    The state is a taut tether with 5 cm / 5 cm/s random perturbations. (With slack elements the
    snapping dynamics is chaotic: a 1-ulp difference grows by ~1e3 every 100 steps, so round-off
    alone separates the two codes; that case is checked over a few steps only, below.)
    """
    e_pos, e_vel, sim = _trajectory_errors(TetherParams(dipole=dipole), 0.05, 0.05, 200)
    assert np.all(sim.element_tensions() > 0.0)
    assert e_pos <= RTOL_TRAJ
    assert e_vel <= RTOL_TRAJ


def test_trajectory_with_slack_elements_short():
    e_pos, e_vel, sim = _trajectory_errors(TetherParams(), 0.5, 0.3, 40)
    assert np.any(sim.element_tensions() == 0.0)
    assert e_pos <= RTOL_TRAJ
    assert e_vel <= RTOL_TRAJ
