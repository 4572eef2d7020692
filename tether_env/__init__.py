"""tether_env: flexible electrodynamic space-tether dynamics and control.

Simulators (rigid rod, Eqs. 1-5; flexible continuum, Eqs. 15-19) share one API::

    from tether_env import make_simulator, InitialConditions
    sim = make_simulator("flexible", initial=InitialConditions.from_degrees(phi_deg=10.0))
    sim.advance(600.0, current=0.5)
    print(sim.measure().phi)

The Gymnasium environment is ``gym.make(tether_env.ENV_ID, **kwargs)``
(:class:`tether_env.env.TetherLibrationEnv`); its tasks are in :mod:`tether_env.tasks`. The
layers, from the bottom: :mod:`.core` (numba kernels), :mod:`.sim` (the simulator API),
:mod:`.tasks`, :mod:`.env`, :mod:`.benchmark` (the harness that scores any policy).
"""
from __future__ import annotations

from . import _deprecated
from .env import ENV_ID, EnvConfig, make_env, make_sb3_vec
from .sim.models import MODELS, make_simulator
from .sim import analysis
from .sim.params import (
    DEFAULT_CONTROL_DT, InitialConditions, KernelParams, NumericsParams, TetherParams, default_time_step,
    kernel_params, stable_time_step_limit,
)
from .sim.simulation import Controls, Measurements, RunStatus, SimulationError, Simulator
from .tasks import TASKS, MissionGains, Task, task, task_names

__version__ = "0.1.0"
_deprecated.install()

__all__ = [
    "DEFAULT_CONTROL_DT", "ENV_ID", "EnvConfig", "InitialConditions", "KernelParams", "NumericsParams",
    "TetherParams", "default_time_step", "kernel_params", "stable_time_step_limit", "Controls", "Measurements",
    "RunStatus", "SimulationError", "Simulator", "make_env", "make_simulator", "make_sb3_vec", "MODELS", "TASKS",
    "MissionGains", "Task", "analysis", "task", "task_names",
]
