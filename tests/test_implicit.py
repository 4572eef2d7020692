"""The implicit integrator (tether_env.core.implicit): against the NumPy reference, budget, semantics."""
from __future__ import annotations

import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(__file__))

from tether_env.sim.numpy_reference import naive_implicit_step  # noqa: E402

from tether_env import InitialConditions, NumericsParams, task  # noqa: E402
from tether_env.core import implicit as im  # noqa: E402
from tether_env.core.state import (  # noqa: E402
    AUX_TENSION_VALID, AUX_TIME, AUX_W_ATTACH, AUX_W_DAMPING, AUX_W_EVENTS, AUX_W_LORENTZ, AUX_W_REEL, K_D0, K_L0,
    K_X1, SV_BACKTRACKS, SV_FAILS, SV_ITERS, SV_MAX_SEEN, SV_STEPS, FlexibleState, new_work,
)
from tether_env.sim.flexible import FlexibleSimulator  # noqa: E402
from tether_env.sim.simulation import STATUS_MESSAGES, STATUS_OK  # noqa: E402
from tether_env.core.status import STATUS_NEWTON  # noqa: E402

TASK = task("stationkeeping")
IMPLICIT = TASK.numerics  # the default integrator
EXPLICIT = TASK.numerics.replace(integrator="explicit")


def test_implicit_is_the_default_with_a_one_second_step():
    sim = FlexibleSimulator(TASK.tether, NumericsParams(), TASK.initial)
    assert sim.kp.integrator == 1 and sim.dt == 1.0
    assert FlexibleSimulator(TASK.tether, EXPLICIT, TASK.initial).dt == pytest.approx(1 / 33)
    with pytest.raises(ValueError, match="integrator"):
        NumericsParams(integrator="rk4")
    with pytest.raises(ValueError, match="newton_tolerance"):
        NumericsParams(newton_tolerance=0.0)


def _state(kind, seed=0):
    """A simulator in a given regime, plus the controls of the step to test."""
    tether = TASK.tether
    initial = TASK.initial
    controls = dict(current=0.8, tension=-1.0, vy=2.0, vz=-1.5)
    if kind == "damped":
        tether = tether.replace(axial_damping=1000.0)
    if kind == "short":
        initial = InitialConditions.from_degrees(phi_deg=10.0, length_ratio=0.03)
    sim = FlexibleSimulator(tether, IMPLICIT, initial)
    rng = np.random.default_rng(seed)
    warm = {"smooth": 200, "violent": 400, "reel": 150, "reel_saturated": 150, "damped": 200, "short": 100}[kind]
    for _ in range(warm):
        a = rng.uniform(-1, 1, 3)
        if kind == "violent":
            sim.advance(1.0, 1.75 * a[0], None, (5 * a[1], 5 * a[2]))
        elif kind.startswith("reel"):
            sim.advance(1.0, 0.5, 15.0 + 5.0 * a[0], (a[1], a[2]))
        else:
            sim.advance(1.0, 0.5 * a[0], None, (0.5 * a[1], 0.5 * a[2]))
    if kind == "reel":
        controls.update(tension=19.0)
    if kind == "reel_saturated":
        controls.update(tension=150.0)  # needs more than v_max dt of reel-in: the speed limit binds
    if kind == "short":
        controls.update(tension=2.0)
    if kind == "violent":
        controls.update(current=-1.7, vy=-5.0, vz=5.0)
    return sim, controls


CASES = ("smooth", "violent", "reel", "reel_saturated", "damped", "short")


@pytest.mark.parametrize("kind", CASES)
def test_one_step_equals_numpy_reference(kind):
    """The kernel's step equals the finite-difference-Newton NumPy reference to round-off."""
    sim, c = _state(kind)
    n = sim.n_deployed
    dt = 0.9
    s = sim.state
    t0 = sim.time_s
    s1 = np.array([s.pos[0, 0], s.pos[0, 1] + c["vy"] * dt, s.pos[0, 2] + c["vz"] * dt])
    ref = naive_implicit_step(s.pos, s.vel, s.natural, n, dt, t0, s1, c["current"], c["tension"], sim.tether,
                              sim.numerics)
    pos, vel, nat, aux = s.pos.copy(), s.vel.copy(), s.natural.copy(), np.zeros_like(s.aux)
    work = new_work(sim.numerics.n_elements)
    kp = sim.kp._replace(newton_tolerance=1e-11, newton_max_iterations=40)
    state = FlexibleState(pos, vel, nat, np.array([n], dtype=np.int64), aux)
    ok, rate = im.implicit_step(state, work, kp, dt, t0, s1[1], s1[2], c["current"], c["tension"])
    assert ok
    vel[0] = (s1 - s.pos[0]) / dt
    # positions agree to 1e-13 .. 1e-11 m (of 2e4 m), velocities to 1e-12 .. 1e-10 m/s
    assert np.abs(pos[: n + 1] - ref["pos"]).max() <= 1e-10
    assert np.abs(vel[: n + 1] - ref["vel"]).max() <= 1e-9
    assert nat[1] == pytest.approx(ref["natural"][1], rel=1e-13, abs=1e-10)
    assert rate == pytest.approx(ref["reel_rate"], abs=1e-9)
    for key, slot in (("w_lorentz", AUX_W_LORENTZ), ("w_attach", AUX_W_ATTACH), ("w_reel", AUX_W_REEL),
                      ("w_damping", AUX_W_DAMPING)):
        assert aux[slot] == pytest.approx(ref[key], rel=1e-10, abs=1e-9), key


@pytest.mark.parametrize("kind", CASES)
def test_step_closes_energy_budget(kind):
    """``J(t1) - J(t0)`` equals the booked works to the Newton tolerance, in every regime."""
    sim, c = _state(kind)
    e0 = sim.energy()
    w0 = sim.state.aux.copy()
    ten = None if c["tension"] < 0 else c["tension"]
    sim.advance(1.0, c["current"], ten, (c["vy"], c["vz"]))
    dw = sim.state.aux - w0
    works = dw[AUX_W_LORENTZ] + dw[AUX_W_ATTACH] + dw[AUX_W_REEL] + dw[AUX_W_DAMPING] + dw[AUX_W_EVENTS]
    assert sim.energy() - e0 == pytest.approx(works, abs=1e-5)


def test_quadratic_newton_convergence():
    """The analytic block Jacobian gives quadratic convergence: |dx_{k+1}| <= C |dx_k|^2.

    Violent regime (slack elements): once in the basin, the last updates contract quadratically.
    Smooth regime: two iterations per step at the default 1e-8 m tolerance.
    """
    from tether_env.core.continuum import node_masses
    from tether_env.core.field import field_at_time

    sim, c = _state("violent")
    s, kp, wk, mass = sim.state, sim.kp, sim.work.newton, sim.work.mass
    pos, vel, nat, n = s.pos, s.vel, s.natural, sim.n_deployed
    dt = 1.0
    bx, by, bz = field_at_time(sim.time_s + 0.5 * dt, kp)
    node_masses(nat, n, kp, mass)
    wk[0, K_X1:K_X1 + 3] = pos[0]
    d0 = np.diff(pos[: n + 1], axis=0)
    wk[1:n + 1, K_D0:K_D0 + 3] = d0
    wk[1:n + 1, K_L0] = np.linalg.norm(d0, axis=1)
    wk[1:n + 1, K_X1:K_X1 + 3] = pos[1:n + 1] + dt * vel[1:n + 1]
    d = []
    for _ in range(12):
        im._newton_pass(pos, vel, nat, n, dt, c["current"], bx, by, bz, -1.0, 0.0, mass[1], kp, mass, wk)
        d.append(im._back_substitute(n, wk))
    d = np.array(d)
    k = int(np.argmax(d < 1e-3))  # first update inside the basin
    assert d[k + 1] <= 10.0 * d[k] ** 2 + 1e-11
    assert d[-1] < 1e-10
    fresh = FlexibleSimulator(TASK.tether, IMPLICIT, TASK.initial)
    fresh.advance(200.0, 0.5)
    stats = fresh.work.solver
    assert stats[SV_ITERS] / stats[SV_STEPS] == 2.0 and stats[SV_MAX_SEEN] == 2


def test_reel_locked_first_newton_step_is_taken_whole():
    """With the reel locked and the attachment moving at every step (the wave-absorbing law at 1 s
    decisions), the first Newton step raises the residual in most steps; it is taken whole, not
    halved: no backtracking pass (the halving took 242 here), and fewer passes a step. The solution
    itself is checked against the NumPy reference in the "violent" case above (attachment moving,
    reel locked)."""
    from tether_env.env.libration import make_env

    env = make_env("stationkeeping", control_dt=1.0).unwrapped
    env.reset(seed=3)
    rng = np.random.default_rng(0)
    for _ in range(300):
        env.step(rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32))
    stats = env.sim.work.solver
    assert stats[SV_STEPS] == 300 and stats[SV_FAILS] == 0
    assert stats[SV_BACKTRACKS] <= 3  # from 0.86 a step with the first step halved
    assert (stats[SV_ITERS] + stats[SV_BACKTRACKS]) / stats[SV_STEPS] < 4.6


def test_semantics_like_explicit_integrator():
    """Attachment limit logic, locked reel, status codes, time bookkeeping as the explicit integrator."""
    sim = FlexibleSimulator(TASK.tether, IMPLICIT, TASK.initial)
    ex = FlexibleSimulator(TASK.tether, EXPLICIT, TASK.initial)
    for s in (sim, ex):
        s.advance(3.0, 0.0, None, (5.0, -5.0))  # hits the 10 m offset limit after 2 s
        st = s.advance(2.0, 0.0, None, (5.0, -5.0))
        assert st.ok and st.code == STATUS_OK
    assert np.allclose(sim.state.pos[0], ex.state.pos[0])
    assert sim.state.pos[0, 1] == 10.0 and sim.state.pos[0, 2] == -10.0
    assert sim.state.vel[0, 1] == 0.0 and sim.time_s == pytest.approx(5.0)
    assert sim.state.natural[1] == ex.state.natural[1]  # locked reel


def test_failure_restores_state():
    """A NaN current makes every solve fail: the Newton status (its own reason, not a non-finite state) and
    the state of the call's start, which is finite."""
    sim = FlexibleSimulator(TASK.tether, IMPLICIT, TASK.initial)
    sim.advance(5.0, 0.5)
    pos, vel, t = sim.state.pos.copy(), sim.state.vel.copy(), sim.time_s
    status, _ = im.advance_implicit(sim.state, sim.work, sim.kp, 3, 1.0, float("nan"), -1.0, 0.0, 0.0)
    assert status == STATUS_NEWTON and "Newton" in STATUS_MESSAGES[status]
    assert np.array_equal(sim.state.pos, pos) and np.array_equal(sim.state.vel, vel)
    assert np.all(np.isfinite(sim.state.pos)) and np.all(np.isfinite(sim.state.vel))
    assert sim.state.aux[AUX_TIME] == t and sim.state.aux[AUX_TENSION_VALID] == 0.0


def test_insertion_and_removal_book_jumps():
    """Deployment (insertions) and retrieval (removals) keep the budget closed."""
    for ratio, tension in ((0.1, 0.0), (1.0, 60.0)):
        sim = FlexibleSimulator(TASK.tether, IMPLICIT, InitialConditions.from_degrees(length_ratio=ratio))
        for _ in range(400):
            sim.advance(1.0, 0.0, tension)
        b = sim.energy_budget()
        assert b["n_events"] > 0
        assert abs(b["residual"]) < 1e-4


def test_tension_sensor_is_the_step_mean():
    """The deployer tension the implicit model reports is the last step's mean load on element 1;
    at rest near equilibrium it equals Hooke's law on the end state, and set_nodes invalidates it."""
    sim = FlexibleSimulator(TASK.tether, IMPLICIT, InitialConditions())
    sim.advance(20.0)
    mean = sim.measure().tension
    assert sim.state.aux[AUX_TENSION_VALID] == 1.0
    s = sim.state
    d1 = np.linalg.norm(s.pos[1] - s.pos[0])
    hooke = sim.tether.axial_stiffness * (d1 / s.natural[1] - 1.0)
    assert mean == pytest.approx(hooke, rel=0.02)
    sim.set_nodes(sim.node_positions(), sim.node_velocities())
    assert sim.state.aux[AUX_TENSION_VALID] == 0.0 and sim.measure().tension == pytest.approx(hooke)
