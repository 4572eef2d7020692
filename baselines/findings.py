"""Deprecated: now :mod:`baselines.paper.findings`; this module forwards to it for one minor version."""
import warnings

from .paper import findings as _new

warnings.warn("baselines.findings is deprecated and will be removed in 0.3: use baselines.paper.findings",
              DeprecationWarning, stacklevel=2)


def __getattr__(name):
    return getattr(_new, name)
