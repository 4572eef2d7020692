"""Reference controllers: the paper's mission-function and wave-absorbing laws.

``from baselines import ReferencePolicy, ReferenceController``; the laws are in
:mod:`baselines.mission_function` and :mod:`baselines.wave_absorbing`, the reproduction in
``python -m baselines.reproduce``.
"""


def __getattr__(name):
    if name in ("ReferencePolicy", "ReferenceController"):
        from . import policy

        return getattr(policy, name)
    raise AttributeError(f"module 'baselines' has no attribute {name!r}")


__all__ = ["ReferencePolicy", "ReferenceController"]
