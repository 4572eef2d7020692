"""Verification table: the simulators against independent physics (``python tools/verify.py``).

Each row runs the simulator, measures one quantity and compares it with an analytic value,
a conservation law, the other model or a convergence rate. The README's table is this
command's Markdown output (``--markdown``). The same facts are asserted by the test-suite.
"""
from __future__ import annotations

import argparse
import math
import time

import numpy as np

from tether_env import analysis
from tether_env.flexible import FlexibleSimulator
from tether_env.params import InitialConditions, NumericsParams, TetherParams
from tether_env.rigid import RigidSimulator


def rows() -> list[dict]:
    """Run every check; returns rows with ``check, expected, measured, tolerance, ok``."""
    tp = TetherParams()
    w = tp.orbit_rate
    orbit = tp.orbit_period
    out = []

    def add(check, expected, measured, tol, ok):
        out.append({"check": check, "expected": expected, "measured": measured, "tolerance": tol, "ok": bool(ok)})

    w_in, w_out = analysis.libration_frequencies(tp)
    for name, model in (("rigid", RigidSimulator), ("flexible", FlexibleSimulator)):
        tol = 0.01 if name == "rigid" else 0.03
        h = model(initial=InitialConditions.from_degrees(theta_deg=1.0, phi_deg=1.0)).run(2.5 * orbit, control_dt=5.0)
        p_in = analysis.crossing_period(h["time_s"], h["theta"])
        p_out = analysis.crossing_period(h["time_s"], h["phi"])
        add(f"{name}: in-plane libration period [s]", 2 * math.pi / w_in, p_in, f"{tol:.0%}",
            abs(p_in * w_in / (2 * math.pi) - 1) < tol)
        add(f"{name}: out-of-plane libration period [s]", 2 * math.pi / w_out, p_out, f"{tol:.0%}",
            abs(p_out * w_out / (2 * math.pi) - 1) < tol)
        if name == "flexible":
            e = h["energy"]
            add("flexible: Jacobi integral drift over 2.5 orbits (relative)", 0.0, float(np.ptp(e) / abs(e[0])), "1e-5",
                np.ptp(e) / abs(e[0]) < 1e-5)

    rigid = RigidSimulator(initial=InitialConditions.from_degrees(theta_deg=10.0, phi_deg=10.0))
    values = []
    for _ in range(200):
        rigid.advance(20.0 / w / 200)
        th, thr, ph, phr = rigid.state[:4]
        values.append(phr**2 + 4 * math.sin(ph) ** 2 + (thr**2 + 3 * math.sin(th) ** 2) * math.cos(ph) ** 2)
    values = np.array(values)
    add("rigid: invariant E drift over 20 rad (relative)", 0.0, float(np.ptp(values) / values[0]), "1e-8",
        np.ptp(values) / values[0] < 1e-8)

    sim = FlexibleSimulator(initial=InitialConditions.from_degrees(theta_deg=5.0, phi_deg=5.0))
    rng = np.random.default_rng(7)
    for _ in range(500):
        sim.advance(2.0, current=rng.uniform(-1.75, 1.75), attachment_velocity=rng.uniform(-1.0, 1.0, 2))
    b = sim.energy_budget()
    rel = abs(b["residual"]) / (abs(b["lorentz"]) + abs(b["attachment"]))
    add("flexible: energy budget residual, current + attachment motion (relative to the work)", 0.0, rel, "1e-3",
        rel < 1e-3)

    sim = FlexibleSimulator(initial=InitialConditions())
    sim.scale_stretch(0.5)  # half the static stretch: it rings about equilibrium without going slack
    h = sim.run(4000.0, control_dt=1.0)
    t_eq = analysis.equilibrium_tension(tp)
    t_mean = float(h["tension"][200:].mean())
    add("flexible: mean deployer tension, started at half the static stretch [N]", t_eq, t_mean, "2%", abs(t_mean / t_eq - 1) < 0.02)
    axial = analysis.longitudinal_frequency(tp)
    peak = analysis.spectral_peak(h["tension"][200:], 1.0, low=0.02)
    add("flexible: longitudinal mode [rad/s]", axial, peak, "5%", abs(peak / axial - 1) < 0.05)

    sim = FlexibleSimulator(initial=InitialConditions())
    sim.add_transverse_shape(50.0, 2)
    h = sim.run(6000.0, control_dt=2.0)
    expected = analysis.transverse_mode_frequency(tp)
    peak = analysis.spectral_peak(h["deflection"][:, 1], 2.0, low=0.01)
    add("flexible: first transverse mode [rad/s]", expected, peak, "5%", abs(peak / expected - 1) < 0.05)

    ic = InitialConditions.from_degrees(theta_deg=5.0, phi_deg=5.0)
    runs = [analysis.libration_history(FlexibleSimulator(numerics=NumericsParams(time_step=(1 / 33) / 2**k), initial=ic)) for k in range(3)]
    ratio = np.abs(runs[0] - runs[1]).max() / np.abs(runs[1] - runs[2]).max()
    add("flexible: convergence ratio when halving dt (2nd order: 4)", 4.0, float(ratio), "15%", abs(ratio / 4 - 1) < 0.15)
    runs = [analysis.libration_history(FlexibleSimulator(numerics=NumericsParams(n_elements=n, time_step=1 / 88), initial=ic)) for n in (15, 30, 60)]
    ratio = np.abs(runs[0] - runs[1]).max() / np.abs(runs[1] - runs[2]).max()
    add("flexible: convergence ratio when doubling N (2nd order: 4)", 4.0, float(ratio), "3 to 5.5", 3.0 < ratio < 5.5)

    ic = InitialConditions.from_degrees(theta_deg=10.0, phi_deg=10.0)
    for current in (0.0, 1.0):
        f = analysis.libration_history(FlexibleSimulator(tether=tp.replace(axial_stiffness=100 * tp.axial_stiffness), initial=ic), current)
        r = analysis.libration_history(RigidSimulator(initial=ic), current)
        diff = float(np.degrees(np.abs(f - r).max()))
        add(f"EA x 100 flexible vs rigid, max angle difference over an orbit at {current:g} A [deg]", 0.0, diff,
            "0.2 deg", diff < 0.2)

    sim = FlexibleSimulator(tether=tp.replace(inclination_deg=0.0), initial=InitialConditions.from_degrees(theta_deg=5.0))
    worst = 0.0
    for k in range(300):
        sim.advance(10.0, current=1.75 if (k // 10) % 2 else -1.75)
        worst = max(worst, abs(sim.measure().phi))
    add("equatorial orbit, non-tilted dipole: max |phi| from phi = phi' = 0 under +-1.75 A [rad]", 0.0, worst, "1e-12",
        worst < 1e-12)
    return out


def markdown(table: list[dict]) -> str:
    lines = ["| check | expected | measured | tolerance | holds |", "|---|---|---|---|---|"]
    for r in table:
        lines.append(f"| {r['check']} | {r['expected']:.5g} | {r['measured']:.5g} | {r['tolerance']} | "
                     f"{'yes' if r['ok'] else '**no**'} |")
    return "\n".join(lines)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--markdown", metavar="FILE", help="also write the table as Markdown to FILE")
    args = parser.parse_args(argv)
    t0 = time.perf_counter()
    table = rows()
    text = markdown(table)
    print(text)
    print(f"\n{sum(r['ok'] for r in table)}/{len(table)} checks hold ({time.perf_counter() - t0:.1f} s)")
    if args.markdown:
        with open(args.markdown, "w") as fh:
            fh.write(text + "\n")
    return 0 if all(r["ok"] for r in table) else 1


if __name__ == "__main__":
    raise SystemExit(main())
