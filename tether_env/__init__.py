"""tether_env: flexible electrodynamic space-tether dynamics and control.

Simulators (rigid rod, Eqs. 1-5; flexible continuum, Eqs. 15-19) share one API::

    from tether_env import make_simulator, InitialConditions
    sim = make_simulator("flexible", initial=InitialConditions.from_degrees(phi_deg=10.0))
    sim.advance(600.0, current=0.5)
    print(sim.measure().phi)
"""
from __future__ import annotations

from .params import (
    PRESETS,
    InitialConditions,
    KernelParams,
    NumericsParams,
    Preset,
    TetherParams,
    default_time_step,
    kernel_params,
    preset,
    stable_time_step_limit,
)
from .simulation import Controls, Measurements, RunStatus, SimulationError, Simulator

__version__ = "0.1.0"

# Gymnasium registration (the environment module is imported lazily by gymnasium.make).
import math as _math

import gymnasium as _gym

if "TetherLibration-v0" not in _gym.registry:
    # 20 rad of orbit (w t) at the default control_dt = 1 s; equals tether_env.env.episode_steps().
    _gym.register(id="TetherLibration-v0", entry_point="tether_env.env:TetherLibrationEnv",
                  max_episode_steps=int(_math.ceil(20.0 / (TetherParams().orbit_rate * 1.0) - 1e-9)))

MODELS = ("flexible", "rigid")


def make_simulator(model: str = "flexible", tether: TetherParams | None = None,
                   numerics: NumericsParams | None = None, initial: InitialConditions | None = None) -> Simulator:
    """Build a simulator: ``model`` is ``"flexible"`` (continuum, default) or ``"rigid"``."""
    if model == "flexible":
        from .flexible import FlexibleSimulator

        return FlexibleSimulator(tether, numerics, initial)
    if model == "rigid":
        from .rigid import RigidSimulator

        return RigidSimulator(tether, numerics, initial)
    raise ValueError(f"model must be one of {MODELS}, got {model!r}")


__all__ = [
    "PRESETS", "InitialConditions", "KernelParams", "NumericsParams", "Preset", "TetherParams",
    "default_time_step", "kernel_params", "preset", "stable_time_step_limit", "Controls", "Measurements",
    "RunStatus", "SimulationError", "Simulator", "make_simulator", "MODELS",
]
