"""The paper's reference controller, for the simulators and for ``TetherLibration-v0``.

* :class:`ReferenceController` -- ``controller(measurements) -> tether_env.Controls`` for
  :meth:`tether_env.Simulator.run`: the mission-function law (current, and tension when
  ``k4 > 0``) plus the wave-absorbing law for the attachment point.
* :class:`ReferencePolicy` -- the same laws as a Stable-Baselines3-style policy on the
  environment's observation vector: ``predict(observation, state=None, episode_start=None,
  deterministic=True) -> (action, state)``, accepted by
  ``stable_baselines3.common.evaluation.evaluate_policy``.

Length rate fed to the mission-function law. The rigid model's ``lam'`` is the rate of the
distance to the subsatellite. In the flexible model the deployer is an ideal tension servo, so its
instantaneous reel rate (``Measurements.length_rate``) follows the fast axial waves of the tether
and responds at once to the tension command; feeding it back with the deployment gain
``k3/k4 = 8`` closes a loop through the axial dynamics that goes unstable (measured: the Case 3
deployment goes slack-snap within 150 s and tumbles; differencing the natural length over the
control interval fails the same way). The controller therefore uses, by default, the range rate
of the subsatellite (``Measurements.range_rate``, the rate of the distance from the attachment
point to the subsatellite; observation entry 21 of the environment), which is what the rigid
model's ``lam'`` is; with it the deployment reaches 20 km.
"""
from __future__ import annotations

import dataclasses

import numpy as np

from tether_env.sim.params import TetherParams
from tether_env.sim.simulation import Controls

from ._config import config_of
from .mission_function import MissionFunctionLaw, MissionGains, gains_for
from .wave_absorbing import WaveAbsorbingLaw, eq40_tension


class ReferenceController:
    """Mission-function law + wave-absorbing law on SI :class:`tether_env.Measurements`.

    Args:
        tether: system parameters (limits, orbit).
        gains: :class:`baselines.mission_function.MissionGains`.
        current: command the current with the law (``True``), none (``False``), or a constant
            current [A] (the constant-current runs of Figs. 6-7).
        tension: command the tension (default: when ``k4 > 0``); else the reel is locked.
        wave_absorbing: move the attachment point with Eq. 39.
        wave_gain: ``"schedule"`` (Table 1), ``"c"`` or a constant [m/s].
        bow_correction: the ``asin(F_w / 2 T0)`` term of Eq. 39.
        tension_source: ``T0`` for Eq. 39: ``"auto"`` (the tension command when the tension is
            controlled, else Eq. 40), ``"eq40"``, ``"command"`` or ``"measured"``.
        current_limit, tension_limit, speed_limit: saturations; default the tether's.
        length_rate_source: ``lam'`` for the law: ``"range"`` (default; the subsatellite's
            range rate ``Measurements.range_rate``) or ``"reel"`` (``Measurements.length_rate``,
            the deployer's reel rate; the same thing for the rigid simulator).

    The controller is stateless: the action depends on the present measurements only.
    """

    def __init__(self, tether: TetherParams, gains: MissionGains, current=True, tension: bool | None = None,
                 wave_absorbing: bool = True, wave_gain="schedule", bow_correction: bool = True,
                 tension_source: str = "auto", current_limit: float | None = None,
                 tension_limit: float | None = None, speed_limit: float | None = None,
                 length_rate_source: str = "range"):
        if length_rate_source not in ("range", "reel"):
            raise ValueError(f"length_rate_source must be 'range' or 'reel', got {length_rate_source!r}")
        self.length_rate_source = length_rate_source
        if tension_source not in ("auto", "eq40", "command", "measured"):
            raise ValueError(f"tension_source must be 'auto', 'eq40', 'command' or 'measured', got {tension_source!r}")
        self.tether = tether
        self.gains = gains
        self.constant_current = None
        if not isinstance(current, bool):
            self.constant_current = float(current)
            current = False
        self.mission = MissionFunctionLaw(tether, gains, current_enabled=current, tension_enabled=tension,
                                          current_limit=current_limit, tension_limit=tension_limit)
        if tension_source == "command" and not self.mission.tension_enabled:
            raise ValueError("tension_source='command' needs tension control")
        self.tension_source = tension_source
        self.wave = WaveAbsorbingLaw(tether, wave_gain, bow_correction, speed_limit) if wave_absorbing else None

    def t0(self, m, tension_cmd) -> float:
        """``T0`` of Eq. 39 [N] for measurements ``m`` and this step's tension command."""
        src = self.tension_source
        if src == "auto":
            src = "command" if tension_cmd is not None else "eq40"
        if src == "command":
            return float(tension_cmd)
        if src == "measured":
            return float(m.tension)
        w = self.tether.orbit_rate
        return eq40_tension(m.theta, m.theta_rate / w, m.phi, m.phi_rate / w, m.length, self.tether)

    def reset(self):
        """Nothing to forget (kept for callers that reset controllers between runs)."""

    def length_rate(self, m) -> float:
        """``dl/dt`` [m/s] used by the law (see ``length_rate_source``)."""
        if self.length_rate_source == "reel":
            return float(m.length_rate)
        return float(m.range_rate)

    def __call__(self, m) -> Controls:
        current, tension = self.mission.command(m.theta, m.theta_rate, m.phi, m.phi_rate, m.length,
                                                self.length_rate(m), m.field)
        if self.constant_current is not None:
            current = self.constant_current
        vel = (0.0, 0.0)
        if self.wave is not None:
            vel = self.wave.velocity(m.attachment_angle, current, m.theta, m.phi, m.length, m.field,
                                     self.t0(m, tension))
        return Controls(current=current, tension=tension, attachment_velocity=vel)




# ------------------------------------------------------------------------------------------------
# the environment policy
# ------------------------------------------------------------------------------------------------
WAVE_OPTIONS = ("wave_gain", "bow_correction", "tension_source")  # ReferencePolicy's options of the wave law
# every keyword argument of ReferencePolicy after config: the mission gains, the wave law's, wave_absorbing
REFERENCE_OPTIONS = tuple(f.name for f in dataclasses.fields(MissionGains)) + WAVE_OPTIONS + ("wave_absorbing",)


class ReferencePolicy:
    """The paper's controller on ``TetherLibration-v0`` observations (SB3 ``predict`` interface).

    Args:
        config: the environment's configuration (:class:`tether_env.EnvConfig`, ``env.unwrapped.config``):
            task, model, enabled actuators, limits, codec. An environment (``gym.make``'d, unwrapped, or an
            SB3 VecEnv of them) is still accepted, with a ``DeprecationWarning``.
        wave_absorbing: drive the attachment point with Eq. 39 (when the ``offset`` actuator is on).
        **gain_overrides: ``k1..k5``, ``target_length_ratio`` (default: Table 1 of the task),
            ``wave_gain`` (``"schedule"``, ``"c"`` or m/s), ``bow_correction``, ``tension_source``.

    :meth:`predict` computes the action from the observation alone (no simulator access, no
    memory): the libration angles and rates, the deployed length and its rate, the field and the
    attachment angles, decoded with the environment's scales, go through
    :class:`baselines.mission_function.MissionFunctionLaw` and
    :class:`baselines.wave_absorbing.WaveAbsorbingLaw`; the physical controls are mapped back to
    the action channels (``I = a I_max``, ``T = T_eq(l) (1 + a)``, ``v = a v_att``) and clipped
    to [-1, 1].

    ``lam'`` is the subsatellite's range rate (observation entry 21). The tension channel maps
    ``[-1, 0, 1]`` to ``[0, T_eq(l), tension_max]`` piecewise linearly; commands beyond are clipped.
    With ``k4 = 0`` and the tension channel enabled the policy asks for ``T_eq(l)`` (an action
    cannot lock the reel).
    """

    def __init__(self, config, wave_absorbing: bool = True, **gain_overrides):
        config = config_of(config, "ReferencePolicy")
        self.config = config
        self.codec = config.codec
        self.task = config.task
        self.model = config.model
        self.actuators = config.actuators
        self.action_names = config.action_names
        self.tether: TetherParams = config.tether
        self.observation_space, self.action_space = config.observation_space, config.action_space
        wave_opts = {k: gain_overrides.pop(k) for k in WAVE_OPTIONS if k in gain_overrides}
        gain_overrides.setdefault("target_length_ratio", config.target_length / self.tether.full_length)
        self.gains = gains_for(self.task, **gain_overrides)
        tension_on = "tension" in self.actuators and self.gains.tension_control
        self.controller = ReferenceController(
            self.tether, self.gains, current="current" in self.actuators, tension=tension_on,
            wave_absorbing=wave_absorbing and "offset" in self.actuators and self.model == "flexible",
            wave_gain=wave_opts.get("wave_gain", "schedule"), bow_correction=wave_opts.get("bow_correction", True),
            tension_source=wave_opts.get("tension_source", "auto"), speed_limit=config.attachment_speed,
            length_rate_source="range")

    # -- observation decoding -------------------------------------------------------------
    def decode(self, obs) -> dict:
        """SI sensor values from one observation vector (the environment's codec)."""
        g = self.codec.decode(obs)
        return {
            "length": g["length"], "length_rate": g["length_rate"], "tension": g["tension"], "current": g["current"],
            "attachment_angle": np.array([g["attach_angle_in"], g["attach_angle_out"]]),
            "offset": np.array([g["offset_y"], g["offset_z"]]),
            "theta": g["theta"], "phi": g["phi"], "theta_rate": g["theta_rate"], "phi_rate": g["phi_rate"],
            "field": np.array([g["field_x"], g["field_y"], g["field_z"]]),
            "target_length": g["target_length"], "chord_length": g["range"], "range_rate": g["range_rate"],
        }

    def physical_controls(self, obs) -> Controls:
        """The controls [A, N, m/s] the laws ask for at this observation."""
        return self.controller(_ObsMeasurements(self.decode(obs)))

    def action_from_controls(self, c: Controls, length: float) -> np.ndarray:
        """The action asking for the controls ``c`` at deployed length ``length`` [m] (the codec's inverse)."""
        return self.codec.action_from_controls(c.current, c.tension, c.attachment_velocity, length)

    def predict(self, observation, state=None, episode_start=None, deterministic: bool = True):
        """SB3 interface: ``(action, state)``; ``observation`` of shape ``(obs_dim,)`` or ``(n, obs_dim)``."""
        obs = np.asarray(observation, dtype=float)
        single = obs.ndim == 1
        rows = obs[None, :] if single else obs.reshape(-1, obs.shape[-1])
        out = np.empty((rows.shape[0], len(self.action_names)), dtype=np.float32)
        for k, o in enumerate(rows):
            c = self.physical_controls(o)
            out[k] = self.action_from_controls(c, float(o[0]) * self.tether.full_length)
        return (out[0] if single else out), state

    def __call__(self, observation):
        return self.predict(observation)[0]


class _ObsMeasurements:
    """The decoded observation with the attribute names of :class:`tether_env.Measurements`."""

    __slots__ = ("theta", "phi", "theta_rate", "phi_rate", "length", "length_rate", "tension", "field",
                 "attachment_angle", "time_s", "chord_length", "range_rate")

    def __init__(self, d):
        for k in ("theta", "phi", "theta_rate", "phi_rate", "length", "length_rate", "tension", "field",
                  "attachment_angle"):
            setattr(self, k, d[k])
        self.time_s = 0.0
        self.chord_length = d["chord_length"]
        self.range_rate = d["range_rate"]
