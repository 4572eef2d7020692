"""The element energy of the continuum model and its discrete gradients (used by :mod:`.implicit`).

An element of natural length ``h`` stretched to ``l`` stores ``V(l, h) = EA (l - h)_+^2 / (2 h)``.
The implicit integrator's elastic force is the Gonzalez discrete gradient of ``V``:

* an element of fixed natural length pulls with ``S = (V(l1) - V(l0)) / (l1 - l0)``, written in
  closed form per slack/taut case (:func:`dq_length`), so no division by a small ``l1 - l0``;
* the deployer element, whose natural length the tension servo sets (:func:`servo_length`),
  uses the discrete gradient in the two variables ``(l, h)`` (:func:`reel_discrete_gradient`);
* Kelvin-Voigt damping adds ``eta`` times the step's strain rate while taut, the total kept
  ``>= 0`` (:func:`kelvin_voigt`): ``(l1/h1 - l0/h0)/dt``, which is ``(l1 - l0)/(dt h)`` for an
  element of fixed natural length and vanishes for the deployer element paid out or hauled in at
  constant strain (:func:`element_scalar`, :func:`interior_scalar`).

The derivation and the evidence are in the docstring of :mod:`.implicit`.
"""
from __future__ import annotations

from numba import njit


@njit(cache=True)
def dq_length(l0, l1, h, ea):
    """``(V(l1,h) - V(l0,h))/(l1 - l0)`` and its partials in ``l1`` and ``h``, ``V = EA (l-h)_+^2/(2h)``."""
    a = l1 - h
    b = l0 - h
    c = 0.5 * ea / h
    if a > 0.0 and b > 0.0:
        g = a + b
        ga = 1.0
        gb = 1.0
    elif a > 0.0:
        den = a - b
        g = a * a / den
        ga = a * (a - 2.0 * b) / (den * den)
        gb = a * a / (den * den)
    elif b > 0.0:
        den = b - a
        g = b * b / den
        ga = b * b / (den * den)
        gb = b * (b - 2.0 * a) / (den * den)
    else:
        return 0.0, 0.0, 0.0
    return c * g, c * ga, -c * g / h - c * (ga + gb)


@njit(cache=True)
def servo_length(l1, h0, dt, tension_cmd, deployed_others, kp):
    """Deployer natural length at the end of the step and ``dh1/dl1`` (0 when a limit is active)."""
    k = 1.0 / (1.0 + tension_cmd / kp.ea)
    dh = l1 * k - h0
    dhdl = k
    travel = kp.reel_speed_limit * dt
    if dh > travel:
        dh = travel
        dhdl = 0.0
    elif dh < -travel:
        dh = -travel
        dhdl = 0.0
    if deployed_others + h0 + dh > kp.full_length:
        dh = kp.full_length - deployed_others - h0
        dhdl = 0.0
    h_min = 0.25 * kp.remove_length
    if h0 + dh < h_min:
        dh = h_min - h0
        dhdl = 0.0
    return h0 + dh, dhdl




@njit(cache=True)
def taut_energy(l, h, ea):
    """Element energy ``EA (l-h)_+^2/(2h)``, its gradient and Hessian in ``(l, h)``."""
    e = l - h
    if e <= 0.0:
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    ih = 1.0 / h
    v = 0.5 * ea * e * e * ih
    vl = ea * e * ih
    vh = -0.5 * ea * e * (l + h) * ih * ih
    hll = ea * ih
    hlh = -ea * l * ih * ih
    hhh = ea * l * l * ih * ih * ih
    return v, vl, vh, hll, hlh, hhh


REEL_DG_FLOOR = 1e-6  # m: below this |(dl, dh)| the midpoint gradient is used uncorrected


@njit(cache=True)
def reel_discrete_gradient(l0, l1, h0, h1, sigma, ea):
    """Gonzalez discrete gradient of ``V(l, h)`` between ``(l0, h0)`` and ``(l1, h1)``.

    ``Q = grad V(z_m) + [dV - grad V(z_m) . dz] dz/|dz|^2``, so ``Q_l dl + Q_h dh = dV`` exactly;
    exact along paths of constant strain (the tension servo's), second order. ``sigma`` is
    ``dh1/dl1``. Returns ``(Q_l, dQ_l/dl1, Q_h)``. With ``dh = 0`` it equals the difference
    quotient ``(V(l1) - V(l0))/(l1 - l0)``.
    """
    lm = 0.5 * (l0 + l1)
    hm = 0.5 * (h0 + h1)
    _v, gl, gh, hll, hlh, hhh = taut_energy(lm, hm, ea)
    pl = l1 - l0
    ph = h1 - h0
    p2 = pl * pl + ph * ph
    dql = 0.5 * (hll + sigma * hlh)
    if p2 <= REEL_DG_FLOOR * REEL_DG_FLOOR:
        return gl, dql, gh
    v1, vl1, vh1, _a, _b, _c = taut_energy(l1, h1, ea)
    v0, _d, _e, _f, _g, _h = taut_energy(l0, h0, ea)
    nn = v1 - v0 - gl * pl - gh * ph
    c = nn / p2
    dn = (vl1 - gl - 0.5 * (hll * pl + hlh * ph)) + sigma * (vh1 - gh - 0.5 * (hlh * pl + hhh * ph))
    dc = (dn - 2.0 * c * (pl + sigma * ph)) / p2
    return gl + c * pl, dql + dc * pl + c, gh + c * ph


@njit(cache=True)
def kelvin_voigt(l0, l1, h0, h1, dhdl, dt, eta):
    """Kelvin-Voigt damping tension ``eta d(eps)/dt`` [N] over a step of ``dt`` [s], with the strain
    ``eps = l/h - 1`` of an element stretched from ``l0`` to ``l1`` [m] while its natural length goes
    from ``h0`` to ``h1`` [m] (``dhdl = dh1/dl1``, the servo's): ``eta (l1/h1 - l0/h0)/dt``, and its
    derivative in ``l1``. Constant strain (an element paid out or hauled in as ``l`` follows ``h``)
    is not damped."""
    sd = eta * (l1 / h1 - l0 / h0) / dt
    dsd = eta * (1.0 / h1 - l1 * dhdl / (h1 * h1)) / dt
    return sd, dsd


@njit(cache=True)
def element_scalar(j, l0, l1, h, dt, tension_cmd, deployed_others, kp):
    """``(S, dS/dl1, h_end, Q_h)`` of element ``j`` (servo and 2-D discrete gradient for element 1)."""
    ea = kp.ea
    h_end = h
    dhdl = 0.0
    qh = 0.0
    if j == 1 and tension_cmd >= 0.0:
        h_end, dhdl = servo_length(l1, h, dt, tension_cmd, deployed_others, kp)
        s, ds, qh = reel_discrete_gradient(l0, l1, h, h_end, dhdl, ea)
    else:
        s, ds, _unused = dq_length(l0, l1, h, ea)
    eta = kp.axial_damping
    if eta > 0.0 and s > 0.0:
        sd, dsd = kelvin_voigt(l0, l1, h, h_end, dhdl, dt, eta)
        if s + sd < 0.0:
            sd = -s
            dsd = -ds
        s += sd
        ds += dsd
    return s, ds, h_end, qh


@njit(cache=True)
def interior_scalar(l0, l1, h, dt, ea, eta):
    """``(S, dS/dl1)`` of an element of fixed natural length (discrete gradient + damping)."""
    s, ds, _unused = dq_length(l0, l1, h, ea)
    if eta > 0.0 and s > 0.0:
        sd, dsd = kelvin_voigt(l0, l1, h, h, 0.0, dt, eta)
        if s + sd < 0.0:
            sd = -s
            dsd = -ds
        s += sd
        ds += dsd
    return s, ds
