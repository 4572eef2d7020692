"""Reference controllers: the paper's mission-function and wave-absorbing laws, and the others by name.

``from baselines import ReferencePolicy, ReferenceController``; the laws are in
:mod:`baselines.mission_function` and :mod:`baselines.wave_absorbing`; every controller by name in
:mod:`baselines.controllers` (``make_controller(name, env.unwrapped.config)``); the optimal-control
bounds in :mod:`baselines.optimal`; the paper's reproduction in ``python -m baselines.paper``.
"""


def __getattr__(name):
    if name in ("ReferencePolicy", "ReferenceController"):
        from . import policy  # on first use: ``import baselines`` stays light (no simulator, no gym)

        return getattr(policy, name)
    raise AttributeError(f"module 'baselines' has no attribute {name!r}")


__all__ = ["ReferencePolicy", "ReferenceController"]
