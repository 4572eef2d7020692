"""The harness (tether_env.benchmark): any policy scored through one protocol, a task added in one place.

Short episodes (0.3 rad of orbit: 5 decisions of 60 s) keep the file fast.
"""
from __future__ import annotations

import json

import gymnasium as gym
import numpy as np
import pytest

from agents.evaluate import REFERENCE, main
from tether_env import ENV_ID
from tether_env.benchmark import EpisodeJob, PolicyEntry, as_policy, resolve_factory, run_episode, score_task
from tether_env.env import make_env
from tether_env.tasks import Task, benchmark_tasks, episode_metrics, register_task, task, unregister_task
from tether_env.tasks.seeds import HELDOUT

SHORT = {"duration": 0.3}


def _direct_episode(factory, env_kwargs, seed):
    """One episode stepped by hand, outside the harness: the policy's actions, the info histories."""
    env = gym.make(ENV_ID, **env_kwargs)
    act = factory(env.unwrapped.config)
    obs, info = env.reset(seed=seed)
    hist = {k: [info[k]] for k in ("time_s", "theta", "phi", "current", "control_current", "length")}
    vec = {k: [np.asarray(info[k], dtype=float)] for k in ("deflection", "offset", "impulse")}
    done = terminated = False
    while not done:
        obs, _, terminated, truncated, info = env.step(act(obs))
        done = terminated or truncated
        for k in hist:
            hist[k].append(info[k])
        for k in vec:
            vec[k].append(np.asarray(info[k], dtype=float))
    arrays = {k: np.asarray(v, dtype=float) for k, v in {**hist, **vec}.items()}
    return episode_metrics(arrays, env.unwrapped.config.task_spec, bool(terminated))


def test_a_registered_task_is_scored_through_the_harness():
    """A task added with ``register_task`` alone is an environment task and a benchmark task at once; the
    harness scores it, and its rows equal those of the same environment reached through a built-in task."""
    base = task("stationkeeping")
    small = base.replace(name="stationkeeping_short", description="stationkeeping over 0.3 rad", duration=0.3,
                         nominal=None, notes=())
    register_task(small)
    try:
        assert "stationkeeping_short" in benchmark_tasks()
        assert gym.make(ENV_ID, task="stationkeeping_short").unwrapped.config.max_steps == \
            gym.make(ENV_ID, duration=0.3).unwrapped.config.max_steps
        res = score_task("stationkeeping_short", REFERENCE, episodes=2, workers=2, progress=False)
        same = score_task("stationkeeping", REFERENCE, episodes=2, overrides=SHORT, workers=2, progress=False)
        assert list(res["policies"]) == ["reference", "zero"]
        for row in ("reference", "zero"):
            assert res["policies"][row]["per_seed"] == same["policies"][row]["per_seed"]
            assert res["policies"][row]["success"] == same["policies"][row]["success"]
        with pytest.raises(ValueError, match="is taken"):
            register_task(small)
    finally:
        unregister_task("stationkeeping_short")
    assert "stationkeeping_short" not in benchmark_tasks()
    with pytest.raises(ValueError, match="built in"):
        unregister_task("stationkeeping")
    with pytest.raises(ValueError, match="needs a Task"):
        register_task({"name": "x"})


def test_the_harness_episode_is_the_environment_episode():
    """``run_episode`` gives what stepping the environment by hand gives, for a callable policy."""
    from examples.bang_bang_current import factory

    kw = task("stationkeeping").env_kwargs(**SHORT)
    seed = HELDOUT.first + 1
    ours = run_episode(EpisodeJob("bang_bang", factory, kw, seed))
    theirs = _direct_episode(factory, kw, seed)
    for k, v in theirs.items():
        assert ours[k] == v, k
    assert ours["steps"] == gym.make(ENV_ID, **kw).unwrapped.config.max_steps


def test_a_users_controller_is_scored_with_one_command(tmp_path):
    """``--policy NAME=module:factory`` puts a hand-written controller on a task's leaderboard: its row,
    beside the reference's, is its own episodes' (stepped here by hand)."""
    from examples.bang_bang_current import factory

    rows = main(["--task", "stationkeeping", "--episodes", "2", "--env-kwargs", "duration=0.3", "--bounds", "none",
                 "--policy", "bang_bang=examples.bang_bang_current:factory", "--json", str(tmp_path / "b.json"),
                 "--workers", "2"])
    assert "bang_bang" in rows and "reference" in rows
    kw = task("stationkeeping").env_kwargs(**SHORT)
    for seed in (HELDOUT.first, HELDOUT.first + 1):
        assert rows["bang_bang"]["per_seed"][str(seed)] == _direct_episode(factory, kw, seed)["J_phi_theta"]
    assert rows["bang_bang"]["ratio_to_reference"] == pytest.approx(
        rows["bang_bang"]["J_phi_theta"] / rows["reference"]["J_phi_theta"], rel=1e-12)
    assert json.loads((tmp_path / "b.json").read_text())["bang_bang"]["description"].startswith("a user's policy")


def test_policy_protocol_and_factory_errors():
    """Callables get a ``predict`` face; a bad factory string names itself and what is wrong."""
    p = as_policy(lambda obs: np.ones(2))
    a, state = p.predict(np.zeros(22), state="s")
    assert a.dtype == np.float32 and a.tolist() == [1.0, 1.0] and state == "s"
    with pytest.raises(ValueError, match="must have SB3's predict"):
        as_policy(3)
    assert resolve_factory("examples.bang_bang_current:factory").__name__ == "factory"
    for bad, words in (("nope", "module:attribute"), ("no_such_module_x:f", "cannot import"),
                       ("examples.bang_bang_current:nothing", "has no attribute"),
                       ("examples.bang_bang_current:DEAD_BAND_RAD", "not callable")):
        with pytest.raises(ValueError, match=words):
            resolve_factory(bad)


def test_entries_in_other_env_kwargs_get_their_own_reference():
    """An entry in env kwargs other than the task's is scored there, beside the reference in the same
    env, and its ratio is to that reference; it has no ratio to the bound."""
    entry = PolicyEntry("zero_at_10s", "tether_env.benchmark:zero_policy", env_kwargs={"control_dt": 10.0},
                        agent=True)
    res = score_task("stationkeeping", REFERENCE, entries=[entry], episodes=1, overrides=SHORT, workers=2,
                     progress=False)
    rows = res["policies"]
    assert rows["zero_at_10s"]["env_kwargs"]["control_dt"] == 10.0 and "reference_in_zero_at_10s_env" in rows
    assert rows["zero_at_10s"]["ratio_to_reference"] == pytest.approx(
        rows["zero_at_10s"]["J_phi_theta"] / rows["reference_in_zero_at_10s_env"]["J_phi_theta"])
    assert make_env("stationkeeping").unwrapped.config.control_dt == 60.0


def test_a_stale_bound_record_is_reported_with_the_size_of_the_change():
    from types import SimpleNamespace

    from tether_env.benchmark.score import _bound_checks
    from tether_env.tasks import task

    spec = task("deployment")  # J_phi_theta, lower is better
    stored = {"1": {"reference": {"J_phi_theta": 0.50, "J_I": 3.0}}, "2": {"reference": {"J_phi_theta": 0.40, "J_I": 2.0}}}
    bounds = {"1": {"J_phi_theta": 0.30}, "2": {"J_phi_theta": 0.45}}
    now = [{"seed": 1, "J_phi_theta": 0.50, "J_I": 3.0}, {"seed": 2, "J_phi_theta": 0.40, "J_I": 2.002}]
    notes = _bound_checks(spec, bounds, stored, now, SimpleNamespace(recompute_hint="python -m baselines.optimal"))
    assert any("on 1 seeds" in n and "by up to 0.001 of its value" in n for n in notes), notes
    assert any("bound is worse than the reference (2)" in n for n in notes), notes
    same = _bound_checks(spec, {"1": bounds["1"]}, stored, now[:1], SimpleNamespace(recompute_hint=""))
    assert not any("WARNING" in n for n in same) and any("at least as good" in n for n in same)
