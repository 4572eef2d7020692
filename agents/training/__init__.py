"""Training runs, what ``python train.py`` does (the command's options: ``python train.py --help``).

* :mod:`~agents.training.config` -- :class:`TrainConfig` (the command's options) and :func:`resolve`
  (the options over the hyperparameter entry, ``agents/hyperparams/``);
* :mod:`~agents.training.run` -- :func:`train` (one run, its outputs in the run directory) and
  :func:`main` (the command);
* :mod:`~agents.training.imitate` -- :func:`imitate`, the behaviour cloning before any
  reinforcement learning (``agents.imitation``);
* :mod:`~agents.training.callbacks` -- the evaluations against the reference during training,
  checkpoints, progress;
* :mod:`~agents.training.plots` -- the run's ``training_curve.png``.
"""
from __future__ import annotations

from agents.imitation import DEMONSTRATIONS_FILE  # the behaviour cloning's data in a run directory

from .callbacks import EVALUATION_KEYS, EvalVsReference, evaluation_row, make_callbacks
from .config import DEFAULT_RESIDUAL_SCALE, TrainConfig, hardware, resolve, versions
from .imitate import imitate, keep_fitted_observation_statistics
from .plots import plot_training_curve, read_monitor
from .run import main, train

__all__ = ["DEFAULT_RESIDUAL_SCALE", "DEMONSTRATIONS_FILE", "EVALUATION_KEYS", "EvalVsReference", "TrainConfig",
           "evaluation_row", "hardware", "imitate", "keep_fitted_observation_statistics", "main", "make_callbacks",
           "plot_training_curve", "read_monitor", "resolve", "train", "versions"]
