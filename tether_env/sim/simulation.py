"""The simulation API shared by the rigid-rod and the flexible models.

A simulator is built from parameters and initial conditions, advanced for a duration under
constant (zero-order-hold) controls, and measured. Everything here is in SI units.

    >>> from tether_env import make_simulator, InitialConditions
    >>> sim = make_simulator("flexible", initial=InitialConditions.from_degrees(phi_deg=10.0))
    >>> sim.advance(100.0, current=0.5)           # 100 s at 0.5 A, reel locked
    >>> sim.measure().phi                          # rad
    >>> history = sim.run(5336.0, controller=None, record_every=10.0)

``controller`` in :meth:`Simulator.run` is any callable ``controller(measurements) -> Controls``.

The environment (:mod:`tether_env.env`) drives either model through one interface, the same
calls for both: :meth:`Simulator.set_tether`, :meth:`Simulator.reset`, :meth:`Simulator.env_step`
(one compiled call a step), :meth:`Simulator.measure_into`, :meth:`Simulator.node_positions`
and :attr:`Simulator.kernel_params`.
"""
from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from ..core.status import (  # noqa: F401  (re-exported)
    STATUS_DIVERGED, STATUS_MESSAGES, STATUS_NEWTON, STATUS_NONFINITE, STATUS_OK, STATUS_TUMBLING, STATUS_UNRESOLVED,
    STATUS_WORK,
)
from ..core.params import KernelParams
from .params import DEFAULT_CONTROL_DT, InitialConditions, NumericsParams, TetherParams, check_real


class SimulationError(RuntimeError):
    """Raised when a stopped (diverged) simulation is advanced again."""


@dataclass(frozen=True)
class Controls:
    """Controls held constant over one :meth:`Simulator.advance` call.

    Attributes:
        current: uniform tether current ``I`` [A], positive from the attachment point towards
            the subsatellite; clipped to the current limit.
        tension: tension commanded at the deployer [N], ``>= 0``; ``None`` locks the reel
            (fixed natural length).
        attachment_velocity: commanded attachment-point velocity ``(v_y, v_z)`` [m/s]; the
            offset is kept within the offset limit, only outward motion being stopped there.
    """

    current: float = 0.0
    tension: float | None = None
    attachment_velocity: tuple[float, float] = (0.0, 0.0)


@dataclass
class Measurements:
    """What the sensors of the system give, in SI units (all angles in rad).

    Attributes:
        time_s: simulated time [s].
        theta, phi: in-plane and out-of-plane libration angles of the chord from the attachment
            point to the subsatellite [rad] (Eq. 9 convention: x = r cos th cos ph, ...).
        theta_rate, phi_rate: their time derivatives [rad/s].
        length: deployed natural (unstretched) length [m].
        length_rate: deployment rate of natural length [m/s] (positive paying out).
        tension: tension at the deployer [N].
        current: current flowing in the tether [A].
        offset: attachment-point offset ``[s_y, s_z]`` [m].
        offset_rate: attachment-point velocity ``[v_y, v_z]`` [m/s].
        attachment_angle: angle of the tether at the attachment point from the chord, in the
            in-plane and out-of-plane transverse directions [rad] (zero for the rigid model).
        deflection: midpoint distance from the chord ``[in-plane, out-of-plane]`` [m].
        energy: Jacobi integral [J] (physics notes 2.3).
        field: magnetic field at the mother satellite ``[B_x, B_y, B_z]`` [T].
        n_deployed: number of deployed elements (1 for the rigid model).
        chord_length: distance from the attachment point to the subsatellite [m].
        range_rate: its rate, the subsatellite's radial velocity relative to the attachment [m/s].
    """

    time_s: float
    theta: float
    phi: float
    theta_rate: float
    phi_rate: float
    length: float
    length_rate: float
    tension: float
    current: float
    offset: np.ndarray
    offset_rate: np.ndarray
    attachment_angle: np.ndarray
    deflection: np.ndarray
    energy: float
    field: np.ndarray
    n_deployed: int
    chord_length: float
    range_rate: float

    def as_dict(self) -> dict:
        return {f.name: getattr(self, f.name) for f in fields(self)}


@dataclass
class RunStatus:
    """Outcome of an :meth:`Simulator.advance` call."""

    ok: bool = True
    reason: str | None = None
    time_s: float | None = None
    code: int = 0  # the kernel's STATUS_* code


class Simulator:
    """Base class: holds the parameters, time, failure state and the recording loop.

    Subclasses implement ``_advance(duration_s, controls) -> (status_code, time_s)``,
    ``measure()`` and the environment's interface: ``set_tether``, ``reset``, ``env_step``,
    ``measure_into``, ``node_positions`` and the attribute ``kp`` behind :attr:`kernel_params`.
    """

    model_name = "base"
    _env_kernel = None  # the compiled entry point of the environment step, resolved at the first step

    def __init__(self, tether: TetherParams | None = None, numerics: NumericsParams | None = None,
                 initial: InitialConditions | None = None):
        self.tether = tether or TetherParams()
        self.numerics = numerics or NumericsParams()
        self.initial = initial or InitialConditions()
        self.time_s = 0.0
        self.status = RunStatus()
        self.controls = Controls()

    # -- controls ------------------------------------------------------------------------
    def _check_controls(self, current, tension, attachment_velocity) -> Controls:
        current = check_real("current", current)
        if tension is not None:
            tension = min(check_real("tension", tension, 0.0), self.tether.tension_limit)
        vel = np.asarray(attachment_velocity, dtype=float).reshape(-1)
        if vel.shape != (2,) or not np.all(np.isfinite(vel)):
            raise ValueError(f"attachment_velocity must be two finite numbers (v_y, v_z) in m/s, got {attachment_velocity!r}")
        lim = self.tether.attachment_speed_limit
        vel = np.clip(vel, -lim, lim)
        cur = float(np.clip(current, -self.tether.current_limit, self.tether.current_limit))
        return Controls(cur, tension, (float(vel[0]), float(vel[1])))

    def advance(self, duration_s: float, current: float = 0.0, tension: float | None = None,
                attachment_velocity=(0.0, 0.0)) -> RunStatus:
        """Advance by ``duration_s`` seconds under constant controls (see :class:`Controls`).

        Returns the :class:`RunStatus`; once a run has stopped (divergence or tumbling) it stays
        stopped, and a further ``advance`` raises :class:`SimulationError`.
        """
        if not self.status.ok:
            raise SimulationError(f"simulation stopped at t = {self.status.time_s:.3f} s: {self.status.reason}")
        duration_s = check_real("duration_s", duration_s, 0.0)
        self.controls = self._check_controls(current, tension, attachment_velocity)
        if duration_s == 0.0:
            return self.status
        code, t_stop = self._advance(duration_s, self.controls)
        if code != STATUS_OK:
            self.record_stop(code, t_stop)
        return self.status

    def _advance(self, duration_s: float, controls: Controls):  # pragma: no cover - abstract
        raise NotImplementedError

    def measure(self) -> Measurements:  # pragma: no cover - abstract
        raise NotImplementedError

    # -- the environment's interface -----------------------------------------------------
    @property
    def kernel_params(self) -> KernelParams:
        """The kernels' parameters of the current system (:class:`tether_env.core.params.KernelParams`)."""
        return self.kp

    def set_tether(self, tether: TetherParams) -> None:  # pragma: no cover - abstract
        """Change the physical parameters (e.g. a randomized system for the next episode); reset next."""
        raise NotImplementedError

    def reset(self, initial: InitialConditions | None = None) -> None:  # pragma: no cover - abstract
        """Start again from ``initial`` (default: the last initial conditions) at ``t = 0``."""
        raise NotImplementedError

    def env_step(self, cfg, buf, action: np.ndarray) -> tuple[int, float]:  # pragma: no cover - abstract
        """One environment step in one compiled call (:mod:`tether_env.core.envstep`).

        ``cfg`` is the step's :class:`~tether_env.core.envstep.EnvKernelConfig`, ``buf`` its
        :class:`~tether_env.core.envstep.EnvBuffers` (modified in place), ``action`` a float64
        array. Returns ``(code, time_s)``: -1 for a non-finite action (nothing touched), else the
        integrator's status code; a non-zero status stops the simulator (:attr:`status`).
        """
        raise NotImplementedError

    def measure_into(self, out: np.ndarray) -> None:  # pragma: no cover - abstract
        """The measurement vector (layout :mod:`tether_env.core.sensors` ``M_*``) into ``out[:MEASURE_SIZE]``."""
        raise NotImplementedError

    def node_positions(self) -> np.ndarray:  # pragma: no cover - abstract
        """Node positions ``(n+1, 3)`` [m] in the orbital frame, row 0 the attachment point."""
        raise NotImplementedError

    def record_stop(self, code: int, time_s: float) -> None:
        """Record that a kernel stopped the run with the status ``code`` at ``time_s`` [s]."""
        self.status = RunStatus(False, STATUS_MESSAGES.get(code, f"kernel status {code}"), float(time_s), int(code))

    def __getstate__(self):
        state = self.__dict__.copy()
        state.pop("_env_kernel", None)  # compiled entry points do not pickle; resolved again at the next step
        return state

    # -- recording -----------------------------------------------------------------------
    def run(self, duration_s: float, controller=None, control_dt: float = DEFAULT_CONTROL_DT, record_every: float | None = None,
            controls: Controls | None = None, progress: bool = False) -> dict:
        """Advance for ``duration_s`` with a controller called every ``control_dt`` seconds.

        Args:
            duration_s: simulated time [s].
            controller: ``controller(measurements) -> Controls``; ``None`` holds ``controls``.
            control_dt: seconds between controller calls (and the recording granularity).
            record_every: seconds between recorded samples (a multiple of ``control_dt``;
                default ``control_dt``).
            controls: constant controls when ``controller`` is ``None``.
            progress: show a tqdm progress bar.

        Returns:
            History: a dict of NumPy arrays keyed by the :class:`Measurements` field names, plus
            ``"status"`` (the final :class:`RunStatus`). Recording stops at a failure.
        """
        controls = controls or Controls()
        record_every = control_dt if record_every is None else record_every
        n_steps = int(round(duration_s / control_dt))
        every = max(1, int(round(record_every / control_dt)))
        last = self.measure()
        rows = [last]
        bar = None
        if progress:
            from tqdm.auto import tqdm  # the progress bar only: tqdm.auto costs 0.13 s at import

            bar = tqdm(total=n_steps, desc=f"{self.model_name} run", unit="step")
        for k in range(n_steps):
            c = controller(last) if controller is not None else controls
            st = self.advance(control_dt, c.current, c.tension, c.attachment_velocity)
            if bar is not None:
                bar.update(1)
            if not st.ok:
                break
            recording = (k + 1) % every == 0
            if controller is not None or recording:
                last = self.measure()
            if recording:
                rows.append(last)
        if bar is not None:
            bar.close()
        return history_from_rows(rows, self.status)


def history_from_rows(rows: list[Measurements], status: RunStatus) -> dict:
    """Stack a list of :class:`Measurements` into arrays."""
    out = {}
    for f in fields(Measurements):
        out[f.name] = np.array([getattr(r, f.name) for r in rows])
    out["status"] = status
    return out
