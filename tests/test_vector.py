"""The batched environments (tether_env.env.vector): each copy equals a single environment, bit for bit."""
from __future__ import annotations

import numpy as np
import pytest

import gymnasium as gym
import tether_env  # noqa: F401  (registers the id)
from tether_env.env import TetherLibrationEnv
from tether_env.env.vector import TetherLibrationVectorEnv

SHORT = dict(control_dt=10.0, duration=0.12)  # 11 steps an episode: several autoresets in a test


def _same(a, b):
    return np.array_equal(np.asarray(a), np.asarray(b))


def test_make_vec_returns_the_batched_env():
    venv = gym.make_vec("TetherLibration-v0", num_envs=3, vectorization_mode="vector_entry_point", **SHORT)
    assert isinstance(venv, TetherLibrationVectorEnv)
    assert venv.metadata["autoreset_mode"] == gym.vector.AutoresetMode.NEXT_STEP
    assert venv.observation_space.shape == (3, 22) and venv.action_space.shape == (3, 4)
    venv.close()


@pytest.mark.parametrize("kwargs", [
    SHORT, dict(SHORT, obs_noise_scale=0.05, actuators=("current", "offset")),
    dict(control_dt=2.0, duration=0.03, task="deployment"),
    dict(control_dt=2.0, duration=0.03, task="deployment", rtol=1e-7),  # the step-size control, reel running
    dict(SHORT, mission_current=0.8, attachment_law="wave_absorbing", actuator_lag_s=5.0, inner_dt=2.0,
         randomize={"subsatellite_mass": 0.2, "axial_stiffness": 0.2, "dipole_tilt_deg": 3.0}, dipole="tilted"),
], ids=["short", "noise", "deployment", "deployment-rtol", "task-suite-options"])
def test_each_copy_equals_a_single_env_across_autoresets(kwargs):
    n = 4
    venv = TetherLibrationVectorEnv(num_envs=n, **kwargs)
    singles = [TetherLibrationEnv(**kwargs) for _ in range(n)]
    obs, infos = venv.reset(seed=7)
    for i, env in enumerate(singles):
        o, info = env.reset(seed=7 + i)  # reset(seed=s) gives copy i the seed s + i
        assert _same(obs[i], o) and infos["length"][i] == info["length"] and infos["_length"][i]
    rng = np.random.default_rng(0)
    pending = np.zeros(n, dtype=bool)
    resets = 0
    for _ in range(30):
        actions = rng.uniform(-1.0, 1.0, venv.action_space.shape).astype(np.float32)
        obs, rew, term, trunc, infos = venv.step(actions)
        for i, env in enumerate(singles):
            if pending[i]:  # next-step autoreset: the copy resets, its action is ignored
                o, info = env.reset()
                r, te, tr = 0.0, False, False
                resets += 1
                assert not infos["_cost_theta"][i]
            else:
                o, r, te, tr, info = env.step(actions[i])
                assert infos["cost_theta"][i] == info["cost_theta"] and infos["energy"][i] == info["energy"]
                assert _same(infos["deflection"][i], info["deflection"])
            assert _same(obs[i], o) and rew[i] == r and term[i] == te and trunc[i] == tr, i
        pending = term | trunc
    assert resets >= n  # every copy went through an autoreset
    venv.close()


def test_termination_reason_is_masked():
    venv = TetherLibrationVectorEnv(num_envs=2, max_deflection=1e-3)
    venv.reset(seed=0)
    _, _, term, _, infos = venv.step(np.array([[1.0, 0.0, 1.0, 1.0], [1.0, 0.0, 1.0, 1.0]], np.float32))
    assert term.all() and infos["_termination_reason"].all()
    assert "deflection" in infos["termination_reason"][0]


def test_bad_input():
    for bad in (0, -1, 2.5, True):
        with pytest.raises(ValueError, match="num_envs"):
            TetherLibrationVectorEnv(num_envs=bad)
    with pytest.raises(ValueError, match="model"):
        TetherLibrationVectorEnv(num_envs=2, model="rigid")
    with pytest.raises(ValueError, match="render_mode"):
        TetherLibrationVectorEnv(num_envs=2, render_mode="rgb_array")
    with pytest.raises(ValueError, match="inclination_deg"):
        TetherLibrationVectorEnv(num_envs=2, inclination_deg=300.0)
    venv = TetherLibrationVectorEnv(num_envs=2, **SHORT)
    venv.reset(seed=0)
    before = venv._batch.state.pos.copy()
    with pytest.raises(ValueError, match="finite"):
        venv.step(np.array([[0.0, 0.0, 0.0, 0.0], [np.nan, 0.0, 0.0, 0.0]]))
    assert np.array_equal(before, venv._batch.state.pos)  # nothing advanced
    with pytest.raises(ValueError, match="shape"):
        venv.step(np.zeros((3, 4)))


def test_sb3_vec_env_matches_dummy_vec_env_and_works_with_wrappers():
    from stable_baselines3.common.evaluation import evaluate_policy
    from stable_baselines3.common.vec_env import DummyVecEnv, VecMonitor, VecNormalize

    n = 3
    batched = tether_env.make_sb3_vec(n, **SHORT)
    dummy = DummyVecEnv([lambda: TetherLibrationEnv(**SHORT) for _ in range(n)])
    batched.seed(11)
    dummy.seed(11)
    ob, od = batched.reset(), dummy.reset()
    assert _same(ob, od)
    rng = np.random.default_rng(1)
    ends = 0
    for _ in range(25):
        a = rng.uniform(-1.0, 1.0, (n, 4)).astype(np.float32)
        ob, rb, db, ib = batched.step(a)
        od, rd, dd, idd = dummy.step(a)
        assert _same(ob, od) and _same(rb, rd) and _same(db, dd)
        for x, y in zip(ib, idd):
            assert set(x) == set(y)  # the single environment's info, key for key
            for k in set(x) - {"terminal_observation"}:
                assert _same(x[k], y[k]) if isinstance(y[k], np.ndarray) else x[k] == y[k], k
                assert type(x[k]) is type(y[k]), k
            assert x["TimeLimit.truncated"] == y["TimeLimit.truncated"]
            assert ("terminal_observation" in x) == ("terminal_observation" in y)
            if "terminal_observation" in x:
                assert _same(x["terminal_observation"], y["terminal_observation"])
                ends += 1
    assert ends >= n
    venv = VecNormalize(VecMonitor(tether_env.make_sb3_vec(2, **SHORT)))
    venv.reset()
    for _ in range(3):
        venv.step(np.zeros((2, 4), np.float32))
    from baselines import ReferencePolicy

    scored = VecMonitor(tether_env.make_sb3_vec(2, **SHORT))
    mean, _ = evaluate_policy(ReferencePolicy(scored.config), scored, n_eval_episodes=2, warn=False)
    assert np.isfinite(mean) and mean < 0.0


def test_batched_training_stack_matches_the_per_env_one():
    """agents.envs.make_vec_env(vec='batched'): residual and failure penalty on the batch equal the
    per-environment wrappers in a DummyVecEnv, step for step."""
    from agents.envs import make_vec_env

    kw = dict(SHORT, actuators=["current", "offset"], max_deflection=50.0)
    residual = {"scale": 0.2, "channels": ["attach_vy", "attach_vz"]}
    batched = make_vec_env("TetherLibration-v0", 3, kw, residual, seed=5, vec="batched", failure_penalty=7.0)
    dummy = make_vec_env("TetherLibration-v0", 3, kw, residual, seed=5, vec="dummy", failure_penalty=7.0)
    assert batched.action_space.shape == dummy.action_space.shape == (2,)
    assert np.array_equal(batched.reset(), dummy.reset())
    rng = np.random.default_rng(2)
    penalised = 0
    for _ in range(20):
        a = rng.uniform(-1.0, 1.0, (3, 2)).astype(np.float32)
        ob, rb, db, ib = batched.step(a)
        od, rd, dd, idd = dummy.step(a)
        assert np.array_equal(ob, od) and np.array_equal(rb, rd) and np.array_equal(db, dd)
        for x, y, done in zip(ib, idd, db):
            assert np.array_equal(x["applied_action"], y["applied_action"])
            penalised += bool(done and not x["TimeLimit.truncated"])
    assert penalised > 0  # the failure penalty was exercised
    with pytest.raises(ValueError, match="vec must be one of"):
        make_vec_env("TetherLibration-v0", 2, kw, vec="ray")
    with pytest.raises(ValueError, match="n_envs"):
        make_vec_env("TetherLibration-v0", 0, kw, vec="batched")


def test_gymnasium_face_infos_hold_the_single_env_info_key_for_key():
    """The batch's dict of arrays carries every entry of the single environment's step info, each
    copy's row equal to that copy's single-env value (the two are built by different code)."""
    n = 3
    venv = TetherLibrationVectorEnv(num_envs=n, **SHORT)
    singles = [TetherLibrationEnv(**SHORT) for _ in range(n)]
    venv.reset(seed=11)
    for i, env in enumerate(singles):
        env.reset(seed=11 + i)
    actions = np.random.default_rng(1).uniform(-1.0, 1.0, venv.action_space.shape).astype(np.float32)
    _, _, _, _, infos = venv.step(actions)
    keys = {k for k in infos if not k.startswith("_")}
    for i, env in enumerate(singles):
        _, _, _, _, info = env.step(actions[i])
        assert keys == set(info)
        for key, value in info.items():
            assert infos["_" + key][i] and _same(infos[key][i], value), key
    venv.close()
