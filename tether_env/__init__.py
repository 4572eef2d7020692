"""tether_env: flexible electrodynamic space-tether dynamics and control.

Simulators (rigid rod, Eqs. 1-5; flexible continuum, Eqs. 15-19) share one API::

    from tether_env import make_simulator, InitialConditions
    sim = make_simulator("flexible", initial=InitialConditions.from_degrees(phi_deg=10.0))
    sim.advance(600.0, current=0.5)
    print(sim.measure().phi)

The Gymnasium environment is ``gym.make("TetherLibration-v0", **kwargs)``
(:class:`tether_env.env.TetherLibrationEnv`); its tasks are in :mod:`tether_env.tasks`.
"""
from __future__ import annotations

import gymnasium as _gym

from .params import (
    DEFAULT_CONTROL_DT,
    InitialConditions,
    KernelParams,
    NumericsParams,
    TetherParams,
    default_time_step,
    kernel_params,
    stable_time_step_limit,
)
from .simulation import MODELS, Controls, Measurements, RunStatus, SimulationError, Simulator
from .tasks import TASKS, MissionGains, Task, task, task_names

__version__ = "0.1.0"

ENV_ID = "TetherLibration-v0"
if ENV_ID not in _gym.registry:
    # No max_episode_steps: the environment truncates itself after ``duration`` rad of orbit,
    # whatever the duration and control_dt passed to gym.make (a step limit fixed here would
    # cut a longer episode short without saying so).
    _gym.register(id=ENV_ID, entry_point="tether_env.env:TetherLibrationEnv",
                  vector_entry_point="tether_env.vector:TetherLibrationVectorEnv")


def make_sb3_vec(num_envs: int, **kwargs):
    """A Stable-Baselines3 ``VecEnv`` of ``num_envs`` batched copies (:func:`tether_env.vector.make_sb3_vec`)."""
    from .vector import make_sb3_vec as _make

    return _make(num_envs, **kwargs)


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
    "DEFAULT_CONTROL_DT", "ENV_ID", "InitialConditions", "KernelParams", "NumericsParams", "TetherParams",
    "default_time_step", "kernel_params", "stable_time_step_limit", "Controls", "Measurements", "RunStatus",
    "SimulationError", "Simulator", "make_simulator", "make_sb3_vec", "MODELS", "TASKS", "MissionGains", "Task", "task",
    "task_names",
]
