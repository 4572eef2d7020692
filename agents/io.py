"""Saving and loading trained agents.

A run directory (``train.py --out DIR``, or an agent shipped in ``agents/trained/NAME/``) holds

* ``model.zip`` -- the Stable-Baselines3 model,
* ``vecnormalize.pkl`` -- the ``VecNormalize`` statistics (if the run normalised),
* ``config.yaml`` -- the resolved configuration (algorithm, env id and kwargs, residual mode,
  hyperparameters, seed, training wall time, hardware),
* ``training_curve.png``, ``evaluations.csv``, ``monitor/`` (training episodes), ``checkpoints/``.

**Security:** SB3 ``.zip`` files and ``vecnormalize.pkl`` contain Python pickles; loading one can
execute arbitrary code. Only load agents from a trusted source (e.g. the ones in this repository).
"""
from __future__ import annotations

import os
import warnings
from dataclasses import dataclass, field
from typing import Any

import yaml

from .algos import ALGOS

MODEL_FILE = "model.zip"
VECNORM_FILE = "vecnormalize.pkl"
CONFIG_FILE = "config.yaml"
TRAINED_DIR = os.path.join(os.path.dirname(__file__), "trained")
PICKLE_WARNING = ("Loading {path}: Stable-Baselines3 model files and VecNormalize statistics are Python "
                  "pickles and can execute arbitrary code when loaded. Only load agents from a trusted source.")


class UntrustedPickleWarning(UserWarning):
    """Emitted whenever a pickled agent file is loaded."""


def _resolve(path: str) -> tuple[str, str]:
    """``(run_dir, model_path)`` from a run directory or a model ``.zip``."""
    if os.path.isdir(path):
        for name in (MODEL_FILE, "best_model.zip"):
            p = os.path.join(path, name)
            if os.path.exists(p):
                return path, p
        raise FileNotFoundError(f"no {MODEL_FILE} in {path}")
    if os.path.exists(path):
        return os.path.dirname(os.path.abspath(path)), path
    if os.path.exists(path + ".zip"):
        return os.path.dirname(os.path.abspath(path)), path + ".zip"
    raise FileNotFoundError(path)


def read_config(run_dir: str) -> dict[str, Any]:
    p = os.path.join(run_dir, CONFIG_FILE)
    if not os.path.exists(p):
        return {}
    with open(p) as f:
        return yaml.safe_load(f) or {}


@dataclass
class LoadedAgent:
    """A trained agent with what is needed to rebuild its environment."""

    name: str
    model: Any
    config: dict[str, Any]
    run_dir: str
    vecnormalize_path: str | None = None
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def env_id(self) -> str:
        return self.config.get("env_id", "TetherLibration-v0")

    @property
    def env_kwargs(self) -> dict[str, Any]:
        return dict(self.config.get("env_kwargs") or {})

    @property
    def residual(self) -> dict[str, Any] | None:
        return self.config.get("residual_kwargs") if self.config.get("residual") else None

    def make_env(self, env_kwargs: dict[str, Any] | None = None, seed: int | None = None):
        """A 1-env ``DummyVecEnv`` like the training one, with frozen normalisation (rewards raw)."""
        from stable_baselines3.common.vec_env import VecNormalize

        from .envs import make_vec_env

        kw = self.env_kwargs
        kw.update(env_kwargs or {})
        venv = make_vec_env(self.env_id, 1, kw, self.residual, seed=seed, subprocess=False)
        if self.vecnormalize_path:
            warnings.warn(PICKLE_WARNING.format(path=self.vecnormalize_path), UntrustedPickleWarning, stacklevel=2)
            venv = VecNormalize.load(self.vecnormalize_path, venv)
            venv.training = False
            venv.norm_reward = False
        return venv

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        return self.model.predict(observation, state=state, episode_start=episode_start, deterministic=deterministic)


def load_agent(path: str, name: str | None = None, device: str = "cpu") -> LoadedAgent:
    """Load a run directory or model zip (warns: SB3 files are pickles, load only trusted ones)."""
    run_dir, model_path = _resolve(path)
    config = read_config(run_dir)
    algo = str(config.get("algo", "")).lower()
    warnings.warn(PICKLE_WARNING.format(path=model_path), UntrustedPickleWarning, stacklevel=2)
    if algo in ALGOS:
        cls = ALGOS[algo]
    else:  # guess from the zip contents
        cls = None
        for c in ALGOS.values():
            try:
                model = c.load(model_path, device=device)
                cls = c
                break
            except Exception:  # noqa: BLE001 - try the next class
                continue
        if cls is None:
            raise ValueError(f"cannot tell the algorithm of {model_path}; add 'algo' to {CONFIG_FILE}")
    model = cls.load(model_path, device=device)
    vn = os.path.join(run_dir, VECNORM_FILE)
    return LoadedAgent(name or config.get("name") or os.path.basename(os.path.normpath(run_dir)), model, config,
                       run_dir, vn if os.path.exists(vn) else None)


def shipped_agents() -> list[str]:
    """Run directories under ``agents/trained/`` that contain a model."""
    if not os.path.isdir(TRAINED_DIR):
        return []
    out = []
    for name in sorted(os.listdir(TRAINED_DIR)):
        d = os.path.join(TRAINED_DIR, name)
        if os.path.isdir(d) and os.path.exists(os.path.join(d, MODEL_FILE)):
            out.append(d)
    return out
