"""An actor-critic policy whose actor is an ensemble: ``K`` independent MLPs, the action their mean.

A behaviour clone's closed-loop score varies much from one fit seed to the next on the same
demonstrations (the errors compound differently along the episode); the mean of ``K`` members
fitted side by side, each on its own loss (:func:`agents.imitation.clone_policy`), averages
those errors. It is one Stable-Baselines3 policy: saved, loaded, normalised and scored like any
``MlpPolicy`` (``policy: EnsembleMlpPolicy`` in a hyperparameter entry, ``ensemble_size`` in its
``policy_kwargs``).
"""
from __future__ import annotations

import numpy as np
import torch as th
from stable_baselines3.common.policies import ActorCriticPolicy
from stable_baselines3.common.torch_layers import MlpExtractor
from stable_baselines3.common.utils import get_device
from torch import nn


class ParallelMlp(nn.Module):
    """``size`` MLPs of the same layout over the same input; their last layers concatenated."""

    def __init__(self, input_dim: int, layers: list[int], activation_fn: type[nn.Module], size: int):
        super().__init__()
        if not layers:
            raise ValueError("an ensemble actor needs hidden layers (net_arch pi)")

        def mlp():
            parts, last = [], input_dim
            for width in layers:
                parts += [nn.Linear(last, width), activation_fn()]
                last = width
            return nn.Sequential(*parts)

        self.members = nn.ModuleList([mlp() for _ in range(size)])

    def forward(self, x: th.Tensor) -> th.Tensor:
        return th.cat([m(x) for m in self.members], dim=-1)


class MemberHeads(nn.Module):
    """One linear head per member on its slice of the concatenated latent; ``forward`` is their mean."""

    def __init__(self, size: int, latent_dim: int, action_dim: int):
        super().__init__()
        self.size = size
        self.latent_dim = latent_dim
        self.heads = nn.ModuleList([nn.Linear(latent_dim, action_dim) for _ in range(size)])

    def members(self, latent: th.Tensor) -> th.Tensor:
        """Each member's action mean, ``(batch, size, action_dim)``."""
        chunks = th.split(latent, self.latent_dim, dim=-1)
        return th.stack([h(c) for h, c in zip(self.heads, chunks)], dim=-2)

    def forward(self, latent: th.Tensor) -> th.Tensor:
        return self.members(latent).mean(dim=-2)


class EnsembleMlpExtractor(MlpExtractor):
    """SB3's ``MlpExtractor`` with the policy network replaced by :class:`ParallelMlp` (the value
    network unchanged); ``latent_dim_pi`` is the concatenated width."""

    def __init__(self, feature_dim, net_arch, activation_fn, device, ensemble_size: int):
        super().__init__(feature_dim, net_arch, activation_fn, device)
        layers = list(net_arch.get("pi", []) if isinstance(net_arch, dict) else net_arch)
        self.policy_net = ParallelMlp(feature_dim, layers, activation_fn, ensemble_size).to(get_device(device))
        self.member_latent_dim = layers[-1]
        self.latent_dim_pi = layers[-1] * ensemble_size


class EnsembleMlpPolicy(ActorCriticPolicy):
    """``ActorCriticPolicy`` with an actor of ``ensemble_size`` independent MLPs (the layout of
    ``net_arch``'s ``pi``) whose deterministic action is the mean of theirs; the critic and the
    exploration noise (one ``log_std``) as in ``MlpPolicy``.

    :meth:`member_actions` gives each member's action mean, what the imitation fit trains."""

    def __init__(self, *args, ensemble_size: int = 4, **kwargs):
        if isinstance(ensemble_size, bool) or not isinstance(ensemble_size, (int, np.integer)) or ensemble_size < 1:
            raise ValueError(f"policy_kwargs.ensemble_size must be an integer >= 1, got {ensemble_size!r}")
        self.ensemble_size = int(ensemble_size)
        super().__init__(*args, **kwargs)

    def _build_mlp_extractor(self) -> None:
        self.mlp_extractor = EnsembleMlpExtractor(self.features_dim, self.net_arch, self.activation_fn, self.device,
                                                  self.ensemble_size)

    def _build(self, lr_schedule) -> None:
        super()._build(lr_schedule)
        extractor = self.mlp_extractor
        self.action_net = MemberHeads(self.ensemble_size, extractor.member_latent_dim,
                                      int(self.action_net.out_features)).to(self.device)
        if self.ortho_init:
            self.action_net.apply(lambda m: self.init_weights(m, gain=0.01))
        # the optimizer again: the one built above holds the replaced head's parameters
        self.optimizer = self.optimizer_class(self.parameters(), lr=lr_schedule(1), **self.optimizer_kwargs)

    def _get_constructor_parameters(self) -> dict:
        data = super()._get_constructor_parameters()
        data["ensemble_size"] = self.ensemble_size
        return data

    def member_actions(self, obs: th.Tensor) -> th.Tensor:
        """Each member's deterministic action (before the action-space clip), ``(batch, size, action_dim)``,
        for observations already normalised as the policy sees them."""
        features = self.extract_features(obs, self.pi_features_extractor)
        return self.action_net.members(self.mlp_extractor.forward_actor(features))

    def each_member_actions(self, obs: th.Tensor) -> th.Tensor:
        """Member ``k``'s deterministic action on ``obs[k]`` (``(size, batch, obs)``, normalised),
        ``(batch, size, action_dim)``: each member on its own minibatch."""
        extractor, heads = self.mlp_extractor.policy_net, self.action_net.heads
        out = []
        for k in range(self.ensemble_size):
            features = self.extract_features(obs[k], self.pi_features_extractor)
            out.append(heads[k](extractor.members[k](features)))
        return th.stack(out, dim=-2)


POLICIES = {"EnsembleMlpPolicy": EnsembleMlpPolicy}
