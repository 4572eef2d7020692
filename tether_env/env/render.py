"""Rendering of the tether for :class:`tether_env.env.TetherLibrationEnv` (matplotlib, headless-safe).

A frame has two panels: the in-plane view (local vertical ``x`` up, along-track ``y`` across)
and the out-of-plane view (``x`` up, orbit normal ``z`` across). The tether is drawn from its
node positions; each node's transverse distance from the chord (the straight line from the
attachment point to the subsatellite) is multiplied by ``exaggeration`` so that deflections of
tens of metres on a 20 km tether are visible. The chord itself (the libration angles) is drawn to
scale. A text line gives the time (s and rad of orbit), theta, phi, the length and the current.

``rgb_array`` frames are drawn on a private Agg canvas (no display needed). ``human`` mode uses a
pyplot window when the active matplotlib backend is interactive and silently draws off-screen
otherwise (e.g. on a headless machine), so it never fails for lack of a display.
"""
from __future__ import annotations

import math

import matplotlib
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

FRAME_SIZE = (640, 400)  # width, height [px] of an rgb_array frame
DPI = 80


def transverse_exaggerated(nodes: np.ndarray, exaggeration: float):
    """Node positions with the deflection from the chord scaled by ``exaggeration``.

    Args:
        nodes: ``(n+1, 3)`` node positions [m], row 0 the attachment point, last row the subsatellite.
        exaggeration: factor applied to each node's component perpendicular to the chord.

    Returns:
        ``(n+1, 3)`` array [m].
    """
    nodes = np.asarray(nodes, dtype=float)
    origin = nodes[0]
    chord = nodes[-1] - origin
    length = float(np.linalg.norm(chord))
    if length == 0.0:
        return nodes.copy()
    e = chord / length
    rel = nodes - origin
    along = rel @ e
    perp = rel - along[:, None] * e[None, :]
    return origin + along[:, None] * e[None, :] + exaggeration * perp


def _backend_is_interactive(backend: str) -> bool:
    """Whether the matplotlib ``backend`` can open a window (works across matplotlib versions)."""
    try:  # matplotlib >= 3.9
        from matplotlib.backends import BackendFilter, backend_registry  # the version decides which exists

        names = backend_registry.list_builtin(BackendFilter.INTERACTIVE)
    except ImportError:
        from matplotlib import rcsetup  # matplotlib < 3.9

        names = rcsetup.interactive_bk
    return backend.lower() in {b.lower() for b in names}


class TetherRenderer:
    """Draws frames; holds the matplotlib objects (not pickled by the environment)."""

    def __init__(self, mode: str, exaggeration: float, full_length: float):
        self.mode = mode
        self.exaggeration = float(exaggeration)
        self.full_length = float(full_length)
        self._fig = None
        self._axes = None
        self._canvas = None
        self._interactive = False

    def _setup(self):
        if self.mode == "human":
            import matplotlib.pyplot as plt  # a window only: importing pyplot picks a GUI backend

            self._interactive = _backend_is_interactive(matplotlib.get_backend())
            if self._interactive:
                plt.ion()
                self._fig = plt.figure(figsize=(FRAME_SIZE[0] / DPI, FRAME_SIZE[1] / DPI), dpi=DPI)
            else:  # headless: draw off-screen
                self._fig = Figure(figsize=(FRAME_SIZE[0] / DPI, FRAME_SIZE[1] / DPI), dpi=DPI)
                self._canvas = FigureCanvasAgg(self._fig)
        else:
            self._fig = Figure(figsize=(FRAME_SIZE[0] / DPI, FRAME_SIZE[1] / DPI), dpi=DPI)
            self._canvas = FigureCanvasAgg(self._fig)
        self._axes = self._fig.subplots(1, 2)

    def draw(self, nodes: np.ndarray, time_s: float, omega: float, theta: float, phi: float,
             length: float, current: float):
        """Draw one frame; returns an ``(H, W, 3)`` uint8 array (``rgb_array``) or ``None`` (``human``)."""
        if self._fig is None:
            self._setup()
        shown = transverse_exaggerated(nodes, self.exaggeration) / 1000.0  # km
        lim = max(1.05 * self.full_length / 1000.0, 1e-3)
        for ax, col, name in ((self._axes[0], 1, "y (along-track)"), (self._axes[1], 2, "z (orbit normal)")):
            ax.clear()
            ax.plot([shown[0, col], shown[-1, col]], [shown[0, 0], shown[-1, 0]], color="0.7", lw=1, ls="--")
            ax.plot(shown[:, col], shown[:, 0], color="tab:blue", lw=1.5)
            ax.plot(shown[-1, col], shown[-1, 0], "o", color="tab:red", ms=6)
            ax.plot(shown[0, col], shown[0, 0], "s", color="k", ms=5)
            ax.set_xlim(-0.6 * lim, 0.6 * lim)
            ax.set_ylim(-0.05 * lim, lim)
            ax.set_aspect("equal")
            ax.set_xlabel(f"{name} [km]")
            ax.set_ylabel("x (local vertical) [km]")
        self._axes[0].set_title("in-plane", fontsize=9)
        self._axes[1].set_title("out-of-plane", fontsize=9)
        self._fig.suptitle(
            f"t = {time_s:8.0f} s ({omega * time_s:6.2f} rad)   theta = {math.degrees(theta):6.2f} deg   "
            f"phi = {math.degrees(phi):6.2f} deg\nl = {length / 1000.0:6.2f} km   I = {current:5.2f} A   "
            f"deflection x{self.exaggeration:g}",
            fontsize=9,
        )
        if self.mode == "human" and self._interactive:
            import matplotlib.pyplot as plt  # a window only (see _setup)

            self._fig.canvas.draw_idle()
            plt.pause(1e-3)
            return None
        self._canvas.draw()
        rgba = np.asarray(self._canvas.buffer_rgba())
        frame = np.ascontiguousarray(rgba[:, :, :3], dtype=np.uint8)
        return None if self.mode == "human" else frame

    def close(self):
        if self._fig is not None and self.mode == "human" and self._interactive:
            import matplotlib.pyplot as plt  # a window only (see _setup)

            plt.close(self._fig)
        self._fig = None
        self._axes = None
        self._canvas = None
