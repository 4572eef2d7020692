"""Speed benchmark of the simulators and the environment: ``python tools/benchmark.py [--quick] [--json FILE]``.

Everything is measured in the same run, with ``time.perf_counter``, best of 3 repeats, after a
warm-up call (the warm-up, which loads the numba cache or compiles, is reported separately).

Sections (each a function ``section(results, quick) -> None`` that adds a key to ``results``,
in the modules of ``tools/bench/``; :data:`SECTIONS` is the ordered registry, extend it with
:func:`register_section`):

* ``machine``: processor, cores, Python / numpy / numba versions.
* ``warmup``: wall time of the first simulator construction + ``advance`` in this process.
* ``flexible45``: the Table 1 flexible model (45 elements) at its default step: simulated
  seconds per wall second, wall time for one orbit (5336 s), microseconds per step and per
  force evaluation (``core.continuum.compute_accelerations``; the scheme does one per step).
* ``yardstick``: the integrators against a minimal RK4 kernel at its stability edge (``tools/rk4_yardstick.py``).
* ``scaling``: per-step and per-force-evaluation cost for N = 15, 45, 90, 180, and per element.
* ``naive``: speed ratio against the plain-NumPy reference ``tether_env.sim.numpy_reference`` (same scheme, step).
* ``rigid``: wall time for 20 rad of orbit of the rigid model.
* ``fresh_process``: import + build + ``advance(1 s)`` in a new Python process (second of two
  runs, so the numba cache is warm).
* ``env``: environment steps per second (default kwargs, random actions), directly, through
  ``gym.make``, and the share of wall time outside the compiled step call.
* ``vector``: the batched environment against the single one and ``SubprocVecEnv``.
* ``contention``: the batched environment (64 copies) against the single one with 0, 1 and 2
  CPU-bound neighbour processes on the machine.
* ``training``: PPO training throughput of ``train.py`` (``SubprocVecEnv`` and the batched env).

The script lives outside the installed package: it needs the source checkout (``tools/``, ``train.py``).
"""
from __future__ import annotations

import argparse
import json
import os
import sys

TOOLS_DIR = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(TOOLS_DIR)
for _path in (TOOLS_DIR, ROOT):  # the bench package and rk4_yardstick; train.py for the training section
    if _path not in sys.path:
        sys.path.insert(0, _path)

from bench.common import section_machine  # noqa: E402
from bench.contention import benchmark_contention, section_contention  # noqa: E402
from bench.env import benchmark_env, section_env  # noqa: E402
from bench.report import format_report  # noqa: E402
from bench.simulator import (  # noqa: E402
    section_flexible45, section_fresh_process, section_naive, section_rigid, section_scaling, section_warmup,
    section_yardstick,
)
from bench.training import benchmark_training, section_training  # noqa: E402
from bench.vector import benchmark_vector, section_vector  # noqa: E402

__all__ = ["SECTIONS", "register_section", "run_benchmark", "main", "format_report", "benchmark_env",
           "benchmark_vector", "benchmark_contention", "benchmark_training"]

SECTIONS = [
    ("machine", section_machine),
    ("warmup", section_warmup),
    ("flexible45", section_flexible45),
    ("yardstick", section_yardstick),
    ("scaling", section_scaling),
    ("naive", section_naive),
    ("rigid", section_rigid),
    ("fresh_process", section_fresh_process),
    ("env", section_env),
    ("vector", section_vector),
    ("contention", section_contention),
    ("training", section_training),
]


def register_section(name, fn, after=None):
    """Add a section ``fn(results, quick)`` (e.g. environment steps per second) to :data:`SECTIONS`."""
    names = [s[0] for s in SECTIONS]
    if name in names:
        SECTIONS[names.index(name)] = (name, fn)
        return
    idx = len(SECTIONS) if after is None else names.index(after) + 1
    SECTIONS.insert(idx, (name, fn))


def run_benchmark(quick=False, sections=None) -> dict:
    """Run the benchmark sections (all, or the named ones) and return the results dict."""
    results = {"quick": bool(quick)}
    for name, fn in SECTIONS:
        if sections is not None and name not in sections and name not in ("machine", "warmup"):
            continue
        fn(results, quick)
    return results


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="shorter runs")
    ap.add_argument("--json", metavar="FILE", help="also write the results as JSON")
    ap.add_argument("--sections", nargs="*", help=f"run only these sections ({', '.join(s[0] for s in SECTIONS)})")
    args = ap.parse_args(argv)
    results = run_benchmark(quick=args.quick, sections=args.sections)
    print(format_report(results))
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(results, fh, indent=2, default=str)
    return results


if __name__ == "__main__":
    main()
