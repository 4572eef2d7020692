"""Nothing a user types breaks the environment: one test per class of defect a fuzzer found.

Each test states what a user sees: an input the model cannot use is refused at ``gym.make`` or
``reset`` with a ``ValueError`` naming the parameter, its unit and its range; an accepted input
runs, and a step that ends in a diverging state still hands out a finite reward within
``EnvConfig.reward_bound``.
"""
from __future__ import annotations

import decimal
import math
import os
import pickle
import re

import gymnasium as gym
import numpy as np
import pytest

from bitwise import same

import tether_env  # noqa: F401  (registers the environment)
from tether_env import ENV_ID
from tether_env.core.envstep import COST_CLIP, COST_NAMES, E_IMPULSE_PREVIOUS, M_DEFL_IN, M_DEFL_OUT, cost_terms
from tether_env.core.state import SV_ITERS, SV_LIMIT, SV_STEPS
from tether_env.core.status import STATUS_MESSAGES, STATUS_NEWTON, STATUS_NONFINITE, STATUS_WORK
from tether_env.env import TetherLibrationEnv
from tether_env.env.config import MAX_STEP_WORK, EnvConfig, step_work
from tether_env.env.rewards import reward
from tether_env.env.vector import TetherLibrationVectorEnv, make_sb3_vec
from tether_env.sim.params import RANDOMIZABLE, TetherParams

SHORT = dict(control_dt=10.0, duration=0.12)  # 11 steps an episode


def _refused(match: str, **kwargs) -> str:
    """The message of the ``ValueError`` that ``gym.make(ENV_ID, **kwargs)`` raises (it must match ``match``)."""
    with pytest.raises(ValueError, match=match) as e:
        gym.make(ENV_ID, **kwargs)
    return str(e.value)


# --- crashes on accepted inputs ------------------------------------------------------------------
@pytest.mark.parametrize("name, unit", [("current_limit", "A"), ("dipole_strength", "T m^3"), ("offset_limit", "m")])
def test_zero_scale_limits_are_refused_at_make(name, unit):
    """A zero limit the environment divides by is outside its range at make; the message says how to
    switch the actuator off instead."""
    msg = _refused(name, **{name: 0.0})
    assert f"{name} must be in (0, " in msg and f"] {unit}" in msg and "got 0.0" in msg
    if name != "dipole_strength":
        assert "leave" in msg and "actuators" in msg  # the way to switch it off
    env = gym.make(ENV_ID, **{name: 1e-6}, **SHORT)  # any positive value works
    env.reset(seed=0)
    obs, r, *_ = env.step(np.zeros(env.action_space.shape))
    assert np.all(np.isfinite(obs)) and math.isfinite(r)


def test_current_switched_off_by_the_actuators():
    """The documented way to have no control current: leave it out of ``actuators``."""
    env = gym.make(ENV_ID, actuators=("tension", "offset"), **SHORT)
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.ones(env.action_space.shape))
    assert info["current"] == 0.0


@pytest.mark.parametrize("name, text, where", [
    ("subsatellite_mass", "100", "tether"), ("control_dt", "1.0", None), ("mission_current", "0.5", None),
    ("theta_cost_weight", "2", None), ("duration", "5", None),
])
def test_numeric_strings_are_converted_once(name, text, where):
    """A number spelt as a string (as YAML or a command line gives it) is stored as a float."""
    cfg = gym.make(ENV_ID, **{name: text}).unwrapped.config
    value = getattr(cfg.tether if where else cfg, name)
    assert type(value) is float and value == float(text)


def test_decimals_and_numpy_scalars_are_converted():
    cfg = EnvConfig.from_kwargs(control_dt=decimal.Decimal("2.5"), subsatellite_mass=np.float32(50.0))
    assert type(cfg.control_dt) is float and cfg.control_dt == 2.5
    assert type(cfg.tether.subsatellite_mass) is float and cfg.tether.subsatellite_mass == 50.0


@pytest.mark.parametrize("name, value, unit", [
    ("control_dt", "abc", "s"), ("subsatellite_mass", "heavy", "kg"), ("control_dt", True, "s"),
    ("subsatellite_mass", 1 + 2j, "kg"), ("control_dt", np.array([1.0, 2.0]), "s"),
])
def test_non_numbers_are_refused_naming_the_kwarg_and_unit(name, value, unit):
    msg = _refused(name, **{name: value})
    assert re.match(rf"{name} must be a real number in [\[(][-+\de.]+, [-+\de.]+\] {re.escape(unit)}, got ", msg), msg


# --- values that run away ------------------------------------------------------------------------
def test_rigid_retrieval_with_negative_tension_stays_within_the_full_length():
    """The rigid reel stops at the full length and the reel speed limit."""
    env = gym.make(ENV_ID, model="rigid", task="retrieval", control_dt=600.0)
    cfg = env.unwrapped.config
    channel = cfg.actuators.index("tension")
    env.reset(seed=0)
    action = np.zeros(env.action_space.shape)
    action[channel] = -0.5
    lengths = []
    for _ in range(30):
        _, r, term, trunc, info = env.step(action)
        lengths.append(info["length"])
        assert abs(info["length_rate"]) <= cfg.tether.reel_speed_limit * (1 + 1e-9)
        assert abs(r) <= cfg.reward_bound
        if term or trunc:
            break
    assert max(lengths) <= cfg.tether.full_length * (1 + 1e-12)
    assert max(lengths) > 0.99 * cfg.tether.full_length  # it did pay out, to the end of the tether


def test_cost_terms_are_clipped_so_a_diverging_state_keeps_the_reward_bound():
    """A deflection of 9e20 m (seen at a terminating step) costs no more than COST_CLIP km would."""
    cfg = EnvConfig()
    kcfg = cfg.kernel_config()
    meas = cfg.new_buffers().meas.copy()
    meas[M_DEFL_IN] = meas[M_DEFL_OUT] = 9e20
    terms = np.zeros(len(COST_NAMES))
    cost_terms(meas, kcfg, terms)
    r = reward(cfg.weights, terms.tolist())
    assert math.isfinite(r) and 0.0 < -r <= cfg.reward_bound
    d = COST_CLIP  # km, the clip
    assert terms[COST_NAMES.index("deflection")] == pytest.approx(0.5 * kcfg.dtau * 2 * d * d)


def test_a_terminating_step_of_a_runaway_tether_has_a_bounded_reward():
    """A tether too soft for the gravity gradient (EA 6.9 N) at 575 s steps ends as diverged, its state
    finite, its reward within the bound."""
    env = gym.make(ENV_ID, axial_stiffness=6.9, control_dt=575.0)
    cfg = env.unwrapped.config
    env.reset(seed=0)
    for _ in range(20):
        obs, r, term, trunc, info = env.step(np.ones(env.action_space.shape))
        assert math.isfinite(r) and abs(r) <= cfg.reward_bound
        assert np.all(np.isfinite(obs)) and env.observation_space.contains(obs)
        if term:
            break
    assert term and "diverged" in info["termination_reason"]
    assert np.all(np.isfinite(env.unwrapped.node_positions()))


def test_the_reward_bound_is_the_kernels_worst_step():
    """``EnvConfig.reward_bound`` is the reward of the worst step the compiled cost kernel can score:
    every scaled quantity far beyond the clip (angles, current, length, both deflections, the impulse of
    either sign) gives ``-reward_bound``, and no finite measurement gives less."""
    cfg = EnvConfig(control_dt=2.0, deflection_cost_weight=3.0, current_cost_weight=0.5,
                    length_cost_weight=2.0, thrust_cost_weight=1.5)
    kcfg = cfg.kernel_config()
    meas = cfg.new_buffers().meas.copy()
    terms = np.zeros(len(COST_NAMES))
    worst = 0.0
    for sign in (-1.0, 1.0):
        meas[:] = sign * 1e30  # every measured quantity, the impulse of this step included
        meas[E_IMPULSE_PREVIOUS] = 0.0
        cost_terms(meas, kcfg, terms)
        worst = min(worst, reward(cfg.weights, terms.tolist()))
    assert worst == pytest.approx(-cfg.reward_bound, rel=1e-12)
    rng = np.random.default_rng(0)
    for _ in range(200):
        meas[:] = rng.standard_normal(meas.shape) * 10.0 ** rng.uniform(-3, 30, meas.shape)
        cost_terms(meas, kcfg, terms)
        assert reward(cfg.weights, terms.tolist()) >= -cfg.reward_bound * (1 + 1e-12)


# --- steps that never end -------------------------------------------------------------------------
def test_explicit_step_of_unbounded_work_is_refused_with_the_substep_count():
    """Explicit integrator, axial_damping 1e9 N s, 600 s steps: 1.6e10 substeps a step, refused at make."""
    msg = _refused("control_dt", integrator="explicit", axial_damping=1e9, control_dt=600.0)
    assert "1.62e+10 explicit integrator steps" in msg
    assert "a smaller control_dt" in msg and "integrator='implicit'" in msg and "less axial_damping" in msg


def test_explicit_default_step_of_a_very_soft_tether_is_within_the_time_step_range():
    """A soft, heavy tether's explicit stability limit is beyond the 10 s a time_step may be: the default step
    stays within it."""
    kw = dict(integrator="explicit", n_elements=30, axial_stiffness=1.0, linear_density=10.0, control_dt=37.5)
    env = gym.make(ENV_ID, **kw)
    cfg = env.unwrapped.config
    assert cfg.time_step <= 10.0 and cfg.n_substeps == 4
    env.reset(seed=0)
    obs, r, *_ = env.step(np.zeros(env.action_space.shape))
    assert np.all(np.isfinite(obs)) and abs(r) <= cfg.reward_bound


def test_rigid_long_steps_are_one_compiled_call_or_refused():
    """Rigid model, 600 s steps with 0.012 s inner intervals: within the work bound and one compiled step
   ; a thousand times finer is refused."""
    kw = dict(model="rigid", control_dt=600.0, inner_dt=0.012, mission_current=0.5)
    env = gym.make(ENV_ID, **kw)
    cfg = env.unwrapped.config
    assert cfg.n_inner == 50_000 and step_work(cfg) <= MAX_STEP_WORK
    env.reset(seed=0)
    _, r, *_ = env.step(np.zeros(env.action_space.shape))
    assert math.isfinite(r) and abs(r) <= cfg.reward_bound
    msg = _refused("control_dt", **dict(kw, inner_dt=1.2e-5))
    assert "5e+07 inner intervals" in msg and "a larger inner_dt" in msg


# --- the Newton solver ----------------------------------------------------------------------------
def test_newton_failure_has_its_own_reason():
    """A Newton solve that fails even at 1/64 of the step ends the episode with its own reason: the state
    is finite and restored, not 'non-finite'."""
    env = gym.make(ENV_ID, **SHORT)
    env.reset(seed=0)
    sim = env.unwrapped.sim
    sim.kp = sim.kp._replace(newton_max_iterations=1, newton_tolerance=1e-30)  # no solve can converge
    pos = sim.state.pos.copy()
    obs, r, term, _, info = env.step(np.ones(env.action_space.shape))
    assert term and info["termination_reason"] == STATUS_MESSAGES[STATUS_NEWTON]
    assert "Newton" in info["termination_reason"] and "non-finite" not in info["termination_reason"]
    assert STATUS_MESSAGES[STATUS_NEWTON] != STATUS_MESSAGES[STATUS_NONFINITE]
    assert np.array_equal(sim.state.pos, pos) and np.all(np.isfinite(obs)) and math.isfinite(r)


def test_newton_budget_of_a_step_ends_the_episode_with_its_reason():
    """A step that uses up its Newton budget stops with its own reason and the state of its start."""
    env = gym.make(ENV_ID, **SHORT).unwrapped
    assert env.config.newton_budget >= 24.0 * env.config.n_substeps  # the default budget: far above normal use
    env.reset(seed=0)
    env._kernel_cfg = env._kernel_cfg._replace(newton_budget=3.0)  # fewer iterations than one step needs
    pos = env.sim.state.pos.copy()
    obs, r, term, _, info = env.step(np.ones(env.action_space.shape))
    assert term and info["termination_reason"] == STATUS_MESSAGES[STATUS_WORK]
    assert np.array_equal(env.sim.state.pos, pos) and np.all(np.isfinite(obs)) and math.isfinite(r)
    assert env.sim.work.solver[SV_LIMIT] == 0.0  # the simulator's own advance has no limit afterwards


def test_smallest_newton_iteration_limit_is_usable_with_bang_bang():
    """The documented minimum of newton_max_iterations runs bang-bang episodes; below it is refused
    naming the range."""
    msg = _refused("newton_max_iterations", newton_max_iterations=4)
    assert "newton_max_iterations must be an integer in [5, 200]" in msg
    env = gym.make(ENV_ID, newton_max_iterations=5, control_dt=1.0, duration=0.03)
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    for _ in range(40):  # 26 steps an episode
        _, r, term, trunc, info = env.step(rng.choice([-1.0, 1.0], size=env.action_space.shape))
        assert not term, info.get("termination_reason")
        if trunc:
            break
    assert trunc


def test_solver_statistics_start_again_at_reset():
    env = gym.make(ENV_ID, **SHORT)
    env.reset(seed=0)
    for _ in range(3):
        env.step(np.ones(env.action_space.shape))
    solver = env.unwrapped.sim.work.solver
    assert solver[SV_ITERS] > 0 and solver[SV_STEPS] > 0
    env.reset(seed=1)
    assert not solver.any()  # the documented "until reset"


# --- actions and reset options ----------------------------------------------------------------------
@pytest.mark.parametrize("action", [np.full(4, 0.5 + 0.5j), "0.5", "abc", {"current": 0.5}, [None] * 4,
                                    np.zeros(4, dtype=bool)],
                         ids=["complex", "numeric-string", "string", "dict", "objects", "booleans"])
def test_non_real_actions_are_refused_naming_the_action(action):
    for kwargs in ({}, dict(actuators=("current",))):  # a one-channel env too
        env = gym.make(ENV_ID, **kwargs).unwrapped
        env.reset(seed=0)
        before = env.sim.state.pos.copy()
        with pytest.raises(ValueError, match=r"^action must be an array of real numbers of shape"):
            env.step(action)
        assert np.array_equal(env.sim.state.pos, before)


def test_vector_actions_are_refused_naming_the_actions():
    venv = TetherLibrationVectorEnv(num_envs=2, **SHORT)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match=r"^actions must be an array of real numbers of shape \(2, 4\)"):
        venv.step(np.zeros((2, 4), dtype=complex))


def test_reset_option_rates_are_checked_in_rad_per_s():
    """A rate of 1 rad/s is refused in rad/s with the range in rad/s (not 'in [-10, 10], got 849.27')."""
    env = gym.make(ENV_ID)
    w = env.unwrapped.config.tether.orbit_rate
    with pytest.raises(ValueError) as e:
        env.reset(seed=0, options={"initial": {"theta_rate": 1.0}})
    msg = str(e.value)
    assert "options['initial']['theta_rate']" in msg and f"[{-10 * w:g}, {10 * w:g}] rad/s" in msg and "got 1.0" in msg
    with pytest.raises(ValueError, match=r"length_m.*\(0, 20000\] m"):
        env.reset(seed=0, options={"initial": {"length_m": 0.0}})
    obs, info = env.reset(seed=0, options={"initial": {"theta_rate": 9.9 * w}})  # just inside: accepted
    assert info["theta_rate"] == pytest.approx(9.9 * w, rel=1e-9)


def test_rate_range_is_checked_against_the_orbit():
    """At a higher orbit the rate bound (10 w) is smaller: a rate_range beyond it is refused at make naming the
    bound in rad/s; within it every reset works."""
    radius = 4.2e7
    w = TetherParams(orbit_radius=radius).orbit_rate
    msg = _refused("rate_range", orbit_radius=radius, rate_range=1e-3)
    assert "rate_range must be in [0, " in msg and "rad/s for this orbit" in msg
    env = gym.make(ENV_ID, orbit_radius=radius, rate_range=9.0 * w)
    for seed in range(20):
        env.reset(seed=seed)


def test_randomize_half_widths_are_refused_with_their_unit():
    with pytest.raises(ValueError, match=r"randomize\['dipole_tilt_deg'\] must be in \[0, 180\] deg, got 200.0"):
        EnvConfig(randomize={"dipole_tilt_deg": 200.0})
    with pytest.raises(ValueError, match=r"randomize\['subsatellite_mass'\] must be in \[0, 0.9\] \(a fraction"):
        EnvConfig(randomize={"subsatellite_mass": 1.0})


def test_randomized_draws_stay_in_range_over_seeds():
    """Every randomizable field at a large half-width and a value at the edge of its range: 20 resets work
    and each drawn value is within its field's range."""
    edge = dict(axial_stiffness=1e10, subsatellite_mass=1e4)
    allowed = {f.name: f.metadata["allowed"] for f in TetherParams.__dataclass_fields__.values()
               if "allowed" in f.metadata}
    spec = {r.name: r.max_half_width for r in RANDOMIZABLE}
    env = TetherLibrationEnv(randomize=spec, integrator="implicit", **edge, **SHORT)
    for seed in range(20):
        env.reset(seed=seed)
        drawn = env.sim.tether
        for r in RANDOMIZABLE:
            value = getattr(drawn, r.name)
            a = allowed[r.name]
            assert (a.low is None or value >= a.low) and (a.high is None or value <= a.high), (seed, r.name, value)


# --- pickling ------------------------------------------------------------------------------------
def _run(venv, actions):
    return [venv.step(a) for a in actions]


def test_batched_env_pickles_after_a_step_and_continues_bit_identically():
    venv = TetherLibrationVectorEnv(num_envs=3, **SHORT)
    venv.reset(seed=3)
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, (16,) + venv.action_space.shape)
    _run(venv, actions[:4])
    copy = pickle.loads(pickle.dumps(venv))
    assert same(_run(venv, actions[4:]), _run(copy, actions[4:]))  # through autoresets (11 steps an episode)
    # the copies of the unpickled batch still work on its rows
    assert np.shares_memory(copy._batch.envs[1].sim.state.pos, copy._batch.state.pos)


def test_sb3_face_pickles_after_a_step_and_continues_bit_identically():
    venv = make_sb3_vec(3, **SHORT)
    venv.seed(5)
    venv.reset()
    rng = np.random.default_rng(1)
    actions = rng.uniform(-1, 1, (16, 3) + venv.action_space.shape)
    for a in actions[:4]:
        venv.step(a)
    copy = pickle.loads(pickle.dumps(venv))
    assert type(copy).__name__ == "TetherSB3VecEnv"
    assert same([venv.step(a) for a in actions[4:]], [copy.step(a) for a in actions[4:]])


# --- the command line ------------------------------------------------------------------------------
def _cli_error(main, argv, capsys) -> str:
    """argparse's error of ``main(argv)``: exit status 2 and the message on stderr, before any work."""
    with pytest.raises(SystemExit) as e:
        main(argv)
    assert e.value.code == 2
    return capsys.readouterr().err


def test_evaluate_refuses_bad_counts_and_env_kwargs_at_once(capsys, monkeypatch):
    from agents import evaluate

    def no_work(*args, **kwargs):  # nothing is run before the arguments are checked
        raise AssertionError("the benchmark started")

    monkeypatch.setattr(evaluate, "task_benchmark", no_work)
    assert "--episodes must be at least 1, got -1" in _cli_error(evaluate.main, ["--episodes", "-1"], capsys)
    err = _cli_error(evaluate.main, ["--task", "stationkeeping", "--env-kwargs", "contrl_dt=1"], capsys)
    assert "error: --env-kwargs: " in err and "unexpected keyword argument 'contrl_dt'" in err
    err = _cli_error(evaluate.main, ["--task", "all", "--env-kwargs", "control_dt=1000"], capsys)
    assert "control_dt must be in [0.05, 600] s, got 1000" in err
    err = _cli_error(evaluate.main, ["--env-kwargs", "theta_range_deg=-1"], capsys)  # the shipped agents' tasks
    assert "theta_range_deg" in err


def test_train_refuses_bad_counts_and_env_kwargs_at_once(capsys, monkeypatch):
    from agents.training import config as train_config
    from agents.training import run

    monkeypatch.setattr(run, "train", lambda cfg: pytest.fail("training started"))
    err = _cli_error(run.main, ["--total-timesteps", "-5"], capsys)
    assert "train.py: error: --total-timesteps must be an integer >= 0, got -5" in err
    assert "--n-envs must be an integer >= 1, got 0" in _cli_error(run.main, ["--n-envs", "0"], capsys)
    with pytest.raises(SystemExit, match="unexpected keyword argument 'contrl_dt'"):
        train_config.resolve(train_config.TrainConfig(env_kwargs=["contrl_dt=1"]))
    with pytest.raises(SystemExit, match="--total-timesteps must be an integer >= 0"):
        train_config.resolve(train_config.TrainConfig(total_timesteps=-1))
    with pytest.raises(SystemExit, match="--eval-episodes must be an integer >= 0, got -2"):
        train_config.resolve(train_config.TrainConfig(eval_episodes=-2))


def test_every_test_has_a_time_limit():
    """pytest-timeout's default limit is set for the whole suite (a hang fails instead of stalling it), and the
    [test] extra installs what the suite needs for it and for the fuzz tests."""
    import tomllib

    with open(os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "pyproject.toml"), "rb") as f:
        project = tomllib.load(f)
    assert 300 <= project["tool"]["pytest"]["ini_options"]["timeout"] <= 1800
    extra = " ".join(project["project"]["optional-dependencies"]["test"])
    assert "pytest-timeout" in extra and "hypothesis" in extra
