"""How the benchmark writes numbers and metric names."""
from __future__ import annotations

import math

from ..tasks.metrics import METRIC_INFO

LABELS = {"J_phi_theta": "J_theta+J_phi", "drag_impulse_Ns": "drag impulse [N s]",
          "time_to_target_rad": "time to target [rad]", "J_I": "J_I control [A^2]", "J_I_total": "J_I total [A^2]"}


def fmt(x) -> str:
    """Four significant digits, or scientific notation for very large and very small magnitudes."""
    if x == 0 or not math.isfinite(x):
        return f"{x:g}"
    a = abs(x)
    if a >= 1000 or a < 1e-3:
        return f"{x:.3e}"
    return f"{x:.4g}"


def label(metric: str) -> str:
    """The column label of ``metric``."""
    return LABELS.get(metric, metric)


def header(metric: str, maximize: bool | None = None) -> str:
    """A column header: the label, its unit and which way is better (``maximize`` for the task's primary
    metric; else the metric's own direction, :data:`tether_env.tasks.metrics.METRIC_INFO`)."""
    _, unit, higher = METRIC_INFO.get(metric, ("", "", None))
    higher = higher if maximize is None else maximize
    name = LABELS.get(metric, metric).split(" [")[0]
    arrow = "" if higher is None else (" ↑" if higher else " ↓")
    return f"{name} [{unit}]{arrow}" if unit else f"{name}{arrow}"
