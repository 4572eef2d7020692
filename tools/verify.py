"""Verification table: the simulators against independent physics (``python tools/verify.py``).

Each row runs the simulator, measures one quantity and compares it with an analytic value,
a conservation law, the other model or a convergence rate. The flexible model runs with its default
(implicit) integrator unless a row names the explicit one. The README's table is this
command's Markdown output (``--markdown``). The same facts are asserted by the test-suite.

The energy rows are the implicit scheme's conservation check: its discrete gradient closes the
budget to the Newton tolerance at any step, so they show the scheme is implemented consistently,
not that its trajectories are accurate. The error against converged solutions is measured by
``python tools/accuracy.py`` (docs/physics/accuracy.md).
"""
from __future__ import annotations

import argparse
import math
import time

import numpy as np

from baselines.paper.reproduce import FLEX_DT, run_spec
from tether_env.core.state import AUX_W_ATTACH, AUX_W_DAMPING, AUX_W_EVENTS, AUX_W_LORENTZ, AUX_W_REEL
from tether_env.env import TetherLibrationEnv
from tether_env.sim import analysis
from tether_env.sim.flexible import FlexibleSimulator
from tether_env.sim.params import InitialConditions, NumericsParams, TetherParams
from tether_env.sim.rigid import RigidSimulator


def random_action_budget(actuators, duration_rad: float = 20.0, seed: int = 0, integrator: str = "implicit") -> dict:
    """Energy budget of an episode of uniform random actions every 1 s (default kwargs otherwise).

    ``relative`` is ``|J(t) - J(0) - sum of works| / gross work``, the gross work being the sum over
    the steps of the absolute increments of every work (Lorentz, attachment, reel, element events,
    damping). The episode runs ``duration_rad`` of orbit or until it ends (``end`` says how).
    """
    slots = [AUX_W_LORENTZ, AUX_W_ATTACH, AUX_W_REEL, AUX_W_EVENTS, AUX_W_DAMPING]
    env = TetherLibrationEnv(actuators=actuators, duration=duration_rad, integrator=integrator)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    sim = env.sim
    gross = 0.0
    last = sim.state.aux[slots].copy()
    end = "the full duration"
    while True:
        _, _, term, trunc, info = env.step(rng.uniform(-1.0, 1.0, env.action_space.shape).astype(np.float32))
        now = sim.state.aux[slots].copy()
        gross += float(np.abs(now - last).sum())
        last = now
        if term or trunc:
            if term:
                end = "ended: " + info["termination_reason"].split(":")[0]
            break
    b = sim.energy_budget()
    return {"relative": abs(b["residual"]) / gross, "residual": b["residual"], "gross": gross,
            "time_s": sim.time_s, "end": end}


def smooth_control_budget(duration_rad: float = 20.0) -> dict:
    """Energy budget under smooth controls: ``I = 0.5 sin(w t)`` A, attachment ``0.1 cos(t/300 s)`` m/s."""
    sim = FlexibleSimulator(initial=InitialConditions.from_degrees(theta_deg=3.0, phi_deg=5.0))
    w = sim.tether.orbit_rate
    gross = 0.0
    last = sim.state.aux[[AUX_W_LORENTZ, AUX_W_ATTACH]].copy()
    for k in range(int(duration_rad / w)):
        t = float(k)
        sim.advance(1.0, current=0.5 * math.sin(w * t), attachment_velocity=(0.1 * math.cos(t / 300.0),
                                                                             0.1 * math.sin(t / 300.0)))
        now = sim.state.aux[[AUX_W_LORENTZ, AUX_W_ATTACH]].copy()
        gross += float(np.abs(now - last).sum())
        last = now
    return {"relative": abs(sim.energy_budget()["residual"]) / gross}


def retrieval_run(time_step: float, duration_rad: float = 25.0, phi: float | None = None, law_current: bool = True,
                  wave: bool = True, axial_damping: float = 0.0, rtol: float | None = None
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The Table 1 retrieval under the reference law, closed loop (:func:`baselines.paper.reproduce.run_spec`),
    sampled every control interval: ``(w t, |deflection| [m], deployed length [m])``. ``phi`` [rad]: the
    start's out-of-plane angle (default the task's); ``law_current`` and ``wave`` switch the law's current and
    its wave-absorbing attachment (off: no current, the attachment fixed; the tension law alone);
    ``axial_damping``: the Kelvin-Voigt ``eta`` [N s] (0 in the paper); ``rtol``: the step-size control's
    tolerance (``time_step`` the largest step; ``None``: fixed steps)."""
    spec = dict(case="verify", name="retrieval", model="flexible", task="retrieval", gains="retrieval", wave=wave,
                current=law_current, duration=duration_rad, time_step=time_step, axial_damping=axial_damping,
                rtol=rtol)
    if phi is not None:
        spec["initial"] = dict(phi=phi)
    rec = run_spec(spec)["record"]
    tau = np.asarray(rec["time_s"]) * TetherParams().orbit_rate
    return tau, np.hypot(rec["defl_in"], rec["defl_out"]), np.asarray(rec["length"])


def _retrieval(dt: float, dphi_deg: float = 0.0):
    """The retrieval over 25 rad at step ``dt``, the start's phi turned by ``dphi_deg`` from 15 deg."""
    return retrieval_run(dt, phi=math.radians(15.0 + dphi_deg) if dphi_deg else None)


PERTURBED_STARTS_DEG = (1e-6, -1e-6, 3e-6, -3e-6, 1e-5, -1e-5)  # deg of phi: the retrieval's sensitivity


def retrieval_convergence(cut_rad: float = 17.5) -> dict:
    """The retrieval at the default step, at half of it, and at the default step from starts turned by
    :data:`PERTURBED_STARTS_DEG`; largest midpoint deflection and length, up to ``cut_rad`` and over the
    whole 25 rad.

    Returns the relative step differences of the maxima up to ``cut_rad``, and over 25 rad the step
    differences next to the spread (largest minus smallest) over the default and the perturbed starts:
    from about 15 rad on the tether's motion amplifies a tiny change of the start (``tools/accuracy.py``
    measures where), and by 25 rad changes of 1e-6 to 1e-5 deg move it by hundreds of metres, so the
    step can only be asked not to matter more than that. One pair of starts is a sample of one: the
    spread is taken over several.
    """
    runs = {"default": _retrieval(FLEX_DT), "half": _retrieval(FLEX_DT / 2)}
    for dphi in PERTURBED_STARTS_DEG:
        runs[dphi] = _retrieval(FLEX_DT, dphi)

    def at(name, cut):
        tau, d, length = runs[name]
        m = tau <= cut
        return float(d[m].max()), float(length[m][-1])

    (d0, l0), (d1, l1) = at("default", cut_rad), at("half", cut_rad)
    full = {k: at(k, 1e9) for k in runs}
    starts = [full[k] for k in runs if k != "half"]
    spread_d = max(d for d, _ in starts) - min(d for d, _ in starts)
    spread_l = max(x for _, x in starts) - min(x for _, x in starts)
    return {"cut_rad": cut_rad, "deflection": abs(d0 / d1 - 1.0), "length": abs(l0 / l1 - 1.0),
            "full_step_deflection_m": abs(full["default"][0] - full["half"][0]), "full_spread_deflection_m": spread_d,
            "full_step_length_m": abs(full["default"][1] - full["half"][1]), "full_spread_length_m": spread_l,
            "starts": len(starts)}


CONSERVATION = " [conservation check: holds by construction, not accuracy]"


def _row(check, expected, measured, tol, ok) -> dict:
    return {"check": check, "expected": expected, "measured": measured, "tolerance": tol, "ok": bool(ok)}


def libration_rows(tp: TetherParams) -> list[dict]:
    """Libration periods of both models, the Jacobi integral and the rigid invariant."""
    w, orbit = tp.orbit_rate, tp.orbit_period
    out = []
    w_in, w_out = analysis.libration_frequencies(tp)
    for name, model in (("rigid", RigidSimulator), ("flexible", FlexibleSimulator)):
        tol = 0.01 if name == "rigid" else 0.03
        h = model(initial=InitialConditions.from_degrees(theta_deg=1.0, phi_deg=1.0)).run(2.5 * orbit, control_dt=5.0)
        p_in = analysis.crossing_period(h["time_s"], h["theta"])
        p_out = analysis.crossing_period(h["time_s"], h["phi"])
        out.append(_row(f"{name}: in-plane libration period [s]", 2 * math.pi / w_in, p_in, f"{tol:.0%}",
                        abs(p_in * w_in / (2 * math.pi) - 1) < tol))
        out.append(_row(f"{name}: out-of-plane libration period [s]", 2 * math.pi / w_out, p_out, f"{tol:.0%}",
                        abs(p_out * w_out / (2 * math.pi) - 1) < tol))
        if name == "flexible":
            e = h["energy"]
            out.append(_row("flexible: Jacobi integral drift over 2.5 orbits (relative)" + CONSERVATION,
                            0.0,
                            float(np.ptp(e) / abs(e[0])), "1e-5", np.ptp(e) / abs(e[0]) < 1e-5))

    rigid = RigidSimulator(initial=InitialConditions.from_degrees(theta_deg=10.0, phi_deg=10.0))
    values = []
    for _ in range(200):
        rigid.advance(20.0 / w / 200)
        th, thr, ph, phr = rigid.state[:4]
        values.append(phr**2 + 4 * math.sin(ph) ** 2 + (thr**2 + 3 * math.sin(th) ** 2) * math.cos(ph) ** 2)
    values = np.array(values)
    out.append(_row("rigid: invariant E drift over 20 rad (relative)", 0.0, float(np.ptp(values) / values[0]), "1e-8",
                    np.ptp(values) / values[0] < 1e-8))
    return out


def mode_rows(tp: TetherParams) -> list[dict]:
    """The energy budget under current and attachment motion, the static tension and the elastic modes."""
    out = []
    sim = FlexibleSimulator(initial=InitialConditions.from_degrees(theta_deg=5.0, phi_deg=5.0))
    rng = np.random.default_rng(7)
    for _ in range(500):
        sim.advance(2.0, current=rng.uniform(-1.75, 1.75), attachment_velocity=rng.uniform(-1.0, 1.0, 2))
    b = sim.energy_budget()
    rel = abs(b["residual"]) / (abs(b["lorentz"]) + abs(b["attachment"]))
    out.append(_row("flexible: energy budget residual, current + attachment motion (relative to the work)" + CONSERVATION,
                    0.0, rel,
                    "1e-3", rel < 1e-3))

    sim = FlexibleSimulator(initial=InitialConditions())
    sim.scale_stretch(0.5)  # half the static stretch: it rings about equilibrium without going slack
    h = sim.run(4000.0, control_dt=1.0)
    t_eq = analysis.equilibrium_tension(tp)
    t_mean = float(h["tension"][200:].mean())
    out.append(_row("flexible: mean deployer tension, started at half the static stretch [N]", t_eq, t_mean, "2%",
                    abs(t_mean / t_eq - 1) < 0.02))
    axial = analysis.longitudinal_frequency(tp)
    peak = analysis.spectral_peak(h["tension"][200:], 1.0, low=0.02)
    out.append(_row("flexible: longitudinal mode [rad/s]", axial, peak, "5%", abs(peak / axial - 1) < 0.05))

    sim = FlexibleSimulator(initial=InitialConditions())
    sim.add_transverse_shape(50.0, 2)
    h = sim.run(6000.0, control_dt=2.0)
    expected = analysis.transverse_mode_frequency(tp)
    peak = analysis.spectral_peak(h["deflection"][:, 1], 2.0, low=0.01)
    out.append(_row("flexible: first transverse mode [rad/s]", expected, peak, "5%", abs(peak / expected - 1) < 0.05))
    return out


def convergence_rows(tp: TetherParams) -> list[dict]:
    """Convergence ratios in the step and the element count, and the stiff-tether limit against the rigid rod."""
    out = []
    ic = InitialConditions.from_degrees(theta_deg=5.0, phi_deg=5.0)
    for integrator, base, n_dt in (("implicit", 1.0, 0.25), ("explicit", 1 / 33, 1 / 88)):
        runs = [analysis.libration_history(FlexibleSimulator(
            numerics=NumericsParams(time_step=base / 2**k, integrator=integrator), initial=ic)) for k in range(3)]
        ratio = np.abs(runs[0] - runs[1]).max() / np.abs(runs[1] - runs[2]).max()
        out.append(_row(f"flexible ({integrator}): convergence ratio of successive differences when halving dt from {base:.3g} s (2nd order: 4, order log2 ratio)",
                        4.0, float(ratio), "15%", abs(ratio / 4 - 1) < 0.15))
        runs = [analysis.libration_history(FlexibleSimulator(
            numerics=NumericsParams(n_elements=n, time_step=n_dt, integrator=integrator), initial=ic)) for n in (15, 30, 60)]
        ratio = np.abs(runs[0] - runs[1]).max() / np.abs(runs[1] - runs[2]).max()
        out.append(_row(f"flexible ({integrator}): convergence ratio of successive differences when doubling N from 15 (2nd order: 4, order log2 ratio)", 4.0,
                        float(ratio), "3 to 5.5", 3.0 < ratio < 5.5))

    ic = InitialConditions.from_degrees(theta_deg=10.0, phi_deg=10.0)
    for current in (0.0, 1.0):
        f = analysis.libration_history(FlexibleSimulator(tether=tp.replace(axial_stiffness=100 * tp.axial_stiffness),
                                                         initial=ic), current)
        r = analysis.libration_history(RigidSimulator(initial=ic), current)
        diff = float(np.degrees(np.abs(f - r).max()))
        out.append(_row(f"EA x 100 flexible vs rigid, max angle difference over an orbit at {current:g} A [deg]", 0.0,
                        diff, "0.2 deg", diff < 0.2))
    return out


def budget_and_retrieval_rows(tp: TetherParams) -> list[dict]:
    """The scheme's energy bookkeeping under random and smooth actions, and the retrieval's step convergence."""
    w = tp.orbit_rate
    out = []
    for actuators, label in ((("current", "offset"), "current + attachment, reel locked"),
                             (("current", "tension", "offset"), "all actuators")):
        r = random_action_budget(actuators)
        out.append(_row(f"flexible: energy budget residual / gross work, uniform random actions every 1 s, {label} "
                        f"({r['time_s'] * w:.1f} rad, {r['end']}){CONSERVATION}", 0.0, r["relative"], "1e-2", r["relative"] <= 1e-2))
    r = smooth_control_budget()
    out.append(_row("flexible: energy budget residual / gross work, smooth current and attachment motion (20 rad)" + CONSERVATION, 0.0,
                    r["relative"], "1e-3", r["relative"] <= 1e-3))
    rc = retrieval_convergence()
    out.append(_row(f"flexible: retrieval (reference law, wave absorption), default vs half step, to {rc['cut_rad']:g} rad: "
                    "max deflection difference (of the maxima, not the histories)", 0.0, rc["deflection"], "5%", rc["deflection"] <= 0.05))
    out.append(_row(f"flexible: same, to {rc['cut_rad']:g} rad: length difference", 0.0, rc["length"], "2%",
                    rc["length"] <= 0.02))
    starts = f"spread of {rc['starts']} starts up to 1e-5 deg apart [m]"
    out.append(_row(f"flexible: same over 25 rad: max deflection, step difference [m] vs {starts}",
                    rc["full_spread_deflection_m"], rc["full_step_deflection_m"], "<= spread",
                    rc["full_step_deflection_m"] <= rc["full_spread_deflection_m"]))
    out.append(_row(f"flexible: same over 25 rad: final length, step difference [m] vs {starts}",
                    rc["full_spread_length_m"], rc["full_step_length_m"], "<= spread",
                    rc["full_step_length_m"] <= rc["full_spread_length_m"]))
    return out


def equatorial_rows(tp: TetherParams) -> list[dict]:
    """An equatorial orbit in a non-tilted dipole keeps the motion in the orbit plane."""
    sim = FlexibleSimulator(tether=tp.replace(inclination_deg=0.0), initial=InitialConditions.from_degrees(theta_deg=5.0))
    worst = 0.0
    for k in range(300):
        sim.advance(10.0, current=1.75 if (k // 10) % 2 else -1.75)
        worst = max(worst, abs(sim.measure().phi))
    return [_row("equatorial orbit, non-tilted dipole: max |phi| from phi = phi' = 0 under +-1.75 A [rad]", 0.0, worst,
                 "1e-12", worst < 1e-12)]


ROW_GROUPS = (libration_rows, mode_rows, convergence_rows, budget_and_retrieval_rows, equatorial_rows)


def rows() -> list[dict]:
    """Run every check; returns rows with ``check, expected, measured, tolerance, ok``."""
    tp = TetherParams()
    return [row for group in ROW_GROUPS for row in group(tp)]


def markdown(table: list[dict]) -> str:
    lines = ["| check | expected | measured | tolerance | holds |", "|---|---|---|---|---|"]
    for r in table:
        lines.append(f"| {r['check']} | {r['expected']:.5g} | {r['measured']:.5g} | {r['tolerance']} | "
                     f"{'yes' if r['ok'] else '**no**'} |")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--markdown", metavar="FILE", help="also write the table as Markdown to FILE")
    parser.add_argument("--explicit-contrast", action="store_true",
                        help="also print the random-action energy budget of the explicit integrator (not a check)")
    args = parser.parse_args(argv)
    t0 = time.perf_counter()
    table = rows()
    text = markdown(table)
    print(text)
    print(f"\n{sum(r['ok'] for r in table)}/{len(table)} checks hold ({time.perf_counter() - t0:.1f} s)")
    if args.markdown:
        with open(args.markdown, "w") as fh:
            fh.write(text + "\n")
    if args.explicit_contrast:
        for actuators in (("current", "offset"), ("current", "tension", "offset")):
            r = random_action_budget(actuators, integrator="explicit")
            print(f"explicit integrator, random actions on {'+'.join(actuators)}: residual {r['residual']:.4g} J of "
                  f"{r['gross']:.4g} J gross work ({100 * r['relative']:.2f} %), {r['time_s'] * TetherParams().orbit_rate:.1f} "
                  f"rad, {r['end']}")
    return 0 if all(r["ok"] for r in table) else 1


if __name__ == "__main__":
    raise SystemExit(main())
