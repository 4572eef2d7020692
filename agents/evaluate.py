"""The benchmark command: a task's leaderboard of the reference, the hand-made laws, the agents and the bound.

    python -m agents.evaluate --list-tasks
    python -m agents.evaluate --task NAME --episodes N [--json FILE] [--markdown FILE] [--plot FILE]
                              [--env-kwargs K=V ...] [--bounds auto|shipped|compute|none]
                              [--backend local|ray] [--address A] [--workers W] [--agent PATH ...]
                              [--with-shipped] [--policy [NAME=]module:factory ...] [--no-baselines]
    python -m agents.evaluate --task all --episodes N --out-dir DIR
    python -m agents.evaluate [--agent PATH ...] --episodes N     (each agent's task, in turn)

This module assembles the policies and hands them to the harness
(:func:`tether_env.benchmark.score_task`), which runs every episode on every core (or Ray) in
the task's benchmark environment (``tether_env.task(NAME).env_kwargs()``, updated by
``--env-kwargs``) on the held-out seeds (``tether_env.tasks.seeds.HELDOUT``, never used in
training, training-time evaluation, tuning or demonstrations). Rows:

* ``reference`` -- the paper's controller (``baselines.ReferencePolicy``; for ``electrodynamic``:
  the mission current plus the mission-function current, the total clipped to +-1.75 A);
* ``zero`` -- the zero action (for ``electrodynamic``: the mission current alone);
* ``reference_nominal`` -- on a task with a nominal task (the robust one): the reference there;
* the task's hand-made laws (the controllers registered for it, e.g. ``swing_retrieval`` and
  ``receding_horizon`` on the retrieval task; ``--no-baselines`` leaves them out);
* every agent trained for the task (``data/agents/*/config.yaml`` with ``task: NAME`` or
  ``env_kwargs.task == NAME``; default stationkeeping), each in its own env kwargs, with
  ``reference_in_<agent>_env`` beside it when those differ from the task's (``--agent`` replaces
  the shipped agents; ``--with-shipped`` scores both);
* every ``--policy`` given: a factory ``factory(config) -> policy`` (any object with SB3's
  ``predict``, or a callable observation -> action);
* ``optimal_rigid`` -- the bound (``baselines.optimal.task_bound``), read from
  ``data/bounds/bounds_<task>.json`` for the seeds that have one (``--bounds``), and
  ``open_loop_optimal_flexible`` -- its controls replayed on the flexible model (information).

Without ``--task`` the agents given (or the shipped ones) are grouped by the task they were
trained for, and each task's leaderboard is scored with those agents.
"""
from __future__ import annotations

import argparse
import functools
import importlib
import json
import os
import sys
import warnings
from dataclasses import dataclass

from baselines.controllers import CONTROLLERS, make_controller, scored_controllers
from baselines.optimal import BOUND_NAME, bound_data_path, bound_job, load_bounds
from tether_env.benchmark import (
    BoundSource, PolicyEntry, plot_task_histories, resolve_factory, run_episode, score_task, task_json, task_markdown,
    zero_policy,
)
from tether_env.benchmark import EpisodeJob as HarnessJob
from tether_env.env import parse_env_kwargs
from tether_env.env.config import EnvConfig
from tether_env.tasks import DEFAULT_TASK, benchmark_tasks, task
from tether_env.tasks.seeds import EVALUATION, HELDOUT

from .agent_policy import agent_factory
from .io import AgentLoadError, _resolve, agent_name, read_config, shipped_agents, starts_from

HELDOUT_SEED0 = HELDOUT.first  # kept for code that imports it from here
EVAL_SEED0 = EVALUATION.first
BOUND_DESCRIPTION = ("the bound: the best open-loop controls of the rigid model from each seed's initial state, "
                     "with full knowledge (baselines.optimal.task_bound)")
FLEXIBLE_DESCRIPTION = ("the bound's controls replayed on the flexible model (the reel's length tracked): what the "
                        "tether's flexibility does to them (information, not a bound)")
REFERENCE = functools.partial(make_controller, "reference", wave_absorbing=True)  # the yardstick's factory


@dataclass(frozen=True)
class BoundJob:
    """The bound of one seed, solved now (a job of the harness's pool)."""

    task: str
    seed: int
    overrides: dict

    def run(self) -> dict:
        return bound_job((self.task, self.seed, {"overrides": self.overrides}))


def policy_factory(kind: str, payload=None):
    """The factory of a policy named the old way: ``kind`` ``"reference"`` (``payload``: wave absorption on),
    ``"zero"``, ``"baseline"`` (``payload``: a controller name, or ``(name, {gain: value})``) or ``"agent"``
    (``payload``: a run directory or model zip)."""
    if kind == "reference":
        return functools.partial(make_controller, "reference", wave_absorbing=bool(payload))
    if kind == "zero":
        return zero_policy
    if kind == "baseline":
        name, gains = (payload, {}) if isinstance(payload, str) else payload
        return functools.partial(make_controller, name, **dict(gains))
    if kind == "agent":
        return agent_factory(payload)
    raise ValueError(f"kind must be 'agent', 'reference', 'baseline' or 'zero', got {kind!r}")


@dataclass(frozen=True)
class EpisodeJob:
    """Deprecated (until 0.3): the harness's :class:`tether_env.benchmark.EpisodeJob` takes a policy factory;
    :func:`policy_factory` gives one for this job's ``kind`` and ``payload``."""

    name: str
    kind: str
    payload: object
    env_id: str
    env_kwargs: dict
    seed: int
    keep_history: bool = False
    task_metrics: bool = False


def run_job(job: EpisodeJob) -> dict:
    """Deprecated (until 0.3): :func:`tether_env.benchmark.run_episode` of the job's policy factory."""
    warnings.warn("agents.evaluate.EpisodeJob/run_job are deprecated: use tether_env.benchmark.EpisodeJob with a "
                  "policy factory (agents.evaluate.policy_factory) and run_episode", DeprecationWarning, stacklevel=2)
    return run_episode(HarnessJob(job.name, policy_factory(job.kind, job.payload), job.env_kwargs, job.seed,
                                  job.keep_history))


def trained_task(config: dict) -> str:
    """The task a saved agent was trained for, from its ``config.yaml`` mapping: ``task``, else
    ``env_kwargs["task"]``, else the default task (``ValueError`` for a task that is not registered)."""
    return task(config.get("task") or (config.get("env_kwargs") or {}).get("task") or DEFAULT_TASK).name


def task_agents(task_name: str, paths=None) -> list[tuple[str, str, dict, str]]:
    """``(name, path, env kwargs, starts_from)`` of the agents trained for ``task_name`` (``config.yaml``: ``task``, or
    ``env_kwargs["task"]``, default the default task) among ``paths`` (``None``: the shipped agents;
    ``[]``: none). The configuration is read without unpickling anything."""
    want = task(task_name).name
    out = []
    for path in (shipped_agents() if paths is None else paths):
        run_dir, model_path = _resolve(path)
        cfg = read_config(run_dir)
        kw = dict(cfg.get("env_kwargs") or {})
        try:
            t = trained_task(cfg)
        except ValueError:
            continue
        if t == want:
            out.append((agent_name(run_dir, model_path, cfg), path, kw, starts_from(cfg)))
    return out


def user_policies(specs) -> list[PolicyEntry]:
    """``--policy [NAME=]module:factory`` entries (the factory is imported here, to fail early)."""
    out = []
    for spec in specs or []:
        name, _, target = spec.rpartition("=") if "=" in spec else ("", "", spec)
        resolve_factory(target)
        out.append(PolicyEntry(name or target.rpartition(":")[2], target,
                               description=f"a user's policy ({target})", starts_from="user"))
    return out


def task_entries(spec, agent_paths=None, baselines: bool = True, policies=()) -> list[PolicyEntry]:
    """The rows beside the reference and the zero policy: the task's hand-made laws, its agents, the user's."""
    entries = []
    if baselines:
        entries += [PolicyEntry(name, functools.partial(make_controller, name), description=CONTROLLERS[name].description,
                                starts_from="hand-made law")
                    for name in scored_controllers(spec.name)]
    entries += [PolicyEntry(name, agent_factory(path), env_kwargs=kw, agent=True, starts_from=origin)
                for name, path, kw, origin in task_agents(spec.name, agent_paths)]
    return entries + list(policies)


def bound_source(spec, env_kwargs: dict, seeds, bounds: str, overrides: dict) -> tuple[BoundSource | None, list]:
    """The bound of the run (``bounds``: ``"shipped"``, ``"compute"``, ``"auto"``, ``"none"``) and notes."""
    if bounds not in ("auto", "shipped", "compute", "none"):
        raise ValueError(f"bounds must be 'auto', 'shipped', 'compute' or 'none', got {bounds!r}")
    if bounds == "none":
        return None, []
    notes = []
    shipped = load_bounds(spec.name) if bounds in ("auto", "shipped") else None
    if shipped is not None and shipped.get("env_kwargs") != json.loads(json.dumps(env_kwargs)):
        notes.append(f"the shipped bounds ({os.path.relpath(bound_data_path(spec.name))}) are for the task's "
                     f"benchmark kwargs {json.dumps(shipped.get('env_kwargs'))}, not these")
        shipped = None
    records = {s: r for s, r in shipped["seeds"].items() if int(s) in seeds} if shipped is not None else {}
    jobs = ()
    if bounds == "compute" or (bounds == "auto" and shipped is None):
        jobs = tuple(BoundJob(spec.name, s, overrides) for s in seeds if str(s) not in records)
    source = "shipped" if shipped is not None and not jobs else "computed"
    return BoundSource(BOUND_NAME, BOUND_DESCRIPTION, records, jobs, source, FLEXIBLE_DESCRIPTION,
                       f"python -m baselines.optimal --task {spec.name} --seeds {len(seeds)}"), notes


def task_benchmark(name: str, episodes: int, seed0: int = HELDOUT.first, overrides: dict | None = None,
                   agent_paths=None, bounds: str = "auto", backend: str = "local", workers: int | None = None,
                   address: str | None = None, progress: bool = True, baselines: bool = True,
                   policies=()) -> dict:
    """Score every policy of task ``name`` on the seeds ``seed0 + k`` (``k < episodes``): see the module
    docstring for the rows; :func:`tether_env.benchmark.score_task` for the result."""
    spec = task(name) if name in benchmark_tasks() else None
    if spec is None:
        raise ValueError(f"unknown benchmark task {name!r}; the benchmark tasks are: {', '.join(benchmark_tasks())}")
    overrides = dict(overrides or {})
    seeds = [seed0 + k for k in range(episodes)]
    bound, notes = bound_source(spec, spec.env_kwargs(**overrides), seeds, bounds, overrides)
    return score_task(spec.name, REFERENCE, CONTROLLERS["reference"].description,
                      task_entries(spec, agent_paths, baselines, policies), episodes, seed0,
                      overrides, bound, backend, workers, address, progress, extra_notes=notes)


def score_policy(factory, task_name: str, name: str = "policy", episodes: int = 50, seed0: int = HELDOUT.first,
                 overrides: dict | None = None, bounds: str = "shipped", backend: str = "local",
                 workers: int | None = None, address: str | None = None, progress: bool = False) -> dict:
    """The leaderboard row of one policy on benchmark task ``task_name``.

    ``factory(config) -> policy`` (or a ``"module:attribute"`` string naming one) builds the policy
    in each worker from the environment's :class:`tether_env.EnvConfig`; the policy has SB3's
    ``predict`` or is a callable observation -> action. It is scored, beside the reference on the
    same seeds ``seed0 + k`` (``k < episodes``; default the held-out ones), in the task's benchmark
    environment updated by ``overrides``. ``bounds``: as ``--bounds`` (``"shipped"``: the shipped
    bound where it applies to these env kwargs, else none; ``"none"``; ``"auto"`` and ``"compute"``
    solve missing ones, minutes a seed).

    Returns the row as the leaderboard's JSON holds it: the means and ``_std`` of the metrics,
    ``success``, ``failures``, ``episodes``, ``per_seed``, ``ratio_to_reference`` and
    ``ratio_to_bound`` (``None`` without a bound). The whole leaderboard is :func:`task_benchmark`.
    """
    entry = PolicyEntry(name, factory, description=f"a user's policy ({factory if isinstance(factory, str) else name})",
                        starts_from="user")
    res = task_benchmark(task_name, episodes, seed0, overrides, agent_paths=[], bounds=bounds, backend=backend,
                         workers=workers, address=address, progress=progress, baselines=False, policies=[entry])
    return res["policies"][name]


def write_outputs(res: dict, json_path: str | None, markdown_path: str | None, plot_path: str | None) -> dict:
    """Print the table; write its Markdown, JSON and figure where asked; the JSON's content."""
    md = task_markdown(res)
    print(md)
    print(f"wall time {res['wall_s']:.0f} s", file=sys.stderr)
    out = task_json(res)
    for path, text in ((markdown_path, md), (json_path, json.dumps(out, indent=1) + "\n")):
        if path:
            os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
            with open(path, "w") as f:
                f.write(text)
    plot = plot_path or (os.path.splitext(json_path)[0] + ".png" if json_path else None)
    if plot:
        plot_task_histories(res, plot)
    return out


def run_task_cli(args, p, agent_paths=None) -> dict:
    """``--task NAME``: :func:`task_benchmark`, printed and written; ``--task all``: every benchmark task."""
    if args.task == "all":
        if args.json or args.markdown or args.plot:
            p.error("--task all writes one file per task: use --out-dir instead of --json/--markdown/--plot")
        return {name: run_task_cli(argparse.Namespace(**{**vars(args), "task": name}), p, agent_paths)
                for name in benchmark_tasks()}
    if args.out_dir:
        args.json = args.json or os.path.join(args.out_dir, f"{args.task}.json")
        args.markdown = args.markdown or os.path.join(args.out_dir, f"{args.task}.md")
    paths = args.agent if agent_paths is None else agent_paths
    if args.with_shipped and paths is not None:
        paths = list(paths) + [s for s in shipped_agents() if s not in paths]
    try:
        res = task_benchmark(args.task, args.episodes, args.seed0, parse_env_kwargs(args.env_kwargs),
                             paths, args.bounds, args.backend,
                             args.workers, args.address, baselines=not args.no_baselines,
                             policies=user_policies(args.policy))
    except (ConnectionError, ImportError, ValueError, TypeError) as e:
        p.error(str(e))
    return write_outputs(res, args.json, args.markdown, args.plot)


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m agents.evaluate", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--task", default=None, help="a benchmark task (--list-tasks) or 'all'; default: the task of "
                   "each agent given (or shipped)")
    p.add_argument("--agent", action="append", default=None,
                   help="run directory or model zip (repeatable), also a run's checkpoint "
                        "(RUN/checkpoints/rl_model_<N>_steps.zip, with the statistics saved beside it); default: the "
                        "agents in data/agents/. SB3 files are pickles: only load trusted agents.")
    p.add_argument("--with-shipped", action="store_true",
                   help="score the task's shipped agents (data/agents/) beside the agents given with --agent")
    p.add_argument("--policy", action="append", default=None, metavar="[NAME=]MODULE:FACTORY",
                   help="a policy factory to score beside the others (repeatable): factory(config) returns an "
                        "object with SB3's predict, or a callable observation -> action")
    p.add_argument("--episodes", type=int, default=10, help="episodes per policy (default 10)")
    p.add_argument("--seed0", type=int, default=HELDOUT.first, help="first seed (default: the held-out seeds')")
    p.add_argument("--env-kwargs", nargs="*", default=None,
                   help="overrides of the env kwargs: JSON dict or key=value pairs (e.g. duration=0.5)")
    p.add_argument("--json", default=None, help="write the results to this JSON file")
    p.add_argument("--markdown", default=None, help="write the Markdown table to this file")
    p.add_argument("--plot", default=None, help="PNG of one episode's time histories (default: next to --json)")
    p.add_argument("--out-dir", default=None, help="write <task>.json, <task>.md and <task>.png here")
    p.add_argument("--bounds", default="auto", choices=("auto", "shipped", "compute", "none"),
                   help="the bound from data/bounds (shipped), solved now (compute), shipped when it applies to "
                        "these env kwargs else solved (auto, the default), or none")
    p.add_argument("--no-baselines", action="store_true", help="leave out the task's hand-made laws (retrieval: "
                   "swing_retrieval, receding_horizon, minutes an episode), e.g. to score a run on tuning seeds: "
                   "--task retrieval --agent RUN --seed0 20000 --bounds none --no-baselines")
    p.add_argument("--backend", default="local", choices=("local", "ray"),
                   help="run the episodes as local processes or as Ray tasks (pip install -e '.[ray]')")
    p.add_argument("--address", default=None,
                   help="Ray cluster to use (e.g. ray://head:10001 or auto); default: a local Ray instance")
    p.add_argument("--workers", type=int, default=None, help="local worker processes (default: every core)")
    p.add_argument("--list-tasks", action="store_true", help="print the benchmark task names, one a line, and exit")
    return p


def check_env_kwargs(p: argparse.ArgumentParser, env_kwargs, task_names) -> dict:
    """The parsed ``--env-kwargs``, checked by building each task's environment configuration with them
    (:class:`tether_env.env.config.EnvConfig`), so that a typo or a bad value fails at once, here, with
    argparse's message, not in the worker processes."""
    try:
        overrides = parse_env_kwargs(env_kwargs)
    except ValueError as e:
        p.error(f"--env-kwargs: {e}")
    for name in task_names:
        try:
            EnvConfig.from_kwargs(**task(name).env_kwargs(**overrides))
        except (TypeError, ValueError) as e:
            p.error(f"--env-kwargs: {e}")
    return overrides


def main(argv=None) -> dict:
    p = parser()
    args = p.parse_args(argv)
    if args.address is not None and args.backend != "ray":
        p.error("--address needs --backend ray")
    if args.list_tasks:
        print("\n".join(benchmark_tasks()))
        return {"tasks": list(benchmark_tasks())}
    if args.episodes < 1:
        p.error(f"--episodes must be at least 1, got {args.episodes}")
    if args.workers is not None and args.workers < 1:
        p.error(f"--workers must be at least 1, got {args.workers}")
    if args.task is not None:
        try:
            names = benchmark_tasks() if args.task == "all" else [task(args.task).name]
        except ValueError as e:
            p.error(str(e))
        check_env_kwargs(p, args.env_kwargs, names)
        return run_task_cli(args, p)
    if args.out_dir is None and (args.json or args.markdown or args.plot):
        p.error("without --task the agents' tasks are scored in turn: use --out-dir instead of --json/--markdown/"
                "--plot, or give --task")
    paths = args.agent if args.agent else shipped_agents()
    by_task: dict[str, list] = {}
    for path in paths:
        try:
            cfg = read_config(_resolve(path)[0])
        except (AgentLoadError, FileNotFoundError) as e:
            p.error(f"cannot load agent: {e}")
        name = trained_task(cfg)
        by_task.setdefault(name, []).append(path)
    check_env_kwargs(p, args.env_kwargs, list(by_task))
    return {name: run_task_cli(argparse.Namespace(**{**vars(args), "task": name}), p, group)
            for name, group in by_task.items()}


_MOVED = {name: "agents.training.evaluation" for name in (
    "METRICS", "PerEnvPolicy", "ZeroPolicy", "evaluate_agent", "evaluate_reference", "evaluate_zero", "reference_venv",
    "run_episodes", "summarize")}


def __getattr__(name):
    """Names that moved (the training-time evaluation), until 0.3, with a ``DeprecationWarning``."""
    if name in _MOVED:
        warnings.warn(f"agents.evaluate.{name} is deprecated and will be removed in 0.3: use {_MOVED[name]}.{name}",
                      DeprecationWarning, stacklevel=2)
        return getattr(importlib.import_module(_MOVED[name]), name)
    raise AttributeError(f"module 'agents.evaluate' has no attribute {name!r}")


if __name__ == "__main__":
    main()
