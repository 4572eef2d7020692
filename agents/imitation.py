"""Behaviour cloning from the optimal-control bound: a residual agent that starts where the bound is.

On stationkeeping the reference is within 2.4 % of the bound (``baselines.optimal.task_bound``),
and agents trained on the reward never found the way down: the bound's controls differ from the
reference's by a few tenths of an ampere placed over a whole episode (more current while the
libration is large, less in the last periods, the in-plane swing kept lower), a difference that a
policy gradient sees only through the noise of an episode's return. The bound itself says what to
do on every episode it solves, so the agent learns it by supervision:

1. solve the bound on demonstration episodes (:data:`DEMO_SEED0` and on, never the benchmark's
   held-out seeds nor the training-time evaluation seeds), :func:`solve_demonstrations`;
2. replay each episode's optimal controls in the agent's own environment (the task's benchmark
   configuration, the flexible tether) and record what the agent would observe there, the
   reference's action and the optimal action at every decision, :func:`record_demonstrations`;
3. fit the residual policy's mean action so that the composed action
   ``clip(reference + scale * clip(agent, -1, 1), -1, 1)`` (:class:`agents.residual.ResidualWrapper`)
   reproduces the optimal one, :func:`clone_policy`; the observations are normalized with the
   demonstrations' statistics (``VecNormalize.obs_rms``).

The policy is an SB3 ``ActorCriticPolicy`` (PPO, A2C): the result is an ordinary trained agent
(model, ``vecnormalize.pkl``, ``config.yaml``) that ``train.py`` can fine-tune with the reward and
``agents.evaluate`` scores like any other. ``train.py`` does all of it when the hyperparameter
entry has an ``imitation`` mapping (:class:`ImitationConfig`).

The bound is open loop on the rigid model and knows the episode's system; the clone is a
feedback law on the observations, so it generalizes only as far as the demonstrations cover the
states it visits.

With ``teacher`` set to a feedback law of :data:`agents.residual.BASES` (``ImitationConfig.teacher``,
e.g. ``"receding_horizon"``), steps 1-2 are replaced by running that law closed loop in the
agent's environment on the demonstration episodes (:func:`record_teacher_demonstrations`); its
actions are the targets of step 3. A feedback teacher can also label the states the clone itself
visits (DAgger, Ross, Gordon & Bagnell 2011): ``dagger_rounds`` times, the clone flies
``dagger_episodes`` new episodes while the teacher, run alongside on the same observations, says
what it would do (:func:`record_dagger_demonstrations`); those decisions join the demonstrations
and the actor is fitted again.

The receding-horizon teacher's flown actions are not a function of what it observes (between plans
it flies a plan fixed up to ``replan_steps`` decisions earlier, and tracks that plan's length), so
a feedforward clone of them averages over what it cannot see. Its plans are: with ``labels:
plans`` every node of every plan is a row (:func:`plan_rows`), the node's control being, by the
principle of optimality, the plan's optimal control from the node's state at the node's time;
the agent observes the entries a node determines (:data:`PLAN_ENTRIES`, ``observation_entries``)
and the time left, and in a DAgger round the teacher plans from the clone's states
(:func:`record_plan_demonstrations`).
"""
from __future__ import annotations

import dataclasses
import math
import os
import time
from dataclasses import dataclass, field

import numpy as np

from tether_env.paths import PROJECT_DIR

DEMO_SEED0 = 500_000  # first demonstration seed; training seed s uses DEMO_SEED0 + DEMO_SEED_STRIDE * s + k
DEMO_SEED_STRIDE = 1_000
DEMONSTRATIONS_FILE = "demonstrations.npz"  # a run directory's saved demonstrations (Demonstrations.save)


@dataclass(frozen=True)
class ImitationConfig:
    """Options of the behaviour cloning (the ``imitation`` mapping of a hyperparameter entry)."""

    episodes: int = 120
    """demonstration episodes: the bound solved on seeds ``DEMO_SEED0 + 1000 * seed + k``, ``k < episodes``"""
    epochs: int = 300
    """passes over the demonstrations"""
    learning_rate: float = 1e-3
    """Adam step size of the fit"""
    batch_size: int = 256
    """decisions per gradient step"""
    weight_decay: float = 1e-4
    """Adam weight decay (L2 on the actor's weights)"""
    action_penalty: float = 1e-3
    """weight of ``mean(agent_action^2)`` in the loss: keeps the residual at zero where any value would do
    (the reference and the bound both saturated)"""
    validation_fraction: float = 0.2
    """share of the demonstration episodes held out of the fit to report a validation loss"""
    eval_every: int = 50
    """epochs between closed-loop evaluations on the training-time evaluation seeds (0: only at the end)"""
    workers: int | None = None
    """processes solving the bound or running the teacher (default: every core)"""
    teacher: str = "bound"
    """what is cloned: ``"bound"`` (the task's optimal-control bound, replayed open loop) or a feedback law of
    :data:`agents.residual.BASES` run closed loop in the agent's environment (e.g. ``"receding_horizon"``)"""

    tension_units: str = "action"
    """units of the tension channel's error in the loss: ``"action"`` (the action itself), or
    ``"equilibrium"``: the tension in units of the equilibrium tension at the decision's length,
    ``T / T_eq(l)`` (:func:`equilibrium_units`; the same as the action's at full length, and 100
    times finer at 400 m, where the channel's positive half spans 104 ``T_eq``)"""
    dagger_rounds: int = 0
    """DAgger rounds after the first fit (a feedback ``teacher`` only): the clone flies new episodes, the
    teacher labels the decisions, the actor is fitted again on everything"""
    dagger_episodes: int = 8
    """episodes a DAgger round, on the demonstration seeds after the first ``episodes``"""
    labels: str = "actions"
    """the targets a feedback teacher's episodes give: ``"actions"``, the action it flew at each decision;
    ``"plans"`` (teacher ``"receding_horizon"`` only), every node of every plan it solved, each a
    (state, time) -> control pair by the principle of optimality (:func:`record_plan_demonstrations`)"""
    teacher_options: dict = field(default_factory=dict)
    """keyword options of a feedback ``teacher``'s constructor (e.g. ``{"late_arrive_by_rad": 19.0}`` for
    ``"receding_horizon"``: a plan for the states too late for the nominal arrival, such as a lagging
    clone's); ``{}``: the teacher as the benchmark scores it"""
    freeze_observation_statistics: bool = True
    """keep the observation normalization (``VecNormalize.obs_rms``) at the demonstrations' statistics during
    the reinforcement learning that follows the fit (:func:`frozen_running_mean_std`): the actor was fitted
    on inputs normalized by them, and statistics that follow the new rollouts change the function it
    computes (a clone scored at its fit can lose every success before one gradient step); ``False``:
    the running statistics, as ``VecNormalize`` keeps them"""
    demonstrations: str | None = None
    """a saved ``demonstrations.npz`` (or the run directory holding one) fitted instead of recording the
    teacher's ``episodes``: the fit and the DAgger rounds start from its decisions, and the rounds fly
    the training seed's demonstration seeds that it does not hold (:func:`load_demonstrations`);
    ``None``: record them"""

    def __post_init__(self):
        for name in ("episodes", "epochs", "batch_size", "dagger_episodes"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int) or v < 1:
                raise ValueError(f"imitation.{name} must be an integer >= 1, got {v!r}")
        if isinstance(self.dagger_rounds, bool) or not isinstance(self.dagger_rounds, int) or self.dagger_rounds < 0:
            raise ValueError(f"imitation.dagger_rounds must be an integer >= 0, got {self.dagger_rounds!r}")
        if self.total_episodes > DEMO_SEED_STRIDE:
            raise ValueError(f"imitation.episodes + dagger_rounds * dagger_episodes must be at most {DEMO_SEED_STRIDE} "
                             f"(the seed stride of a training seed), got {self.total_episodes}")
        if isinstance(self.eval_every, bool) or not isinstance(self.eval_every, int) or self.eval_every < 0:
            raise ValueError(f"imitation.eval_every must be an integer >= 0, got {self.eval_every!r}")
        for name in ("learning_rate",):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"imitation.{name} must be a finite number > 0, got {v!r}")
        for name in ("weight_decay", "action_penalty"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0):
                raise ValueError(f"imitation.{name} must be a finite number >= 0, got {v!r}")
        if not (isinstance(self.validation_fraction, (int, float)) and 0.0 <= self.validation_fraction < 1.0):
            raise ValueError(f"imitation.validation_fraction must be in [0, 1), got {self.validation_fraction!r}")
        from .residual import BASES

        if self.teacher != "bound" and self.teacher not in BASES:
            raise ValueError(f"imitation.teacher must be 'bound' or one of {', '.join(map(repr, BASES))}, "
                             f"got {self.teacher!r}")
        if not isinstance(self.freeze_observation_statistics, bool):
            raise ValueError(f"imitation.freeze_observation_statistics must be true or false, "
                             f"got {self.freeze_observation_statistics!r}")
        if self.tension_units not in ("action", "equilibrium"):
            raise ValueError(f"imitation.tension_units must be 'action' or 'equilibrium', got {self.tension_units!r}")
        if self.labels not in ("actions", "plans"):
            raise ValueError(f"imitation.labels must be 'actions' or 'plans', got {self.labels!r}")
        if not isinstance(self.teacher_options, dict) or not all(isinstance(k, str) for k in self.teacher_options):
            raise ValueError(f"imitation.teacher_options must be a mapping of option names to values, "
                             f"got {self.teacher_options!r}")
        if self.teacher_options and self.teacher == "bound":
            raise ValueError("imitation.teacher_options are options of a feedback teacher; the bound takes none")
        if self.teacher in ("receding_horizon", "swing_retrieval"):  # names and values checked here, not in a worker
            from baselines.receding_horizon import RecedingHorizonOptions
            from baselines.swing_retrieval import SwingRetrievalGains, checked_options

            cls = RecedingHorizonOptions if self.teacher == "receding_horizon" else SwingRetrievalGains
            try:
                checked_options(cls, self.teacher_options, "option")
            except ValueError as e:
                raise ValueError(f"imitation.teacher_options of the {self.teacher} teacher: {e}") from None
        if self.teacher == "reference":  # names checked here (the values by the policy, in the worker)
            from baselines.policy import REFERENCE_OPTIONS

            bad = sorted(set(self.teacher_options) - set(REFERENCE_OPTIONS))
            if bad:
                raise ValueError(f"imitation.teacher_options of the reference teacher: unknown option(s) {bad}; the "
                                 f"options are {', '.join(REFERENCE_OPTIONS)}")
        if self.labels == "plans" and self.teacher != "receding_horizon":
            raise ValueError("imitation.labels 'plans' needs the teacher that plans: set imitation.teacher to "
                             f"'receding_horizon' (got {self.teacher!r})")
        if self.dagger_rounds and self.teacher == "bound":
            raise ValueError("imitation.dagger_rounds needs a feedback teacher (the bound's controls are open loop and "
                             f"cannot label the clone's states): set imitation.teacher to one of "
                             f"{', '.join(map(repr, BASES))}")
        if self.demonstrations is not None and (not isinstance(self.demonstrations, str) or not self.demonstrations):
            raise ValueError(f"imitation.demonstrations must be the path of a demonstrations.npz (or of the run "
                             f"directory holding one) or null, got {self.demonstrations!r}")
        if self.workers is not None and (isinstance(self.workers, bool) or not isinstance(self.workers, int)
                                         or self.workers < 1):
            raise ValueError(f"imitation.workers must be an integer >= 1 or null, got {self.workers!r}")

    @property
    def total_episodes(self) -> int:
        """Demonstration seeds used: the first fit's and every DAgger round's."""
        return self.episodes + self.dagger_rounds * self.dagger_episodes

    @classmethod
    def from_mapping(cls, spec) -> "ImitationConfig":
        """From the hyperparameter file's mapping (``True``: the defaults); unknown keys are an error."""
        if spec is True:
            return cls()
        if not isinstance(spec, dict):
            raise ValueError(f"imitation must be a mapping of options ({', '.join(cls.option_names())}) or true, "
                             f"got {spec!r}")
        bad = sorted(set(spec) - set(cls.option_names()))
        if bad:
            raise ValueError(f"imitation: unknown option(s) {', '.join(map(repr, bad))}; the options are "
                             f"{', '.join(cls.option_names())}")
        return cls(**spec)

    @classmethod
    def option_names(cls) -> tuple[str, ...]:
        return tuple(f.name for f in dataclasses.fields(cls))


def demo_seeds(training_seed: int, episodes: int) -> list[int]:
    """The demonstration seeds of a training seed: ``DEMO_SEED0 + 1000 * training_seed + k``, ``k < episodes``
    (disjoint from the training-time evaluation seeds 10000.. and the held-out seeds 1000000..)."""
    if isinstance(training_seed, bool) or not isinstance(training_seed, (int, np.integer)) or training_seed < 0:
        raise ValueError(f"training_seed must be an integer >= 0, got {training_seed!r}")
    first = DEMO_SEED0 + DEMO_SEED_STRIDE * int(training_seed)
    if first + episodes > 1_000_000:
        raise ValueError(f"training_seed {training_seed} puts demonstration seeds among the held-out ones "
                         "(1000000..): use a training seed below 500")
    return [first + k for k in range(int(episodes))]


def fresh_seeds(training_seed: int, used, count: int) -> list[int]:
    """The first ``count`` demonstration seeds of ``training_seed`` (:func:`demo_seeds`) not in ``used``
    (the seeds a DAgger round flies: none twice, none the demonstrations already hold)."""
    taken = set(int(s) for s in used)
    out = [s for s in demo_seeds(training_seed, DEMO_SEED_STRIDE) if s not in taken][:int(count)]
    if len(out) < count:
        raise ValueError(f"training seed {training_seed} has {DEMO_SEED_STRIDE} demonstration seeds; "
                         f"{len(taken)} are used and {count} more were asked for")
    return out


def demonstrations_path(path: str) -> str:
    """``path`` as given when it exists (from the working directory); otherwise, for a relative path, the
    same path inside the project (so the shipped ``data/demonstrations/NAME.npz``, each recording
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
    seeds that are demonstration seeds (``DEMO_SEED0`` up to the held-out benchmark seeds). A relative
    ``path`` that the working directory lacks is looked up in the project (:func:`demonstrations_path`)."""
    from .evaluate import HELDOUT_SEED0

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
    bad = [s for s in demos.seeds if not DEMO_SEED0 <= s < HELDOUT_SEED0]
    if bad:
        raise ValueError(f"imitation.demonstrations: {file!r} holds episodes of seeds {bad[:5]}, outside the "
                         f"demonstration seeds {DEMO_SEED0}..{HELDOUT_SEED0 - 1}")
    return demos


def task_overrides(task_name: str, env_kwargs: dict) -> dict:
    """The entries of ``env_kwargs`` that differ from the task's benchmark kwargs (what the bound and
    :func:`baselines.optimal.seed_case` take as ``overrides``)."""
    from tether_env.tasks import task as get_task

    base = get_task(task_name).env_kwargs()
    return {k: v for k, v in env_kwargs.items() if k != "task" and base.get(k) != v}


# ------------------------------------------------------------------------------------------------
# 1. the bound on the demonstration episodes
# ------------------------------------------------------------------------------------------------
def _solve_one(item) -> dict:
    task_name, seed, overrides = item
    import warnings

    from baselines.optimal import task_bound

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
    from tether_env.env import prebuild_cache
    from tether_env.parallel import run_cases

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
    from tether_env.tasks import episode_metrics

    from .envs import observation_indices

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
    import gymnasium as gym

    from baselines.optimal import controls_policy, seed_case

    from .algos import canonical_env_id
    from .residual import _channels, make_reference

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


def _teacher_one(item):
    seed, teacher, env_id, env_kwargs, residual_kwargs, time_feature, teacher_options = item
    import gymnasium as gym

    from .algos import canonical_env_id
    from .residual import _channels, make_reference

    env = gym.make(canonical_env_id(env_id), **env_kwargs)
    try:
        raw = env.unwrapped
        base = make_reference(env, base=(residual_kwargs or {}).get("base", "reference"))
        law = make_reference(env, base=teacher, **teacher_options)
        channels = _channels(list(raw.config.action_names), (residual_kwargs or {}).get("channels"))

        def act(obs, info, k):
            return law.predict(obs, episode_start=np.array([k == 0]), deterministic=True)[0]

        obs, ref, opt, metrics = _record_episode(env, seed, act, base, channels, time_feature)
    finally:
        env.close()
    return obs, ref, opt, {"seed": int(seed), "replay": metrics, "reference": None}


class ClonedActor:
    """The deterministic action of an SB3 ``ActorCriticPolicy`` (``predict(..., deterministic=True)``)
    behind its ``VecNormalize`` observation statistics, as a picklable function of what the agent
    observes (for the worker processes of :func:`record_dagger_demonstrations`).

    Args:
        policy: the actor-critic policy (flat observations, no features extractor of its own).
        normalize: the agent's ``VecNormalize`` or ``None``; its statistics are copied here.
    """

    def __init__(self, policy, normalize=None):
        import copy

        from stable_baselines3.common.policies import ActorCriticPolicy
        from stable_baselines3.common.torch_layers import FlattenExtractor

        if not isinstance(policy, ActorCriticPolicy) or not isinstance(policy.pi_features_extractor, FlattenExtractor):
            raise ValueError("ClonedActor takes an actor-critic policy on flat observations (PPO, A2C 'MlpPolicy'), "
                             f"got {type(policy).__name__}")
        self.net = copy.deepcopy(policy.mlp_extractor.policy_net).cpu().eval()
        self.head = copy.deepcopy(policy.action_net).cpu().eval()
        self.low, self.high = policy.action_space.low, policy.action_space.high
        self.stats = None
        if normalize is not None and normalize.norm_obs:
            self.stats = (np.copy(normalize.obs_rms.mean), np.copy(normalize.obs_rms.var), float(normalize.clip_obs),
                          float(normalize.epsilon))

    def __call__(self, observation) -> np.ndarray:
        import torch

        x = np.asarray(observation)
        if self.stats is not None:  # as VecNormalize.normalize_obs
            mean, var, clip, eps = self.stats
            x = np.clip((x - mean) / np.sqrt(var + eps), -clip, clip)
        with torch.no_grad():
            out = self.head(self.net(torch.as_tensor(np.asarray(x, dtype=np.float32)[None])))[0].numpy()
        return np.clip(out, self.low, self.high)


def _dagger_one(item):
    seed, teacher, actor, env_id, env_kwargs, residual_kwargs, time_feature, teacher_options = item
    import gymnasium as gym
    import torch

    from .algos import canonical_env_id
    from .residual import _channels, compose_action, make_reference

    torch.set_num_threads(1)
    env = gym.make(canonical_env_id(env_id), **env_kwargs)
    try:
        raw = env.unwrapped
        residual = residual_kwargs is not None
        base = make_reference(env, base=(residual_kwargs or {}).get("base", "reference"))
        law = make_reference(env, base=teacher, **teacher_options)
        channels = _channels(list(raw.config.action_names), (residual_kwargs or {}).get("channels"))
        low, high = env.action_space.low, env.action_space.high
        obs_dim = env.observation_space.shape[0]

        def act(seen, info, k):  # the clone, composed as agents.residual.ResidualWrapper does
            if not residual:
                return actor(seen)
            a_ref = np.clip(np.asarray(base.predict(seen[:obs_dim], deterministic=True)[0], dtype=np.float64), low, high)
            return compose_action(a_ref, actor(seen), channels, float(residual_kwargs["scale"]), low, high)

        def label(obs, info, k):
            return law.predict(obs, episode_start=np.array([k == 0]), deterministic=True)[0]

        obs, ref, opt, metrics = _record_episode(env, seed, act, base, channels, time_feature, label=label)
    finally:
        env.close()
    return obs, ref, opt, {"seed": int(seed), "replay": metrics, "reference": None}


def record_dagger_demonstrations(task_name: str, seeds, teacher: str, actor: ClonedActor,
                                 env_id: str = "TetherLibration-v0", env_kwargs: dict | None = None,
                                 residual_kwargs: dict | None = None, time_feature: bool = False,
                                 workers: int | None = None, progress: bool = True,
                                 teacher_options: dict | None = None) -> "Demonstrations":
    """DAgger's data: the clone ``actor`` (composed with the base policy as the residual agent is,
    ``residual_kwargs``; ``None``: the actor's action is the whole action) flies each of ``seeds``
    in ``gym.make(env_id, **env_kwargs)`` while the feedback law ``teacher`` sees the same
    observations; every decision is recorded with the teacher's action as the target
    (:class:`Demonstrations`; ``metrics``: the clone's episodes); ``env_kwargs=None``: the task's
    benchmark configuration; ``teacher_options``: keywords of the teacher's constructor."""
    from tether_env.env import prebuild_cache
    from tether_env.parallel import run_cases

    _check_action_residual(residual_kwargs)
    env_kwargs = _agent_env_kwargs(task_name, env_kwargs)
    res = None if residual_kwargs is None else dict(residual_kwargs)
    items = [(int(s), teacher, actor, env_id, env_kwargs, res, bool(time_feature), dict(teacher_options or {}))
             for s in seeds]
    out = run_cases(_dagger_one, items, prepare=prebuild_cache, workers=workers, progress=progress,
                    desc=f"the clone flying, the {teacher} labelling")
    return _demonstrations(out, env_kwargs)


# The observation entries a node of a receding-horizon plan determines: the rigid state (Table 1:
# angles, rates, length and its rate; the rigid tether's deployed length is its range) at the node,
# and the entries that depend on the time alone (the field and the orbit phase along the orbit,
# the task's target). Not the flexible shape, the tension, the current or the attachment's motion.
PLAN_ENTRIES = ("length", "length_rate", "theta", "phi", "theta_rate", "phi_rate", "field_x", "field_y", "field_z",
                "sin_phase", "cos_phase", "target_length", "range", "range_rate")


class _PlanLog:
    """The receding-horizon law as ``act(obs, info, k)`` (its action), keeping every observation it was
    given and every plan it flew (each converged plan, once)."""

    def __init__(self, law):
        self.law, self.observations, self.plans = law, [], []

    def __call__(self, obs, info, k):
        a = self.law.predict(obs, episode_start=np.array([k == 0]), deterministic=True)[0]
        self.observations.append(np.array(obs, dtype=np.float64))
        if self.law.plan is not None and (not self.plans or self.law.plan is not self.plans[-1]):
            self.plans.append(self.law.plan)
        return a


def plan_rows(plans, observations, config, channels, entries, time_feature: bool):
    """The demonstrations of receding-horizon ``plans`` (:func:`baselines.receding_horizon.retrieval_plan`
    results) flown in an episode whose observations were ``observations`` (one a decision).

    Every node ``j`` of a plan (time ``t_j``, rigid state ``x_j``, control ``u_j`` held to the next
    node) is a row: by the principle of optimality ``u_j`` is the plan's optimal control from
    ``x_j`` at ``t_j``, so the rows are a function of (state, time), as the flown actions (the
    plan fixed at its solution, up to ``replan_steps`` decisions earlier, plus the tracking of
    it) are not. The row's observation is the decision's nearest ``t_j`` with the
    :data:`PLAN_ENTRIES` of the state replaced by ``x_j``'s (in the codec's scales), restricted to
    ``entries``, and the time left ``1 - t_j / (max_steps control_dt)`` with ``time_feature``;
    its target is the action asking for ``u_j`` (current relative to the mission current, the
    tension encoded at the node's length), on ``channels``. Nodes past the episode's last
    decision are left out (the time-only entries are not known there).

    Returns ``(observations (N, d) float32, targets (N, k))``.
    """
    from tether_env.env.spaces import OBS_NAMES

    from .envs import observation_indices

    codec = config.codec
    w, lf = codec.tether.orbit_rate, codec.tether.full_length
    scales = codec.observation_scales()
    dt = float(config.control_dt)
    end_s = float(config.max_steps) * dt
    index = np.arange(len(OBS_NAMES)) if entries is None else observation_indices(entries)
    at = {name: OBS_NAMES.index(name) for name in ("length", "length_rate", "theta", "phi", "theta_rate", "phi_rate",
                                                   "range", "range_rate")}
    rows_obs, rows_opt = [], []
    for plan in plans:
        times, states, controls = plan["times"], plan["states"], plan["controls"]
        for j in range(controls.shape[1]):
            k = int(round(float(times[j]) / dt))
            if k >= len(observations):
                break
            theta, theta_rate, phi, phi_rate, lam, lam_rate = (float(v) for v in states[:, j])
            si = {"theta": theta, "theta_rate": theta_rate * w, "phi": phi, "phi_rate": phi_rate * w,
                  "range": lam * lf, "length": lam * lf, "range_rate": lam_rate * lf * w,
                  "length_rate": lam_rate * lf * w}
            x = np.array(observations[k], dtype=np.float64)
            for name, value in si.items():
                x[at[name]] = value / scales[at[name]]
            seen = x[index]
            if time_feature:
                seen = np.append(seen, max(0.0, 1.0 - float(times[j]) / end_s))
            a = codec.action_from_controls(float(controls[0, j]) - float(config.mission_current),
                                           float(controls[1, j]), (0.0, 0.0), lam * lf)
            rows_obs.append(np.asarray(seen, dtype=np.float32))
            rows_opt.append(np.asarray(a, dtype=np.float64)[channels])
    return np.array(rows_obs, dtype=np.float32).reshape(-1, len(index) + int(time_feature)), \
        np.array(rows_opt).reshape(-1, len(channels))


def _plans_one(item):
    seed, actor, env_id, env_kwargs, time_feature, entries, teacher_options = item
    import gymnasium as gym
    import torch

    from .algos import canonical_env_id
    from .residual import _channels, make_reference

    torch.set_num_threads(1)
    env = gym.make(canonical_env_id(env_id), **env_kwargs)
    try:
        raw = env.unwrapped
        base = make_reference(env, base="reference")  # for _record_episode's base column (unused here)
        log = _PlanLog(make_reference(env, base="receding_horizon", **teacher_options))
        channels = _channels(list(raw.config.action_names), None)
        if actor is None:  # the teacher flies
            metrics = _record_episode(env, seed, log, base, channels, time_feature, entries=entries)[3]
        else:  # the clone flies, the teacher plans from its states on its own schedule
            metrics = _record_episode(env, seed, lambda seen, info, k: actor(seen), base, channels, time_feature,
                                      label=log, entries=entries)[3]
        obs, opt = plan_rows(log.plans, log.observations, raw.config, channels, entries, time_feature)
    finally:
        env.close()
    return obs, np.zeros_like(opt), opt, {"seed": int(seed), "replay": metrics, "reference": None,
                                          "plans": len(log.plans)}


def record_plan_demonstrations(task_name: str, seeds, actor: "ClonedActor | None" = None,
                               env_id: str = "TetherLibration-v0", env_kwargs: dict | None = None,
                               time_feature: bool = True, entries=PLAN_ENTRIES, workers: int | None = None,
                               progress: bool = True, teacher_options: dict | None = None) -> "Demonstrations":
    """The receding-horizon teacher's plans as demonstrations (:func:`plan_rows`; ``labels: plans``).

    On each of ``seeds`` in ``gym.make(env_id, **env_kwargs)`` (``None``: the task's benchmark
    configuration) the teacher (:class:`baselines.receding_horizon.RecedingHorizonRetrieval`) flies
    the episode, or with ``actor`` (DAgger) the clone flies it, seeing the observation's
    ``entries`` and the time left, while the teacher plans from the clone's states on its own
    schedule. ``reference`` is zero (the agent's action is the whole action); ``metrics``: the
    flown episodes', with the number of plans. ``teacher_options``: keywords of the teacher's
    constructor (:class:`baselines.receding_horizon.RecedingHorizonOptions` fields).
    """
    from tether_env.env import prebuild_cache
    from tether_env.parallel import run_cases

    if not entries or not set(entries) <= set(PLAN_ENTRIES):
        raise ValueError(f"plan demonstrations determine only the observation entries {', '.join(PLAN_ENTRIES)}: "
                         f"observation_entries must be some of them, got {entries!r}")
    env_kwargs = _agent_env_kwargs(task_name, env_kwargs)
    items = [(int(s), actor, env_id, env_kwargs, bool(time_feature), list(entries), dict(teacher_options or {}))
             for s in seeds]
    who = "the receding-horizon teacher" if actor is None else "the clone flying, the receding-horizon planning"
    return _demonstrations(run_cases(_plans_one, items, prepare=prebuild_cache, workers=workers, progress=progress, desc=who), env_kwargs)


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
        from tether_env.tasks import task as get_task

        return get_task(task_name).env_kwargs()
    out = dict(env_kwargs)
    out.setdefault("task", task_name)
    return out


def _check_action_residual(residual_kwargs):
    if residual_kwargs and residual_kwargs.get("compose", "action") != "action":
        raise ValueError("behaviour cloning fits an action-level residual: residual_compose must be 'action', "
                         f"got {residual_kwargs.get('compose')!r}")


def record_teacher_demonstrations(task_name: str, seeds, teacher: str, env_id: str = "TetherLibration-v0",
                                  env_kwargs: dict | None = None, residual_kwargs: dict | None = None,
                                  time_feature: bool = False, workers: int | None = None,
                                  progress: bool = True, teacher_options: dict | None = None) -> Demonstrations:
    """Run the feedback law ``teacher`` (a name of :data:`agents.residual.BASES`) closed loop in
    ``gym.make(env_id, **env_kwargs)`` (the agent's environment) on each of ``seeds`` and record
    every decision (:class:`Demonstrations`; ``optimal`` holds the teacher's actions, ``metrics``
    each teacher episode's). Base policy, channels and time feature as in :func:`record_demonstrations`;
    ``env_kwargs=None``: the task's benchmark configuration; ``teacher_options``: keywords of the
    teacher's constructor."""
    from tether_env.env import prebuild_cache
    from tether_env.parallel import run_cases

    _check_action_residual(residual_kwargs)
    env_kwargs = _agent_env_kwargs(task_name, env_kwargs)
    items = [(int(s), teacher, env_id, env_kwargs, dict(residual_kwargs or {}), bool(time_feature),
              dict(teacher_options or {})) for s in seeds]
    out = run_cases(_teacher_one, items, prepare=prebuild_cache, workers=workers, progress=progress, desc=f"running the {teacher} teacher")
    return _demonstrations(out, env_kwargs)


def record_demonstrations(task_name: str, solutions, env_id: str = "TetherLibration-v0", env_kwargs: dict | None = None,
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
    from tether_env.env import prebuild_cache
    from tether_env.parallel import run_cases

    _check_action_residual(residual_kwargs)
    env_kwargs = _agent_env_kwargs(task_name, env_kwargs)
    usable = [s for s in solutions if s.get("feasible")]
    if not usable:
        raise ValueError(f"no feasible bound among the {len(solutions)} demonstration episodes")
    items = [(task_name, s, env_id, env_kwargs, dict(residual_kwargs or {}), bool(time_feature)) for s in usable]
    out = run_cases(_record_one, items, prepare=prebuild_cache, workers=workers, progress=progress, desc="replaying the bound")
    return _demonstrations(out, env_kwargs)


# ------------------------------------------------------------------------------------------------
# 3. the fit
# ------------------------------------------------------------------------------------------------
def equilibrium_units(config, observations, channels, length_column: int = 0) -> np.ndarray:
    """The slopes ``(N, k)`` that put each corrected channel's action in the loss's units
    (``ImitationConfig.tension_units = "equilibrium"``): 1 for every channel but the tension, whose
    positive half ``T = T_eq + a (T_top - T_eq)`` (``tether_env.core.envstep.tension_from_action``)
    has ``T / T_eq - 1 = a (T_top / T_eq - 1)``, the negative half ``T / T_eq - 1 = a``. With the
    ratio map (``tension_ratio = R``: ``a = log_R(T / T_eq)``) the action is already relative: slope 1.

    Args:
        config: the environment's ``EnvConfig`` (its codec and action names).
        observations: ``(N, d)`` what the agent observes (entry 0 the deployed length over ``L_f``).
        channels: indices of the corrected channels among the action names.
        length_column: the column of ``observations`` holding the length over ``L_f`` at which the
            tension is encoded.
    """
    codec = config.codec
    names = [config.action_names[i] for i in channels]
    out = np.ones((len(observations), len(names)))
    if "tension" in names and not codec.tension_ratio:
        lengths = np.asarray(observations, dtype=np.float64)[:, length_column] * codec.tether.full_length
        teq = np.array([codec.equilibrium_tension(max(float(x), 1e-9)) for x in lengths])
        out[:, names.index("tension")] = np.maximum(codec.tension_max, teq) / teq - 1.0
    return out


def loss_units(cfg: ImitationConfig, env_id: str, env_kwargs: dict, residual_kwargs: dict | None, observations,
               entries=None):
    """:func:`equilibrium_units` of the agent's environment ``gym.make(env_id, **env_kwargs)`` on its corrected
    channels when ``cfg.tension_units`` asks for them, else ``None`` (the loss in action units).
    ``entries``: the observation entries the agent sees (``None``: all), among them the deployed ``length``
    or, for plan demonstrations (whose rigid nodes encode the tension at the range), the ``range``."""
    if cfg.tension_units == "action":
        return None
    column = length_column(cfg, entries, "imitation.tension_units 'equilibrium'")
    config, channels = agent_channels(env_id, env_kwargs, residual_kwargs)
    return equilibrium_units(config, observations, channels, column)


def length_column(cfg: ImitationConfig, entries, needed_by: str) -> int:
    """The column of the agent's observation (its ``entries``, ``None``: all) holding the length the
    tension is encoded at: the deployed ``length``, or for plan demonstrations (whose rigid nodes
    encode the tension at the range) the ``range``; ``needed_by`` names the option in the error."""
    if entries is None:
        return 0
    from tether_env.env.spaces import OBS_NAMES

    seen = [n for n in OBS_NAMES if n in entries]  # the observation's order
    length = "length" if "length" in seen else "range" if cfg.labels == "plans" and "range" in seen else None
    if length is None:
        raise ValueError(f"{needed_by} needs the length observed: add 'length' (or, with labels 'plans', 'range') "
                         "to observation_entries")
    return seen.index(length)


def agent_channels(env_id: str, env_kwargs: dict, residual_kwargs: dict | None):
    """The ``EnvConfig`` of ``gym.make(env_id, **env_kwargs)`` and the indices of the corrected channels."""
    import gymnasium as gym

    from .algos import canonical_env_id
    from .residual import _channels

    env = gym.make(canonical_env_id(env_id), **env_kwargs)
    try:
        config = env.unwrapped.config
        return config, _channels(list(config.action_names), (residual_kwargs or {}).get("channels"))
    finally:
        env.close()


def reencoded_tension(demos: "Demonstrations", config, channels, column: int) -> "Demonstrations":
    """``demos`` with the tension channel's actions (``optimal`` and ``reference``) re-encoded from
    the tension map they were recorded in (``demos.tension_ratio``) into ``config``'s: the same
    tension [N] at the length ``observations[:, column] * L_f``, clipped to [-1, 1] like any action.
    ``config``: the agent's ``EnvConfig``; ``channels``: indices of its corrected channels."""
    from tether_env.env.spaces import Codec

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


def _in_units(a, slopes):
    """``a`` with its positive part scaled by ``slopes`` (torch), see :func:`equilibrium_units`."""
    import torch

    return a if slopes is None else torch.where(a > 0, a * slopes, a)

def composed_action(reference, agent_mean, scale: float):
    """``clip(reference + scale * clip(agent_mean, -1, 1), -1, 1)`` in torch (what the residual
    wrapper applies to the deterministic action of an SB3 policy, whose predict clips to ``[-1, 1]``)."""
    import torch

    return torch.clamp(reference + scale * torch.clamp(agent_mean, -1.0, 1.0), -1.0, 1.0)


def _member_means(policy, obs):
    """``(batch, members, action)``: the deterministic action (before the action-space clip) of each
    member of an :class:`agents.policies.EnsembleMlpPolicy`'s actor, or of an SB3
    ``ActorCriticPolicy``'s one actor (one member)."""
    if hasattr(policy, "member_actions"):
        return policy.member_actions(obs)
    features = policy.extract_features(obs, policy.pi_features_extractor)
    return policy.action_net(policy.mlp_extractor.forward_actor(features))[:, None, :]


def frozen_running_mean_std(stats):
    """A copy of ``stats`` (a Stable-Baselines3 ``RunningMeanStd``) whose ``update`` does nothing: as a
    ``VecNormalize``'s ``obs_rms`` it normalizes the observations by fixed statistics while the reward
    statistics still update (``VecNormalize.training`` switches both). Pickled and deep-copied as a plain
    ``RunningMeanStd`` with the same mean, variance and count, so saved statistics load anywhere and
    evaluation copies are ordinary."""
    from stable_baselines3.common.running_mean_std import RunningMeanStd

    def copy_into(cls, src):
        out = cls(shape=np.shape(src.mean))
        out.mean, out.var, out.count = np.copy(src.mean), np.copy(src.var), float(src.count)
        return out

    class FrozenRunningMeanStd(RunningMeanStd):
        def update(self, arr) -> None:  # the statistics stay what the actor was fitted on
            return None

        def __reduce__(self):
            return copy_into(RunningMeanStd, self).__reduce__()

    return copy_into(FrozenRunningMeanStd, stats)


def freeze_observation_statistics(venv) -> None:
    """Fix a ``VecNormalize``'s observation statistics at their present values (``obs_rms`` replaced by
    :func:`frozen_running_mean_std`; modified in place)."""
    venv.obs_rms = frozen_running_mean_std(venv.obs_rms)


def set_observation_statistics(venv, observations) -> None:
    """Make a ``VecNormalize``'s observation statistics those of ``observations`` (modified in place)."""
    x = np.asarray(observations, dtype=np.float64)
    venv.obs_rms.mean = x.mean(axis=0)
    venv.obs_rms.var = x.var(axis=0)
    venv.obs_rms.count = float(x.shape[0])


def clone_policy(model, demos: Demonstrations, scale: float, cfg: ImitationConfig, normalize=None, seed: int = 0,
                 evaluate=None, progress: bool = True, units=None) -> list[dict]:
    """Fit ``model.policy``'s actor (an SB3 ``ActorCriticPolicy``) to the demonstrations (in place).

    Loss: ``mean((composed_action(reference, mean, scale) - optimal)^2) + action_penalty *
    mean(mean^2)`` over the decisions of the training episodes (the first ``validation_fraction``
    of the episodes are held out of it and scored as ``val_loss``). ``normalize``: the agent's
    ``VecNormalize`` (or ``None``), whose observation statistics are set to the demonstrations'
    first. ``evaluate(epoch) -> dict``: called every ``cfg.eval_every`` epochs and after the last;
    its values join that epoch's row. Returns the rows ``{epoch, train_loss, val_loss,
    reference_loss, ...}`` (``reference_loss``: the loss of the zero residual, i.e. of the
    reference's own action). ``units``: ``(N, k)`` slopes of the channels' positive halves in the
    loss (:func:`equilibrium_units`; ``None``: the actions themselves). An
    :class:`agents.policies.EnsembleMlpPolicy`'s members are fitted side by side, each on its own
    minibatches (the shuffles of independent fits), the loss the sum of theirs (each member's
    action in place of ``mean``); the rows' losses are the members' mean.
    """
    import torch
    from stable_baselines3.common.policies import ActorCriticPolicy
    from tqdm.auto import tqdm

    policy = model.policy
    if not isinstance(policy, ActorCriticPolicy):
        raise ValueError(f"behaviour cloning needs an actor-critic policy (PPO, A2C), got {type(policy).__name__}")
    obs = np.asarray(demos.observations, dtype=np.float32)
    if normalize is not None:
        set_observation_statistics(normalize, obs)
        obs = np.asarray(normalize.normalize_obs(obs), dtype=np.float32)
    n_val = int(round(cfg.validation_fraction * len(demos.seeds)))
    val = demos.episode < n_val
    train_idx, val_idx = np.where(~val)[0], np.where(val)[0]
    if len(train_idx) == 0:
        raise ValueError("no demonstration left to fit: lower imitation.validation_fraction or add episodes")
    device = policy.device
    x = torch.as_tensor(obs, device=device)
    ref = torch.as_tensor(np.asarray(demos.reference, dtype=np.float32), device=device)
    target = torch.as_tensor(np.asarray(demos.optimal, dtype=np.float32), device=device)
    slopes = None if units is None else torch.as_tensor(np.asarray(units, dtype=np.float32), device=device)
    target_u = _in_units(target, slopes)
    params = list(policy.mlp_extractor.policy_net.parameters()) + list(policy.action_net.parameters())
    params += [p for p in policy.pi_features_extractor.parameters()]
    opt = torch.optim.Adam(params, lr=cfg.learning_rate, weight_decay=cfg.weight_decay)
    rng = np.random.default_rng(seed)

    def loss_of(idx):
        """The fit loss of each member, summed over the members (a sum, not a mean: each member's
        gradient is the one it would have alone, against the optimizer's weight decay), and the
        members' actions ``(batch, members, action)``. ``idx``: rows, for every member; or
        ``(members, batch)`` rows, each member on its own (independent minibatches)."""
        if idx.ndim == 2:
            means = policy.each_member_actions(x[idx])

            def rows_of(t):
                return t[idx].transpose(0, 1)
        else:
            means = _member_means(policy, x[idx])

            def rows_of(t):
                return t[idx][:, None, :]
        s = None if slopes is None else rows_of(slopes)
        errors = (_in_units(composed_action(rows_of(ref), means, scale), s) - rows_of(target_u)) ** 2
        return errors.mean(dim=(0, 2)).sum(), means

    def penalty_of(means):  # the action penalty, likewise summed over the members
        return (means ** 2).mean(dim=(0, 2)).sum()

    rows = []
    with torch.no_grad():
        members = int(_member_means(policy, x[:1]).shape[1])
        ref_loss = {name: float(((_in_units(torch.clamp(ref[i], -1, 1), None if slopes is None else slopes[i])
                                  - target_u[i]) ** 2).mean()) if len(i) else float("nan")
                    for name, i in (("train", train_idx), ("val", val_idx))}
    t0 = time.time()
    policy.set_training_mode(True)
    bar = tqdm(range(cfg.epochs), desc="behaviour cloning", unit="epoch", disable=not progress)
    for epoch in bar:
        # an ensemble's members each draw their own minibatches: the fits of independent fit seeds
        perm = rng.permutation(train_idx) if members == 1 else np.stack([rng.permutation(train_idx)
                                                                          for _ in range(members)])
        fit_sum, batches = 0.0, 0
        for b in range(0, perm.shape[-1], cfg.batch_size):
            idx = perm[..., b:b + cfg.batch_size]
            fit, means = loss_of(idx)
            loss = fit + cfg.action_penalty * penalty_of(means)
            opt.zero_grad()
            loss.backward()
            opt.step()
            fit_sum, batches = fit_sum + float(fit.detach()), batches + 1
        last = epoch == cfg.epochs - 1
        if last or (cfg.eval_every and (epoch + 1) % cfg.eval_every == 0) or epoch == 0:
            policy.set_training_mode(False)
            with torch.no_grad():
                row = {"epoch": epoch + 1, "train_loss": float(loss_of(train_idx)[0]) / members,
                       "val_loss": float(loss_of(val_idx)[0]) / members if len(val_idx) else float("nan"),
                       "reference_train_loss": ref_loss["train"], "reference_val_loss": ref_loss["val"],
                       "wall_s": time.time() - t0}
            if evaluate is not None and (last or (cfg.eval_every and (epoch + 1) % cfg.eval_every == 0)):
                row.update(evaluate(epoch + 1))
            rows.append(row)
            policy.set_training_mode(True)
        # the epoch's mean minibatch loss every epoch; the validation loss where it was last measured
        bar.set_postfix(train=f"{fit_sum / max(batches, 1) / members:.2e}",
                        val=f"{rows[-1]['val_loss']:.2e} (epoch {rows[-1]['epoch']})")
    policy.set_training_mode(False)
    return rows
