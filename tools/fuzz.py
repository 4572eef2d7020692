"""A long fuzzer of the environment: ``python tools/fuzz.py --steps 1000000 --seed 0 [--minutes M] [--json FILE]``.

It draws random configurations (both models, both integrators, every task, ``control_dt`` from 0.05
to 600 s, 2 to 120 elements, inclinations, dipoles, actuator subsets, domain randomization, and a few
kwargs at or just beyond the edges of their ranges), resets them with and without extreme reset
options, and steps them with in-range, bang-bang, huge, NaN and infinite actions and actions of the
wrong shape or dtype. It counts what the robustness requirement names and prints a summary table:

* configurations, steps, resets, episodes and how they ended;
* refused inputs by parameter, and refusals whose message does not name a parameter passed or
  does not state the allowed range;
* unexpected exceptions (anything but a named ``ValueError``/``TypeError`` refusal, or the
  ``RuntimeError`` of a step after the episode's end);
* rewards beyond ``EnvConfig.reward_bound``, steps over ``--slow-s`` (5 s), non-finite values in
  observations, rewards or info, observations outside the observation space; a bad action that
  changed the state.

Everything is seeded: the same ``--seed`` and ``--steps`` give the same run (``--minutes`` stops it
early by the wall clock). The suite's short version is ``tests/test_fuzz.py``, which uses the
kwarg edges of this module.
"""
from __future__ import annotations

import argparse
import collections
import json
import math
import os
import re
import sys
import time
import traceback
import warnings
from dataclasses import fields

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if ROOT not in sys.path:  # run from a source checkout
    sys.path.insert(0, ROOT)

from tether_env.env import TetherLibrationEnv  # noqa: E402
from tether_env.env.config import ACTUATORS, EnvConfig, step_work  # noqa: E402
from tether_env.env.libration import INITIAL_KEYS, initial_range  # noqa: E402
from tether_env.sim.params import RANDOMIZABLE, NumericsParams, TetherParams  # noqa: E402
from tether_env.tasks import benchmark_tasks  # noqa: E402
from tether_env.tasks.registry import InitialSpread  # noqa: E402

SLOW_STEP_S = 5.0
AT_ONCE = 10  # a configuration whose episodes end at their first step this many times in a row is left
WORK_PER_CONFIG = 2.0e8  # step-work units (tether_env.env.config.step_work) spent on one configuration at most
# how a message states the allowed values: an interval, the choices, or the rule a combination breaks
_RANGE = re.compile(r"[\[(]-?[\d.e+inf-]+, [+-]?[\d.e+inf-]+[\])]|must be one of|must be from|non-empty subset|"
                    r"must be None or|must keep|must be [<>]=|a step may take")


def edge_values(allowed) -> list:
    """Values at and just beyond the edges of an ``Allowed`` range (or its choices and a wrong one)."""
    if allowed.choices is not None:
        return list(allowed.choices) + ["no-such-choice"]
    out = []
    step = 1 if allowed.integer else None
    for bound, sign, is_open in ((allowed.low, -1.0, allowed.low_open), (allowed.high, 1.0, allowed.high_open)):
        if bound is None:
            continue
        delta = step or max(abs(bound) * 1e-6, 1e-9)
        inside = bound - sign * delta if (is_open or step) else bound
        out += [int(inside) if step else inside, bound, int(bound + sign * delta) if step else bound + sign * delta]
    if allowed.optional:
        out.append(None)
    return out


def kwarg_edges() -> dict:
    """``{kwarg: [values]}``: every ranged kwarg of the environment at its edges, and other spellings."""
    edges = {}
    for cls in (EnvConfig, TetherParams, NumericsParams, InitialSpread):
        for f in fields(cls):
            allowed = f.metadata.get("allowed")
            if allowed is not None and f.name != "task":
                edges[f.name] = edge_values(allowed)
    edges["task"] = list(benchmark_tasks()) + ["case2", "no-such-task"]
    edges["actuators"] = [("current",), ("tension",), ("offset",), ("current", "tension"), (), ("thrusters",)]
    edges["randomize"] = [{r.name: r.max_half_width} for r in RANDOMIZABLE] + [{"no_such_field": 0.1}]
    edges["control_dt"] += ["2.5", "abc", True, 1 + 1j]  # numbers spelt other ways, and non-numbers
    edges["subsatellite_mass"] += ["100", np.float32(50.0)]
    return edges


def finite_info(info: dict) -> bool:
    """Every non-string value of ``info`` is finite."""
    for v in info.values():
        if not isinstance(v, str) and not np.all(np.isfinite(np.asarray(v, dtype=float))):
            return False
    return True


def refusal_label(error: Exception, names) -> tuple[str, bool, bool]:
    """``(parameter, named, ranged)`` of a refusal: the parameter its message starts with (or the first
    passed one it names), whether it names a parameter passed, whether it states the allowed values."""
    msg = str(error)
    if msg.startswith("one step of control_dt"):
        label = "control_dt (work of a step)"
    elif "unexpected keyword argument" in msg:
        label = "unknown kwarg"
    else:
        m = re.match(r"([\w\[\]'.]+)(?: keys)? (?:must|got)", msg)
        label = m.group(1) if m else next((n for n in names if n in msg), "unnamed")
    named = any(n in msg for n in names)
    ranged = bool(_RANGE.search(msg)) or label == "unknown kwarg"
    return label, named, ranged


class Tally:
    """The counts of the run (see the module docstring)."""

    def __init__(self):
        self.c = collections.Counter()
        self.refused = collections.Counter()
        self.unranged = collections.Counter()
        self.ends = collections.Counter()
        self.unexpected: list[str] = []
        self.examples: dict[str, str] = {}
        self.slowest = 0.0

    def problem(self, kind: str, detail: str) -> None:
        self.c[kind] += 1
        self.examples.setdefault(kind, detail)

    def refusal(self, error, names, where: str, context) -> None:
        if not isinstance(error, (ValueError, TypeError)):
            self.unexpect(error, context)
            return
        label, named, ranged = refusal_label(error, names)
        self.c[f"refused {where}"] += 1
        self.refused[label] += 1
        if not named:
            self.problem("refusals naming no parameter passed", f"{context}: {error}")
        if not ranged:
            self.unranged[label] += 1
            self.examples.setdefault(f"without the allowed range: {label}", str(error))

    def unexpect(self, error, context) -> None:
        self.c["unexpected exceptions"] += 1
        if len(self.unexpected) < 10:
            tb = "".join(traceback.format_exception_only(type(error), error)).strip()
            self.unexpected.append(f"{context}: {tb[:400]}")


def draw_config(rng, edges: dict) -> dict:
    """A random configuration: the families of the module docstring plus up to four kwargs at their edges."""
    kw = {"model": "flexible" if rng.random() < 0.75 else "rigid",
          "task": str(rng.choice(list(benchmark_tasks()) + ["case2"])),
          "control_dt": float(math.exp(rng.uniform(math.log(0.05), math.log(600.0))))}
    if kw["model"] == "flexible":
        kw["integrator"] = "implicit" if rng.random() < 0.7 else "explicit"
        kw["n_elements"] = int(round(math.exp(rng.uniform(math.log(2), math.log(120)))))
    if rng.random() < 0.3:
        kw["inclination_deg"] = float(rng.uniform(0.0, 180.0))
    if rng.random() < 0.3:
        kw["dipole"] = "tilted"
    if rng.random() < 0.4:
        kw["actuators"] = tuple(a for a in ACTUATORS if rng.random() < 0.5) or ("current",)
    if rng.random() < 0.2:
        kw["mission_current"] = float(rng.uniform(-1.0, 1.0))
    if rng.random() < 0.15:
        kw["attachment_law"] = "wave_absorbing"
    if rng.random() < 0.15:
        kw["actuator_lag_s"] = float(rng.uniform(0.0, 60.0))
    if rng.random() < 0.2:
        kw["randomize"] = {r.name: float(rng.uniform(0.0, r.max_half_width)) for r in RANDOMIZABLE
                           if rng.random() < 0.5}
    names = sorted(edges)
    for name in rng.choice(names, size=int(rng.integers(0, 5)), replace=False):
        values = edges[name]
        kw[str(name)] = values[int(rng.integers(len(values)))]
    return kw


def draw_options(rng) -> dict:
    """Reset options with one to three initial values at or beyond their edges (in their own units)."""
    tether = TetherParams()
    initial = {}
    for key in rng.choice(INITIAL_KEYS, size=int(rng.integers(1, 4)), replace=False):
        low, high, low_open, _ = initial_range(str(key), tether)
        choices = [high, low if not low_open else high * 1e-6, high * (1 + 1e-6), low - abs(high) * 1e-3,
                   0.5 * (low + high), float("nan"), str(high)]
        initial[str(key)] = choices[int(rng.integers(len(choices)))]
    return {"initial": initial}


BAD_ACTIONS = ("nan", "inf", "shape", "complex", "string", "dict")


def bad_action(kind: str, n: int):
    return {"nan": np.full(n, np.nan), "inf": np.full(n, -np.inf), "shape": np.zeros(n + 1),
            "complex": np.zeros(n, dtype=complex), "string": "0.5", "dict": {"current": 0.5}}[kind]


def policy_action(kind: str, rng, n: int, k: int) -> np.ndarray:
    if kind == "uniform":
        return rng.uniform(-1.0, 1.0, n)
    if kind == "bang-bang":
        return rng.choice([-1.0, 1.0], size=n)
    if kind == "huge":
        return rng.uniform(-1e12, 1e12, n)
    if kind == "zero":
        return np.zeros(n)
    return np.sin(0.05 * k + np.arange(n))  # smooth


def check_step(env, cfg, out, t: Tally, context: str, seconds: float) -> bool:
    """Count the problems of one step's output; ``True`` if the episode goes on."""
    obs, r, term, trunc, info = out
    t.c["steps"] += 1
    t.slowest = max(t.slowest, seconds)
    if seconds > t.slow_s:
        t.problem("steps over the time limit", f"{context}: {seconds:.2f} s")
    if not np.all(np.isfinite(obs)):
        t.problem("non-finite observations", context)
    elif not env.observation_space.contains(obs):
        t.problem("observations outside the space", context)
    if not (isinstance(r, float) and math.isfinite(r)):
        t.problem("non-finite rewards", f"{context}: {r!r}")
    elif abs(r) > cfg.reward_bound:
        t.problem("rewards beyond the bound", f"{context}: {r:.4g} > {cfg.reward_bound:.4g}")
    if not finite_info(info):
        t.problem("non-finite info values", context)
    if term:
        reason = re.sub(r"-?\d[\d.e+-]*", "#", info.get("termination_reason", "?"))  # the kind, not the figures
        t.ends["terminated: " + reason.split(":")[0][:70]] += 1
    elif trunc:
        t.ends["truncated"] += 1
    return not (term or trunc)


def run_config(kw: dict, rng, t: Tally, budget_steps: int, deadline: float = math.inf) -> int:
    """Make, reset and step one configuration (until ``deadline``, a ``time.perf_counter`` value); the steps
    taken."""
    context = json.dumps(kw, default=repr)
    try:
        env = TetherLibrationEnv(**kw)
    except Exception as e:  # noqa: BLE001 - counted: a named refusal or an unexpected exception
        t.refusal(e, list(kw), "configurations", context)
        return 0
    t.c["configurations accepted"] += 1
    cfg = env.config
    steps = int(min(budget_steps, max(3, WORK_PER_CONFIG / max(step_work(cfg), 1.0))))
    n = env.action_space.shape[0]
    taken = 0
    at_once = 0  # episodes in a row that ended at their first step
    while taken < steps:
        if at_once >= AT_ONCE:  # a system that cannot be run (e.g. too soft a tether): the next one
            t.c["configurations whose episodes all end at once"] += 1
            break
        options = draw_options(rng) if rng.random() < 0.25 else None
        seed = int(rng.integers(2**31))
        try:
            if options is not None:
                t.c["resets with extreme options"] += 1
                try:
                    env.reset(seed=seed, options=options)
                except Exception as e:  # noqa: BLE001
                    t.refusal(e, [f"options['initial'][{k!r}]" for k in options["initial"]], "reset options",
                              f"{context} {options}")
                    env.reset(seed=seed)
            else:
                env.reset(seed=seed)
            t.c["resets"] += 1
            kind = str(rng.choice(["uniform", "bang-bang", "huge", "zero", "smooth"]))
            going = True
            k = 0
            while going and taken < steps:
                if time.perf_counter() > deadline:  # --minutes: within a configuration too
                    return taken
                if rng.random() < 0.02:
                    bad = str(rng.choice(BAD_ACTIONS))
                    before = env.node_positions().copy()
                    try:
                        env.step(bad_action(bad, n))
                        t.problem("bad actions accepted", f"{context}: {bad}")
                    except ValueError:
                        t.c["bad actions refused"] += 1
                    if not np.array_equal(before, env.node_positions()):
                        t.problem("bad actions that changed the state", f"{context}: {bad}")
                    continue
                a = policy_action(kind, rng, n, k)
                t0 = time.perf_counter()
                out = env.step(a)
                going = check_step(env, cfg, out, t, context, time.perf_counter() - t0)
                taken += 1
                k += 1
            at_once = at_once + 1 if (not going and k == 1) else 0
            if not going and rng.random() < 0.1:
                try:
                    env.step(np.zeros(n))
                    t.problem("steps accepted after the episode's end", context)
                except RuntimeError:
                    t.c["steps after the end refused"] += 1
        except Exception as e:  # noqa: BLE001 - anything raised by an accepted configuration
            t.unexpect(e, context)
            break
    return taken


PROBLEMS = ("unexpected exceptions", "refusals naming no parameter passed", "rewards beyond the bound",
            "steps over the time limit", "non-finite observations", "non-finite rewards", "non-finite info values",
            "observations outside the space", "bad actions accepted", "bad actions that changed the state",
            "steps accepted after the episode's end")


def report(t: Tally, args, wall: float) -> str:
    c = t.c
    rows = [("configurations drawn", c["configurations"]), ("configurations accepted", c["configurations accepted"]),
            ("configurations refused", c["refused configurations"]), ("steps", c["steps"]),
            ("resets", c["resets"]), ("resets with extreme options", c["resets with extreme options"]),
            ("reset options refused", c["refused reset options"]), ("bad actions refused", c["bad actions refused"]),
            ("steps after the end refused", c["steps after the end refused"]),
            (f"configurations left after {AT_ONCE} episodes in a row ended at their first step",
             c["configurations whose episodes all end at once"]),
            ("slowest step [s]", f"{t.slowest:.3f}")]
    rows += [(p, c[p]) for p in PROBLEMS]
    lines = [f"python tools/fuzz.py --steps {args.steps} --seed {args.seed}"
             + (f" --minutes {args.minutes:g}" if args.minutes else "") + f": {wall / 60:.1f} min wall", "",
             "| category | count |", "|---|---|"] + [f"| {a} | {b} |" for a, b in rows]
    lines += ["", "| refused parameter | refusals | without the allowed range |", "|---|---|---|"]
    lines += [f"| {k} | {v} | {t.unranged[k]} |" for k, v in t.refused.most_common()]
    lines += ["", "| episode end | episodes |", "|---|---|"] + [f"| {k} | {v} |" for k, v in t.ends.most_common()]
    if t.unexpected or t.examples or t.unranged:
        lines += ["", "First examples:"] + [f"* {e}" for e in t.unexpected]
        lines += [f"* {k}: {v[:400]}" for k, v in t.examples.items() if k in PROBLEMS or k.startswith("without")]
    return "\n".join(lines)


def main(argv=None) -> dict:
    p = argparse.ArgumentParser(prog="python tools/fuzz.py", description=__doc__.split("\n\n")[0])
    p.add_argument("--steps", type=int, default=10**6, help="environment steps to take (default 1e6)")
    p.add_argument("--seed", type=int, default=0, help="seed of the draws (default 0)")
    p.add_argument("--minutes", type=float, default=None, help="stop after this many minutes of wall time")
    p.add_argument("--slow-s", type=float, default=SLOW_STEP_S, help="a step slower than this is counted (5 s)")
    p.add_argument("--json", default=None, help="write the counts to this JSON file")
    args = p.parse_args(argv)
    if args.steps < 1:
        p.error(f"--steps must be at least 1, got {args.steps}")
    if args.minutes is not None and not args.minutes > 0:
        p.error(f"--minutes must be positive, got {args.minutes}")
    rng = np.random.default_rng(args.seed)
    edges = kwarg_edges()
    t = Tally()
    t.slow_s = args.slow_s
    t0 = time.perf_counter()
    deadline = t0 + 60.0 * args.minutes if args.minutes else math.inf
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # deprecation and checker warnings: not what is counted
        while t.c["steps"] < args.steps:
            if time.perf_counter() > deadline:
                break
            t.c["configurations"] += 1
            budget = min(int(rng.integers(100, 1000)), args.steps - t.c["steps"])
            run_config(draw_config(rng, edges), rng, t, budget, deadline)
    wall = time.perf_counter() - t0
    print(report(t, args, wall))
    out = {"counts": dict(t.c), "refused": dict(t.refused), "unranged": dict(t.unranged), "ends": dict(t.ends),
           "unexpected": t.unexpected, "examples": t.examples, "slowest_step_s": t.slowest, "wall_s": wall}
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)
    return out


if __name__ == "__main__":
    main()
