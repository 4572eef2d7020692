"""The fit of a clone (step 3 of :mod:`agents.imitation`): :func:`clone_policy` fits an SB3 actor so
that the composed action reproduces the demonstrated one, in the loss's units
(:func:`equilibrium_units`, :func:`loss_units`); the observation statistics the fit normalizes
by, and their freezing for the reinforcement learning that follows (:func:`frozen_running_mean_std`).
"""
from __future__ import annotations

import time

import gymnasium as gym
import numpy as np
import torch
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.running_mean_std import RunningMeanStd
from tqdm.auto import tqdm

from tether_env.env.spaces import OBS_NAMES

from agents.algos import canonical_env_id
from agents.residual import _channels

from .config import ImitationConfig
from .demonstrations import Demonstrations


def equilibrium_units(config, observations, channels, length_column: int = 0) -> np.ndarray:
    """The slopes ``(N, k)`` that put each corrected channel's action in the loss's units
    (``ImitationConfig.tension_units = "equilibrium"``): 1 for every channel but the tension, whose
    positive half ``T = T_eq + a (T_top - T_eq)`` (``tether_env.core.envstep.tension_from_action``)
    has ``T / T_eq - 1 = a (T_top / T_eq - 1)``, the negative half ``T / T_eq - 1 = a``. With the
    ratio map (``tension_ratio = R``: ``a = log_R(T / T_eq)``) the action is already relative: slope 1.

    Args:
        config: the environment's ``EnvConfig`` (its codec and action names).
        observations: ``(N, d)`` what the agent observes (entry 0 the deployed length over ``L_f``).
        channels: indices of the corrected channels among the action names.
        length_column: the column of ``observations`` holding the length over ``L_f`` at which the
            tension is encoded.
    """
    codec = config.codec
    names = [config.action_names[i] for i in channels]
    out = np.ones((len(observations), len(names)))
    if "tension" in names and not codec.tension_ratio:
        lengths = np.asarray(observations, dtype=np.float64)[:, length_column] * codec.tether.full_length
        teq = np.array([codec.equilibrium_tension(max(float(x), 1e-9)) for x in lengths])
        out[:, names.index("tension")] = np.maximum(codec.tension_max, teq) / teq - 1.0
    return out


def loss_units(cfg: ImitationConfig, env_id: str, env_kwargs: dict, residual_kwargs: dict | None, observations,
               entries=None):
    """:func:`equilibrium_units` of the agent's environment ``gym.make(env_id, **env_kwargs)`` on its corrected
    channels when ``cfg.tension_units`` asks for them, else ``None`` (the loss in action units).
    ``entries``: the observation entries the agent sees (``None``: all), among them the deployed ``length``
    or, for plan demonstrations (whose rigid nodes encode the tension at the range), the ``range``."""
    if cfg.tension_units == "action":
        return None
    column = length_column(cfg, entries, "imitation.tension_units 'equilibrium'")
    config, channels = agent_channels(env_id, env_kwargs, residual_kwargs)
    return equilibrium_units(config, observations, channels, column)


def length_column(cfg: ImitationConfig, entries, needed_by: str) -> int:
    """The column of the agent's observation (its ``entries``, ``None``: all) holding the length the
    tension is encoded at: the deployed ``length``, or for plan demonstrations (whose rigid nodes
    encode the tension at the range) the ``range``; ``needed_by`` names the option in the error."""
    if entries is None:
        return 0
    seen = [n for n in OBS_NAMES if n in entries]  # the observation's order
    length = "length" if "length" in seen else "range" if cfg.labels == "plans" and "range" in seen else None
    if length is None:
        raise ValueError(f"{needed_by} needs the length observed: add 'length' (or, with labels 'plans', 'range') "
                         "to observation_entries")
    return seen.index(length)


def agent_channels(env_id: str, env_kwargs: dict, residual_kwargs: dict | None):
    """The ``EnvConfig`` of ``gym.make(env_id, **env_kwargs)`` and the indices of the corrected channels."""
    env = gym.make(canonical_env_id(env_id), **env_kwargs)
    try:
        config = env.unwrapped.config
        return config, _channels(list(config.action_names), (residual_kwargs or {}).get("channels"))
    finally:
        env.close()


def _in_units(a, slopes):
    """``a`` with its positive part scaled by ``slopes`` (torch), see :func:`equilibrium_units`."""
    return a if slopes is None else torch.where(a > 0, a * slopes, a)


def composed_action(reference, agent_mean, scale: float):
    """``clip(reference + scale * clip(agent_mean, -1, 1), -1, 1)`` in torch (what the residual
    wrapper applies to the deterministic action of an SB3 policy, whose predict clips to ``[-1, 1]``)."""
    return torch.clamp(reference + scale * torch.clamp(agent_mean, -1.0, 1.0), -1.0, 1.0)


def _member_means(policy, obs):
    """``(batch, members, action)``: the deterministic action (before the action-space clip) of each
    member of an :class:`agents.policies.EnsembleMlpPolicy`'s actor, or of an SB3
    ``ActorCriticPolicy``'s one actor (one member)."""
    if hasattr(policy, "member_actions"):
        return policy.member_actions(obs)
    features = policy.extract_features(obs, policy.pi_features_extractor)
    return policy.action_net(policy.mlp_extractor.forward_actor(features))[:, None, :]


def frozen_running_mean_std(stats):
    """A copy of ``stats`` (a Stable-Baselines3 ``RunningMeanStd``) whose ``update`` does nothing: as a
    ``VecNormalize``'s ``obs_rms`` it normalizes the observations by fixed statistics while the reward
    statistics still update (``VecNormalize.training`` switches both). Pickled and deep-copied as a plain
    ``RunningMeanStd`` with the same mean, variance and count, so saved statistics load anywhere and
    evaluation copies are ordinary."""
    def copy_into(cls, src):
        out = cls(shape=np.shape(src.mean))
        out.mean, out.var, out.count = np.copy(src.mean), np.copy(src.var), float(src.count)
        return out

    class FrozenRunningMeanStd(RunningMeanStd):
        def update(self, arr) -> None:  # the statistics stay what the actor was fitted on
            return None

        def __reduce__(self):
            return copy_into(RunningMeanStd, self).__reduce__()

    return copy_into(FrozenRunningMeanStd, stats)


def freeze_observation_statistics(venv) -> None:
    """Fix a ``VecNormalize``'s observation statistics at their present values (``obs_rms`` replaced by
    :func:`frozen_running_mean_std`; modified in place)."""
    venv.obs_rms = frozen_running_mean_std(venv.obs_rms)


def set_observation_statistics(venv, observations) -> None:
    """Make a ``VecNormalize``'s observation statistics those of ``observations`` (modified in place)."""
    x = np.asarray(observations, dtype=np.float64)
    venv.obs_rms.mean = x.mean(axis=0)
    venv.obs_rms.var = x.var(axis=0)
    venv.obs_rms.count = float(x.shape[0])


def clone_policy(model, demos: Demonstrations, scale: float, cfg: ImitationConfig, normalize=None, seed: int = 0,
                 evaluate=None, progress: bool = True, units=None) -> list[dict]:
    """Fit ``model.policy``'s actor (an SB3 ``ActorCriticPolicy``) to the demonstrations (in place).

    Loss: ``mean((composed_action(reference, mean, scale) - optimal)^2) + action_penalty *
    mean(mean^2)`` over the decisions of the training episodes (the first ``validation_fraction``
    of the episodes are held out of it and scored as ``val_loss``). ``normalize``: the agent's
    ``VecNormalize`` (or ``None``), whose observation statistics are set to the demonstrations'
    first. ``evaluate(epoch) -> dict``: called every ``cfg.eval_every`` epochs and after the last;
    its values join that epoch's row. Returns the rows ``{epoch, train_loss, val_loss,
    reference_loss, ...}`` (``reference_loss``: the loss of the zero residual, i.e. of the
    reference's own action). ``units``: ``(N, k)`` slopes of the channels' positive halves in the
    loss (:func:`equilibrium_units`; ``None``: the actions themselves). An
    :class:`agents.policies.EnsembleMlpPolicy`'s members are fitted side by side, each on its own
    minibatches (the shuffles of independent fits), the loss the sum of theirs (each member's
    action in place of ``mean``); the rows' losses are the members' mean.
    """
    policy = model.policy
    if not isinstance(policy, ActorCriticPolicy):
        raise ValueError(f"behaviour cloning needs an actor-critic policy (PPO, A2C), got {type(policy).__name__}")
    data = _FitData(policy, demos, cfg, normalize, units)
    opt = torch.optim.Adam(_actor_parameters(policy), lr=cfg.learning_rate, weight_decay=cfg.weight_decay)
    rng = np.random.default_rng(seed)
    rows = []
    with torch.no_grad():
        members = int(_member_means(policy, data.x[:1]).shape[1])
        ref_loss = data.reference_losses()
    t0 = time.time()
    policy.set_training_mode(True)
    bar = tqdm(range(cfg.epochs), desc="behaviour cloning", unit="epoch", disable=not progress)
    for epoch in bar:
        fit_sum, batches = _fit_epoch(data, policy, opt, rng, members, scale, cfg)
        last = epoch == cfg.epochs - 1
        if last or (cfg.eval_every and (epoch + 1) % cfg.eval_every == 0) or epoch == 0:
            policy.set_training_mode(False)
            with torch.no_grad():
                row = {"epoch": epoch + 1, "train_loss": float(data.loss_of(data.train_idx, scale)[0]) / members,
                       "val_loss": float(data.loss_of(data.val_idx, scale)[0]) / members if len(data.val_idx)
                       else float("nan"),
                       "reference_train_loss": ref_loss["train"], "reference_val_loss": ref_loss["val"],
                       "wall_s": time.time() - t0}
            if evaluate is not None and (last or (cfg.eval_every and (epoch + 1) % cfg.eval_every == 0)):
                row.update(evaluate(epoch + 1))
            rows.append(row)
            policy.set_training_mode(True)
        # the epoch's mean minibatch loss every epoch; the validation loss where it was last measured
        bar.set_postfix(train=f"{fit_sum / max(batches, 1) / members:.2e}",
                        val=f"{rows[-1]['val_loss']:.2e} (epoch {rows[-1]['epoch']})")
    policy.set_training_mode(False)
    return rows


def _actor_parameters(policy) -> list:
    """What the fit moves: the actor's layers, the action head and the actor's features extractor."""
    params = list(policy.mlp_extractor.policy_net.parameters()) + list(policy.action_net.parameters())
    return params + [p for p in policy.pi_features_extractor.parameters()]


class _FitData:
    """The demonstrations as the fit's tensors (on the policy's device): the observations ``x``
    (normalized by the demonstrations' own statistics when ``normalize`` is given, which are set
    to them first), the base actions ``ref``, the targets in the loss's units ``target_u`` and the
    units' ``slopes``; ``train_idx`` / ``val_idx``, the rows of the fitted and of the held-out
    episodes (the first ``validation_fraction`` of the episodes)."""

    def __init__(self, policy, demos: Demonstrations, cfg: ImitationConfig, normalize, units):
        obs = np.asarray(demos.observations, dtype=np.float32)
        if normalize is not None:
            set_observation_statistics(normalize, obs)
            obs = np.asarray(normalize.normalize_obs(obs), dtype=np.float32)
        n_val = int(round(cfg.validation_fraction * len(demos.seeds)))
        val = demos.episode < n_val
        self.train_idx, self.val_idx = np.where(~val)[0], np.where(val)[0]
        if len(self.train_idx) == 0:
            raise ValueError("no demonstration left to fit: lower imitation.validation_fraction or add episodes")
        device = policy.device
        self.policy = policy
        self.x = torch.as_tensor(obs, device=device)
        self.ref = torch.as_tensor(np.asarray(demos.reference, dtype=np.float32), device=device)
        target = torch.as_tensor(np.asarray(demos.optimal, dtype=np.float32), device=device)
        self.slopes = None if units is None else torch.as_tensor(np.asarray(units, dtype=np.float32), device=device)
        self.target_u = _in_units(target, self.slopes)

    def loss_of(self, idx, scale: float):
        """The fit loss of each member, summed over the members (a sum, not a mean: each member's
        gradient is the one it would have alone, against the optimizer's weight decay), and the
        members' actions ``(batch, members, action)``. ``idx``: rows, for every member; or
        ``(members, batch)`` rows, each member on its own (independent minibatches)."""
        if idx.ndim == 2:
            means = self.policy.each_member_actions(self.x[idx])

            def rows_of(t):
                return t[idx].transpose(0, 1)
        else:
            means = _member_means(self.policy, self.x[idx])

            def rows_of(t):
                return t[idx][:, None, :]
        s = None if self.slopes is None else rows_of(self.slopes)
        errors = (_in_units(composed_action(rows_of(self.ref), means, scale), s) - rows_of(self.target_u)) ** 2
        return errors.mean(dim=(0, 2)).sum(), means

    def reference_losses(self) -> dict:
        """``{"train": loss, "val": loss}`` of the zero residual (the base policy's own action)."""
        slopes, ref, target_u = self.slopes, self.ref, self.target_u
        return {name: float(((_in_units(torch.clamp(ref[i], -1, 1), None if slopes is None else slopes[i])
                              - target_u[i]) ** 2).mean()) if len(i) else float("nan")
                for name, i in (("train", self.train_idx), ("val", self.val_idx))}


def _penalty_of(means):
    """The action penalty, summed over the members as the loss is."""
    return (means ** 2).mean(dim=(0, 2)).sum()


def _fit_epoch(data: _FitData, policy, opt, rng, members: int, scale: float, cfg: ImitationConfig):
    """One pass over the fitted rows in minibatches; ``(sum of the minibatches' fit losses, minibatches)``."""
    # an ensemble's members each draw their own minibatches: the fits of independent fit seeds
    train_idx = data.train_idx
    perm = rng.permutation(train_idx) if members == 1 else np.stack([rng.permutation(train_idx)
                                                                      for _ in range(members)])
    fit_sum, batches = 0.0, 0
    for b in range(0, perm.shape[-1], cfg.batch_size):
        idx = perm[..., b:b + cfg.batch_size]
        fit, means = data.loss_of(idx, scale)
        loss = fit + cfg.action_penalty * _penalty_of(means)
        opt.zero_grad()
        loss.backward()
        opt.step()
        fit_sum, batches = fit_sum + float(fit.detach()), batches + 1
    return fit_sum, batches
