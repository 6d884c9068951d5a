"""``cablebody transient CASE.toml``: the towed cable in the time domain through a manoeuvre."""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from .common import (
    EXIT_ANALYSIS_FAILED,
    EXIT_BAD_INPUT,
    CaseFileArgument,
    NetcdfOption,
    fail,
    load_case_or_fail,
    one_line_errors,
    print_json,
    writing,
)

if TYPE_CHECKING:
    from ..transient.result import TransientResult

__all__ = ["PLOT_FILES", "command", "format_summary", "write_plots"]

#: The files ``--plot DIR`` writes.
PLOT_FILES = ("top_tension.png", "angles.png", "snapshots.png", "overview.png")


def format_summary(result: TransientResult, source: str | Path) -> str:
    """The readable summary printed by ``cablebody transient`` (no newline at the end)."""
    summary = result.summary()
    lines = [
        f"{source}: {result.elements} elements, {summary['end_time']:g} s simulated by "
        f"{result.method} ({result.evaluations.get('nfev', 0)} right-hand sides, "
        f"{result.wall_time:.3g} s)",
        f"  final top tension     {summary['final_top_tension']:12.2f} N   angle "
        f"{summary['final_top_angle']:.5f} rad",
        f"  top tension range     {summary['min_top_tension']:12.2f} N to "
        f"{summary['max_top_tension']:.2f} N",
        f"  settling time         {summary['settling_time']:12.1f} s   (within 1 % of the final "
        "top tension from then on)",
    ]
    for event in result.slack_events:
        lines.append("  warning: " + event.describe(result.elements, result.case.cable.length))
    return "\n".join(lines)


def write_plots(result: TransientResult, directory: Path, title: str, times=None) -> list[Path]:
    """Write :data:`PLOT_FILES` into ``directory`` (created); returns the paths."""
    from matplotlib.figure import Figure

    from ..plotting.transient import (
        plot_angles,
        plot_snapshots,
        plot_top_tension,
        transient_figure,
    )

    directory.mkdir(parents=True, exist_ok=True)
    paths = []
    for name, draw in zip(
        PLOT_FILES[:3],
        (plot_top_tension, plot_angles, lambda r, ax: plot_snapshots(r, ax=ax, times=times)),
        strict=True,
    ):
        figure = Figure(figsize=(8, 5), layout="constrained")
        draw(result, ax=figure.add_subplot())
        figure.suptitle(title)
        path = directory / name
        figure.savefig(path, dpi=110)
        paths.append(path)
    path = directory / PLOT_FILES[3]
    transient_figure(result, title=title, times=times).savefig(path, dpi=100)
    paths.append(path)
    return paths


@contextmanager
def _transient_errors(source: Path) -> Iterator[None]:
    from ..transient.errors import TransientError

    try:
        yield
    except TransientError as error:
        fail(f"{source}: transient failed: {error}", EXIT_ANALYSIS_FAILED)
    except ValueError as error:  # a towed case is needed, a bad initial state
        fail(f"{source}: {error}", EXIT_BAD_INPUT)


def command(
    case_file: CaseFileArgument,
    out: NetcdfOption = None,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot",
            metavar="DIR",
            help="Write top_tension.png, angles.png, snapshots.png and overview.png here.",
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
    """Transient of the towed cable in CASE.toml while the ship changes speed.

    The tow speed of the case may be a profile (constant, linear, parabolic or a table of
    times and speeds); [simulation] sets the number of elements, the end time, the output
    interval, the integrator and its tolerances. The run starts from the steady tow at the
    initial speed. Angles follow the statics: tangent from the horizontal, pointing from
    the free end to the towing point.
    """
    from ..transient import transient

    case = load_case_or_fail(case_file)
    overrides = {
        key: value
        for key, value in (("elements", elements), ("end_time", end_time), ("method", method))
        if value is not None
    }
    if json_output:
        overrides.setdefault("progress", False)
    with one_line_errors(case_file, analysis="transient"), _transient_errors(case_file):
        result = transient(case, **overrides)
    if plot is not None:
        with writing(plot):
            write_plots(result, plot, title=str(case_file), times=snapshot)
    if out is not None:
        from ..io.datasets import write_netcdf

        dataset = result.to_dataset()
        dataset.attrs["case_file"] = str(case_file)
        with writing(out):
            write_netcdf(dataset, out)
    if json_output:
        summary = result.summary()
        print_json(summary)
    else:
        typer.echo(format_summary(result, case_file))
        for label, path in (("plots", plot), ("dataset", out)):
            if path is not None:
                typer.echo(f"  {label} written to {path}")
