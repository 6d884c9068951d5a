"""What every command shares: exit codes, one-line errors and warnings on stderr, the
checks of output paths before any work, and one way to finish (:func:`emit`).

A command parses its arguments, checks where it will write, calls a verb and prints. Anything
the user can fix (the case file, an option, an output path) ends the command with one line
on stderr and exit code 2 (:class:`~cablebody.errors.InputError`); an analysis that finds
no answer (:class:`~cablebody.errors.NoAnswerError`, :class:`~cablebody.errors.NumericalError`)
with one line and exit code 1. A defect of cablebody itself is not caught here: its
traceback is what a bug report needs.

This module imports only typer and the standard library, so that ``cablebody --help``
starts fast: numpy, pint, pydantic, xarray and matplotlib load inside the commands.
"""

from __future__ import annotations

import json
import math
import tempfile
import warnings
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any, NoReturn

import typer

from ..errors import (
    InputError,
    LinearisationError,
    NoAnswerError,
    NumericalError,
    StabilityError,
    StaticsError,
    TransientError,
)

if TYPE_CHECKING:
    from ..case import Case

__all__ = [
    "EXIT_ANALYSIS_FAILED",
    "EXIT_BAD_INPUT",
    "EXIT_CODES_HELP",
    "FLAG",
    "CaseFileArgument",
    "NetcdfOption",
    "PlotTarget",
    "case_name",
    "check_output_file",
    "check_plot_target",
    "emit",
    "fail",
    "load_case_or_fail",
    "new_figure",
    "one_line_errors",
    "print_json",
    "significant",
    "writing",
]

#: ``metavar`` of an on/off flag: no ``<bool>`` in the help.
FLAG = ""

#: The case argument every analysis command takes: a file, or an example's name.
CaseFileArgument = Annotated[
    Path,
    typer.Argument(
        metavar="CASE",
        help="The case file (TOML), or the name of an example case such as "
        "hopland_HA_0.566 (see: cablebody examples --list).",
        show_default=False,
    ),
]
#: ``--out FILE.nc``: the result as a NetCDF Dataset.
NetcdfOption = Annotated[
    Path | None,
    typer.Option(
        "--out",
        metavar="FILE.nc",
        help="Save the result as a NetCDF Dataset (its folder must exist).",
    ),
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

#: How ``--plot`` reads its value, for the help of every command.
PLOT_HELP = (
    "A folder (created if missing; its parent must exist) receives CASE_FIGURE.png files; "
    "a file name with a figure suffix (.png, .pdf, .svg, ...) is the figure itself"
)


def fail(message: str, code: int) -> NoReturn:
    """Print ``error: message`` as one line on stderr and end the command with ``code``."""
    typer.echo(f"error: {' '.join(str(message).split())}", err=True)
    raise typer.Exit(code)


def _with_source(source: Path | str, message: str) -> str:
    text = str(message)
    return text if text.startswith(str(source)) else f"{source}: {text}"


def significant(value: float, digits: int = 6) -> str:
    """``value`` to ``digits`` significant digits: fixed notation from 1e-4 to 1e9, else
    scientific (``4840.76``, ``0.000123457``, ``1.00000e+300``), never hundreds of digits."""
    value = float(value)
    if not math.isfinite(value):
        return str(value)
    magnitude = abs(value)
    if magnitude == 0.0:
        return "0"
    if 1e-4 <= magnitude < 1e9:
        decimals = max(0, digits - 1 - math.floor(math.log10(magnitude)))
        return f"{value:.{decimals}f}"
    return f"{value:.{digits - 1}e}"


# ----------------------------------------------------------------------------- input
def load_case_or_fail(path: Path) -> Case:
    """Read a case file, or an example case by its name; bad input ends the command with
    one line, code 2 (a missing file also says how to list the example names)."""
    from ..case import load_case

    with one_line_warnings(path):
        try:
            return load_case(path)
        except InputError as error:
            message = str(error)
            if not Path(path).exists() and "cannot read" in message:
                message += "; nor is it the name of an example case (cablebody examples --list)"
            fail(message, EXIT_BAD_INPUT)


@contextmanager
def one_line_warnings(source: Path | str) -> Iterator[None]:
    """Show each warning as ``warning: SOURCE: message``, one line on stderr (not Python's
    ``file:line: Category`` form with a source line)."""

    def show(message, category, filename, lineno, file=None, line=None):
        text = " ".join(str(message).split())
        typer.echo(f"warning: {_with_source(source, text)}", err=True)

    with warnings.catch_warnings():
        warnings.showwarning = show
        yield


#: The error class of each analysis, for the word in "<analysis> failed" (a
#: SlackCableError is a StaticsError and a TransientError: in a transient, it is the run's).
_ANALYSIS_ERRORS = {
    "transient": TransientError,
    "stability": StabilityError,
    "frequency response": LinearisationError,
}


@contextmanager
def one_line_errors(source: Path | str, analysis: str = "statics") -> Iterator[None]:
    """Turn the errors a user can meet while an analysis runs into one line and an exit code,
    and its warnings into one line each.

    Parameters
    ----------
    source : Path or str
        The case file, named at the start of the message.
    analysis : str
        What was running, for the message (``"stability"``); a
        :class:`~cablebody.errors.StaticsError` that is not also this analysis's own error
        says ``statics failed``.
    """
    with one_line_warnings(source):
        try:
            yield
        except InputError as error:
            fail(_with_source(source, str(error)), EXIT_BAD_INPUT)
        except (NoAnswerError, NumericalError) as error:
            own = _ANALYSIS_ERRORS.get(analysis)
            statics_only = isinstance(error, StaticsError) and not (
                own is not None and isinstance(error, own)
            )
            what = "statics" if statics_only else analysis
            fail(f"{source}: {what} failed: {error}", EXIT_ANALYSIS_FAILED)


# ----------------------------------------------------------------------------- outputs
@contextmanager
def writing(path: Path) -> Iterator[Path]:
    """Write an output file; an :class:`OSError` ends the command with one line, code 2."""
    try:
        yield path
    except OSError as error:
        fail(f"{path}: cannot write the file ({error.strerror or error})", EXIT_BAD_INPUT)


def _writable_folder(folder: Path) -> str | None:
    """Why files cannot be created in ``folder`` (None: they can). Tried for real, as
    ``os.access`` says yes to root even on a read-only file system."""
    if not folder.exists():
        return f"there is no folder {folder}"
    if not folder.is_dir():
        return f"{folder} is not a folder"
    try:
        with tempfile.TemporaryFile(dir=folder):
            pass
    except OSError as error:
        return f"cannot create files in {folder}: {error.strerror or error}"
    return None


def check_output_file(path: Path | None, option: str = "--out") -> None:
    """Before any work: ``path`` can be written (its folder exists and is writable; it is
    not a folder). Exit code 2 with one line otherwise."""
    if path is None:
        return
    if path.is_dir():
        fail(f"{option} {path}: cannot write the file (it is a folder)", EXIT_BAD_INPUT)
    problem = _writable_folder(path.parent)
    if problem is not None:
        fail(f"{option} {path}: cannot write the file ({problem})", EXIT_BAD_INPUT)


def check_output_folder(path: Path | None, option: str) -> None:
    """Before any work: ``path`` is a writable folder, or one that can be created in a
    writable folder that exists. Exit code 2 with one line otherwise."""
    if path is None:
        return
    if path.exists() and not path.is_dir():
        fail(f"{option} {path}: not a folder", EXIT_BAD_INPUT)
    folder = path if path.exists() else path.parent
    problem = _writable_folder(folder)
    if problem is not None:
        fail(f"{option} {path}: cannot write there ({problem})", EXIT_BAD_INPUT)


def figure_formats() -> dict[str, str]:
    """The file formats matplotlib can save, by suffix (without importing pyplot)."""
    from matplotlib.backend_bases import FigureCanvasBase

    return FigureCanvasBase.get_supported_filetypes()


@dataclass(frozen=True)
class PlotTarget:
    """Where ``--plot`` puts the figures: one file, or a folder of ``<case>_<figure>.png``.

    Attributes
    ----------
    path : Path
        The file or the folder.
    is_file : bool
    stem : str
        The case's name, the start of each file name in a folder.
    """

    path: Path
    is_file: bool
    stem: str

    def file(self, figure: str) -> Path:
        """The file of one figure (the folder is created on first use)."""
        if self.is_file:
            return self.path
        self.path.mkdir(exist_ok=True)
        return self.path / f"{self.stem}_{figure}.png"


def case_name(source: Path | str) -> str:
    """The name of a case (or sweep) file: its file name without ``.toml``
    (``hopland_HA_0.566``, not ``hopland_HA_0``)."""
    return Path(source).name.removesuffix(".toml")


def check_plot_target(
    path: Path | None, source: Path | str, figures: int | None = 1
) -> PlotTarget | None:
    """Before any work: read ``--plot``, check its format and that it can be written.

    A path with a suffix that is not an existing folder is a file: its suffix must be a
    format matplotlib saves, and only a command that draws one figure takes a file. Else it
    is a folder (created when the figures are written; its parent must exist).

    Parameters
    ----------
    path : Path or None
        The value of ``--plot``.
    source : Path or str
        The case (or sweep) file; its stem starts the names of the files in a folder.
    figures : int or None
        How many figures the command draws (None: several).
    """
    if path is None:
        return None
    stem = case_name(source)
    if path.suffix and not path.is_dir():
        suffix = path.suffix.lstrip(".").lower()
        formats = figure_formats()
        if suffix not in formats:
            fail(
                f"--plot {path}: unknown figure format {suffix!r} (matplotlib saves "
                f"{', '.join(sorted(formats))}); or give a folder",
                EXIT_BAD_INPUT,
            )
        if figures != 1:
            fail(
                f"--plot {path}: this command draws several figures; give a folder (they "
                f"are written as {stem}_FIGURE.png)",
                EXIT_BAD_INPUT,
            )
        check_output_file(path, "--plot")
        return PlotTarget(path, True, stem)
    check_output_folder(path, "--plot")
    return PlotTarget(path, False, stem)


def new_figure(figsize: tuple[float, float]):
    """A matplotlib Figure made without pyplot (no GUI backend, nothing to close)."""
    from matplotlib.figure import Figure

    return Figure(figsize=figsize, layout="constrained")


def write_dataset(dataset, source: Path | str, out: Path, attribute: str = "case_file") -> None:
    """Write ``dataset`` as NetCDF to ``out``, recording ``source`` in its attrs."""
    from ..io import write_netcdf

    dataset.attrs[attribute] = str(source)
    with writing(out):
        write_netcdf(dataset, out)


def emit(
    result: Any,
    source: Path | str,
    *,
    text: Callable[[], str],
    json_output: bool,
    plot: PlotTarget | None = None,
    draw: Callable[[PlotTarget], Sequence[Path]] | None = None,
    out: Path | None = None,
    summary: dict[str, Any] | None = None,
) -> None:
    """The end of every analysis command: figures, the Dataset, then the summary.

    Parameters
    ----------
    result
        The analysis result (``to_dataset()`` and ``summary()``).
    source : Path or str
        The case file, recorded in the Dataset.
    text : callable
        The readable summary (called only without ``--json``).
    json_output : bool
        Print ``summary`` (default ``result.summary()``) as JSON instead of ``text()``;
        the files written are then listed on stderr, so stdout stays JSON.
    plot : PlotTarget, optional
    draw : callable, optional
        ``draw(plot)`` writes the figures and returns their paths.
    out : Path, optional
        The NetCDF file.
    """
    written: list[tuple[str, Path]] = []
    if plot is not None and draw is not None:
        with writing(plot.path):
            written += [("plot", path) for path in draw(plot)]
    if out is not None:
        write_dataset(result.to_dataset(), source, out)
        written.append(("dataset", out))
    if json_output:
        print_json(result.summary() if summary is None else summary)
        for label, path in written:
            typer.echo(f"{label} written to {path}", err=True)
    else:
        typer.echo(text())
        for label, path in written:
            typer.echo(f"  {label} written to {path}")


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
