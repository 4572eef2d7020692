"""Deprecated names, one list: each keeps working for one minor version, with a ``DeprecationWarning``.

The policy (CHANGELOG.md): a public name that is renamed or removed keeps a shim here for one
minor version, then goes. Modules are redirected by an import hook, so that
``from tether_env.params import TetherParams`` still finds the class where it lives now.
"""
from __future__ import annotations

import importlib
import importlib.abc
import importlib.util
import sys
import warnings

# old module -> the module it became (moved in 0.2; removed in 0.3)
MOVED_MODULES = {
    "tether_env.params": "tether_env.sim.params",
    "tether_env.simulation": "tether_env.sim.simulation",
    "tether_env.flexible": "tether_env.sim.flexible",
    "tether_env.rigid": "tether_env.sim.rigid",
    "tether_env.magnetic": "tether_env.sim.magnetic",
    "tether_env.analysis": "tether_env.sim.analysis",
    "tether_env.config": "tether_env.env.config",
    "tether_env.spaces": "tether_env.env.spaces",
    "tether_env.rewards": "tether_env.env.rewards",
    "tether_env.vector": "tether_env.env.vector",
    "tether_env.render": "tether_env.env.render",
}
# old attribute of a package -> (its new module, its name there)
MOVED_NAMES = {
    ("tether_env.tasks", "make_env"): ("tether_env.env", "make_env"),
}


def warn_moved(old: str, new: str) -> None:
    warnings.warn(f"{old} is deprecated and will be removed in 0.3: use {new}", DeprecationWarning, stacklevel=3)


class _Redirect(importlib.abc.MetaPathFinder, importlib.abc.Loader):
    """Finds an old module name and hands over the module it became."""

    def find_spec(self, fullname, path=None, target=None):
        if fullname in MOVED_MODULES:
            return importlib.util.spec_from_loader(fullname, self)
        return None

    def create_module(self, spec):
        warn_moved(spec.name, MOVED_MODULES[spec.name])
        return importlib.import_module(MOVED_MODULES[spec.name])

    def exec_module(self, module):
        pass


def install() -> None:
    """Put the redirect on ``sys.meta_path`` (once)."""
    if not any(isinstance(f, _Redirect) for f in sys.meta_path):
        sys.meta_path.append(_Redirect())


def moved_attribute(package: str, name: str):
    """The object an old ``package.name`` became (for a package's ``__getattr__``), with the warning."""
    target = MOVED_NAMES.get((package, name))
    if target is None:
        raise AttributeError(f"module {package!r} has no attribute {name!r}")
    warn_moved(f"{package}.{name}", f"{target[0]}.{target[1]}")
    return getattr(importlib.import_module(target[0]), target[1])
