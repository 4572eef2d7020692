"""Deprecated: now :mod:`baselines.paper.derive_mission_function`; this module forwards to it for one
minor version."""
import warnings

from .paper import derive_mission_function as _new

warnings.warn("baselines.derive_mission_function is deprecated and will be removed in 0.3: use "
              "baselines.paper.derive_mission_function", DeprecationWarning, stacklevel=2)


def __getattr__(name):
    return getattr(_new, name)


if __name__ == "__main__":
    raise SystemExit(_new.main())
