"""The behaviour cloning step of a training run (:func:`imitate`): the demonstrations recorded (or
loaded), the actor fitted, DAgger rounds, all before any reinforcement learning; the options come
from the hyperparameter entry's ``imitation`` mapping (:class:`agents.imitation.ImitationConfig`)."""
from __future__ import annotations

import dataclasses
import os
import sys
import time

import numpy as np
from stable_baselines3.common.vec_env import VecNormalize

from tether_env.tasks import seeds

from agents import imitation  # looked up at call time, so that a test can stand in for a step
from agents.imitation import DEMONSTRATIONS_FILE, ImitationConfig

from .callbacks import evaluation_row


def keep_fitted_observation_statistics(venv, imitation_options: dict) -> None:
    """Fix a ``VecNormalize``'s observation statistics where the resolved ``imitation`` options ask for it
    (``freeze_observation_statistics``; modified in place); other envs are left as they are."""
    if isinstance(venv, VecNormalize) and venv.norm_obs and imitation_options["freeze_observation_statistics"]:
        imitation.freeze_observation_statistics(venv)


def imitate(cfg, r: dict, model, venv, eval_env_factory) -> dict:
    """Behaviour cloning of the task's bound (or of the teacher law ``imitation.teacher``) into ``model``
    before reinforcement learning (``agents.imitation``): the bound solved on the demonstration seeds of
    ``cfg.seed`` and replayed in the agent's environment (or the teacher run there), the actor fitted;
    the closed-loop score on the evaluation seeds every ``eval_every`` epochs."""
    icfg = ImitationConfig(**r["imitation"])
    t0 = time.time()
    seeds = imitation.demo_seeds(cfg.seed, icfg.episodes)
    print("imitation: " + (f"the demonstrations saved in {icfg.demonstrations}" if icfg.demonstrations is not None
                           else f"the {icfg.teacher} on {len(seeds)} demonstration episodes (seeds {seeds[0]}.."
                                f"{seeds[-1]})"), file=sys.stderr)
    demos, seeds, solve_s, infeasible = _first_demonstrations(cfg, r, icfg, seeds, model, venv, t0)
    teacher_summary = demos.summary()
    path = os.path.join(r["out"], DEMONSTRATIONS_FILE)
    demos.save(path)  # saved whenever labels are added: a run that stops later keeps them for a refit
    fitter = _Fitter(cfg, r, icfg, model, venv, eval_env_factory)
    t_fit = time.time()
    rows = fitter.fit(demos, cfg.seed)
    fit_s = time.time() - t_fit
    dagger = []
    for k in range(icfg.dagger_rounds):  # the clone flies, the teacher labels, the actor is fitted again
        demos, round_rows, record, round_fit_s = _dagger_round(cfg, r, icfg, model, fitter, demos, path, k)
        rows += round_rows
        fit_s += round_fit_s
        dagger.append(record)
    fitter.close()
    keep_fitted_observation_statistics(venv, r["imitation"])  # what follows learns on the fit's inputs
    source = {"source": icfg.demonstrations} if icfg.demonstrations is not None else {}
    return {"demonstrations": {**teacher_summary, "seeds": [min(seeds), max(seeds)], "infeasible": infeasible,
                               **source},
            "dagger": dagger, "solve_wall_s": round(solve_s, 1), "fit_wall_s": round(fit_s, 1),
            "wall_s": round(time.time() - t0, 1), "evaluations": rows}


def _first_demonstrations(cfg, r: dict, icfg: ImitationConfig, seeds, model, venv, t0: float):
    """The demonstrations of the first fit: loaded (``imitation.demonstrations``, re-encoded into the
    agent's tension map), the bound solved and replayed, the receding-horizon teacher's plans, or a
    feedback teacher's episodes. ``(demonstrations, seeds, solve wall time [s], infeasible episodes)``."""
    infeasible = 0
    if icfg.demonstrations is not None:  # fitted again, not recorded
        demos = imitation.load_demonstrations(icfg.demonstrations, int(np.prod(venv.observation_space.shape)),
                                              int(np.prod(model.action_space.shape)))
        config, channels = imitation.agent_channels(r["env_id"], r["env_kwargs"], r["residual_kwargs"])
        if demos.tension_ratio != config.codec.tension_ratio:  # recorded in another tension map
            column = imitation.length_column(icfg, r["observation_entries"], "re-encoding the demonstrations' tension")
            print(f"imitation: the demonstrations' tension actions re-encoded from tension_ratio "
                  f"{demos.tension_ratio or None} to {config.codec.tension_ratio or None}", file=sys.stderr)
            demos = imitation.reencoded_tension(demos, config, channels, column)
        return demos, list(demos.seeds), time.time() - t0, infeasible
    if icfg.teacher == "bound":
        solutions = imitation.solve_demonstrations(r["task"], seeds, imitation.task_overrides(r["task"],
                                                                                              r["env_kwargs"]),
                                                   workers=icfg.workers, progress=cfg.progress_bar)
        solve_s = time.time() - t0
        demos = imitation.record_demonstrations(r["task"], solutions, r["env_id"], r["env_kwargs"],
                                                r["residual_kwargs"], r["time_feature"], workers=icfg.workers,
                                                progress=cfg.progress_bar)
        return demos, seeds, solve_s, len(solutions) - len(demos.seeds)
    if icfg.labels == "plans":  # the receding-horizon teacher's plan nodes
        demos = imitation.record_plan_demonstrations(r["task"], seeds, None, r["env_id"], r["env_kwargs"],
                                                     r["time_feature"], r["observation_entries"],
                                                     workers=icfg.workers, progress=cfg.progress_bar,
                                                     teacher_options=icfg.teacher_options)
    else:  # a feedback law, run closed loop in the agent's environment
        demos = imitation.record_teacher_demonstrations(r["task"], seeds, icfg.teacher, r["env_id"], r["env_kwargs"],
                                                        r["residual_kwargs"], r["time_feature"],
                                                        workers=icfg.workers, progress=cfg.progress_bar,
                                                        teacher_options=icfg.teacher_options)
    return demos, seeds, time.time() - t0, infeasible


class _Fitter:
    """The fit of the run's actor to demonstrations (:func:`agents.imitation.clone_policy`), with the
    run's residual scale, loss units, observation statistics and closed-loop evaluations."""

    def __init__(self, cfg, r: dict, icfg: ImitationConfig, model, venv, eval_env_factory):
        self.cfg, self.r, self.icfg, self.model, self.venv = cfg, r, icfg, model, venv
        self.eval_env_factory = eval_env_factory
        self.scale = float(r["residual_kwargs"]["scale"]) if r["residual"] else 1.0
        self.eval_seeds = seeds.EVALUATION.seeds(cfg.eval_episodes)
        self.eval_venv = None
        self.normalize = venv if isinstance(venv, VecNormalize) else None

    def fitted(self, d):
        """What the fit sees: without a residual the agent's action is the whole action."""
        return d if self.r["residual"] else dataclasses.replace(d, reference=np.zeros_like(d.reference))

    def units(self, d):
        r = self.r
        return imitation.loss_units(self.icfg, r["env_id"], r["env_kwargs"], r["residual_kwargs"], d.observations,
                                    r["observation_entries"])

    def evaluate(self, epoch):
        if not self.eval_seeds:
            return {}
        if self.eval_venv is None:
            self.eval_venv = self.eval_env_factory()
        row = evaluation_row(self.model, self.venv, self.eval_venv, self.eval_seeds)
        print(f"\n[imitation epoch {epoch}] return {row['return']:.4g}, J_th+J_ph {row['J_phi_theta']:.4g}, "
              f"J_I {row['J_I']:.4g}, failures {row['failures']}, successes {row['successes']}/{len(self.eval_seeds)}",
              file=sys.stderr, flush=True)
        return row

    def fit(self, demos, seed: int) -> list[dict]:
        return imitation.clone_policy(self.model, self.fitted(demos), self.scale, self.icfg, normalize=self.normalize,
                                      seed=seed, evaluate=self.evaluate, progress=self.cfg.progress_bar,
                                      units=self.units(demos))

    def close(self):
        if self.eval_venv is not None:
            self.eval_venv.close()


def _dagger_round(cfg, r: dict, icfg: ImitationConfig, model, fitter: _Fitter, demos, path: str, k: int):
    """DAgger round ``k`` (from 0): the clone flies fresh demonstration seeds while the teacher labels,
    the labels join ``demos`` (saved to ``path``), the actor is fitted again (fit seed ``cfg.seed + k + 1``).
    ``(demonstrations, the fit's rows, the round's record, fit wall time [s])``."""
    round_seeds = imitation.fresh_seeds(cfg.seed, demos.seeds, icfg.dagger_episodes)
    t_round = time.time()
    actor = imitation.ClonedActor(model.policy, fitter.normalize)
    if icfg.labels == "plans":
        more = imitation.record_plan_demonstrations(r["task"], round_seeds, actor, r["env_id"], r["env_kwargs"],
                                                    r["time_feature"], r["observation_entries"], workers=icfg.workers,
                                                    progress=cfg.progress_bar, teacher_options=icfg.teacher_options)
    else:
        more = imitation.record_dagger_demonstrations(r["task"], round_seeds, icfg.teacher, actor, r["env_id"],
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
    rows = [{**row, "round": k + 1} for row in fitter.fit(demos, cfg.seed + k + 1)]
    fit_s = time.time() - t_fit
    record = {"round": k + 1, "seeds": [round_seeds[0], round_seeds[-1]], "decisions": len(more),
              "clone_successes": flown.get("replay_successes", 0), "label_wall_s": round(label_s, 1)}
    return demos, rows, record, fit_s
