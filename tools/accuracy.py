"""The flexible model's error against converged solutions (``python tools/accuracy.py``).

Each case is run at the default integrator step ``dt`` (``NumericsParams.time_step``; 1 s for
the implicit integrator), at ``dt/2`` and ``dt/4``, and at ``dt/64``, the converged reference;
the reference is run a second time with its start turned by 1e-9 rad in ``theta`` (the whole
tether rotated about the orbit normal). The cases:

* ``random``: uniform random controls of every actuator (current, deployer tension, attachment
  velocity) held 1 s each, from the vertical, fully deployed tether;
* one per benchmark task: the reference controller's actions recorded in the task's benchmark
  environment at the default step on one tuning seed (``tether_env.tasks.seeds.TUNING``), then
  replayed open loop in the same environment with a smaller integrator step (env kwarg
  ``time_step``; the environment's inner laws, the wave-absorbing attachment and the actuator
  lag, run at their own fixed period whatever the step).

For each quantity -- ``theta``, ``phi``, the deployed length, the midpoint deflection
``|d|``, its running maximum, the deployer tension and the energy change ``J(t) - J(0)`` -- the
error of a run is its largest distance from the reference over the *deterministic horizon*: up
to the first sample where the perturbed reference has moved further from the reference than the
default step has (the running maxima of the two distances), the perturbation having at least
doubled from its start. Past it a difference of the size of
the step error is made by a 1e-9 rad change of the start, so a pointwise comparison means
nothing there. The horizon is found at the default step and used for ``dt/2`` and ``dt/4`` too;
``order`` is ``log2`` of the ratio of successive errors (2 for a second-order scheme).

``--metrics`` adds each task's benchmark metric and success count at ``dt``, ``dt/2`` and
``dt/4`` (:mod:`tools.step_convergence`, the reference controller), on the held-out seeds by
default (measured, not tuned on).

    python tools/accuracy.py                       # the report: docs/physics/accuracy.json and a Markdown table
    python tools/accuracy.py --metrics             # with the benchmark metrics on 50 held-out seeds (slow)
    python tools/accuracy.py --quick --json /tmp/a.json   # seconds: short runs, reference at dt/16
    python tools/accuracy.py --agents --metrics    # the shipped agents' actions: docs/physics/accuracy_agents.json

``--agents`` replays a saved agent's recorded actions instead (each task's best shipped agent, training seed 0,
by default), in the env kwargs it was trained in, at the fixed steps only; with ``--metrics`` it scores the agent
closed loop at each step as the benchmark does.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import sys
import time
import warnings

import gymnasium as gym
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # the sibling step_convergence

import step_convergence  # noqa: E402
import verify  # noqa: E402
from reel_accuracy import reel_law_retrieval, reel_markdown, reel_order_limit, reel_running  # noqa: E402
from verify import retrieval_run  # noqa: E402  (the retrieval under the reference law)

from agents.evaluate import policy_factory  # noqa: E402
from agents.io import TRAINED_DIR  # noqa: E402
from tether_env.benchmark.policies import build_policy  # noqa: E402
from tether_env.core.state import SV_ACCEPTED, SV_AT_FLOOR, SV_ITERS, SV_REJECTED  # noqa: E402
from tether_env.core.sensors import M_DEFL_IN, M_DEFL_OUT, M_ENERGY, M_LENGTH, M_PHI, M_TENSION, M_THETA, M_TIME  # noqa: E402
from tether_env.env import ENV_ID  # noqa: E402
from tether_env.provenance import command_line, machine  # noqa: E402
from tether_env.sim import analysis  # noqa: E402
from tether_env.sim.flexible import FlexibleSimulator  # noqa: E402
from tether_env.sim.params import InitialConditions, NumericsParams, TetherParams, default_time_step  # noqa: E402
from tether_env.tasks import benchmark_tasks, task  # noqa: E402
from tether_env.tasks.seeds import HELDOUT, TUNING  # noqa: E402


DEFAULT_JSON = os.path.join("docs", "physics", "accuracy.json")
AGENTS_JSON = os.path.join("docs", "physics", "accuracy_agents.json")
AGENTS = {  # the agents replayed by --agents: each task's best shipped agent on the leaderboard, training seed 0
    "stationkeeping": "ppo_imitation_stationkeeping_s0",
    "deployment": "ppo_deployment_s0",
    "retrieval": "ppo_plans_finetune_retrieval_s0",
    "electrodynamic": "ppo_imitation_electrodynamic_s0",
    "robust_stationkeeping": "ppo_imitation_robust_stationkeeping_s0",
}
PERTURBATION = 1e-9  # rad, the start change that sets the deterministic horizon
DIVISORS = (1, 2, 4)  # the steps measured: dt / divisor
GROWTH = 2.0  # the perturbation counts once it has grown this much
FLOOR = 1e-6  # ... and is more than this fraction of the quantity's largest magnitude (not round-off)
REFERENCE_DIVISOR = 64  # the converged solution: dt / 64
QUICK_REFERENCE_DIVISOR = 16
QUANTITIES = (  # name, unit, what
    ("theta", "rad", "in-plane libration angle"),
    ("phi", "rad", "out-of-plane libration angle"),
    ("length", "m", "deployed (natural) length"),
    ("deflection", "m", "midpoint deflection |d| from the chord"),
    ("max_deflection", "m", "running maximum of |d|"),
    ("tension", "N", "deployer tension"),
    ("energy_change", "J", "J(t) - J(0), the Jacobi integral's change"),
)
LATE_RETRIEVAL_CUT = 17.5  # rad of w t: how far the late retrieval is compared
HORIZON_FRACTION = 0.01  # the late retrieval's horizon: a 1e-9 rad start change moves |d| by 1 % of its peak
RANDOM_HOLD = 1.0  # s, each random control is held this long
RANDOM_DURATION = 60.0  # s (the horizon under random actions is some 10-30 s)
TOLERANCES = (1e-7, 1e-9)  # the step-size control's rtol measured (steps of at most dt; tether_env.core.adaptive)
WORK_DIVISORS = (8, 16)  # fixed steps dt/8, dt/16 beside them: the same work as the control's, spent evenly


# -- sampling and perturbing ----------------------------------------------------------------
def sample(sim) -> list[float]:
    """``[t, theta, phi, length, |d|, tension, J]`` of the simulator now (SI units)."""
    m = sim.measure_array()
    return [float(m[M_TIME]), float(m[M_THETA]), float(m[M_PHI]), float(m[M_LENGTH]),
            float(math.hypot(m[M_DEFL_IN], m[M_DEFL_OUT])), float(m[M_TENSION]), float(m[M_ENERGY])]


def series(rows) -> dict:
    """The sampled rows as time series of :data:`QUANTITIES` (and ``time_s``)."""
    a = np.asarray(rows, dtype=float)
    return {"time_s": a[:, 0], "theta": a[:, 1], "phi": a[:, 2], "length": a[:, 3], "deflection": a[:, 4],
            "max_deflection": np.maximum.accumulate(a[:, 4]), "tension": a[:, 5], "energy_change": a[:, 6] - a[0, 6]}


def step_counts(sim) -> dict:
    """The implicit integrator's Newton iterations (its work: an iteration costs the same at any step), and the
    step-size control's accepted steps, rejected trials and steps at its floor, so far."""
    sv = sim.work.solver
    return {"newton_iterations": int(sv[SV_ITERS]), "accepted": int(sv[SV_ACCEPTED]),
            "rejected": int(sv[SV_REJECTED]), "at_floor": int(sv[SV_AT_FLOOR])}


def turn_theta(sim: FlexibleSimulator, angle: float) -> None:
    """Rotate every node's position and velocity about the orbit normal (z) by ``angle`` [rad]: ``theta += angle``."""
    c, s = math.cos(angle), math.sin(angle)
    n = sim.n_deployed + 1
    for arr in (sim.state.pos, sim.state.vel):
        x, y = arr[:n, 0].copy(), arr[:n, 1].copy()
        arr[:n, 0] = c * x - s * y
        arr[:n, 1] = s * x + c * y


# -- the random-action case -----------------------------------------------------------------
def random_controls(tether: TetherParams, duration: float, seed: int) -> list:
    """Uniform random ``(current [A], tension [N], (v_y, v_z) [m/s])`` for each hold of :data:`RANDOM_HOLD`.

    The current over its limit, the tension over ``[0, 2 T_eq(L)]``, the attachment velocity over its limit.
    """
    rng = np.random.default_rng(seed)
    teq = analysis.equilibrium_tension(tether)
    n = int(round(duration / RANDOM_HOLD))
    out = []
    for _ in range(n):
        i, t, vy, vz = rng.uniform(-1.0, 1.0, 4)
        out.append((i * tether.current_limit, (t + 1.0) * teq,
                    (vy * tether.attachment_speed_limit, vz * tether.attachment_speed_limit)))
    return out


def run_random(controls, time_step: float, perturb: float = 0.0, rtol: float | None = None) -> dict:
    """The random controls on the flexible simulator (Table 1 system, vertical, full length) at ``time_step``
    (the largest step with the step-size control's tolerance ``rtol``)."""
    sim = FlexibleSimulator(TetherParams(), NumericsParams(time_step=time_step, rtol=rtol), InitialConditions())
    if perturb:
        turn_theta(sim, perturb)
    rows = [sample(sim)]
    for current, tension, vel in controls:
        status = sim.advance(RANDOM_HOLD, current=current, tension=tension, attachment_velocity=vel)
        if not status.ok:
            break
        rows.append(sample(sim))
    return {**series(rows), "steps": step_counts(sim)}


# -- the benchmark tasks' cases ---------------------------------------------------------------
def _env(env_kwargs: dict, time_step: float | None, rtol: float | None = None):
    """The environment of ``env_kwargs`` at integrator step ``time_step`` (``None``: the default)."""
    kwargs = dict(env_kwargs)
    if time_step is not None:
        kwargs["time_step"] = time_step
    if rtol is not None:
        kwargs["rtol"] = rtol
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return gym.make(ENV_ID, **kwargs)


def recorded_actions(env_kwargs: dict, factory, seed: int, max_steps: int | None = None) -> np.ndarray:
    """The actions ``(steps, n_actions)`` of the policy ``factory(config)`` in the environment of ``env_kwargs``
    (default step), closed loop from reset ``seed``."""
    env = _env(env_kwargs, None)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # an agent's pickle warning: the shipped agents are the project's own
        policy = build_policy(factory, env.unwrapped.config)
    obs, _ = env.reset(seed=seed)
    actions, state, start = [], None, True
    while max_steps is None or len(actions) < max_steps:
        action, state = policy.predict(obs, state=state, episode_start=np.array([start]), deterministic=True)
        start = False
        actions.append(np.asarray(action, dtype=np.float64).copy())
        obs, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            break
    env.close()
    return np.asarray(actions)


def reference_actions(name: str, seed: int, max_steps: int | None = None) -> np.ndarray:
    """The reference controller's actions ``(steps, n_actions)`` on task ``name``'s benchmark env (default step)."""
    return recorded_actions(task(name).env_kwargs(), policy_factory("reference", True), seed, max_steps)


def replay(env_kwargs: dict, seed: int, actions: np.ndarray, time_step: float, perturb: float = 0.0,
           rtol: float | None = None) -> dict:
    """``actions`` replayed open loop in the environment of ``env_kwargs`` at integrator step ``time_step`` (the
    largest step with the step-size control's tolerance ``rtol``)."""
    env = _env(env_kwargs, time_step, rtol)
    env.reset(seed=seed)
    sim = env.unwrapped.sim
    if perturb:
        turn_theta(sim, perturb)
    rows = [sample(sim)]
    for a in actions:
        _, _, terminated, _, _ = env.step(a.astype(np.float32))
        rows.append(sample(sim))
        if terminated:
            break
    env.close()
    return {**series(rows), "steps": step_counts(sim)}


# -- the comparison -------------------------------------------------------------------------
def _trim(runs: dict) -> dict:
    """All runs cut to the shortest (a run that ended early)."""
    n = min(len(r["time_s"]) for r in runs.values())
    return {k: {q: v[:n] for q, v in r.items()} for k, r in runs.items()}


def horizon_index(err: np.ndarray, spread: np.ndarray, floor: float = 0.0) -> int:
    """The first sample where the running maximum of ``spread`` exceeds that of ``err``, has *grown* to more than
    :data:`GROWTH` times its start (an angle starts ``PERTURBATION`` apart) and exceeds ``floor`` (round-off:
    :data:`FLOOR` times the quantity's largest magnitude); the last sample if it never does."""
    e, d = np.maximum.accumulate(err), np.maximum.accumulate(spread)
    past = np.nonzero((d > e) & (d > GROWTH * spread[0]) & (d > floor))[0]
    return int(past[0]) if past.size else len(err) - 1


def compare(runs: dict, divisors=DIVISORS, tolerances=(), extra_divisors=()) -> dict:
    """Errors against ``runs["reference"]`` over the deterministic horizon (see the module docstring).

    ``runs`` maps each divisor (and ``"reference"``, ``"perturbed"``, each of ``extra_divisors``, and
    ``"rtol=<r>"`` for each of ``tolerances``) to :func:`series`. Returns, per quantity, the horizon [s], the reference's largest
    magnitude there (``scale``), the error at each divisor (and at each tolerance, over the same
    horizon), and the orders ``log2(e(dt/k) / e(dt/2k))``.
    """
    runs = _trim(runs)
    ref, pert = runs["reference"], runs["perturbed"]
    t = ref["time_s"]
    out = {}
    keys = [*divisors, *extra_divisors, *(f"rtol={r:g}" for r in tolerances)]
    for name, unit, _ in QUANTITIES:
        err = {k: np.abs(runs[k][name] - ref[name]) for k in keys}
        spread = np.abs(pert[name] - ref[name])
        i = horizon_index(err[divisors[0]], spread, FLOOR * float(np.abs(ref[name]).max()))
        errors = {str(k): float(err[k][: i + 1].max()) for k in keys}
        worst = int(np.argmax(err[divisors[0]][: i + 1]))
        orders = [math.log2(errors[str(a)] / errors[str(b)]) if errors[str(b)] > 0.0 and errors[str(a)] > 0.0
                  else None for a, b in zip(divisors, divisors[1:])]
        out[name] = {"unit": unit, "horizon_s": float(t[i]), "whole_run": bool(i == len(t) - 1),
                     "scale": float(np.abs(ref[name][: i + 1]).max()), "spread": float(spread[: i + 1].max()),
                     "worst_time_s": float(t[worst]),
                     "errors": errors, "orders": orders}
    return {"duration_s": float(t[-1]), "quantities": out}


def run_case(make_run, dt0: float, ref_div: int, divisors=DIVISORS, tolerances=TOLERANCES,
             extra_divisors=WORK_DIVISORS) -> tuple[dict, dict]:
    """``make_run(time_step, perturb, rtol) -> series`` at every divisor and extra divisor, at the default step
    with each of ``tolerances``, the reference and its perturbed twin: ``(compare(runs), runs)``; the comparison
    adds each run's Newton iterations over the default step's (``cost``) and the step-size control's step
    counts."""
    runs, steps = {}, {}

    def run(key, *args):
        runs[key] = make_run(*args)
        steps[key] = runs[key].pop("steps")

    for k in (*divisors, *extra_divisors):
        run(k, dt0 / k, 0.0, None)
    for r in tolerances:
        run(f"rtol={r:g}", dt0, 0.0, r)
    run("reference", dt0 / ref_div, 0.0, None)
    run("perturbed", dt0 / ref_div, PERTURBATION, None)
    out = compare(runs, divisors, tolerances, extra_divisors)
    base = steps[divisors[0]]["newton_iterations"]
    out["cost"] = {str(k): v["newton_iterations"] / base for k, v in steps.items() if k != "perturbed"}
    out["tolerance_steps"] = {k: v for k, v in steps.items() if str(k).startswith("rtol=")}
    return out, _trim(runs)


def random_case(dt0: float, ref_div: int, duration: float, seed: int, at: float = 10.0) -> dict:
    """The random-control case; ``energy_at`` is the relative error of ``J(at) - J(0)`` at each divisor and
    tolerance."""
    controls = random_controls(TetherParams(), duration, seed)
    out, runs = run_case(lambda ts, p, r: run_random(controls, ts, p, r), dt0, ref_div)
    i = int(np.searchsorted(runs["reference"]["time_s"], at - 1e-9))
    ref = runs["reference"]["energy_change"][i]
    out["energy_at"] = {"time_s": float(runs["reference"]["time_s"][i]), "reference_J": float(ref),
                        "relative_errors": {str(k): float(abs(runs[k]["energy_change"][i] / ref - 1.0))
                                            for k in [*DIVISORS, *(f"rtol={r:g}" for r in TOLERANCES)]}}
    out.update(case="random", description=f"random controls of every actuator held {RANDOM_HOLD:g} s, "
                                          f"{duration:g} s from the vertical (control seed {seed})")
    return out


def task_case(name: str, dt0: float, ref_div: int, seed: int, max_steps: int | None) -> dict:
    """The reference's recorded actions on task ``name`` replayed at each step, with the step-size control."""
    kwargs = task(name).env_kwargs()
    actions = reference_actions(name, seed, max_steps)
    out, _ = run_case(lambda ts, p, r: replay(kwargs, seed, actions, ts, p, r), dt0, ref_div)
    out.update(case=name, description=f"the reference's {len(actions)} actions on task {name!r}, "
                                      f"seed {seed}, replayed open loop")
    return out


def agent_case(path: str, dt0: float, ref_div: int, seed: int, max_steps: int | None) -> dict:
    """A saved agent's recorded actions, in the env kwargs it was trained in, replayed at each fixed step."""
    name, kwargs = step_convergence.agent_task(path)
    actions = recorded_actions(kwargs, policy_factory("agent", path), seed, max_steps)
    out, _ = run_case(lambda ts, p, r: replay(kwargs, seed, actions, ts, p, r), dt0, ref_div,
                      tolerances=(), extra_divisors=())
    agent = os.path.basename(os.path.normpath(path))
    for key in ("cost", "tolerance_steps"):  # the step-size control is measured on the reference's cases
        out.pop(key, None)
    out.update(case=f"{name}: {agent}", task=name, agent=agent,
               description=f"agent {agent}'s {len(actions)} actions on task {name!r} (its env kwargs), "
                           f"seed {seed}, replayed open loop")
    return out


# -- the known limits: the reel running, the late retrieval ---------------------------------
def late_retrieval(divisors=(1, 2, 4, 8), cut: float = LATE_RETRIEVAL_CUT, tolerances=TOLERANCES) -> dict:
    """The retrieval with the reference law (:func:`retrieval_run`) at the default step and smaller ones: the
    largest pointwise differences of ``|d|`` and of the length from the default step, up to the deterministic
    horizon and up to ``cut`` rad. The horizon: where a start turned by +-PERTURBATION in ``phi`` moves ``|d|``
    by more than HORIZON_FRACTION of its peak, at the finest step (both signs; the earlier)."""
    dt0 = float(verify.FLEX_DT)
    runs = {k: retrieval_run(dt0 / k, cut) for k in divisors}
    fine = divisors[-1]
    tau, d_fine, _ = runs[fine]
    peak = float(runs[1][1].max())
    spread = np.zeros_like(d_fine)
    for sign in (1.0, -1.0):
        _, d_p, _ = retrieval_run(dt0 / fine, cut, phi=task("retrieval").initial.phi + sign * PERTURBATION)
        n = min(len(d_p), len(d_fine))
        spread[:n] = np.maximum(spread[:n], np.abs(d_p[:n] - d_fine[:n]))
    over = np.nonzero(spread > HORIZON_FRACTION * peak)[0]
    horizon = float(tau[over[0]]) if len(over) else float(tau[-1])
    out = {"cut_rad": cut, "horizon_rad": horizon, "horizon_fraction": HORIZON_FRACTION,
           "peak_deflection_m": peak, "spread_after_horizon_m": float(spread[tau > horizon].max(initial=0.0)),
           "deflection_m": {}, "length_m": {}, "deflection_to_horizon_m": {}, "length_to_horizon_m": {}}
    _, d0, l0 = runs[1]
    for k in divisors[1:]:
        _, d, length = runs[k]
        n = min(len(d), len(d0), len(tau))
        upto, before = tau[:n] <= cut, tau[:n] <= horizon
        dd, dl = np.abs(d[:n] - d0[:n]), np.abs(length[:n] - l0[:n])
        out["deflection_m"][str(k)] = float(dd[upto].max())
        out["length_m"][str(k)] = float(dl[upto].max())
        out["deflection_to_horizon_m"][str(k)] = float(dd[before].max())
        out["length_to_horizon_m"][str(k)] = float(dl[before].max())
    # the default step and the step-size control against the finest fixed step, up to the horizon
    out["to_finest_to_horizon_m"] = {}
    for key, (_, d, length) in [("1", runs[1]), *((f"rtol={r:g}", retrieval_run(dt0, cut, rtol=r))
                                                  for r in tolerances)]:
        n = min(len(d), len(d_fine), len(tau))
        before = tau[:n] <= horizon
        out["to_finest_to_horizon_m"][key] = {"deflection": float(np.abs(d[:n] - d_fine[:n])[before].max()),
                                              "length": float(np.abs(length[:n] - runs[fine][2][:n])[before].max())}
    out["final_length_m"] = float(l0[-1])
    return out


# -- the benchmark metrics (tools/step_convergence.py) ---------------------------------------
def metric_convergence(name: str, seeds: int, seed0: int, steps, workers=None, agent: str | None = None) -> dict:
    """The benchmark metric and successes on task ``name`` at each step (:mod:`tools.step_convergence`): of the
    reference, or of the saved agent at ``agent`` (in its own env kwargs)."""
    who = ["--policy", "reference", "--task", name] if agent is None else ["--agent", agent]
    argv = [*who, "--seeds", str(seeds), "--seed0", str(seed0), "--steps", *map(str, steps)]
    if workers:
        argv += ["--workers", str(workers)]
    res = step_convergence.main(argv)
    primary = task(name).primary_metric
    base = res[steps[0]]
    out = {"metric": primary, "seeds": f"{seed0}..{seed0 + seeds - 1}", "steps": {}}
    for s in steps:
        rows = res[s]
        vals = np.array([rows[k]["primary"] for k in base], dtype=float)
        ref_vals = np.array([base[k]["primary"] for k in base], dtype=float)
        rel = np.abs(vals - ref_vals) / np.maximum(np.abs(ref_vals), 1e-300)
        out["steps"][str(s)] = {
            "successes": int(sum(rows[k]["success"] for k in base)), "mean": float(vals.mean()),
            "same_outcome": int(sum(rows[k]["success"] == base[k]["success"] for k in base)),
            "median_rel_diff": float(np.median(rel)), "max_rel_diff": float(rel.max())}
    return out


# -- the report -----------------------------------------------------------------------------
def _fmt(x) -> str:
    if x is None:
        return "-"
    return "0" if x == 0.0 else f"{x:.3g}"


def markdown(report: dict) -> str:
    """The report's tables (Markdown)."""
    dt0 = report["time_step_s"]
    agents = report.get("policy") == "agents"
    command = "`python tools/accuracy.py --agents`" if agents else "`python tools/accuracy.py`"
    lines = [f"Errors against the converged solution (step {dt0:g}/{report['reference_divisor']} s) over the "
             f"deterministic horizon ({command}); \"spread\" is what the 1e-9 rad start change "
             "makes over the horizon, and an error marked * is not above it:", "",
             f"| case | quantity | horizon [s] | scale | spread | error at {dt0:g} s | (at [s]) | at {dt0 / 2:g} s "
             f"| at {dt0 / 4:g} s | orders |", "|---|---|---|---|---|---|---|---|---|---|"]
    for case in report["cases"]:
        for name, unit, _ in QUANTITIES:
            q = case["quantities"][name]
            e = {k: _fmt(v) + ("*" if 0.0 < v <= q["spread"] else "") for k, v in q["errors"].items()}
            hz = f"{q['horizon_s']:.0f}" + (" (all)" if q["whole_run"] else "")
            lines.append(f"| {case['case']} | {name} [{unit}] | {hz} | {_fmt(q['scale'])} | {_fmt(q['spread'])} "
                         f"| {e['1']} | {q['worst_time_s']:.0f} | {e['2']} | {e['4']} "
                         f"| {', '.join(_fmt(o) for o in q['orders'])} |")
    if any("cost" in case for case in report["cases"]):
        names = [n for n, _, _ in QUANTITIES if n != "max_deflection"]
        lines += ["", f"The step-size control (`rtol`, steps of at most {dt0:g} s) against fixed steps, errors over the "
                  "same horizons; \"work\" is the Newton iterations over the default step's (an iteration costs "
                  "the same at any step), \"mean step\" the run's duration over its accepted steps:", "",
                  "| case | setting | work | mean step [s] | steps at the floor | "
                  + " | ".join(f"{n} [{u}]" for n, u, _ in QUANTITIES if n != "max_deflection") + " |",
                  "|---|---|---|---|---|" + "---|" * len(names)]
        for case in report["cases"]:
            if "cost" not in case:
                continue
            q = case["quantities"]
            fixed = [k for k in case["cost"] if k.isdigit()]
            for key in [*fixed, *case["tolerance_steps"]]:
                setting = f"fixed {dt0 / int(key):g} s" if key.isdigit() else key
                st = case["tolerance_steps"].get(key)
                mean = _fmt(case["duration_s"] / st["accepted"]) if st and st["accepted"] else "-"
                floor = str(st["at_floor"]) if st else "-"
                lines.append(f"| {case['case']} | {setting} | {case['cost'][key]:.3g} | {mean} | {floor} | "
                             + " | ".join(_fmt(q[n]["errors"][key]) for n in names) + " |")
    for case in report["cases"]:
        if "energy_at" in case:
            ea = case["energy_at"]
            rel = ", ".join(f"{100 * v:.2g} % " + (f"at {dt0 / int(k):g} s" if k.isdigit() else f"with {k}")
                            for k, v in ea["relative_errors"].items())
            lines += ["", f"Random controls, the energy change over the first {ea['time_s']:g} s "
                      f"({ea['reference_J']:.4g} J converged): errs by {rel}."]
    reel = report.get("reel_running")
    if reel:
        steps = ", ".join(f"{float(k):g} s: {v:.3g} m" for k, v in reel["errors_m"].items())
        tol = ", ".join(f"{k}: {v:.3g} m" for k, v in reel.get("tolerance_errors_m", {}).items())
        lines += ["", f"Reel running ({reel['description']}): {steps}; orders "
                  f"{', '.join(_fmt(o) for o in reel['orders'])}" + (f"; at {dt0:g} s with {tol}." if tol else ".")]
    late = report.get("late_retrieval")
    if late:
        peak = late["peak_deflection_m"]

        def diffs(key):
            return ", ".join(f"dt/{k}: {v:.3g} m ({100 * v / peak:.2g} %)" for k, v in late[key].items())
        lines += ["", f"Late retrieval (Table 1, the reference law, closed loop; peak |d| {peak:.3g} m): a start "
                  f"turned by +-1e-9 rad in phi moves |d| by more than {100 * late['horizon_fraction']:g} % of "
                  f"the peak from {late['horizon_rad']:.2f} rad on (at the finest step; by up to "
                  f"{late['spread_after_horizon_m']:.3g} m after it). Largest difference from the default step up to "
                  f"there: |d| {diffs('deflection_to_horizon_m')}; length "
                  f"{', '.join(f'dt/{k}: {v:.3g} m' for k, v in late['length_to_horizon_m'].items())}. Up to "
                  f"{late['cut_rad']:g} rad: |d| {diffs('deflection_m')}; length "
                  f"{', '.join(f'dt/{k}: {v:.3g} m' for k, v in late['length_m'].items())}."]
        fin = late.get("to_finest_to_horizon_m")
        if fin:
            lines[-1] += (" Against the finest step up to the horizon: " + "; ".join(
                f"{'the default step' if k == '1' else k} |d| {v['deflection']:.3g} m ({100 * v['deflection'] / peak:.2g} "
                f"%), length {v['length']:.3g} m" for k, v in fin.items()) + ".")
    lines += reel_markdown(report, _fmt)
    if report.get("metrics"):
        whose = ("The agents' benchmark metric (each in its own env kwargs) at smaller steps (`python "
                 "tools/accuracy.py --agents --metrics`" if agents else
                 "The reference's benchmark metric at smaller steps (`python tools/accuracy.py --metrics`")
        lines += ["", whose + ", which runs `tools/step_convergence.py`):", "",
                  "| task | metric | seeds | step [s] | successes | mean | same outcome as the default step "
                  "| median / max per-seed difference |", "|---|---|---|---|---|---|---|---|"]
        for name, m in report["metrics"].items():
            for s, r in m["steps"].items():
                lines.append(f"| {name} | {m['metric']} | {m['seeds']} | {s} | {r['successes']} | {r['mean']:.5g} "
                             f"| {r['same_outcome']} | {100 * r['median_rel_diff']:.2g} % / "
                             f"{100 * r['max_rel_diff']:.2g} % |")
    return "\n".join(lines)


def build_report(args) -> dict:
    dt0 = float(default_time_step(TetherParams(), NumericsParams()))
    ref_div = QUICK_REFERENCE_DIVISOR if args.quick else REFERENCE_DIVISOR
    duration = 10.0 if args.quick else RANDOM_DURATION
    max_steps = 3 if args.quick else None
    t0 = time.process_time()
    steps = [dt0 / k for k in DIVISORS]
    if args.agents is not None:
        return agents_report(args.agents or default_agents(args.tasks), dt0, ref_div, max_steps, steps, args, t0)
    tasks = args.tasks if args.tasks is not None else (["stationkeeping"] if args.quick else list(benchmark_tasks()))
    cases = [random_case(dt0, ref_div, duration, TUNING.first)]
    for name in tasks:
        cases.append(task_case(name, dt0, ref_div, args.seed, max_steps))
        print(f"  {name}: done ({time.process_time() - t0:.0f} s CPU)", file=sys.stderr)
    report = {"command": command_line(), "machine": machine(), "policy": "reference", "time_step_s": dt0,
              "reference_divisor": ref_div, "perturbation_rad": PERTURBATION, "divisors": list(DIVISORS),
              "cases": cases}
    if args.metrics:
        report["metrics"] = {name: metric_convergence(name, args.metric_seeds, args.metric_seed0, steps, args.workers)
                             for name in tasks}
    if not args.quick:
        report["reel_running"] = reel_running(tolerances=TOLERANCES)
        report["late_retrieval"] = late_retrieval()
        report["reel_law_retrieval"] = reel_law_retrieval()
        report["reel_order_limit"] = reel_order_limit()
    report["cpu_s"] = time.process_time() - t0
    return report


def default_agents(tasks=None) -> list[str]:
    """The shipped agents of :data:`AGENTS` (of ``tasks``, default every task's)."""
    return [os.path.join(TRAINED_DIR, AGENTS[name]) for name in (tasks or AGENTS)]


def agents_report(paths, dt0: float, ref_div: int, max_steps: int | None, steps, args, t0: float) -> dict:
    """The agents' recorded actions replayed at each step, and (``args.metrics``) their benchmark metrics."""
    cases, metrics = [], {}
    for path in paths:
        cases.append(agent_case(path, dt0, ref_div, args.seed, max_steps))
        print(f"  {cases[-1]['case']}: done ({time.process_time() - t0:.0f} s CPU)", file=sys.stderr)
        if args.metrics:
            metrics[cases[-1]["case"]] = metric_convergence(cases[-1]["task"], args.metric_seeds, args.metric_seed0,
                                                            steps, args.workers, agent=path)
    report = {"command": command_line(), "machine": machine(), "policy": "agents", "time_step_s": dt0,
              "reference_divisor": ref_div, "perturbation_rad": PERTURBATION, "divisors": list(DIVISORS),
              "cases": cases}
    if metrics:
        report["metrics"] = metrics
    report["cpu_s"] = time.process_time() - t0
    return report


def main(argv=None) -> dict:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true", help="seconds: 10 s of random controls, 3 control steps of "
                   f"stationkeeping, reference at dt/{QUICK_REFERENCE_DIVISOR}")
    p.add_argument("--tasks", nargs="*", default=None, help="benchmark tasks to replay (default: all)")
    p.add_argument("--seed", type=int, default=TUNING.first, help=f"the tasks' reset seed (a tuning seed, "
                   f"default {TUNING.first})")
    p.add_argument("--metrics", action="store_true", help="add the benchmark metrics at dt, dt/2, dt/4 (slow)")
    p.add_argument("--metric-seeds", type=int, default=50)
    p.add_argument("--metric-seed0", type=int, default=HELDOUT.first,
                   help=f"first seed of the metrics (default {HELDOUT.first}, the held-out seeds: measured only)")
    p.add_argument("--agents", nargs="*", default=None, metavar="RUN_DIR",
                   help="replay saved agents' actions instead of the reference's (no paths: the best shipped "
                        f"agent of each task in --tasks, training seed 0); the report goes to {AGENTS_JSON}")
    p.add_argument("--workers", type=int, default=None)
    p.add_argument("--json", default=None, help=f"where to write the report (default {DEFAULT_JSON}, with "
                                                f"--agents {AGENTS_JSON})")
    args = p.parse_args(argv)
    if args.json is None:
        args.json = DEFAULT_JSON if args.agents is None else AGENTS_JSON
    if args.tasks is not None:
        bad = [t for t in args.tasks if t not in benchmark_tasks()]
        if bad:
            p.error(f"--tasks must be among {', '.join(benchmark_tasks())}, got {', '.join(bad)}")
    if args.seed not in TUNING:
        p.error(f"--seed must be a tuning seed ({TUNING.first}..{TUNING.stop - 1}), got {args.seed}")
    report = build_report(args)
    print(markdown(report))
    if args.json:
        os.makedirs(os.path.dirname(os.path.abspath(args.json)), exist_ok=True)
        with open(args.json, "w") as f:
            json.dump(report, f, indent=1)
        print(f"wrote {args.json} ({report['cpu_s']:.0f} s CPU)", file=sys.stderr)
    return report


if __name__ == "__main__":
    main()
