"""The leaderboard's generated parts: per task its tables, its figures and the headline row.

Everything is read from the benchmark's JSON files (``python -m agents.evaluate --task NAME
--out-dir docs/benchmark``): ``docs/benchmark/<task>.json`` is the task's table; further runs of
the same task (``docs/benchmark/<task>_<label>.json``, ``docs/benchmark/<dir>/<task>.json``) are
shown below it. Used by ``tools/update_docs.py``; nothing here measures anything.
"""
from __future__ import annotations

import json
import math
import pathlib
import re

from tether_env.benchmark import task_markdown
from tether_env.benchmark.format import fmt, label
from tether_env.benchmark.rows import seed_groups
from tether_env.benchmark.score import canonical_kwargs
from tether_env.benchmark.stats import seed_interval
from tether_env.provenance import stamp_figure
from tether_env.tasks import task

ROOT = pathlib.Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
BENCHMARK_DIR = DOCS / "benchmark"
LEARNING_DIR = DOCS / "learning"
FIGURE_DIR = DOCS / "leaderboard"  # the generated bar charts, next to the generated pages
BOUND_NAME = "optimal_rigid"  # the bound's row in files written before the JSON named it
SEEDED = re.compile(r"(.+)_s(\d+)$")
LEARNING_CAPTIONS = {"": "learning curves of the shipped agents, every training seed (mean and 95 % interval)",
                     "imitation": "behaviour cloning of the bound: the closed-loop cost on the evaluation seeds "
                                  "along the fit",
                     "finetune": "the plan clone fine-tuned with PPO: successes on the training-time evaluation "
                                 "seeds",
                     "scratch": "PPO from scratch (not shipped): every training seed on the training-time "
                                "evaluation seeds, mean and 95 % interval",
                     "scratch_coarse": "PPO from scratch deciding every 120 s (not shipped): every training seed on "
                                       "the training-time evaluation seeds, mean and 95 % interval",
                     "scratch_tuned": "PPO from scratch with a trial of the Optuna study (not shipped): every "
                                      "training seed on the training-time evaluation seeds, mean and 95 % interval",
                     "scratch_ppo": "PPO from scratch, the entry's runs (the shipped ppo_scratch_electrodynamic "
                                    "agents' first 600k steps): successes of every training seed on the "
                                    "training-time evaluation seeds, mean and 95 % interval",
                     "scratch_ppo_finetune": "PPO from scratch, each seed's 600k model fine-tuned with a final-angle "
                                             "cost (the runs of the shipped ppo_scratch_electrodynamic agents, each "
                                             "at the checkpoint the tuning seeds rank first): successes of every "
                                             "training seed on the "
                                             "training-time evaluation seeds, mean and 95 % interval",
                     "recurrent": "RecurrentPPO from scratch (not shipped): training seeds 1 and 2 on the "
                                  "training-time evaluation seeds, mean and 95 % interval"}


def rel(path: pathlib.Path) -> str:
    return path.relative_to(ROOT).as_posix()


def load_run(path: pathlib.Path) -> dict:
    """A benchmark JSON as the harness's result: ``{**meta, "policies": rows, "file": path}``."""
    data = json.loads(path.read_text())
    meta = data.pop("_benchmark")
    meta.setdefault("bound_name", BOUND_NAME if BOUND_NAME in data else None)
    return {**meta, "policies": data, "file": path}


def task_runs(name: str) -> list[dict]:
    """The runs of task ``name``: ``docs/benchmark/<name>.json`` first, then the other runs of it
    (``<name>_<label>.json`` beside it, ``<dir>/<name>.json`` below it), each only if its JSON says
    it is of this task."""
    main = BENCHMARK_DIR / f"{name}.json"
    others = sorted(BENCHMARK_DIR.glob(f"{name}_*.json")) + sorted(BENCHMARK_DIR.glob(f"*/{name}.json"))
    runs = [load_run(p) for p in ([main] if main.exists() else []) + others]
    return [r for r in runs if r["task"] == name]


def own_env(run: dict, row: dict) -> bool:
    """Whether ``row`` was scored in env kwargs other than the task's (an agent trained in its own)."""
    return canonical_kwargs(row.get("env_kwargs") or run["env_kwargs"]) != canonical_kwargs(run["env_kwargs"])


def agent_groups(run: dict) -> dict:
    """The run's agents by training seed (:func:`tether_env.benchmark.rows.seed_groups` over the
    ``<name>_s<k>`` rows, their ``_nominal`` rows left out)."""
    names = [n for n in run["policies"] if SEEDED.fullmatch(n)]
    return seed_groups(run["policies"], names, run["primary_metric"])


def bars(run: dict) -> list[dict]:
    """The bar chart's bars of one run, in the table's order: a row, or one bar per group of training
    seeds (mean ratio, its 95 % half-width across seeds and the seeds' own ratios); rows without a
    ratio to the reference and the agents' ``_nominal`` rows are left out."""
    groups = agent_groups(run)
    member = {n: g for g, v in groups.items() for n in v["agents"]}
    out, done = [], set()
    for name, row in run["policies"].items():
        if name.endswith("_nominal") or row.get("ratio_to_reference") is None:
            continue
        if name in member:
            g = member[name]
            if g in done:
                continue
            done.add(g)
            ratios = [run["policies"][n]["ratio_to_reference"] for n in groups[g]["agents"]]
            mean, half = seed_interval(ratios)
            out.append({"name": f"{g} ({len(ratios)} seeds)", "ratio": mean, "half": half, "seeds": ratios,
                        "kind": "agent", "own_env": own_env(run, row)})
        else:
            kind = ("bound" if name == run.get("bound_name") else "reference" if name == "reference"
                    else "agent" if row.get("description") == "trained agent" else "other")
            out.append({"name": name, "ratio": row["ratio_to_reference"], "half": None, "seeds": [],
                        "kind": kind, "own_env": own_env(run, row)})
    return out


def run_label(run: dict) -> str:
    """What tells a further run of a task apart: ``plan_agents`` for ``<task>_plan_agents.json``,
    ``remeasured`` for ``remeasured/<task>.json``."""
    path = run["file"]
    if path.parent != BENCHMARK_DIR:
        return path.parent.name
    return path.stem[len(run["task"]) + 1:] or path.stem


def plot_ratios(runs: list[dict], path: pathlib.Path) -> None:
    """Each policy's primary metric over the reference's, with its 95 % interval across training seeds
    (Student's t) and the seeds' own ratios as dots; rows of the task's other runs are labelled."""
    import matplotlib  # optional at import: only figures need it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # after the backend is chosen

    items = []
    for k, run in enumerate(runs):
        for b in bars(run):
            if k > 0 and b["name"] in ("reference", "zero", run.get("bound_name")):
                continue  # the other runs' reference, zero and bound repeat the main table's
            name = b["name"] + (" *" if b["own_env"] else "") + (f" [{run_label(run)}]" if k > 0 else "")
            items.append({**b, "name": name})
    colors = {"agent": "tab:blue", "bound": "0.25", "reference": "tab:orange", "other": "tab:green"}
    fig, ax = plt.subplots(figsize=(9, 1.9 + 0.4 * len(items)))
    # the axis spans the policies worth comparing; the zero policy's bar is cut at its edge if longer
    xmax = 1.3 * max([1.0] + [b["ratio"] + (b["half"] or 0.0) for b in items
                              if b["name"] != "zero" and math.isfinite(b["ratio"])] + [s for b in items for s in b["seeds"]])
    y = list(range(len(items)))[::-1]
    for yi, b in zip(y, items):
        half = b["half"] if b["half"] is not None and math.isfinite(b["half"]) else None
        cut = b["ratio"] > xmax
        ax.barh(yi, min(b["ratio"], xmax), color=colors[b["kind"]], alpha=0.8, height=0.7,
                xerr=None if half is None else [[half], [half]], capsize=4)
        if b["seeds"]:
            ax.plot(b["seeds"], [yi] * len(b["seeds"]), "k.", ms=5)
        right = min(xmax, max([b["ratio"] + (half or 0.0)] + list(b["seeds"])))
        text = f"{b['ratio']:.3f}" + (f" ± {half:.3f}" if half is not None else "")
        ax.text(right, yi, (f"{text} (axis cut)  " if cut else f"  {text}"), va="center", fontsize=8,
                ha="right" if cut else "left", color="white" if cut else "black")
    ax.axvline(1.0, color="tab:orange", lw=1, ls="--")
    ax.set_yticks(y)
    ax.set_yticklabels([b["name"] for b in items], fontsize=8)
    first = runs[0]
    better = "higher" if first["maximize"] else "lower"
    ax.set_xlabel(f"{label(first['primary_metric'])} / the reference's ({better} is better)")
    ax.set_xlim(0, xmax)
    ax.set_title(f"{first['task']}: each policy against the reference, {len(first['seeds'])} held-out episodes",
                 fontsize=10)
    notes = ["blue: agents, the mean over their training seeds with its 95 % interval across seeds (Student's t), "
             "dots: each seed; green: other controllers; grey: the bound (rigid model)"]
    if any(b["own_env"] for b in items):
        notes.append("* scored in the env kwargs it was trained in, against the reference there")
    if len(runs) > 1:
        notes.append("[label]: from another run of the task (docs/benchmark), shown below the main table")
    fig.text(0.01, 0.035, "\n".join(notes), fontsize=7, va="bottom", ha="left", wrap=True)
    ax.grid(axis="x", alpha=0.3)
    stamp_figure(fig)
    fig.subplots_adjust(bottom=(0.75 + 0.15 * len(notes)) / fig.get_figheight())
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def ratio_figure(name: str) -> pathlib.Path:
    return FIGURE_DIR / f"{name}_ratios.png"


def table_section(run: dict) -> str:
    """A run's Markdown table (:func:`tether_env.benchmark.task_markdown`) without its heading, with its
    wall time, machine and source file."""
    text = task_markdown(run).split("\n", 2)[2].strip()  # below "### <task>" and its blank line
    return (text + f"\n\nWall time of the command: {run['wall_s'] / 60:.1f} min on "
            f"{run.get('machine', 'an unrecorded machine')}. Data: `{rel(run['file'])}`.")


def figures_section(name: str, up: str = "../") -> str:
    """The task's figures: the ratios, the learning curves (``docs/learning/<name>[_<label>].png``)
    and one held-out episode of every policy (``docs/benchmark/<name>.png``)."""
    parts = []
    if task_runs(name):  # drawn by draw_figures
        parts.append(f"![{name}: each policy against the reference]({ratio_figure(name).name})")
    for png in sorted(LEARNING_DIR.glob(f"{name}*.png")):
        suffix = png.stem[len(name):].lstrip("_")
        if png.stem != name and not png.stem.startswith(name + "_"):
            continue
        caption = LEARNING_CAPTIONS.get(suffix, suffix.replace("_", " "))
        parts.append(f"![{name}: {caption}]({up}learning/{png.name})\n\n*{name}: {caption}.*")
    episode = BENCHMARK_DIR / f"{name}.png"
    if episode.exists():
        parts.append(f"![{name}: one held-out episode per policy]({up}benchmark/{episode.name})\n\n"
                     f"*{name}: the first held-out episode of every policy (the agents by their first training "
                     f"seed), the reference among them; the bound on the rigid model dashed.*")
    return "\n\n".join(parts) or "No figures yet."


def other_runs_section(runs: list[dict], up: str = "../") -> str:
    """The task's further runs, each with its table and, where there is one, its episode figure."""
    if len(runs) < 2:
        return "None."
    parts = []
    for run in runs[1:]:
        src = rel(run["file"])
        text = f"### `{src}`\n\n" + table_section(run)
        png = run["file"].with_suffix(".png")
        if png.exists():
            text += f"\n\n![{src}: one held-out episode per policy]({up}{png.relative_to(DOCS).as_posix()})"
        parts.append(text)
    return "\n\n".join(parts)


def best_group(runs: list[dict]):
    """``(run, group name, group)``: the agents (by training seed) with the best mean ratio to the
    reference in any of the task's runs (``None`` without agents)."""
    best = None
    for run in runs:
        sign = -1.0 if run["maximize"] else 1.0
        for g, v in agent_groups(run).items():
            r = v.get("ratio_to_reference")
            if r is not None and (best is None or sign * r["mean"] < sign * best[2]["ratio_to_reference"]["mean"]):
                best = (run, g, v)
    return best


def _interval(v: dict | None, digits: int = 3) -> str:
    if not v:
        return "–"
    return f"{v['mean']:.{digits}f} ± {v['half_width_95']:.{digits}f}"


def headline_table(names, link_prefix: str) -> str:
    """Per task: the reference, the best agent (mean ± 95 % interval across its training seeds) and the
    bound, with the ratios; ``link_prefix`` leads from the page to ``docs/leaderboard/``."""
    lines = ["| task | primary metric | reference | best agent (training seeds) | agent | agent / reference "
             "| agent / bound | bound (rigid model) | bound / reference | agent success |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for name in names:
        runs = task_runs(name)
        link = f"[`{name}`]({link_prefix}{name}.md)"
        if not runs:
            lines.append(f"| {link} | not measured yet |" + " |" * 8)
            continue
        main = runs[0]
        primary, rows = main["primary_metric"], main["policies"]
        ref = rows["reference"]
        bound = rows.get(main.get("bound_name") or "")
        arrow = "higher" if main["maximize"] else "lower"
        cells = [link, f"{label(primary)} ({arrow} is better)", fmt(ref[primary])]
        best = best_group(runs)
        if best is None:
            cells += ["–"] * 4
        else:
            run, g, v = best
            mark = " *" if own_env(run, run["policies"][v["agents"][0]]) else ""
            cells += [f"`{g}` ({len(v['agents'])}){mark}", f"{fmt(v['mean'])} ± {fmt(v['half_width_95'])}",
                      _interval(v.get("ratio_to_reference")), _interval(v.get("ratio_to_bound"))]
        if bound and bound.get(primary) is not None:
            cells += [fmt(bound[primary]), f"{bound['ratio_to_reference']:.3f}"]
        else:
            cells += ["–", "–"]
        cells.append("–" if best is None else f"{best[2]['success']}/{best[2]['episodes']}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + (
        "\n\nMeans over the held-out episodes; an agent's figures are the mean over its training seeds with the "
        "95 % interval across them (Student's t). * scored in the env kwargs it was trained in, its ratio to the "
        "reference in the same env kwargs and none to the bound. Each task's page has the full table.")


def task_page_skeleton(name: str) -> str:
    """A new task's leaderboard page: its title and the generated sections, for prose to be added."""
    spec = task(name)
    return (f"# {name}\n\n{spec.description}.\n\n## Leaderboard\n\n<!-- table:start -->\n<!-- table:end -->\n\n"
            "## Figures\n\n<!-- figures:start -->\n<!-- figures:end -->\n\n## Other runs of the task\n\n"
            "<!-- other-runs:start -->\n<!-- other-runs:end -->\n")


def task_sections(name: str) -> dict:
    """The generated sections of ``docs/leaderboard/<name>.md``."""
    runs = task_runs(name)
    if not runs:
        cmd = f"python -m agents.evaluate --task {name} --episodes 50 --out-dir docs/benchmark"
        return {"table": f"Not measured yet: `{cmd}`.", "figures": "No figures yet.", "other-runs": "None."}
    return {"table": table_section(runs[0]), "figures": figures_section(name), "other-runs": other_runs_section(runs)}


def draw_figures(names) -> list[pathlib.Path]:
    """The bar chart of every measured task; the files written."""
    out = []
    for name in names:
        runs = task_runs(name)
        if runs:
            plot_ratios(runs, ratio_figure(name))
            out.append(ratio_figure(name))
    return out
