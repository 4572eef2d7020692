"""The demonstrations a clone is fitted on: :class:`Demonstrations` (what the agent observes, the base
policy's action and the demonstrated action at every decision), their seeds, saving and loading, and
their recording from the task's optimal-control bound (steps 1 and 2 of :mod:`agents.imitation`):
the bound solved on the demonstration episodes (:func:`solve_demonstrations`), then replayed in the
agent's own environment (:func:`record_demonstrations`). The feedback teachers' recordings, which
share :func:`_record_episode`, are in :mod:`agents.imitation.teachers`.
"""
from __future__ import annotations

import dataclasses
import os
import warnings
from dataclasses import dataclass, field

import gymnasium as gym
import numpy as np

from baselines.optimal import controls_policy, seed_case, task_bound
from tether_env import ENV_ID
from tether_env.env import prebuild_cache
from tether_env.env.spaces import Codec
from tether_env.parallel import run_cases
from tether_env.paths import PROJECT_DIR
from tether_env.tasks import episode_metrics, seeds
from tether_env.tasks import task as get_task

from agents.algos import canonical_env_id
from agents.envs import observation_indices
from agents.residual import _channels, make_reference

from .config import DEMONSTRATIONS_FILE


def demo_seeds(training_seed: int, episodes: int) -> list[int]:
    """The demonstration seeds of a training seed: ``seeds.DEMONSTRATION.first + 1000 * training_seed + k``,
    ``k < episodes`` (``tether_env.tasks.seeds``: 1000 a training seed, ``DEMONSTRATIONS_PER_TRAINING_SEED``;
    disjoint from the evaluation, tuning and held-out seeds)."""
    if isinstance(training_seed, bool) or not isinstance(training_seed, (int, np.integer)) or training_seed < 0:
        raise ValueError(f"training_seed must be an integer >= 0, got {training_seed!r}")
    stride = seeds.DEMONSTRATIONS_PER_TRAINING_SEED
    first = seeds.DEMONSTRATION.first + stride * int(training_seed)
    if first + episodes > seeds.DEMONSTRATION.stop:
        raise ValueError(f"training_seed {training_seed} puts demonstration seeds among the held-out ones "
                         f"({seeds.HELDOUT.first}..): use a training seed below {seeds.DEMONSTRATION.size // stride}")
    return [first + k for k in range(int(episodes))]


def fresh_seeds(training_seed: int, used, count: int) -> list[int]:
    """The first ``count`` demonstration seeds of ``training_seed`` (:func:`demo_seeds`) not in ``used``
    (the seeds a DAgger round flies: none twice, none the demonstrations already hold)."""
    taken = set(int(s) for s in used)
    stride = seeds.DEMONSTRATIONS_PER_TRAINING_SEED
    out = [s for s in demo_seeds(training_seed, stride) if s not in taken][:int(count)]
    if len(out) < count:
        raise ValueError(f"training seed {training_seed} has {stride} demonstration seeds; "
                         f"{len(taken)} are used and {count} more were asked for")
    return out


def demonstrations_path(path: str) -> str:
    """``path`` as given when it exists (from the working directory); otherwise, for a relative path, the
    same path inside the project (``tether_env.paths.PROJECT_DIR``: so the shipped
    ``data/demonstrations/NAME.npz``, in ``tether_env.paths.DEMONSTRATIONS_DIR``, each recording
    described in the ``.yaml`` beside it, works from any directory); otherwise ``path`` unchanged, for
    :func:`load_demonstrations` to report."""
    if os.path.exists(path) or os.path.isabs(path):
        return path
    inside = os.path.join(PROJECT_DIR, path)
    return inside if os.path.exists(inside) else path


def load_demonstrations(path: str, observation_size: int, action_size: int) -> "Demonstrations":
    """The saved demonstrations at ``path`` (a ``demonstrations.npz``, or a run directory holding one:
    ``imitation.demonstrations``), checked against the agent they are to be fitted to: rows of
    ``observation_size`` entries (what the agent observes) and ``action_size`` fitted channels, and
    seeds that are demonstration seeds (``tether_env.tasks.seeds.DEMONSTRATION``). A relative
    ``path`` that the working directory lacks is looked up in the project (:func:`demonstrations_path`)."""
    path = demonstrations_path(path)
    file = os.path.join(path, DEMONSTRATIONS_FILE) if os.path.isdir(path) else path
    if not os.path.isfile(file):
        raise ValueError(f"imitation.demonstrations: no demonstrations file at {file!r} (a demonstrations.npz "
                         "that train.py saved, or its run directory)")
    demos = Demonstrations.load(file)
    if demos.observations.shape[1] != observation_size:
        raise ValueError(f"imitation.demonstrations: {file!r} holds observations of {demos.observations.shape[1]} "
                         f"entries; this agent observes {observation_size} (its observation_entries and time "
                         "feature must be those the demonstrations were recorded with)")
    if demos.optimal.shape[1] != action_size:
        raise ValueError(f"imitation.demonstrations: {file!r} holds actions on {demos.optimal.shape[1]} channels; "
                         f"this agent acts on {action_size}")
    bad = [s for s in demos.seeds if s not in seeds.DEMONSTRATION]
    if bad:
        raise ValueError(f"imitation.demonstrations: {file!r} holds episodes of seeds {bad[:5]}, outside the "
                         f"demonstration seeds {seeds.DEMONSTRATION.first}..{seeds.DEMONSTRATION.stop - 1}")
    return demos


def task_overrides(task_name: str, env_kwargs: dict) -> dict:
    """The entries of ``env_kwargs`` that differ from the task's benchmark kwargs (what the bound and
    :func:`baselines.optimal.seed_case` take as ``overrides``)."""
    base = get_task(task_name).env_kwargs()
    return {k: v for k, v in env_kwargs.items() if k != "task" and base.get(k) != v}



# ------------------------------------------------------------------------------------------------
# 1. the bound on the demonstration episodes
# ------------------------------------------------------------------------------------------------
def _solve_one(item) -> dict:
    task_name, seed, overrides = item
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = task_bound(task_name, seed, overrides=overrides or None, replay=False, flexible_replay=False)
    return {k: r[k] for k in ("seed", "controls", "segment_s", "feasible", "status", "solve_s", "metrics",
                              "reference") if k in r} | {"times": r.get("times")}


def solve_demonstrations(task_name: str, seeds, overrides: dict | None = None, workers: int | None = None,
                         progress: bool = True) -> list[dict]:
    """The bound (:func:`baselines.optimal.task_bound`, rigid model, no replay checks) on each of
    ``seeds`` in the task's benchmark environment with ``overrides``; one dict per seed with the
    optimal ``controls`` (rows: total current [A], and tension [N] with the reel), ``segment_s``,
    ``feasible``, ``status`` and the optimiser's ``metrics`` beside the reference's."""
    items = [(task_name, int(s), dict(overrides or {})) for s in seeds]
    return run_cases(_solve_one, items, prepare=prebuild_cache, workers=workers, progress=progress, desc="bound on demonstration seeds")



# ------------------------------------------------------------------------------------------------
# 2. the demonstrations in the agent's environment
# ------------------------------------------------------------------------------------------------
@dataclass
class Demonstrations:
    """Decisions of the optimal controls replayed in the agent's environment.

    ``observations`` ``(N, d)``: what the agent observes (the environment's observation, and the
    time left when the agent has the time feature); ``reference`` and ``optimal`` ``(N, k)``: the
    base policy's action and the optimal action on the ``k`` corrected channels; ``episode``
    ``(N,)``: the index of the demonstration episode; ``seeds``; ``metrics``: the episode metrics of
    each replay (:func:`tether_env.tasks.episode_metrics`) and of the reference on the same seed;
    ``tension_ratio``: the environment's tension map the actions are encoded in (its kwarg
    ``tension_ratio``; 0 for the default map, and for files saved before the map was recorded).
    """

    observations: np.ndarray
    reference: np.ndarray
    optimal: np.ndarray
    episode: np.ndarray
    seeds: list
    metrics: list = field(default_factory=list)
    tension_ratio: float = 0.0  # the tension map of the actions: 0 the piecewise-linear one, R > 1 ``T_eq R^a``

    def __len__(self) -> int:
        return int(self.observations.shape[0])

    def save(self, path: str) -> None:
        """Write the arrays and seeds to ``path`` (``.npz``; the metrics go in the run's config), through a
        temporary file and a rename, so that a run stopped while writing keeps the previous file whole."""
        tmp = f"{path}.tmp"
        with open(tmp, "wb") as f:
            np.savez_compressed(f, observations=self.observations, reference=self.reference, optimal=self.optimal,
                                episode=self.episode, seeds=np.asarray(self.seeds, dtype=np.int64),
                                tension_ratio=np.float64(self.tension_ratio))
        os.replace(tmp, path)

    @classmethod
    def load(cls, path: str) -> "Demonstrations":
        """Read what :meth:`save` wrote (no pickles)."""
        with np.load(path, allow_pickle=False) as d:
            return cls(observations=d["observations"], reference=d["reference"], optimal=d["optimal"],
                       episode=d["episode"], seeds=[int(s) for s in d["seeds"]],
                       tension_ratio=float(d["tension_ratio"]) if "tension_ratio" in d.files else 0.0)

    def extended(self, more: "Demonstrations") -> "Demonstrations":
        """These decisions followed by ``more``'s (its episodes numbered after these; both in one tension map)."""
        if more.tension_ratio != self.tension_ratio:
            raise ValueError(f"demonstrations in different tension maps (tension_ratio {self.tension_ratio:g} and "
                             f"{more.tension_ratio:g}) cannot be joined; re-encode one (reencoded_tension)")
        return Demonstrations(observations=np.concatenate([self.observations, more.observations]),
                              reference=np.concatenate([self.reference, more.reference]),
                              optimal=np.concatenate([self.optimal, more.optimal]),
                              episode=np.concatenate([self.episode, more.episode + len(self.seeds)]),
                              seeds=list(self.seeds) + list(more.seeds), metrics=list(self.metrics) + list(more.metrics),
                              tension_ratio=self.tension_ratio)

    def summary(self) -> dict:
        """Episodes, decisions, and the replays' cost against the reference's (means over episodes)."""
        out = {"episodes": len(self.seeds), "decisions": len(self)}
        if self.metrics:
            out["replay_successes"] = int(sum(bool(m["replay"].get("success")) for m in self.metrics))
        pairs = [m for m in self.metrics if m.get("reference")]
        if pairs:
            out["replay_J_phi_theta_over_reference"] = float(np.mean(
                [m["replay"]["J_phi_theta"] / m["reference"]["J_phi_theta"] for m in pairs]))
            out["replay_J_I_over_reference"] = float(np.mean(
                [m["replay"]["J_I"] / max(m["reference"]["J_I"], 1e-12) for m in pairs]))
        return out


def _record_episode(env, seed: int, act, base, channels, time_feature: bool, label=None, entries=None):
    """One episode of ``act(obs, info, k) -> action`` in ``env`` from ``reset(seed=seed)``: the rows of
    what the agent observes, the base policy's action and the demonstrated action on ``channels``,
    and the episode's metrics (:func:`tether_env.tasks.episode_metrics`). With ``label(obs, info, k)``
    the demonstrated action is ``label``'s while ``act``'s is flown (DAgger), ``act`` getting what the
    agent observes: the observation's ``entries`` (all of them for ``None``), and the time left
    with ``time_feature``."""
    index = None if entries is None else observation_indices(entries)

    raw = env.unwrapped
    max_steps = int(raw.config.max_steps)
    obs, info = env.reset(seed=int(seed))
    keys = ("time_s", "theta", "phi", "current", "control_current", "length", "deflection", "impulse")
    hist = {k: [np.copy(info[k])] for k in keys if k in info}
    rows_obs, rows_ref, rows_opt = [], [], []
    k = 0
    terminated = truncated = False
    while not (terminated or truncated):
        a_ref = np.asarray(base.predict(obs, deterministic=True)[0], dtype=np.float64)
        seen = np.asarray(obs) if index is None else np.asarray(obs)[index]
        seen = np.append(seen, max(0.0, 1.0 - k / max_steps)) if time_feature else seen
        a_opt = np.clip(np.asarray((label or act)(obs, info, k), dtype=np.float64), -1.0, 1.0)
        flown = a_opt if label is None else np.clip(np.asarray(act(seen, info, k), dtype=np.float64), -1.0, 1.0)
        rows_obs.append(np.asarray(seen, dtype=np.float32))
        rows_ref.append(a_ref[channels])
        rows_opt.append(a_opt[channels])
        obs, _, terminated, truncated, info = env.step(flown.astype(np.float32))
        for key in hist:
            hist[key].append(np.copy(info[key]))
        k += 1
    metrics = episode_metrics({key: np.asarray(v) for key, v in hist.items()}, raw.config.task_spec,
                              bool(terminated))
    return np.array(rows_obs), np.array(rows_ref), np.array(rows_opt), metrics


def _record_one(item):
    task_name, sol, env_id, env_kwargs, residual_kwargs, time_feature = item
    case = seed_case(task_name, sol["seed"], task_overrides(task_name, env_kwargs))
    controls = np.asarray(sol["controls"], dtype=float)
    times = sol.get("times")
    if times is None:  # the columns are k * segment_s, the last one ending at the episode's end
        n_col = controls.reshape(controls.shape[0] if controls.ndim > 1 else 1, -1).shape[1]
        times = np.minimum(np.arange(n_col + 1) * float(sol["segment_s"]), case.horizon_s)
    env = gym.make(canonical_env_id(env_id), **env_kwargs)
    try:
        raw = env.unwrapped
        base = make_reference(env, base=(residual_kwargs or {}).get("base", "reference"))
        channels = _channels(list(raw.config.action_names), (residual_kwargs or {}).get("channels"))
        policy = controls_policy(case, controls, np.asarray(times, dtype=float), raw.config.codec)
        obs, ref, opt, metrics = _record_episode(env, sol["seed"], policy, base, channels, time_feature)
    finally:
        env.close()
    return obs, ref, opt, {"seed": int(sol["seed"]), "replay": metrics, "reference": sol.get("reference")}


def record_demonstrations(task_name: str, solutions, env_id: str = ENV_ID, env_kwargs: dict | None = None,
                          residual_kwargs: dict | None = None, time_feature: bool = False, workers: int | None = None,
                          progress: bool = True) -> Demonstrations:
    """Replay each feasible solution of :func:`solve_demonstrations` open loop in ``gym.make(env_id,
    **env_kwargs)`` (the agent's environment) and record every decision (:class:`Demonstrations`).

    The base policy is the one the residual agent corrects (:func:`agents.residual.make_reference`
    on ``residual_kwargs['base']``), evaluated on the same observation; ``residual_kwargs['channels']``
    selects the corrected channels; with ``time_feature`` the observation gets the time left
    (as :class:`agents.envs.TimeFeature` appends it); ``env_kwargs=None``: the task's benchmark
    configuration.
    """
    _check_action_residual(residual_kwargs)
    env_kwargs = _agent_env_kwargs(task_name, env_kwargs)
    usable = [s for s in solutions if s.get("feasible")]
    if not usable:
        raise ValueError(f"no feasible bound among the {len(solutions)} demonstration episodes")
    items = [(task_name, s, env_id, env_kwargs, dict(residual_kwargs or {}), bool(time_feature)) for s in usable]
    out = run_cases(_record_one, items, prepare=prebuild_cache, workers=workers, progress=progress, desc="replaying the bound")
    return _demonstrations(out, env_kwargs)


def _demonstrations(out, env_kwargs: dict) -> "Demonstrations":
    return Demonstrations(tension_ratio=float(env_kwargs.get("tension_ratio") or 0.0),
                          observations=np.concatenate([o[0] for o in out]),
                          reference=np.concatenate([o[1] for o in out]),
                          optimal=np.concatenate([o[2] for o in out]),
                          episode=np.concatenate([np.full(len(o[0]), i) for i, o in enumerate(out)]),
                          seeds=[o[3]["seed"] for o in out], metrics=[o[3] for o in out])


def _agent_env_kwargs(task_name: str, env_kwargs: dict | None) -> dict:
    """``env_kwargs`` with the task set; ``None``: the task's benchmark configuration
    (``tether_env.tasks.task(task_name).env_kwargs()``, not the task alone, which keeps the env's
    other defaults such as its decision interval)."""
    if env_kwargs is None:
        return get_task(task_name).env_kwargs()
    out = dict(env_kwargs)
    out.setdefault("task", task_name)
    return out


def _check_action_residual(residual_kwargs):
    if residual_kwargs and residual_kwargs.get("compose", "action") != "action":
        raise ValueError("behaviour cloning fits an action-level residual: residual_compose must be 'action', "
                         f"got {residual_kwargs.get('compose')!r}")


def reencoded_tension(demos: "Demonstrations", config, channels, column: int) -> "Demonstrations":
    """``demos`` with the tension channel's actions (``optimal`` and ``reference``) re-encoded from
    the tension map they were recorded in (``demos.tension_ratio``) into ``config``'s: the same
    tension [N] at the length ``observations[:, column] * L_f``, clipped to [-1, 1] like any action.
    ``config``: the agent's ``EnvConfig``; ``channels``: indices of its corrected channels."""
    target = config.codec
    names = [config.action_names[i] for i in channels]
    if demos.tension_ratio == target.tension_ratio or "tension" not in names:
        return dataclasses.replace(demos, tension_ratio=target.tension_ratio)
    source = Codec(target.scale_values, target.action_names, target.tether, target.attachment_speed,
                   target.tension_max, demos.tension_ratio)
    k = names.index("tension")
    lengths = np.maximum(np.asarray(demos.observations, dtype=np.float64)[:, column] * target.tether.full_length, 1e-9)
    out = {}
    for key in ("optimal", "reference"):
        actions = np.array(getattr(demos, key), dtype=np.float64)
        for row, (a, length) in enumerate(zip(actions[:, k].tolist(), lengths.tolist())):
            tension = source.tension(a, length)
            actions[row, k] = target.action_from_controls(0.0, tension, (0.0, 0.0), length)[target.index["tension"]]
        out[key] = actions
    return dataclasses.replace(demos, tension_ratio=target.tension_ratio, **out)


