"""Gymnasium environment ``TetherLibration-v0`` on the flexible (or rigid) tether simulator.

The documentation is the docstring of :class:`TetherLibrationEnv`; its tables are printed from
the tables the code runs on (:mod:`tether_env.env.spaces`, :mod:`tether_env.env.rewards`,
:mod:`tether_env.env.config`, :mod:`tether_env.tasks`). The environment drives either model
through the simulator interface (:class:`tether_env.sim.simulation.Simulator`): each step is one
compiled call (:func:`tether_env.core.envstep.flexible_env_step` or
:func:`tether_env.core.envstep.rigid_env_step`).
"""
from __future__ import annotations

import math
import string

import gymnasium as gym
import numpy as np

from ..core.envstep import (
    END_DEFLECTION, END_NONE, END_SIMULATOR, END_SLACK, OBS_BOUND, E_CONTROL_CURRENT, E_CURRENT, E_IMPULSE_X,
    E_IMPULSE_Z, EP_DEFLECTION, EP_END, EP_SLACK, EnvBuffers, observe,
)
from ..core.envstep import COST_CLIP
from ..core.status import STATUS_MESSAGES
from ..core.sensors import (
    M_ANGLE_IN, M_ANGLE_OUT, M_DEFL_IN, M_DEFL_OUT, M_ENERGY, M_LENGTH, M_LENGTH_RATE, M_OFFSET_Y, M_OFFSET_Z, M_PHI,
    M_PHI_RATE, M_TENSION, M_THETA, M_THETA_RATE, M_TIME,
)
from ..sim.models import make_simulator
from ..sim.params import InitialConditions, NumericsParams, check_real, fields_table
from ..sim.simulation import Controls
from ..tasks.registry import TASKS, InitialSpread, task
from .config import MAX_STEP_WORK, EnvConfig, arguments_table, randomized_tether
from .registration import ENV_ID
from .rewards import COST_INFO_KEYS, reward, reward_table
from .spaces import OBS_SIZE, Codec

INITIAL_KEYS = ("theta_deg", "theta_rate", "phi_deg", "phi_rate", "length_m", "length_rate_mps")


def initial_range(key: str, tether) -> tuple:
    """``(low, high, low_open, unit)`` of the reset option ``options["initial"][key]`` in its own unit: the
    allowed initial states of :class:`tether_env.sim.params.InitialConditions` (angles within +-90 deg,
    rates within +-10 w, the length in (0, L_f]) converted with the system's orbit rate ``w``."""
    w = tether.orbit_rate
    lf = tether.full_length
    return {"theta_deg": (-90.0, 90.0, False, "deg"), "phi_deg": (-90.0, 90.0, False, "deg"),
            "theta_rate": (-10.0 * w, 10.0 * w, False, "rad/s"), "phi_rate": (-10.0 * w, 10.0 * w, False, "rad/s"),
            "length_m": (0.0, lf, True, "m"), "length_rate_mps": (-10.0 * lf * w, 10.0 * lf * w, False, "m/s")}[key]


def as_action(action, shape: tuple, name: str = "action") -> np.ndarray:
    """``action`` as a float64 array of ``shape`` (the action space's, or the batch's), or ``ValueError``.

    Real numbers only (integers, floats, NumPy real arrays or anything that converts to one, e.g. a
    list or a tensor); complex numbers, booleans, strings, dicts and other objects are refused with a
    message naming the action, as is an array of another size. A non-finite entry is refused later, by
    the compiled step, which leaves the state untouched.
    """
    try:
        raw = np.asarray(action)
    except (TypeError, ValueError) as e:  # ragged sequences
        raise ValueError(f"{name} must be an array of real numbers of shape {shape}, got {action!r:.200} ({e})") from None
    if raw.dtype.kind not in "iuf":
        raise ValueError(f"{name} must be an array of real numbers of shape {shape}, got {action!r:.200} "
                         f"(dtype {raw.dtype})")
    a = np.array(raw, dtype=np.float64, order="C")  # a new array: the compiled step's exact argument type
    if a.shape != shape:
        if a.size != int(np.prod(shape)):
            raise ValueError(f"{name} must have shape {shape}, got {np.shape(action)}")
        a = a.reshape(shape)
    return a


def _tasks_table() -> str:
    rows = ["| task | initial ``theta, theta', phi, phi'`` [deg, nondimensional], ``l`` [km], ``dl/dt`` [m/s] "
            "| target length | description |", "|---|---|---|---|"]
    for t in TASKS.values():
        ic = t.initial
        w = t.tether.orbit_rate
        rows.append(f"| ``\"{t.name}\"`` | {math.degrees(ic.theta):g}, {ic.theta_rate:g}, {math.degrees(ic.phi):g}, "
                    f"{ic.phi_rate:g}, {ic.length_ratio * t.tether.full_length / 1000:g} km, "
                    f"{ic.length_ratio_rate * t.tether.full_length * w:.3g} m/s | "
                    f"{t.target_length / 1000:g} km | {t.description} |")
    return "\n".join(rows)


_DOC = string.Template(r"""Libration and transverse-wave control of a 20 km electrodynamic space tether.

    ## Description

    A subsatellite (200 kg) hangs on a 20 km tether (1 kg/km, EA = 40 kN) below or above a
    mother satellite in a 6600 km circular orbit, inclined 51.2 deg. Gravity gradient holds the
    tether near the local vertical; disturbed, it librates in the orbit plane (angle ``theta``,
    period 3081 s) and out of it (``phi``, 2668 s). Three actuators, as in "Libration Control of
    Flexible Tethers Using Electromagnetic Forces and Movable Attachment" (Table 1): an electric
    current in the tether whose Lorentz force ``I l (t x B)`` in the geomagnetic field damps the
    librations (Section III.A), the deployer tension (deployment and retrieval), and a movable
    attachment point (+-10 m) that can absorb transverse waves (Section III.B). The dynamics are
    those of :class:`tether_env.sim.flexible.FlexibleSimulator` (a 45-element continuum model with
    deployment; default) or :class:`tether_env.sim.rigid.RigidSimulator` (rigid rod). The agent only
    sees what sensors at the deployer and on the subsatellite would give.

    Tasks (``task``; the registry :mod:`tether_env.tasks`):

    $tasks

    ## Action Space

    ``Box(-1, 1, (n,), float32)``, one channel per enabled actuator, in this order (channels of
    disabled actuators are absent). Finite values outside [-1, 1] are clipped; a non-finite
    action raises ``ValueError`` and leaves the state untouched. Controls are held constant
    (zero-order hold) for ``control_dt`` seconds.

    $actions

    ``T_eq(l) = 3 w^2 l (m2 + rho l / 2)`` is the equilibrium tension at the deployed length ``l``
    at the start of the step (17.47 N at 20 km), so ``a = 0`` is neutral and ``a = -1`` zero
    tension; ``a = +1`` is ``tension_max`` (default ``2 T_eq(L_f)`` = 34.9 N, so at full length the
    map is ``T_eq (1 + a)`` throughout, while a short tether can still be braked hard, as the
    deployment law needs: about 18 N at 0.4 km where ``T_eq`` is 0.33 N). That map is coarse on a
    short tether (there ``a = +0.01`` adds about one ``T_eq``); ``tension_ratio = R`` maps
    ``T = T_eq(l) R^a`` instead, the same relative step at every length (``R = 4``: ``T_eq / 4`` to
    ``4 T_eq``, within ``tension_limit``), for learners whose exploration noise is in action units.
    The deployer is a tension servo (reel speed up to 20 m/s). Early termination carries no penalty in the reward (all
    terms are costs); for training add one (``train.py --failure-penalty``). The attachment
    offset is kept within +-10 m by the simulator, which stops only the outward motion at the
    limit. A disabled actuator is passive: current 0, reel locked (fixed natural length),
    attachment fixed. The rigid model ignores the attachment velocity.

    ## Observation Space

    ``Box(-1000, 1000, (22,), float32)``, sensor quantities only (no node states), each divided by
    the scale below (``w`` = orbit rate 1.1775e-3 rad/s, ``L_f`` = 20 km) and clipped to +-1000
    (reached only far outside normal operation). Optional Gaussian noise of standard deviation
    ``obs_noise_scale`` is added to every scaled entry. The codec is
    ``env.unwrapped.config.codec`` (:class:`tether_env.env.spaces.Codec`): ``codec.decode(obs)``
    gives the SI values back.

    $observations

    For the rigid model entries 4-9 are zero.

    ## Rewards

    ``reward = -sum_k w_k c_k`` over the per-step costs below (:mod:`tether_env.env.rewards`),
    evaluated at the end of the step, in the spirit of Eqs. 43-46 (``J = 1/2 int x^2 d(w t)``) so
    that the episode sums approximate the paper's J-integrals:

    $rewards

    ``dt = control_dt``; ``d_in, d_out`` are the midpoint's distances from the chord. The current
    weight is chosen so that the paper's controller scores better than doing nothing: measured on
    10 stationkeeping episodes (current + attachment, 2 s steps), the reference policy's
    ``J_theta + J_phi`` is 0.045 against 0.164 with zero action, for ``J_I`` = 12.8 A^2 rad; with
    a weight of 0.05 the current term (0.21) made the zero action's return the best (-0.16 against
    -0.31), with 0.005 the reference's is (about -0.12). The reward is computed in Python from
    the ``info`` terms in the order above, so it equals the negative weighted sum exactly. It is a
    Python ``float``.

    The reward is bounded: each scaled quantity of the costs (the angles [rad], ``I / current_limit``,
    ``(l - l_target) / L_f``, the deflections in km, the thrust's mean force over its scale) is
    clipped to ``+-COST_CLIP`` = $cost_clip (:data:`tether_env.core.envstep.COST_CLIP`), so that
    ``|reward| <= env.unwrapped.config.reward_bound`` = ``w dt (COST_CLIP^2 / 2 (w_theta + w_phi +
    w_current + w_length) + COST_CLIP^2 w_deflection + COST_CLIP w_thrust)`` ($reward_bound at the
    defaults). Within the model's ranges no quantity comes near the clip (the length stays within
    ``L_f``, the deflection below ``max_deflection`` <= 100 km before the episode ends); it only
    caps the step that ends in a diverging state.

    ## Starting State

    The task's initial state plus uniform noise (:class:`tether_env.tasks.InitialSpread`, each
    field also a kwarg):

    $spread

    The flexible tether starts straight along the chord, statically stretched.
    ``reset(options={"initial": {...}})`` with any of the keys ``theta_deg``, ``theta_rate``
    [rad/s], ``phi_deg``, ``phi_rate`` [rad/s], ``length_m``, ``length_rate_mps`` sets those values
    exactly (no noise); the others keep the task's value plus noise.

    ## Episode End

    * ``terminated`` (``info["termination_reason"]`` says why): the simulator stops (its reason is
      given, one of the texts below); persistent slack (tension at the deployer zero without a break for more
      than ``max_slack_s``, 60 s; timed at every inner interval of ``inner_dt``, or once a step
      when a step is one integrator call, ``config.plain``); ``|deflection|`` (the norm of the
      midpoint's in- and out-of-plane distance from the chord) beyond ``max_deflection`` (2000 m).
    * ``truncated`` after ``duration`` rad of orbit, i.e. after
      ``ceil(duration / (w control_dt))`` steps (``env.unwrapped.config.max_steps``; 16986 steps
      for 20 rad at 1 s). The environment truncates itself, whatever ``duration`` and
      ``control_dt`` are; the registration sets no ``max_episode_steps``.

    The simulator's reasons (:data:`tether_env.core.status.STATUS_MESSAGES`); the state left behind is
    finite (a step that fails restores the state at its start), so the observation, the reward and
    the info of the terminating step are finite too:

    $statuses

    ## Info

    SI units: ``time_s``, ``theta``, ``phi`` [rad], ``theta_rate``, ``phi_rate`` [rad/s],
    ``length`` [m], ``length_rate`` [m/s], ``current`` [A], ``tension`` [N, at the deployer],
    ``offset`` [m, (y, z) array], ``attachment_angle`` [rad, (in, out) array], ``deflection``
    [m, (in-plane, out-of-plane) array], ``energy`` [J, Jacobi integral], ``target_length`` [m],
    and after a step the five ``cost_*`` terms; ``termination_reason`` when terminated.

    ## Arguments

    ``gym.make("TetherLibration-v0", render_mode=None, **kwargs)``; ``render_mode`` is ``None``,
    ``"human"`` or ``"rgb_array"``. An unknown name raises ``TypeError``, a bad value
    ``ValueError`` naming the parameter, its unit and the allowed values. Numbers may be given as
    ``int``, ``float``, NumPy scalars, ``Decimal`` or strings that spell them (``"1e-3"``, as YAML
    and the command line give them); they are converted once, to ``float`` (booleans, complex
    numbers and arrays are refused). Beyond each kwarg's own range, ``gym.make`` refuses a
    configuration the model cannot run, saying what to change:

    * a zero ``current_limit``, ``offset_limit``, ``attachment_speed_limit`` or ``dipole_strength``
      (the scales of actions, observations and costs; leave the actuator out of ``actuators`` to
      switch it off);
    * reset noise the allowed initial states cannot hold (``theta_range_deg``, ``phi_range_deg``
      beyond 90 deg with the task's angle; ``rate_range`` beyond ``10 w``, which shrinks at higher
      ``orbit_radius``);
    * an explicit ``time_step`` beyond the integrator's stability limit (for the stiffest system
      ``randomize`` can draw);
    * a step of more than $max_work work units (about half a second on the development machine;
      :func:`tether_env.env.config.step_work`: integrator steps times elements, an implicit step
      counting 24, or rigid RK4 steps counting 16 each), with the estimated count, e.g. the explicit
      integrator with ``axial_damping`` 1e9 N s at 600 s steps (1.6e10 substeps). The implicit
      integrator may also spend only so many Newton iterations on one step
      (``config.newton_budget``): beyond, the episode ends with its reason.

    Reset options are checked in their own units (``theta_rate`` in rad/s within ``+-10 w``,
    ``length_m`` in (0, ``L_f``] m); an action must be an array of real numbers of the action
    space's size (complex numbers, booleans, strings and other objects are refused naming the
    action). The environment's own kwargs (:class:`tether_env.env.config.EnvConfig`):

    $arguments

    Every field of :class:`tether_env.sim.params.TetherParams` is a kwarg too and changes the task's
    system (``inclination_deg``, ``dipole``, ``axial_damping``, ``subsatellite_mass``, ...; the
    README lists them all), and so are the fields of :class:`tether_env.sim.params.NumericsParams`:

    $numerics

    ``axial_damping`` (Kelvin-Voigt, N s): a little (1000 N s: 0.06 % of critical on the 64 s
    axial mode, 35 % on the grid-scale modes) keeps violent exploration (bang-bang tension,
    attachment jerks) numerically well resolved with the explicit integrator.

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
    in every task, resolves the 300 s first transverse mode and the 151 s wave transit with
    150-300 samples, and costs 33 integrator steps per step. RL users who want fewer decisions
    can use up to 2 s (or a frame-skip wrapper) without losing wave absorption. The integrator
    step of the flexible model is ``control_dt / ceil(control_dt / dt0)`` with ``dt0`` the
    simulator's default step (``config.time_step``, ``config.n_substeps``), so every control
    interval is a whole number of equal steps: with an earlier 0.8-of-the-limit step, a trailing
    partial step (``control_dt`` = 0.5 s at 1/21 s) made the Verlet composition unstable, the
    energy growing without any input.

    Accuracy: ``time_step`` sets the implicit integrator's step (the step, not the control
    interval); ``rtol`` (with ``atol``) lets the step follow a tolerance on its local error
    instead, ``time_step`` then the largest step. The benchmark's figures are converged at the
    default fixed 1 s step (their means move by 0.01-0.13 % at 0.5 and 0.25 s); the errors of the
    trajectories themselves at each setting, and what ``rtol`` costs, are on the docs' accuracy
    page (``python tools/accuracy.py``).

    Performance (``python tools/benchmark.py``): one compiled call per step, 22,000-37,000 steps/s
    under uniform random actions at ``control_dt`` = 1 s on one core of the 2-core development
    machine, depending on the shared host's load (random deployer tensions are the slowest case:
    the slack tether needs 8 Newton iterations a step, smooth controls 2).

    Pickling: the environment pickles (simulator arrays, RNG state; not the figure) and continues
    bit-identically; it works in ``gymnasium.vector.AsyncVectorEnv`` and SB3 ``SubprocVecEnv``
    (numba kernels are ``cache=True``, so workers load them from the cache).

    ## Version History

    * v0: initial version (observation of 22 entries: range and range rate of the subsatellite
      included; tension channel up to ``tension_max``; the kwarg ``task`` was called ``scenario``,
      still accepted with a deprecation warning). The kwarg ``tension_ratio`` (default ``None``:
      the map above) was added later without changing the default environment. Persistent slack
      was first timed by sampling the deployer tension once a step and charging the whole step:
      a step longer than ``max_slack_s`` that ended in a moment of slack ended the episode, and
      at shorter steps slack between the samples went unseen or spells with taut moments between
      them were joined. It is timed at every inner interval now; the benchmark's episodes measured
      again at its 10 and 60 s steps are unchanged but for two of one retrieval agent's (section
      "The benchmark").
      Later, without changing a run that worked: configurations that crashed or never ended are
      refused at make (zero scale limits, reset noise the initial states cannot hold, unstable
      explicit steps, steps of unbounded work); numbers given as strings are converted; the cost
      terms are clipped at ``COST_CLIP`` (a terminating step of a diverging run could return
      -7e30); the rigid model's reel keeps the full length and the reel speed limit (it paid out
      without end); a failed Newton solve, a step's Newton budget used up and a runaway beyond ten
      full lengths end the episode with their own reasons (a Newton failure was reported as a
      non-finite state); complex, boolean and string actions are refused.
      The implicit integrator now locates the reel's events within a step (it took them up to a
      step late): episodes with the reel locked are bit-identical, those with it running differ
      by the step error they had (the deployed length 7 m at 2,000 s, now 0.13 m). The kwargs
      ``rtol`` and ``atol`` (the integrator's step chosen by its local error) were added, off by
      default.
    """)


def end_reason(end: int, simulator_reason: str | None, slack_s: float, deflection: float, config) -> str | None:
    """The ``termination_reason`` text of an ``END_*`` code (``None`` for ``END_NONE``)."""
    if end == END_NONE:
        return None
    if end == END_SIMULATOR:
        return simulator_reason
    if end == END_SLACK:
        return (f"persistent slack: zero tension at the deployer for {slack_s:g} s > "
                f"max_slack_s = {config.max_slack_s:g} s")
    if end == END_DEFLECTION:
        return f"transverse deflection {deflection:.1f} m beyond max_deflection = {config.max_deflection:g} m"
    raise ValueError(f"unknown episode-end code {end!r}")


def _indent(table: str) -> str:
    return table.replace("\n", "\n    ")


def step_info(meas, m: list, costs: list | None, target_length: float) -> dict:
    """The step's ``info`` from one copy's measurement row: ``meas`` (an array the vector entries
    become views of), ``m`` (the same row as Python floats), ``costs`` (the reward terms, in
    :data:`COST_INFO_KEYS` order, or ``None``). Shared by the single and the batched environments."""
    info = {
        "time_s": m[M_TIME], "theta": m[M_THETA], "phi": m[M_PHI], "theta_rate": m[M_THETA_RATE],
        "phi_rate": m[M_PHI_RATE], "length": m[M_LENGTH], "length_rate": m[M_LENGTH_RATE],
        "current": m[E_CURRENT], "control_current": m[E_CONTROL_CURRENT], "tension": m[M_TENSION],
        "offset": meas[M_OFFSET_Y:M_OFFSET_Z + 1], "attachment_angle": meas[M_ANGLE_IN:M_ANGLE_OUT + 1],
        "deflection": meas[M_DEFL_IN:M_DEFL_OUT + 1], "energy": m[M_ENERGY],
        "target_length": target_length, "impulse": meas[E_IMPULSE_X:E_IMPULSE_Z + 1],
    }
    if costs is not None:
        info.update(zip(COST_INFO_KEYS, costs))
    return info


class TetherLibrationEnv(gym.Env):
    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 30}

    def __init__(self, render_mode: str | None = None, **kwargs):
        super().__init__()
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of (None, 'human', 'rgb_array'), got {render_mode!r}")
        self.render_mode = render_mode
        self.config = cfg = EnvConfig.from_kwargs(**kwargs)
        self.action_space = cfg.action_space
        self.observation_space = cfg.observation_space
        self._kernel_cfg = cfg.kernel_config()
        self._weights = cfg.weights
        self._buf = cfg.new_buffers()
        self._target_length = cfg.target_length
        self._max_steps = cfg.max_steps
        self._action_shape = self.action_space.shape
        self.sim = make_simulator(cfg.model, cfg.tether, cfg.simulator_numerics, cfg.task_spec.initial)
        self._steps = 0
        self._done = True
        self._started = False  # reset() not called yet
        self._renderer = None

    def use_buffers(self, buffers: EnvBuffers) -> None:
        """Work on ``buffers`` from now on (one copy's rows of a batch: :mod:`tether_env.env.vector`)."""
        self._buf = buffers

    @property
    def codec(self) -> Codec:
        """The observation and action codec (``config.codec``)."""
        return self.config.codec

    # -- internals -------------------------------------------------------------------------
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
        cfg = self.config
        ic = cfg.task_spec.initial
        spread: InitialSpread = cfg.spread
        t = cfg.tether
        w = t.orbit_rate
        u = self.np_random.uniform(-1.0, 1.0, size=5)
        length = ic.length_ratio * t.full_length + spread.length_range_m * u[4]
        length = min(max(length, 0.01 * t.full_length), t.full_length)
        values = {
            "theta_deg": math.degrees(ic.theta) + spread.theta_range_deg * u[0],
            "theta_rate": ic.theta_rate * w + spread.rate_range * u[1],
            "phi_deg": math.degrees(ic.phi) + spread.phi_range_deg * u[2],
            "phi_rate": ic.phi_rate * w + spread.rate_range * u[3],
            "length_m": length,
            "length_rate_mps": ic.length_ratio_rate * t.full_length * w,
        }
        for k, v in over.items():
            low, high, low_open, unit = initial_range(k, t)
            values[k] = check_real(f"options['initial'][{k!r}]", v, low, high, low_open, unit=unit)
        try:
            return InitialConditions.from_si(t, **values)
        except ValueError as e:  # not expected: the task's state and its noise are checked at make
            raise ValueError(f"invalid initial conditions: {e}") from None

    def _info(self, costs: list | None) -> dict:
        """The info of the current measurement, with the step's ``costs`` (a list) or none (reset)."""
        meas = self._buf.meas.copy()  # the array entries of the info are views of this copy
        return step_info(meas, meas.tolist(), costs, self._target_length)

    def _observation(self) -> np.ndarray:
        obs = self._buf.obs.copy()
        scale = self.config.obs_noise_scale
        if scale > 0.0:
            obs += self.np_random.normal(0.0, scale, OBS_SIZE).astype(np.float32)
            np.clip(obs, -OBS_BOUND, OBS_BOUND, out=obs)
        return obs

    def _termination_reason(self) -> str | None:
        """Why the episode ends at this step, or ``None`` (``buf.episode``, set by the step)."""
        ep = self._buf.episode
        end = int(ep[EP_END])
        if end == END_NONE:
            return None
        return end_reason(end, self.sim.status.reason, float(ep[EP_SLACK]), float(ep[EP_DEFLECTION]), self.config)

    # -- gymnasium API ---------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        initial = self._initial_conditions(options)
        cfg = self.config
        tether = randomized_tether(cfg.tether, cfg.randomize, self.np_random)
        if cfg.randomize:
            self.sim.set_tether(tether)
        self.sim.reset(initial)
        self.sim.controls = Controls()
        self.sim.measure_into(self._buf.meas)
        self._buf.meas[E_IMPULSE_X:] = 0.0  # no impulse yet (E_* entries before E_IMPULSE_X: set by observe)
        self._buf.ctrl[:] = (0.0, -1.0, 0.0, 0.0)
        # before the first command: no control current; a controlled tension starts at equilibrium
        teq = cfg.codec.equilibrium_tension(self._buf.meas[M_LENGTH])
        self._buf.applied[:] = (0.0, teq if "tension" in cfg.actuators else -1.0, 0.0, 0.0)
        observe(self._kernel_cfg, self._buf)
        self._buf.episode[:] = 0.0
        self._steps = 0
        self._done = False
        self._started = True
        if self.render_mode == "human":
            self.render()
        return self._observation(), self._info(None)

    def step(self, action):
        if not self._started:
            raise RuntimeError("call reset() before step()")
        a = as_action(action, self._action_shape)
        if self._done:
            raise RuntimeError("the episode has ended: call reset() before step()")
        buf = self._buf
        code, _ = self.sim.env_step(self._kernel_cfg, buf, a)
        if code < 0:
            raise ValueError(f"action must be finite, got {action!r}")
        self._steps += 1
        costs = buf.terms.tolist()  # once, for the reward and the info
        r = reward(self._weights, costs)
        info = self._info(costs)
        reason = self._termination_reason()
        terminated = reason is not None
        if terminated:
            info["termination_reason"] = reason
        truncated = (not terminated) and self._steps >= self._max_steps
        self._done = terminated or truncated
        if self.render_mode == "human":
            self.render()
        return self._observation(), r, terminated, truncated, info

    def node_positions(self) -> np.ndarray:
        """Node positions ``(n+1, 3)`` [m] (for the rigid model: attachment point and subsatellite)."""
        return self.sim.node_positions()

    def render(self):
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode='rgb_array' or 'human'")
            return None
        if self._renderer is None:
            from .render import TetherRenderer  # matplotlib, only when rendering

            self._renderer = TetherRenderer(self.render_mode, self.config.render_exaggeration,
                                            self.config.tether.full_length)
        m = self._buf.meas
        return self._renderer.draw(self.node_positions(), m[M_TIME], self.config.tether.orbit_rate, m[M_THETA],
                                   m[M_PHI], m[M_LENGTH], float(self._buf.ctrl[0]))

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None

    # -- pickling --------------------------------------------------------------------------
    def __getstate__(self):
        state = self.__dict__.copy()
        state["_renderer"] = None
        return state


TetherLibrationEnv.__doc__ = _DOC.substitute(
    tasks=_indent(_tasks_table()), actions=_indent(Codec.action_table()),
    observations=_indent(Codec.observation_table()), rewards=_indent(reward_table()),
    spread=_indent(fields_table(InitialSpread)), arguments=_indent(arguments_table()),
    numerics=_indent(fields_table(NumericsParams)), cost_clip=f"{COST_CLIP:g}",
    reward_bound=f"{EnvConfig().reward_bound:.4g}", max_work=f"{MAX_STEP_WORK:.3g}",
    statuses=_indent("\n".join(f"* {text}" for text in STATUS_MESSAGES.values())),
)


def make_env(name: str, **overrides) -> gym.Env:
    """The benchmark environment of task ``name``: ``gym.make(ENV_ID, **task(name).env_kwargs(**overrides))``."""
    return gym.make(ENV_ID, **task(name).env_kwargs(**overrides))
