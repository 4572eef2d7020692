"""Benchmark harness: every policy of a benchmark task against the reference, a zero action and the bound.

    python -m agents.evaluate --list-tasks
    python -m agents.evaluate --task NAME --episodes N [--json FILE] [--markdown FILE] [--plot FILE]
                              [--env-kwargs K=V ...] [--bounds auto|shipped|compute|none]
                              [--backend local|ray] [--address A] [--workers W] [--agent PATH ...]
    python -m agents.evaluate [--agent PATH ...] --episodes N --json FILE      (the agents' own benchmark)

**Task mode** (``--task``, :func:`task_benchmark`). The task's benchmark environment
(``tether_env.tasks.task(NAME).env_kwargs()``, updated by ``--env-kwargs``) on held-out seeds
``HELDOUT_SEED0 + k``; rows:

* ``reference`` -- :class:`baselines.policy.ReferencePolicy` (for ``electrodynamic``: the 1 A
  mission current plus the mission-function current, the total clipped to +-1.75 A);
* ``zero`` -- the zero action (for ``electrodynamic``: the mission current alone);
* ``reference_nominal`` (``robust_stationkeeping`` only) -- the reference on the nominal
  stationkeeping task, same seeds and initial states: the cost rise from nominal to randomized;
* every agent trained for the task (``data/agents/*/config.yaml`` with ``task: NAME`` or
  ``env_kwargs.task == NAME``; default stationkeeping), each scored in its own env kwargs, with
  ``reference_in_<agent>_env`` beside it when those differ from the task's (a note says so);
* ``optimal_rigid`` -- the bound (:func:`baselines.optimal.task_bound`): the best open-loop controls
  of the rigid model from each seed's initial state with full knowledge, read from
  ``data/bounds/bounds_<task>.json`` for the seeds that have one (``--bounds``);
* ``open_loop_optimal_flexible`` -- those controls replayed on the flexible model (information).

Each row: means with ``_std`` companions of :data:`TASK_METRICS` (``J_theta``, ``J_phi``,
``J_phi_theta``, ``J_I`` and the other metrics of :func:`tether_env.tasks.episode_metrics`,
``return``, ``steps``), ``success`` (count), ``failures`` (episodes ended early), ``episodes``,
``env_kwargs``, ``per_seed`` (the primary metric), ``ratio_to_reference`` and ``ratio_to_bound``
(primary metric over the reference's, over the bound's on the seeds the bound has). The JSON is
keyed by policy name (plus ``_benchmark``: task, kwargs, seeds, notes); the Markdown is one table;
the PNG shows the first seed's theta, phi, current, length and deflection per policy. Every
episode and every bound solved on the spot is one job of :func:`tether_env.parallel.run_cases`
(every core, or Ray tasks: the numbers do not depend on the backend).

**Agents' benchmark** (no ``--task``). Without ``--agent`` the agents shipped in
``data/agents/`` are scored. Every policy runs through
:func:`stable_baselines3.common.evaluation.evaluate_policy` (one call per episode so that each
episode starts from a fixed seed), and a step callback records the environment's ``info`` time
histories, from which the physics metrics are computed:

* ``J_theta``, ``J_phi``, ``J_phi_theta``, ``J_I`` -- Eqs. 43-46 (``tether_env.sim.analysis.libration_costs``,
  ``J_I`` with the current in A), over the episode,
* ``max_deflection_m`` -- the largest midpoint distance from the chord,
* ``offset_rms_m``, ``offset_max_m``, ``offset_saturated_frac`` -- attachment offset usage (the
  fraction of steps with a component at the +-10 m limit),
* ``return`` -- the episode return (raw reward), ``steps``, ``failures`` (episodes terminated early).

The reference and zero policies run on the environment configuration of the (first) agent,
so that everything is compared on the same episodes.

Seeds: ``HELDOUT_SEED0 + k`` (``k < episodes``), disjoint from the training seeds (``train.py``
seeds its envs from ``--seed``, default 0, and evaluates during training on ``EVAL_SEED0 + k``);
the shipped bounds are computed on the same held-out seeds.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np

from tether_env.sim.params import DEFAULT_CONTROL_DT
from tether_env.tasks import episode_metrics
from tether_env.provenance import machine_line, stamp_figure

HELDOUT_SEED0 = 1_000_000
EVAL_SEED0 = 10_000
METRICS = ("J_theta", "J_phi", "J_phi_theta", "J_I", "max_deflection_m", "offset_rms_m", "offset_max_m",
           "offset_saturated_frac", "return", "steps")
TABLE_COLUMNS = (("J_theta", "J_theta"), ("J_phi", "J_phi"), ("J_phi_theta", "J_theta+J_phi"), ("J_I", "J_I [A^2]"),
                 ("max_deflection_m", "max defl. [m]"), ("offset_rms_m", "offset rms [m]"),
                 ("offset_saturated_frac", "offset sat."), ("return", "return"))


# -------------------------------------------------------------------------------------------------
# policies that are not SB3 models
# -------------------------------------------------------------------------------------------------
class ZeroPolicy:
    """Always the zero action (no current, equilibrium tension, attachment at rest)."""

    def __init__(self, action_space):
        self.shape = action_space.shape

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(observation)
        if obs.ndim == 2:
            return np.zeros((obs.shape[0],) + self.shape, dtype=np.float32), state
        return np.zeros(self.shape, dtype=np.float32), state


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


# -------------------------------------------------------------------------------------------------
# harness
# -------------------------------------------------------------------------------------------------
def _base_venv(venv):
    while hasattr(venv, "venv"):
        venv = venv.venv
    return venv


def _record(info, hist):
    for k in ("time_s", "theta", "phi", "current", "length", "tension"):
        hist.setdefault(k, []).append(float(info[k]))
    if "control_current" in info:
        hist.setdefault("control_current", []).append(float(info["control_current"]))
    hist.setdefault("deflection", []).append(np.asarray(info["deflection"], dtype=float).copy())
    hist.setdefault("offset", []).append(np.asarray(info["offset"], dtype=float).copy())
    if "impulse" in info:
        hist.setdefault("impulse", []).append(np.asarray(info["impulse"], dtype=float).copy())


def run_episodes(policy, venv, seeds, deterministic: bool = True, keep_history: bool = False,
                 task_metrics: bool = False):
    """Run one episode per seed with ``evaluate_policy``; per-episode metric dicts (and histories).

    ``venv`` is a 1-env VecEnv (Monitor-wrapped env inside, ``VecNormalize`` allowed); rewards
    are the raw ones recorded by ``Monitor``. Each episode has ``success`` (the task's
    :class:`~tether_env.tasks.SuccessCriterion`). With ``task_metrics`` the metrics of
    :func:`tether_env.tasks.episode_metrics` (for the env's task) are added, and replace the
    ``J`` values (``J_I`` then of the control current, without a mission current).
    """
    from stable_baselines3.common.evaluation import evaluate_policy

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
    from .envs import make_vec_env

    return make_vec_env(env_id, 1, env_kwargs, None, seed=seed, subprocess=False)


def evaluate_reference(env_id: str, env_kwargs: dict, seeds, wave_absorbing: bool = True, keep_history=False,
                       task_metrics: bool = False):
    """Episodes of ``baselines.ReferencePolicy`` on the raw environment."""
    from .residual import make_reference

    venv = reference_venv(env_id, env_kwargs)
    policy = PerEnvPolicy([make_reference(venv.envs[0], wave_absorbing=wave_absorbing)])
    try:
        return run_episodes(policy, venv, seeds, keep_history=keep_history, task_metrics=task_metrics)
    finally:
        venv.close()


def evaluate_zero(env_id: str, env_kwargs: dict, seeds, keep_history=False, task_metrics: bool = False):
    venv = reference_venv(env_id, env_kwargs)
    try:
        return run_episodes(ZeroPolicy(venv.action_space), venv, seeds, keep_history=keep_history,
                            task_metrics=task_metrics)
    finally:
        venv.close()


def evaluate_agent(agent, seeds, env_kwargs: dict | None = None, keep_history=False, task_metrics: bool = False):
    venv = agent.make_env(env_kwargs)
    try:
        return run_episodes(agent.model, venv, seeds, keep_history=keep_history, task_metrics=task_metrics)
    finally:
        venv.close()


@dataclass(frozen=True)
class EpisodeJob:
    """One seeded episode of one policy: the unit of work a backend runs (picklable).

    ``kind`` is ``"agent"`` (``payload``: run directory or model zip), ``"reference"``
    (``payload``: wave absorption on or off), ``"baseline"`` (``payload``: a name of
    :data:`agents.residual.BASES`, or ``(name, {gain: value})`` for other gains; task benchmark
    only) or ``"zero"``.
    """

    name: str
    kind: str
    payload: Any
    env_id: str
    env_kwargs: dict
    seed: int
    keep_history: bool = False
    task_metrics: bool = False


_LOADED: dict[str, Any] = {}  # agents already loaded in this worker process, by path


def _one_torch_thread():
    """One torch thread per worker: the workers already use every core (and a small MLP gains nothing)."""
    try:
        import torch
    except ImportError:  # pragma: no cover - SB3 needs torch
        return
    torch.set_num_threads(1)


def _agent_predictor(model):
    """``predict(obs_batch) -> actions`` doing what ``model.predict(obs, deterministic=True)`` does
    (SB3's ``BasePolicy.predict``), with the policy put in evaluation mode once instead of every step."""
    import torch as th
    from gymnasium import spaces

    policy = model.policy
    policy.set_training_mode(False)
    space = policy.action_space

    def predict(obs):
        obs_tensor, _ = policy.obs_to_tensor(obs)
        with th.no_grad():
            actions = policy._predict(obs_tensor, deterministic=True)
        actions = actions.cpu().numpy().reshape((-1, *space.shape))
        if isinstance(space, spaces.Box):
            actions = policy.unscale_action(actions) if policy.squash_output else np.clip(actions, space.low,
                                                                                          space.high)
        return actions

    return predict


def run_direct(job: EpisodeJob) -> dict:
    """One episode of ``job`` stepped directly on its gym env (the task benchmark's path).

    The same environment stack as :func:`run_episodes` (the agent's ``Monitor``, residual wrapper
    and frozen ``VecNormalize`` statistics; the reference and zero policies on the Monitor-wrapped
    env), the same seed, observations and actions, hence the same numbers (``tests/test_evaluate.py``
    compares the two), without ``evaluate_policy``'s per-step copies and mode switches.
    Returns the metrics of :func:`run_episodes` with ``task_metrics``.
    """
    if job.kind == "agent":
        from stable_baselines3.common.vec_env import VecNormalize

        from .io import load_agent

        agent = _LOADED.get(job.payload)
        if agent is None:
            _one_torch_thread()
            agent = _LOADED[job.payload] = load_agent(job.payload)
        venv = agent.make_env(job.env_kwargs)
        norm = venv if isinstance(venv, VecNormalize) else None
        predict = _agent_predictor(agent.model)

        def act(obs):
            batch = obs[None]
            return predict(norm.normalize_obs(batch) if norm is not None else batch)[0]
    elif job.kind in ("reference", "zero", "baseline"):
        venv = reference_venv(job.env_id, job.env_kwargs)
        if job.kind in ("baseline", "reference"):
            from .residual import make_reference

            if job.kind == "baseline":  # payload: a base name, or (name, {gain: value})
                base, gains = (job.payload, {}) if isinstance(job.payload, str) else job.payload
                law = make_reference(venv.envs[0], base=base, **dict(gains))
            else:
                law = make_reference(venv.envs[0], wave_absorbing=bool(job.payload))

            def act(obs):
                return law.predict(obs)[0]
        else:
            zero = np.zeros(venv.action_space.shape, dtype=np.float32)

            def act(obs):
                return zero
    else:
        raise ValueError(f"job kind must be 'agent', 'reference', 'baseline' or 'zero', got {job.kind!r}")
    env = _base_venv(venv).envs[0]
    try:
        raw = env.unwrapped
        obs, info = env.reset(seed=int(job.seed))
        hist: dict[str, list] = {}
        _record(info, hist)
        total, steps, terminated, truncated, reason = 0.0, 0, False, False, None
        while not (terminated or truncated):
            obs, r, terminated, truncated, info = env.step(act(obs))
            total += float(r)
            steps += 1
            _record(info, hist)
        if terminated:
            reason = info.get("termination_reason")
        arrays = {k: np.asarray(v, dtype=float) for k, v in hist.items()}
        m = episode_metrics(arrays, raw.config.task_spec, bool(terminated))
        m.update({"return": total, "steps": steps, "failed": bool(terminated), "termination_reason": reason,
                  "seed": int(job.seed)})
        if job.keep_history:
            m["history"] = arrays
        return m
    finally:
        venv.close()


def run_job(job: EpisodeJob) -> dict:
    """The metrics of one :class:`EpisodeJob` (in whatever process runs it); jobs with ``task_metrics``
    run through :func:`run_direct`."""
    import warnings as _w

    import tether_env  # noqa: F401  (registers the id in a fresh worker)

    with _w.catch_warnings():
        _w.simplefilter("ignore")
        if job.task_metrics:
            return run_direct(job)
        tm = job.task_metrics
        if job.kind == "agent":
            from .io import load_agent

            agent = _LOADED.get(job.payload)
            if agent is None:
                _one_torch_thread()
                agent = _LOADED[job.payload] = load_agent(job.payload)
            eps = evaluate_agent(agent, [job.seed], job.env_kwargs, keep_history=job.keep_history, task_metrics=tm)
        elif job.kind == "reference":
            eps = evaluate_reference(job.env_id, job.env_kwargs, [job.seed], bool(job.payload),
                                     keep_history=job.keep_history, task_metrics=tm)
        elif job.kind == "zero":
            eps = evaluate_zero(job.env_id, job.env_kwargs, [job.seed], keep_history=job.keep_history,
                                task_metrics=tm)
        else:
            raise ValueError(f"job kind must be 'agent', 'reference' or 'zero', got {job.kind!r}")
    return eps[0]


# -------------------------------------------------------------------------------------------------
# outputs
# -------------------------------------------------------------------------------------------------
def _fmt(x):
    if x == 0 or not math.isfinite(x):
        return f"{x:g}"
    a = abs(x)
    if a >= 1000 or a < 1e-3:
        return f"{x:.3e}"
    return f"{x:.4g}"


def markdown_table(results: dict[str, dict]) -> str:
    head = "| policy | " + " | ".join(c[1] for c in TABLE_COLUMNS) + " | failures |"
    sep = "|---" * (len(TABLE_COLUMNS) + 2) + "|"
    rows = [head, sep]
    for name, r in results.items():
        cells = [f"{_fmt(r[k])} ± {_fmt(r[k + '_std'])}" for k, _ in TABLE_COLUMNS]
        rows.append(f"| {name} | " + " | ".join(cells) + f" | {r['failures']}/{r['episodes']} |")
    return "\n".join(rows)


def verdict(results: dict[str, dict], agent_names) -> list[str]:
    """Per agent and reference row: does it beat it (J_theta+J_phi lower, J_I not higher, no failure)?"""
    lines = []
    for ref_name in ("reference", "reference_control_dt_1s"):
        if ref_name in results:
            lines += _verdict_against(results, agent_names, ref_name)
    return lines


def _verdict_against(results, agent_names, ref_name):
    ref = results[ref_name]
    lines = []
    for n in agent_names:
        r = results[n]
        better = r["J_phi_theta"] < ref["J_phi_theta"]
        cheaper = r["J_I"] <= ref["J_I"]
        ok = r["failures"] == 0
        goal = better and cheaper and ok
        lines.append(f"{n}: J_theta+J_phi {r['J_phi_theta']:.5g} vs {ref_name} {ref['J_phi_theta']:.5g} "
                     f"({100 * (r['J_phi_theta'] / ref['J_phi_theta'] - 1):+.1f} %), J_I {r['J_I']:.5g} vs "
                     f"{ref['J_I']:.5g} ({100 * (r['J_I'] / ref['J_I'] - 1):+.1f} %), failures {r['failures']}"
                     f" -> goal {'MET' if goal else 'NOT met'}")
    return lines


def plot_histories(histories: dict[str, dict], omega: float, path: str, title: str = ""):
    """Time histories of one episode for each policy: theta, phi, current, deflection, offset."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(5, 1, figsize=(9, 11), sharex=True)
    for name, h in histories.items():
        tau = np.asarray(h["time_s"]) * omega
        axes[0].plot(tau, np.degrees(h["theta"]), label=name, lw=1)
        axes[1].plot(tau, np.degrees(h["phi"]), lw=1)
        axes[2].plot(tau, h["current"], lw=0.8)
        d = np.asarray(h["deflection"])
        axes[3].plot(tau, np.hypot(d[:, 0], d[:, 1]), lw=1)
        o = np.asarray(h["offset"])
        axes[4].plot(tau, np.hypot(o[:, 0], o[:, 1]), lw=1)
    for ax, lab in zip(axes, ("theta [deg]", "phi [deg]", "current [A]", "midpoint defl. [m]", "|offset| [m]")):
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("w t [rad]")
    axes[0].legend(loc="upper right", fontsize=8)
    if title:
        axes[0].set_title(title)
    stamp_figure(fig)
    fig.savefig(path, dpi=90)
    plt.close(fig)


# -------------------------------------------------------------------------------------------------
# the task benchmark (--task NAME)
# -------------------------------------------------------------------------------------------------
TASK_METRICS = ("J_theta", "J_phi", "J_phi_theta", "J_I", "max_angle_deg", "final_angle_deg", "max_deflection_m",
                "final_length_m", "time_to_target_rad", "drag_impulse_Ns", "return", "steps")
METRIC_LABELS = {"J_phi_theta": "J_theta+J_phi", "drag_impulse_Ns": "drag impulse [N s]",
                 "time_to_target_rad": "time to target [rad]", "J_I": "J_I [A^2 rad]"}
POLICY_DESCRIPTIONS = {
    "reference": "the paper's controller (baselines.ReferencePolicy): mission-function current (and tension), "
                 "the wave-absorbing law inside the step",
    "zero": "zero action: no control current (the mission current alone where there is one), the reel at the "
            "equilibrium tension",
    "reference_nominal": "the reference on the nominal task (stationkeeping), same seeds: the randomized task's "
                         "cost rise is measured against it",
    "open_loop_optimal_flexible": "the bound's controls replayed on the flexible model (the reel's length "
                                  "tracked): what the tether's flexibility does to them (information, not a bound)",
    "swing_retrieval": "baselines.swing_retrieval.SwingRetrievalPolicy: the in-plane swing held at 0.6 rad by the "
                       "reel rate, reeled in at the out-of-plane turning points and out at mid-swing, a libration-"
                       "damping current (gains chosen on tuning seeds 10000-10015)",
    "receding_horizon": "baselines.receding_horizon.RecedingHorizonRetrieval: the rigid model's calm retrieval "
                        "plan (at the target by 15 rad, |theta|, |phi| <= 40 deg) re-solved from the observed "
                        "state every 300 s and flown with a length feedback (options set on tuning seeds "
                        "20000-20009)",
}
TASK_BASELINES = {"retrieval": ("swing_retrieval", "receding_horizon")}  # hand-made laws scored beside the reference, by task


def task_agents(task_name: str, paths=None) -> list[tuple[str, str, dict]]:
    """``(name, path, env kwargs)`` of the agents trained for ``task_name`` (``config.yaml``: ``task``, or
    ``env_kwargs["task"]``, default stationkeeping) among ``paths`` (``None``: the shipped agents;
    ``[]``: none). The configuration is read without unpickling anything."""
    from tether_env.tasks import task as get_task

    from .io import _resolve, read_config, shipped_agents

    want = get_task(task_name).name
    out = []
    for path in (shipped_agents() if paths is None else paths):
        run_dir, _ = _resolve(path)
        cfg = read_config(run_dir)
        kw = dict(cfg.get("env_kwargs") or {})
        try:
            t = get_task(cfg.get("task") or kw.get("task") or "stationkeeping").name
        except ValueError:
            continue
        if t == want:
            out.append((cfg.get("name") or os.path.basename(os.path.normpath(run_dir)), path, kw))
    return out


def _kwarg_default(key: str):
    """The environment's default of env kwarg ``key`` (an ``EnvConfig`` or ``TetherParams`` field)."""
    import dataclasses

    from tether_env.env.config import EnvConfig
    from tether_env.sim.params import TetherParams

    for cls in (EnvConfig, TetherParams):
        for f in dataclasses.fields(cls):
            if f.name == key:
                if f.default is not dataclasses.MISSING:
                    return f.default
                if f.default_factory is not dataclasses.MISSING:
                    return f.default_factory()
    raise KeyError(f"env kwarg {key!r} has no default")


def _nominal_kwargs(agent_kw: dict, robust_kw: dict, overrides: dict) -> dict:
    """An agent's env kwargs on the nominal task (stationkeeping): what the robust task's benchmark
    kwargs add (randomization, tilted dipole, sensor noise, current lag) set back to the defaults
    (the agent's loader merges kwargs into its own, so leaving them out would keep them)."""
    from tether_env.tasks import task as get_task

    nominal = get_task("stationkeeping").env_kwargs(**overrides)
    out = {**agent_kw, **nominal}
    for key in set(robust_kw) - set(nominal):
        out[key] = _kwarg_default(key)
    return out


def _canonical_kwargs(kw: dict) -> dict:
    """Env kwargs as the environment resolves them (``task`` included, tuples as lists): comparable."""
    from tether_env.tasks import task as get_task

    kw = dict(kw)
    kw["task"] = get_task(kw.get("task", "stationkeeping")).name
    return json.loads(json.dumps(kw, sort_keys=True))


def summarize_task(episodes, primary: str) -> dict[str, Any]:
    """Means with ``_std`` companions of :data:`TASK_METRICS` (over the episodes that have a value),
    ``success`` (count), ``failures`` (episodes ended early), ``episodes``, ``seeds`` and the
    primary metric per seed."""
    out: dict[str, Any] = {}
    for k in TASK_METRICS:
        v = np.array([e[k] for e in episodes if e.get(k) is not None], dtype=float)
        if len(v):
            out[k] = float(v.mean())
            out[k + "_std"] = float(v.std())
            if len(v) < len(episodes):
                out[k + "_count"] = int(len(v))
    out["success"] = int(sum(bool(e.get("success")) for e in episodes))
    out["failures"] = int(sum(bool(e.get("failed")) for e in episodes))
    out["episodes"] = len(episodes)
    out["seeds"] = [int(e["seed"]) for e in episodes]
    out["per_seed"] = {str(e["seed"]): e.get(primary) for e in episodes}
    reasons: dict[str, int] = {}
    for e in episodes:
        r = e.get("termination_reason") or e.get("success_reason")
        if r:
            r = str(r).split(":")[0]
            reasons[r] = reasons.get(r, 0) + 1
    if reasons:
        out["why_not_success"] = reasons
    return out


def _bound_rows(data: dict | None, seeds, primary: str) -> tuple[dict, dict, list[str]]:
    """The bound's row and the flexible replay's row from bound records per seed; notes."""
    notes = []
    if not data:
        return {}, {}, notes
    recs, flex = [], []
    for s in seeds:
        r = data.get(str(s))
        if r is None or "metrics" not in r or r["metrics"].get(primary) is None or not r.get("feasible", True):
            continue
        m = dict(r["metrics"])
        if primary == "time_to_target_rad":  # the minimum-time bound ends at the target: no whole-episode costs
            m.pop("J_I", None)
        recs.append({**m, "seed": s, "failed": False})
        if "flexible_open_loop" in r:
            f = dict(r["flexible_open_loop"])
            f.setdefault("success", False)
            flex.append({**f, "seed": s, "failed": bool(f.get("terminated", False)) or f.get("success_reason") ==
                         "the episode ended early"})
    rows = {}
    if recs:
        rows["bound"] = summarize_task(recs, primary)
    if flex:
        rows["flexible"] = summarize_task(flex, primary)
    missing = len(seeds) - len(recs)
    if missing:
        notes.append(f"the bound exists for {len(recs)} of the {len(seeds)} seeds (the others: not computed or "
                     f"no feasible solution); its ratios use those seeds only")
    return rows, {str(r["seed"]): r for r in recs}, notes


def seed_groups(rows: dict, agent_names, primary: str) -> dict:
    """Agents named ``<base>_s<k>`` (the training seeds of one configuration), grouped by ``<base>``
    when there are at least two: the mean of their per-agent means of ``primary`` and of their
    ratios, each with the 95 % half-width across seeds (:func:`agents.curves.seed_interval`)."""
    import re

    from .curves import seed_interval

    by: dict[str, list[str]] = {}
    for name in agent_names:
        m = re.fullmatch(r"(.+)_s(\d+)", name)
        if m:
            by.setdefault(m.group(1), []).append(name)
    out = {}
    for base, names in by.items():
        if len(names) < 2:
            continue
        mean, half = seed_interval([rows[n][primary] for n in names])
        g = {"agents": names, "mean": mean, "half_width_95": half,
             "failures": int(sum(rows[n]["failures"] for n in names)),
             "success": int(sum(rows[n].get("success", 0) for n in names)),
             "episodes": int(sum(rows[n]["episodes"] for n in names))}
        for k in ("ratio_to_reference", "ratio_to_bound"):
            vals = [rows[n].get(k) for n in names]
            if all(v is not None for v in vals):
                m, h = seed_interval(vals)
                g[k] = {"mean": m, "half_width_95": h}
        out[base] = g
    return out


def rise_difference(agent, agent_nominal, reference, reference_nominal, resamples: int = 10000,
                    seed: int = 0) -> tuple[float, float, float]:
    """How much more an agent's cost rises from the nominal task to the randomized one than the
    reference's: ``mean(agent) / mean(agent_nominal) - mean(reference) / mean(reference_nominal)``
    over the seeds (four per-seed arrays of the primary metric, the same seeds in the same order),
    and its paired bootstrap 95 % interval: the seeds are resampled together, since the four
    costs of one seed share its initial state and drawn system (percentile interval, Efron and
    Tibshirani 1993, ch. 13). Returns ``(difference, low, high)``; a fixed ``seed`` makes it
    reproducible."""
    x = [np.asarray(v, dtype=float) for v in (agent, agent_nominal, reference, reference_nominal)]
    n = x[0].size
    if n < 2 or any(v.shape != (n,) for v in x):
        raise ValueError(f"rise_difference needs four per-seed arrays of one length >= 2, got shapes "
                         f"{[v.shape for v in x]}")
    if resamples < 100:
        raise ValueError(f"resamples must be >= 100, got {resamples}")

    def diff(a, an, r, rn):
        return a.mean(-1) / an.mean(-1) - r.mean(-1) / rn.mean(-1)

    picks = np.random.default_rng(seed).integers(0, n, size=(resamples, n))
    boot = diff(*(v[picks] for v in x))
    return float(diff(*x)), float(np.percentile(boot, 2.5)), float(np.percentile(boot, 97.5))


def _ratio_on_common_seeds(row: dict, base: dict) -> float | None:
    """Mean primary metric of ``row`` over that of ``base``, both on the seeds they share (the bound
    may exist for fewer seeds than the policies ran)."""
    common = [s for s in base["per_seed"] if row["per_seed"].get(s) is not None and base["per_seed"][s] is not None]
    if not common:
        return None
    den = np.mean([base["per_seed"][s] for s in common])
    return float(np.mean([row["per_seed"][s] for s in common]) / den) if den else None


def _harness_job(item):
    """One unit of the task benchmark: an :class:`EpisodeJob`, or ``("bound", task, seed, kwargs)``."""
    if isinstance(item, EpisodeJob):
        return run_job(item)
    from baselines.optimal import _bound_job

    return _bound_job(item[1:])


def task_benchmark(name: str, episodes: int, seed0: int = HELDOUT_SEED0, overrides: dict | None = None,
                   agent_paths=None, bounds: str = "auto", backend: str = "local", workers: int | None = None,
                   address: str | None = None, progress: bool = True, baselines: bool = True) -> dict:
    """Score every policy of task ``name`` on held-out seeds ``seed0 + k`` (``k < episodes``).

    Rows: ``reference``, ``zero``, ``reference_nominal`` (robust_stationkeeping only), the task's
    hand-made baselines (:data:`TASK_BASELINES`: ``swing_retrieval`` on the retrieval task), the agents
    trained for the task (each in its own env kwargs; ``reference_in_<agent>_env`` beside it when
    those differ from the task's), ``optimal_rigid`` (the bound, :func:`baselines.optimal.task_bound`)
    and ``open_loop_optimal_flexible``. ``bounds``: ``"shipped"`` (``data/bounds``, for the seeds
    it has, when its env kwargs are the run's), ``"compute"`` (solved now), ``"auto"`` (shipped if
    they apply, else computed), ``"none"``. ``baselines=False`` leaves the hand-made baselines out
    (the receding-horizon controller's episodes take minutes each): for scoring agents on tuning
    seeds beside the reference.

    Returns ``{"task", "env_kwargs", "primary_metric", "maximize", "seeds", "policies": {name: row},
    "notes", "histories", "wall_s"}``; a row holds the means and ``_std`` of :data:`TASK_METRICS`,
    ``success``, ``failures``, ``episodes``, ``env_kwargs``, ``ratio_to_reference``, ``ratio_to_bound``.
    """
    import time

    from baselines.optimal import BOUND_NAME, bound_data_path, load_bounds
    from tether_env.env import prebuild_cache
    from tether_env.parallel import run_cases
    from tether_env.tasks import benchmark_tasks
    from tether_env.tasks import task as get_task

    if bounds not in ("auto", "shipped", "compute", "none"):
        raise ValueError(f"bounds must be 'auto', 'shipped', 'compute' or 'none', got {bounds!r}")
    t0 = time.perf_counter()
    try:
        spec = get_task(name)
    except ValueError:
        spec = None
    if spec is None or spec.name not in benchmark_tasks():
        raise ValueError(f"unknown benchmark task {name!r}; the benchmark tasks are: {', '.join(benchmark_tasks())}")
    overrides = dict(overrides or {})
    env_kwargs = spec.env_kwargs(**overrides)
    seeds = [seed0 + k for k in range(episodes)]
    primary = spec.primary_metric
    env_id = "TetherLibration-v0"
    notes: list[str] = []
    policies = [("reference", "reference", True, env_kwargs), ("zero", "zero", None, env_kwargs)]
    if spec.name == "robust_stationkeeping":
        policies.append(("reference_nominal", "reference", True, get_task("stationkeeping").env_kwargs(**overrides)))
    if baselines:
        policies += [(b, "baseline", b, env_kwargs) for b in TASK_BASELINES.get(spec.name, ())]
    agent_rows = []
    nominal_of = {}  # robust task: agent row -> the row of the same agent on the nominal task
    for aname, path, akw in task_agents(spec.name, agent_paths):
        kw = {**akw, **overrides}
        n = aname
        while n in [p[0] for p in policies]:
            n += "_2"
        policies.append((n, "agent", path, kw))
        same = _canonical_kwargs(kw) == _canonical_kwargs(env_kwargs)
        agent_rows.append((n, same))
        if same and spec.name == "robust_stationkeeping":
            # the agent on the nominal task too: its own cost rise, against the reference's
            nominal_of[n] = f"{n}_nominal"
            policies.append((nominal_of[n], "agent", path, _nominal_kwargs(kw, env_kwargs, overrides)))
        if not same:
            policies.append((f"reference_in_{n}_env", "reference", True, kw))
            notes.append(f"{n} was trained with env kwargs {json.dumps(akw)}, not the task's benchmark kwargs: it is "
                         f"scored in its own (with the overrides), next to reference_in_{n}_env, the reference "
                         f"policy in the same env; its ratio to the bound is not defined")
    items: list[Any] = [EpisodeJob(pn, kind, payload, env_id, kw, seed, keep_history=(k == 0), task_metrics=True)
                        for pn, kind, payload, kw in policies for k, seed in enumerate(seeds)]
    shipped = None
    if bounds in ("auto", "shipped"):
        shipped = load_bounds(spec.name)
        if shipped is not None and shipped.get("env_kwargs") != json.loads(json.dumps(env_kwargs)):
            notes.append(f"the shipped bounds ({os.path.relpath(bound_data_path(spec.name))}) are for the task's "
                         f"benchmark kwargs {json.dumps(shipped.get('env_kwargs'))}, not these")
            shipped = None
    bound_recs: dict = {}
    to_compute = []
    if shipped is not None:
        bound_recs = {s: r for s, r in shipped["seeds"].items() if int(s) in seeds}
    if bounds == "compute" or (bounds == "auto" and shipped is None):
        to_compute = [s for s in seeds if str(s) not in bound_recs]
        items += [("bound", spec.name, s, {"overrides": overrides}) for s in to_compute]
    try:
        results = run_cases(_harness_job, items, prepare=prebuild_cache, backend=backend, workers=workers, address=address,
                            progress=progress, desc=f"{spec.name} episodes and bounds")
    except (ConnectionError, ImportError):
        raise
    episodes_by: dict[str, list] = {}
    for item, res in zip(items, results):
        if isinstance(item, EpisodeJob):
            episodes_by.setdefault(item.name, []).append(res)
        else:
            bound_recs[str(res["seed"])] = res
    rows: dict[str, dict] = {}
    histories: dict[str, dict] = {}
    for pn, kind, payload, kw in policies:
        eps = episodes_by[pn]
        rows[pn] = summarize_task(eps, primary)
        rows[pn]["env_kwargs"] = json.loads(json.dumps(kw))
        if pn in nominal_of.values():
            desc = "that agent on the nominal task (stationkeeping), same seeds"
        else:
            desc = POLICY_DESCRIPTIONS.get(pn, "trained agent" if kind == "agent" else
                                           "the reference policy in that agent's env kwargs")
        rows[pn]["description"] = desc
        histories[pn] = eps[0].get("history")
    brows, brecs, bnotes = _bound_rows(bound_recs, seeds, primary)
    notes += bnotes
    if "bound" in brows:
        rows[BOUND_NAME] = {**brows["bound"], "env_kwargs": json.loads(json.dumps(env_kwargs)),
                            "description": "the bound: the best open-loop controls of the rigid model from each "
                                           "seed's initial state, with full knowledge (baselines.optimal.task_bound)",
                            "source": "shipped" if shipped is not None and not to_compute else "computed"}
        h = bound_recs.get(str(seeds[0]), {}).get("history")
        if h:
            histories[BOUND_NAME] = {k: np.asarray(v, dtype=float) for k, v in h.items()}
    if "flexible" in brows:
        rows["open_loop_optimal_flexible"] = {**brows["flexible"], "env_kwargs": json.loads(json.dumps(env_kwargs)),
                                              "description": POLICY_DESCRIPTIONS["open_loop_optimal_flexible"]}
    # checks of the bound against this run's reference, seed by seed
    ref_seed = {str(e["seed"]): e for e in episodes_by["reference"]}
    stale, worse = [], []
    sign = -1.0 if spec.maximize else 1.0
    for s, r in brecs.items():
        e = ref_seed.get(s)
        rec = bound_recs[s]
        if e is None:
            continue
        stored = rec.get("reference", {})
        for k in (primary, "J_I"):
            a, b = stored.get(k), e.get(k)
            if a is not None and b is not None and abs(a - b) > 1e-9 * max(abs(a), abs(b), 1e-12):
                stale.append(s)
                break
        if e.get(primary) is not None and sign * (r[primary] - e[primary]) > 0:
            worse.append(s)
    if stale:
        notes.append(f"WARNING: on {len(stale)} seeds the reference's {primary} or J_I differs from the one the "
                     f"bounds were computed with: the environment changed since; recompute them "
                     f"(python -m baselines.optimal --task {spec.name} --seeds {len(seeds)})")
    if worse:
        notes.append(f"on {len(worse)} seeds the bound is worse than the reference ({', '.join(worse)})")
    elif brecs:
        notes.append(f"the bound is at least as good as the reference on every one of its {len(brecs)} seeds")
    # ratios
    ref = rows["reference"]
    bound = rows.get(BOUND_NAME)
    same_env = {pn for pn, _, _, kw in policies if _canonical_kwargs(kw) == _canonical_kwargs(env_kwargs)}
    same_env |= {BOUND_NAME, "open_loop_optimal_flexible"}
    for pn, row in rows.items():
        if row.get(primary) is None:
            continue
        base = ref
        for an, same in agent_rows:
            if pn == an and not same:
                base = rows[f"reference_in_{an}_env"]
        if pn.startswith("reference_in_"):
            base = None
        if pn in nominal_of.values():
            base = rows.get("reference_nominal")
        row["ratio_to_reference"] = _ratio_on_common_seeds(row, base) if base and base.get(primary) else None
        row["ratio_to_bound"] = None
        if bound is not None and pn in same_env:
            row["ratio_to_bound"] = _ratio_on_common_seeds(row, bound)
    groups = seed_groups(rows, [an for an, _ in agent_rows], primary)
    for g, v in groups.items():
        parts = [f"{METRIC_LABELS.get(primary, primary)} {_fmt(v['mean'])} ± {_fmt(v['half_width_95'])}"]
        for k in ("ratio_to_reference", "ratio_to_bound"):
            if v.get(k) is not None:
                parts.append(f"{v[k]['mean']:.3f} ± {v[k]['half_width_95']:.3f} × the {k.split('_')[-1]}")
        notes.append(f"{g} ({len(v['agents'])} training seeds, mean ± 95 % interval across seeds): "
                     + ", ".join(parts) + f"; success {v['success']} and failures {v['failures']} of {v['episodes']} "
                 "episodes")
    derived = {}
    if groups:
        derived["seed_groups"] = groups
    if "reference_nominal" in rows and rows["reference_nominal"].get(primary):
        rise = rows["reference"][primary] / rows["reference_nominal"][primary] - 1.0
        derived["reference_cost_rise_nominal_to_randomized"] = rise
        notes.append(f"the reference's {primary} rises by {100 * rise:+.1f} % from the nominal task to the "
                     f"randomized one (same seeds and initial states)")
        rises = {an: rows[an][primary] / rows[nom][primary] - 1.0 for an, nom in nominal_of.items()
                 if rows[an].get(primary) and rows[nom].get(primary)}
        if rises:
            from .curves import seed_interval

            derived["agent_cost_rise_nominal_to_randomized"] = rises
            notes.append("the agents' " + primary + " rises from the nominal task to the randomized one by "
                         + ", ".join(f"{100 * v:+.1f} % ({an})" for an, v in rises.items())
                         + f" (the reference's: {100 * rise:+.1f} %)")
            differences = {}
            for an, nom in nominal_of.items():
                common = [k for k in rows["reference"]["per_seed"]
                          if all(rows[p]["per_seed"].get(k) is not None for p in (an, nom, "reference", "reference_nominal"))]
                if an in rises and len(common) >= 2:
                    d, lo, hi = rise_difference(*([rows[p]["per_seed"][k] for k in common]
                                                  for p in (an, nom, "reference", "reference_nominal")))
                    differences[an] = {"difference": d, "low_95": lo, "high_95": hi, "seeds": len(common)}
            if differences:
                derived["cost_rise_difference_to_reference"] = differences
                notes.append("each agent's rise minus the reference's, with its paired bootstrap 95 % interval over "
                             "the seeds: " + ", ".join(f"{100 * v['difference']:+.2f} points [{100 * v['low_95']:+.2f}, "
                                                      f"{100 * v['high_95']:+.2f}] ({an})"
                                                      for an, v in differences.items()))
            for g, v in groups.items():
                vals = [rises[an] for an in v["agents"] if an in rises]
                if len(vals) == len(v["agents"]):
                    m, h = seed_interval(vals)
                    v["cost_rise_nominal_to_randomized"] = {"mean": m, "half_width_95": h}
                    notes.append(f"{g}: cost rise {100 * m:+.1f} ± {100 * h:.1f} % across its training seeds "
                                 f"(95 % interval; the reference's {100 * rise:+.1f} %)")
    if spec.name == "electrodynamic":
        notes.append("zero = the 1 A mission current alone; reference = the mission current plus the "
                     "mission-function current, the total clipped to +-1.75 A (so the reachable total current "
                     "is -0.75..1.75 A)")
    return {"task": spec.name, "description": spec.description, "env_kwargs": json.loads(json.dumps(env_kwargs)),
            "primary_metric": primary, "maximize": spec.maximize, "success_criterion": _criterion_text(spec),
            "seeds": seeds, "policies": rows, "derived": derived, "notes": notes, "histories": histories,
            "wall_s": time.perf_counter() - t0, "backend": backend, "workers": workers,
            "machine": machine_line() if backend == "local" else f"Ray ({address or 'local instance'})"}


def _criterion_text(spec) -> str:
    s = spec.success
    parts = []
    if s.length_tolerance_m is not None:
        when = f"by w t = {s.reach_by_rad:g} rad" if s.reach_by_rad is not None else "at the end"
        parts.append(f"length within {s.length_tolerance_m:g} m of {spec.target_length / 1000:g} km {when}")
    if s.max_angle_deg is not None:
        parts.append(f"|theta|, |phi| <= {s.max_angle_deg:g} deg throughout")
    if s.final_angle_deg is not None:
        parts.append(f"<= {s.final_angle_deg:g} deg at the end")
    if s.max_deflection_m is not None:
        parts.append(f"midpoint deflection <= {s.max_deflection_m:g} m")
    return "; ".join(parts) + "; no early termination"


def task_markdown(res: dict) -> str:
    """One Markdown table of a :func:`task_benchmark` result, with its notes."""
    from baselines.optimal import BOUND_NAME

    primary = res["primary_metric"]
    plabel = METRIC_LABELS.get(primary, primary)
    arrow = "higher is better" if res["maximize"] else "lower is better"
    n = len(res["seeds"])
    lines = [f"### {res['task']}", "",
             f"{res['description']}. Primary metric: **{plabel}** ({arrow}); success: {res['success_criterion']}. "
             f"{n} {'held-out' if res['seeds'][0] >= HELDOUT_SEED0 else 'tuning'} episodes (seeds "
             f"{res['seeds'][0]}..{res['seeds'][-1]}), mean ± std; env kwargs "
             f"`{json.dumps(res['env_kwargs'])}`.", ""]
    cols = [(primary, plabel)] + [(k, METRIC_LABELS.get(k, k)) for k in ("J_theta", "J_phi", "J_I") if k != primary]
    head = "| policy | " + " | ".join(c[1] for c in cols) + " | success | / reference | / bound |"
    lines += [head, "|---" * (len(cols) + 4) + "|"]
    for name, r in res["policies"].items():
        cells = []
        for k, _ in cols:
            if r.get(k) is None:
                cells.append("–")
            else:
                c = f"{_fmt(r[k])} ± {_fmt(r[k + '_std'])}"
                if r.get(k + "_count") is not None:
                    c += f" ({r[k + '_count']})"
                cells.append(c)
        succ = f"{r['success']}/{r['episodes']}"
        rr = "–" if r.get("ratio_to_reference") is None else f"{r['ratio_to_reference']:.3f}"
        rb = "–" if r.get("ratio_to_bound") is None else f"{r['ratio_to_bound']:.3f}"
        label = f"**{name}**" if name == BOUND_NAME else name
        lines.append(f"| {label} | " + " | ".join(cells) + f" | {succ} | {rr} | {rb} |")
    lines.append("")
    lines.append("Rows: " + "; ".join(f"`{k}`: {v['description']}" for k, v in res["policies"].items()) + ".")
    if res["notes"]:
        lines.append("")
        lines += [f"- {x}" for x in res["notes"]]
    return "\n".join(lines) + "\n"


def plotted_policies(names) -> list[str]:
    """The policies a task figure draws: every one, except that an agent shipped with several training
    seeds (``<name>_s0``, ``<name>_s1``, ...) is drawn by its first seed only, and the agents'
    ``_nominal`` rows are left out (the table has them all)."""
    names = list(names)
    out = []
    for n in names:
        m = re.fullmatch(r"(.+)_s(\d+)(_nominal)?", n)
        if m and (m.group(3) or (int(m.group(2)) > 0 and f"{m.group(1)}_s0" in names)):
            continue
        out.append(n)
    return out


def plot_task_histories(res: dict, path: str):
    """One episode (the first seed) per policy of :func:`plotted_policies`: theta, phi, current,
    length, deflection against ``w t``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from tether_env.tasks import task as get_task

    omega = get_task(res["task"]).tether.orbit_rate
    fig, axes = plt.subplots(5, 1, figsize=(9, 12), sharex=True)
    shown = plotted_policies(res["histories"])
    for name, h in res["histories"].items():
        if not h or name not in shown:
            continue
        tau = np.asarray(h["time_s"]) * omega
        style = {"lw": 1.6, "ls": "--", "color": "k"} if name.startswith("optimal") else {"lw": 1.0}
        axes[0].plot(tau, np.degrees(h["theta"]), label=name, **style)
        axes[1].plot(tau, np.degrees(h["phi"]), **style)
        axes[2].plot(tau, h["current"], drawstyle="steps-pre",  # sample k: the current of the step ending there
                     **{**style, "lw": 0.8 if not name.startswith("optimal") else 1.2})
        axes[3].plot(tau, np.asarray(h["length"]) / 1000.0, **style)
        if "deflection" in h and not name.startswith("optimal"):
            d = np.asarray(h["deflection"]).reshape(-1, 2)
            axes[4].plot(tau, np.hypot(d[:, 0], d[:, 1]), **style)
    labels = ("theta [deg]", "phi [deg]", "current (total) [A]", "length [km]", "midpoint defl. [m]")
    for ax, lab in zip(axes, labels):
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
        ax.ticklabel_format(axis="y", useOffset=False)
    axes[-1].set_xlabel("w t [rad]")
    axes[0].legend(loc="upper right", fontsize=8)
    axes[0].set_title(f"{res['task']}: seed {res['seeds'][0]} (the bound on the rigid model: dashed)")
    stamp_figure(fig)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def task_json(res: dict) -> dict:
    """The JSON of a :func:`task_benchmark` result: keyed by policy name, plus ``"_benchmark"`` (task,
    env kwargs, seeds, primary metric, notes, derived numbers, wall time)."""
    meta = {k: v for k, v in res.items() if k not in ("histories", "policies")}
    return {"_benchmark": meta, **res["policies"]}


def run_task_cli(args, p) -> dict:
    """``--task NAME``: :func:`task_benchmark`, printed, and written as JSON / Markdown / PNG;
    ``--task all``: every benchmark task in turn (``--out-dir`` then holds ``<task>.json/.md/.png``)."""
    from tether_env.tasks import benchmark_tasks

    if args.task == "all":
        if args.json or args.markdown or args.plot:
            p.error("--task all writes one file per task: use --out-dir instead of --json/--markdown/--plot")
        return {name: run_task_cli(argparse.Namespace(**{**vars(args), "task": name}), p) for name in benchmark_tasks()}
    if args.out_dir:
        args.json = args.json or os.path.join(args.out_dir, f"{args.task}.json")
        args.markdown = args.markdown or os.path.join(args.out_dir, f"{args.task}.md")
    try:
        over = parse_kv(args.env_kwargs)
        res = task_benchmark(args.task, args.episodes, args.seed0, over, args.agent, args.bounds, args.backend,
                             args.workers, args.address, baselines=not args.no_baselines)
    except (ConnectionError, ImportError) as e:
        p.error(str(e))
    except ValueError as e:
        p.error(str(e))
    md = task_markdown(res)
    print(md)
    print(f"wall time {res['wall_s']:.0f} s", file=sys.stderr)
    if args.markdown:
        os.makedirs(os.path.dirname(os.path.abspath(args.markdown)), exist_ok=True)
        with open(args.markdown, "w") as f:
            f.write(md)
    out = task_json(res)
    if args.json:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)
            f.write("\n")
    plot = args.plot or (os.path.splitext(args.json)[0] + ".png" if args.json else None)
    if plot:
        plot_task_histories(res, plot)
    return out


# -------------------------------------------------------------------------------------------------
# CLI
# -------------------------------------------------------------------------------------------------
def parse_kv(items) -> dict:
    from tether_env.env import parse_env_kwargs

    return parse_env_kwargs(items)


def main(argv=None) -> dict:
    p = argparse.ArgumentParser(prog="python -m agents.evaluate", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--agent", action="append", default=None,
                   help="run directory or model zip (repeatable); default: the agents in data/agents/. "
                        "SB3 files are pickles: only load trusted agents.")
    p.add_argument("--episodes", type=int, default=10, help="episodes per policy (held-out seeds)")
    p.add_argument("--seed0", type=int, default=HELDOUT_SEED0, help="first held-out seed")
    p.add_argument("--env-kwargs", nargs="*", default=None,
                   help="overrides of the agents' env kwargs: JSON dict or key=value pairs (e.g. duration=0.5)")
    p.add_argument("--env-id", default=None, help="env id when no agent is given (default TetherLibration-v0)")
    p.add_argument("--json", default=None, help="write the metrics to this JSON file")
    p.add_argument("--markdown", default=None, help="write the Markdown table to this file")
    p.add_argument("--plot", default=None, help="PNG of one episode's time histories (default: next to --json)")
    p.add_argument("--no-reference", action="store_true", help="skip the reference policies (not with --task: "
                   "the task's ratios need the reference)")
    p.add_argument("--no-baselines", action="store_true", help="with --task: leave out the task's hand-made "
                   "baselines (retrieval: swing_retrieval, receding_horizon, minutes an episode), e.g. to score a run "
                   "on tuning seeds: --task retrieval --agent RUN --seed0 20000 --bounds none --no-baselines")
    p.add_argument("--backend", default="local", choices=("local", "ray"),
                   help="run the episodes as local processes or as Ray tasks (pip install -e '.[ray]')")
    p.add_argument("--address", default=None,
                   help="Ray cluster to use (e.g. ray://head:10001 or auto); default: a local Ray instance")
    p.add_argument("--workers", type=int, default=None, help="local worker processes (default: every core)")
    p.add_argument("--list-tasks", action="store_true", help="print the benchmark task names, one a line, and exit")
    p.add_argument("--task", default=None,
                   help="score a benchmark task (--list-tasks) or 'all' of them: reference, zero, the task's agents and "
                        "the bound, in the task's benchmark env kwargs (--env-kwargs overrides them)")
    p.add_argument("--out-dir", default=None,
                   help="with --task: write <task>.json, <task>.md and <task>.png (one episode's time histories) here")
    p.add_argument("--bounds", default="auto", choices=("auto", "shipped", "compute", "none"),
                   help="with --task: the bound from data/bounds (shipped), solved now (compute), shipped when "
                        "it applies to these env kwargs else solved (auto, default), or none")
    args = p.parse_args(argv)
    if args.address is not None and args.backend != "ray":
        p.error("--address needs --backend ray")
    if args.list_tasks:
        from tether_env.tasks import benchmark_tasks

        print("\n".join(benchmark_tasks()))
        return {"tasks": list(benchmark_tasks())}
    import tether_env  # noqa: F401

    if args.task is not None:
        if args.episodes < 1:
            p.error("--episodes must be at least 1")
        if args.no_reference:
            p.error("--no-reference does not apply to --task (its ratios are to the reference); "
                    "--no-baselines leaves out the hand-made baselines")
        return run_task_cli(args, p)
    if args.no_baselines:
        p.error("--no-baselines applies to --task only")

    from .io import AgentLoadError, UntrustedPickleWarning, load_agent, shipped_agents

    paths = args.agent if args.agent else shipped_agents()
    over = parse_kv(args.env_kwargs)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UntrustedPickleWarning)  # printed once below
        try:
            agents = [load_agent(pth) for pth in paths]
        except (AgentLoadError, FileNotFoundError) as e:
            p.error(f"cannot load agent: {e}")
    if agents:
        print("note: loading SB3 agents unpickles their files; only load agents from a trusted source",
              file=sys.stderr)
    names = []
    for a in agents:  # unique names
        n = a.name
        k = 2
        while n in names or n in ("reference", "reference_no_wave_absorption", "reference_control_dt_1s", "zero"):
            n = f"{a.name}_{k}"
            k += 1
        a.name = n
        names.append(n)
    env_id = args.env_id or (agents[0].env_id if agents else "TetherLibration-v0")
    env_kwargs = dict(agents[0].env_kwargs) if agents else {}
    env_kwargs.update(over)
    for a in agents[1:]:
        kw = {**a.env_kwargs, **over}
        if kw != env_kwargs:
            print(f"warning: agent {a.name} uses env kwargs {kw}, the reference runs on {env_kwargs}", file=sys.stderr)
    seeds = [args.seed0 + k for k in range(args.episodes)]
    policies = []  # (name, kind, payload, env kwargs)
    for a, path in zip(agents, paths):
        policies.append((a.name, "agent", path, {**a.env_kwargs, **over}))
    if not args.no_reference:
        policies.append(("reference", "reference", True, env_kwargs))
        policies.append(("reference_no_wave_absorption", "reference", False, env_kwargs))
        if float(env_kwargs.get("control_dt", DEFAULT_CONTROL_DT)) != DEFAULT_CONTROL_DT:
            # the reference at its own design step too: a coarse step hurts its wave absorption
            policies.append(("reference_control_dt_1s", "reference", True,
                             {**env_kwargs, "control_dt": DEFAULT_CONTROL_DT}))
    policies.append(("zero", "zero", None, env_kwargs))
    jobs = [EpisodeJob(name, kind, payload, env_id, kw, seed, keep_history=(k == 0))
            for name, kind, payload, kw in policies for k, seed in enumerate(seeds)]
    from tether_env.env import prebuild_cache
    from tether_env.parallel import run_cases

    try:
        episodes = run_cases(run_job, jobs, prepare=prebuild_cache, backend=args.backend, workers=args.workers, address=args.address,
                             desc="episodes")
    except (ConnectionError, ImportError) as e:
        p.error(str(e))
    results: dict[str, dict] = {}
    histories: dict[str, dict] = {}
    for name, _, _, kw in policies:
        eps = [e for j, e in zip(jobs, episodes) if j.name == name]
        results[name] = summarize(eps)
        results[name]["env_kwargs"] = kw
        histories[name] = eps[0]["history"]
        print(f"  {name}: J_theta+J_phi {results[name]['J_phi_theta']:.5g}, J_I {results[name]['J_I']:.5g}, "
              f"failures {results[name]['failures']}", file=sys.stderr)

    table = markdown_table(results)
    header = (f"Benchmark on `{env_id}` with env kwargs `{json.dumps(env_kwargs)}`, {args.episodes} held-out "
              f"episodes (seeds {seeds[0]}..{seeds[-1]}), mean ± std; J in rad (current in A for J_I).")
    lines = verdict(results, names)
    print(header)
    print()
    print(table)
    if lines:
        print()
        print("\n".join(lines))
    if args.markdown:
        os.makedirs(os.path.dirname(os.path.abspath(args.markdown)), exist_ok=True)
        with open(args.markdown, "w") as f:
            f.write(header + "\n\n" + table + "\n" + ("\n" + "\n".join(f"- {x}" for x in lines) + "\n" if lines else ""))
    if args.json:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as f:
            json.dump(results, f, indent=2)
    plot = args.plot or (os.path.splitext(args.json)[0] + ".png" if args.json else None)
    if plot:
        from tether_env.sim.params import TetherParams

        show = {k: v for k, v in histories.items() if k != "zero"} or histories
        plot_histories(show, TetherParams().orbit_rate, plot, title=f"seed {seeds[0]}")
    return results


if __name__ == "__main__":
    main()
