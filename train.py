"""Train a Stable-Baselines3 agent on TetherLibration-v0 (or another env id).

    python train.py                       # the default agent (see agents/hyperparams.yml), < 30 min on 2 cores
    python train.py --algo sac --total-timesteps 200000 --env-kwargs '{"task": "retrieval"}'
    python train.py --residual --residual-scale 0.3 --n-envs 2 --out runs/mine
    python train.py --resume runs/mine/checkpoints/rl_model_100000_steps.zip --total-timesteps 100000

Hyperparameters come from ``--hyperparams`` (rl-zoo3 format: a section per algorithm keyed by env
id with a ``default`` key); explicit options override them. A run writes to ``--out``: the model
(``model.zip``), the ``VecNormalize`` statistics (``vecnormalize.pkl``), the resolved configuration
(``config.yaml``: options, hyperparameters, training wall time, hardware), ``evaluations.csv``,
``training_curve.png``, ``checkpoints/``, ``monitor/``, TensorBoard logs (``tb/``) and, for an
entry with ``imitation`` (behaviour cloning of the task's bound, ``agents.imitation``), the
demonstrations it was fitted on (``demonstrations.npz``). During
training an evaluation callback scores the agent on fixed evaluation seeds and compares it with the
reference policy (``baselines.ReferencePolicy``) on the same seeds; each row of ``evaluations.csv``
holds the return, the costs, the early terminations (``failures``) and the episodes that meet the
task's success criterion (``successes``).

SB3 model files are pickles: only ``--resume`` from checkpoints you trust.
"""
from __future__ import annotations

import copy
import dataclasses
import datetime as _dt
import json
import os
import sys
import time
import warnings
from dataclasses import dataclass, field

import numpy as np

from agents.imitation import DEMONSTRATIONS_FILE  # the behaviour cloning's data in a run directory
from tether_env.provenance import machine, stamp_figure


@dataclass
class TrainConfig:
    """Train a Stable-Baselines3 agent on TetherLibration-v0; see the module docstring of train.py."""

    algo: str = field(default="ppo", metadata={"help": "algorithm: ppo, sac, td3, a2c, ddpg (tqc with sb3-contrib)"})
    env_id: str = field(default="TetherLibration-v0", metadata={"help": "Gymnasium env id (hyperparameter key)"})
    task: str | None = field(default=None, metadata={
        "help": "a benchmark task (tether_env.tasks): its benchmark env kwargs and its hyperparameter entry "
                "'<env id>/<task>' (agents/hyperparams.yml) apply; --env-kwargs and --hp still override"})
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
    seed: int = field(default=0, metadata={"help": "seed of the model and of the training envs (env i: seed + i)"})
    out: str | None = field(default=None, metadata={"help": "run directory (default runs/<algo>-<date-time>)"})
    resume: str | None = field(default=None, metadata={
        "help": "checkpoint .zip to continue from (VecNormalize stats next to it are loaded too); trusted files only"})
    hyperparams: str | None = field(default=None, metadata={
        "help": "hyperparameter YAML (rl-zoo3 format, keyed by env id with a 'default' key); "
                "default agents/hyperparams.yml"})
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


def hardware() -> dict:
    import torch

    return {**machine(), "torch": torch.__version__, "torch_threads": torch.get_num_threads(), "device": "cpu"}


def versions() -> dict:
    import gymnasium
    import stable_baselines3

    import tether_env

    return {"stable_baselines3": stable_baselines3.__version__, "gymnasium": gymnasium.__version__,
            "tether_env": tether_env.__version__, "numpy": np.__version__}


# -------------------------------------------------------------------------------------------------
# callbacks
# -------------------------------------------------------------------------------------------------
EVALUATION_KEYS = ("return", "J_theta", "J_phi", "J_phi_theta", "J_I", "max_deflection_m", "failures", "successes")


def evaluation_row(model, train_env, eval_venv, seeds) -> dict:
    """The agent's scores on ``seeds`` (:data:`EVALUATION_KEYS`), in ``eval_venv`` with the training
    env's ``VecNormalize`` statistics copied in (the training and evaluation stacks may differ below
    ``VecNormalize``: the batched env's vector wrappers against a per-env ``DummyVecEnv``)."""
    from stable_baselines3.common.vec_env import VecNormalize

    from agents.evaluate import run_episodes, summarize

    if isinstance(train_env, VecNormalize) and isinstance(eval_venv, VecNormalize):
        eval_venv.obs_rms = copy.deepcopy(train_env.obs_rms)
        eval_venv.ret_rms = copy.deepcopy(train_env.ret_rms)
    s = summarize(run_episodes(model, eval_venv, seeds))
    return {k: s[k] for k in EVALUATION_KEYS}


def make_callbacks(cfg, run, eval_env_factory, reference_scores, n_envs):
    from stable_baselines3.common.callbacks import BaseCallback, CheckpointCallback

    from agents.evaluate import EVAL_SEED0

    class ProgressBar(BaseCallback):
        def __init__(self, total):
            super().__init__()
            self.total = total
            self.bar = None

        def _on_training_start(self):
            from tqdm.auto import tqdm

            self.bar = tqdm(total=self.total, unit="step", dynamic_ncols=True, file=sys.stderr)

        def _on_step(self):
            self.bar.update(self.training_env.num_envs)
            return True

        def _on_training_end(self):
            self.bar.close()

    class EvalVsReference(BaseCallback):
        """Scores the agent on fixed seeds every ``eval_freq`` steps, next to the reference's score."""

        def __init__(self):
            super().__init__()
            self.seeds = [EVAL_SEED0 + k for k in range(cfg.eval_episodes)]
            self.rows = []
            self.best = -np.inf
            self.venv = None
            self.last = 0
            self.eval_s = 0.0  # wall time spent in evaluations (inside model.learn)

        def evaluate(self):
            if not self.seeds:  # --eval-episodes 0: nothing to score (no line of NaNs)
                return
            t_eval = time.time()
            try:
                self._evaluate()
            finally:
                self.eval_s += time.time() - t_eval

        def _evaluate(self):
            from stable_baselines3.common.vec_env import VecNormalize

            if self.venv is None:
                self.venv = eval_env_factory()
            row = {"timesteps": int(self.num_timesteps), "wall_s": time.time() - run["t0"],
                   **evaluation_row(self.model, self.model.get_env(), self.venv, self.seeds)}
            self.rows.append(row)
            for k in ("return", "J_phi_theta", "J_I", "failures", "successes"):
                self.logger.record(f"eval/{k}", row[k])
                if reference_scores and k in reference_scores:
                    self.logger.record(f"eval/reference_{k}", reference_scores[k])
            ref = (f" | reference: return {reference_scores['return']:.4g}, J_th+J_ph "
                   f"{reference_scores['J_phi_theta']:.4g}, J_I {reference_scores['J_I']:.4g}") if reference_scores else ""
            print(f"\n[eval {row['timesteps']:>8d} steps, {row['wall_s']:6.0f} s] return {row['return']:.4g}, "
                  f"J_th+J_ph {row['J_phi_theta']:.4g}, J_I {row['J_I']:.4g}, failures {row['failures']}, "
                  f"successes {row['successes']}/{len(self.seeds)}{ref}",
                  file=sys.stderr, flush=True)
            if row["return"] > self.best and row["failures"] == 0:
                self.best = row["return"]
                self.model.save(os.path.join(run["out"], "best_model.zip"))
                env = self.model.get_env()
                if isinstance(env, VecNormalize):
                    env.save(os.path.join(run["out"], "best_vecnormalize.pkl"))

        def _on_step(self):
            if cfg.eval_freq > 0 and self.num_timesteps - self.last >= cfg.eval_freq:
                self.last = self.num_timesteps
                self.evaluate()
            return True

        def _on_training_end(self):
            if cfg.eval_freq > 0 and (not self.rows or self.rows[-1]["timesteps"] != self.num_timesteps):
                self.evaluate()
            if self.venv is not None:
                self.venv.close()

    cbs = []
    if cfg.checkpoint_freq > 0:
        cbs.append(CheckpointCallback(save_freq=max(cfg.checkpoint_freq // n_envs, 1),
                                      save_path=os.path.join(run["out"], "checkpoints"), save_vecnormalize=True))
    ev = EvalVsReference()
    cbs.append(ev)
    if run.get("value_warmup_steps"):
        from agents.algos import value_warmup_callback

        cbs.append(value_warmup_callback(run["value_warmup_steps"]))
    if cfg.progress_bar:
        cbs.append(ProgressBar(run["total"]))
    return cbs, ev


# -------------------------------------------------------------------------------------------------
# plots
# -------------------------------------------------------------------------------------------------
def read_monitor(monitor_dir: str):
    """(cumulative timesteps, episode return) of the training episodes, in wall-time order."""
    import csv

    rows = []
    if not os.path.isdir(monitor_dir):
        return np.zeros(0), np.zeros(0)
    for name in os.listdir(monitor_dir):
        if not name.endswith(".monitor.csv"):
            continue
        with open(os.path.join(monitor_dir, name)) as f:
            f.readline()  # JSON header
            for r in csv.DictReader(f):
                rows.append((float(r["t"]), float(r["r"]), int(r["l"])))
    rows.sort()
    if not rows:
        return np.zeros(0), np.zeros(0)
    t = np.cumsum([r[2] for r in rows])
    return t, np.array([r[1] for r in rows])


def plot_training_curve(out: str, eval_rows, reference_scores, title: str):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ts, ret = read_monitor(os.path.join(out, "monitor"))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    ax = axes[0]
    if len(ts):
        ax.plot(ts, ret, ".", ms=2, alpha=0.4, label="training episodes")
    if eval_rows:
        ax.plot([r["timesteps"] for r in eval_rows], [r["return"] for r in eval_rows], "o-", label="evaluation")
    if reference_scores:
        ax.axhline(reference_scores["return"], color="k", ls="--", label="reference policy")
    ax.set_xlabel("environment steps")
    ax.set_ylabel("episode return")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    ax = axes[1]
    if eval_rows:
        x = [r["timesteps"] for r in eval_rows]
        ax.plot(x, [r["J_phi_theta"] for r in eval_rows], "o-", label="agent J_theta+J_phi")
        ax.plot(x, [r["J_I"] for r in eval_rows], "s-", label="agent J_I")
    if reference_scores:
        ax.axhline(reference_scores["J_phi_theta"], color="C0", ls="--", label="reference J_theta+J_phi")
        ax.axhline(reference_scores["J_I"], color="C1", ls="--", label="reference J_I")
    ax.set_xlabel("environment steps")
    ax.set_ylabel("cost (evaluation seeds)")
    ax.set_yscale("log")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.suptitle(title, fontsize=9)
    stamp_figure(fig)
    fig.savefig(os.path.join(out, "training_curve.png"), dpi=80)
    plt.close(fig)


# -------------------------------------------------------------------------------------------------
# main
# -------------------------------------------------------------------------------------------------
def resolve(cfg: TrainConfig) -> dict:
    """The resolved configuration: hyperparameter entry + explicit options."""
    from agents.algos import ALGOS, HYPERPARAMS_PATH, load_hyperparams, split_hyperparams
    from tether_env.env import parse_env_kwargs

    algo = cfg.algo.lower()
    if algo not in ALGOS:
        raise SystemExit(f"--algo must be one of {sorted(ALGOS)}, got {cfg.algo!r}")
    hp_path = cfg.hyperparams or HYPERPARAMS_PATH
    task_env_kwargs = {}
    if cfg.task is not None:
        from tether_env.tasks import benchmark_tasks, task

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
    residual = cfg.residual if cfg.residual is not None else bool(meta.get("residual", False))
    scale = cfg.residual_scale if cfg.residual_scale is not None else float(meta.get("residual_scale",
                                                                                     DEFAULT_RESIDUAL_SCALE))
    channels = list(cfg.residual_channels) or meta.get("residual_channels")
    base = str(meta.get("residual_base", "reference"))
    from agents.residual import BASES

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
    out = cfg.out or os.path.join("runs", f"{algo}-{_dt.datetime.now().strftime('%Y%m%d-%H%M%S')}")
    hp_resolved = dict(kwargs)
    for k in ("policy", "noise_type", "noise_std"):
        if k in meta:
            hp_resolved[k] = meta[k]
    resolved = {"algo": algo, "env_id": cfg.env_id, "task": cfg.task, "env_kwargs": env_kwargs,
                "total_timesteps": total,
                "n_envs": n_envs, "vec": cfg.vec if cfg.vec != "auto" else str(meta.get("vec", "auto")),
                "seed": cfg.seed, "out": out, "resume": cfg.resume, "hyperparams_file": os.path.relpath(hp_path),
                "hyperparams": hp_resolved, "residual": residual,
                "residual_kwargs": residual_kwargs if residual else None, "normalize": normalize,
                "failure_penalty": cfg.failure_penalty if cfg.failure_penalty is not None
                else float(meta.get("failure_penalty", 0.0)),
                "eval_freq": cfg.eval_freq if cfg.eval_freq is not None else int(meta.get("eval_freq", 20000)),
                "eval_episodes": cfg.eval_episodes if cfg.eval_episodes is not None
                else int(meta.get("eval_episodes", 3)),
                "libration_shaping": float(meta.get("libration_shaping", 0.0)),
                "time_feature": bool(meta.get("time_feature", False)),
                "observation_entries": _observation_entries(meta.get("observation_entries")),
                "final_angle_penalty": float(meta.get("final_angle_penalty", 0.0)),
                "final_length_penalty": float(meta.get("final_length_penalty", 0.0)),
                "time_to_target_cost": float(meta.get("time_to_target_cost", 0.0)),
                "limit_penalty": float(meta.get("limit_penalty", 0.0)),
                "train_reward_weights": _train_reward_weights(meta.get("train_reward_weights")),
                "imitation": _imitation(meta.get("imitation"), cfg.task, algo),
                "value_warmup_steps": _value_warmup_steps(meta.get("value_warmup_steps", 0), algo),
                "options": dataclasses.asdict(cfg)}
    _check_plan_labels(resolved)
    return resolved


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
    from agents.imitation import PLAN_ENTRIES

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
    from agents.imitation import ImitationConfig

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
    from agents.envs import observation_indices
    from tether_env.env.spaces import OBS_NAMES

    try:
        return [OBS_NAMES[i] for i in observation_indices(spec)]
    except (ValueError, TypeError) as e:
        raise SystemExit(str(e)) from None


def _train_reward_weights(spec) -> dict:
    """``{term: weight}`` of the hyperparameter key ``train_reward_weights``, checked: weights of the
    reward's terms (``tether_env.env.rewards.REWARD_TERMS``) used in training only, so that the training
    reward can stress what a task's success criterion needs; the dynamics, the evaluations and
    the saved agent's env kwargs stay the task's."""
    from tether_env.env.rewards import REWARD_TERMS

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


def _keep_fitted_observation_statistics(venv, imitation: dict) -> None:
    """Fix a ``VecNormalize``'s observation statistics where the resolved ``imitation`` options ask for it
    (``freeze_observation_statistics``; modified in place); other envs are left as they are."""
    from stable_baselines3.common.vec_env import VecNormalize

    if isinstance(venv, VecNormalize) and venv.norm_obs and imitation["freeze_observation_statistics"]:
        from agents.imitation import freeze_observation_statistics

        freeze_observation_statistics(venv)


def imitate(cfg: TrainConfig, r: dict, model, venv, eval_env_factory) -> dict:
    """Behaviour cloning of the task's bound (or of the teacher law ``imitation.teacher``) into ``model``
    before reinforcement learning (``agents.imitation``): the bound solved on the demonstration seeds of
    ``cfg.seed`` and replayed in the agent's environment (or the teacher run there), the actor fitted;
    the closed-loop score on the evaluation seeds every ``eval_every`` epochs."""
    from stable_baselines3.common.vec_env import VecNormalize

    from agents.evaluate import EVAL_SEED0
    from agents.imitation import (ClonedActor, ImitationConfig, agent_channels, clone_policy, demo_seeds,
                                  fresh_seeds, length_column, load_demonstrations, loss_units,
                                  record_dagger_demonstrations, record_demonstrations, record_plan_demonstrations,
                                  record_teacher_demonstrations, reencoded_tension, solve_demonstrations,
                                  task_overrides)

    icfg = ImitationConfig(**r["imitation"])
    t0 = time.time()
    seeds = demo_seeds(cfg.seed, icfg.episodes)
    print("imitation: " + (f"the demonstrations saved in {icfg.demonstrations}" if icfg.demonstrations is not None
                           else f"the {icfg.teacher} on {len(seeds)} demonstration episodes (seeds {seeds[0]}.."
                                f"{seeds[-1]})"), file=sys.stderr)
    if icfg.demonstrations is not None:  # fitted again, not recorded
        demos = load_demonstrations(icfg.demonstrations, int(np.prod(venv.observation_space.shape)),
                                    int(np.prod(model.action_space.shape)))
        config, channels = agent_channels(r["env_id"], r["env_kwargs"], r["residual_kwargs"])
        if demos.tension_ratio != config.codec.tension_ratio:  # recorded in another tension map
            column = length_column(icfg, r["observation_entries"], "re-encoding the demonstrations' tension")
            print(f"imitation: the demonstrations' tension actions re-encoded from tension_ratio "
                  f"{demos.tension_ratio or None} to {config.codec.tension_ratio or None}", file=sys.stderr)
            demos = reencoded_tension(demos, config, channels, column)
        seeds = list(demos.seeds)
        solve_s = time.time() - t0
        infeasible = 0
    elif icfg.teacher == "bound":
        solutions = solve_demonstrations(r["task"], seeds, task_overrides(r["task"], r["env_kwargs"]),
                                         workers=icfg.workers, progress=cfg.progress_bar)
        solve_s = time.time() - t0
        demos = record_demonstrations(r["task"], solutions, r["env_id"], r["env_kwargs"], r["residual_kwargs"],
                                      r["time_feature"], workers=icfg.workers, progress=cfg.progress_bar)
        infeasible = len(solutions) - len(demos.seeds)
    elif icfg.labels == "plans":  # the receding-horizon teacher's plan nodes
        demos = record_plan_demonstrations(r["task"], seeds, None, r["env_id"], r["env_kwargs"], r["time_feature"],
                                           r["observation_entries"], workers=icfg.workers, progress=cfg.progress_bar,
                                           teacher_options=icfg.teacher_options)
        solve_s = time.time() - t0
        infeasible = 0
    else:  # a feedback law, run closed loop in the agent's environment
        demos = record_teacher_demonstrations(r["task"], seeds, icfg.teacher, r["env_id"], r["env_kwargs"],
                                              r["residual_kwargs"], r["time_feature"], workers=icfg.workers,
                                              progress=cfg.progress_bar, teacher_options=icfg.teacher_options)
        solve_s = time.time() - t0
        infeasible = 0
    teacher_summary = demos.summary()
    path = os.path.join(r["out"], DEMONSTRATIONS_FILE)
    demos.save(path)  # saved whenever labels are added: a run that stops later keeps them for a refit
    scale = float(r["residual_kwargs"]["scale"]) if r["residual"] else 1.0

    def fitted(d):  # what the fit sees: without a residual the agent's action is the whole action
        return d if r["residual"] else dataclasses.replace(d, reference=np.zeros_like(d.reference))

    eval_seeds = [EVAL_SEED0 + k for k in range(cfg.eval_episodes)]
    holder = {}

    def evaluate(epoch):
        if not eval_seeds:
            return {}
        if "venv" not in holder:
            holder["venv"] = eval_env_factory()
        row = evaluation_row(model, venv, holder["venv"], eval_seeds)
        print(f"\n[imitation epoch {epoch}] return {row['return']:.4g}, J_th+J_ph {row['J_phi_theta']:.4g}, "
              f"J_I {row['J_I']:.4g}, failures {row['failures']}, successes {row['successes']}/{len(eval_seeds)}",
              file=sys.stderr, flush=True)
        return row

    normalize = venv if isinstance(venv, VecNormalize) else None

    def units(d):
        return loss_units(icfg, r["env_id"], r["env_kwargs"], r["residual_kwargs"], d.observations,
                          r["observation_entries"])

    t_fit = time.time()
    rows = clone_policy(model, fitted(demos), scale, icfg, normalize=normalize, seed=cfg.seed, evaluate=evaluate,
                        progress=cfg.progress_bar, units=units(demos))
    fit_s = time.time() - t_fit
    dagger = []
    for k in range(icfg.dagger_rounds):  # the clone flies, the teacher labels, the actor is fitted again
        round_seeds = fresh_seeds(cfg.seed, demos.seeds, icfg.dagger_episodes)
        t_round = time.time()
        actor = ClonedActor(model.policy, normalize)
        if icfg.labels == "plans":
            more = record_plan_demonstrations(r["task"], round_seeds, actor, r["env_id"], r["env_kwargs"],
                                              r["time_feature"], r["observation_entries"], workers=icfg.workers,
                                              progress=cfg.progress_bar, teacher_options=icfg.teacher_options)
        else:
            more = record_dagger_demonstrations(r["task"], round_seeds, icfg.teacher, actor, r["env_id"],
                                                r["env_kwargs"], r["residual_kwargs"], r["time_feature"],
                                                workers=icfg.workers, progress=cfg.progress_bar,
                                                teacher_options=icfg.teacher_options)
        label_s = time.time() - t_round
        flown = more.summary()
        print(f"imitation: DAgger round {k + 1}: the clone succeeded on {flown.get('replay_successes', 0)} of "
              f"{len(round_seeds)} episodes (seeds {round_seeds[0]}..{round_seeds[-1]}), {len(more)} decisions "
              f"labelled", file=sys.stderr, flush=True)
        demos = demos.extended(more)
        demos.save(path)
        t_fit = time.time()
        rows += [{**row, "round": k + 1} for row in clone_policy(model, fitted(demos), scale, icfg,
                                                                  normalize=normalize, seed=cfg.seed + k + 1,
                                                                  evaluate=evaluate, progress=cfg.progress_bar,
                                                                  units=units(demos))]
        fit_s += time.time() - t_fit
        dagger.append({"round": k + 1, "seeds": [round_seeds[0], round_seeds[-1]], "decisions": len(more),
                       "clone_successes": flown.get("replay_successes", 0), "label_wall_s": round(label_s, 1)})
    if "venv" in holder:
        holder["venv"].close()
    _keep_fitted_observation_statistics(venv, r["imitation"])  # what follows learns on the fit's inputs
    source = {"source": icfg.demonstrations} if icfg.demonstrations is not None else {}
    return {"demonstrations": {**teacher_summary, "seeds": [min(seeds), max(seeds)], "infeasible": infeasible,
                               **source},
            "dagger": dagger, "solve_wall_s": round(solve_s, 1), "fit_wall_s": round(fit_s, 1),
            "wall_s": round(time.time() - t0, 1), "evaluations": rows}


def main(argv=None):
    """The command: parse the options into a :class:`TrainConfig` and :func:`train`."""
    from agents.cli import parser_from_dataclass

    parser = parser_from_dataclass(TrainConfig, prog="train.py", description=__doc__)
    return train(TrainConfig(**vars(parser.parse_args(argv))))


def train(cfg: TrainConfig) -> dict:
    """One training run as the command does it (outputs in the run directory); the saved configuration.

    The returned dict is what ``config.yaml`` holds: the resolved options, ``evaluations`` (the
    rows of ``evaluations.csv``) and ``final_comparison`` (agent and reference on the evaluation
    seeds ``agents.evaluate.EVAL_SEED0 + k``, ``k < final_episodes``).
    """
    r = resolve(cfg)
    cfg = dataclasses.replace(cfg, eval_freq=r["eval_freq"], eval_episodes=r["eval_episodes"])
    out = r["out"]
    os.makedirs(out, exist_ok=True)

    import torch
    import yaml

    torch.set_num_threads(max(1, cfg.torch_threads))
    from stable_baselines3.common.vec_env import VecNormalize

    from agents.algos import ALGOS, make_model
    from agents.envs import make_vec_env
    from agents.evaluate import EVAL_SEED0, evaluate_reference, run_episodes, summarize
    from agents.io import CONFIG_FILE, MODEL_FILE, VECNORM_FILE, PICKLE_WARNING
    t_start = time.time()
    print(f"train.py: {r['algo']} on {r['env_id']} {json.dumps(r['env_kwargs'])}, residual={r['residual']}, "
          f"{r['total_timesteps']} steps, {r['n_envs']} envs, out={out}", file=sys.stderr)
    gamma = float(r["hyperparams"].get("gamma", 0.99))
    train_kwargs = {**r["env_kwargs"], **{f"{k}_cost_weight": w for k, w in r["train_reward_weights"].items()}}
    venv = make_vec_env(r["env_id"], r["n_envs"], train_kwargs, r["residual_kwargs"], seed=cfg.seed,
                        monitor_dir=os.path.join(out, "monitor"), failure_penalty=r["failure_penalty"], vec=r["vec"],
                        libration_shaping=r["libration_shaping"], gamma=gamma, time_feature=r["time_feature"],
                        time_limit_terminal=r["time_feature"], final_angle_penalty=r["final_angle_penalty"],
                        final_length_penalty=r["final_length_penalty"],
                        time_to_target_cost=r["time_to_target_cost"], limit_penalty=r["limit_penalty"],
                        observation_entries=r["observation_entries"])
    norm = r["normalize"]
    if norm:
        nkw = dict(norm) if isinstance(norm, dict) else {}
        nkw.setdefault("gamma", gamma)
        stats = None
        if cfg.resume:
            base = os.path.splitext(cfg.resume)[0]
            for cand in (base.replace("rl_model_", "rl_model_vecnormalize_") + ".pkl",
                         os.path.join(os.path.dirname(cfg.resume), VECNORM_FILE)):
                if os.path.exists(cand):
                    stats = cand
                    break
        if stats:
            warnings.warn(PICKLE_WARNING.format(path=stats))
            venv = VecNormalize.load(stats, venv)
            venv.training = True
            if r["imitation"] is not None:  # a clone resumed learns on the inputs it was fitted on
                _keep_fitted_observation_statistics(venv, r["imitation"])
        else:
            venv = VecNormalize(venv, **nkw)
    tb = None
    if cfg.tensorboard:
        try:
            import tensorboard  # noqa: F401

            tb = os.path.join(out, "tb")
        except ImportError:
            print("note: tensorboard is not installed: no TensorBoard logs (pip install tensorboard)",
                  file=sys.stderr)
    if cfg.resume:
        warnings.warn(PICKLE_WARNING.format(path=cfg.resume))
        model = ALGOS[r["algo"]].load(cfg.resume, env=venv, device=cfg.device, tensorboard_log=tb)
    else:
        hp = dict(r["hyperparams"])
        hp["device"] = cfg.device
        model = make_model(r["algo"], venv, hp, seed=cfg.seed, tensorboard_log=tb, verbose=cfg.verbose)

    reference_scores = None
    eval_seeds = [EVAL_SEED0 + k for k in range(cfg.eval_episodes)]
    if cfg.eval_episodes > 0:
        reference_scores = summarize(evaluate_reference(r["env_id"], r["env_kwargs"], eval_seeds))
        print(f"reference policy on the evaluation seeds: return {reference_scores['return']:.4g}, "
              f"J_theta+J_phi {reference_scores['J_phi_theta']:.4g}, J_I {reference_scores['J_I']:.4g}, "
              f"failures {reference_scores['failures']}", file=sys.stderr)
    else:
        print("note: no evaluation episodes (--eval-episodes 0): no reference scores", file=sys.stderr)

    def eval_env_factory():
        e = make_vec_env(r["env_id"], 1, r["env_kwargs"], r["residual_kwargs"], subprocess=False,
                         time_feature=r["time_feature"], observation_entries=r["observation_entries"])
        if isinstance(venv, VecNormalize):
            e = VecNormalize(e, training=False, norm_reward=False, gamma=gamma)
        return e

    imitation = None
    if r["imitation"] is not None and not cfg.resume:
        imitation = imitate(cfg, r, model, venv, eval_env_factory)

    run = {"out": out, "t0": t_start, "total": r["total_timesteps"], "value_warmup_steps": r["value_warmup_steps"]}
    callbacks, ev = make_callbacks(cfg, run, eval_env_factory, reference_scores, r["n_envs"])
    t_learn = time.time()
    steps_before = int(model.num_timesteps)
    model.learn(total_timesteps=r["total_timesteps"], callback=callbacks, reset_num_timesteps=not cfg.resume,
                tb_log_name=r["algo"])
    learn_s = time.time() - t_learn
    steps_done = int(model.num_timesteps) - steps_before
    train_s = max(learn_s - ev.eval_s, 1e-9)  # rollouts and updates, the evaluations left out
    model.save(os.path.join(out, MODEL_FILE))
    if isinstance(venv, VecNormalize):
        venv.save(os.path.join(out, VECNORM_FILE))
    venv.close()

    # final comparison on the evaluation seeds (more episodes)
    final = {}
    if cfg.final_episodes > 0:
        seeds = [EVAL_SEED0 + k for k in range(cfg.final_episodes)]
        e = make_vec_env(r["env_id"], 1, r["env_kwargs"], r["residual_kwargs"], subprocess=False,
                         time_feature=r["time_feature"], observation_entries=r["observation_entries"])
        if os.path.exists(os.path.join(out, VECNORM_FILE)):
            e = VecNormalize.load(os.path.join(out, VECNORM_FILE), e)
            e.training = False
            e.norm_reward = False
        final["agent"] = summarize(run_episodes(model, e, seeds))
        e.close()
        final["reference"] = summarize(evaluate_reference(r["env_id"], r["env_kwargs"], seeds))
    wall = time.time() - t_start
    config = dict(r)
    config.update({"name": os.path.basename(os.path.normpath(out)), "training_wall_time_s": round(wall, 1),
                   "learn_wall_time_s": round(learn_s, 1), "timesteps_done": int(model.num_timesteps),
                   "steps_per_s": round(steps_done / max(learn_s, 1e-9), 1),
                   "eval_wall_time_s": round(ev.eval_s, 1), "training_steps_per_s": round(steps_done / train_s, 1),
                   "hardware": hardware(),
                   "versions": versions(), "date": _dt.datetime.now().isoformat(timespec="seconds"),
                   "evaluations": ev.rows, "imitation_result": imitation, "reference_eval": reference_scores and
                   {k: reference_scores[k] for k in ("return", "J_theta", "J_phi", "J_phi_theta", "J_I", "failures",
                                                     "successes")},
                   "final_comparison": {k: {m: v[m] for m in ("return", "J_theta", "J_phi", "J_phi_theta", "J_I",
                                                                "max_deflection_m", "failures", "successes",
                                                                "episodes")}
                                        for k, v in final.items()}})
    with open(os.path.join(out, CONFIG_FILE), "w") as f:
        yaml.safe_dump(json.loads(json.dumps(config, default=str)), f, sort_keys=False)
    if ev.rows:
        import csv

        with open(os.path.join(out, "evaluations.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(ev.rows[0]))
            w.writeheader()
            w.writerows(ev.rows)
    try:
        plot_training_curve(out, ev.rows, reference_scores,
                            f"{r['algo']} residual={r['residual']} {json.dumps(r['env_kwargs'])}")
    except Exception as exc:  # noqa: BLE001 - a plot must not lose the run
        print(f"warning: training curve not plotted: {exc}", file=sys.stderr)

    print(f"\ntrained {steps_done} steps in {learn_s:.0f} s ({config['steps_per_s']:.0f} steps/s; "
          f"{config['training_steps_per_s']:.0f} steps/s without the {ev.eval_s:.0f} s of evaluations), "
          f"total {wall:.0f} s; saved to {out}")
    if final:
        print(f"final comparison on {cfg.final_episodes} evaluation seeds:")
        print(f"| policy | return | J_theta | J_phi | J_theta+J_phi | J_I | failures |")
        print("|---|---|---|---|---|---|---|")
        for k, v in final.items():
            print(f"| {k} | {v['return']:.5g} | {v['J_theta']:.4g} | {v['J_phi']:.4g} | {v['J_phi_theta']:.4g} | "
                  f"{v['J_I']:.4g} | {v['failures']}/{v['episodes']} |")
        if "reference" in final:
            a, b = final["agent"], final["reference"]
            print(f"agent vs reference: J_theta+J_phi {100 * (a['J_phi_theta'] / b['J_phi_theta'] - 1):+.1f} %, "
                  f"J_I {100 * (a['J_I'] / b['J_I'] - 1):+.1f} %")
    return config


if __name__ == "__main__":
    main()
