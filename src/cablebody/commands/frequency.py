"""``cablebody frequency CASE.toml``: Breslin's force operators (and a buoy's RAOs)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import numpy as np
import typer

from .common import (
    EXIT_ANALYSIS_FAILED,
    CaseFileArgument,
    NetcdfOption,
    fail,
    load_case_or_fail,
    one_line_errors,
    print_json,
    writing,
)

if TYPE_CHECKING:
    from ..frequency.result import FrequencyResult

__all__ = ["command", "format_summary"]


def format_summary(result: FrequencyResult, source: str | Path) -> str:
    """The readable summary printed by ``cablebody frequency`` (no newline at the end)."""
    omega = result.omega
    operators = result.velocity_operators
    static = -result.cable.static_impedance
    lines = [
        f"{source}: force operators of the {result.case.cable.length:g} m cable at "
        f"{omega.size} frequencies, {omega[0]:.4g} to {omega[-1]:.4g} rad/s "
        f"(drag linearisation: {result.drag})",
        f"  top tension {result.equilibrium.top_tension:.6g} N, angle "
        f"{result.equilibrium.top_angle:.5f} rad; quasi-static stiffness (N/m): "
        f"[[{static[0, 0]:.6g}, {static[0, 1]:.6g}], [{static[1, 0]:.6g}, {static[1, 1]:.6g}]]",
        "  omega (rad/s)   |dX/dxdot|   |dX/dzdot|   |dZ/dxdot|   |dZ/dzdot|  (N s/m)",
    ]
    shown = np.unique(np.linspace(0, omega.size - 1, min(omega.size, 8)).round().astype(int))
    for i in shown:
        values = "".join(f"{abs(v):13.5g}" for v in operators[i].ravel())
        lines.append(f"  {omega[i]:13.5g}{values}")
    if result.buoy is not None:
        natural = ", ".join(f"{w:.5g}" for w in result.natural_frequencies)
        lines.append(
            f"  buoy: coupled natural frequencies {natural} rad/s; uncoupled heave "
            f"{result.heave_natural_frequency:.5g} rad/s (Breslin eq. 90)"
        )
        peak = np.argmax(np.abs(result.buoy.rao[:, 1]))
        lines.append(
            f"  largest heave RAO {abs(result.buoy.rao[peak, 1]):.4g} m/m at "
            f"{omega[peak]:.4g} rad/s"
        )
    return "\n".join(lines)


def command(
    case_file: CaseFileArgument,
    json_output: Annotated[
        bool,
        typer.Option(
            "--json",
            help="Print {'frequencies': [...]}: omega (rad/s) and dX_dxdot, dX_dzdot, "
            "dZ_dxdot, dZ_dzdot as {real, imag} in N s/m (force on the top support by the "
            "cable per unit top velocity), and the RAOs with a [buoy].",
        ),
    ] = False,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot",
            metavar="DIR",
            help="Draw the force operators, the normalised spring rates (Breslin Fig. 2) "
            "and the RAOs into DIR.",
        ),
    ] = None,
    out: NetcdfOption = None,
) -> None:
    """Frequency response of the cable in CASE.toml (its [frequency] section): Breslin's
    force operators and, with a [buoy], the buoy's RAOs and natural frequencies."""
    from ..frequency import frequency
    from ..linear.errors import LinearisationError

    case = load_case_or_fail(case_file)
    with one_line_errors(case_file, analysis="frequency response"):
        try:
            result = frequency(case)
        except LinearisationError as error:
            fail(f"{case_file}: frequency response failed: {error}", EXIT_ANALYSIS_FAILED)
    if plot is not None:
        from ..plotting.frequency import frequency_figures

        with writing(plot):
            frequency_figures(result, directory=plot)
    if out is not None:
        from ..io.datasets import write_netcdf

        dataset = result.to_dataset()
        dataset.attrs["case_file"] = str(case_file)
        with writing(out):
            write_netcdf(dataset, out)
    if json_output:
        print_json(result.summary())
    else:
        typer.echo(format_summary(result, case_file))
        for label, path in (("figures", plot), ("dataset", out)):
            if path is not None:
                typer.echo(f"  {label} written to {path}")
