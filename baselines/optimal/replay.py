"""The reference law and the replay of a bound's controls on the project's rigid simulator, and the result.

* :func:`reference_run` -- the reference law on :class:`tether_env.sim.rigid.RigidSimulator`;
* :func:`segment_average` -- a zero-order-hold signal averaged over the segments (warm starts);
* :func:`replay_rigid` -- piecewise-constant controls replayed through the simulator;
* :class:`BoundResult` -- a bound with its evidence (replay, warm start, solver status).

Replay tolerance (``REPLAY_RTOL`` = 1e-4, relative): measured differences between CasADi's costs
and the replay on :class:`tether_env.sim.rigid.RigidSimulator` (RK4 at <= 0.85 s, trapezoid on 1 s
samples) are ~1e-9 for the Case 2 bounds over 20 rad and ~2e-5 for the minimum-time retrieval
(segments of ~44 s, RK4 steps of ~5 s, down to 0.4 km). With the benchmark's 60 s retrieval
segments (RK4 steps of ~6.7 s) the final length differs by up to 1.5e-4 (7 cm at 0.44 km; 9 of 50
seeds above 1e-4): the optimiser's RK4 step, measured on seed 1000047 -- halving it gives 4.2e-5
and moves the time to target by 5e-6 relative. The retrieval's final length is therefore held to
``RETRIEVAL_LENGTH_RTOL`` = 2e-4 (0.1 m, against the 40 m tolerance of the task).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from tether_env.sim.analysis import libration_costs
from tether_env.sim.params import DEFAULT_CONTROL_DT, InitialConditions, NumericsParams, TetherParams
from tether_env.sim.rigid import RigidSimulator
from tether_env.sim.simulation import history_from_rows

from ..mission_function import gains_for
from ..policy import ReferenceController

REPLAY_RTOL = 1e-4  # relative agreement demanded between CasADi's costs and the replay's
RETRIEVAL_LENGTH_RTOL = 2e-4  # the minimum-time retrieval's final length (60 s segments: see above)


def reference_run(task_name: str, initial: InitialConditions, tether: TetherParams, duration_s: float,
                  numerics: NumericsParams | None = None, control_dt: float = DEFAULT_CONTROL_DT) -> dict:
    """The reference law on :class:`tether_env.sim.rigid.RigidSimulator`, as ``baselines/paper/reproduce.py`` runs it.

    :class:`baselines.policy.ReferenceController` with the task's Table 1 gains, no wave
    absorption, ``length_rate_source="reel"``, a decision every ``control_dt`` [s] for
    ``round(duration_s / control_dt)`` steps. The current recorded at sample ``k`` is the one
    applied over the interval that ends there (the first sample carries the first command).

    Returns ``{"history", "applied_current" [A per interval], "applied_tension" [N or None per
    interval], "control_dt", "horizon_s", "costs"}``; ``costs`` from
    :func:`tether_env.sim.analysis.libration_costs` plus ``J_I_exact`` (``1/2 sum I^2 dtau`` of the
    zero-order hold) and ``status``.
    """
    sim = RigidSimulator(tether, numerics, initial)
    ctl = ReferenceController(tether, gains_for(task_name), wave_absorbing=False, length_rate_source="reel")
    n_steps = int(round(duration_s / control_dt))
    applied, tensions = [], []
    rows = [sim.measure()]
    m = rows[0]
    status = "ok"
    for _ in range(n_steps):
        c = ctl(m)
        applied.append(float(np.clip(c.current, -tether.current_limit, tether.current_limit)))
        tensions.append(None if c.tension is None else float(min(max(c.tension, 0.0), tether.tension_limit)))
        st = sim.advance(control_dt, c.current, c.tension)
        if not st.ok:
            status = st.reason
            break
        m = sim.measure()
        rows.append(m)
    hist = history_from_rows(rows, sim.status)
    hist["current"] = np.array([applied[0] if applied else 0.0] + applied[: len(rows) - 1])
    costs = libration_costs(hist, tether.orbit_rate)
    costs["J_I_exact"] = 0.5 * float(np.sum(np.square(applied))) * control_dt * tether.orbit_rate
    costs["status"] = status
    return {"history": hist, "applied_current": np.asarray(applied), "applied_tension": tensions,
            "control_dt": control_dt, "horizon_s": n_steps * control_dt, "costs": costs}


def segment_average(values, control_dt: float, times) -> np.ndarray:
    """Average over each segment ``[times[k], times[k+1]]`` of a zero-order-hold signal.

    ``values[j]`` holds over ``[j dt, (j+1) dt)``; exact (the running integral is piecewise linear).
    """
    values = np.asarray(values, dtype=float)
    grid = np.arange(len(values) + 1) * control_dt
    cum = np.concatenate([[0.0], np.cumsum(values * control_dt)])
    c = np.interp(times, grid, cum)
    return np.diff(c) / np.diff(times)


def replay_rigid(controls, times, initial: InitialConditions, tether: TetherParams,
                 numerics: NumericsParams | None = None, locked: bool = True, record_dt: float = DEFAULT_CONTROL_DT) -> dict:
    """Replay piecewise-constant controls through :class:`tether_env.sim.rigid.RigidSimulator`.

    Args:
        controls: ``(nu, N)`` or ``(N,)``: the current [A] of each segment, and the tension [N]
            as a second row when the reel is not locked.
        times: the ``N + 1`` segment boundaries [s].
        initial, tether, numerics: the simulator's.
        locked: reel locked (``tension=None``) on every segment.
        record_dt: each segment is advanced in equal pieces of at most this [s], with the same
            control, and measured after each (the samples of the cost integrals).

    Returns ``{"history", "costs", "status", "final_state"}``: ``costs`` from
    :func:`tether_env.sim.analysis.libration_costs` (trapezoid on the samples) plus ``J_I_exact``
    (``1/2 sum I_k^2 h_k``) and ``final_length_m``.
    """
    times = np.asarray(times, dtype=float)
    n = len(times) - 1
    controls = np.asarray(controls, dtype=float)
    controls = controls.reshape(1 if controls.ndim == 1 else controls.shape[0], n)
    sim = RigidSimulator(tether, numerics, initial)
    rows = [sim.measure()]
    cur = [float(controls[0, 0])]
    status = "ok"
    for k in range(n):
        dur = times[k + 1] - times[k]
        pieces = max(1, int(math.ceil(dur / record_dt - 1e-9)))
        tension = None if locked else float(controls[1, k])
        for _ in range(pieces):
            st = sim.advance(dur / pieces, float(controls[0, k]), tension)
            if not st.ok:
                status = st.reason
                break
            rows.append(sim.measure())
            cur.append(float(controls[0, k]))
        if status != "ok":
            break
    hist = history_from_rows(rows, sim.status)
    hist["current"] = np.asarray(cur)
    costs = libration_costs(hist, tether.orbit_rate)
    costs["J_I_exact"] = 0.5 * float(np.sum(controls[0] ** 2 * np.diff(times))) * tether.orbit_rate
    costs["final_length_m"] = float(hist["length"][-1])
    return {"history": hist, "costs": costs, "status": status, "final_state": sim.state.copy()}


@dataclass
class BoundResult:
    """An optimal-control bound and the evidence that goes with it.

    Attributes:
        J_theta, J_phi: ``1/2 int theta^2 d(w t)``, ``1/2 int phi^2 d(w t)`` (Eqs. 43-44) of the
            optimal controls [rad^2 rad], from CasADi's RK4.
        J_I: ``1/2 int I^2 d(w t)`` (Eq. 46) [A^2 rad], exact for the piecewise-constant current.
        controls: ``(nu, N)``: current [A] per segment (row 0), tension [N] (row 1, when driven).
        times: ``N + 1`` segment boundaries [s].
        solve_s: wall-clock time of the IPOPT solve [s] (model building and replay excluded).
        replay_costs: the same costs from :func:`replay_rigid` (the project's simulator).
        status: IPOPT's return status (``"Solve_Succeeded"``, ...), with ``"; warm start kept"``
            appended when the optimiser ended above the warm start and the warm start was returned.
        current_budget: the ``J_I`` bound imposed [A^2 rad] (``None``: no budget).
        reference: the reference law's costs at 1 s (:func:`reference_run`), if it was run.
        warm_start: name of the initial guess; ``warm_start_costs`` its ``J_theta``, ``J_phi``,
            ``J_I`` (CasADi rollout) and ``objective``.
        objective: value of the minimised objective.
        states: node states ``(6, N + 1)`` (nondimensional, Table 1 notation).
        iterations, substeps: IPOPT iterations; RK4 steps per segment.
        extra: task-specific values (e.g. ``final_length_m`` for retrieval).
        replay_history: the replay's time histories (:func:`replay_rigid`; ``None`` without a
            replay or where it is not kept); not in :meth:`summary`.
    """

    J_theta: float
    J_phi: float
    J_I: float
    controls: np.ndarray
    times: np.ndarray
    solve_s: float
    replay_costs: dict
    status: str
    current_budget: float | None = None
    reference: dict | None = None
    warm_start: str = "reference"
    warm_start_costs: dict = field(default_factory=dict)
    objective: float = float("nan")
    states: np.ndarray | None = None
    iterations: int = -1
    substeps: int = 0
    extra: dict = field(default_factory=dict)
    replay_history: dict | None = field(default=None, repr=False)

    @property
    def J_phi_theta(self) -> float:
        """``J_theta + J_phi`` [rad^2 rad] (Eq. 45)."""
        return self.J_theta + self.J_phi

    @property
    def replay_error(self) -> float:
        """Largest relative difference of ``J_theta + J_phi``, ``J_theta``... between CasADi and the replay.

        Relative to ``max(|CasADi value|, 1e-12)`` for ``J_phi_theta`` and ``J_I``; for
        ``J_theta`` and ``J_phi`` separately relative to ``J_phi_theta`` (a small ``J_theta``
        carries no relative precision of its own).
        """
        r = self.replay_costs
        tot = max(abs(self.J_phi_theta), 1e-12)
        errs = [abs(r["J_phi_theta"] - self.J_phi_theta) / tot, abs(r["J_theta"] - self.J_theta) / tot,
                abs(r["J_phi"] - self.J_phi) / tot, abs(r["J_I_exact"] - self.J_I) / max(abs(self.J_I), 1e-12)]
        return float(max(errs))

    def summary(self) -> dict:
        """JSON-friendly numbers (no arrays)."""
        out = {"J_theta": self.J_theta, "J_phi": self.J_phi, "J_phi_theta": self.J_phi_theta, "J_I": self.J_I,
               "current_budget": self.current_budget, "objective": self.objective, "status": self.status,
               "solve_s": self.solve_s, "iterations": self.iterations, "segments": len(self.times) - 1,
               "segment_s": float(self.times[1] - self.times[0]) if len(self.times) > 1 else None,
               "substeps": self.substeps, "warm_start": self.warm_start, "warm_start_costs": self.warm_start_costs,
               "replay_costs": {k: v for k, v in self.replay_costs.items() if isinstance(v, (int, float, str))},
               "replay_error": self.replay_error, **self.extra}
        if self.reference is not None:
            out["reference"] = {k: v for k, v in self.reference.items() if isinstance(v, (int, float, str))}
        return out
