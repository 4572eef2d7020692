"""The shipped bounds: the JSON files in :data:`tether_env.paths.BOUNDS_DIR`, and their summaries.

``data/bounds/bounds_<task>.json`` holds one task's bounds (:func:`write_bounds`, read back by
:func:`load_bounds`): the per-seed records of :func:`baselines.optimal.task_bounds.task_bound`,
the trust checks, the compute time, the command that recomputes them and the code's commit.
"""
from __future__ import annotations

import json
import os
import re
import subprocess

import numpy as np

from tether_env.paths import BOUNDS_DIR, PROJECT_DIR
from tether_env.tasks import task as get_task

BOUND_NAME = "optimal_rigid"  # the bound's row in agents.evaluate
DATA_DIR = BOUNDS_DIR  # the shipped bounds (tether_env.paths)
_NUMBER = r"-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?|null|NaN|-?Infinity"
_NUMBER_LIST = re.compile(r"\[\s*((?:" + _NUMBER + r")(?:,\s*(?:" + _NUMBER + r"))*)\s*\]")


def bound_data_path(task_name: str) -> str:
    """Where the shipped bounds of ``task_name`` live: ``data/bounds/bounds_<task>.json``."""
    return os.path.join(DATA_DIR, f"bounds_{task_name}.json")


def load_bounds(task_name: str, path: str | None = None) -> dict | None:
    """The shipped bounds of ``task_name`` (``None`` if there are none)."""
    path = path or bound_data_path(task_name)
    if not os.path.exists(path):
        return None
    with open(path) as fh:
        return json.load(fh)


def write_bounds(data: dict, path: str, command: str) -> None:
    """Write the bounds of one task as JSON (``command``: how to recompute them)."""
    data = dict(data)
    data["command"] = command
    data["code_commit"] = _git_head()
    data["definition"] = (f"{BOUND_NAME}: per held-out seed, the best open-loop controls of the rigid model "
                          f"(baselines.optimal.task_bound) from the seed's initial state in the seed's system, "
                          f"controls held {data['segment_s']:g} s, actuators ideal; 'metrics' are the controls "
                          f"replayed in the task's environment on the rigid model")
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    with open(path, "w") as fh:
        fh.write(compact_json(data))
        fh.write("\n")


def compact_json(obj) -> str:
    """``json.dumps(obj, indent=1)`` with every list of numbers on one line (control histories stay short)."""
    text = json.dumps(obj, indent=1, default=_json_default)
    return _NUMBER_LIST.sub(lambda m: "[" + ", ".join(x.strip() for x in m.group(1).split(",")) + "]", text)


def _git_head() -> str | None:
    """The repository's HEAD commit (``None`` outside a git checkout)."""
    try:
        return subprocess.run(["git", "rev-parse", "HEAD"], cwd=PROJECT_DIR, capture_output=True,
                              text=True, timeout=10, check=True).stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def _json_default(o):
    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.floating):
        return float(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, np.bool_):
        return bool(o)
    raise TypeError(f"not JSON serializable: {type(o).__name__}")


def jsonable(obj):
    """``obj`` as JSON gives it back (tuples as lists)."""
    return json.loads(json.dumps(obj))


def bounds_summary(data: dict) -> str:
    """A few lines on a bounds file: seeds, bound against the reference, replay agreement, compute time."""
    spec = get_task(data["task"])
    key = spec.primary_metric
    recs = [r for r in data["seeds"].values() if "metrics" in r and r["metrics"].get(key) is not None]
    lines = [f"{data['task']}: bounds on {len(recs)} of {len(data['seeds'])} seeds ({key}, "
             f"{'larger' if spec.maximize else 'smaller'} is better)"]
    if recs:
        b = np.array([r["metrics"][key] for r in recs])
        ref = np.array([r["reference"][key] for r in recs])
        worse = int(np.sum(b < ref) if spec.maximize else np.sum(b > ref))
        rep = max(r.get("replay_error", 0.0) for r in recs)
        lines.append(f"  bound mean {b.mean():.6g} (std {b.std():.3g}), reference mean {ref.mean():.6g}, "
                     f"ratio of means {b.mean() / ref.mean():.4f}; seeds where the bound is worse than the "
                     f"reference: {worse}; largest replay error {rep:.2e}")
        fl = [r["flexible_open_loop"].get(key) for r in recs if "flexible_open_loop" in r]
        fl = [v for v in fl if v is not None]
        if fl:
            lines.append(f"  the controls on the flexible model: mean {np.mean(fl):.6g}, success "
                         f"{sum(bool(r['flexible_open_loop'].get('success')) for r in recs)}/{len(recs)}")
    c = data.get("compute", {})
    lines.append(f"  compute: {c.get('wall_s', 0.0):.0f} s wall ({c.get('workers')} workers), solves "
                 f"{c.get('solve_s_total', 0.0):.0f} s, jobs {c.get('job_s_total', 0.0):.0f} s")
    if "checks" in data:
        for sd, e in data["checks"]["seeds"].items():
            lines.append(f"  check seed {sd}: start spread {e.get('start_spread')}, refinement change "
                         f"{e.get('refinement_change')} ({e.get('refined_compared_with')})")
    return "\n".join(lines)


def bounds_summary_markdown(task_names, n_heldout: int = 50) -> str:
    """A Markdown table of the shipped bounds of ``task_names``: the feasible seeds among the first
    ``n_heldout`` held-out ones, how the bound compares with the reference, the replay agreement,
    the trust checks and the compute time."""
    head = ("| task | held-out seeds | primary metric | bound (rigid model) / reference (benchmark env) | seeds where the bound is worse | "
            "largest replay error | start spread | refinement change | controls on the flexible model: success "
            "| compute |\n|---|---|---|---|---|---|---|---|---|---|")
    rows = [head]
    for name in task_names:
        data = load_bounds(name)
        if data is None:
            rows.append(f"| `{name}` | not computed | | | | | | | | |")
            continue
        recs = [r for r in data["seeds"].values() if r.get("feasible", True) and "metrics" in r]
        key = recs[0]["primary_metric"] if recs else "?"
        maximize = bool(recs[0]["maximize"]) if recs else False
        bound = np.array([r["metrics"][key] for r in recs])
        ref = np.array([r["reference"][key] for r in recs])
        worse = int(np.sum(bound < ref - 1e-12) if maximize else np.sum(bound > ref + 1e-12))
        checks = data.get("checks", {}).get("seeds", {})
        spread = max((c.get("start_spread", 0.0) for c in checks.values()), default=float("nan"))
        refine = [c.get("refinement_change") for c in checks.values() if c.get("refinement_change") is not None]
        flex = [bool(r["flexible_open_loop"].get("success")) for r in recs if "flexible_open_loop" in r]
        comp = data.get("compute", {})
        refine_text = (f"{100 * min(refine):+.2f} to {100 * max(refine):+.2f} %" if refine else "–")
        rows.append(
            f"| `{name}` | {len(recs)} of {n_heldout} | {key} ({'higher' if maximize else 'lower'}) | "
            f"{bound.mean() / ref.mean():.4f} | {worse} | {max(r['replay_error'] for r in recs):.1e} | "
            f"{spread:.1e} ({len(checks)} seed{'' if len(checks) == 1 else 's'}) | {refine_text} | "
            f"{sum(flex)}/{len(flex)} | "
            f"{comp.get('wall_s', float('nan')) / 60:.0f} min, {comp.get('workers', '?')} "
            f"worker{'' if comp.get('workers') == 1 else 's'} |")
    return "\n".join(rows)
