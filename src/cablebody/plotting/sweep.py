"""Plots of a sweep Dataset (:func:`cablebody.sweep.sweep`): lines over one parameter (one
line per value of a second), and a stability map over two. Drawing only: every number
comes from the Dataset.

:func:`sweep_plot_kind` says which plot a sweep gets from its dimensions alone, so the
command line can refuse an impossible ``--plot`` before any point runs.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from matplotlib.axes import Axes

__all__ = [
    "map_colour_variable",
    "plot_sweep",
    "plot_sweep_line",
    "plot_sweep_stability_map",
    "stability_colormap",
    "sweep_plot_kind",
    "unstable_cells",
]


def _axes(ax, figsize):
    if ax is not None:
        return ax
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained").add_subplot()


def _label(variable) -> str:
    """``long name (units)``; a dimensionless variable says ``(-)``."""
    units = variable.attrs.get("units", "")
    name = variable.attrs.get("long_name", variable.name)
    return f"{name} ({units or '-'})"


def _title(dataset, title: str | None, text: str) -> str:
    name = title or dataset.attrs.get("sweep_file") or dataset.attrs.get("case_file")
    if name:
        name = str(name).rsplit("/", 1)[-1].removesuffix(".toml")
    return f"{name}: {text}" if name else text


def sweep_plot_kind(dims: Sequence[str], analysis: str | None) -> str:
    """``"line"`` (one parameter or a list of points), ``"lines"`` (two parameters: one
    line per value of the second) or ``"map"`` (a stability sweep over two parameters).

    Raises
    ------
    ValueError
        More than two swept parameters: no plot (the message says what to do).
    """
    dims = tuple(dims)
    if len(dims) == 1:
        return "line"
    if len(dims) == 2:
        return "map" if analysis == "stability" else "lines"
    raise ValueError(
        f"a sweep plot shows one or two swept parameters; this sweep has {len(dims)} "
        f"({', '.join(dims)}): plot a slice of its Dataset, e.g. "
        "plot_sweep(ds.isel({...: 0}))"
    )


def _x_coordinate(dataset, dim: str):
    if dim != "point":
        return dataset[dim]
    return dataset[dataset.attrs["parameters"].split()[0]]


def plot_sweep_line(dataset, outputs=None, ax: Axes | None = None, *, title: str | None = None):
    """Outputs against the first swept parameter; with a second parameter, one line per
    value of it (colour) and a legend. Failed points are marked on the axis.

    Parameters
    ----------
    dataset : xarray.Dataset
        A sweep over one or two parameters (or a list of points).
    outputs : sequence of str, optional
        Default every output with the units of the first.
    ax : Axes, optional
    title : str, optional
        The case or sweep name (default: the Dataset's ``sweep_file``).
    """
    ax = _axes(ax, figsize=(7, 4.5))
    dims = dataset["error"].dims
    coordinate = _x_coordinate(dataset, dims[0])
    x = coordinate.values
    names = [n for n in dataset.data_vars if n != "error"]
    if outputs is None:
        units = dataset[names[0]].attrs.get("units", "")
        outputs = [n for n in names if dataset[n].attrs.get("units", "") == units]
    styles = ("-", "--", ":", "-.")
    if len(dims) == 1:
        series = [(name, None, dataset[name].values, dataset["error"].values) for name in outputs]
    else:
        second = dataset[dims[1]]
        unit = second.attrs.get("units", "")
        series = [
            (
                name,
                f"{second.attrs.get('long_name', dims[1])} = {value:.4g} {unit}".rstrip(),
                dataset[name].values[:, k],
                dataset["error"].values[:, k],
            )
            for name in outputs
            for k, value in enumerate(second.values)
        ]
    count = len(series) // len(outputs)
    colours = _colours(count)
    failed_any = np.zeros(x.shape, bool)
    for n, (name, label, y, errors) in enumerate(series):
        output, line = divmod(n, count)
        text = (
            label
            if len(outputs) == 1 and label
            else (name if label is None else f"{name}, {label}")
        )
        ax.plot(
            x,
            y,
            marker="o",
            ms=3,
            linestyle=styles[output % len(styles)],
            color=colours[line],
            label=text,
        )
        failed_any |= np.array([bool(e) for e in errors])
    if failed_any.any():
        ax.plot(x[failed_any], np.zeros(failed_any.sum()), "x", color="k", label="failed")
    ax.set_xlabel(_label(coordinate))
    ax.set_ylabel(
        _label(dataset[outputs[0]])
        if len(outputs) == 1
        else f"({dataset[outputs[0]].attrs.get('units', '') or '-'})"
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(
        _title(dataset, title, f"{dataset.attrs.get('analysis', 'sweep')} sweep"), fontsize=10
    )
    return ax


def _colours(count: int):
    if count == 1:
        return ["C0"]
    from matplotlib import colormaps

    return [colormaps["viridis"](k / (count - 1) * 0.9) for k in range(count)]


def map_colour_variable(dataset, family: str = "lateral") -> str:
    """The variable a stability map is coloured by: the least-damped root's damping ratio
    (``damping_ratio_<family>``, negative: unstable), else its real part (``real_<family>``
    or ``margin_<family>``, 1/s, positive: unstable)."""
    for name in (f"damping_ratio_{family}", f"real_{family}", f"margin_{family}"):
        if name in dataset:
            return name
    raise ValueError(
        f"plot_sweep_stability_map: the sweep has neither damping_ratio_{family} nor "
        f"real_{family}; add one to its outputs"
    )


def stability_colormap(unstable_below: bool = True):
    """A diverging map with a break at neutral: unstable is red from the first step
    (never white: the least unstable cell stands out), stable white to blue.

    Parameters
    ----------
    unstable_below : bool
        True for a damping ratio (negative: unstable, the low half red); False for a real
        part (positive: unstable, the high half red).
    """
    from matplotlib import colormaps
    from matplotlib.colors import ListedColormap

    source = colormaps["RdBu"]
    red = source(np.linspace(0.0, 0.32, 128))  # dark red .. light red
    blue = source(np.linspace(0.52, 1.0, 128))  # near white .. dark blue
    colours = np.vstack([red, blue]) if unstable_below else np.vstack([blue[::-1], red[::-1]])
    return ListedColormap(colours, name="cablebody_stability" + ("" if unstable_below else "_r"))


def _cell_edges(centres: np.ndarray) -> np.ndarray:
    """Edges of the cells around ``centres`` (midway between neighbours; the end cells as
    wide as their neighbour's half-gap on the outside), as ``pcolormesh`` draws them."""
    centres = np.asarray(centres, float)
    if centres.size == 1:
        half = 0.5 * (abs(centres[0]) or 1.0) * 0.1
        return np.array([centres[0] - half, centres[0] + half])
    middle = 0.5 * (centres[1:] + centres[:-1])
    first = centres[0] - (middle[0] - centres[0])
    last = centres[-1] + (centres[-1] - middle[-1])
    return np.concatenate([[first], middle, [last]])


def unstable_cells(dataset, family: str = "lateral") -> np.ndarray:
    """Boolean array (parameter 1, parameter 2): the points where ``family`` is unstable
    (``stable_<family>`` is 0, else the sign of the colour variable); False where failed."""
    name = f"stable_{family}"
    if name in dataset:
        stable = dataset[name].values.astype(float)
        return np.isfinite(stable) & (stable == 0)
    colour = dataset[map_colour_variable(dataset, family)].values
    with np.errstate(invalid="ignore"):
        if map_colour_variable(dataset, family).startswith("damping"):
            return np.isfinite(colour) & (colour < 0)
        return np.isfinite(colour) & (colour > 0)


def plot_sweep_stability_map(
    dataset, family: str = "lateral", ax: Axes | None = None, *, title: str | None = None
):
    """Stable / unstable over two parameters, coloured by the least damping.

    The colour is the damping ratio of the least-damped root (``damping_ratio_<family>``,
    negative: unstable) or, without it, its real part (1/s, positive: unstable), on a
    diverging scale centred on neutral (0) whose two halves are scaled separately
    (``TwoSlopeNorm``), so that the least unstable cell is clearly red even beside much
    more stable ones. The unstable cells are hatched and outlined along their own edges
    (exactly the cells drawn), failed points marked. Needs a sweep over a grid of two
    parameters.

    Returns
    -------
    Axes
        Its ``QuadMesh`` (``ax.collections[0]``) holds the drawn values and the norm; the
        hatched cells are the ``PatchCollection`` with ``gid="unstable"``.
    """
    from matplotlib.collections import LineCollection, PatchCollection
    from matplotlib.colors import TwoSlopeNorm
    from matplotlib.patches import Rectangle

    ax = _axes(ax, figsize=(6.5, 5))
    x_dim, y_dim = dataset["error"].dims
    name = map_colour_variable(dataset, family)
    colour = dataset[name]
    values = colour.values.astype(float)
    x, y = dataset[x_dim].values.astype(float), dataset[y_dim].values.astype(float)
    x_edges, y_edges = _cell_edges(x), _cell_edges(y)
    finite = values[np.isfinite(values)]
    spread = float(np.max(np.abs(finite))) if finite.size else 1.0
    spread = spread or 1.0
    low = min(float(finite.min()) if finite.size else -spread, -1e-9 * spread)
    high = max(float(finite.max()) if finite.size else spread, 1e-9 * spread)
    damping = name.startswith("damping")
    norm = TwoSlopeNorm(vcenter=0.0, vmin=low, vmax=high)
    mesh = ax.pcolormesh(
        x_edges,
        y_edges,
        np.ma.masked_invalid(values).T,
        cmap=stability_colormap(unstable_below=damping),
        norm=norm,
        shading="flat",
    )
    colourbar = ax.figure.colorbar(mesh, ax=ax)
    colourbar.set_ticks(np.unique(np.array([low, 0.5 * low, 0.0, 0.5 * high, high])))
    what = "damping ratio" if damping else "real part"
    units = colour.attrs.get("units", "") or "-"
    colourbar.set_label(f"{family} {what} of the least-damped root ({units})")
    unstable = unstable_cells(dataset, family)
    cells = [
        Rectangle(
            (x_edges[i], y_edges[j]), x_edges[i + 1] - x_edges[i], y_edges[j + 1] - y_edges[j]
        )
        for i, j in zip(*np.nonzero(unstable), strict=True)
    ]
    if cells:
        hatch = PatchCollection(
            cells,
            facecolor="none",
            edgecolor="0.15",
            hatch="//",
            linewidth=0.0,
            gid="unstable",
            label="unstable",
        )
        ax.add_collection(hatch)
        ax.add_collection(
            LineCollection(
                _boundary(unstable, x_edges, y_edges), colors="k", linewidths=1.2, gid="neutral"
            )
        )
    failed = np.array([[bool(e) for e in row] for row in dataset["error"].values])
    if failed.any():
        i, j = np.nonzero(failed)
        ax.plot(x[i], y[j], "x", color="0.3", ms=5, label="failed")
    ax.set_xlim(x_edges[0], x_edges[-1])
    ax.set_ylim(y_edges[0], y_edges[-1])
    if failed.any() or cells:
        from matplotlib.patches import Patch

        handles = [Patch(facecolor="none", edgecolor="0.15", hatch="//", label="unstable")]
        handles = (handles if cells else []) + [
            h for h in ax.get_lines() if h.get_label() == "failed"
        ]
        ax.legend(handles=handles, fontsize=8, loc="best")
    ax.set_xlabel(_label(dataset[x_dim]))
    ax.set_ylabel(_label(dataset[y_dim]))
    ax.set_title(
        _title(dataset, title, f"{family} stability (red, hatched: unstable)"), fontsize=10
    )
    return ax


def _boundary(unstable: np.ndarray, x_edges: np.ndarray, y_edges: np.ndarray) -> list:
    """The cell edges between an unstable cell and any other (or the map's border)."""
    padded = np.pad(unstable, 1, constant_values=False)
    segments = []
    for i, j in zip(*np.nonzero(unstable), strict=True):
        p, q = i + 1, j + 1
        x0, x1, y0, y1 = x_edges[i], x_edges[i + 1], y_edges[j], y_edges[j + 1]
        if not padded[p - 1, q]:
            segments.append([(x0, y0), (x0, y1)])
        if not padded[p + 1, q]:
            segments.append([(x1, y0), (x1, y1)])
        if not padded[p, q - 1]:
            segments.append([(x0, y0), (x1, y0)])
        if not padded[p, q + 1]:
            segments.append([(x0, y1), (x1, y1)])
    return segments


def plot_sweep(dataset, ax: Axes | None = None, **kwargs):
    """The natural plot of a sweep (:func:`sweep_plot_kind`): a stability map for a
    two-parameter stability grid, else lines over the first parameter (one per value of
    a second parameter).

    Keywords go to :func:`plot_sweep_stability_map` (``family``, ``title``) or
    :func:`plot_sweep_line` (``outputs``, ``title``).
    """
    kind = sweep_plot_kind(
        dataset["error"].dims,
        dataset.attrs.get(
            "analysis", "stability" if any(n.startswith("margin_") for n in dataset) else None
        ),
    )
    if kind == "map":
        return plot_sweep_stability_map(dataset, ax=ax, **kwargs)
    kwargs.pop("family", None)
    return plot_sweep_line(dataset, ax=ax, **kwargs)
