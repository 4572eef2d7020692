"""The task registry: every scenario of the paper's Table 1 in one place.

A :class:`Task` says what the system is (parameters and discretization), where an episode starts
(the Table 1 initial state and the spread an environment adds to it), what it aims at (target
length, duration) and which gains the paper's reference controller uses there. The environment
(``TetherLibration-v0``, kwarg ``task``), the reference policy, the paper's reproduction and the
agents' benchmark all look tasks up here by name.

| task | paper | initial ``{theta, theta', phi, phi', lambda, lambda'}`` | target | gains ``k1..k5`` |
|---|---|---|---|---|
| ``case1`` | Case 1, Figs. 3-4 | {10 deg, 0, 10 deg, 0, 1, 0} | 20 km | 0, 0, 0, 0, 2e9 |
| ``stationkeeping`` (``case2``) | Case 2, Figs. 8-11 | {0, 0, 10 deg, 0, 1, 0} | 20 km | 0, 0, 0, 0, 2e9 |
| ``deployment`` | Case 3, Figs. 12-15 | {0, 0, 30 deg, 0, 0.02, 15 m/s} | 20 km | 1, 0, 4, 0.5, 2e9 |
| ``retrieval`` | Case 3, Figs. 16-18 | {0, 0, 15 deg, 0, 1, 0} | 0.4 km | 0.95, 1.5, 3, 2.5, 2e9 |

All run 20 rad of orbit (``w t``) by default; the system is Table 1's (20 km, 200 kg, 1 kg/km,
EA = 40 kN, 6600 km orbit at 51.2 deg, 45 elements).
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace

import numpy as np

from .params import InitialConditions, NumericsParams, TetherParams, param, validate_fields


@dataclass(frozen=True)
class MissionGains:
    """Gains ``k1..k5`` of the mission-function law (Eqs. 24-27) and its target length ratio ``lam_c``.

    ``k4 = 0`` means no tension control (the reel is locked); see
    :mod:`baselines.mission_function` for the law itself.
    """

    k1: float = param(0.0, "length error gain", 0.0, None)
    k2: float = param(0.0, "weight of the libration energy's length dependence", 0.0, None)
    k3: float = param(0.0, "length-rate damping gain", 0.0, None)
    k4: float = param(0.0, "length-rate weight (0: reel locked, no tension control)", 0.0, None)
    k5: float = param(0.0, "current gain", 0.0, None)
    target_length_ratio: float = param(1.0, "``lam_c``, the target length over ``L_f``", 0.0, 1.0, low_open=True)

    def __post_init__(self):
        validate_fields(self)

    @property
    def tension_control(self) -> bool:
        """Whether the law commands the tension (``k4 > 0``); otherwise the reel is locked."""
        return self.k4 > 0.0

    def replace(self, **changes) -> "MissionGains":
        return replace(self, **changes)


@dataclass(frozen=True)
class InitialSpread:
    """Uniform noise an environment adds to a task's initial state at every reset."""

    theta_range_deg: float = param(2.0, "reset noise on ``theta`` (uniform, +-)", 0.0, 45.0, unit="deg")
    phi_range_deg: float = param(2.0, "reset noise on ``phi`` (uniform, +-)", 0.0, 45.0, unit="deg")
    rate_range: float = param(1e-5, "reset noise on both libration rates (uniform, +-)", 0.0, 1e-2, unit="rad/s")
    length_range_m: float = param(0.0, "reset noise on the length (uniform, +-)", 0.0, 5000.0, unit="m")

    def __post_init__(self):
        validate_fields(self)


@dataclass(frozen=True)
class SuccessCriterion:
    """What an episode of a task must achieve; every condition given must hold.

    An episode that ends early (termination: divergence, tumbling, persistent slack, deflection
    beyond ``max_deflection``) never succeeds.
    """

    length_tolerance_m: float | None = param(None, "the deployed length within this of the target", 0.0, None,
                                             optional=True, unit="m")
    reach_by_rad: float | None = param(None, "...by this time (``w t``); ``None``: at the end of the episode", 0.0,
                                       None, optional=True, unit="rad")
    max_angle_deg: float | None = param(None, "``|theta|`` and ``|phi|`` at most this throughout", 0.0, 90.0,
                                        optional=True, unit="deg")
    final_angle_deg: float | None = param(None, "``|theta|`` and ``|phi|`` at most this at the end", 0.0, 90.0,
                                          optional=True, unit="deg")
    max_deflection_m: float | None = param(None, "the midpoint's distance from the chord at most this throughout",
                                           0.0, None, optional=True, unit="m")

    def __post_init__(self):
        validate_fields(self)

    def evaluate(self, history: dict, target_length: float, omega: float, terminated: bool) -> tuple[bool, str]:
        """``(success, why not)`` of one episode; ``history`` holds per-step arrays of the environment's
        info values ``time_s``, ``theta``, ``phi``, ``length`` [SI] and ``deflection`` (``(n, 2)`` m)."""
        if terminated:
            return False, "the episode ended early"
        tau = np.asarray(history["time_s"], dtype=float) * omega
        th = np.degrees(np.abs(np.asarray(history["theta"], dtype=float)))
        ph = np.degrees(np.abs(np.asarray(history["phi"], dtype=float)))
        if self.max_angle_deg is not None and max(th.max(), ph.max()) > self.max_angle_deg:
            return False, f"a libration angle beyond {self.max_angle_deg:g} deg"
        if self.final_angle_deg is not None and max(th[-1], ph[-1]) > self.final_angle_deg:
            return False, f"a final libration angle beyond {self.final_angle_deg:g} deg"
        if self.max_deflection_m is not None:
            d = np.asarray(history["deflection"], dtype=float).reshape(len(tau), 2)
            if np.hypot(d[:, 0], d[:, 1]).max() > self.max_deflection_m:
                return False, f"a midpoint deflection beyond {self.max_deflection_m:g} m"
        if self.length_tolerance_m is not None:
            err = np.abs(np.asarray(history["length"], dtype=float) - target_length)
            if self.reach_by_rad is None:
                if err[-1] > self.length_tolerance_m:
                    return False, f"the final length is more than {self.length_tolerance_m:g} m from the target"
            elif not np.any((err <= self.length_tolerance_m) & (tau <= self.reach_by_rad + 1e-12)):
                return False, (f"the length did not come within {self.length_tolerance_m:g} m of the target by "
                               f"w t = {self.reach_by_rad:g} rad")
        return True, ""


@dataclass(frozen=True)
class Task:
    """One scenario: system, initial state and its spread, target, duration, reference gains.

    Attributes:
        name: the registry key.
        description: one line, with the paper's figures.
        tether, numerics: the system and its discretization.
        initial: the nominal initial state (Table 1).
        target_length_ratio: target deployed length over ``L_f``.
        duration: episode length in ``w t`` [rad].
        reference_gains: the Table 1 gains of the reference law (:class:`MissionGains`).
        spread: the reset noise an environment adds to ``initial`` (:class:`InitialSpread`).
        benchmark: the environment kwargs the benchmark scores the task with (``None``: not a
            benchmark task); :func:`make_env` applies them.
        success: the :class:`SuccessCriterion`.
        primary_metric: the metric the task ranks policies by (see :func:`episode_metrics`).
        maximize: whether a larger primary metric is better.
        rationale: why the task's numbers are what they are.
    """

    name: str
    description: str
    tether: TetherParams
    numerics: NumericsParams
    initial: InitialConditions
    target_length_ratio: float
    duration: float
    reference_gains: MissionGains
    spread: InitialSpread = field(default_factory=InitialSpread)
    benchmark: dict | None = None
    success: SuccessCriterion = field(default_factory=SuccessCriterion)
    primary_metric: str = "J_phi_theta"
    maximize: bool = False
    rationale: str = ""

    @property
    def target_length(self) -> float:
        """Target deployed natural length [m]."""
        return self.target_length_ratio * self.tether.full_length

    def env_kwargs(self, **overrides) -> dict:
        """The benchmark's environment kwargs for this task (``task`` included), updated by ``overrides``."""
        if self.benchmark is None:
            raise ValueError(f"task {self.name!r} is not a benchmark task; benchmark tasks: {', '.join(benchmark_tasks())}")
        return {"task": self.name, **self.benchmark, **overrides}

    def replace(self, **changes) -> "Task":
        return replace(self, **changes)


def _deg(theta=0.0, theta_rate=0.0, phi=0.0, phi_rate=0.0, lam=1.0, lam_rate=0.0):
    return InitialConditions.from_degrees(theta, theta_rate, phi, phi_rate, lam, lam_rate)


def _table1(name, description, initial, target_length_ratio, k1, k2, k3, k4, k5, **extra) -> Task:
    """A Table 1 task: the default system, 20 rad, the law's target equal to the task's."""
    gains = MissionGains(k1, k2, k3, k4, k5, target_length_ratio)
    duration = extra.pop("duration", 20.0)
    return Task(name, description, TetherParams(), NumericsParams(), initial, target_length_ratio, duration, gains,
                **extra)


# The benchmark's two time scales: the agent sets current (and tension) every control interval
# while the wave-absorbing law moves the attachment point every second inside it. Holding the
# current 60 s loses essentially nothing against 1 s, for the paper's law and for the optimum
# alike (0.2 % for the reference on Case 2, baselines/optimal.py), and 60 s matches the
# 3081 s libration period with 50 decisions a period.
_SLOW = {"control_dt": 60.0, "attachment_law": "wave_absorbing", "actuators": ("current",)}
# the deployer tension needs a faster loop than the current (the length moves at up to 20 m/s)
_REEL = {"control_dt": 10.0, "attachment_law": "wave_absorbing", "actuators": ("current", "tension")}
ROBUST_RANDOMIZATION = {"axial_stiffness": 0.2, "subsatellite_mass": 0.2, "linear_density": 0.2,
                        "dipole_tilt_deg": 5.0, "dipole_right_ascension_deg": 180.0, "node_deg": 180.0}


def _registry() -> dict[str, Task]:
    base = TetherParams()
    dep_rate = 15.0 / (base.full_length * base.orbit_rate)  # 15 m/s as lambda'
    tasks = [
        _table1("case1", "Current control of librations, rigid model, inclination sweep (Figs. 3-4)",
                _deg(10.0, 0.0, 10.0, 0.0, 1.0, 0.0), 1.0, 0.0, 0.0, 0.0, 0.0, 2e9),
        _table1("stationkeeping", "Stationkeeping with current and wave-absorbing control, Case 2 (Figs. 8-11)",
                _deg(0.0, 0.0, 10.0, 0.0, 1.0, 0.0), 1.0, 0.0, 0.0, 0.0, 0.0, 2e9,
                benchmark=_SLOW, success=SuccessCriterion(max_angle_deg=20.0, final_angle_deg=2.0,
                                                          max_deflection_m=1000.0),
                rationale="Case 2 of Table 1 with the reel locked; the libration of 10 +- 2 deg out of plane "
                          "must be damped (final angles within 2 deg: the reference ends below 0.1 deg) without "
                          "the tether bowing beyond 1 km (wave absorption keeps it below about 200 m)."),
        _table1("deployment", "Deployment 0.4 km -> 20 km with tension, current and wave absorption (Figs. 12-15)",
                _deg(0.0, 0.0, 30.0, 0.0, 0.02, dep_rate), 1.0, 1.0, 0.0, 4.0, 0.5, 2e9,
                benchmark=_REEL, success=SuccessCriterion(length_tolerance_m=400.0, max_angle_deg=60.0,
                                                          max_deflection_m=1000.0),
                rationale="Case 3 deployment; the reference reaches 19.7-20 km in 20 rad, so ending within 2 % "
                          "(400 m) of 20 km is the bar, with librations below 60 deg (the paper's start is 30 deg "
                          "out of plane) and the bow below 1 km."),
        _table1("retrieval", "Retrieval 20 km -> 0.4 km with tension, current and wave absorption (Figs. 16-18)",
                _deg(0.0, 0.0, 15.0, 0.0, 1.0, 0.0), 0.02, 0.95, 1.5, 3.0, 2.5, 2e9,
                benchmark=_REEL, primary_metric="time_to_target_rad",
                success=SuccessCriterion(length_tolerance_m=40.0, reach_by_rad=20.0, max_angle_deg=60.0,
                                         max_deflection_m=1000.0),
                rationale="Case 3 retrieval to the Table 1 target of 0.4 km (within 10 %, 40 m) in 20 rad. The "
                          "rigid model's minimum time with |theta|, |phi| <= 60 deg is 2634 s (3.1 rad) and "
                          "4652 s (5.5 rad) at 30 deg (baselines/optimal.py): 20 rad leaves room for a "
                          "flexible tether whose waves must be absorbed, while the paper's law reaches only "
                          "about 6.8 km in 20 rad."),
        _table1("electrodynamic", "Deorbit with a 1 A mission current: most along-track drag while the libration is damped",
                _deg(0.0, 0.0, 10.0, 0.0, 1.0, 0.0), 1.0, 0.0, 0.0, 0.0, 0.0, 2e9, duration=30.0,
                benchmark={**_SLOW, "mission_current": 1.0, "current_cost_weight": 0.0, "thrust_cost_weight": 1.0},
                primary_metric="drag_impulse_Ns", maximize=True,
                success=SuccessCriterion(max_angle_deg=30.0, final_angle_deg=2.0, max_deflection_m=1000.0),
                rationale="The paper's stated future work: a control current superimposed on a mission current "
                          "(total within 1.75 A). 1 A flows for deorbit; its Lorentz force on the vertical "
                          "tether is a drag of about 0.35 N. More current drags more but the libration "
                          "(10 +- 2 deg out of plane at the start) must also be damped to 2 deg within 30 rad "
                          "(4.8 orbits): the mission current alone leaves about 6 deg. In this model a steady "
                          "current does not pump the libration (measured: a 5 deg start stays below 5.5 deg "
                          "over 60 rad at 1-1.75 A, rigid and flexible, either dipole): the task is the trade "
                          "between drag and damping, not a fight against an instability."),
        _table1("robust_stationkeeping", "Stationkeeping on a randomized system, noisy sensors and a lagging current",
                _deg(0.0, 0.0, 10.0, 0.0, 1.0, 0.0), 1.0, 0.0, 0.0, 0.0, 0.0, 2e9,
                benchmark={**_SLOW, "randomize": ROBUST_RANDOMIZATION, "dipole": "tilted", "obs_noise_scale": 0.01,
                           "actuator_lag_s": 10.0},
                success=SuccessCriterion(max_angle_deg=20.0, final_angle_deg=2.0, max_deflection_m=1000.0),
                rationale="Stationkeeping where the controller cannot know the system: EA, the subsatellite "
                          "mass and the density within +-20 %, the tilted dipole with its tilt +-5 deg and "
                          "its epoch and the node anywhere, 1 % sensor noise on the scaled observation and a "
                          "10 s lag of the current. The reference keeps the nominal model."),
    ]
    return {t.name: t for t in tasks}


TASKS: dict[str, Task] = _registry()
ALIASES = {"case2": "stationkeeping"}  # the paper's name for the stationkeeping case


def task_names() -> tuple[str, ...]:
    """The registered task names (aliases excluded)."""
    return tuple(TASKS)


def benchmark_tasks() -> tuple[str, ...]:
    """The tasks the benchmark scores (those with a benchmark configuration)."""
    return tuple(name for name, t in TASKS.items() if t.benchmark is not None)


def episode_metrics(history: dict, spec: "Task", terminated: bool) -> dict:
    """The metrics of one recorded episode of task ``spec`` (all tasks report all of them).

    ``history``: per-step arrays of the environment's info values (``time_s``, ``theta``, ``phi``,
    ``current``, ``control_current``, ``length``, ``deflection`` ``(n, 2)``, ``impulse`` ``(n, 3)``).

    * ``J_theta``, ``J_phi``, ``J_phi_theta``, ``J_I`` -- Eqs. 43-46 over the episode (trapezoid in
      ``w t``; ``J_I`` of the control current, without a mission current);
    * ``max_angle_deg``, ``final_angle_deg`` -- the largest ``|theta|, |phi|``, throughout and at the end;
    * ``max_deflection_m``, ``final_length_m``;
    * ``time_to_target_rad`` -- first time the length is within the success tolerance of the target
      with the criterion's angle and deflection limits held until then; if never, the time budget (``reach_by_rad``, else the duration) or the episode's end if later:
      a censored time, so that an episode that fails early never looks faster;
    * ``drag_impulse_Ns`` -- the along-track impulse of the Lorentz force against the orbital
      motion, ``-int F_y dt`` (the deorbit effect);
    * ``success`` -- :meth:`SuccessCriterion.evaluate` (with ``success_reason`` when it fails).
    """
    omega = spec.tether.orbit_rate
    tau = np.asarray(history["time_s"], dtype=float) * omega
    th = np.asarray(history["theta"], dtype=float)
    ph = np.asarray(history["phi"], dtype=float)
    cur = np.asarray(history.get("control_current", history["current"]), dtype=float)

    def j(x):
        return 0.5 * float(np.sum(0.5 * (x[1:] ** 2 + x[:-1] ** 2) * np.diff(tau))) if len(tau) > 1 else 0.0

    length = np.asarray(history["length"], dtype=float)
    defl = np.asarray(history["deflection"], dtype=float).reshape(len(tau), 2)
    tol = spec.success.length_tolerance_m
    close = np.abs(length - spec.target_length) <= (tol if tol is not None else 0.0)
    # an arrival counts only while the criterion's limits have held: tumbling short is not retrieving
    broken = np.zeros(len(tau), dtype=bool)
    if spec.success.max_angle_deg is not None:
        broken |= np.degrees(np.maximum(np.abs(th), np.abs(ph))) > spec.success.max_angle_deg
    if spec.success.max_deflection_m is not None:
        broken |= np.hypot(defl[:, 0], defl[:, 1]) > spec.success.max_deflection_m
    close &= ~np.logical_or.accumulate(broken)
    impulse = np.asarray(history["impulse"], dtype=float).reshape(len(tau), 3)
    ok, why = spec.success.evaluate(history, spec.target_length, omega, terminated)
    budget = float(spec.success.reach_by_rad if spec.success.reach_by_rad is not None else spec.duration)
    out = {"J_theta": j(th), "J_phi": j(ph), "J_I": j(cur),
           "max_angle_deg": float(np.degrees(max(np.abs(th).max(), np.abs(ph).max()))),
           "final_angle_deg": float(np.degrees(max(abs(th[-1]), abs(ph[-1])))),
           "max_deflection_m": float(np.hypot(defl[:, 0], defl[:, 1]).max()), "final_length_m": float(length[-1]),
           "time_to_target_rad": float(tau[np.argmax(close)]) if close.any() else max(float(tau[-1]), budget),
           "drag_impulse_Ns": float(-(impulse[-1, 1] - impulse[0, 1])), "success": bool(ok)}
    out["J_phi_theta"] = out["J_theta"] + out["J_phi"]
    if not ok:
        out["success_reason"] = why
    return out


def make_env(name: str, **overrides):
    """``gym.make("TetherLibration-v0", **task(name).env_kwargs(**overrides))``: the benchmark's environment."""
    import gymnasium as gym

    return gym.make("TetherLibration-v0", **task(name).env_kwargs(**overrides))


def task(name: str) -> Task:
    """The registered :class:`Task` called ``name`` (or an alias: ``"case2"``)."""
    try:
        return TASKS[ALIASES.get(name, name)]
    except (KeyError, TypeError):
        allowed = ", ".join(repr(n) for n in (*TASKS, *ALIASES))
        raise ValueError(f"task must be one of {allowed}, got {name!r}") from None


__all__ = ["ALIASES", "InitialSpread", "MissionGains", "SuccessCriterion", "TASKS", "Task", "benchmark_tasks",
           "episode_metrics", "make_env", "task", "task_names"]
