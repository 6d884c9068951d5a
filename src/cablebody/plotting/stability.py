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
* :func:`plot_critical`: a critical point's sampled margins against its parameter, the
  crossing marked.
* :func:`plot_root_extraction`: both families' zero curves for a :class:`StabilityResult`.

A stability map (:func:`cablebody.stability.stability_map`) is drawn by
:func:`cablebody.plotting.sweep.plot_sweep_stability_map`, as a stability sweep is.

The axes policy (``ax=None``: a pyplot figure; a Figure or Axes: drawn there) is that of
:mod:`cablebody.plotting._axes`. A case parameter is shown in its SI unit (m for a length,
m/s for a speed) unless ``unit=("ft", 0.3048)`` is given.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ._axes import multi_axes, plain_ticks, single_axes

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..stability.critical import CriticalPoint
    from ..stability.locus import RootLocus
    from ..stability.result import StabilityResult, StabilityRoot

__all__ = [
    "parameter_unit",
    "plot_critical",
    "plot_locus",
    "plot_mode",
    "plot_real_part",
    "plot_root_extraction",
    "plot_roots",
    "plot_zero_curves",
]

_COLOURS = {"longitudinal": "tab:blue", "lateral": "tab:red"}


#: The SI unit of a case parameter, by the last part of its dotted path.
_UNITS = {
    "length": "m", "attachment": "m", "span": "m", "chord": "m", "diameter": "m",
    "speed": "m/s", "current": "m/s", "mass": "kg", "density": "kg/m^3",
}  # fmt: skip


def parameter_unit(parameter: str, unit: tuple[str, float] | None = None) -> tuple[str, float]:
    """``(label, size in SI)`` of the unit a parameter is shown in: ``unit`` if given, else
    its SI unit (``("m", 1.0)`` for ``"cable.length"``; ``("SI", 1.0)`` if unknown)."""
    if unit is not None:
        return unit
    return _UNITS.get(parameter.rsplit(".", 1)[-1], "SI"), 1.0


def _titled(ax, title: str | None, text: str) -> None:
    ax.set_title(f"{title}: {text}" if title else text, fontsize=10)


def _scale(span, speed, nondimensional: bool) -> tuple[float, str]:
    if nondimensional and span and speed:
        return span / (2 * speed), r"$\hat\lambda = \lambda b / 2U$"
    return 1.0, r"$\lambda$ (1/s)"


def plot_roots(
    result: StabilityResult,
    ax: Axes | None = None,
    nondimensional: bool = False,
    title: str | None = None,
) -> Axes:
    """Both families' roots in the complex plane (one of each conjugate pair).

    Parameters
    ----------
    result : StabilityResult
    ax : matplotlib Axes or Figure, optional
    nondimensional : bool
        DeLaurier's ``lambda b / 2U`` instead of ``lambda`` (1/s).
    title : str, optional
        The case name, put before the description in the title.

    Returns
    -------
    matplotlib Axes
    """
    ax = single_axes(ax, figsize=(6, 5))
    body = result.lateral[0] if len(result.lateral) else None
    span = body.span if body is not None else None
    speed = body.speed if body is not None else None
    factor, label = _scale(span, speed, nondimensional)
    from ..stability.families import FAMILIES

    for name in FAMILIES:
        values = result.family(name).growth_rates * factor
        ax.plot(values.real, values.imag, "o", color=_COLOURS[name], label=name, mfc="none")
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel(f"real part of {label}")
    ax.set_ylabel(f"imaginary part of {label}")
    ax.legend()
    ax.grid(alpha=0.3)
    _titled(ax, title, "roots of both families")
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
    ax : matplotlib Axes or Figure, optional
    points : int
        Grid points along each side of the region.
    title : str, optional

    Returns
    -------
    matplotlib Axes
    """
    ax = single_axes(ax, figsize=(6, 5))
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


def plot_root_extraction(
    result: StabilityResult, ax=None, *, title: str | None = None, points: int = 121
) -> np.ndarray:
    """:func:`plot_zero_curves` for both families of a result, side by side.

    Parameters
    ----------
    result : StabilityResult
    ax : pair of Axes or Figure, optional
        ``(longitudinal_axes, lateral_axes)``; a new pyplot figure if not given.
    title : str, optional
        The case name, put before each family's name in the titles.
    points : int
        Grid points along each side of the region.

    Returns
    -------
    ndarray of two matplotlib Axes
    """
    from ..stability.families import FAMILIES

    axes = multi_axes(ax, 2, lambda figure: figure.subplots(1, 2), figsize=(11, 4.5))
    for panel, family in zip(axes, FAMILIES, strict=True):
        roots = result.family(family)
        name = f"{title}: {family}" if title else family
        plot_zero_curves(result.characteristic(family), roots.region, roots.roots, ax=panel,
                         points=points, title=name)  # fmt: skip
    return axes


def plot_locus(
    locus: RootLocus,
    family: str = "lateral",
    ax: Axes | None = None,
    *,
    unit: tuple[str, float] | None = None,
    title: str | None = None,
) -> Axes:
    """The roots of ``family`` as branches over the locus's parameter.

    Parameters
    ----------
    locus : RootLocus
    family : {"longitudinal", "lateral"}
    ax : matplotlib Axes or Figure, optional
    unit : (str, float), optional
        Label and size in SI of the parameter's display unit (default its SI unit).
    title : str, optional
        The case name, put before the description in the title.

    Returns
    -------
    matplotlib Axes
        The colour bar gives the parameter with its unit.
    """
    ax = single_axes(ax, figsize=(6, 5))
    label, size = parameter_unit(locus.parameter, unit)
    branches = locus.branches(family)
    for column in branches.T:
        ax.plot(column.real, column.imag, "-", color="0.6", lw=0.8)
    values = np.repeat(locus.values[:, None] / size, branches.shape[1], axis=1)
    points = ax.scatter(
        branches.real.ravel(), branches.imag.ravel(), c=values.ravel(), s=12, cmap="viridis"
    )
    ax.figure.colorbar(points, ax=ax, label=f"{locus.parameter} ({label})")
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlabel(r"$\lambda_r$ (1/s)")
    ax.set_ylabel(r"$\lambda_j$ (rad/s)")
    _titled(ax, title, f"{family} root locus over {locus.parameter}")
    ax.grid(alpha=0.3)
    return ax


def plot_real_part(
    locus: RootLocus,
    family: str = "lateral",
    critical: CriticalPoint | None = None,
    ax=None,
    unit: tuple[str, float] | None = None,
    branches: int = 3,
    title: str | None = None,
) -> np.ndarray:
    """Real and imaginary parts of the least-damped branches against the parameter, with
    the critical value marked (CR-2021 Fig. 13).

    Parameters
    ----------
    locus : RootLocus
    family : {"longitudinal", "lateral"}
    critical : CriticalPoint, optional
        Marked (dotted line, circle on the frequency) when given.
    ax : pair of Axes or Figure, optional
        ``(real_axes, imaginary_axes)``; a new pyplot figure if not given.
    unit : (str, float), optional
        Label and size in SI of the parameter's display unit (``("ft", 0.3048)``);
        default its SI unit.
    branches : int
        How many branches (those reaching the largest real parts) to draw; the legend
        numbers them from the least damped.
    title : str, optional
        The case name, put before the description in the title.

    Returns
    -------
    ndarray of two matplotlib Axes
    """
    top, bottom = multi_axes(
        ax, 2, lambda figure: figure.subplots(2, 1, sharex=True), figsize=(6, 6)
    )
    axes = (top, bottom)
    unit = parameter_unit(locus.parameter, unit)
    data = locus.branches(family)
    x = locus.values / unit[1]
    order = np.argsort(-np.nan_to_num(np.nanmax(data.real, axis=0), nan=-np.inf))
    for k, column in enumerate(order[:branches]):
        style = "-" if k == 0 else "--"
        label = f"branch {k + 1}" + (" (least damped)" if k == 0 else "")
        top.plot(x, data[:, column].real, style, color=f"C{k}", label=label)
        bottom.plot(x, np.abs(data[:, column].imag), style, color=f"C{k}", label=label)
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
    _titled(top, title, f"{family} roots against {locus.parameter}")
    for panel in axes:
        panel.grid(alpha=0.3)
        panel.legend(fontsize=8, loc="best")
        plain_ticks(panel, "both")
    return np.asarray(axes, dtype=object)


def plot_critical(
    point: CriticalPoint,
    ax: Axes | None = None,
    *,
    unit: tuple[str, float] | None = None,
    title: str | None = None,
) -> Axes:
    """The margin (largest real part) sampled along the parameter, and the crossing.

    Parameters
    ----------
    point : CriticalPoint
    ax : matplotlib Axes or Figure, optional
    unit : (str, float), optional
        Label and size in SI of the parameter's display unit (default its SI unit).
    title : str, optional
        The case name, put before the description in the title.

    Returns
    -------
    matplotlib Axes
        Margin (1/s) against the parameter; the critical value dotted and annotated (none
        when the family does not cross in the range).
    """
    ax = single_axes(ax, figsize=(6, 4))
    label, size = parameter_unit(point.parameter, unit)
    ax.plot(point.values / size, point.margins, "o-", ms=3,
            label=f"{point.family} margin (largest real part)")  # fmt: skip
    ax.axhline(0.0, color="0.5", lw=0.8)
    if point.value is not None:
        value = point.value / size
        ax.axvline(value, color="k", ls=":", lw=1.0,
                   label=f"critical: {value:.4g} {label}")  # fmt: skip
    ax.set_xlabel(f"{point.parameter} ({label})")
    ax.set_ylabel("margin (1/s)")
    ax.legend(fontsize=8, loc="best")
    ax.grid(alpha=0.3)
    plain_ticks(ax, "both")
    _titled(ax, title, f"{point.family} stability against {point.parameter}")
    return ax


def plot_mode(
    root: StabilityRoot,
    ax=None,
    unit: tuple[str, float] = ("m", 1.0),
    title: str | None = None,
) -> np.ndarray:
    """A root's mode shape: body coordinates (magnitude and phase) and the cable's
    displacement along its length (real and imaginary parts).

    Parameters
    ----------
    root : StabilityRoot
        Solved with ``modes=True``.
    ax : pair of Axes or Figure, optional
        ``(body_axes, cable_axes)``; a new pyplot figure if not given.
    unit : (str, float)
        Label and size in SI of the arc length's display unit.
    title : str, optional
        The case name, put before the description in the title.

    Returns
    -------
    ndarray of two matplotlib Axes
    """
    if root.mode is None:
        raise ValueError("this root has no mode shape (solve with modes=True)")
    left, right = multi_axes(ax, 2, lambda figure: figure.subplots(1, 2), figsize=(10, 4))
    axes = np.asarray([left, right], dtype=object)
    mode = root.mode
    names = list(mode.coordinates)
    left.bar(names, np.abs(mode.body), color="0.6")
    for i, value in enumerate(mode.body):
        left.annotate(f"{np.degrees(np.angle(value)):.0f} deg", (i, abs(value)), ha="center",
                      va="bottom", fontsize=8)  # fmt: skip
    left.set_ylabel("amplitude (m, rad)")
    _titled(left, title, f"{root.family} mode, lambda = {root.growth_rate:.4g} 1/s")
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
