"""``cablebody statics CASE``: the equilibrium of one case, printed, plotted or saved."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from .common import (
    FLAG,
    PLOT_HELP,
    CaseFileArgument,
    NetcdfOption,
    case_name,
    check_output_file,
    check_plot_target,
    emit,
    load_case_or_fail,
    new_figure,
    one_line_errors,
    significant,
)

if TYPE_CHECKING:
    from ..statics.result import StaticsResult
    from ..system.result import SystemStaticsResult

__all__ = ["command", "format_joints", "format_summary", "format_system_summary"]


def format_summary(result: StaticsResult, source: str | Path) -> str:
    """The readable summary printed by ``cablebody statics`` (several lines, no newline at end).

    Tensions and lengths are given to six significant digits, angles to 1e-5 rad.

    Parameters
    ----------
    result : StaticsResult
    source : str or Path
        The case file, shown on the first line.
    """
    from ..plotting.statics import end_names

    top_name, bottom_name = end_names(result)
    iterations = "no iteration" if result.iterations == 0 else f"{result.iterations} iterations"
    width = 22

    def end(label: str, tension: float, angle: float) -> str:
        return (
            f"  {label:<{width}}{significant(tension):>14} N   angle {angle:8.5f} rad "
            f"({math.degrees(angle):8.3f} deg)"
        )

    def length(label: str, value: float, note: str = "") -> str:
        return f"  {label:<{width}}{significant(value):>14} m   {note}".rstrip()

    lines = [
        f"{source}: {result.configuration.value} cable of {result.case.cable.length:g} m, "
        f"solved by {result.solver} ({iterations}, residual {result.residual:.2g} m)",
        end(f"top ({top_name})", result.top_tension, result.top_angle),
        end(f"bottom ({bottom_name})", result.bottom_tension, result.bottom_angle),
        length("layback", result.layback, "(x top - x bottom)"),
    ]
    if not result.planar:
        lines.append(length("layback y", result.layback_y, "(y top - y bottom)"))
    lines.append(length("depth", result.depth, "(z top - z bottom)"))
    if result.case.seabed is not None:
        lines.append(length("length on seabed", result.length_on_seabed))
    if result.touchdown is not None:
        point = ", ".join(significant(value) for value in result.touchdown)
        lines.append(f"  {'touchdown (x, y, z)':<{width}}{point} m")
    if result.joints:
        lines.extend(format_joints(result.joints))
    return "\n".join(lines)


#: The columns of the joints table: heading, width.
_JOINT_COLUMNS = (
    ("s (m)", 12),
    ("x (m)", 12),
    ("y (m)", 12),
    ("z (m)", 12),
    ("T below (N)", 14),
    ("T above (N)", 14),
)


def format_joints(joints) -> list[str]:
    """The joints and attachments as a table, bottom to top: name, kind, arc length,
    position and the effective tensions just below and above, six significant digits.

    Parameters
    ----------
    joints : sequence of Joint
        ``result.joints``.

    Returns
    -------
    list of str
        A heading line, a line of column names, and one line per joint.
    """
    name_width = max(len("name"), *(len(joint.name) for joint in joints)) + 2
    kind_width = max(len("kind"), *(len(joint.kind) for joint in joints)) + 2

    def row(name: str, kind: str, cells) -> str:
        numbers = "".join(
            f"{cell:>{width}}" for cell, (_, width) in zip(cells, _JOINT_COLUMNS, strict=True)
        )
        return f"    {name:<{name_width}}{kind:<{kind_width}}{numbers}".rstrip()

    lines = ["  joints and attachments, bottom to top:"]
    lines.append(row("name", "kind", [heading for heading, _ in _JOINT_COLUMNS]))
    for joint in joints:
        values = (joint.s, *joint.position, joint.tension_below, joint.tension_above)
        lines.append(row(joint.name, joint.kind, [significant(v) for v in values]))
    return lines


def draw(result: StaticsResult, plot, title: str) -> list[Path]:
    """The one statics figure: the elevation (and the plan view of a line in 3D) coloured by
    tension, tension and angle along it."""
    figure = new_figure((12, 5) if result.planar else (12, 8))
    result.plot(ax=figure, kind="overview", title=title)
    path = plot.file("statics")
    figure.savefig(path, dpi=120)
    return [path]


def command(
    case_file: CaseFileArgument,
    json_output: Annotated[
        bool,
        typer.Option(
            "--json",
            metavar=FLAG,
            help="Print the end values, the lateral layback and the joints and attachments "
            "as JSON (SI: N, rad, m) instead of the summary.",
        ),
    ] = False,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot",
            metavar="FILE|DIR",
            help="Draw the shape coloured by tension (with its plan view when the line "
            "leaves the x-z plane), and tension and angle along the cable (one figure, "
            f"CASE_statics.png in a folder). {PLOT_HELP}.",
        ),
    ] = None,
    out: NetcdfOption = None,
) -> None:
    """Equilibrium shape and tension of the cable in CASE, or of the system in CASE.

    Prints the configuration, the tensions and angles at both ends, the layback (and the
    lateral layback of a line that leaves the x-z plane), the depth, the length on the
    seabed and the touchdown point when the case has [seabed], a table of the section
    joints and attachments (arc length, position, tension below and above) and how it was
    solved. Top is the towing point, fairlead or tethered body; bottom the free end, towed
    body or anchor; angles are those of the tangent from the horizontal, pointing from
    bottom to top.
    """
    target = check_plot_target(plot, case_file, figures=1)
    check_output_file(out)
    case = load_case_or_fail(case_file)
    from ..system import System

    if isinstance(case, System):
        from ..system import statics

        text, summary, figure = format_system_summary, None, draw_system
    else:
        from ..io.statics import statics_summary
        from ..statics import statics

        text, summary, figure = format_summary, statics_summary, draw
    with one_line_errors(case_file, "statics"):
        result = statics(case)
        emit(
            result,
            case_file,
            text=lambda: text(result, case_file),
            json_output=json_output,
            summary=summary(result) if json_output and summary is not None else None,
            plot=target,
            draw=lambda where: figure(result, where, title=case_name(case_file)),
            out=out,
        )


def format_system_summary(result: SystemStaticsResult, source: str | Path) -> str:
    """The readable summary of a system's statics: bodies' positions and stiffness, points,
    lines' tensions, six significant digits (several lines, no newline at end)."""
    from ..system.model import DOF_NAMES

    lines = [
        f"{source}: system of {len(result.lines)} lines, {len(result.point_positions)} points "
        f"and {len(result.body_positions)} bodies, solved in {result.iterations} Newton "
        f"iterations (residual {result.residual:.2g})"
    ]
    for name, position in result.body_positions.items():
        pose = ", ".join(significant(value) for value in position)
        lines.append(f"  body {name}: [x, y, z, roll, pitch, yaw] = [{pose}] m, rad")
        lines.append("    mooring stiffness -dF_i/dq_j (N/m, N/rad, N m/m, N m/rad):")
        lines.append(f"    {'':<8}" + "".join(f"{dof:>14}" for dof in DOF_NAMES))
        for dof, row in zip(DOF_NAMES, result.stiffness[name], strict=True):
            lines.append(f"    {dof:<8}" + "".join(f"{significant(v):>14}" for v in row))
    lines.append(f"  {'point':<16}{'x (m)':>14}{'y (m)':>14}{'z (m)':>14}")
    for name, position in result.point_positions.items():
        lines.append(f"  {name:<16}" + "".join(f"{significant(v):>14}" for v in position))
    lines.append(
        f"  {'line':<16}{'top':<14}{'top T (N)':>14}{'bottom T (N)':>14}{'on seabed (m)':>14}"
    )
    for name, line in result.lines.items():
        values = (line.top_tension, line.bottom_tension, line.length_on_seabed)
        lines.append(
            f"  {name:<16}{result.line_tops[name]:<14}"
            + "".join(f"{significant(v):>14}" for v in values)
        )
    return "\n".join(lines)


def draw_system(result: SystemStaticsResult, plot, title: str) -> list[Path]:
    """The plan view of a system, lines coloured by tension."""
    figure = new_figure((7, 6))
    result.plot(ax=figure, title=title)
    path = plot.file("statics")
    figure.savefig(path, dpi=120)
    return [path]
