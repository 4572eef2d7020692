"""Algorithm factory and hyperparameters (rl-zoo3 style YAML).

``agents/hyperparams/<algo>.yml`` holds the entries of one algorithm (``ppo.yml``, ``sac.yml``,
``tqc.yml``, ``td3.yml``, ``a2c.yml``, ``recurrent_ppo.yml``), keyed by environment id with a ``default`` key, as
rl-zoo3's per-algorithm files are::

    default: {policy: MlpPolicy, n_steps: 1024, ...}
    TetherLibration-v0: {...}                  # overrides `default` for this env id
    TetherLibration-v0/stationkeeping: {...}   # and this, with --task stationkeeping

What was measured for each entry, and what was tried and dropped, is in
``docs/learning/record.md``. An entry may start from another algorithm's entry of the same
directory (or file): ``inherit: sac/default`` takes ``sac.yml``'s ``default`` entry, the entry's
own keys over it (TQC's entries take SAC's settings so). ``--hyperparams`` may also name one file:
rl-zoo3's flat format (top-level keys are env ids / ``default``, e.g. a copy of rl-zoo3's
``ppo.yml``) or one section per algorithm (``ppo: {default: ..., ...}``, as
``agents.sweep``'s ``best_hyperparams.yml``). Keys that are not constructor arguments of the
algorithm (``n_timesteps``, ``n_envs``, ``normalize``, ``env_kwargs``, ``residual``,
``residual_scale``, ``noise_type``, ``noise_std``, ``policy``, ``log_std_init_channels`` (the
exploration per action channel, where ``policy_kwargs.log_std_init`` sets one for all), ...) are handled by
:func:`split_hyperparams`.
"""
from __future__ import annotations

import copy
import os
from typing import Any

import numpy as np
import torch as th
import torch.nn as nn
import yaml
from stable_baselines3 import A2C, DDPG, PPO, SAC, TD3
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.noise import NormalActionNoise, OrnsteinUhlenbeckActionNoise

from tether_env import ENV_ID

from .policies import POLICIES

ALGOS: dict[str, type] = {"ppo": PPO, "sac": SAC, "td3": TD3, "a2c": A2C, "ddpg": DDPG}
try:  # optional: sb3-contrib (the 'tqc' extra)
    from sb3_contrib import TQC, RecurrentPPO  # type: ignore

    ALGOS["tqc"] = TQC
    ALGOS["recurrent_ppo"] = RecurrentPPO  # PPO with an LSTM policy (policy: MlpLstmPolicy)
except ImportError:  # pragma: no cover - depends on the installation
    pass

OFF_POLICY = ("sac", "td3", "ddpg", "tqc")
HYPERPARAMS_PATH = os.path.join(os.path.dirname(__file__), "hyperparams")  # the per-algorithm files' directory
INHERIT_KEY = "inherit"  # an entry's "inherit: <algo>/<entry>": that entry, this one's keys over it
# keys of a hyperparameter entry that are not constructor arguments of the algorithm
META_KEYS = ("n_timesteps", "n_envs", "normalize", "env_kwargs", "residual", "residual_scale", "residual_channels",
             "residual_base", "residual_compose", "failure_penalty",
             "libration_shaping", "out_of_plane_shaping", "length_shaping", "time_feature", "observation_entries",
             "final_angle_penalty",
             "final_length_penalty",
             "time_to_target_cost", "limit_penalty", "early_end_time_cost",
             "train_reward_weights", "train_spread", "imitation", "value_warmup_steps",
             "noise_type", "noise_std", "policy", "eval_freq", "eval_episodes", "vec", "log_std_init_channels")

ACTIVATIONS = {"tanh": "Tanh", "relu": "ReLU", "elu": "ELU", "leaky_relu": "LeakyReLU", "gelu": "GELU"}


def canonical_env_id(env_id: str) -> str:
    """``tether_env.ENV_ID`` -> ``"tether_env:" + ENV_ID`` (importable in spawned workers)."""
    if ":" not in env_id and env_id.startswith(ENV_ID.split("-")[0]):
        return "tether_env:" + env_id
    return env_id


def short_env_id(env_id: str) -> str:
    """Env id without a ``module:`` prefix (the key used in hyperparameter files)."""
    return env_id.split(":", 1)[1] if ":" in env_id else env_id


def hyperparams_file(algo: str, path: str | None = None) -> str:
    """The file holding ``algo``'s entries: ``<path>/<algo>.yml`` when ``path`` is a directory (default
    :data:`HYPERPARAMS_PATH`), else ``path`` itself."""
    path = path or HYPERPARAMS_PATH
    return os.path.join(path, f"{algo}.yml") if os.path.isdir(path) else path


def _section(algo: str, path: str | None) -> tuple[dict, str]:
    """``(entries of algo, the file they come from)``; no entries when a directory has no file for ``algo``."""
    file = hyperparams_file(algo, path)
    if os.path.isdir(path or HYPERPARAMS_PATH) and not os.path.isfile(file):
        return {}, file
    with open(file) as f:
        data = yaml.safe_load(f) or {}
    if not isinstance(data, dict):
        raise ValueError(f"{file}: expected a mapping at the top level")
    section = data.get(algo, data if not any(k in ALGOS for k in data) else {})
    return section or {}, file


def _entry(section: dict, key: str, file: str, path: str | None, chain: tuple = ()):
    """The entry ``key`` of ``section``, its ``inherit`` (:data:`INHERIT_KEY`) resolved."""
    entry = section.get(key)
    if not isinstance(entry, dict) or INHERIT_KEY not in entry:
        return entry
    ref = entry[INHERIT_KEY]
    algo, _, other = str(ref).partition("/")
    if algo not in ALGOS or not other:
        raise ValueError(f"{file}: entry {key!r}: {INHERIT_KEY} must be '<algo>/<entry>' with an algo of "
                         f"{sorted(ALGOS)}, got {ref!r}")
    if ref in chain:
        raise ValueError(f"{file}: entry {key!r}: {INHERIT_KEY} {ref!r} inherits from itself")
    other_section, other_file = _section(algo, path)
    base = _entry(other_section, other, other_file, path, chain + (ref,))
    if not isinstance(base, dict):
        raise ValueError(f"{file}: entry {key!r}: {INHERIT_KEY} {ref!r}: no entry {other!r} in {other_file}")
    return {**base, **{k: v for k, v in entry.items() if k != INHERIT_KEY}}


def load_hyperparams(algo: str, env_id: str, path: str | None = None, task: str | None = None,
                     variant: str | None = None) -> dict[str, Any]:
    """The hyperparameters of ``algo`` for ``env_id``: the ``default`` entry updated by the env id's,
    then (with ``task``) by the ``"<env id>/<task>"`` entry, then (with ``variant``) by the
    ``"<env id>/<task>/<variant>"`` entry, which must exist.

    ``path`` defaults to the per-algorithm files of ``agents/hyperparams/`` (:func:`hyperparams_file`);
    a file is read as a whole. Returns a new dict (empty if nothing matches).
    """
    section, file = _section(algo, path)
    out: dict[str, Any] = {}
    keys = ["default", short_env_id(env_id), env_id]
    if task is not None:
        keys.append(f"{short_env_id(env_id)}/{task}")
    if variant is not None:
        if task is None:
            raise ValueError("a hyperparameter variant needs a task (its entry is '<env id>/<task>/<variant>')")
        key = f"{short_env_id(env_id)}/{task}/{variant}"
        if key not in section:
            prefix = f"{short_env_id(env_id)}/{task}/"
            known = sorted(k[len(prefix):] for k in section if isinstance(k, str) and k.startswith(prefix))
            raise ValueError(f"variant {variant!r}: no entry {key!r} for {algo} in {file}; the task's variants are "
                             f"{', '.join(map(repr, known)) or 'none'}")
        keys.append(key)
    for key in keys:
        entry = _entry(section, key, file, path)
        if entry:
            out.update(copy.deepcopy(entry))
    return out


def _schedule(value):
    """rl-zoo3 ``"lin_3e-4"`` strings to a linear schedule; numbers unchanged."""
    if isinstance(value, str) and value.startswith("lin_"):
        start = float(value[4:])

        def schedule(progress_remaining: float) -> float:
            return progress_remaining * start

        return schedule
    if isinstance(value, str):
        return float(value)
    return value


def _policy_kwargs(pk):
    if pk is None:
        return None
    if isinstance(pk, str):  # rl-zoo3 writes "dict(net_arch=[64, 64])"
        pk = eval(pk, {"__builtins__": {}}, {"dict": dict, "nn": nn, "list": list})  # noqa: S307 - trusted config
    pk = dict(pk)
    act = pk.get("activation_fn")
    if isinstance(act, str):
        name = ACTIVATIONS.get(act.lower(), act.split(".")[-1])
        pk["activation_fn"] = getattr(nn, name)
    return pk


def split_hyperparams(hp: dict[str, Any]) -> tuple[dict[str, Any], dict[str, Any]]:
    """Split an entry into ``(meta, algo_kwargs)`` (see ``META_KEYS``)."""
    meta = {k: hp[k] for k in META_KEYS if k in hp}
    kwargs = {k: v for k, v in hp.items() if k not in META_KEYS}
    return meta, kwargs


def _algo_kwargs(kwargs: dict[str, Any]) -> dict[str, Any]:
    """An entry's algorithm keyword arguments as the SB3 constructor takes them (schedules, policy
    kwargs, a ``train_freq`` tuple)."""
    kwargs = dict(kwargs)
    for k in ("learning_rate", "clip_range"):
        if k in kwargs:
            kwargs[k] = _schedule(kwargs[k])
    if "policy_kwargs" in kwargs:
        kwargs["policy_kwargs"] = _policy_kwargs(kwargs["policy_kwargs"])
    if "train_freq" in kwargs and isinstance(kwargs["train_freq"], list):
        kwargs["train_freq"] = tuple(kwargs["train_freq"])
    return kwargs


def fixed_on_load(overrides: dict[str, Any]) -> list[str]:
    """The keys of ``overrides`` that a loaded model cannot take (:func:`load_model`): the network's
    (``policy``, ``policy_kwargs``) and the meta keys other than ``log_std_init_channels``."""
    return sorted(k for k in overrides if k in ("policy", "policy_kwargs")
                  or (k in META_KEYS and k != "log_std_init_channels"))


def load_model(algo: str, path: str, env, overrides: dict[str, Any] | None = None, device: str = "auto",
               tensorboard_log: str | None = None):
    """Load a saved ``ALGOS[algo]`` model onto ``env`` to train on, with the algorithm hyperparameters in
    ``overrides`` (e.g. ``{"learning_rate": 1e-4}``, entry format) in place of the saved ones: SB3's
    ``load`` sets them before it rebuilds the schedules and buffers. The network is the checkpoint's,
    so ``policy`` and ``policy_kwargs`` cannot change (``ValueError``); ``log_std_init_channels`` sets the
    loaded policy's exploration (:func:`set_log_std`, e.g. a narrower one to fine-tune); the other meta
    keys are not algorithm hyperparameters and are refused."""
    algo = algo.lower()
    if algo not in ALGOS:
        raise ValueError(f"algo must be one of {sorted(ALGOS)}, got {algo!r}")
    overrides = dict(overrides or {})
    log_std = overrides.pop("log_std_init_channels", None)
    fixed = fixed_on_load(overrides)
    if fixed:
        raise ValueError(f"{', '.join(fixed)} cannot change when a saved model is loaded to train on: the "
                         "network is the checkpoint's and meta keys are not algorithm hyperparameters")
    model = ALGOS[algo].load(path, env=env, device=device, tensorboard_log=tensorboard_log,
                             **_algo_kwargs(overrides))
    if log_std is not None:
        set_log_std(model.policy, log_std)
    return model


def make_model(algo: str, env, hyperparams: dict[str, Any], seed: int | None = None,
               tensorboard_log: str | None = None, verbose: int = 0):
    """Build ``ALGOS[algo]`` on ``env`` from a hyperparameter entry (meta keys are ignored here)."""
    algo = algo.lower()
    if algo not in ALGOS:
        raise ValueError(f"algo must be one of {sorted(ALGOS)}, got {algo!r}")
    meta, kwargs = split_hyperparams(hyperparams)
    kwargs = _algo_kwargs(kwargs)
    noise_type = meta.get("noise_type")
    if noise_type and algo in OFF_POLICY:
        n = env.action_space.shape[0]
        std = float(meta.get("noise_std", 0.1))
        cls = {"normal": NormalActionNoise, "ornstein-uhlenbeck": OrnsteinUhlenbeckActionNoise}[noise_type]
        kwargs["action_noise"] = cls(mean=np.zeros(n), sigma=std * np.ones(n))
    policy = meta.get("policy", "MlpPolicy")
    if policy in POLICIES:  # the project's own policy classes, by name
        policy = POLICIES[policy]
    model = ALGOS[algo](policy, env, seed=seed, tensorboard_log=tensorboard_log, verbose=verbose, **kwargs)
    if meta.get("log_std_init_channels") is not None:
        set_log_std(model.policy, meta["log_std_init_channels"])
    return model


def set_log_std(policy, values) -> None:
    """Start a Gaussian policy's exploration per action channel: ``log_std`` set to ``values`` (one per
    channel, in the action's order), where ``policy_kwargs.log_std_init`` sets one value for all."""
    log_std = getattr(policy, "log_std", None)
    if log_std is None:
        raise ValueError("log_std_init_channels needs a Gaussian policy with a state-independent log_std "
                         "(PPO, A2C: not SAC, TQC or gSDE)")
    values = [float(v) for v in values]
    if len(values) != log_std.shape[0] or not all(-20.0 <= v <= 2.0 for v in values):
        raise ValueError(f"log_std_init_channels must be {log_std.shape[0]} numbers in [-20, 2] (one per action "
                         f"channel), got {values!r}")
    with th.no_grad():
        log_std.copy_(th.tensor(values, dtype=log_std.dtype))


def actor_parameters(policy) -> list:
    """The parameters of an SB3 ``ActorCriticPolicy`` that only the action distribution depends on: the
    actor's layers (``mlp_extractor.policy_net``), the action head and ``log_std`` (a features extractor
    shared with the critic is left out)."""
    params = list(policy.mlp_extractor.policy_net.parameters()) + list(policy.action_net.parameters())
    log_std = getattr(policy, "log_std", None)
    return params + ([log_std] if log_std is not None else [])


def value_warmup_callback(steps: int):
    """An SB3 callback for PPO and A2C: the updates of the first ``steps`` environment steps of the learning
    change only the critic; the actor's parameters (:func:`actor_parameters`) are frozen, then released at
    the first update after ``steps``.

    For reinforcement learning that starts from a fitted actor (behaviour cloning): the critic starts
    untrained, and its first advantages are noise that would move the actor away from its fit before the
    critic can tell good from bad; warmed up, the critic judges the clone's own returns first.
    """
    class ValueWarmup(BaseCallback):
        def _on_training_start(self) -> None:
            self.start = int(self.model.num_timesteps)
            self.frozen = steps > 0
            for p in actor_parameters(self.model.policy):
                p.requires_grad_(not self.frozen)

        def _on_rollout_end(self) -> None:  # called before the update on this rollout
            if self.frozen and self.model.num_timesteps - self.start > steps:  # this rollout ran past the warm-up
                self.frozen = False
                for p in actor_parameters(self.model.policy):
                    p.requires_grad_(True)

        def _on_step(self) -> bool:
            return True

        def _on_training_end(self) -> None:
            for p in actor_parameters(self.model.policy):
                p.requires_grad_(True)

    return ValueWarmup()
