"""The hyperparameter files (``agents/hyperparams/<algo>.yml``, rl-zoo3 format) and their loading
(``agents.algos.load_hyperparams``): the formats, ``inherit``, every shipped entry resolving, and the
files' comments pointing to the record of what was tried (``docs/learning/record.md``)."""
from __future__ import annotations

import os
import re

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

def test_hyperparams_format(tmp_path):
    from agents.algos import load_hyperparams

    hp = load_hyperparams("ppo", "TetherLibration-v0")
    assert hp["policy"] == "MlpPolicy" and "env_kwargs" in hp
    flat = tmp_path / "ppo.yml"
    flat.write_text("default: {n_steps: 64, gamma: 0.9}\nCartPole-v1: {gamma: 0.98}\n")
    assert load_hyperparams("ppo", "CartPole-v1", str(flat)) == {"n_steps": 64, "gamma": 0.98}
    assert load_hyperparams("ppo", "Other-v0", str(flat)) == {"n_steps": 64, "gamma": 0.9}
    tasks = tmp_path / "tasks.yml"
    tasks.write_text("ppo:\n  default: {n_steps: 64, gamma: 0.9}\n  E-v0/t: {gamma: 0.98, vec: batched}\n"
                     "  E-v0/t/v: {vec: dummy, n_envs: 1}\n")
    assert load_hyperparams("ppo", "E-v0", str(tasks), task="t", variant="v") == {
        "n_steps": 64, "gamma": 0.98, "vec": "dummy", "n_envs": 1}  # the variant over the task's entry
    with pytest.raises(ValueError, match="variant 'w': no entry 'E-v0/t/w' .* the task's variants are 'v'"):
        load_hyperparams("ppo", "E-v0", str(tasks), task="t", variant="w")
    with pytest.raises(ValueError, match="a hyperparameter variant needs a task"):
        load_hyperparams("ppo", "E-v0", str(tasks), variant="v")


def test_hyperparams_inherit_another_algorithms_entry(tmp_path):
    """``inherit: <algo>/<entry>`` starts an entry from another algorithm's (in the same directory, or
    the same file's other section), the entry's own keys over it; TQC's shipped entries are SAC's so."""
    from agents.algos import load_hyperparams

    (tmp_path / "sac.yml").write_text("default: {gamma: 0.99, tau: 0.005, policy_kwargs: {net_arch: [256]}}\n"
                                      "E-v0/t: {n_timesteps: 40}\n")
    (tmp_path / "tqc.yml").write_text("default: {inherit: sac/default, policy_kwargs: {n_critics: 2}}\n"
                                      "E-v0/t: {inherit: sac/E-v0/t}\nE-v0/u: {inherit: sac/nothing}\n"
                                      "E-v0/w: {inherit: nosuch/default}\n")
    assert load_hyperparams("tqc", "E-v0", str(tmp_path), task="t") == {
        "gamma": 0.99, "tau": 0.005, "policy_kwargs": {"n_critics": 2}, "n_timesteps": 40}  # a shallow merge
    with pytest.raises(ValueError, match="inherit 'sac/nothing': no entry 'nothing'"):
        load_hyperparams("tqc", "E-v0", str(tmp_path), task="u")
    with pytest.raises(ValueError, match="inherit must be '<algo>/<entry>'"):
        load_hyperparams("tqc", "E-v0", str(tmp_path), task="w")
    sac, tqc = load_hyperparams("sac", "TetherLibration-v0"), load_hyperparams("tqc", "TetherLibration-v0")
    assert tqc == {**{k: v for k, v in sac.items() if k not in ("env_kwargs", "residual", "residual_scale",
                                                                   "residual_channels", "gamma")},
                   "gamma": 0.99, "top_quantiles_to_drop_per_net": 2,
                   "policy_kwargs": {"net_arch": [256, 256], "n_quantiles": 25, "n_critics": 2}}

def test_every_shipped_hyperparameter_entry_resolves_and_builds_its_env():
    """Each task entry and variant of ``agents/hyperparams/`` resolves through ``train.py`` (its
    keys known, its options checked) and its env kwargs build the environment: a typo or a value
    out of range in a variant is caught here, not after a teacher's hour of demonstrations."""
    import gymnasium as gym
    import yaml

    from tether_env.tasks import benchmark_tasks
    from agents.training import TrainConfig, resolve

    from agents.algos import HYPERPARAMS_PATH

    entries = {}
    for name in sorted(os.listdir(HYPERPARAMS_PATH)):
        with open(os.path.join(HYPERPARAMS_PATH, name)) as f:
            entries[os.path.splitext(name)[0]] = yaml.safe_load(f)
    assert sorted(entries) == ["a2c", "ppo", "recurrent_ppo", "sac", "td3", "tqc"]
    seen = 0
    for algo, section in entries.items():
        for key in section:
            parts = key.split("/")
            if len(parts) < 2 or parts[0] != "TetherLibration-v0" or parts[1] not in benchmark_tasks():
                continue  # the default entries and the anchors that tasks share
            r = resolve(TrainConfig(algo=algo, task=parts[1], variant=parts[2] if len(parts) > 2 else None))
            gym.make("TetherLibration-v0", **r["env_kwargs"]).close()
            seen += 1
    assert seen >= 8
    r = resolve(TrainConfig(algo="ppo", task="retrieval", variant="plans_ratio"))
    assert r["env_kwargs"]["tension_ratio"] == 4.0 and r["env_kwargs"]["control_dt"] == 120.0


def test_shipped_demonstrations_are_found_in_the_data_directory(tmp_path, monkeypatch):
    """An entry's relative ``imitation.demonstrations`` (``data/demonstrations/NAME.npz``) is the shipped file
    in ``tether_env.paths.DEMONSTRATIONS_DIR`` from any working directory (looked up in ``PROJECT_DIR``)."""
    from agents.imitation import demonstrations_path
    from agents.training import TrainConfig, resolve
    from tether_env.paths import DEMONSTRATIONS_DIR

    monkeypatch.chdir(tmp_path)
    for variant in ("plans_ratio_fit", "plans_ratio_ensemble", "plans_ratio_finetune"):
        path = resolve(TrainConfig(algo="ppo", task="retrieval", variant=variant))["imitation"]["demonstrations"]
        assert not os.path.isabs(path) and not os.path.exists(path)
        assert demonstrations_path(path) == os.path.join(DEMONSTRATIONS_DIR, "retrieval_plans_ratio.npz")
        assert os.path.isfile(demonstrations_path(path))


def test_the_files_comments_point_to_the_record():
    """The measurements live in ``docs/learning/record.md``: each comment line of the files is a
    one-line pointer there (or a short note on a value), no entry has more than one comment line
    above it, and the record has a section for every task."""
    from agents.algos import HYPERPARAMS_PATH

    for name in os.listdir(HYPERPARAMS_PATH):
        lines = open(os.path.join(HYPERPARAMS_PATH, name)).read().splitlines()
        start = next(k for k, line in enumerate(lines) if not line.startswith("#"))  # after the file's header
        assert "docs/learning/record.md" in " ".join(lines[:start]), name
        for k, line in enumerate(lines[start:], start=start):
            if line.startswith("#"):
                assert line.endswith("docs/learning/record.md"), (name, line)
                assert re.match(r"^[\w/.-]+:", lines[k + 1]), (name, "a pointer not followed by its entry", line)
    record = open(os.path.join(ROOT, "docs", "learning", "record.md")).read()
    for heading in ("## Stationkeeping", "## Robust stationkeeping", "## Electrodynamic", "## Retrieval",
                    "## Deployment", "## The default agent"):
        assert heading in record


def test_log_std_init_channels_sets_the_exploration_per_channel():
    import gymnasium as gym
    import pytest
    import torch as th

    from agents.algos import make_model

    env = gym.make("TetherLibration-v0", task="deployment", actuators=["current", "tension"])
    hp = {"policy": "MlpPolicy", "n_steps": 64, "batch_size": 64, "log_std_init_channels": [-1.5, -3.0],
          "policy_kwargs": {"log_std_init": -1.0}}
    model = make_model("ppo", env, hp, seed=0)
    assert th.allclose(model.policy.log_std, th.tensor([-1.5, -3.0]))
    # train.py's --hp reaches make_model
    from agents.training.config import TrainConfig, resolve

    r = resolve(TrainConfig(algo="ppo", task="deployment", variant="scratch", hp=["log_std_init_channels=[-1.5,-3]"]))
    assert r["hyperparams"]["log_std_init_channels"] == [-1.5, -3]
    with pytest.raises(ValueError, match="log_std_init_channels must be 2 numbers"):
        make_model("ppo", env, {**hp, "log_std_init_channels": [-1.0]}, seed=0)
    with pytest.raises(ValueError, match="state-independent log_std"):
        make_model("sac", env, {"policy": "MlpPolicy", "log_std_init_channels": [-1.0, -1.0]}, seed=0)


def test_repeated_hp_flags_add_up():
    """``--hp a=1 --hp b=2`` keeps both (the last flag used to replace the first without a word)."""
    from agents.cli import parser_from_dataclass
    from agents.training.config import TrainConfig

    args = parser_from_dataclass(TrainConfig).parse_args(["--hp", "learning_rate=lin_3e-4", "--hp", "target_kl=0.02",
                                                          "n_epochs=5"])
    assert args.hp == ["learning_rate=lin_3e-4", "target_kl=0.02", "n_epochs=5"]
    assert parser_from_dataclass(TrainConfig).parse_args([]).hp == []
