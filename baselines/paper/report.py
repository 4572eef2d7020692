"""Figures and the claims table of :mod:`baselines.paper.reproduce` (from the run results)."""
from __future__ import annotations

import math
import os

import numpy as np

from tether_env.provenance import stamp_figure
from tether_env.sim.params import TetherParams

from .findings import FINDINGS

COMMAND = "python -m baselines.paper"  # how the figures and the claims were made (stamped on them)


def _w():
    return TetherParams().orbit_rate


def _tau(r):
    return np.asarray(r["record"]["time_s"]) * _w()


def _arr(r, k):
    return np.asarray(r["record"][k], dtype=float)


def _plt():
    import matplotlib  # optional on this path: only the figures need it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # after the backend is chosen

    return plt


def _save(fig, out_dir, name):
    stamp_figure(fig, COMMAND)
    fig.savefig(os.path.join(out_dir, name), dpi=90)
    _plt().close(fig)


def _series(results, names, fields, out_dir, fname, title, labels=None, xlabel="w t (rad)"):
    """Stacked panels of ``fields`` (key, label, scale) for the runs ``names``."""
    runs = [(n, results[n]) for n in names if n in results]
    if not runs:
        return
    plt = _plt()
    fig, axes = plt.subplots(len(fields), 1, figsize=(8, 2.2 * len(fields)), sharex=True)
    axes = np.atleast_1d(axes)
    for ax, (key, lab, scale) in zip(axes, fields):
        for n, r in runs:
            x = _tau(r)
            y = _arr(r, key) * scale
            ax.plot(x, y, lw=0.8, label=(labels or {}).get(n, n))
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, loc="upper right")
    axes[0].set_title(title, fontsize=9)
    axes[-1].set_xlabel(xlabel)
    _save(fig, out_dir, fname)


def _projections(results, names, out_dir, fname, title, exaggerate=1.0):
    """Snapshots of the transverse node offsets from the chord, in plane and out of plane."""
    runs = [(n, results[n]) for n in names if n in results and results[n]["snapshots"]]
    if not runs:
        return
    plt = _plt()
    fig, axes = plt.subplots(2, len(runs), figsize=(4.2 * len(runs), 6), squeeze=False)
    for j, (n, r) in enumerate(runs):
        for snap in r["snapshots"]:
            _, along, tin, tout = snap
            a = np.asarray(along) / 1000.0
            axes[0, j].plot(np.asarray(tin), a, lw=0.5, color="C0", alpha=0.5)
            axes[1, j].plot(np.asarray(tout), a, lw=0.5, color="C1", alpha=0.5)
        axes[0, j].set_title(f"{n}: in plane", fontsize=8)
        axes[1, j].set_title(f"{n}: out of plane", fontsize=8)
        for i in range(2):
            axes[i, j].invert_yaxis()
            axes[i, j].set_xlabel("offset from chord (m)")
            axes[i, j].set_ylabel("along chord (km)")
            axes[i, j].grid(alpha=0.3)
    fig.suptitle(title, fontsize=9)
    _save(fig, out_dir, fname)


def write_figures(results: dict, out_dir: str) -> list[str]:
    """The paper's figures the runs in ``results`` allow, written to ``out_dir``; their file names."""
    made = []
    for figures in (_figs_case1, _figs_waves, _figs_constant_current,
                    _figs_case2, _fig_rigid_paths, _figs_reel):
        made += figures(results, out_dir)
    return made


def _figs_case1(results: dict, out_dir: str) -> list[str]:
    """Figs. 3-4: the Case 1 costs over inclination and the run at 51.2 deg."""
    deg = 180.0 / math.pi
    plt = _plt()
    made = []
    c1 = {n: r for n, r in results.items() if r["spec"]["case"] == "case1"}
    if c1:
        fig, axes = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
        for dip, ls in (("nontilted", "-"), ("tilted", "--")):
            rs = sorted((r for r in c1.values() if r["spec"]["dipole"] == dip), key=lambda r: r["spec"]["inclination"])
            if not rs:
                continue
            inc = [r["spec"]["inclination"] for r in rs]
            tag = "ND" if dip == "nontilted" else "TD"
            for key, col in (("J_phi", "C0"), ("J_theta", "C1"), ("J_phi_theta", "C2")):
                axes[0].plot(inc, [r["summary"][key] for r in rs], ls, color=col, marker=".", label=f"{key} {tag}")
            axes[1].plot(inc, [r["summary"]["J_I"] for r in rs], ls, color="C3", marker=".", label=f"J_I {tag}")
        axes[0].set_ylabel("J (rad^2 rad)")
        axes[1].set_ylabel("J_I (A^2 rad)")
        axes[1].set_xlabel("inclination (deg)")
        for ax in axes:
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        axes[0].set_title("Fig. 3: Case 1 costs over 20 rad, rigid model (ND non-tilted, TD tilted dipole)", fontsize=9)
        _save(fig, out_dir, "fig03_case1_costs.png")
        made.append("fig03_case1_costs.png")
        _series(results, ["case1_nontilted_i51.2", "case1_tilted_i51.2"],
                [("theta", "theta (deg)", deg), ("phi", "phi (deg)", deg), ("current", "I (A)", 1.0)],
                out_dir, "fig04_case1_51deg.png", "Fig. 4: Case 1 at i = 51.2 deg (rigid)")
        made.append("fig04_case1_51deg.png")
    return made


def _figs_waves(results: dict, out_dir: str) -> list[str]:
    """Fig. 5: the first-mode wave absorbed (snapshots, midpoint and offset)."""
    plt = _plt()
    made = []
    wv = [n for n in ("waves_in_Kc", "waves_out_Kc") if n in results]
    if wv:
        _projections(results, wv, out_dir, "fig05_waves_snapshots.png",
                     "Fig. 5: 50 m first-mode wave, K = c, offset <= 10 m (snapshots every 8 s, 1200 s)")
        fig, ax = plt.subplots(2, 1, figsize=(7, 5), sharex=True)
        for n in ("waves_in_Kc", "waves_in_K0", "waves_out_Kc", "waves_out_K0"):
            if n not in results:
                continue
            r = results[n]
            t = _arr(r, "time_s")
            ax[0].plot(t, np.hypot(_arr(r, "defl_in"), _arr(r, "defl_out")), lw=0.8, label=n)
            ax[1].plot(t, np.hypot(_arr(r, "off_y"), _arr(r, "off_z")), lw=0.8, label=n)
        ax[0].set_ylabel("midpoint deflection (m)")
        ax[1].set_ylabel("|offset| (m)")
        ax[1].set_xlabel("t (s)")
        for a in ax:
            a.grid(alpha=0.3)
            a.legend(fontsize=7)
        _save(fig, out_dir, "fig05_waves_midpoint.png")
        made += ["fig05_waves_snapshots.png", "fig05_waves_midpoint.png"]
    return made


def _figs_constant_current(results: dict, out_dir: str) -> list[str]:
    """Figs. 6-7: the constant current with and without wave absorption."""
    made = []
    cc = ["constant-current_nowa", "constant-current_wa"]
    _series(results, cc, [("defl_in", "in-plane defl. (m)", 1.0), ("defl_out", "out-of-plane defl. (m)", 1.0),
                          ("off_y", "offset y (m)", 1.0), ("off_z", "offset z (m)", 1.0)],
            out_dir, "fig06_constant_current.png", "Fig. 6: constant 0.5 A, K = 50, midpoint deflection from the chord")
    _projections(results, cc, out_dir, "fig07_constant_current_shapes.png",
                 "Fig. 7: tether shape under 0.5 A every 200 s (left: no wave absorption, right: K = 50)")
    made += ["fig06_constant_current.png", "fig07_constant_current_shapes.png"]
    return made


def _figs_case2(results: dict, out_dir: str) -> list[str]:
    """Figs. 8-11: Case 2 stationkeeping (librations, deflection, shapes, midpoint path)."""
    deg = 180.0 / math.pi
    plt = _plt()
    made = []
    c2 = ["case2_nowa", "case2_wa"]
    _series(results, c2, [("theta", "theta (deg)", deg), ("phi", "phi (deg)", deg), ("current", "I (A)", 1.0)],
            out_dir, "fig08_case2_librations.png", "Fig. 8: Case 2 stationkeeping, librations and current")
    _series(results, c2, [("defl_in", "in-plane defl. (m)", 1.0), ("defl_out", "out-of-plane defl. (m)", 1.0),
                          ("off_y", "offset y (m)", 1.0), ("off_z", "offset z (m)", 1.0)],
            out_dir, "fig09_case2_deflection.png", "Fig. 9: Case 2 midpoint deflection and attachment offset")
    _projections(results, c2, out_dir, "fig10_case2_shapes.png", "Fig. 10: Case 2 tether shapes, 17.6 < w t < 23.6")
    if all(n in results for n in c2):
        fig, axes = plt.subplots(1, 2, figsize=(9, 4.5))
        for ax, n in zip(axes, c2):
            r = results[n]
            tau = _tau(r)
            ax.plot(_arr(r, "defl_in"), _arr(r, "defl_out"), lw=0.3, color="0.6", label="whole run")
            sel = (tau > 17.6) & (tau < 23.6)
            ax.plot(_arr(r, "defl_in")[sel], _arr(r, "defl_out")[sel], lw=0.6, color="C3", label="17.6 < wt < 23.6")
            ax.set_title(f"Fig. 11: midpoint trajectory, {n}", fontsize=8)
            ax.set_xlabel("in plane (m)")
            ax.set_ylabel("out of plane (m)")
            ax.axis("equal")
            ax.legend(fontsize=7)
        _save(fig, out_dir, "fig11_case2_midpoint.png")
    made += ["fig08_case2_librations.png", "fig09_case2_deflection.png", "fig10_case2_shapes.png",
             "fig11_case2_midpoint.png"]
    return made


def _fig_rigid_paths(results: dict, out_dir: str) -> list[str]:
    """Fig. 12: the subsatellite's paths on the rigid model."""
    plt = _plt()
    made = []
    rig = [n for n in ("deployment_rigid", "retrieval_rigid") if n in results]
    if rig:
        fig, axes = plt.subplots(1, 2, figsize=(9, 5))
        for n in rig:
            r = results[n]
            axes[0].plot(_arr(r, "tip_y") / 1000, _arr(r, "tip_x") / 1000, lw=0.8, label=n)
            axes[1].plot(_arr(r, "tip_z") / 1000, _arr(r, "tip_x") / 1000, lw=0.8, label=n)
        for ax, lab in zip(axes, ("in-plane path: y (km)", "out-of-plane path: z (km)")):
            ax.set_xlabel(lab)
            ax.set_ylabel("x, local vertical (km)")
            ax.invert_yaxis()
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        axes[0].set_title("Fig. 12: subsatellite paths, rigid model", fontsize=9)
        _save(fig, out_dir, "fig12_paths_rigid.png")
        made.append("fig12_paths_rigid.png")
    return made


def _figs_reel(results: dict, out_dir: str) -> list[str]:
    """Figs. 13-18: the deployment and the retrieval (length, tension, librations, shapes)."""
    deg = 180.0 / math.pi
    made = []
    for case, f_a, f_b, f_c in (("deployment", 13, 14, 15), ("retrieval", 16, 17, 18)):
        names = [f"{case}_nowa", f"{case}_wa"]
        _series(results, names, [("length", "lambda", 1 / 20000.0), ("tension", "tension (N)", 1.0),
                                 ("off_y", "offset y (m)", 1.0), ("off_z", "offset z (m)", 1.0),
                                 ("defl_in", "in-plane defl. (m)", 1.0), ("defl_out", "out-of-plane defl. (m)", 1.0)],
                out_dir, f"fig{f_a}_{case}_length_tension.png",
                f"Fig. {f_a}: {case}, length, tension, attachment offset, midpoint deflection")
        _series(results, names, [("theta", "theta (deg)", deg), ("phi", "phi (deg)", deg), ("current", "I (A)", 1.0)],
                out_dir, f"fig{f_b}_{case}_librations.png", f"Fig. {f_b}: {case}, librations and current")
        win = results.get(names[0], {}).get("spec", {}).get("window", (0, 0))
        _projections(results, names, out_dir, f"fig{f_c}_{case}_shapes.png",
                     f"Fig. {f_c}: {case} tether shapes, {win[0]} < w t < {win[1]}, every 0.12 rad")
        made += [f"fig{f_a}_{case}_length_tension.png", f"fig{f_b}_{case}_librations.png", f"fig{f_c}_{case}_shapes.png"]
    return made


# ------------------------------------------------------------------------------------------------
# claims
# ------------------------------------------------------------------------------------------------
def _osc_amplitude(t, y, t0, t1, window_s=300.0):
    """RMS of ``y`` minus its running mean over ``window_s``, for ``t0 <= t < t1``."""
    t = np.asarray(t)
    y = np.asarray(y)
    if len(t) < 3:
        return float("nan")
    dt = t[1] - t[0]
    n = max(1, int(round(window_s / dt)))
    kern = np.ones(n) / n
    mean = np.convolve(y, kern, mode="same")
    sel = (t >= t0) & (t < t1)
    if not np.any(sel):
        return float("nan")
    return float(np.sqrt(np.mean((y - mean)[sel] ** 2)))


def _smax(x) -> float:
    x = np.asarray(x, dtype=float)
    return float(np.max(x)) if x.size else float("nan")


def _fmt(x, f="{:.3g}"):
    return "n/a" if x is None or (isinstance(x, float) and not math.isfinite(x)) else f.format(x)


def claims_markdown(results: dict, meta: dict) -> str:
    """``claims.md``: the paper's claims (physics notes, section 5), each measured on the runs in
    ``results``, with its verdict and finding (:data:`baselines.paper.findings.FINDINGS`)."""
    rows = []

    def add(key, claim, measured, holds):
        verdict = {True: "holds", False: "does not hold", None: "not run"}[holds]
        rows.append((claim, measured, verdict, FINDINGS.get(key, "")))

    S = {n: r["summary"] for n, r in results.items()}
    for claims in (_claims_case1, _claims_waves, _claims_constant_current,
                   _claims_case2, _claims_deployment, _claims_retrieval):
        claims(results, S, meta, add)

    lines = ["# Reproduction of the paper's claims (physics notes, section 5)", "",
             f"Generated by `{COMMAND}` in {meta['wall_time_s']:.0f} s on {meta['workers']} worker(s)"
             + (" -- QUICK SMOKE RUN, numbers are not the reproduction" if meta.get("quick") else "") + ".",
             f"Control interval {meta['control_dt_s']:g} s (zero-order hold) for all runs; flexible model: "
             f"{meta.get('flexible_integrator', 'explicit')} integrator, step {meta['flexible_time_step_s']:.4g} s; costs `J = 1/2 int x^2 d(w t)`; `unstable` = midpoint more than "
             f"{meta['unstable_deflection_m']:g} m from the chord.", "",
             "| claim | measured | verdict | finding |", "|---|---|---|---|"]
    for claim, measured, verdict, finding in rows:
        lines.append(f"| {claim} | {measured} | {verdict} | {finding} |")
    lines += ["", FINDINGS.get("_general", ""), ""]
    return "\n".join(lines)


def _claims_case1(results: dict, S: dict, meta: dict, add) -> None:
    """Case 1: where the costs are lowest over inclination, and the two dipoles alike."""
    for dip, tag in (("nontilted", "ND"), ("tilted", "TD")):
        rs = sorted((r for r in results.values() if r["spec"]["case"] == "case1" and r["spec"]["dipole"] == dip),
                    key=lambda r: r["spec"]["inclination"])
        if not rs:
            add("case1_min", f"Case 1 ({tag}): J_phi + J_theta lowest near 50 deg", "", None)
            continue
        inc = np.array([r["spec"]["inclination"] for r in rs])
        jpt = np.array([r["summary"]["J_phi_theta"] for r in rs])
        ji = np.array([r["summary"]["J_I"] for r in rs])
        k = int(np.argmin(jpt))
        add(f"case1_min_{tag}", f"Case 1 ({tag}): combined cost J_phi + J_theta lowest near 50 deg",
            f"minimum at i = {inc[k]:g} deg (J = {jpt[k]:.4g}; at 50 deg {jpt[inc == 50][0] if np.any(inc == 50) else float('nan'):.4g})",
            bool(40 <= inc[k] <= 60))
        if dip == "nontilted":
            j = np.nonzero(np.isclose(inc, 51.2))[0]
            if len(j):
                j = int(j[0])
                lo, hi = ji[max(j - 1, 0)], ji[min(j + 1, len(ji) - 1)]
                local = bool(ji[j] <= lo and ji[j] <= hi)
                # local minima anywhere in 40-60
                mins = [float(inc[i]) for i in range(1, len(ji) - 1) if ji[i] <= ji[i - 1] and ji[i] <= ji[i + 1]]
                add("case1_JI", "Case 1 (ND): J_I has a local minimum near 51.2 deg",
                    f"J_I(45, 50, 51.2, 55) = {', '.join(f'{ji[np.isclose(inc, x)][0]:.4g}' for x in (45, 50, 51.2, 55) if np.any(np.isclose(inc, x)))} A^2 rad; "
                    f"local minima of the sampled curve at {mins} deg",
                    bool(any(45 <= m <= 57 for m in mins)))
    nd = sorted((r for r in results.values() if r["spec"]["case"] == "case1" and r["spec"]["dipole"] == "nontilted"),
                key=lambda r: r["spec"]["inclination"])
    td = sorted((r for r in results.values() if r["spec"]["case"] == "case1" and r["spec"]["dipole"] == "tilted"),
                key=lambda r: r["spec"]["inclination"])
    if nd and td and len(nd) == len(td):
        a = np.array([r["summary"]["J_phi_theta"] for r in nd])
        b = np.array([r["summary"]["J_phi_theta"] for r in td])
        ai = np.array([r["summary"]["J_I"] for r in nd])
        bi = np.array([r["summary"]["J_I"] for r in td])
        ca = float(np.corrcoef(a, b)[0, 1])
        ci = float(np.corrcoef(ai, bi)[0, 1])
        add("case1_alike", "Case 1: tilted and non-tilted dipole costs alike in shape",
            f"correlation over inclination: J_phi_theta {ca:.3f}, J_I {ci:.3f}", bool(ca > 0.9 and ci > 0.8))


def _claims_waves(results: dict, S: dict, meta: dict, add) -> None:
    """The free first-mode waves absorbed."""
    for plane in ("in", "out"):
        n, n0 = f"waves_{plane}_Kc", f"waves_{plane}_K0"
        if n in results:
            r = results[n]
            t = _arr(r, "time_s")
            d = np.hypot(_arr(r, "defl_in"), _arr(r, "defl_out"))
            late = _smax(d[t >= t[-1] - 300.0])
            ref = _smax(np.hypot(_arr(results[n0], "defl_in"), _arr(results[n0], "defl_out"))[t >= t[-1] - 300.0]) \
                if n0 in results else float("nan")
            add(f"waves_{plane}", f"Free 50 m first-mode wave ({plane} of plane) absorbed in under 20 min with K = c, offset <= 10 m",
                f"midpoint amplitude in the last 5 min of 20: {late:.2f} m with K = c vs {ref:.1f} m with the attachment fixed; "
                f"max offset {S[n]['max_offset_m']:.1f} m", bool(late < 0.1 * 50.0))


def _claims_constant_current(results: dict, S: dict, meta: dict, add) -> None:
    """The constant current: the bow's growth and beat, and its damping."""
    a, b = "constant-current_nowa", "constant-current_wa"
    if a in results:
        r = results[a]
        t = _arr(r, "time_s")
        din = np.abs(_arr(r, "defl_in"))
        first = _smax(din[t < 5336.0])
        last = _smax(din[t >= t[-1] - 5336.0])
        add("cc_growth", "Constant 0.5 A without wave absorption: in-plane midpoint deflection grows",
            f"max |in-plane deflection| first orbit {first:.1f} m, last orbit {last:.1f} m", bool(last > 1.3 * first))
        dout = _arr(r, "defl_out")
        if len(t) > 64:
            f = np.fft.rfftfreq(len(t), t[1] - t[0]) * 2 * math.pi
            spec = np.abs(np.fft.rfft(dout - dout.mean()))
            w = _w()
            low = _smax(spec[(f > 0.5 * w) & (f < 2.5 * w)])
            high = _smax(spec[(f > 0.015) & (f < 0.03)])
            add("cc_beat", "Constant 0.5 A without wave absorption: out-of-plane deflection at two frequencies",
                f"spectral peaks of the out-of-plane deflection: orbital band {low:.3g}, first-mode band (0.015-0.03 rad/s) {high:.3g} (m, FFT units)",
                bool(low > 0 and high > 0.05 * low))
    if b in results:
        r = results[b]
        t = _arr(r, "time_s")
        early = _osc_amplitude(t, _arr(r, "defl_in"), 0.0, 600.0)
        later = _osc_amplitude(t, _arr(r, "defl_in"), 1200.0, 2400.0)
        early_o = _osc_amplitude(t, _arr(r, "defl_out"), 0.0, 600.0)
        later_o = _osc_amplitude(t, _arr(r, "defl_out"), 1200.0, 2400.0)
        bow = float(np.mean(_arr(r, "defl_in")[(t > 1200) & (t < 2400)]))
        add("cc_damped", "Constant 0.5 A with K = 50: oscillation damped in about 20 min to a near steady in-plane bow",
            f"oscillation RMS (about a 300 s running mean) in / out of plane: {early:.2f} / {early_o:.2f} m in 0-10 min, "
            f"{later:.2f} / {later_o:.2f} m in 20-40 min; mean in-plane bow {bow:.1f} m; max offset {S[b]['max_offset_m']:.1f} m",
            bool(later < 0.2 * early and later_o < 0.2 * early_o))


def _claims_case2(results: dict, S: dict, meta: dict, add) -> None:
    """Case 2: the instability without wave absorption, the damping, the offset, the numerics."""
    a, b = "case2_nowa", "case2_wa"
    if a in results and b in results:
        sa, sb = S[a], S[b]
        add("case2_unstable", "Case 2 without wave absorption: unstable near 13 rad, in-plane deflection about 4 km and growing",
            f"unstable (> {meta['unstable_deflection_m']:g} m) at w t = {_fmt(sa['unstable_at'])} rad; max deflection in / out "
            f"{sa['max_deflection_in_m']:.0f} / {sa['max_deflection_out_m']:.0f} m",
            bool(sa["unstable_at"] is not None and 10.0 <= sa["unstable_at"] <= 16.0 and sa["max_deflection_in_m"] > 1000.0))
        add("case2_damped", "Case 2: librations damped by the current (both runs alike until the instability)",
            f"J_theta / J_phi / J_I: no WA {sa['J_theta']:.4g} / {sa['J_phi']:.4g} / {sa['J_I']:.3g}, "
            f"WA {sb['J_theta']:.4g} / {sb['J_phi']:.4g} / {sb['J_I']:.3g}; final |theta|, |phi| with WA "
            f"{abs(results[b]['record']['theta'][-1]) * 57.3:.2f}, {abs(results[b]['record']['phi'][-1]) * 57.3:.2f} deg",
            bool(abs(results[b]["record"]["phi"][-1]) < math.radians(1.0)))
        r = results[b]
        cur = np.abs(_arr(r, "current"))
        sat = np.maximum(np.abs(_arr(r, "off_y")), np.abs(_arr(r, "off_z"))) >= 0.999 * 10.0
        hi = float(np.mean(sat[cur > 1.0])) if np.any(cur > 1.0) else float("nan")
        lo = float(np.mean(sat[cur < 0.3])) if np.any(cur < 0.3) else float("nan")
        add("case2_wa", "Case 2 with wave absorption: transverse motion almost eliminated, offset saturates only while the current is large",
            f"max deflection in / out {sb['max_deflection_in_m']:.0f} / {sb['max_deflection_out_m']:.0f} m (static bow at 1.75 A: about 140 m); "
            f"offset at its limit {100 * hi:.0f} % of the time with |I| > 1 A, {100 * lo:.0f} % with |I| < 0.3 A",
            bool(sb["unstable_at"] is None and (math.isnan(lo) or lo < hi)))
        h = "case2_nowa_halfstep"
        if h in S:
            add("case2_numerics", "(numerics) the Case 2 instability is not an integrator artefact",
                f"onset at w t = {_fmt(sa['unstable_at'])} (step {sa['time_step_s']:.4g} s, energy residual {sa['energy_residual_J']:.3g} J) "
                f"vs {_fmt(S[h]['unstable_at'])} (step {S[h]['time_step_s']:.4g} s, residual {S[h]['energy_residual_J']:.3g} J)",
                bool(S[h]["unstable_at"] is not None and sa["unstable_at"] is not None
                     and abs(S[h]["unstable_at"] - sa["unstable_at"]) < 1.5))


def _claims_deployment(results: dict, S: dict, meta: dict, add) -> None:
    """The deployment: the librations alike, the lateral modes without wave absorption."""
    a, b = "deployment_nowa", "deployment_wa"
    if a in results and b in results:
        sa, sb = S[a], S[b]
        rel = max(abs(sa["J_theta"] - sb["J_theta"]) / max(sb["J_theta"], 1e-12),
                  abs(sa["J_phi"] - sb["J_phi"]) / max(sb["J_phi"], 1e-12))
        add("dep_same", "Deployment: librations almost the same with and without wave absorption",
            f"J_theta {sa['J_theta']:.4g} vs {sb['J_theta']:.4g}, J_phi {sa['J_phi']:.4g} vs {sb['J_phi']:.4g} "
            f"(largest relative difference {100 * rel:.0f} %); final length {sa['final_length_m']:.0f} / {sb['final_length_m']:.0f} m",
            bool(rel < 0.15))

        def late_max(r, t0=14.0):
            tau = _tau(r)
            d = np.hypot(_arr(r, "defl_in"), _arr(r, "defl_out"))
            return _smax(d[tau >= t0])

        la, lb = late_max(results[a]), late_max(results[b])
        add("dep_lateral", "Deployment without wave absorption: lateral modes grow at the end of deployment",
            f"max midpoint deflection for w t > 14: {la:.0f} m without, {lb:.0f} m with wave absorption; "
            f"unstable at {_fmt(sa['unstable_at'])} / {_fmt(sb['unstable_at'])} rad",
            bool(la > 2.0 * lb))


def _claims_retrieval(results: dict, S: dict, meta: dict, add) -> None:
    """The retrieval: lost without wave absorption, stable with it, the numerics."""
    a, b = "retrieval_nowa", "retrieval_wa"
    if a in results and b in results:
        sa, sb = S[a], S[b]
        add("ret_lost", "Retrieval without wave absorption: control lost about 12 rad after the start (wild transverse motion)",
            f"unstable at w t = {_fmt(sa['unstable_at'])} rad; max deflection in / out {sa['max_deflection_in_m']:.0f} / "
            f"{sa['max_deflection_out_m']:.0f} m; final length {sa['final_length_m']:.0f} m; status {sa['status']}",
            bool(sa["unstable_at"] is not None and 9.0 <= sa["unstable_at"] <= 15.0))
        r = results[b]
        off = np.maximum(np.abs(_arr(r, "off_y")), np.abs(_arr(r, "off_z")))
        bang = float(np.mean(off >= 0.999 * 10.0))
        add("ret_wa", "Retrieval with wave absorption: stays stable, offset essentially bang-bang",
            f"unstable at {_fmt(sb['unstable_at'])}; max deflection in / out {sb['max_deflection_in_m']:.0f} / "
            f"{sb['max_deflection_out_m']:.0f} m; offset at a limit {100 * bang:.0f} % of the time; final length "
            f"{sb['final_length_m']:.0f} m (target 400 m); status {sb['status']}",
            bool(sb["unstable_at"] is None))
        h = "retrieval_wa_halfstep"
        if h in S:
            da = max(sb["max_deflection_in_m"], sb["max_deflection_out_m"])
            dh = max(S[h]["max_deflection_in_m"], S[h]["max_deflection_out_m"])
            add("ret_numerics", "(numerics) the retrieval with wave absorption is converged in the integrator step "
                "(half the step: max deflection within 5 %, final length within 2 %)",
                f"max deflection {da:.0f} vs {dh:.0f} m ({100 * abs(da / dh - 1):.1f} %), final length "
                f"{sb['final_length_m']:.0f} vs {S[h]['final_length_m']:.0f} m "
                f"({100 * abs(sb['final_length_m'] / S[h]['final_length_m'] - 1):.2f} %) at {sb['time_step_s']:.4g} vs "
                f"{S[h]['time_step_s']:.4g} s; energy residual {sb['energy_residual_J']:.3g} vs "
                f"{S[h]['energy_residual_J']:.3g} J; unstable at {_fmt(sb['unstable_at'])} vs {_fmt(S[h]['unstable_at'])}",
                bool(abs(da / dh - 1) <= 0.05 and abs(sb["final_length_m"] / S[h]["final_length_m"] - 1) <= 0.02))
