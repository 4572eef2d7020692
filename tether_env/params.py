"""Physical and numerical parameters, in SI units, with the presets of the paper's Table 1.

Every default lives here, once. The dataclasses are frozen and validated on construction:
a value out of range raises ``ValueError`` naming the parameter and its allowed range.
Numba kernels never see these classes; they receive :class:`KernelParams`, a
``typing.NamedTuple`` of plain floats and ints (which numba caches and pickles well).

Reference: "Libration Control of Flexible Tethers Using Electromagnetic Forces and Movable
Attachment" (the paper), Table 1, and ``shared/physics-notes.md``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import NamedTuple

MU_EARTH = 3.986004418e14  # m^3/s^2
EARTH_ROTATION_RATE = 7.2921159e-5  # rad/s


def check_real(name: str, value, low=None, high=None, low_open=False, high_open=False) -> float:
    """Return ``float(value)``, or raise ``ValueError`` naming ``name`` and the allowed range.

    Non-numbers, booleans, NaN and infinities are rejected; ``low``/``high`` are inclusive unless
    ``low_open``/``high_open``.
    """
    lb = "(" if (low_open or low is None) else "["
    hb = ")" if (high_open or high is None) else "]"
    allowed = f"{lb}{'-inf' if low is None else f'{low:g}'}, {'+inf' if high is None else f'{high:g}'}{hb}"
    if isinstance(value, bool):
        raise ValueError(f"{name} must be a real number in {allowed}, got {value!r}")
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a real number in {allowed}, got {value!r}") from None
    ok = math.isfinite(v)
    if ok and low is not None:
        ok = v > low if low_open else v >= low
    if ok and high is not None:
        ok = v < high if high_open else v <= high
    if not ok:
        raise ValueError(f"{name} must be in {allowed}, got {value!r}")
    return v



@dataclass(frozen=True)
class TetherParams:
    """The physical system: tether, subsatellite, orbit, geomagnetic field, actuator limits.

    Attributes (SI units):
        full_length: fully deployed natural tether length ``L_f`` [m] (Table 1: 20 km).
        subsatellite_mass: ``m2`` [kg] (200 kg).
        linear_density: ``rho`` [kg/m] (1 kg/km = 1e-3 kg/m).
        axial_stiffness: ``EA`` [N] (40 kN).
        axial_damping: Kelvin-Voigt material damping ``eta`` of the flexible model [N s]: the
            tension is ``EA eps + eta d(eps)/dt`` while taut (0: none, as in the paper).
        orbit_radius: radius of the mother satellite's circular orbit ``R`` [m] (6600 km).
        mu_earth: Earth's gravitational parameter [m^3/s^2].
        inclination_deg: orbit inclination ``i`` [deg] (51.2 deg).
        node_deg: right ascension of the ascending node ``Omega`` [deg] (0).
        initial_latitude_argument_deg: argument of latitude ``u`` at t = 0 [deg] (0).
        dipole: ``"nontilted"`` (Eqs. 21-23) or ``"tilted"`` (Eq. 20 with Earth rotation).
        dipole_strength: ``mu_m`` [T m^3] (8e15 for the non-tilted model).
        dipole_tilt_deg: angle ``b`` between the dipole axis (boreal pole) and Earth's axis [deg].
        dipole_right_ascension_deg: right ascension ``a_m0`` of the boreal pole at t = 0 [deg];
            the default 209 deg is 12:00 UT, 1 Jan 2003 (sidereal angle 280.7 deg, pole at 71.7 W).
        earth_rotation_rate: ``w_E`` [rad/s].
        current_limit: ``|I| <= current_limit`` [A] (1.75 A).
        offset_limit: ``|s_y|, |s_z| <= offset_limit`` for the attachment point [m] (10 m).
        attachment_speed_limit: bound on each attachment-velocity component [m/s].
        tension_limit: largest tension the deployer can command [N].
        reel_speed_limit: largest pay-out / reel-in speed of the deployer [m/s].
    """

    full_length: float = 20_000.0
    subsatellite_mass: float = 200.0
    linear_density: float = 1.0e-3
    axial_stiffness: float = 40_000.0
    axial_damping: float = 0.0
    orbit_radius: float = 6_600_000.0
    mu_earth: float = MU_EARTH
    inclination_deg: float = 51.2
    node_deg: float = 0.0
    initial_latitude_argument_deg: float = 0.0
    dipole: str = "nontilted"
    dipole_strength: float = 8.0e15
    dipole_tilt_deg: float = 10.3
    dipole_right_ascension_deg: float = 209.0
    earth_rotation_rate: float = EARTH_ROTATION_RATE
    current_limit: float = 1.75
    offset_limit: float = 10.0
    attachment_speed_limit: float = 10.0
    tension_limit: float = 200.0
    reel_speed_limit: float = 20.0

    def __post_init__(self):
        check_real("full_length", self.full_length, 100.0, 1.0e6)
        check_real("subsatellite_mass", self.subsatellite_mass, 0.0, 1.0e6, low_open=True)
        check_real("linear_density", self.linear_density, 0.0, 10.0, low_open=True)
        check_real("axial_stiffness", self.axial_stiffness, 1.0, 1.0e10)
        check_real("axial_damping", self.axial_damping, 0.0, 1.0e9)
        check_real("orbit_radius", self.orbit_radius, 6.4e6, 1.0e8)
        check_real("mu_earth", self.mu_earth, 0.0, None, low_open=True)
        check_real("inclination_deg", self.inclination_deg, 0.0, 180.0)
        check_real("node_deg", self.node_deg, -360.0, 360.0)
        check_real("initial_latitude_argument_deg", self.initial_latitude_argument_deg, -360.0, 360.0)
        if self.dipole not in ("nontilted", "tilted"):
            raise ValueError(f"dipole must be one of 'nontilted', 'tilted', got {self.dipole!r}")
        check_real("dipole_strength", self.dipole_strength, 0.0, 1.0e18)
        check_real("dipole_tilt_deg", self.dipole_tilt_deg, 0.0, 90.0)
        check_real("dipole_right_ascension_deg", self.dipole_right_ascension_deg, -360.0, 360.0)
        check_real("earth_rotation_rate", self.earth_rotation_rate, 0.0, 1.0e-3)
        check_real("current_limit", self.current_limit, 0.0, 100.0)
        check_real("offset_limit", self.offset_limit, 0.0, 1000.0)
        check_real("attachment_speed_limit", self.attachment_speed_limit, 0.0, 1000.0)
        check_real("tension_limit", self.tension_limit, 0.0, 1.0e6)
        check_real("reel_speed_limit", self.reel_speed_limit, 0.0, 1000.0)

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
class NumericsParams:
    """Discretization and integration of the continuum model.

    Attributes:
        n_elements: total number of elements ``N`` of the fully deployed tether, including those
            still inside the deployer (Section II.B; Table 1: 45).
        time_step: integrator step [s]; ``None`` picks :func:`default_time_step`.
        insert_ratio: an element is inserted when the deployer element's natural length exceeds
            ``insert_ratio * L_f / N`` (the paper's ``h*``).
        remove_ratio: an element is removed when it falls below ``remove_ratio * L_f / N`` (``h**``).
        tumble_angle_deg: the run stops ("tumbling") when the chord from the attachment point to
            the subsatellite is farther than this from the local vertical [deg].
    """

    n_elements: int = 45
    time_step: float | None = None
    insert_ratio: float = 1.5
    remove_ratio: float = 0.5
    tumble_angle_deg: float = 90.0

    def __post_init__(self):
        if isinstance(self.n_elements, bool) or not isinstance(self.n_elements, int) or not 2 <= self.n_elements <= 2000:
            raise ValueError(f"n_elements must be an integer in [2, 2000], got {self.n_elements!r}")
        if self.time_step is not None:
            check_real("time_step", self.time_step, 0.0, 10.0, low_open=True)
        check_real("insert_ratio", self.insert_ratio, 1.1, 3.0)
        check_real("remove_ratio", self.remove_ratio, 0.1, 0.9)
        check_real("tumble_angle_deg", self.tumble_angle_deg, 10.0, 180.0)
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


def default_time_step(tether: TetherParams, numerics: NumericsParams, safety: float = 0.5) -> float:
    """Default integrator step: ``safety`` times the stability limit, rounded down to 1/n s.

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
    limit = safety * stable_time_step_limit(tether, numerics)
    if limit >= 1.0:
        return float(math.floor(limit))
    return 1.0 / math.ceil(1.0 / limit)


class KernelParams(NamedTuple):
    """Plain-float parameters for the numba kernels (derived from the dataclasses)."""

    omega: float  # orbit rate w [rad/s]
    rho: float  # linear density [kg/m]
    ea: float  # axial stiffness EA [N]
    axial_damping: float  # Kelvin-Voigt damping eta [N s]
    m2: float  # subsatellite mass [kg]
    full_length: float  # L_f [m]
    element_length: float  # h = L_f / N [m]
    n_total: int  # N
    insert_length: float  # h* [m]
    remove_length: float  # h** [m]
    field_scale: float  # mu_m / R^3 [T]
    inclination: float  # [rad]
    node: float  # [rad]
    latitude_argument0: float  # [rad]
    tilted: int  # 0 non-tilted (Eqs. 21-23), 1 tilted with Earth rotation
    dipole_tilt: float  # [rad]
    dipole_ra0: float  # [rad]
    earth_rate: float  # [rad/s]
    current_limit: float  # [A]
    offset_limit: float  # [m]
    attachment_speed_limit: float  # [m/s]
    tension_limit: float  # [N]
    reel_speed_limit: float  # [m/s]
    cos_tumble: float  # cosine of the tumble angle


def kernel_params(tether: TetherParams, numerics: NumericsParams | None = None) -> KernelParams:
    """Pack the dataclasses into the NamedTuple the kernels take."""
    numerics = numerics or NumericsParams()
    h = tether.full_length / numerics.n_elements
    return KernelParams(
        omega=tether.orbit_rate,
        rho=tether.linear_density,
        ea=tether.axial_stiffness,
        axial_damping=tether.axial_damping,
        m2=tether.subsatellite_mass,
        full_length=tether.full_length,
        element_length=h,
        n_total=int(numerics.n_elements),
        insert_length=numerics.insert_ratio * h,
        remove_length=numerics.remove_ratio * h,
        field_scale=tether.field_scale,
        inclination=math.radians(tether.inclination_deg),
        node=math.radians(tether.node_deg),
        latitude_argument0=math.radians(tether.initial_latitude_argument_deg),
        tilted=1 if tether.dipole == "tilted" else 0,
        dipole_tilt=math.radians(tether.dipole_tilt_deg),
        dipole_ra0=math.radians(tether.dipole_right_ascension_deg),
        earth_rate=tether.earth_rotation_rate,
        current_limit=tether.current_limit,
        offset_limit=tether.offset_limit,
        attachment_speed_limit=tether.attachment_speed_limit,
        tension_limit=tether.tension_limit,
        reel_speed_limit=tether.reel_speed_limit,
        cos_tumble=math.cos(math.radians(numerics.tumble_angle_deg)),
    )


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
        check_real("theta", self.theta, -math.pi / 2, math.pi / 2)
        check_real("phi", self.phi, -math.pi / 2, math.pi / 2)
        check_real("theta_rate", self.theta_rate, -10.0, 10.0)
        check_real("phi_rate", self.phi_rate, -10.0, 10.0)
        check_real("length_ratio", self.length_ratio, 0.0, 1.0, low_open=True)
        check_real("length_ratio_rate", self.length_ratio_rate, -10.0, 10.0)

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


@dataclass(frozen=True)
class Preset:
    """A Table 1 case: the system, the numerics, the initial state and the target length."""

    name: str
    tether: TetherParams
    numerics: NumericsParams
    initial: InitialConditions
    target_length_ratio: float
    duration: float  # nondimensional time w t [rad]
    description: str = ""


def _deg(theta=0.0, theta_rate=0.0, phi=0.0, phi_rate=0.0, lam=1.0, lam_rate=0.0):
    return InitialConditions.from_degrees(theta, theta_rate, phi, phi_rate, lam, lam_rate)


def _presets() -> dict[str, Preset]:
    base = TetherParams()
    num = NumericsParams()
    dep_rate = 15.0 / (base.full_length * base.orbit_rate)  # 15 m/s as lambda'
    return {
        "case1": Preset("case1", base, num, _deg(10.0, 0.0, 10.0, 0.0, 1.0, 0.0), 1.0, 20.0,
                        "Current control of librations, rigid model, inclination sweep (Figs. 3-4)"),
        "case2": Preset("case2", base, num, _deg(0.0, 0.0, 10.0, 0.0, 1.0, 0.0), 1.0, 20.0,
                        "Stationkeeping with current and wave-absorbing control (Figs. 8-11)"),
        "deployment": Preset("deployment", base, num, _deg(0.0, 0.0, 30.0, 0.0, 0.02, dep_rate), 1.0, 20.0,
                             "Deployment 0.4 km -> 20 km with tension, current and wave absorption (Figs. 12-15)"),
        "retrieval": Preset("retrieval", base, num, _deg(0.0, 0.0, 15.0, 0.0, 1.0, 0.0), 0.02, 20.0,
                            "Retrieval 20 km -> 0.4 km with tension, current and wave absorption (Figs. 16-18)"),
    }


PRESETS: dict[str, Preset] = _presets()


def preset(name: str) -> Preset:
    """Return a Table 1 preset: ``"case1"``, ``"case2"``, ``"deployment"`` or ``"retrieval"``."""
    try:
        return PRESETS[name]
    except KeyError:
        raise ValueError(f"preset must be one of {sorted(PRESETS)}, got {name!r}") from None
