"""One environment step in one compiled call: action map, integration, observation, costs.

:func:`flexible_env_step` and :func:`rigid_env_step` are the same step on the two models (the
rod has no attachment to move, so the wave-absorbing law does not apply to it, and its deployer
tension is the commanded one, so its slack is timed once a step).

The environment's measurement vector is the simulator's (:mod:`.sensors`, ``M_*``) followed by
four entries the environment knows (``E_*``: the current it commanded, the task's target length
and the orbit phase), so that every observation entry is one measurement divided by its scale
(the table in :mod:`tether_env.env.spaces`).
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit, prange

from .continuum import equilibrium_tension
from .params import KernelParams
from .integrate import advance
from .rigid import RA_IMPULSE_X, RA_IMPULSE_Y, RA_IMPULSE_Z, RA_TIME, advance_interval, measure_rigid
from .state import AUX_IMPULSE_X, AUX_IMPULSE_Y, AUX_IMPULSE_Z, SV_BACKTRACKS, SV_ITERS, SV_LIMIT, FlexibleState, FlexibleWork
from .sensors import (
    M_ANGLE_IN, M_ANGLE_OUT, M_BX, M_BY, M_BZ, M_DEFL_IN, M_DEFL_OUT, M_LENGTH, M_PHI, M_PHI_RATE,
    M_TENSION, M_THETA, M_THETA_RATE, M_TIME, MEASURE_SIZE, deployer_tension, measure,
)
from .wavelaw import attachment_velocity, eq40_tension, schedule_gain

# Entries appended to the measurement vector by the environment.
E_CURRENT = MEASURE_SIZE  # current flowing in the tether at the end of the step (mission + control) [A]
E_TARGET = MEASURE_SIZE + 1  # target length [m]
E_SIN_PHASE = MEASURE_SIZE + 2  # sin(w t)
E_COS_PHASE = MEASURE_SIZE + 3  # cos(w t)
E_CONTROL_CURRENT = MEASURE_SIZE + 4  # the control part of the current (after the actuator lag) [A]
E_IMPULSE_X, E_IMPULSE_Y, E_IMPULSE_Z = MEASURE_SIZE + 5, MEASURE_SIZE + 6, MEASURE_SIZE + 7  # Lorentz impulse [N s]
E_IMPULSE_PREVIOUS = MEASURE_SIZE + 8  # E_IMPULSE_Y at the end of the previous step [N s]
ENV_MEASURE_SIZE = MEASURE_SIZE + 9

# Cost terms, in the order of ``tether_env.env.rewards.REWARD_TERMS``.
COST_NAMES = ("theta", "phi", "current", "length", "deflection", "thrust")
DEFLECTION_SCALE = 1000.0  # m: the deflection cost is in km^2
OBS_BOUND = 1000.0  # observation entries are clipped to +-OBS_BOUND (finite Box bounds)
# Each scaled quantity of the costs is clipped to +-COST_CLIP (``cost_terms``). Within the model's ranges
# none comes near it: the angles stay within pi, the current within its limit, the length within L_f
# (so |l - l_target| / L_f <= 1), the deflection below max_deflection <= 100 km before the episode ends
# and the thrust's mean force within about twice its scale; a diverging state (deflections of 1e20 m were
# seen) is clipped there, so that |reward| <= w dt (COST_CLIP^2 / 2 (w_theta + w_phi + w_current
# + w_length) + COST_CLIP^2 w_deflection + COST_CLIP w_thrust) (``EnvConfig.reward_bound``).
COST_CLIP = 100.0

# Why an episode ends (``episode_end``): nothing, the simulator stopped, persistent slack, deflection.
END_NONE, END_SIMULATOR, END_SLACK, END_DEFLECTION = 0, 1, 2, 3
# Layout of ``EnvBuffers.episode``.
EP_SLACK, EP_DEFLECTION, EP_END = 0, 1, 2
EPISODE_SIZE = 3

# Physical control vector: current [A], tension [N] (negative: reel locked), v_y, v_z [m/s].
CTRL_CURRENT, CTRL_TENSION, CTRL_VY, CTRL_VZ = 0, 1, 2, 3
CTRL_SIZE = 4


class EnvKernelConfig(NamedTuple):
    """Plain-float configuration of the compiled environment step (built by ``EnvConfig``)."""

    current_channel: int  # action channel of the current, -1 if that actuator is off
    tension_channel: int  # action channel of the tension, -1: reel locked
    vy_channel: int  # action channel of the attachment velocity v_y, -1: fixed
    vz_channel: int  # action channel of v_z, -1: fixed
    current_limit: float  # [A], current at a = +-1
    tension_limit: float  # [N], the deployer's largest tension
    tension_max: float  # [N], tension at a = +1 (never below T_eq(l)); the piecewise-linear map only
    tension_ratio: float  # R of the ratio map T = T_eq(l) R^a; 0: the piecewise-linear map
    attachment_speed: float  # [m/s], attachment velocity at a = +-1
    omega: float  # orbit rate [rad/s]
    m2: float  # subsatellite mass [kg]
    rho: float  # linear density [kg/m]
    full_length: float  # L_f [m]
    target_length: float  # [m]
    dtau: float  # control interval in w t [rad]
    control_dt: float  # control interval [s]
    max_slack_s: float  # [s], termination after this long with zero tension at the deployer
    max_deflection: float  # [m], termination beyond this midpoint distance from the chord
    mission_current: float  # [A], flows always; the control current adds to it (total within +-current_limit)
    wave_law: int  # 1: the wave-absorbing law drives the attachment inside the step (no offset channels)
    lag_factor: float  # first-order actuator lag per inner interval, 1 - exp(-inner_dt / lag time); 1: none
    n_inner: int  # inner intervals per control interval (law and lag updated at the start of each)
    inner_substeps: int  # integrator steps per inner interval
    plain: int  # 1: no mission current, law or lag: the step is one integrator call
    thrust_scale: float  # w / (current_limit L_f mu_m / R^3) [1/(N s)], the thrust cost per unit impulse
    newton_budget: float  # Newton iterations and backtracks one step may take (implicit integrator; 0: no limit)


class EnvBuffers(NamedTuple):
    """The environment's arrays, modified in place by the compiled step.

    Attributes:
        ctrl: physical controls of the last step (``CTRL_*`` layout).
        meas: measurement vector (``M_*`` then ``E_*``), SI units.
        obs: the scaled observation (float32).
        terms: the cost terms (``COST_NAMES`` order).
        applied: the controls acting now, after the actuator lag (``CTRL_*`` layout; the current
            entry is the control part, without the mission current).
        episode: the episode's bookkeeping (``EP_*``): the time the tension at the deployer has
            been zero without a break up to now [s] (at the end of a persistent-slack step: the
            longest such stretch, the one that ended the episode), the last midpoint deflection
            [m] and the ``END_*`` code of the last step.
        obs_source: index into ``meas`` of each observation entry (int64).
        obs_scale: the scale each entry is divided by.
    """

    ctrl: np.ndarray
    meas: np.ndarray
    obs: np.ndarray
    terms: np.ndarray
    applied: np.ndarray
    episode: np.ndarray
    obs_source: np.ndarray
    obs_scale: np.ndarray


@njit(cache=True)
def tension_from_action(a, teq, tension_max, tension_limit, tension_ratio):
    """Deployer tension [N] of the tension channel's action ``a`` in [-1, 1], never above ``tension_limit``.

    ``tension_ratio = 0``: piecewise linear, ``-1 -> 0``, ``0 -> T_eq(l)``,
    ``+1 -> max(tension_max, T_eq(l))``. ``tension_ratio = R > 1``: ``T_eq(l) R^a``, the same
    relative step per unit of ``a`` at every length (``tension_max`` unused).
    """
    if tension_ratio > 0.0:
        return min(teq * tension_ratio ** a, tension_limit)
    top = max(tension_max, teq)
    return min(teq * (1.0 + a) if a <= 0.0 else teq + a * (top - teq), tension_limit)


@njit(cache=True)
def action_from_tension(tension, teq, tension_max, tension_ratio):
    """The inverse of :func:`tension_from_action` (unclipped: commands beyond the map's ends map
    beyond +-1; with the ratio map a tension of zero or less maps to ``-inf``)."""
    if tension_ratio > 0.0:
        if tension <= 0.0:
            return -math.inf
        return math.log(tension / teq) / math.log(tension_ratio)
    if tension <= teq:
        return tension / teq - 1.0
    return (tension - teq) / max(tension_max - teq, 1e-12)


@njit(cache=True)
def _clipped(action, channel):
    return min(max(action[channel], -1.0), 1.0)


@njit(cache=True)
def map_action(action, length, cfg, ctrl):
    """Clip the action to [-1, 1] and map it to physical controls in ``ctrl``; -1 if non-finite.

    ``length`` [m] is the deployed length the tension map's ``T_eq(l)`` refers to.
    """
    for k in range(action.shape[0]):
        if not math.isfinite(action[k]):
            return -1
    ctrl[CTRL_CURRENT] = 0.0 if cfg.current_channel < 0 else _clipped(action, cfg.current_channel) * cfg.current_limit
    if cfg.tension_channel < 0:
        ctrl[CTRL_TENSION] = -1.0
    else:
        teq = equilibrium_tension(length, cfg.omega, cfg.m2, cfg.rho)
        ctrl[CTRL_TENSION] = tension_from_action(_clipped(action, cfg.tension_channel), teq, cfg.tension_max,
                                                 cfg.tension_limit, cfg.tension_ratio)
    ctrl[CTRL_VY] = 0.0 if cfg.vy_channel < 0 else _clipped(action, cfg.vy_channel) * cfg.attachment_speed
    ctrl[CTRL_VZ] = 0.0 if cfg.vz_channel < 0 else _clipped(action, cfg.vz_channel) * cfg.attachment_speed
    return 0


@njit(cache=True)
def _bounded(x):
    """``x`` clipped to ``+-COST_CLIP``."""
    return min(max(x, -COST_CLIP), COST_CLIP)


@njit(cache=True)
def cost_terms(meas, cfg, terms):
    """The per-step costs (``COST_NAMES``) into ``terms``: ``1/2 x^2 w dt`` for each scaled ``x``.

    Each scaled quantity (the angles [rad], ``I / current_limit``, ``(l - l_target) / L_f``, the
    deflections in km, the thrust's mean force over ``current_limit L_f mu_m / R^3``) is clipped to
    ``+-COST_CLIP``, so that a step that ends in a diverging state cannot hand out an absurd reward;
    within the model's ranges none comes near it (see :data:`COST_CLIP`).
    """
    half_dtau = 0.5 * cfg.dtau
    th = _bounded(meas[M_THETA])
    ph = _bounded(meas[M_PHI])
    ir = _bounded(meas[E_CURRENT] / cfg.current_limit)
    le = _bounded((meas[M_LENGTH] - cfg.target_length) / cfg.full_length)
    di = _bounded(meas[M_DEFL_IN] / DEFLECTION_SCALE)
    do = _bounded(meas[M_DEFL_OUT] / DEFLECTION_SCALE)
    terms[0] = half_dtau * th * th
    terms[1] = half_dtau * ph * ph
    terms[2] = half_dtau * ir * ir
    terms[3] = half_dtau * le * le
    terms[4] = half_dtau * (di * di + do * do)
    impulse = meas[E_IMPULSE_Y] - meas[E_IMPULSE_PREVIOUS]  # over this step [N s]
    terms[5] = min(max(impulse * cfg.thrust_scale, -COST_CLIP * cfg.dtau), COST_CLIP * cfg.dtau)


@njit(cache=True)
def observe(cfg, buf):
    """Complete the measurement vector (``E_*``), encode the observation, evaluate the costs.

    ``buf.meas[:MEASURE_SIZE]`` holds the simulator's measurement and ``buf.ctrl`` the controls
    of the step; everything is written in place.
    """
    meas = buf.meas
    meas[E_CONTROL_CURRENT] = buf.applied[CTRL_CURRENT]
    meas[E_CURRENT] = total_current(buf.applied[CTRL_CURRENT], cfg)
    meas[E_TARGET] = cfg.target_length
    phase = cfg.omega * meas[M_TIME]
    meas[E_SIN_PHASE] = math.sin(phase)
    meas[E_COS_PHASE] = math.cos(phase)
    obs = buf.obs
    for k in range(obs.shape[0]):
        obs[k] = meas[buf.obs_source[k]] / buf.obs_scale[k]
    for k in range(obs.shape[0]):
        v = obs[k]
        if v > OBS_BOUND:
            obs[k] = OBS_BOUND
        elif v < -OBS_BOUND:
            obs[k] = -OBS_BOUND
    cost_terms(meas, cfg, buf.terms)


@njit(cache=True)
def total_current(control, cfg):
    """The current flowing [A]: the mission current plus the control current, within the limit."""
    if cfg.mission_current == 0.0:
        return control
    return min(max(cfg.mission_current + control, -cfg.current_limit), cfg.current_limit)


@njit(cache=True)
def lag_controls(ctrl, applied, cfg):
    """Move the applied current and tension towards the commands by ``cfg.lag_factor`` (a first-order
    lag sampled at the inner interval; ``applied`` modified in place); returns the current flowing [A].

    A locked reel (negative tension) acts at once; a tension starts lagging from its first command.
    """
    f = cfg.lag_factor
    if f >= 1.0:  # no lag: the commands act at once (exactly)
        applied[CTRL_CURRENT] = ctrl[CTRL_CURRENT]
        applied[CTRL_TENSION] = ctrl[CTRL_TENSION]
        return total_current(applied[CTRL_CURRENT], cfg)
    applied[CTRL_CURRENT] += f * (ctrl[CTRL_CURRENT] - applied[CTRL_CURRENT])
    if ctrl[CTRL_TENSION] >= 0.0 and applied[CTRL_TENSION] >= 0.0:
        applied[CTRL_TENSION] += f * (ctrl[CTRL_TENSION] - applied[CTRL_TENSION])
    else:
        applied[CTRL_TENSION] = ctrl[CTRL_TENSION]
    return total_current(applied[CTRL_CURRENT], cfg)


@njit(cache=True)
def _law_velocity(meas, current, tension, kp, cfg):
    """Attachment velocity of the wave-absorbing law (Eq. 39, Table 1 gain) from the measurement vector."""
    w = kp.omega
    if tension >= 0.0:
        t0 = tension
    else:
        t0 = eq40_tension(meas[M_THETA], meas[M_THETA_RATE] / w, meas[M_PHI], meas[M_PHI_RATE] / w, meas[M_LENGTH],
                          kp.m2, kp.rho, w)
    return attachment_velocity(meas[M_ANGLE_IN], meas[M_ANGLE_OUT], current, meas[M_THETA], meas[M_PHI],
                               meas[M_LENGTH], meas[M_BX], meas[M_BY], meas[M_BZ], t0, schedule_gain(current), True,
                               cfg.attachment_speed)


@njit(cache=True)
def flexible_env_step(state, work, kp, cfg, buf, n_sub, dt, action):
    """One environment step of the flexible model: map, integrate, measure, observe.

    ``plain`` configurations integrate ``n_sub`` steps of ``dt`` in one call. Otherwise the
    control interval is ``n_inner`` inner intervals of ``inner_substeps`` steps of ``dt``: at the
    start of each the lagged controls move towards the commands (``lag_factor``), the current
    adds to the mission current, and, with ``wave_law``, the attachment velocity is the
    wave-absorbing law's at the measurement then.

    Returns ``(code, time_s)``: -1 for a non-finite action (nothing touched), else the
    integrator's status code. ``buf.meas`` holds the previous measurement on entry (its length
    sets ``T_eq``). The implicit integrator may spend at most ``cfg.newton_budget`` Newton
    iterations on the step (``STATUS_WORK`` beyond: a bound on the work of a step whose solves
    keep failing and halving).
    """
    if map_action(action, buf.meas[M_LENGTH], cfg, buf.ctrl) < 0:
        return -1, state.aux[0]
    if cfg.newton_budget > 0.0:  # bounds the step's work: advance stops with STATUS_WORK beyond it
        work.solver[SV_LIMIT] = work.solver[SV_ITERS] + work.solver[SV_BACKTRACKS] + cfg.newton_budget
    ctrl = buf.ctrl
    applied = buf.applied
    slack_s = buf.episode[EP_SLACK]
    longest_slack_s = 0.0
    if cfg.plain == 1:
        for k in range(CTRL_SIZE):
            applied[k] = ctrl[k]
        status, t = advance(state, work, kp, n_sub, dt, ctrl[CTRL_CURRENT], ctrl[CTRL_TENSION], ctrl[CTRL_VY],
                            ctrl[CTRL_VZ])
        slack_s, longest_slack_s = slack_after(deployer_tension(state, kp), cfg.control_dt, slack_s, 0.0)
    else:
        status = 0
        t = state.aux[0]
        inner_s = cfg.control_dt / cfg.n_inner
        for _ in range(cfg.n_inner):
            current = lag_controls(ctrl, applied, cfg)
            if cfg.wave_law == 1:
                measure(state, work, kp, buf.meas)
                applied[CTRL_VY], applied[CTRL_VZ] = _law_velocity(buf.meas, current, applied[CTRL_TENSION], kp, cfg)
            else:
                applied[CTRL_VY] = ctrl[CTRL_VY]
                applied[CTRL_VZ] = ctrl[CTRL_VZ]
            status, t = advance(state, work, kp, n_sub, dt, current, applied[CTRL_TENSION], applied[CTRL_VY],
                                applied[CTRL_VZ])
            if status != 0:
                break
            # slack timed at every inner interval: sampled once a step, a step of more than
            # max_slack_s would count one slack instant as a step's worth of slack
            slack_s, longest_slack_s = slack_after(deployer_tension(state, kp), inner_s, slack_s, longest_slack_s)
    work.solver[SV_LIMIT] = 0.0  # the simulator's own advance has no limit
    buf.meas[E_IMPULSE_PREVIOUS] = buf.meas[E_IMPULSE_Y]
    measure(state, work, kp, buf.meas)
    aux = state.aux
    buf.meas[E_IMPULSE_X] = aux[AUX_IMPULSE_X]
    buf.meas[E_IMPULSE_Y] = aux[AUX_IMPULSE_Y]
    buf.meas[E_IMPULSE_Z] = aux[AUX_IMPULSE_Z]
    observe(cfg, buf)
    record_episode_end(status, cfg, buf, slack_s, longest_slack_s)
    return status, t


@njit(cache=True)
def rigid_env_step(state, aux, kp, cfg, buf, action):
    """One environment step of the rigid model: map, integrate, measure, observe.

    The mirror of :func:`flexible_env_step` on the rod (``state`` and ``aux`` of
    :mod:`.rigid`): ``plain`` configurations integrate the control interval at once; otherwise
    ``n_inner`` inner intervals, at the start of each the lagged controls moving towards the
    commands and the current adding to the mission current. The attachment velocity does not
    apply to the rod (no wave-absorbing law). The Lorentz impulse is the trapezoid over each
    interval (:func:`.rigid.advance_interval`). The reel keeps its limits (:func:`.rigid.reel_limits`:
    the length within the tether's full length, its rate within ``reel_speed_limit``, as the
    flexible model's reel). The deployer tension is the commanded one (or the
    constraint tension of a locked reel), so slack is timed from the tension at the step's end.

    Returns ``(code, time_s)`` as :func:`flexible_env_step`.
    """
    if map_action(action, buf.meas[M_LENGTH], cfg, buf.ctrl) < 0:
        return -1, aux[RA_TIME]
    ctrl = buf.ctrl
    applied = buf.applied
    status = 0
    t = aux[RA_TIME]
    if cfg.plain == 1:
        n_intervals = 1
        duration = cfg.control_dt
    else:
        n_intervals = cfg.n_inner
        duration = cfg.control_dt / cfg.n_inner
    for _ in range(n_intervals):
        if cfg.plain == 1:
            for k in range(CTRL_SIZE):
                applied[k] = ctrl[k]
            current = ctrl[CTRL_CURRENT]
        else:
            current = lag_controls(ctrl, applied, cfg)
        tension = applied[CTRL_TENSION]
        if tension >= 0.0:
            tension = min(tension, kp.tension_limit)
        current = min(max(current, -kp.current_limit), kp.current_limit)
        status, t = advance_interval(state, aux, kp, duration, current, tension, True)
        if status != 0:
            break
    buf.meas[E_IMPULSE_PREVIOUS] = buf.meas[E_IMPULSE_Y]
    measure_rigid(state, aux, kp, buf.meas)
    buf.meas[E_IMPULSE_X] = aux[RA_IMPULSE_X]
    buf.meas[E_IMPULSE_Y] = aux[RA_IMPULSE_Y]
    buf.meas[E_IMPULSE_Z] = aux[RA_IMPULSE_Z]
    observe(cfg, buf)
    slack_s, longest_slack_s = slack_after(buf.meas[M_TENSION], cfg.control_dt, buf.episode[EP_SLACK], 0.0)
    record_episode_end(status, cfg, buf, slack_s, longest_slack_s)
    return status, t


@njit(cache=True)
def slack_after(tension, interval_s, slack_s, longest_s):
    """The slack bookkeeping after an interval of ``interval_s`` [s] that ends with the deployer
    tension ``tension`` [N]: ``(unbroken slack time up to now, longest unbroken slack time)`` [s],
    from those before it (the interval counts as slack when its end is)."""
    if tension <= 0.0:
        slack_s += interval_s
        return slack_s, max(longest_s, slack_s)
    return 0.0, longest_s


@njit(cache=True)
def record_episode_end(status, cfg, buf, slack_s, longest_slack_s):
    """:func:`episode_end` of the step just taken, into ``buf.episode``; ``slack_s`` and
    ``longest_slack_s`` from :func:`slack_after` over the step's intervals."""
    ep = buf.episode
    end, ep[EP_SLACK], ep[EP_DEFLECTION] = episode_end(status, buf.meas, slack_s, longest_slack_s, cfg)
    ep[EP_END] = end


@njit(cache=True)
def episode_end(status, meas, slack_s, longest_slack_s, cfg):
    """Whether the step just taken ends the episode: ``(END_* code, slack time [s], deflection [m])``.

    ``status`` is the integrator's code of the step; ``slack_s`` the time the tension at the
    deployer has been zero without a break up to the step's end, ``longest_slack_s`` the longest
    such stretch that reached into the step (returned in place of ``slack_s`` when it ends the
    episode). The order of the checks is the order of the codes.
    """
    if status != 0:
        return END_SIMULATOR, slack_s, 0.0
    if longest_slack_s > cfg.max_slack_s:
        return END_SLACK, longest_slack_s, 0.0
    d = math.hypot(meas[M_DEFL_IN], meas[M_DEFL_OUT])
    if d > cfg.max_deflection:
        return END_DEFLECTION, slack_s, d
    return END_NONE, slack_s, d


# fields of KernelParams that domain randomization changes per episode (one row per batch copy), in
# the order of with_system's row; the TetherParams fields behind them are tether_env.sim.params.RANDOMIZABLE
# (tests/test_params.py checks that the two name the same fields)
SYSTEM_FIELDS = ("rho", "ea", "m2", "dipole_tilt", "dipole_ra0", "node")


@njit(cache=True)
def with_system(kp, row):
    """``kp`` with the ``SYSTEM_FIELDS`` taken from ``row``."""
    return KernelParams(kp.omega, row[0], row[1], kp.axial_damping, row[2], kp.full_length, kp.element_length,
                        kp.n_total, kp.insert_length, kp.remove_length, kp.field_scale, kp.inclination, row[5],
                        kp.latitude_argument0, kp.tilted, row[3], row[4], kp.earth_rate, kp.current_limit,
                        kp.offset_limit, kp.attachment_speed_limit, kp.tension_limit, kp.reel_speed_limit,
                        kp.cos_tumble, kp.integrator, kp.newton_tolerance, kp.newton_max_iterations, kp.rtol, kp.atol)


def system_row(kp) -> np.ndarray:
    """The ``SYSTEM_FIELDS`` of ``kp`` as a row (the inverse of :func:`with_system`)."""
    return np.array([getattr(kp, f) for f in SYSTEM_FIELDS], dtype=np.float64)


@njit(cache=True)
def _step_copy(i, state, work, kp, systems, cfg, buf, n_sub, dt, actions, codes):
    """Copy ``i`` of a batch: :func:`flexible_env_step` (see :func:`batched_env_step`)."""
    s = FlexibleState(state.pos[i], state.vel[i], state.natural[i], state.n_deployed[i], state.aux[i])
    w = FlexibleWork(work.acc[i], work.mass[i], work.tension[i], work.lorentz[i], work.backup_pos[i],
                     work.backup_vel[i], work.backup_nat[i], work.newton[i], work.solver[i])
    b = EnvBuffers(buf.ctrl[i], buf.meas[i], buf.obs[i], buf.terms[i], buf.applied[i], buf.episode[i],
                   buf.obs_source, buf.obs_scale)
    code, _ = flexible_env_step(s, w, with_system(kp, systems[i]), cfg, b, n_sub, dt, actions[i])
    codes[i] = code


@njit(cache=True, parallel=True)
def batched_env_step(state, work, kp, systems, cfg, buf, n_sub, dt, actions, active, codes):
    """:func:`flexible_env_step` for every active copy of a batch, in parallel.

    ``state``, ``work`` and ``buf`` hold the copies' arrays stacked on a leading axis (``buf``'s
    ``obs_source`` and ``obs_scale`` are shared); ``systems[i]`` holds copy ``i``'s system
    parameters (``SYSTEM_FIELDS`` of ``kp``, which differ between copies under domain
    randomization); copy ``i`` is advanced exactly as a single environment would be. ``actions`` is ``(B, n_actions)``; ``active`` a boolean mask of the copies
    to step. Written in place: ``codes`` (integrator status, -1 for a non-finite action) and the
    copies' buffers (``buf.episode`` holds each one's ``END_*`` code, slack time and deflection).
    """
    for i in prange(actions.shape[0]):
        if active[i]:
            _step_copy(i, state, work, kp, systems, cfg, buf, n_sub, dt, actions, codes)


@njit(cache=True)
def batched_env_step_serial(state, work, kp, systems, cfg, buf, n_sub, dt, actions, active, codes):
    """:func:`batched_env_step` on one thread (no parallel dispatch: for one copy or one thread)."""
    for i in range(actions.shape[0]):
        if active[i]:
            _step_copy(i, state, work, kp, systems, cfg, buf, n_sub, dt, actions, codes)
