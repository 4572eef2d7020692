"""The benchmark harness: any policy with SB3's ``predict`` scored on a task's seeded episodes.

* :mod:`.policies` -- the policy protocol, factories (``factory(config) -> policy``), the zero policy;
* :mod:`.harness` -- :class:`EpisodeJob`, :func:`run_episode`, :func:`run_jobs` (every core, or Ray);
* :mod:`.score` -- :func:`score_task`: a task's leaderboard (rows, ratios, the bound, notes);
* :mod:`.rows`, :mod:`.stats` -- rows from episodes; intervals across seeds and paired over episodes;
* :mod:`.report`, :mod:`.format` -- the Markdown table, the JSON and the figure.

The harness imports nothing from ``agents`` or ``baselines``: the benchmark command
(``python -m agents.evaluate``) assembles the reference, the hand-made laws, the bound and the
agents and hands them over as factories.
"""
from __future__ import annotations

from .harness import EpisodeJob, run_episode, run_jobs
from .policies import ZeroPolicy, as_policy, build_policy, resolve_factory, zero_policy
from .report import plot_task_histories, task_json, task_markdown
from .score import BoundSource, PolicyEntry, score_task

__all__ = ["BoundSource", "EpisodeJob", "PolicyEntry", "ZeroPolicy", "as_policy", "build_policy",
           "plot_task_histories", "resolve_factory", "run_episode", "run_jobs", "score_task", "task_json",
           "task_markdown", "zero_policy"]
