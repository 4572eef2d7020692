"""Behaviour cloning from the bound (agents.imitation): the demonstrations are the bound's controls
in the agent's environment (or a teacher law's closed-loop episodes, the benchmark's own episodes of
that law), the fit recovers a known residual, the trained agent acts as fitted."""
import dataclasses
import math
import os
import re
import warnings

import gymnasium as gym
import numpy as np
import pytest

from agents.imitation import (Demonstrations, ImitationConfig, clone_policy, composed_action, demo_seeds,
                              record_demonstrations, record_teacher_demonstrations, solve_demonstrations)
from tether_env.tasks import task
from tether_env.tasks.seeds import DEMONSTRATION, EVALUATION, HELDOUT

DEMO_SEED0 = 500_000  # the first demonstration seed (tether_env.tasks.seeds), written out

SHORT = {"duration": 0.5}  # 8 decisions of 60 s


@pytest.fixture(scope="module")
def short_demos():
    seeds = demo_seeds(0, 2)
    sols = solve_demonstrations("stationkeeping", seeds, SHORT, workers=1, progress=False)
    kw = task("stationkeeping").env_kwargs(**SHORT)
    demos = record_demonstrations("stationkeeping", sols, env_kwargs=kw, residual_kwargs={"scale": 0.3},
                                  time_feature=True, workers=1, progress=False)
    return sols, demos


def test_demonstrations_are_the_bounds_controls_replayed(short_demos):
    """The recorded optimal action of each decision is the bound's held current over I_max; the
    replay on the flexible tether costs what the bound computed on the rigid model (within 3 %, the
    difference of the two models: 0.3 % on the held-out seeds' full episodes), spends its J_I, and
    the time feature counts down as the wrapper's does."""
    sols, demos = short_demos
    i_max = task("stationkeeping").tether.current_limit
    assert demos.seeds == [DEMO_SEED0, DEMO_SEED0 + 1]
    for e, sol in enumerate(sols):
        rows = demos.episode == e
        controls = np.asarray(sol["controls"], dtype=float).reshape(-1)
        assert rows.sum() == len(controls) == 8
        np.testing.assert_allclose(demos.optimal[rows, 0], np.clip(controls / i_max, -1, 1), atol=1e-6)
        np.testing.assert_allclose(demos.observations[rows, -1], 1.0 - np.arange(8) / 8.0, atol=1e-7)
        replay, bound = demos.metrics[e]["replay"], sol["metrics"]
        assert replay["J_phi_theta"] == pytest.approx(bound["J_phi_theta"], rel=0.03)
        assert replay["J_I"] == pytest.approx(bound["J_I"], rel=0.01)
    # the bound does not simply repeat the reference (else there would be nothing to learn)
    assert np.max(np.abs(demos.optimal - demos.reference)) > 0.05
    assert demos.summary()["episodes"] == 2


class _Box(gym.Env):
    """A stand-in env with the spaces of the fit's test (the fit never steps it)."""

    def __init__(self, d):
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (d,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (1,), np.float32)

    def reset(self, seed=None, options=None):
        return np.zeros(self.observation_space.shape, np.float32), {}

    def step(self, action):
        return np.zeros(self.observation_space.shape, np.float32), 0.0, True, False, {}


def test_clone_recovers_a_known_residual():
    """Demonstrations made from a known residual r(x) = 0.9 tanh(x0 - 0.5 x1) around a base action
    that is often saturated: the fitted actor reproduces the composed actions on held-out episodes
    to a small fraction of the zero residual's error, and its mean matches r where the composition
    is not clipped."""
    import torch
    from stable_baselines3 import PPO

    rng = np.random.default_rng(0)
    n_ep, per = 20, 100
    x = rng.normal(size=(n_ep * per, 4)).astype(np.float32)
    ref = np.clip(rng.uniform(-1.3, 1.3, size=(len(x), 1)), -1, 1)
    r = 0.9 * np.tanh(x[:, :1] - 0.5 * x[:, 1:2])
    opt = np.clip(ref + 0.3 * r, -1, 1)
    demos = Demonstrations(x, ref, opt, np.repeat(np.arange(n_ep), per), list(range(n_ep)))
    model = PPO("MlpPolicy", _Box(4), seed=0, policy_kwargs={"net_arch": [32, 32]})
    rows = clone_policy(model, demos, 0.3, ImitationConfig(epochs=40, eval_every=0, batch_size=64), progress=False)
    last = rows[-1]
    assert last["epoch"] == 40
    assert last["val_loss"] < 0.05 * last["reference_val_loss"]
    val = demos.episode < 4
    free = val & (np.abs(ref[:, 0]) < 0.6)  # compositions that cannot clip
    with torch.no_grad():
        mean = model.policy.action_net(model.policy.mlp_extractor.forward_actor(torch.as_tensor(x[free]))).numpy()
    assert np.sqrt(np.mean((mean - r[free]) ** 2)) < 0.1
    from stable_baselines3 import SAC

    with pytest.raises(ValueError, match="behaviour cloning needs an actor-critic policy"):
        clone_policy(SAC("MlpPolicy", _Box(4), seed=0), demos, 0.3, ImitationConfig(epochs=1), progress=False)
    # the loss's composition is the residual wrapper's
    a = composed_action(torch.tensor([[0.9]]), torch.tensor([[2.0]]), 0.3)
    assert float(a) == pytest.approx(1.0)


@pytest.mark.parametrize("kwargs,words", [
    ({"epochs": 0}, "imitation.epochs must be an integer >= 1"),
    ({"episodes": 2000}, "imitation.episodes + dagger_rounds * dagger_episodes must be at most 1000"),
    ({"learning_rate": -1.0}, "imitation.learning_rate must be a finite number > 0"),
    ({"validation_fraction": 1.0}, "imitation.validation_fraction must be in [0, 1)"),
    ({"workers": 0}, "imitation.workers must be an integer >= 1 or null"),
])
def test_bad_options_name_the_parameter(kwargs, words):
    with pytest.raises(ValueError, match=re.escape(words)):
        ImitationConfig(**kwargs)


def test_option_mapping_and_seed_errors():
    assert ImitationConfig.from_mapping(True) == ImitationConfig()
    assert ImitationConfig.from_mapping({"epochs": 5}).epochs == 5
    with pytest.raises(ValueError, match="unknown option.*'epoch'"):
        ImitationConfig.from_mapping({"epoch": 5})
    seeds = demo_seeds(3, 120)
    assert seeds[0] == DEMO_SEED0 + 3000 and len(seeds) == 120 and all(s in DEMONSTRATION for s in seeds)
    assert not set(seeds) & set(EVALUATION.seeds(1000)) and max(seeds) < HELDOUT.first
    with pytest.raises(ValueError, match="training_seed 600 puts demonstration seeds among the held-out"):
        demo_seeds(600, 10)
    with pytest.raises(ValueError, match="behaviour cloning fits an action-level residual"):
        record_demonstrations("stationkeeping", [{"feasible": True}], residual_kwargs={"compose": "law"})


def test_train_with_imitation_saves_an_agent_that_acts_as_fitted(tmp_path):
    """train.py with an ``imitation`` entry: the saved agent, loaded by the benchmark's loader, sees
    at the first decision of a demonstration episode the normalized observation the fit used and
    applies the composition the fit optimised; SAC is refused."""
    import torch

    from agents.io import load_agent
    from agents.training import DEMONSTRATIONS_FILE, TrainConfig, resolve, train

    out = str(tmp_path / "bc")
    cfg = TrainConfig(algo="ppo", task="stationkeeping", seed=0, out=out, env_kwargs=["duration=0.5"],
                      hp=['imitation={"episodes": 2, "epochs": 3, "eval_every": 0, "workers": 1}'],
                      eval_episodes=0, final_episodes=0, checkpoint_freq=0, progress_bar=False, tensorboard=False)
    with warnings.catch_warnings():
        warnings.simplefilter("error", RuntimeWarning)  # no evaluation of zero episodes (a mean of nothing)
        config = train(cfg)
    assert config["evaluations"] == [] and not os.path.exists(os.path.join(out, "evaluations.csv"))
    assert config["imitation_result"]["demonstrations"]["episodes"] == 2
    assert config["imitation_result"]["evaluations"][-1]["epoch"] == 3
    demos = Demonstrations.load(os.path.join(out, DEMONSTRATIONS_FILE))
    agent = load_agent(out)
    venv = agent.make_env()
    venv.seed(demos.seeds[0])
    obs = venv.reset()
    np.testing.assert_allclose(obs[0], venv.normalize_obs(demos.observations[0]), rtol=0, atol=1e-6)
    action, _ = agent.predict(obs, deterministic=True)
    _, _, _, infos = venv.step(action)
    with torch.no_grad():
        mean = torch.as_tensor(np.clip(action, -1, 1))
        expected = composed_action(torch.as_tensor(demos.reference[:1]), mean, 0.3).numpy()
    np.testing.assert_allclose(infos[0]["reference_action"], demos.reference[0], atol=1e-6)
    np.testing.assert_allclose(infos[0]["applied_action"], expected[0], atol=1e-6)
    with pytest.raises(SystemExit, match="imitation fits an actor-critic policy"):
        resolve(TrainConfig(algo="sac", task="stationkeeping", hp=['imitation={"epochs": 1}']))
    assert not math.isnan(config["imitation_result"]["evaluations"][-1]["train_loss"])


def test_a_teacher_laws_demonstrations_are_its_benchmark_episodes():
    """A teacher law (here the cheap swing law) recorded closed loop: each episode's outcome is the
    benchmark's episode of that law on the same seed, and each recorded action is the law's action at
    the recorded observation (the rows are aligned), the base's column the reference's."""
    from agents.evaluate import policy_factory
    from tether_env.benchmark import EpisodeJob, run_episode
    from baselines.policy import ReferencePolicy
    from baselines.swing_retrieval import SwingRetrievalPolicy

    kw = task("retrieval").env_kwargs(duration=5.0)
    seeds = [DEMO_SEED0 + 7, DEMO_SEED0 + 8]
    demos = record_teacher_demonstrations("retrieval", seeds, "swing_retrieval", env_kwargs=kw, workers=1,
                                          progress=False)
    env = gym.make("TetherLibration-v0", **kw)
    assert demos.seeds == seeds and len(demos) == 2 * env.unwrapped.config.max_steps  # both episodes whole
    for i, seed in enumerate(seeds):
        bench = run_episode(EpisodeJob("swing_retrieval", policy_factory("baseline", "swing_retrieval"), kw, seed))
        rec = demos.metrics[i]["replay"]
        assert rec["J_phi_theta"] == pytest.approx(bench["J_phi_theta"], rel=1e-9)
        assert rec["final_length_m"] == pytest.approx(bench["final_length_m"], rel=1e-9)
    law, ref = SwingRetrievalPolicy(env.unwrapped.config), ReferencePolicy(env.unwrapped.config)
    rows = np.linspace(0, len(demos) - 1, 25).astype(int)
    for k in rows:
        o = demos.observations[k].astype(np.float64)
        np.testing.assert_allclose(demos.optimal[k], np.clip(law.predict(o)[0], -1, 1), atol=1e-6)
        np.testing.assert_allclose(demos.reference[k], ref.predict(o)[0], atol=1e-6)
    env.close()
    assert demos.summary()["replay_successes"] == sum(bool(m["replay"]["success"]) for m in demos.metrics)
    with pytest.raises(ValueError, match="imitation.teacher"):
        ImitationConfig(teacher="oracle")
    # teacher_options reach the teacher's constructor in the worker
    short = task("retrieval").env_kwargs(duration=1.0)
    other = record_teacher_demonstrations("retrieval", seeds[:1], "swing_retrieval", env_kwargs=short, workers=1,
                                          progress=False, teacher_options={"swing_angle": 0.3})
    env = gym.make("TetherLibration-v0", **short)
    law, default = SwingRetrievalPolicy(env.unwrapped.config, swing_angle=0.3), SwingRetrievalPolicy(env.unwrapped.config)
    rows = np.linspace(0, len(other) - 1, 25).astype(int)
    for k in rows:
        np.testing.assert_allclose(other.optimal[k], np.clip(law.predict(other.observations[k].astype(np.float64))[0],
                                                             -1, 1), atol=1e-6)
    assert max(np.abs(other.optimal[k] - np.clip(default.predict(other.observations[k].astype(np.float64))[0], -1, 1)
                      ).max() for k in rows) > 1e-3
    env.close()
    assert ImitationConfig(teacher="receding_horizon", teacher_options={"late_arrive_by_rad": 19.0}).teacher_options
    unknown = r"teacher_options of the receding_horizon teacher: unknown option\(s\) \['horizon'\]"
    for options, words in (({"horizon": 3}, unknown),
                           ({"late_arrive_by_rad": 10.0}, "late_arrive_by_rad must be later than arrive_by_rad"),
                           ([("a", 1)], "teacher_options must be a mapping")):
        with pytest.raises(ValueError, match=words):
            ImitationConfig(teacher="receding_horizon", teacher_options=options)
    with pytest.raises(ValueError, match="the bound takes none"):
        ImitationConfig(teacher_options={"swing_angle": 0.3})
    # the reference teacher's option names are checked before any worker starts; each of them is one the
    # policy's constructor takes (at the task's own value, so the policy is the default one)
    from baselines.policy import REFERENCE_OPTIONS

    with pytest.raises(ValueError, match=r"reference teacher: unknown option\(s\) \['k6'\]"):
        ImitationConfig(teacher="reference", teacher_options={"k6": 1.0})
    env = gym.make("TetherLibration-v0", **task("retrieval").env_kwargs(duration=1.0))
    default = ReferencePolicy(env.unwrapped.config)
    values = {**dataclasses.asdict(default.gains), "wave_absorbing": True, "bow_correction": True,
              "tension_source": "auto", "wave_gain": "schedule"}
    assert set(REFERENCE_OPTIONS) <= set(values)
    obs = np.asarray(env.reset(seed=3)[0], dtype=np.float64)
    for name in REFERENCE_OPTIONS:
        ImitationConfig(teacher="reference", teacher_options={name: values[name]})
        np.testing.assert_array_equal(ReferencePolicy(env.unwrapped.config, **{name: values[name]}).predict(obs)[0],
                                      default.predict(obs)[0])
    with pytest.raises(TypeError):
        ReferencePolicy(env.unwrapped.config, k6=1.0)
    env.close()


def test_train_clones_a_teacher_law(tmp_path):
    """train.py with ``imitation: {teacher: ...}``: the teacher's episodes are the demonstrations, no bound is solved."""
    from agents.training import DEMONSTRATIONS_FILE, TrainConfig, resolve, train

    out = str(tmp_path / "teacher")
    cfg = TrainConfig(algo="ppo", task="retrieval", seed=0, out=out, env_kwargs=["duration=0.3"],
                      hp=['imitation={"episodes": 2, "epochs": 2, "eval_every": 0, "workers": 1, '
                          '"teacher": "swing_retrieval"}', 'residual_compose="action"', "n_timesteps=0", "n_envs=1"],
                      eval_episodes=0, final_episodes=0, checkpoint_freq=0, progress_bar=False, tensorboard=False)
    result = train(cfg)["imitation_result"]
    assert result["demonstrations"]["episodes"] == 2 and result["demonstrations"]["infeasible"] == 0
    assert Demonstrations.load(os.path.join(out, DEMONSTRATIONS_FILE)).seeds == demo_seeds(0, 2)
    with pytest.raises(SystemExit, match="residual_compose must be 'action'"):  # the entry's law composition
        resolve(TrainConfig(algo="ppo", task="retrieval", hp=['imitation={"teacher": "swing_retrieval"}']))


def swing_dagger_run(out, episodes, rounds, duration):
    """train.py's options for a short retrieval clone of the swing law with DAgger rounds of one episode."""
    from agents.training import TrainConfig

    hp = [f'imitation={{"episodes": {episodes}, "epochs": 2, "eval_every": 0, "workers": 1, '
          f'"teacher": "swing_retrieval", "dagger_rounds": {rounds}, "dagger_episodes": 1}}',
          'residual_compose="action"', "n_timesteps=0", "n_envs=1", "time_feature=true", 'vec="dummy"']
    return TrainConfig(algo="ppo", task="retrieval", seed=0, out=out, env_kwargs=[f"duration={duration}"], hp=hp,
                       eval_episodes=0, final_episodes=0, checkpoint_freq=0, progress_bar=False, tensorboard=False)


@pytest.mark.slow  # tens of seconds on 2 cores: the slow tier, which .ci/run also runs
def test_dagger_flies_the_clone_and_records_the_teachers_labels(tmp_path):
    """DAgger's recording: the episode flown is the trained agent's own (the benchmark's episode of the
    saved agent on that seed, through SB3's predict and the agent's wrappers), each target is the
    teacher's action at the recorded observation; train.py's DAgger rounds add those episodes."""
    from agents.evaluate import policy_factory
    from tether_env.benchmark import EpisodeJob, run_episode
    from agents.imitation import ClonedActor, record_dagger_demonstrations
    from agents.io import load_agent
    from baselines.swing_retrieval import SwingRetrievalPolicy
    from agents.training import DEMONSTRATIONS_FILE, train

    out = str(tmp_path / "dagger")
    cfg = swing_dagger_run(out, episodes=2, rounds=2, duration=0.3)
    result = train(cfg)["imitation_result"]
    assert [d["round"] for d in result["dagger"]] == [1, 2]
    assert [row.get("round", 0) for row in result["evaluations"]][-1] == 2
    saved = Demonstrations.load(os.path.join(out, DEMONSTRATIONS_FILE))
    assert saved.seeds == demo_seeds(0, 4) and sorted(set(saved.episode)) == [0, 1, 2, 3]

    agent = load_agent(out)
    kw = task("retrieval").env_kwargs(duration=0.3)
    seed = DEMO_SEED0 + 900
    flown = record_dagger_demonstrations("retrieval", [seed], "swing_retrieval",
                                         ClonedActor(agent.model.policy, agent.make_env()), env_kwargs=kw,
                                         residual_kwargs=agent.residual, time_feature=True,
                                         workers=1, progress=False)
    bench = run_episode(EpisodeJob("clone", policy_factory("agent", out), kw, seed))
    teacher = run_episode(EpisodeJob("swing_retrieval", policy_factory("baseline", "swing_retrieval"), kw, seed))
    rec = flown.metrics[0]["replay"]
    assert rec["J_phi_theta"] == pytest.approx(bench["J_phi_theta"], rel=1e-6)
    assert rec["final_length_m"] == pytest.approx(bench["final_length_m"], rel=1e-6)
    assert abs(rec["final_length_m"] - teacher["final_length_m"]) > 1.0  # a clone of 2 epochs is not the teacher
    env = gym.make("TetherLibration-v0", **kw)
    law = SwingRetrievalPolicy(env.unwrapped.config)
    for k in range(len(flown)):
        o = flown.observations[k, :-1].astype(np.float64)
        np.testing.assert_allclose(flown.optimal[k], np.clip(law.predict(o)[0], -1, 1), atol=1e-6)
    env.close()


def test_a_run_that_stops_keeps_the_labels_it_recorded(tmp_path, monkeypatch):
    """The demonstrations are saved whenever labels are added: a run stopped in the fit after its DAgger
    round leaves the teacher's episode and the round's in its directory, ready for a refit."""
    import agents.imitation as imitation
    from agents.training import DEMONSTRATIONS_FILE, train

    fit = imitation.clone_policy
    calls = []

    def stopping(*args, **kwargs):
        calls.append(1)
        if len(calls) == 2:
            raise KeyboardInterrupt
        return fit(*args, **kwargs)

    monkeypatch.setattr(imitation, "clone_policy", stopping)
    out = str(tmp_path / "stopped")
    cfg = swing_dagger_run(out, episodes=1, rounds=1, duration=0.2)
    with pytest.raises(KeyboardInterrupt):
        train(cfg)
    saved = Demonstrations.load(os.path.join(out, DEMONSTRATIONS_FILE))
    assert saved.seeds == demo_seeds(0, 2) and sorted(set(saved.episode)) == [0, 1]
    assert not [n for n in os.listdir(out) if n.endswith(".tmp")]


def test_saved_demonstrations_are_fitted_again_without_recording(tmp_path):
    """``imitation.demonstrations``: a run fitted on another run's saved demonstrations, same training
    seed and options, gets that run's actor bit for bit (the fit saw the same decisions); its DAgger
    round flies the block's next seed the file does not hold; a file that does not fit the agent,
    or holds benchmark seeds, is refused by name."""
    import torch

    from agents.imitation import fresh_seeds, load_demonstrations
    from agents.io import load_agent
    from agents.training import DEMONSTRATIONS_FILE, TrainConfig, train

    def run(name, imitation, extra=()):
        out = str(tmp_path / name)
        hp = [f"imitation={imitation}", 'residual_compose="action"', "n_timesteps=0", "n_envs=1", 'vec="dummy"',
              *extra]
        cfg = TrainConfig(algo="ppo", task="retrieval", seed=0, out=out, env_kwargs=["duration=0.3"], hp=hp,
                          eval_episodes=0, final_episodes=0, checkpoint_freq=0, progress_bar=False, tensorboard=False)
        return out, train(cfg)["imitation_result"]

    common = '"epochs": 3, "eval_every": 0, "workers": 1, "teacher": "swing_retrieval"'
    first, _ = run("recorded", '{"episodes": 2, ' + common + '}')
    again, result = run("refitted", '{"demonstrations": "%s", ' % first + common + '}')
    assert result["demonstrations"]["source"] == first and result["demonstrations"]["episodes"] == 2
    a, b = load_agent(first).model.policy.state_dict(), load_agent(again).model.policy.state_dict()
    assert all(torch.equal(a[k], b[k]) for k in a)
    saved = Demonstrations.load(os.path.join(first, DEMONSTRATIONS_FILE))
    one = saved.episode == 1  # a file that recording could not give: the second episode alone
    subset = tmp_path / "second.npz"
    Demonstrations(saved.observations[one], saved.reference[one], saved.optimal[one], np.zeros(one.sum(), int),
                   [saved.seeds[1]]).save(str(subset))
    part, result = run("subset", '{"demonstrations": "%s", ' % subset + common + '}')
    fitted = Demonstrations.load(os.path.join(part, DEMONSTRATIONS_FILE))
    assert fitted.seeds == [saved.seeds[1]] and fitted.observations.tobytes() == saved.observations[one].tobytes()
    assert result["demonstrations"]["decisions"] == int(one.sum())
    fresh = run("dagger", '{"demonstrations": "%s", "dagger_rounds": 1, "dagger_episodes": 1, ' % first
                + common + '}')[1]
    assert fresh["dagger"][0]["seeds"] == [demo_seeds(0, 3)[2]] * 2
    assert fresh_seeds(0, [demo_seeds(0, 3)[1]], 2) == [demo_seeds(0, 1)[0], demo_seeds(0, 3)[2]]
    with pytest.raises(ValueError, match="imitation.demonstrations: no demonstrations file at"):
        load_demonstrations(str(tmp_path / "nowhere"), 21, 2)
    n_obs, n_act = saved.observations.shape[1], saved.optimal.shape[1]
    with pytest.raises(ValueError, match=f"holds observations of {n_obs} entries; this agent observes {n_obs + 1}"):
        load_demonstrations(first, n_obs + 1, n_act)
    with pytest.raises(ValueError, match=f"holds actions on {n_act} channels; this agent acts on 3"):
        load_demonstrations(first, n_obs, 3)
    bench = tmp_path / "bench.npz"
    dataclasses.replace(saved, seeds=[1_000_003, saved.seeds[1]]).save(str(bench))
    with pytest.raises(ValueError, match=r"seeds \[1000003\], outside the demonstration seeds"):
        load_demonstrations(str(bench), n_obs, n_act)
    with pytest.raises(ValueError, match="imitation.demonstrations must be the path"):
        ImitationConfig(teacher="swing_retrieval", demonstrations=3)
    with pytest.raises(ValueError, match="this agent observes"):  # a time feature the file lacks
        run("wider", '{"demonstrations": "%s", ' % first + common + '}', ["time_feature=true"])


def test_learning_after_a_fit_keeps_the_observation_statistics_the_actor_was_fitted_on(tmp_path):
    """Reinforcement learning after the fit normalizes the observations by the demonstrations' mean and
    variance (what the actor was fitted on), not by statistics that follow the new rollouts: the saved
    statistics are the demonstrations' own, recomputed from the file, and stay so when the run is
    resumed; with ``freeze_observation_statistics: false`` they move with the rollouts."""
    import pickle

    from agents.training import DEMONSTRATIONS_FILE, TrainConfig, train

    def run(name, imitation, steps, resume=None):
        out = str(tmp_path / name)
        hp = [f"imitation={imitation}", 'residual_compose="action"', f"n_timesteps={steps}", "n_envs=1",
              'vec="dummy"', "n_steps=64", "batch_size=32", "n_epochs=1"]
        cfg = TrainConfig(algo="ppo", task="retrieval", seed=0, out=out, env_kwargs=["duration=0.3"], hp=hp,
                          eval_episodes=0, final_episodes=0, checkpoint_freq=0, progress_bar=False, tensorboard=False,
                          resume=resume)
        train(cfg)
        return out

    common = '"epochs": 2, "eval_every": 0, "workers": 1, "teacher": "swing_retrieval"'
    first = run("recorded", '{"episodes": 1, ' + common + '}', 0)
    x = Demonstrations.load(os.path.join(first, DEMONSTRATIONS_FILE)).observations.astype(np.float64)
    for frozen in (True, False):
        imitation = '{"demonstrations": "%s", "freeze_observation_statistics": %s, ' % (first, str(frozen).lower())
        out = run(f"frozen_{frozen}", imitation + common + '}', 128)
        # resumed from the clone, the entry's imitation options still say whether the statistics stay
        resumed = run(f"resumed_{frozen}", imitation + common + '}', 64, resume=os.path.join(out, "model.zip"))
        for where in (out, resumed):
            with open(os.path.join(where, "vecnormalize.pkl"), "rb") as f:
                stats = pickle.load(f).obs_rms
            same = np.allclose(stats.mean, x.mean(axis=0), rtol=0, atol=1e-12) and np.allclose(
                stats.var, x.var(axis=0), rtol=0, atol=1e-12)
            assert same == frozen, f"{where}: statistics {'moved' if frozen else 'fixed'}"
    with pytest.raises(ValueError, match="imitation.freeze_observation_statistics must be true or false"):
        ImitationConfig(freeze_observation_statistics="yes")


def test_demonstrations_in_another_tension_map_are_re_encoded(tmp_path):
    """A file recorded with the default tension map, fitted by an agent whose env maps ``T = T_eq R^a``
    (``tension_ratio``): each tension row becomes ``log_R(T / T_eq)`` of the tension it asked for
    (analytic ``T_eq`` at the row's deployed length), clipped to [-1, 1]; the current untouched; the
    map recorded in the fitted run's file; files in two maps are not joined."""
    from tether_env.sim.analysis import equilibrium_tension
    from agents.training import DEMONSTRATIONS_FILE, TrainConfig, train

    def run(name, imitation, env_kwargs):
        out = str(tmp_path / name)
        hp = [f"imitation={imitation}", 'residual_compose="action"', "n_timesteps=0", "n_envs=1", 'vec="dummy"']
        cfg = TrainConfig(algo="ppo", task="retrieval", seed=0, out=out, env_kwargs=["duration=0.3", *env_kwargs],
                          hp=hp, eval_episodes=0, final_episodes=0, checkpoint_freq=0, progress_bar=False,
                          tensorboard=False)
        train(cfg)
        return Demonstrations.load(os.path.join(out, DEMONSTRATIONS_FILE))

    common = '"epochs": 2, "eval_every": 0, "workers": 1, "teacher": "swing_retrieval"'
    linear = run("linear", '{"episodes": 1, ' + common + '}', [])
    assert linear.tension_ratio == 0.0
    ratio = run("ratio", '{"demonstrations": "%s", ' % (tmp_path / "linear") + common + '}', ["tension_ratio=4"])
    assert ratio.tension_ratio == 4.0
    kw = {**task("retrieval").env_kwargs(), "duration": 0.3}
    codec = gym.make("TetherLibration-v0", **kw).unwrapped.config.codec
    tether = codec.tether
    lengths = linear.observations[:, 0].astype(float) * tether.full_length
    tensions = np.array([codec.tension(a, x) for a, x in zip(linear.optimal[:, 1], lengths)])
    expected = np.clip([math.log(t / equilibrium_tension(tether, x)) / math.log(4.0) if t > 0 else -1.0
                        for t, x in zip(tensions, lengths)], -1.0, 1.0)
    np.testing.assert_allclose(ratio.optimal[:, 1], expected, rtol=1e-5, atol=1e-6)
    assert np.abs(ratio.optimal[:, 1] - linear.optimal[:, 1]).max() > 0.05  # a different encoding of the same tensions
    np.testing.assert_array_equal(ratio.optimal[:, 0], linear.optimal[:, 0])
    with pytest.raises(ValueError, match="different tension maps"):
        linear.extended(ratio)
    old = tmp_path / "old.npz"  # a file saved before the map was recorded: the default map
    np.savez(old, observations=linear.observations, reference=linear.reference, optimal=linear.optimal,
             episode=linear.episode, seeds=np.asarray(linear.seeds))
    assert Demonstrations.load(str(old)).tension_ratio == 0.0


def test_dagger_options_are_checked():
    assert ImitationConfig(teacher="swing_retrieval", dagger_rounds=2, dagger_episodes=5).total_episodes == 130
    with pytest.raises(ValueError, match="dagger_rounds needs a feedback teacher"):
        ImitationConfig(dagger_rounds=1)
    with pytest.raises(ValueError, match="episodes \\+ dagger_rounds \\* dagger_episodes must be at most 1000"):
        ImitationConfig(teacher="swing_retrieval", episodes=900, dagger_rounds=2, dagger_episodes=60)
    with pytest.raises(ValueError, match="imitation.dagger_rounds must be an integer >= 0"):
        ImitationConfig(teacher="swing_retrieval", dagger_rounds=-1)


def test_equilibrium_units_measure_tension_in_equilibrium_tensions():
    """``tension_units: equilibrium``: the slopes make ``a -> T/T_eq - 1`` of the env's own tension
    decoding (``Codec.tension``) on both halves, equal to the action at full length and much finer at
    400 m; the current channel is left in action units; the option is checked."""
    from agents.imitation import equilibrium_units

    env = gym.make("TetherLibration-v0", **task("retrieval").env_kwargs())
    config = env.unwrapped.config
    codec, lf = config.codec, config.tether.full_length
    lengths = np.array([lf, 10_000.0, 400.0])
    obs = np.zeros((3, env.observation_space.shape[0]))
    obs[:, 0] = lengths / lf
    slopes = equilibrium_units(config, obs, np.array([0, 1]))
    assert np.all(slopes[:, 0] == 1.0) and slopes[0, 1] == pytest.approx(1.0, rel=1e-9)
    assert slopes[2, 1] > 100.0
    for row, length in enumerate(lengths):
        teq = codec.equilibrium_tension(length)
        for a in (-0.7, -0.1, 0.003, 0.02, 0.5):
            scaled = a * (slopes[row, 1] if a > 0 else 1.0)
            assert scaled == pytest.approx(codec.tension(a, length) / teq - 1.0, rel=1e-9, abs=1e-12)
    env.close()
    ratio = gym.make("TetherLibration-v0", **task("retrieval").env_kwargs(), tension_ratio=4.0).unwrapped.config
    assert np.all(equilibrium_units(ratio, obs, np.array([0, 1])) == 1.0)  # a = log_4(T/T_eq): already relative
    with pytest.raises(ValueError, match="imitation.tension_units must be 'action' or 'equilibrium'"):
        ImitationConfig(tension_units="newton")


def test_demonstrations_default_to_the_tasks_benchmark_environment():
    """Without env kwargs the teacher runs in the task's benchmark configuration (its 10 s decisions
    on retrieval), not in the environment's defaults with only the task set."""
    kw = task("retrieval").env_kwargs()
    max_steps = gym.make("TetherLibration-v0", **kw).unwrapped.config.max_steps
    assert gym.make("TetherLibration-v0", task="retrieval").unwrapped.config.max_steps != max_steps
    demos = record_teacher_demonstrations("retrieval", [DEMO_SEED0 + 3], "swing_retrieval", time_feature=True,
                                          workers=1, progress=False)
    assert demos.observations[1, -1] == pytest.approx(1.0 - 1.0 / max_steps, abs=1e-7)


def test_the_loss_in_equilibrium_units_is_the_tension_error_over_t_eq():
    """With ``units`` the fit's loss of the base's own action (``reference_*_loss``) is the mean squared
    error of ``T / T_eq`` as the env decodes both actions (``Codec.tension``) at each row's length."""
    from stable_baselines3 import PPO

    from agents.imitation import equilibrium_units

    env = gym.make("TetherLibration-v0", **task("retrieval").env_kwargs())
    config = env.unwrapped.config
    codec, lf = config.codec, config.tether.full_length
    rng = np.random.default_rng(1)
    n_ep, per = 5, 40
    lengths = rng.uniform(400.0, lf, n_ep * per)
    obs = np.zeros((len(lengths), 4), np.float32)
    obs[:, 0] = lengths / lf
    ref = rng.uniform(-0.5, 0.5, (len(lengths), 1))
    opt = np.clip(ref + rng.normal(0.0, 0.02, ref.shape), -1, 1)
    demos = Demonstrations(obs, ref, opt, np.repeat(np.arange(n_ep), per), list(range(n_ep)))
    units = equilibrium_units(config, obs, np.array([1]))  # the tension channel alone
    model = PPO("MlpPolicy", _Box(4), seed=0, policy_kwargs={"net_arch": [8]})
    row = clone_policy(model, demos, 0.3, ImitationConfig(epochs=1, eval_every=0, validation_fraction=0.4),
                       progress=False, units=units)[-1]
    rel = np.array([(codec.tension(a, x) - codec.tension(b, x)) / codec.equilibrium_tension(x)
                    for a, b, x in zip(ref[:, 0], opt[:, 0], lengths)])
    val = demos.episode < 2
    assert row["reference_val_loss"] == pytest.approx(np.mean(rel[val] ** 2), rel=1e-4)
    assert row["reference_train_loss"] == pytest.approx(np.mean(rel[~val] ** 2), rel=1e-4)
    assert np.mean(rel ** 2) > 10 * np.mean((ref - opt) ** 2)  # short lengths weigh far more than in action units
    env.close()


PLAN_KW = {"duration": 0.6}  # 53 decisions of 10 s: one plan, 4 holds of 132.5 s


def test_plan_demonstrations_are_the_teachers_plan_nodes():
    """``labels: plans``: the teacher's episode is flown as the benchmark flies it (same outcome), and
    each row is one node of the plan it solved there, solved again here by hand from the episode's
    first observation: the row's entries decode (``Codec.decode``) to the node's rigid state, the
    time-only entries are the observation's at the nearest decision, the time left is the node's,
    and the target asks the environment's ``Codec`` for the node's current and tension."""
    from agents.evaluate import policy_factory
    from tether_env.benchmark import EpisodeJob, run_episode
    from agents.imitation import PLAN_ENTRIES, record_plan_demonstrations
    from baselines.receding_horizon import RecedingHorizonRetrieval, retrieval_plan
    from tether_env.env.spaces import OBS_NAMES

    kw = task("retrieval").env_kwargs(**PLAN_KW)
    seed = DEMO_SEED0 + 11
    entries = [n for n in PLAN_ENTRIES if n != "target_length"]
    demos = record_plan_demonstrations("retrieval", [seed], env_kwargs=kw, entries=entries, workers=1, progress=False)
    bench = run_episode(EpisodeJob("receding_horizon", policy_factory("baseline", "receding_horizon"), kw, seed))
    rec = demos.metrics[0]["replay"]
    assert rec["final_length_m"] == pytest.approx(bench["final_length_m"], rel=1e-9)
    assert demos.metrics[0]["plans"] == 1

    env = gym.make("TetherLibration-v0", **kw)
    cfg = env.unwrapped.config
    codec, t = cfg.codec, cfg.tether
    law = RecedingHorizonRetrieval(env.unwrapped.config)
    obs0, _ = env.reset(seed=seed)
    observations = [obs0]
    for _ in range(cfg.max_steps - 1):
        observations.append(env.step(np.zeros(2, dtype=np.float32))[0])  # the time-only entries, any actions
    plan = retrieval_plan(t, law._state(codec.decode(obs0)), 0.0, law.end_s, law.target_length, codec.tension_max,
                          law.options)
    env.close()
    nodes = plan["controls"].shape[1]
    assert len(demos) == nodes == 4 and demos.observations.shape == (4, len(entries) + 1)
    assert np.all(demos.reference == 0.0)
    picked = [OBS_NAMES.index(n) for n in OBS_NAMES if n in entries]
    w, lf = t.orbit_rate, t.full_length
    for j in range(nodes):
        full = np.zeros(len(OBS_NAMES))
        full[picked] = demos.observations[j, :-1]
        d = codec.decode(full)
        th, thr, ph, phr, lam, lamr = plan["states"][:, j]
        for name, value in (("theta", th), ("phi", ph), ("theta_rate", thr * w), ("phi_rate", phr * w),
                            ("range", lam * lf), ("length", lam * lf), ("range_rate", lamr * lf * w),
                            ("length_rate", lamr * lf * w)):
            assert d[name] == pytest.approx(value, rel=1e-5, abs=1e-9), name
        k = int(round(plan["times"][j] / cfg.control_dt))
        near = codec.decode(observations[k])
        for name in ("field_x", "field_y", "field_z", "sin_phase", "cos_phase"):
            assert d[name] == pytest.approx(near[name], rel=1e-5, abs=1e-12), name
        assert demos.observations[j, -1] == pytest.approx(1.0 - plan["times"][j] / law.end_s, rel=1e-6)
        a = demos.optimal[j]
        assert a[0] * t.current_limit + cfg.mission_current == pytest.approx(plan["controls"][0, j], abs=1e-6)
        assert codec.tension(a[1], lam * lf) == pytest.approx(plan["controls"][1, j], rel=1e-6)
    with pytest.raises(ValueError, match="plan demonstrations determine only the observation entries"):
        record_plan_demonstrations("retrieval", [seed], env_kwargs=kw, entries=["tension", "theta"], workers=1,
                                   progress=False)


@pytest.mark.slow  # tens of seconds on 2 cores: the slow tier, which .ci/run also runs
def test_train_clones_the_plans_and_dagger_plans_from_the_clones_states(tmp_path):
    """train.py with ``labels: plans``: the demonstrations are plan nodes, the agent observes the chosen
    entries and the time left; in a DAgger round the flown episode is the saved agent's own (the
    benchmark's episode of it on that seed) and the teacher's plans come from its states."""
    from agents.evaluate import policy_factory
    from tether_env.benchmark import EpisodeJob, run_episode
    from agents.imitation import ClonedActor, record_plan_demonstrations
    from agents.io import load_agent
    from agents.training import DEMONSTRATIONS_FILE, TrainConfig, resolve, train

    entries = ["length", "theta", "phi", "theta_rate", "phi_rate", "range", "range_rate"]
    plans = ('imitation={"episodes": 2, "epochs": 2, "eval_every": 0, "workers": 1, "teacher": "receding_horizon", '
             '"labels": "plans", "tension_units": "equilibrium", "dagger_rounds": 1, "dagger_episodes": 1}')
    hp = [plans, "residual=false", "n_timesteps=0", "n_envs=1", "time_feature=true", 'vec="dummy"',
          f"observation_entries={entries!r}".replace("'", '"')]
    out = str(tmp_path / "plans")
    cfg = TrainConfig(algo="ppo", task="retrieval", seed=0, out=out, env_kwargs=["duration=0.6"], hp=hp,
                      eval_episodes=0, final_episodes=0, checkpoint_freq=0, progress_bar=False, tensorboard=False)
    result = train(cfg)["imitation_result"]
    assert result["dagger"][0]["decisions"] == 4  # the one plan's nodes
    saved = Demonstrations.load(os.path.join(out, DEMONSTRATIONS_FILE))
    assert saved.seeds == demo_seeds(0, 3) and len(saved) == 12
    agent = load_agent(out)
    assert agent.config["observation_entries"] == entries
    assert agent.model.observation_space.shape == (len(entries) + 1,)

    kw = task("retrieval").env_kwargs(**PLAN_KW)
    seed = DEMO_SEED0 + 901
    flown = record_plan_demonstrations("retrieval", [seed], ClonedActor(agent.model.policy, agent.make_env()),
                                       env_kwargs=kw, entries=entries, workers=1, progress=False)
    bench = run_episode(EpisodeJob("clone", policy_factory("agent", out), kw, seed))
    rec = flown.metrics[0]["replay"]
    assert rec["final_length_m"] == pytest.approx(bench["final_length_m"], rel=1e-6)
    assert rec["J_phi_theta"] == pytest.approx(bench["J_phi_theta"], rel=1e-6)

    def bad(*extra, imitation=plans):
        return TrainConfig(algo="ppo", task="retrieval", hp=[imitation, "residual=false", "time_feature=true",
                                                             'observation_entries=["theta", "range"]', *extra])

    resolve(bad())
    for extra, words in ((["residual=true", 'residual_compose="action"'], "fits the whole action"),
                         (["time_feature=false"], "needs time_feature: true"),
                         (['observation_entries=["theta", "tension"]'], "needs observation_entries among")):
        with pytest.raises(SystemExit, match=words):
            resolve(bad(*extra))
    with pytest.raises(SystemExit, match="only imitation.labels 'plans' records the chosen entries"):
        resolve(bad(imitation='imitation={"teacher": "swing_retrieval"}'))
    with pytest.raises(ValueError, match="labels 'plans' needs the teacher that plans"):
        ImitationConfig(teacher="swing_retrieval", labels="plans")
    with pytest.raises(ValueError, match="imitation.labels must be 'actions' or 'plans'"):
        ImitationConfig(teacher="receding_horizon", labels="nodes")
    from agents.imitation import equilibrium_units, loss_units

    icfg = ImitationConfig(teacher="receding_horizon", labels="plans", tension_units="equilibrium")
    # on plan nodes the tension is encoded at the range: its column gives the units without the length
    by_length = loss_units(icfg, "TetherLibration-v0", kw, None, saved.observations, entries)
    by_range = loss_units(icfg, "TetherLibration-v0", kw, None, saved.observations[:, 1:], entries[1:])
    np.testing.assert_allclose(by_range, by_length, rtol=1e-6)
    env = gym.make("TetherLibration-v0", **kw)
    np.testing.assert_allclose(by_length, equilibrium_units(env.unwrapped.config, saved.observations, [0, 1]))
    env.close()
    with pytest.raises(ValueError, match="needs the length observed: add 'length'"):
        loss_units(icfg, "TetherLibration-v0", kw, None, saved.observations[:, 1:3], ["theta", "phi"])


def test_shipped_plan_demonstrations_are_the_teachers_plans_in_the_variants_map(tmp_path, monkeypatch):
    """The plan demonstrations that ship with the project load for ``--variant plans_ratio_fit`` from
    any working directory, and hold what the variant's agent observes and acts on: decoded through the
    variant's tension map at each row's range, every tension sits on or above the plans' floor
    ``plan_tension_floor * 3 m_2 w^2 l`` (the constraint the teacher's IPOPT problem imposes, an
    independent fact; a file in another map, or a range column that is not the node's length, breaks it)
    and the floor binds somewhere; the tension stays within the channel's top."""
    from agents.imitation import load_demonstrations
    from baselines.receding_horizon import RecedingHorizonOptions
    from agents.training import TrainConfig, resolve

    monkeypatch.chdir(tmp_path)  # the entry's relative path is found inside the project
    r = resolve(TrainConfig(algo="ppo", task="retrieval", variant="plans_ratio_fit"))
    entries = list(r["observation_entries"])
    demos = load_demonstrations(r["imitation"]["demonstrations"], len(entries) + int(r["time_feature"]), 2)
    env = gym.make("TetherLibration-v0", **r["env_kwargs"])
    codec = env.unwrapped.codec
    env.close()
    assert demos.tension_ratio == r["env_kwargs"]["tension_ratio"] == codec.tension_ratio
    assert len(demos) > 10_000 and len(set(demos.seeds)) >= 6
    t = codec.tether
    length = demos.observations[:, entries.index("range")].astype(np.float64) * t.full_length
    tension = np.array([codec.tension(a, l) for a, l in zip(demos.optimal[:, 1], length)])
    floor = RecedingHorizonOptions().plan_tension_floor * 3.0 * t.orbit_rate ** 2 * t.subsatellite_mass * length
    ratio = tension / floor
    assert ratio.min() > 1.0 - 1e-5, f"a tension {ratio.min():.6f} x the plans' floor"
    assert ratio.min() < 1.01  # the floor is active on some node
    assert tension.max() <= codec.tension_max * (1.0 + 1e-9)
    assert np.all(np.abs(demos.optimal) <= 1.0)
    with pytest.raises(ValueError, match="imitation.demonstrations: no demonstrations file"):
        load_demonstrations("data/demonstrations/no_such_file.npz", len(entries) + 1, 2)
