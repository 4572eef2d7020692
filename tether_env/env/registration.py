"""The environment's id and its Gymnasium registration."""
from __future__ import annotations

import gymnasium as gym

ENV_ID = "TetherLibration-v0"


def register() -> None:
    """Register :data:`ENV_ID` with Gymnasium (once).

    No ``max_episode_steps``: the environment truncates itself after ``duration`` rad of orbit,
    whatever the duration and ``control_dt`` passed to ``gym.make`` (a step limit fixed here would
    cut a longer episode short without saying so).
    """
    if ENV_ID not in gym.registry:
        gym.register(id=ENV_ID, entry_point="tether_env.env.libration:TetherLibrationEnv",
                     vector_entry_point="tether_env.env.vector:TetherLibrationVectorEnv")
