"""Plots of a statics result: the cable shape coloured by tension, and tension and angle
along the cable. Drawing only: every number comes from the :class:`StaticsResult`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..statics.result import StaticsResult

__all__ = ["end_names", "plot_shape", "plot_tension", "statics_figure"]


def end_names(result: StaticsResult) -> tuple[str, str]:
    """What the top and bottom ends are in this case, e.g. ``("towing point", "free end")``."""
    configuration = result.configuration.value
    if configuration == "towed":
        return "towing point", "free end" if result.case.body is None else "towed body"
    if configuration == "tethered":
        return "body", "anchor"
    return "fairlead", "anchor"


def _new_axes(rows: int = 1, **kwargs):
    import matplotlib.pyplot as plt

    _, axes = plt.subplots(rows, 1, **kwargs)
    return axes


def plot_shape(
    result: StaticsResult,
    ax: Axes | None = None,
    *,
    cmap: str = "viridis",
    colorbar: bool = True,
    mark_ends: bool = True,
) -> Axes:
    """Draw the equilibrium shape in the x-z plane, coloured by effective tension.

    Parameters
    ----------
    result : StaticsResult
    ax : matplotlib Axes, optional
        Where to draw; a new figure (through pyplot) if not given.
    cmap : str
        Matplotlib colour map for the tension.
    colorbar : bool
        Add a colour bar labelled with the tension in N.
    mark_ends : bool
        Mark and label the bottom and top ends.

    Returns
    -------
    matplotlib Axes
        Equal aspect, axes in m. A flat seabed (cases with ``[seabed]``) is drawn at the
        anchor's depth.
    """
    from matplotlib.collections import LineCollection
    from matplotlib.colors import Normalize

    if ax is None:
        ax = _new_axes()
    x, z = np.asarray(result.x, float), np.asarray(result.z, float)
    tension = np.asarray(result.tension, float)
    points = np.column_stack([x, z])
    # One segment between consecutive samples, coloured by its mean tension.
    segments = np.stack([points[:-1], points[1:]], axis=1)
    low, high = float(tension.min()), float(tension.max())
    if high <= low:
        high = low + max(abs(low), 1.0) * 1e-6
    lines = LineCollection(segments, cmap=cmap, norm=Normalize(low, high), linewidths=2.5, zorder=2)
    lines.set_array(0.5 * (tension[:-1] + tension[1:]))
    ax.add_collection(lines)

    if result.case.seabed is not None:
        seabed_z = result.case.ends.anchor[1]
        span = max(float(np.ptp(x)), float(np.ptp(z)), 1.0)
        ax.axhline(seabed_z, color="saddlebrown", linewidth=1.5, zorder=1, label="seabed")
        ax.axhspan(seabed_z - 0.05 * span, seabed_z, color="tan", alpha=0.4, zorder=0)

    if mark_ends:
        top_name, bottom_name = end_names(result)
        ax.plot(x[0], z[0], "s", color="black", markersize=7, zorder=3, label=bottom_name)
        ax.plot(x[-1], z[-1], "o", color="crimson", markersize=7, zorder=3, label=top_name)
        ax.legend(loc="best", fontsize="small")

    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m, up)")
    ax.set_title(f"{result.configuration.value} cable, top tension {result.top_tension:,.1f} N")
    if colorbar:
        ax.figure.colorbar(lines, ax=ax, label="effective tension (N)")
    return ax


def plot_tension(result: StaticsResult, axes=None):
    """Draw tension (effective and wall) and tangent angle against arc length.

    Parameters
    ----------
    result : StaticsResult
    axes : pair of matplotlib Axes, optional
        ``(tension_axes, angle_axes)``; a new figure with two stacked panels if not given.

    Returns
    -------
    ndarray of two matplotlib Axes
        Tension in N and angle in degrees, both against the arc length from the bottom end
        in m.
    """
    if axes is None:
        axes = _new_axes(2, sharex=True)
    tension_ax, angle_ax = axes
    s = np.asarray(result.arc_length, float)
    tension_ax.plot(s, result.tension, label="effective tension")
    tension_ax.plot(s, result.wall_tension, "--", label="wall tension")
    tension_ax.set_ylabel("tension (N)")
    tension_ax.legend(loc="best", fontsize="small")
    tension_ax.grid(True, alpha=0.3)
    angle_ax.plot(s, np.degrees(result.angle), color="tab:green")
    angle_ax.set_ylabel("angle from horizontal (deg)")
    angle_ax.set_xlabel("arc length from the bottom end (m)")
    angle_ax.grid(True, alpha=0.3)
    return np.asarray(axes)


def statics_figure(result: StaticsResult, title: str | None = None):
    """One figure of a statics result: the shape (left) and tension and angle (right).

    Made without pyplot (no GUI backend, no global figure state), for files written by the
    command line and the demo: ``statics_figure(result).savefig("case.png")``.

    Parameters
    ----------
    result : StaticsResult
    title : str, optional
        Figure title (e.g. the case name).

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.figure import Figure

    figure = Figure(figsize=(12, 5), layout="constrained")
    grid = figure.add_gridspec(2, 2, width_ratios=(1.3, 1))
    plot_shape(result, ax=figure.add_subplot(grid[:, 0]))
    tension_ax = figure.add_subplot(grid[0, 1])
    angle_ax = figure.add_subplot(grid[1, 1], sharex=tension_ax)
    plot_tension(result, axes=(tension_ax, angle_ax))
    if title:
        figure.suptitle(title)
    return figure
