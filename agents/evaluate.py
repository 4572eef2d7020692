"""Benchmark: trained agents against the reference policy and a zero-action policy, one harness.

    python -m agents.evaluate [--agent PATH ...] --episodes N --json FILE

Without ``--agent`` the agents shipped in ``agents/trained/`` are scored. Every policy runs
through :func:`stable_baselines3.common.evaluation.evaluate_policy` (one call per episode so that
each episode starts from a fixed seed), and a step callback records the environment's ``info``
time histories, from which the physics metrics are computed:

* ``J_theta``, ``J_phi``, ``J_phi_theta``, ``J_I`` -- Eqs. 43-46 (``tether_env.analysis.libration_costs``,
  ``J_I`` with the current in A), over the episode,
* ``max_deflection_m`` -- the largest midpoint distance from the chord,
* ``offset_rms_m``, ``offset_max_m``, ``offset_saturated_frac`` -- attachment offset usage (the
  fraction of steps with a component at the +-10 m limit),
* ``return`` -- the episode return (raw reward), ``steps``, ``failures`` (episodes terminated early).

Seeds: ``HELDOUT_SEED0 + k`` (``k < episodes``), disjoint from the training seeds (``train.py``
seeds its envs from ``--seed``, default 0, and evaluates during training on ``EVAL_SEED0 + k``).
The reference and zero policies run on the environment configuration of the (first) agent,
so that everything is compared on the same episodes.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import warnings
from dataclasses import dataclass
from typing import Any

import numpy as np

from tether_env.params import DEFAULT_CONTROL_DT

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
    hist.setdefault("deflection", []).append(np.asarray(info["deflection"], dtype=float).copy())
    hist.setdefault("offset", []).append(np.asarray(info["offset"], dtype=float).copy())


def episode_metrics(hist: dict, omega: float, offset_limit: float = 10.0) -> dict[str, Any]:
    """Physics metrics of one recorded episode (see the module docstring)."""
    from tether_env.analysis import libration_costs

    out = dict(libration_costs(hist, omega))
    defl = np.asarray(hist["deflection"])
    off = np.asarray(hist["offset"])
    out["max_deflection_m"] = float(np.max(np.hypot(defl[:, 0], defl[:, 1])))
    out["offset_rms_m"] = float(np.sqrt(np.mean(np.sum(off ** 2, axis=1))))
    out["offset_max_m"] = float(np.max(np.abs(off)))
    out["offset_saturated_frac"] = float(np.mean(np.any(np.abs(off) >= 0.999 * offset_limit, axis=1)))
    return out


def run_episodes(policy, venv, seeds, deterministic: bool = True, keep_history: bool = False):
    """Run one episode per seed with ``evaluate_policy``; per-episode metric dicts (and histories).

    ``venv`` is a 1-env VecEnv (Monitor-wrapped env inside, ``VecNormalize`` allowed); rewards
    are the raw ones recorded by ``Monitor``.
    """
    from stable_baselines3.common.evaluation import evaluate_policy

    base = _base_venv(venv)
    raw = base.envs[0].unwrapped
    omega = raw.config.tether.orbit_rate
    offset_limit = raw.config.tether.offset_limit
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
        m = episode_metrics(hist, omega, offset_limit)
        m.update({"return": float(rewards[0]), "steps": int(lengths[0]), "failed": bool(state["terminated"]),
                  "termination_reason": state["reason"], "seed": int(seed)})
        if keep_history:
            m["history"] = {k: np.asarray(v) for k, v in hist.items()}
        episodes.append(m)
    return episodes


def summarize(episodes) -> dict[str, Any]:
    """Means with ``_std`` companions, ``failures`` and ``episodes`` counts."""
    out: dict[str, Any] = {}
    for k in METRICS:
        v = np.array([e[k] for e in episodes], dtype=float)
        out[k] = float(v.mean())
        out[k + "_std"] = float(v.std())
    out["failures"] = int(sum(e["failed"] for e in episodes))
    out["episodes"] = len(episodes)
    out["seeds"] = [e["seed"] for e in episodes]
    reasons = sorted({e["termination_reason"] for e in episodes if e["termination_reason"]})
    if reasons:
        out["termination_reasons"] = reasons
    return out


def reference_venv(env_id: str, env_kwargs: dict, seed: int | None = None):
    from .envs import make_vec_env

    return make_vec_env(env_id, 1, env_kwargs, None, seed=seed, subprocess=False)


def evaluate_reference(env_id: str, env_kwargs: dict, seeds, wave_absorbing: bool = True, keep_history=False):
    """Episodes of ``baselines.ReferencePolicy`` on the raw environment."""
    from .residual import make_reference

    venv = reference_venv(env_id, env_kwargs)
    policy = PerEnvPolicy([make_reference(venv.envs[0], wave_absorbing=wave_absorbing)])
    try:
        return run_episodes(policy, venv, seeds, keep_history=keep_history)
    finally:
        venv.close()


def evaluate_zero(env_id: str, env_kwargs: dict, seeds, keep_history=False):
    venv = reference_venv(env_id, env_kwargs)
    try:
        return run_episodes(ZeroPolicy(venv.action_space), venv, seeds, keep_history=keep_history)
    finally:
        venv.close()


def evaluate_agent(agent, seeds, env_kwargs: dict | None = None, keep_history=False):
    venv = agent.make_env(env_kwargs)
    try:
        return run_episodes(agent.model, venv, seeds, keep_history=keep_history)
    finally:
        venv.close()


@dataclass(frozen=True)
class EpisodeJob:
    """One seeded episode of one policy: the unit of work a backend runs (picklable).

    ``kind`` is ``"agent"`` (``payload``: run directory or model zip), ``"reference"``
    (``payload``: wave absorption on or off) or ``"zero"``.
    """

    name: str
    kind: str
    payload: Any
    env_id: str
    env_kwargs: dict
    seed: int
    keep_history: bool = False


_LOADED: dict[str, Any] = {}  # agents already loaded in this worker process, by path


def run_job(job: EpisodeJob) -> dict:
    """The metrics of one :class:`EpisodeJob` (in whatever process runs it)."""
    import warnings as _w

    import tether_env  # noqa: F401  (registers the id in a fresh worker)

    with _w.catch_warnings():
        _w.simplefilter("ignore")
        if job.kind == "agent":
            from .io import load_agent

            agent = _LOADED.get(job.payload)
            if agent is None:
                agent = _LOADED[job.payload] = load_agent(job.payload)
            eps = evaluate_agent(agent, [job.seed], job.env_kwargs, keep_history=job.keep_history)
        elif job.kind == "reference":
            eps = evaluate_reference(job.env_id, job.env_kwargs, [job.seed], bool(job.payload),
                                     keep_history=job.keep_history)
        elif job.kind == "zero":
            eps = evaluate_zero(job.env_id, job.env_kwargs, [job.seed], keep_history=job.keep_history)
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
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


# -------------------------------------------------------------------------------------------------
# CLI
# -------------------------------------------------------------------------------------------------
def parse_kv(items) -> dict:
    from .cli import parse_env_kwargs

    return parse_env_kwargs(items)


def main(argv=None) -> dict:
    p = argparse.ArgumentParser(prog="python -m agents.evaluate", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--agent", action="append", default=None,
                   help="run directory or model zip (repeatable); default: the agents in agents/trained/. "
                        "SB3 files are pickles: only load trusted agents.")
    p.add_argument("--episodes", type=int, default=10, help="episodes per policy (held-out seeds)")
    p.add_argument("--seed0", type=int, default=HELDOUT_SEED0, help="first held-out seed")
    p.add_argument("--env-kwargs", nargs="*", default=None,
                   help="overrides of the agents' env kwargs: JSON dict or key=value pairs (e.g. duration=0.5)")
    p.add_argument("--env-id", default=None, help="env id when no agent is given (default TetherLibration-v0)")
    p.add_argument("--json", default=None, help="write the metrics to this JSON file")
    p.add_argument("--markdown", default=None, help="write the Markdown table to this file")
    p.add_argument("--plot", default=None, help="PNG of one episode's time histories (default: next to --json)")
    p.add_argument("--no-reference", action="store_true", help="skip the reference policies")
    p.add_argument("--backend", default="local", choices=("local", "ray"),
                   help="run the episodes as local processes or as Ray tasks (pip install -e '.[ray]')")
    p.add_argument("--address", default=None,
                   help="Ray cluster to use (e.g. ray://head:10001 or auto); default: a local Ray instance")
    p.add_argument("--workers", type=int, default=None, help="local worker processes (default: every core)")
    args = p.parse_args(argv)
    if args.address is not None and args.backend != "ray":
        p.error("--address needs --backend ray")

    import tether_env  # noqa: F401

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
    from tether_env.parallel import run_cases

    try:
        episodes = run_cases(run_job, jobs, backend=args.backend, workers=args.workers, address=args.address,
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
        from tether_env.params import TetherParams

        show = {k: v for k, v in histories.items() if k != "zero"} or histories
        plot_histories(show, TetherParams().orbit_rate, plot, title=f"seed {seeds[0]}")
    return results


if __name__ == "__main__":
    main()
