"""Learning curves of several training seeds, and intervals across seeds.

    python -m agents.curves runs/sac_sk_s0 runs/sac_sk_s1 runs/sac_sk_s2 --out docs/learning/stationkeeping.png

Each run directory is one ``train.py`` run (its ``config.yaml`` holds the evaluations on the
training-time evaluation seeds and the reference's score on the same seeds). The figure shows
the metric of every seed against the environment steps, the reference's level, and the mean
across seeds with its 95 % interval; the command prints the final evaluations as
``mean +- half-width`` (Student's t across seeds, as rl-zoo3 and "Deep RL that matters" report
seeds). The held-out benchmark seeds are never involved: ``agents.evaluate --task`` scores those.
"""
from __future__ import annotations

import argparse
import os
import re

import numpy as np
import yaml

from tether_env.provenance import stamp_figure

from tether_env.benchmark.stats import seed_interval, t975  # noqa: F401  (t975: re-exported)

X_AXES = {"timesteps": "environment steps", "epoch": "epochs of behaviour cloning"}
COUNTS = ("successes", "failures")  # episode counts: a linear axis


def evaluation_rows(cfg: dict, x: str = "timesteps") -> list[dict]:
    """The evaluations of a run along ``x``: ``"timesteps"`` (the reinforcement learning's,
    ``config.yaml``'s ``evaluations``) or ``"epoch"`` (the behaviour cloning's closed-loop
    evaluations, ``imitation_result.evaluations``, the rows that have one)."""
    if x not in X_AXES:
        raise ValueError(f"x must be one of {', '.join(X_AXES)}, got {x!r}")
    if x == "timesteps":
        return list(cfg.get("evaluations") or [])
    rows = ((cfg.get("imitation_result") or {}).get("evaluations")) or []
    return [r for r in rows if "J_phi_theta" in r]


def _resumed_from(cfg: dict) -> str | None:
    """The run directory a ``--resume`` run started from (the checkpoint's, or the one above its
    ``checkpoints/``), when it has a ``config.yaml``."""
    if not cfg.get("resume"):
        return None
    d = os.path.dirname(os.path.abspath(cfg["resume"]))
    for cand in (d, os.path.dirname(d)):
        if os.path.exists(os.path.join(cand, "config.yaml")):
            return cand
    return None


def read_run(run_dir: str, x: str = "timesteps") -> dict:
    """``config.yaml`` of a ``train.py`` run: its evaluations and the reference's evaluation score. A
    run resumed from another (``--resume``, its steps counted on) has the evaluations of the run it
    resumed from first, those after the checkpoint's steps left out: one curve from step 0."""
    path = os.path.join(run_dir, "config.yaml")
    if not os.path.exists(path):
        raise FileNotFoundError(f"{path}: not a train.py run directory (no config.yaml)")
    with open(path) as f:
        cfg = yaml.safe_load(f) or {}
    parent = _resumed_from(cfg) if x == "timesteps" and cfg.get("evaluations") else None
    if parent is not None and os.path.abspath(parent) != os.path.abspath(run_dir):
        own, up = cfg["evaluations"], read_run(parent, x)
        steps = re.search(r"_(\d+)_steps\.zip$", cfg["resume"])  # a checkpoint; else the run's final model
        start = int(steps.group(1)) if steps else int(up.get("timesteps_done") or own[0]["timesteps"])
        before = [e for e in evaluation_rows(up, x) if e["timesteps"] <= start and e["timesteps"] < own[0]["timesteps"]]
        cfg = {**cfg, "evaluations": before + list(own)}
    if not evaluation_rows(cfg, x):
        what = "behaviour-cloning evaluations (no imitation, or eval_every 0 and no evaluation seeds)" \
            if x == "epoch" else "evaluations (trained with --eval-freq 0?)"
        raise ValueError(f"{path}: the run has no {what}")
    return cfg


def plot_learning_curves(run_dirs, out: str, metric: str = "J_phi_theta", title: str | None = None,
                         x: str = "timesteps") -> dict:
    """Plot ``metric`` of the evaluations of every run against ``x`` (:func:`evaluation_rows`: the
    environment steps, or the epochs of behaviour cloning); returns the final values, their mean
    and 95 % half-width across runs, and the reference's value."""
    import matplotlib  # optional at import: only the plot needs it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # after the backend is chosen

    runs = [(os.path.basename(os.path.normpath(d)), read_run(d, x)) for d in run_dirs]
    for d, (_, cfg) in zip(run_dirs, runs):
        have = evaluation_rows(cfg, x)[0]
        if metric not in have:
            raise ValueError(f"{d}: the evaluations have no {metric!r}; they have {', '.join(sorted(have))}")
    fig, ax = plt.subplots(figsize=(8, 4.5))
    curves = []
    for name, cfg in runs:
        rows = evaluation_rows(cfg, x)
        xs = np.array([e[x] for e in rows], dtype=float)
        y = np.array([e[metric] for e in rows], dtype=float)
        ax.plot(xs, y, "o-", lw=1, ms=3, label=name)
        curves.append((xs, y))
    common = sorted(set.intersection(*[set(xs.tolist()) for xs, _ in curves]))
    if len(runs) > 1 and common:
        stats = [seed_interval([y[list(xs).index(t)] for xs, y in curves]) for t in common]
        m = np.array([s[0] for s in stats])
        h = np.array([s[1] for s in stats])
        ax.plot(common, m, "k-", lw=2, label=f"mean of {len(runs)} seeds")
        ax.fill_between(common, m - h, m + h, color="k", alpha=0.15, label="95 % interval")
    refs = [cfg.get("reference_eval", {}).get(metric) for _, cfg in runs]
    refs = [r for r in refs if r is not None]
    if refs:
        ax.axhline(refs[0], color="C3", ls="--", label="reference policy")
    ax.set_xlabel(X_AXES[x])
    ax.set_ylabel(f"{metric} (training-time evaluation seeds)")
    if metric not in COUNTS and all(np.all(y > 0) for _, y in curves):  # costs span decades; returns may be negative
        ax.set_yscale("log")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    ax.set_title(title or f"{metric}: {len(runs)} training seeds")
    stamp_figure(fig)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=90)
    plt.close(fig)
    finals = [float(evaluation_rows(cfg, x)[-1][metric]) for _, cfg in runs]
    mean, half = seed_interval(finals)
    return {"metric": metric, "runs": [n for n, _ in runs], "final": finals, "mean": mean, "half_width_95": half,
            "reference": refs[0] if refs else None,
            "wall_s": [float(cfg.get("training_wall_time_s", float("nan"))) for _, cfg in runs]}


def main(argv=None) -> dict:
    p = argparse.ArgumentParser(prog="python -m agents.curves", description=__doc__.split("\n\n")[0])
    p.add_argument("runs", nargs="+", help="train.py run directories (one per training seed)")
    p.add_argument("--out", required=True, help="PNG to write")
    p.add_argument("--metric", default="J_phi_theta", help="evaluation column (J_phi_theta, J_I, return, ...)")
    p.add_argument("--title", default=None)
    p.add_argument("--x", default="timesteps", choices=tuple(X_AXES),
                   help="horizontal axis: environment steps, or epochs of behaviour cloning (agents.imitation)")
    args = p.parse_args(argv)
    try:
        res = plot_learning_curves(args.runs, args.out, args.metric, args.title, x=args.x)
    except (FileNotFoundError, ValueError) as e:
        p.error(str(e))
    print(f"{args.metric} at the last evaluation: " + ", ".join(f"{n} {v:.5g}" for n, v in zip(res["runs"], res["final"])))
    print(f"mean {res['mean']:.5g} +- {res['half_width_95']:.2g} (95 %, {len(res['runs'])} seeds); "
          f"reference {res['reference']}")
    return res


if __name__ == "__main__":
    main()
