"""Gymnasium environment ``TetherLibration-v0`` on the flexible (or rigid) tether simulator.

The documentation is the docstring of :class:`TetherLibrationEnv`. The per-step work of the
flexible model (action mapping, integration, measurement, observation, reward terms) is one
compiled call, :func:`_flexible_env_step`, so that the Python layer costs a few microseconds.
"""
from __future__ import annotations

import math
import time
import gymnasium as gym
import numpy as np
from gymnasium import spaces
from numba import njit

from .flexible import (
    M_ANGLE_IN, M_ANGLE_OUT, M_BX, M_BY, M_BZ, M_CHORD, M_DEFL_IN, M_DEFL_OUT, M_ENERGY, M_LENGTH,
    M_LENGTH_RATE, M_N, M_OFFSET_RATE_Y, M_OFFSET_RATE_Z, M_OFFSET_Y, M_OFFSET_Z, M_PHI, M_PHI_RATE,
    M_RANGE_RATE, M_TENSION, M_THETA, M_THETA_RATE, M_TIME, MEASURE_SIZE, FlexibleSimulator, advance_flexible,
    measure_kernel,
)
from . import analysis
from .params import InitialConditions, TetherParams, check_real, default_time_step, preset
from .simulation import STATUS_MESSAGES, Controls, RunStatus

ENV_ID = "TetherLibration-v0"
SCENARIOS = {"stationkeeping": "case2", "deployment": "deployment", "retrieval": "retrieval"}
MODELS = ("flexible", "rigid")
DIPOLES = ("nontilted", "tilted")
ACTUATORS = ("current", "tension", "offset")
DEFAULT_CONTROL_DT = 1.0  # s; see "control_dt" in the class docstring for the evidence
DEFAULT_DURATION = 20.0  # rad of orbit (w t)
INITIAL_KEYS = ("theta_deg", "theta_rate", "phi_deg", "phi_rate", "length_m", "length_rate_mps")

# Observation layout and scales ------------------------------------------------------------------
ANGLE_SCALE = 0.2  # rad, libration angles
ATTACH_ANGLE_SCALE = 0.01  # rad, tether angle at the attachment from the chord
LENGTH_RATE_SCALE = 10.0  # m/s
OBS_NAMES = (
    "length", "length_rate", "tension", "current", "attach_angle_in", "attach_angle_out",
    "offset_y", "offset_z", "offset_rate_y", "offset_rate_z", "theta", "phi", "theta_rate", "phi_rate",
    "field_x", "field_y", "field_z", "sin_phase", "cos_phase", "target_length", "range", "range_rate",
)
OBS_SIZE = len(OBS_NAMES)
OBS_BOUND = 1000.0  # observation entries are clipped to +-OBS_BOUND (finite Box bounds)
COST_NAMES = ("theta", "phi", "current", "length", "deflection")
DEFLECTION_SCALE = 1000.0  # m

# cfg vector layout (plain floats for the compiled step)
(C_I_CUR, C_I_TEN, C_I_VY, C_I_VZ, C_IMAX, C_TLIM, C_VATT, C_W, C_M2, C_RHO, C_LF, C_TARGET, C_DTAU,
 C_BSCALE, C_TEQ_FULL, C_OFFLIM, C_TMAX) = range(17)
CFG_SIZE = 17
# control vector: current [A], tension [N] (-1 = reel locked), v_y, v_z [m/s]
CTRL_SIZE = 4


def equilibrium_tension(length: float, tether: TetherParams) -> float:
    """``T_eq(l) = 3 w^2 l (m2 + rho l / 2)`` [N], the tension at the deployer of a vertical tether."""
    return analysis.equilibrium_tension(tether, length)


def episode_steps(duration: float = DEFAULT_DURATION, control_dt: float = DEFAULT_CONTROL_DT,
                  tether: TetherParams | None = None) -> int:
    """Number of steps of an episode of ``duration`` rad of orbit at ``control_dt`` seconds a step."""
    w = (tether or TetherParams()).orbit_rate
    return int(math.ceil(duration / (w * control_dt) - 1e-9))


# -------------------------------------------------------------------------------------------------
# compiled helpers
# -------------------------------------------------------------------------------------------------
@njit(cache=True)
def _map_action(action, length, cfg, ctrl):
    """Clip the action to [-1, 1] and map it to physical controls in ``ctrl``; -1 if non-finite."""
    for k in range(action.shape[0]):
        if not math.isfinite(action[k]):
            return -1
    i = int(cfg[C_I_CUR])
    ctrl[0] = 0.0 if i < 0 else min(max(action[i], -1.0), 1.0) * cfg[C_IMAX]
    i = int(cfg[C_I_TEN])
    if i < 0:
        ctrl[1] = -1.0
    else:
        a = min(max(action[i], -1.0), 1.0)
        w = cfg[C_W]
        teq = 3.0 * w * w * length * (cfg[C_M2] + 0.5 * cfg[C_RHO] * length)
        top = max(cfg[C_TMAX], teq)
        # piecewise linear: -1 -> 0, 0 -> T_eq(l), +1 -> tension_max (never below T_eq(l))
        ctrl[1] = min(teq * (1.0 + a) if a <= 0.0 else teq + a * (top - teq), cfg[C_TLIM])
    i = int(cfg[C_I_VY])
    ctrl[2] = 0.0 if i < 0 else min(max(action[i], -1.0), 1.0) * cfg[C_VATT]
    i = int(cfg[C_I_VZ])
    ctrl[3] = 0.0 if i < 0 else min(max(action[i], -1.0), 1.0) * cfg[C_VATT]
    return 0


@njit(cache=True)
def _observe(meas, current, cfg, obs, terms):
    """Scaled observation (layout ``OBS_NAMES``) and the reward terms (``COST_NAMES``)."""
    w = cfg[C_W]
    lf = cfg[C_LF]
    obs[0] = meas[M_LENGTH] / lf
    obs[1] = meas[M_LENGTH_RATE] / LENGTH_RATE_SCALE
    obs[2] = meas[M_TENSION] / cfg[C_TEQ_FULL]
    obs[3] = current / cfg[C_IMAX]
    obs[4] = meas[M_ANGLE_IN] / ATTACH_ANGLE_SCALE
    obs[5] = meas[M_ANGLE_OUT] / ATTACH_ANGLE_SCALE
    obs[6] = meas[M_OFFSET_Y] / cfg[C_OFFLIM]
    obs[7] = meas[M_OFFSET_Z] / cfg[C_OFFLIM]
    obs[8] = meas[M_OFFSET_RATE_Y] / cfg[C_VATT]
    obs[9] = meas[M_OFFSET_RATE_Z] / cfg[C_VATT]
    obs[10] = meas[M_THETA] / ANGLE_SCALE
    obs[11] = meas[M_PHI] / ANGLE_SCALE
    obs[12] = meas[M_THETA_RATE] / (ANGLE_SCALE * w)
    obs[13] = meas[M_PHI_RATE] / (ANGLE_SCALE * w)
    obs[14] = meas[M_BX] / cfg[C_BSCALE]
    obs[15] = meas[M_BY] / cfg[C_BSCALE]
    obs[16] = meas[M_BZ] / cfg[C_BSCALE]
    phase = w * meas[M_TIME]
    obs[17] = math.sin(phase)
    obs[18] = math.cos(phase)
    obs[19] = cfg[C_TARGET] / lf
    obs[20] = meas[M_CHORD] / lf
    obs[21] = meas[M_RANGE_RATE] / LENGTH_RATE_SCALE
    for k in range(obs.shape[0]):
        v = obs[k]
        if v > OBS_BOUND:
            obs[k] = OBS_BOUND
        elif v < -OBS_BOUND:
            obs[k] = -OBS_BOUND
    half_dtau = 0.5 * cfg[C_DTAU]
    th = meas[M_THETA]
    ph = meas[M_PHI]
    ir = current / cfg[C_IMAX]
    le = (meas[M_LENGTH] - cfg[C_TARGET]) / lf
    di = meas[M_DEFL_IN] / DEFLECTION_SCALE
    do = meas[M_DEFL_OUT] / DEFLECTION_SCALE
    terms[0] = half_dtau * th * th
    terms[1] = half_dtau * ph * ph
    terms[2] = half_dtau * ir * ir
    terms[3] = half_dtau * le * le
    terms[4] = half_dtau * (di * di + do * do)


@njit(cache=True)
def _flexible_env_step(pos, vel, natural, n_arr, aux, acc, mass, tension, lorentz, bpos, bvel, bnat, kp,
                       n_sub, dt, action, cfg, ctrl, meas, obs, terms):
    """One environment step of the flexible model: map, integrate ``n_sub`` steps, measure, observe.

    Returns ``(code, time_s)``: -1 for a non-finite action (nothing touched), else the kernel's
    status code. ``meas`` holds the previous measurement on entry (its length sets ``T_eq``).
    """
    if _map_action(action, meas[M_LENGTH], cfg, ctrl) < 0:
        return -1, aux[0]
    status, t = advance_flexible(pos, vel, natural, n_arr, aux, n_sub, dt, ctrl[0], ctrl[1], ctrl[2], ctrl[3], kp,
                                 acc, mass, tension, lorentz, bpos, bvel, bnat)
    measure_kernel(pos, vel, natural, n_arr[0], aux, kp, mass, meas)
    _observe(meas, ctrl[0], cfg, obs, terms)
    return status, t


def _measurements_to_array(m, out):
    """Fill the ``M_*`` layout from a :class:`~tether_env.simulation.Measurements`."""
    out[M_TIME] = m.time_s
    out[M_THETA] = m.theta
    out[M_PHI] = m.phi
    out[M_THETA_RATE] = m.theta_rate
    out[M_PHI_RATE] = m.phi_rate
    out[M_LENGTH] = m.length
    out[M_LENGTH_RATE] = m.length_rate
    out[M_TENSION] = m.tension
    out[M_OFFSET_Y:M_OFFSET_Z + 1] = m.offset
    out[M_OFFSET_RATE_Y:M_OFFSET_RATE_Z + 1] = m.offset_rate
    out[M_ANGLE_IN:M_ANGLE_OUT + 1] = m.attachment_angle
    out[M_DEFL_IN:M_DEFL_OUT + 1] = m.deflection
    out[M_ENERGY] = m.energy
    out[M_BX:M_BZ + 1] = m.field
    out[M_N] = m.n_deployed
    out[M_CHORD] = m.chord_length
    out[M_RANGE_RATE] = m.range_rate


_check_real = check_real


class TetherLibrationEnv(gym.Env):
    r"""Libration and transverse-wave control of a 20 km electrodynamic space tether.

    ## Description

    A subsatellite (200 kg) hangs on a 20 km tether (1 kg/km, EA = 40 kN) below or above a
    mother satellite in a 6600 km circular orbit, inclined 51.2 deg. Gravity gradient holds the
    tether near the local vertical; disturbed, it librates in the orbit plane (angle ``theta``,
    period 3081 s) and out of it (``phi``, 2668 s). Three actuators, as in "Libration Control of
    Flexible Tethers Using Electromagnetic Forces and Movable Attachment" (Table 1): an electric
    current in the tether whose Lorentz force ``I l (t x B)`` in the geomagnetic field damps the
    librations (Section III.A), the deployer tension (deployment and retrieval), and a movable
    attachment point (+-10 m) that can absorb transverse waves (Section III.B). The dynamics are
    those of :class:`tether_env.flexible.FlexibleSimulator` (a 45-element continuum model with
    deployment; default) or :class:`tether_env.rigid.RigidSimulator` (rigid rod). The agent only
    sees what sensors at the deployer and on the subsatellite would give.

    Scenarios (``scenario``), built on the presets of :mod:`tether_env.params`:

    | scenario | preset | initial ``{theta, theta', phi, phi', l, l'}`` | target length |
    |---|---|---|---|
    | ``"stationkeeping"`` | ``case2`` | {0, 0, 10 deg, 0, 20 km, 0} | 20 km |
    | ``"deployment"`` | ``deployment`` | {0, 0, 30 deg, 0, 0.4 km, 15 m/s} | 20 km |
    | ``"retrieval"`` | ``retrieval`` | {0, 0, 15 deg, 0, 20 km, 0} | 0.4 km |

    ## Action Space

    ``Box(-1, 1, (n,), float32)``, one channel per enabled actuator, in this order (channels of
    disabled actuators are absent). Finite values outside [-1, 1] are clipped; a non-finite
    action raises ``ValueError`` and leaves the state untouched. Controls are held constant
    (zero-order hold) for ``control_dt`` seconds.

    | channel | actuator | physical control | mapping |
    |---|---|---|---|
    | ``current`` | ``"current"`` | tether current ``I`` [A] | ``I = a * 1.75 A`` (``tether.current_limit``) |
    | ``tension`` | ``"tension"`` | deployer tension [N] | ``T = T_eq(l) (1 + a)`` for ``a <= 0``, ``T_eq(l) + a (tension_max - T_eq(l))`` for ``a > 0`` |
    | ``attach_vy`` | ``"offset"`` | attachment velocity ``v_y`` [m/s] | ``v_y = a * attachment_speed`` |
    | ``attach_vz`` | ``"offset"`` | attachment velocity ``v_z`` [m/s] | ``v_z = a * attachment_speed`` |

    ``T_eq(l) = 3 w^2 l (m2 + rho l / 2)`` is the equilibrium tension at the deployed length ``l``
    at the start of the step (17.47 N at 20 km), so ``a = 0`` is neutral and ``a = -1`` zero
    tension; ``a = +1`` is ``tension_max`` (default ``2 T_eq(L_f)`` = 34.9 N, so at full length the
    map is ``T_eq (1 + a)`` throughout, while a short tether can still be braked hard, as the
    deployment law needs: about 18 N at 0.4 km where ``T_eq`` is 0.67 N). The deployer is a tension
    servo (reel speed up to 20 m/s). Early termination carries no penalty in the reward (all
    terms are costs); for training add one (``train.py --failure-penalty``). The attachment offset is kept within +-10 m by the simulator, which stops only the
    outward motion at the limit. A disabled actuator is passive: current 0, reel locked (fixed
    natural length), attachment fixed. The rigid model ignores the attachment velocity.

    ## Observation Space

    ``Box(-1000, 1000, (22,), float32)``, sensor quantities only (no node states), each divided by
    the scale below (``w`` = orbit rate 1.1775e-3 rad/s, ``L_f`` = 20 km) and clipped to +-1000
    (reached only far outside normal operation). Optional Gaussian noise of standard deviation
    ``obs_noise_scale`` is added to every scaled entry.

    | index | entry | units | scale |
    |---|---|---|---|
    | 0 | deployed natural length ``l`` | m | ``L_f`` |
    | 1 | length rate ``dl/dt`` (pay-out positive) | m/s | 10 m/s |
    | 2 | tension at the deployer | N | ``T_eq(L_f)`` = 17.47 N |
    | 3 | tether current | A | 1.75 A |
    | 4 | tether angle at the attachment from the chord, in-plane | rad | 0.01 rad |
    | 5 | same, out-of-plane | rad | 0.01 rad |
    | 6 | attachment offset ``s_y`` | m | 10 m (offset limit) |
    | 7 | attachment offset ``s_z`` | m | 10 m |
    | 8 | attachment velocity ``v_y`` | m/s | ``attachment_speed`` |
    | 9 | attachment velocity ``v_z`` | m/s | ``attachment_speed`` |
    | 10 | in-plane libration angle ``theta`` (subsatellite relative position) | rad | 0.2 rad |
    | 11 | out-of-plane libration angle ``phi`` | rad | 0.2 rad |
    | 12 | ``d theta / dt`` (subsatellite relative velocity) | rad/s | ``0.2 w`` |
    | 13 | ``d phi / dt`` | rad/s | ``0.2 w`` |
    | 14-16 | magnetic field ``B_x, B_y, B_z`` at the mother satellite (orbital frame) | T | ``mu_m / R^3`` (``tether.field_scale``) |
    | 17, 18 | orbit phase ``sin(w t)``, ``cos(w t)`` | - | 1 |
    | 19 | target length of the scenario | m | ``L_f`` |
    | 20 | range: distance from the attachment point to the subsatellite | m | ``L_f`` |
    | 21 | range rate (subsatellite relative velocity along the chord) | m/s | 10 m/s |

    For the rigid model entries 4-9 are zero.

    ## Rewards

    ``reward = -(w_theta c_theta + w_phi c_phi + w_I c_current + w_l c_length + w_d c_deflection)``
    with the per-step costs, evaluated at the end of the step, in the spirit of Eqs. 43-46
    (``J = 1/2 int x^2 d(w t)``) so that the episode sums approximate the paper's J-integrals:

    | term (``info`` key) | cost | default weight (kwarg) |
    |---|---|---|
    | ``cost_theta`` | ``1/2 theta^2 w dt`` | 1.0 (``theta_cost_weight``) |
    | ``cost_phi`` | ``1/2 phi^2 w dt`` | 1.0 (``phi_cost_weight``) |
    | ``cost_current`` | ``1/2 (I / 1.75 A)^2 w dt`` | 0.005 (``current_cost_weight``) |
    | ``cost_length`` | ``1/2 ((l - l_target) / L_f)^2 w dt`` | 1.0 (``length_cost_weight``) |
    | ``cost_deflection`` | ``1/2 ((d_in^2 + d_out^2) / (1 km)^2) w dt`` | 0.1 (``deflection_cost_weight``) |

    ``dt = control_dt``; ``d_in, d_out`` are the midpoint's distances from the chord. The current
    weight is chosen so that the paper's controller scores better than doing nothing: measured on
    10 stationkeeping episodes (current + attachment, 2 s steps), the reference policy's
    ``J_theta + J_phi`` is 0.045 against 0.164 with zero action, for ``J_I`` = 12.8 A^2 rad; with
    a weight of 0.05 the current term (0.21) made the zero action's return the best (-0.16 against
    -0.31), with 0.005 the reference's is (about -0.12). The reward is
    computed in Python from the ``info`` terms in the order above, so it equals the negative
    weighted sum exactly. It is a Python ``float``.

    ## Starting State

    The scenario's initial state plus uniform noise: ``theta`` and ``phi`` +- ``theta_range_deg``
    / ``phi_range_deg`` (2 deg), both rates +- ``rate_range`` (1e-5 rad/s), the length +-
    ``length_range_m`` (0 m). The flexible tether starts straight along the chord, statically
    stretched. ``reset(options={"initial": {...}})`` with any of the keys ``theta_deg``,
    ``theta_rate`` [rad/s], ``phi_deg``, ``phi_rate`` [rad/s], ``length_m``, ``length_rate_mps``
    sets those values exactly (no noise); the others keep the scenario value plus noise.

    ## Episode End

    * ``terminated`` (``info["termination_reason"]`` says why): the simulator stops (numerical
      divergence or tumbling, the chord beyond 90 deg from the local vertical; the simulator's
      reason is given); persistent slack (tension at the deployer zero for more than
      ``max_slack_s``, 60 s); ``|deflection|`` (the norm of the midpoint's in- and out-of-plane
      distance from the chord) beyond ``max_deflection`` (2000 m).
    * ``truncated`` after ``duration`` rad of orbit (20 rad = 16985 s = 16986 steps at the
      default 1 s). The registration sets ``max_episode_steps=16986``; the environment also
      truncates itself at ``duration``, so a shorter ``duration`` or longer ``control_dt`` passed
      to ``gym.make`` is honoured. For a longer episode than 16986 steps pass
      ``max_episode_steps=tether_env.env.episode_steps(duration, control_dt)`` to ``gym.make``.

    ## Info

    SI units: ``time_s``, ``theta``, ``phi`` [rad], ``theta_rate``, ``phi_rate`` [rad/s],
    ``length`` [m], ``length_rate`` [m/s], ``current`` [A], ``tension`` [N, at the deployer],
    ``offset`` [m, (y, z) array], ``attachment_angle`` [rad, (in, out) array], ``deflection``
    [m, (in-plane, out-of-plane) array], ``energy`` [J, Jacobi integral], ``target_length`` [m],
    and after a step the five ``cost_*`` terms; ``termination_reason`` when terminated.

    ## Arguments

    ``gym.make("TetherLibration-v0", **kwargs)``; an unknown name raises ``TypeError``, a bad value
    ``ValueError`` naming the allowed values.

    | kwarg | default | allowed | meaning |
    |---|---|---|---|
    | ``model`` | ``"flexible"`` | ``"flexible"``, ``"rigid"`` | simulator |
    | ``scenario`` | ``"stationkeeping"`` | ``"stationkeeping"``, ``"deployment"``, ``"retrieval"`` | see Description |
    | ``inclination_deg`` | 51.2 | [0, 180] | orbit inclination |
    | ``dipole`` | ``"nontilted"`` | ``"nontilted"``, ``"tilted"`` | geomagnetic field model |
    | ``n_elements`` | 45 | integer [2, 400] | elements of the flexible model |
    | ``control_dt`` | 1.0 | [0.05, 600] s | time between actions |
    | ``duration`` | 20.0 | (0, 1000] rad | episode length in ``w t`` |
    | ``actuators`` | ``("current", "tension", "offset")`` | non-empty subset | enabled actuators |
    | ``theta_cost_weight`` | 1.0 | [0, 1e6] | reward weight |
    | ``phi_cost_weight`` | 1.0 | [0, 1e6] | reward weight |
    | ``current_cost_weight`` | 0.005 | [0, 1e6] | reward weight |
    | ``length_cost_weight`` | 1.0 | [0, 1e6] | reward weight |
    | ``deflection_cost_weight`` | 0.1 | [0, 1e6] | reward weight |
    | ``theta_range_deg`` | 2.0 | [0, 45] deg | reset noise on ``theta`` |
    | ``phi_range_deg`` | 2.0 | [0, 45] deg | reset noise on ``phi`` |
    | ``rate_range`` | 1e-5 | [0, 1e-2] rad/s | reset noise on both rates |
    | ``length_range_m`` | 0.0 | [0, 5000] m | reset noise on the length |
    | ``obs_noise_scale`` | 0.0 | [0, 10] | std of noise on the scaled observation |
    | ``attachment_speed`` | 5.0 | (0, 10] m/s | attachment velocity at ``a = 1`` |
    | ``max_deflection`` | 2000.0 | (0, 1e5] m | termination limit |
    | ``max_slack_s`` | 60.0 | [0, 1e5] s | termination after this long slack |
    | ``tension_max`` | ``2 T_eq(L_f)`` | (0, ``tension_limit``] N | deployer tension at ``a = +1`` |
    | ``axial_damping`` | 0.0 | [0, 1e5] N s | Kelvin-Voigt material damping of the tether (``TetherParams.axial_damping``); a little (1000 N s: 0.06 % of critical on the 64 s axial mode, 35 % on the grid-scale modes) keeps violent exploration (bang-bang tension, attachment jerks) numerically well resolved |
    | ``render_mode`` | ``None`` | ``None``, ``"human"``, ``"rgb_array"`` | rendering |
    | ``render_exaggeration`` | 20.0 | (0, 1e4] | factor on the drawn deflection from the chord |

    **Choice of ``control_dt`` = 1 s (evidence).** A bowed tether (first-mode half-sine of 5 m
    in- and out-of-plane, at rest, vertical, 20 km) under the wave-absorbing law ``v = c *
    attachment_angle`` (``c = sqrt(T/rho)`` about 132 m/s, velocity clipped at 5 m/s, offset +-10 m),
    zero-order hold at ``control_dt``; transverse energy ``J - J_eq`` relative to its start,
    at t = 300 / 600 / 1200 s:

    | control_dt | 0.5 s | 1 s | 2 s | 3 s | 5 s | 10 s | 20 s | fixed attachment |
    |---|---|---|---|---|---|---|---|---|
    | l = 20 km (h_1 = 444 m) | .064/.0038/.0030 | .064/.0038/.0029 | .065/.0039/.0029 | - | .071/.0072/.0041 | unstable (x2000) | .45/62/576 | 1/1/1 |
    | h_1 = 230 m | .059/.0033/.0028 | .059/.0034/.0028 | .059/.0037/.0028 | .061/.0041/.0028 | unstable | unstable | - | 1/1/1 |

    (For a 50 m bow, at 1 s: .51/.29/.047, the offset saturating; 0.5-5 s alike, 10 s unstable.)
    Up to 2 s the sampled law absorbs as well as a continuous one; beyond, the discrete loop on
    the attachment, of gain ``c dt / h_1`` per step (``h_1`` the deployer element, 222-666 m), goes
    unstable once that gain exceeds about 2: ``dt < 2 h_1 / c``, i.e. 3.4 s for the shortest
    element at equilibrium tension and 2.4 s at twice that tension. 1 s keeps a factor 2.4 of margin
    in every scenario, resolves the 300 s first transverse mode and the 151 s wave transit with
    150-300 samples, and costs 33 integrator steps (about 35 us) per step. RL users who want fewer
    decisions can use up to 2 s (or a frame-skip wrapper) without losing wave absorption.
    (Table re-measured with the current kernel, default step 1/33 s: identical to 4 digits.)
    The integrator step of the flexible model is ``control_dt / ceil(control_dt / dt0)`` with
    ``dt0`` the simulator's default step, so every control interval is a whole number of equal
    steps: with the earlier 0.8-of-the-limit step, a trailing partial step (``control_dt`` = 0.5 s
    at 1/21 s) made the Verlet composition unstable, the energy growing without any input.

    Performance (``python -m tether_env.env`` runs :func:`benchmark_env`): one compiled call per
    step; measured 20,000-26,000 steps/s at ``control_dt`` = 1 s on one core (40-50 us a step, of
    which 31-38 us are the integrator), 15-19 % of the wall time outside the compiled call.

    Pickling: the environment pickles (simulator arrays, RNG state; not the figure) and continues
    bit-identically; it works in ``gymnasium.vector.AsyncVectorEnv`` and SB3 ``SubprocVecEnv``
    (numba kernels are ``cache=True``, so workers load them from the cache).

    ## Version History

    * v0: initial version (observation of 22 entries: range and range rate of the subsatellite
  included; tension channel up to ``tension_max``).
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 30}

    def __init__(self, model: str = "flexible", scenario: str = "stationkeeping", inclination_deg: float = 51.2,
                 dipole: str = "nontilted", n_elements: int = 45, control_dt: float = DEFAULT_CONTROL_DT,
                 duration: float = DEFAULT_DURATION, actuators=ACTUATORS,
                 theta_cost_weight: float = 1.0, phi_cost_weight: float = 1.0, current_cost_weight: float = 0.005,
                 length_cost_weight: float = 1.0, deflection_cost_weight: float = 0.1,
                 theta_range_deg: float = 2.0, phi_range_deg: float = 2.0, rate_range: float = 1e-5,
                 length_range_m: float = 0.0, obs_noise_scale: float = 0.0, attachment_speed: float = 5.0,
                 max_deflection: float = 2000.0, max_slack_s: float = 60.0, render_mode: str | None = None,
                 render_exaggeration: float = 20.0, axial_damping: float = 0.0, tension_max: float | None = None):
        super().__init__()
        if model not in MODELS:
            raise ValueError(f"model must be one of {MODELS}, got {model!r}")
        if scenario not in SCENARIOS:
            raise ValueError(f"scenario must be one of {tuple(SCENARIOS)}, got {scenario!r}")
        if dipole not in DIPOLES:
            raise ValueError(f"dipole must be one of {DIPOLES}, got {dipole!r}")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of (None, 'human', 'rgb_array'), got {render_mode!r}")
        if isinstance(n_elements, bool) or not isinstance(n_elements, (int, np.integer)) or not 2 <= n_elements <= 400:
            raise ValueError(f"n_elements must be an integer in [2, 400], got {n_elements!r}")
        if isinstance(actuators, str):
            actuators = (actuators,)
        try:
            acts = tuple(actuators)
        except TypeError:
            raise ValueError(f"actuators must be a non-empty subset of {ACTUATORS}, got {actuators!r}") from None
        if not acts or any(a not in ACTUATORS for a in acts) or len(set(acts)) != len(acts):
            raise ValueError(f"actuators must be a non-empty subset of {ACTUATORS} without repeats, got {actuators!r}")
        self.model = model
        self.scenario = scenario
        self.actuators = tuple(a for a in ACTUATORS if a in acts)
        self.inclination_deg = _check_real("inclination_deg", inclination_deg, 0.0, 180.0)
        self.dipole = dipole
        self.n_elements = int(n_elements)
        self.control_dt = _check_real("control_dt", control_dt, 0.05, 600.0)
        self.duration = _check_real("duration", duration, 0.0, 1000.0, low_open=True)
        self.weights = (
            _check_real("theta_cost_weight", theta_cost_weight, 0.0, 1e6),
            _check_real("phi_cost_weight", phi_cost_weight, 0.0, 1e6),
            _check_real("current_cost_weight", current_cost_weight, 0.0, 1e6),
            _check_real("length_cost_weight", length_cost_weight, 0.0, 1e6),
            _check_real("deflection_cost_weight", deflection_cost_weight, 0.0, 1e6),
        )
        self.theta_range_deg = _check_real("theta_range_deg", theta_range_deg, 0.0, 45.0)
        self.phi_range_deg = _check_real("phi_range_deg", phi_range_deg, 0.0, 45.0)
        self.rate_range = _check_real("rate_range", rate_range, 0.0, 1e-2)
        self.length_range_m = _check_real("length_range_m", length_range_m, 0.0, 5000.0)
        self.obs_noise_scale = _check_real("obs_noise_scale", obs_noise_scale, 0.0, 10.0)
        self.attachment_speed = _check_real("attachment_speed", attachment_speed, 0.0, 10.0, low_open=True)
        self.max_deflection = _check_real("max_deflection", max_deflection, 0.0, 1e5, low_open=True)
        self.max_slack_s = _check_real("max_slack_s", max_slack_s, 0.0, 1e5)
        self.render_exaggeration = _check_real("render_exaggeration", render_exaggeration, 0.0, 1e4, low_open=True)
        self.render_mode = render_mode
        self.axial_damping = _check_real("axial_damping", axial_damping, 0.0, 1e5)

        pre = preset(SCENARIOS[scenario])
        self.preset = pre
        self.tether = pre.tether.replace(inclination_deg=self.inclination_deg, dipole=dipole,
                                         axial_damping=self.axial_damping)
        numerics = pre.numerics.replace(n_elements=self.n_elements)
        dt0 = default_time_step(self.tether, numerics)
        self.n_substeps = max(1, int(math.ceil(self.control_dt / dt0 - 1e-9)))
        self.numerics = numerics.replace(time_step=self.control_dt / self.n_substeps)
        self.target_length = pre.target_length_ratio * self.tether.full_length
        teq_full = equilibrium_tension(self.tether.full_length, self.tether)
        self.tension_max = (2.0 * teq_full if tension_max is None else
                            _check_real("tension_max", tension_max, 0.0, self.tether.tension_limit, low_open=True))
        self.max_steps = episode_steps(self.duration, self.control_dt, self.tether)

        names = []
        idx = {"current": -1, "tension": -1, "vy": -1, "vz": -1}
        if "current" in self.actuators:
            idx["current"] = len(names)
            names.append("current")
        if "tension" in self.actuators:
            idx["tension"] = len(names)
            names.append("tension")
        if "offset" in self.actuators:
            idx["vy"] = len(names)
            names.append("attach_vy")
            idx["vz"] = len(names)
            names.append("attach_vz")
        self.action_names = tuple(names)
        self.action_space = spaces.Box(-1.0, 1.0, (len(names),), dtype=np.float32)
        self.observation_space = spaces.Box(-OBS_BOUND, OBS_BOUND, (OBS_SIZE,), dtype=np.float32)

        t = self.tether
        cfg = np.zeros(CFG_SIZE)
        cfg[C_I_CUR], cfg[C_I_TEN], cfg[C_I_VY], cfg[C_I_VZ] = idx["current"], idx["tension"], idx["vy"], idx["vz"]
        cfg[C_IMAX] = t.current_limit
        cfg[C_TLIM] = t.tension_limit
        cfg[C_VATT] = self.attachment_speed
        cfg[C_W] = t.orbit_rate
        cfg[C_M2] = t.subsatellite_mass
        cfg[C_RHO] = t.linear_density
        cfg[C_LF] = t.full_length
        cfg[C_TARGET] = self.target_length
        cfg[C_DTAU] = t.orbit_rate * self.control_dt
        cfg[C_BSCALE] = t.field_scale
        cfg[C_TEQ_FULL] = equilibrium_tension(t.full_length, t)
        cfg[C_OFFLIM] = t.offset_limit
        cfg[C_TMAX] = self.tension_max
        self._cfg = cfg
        self._ctrl = np.zeros(CTRL_SIZE)
        self._meas = np.zeros(MEASURE_SIZE)
        self._obs = np.zeros(OBS_SIZE, dtype=np.float32)
        self._terms = np.zeros(len(COST_NAMES))
        self._kernel_time = None  # set to 0.0 to accumulate the time spent in compiled calls
        self.sim = None
        if model == "flexible":
            self.sim = FlexibleSimulator(self.tether, self.numerics, pre.initial)
            self._bind_flexible()
        self._steps = 0
        self._slack_s = 0.0
        self._done = True
        self._renderer = None

    # -- internals -------------------------------------------------------------------------
    def _bind_flexible(self):
        s = self.sim
        self._state_args = (s.pos, s.vel, s.natural, s.n_arr, s.aux, s._acc, s._mass, s._tension, s._lorentz,
                            s._bpos, s._bvel, s._bnat, s.kp, self.n_substeps, float(s.dt))

    def _initial_conditions(self, options) -> InitialConditions:
        over = {}
        if options is not None:
            if not isinstance(options, dict):
                raise ValueError(f"options must be a dict or None, got {options!r}")
            unknown = set(options) - {"initial"}
            if unknown:
                raise ValueError(f"options may only contain 'initial', got {sorted(unknown)}")
            over = options.get("initial") or {}
            if not isinstance(over, dict):
                raise ValueError(f"options['initial'] must be a dict with keys from {INITIAL_KEYS}, got {over!r}")
            unknown = set(over) - set(INITIAL_KEYS)
            if unknown:
                raise ValueError(f"options['initial'] keys must be from {INITIAL_KEYS}, got {sorted(unknown)}")
        ic = self.preset.initial
        t = self.tether
        w = t.orbit_rate
        u = self.np_random.uniform(-1.0, 1.0, size=5)
        length = ic.length_ratio * t.full_length + self.length_range_m * u[4]
        length = min(max(length, 0.01 * t.full_length), t.full_length)
        values = {
            "theta_deg": math.degrees(ic.theta) + self.theta_range_deg * u[0],
            "theta_rate": ic.theta_rate * w + self.rate_range * u[1],
            "phi_deg": math.degrees(ic.phi) + self.phi_range_deg * u[2],
            "phi_rate": ic.phi_rate * w + self.rate_range * u[3],
            "length_m": length,
            "length_rate_mps": ic.length_ratio_rate * t.full_length * w,
        }
        for k, v in over.items():
            values[k] = _check_real(f"options['initial'][{k!r}]", v)
        if not 0.0 < values["length_m"] <= t.full_length:
            raise ValueError(f"options['initial']['length_m'] must be in (0, {t.full_length:g}], got {values['length_m']!r}")
        try:
            return InitialConditions.from_si(t, **values)
        except ValueError as e:
            raise ValueError(f"invalid initial conditions: {e}") from None

    def _measure_rigid(self):
        _measurements_to_array(self.sim.measure(), self._meas)

    def _info(self, with_costs: bool) -> dict:
        m = self._meas.tolist()
        info = {
            "time_s": m[M_TIME], "theta": m[M_THETA], "phi": m[M_PHI], "theta_rate": m[M_THETA_RATE],
            "phi_rate": m[M_PHI_RATE], "length": m[M_LENGTH], "length_rate": m[M_LENGTH_RATE],
            "current": float(self._ctrl[0]), "tension": m[M_TENSION],
            "offset": np.array((m[M_OFFSET_Y], m[M_OFFSET_Z])),
            "attachment_angle": np.array((m[M_ANGLE_IN], m[M_ANGLE_OUT])),
            "deflection": np.array((m[M_DEFL_IN], m[M_DEFL_OUT])),
            "energy": m[M_ENERGY], "target_length": self.target_length,
        }
        if with_costs:
            c = self._terms.tolist()
            info["cost_theta"], info["cost_phi"], info["cost_current"], info["cost_length"], info["cost_deflection"] = c
        return info

    def _observation(self) -> np.ndarray:
        obs = self._obs.copy()
        if self.obs_noise_scale > 0.0:
            obs += self.np_random.normal(0.0, self.obs_noise_scale, OBS_SIZE).astype(np.float32)
            np.clip(obs, -OBS_BOUND, OBS_BOUND, out=obs)
        return obs

    # -- gymnasium API ---------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        initial = self._initial_conditions(options)
        if self.model == "flexible":
            self.sim.reset(initial)  # reallocates the state arrays: bind them again
            self.sim.controls = Controls()
            self._bind_flexible()
            self._meas[:] = self.sim.measure_array()
        else:
            from .rigid import RigidSimulator

            self.sim = RigidSimulator(self.tether, self.numerics, initial)
            self._measure_rigid()
        self._ctrl[:] = (0.0, -1.0, 0.0, 0.0)
        _observe(self._meas, 0.0, self._cfg, self._obs, self._terms)
        self._steps = 0
        self._slack_s = 0.0
        self._done = False
        if self.render_mode == "human":
            self.render()
        return self._observation(), self._info(False)

    def step(self, action):
        if self.sim is None or (self.model == "rigid" and not hasattr(self.sim, "state")):
            raise RuntimeError("call reset() before step()")
        a = np.asarray(action, dtype=np.float64)
        if a.shape != self.action_space.shape:
            if a.size == self.action_space.shape[0]:
                a = a.reshape(self.action_space.shape)
            else:
                raise ValueError(f"action must have shape {self.action_space.shape}, got {np.shape(action)}")
        if self._done:
            raise RuntimeError("the episode has ended: call reset() before step()")
        if self.model == "flexible":
            kt = self._kernel_time
            if kt is None:
                code, t_stop = _flexible_env_step(*self._state_args, a, self._cfg, self._ctrl, self._meas, self._obs,
                                                  self._terms)
            else:
                t0 = time.perf_counter()
                code, t_stop = _flexible_env_step(*self._state_args, a, self._cfg, self._ctrl, self._meas, self._obs,
                                                  self._terms)
                self._kernel_time = kt + (time.perf_counter() - t0)
            if code < 0:
                raise ValueError(f"action must be finite, got {action!r}")
            sim = self.sim
            sim.time_s = sim.aux[0]
            if code != 0:
                sim.status = RunStatus(False, STATUS_MESSAGES.get(code, f"kernel status {code}"), float(t_stop), code)
        else:
            if _map_action(a, self._meas[M_LENGTH], self._cfg, self._ctrl) < 0:
                raise ValueError(f"action must be finite, got {action!r}")
            c = self._ctrl
            self.sim.advance(self.control_dt, c[0], None if c[1] < 0.0 else c[1], (c[2], c[3]))
            code = self.sim.status.code
            self._measure_rigid()
            _observe(self._meas, c[0], self._cfg, self._obs, self._terms)
        self._steps += 1
        c = self._terms
        w = self.weights
        reward = -(w[0] * c[0] + w[1] * c[1] + w[2] * c[2] + w[3] * c[3] + w[4] * c[4])
        info = self._info(True)
        terminated = False
        if code != 0:
            terminated = True
            info["termination_reason"] = self.sim.status.reason
        else:
            m = self._meas
            if m[M_TENSION] <= 0.0:
                self._slack_s += self.control_dt
                if self._slack_s > self.max_slack_s:
                    terminated = True
                    info["termination_reason"] = (f"persistent slack: zero tension at the deployer for "
                                                  f"{self._slack_s:g} s > max_slack_s = {self.max_slack_s:g} s")
            else:
                self._slack_s = 0.0
            if not terminated:
                d = math.hypot(m[M_DEFL_IN], m[M_DEFL_OUT])
                if d > self.max_deflection:
                    terminated = True
                    info["termination_reason"] = (f"transverse deflection {d:.1f} m beyond max_deflection = "
                                                  f"{self.max_deflection:g} m")
        truncated = (not terminated) and self._steps >= self.max_steps
        self._done = terminated or truncated
        if self.render_mode == "human":
            self.render()
        return self._observation(), float(reward), terminated, truncated, info

    def node_positions(self) -> np.ndarray:
        """Node positions ``(n+1, 3)`` [m] (for the rigid model: attachment point and subsatellite)."""
        if self.model == "flexible":
            return self.sim.node_positions()
        m = self._meas
        th, ph, l = m[M_THETA], m[M_PHI], m[M_LENGTH]
        tip = l * np.array([math.cos(th) * math.cos(ph), math.sin(th) * math.cos(ph), math.sin(ph)])
        return np.stack([np.zeros(3), tip])

    def render(self):
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode='rgb_array' or 'human'")
            return None
        if self._renderer is None:
            from .render import TetherRenderer

            self._renderer = TetherRenderer(self.render_mode, self.render_exaggeration, self.tether.full_length)
        m = self._meas
        return self._renderer.draw(self.node_positions(), m[M_TIME], self.tether.orbit_rate, m[M_THETA], m[M_PHI],
                                   m[M_LENGTH], float(self._ctrl[0]))

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    # -- pickling --------------------------------------------------------------------------
    def __getstate__(self):
        state = self.__dict__.copy()
        state["_renderer"] = None
        state.pop("_state_args", None)
        return state

    def __setstate__(self, state):
        self.__dict__.update(state)
        if self.model == "flexible":
            self._bind_flexible()


def benchmark_env(n_steps: int = 10000, control_dt: float = 1.0, seed: int = 0, **kwargs) -> dict:
    """Steps per second of the raw environment and the share of wall time outside compiled code.

    Runs ``n_steps`` random actions (pre-drawn) on ``TetherLibrationEnv(control_dt=control_dt, **kwargs)``,
    resetting at episode ends, three times: untimed-kernel run for the rate; a run that times
    each compiled step call (``_flexible_env_step``: mapping, physics, measurement, observation)
    to get the share of wall time outside it; and the same number of bare ``advance_flexible``
    calls to isolate the physics. Also reports the rate through ``gym.make`` (wrappers included).

    Returns:
        dict with ``steps_per_s``, ``us_per_step``, ``kernel_us_per_step`` (compiled step call),
        ``physics_us_per_step`` (integration only), ``overhead_share`` (outside the compiled step
        call), ``overhead_share_vs_physics`` (outside the integration kernel),
        ``steps_per_s_gym_make`` and the configuration.
    """
    env = TetherLibrationEnv(control_dt=control_dt, **kwargs)
    rng = np.random.default_rng(seed)
    actions = rng.uniform(-1.0, 1.0, size=(n_steps, env.action_space.shape[0])).astype(np.float32)

    def run(e, timed):
        e.reset(seed=seed)
        if timed:
            e.unwrapped._kernel_time = 0.0
        t0 = time.perf_counter()
        for k in range(n_steps):
            _, _, term, trunc, _ = e.step(actions[k])
            if term or trunc:
                e.reset()
        wall = time.perf_counter() - t0
        kt = e.unwrapped._kernel_time
        e.unwrapped._kernel_time = None
        return wall, kt

    run(env, False)  # warm-up (compilation / cache load)
    wall, _ = run(env, False)
    wall_t, kernel = run(env, True)
    out = {
        "model": env.model, "scenario": env.scenario, "control_dt": env.control_dt, "n_steps": n_steps,
        "steps_per_s": n_steps / wall, "us_per_step": 1e6 * wall / n_steps,
    }
    if env.model == "flexible":
        # record the physical controls and episode ends, then replay them on the bare integrator
        ctrls = np.zeros((n_steps, CTRL_SIZE))
        resets = np.zeros(n_steps, dtype=bool)
        env.reset(seed=seed)
        for k in range(n_steps):
            _, _, term, trunc, _ = env.step(actions[k])
            ctrls[k] = env._ctrl
            if term or trunc:
                resets[k] = True
                env.reset()
        def bare_args():
            s = env.sim
            return [s.pos, s.vel, s.natural, s.n_arr, s.aux, env.n_substeps, float(s.dt), 0.0, -1.0, 0.0, 0.0, s.kp,
                    s._acc, s._mass, s._tension, s._lorentz, s._bpos, s._bvel, s._bnat]

        env.reset(seed=seed)
        args = bare_args()
        physics = 0.0
        k0 = 0
        for k in range(n_steps + 1):  # timed in stretches between episode ends
            if k == n_steps or resets[k]:
                t0 = time.perf_counter()
                for j in range(k0, min(k + 1, n_steps)):
                    args[7], args[8], args[9], args[10] = ctrls[j]
                    advance_flexible(*args)
                physics += time.perf_counter() - t0
                k0 = k + 1
                if k < n_steps:
                    env.reset()
                    args = bare_args()
        out["kernel_us_per_step"] = 1e6 * kernel / n_steps
        out["physics_us_per_step"] = 1e6 * physics / n_steps
        out["overhead_share"] = 1.0 - kernel / wall_t
        out["overhead_share_vs_physics"] = 1.0 - physics / wall
    made = gym.make(ENV_ID, control_dt=control_dt, **kwargs)
    run(made, False)
    wall_m, _ = run(made, False)
    out["steps_per_s_gym_make"] = n_steps / wall_m
    made.close()
    env.close()
    return out


if __name__ == "__main__":  # python -m tether_env.env
    import json

    print(json.dumps(benchmark_env(), indent=2))
