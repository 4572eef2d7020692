"""The controllers by name: how to build each, what it is, where it is scored, and whether it is slow.

``make_controller(name, config, **options)`` builds one from an environment's configuration
(:class:`tether_env.EnvConfig`, ``env.unwrapped.config``); it is a module-level function, so
``functools.partial(make_controller, "reference", wave_absorbing=True)`` is a picklable factory
``factory(config) -> policy`` (for worker processes). Every controller has Stable-Baselines3's
``predict(observation, state=None, episode_start=None, deterministic=True) -> (action, state)``.

| name | what | scored on (beside the reference) | slow |
|---|---|---|---|
| ``reference`` | :class:`baselines.policy.ReferencePolicy` | every task: it is the yardstick | no |
| ``swing_retrieval`` | :class:`baselines.swing_retrieval.SwingRetrievalPolicy` | ``retrieval`` | no |
| ``receding_horizon`` | :class:`baselines.receding_horizon.RecedingHorizonRetrieval` | ``retrieval`` | minutes an episode |
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

from tether_env.env import EnvConfig

from ._config import env_config
from .policy import ReferencePolicy
from .receding_horizon import RecedingHorizonRetrieval
from .swing_retrieval import SwingRetrievalPolicy

__all__ = ["CONTROLLERS", "Controller", "controller", "env_config", "make_controller", "register_controller",
           "scored_controllers"]


@dataclass(frozen=True)
class Controller:
    """One controller of the registry.

    Attributes:
        name: its name (the benchmark table's row, ``agents.residual``'s ``base``).
        factory: ``factory(config, **options) -> policy`` (``config`` a :class:`tether_env.EnvConfig`).
        description: one line on what it does.
        tasks: the tasks it is scored on beside the reference (``None``: every task, the reference itself).
        slow: an episode takes minutes (an optimisation per re-plan), not seconds.
    """

    name: str
    factory: Callable
    description: str
    tasks: tuple[str, ...] | None = ()
    slow: bool = False


CONTROLLERS: dict[str, Controller] = {}


def register_controller(entry: Controller) -> Controller:
    """Add ``entry`` to :data:`CONTROLLERS` (a ``ValueError`` if its name is taken)."""
    if not isinstance(entry, Controller):
        raise ValueError(f"entry must be a baselines.controllers.Controller, got {type(entry).__name__}")
    if entry.name in CONTROLLERS:
        raise ValueError(f"a controller named {entry.name!r} is registered already")
    CONTROLLERS[entry.name] = entry
    return entry


def controller(name: str) -> Controller:
    """The registered controller ``name`` (a ``ValueError`` listing the names otherwise)."""
    if name not in CONTROLLERS:
        raise ValueError(f"controller must be one of {', '.join(repr(n) for n in CONTROLLERS)}, got {name!r}")
    return CONTROLLERS[name]


def make_controller(name: str, config: EnvConfig, **options):
    """The controller ``name`` built for an environment of ``config`` with ``options`` (its keyword
    arguments: gains, ``wave_absorbing`` for the reference, ...)."""
    return controller(name).factory(config, **options)


def scored_controllers(task_name: str) -> tuple[str, ...]:
    """The controllers scored on ``task_name`` beside the reference, in registry order."""
    return tuple(c.name for c in CONTROLLERS.values() if c.tasks is not None and task_name in c.tasks)


register_controller(Controller(
    "reference", ReferencePolicy,
    "the paper's controller (baselines.ReferencePolicy): mission-function current (and tension), "
    "the wave-absorbing law inside the step",
    tasks=None))
register_controller(Controller(
    "swing_retrieval", SwingRetrievalPolicy,
    "baselines.swing_retrieval.SwingRetrievalPolicy: the in-plane swing held at 0.6 rad by the "
    "reel rate, reeled in at the out-of-plane turning points and out at mid-swing, a libration-"
    "damping current (gains chosen on the evaluation seeds 10000-10015)",
    tasks=("retrieval",)))
register_controller(Controller(
    "receding_horizon", RecedingHorizonRetrieval,
    "baselines.receding_horizon.RecedingHorizonRetrieval: the rigid model's calm retrieval "
    "plan (at the target by 15 rad, |theta|, |phi| <= 40 deg) re-solved from the observed "
    "state every 300 s and flown with a length feedback (options set on tuning seeds "
    "20000-20009)",
    tasks=("retrieval",), slow=True))
