r"""Swing retrieval: a retrieval law that holds the in-plane swing and times the reel to the out-of-plane swing.

A baseline for the ``retrieval`` task (20 km -> 0.4 km in 20 rad), designed on the rigid model
(Eqs. 1-3) and run on observations only, like :class:`baselines.ReferencePolicy`. Three ideas,
each from the rigid equations (``()' = d/d(w t)``, ``lambda = l / L_f``):

1. **Hold the in-plane swing angle.** Reeling in (``lambda' < 0``) drives the tether forward
   through the Coriolis term of Eq. (1), ``theta'' = -2 Gamma_1 (lambda'/lambda)(theta'+1) -
   3 sin theta cos theta`` (``phi' tan phi`` neglected, ``Gamma_1 ~ 1``). The relative reel rate that
   makes it ``theta'' = -k_d theta' - k_p (theta - theta_s)`` is

   ``u_in = -(3 sin theta cos theta - k_d theta' - k_p (theta - theta_s)) / (2 (theta' + 1))``;

   at ``theta = theta_s``, ``theta' = 0`` it is the constant-angle retrieval rate
   ``-(3/4) sin 2 theta_s`` (0.70 per rad at 0.6 rad): the gravity-gradient torque of the swung
   tether removes the angular momentum the reel-in would add.
2. **Reel in at the out-of-plane turning points, out at mid-swing.** Eq. (2),
   ``phi'' = -2 (lambda'/lambda) phi' - Omega^2 phi`` with ``Omega^2 = (theta'+1)^2 + 3 cos^2 theta``,
   changes ``E = Omega^2 phi^2 + phi'^2`` by ``dE/dtau = -4 (lambda'/lambda) phi'^2``: a steady
   reel-in pumps the out-of-plane swing, whose amplitude then grows as ``1/l`` (50 times from
   20 to 0.4 km). With the swing phase ``psi`` (``cos 2 psi = (Omega^2 phi^2 - phi'^2) / E``) the
   rate ``u = u_in (1 + beta cos 2 psi)`` averages to ``u_in`` over a swing while its pumping
   averages to ``u_in E (1/2 - beta/4)``: none at ``beta = 2``. The depth is scaled down below the
   amplitude ``phase_amplitude`` (no phase to follow at rest).
3. **A tension servo on the range rate.** The wanted range rate ``u w l`` (limited to
   ``|u| <= max_rate``, to ``-approach_gain w (l - l_target)`` near the target and to the reel
   speed) is tracked by ``T = T_ff + m k_v (l' - l'_wanted)`` with the feedforward
   ``T_ff = (m2 + m_t/2) l w^2 [(theta'+1)^2 + 3 cos^2 theta cos^2 phi - 1]``: the radial equilibrium
   of Eq. (3) without its out-of-plane centrifugal terms (``phi'^2`` and the ``sin^2 phi`` share of
   ``(theta'+1)^2``). Their omission lowers the tension at mid-swing and raises it at the turning
   points, so it reinforces idea 2 (with the full bracket the law failed on every tuning episode).
   The tension stays above ``tension_floor`` times ``T_eq(l)`` (fading to ``tension_floor_end``
   over the last ``floor_fade_length``): a slack tether cannot be steered.

The current damps the librations: ``I = current_fraction I_max sat(-(Q_theta theta_dot + Q_phi
phi_dot) / (current_saturation |B| w))``, with ``Q_theta, Q_phi`` the generalized Lorentz forces per
unit ``I l^2/2`` of Eqs. 12-13 (sign of Eq. 13 corrected): their power on the librations is
negative.

Length and range rate are the subsatellite's range from the attachment point and its rate
(observation entries 20-21), not the deployed natural length, which a slack flexible tether makes
run ahead of the geometry; the tension channel is encoded at the deployed length, as the
environment decodes it.

What it does (``python -m agents.evaluate --task retrieval``): the gains below were chosen on
tuning seeds 10000-10015 of the flexible model (15 of 16 reach 0.4 km within the limits); the
benchmark table scores it on the held-out seeds.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, fields, replace

import numpy as np

from tether_env.env import EnvConfig
from tether_env.sim.params import param, validate_fields

from ._config import config_of


@dataclass(frozen=True)
class SwingRetrievalGains:
    """Gains of :class:`SwingRetrievalPolicy` (module docstring)."""

    swing_angle: float = param(0.6, "in-plane swing angle held while reeling in, ``theta_s``", 0.0, 1.2,
                               low_open=True, unit="rad")
    angle_gain: float = param(1.0, "``k_p`` on ``theta - theta_s``", 0.0, None)
    rate_gain: float = param(2.0, "``k_d`` on ``theta'``", 0.0, None)
    phase_depth: float = param(2.0, "``beta``, the out-of-plane phase modulation of the reel rate (2: no pumping)",
                               0.0, 4.0)
    phase_amplitude: float = param(0.05, "out-of-plane amplitude below which the modulation is scaled down", 0.0,
                                   None, low_open=True, unit="rad")
    max_rate: float = param(0.65, "largest relative reel rate ``|lambda'/lambda|``", 0.0, None, low_open=True,
                            unit="1/rad")
    rate_scale: float = param(1.0, "factor on the reel rate after its limit (a residual agent's handle)", 0.0, None,
                              low_open=True)
    approach_gain: float = param(5.0, "reel-in speed near the target, per metre to go and per rad", 0.0, None,
                                 low_open=True)
    max_payout_speed: float = param(2.0, "largest pay-out speed asked for", 0.0, None, unit="m/s")
    velocity_gain: float = param(0.01, "``k_v``, tension per unit mass and range-rate error", 0.0, None, unit="1/s")
    tension_floor: float = param(0.4, "least tension, times ``T_eq(l)``", 0.0, 1.0)
    tension_floor_end: float = param(0.15, "least tension at the target, times ``T_eq(l)``", 0.0, 1.0)
    floor_fade_length: float = param(2000.0, "distance to the target over which the floor fades", 0.0, None,
                                     low_open=True, unit="m")
    current_fraction: float = param(0.5, "largest current, times ``current_limit``", 0.0, 1.0)
    current_saturation: float = param(0.1, "damping power (per ``|B| w``) at which the current saturates", 0.0,
                                      None, low_open=True)

    def __post_init__(self):
        validate_fields(self)

    def replace(self, **changes) -> "SwingRetrievalGains":
        return replace(self, **changes)


def swing_retrieval_controls(theta, theta_rate, phi, phi_rate, range_m, range_rate, field, omega, subsatellite_mass,
                             linear_density, target_length, equilibrium_tension, tension_max, current_limit,
                             reel_speed_limit, gains: SwingRetrievalGains) -> tuple[float, float]:
    """``(current [A], tension [N])`` of the swing-retrieval law (module docstring) at one state.

    Angles [rad], rates [rad/s], ``range_m`` [m] and ``range_rate`` [m/s] of the subsatellite from
    the attachment point, ``field`` ``(B_x, B_y, B_z)`` [T] in the orbital frame, ``omega`` [rad/s],
    masses [kg], ``linear_density`` [kg/m], ``target_length`` [m], ``equilibrium_tension``
    ``T_eq(l)`` [N], ``tension_max`` [N], ``current_limit`` [A], ``reel_speed_limit`` [m/s].
    """
    g = gains
    w = omega
    th, ph, l = theta, phi, range_m
    thr = theta_rate / w
    phr = phi_rate / w
    sth, cth = math.sin(th), math.cos(th)
    # 1. in-plane: the reel rate that holds the swing angle (Eq. 1)
    u_in = -(3.0 * sth * cth - g.rate_gain * thr - g.angle_gain * (th - g.swing_angle)) / (2.0 * max(thr + 1.0, 0.2))
    # 2. out-of-plane phase (Eq. 2): in at the turning points, out at mid-swing
    omega2 = (thr + 1.0) ** 2 + 3.0 * cth * cth
    energy = omega2 * ph * ph + phr * phr
    cos2psi = (omega2 * ph * ph - phr * phr) / energy if energy > 0.0 else 0.0
    amplitude = math.sqrt(energy / omega2)
    depth = g.phase_depth * min(1.0, amplitude / g.phase_amplitude)
    u = min(max(u_in * (1.0 + depth * cos2psi), -g.max_rate), g.max_rate) * g.rate_scale
    # 3. range-rate servo through the tension (Eq. 3 feedforward)
    rate_wanted = max(u * w * l, -g.approach_gain * w * (l - target_length))
    rate_wanted = min(max(rate_wanted, -reel_speed_limit), g.max_payout_speed)
    mass = subsatellite_mass + 0.5 * linear_density * l
    feedforward = mass * l * w * w * ((thr + 1.0) ** 2 + 3.0 * cth * cth * math.cos(ph) ** 2 - 1.0)
    tension = feedforward + mass * g.velocity_gain * (range_rate - rate_wanted)
    fade = min(1.0, max(0.0, (l - target_length) / g.floor_fade_length))
    floor = (g.tension_floor_end + (g.tension_floor - g.tension_floor_end) * fade) * equilibrium_tension
    tension = min(max(tension, floor), tension_max)
    # libration damping current (Eqs. 12-13 per unit I l^2 / 2)
    bx, by, bz = field
    q_theta = math.cos(ph) * (math.sin(ph) * (bx * cth + by * sth) - bz * math.cos(ph))
    q_phi = by * cth - bx * sth
    power = q_theta * theta_rate + q_phi * phi_rate
    b = math.sqrt(bx * bx + by * by + bz * bz)
    x = -power / (g.current_saturation * b * w) if b > 0.0 else 0.0
    current = g.current_fraction * current_limit * min(1.0, max(-1.0, x))
    return current, tension


def reel_law_setup(law, config: EnvConfig, options_cls, overrides: dict, kind: str):
    """Checks and attributes shared by the retrieval laws: the environment of ``config`` must drive
    the current and the tension; ``overrides`` must be fields of ``options_cls`` (``kind`` names them
    in the error). Sets ``config``, ``codec``, ``tether``, ``target_length``, ``observation_space``
    and ``action_space`` on ``law`` and returns ``options_cls(**overrides)``."""
    missing = {"current", "tension"} - set(config.actuators)
    if missing:
        raise ValueError(f"{type(law).__name__} needs the actuators 'current' and 'tension'; the env lacks "
                         f"{sorted(missing)} (actuators={list(config.actuators)})")
    options = checked_options(options_cls, overrides, kind)
    law.config = config
    law.codec = config.codec
    law.tether = config.tether
    law.target_length = float(config.target_length)
    law.observation_space, law.action_space = config.observation_space, config.action_space
    return options


def checked_options(options_cls, overrides: dict, kind: str):
    """``options_cls(**overrides)``, the names checked first: an unknown one is a ``ValueError`` that
    lists the fields (``kind`` names them: "option", "gain")."""
    known = {f.name for f in fields(options_cls)}
    bad = sorted(set(overrides) - known)
    if bad:
        raise ValueError(f"unknown {kind}(s) {bad}; the {kind}s are {sorted(known)}")
    return options_cls(**overrides)


class SwingRetrievalPolicy:
    """:func:`swing_retrieval_controls` on ``TetherLibration-v0`` observations (SB3 ``predict`` interface).

    Args:
        config: the configuration (:class:`tether_env.EnvConfig`, ``env.unwrapped.config``) of an
            environment with the ``current`` and ``tension`` actuators (the ``retrieval`` task's). An
            environment is still accepted, with a ``DeprecationWarning``.
        **gain_overrides: fields of :class:`SwingRetrievalGains`.

    The attachment channels, if the environment has them, get zero (the task runs the
    wave-absorbing law inside the step).
    """

    def __init__(self, config, **gain_overrides):
        self.gains = reel_law_setup(self, config_of(config, "SwingRetrievalPolicy"), SwingRetrievalGains,
                                    gain_overrides, "gain")

    def controls(self, obs, gains: SwingRetrievalGains | None = None) -> tuple[float, float]:
        """``(current [A], tension [N])`` at one observation vector (``gains``: default the policy's)."""
        d = self.codec.decode(obs)
        t = self.tether
        l = d["range"]
        return swing_retrieval_controls(
            d["theta"], d["theta_rate"], d["phi"], d["phi_rate"], l, d["range_rate"],
            (d["field_x"], d["field_y"], d["field_z"]), t.orbit_rate, t.subsatellite_mass, t.linear_density,
            self.target_length, self.codec.equilibrium_tension(max(l, 1e-9)), self.codec.tension_max,
            t.current_limit, t.reel_speed_limit, self.gains if gains is None else gains)

    def _encode(self, obs, current: float, tension: float) -> np.ndarray:
        length = float(obs[0]) * self.tether.full_length  # the deployed length, as the env decodes tension
        return self.codec.action_from_controls(current, tension, (0.0, 0.0), length)

    def action(self, obs) -> np.ndarray:
        """The action (float32) for one observation vector."""
        return self._encode(obs, *self.controls(obs))

    ADJUSTMENTS = ("reel_rate", "current")  # what a residual agent composing in the law's terms changes

    def adjusted_action(self, obs, adjust) -> np.ndarray:
        """The action with the law adjusted by ``adjust`` = ``(r, c)``: the reel rate times ``exp(r)``
        (``rate_scale``), ``c current_limit`` added to the current (clipped to the limit)."""
        gains = self.gains.replace(rate_scale=self.gains.rate_scale * math.exp(float(adjust[0])))
        current, tension = self.controls(obs, gains)
        limit = self.tether.current_limit
        return self._encode(obs, min(max(current + float(adjust[1]) * limit, -limit), limit), tension)

    def predict(self, observation, state=None, episode_start=None, deterministic: bool = True):
        """SB3 interface: ``(action, state)``; ``observation`` of shape ``(obs_dim,)`` or ``(n, obs_dim)``."""
        obs = np.asarray(observation, dtype=float)
        if obs.ndim == 1:
            return self.action(obs), state
        rows = obs.reshape(-1, obs.shape[-1])
        return np.stack([self.action(o) for o in rows]), state

    def __call__(self, observation):
        return self.predict(observation)[0]
