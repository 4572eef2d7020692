"""The benchmark's outputs: the Markdown table, the JSON, and one episode's time histories per policy."""
from __future__ import annotations

import json
import os
import re

import numpy as np

from ..provenance import stamp_figure
from ..tasks import task
from ..tasks.seeds import purpose_of
from .format import fmt, header, label


def _purpose(seed: int) -> str:
    r = purpose_of(seed)
    return r.name if r is not None else "unlisted"


def task_markdown(res: dict) -> str:
    """One Markdown table of a :func:`task_benchmark` result, with its notes."""
    primary = res["primary_metric"]
    plabel = label(primary)
    arrow = "higher is better" if res["maximize"] else "lower is better"
    n = len(res["seeds"])
    lines = [f"### {res['task']}", "",
             f"{res['description']}. Primary metric: **{plabel}** ({arrow}); success: {res['success_criterion']}. "
             f"{n} {_purpose(res['seeds'][0])} episodes (seeds "
             f"{res['seeds'][0]}..{res['seeds'][-1]}), mean ± std (↑ higher is better, ↓ lower; the J integrals over the nondimensional time w t); env kwargs "
             f"`{json.dumps(res['env_kwargs'])}`.", ""]
    cols = [(primary, header(primary, res["maximize"]))] + [(k, header(k)) for k in ("J_theta", "J_phi", "J_I")
                                                             if k != primary]
    head = ("| policy | starts from | " + " | ".join(c[1] for c in cols) + " | success ↑ | / reference | / bound | "
            "paired to the reference [95 %] | verdict |")
    lines += [head, "|---" * (len(cols) + 7) + "|"]
    for name, r in res["policies"].items():
        cells = []
        for k, _ in cols:
            if r.get(k) is None:
                cells.append("–")
            else:
                c = f"{fmt(r[k])} ± {fmt(r[k + '_std'])}"
                if r.get(k + "_count") is not None:
                    c += f" ({r[k + '_count']})"
                cells.append(c)
        succ = f"{r['success']}/{r['episodes']}"
        rr = "–" if r.get("ratio_to_reference") is None else f"{r['ratio_to_reference']:.3f}"
        rb = "–" if r.get("ratio_to_bound") is None else f"{r['ratio_to_bound']:.3f}"
        shown = f"**{name}**" if name == res.get("bound_name") else name
        p = r.get("paired_to_reference")
        paired = "–" if not p else f"{fmt(p['difference'])} [{fmt(p['low_95'])}, {fmt(p['high_95'])}]"
        lines.append(f"| {shown} | {r.get('starts_from') or '–'} | " + " | ".join(cells) + f" | {succ} | {rr} | {rb} | {paired} | "
                     f"{p['verdict'] if p else '–'} |")
    lines.append("")
    lines.append("Rows: " + "; ".join(f"`{k}`: {v['description']}" for k, v in res["policies"].items()) + ".")
    if res["notes"]:
        lines.append("")
        lines += [f"- {x}" for x in res["notes"]]
    return "\n".join(lines) + "\n"


def plotted_policies(names) -> list[str]:
    """The policies a task figure draws: every one, except that an agent shipped with several training
    seeds (``<name>_s0``, ``<name>_s1``, ...) is drawn by its first seed only, and the agents'
    ``_nominal`` rows are left out (the table has them all)."""
    names = list(names)
    out = []
    for n in names:
        m = re.fullmatch(r"(.+)_s(\d+)(_nominal)?", n)
        if m and (m.group(3) or (int(m.group(2)) > 0 and f"{m.group(1)}_s0" in names)):
            continue
        out.append(n)
    return out


def plot_task_histories(res: dict, path: str):
    """One episode (the first seed) per policy of :func:`plotted_policies`: theta, phi, current,
    length, deflection against ``w t``."""
    import matplotlib  # optional at import: only figures need it

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # after the backend is chosen

    omega = task(res["task"]).tether.orbit_rate
    fig, axes = plt.subplots(5, 1, figsize=(9, 12), sharex=True)
    shown = plotted_policies(res["histories"])
    for name, h in res["histories"].items():
        if not h or name not in shown:
            continue
        tau = np.asarray(h["time_s"]) * omega
        style = {"lw": 1.6, "ls": "--", "color": "k"} if name == res.get("bound_name") else {"lw": 1.0}
        axes[0].plot(tau, np.degrees(h["theta"]), label=name, **style)
        axes[1].plot(tau, np.degrees(h["phi"]), **style)
        axes[2].plot(tau, h["current"], drawstyle="steps-pre",  # sample k: the current of the step ending there
                     **{**style, "lw": 0.8 if name != res.get("bound_name") else 1.2})
        axes[3].plot(tau, np.asarray(h["length"]) / 1000.0, **style)
        if "deflection" in h and name != res.get("bound_name"):
            d = np.asarray(h["deflection"]).reshape(-1, 2)
            axes[4].plot(tau, np.hypot(d[:, 0], d[:, 1]), **style)
    labels = ("theta [deg]", "phi [deg]", "current (total) [A]", "length [km]", "midpoint defl. [m]")
    for ax, lab in zip(axes, labels):
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
        ax.ticklabel_format(axis="y", useOffset=False)
    axes[-1].set_xlabel("w t [rad]")
    axes[0].legend(loc="upper right", fontsize=8)
    axes[0].set_title(f"{res['task']}: seed {res['seeds'][0]} (the bound on the rigid model: dashed)")
    stamp_figure(fig)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def task_json(res: dict) -> dict:
    """The JSON of a :func:`task_benchmark` result: keyed by policy name, plus ``"_benchmark"`` (task,
    env kwargs, seeds, primary metric, notes, derived numbers, wall time)."""
    meta = {k: v for k, v in res.items() if k not in ("histories", "policies")}
    return {"_benchmark": meta, **res["policies"]}
