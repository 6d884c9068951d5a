"""Plots of a statics result: the cable shape coloured by tension, and tension and angle
along the cable. Drawing only: every number comes from the :class:`StaticsResult`.

The axes policy (``ax=None``: a pyplot figure; a Figure or Axes: drawn there) is that of
:mod:`cablebody.plotting._axes`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ._axes import constant_limits, hold_constant, is_constant, multi_axes, single_axes

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..statics.result import StaticsResult

__all__ = ["end_names", "plot_shape", "plot_statics", "plot_tension"]

#: The label of the wall-tension curve: what it is, in the symbols of
#: docs/theory/statics.md section 3 (z_s the free surface, A the cable's cross-section).
WALL_TENSION_LABEL = "wall tension $T_e - \\rho g A (z_s - z)$"


def end_names(result: StaticsResult) -> tuple[str, str]:
    """What the top and bottom ends are in this case, e.g. ``("towing point", "free end")``."""
    configuration = result.configuration.value
    if configuration == "towed":
        return "towing point", "free end" if result.case.body is None else "towed body"
    if configuration == "tethered":
        return "body", "anchor"
    return "fairlead", "anchor"


def _title(title: str | None, text: str) -> str:
    return f"{title}: {text}" if title else text


def in_liquid(case) -> bool:
    """Whether the case's fluid is a liquid (it has a free surface to draw)."""
    from ..statics.checks import LIQUID_DENSITY

    return case.fluid.density > LIQUID_DENSITY


def draw_free_surface(ax, case) -> None:
    """The free surface (a liquid only), as a labelled blue line at ``fluid.free_surface``."""
    if in_liquid(case):
        ax.axhline(case.fluid.free_surface, color="tab:blue", lw=1.0, ls="-", alpha=0.7,
                   zorder=1, label="free surface")  # fmt: skip


def plot_shape(
    result: StaticsResult,
    ax: Axes | None = None,
    *,
    cmap: str = "viridis",
    colorbar: bool = True,
    mark_ends: bool = True,
    surface: bool = True,
    title: str | None = None,
) -> Axes:
    """Draw the equilibrium shape in the x-z plane, coloured by effective tension.

    Parameters
    ----------
    result : StaticsResult
    ax : matplotlib Axes or Figure, optional
        Where to draw; a new pyplot figure if not given.
    cmap : str
        Matplotlib colour map for the tension.
    colorbar : bool
        Add a colour bar labelled with the tension in N.
    mark_ends : bool
        Mark and label the bottom and top ends.
    surface : bool
        Draw the free surface (cases in a liquid) and the seabed (cases with ``[seabed]``,
        at the anchor's depth).
    title : str, optional
        The case name, put before the description in the title.

    Returns
    -------
    matplotlib Axes
        Equal aspect, axes in m. A tension that is constant along the cable (to 1e-6 of its
        value) gets a colour scale of -+5 % around it, so that round-off is not spread over
        the colours; the colour bar's labels have no offset.
    """
    from matplotlib.collections import LineCollection
    from matplotlib.colors import Normalize
    from matplotlib.ticker import ScalarFormatter

    ax = single_axes(ax, figsize=(7, 5))
    x, z = np.asarray(result.x, float), np.asarray(result.z, float)
    tension = np.asarray(result.tension, float)
    points = np.column_stack([x, z])
    # One segment between consecutive samples, coloured by its mean tension.
    segments = np.stack([points[:-1], points[1:]], axis=1)
    if is_constant(tension):
        low, high = constant_limits(tension)
    else:
        low, high = float(tension.min()), float(tension.max())
    lines = LineCollection(segments, cmap=cmap, norm=Normalize(low, high), linewidths=2.5, zorder=2)
    lines.set_array(0.5 * (tension[:-1] + tension[1:]))
    ax.add_collection(lines)

    if surface:
        draw_free_surface(ax, result.case)
    if surface and result.case.seabed is not None:
        seabed_z = result.case.ends.anchor[1]
        span = max(float(np.ptp(x)), float(np.ptp(z)), 1.0)
        ax.axhline(seabed_z, color="saddlebrown", linewidth=1.5, zorder=1, label="seabed")
        ax.axhspan(seabed_z - 0.05 * span, seabed_z, color="tan", alpha=0.4, zorder=0)

    if mark_ends:
        top_name, bottom_name = end_names(result)
        ax.plot(x[0], z[0], "s", color="black", markersize=7, zorder=3, label=bottom_name)
        ax.plot(x[-1], z[-1], "o", color="crimson", markersize=7, zorder=3, label=top_name)
    if ax.get_legend_handles_labels()[1]:
        ax.legend(loc="best", fontsize="small")

    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m, up)")
    ax.set_title(_title(title, f"{result.configuration.value} cable, top tension "
                               f"{result.top_tension:,.1f} N"), fontsize=10)  # fmt: skip
    if colorbar:
        bar = ax.figure.colorbar(lines, ax=ax, label="effective tension (N)")
        bar.formatter = ScalarFormatter(useOffset=False)
        bar.update_ticks()
    return ax


def plot_tension(result: StaticsResult, ax=None, *, title: str | None = None) -> np.ndarray:
    """Draw tension (effective and wall) and tangent angle against arc length.

    Parameters
    ----------
    result : StaticsResult
    ax : pair of matplotlib Axes, or Figure, optional
        ``(tension_axes, angle_axes)``; a new pyplot figure with two stacked panels if not
        given.
    title : str, optional
        The case name, the title of the upper panel.

    Returns
    -------
    ndarray of two matplotlib Axes
        Tension in N and angle in degrees, both against the arc length from the bottom end
        in m. The wall tension ``T_e - rho g A (z_s - z)`` is negative where the effective
        tension is below the hydrostatic term (near a free end, on the seabed): an
        annotation says so when it happens. A constant angle (or tension) is drawn
        mid-axis with -+5 % limits and no tick offset.
    """
    tension_ax, angle_ax = multi_axes(
        ax, 2, lambda figure: figure.subplots(2, 1, sharex=True), figsize=(7, 6)
    )
    s = np.asarray(result.arc_length, float)
    wall = np.asarray(result.wall_tension, float)
    tension_ax.plot(s, result.tension, label="effective tension $T_e$")
    tension_ax.plot(s, wall, "--", label=WALL_TENSION_LABEL)
    tension_ax.axhline(0.0, color="0.5", lw=0.6)
    if wall.min() < 0.0:
        tension_ax.annotate(
            "wall tension < 0 where $T_e < \\rho g A (z_s - z)$:\n"
            "the water pressure on the section; not a slack cable",
            xy=(s[int(np.argmin(wall))], wall.min()),
            xytext=(0.98, 0.05),
            textcoords="axes fraction",
            ha="right",
            va="bottom",
            fontsize=7,
            arrowprops={"arrowstyle": "->", "color": "0.4", "lw": 0.8},
        )
    tension_ax.set_ylabel("tension (N)")
    tension_ax.legend(loc="best", fontsize="small")
    tension_ax.grid(True, alpha=0.3)
    hold_constant(tension_ax, np.concatenate([result.tension, wall]))
    angle = np.degrees(np.asarray(result.angle, float))
    angle_ax.plot(s, angle, color="tab:green", label="tangent angle")
    angle_ax.set_ylabel("angle from horizontal (deg)")
    angle_ax.set_xlabel("arc length from the bottom end (m)")
    angle_ax.grid(True, alpha=0.3)
    hold_constant(angle_ax, angle)
    if title:
        tension_ax.set_title(title, fontsize=10)
    return np.asarray([tension_ax, angle_ax], dtype=object)


def plot_statics(result: StaticsResult, ax=None, *, title: str | None = None) -> np.ndarray:
    """One figure of a statics result: the shape (left) and tension and angle (right).

    Parameters
    ----------
    result : StaticsResult
    ax : Figure, optional
        The figure to draw on (the command line passes one made without pyplot); a new
        pyplot figure if not given.
    title : str, optional
        Figure title (the case name).

    Returns
    -------
    ndarray of three matplotlib Axes
        Shape, tension, angle (the shape's colour bar is a fourth Axes of the figure).
    """

    def layout(figure):
        grid = figure.add_gridspec(2, 2, width_ratios=(1.3, 1))
        shape_ax = figure.add_subplot(grid[:, 0])
        tension_ax = figure.add_subplot(grid[0, 1])
        return [shape_ax, tension_ax, figure.add_subplot(grid[1, 1], sharex=tension_ax)]

    axes = multi_axes(ax, 3, layout, figsize=(12, 5))
    plot_shape(result, ax=axes[0])
    plot_tension(result, ax=axes[1:])
    if title:
        axes[0].figure.suptitle(title)
    return axes
