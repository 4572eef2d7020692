"""The documentation site: every Python example on its pages runs, the generated parts are up to date,
every page is within two clicks of the home page, and ``mkdocs build --strict`` passes."""
from __future__ import annotations

import importlib.util
import os
import pathlib
import posixpath
import re
import subprocess
import sys

import pytest
import yaml

ROOT = pathlib.Path(__file__).resolve().parents[1]
DOCS = ROOT / "docs"
sys.path.insert(0, str(ROOT / "tools"))
if str(ROOT) not in sys.path:  # the pages import examples/ from the project root
    sys.path.insert(0, str(ROOT))

from mkdocs_hooks import missing_pages  # noqa: E402

PAGES = sorted(p for p in DOCS.rglob("*.md"))
BLOCKS = [(p, k, block) for p in PAGES
          for k, block in enumerate(re.findall(r"^```python\n(.*?)^```", p.read_text(), re.S | re.M))]
LINK = re.compile(r"\]\(([^)\s#]+)(?:#[^)]*)?\)")


def nav_pages(nav) -> list[str]:
    """Every page of the nav of ``mkdocs.yml``, in order."""
    out = []
    for entry in nav:
        target = next(iter(entry.values())) if isinstance(entry, dict) else entry
        out += nav_pages(target) if isinstance(target, list) else [target]
    return out


def mkdocs_config() -> dict:
    return yaml.safe_load((ROOT / "mkdocs.yml").read_text())


@pytest.fixture
def registries():
    """The task and controller registries as they were before the block ran (a page registers its own)."""
    from baselines.controllers import CONTROLLERS
    from tether_env.tasks.registry import TASKS

    saved = dict(TASKS), dict(CONTROLLERS)
    yield
    for registry, before in zip((TASKS, CONTROLLERS), saved):
        registry.clear()
        registry.update(before)


@pytest.mark.parametrize("page, index, block", BLOCKS, ids=[f"{p.relative_to(DOCS)}[{k}]" for p, k, _ in BLOCKS])
def test_page_example_runs(page, index, block, registries):
    namespace = {"__name__": f"docs_example_{index}"}
    exec(compile(block, f"{page.relative_to(ROOT)} block {index}", "exec"), namespace)


def test_pages_have_examples():
    """The pages that show the API in use keep their examples (a page whose blocks vanished would
    pass the test above vacuously)."""
    with_code = {p.relative_to(DOCS).as_posix() for p, _, _ in BLOCKS}
    for page in ("getting-started.md", "physics/model.md", "physics/integrator.md", "tasks.md", "controllers.md",
                 "score-your-controller.md", "scaling.md", "development.md"):
        assert page in with_code, page


def test_generated_parts_are_up_to_date():
    """What ``python tools/update_docs.py --no-run`` would write equals what is there (the figures aside)."""
    import update_docs

    stale = [p.relative_to(ROOT).as_posix() for p in update_docs.updated_files()]
    assert not stale, f"out of date: {', '.join(stale)}; run python tools/update_docs.py --no-run"


def test_site_has_the_pages_and_every_page_is_two_clicks_from_home():
    """At least 12 pages, and each page of the nav is linked from the home page or from a page the
    home page links to."""
    pages = [p for p in nav_pages(mkdocs_config()["nav"]) if p not in missing_pages(str(DOCS))]
    assert len(pages) >= 12
    for p in pages:
        assert (DOCS / p).exists(), p
    depth = {"index.md": 0}
    frontier = ["index.md"]
    for level in (1, 2):
        nxt = []
        for page in frontier:
            for target in LINK.findall((DOCS / page).read_text()):
                if "://" in target or not target.endswith(".md"):
                    continue
                resolved = posixpath.normpath(posixpath.join(posixpath.dirname(page), target))
                if resolved not in depth and (DOCS / resolved).exists():
                    depth[resolved] = level
                    nxt.append(resolved)
        frontier = nxt
    far = [p for p in pages if p not in depth]
    assert not far, f"more than two clicks from docs/index.md: {far}"


def test_nav_lists_a_page_per_benchmark_task():
    from tether_env.tasks import benchmark_tasks

    pages = nav_pages(mkdocs_config()["nav"])
    for name in benchmark_tasks():
        assert f"leaderboard/{name}.md" in pages


@pytest.mark.skipif(importlib.util.find_spec("mkdocs") is None or importlib.util.find_spec("mkdocstrings") is None
                    or importlib.util.find_spec("material") is None,
                    reason="the docs extra is not installed (pip install -e '.[docs]')")
def test_mkdocs_build_strict(tmp_path):
    run = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "--site-dir", str(tmp_path / "site")],
                         cwd=ROOT, capture_output=True, text=True, env={**os.environ, "NO_MKDOCS_2_WARNING": "1"})
    assert run.returncode == 0, run.stdout[-3000:] + run.stderr[-6000:]
    assert (tmp_path / "site" / "leaderboard" / "stationkeeping" / "index.html").exists()
