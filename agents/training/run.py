"""Train a Stable-Baselines3 agent on TetherLibration-v0 (or another env id).

    python train.py                       # the default agent (agents/hyperparams/ppo.yml), < 30 min on 2 cores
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

import csv
import dataclasses
import datetime as _dt
import json
import os
import sys
import time
import warnings

import numpy as np
import torch
import yaml
from stable_baselines3.common.vec_env import VecNormalize

from agents.algos import load_model, make_model
from agents.cli import parser_from_dataclass
from agents.envs import make_vec_env
from agents.training.evaluation import evaluate_reference, run_episodes, summarize
from agents.io import CONFIG_FILE, MODEL_FILE, PICKLE_WARNING, VECNORM_FILE, starts_from

from tether_env.tasks import METRIC_INFO, seeds, task

from .callbacks import make_callbacks
from .config import TrainConfig, hardware, option_error, resolve, versions
from .imitate import imitate, keep_fitted_observation_statistics
from .plots import plot_training_curve

SUMMARY_KEYS = ("return", "J_theta", "J_phi", "J_phi_theta", "J_I", "failures", "successes")


def main(argv=None):
    """The command: parse the options into a :class:`TrainConfig` and :func:`train`."""
    parser = parser_from_dataclass(TrainConfig, prog="train.py", description=__doc__)
    options = vars(parser.parse_args(argv))
    problem = option_error(options)  # at once, with argparse's message (train() checks them too)
    if problem:
        parser.error(problem)
    return train(TrainConfig(**options))


def train(cfg: TrainConfig) -> dict:
    """One training run as the command does it (outputs in the run directory); the saved configuration.

    The returned dict is what ``config.yaml`` holds: the resolved options, ``evaluations`` (the
    rows of ``evaluations.csv``) and ``final_comparison`` (agent and reference on the evaluation
    seeds ``tether_env.tasks.seeds.EVALUATION.first + k``, ``k < final_episodes``).
    """
    r = resolve(cfg)
    cfg = dataclasses.replace(cfg, eval_freq=r["eval_freq"], eval_episodes=r["eval_episodes"])
    out = r["out"]
    os.makedirs(out, exist_ok=True)
    torch.set_num_threads(max(1, cfg.torch_threads))
    t_start = time.time()
    print(f"train.py: {r['algo']} on {r['env_id']} {json.dumps(r['env_kwargs'])}, residual={r['residual']}, "
          f"{r['total_timesteps']} steps, {r['n_envs']} envs, out={out}", file=sys.stderr)
    gamma = float(r["hyperparams"].get("gamma", 0.99))
    venv = _normalized(cfg, r, _training_venv(cfg, r, gamma), gamma)
    model = _model(cfg, r, venv)
    reference_scores = _reference_scores(cfg, r)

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
    model.save(os.path.join(out, MODEL_FILE))
    if isinstance(venv, VecNormalize):
        venv.save(os.path.join(out, VECNORM_FILE))
    venv.close()
    final = _final_comparison(cfg, r, model, out)
    wall = time.time() - t_start
    config = _run_record(r, model, out, ev, wall, learn_s, steps_done, imitation, reference_scores, final)
    _write_outputs(r, out, config, ev, reference_scores)
    _print_summary(cfg, config, final, steps_done, learn_s, wall, ev, out)
    return config


def _training_venv(cfg: TrainConfig, r: dict, gamma: float):
    """The training environments (``agents.envs.make_vec_env``) with the run's training-only shaping."""
    train_kwargs = {**r["env_kwargs"], **r["train_spread"],
                    **{f"{k}_cost_weight": w for k, w in r["train_reward_weights"].items()}}
    return make_vec_env(r["env_id"], r["n_envs"], train_kwargs, r["residual_kwargs"], seed=cfg.seed,
                        monitor_dir=os.path.join(r["out"], "monitor"), failure_penalty=r["failure_penalty"],
                        vec=r["vec"], libration_shaping=r["libration_shaping"], gamma=gamma,
                        length_shaping=r["length_shaping"],
                        out_of_plane_shaping=r["out_of_plane_shaping"],
                        time_feature=r["time_feature"], time_limit_terminal=r["time_feature"],
                        final_angle_penalty=r["final_angle_penalty"], final_length_penalty=r["final_length_penalty"],
                        time_to_target_cost=r["time_to_target_cost"], limit_penalty=r["limit_penalty"],
                        early_end_time_cost=r["early_end_time_cost"],
                        observation_entries=r["observation_entries"])


def _normalized(cfg: TrainConfig, r: dict, venv, gamma: float):
    """``venv`` behind ``VecNormalize`` when the entry normalizes: new statistics, or on ``--resume``
    those saved next to the checkpoint (a clone's kept fixed as it was fitted), clipped as the entry's
    ``normalize`` says (``clip_obs``, ``clip_reward``) when it says so."""
    norm = r["normalize"]
    if not norm:
        return venv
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
    if not stats:
        return VecNormalize(venv, **nkw)
    warnings.warn(PICKLE_WARNING.format(path=stats))
    venv = VecNormalize.load(stats, venv)
    venv.training = True
    for k in ("clip_obs", "clip_reward"):  # the entry's clips, not the checkpoint's (the statistics stay)
        if k in nkw:
            setattr(venv, k, float(nkw[k]))
    if r["imitation"] is not None:  # a clone resumed learns on the inputs it was fitted on
        keep_fitted_observation_statistics(venv, r["imitation"])
    return venv


def _model(cfg: TrainConfig, r: dict, venv):
    """The model: loaded from ``--resume`` or built from the entry's hyperparameters; TensorBoard logs in
    ``<out>/tb`` when asked for and installed."""
    tb = None
    if cfg.tensorboard:
        try:
            import tensorboard  # noqa: F401  (optional: SB3 writes TensorBoard logs only when it is installed)

            tb = os.path.join(r["out"], "tb")
        except ImportError:
            print("note: tensorboard is not installed: no TensorBoard logs (pip install tensorboard)",
                  file=sys.stderr)
    if cfg.resume:
        warnings.warn(PICKLE_WARNING.format(path=cfg.resume))
        return load_model(r["algo"], cfg.resume, venv, r["resume_overrides"], device=cfg.device, tensorboard_log=tb)
    hp = dict(r["hyperparams"])
    hp["device"] = cfg.device
    return make_model(r["algo"], venv, hp, seed=cfg.seed, tensorboard_log=tb, verbose=cfg.verbose)


def _reference_scores(cfg: TrainConfig, r: dict) -> dict | None:
    """The reference policy's summary on the evaluation seeds (``None`` without evaluation episodes)."""
    if cfg.eval_episodes <= 0:
        print("note: no evaluation episodes (--eval-episodes 0): no reference scores", file=sys.stderr)
        return None
    eval_seeds = seeds.EVALUATION.seeds(cfg.eval_episodes)
    reference_scores = summarize(evaluate_reference(r["env_id"], r["env_kwargs"], eval_seeds))
    print(f"reference policy on the evaluation seeds: return {reference_scores['return']:.4g}, "
          f"J_theta+J_phi {reference_scores['J_phi_theta']:.4g}, J_I {reference_scores['J_I']:.4g}, "
          f"failures {reference_scores['failures']}", file=sys.stderr)
    return reference_scores


def _final_comparison(cfg: TrainConfig, r: dict, model, out: str) -> dict:
    """Agent and reference on the first ``final_episodes`` evaluation seeds (more episodes than the
    evaluations'), the agent behind the saved observation statistics."""
    final = {}
    if cfg.final_episodes <= 0:
        return final
    final_seeds = seeds.EVALUATION.seeds(cfg.final_episodes)
    e = make_vec_env(r["env_id"], 1, r["env_kwargs"], r["residual_kwargs"], subprocess=False,
                     time_feature=r["time_feature"], observation_entries=r["observation_entries"])
    if os.path.exists(os.path.join(out, VECNORM_FILE)):
        e = VecNormalize.load(os.path.join(out, VECNORM_FILE), e)
        e.training = False
        e.norm_reward = False
    metric = _primary_metric(r)
    final["agent"] = _summary(run_episodes(model, e, final_seeds, task_metrics=True), metric)
    e.close()
    final["reference"] = _summary(evaluate_reference(r["env_id"], r["env_kwargs"], final_seeds, task_metrics=True),
                                  metric)
    return final


def _primary_metric(r: dict) -> str:
    """The metric the run's task ranks policies by (the benchmark's), ``J_phi_theta`` without a task."""
    name = r.get("task") or (r.get("env_kwargs") or {}).get("task")
    return task(name).primary_metric if name else "J_phi_theta"


def _summary(episodes, metric: str) -> dict:
    """:func:`summarize`, with the task's primary metric's mean beside the others."""
    out = summarize(episodes)
    out.setdefault(metric, float(np.mean([ep[metric] for ep in episodes])))
    out["primary_metric"] = metric
    return out


def _run_record(r, model, out, ev, wall, learn_s, steps_done, imitation, reference_scores, final) -> dict:
    """What ``config.yaml`` holds: the resolved options, the timings, hardware and versions, the
    evaluations, the imitation's result and the final comparison."""
    train_s = max(learn_s - ev.eval_s, 1e-9)  # rollouts and updates, the evaluations left out
    config = dict(r)
    config["starts_from"] = starts_from(config)
    config.update({"name": os.path.basename(os.path.normpath(out)), "training_wall_time_s": round(wall, 1),
                   "learn_wall_time_s": round(learn_s, 1), "timesteps_done": int(model.num_timesteps),
                   "steps_per_s": round(steps_done / max(learn_s, 1e-9), 1),
                   "eval_wall_time_s": round(ev.eval_s, 1), "training_steps_per_s": round(steps_done / train_s, 1),
                   "hardware": hardware(),
                   "versions": versions(), "date": _dt.datetime.now().isoformat(timespec="seconds"),
                   "evaluations": ev.rows, "imitation_result": imitation, "reference_eval": reference_scores and
                   {k: reference_scores[k] for k in SUMMARY_KEYS},
                   "final_comparison": {k: {m: v[m] for m in dict.fromkeys((
                       "return", "J_theta", "J_phi", "J_phi_theta", "J_I", "max_deflection_m", "failures", "successes",
                       "episodes", v["primary_metric"]))}
                                        for k, v in final.items()}})
    return config


def _write_outputs(r: dict, out: str, config: dict, ev, reference_scores) -> None:
    """``config.yaml``, ``evaluations.csv`` and ``training_curve.png`` in the run directory."""
    with open(os.path.join(out, CONFIG_FILE), "w") as f:
        yaml.safe_dump(json.loads(json.dumps(config, default=str)), f, sort_keys=False)
    if ev.rows:
        with open(os.path.join(out, "evaluations.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(ev.rows[0]))
            w.writeheader()
            w.writerows(ev.rows)
    try:
        plot_training_curve(out, ev.rows, reference_scores,
                            f"{r['algo']} residual={r['residual']} {json.dumps(r['env_kwargs'])}")
    except Exception as exc:  # noqa: BLE001 - a plot must not lose the run
        print(f"warning: training curve not plotted: {exc}", file=sys.stderr)


def _print_summary(cfg: TrainConfig, config: dict, final: dict, steps_done, learn_s, wall, ev, out) -> None:
    """The run's throughput and the final comparison's table, on stdout."""
    print(f"\ntrained {steps_done} steps in {learn_s:.0f} s ({config['steps_per_s']:.0f} steps/s; "
          f"{config['training_steps_per_s']:.0f} steps/s without the {ev.eval_s:.0f} s of evaluations), "
          f"total {wall:.0f} s; saved to {out}")
    if not final:
        return
    print(f"final comparison on {cfg.final_episodes} evaluation seeds:")
    metric = final["agent"]["primary_metric"]
    extra = metric != "J_phi_theta"  # the task's own metric as a column of its own
    print("| policy | return | J_theta | J_phi | J_theta+J_phi | J_I | failures |" + (f" {metric} |" if extra else ""))
    print("|---|---|---|---|---|---|---|" + ("---|" if extra else ""))
    for k, v in final.items():
        print(f"| {k} | {v['return']:.5g} | {v['J_theta']:.4g} | {v['J_phi']:.4g} | {v['J_phi_theta']:.4g} | "
              f"{v['J_I']:.4g} | {v['failures']}/{v['episodes']} |" + (f" {v[metric]:.5g} |" if extra else ""))
    if "reference" in final:
        a, b = final["agent"], final["reference"]
        metric = a["primary_metric"]
        _meaning, unit, higher = METRIC_INFO[metric]
        print(f"agent vs reference: {metric} [{unit}] {100 * (a[metric] / b[metric] - 1):+.1f} % "
              f"({'higher' if higher else 'lower'} is better; the task's primary metric), "
              f"J_I {100 * (a['J_I'] / b['J_I'] - 1):+.1f} % (lower is better)")
        name = config.get("task")
        print("the benchmark on the held-out seeds: python -m agents.evaluate "
              + (f"--task {name} " if name else "") + f"--agent {out}")
