"""The observation and action codec of ``TetherLibration-v0``: one table each, used everywhere.

The environment encodes with these tables (in the compiled step, :mod:`tether_env.core.envstep`),
the reference policy decodes with them (:meth:`Codec.decode`, :meth:`Codec.action_from_controls`),
and the environment's documentation tables are printed from them.

Observation: entry ``k`` is ``meas[source_k] / scale_k`` (clipped to +-1000), where ``meas`` is
the environment's measurement vector and ``scale_k`` a product of named factors (:data:`SCALES`).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..core.continuum import equilibrium_tension
from ..core.envstep import (
    E_COS_PHASE, E_CURRENT, E_SIN_PHASE, E_TARGET, action_from_tension, tension_from_action,
)
from ..core.sensors import (
    M_ANGLE_IN, M_ANGLE_OUT, M_BX, M_BY, M_BZ, M_CHORD, M_LENGTH, M_LENGTH_RATE, M_OFFSET_RATE_Y,
    M_OFFSET_RATE_Z, M_OFFSET_Y, M_OFFSET_Z, M_PHI, M_PHI_RATE, M_RANGE_RATE, M_TENSION, M_THETA, M_THETA_RATE,
)

ANGLE_SCALE = 0.2  # rad, libration angles
ATTACH_ANGLE_SCALE = 0.01  # rad, tether angle at the attachment from the chord
LENGTH_RATE_SCALE = 10.0  # m/s

# Named scale factors: what each one is, as documentation (values come from the configuration).
SCALES = {
    "full_length": "``L_f``",
    "length_rate": f"{LENGTH_RATE_SCALE:g} m/s",
    "tension": "``T_eq(L_f)`` = 17.47 N",
    "current": "1.75 A (``current_limit``)",
    "attach_angle": f"{ATTACH_ANGLE_SCALE:g} rad",
    "offset": "10 m (``offset_limit``)",
    "attachment_speed": "``attachment_speed``",
    "angle": f"{ANGLE_SCALE:g} rad",
    "orbit_rate": "``w``",
    "field": "``mu_m / R^3`` (``field_scale``)",
    "one": "1",
}


@dataclass(frozen=True)
class ObservationEntry:
    """One observation entry: ``meas[source] / prod(scale factors)``."""

    name: str
    source: int  # index into the environment's measurement vector
    scale: tuple[str, ...]  # names of the factors in SCALES, multiplied left to right
    unit: str
    description: str


OBSERVATION = (
    ObservationEntry("length", M_LENGTH, ("full_length",), "m", "deployed natural length ``l``"),
    ObservationEntry("length_rate", M_LENGTH_RATE, ("length_rate",), "m/s", "length rate ``dl/dt`` (pay-out positive)"),
    ObservationEntry("tension", M_TENSION, ("tension",), "N", "tension at the deployer"),
    ObservationEntry("current", E_CURRENT, ("current",), "A", "tether current"),
    ObservationEntry("attach_angle_in", M_ANGLE_IN, ("attach_angle",), "rad",
                     "tether angle at the attachment from the chord, in-plane"),
    ObservationEntry("attach_angle_out", M_ANGLE_OUT, ("attach_angle",), "rad", "same, out-of-plane"),
    ObservationEntry("offset_y", M_OFFSET_Y, ("offset",), "m", "attachment offset ``s_y``"),
    ObservationEntry("offset_z", M_OFFSET_Z, ("offset",), "m", "attachment offset ``s_z``"),
    ObservationEntry("offset_rate_y", M_OFFSET_RATE_Y, ("attachment_speed",), "m/s", "attachment velocity ``v_y``"),
    ObservationEntry("offset_rate_z", M_OFFSET_RATE_Z, ("attachment_speed",), "m/s", "attachment velocity ``v_z``"),
    ObservationEntry("theta", M_THETA, ("angle",), "rad",
                     "in-plane libration angle ``theta`` (subsatellite relative position)"),
    ObservationEntry("phi", M_PHI, ("angle",), "rad", "out-of-plane libration angle ``phi``"),
    ObservationEntry("theta_rate", M_THETA_RATE, ("angle", "orbit_rate"), "rad/s",
                     "``d theta / dt`` (subsatellite relative velocity)"),
    ObservationEntry("phi_rate", M_PHI_RATE, ("angle", "orbit_rate"), "rad/s", "``d phi / dt``"),
    ObservationEntry("field_x", M_BX, ("field",), "T", "magnetic field ``B_x`` at the mother satellite (orbital frame)"),
    ObservationEntry("field_y", M_BY, ("field",), "T", "magnetic field ``B_y``"),
    ObservationEntry("field_z", M_BZ, ("field",), "T", "magnetic field ``B_z``"),
    ObservationEntry("sin_phase", E_SIN_PHASE, ("one",), "-", "orbit phase ``sin(w t)``"),
    ObservationEntry("cos_phase", E_COS_PHASE, ("one",), "-", "orbit phase ``cos(w t)``"),
    ObservationEntry("target_length", E_TARGET, ("full_length",), "m", "target length of the task"),
    ObservationEntry("range", M_CHORD, ("full_length",), "m",
                     "range: distance from the attachment point to the subsatellite"),
    ObservationEntry("range_rate", M_RANGE_RATE, ("length_rate",), "m/s",
                     "range rate (subsatellite relative velocity along the chord)"),
)
OBS_NAMES = tuple(e.name for e in OBSERVATION)
OBS_SIZE = len(OBSERVATION)
RIGID_ZERO_ENTRIES = ("attach_angle_in", "attach_angle_out", "offset_y", "offset_z", "offset_rate_y", "offset_rate_z")


@dataclass(frozen=True)
class ActionChannel:
    """One action channel: which actuator it belongs to and how ``a`` in [-1, 1] maps to a control."""

    name: str
    actuator: str
    control: str
    mapping: str


ACTUATORS = ("current", "tension", "offset")
ACTION_CHANNELS = (
    ActionChannel("current", "current", "tether current ``I`` [A]", "``I = a * current_limit`` (1.75 A)"),
    ActionChannel("tension", "tension", "deployer tension [N]",
                  "``T = T_eq(l) (1 + a)`` for ``a <= 0``, ``T_eq(l) + a (tension_max - T_eq(l))`` for ``a > 0``; "
                  "with ``tension_ratio = R``: ``T = T_eq(l) R^a``"),
    ActionChannel("attach_vy", "offset", "attachment velocity ``v_y`` [m/s]", "``v_y = a * attachment_speed``"),
    ActionChannel("attach_vz", "offset", "attachment velocity ``v_z`` [m/s]", "``v_z = a * attachment_speed``"),
)


def action_channels(actuators) -> tuple[str, ...]:
    """Names of the action channels of the enabled ``actuators``, in the table's order."""
    return tuple(c.name for c in ACTION_CHANNELS if c.actuator in actuators)


class Codec:
    """Encode and decode observations and actions for one environment configuration.

    Args:
        scale_values: value of each named factor of :data:`SCALES`.
        action_names: the enabled action channels (:func:`action_channels`).
        tether: the system (limits, orbit rate, masses).
        attachment_speed: attachment velocity at ``a = 1`` [m/s].
        tension_max: tension at ``a = +1`` [N] (the piecewise-linear map).
        tension_ratio: ``R > 1``, the ratio map ``T = T_eq(l) R^a``; 0: the piecewise-linear map (the
            kernels' convention, :class:`tether_env.core.envstep.EnvKernelConfig`).
    """

    def __init__(self, scale_values: dict[str, float], action_names, tether, attachment_speed: float,
                 tension_max: float, tension_ratio: float = 0.0):
        missing = set(SCALES) - set(scale_values)
        if missing:
            raise ValueError(f"scale_values lacks {sorted(missing)}")
        self.scale_values = dict(scale_values)
        self.action_names = tuple(action_names)
        self.tether = tether
        self.attachment_speed = float(attachment_speed)
        self.tension_max = float(tension_max)
        self.tension_ratio = float(tension_ratio)
        self._factors = [tuple(float(self.scale_values[f]) for f in e.scale) for e in OBSERVATION]
        self._names = OBS_NAMES
        self.index = {name: i for i, name in enumerate(self.action_names)}

    # -- observation ----------------------------------------------------------------------
    def observation_scales(self) -> np.ndarray:
        """The divisor of each entry (float64): the product of its factors, left to right."""
        out = np.empty(OBS_SIZE)
        for k, factors in enumerate(self._factors):
            value = factors[0]
            for f in factors[1:]:
                value = value * f
            out[k] = value
        return out

    @staticmethod
    def observation_sources() -> np.ndarray:
        """Index into the measurement vector of each entry (int64)."""
        return np.array([e.source for e in OBSERVATION], dtype=np.int64)

    def decode(self, obs) -> dict:
        """SI values of one observation vector, keyed by entry name (each factor multiplied in turn)."""
        out = {}
        for k, value in enumerate(np.asarray(obs, dtype=float).tolist()):  # Python floats: fast, same IEEE products
            for f in self._factors[k]:
                value = value * f
            out[self._names[k]] = value
        return out

    # -- action ---------------------------------------------------------------------------
    def equilibrium_tension(self, length: float) -> float:
        """``T_eq(l)`` [N], the neutral point of the tension channel."""
        t = self.tether
        return float(equilibrium_tension(length, t.orbit_rate, t.subsatellite_mass, t.linear_density))

    def tension(self, a: float, length: float) -> float:
        """Deployer tension [N] for the tension channel's action ``a`` at deployed length ``length``."""
        a = min(max(float(a), -1.0), 1.0)
        return float(tension_from_action(a, self.equilibrium_tension(length), self.tension_max,
                                         self.tether.tension_limit, self.tension_ratio))

    def action_from_controls(self, current: float, tension, attachment_velocity, length: float) -> np.ndarray:
        """The action (float32, clipped to [-1, 1]) asking for these controls at deployed length ``length``.

        ``tension=None`` (a locked reel) maps to the neutral action 0: an action cannot lock the reel.
        """
        a = np.zeros(len(self.action_names), dtype=np.float32)
        idx = self.index
        if "current" in idx:
            a[idx["current"]] = current / self.tether.current_limit
        if "tension" in idx and tension is not None:
            teq = self.equilibrium_tension(max(length, 1e-9))
            a[idx["tension"]] = action_from_tension(float(tension), teq, self.tension_max, self.tension_ratio)
        if "attach_vy" in idx:
            a[idx["attach_vy"]] = attachment_velocity[0] / self.attachment_speed
            a[idx["attach_vz"]] = attachment_velocity[1] / self.attachment_speed
        return np.clip(a, -1.0, 1.0)

    # -- documentation --------------------------------------------------------------------
    @staticmethod
    def observation_table() -> str:
        """The Markdown table of the observation entries."""
        rows = ["| index | entry | units | scale |", "|---|---|---|---|"]
        for k, e in enumerate(OBSERVATION):
            scale = " ".join(SCALES[f] for f in e.scale) if len(e.scale) > 1 else SCALES[e.scale[0]]
            rows.append(f"| {k} | {e.description} (``{e.name}``) | {e.unit} | {scale} |")
        return "\n".join(rows)

    @staticmethod
    def action_table() -> str:
        """The Markdown table of the action channels."""
        rows = ["| channel | actuator | physical control | mapping |", "|---|---|---|---|"]
        for c in ACTION_CHANNELS:
            rows.append(f"| ``{c.name}`` | ``\"{c.actuator}\"`` | {c.control} | {c.mapping} |")
        return "\n".join(rows)
