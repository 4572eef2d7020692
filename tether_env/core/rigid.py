"""Rigid-rod tether kernels (Section II.A, Eqs. 1-14), nondimensional: Eqs. 1-3 and an RK4 that resolves them.

State (nondimensional, the notation of Table 1)::

    state = [theta, theta', phi, phi', lambda, lambda'],   ()' = d/d(w t)

``theta`` is the in-plane and ``phi`` the out-of-plane libration angle [rad], ``lambda = l / L_f``
the length ratio. The tether is a straight inextensible rod from the mother satellite (the system
centre of mass, assumption 6) to the subsatellite ``m2``; its mass is ``m_t = rho lambda L_f``
(Eq. 5). The Lorentz force on a uniform current ``I`` (so ``I* = I``, Eq. 14) enters through the
generalized forces of Eqs. 12-13, with the sign of Eq. 13 corrected (physics notes, errata table):

    Q_theta = (I l^2/2) cos phi [sin phi (B_x cos theta + B_y sin theta) - B_z cos phi]   (Eq. 12)
    Q_phi   = +(I l^2/2) (B_y cos theta - B_x sin theta)                               (Eq. 13, corrected)

The field is the one at the mother satellite (:func:`tether_env.magnetic.field_at_time`), constant
along the tether as in the paper.

Time step: the RK4 kernel is run with ``dtau <= DTAU_MAX = 1e-3`` rad of orbit (0.85 s for
Table 1). Evidence (``tests/test_rigid.py``): from Case 1's initial state {10 deg, 0, 10 deg, 0,
1, 0} with fixed length and no current, the largest drift of the invariant ``E`` of notes item
2.2 over 20 rad of orbit was measured as 1.3e-4 (dtau = 0.1), 3.1e-7 (0.03), 1.3e-9 (0.01),
2.8e-12 (0.003) and 1.0e-14 (0.001, round-off level): fourth order, as expected. The test demands
1e-8, so 1e-3 leaves a margin of six orders while costing ~10 ms per 20 rad; it also resolves
the zero-order-hold current and tension histories of a controller (typically 1 s = 1.2e-3 rad).

Resolved steps: ``DTAU_MAX`` is a resolved step only while the state's own time scales are long.
Before every RK4 step the kernel evaluates :func:`inverse_time_scale` ``s`` [1/rad], the largest
of ``|theta'|``, ``|phi'|``, ``|lambda'|/lambda``, ``sqrt|theta''|``, ``sqrt|phi''|`` and
``sqrt(|lambda''|/lambda)`` (from the first RK4 stage: no extra evaluation of Eqs. 1-3). If
``dtau s <= RESOLUTION = 0.1`` the step is taken as before; otherwise the rest of the step is
split evenly into substeps of at most ``RESOLUTION / s``, ``s`` being evaluated again before each,
so that the step still ends at its own time. Measured evidence:

* Normal runs are untouched. Over the four Table 1 cases for 20 rad (zero current, constant
  currents with 1 s and 7 s holds, constant tension for deployment and retrieval, the paper's
  mission-function law) and the environment with random actions at ``control_dt`` = 1 s (three
  scenarios, ten seeds, up to 3000 steps), the largest ``dtau s`` of the fixed step was 0.019
  (deployment, law) and 0.037 (deployment, random actions, which tumbles after ~700 s): no
  substep is taken, and every state was bit-identical to the fixed-step kernel. Random actions
  held 0.5-10 s give the same; held 20 s, a deployment reels in to 160 m and spins up in its
  last two intervals before it tumbles, where the fixed step reached ``dtau s`` = 0.17 and 0.19:
  those states differ (by 3e-5 relative at the first).
* What the fixed step misses. A 1 mm tether paid out at 20 m/s has ``|lambda'|/lambda`` = 1.7e7
  per rad: ``dtau s`` = 1.7e4. Over a 600 s interval the fixed-step state reached 1e294 (length
  rate) and 1e110 rad (angles, so that ``cos theta cos phi`` no longer detected the tumble), and
  the Jacobi integral overflowed. A reel-in drives ``lambda -> 0`` and, by the conservation of
  angular momentum, ``theta' + 1 ~ 1/lambda^2``: the same blow-up at any ``control_dt``.
* Accuracy of the substeps. A free flyby of the subsatellite (massless tether, no tension, no
  current: Hill's equations, whose Jacobi constant is conserved) falling from 1 km at 23.5 m/s
  and passing the deployer at ~20 m with ``theta'`` ~ 1e3: relative drift of the Jacobi constant
  6.6e-2 with the fixed step; 3.6e-3, 1.2e-4, 4.2e-6, 1.2e-7, 5.1e-9 with ``RESOLUTION`` = 0.4,
  0.2, 0.1, 0.05, 0.025 (30 times less for each halving). At fixed length, a spin ``theta'`` =
  1000, ``phi'`` = 300 drifts the invariant ``E`` by 8.2e-3 over 1 rad with the fixed step and by
  9.3e-6 with ``RESOLUTION`` = 0.1. So 0.1 gives errors of order 1e-6 on such extreme runs while
  staying 2.7 times above the normal runs; 0.05 would leave a margin of only 1.3.
* The criterion costs little: 20 rad of Case 1 take 11-13 ms against 11-12 ms before.

``tests/test_rigid_resolution.py`` checks the flyby, the bit-identity with fixed-step RK4 on
Table 1 runs, and the values of a fuzz of edge starts.

Limit: a state whose shortest time scale is below ``DTAU_MIN / RESOLUTION`` = 1e-5 rad (8.5 ms
for Table 1) stops the run with ``STATUS_UNRESOLVED`` (reason :data:`UNRESOLVED_REASON`); the
state is left as it is (finite, ``lambda > 0``, the values of the last resolved step). Such time
scales are outside what a point subsatellite on a rod from the system's centre of mass describes:
for Table 1, the subsatellite within 17 cm of the deployer at 20 m/s, or spinning faster than 118
rad/s. A reel-in to zero length ends there; so does a start at 1 mm paying out at 20 m/s, at
once, while one at 1 m integrates (it spins up on the way back in and tumbles at 232 s). The
limit bounds the work, at most ``2 DTAU_MAX / DTAU_MIN + 1`` = 2001 substeps per step; measured,
a 20 m tether reeled in at 20 m/s under 200 N stops after 49 substeps (0.97 s), and a tumble
is caught within ``RESOLUTION`` rad of the tumble angle.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from .field import field_at_time
from .sensors import (
    M_ANGLE_IN, M_ANGLE_OUT, M_BX, M_BY, M_BZ, M_CHORD, M_DEFL_IN, M_DEFL_OUT, M_ENERGY, M_LENGTH, M_LENGTH_RATE, M_N,
    M_OFFSET_RATE_Y, M_OFFSET_RATE_Z, M_OFFSET_Y, M_OFFSET_Z, M_PHI, M_PHI_RATE, M_RANGE_RATE, M_TENSION, M_THETA,
    M_THETA_RATE, M_TIME,
)
from .status import STATUS_NONFINITE, STATUS_OK, STATUS_TUMBLING, STATUS_UNRESOLVED

DTAU_MAX = 1.0e-3  # largest RK4 step in nondimensional time w t [rad]; see the module docstring
RESOLUTION = 0.1  # largest h * inverse_time_scale of an RK4 step [-]; see the module docstring
DTAU_MIN = 1.0e-6  # smallest substep [rad of w t]; a state that needs a shorter one stops the run

N_STATE = 6
I_THETA, I_THETA_RATE, I_PHI, I_PHI_RATE, I_LAMBDA, I_LAMBDA_RATE = range(N_STATE)

# Layout of the rigid model's ``aux`` vector: the time and the controls of the last interval (what
# the measurement needs besides the state), and the Lorentz impulse accumulated since the reset.
RA_TIME = 0  # simulated time [s]
RA_CURRENT = 1  # current of the last interval [A]
RA_TENSION = 2  # deployer tension commanded over the last interval [N]; negative: reel locked
RA_IMPULSE_X, RA_IMPULSE_Y, RA_IMPULSE_Z = 3, 4, 5  # impulse of the Lorentz force [N s] (trapezoid per interval)
RIGID_AUX_SIZE = 6


@njit(cache=True)
def generalized_forces(theta, phi, length, current, bx, by, bz):
    """Generalized Lorentz forces on the rigid rod ``(Q_theta, Q_phi)`` [N m].

    Eq. (12) as printed and Eq. (13) with the corrected sign (physics notes, errata table):
    ``Q_phi = +(I l^2/2)(B_y cos theta - B_x sin theta)``. Uniform current, ``I* = I`` (Eq. 14).

    Args:
        theta, phi: libration angles [rad].
        length: tether length ``l`` [m].
        current: uniform current ``I`` [A], positive from the mother satellite to ``m2``.
        bx, by, bz: field in the orbital frame [T].
    """
    ct = math.cos(theta)
    st = math.sin(theta)
    cp = math.cos(phi)
    sp = math.sin(phi)
    half = 0.5 * current * length * length
    q_theta = half * cp * (sp * (bx * ct + by * st) - bz * cp)
    q_phi = half * (by * ct - bx * st)
    return q_theta, q_phi


@njit(cache=True)
def mass_parameters(length_ratio, rho, full_length, m2):
    """``(m_t, Gamma_1, Gamma_2, Gamma_3)`` at ``lambda = length_ratio``: Eq. (5) and Eq. (4).

    ``m_t = rho lambda L_f`` [kg] for the density ``rho`` [kg/m], ``L_f`` [m] and the subsatellite
    mass ``m2`` [kg]; the Gammas are dimensionless.
    """
    mt = rho * length_ratio * full_length
    g1 = (m2 + 0.5 * mt) / (m2 + mt / 3.0)
    g2 = mt / (2.0 * (m2 + mt))
    g3 = (m2 + 0.5 * mt) / (m2 + mt)
    return mt, g1, g2, g3


@njit(cache=True)
def length_bracket(theta, theta_rate, phi, phi_rate):
    """The bracket of Eq. (3): ``phi'^2 + (theta'+1)^2 cos^2 phi + 3 cos^2 theta cos^2 phi - 1``."""
    cp2 = math.cos(phi) ** 2
    return phi_rate * phi_rate + (theta_rate + 1.0) ** 2 * cp2 + 3.0 * math.cos(theta) ** 2 * cp2 - 1.0


@njit(cache=True)
def constraint_tension(state, kp):
    """Tension [N] that holds ``lambda'' = 0`` (Eq. 3 solved for ``u``, times ``(m2 + m_t) L_f w^2``).

    ``u = Gamma_3 lambda [phi'^2 + (theta'+1)^2 cos^2 phi + 3 cos^2 theta cos^2 phi - 1]
    - Gamma_2 lambda'^2 / lambda``. May be negative (a rod could push; a tether cannot).
    """
    lam = state[I_LAMBDA]
    lam_rate = state[I_LAMBDA_RATE]
    mt, g1, g2, g3 = mass_parameters(lam, kp.rho, kp.full_length, kp.m2)
    u = g3 * lam * length_bracket(state[I_THETA], state[I_THETA_RATE], state[I_PHI], state[I_PHI_RATE]) \
        - g2 * lam_rate * lam_rate / lam
    return u * (kp.m2 + mt) * kp.full_length * kp.omega * kp.omega


@njit(cache=True)
def rigid_rhs(state, out, current, tension, fixed_length, time_s, kp):
    """Right-hand side of Eqs. (1)-(3): writes ``d state / d tau`` (``tau = w t``) into ``out``.

    Args:
        state: ``[theta, theta', phi, phi', lambda, lambda']`` (rad, nondimensional rates).
        out: array of 6 floats, overwritten.
        current: uniform current ``I`` [A].
        tension: deployer tension ``T`` [N]; clamped at 0 here (the Python layer validates).
            Ignored when ``fixed_length`` is true.
        fixed_length: if true, ``lambda'' = 0`` (the reel holds the length; the tension is then
            the constraint force, see :func:`constraint_tension`).
        time_s: time [s] at which the field is evaluated (:func:`field_at_time`).
        kp: :class:`tether_env.params.KernelParams`.

    ``u = T / ((m2 + m_t) L_f w^2)`` (Eq. 3), ``m_t = rho lambda L_f`` (Eq. 5), Gammas of Eq. (4).
    """
    th = state[0]
    thd = state[1]
    ph = state[2]
    phd = state[3]
    lam = state[4]
    lamd = state[5]
    mt, g1, g2, g3 = mass_parameters(lam, kp.rho, kp.full_length, kp.m2)
    length = lam * kp.full_length
    w2 = kp.omega * kp.omega
    bx, by, bz = field_at_time(time_s, kp)
    q_th, q_ph = generalized_forces(th, ph, length, current, bx, by, bz)
    inertia_w2 = (kp.m2 + mt / 3.0) * length * length * w2  # (m2 + m_t/3) lambda^2 L_f^2 w^2
    sp = math.sin(ph)
    cp = math.cos(ph)
    st = math.sin(th)
    ct = math.cos(th)
    lr = lamd / lam
    out[0] = thd
    out[1] = 2.0 * (thd + 1.0) * (phd * sp / cp - g1 * lr) - 3.0 * st * ct + q_th / (inertia_w2 * cp * cp)  # Eq. (1)
    out[2] = phd
    out[3] = -2.0 * g1 * lr * phd - ((thd + 1.0) ** 2 + 3.0 * ct * ct) * sp * cp + q_ph / inertia_w2  # Eq. (2)
    out[4] = lamd
    if fixed_length:
        out[5] = 0.0
    else:
        t = tension if tension > 0.0 else 0.0
        u = t / ((kp.m2 + mt) * kp.full_length * w2)
        out[5] = -g2 * lamd * lamd / lam + g3 * lam * length_bracket(th, thd, ph, phd) - u  # Eq. (3)


@njit(cache=True)
def _state_status(state, kp):
    for k in range(N_STATE):
        if not math.isfinite(state[k]):
            return STATUS_NONFINITE
    if state[4] <= 0.0:  # zero or negative length: the equations are singular
        return STATUS_NONFINITE
    if math.cos(state[0]) * math.cos(state[2]) < kp.cos_tumble:
        return STATUS_TUMBLING
    return STATUS_OK


@njit(cache=True)
def inverse_time_scale(state, deriv):
    """Largest inverse time scale of the motion at ``state`` [1/rad of ``w t``].

    ``deriv`` is ``d state / d tau`` at ``state`` (:func:`rigid_rhs`). Returns the largest of

    * ``|theta'|``, ``|phi'|`` -- rotation rates;
    * ``|lambda'| / lambda`` -- relative length rate (it sets the Coriolis-like coefficients
      ``2 Gamma_1 lambda'/lambda`` of Eqs. 1-2, ``Gamma_1 <= 3/2``, and ``Gamma_2 lambda'/lambda``
      of Eq. 3);
    * ``sqrt|theta''|``, ``sqrt|phi''|`` -- inverse time to turn 1 rad under the angular
      accelerations of Eqs. 1-2;
    * ``sqrt(|lambda''| / lambda)`` -- inverse time for the length to change by itself under the
      acceleration of Eq. 3 (a reel-in that starts from rest).

    ``lambda > 0`` is assumed (:func:`_state_status`). A non-finite ``deriv`` gives ``inf``.
    """
    for k in range(N_STATE):
        if not math.isfinite(deriv[k]):
            return math.inf
    lam = state[4]
    r = abs(state[1])
    a = abs(state[3])
    if a > r:
        r = a
    a = abs(state[5]) / lam
    if a > r:
        r = a
    a = math.sqrt(abs(deriv[1]))
    if a > r:
        r = a
    a = math.sqrt(abs(deriv[3]))
    if a > r:
        r = a
    a = math.sqrt(abs(deriv[5]) / lam)
    if a > r:
        r = a
    return r


@njit(cache=True)
def reel_limits(state, kp):
    """The reel's limits on the rod after a step with the reel running (``state`` modified in place):
    the length stops at the tether's full length (``lambda <= 1``: the reel brakes to rest there,
    ``lambda' <= 0``) and the length rate stays within ``+-reel_speed_limit``, as the flexible
    model's reel (:func:`tether_env.core.continuum.reel_servo`)."""
    if state[I_LAMBDA] > 1.0:
        state[I_LAMBDA] = 1.0
        if state[I_LAMBDA_RATE] > 0.0:
            state[I_LAMBDA_RATE] = 0.0
    v_max = kp.reel_speed_limit / (kp.full_length * kp.omega)
    if state[I_LAMBDA_RATE] > v_max:
        state[I_LAMBDA_RATE] = v_max
    elif state[I_LAMBDA_RATE] < -v_max:
        state[I_LAMBDA_RATE] = -v_max


@njit(cache=True)
def advance_rigid(state, time_s, n_steps, dtau, current, tension, fixed_length, kp, limits=False):
    """Advance ``state`` over ``n_steps`` steps of ``dtau`` (nondimensional time) with classical RK4.

    ``state`` is **modified in place**. A step whose ``dtau`` resolves the state
    (``dtau * inverse_time_scale <= RESOLUTION``, see the module docstring) is one RK4 step, as
    it always was. Otherwise it is split into substeps ``h <= RESOLUTION / inverse_time_scale``,
    the scale being evaluated again before each substep and the remaining part of the step
    divided evenly, so that the step still ends exactly at ``time_s + (n + 1) dtau / w``. The field
    is evaluated at each RK4 stage time ``t + c h / w`` (``c`` = 0, 1/2, 1/2, 1).

    The run stops with

    * ``STATUS_UNRESOLVED`` when a substep would have to be shorter than ``DTAU_MIN`` (the state
      approaches a singularity of Eqs. 1-3: the length going to zero, or rates without bound);
      the state is left as it is, finite, with ``lambda > 0``;
    * ``STATUS_NONFINITE`` when a state entry becomes non-finite or ``lambda <= 0`` (not expected
      once the steps are resolved); the state before that (sub)step is restored;
    * ``STATUS_TUMBLING`` if ``cos(theta) cos(phi) < kp.cos_tumble`` (the tumbling state, which is
      finite, is kept).

    At most ``2 dtau / DTAU_MIN + 1`` substeps are taken per step.

    Args:
        state: ``[theta, theta', phi, phi', lambda, lambda']``, modified in place.
        time_s: time at the start [s].
        n_steps: number of steps.
        dtau: step in ``w t`` [rad]; see ``DTAU_MAX``.
        current, tension, fixed_length, kp: as in :func:`rigid_rhs`.
        limits: apply the reel's limits (:func:`reel_limits`) after every (sub)step when the
            length is free (the environment's step does; the simulator API does not, so that its
            recorded runs stay as they were).

    Returns:
        ``(status_code, time_s)``: a status code of :mod:`tether_env.simulation` and the time [s]
        of the state left in ``state``.
    """
    k1 = np.empty(N_STATE)
    k2 = np.empty(N_STATE)
    k3 = np.empty(N_STATE)
    k4 = np.empty(N_STATE)
    tmp = np.empty(N_STATE)
    saved = np.empty(N_STATE)
    w = kp.omega
    dt_s = dtau / w
    t0 = time_s
    t = time_s
    for n in range(n_steps):
        t = t0 + n * dt_s
        t_step = t
        done = 0.0  # part of this step already taken [rad]
        rigid_rhs(state, k1, current, tension, fixed_length, t, kp)
        while True:
            rate = inverse_time_scale(state, k1)
            remaining = dtau - done
            if remaining * rate <= RESOLUTION:  # resolved: the rest of the step at once
                h = remaining
                last = True
            else:
                h_max = RESOLUTION / rate
                if not h_max >= DTAU_MIN:  # unresolvable (or a non-finite rate): stop here
                    return STATUS_UNRESOLVED, t
                m = math.ceil(remaining / h_max)
                last = m <= 1
                h = remaining / m
            dt_h = h / w
            for k in range(N_STATE):
                saved[k] = state[k]
            for k in range(N_STATE):
                tmp[k] = state[k] + 0.5 * h * k1[k]
            rigid_rhs(tmp, k2, current, tension, fixed_length, t + 0.5 * dt_h, kp)
            for k in range(N_STATE):
                tmp[k] = state[k] + 0.5 * h * k2[k]
            rigid_rhs(tmp, k3, current, tension, fixed_length, t + 0.5 * dt_h, kp)
            for k in range(N_STATE):
                tmp[k] = state[k] + h * k3[k]
            rigid_rhs(tmp, k4, current, tension, fixed_length, t + dt_h, kp)
            for k in range(N_STATE):
                state[k] = state[k] + h / 6.0 * (k1[k] + 2.0 * k2[k] + 2.0 * k3[k] + k4[k])
            if limits and not fixed_length:
                reel_limits(state, kp)
            if last:
                t_new = t0 + (n + 1) * dt_s
            else:
                done = done + h
                t_new = t_step + done / w
            code = _state_status(state, kp)
            if code != STATUS_OK:
                if code == STATUS_NONFINITE:
                    for k in range(N_STATE):
                        state[k] = saved[k]
                    return code, t
                return code, t_new
            t = t_new
            if last:
                break
            rigid_rhs(state, k1, current, tension, fixed_length, t, kp)
    return STATUS_OK, t


@njit(cache=True)
def jacobi_integral(state, kp):
    """Jacobi integral of the straight inextensible rod [J].

    ``J = 1/2 I_r w^2 [phi'^2 + theta'^2 cos^2 phi - (3 cos^2 theta cos^2 phi - sin^2 phi)]`` with
    ``I_r = (m2 + m_t/3) l^2``: the continuum Jacobi integral of physics notes item 2.3 for a
    straight rigid tether. ``E`` of item 2.2 equals ``2 J / (I_r w^2) + 3``.
    """
    th = state[0]
    thd = state[1]
    ph = state[2]
    phd = state[3]
    lam = state[4]
    mt = kp.rho * lam * kp.full_length
    length = lam * kp.full_length
    ir = (kp.m2 + mt / 3.0) * length * length
    cp2 = math.cos(ph) ** 2
    sp2 = math.sin(ph) ** 2
    return 0.5 * ir * kp.omega ** 2 * (phd * phd + thd * thd * cp2 - (3.0 * math.cos(th) ** 2 * cp2 - sp2))


@njit(cache=True)
def lorentz_resultant(state, time_s, current, kp):
    """Lorentz force ``I l (t x B)`` on the rod [N] at ``time_s`` [s] (the field at the mother satellite)."""
    th = state[I_THETA]
    ph = state[I_PHI]
    length = state[I_LAMBDA] * kp.full_length
    bx, by, bz = field_at_time(time_s, kp)
    cx = length * (math.cos(th) * math.cos(ph))
    cy = length * (math.sin(th) * math.cos(ph))
    cz = length * math.sin(ph)
    return current * (cy * bz - cz * by), current * (cz * bx - cx * bz), current * (cx * by - cy * bx)


@njit(cache=True)
def advance_interval(state, aux, kp, duration_s, current, tension, limits=False):
    """Advance by ``duration_s`` [s] under constant controls: RK4 steps of at most ``DTAU_MAX``.

    ``current`` [A] (already within the limit), ``tension`` [N] (negative: the reel is locked,
    ``lambda'`` is set to 0 first and held there). ``state`` and ``aux`` (layout ``RA_*``) are
    modified in place: the time, the controls the measurement needs, and the impulse of the
    Lorentz force over the interval by the trapezoid rule (at the interval's start and at the
    time the run reached). ``limits``: the reel's limits (:func:`reel_limits`). Returns
    ``(status, time_s)`` of :func:`advance_rigid`.
    """
    w = kp.omega
    n_steps = max(1, int(math.ceil(duration_s * w / DTAU_MAX - 1e-9)))
    dtau = duration_s * w / n_steps
    fixed = tension < 0.0
    t0 = aux[RA_TIME]
    f0x, f0y, f0z = lorentz_resultant(state, t0, current, kp)
    if fixed:
        state[I_LAMBDA_RATE] = 0.0
    aux[RA_CURRENT] = current
    aux[RA_TENSION] = -1.0 if fixed else tension
    code, t = advance_rigid(state, t0, n_steps, dtau, current, 0.0 if fixed else tension, fixed, kp, limits)
    if code == STATUS_OK:
        aux[RA_TIME] = t0 + duration_s  # exact, no accumulated round-off from the steps
    else:
        aux[RA_TIME] = t
    f1x, f1y, f1z = lorentz_resultant(state, aux[RA_TIME], current, kp)
    half = 0.5 * duration_s
    aux[RA_IMPULSE_X] += half * (f0x + f1x)
    aux[RA_IMPULSE_Y] += half * (f0y + f1y)
    aux[RA_IMPULSE_Z] += half * (f0z + f1z)
    return code, t


@njit(cache=True)
def measure_rigid(state, aux, kp, out):
    """The measurement vector of the rod (layout :mod:`.sensors` ``M_*``, SI units) into ``out``.

    The tension at the deployer is the commanded one, or with the reel locked the constraint
    tension of Eq. 3; the rod has no offset, attachment angle or deflection (zeros), one element,
    and its chord is its length. ``out`` may be longer than ``MEASURE_SIZE``.
    """
    w = kp.omega
    lf = kp.full_length
    t = aux[RA_TIME]
    length = state[I_LAMBDA] * lf
    out[M_TIME] = t
    out[M_THETA] = state[I_THETA]
    out[M_PHI] = state[I_PHI]
    out[M_THETA_RATE] = state[I_THETA_RATE] * w
    out[M_PHI_RATE] = state[I_PHI_RATE] * w
    out[M_LENGTH] = length
    out[M_LENGTH_RATE] = state[I_LAMBDA_RATE] * lf * w
    out[M_TENSION] = constraint_tension(state, kp) if aux[RA_TENSION] < 0.0 else aux[RA_TENSION]
    out[M_OFFSET_Y] = 0.0
    out[M_OFFSET_Z] = 0.0
    out[M_OFFSET_RATE_Y] = 0.0
    out[M_OFFSET_RATE_Z] = 0.0
    out[M_ANGLE_IN] = 0.0
    out[M_ANGLE_OUT] = 0.0
    out[M_DEFL_IN] = 0.0
    out[M_DEFL_OUT] = 0.0
    out[M_ENERGY] = jacobi_integral(state, kp)
    bx, by, bz = field_at_time(t, kp)
    out[M_BX] = bx
    out[M_BY] = by
    out[M_BZ] = bz
    out[M_N] = 1.0
    out[M_CHORD] = length
    out[M_RANGE_RATE] = state[I_LAMBDA_RATE] * lf * w
