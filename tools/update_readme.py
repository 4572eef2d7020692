"""Refresh the generated parts of README.md between ``<!-- NAME:start -->`` / ``<!-- NAME:end -->``.

    python tools/update_readme.py            # verification table, benchmark, environment reference, claims
    python tools/update_readme.py --no-run   # only from files already in docs/ (no measurements)

The verification table and the benchmark are measured on the spot (``python tools/verify.py``,
``python tools/benchmark.py``) unless ``--no-run``; the environment reference is the class
docstring of ``TetherLibrationEnv``.
"""
import argparse
import pathlib
import re
import subprocess
import sys
import textwrap

ROOT = pathlib.Path(__file__).resolve().parents[1]


def env_reference() -> str:
    from tether_env.env import TetherLibrationEnv

    first, rest = TetherLibrationEnv.__doc__.split("\n", 1)
    return first + "\n" + textwrap.dedent(rest).replace("## ", "#### ").strip()


def replace(text: str, name: str, body: str) -> str:
    pattern = re.compile(rf"(<!-- {name}:start -->\n).*?(\n<!-- {name}:end -->)", re.S)
    if not pattern.search(text):
        raise SystemExit(f"README.md has no {name} markers")
    return pattern.sub(lambda m: m.group(1) + body.strip() + m.group(2), text)


def task_tables() -> str:
    """The benchmark's tables: ``docs/benchmark/<task>.md`` of ``agents.evaluate --task all --out-dir
    docs/benchmark``, each with its wall time and its figure."""
    import json

    from tether_env.tasks import benchmark_tasks

    parts = []
    for name in benchmark_tasks():
        md, js = ROOT / f"docs/benchmark/{name}.md", ROOT / f"docs/benchmark/{name}.json"
        if not md.exists():
            parts.append(f"### {name}\n\nNot measured yet: `python -m agents.evaluate --task {name} --episodes 50 "
                         f"--out-dir docs/benchmark`.")
            continue
        text = md.read_text().strip()
        if js.exists():
            meta = json.loads(js.read_text())["_benchmark"]
            text += (f"\n\nWall time of the command: {meta['wall_s'] / 60:.1f} min on {meta.get('machine', 'this machine')}.")
        if (ROOT / f"docs/benchmark/{name}.png").exists():
            text += f"\n\n![{name}: one held-out episode per policy](docs/benchmark/{name}.png)"
        parts.append(text)
    return "\n\n".join(parts)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--no-run", action="store_true", help="do not re-measure; use docs/verification.md, docs/benchmark.txt")
    args = ap.parse_args()
    if not args.no_run:
        subprocess.run([sys.executable, str(ROOT / "tools/verify.py"), "--markdown", str(ROOT / "docs/verification.md")],
                       check=True)
        out = subprocess.run([sys.executable, str(ROOT / "tools/benchmark.py"), "--json", str(ROOT / "docs/benchmark.json")],
                             check=True, capture_output=True, text=True).stdout
        (ROOT / "docs/benchmark.txt").write_text(out)
    readme = (ROOT / "README.md").read_text()
    readme = replace(readme, "verification", (ROOT / "docs/verification.md").read_text())
    readme = replace(readme, "benchmark", "```\n" + (ROOT / "docs/benchmark.txt").read_text().strip() + "\n```")
    readme = replace(readme, "envdoc", env_reference())
    from tether_env.sim.params import TetherParams, fields_table

    readme = replace(readme, "tetherparams", fields_table(TetherParams))
    claims = (ROOT / "docs/reproduction/claims.md").read_text().split("\n", 1)[1]  # without its title
    readme = replace(readme, "claims", claims)
    readme = replace(readme, "agents", (ROOT / "docs/agents_benchmark.md").read_text())
    from baselines.optimal import bounds_summary_markdown
    from tether_env.tasks import benchmark_tasks

    readme = replace(readme, "bounds", bounds_summary_markdown(benchmark_tasks()))
    readme = replace(readme, "tasks-benchmark", task_tables())
    (ROOT / "README.md").write_text(readme)
    print("README.md updated")


if __name__ == "__main__":
    main()
