"""The layout's rules, checked on the source: layers only import downwards, no import circles, rooms of a
reasonable size, imports at the top, one literal for the held-out seed and the env id.

The layers, from the bottom (``docs/development.md``): utilities, the numba core, the simulator API,
the tasks, the environment, the benchmark harness, the controllers, the optimal-control bounds, the
controllers built on the bounds and the paper's reproduction, learning, and the commands on top.
"""
from __future__ import annotations

import ast
import os
import re

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PACKAGES = ("tether_env", "baselines", "agents")
# (module prefix, layer): the longest matching prefix decides; a module may import its own layer or lower
LAYERS = (
    ("tether_env.parallel", 0), ("tether_env.provenance", 0), ("tether_env.paths", 0), ("tether_env._deprecated", 0),
    ("tether_env.core", 1), ("tether_env.sim", 2), ("tether_env.tasks", 3), ("tether_env.env", 4),
    ("tether_env.benchmark", 5), ("tether_env", 5),
    ("baselines", 6), ("baselines.optimal", 7), ("baselines.receding_horizon", 8), ("baselines.controllers", 8),
    ("baselines.paper", 8),
    # the paper's modules' old paths: deprecated shims that forward to baselines.paper
    ("baselines.reproduce", 8), ("baselines.reproduce_report", 8), ("baselines.findings", 8),
    ("baselines.derive_mission_function", 8),
    ("agents", 9), ("agents.evaluate", 10), ("train", 10), ("tools", 10), ("examples", 10),
)
MAX_FILE_LINES = 700
MAX_FUNCTION_LINES = 100
MAX_FUNCTION_IMPORTS = 60


def _source_files():
    for top in PACKAGES + ("tools", "examples"):
        for d, _, names in os.walk(os.path.join(ROOT, top)):
            for n in sorted(names):
                if n.endswith(".py"):
                    yield os.path.join(d, n)
    yield os.path.join(ROOT, "train.py")


def _module_name(path: str) -> str:
    rel = os.path.relpath(path, ROOT)[:-3].replace(os.sep, ".")
    return rel[: -len(".__init__")] if rel.endswith(".__init__") else rel


FILES = {_module_name(p): p for p in _source_files()}
TREES = {m: ast.parse(open(p).read(), p) for m, p in FILES.items()}


def layer(module: str) -> int | None:
    best = None
    for prefix, n in LAYERS:
        if module == prefix or module.startswith(prefix + "."):
            if best is None or len(prefix) > len(best[0]):
                best = (prefix, n)
    return None if best is None else best[1]


def _resolve(module: str, node: ast.ImportFrom) -> list[str]:
    """The project modules an ``import`` names (``from pkg import sub`` counts ``pkg.sub`` when it is one)."""
    if node.level:
        parts = module.split(".")
        is_pkg = FILES[module].endswith("__init__.py")
        base = parts if is_pkg else parts[:-1]
        base = base[: len(base) - (node.level - 1)] if node.level > 1 else base
        target = ".".join(base + ([node.module] if node.module else []))
    else:
        target = node.module or ""
    out = []
    for alias in node.names:
        sub = f"{target}.{alias.name}"
        out.append(sub if sub in FILES else target)
    return [t for t in out if t in FILES]


def imports(module: str, top_level_only: bool):
    """``[(target module, line, at top level)]`` of a module's imports of project modules."""
    tree = TREES[module]
    top = {id(n) for n in tree.body}
    out = []
    for node in ast.walk(tree):
        at_top = id(node) in top or _in_top_guard(tree, node)
        if top_level_only and not at_top:
            continue
        if isinstance(node, ast.Import):
            out += [(a.name, node.lineno, at_top) for a in node.names if a.name in FILES]
        elif isinstance(node, ast.ImportFrom):
            out += [(t, node.lineno, at_top) for t in _resolve(module, node)]
    return out


def _in_top_guard(tree, node) -> bool:
    """Imports inside a module-level ``if``/``try`` count as module level."""
    for stmt in tree.body:
        if isinstance(stmt, (ast.If, ast.Try)) and any(n is node for n in ast.walk(stmt)):
            return not any(isinstance(p, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef))
                           for p in ast.walk(stmt) if any(q is node for q in ast.walk(p)) and p is not stmt)
    return False


def test_every_module_has_a_layer():
    assert [m for m in FILES if layer(m) is None] == []


def test_layers_only_import_downwards():
    upward = []
    for m in FILES:
        for target, line, _ in imports(m, top_level_only=False):
            if layer(target) > layer(m):
                upward.append(f"{FILES[m]}:{line}: {m} (layer {layer(m)}) imports {target} (layer {layer(target)})")
    assert upward == []


def test_no_import_circles():
    graph = {m: {t for t, _, _ in imports(m, top_level_only=True) if t != m} for m in FILES}
    seen, stack, circles = set(), [], []

    def visit(m):
        if m in stack:
            circles.append(stack[stack.index(m):] + [m])
            return
        if m in seen:
            return
        seen.add(m)
        stack.append(m)
        for t in sorted(graph[m]):
            visit(t)
        stack.pop()

    for m in sorted(graph):
        visit(m)
    assert circles == []


def test_rooms_are_of_a_reasonable_size():
    big_files = [f"{p}: {n} lines" for p in FILES.values() if (n := open(p).read().count("\n")) > MAX_FILE_LINES]
    long_functions = []
    for m, tree in TREES.items():
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                decorators = " ".join(ast.unparse(d) for d in node.decorator_list)
                length = node.end_lineno - node.lineno + 1
                if length > MAX_FUNCTION_LINES and "jit" not in decorators:
                    long_functions.append(f"{FILES[m]}:{node.lineno} {node.name}: {length} lines")
    assert big_files == [] and long_functions == []


def test_imports_are_at_the_top_but_for_optional_heavy_ones_with_a_reason():
    inside, silent = 0, []
    for m, tree in TREES.items():
        lines = open(FILES[m]).read().split("\n")
        top = {id(n) for n in tree.body}
        for node in ast.walk(tree):
            if isinstance(node, (ast.Import, ast.ImportFrom)) and id(node) not in top and not _in_top_guard(tree, node):
                inside += 1
                if "#" not in lines[node.lineno - 1] and "#" not in lines[node.lineno - 2]:
                    silent.append(f"{FILES[m]}:{node.lineno}")
    assert silent == [] and inside <= MAX_FUNCTION_IMPORTS, (inside, silent)


def _constants(tree):
    docstrings = {id(n.body[0].value) for n in ast.walk(tree)
                  if isinstance(n, (ast.Module, ast.FunctionDef, ast.ClassDef, ast.AsyncFunctionDef)) and n.body
                  and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}
    return [n for n in ast.walk(tree) if isinstance(n, ast.Constant) and id(n) not in docstrings]


@pytest.mark.parametrize("value", ["TetherLibration-v0", 1_000_000])
def test_one_literal_for_the_env_id_and_the_heldout_seed(value):
    where = [f"{FILES[m]}:{n.lineno}" for m, tree in TREES.items() for n in _constants(tree)
             if type(n.value) is type(value) and n.value == value]
    assert len(where) == 1, where


def _layout_rows() -> dict[str, str]:
    """The development page's layout table: ``{folder: the row's text}``."""
    page = open(os.path.join(ROOT, "docs", "development.md")).read()
    rows = {}
    for line in page.split("\n"):
        m = re.match(r"\| `([\w/.]+/)`(?:, `[\w/.]+`)* \| (.*) \|$", line)
        if m:
            rows[m.group(1)] = m.group(2)
    return rows


def test_the_documented_layout_is_the_tree():
    """Every folder of modules has a row on the development page, and its row names every module in it;
    every folder the table names exists."""
    rows = _layout_rows()
    folders = {}
    for m, path in FILES.items():
        folder = os.path.relpath(os.path.dirname(path), ROOT) + "/"
        stem = os.path.basename(path)[:-3]
        if stem not in ("__init__", "__main__") and folder != "./":  # train.py: the command at the top
            folders.setdefault(folder, []).append(stem)
    missing_rows = sorted(f for f in folders if f not in rows)
    unnamed = sorted(f"{f}{stem}.py" for f, stems in folders.items() if f in rows
                     for stem in stems if f"`{stem}`" not in rows[f] and f"`{stem}.py`" not in rows[f])
    gone = sorted(f for f in rows if not os.path.isdir(os.path.join(ROOT, f)))
    assert (missing_rows, unnamed, gone) == ([], [], [])
