"""``python -m baselines.optimal``: the benchmark's per-seed bounds of one task (``--task``), or the
Case 2 study against the reference law (and with ``--retrieval`` the Case 3 retrieval).

    nice -n 19 python -m baselines.optimal [--retrieval] [--quick] [--out FILE.json]
    nice -n 19 python -m baselines.optimal --task NAME --seeds 50 --checks 3 --out data/bounds/bounds_NAME.json
"""
from __future__ import annotations

import argparse
import json
import os
import time

from tether_env.env import parse_env_kwargs, prebuild_cache
from tether_env.parallel import run_cases
from tether_env.tasks import task as get_task
from tether_env.tasks.seeds import HELDOUT

from .batch import check_job, compute_task_bounds
from .storage import bound_data_path, bounds_summary, jsonable, load_bounds, write_bounds
from .studies import retrieval_study, stationkeeping_study, study_markdown
from .task_bounds import default_segment_s


def bounds_main(args) -> dict:
    """``python -m baselines.optimal --task NAME ...``: the bounds of held-out seeds, written as JSON."""
    spec = get_task(args.task)
    overrides = parse_env_kwargs(args.env_kwargs)
    seed0 = HELDOUT.first if args.seed0 is None else args.seed0
    seeds = [seed0 + k for k in range(args.seeds)]
    out = args.out or bound_data_path(spec.name)
    segment_s = default_segment_s(spec.name) if args.segment_s is None else args.segment_s
    old = load_bounds(spec.name, out) if args.resume else None
    if old is not None and (old.get("env_kwargs") != jsonable(spec.env_kwargs(**overrides))
                            or old.get("segment_s") != segment_s):
        raise SystemExit(f"{out} holds bounds for other env kwargs or segments; not resuming")
    todo = [s for s in seeds if old is None or str(s) not in old["seeds"]
            or str(old["seeds"][str(s)].get("status", "")).startswith("error")]
    t0 = time.perf_counter()
    data = compute_task_bounds(spec.name, todo, segment_s, overrides, backend=args.backend, workers=args.workers,
                               address=args.address, flexible_replay=not args.no_flexible)
    if old is not None:
        merged = dict(old["seeds"])
        merged.update(data["seeds"])
        data["seeds"] = {str(s): merged[str(s)] for s in sorted(int(k) for k in merged)}
        c = old.get("compute", {})
        data["compute"]["wall_s"] += c.get("wall_s", 0.0)
        data["compute"]["solve_s_total"] += c.get("solve_s_total", 0.0)
        data["compute"]["job_s_total"] += c.get("job_s_total", 0.0)
        if "checks" in old and not args.checks:
            data["checks"] = old["checks"]
    if args.checks:
        kw = {"segment_s": segment_s, "overrides": overrides}
        if args.refine_s is not None:
            kw["refine_s"] = args.refine_s
        check_seeds = seeds[: args.checks]
        t1 = time.perf_counter()
        res = run_cases(check_job, [(spec.name, s, kw) for s in check_seeds], prepare=prebuild_cache, backend=args.backend,
                        workers=args.workers, address=args.address, desc=f"checks {spec.name}")
        opts = f"--checks {args.checks}" + (f" --refine-s {args.refine_s:g}" if args.refine_s is not None else "")
        data["checks"] = {"segment_s": segment_s, "refine_s": kw.get("refine_s", segment_s / 2.0), "options": opts,
                          "seeds": {str(s): r for s, r in zip(check_seeds, res)}, "wall_s": time.perf_counter() - t1}
    data["compute"]["this_run_wall_s"] = time.perf_counter() - t0
    parts = [f"python -m baselines.optimal --task {spec.name} --seeds {args.seeds}"]
    if seed0 != HELDOUT.first:
        parts.append(f"--seed0 {seed0}")
    if args.segment_s is not None:
        parts.append(f"--segment-s {args.segment_s:g}")
    if "checks" in data and data["checks"].get("options"):
        parts.append(data["checks"]["options"])
    if args.env_kwargs:
        parts.append("--env-kwargs " + " ".join(args.env_kwargs))
    parts.append(f"--out {os.path.relpath(out) if not os.path.isabs(args.out or '') else out}")
    write_bounds(data, out, " ".join(parts))
    summary = bounds_summary(data)
    print(summary)
    return data


def main(argv=None) -> dict:
    parser = argparse.ArgumentParser(
        prog="python -m baselines.optimal",
        description="Optimal-control bounds on the rigid model: the benchmark's per-seed bounds (--task), or the "
                    "Case 2 study against the reference law (no --task)")
    parser.add_argument("--task", default=None, help="benchmark task: compute its bounds for held-out seeds")
    parser.add_argument("--seeds", type=int, default=50, help="with --task: how many held-out seeds")
    parser.add_argument("--seed0", type=int, default=None,
                        help=f"with --task: first seed (default the held-out {HELDOUT.first})")
    parser.add_argument("--segment-s", type=float, default=None,
                        help="with --task: control hold [s] (default the task's control_dt; 60 s for retrieval)")
    parser.add_argument("--checks", type=int, default=0,
                        help="with --task: trust checks (other warm starts, finer hold) on the first K seeds")
    parser.add_argument("--refine-s", type=float, default=None, help="with --checks: the finer hold [s]")
    parser.add_argument("--env-kwargs", nargs="*", default=None, help="with --task: overrides, key=value")
    parser.add_argument("--resume", action="store_true", help="with --task: keep the seeds already in --out")
    parser.add_argument("--no-flexible", action="store_true", help="with --task: skip the replay on the flexible model")
    parser.add_argument("--backend", default="local", choices=("local", "ray"))
    parser.add_argument("--address", default=None, help="Ray cluster address (--backend ray)")
    parser.add_argument("--workers", type=int, default=None, help="local worker processes (default: every core)")
    parser.add_argument("--quick", action="store_true", help="2 rad with 120 s segments (a smoke test, not the numbers)")
    parser.add_argument("--retrieval", action="store_true", help="also the minimum-time retrieval to 0.4 km")
    parser.add_argument("--out", default=None, help="write the JSON here (with --task: default "
                        "data/bounds/bounds_<task>.json)")
    args = parser.parse_args(argv)
    if args.task is not None:
        try:
            return bounds_main(args)
        except ValueError as e:
            parser.error(str(e))
    kw = dict(duration_rad=2.0, segment_s=120.0, refine_s=60.0) if args.quick else {}
    t0 = time.perf_counter()
    study = stationkeeping_study(**kw)
    study["wall_s"] = time.perf_counter() - t0
    print(study_markdown(study))
    if args.retrieval:
        t1 = time.perf_counter()
        study["retrieval"] = retrieval_study(**kw)
        study["retrieval"]["wall_s"] = time.perf_counter() - t1
    study["wall_s"] = time.perf_counter() - t0
    print(f"wall time {study['wall_s']:.0f} s")
    if args.out:
        with open(args.out, "w") as fh:
            json.dump(study, fh, indent=1)
    return study
