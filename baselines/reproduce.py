"""Deprecated: the reproduction is :mod:`baselines.paper` (``python -m baselines.paper``); this
module forwards to :mod:`baselines.paper.reproduce` for one minor version."""
import warnings

from .paper import reproduce as _reproduce

if __name__ == "__main__":
    warnings.warn("python -m baselines.reproduce is deprecated and will be removed in 0.3: use "
                  "python -m baselines.paper", DeprecationWarning, stacklevel=1)
    raise SystemExit(_reproduce.main())
warnings.warn("baselines.reproduce is deprecated and will be removed in 0.3: use baselines.paper.reproduce",
              DeprecationWarning, stacklevel=2)


def __getattr__(name):
    return getattr(_reproduce, name)
