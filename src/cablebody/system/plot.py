"""Figures of a system: the plan view of its equilibrium, lines coloured by tension, and
its offset curves.

Drawing only: every number comes from the result. The axes policy is the package's
(:mod:`cablebody.plotting._axes`); matplotlib is imported inside the function.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from .result import SystemStaticsResult

__all__ = ["plot_offset_curve", "plot_plan"]


def plot_plan(result: SystemStaticsResult, ax=None, title: str | None = None):
    """Plan view (x, y) of the lines, coloured by the effective tension along them, with
    the points marked (anchors as squares, body points as dots, free points as circles).

    Parameters
    ----------
    result : SystemStaticsResult
    ax : matplotlib Axes or Figure, optional
        Where to draw; a new pyplot figure if not given.
    title : str, optional

    Returns
    -------
    matplotlib.axes.Axes
    """
    from matplotlib.collections import LineCollection

    from ..plotting._axes import single_axes

    axes = single_axes(ax)
    segments, tensions = [], []
    for line in result.lines.values():
        x, y, _, tension = line.shape(line.arc_length)[:4]
        points = np.column_stack([x, y])
        segments.extend(np.stack([points[:-1], points[1:]], axis=1))
        tensions.extend(0.5 * (tension[:-1] + tension[1:]))
    collection = LineCollection(segments, array=np.asarray(tensions) / 1e3, cmap="viridis")
    axes.add_collection(collection)
    axes.figure.colorbar(collection, ax=axes, label="effective tension (kN)")
    markers = {"fixed": "s", "body": ".", "free": "o"}
    for point in result.system.points:
        x, y, _ = result.point_positions[point.name]
        axes.plot(x, y, markers[point.kind], color="k", markersize=5, fillstyle="none")
    axes.autoscale()
    axes.set_aspect("equal", adjustable="datalim")
    axes.set_xlabel("x (m)")
    axes.set_ylabel("y (m)")
    if title:
        axes.set_title(title)
    return axes


def plot_offset_curve(curve, ax=None, title: str | None = None):
    """The restoring force and the lines' top tensions against the offset.

    Parameters
    ----------
    curve : xarray.Dataset
        :func:`cablebody.system.offset_curve`'s answer.
    ax : matplotlib Figure or two Axes, optional
        Where to draw; a new pyplot figure if not given.
    title : str, optional

    Returns
    -------
    ndarray of two Axes
        The restoring force (kN) and the top tensions (kN), over the offset (m).
    """
    from ..plotting._axes import multi_axes

    axes = multi_axes(ax, 2, lambda figure: figure.subplots(2, 1, sharex=True), (6.5, 6))
    offset = curve["offset"].values
    axes[0].plot(offset, curve["restoring_force"].values / 1e3, color="k")
    axes[0].set_ylabel("restoring force (kN)")
    for line in curve["line"].values:
        axes[1].plot(offset, curve["top_tension"].sel(line=line).values / 1e3, label=str(line))
    axes[1].set_ylabel("top tension (kN)")
    axes[1].set_xlabel(f"offset of {curve.attrs['body']} (m)")
    axes[1].legend()
    if title:
        axes[0].set_title(title)
    return axes
