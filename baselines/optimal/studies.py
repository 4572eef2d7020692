"""The studies against the reference law: the Case 2 stationkeeping bound of four initial states and
the Case 3 minimum-time retrieval, each with its trust checks (other warm starts, finer segments).

``python -m baselines.optimal [--retrieval] [--quick]`` runs them (:mod:`baselines.optimal.cli`).
"""
from __future__ import annotations

import time

import numpy as np

from tether_env.sim.params import DEFAULT_CONTROL_DT, InitialConditions, TetherParams
from tether_env.tasks import task as get_task

from .model import segment_times
from .problems import retrieval_bound, stationkeeping_bound
from .replay import reference_run


def case2_initial_states() -> dict[str, InitialConditions]:
    """Case 2's nominal initial state {0, 0, 10 deg, 0, 1, 0} and three perturbed ones."""
    d = InitialConditions.from_degrees
    return {"nominal": d(0.0, 0.0, 10.0, 0.0, 1.0, 0.0), "phi8": d(0.0, 0.0, 8.0, 0.0, 1.0, 0.0),
            "phi12": d(0.0, 0.0, 12.0, 0.0, 1.0, 0.0), "theta2": d(2.0, 0.0, 10.0, 0.0, 1.0, 0.0)}


def stationkeeping_study(initials: dict | None = None, tether: TetherParams | None = None, duration_rad: float = 20.0,
                         segment_s: float = 60.0, refine_s: float = 30.0, noise_seeds=(0, 1), noise_a: float = 0.3,
                         progress: bool = True) -> dict:
    """For each initial state: the reference law at 1 s against the bound, with the trust checks.

    Per state: the reference run (:func:`reference_run`); the bound on ``segment_s`` segments from
    the reference's averaged history, from zero current and from the history plus noise (one per
    seed); the bound on ``refine_s`` segments from the reference's history averaged on them and
    from the best ``segment_s`` optimum (each segment split). The reported ``bound`` is the best
    ``J_theta + J_phi`` on ``segment_s`` segments; ``start_spread`` is (worst - best) / best over
    the starts; ``refinement_change`` is (best on ``refine_s`` - bound) / bound. Every solution is
    replayed on :class:`tether_env.sim.rigid.RigidSimulator` (``replay_error``).
    """
    tether = tether or TetherParams()
    initials = initials or case2_initial_states()
    w = tether.orbit_rate
    horizon_s = round(duration_rad / w / DEFAULT_CONTROL_DT) * DEFAULT_CONTROL_DT
    out = {"duration_rad": duration_rad, "horizon_s": horizon_s, "segment_s": segment_s, "refine_s": refine_s,
           "noise_a": noise_a, "states": {}}
    for name, ic in initials.items():
        t0 = time.perf_counter()
        ref = reference_run("stationkeeping", ic, tether, horizon_s)
        ref_s = time.perf_counter() - t0
        runs = {}
        common = dict(duration_rad=duration_rad, reference=ref)
        runs["reference"] = stationkeeping_bound(ic, tether, segment_s=segment_s, warm_start="reference", **common)
        runs["zero"] = stationkeeping_bound(ic, tether, segment_s=segment_s, warm_start="zero", **common)
        for seed in noise_seeds:
            runs[f"noise{seed}"] = stationkeeping_bound(ic, tether, segment_s=segment_s, warm_start="reference+noise",
                                                        noise_a=noise_a, seed=seed, **common)
        coarse = {k: r.J_phi_theta for k, r in runs.items()}
        best_key = min(coarse, key=coarse.get)
        best = runs[best_key]
        fine_ref = stationkeeping_bound(ic, tether, segment_s=refine_s, warm_start="reference", **common)
        fine_times = segment_times(horizon_s, refine_s)
        mid = 0.5 * (fine_times[1:] + fine_times[:-1])
        split = best.controls[0, np.clip(np.searchsorted(best.times, mid) - 1, 0, best.controls.shape[1] - 1)]
        fine_best = stationkeeping_bound(ic, tether, segment_s=refine_s, warm_start=split, **common)
        runs["refined_reference"] = fine_ref
        runs["refined_from_best"] = fine_best
        bound = best.J_phi_theta
        fine = min(fine_ref.J_phi_theta, fine_best.J_phi_theta)
        rc = ref["costs"]
        entry = {
            "initial": [ic.theta, ic.theta_rate, ic.phi, ic.phi_rate, ic.length_ratio, ic.length_ratio_rate],
            "reference": {k: v for k, v in rc.items()}, "reference_run_s": ref_s,
            "reference_piecewise": best.warm_start_costs if best.warm_start == "reference" else
            runs["reference"].warm_start_costs,
            "bound": bound, "bound_J_theta": best.J_theta, "bound_J_phi": best.J_phi, "bound_J_I": best.J_I,
            "best_start": best_key, "ratio_bound_to_reference": bound / rc["J_phi_theta"],
            "start_spread": (max(coarse.values()) - bound) / bound,
            "refined_bound": fine, "refinement_change": (fine - bound) / bound,
            "max_replay_error": max(r.replay_error for r in runs.values()),
            "runs": {k: r.summary() for k, r in runs.items()},
        }
        out["states"][name] = entry
        if progress:
            print(f"{name}: reference J_phi_theta {rc['J_phi_theta']:.6g} J_I {rc['J_I']:.6g}; bound {bound:.6g} "
                  f"(ratio {entry['ratio_bound_to_reference']:.4f}, start spread {entry['start_spread']:.2e}, "
                  f"refinement {entry['refinement_change']:+.2e}, replay error {entry['max_replay_error']:.1e}, "
                  f"solve {best.solve_s:.1f} s)", flush=True)
    return out


def study_markdown(study: dict) -> str:
    """The study as a Markdown table."""
    seg, fine = f"{study['segment_s']:g} s", f"{study['refine_s']:g} s"
    rows = [f"| initial state | reference J_th+J_ph | reference J_I | reference, {seg} averaged | bound J_th+J_ph | "
            f"bound J_I | bound / reference | spread over starts | refined ({fine}) change | max replay error | "
            "solve [s] (per start) |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, e in study["states"].items():
        solves = ", ".join(f"{k} {v['solve_s']:.1f}" for k, v in e["runs"].items())
        rows.append(f"| {name} | {e['reference']['J_phi_theta']:.6f} | {e['reference']['J_I']:.4f} | "
                    f"{e['reference_piecewise']['J_phi_theta']:.6f} | {e['bound']:.6f} | {e['bound_J_I']:.4f} | "
                    f"{e['ratio_bound_to_reference']:.4f} | {e['start_spread']:.2e} | {e['refinement_change']:+.2e} | "
                    f"{e['max_replay_error']:.1e} | {solves} |")
    return "\n".join(rows)


def retrieval_study(tether: TetherParams | None = None, duration_rad: float = 20.0, segment_s: float = 60.0,
                    refine_s: float = 30.0, angle_limit_deg: float = 60.0, progress: bool = True) -> dict:
    """Minimum time to retrieve to 0.4 km (Case 3) against the reference law, with the same checks.

    The reference law's length after ``duration_rad`` and its time to the target (if reached);
    the minimum-time bound on ``segment_s`` segments from the reference's history and from zero
    current, and on ``refine_s`` segments; each replayed on the rigid simulator.
    """
    tether = tether or TetherParams()
    ic = get_task("retrieval").initial
    w = tether.orbit_rate
    horizon_s = round(duration_rad / w / DEFAULT_CONTROL_DT) * DEFAULT_CONTROL_DT
    ref = reference_run("retrieval", ic, tether, horizon_s)
    kw = dict(duration_rad=duration_rad, angle_limit_deg=angle_limit_deg, reference=ref, objective="time")
    runs = {"reference": retrieval_bound(ic, tether, segment_s=segment_s, warm_start="reference", **kw),
            "zero": retrieval_bound(ic, tether, segment_s=segment_s, warm_start="zero", **kw),
            "refined_reference": retrieval_bound(ic, tether, segment_s=refine_s, warm_start="reference", **kw)}
    t_coarse = [r.extra["time_to_target_s"] for k, r in runs.items() if not k.startswith("refined")]
    t_coarse = [t for t in t_coarse if t is not None]
    best = min(t_coarse) if t_coarse else None
    fine = runs["refined_reference"].extra["time_to_target_s"]
    out = {"duration_rad": duration_rad, "segment_s": segment_s, "refine_s": refine_s,
           "angle_limit_deg": angle_limit_deg, "reference": runs["reference"].reference,
           "bound_time_to_target_s": best,
           "start_spread": (max(t_coarse) - best) / best if best else None,
           "refinement_change": (fine - best) / best if (best and fine) else None,
           "runs": {k: r.summary() for k, r in runs.items()}}
    if progress:
        for k, r in runs.items():
            e = r.extra
            print(f"retrieval {k}: time to {e['target_length_ratio'] * tether.full_length:g} m "
                  f"{e['time_to_target_s']} s ({r.status}); replay final length {e.get('replay_final_length_m')} m, "
                  f"max |theta| {e.get('replay_max_theta_deg'):.2f} deg, max |phi| {e.get('replay_max_phi_deg'):.2f} deg, "
                  f"replay error {r.replay_error:.1e}, solve {r.solve_s:.1f} s", flush=True)
        print(f"reference: {out['reference']['final_length_m']:.0f} m after {duration_rad:g} rad, time to target "
              f"{out['reference']['time_to_target_s']}", flush=True)
    return out
