"""Write the generated parts of the documentation: the sections between ``<!-- NAME:start -->`` and
``<!-- NAME:end -->`` in the pages under ``docs/`` and in ``README.md``, the leaderboard pages'
tables and figures, and the leaderboard entries of the site's nav (``mkdocs.yml``).

    python tools/update_docs.py            # measure (tools/verify.py, tools/benchmark.py), then write
    python tools/update_docs.py --no-run   # write from the files already in docs/, measuring nothing
    python tools/update_docs.py --check    # list what is out of date and exit 1 (writes nothing)

Sources: ``docs/verification.md`` and ``docs/benchmark.txt`` (what the measurement writes),
``docs/physics/accuracy.json`` (``python tools/accuracy.py --metrics``) and
``docs/physics/accuracy_agents.json`` (``python tools/accuracy.py --agents --metrics``), the
benchmark's ``docs/benchmark/<task>.json`` (``python -m agents.evaluate --task all --out-dir
docs/benchmark``), ``docs/reproduction/claims.md`` (``python -m baselines.paper``),
``docs/agents_benchmark.md``, the shipped bounds in ``data/bounds/``, the task, seed and controller
registries, the environment's docstring and ``examples/bang_bang_current.py``. Hand-written text
outside the markers is left as it is; a benchmark task without a page gets one.
"""
from __future__ import annotations

import argparse
import json
import math
import pathlib
import re
import subprocess
import sys
import textwrap

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))  # the siblings docs_leaderboard and accuracy

import accuracy  # noqa: E402
import docs_leaderboard as board  # noqa: E402

from baselines.controllers import CONTROLLERS  # noqa: E402
from baselines.optimal import bounds_summary_markdown  # noqa: E402
from tether_env.benchmark.format import label  # noqa: E402
from tether_env.env import TetherLibrationEnv  # noqa: E402
from tether_env.sim.params import TetherParams, fields_table  # noqa: E402
from tether_env.tasks import benchmark_tasks, task, task_names  # noqa: E402
from tether_env.tasks.seeds import RANGES  # noqa: E402

ROOT = board.ROOT
DOCS = board.DOCS
MKDOCS = ROOT / "mkdocs.yml"
NAV_MARKER = "leaderboard-nav"


def replace(text: str, name: str, body: str, where: str = "") -> str:
    """``text`` with the part between its ``name`` markers replaced by ``body``."""
    pattern = re.compile(rf"(<!-- {name}:start -->\n).*?(\n?<!-- {name}:end -->)", re.S)
    if not pattern.search(text):
        raise SystemExit(f"{where or 'the text'} has no {name} markers")
    return pattern.sub(lambda m: m.group(1) + body.strip() + "\n" + m.group(2).lstrip("\n"), text, count=1)


def cell(text: str) -> str:
    """Text for a Markdown table cell: its pipes escaped."""
    return text.replace("|", "\\|")


# --- the measured tables -------------------------------------------------------------------------


def verification_table() -> str:
    return (DOCS / "verification.md").read_text()


def performance_block() -> str:
    return "```\n" + (DOCS / "benchmark.txt").read_text().strip() + "\n```"


def convergence_table() -> str:
    """The convergence rows of the verification table with the observed order ``log2(ratio)``."""
    rows = ["| check | ratio of successive differences | observed order `log2(ratio)` | holds |", "|---|---|---|---|"]
    for line in verification_table().splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 5 and "convergence ratio" in cells[0]:
            ratio = float(cells[2])
            rows.append(f"| {cells[0]} | {cells[2]} | {math.log2(ratio):.2f} | {cells[4]} |")
    return "\n".join(rows)


def accuracy_tables() -> str:
    """The accuracy report (``docs/physics/accuracy.json``, written by ``python tools/accuracy.py``) as Markdown."""
    return accuracy.markdown(json.loads((DOCS / "physics/accuracy.json").read_text()))


def accuracy_agents_tables() -> str:
    """The shipped agents' accuracy report (``docs/physics/accuracy_agents.json``, ``python tools/accuracy.py
    --agents --metrics``) as Markdown."""
    return accuracy.markdown(json.loads((DOCS / "physics/accuracy_agents.json").read_text()))


def claims_table() -> str:
    return (DOCS / "reproduction/claims.md").read_text().split("\n", 1)[1]  # without its title


def agents_table() -> str:
    return (DOCS / "agents_benchmark.md").read_text()


# --- the registries ------------------------------------------------------------------------------


def describe_benchmark(kw: dict) -> str:
    """A task's benchmark env kwargs in words."""
    actuators = tuple(kw.get("actuators", ("current", "tension", "offset")))
    parts = [f"{' and '.join(actuators)} every {kw['control_dt']:g} s"]
    if "tension" not in actuators:
        parts.append("reel locked")
    if kw.get("attachment_law") == "wave_absorbing":
        parts.append("the wave-absorbing law moves the attachment inside the step")
    if kw.get("mission_current"):
        parts.append(f"a {kw['mission_current']:g} A mission current")
    if kw.get("randomize"):
        parts.append("randomized " + ", ".join(f"{k} ±{v:g}" for k, v in kw["randomize"].items()))
    if kw.get("dipole"):
        parts.append(f"{kw['dipole']} dipole")
    if kw.get("obs_noise_scale"):
        parts.append(f"sensor noise {kw['obs_noise_scale']:g}")
    if kw.get("actuator_lag_s"):
        parts.append(f"a {kw['actuator_lag_s']:g} s current lag")
    return "; ".join(parts)


def tasks_table(link_prefix: str | None = None) -> str:
    """The benchmark tasks: what, configuration, success, primary metric (from the task registry)."""
    rows = ["| task | what | benchmark configuration | success | primary metric |", "|---|---|---|---|---|"]
    for name in benchmark_tasks():
        t = task(name)
        shown = f"[`{name}`]({link_prefix}{name}.md)" if link_prefix is not None else f"`{name}`"
        better = "higher" if t.maximize else "lower"
        rows.append(f"| {shown} | {cell(t.description)} | {cell(describe_benchmark(t.benchmark))}; "
                    f"{t.duration:g} rad | {cell(t.success.describe(t.target_length))} | "
                    f"{cell(label(t.primary_metric))} ({better}) |")
    return "\n".join(rows)


def task_rationales() -> str:
    out = []
    for name in task_names():
        t = task(name)
        line = f"- **`{name}`** ({t.description}{'' if t.benchmark else '; not a benchmark task'})"
        out.append(line + (f": {t.rationale}" if t.rationale else "."))
    return "\n".join(out)


def seeds_table() -> str:
    rows = ["| range | seeds | used for |", "|---|---|---|"]
    for r in RANGES:
        rows.append(f"| `{r.name}` | {r.first:,}-{r.stop - 1:,} | {r.purpose} |")
    return "\n".join(rows)


def controllers_table() -> str:
    rows = ["| name | what | scored on beside the reference | slow |", "|---|---|---|---|"]
    for c in CONTROLLERS.values():
        where = "every task: it is the yardstick" if c.tasks is None else (", ".join(c.tasks) or "none")
        rows.append(f"| `{c.name}` | {cell(c.description)} | {where} | {'yes' if c.slow else 'no'} |")
    return "\n".join(rows)


def env_reference() -> str:
    """The environment's docstring as a page body: its sections as headings, Sphinx roles as code."""
    first, rest = TetherLibrationEnv.__doc__.split("\n", 1)
    body = textwrap.dedent(rest).strip()
    body = re.sub(r":(?:class|func|mod|meth|attr|data):`~?([^`]+)`", r"`\1`", body)
    return first.strip() + "\n\n" + body


def example_code() -> str:
    return "```python\n" + (ROOT / "examples/bang_bang_current.py").read_text().strip() + "\n```"


# --- where they go -------------------------------------------------------------------------------


def sections() -> dict[pathlib.Path, dict[str, str]]:
    """Every generated section: ``{file: {marker: body}}``."""
    names = benchmark_tasks()
    out = {
        ROOT / "README.md": {"tasks": tasks_table("docs/leaderboard/"),
                             "headline": board.headline_table(names, "docs/leaderboard/")},
        DOCS / "physics/model.md": {"tetherparams": fields_table(TetherParams)},
        DOCS / "physics/accuracy.md": {"convergence": convergence_table(), "accuracy": accuracy_tables(),
                                             "accuracy_agents": accuracy_agents_tables()},
        DOCS / "physics/verification.md": {"verification": verification_table()},
        DOCS / "physics/performance.md": {"benchmark": performance_block()},
        DOCS / "paper.md": {"claims": claims_table()},
        DOCS / "tasks.md": {"tasks": tasks_table("leaderboard/"), "rationale": task_rationales(),
                            "seeds": seeds_table()},
        DOCS / "leaderboard/index.md": {"headline": board.headline_table(names, "")},
        DOCS / "controllers.md": {"controllers": controllers_table(), "bounds": bounds_summary_markdown(names)},
        DOCS / "training.md": {"agents": agents_table()},
        DOCS / "score-your-controller.md": {"example": example_code()},
        DOCS / "environment.md": {"envdoc": env_reference()},
    }
    for name in names:
        out[DOCS / f"leaderboard/{name}.md"] = board.task_sections(name)
    return out


def nav_entries(text: str) -> str:
    """``mkdocs.yml`` with one leaderboard entry per benchmark task between the nav markers."""
    pattern = re.compile(rf"^( *)# {NAV_MARKER}:start\n.*?^ *# {NAV_MARKER}:end\n", re.S | re.M)
    m = pattern.search(text)
    if not m:
        raise SystemExit(f"mkdocs.yml has no {NAV_MARKER} markers")
    pad = m.group(1)
    lines = [f"{pad}# {NAV_MARKER}:start"] + [f"{pad}- {n}: leaderboard/{n}.md" for n in benchmark_tasks()]
    return text[:m.start()] + "\n".join(lines + [f"{pad}# {NAV_MARKER}:end"]) + "\n" + text[m.end():]


def updated_files() -> dict[pathlib.Path, str]:
    """Every generated file's new text (only those that change)."""
    out = {}
    for path, parts in sections().items():
        old = path.read_text() if path.exists() else None
        text = old if old is not None else board.task_page_skeleton(path.stem)
        for name, body in parts.items():
            text = replace(text, name, body, board.rel(path))
        if text != old:
            out[path] = text
    nav = nav_entries(MKDOCS.read_text())
    if nav != MKDOCS.read_text():
        out[MKDOCS] = nav
    return out


def measure() -> None:
    """The verification table and the speed benchmark, measured now (several minutes)."""
    subprocess.run([sys.executable, str(ROOT / "tools/verify.py"), "--markdown", str(DOCS / "verification.md")],
                   check=True)
    out = subprocess.run([sys.executable, str(ROOT / "tools/benchmark.py"), "--json", str(DOCS / "benchmark.json")],
                         check=True, capture_output=True, text=True).stdout
    (DOCS / "benchmark.txt").write_text(out)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-run", action="store_true", help="measure nothing: use docs/verification.md, docs/benchmark.txt")
    ap.add_argument("--check", action="store_true", help="list the generated files that are out of date and exit 1 "
                    "if any (writes nothing, draws no figure)")
    args = ap.parse_args(argv)
    if args.check:
        stale = updated_files()
        for path in stale:
            print(f"out of date: {board.rel(path)}")
        return 1 if stale else 0
    if not args.no_run:
        measure()
    for path in board.draw_figures(benchmark_tasks()):
        print(f"drew {board.rel(path)}")
    for path, text in updated_files().items():
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        print(f"wrote {board.rel(path)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
