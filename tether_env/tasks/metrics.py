"""The metrics of one recorded episode of a task: the one place they are computed.

Every policy the project scores (the reference, hand-made laws, the bound's replays, the agents,
a user's controller) is measured by :func:`episode_metrics` on the environment's ``info`` time
histories, so that a table never mixes two definitions.
"""
from __future__ import annotations

import numpy as np

from ..sim.analysis import cost_integral
from .registry import Task

# the metrics every episode reports (``success`` and ``success_reason`` besides), in table order
METRICS = ("J_theta", "J_phi", "J_phi_theta", "J_I", "J_I_total", "max_angle_deg", "final_angle_deg",
           "max_deflection_m", "final_length_m", "time_to_target_rad", "drag_impulse_Ns", "offset_rms_m",
           "offset_max_m", "offset_saturated_frac")
# what each metric is, its unit and which way is better (True: higher, None: neither); the J integrals
# run over the nondimensional time w t, so their unit is that of the integrand squared
METRIC_INFO = {
    "J_theta": ("Eq. 44, 1/2 int theta^2 d(w t)", "rad^2", False),
    "J_phi": ("Eq. 43, 1/2 int phi^2 d(w t)", "rad^2", False),
    "J_phi_theta": ("Eq. 45, J_theta + J_phi", "rad^2", False),
    "J_I": ("Eq. 46 of the control current, 1/2 int I_c^2 d(w t)", "A^2", False),
    "J_I_total": ("Eq. 46 of the total current (mission current included)", "A^2", False),
    "max_angle_deg": ("the largest |theta|, |phi| of the episode", "deg", False),
    "final_angle_deg": ("the largest of |theta|, |phi| at the end", "deg", False),
    "max_deflection_m": ("the largest midpoint distance from the chord", "m", False),
    "final_length_m": ("the deployed length at the end", "m", None),
    "time_to_target_rad": ("first arrival within the length tolerance with the limits held (censored)", "rad",
                           False),
    "drag_impulse_Ns": ("along-track impulse of the Lorentz force against the orbital motion", "N s", True),
    "offset_rms_m": ("rms attachment offset", "m", None),
    "offset_max_m": ("largest attachment offset component", "m", None),
    "offset_saturated_frac": ("fraction of steps with an offset component at its limit", "1", None),
}


def episode_metrics(history: dict, spec: Task, terminated: bool) -> dict:
    """The metrics of one recorded episode of task ``spec`` (all tasks report all of them).

    ``history``: per-step arrays of the environment's info values (``time_s``, ``theta``, ``phi``,
    ``current``, ``control_current``, ``length``, ``deflection`` ``(n, 2)``, ``offset`` ``(n, 2)``,
    ``impulse`` ``(n, 3)``); ``spec`` the task as the episode ran it (``EnvConfig.task_spec``: its
    system is the environment's).

    * ``J_theta``, ``J_phi``, ``J_phi_theta`` -- Eqs. 43-45 over the episode
      (:func:`tether_env.sim.analysis.cost_integral`: trapezoid in ``w t``);
    * ``J_I`` -- Eq. 46 of the control current (what a controller adds), ``J_I_total`` --
      of the current that flows (the mission current included; equal without one);
    * ``max_angle_deg``, ``final_angle_deg`` -- the largest ``|theta|, |phi|``, throughout and at the end;
    * ``max_deflection_m``, ``final_length_m``;
    * ``time_to_target_rad`` -- the first sample of :meth:`SuccessCriterion.arrival_mask` (the
      length within the tolerance with the limits held until then); if never, the time budget
      (``reach_by_rad``, else the duration) or the episode's end if later: a censored time, so
      that an episode that fails early never looks faster;
    * ``drag_impulse_Ns`` -- the along-track impulse of the Lorentz force against the orbital
      motion, ``-int F_y dt`` (the deorbit effect);
    * ``offset_rms_m``, ``offset_max_m``, ``offset_saturated_frac`` -- the attachment offset's use
      (the fraction of samples with a component at 0.999 of the limit or beyond), when the history
      has the ``offset``;
    * ``success`` -- :meth:`SuccessCriterion.evaluate` (with ``success_reason`` when it fails).
    """
    crit = spec.success
    omega = spec.tether.orbit_rate
    tau = np.asarray(history["time_s"], dtype=float) * omega
    th = np.asarray(history["theta"], dtype=float)
    ph = np.asarray(history["phi"], dtype=float)
    total = np.asarray(history["current"], dtype=float)
    control = np.asarray(history["control_current"], dtype=float) if "control_current" in history else total
    length = np.asarray(history["length"], dtype=float)
    defl = np.asarray(history["deflection"], dtype=float).reshape(len(tau), 2)
    arrived = crit.arrival_mask({"theta": th, "phi": ph, "deflection": defl, "length": length}, spec.target_length)
    impulse = np.asarray(history["impulse"], dtype=float).reshape(len(tau), 3)
    ok, why = crit.evaluate(history, spec.target_length, omega, terminated)
    budget = float(crit.reach_by_rad if crit.reach_by_rad is not None else spec.duration)
    offset_limit = spec.tether.offset_limit
    out = {"J_theta": cost_integral(th, tau), "J_phi": cost_integral(ph, tau),
           "J_I": cost_integral(control, tau), "J_I_total": cost_integral(total, tau),
           "max_angle_deg": float(np.degrees(max(np.abs(th).max(), np.abs(ph).max()))),
           "final_angle_deg": float(np.degrees(max(abs(th[-1]), abs(ph[-1])))),
           "max_deflection_m": float(np.hypot(defl[:, 0], defl[:, 1]).max()), "final_length_m": float(length[-1]),
           "time_to_target_rad": float(tau[np.argmax(arrived)]) if arrived.any() else max(float(tau[-1]), budget),
           "drag_impulse_Ns": float(-(impulse[-1, 1] - impulse[0, 1])), "success": bool(ok)}
    if "offset" in history:  # a recorded environment episode (a solver's history has no attachment point)
        offset = np.asarray(history["offset"], dtype=float).reshape(len(tau), 2)
        out.update({"offset_rms_m": float(np.sqrt(np.mean(np.sum(offset ** 2, axis=1)))),
                    "offset_max_m": float(np.max(np.abs(offset))),
                    "offset_saturated_frac": float(np.mean(np.any(np.abs(offset) >= 0.999 * offset_limit, axis=1)))})
    out["J_phi_theta"] = out["J_theta"] + out["J_phi"]
    if not ok:
        out["success_reason"] = why
    return out
