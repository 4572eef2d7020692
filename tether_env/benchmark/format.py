"""How the benchmark writes numbers and metric names."""
from __future__ import annotations

import math

LABELS = {"J_phi_theta": "J_theta+J_phi", "drag_impulse_Ns": "drag impulse [N s]",
          "time_to_target_rad": "time to target [rad]", "J_I": "J_I [A^2 rad]"}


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
