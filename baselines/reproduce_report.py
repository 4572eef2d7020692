"""Deprecated: now :mod:`baselines.paper.report`; this module forwards to it for one minor version."""
import warnings

from .paper import report as _new

warnings.warn("baselines.reproduce_report is deprecated and will be removed in 0.3: use baselines.paper.report",
              DeprecationWarning, stacklevel=2)


def __getattr__(name):
    return getattr(_new, name)
