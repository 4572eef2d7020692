"""Intervals for benchmark results: across training seeds, and paired over episodes.

* :func:`seed_interval` -- a mean across training seeds with its Student's t 95 % half-width
  (as rl-zoo3 and "Deep RL that matters" report seeds);
* :func:`paired_difference` -- the mean per-episode difference of two policies on the same seeds
  with its t 95 % interval (the same initial states, so the difference has far less spread than
  either policy's score);
* :func:`rise_difference` -- how much more one policy's cost rises from a nominal task to a
  perturbed one than another's, with a paired bootstrap interval.
"""
from __future__ import annotations

import math

import numpy as np

# two-sided 95 % quantiles of Student's t, t_{0.975, df}, df = 1..30 (beyond: the normal 1.960)
_T975 = (12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179, 2.160, 2.145,
         2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048,
         2.045, 2.042)


def t975(df: int) -> float:
    """``t_{0.975, df}``: the two-sided 95 % quantile of Student's t with ``df`` >= 1 degrees of freedom."""
    if df < 1:
        raise ValueError(f"df must be at least 1, got {df}")
    return _T975[df - 1] if df <= len(_T975) else 1.960


def seed_interval(values) -> tuple[float, float]:
    """Mean and the half-width of its 95 % interval across seeds (``nan`` half-width for one seed)."""
    x = np.asarray(values, dtype=float)
    if x.size == 0:
        raise ValueError("seed_interval needs at least one value")
    if x.size == 1:
        return float(x[0]), float("nan")
    return float(x.mean()), float(t975(x.size - 1) * x.std(ddof=1) / math.sqrt(x.size))


def paired_difference(a, b) -> tuple[float, float, float]:
    """``mean(a - b)`` over paired episodes and its 95 % interval ``(difference, low, high)`` (Student's t).

    ``a`` and ``b`` are one policy's and another's per-episode values on the same seeds, in the same
    order; at least two pairs.
    """
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    if d.ndim != 1 or d.size < 2:
        raise ValueError(f"paired_difference needs two per-episode arrays of one length >= 2, got {d.shape}")
    mean = float(d.mean())
    half = float(t975(d.size - 1) * d.std(ddof=1) / math.sqrt(d.size))
    return mean, mean - half, mean + half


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
