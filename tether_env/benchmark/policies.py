"""What the harness scores: any object with Stable-Baselines3's ``predict``, or a callable.

The protocol is SB3's ``predict(observation, state=None, episode_start=None, deterministic=True)
-> (action, state)`` on one environment's observation. A policy is built in the worker that runs
its episodes, by a *factory* ``factory(config) -> policy`` that receives the environment's
:class:`~tether_env.env.config.EnvConfig`; the factory is a picklable callable (a module-level
function, or a ``functools.partial`` of one) or a ``"module:attribute"`` string naming one.

A policy may also be a plain callable ``policy(observation) -> action``; :func:`as_policy` gives it
the ``predict`` face.
"""
from __future__ import annotations

import importlib
from typing import Any, Callable

import numpy as np

from ..env.config import EnvConfig


class ZeroPolicy:
    """Always the zero action: no control current (the mission current alone where there is one), the
    reel at the equilibrium tension, the attachment point at rest."""

    def __init__(self, config: EnvConfig):
        self.shape = (len(config.action_names),)

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        obs = np.asarray(observation)
        if obs.ndim == 2:
            return np.zeros((obs.shape[0],) + self.shape, dtype=np.float32), state
        return np.zeros(self.shape, dtype=np.float32), state


def zero_policy(config: EnvConfig) -> ZeroPolicy:
    """The factory of :class:`ZeroPolicy`."""
    return ZeroPolicy(config)


class CallablePolicy:
    """The ``predict`` face of a callable ``f(observation) -> action`` (stateless)."""

    def __init__(self, fn: Callable):
        self.fn = fn

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        return np.asarray(self.fn(observation), dtype=np.float32), state


def as_policy(obj) -> Any:
    """``obj`` if it has ``predict``; a :class:`CallablePolicy` if it is callable; else a ``ValueError``."""
    if hasattr(obj, "predict"):
        return obj
    if callable(obj):
        return CallablePolicy(obj)
    raise ValueError(f"a policy must have SB3's predict(observation, state, episode_start, deterministic) or be a "
                     f"callable observation -> action, got {type(obj).__name__}")


def resolve_factory(factory) -> Callable:
    """The factory itself, or the object a ``"package.module:attribute"`` string names."""
    if callable(factory):
        return factory
    if not isinstance(factory, str) or ":" not in factory:
        raise ValueError(f"a policy factory is a callable factory(config) -> policy or a 'module:attribute' "
                         f"string, got {factory!r}")
    module, _, attr = factory.partition(":")
    try:
        obj = importlib.import_module(module)
    except ImportError as e:
        raise ValueError(f"policy factory {factory!r}: cannot import {module!r} ({e})") from None
    for part in attr.split("."):
        try:
            obj = getattr(obj, part)
        except AttributeError:
            raise ValueError(f"policy factory {factory!r}: {module!r} has no attribute {attr!r}") from None
    if not callable(obj):
        raise ValueError(f"policy factory {factory!r} is not callable")
    return obj


def build_policy(factory, config: EnvConfig):
    """The policy ``factory`` builds for the environment configuration ``config``, with the ``predict`` face."""
    return as_policy(resolve_factory(factory)(config))
