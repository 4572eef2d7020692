"""The ensemble actor (agents.policies.EnsembleMlpPolicy): its action is the mean of independent
members, recomputed here in plain NumPy from the saved weights; each member is fitted on its own
error; it saves, loads and scores like an MlpPolicy."""
import warnings

import gymnasium as gym
import numpy as np
import pytest

from agents.imitation import Demonstrations, ImitationConfig, clone_policy
from agents.policies import EnsembleMlpPolicy


class _Box(gym.Env):
    """A stand-in env with the spaces a policy needs."""

    def __init__(self, n_obs=4, n_act=2):
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, (n_obs,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (n_act,), np.float32)

    def reset(self, seed=None, options=None):
        return np.zeros(self.observation_space.shape, np.float32), {}

    def step(self, action):
        return np.zeros(self.observation_space.shape, np.float32), 0.0, False, False, {}


def _model(size=3, seed=0):
    from stable_baselines3 import PPO

    return PPO(EnsembleMlpPolicy, _Box(), seed=seed, n_steps=64, batch_size=64,
               policy_kwargs={"net_arch": [16, 8], "ensemble_size": size})


def _numpy_members(policy, x):
    """Each member's action mean from the state dict, in NumPy: tanh MLP, then its own linear head."""
    sd = {k: v.detach().numpy().astype(np.float64) for k, v in policy.state_dict().items()}
    out = []
    for k in range(policy.ensemble_size):
        h = x.astype(np.float64)
        for layer in (0, 2):
            p = f"mlp_extractor.policy_net.members.{k}.{layer}"
            h = np.tanh(h @ sd[p + ".weight"].T + sd[p + ".bias"])
        out.append(h @ sd[f"action_net.heads.{k}.weight"].T + sd[f"action_net.heads.{k}.bias"])
    return np.stack(out, axis=1)


def test_the_ensembles_action_is_the_mean_of_its_members():
    """The deterministic action (before the clip) is the mean of the members' actions, computed in
    NumPy from the weights; the members differ (independent initialisations); a member's action
    does not depend on another member's weights."""
    import torch

    model = _model(3)
    x = np.random.default_rng(0).normal(size=(50, 4)).astype(np.float32)
    for p in model.policy.action_net.parameters():  # away from the tiny initial head
        torch.nn.init.normal_(p, std=0.5)
    members = _numpy_members(model.policy, x)
    with torch.no_grad():
        torch_members = model.policy.member_actions(torch.as_tensor(x)).numpy()
    assert np.allclose(torch_members, members, atol=1e-5)
    with torch.no_grad():  # each member on its own minibatch: here the same one for all
        each = model.policy.each_member_actions(torch.as_tensor(np.stack([x] * 3))).numpy()
    assert np.allclose(each, members, atol=1e-5)
    assert np.abs(members[:, 0] - members[:, 1]).max() > 1e-2
    actions, _ = model.predict(x, deterministic=True)
    assert np.allclose(actions, np.clip(members.mean(axis=1), -1, 1), atol=1e-5)
    with torch.no_grad():
        for p in model.policy.mlp_extractor.policy_net.members[1].parameters():
            p.add_(1.0)
        after = model.policy.member_actions(torch.as_tensor(x)).numpy()
    assert np.array_equal(after[:, 0], torch_members[:, 0]) and np.array_equal(after[:, 2], torch_members[:, 2])
    assert not np.allclose(after[:, 1], torch_members[:, 1])


def test_each_member_is_fitted_on_its_own_error():
    """On demonstrations of a known smooth target, every member alone reproduces it on held-out
    episodes (a fit of the members' mean would constrain only their average)."""
    import torch

    rng = np.random.default_rng(1)
    n_ep, per = 20, 100
    x = rng.normal(size=(n_ep * per, 4)).astype(np.float32)
    target = np.stack([0.8 * np.tanh(x[:, 0] - 0.5 * x[:, 1]), 0.5 * np.sin(x[:, 2])], axis=1)
    demos = Demonstrations(x, np.zeros_like(target), target, np.repeat(np.arange(n_ep), per), list(range(n_ep)))
    model = _model(3, seed=2)
    rows = clone_policy(model, demos, 1.0, ImitationConfig(epochs=40, eval_every=0, batch_size=64,
                                                           action_penalty=0.0), progress=False)
    assert rows[-1]["val_loss"] < 0.05 * rows[-1]["reference_val_loss"]
    val = demos.episode < 4
    with torch.no_grad():
        members = model.policy.member_actions(torch.as_tensor(x[val])).numpy()
    rms = np.sqrt(np.mean((members - target[val][:, None, :]) ** 2, axis=(0, 2)))
    assert rms.shape == (3,) and rms.max() < 0.1, rms


def test_an_ensemble_agent_saves_loads_and_acts_the_same(tmp_path):
    from agents.io import load_agent

    model = _model(2)
    model.save(tmp_path / "model.zip")
    (tmp_path / "config.yaml").write_text("algo: ppo\nenv_id: TetherLibration-v0\n")
    x = np.random.default_rng(3).normal(size=(20, 4)).astype(np.float32)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        loaded = load_agent(str(tmp_path))
    assert type(loaded.model.policy) is EnsembleMlpPolicy and loaded.model.policy.ensemble_size == 2
    assert np.array_equal(loaded.predict(x)[0], model.predict(x, deterministic=True)[0])


@pytest.mark.parametrize("size", [0, 1.5, True])
def test_a_bad_ensemble_size_names_the_parameter(size):
    with pytest.raises(ValueError, match="policy_kwargs.ensemble_size must be an integer >= 1"):
        _model(size)
