"""A leaderboard row from a policy's episodes, and the comparisons between rows.

A row holds the means and ``_std`` (population standard deviation over the episodes) of
:data:`ROW_METRICS`, ``success`` (count), ``failures`` (episodes ended early), ``episodes``,
``seeds`` and ``per_seed`` (the primary metric of each seed), and ``why_not_success`` (the
reasons, counted).
"""
from __future__ import annotations

import re
from typing import Any

import numpy as np

from ..tasks.metrics import METRICS
from .stats import seed_interval

ROW_METRICS = METRICS + ("return", "steps")


def summarize(episodes, primary: str) -> dict[str, Any]:
    """The row of ``episodes`` (metric dicts of :func:`tether_env.benchmark.harness.run_episode`, or of
    a bound's records); a metric some episodes lack is averaged over those that have it, with a
    ``_count``."""
    out: dict[str, Any] = {}
    for k in ROW_METRICS:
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


def ratio_on_common_seeds(row: dict, base: dict) -> float | None:
    """Mean primary metric of ``row`` over that of ``base``, both on the seeds they share (the bound
    may exist for fewer seeds than the policies ran)."""
    common = [s for s in base["per_seed"] if row["per_seed"].get(s) is not None and base["per_seed"][s] is not None]
    if not common:
        return None
    den = np.mean([base["per_seed"][s] for s in common])
    return float(np.mean([row["per_seed"][s] for s in common]) / den) if den else None


def seed_groups(rows: dict, agent_names, primary: str) -> dict:
    """Agents named ``<base>_s<k>`` (the training seeds of one configuration), grouped by ``<base>``
    when there are at least two: the mean of their per-agent means of ``primary`` and of their
    ratios, each with the 95 % half-width across seeds (:func:`tether_env.benchmark.stats.seed_interval`)."""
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


def bound_rows(data: dict | None, seeds, primary: str) -> tuple[dict, dict, list[str]]:
    """The bound's row and the flexible replay's row from bound records per seed (``{seed: record}``
    with ``metrics``, ``feasible`` and ``flexible_open_loop``); the records used; notes."""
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
        rows["bound"] = summarize(recs, primary)
    if flex:
        rows["flexible"] = summarize(flex, primary)
    missing = len(seeds) - len(recs)
    if missing:
        notes.append(f"the bound exists for {len(recs)} of the {len(seeds)} seeds (the others: not computed or "
                     f"no feasible solution); its ratios use those seeds only")
    return rows, {str(r["seed"]): r for r in recs}, notes
