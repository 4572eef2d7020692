"""The tasks: scenarios, their success rule, their metrics and the seed ranges they are scored on.

* :mod:`.registry` -- :class:`Task` and the registry (``task(name)``, ``register_task``);
* :mod:`.success` -- :class:`SuccessCriterion`, the success rule defined once;
* :mod:`.metrics` -- :func:`episode_metrics`, the one definition of every episode metric;
* :mod:`.seeds` -- the seed ranges (held-out, evaluation, tuning, demonstration, training).
"""
from __future__ import annotations

from .metrics import METRIC_INFO, METRICS, episode_metrics
from .registry import (
    ALIASES, DEFAULT_TASK, TASKS, InitialSpread, MissionGains, Task, added_tasks, benchmark_tasks, ensure_registered,
    register_task, task, task_names, unregister_task,
)
from .success import SuccessCriterion

__all__ = ["ALIASES", "DEFAULT_TASK", "InitialSpread", "METRICS", "METRIC_INFO", "MissionGains", "SuccessCriterion",
           "TASKS", "Task", "added_tasks", "benchmark_tasks", "ensure_registered", "episode_metrics", "register_task",
           "task", "task_names", "unregister_task"]


def __getattr__(name):  # deprecated names (tether_env._deprecated)
    from .._deprecated import moved_attribute  # only on a deprecated name: the shim reaches up a layer

    return moved_attribute(__name__, name)
