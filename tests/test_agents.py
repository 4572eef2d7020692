"""train.py, agents/ and the benchmark command. Fast: tiny budgets, short episodes."""
from __future__ import annotations

import json
import os
import subprocess
import sys
import warnings

import numpy as np
import pytest

from agents.training.run import _primary_metric, _summary

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHORT = {"control_dt": 10.0, "duration": 0.25}  # 25 steps an episode




def _train(tmp_path, *args, name="run"):
    out = tmp_path / name
    cmd = [sys.executable, "train.py", "--out", str(out), "--env-kwargs", json.dumps(SHORT), "--eval-episodes", "1",
           "--final-episodes", "1", "--no-progress-bar", "--no-tensorboard", *args]
    env = dict(os.environ, PYTHONWARNINGS="ignore")
    res = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=240, env=env)
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    return out, res


def _acts_as_trained(out):
    """The saved agent, loaded and run by the benchmark harness on the final comparison's seed, gives
    the metrics the training run recorded for the model in memory (``final_comparison``)."""
    import yaml

    from agents.agent_policy import agent_factory
    from tether_env.benchmark import EpisodeJob, run_episode
    from tether_env.tasks.seeds import EVALUATION

    cfg = yaml.safe_load((out / "config.yaml").read_text())
    recorded = cfg["final_comparison"]["agent"]
    assert recorded["episodes"] == 1
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        loaded = run_episode(EpisodeJob("loaded", agent_factory(str(out)), cfg["env_kwargs"], EVALUATION.first))
    for k in ("J_theta", "J_phi", "J_phi_theta", "J_I", "max_deflection_m"):
        assert loaded[k] == recorded[k], k
    assert loaded["return"] == pytest.approx(recorded["return"], abs=1e-6)  # Monitor rounds the return


def _evaluate_loaded(out):
    from agents.training.evaluation import run_episodes, summarize
    from agents.io import UntrustedPickleWarning, load_agent

    with pytest.warns(UntrustedPickleWarning):
        agent = load_agent(str(out))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        venv = agent.make_env()
    s = summarize(run_episodes(agent.model, venv, [123]))
    venv.close()
    assert s["episodes"] == 1 and np.isfinite(s["J_phi_theta"]) and np.isfinite(s["return"])
    return agent, s


@pytest.mark.parametrize("algo,extra", [
    ("ppo", ["--hp", "n_steps=32", "batch_size=32", "n_epochs=1"]),
    ("sac", ["--hp", "learning_starts=20", "batch_size=16"]),
    ("td3", ["--hp", "learning_starts=20", "batch_size=16"]),
    ("tqc", ["--hp", "learning_starts=20", "batch_size=16"]),  # sb3-contrib, in the test extra
    # sb3-contrib's LSTM PPO: the harness must carry its hidden state from step to step as SB3's evaluation does
    ("recurrent_ppo", ["--hp", "n_steps=32", "batch_size=32", "n_epochs=1"]),
])
def test_smoke_train_save_load_evaluate(tmp_path, algo, extra):
    n_envs = "2" if algo in ("ppo", "recurrent_ppo") else "1"  # PPO through SubprocVecEnv
    out, res = _train(tmp_path, "--algo", algo, "--no-residual", "--total-timesteps", "64", "--n-envs", n_envs,
                      "--eval-freq", "32", "--checkpoint-freq", "32", *extra)
    for f in ("model.zip", "vecnormalize.pkl", "config.yaml", "training_curve.png", "evaluations.csv"):
        assert (out / f).exists(), f
    assert list((out / "checkpoints").glob("*.zip"))
    import yaml

    cfg = yaml.safe_load((out / "config.yaml").read_text())
    assert cfg["algo"] == algo and SHORT.items() <= cfg["env_kwargs"].items() and cfg["training_wall_time_s"] > 0
    assert "cpu" in cfg["hardware"] and cfg["n_envs"] == int(n_envs)
    import csv

    with open(out / "evaluations.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert rows and all(0 <= int(r["successes"]) <= cfg["eval_episodes"] for r in rows)
    assert 0 <= cfg["reference_eval"]["successes"] <= cfg["eval_episodes"]
    assert "successes" in cfg["final_comparison"]["agent"]
    agent, _ = _evaluate_loaded(out)
    assert agent.config["algo"] == algo
    _acts_as_trained(out)


def test_help_lists_options():
    res = subprocess.run([sys.executable, "train.py", "--help"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert res.returncode == 0
    for opt in ("--algo", "--env-id", "--env-kwargs", "--total-timesteps", "--n-envs", "--seed", "--out", "--resume",
                "--hyperparams", "--residual"):
        assert opt in res.stdout


def test_train_script_names_moved_to_agents_training():
    """``from train import X`` still works for the names that moved to ``agents.training``, with a
    DeprecationWarning naming the new home; other names are an AttributeError."""
    import agents.training
    import train

    for name in ("TrainConfig", "train", "resolve", "DEMONSTRATIONS_FILE"):
        with pytest.warns(DeprecationWarning, match=f"agents.training.{name}"):
            assert getattr(train, name) is getattr(agents.training, name)
    with pytest.raises(AttributeError):
        train.no_such_name  # noqa: B018


def test_demonstration_seed_constants_moved_to_the_seed_ranges():
    """``agents.imitation.DEMO_SEED0`` / ``DEMO_SEED_STRIDE`` still import, with a DeprecationWarning naming
    their home in ``tether_env.tasks.seeds``."""
    import agents.imitation

    with pytest.warns(DeprecationWarning, match="seeds.DEMONSTRATION.first"):
        assert agents.imitation.DEMO_SEED0 == 500_000
    with pytest.warns(DeprecationWarning, match="seeds.DEMONSTRATIONS_PER_TRAINING_SEED"):
        assert agents.imitation.DEMO_SEED_STRIDE == 1000


def _first_actions(out, n=8):
    from agents.io import load_agent

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        agent = load_agent(str(out))
        venv = agent.make_env()
    venv.seed(7)
    obs = venv.reset()
    acts = []
    for _ in range(n):
        a, _ = agent.model.predict(obs, deterministic=True)
        acts.append(a.copy())
        obs, *_ = venv.step(a)
    venv.close()
    return np.array(acts)


def test_same_seed_same_first_actions(tmp_path):
    args = ["--algo", "ppo", "--no-residual", "--total-timesteps", "64", "--n-envs", "1", "--eval-freq", "0",
            "--checkpoint-freq", "0", "--final-episodes", "0", "--hp", "n_steps=32", "batch_size=32", "n_epochs=2",
            "--seed", "3"]
    a, _ = _train(tmp_path, *args, name="a")
    b, _ = _train(tmp_path, *args, name="b")
    np.testing.assert_array_equal(_first_actions(a), _first_actions(b))


def test_resume(tmp_path):
    out, _ = _train(tmp_path, "--algo", "ppo", "--no-residual", "--total-timesteps", "64", "--n-envs", "1",
                    "--eval-freq", "0", "--checkpoint-freq", "32", "--hp", "n_steps=32", "batch_size=32", name="first")
    ckpt = sorted((out / "checkpoints").glob("rl_model_*_steps.zip"))[-1]
    out2, _ = _train(tmp_path, "--algo", "ppo", "--no-residual", "--total-timesteps", "32", "--n-envs", "1",
                     "--eval-freq", "0", "--checkpoint-freq", "0", "--resume", str(ckpt), name="second")
    import yaml

    cfg = yaml.safe_load((out2 / "config.yaml").read_text())
    assert cfg["timesteps_done"] > 64
    # the throughput counts this run's steps only (not the checkpoint's), over its own learn time
    first = yaml.safe_load((out / "config.yaml").read_text())["timesteps_done"]
    resumed_from = int(ckpt.stem.split("_")[2])
    steps_here = cfg["timesteps_done"] - resumed_from
    assert 0 < steps_here < first + 32
    assert abs(cfg["steps_per_s"] * cfg["learn_wall_time_s"] - steps_here) <= 0.05 * cfg["steps_per_s"] + 1
    assert cfg["eval_wall_time_s"] == 0.0 and cfg["training_steps_per_s"] >= cfg["steps_per_s"]


def test_resume_takes_the_algorithm_hyperparameters_given_with_hp(tmp_path):
    """``--resume`` with ``--hp learning_rate=... n_epochs=...`` trains on with those (a fine-tune at a
    smaller step), recorded as ``resume_overrides``; without ``--hp`` the checkpoint's own are kept, and
    the network's shape cannot change; ``log_std_init_channels`` sets the loaded policy's exploration."""
    import numpy as np
    from stable_baselines3 import PPO

    common = ["--algo", "ppo", "--no-residual", "--n-envs", "1", "--eval-freq", "0", "--final-episodes", "0"]
    out, _ = _train(tmp_path, *common, "--total-timesteps", "64", "--checkpoint-freq", "0",
                    "--hp", "n_steps=32", "batch_size=32", "learning_rate=3e-4", name="first")
    kept, _ = _train(tmp_path, *common, "--total-timesteps", "32", "--checkpoint-freq", "0",
                     "--resume", str(out / "model.zip"), name="kept")
    tuned, _ = _train(tmp_path, *common, "--total-timesteps", "32", "--checkpoint-freq", "0",
                      "--resume", str(out / "model.zip"), "--hp", "learning_rate=1e-5", "n_epochs=3",
                      "log_std_init_channels=[-2.5,-2.5,-2.5]", name="tuned")
    import yaml

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        first, k, t = (PPO.load(d / "model.zip") for d in (out, kept, tuned))
    assert k.learning_rate == first.learning_rate == 3e-4 and k.n_epochs == first.n_epochs
    assert t.learning_rate == 1e-5 and t.lr_schedule(1.0) == 1e-5 and t.n_epochs == 3
    assert t.policy.optimizer.param_groups[0]["lr"] == 1e-5  # the last update stepped at it
    assert yaml.safe_load((tuned / "config.yaml").read_text())["resume_overrides"] == {
        "learning_rate": 1e-5, "n_epochs": 3, "log_std_init_channels": [-2.5] * 3}
    # the exploration was set at the load (and moved by one small update at most)
    assert np.allclose(t.policy.log_std.detach().numpy(), -2.5, atol=0.01)
    assert not np.allclose(first.policy.log_std.detach().numpy(), -2.5, atol=0.5)
    assert yaml.safe_load((kept / "config.yaml").read_text())["resume_overrides"] == {}
    from agents.algos import load_model
    from agents.training.config import TrainConfig, resolve

    with pytest.raises(SystemExit, match="policy_kwargs cannot change on --resume"):
        resolve(TrainConfig(resume=str(out / "model.zip"), hp=['{"policy_kwargs": {"net_arch": [8]}}']))
    with pytest.raises(SystemExit, match="policy cannot change on --resume"):
        resolve(TrainConfig(resume=str(out / "model.zip"), hp=["policy=MultiInputPolicy"]))
    with pytest.raises(ValueError, match="libration_shaping cannot change when a saved model is loaded"):
        load_model("ppo", str(out / "model.zip"), None, {"libration_shaping": 1.0})


def test_resume_clips_the_rewards_as_the_entry_says(tmp_path):
    """On ``--resume`` the saved observation statistics are kept and the entry's ``normalize`` clips
    (here ``--hp '{"normalize": {"clip_reward": 1000}}'``) replace the checkpoint's: a terminal cost
    larger than ten return deviations then reaches the learner whole."""
    import pickle

    common = ["--algo", "ppo", "--no-residual", "--n-envs", "1", "--eval-freq", "0", "--final-episodes", "0",
              "--checkpoint-freq", "0"]
    out, _ = _train(tmp_path, *common, "--total-timesteps", "64", "--hp", "n_steps=32", "batch_size=32",
                    '{"normalize": {"clip_reward": 10.0}}', name="first")
    lifted, _ = _train(tmp_path, *common, "--total-timesteps", "32", "--resume", str(out / "model.zip"),
                       "--hp", '{"normalize": {"clip_reward": 1000.0}}', name="lifted")

    def saved(d):
        with open(d / "vecnormalize.pkl", "rb") as fh:
            return pickle.load(fh)

    first, after = saved(out), saved(lifted)
    assert first.clip_reward == 10.0 and after.clip_reward == 1000.0
    assert after.clip_obs == first.clip_obs
    assert after.obs_rms.count > first.obs_rms.count  # the statistics went on from the checkpoint's


def test_residual_wrapper_zero_action_is_reference():
    import gymnasium as gym

    import tether_env  # noqa: F401
    from agents.residual import ResidualWrapper, make_reference

    env = gym.make("TetherLibration-v0", **SHORT)
    ref = make_reference(env)
    wrapped = ResidualWrapper(gym.make("TetherLibration-v0", **SHORT), scale=0.5)
    o1, _ = env.reset(seed=5)
    o2, _ = wrapped.reset(seed=5)
    for _ in range(5):
        a, _ = ref.predict(o1, deterministic=True)
        o1, r1, *_ = env.step(a)
        o2, r2, _, _, info = wrapped.step(np.zeros(wrapped.action_space.shape))
        np.testing.assert_allclose(o1, o2)
        assert r1 == r2
    _, _, _, _, info = wrapped.step(np.ones(wrapped.action_space.shape))
    np.testing.assert_allclose(info["applied_action"], np.clip(info["reference_action"] + 0.5, -1, 1))
    part = ResidualWrapper(gym.make("TetherLibration-v0", **SHORT), scale=0.5, channels=["attach_vy", "attach_vz"])
    assert part.action_space.shape == (2,)


def test_residual_training_smoke(tmp_path):
    out, res = _train(tmp_path, "--algo", "ppo", "--residual", "--total-timesteps", "64", "--n-envs", "1",
                      "--eval-freq", "32", "--checkpoint-freq", "0", "--hp", "n_steps=32", "batch_size=32")
    assert "reference" in res.stdout
    _evaluate_loaded(out)
    _acts_as_trained(out)  # the residual base law rebuilt from the saved configuration


def test_residual_around_the_swing_retrieval_law(tmp_path):
    from agents.io import load_agent
    from baselines.swing_retrieval import SwingRetrievalPolicy

    out, _ = _train(tmp_path, "--algo", "ppo", "--task", "retrieval", "--residual", "--total-timesteps", "64",
                    "--n-envs", "1", "--eval-freq", "0", "--checkpoint-freq", "0", "--final-episodes", "0",
                    "--hp", "n_steps=32", "batch_size=32", "residual_base=swing_retrieval")
    cfg = (out / "config.yaml").read_text()
    assert "base: swing_retrieval" in cfg
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        venv = load_agent(str(out)).make_env()
    env = venv.envs[0] if hasattr(venv, "envs") else venv.venv.envs[0]
    while not hasattr(env, "reference"):
        env = env.env
    assert isinstance(env.reference, SwingRetrievalPolicy)
    venv.close()
    bad = subprocess.run([sys.executable, "train.py", "--out", str(tmp_path / "bad"), "--residual", "--hp",
                          "residual_base=mission", "--total-timesteps", "32"], cwd=ROOT, capture_output=True,
                         text=True, timeout=240)
    assert bad.returncode != 0 and "residual_base must be one of" in bad.stderr


def test_a_residual_composing_in_the_swing_laws_terms():
    import gymnasium as gym

    import tether_env  # noqa: F401
    from agents.residual import ResidualWrapper
    from baselines.swing_retrieval import SwingRetrievalPolicy

    kw = {"task": "retrieval", "model": "rigid", "control_dt": 10.0, "actuators": ["current", "tension"]}
    law = SwingRetrievalPolicy(gym.make("TetherLibration-v0", **kw).unwrapped.config)
    env = ResidualWrapper(gym.make("TetherLibration-v0", **kw), scale=0.3, base="swing_retrieval", compose="law")
    assert env.action_space.shape == (2,) and env.channel_names == ("reel_rate", "current")
    obs, _ = env.reset(seed=4)
    assert np.array_equal(law.adjusted_action(obs, (0.0, 0.0)), law.action(obs))
    _, _, _, _, info = env.step(np.zeros(2, dtype=np.float32))
    assert np.array_equal(info["applied_action"], info["reference_action"])
    obs = env._obs
    for _ in range(100):  # past the first reel-in, where the tension is at its top either way
        if abs(law.action(obs)[1]) < 0.9:
            break
        obs, *_ = env.step(np.zeros(2, dtype=np.float32))
    slower = law.adjusted_action(obs, (-0.3, 0.0))
    assert slower[1] < law.action(obs)[1]  # the tension follows the slower reel
    more = law.adjusted_action(obs, (0.0, 0.3))
    assert more[0] == pytest.approx(min(1.0, law.action(obs)[0] + 0.3), abs=1e-6)
    with pytest.raises(ValueError, match="compose='law' needs a base law"):
        ResidualWrapper(gym.make("TetherLibration-v0", **kw), compose="law")
    with pytest.raises(ValueError, match="channels do not apply"):
        ResidualWrapper(gym.make("TetherLibration-v0", **kw), base="swing_retrieval", compose="law",
                        channels=["current"])


@pytest.mark.slow  # tens of seconds on 2 cores: the slow tier, which .ci/run also runs
def test_benchmark_command(tmp_path):
    """``python -m agents.evaluate --agent RUN`` scores a freshly trained run on its task's leaderboard:
    in its own env kwargs, beside the reference in the same env, with the task's reference and zero rows."""
    out, _ = _train(tmp_path, "--algo", "ppo", "--no-residual", "--total-timesteps", "32", "--n-envs", "1",
                    "--eval-freq", "0", "--checkpoint-freq", "0", "--final-episodes", "0", "--hp", "n_steps=32",
                    "batch_size=32", name="bench")
    res = subprocess.run([sys.executable, "-m", "agents.evaluate", "--agent", str(out), "--episodes", "1",
                          "--env-kwargs", "duration=0.1", "--bounds", "none", "--out-dir", str(tmp_path / "b"),
                          "--workers", "1"], cwd=ROOT, capture_output=True, text=True, timeout=240)
    assert res.returncode == 0, res.stderr[-3000:]
    assert "| policy |" in res.stdout and "| bench |" in res.stdout
    data = json.loads((tmp_path / "b" / "stationkeeping.json").read_text())
    names = {"bench", "reference_in_bench_env", "zero", "reference"}
    assert names <= set(data)
    for n in names:
        for k in ("J_theta", "J_phi", "J_I", "failures", "J_theta_std", "J_phi_std", "J_I_std", "max_deflection_m",
                  "offset_rms_m", "return"):
            assert k in data[n], (n, k)
        assert data[n]["episodes"] == 1
    assert data["bench"]["env_kwargs"] == data["reference_in_bench_env"]["env_kwargs"]
    assert data["bench"]["ratio_to_reference"] == pytest.approx(
        data["bench"]["J_phi_theta"] / data["reference_in_bench_env"]["J_phi_theta"])
    assert (tmp_path / "b" / "stationkeeping.md").read_text().count("|") > 10
    assert (tmp_path / "b" / "stationkeeping.png").exists()


def test_env_kwargs_parsing():
    from tether_env.env import parse_env_kwargs

    assert parse_env_kwargs(['{"scenario": "retrieval"}', "control_dt=5", "model=rigid", "x=true"]) == {
        "scenario": "retrieval", "control_dt": 5, "model": "rigid", "x": True}


def test_train_on_a_benchmark_task(tmp_path):
    """--task applies the task's benchmark env kwargs and its hyperparameter entry; bad names are refused."""
    import yaml

    out, res = _train(tmp_path, "--task", "electrodynamic", "--algo", "ppo", "--total-timesteps", "64",
                      "--n-envs", "1", "--eval-freq", "0", "--checkpoint-freq", "0", "--hp", "n_steps=32",
                      "batch_size=32", "n_epochs=1", "imitation=false")  # the cloning has its own test
    cfg = yaml.safe_load((out / "config.yaml").read_text())
    assert cfg["task"] == "electrodynamic" and cfg["env_kwargs"]["mission_current"] == 1.0
    assert cfg["env_kwargs"]["attachment_law"] == "wave_absorbing"
    # the entry TetherLibration-v0/electrodynamic applies: a residual at scale 1 with the time left observed
    assert cfg["residual"] is True and cfg["residual_kwargs"]["scale"] == 1.0 and cfg["time_feature"] is True
    assert cfg["imitation"] is None and cfg["imitation_result"] is None
    assert cfg["hyperparams"]["gamma"] == 0.99
    bad = subprocess.run([sys.executable, "train.py", "--task", "docking", "--out", str(tmp_path / "x")], cwd=ROOT,
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode != 0 and "--task must be one of" in bad.stderr


@pytest.mark.parametrize("algo,name", [("sac", "stationkeeping"), ("ppo", "robust_stationkeeping"),
                                       ("ppo", "retrieval")])
def test_task_entries_do_not_inherit_the_default_agents_channels(algo, name):
    """--residual on a task corrects that task's channels, not the default agent's attachment ones."""
    from tether_env.tasks import task
    from agents.training import TrainConfig, resolve

    r = resolve(TrainConfig(algo=algo, task=name, residual=True))
    assert r["residual_kwargs"].get("channels") is None
    assert r["env_kwargs"] == task(name).env_kwargs()


def test_train_on_the_batched_env_with_evaluation(tmp_path):
    """--vec batched with VecNormalize, failure penalty and evaluations during training."""
    out, res = _train(tmp_path, "--vec", "batched", "--algo", "ppo", "--no-residual", "--total-timesteps", "64",
                      "--n-envs", "2", "--eval-freq", "32", "--checkpoint-freq", "0", "--failure-penalty", "5",
                      "--hp", "n_steps=16", "batch_size=32", "n_epochs=1", name="batched")
    import csv

    with open(out / "evaluations.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert [int(r["timesteps"]) for r in rows] == [32, 64]  # every --eval-freq environment steps of the two copies
    _acts_as_trained(out)  # trained on the batched env, scored on the plain one


def _shaped_minus_raw(kw, wrap, potential, seed, action_seed):
    """One episode of random actions in a raw env and in ``wrap(env)``: the sum of the shaped reward's
    excess over the raw one, ``potential(info_T) - potential(info_0)`` from the raw env's infos, the
    number of steps and ``potential(info_0)``."""
    import numpy as np
    from stable_baselines3.common.vec_env import DummyVecEnv

    from agents.envs import env_factory

    raw = DummyVecEnv([env_factory("TetherLibration-v0", kw)])
    shaped = wrap(DummyVecEnv([env_factory("TetherLibration-v0", kw)]))
    raw.seed(seed)
    shaped.seed(seed)
    raw.reset()
    shaped.reset()
    start = potential(raw.reset_infos[0])
    rng = np.random.default_rng(action_seed)
    diff, done, steps = 0.0, False, 0
    while not done:
        a = rng.uniform(-1, 1, size=(1,) + raw.action_space.shape).astype(np.float32)
        _, r0, d0, i0 = raw.step(a)
        _, r1, d1, _ = shaped.step(a)
        assert d0[0] == d1[0]
        diff += float(r1[0]) - float(r0[0])
        done, steps = bool(d0[0]), steps + 1
    return diff, potential(i0[0]) - start, steps, start


def test_libration_shaping_telescopes_to_the_energy_change():
    """Potential-based shaping with gamma = 1 adds Phi(s_T) - Phi(s_0) over an episode, where
    Phi = -weight * E and E = 1/2 (theta'^2 + 3 theta^2 + phi'^2 + 4 phi^2) from the info's SI
    angles and rates (divided by the orbit rate): an independent decoding of the observation."""
    from agents.envs import vec_libration_shaping
    from tether_env import TetherParams

    kw = {"task": "stationkeeping", "control_dt": 60.0, "duration": 0.5, "actuators": ["current"]}
    w = TetherParams().orbit_rate

    def energy(info):
        return 0.5 * ((info["theta_rate"] / w) ** 2 + 3 * info["theta"] ** 2
                      + (info["phi_rate"] / w) ** 2 + 4 * info["phi"] ** 2)

    diff, expected, steps, start = _shaped_minus_raw(kw, lambda v: vec_libration_shaping(v, 2.0, 1.0),
                                                     lambda info: -2.0 * energy(info), seed=3, action_seed=0)
    assert steps > 3 and -start / 2.0 > 1e-3  # the start's libration energy
    assert abs(expected) > 1e-5  # the current moved the energy
    assert diff == pytest.approx(expected, rel=1e-4, abs=1e-7)


def test_out_of_plane_shaping_telescopes_to_the_roll_energy_change():
    """The out-of-plane shaping with gamma = 1 adds Phi(s_T) - Phi(s_0) with Phi = -weight * 1/2 (phi'^2
    + 4 phi^2) from the info's SI roll angle and rate: the in-plane energy, which the current also moves,
    is not in it (the test tells the two potentials apart)."""
    from agents.envs import vec_out_of_plane_shaping
    from tether_env import TetherParams

    kw = {"task": "electrodynamic", "control_dt": 60.0, "duration": 0.5, "actuators": ["current"]}
    w = TetherParams().orbit_rate

    def roll(info):
        return -5.0 * 0.5 * ((info["phi_rate"] / w) ** 2 + 4 * info["phi"] ** 2)

    def pitch(info):
        return -5.0 * 0.5 * ((info["theta_rate"] / w) ** 2 + 3 * info["theta"] ** 2)

    def shaped(potential):
        return _shaped_minus_raw(kw, lambda v: vec_out_of_plane_shaping(v, 5.0, 1.0), potential, seed=4,
                                 action_seed=2)

    diff, expected, steps, _ = shaped(roll)
    assert steps > 3 and abs(expected) > 1e-5
    assert diff == pytest.approx(expected, rel=1e-4, abs=1e-7)
    _, in_plane, _, _ = shaped(pitch)
    assert abs(in_plane) > 1e-5 and abs(diff - in_plane) > 0.1 * abs(diff)


def test_length_shaping_telescopes_to_the_length_change():
    """Length shaping with gamma = 1 adds Phi(s_T) - Phi(s_0) over an episode, where
    Phi = -weight |l - l_target| / L_f from the info's SI length and target (an independent decoding of
    the observation); with gamma < 1 the sum differs from it, so the test can tell the two apart."""
    from agents.envs import vec_length_shaping
    from tether_env import TetherParams

    kw = {"task": "retrieval", "control_dt": 10.0, "duration": 0.05}
    full = TetherParams().full_length

    def potential(info):
        return -3.0 * abs(info["length"] - info["target_length"]) / full

    def shaped_sum(gamma):
        return _shaped_minus_raw(kw, lambda v: vec_length_shaping(v, 3.0, gamma), potential, seed=5,
                                 action_seed=1)[:2]

    diff, expected = shaped_sum(1.0)
    assert abs(expected) > 1e-4  # the reel moved the length
    assert diff == pytest.approx(expected, rel=1e-4, abs=1e-7)
    assert abs(shaped_sum(0.9)[0] - expected) > 1e-3


def test_shaping_refuses_a_partial_observation():
    from agents.envs import make_vec_env

    with pytest.raises(ValueError, match="observation_entries"):
        make_vec_env("TetherLibration-v0", 1, {"task": "retrieval"}, vec="dummy", length_shaping=1.0,
                     observation_entries=["theta", "phi"])


def test_time_feature_counts_down_and_makes_the_time_limit_terminal():
    """TimeFeature appends 1 - k/max_steps; in training the time limit becomes a termination (no
    bootstrap past the end), in evaluation the environment's own truncation stays; an early
    termination by the environment stays a termination; the shaping ignores the extra entry."""
    from gymnasium.utils.env_checker import check_env
    from stable_baselines3.common.vec_env import DummyVecEnv

    import gymnasium as gym

    from agents.envs import TimeFeature, env_factory, make_vec_env, vec_libration_shaping

    kw = {"task": "electrodynamic", "control_dt": 60.0, "duration": 0.4, "actuators": ["current"]}
    check_env(TimeFeature(gym.make("tether_env:TetherLibration-v0", **kw).unwrapped), skip_render_check=True)
    env = env_factory("TetherLibration-v0", kw, time_feature=True)()
    max_steps = env.unwrapped.config.max_steps
    obs, _ = env.reset(seed=1)
    assert obs.shape == (23,) and obs[-1] == 1.0 and env.observation_space.contains(obs)
    k, trunc = 0, False
    while not trunc:
        obs, _, term, trunc, _ = env.step(env.action_space.sample())
        k += 1
        assert not term and obs[-1] == pytest.approx(1.0 - k / max_steps)
    assert k == max_steps and obs[-1] == 0.0

    venvs = [DummyVecEnv([env_factory("TetherLibration-v0", kw, time_feature=True, time_limit_terminal=t)])
             for t in (False, True)]
    for v, terminal in zip(venvs, (False, True)):
        v.seed(2)
        v.reset()
        for _ in range(max_steps):
            _, _, done, infos = v.step(np.zeros((1, 1), dtype=np.float32))
        assert done[0] and infos[0]["TimeLimit.truncated"] is (not terminal)

    # an episode that fails early: a failure, whether or not the time limit is terminal
    fail = {"task": "stationkeeping", "control_dt": 60.0, "duration": 20.0, "max_deflection": 0.01}
    env = env_factory("TetherLibration-v0", fail, time_feature=True, time_limit_terminal=True)()
    env.reset(seed=0)
    term = trunc = False
    while not (term or trunc):
        _, _, term, trunc, info = env.step(np.zeros(env.action_space.shape, dtype=np.float32))
    assert term and info.get("termination_reason")

    with_tf, without = (vec_libration_shaping(DummyVecEnv([env_factory("TetherLibration-v0", kw, time_feature=t)]),
                                              3.0, 0.99) for t in (True, False))
    for v in (with_tf, without):
        v.seed(4)
        v.reset()
    rng = np.random.default_rng(1)
    for _ in range(max_steps):
        a = rng.uniform(-1, 1, size=(1, 1)).astype(np.float32)
        assert with_tf.step(a)[1][0] == without.step(a)[1][0]

    with pytest.raises(ValueError, match="time_limit_terminal needs time_feature"):
        make_vec_env("TetherLibration-v0", 1, kw, time_limit_terminal=True)
    with pytest.raises(ValueError, match="observation_entries are not available with vec='batched'"):
        make_vec_env("TetherLibration-v0", 2, kw, vec="batched", observation_entries=["theta"])


def test_the_batched_time_feature_counts_as_the_single_envs():
    """On the batched env the time feature is the single env's TimeFeature: 1 - k/max_steps after k
    steps, the same observations copy by copy, 0 in the terminal observation at the time limit and
    1 in the reset observation that replaces it; with time_limit_terminal the time limit is a
    termination there too, and an early failure stays one."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    from agents.envs import env_factory, make_vec_env, vec_time_feature

    kw = {"task": "electrodynamic", "control_dt": 60.0, "duration": 0.3, "actuators": ["current"]}
    batched = make_vec_env("TetherLibration-v0", 2, kw, vec="batched", time_feature=True, time_limit_terminal=True)
    single = DummyVecEnv([env_factory("TetherLibration-v0", kw, rank=i, time_feature=True) for i in range(2)])
    max_steps = batched.get_attr("config", [0])[0].max_steps
    assert batched.observation_space.shape == single.observation_space.shape == (23,)
    batched.seed(3)
    single.seed(3)
    ob, os_ = batched.reset(), single.reset()
    np.testing.assert_array_equal(ob, os_)
    assert np.all(ob[:, -1] == 1.0)
    rng = np.random.default_rng(0)
    for k in range(1, max_steps + 1):
        a = rng.uniform(-1, 1, size=(2, 1)).astype(np.float32)
        ob, _, db, ib = batched.step(a)
        os_, _, ds, is_ = single.step(a)
        assert list(db) == list(ds) == [k == max_steps] * 2
        np.testing.assert_allclose(ob, os_, rtol=0, atol=1e-6)
    for i in range(2):
        np.testing.assert_allclose(ib[i]["terminal_observation"], is_[i]["terminal_observation"], rtol=0, atol=1e-6)
        assert ib[i]["terminal_observation"][-1] == 0.0 and ob[i, -1] == 1.0
        assert ib[i]["TimeLimit.truncated"] is False and is_[i]["TimeLimit.truncated"] is True

    fail = {"task": "stationkeeping", "control_dt": 60.0, "duration": 20.0, "max_deflection": 0.01}
    v = make_vec_env("TetherLibration-v0", 1, fail, vec="batched", time_feature=True, time_limit_terminal=True)
    v.seed(0)
    v.reset()
    done = [False]
    k = 0
    while not done[0]:
        _, _, done, infos = v.step(np.zeros((1,) + v.action_space.shape, dtype=np.float32))
        k += 1
    assert k < v.get_attr("config", [0])[0].max_steps and infos[0].get("termination_reason")
    assert infos[0]["terminal_observation"][-1] == pytest.approx(1.0 - k / v.get_attr("config", [0])[0].max_steps)
    with pytest.raises(ValueError, match="max_steps must be an integer"):
        vec_time_feature(v, 0)


def test_observation_entries_are_the_named_entries_of_the_observation():
    """ObservationEntries: the agent sees the named entries of the environment's own observation (the
    same episode stepped without it), in the observation's order, before the time feature; a residual
    base still observes everything (the same actions as the residual agent without the selection);
    unknown names, repeats and the batched env are refused with the parameter named."""
    from gymnasium.utils.env_checker import check_env
    from stable_baselines3.common.vec_env import DummyVecEnv

    import gymnasium as gym

    from agents.envs import ObservationEntries, env_factory, make_vec_env
    from tether_env.env.spaces import OBS_NAMES
    from tether_env.tasks import task

    kw = task("retrieval").env_kwargs(duration=0.3)
    check_env(ObservationEntries(gym.make("tether_env:TetherLibration-v0", **kw).unwrapped, ["theta", "range"]),
              skip_render_check=True)
    names = ["range", "theta", "phi_rate"]  # given out of order
    index = [OBS_NAMES.index(n) for n in ("theta", "phi_rate", "range")]
    for residual in (None, {"scale": 0.3, "base": "swing_retrieval"}):
        picked = env_factory("TetherLibration-v0", kw, residual, time_feature=True, observation_entries=names)()
        whole = env_factory("TetherLibration-v0", kw, residual, time_feature=True)()
        assert picked.observation_space.shape == (4,)
        rng = np.random.default_rng(3)
        o1, _ = picked.reset(seed=5)
        o2, _ = whole.reset(seed=5)
        for _ in range(10):
            np.testing.assert_array_equal(o1[:-1], o2[index])
            assert o1[-1] == o2[-1]
            a = rng.uniform(-1, 1, size=picked.action_space.shape).astype(np.float32)
            o1, r1, *_ = picked.step(a)
            o2, r2, *_ = whole.step(a)
            assert r1 == r2
    with pytest.raises(ValueError, match="observation_entries: unknown entries \\['thetta'\\]"):
        make_vec_env("TetherLibration-v0", 1, kw, observation_entries=["thetta"])
    with pytest.raises(ValueError, match="observation_entries: an entry named twice"):
        make_vec_env("TetherLibration-v0", 1, kw, observation_entries=["theta", "theta"])
    with pytest.raises(ValueError, match="observation_entries must be a non-empty list"):
        make_vec_env("TetherLibration-v0", 1, kw, observation_entries="theta")
    with pytest.raises(ValueError, match="not available with vec='batched'"):
        make_vec_env("TetherLibration-v0", 2, kw, vec="batched", observation_entries=["theta"])
    assert isinstance(make_vec_env("TetherLibration-v0", 1, kw, observation_entries=["theta"]), DummyVecEnv)


def test_train_with_the_time_feature_saves_an_agent_that_loads(tmp_path):
    """An agent trained with time_feature: its config says so and the loaded env gives it 23 entries."""
    out, _ = _train(tmp_path, "--algo", "sac", "--no-residual", "--total-timesteps", "48", "--eval-freq", "0",
                    "--checkpoint-freq", "0", "--hp", "learning_starts=20", "batch_size=16", "time_feature=true",
                    name="tf")
    agent, _ = _evaluate_loaded(out)
    assert agent.config["time_feature"] is True and agent.model.observation_space.shape == (23,)


def test_final_angle_penalty_charges_only_the_last_step():
    """The penalty changes only the reward of the step that reaches the time limit, by
    penalty * max(0, (a_T - a/2) / (a/2)), with a_T from the info's angles and a the task's
    final-angle limit; a task without a final-angle criterion is refused."""
    from agents.envs import env_factory
    from tether_env.tasks import task

    kw = {"task": "electrodynamic", "control_dt": 60.0, "duration": 0.4, "actuators": ["current"]}
    shaped, plain = (env_factory("TetherLibration-v0", kw, final_angle_penalty=p)() for p in (10.0, 0.0))
    shaped.reset(seed=1)
    plain.reset(seed=1)
    done = False
    while not done:
        a = np.zeros(1, dtype=np.float32)
        _, r1, t1, tr1, info = shaped.step(a)
        _, r0, _, _, _ = plain.step(a)
        done = t1 or tr1
        if not done:
            assert r1 == r0
    half = np.radians(task("electrodynamic").success.final_angle_deg) / 2
    final = max(abs(info["theta"]), abs(info["phi"]))
    assert final > 2 * half  # the mission current alone leaves the libration above the limit
    assert r0 - r1 == pytest.approx(10.0 * (final - half) / half, rel=1e-9)
    with pytest.raises(ValueError, match="final_angle_penalty needs a task"):
        env_factory("TetherLibration-v0", {"task": "deployment"}, final_angle_penalty=1.0)()


def test_final_angle_penalty_on_the_batched_env_charges_only_the_last_step():
    """On the batched env (``vec="batched"``) the penalty likewise changes only the rewards of the steps at
    which a copy reaches the time limit, by penalty * max(0, (a_T - a/2) / (a/2)) from that step's info;
    a task without a final-angle criterion is refused."""
    from agents.envs import make_vec_env
    from tether_env.tasks import task

    kw = {"task": "electrodynamic", "control_dt": 60.0, "duration": 0.4, "actuators": ["current"]}
    shaped, plain = (make_vec_env("TetherLibration-v0", 2, kw, seed=3, vec="batched", final_angle_penalty=p)
                     for p in (10.0, 0.0))
    shaped.reset()
    plain.reset()
    half = np.radians(task("electrodynamic").success.final_angle_deg) / 2
    ends, max_steps = 0, int(shaped.get_attr("config", [0])[0].max_steps)
    for _ in range(max_steps):
        a = np.zeros((2, 1), dtype=np.float32)
        _, r1, d1, infos = shaped.step(a)
        _, r0, _, _ = plain.step(a)
        for i in range(2):
            if d1[i]:
                ends += 1
                final = max(abs(infos[i]["theta"]), abs(infos[i]["phi"]))
                assert final > 2 * half  # the mission current alone leaves the libration above the limit
                assert r0[i] - r1[i] == pytest.approx(10.0 * (final - half) / half, rel=1e-6)
            else:
                assert r1[i] == r0[i]
    assert ends == 2
    with pytest.raises(ValueError, match="final_angle_penalty needs a task"):
        make_vec_env("TetherLibration-v0", 2, {"task": "deployment"}, vec="batched", final_angle_penalty=1.0)


@pytest.mark.slow  # tens of seconds on 2 cores: the slow tier, which .ci/run also runs
def test_train_reward_weights_apply_in_training_only(tmp_path):
    """``train_reward_weights`` reweights the training reward (the monitor's episode returns), while the
    saved env kwargs, and so every evaluation, keep the task's reward."""
    import pandas as pd
    import yaml

    args = ["--algo", "ppo", "--no-residual", "--total-timesteps", "32", "--n-envs", "1", "--eval-freq", "0",
            "--checkpoint-freq", "0", "--hp", "n_steps=32", "batch_size=32", "n_epochs=1", "--seed", "5"]
    plain, _ = _train(tmp_path, *args, name="plain")
    heavy, _ = _train(tmp_path, *args, "--hp", 'train_reward_weights={"phi": 1000.0}', name="heavy")

    def first_return(out):
        f = next((out / "monitor").glob("*.monitor.csv"))
        return float(pd.read_csv(f, skiprows=1)["r"].iloc[0])

    assert first_return(heavy) < 100 * first_return(plain) < 0  # same actions (same seed), a heavier phi cost
    cfg_plain = yaml.safe_load((plain / "config.yaml").read_text())
    cfg = yaml.safe_load((heavy / "config.yaml").read_text())
    assert cfg["train_reward_weights"] == {"phi": 1000.0} and cfg_plain["train_reward_weights"] == {}
    assert "phi_cost_weight" not in cfg["env_kwargs"]
    assert cfg["final_comparison"]["reference"] == cfg_plain["final_comparison"]["reference"]


def test_evaluation_episodes_come_from_the_entry_unless_given():
    from agents.training import TrainConfig, resolve

    assert resolve(TrainConfig(algo="ppo", task="retrieval"))["eval_episodes"] == 10  # the entry's
    assert resolve(TrainConfig(algo="ppo", task="retrieval", eval_episodes=2))["eval_episodes"] == 2
    assert resolve(TrainConfig(algo="ppo", task="deployment"))["eval_episodes"] == 3  # no entry value


def test_train_reward_weights_errors(tmp_path):
    from agents.training import TrainConfig, resolve

    with pytest.raises(SystemExit, match="unknown reward term 'lenght'"):
        resolve(TrainConfig(hp=['train_reward_weights={"lenght": 2}'], out=str(tmp_path)))
    with pytest.raises(SystemExit, match=r"train_reward_weights\['length'\] must be a finite weight >= 0"):
        resolve(TrainConfig(hp=['train_reward_weights={"length": -1}'], out=str(tmp_path)))


def test_train_spread_widens_the_training_starts_only(tmp_path):
    """``train_spread`` sets the training environments' reset noise: their initial roll spreads over the
    wider range (beyond the task's 10 +- 2 deg), while the resolved env kwargs, which the evaluations and
    the saved agent use, keep the task's spread. Unknown fields and out-of-range values are refused."""
    from agents.envs import _angles
    from agents.training import TrainConfig, resolve
    from agents.training.run import _training_venv

    from tether_env.tasks import task

    cfg = TrainConfig(task="electrodynamic", variant="scratch", n_envs=8, vec="dummy", seed=4, out=str(tmp_path),
                      hp=['train_spread={"phi_range_deg": 6.0}'])
    r = resolve(cfg)
    assert r["train_spread"] == {"phi_range_deg": 6.0} and "phi_range_deg" not in r["env_kwargs"]
    venv = _training_venv(cfg, r, 0.99)
    try:
        phi0 = np.degrees(_angles(venv.reset())[1])
        assert [c.spread.phi_range_deg for c in venv.get_attr("config")] == [6.0] * 8
    finally:
        venv.close()
    ic = np.degrees(task("electrodynamic").initial.phi)
    assert np.all(np.abs(phi0 - ic) <= 6.0 + 1e-9)
    assert np.any(np.abs(phi0 - ic) > task("electrodynamic").spread.phi_range_deg)  # outside the task's spread
    with pytest.raises(SystemExit, match="train_spread: unknown field.*'phi_range'.*phi_range_deg"):
        resolve(TrainConfig(task="electrodynamic", hp=['train_spread={"phi_range": 3}'], out=str(tmp_path)))
    with pytest.raises(SystemExit, match=r"train_spread: phi_range_deg must be in \[0, 45\] deg"):
        resolve(TrainConfig(task="electrodynamic", hp=['train_spread={"phi_range_deg": 50}'], out=str(tmp_path)))


@pytest.mark.parametrize("vec", ["dummy", "batched"])
def test_final_length_penalty_on_the_last_step_only(vec):
    """At the time limit only: ``P * max(0, (|l - l_target| - tol/2) / (tol/2))`` from that step's info."""
    from agents.envs import make_vec_env

    from tether_env.tasks import task

    kw = task("deployment").env_kwargs(duration=0.05)  # 6 decisions of 10 s, far short of 20 km
    plain = make_vec_env("TetherLibration-v0", 1, kw, seed=3, vec=vec)
    pen = make_vec_env("TetherLibration-v0", 1, kw, seed=3, vec=vec, final_length_penalty=2.0)
    plain.reset(), pen.reset()
    action = np.array([[0.3, 0.2]], dtype=np.float32)
    for k in range(20):
        _, r0, d0, i0 = plain.step(action)
        _, r1, d1, i1 = pen.step(action)
        assert d0[0] == d1[0]
        if d0[0]:
            assert i0[0]["TimeLimit.truncated"]
            miss = abs(i0[0]["length"] - i0[0]["target_length"])
            assert miss > 200.0
            assert r1[0] == pytest.approx(r0[0] - 2.0 * (miss - 200.0) / 200.0, rel=1e-6)
            break
        assert r1[0] == r0[0]
    else:
        pytest.fail("the episode did not reach its time limit")


@pytest.mark.parametrize("vec", ["dummy", "batched"])
def test_success_cost_charges_time_until_the_target_and_a_broken_limit_once(vec):
    """``time_to_target_cost`` W: ``-W w dt`` a step while the length is outside the tolerance;
    ``limit_penalty`` P: ``-P`` at the one step where an angle first exceeds the criterion's limit."""
    from agents.envs import make_vec_env

    from tether_env.tasks import task

    kw = task("retrieval").env_kwargs(duration=0.2)
    step_rad = 10.0 * task("retrieval").tether.orbit_rate
    plain = make_vec_env("TetherLibration-v0", 1, kw, seed=3, vec=vec)
    cost = make_vec_env("TetherLibration-v0", 1, kw, seed=3, vec=vec, time_to_target_cost=2.0, limit_penalty=7.0)
    plain.reset(), cost.reset()
    action = np.array([[0.5, 0.0]], dtype=np.float32)  # the reel at the equilibrium tension: 20 km throughout
    steps = 0
    for _ in range(40):
        _, r0, d0, i0 = plain.step(action)
        _, r1, d1, _i1 = cost.step(action)
        steps += 1
        assert r1[0] == pytest.approx(r0[0] - 2.0 * step_rad, abs=1e-6)  # 20 km from the target throughout
        if d0[0]:
            break
    assert steps >= 3
    # a limit broken: the criterion's 60 deg is beyond this short run; a 0.01 deg one is broken at once
    from agents.envs import vec_success_cost
    from dataclasses import replace

    spec = task("retrieval")
    tight = replace(spec, success=replace(spec.success, max_angle_deg=0.01))
    venv = vec_success_cost(make_vec_env("TetherLibration-v0", 1, kw, seed=3, vec=vec), tight, 0.0, 7.0, step_rad)
    ref = make_vec_env("TetherLibration-v0", 1, kw, seed=3, vec=vec)
    venv.reset(), ref.reset()
    charged = []
    for _ in range(5):
        _, r1, _, _ = venv.step(action)
        _, r0, _, _ = ref.step(action)
        charged.append(float(r0[0] - r1[0]))
    assert charged == pytest.approx([7.0, 0.0, 0.0, 0.0, 0.0], abs=1e-6)


def test_final_length_penalty_errors():
    from agents.envs import make_vec_env

    with pytest.raises(ValueError, match="length tolerance"):
        make_vec_env("TetherLibration-v0", 1, {"task": "stationkeeping", "duration": 0.05}, final_length_penalty=1.0)
    with pytest.raises(ValueError, match="time_limit_terminal"):
        make_vec_env("TetherLibration-v0", 1, {"task": "deployment", "duration": 0.05}, final_length_penalty=1.0,
                     time_feature=True, time_limit_terminal=True)


def test_normalize_mapping_reaches_vecnormalize(tmp_path):
    """``normalize: {clip_reward: C}`` sets VecNormalize's reward clip (default 10, which caps a large
    failure penalty); the saved statistics carry it."""
    import inspect
    import pickle

    from stable_baselines3.common.vec_env import VecNormalize

    assert inspect.signature(VecNormalize).parameters["clip_reward"].default == 10.0
    args = ["--algo", "ppo", "--no-residual", "--total-timesteps", "32", "--n-envs", "1", "--eval-freq", "0",
            "--checkpoint-freq", "0", "--seed", "5", "--hp", "n_steps=32", "batch_size=32", "n_epochs=1",
            'normalize={"clip_reward": 1000.0}']
    out, _ = _train(tmp_path, *args, name="clip")
    with open(out / "vecnormalize.pkl", "rb") as f:
        stats = pickle.load(f)
    assert stats.clip_reward == 1000.0 and stats.norm_reward


@pytest.mark.parametrize("policy", ["MlpPolicy", "EnsembleMlpPolicy"])
def test_value_warmup_updates_only_the_critic_then_both(policy):
    """``value_warmup_steps``: the updates of the first steps leave every actor parameter (layers, head,
    log_std) bit for bit as it was while the critic's change; after the warm-up the actor learns too."""
    import gymnasium as gym
    import torch
    from stable_baselines3 import PPO

    from agents.algos import actor_parameters, value_warmup_callback
    from agents.policies import EnsembleMlpPolicy

    env = gym.make("Pendulum-v1")
    cls = EnsembleMlpPolicy if policy == "EnsembleMlpPolicy" else "MlpPolicy"
    kw = {"ensemble_size": 2} if policy == "EnsembleMlpPolicy" else {}
    model = PPO(cls, env, n_steps=64, batch_size=32, n_epochs=2, seed=0, policy_kwargs={"net_arch": [8], **kw})

    def snapshot():
        actor = [p.detach().clone() for p in actor_parameters(model.policy)]
        ids = {id(p) for p in actor_parameters(model.policy)}
        critic = [p.detach().clone() for p in model.policy.parameters() if id(p) not in ids]
        return actor, critic

    a0, c0 = snapshot()
    assert len(a0) >= 3 and c0
    model.learn(128, callback=value_warmup_callback(128))  # two updates, both inside the warm-up
    a1, c1 = snapshot()
    assert all(torch.equal(x, y) for x, y in zip(a0, a1))
    assert not all(torch.equal(x, y) for x, y in zip(c0, c1))
    model.learn(128, callback=value_warmup_callback(64), reset_num_timesteps=False)  # one update each way
    a2, _ = snapshot()
    assert not all(torch.equal(x, y) for x, y in zip(a1, a2))
    assert all(p.requires_grad for p in model.policy.parameters())


def test_value_warmup_steps_is_checked():
    from agents.training import TrainConfig, resolve

    with pytest.raises(SystemExit, match="value_warmup_steps must be an integer >= 0, got -1"):
        resolve(TrainConfig(algo="ppo", hp=["value_warmup_steps=-1"]))
    with pytest.raises(SystemExit, match="value_warmup_steps freezes an actor-critic's actor: --algo ppo or a2c"):
        resolve(TrainConfig(algo="sac", hp=["value_warmup_steps=100"]))
    assert resolve(TrainConfig(algo="ppo", hp=["value_warmup_steps=100"]))["value_warmup_steps"] == 100


def test_the_final_comparison_ranks_by_the_tasks_primary_metric():
    """train.py's final comparison reports the task's primary metric (the benchmark's), not J_theta+J_phi
    alone: the drag impulse on the electrodynamic task, J_theta+J_phi without a task."""
    assert _primary_metric({"task": "electrodynamic"}) == "drag_impulse_Ns"
    assert _primary_metric({"env_kwargs": {"task": "retrieval"}}) == "time_to_target_rad"
    assert _primary_metric({"env_kwargs": {}}) == "J_phi_theta"
    keys = ("J_theta", "J_phi", "J_phi_theta", "J_I", "J_I_total", "max_deflection_m", "offset_rms_m", "offset_max_m",
            "offset_saturated_frac", "return", "steps")
    episodes = [{**dict.fromkeys(keys, 1.0), "drag_impulse_Ns": d, "failed": False, "success": True, "seed": s,
                 "termination_reason": None} for s, d in ((1, 100.0), (2, 300.0))]
    s = _summary(episodes, "drag_impulse_Ns")
    assert s["drag_impulse_Ns"] == 200.0 and s["primary_metric"] == "drag_impulse_Ns" and s["episodes"] == 2
