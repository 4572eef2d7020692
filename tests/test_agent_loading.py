"""load_agent on damaged copies of the shipped agent: one AgentLoadError naming the file and the problem."""
from __future__ import annotations

import os
import pickle
import shutil
import warnings
import zipfile

import numpy as np
import pytest

from agents.io import CONFIG_FILE, MODEL_FILE, VECNORM_FILE, AgentLoadError, UntrustedPickleWarning, load_agent

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHIPPED = os.path.join(ROOT, "data", "agents", "ppo_residual_offset")


@pytest.fixture
def run(tmp_path):
    """A fresh copy of the shipped agent's run directory."""
    d = tmp_path / "agent"
    shutil.copytree(SHIPPED, d)
    return d


def _load(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return load_agent(str(path))


def _raises(path, file_name, *words):
    """Assert that loading ``path`` raises AgentLoadError naming ``file_name`` and one of ``words``."""
    with pytest.raises(AgentLoadError) as info:
        _load(path)
    msg = str(info.value)
    assert file_name in msg and file_name in info.value.path, msg
    assert any(w in msg.lower() for w in words), msg
    return info.value


def test_valid_copy_loads(run):
    from stable_baselines3 import PPO

    with pytest.warns(UntrustedPickleWarning):
        agent = load_agent(str(run))
    assert isinstance(agent.model, PPO) and agent.config["algo"] == "ppo" and agent.residual
    assert agent.vecnormalize_path == str(run / VECNORM_FILE)


def test_truncated_zip(run):
    p = run / MODEL_FILE
    b = p.read_bytes()
    p.write_bytes(b[: len(b) // 2])
    _raises(run, MODEL_FILE, "truncated")


def test_truncated_zip_without_config(run):
    p = run / MODEL_FILE
    b = p.read_bytes()
    p.write_bytes(b[: len(b) // 2])
    (run / CONFIG_FILE).unlink()
    _raises(run, MODEL_FILE, "truncated")


def test_not_a_zip(run):
    (run / MODEL_FILE).write_bytes(b"this is not a zip archive at all")
    _raises(run, MODEL_FILE, "corrupted")


def _rewrite_zip(path, replace):
    """Rewrite the zip at ``path`` with members replaced by ``replace`` (name -> bytes)."""
    with zipfile.ZipFile(path) as z:
        members = {i.filename: z.read(i.filename) for i in z.infolist()}
    members.update(replace)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for n, b in members.items():
            z.writestr(n, b)


def test_corrupted_data_json(run):
    p = run / MODEL_FILE
    with zipfile.ZipFile(p) as z:
        data = z.read("data")
    _rewrite_zip(p, {"data": data[: len(data) // 2] + b"\x00garbage"})
    e = _raises(run, MODEL_FILE, "json")
    assert "corrupted" in str(e) and "'data'" in str(e)
    assert e.__cause__ is not None


def test_corrupted_weights(run):
    _rewrite_zip(run / MODEL_FILE, {"policy.pth": b"not a torch file"})
    e = _raises(run, MODEL_FILE, "cannot load")
    assert "PPO" in str(e) and e.__cause__ is not None


def test_unrecognised_policy_without_algo_reports_every_failure(run):
    import json

    from agents.algos import ALGOS

    p = run / MODEL_FILE
    with zipfile.ZipFile(p) as z:
        data = json.loads(z.read("data"))
    data["policy_class"] = {":type:": "<class 'abc.ABCMeta'>"}  # no class recorded
    _rewrite_zip(p, {"data": json.dumps(data).encode()})
    (run / CONFIG_FILE).unlink()
    e = _raises(run, MODEL_FILE, "cannot tell the algorithm")
    assert all(n.upper() + ":" in str(e) for n in ALGOS), str(e)


def test_missing_config_loads_with_warning(run):
    from stable_baselines3 import PPO

    (run / CONFIG_FILE).unlink()
    with warnings.catch_warnings(record=True) as rec:
        warnings.simplefilter("always")
        agent = load_agent(str(run))
    assert any(issubclass(w.category, UntrustedPickleWarning) for w in rec)
    assert any(CONFIG_FILE in str(w.message) and "unknown" in str(w.message) for w in rec)
    assert isinstance(agent.model, PPO) and agent.config["algo"] == "ppo"
    assert agent.env_id == "TetherLibration-v0" and agent.residual is None and agent.vecnormalize_path
    obs = np.zeros(agent.model.observation_space.shape, dtype=np.float32)
    assert agent.predict(obs)[0].shape == agent.model.action_space.shape


def test_config_without_algo_detects_it(run):
    from stable_baselines3 import PPO

    text = (run / CONFIG_FILE).read_text().replace("algo: ppo\n", "", 1)
    (run / CONFIG_FILE).write_text(text)
    agent = _load(run)
    assert isinstance(agent.model, PPO) and agent.config["algo"] == "ppo" and agent.residual


def test_config_algo_disagrees_with_model(run):
    text = (run / CONFIG_FILE).read_text().replace("algo: ppo\n", "algo: sac\n", 1)
    (run / CONFIG_FILE).write_text(text)
    e = _raises(run, MODEL_FILE, "mismatched")
    assert "'sac'" in str(e) and "ppo" in str(e)


def test_config_unknown_algo(run):
    text = (run / CONFIG_FILE).read_text().replace("algo: ppo\n", "algo: nosuchalgo\n", 1)
    (run / CONFIG_FILE).write_text(text)
    _raises(run, CONFIG_FILE, "unknown algo")


def test_config_invalid_yaml(run):
    (run / CONFIG_FILE).write_text("algo: ppo\nenv_kwargs: {control_dt: [1, 2\n  : :\n")
    e = _raises(run, CONFIG_FILE, "not valid yaml")
    assert e.__cause__ is not None


def test_config_not_a_mapping(run):
    (run / CONFIG_FILE).write_text("- ppo\n- TetherLibration-v0\n")
    _raises(run, CONFIG_FILE, "mapping")


def test_garbage_vecnormalize(run):
    (run / VECNORM_FILE).write_bytes(np.random.default_rng(0).bytes(256))
    e = _raises(run, VECNORM_FILE, "corrupted", "unpickled")
    assert e.__cause__ is not None


def test_vecnormalize_wrong_type(run):
    (run / VECNORM_FILE).write_bytes(pickle.dumps({"obs_rms": None}))
    e = _raises(run, VECNORM_FILE, "not vecnormalize")
    assert "dict" in str(e)


def test_vecnormalize_for_other_observations(run):
    import gymnasium as gym
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    venv = VecNormalize(DummyVecEnv([lambda: gym.make("Pendulum-v1")]))
    venv.save(str(run / VECNORM_FILE))
    venv.close()
    e = _raises(run, VECNORM_FILE, "mismatched")
    assert "(3,)" in str(e) and "(22,)" in str(e)


def test_nonexistent_path(tmp_path):
    missing = tmp_path / "no_such_agent"
    with pytest.raises(FileNotFoundError) as info:
        _load(missing)
    assert str(missing) in str(info.value)


def test_run_dir_without_model(run):
    (run / MODEL_FILE).unlink()
    with pytest.raises(FileNotFoundError) as info:
        _load(run)
    assert MODEL_FILE in str(info.value) and str(run) in str(info.value)


def test_starts_from_says_what_an_agent_started_from():
    """``scratch``: neither a clone nor a residual; ``residual:<law>``; ``clone:<teacher>`` (a clone fitted
    as a residual is a clone first); a recorded value wins; every shipped agent records its own."""
    from agents.io import read_config, shipped_agents, starts_from

    assert starts_from({}) == "scratch"
    assert starts_from({"residual": True}) == "residual:reference"
    assert starts_from({"residual": True, "residual_kwargs": {"base": "swing_retrieval"}}) == "residual:swing_retrieval"
    assert starts_from({"residual": True, "imitation": {"episodes": 3}}) == "clone:bound"
    assert starts_from({"imitation": {"teacher": "receding_horizon", "labels": "plans"}}) == "clone:receding_horizon"
    assert starts_from({"residual": True, "starts_from": "scratch"}) == "scratch"
    for path in shipped_agents():
        cfg = read_config(path)
        assert cfg.get("starts_from") == starts_from({k: v for k, v in cfg.items() if k != "starts_from"}), path


def test_config_env_kwargs_typo_fails_at_load(run):
    """A misspelt env kwarg fails at load, naming the file and the kwarg (not at the first make_env)."""
    text = (run / CONFIG_FILE).read_text()
    assert "  control_dt:" in text
    (run / CONFIG_FILE).write_text(text.replace("  control_dt:", "  contrl_dt:", 1))
    e = _raises(run, CONFIG_FILE, "invalid env_kwargs")
    assert "'contrl_dt'" in str(e)


def test_config_env_kwargs_bad_value_fails_at_load(run):
    text = (run / CONFIG_FILE).read_text()
    (run / CONFIG_FILE).write_text(text.replace("  control_dt: 2.0\n", "  control_dt: -3.0\n", 1))
    e = _raises(run, CONFIG_FILE, "invalid env_kwargs")
    assert "control_dt must be in [0.05, 600] s" in str(e)


@pytest.mark.parametrize("text", ["", "\n# nothing\n"], ids=["empty", "comment-only"])
def test_empty_config_is_refused(run, text):
    (run / CONFIG_FILE).write_text(text)
    _raises(run, CONFIG_FILE, "empty")


def test_a_checkpoint_loads_with_its_own_statistics_and_its_run_s_configuration(run):
    """A model zip a run's ``CheckpointCallback`` saved (``checkpoints/rl_model_<N>_steps.zip``) loads with the
    run's ``config.yaml`` and the statistics saved beside it, not the run's final ones, and is named for its
    steps; without its own statistics it is an error naming the missing file; ``best_model.zip`` takes
    ``best_vecnormalize.pkl``."""
    from agents.evaluate import task_agents, trained_task
    from agents.io import checkpoint_steps

    ckpt = run / "checkpoints"
    ckpt.mkdir()
    shutil.copyfile(run / MODEL_FILE, ckpt / "rl_model_1200_steps.zip")
    shutil.copyfile(run / VECNORM_FILE, ckpt / "rl_model_vecnormalize_1200_steps.pkl")
    agent = _load(ckpt / "rl_model_1200_steps.zip")
    assert agent.run_dir == str(run) and agent.config["algo"] == "ppo" and agent.residual
    assert agent.vecnormalize_path == str(ckpt / "rl_model_vecnormalize_1200_steps.pkl")
    final = _load(run)
    assert agent.normalization is not None and final.vecnormalize_path == str(run / VECNORM_FILE)
    assert agent.name == final.name + "_1200steps" and checkpoint_steps(str(ckpt / "rl_model_1200_steps.zip")) == 1200
    [(name, _, _, _)] = task_agents(trained_task(final.config), [str(ckpt / "rl_model_1200_steps.zip")])
    assert name == agent.name  # the harness's rows carry the same name
    os.remove(ckpt / "rl_model_vecnormalize_1200_steps.pkl")
    _raises(ckpt / "rl_model_1200_steps.zip", "rl_model_vecnormalize_1200_steps.pkl", "missing")
    shutil.copyfile(run / MODEL_FILE, run / "best_model.zip")
    shutil.copyfile(run / VECNORM_FILE, run / "best_vecnormalize.pkl")
    assert _load(run / "best_model.zip").vecnormalize_path == str(run / "best_vecnormalize.pkl")
