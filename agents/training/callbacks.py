"""What a training run does while it learns: the evaluation on fixed seeds next to the reference
(:class:`EvalVsReference`, the rows of ``evaluations.csv``), checkpoints, the value warm-up and a
progress bar (:func:`make_callbacks`)."""
from __future__ import annotations

import copy
import os
import sys
import time

import numpy as np
from stable_baselines3.common.callbacks import BaseCallback, CheckpointCallback
from stable_baselines3.common.vec_env import VecNormalize
from tqdm.auto import tqdm

from tether_env.tasks import seeds

from agents.algos import value_warmup_callback
from agents.io import BEST_MODEL_FILE, BEST_VECNORM_FILE, CHECKPOINT_DIR
from agents.training.evaluation import run_episodes, summarize

EVALUATION_KEYS = ("return", "J_theta", "J_phi", "J_phi_theta", "J_I", "max_deflection_m", "failures", "successes")


def evaluation_row(model, train_env, eval_venv, seeds) -> dict:
    """The agent's scores on ``seeds`` (:data:`EVALUATION_KEYS`), in ``eval_venv`` with the training
    env's ``VecNormalize`` statistics copied in (the training and evaluation stacks may differ below
    ``VecNormalize``: the batched env's vector wrappers against a per-env ``DummyVecEnv``)."""
    if isinstance(train_env, VecNormalize) and isinstance(eval_venv, VecNormalize):
        eval_venv.obs_rms = copy.deepcopy(train_env.obs_rms)
        eval_venv.ret_rms = copy.deepcopy(train_env.ret_rms)
    s = summarize(run_episodes(model, eval_venv, seeds))
    return {k: s[k] for k in EVALUATION_KEYS}


class ProgressBar(BaseCallback):
    """A ``tqdm`` bar of the environment steps, on stderr.

    Its total is the steps the algorithm will take: ``model.learn`` stops at the first whole rollout
    (on-policy: ``n_steps`` of every copy) at or beyond the steps asked for, so the bar counts to that.
    """

    def __init__(self):
        super().__init__()
        self.bar = None

    def _on_training_start(self):
        rollout = int(getattr(self.model, "n_steps", 1)) * self.training_env.num_envs
        start = self.model.num_timesteps
        steps = max(int(self.locals["total_timesteps"]) - start, 0)  # learn's own total (a resumed run's too)
        total = start + -(-steps // rollout) * rollout  # whole rollouts
        self.bar = tqdm(total=total, initial=start, unit=" env steps", unit_scale=False, dynamic_ncols=True,
                        file=sys.stderr, desc="training")

    def _on_step(self):
        self.bar.update(min(self.training_env.num_envs, self.bar.total - self.bar.n))
        return True

    def _on_training_end(self):
        self.bar.close()


class EvalVsReference(BaseCallback):
    """Scores the agent on fixed seeds every ``eval_freq`` steps, next to the reference's score.

    ``cfg``: the run's :class:`~agents.training.config.TrainConfig` (``eval_freq``, ``eval_episodes``);
    ``run``: ``{"out": run directory, "t0": start time}``; ``eval_env_factory()``: a new evaluation
    ``VecEnv``; ``reference_scores``: the reference's summary on the same seeds (or ``None``). The
    best failure-free evaluation is saved as ``best_model.zip`` (and ``best_vecnormalize.pkl``).
    """

    def __init__(self, cfg, run, eval_env_factory, reference_scores):
        super().__init__()
        self.cfg, self.run, self.eval_env_factory, self.reference_scores = cfg, run, eval_env_factory, reference_scores
        self.seeds = seeds.EVALUATION.seeds(cfg.eval_episodes)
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
        reference_scores = self.reference_scores
        if self.venv is None:
            self.venv = self.eval_env_factory()
        row = {"timesteps": int(self.num_timesteps), "wall_s": time.time() - self.run["t0"],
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
            self.model.save(os.path.join(self.run["out"], BEST_MODEL_FILE))
            env = self.model.get_env()
            if isinstance(env, VecNormalize):
                env.save(os.path.join(self.run["out"], BEST_VECNORM_FILE))

    def _on_step(self):
        if self.cfg.eval_freq > 0 and self.num_timesteps - self.last >= self.cfg.eval_freq:
            self.last = self.num_timesteps
            self.evaluate()
        return True

    def _on_training_end(self):
        if self.cfg.eval_freq > 0 and (not self.rows or self.rows[-1]["timesteps"] != self.num_timesteps):
            self.evaluate()
        if self.venv is not None:
            self.venv.close()


def make_callbacks(cfg, run, eval_env_factory, reference_scores, n_envs):
    """The run's callbacks and its :class:`EvalVsReference`: checkpoints every ``cfg.checkpoint_freq``
    steps, the evaluation, the critic's warm-up (``run["value_warmup_steps"]``) and the progress bar."""
    cbs = []
    if cfg.checkpoint_freq > 0:
        cbs.append(CheckpointCallback(save_freq=max(cfg.checkpoint_freq // n_envs, 1),
                                      save_path=os.path.join(run["out"], CHECKPOINT_DIR), save_vecnormalize=True))
    ev = EvalVsReference(cfg, run, eval_env_factory, reference_scores)
    cbs.append(ev)
    if run.get("value_warmup_steps"):
        cbs.append(value_warmup_callback(run["value_warmup_steps"]))
    if cfg.progress_bar:
        cbs.append(ProgressBar())
    return cbs, ev
