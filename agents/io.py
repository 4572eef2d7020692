"""Saving and loading trained agents.

A run directory (``train.py --out DIR``, or an agent shipped in ``data/agents/NAME/``) holds

* ``model.zip`` -- the Stable-Baselines3 model,
* ``vecnormalize.pkl`` -- the ``VecNormalize`` statistics (if the run normalised),
* ``config.yaml`` -- the resolved configuration (algorithm, env id and kwargs, residual mode,
  hyperparameters, seed, training wall time, hardware),
* ``training_curve.png``, ``evaluations.csv``, ``monitor/`` (training episodes), ``checkpoints/``.

**Security:** SB3 ``.zip`` files and ``vecnormalize.pkl`` contain Python pickles; loading one can
execute arbitrary code. Only load agents from a trusted source (e.g. the ones in this repository).

A damaged run directory makes :func:`load_agent` raise :class:`AgentLoadError`, whose message
names the file and what is wrong with it.
"""
from __future__ import annotations

import base64
import errno
import json
import os
import pickle
import pickletools
import re
import warnings
import zipfile
import zlib
from dataclasses import dataclass, field
from typing import Any

import yaml
from stable_baselines3.common.vec_env import VecNormalize

from tether_env import ENV_ID
from tether_env.env.config import EnvConfig
from tether_env.paths import AGENTS_DIR
from .algos import ALGOS
from .envs import make_vec_env

MODEL_FILE = "model.zip"
VECNORM_FILE = "vecnormalize.pkl"
BEST_MODEL_FILE = "best_model.zip"  # the training run's best evaluation (agents.training.callbacks)
BEST_VECNORM_FILE = "best_vecnormalize.pkl"
CHECKPOINT_DIR = "checkpoints"  # where a run's CheckpointCallback saves
_CHECKPOINT_NAME = re.compile(r"^(?P<prefix>.+)_(?P<steps>\d+)_steps\.zip$")
CONFIG_FILE = "config.yaml"
TRAINED_DIR = AGENTS_DIR  # the shipped agents (tether_env.paths)
PICKLE_WARNING = ("Loading {path}: Stable-Baselines3 model files and VecNormalize statistics are Python "
                  "pickles and can execute arbitrary code when loaded. Only load agents from a trusted source.")


def starts_from(config: dict) -> str:
    """What a trained agent started from, by its run configuration: ``"clone:<teacher>"`` (fitted to a
    teacher's demonstrations: the bound, a law, the receding-horizon plans), ``"residual:<law>"`` (a
    correction around a law inside the action) or ``"scratch"`` (neither; potential-based shaping and
    wrappers that only add observations still count as scratch). ``config["starts_from"]`` when recorded."""
    if config.get("starts_from"):
        return str(config["starts_from"])
    imitation = config.get("imitation")
    if imitation:
        return f"clone:{(imitation or {}).get('teacher') or 'bound'}"
    if config.get("residual"):
        return f"residual:{(config.get('residual_kwargs') or {}).get('base') or 'reference'}"
    return "scratch"


class UntrustedPickleWarning(UserWarning):
    """Emitted whenever a pickled agent file is loaded."""


class AgentLoadError(ValueError):
    """A file of a saved agent is damaged or inconsistent; the message is ``"<path>: <problem>"``."""

    def __init__(self, path: str, problem: str):
        super().__init__(f"{path}: {problem}")
        self.path = path
        self.problem = problem


def _resolve(path: str) -> tuple[str, str]:
    """``(run_dir, model_path)`` from a run directory or a model ``.zip``; for a checkpoint a run saved
    (``checkpoints/rl_model_<N>_steps.zip``), the run directory above ``checkpoints/``."""
    if os.path.isdir(path):
        for name in (MODEL_FILE, BEST_MODEL_FILE):
            p = os.path.join(path, name)
            if os.path.exists(p):
                return path, p
        raise FileNotFoundError(errno.ENOENT, f"no {MODEL_FILE} in the run directory", path)
    for p in (path, path + ".zip"):
        if os.path.exists(p):
            here = os.path.dirname(os.path.abspath(p))
            above = os.path.dirname(here)
            if (checkpoint_steps(p) is not None and os.path.basename(here) == CHECKPOINT_DIR
                    and os.path.exists(os.path.join(above, CONFIG_FILE))):
                return above, p
            return here, p
    raise FileNotFoundError(errno.ENOENT, "no agent run directory or model zip", path)


def checkpoint_steps(model_path: str) -> int | None:
    """The training steps of a checkpoint's model zip (``<prefix>_<N>_steps.zip``, as Stable-Baselines3's
    ``CheckpointCallback`` names them), else ``None``."""
    m = _CHECKPOINT_NAME.match(os.path.basename(model_path))
    return int(m.group("steps")) if m else None


def _run_checkpoint(run_dir: str, model_path: str):
    """The name match of ``model_path`` when it is a checkpoint below ``run_dir`` (as :func:`_resolve`
    finds one), else ``None``: a zip that merely has a checkpoint's name stays the run's own model."""
    if os.path.dirname(os.path.abspath(model_path)) == os.path.abspath(run_dir):
        return None
    return _CHECKPOINT_NAME.match(os.path.basename(model_path))


def _vecnormalize_path(run_dir: str, model_path: str) -> str | None:
    """The ``VecNormalize`` statistics saved with the model at ``model_path``, or ``None`` if there are none:
    a checkpoint's own (``<prefix>_vecnormalize_<N>_steps.pkl`` beside it), ``best_vecnormalize.pkl`` for
    ``best_model.zip``, else the run's ``vecnormalize.pkl``. A checkpoint of a run that normalised but
    without its own statistics is an :class:`AgentLoadError`: the run's final ones would not match it."""
    m = _run_checkpoint(run_dir, model_path)
    run_vn = os.path.join(run_dir, VECNORM_FILE)
    if m:
        own = os.path.join(os.path.dirname(model_path),
                           f"{m.group('prefix')}_vecnormalize_{m.group('steps')}_steps.pkl")
        if os.path.exists(own):
            return own
        if os.path.exists(run_vn):
            raise AgentLoadError(own, "missing: the checkpoint's VecNormalize statistics (the run normalised its "
                                      f"observations, and its final {VECNORM_FILE} would not match this checkpoint)")
        return None
    if os.path.basename(model_path) == BEST_MODEL_FILE and os.path.exists(os.path.join(run_dir, BEST_VECNORM_FILE)):
        return os.path.join(run_dir, BEST_VECNORM_FILE)
    return run_vn if os.path.exists(run_vn) else None


def agent_name(run_dir: str, model_path: str, config: dict[str, Any]) -> str:
    """An agent's name in tables: ``config["name"]`` (else the run directory's), and for a checkpoint
    ``<name>_<N>steps``."""
    name = config.get("name") or os.path.basename(os.path.normpath(run_dir))
    m = _run_checkpoint(run_dir, model_path)
    return f"{name}_{m.group('steps')}steps" if m else name


def read_config(run_dir: str) -> dict[str, Any]:
    """The mapping in ``run_dir/config.yaml``; ``{}`` if there is no such file.

    Raises :class:`AgentLoadError` if the file is empty (an agent loaded from it would silently get
    the default environment), is not valid YAML or does not hold a mapping.
    """
    p = os.path.join(run_dir, CONFIG_FILE)
    if not os.path.exists(p):
        return {}
    try:
        with open(p) as f:
            config = yaml.safe_load(f)
    except (yaml.YAMLError, UnicodeDecodeError) as e:
        raise AgentLoadError(p, f"not valid YAML ({e})") from e
    if config is None:
        raise AgentLoadError(p, "empty: it should hold the run's configuration (algo, env_id, env_kwargs, ...); "
                                "delete the file to load the model with the default environment")
    if not isinstance(config, dict):
        raise AgentLoadError(p, f"invalid config: expected a mapping, found a {type(config).__name__}")
    return config


def _check_env_kwargs(config: dict[str, Any], config_path: str) -> None:
    """The ``env_kwargs`` of ``config`` build a :class:`tether_env.env.config.EnvConfig` (for the env id of this
    package), else :class:`AgentLoadError` naming ``config_path`` and the kwarg: a typo fails at load, not at
    the first ``make_env``."""
    kwargs = config.get("env_kwargs")
    if kwargs is None:
        return
    if not isinstance(kwargs, dict):
        raise AgentLoadError(config_path, f"invalid env_kwargs: expected a mapping, found {kwargs!r:.200}")
    if config.get("env_id", ENV_ID) != ENV_ID:
        return
    try:
        EnvConfig.from_kwargs(**kwargs)
    except (TypeError, ValueError) as e:
        raise AgentLoadError(config_path, f"invalid env_kwargs: {e}") from None


def _read_model_data(model_path: str) -> dict[str, Any]:
    """The ``data`` JSON object of an SB3 model zip, after checking every member's CRC (nothing is unpickled)."""
    try:
        with zipfile.ZipFile(model_path) as archive:
            bad = archive.testzip()
            if bad is not None:
                raise AgentLoadError(model_path, f"corrupted zip archive: member {bad!r} fails its CRC check")
            if "data" not in archive.namelist():
                # a truncated SB3 zip can still open as the torch archive embedded in it
                raise AgentLoadError(model_path, "not a complete Stable-Baselines3 model: no 'data' entry in the "
                                                 "zip archive (the file is truncated or is not an SB3 model)")
            raw = archive.read("data")
    except (zipfile.BadZipFile, zlib.error, EOFError, OSError) as e:
        raise AgentLoadError(model_path, f"corrupted or truncated zip archive ({e})") from e
    try:
        data = json.loads(raw.decode())
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise AgentLoadError(model_path, f"corrupted model: the 'data' entry is not valid JSON ({e})") from e
    if not isinstance(data, dict):
        raise AgentLoadError(model_path, "corrupted model: the 'data' entry is not a JSON object")
    return data


def _policy_class_name(data: dict[str, Any]) -> tuple[str, str] | None:
    """``(module, qualname)`` of the policy class recorded in an SB3 ``data`` object, or None.

    SB3 stores the class as a base64 cloudpickle under ``policy_class[":serialized:"]``; a class
    importable by name pickles as a global reference, which is read from the opcodes without
    unpickling anything.
    """
    entry = data.get("policy_class")
    if not isinstance(entry, dict) or not isinstance(entry.get(":serialized:"), str):
        return None
    try:
        strings: list[str] = []
        for op, arg, _ in pickletools.genops(base64.b64decode(entry[":serialized:"])):
            if op.name == "GLOBAL":
                module, _, qualname = str(arg).partition(" ")
                return module, qualname
            if op.name == "STACK_GLOBAL":
                return (strings[-2], strings[-1]) if len(strings) >= 2 else None
            if isinstance(arg, str):
                strings.append(arg)
    except ValueError:  # bad base64 or a malformed pickle
        return None
    return None


# Algorithms that share a policy class, told apart by what their ``data`` object holds: PPO extends
# A2C's attributes with the clipping ones, and DDPG is TD3 with one-step policy delay and no target noise.
_TELL_APART = {
    "ppo": lambda d: "clip_range" in d,
    "a2c": lambda d: "clip_range" not in d,
    "ddpg": lambda d: d.get("policy_delay") == 1 and not d.get("target_noise_clip"),
    "td3": lambda d: not (d.get("policy_delay") == 1 and not d.get("target_noise_clip")),
}


def _algos_for_policy(policy: tuple[str, str] | None) -> list[str]:
    """Names in :data:`ALGOS` whose policy aliases (``MlpPolicy``, ...) include the class ``policy``."""
    if policy is None:
        return []
    return [name for name, cls in ALGOS.items()
            if any((c.__module__, c.__qualname__) == policy for c in getattr(cls, "policy_aliases", {}).values())]


def detect_algo(data: dict[str, Any]) -> str | None:
    """The :data:`ALGOS` name of the algorithm that saved an SB3 ``data`` object, or None if unknown.

    Read from the recorded policy class (e.g. ``ActorCriticPolicy`` -> PPO or A2C) and, where
    algorithms share it, from the attributes only one of them saves.
    """
    names = _algos_for_policy(_policy_class_name(data))
    if len(names) > 1:
        names = [n for n in names if n in _TELL_APART and _TELL_APART[n](data)]
    return names[0] if len(names) == 1 else None


def _load_vecnormalize(path: str, observation_space: Any):
    """Unpickle ``vecnormalize.pkl``, check it holds ``VecNormalize`` statistics for ``observation_space``,
    and return them (a ``VecNormalize`` without its environment)."""
    try:
        with open(path, "rb") as f:
            vn = pickle.load(f)
    except Exception as e:  # noqa: BLE001 - unpickling garbage can raise almost anything
        raise AgentLoadError(path, f"corrupted file: cannot be unpickled ({type(e).__name__}: {e})") from e
    if not isinstance(vn, VecNormalize) or not hasattr(vn, "obs_rms"):
        raise AgentLoadError(path, f"invalid contents: holds a {type(vn).__module__}.{type(vn).__qualname__}, "
                                   "not VecNormalize statistics")
    shape = getattr(vn.obs_rms, "mean", None)
    shape = getattr(shape, "shape", None)
    model_shape = getattr(observation_space, "shape", None)
    if shape is not None and model_shape is not None and tuple(shape) != tuple(model_shape):
        raise AgentLoadError(path, f"mismatched statistics: they are for observations of shape {tuple(shape)}, "
                                   f"the model takes shape {tuple(model_shape)}")
    return vn


@dataclass
class LoadedAgent:
    """A trained agent with what is needed to rebuild its environment."""

    name: str
    model: Any
    config: dict[str, Any]
    run_dir: str
    vecnormalize_path: str | None = None
    extra: dict[str, Any] = field(default_factory=dict)
    normalization: Any = None  # the frozen VecNormalize statistics (without an environment), if the run normalised

    @property
    def env_id(self) -> str:
        return self.config.get("env_id", ENV_ID)

    @property
    def env_kwargs(self) -> dict[str, Any]:
        return dict(self.config.get("env_kwargs") or {})

    @property
    def starts_from(self) -> str:
        """:func:`starts_from` of this agent's configuration."""
        return starts_from(self.config)

    @property
    def residual(self) -> dict[str, Any] | None:
        return self.config.get("residual_kwargs") if self.config.get("residual") else None

    def make_env(self, env_kwargs: dict[str, Any] | None = None, seed: int | None = None):
        """A 1-env ``DummyVecEnv`` like the training one, with frozen normalisation (rewards raw)."""
        kw = self.env_kwargs
        kw.update(env_kwargs or {})
        venv = make_vec_env(self.env_id, 1, kw, self.residual, seed=seed, subprocess=False,
                            time_feature=bool(self.config.get("time_feature", False)),
                            observation_entries=self.config.get("observation_entries"))
        if self.vecnormalize_path:
            warnings.warn(PICKLE_WARNING.format(path=self.vecnormalize_path), UntrustedPickleWarning, stacklevel=2)
            venv = VecNormalize.load(self.vecnormalize_path, venv)
            venv.training = False
            venv.norm_reward = False
        return venv

    def predict(self, observation, state=None, episode_start=None, deterministic=True):
        return self.model.predict(observation, state=state, episode_start=episode_start, deterministic=deterministic)


def load_agent(path: str, name: str | None = None, device: str = "cpu") -> LoadedAgent:
    """The agent saved in a run directory or model zip, with every file of it checked.

    ``path`` is a run directory (its ``model.zip``, else ``best_model.zip``) or a model zip; the
    ``config.yaml`` and ``vecnormalize.pkl`` next to the model are used if present.

    * The algorithm is ``algo`` in ``config.yaml``; without it (or without the file) it is read
      from the policy class recorded in the zip, and only for an unrecognised policy class is
      each algorithm tried in turn.
    * A missing ``config.yaml`` is not an error: the model loads, with a ``UserWarning`` that the
      environment configuration is unknown, so :meth:`LoadedAgent.make_env` builds the default
      env (``TetherLibration-v0``, default kwargs, no residual wrapper).
    * ``vecnormalize.pkl`` is unpickled here, so a damaged one fails now rather than in ``make_env``.

    Warns with :class:`UntrustedPickleWarning` for each pickle loaded (SB3 zips and
    ``vecnormalize.pkl`` are pickles: load only trusted agents). Raises ``FileNotFoundError`` if
    there is no model at ``path`` and :class:`AgentLoadError` (naming the file and the problem) if
    a file is damaged or the files disagree.
    """
    run_dir, model_path = _resolve(path)
    config_path = os.path.join(run_dir, CONFIG_FILE)
    config = read_config(run_dir)
    if not os.path.exists(config_path):
        warnings.warn(f"{config_path} not found: the environment configuration of {model_path} is unknown; "
                      "make_env() will use the defaults (TetherLibration-v0, default env kwargs, no residual "
                      "wrapper)", UserWarning, stacklevel=2)
    _check_env_kwargs(config, config_path)
    data = _read_model_data(model_path)
    algo = str(config.get("algo") or "").lower()
    if algo:
        if algo not in ALGOS:
            raise AgentLoadError(config_path, f"unknown algo {config['algo']!r} (available: {', '.join(ALGOS)})")
        policy = _policy_class_name(data)
        names = _algos_for_policy(policy)
        if names and algo not in names:
            raise AgentLoadError(model_path, f"mismatched algorithm: {CONFIG_FILE} says {algo!r}, but the model's "
                                             f"policy class {policy[1]} is that of {' or '.join(names)}")
    else:
        algo = detect_algo(data) or ""
    warnings.warn(PICKLE_WARNING.format(path=model_path), UntrustedPickleWarning, stacklevel=2)
    if algo:
        try:
            model = ALGOS[algo].load(model_path, device=device)
        except Exception as e:  # noqa: BLE001 - any failure here means the file is damaged
            raise AgentLoadError(model_path, f"cannot load as {algo.upper()} ({type(e).__name__}: {e})") from e
    else:  # unrecognised policy class: try each algorithm, and report every failure
        errors = {}
        for n, c in ALGOS.items():
            try:
                model = c.load(model_path, device=device)
                algo = n
                break
            except Exception as e:  # noqa: BLE001 - try the next class
                errors[n] = e
        else:
            detail = "; ".join(f"{n.upper()}: {type(e).__name__}: {e}" for n, e in errors.items())
            raise AgentLoadError(model_path, f"cannot tell the algorithm (add 'algo' to {CONFIG_FILE}); "
                                             f"loading failed with every one: {detail}") from errors[next(iter(errors))]
    vn = _vecnormalize_path(run_dir, model_path)
    normalization = None
    if vn is not None:
        warnings.warn(PICKLE_WARNING.format(path=vn), UntrustedPickleWarning, stacklevel=2)
        normalization = _load_vecnormalize(vn, model.observation_space)
    config = {**config, "algo": algo}  # the detected one if the config did not say
    return LoadedAgent(name or agent_name(run_dir, model_path, config), model, config, run_dir, vn,
                       normalization=normalization)


def shipped_agents() -> list[str]:
    """Run directories under ``data/agents/`` that contain a model."""
    if not os.path.isdir(TRAINED_DIR):
        return []
    out = []
    for name in sorted(os.listdir(TRAINED_DIR)):
        d = os.path.join(TRAINED_DIR, name)
        if os.path.isdir(d) and os.path.exists(os.path.join(d, MODEL_FILE)):
            out.append(d)
    return out
