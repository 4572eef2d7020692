"""Batched environments: N copies of ``TetherLibration-v0`` advanced by one compiled call per step.

* :class:`TetherLibrationVectorEnv` -- a ``gymnasium.vector.VectorEnv``; what
  ``gym.make_vec("TetherLibration-v0", num_envs=N, vectorization_mode="vector_entry_point", **kwargs)``
  returns. Next-step autoreset (``metadata["autoreset_mode"]``), as Gymnasium's own vector envs.
* :func:`make_sb3_vec` -- the same batch as a Stable-Baselines3 ``VecEnv``
  (:class:`tether_env.env.sb3.TetherSB3VecEnv`, in its own module because it imports SB3): same-step
  autoreset with ``terminal_observation`` and ``TimeLimit.truncated`` in the infos, as SB3 expects.

Each copy is a :class:`~tether_env.env.TetherLibrationEnv` whose arrays are views into stacked
batch arrays: resets, seeding and episode bookkeeping are the single environment's own code, and
a step is :func:`tether_env.core.envstep.batched_env_step` (numba ``prange`` over the copies, each
advanced by the single environment's compiled step). So copy ``i`` equals a single environment
with the matching seed and actions, bit for bit. The flexible model only: the batched kernel
steps the continuum model (use ``vectorization_mode="sync"`` for the rigid one).

Threads (:class:`ThreadChoice`): the parallel kernel runs on at most as many threads as the cores
this process may use (``os.sched_getaffinity``), numba's thread count and the copies; idle OpenMP
workers sleep instead of spinning (``OMP_WAIT_POLICY=PASSIVE`` unless set otherwise); and as other
processes may hold those cores, the batch times the parallel and the one-thread kernel against each
other now and then and steps with the faster. Both give the same numbers: every copy is advanced by
the same compiled step, whichever thread runs it.

Both faces pickle at any point (the compiled entry points are dropped and found again; the copies'
arrays are views into the batch's again after unpickling) and continue bit-identically.
"""
from __future__ import annotations

import os
import statistics
import time
from typing import Any

import gymnasium as gym
import numba
import numpy as np
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from ..core import entry_point
from ..core.envstep import (
    END_NONE, EP_DEFLECTION, EP_END, EP_SLACK, SYSTEM_FIELDS, EnvBuffers, batched_env_step, batched_env_step_serial, system_row,
)
from ..core.envstep import E_CONTROL_CURRENT, E_CURRENT, E_IMPULSE_X, E_IMPULSE_Z
from ..core.sensors import (
    M_ANGLE_IN, M_ANGLE_OUT, M_DEFL_IN, M_DEFL_OUT, M_ENERGY, M_LENGTH, M_LENGTH_RATE, M_OFFSET_Y, M_OFFSET_Z,
    M_PHI, M_PHI_RATE, M_TENSION, M_THETA, M_THETA_RATE, M_TIME,
)
from ..core.state import AUX_TIME, FlexibleState, FlexibleWork
from .libration import TetherLibrationEnv, as_action, end_reason
from .rewards import REWARD_TERMS

# info keys read straight from the measurement vector (the single environment's ``_info``)
_INFO_SCALARS = (("time_s", M_TIME), ("theta", M_THETA), ("phi", M_PHI), ("theta_rate", M_THETA_RATE),
                 ("phi_rate", M_PHI_RATE), ("length", M_LENGTH), ("length_rate", M_LENGTH_RATE),
                 ("tension", M_TENSION), ("energy", M_ENERGY))
_INFO_PAIRS = (("offset", M_OFFSET_Y, M_OFFSET_Z), ("attachment_angle", M_ANGLE_IN, M_ANGLE_OUT),
               ("deflection", M_DEFL_IN, M_DEFL_OUT))


def usable_cores() -> int:
    """The cores this process may run on (its CPU affinity; all of them where that is unknown)."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # not on Linux
        return os.cpu_count() or 1


class ThreadChoice:
    """Whether the next batched step runs the parallel kernel (on :attr:`threads` threads) or the serial one.

    ``threads = min(numba's thread count, usable_cores(), copies)``. A core this process may use can
    still be busy with other processes: three trainings side by side, Ray workers. Then the parallel
    kernel waits for its slowest thread and can be slower than one thread (measured: 0.22-0.51 of
    the single environment with two CPU-bound neighbours on 2 cores). So the batch probes: every
    :data:`EVERY` steps it runs :data:`PROBE` steps of each kernel in turn, and steps with the one
    whose median step time was smaller until the next probe. The choice changes only the speed.
    """

    PROBE = 3
    EVERY = 200

    def __init__(self, copies: int):
        self.copies = int(copies)
        self.parallel = True
        self._n = 0
        self._times = {True: [], False: []}

    @property
    def threads(self) -> int:
        """The parallel kernel's threads now (numba's count may change, e.g. ``numba.set_num_threads``)."""
        return max(1, min(numba.get_num_threads(), usable_cores(), self.copies))

    def next(self, threads: int) -> bool:
        """Whether the next step runs in parallel (``threads``: :attr:`threads`)."""
        if threads <= 1:
            return False
        phase = self._n % (self.EVERY + 2 * self.PROBE)
        if phase < 2 * self.PROBE:
            return phase % 2 == 0
        return self.parallel

    def record(self, parallel: bool, seconds: float) -> None:
        """The wall time of the step just taken (with the kernel :meth:`next` chose)."""
        phase = self._n % (self.EVERY + 2 * self.PROBE)
        self._n += 1
        if phase >= 2 * self.PROBE:
            return
        self._times[parallel].append(seconds)
        if phase == 2 * self.PROBE - 1 and self._times[True] and self._times[False]:
            self.parallel = statistics.median(self._times[True]) < statistics.median(self._times[False])
            self._times = {True: [], False: []}


def _prefer_yielding_workers() -> None:
    """Idle OpenMP workers sleep instead of spinning (read when numba's OpenMP pool starts, at the first
    parallel call; an explicit ``OMP_WAIT_POLICY`` is kept). Spinning workers took the cores from the
    Python side of every step and from other processes."""
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")


def _stack(template: tuple, n: int) -> tuple:
    """The NamedTuple ``template`` with each array replaced by ``n`` stacked zero copies."""
    return type(template)(*(np.zeros((n,) + a.shape, dtype=a.dtype) for a in template))


class _Batch:
    """The stacked arrays of ``num_envs`` copies and the copies themselves (shared by both faces)."""

    def __init__(self, num_envs, **kwargs):
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs must be an integer >= 1, got {num_envs!r}")
        if kwargs.get("render_mode") is not None:
            raise ValueError("render_mode must be None for the batched environment (render one copy instead: "
                             "gym.make('TetherLibration-v0', render_mode=...))")
        kwargs.pop("render_mode", None)
        self.num_envs = int(num_envs)
        self.envs = [TetherLibrationEnv(**kwargs) for _ in range(self.num_envs)]
        first = self.envs[0]
        self.config = first.config
        if self.config.model != "flexible":
            raise ValueError("model must be 'flexible' for the batched environment (its batched kernel steps the "
                             "continuum model); use gym.make_vec(..., vectorization_mode='sync') for model='rigid'")
        self.state = _stack(first.sim.state, self.num_envs)
        self.work = _stack(first.sim.work, self.num_envs)
        self.buf = b = self.config.new_buffers(self.num_envs)
        self.systems = np.zeros((self.num_envs, len(SYSTEM_FIELDS)))
        self._link_copies()  # each copy works on its rows of the batch
        for i, env in enumerate(self.envs):
            env.sim.reset()
            self.systems[i] = system_row(env.sim.kernel_params)
        self.codes = np.zeros(self.num_envs, dtype=np.int64)
        self.steps = np.zeros(self.num_envs, dtype=np.int64)
        self._weights = self.config.weights
        self._kernel_cfg = self.config.kernel_config()
        self._inner_substeps = self._kernel_cfg.inner_substeps
        self._time_step = first.sim.dt
        self._noise = self.config.obs_noise_scale > 0.0
        self._kernels = {}
        self.threads = ThreadChoice(self.num_envs)
        _prefer_yielding_workers()

    # -- pickling: the compiled entry points are found again; the copies work on the batch's rows again
    def __getstate__(self):
        state = self.__dict__.copy()
        state["_kernels"] = {}
        return state

    def __setstate__(self, state):
        self.__dict__.update(state)
        self._link_copies()

    def _link_copies(self) -> None:
        """Make each copy's arrays views of its rows of the batch (pickling copies views as arrays)."""
        b = self.buf
        for i, env in enumerate(self.envs):
            env.sim.use_arrays(FlexibleState(*(a[i] for a in self.state)), FlexibleWork(*(a[i] for a in self.work)))
            env.use_buffers(EnvBuffers(*(a[i] for a in b[:6]), b.obs_source, b.obs_scale))

    @property
    def ends(self) -> np.ndarray:
        """Each copy's ``END_*`` code of its last step."""
        return self.buf.episode[:, EP_END].astype(np.int64)

    # -- pieces ------------------------------------------------------------------------------
    def reset_copy(self, i: int, seed=None, options=None):
        obs, info = self.envs[i].reset(seed=seed, options=options)
        self.systems[i] = system_row(self.envs[i].sim.kernel_params)  # randomized systems differ per episode
        self.steps[i] = 0
        return obs, info

    def advance(self, actions, active) -> None:
        """One compiled call: step the ``active`` copies (codes and the copies' buffers updated in place)."""
        a = as_action(actions, (self.num_envs,) + self.envs[0].action_space.shape, "actions")
        bad = active & ~np.isfinite(a).all(axis=1)
        if bad.any():
            raise ValueError(f"actions must be finite, got non-finite values for copies {np.flatnonzero(bad).tolist()}")
        args = (self.state, self.work, self.envs[0].sim.kernel_params, self.systems, self._kernel_cfg, self.buf,
                self._inner_substeps, self._time_step, a, active, self.codes)
        threads = self.threads.threads
        parallel = self.threads.next(threads)  # one copy or one thread: the serial kernel, no parallel dispatch
        kernel = self._kernels.get(parallel)
        if kernel is None:  # resolved once: numba's per-call type dispatch costs more than a short step
            kernel = self._kernels[parallel] = entry_point(batched_env_step if parallel else batched_env_step_serial,
                                                           *args)
        t0 = time.perf_counter()
        if parallel and threads < numba.get_num_threads():
            before = numba.get_num_threads()
            numba.set_num_threads(threads)
            try:
                kernel(*args)
            finally:
                numba.set_num_threads(before)
        else:
            kernel(*args)
        self.threads.record(parallel, time.perf_counter() - t0)
        self.steps[active] += 1
        for i in np.flatnonzero(active & (self.codes != 0)):  # failures are rare: the simulator's status
            self.envs[i].sim.record_stop(int(self.codes[i]), self.state.aux[i, AUX_TIME])

    def rewards(self) -> np.ndarray:
        """Each copy's reward, summed in the single environment's order."""
        terms = self.buf.terms
        w = self._weights
        total = w[0] * terms[:, 0]
        for k in range(1, len(REWARD_TERMS)):
            total = total + w[k] * terms[:, k]
        return -total

    def observations(self, rows) -> np.ndarray:
        """Observations of the copies ``rows`` (indices), with noise drawn from each copy's own generator."""
        if self._noise and len(rows):
            return np.stack([self.envs[i]._observation() for i in rows])
        return self.buf.obs[rows].copy()

    def reasons(self, i: int) -> str | None:
        ep = self.buf.episode[i]
        return end_reason(int(ep[EP_END]), self.envs[i].sim.status.reason, float(ep[EP_SLACK]),
                          float(ep[EP_DEFLECTION]), self.config)

    def step_infos(self) -> dict[str, np.ndarray]:
        """The single environment's step info, as arrays over the copies."""
        meas = self.buf.meas
        out = {key: meas[:, idx].copy() for key, idx in _INFO_SCALARS}
        out["current"] = meas[:, E_CURRENT].copy()
        out["control_current"] = meas[:, E_CONTROL_CURRENT].copy()
        out["impulse"] = meas[:, E_IMPULSE_X:E_IMPULSE_Z + 1].copy()
        for key, a, b in _INFO_PAIRS:
            out[key] = meas[:, [a, b]].copy()
        out["target_length"] = np.full(self.num_envs, self.config.target_length)
        for k, term in enumerate(REWARD_TERMS):
            out[term.info_key] = self.buf.terms[:, k].copy()
        return out

    def truncations(self, terminated) -> np.ndarray:
        return ~terminated & (self.steps >= self.config.max_steps)


def _seeds(seed, n):
    if seed is None:
        return [None] * n
    if isinstance(seed, (int, np.integer)) and not isinstance(seed, bool):
        return [int(seed) + i for i in range(n)]
    seeds = list(seed)
    if len(seeds) != n:
        raise ValueError(f"seed must be None, an integer or {n} seeds (one a copy), got {len(seeds)}")
    return seeds


def _merge_info(infos: dict, i: int, info: dict, n: int) -> None:
    """Add copy ``i``'s ``info`` to the dict-of-arrays ``infos`` with ``_key`` masks (Gymnasium's format)."""
    for key, value in info.items():
        if key not in infos:
            if isinstance(value, np.ndarray):
                infos[key] = np.zeros((n,) + value.shape, dtype=value.dtype)
            elif isinstance(value, float):
                infos[key] = np.zeros(n)
            else:
                infos[key] = np.full(n, None, dtype=object)
            infos["_" + key] = np.zeros(n, dtype=bool)
        infos[key][i] = value
        infos["_" + key][i] = True


class TetherLibrationVectorEnv(gym.vector.VectorEnv):
    """``num_envs`` copies of ``TetherLibration-v0`` stepped by one compiled, parallel call.

    Args:
        num_envs: number of copies (>= 1).
        **kwargs: the single environment's kwargs (``TetherLibrationEnv``), the same for all copies.

    ``reset(seed=s)`` seeds copy ``i`` with ``s + i`` (a list gives each copy its own). Next-step
    autoreset: the step after a copy's episode ended resets that copy and ignores its action (its
    reward is 0, its flags false). Infos are Gymnasium's dict of arrays with ``_key`` masks; a
    terminated copy has ``termination_reason``. The number of threads is numba's
    (``numba.set_num_threads``, ``NUMBA_NUM_THREADS``).
    """

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int = 1, **kwargs):
        self._batch = _Batch(num_envs, **kwargs)
        first = self._batch.envs[0]
        self.num_envs = self._batch.num_envs
        self.single_observation_space = first.observation_space
        self.single_action_space = first.action_space
        self.observation_space = batch_space(first.observation_space, self.num_envs)
        self.action_space = batch_space(first.action_space, self.num_envs)
        self.config = self._batch.config
        self.render_mode = None
        self._autoreset = np.zeros(self.num_envs, dtype=bool)

    @property
    def envs(self) -> list[TetherLibrationEnv]:
        """The copies (each a ``TetherLibrationEnv`` working on its rows of the batch)."""
        return self._batch.envs

    def reset(self, *, seed=None, options: dict | None = None):
        b = self._batch
        obs = np.zeros((self.num_envs,) + self.single_observation_space.shape, dtype=np.float32)
        infos: dict[str, Any] = {}
        for i, s in enumerate(_seeds(seed, self.num_envs)):
            obs[i], info = b.reset_copy(i, seed=s, options=options)
            _merge_info(infos, i, info, self.num_envs)
        self._autoreset[:] = False
        return obs, infos

    def step(self, actions):
        b = self._batch
        n = self.num_envs
        active = ~self._autoreset
        if active.any():
            b.advance(actions, active)
        terminated = active & (b.ends != END_NONE)
        truncated = active & b.truncations(terminated)
        rewards = np.where(active, b.rewards(), 0.0)
        obs = np.zeros((n,) + self.single_observation_space.shape, dtype=np.float32)
        obs[active] = b.observations(np.flatnonzero(active))
        infos = {}
        for key, value in b.step_infos().items():
            infos[key] = value
            infos["_" + key] = active.copy()
        for i in np.flatnonzero(terminated):
            _merge_info(infos, i, {"termination_reason": b.reasons(i)}, n)
        for i in np.flatnonzero(self._autoreset):  # next-step autoreset
            obs[i], info = b.reset_copy(i)
            _merge_info(infos, i, info, n)
        self._autoreset = terminated | truncated
        return obs, rewards, terminated, truncated, infos

    def close_extras(self, **kwargs):
        batch = getattr(self, "_batch", None)  # absent when the constructor raised
        for env in batch.envs if batch is not None else ():
            env.close()


def make_sb3_vec(num_envs: int, **kwargs):
    """A Stable-Baselines3 ``VecEnv`` of ``num_envs`` batched copies (same-step autoreset):
    :class:`tether_env.env.sb3.TetherSB3VecEnv` (see there).

    Infos are SB3's list of dicts: the single environment's info, plus ``terminal_observation`` and
    ``TimeLimit.truncated`` at an episode's end. ``seed(s)`` then ``reset()`` seeds copy ``i`` with
    ``s + i``. ``VecNormalize``, ``VecMonitor`` and ``evaluate_policy`` work on it.
    """
    from .sb3 import TetherSB3VecEnv  # optional: SB3 and torch, for the SB3 face only

    return TetherSB3VecEnv(num_envs, **kwargs)
