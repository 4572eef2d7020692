"""Refit a cloned agent's demonstrations with one thing changed, and score the refit.

    python tools/clone_ablation.py RUN [--observe-system] [--scale S] [--net 64,64]
                                   [--imitation epochs=600 weight_decay=0 ...]
                                   [--env-kwargs obs_noise_scale=0 ...] [--seed0 SEED] [--episodes 30]

``RUN`` is a ``train.py`` run directory of a behaviour-cloned agent (``agents.imitation``): its
``config.yaml`` and its ``demonstrations.npz``. The actor is fitted again from scratch to the
same demonstrations, with the run's options except those given here, and scored on the seeds
``seed0 + k`` of the run's task (the task's metrics, ``tether_env.tasks.episode_metrics``, its primary metric first). What
each option asks:

* ``--observe-system``: does the clone lack the system's identity? The observation gets the drawn
  system appended (a privileged observation no controller of the task has): the relative
  deviations of ``EA``, ``m2`` and the linear density over their randomization half-widths, the
  dipole tilt's deviation over its half-width, and the cosine and sine of the dipole's right
  ascension and of the node (``SystemFeature``);
* ``--env-kwargs``: what the scoring environment changes (``obs_noise_scale=0``: is it the
  sensor noise? ``actuator_lag_s=0``: the lag?), the fit unchanged;
* ``--scale``, ``--net``, ``--imitation``: the residual scale, the actor's layers and the
  fit's options (:class:`agents.imitation.ImitationConfig`).

The scores are on seeds of the caller's choosing (default: the first tuning seeds,
``tether_env.tasks.seeds.TUNING``): keep them off the benchmark's held-out seeds (``seeds.HELDOUT``)
when tuning. Prints one JSON line (the means, ``successes``, the options).
"""
from __future__ import annotations

import argparse
import copy
import json
import math
import os
from types import SimpleNamespace

import gymnasium as gym
import numpy as np
import torch
import yaml
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from agents.algos import make_model
from agents.envs import _build_env
from agents.imitation import (
    DEMONSTRATIONS_FILE, Demonstrations, ImitationConfig, clone_policy, composed_action, loss_units,
)
from agents.training.evaluation import run_episodes
from tether_env import ENV_ID
from tether_env.env import parse_env_kwargs
from tether_env.env.config import RELATIVE_RANDOMIZATION as RELATIVE
from tether_env.tasks import task as get_task
from tether_env.tasks.seeds import HELDOUT, TUNING



class SystemFeature(gym.Wrapper):
    """Appends the episode's drawn system to the observation (a privileged observation, for
    ablations only): ``(x / x_nominal - 1) / half_width`` for :data:`RELATIVE`, the dipole tilt's
    deviation from nominal over its half-width, and ``cos, sin`` of the dipole's right ascension
    and of the node. The half-widths are the env's ``randomize`` ones (1 where a field is not
    randomized). Read after each reset from the simulator's parameters."""

    SIZE = 8

    def __init__(self, env: gym.Env):
        super().__init__(env)
        cfg = env.unwrapped.config
        self._nominal = cfg.tether
        self._half = dict(cfg.randomize or {})
        box = env.observation_space
        n = self.SIZE
        self.observation_space = gym.spaces.Box(np.append(box.low, np.full(n, -np.inf)).astype(box.dtype),
                                                np.append(box.high, np.full(n, np.inf)).astype(box.dtype),
                                                dtype=box.dtype)
        self._features = np.zeros(n)

    def features(self) -> np.ndarray:
        """The features of the current episode's system (see the class docstring)."""
        t, t0 = self.env.unwrapped.sim.tether, self._nominal
        out = [(getattr(t, n) / getattr(t0, n) - 1.0) / self._half.get(n, 1.0) for n in RELATIVE]
        out.append((t.dipole_tilt_deg - t0.dipole_tilt_deg) / self._half.get("dipole_tilt_deg", 1.0))
        for name in ("dipole_right_ascension_deg", "node_deg"):
            a = math.radians(getattr(t, name))
            out += [math.cos(a), math.sin(a)]
        return np.array(out)

    def _observe(self, obs):
        return np.append(obs, self._features).astype(self.observation_space.dtype)

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self._features = self.features()
        return self._observe(obs), info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        return self._observe(obs), reward, terminated, truncated, info


def _thunk(config: dict, env_kwargs: dict, residual, observe_system: bool):
    def make():

        env = _build_env(config.get("env_id", ENV_ID), env_kwargs, residual, None, None,
                         time_feature=bool(config.get("time_feature", False)))
        return SystemFeature(env) if observe_system else env
    return make


def _system_rows(config: dict, demos) -> np.ndarray:
    """The :class:`SystemFeature` entries of each demonstration decision (its episode's seed)."""
    env = _thunk(config, dict(config["env_kwargs"]), None, True)()
    try:
        per_seed = {}
        for s in demos.seeds:
            env.reset(seed=int(s))
            per_seed[s] = env.features()
    finally:
        env.close()
    return np.array([per_seed[demos.seeds[e]] for e in demos.episode])


def scale_floor(demos, scale: float) -> dict:
    """What the residual's range alone costs the fit: ``beyond_scale_fraction``, the share of the
    demonstrations' decisions whose optimal action lies further than ``scale`` from the reference's
    (clipped to ``[-1, 1]``), and ``scale_floor_loss``, the mean squared error of the best action
    within the range, ``clip(reference + scale * clip((optimal - reference) / scale, -1, 1), -1, 1)``:
    no fit of the composition can go below it. ``ablation`` reports it over the fitted episodes."""

    ref = np.clip(np.asarray(demos.reference, dtype=float), -1.0, 1.0)
    opt = np.asarray(demos.optimal, dtype=float)
    best = composed_action(torch.as_tensor(ref), torch.as_tensor((opt - ref) / scale), scale).numpy()
    return {"beyond_scale_fraction": float(np.mean(np.abs(opt - ref) > scale + 1e-9)),
            "scale_floor_loss": float(np.mean((best - opt) ** 2))}


def ablation(run: str, observe_system: bool = False, scale: float | None = None, net=None,
             imitation: dict | None = None, env_kwargs: dict | None = None, seeds=TUNING.seeds(30)) -> dict:
    """Refit ``run``'s demonstrations with the changes given and score the refit on ``seeds``
    (see the module docstring); the means of the task's metrics over the episodes. The actor is
    built as ``train.py`` built it (``agents.algos.make_model``, the run's seed), so that without
    changes the refit is the run's own fit."""


    with open(os.path.join(run, "config.yaml")) as f:
        config = yaml.safe_load(f)
    if not config.get("imitation"):
        raise SystemExit(f"{run} is not a cloned agent (its config has no imitation options)")
    demos = Demonstrations.load(os.path.join(run, DEMONSTRATIONS_FILE))
    residual = dict(config.get("residual_kwargs") or {}) if config.get("residual") else None
    if scale is not None:
        if not residual:
            raise SystemExit("--scale needs a residual agent")
        residual["scale"] = float(scale)
    if not residual:  # the agent's action is the whole action
        demos.reference = np.zeros_like(demos.reference)
    if observe_system:
        demos.observations = np.concatenate([demos.observations, _system_rows(config, demos)],
                                            axis=1).astype(np.float32)
    icfg = ImitationConfig(**{**config["imitation"], **(imitation or {})})
    hp = copy.deepcopy(config["hyperparams"])
    if net is not None:
        hp["policy_kwargs"] = {**(hp.get("policy_kwargs") or {}), "net_arch": list(net)}
    seed = int(config.get("seed", 0))
    train_kw = dict(config["env_kwargs"])
    venv = VecNormalize(DummyVecEnv([_thunk(config, train_kw, residual, observe_system)]), norm_reward=False)
    model = make_model(config.get("algo", "ppo"), venv, hp, seed=seed)
    rows = clone_policy(model, demos, float(residual["scale"]) if residual else 1.0, icfg, normalize=venv,
                        seed=seed, progress=False,
                        units=loss_units(icfg, config.get("env_id", ENV_ID), train_kw, residual,
                                         demos.observations))
    score_kw = {**train_kw, **(env_kwargs or {})}
    score = VecNormalize(DummyVecEnv([_thunk(config, score_kw, residual, observe_system)]), norm_reward=False,
                         training=False)
    score.obs_rms = venv.obs_rms
    fitted = demos.episode >= int(round(icfg.validation_fraction * len(demos.seeds)))  # as clone_policy splits
    floor = scale_floor(SimpleNamespace(reference=demos.reference[fitted], optimal=demos.optimal[fitted]),
                        float(residual["scale"]) if residual else 1.0)
    episodes = run_episodes(model, score, list(seeds), task_metrics=True)
    venv.close()
    score.close()

    primary = get_task(config["task"]).primary_metric if config.get("task") else "J_phi_theta"
    keys = dict.fromkeys((primary, "J_phi_theta", "J_theta", "J_phi", "J_I"))  # the task's primary metric first
    out = {k: float(np.mean([e[k] for e in episodes])) for k in keys}
    out.update(primary_metric=primary, successes=int(sum(bool(e["success"]) for e in episodes)), episodes=len(episodes),
               train_loss=rows[-1]["train_loss"], val_loss=rows[-1]["val_loss"], **floor, run=run,
               observe_system=observe_system, scale=float(residual["scale"]) if residual else None,
               net=list(model.policy.net_arch["pi"] if isinstance(model.policy.net_arch, dict)
                        else model.policy.net_arch), imitation=json.loads(json.dumps(icfg.__dict__)),
               env_kwargs=dict(env_kwargs or {}), seeds=[int(min(seeds)), int(max(seeds))])
    return out


def main(argv=None) -> dict:

    p = argparse.ArgumentParser(prog="python tools/clone_ablation.py", description=__doc__.split("\n\n")[0])
    p.add_argument("run", help="run directory of a cloned agent (config.yaml, demonstrations.npz)")
    p.add_argument("--observe-system", action="store_true", help="append the drawn system to the observation")
    p.add_argument("--scale", type=float, default=None, help="residual scale (default: the run's)")
    p.add_argument("--net", default=None, help="actor layers, e.g. 256,256 (default: the run's)")
    p.add_argument("--imitation", nargs="*", default=[], help="fit options key=value (ImitationConfig)")
    p.add_argument("--env-kwargs", nargs="*", default=[], help="scoring env changes key=value")
    p.add_argument("--seed0", type=int, default=TUNING.first,
                   help=f"first scoring seed (default {TUNING.first}, the tuning seeds; not the held-out "
                        f"{HELDOUT.first}..)")
    p.add_argument("--episodes", type=int, default=30, help="scoring episodes")
    a = p.parse_args(argv)
    if a.episodes < 1:
        p.error(f"--episodes must be >= 1, got {a.episodes}")
    net = None if a.net is None else [int(x) for x in a.net.split(",")]
    out = ablation(a.run, a.observe_system, a.scale, net, parse_env_kwargs(a.imitation),
                   parse_env_kwargs(a.env_kwargs), range(a.seed0, a.seed0 + a.episodes))
    print(json.dumps(out))
    return out


if __name__ == "__main__":
    main()
