"""Property-based fuzzing of the environment (hypothesis, derandomized: the same examples every run).

Whatever a user passes (kwargs at and beyond their range edges, reset options, actions of any value,
shape or type), the environment either refuses it with a ``ValueError``/``TypeError`` naming the
parameter, or runs: finite observations inside the observation space, finite rewards within
``EnvConfig.reward_bound``, finite info values. The batched copies equal single environments bit for
bit. The long fuzzer with a summary table is ``tools/fuzz.py``.
"""
from __future__ import annotations

import math
import os
import sys
import warnings

import gymnasium as gym
import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

import tether_env  # noqa: F401  (registers the environment)
from tether_env import ENV_ID
from tether_env.env import TetherLibrationEnv
from tether_env.env.config import step_work
from tether_env.env.libration import INITIAL_KEYS, initial_range
from tether_env.env.vector import TetherLibrationVectorEnv
from tether_env.sim.params import TetherParams

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tools"))
import fuzz  # noqa: E402  (tools/fuzz.py: the kwarg edges and the long fuzzer)

FUZZ = settings(derandomize=True, deadline=None, database=None, print_blob=True,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
# configurations stepped in the suite: at most this much work a step (about 25 ms; tools/fuzz.py steps all)
SUITE_STEP_WORK = 1.0e6


KWARG_EDGES = fuzz.kwarg_edges()
KWARG_NAMES = sorted(KWARG_EDGES)


def check_step(env, cfg, out) -> bool:
    """The invariants of one step's output; ``True`` if the episode goes on."""
    obs, r, term, trunc, info = out
    assert obs.dtype == np.float32 and np.all(np.isfinite(obs)) and env.observation_space.contains(obs)
    assert isinstance(r, float) and math.isfinite(r) and abs(r) <= cfg.reward_bound, (r, cfg.reward_bound)
    assert fuzz.finite_info(info), info
    if term:
        assert isinstance(info["termination_reason"], str) and info["termination_reason"]
    return not (term or trunc)


def check_refusal(error: Exception, names) -> None:
    """A refusal is a ValueError/TypeError whose message names one of the parameters passed."""
    assert isinstance(error, (ValueError, TypeError)), repr(error)
    msg = str(error)
    assert any(n in msg for n in names), (names, msg)


@settings(FUZZ, max_examples=300)
@given(st.data())
def test_kwargs_at_range_edges(data):
    names = data.draw(st.lists(st.sampled_from(KWARG_NAMES), min_size=1, max_size=4, unique=True), label="names")
    kwargs = {n: data.draw(st.sampled_from(KWARG_EDGES[n]), label=n) for n in names}
    try:
        env = TetherLibrationEnv(**kwargs)
    except Exception as e:  # noqa: BLE001 - the property: only a named refusal
        check_refusal(e, names)
        event("refused")
        return
    cfg = env.config
    if step_work(cfg) > SUITE_STEP_WORK:
        event("accepted, not stepped")
        return  # accepted; stepped by tools/fuzz.py
    event("accepted and stepped")
    obs, info = env.reset(seed=data.draw(st.integers(0, 2**31 - 1), label="seed"))
    assert np.all(np.isfinite(obs)) and env.observation_space.contains(obs) and fuzz.finite_info(info)
    rng = np.random.default_rng(0)
    for _ in range(3):
        if not check_step(env, cfg, env.step(rng.choice([-1.0, 1.0], size=env.action_space.shape))):
            break


def _initial_value(key):
    low, high, low_open, _ = initial_range(key, TetherParams())
    inside_low = low * (1 - 1e-9) if not low_open else high * 1e-6
    return st.sampled_from([inside_low, low, high, high * (1 + 1e-6), low - abs(high) * 1e-3, 0.5 * (low + high),
                            str(high), float("nan"), "abc", None])


@settings(FUZZ, max_examples=100)
@given(st.dictionaries(st.sampled_from(INITIAL_KEYS + ("no_such_key",)), st.none(), max_size=3).flatmap(
    lambda keys: st.fixed_dictionaries({k: _initial_value(k if k in INITIAL_KEYS else "theta_deg") for k in keys})),
    st.sampled_from(["flexible", "rigid"]), st.sampled_from(["stationkeeping", "retrieval", "deployment"]))
def test_reset_options(initial, model, task_name):
    env = TetherLibrationEnv(model=model, task=task_name, control_dt=10.0)
    try:
        obs, info = env.reset(seed=0, options={"initial": initial})
    except Exception as e:  # noqa: BLE001
        check_refusal(e, [f"options['initial'][{k!r}]" for k in initial] + ["options['initial']"])
        event("refused")
        return
    event("accepted")
    for k, v in initial.items():  # the values given are the values set
        if k in ("theta_deg", "phi_deg"):
            assert math.degrees(info[k[:-4]]) == pytest.approx(float(v), abs=1e-9)
    assert np.all(np.isfinite(obs)) and env.observation_space.contains(obs)
    for _ in range(3):
        if not check_step(env, env.config, env.step(np.zeros(env.action_space.shape))):
            break


def _actions(n):
    real = st.floats(allow_nan=True, allow_infinity=True, width=64)
    return st.one_of(
        st.lists(st.floats(-1.0, 1.0), min_size=n, max_size=n).map(np.array),
        st.lists(st.floats(-1e300, 1e300), min_size=n, max_size=n).map(np.array),
        st.lists(real, min_size=n, max_size=n).map(lambda v: np.array(np.clip(v, -1e38, 1e38), dtype=np.float32)),
        st.lists(st.floats(-2, 2), min_size=0, max_size=2 * n + 1).map(np.array),  # wrong sizes mostly
        st.sampled_from([np.zeros(n, dtype=complex), np.ones(n, dtype=bool), "0.5", "abc", {"a": 1}, None,
                         [[0.0] * n, [0.0]], np.zeros((n, 1)), np.zeros(n, dtype=np.int64), object()]),
    )


@settings(FUZZ, max_examples=100)
@given(st.sampled_from([(("current", "tension", "offset"), 4), (("current",), 1)]).flatmap(
    lambda acts: st.tuples(st.just(acts[0]), st.lists(_actions(acts[1]), min_size=1, max_size=4))))
def test_actions(case):
    actuators, actions = case
    env = TetherLibrationEnv(actuators=actuators, control_dt=5.0)
    env.reset(seed=1)
    n = env.action_space.shape[0]
    for a in actions:
        before = env.sim.state.pos.copy()
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore", np.exceptions.ComplexWarning)
                arr = np.asarray(a, dtype=float)
            ok_shape = arr.size == n and np.asarray(a).dtype.kind in "iuf"
        except (TypeError, ValueError):
            ok_shape = False
        finite = ok_shape and bool(np.all(np.isfinite(arr)))
        if not finite:
            with pytest.raises(ValueError, match=r"^action"):
                env.step(a)
            assert np.array_equal(env.sim.state.pos, before)  # a refused action leaves the state untouched
            continue
        if not check_step(env, env.config, env.step(a)):
            break


BATCH_KWARGS = st.fixed_dictionaries({
    "control_dt": st.sampled_from([2.0, 10.0, 30.0]),
    "duration": st.sampled_from([0.05, 0.12]),
}, optional={
    "actuators": st.sampled_from([("current", "offset"), ("tension",)]),
    "obs_noise_scale": st.sampled_from([0.0, 0.1]),
    "mission_current": st.sampled_from([-0.5, 0.8]),
    "randomize": st.sampled_from([{"subsatellite_mass": 0.3}, {"dipole_tilt_deg": 5.0, "axial_stiffness": 0.2}]),
    "task": st.sampled_from(["deployment", "retrieval"]),
    "max_deflection": st.sampled_from([1.0, 2000.0]),
})


@settings(FUZZ, max_examples=20)
@given(BATCH_KWARGS, st.integers(2, 3), st.integers(0, 1000), st.integers(0, 2**16))
def test_batched_equals_single_envs(kwargs, n, seed, action_seed):
    venv = TetherLibrationVectorEnv(num_envs=n, **kwargs)
    singles = [TetherLibrationEnv(**kwargs) for _ in range(n)]
    obs, _ = venv.reset(seed=seed)
    for i, env in enumerate(singles):
        o, _ = env.reset(seed=seed + i)
        assert obs[i].tobytes() == o.tobytes()
    rng = np.random.default_rng(action_seed)
    pending = np.zeros(n, dtype=bool)
    for _ in range(12):
        actions = rng.uniform(-1.5, 1.5, venv.action_space.shape)
        obs, rew, term, trunc, infos = venv.step(actions)
        for i, env in enumerate(singles):
            if pending[i]:
                o, r, te, tr = env.reset()[0], 0.0, False, False
            else:
                o, r, te, tr, _ = env.step(actions[i])
            assert obs[i].tobytes() == o.tobytes() and rew[i] == r and term[i] == te and trunc[i] == tr
        assert np.all(np.isfinite(rew)) and np.all(np.abs(rew) <= venv._batch.config.reward_bound)
        pending = term | trunc
    venv.close()


def test_gym_make_refusals_name_the_kwarg():
    """The property's refusals come through ``gym.make`` unchanged (the checker wrappers add nothing)."""
    with pytest.raises(ValueError, match="control_dt"):
        gym.make(ENV_ID, control_dt=0.0)
    with pytest.raises(TypeError, match="'contrl_dt'"):
        gym.make(ENV_ID, contrl_dt=1.0)


def test_long_fuzzer_counts_and_prints_its_table(capsys):
    """tools/fuzz.py on a few thousand steps: its table, and none of the problems it counts."""
    out = fuzz.main(["--steps", "3000", "--seed", "1"])
    text = capsys.readouterr().out
    counts = out["counts"]
    assert counts["steps"] == 3000 and counts["configurations"] > counts["configurations accepted"] > 0
    assert "| refused parameter | refusals | without the allowed range |" in text
    assert all(counts.get(p, 0) == 0 for p in fuzz.PROBLEMS), {p: counts.get(p) for p in fuzz.PROBLEMS}
    assert not out["unranged"], out["examples"]


def test_refusal_labels():
    label, named, ranged = fuzz.refusal_label(ValueError("control_dt must be in [0.05, 600] s, got 0.0"), ["control_dt"])
    assert (label, named, ranged) == ("control_dt", True, True)
    label, named, ranged = fuzz.refusal_label(ValueError("something is wrong"), ["control_dt"])
    assert (label, named, ranged) == ("unnamed", False, False)
