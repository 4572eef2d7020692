"""The rigid-rod model (Section II.A, Eqs. 1-14) behind the :class:`~tether_env.sim.simulation.Simulator` API.

The equations, the RK4 integrator that resolves them and the evidence for its steps are documented
with the kernels in :mod:`tether_env.core.rigid`; this module holds the state in SI-facing form,
validates the controls and measures.
"""
from __future__ import annotations

import math

import numpy as np

from ..core.field import field_at_time
from ..core.rigid import (
    DTAU_MAX, I_LAMBDA, I_LAMBDA_RATE, I_PHI, I_PHI_RATE, I_THETA, I_THETA_RATE, N_STATE, advance_rigid,
    constraint_tension, jacobi_integral,
)
from ..core.status import STATUS_MESSAGES, STATUS_OK, STATUS_UNRESOLVED
from .params import InitialConditions, NumericsParams, TetherParams, kernel_params
from .simulation import Controls, Measurements, Simulator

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
        kp: the :class:`tether_env.sim.params.KernelParams`.
    """

    model_name = "rigid"

    def __init__(self, tether: TetherParams | None = None, numerics: NumericsParams | None = None,
                 initial: InitialConditions | None = None):
        super().__init__(tether, numerics, initial)
        self.kp = kernel_params(self.tether, self.numerics)
        ic = self.initial
        self.state = np.array([ic.theta, ic.theta_rate, ic.phi, ic.phi_rate, ic.length_ratio, ic.length_ratio_rate],
                              dtype=float)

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
        w = self.kp.omega
        n_steps = max(1, int(math.ceil(duration_s * w / DTAU_MAX - 1e-9)))
        dtau = duration_s * w / n_steps
        fixed = controls.tension is None
        if fixed:
            self.state[I_LAMBDA_RATE] = 0.0
        tension = 0.0 if fixed else float(controls.tension)
        current = float(controls.current)
        code, t = advance_rigid(self.state, self.time_s, n_steps, dtau, current, tension, fixed, self.kp)
        if code == STATUS_OK:
            self.time_s = self.time_s + duration_s  # exact, no accumulated round-off from the steps
        else:
            self.time_s = float(t)
        return code, float(t)

    def measure(self) -> Measurements:
        """The state in SI units (see :class:`tether_env.sim.simulation.Measurements`)."""
        s = self.state
        w = self.kp.omega
        lf = self.kp.full_length
        if self.controls.tension is None:
            tension = float(constraint_tension(s, self.kp))
        else:
            tension = float(self.controls.tension)
        length = float(s[I_LAMBDA] * lf)
        return Measurements(
            time_s=float(self.time_s),
            theta=float(s[I_THETA]),
            phi=float(s[I_PHI]),
            theta_rate=float(s[I_THETA_RATE] * w),
            phi_rate=float(s[I_PHI_RATE] * w),
            length=length,
            length_rate=float(s[I_LAMBDA_RATE] * lf * w),
            tension=tension,
            current=float(self.controls.current),
            offset=np.zeros(2),
            offset_rate=np.zeros(2),
            attachment_angle=np.zeros(2),
            deflection=np.zeros(2),
            energy=float(jacobi_integral(s, self.kp)),
            field=np.array(field_at_time(float(self.time_s), self.kp)),
            n_deployed=1,
            chord_length=length,
            range_rate=float(s[I_LAMBDA_RATE] * lf * w),
        )
