"""``cablebody sensitivity CASE -p PATH ...``: derivatives of an analysis's outputs with
respect to case parameters."""

from __future__ import annotations

from typing import TYPE_CHECKING, Annotated

import numpy as np
import typer

from .common import (
    FLAG,
    CaseFileArgument,
    NetcdfOption,
    check_output_file,
    emit,
    load_case_or_fail,
    one_line_errors,
    significant,
)

if TYPE_CHECKING:
    from ..sensitivity import SensitivityResult

__all__ = ["command", "format_summary"]

#: Entries of an array output shown in the text summary (all of them in --json).
SHOWN = 6


def _entry(value) -> str:
    value = complex(value)
    if value.imag == 0:
        return significant(value.real, 5)
    return f"{significant(value.real, 5)}{value.imag:+.5g}j"


def format_summary(result: SensitivityResult, source) -> str:
    """The readable table printed by ``cablebody sensitivity`` (no newline at the end)."""
    lines = [
        f"{source}: sensitivity of the {result.of} (central differences, Richardson; "
        "SI units per SI unit of the parameter)"
    ]
    for k, (path, value) in enumerate(zip(result.parameters, result.values, strict=True)):
        lines.append(f"  d/d {path} (at {significant(value)})")
        for name, derivative in result.derivative.items():
            values = np.ravel(derivative[k])
            errors = np.ravel(result.error[name][k])
            nominal = np.ravel(result.nominal[name])
            if values.size == 1:
                lines.append(
                    f"    {name:<28}{_entry(values[0]):>26}   (error {errors[0]:.2g}; value "
                    f"{_entry(nominal[0])})"
                )
                continue
            shown = ", ".join(_entry(v) for v in values[:SHOWN])
            more = f", ... ({values.size} in all: --json)" if values.size > SHOWN else ""
            lines.append(f"    {name:<28}{shown}{more}   (largest error {errors.max():.2g})")
    return "\n".join(lines)


def command(
    case_file: CaseFileArgument,
    parameter: Annotated[
        list[str],
        typer.Option(
            "--parameter",
            "-p",
            metavar="PATH",
            help="A numeric case field by its dotted path (repeat for several): "
            "tow.speed, cable.length, body.derivatives.C_n_p, cable.sections.1.length ...",
        ),
    ],
    of: Annotated[
        str,
        typer.Option(
            "--of",
            metavar="ANALYSIS",
            help="statics (the summary's numbers), stability (every root, followed), "
            "frequency (force operators, RAOs), critical_length or critical_speed.",
        ),
    ] = "statics",
    step: Annotated[
        float,
        typer.Option("--step", metavar="FRACTION", help="First step, relative to the parameter."),
    ] = 1e-2,
    json_output: Annotated[
        bool, typer.Option("--json", metavar=FLAG, help="Print the derivatives as JSON (SI).")
    ] = False,
    out: NetcdfOption = None,
) -> None:
    """Derivatives of CASE's outputs with respect to its parameters.

    Central differences at three halving steps, extrapolated by Richardson's method, with
    an error estimate; the stability roots are each followed from their nominal value.
    """
    check_output_file(out)
    case = load_case_or_fail(case_file)
    from ..sensitivity import sensitivity

    with one_line_errors(case_file, "sensitivity"):
        result = sensitivity(case, parameter, of=of, step=step)
        emit(
            result,
            case_file,
            text=lambda: format_summary(result, case_file),
            json_output=json_output,
            out=out,
            summary=result.summary(),
        )
