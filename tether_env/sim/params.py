"""Physical and numerical parameters, in SI units (defaults: the paper's Table 1).

Every default and every allowed range lives here, once, declared with its field (:func:`param`).
The dataclasses are frozen and validated on construction: a value out of range raises
``ValueError`` naming the parameter and its allowed range. The paper's cases (initial states,
targets, gains) are the tasks of :mod:`tether_env.tasks`.
Numba kernels never see these classes; they receive :class:`KernelParams`, a
``typing.NamedTuple`` of plain floats and ints (which numba caches and pickles well).

Reference: "Libration Control of Flexible Tethers Using Electromagnetic Forces and Movable
Attachment" (the paper), Table 1, and the physics notes.
"""
from __future__ import annotations

import decimal
import math
import numbers
from dataclasses import dataclass, field, fields, replace

import numpy as np

from ..core.params import KernelParams

MU_EARTH = 3.986004418e14  # m^3/s^2
EARTH_ROTATION_RATE = 7.2921159e-5  # rad/s
# Seconds between controller decisions (zero-order hold) unless a caller says otherwise: the
# reference laws' sampling interval and the environment's default ``control_dt`` (the evidence
# for 1 s is in the environment's documentation, "Choice of control_dt").
DEFAULT_CONTROL_DT = 1.0


def interval_text(low=None, high=None, low_open=False, high_open=False, unit: str = "") -> str:
    """``"[0, 100] A"``: an interval in the notation of the error messages and the documentation."""
    lb = "(" if (low_open or low is None) else "["
    hb = ")" if (high_open or high is None) else "]"
    text = f"{lb}{'-inf' if low is None else f'{low:g}'}, {'+inf' if high is None else f'{high:g}'}{hb}"
    return f"{text} {unit}" if unit else text


def _as_float(value):
    """``float(value)`` of a real number (``int``, ``float``, NumPy real scalars, ``Decimal``, ``Fraction``) or
    of a string that spells one; ``None`` for anything else (booleans, complex numbers, arrays, ``None``)."""
    if isinstance(value, (bool, np.bool_)):
        return None
    if isinstance(value, (numbers.Real, decimal.Decimal, str)):
        try:
            return float(value)
        except (TypeError, ValueError, OverflowError, decimal.InvalidOperation):
            return None
    return None


def check_real(name: str, value, low=None, high=None, low_open=False, high_open=False, unit: str = "") -> float:
    """Return ``float(value)``, or raise ``ValueError`` naming ``name``, its unit and the allowed range.

    A real number (``int``, ``float``, a NumPy real scalar, ``Decimal``, ``Fraction``) or a string
    that spells one (``"1e-3"``, as YAML reads it) is converted once, here; booleans, complex
    numbers, arrays, NaN and infinities are rejected. ``low``/``high`` are inclusive unless
    ``low_open``/``high_open``.
    """
    allowed = interval_text(low, high, low_open, high_open, unit)
    v = _as_float(value)
    if v is None:
        raise ValueError(f"{name} must be a real number in {allowed}, got {value!r}")
    ok = math.isfinite(v)
    if ok and low is not None:
        ok = v > low if low_open else v >= low
    if ok and high is not None:
        ok = v < high if high_open else v <= high
    if not ok:
        raise ValueError(f"{name} must be in {allowed}, got {value!r}")
    return v


def check_integer(name: str, value, low=None, high=None) -> int:
    """Return ``int(value)`` for an integer (or an integral real number, or a string of one) in
    ``[low, high]``, else raise ``ValueError`` naming ``name`` and the range."""
    v = None
    if isinstance(value, (int, np.integer)) and not isinstance(value, (bool, np.bool_)):
        v = int(value)
    elif isinstance(value, str):
        try:
            v = int(value.strip())
        except ValueError:
            f = _as_float(value)
            v = int(f) if f is not None and math.isfinite(f) and f == int(f) else None
    else:
        f = _as_float(value)
        v = int(f) if f is not None and math.isfinite(f) and f == int(f) else None
    if v is None or (low is not None and v < low) or (high is not None and v > high):
        raise ValueError(f"{name} must be an integer in {interval_text(low, high)}, got {value!r}")
    return v


@dataclass(frozen=True)
class Allowed:
    """The allowed values of one parameter: a real range (or integers in it), or a set of choices.

    It both checks a value (:meth:`check`, raising ``ValueError`` that names the parameter, its
    unit and this range) and describes itself (:meth:`describe`, for documentation tables), so
    that a range is written once, next to its parameter.
    """

    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False
    integer: bool = False
    choices: tuple | None = None
    optional: bool = False  # None is allowed too (meaning a documented default)
    unit: str = ""

    def check(self, name: str, value):
        """``value`` converted (``float``, ``int`` or the choice) if allowed, else ``ValueError`` naming
        ``name``, the unit and the range."""
        if value is None and self.optional:
            return value
        if self.choices is not None:
            if isinstance(value, str) and value in self.choices:
                return value
            raise ValueError(f"{name} must be one of {', '.join(repr(c) for c in self.choices)}, got {value!r}")
        if self.integer:
            return check_integer(name, value, self.low, self.high)
        return check_real(name, value, self.low, self.high, self.low_open, self.high_open, self.unit)

    def _interval(self) -> str:
        return interval_text(self.low, self.high, self.low_open, self.high_open)

    def describe(self, unit: str | None = None) -> str:
        """``"[0, 180] deg"``, ``"integer [2, 2000]"`` or ``"'a', 'b'"`` (for documentation tables)."""
        unit = self.unit if unit is None else unit
        if self.choices is not None:
            text = ", ".join(f"``{c!r}``" for c in self.choices)
        else:
            text = ("integer " if self.integer else "") + self._interval() + (f" {unit}" if unit else "")
        return text + (" or ``None``" if self.optional else "")


def param(default, doc: str, low=None, high=None, *, low_open=False, high_open=False, integer=False, choices=None,
          optional=False, unit: str = ""):
    """A dataclass field carrying its allowed values and its documentation (see :func:`validate_fields`)."""
    allowed = Allowed(low, high, low_open, high_open, integer, tuple(choices) if choices else None, optional, unit)
    return field(default=default, metadata={"allowed": allowed, "doc": doc, "unit": unit})


def validate_fields(obj) -> None:
    """Check every field of the dataclass ``obj`` that was declared with :func:`param`, and store the
    converted value (a number given as a string or a ``Decimal`` becomes a ``float``: numbers are
    converted once, where the parameters are built)."""
    for f in fields(obj):
        allowed = f.metadata.get("allowed")
        if allowed is not None:
            object.__setattr__(obj, f.name, allowed.check(f.name, getattr(obj, f.name)))


def fields_table(cls, names=None) -> str:
    """A Markdown table (name, default, allowed, meaning) of the :func:`param` fields of ``cls``."""
    rows = ["| name | default | allowed | meaning |", "|---|---|---|---|"]
    for f in fields(cls):
        if "allowed" not in f.metadata or (names is not None and f.name not in names):
            continue
        allowed = f.metadata["allowed"].describe(f.metadata.get("unit", ""))
        rows.append(f"| ``{f.name}`` | {f.default!r} | {allowed} | {f.metadata['doc']} |")
    return "\n".join(rows)


@dataclass(frozen=True)
class TetherParams:
    """The physical system: tether, subsatellite, orbit, geomagnetic field, actuator limits.

    Every field is in SI units (angles in degrees where the name says ``_deg``); its allowed
    range and meaning are declared with the field (``params.fields_table(TetherParams)`` prints
    them). Defaults are Table 1 of the paper.
    """

    full_length: float = param(20_000.0, "fully deployed natural tether length ``L_f`` (Table 1: 20 km)", 100.0, 1.0e6, unit="m")
    subsatellite_mass: float = param(200.0, "subsatellite mass ``m2``", 0.0, 1.0e6, low_open=True, unit="kg")
    linear_density: float = param(1.0e-3, "tether linear density ``rho`` (1 kg/km)", 0.0, 10.0, low_open=True, unit="kg/m")
    axial_stiffness: float = param(40_000.0, "axial stiffness ``EA``", 1.0, 1.0e10, unit="N")
    axial_damping: float = param(0.0, "Kelvin-Voigt material damping ``eta`` of the flexible model: the tension is "
                                 "``EA eps + eta d(eps)/dt`` while taut (0: none, as in the paper)", 0.0, 1.0e9, unit="N s")
    orbit_radius: float = param(6_600_000.0, "radius ``R`` of the mother satellite's circular orbit", 6.4e6, 1.0e8, unit="m")
    mu_earth: float = param(MU_EARTH, "Earth's gravitational parameter (the range keeps the orbit rate "
                            "``sqrt(mu / R^3)`` between 3e-8 and 2 rad/s)", 1.0e9, 1.0e21, unit="m^3/s^2")
    inclination_deg: float = param(51.2, "orbit inclination ``i``", 0.0, 180.0, unit="deg")
    node_deg: float = param(0.0, "right ascension of the ascending node ``Omega``", -360.0, 360.0, unit="deg")
    initial_latitude_argument_deg: float = param(0.0, "argument of latitude ``u`` at t = 0", -360.0, 360.0, unit="deg")
    dipole: str = param("nontilted", "geomagnetic field: non-tilted dipole (Eqs. 21-23) or tilted with Earth "
                        "rotation (Eq. 20)", choices=("nontilted", "tilted"))
    dipole_strength: float = param(8.0e15, "dipole strength ``mu_m``", 0.0, 1.0e18, unit="T m^3")
    dipole_tilt_deg: float = param(10.3, "angle ``b`` between the dipole axis (boreal pole) and Earth's axis", 0.0, 90.0,
                                   unit="deg")
    dipole_right_ascension_deg: float = param(209.0, "right ascension ``a_m0`` of the boreal pole at t = 0 (209 deg: "
                                              "12:00 UT, 1 Jan 2003, sidereal angle 280.7 deg, pole at 71.7 W)",
                                              -360.0, 360.0, unit="deg")
    earth_rotation_rate: float = param(EARTH_ROTATION_RATE, "Earth's rotation rate ``w_E``", 0.0, 1.0e-3, unit="rad/s")
    current_limit: float = param(1.75, "``|I| <= current_limit``", 0.0, 100.0, unit="A")
    offset_limit: float = param(10.0, "``|s_y|, |s_z| <= offset_limit`` for the attachment point", 0.0, 1000.0, unit="m")
    attachment_speed_limit: float = param(10.0, "bound on each attachment-velocity component", 0.0, 1000.0, unit="m/s")
    tension_limit: float = param(200.0, "largest tension the deployer can command", 0.0, 1.0e6, unit="N")
    reel_speed_limit: float = param(20.0, "largest pay-out / reel-in speed of the deployer", 0.0, 1000.0, unit="m/s")

    def __post_init__(self):
        validate_fields(self)

    # Derived quantities -------------------------------------------------------------------
    @property
    def orbit_rate(self) -> float:
        """Orbital angular velocity ``w = sqrt(mu / R^3)`` [rad/s]."""
        return math.sqrt(self.mu_earth / self.orbit_radius**3)

    @property
    def orbit_period(self) -> float:
        """Orbit period ``2 pi / w`` [s]."""
        return 2.0 * math.pi / self.orbit_rate

    @property
    def tether_mass(self) -> float:
        """Mass of the fully deployed tether ``m_t = rho L_f`` [kg] (Eq. 5 with lambda = 1)."""
        return self.linear_density * self.full_length

    @property
    def field_scale(self) -> float:
        """``mu_m / R^3`` [T], the dipole field magnitude scale of Eqs. 21-23."""
        return self.dipole_strength / self.orbit_radius**3

    def replace(self, **changes) -> "TetherParams":
        """A copy with some fields changed (validated again)."""
        return replace(self, **changes)


@dataclass(frozen=True)
class Randomizable:
    """A field of :class:`TetherParams` that domain randomization draws anew at every reset.

    A half-width ``r`` draws ``x (1 + r U(-1, 1))`` (``relative``) or ``x + r U(-1, 1)`` in the
    field's unit (absolute); a draw beyond the field's allowed range is wrapped (``wrap``: angles,
    by 720 deg into [-360, 360]) or clipped to it (so ``axial_stiffness = 1e10`` N drawn with
    ``r = 0.5`` gives at most 1e10 N, the top of its range).
    """

    name: str  # the TetherParams field, a key of ``EnvConfig.randomize``
    kernel_field: str  # the KernelParams field it sets (an entry of the kernels' system row, core.envstep.SYSTEM_FIELDS)
    relative: bool
    max_half_width: float  # allowed half-widths: [0, max_half_width] (relative: a fraction; absolute: the unit)
    unit: str = ""  # of an absolute half-width
    wrap: bool = False


#: The randomizable fields, in the order of the draws (reproducible: every reset draws them in this order).
RANDOMIZABLE = (
    Randomizable("axial_stiffness", "ea", True, 0.9),
    Randomizable("subsatellite_mass", "m2", True, 0.9),
    Randomizable("linear_density", "rho", True, 0.9),
    Randomizable("dipole_tilt_deg", "dipole_tilt", False, 180.0, "deg"),
    Randomizable("dipole_right_ascension_deg", "dipole_ra0", False, 180.0, "deg", wrap=True),
    Randomizable("node_deg", "node", False, 180.0, "deg", wrap=True),
)


def randomization_text() -> str:
    """The allowed ``randomize`` names and half-widths, in words (for documentation)."""
    groups = []
    for r in RANDOMIZABLE:
        key = (r.relative, r.max_half_width, r.unit)
        if groups and groups[-1][0] == key:
            groups[-1][1].append(r.name)
        else:
            groups.append((key, [r.name]))
    parts = []
    for (relative, high, unit), names in groups:
        kind = "relative" if relative else "absolute"
        rule = ": ``x (1 + U(-r, r))``" if relative else ""
        parts.append(f"{', '.join(f'``{n}``' for n in names)} ({kind}, in [0, {high:g}]{' ' + unit if unit else ''}{rule})")
    return " and ".join(parts)


def randomized(tether: TetherParams, half_widths: dict, rng) -> TetherParams:
    """``tether`` with the fields named in ``half_widths`` drawn from ``rng`` (see :class:`Randomizable`);
    no draw at all when ``half_widths`` is empty. One uniform draw per named field, in the order of
    :data:`RANDOMIZABLE`."""
    if not half_widths:
        return tether
    changes = {}
    for r in RANDOMIZABLE:
        if r.name in half_widths:
            u = float(rng.uniform(-1.0, 1.0))
            base = getattr(tether, r.name)
            changes[r.name] = base * (1.0 + half_widths[r.name] * u) if r.relative else base + half_widths[r.name] * u
    for r in RANDOMIZABLE:
        if r.name in changes:
            if r.wrap:
                changes[r.name] = (changes[r.name] + 360.0) % 720.0 - 360.0  # within the allowed [-360, 360]
            else:  # a relative draw is positive (half-widths below 1); clipped to the top of its range
                allowed = _TETHER_ALLOWED[r.name]
                changes[r.name] = min(max(changes[r.name], allowed.low), allowed.high)
    return tether.replace(**changes)


@dataclass(frozen=True)
class NumericsParams:
    """Discretization and integration of the continuum model (ranges declared with the fields)."""

    n_elements: int = param(45, "total number of elements ``N`` of the fully deployed tether, including those still "
                            "inside the deployer (Section II.B; Table 1: 45)", 2, 2000, integer=True)
    time_step: float | None = param(None, "integrator step; ``None`` picks :func:`default_time_step`", 0.0, 10.0,
                                    low_open=True, optional=True, unit="s")
    insert_ratio: float = param(1.5, "an element is inserted when the deployer element's natural length exceeds "
                                "``insert_ratio * L_f / N`` (the paper's ``h*``)", 1.1, 3.0)
    remove_ratio: float = param(0.5, "an element is removed when it falls below ``remove_ratio * L_f / N`` (``h**``)",
                                0.1, 0.9)
    tumble_angle_deg: float = param(90.0, "the run stops (\"tumbling\") when the chord from the attachment point to the "
                                    "subsatellite is farther than this from the local vertical", 10.0, 180.0, unit="deg")
    integrator: str = param("implicit", "time integration of the continuum model: energy-consistent implicit midpoint "
                            "(default step 1 s) or the explicit Strang splitting (step limited by the axial waves)",
                            choices=("implicit", "explicit"))
    newton_tolerance: float = param(1e-8, "implicit integrator: Newton stops when the position update is below this",
                                    1e-11, 1e-3, unit="m")
    rtol: float | None = param(None, "implicit integrator: a tolerance on each step's local error (node positions, "
                               "velocities times the step, deployed length; step doubling, "
                               ":mod:`tether_env.core.adaptive`), relative to the deployed length; steps of at most "
                               "``time_step``; ``None``: fixed steps of ``time_step`` (what it buys and costs: the "
                               "accuracy page)", 0.0, 0.1, low_open=True, optional=True)
    atol: float = param(0.0, "implicit integrator: the absolute part of the ``rtol`` tolerance (unused without "
                        "``rtol``)", 0.0, 1000.0, unit="m")
    newton_max_iterations: int = param(25, "implicit integrator: Newton iterations before a step is halved (from 5: "
                                       "with fewer, bang-bang actions make the solves fail at once)", 5, 200,
                                       integer=True)

    def __post_init__(self):
        validate_fields(self)
        if self.rtol is not None and self.integrator != "implicit":
            raise ValueError(f"rtol applies to the implicit integrator only (the explicit step is set by its "
                             f"stability limit), got rtol={self.rtol!r} with integrator={self.integrator!r}")
        if self.insert_ratio - 1.0 < self.remove_ratio - 1e-12:
            raise ValueError(
                f"insert_ratio - 1 must be >= remove_ratio so that a split element is not removed at once, "
                f"got insert_ratio={self.insert_ratio}, remove_ratio={self.remove_ratio}"
            )

    def replace(self, **changes) -> "NumericsParams":
        return replace(self, **changes)


def stable_time_step_limit(tether: TetherParams, numerics: NumericsParams) -> float:
    """Largest stable step of the Stormer-Verlet scheme for the axial (stiffest) modes [s].

    Verlet is stable for ``dt * omega_max < 2``. ``omega_max^2`` is bounded by the largest
    Gershgorin row sum of ``M^-1 K`` for the lumped chain (springs ``EA/h_j``, node masses
    ``rho (h_j + h_{j+1}) / 2``), evaluated in the worst configuration the element management
    allows: a deployer element as short as ``remove_ratio * h``. For a uniform chain this is
    ``omega_max = 2 c_axial / h`` with ``c_axial = sqrt(EA/rho)`` (physics notes, item 2.7).
    """
    h = tether.full_length / numerics.n_elements
    k = tether.axial_stiffness / h
    m = tether.linear_density * h
    r = numerics.remove_ratio
    k1 = tether.axial_stiffness / (r * h)
    m1 = tether.linear_density * (r * h + h) / 2.0
    rows = (
        4.0 * k / m,  # interior node of a uniform chain: (k + k)/m on the diagonal, k/m twice beside it
        (k1 + 2.0 * k) / m1,  # node next to the short deployer element (node 0 is prescribed)
    )
    omega_max = math.sqrt(max(rows))
    # Kelvin-Voigt damping, taken explicitly, shrinks the limit of a mode of damping ratio zeta to
    # omega dt < 2 (sqrt(1 + zeta^2) - zeta); zeta = eta omega / (2 EA) for every element.
    zeta = tether.axial_damping * omega_max / (2.0 * tether.axial_stiffness)
    return 2.0 * (math.sqrt(1.0 + zeta * zeta) - zeta) / omega_max


IMPLICIT_TIME_STEP = 1.0  # s, the implicit integrator's default step (the README's "Integrator" section)


_TIME_STEP_MAX = next(f.metadata["allowed"].high for f in fields(NumericsParams) if f.name == "time_step")  # s


def default_time_step(tether: TetherParams, numerics: NumericsParams, safety: float = 0.5) -> float:
    """Default integrator step [s]: 1 s for the implicit integrator; for the explicit one ``safety``
    times its stability limit, rounded down to 1/n s (or to whole seconds, at most the 10 s that
    ``time_step`` may be).

    The implicit step is chosen by accuracy: it resolves the axial mode (64 steps a period), the
    transverse modes and every control interval of 1 s or more, and is the cheapest per simulated
    second even in violent runs (evidence in the README, "Integrator").

    Rounding to an integer fraction of a second makes every control interval that is a whole
    number of seconds an exact number of steps. For Table 1 (N = 45, EA = 40 kN) this gives
    1/33 s = 0.0303 s against a linear stability limit of 0.0609 s.

    Why 0.5 and not closer to the limit: the linear limit holds while the tether is taut. When
    elements go slack and snap taut again (violent attachment motion, retrieval), the scheme
    heats the system at steps near the limit. Measured (random attachment velocity +-3 m/s held
    for 2 s, 1000 s, starting from a 5 deg libration): the energy-budget residual grew to
    10,000 J at 0.8 of the limit (dt = 1/21 s), 366 J at 1/24 s, 4 J at 1/27 s and stayed below
    0.6 J at 1/33 s. With +-5 m/s it still grows (405 J at 1/33 s, 71 J at 1/42 s, 1.9 J at
    1/84 s): such motion needs a smaller ``time_step``; the simulators report the residual.
    """
    if numerics.integrator == "implicit":
        return IMPLICIT_TIME_STEP
    limit = safety * stable_time_step_limit(tether, numerics)
    if limit >= 1.0:  # a very soft or heavy tether: at most the largest step a user may set
        return float(min(math.floor(limit), _TIME_STEP_MAX))
    return 1.0 / math.ceil(1.0 / limit)


_TETHER_ALLOWED = {f.name: f.metadata["allowed"] for f in fields(TetherParams) if "allowed" in f.metadata}


def kernel_params(tether: TetherParams, numerics: NumericsParams | None = None) -> KernelParams:
    """Pack the dataclasses into the NamedTuple the kernels take (floats as ``float``: one compiled signature)."""
    numerics = numerics or NumericsParams()
    h = tether.full_length / numerics.n_elements
    return KernelParams(
        omega=float(tether.orbit_rate),
        rho=float(tether.linear_density),
        ea=float(tether.axial_stiffness),
        axial_damping=float(tether.axial_damping),
        m2=float(tether.subsatellite_mass),
        full_length=float(tether.full_length),
        element_length=float(h),
        n_total=int(numerics.n_elements),
        insert_length=float(numerics.insert_ratio * h),
        remove_length=float(numerics.remove_ratio * h),
        field_scale=float(tether.field_scale),
        inclination=math.radians(tether.inclination_deg),
        node=math.radians(tether.node_deg),
        latitude_argument0=math.radians(tether.initial_latitude_argument_deg),
        tilted=1 if tether.dipole == "tilted" else 0,
        dipole_tilt=math.radians(tether.dipole_tilt_deg),
        dipole_ra0=math.radians(tether.dipole_right_ascension_deg),
        earth_rate=float(tether.earth_rotation_rate),
        current_limit=float(tether.current_limit),
        offset_limit=float(tether.offset_limit),
        attachment_speed_limit=float(tether.attachment_speed_limit),
        tension_limit=float(tether.tension_limit),
        reel_speed_limit=float(tether.reel_speed_limit),
        cos_tumble=math.cos(math.radians(numerics.tumble_angle_deg)),
        integrator=1 if numerics.integrator == "implicit" else 0,
        newton_tolerance=float(numerics.newton_tolerance),
        newton_max_iterations=int(numerics.newton_max_iterations),
        rtol=float(numerics.rtol or 0.0),
        atol=float(numerics.atol),
    )


# The allowed initial states (nondimensional rates: derivatives with respect to w t): (name, low, high, low open).
INITIAL_RANGES = (
    ("theta", -math.pi / 2, math.pi / 2, False),
    ("theta_rate", -10.0, 10.0, False),
    ("phi", -math.pi / 2, math.pi / 2, False),
    ("phi_rate", -10.0, 10.0, False),
    ("length_ratio", 0.0, 1.0, True),
    ("length_ratio_rate", -10.0, 10.0, False),
)
INITIAL_UNITS = {"theta": "rad", "phi": "rad", "theta_rate": "(nondimensional, per rad of w t)",
                 "phi_rate": "(nondimensional, per rad of w t)", "length_ratio": "(l / L_f)",
                 "length_ratio_rate": "(nondimensional, L_f w)"}


@dataclass(frozen=True)
class InitialConditions:
    """Initial state in the paper's form ``{theta, theta', phi, phi', lambda, lambda'}``.

    Angles in radians, rates are derivatives with respect to the nondimensional time ``w t``
    (as in Table 1); ``length_ratio`` is ``lambda = l / L_f`` and ``length_ratio_rate`` is
    ``lambda' = dl/dt / (L_f w)``. Use :meth:`from_si` for SI inputs.
    """

    theta: float = 0.0
    theta_rate: float = 0.0
    phi: float = 0.0
    phi_rate: float = 0.0
    length_ratio: float = 1.0
    length_ratio_rate: float = 0.0

    def __post_init__(self):
        for name, low, high, low_open in INITIAL_RANGES:
            object.__setattr__(self, name, check_real(name, getattr(self, name), low, high, low_open,
                                                      unit=INITIAL_UNITS[name]))

    @classmethod
    def from_degrees(cls, theta_deg=0.0, theta_rate=0.0, phi_deg=0.0, phi_rate=0.0, length_ratio=1.0, length_ratio_rate=0.0):
        """Angles in degrees, rates nondimensional (the notation of Table 1)."""
        return cls(math.radians(theta_deg), theta_rate, math.radians(phi_deg), phi_rate, length_ratio, length_ratio_rate)

    @classmethod
    def from_si(cls, tether: TetherParams, theta_deg=0.0, theta_rate=0.0, phi_deg=0.0, phi_rate=0.0,
                length_m=None, length_rate_mps=0.0):
        """Angles in degrees, rates in rad/s, length in m, length rate in m/s."""
        w = tether.orbit_rate
        length_m = tether.full_length if length_m is None else length_m
        return cls(math.radians(theta_deg), theta_rate / w, math.radians(phi_deg), phi_rate / w,
                   length_m / tether.full_length, length_rate_mps / (tether.full_length * w))
