"""``cablebody frequency CASE``: Breslin's force operators (and a buoy's RAOs)."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from .common import (
    EXIT_BAD_INPUT,
    FLAG,
    CaseFileArgument,
    NetcdfOption,
    PlotTarget,
    check_output_file,
    check_plot_target,
    emit,
    fail,
    load_case_or_fail,
    new_figure,
    one_line_errors,
    significant,
)

if TYPE_CHECKING:
    from ..frequency.result import FrequencyResult
    from ..frequency.sea import SeaStateResponse
    from ..frequency.towed import TowedResponse
    from ..system.impedance import SystemImpedance

__all__ = ["command", "format_summary", "write_plots"]


def format_summary(result: FrequencyResult | TowedResponse, source: str | Path) -> str:
    """The readable summary printed by ``cablebody frequency`` (no newline at the end)."""
    import numpy as np

    from ..frequency.towed import TowedResponse
    from ..system.impedance import SystemImpedance

    if isinstance(result, TowedResponse):
        return _towed_summary(result, source)
    if isinstance(result, SystemImpedance):
        return _system_summary(result, source)

    omega = result.omega
    operators = result.velocity_operators
    static = -result.cable.static_impedance
    lines = [
        f"{source}: force operators of the {result.case.cable.length:g} m cable at "
        f"{omega.size} frequencies, {omega[0]:.4g} to {omega[-1]:.4g} rad/s "
        f"(drag linearisation: {result.describe_drag()})",
        f"  top tension {result.equilibrium.top_tension:.6g} N, angle "
        f"{result.equilibrium.top_angle:.5f} rad; quasi-static stiffness (N/m): "
        f"[[{static[0, 0]:.6g}, {static[0, 1]:.6g}], [{static[1, 0]:.6g}, {static[1, 1]:.6g}]]",
        "  quasi-static stiffness within 5 % of the dynamic operator up to "
        f"{result.quasi_static_band(0.05).describe()} (within 1 %: "
        f"{result.quasi_static_band(0.01).describe()})",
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
    if result.sea is not None:
        lines.extend(_sea_lines(result.sea))
    return "\n".join(lines)


def _system_summary(result: SystemImpedance, source: str | Path) -> str:
    """The mooring's dynamic stiffness at each body: its diagonal at a few frequencies."""
    import numpy as np

    from ..system.model import DOF_NAMES

    omega = result.omega
    lines = [
        f"{source}: mooring impedance at {len(result.bodies)} "
        f"bod{'y' if len(result.bodies) == 1 else 'ies'}, {omega.size} frequencies, "
        f"{omega[0]:.4g} to {omega[-1]:.4g} rad/s (drag linearisation: {result.drag}"
        + (f", {result.amplitude:g} m" if result.amplitude is not None else "")
        + ")"
    ]
    shown = np.unique(np.linspace(0, omega.size - 1, min(omega.size, 6)).round().astype(int))
    for body in result.bodies:
        static = np.diag(result.static_stiffness[body])
        lines.append(
            f"  body {body!r}: static stiffness diagonal (SI) "
            + ", ".join(f"{d} {v:.4g}" for d, v in zip(DOF_NAMES, static, strict=True))
        )
        lines.append("    omega (rad/s)  " + "".join(f"{'K_' + d:>22}" for d in DOF_NAMES[:3]))
        k = result.dynamic_stiffness[body]
        for i in shown:
            values = "".join(f"{k[i, j, j].real:11.4g}{k[i, j, j].imag:+10.3g}j" for j in range(3))
            lines.append(f"    {omega[i]:13.5g}  {values}")
    return "\n".join(lines)


def _towed_summary(result: TowedResponse, source: str | Path) -> str:
    """The towed system's transfer functions from the towing point's surge, heave and
    sway."""
    import numpy as np

    omega = result.omega
    lines = [
        f"{source}: towed system driven by the towing point, {omega.size} frequencies, "
        f"{omega[0]:.4g} to {omega[-1]:.4g} rad/s (amplitudes per metre of surge / heave)",
        "  omega (rad/s)  body heave/x  body heave/z   top T/x (N/m)   top T/z (N/m)  body sway/y",
    ]
    shown = np.unique(np.linspace(0, omega.size - 1, min(omega.size, 8)).round().astype(int))
    for i in shown:
        lines.append(
            f"  {omega[i]:13.5g}{abs(result.body_motion[i, 1, 0]):14.5g}"
            f"{abs(result.body_motion[i, 1, 1]):14.5g}{abs(result.top_tension[i, 0]):16.5g}"
            f"{abs(result.top_tension[i, 1]):16.5g}{abs(result.lateral_motion[i, 0]):13.5g}"
        )
    if result.sea is not None:
        lines.extend(_sea_lines(result.sea))
    return "\n".join(lines)


def _sea_lines(sea: SeaStateResponse) -> list[str]:
    """The sea-state block of the summary: one line per response."""
    from ..frequency.sea import UNITS

    spectrum = sea.spectrum
    lines = [
        f"  sea state: {spectrum.spectrum}, Hs {spectrum.significant_height:.4g} m, Tp "
        f"{2 * math.pi / spectrum.peak_frequency:.4g} s, "
        f"{spectrum.duration / 3600:.3g} h (narrow-band statistics)",
        "    response       significant  most probable max   Tz (s)",
    ]
    for name, stats in sea.statistics.items():
        unit = UNITS[name]
        lines.append(
            f"    {name:<13}{significant(stats.significant):>12} {unit:<3}"
            f"{significant(stats.most_probable_maximum):>14} {unit:<3}"
            f"{stats.zero_crossing_period:9.4g}"
        )
    lines.append(
        f"    most probable largest top tension {significant(sea.most_probable_max_tension)} N"
    )
    return lines


def write_plots(result: FrequencyResult, plot: PlotTarget) -> list[Path]:
    """The force operators, the normalised spring rates (Breslin Fig. 2) and, with a buoy,
    the RAOs, one file each (``<case>_<kind>.png``); returns the paths."""
    from ..frequency.towed import TowedResponse
    from ..plotting.frequency import frequency_plot_kinds
    from ..system.impedance import SystemImpedance

    if isinstance(result, SystemImpedance):  # a system: one figure per body
        paths = []
        for body in result.bodies:
            figure = new_figure((7, 5))
            result.plot(ax=figure.add_subplot(), body=body)
            path = plot.file(f"impedance_{body}")
            figure.savefig(path, dpi=110)
            paths.append(path)
        return paths
    if isinstance(result, TowedResponse):  # a towed system: one figure
        figure = new_figure((7, 5))
        result.plot(ax=figure)
        path = plot.file("towed_response")
        figure.savefig(path, dpi=110)
        return [path]
    written = []
    for kind in frequency_plot_kinds(result):
        figure = new_figure((7, 6))
        result.plot(ax=figure, kind=kind, title=plot.stem)
        path = plot.file(kind)
        figure.savefig(path, dpi=110)
        written.append(path)
    return written


def command(
    case_file: CaseFileArgument,
    json_output: Annotated[
        bool,
        typer.Option(
            "--json",
            metavar=FLAG,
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
            help="Draw into the folder DIR (created if missing; its parent must exist), as "
            "CASE_force_operators.png, CASE_spring_rates.png (Breslin Fig. 2) and, with a "
            "[buoy], CASE_raos.png.",
        ),
    ] = None,
    out: NetcdfOption = None,
) -> None:
    """Frequency response of the cable in CASE (its [frequency] section): Breslin's
    force operators and, with a [buoy], the buoy's RAOs and natural frequencies; for a
    towed case, the transfer functions from the towing point's surge and heave; for a
    system, the mooring's 6x6 impedance at each body."""
    target = check_plot_target(plot, case_file, figures=None)
    check_output_file(out)
    case = load_case_or_fail(case_file)
    if case.frequency is None:
        fail(
            f"{case_file}: frequency: the case has no [frequency] section; add one with "
            'the frequencies, e.g. range = ["0.01 rad/s", "10 rad/s"] and count = 100, or '
            'values = ["0.5 rad/s", "1 rad/s"]',
            EXIT_BAD_INPUT,
        )
    from ..frequency import frequency

    with one_line_errors(case_file, "frequency response"):
        result = frequency(case)
        emit(
            result,
            case_file,
            text=lambda: format_summary(result, case_file),
            json_output=json_output,
            plot=target,
            draw=lambda where: write_plots(result, where),
            out=out,
        )
