"""A run's learning curve: the training episodes' returns (the ``Monitor`` files) and the evaluations
next to the reference, ``training_curve.png``."""
from __future__ import annotations

import csv
import os

import numpy as np

from tether_env.provenance import stamp_figure


def read_monitor(monitor_dir: str):
    """(cumulative timesteps, episode return) of the training episodes, in wall-time order."""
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
    import matplotlib  # optional at import: only a run's end plots

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # after the backend is chosen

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

