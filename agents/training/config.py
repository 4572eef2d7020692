"""The options of a training run (:class:`TrainConfig`, the command's options) and their resolution
against the hyperparameter entry (:func:`resolve`); the run's hardware and versions for its record."""
from __future__ import annotations

import dataclasses
import datetime as _dt
import os
from dataclasses import dataclass, field

import gymnasium
import numpy as np
import stable_baselines3
import torch

import tether_env
from tether_env import ENV_ID
from tether_env.env import parse_env_kwargs
from tether_env.env.config import EnvConfig
from tether_env.env.rewards import REWARD_TERMS
from tether_env.env.spaces import OBS_NAMES
from tether_env.provenance import machine
from tether_env.tasks import InitialSpread, benchmark_tasks, seeds, task

from agents.algos import (ALGOS, HYPERPARAMS_PATH, fixed_on_load, hyperparams_file, load_hyperparams,
                          split_hyperparams)
from agents.envs import observation_indices
from agents.imitation import PLAN_ENTRIES, ImitationConfig
from agents.residual import BASES


@dataclass
class TrainConfig:
    """Train a Stable-Baselines3 agent on TetherLibration-v0; see the module docstring of train.py."""

    algo: str = field(default="ppo", metadata={"help": "algorithm: ppo, sac, td3, a2c, ddpg (tqc with sb3-contrib)"})
    env_id: str = field(default=ENV_ID, metadata={"help": "Gymnasium env id (hyperparameter key)"})
    task: str | None = field(default=None, metadata={
        "help": "a benchmark task (tether_env.tasks): its benchmark env kwargs and its hyperparameter entry "
                "'<env id>/<task>' (agents/hyperparams/<algo>.yml) apply; --env-kwargs and --hp still override"})
    variant: str | None = field(default=None, metadata={
        "help": "a named variant of the task's configuration: the entry '<env id>/<task>/<variant>' applied over "
                "the task's (e.g. --task retrieval --variant plans)"})
    env_kwargs: list = field(default_factory=list, metadata={
        "kind": "kv", "help": "env kwargs over the hyperparameter file's env_kwargs: a JSON object "
                              "('{\"task\": \"retrieval\"}') and/or key=value pairs (control_dt=5)"})
    total_timesteps: int | None = field(default=None, metadata={
        "help": "environment steps to train (default: n_timesteps of the hyperparameter entry)"})
    n_envs: int | None = field(default=None, metadata={
        "help": "parallel environments (default: the hyperparameter entry's n_envs)"})
    vec: str = field(default="auto", metadata={
        "help": "vector env: batched (all copies in one compiled call, tether_env.make_sb3_vec), subproc "
                "(SubprocVecEnv), dummy (DummyVecEnv) or auto (SubprocVecEnv when n_envs > 1)"})
    seed: int = field(default=seeds.TRAINING.first, metadata={
        "help": "seed of the model and of the training envs (env i: seed + i)"})
    out: str | None = field(default=None, metadata={"help": "run directory (default runs/<algo>-<date-time>)"})
    resume: str | None = field(default=None, metadata={
        "help": "checkpoint .zip to continue from (VecNormalize stats next to it are loaded too; algorithm "
                "hyperparameters given with --hp, e.g. learning_rate=1e-4, replace the saved ones); "
                "trusted files only"})
    hyperparams: str | None = field(default=None, metadata={
        "help": "hyperparameter YAML (rl-zoo3 format, keyed by env id with a 'default' key); "
                "default the per-algorithm files agents/hyperparams/<algo>.yml"})
    hp: list = field(default_factory=list, metadata={
        "kind": "kv", "help": "hyperparameter overrides, key=value or JSON (e.g. learning_rate=1e-4 gamma=0.995)"})
    residual: bool | None = field(default=None, metadata={
        "help": "residual mode: action = clip(reference + scale * agent) around baselines.ReferencePolicy "
                "(default: the hyperparameter entry's 'residual')"})
    residual_scale: float | None = field(default=None, metadata={
        "help": "scale of the agent's action in residual mode (default: the entry's residual_scale or 0.3)"})
    residual_channels: list = field(default_factory=list, metadata={
        "kind": "list", "help": "action channels the residual agent corrects (e.g. tension attach_vy attach_vz); "
                                "the others follow the reference (default: the entry's residual_channels, else all)"})
    normalize: bool | None = field(default=None, metadata={
        "help": "VecNormalize observations and rewards (default: the entry's 'normalize')"})
    eval_freq: int | None = field(default=None, metadata={
        "help": "environment steps between evaluations, 0: none (default: the entry's eval_freq, else 20000)"})
    failure_penalty: float | None = field(default=None, metadata={
        "help": "training-only reward penalty on an early termination (the env's rewards are costs, so without "
                "it failing early raises the return); default: the entry's failure_penalty, else 0"})
    eval_episodes: int | None = field(default=None, metadata={
        "help": "episodes per evaluation (fixed evaluation seeds; default: the entry's eval_episodes, else 3)"})
    checkpoint_freq: int = field(default=50000, metadata={"help": "environment steps between checkpoints (0: none)"})
    final_episodes: int = field(default=5, metadata={"help": "episodes of the final comparison with the reference"})
    torch_threads: int = field(default=1, metadata={"help": "torch CPU threads (the envs use the other cores)"})
    device: str = field(default="cpu", metadata={"help": "torch device"})
    tensorboard: bool = field(default=True, metadata={"help": "TensorBoard logs in <out>/tb (if installed)"})
    progress_bar: bool = field(default=True, metadata={"help": "show a progress bar"})
    verbose: int = field(default=0, metadata={"help": "SB3 verbosity (0, 1, 2)"})


DEFAULT_RESIDUAL_SCALE = 0.3
# the counts among the options and their smallest values (None: the hyperparameter entry's); no
# reinforcement-learning steps at all is a run too (behaviour cloning only)
COUNT_OPTIONS = (("total_timesteps", 0), ("n_envs", 1), ("eval_freq", 0), ("eval_episodes", 0),
                 ("checkpoint_freq", 0), ("final_episodes", 0), ("torch_threads", 1), ("verbose", 0))


def option_error(values: dict) -> str | None:
    """The first count of ``values`` (option name -> value) below its smallest value (:data:`COUNT_OPTIONS`),
    as a command-line message, or ``None``."""
    for name, low in COUNT_OPTIONS:
        value = values.get(name)
        if value is None:
            continue
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < low:
            return f"--{name.replace('_', '-')} must be an integer >= {low}, got {value!r}"
    return None


def env_kwargs_error(env_id: str, env_kwargs: dict) -> str | None:
    """Why ``env_kwargs`` cannot build the environment ``env_id`` (checked for this package's environment by
    building its :class:`tether_env.env.config.EnvConfig`), or ``None``: a typo fails before any worker starts."""
    if env_id != ENV_ID:
        return None
    try:
        EnvConfig.from_kwargs(**env_kwargs)
    except (TypeError, ValueError) as e:
        return f"--env-kwargs: {e}"
    return None


def hardware() -> dict:
    return {**machine(), "torch": torch.__version__, "torch_threads": torch.get_num_threads(), "device": "cpu"}


def versions() -> dict:
    return {"stable_baselines3": stable_baselines3.__version__, "gymnasium": gymnasium.__version__,
            "tether_env": tether_env.__version__, "numpy": np.__version__}


def resolve(cfg: TrainConfig) -> dict:
    """The resolved configuration: hyperparameter entry + explicit options."""
    algo = cfg.algo.lower()
    problem = option_error(dataclasses.asdict(cfg))
    if problem:
        raise SystemExit(problem)
    if algo not in ALGOS:
        raise SystemExit(f"--algo must be one of {sorted(ALGOS)}, got {cfg.algo!r}")
    hp_path = cfg.hyperparams or HYPERPARAMS_PATH
    task_env_kwargs = {}
    if cfg.task is not None:
        if cfg.task not in benchmark_tasks():
            raise SystemExit(f"--task must be one of {', '.join(benchmark_tasks())}, got {cfg.task!r}")
        task_env_kwargs = task(cfg.task).env_kwargs()
    try:
        hp = load_hyperparams(algo, cfg.env_id, hp_path, task=cfg.task, variant=cfg.variant)
    except ValueError as e:
        raise SystemExit(str(e)) from None
    hp.update(parse_env_kwargs(cfg.hp))
    meta, kwargs = split_hyperparams(hp)
    env_kwargs = {**task_env_kwargs, **dict(meta.get("env_kwargs") or {})}
    env_kwargs.update(parse_env_kwargs(cfg.env_kwargs))
    problem = env_kwargs_error(cfg.env_id, env_kwargs)
    if problem:
        raise SystemExit(problem)
    residual = cfg.residual if cfg.residual is not None else bool(meta.get("residual", False))
    scale = cfg.residual_scale if cfg.residual_scale is not None else float(meta.get("residual_scale",
                                                                                     DEFAULT_RESIDUAL_SCALE))
    channels = list(cfg.residual_channels) or meta.get("residual_channels")
    base = str(meta.get("residual_base", "reference"))
    if base not in BASES:
        raise SystemExit(f"residual_base must be one of {', '.join(BASES)}, got {base!r}")
    residual_kwargs = {"scale": scale}
    if channels:
        residual_kwargs["channels"] = channels
    if base != "reference":
        residual_kwargs["base"] = base
    if meta.get("residual_compose", "action") != "action":
        residual_kwargs["compose"] = str(meta["residual_compose"])
        if residual and meta.get("imitation"):
            raise SystemExit("imitation fits an action-level residual: residual_compose must be 'action', got "
                             f"{residual_kwargs['compose']!r}")
    normalize = cfg.normalize if cfg.normalize is not None else meta.get("normalize", False)
    n_envs = cfg.n_envs if cfg.n_envs is not None else int(meta.get("n_envs", 1))
    total = cfg.total_timesteps if cfg.total_timesteps is not None else int(float(meta.get("n_timesteps", 100000)))
    problem = option_error({"n_envs": n_envs, "total_timesteps": total})
    if problem:
        raise SystemExit(f"{problem} (from the hyperparameter entry)")
    out = cfg.out or os.path.join("runs", f"{algo}-{_dt.datetime.now().strftime('%Y%m%d-%H%M%S')}")
    hp_resolved = dict(kwargs)
    for k in ("policy", "noise_type", "noise_std", "log_std_init_channels"):  # meta keys make_model takes
        if k in meta:
            hp_resolved[k] = meta[k]
    resolved = {"algo": algo, "env_id": cfg.env_id, "task": cfg.task, "env_kwargs": env_kwargs,
                "total_timesteps": total,
                "n_envs": n_envs, "vec": cfg.vec if cfg.vec != "auto" else str(meta.get("vec", "auto")),
                "seed": cfg.seed, "out": out, "resume": cfg.resume,
                "hyperparams_file": os.path.relpath(hyperparams_file(algo, hp_path)),
                "hyperparams": hp_resolved, "residual": residual,
                "residual_kwargs": residual_kwargs if residual else None, "normalize": normalize,
                "failure_penalty": cfg.failure_penalty if cfg.failure_penalty is not None
                else float(meta.get("failure_penalty", 0.0)),
                "eval_freq": cfg.eval_freq if cfg.eval_freq is not None else int(meta.get("eval_freq", 20000)),
                "eval_episodes": cfg.eval_episodes if cfg.eval_episodes is not None
                else int(meta.get("eval_episodes", 3)),
                "libration_shaping": float(meta.get("libration_shaping", 0.0)),
                "out_of_plane_shaping": float(meta.get("out_of_plane_shaping", 0.0)),
                "length_shaping": float(meta.get("length_shaping", 0.0)),
                "time_feature": bool(meta.get("time_feature", False)),
                "observation_entries": _observation_entries(meta.get("observation_entries")),
                "final_angle_penalty": float(meta.get("final_angle_penalty", 0.0)),
                "final_length_penalty": float(meta.get("final_length_penalty", 0.0)),
                "time_to_target_cost": float(meta.get("time_to_target_cost", 0.0)),
                "limit_penalty": float(meta.get("limit_penalty", 0.0)),
                "early_end_time_cost": bool(meta.get("early_end_time_cost", False)),
                "train_reward_weights": _train_reward_weights(meta.get("train_reward_weights")),
                "train_spread": _train_spread(meta.get("train_spread"), cfg.env_id, env_kwargs),
                "imitation": _imitation(meta.get("imitation"), cfg.task, algo),
                "value_warmup_steps": _value_warmup_steps(meta.get("value_warmup_steps", 0), algo),
                "resume_overrides": _resume_overrides(cfg),
                "options": dataclasses.asdict(cfg)}
    _check_plan_labels(resolved)
    return resolved


def _resume_overrides(cfg: TrainConfig) -> dict | None:
    """On ``--resume``, the algorithm hyperparameters given with ``--hp`` (``learning_rate``, ``clip_range``,
    ``n_epochs``, ...) and ``log_std_init_channels``, which the loaded model takes instead of its saved ones
    (``agents.algos.load_model``); the entry's others are the checkpoint's. ``None`` without ``--resume``."""
    if not cfg.resume:
        return None
    meta, given = split_hyperparams(parse_env_kwargs(cfg.hp))
    if "log_std_init_channels" in meta:  # the loaded policy's exploration, set after the load
        given["log_std_init_channels"] = meta["log_std_init_channels"]
    fixed = fixed_on_load(given) + (["policy"] if "policy" in meta else [])  # "policy" is a meta key
    if fixed:
        raise SystemExit(f"--hp {', '.join(fixed)} cannot change on --resume: the network is the checkpoint's")
    return given


def _value_warmup_steps(steps, algo: str) -> int:
    """The checked ``value_warmup_steps`` of the hyperparameter entry: environment steps at the start of the
    learning whose updates change only the critic (``agents.algos.value_warmup_callback``; PPO and A2C)."""
    if isinstance(steps, bool) or not isinstance(steps, (int, float)) or steps < 0 or int(steps) != steps:
        raise SystemExit(f"value_warmup_steps must be an integer >= 0, got {steps!r}")
    if steps and algo not in ("ppo", "a2c"):
        raise SystemExit(f"value_warmup_steps freezes an actor-critic's actor: --algo ppo or a2c, got {algo!r}")
    return int(steps)


def _check_plan_labels(r: dict) -> None:
    """``imitation.labels: plans`` fits the whole action on plan nodes, which give the time and only some
    observation entries (``agents.imitation.PLAN_ENTRIES``): no residual, the time feature, those entries
    (and only those demonstrations record chosen entries)."""
    if not r["imitation"]:
        return
    if r["imitation"]["labels"] != "plans":
        if r["observation_entries"]:
            raise SystemExit("observation_entries with imitation: only imitation.labels 'plans' records the chosen "
                             "entries; the other demonstrations hold the whole observation")
        return
    if r["residual"]:
        raise SystemExit("imitation.labels 'plans' fits the whole action: set residual: false")
    if not r["time_feature"]:
        raise SystemExit("imitation.labels 'plans' needs time_feature: true (a plan's control depends on the time "
                         "left)")
    entries = r["observation_entries"]
    if not entries or not set(entries) <= set(PLAN_ENTRIES):
        raise SystemExit(f"imitation.labels 'plans' needs observation_entries among {', '.join(PLAN_ENTRIES)} "
                         f"(what a plan's node determines), got {entries!r}")


def _imitation(spec, task_name, algo) -> dict | None:
    """The checked ``imitation`` options of the hyperparameter entry (``agents.imitation.ImitationConfig``):
    behaviour cloning from the task's optimal-control bound (or a teacher law) before any reinforcement learning."""
    if not spec:
        return None
    if task_name is None:
        raise SystemExit("imitation needs --task (the bound is solved on the task's demonstration episodes)")
    if algo not in ("ppo", "a2c"):
        raise SystemExit(f"imitation fits an actor-critic policy: --algo ppo or a2c, got {algo!r}")
    try:
        return dataclasses.asdict(ImitationConfig.from_mapping(spec))
    except ValueError as e:
        raise SystemExit(str(e)) from None


def _observation_entries(spec) -> list[str] | None:
    """The checked hyperparameter key ``observation_entries``: the agent observes only these entries of the
    observation (``agents.envs.ObservationEntries``), in the observation's order; ``None``: all of them."""
    if spec is None:
        return None
    try:
        return [OBS_NAMES[i] for i in observation_indices(spec)]
    except (ValueError, TypeError) as e:
        raise SystemExit(str(e)) from None


def _train_spread(spec, env_id: str, env_kwargs: dict) -> dict:
    """``{name: value}`` of the hyperparameter key ``train_spread``, checked: the reset noise of the
    training environments (the fields of :class:`tether_env.tasks.InitialSpread`, such as
    ``phi_range_deg``), a curriculum over the start spread. The evaluations and the saved agent's env
    kwargs keep the task's spread, so the agent is scored on the task it is meant for."""
    if not spec:
        return {}
    if not isinstance(spec, dict):
        raise SystemExit(f"train_spread must be a mapping of reset-noise fields to values, got {spec!r}")
    names = [f.name for f in dataclasses.fields(InitialSpread)]
    unknown = sorted(set(spec) - set(names))
    if unknown:
        raise SystemExit(f"train_spread: unknown field(s) {', '.join(map(repr, unknown))}; the fields are "
                         f"{', '.join(names)}")
    problem = env_kwargs_error(env_id, {**env_kwargs, **spec})
    if problem:
        raise SystemExit(problem.replace("--env-kwargs", "train_spread", 1))
    return {k: float(v) for k, v in spec.items()}


def _train_reward_weights(spec) -> dict:
    """``{term: weight}`` of the hyperparameter key ``train_reward_weights``, checked: weights of the
    reward's terms (``tether_env.env.rewards.REWARD_TERMS``) used in training only, so that the training
    reward can stress what a task's success criterion needs; the dynamics, the evaluations and
    the saved agent's env kwargs stay the task's."""
    if not spec:
        return {}
    if not isinstance(spec, dict):
        raise SystemExit(f"train_reward_weights must be a mapping of reward terms to weights, got {spec!r}")
    names = [t.name for t in REWARD_TERMS]
    out = {}
    for name, w in spec.items():
        if name not in names:
            raise SystemExit(f"train_reward_weights: unknown reward term {name!r}; the terms are {', '.join(names)}")
        w = float(w)
        if not (w >= 0.0 and w != float("inf")):
            raise SystemExit(f"train_reward_weights[{name!r}] must be a finite weight >= 0, got {w!r}")
        out[name] = w
    return out

