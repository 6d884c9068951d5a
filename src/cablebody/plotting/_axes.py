"""Where every plotting function gets its axes, and the axis habits they share.

**The axes policy** (one for the whole package). Every plotting function, and every
result's ``plot(ax=None, ...)``, takes ``ax``:

* ``None``: a new figure is made **through pyplot** (``plt.figure``). That is what a user
  at a prompt expects: in Jupyter the figure displays by itself, in a script
  ``plt.show()`` shows it, as with python-control's, xarray's and pandas' ``plot``.
* a :class:`matplotlib.figure.Figure`: the function draws its panels on that figure.
  The command line and the demo do this with figures made without pyplot
  (:func:`cablebody.commands.figures.new_figure`), so batch runs and servers keep no
  global figure state and need no GUI backend.
* an Axes (or, for a multi-panel plot, a sequence of Axes of the right length): drawn
  there.

A function returns what it drew on: the Axes, or a NumPy array of Axes for a
multi-panel plot (its docstring says which). It never writes a file.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

__all__ = [
    "constant_limits",
    "hold_constant",
    "is_constant",
    "multi_axes",
    "new_figure",
    "plain_ticks",
    "single_axes",
]

#: A quantity that varies by less than this fraction of its size is drawn as a constant
#: (see :func:`hold_constant`): 1e-6 is far above round-off (1e-16) and far below what a
#: plot can show (about 1e-3 of the axis).
CONSTANT_TOLERANCE = 1e-6
#: Half the height of the axis around a constant, as a fraction of its value.
CONSTANT_MARGIN = 0.05


def new_figure(figsize=None):
    """A new figure through pyplot (``ax=None``; see the module docstring)."""
    import matplotlib.pyplot as plt

    return plt.figure(figsize=figsize, layout="constrained")


def _is_figure(ax) -> bool:
    from matplotlib.figure import Figure, SubFigure

    return isinstance(ax, (Figure, SubFigure))


def single_axes(ax, figsize=(6.5, 5)):
    """One Axes: ``ax`` itself, a new one on a given Figure, or on a new pyplot figure."""
    if ax is None:
        return new_figure(figsize).add_subplot()
    if _is_figure(ax):
        return ax.add_subplot()
    if not hasattr(ax, "plot"):
        raise TypeError(f"ax must be a matplotlib Axes or Figure, got {type(ax).__name__}")
    return ax


def multi_axes(ax, count: int, layout: Callable, figsize) -> np.ndarray:
    """The panels of a multi-panel plot as an array of ``count`` Axes.

    Parameters
    ----------
    ax : None, Figure or sequence of Axes
        See the module docstring.
    count : int
        How many panels.
    layout : callable
        ``layout(figure) -> sequence of Axes``: makes the panels on a figure.
    figsize : (float, float)
        Size of a new pyplot figure, inches.
    """
    if ax is None:
        ax = new_figure(figsize)
    if _is_figure(ax):
        return np.asarray(layout(ax), dtype=object)
    axes = np.asarray(ax, dtype=object).ravel()
    if axes.size != count or not all(hasattr(a, "plot") for a in axes):
        raise ValueError(f"ax must be a Figure or a sequence of {count} Axes, got {ax!r}")
    return axes


def plain_ticks(ax, axis: str = "y") -> None:
    """No offset in the tick labels (never ``1e-10+6.53e1``): the numbers as they are."""
    for name in ("x", "y") if axis == "both" else (axis,):
        formatter = getattr(ax, f"{name}axis").get_major_formatter()
        if hasattr(formatter, "set_useOffset"):  # linear axes; log axes have no offset
            formatter.set_useOffset(False)


def is_constant(values, tolerance: float = CONSTANT_TOLERANCE) -> bool:
    """Whether ``values`` vary by less than ``tolerance`` of their largest magnitude."""
    values = np.asarray(values, float)
    values = values[np.isfinite(values)]
    if values.size == 0:
        return False
    size = float(np.max(np.abs(values)))
    return float(np.ptp(values)) <= tolerance * size


def constant_limits(values, margin: float = CONSTANT_MARGIN) -> tuple[float, float]:
    """Limits ``centre -+ margin * |centre|`` (``-+ 1`` around zero) for a constant."""
    values = np.asarray(values, float)
    centre = float(np.mean(values[np.isfinite(values)]))
    half = margin * abs(centre) or 1.0
    return centre - half, centre + half


def hold_constant(ax, values, axis: str = "y") -> None:
    """Plain tick labels, and, when ``values`` are constant (:func:`is_constant`), limits
    of -+5 % around them, so that round-off is not stretched over the whole axis."""
    plain_ticks(ax, axis)
    if is_constant(values):
        getattr(ax, f"set_{axis}lim")(*constant_limits(values))
