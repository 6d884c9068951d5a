"""``cablebody stability CASE.toml``: the stability roots of both families, printed,
plotted or saved; the critical cable length on request."""

from __future__ import annotations

import math
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import numpy as np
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
    from ..stability.critical import CriticalPoint
    from ..stability.result import FamilyRoots, StabilityResult

__all__ = ["command", "format_roots", "write_plots"]

FAMILIES = ("longitudinal", "lateral")


@contextmanager
def _stability_errors(source):
    from ..stability.errors import StabilityError, StabilityInputError

    try:
        yield
    except StabilityInputError as error:
        fail(f"{source}: {error}", EXIT_BAD_INPUT)
    except StabilityError as error:
        fail(f"{source}: stability failed: {error}", EXIT_ANALYSIS_FAILED)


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


def write_plots(result: StabilityResult, directory: Path, critical: dict | None = None) -> list:
    """Zero-curve root plots, Fig. 13 (real part against cable length), loci and modes."""
    import matplotlib.pyplot as plt

    from ..plotting.stability import plot_locus, plot_mode, plot_real_part, plot_zero_curves
    from ..stability.locus import root_locus
    from ..stability.problem import StabilityProblem

    directory.mkdir(parents=True, exist_ok=True)
    written = []
    problem = StabilityProblem.from_case(result.case, result.equilibrium)

    def save(figure, name):
        path = directory / name
        with writing(path):
            figure.savefig(path, dpi=110, bbox_inches="tight")
        plt.close(figure)
        written.append(path)

    for name in FAMILIES:
        roots = result.family(name)
        figure, ax = plt.subplots(figsize=(6, 5))
        plot_zero_curves(problem.model(name), roots.region, roots.roots, ax=ax,
                         title=f"{name}: Re F = 0 and Im F = 0 (CR-2021 Figs 18-19)")  # fmt: skip
        save(figure, f"{name}_roots.png")
        if roots.roots and roots[0].mode is not None:
            figure, axes = plt.subplots(1, 2, figsize=(10, 4))
            plot_mode(roots[0], axes=axes)
            save(figure, f"{name}_mode.png")
    settings = result.case.stability
    length = result.case.cable.length
    bounds = settings.length_range or (0.1 * length, 5.0 * length)
    lengths = [float(v) for v in np.geomspace(*bounds, 25)]
    locus = root_locus(result.case, "cable.length", lengths, region=result.lateral.region)
    for name in FAMILIES:
        figure, axes = plt.subplots(2, 1, sharex=True, figsize=(6, 6))
        plot_real_part(locus, name, None if critical is None else critical[name], axes=axes)
        save(figure, f"{name}_real_part_against_length.png")
        figure, ax = plt.subplots(figsize=(6, 5))
        plot_locus(locus, name, ax=ax)
        save(figure, f"{name}_locus_over_length.png")
    return written


def command(
    case_file: CaseFileArgument,
    json_output: Annotated[
        bool,
        typer.Option("--json", help="Print the roots as JSON (1/s, Hz) instead of the table."),
    ] = False,
    critical_length: Annotated[
        bool,
        typer.Option(
            "--critical-length",
            help="Also find each family's critical cable length (m) and its frequency.",
        ),
    ] = False,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot",
            metavar="DIR",
            help="Draw the roots (zero curves), loci and the real part against cable "
            "length (critical length marked), and mode shapes into DIR.",
        ),
    ] = None,
    out: NetcdfOption = None,
) -> None:
    """Stability roots of the towed or tethered body in CASE.toml (DeLaurier's theory).

    Prints, for the longitudinal and the lateral family, every root lambda (perturbations
    ~ exp(lambda t)) found in the region of the complex plane, with frequency, damping
    ratio, DeLaurier's lambda b/(2U) and the time to double or halve; the case needs a
    rigid-body data in [body] (inertia, attachment, axis_angle) and [body.derivatives].
    """
    from ..stability import stability
    from ..stability.critical import critical_length as find_critical_length

    case = load_case_or_fail(case_file)
    critical: dict[str, CriticalPoint] | None = None
    with one_line_errors(case_file, "statics"), _stability_errors(case_file):
        result = stability(case)
        if critical_length:
            critical = {name: find_critical_length(case, family=name) for name in FAMILIES}
        if plot is not None:
            write_plots(result, plot, critical)
    if out is not None:
        from ..io.datasets import write_netcdf

        dataset = result.to_dataset()
        dataset.attrs["case_file"] = str(case_file)
        with writing(out):
            write_netcdf(dataset, out)
    if json_output:
        summary = result.summary()
        if critical is not None:
            for name in FAMILIES:
                summary[name].update(critical[name].summary())
        print_json(summary)
    else:
        typer.echo(format_roots(result, case_file, critical))
        for label, path in (("plots", plot), ("dataset", out)):
            if path is not None:
                typer.echo(f"  {label} written to {path}")
