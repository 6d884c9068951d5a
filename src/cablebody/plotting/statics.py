"""Plots of a statics result: the cable's elevation coloured by tension, its plan view and
a 3D view, and tension and angle along the cable. Drawing only: every number comes from
the :class:`StaticsResult`.

The joints between sections and the attachments are marked on every view of the line, one
marker per kind (:data:`JOINT_STYLES`) with a legend entry and the point's name, and the
point where the line leaves the seabed (``result.touchdown``) with a cross.

**The elevation of a line in 3D.** A planar line is drawn in its own plane, against ``x``.
A line that leaves the x-z plane is drawn against the horizontal distance from its bottom
end along the direction from the bottom end to the top end (:func:`elevation_distance`):
the vertical plane through both ends, in which a two-point or towed line mostly lies and
which turns with the line (a planar line turned about z keeps its elevation). What is out
of that plane shows in the plan view, which the overview then adds.

The axes policy (``ax=None``: a pyplot figure; a Figure or Axes: drawn there) is that of
:mod:`cablebody.plotting._axes`; the 3D view needs a 3D Axes (``projection="3d"``) or a
Figure.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from ._axes import (
    constant_limits,
    hold_constant,
    is_constant,
    multi_axes,
    new_figure,
    single_axes,
)

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from ..statics.result import StaticsResult

__all__ = [
    "JOINT_STYLES",
    "PLOTS",
    "elevation_distance",
    "end_names",
    "plot",
    "plot_3d",
    "plot_plan",
    "plot_shape",
    "plot_statics",
    "plot_tension",
]

#: The label of the wall-tension curve: what it is, in the symbols of
#: docs/theory/statics.md section 3 (z_s the free surface, A the cable's cross-section).
WALL_TENSION_LABEL = "wall tension $T_e - \\rho g A (z_s - z)$"


class JointStyle(NamedTuple):
    """How one kind of joint is drawn: matplotlib ``marker`` and ``color``, and the
    legend ``label``."""

    marker: str
    color: str
    label: str


#: The marker of each kind of :class:`~cablebody.statics.result.Joint`.
JOINT_STYLES = {
    "joint": JointStyle("D", "0.35", "section joint"),
    "mass": JointStyle("v", "black", "clump weight"),
    "float": JointStyle("^", "tab:orange", "float"),
    "body": JointStyle("p", "tab:purple", "mid-line body"),
}
#: The marker of the touchdown point.
TOUCHDOWN_STYLE = JointStyle("X", "saddlebrown", "touchdown")

#: Names of joints closer than this fraction of the drawn line's extent to a named one are
#: left out (about the height of a small label on a figure of a few inches).
NAME_SPACING = 0.03

#: Below this fraction of the line's length, the ends are above one another in plan and
#: give no direction for the elevation (far above round-off, far below a drawn distance).
_VERTICAL_ENDS = 1e-9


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


# ----------------------------------------------------------------------------- geometry
def _positions(result: StaticsResult) -> np.ndarray:
    """The samples' ``(x, y, z)``, m, shape (n, 3)."""
    return np.column_stack([result.x, result.y, result.z]).astype(float)


def elevation_distance(result: StaticsResult) -> tuple[Callable[[np.ndarray], np.ndarray], str]:
    """The horizontal coordinate of the elevation view, and its axis label.

    Parameters
    ----------
    result : StaticsResult

    Returns
    -------
    distance : callable
        ``distance(points)``: points ``(..., 3)`` (m) to their abscissa (m). A planar line
        (``result.planar``): ``x``. Otherwise the horizontal distance from the bottom end
        along the unit horizontal vector from the bottom end to the top end (``+x`` when
        the ends are above one another).
    label : str
        The axis label, with its unit.
    """
    if result.planar:
        return (lambda points: np.asarray(points, float)[..., 0]), "x (m)"
    positions = _positions(result)
    origin = positions[0]
    across = positions[-1, :2] - origin[:2]
    span = float(np.hypot(*across))
    if span <= _VERTICAL_ENDS * result.line.length:
        direction = np.array([1.0, 0.0])
    else:
        direction = across / span

    def distance(points):
        return (np.asarray(points, float)[..., :2] - origin[:2]) @ direction

    return distance, "horizontal distance from the bottom end, towards the top end (m)"


# ----------------------------------------------------------------------------- pieces
def _tension_norm(tension: np.ndarray):
    """The colour scale of the tension: its range, or -+5 % around a constant tension (so
    that round-off is not spread over the colours)."""
    from matplotlib.colors import Normalize

    if is_constant(tension):
        return Normalize(*constant_limits(tension))
    return Normalize(float(tension.min()), float(tension.max()))


def _colour_bar(ax, lines) -> None:
    """A colour bar of the tension, labelled in N, without an offset on its ticks."""
    from matplotlib.ticker import ScalarFormatter

    bar = ax.figure.colorbar(lines, ax=ax, label="effective tension (N)")
    bar.formatter = ScalarFormatter(useOffset=False)
    bar.update_ticks()


def _mark_points(ax, result: StaticsResult, view, *, ends: bool, joints: bool,
                 names: bool) -> None:  # fmt: skip
    """Mark the ends, the joints and attachments (a marker per kind, with the point's name)
    and the touchdown on ``ax``, where ``view(points)`` maps points (m, shape (..., 3)) to
    the coordinates drawn (a tuple of two arrays, or three on a 3D Axes)."""
    if ends:
        positions = _positions(result)
        top_name, bottom_name = end_names(result)
        ax.plot(*view(positions[:1]), "s", color="black", markersize=7, zorder=3,
                label=bottom_name)  # fmt: skip
        ax.plot(*view(positions[-1:]), "o", color="crimson", markersize=7, zorder=3,
                label=top_name)  # fmt: skip
    if joints:
        for kind, style in JOINT_STYLES.items():
            chosen = [joint for joint in result.joints if joint.kind == kind]
            if chosen:
                points = np.array([joint.position for joint in chosen], float)
                ax.plot(*view(points), style.marker, color=style.color, markersize=7,
                        linestyle="none", zorder=4, label=style.label)  # fmt: skip
        if names:
            _write_names(ax, result, view)
    if joints and result.touchdown is not None:
        style = TOUCHDOWN_STYLE
        ax.plot(*view(np.asarray(result.touchdown, float)[None, :]), style.marker,
                color=style.color, markersize=8, zorder=4, label=style.label)  # fmt: skip


def _write_names(ax, result: StaticsResult, view) -> None:
    """Each joint's name beside its marker: the attachments', then the section joints',
    bottom to top; a point closer than :data:`NAME_SPACING` of the drawn line's extent to
    one already named keeps its marker but not its name (a row of floats would write them
    on top of one another, and a body at a joint names the point better than the joint)."""
    extent = np.column_stack(view(_positions(result)))
    spacing = NAME_SPACING * float(np.ptp(extent, axis=0).max())
    named: list[np.ndarray] = []
    for joint in sorted(result.joints, key=lambda joint: joint.kind == "joint"):
        where = np.array([float(v[0]) for v in view(np.asarray(joint.position, float)[None, :])])
        if any(np.linalg.norm(where - other) < spacing for other in named):
            continue
        named.append(where)
        ax.text(*where, f"  {joint.name}", fontsize=7, zorder=4)


def _draw_line(
    ax,
    result: StaticsResult,
    view,
    collection,
    *,
    cmap: str = "viridis",
    colorbar: bool = True,
    mark_ends: bool = True,
    mark_joints: bool = True,
    names: bool = True,
) -> None:
    """Draw the line on ``ax`` in ``view`` (see :func:`_mark_points`), one segment between
    consecutive samples coloured by its mean tension (a ``collection``: LineCollection or
    Line3DCollection), with its marked points, a legend and the colour bar. The options
    are those of :func:`plot_shape`."""
    tension = np.asarray(result.tension, float)
    points = np.column_stack(view(_positions(result)))
    segments = np.stack([points[:-1], points[1:]], axis=1)
    lines = collection(segments, cmap=cmap, norm=_tension_norm(tension), linewidths=2.5,
                       zorder=2)  # fmt: skip
    lines.set_array(0.5 * (tension[:-1] + tension[1:]))
    getattr(ax, "add_collection3d", ax.add_collection)(lines)
    _mark_points(ax, result, view, ends=mark_ends, joints=mark_joints, names=names)
    if ax.get_legend_handles_labels()[1]:
        ax.legend(loc="best", fontsize="small")
    if colorbar:
        _colour_bar(ax, lines)


# ----------------------------------------------------------------------------- views
def plot_shape(
    result: StaticsResult,
    ax: Axes | None = None,
    *,
    cmap: str = "viridis",
    colorbar: bool = True,
    mark_ends: bool = True,
    mark_joints: bool = True,
    names: bool = True,
    surface: bool = True,
    title: str | None = None,
) -> Axes:
    """Draw the equilibrium shape in elevation (the x-z plane of a planar line), coloured
    by effective tension.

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
    mark_joints : bool
        Mark the section joints and attachments (:data:`JOINT_STYLES`) and the touchdown.
    names : bool
        Write each joint's and attachment's name beside its marker (but not beside one
        closer than :data:`NAME_SPACING` of the line's extent to a point already named).
    surface : bool
        Draw the free surface (cases in a liquid) and the seabed (cases with ``[seabed]``,
        at the anchor's height).
    title : str, optional
        The case name, put before the description in the title.

    Returns
    -------
    matplotlib Axes
        Equal aspect, axes in m; the abscissa is ``x`` for a planar line, otherwise the
        horizontal distance in the vertical plane of the ends (:func:`elevation_distance`).
        A tension that is constant along the cable (to 1e-6 of its value) gets a colour
        scale of -+5 % around it, so that round-off is not spread over the colours; the
        colour bar's labels have no offset.
    """
    from matplotlib.collections import LineCollection

    ax = single_axes(ax, figsize=(7, 5))
    distance, label = elevation_distance(result)

    def view(points):
        return distance(points), np.asarray(points, float)[..., 2]

    if surface:
        draw_free_surface(ax, result.case)
    if surface and result.line.seabed:
        horizontal, z = view(_positions(result))
        seabed_z = float(result.line.bottom[2])
        span = max(float(np.ptp(horizontal)), float(np.ptp(z)), 1.0)
        ax.axhline(seabed_z, color="saddlebrown", linewidth=1.5, zorder=1, label="seabed")
        ax.axhspan(seabed_z - 0.05 * span, seabed_z, color="tan", alpha=0.4, zorder=0)
    _draw_line(ax, result, view, LineCollection, cmap=cmap, colorbar=colorbar,
               mark_ends=mark_ends, mark_joints=mark_joints, names=names)  # fmt: skip
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.set_xlabel(label)
    ax.set_ylabel("z (m, up)")
    ax.set_title(_title(title, f"{result.configuration.value} cable, top tension "
                               f"{result.top_tension:,.1f} N"), fontsize=10)  # fmt: skip
    return ax


def plot_plan(result: StaticsResult, ax: Axes | None = None, *, title: str | None = None,
              **options) -> Axes:  # fmt: skip
    """Draw the plan view (x-y, seen from above) of the equilibrium, coloured by tension.

    Parameters
    ----------
    result : StaticsResult
    ax : matplotlib Axes or Figure, optional
        Where to draw; a new pyplot figure if not given.
    title : str, optional
        The case name, put before the description in the title.
    **options
        ``cmap``, ``colorbar``, ``mark_ends``, ``mark_joints``, ``names``: as for
        :func:`plot_shape`.

    Returns
    -------
    matplotlib Axes
        Equal aspect, ``x`` and ``y`` in m.
    """
    from matplotlib.collections import LineCollection

    ax = single_axes(ax, figsize=(7, 5))

    def view(points):
        points = np.asarray(points, float)
        return points[..., 0], points[..., 1]

    _draw_line(ax, result, view, LineCollection, **options)
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(_title(title, f"{result.configuration.value} cable, plan view, lateral "
                               f"layback {result.layback_y:,.2f} m"), fontsize=10)  # fmt: skip
    return ax


def _axes_3d(ax, figsize):
    """A 3D Axes: ``ax`` itself (it must be one), or a new one on a given or new Figure."""
    if ax is None:
        ax = new_figure(figsize)
    if hasattr(ax, "add_subplot") and not hasattr(ax, "plot"):  # a Figure
        return ax.add_subplot(projection="3d")
    if getattr(ax, "name", None) != "3d":
        raise TypeError(
            "ax must be a Figure or a 3D Axes (projection='3d') for kind='3d', got "
            f"{type(ax).__name__}"
        )
    return ax


def plot_3d(result: StaticsResult, ax=None, *, title: str | None = None, **options) -> Axes:
    """Draw the equilibrium in 3D (``mpl_toolkits.mplot3d``), coloured by tension.

    Parameters
    ----------
    result : StaticsResult
    ax : 3D matplotlib Axes or Figure, optional
        Where to draw; a new pyplot figure if not given.
    title : str, optional
        The case name, put before the description in the title.
    **options
        ``cmap``, ``colorbar``, ``mark_ends``, ``mark_joints``, ``names``: as for
        :func:`plot_shape`.

    Returns
    -------
    mpl_toolkits.mplot3d.axes3d.Axes3D
        ``x``, ``y``, ``z`` in m, equal scales on the three axes.

    Raises
    ------
    TypeError
        ``ax`` is an Axes that is not 3D.
    """
    from mpl_toolkits.mplot3d.art3d import Line3DCollection

    ax = _axes_3d(ax, figsize=(7, 6))

    def view(points):
        points = np.asarray(points, float)
        return points[..., 0], points[..., 1], points[..., 2]

    _draw_line(ax, result, view, Line3DCollection, **options)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m, up)")
    ax.set_title(_title(title, f"{result.configuration.value} cable, top tension "
                               f"{result.top_tension:,.1f} N"), fontsize=10)  # fmt: skip
    return ax


# ----------------------------------------------------------------------------- along s
def _mark_joint_tensions(ax, result: StaticsResult) -> None:
    """The tensions on both sides of each joint and attachment, a marker per kind."""
    for kind, style in JOINT_STYLES.items():
        chosen = [joint for joint in result.joints if joint.kind == kind]
        if chosen:
            s = [joint.s for joint in chosen for _ in range(2)]
            tension = [t for joint in chosen for t in (joint.tension_below, joint.tension_above)]
            ax.plot(s, tension, style.marker, color=style.color, linestyle="none", zorder=3,
                    label=f"{style.label} (tension below and above)")  # fmt: skip


def _plot_angles(ax, result: StaticsResult) -> np.ndarray:
    """The tangent's angles against arc length, in degrees: the angle from +x of a planar
    line; for a line in 3D, its inclination from the horizontal and its heading in plan
    (from +x towards +y, unwrapped). Returns the values drawn."""
    s = np.asarray(result.arc_length, float)
    if result.planar:
        angle = np.degrees(np.asarray(result.angle, float))
        ax.plot(s, angle, color="tab:green", label="tangent angle")
        ax.set_ylabel("angle from horizontal (deg)")
        return angle
    tangent = np.asarray(result.tangent, float)
    inclination = np.degrees(np.arcsin(np.clip(tangent[:, 2], -1.0, 1.0)))
    heading = np.degrees(np.unwrap(np.arctan2(tangent[:, 1], tangent[:, 0])))
    ax.plot(s, inclination, color="tab:green", label="inclination from horizontal")
    ax.plot(s, heading, color="tab:purple", ls="--", label="heading in plan (from +x to +y)")
    ax.set_ylabel("tangent angle (deg)")
    ax.legend(loc="best", fontsize="small")
    return np.concatenate([inclination, heading])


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
        in m. The tensions just below and just above each joint and attachment are marked
        (:data:`JOINT_STYLES`). The wall tension ``T_e - rho g A (z_s - z)`` is negative
        where the effective tension is below the hydrostatic term (near a free end, on the
        seabed): an annotation says so when it happens. The angle is that from +x of a
        planar line, or for a line in 3D its inclination from the horizontal and its
        heading in plan. A constant angle (or tension) is drawn mid-axis with -+5 % limits
        and no tick offset.
    """
    tension_ax, angle_ax = multi_axes(
        ax, 2, lambda figure: figure.subplots(2, 1, sharex=True), figsize=(7, 6)
    )
    s = np.asarray(result.arc_length, float)
    wall = np.asarray(result.wall_tension, float)
    tension_ax.plot(s, result.tension, label="effective tension $T_e$")
    tension_ax.plot(s, wall, "--", label=WALL_TENSION_LABEL)
    _mark_joint_tensions(tension_ax, result)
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
    angles = _plot_angles(angle_ax, result)
    angle_ax.set_xlabel("arc length from the bottom end (m)")
    angle_ax.grid(True, alpha=0.3)
    hold_constant(angle_ax, angles)
    if title:
        tension_ax.set_title(title, fontsize=10)
    return np.asarray([tension_ax, angle_ax], dtype=object)


def plot_statics(result: StaticsResult, ax=None, *, title: str | None = None) -> np.ndarray:
    """One figure of a statics result: the elevation (left; above the plan view for a line
    that is not planar), and tension and angle (right).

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
    ndarray of matplotlib Axes
        Elevation, tension, angle for a planar line (three); elevation, plan, tension,
        angle otherwise (four). Each view's colour bar is a further Axes of the figure.
    """
    planar = result.planar

    def layout(figure):
        grid = figure.add_gridspec(2, 2, width_ratios=(1.3, 1))
        views = [figure.add_subplot(grid[:, 0])] if planar else [
            figure.add_subplot(grid[0, 0]), figure.add_subplot(grid[1, 0])
        ]  # fmt: skip
        tension_ax = figure.add_subplot(grid[0, 1])
        return [*views, tension_ax, figure.add_subplot(grid[1, 1], sharex=tension_ax)]

    axes = multi_axes(ax, 3 if planar else 4, layout, figsize=(12, 5 if planar else 8))
    plot_shape(result, ax=axes[0])
    if not planar:
        plot_plan(result, ax=axes[1])
    plot_tension(result, ax=axes[-2:])
    if title:
        axes[0].figure.suptitle(title)
    return axes


#: ``kind`` of :meth:`StaticsResult.plot` -> the function that draws it.
PLOTS = {
    "shape": plot_shape,
    "plan": plot_plan,
    "3d": plot_3d,
    "tension": plot_tension,
    "overview": plot_statics,
}


def plot(result: StaticsResult, ax=None, kind: str = "shape", **kwargs):
    """Draw ``result`` as ``kind`` (what :meth:`StaticsResult.plot` does).

    Parameters
    ----------
    result : StaticsResult
    ax : matplotlib Axes, sequence of Axes or Figure, optional
        Where to draw; a new pyplot figure if not given.
    kind : {"shape", "plan", "3d", "tension", "overview"}
        ``"shape"``: the elevation coloured by tension (:func:`plot_shape`), an Axes;
        ``"plan"``: the plan view (:func:`plot_plan`), an Axes; ``"3d"``: a 3D view
        (:func:`plot_3d`), a 3D Axes; ``"tension"``: tension and angle along the cable
        (:func:`plot_tension`), an array of two Axes; ``"overview"``: elevation, plan view
        (a line that is not planar), tension and angle (:func:`plot_statics`), an array of
        three or four Axes.
    **kwargs
        Passed to that function (e.g. ``title="case name"``).

    Raises
    ------
    ValueError
        An unknown ``kind``.
    """
    if kind not in PLOTS:
        raise ValueError(f"kind must be one of {', '.join(PLOTS)}, got {kind!r}")
    return PLOTS[kind](result, ax=ax, **kwargs)
