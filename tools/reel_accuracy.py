"""The reel's accuracy: the known limits of the flexible model with the reel running (``tools/accuracy.py``
puts them in its report and imports them from here).

* :func:`reel_running`: a deployment's deployed length against a converged run, at each step;
* :func:`reel_law_retrieval`: where the retrieval's length error comes from (the tension law alone,
  with and without axial damping, replayed open loop, at a constant command);
* :func:`reel_order_limit`: what limits the reel's order -- each step of the tension command launches
  an axial wave front into the undamped tether. A plain-NumPy model problem (:func:`chain_model`, a
  linear chain with the tether's parameters, against its exact modal solution) shows it for the implicit
  midpoint rule and the dissipative TR-BDF2 alike; the full model under a smooth command
  (:func:`smooth_haul_in_run`) is second order.
"""
from __future__ import annotations

import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # the sibling verify

import verify  # noqa: E402
from verify import retrieval_run  # noqa: E402  (the retrieval under the reference law)

from baselines.mission_function import gains_for  # noqa: E402
from baselines.policy import ReferenceController  # noqa: E402
from tether_env.core.sensors import M_LENGTH, M_TENSION  # noqa: E402
from tether_env.sim import analysis  # noqa: E402
from tether_env.sim.flexible import FlexibleSimulator  # noqa: E402
from tether_env.sim.params import TetherParams  # noqa: E402
from tether_env.tasks import task  # noqa: E402

REEL_STEPS = tuple(2.0 ** -k for k in range(8))  # s, the reel-running case's steps: 1 s to 1/128 s
REEL_REFERENCE_STEP = 1.0 / 1024  # s (1/128 s to 1/1024 s agree to 1 mm)


def reel_run(time_step: float, duration: float = 2000.0, hold: float = 10.0, ratio: float = 0.8,
             current: float = 0.3, rtol: float | None = None, axial_damping: float = 0.0) -> float:
    """Deployed length [m] after ``duration`` of the deployment task's start under ``T = ratio T_eq(l)``
    (``l`` sampled every ``hold`` s) and ``current`` A, at integrator step ``time_step`` (the largest step
    with the step-size control's tolerance ``rtol``), with a Kelvin-Voigt ``axial_damping`` [N s]."""
    spec = task("deployment")
    sim = FlexibleSimulator(spec.tether.replace(axial_damping=axial_damping),
                            spec.numerics.replace(time_step=time_step, rtol=rtol), spec.initial)
    for _ in range(int(round(duration / hold))):
        length = float(sim.measure_array()[M_LENGTH])
        sim.advance(hold, current=current, tension=ratio * analysis.equilibrium_tension(spec.tether, length))
    return float(sim.measure_array()[M_LENGTH])


def reel_running(steps=REEL_STEPS, reference=REEL_REFERENCE_STEP, duration: float = 2000.0,
                 tolerances=()) -> dict:
    """The deployed length's error against the run at ``reference`` [s] for each step, and the orders; and at the
    first step with the step-size control at each of ``tolerances``."""
    ref = reel_run(reference, duration)
    errors = {f"{s:g}": abs(reel_run(s, duration) - ref) for s in steps}
    orders = _orders(errors, steps)
    return {"description": f"deployment from the task's start, T = 0.8 T_eq(l) sampled every 10 s, 0.3 A, "
                           f"{duration:g} s: deployed length against the step {reference:g} s",
            "reference_step_s": reference, "length_m": ref, "errors_m": errors, "orders": orders,
            "tolerance_errors_m": {f"rtol={r:g}": abs(reel_run(steps[0], duration, rtol=r) - ref)
                                   for r in tolerances}}


def _orders(errors: dict, steps=None) -> list:
    """The orders between successive steps, ``log2(e_k / e_{k+1}) / log2(s_k / s_{k+1})`` (``None`` where an
    error is 0); without ``steps``, each step half the one before."""
    e = list(errors.values())
    ratios = [1.0] * len(e) if steps is None else [math.log2(a / b) for a, b in zip(steps, steps[1:])]
    return [math.log2(x / y) / r if x > 0 and y > 0 else None for x, y, r in zip(e, e[1:], ratios)]


def _retrieval_start(time_step: float) -> FlexibleSimulator:
    """The flexible simulator at the retrieval task's start, at integrator step ``time_step`` [s]."""
    spec = task("retrieval")
    return FlexibleSimulator(spec.tether, spec.numerics.replace(time_step=time_step), spec.initial)


def haul_in_run(time_step: float, duration_s: float, tensions) -> np.ndarray:
    """The retrieval task's start under the tension commands ``tensions`` [N] (one a second, held; no current, the
    attachment fixed) at integrator step ``time_step``: the deployed length [m] at each second."""
    sim = _retrieval_start(time_step)
    lengths = [float(sim.measure_array()[M_LENGTH])]
    for k in range(int(round(duration_s))):
        sim.advance(1.0, current=0.0, tension=float(tensions[k]))
        lengths.append(float(sim.measure_array()[M_LENGTH]))
    return np.asarray(lengths)


def law_tensions(time_step: float, duration_s: float) -> list:
    """The retrieval's tension law alone (the reference controller without its current and its wave-absorbing
    attachment, as :func:`verify.retrieval_run` with ``law_current=False, wave=False``), closed loop at step
    ``time_step``: its tension command [N] of each second."""
    sim = _retrieval_start(time_step)
    law = ReferenceController(task("retrieval").tether, gains_for("retrieval"), current=False, wave_absorbing=False)
    commands = []
    for _ in range(int(round(duration_s))):
        c = law(sim.measure())
        commands.append(float(c.tension))
        sim.advance(1.0, current=0.0, tension=c.tension)
    return commands


HAUL_IN_TENSION = 25.0  # N: a constant command above the full-length equilibrium tension (17.5 N): the reel hauls in


def reel_law_retrieval(divisors=(1, 2, 4, 8, 16, 32), ref_divisor: int = 64, duration_s: float = 500.0,
                       dampings=(0.0, 300.0)) -> dict:
    """Where the retrieval's length error comes from: the tension law alone (no current, attachment fixed) for the
    first ``duration_s`` (well inside its deterministic horizon), the deployed length's largest error against the
    run at ``dt/ref_divisor``, without axial damping (the paper's model) and with a Kelvin-Voigt ``eta`` [N s];
    the finest run's tension commands replayed open loop at each step (no feedback: what is left is the
    integrator's); and a constant command of :data:`HAUL_IN_TENSION` (no command jumps), its error also after
    10 s (before the first element removal)."""
    dt0 = float(verify.FLEX_DT)
    w = TetherParams().orbit_rate
    out = {"duration_s": duration_s, "reference_divisor": ref_divisor, "cases": {}}

    def case(run):
        ref = run(dt0 / ref_divisor)
        errors, early = {}, {}
        for k in divisors:
            length = run(dt0 / k)
            n = min(len(length), len(ref))
            errors[str(k)] = float(np.abs(length[:n] - ref[:n]).max())
            early[str(k)] = float(abs(length[10] - ref[10]))
        return {"errors_m": errors, "errors_at_10s_m": early, "orders": _orders(errors)}

    for eta in dampings:
        out["cases"][f"{eta:g}"] = case(lambda dt, eta=eta: retrieval_run(
            dt, duration_s * w, law_current=False, wave=False, axial_damping=eta)[2])
    commands = law_tensions(dt0 / ref_divisor, duration_s)
    out["open_loop"] = case(lambda dt: haul_in_run(dt, duration_s, commands))
    out["constant_tension"] = case(lambda dt: haul_in_run(dt, duration_s, [HAUL_IN_TENSION] * int(duration_s)))
    out["constant_tension"]["tension_N"] = HAUL_IN_TENSION
    return out


CHAIN_STEP_N = 7.5  # N: the model problem's force step (the haul-in's 25 N command from the 17.5 N equilibrium)
SMOOTH_RAMP_S = 60.0  # s: the smooth command's rise time (a C1 smoothstep)


def smoothstep(x: float) -> float:
    """``3 x^2 - 2 x^3`` on [0, 1], 0 before, 1 after: a C1 rise."""
    x = min(max(x, 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)


def chain_model(tether: TetherParams, n_elements: int = 45) -> tuple[np.ndarray, np.ndarray]:
    """The axial model problem of a deployer pulling on the undamped tether: a linear chain of ``n_elements``
    springs ``EA/h`` between lumped masses (``rho h``; the last node also carries the subsatellite), free at
    the deployer's end, where the servo's tension acts as a force on node 1 (no libration, no orbit, no reel
    motion). Returns the node masses [kg] and the stiffness matrix [N/m]."""
    n = n_elements
    h = tether.full_length / n
    k = tether.axial_stiffness / h
    mass = np.full(n, tether.linear_density * h)
    mass[-1] = 0.5 * tether.linear_density * h + tether.subsatellite_mass
    stiffness = np.zeros((n, n))
    for j in range(n - 1):
        stiffness[j:j + 2, j:j + 2] += k * np.array([[1.0, -1.0], [-1.0, 1.0]])
    return mass, stiffness


def chain_modes(mass: np.ndarray, stiffness: np.ndarray):
    """``(w2, modes, root)``: the squared frequencies [rad^2/s^2] and the orthonormal modes of the symmetric
    problem ``M^-1/2 K M^-1/2``, and ``root = M^-1/2`` (as a vector)."""
    root = 1.0 / np.sqrt(mass)
    w2, modes = np.linalg.eigh(root[:, None] * stiffness * root[None, :])
    return w2, modes, root


def chain_exact_step(mass: np.ndarray, stiffness: np.ndarray, times) -> np.ndarray:
    """Node 1's displacement [m] at ``times`` [s] under a unit force step on node 1 at t = 0 from rest, exactly:
    modal superposition of ``M x'' + K x = e_1`` (the rigid-body mode included)."""
    w2, modes, root = chain_modes(mass, stiffness)
    load = modes.T @ (root * np.eye(len(mass))[0])
    elastic = w2 > 1e-12 * w2.max()
    out = []
    for t in np.asarray(times, dtype=float):
        q = np.where(elastic, load / np.where(elastic, w2, 1.0) * (1.0 - np.cos(np.sqrt(np.abs(w2)) * t)),
                     0.5 * load * t * t)
        out.append(float((root * (modes @ q))[0]))
    return np.asarray(out)


def chain_integrate(mass: np.ndarray, stiffness: np.ndarray, divisor: int, duration_s: float, force,
                    scheme: str = "midpoint") -> np.ndarray:
    """Node 1's displacement [m] each second over ``duration_s`` under ``force(t)`` [N] on node 1, from rest, with
    steps of ``1/divisor`` s: ``"midpoint"`` (the implicit midpoint rule, the project's scheme; the force at the
    step's midpoint) or ``"tr-bdf2"`` (the L-stable, dissipative second-order TR-BDF2 of Bank et al. 1985)."""
    n = len(mass)
    a = np.zeros((2 * n, 2 * n))
    a[:n, n:] = np.eye(n)
    a[n:, :n] = -stiffness / mass[:, None]
    b = np.zeros(2 * n)
    b[n] = 1.0 / mass[0]
    dt = 1.0 / divisor
    eye = np.eye(2 * n)
    y = np.zeros(2 * n)
    out = []
    if scheme == "midpoint":
        solve = np.linalg.inv(eye - 0.5 * dt * a)
        prop, load = solve @ (eye + 0.5 * dt * a), solve @ (dt * b)
        for s in range(int(round(duration_s * divisor))):
            y = prop @ y + load * force((s + 0.5) * dt)
            if (s + 1) % divisor == 0:
                out.append(y[0])
    elif scheme == "tr-bdf2":
        g = 2.0 - math.sqrt(2.0)
        c = (1.0 - g) / (2.0 - g)
        trap = np.linalg.inv(eye - 0.5 * g * dt * a)
        bdf = np.linalg.inv(eye - c * dt * a)
        for s in range(int(round(duration_s * divisor))):
            t = s * dt
            yg = trap @ ((eye + 0.5 * g * dt * a) @ y + 0.5 * g * dt * b * (force(t) + force(t + g * dt)))
            y = bdf @ (yg / (g * (2.0 - g)) - (1.0 - g) ** 2 / (g * (2.0 - g)) * y + c * dt * b * force(t + dt))
            if (s + 1) % divisor == 0:
                out.append(y[0])
    else:
        raise ValueError(f"scheme must be 'midpoint' or 'tr-bdf2', got {scheme!r}")
    return np.asarray(out)


def smooth_haul_in_run(divisor: int, duration_s: float, ramp_s: float = SMOOTH_RAMP_S, from_measured: bool = True
                       ) -> np.ndarray:
    """The retrieval task's start (no current, the attachment fixed) with the tension command rising smoothly
    (:func:`smoothstep` over ``ramp_s``) by :data:`CHAIN_STEP_N`, set anew at each integrator step's midpoint
    (steps of ``1/divisor`` s), from the tension measured at the start (``from_measured``; else from the
    full-length equilibrium tension of the rigid model, a step at t = 0): the deployed length [m] each second."""
    tether = task("retrieval").tether
    dt = 1.0 / divisor
    sim = _retrieval_start(dt)
    start = float(sim.measure_array()[M_TENSION]) if from_measured else analysis.equilibrium_tension(
        tether, tether.full_length)
    out = []
    for s in range(int(round(duration_s * divisor))):
        sim.advance(dt, current=0.0, tension=start + CHAIN_STEP_N * smoothstep((s + 0.5) * dt / ramp_s))
        if (s + 1) % divisor == 0:
            out.append(float(sim.measure_array()[M_LENGTH]))
    return np.asarray(out)


def reel_order_limit(divisors=(1, 2, 4, 8, 16, 32), duration_s: float = 300.0, haul_in_s: float = 95.0,
                     ref_divisor: int = 128) -> dict:
    """What limits the reel-running order: each command step launches an axial wave front into the undamped
    tether. On :func:`chain_model` (plain NumPy, the tether's own parameters) node 1's largest error over
    ``duration_s`` under a force step against the exact solution, for the implicit midpoint rule and the
    dissipative TR-BDF2, and under the same force rising smoothly (midpoint against ``dt/1024``); on the full
    model, the deployed length over ``haul_in_s`` under a smooth command (:func:`smooth_haul_in_run`) from the
    measured tension and from the equilibrium tension (a 1.6 N step at t = 0), against ``dt/ref_divisor``."""
    mass, stiffness = chain_model(task("retrieval").tether)
    w_max = float(np.sqrt(chain_modes(mass, stiffness)[0].max()))
    exact = CHAIN_STEP_N * chain_exact_step(mass, stiffness, np.arange(1.0, duration_s + 1.0))
    out = {"duration_s": duration_s, "omega_max_rad_s": w_max, "force_step_N": CHAIN_STEP_N,
           "ramp_s": SMOOTH_RAMP_S, "chain_step": {}, "haul_in_s": haul_in_s, "reference_divisor": ref_divisor}
    for scheme in ("midpoint", "tr-bdf2"):
        errors = {str(k): float(np.abs(chain_integrate(mass, stiffness, k, duration_s,
                                                       lambda t: CHAIN_STEP_N if t > 0 else 0.0, scheme) - exact).max())
                  for k in divisors}
        out["chain_step"][scheme] = {"errors_m": errors, "orders": _orders(errors)}

    def smooth(t):
        return CHAIN_STEP_N * smoothstep(t / SMOOTH_RAMP_S)

    fine = chain_integrate(mass, stiffness, 1024, duration_s, smooth)
    errors = {str(k): float(np.abs(chain_integrate(mass, stiffness, k, duration_s, smooth) - fine).max())
              for k in divisors}
    out["chain_smooth"] = {"errors_m": errors, "orders": _orders(errors)}
    for key, measured in (("haul_in_smooth", True), ("haul_in_stepped_start", False)):
        ref = smooth_haul_in_run(ref_divisor, haul_in_s, from_measured=measured)
        errors = {str(k): float(np.abs(smooth_haul_in_run(k, haul_in_s, from_measured=measured) - ref).max())
                  for k in divisors}
        out[key] = {"errors_m": errors, "orders": _orders(errors)}
    return out


def reel_markdown(report: dict, fmt) -> list:
    """The report's paragraphs on :func:`reel_law_retrieval` and :func:`reel_order_limit` (Markdown lines;
    ``fmt`` formats an order)."""
    lines = []
    rl = report.get("reel_law_retrieval")
    if rl:
        for eta, c in rl["cases"].items():
            errs = ", ".join(f"dt/{k}: {v:.3g} m" for k, v in c["errors_m"].items())
            lines += ["", f"The retrieval's tension law alone (no current, attachment fixed), first "
                      f"{rl['duration_s']:g} s, axial damping {eta} N s: deployed length against dt/"
                      f"{rl['reference_divisor']}: {errs}; orders {', '.join(fmt(o) for o in c['orders'])}."]
        for key, what in (("open_loop", "its tension commands at dt/{r} replayed open loop"),
                          ("constant_tension", "a constant command of {t:g} N instead")):
            c = rl.get(key)
            if c:
                errs = ", ".join(f"dt/{k}: {v:.3g} m" for k, v in c["errors_m"].items())
                early = ", ".join(f"dt/{k}: {v:.3g} m" for k, v in c["errors_at_10s_m"].items())
                lines += ["", f"The same, {what.format(r=rl['reference_divisor'], t=c.get('tension_N', 0.0))}: "
                          f"deployed length against dt/{rl['reference_divisor']}: {errs}; orders "
                          f"{', '.join(fmt(o) for o in c['orders'])}; after 10 s: {early}."]
    lim = report.get("reel_order_limit")
    if lim:
        def row(c):
            return (", ".join(f"dt/{k}: {v:.3g} m" for k, v in c["errors_m"].items()) + "; orders "
                    + ", ".join(fmt(o) for o in c["orders"]))
        step = lim["chain_step"]
        lines += ["", f"What limits the reel's order, on a model problem (a linear chain of 45 springs and masses with "
                  f"the tether's parameters, no orbit, pulled at the deployer's end; its highest axial frequency "
                  f"{lim['omega_max_rad_s']:.3g} rad/s, so steps below {2 / lim['omega_max_rad_s']:.2g} s resolve "
                  f"it): node 1's largest error over {lim['duration_s']:g} s under a {lim['force_step_N']:g} N "
                  f"force step, against the exact solution: implicit midpoint {row(step['midpoint'])}; TR-BDF2 "
                  f"(dissipative) {row(step['tr-bdf2'])}. The same force rising smoothly over {lim['ramp_s']:g} s "
                  f"(midpoint against dt/1024): {row(lim['chain_smooth'])}.",
                  "", f"The full model, the retrieval's start, the command rising smoothly by {lim['force_step_N']:g} N "
                  f"over {lim['ramp_s']:g} s (set at each step's midpoint), deployed length over "
                  f"{lim['haul_in_s']:g} s against dt/{lim['reference_divisor']}: from the tension measured at the "
                  f"start {row(lim['haul_in_smooth'])}; from the rigid model's equilibrium tension (a step at "
                  f"t = 0) {row(lim['haul_in_stepped_start'])}."]
    return lines
