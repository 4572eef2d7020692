"""The training command, ``python train.py [options]`` (``--help`` lists them); the code is
:mod:`agents.training` (:class:`agents.training.TrainConfig`, :func:`agents.training.train`)."""
from __future__ import annotations

import warnings

import agents.training
from agents.training.run import main

# names that code imported from this script before the training moved to agents.training
_MOVED = ("TrainConfig", "train", "resolve", "imitate", "DEMONSTRATIONS_FILE", "DEFAULT_RESIDUAL_SCALE",
          "EVALUATION_KEYS", "evaluation_row", "make_callbacks", "read_monitor", "plot_training_curve", "hardware",
          "versions")


def __getattr__(name):
    if name in _MOVED:
        warnings.warn(f"train.{name} moved to agents.training.{name}; import it from there", DeprecationWarning,
                      stacklevel=2)
        return getattr(agents.training, name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


if __name__ == "__main__":
    main()
