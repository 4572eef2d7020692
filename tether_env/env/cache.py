"""The numba cache, built once in a parent process so that workers load the kernels instead of compiling."""
from __future__ import annotations

import numpy as np

from ..sim.rigid import RigidSimulator
from .libration import TetherLibrationEnv
from .vector import TetherLibrationVectorEnv


def prebuild_cache() -> None:
    """Compile (or load) every kernel of the package once, so that workers find them in the cache."""
    for model in ("flexible", "rigid"):
        env = TetherLibrationEnv(model=model, control_dt=1.0, duration=0.01)
        env.reset(seed=0)
        env.step(np.zeros(env.action_space.shape, dtype=np.float32))
    RigidSimulator().advance(1.0)
    venv = TetherLibrationVectorEnv(num_envs=2, control_dt=1.0, duration=0.01)
    venv.reset(seed=0)
    venv.step(np.zeros(venv.action_space.shape, dtype=np.float32))
