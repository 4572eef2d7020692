"""The task registry: the benchmark tasks, their success criteria on hand-made trajectories, metrics."""
from __future__ import annotations

import math

import numpy as np
import pytest

from tether_env.env import make_env
from tether_env.tasks import TASKS, SuccessCriterion, benchmark_tasks, episode_metrics, task

W = task("stationkeeping").tether.orbit_rate


def _history(n=101, duration_rad=20.0, theta_deg=0.0, phi_deg=0.0, length=20_000.0, deflection=0.0, current=0.0,
             drag_n=0.0):
    t = np.linspace(0.0, duration_rad / W, n)
    ones = np.ones(n)
    return {"time_s": t, "theta": np.radians(theta_deg) * ones if np.isscalar(theta_deg) else np.radians(theta_deg),
            "phi": np.radians(phi_deg) * ones if np.isscalar(phi_deg) else np.radians(phi_deg),
            "length": length * ones if np.isscalar(length) else np.asarray(length, dtype=float),
            "deflection": np.stack([deflection * ones, 0.0 * ones], axis=1), "current": current * ones,
            "control_current": current * ones, "impulse": np.stack([0 * t, -drag_n * t, 0 * t], axis=1)}


def test_the_five_benchmark_tasks():
    assert benchmark_tasks() == ("stationkeeping", "deployment", "retrieval", "electrodynamic", "robust_stationkeeping")
    for name in benchmark_tasks():
        spec = task(name)
        assert spec.rationale and spec.description and spec.primary_metric
        env = make_env(name, duration=0.05)
        obs, info = env.reset(seed=0)
        assert env.unwrapped.config.task == name and obs.shape == (22,)
        env.close()
    assert "case1" in TASKS and task("case1").benchmark is None
    with pytest.raises(ValueError, match="not a benchmark task"):
        task("case1").env_kwargs()


def test_stationkeeping_success_on_hand_made_trajectories():
    spec = task("stationkeeping")
    phi = np.linspace(10.0, 0.5, 101)
    good = _history(phi_deg=phi)
    assert spec.success.evaluate(good, spec.target_length, W, terminated=False) == (True, "")
    assert not spec.success.evaluate(good, spec.target_length, W, terminated=True)[0]  # ended early
    late = _history(phi_deg=np.linspace(10.0, 3.0, 101))
    assert "final libration" in spec.success.evaluate(late, spec.target_length, W, False)[1]
    wild = _history(phi_deg=np.concatenate([np.linspace(10, 25, 50), np.linspace(25, 0, 51)]))
    assert "beyond 20 deg" in spec.success.evaluate(wild, spec.target_length, W, False)[1]
    bowed = _history(phi_deg=phi, deflection=1500.0)
    assert "deflection" in spec.success.evaluate(bowed, spec.target_length, W, False)[1]


def test_retrieval_success_needs_the_target_within_the_time_budget():
    spec = task("retrieval")
    assert spec.target_length == pytest.approx(400.0)
    reached = _history(duration_rad=25.0, length=np.linspace(20_000.0, -20_000.0, 101).clip(420.0))
    assert spec.success.evaluate(reached, 400.0, W, False)[0]  # 420 m is within 40 m, reached before 20 rad
    slow = _history(duration_rad=25.0, length=np.linspace(20_000.0, 420.0, 101))  # reaches 420 m only at 25 rad
    ok, why = spec.success.evaluate(slow, 400.0, W, False)
    assert not ok and "by w t = 20" in why
    m = episode_metrics(reached, spec, terminated=False)
    assert m["success"] and m["time_to_target_rad"] < 20.0 and m["final_length_m"] == pytest.approx(420.0)
    # never reached: censored at the 20 rad budget, also when the episode ends (fails) before it
    early = _history(duration_rad=8.0, length=np.linspace(20_000.0, 5_000.0, 101))
    assert episode_metrics(early, spec, terminated=True)["time_to_target_rad"] == 20.0
    assert episode_metrics(slow, spec, terminated=False)["time_to_target_rad"] == pytest.approx(25.0)
    # arriving after the libration broke its 60 deg limit is not an arrival
    tumbled = _history(duration_rad=25.0, length=np.linspace(20_000.0, -20_000.0, 101).clip(420.0),
                       phi_deg=np.concatenate([np.full(20, 10.0), np.full(81, 70.0)]))
    assert episode_metrics(tumbled, spec, terminated=False)["time_to_target_rad"] == pytest.approx(25.0)


def test_deployment_success_is_the_final_length():
    spec = task("deployment")
    assert spec.success.evaluate(_history(length=np.linspace(400.0, 19_700.0, 101)), 20_000.0, W, False)[0]
    assert not spec.success.evaluate(_history(length=np.linspace(400.0, 19_000.0, 101)), 20_000.0, W, False)[0]


def test_metrics_of_a_hand_made_episode():
    spec = task("electrodynamic")
    h = _history(duration_rad=30.0, phi_deg=5.0, theta_deg=-3.0, current=1.0, drag_n=0.3)
    m = episode_metrics(h, spec, terminated=False)
    assert m["J_phi"] == pytest.approx(0.5 * math.radians(5.0) ** 2 * 30.0, rel=1e-12)
    assert m["J_theta"] == pytest.approx(0.5 * math.radians(3.0) ** 2 * 30.0, rel=1e-12)
    assert m["J_I"] == pytest.approx(0.5 * 30.0, rel=1e-12)
    assert m["drag_impulse_Ns"] == pytest.approx(0.3 * 30.0 / W, rel=1e-12)
    assert m["max_angle_deg"] == pytest.approx(5.0) and not m["success"] and "final" in m["success_reason"]


def test_success_criterion_ranges():
    with pytest.raises(ValueError, match="max_angle_deg"):
        SuccessCriterion(max_angle_deg=120.0)
    with pytest.raises(ValueError, match="length_tolerance_m"):
        SuccessCriterion(length_tolerance_m=-1.0)
