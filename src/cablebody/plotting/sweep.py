"""Plots of a sweep Dataset (:func:`cablebody.sweep.sweep`): a line over one parameter, and
a stability map over two. Drawing only: every number comes from the Dataset.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = ["plot_sweep", "plot_sweep_line", "plot_sweep_stability_map"]


def _axes(ax, figsize):
    if ax is not None:
        return ax
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained").add_subplot()


def _label(variable) -> str:
    units = variable.attrs.get("units", "")
    name = variable.attrs.get("long_name", variable.name)
    return f"{name} ({units})" if units else str(name)


def plot_sweep_line(dataset, outputs=None, ax: Axes | None = None):
    """Outputs against the one swept parameter; failed points marked on the axis.

    Parameters
    ----------
    dataset : xarray.Dataset
        A sweep over one parameter (one dimension).
    outputs : sequence of str, optional
        Default every output with the units of the first.
    """
    ax = _axes(ax, figsize=(7, 4.5))
    (dim,) = dataset["error"].dims
    coordinate = dataset[dim] if dim != "point" else dataset[dataset.attrs["parameters"].split()[0]]
    x = coordinate.values
    names = [n for n in dataset.data_vars if n != "error"]
    if outputs is None:
        units = dataset[names[0]].attrs.get("units", "")
        outputs = [n for n in names if dataset[n].attrs.get("units", "") == units]
    for name in outputs:
        ax.plot(x, dataset[name].values, "o-", ms=3, label=name)
    failed = np.array([bool(e) for e in dataset["error"].values])
    if failed.any():
        ax.plot(x[failed], np.zeros(failed.sum()), "x", color="k", label="failed")
    ax.set_xlabel(_label(coordinate))
    ax.set_ylabel(_label(dataset[outputs[0]]) if len(outputs) == 1 else
                  dataset[outputs[0]].attrs.get("units", ""))
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return ax


def plot_sweep_stability_map(dataset, family: str = "lateral", ax: Axes | None = None):
    """Stable / unstable over two parameters, coloured by the least damping.

    The colour is the damping ratio of the least-damped root (``damping_ratio_<family>``;
    negative: unstable) or, without it, its real part; unstable points are hatched; the
    neutral curve is drawn where the sign changes. Needs a stability sweep over a grid of
    two parameters.
    """
    ax = _axes(ax, figsize=(6.5, 5))
    x_dim, y_dim = dataset["error"].dims
    for name in (f"damping_ratio_{family}", f"real_{family}"):
        if name in dataset:
            colour = dataset[name]
            break
    else:
        raise ValueError(
            f"plot_sweep_stability_map: the sweep has neither damping_ratio_{family} nor "
            f"real_{family}; add one to its outputs"
        )
    values = colour.values.T
    x, y = dataset[x_dim].values, dataset[y_dim].values
    limit = float(np.nanmax(np.abs(values))) if np.isfinite(values).any() else 1.0
    sign = -1 if colour.name.startswith("damping") else 1  # red is unstable either way
    mesh = ax.pcolormesh(x, y, sign * values, cmap="RdBu_r", vmin=-limit or -1,
                         vmax=limit or 1, shading="auto")
    colourbar = ax.figure.colorbar(mesh, ax=ax)
    colourbar.set_label(("minus " if sign < 0 else "") + _label(colour) + " (red: unstable)")
    stable_name = f"stable_{family}"
    if stable_name in dataset:
        unstable = dataset[stable_name].values.T == 0
        ax.contourf(x, y, unstable.astype(float), levels=[0.5, 1.5], colors="none",
                    hatches=["//"])
    if np.nanmin(values) < 0 < np.nanmax(values):
        ax.contour(x, y, values, levels=[0.0], colors="k", linewidths=1.2)
    failed = np.array([[bool(e) for e in row] for row in dataset["error"].values])
    if failed.any():
        i, j = np.nonzero(failed)
        ax.plot(x[i], y[j], "x", color="0.3", ms=4, label="failed")
        ax.legend(fontsize=8, loc="best")
    ax.set_xlabel(_label(dataset[x_dim]))
    ax.set_ylabel(_label(dataset[y_dim]))
    ax.set_title(f"{family} stability (hatched: unstable)")
    return ax


def plot_sweep(dataset, ax: Axes | None = None, **kwargs):
    """The natural plot of a sweep: a stability map for a two-parameter stability grid,
    else a line over the (first) parameter."""
    dims = dataset["error"].dims
    if dataset.attrs.get("analysis") == "stability" and len(dims) == 2:
        family = kwargs.pop("family", "lateral")
        return plot_sweep_stability_map(dataset, family=family, ax=ax)
    if len(dims) == 1:
        return plot_sweep_line(dataset, ax=ax, **kwargs)
    raise ValueError(
        f"plot_sweep: a line needs one swept parameter and a map a stability sweep over two; "
        f"this sweep has {len(dims)} dimensions ({', '.join(dims)})"
    )
