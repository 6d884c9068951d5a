"""Plots of a transient run, in the style of Vaz & Patel (1995) Figs 5-11: top tension and
element angles against time, and snapshots of the cable shape. Drawing only: every number
comes from the :class:`~cablebody.transient.TransientResult`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..transient.result import TransientResult

__all__ = [
    "default_snapshot_times",
    "plot_angles",
    "plot_snapshots",
    "plot_top_tension",
    "transient_figure",
]


def _new_axes(**kwargs):
    import matplotlib.pyplot as plt

    _, ax = plt.subplots(**kwargs)
    return ax


def plot_top_tension(result: TransientResult, ax: Axes | None = None, speed: bool = True) -> Axes:
    """Top tension (N) against time (s), with the ship speed on a second axis.

    Parameters
    ----------
    result : TransientResult
    ax : matplotlib Axes, optional
        Where to draw; a new figure (through pyplot) if not given.
    speed : bool
        Draw the tow speed (m/s, dashed) on a twin axis.

    Returns
    -------
    matplotlib Axes
    """
    if ax is None:
        ax = _new_axes()
    ax.plot(result.time, result.top_tension, color="tab:blue", label="top tension")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("top tension (N)", color="tab:blue")
    ax.grid(True, alpha=0.3)
    if speed:
        twin = ax.twinx()
        twin.plot(result.time, result.ship_speed, "--", color="tab:gray", label="tow speed")
        twin.set_ylabel("tow speed (m/s)", color="tab:gray")
    ax.set_title("top tension")
    return ax


def plot_angles(
    result: TransientResult, ax: Axes | None = None, elements=None, degrees: bool = True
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

    Returns
    -------
    matplotlib Axes
    """
    if ax is None:
        ax = _new_axes()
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
    ax.set_title("element angles")
    return ax


def default_snapshot_times(result: TransientResult, count: int = 7) -> np.ndarray:
    """About ``count`` output times spread over the run, from the start to the end (s)."""
    picks = np.unique(np.linspace(0, result.time.size - 1, count).round().astype(int))
    return result.time[picks]


def plot_snapshots(
    result: TransientResult, ax: Axes | None = None, times=None, frame: str = "ship"
) -> Axes:
    """Cable shapes at chosen times (Vaz & Patel Figs 5, 6, 8-11): depth against layback.

    Parameters
    ----------
    result : TransientResult
    ax : matplotlib Axes, optional
    times : sequence of float, optional
        Times (s); the nearest output times are drawn. About seven spread over the run by
        default.
    frame : "ship" or "earth"
        Layback measured from the towing point (ship frame) or positions over ground.

    Returns
    -------
    matplotlib Axes
    """
    import matplotlib as mpl

    if ax is None:
        ax = _new_axes()
    if frame not in ("ship", "earth"):
        raise ValueError(f"frame must be 'ship' or 'earth', got {frame!r}")
    times = default_snapshot_times(result) if times is None else np.atleast_1d(times)
    colours = mpl.colormaps["viridis"](np.linspace(0, 0.9, len(times)))
    for time, colour in zip(times, colours, strict=True):
        index = int(np.argmin(np.abs(result.time - time)))
        if frame == "ship":
            x = result.x[index, -1] - result.x[index]  # layback behind the towing point
        else:
            x = result.x_earth[index]
        ax.plot(x, result.z[index], "-o", markersize=2.5, color=colour,
                label=f"t = {result.time[index]:.0f} s")
    ax.set_xlabel("layback (m)" if frame == "ship" else "x over ground (m)")
    ax.set_ylabel("z (m, up)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="best", fontsize="small")
    ax.grid(True, alpha=0.3)
    ax.set_title("cable shape")
    return ax


def transient_figure(result: TransientResult, title: str | None = None, times=None):
    """One figure of a run: top tension, element angles and shape snapshots.

    Made without pyplot (no GUI backend), for files written by the command line and the
    demo: ``transient_figure(run).savefig("run.png")``.

    Parameters
    ----------
    result : TransientResult
    title : str, optional
    times : sequence of float, optional
        Snapshot times (s) for the shape panel.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.figure import Figure

    figure = Figure(figsize=(13, 8), layout="constrained")
    grid = figure.add_gridspec(2, 2)
    plot_top_tension(result, ax=figure.add_subplot(grid[0, 0]))
    plot_angles(result, ax=figure.add_subplot(grid[1, 0]))
    plot_snapshots(result, ax=figure.add_subplot(grid[:, 1]), times=times)
    if title:
        figure.suptitle(title)
    return figure
