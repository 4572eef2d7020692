"""The benchmark's text report: one formatter per section, in the order of the sections."""
from __future__ import annotations

import json

from .common import ORBIT_S, REPEATS


def _header(r: dict) -> list[str]:
    lines = []
    m = r.get("machine", {})
    lines.append("tether_env benchmark (python tools/benchmark.py)" + (" (quick)" if r.get("quick") else ""))
    lines.append(f"machine: {m.get('processor')} ({m.get('machine')}), {m.get('cores')} cores; "
                 f"python {m.get('python')}, numpy {m.get('numpy')}, numba {m.get('numba')}")
    lines.append(f"timing: time.perf_counter, best of {REPEATS}, after a warm-up call")
    if "parallel_capacity_cores" in m:
        lines.append(f"parallel capacity: two concurrent CPU-bound processes got {m['parallel_capacity_cores']:.2f} cores' "
                     f"worth of CPU (2.00 on two free cores)")
    if "warmup" in r:
        w = r["warmup"]
        lines.append(f"warm-up (cache load / compile, excluded below): flexible {w['flexible_first_call_s']:.3f} s, "
                     f"force loop {w['force_loop_first_call_s']:.3f} s, rigid {w['rigid_first_call_s']:.3f} s")
    return lines


def _flexible45(f: dict) -> list[str]:
    lines = ["", "Flexible model, N = 45, one orbit (5336 s) at 0.5 A, each integrator at its default step"]
    for k in ("implicit", "explicit"):
        g = f[k]
        extra = (f"; {g['newton_iterations_per_step']:.2f} Newton iterations a step" if "newton_iterations_per_step" in g
                 else f"; force evaluation {g['us_per_rhs']:.3f} us")
        lines.append(f"  {k:9s} dt = {g['dt_s']:.5f} s: one orbit {g['orbit_wall_s']:.4f} s, "
                     f"{g['sim_s_per_wall_s']:.0f} simulated s per wall s, {g['us_per_step']:.3f} us a step{extra}")
    ok = "met" if f["orbit_target_met"] else "NOT met"
    stretch = "met" if f["implicit"]["orbit_wall_s"] <= f["orbit_stretch_s"] else "not met"
    lines.append(f"  default (implicit): target one orbit <= {f['orbit_target_s']} s: {ok}; "
                 f"stretch <= {f['orbit_stretch_s']} s: {stretch}")
    return lines


def _yardstick(y: dict) -> list[str]:
    lines = ["", "Simulated seconds per wall second, one orbit at 0.5 A, N = 45, same process"]
    for k in ("implicit", "explicit", "rk4"):
        label = {"implicit": "implicit (default)", "explicit": "explicit", "rk4": "minimal RK4 (stability edge)"}[k]
        lines.append(f"  {label:30s} dt = {y[k + '_dt_s']:.4g} s  {y[k]:10.0f}   {y[k] / y['rk4']:6.2f}x RK4   "
                     f"one orbit {ORBIT_S / y[k]:.4f} s")
    return lines


def _scaling(rows: list) -> list[str]:
    lines = ["", "Scaling with the element count (each integrator at its default step for that N)",
             f"  {'integrator':>10} {'N':>5} {'dt [s]':>9} {'us/step':>9} {'ns/step/N':>10} {'orbit [s]':>10}"]
    for row in rows:
        orbit = ORBIT_S / row["sim_s_per_wall_s"]
        lines.append(f"  {row['integrator']:>10} {row['n_elements']:>5} {row['dt_s']:>9.5f} {row['us_per_step']:>9.3f} "
                     f"{row['ns_per_step_per_element']:>10.2f} {orbit:>10.3f}")
    lines.append("  (implicit: a fixed 1 s step, cost per simulated second ~ N; explicit: dt ~ 1/N, cost ~ N^2)")
    return lines


def _naive(nv: dict) -> list[str]:
    if "skipped" in nv:  # results of older versions, which looked for the reference among the tests
        return ["", f"Plain-NumPy reference: speed ratio skipped ({nv['skipped']})"]
    return ["", f"Plain-NumPy reference (tether_env/sim/numpy_reference.py, explicit scheme, same step, N = 45, "
                f"{nv['steps']} steps)",
            f"  numpy {nv['naive_us_per_step']:.1f} us/step, numba {nv['numba_us_per_step']:.3f} us/step: "
            f"speed ratio {nv['speed_ratio']:.0f}x"]


def _rigid(rg: dict) -> list[str]:
    return ["", f"Rigid model: 20 rad of orbit ({rg['simulated_s']:.0f} s) in {1e3 * rg['wall_s']:.2f} ms "
                f"({rg['sim_s_per_wall_s']:.3g} simulated s per wall s)"]


def _fresh_process(fp: dict) -> list[str]:
    if "error" in fp:
        return ["", f"Fresh process: failed: {fp['error']}"]
    verdict = "recompiles" if fp["recompiles"] else "numba cache used, no recompilation"
    return ["", f"Fresh process (import + build + advance 1 s): first {fp['first_s']:.2f} s, "
                f"second {fp['second_s']:.2f} s ({verdict})"]


def _env(e: dict) -> list[str]:
    lines = ["", "Environment TetherLibration-v0 (flexible, default kwargs, control_dt = 1 s, random actions)",
             f"  steps per second          {e['steps_per_s']:12.0f}   (through gym.make: "
             f"{e.get('steps_per_s_gym_make', float('nan')):.0f}; target >= 5000)",
             f"  per step                  {e['us_per_step']:12.1f} us; compiled step call {e['kernel_us_per_step']:.1f} us, "
             f"of which integration {e['physics_us_per_step']:.1f} us",
             f"  wall time outside the compiled step call {100 * e['overhead_share']:.0f} %, outside the integrator "
             f"{100 * e['overhead_share_vs_physics']:.0f} % (target <= 30 %)"]
    t = e.get("task")
    if t:
        kw = ", ".join(f"{k}={v}" for k, v in t["env_kwargs"].items() if k != "task")
        lines += [f"  the {t['name']} task's configuration ({kw}; the reel locked), control_dt = 1 s:",
                  f"  steps per second          {t['steps_per_s']:12.0f}   (through gym.make: "
                  f"{t.get('steps_per_s_gym_make', float('nan')):.0f}; target >= 30000 on a quiet host)",
                  f"  per step                  {t['us_per_step']:12.1f} us; compiled step call "
                  f"{t['kernel_us_per_step']:.1f} us, of which integration {t['physics_us_per_step']:.1f} us"]
    return lines


def _vector(v: dict) -> list[str]:
    settle = (f", {v['settle_steps']} untimed then {v['steps_per_copy']} timed steps a copy from a reset"
              if "settle_steps" in v else "")
    lines = ["", f"Batched environment (tether_env.make_sb3_vec, control_dt = {v['control_dt']:g} s, random actions{settle}; "
                 f"single environment up to {v['single']:.0f} steps/s)",
             f"  {'N':>5} {'batched':>10} {'x single':>9} {'1 thread':>10} {'x single':>9} {'Subproc':>10} {'x single':>9}"]
    for row in v["rows"]:
        def cell(key):
            if key not in row:
                return f"{'-':>10} {'':>9}"
            # against the single environment timed beside it (older results: against one figure)
            ref = row.get({"batched": "single", "batched_1_thread": "single_1_thread",
                           "subproc": "single_subproc"}[key], v["single"])
            return f"{row[key]:>10.0f} {row[key] / ref:>8.2f}x"
        lines.append(f"  {row['n_envs']:>5} {cell('batched')} {cell('batched_1_thread')} {cell('subproc')}")
    lines.append(f"  (steps/s summed over the copies; {v['threads']} numba threads unless '1 thread'; each ratio "
                 "against the single environment timed in turn with it, its best of the same rounds)")
    return lines


def _contention(c: dict) -> list[str]:
    lines = ["", f"Batched environment ({c['n_envs']} copies) against the single one with CPU-bound neighbour processes "
                 f"(control_dt = {c['control_dt']:g} s, random actions)",
             f"  {'neighbours':>10} {'single':>10} {'batched':>10} {'x single':>9} {'parallel kernel':>16}"]
    for row in c["rows"]:
        lines.append(f"  {row['neighbours']:>10} {row['single']:>10.0f} {row['batched']:>10.0f} {row['ratio']:>8.2f}x "
                     f"{'yes' if row.get('parallel_chosen') else 'no':>16}")
    lines.append("  (steps/s, the batch's summed over its copies; each the best of the rounds, the two timed in turn; "
                 "'parallel kernel': the batch's choice at the end)")
    return lines


def _training(t: dict) -> list[str]:
    lines = ["", f"PPO training throughput (python train.py --vec VEC --n-envs N [--no-residual], control_dt = "
                 f"{t['control_dt']:g} s, no evaluations)",
             f"  {'N':>5} {'vec':>8} {'residual':>9} {'steps':>7} {'learn [s]':>10} {'steps/s':>9}"]
    for row in t["rows"]:
        lines.append(f"  {row['n_envs']:>5} {row['vec']:>8} {str(row['residual']):>9} {row['steps']:>7} "
                     f"{row['learn_s']:>10.1f} {row['steps_per_s']:>9.0f}")
    lines.append("  (environment steps per wall second of model.learn: rollouts and PPO updates; target >= 2500 "
                 "with --vec batched)")
    return lines


# the formatter of each section's results, in the report's order
FORMATTERS = {"flexible45": _flexible45, "yardstick": _yardstick, "scaling": _scaling, "naive": _naive,
              "rigid": _rigid, "fresh_process": _fresh_process, "env": _env, "vector": _vector, "contention": _contention,
              "training": _training}


def format_report(r: dict) -> str:
    """The text report of a results dict (sections not known here are printed raw, as JSON)."""
    lines = _header(r)
    for key, fmt in FORMATTERS.items():
        if key in r:
            lines += fmt(r[key])
    known = {"quick", "machine", "warmup", *FORMATTERS}
    for key, val in r.items():
        if key not in known:
            lines += ["", f"{key}: {json.dumps(val, default=str)}"]
    return "\n".join(lines)
