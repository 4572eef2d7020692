"""A hand-written controller to put on the leaderboard: full current against the out-of-plane swing.

The Lorentz force on a straight tether gives the out-of-plane libration the generalized force
``Q_phi = (I l^2 / 2)(B_y cos theta - B_x sin theta)`` (Eq. 13 with its sign corrected), so a
current of sign ``-sign(phi' (B_y cos theta - B_x sin theta))`` always takes energy out of the
swing. This law applies a fixed share of the current limit that way (the whole limit excites the
tether's transverse waves until the bow passes 2 km), and nothing when the swing is small (``phi``
and ``phi'`` in a dead band), to save current.

Score it on a task with one command::

    python -m agents.evaluate --task stationkeeping --episodes 50 --policy bang_bang=examples.bang_bang_current:factory

The factory receives the environment's configuration (:class:`tether_env.EnvConfig`) and returns
a callable from the observation to the action; an object with SB3's ``predict`` works as well.
"""
from __future__ import annotations

import math

import numpy as np

from tether_env import EnvConfig

DEAD_BAND_RAD = math.radians(0.5)  # below this swing amplitude the current is off
CURRENT_FRACTION = 0.6  # the share of the current limit applied


def factory(config: EnvConfig, dead_band_rad: float = DEAD_BAND_RAD, current_fraction: float = CURRENT_FRACTION):
    """The bang-bang law for ``config``: a function ``observation -> action``."""
    if "current" not in config.action_names:
        raise ValueError(f"the bang-bang current law needs the 'current' actuator; this environment's actions are "
                         f"{config.action_names}")
    codec = config.codec
    channel = config.action_names.index("current")
    omega = config.tether.orbit_rate

    def act(observation):
        m = codec.decode(observation)
        action = np.zeros(len(config.action_names), dtype=np.float32)
        swing = math.hypot(m["phi"], m["phi_rate"] / (2.0 * omega))  # amplitude of phi'' + 4 w^2 phi = 0
        if swing > dead_band_rad:
            lever = m["field_y"] * math.cos(m["theta"]) - m["field_x"] * math.sin(m["theta"])
            action[channel] = -math.copysign(current_fraction, m["phi_rate"] * lever)
        return action

    return act
