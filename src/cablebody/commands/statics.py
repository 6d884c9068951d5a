"""``cablebody statics CASE.toml``: the equilibrium of one case, printed, plotted or saved."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from ..plotting.statics import end_names
from .common import (
    CaseFileArgument,
    NetcdfOption,
    load_case_or_fail,
    one_line_errors,
    print_json,
    writing,
)

if TYPE_CHECKING:
    from ..statics.result import StaticsResult

__all__ = ["command", "format_summary"]


def format_summary(result: StaticsResult, source: str | Path) -> str:
    """The readable summary printed by ``cablebody statics`` (several lines, no newline at end).

    Parameters
    ----------
    result : StaticsResult
    source : str or Path
        The case file, shown on the first line.
    """
    top_name, bottom_name = end_names(result)
    iterations = "no iteration" if result.iterations == 0 else f"{result.iterations} iterations"
    width = 22

    def end(label: str, tension: float, angle: float) -> str:
        return (
            f"  {label:<{width}}{tension:14.2f} N   angle {angle:8.5f} rad "
            f"({math.degrees(angle):8.3f} deg)"
        )

    def length(label: str, value: float, note: str = "") -> str:
        return f"  {label:<{width}}{value:14.3f} m   {note}".rstrip()

    lines = [
        f"{source}: {result.configuration.value} cable of {result.case.cable.length:g} m, "
        f"solved by {result.solver} ({iterations}, residual {result.residual:.2g} m)",
        end(f"top ({top_name})", result.top_tension, result.top_angle),
        end(f"bottom ({bottom_name})", result.bottom_tension, result.bottom_angle),
        length("layback", result.layback, "(x top - x bottom)"),
        length("depth", result.depth, "(z top - z bottom)"),
    ]
    if result.case.seabed is not None:
        lines.append(length("length on seabed", result.length_on_seabed))
    return "\n".join(lines)


def command(
    case_file: CaseFileArgument,
    json_output: Annotated[
        bool,
        typer.Option(
            "--json", help="Print the end values as JSON (SI: N, rad, m) instead of the summary."
        ),
    ] = False,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot",
            metavar="FILE.png",
            help="Draw the shape coloured by tension, and tension and angle along the cable.",
        ),
    ] = None,
    out: NetcdfOption = None,
) -> None:
    """Equilibrium shape and tension of the cable in CASE.toml.

    Prints the configuration, the tensions and angles at both ends, the layback, the depth
    (and the length on the seabed when the case has [seabed]) and how it was solved. Top is
    the towing point, fairlead or tethered body; bottom the free end, towed body or anchor;
    angles are those of the tangent from the horizontal, pointing from bottom to top.
    """
    from ..statics import statics

    case = load_case_or_fail(case_file)
    with one_line_errors(case_file):
        result = statics(case)
    if plot is not None:
        from ..plotting.statics import statics_figure

        with writing(plot):
            statics_figure(result, title=str(case_file)).savefig(plot, dpi=120)
    if out is not None:
        from ..io.datasets import statics_dataset, write_netcdf

        dataset = statics_dataset(result)
        dataset.attrs["case_file"] = str(case_file)
        with writing(out):
            write_netcdf(dataset, out)
    if json_output:
        print_json(result.summary())
    else:
        typer.echo(format_summary(result, case_file))
        for label, path in (("plot", plot), ("dataset", out)):
            if path is not None:
                typer.echo(f"  {label} written to {path}")
