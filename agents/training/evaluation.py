"""Episodes of a policy on a Stable-Baselines3 ``VecEnv``: the evaluations during training.

A model being trained acts on its own training stack (``VecNormalize`` with the running
statistics, the residual wrapper, the time feature): :func:`run_episodes` runs it there with
``evaluate_policy``, one seeded episode at a time, and records the ``info`` histories, from which
:func:`tether_env.tasks.episode_metrics` computes the metrics. The benchmark scores saved agents
through :mod:`tether_env.benchmark` instead (``python -m agents.evaluate``).
"""
from __future__ import annotations

from typing import Any

import numpy as np
from stable_baselines3.common.evaluation import evaluate_policy

from tether_env.benchmark import ZeroPolicy
from tether_env.benchmark.harness import record as _record
from tether_env.tasks import episode_metrics

from ..envs import make_vec_env
from ..residual import make_reference

METRICS = ("J_theta", "J_phi", "J_phi_theta", "J_I", "J_I_total", "max_deflection_m", "offset_rms_m",
           "offset_max_m", "offset_saturated_frac", "return", "steps")


class PerEnvPolicy:
    """Batch adapter: one single-observation policy per vectorised env (e.g. ``ReferencePolicy``)."""

    def __init__(self, policies):
        self.policies = list(policies)
        self.states = [None] * len(self.policies)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(observation)
        starts = np.ones(len(obs), dtype=bool) if episode_start is None else np.asarray(episode_start, dtype=bool)
        out = []
        for i, p in enumerate(self.policies):
            if starts[i]:
                self.states[i] = None
            a, self.states[i] = p.predict(obs[i], state=self.states[i], episode_start=np.array([starts[i]]),
                                          deterministic=deterministic)
            out.append(np.asarray(a, dtype=np.float32).reshape(-1))
        return np.stack(out), None


def _base_venv(venv):
    while hasattr(venv, "venv"):
        venv = venv.venv
    return venv


def run_episodes(policy, venv, seeds, deterministic: bool = True, keep_history: bool = False,
                 task_metrics: bool = False):
    """Run one episode per seed with ``evaluate_policy``; per-episode metric dicts (and histories).

    ``venv`` is a 1-env VecEnv (Monitor-wrapped env inside, ``VecNormalize`` allowed); rewards
    are the raw ones recorded by ``Monitor``. Each episode has ``success`` (the task's
    :class:`~tether_env.tasks.SuccessCriterion`). With ``task_metrics`` the metrics of
    :func:`tether_env.tasks.episode_metrics` (for the env's task) are added, and replace the
    ``J`` values (``J_I`` then of the control current, without a mission current).
    """
    base = _base_venv(venv)
    raw = base.envs[0].unwrapped
    episodes = []
    for seed in seeds:
        hist: dict[str, list] = {}
        state = {"reason": None, "terminated": False}

        def callback(locals_, globals_, hist=hist, state=state):
            if locals_["i"] != 0:
                return
            if not hist:
                _record(base.reset_infos[0], hist)
            info = locals_["info"]
            _record(info, hist)
            if locals_["done"] and "termination_reason" in info:
                state["terminated"] = True
                state["reason"] = info["termination_reason"]

        if hasattr(policy, "states"):
            policy.states = [None] * len(policy.states)
        venv.seed(int(seed))
        rewards, lengths = evaluate_policy(policy, venv, n_eval_episodes=1, deterministic=deterministic,
                                           callback=callback, return_episode_rewards=True, warn=False)
        arrays = {k: np.asarray(v, dtype=float) for k, v in hist.items()}
        m = episode_metrics(arrays, raw.config.task_spec, bool(state["terminated"]))
        m.update({"return": float(rewards[0]), "steps": int(lengths[0]), "failed": bool(state["terminated"]),
                  "termination_reason": state["reason"], "seed": int(seed)})
        if keep_history:
            m["history"] = {k: np.asarray(v) for k, v in hist.items()}
        episodes.append(m)
    return episodes


def summarize(episodes) -> dict[str, Any]:
    """Means with ``_std`` companions, ``failures``, ``successes`` and ``episodes`` counts."""
    out: dict[str, Any] = {}
    for k in METRICS:
        v = np.array([e[k] for e in episodes], dtype=float)
        out[k] = float(v.mean())
        out[k + "_std"] = float(v.std())
    out["failures"] = int(sum(e["failed"] for e in episodes))
    out["successes"] = int(sum(bool(e.get("success")) for e in episodes))
    out["episodes"] = len(episodes)
    out["seeds"] = [e["seed"] for e in episodes]
    reasons = sorted({e["termination_reason"] for e in episodes if e["termination_reason"]})
    if reasons:
        out["termination_reasons"] = reasons
    return out


def reference_venv(env_id: str, env_kwargs: dict, seed: int | None = None):
    return make_vec_env(env_id, 1, env_kwargs, None, seed=seed, subprocess=False)


def evaluate_reference(env_id: str, env_kwargs: dict, seeds, wave_absorbing: bool = True, keep_history=False,
                       task_metrics: bool = False):
    """Episodes of ``baselines.ReferencePolicy`` on the raw environment."""
    venv = reference_venv(env_id, env_kwargs)
    policy = PerEnvPolicy([make_reference(venv.envs[0], wave_absorbing=wave_absorbing)])
    try:
        return run_episodes(policy, venv, seeds, keep_history=keep_history, task_metrics=task_metrics)
    finally:
        venv.close()


def evaluate_zero(env_id: str, env_kwargs: dict, seeds, keep_history=False, task_metrics: bool = False):
    venv = reference_venv(env_id, env_kwargs)
    try:
        return run_episodes(ZeroPolicy(venv.get_attr('config', [0])[0]), venv, seeds, keep_history=keep_history,
                            task_metrics=task_metrics)
    finally:
        venv.close()


def evaluate_agent(agent, seeds, env_kwargs: dict | None = None, keep_history=False, task_metrics: bool = False):
    venv = agent.make_env(env_kwargs)
    try:
        return run_episodes(agent.model, venv, seeds, keep_history=keep_history, task_metrics=task_metrics)
    finally:
        venv.close()
