"""The flexible tether simulator: the continuum model of :mod:`tether_env.core.continuum`
behind the :class:`~tether_env.sim.simulation.Simulator` API, in SI units.

The model, its discretization and its energy bookkeeping are documented in
:mod:`tether_env.core.continuum`; the integrator in :mod:`tether_env.core.explicit`.
"""
from __future__ import annotations

import math

import numpy as np

from ..core import entry_point
from ..core.continuum import jacobi_integral, node_masses
from ..core.envstep import flexible_env_step
from ..core.integrate import advance
from ..core.sensors import (
    M_ANGLE_IN, M_ANGLE_OUT, M_BX, M_BZ, M_CHORD, M_DEFL_IN, M_DEFL_OUT, M_ENERGY, M_LENGTH, M_LENGTH_RATE, M_N,
    M_OFFSET_RATE_Y, M_OFFSET_RATE_Z, M_OFFSET_Y, M_OFFSET_Z, M_PHI, M_PHI_RATE, M_RANGE_RATE, M_TENSION, M_THETA,
    M_THETA_RATE, M_TIME, MEASURE_SIZE, measure,
)
from ..core.state import (
    AUX_N_EVENTS, AUX_REEL_RATE, AUX_TENSION_VALID, AUX_TIME, AUX_W_ATTACH, AUX_W_DAMPING, AUX_W_EVENTS, AUX_W_LORENTZ, AUX_W_REEL,
    FlexibleState, FlexibleWork, new_state, new_work,
)
from .params import InitialConditions, NumericsParams, TetherParams, default_time_step, kernel_params
from .simulation import Measurements, RunStatus, Simulator


def straight_tether_state(tether: TetherParams, numerics: NumericsParams, initial: InitialConditions):
    """Nodes on the straight chord given by ``initial`` (Table 1 form), statically stretched.

    The natural length ``lambda L_f`` is split into elements of ``h = L_f/N`` with the deployer
    element ``h_1`` taking the remainder (``h** <= h_1 < h + h**``). Element tensions are the
    quasi-static ones of a straight tether in the rotating frame, ``T_j = a sum_{k>=j} m_k r_k`` with
    ``a = w^2 [phi'^2 + (theta'+1)^2 cos^2 phi + 3 cos^2 theta cos^2 phi - 1]`` (the bracket of
    Eq. 40), which at the vertical is the exact discrete equilibrium (physics notes, item 2.4).
    Velocities are those of the rigid rotation ``theta', phi'`` plus the pay-out rate along the chord.

    Returns:
        ``(pos, vel, natural, n, reel_rate)`` with arrays sized for ``N`` elements.
    """
    kp = kernel_params(tether, numerics)
    N = numerics.n_elements
    h = kp.element_length
    w = kp.omega
    length = initial.length_ratio * tether.full_length
    n = max(1, int(math.ceil(length / h - 1e-9)))
    h1 = length - (n - 1) * h
    if h1 < kp.remove_length and n > 1:
        n -= 1
        h1 += h
    natural = np.zeros(N + 1)
    natural[1] = h1
    natural[2:n + 1] = h
    th, ph = initial.theta, initial.phi
    thr, phr = initial.theta_rate, initial.phi_rate
    e = np.array([math.cos(th) * math.cos(ph), math.sin(th) * math.cos(ph), math.sin(ph)])
    e_th = np.array([-math.sin(th) * math.cos(ph), math.cos(th) * math.cos(ph), 0.0])
    e_ph = np.array([-math.cos(th) * math.sin(ph), -math.sin(th) * math.sin(ph), math.cos(ph)])
    bracket = phr**2 + (thr + 1.0) ** 2 * math.cos(ph) ** 2 + 3.0 * math.cos(th) ** 2 * math.cos(ph) ** 2 - 1.0
    a = w * w * max(bracket, 0.0)
    mass = np.zeros(N + 1)
    node_masses(natural, n, kp, mass)
    radius = np.cumsum(natural[: n + 1])  # unstretched first guess
    for _ in range(4):  # fixed point: stretch depends on tension depends on radius
        load = mass[: n + 1] * a * radius
        load[0] = 0.0
        tens = np.cumsum(load[::-1])[::-1]  # T_j = sum_{k >= j} m_k a r_k
        stretched = natural[: n + 1] * (1.0 + tens / tether.axial_stiffness)
        stretched[0] = 0.0
        radius = np.cumsum(stretched)
    pos = np.zeros((N + 1, 3))
    vel = np.zeros((N + 1, 3))
    rate = initial.length_ratio_rate * tether.full_length * w
    pos[: n + 1] = radius[:, None] * e[None, :]
    vel[1: n + 1] = (radius[1:, None] * w * (thr * e_th + phr * e_ph)[None, :]) + rate * e[None, :]
    return pos, vel, natural, n, rate


class FlexibleSimulator(Simulator):
    """The continuum model (Eqs. 15-19) with deployment, a movable attachment and current.

    Args:
        tether: physical parameters (``params.TetherParams``).
        numerics: element count, time step, element management (``params.NumericsParams``).
        initial: ``{theta, theta', phi, phi', lambda, lambda'}`` (``params.InitialConditions``).
        state, work: arrays to use instead of new ones (``core.state.FlexibleState`` /
            ``FlexibleWork`` sized for ``numerics.n_elements``), e.g. one copy's views into a batch.

    The integrator is ``numerics.integrator`` (implicit by default, :mod:`tether_env.core.implicit`;
    or explicit, :mod:`tether_env.core.explicit`); the time step is ``numerics.time_step`` or
    ``params.default_time_step`` (1 s implicit, half the axial stability limit explicit).
    ``advance`` splits each call into equal steps no longer than that.

    Attributes:
        state: the :class:`~tether_env.core.state.FlexibleState` (node positions and velocities,
            natural element lengths, deployed count, time and work accumulators), advanced in
            place; its arrays are never reallocated, so references to them stay valid.
        work: the kernels' scratch arrays (:class:`~tether_env.core.state.FlexibleWork`).
        kp: the :class:`~tether_env.sim.params.KernelParams`.
        dt: the integrator step [s].
    """

    model_name = "flexible"

    def __init__(self, tether=None, numerics=None, initial=None, state=None, work=None):
        super().__init__(tether, numerics, initial)
        self.kp = kernel_params(self.tether, self.numerics)
        self.dt = float(self.numerics.time_step or default_time_step(self.tether, self.numerics))
        # ``state`` and ``work`` may be given (views into a batch of copies, see tether_env.env.vector)
        self.state = new_state(self.numerics.n_elements) if state is None else state
        self.work = new_work(self.numerics.n_elements) if work is None else work
        self._meas = np.zeros(MEASURE_SIZE)
        self.reset(self.initial)

    def set_tether(self, tether: TetherParams):
        """Change the physical parameters (e.g. a randomized system for the next episode); reset next."""
        self.tether = tether
        self.kp = kernel_params(tether, self.numerics)

    def use_arrays(self, state: FlexibleState, work: FlexibleWork) -> None:
        """Work on these arrays from now on (e.g. one copy's rows of a batch, see :mod:`tether_env.env.vector`).

        They must be sized as this simulator's own; their contents are taken as they are (reset next).
        """
        for new, old in ((state, self.state), (work, self.work)):
            if type(new) is not type(old) or any(a.shape != b.shape or a.dtype != b.dtype for a, b in zip(new, old)):
                raise ValueError(f"arrays must be a {type(old).__name__} shaped as the simulator's own")
        self.state = state
        self.work = work

    def reset(self, initial: InitialConditions | None = None):
        """Put the tether straight along the chord of ``initial`` (see :func:`straight_tether_state`); the
        implicit integrator's statistics (``work.solver``) start again from zero."""
        self.initial = initial or self.initial
        pos, vel, natural, n, rate = straight_tether_state(self.tether, self.numerics, self.initial)
        N = self.numerics.n_elements
        s = self.state
        s.pos[:] = 0.0
        s.vel[:] = 0.0
        s.natural[:] = 0.0
        s.aux[:] = 0.0
        s.pos[: N + 1] = pos
        s.vel[: N + 1] = vel
        s.natural[: N + 1] = natural
        s.n_deployed[0] = n
        s.aux[AUX_REEL_RATE] = rate
        self.work.solver[:] = 0.0  # the Newton statistics count from the reset
        self.time_s = 0.0
        self.status = RunStatus()
        self.energy0 = self.energy()

    # -- state access --------------------------------------------------------------------
    @property
    def n_deployed(self) -> int:
        """Number of deployed elements."""
        return int(self.state.n_deployed[0])

    def node_positions(self) -> np.ndarray:
        """Copy of the node positions ``(n+1, 3)`` [m], row 0 the attachment point."""
        return self.state.pos[: self.n_deployed + 1].copy()

    def node_velocities(self) -> np.ndarray:
        """Copy of the node velocities ``(n+1, 3)`` [m/s], row 0 the attachment point."""
        return self.state.vel[: self.n_deployed + 1].copy()

    def arc_lengths(self) -> np.ndarray:
        """Natural arc length ``s`` of the nodes ``(n+1,)`` [m], from the attachment point."""
        return np.concatenate([[0.0], np.cumsum(self.state.natural[1: self.n_deployed + 1])])

    def set_nodes(self, positions, velocities):
        """Overwrite node positions/velocities (rows 0..n) [m, m/s], e.g. to start a wave."""
        n = self.n_deployed
        positions = np.asarray(positions, dtype=float)
        velocities = np.asarray(velocities, dtype=float)
        if positions.shape != (n + 1, 3) or velocities.shape != (n + 1, 3):
            raise ValueError(f"positions and velocities must have shape ({n + 1}, 3), got {positions.shape}, {velocities.shape}")
        if not (np.all(np.isfinite(positions)) and np.all(np.isfinite(velocities))):
            raise ValueError("positions and velocities must be finite")
        self.state.pos[: n + 1] = positions
        self.state.vel[: n + 1] = velocities
        self.state.aux[AUX_TENSION_VALID] = 0.0  # the last step's mean tension no longer applies
        self.energy0 = self.energy()

    def scale_stretch(self, fraction: float):
        """Scale every node's axial stretch along x by ``fraction`` (0: unstretched), at rest.

        Starting from the straight static state this rings the longitudinal modes about the
        equilibrium; ``fraction = 0.5`` keeps the tether taut throughout.
        """
        pos = self.node_positions()
        unstretched = np.cumsum(self.state.natural[: self.n_deployed + 1])
        pos[:, 0] = unstretched + fraction * (pos[:, 0] - unstretched)
        pos[:, 1:] = 0.0
        self.set_nodes(pos, np.zeros_like(pos))

    def add_transverse_shape(self, amplitude: float, component: int, half_waves: int = 1):
        """Add ``amplitude sin(half_waves pi s / l)`` [m] to the y (``component=1``) or z (2) coordinate.

        ``s`` is the natural arc length from the attachment; the half sine is nearly the first
        string mode of a tether with a heavy subsatellite (notes 2.5).
        """
        if component not in (1, 2):
            raise ValueError(f"component must be 1 (y, in-plane) or 2 (z, out-of-plane), got {component!r}")
        pos = self.node_positions()
        s = self.arc_lengths()
        pos[:, component] += amplitude * np.sin(half_waves * np.pi * s / s[-1])
        self.set_nodes(pos, self.node_velocities())

    def element_tensions(self) -> np.ndarray:
        """Tensions of elements ``1..n`` now [N]: Hooke's law ``EA max(|d_j|/h_j - 1, 0)`` (no damping term)."""
        n = self.n_deployed
        d = np.linalg.norm(np.diff(self.state.pos[: n + 1], axis=0), axis=1)
        return self.tether.axial_stiffness * np.maximum(d / self.state.natural[1: n + 1] - 1.0, 0.0)

    def energy(self) -> float:
        """Jacobi integral [J] (physics notes 2.3)."""
        return float(jacobi_integral(self.state, self.work, self.kp))

    def energy_budget(self) -> dict:
        """Works accumulated since the last reset [J] and the change of ``J`` they explain."""
        aux = self.state.aux
        w = {
            "lorentz": float(aux[AUX_W_LORENTZ]),
            "attachment": float(aux[AUX_W_ATTACH]),
            "reel": float(aux[AUX_W_REEL]),
            "events": float(aux[AUX_W_EVENTS]),
            "damping": float(aux[AUX_W_DAMPING]),
        }
        w["delta_energy"] = self.energy() - self.energy0
        w["residual"] = w["delta_energy"] - (w["lorentz"] + w["attachment"] + w["reel"] + w["events"] + w["damping"])
        w["n_events"] = int(aux[AUX_N_EVENTS])
        return w

    def total_mass(self) -> float:
        """Mass carried by the nodes [kg]: subsatellite plus the deployed tether."""
        mass = self.work.mass
        node_masses(self.state.natural, self.n_deployed, self.kp, mass)
        return float(mass[1: self.n_deployed + 1].sum())

    # -- dynamics ------------------------------------------------------------------------
    def substeps(self, duration_s: float) -> int:
        """Number of equal integrator steps for ``duration_s``: none longer than ``dt``.

        Equal steps, because a trailing sliver of a step would be inaccurate.
        """
        return max(1, int(math.ceil(duration_s / self.dt - 1e-9)))

    def _advance(self, duration_s, controls):
        n_steps = self.substeps(duration_s)
        tension = -1.0 if controls.tension is None else float(controls.tension)
        status, t = advance(self.state, self.work, self.kp, n_steps, duration_s / n_steps, float(controls.current),
                            tension, float(controls.attachment_velocity[0]), float(controls.attachment_velocity[1]))
        self.time_s = float(self.state.aux[AUX_TIME])
        return status, float(t)

    def env_step(self, cfg, buf, action: np.ndarray) -> tuple[int, float]:
        """One environment step: :func:`tether_env.core.envstep.flexible_env_step` (see :meth:`Simulator.env_step`).

        Each inner interval is ``cfg.inner_substeps`` integrator steps of :attr:`dt`.
        """
        args = (self.state, self.work, self.kp, cfg, buf, cfg.inner_substeps, self.dt, action)
        kernel = self._env_kernel
        if kernel is None:  # resolved once: numba's per-call dispatch would cost more than a step
            kernel = self._env_kernel = entry_point(flexible_env_step, *args)
        code, t = kernel(*args)
        self.time_s = self.state.aux[AUX_TIME]
        if code > 0:
            self.record_stop(code, t)
        return code, t

    def measure_into(self, out: np.ndarray) -> None:
        """The measurement vector (``core.sensors.M_*``) into ``out`` (see :func:`tether_env.core.sensors.measure`)."""
        measure(self.state, self.work, self.kp, out)

    def measure_array(self) -> np.ndarray:
        """The raw measurement vector (layout ``core.sensors.M_*``); a view, overwritten by the next call."""
        measure(self.state, self.work, self.kp, self._meas)
        return self._meas

    def measure(self) -> Measurements:
        m = self.measure_array()
        return Measurements(
            time_s=float(m[M_TIME]), theta=float(m[M_THETA]), phi=float(m[M_PHI]),
            theta_rate=float(m[M_THETA_RATE]), phi_rate=float(m[M_PHI_RATE]),
            length=float(m[M_LENGTH]), length_rate=float(m[M_LENGTH_RATE]), tension=float(m[M_TENSION]),
            current=float(self.controls.current),
            offset=m[M_OFFSET_Y:M_OFFSET_Z + 1].copy(), offset_rate=m[M_OFFSET_RATE_Y:M_OFFSET_RATE_Z + 1].copy(),
            attachment_angle=m[M_ANGLE_IN:M_ANGLE_OUT + 1].copy(), deflection=m[M_DEFL_IN:M_DEFL_OUT + 1].copy(),
            energy=float(m[M_ENERGY]), field=m[M_BX:M_BZ + 1].copy(), n_deployed=int(m[M_N]),
            chord_length=float(m[M_CHORD]), range_rate=float(m[M_RANGE_RATE]),
        )
