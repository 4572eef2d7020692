"""Batched environments: N copies of ``TetherLibration-v0`` advanced by one compiled call per step.

* :class:`TetherLibrationVectorEnv` -- a ``gymnasium.vector.VectorEnv``; what
  ``gym.make_vec("TetherLibration-v0", num_envs=N, vectorization_mode="vector_entry_point", **kwargs)``
  returns. Next-step autoreset (``metadata["autoreset_mode"]``), as Gymnasium's own vector envs.
* :func:`make_sb3_vec` -- the same batch as a Stable-Baselines3 ``VecEnv`` (class name
  ``TetherSB3VecEnv``, defined when SB3 is imported): same-step autoreset with ``terminal_observation`` and
  ``TimeLimit.truncated`` in the infos, as SB3 expects.

Each copy is a :class:`~tether_env.env.TetherLibrationEnv` whose arrays are views into stacked
batch arrays: resets, seeding and episode bookkeeping are the single environment's own code, and
a step is :func:`tether_env.core.envstep.batched_env_step` (numba ``prange`` over the copies, each
advanced by the single environment's compiled step). So copy ``i`` equals a single environment
with the matching seed and actions, bit for bit. The flexible model only: the batched kernel
steps the continuum model (use ``vectorization_mode="sync"`` for the rigid one).
"""
from __future__ import annotations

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
from .libration import TetherLibrationEnv, end_reason, step_info
from .rewards import REWARD_TERMS

# info keys read straight from the measurement vector (the single environment's ``_info``)
_INFO_SCALARS = (("time_s", M_TIME), ("theta", M_THETA), ("phi", M_PHI), ("theta_rate", M_THETA_RATE),
                 ("phi_rate", M_PHI_RATE), ("length", M_LENGTH), ("length_rate", M_LENGTH_RATE),
                 ("tension", M_TENSION), ("energy", M_ENERGY))
_INFO_PAIRS = (("offset", M_OFFSET_Y, M_OFFSET_Z), ("attachment_angle", M_ANGLE_IN, M_ANGLE_OUT),
               ("deflection", M_DEFL_IN, M_DEFL_OUT))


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
        for i, env in enumerate(self.envs):  # each copy works on its rows of the batch
            env.sim.use_arrays(FlexibleState(*(a[i] for a in self.state)), FlexibleWork(*(a[i] for a in self.work)))
            env.use_buffers(EnvBuffers(*(a[i] for a in self.buf[:6]), b.obs_source, b.obs_scale))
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
        a = np.asarray(actions, dtype=np.float64)
        shape = (self.num_envs,) + self.envs[0].action_space.shape
        if a.shape != shape:
            if a.size == int(np.prod(shape)):
                a = a.reshape(shape)
            else:
                raise ValueError(f"actions must have shape {shape}, got {np.shape(actions)}")
        bad = active & ~np.isfinite(a).all(axis=1)
        if bad.any():
            raise ValueError(f"actions must be finite, got non-finite values for copies {np.flatnonzero(bad).tolist()}")
        # one copy or one thread: skip the parallel dispatch, which only adds latency then
        parallel = self.num_envs > 1 and numba.get_num_threads() > 1
        args = (self.state, self.work, self.envs[0].sim.kernel_params, self.systems, self._kernel_cfg, self.buf,
                self._inner_substeps, self._time_step, np.ascontiguousarray(a), active, self.codes)
        kernel = self._kernels.get(parallel)
        if kernel is None:  # resolved once: numba's per-call type dispatch costs more than a short step
            kernel = self._kernels[parallel] = entry_point(batched_env_step if parallel else batched_env_step_serial,
                                                           *args)
        kernel(*args)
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
    """A Stable-Baselines3 ``VecEnv`` of ``num_envs`` batched copies (same-step autoreset).

    Infos are SB3's list of dicts: the single environment's info, plus ``terminal_observation`` and
    ``TimeLimit.truncated`` at an episode's end. ``seed(s)`` then ``reset()`` seeds copy ``i`` with
    ``s + i``. ``VecNormalize``, ``VecMonitor`` and ``evaluate_policy`` work on it.
    """
    from stable_baselines3.common.vec_env.base_vec_env import VecEnv  # torch, only for the SB3 face

    class _SB3Batch(VecEnv):
        def __init__(self):
            self._batch = _Batch(num_envs, **kwargs)
            first = self._batch.envs[0]
            self.config = self._batch.config
            super().__init__(self._batch.num_envs, first.observation_space, first.action_space)
            self._actions = None

        def reset(self):
            b = self._batch
            obs = np.zeros((self.num_envs,) + self.observation_space.shape, dtype=np.float32)
            for i in range(self.num_envs):
                opts = self._options[i] or None
                obs[i], self.reset_infos[i] = b.reset_copy(i, seed=self._seeds[i], options=opts)
            self._reset_seeds()
            self._reset_options()
            return obs

        def step_async(self, actions):
            self._actions = actions

        def step_wait(self):
            b = self._batch
            n = self.num_envs
            active = np.ones(n, dtype=bool)
            b.advance(self._actions, active)
            terminated = b.ends != END_NONE
            truncated = b.truncations(terminated)
            dones = terminated | truncated
            rewards = b.rewards().astype(np.float32)
            obs = b.observations(np.arange(n))
            # the single environment's info per copy, from one copy of the measurements (Python
            # floats by one tolist, the vector entries row views): per-key arrays and a loop over
            # copies and keys cost a third of the compiled step with 64 copies
            meas = b.buf.meas.copy()
            rows = meas.tolist()
            costs = b.buf.terms.tolist()
            target = self.config.target_length
            time_limit = (truncated & ~terminated).tolist()
            ended = terminated.tolist()
            done = dones.tolist()
            infos = []
            for i in range(n):
                info = step_info(meas[i], rows[i], costs[i], target)
                info["TimeLimit.truncated"] = time_limit[i]
                if ended[i]:
                    info["termination_reason"] = b.reasons(i)
                if done[i]:
                    info["terminal_observation"] = obs[i].copy()
                    obs[i], self.reset_infos[i] = b.reset_copy(i)
                infos.append(info)
            return obs, rewards, dones, infos

        def close(self):
            for env in self._batch.envs:
                env.close()

        def _targets(self, indices):
            return [self._batch.envs[i] for i in self._get_indices(indices)]

        def get_attr(self, attr_name, indices=None):
            return [getattr(e, attr_name) for e in self._targets(indices)]

        def set_attr(self, attr_name, value, indices=None):
            for e in self._targets(indices):
                setattr(e, attr_name, value)

        def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
            return [getattr(e, method_name)(*method_args, **method_kwargs) for e in self._targets(indices)]

        def env_is_wrapped(self, wrapper_class, indices=None):
            return [isinstance(e, wrapper_class) for e in self._targets(indices)]

    _SB3Batch.__name__ = _SB3Batch.__qualname__ = "TetherSB3VecEnv"
    return _SB3Batch()
