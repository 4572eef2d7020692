"""The two models by name, and the one way to build either."""
from __future__ import annotations

from .flexible import FlexibleSimulator
from .params import InitialConditions, NumericsParams, TetherParams
from .rigid import RigidSimulator
from .simulation import Simulator

SIMULATORS = {"flexible": FlexibleSimulator, "rigid": RigidSimulator}  # continuum (default) and rigid rod
MODELS = tuple(SIMULATORS)


def make_simulator(model: str = "flexible", tether: TetherParams | None = None,
                   numerics: NumericsParams | None = None, initial: InitialConditions | None = None) -> Simulator:
    """Build a simulator: ``model`` is ``"flexible"`` (continuum, default) or ``"rigid"``."""
    if model not in SIMULATORS:
        raise ValueError(f"model must be one of {MODELS}, got {model!r}")
    return SIMULATORS[model](tether, numerics, initial)
