"""Sections on the simulators: warm-up, one orbit, yardstick, scaling, NumPy reference, rigid, fresh process."""
from __future__ import annotations

import math
import subprocess
import sys
import time

import numpy as np
from numba import njit

from rk4_yardstick import advance_rk4
from tether_env.core.continuum import compute_accelerations, node_masses
from tether_env.sim import numpy_reference
from tether_env.sim.flexible import FlexibleSimulator
from tether_env.sim.params import InitialConditions, NumericsParams, TetherParams
from tether_env.sim.rigid import RigidSimulator

from .common import ORBIT_S, ORBIT_STRETCH_S, ORBIT_TARGET_S, best_of, case_initial, flexible


@njit(cache=True)
def _force_loop(state, work, kp, current, bx, by, bz, reel_rate, n_calls):
    """``n_calls`` force evaluations (the cost of the right-hand side inside the integrator)."""
    total = 0.0
    for _ in range(n_calls):
        total += compute_accelerations(state, work, kp, current, bx, by, bz, reel_rate)
    return total


def measure_flexible(n_elements, n_steps, quick=False, integrator="implicit"):
    """Per-step cost of the flexible model with ``n_elements`` elements (and, explicit, per force evaluation)."""
    sim = flexible(n_elements, integrator)
    dt = sim.dt
    sim.advance(10 * dt, current=0.5)  # warm (already compiled by the warm-up section)

    def run():
        sim.advance(n_steps * dt, current=0.5)

    def reset():
        sim.reset()

    t_steps = best_of(run, setup=reset)
    us_step = 1e6 * t_steps / n_steps
    row = {"n_elements": n_elements, "integrator": integrator, "dt_s": dt, "steps_timed": n_steps,
           "us_per_step": us_step, "ns_per_step_per_element": 1e3 * us_step / n_elements,
           "sim_s_per_wall_s": dt / (us_step * 1e-6)}
    if integrator != "explicit":
        sim.reset()
        sim.advance(n_steps * dt, current=0.5)
        stats = sim.work.solver
        row["newton_iterations_per_step"] = float(stats[0] / max(stats[1], 1.0))
        return row
    # force evaluations alone, in a numba loop
    sim.reset()
    bx, by, bz = 1e-5, 2e-5, 3e-5
    n_calls = n_steps
    args = (sim.state, sim.work, sim.kernel_params, 0.5, bx, by, bz, 0.0)
    _force_loop(*args, 10)
    t_rhs = best_of(lambda: _force_loop(*args, n_calls))
    us_rhs = 1e6 * t_rhs / n_calls
    row.update({"us_per_rhs": us_rhs, "ns_per_rhs_per_element": 1e3 * us_rhs / n_elements})
    return row


def section_warmup(results, quick):
    t0 = time.perf_counter()
    for integrator in ("implicit", "explicit"):
        sim = flexible(45, integrator)
        sim.advance(1.0, current=0.5)
        sim.measure()
    t_flex = time.perf_counter() - t0
    t0 = time.perf_counter()
    sim = flexible(45)
    _force_loop(sim.state, sim.work, sim.kernel_params, 0.5, 1e-5, 2e-5, 3e-5, 0.0, 1)
    t_loop = time.perf_counter() - t0
    t0 = time.perf_counter()
    rs = RigidSimulator(initial=case_initial())
    rs.advance(1.0, current=0.5)
    rs.measure()
    t_rigid = time.perf_counter() - t0
    results["warmup"] = {"flexible_first_call_s": t_flex, "force_loop_first_call_s": t_loop,
                         "rigid_first_call_s": t_rigid}


def section_yardstick(results, quick):
    """Simulated seconds per wall second: the default (implicit) and the explicit integrator against a
    minimal 45-element RK4 kernel at its stability edge (0.099 s), one orbit at 0.5 A each."""
    duration = ORBIT_S / 5.0 if quick else ORBIT_S
    out = {}
    for name, numerics in (("implicit", NumericsParams()), ("explicit", NumericsParams(integrator="explicit"))):
        sim = FlexibleSimulator(TetherParams(), numerics, case_initial())
        sim.advance(10.0, current=0.5)
        out[name] = duration / best_of(lambda: sim.advance(duration, current=0.5), setup=sim.reset)
        out[name + "_dt_s"] = sim.dt
    rk = flexible(45)
    rk_dt = 0.099
    n_steps = int(round(duration / rk_dt))
    work = np.zeros((10,) + rk.state.pos.shape)
    mass = np.zeros(rk.state.natural.shape)
    node_masses(rk.state.natural, rk.n_deployed, rk.kernel_params, mass)

    def run_rk4():
        p, v = rk.state.pos.copy(), rk.state.vel.copy()
        advance_rk4(p, v, rk.state.natural, mass, rk.n_deployed, n_steps, rk_dt, 0.0, 0.5, rk.kernel_params, work)

    run_rk4()
    out["rk4"] = duration / best_of(run_rk4)
    out["rk4_dt_s"] = rk_dt
    results["yardstick"] = out


def section_flexible45(results, quick):
    """One orbit of the Table 1 model (45 elements) at 0.5 A with each integrator at its default step."""
    out = {}
    for integrator in ("implicit", "explicit"):
        sim = flexible(45, integrator)
        dt = sim.dt
        duration = ORBIT_S / 10.0 if quick else ORBIT_S

        def run():
            st = sim.advance(duration, current=0.5)
            assert st.ok, st

        wall = best_of(run, setup=sim.reset)
        n_steps = int(math.floor(duration / dt + 1e-9))
        orbit_wall = wall * ORBIT_S / duration
        per = measure_flexible(45, (2_000 if quick else 10_000) if integrator == "implicit" else
                               (20_000 if quick else 100_000), quick, integrator)
        out[integrator] = {"dt_s": dt, "simulated_s": duration, "wall_s": wall, "sim_s_per_wall_s": duration / wall,
                           "orbit_wall_s": orbit_wall, "us_per_step": 1e6 * wall / n_steps, **{
                               k: per[k] for k in ("us_per_rhs", "newton_iterations_per_step") if k in per}}
    out["orbit_target_s"] = ORBIT_TARGET_S
    out["orbit_stretch_s"] = ORBIT_STRETCH_S
    out["orbit_target_met"] = out["implicit"]["orbit_wall_s"] <= ORBIT_TARGET_S
    results["flexible45"] = out


def section_scaling(results, quick):
    rows = []
    for integrator in ("implicit", "explicit"):
        for n_el in (15, 45, 90, 180):
            budget = (20_000 if not quick else 4_000) if integrator == "implicit" else (200_000 if not quick else 40_000)
            rows.append(measure_flexible(n_el, max(500, budget * 15 // n_el), quick, integrator))
    results["scaling"] = rows


def section_naive(results, quick):
    """Speed ratio against the plain-NumPy reference (:mod:`tether_env.sim.numpy_reference`, same scheme and step)."""
    n_steps = 100 if quick else 500
    sim = flexible(45, "explicit")
    n = sim.n_deployed
    dt = sim.dt
    pos0 = sim.node_positions()
    vel0 = sim.node_velocities()
    natural = sim.state.natural.copy()

    def run_naive():
        p, v = pos0, vel0
        for k in range(n_steps):
            p, v = numpy_reference.naive_step(p, v, natural, n, dt, 0.5, k * dt, sim.tether, sim.numerics)

    t_naive = best_of(run_naive)

    # 500 kernel steps take well under 1 ms: time a 50 times longer run in one call, so that
    # neither the timer resolution nor the Python overhead of ``advance`` enters the ratio
    blocks = 50
    t_kernel = best_of(lambda: sim.advance(blocks * n_steps * dt, current=0.5), setup=sim.reset) / blocks
    results["naive"] = {
        "steps": n_steps,
        "naive_us_per_step": 1e6 * t_naive / n_steps,
        "numba_us_per_step": 1e6 * t_kernel / n_steps,
        "speed_ratio": t_naive / t_kernel,
    }


def section_rigid(results, quick):
    tether = TetherParams()
    duration = 20.0 / tether.orbit_rate
    start = InitialConditions.from_degrees(10.0, 0.0, 10.0, 0.0, 1.0, 0.0)
    sim = RigidSimulator(tether, initial=start)

    def reset():
        sim.set_state(start, time_s=0.0)

    wall = best_of(lambda: sim.advance(duration, current=0.5), setup=reset)
    results["rigid"] = {"simulated_rad": 20.0, "simulated_s": duration, "wall_s": wall,
                        "sim_s_per_wall_s": duration / wall}


FRESH_CMD = ("import time; t=time.time(); from tether_env.sim.flexible import FlexibleSimulator; "
             "s=FlexibleSimulator(); s.advance(1.0); print(time.time()-t)")


def section_fresh_process(results, quick):
    times = []
    for _ in range(2):
        out = subprocess.run([sys.executable, "-c", FRESH_CMD], capture_output=True, text=True, timeout=600)
        if out.returncode != 0:
            results["fresh_process"] = {"error": out.stderr.strip()[-500:]}
            return
        times.append(float(out.stdout.strip().splitlines()[-1]))
    results["fresh_process"] = {"first_s": times[0], "second_s": times[1],
                                "recompiles": times[1] > 2.0}
