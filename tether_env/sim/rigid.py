"""The rigid-rod model (Section II.A, Eqs. 1-14) behind the :class:`~tether_env.sim.simulation.Simulator` API.

The equations, the RK4 integrator that resolves them and the evidence for its steps are documented
with the kernels in :mod:`tether_env.core.rigid`; this module holds the state in SI-facing form,
validates the controls and measures.
"""
from __future__ import annotations

import math

import numpy as np

from ..core import entry_point
from ..core.envstep import rigid_env_step
from ..core.rigid import (
    I_LAMBDA, I_PHI, I_THETA, N_STATE, RA_CURRENT, RA_TENSION, RA_TIME, RIGID_AUX_SIZE, advance_interval,
    measure_rigid,
)
from ..core.sensors import (
    M_ANGLE_IN, M_ANGLE_OUT, M_BX, M_BZ, M_CHORD, M_DEFL_IN, M_DEFL_OUT, M_ENERGY, M_LENGTH, M_LENGTH_RATE, M_N,
    M_OFFSET_RATE_Y, M_OFFSET_RATE_Z, M_OFFSET_Y, M_OFFSET_Z, M_PHI, M_PHI_RATE, M_RANGE_RATE, M_TENSION, M_THETA,
    M_THETA_RATE, M_TIME, MEASURE_SIZE,
)
from ..core.status import STATUS_MESSAGES, STATUS_UNRESOLVED
from .params import InitialConditions, NumericsParams, TetherParams, kernel_params
from .simulation import Controls, Measurements, RunStatus, Simulator

UNRESOLVED_REASON = STATUS_MESSAGES[STATUS_UNRESOLVED]


class RigidSimulator(Simulator):
    """Rigid-rod model behind the :class:`tether_env.sim.simulation.Simulator` API (SI in and out).

    * ``controls.tension is None`` locks the reel: ``lambda'`` is set to 0 at the start of the
      interval and ``lambda'' = 0`` (fixed length); the measured tension is then the constraint
      tension of Eq. (3). Otherwise the commanded tension (>= 0 N, clipped to the tension limit
      by the base class) drives Eq. (3).
    * ``controls.attachment_velocity`` is ignored: the rod is attached at the centre of mass;
      offsets, attachment angles and deflections are measured as zeros.
    * ``controls.current`` is the uniform current ``I = I*``.
    * Each interval is integrated with RK4 steps that resolve the state's time scales (module
      docstring); a state beyond them (the length near zero, rates without bound) stops the run
      with ``STATUS_UNRESOLVED`` (:data:`UNRESOLVED_REASON`), leaving a finite state behind.

    Attributes:
        state: the nondimensional state ``[theta, theta', phi, phi', lambda, lambda']`` (a NumPy
            array, advanced in place).
        aux: the time, the controls of the last interval and the accumulated Lorentz impulse
            (layout ``tether_env.core.rigid.RA_*``), modified in place by the kernels.
        kp: the :class:`tether_env.sim.params.KernelParams`.
    """

    model_name = "rigid"

    def __init__(self, tether: TetherParams | None = None, numerics: NumericsParams | None = None,
                 initial: InitialConditions | None = None):
        self.aux = np.zeros(RIGID_AUX_SIZE)  # before the base class sets the time and the controls into it
        self.state = np.zeros(N_STATE)
        self._meas = np.zeros(MEASURE_SIZE)
        super().__init__(tether, numerics, initial)
        self.kp = kernel_params(self.tether, self.numerics)
        self.set_state(self.initial)

    # the time and the controls live in ``aux``, where the compiled step reads and writes them
    @property
    def time_s(self) -> float:
        """Simulated time [s]."""
        return float(self.aux[RA_TIME])

    @time_s.setter
    def time_s(self, value: float) -> None:
        self.aux[RA_TIME] = value

    @property
    def controls(self) -> Controls:
        """The controls of the last :meth:`advance` (the measured tension follows ``aux``)."""
        return self._controls

    @controls.setter
    def controls(self, value: Controls) -> None:
        self._controls = value
        self.aux[RA_CURRENT] = value.current
        self.aux[RA_TENSION] = -1.0 if value.tension is None else value.tension

    def set_tether(self, tether: TetherParams) -> None:
        """Change the physical parameters (e.g. a randomized system for the next episode); reset next."""
        self.tether = tether
        self.kp = kernel_params(tether, self.numerics)

    def reset(self, initial: InitialConditions | None = None) -> None:
        """Start again from ``initial`` (default: the last one) at ``t = 0``, reel locked, no impulse."""
        self.initial = initial or self.initial
        self.aux[:] = 0.0
        self.set_state(self.initial, time_s=0.0)
        self.status = RunStatus()
        self.controls = Controls()

    def set_state(self, state, time_s: float | None = None) -> None:
        """Replace the state.

        Args:
            state: an :class:`InitialConditions` or six numbers
                ``[theta, theta', phi, phi', lambda, lambda']`` (rad, nondimensional rates,
                ``lambda = l / L_f > 0``).
            time_s: optionally, a new simulated time [s].
        """
        if isinstance(state, InitialConditions):
            state = [state.theta, state.theta_rate, state.phi, state.phi_rate, state.length_ratio,
                     state.length_ratio_rate]
        arr = np.asarray(state, dtype=float).reshape(-1)
        if arr.shape != (N_STATE,) or not np.all(np.isfinite(arr)):
            raise ValueError(f"state must be six finite numbers [theta, theta', phi, phi', lambda, lambda'], got {state!r}")
        if arr[I_LAMBDA] <= 0.0:
            raise ValueError(f"state lambda (length ratio) must be > 0, got {arr[I_LAMBDA]!r}")
        self.state[:] = arr
        if time_s is not None:
            time_s = float(time_s)
            if not math.isfinite(time_s):
                raise ValueError(f"time_s must be finite, got {time_s!r}")
            self.time_s = time_s

    def _advance(self, duration_s: float, controls: Controls):
        tension = -1.0 if controls.tension is None else float(controls.tension)
        code, t = advance_interval(self.state, self.aux, self.kp, duration_s, float(controls.current), tension)
        return code, float(t)

    def env_step(self, cfg, buf, action: np.ndarray) -> tuple[int, float]:
        """One environment step: :func:`tether_env.core.envstep.rigid_env_step` (see :meth:`Simulator.env_step`)."""
        args = (self.state, self.aux, self.kp, cfg, buf, action)
        kernel = self._env_kernel
        if kernel is None:  # resolved once: numba's per-call dispatch would cost more than a step
            kernel = self._env_kernel = entry_point(rigid_env_step, *args)
        code, t = kernel(*args)
        if code > 0:
            self.record_stop(code, t)
        return code, t

    def measure_into(self, out: np.ndarray) -> None:
        """The measurement vector (``core.sensors.M_*``) into ``out`` (see :func:`tether_env.core.rigid.measure_rigid`)."""
        measure_rigid(self.state, self.aux, self.kp, out)

    def node_positions(self) -> np.ndarray:
        """The attachment point and the subsatellite ``(2, 3)`` [m]."""
        s = self.state
        th, ph, length = s[I_THETA], s[I_PHI], s[I_LAMBDA] * self.kp.full_length
        tip = length * np.array([math.cos(th) * math.cos(ph), math.sin(th) * math.cos(ph), math.sin(ph)])
        return np.stack([np.zeros(3), tip])

    def measure(self) -> Measurements:
        """The state in SI units (see :class:`tether_env.sim.simulation.Measurements`)."""
        m = self._meas
        measure_rigid(self.state, self.aux, self.kp, m)
        return Measurements(
            time_s=float(m[M_TIME]), theta=float(m[M_THETA]), phi=float(m[M_PHI]),
            theta_rate=float(m[M_THETA_RATE]), phi_rate=float(m[M_PHI_RATE]),
            length=float(m[M_LENGTH]), length_rate=float(m[M_LENGTH_RATE]), tension=float(m[M_TENSION]),
            current=float(self.aux[RA_CURRENT]),
            offset=m[M_OFFSET_Y:M_OFFSET_Z + 1].copy(), offset_rate=m[M_OFFSET_RATE_Y:M_OFFSET_RATE_Z + 1].copy(),
            attachment_angle=m[M_ANGLE_IN:M_ANGLE_OUT + 1].copy(), deflection=m[M_DEFL_IN:M_DEFL_OUT + 1].copy(),
            energy=float(m[M_ENERGY]), field=m[M_BX:M_BZ + 1].copy(), n_deployed=int(m[M_N]),
            chord_length=float(m[M_CHORD]), range_rate=float(m[M_RANGE_RATE]),
        )
