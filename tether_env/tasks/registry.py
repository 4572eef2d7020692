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

from ..sim.params import InitialConditions, NumericsParams, TetherParams, param, validate_fields
from .success import SuccessCriterion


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
        nominal: a task whose benchmark is this one's without its perturbations (the robust
            task's: stationkeeping); the harness scores the reference there too, from the same
            initial states, to measure the perturbations' cost.
        notes: sentences the benchmark's table of the task carries (what its rows mean there).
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
    nominal: str | None = None
    notes: tuple = ()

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
                notes=("zero = the 1 A mission current alone; reference = the mission current plus the "
                       "mission-function current, the total clipped to +-1.75 A (so the reachable total current "
                       "is -0.75..1.75 A)",),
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
                nominal="stationkeeping",
                rationale="Stationkeeping where the controller cannot know the system: EA, the subsatellite "
                          "mass and the density within +-20 %, the tilted dipole with its tilt +-5 deg and "
                          "its epoch and the node anywhere, 1 % sensor noise on the scaled observation and a "
                          "10 s lag of the current. The reference keeps the nominal model."),
    ]
    return {t.name: t for t in tasks}


TASKS: dict[str, Task] = _registry()
ALIASES = {"case2": "stationkeeping"}  # the paper's name for the stationkeeping case
_BUILT_IN = frozenset(TASKS)
DEFAULT_TASK = "stationkeeping"  # the environment's task when none is given


def task_names() -> tuple[str, ...]:
    """The registered task names (aliases excluded)."""
    return tuple(TASKS)


def benchmark_tasks() -> tuple[str, ...]:
    """The tasks the benchmark scores (those with a benchmark configuration)."""
    return tuple(name for name, t in TASKS.items() if t.benchmark is not None)


def register_task(spec: Task) -> Task:
    """Add ``spec`` to the registry (a new name; a ``ValueError`` if it is taken) and return it.

    A registered task is an environment ``task`` at once; with a ``benchmark`` configuration it is
    scored by the harness and listed by :func:`benchmark_tasks`.
    """
    if not isinstance(spec, Task):
        raise ValueError(f"register_task needs a Task, got {spec!r}")
    if spec.name in TASKS or spec.name in ALIASES:
        raise ValueError(f"task name {spec.name!r} is taken; registered: {', '.join(task_names())}")
    TASKS[spec.name] = spec
    return spec


def added_tasks() -> tuple:
    """The tasks added by :func:`register_task` (not built in): what a worker process must register too."""
    return tuple(t for name, t in TASKS.items() if name not in _BUILT_IN)


def ensure_registered(tasks) -> None:
    """Register each of ``tasks`` that this process does not know yet (in a worker: the parent's additions)."""
    for t in tasks:
        if t.name not in TASKS:
            register_task(t)


def unregister_task(name: str) -> None:
    """Remove a task added by :func:`register_task` (the built-in tasks stay)."""
    if name in _BUILT_IN:
        raise ValueError(f"task {name!r} is built in and cannot be removed")
    TASKS.pop(name, None)


def task(name: str) -> Task:
    """The registered :class:`Task` called ``name`` (or an alias: ``"case2"``)."""
    try:
        return TASKS[ALIASES.get(name, name)]
    except (KeyError, TypeError):
        allowed = ", ".join(repr(n) for n in (*TASKS, *ALIASES))
        raise ValueError(f"task must be one of {allowed}, got {name!r}") from None


__all__ = ["ALIASES", "DEFAULT_TASK", "InitialSpread", "MissionGains", "TASKS", "Task", "added_tasks",
           "benchmark_tasks", "ensure_registered", "register_task", "task", "task_names", "unregister_task"]
