"""Plots of a transient run, in the style of Vaz & Patel (1995) Figs 5-11: top tension and
element angles against time, and snapshots of the cable shape. Drawing only: every number
comes from the :class:`~cablebody.transient.TransientResult`. The axes policy (``ax=None``:
a pyplot figure; a Figure or Axes: drawn there) is that of :mod:`cablebody.plotting._axes`.

The snapshots are drawn as the statics draws the cable: x from the towing point, which the
cable trails behind towards -x, and z up, with the free surface.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ._axes import hold_constant, multi_axes, plain_ticks, single_axes

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..transient.result import TransientResult

__all__ = [
    "default_snapshot_times",
    "plot_angles",
    "plot_snapshots",
    "plot_top_tension",
    "plot_transient",
]


def _titled(ax, title: str | None, text: str) -> None:
    ax.set_title(f"{title}: {text}" if title else text, fontsize=10)


def plot_top_tension(
    result: TransientResult, ax: Axes | None = None, speed: bool = True, title: str | None = None
) -> Axes:
    """Top tension (N) against time (s), with the ship speed on a second axis.

    Parameters
    ----------
    result : TransientResult
    ax : matplotlib Axes or Figure, optional
        Where to draw; a new pyplot figure if not given.
    speed : bool
        Draw the tow speed (m/s, dashed) on a twin axis.
    title : str, optional
        The case name, put before the description in the title.

    Returns
    -------
    matplotlib Axes
        The tension's Axes (the speed's twin is ``ax.figure.axes[-1]``); one legend for
        both curves. A constant tension or speed is drawn mid-axis without tick offset.
    """
    ax = single_axes(ax, figsize=(8, 5))
    handles = ax.plot(result.time, result.top_tension, color="tab:blue", label="top tension")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("top tension (N)", color="tab:blue")
    ax.grid(True, alpha=0.3)
    hold_constant(ax, result.top_tension)
    if speed:
        twin = ax.twinx()
        handles += twin.plot(result.time, result.ship_speed, "--", color="tab:gray",
                             label="tow speed")  # fmt: skip
        twin.set_ylabel("tow speed (m/s)", color="tab:gray")
        hold_constant(twin, result.ship_speed)
    ax.legend(handles, [h.get_label() for h in handles], loc="center right", fontsize="small")
    _titled(ax, title, "top tension")
    return ax


def plot_angles(
    result: TransientResult,
    ax: Axes | None = None,
    elements=None,
    degrees: bool = True,
    title: str | None = None,
) -> Axes:
    """Element angles against time, one line per element (Vaz & Patel Fig. 7a).

    Parameters
    ----------
    result : TransientResult
    ax : matplotlib Axes, optional
    elements : sequence of int, optional
        Which elements (0 is at the free end); up to about six, evenly spread, by default.
    degrees : bool
        Angles in degrees (else rad).
    title : str, optional
        The case name, put before the description in the title.

    Returns
    -------
    matplotlib Axes
    """
    ax = single_axes(ax, figsize=(8, 5))
    n = result.elements
    if elements is None:
        elements = np.unique(np.linspace(0, n - 1, min(n, 6)).round().astype(int))
    scale = 180 / np.pi if degrees else 1.0
    for element in elements:
        s = result.element_arc_length[element]
        ax.plot(result.time, scale * result.angle[:, element], label=f"s = {s:.0f} m")
    ax.set_xlabel("time (s)")
    ax.set_ylabel(f"element angle from horizontal ({'deg' if degrees else 'rad'})")
    ax.legend(loc="best", fontsize="small", title="element mid-point")
    ax.grid(True, alpha=0.3)
    hold_constant(ax, scale * result.angle[:, elements])
    _titled(ax, title, "element angles")
    return ax


def default_snapshot_times(result: TransientResult, count: int = 7) -> np.ndarray:
    """About ``count`` output times spread over the run, from the start to the end (s)."""
    picks = np.unique(np.linspace(0, result.time.size - 1, count).round().astype(int))
    return result.time[picks]


def plot_snapshots(
    result: TransientResult,
    ax: Axes | None = None,
    times=None,
    frame: str = "ship",
    title: str | None = None,
) -> Axes:
    """Cable shapes at chosen times (Vaz & Patel Figs 5, 6, 8-11), oriented as the statics
    draws them: the cable trails behind the towing point towards -x, z up.

    Parameters
    ----------
    result : TransientResult
    ax : matplotlib Axes, optional
    times : sequence of float, optional
        Times (s); the nearest output times are drawn. About seven spread over the run by
        default.
    frame : "ship" or "earth"
        x measured from the towing point (ship frame: the layback is minus x at the free
        end) or positions over ground.
    title : str, optional
        The case name, put before the description in the title.

    Returns
    -------
    matplotlib Axes
        With the free surface drawn for a case in a liquid.
    """
    import matplotlib as mpl

    from .statics import draw_free_surface

    if frame not in ("ship", "earth"):
        raise ValueError(f"frame must be 'ship' or 'earth', got {frame!r}")
    ax = single_axes(ax, figsize=(7, 6))
    times = default_snapshot_times(result) if times is None else np.atleast_1d(times)
    colours = mpl.colormaps["viridis"](np.linspace(0, 0.9, len(times)))
    for time, colour in zip(times, colours, strict=True):
        index = int(np.argmin(np.abs(result.time - time)))
        if frame == "ship":
            x = result.x[index] - result.x[index, -1]  # behind the towing point: x < 0
        else:
            x = result.x_earth[index]
        ax.plot(
            x,
            result.z[index],
            "-o",
            markersize=2.5,
            color=colour,
            label=f"t = {result.time[index]:.0f} s",
        )
    draw_free_surface(ax, result.case)
    ax.set_xlabel("x from the towing point (m)" if frame == "ship" else "x over ground (m)")
    ax.set_ylabel("z (m, up)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best", fontsize="small")
    ax.grid(True, alpha=0.3)
    plain_ticks(ax, "both")
    _titled(ax, title, "cable shape")
    return ax


def plot_transient(result: TransientResult, ax=None, *, title: str | None = None, times=None):
    """One figure of a run: top tension, element angles and shape snapshots.

    Parameters
    ----------
    result : TransientResult
    ax : Figure, optional
        The figure to draw on (the command line passes one made without pyplot); a new
        pyplot figure if not given.
    title : str, optional
        Figure title (the case name).
    times : sequence of float, optional
        Snapshot times (s) for the shape panel.

    Returns
    -------
    ndarray of three matplotlib Axes
        Top tension, element angles, snapshots (the tow speed's twin axis is a fourth Axes
        of the figure).
    """

    def layout(figure):
        grid = figure.add_gridspec(2, 2)
        return [figure.add_subplot(grid[0, 0]), figure.add_subplot(grid[1, 0]),
                figure.add_subplot(grid[:, 1])]  # fmt: skip

    axes = multi_axes(ax, 3, layout, figsize=(13, 8))
    plot_top_tension(result, ax=axes[0])
    plot_angles(result, ax=axes[1])
    plot_snapshots(result, ax=axes[2], times=times)
    if title:
        axes[0].figure.suptitle(title)
    return axes
