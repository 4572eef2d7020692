"""The options of the behaviour cloning: :class:`ImitationConfig`, the ``imitation`` mapping of a
hyperparameter entry (``agents/hyperparams``), checked when it is built."""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from baselines.policy import REFERENCE_OPTIONS
from baselines.receding_horizon import RecedingHorizonOptions
from baselines.swing_retrieval import SwingRetrievalGains, checked_options

from tether_env.tasks import seeds

from agents.residual import BASES

DEMONSTRATIONS_FILE = "demonstrations.npz"  # a run directory's saved demonstrations (Demonstrations.save)


@dataclass(frozen=True)
class ImitationConfig:
    """Options of the behaviour cloning (the ``imitation`` mapping of a hyperparameter entry)."""

    episodes: int = 120
    """demonstration episodes: the bound solved on seeds ``seeds.DEMONSTRATION.first + 1000 * seed + k``,
    ``k < episodes`` (:func:`agents.imitation.demo_seeds`)"""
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
        if self.total_episodes > seeds.DEMONSTRATIONS_PER_TRAINING_SEED:
            raise ValueError(f"imitation.episodes + dagger_rounds * dagger_episodes must be at most "
                             f"{seeds.DEMONSTRATIONS_PER_TRAINING_SEED} "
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
            cls = RecedingHorizonOptions if self.teacher == "receding_horizon" else SwingRetrievalGains
            try:
                checked_options(cls, self.teacher_options, "option")
            except ValueError as e:
                raise ValueError(f"imitation.teacher_options of the {self.teacher} teacher: {e}") from None
        if self.teacher == "reference":  # names checked here (the values by the policy, in the worker)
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
