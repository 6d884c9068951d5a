"""``cablebody transient CASE``: the towed cable in the time domain through a manoeuvre."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from .common import (
    FLAG,
    CaseFileArgument,
    NetcdfOption,
    PlotTarget,
    check_output_file,
    check_plot_target,
    emit,
    load_case_or_fail,
    new_figure,
    one_line_errors,
    significant,
)

if TYPE_CHECKING:
    from ..transient.result import TransientResult

__all__ = ["FIGURES", "command", "format_summary", "write_plots"]

#: The figures ``--plot DIR`` writes, each as ``<case>_<figure>.png``.
FIGURES = ("top_tension", "angles", "snapshots", "overview")


def format_summary(result: TransientResult, source: str | Path) -> str:
    """The readable summary printed by ``cablebody transient`` (no newline at the end)."""
    summary = result.summary()
    lines = [
        f"{source}: {result.elements} elements, {summary['end_time']:g} s simulated by "
        f"{result.method} ({result.evaluations.get('nfev', 0)} right-hand sides, "
        f"{result.wall_time:.3g} s)",
        f"  final top tension     {significant(summary['final_top_tension']):>12} N   angle "
        f"{summary['final_top_angle']:.5f} rad",
        f"  top tension range     {significant(summary['min_top_tension']):>12} N to "
        f"{significant(summary['max_top_tension'])} N",
        f"  settling time         {significant(summary['settling_time'], 4):>12} s   (within "
        "1 % of the final top tension from then on)",
    ]
    for event in result.slack_events:
        lines.append("  warning: " + event.describe(result.elements, result.case.cable.length))
    return "\n".join(lines)


def write_plots(result: TransientResult, plot: PlotTarget, times=None) -> list[Path]:
    """Write :data:`FIGURES` (``<case>_<figure>.png``); returns the paths."""
    from ..plotting.transient import (
        plot_angles,
        plot_snapshots,
        plot_top_tension,
        plot_transient,
    )

    paths = []
    for name, draw in zip(
        FIGURES[:3],
        (plot_top_tension, plot_angles, lambda r, ax: plot_snapshots(r, ax=ax, times=times)),
        strict=True,
    ):
        figure = new_figure((8, 5))
        draw(result, ax=figure.add_subplot())
        figure.suptitle(plot.stem)
        path = plot.file(name)
        figure.savefig(path, dpi=110)
        paths.append(path)
    path = plot.file(FIGURES[3])
    figure = new_figure((13, 8))
    plot_transient(result, ax=figure, title=plot.stem, times=times)
    figure.savefig(path, dpi=100)
    paths.append(path)
    return paths


def command(
    case_file: CaseFileArgument,
    out: NetcdfOption = None,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot",
            metavar="DIR",
            help="Draw into the folder DIR (created if missing; its parent must exist) "
            "CASE_top_tension.png, CASE_angles.png, CASE_snapshots.png and "
            "CASE_overview.png.",
        ),
    ] = None,
    snapshot: Annotated[
        list[float] | None,
        typer.Option(
            "--snapshot",
            metavar="SECONDS",
            help="A time of a cable-shape snapshot in the plots (repeat; default: seven).",
            show_default=False,
        ),
    ] = None,
    json_output: Annotated[
        bool,
        typer.Option(
            "--json",
            metavar=FLAG,
            help="Print final_top_tension (N), final_top_angle (rad), max_top_tension, "
            "min_top_tension (N) and settling_time (s) as JSON.",
        ),
    ] = False,
    elements: Annotated[
        int | None,
        typer.Option(
            "--elements", min=1, help="Override [simulation] elements.", show_default=False
        ),
    ] = None,
    end_time: Annotated[
        str | None,
        typer.Option(
            "--end-time",
            metavar="TIME",
            help='Override [simulation] end_time ("900 s").',
            show_default=False,
        ),
    ] = None,
    method: Annotated[
        str | None,
        typer.Option(
            "--method",
            help="Override [simulation] method (RK45, DOP853, Radau, LSODA).",
            show_default=False,
        ),
    ] = None,
) -> None:
    """Transient of the towed cable in CASE while the ship changes speed.

    The tow speed of the case may be a profile (constant, linear, parabolic or a table of
    times and speeds); [simulation] sets the number of elements, the end time, the output
    interval, the integrator and its tolerances. The run starts from the steady tow at the
    initial speed. Angles follow the statics: tangent from the horizontal, pointing from
    the free end to the towing point.
    """
    target = check_plot_target(plot, case_file, figures=None)
    check_output_file(out)
    case = load_case_or_fail(case_file)
    from ..transient import transient

    overrides = {
        key: value
        for key, value in (("elements", elements), ("end_time", end_time), ("method", method))
        if value is not None
    }
    if json_output:
        overrides.setdefault("progress", False)
    with one_line_errors(case_file, "transient"):
        result = transient(case, **overrides)
        emit(
            result,
            case_file,
            text=lambda: format_summary(result, case_file),
            json_output=json_output,
            plot=target,
            draw=lambda where: write_plots(result, where, times=snapshot),
            out=out,
        )
