"""Reproduce the paper's numerical results with the reference controllers.

    python -m baselines.paper [case ...] [--out DIR] [--workers N] [--quick]

Cases: ``case1`` (Figs. 3-4), ``waves`` (Fig. 5), ``constant-current`` (Figs. 6-7), ``case2``
(Figs. 8-11), ``deployment`` (Figs. 12-15), ``retrieval`` (Figs. 12, 16-18); none given = all.
Independent runs go to a ``ProcessPoolExecutor`` (``--workers``, default: all cores), with a tqdm
progress bar. Outputs in ``DIR`` (default ``docs/reproduction``): PNG figures, ``summary.json``
(per run: ``J_theta``, ``J_phi``, ``J_I``, maximum midpoint deflections in and out of plane [m],
maximum offset [m], ``unstable_at`` [rad of orbit or null], final length [m], and diagnostics),
``claims.md`` (the claims of physics notes section 5, measured, with findings).

Conventions (stated in ``claims.md`` too):

* Costs are Eqs. 43-46 over nondimensional time: ``J_x = 1/2 int x^2 d(w t)`` (rad^2 rad; A^2 rad
  for ``J_I``), by the trapezoidal rule on 1 s samples.
* Control interval 1 s (zero-order hold) for every run, rigid and flexible; the flexible model's
  integrator step is 1/66 s (half the simulator default: the retrieval and the unstable Case 2
  run heat numerically at slack-snap events with the default, see ``claims.md``), with one
  convergence rerun at 1/132 s.
* ``unstable_at``: first time the midpoint's distance from the chord exceeds 500 m, about 3.5
  times the largest static bow the current limit can produce on the 20 km tether
  (``I_max l B0 l / (8 T0)`` = 140 m).
* ``--quick`` shortens every run (smoke test); its numbers are not the reproduction.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import time

import numpy as np

from tether_env.env import prebuild_cache
from tether_env.parallel import check_backend, run_cases
from tether_env.sim.flexible import FlexibleSimulator
from tether_env.sim.params import DEFAULT_CONTROL_DT as CONTROL_DT  # s, the laws' sampling interval
from tether_env.sim.params import InitialConditions, NumericsParams, TetherParams, default_time_step
from tether_env.sim.rigid import RigidSimulator
from tether_env.tasks import task

from ..mission_function import gains_for
from ..policy import ReferenceController
from . import report as rep

CASES = ("case1", "waves", "constant-current", "case2", "deployment", "retrieval")
# the flexible model's integrator and step: the default ones (implicit, 1 s); each flexible case with
# a "_halfstep" twin is re-run at half the step to show convergence
INTEGRATOR = NumericsParams().integrator
FLEX_DT = default_time_step(TetherParams(), NumericsParams())  # s
UNSTABLE_DEFLECTION = 500.0  # m
INCLINATIONS = tuple(float(i) for i in range(0, 91, 5)) + (51.2,)


# ------------------------------------------------------------------------------------------------
# run specifications
# ------------------------------------------------------------------------------------------------
def _trapz(y, x) -> float:
    y = np.asarray(y, dtype=float)
    x = np.asarray(x, dtype=float)
    if len(x) < 2:
        return 0.0
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))


def specs_for(case: str, quick: bool = False) -> list[dict]:
    q = 0.05 if quick else 1.0
    out = []
    if case == "case1":
        incs = (0.0, 51.2, 90.0) if quick else INCLINATIONS
        for dipole in ("nontilted", "tilted"):
            for inc in incs:
                out.append(dict(case=case, name=f"case1_{dipole}_i{inc:g}", model="rigid", task="case1",
                                gains="case1", dipole=dipole, inclination=inc, duration=20.0 * q, wave=False))
    elif case == "waves":
        for plane in ("in", "out"):
            for gain in ("c", 0.0):
                tag = "Kc" if gain == "c" else "K0"
                out.append(dict(case=case, name=f"waves_{plane}_{tag}", model="flexible", task="case2",
                                gains="case2", current=0.0, wave=gain != 0.0, wave_gain=gain, duration_s=1200.0 * q,
                                initial=dict(theta=0.0, phi=0.0), mode_wave=(plane, 50.0), snapshot_s=8.0))
    elif case == "constant-current":
        for wa in (False, True):
            out.append(dict(case=case, name=f"constant-current_{'wa' if wa else 'nowa'}", model="flexible",
                            task="case2", gains="case2", current=0.5, wave=wa, wave_gain=50.0,
                            duration_s=3 * 5336.0 * q, initial=dict(theta=0.0, phi=0.0), snapshot_s=200.0))
    elif case in ("case2", "deployment", "retrieval"):
        window = {"case2": (17.6, 23.6), "deployment": (14.1, 24.7), "retrieval": (10.0, 25.0)}[case]
        for wa in (False, True):
            out.append(dict(case=case, name=f"{case}_{'wa' if wa else 'nowa'}", model="flexible", task=case,
                            gains=case, wave=wa, duration=25.0 * q, snapshot_tau=0.12, window=window))
        if case in ("case2", "retrieval"):  # convergence check at half the integrator step
            wa = case == "retrieval"
            out.append(dict(case=case, name=f"{case}_{'wa' if wa else 'nowa'}_halfstep", model="flexible",
                            task=case, gains=case, wave=wa, duration=25.0 * q, time_step=FLEX_DT / 2))
        if case in ("deployment", "retrieval"):  # the rigid paths of Fig. 12
            out.append(dict(case=case, name=f"{case}_rigid", model="rigid", task=case, gains=case, wave=False,
                            duration=25.0 * q))
    else:
        raise ValueError(f"case must be one of {CASES}, got {case!r}")
    return out


# ------------------------------------------------------------------------------------------------
# one run (executed in a worker process)
# ------------------------------------------------------------------------------------------------
def _first_mode_nodes(sim, plane: str, amplitude: float):
    """Nodes with a first-mode half-sine ``amplitude sin(pi s / L)`` added in y (in) or z (out), at rest."""
    pos = sim.node_positions()
    vel = sim.node_velocities()
    s = sim.arc_lengths()
    shape = amplitude * np.sin(math.pi * s / s[-1])
    pos[:, 1 if plane == "in" else 2] += shape
    return pos, vel


def _shape(sim):
    """Along-chord coordinate and transverse (in, out) node offsets from the chord [m]."""
    p = sim.node_positions()
    d = p[-1] - p[0]
    chord = np.linalg.norm(d)
    th = math.atan2(d[1], d[0])
    ph = math.atan2(d[2], math.hypot(d[0], d[1]))
    e_r = d / chord
    e_th = np.array([-math.sin(th), math.cos(th), 0.0])
    e_ph = np.array([-math.sin(ph) * math.cos(th), -math.sin(ph) * math.sin(th), math.cos(ph)])
    r = p - p[0]
    return (r @ e_r).tolist(), (r @ e_th).tolist(), (r @ e_ph).tolist()


def run_spec(spec: dict) -> dict:
    """One run of the reference controller (``spec``: a :func:`specs_for` entry): ``{"spec", "summary"
    (costs, deflections, offsets, onset of instability, final length, ...), "record" (the 1 s
    samples), "snapshots" (tether shapes)}``."""
    t_wall = time.perf_counter()
    pre = task(spec["task"])
    tether = pre.tether.replace(inclination_deg=spec.get("inclination", pre.tether.inclination_deg),
                                dipole=spec.get("dipole", pre.tether.dipole),
                                axial_damping=spec.get("axial_damping", pre.tether.axial_damping))
    w = tether.orbit_rate
    initial = pre.initial
    if "initial" in spec:
        initial = InitialConditions(**{**initial.__dict__, **spec["initial"]})
    gains = gains_for(spec["gains"])
    rigid = spec["model"] == "rigid"
    if rigid:
        sim = RigidSimulator(tether, pre.numerics, initial)
    else:
        sim = FlexibleSimulator(tether, pre.numerics.replace(time_step=spec.get("time_step", FLEX_DT),
                                                                        rtol=spec.get("rtol", pre.numerics.rtol)), initial)
        if "mode_wave" in spec:
            sim.set_nodes(*_first_mode_nodes(sim, *spec["mode_wave"]))
    ctl = ReferenceController(tether, gains, current=spec.get("current", True), wave_absorbing=spec["wave"],
                              wave_gain=spec.get("wave_gain", "schedule"),
                              length_rate_source="reel" if rigid else "range")
    duration_s = spec.get("duration_s", spec.get("duration", 0.0) / w)
    n_steps = int(round(duration_s / CONTROL_DT))
    keys = ("time_s", "theta", "phi", "current", "tension", "length", "energy")
    rec = {k: [] for k in keys}
    for k in ("defl_in", "defl_out", "off_y", "off_z", "angle_in", "angle_out", "tip_x", "tip_y", "tip_z"):
        rec[k] = []
    snaps = []
    snap_every = None
    if "snapshot_s" in spec:
        snap_every = max(1, int(round(spec["snapshot_s"] / CONTROL_DT)))
    elif "snapshot_tau" in spec:
        snap_every = max(1, int(round(spec["snapshot_tau"] / w / CONTROL_DT)))
    window = spec.get("window", (-1.0, 1e9))

    def record(m):
        for key in keys:
            rec[key].append(float(getattr(m, key)))
        rec["defl_in"].append(float(m.deflection[0]))
        rec["defl_out"].append(float(m.deflection[1]))
        rec["off_y"].append(float(m.offset[0]))
        rec["off_z"].append(float(m.offset[1]))
        rec["angle_in"].append(float(m.attachment_angle[0]))
        rec["angle_out"].append(float(m.attachment_angle[1]))
        c = m.chord_length
        rec["tip_x"].append(c * math.cos(m.theta) * math.cos(m.phi))
        rec["tip_y"].append(c * math.sin(m.theta) * math.cos(m.phi))
        rec["tip_z"].append(c * math.sin(m.phi))

    m = sim.measure()
    record(m)
    applied = []
    status = "ok"
    for k in range(n_steps):
        if snap_every and not rigid and k % snap_every == 0 and window[0] <= m.time_s * w <= window[1]:
            snaps.append((m.time_s * w, *_shape(sim)))
        c = ctl(m)
        applied.append(c.current)
        st = sim.advance(CONTROL_DT, c.current, c.tension, c.attachment_velocity)
        if not st.ok:
            status = st.reason
            break
        m = sim.measure()
        record(m)
    # the current recorded at sample k is the one applied over (k-1, k]; the cost uses the applied one
    cur = np.array([applied[0] if applied else 0.0] + applied[: len(rec["time_s"]) - 1])
    rec["current"] = cur.tolist()
    tau = np.array(rec["time_s"]) * w
    th = np.array(rec["theta"])
    ph = np.array(rec["phi"])
    defl = np.hypot(rec["defl_in"], rec["defl_out"])
    over = np.nonzero(defl > UNSTABLE_DEFLECTION)[0]
    summary = {
        "J_theta": float(0.5 * _trapz(th**2, tau)),
        "J_phi": float(0.5 * _trapz(ph**2, tau)),
        "J_I": float(0.5 * _trapz(cur**2, tau)),
        "max_deflection_in_m": float(np.max(np.abs(rec["defl_in"]))),
        "max_deflection_out_m": float(np.max(np.abs(rec["defl_out"]))),
        "max_offset_m": float(np.max(np.abs(np.concatenate([rec["off_y"], rec["off_z"]])))),
        "unstable_at": float(tau[over[0]]) if len(over) else None,
        "final_length_m": float(rec["length"][-1]),
        "duration_rad": float(tau[-1]),
        "status": status,
        "wall_s": time.perf_counter() - t_wall,
    }
    if not rigid:
        summary["energy_residual_J"] = float(sim.energy_budget()["residual"])
        summary["time_step_s"] = float(sim.dt)
    summary["J_phi_theta"] = summary["J_theta"] + summary["J_phi"]
    return {"spec": spec, "summary": summary, "record": rec, "snapshots": snaps}


# ------------------------------------------------------------------------------------------------
# the command
# ------------------------------------------------------------------------------------------------
def run_all(cases, out_dir: str, workers: int | None = None, quick: bool = False, progress: bool = True,
            backend: str = "local", address: str | None = None) -> dict:
    """Run the cases' specs on ``backend`` (``tether_env.parallel.run_cases``), write figures and summaries."""
    check_backend(backend, address)
    specs = [s for c in cases for s in specs_for(c, quick)]
    t0 = time.perf_counter()
    # longest first, so that the cores finish together
    order = sorted(specs, key=lambda s: 0 if s["model"] == "rigid" else -s.get("duration", s.get("duration_s", 0) / 850))
    runs = run_cases(run_spec, order, prepare=prebuild_cache, backend=backend, workers=workers, address=address, progress=progress,
                     desc="reproduction runs")
    results = {r["spec"]["name"]: r for r in runs}
    wall = time.perf_counter() - t0
    os.makedirs(out_dir, exist_ok=True)
    workers = workers or os.cpu_count() or 1
    rep.write_figures(results, out_dir)
    summary = {name: {**r["summary"], "case": r["spec"]["case"]} for name, r in sorted(results.items())}
    meta = {"wall_time_s": wall, "workers": workers, "backend": backend, "quick": quick, "cases": list(cases),
            "control_dt_s": CONTROL_DT, "flexible_time_step_s": FLEX_DT, "flexible_integrator": INTEGRATOR,
            "unstable_deflection_m": UNSTABLE_DEFLECTION, "cost_time": "w t (rad)"}
    with open(os.path.join(out_dir, "summary.json"), "w") as fh:
        json.dump({"meta": meta, "runs": summary}, fh, indent=1)
    with open(os.path.join(out_dir, "claims.md"), "w") as fh:
        fh.write(rep.claims_markdown(results, meta))
    return {"meta": meta, "runs": summary}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m baselines.paper", description=__doc__.split("\n\n")[0])
    ap.add_argument("cases", nargs="*", default=[], metavar="case",
                    help=f"any of {', '.join(CASES)} (default: all)")
    ap.add_argument("--out", default=os.path.join("docs", "reproduction"), help="output directory")
    ap.add_argument("--workers", type=int, default=None, help="worker processes (default: all cores)")
    ap.add_argument("--quick", action="store_true", help="short runs (smoke test)")
    ap.add_argument("--backend", default="local", choices=("local", "ray"),
                    help="local processes, or Ray tasks (pip install -e '.[ray]')")
    ap.add_argument("--address", default=None,
                    help="Ray cluster to use (e.g. ray://head:10001 or auto); default: a local Ray instance")
    args = ap.parse_args(argv)
    if args.address is not None and args.backend != "ray":
        ap.error("--address needs --backend ray")
    bad = [c for c in args.cases if c not in CASES]
    if bad:
        ap.error(f"unknown case(s) {bad}; choose from {', '.join(CASES)}")
    cases = tuple(args.cases) or CASES
    try:
        res = run_all(cases, args.out, args.workers, args.quick, backend=args.backend, address=args.address)
    except (ConnectionError, ImportError) as e:
        ap.error(str(e))
    print(f"{len(res['runs'])} runs in {res['meta']['wall_time_s']:.1f} s -> {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
