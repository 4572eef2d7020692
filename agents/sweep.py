"""Hyperparameter sweep on Ray Tune, with Optuna (TPE) choosing each trial's hyperparameters.

    python -m agents.sweep --algo ppo --trials 20 --timesteps-per-trial 50000 --out runs/sweep-ppo
    python -m agents.sweep --algo sac --trials 8 --timesteps-per-trial 20000 --env-kwargs duration=5 \\
        --search-space my_space.yml --metric J_phi_theta --address ray://head:10001 --out /shared/sweep-sac
    python -m agents.sweep --algo ppo --print-search-space > my_space.yml     # the default space, to edit

Each trial is one ``train.py`` run (:func:`agents.training.train` on an
:class:`agents.training.TrainConfig`): the hyperparameter entry of ``--hyperparams`` (default the
per-algorithm files ``agents/hyperparams/<algo>.yml``) with the trial's sampled values as ``--hp``
overrides, ``--timesteps-per-trial`` environment steps, the same seed for every trial (``--seed``),
then the agent scored on the training-time evaluation seeds ``tether_env.tasks.seeds.EVALUATION``
(the first ``--eval-episodes``), next to the reference policy on the same seeds. The held-out
benchmark seeds (``seeds.HELDOUT``, ``python -m agents.evaluate``)
are never used, so the benchmark of a tuned agent stays unbiased.

What the search optimizes (``--metric``): ``return`` (mean evaluation episode return, the
environment's raw reward: higher is better) or one of the costs ``J_phi_theta`` (J_theta + J_phi),
``J_theta``, ``J_phi`` (rad^2 rad) or ``J_I`` (A^2 rad), lower is better. An episode that ends
early (a failure) has a shorter cost integral, so a failing agent can look good on any of
them: the searcher sees ``objective`` = the metric, worsened by ``--failure-cost`` times the
fraction of failed evaluation episodes (so, by default, any failure-free trial ranks above every
failing one). ``--unsuccessful-cost`` adds a penalty per fraction of the episodes that miss the
task's success criterion (a deployment that ends on time but short of its length, a retrieval that
never reaches its target), so that among the trials without early ends the successful ones rank first.

Search space: ``--search-space default`` (the built-in one for ``ppo`` and ``sac``, shown by
``--print-search-space``) or a YAML file, either a mapping of hyperparameter to distribution or
one such mapping per algorithm (``ppo: {...}``)::

    learning_rate: {loguniform: [1.0e-5, 1.0e-3]}    # low, high (log scale)
    clip_range: {uniform: [0.1, 0.3]}
    n_epochs: {int: [5, 20]}                          # integers low..high, both included
    batch_size: {logint: [32, 512]}                   # integers, log scale
    n_steps: {choice: [256, 512, 1024]}               # any YAML values (lists, mappings too)
    normalize: true                                   # a plain value: fixed for every trial

Keys are the algorithm's constructor arguments or the entry's extra keys (``n_envs``,
``residual_scale``, ``failure_penalty``, ...; see :mod:`agents.algos`).

Outputs in ``--out``: ``trials.csv`` and ``trials.json`` (every trial: hyperparameters,
metrics, status, run directory), ``best_hyperparams.yml`` (the best trial's complete entry in
the format of ``agents/hyperparams/<algo>.yml``: ``python train.py --hyperparams DIR/best_hyperparams.yml``
trains it again), ``sweep.json`` (the settings and the best trial), ``tune/`` (the Ray Tune
experiment directory) and ``runs/<trial id>/`` (each trial's ``train.py`` run directory with
its ``train.log``).

Ray: a local instance is started for the command (all cores), or ``--address`` joins a
running cluster (``auto``, ``host:port`` or ``ray://host:10001``); the project must be installed
on every node, and on a multi-node cluster ``--out`` should be on a filesystem every node
shares. ``pip install -e ".[ray]"``.
"""
from __future__ import annotations

import argparse
import contextlib
import copy
import csv
import dataclasses
import datetime as _dt
import difflib
import inspect
import json
import logging
import math
import os
import sys
import time
import traceback
import warnings
from typing import Any

import numpy as np
import yaml

from tether_env import ENV_ID
from tether_env.env import parse_env_kwargs, prebuild_cache
from tether_env.parallel import _check_reachable
from tether_env.parallel import connect_ray as _connect_ray
from tether_env.tasks import seeds

from agents import training
from agents.algos import ALGOS, META_KEYS, short_env_id
from agents.envs import make_vec_env

METRICS = {"return": "max", "J_phi_theta": "min", "J_theta": "min", "J_phi": "min", "J_I": "min"}
DISTRIBUTIONS = ("uniform", "loguniform", "int", "logint", "choice")
DEFAULT_FAILURE_COST = 1000.0

# The built-in search spaces. n_steps / batch_size: at least one rollout of n_steps * n_envs steps
# is collected whatever the budget; batch sizes divide every rollout size.
DEFAULT_SEARCH_SPACES: dict[str, dict[str, Any]] = {
    "ppo": {
        "learning_rate": {"loguniform": [1.0e-5, 1.0e-3]},
        "n_steps": {"choice": [256, 512, 1024, 2048]},
        "batch_size": {"choice": [64, 128, 256]},
        "n_epochs": {"choice": [5, 10, 20]},
        "gamma": {"choice": [0.98, 0.99, 0.995, 0.999]},
        "gae_lambda": {"choice": [0.9, 0.95, 0.98]},
        "ent_coef": {"loguniform": [1.0e-8, 1.0e-2]},
        "clip_range": {"choice": [0.1, 0.2, 0.3]},
    },
    "sac": {
        "learning_rate": {"loguniform": [1.0e-5, 1.0e-3]},
        "batch_size": {"choice": [64, 128, 256, 512]},
        "gamma": {"choice": [0.98, 0.99, 0.995, 0.999]},
        "tau": {"choice": [0.005, 0.01, 0.02]},
        "learning_starts": {"choice": [100, 1000, 5000]},
        "train_freq": {"choice": [1, 4, 8]},
        "ent_coef": {"choice": ["auto", 0.01, 0.1]},
    },
}


class SweepError(ValueError):
    """Bad input to the sweep; the message names the option."""


# -------------------------------------------------------------------------------------------------
# the training routine of every trial (agents.training, what train.py runs)
# -------------------------------------------------------------------------------------------------
def load_train_module():
    """Deprecated: the training routine is :mod:`agents.training` (``TrainConfig``, ``train``, ``resolve``)."""
    warnings.warn("agents.sweep.load_train_module() is deprecated: import agents.training", DeprecationWarning,
                  stacklevel=2)
    return training


@dataclasses.dataclass(frozen=True)
class TrialSettings:
    """What every trial shares (picklable, sent to the trial processes)."""

    algo: str
    env_id: str
    env_kwargs: dict
    timesteps: int
    seed: int
    eval_episodes: int
    hyperparams: str | None
    train_options: dict
    runs_dir: str
    metric: str
    mode: str
    failure_cost: float
    unsuccessful_cost: float = 0.0


def train_config(settings: TrialSettings, params: dict, out: str | None):
    """The :class:`agents.training.TrainConfig` of one trial: the sampled ``params`` as ``--hp`` overrides."""
    options = dict(
        algo=settings.algo, env_id=settings.env_id, env_kwargs=[json.dumps(settings.env_kwargs)],
        total_timesteps=settings.timesteps, seed=settings.seed, out=out, hyperparams=settings.hyperparams,
        hp=[json.dumps(params)] if params else [],
        # the score: the final comparison on the evaluation seeds (seeds.EVALUATION); no evaluations during training,
        # no checkpoints, no TensorBoard logs
        eval_freq=0, eval_episodes=settings.eval_episodes, final_episodes=settings.eval_episodes, checkpoint_freq=0,
        tensorboard=False, progress_bar=False,
    )
    options.update(settings.train_options)
    return training.TrainConfig(**options)


def objective(metrics: dict, metric: str, mode: str, failure_cost: float, unsuccessful_cost: float = 0.0) -> float:
    """The searcher's value: ``metric`` worsened by ``failure_cost`` times the fraction of episodes that
    ended early and by ``unsuccessful_cost`` times the fraction that missed the task's success criterion
    (an early end is both; a deployment that ends on time short of its length only the second)."""
    value = float(metrics[metric])
    episodes = max(metrics["episodes"], 1)
    penalty = failure_cost * metrics["failures"] / episodes
    if unsuccessful_cost:
        penalty += unsuccessful_cost * (metrics["episodes"] - metrics["successes"]) / episodes
    return value - penalty if mode == "max" else value + penalty


def run_trial(params: dict, settings: TrialSettings) -> dict:
    """Train one trial's agent through ``train.py`` and score it; the metrics reported to Tune.

    Keys: the agent's ``return``, ``J_theta``, ``J_phi``, ``J_phi_theta``, ``J_I``,
    ``max_deflection_m``, ``failures``, ``episodes`` on the evaluation seeds; ``reference_*``, the
    reference policy's on the same seeds; ``objective``; ``eval_seed0``; ``timesteps``;
    ``learn_s`` / ``wall_s`` [s]; ``run_dir``.
    """
    params = decode_params(params)
    trial_id = _trial_id()
    run_dir = os.path.join(settings.runs_dir, trial_id)
    os.makedirs(run_dir, exist_ok=True)
    cfg = train_config(settings, params, run_dir)
    t0 = time.time()
    with open(os.path.join(run_dir, "train.log"), "w") as log, contextlib.redirect_stdout(log), \
            contextlib.redirect_stderr(log):
        print(f"trial {trial_id}: {json.dumps(params)}", flush=True)
        try:
            config = training.train(cfg)
        except BaseException:
            traceback.print_exc()  # into train.log, then to Tune
            raise
    final = config["final_comparison"]
    agent, ref = final["agent"], final.get("reference", {})
    out = {k: agent[k] for k in ("return", "J_theta", "J_phi", "J_phi_theta", "J_I", "max_deflection_m",
                                 "failures", "successes", "episodes")}
    out.update({f"reference_{k}": ref[k] for k in ("return", "J_phi_theta", "J_I", "failures") if k in ref})
    out["objective"] = objective(out, settings.metric, settings.mode, settings.failure_cost,
                               settings.unsuccessful_cost)
    out.update({"eval_seed0": seeds.EVALUATION.first, "timesteps": int(config["timesteps_done"]),
                "learn_s": float(config["learn_wall_time_s"]), "wall_s": round(time.time() - t0, 1),
                "run_dir": run_dir})
    return out


def _trial_id() -> str:
    try:
        from ray import tune  # optional: the 'ray' extra

        return tune.get_context().get_trial_id() or f"local-{os.getpid()}"
    except Exception:  # noqa: BLE001 - outside a Tune trial
        return f"local-{os.getpid()}-{int(time.time())}"


def tune_trainable(config: dict, settings: TrialSettings, fixed: dict | None = None) -> None:
    """The Tune function trainable: one :func:`run_trial` (sampled ``config`` over ``fixed``), one report."""
    from ray import tune  # optional: the 'ray' extra

    tune.report(run_trial({**(fixed or {}), **config}, settings))


# -------------------------------------------------------------------------------------------------
# search spaces
# -------------------------------------------------------------------------------------------------
_JSON_PREFIX = "json:"


def _encode_choice(v):
    """Optuna's categorical choices are scalars: lists and mappings travel as JSON strings."""
    if v is None or isinstance(v, (bool, int, float, str)):
        return v
    return _JSON_PREFIX + json.dumps(v, sort_keys=True)


def decode_params(params: dict) -> dict:
    """Sampled values as the hyperparameter entry takes them (JSON-encoded choices decoded)."""
    return {k: json.loads(v[len(_JSON_PREFIX):]) if isinstance(v, str) and v.startswith(_JSON_PREFIX) else v
            for k, v in params.items()}


def load_search_space(source: str, algo: str) -> dict[str, Any]:
    """The search space of ``algo``: ``"default"`` or a YAML file (see the module docstring)."""
    if source == "default":
        if algo not in DEFAULT_SEARCH_SPACES:
            raise SweepError(f"--search-space: there is no default search space for --algo {algo} (defaults: "
                             f"{', '.join(sorted(DEFAULT_SEARCH_SPACES))}); give a YAML file")
        return copy.deepcopy(DEFAULT_SEARCH_SPACES[algo])
    if not os.path.isfile(source):
        raise SweepError(f"--search-space: no such file {source!r} (or 'default')")
    try:
        with open(source) as f:
            data = yaml.safe_load(f)
    except yaml.YAMLError as e:
        raise SweepError(f"--search-space {source}: not valid YAML: {e}") from None
    if not isinstance(data, dict) or not data:
        raise SweepError(f"--search-space {source}: expected a mapping of hyperparameter to distribution")
    if any(k in ALGOS for k in data):
        if algo not in data:
            raise SweepError(f"--search-space {source}: no section for --algo {algo} (sections: {sorted(data)})")
        data = data[algo]
        if not isinstance(data, dict) or not data:
            raise SweepError(f"--search-space {source}: section {algo!r} must be a non-empty mapping")
    return data


def _number(name, value, what):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise SweepError(f"--search-space: {name}: {what} must be a finite number, got {value!r}")
    return value


def optuna_space(space: dict[str, Any]) -> tuple[dict, dict]:
    """``(distributions, fixed)``: Optuna distributions of the sampled keys, values of the fixed ones."""
    import optuna.distributions as od  # optional: the 'ray' extra

    dists, fixed = {}, {}
    for name, spec in space.items():
        if not (isinstance(spec, dict) and len(spec) == 1 and next(iter(spec)) in DISTRIBUTIONS):
            key = next(iter(spec)) if isinstance(spec, dict) and len(spec) == 1 else None
            close = difflib.get_close_matches(str(key), DISTRIBUTIONS, n=1, cutoff=0.75) if key is not None else []
            if close:
                raise SweepError(f"--search-space: {name}: unknown distribution {key!r} (did you mean {close[0]!r}? "
                                 f"use {', '.join(DISTRIBUTIONS)})")
            fixed[name] = spec  # a plain value: the same in every trial
            continue
        kind, args = next(iter(spec.items()))
        if kind == "choice":
            if not isinstance(args, list) or not args:
                raise SweepError(f"--search-space: {name}: choice needs a non-empty list, got {args!r}")
            dists[name] = od.CategoricalDistribution([_encode_choice(v) for v in args])
            continue
        if not isinstance(args, list) or len(args) != 2:
            raise SweepError(f"--search-space: {name}: {kind} needs [low, high], got {args!r}")
        low, high = (_number(name, v, f"{kind} bound") for v in args)
        if not low < high:
            raise SweepError(f"--search-space: {name}: {kind} needs low < high, got {args!r}")
        if kind in ("loguniform", "logint") and low <= 0:
            raise SweepError(f"--search-space: {name}: {kind} needs low > 0, got {args!r}")
        if kind in ("uniform", "loguniform"):
            dists[name] = od.FloatDistribution(float(low), float(high), log=kind == "loguniform")
        else:
            if int(low) != low or int(high) != high:
                raise SweepError(f"--search-space: {name}: {kind} bounds must be integers, got {args!r}")
            dists[name] = od.IntDistribution(int(low), int(high), log=kind == "logint")
    if not dists:
        raise SweepError("--search-space: nothing to search (every key has a fixed value)")
    return dists, fixed


def check_keys(algo: str, keys) -> None:
    """``SweepError`` for a key that is neither an argument of the algorithm nor an entry's extra key."""
    allowed = set(inspect.signature(ALGOS[algo].__init__).parameters) - {"self", "env", "policy"}
    allowed |= set(META_KEYS)
    bad = sorted(k for k in keys if k not in allowed)
    if bad:
        raise SweepError(f"--search-space: {', '.join(bad)} {'is' if len(bad) == 1 else 'are'} not a "
                         f"hyperparameter of {algo} (arguments of {ALGOS[algo].__name__} or the entry keys "
                         f"{', '.join(META_KEYS)})")


# -------------------------------------------------------------------------------------------------
# Ray
# -------------------------------------------------------------------------------------------------
def check_address(address: str) -> None:
    """``SweepError`` (within 5 s) when ``address`` (``host:port`` or ``ray://host:port``) does not answer."""
    try:
        _check_reachable(address)
    except (ConnectionError, ValueError) as e:
        raise SweepError(f"--address {address}: {e}") from None


def connect_ray(address: str | None):
    """``ray``, initialized (:func:`tether_env.parallel.connect_ray`); ``SweepError`` naming
    ``--address`` when the cluster does not answer or Ray cannot start."""
    try:
        return _connect_ray(address, what="agents.sweep (Ray Tune and Optuna)", logging_level=logging.ERROR)
    except (ConnectionError, ValueError) as e:
        where = "" if address is None else f"--address {address}: "
        raise SweepError(f"{where}{e}") from None


def _progress_callback(n_trials: int, metric: str, mode: str, runs_dir: str):
    from ray.tune import Callback  # optional: the 'ray' extra

    class Progress(Callback):
        """One line per trial start and end on stderr, with the best objective so far."""

        def __init__(self):
            self.started = 0
            self.finished = 0
            self.best = None
            self.t0 = time.time()

        def _params(self, trial):
            return " ".join(f"{k}={_short(v)}" for k, v in decode_params(trial.config).items())

        def on_trial_start(self, iteration, trials, trial, **info):
            self.started += 1
            print(f"[sweep] trial {self.started}/{n_trials} ({trial.trial_id}) started: {self._params(trial)}",
                  file=sys.stderr, flush=True)

        def on_trial_complete(self, iteration, trials, trial, **info):
            self.finished += 1
            r = trial.last_result or {}
            if "objective" not in r:
                return
            v = r["objective"]
            if self.best is None or (v > self.best if mode == "max" else v < self.best):
                self.best = v
            print(f"[sweep] {self.finished}/{n_trials} done ({trial.trial_id}, {r.get('wall_s', 0):.0f} s): "
                  f"objective {v:.5g} ({metric} {r[metric]:.5g}, J_theta+J_phi {r['J_phi_theta']:.4g}, "
                  f"failures {r['failures']}/{r['episodes']}, successes {r['successes']}) | best {self.best:.5g} | "
                  f"{time.time() - self.t0:.0f} s elapsed", file=sys.stderr, flush=True)

        def on_trial_error(self, iteration, trials, trial, **info):
            self.finished += 1
            print(f"[sweep] {self.finished}/{n_trials} FAILED ({trial.trial_id}): see "
                  f"{os.path.join(runs_dir, trial.trial_id, 'train.log')} and the trial's error.txt under "
                  f"{os.path.dirname(runs_dir)}/tune", file=sys.stderr, flush=True)

    return Progress()


def _short(v):
    return f"{v:.4g}" if isinstance(v, float) else str(v)


# -------------------------------------------------------------------------------------------------
# outputs
# -------------------------------------------------------------------------------------------------
ROW_METRICS = ("objective", "return", "J_theta", "J_phi", "J_phi_theta", "J_I", "max_deflection_m", "failures",
               "successes", "episodes", "reference_return", "reference_J_phi_theta", "reference_J_I",
               "reference_failures", "eval_seed0", "timesteps", "learn_s", "wall_s", "run_dir")


def trial_rows(results) -> list[dict]:
    """One row per trial of a Tune ``ResultGrid``: ``trial_id``, ``status``, ``error``, metrics, ``params``."""
    rows = []
    for res in results:
        m = res.metrics or {}
        params = decode_params({k: v for k, v in (res.config or {}).items()})
        name = os.path.basename(str(res.path))  # tune_trainable_<trial id>_<n>_<params>_<date>
        row = {"trial_id": m.get("trial_id") or (name.split("_")[2] if name.count("_") >= 3 else name),
               "status": "ERROR" if res.error else ("TERMINATED" if "objective" in m else "NO RESULT"),
               "error": None if res.error is None else _last_line(res.error)}
        row.update({k: m.get(k) for k in ROW_METRICS})
        row["params"] = params
        rows.append(row)
    return rows


def _last_line(error) -> str:
    """The exception's own message (the last line of a Ray task error's traceback)."""
    lines = [ln for ln in str(error).strip().splitlines() if ln.strip()]
    return lines[-1].strip()[:500] if lines else type(error).__name__


def best_row(rows: list[dict], mode: str) -> dict | None:
    ok = [r for r in rows if r["status"] == "TERMINATED" and r["objective"] is not None]
    if not ok:
        return None
    return (max if mode == "max" else min)(ok, key=lambda r: r["objective"])


def best_entry(settings: TrialSettings, params: dict) -> dict:
    """The best trial's complete hyperparameter entry (what ``train.py`` resolved for it)."""
    r = training.resolve(train_config(settings, params, out=os.devnull))
    entry = dict(r["hyperparams"])
    entry.update({"n_timesteps": r["total_timesteps"], "n_envs": r["n_envs"], "normalize": r["normalize"],
                  "env_kwargs": r["env_kwargs"], "residual": r["residual"], "failure_penalty": r["failure_penalty"]})
    if r["residual_kwargs"]:
        entry["residual_scale"] = r["residual_kwargs"]["scale"]
        if r["residual_kwargs"].get("channels"):
            entry["residual_channels"] = list(r["residual_kwargs"]["channels"])
    return json.loads(json.dumps(entry, default=str))


def write_outputs(out: str, rows: list[dict], best: dict | None, settings: TrialSettings, meta: dict) -> None:
    with open(os.path.join(out, "trials.json"), "w") as f:
        json.dump(rows, f, indent=1, default=str)
    keys = sorted({k for r in rows for k in r["params"]})
    with open(os.path.join(out, "trials.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["trial_id", "status", *ROW_METRICS, *keys, "error"])
        for r in rows:
            w.writerow([r["trial_id"], r["status"], *(r[k] for k in ROW_METRICS),
                        *(json.dumps(r["params"][k]) if isinstance(r["params"].get(k), (list, dict))
                          else r["params"].get(k) for k in keys), r["error"]])
    summary = {"settings": dataclasses.asdict(settings), **meta, "best": best}
    with open(os.path.join(out, "sweep.json"), "w") as f:
        json.dump(summary, f, indent=1, default=str)
    if best is None:
        return
    entry = best_entry(settings, best["params"])
    head = (f"# Best of {len(rows)} trials of python -m agents.sweep (trial {best['trial_id']}): objective "
            f"{best['objective']:.6g}, {settings.metric} {best[settings.metric]:.6g} ({meta['mode']}), "
            f"failures {best['failures']}/{best['episodes']}, successes {best['successes']}\n"
            f"# on the evaluation seeds {best['eval_seed0']}..{best['eval_seed0'] + settings.eval_episodes - 1} "
            f"after {best['timesteps']} steps (n_timesteps below: the trial budget).\n"
            f"# Sampled: {json.dumps(best['params'])}\n"
            f"# Train it: python train.py --algo {settings.algo} --hyperparams {os.path.join(out, 'best_hyperparams.yml')}\n")
    with open(os.path.join(out, "best_hyperparams.yml"), "w") as f:
        f.write(head)
        yaml.safe_dump({settings.algo: {short_env_id(settings.env_id): entry}}, f, sort_keys=False)


# -------------------------------------------------------------------------------------------------
# the command
# -------------------------------------------------------------------------------------------------
def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m agents.sweep", description=__doc__.split("\n\n")[0],
                                epilog="See the module docstring (python -c 'import agents.sweep; "
                                       "help(agents.sweep)') for the search-space format and the outputs.")
    p.add_argument("--algo", default="ppo", help="algorithm (ppo, sac with default search spaces; td3, a2c, ddpg "
                                                 "with --search-space FILE)")
    p.add_argument("--trials", type=int, default=20, help="number of trials (default 20)")
    p.add_argument("--timesteps-per-trial", type=int, default=50000, help="environment steps of each trial's "
                   "training (default 50000)")
    p.add_argument("--env-kwargs", nargs="*", default=[], metavar="JSON|KEY=VALUE",
                   help="env kwargs over the hyperparameter entry's (as train.py --env-kwargs)")
    p.add_argument("--search-space", default="default", metavar="FILE|default",
                   help="YAML search space, or 'default' (the built-in one of --algo)")
    p.add_argument("--out", default=None, help="output directory (default runs/sweep-<algo>-<date-time>)")
    p.add_argument("--address", default=None, help="Ray cluster to use (auto, host:port or ray://host:10001); "
                                                   "default: a local Ray instance on every core")
    p.add_argument("--metric", default="return", choices=sorted(METRICS),
                   help="what to optimize on the evaluation seeds: return (max) or a cost J_* (min); default return")
    p.add_argument("--failure-cost", type=float, default=DEFAULT_FAILURE_COST,
                   help=f"objective penalty per failed fraction of the evaluation episodes (default "
                        f"{DEFAULT_FAILURE_COST:g}, in the metric's units)")
    p.add_argument("--unsuccessful-cost", type=float, default=0.0,
                   help="objective penalty per fraction of the evaluation episodes that miss the task's success "
                        "criterion (default 0, in the metric's units; an early end pays both costs)")
    p.add_argument("--eval-episodes", type=int, default=3,
                   help=f"evaluation episodes per trial, seeds {seeds.EVALUATION.first} + k (default 3)")
    p.add_argument("--seed", type=int, default=seeds.TRAINING.first,
                   help=f"train.py --seed of every trial (default {seeds.TRAINING.first})")
    p.add_argument("--sampler-seed", type=int, default=0, help="seed of Optuna's TPE sampler (default 0)")
    p.add_argument("--hyperparams", default=None, help="base hyperparameter YAML (train.py --hyperparams; "
                                                       "default agents/hyperparams/<algo>.yml)")
    p.add_argument("--env-id", default=ENV_ID, help=f"Gymnasium env id (default {ENV_ID})")
    p.add_argument("--train-options", nargs="*", default=[], metavar="KEY=VALUE",
                   help="other train.py options of every trial, as TrainConfig fields (e.g. n_envs=1 vec=dummy "
                        "residual=false)")
    p.add_argument("--cpus-per-trial", type=float, default=1.0, help="CPUs Ray reserves per trial (default 1)")
    p.add_argument("--max-concurrent", type=int, default=None,
                   help="trials running at once (default: as many as the CPUs allow)")
    p.add_argument("--print-search-space", action="store_true",
                   help="print the search space (of --algo, or of --search-space) as YAML and exit")
    return p


def _check_args(args, p) -> tuple[dict, dict, dict, dict]:
    """Everything checkable before Ray starts; ``(dists, fixed, env_kwargs, train_options)``."""
    for opt, v, low in (("--trials", args.trials, 1), ("--timesteps-per-trial", args.timesteps_per_trial, 1),
                        ("--eval-episodes", args.eval_episodes, 1)):
        if v < low:
            p.error(f"{opt} must be >= {low}, got {v}")
    if args.address is not None:  # before Ray starts: an unreachable cluster fails in seconds
        try:
            check_address(args.address)
        except SweepError as e:
            p.error(str(e))
    args.algo = args.algo.lower()
    if args.algo not in ALGOS:
        p.error(f"--algo must be one of {', '.join(sorted(ALGOS))}, got {args.algo!r}")
    if args.max_concurrent is not None and args.max_concurrent < 1:
        p.error(f"--max-concurrent must be >= 1, got {args.max_concurrent}")
    if not args.cpus_per_trial > 0:
        p.error(f"--cpus-per-trial must be > 0, got {args.cpus_per_trial}")
    for opt, v in (("--failure-cost", args.failure_cost), ("--unsuccessful-cost", args.unsuccessful_cost)):
        if not (math.isfinite(v) and v >= 0):
            p.error(f"{opt} must be a finite number >= 0, got {v}")
    if args.hyperparams is not None and not os.path.isfile(args.hyperparams):
        p.error(f"--hyperparams: no such file {args.hyperparams!r}")
    try:
        env_kwargs = parse_env_kwargs(args.env_kwargs)
    except ValueError as e:  # json.JSONDecodeError is one
        p.error(f"--env-kwargs: {e}")
    try:
        train_options = parse_env_kwargs(args.train_options)
    except ValueError as e:
        p.error(f"--train-options: {e}")
    fields = {f.name for f in dataclasses.fields(training.TrainConfig)}
    owned = {"algo", "env_id", "env_kwargs", "total_timesteps", "seed", "out", "hyperparams", "hp", "final_episodes",
             "eval_episodes", "eval_freq"}
    bad = sorted(k for k in train_options if k not in fields or k in owned)
    if bad:
        p.error(f"--train-options: {', '.join(bad)}: not a train.py option the sweep lets you set (choose from "
                f"{', '.join(sorted(fields - owned))}; the others have their own options)")
    try:
        space = load_search_space(args.search_space, args.algo)
        dists, fixed = optuna_space(space)
        check_keys(args.algo, space)
    except SweepError as e:
        p.error(str(e))
    return dists, fixed, env_kwargs, train_options


def _prebuild(settings: TrialSettings) -> None:
    """Compile (or load) the kernels once in this process before the trials start, with the trials' env."""
    prebuild_cache()
    r = training.resolve(train_config(settings, {}, out=os.devnull))
    venv = make_vec_env(r["env_id"], 1, {**r["env_kwargs"], "duration": 0.002}, r["residual_kwargs"], seed=0,
                        subprocess=False)
    try:
        venv.reset()
        venv.step(np.zeros((1,) + venv.action_space.shape, dtype=np.float32))
    finally:
        venv.close()


def main(argv=None) -> dict:
    """The command; returns ``{"best": row or None, "trials": rows, "out": dir}``."""
    p = build_parser()
    args = p.parse_args(argv)
    dists, fixed, env_kwargs, train_options = _check_args(args, p)
    if args.print_search_space:
        space = load_search_space(args.search_space, args.algo)
        print("# agents.sweep search space: {loguniform|uniform|int|logint: [low, high]}, {choice: [values]} "
              "or a fixed value")
        yaml.safe_dump({args.algo: space}, sys.stdout, sort_keys=False, default_flow_style=None)
        return {"best": None, "trials": [], "out": None}
    try:
        import optuna  # noqa: F401
        import ray.tune  # noqa: F401
    except ImportError as e:
        p.error(f"agents.sweep needs Ray Tune and Optuna ({e}): pip install -e \".[ray]\"")
    out = os.path.abspath(args.out or os.path.join(
        "runs", f"sweep-{args.algo}-{_dt.datetime.now().strftime('%Y%m%d-%H%M%S')}"))
    if os.path.isdir(os.path.join(out, "tune")) and os.listdir(os.path.join(out, "tune")):
        p.error(f"--out {out} already holds a sweep (its tune/ directory): choose another --out or remove it")
    os.makedirs(out, exist_ok=True)
    mode = METRICS[args.metric]
    settings = TrialSettings(
        algo=args.algo, env_id=args.env_id, env_kwargs=env_kwargs, timesteps=args.timesteps_per_trial,
        seed=args.seed, eval_episodes=args.eval_episodes,
        hyperparams=os.path.abspath(args.hyperparams) if args.hyperparams else None, train_options=train_options,
        runs_dir=os.path.join(out, "runs"), metric=args.metric, mode=mode, failure_cost=args.failure_cost,
        unsuccessful_cost=args.unsuccessful_cost)
    try:
        training.resolve(train_config(settings, fixed, out=os.devnull))
    except (TypeError, ValueError, SystemExit) as e:
        p.error(f"the trials' train.py configuration is not valid: {e}")
    print(f"[sweep] {args.trials} trials of {args.algo} on {args.env_id} {json.dumps(env_kwargs)}, "
          f"{args.timesteps_per_trial} steps each, {args.metric} ({mode}) on {args.eval_episodes} evaluation seeds; "
          f"search space {args.search_space}: {', '.join(dists)}; out={out}", file=sys.stderr, flush=True)
    print("[sweep] compiling the simulator (numba cache) before the trials start", file=sys.stderr, flush=True)
    try:
        _prebuild(settings)
    except (TypeError, ValueError) as e:
        p.error(f"the trials' environment cannot be built (--env-kwargs, --hyperparams): {e}")
    try:
        ray = connect_ray(args.address)
    except (SweepError, ImportError) as e:
        p.error(str(e))
    from ray import tune  # optional: the 'ray' extra
    from ray.tune.search.optuna import OptunaSearch  # optional: the 'ray' extra

    import optuna  # optional: the 'ray' extra

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    logging.getLogger("ray").setLevel(logging.ERROR)
    logging.getLogger("ray.tune").setLevel(logging.ERROR)
    # Tune's classic output engine, silent at verbose=0 (the newer one prints its header at any verbosity);
    # the progress lines are this command's own
    os.environ.setdefault("RAY_AIR_NEW_OUTPUT", "0")
    searcher = OptunaSearch(space=dists, metric="objective", mode=mode, seed=args.sampler_seed,
                            points_to_evaluate=None)
    trainable = tune.with_resources(tune.with_parameters(tune_trainable, settings=settings, fixed=fixed),
                                    {"cpu": args.cpus_per_trial})
    tuner = tune.Tuner(
        trainable,
        tune_config=tune.TuneConfig(search_alg=searcher, num_samples=args.trials,
                                    max_concurrent_trials=args.max_concurrent),
        run_config=tune.RunConfig(name="tune", storage_path=out, verbose=0,
                                  callbacks=[_progress_callback(args.trials, args.metric, mode, settings.runs_dir)],
                                  failure_config=tune.FailureConfig(max_failures=0)),
    )
    t0 = time.time()
    results = tuner.fit()
    wall = time.time() - t0
    rows = trial_rows(results)
    for r in rows:  # the fixed values are part of every trial's hyperparameters
        r["params"] = {**fixed, **r["params"]}
    best = best_row(rows, mode)
    meta = {"metric": args.metric, "mode": mode, "search_space": args.search_space, "wall_s": round(wall, 1),
            "trials": len(rows), "errors": sum(r["status"] == "ERROR" for r in rows),
            "tune_dir": os.path.join(out, "tune"), "ray_address": args.address,
            "ray_nodes": len([n for n in ray.nodes() if n.get("Alive")])}
    write_outputs(out, rows, best, settings, meta)
    if best is None:
        errs = "; ".join(f"{r['trial_id']}: {r['error']}" for r in rows if r["error"])[:2000]
        print(f"[sweep] no trial finished ({errs}); see the train.log files under {os.path.join(out, 'runs')}",
              file=sys.stderr)
        raise SystemExit(1)
    print(f"[sweep] {len(rows)} trials in {wall:.0f} s ({meta['errors']} failed); best {best['trial_id']}: "
          f"objective {best['objective']:.6g}, {args.metric} {best[args.metric]:.6g}, J_theta+J_phi "
          f"{best['J_phi_theta']:.5g} (reference {best.get('reference_J_phi_theta') or float('nan'):.5g}), "
          f"failures {best['failures']}/{best['episodes']}, successes {best['successes']}")
    print(f"[sweep] best hyperparameters: {json.dumps(best['params'])}")
    print(f"[sweep] wrote {os.path.join(out, 'trials.csv')}, trials.json, best_hyperparams.yml, sweep.json, tune/")
    return {"best": best, "trials": rows, "out": out}


if __name__ == "__main__":
    main()
