"""Gymnasium environment TetherLibration-v0 (tether_env.env)."""
from __future__ import annotations

import math
import pickle
import warnings

import gymnasium as gym
import matplotlib
import numpy as np
import pytest

from bitwise import same

matplotlib.use("Agg")

import tether_env  # noqa: E402,F401  (registers the environment)
from tether_env import ENV_ID  # noqa: E402
from tether_env.sim.analysis import equilibrium_tension  # noqa: E402
from tether_env.env.config import EnvConfig  # noqa: E402
from tether_env.core.envstep import COST_NAMES  # noqa: E402
from tether_env.core.sensors import M_LENGTH  # noqa: E402
from tether_env.env import TetherLibrationEnv  # noqa: E402
from tether_env.sim.params import TetherParams  # noqa: E402
from tether_env.env.spaces import OBS_NAMES  # noqa: E402

W = TetherParams().orbit_rate
SHORT = 0.03  # rad of orbit: ~25 steps of 1 s
QUIET = dict(theta_range_deg=0.0, phi_range_deg=0.0, rate_range=0.0)


def _rollout(env, actions, seed=0):
    out = [env.reset(seed=seed)]
    for a in actions:
        out.append(env.step(a))
    return out


# --- registration and checkers -------------------------------------------------------------------
def test_registration():
    spec = gym.spec(ENV_ID)
    assert spec.max_episode_steps is None  # the environment truncates itself at `duration`
    assert EnvConfig().max_steps == math.ceil(20.0 / W)
    env = gym.make(ENV_ID)
    assert isinstance(env.unwrapped, TetherLibrationEnv)
    assert env.action_space.shape == (4,) and env.action_space.dtype == np.float32
    assert env.observation_space.shape == (len(OBS_NAMES),) and env.observation_space.dtype == np.float32
    env.close()


@pytest.mark.parametrize("model", ["flexible", "rigid"])
@pytest.mark.parametrize("scenario", ["stationkeeping", "deployment", "retrieval"])
def test_checkers(model, scenario):
    from gymnasium.utils.env_checker import check_env as gym_check
    from stable_baselines3.common.env_checker import check_env as sb3_check

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        env = gym.make(ENV_ID, model=model, task=scenario, duration=SHORT, render_mode="rgb_array").unwrapped
        gym_check(env, skip_render_check=False)
        env.close()
        env = TetherLibrationEnv(model=model, task=scenario, duration=SHORT)
        sb3_check(env, warn=True)
        env.close()


def test_checker_through_make_and_subset_of_actuators():
    from gymnasium.utils.env_checker import check_env as gym_check

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for acts in (("current",), ("tension",), ("offset",), ("current", "offset")):
            env = gym.make(ENV_ID, actuators=acts, duration=SHORT)
            assert env.action_space.shape == ({"offset": 2}.get(acts[-1], 1) + len(acts) - 1,)
            gym_check(env.unwrapped)
            env.close()


# --- determinism and pickling ----------------------------------------------------------------------
@pytest.mark.parametrize("model", ["flexible", "rigid"])
def test_determinism_and_pickle(model):
    kw = dict(model=model, duration=0.1, obs_noise_scale=0.01)
    rng = np.random.default_rng(1)
    actions = rng.uniform(-1.2, 1.2, size=(40, 4)).astype(np.float32)
    a = _rollout(TetherLibrationEnv(**kw), actions)
    b = _rollout(TetherLibrationEnv(**kw), actions)
    assert same(a, b)
    # pickle round-trip in the middle of an episode continues identically
    env = TetherLibrationEnv(**kw)
    env.reset(seed=0)
    for k in range(20):
        env.step(actions[k])
    clone = pickle.loads(pickle.dumps(env))
    rest_a = [env.step(x) for x in actions[20:]]
    rest_b = [clone.step(x) for x in actions[20:]]
    assert same(rest_a, rest_b)
    assert same(rest_a, a[21:])
    # a different seed gives a different start
    c = TetherLibrationEnv(**kw).reset(seed=2)
    assert not same(a[0], c)


# --- reward, info, observation ---------------------------------------------------------------------
def test_reward_is_weighted_sum_of_terms():
    weights = dict(theta_cost_weight=0.7, phi_cost_weight=1.3, current_cost_weight=0.2, length_cost_weight=3.0,
                   deflection_cost_weight=0.5, thrust_cost_weight=2.0)
    env = TetherLibrationEnv(duration=0.05, **weights)
    env.reset(seed=3)
    w = [weights[f"{n}_cost_weight"] for n in COST_NAMES]
    rng = np.random.default_rng(0)
    previous_impulse = 0.0
    for _ in range(30):
        obs, reward, term, trunc, info = env.step(rng.uniform(-1, 1, 4).astype(np.float32))
        assert type(reward) is float and type(term) is bool and type(trunc) is bool
        terms = [info[f"cost_{n}"] for n in COST_NAMES]
        assert reward == -(w[0] * terms[0] + w[1] * terms[1] + w[2] * terms[2] + w[3] * terms[3] + w[4] * terms[4]
                           + w[5] * terms[5])
        dtau = W * env.config.control_dt
        assert info["cost_theta"] == pytest.approx(0.5 * info["theta"] ** 2 * dtau, rel=1e-12)
        assert info["cost_phi"] == pytest.approx(0.5 * info["phi"] ** 2 * dtau, rel=1e-12)
        assert info["cost_current"] == pytest.approx(0.5 * (info["current"] / 1.75) ** 2 * dtau, rel=1e-12)
        assert info["cost_length"] == pytest.approx(0.5 * ((info["length"] - 20000.0) / 20000.0) ** 2 * dtau,
                                                    rel=1e-12, abs=1e-300)
        d = info["deflection"] / 1000.0
        assert info["cost_deflection"] == pytest.approx(0.5 * (d[0] ** 2 + d[1] ** 2) * dtau, rel=1e-12, abs=1e-300)
        t = env.config.tether
        step_impulse = info["impulse"][1] - previous_impulse
        previous_impulse = info["impulse"][1]
        assert info["cost_thrust"] == pytest.approx(
            W * step_impulse / (t.current_limit * t.full_length * t.field_scale), rel=1e-12, abs=1e-300)
        if term or trunc:
            break


def test_info_and_observation_contents():
    env = TetherLibrationEnv(**QUIET)
    obs, info = env.reset(seed=0, options={"initial": {"theta_deg": 3.0, "phi_deg": -4.0, "phi_rate": 1e-5}})
    for key in ("time_s", "theta", "phi", "theta_rate", "phi_rate", "length", "length_rate", "current", "tension",
                "offset", "deflection", "energy"):
        assert key in info
    assert info["theta"] == pytest.approx(math.radians(3.0), abs=1e-6)
    assert info["phi"] == pytest.approx(math.radians(-4.0), abs=1e-6)
    assert info["phi_rate"] == pytest.approx(1e-5, rel=1e-3)
    assert info["length"] == pytest.approx(20000.0)
    o = dict(zip(OBS_NAMES, obs.tolist()))
    assert o["theta"] == pytest.approx(math.radians(3.0) / 0.2, rel=1e-5)
    assert o["phi"] == pytest.approx(math.radians(-4.0) / 0.2, rel=1e-5)
    assert o["length"] == pytest.approx(1.0) and o["target_length"] == 1.0
    assert o["tension"] == pytest.approx(info["tension"] / equilibrium_tension(env.config.tether, 20000.0), rel=1e-5)
    assert o["cos_phase"] == 1.0 and o["sin_phase"] == 0.0
    b = np.array([o["field_x"], o["field_y"], o["field_z"]])
    assert np.allclose(b, [0.0, math.sin(math.radians(51.2)), math.cos(math.radians(51.2))], atol=1e-6)
    # action mapping: current, tension, attachment velocity
    obs, r, term, trunc, info = env.step(np.array([0.5, 0.0, 0.2, -0.4], dtype=np.float32))
    assert info["current"] == pytest.approx(0.5 * 1.75)
    assert env._buf.ctrl[1] == pytest.approx(equilibrium_tension(env.config.tether, 20000.0))
    assert np.allclose(env._buf.ctrl[2:], [1.0, -2.0])
    assert np.allclose(info["offset"], [1.0, -2.0], atol=1e-9)  # 1 s at (1, -2) m/s
    # out-of-range actions are clipped
    e1, e2 = TetherLibrationEnv(), TetherLibrationEnv()
    e1.reset(seed=0)
    e2.reset(seed=0)
    assert same(e1.step(np.array([5, -3, 2, -9], np.float32)), e2.step(np.array([1, -1, 1, -1], np.float32)))
    # task targets
    assert TetherLibrationEnv(task="retrieval").reset(seed=0)[1]["target_length"] == pytest.approx(400.0)
    info = TetherLibrationEnv(task="deployment", **QUIET).reset(seed=0)[1]
    assert info["length"] == pytest.approx(400.0) and info["phi"] == pytest.approx(math.radians(30.0), abs=1e-6)
    assert info["length_rate"] == pytest.approx(15.0)


def test_disabled_actuators_are_passive():
    env = TetherLibrationEnv(actuators=("current",), **QUIET)
    env.reset(seed=0)
    for _ in range(5):
        _, _, _, _, info = env.step(np.array([1.0], np.float32))
    assert info["current"] == pytest.approx(1.75)
    assert np.all(info["offset"] == 0.0)
    assert info["length"] == pytest.approx(20000.0, abs=1e-9)  # reel locked
    assert info["length_rate"] == 0.0


# --- episode end --------------------------------------------------------------------------------------
def test_truncation_at_duration():
    env = TetherLibrationEnv(duration=0.01, control_dt=2.0)
    n = env.config.max_steps
    assert n == math.ceil(0.01 / (2.0 * W))
    env.reset(seed=0)
    for k in range(n):
        _, _, term, trunc, _ = env.step(np.zeros(4, np.float32))
        assert not term
        assert trunc == (k == n - 1)
    with pytest.raises(RuntimeError):
        env.step(np.zeros(4, np.float32))


def _released_unstretched(control_dt: float, seconds: float, max_slack_s: float):
    """A 20 km tether on the local vertical released at its natural length (no stretch), reel
    locked, no current: its axial mode (64 s period) takes it slack at the deployer for up to
    29 s a cycle. Returns each step's unbroken slack time [s], deployer tension [N] and the
    termination reason."""
    from tether_env.core.envstep import EP_SLACK

    env = TetherLibrationEnv(actuators=("current",), control_dt=control_dt, max_slack_s=max_slack_s,
                             attachment_law="wave_absorbing")
    env.reset(seed=0, options={"initial": {"theta_deg": 0.0, "phi_deg": 0.0}})
    env.unwrapped.sim.scale_stretch(-1.0)
    slack, tension, reason = [], [], None
    for _ in range(int(round(seconds / control_dt))):
        _, _, term, _, info = env.step(np.zeros(1, np.float32))
        slack.append(float(env.unwrapped._buf.episode[EP_SLACK]))
        tension.append(info["tension"])
        if term:
            reason = info["termination_reason"]
            break
    return np.array(slack), np.array(tension), reason


def test_slack_is_timed_within_a_step_longer_than_max_slack():
    """Persistent slack is zero deployer tension without a break for more than ``max_slack_s``.
    Steps of 150 s (the wave law's inner loop of 1 s inside) time it like steps of 1 s: the same
    trajectory, the same unbroken slack time at every instant both see, the same verdict. A step
    that merely ends in one of the tether's short slack spells (at 150 s here) does not end the
    episode, as it did when the tension was sampled once a step and the step charged whole."""
    fine, fine_tension, fine_reason = _released_unstretched(1.0, 600.0, 60.0)
    coarse, coarse_tension, coarse_reason = _released_unstretched(150.0, 600.0, 60.0)
    assert np.array_equal(coarse_tension, fine_tension[149::150])  # the same motion
    assert coarse_tension[0] == 0.0  # the first 150 s step ends slack
    spells = int(np.sum(np.diff((fine_tension <= 0.0).astype(int)) == 1))
    assert spells >= 5 and 20.0 <= fine.max() < 60.0  # slack every cycle, never for a minute
    assert fine_reason is None and coarse_reason is None
    assert np.array_equal(coarse, fine[149::150])
    # with max_slack_s = 5 s both end in the first spell longer than 5 s
    fine, _, fine_reason = _released_unstretched(1.0, 600.0, 5.0)
    coarse, _, coarse_reason = _released_unstretched(150.0, 600.0, 5.0)
    assert "slack" in fine_reason and "slack" in coarse_reason
    assert len(coarse) == math.ceil(len(fine) / 150.0)


def test_termination_reasons():
    # deflection beyond the limit
    env = TetherLibrationEnv(max_deflection=1e-3)
    env.reset(seed=0)
    _, _, term, _, info = env.step(np.array([1.0, 0.0, 1.0, 1.0], np.float32))
    assert term and "deflection" in info["termination_reason"]
    # persistent slack: zero tension commanded (rigid: the measured tension is the commanded one)
    env = TetherLibrationEnv(model="rigid", actuators=("tension",), max_slack_s=5.0, control_dt=1.0)
    env.reset(seed=0)
    for k in range(6):
        _, _, term, _, info = env.step(np.array([-1.0], np.float32))
        assert term == (k == 5)
    assert "slack" in info["termination_reason"]
    # tumbling (the simulator's reason)
    for model in ("rigid", "flexible"):
        env = TetherLibrationEnv(model=model, actuators=("current",), control_dt=20.0)
        env.reset(seed=0, options={"initial": {"theta_deg": 80.0, "theta_rate": 0.01}})
        for _ in range(50):
            _, _, term, trunc, info = env.step(np.zeros(1, np.float32))
            if term:
                break
        assert term and "tumbling" in info["termination_reason"], model


# --- rendering -------------------------------------------------------------------------------------------
@pytest.mark.parametrize("model", ["flexible", "rigid"])
def test_render_modes(model):
    env = TetherLibrationEnv(model=model, render_mode="rgb_array")
    env.reset(seed=0)
    env.step(np.array([1.0, 0.0, 1.0, -1.0], np.float32))
    frame = env.render()
    assert isinstance(frame, np.ndarray) and frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.shape[0] >= 100 and frame.shape[1] >= 100 and frame.std() > 0
    env.close()
    env = TetherLibrationEnv(model=model, render_mode="human")  # headless: draws off-screen, returns None
    env.reset(seed=0)
    env.step(env.action_space.sample())
    assert env.render() is None
    env.close()
    assert TetherLibrationEnv.metadata["render_fps"] > 0
    with pytest.warns(UserWarning):
        TetherLibrationEnv().render()


# --- invalid input ----------------------------------------------------------------------------------
def test_unknown_kwarg_is_type_error():
    with pytest.raises(TypeError):
        TetherLibrationEnv(not_a_kwarg=1)
    with pytest.raises(TypeError):
        gym.make(ENV_ID, controldt=1.0)


BAD_VALUES = [
    ("model", "elastic", "flexible"), ("task", "docking", "stationkeeping"), ("dipole", "quadrupole", "nontilted"),
    ("inclination_deg", 200.0, "[0, 180]"), ("inclination_deg", float("nan"), "[0, 180]"),
    ("inclination_deg", "abc", "[0, 180]"), ("n_elements", 1, "[2, 2000]"), ("n_elements", 4.5, "[2, 2000]"),
    ("n_elements", True, "[2, 2000]"), ("control_dt", 0.0, "[0.05, 600]"), ("control_dt", 1000.0, "[0.05, 600]"),
    ("duration", 0.0, "(0, 1000]"), ("duration", -1.0, "(0, 1000]"), ("actuators", (), "subset"),
    ("actuators", ("thrusters",), "subset"), ("actuators", ("current", "current"), "subset"),
    ("actuators", 3, "subset"), ("theta_cost_weight", -1.0, "[0, 1e+06]"), ("phi_cost_weight", math.inf, "[0, 1e+06]"),
    ("current_cost_weight", -0.1, "[0, 1e+06]"), ("length_cost_weight", None, "[0, 1e+06]"),
    ("deflection_cost_weight", -2.0, "[0, 1e+06]"), ("theta_range_deg", 50.0, "[0, 45]"),
    ("phi_range_deg", -1.0, "[0, 45]"), ("rate_range", 1.0, "[0, 0.01]"), ("length_range_m", -5.0, "[0, 5000]"),
    ("obs_noise_scale", -0.1, "[0, 10]"), ("attachment_speed", 0.0, "(0, 10]"), ("attachment_speed", 11.0, "(0, 10]"),
    ("max_deflection", 0.0, "(0, 100000]"), ("max_slack_s", -1.0, "[0, 100000]"), ("axial_damping", -5.0, "[0, 1e+09]"), ("render_mode", "ascii", "rgb_array"),
    ("render_exaggeration", 0.0, "(0, 10000]"),
]


@pytest.mark.parametrize("name,value,expected", BAD_VALUES)
def test_bad_values_are_value_errors(name, value, expected):
    with pytest.raises(ValueError, match=name) as err:
        TetherLibrationEnv(**{name: value})
    assert expected in str(err.value)


def test_bad_actions_and_options():
    env = TetherLibrationEnv()
    twin = TetherLibrationEnv()
    env.reset(seed=0)
    twin.reset(seed=0)
    env.step(np.full(4, 0.3, np.float32))
    twin.step(np.full(4, 0.3, np.float32))
    before = (env.sim.state.pos.copy(), env.sim.state.vel.copy(), env._buf.meas.copy(), env._steps)
    for bad in (np.array([np.nan, 0, 0, 0], np.float32), np.array([0, np.inf, 0, 0]), [0.0, 0.0, -np.inf, 0.0]):
        with pytest.raises(ValueError, match="finite"):
            env.step(bad)
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(3, np.float32))
    after = (env.sim.state.pos, env.sim.state.vel, env._buf.meas, env._steps)
    assert all(np.array_equal(x, y) for x, y in zip(before[:3], after[:3])) and before[3] == after[3]
    a = np.full(4, -0.2, np.float32)
    assert same(env.step(a), twin.step(a))  # the state was left untouched
    rigid = TetherLibrationEnv(model="rigid")
    rigid.reset(seed=0)
    with pytest.raises(ValueError, match="finite"):
        rigid.step(np.array([0, 0, np.nan, 0], np.float32))
    # reset options
    for opts in ({"bogus": 1}, {"initial": {"theta": 1.0}}, {"initial": {"theta_deg": 120.0}},
                 {"initial": {"length_m": -1.0}}, {"initial": {"phi_deg": float("nan")}}, {"initial": 3}):
        with pytest.raises(ValueError):
            env.reset(seed=0, options=opts)
    with pytest.raises(RuntimeError):
        TetherLibrationEnv(model="rigid").step(np.zeros(4, np.float32))


# --- physics through the environment -------------------------------------------------------------
def _zero_crossing_period(t, x):
    """Mean period from linearly interpolated zero crossings (two per period)."""
    s = np.sign(x)
    idx = np.nonzero(s[:-1] * s[1:] < 0)[0]
    tc = t[idx] - x[idx] * (t[idx + 1] - t[idx]) / (x[idx + 1] - x[idx])
    assert len(tc) >= 4
    return 2.0 * np.mean(np.diff(tc))


@pytest.mark.parametrize("model", ["rigid", "flexible"])
def test_small_librations_at_analytic_periods(model):
    """Only the current enabled, zero action: in-plane 2 pi/(sqrt(3) w), out-of-plane 2 pi/(2 w)."""
    env = TetherLibrationEnv(model=model, actuators=("current",), control_dt=20.0, duration=11.0, **QUIET)
    env.reset(seed=0, options={"initial": {"theta_deg": 1.0, "phi_deg": 1.0}})
    t, th, ph = [], [], []
    while True:
        _, _, term, trunc, info = env.step(np.zeros(1, np.float32))
        assert not term
        t.append(info["time_s"])
        th.append(info["theta"])
        ph.append(info["phi"])
        if trunc:
            break
    t, th, ph = map(np.asarray, (t, th, ph))
    assert _zero_crossing_period(t, th) == pytest.approx(2 * math.pi / (math.sqrt(3) * W), rel=0.03)
    assert _zero_crossing_period(t, ph) == pytest.approx(2 * math.pi / (2 * W), rel=0.03)
    assert 2 * math.pi / (math.sqrt(3) * W) == pytest.approx(3081, abs=1)


# --- vectorized use -------------------------------------------------------------------------------
def _single_env_steps(seed, actions):
    """Observations, rewards and termination flags of one env stepped by hand with ``actions``."""
    env = gym.make(ENV_ID, duration=SHORT)
    obs, _ = env.reset(seed=seed)
    out = [(obs, None, None)]
    for a in actions:
        obs, r, term, trunc, _ = env.step(a)
        out.append((obs, r, term or trunc))
    return out


def test_async_vector_env():
    """Gymnasium's AsyncVectorEnv (spawned workers): each copy steps exactly as a single env, step by step."""
    rng = np.random.default_rng(5)
    actions = rng.uniform(-1.0, 1.0, size=(3, 2, 4)).astype(np.float32)
    venv = gym.vector.AsyncVectorEnv([lambda: gym.make("tether_env:" + ENV_ID, duration=SHORT) for _ in range(2)],
                                     context="spawn")
    obs, _ = venv.reset(seed=[0, 1])
    steps = [(obs, None)]
    for a in actions:
        obs, rew, term, trunc, _ = venv.step(a)
        steps.append((obs, rew))
    venv.close()
    for i, seed in enumerate((0, 1)):
        single = _single_env_steps(seed, actions[:, i])
        for (vobs, vrew), (sobs, srew, _) in zip(steps, single):
            np.testing.assert_array_equal(vobs[i], sobs)
            if srew is not None:
                assert vrew[i] == srew


def test_sb3_subproc_vec_env():
    """SB3's SubprocVecEnv (forked workers): each copy steps exactly as a single env seeded ``seed + i``."""
    from stable_baselines3.common.vec_env import SubprocVecEnv

    rng = np.random.default_rng(6)
    actions = rng.uniform(-1.0, 1.0, size=(3, 2, 4)).astype(np.float32)
    venv = SubprocVecEnv([lambda: gym.make(ENV_ID, duration=SHORT) for _ in range(2)], start_method="fork")
    venv.seed(10)
    steps = [(venv.reset(), None)]
    for a in actions:
        obs, rew, done, _ = venv.step(a)
        steps.append((obs, rew))
    venv.close()
    for i in range(2):
        single = _single_env_steps(10 + i, actions[:, i])
        for (vobs, vrew), (sobs, srew, _) in zip(steps, single):
            np.testing.assert_array_equal(vobs[i], sobs)
            if srew is not None:
                assert vrew[i] == srew


def test_range_and_range_rate_observation():
    """Entries 20-21: the range rate is the time derivative of the range (central differences)."""
    env = TetherLibrationEnv(task="deployment", actuators=("tension",), control_dt=1.0)
    obs, _ = env.reset(seed=3)
    rng_, rate = [obs[20] * env.config.tether.full_length], [obs[21] * 10.0]
    for _ in range(60):
        obs, *_ = env.step(np.zeros(1, dtype=np.float32))
        rng_.append(obs[20] * env.config.tether.full_length)
        rate.append(obs[21] * 10.0)
    rng_, rate = np.array(rng_, dtype=float), np.array(rate, dtype=float)
    central = (rng_[2:] - rng_[:-2]) / 2.0
    assert rate[1:-1] == pytest.approx(central, abs=0.02 * np.abs(rate).max())
    assert rng_[0] == pytest.approx(400.0, rel=1e-3)


def test_tension_channel_reaches_tension_max_at_any_length():
    env = TetherLibrationEnv(task="deployment", actuators=("tension",), control_dt=1.0)
    env.reset(seed=0)
    tether = env.config.tether
    top = env.config.full_action_tension
    length = env._buf.meas[M_LENGTH]
    teq = equilibrium_tension(tether, length)
    env.step(np.array([0.5], dtype=np.float32))
    assert env._buf.ctrl[1] == pytest.approx(teq + 0.5 * (top - teq))
    assert top == pytest.approx(2.0 * equilibrium_tension(tether, tether.full_length))
    length = env._buf.meas[M_LENGTH]  # T_eq is taken at the length measured before the step
    env.step(np.array([-0.5], dtype=np.float32))
    assert env._buf.ctrl[1] == pytest.approx(0.5 * equilibrium_tension(tether, length))
    with pytest.raises(ValueError, match="tension_max"):
        TetherLibrationEnv(tension_max=1e6)


@pytest.mark.parametrize("duration,control_dt", [(25.0, 1.0), (5.0, 0.5), (40.0, 10.0)])
def test_gym_make_honours_any_duration(duration, control_dt):
    """An episode lasts ``duration`` rad of orbit whatever ``control_dt`` (no registered step limit cuts it)."""
    env = gym.make(ENV_ID, duration=duration, control_dt=control_dt, actuators=("current",), **QUIET)
    env.reset(seed=0)
    steps, trunc, info = 0, False, {}
    while not trunc:
        _, _, term, trunc, info = env.step(np.zeros(1, np.float32))
        assert not term
        steps += 1
    assert steps == math.ceil(duration / (W * control_dt) - 1e-9)
    assert info["time_s"] * W >= duration - 1e-9 and (info["time_s"] - control_dt) * W < duration
    env.close()


def test_scenario_is_the_former_name_of_task():
    with pytest.warns(DeprecationWarning, match="task"):
        env = TetherLibrationEnv(scenario="retrieval")
    assert env.config.task == "retrieval"
    assert TetherLibrationEnv(task="case2").config.task == "stationkeeping"  # the paper's name
    with pytest.raises(TypeError, match="not both"):
        TetherLibrationEnv(task="retrieval", scenario="retrieval")


def test_system_kwargs_reach_the_simulator():
    """Any TetherParams / NumericsParams / InitialSpread field is a kwarg, validated where it is declared."""
    env = TetherLibrationEnv(subsatellite_mass=300.0, inclination_deg=30.0, n_elements=20, theta_range_deg=0.0)
    assert env.config.tether.subsatellite_mass == 300.0 and env.sim.kp.m2 == 300.0
    assert env.sim.kp.inclination == pytest.approx(math.radians(30.0)) and env.sim.kp.n_total == 20
    assert env.config.spread.theta_range_deg == 0.0
    with pytest.raises(ValueError, match="subsatellite_mass"):
        TetherLibrationEnv(subsatellite_mass=-1.0)


def test_tension_ratio_map_has_the_same_relative_step_at_every_length():
    """``tension_ratio = R``: ``T = T_eq(l) R^a`` against the analytic ``T_eq`` (Eq. 3's radial
    equilibrium), at the deployed length before the step; the codec inverts it; bad R refused."""
    ratio = 4.0
    env = TetherLibrationEnv(task="retrieval", actuators=("tension",), control_dt=1.0, tension_ratio=ratio)
    env.reset(seed=0)
    tether = env.config.tether
    for a in (-1.0, -0.3, 0.0, 0.5, 1.0):
        length = env._buf.meas[M_LENGTH]
        env.step(np.array([a], dtype=np.float32))
        assert env._buf.ctrl[1] == pytest.approx(equilibrium_tension(tether, length) * ratio ** a, rel=1e-6)
    codec = env.config.codec
    for length in (20000.0, 400.0):  # the piecewise-linear map's +0.01 step: 1 % vs 104 % of T_eq
        teq = equilibrium_tension(tether, length)
        assert codec.tension(0.1, length) / teq == pytest.approx(ratio ** 0.1, rel=1e-9)
        a = codec.action_from_controls(0.0, 2.0 * teq, None, length)
        assert float(a[0]) == pytest.approx(0.5, abs=1e-6)  # 2 T_eq = 4^(1/2) T_eq
    assert codec.action_from_controls(0.0, 0.0, None, 400.0)[0] == -1.0  # zero tension: the bottom of the map
    big = TetherLibrationEnv(task="retrieval", actuators=("tension",), tension_ratio=1e4).config.codec
    assert big.tension(1.0, 20000.0) == pytest.approx(tether.tension_limit)  # never above the deployer's limit
    linear = TetherLibrationEnv(task="retrieval", actuators=("tension",)).config.codec
    teq = equilibrium_tension(tether, 400.0)
    assert linear.tension(0.01, 400.0) / teq - 1.0 > 1.0  # why the ratio map exists
    for bad in (1.0, 0.5, -2.0, 1e5):
        with pytest.raises(ValueError, match="tension_ratio"):
            TetherLibrationEnv(tension_ratio=bad)
