"""Is a policy's benchmark score converged in the integrator step? (``python tools/step_convergence.py``)

Runs one policy on a task's benchmark environment at the default integrator step and at smaller
ones (``time_step``), on the same seeds, and prints per step the successes, the mean of the
task's primary metric and, for each pair of steps, on how many seeds the episode's outcome
(success or not) is the same. A chaotic phase (the late retrieval) makes single episodes differ
between steps while the rates agree; a score that moves with the step is a numerical one.

    python tools/step_convergence.py                          # swing retrieval law, retrieval, 50 tuning seeds
    python tools/step_convergence.py --policy reference --task deployment --seeds 20
    python tools/step_convergence.py --agent data/agents/ppo_deployment_s0 --seed0 1000000   # a saved agent

An agent (``--agent RUN_DIR``) runs in the env kwargs it was trained in (its ``config.yaml``), as the
benchmark scores it, with only ``time_step`` changed; its task is the one it was trained for.
"""
from __future__ import annotations

import argparse
import itertools
import time

import numpy as np

from agents.evaluate import policy_factory, trained_task
from agents.io import _resolve, read_config
from tether_env.benchmark import EpisodeJob, run_jobs
from tether_env.tasks import benchmark_tasks, task
from tether_env.tasks.seeds import HELDOUT, TUNING

POLICIES = ("swing_retrieval", "reference", "zero")


def _job(policy: str, task_name: str, seed: int, time_step: float) -> EpisodeJob:
    """The benchmark harness's episode (:class:`tether_env.benchmark.EpisodeJob`) at integrator step ``time_step``."""
    kind, payload = {"reference": ("reference", True), "zero": ("zero", None)}.get(policy, ("baseline", policy))
    return EpisodeJob(policy, policy_factory(kind, payload), task(task_name).env_kwargs(time_step=time_step), int(seed))


def agent_task(path: str) -> tuple[str, dict]:
    """``(task name, env kwargs)`` the saved agent at ``path`` was trained with (read without unpickling)."""
    cfg = read_config(_resolve(path)[0])
    try:
        name = trained_task(cfg)
    except ValueError:
        name = None
    if name not in benchmark_tasks():
        raise ValueError(f"--agent {path!r} was not trained for a benchmark task ({', '.join(benchmark_tasks())})")
    return name, dict(cfg.get("env_kwargs") or {})


def _agent_job(path: str, env_kwargs: dict, seed: int, time_step: float) -> EpisodeJob:
    """The saved agent's episode in its own env kwargs at integrator step ``time_step``."""
    return EpisodeJob(path, policy_factory("agent", path), {**env_kwargs, "time_step": time_step}, int(seed))


def main(argv=None) -> dict:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--policy", default="swing_retrieval", choices=POLICIES)
    p.add_argument("--agent", default=None, metavar="RUN_DIR",
                   help="a saved agent (run directory) instead of --policy; its own task and env kwargs")
    p.add_argument("--task", default=None, help="benchmark task (default retrieval, or the agent's)")
    p.add_argument("--seeds", type=int, default=50, help="number of seeds, from --seed0")
    p.add_argument("--seed0", type=int, default=TUNING.first,
                   help=f"first seed (default {TUNING.first}, the tuning seeds; the held-out ones are "
                        f"{HELDOUT.first}..)")
    p.add_argument("--steps", type=float, nargs="+", default=[1.0, 0.5, 0.25], help="integrator steps [s]")
    p.add_argument("--workers", type=int, default=None)
    args = p.parse_args(argv)
    agent_kwargs = None
    if args.agent is not None:
        try:
            agent_name, agent_kwargs = agent_task(args.agent)
        except (ValueError, OSError) as e:
            p.error(str(e))
        if args.task is not None and args.task != agent_name:
            p.error(f"--task {args.task!r} differs from the task {agent_name!r} the agent was trained for")
        args.task = agent_name
    args.task = args.task or "retrieval"
    if args.task not in benchmark_tasks():
        p.error(f"--task must be one of {', '.join(benchmark_tasks())}, got {args.task!r}")
    if args.seeds < 1:
        p.error(f"--seeds must be >= 1, got {args.seeds}")
    if any(not (0.0 < s <= 10.0) for s in args.steps):
        p.error(f"--steps must be in (0, 10] s, got {args.steps}")
    t0 = time.perf_counter()
    primary = task(args.task).primary_metric
    if agent_kwargs is None:
        items = [_job(args.policy, args.task, args.seed0 + k, float(s)) for s in args.steps for k in range(args.seeds)]
    else:
        items = [_agent_job(args.agent, agent_kwargs, args.seed0 + k, float(s))
                 for s in args.steps for k in range(args.seeds)]
    episodes = run_jobs(items, workers=args.workers, progress=True, desc="episodes")
    res = [{"seed": job.seed, "time_step": float(job.env_kwargs["time_step"]), "success": bool(e["success"]),
            "primary": e[primary]} for job, e in zip(items, episodes)]
    out = {}
    print(f"{args.agent or args.policy} on {args.task}, seeds {args.seed0}..{args.seed0 + args.seeds - 1}")
    for s in args.steps:
        rs = [r for r in res if r["time_step"] == s]
        out[s] = {r["seed"]: r for r in rs}
        print(f"  time_step {s:g} s: success {sum(r['success'] for r in rs)} of {len(rs)}, "
              f"{primary} {np.mean([r['primary'] for r in rs]):.4g}")
    for a, b in itertools.combinations(args.steps, 2):
        same = sum(out[a][k]["success"] == out[b][k]["success"] for k in out[a])
        print(f"  {a:g} s vs {b:g} s: the same outcome on {same} of {args.seeds} seeds")
    print(f"wall {time.perf_counter() - t0:.0f} s")
    return out


if __name__ == "__main__":
    main()
