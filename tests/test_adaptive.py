"""The step-size control (tether_env.core.adaptive): its error estimate against a converged step, its
tolerance against a converged run, its bookkeeping, its checks."""
from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import tether_env  # noqa: F401  (registers the environment)
from tether_env import InitialConditions, NumericsParams, task
from tether_env.core import adaptive
from tether_env.core.implicit import advance_implicit
from tether_env.core.state import AUX_TIME, SV_ACCEPTED, SV_AT_FLOOR, SV_NEXT_STEP
from tether_env.core.status import STATUS_NEWTON
from tether_env.sim.flexible import FlexibleSimulator

TASK = task("stationkeeping")


def _smooth(numerics, seconds=120):
    """The stationkeeping system from a 10 deg in-plane libration under a slowly varying current, reel locked."""
    sim = FlexibleSimulator(TASK.tether, numerics, InitialConditions.from_degrees(theta_deg=10.0, phi_deg=5.0))
    for k in range(seconds // 10):
        sim.advance(10.0, current=0.5 * np.sin(0.05 * k), tension=None)
    return sim


def test_the_error_estimate_is_the_halves_local_error():
    """Richardson's estimate the control rests on: the two half steps' distance from a converged step
    (1/256 of it, from the same state) is about a third of their distance from the whole step."""
    sim = _smooth(NumericsParams())
    start = [a.copy() for a in sim.state]

    def from_start(n, h):
        for a, b in zip(sim.state, start):
            a[...] = b
        advance_implicit(sim.state, sim.work, sim.kp, n, h, 0.5, -1.0, 0.0, 0.0)
        return sim.state.pos.copy()

    for h in (2.0, 1.0):
        whole, halves, converged = from_start(1, h), from_start(2, h / 2), from_start(256, h / 256)
        estimate = np.abs(halves - whole).max() / 3.0
        error = np.abs(halves - converged).max()
        assert 0.7 < estimate / error < 1.4, (h, estimate, error)


def test_a_smaller_tolerance_is_closer_to_the_converged_run():
    """Against fixed steps of 1/64 s, the tip's largest distance over 300 s falls with rtol, and at 1e-12 is
    a tenth of the fixed 1 s step's (a local tolerance of 20 nm a step: the global error is 300 times more)."""
    def tip_track(numerics):
        sim = FlexibleSimulator(TASK.tether, numerics, InitialConditions.from_degrees(theta_deg=10.0, phi_deg=5.0))
        out = []
        for k in range(30):
            sim.advance(10.0, current=0.5 * np.sin(0.05 * k), tension=None)
            out.append(sim.state.pos[sim.state.n_deployed[0]].copy())
        return np.array(out)

    ref = tip_track(NumericsParams(time_step=1 / 64))
    fixed = np.abs(tip_track(NumericsParams()) - ref).max()
    errors = [np.abs(tip_track(NumericsParams(rtol=r)) - ref).max() for r in (1e-10, 1e-11, 1e-12)]
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < 0.1 * fixed


def test_the_span_and_the_largest_step_are_kept():
    """Steps of at most time_step, the span ended exactly where the caller asked, the counts kept."""
    sim = _smooth(NumericsParams(rtol=1e-7), seconds=20)
    t0 = sim.time_s
    sim.advance(7.3, current=0.5, tension=None)
    sv = sim.work.solver
    assert sim.time_s == t0 + 7.3
    assert 0.0 < sv[SV_NEXT_STEP] <= sim.dt
    assert sv[SV_ACCEPTED] > 7 and sv[SV_AT_FLOOR] == 0


def test_the_floor_ends_the_shrinking():
    """A tolerance no step can meet: steps of dt/1024, counted, and the span still ends where asked."""
    sim = FlexibleSimulator(TASK.tether, NumericsParams(rtol=1e-15, atol=0.0), TASK.initial)
    t0 = sim.time_s
    status = sim.advance(1.0, current=0.5, tension=None, attachment_velocity=(3.0, -3.0))
    assert status.ok and sim.time_s == t0 + 1.0
    assert sim.work.solver[SV_AT_FLOOR] > 0
    assert sim.work.solver[SV_NEXT_STEP] == pytest.approx(sim.dt * adaptive.FLOOR_FRACTION)


def test_a_failed_advance_restores_the_start():
    sim = _smooth(NumericsParams(rtol=1e-6), seconds=10)
    before = [a.copy() for a in sim.state]
    status, _ = adaptive.advance_adaptive(sim.state, sim.work, sim.kp, 3, 1.0, float("nan"), -1.0, 0.0, 0.0)
    assert status == STATUS_NEWTON
    for a, b in zip(sim.state, before):
        assert np.array_equal(a, b)
    assert sim.state.aux[AUX_TIME] == before[4][AUX_TIME]


def test_rtol_is_checked():
    with pytest.raises(ValueError, match=r"rtol must be in \(0, 0.1\]"):
        NumericsParams(rtol=0.0)
    with pytest.raises(ValueError, match="rtol applies to the implicit integrator"):
        NumericsParams(rtol=1e-6, integrator="explicit")
    with pytest.raises(ValueError, match=r"atol must be in \[0, 1000\] m"):
        NumericsParams(atol=-1.0)
    with pytest.raises(ValueError, match="rtol"):
        gym.make("TetherLibration-v0", task="stationkeeping", rtol=float("nan"))


def test_the_env_with_rtol_is_deterministic_and_runs_the_reel():
    """The environment takes rtol; the same seed and actions give bit-identical observations (deployment:
    the reel running)."""
    def run():
        env = gym.make("TetherLibration-v0", task="deployment", rtol=1e-6)
        obs, _ = env.reset(seed=3)
        rng = np.random.default_rng(0)
        out = [obs]
        for _ in range(20):
            obs, reward, terminated, truncated, _ = env.step(rng.uniform(-1, 1, env.action_space.shape))
            assert np.isfinite(reward) and not terminated
            out.append(obs)
        assert env.unwrapped.sim.work.solver[SV_ACCEPTED] > 0
        return np.array(out)

    assert np.array_equal(run(), run())
