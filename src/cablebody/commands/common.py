"""What every command shares: exit codes, one-line errors on stderr, JSON on stdout.

A command parses its arguments, calls a verb and prints. Anything the user can fix (the
case file, an option, an output path) ends the command with one line on stderr and exit
code 2; an analysis that finds no answer (``StaticsError``) with one line and exit code 1.
A defect of cablebody itself is not caught here: its traceback is what a bug report needs.
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated, Any, NoReturn

import typer

from ..case import Case, CaseError, load_case

__all__ = [
    "EXIT_ANALYSIS_FAILED",
    "EXIT_BAD_INPUT",
    "EXIT_CODES_HELP",
    "CaseFileArgument",
    "NetcdfOption",
    "fail",
    "load_case_or_fail",
    "one_line_errors",
    "print_json",
    "writing",
]

#: The case-file argument every analysis command takes.
CaseFileArgument = Annotated[
    Path, typer.Argument(metavar="CASE.toml", help="The case file (TOML).", show_default=False)
]
#: ``--out FILE.nc``: the result as a NetCDF Dataset.
NetcdfOption = Annotated[
    Path | None,
    typer.Option("--out", metavar="FILE.nc", help="Save the result as a NetCDF Dataset."),
]


#: The analysis ran but found no answer (no equilibrium, slack cable, no convergence).
EXIT_ANALYSIS_FAILED = 1
#: The input is wrong: case file, option or output path (also click's usage errors).
EXIT_BAD_INPUT = 2

EXIT_CODES_HELP = (
    "Exit codes: 0 success; 1 the analysis found no answer (e.g. no equilibrium), with the "
    "reason on one line; 2 bad input (case file, option, output path), with one line naming "
    "the file, the field and what was expected."
)


def fail(message: str, code: int) -> NoReturn:
    """Print ``error: message`` as one line on stderr and end the command with ``code``."""
    typer.echo(f"error: {' '.join(str(message).split())}", err=True)
    raise typer.Exit(code)


def load_case_or_fail(path: Path) -> Case:
    """Read a case file; a :class:`CaseError` ends the command with its message, code 2."""
    try:
        return load_case(path)
    except CaseError as error:
        fail(str(error), EXIT_BAD_INPUT)


@contextmanager
def one_line_errors(source: Path | str, analysis: str = "statics") -> Iterator[None]:
    """Turn the errors a user can meet while an analysis runs into one line and an exit code.

    Parameters
    ----------
    source : Path or str
        The case file, named at the start of the message.
    analysis : str
        What was running, for the message (``"statics"``).
    """
    from ..statics.errors import StaticsError

    try:
        yield
    except CaseError as error:
        fail(str(error), EXIT_BAD_INPUT)
    except StaticsError as error:
        fail(f"{source}: {analysis} failed: {error}", EXIT_ANALYSIS_FAILED)


@contextmanager
def writing(path: Path) -> Iterator[Path]:
    """Write an output file; an :class:`OSError` ends the command with one line, code 2."""
    try:
        yield path
    except OSError as error:
        fail(f"{path}: cannot write the file ({error.strerror or error})", EXIT_BAD_INPUT)


def _finite_or_none(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {key: _finite_or_none(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_finite_or_none(item) for item in value]
    return value


def print_json(data: dict[str, Any]) -> None:
    """Print a JSON object on stdout (SI values; a non-finite number becomes ``null``)."""
    typer.echo(json.dumps(_finite_or_none(data), indent=2))
