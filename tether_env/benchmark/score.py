"""The task benchmark: every policy of a task on the same seeded episodes, as a leaderboard.

:func:`score_task` takes the task, its reference (a policy factory: the row every ratio is
taken against), the other policies (:class:`PolicyEntry`) and optionally the bound
(:class:`BoundSource`), runs every episode on every core, and returns the rows with their ratios
to the reference and the bound, the derived comparisons and notes. It knows nothing of where the
policies come from: the benchmark command (``python -m agents.evaluate``) assembles them.

Rows, in order: ``reference``, ``zero``, ``reference_nominal`` (a task with a ``nominal`` task:
the reference there, same seeds), the entries; for an entry in env kwargs other than the task's,
``reference_in_<name>_env`` beside it (its ratio is to that row); for an agent entry in the task's
own kwargs on a task with a nominal one, ``<name>_nominal``; then the bound's rows.
"""
from __future__ import annotations

import dataclasses
import json
import time
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..env.config import EnvConfig
from ..provenance import machine_line
from ..sim.params import TetherParams
from ..tasks import DEFAULT_TASK, Task, benchmark_tasks, task
from ..tasks.seeds import HELDOUT
from .format import fmt, label
from .harness import EpisodeJob, run_jobs
from .policies import zero_policy
from .rows import bound_rows, ratio_on_common_seeds, seed_groups, summarize
from .stats import paired_difference, rise_difference, seed_interval

ZERO_DESCRIPTION = ("zero action: no control current (the mission current alone where there is one), the reel at "
                    "the equilibrium tension")


@dataclass(frozen=True)
class PolicyEntry:
    """A policy to score: its row name, its factory (``factory(config) -> policy``), the env kwargs it
    runs in (``None``: the task's benchmark kwargs), a one-line description, and whether it is a
    trained agent (agents are grouped by training seed, ``<name>_s<k>``, and scored on the nominal
    task too), and what it starts from (an agent's ``scratch``, ``residual:<law>`` or
    ``clone:<teacher>``; a law's or a bound's kind)."""

    name: str
    factory: Any
    env_kwargs: dict | None = None
    description: str = ""
    agent: bool = False
    starts_from: str = ""


@dataclass(frozen=True)
class BoundSource:
    """The bound of the task's seeds: records per seed (``{str(seed): record}``, e.g. shipped) and jobs
    (objects with ``run() -> record``) that compute the seeds without one, run in the same pool."""

    name: str
    description: str
    records: dict = field(default_factory=dict)
    jobs: tuple = ()
    source: str = "shipped"
    flexible_description: str = ""
    recompute_hint: str = ""
    notes: tuple = ()


def canonical_kwargs(kw: dict) -> dict:
    """Env kwargs as the environment resolves them (``task`` included, tuples as lists): comparable."""
    kw = dict(kw)
    kw["task"] = task(kw.get("task", DEFAULT_TASK)).name
    return json.loads(json.dumps(kw, sort_keys=True))


def kwarg_default(key: str):
    """The environment's default of env kwarg ``key`` (an ``EnvConfig`` or ``TetherParams`` field)."""
    for cls in (EnvConfig, TetherParams):
        for f in dataclasses.fields(cls):
            if f.name == key:
                if f.default is not dataclasses.MISSING:
                    return f.default
                if f.default_factory is not dataclasses.MISSING:
                    return f.default_factory()
    raise KeyError(f"env kwarg {key!r} has no default")


def nominal_kwargs(spec: Task, kw: dict, task_kw: dict, overrides: dict) -> dict:
    """An agent's env kwargs ``kw`` on the nominal task of ``spec``: what the task's benchmark kwargs
    ``task_kw`` add to the nominal's (randomization, sensor noise, ...) set back to the defaults (an
    agent's loader merges kwargs into its own, so leaving them out would keep them)."""
    nominal = task(spec.nominal).env_kwargs(**overrides)
    out = {**kw, **nominal}
    for key in set(task_kw) - set(nominal):
        out[key] = kwarg_default(key)
    return out


def _plan(spec: Task, reference: Any, reference_description: str, entries, env_kwargs: dict, overrides: dict):
    """The rows to run: ``[(name, factory, kwargs, description, starts_from)]``, the agents ``[(name, in
    the task's kwargs)]``, ``{agent: its nominal row}`` and notes."""
    plan = [("reference", reference, env_kwargs, reference_description, "the paper's law"),
            ("zero", zero_policy, env_kwargs, ZERO_DESCRIPTION, "")]
    if spec.nominal:
        plan.append(("reference_nominal", reference, task(spec.nominal).env_kwargs(**overrides),
                     f"the reference on the nominal task ({spec.nominal}), same seeds: the randomized task's cost "
                     f"rise is measured against it", "the paper's law"))
    agents, nominal_of, notes = [], {}, []
    for e in entries:
        name = e.name
        while name in [p[0] for p in plan]:
            name += "_2"
        kw = dict(env_kwargs) if e.env_kwargs is None else {**e.env_kwargs, **overrides}
        plan.append((name, e.factory, kw, e.description or ("trained agent" if e.agent else ""), e.starts_from))
        same = canonical_kwargs(kw) == canonical_kwargs(env_kwargs)
        if e.agent:
            agents.append((name, same))
        if same and e.agent and spec.nominal:  # the agent on the nominal task too: its own cost rise
            nominal_of[name] = f"{name}_nominal"
            plan.append((nominal_of[name], e.factory, nominal_kwargs(spec, kw, env_kwargs, overrides),
                         f"that agent on the nominal task ({spec.nominal}), same seeds", e.starts_from))
        if not same:
            plan.append((f"reference_in_{name}_env", reference, kw, "the reference policy in that agent's env kwargs",
                         "the paper's law"))
            notes.append(f"{name} was trained with env kwargs {json.dumps(e.env_kwargs)}, not the task's benchmark "
                         f"kwargs: it is scored in its own (with the overrides), next to reference_in_{name}_env, the "
                         f"reference policy in the same env; its ratio to the bound is not defined")
    return plan, agents, nominal_of, notes


def _bound_checks(spec: Task, brecs: dict, bound_recs: dict, reference_episodes, bound: BoundSource) -> list[str]:
    """Notes: the bound against this run's reference, seed by seed (stale records, seeds where it is worse)."""
    primary = spec.primary_metric
    ref_seed = {str(e["seed"]): e for e in reference_episodes}
    stale, worse = [], []
    largest = 0.0  # the largest relative difference of a stale record
    sign = -1.0 if spec.maximize else 1.0
    for s, r in brecs.items():
        e = ref_seed.get(s)
        if e is None:
            continue
        stored = bound_recs[s].get("reference", {})
        differs = False
        for k in (primary, "J_I"):
            a, b = stored.get(k), e.get(k)
            if a is not None and b is not None:
                rel = abs(a - b) / max(abs(a), abs(b), 1e-12)
                if rel > 1e-9:
                    differs = True
                    largest = max(largest, rel)
        if differs:
            stale.append(s)
        if e.get(primary) is not None and sign * (r[primary] - e[primary]) > 0:
            worse.append(s)
    notes = []
    if stale:
        notes.append(f"WARNING: on {len(stale)} seeds the reference's {primary} or J_I differs from the one the "
                     f"bounds were computed with, by up to {largest:.2g} of its value: the environment changed since; "
                     f"recompute them ({bound.recompute_hint})")
    if worse:
        notes.append(f"on {len(worse)} seeds the bound is worse than the reference ({', '.join(worse)})")
    elif brecs:
        notes.append(f"the bound is at least as good as the reference on every one of its {len(brecs)} seeds")
    return notes


def _add_bound_rows(rows, histories, bound: BoundSource, bound_recs: dict, seeds, primary, env_kwargs):
    """The bound's row and its flexible replay's into ``rows``; the records used, notes."""
    brows, brecs, notes = bound_rows(bound_recs, seeds, primary)
    plain_kw = json.loads(json.dumps(env_kwargs))
    if "bound" in brows:
        rows[bound.name] = {**brows["bound"], "env_kwargs": plain_kw, "description": bound.description,
                            "source": bound.source, "starts_from": "optimal control"}
        h = bound_recs.get(str(seeds[0]), {}).get("history")
        if h:
            histories[bound.name] = {k: np.asarray(v, dtype=float) for k, v in h.items()}
    if "flexible" in brows:
        rows["open_loop_optimal_flexible"] = {**brows["flexible"], "env_kwargs": plain_kw,
                                              "description": bound.flexible_description,
                                              "starts_from": "optimal control"}
    return brecs, notes


VERDICT_RULE = ("verdict: the paired difference of the primary metric to the reference in the same env over the "
                "same seeds, with its 95 % interval (Student's t); 'better' when the interval excludes 0 on the "
                "better side and no success is lost, 'worse' when it excludes 0 on the other side or a success is "
                "lost, 'no clear difference' otherwise")


def verdict(row: dict, base: dict, primary: str, maximize: bool) -> dict | None:
    """The paired comparison of ``row`` with ``base`` on their common seeds (see :data:`VERDICT_RULE`):
    ``{"difference", "low_95", "high_95", "seeds", "successes_lost", "verdict"}``, or ``None`` with
    fewer than two common seeds."""
    common = [s for s in base["per_seed"] if row["per_seed"].get(s) is not None and base["per_seed"][s] is not None]
    if len(common) < 2:
        return None
    d, lo, hi = paired_difference([row["per_seed"][s] for s in common], [base["per_seed"][s] for s in common])
    lost = max(0, int(base.get("success", 0)) - int(row.get("success", 0)))
    better = lo > 0.0 if maximize else hi < 0.0
    worse = hi < 0.0 if maximize else lo > 0.0
    word = "worse" if worse or lost else ("better" if better else "no clear difference")
    return {"difference": d, "low_95": lo, "high_95": hi, "seeds": len(common), "successes_lost": lost,
            "verdict": word}


def _ratios(rows: dict, plan, agents, nominal_of: dict, env_kwargs: dict, primary: str, bound_name: str | None,
            maximize: bool):
    """``ratio_to_reference`` and ``ratio_to_bound`` of every row (primary metric, on common seeds), and
    the ``paired_to_reference`` verdict of every row but the references'."""
    ref = rows["reference"]
    bound = rows.get(bound_name) if bound_name else None
    same_env = {name for name, _, kw, _, _ in plan if canonical_kwargs(kw) == canonical_kwargs(env_kwargs)}
    same_env |= {bound_name, "open_loop_optimal_flexible"}
    own_reference = {an: f"reference_in_{an}_env" for an, same in agents if not same}
    for name, row in rows.items():
        if row.get(primary) is None:
            continue
        base = rows[own_reference[name]] if name in own_reference else ref
        if name.startswith("reference_in_"):
            base = None
        if name in nominal_of.values():
            base = rows.get("reference_nominal")
        row["ratio_to_reference"] = ratio_on_common_seeds(row, base) if base and base.get(primary) else None
        if base is not None and base is not row and name != "reference_nominal":
            row["paired_to_reference"] = verdict(row, base, primary, maximize)
        row["ratio_to_bound"] = None
        if bound is not None and name in same_env:
            row["ratio_to_bound"] = ratio_on_common_seeds(row, bound)


def _group_notes(groups: dict, primary: str) -> list[str]:
    notes = []
    for g, v in groups.items():
        parts = [f"{label(primary)} {fmt(v['mean'])} ± {fmt(v['half_width_95'])}"]
        for k in ("ratio_to_reference", "ratio_to_bound"):
            if v.get(k) is not None:
                parts.append(f"{v[k]['mean']:.3f} ± {v[k]['half_width_95']:.3f} × the {k.split('_')[-1]}")
        notes.append(f"{g} ({len(v['agents'])} training seeds, mean ± 95 % interval across seeds): "
                     + ", ".join(parts) + f"; success {v['success']} and failures {v['failures']} of {v['episodes']} "
                     "episodes")
    return notes


def _nominal_comparisons(rows: dict, nominal_of: dict, groups: dict, primary: str, derived: dict) -> list[str]:
    """The cost rise from the nominal task to this one, the reference's and each agent's (into ``derived``)."""
    if "reference_nominal" not in rows or not rows["reference_nominal"].get(primary):
        return []
    rise = rows["reference"][primary] / rows["reference_nominal"][primary] - 1.0
    derived["reference_cost_rise_nominal_to_randomized"] = rise
    notes = [f"the reference's {primary} rises by {100 * rise:+.1f} % from the nominal task to the randomized one "
             f"(same seeds and initial states)"]
    rises = {an: rows[an][primary] / rows[nom][primary] - 1.0 for an, nom in nominal_of.items()
             if rows[an].get(primary) and rows[nom].get(primary)}
    if not rises:
        return notes
    derived["agent_cost_rise_nominal_to_randomized"] = rises
    notes.append("the agents' " + primary + " rises from the nominal task to the randomized one by "
                 + ", ".join(f"{100 * v:+.1f} % ({an})" for an, v in rises.items())
                 + f" (the reference's: {100 * rise:+.1f} %)")
    differences = {}
    four = ("reference", "reference_nominal")
    for an, nom in nominal_of.items():
        common = [k for k in rows["reference"]["per_seed"]
                  if all(rows[p]["per_seed"].get(k) is not None for p in (an, nom) + four)]
        if an in rises and len(common) >= 2:
            d, lo, hi = rise_difference(*([rows[p]["per_seed"][k] for k in common] for p in (an, nom) + four))
            differences[an] = {"difference": d, "low_95": lo, "high_95": hi, "seeds": len(common)}
    if differences:
        derived["cost_rise_difference_to_reference"] = differences
        notes.append("each agent's rise minus the reference's, with its paired bootstrap 95 % interval over the seeds: "
                     + ", ".join(f"{100 * v['difference']:+.2f} points [{100 * v['low_95']:+.2f}, "
                                 f"{100 * v['high_95']:+.2f}] ({an})" for an, v in differences.items()))
    for g, v in groups.items():
        vals = [rises[an] for an in v["agents"] if an in rises]
        if len(vals) == len(v["agents"]):
            m, h = seed_interval(vals)
            v["cost_rise_nominal_to_randomized"] = {"mean": m, "half_width_95": h}
            notes.append(f"{g}: cost rise {100 * m:+.1f} ± {100 * h:.1f} % across its training seeds "
                         f"(95 % interval; the reference's {100 * rise:+.1f} %)")
    return notes


def benchmark_task(name: str) -> Task:
    """The registered benchmark task ``name`` (a ``ValueError`` naming the benchmark tasks otherwise)."""
    try:
        spec = task(name)
    except ValueError:
        spec = None
    if spec is None or spec.name not in benchmark_tasks():
        raise ValueError(f"unknown benchmark task {name!r}; the benchmark tasks are: {', '.join(benchmark_tasks())}")
    return spec


def score_task(name: str, reference: Any, reference_description: str = "the reference policy", entries=(),
               episodes: int = 50, seed0: int = HELDOUT.first, overrides: dict | None = None,
               bound: BoundSource | None = None, backend: str = "local", workers: int | None = None,
               address: str | None = None, progress: bool = True, extra_notes=()) -> dict:
    """Score the policies of benchmark task ``name`` on the seeds ``seed0 + k`` (``k < episodes``).

    ``extra_notes``: sentences for the table's notes from the caller (e.g. why there is no bound).

    Returns ``{"task", "description", "env_kwargs", "primary_metric", "maximize",
    "success_criterion", "seeds", "policies": {name: row}, "bound_name", "derived", "notes", "histories",
    "wall_s", "backend", "workers", "machine"}``; a row (:func:`tether_env.benchmark.rows.summarize`)
    also holds ``env_kwargs``, ``description``, ``ratio_to_reference`` and ``ratio_to_bound``.
    """
    t0 = time.perf_counter()
    spec = benchmark_task(name)
    overrides = dict(overrides or {})
    env_kwargs = spec.env_kwargs(**overrides)
    seeds = [seed0 + k for k in range(episodes)]
    primary = spec.primary_metric
    plan, agents, nominal_of, notes = _plan(spec, reference, reference_description, entries, env_kwargs, overrides)
    jobs: list[Any] = [EpisodeJob(pn, factory, kw, seed, keep_history=(k == 0))
                       for pn, factory, kw, _, _ in plan for k, seed in enumerate(seeds)]
    bound_recs = dict(bound.records) if bound is not None else {}
    notes += list(extra_notes)
    if bound is not None:
        jobs += list(bound.jobs)
    results = run_jobs(jobs, backend=backend, workers=workers, address=address, progress=progress,
                       desc=f"{spec.name}: {len(plan)} policies x {len(seeds)} episodes"
                            + (f" + {len(bound.jobs)} bounds" if bound is not None and bound.jobs else ""))
    episodes_by: dict[str, list] = {}
    for job, res in zip(jobs, results):
        if isinstance(job, EpisodeJob):
            episodes_by.setdefault(job.policy, []).append(res)
        else:
            bound_recs[str(res["seed"])] = res
    rows: dict[str, dict] = {}
    histories: dict[str, dict] = {}
    for pn, _, kw, desc, origin in plan:
        eps = episodes_by[pn]
        rows[pn] = {**summarize(eps, primary), "env_kwargs": json.loads(json.dumps(kw)), "description": desc,
                    "starts_from": origin}
        histories[pn] = eps[0].get("history")
    bound_name = None
    if bound is not None:
        brecs, bnotes = _add_bound_rows(rows, histories, bound, bound_recs, seeds, primary, env_kwargs)
        notes += bnotes + _bound_checks(spec, brecs, bound_recs, episodes_by["reference"], bound)
        bound_name = bound.name
    _ratios(rows, plan, agents, nominal_of, env_kwargs, primary, bound_name, spec.maximize)
    groups = seed_groups(rows, [an for an, _ in agents], primary)
    notes += _group_notes(groups, primary)
    derived: dict = {"seed_groups": groups} if groups else {}
    notes += _nominal_comparisons(rows, nominal_of, groups, primary, derived)
    notes += list(spec.notes) + [VERDICT_RULE]
    return {"task": spec.name, "description": spec.description, "env_kwargs": json.loads(json.dumps(env_kwargs)),
            "primary_metric": primary, "maximize": spec.maximize,
            "success_criterion": spec.success.describe(spec.target_length),
            "seeds": seeds, "policies": rows, "bound_name": bound_name, "derived": derived, "notes": notes,
            "histories": histories,
            "wall_s": time.perf_counter() - t0, "backend": backend, "workers": workers,
            "machine": machine_line() if backend == "local" else f"Ray ({address or 'local instance'})"}
