"""Plots of stability results: roots, DeLaurier's zero curves, loci, Fig. 13, mode shapes.

Drawing only: every number comes from a result object (:class:`StabilityResult`,
:class:`RootLocus`, :class:`CriticalPoint`) or, for :func:`plot_zero_curves`, from the
characteristic function itself evaluated on a grid.

* :func:`plot_zero_curves`: the curves ``Re F = 0`` and ``Im F = 0`` in the complex
  plane, whose crossings are the roots: DeLaurier's "roots locus plot" (CR-2021 Figs 9,
  18, 19), here with the roots the finder returned marked on it.
* :func:`plot_locus`: the roots as branches over a parameter.
* :func:`plot_real_part`: the real (and imaginary) part of the branches against the
  parameter, with the critical value marked (CR-2021 Fig. 13).
* :func:`plot_mode`: a root's mode shape (body coordinates, cable displacement along ``s``).
* :func:`plot_map`: a stability map's margin over its two parameters, the neutral curve
  drawn.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..stability.critical import CriticalPoint
    from ..stability.locus import RootLocus
    from ..stability.result import StabilityResult, StabilityRoot

__all__ = [
    "plot_locus",
    "plot_map",
    "plot_mode",
    "plot_real_part",
    "plot_roots",
    "plot_zero_curves",
]

_COLOURS = {"longitudinal": "tab:blue", "lateral": "tab:red"}


def _axes(ax, **kwargs):
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    return plt.subplots(**kwargs)[1]


def _scale(span, speed, nondimensional: bool) -> tuple[float, str]:
    if nondimensional and span and speed:
        return span / (2 * speed), r"$\hat\lambda = \lambda b / 2U$"
    return 1.0, r"$\lambda$ (1/s)"


def plot_roots(result: StabilityResult, ax: Axes | None = None, nondimensional: bool = False):
    """Both families' roots in the complex plane (one of each conjugate pair)."""
    ax = _axes(ax, figsize=(6, 5))
    body = result.lateral[0] if len(result.lateral) else None
    span = body.span if body is not None else None
    speed = body.speed if body is not None else None
    factor, label = _scale(span, speed, nondimensional)
    for name in ("longitudinal", "lateral"):
        values = result.family(name).growth_rates * factor
        ax.plot(values.real, values.imag, "o", color=_COLOURS[name], label=name, mfc="none")
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel(f"real part of {label}")
    ax.set_ylabel(f"imaginary part of {label}")
    ax.legend()
    ax.grid(alpha=0.3)
    return ax


def plot_zero_curves(
    model,
    region,
    roots=(),
    ax: Axes | None = None,
    points: int = 121,
    title: str | None = None,
):
    """DeLaurier's root extraction plot: ``Re F = 0`` and ``Im F = 0`` over ``region``.

    Parameters
    ----------
    model
        A characteristic function (``log_value``).
    region : Region
    roots : sequence of StabilityRoot
        Marked on the plot.
    """
    ax = _axes(ax, figsize=(6, 5))
    x = np.linspace(*region.real, points)
    y = np.linspace(*region.imag, points)
    grid = x[None, :] + 1j * y[:, None]
    phase = model.log_value(grid.ravel()).imag.reshape(grid.shape)
    ax.contour(x, y, np.cos(phase), levels=[0.0], colors="tab:blue", linewidths=1.0)
    ax.contour(x, y, np.sin(phase), levels=[0.0], colors="tab:orange", linewidths=1.0)
    ax.plot([], [], color="tab:blue", label="Re F = 0")
    ax.plot([], [], color="tab:orange", label="Im F = 0")
    for root in roots:
        ax.plot(root.real, root.imag, "ko", mfc="none", ms=8)
    ax.plot([], [], "ko", mfc="none", label="roots found")
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlim(*region.real)
    ax.set_ylim(*region.imag)
    ax.set_xlabel(r"$\lambda_r$ (1/s)")
    ax.set_ylabel(r"$\lambda_j$ (rad/s)")
    ax.legend(loc="upper left", fontsize=8)
    if title:
        ax.set_title(title)
    return ax


def plot_locus(locus: RootLocus, family: str = "lateral", ax: Axes | None = None):
    """The roots of ``family`` as branches over the locus's parameter."""
    ax = _axes(ax, figsize=(6, 5))
    branches = locus.branches(family)
    import matplotlib.pyplot as plt

    for column in branches.T:
        ax.plot(column.real, column.imag, "-", color="0.6", lw=0.8)
    values = np.repeat(locus.values[:, None], branches.shape[1], axis=1)
    points = ax.scatter(
        branches.real.ravel(), branches.imag.ravel(), c=values.ravel(), s=12, cmap="viridis"
    )
    plt.colorbar(points, ax=ax, label=locus.parameter)
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel(r"$\lambda_r$ (1/s)")
    ax.set_ylabel(r"$\lambda_j$ (rad/s)")
    ax.set_title(f"{family} root locus")
    ax.grid(alpha=0.3)
    return ax


def plot_real_part(
    locus: RootLocus,
    family: str = "lateral",
    critical: CriticalPoint | None = None,
    axes=None,
    unit: tuple[str, float] = ("m", 1.0),
    branches: int = 3,
):
    """Real and imaginary parts of the least-damped branches against the parameter, with
    the critical value marked (CR-2021 Fig. 13).

    Parameters
    ----------
    unit : (str, float)
        Label and size of the parameter's display unit in SI (``("ft", 0.3048)``).
    branches : int
        How many branches (those reaching the largest real parts) to draw.
    """
    if axes is None:
        import matplotlib.pyplot as plt

        _, axes = plt.subplots(2, 1, sharex=True, figsize=(6, 6))
    top, bottom = axes
    data = locus.branches(family)
    x = locus.values / unit[1]
    order = np.argsort(-np.nan_to_num(np.nanmax(data.real, axis=0), nan=-np.inf))
    for k, column in enumerate(order[:branches]):
        style = "-" if k == 0 else "--"
        top.plot(x, data[:, column].real, style, color=f"C{k}")
        bottom.plot(x, np.abs(data[:, column].imag), style, color=f"C{k}")
    top.axhline(0.0, color="0.5", lw=0.8)
    if critical is not None and critical.value is not None:
        value = critical.value / unit[1]
        for ax in axes:
            ax.axvline(value, color="k", ls=":", lw=1.0)
        top.annotate(
            f"critical: {value:.3g} {unit[0]}",
            (value, 0.0),
            textcoords="offset points",
            xytext=(5, 8),
            fontsize=8,
        )
        bottom.plot([value], [abs(critical.growth_rate.imag)], "ko", mfc="none")
    top.set_ylabel(r"$\lambda_r$ (1/s)")
    bottom.set_ylabel(r"$|\lambda_j|$ (rad/s)")
    bottom.set_xlabel(f"{locus.parameter} ({unit[0]})")
    top.set_title(f"{family} roots against {locus.parameter}")
    for ax in axes:
        ax.grid(alpha=0.3)
    return axes


def plot_mode(root: StabilityRoot, axes=None, unit: tuple[str, float] = ("m", 1.0)):
    """A root's mode shape: body coordinates (magnitude and phase) and the cable's
    displacement along its length (real and imaginary parts)."""
    if root.mode is None:
        raise ValueError("this root has no mode shape (solve with modes=True)")
    if axes is None:
        import matplotlib.pyplot as plt

        _, axes = plt.subplots(1, 2, figsize=(10, 4))
    left, right = axes
    mode = root.mode
    names = list(mode.coordinates)
    left.bar(names, np.abs(mode.body), color="0.6")
    for i, value in enumerate(mode.body):
        left.annotate(f"{np.degrees(np.angle(value)):.0f} deg", (i, abs(value)), ha="center",
                      va="bottom", fontsize=8)  # fmt: skip
    left.set_ylabel("amplitude (m, rad)")
    left.set_title(f"{root.family} mode, lambda = {root.growth_rate:.4g} 1/s", fontsize=9)
    s = mode.arc_length / unit[1]
    labels = ["tangential", "normal"] if mode.cable.shape[1] == 2 else ["lateral"]
    for k, label in enumerate(labels):
        right.plot(s, mode.cable[:, k].real, "-", color=f"C{k}", label=f"{label} (real)")
        right.plot(s, mode.cable[:, k].imag, ":", color=f"C{k}", label=f"{label} (imag)")
    right.set_xlabel(f"arc length from the bottom ({unit[0]})")
    right.set_ylabel("cable displacement (m, normalised)")
    right.legend(fontsize=8)
    right.grid(alpha=0.3)
    return axes


def plot_map(dataset, family: str = "lateral", ax: Axes | None = None):
    """A stability map (:func:`cablebody.stability.stability_map`): the margin (largest
    real part, 1/s) of ``family`` over the two parameters, with the neutral curve."""
    ax = _axes(ax, figsize=(6, 5))
    import matplotlib.pyplot as plt

    margin = dataset[f"margin_{family}"].values.T
    x, y = dataset["x"].values, dataset["y"].values
    limit = np.nanmax(np.abs(margin)) or 1.0
    mesh = ax.pcolormesh(x, y, margin, cmap="RdBu_r", vmin=-limit, vmax=limit, shading="auto")
    plt.colorbar(mesh, ax=ax, label=f"{family} margin (1/s)")
    if np.nanmin(margin) < 0 < np.nanmax(margin):
        ax.contour(x, y, margin, levels=[0.0], colors="k", linewidths=1.2)
    ax.set_xlabel(dataset["x"].attrs.get("long_name", "x"))
    ax.set_ylabel(dataset["y"].attrs.get("long_name", "y"))
    ax.set_title(f"{family} stability (red: unstable)")
    return ax
