"""``cablebody demo --out DIR``: run the embedded cases and write a report folder.

The report is built from *sections*, one per analysis. A section is a function
``section(directory, names) -> SectionResult`` that runs its cases (the embedded cases of
``names``), writes its figures into ``directory`` and returns its part of ``summary.json``
and ``summary.md``. Adding an analysis to the demo is one such function, listed in
:data:`SECTIONS`. A case that fails is reported (marked entry, one line on stderr), not a
crashed demo; the command then exits with code 1 after writing the report.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Annotated, Any

import typer

from ..case import CaseError
from ..io.embedded import embedded_case, embedded_case_names
from .common import EXIT_ANALYSIS_FAILED, EXIT_BAD_INPUT, fail, writing
from .frequency_demo import frequency_section
from .stability_demo import stability_section
from .transient_demo import transient_section

__all__ = [
    "SECTIONS",
    "VAZ_PATEL_TABLE2",
    "SectionResult",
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

#: Vaz & Patel (1995) Table 2 (shared/reference/vaz_patel_1995.toml): stationary cable angle
#: from the horizontal (rad) and top tension (N) of Hopland's cables, by embedded case.
VAZ_PATEL_TABLE2: dict[str, tuple[float, float]] = {
    "hopland_LA_0.463": (1.105, 3406.0),
    "hopland_LA_1.286": (0.470, 1727.0),
    "hopland_HA_0.566": (1.140, 4841.0),
    "hopland_HA_1.235": (0.620, 3096.0),
}


def _relative(ours: float, published: float) -> str:
    return f"{100 * (ours - published) / published:+.3f} %"


def statics_section(directory: Path, names: Sequence[str]) -> SectionResult:
    """Statics of each case: a figure per case, the end values, Vaz & Patel beside ours."""
    from ..plotting.statics import statics_figure
    from ..statics import StaticsError, statics

    summaries: dict[str, Any] = {}
    figures: list[Path] = []
    failures: list[str] = []
    header = [
        "case", "configuration", "top tension (N)", "top angle (rad)", "top angle (deg)",
        "layback (m)", "depth (m)", "Vaz & Patel angle (rad)", "difference",
        "Vaz & Patel top tension (N)", "difference",
    ]  # fmt: skip
    rows = [header, ["---", "---", *["---:"] * (len(header) - 2)]]
    for name in names:
        try:
            result = statics(embedded_case(name))
        except (StaticsError, CaseError) as error:
            message = " ".join(str(error).split())
            summaries[name] = {"error": message}
            failures.append(f"{name}: statics failed: {message}")
            rows.append([name, f"failed: {message}", *[""] * (len(header) - 2)])
            continue
        summaries[name] = result.summary()
        path = directory / f"{name}_statics.png"
        with writing(path):
            statics_figure(result, title=name).savefig(path, dpi=100)
        figures.append(path)
        published = VAZ_PATEL_TABLE2.get(name)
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
    stability_section,
    frequency_section,
    transient_section,
]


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
    from ..io.datasets import cablebody_version

    names = list(embedded_case_names() if names is None else names)
    directory.mkdir(parents=True, exist_ok=True)
    results = [section(directory, names) for section in SECTIONS]
    summary = {"cablebody_version": cablebody_version(), "cases": names}
    summary.update({result.key: result.summary for result in results})
    markdown = "\n\n".join(
        [
            "# cablebody demo\n\n"
            f"cablebody {cablebody_version()}, embedded cases: {', '.join(names)}. "
            "SI units; the numbers are also in summary.json.",
            *(result.markdown for result in results),
        ]
    )
    with writing(directory / "summary.json") as path:
        path.write_text(json.dumps(summary, indent=2) + "\n", encoding="utf-8")
    with writing(directory / "summary.md") as path:
        path.write_text(markdown + "\n", encoding="utf-8")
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
    typer.echo(f"report written to {out}/summary.md ({figures} figure{plural}, summary.json)")
    failures = [line for result in results for line in result.failures]
    for line in failures:
        typer.echo(f"error: {line}", err=True)
    if failures:
        raise typer.Exit(EXIT_ANALYSIS_FAILED)
