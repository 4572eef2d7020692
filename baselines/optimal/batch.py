"""The bounds of many seeds: one job per seed through :func:`tether_env.parallel.run_cases`, and the trust checks.

* :func:`compute_task_bounds` -- :func:`baselines.optimal.task_bounds.task_bound` for every seed
  (:func:`bound_job` per seed, local processes or Ray);
* :func:`trust_checks` -- how far the bound is from the true optimum on a few seeds: other warm
  starts and a finer hold (:func:`check_job` per seed).
"""
from __future__ import annotations

import os
import time
import warnings

import numpy as np

from tether_env.env import prebuild_cache
from tether_env.parallel import run_cases
from tether_env.tasks import task as get_task

from .cases import reference_episode, seed_case
from .storage import BOUND_NAME, jsonable
from .task_bounds import default_segment_s, task_bound

CONTROLS_KEPT_MAX = 1000  # control histories longer than this many numbers are kept for the first seeds only
CONTROLS_KEPT_SEEDS = 5


def bound_job(item) -> dict:
    """:func:`task_bound` of one ``(task, seed, kwargs)`` item (for :func:`tether_env.parallel.run_cases`)."""
    task_name, seed, kwargs = item
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            return task_bound(task_name, seed, **kwargs)
        except Exception as exc:  # noqa: BLE001 - one failed seed is reported, not fatal for the others
            return {"task": task_name, "seed": int(seed), "status": f"error: {type(exc).__name__}: {exc}",
                    "feasible": False}


def compute_task_bounds(task_name: str, seeds, segment_s: float | None = None, overrides: dict | None = None,
                        backend: str = "local", workers: int | None = None, address: str | None = None,
                        progress: bool = True, **kwargs) -> dict:
    """:func:`task_bound` for every seed (one job each, through :func:`tether_env.parallel.run_cases`).

    Returns ``{"task", "env_kwargs", "segment_s", "seeds": {str(seed): record}, "compute": {...}}``.
    """
    spec = get_task(task_name)
    segment_s = default_segment_s(spec.name) if segment_s is None else float(segment_s)
    seeds = [int(s) for s in seeds]
    kw = {"segment_s": segment_s, "overrides": dict(overrides or {}), **kwargs}
    t0 = time.perf_counter()
    recs = run_cases(bound_job, [(spec.name, s, kw) for s in seeds], prepare=prebuild_cache, backend=backend, workers=workers,
                     address=address, progress=progress, desc=f"bounds {spec.name}")
    wall = time.perf_counter() - t0
    for k, r in enumerate(recs):
        if spec.primary_metric != "time_to_target_rad":
            r.pop("times", None)  # the columns are k * segment_s, the last one ending at the episode's end
        if "controls" in r and np.asarray(r["controls"]).size > CONTROLS_KEPT_MAX and k >= CONTROLS_KEPT_SEEDS:
            r.pop("controls")
        if k > 0:
            r.pop("history", None)  # the first seed's, for the benchmark's figure
    return {"task": spec.name, "env_kwargs": jsonable(spec.env_kwargs(**(overrides or {}))), "segment_s": segment_s,
            "bound_name": BOUND_NAME, "seeds": {str(r["seed"]): r for r in recs},
            "compute": {"wall_s": wall, "backend": backend, "workers": workers or os.cpu_count(),
                        "solve_s_total": float(sum(r.get("solve_s", 0.0) for r in recs)),
                        "job_s_total": float(sum(r.get("wall_s", 0.0) for r in recs))}}


def trust_checks(task_name: str, seeds, segment_s: float | None = None, refine_s: float | None = None,
                 overrides: dict | None = None, progress: bool = True) -> dict:
    """How far the bound is from the true optimum, on a few seeds: other warm starts and a finer hold.

    For each seed: the bound from the reference's commands (as shipped), from zero control current
    and from the commands plus noise (``noise_a`` 0.3 A); and from the reference's commands with
    the controls held ``refine_s`` (default half of ``segment_s``; 0: no refinement; below the
    task's ``control_dt`` the nodes go to ``refine_s`` too, and the refined value is compared as
    the exact integral, not the trapezoid on the environment's samples). Values are the objective (``J_theta + J_phi``, the drag impulse, the time to target).
    ``start_spread``: (worst - best) / best over the starts; ``refinement_change``: (refined - bound) / bound.
    """
    spec = get_task(task_name)
    segment_s = default_segment_s(spec.name) if segment_s is None else float(segment_s)
    refine_s = segment_s / 2.0 if refine_s is None else refine_s
    out = {"segment_s": segment_s, "refine_s": refine_s, "seeds": {}}
    key = spec.primary_metric

    def value(rec, integral=False):
        n = rec.get("nlp", {})
        if key == "J_phi_theta" and integral:
            return n["J_theta_integral"] + n["J_phi_integral"]
        return n.get(key)

    for seed in seeds:
        ref = reference_episode(spec.name, seed, overrides)
        starts = ("reference", "zero", "reference+noise") if key != "time_to_target_rad" else ("reference", "zero")
        runs = {s: task_bound(spec.name, seed, segment_s, overrides, warm_start=s, reference=ref,
                              flexible_replay=False, keep_controls=False) for s in starts}
        case = seed_case(spec.name, seed, overrides)
        node_dt = None
        if refine_s and refine_s < case.control_dt:
            node_dt = refine_s
        if refine_s:
            runs["refined"] = task_bound(spec.name, seed, refine_s, overrides, reference=ref, node_dt=node_dt,
                                         replay=node_dt is None, flexible_replay=False, keep_controls=False)
        vals = {s: value(r) for s, r in runs.items() if s != "refined" and value(r) is not None}
        sign = -1.0 if spec.maximize else 1.0
        best = min(vals.values(), key=lambda v: sign * v)
        worst = max(vals.values(), key=lambda v: sign * v)
        coarse_int = value(runs["reference"], integral=True)
        fine = value(runs["refined"], integral=node_dt is not None) if refine_s else None
        base = coarse_int if node_dt is not None else value(runs["reference"])
        entry = {"values": vals, "best_start": min(vals, key=lambda s: sign * vals[s]),
                 "start_spread": abs(worst - best) / abs(best) if best else None,
                 "refined_value": fine, "refinement_change": (fine - base) / abs(base) if (fine is not None and base) else None,
                 "refined_compared_with": (f"exact integral of the {segment_s:g} s bound" if node_dt is not None
                                           else "bound"),
                 "solve_s": {s: r.get("solve_s") for s, r in runs.items()},
                 "status": {s: r.get("status") for s, r in runs.items()}}
        out["seeds"][str(seed)] = entry
        if progress:
            print(f"{spec.name} seed {seed}: starts {vals}, spread {entry['start_spread']}, refined {fine} "
                  f"({entry['refinement_change']})", flush=True)
    return out


def check_job(item) -> dict:
    """:func:`trust_checks` of one ``(task, seed, kwargs)`` item (for :func:`tether_env.parallel.run_cases`)."""
    task_name, seed, kwargs = item
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return trust_checks(task_name, [seed], progress=False, **kwargs)["seeds"][str(seed)]
