"""``cablebody demo --out DIR``: run the embedded cases and write a report folder.

The report is built from *sections*, one per analysis. A section is a function
``section(directory, names) -> SectionResult`` that runs its cases (the embedded cases of
``names``), writes its figures into ``directory`` (:func:`~cablebody.commands.figures.save_figures`,
``<case>_<figure>.png``) and returns its part of ``summary.json`` and ``summary.md``.
Adding an analysis to the demo is one such function, listed in :data:`SECTIONS`. Each case
a section runs prints one progress line on stderr (:func:`case_progress`). A case that
fails is reported (marked entry, one line on stderr), not a crashed demo; the command then
exits with code 1 after writing the report.

:func:`collect_report` is the one place where the sections' summaries, markdown and figures
are put together; every output of the report (``summary.json``, ``summary.md``,
``index.html``) is written from what it returns. Published numbers come from the package's
reference files (:mod:`cablebody.commands.reference`), SI, the source's own units beside.
"""

from __future__ import annotations

import json
import math
import re
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any

import typer

from ..errors import CablebodyError
from ..io.embedded import embedded_case, embedded_case_names
from .common import EXIT_ANALYSIS_FAILED, EXIT_BAD_INPUT, fail, writing
from .frequency_demo import frequency_section
from .line_demo import line_section
from .stability_demo import stability_section
from .system_demo import system_section
from .transient_demo import transient_section

__all__ = [
    "SECTIONS",
    "Report",
    "SectionResult",
    "case_progress",
    "collect_report",
    "command",
    "run_demo",
    "statics_section",
]


@dataclass(frozen=True)
class SectionResult:
    """One analysis's part of the demo report.

    Attributes
    ----------
    key : str
        Its key in ``summary.json`` (e.g. ``"statics"``).
    summary : dict
        JSON-serialisable content, SI values.
    markdown : str
        Its block of ``summary.md`` (starting with a ``##`` heading).
    figures : tuple of Path
        Files written.
    failures : tuple of str
        One line per case that failed.
    """

    key: str
    summary: dict[str, Any]
    markdown: str
    figures: tuple[Path, ...] = ()
    failures: tuple[str, ...] = field(default=())


Section = Callable[[Path, Sequence[str]], SectionResult]


@contextmanager
def case_progress(index: int, total: int, name: str, analysis: str) -> Iterator[dict]:
    """One progress line on stderr for one case of a section.

    For example ``[3/12] towed_body: statics ... done (0.4 s)``.

    Yields a dict; set ``["status"] = "failed"`` in it when the case fails (it is still
    reported, the demo goes on).
    """
    typer.echo(f"[{index}/{total}] {name}: {analysis} ... ", err=True, nl=False)
    start = time.perf_counter()
    outcome = {"status": "done"}
    try:
        yield outcome
    except BaseException:
        typer.echo(f"error ({time.perf_counter() - start:.1f} s)", err=True)
        raise
    typer.echo(f"{outcome['status']} ({time.perf_counter() - start:.1f} s)", err=True)


def record_failure(
    progress: dict, name: str, analysis: str, error: Exception, summaries: dict, failures: list[str]
) -> str:
    """A case that failed in a section: marked in its progress line, its summary entry and
    the report's failures; returns the one-line message for the section's text."""
    progress["status"] = "failed"
    message = " ".join(str(error).split())
    summaries[name] = {"error": message}
    failures.append(f"{name}: {analysis} failed: {message}")
    return message


def _vaz_patel(name: str) -> tuple[float, float] | None:
    """Vaz & Patel's Table 2 ``(angle rad, top tension N)`` of a ``hopland_<cable>_<speed>``
    case, from the reference file; None for any other case."""
    from .reference import vaz_patel_table2

    match = re.fullmatch(r"hopland_(LA|HA)_(\d+\.\d+)", name)
    if match is None:
        return None
    return vaz_patel_table2().get((match[1], float(match[2])))


def _relative(ours: float, published: float) -> str:
    return f"{100 * (ours - published) / published:+.3f} %"


def statics_section(directory: Path, names: Sequence[str]) -> SectionResult:
    """Statics of each case: a figure per case, the end values, Vaz & Patel beside ours."""
    from ..statics import statics
    from .figures import save_figures, statics_figures

    summaries: dict[str, Any] = {}
    figures: list[Path] = []
    failures: list[str] = []
    header = [
        "case", "configuration", "top tension (N)", "top angle (rad)", "top angle (deg)",
        "x top - x bottom (m)", "z top - z bottom (m)", "Vaz & Patel angle (rad)", "difference",
        "Vaz & Patel top tension (N)", "difference",
    ]  # fmt: skip
    rows = [header, ["---", "---", *["---:"] * (len(header) - 2)]]
    for index, name in enumerate(names, 1):
        with case_progress(index, len(names), name, "statics") as progress:
            try:
                result = statics(embedded_case(name))
            except CablebodyError as error:  # reported in the table; the demo goes on
                message = record_failure(progress, name, "statics", error, summaries, failures)
                rows.append([name, f"failed: {message}", *[""] * (len(header) - 2)])
                continue
            summaries[name] = result.summary()
            figures += save_figures(statics_figures(result, name), directory, name)
        published = _vaz_patel(name)
        if published is None:
            comparison = ["", "", "", ""]
        else:
            angle, tension = published
            comparison = [
                f"{angle:.3f}",
                _relative(result.top_angle, angle),
                f"{tension:.0f}",
                _relative(result.top_tension, tension),
            ]
        rows.append(
            [
                name,
                result.configuration.value,
                f"{result.top_tension:.1f}",
                f"{result.top_angle:.4f}",
                f"{math.degrees(result.top_angle):.2f}",
                f"{result.layback:.2f}",
                f"{result.depth:.2f}",
                *comparison,
            ]
        )
    markdown = "\n".join(
        [
            "## Statics",
            "",
            "End values of each case (top: towing point, fairlead or tethered body; angles "
            "of the tangent from the horizontal). For Hopland's cables, Vaz & Patel (1995) "
            "Table 2 beside ours, with the relative difference.",
            "",
            *("| " + " | ".join(row) + " |" for row in rows),
            "",
            *(f"![{path.stem}]({path.name})" for path in figures),
        ]
    )
    return SectionResult("statics", summaries, markdown, tuple(figures), tuple(failures))


#: The demo's sections, in report order. Add an analysis by appending its function.
SECTIONS: list[Section] = [
    statics_section,
    line_section,
    stability_section,
    frequency_section,
    transient_section,
    system_section,
]


@dataclass(frozen=True)
class Report:
    """The whole demo report, as :func:`collect_report` puts it together.

    Attributes
    ----------
    summary : dict
        ``summary.json``: version, cases, and one key per section.
    markdown : str
        ``summary.md``.
    sections : tuple of SectionResult
        Each section's own markdown and figures, in report order (for other renderings of
        the same report, e.g. ``index.html``).
    """

    summary: dict[str, Any]
    markdown: str
    sections: tuple[SectionResult, ...]

    @property
    def figures(self) -> tuple[Path, ...]:
        """Every figure file, in report order."""
        return tuple(path for section in self.sections for path in section.figures)


def collect_report(results: Sequence[SectionResult], names: Sequence[str]) -> Report:
    """The one place the sections' parts are put together (summary, markdown, figures)."""
    from ..io.datasets import cablebody_version

    summary = {"cablebody_version": cablebody_version(), "cases": list(names)}
    summary.update({result.key: result.summary for result in results})
    markdown = "\n\n".join(
        [
            "# cablebody demo\n\n"
            f"cablebody {cablebody_version()}, embedded cases: {', '.join(names)}. "
            "SI units throughout (published values in other units are converted, their "
            "own units beside them); the numbers are also in summary.json.",
            *(result.markdown for result in results if result.markdown),
        ]
    )
    return Report(summary, markdown, tuple(results))


def run_demo(directory: Path, names: Sequence[str] | None = None) -> list[SectionResult]:
    """Run every section on the embedded cases and write ``summary.json`` and ``summary.md``.

    Parameters
    ----------
    directory : Path
        The report folder (created if needed).
    names : sequence of str, optional
        Embedded cases to run (all of them if not given).

    Returns
    -------
    list of SectionResult
    """
    names = list(embedded_case_names() if names is None else names)
    directory.mkdir(parents=True, exist_ok=True)
    results = [section(directory, names) for section in SECTIONS]
    report = collect_report(results, names)
    markdown = report.markdown
    from ..io.variables import summary_units

    written = {**report.summary, "units": summary_units(report.summary)}
    with writing(directory / "summary.json") as path:
        path.write_text(json.dumps(written, indent=2) + "\n", encoding="utf-8")
    with writing(directory / "summary.md") as path:
        path.write_text(markdown + "\n", encoding="utf-8")
    with writing(directory / "index.html") as path:  # the same, figures embedded
        from ..report.html import write_report

        write_report(path, markdown)
    return results


def command(
    out: Annotated[
        Path, typer.Option("--out", metavar="DIR", help="The report folder (created if needed).")
    ] = Path("report"),
    case: Annotated[
        list[str] | None,
        typer.Option(
            "--case",
            metavar="NAME",
            help="Run only this embedded case (repeat for several; see --list).",
            show_default=False,
        ),
    ] = None,
    list_cases: Annotated[
        bool, typer.Option("--list", help="List the embedded cases and exit.")
    ] = False,
) -> None:
    """Run the embedded default cases and write a report: a figure per case, summary.json
    and summary.md (with Vaz & Patel's published numbers beside ours)."""
    known = embedded_case_names()
    if list_cases:
        typer.echo("\n".join(known))
        return
    unknown = [name for name in case or () if name not in known]
    if unknown:
        fail(
            f"--case: no embedded case {', '.join(map(repr, unknown))}; "
            f"expected one of {', '.join(known)}",
            EXIT_BAD_INPUT,
        )
    with writing(out):
        results = run_demo(out, case or None)
    figures = sum(len(result.figures) for result in results)
    plural = "" if figures == 1 else "s"
    typer.echo(
        f"report written to {out}/summary.md and {out}/index.html "
        f"({figures} figure{plural}, summary.json)"
    )
    failures = [line for result in results for line in result.failures]
    for line in failures:
        typer.echo(f"error: {line}", err=True)
    if failures:
        raise typer.Exit(EXIT_ANALYSIS_FAILED)
