"""Behaviour cloning from the optimal-control bound: a residual agent that starts where the bound is.

On stationkeeping the reference is within 2.4 % of the bound (``baselines.optimal.task_bound``),
and agents trained on the reward never found the way down: the bound's controls differ from the
reference's by a few tenths of an ampere placed over a whole episode (more current while the
libration is large, less in the last periods, the in-plane swing kept lower), a difference that a
policy gradient sees only through the noise of an episode's return. The bound itself says what to
do on every episode it solves, so the agent learns it by supervision:

1. solve the bound on demonstration episodes (``tether_env.tasks.seeds.DEMONSTRATION``, never the benchmark's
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

The package: :mod:`~agents.imitation.config` (:class:`ImitationConfig`),
:mod:`~agents.imitation.demonstrations` (:class:`Demonstrations`, their seeds, saving and loading,
the bound's recording), :mod:`~agents.imitation.teachers` (the feedback teachers, DAgger rounds,
the receding-horizon plans) and :mod:`~agents.imitation.fit` (:func:`clone_policy`, the loss's
units, the frozen observation statistics); every public name is importable from here.
"""
from __future__ import annotations

import warnings

from tether_env.tasks import seeds

from .config import DEMONSTRATIONS_FILE, ImitationConfig
from .demonstrations import (Demonstrations, demo_seeds, demonstrations_path, fresh_seeds, load_demonstrations,
                             record_demonstrations, reencoded_tension, solve_demonstrations, task_overrides)
from .fit import (agent_channels, clone_policy, composed_action, equilibrium_units, freeze_observation_statistics,
                  frozen_running_mean_std, length_column, loss_units, set_observation_statistics)
from .teachers import (PLAN_ENTRIES, ClonedActor, plan_rows, record_dagger_demonstrations,
                       record_plan_demonstrations, record_teacher_demonstrations)

__all__ = [
    "DEMONSTRATIONS_FILE", "PLAN_ENTRIES", "ClonedActor", "Demonstrations",
    "ImitationConfig", "agent_channels", "clone_policy", "composed_action", "demo_seeds", "demonstrations_path",
    "equilibrium_units", "freeze_observation_statistics", "fresh_seeds", "frozen_running_mean_std", "length_column",
    "load_demonstrations", "loss_units", "plan_rows", "record_dagger_demonstrations", "record_demonstrations",
    "record_plan_demonstrations", "record_teacher_demonstrations", "reencoded_tension", "set_observation_statistics",
    "solve_demonstrations", "task_overrides",
]

# the seed constants that lived here, now tether_env.tasks.seeds' (one home for the seeds)
_MOVED = {"DEMO_SEED0": ("seeds.DEMONSTRATION.first", seeds.DEMONSTRATION.first),
          "DEMO_SEED_STRIDE": ("seeds.DEMONSTRATIONS_PER_TRAINING_SEED", seeds.DEMONSTRATIONS_PER_TRAINING_SEED)}


def __getattr__(name):
    if name in _MOVED:
        new, value = _MOVED[name]
        warnings.warn(f"agents.imitation.{name} is deprecated: use tether_env.tasks.{new}", DeprecationWarning,
                      stacklevel=2)
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
