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

    @property
    def target_length(self) -> float:
        """Target deployed natural length [m]."""
        return self.target_length_ratio * self.tether.full_length

    def replace(self, **changes) -> "Task":
        return replace(self, **changes)


def _deg(theta=0.0, theta_rate=0.0, phi=0.0, phi_rate=0.0, lam=1.0, lam_rate=0.0):
    return InitialConditions.from_degrees(theta, theta_rate, phi, phi_rate, lam, lam_rate)


def _table1(name, description, initial, target_length_ratio, k1, k2, k3, k4, k5) -> Task:
    """A Table 1 task: the default system, 20 rad, the law's target equal to the task's."""
    gains = MissionGains(k1, k2, k3, k4, k5, target_length_ratio)
    return Task(name, description, TetherParams(), NumericsParams(), initial, target_length_ratio, 20.0, gains)


def _registry() -> dict[str, Task]:
    base = TetherParams()
    dep_rate = 15.0 / (base.full_length * base.orbit_rate)  # 15 m/s as lambda'
    tasks = [
        _table1("case1", "Current control of librations, rigid model, inclination sweep (Figs. 3-4)",
                _deg(10.0, 0.0, 10.0, 0.0, 1.0, 0.0), 1.0, 0.0, 0.0, 0.0, 0.0, 2e9),
        _table1("stationkeeping", "Stationkeeping with current and wave-absorbing control, Case 2 (Figs. 8-11)",
                _deg(0.0, 0.0, 10.0, 0.0, 1.0, 0.0), 1.0, 0.0, 0.0, 0.0, 0.0, 2e9),
        _table1("deployment", "Deployment 0.4 km -> 20 km with tension, current and wave absorption (Figs. 12-15)",
                _deg(0.0, 0.0, 30.0, 0.0, 0.02, dep_rate), 1.0, 1.0, 0.0, 4.0, 0.5, 2e9),
        _table1("retrieval", "Retrieval 20 km -> 0.4 km with tension, current and wave absorption (Figs. 16-18)",
                _deg(0.0, 0.0, 15.0, 0.0, 1.0, 0.0), 0.02, 0.95, 1.5, 3.0, 2.5, 2e9),
    ]
    return {t.name: t for t in tasks}


TASKS: dict[str, Task] = _registry()
ALIASES = {"case2": "stationkeeping"}  # the paper's name for the stationkeeping case


def task_names() -> tuple[str, ...]:
    """The registered task names (aliases excluded)."""
    return tuple(TASKS)


def task(name: str) -> Task:
    """The registered :class:`Task` called ``name`` (or an alias: ``"case2"``)."""
    try:
        return TASKS[ALIASES.get(name, name)]
    except (KeyError, TypeError):
        allowed = ", ".join(repr(n) for n in (*TASKS, *ALIASES))
        raise ValueError(f"task must be one of {allowed}, got {name!r}") from None


__all__ = ["ALIASES", "InitialSpread", "MissionGains", "TASKS", "Task", "task", "task_names"]
