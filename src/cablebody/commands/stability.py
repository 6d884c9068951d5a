"""``cablebody stability CASE``: the stability roots of both families, printed, plotted or
saved; the critical cable length on request."""

from __future__ import annotations

import math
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
)

if TYPE_CHECKING:
    from ..stability.critical import CriticalPoint
    from ..stability.result import FamilyRoots, StabilityResult

__all__ = ["FIGURES", "command", "format_roots", "write_plots"]

FAMILIES = ("longitudinal", "lateral")

#: The figures ``--plot DIR`` writes, each as ``<case>_<family>_<figure>.png`` (the mode
#: shape only when the least-damped root has one).
FIGURES = ("roots", "mode", "real_part_against_length", "locus_over_length")


def _format_family(roots: FamilyRoots) -> list[str]:
    header = (
        f"  {'':3}{'real (1/s)':>13}{'imag (rad/s)':>14}{'freq (Hz)':>11}{'damping':>10}"
        f"{'lambda b/2U':>22}{'t double/half (s)':>19}"
    )
    lines = [header]
    for i, root in enumerate(roots, 1):
        hat = root.lambda_hat
        hat_text = "" if hat is None else f"{hat.real:+.4f}{hat.imag:+.4f}j"
        time = root.time_to_double if root.real > 0 else root.time_to_half
        time_text = "-" if math.isinf(time) else f"{'x2' if root.real > 0 else '/2'} {time:.4g}"
        many = f"  (x{root.multiplicity})" if root.multiplicity > 1 else ""
        lines.append(
            f"  {i:<3}{root.real:13.5g}{root.imag:14.5g}{root.frequency_hz:11.4g}"
            f"{root.damping_ratio:10.4f}{hat_text:>22}{time_text:>19}{many}"
        )
    if not roots.roots:
        lines.append("  (no root in the region)")
    return lines


def format_roots(result: StabilityResult, source, critical: dict | None = None) -> str:
    """The readable table printed by ``cablebody stability`` (no newline at the end)."""
    case = result.case
    model = result.longitudinal.model
    cable = (
        "light-cable model"
        if model == "light-cable"
        else f"cable in {result.segments} segment{'s' if result.segments != 1 else ''}"
    )
    lines = [
        f"{source}: {case.configuration.value} body on {case.cable.length:g} m of cable "
        f"({cable}); roots lambda of exp(lambda t), one of each conjugate pair"
    ]
    for name in FAMILIES:
        roots = result.family(name)
        region = roots.region
        verdict = "stable" if roots.stable else ("UNSTABLE" if roots.complete else "INCOMPLETE")
        lines.append(
            f"{name}: {verdict}; region Re [{region.real[0]:.4g}, {region.real[1]:.4g}], "
            f"Im [{region.imag[0]:.4g}, {region.imag[1]:.4g}] 1/s"
        )
        lines.extend(_format_family(roots))
        for message in roots.messages:
            lines.append(f"  warning: {message}")
        if critical is not None:
            point = critical[name]
            if point.value is None:
                reason = point.messages[-1] if point.messages else "no crossing"
                lines.append(f"  critical length: none in the range searched ({reason})")
            else:
                lines.append(
                    f"  critical length: {point.value:.6g} m, frequency "
                    f"{point.frequency_hz:.4g} Hz"
                    + ("" if point.stable_below else " (not stable at every shorter length)")
                )
    return "\n".join(lines)


def write_plots(
    result: StabilityResult, plot: PlotTarget, critical: dict | None = None
) -> list[Path]:
    """Zero-curve root plots, Fig. 13 (real part against cable length), loci and modes, one
    file each (:data:`FIGURES`); returns the paths."""
    import numpy as np

    from ..plotting.stability import plot_locus, plot_mode, plot_real_part, plot_zero_curves
    from ..stability.locus import root_locus

    written = []

    def save(figure, name):
        path = plot.file(name)
        figure.savefig(path, dpi=110)
        written.append(path)

    for name in FAMILIES:
        roots = result.family(name)
        figure = new_figure((6, 5))
        plot_zero_curves(result.characteristic(name), roots.region, roots.roots,
                         ax=figure.add_subplot(),
                         title=f"{name}: Re F = 0 and Im F = 0 (CR-2021 Figs 18-19)")  # fmt: skip
        save(figure, f"{name}_roots")
        if roots.roots and roots[0].mode is not None:
            figure = new_figure((10, 4))
            plot_mode(roots[0], ax=figure.subplots(1, 2))
            save(figure, f"{name}_mode")
    settings = result.case.stability
    length = result.case.cable.length
    bounds = settings.length_range or (0.1 * length, 5.0 * length)
    lengths = [float(v) for v in np.geomspace(*bounds, 25)]
    locus = root_locus(result.case, "cable.length", lengths, region=result.lateral.region)
    for name in FAMILIES:
        figure = new_figure((6, 6))
        plot_real_part(
            locus,
            name,
            None if critical is None else critical[name],
            ax=figure.subplots(2, 1, sharex=True),
        )
        save(figure, f"{name}_real_part_against_length")
        figure = new_figure((6, 5))
        plot_locus(locus, name, ax=figure.add_subplot())
        save(figure, f"{name}_locus_over_length")
    return written


def command(
    case_file: CaseFileArgument,
    json_output: Annotated[
        bool,
        typer.Option(
            "--json", metavar=FLAG, help="Print the roots as JSON (1/s, Hz) instead of the table."
        ),
    ] = False,
    critical_length: Annotated[
        bool,
        typer.Option(
            "--critical-length",
            metavar=FLAG,
            help="Also find each family's critical cable length (m) and its frequency.",
        ),
    ] = False,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot",
            metavar="DIR",
            help="Draw into the folder DIR (created if missing; its parent must exist), as "
            "CASE_FAMILY_FIGURE.png: the roots (zero curves), the loci and the real part "
            "against cable length (critical length marked) and the mode shapes.",
        ),
    ] = None,
    out: NetcdfOption = None,
) -> None:
    """Stability roots of the towed or tethered body in CASE (DeLaurier's theory).

    Prints, for the longitudinal and the lateral family, every root lambda (perturbations
    ~ exp(lambda t)) found in the region of the complex plane, with frequency, damping
    ratio, DeLaurier's lambda b/(2U) and the time to double or halve; the case needs
    rigid-body data in [body] (inertia, attachment, axis_angle) and [body.derivatives].
    """
    target = check_plot_target(plot, case_file, figures=None)
    check_output_file(out)
    case = load_case_or_fail(case_file)
    from ..stability import stability
    from ..stability.critical import critical_length as find_critical_length

    critical: dict[str, CriticalPoint] | None = None
    with one_line_errors(case_file, "stability"):
        result = stability(case)
        if critical_length:
            critical = {name: find_critical_length(case, family=name) for name in FAMILIES}
        summary = result.summary()
        if critical is not None:
            for name in FAMILIES:
                summary[name].update(critical[name].summary())
        emit(
            result,
            case_file,
            text=lambda: format_roots(result, case_file, critical),
            json_output=json_output,
            plot=target,
            draw=lambda where: write_plots(result, where, critical),
            out=out,
            summary=summary,
        )
