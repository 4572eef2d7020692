"""Optuna study of the swing retrieval law's gains, and whether the best gains carry over to fresh seeds.

    python tools/tune_swing_retrieval.py [--trials 120] [--episodes 100] [--seed0 SEED]
                                         [--validate-seed0 SEED] [--validate-top 5] [--width 1.35]
                                         [--out docs/tuning/swing_retrieval]

Each trial scores :class:`baselines.swing_retrieval.SwingRetrievalPolicy` with one set of gains
on the retrieval task's benchmark environment (the flexible tether) over the tuning seeds
``seed0 + k`` (``k < episodes``; default the first of ``tether_env.tasks.seeds.TUNING``). Every gain of :class:`~baselines.swing_retrieval.SwingRetrievalGains`
except ``rate_scale`` (a residual agent's handle) is the default times a factor drawn
log-uniformly in ``[1/width, width]`` (clipped to the gain's allowed range); the first trial is
the defaults. The sampler is Optuna's multivariate TPE (seeded by ``--sampler-seed``). A trial's
objective is its number of successes (the task's criterion), ties broken by the smaller mean
time to the target.

Afterwards the ``--validate-top`` best trials and the defaults are scored on other tuning seeds
(``validate-seed0 + k``, as many; default the first of ``seeds.VALIDATION``): a gain set that is
really better keeps its lead there, one that was lucky on the tuning seeds falls back. The
benchmark's held-out seeds (``seeds.HELDOUT``) are refused.

Outputs in ``--out``: ``trials.csv`` (every trial: successes, mean time to target, gains),
``study.json`` (the settings, the defaults' score, the validated trials), ``study.png`` (successes
per trial with the best so far, and the validated trials on both seed sets). Prints a summary.
"""
from __future__ import annotations

import argparse
import csv
import dataclasses
import json
import os
import time

import numpy as np
from tqdm.auto import tqdm

from agents.evaluate import policy_factory
from baselines.swing_retrieval import SwingRetrievalGains
from tether_env.benchmark import EpisodeJob, run_jobs
from tether_env.benchmark.rows import summarize
from tether_env.provenance import command_line, machine, stamp_figure
from tether_env.tasks import task
from tether_env.tasks.seeds import HELDOUT, TUNING, VALIDATION

TUNED = tuple(f.name for f in dataclasses.fields(SwingRetrievalGains) if f.name != "rate_scale")  # the searched gains


def gains_from_factors(factors: dict) -> dict:
    """The gains ``default * factor`` (clipped to each gain's allowed range) for ``{gain: factor}``."""
    out = {}
    for f in dataclasses.fields(SwingRetrievalGains):
        if f.name not in factors:
            continue
        allowed = f.metadata["allowed"]
        value = f.default * float(factors[f.name])
        if allowed.high is not None:
            value = min(value, allowed.high)
        if allowed.low is not None:
            value = max(value, allowed.low)
        out[f.name] = value
    return out


def score(gains: dict, seeds, workers: int | None = None) -> dict:
    """``{"successes", "episodes", "time_to_target_rad", "failures": {reason: count}}`` of the law with
    ``gains`` on the retrieval benchmark env over ``seeds`` (the benchmark's own episodes and summary,
    :func:`tether_env.benchmark.rows.summarize`)."""

    spec = task("retrieval")
    factory = policy_factory("baseline", ("swing_retrieval", dict(gains)))
    jobs = [EpisodeJob("swing_retrieval", factory, spec.env_kwargs(), int(s)) for s in seeds]
    s = summarize(run_jobs(jobs, workers=workers, progress=False), spec.primary_metric)
    return {"successes": s["success"], "episodes": s["episodes"], "time_to_target_rad": s["time_to_target_rad"],
            "failures": s.get("why_not_success", {})}


def check_seeds(seed0: int, episodes: int, what: str) -> None:
    """Exit with a message unless ``seed0 .. seed0 + episodes - 1`` are tuning seeds (below the held-out ones)."""
    if episodes < 1:
        raise SystemExit(f"--episodes must be >= 1, got {episodes}")
    if seed0 < 0 or seed0 + episodes > HELDOUT.first:
        raise SystemExit(f"{what} {seed0}..{seed0 + episodes - 1} must lie in 0..{HELDOUT.first - 1}: the seeds from "
                         f"{HELDOUT.first} on are the benchmark's held-out seeds, never used for tuning")


def plot(trials: list[dict], validated: list[dict], path: str, command: str) -> None:
    """``study.png``: the trials' successes in order, and the validated trials on both seed sets."""
    import matplotlib  # optional at import: only the figure needs it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # after the backend is chosen


    n = trials[0]["episodes"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4))
    ok = [t["successes"] for t in trials]
    a.plot(range(len(ok)), ok, ".", color="0.5", label="trial")
    a.plot(range(len(ok)), np.maximum.accumulate(ok), "-", color="C0", label="best so far")
    a.axhline(trials[0]["successes"], color="C1", ls="--", label="defaults (trial 0)")
    a.set_xlabel("trial")
    a.set_ylabel(f"successes of {n} (tuning seeds)")
    a.legend(loc="lower right")
    labels: dict[int, list[str]] = {}
    for v in validated:
        b.plot([0, 1], [v["successes"], v["validation"]["successes"]], "o-",
               color="C1" if v["trial"] == 0 else "C0")
        labels.setdefault(v["validation"]["successes"], []).append(f"#{v['trial']}")
    for y, names in labels.items():  # trials that tie on the validation seeds share one label
        b.annotate(", ".join(names), (1.03, y), fontsize=8, va="center")
    b.set_xticks([0, 1], ["tuning seeds", "validation seeds"])
    b.set_xlim(-0.3, 1.5)
    b.set_ylabel(f"successes of {n}")
    b.set_title("validated trials (orange: defaults)", fontsize=9)
    stamp_figure(fig, command)
    fig.savefig(path, dpi=110)
    plt.close(fig)


def replot(out: str) -> dict:
    """Redraw ``out/study.png`` from the study's files (stamped with the command that ran the study)."""
    try:
        with open(os.path.join(out, "study.json")) as fh:
            summary = json.load(fh)
        with open(os.path.join(out, "trials.csv"), newline="") as fh:
            trials = [{"successes": int(r["successes"]), "episodes": int(r["episodes"])} for r in csv.DictReader(fh)]
    except FileNotFoundError as e:
        raise SystemExit(f"--replot needs the study's study.json and trials.csv in --out {out!r}: {e}") from None
    validated = [{"trial": v["trial"], "successes": v["tuning"]["successes"], "validation": v["validation"]}
                 for v in summary["validated"]]
    plot(trials, validated, os.path.join(out, "study.png"), summary["command"])
    return summary


def main(argv=None) -> dict:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--trials", type=int, default=120, help="trials of the study (the first: the defaults)")
    p.add_argument("--episodes", type=int, default=100, help="tuning episodes per trial (and validation episodes)")
    p.add_argument("--seed0", type=int, default=TUNING.first, help=f"first tuning seed (default {TUNING.first})")
    p.add_argument("--validate-seed0", type=int, default=VALIDATION.first,
                   help=f"first validation seed (default {VALIDATION.first})")
    p.add_argument("--validate-top", type=int, default=5, help="best trials scored again on the validation seeds")
    p.add_argument("--width", type=float, default=1.35, help="each gain is its default times [1/width, width]")
    p.add_argument("--sampler-seed", type=int, default=0, help="seed of the TPE sampler")
    p.add_argument("--workers", type=int, default=None, help="processes (default: every core)")
    p.add_argument("--out", default="docs/tuning/swing_retrieval", help="output directory")
    p.add_argument("--no-progress-bar", action="store_true")
    p.add_argument("--replot", action="store_true",
                   help="only redraw --out/study.png from its trials.csv and study.json (nothing is run)")
    args = p.parse_args(argv)
    if args.replot:
        return replot(args.out)
    if args.trials < 1:
        raise SystemExit(f"--trials must be >= 1, got {args.trials}")
    if not args.width > 1.0:
        raise SystemExit(f"--width must be > 1, got {args.width}")
    check_seeds(args.seed0, args.episodes, "the tuning seeds")
    check_seeds(args.validate_seed0, args.episodes, "the validation seeds")
    if max(args.seed0, args.validate_seed0) < min(args.seed0, args.validate_seed0) + args.episodes:
        raise SystemExit("the tuning and validation seeds overlap: the validation must be on other seeds")
    import optuna  # optional: the 'ray' extra


    optuna.logging.set_verbosity(optuna.logging.WARNING)
    t0 = time.perf_counter()
    tuning = range(args.seed0, args.seed0 + args.episodes)
    validation = range(args.validate_seed0, args.validate_seed0 + args.episodes)
    sampler = optuna.samplers.TPESampler(seed=args.sampler_seed, multivariate=True)
    study = optuna.create_study(direction="maximize", sampler=sampler)
    study.enqueue_trial({k: 1.0 for k in TUNED})
    trials: list[dict] = []
    bar = tqdm(total=args.trials, desc="trials", disable=args.no_progress_bar)

    def objective(trial):
        factors = {k: trial.suggest_float(k, 1.0 / args.width, args.width, log=True) for k in TUNED}
        gains = gains_from_factors(factors)
        res = score(gains, tuning, args.workers)
        trials.append({"trial": trial.number, **res, "gains": gains})
        best = max(t["successes"] for t in trials)
        bar.set_postfix_str(f"best {best}/{args.episodes}")
        bar.update(1)
        return res["successes"] - res["time_to_target_rad"] / 1000.0

    study.optimize(objective, n_trials=args.trials)
    bar.close()
    ranked = sorted(trials, key=lambda t: (-t["successes"], t["time_to_target_rad"]))
    chosen = ranked[:args.validate_top]
    if not any(t["trial"] == 0 for t in chosen):
        chosen.append(trials[0])
    validated = [{**t, "validation": score(t["gains"], validation, args.workers)}
                 for t in tqdm(chosen, desc="validation", disable=args.no_progress_bar)]
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "trials.csv"), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["trial", "successes", "episodes", "time_to_target_rad", *TUNED])
        for t in trials:
            w.writerow([t["trial"], t["successes"], t["episodes"], f"{t['time_to_target_rad']:.4f}",
                        *(f"{t['gains'][k]:.6g}" for k in TUNED)])
    command = command_line(None if argv is None else ["tools/tune_swing_retrieval.py", *argv])
    summary = {"command": command, "machine": machine(), "wall_s": time.perf_counter() - t0, "trials": args.trials,
               "width": args.width, "tuning_seeds": [tuning.start, tuning.stop - 1],
               "validation_seeds": [validation.start, validation.stop - 1],
               "defaults": {"tuning": {k: trials[0][k] for k in ("successes", "time_to_target_rad", "failures")}},
               "validated": [{"trial": v["trial"], "gains": v["gains"],
                              "tuning": {k: v[k] for k in ("successes", "time_to_target_rad", "failures")},
                              "validation": v["validation"]} for v in validated]}
    summary["defaults"]["validation"] = next(v["validation"] for v in validated if v["trial"] == 0)
    with open(os.path.join(args.out, "study.json"), "w") as fh:
        json.dump(summary, fh, indent=1)
    plot(trials, validated, os.path.join(args.out, "study.png"), command)
    n = args.episodes
    print(f"{args.trials} trials on the tuning seeds {tuning.start}..{tuning.stop - 1}, "
          f"{summary['wall_s'] / 60:.1f} min; successes of {n}:")
    print(f"{'trial':>6} {'tuning':>7} {'validation':>11}  time to target (tuning / validation) [rad]")
    for v in validated:
        print(f"{v['trial']:>6} {v['successes']:>7} {v['validation']['successes']:>11}  "
              f"{v['time_to_target_rad']:.2f} / {v['validation']['time_to_target_rad']:.2f}"
              + ("   (defaults)" if v["trial"] == 0 else ""))
    print(f"written: {args.out}/trials.csv, study.json, study.png")
    return summary


if __name__ == "__main__":
    main()
