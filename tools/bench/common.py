"""What every section shares: the timer, the benchmark's cases and the machine's description."""
from __future__ import annotations

import math
import os
import platform
import subprocess
import sys
import time

import numba
import numpy as np

from tether_env.sim.flexible import FlexibleSimulator
from tether_env.sim.params import InitialConditions, NumericsParams, TetherParams

ORBIT_S = 5336.0  # one orbit of Table 1 [s] (2 pi / w = 5336.0 s)
REPEATS = 3
ORBIT_TARGET_S = 0.1  # target wall time for one orbit of the 45-element model [s], default integrator
ORBIT_STRETCH_S = 0.05


def best_of(fn, repeats=REPEATS, setup=None):
    """Smallest wall time [s] of ``fn()`` over ``repeats`` runs (``setup()`` untimed before each)."""
    best = math.inf
    for _ in range(repeats):
        if setup is not None:
            setup()
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def case_initial() -> InitialConditions:
    """The benchmark's initial state: 5 deg in plane, 10 deg out of plane, fully deployed."""
    return InitialConditions.from_degrees(theta_deg=5.0, phi_deg=10.0)


def flexible(n_elements: int, integrator: str = "implicit") -> FlexibleSimulator:
    """The Table 1 flexible model with ``n_elements`` elements from :func:`case_initial`."""
    return FlexibleSimulator(TetherParams(), NumericsParams(n_elements=n_elements, integrator=integrator),
                             case_initial())


_SPIN = ("import time\nfrom numba import njit\n@njit\ndef work(n):\n    s = 0.0\n"
         "    for i in range(n):\n        s += (i % 7) * 1e-9\n    return s\nwork(10)\nt = time.perf_counter()\n"
         "work(200_000_000)\nprint(time.perf_counter() - t)")


def parallel_capacity() -> float:
    """Cores' worth of CPU two concurrent CPU-bound processes get here (2.0: two free cores).

    A shared or oversubscribed machine gives less; the batched environment's parallel speed-up
    can never exceed it.
    """
    def run(k):
        procs = [subprocess.Popen([sys.executable, "-c", _SPIN], stdout=subprocess.PIPE, text=True) for _ in range(k)]
        return [float(p.communicate()[0].strip().splitlines()[-1]) for p in procs]

    alone = run(1)[0]
    together = run(2)
    return 2.0 * alone / max(together)


def section_machine(results, quick):
    results["machine"] = {
        "processor": platform.processor() or platform.machine(),
        "machine": platform.machine(),
        "cores": os.cpu_count(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "numba": numba.__version__,
        "platform": platform.platform(),
        "parallel_capacity_cores": parallel_capacity(),
    }
