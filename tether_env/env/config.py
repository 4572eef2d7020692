"""The configuration of ``TetherLibration-v0``: every kwarg validated once, every derived number here.

``EnvConfig.from_kwargs(**kwargs)`` takes what ``gym.make`` passes on. Three kinds of kwargs:

* the environment's own (the fields of :class:`EnvConfig`: model, task, control interval,
  actuators, reward weights, limits);
* any field of :class:`~tether_env.sim.params.TetherParams` (``inclination_deg``, ``dipole``,
  ``axial_damping``, ``subsatellite_mass``, ...) or :class:`~tether_env.sim.params.NumericsParams`
  (``n_elements``, ``time_step``): they change the task's system, and are validated there;
* any field of :class:`~tether_env.tasks.InitialSpread` (``theta_range_deg``, ...): they change
  the task's reset noise.

The derived quantities (integrator step and substeps, episode steps, target length, the tension
at full action, the action layout, the observation scales, the compiled step's configuration)
are properties computed from the fields, nowhere else.
"""
from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field, fields, replace
from functools import cached_property

import numpy as np

from ..core.continuum import equilibrium_tension
from gymnasium import spaces

from ..core.rigid import DTAU_MAX
from ..core.envstep import COST_CLIP, CTRL_SIZE, ENV_MEASURE_SIZE, EPISODE_SIZE, OBS_BOUND, EnvBuffers, EnvKernelConfig
from ..sim.params import (
    DEFAULT_CONTROL_DT, RANDOMIZABLE, NumericsParams, TetherParams, check_real, default_time_step, param,
    randomization_text, randomized, stable_time_step_limit, validate_fields,
)
from .rewards import DEFAULT_WEIGHTS, REWARD_TERMS
from ..sim.models import MODELS
from .spaces import OBS_SIZE, ACTUATORS, ANGLE_SCALE, ATTACH_ANGLE_SCALE, LENGTH_RATE_SCALE, Codec, action_channels
from ..tasks.registry import ALIASES, DEFAULT_TASK, TASKS, InitialSpread, Task, task

_TETHER_FIELDS = frozenset(f.name for f in fields(TetherParams))
_NUMERICS_FIELDS = frozenset(f.name for f in fields(NumericsParams))
_SPREAD_FIELDS = frozenset(f.name for f in fields(InitialSpread))


@dataclass(frozen=True)
class EnvConfig:
    """The environment's own settings (ranges and meanings declared with each field)."""

    model: str = param("flexible", "simulator: the continuum model or the rigid rod", choices=MODELS)
    task: str = field(default=DEFAULT_TASK, metadata={
        "doc": "the task (:mod:`tether_env.tasks`): system, initial state, target, reference gains",
        "text": ", ".join(f"``{n!r}``" for n in (*TASKS, *ALIASES)) + " or a task added with ``register_task``"})
    control_dt: float = param(DEFAULT_CONTROL_DT, "time between actions (zero-order hold)", 0.05, 600.0, unit="s")
    duration: float | None = param(None, "episode length in ``w t``; ``None``: the task's (20 rad)", 0.0, 1000.0,
                                   low_open=True, optional=True, unit="rad")
    actuators: tuple = field(default=ACTUATORS, metadata={
        "doc": "enabled actuators; a disabled one is passive (current 0, reel locked, attachment fixed)",
        "text": f"non-empty subset of {', '.join(repr(a) for a in ACTUATORS)}"})
    theta_cost_weight: float = param(DEFAULT_WEIGHTS["theta_cost_weight"], "reward weight of ``cost_theta``", 0.0, 1e6)
    phi_cost_weight: float = param(DEFAULT_WEIGHTS["phi_cost_weight"], "reward weight of ``cost_phi``", 0.0, 1e6)
    current_cost_weight: float = param(DEFAULT_WEIGHTS["current_cost_weight"], "reward weight of ``cost_current``",
                                       0.0, 1e6)
    length_cost_weight: float = param(DEFAULT_WEIGHTS["length_cost_weight"], "reward weight of ``cost_length``",
                                      0.0, 1e6)
    deflection_cost_weight: float = param(DEFAULT_WEIGHTS["deflection_cost_weight"],
                                          "reward weight of ``cost_deflection``", 0.0, 1e6)
    thrust_cost_weight: float = param(DEFAULT_WEIGHTS["thrust_cost_weight"], "reward weight of ``cost_thrust`` "
                                      "(positive: the reward grows with the along-track drag)", 0.0, 1e6)
    obs_noise_scale: float = param(0.0, "std of Gaussian noise added to every scaled observation entry", 0.0, 10.0)
    attachment_speed: float = param(5.0, "attachment velocity at ``a = 1``; at most ``attachment_speed_limit`` "
                                    "(10 m/s)", 0.0, None, low_open=True, unit="m/s")
    max_deflection: float = param(2000.0, "termination limit on the midpoint's distance from the chord", 0.0, 1e5,
                                  low_open=True, unit="m")
    max_slack_s: float = param(60.0, "termination after this long with zero tension at the deployer without a break",
                               0.0, 1e5, unit="s")
    tension_max: float | None = param(None, "deployer tension at ``a = +1`` (at most ``tension_limit``); ``None``: "
                                      "``2 T_eq(L_f)`` = 34.9 N", 0.0, None, low_open=True, optional=True, unit="N")
    tension_ratio: float | None = param(None, "the tension channel's map: ``None``, piecewise linear (0 at ``a = -1``, "
                                        "``T_eq(l)`` at 0, ``tension_max`` at +1); a number ``R``: "
                                        "``T = T_eq(l) R^a`` (within ``tension_limit``; ``tension_max`` unused), the "
                                        "same relative resolution at every length", 1.0, 1e4, low_open=True,
                                        optional=True)
    render_exaggeration: float = param(20.0, "factor on the drawn deflection from the chord", 0.0, 1e4,
                                       low_open=True)
    mission_current: float = param(0.0, "current that always flows (an electrodynamic tether's mission current, "
                                   "e.g. for deorbit); the control current adds to it, the total within "
                                   "``+-current_limit`` (and so must this)", -100.0, 100.0, unit="A")
    attachment_law: str = param("agent", "who moves the attachment point: the agent (the ``offset`` channels) or "
                                "the wave-absorbing law (Eq. 39, Table 1 gain) inside the step, every "
                                "``inner_dt``; then the ``offset`` actuator is not an action",
                                choices=("agent", "wave_absorbing"))
    inner_dt: float = param(1.0, "period of the inner loop: the wave-absorbing law and the actuator lag are "
                            "updated this often within a control interval", 0.0, 2.0, low_open=True, unit="s")
    actuator_lag_s: float = param(0.0, "time constant of a first-order lag between the commanded and the applied "
                                  "current and tension (0: none)", 0.0, 600.0, unit="s")
    randomize: dict | None = field(default=None, metadata={
        "doc": f"domain randomization, drawn at every reset: ``{{name: half-width}}`` with names "
               f"{randomization_text()}; the agent's action and observation scales keep the nominal values",
        "text": "``None`` or a dict"})
    tether: TetherParams | None = field(default=None, metadata={"internal": True})  # None: the task's
    numerics: NumericsParams | None = field(default=None, metadata={"internal": True})
    spread: InitialSpread | None = field(default=None, metadata={"internal": True})

    def __post_init__(self):
        spec = task(self.task)  # a clear error for an unknown task before anything depends on it
        for name, value, cls in (("tether", self.tether, TetherParams), ("numerics", self.numerics, NumericsParams),
                                 ("spread", self.spread, InitialSpread)):
            if value is None:
                object.__setattr__(self, name, getattr(spec, name))
            elif not isinstance(value, cls):
                raise ValueError(f"{name} must be a {cls.__name__} or None, got {value!r}")
        _check_scales(self.tether)
        # ranges that depend on the system: checked first, so the message gives the actual bound
        object.__setattr__(self, "attachment_speed", check_real(
            "attachment_speed", self.attachment_speed, 0.0, self.tether.attachment_speed_limit, low_open=True,
            unit="m/s"))
        if self.tension_max is not None:
            object.__setattr__(self, "tension_max", check_real(
                "tension_max", self.tension_max, 0.0, self.tether.tension_limit, low_open=True, unit="N"))
        validate_fields(self)
        acts = self.actuators
        if isinstance(acts, str):
            acts = (acts,)
        try:
            acts = tuple(acts)
        except TypeError:
            raise ValueError(f"actuators must be a non-empty subset of {ACTUATORS}, got {self.actuators!r}") from None
        if not acts or any(a not in ACTUATORS for a in acts) or len(set(acts)) != len(acts):
            raise ValueError(f"actuators must be a non-empty subset of {ACTUATORS} without repeats, "
                             f"got {self.actuators!r}")
        if self.attachment_law == "wave_absorbing":
            acts = tuple(a for a in acts if a != "offset")  # the law moves the attachment
            if not acts:
                raise ValueError("actuators must keep 'current' or 'tension' when attachment_law='wave_absorbing' "
                                 "(the law drives the attachment point)")
        object.__setattr__(self, "task", spec.name)
        object.__setattr__(self, "actuators", tuple(a for a in ACTUATORS if a in acts))
        object.__setattr__(self, "mission_current", check_real(
            "mission_current", self.mission_current, -self.tether.current_limit, self.tether.current_limit, unit="A"))
        object.__setattr__(self, "randomize", _check_randomize(self.randomize))
        _check_system(self)
        _check_spread(self)
        _check_work(self)

    @classmethod
    def from_kwargs(cls, **kwargs) -> "EnvConfig":
        """Route ``gym.make`` kwargs to the environment, the task's system and its reset noise.

        An unknown name raises ``TypeError``; a bad value ``ValueError`` naming the allowed range.
        """
        if "scenario" in kwargs:  # the name this kwarg had before tasks were a registry
            if "task" in kwargs:
                raise TypeError("pass either task or its former name scenario, not both")
            warnings.warn("the kwarg 'scenario' is now called 'task'", DeprecationWarning, stacklevel=3)
            kwargs["task"] = kwargs.pop("scenario")
        own = {f.name for f in fields(cls) if not f.metadata.get("internal")}
        env_kw, tether_kw, numerics_kw, spread_kw = {}, {}, {}, {}
        for name, value in kwargs.items():
            if name in own:
                env_kw[name] = value
            elif name in _TETHER_FIELDS:
                tether_kw[name] = value
            elif name in _NUMERICS_FIELDS:
                numerics_kw[name] = value
            elif name in _SPREAD_FIELDS:
                spread_kw[name] = value
            else:
                raise TypeError(f"TetherLibration-v0 got an unexpected keyword argument {name!r}; it takes the "
                                f"fields of EnvConfig, TetherParams, NumericsParams and InitialSpread")
        spec = task(env_kw.get("task", DEFAULT_TASK))
        return cls(**env_kw, tether=spec.tether.replace(**tether_kw), numerics=spec.numerics.replace(**numerics_kw),
                   spread=replace(spec.spread, **spread_kw))

    # -- derived quantities -------------------------------------------------------------
    @cached_property
    def task_spec(self) -> Task:
        """The registered task (its system replaced by this configuration's)."""
        return task(self.task).replace(tether=self.tether, numerics=self.numerics, spread=self.spread)

    @property
    def episode_duration(self) -> float:
        """Episode length in ``w t`` [rad]: ``duration`` or the task's."""
        return task(self.task).duration if self.duration is None else float(self.duration)

    @property
    def plain(self) -> bool:
        """No mission current, wave-absorbing law or actuator lag: a step is one integrator call."""
        return self.mission_current == 0.0 and self.attachment_law == "agent" and self.actuator_lag_s == 0.0

    @property
    def n_inner(self) -> int:
        """Inner intervals per control interval (1 when :attr:`plain`): none longer than ``inner_dt``."""
        return 1 if self.plain else max(1, int(math.ceil(self.control_dt / self.inner_dt - 1e-9)))

    @cached_property
    def inner_substeps(self) -> int:
        """Integrator steps per inner interval: equal steps no longer than the model's step."""
        dt0 = self.numerics.time_step or default_time_step(self.tether, self.numerics)
        return max(1, int(math.ceil(self.control_dt / self.n_inner / dt0 - 1e-9)))

    @property
    def n_substeps(self) -> int:
        """Integrator steps per control interval."""
        return self.n_inner * self.inner_substeps

    @property
    def time_step(self) -> float:
        """The flexible model's integrator step [s], ``control_dt / n_substeps``."""
        return self.control_dt / self.n_substeps

    @property
    def lag_factor(self) -> float:
        """``1 - exp(-inner interval / actuator_lag_s)`` (1: no lag)."""
        if self.actuator_lag_s == 0.0:
            return 1.0
        return 1.0 - math.exp(-(self.control_dt / self.n_inner) / self.actuator_lag_s)

    @cached_property
    def simulator_numerics(self) -> NumericsParams:
        """The numerics the simulator is built with (its step fixed to :attr:`time_step`)."""
        return self.numerics.replace(time_step=self.time_step)

    @property
    def max_steps(self) -> int:
        """Steps of an episode: ``ceil(duration / (w control_dt))``; truncation comes after the last."""
        return int(math.ceil(self.episode_duration / (self.tether.orbit_rate * self.control_dt) - 1e-9))

    @property
    def target_length(self) -> float:
        """The task's target length [m]."""
        return task(self.task).target_length_ratio * self.tether.full_length

    @cached_property
    def full_length_tension(self) -> float:
        """``T_eq(L_f)`` [N], the tension at the deployer of the fully deployed vertical tether."""
        t = self.tether
        return float(equilibrium_tension(t.full_length, t.orbit_rate, t.subsatellite_mass, t.linear_density))

    @property
    def full_action_tension(self) -> float:
        """Deployer tension at ``a = +1`` [N]: ``tension_max`` or ``2 T_eq(L_f)``."""
        return 2.0 * self.full_length_tension if self.tension_max is None else float(self.tension_max)

    @property
    def action_names(self) -> tuple[str, ...]:
        """The action channels of the enabled actuators."""
        return action_channels(self.actuators)

    @property
    def weights(self) -> tuple[float, ...]:
        """Reward weights in the order of :data:`tether_env.env.rewards.REWARD_TERMS`."""
        return tuple(float(getattr(self, t.weight_kwarg)) for t in REWARD_TERMS)

    @property
    def reward_bound(self) -> float:
        """The largest ``|reward|`` of a step: ``w dt (COST_CLIP^2 / 2 (w_theta + w_phi + w_current + w_length)
        + COST_CLIP^2 w_deflection + COST_CLIP w_thrust)``, the costs' scaled quantities being clipped to
        ``+-COST_CLIP`` (:func:`tether_env.core.envstep.cost_terms`)."""
        w = dict(zip((t.name for t in REWARD_TERMS), self.weights))
        x = COST_CLIP
        squares = 0.5 * x * x * (w["theta"] + w["phi"] + w["current"] + w["length"]) + x * x * w["deflection"]
        return self.tether.orbit_rate * float(self.control_dt) * (squares + x * w["thrust"])

    @cached_property
    def codec(self) -> Codec:
        """The observation and action codec of this configuration."""
        t = self.tether
        scales = {
            "full_length": t.full_length, "length_rate": LENGTH_RATE_SCALE, "tension": self.full_length_tension,
            "current": t.current_limit, "attach_angle": ATTACH_ANGLE_SCALE, "offset": t.offset_limit,
            "attachment_speed": self.attachment_speed, "angle": ANGLE_SCALE, "orbit_rate": t.orbit_rate,
            "field": t.field_scale, "one": 1.0,
        }
        return Codec(scales, self.action_names, t, self.attachment_speed, self.full_action_tension,
                     float(self.tension_ratio or 0.0))

    @property
    def observation_space(self) -> spaces.Box:
        """The observation space: ``Box(-OBS_BOUND, OBS_BOUND, (OBS_SIZE,), float32)`` (a new one each time:
        a space carries its own random generator)."""
        return spaces.Box(-OBS_BOUND, OBS_BOUND, (OBS_SIZE,), dtype=np.float32)

    @property
    def action_space(self) -> spaces.Box:
        """The action space: ``Box(-1, 1, (n,), float32)``, a channel per enabled actuator (a new one each time)."""
        return spaces.Box(-1.0, 1.0, (len(self.action_names),), dtype=np.float32)

    def new_buffers(self, copies: int | None = None) -> EnvBuffers:
        """The compiled step's arrays, zeroed (:class:`tether_env.core.envstep.EnvBuffers`); with ``copies``,
        each array but the shared observation sources and scales gets a leading axis of that many copies."""
        lead = () if copies is None else (int(copies),)
        sizes = ((CTRL_SIZE, np.float64), (ENV_MEASURE_SIZE, np.float64), (OBS_SIZE, np.float32),
                 (len(REWARD_TERMS), np.float64), (CTRL_SIZE, np.float64), (EPISODE_SIZE, np.float64))
        return EnvBuffers(*(np.zeros(lead + (n,), dtype=t) for n, t in sizes), self.codec.observation_sources(),
                          self.codec.observation_scales())

    def kernel_config(self) -> EnvKernelConfig:
        """The plain-float configuration of the compiled step."""
        idx = self.codec.index
        t = self.tether
        return EnvKernelConfig(
            current_channel=idx.get("current", -1), tension_channel=idx.get("tension", -1),
            vy_channel=idx.get("attach_vy", -1), vz_channel=idx.get("attach_vz", -1),
            current_limit=float(t.current_limit), tension_limit=float(t.tension_limit),
            tension_max=self.full_action_tension,
            tension_ratio=self.codec.tension_ratio,
            attachment_speed=float(self.attachment_speed), omega=t.orbit_rate, m2=float(t.subsatellite_mass),
            rho=float(t.linear_density),
            full_length=float(t.full_length), target_length=float(self.target_length),
            dtau=t.orbit_rate * float(self.control_dt), control_dt=float(self.control_dt),
            max_slack_s=float(self.max_slack_s), max_deflection=float(self.max_deflection),
            mission_current=float(self.mission_current), wave_law=int(self.attachment_law == "wave_absorbing"),
            lag_factor=self.lag_factor, n_inner=self.n_inner, inner_substeps=self.inner_substeps,
            plain=int(self.plain),
            thrust_scale=t.orbit_rate / (float(t.current_limit) * float(t.full_length) * t.field_scale)
            if t.current_limit > 0.0 and t.field_scale > 0.0 else 0.0,
            newton_budget=self.newton_budget,
        )

    @property
    def newton_budget(self) -> float:
        """The Newton iterations one step may take (the flexible model's implicit integrator; 0 otherwise):
        :data:`NEWTON_PER_STEP` a step on average or :data:`NEWTON_FLOOR` element-iterations, the larger."""
        if self.model != "flexible" or self.numerics.integrator != "implicit":
            return 0.0
        return float(max(NEWTON_PER_STEP * self.n_substeps, NEWTON_FLOOR / self.numerics.n_elements))


# The work of one step, in units of one explicit element-step (about 25 ns on the development machine):
# an implicit element-step is 3 units a Newton iteration, 8 iterations in violent runs (measured: 75 ns
# an element and iteration); a rigid RK4 step about 16 units. A step may need at most MAX_STEP_WORK units
# (about half a second there), so that no step takes more than seconds even with every Newton solve
# at its slowest; a configuration that needs more is refused at make, with what to change.
IMPLICIT_WORK = 24.0
RIGID_WORK = 16.0
MAX_STEP_WORK = 2.0e7
# Newton solves that keep failing halve their step, down to 1/64, which can cost a hundred times
# the estimate; the implicit integrator may therefore spend at most NEWTON_PER_STEP iterations
# (backtracking passes included) per integrator step on average, or NEWTON_FLOOR element-iterations
# (about 0.75 s there), the larger, on one environment step (``EnvConfig.newton_budget``), and stops
# with its reason beyond. For the 45-element model that is 222,000 iterations a step, against 2 to 8
# per integrator step in normal and violent runs: a step of up to 70 s stays below it even if every
# solve failed and halved down to the last level (127 x 25 iterations with the default
# newton_max_iterations).
NEWTON_PER_STEP = 24.0
NEWTON_FLOOR = 1.0e7

# Limits that scale the environment's actions, observations or costs: zero is not a limit there.
_SCALE_LIMITS = (
    ("current_limit", "A", "the current's action, observation and cost scale; leave 'current' out of actuators "
                           "to switch the current off"),
    ("offset_limit", "m", "the offset observation's scale; leave 'offset' out of actuators to fix the attachment"),
    ("attachment_speed_limit", "m/s", "the bound of attachment_speed, the attachment velocity at a = 1"),
    ("dipole_strength", "T m^3", "the scale of the field observation and of the thrust cost"),
)


def _check_scales(tether: TetherParams) -> None:
    """The limits the environment divides by (:data:`_SCALE_LIMITS`) must be positive."""
    allowed = {f.name: f.metadata["allowed"] for f in fields(TetherParams)}
    for name, unit, why in _SCALE_LIMITS:
        value = getattr(tether, name)
        if not value > 0.0:
            raise ValueError(f"{name} must be in (0, {allowed[name].high:g}] {unit} for the environment ({why}), "
                             f"got {value!r}")


def _stiffest(cfg) -> TetherParams:
    """The system with the shortest axial wave transit that domain randomization can draw."""
    spec = cfg.randomize or {}
    t = cfg.tether
    ea = t.axial_stiffness * (1.0 + spec.get("axial_stiffness", 0.0))
    rho = t.linear_density * (1.0 - spec.get("linear_density", 0.0))
    return t.replace(axial_stiffness=min(ea, 1.0e10), linear_density=rho)


def _check_system(cfg) -> None:
    """The explicit integrator's step must be within its stability limit for every system the
    configuration can draw."""
    if cfg.model != "flexible" or cfg.numerics.integrator != "explicit":
        return
    limit = stable_time_step_limit(_stiffest(cfg), cfg.numerics)
    if cfg.time_step > limit:
        drawn = " (with the randomized axial_stiffness and linear_density at their extremes)" if cfg.randomize else ""
        given = cfg.numerics.time_step
        raise ValueError(f"time_step must be in (0, {limit:.4g}] s for the explicit integrator on this system, its "
                         f"stability limit{drawn}; got {'the default ' if given is None else ''}{cfg.time_step:.4g} s "
                         f"(pass a smaller time_step or integrator='implicit')")


def _check_spread(cfg) -> None:
    """The task's initial state plus its reset noise must stay within the allowed initial states
    (:class:`tether_env.sim.params.InitialConditions`, rates within +-10 w)."""
    ic = task(cfg.task).initial
    spread = cfg.spread
    w = cfg.tether.orbit_rate
    for name, angle in (("theta_range_deg", ic.theta), ("phi_range_deg", ic.phi)):
        room = 90.0 - abs(math.degrees(angle))
        if getattr(spread, name) > room:
            raise ValueError(f"{name} must be in [0, {room:g}] deg for task {cfg.task!r} (the initial angle "
                             f"{math.degrees(angle):g} deg plus the noise stays within +-90 deg), "
                             f"got {getattr(spread, name)!r}")
    room = (10.0 - max(abs(ic.theta_rate), abs(ic.phi_rate))) * w * (1.0 - 1e-9)
    if spread.rate_range > room:
        raise ValueError(f"rate_range must be in [0, {room:.4g}] rad/s for this orbit (the libration rates at reset "
                         f"stay within +-10 w, w = {w:.4g} rad/s at orbit_radius = {cfg.tether.orbit_radius:g} m), "
                         f"got {spread.rate_range!r}")


def step_work(cfg) -> float:
    """The estimated work of one step of the configuration ``cfg`` (units of :data:`MAX_STEP_WORK`)."""
    if cfg.model == "rigid":
        interval = cfg.control_dt / cfg.n_inner
        steps = max(1, math.ceil(interval * cfg.tether.orbit_rate / DTAU_MAX - 1e-9))
        return float(cfg.n_inner) * steps * RIGID_WORK
    per = IMPLICIT_WORK if cfg.numerics.integrator == "implicit" else 1.0
    return float(cfg.n_substeps) * cfg.numerics.n_elements * per


def _check_work(cfg) -> None:
    """Refuse a configuration whose steps would take more than seconds (:func:`step_work`)."""
    work = step_work(cfg)
    if work <= MAX_STEP_WORK:
        return
    advice = ["a smaller control_dt"]
    if cfg.model == "rigid":
        what = f"{cfg.n_inner:.3g} inner intervals of RK4 steps of at most {DTAU_MAX:g} rad of w t"
    else:
        what = (f"{cfg.n_substeps:.3g} {cfg.numerics.integrator} integrator steps of {cfg.time_step:.3g} s on "
                f"{cfg.numerics.n_elements} elements")
        advice.append("fewer n_elements")
        if cfg.numerics.time_step is not None:
            advice.append("a larger time_step")
        if cfg.numerics.integrator == "explicit":
            advice.append("integrator='implicit' (its step is not limited by the axial waves)")
            if cfg.tether.axial_damping > 0.0:
                advice.append("less axial_damping (it shrinks the explicit step)")
    if not cfg.plain and cfg.inner_dt < cfg.control_dt:
        advice.append("a larger inner_dt")
    raise ValueError(f"one step of control_dt = {cfg.control_dt:g} s needs an estimated {what}: {work:.3g} work "
                     f"units, more than the {MAX_STEP_WORK:.3g} a step may take (about half a second); use "
                     + ", ".join(advice))


# the randomizable fields by kind (derived from tether_env.sim.params.RANDOMIZABLE, their one home)
RELATIVE_RANDOMIZATION = tuple(r.name for r in RANDOMIZABLE if r.relative)
ANGLE_RANDOMIZATION = tuple(r.name for r in RANDOMIZABLE if not r.relative)
_RANDOMIZABLE = {r.name: r for r in RANDOMIZABLE}


def _check_randomize(spec):
    """``None`` or a dict of half-widths (see ``EnvConfig.randomize``), validated; a new dict."""
    if spec is None:
        return None
    if not isinstance(spec, dict):
        raise ValueError(f"randomize must be None or a dict of half-widths, got {spec!r}")
    out = {}
    for name, value in spec.items():
        if name not in _RANDOMIZABLE:
            allowed = ", ".join(repr(r.name) for r in RANDOMIZABLE)
            raise ValueError(f"randomize keys must be from {allowed}, got {name!r}")
        r = _RANDOMIZABLE[name]
        out[name] = check_real(f"randomize[{name!r}]", value, 0.0, r.max_half_width,
                               unit=r.unit if not r.relative else "(a fraction of the value)")
    return out


def randomized_tether(tether: TetherParams, spec: dict | None, rng) -> TetherParams:
    """``tether`` with the randomized fields drawn from ``rng`` (no draw at all when ``spec`` is empty;
    :func:`tether_env.sim.params.randomized`)."""
    return randomized(tether, spec, rng)


def arguments_table() -> str:
    """The Markdown table of the environment's own kwargs (for its documentation)."""
    rows = ["| kwarg | default | allowed | meaning |", "|---|---|---|---|"]
    for f in fields(EnvConfig):
        if f.metadata.get("internal"):
            continue
        if "allowed" in f.metadata:
            allowed = f.metadata["allowed"].describe(f.metadata.get("unit", ""))
        else:
            allowed = f.metadata["text"]
        rows.append(f"| ``{f.name}`` | ``{f.default!r}`` | {allowed} | {f.metadata['doc']} |")
    return "\n".join(rows)

