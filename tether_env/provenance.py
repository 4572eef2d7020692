"""Where a result came from: the machine and the command, for figures and result files.

Every figure the project draws names the command that drew it and the machine it ran on
(:func:`stamp_figure`); result files carry :func:`machine` as a dict.
"""
from __future__ import annotations

import os
import platform
import shlex
import sys


def cpu_model() -> str:
    """The processor's model name (``/proc/cpuinfo``), else :func:`platform.processor`."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def cores_available() -> int:
    """The cores this process may run on (its affinity mask), else :func:`os.cpu_count`."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def machine() -> dict:
    """A JSON-friendly description of this machine and the Python it runs."""
    return {"cpu": cpu_model(), "cpu_count": os.cpu_count(), "cpus_available": cores_available(),
            "platform": platform.platform(), "python": platform.python_version()}


def machine_line() -> str:
    """:func:`machine` in one short line, e.g. ``"AMD EPYC 7B13, 2 cores, Linux x86_64"``."""
    return f"{cpu_model()}, {cores_available()} cores, {platform.system()} {platform.machine()}"


def command_line(argv: list[str] | None = None) -> str:
    """The command that is running, as a user would type it (``python -m pkg.mod args`` for modules)."""
    argv = list(sys.argv if argv is None else argv)
    if not argv:
        return "python"
    spec = getattr(sys.modules.get("__main__"), "__spec__", None)
    if spec is not None and spec.name:  # run as python -m NAME
        head = f"python -m {spec.name.removesuffix('.__main__')}"
    else:
        head = "python " + (os.path.relpath(argv[0]) if os.path.isabs(argv[0]) else argv[0])
    return " ".join([head, *map(shlex.quote, argv[1:])])


def stamp_figure(fig, command: str | None = None) -> None:
    """Write the command and the machine along the bottom edge of a Matplotlib figure.

    ``command``: what drew it (default: :func:`command_line`). Call it instead of
    ``fig.tight_layout()`` before ``savefig``: it lays the axes out above the line.
    """
    text = f"{command or command_line()}  |  {machine_line()}"
    fig.text(0.01, 0.004, text, fontsize=6, color="0.35", ha="left", va="bottom")
    fig.tight_layout(rect=(0.0, 0.18 / fig.get_figheight(), 1.0, 1.0))
