"""The environment configuration a controller is built from.

The controllers (:class:`baselines.policy.ReferencePolicy`,
:class:`baselines.swing_retrieval.SwingRetrievalPolicy`,
:class:`baselines.receding_horizon.RecedingHorizonRetrieval`) take the environment's
:class:`tether_env.EnvConfig` (``env.unwrapped.config``): what they need is fixed there (task,
model, actuators, limits, codec), and a controller built from it can be made anywhere, without an
environment. :func:`config_of` still accepts an environment, with a ``DeprecationWarning``.
"""
from __future__ import annotations

import warnings

from tether_env.env import EnvConfig


def env_config(env) -> EnvConfig:
    """The configuration of the (first) ``TetherLibrationEnv`` under ``env`` (gym env, wrapper or SB3 VecEnv)."""
    if hasattr(env, "envs"):  # DummyVecEnv
        env = env.envs[0]
    elif hasattr(env, "get_attr") and not hasattr(env, "unwrapped"):  # SubprocVecEnv
        return env.get_attr("config", [0])[0]
    return getattr(env, "unwrapped", env).config


def config_of(obj, owner: str) -> EnvConfig:
    """``obj`` as an :class:`tether_env.EnvConfig`: a configuration as it is; an environment (gym env,
    wrapper or SB3 VecEnv; deprecated) by its configuration, with a ``DeprecationWarning`` naming
    ``owner`` (the class that was given it). Anything else is a ``ValueError``."""
    if isinstance(obj, EnvConfig):
        return obj
    try:
        config = env_config(obj)
    except AttributeError:
        config = None
    if not isinstance(config, EnvConfig):
        raise ValueError(f"config must be a tether_env.EnvConfig (an environment's env.unwrapped.config), "
                         f"got {type(obj).__name__}")
    warnings.warn(f"{owner}(env, ...) is deprecated and will be removed in 0.3: pass the environment's "
                  f"configuration, {owner}(env.unwrapped.config, ...)", DeprecationWarning, stacklevel=3)
    return config
