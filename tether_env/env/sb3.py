"""The batched environment as a Stable-Baselines3 ``VecEnv`` (:func:`tether_env.env.vector.make_sb3_vec`).

A module of its own because it imports SB3 (and so torch) at the top; the class is defined here,
at module level, so that it pickles (by reference) like any other.
"""
from __future__ import annotations

import numpy as np
from stable_baselines3.common.vec_env.base_vec_env import VecEnv

from ..core.envstep import END_NONE
from .libration import step_info
from .vector import _Batch


class TetherSB3VecEnv(VecEnv):
    """``num_envs`` batched copies of ``TetherLibration-v0`` as an SB3 ``VecEnv`` (same-step autoreset).

    Args:
        num_envs: number of copies (>= 1).
        **kwargs: the single environment's kwargs, the same for all copies.

    Infos are SB3's list of dicts: the single environment's info, plus ``terminal_observation`` and
    ``TimeLimit.truncated`` at an episode's end. ``seed(s)`` then ``reset()`` seeds copy ``i`` with
    ``s + i``. It pickles at any point and continues bit-identically.
    """

    def __init__(self, num_envs: int, **kwargs):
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
