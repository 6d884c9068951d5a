"""The demo report's section on real lines (listed in ``commands.demo.SECTIONS``).

Runs every embedded case whose line is more than one uniform cable in the plane of its
stream: composite lines, attachments (clump weights, floats, mid-line bodies), currents
and tows at a heading (issue 10's examples: a chain-polyester-chain mooring in a cross
current, a lazy wave with floats, a depressor and towfish, a tow across a veering
current). For each: the end values and the lateral layback, the touchdown, a table of its
joints and attachments with the tension on both sides, and for a line that leaves the x-z
plane its plan view and 3D view. The statics section draws every case's elevation, its
joints marked.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..errors import CablebodyError
from ..io.embedded import embedded_case

__all__ = ["is_line_case", "line_figures", "line_section"]

#: The figures of each case and their sizes (inches).
_SIZES = {"plan": (8, 6), "3d": (8, 7)}


def is_line_case(case) -> bool:
    """True when the case's line is composite, carries attachments or is not planar."""
    from ..line import line_of

    line = line_of(case)
    return not (line.is_uniform and line.planar)


def line_figures(result, name: str) -> dict[str, Any]:
    """``{"plan": ..., "3d": ...}``: the line seen from above and in 3D, coloured by
    tension, its joints and attachments marked; none for a planar line (its elevation
    shows it all)."""
    from .common import new_figure

    if result.planar:
        return {}
    return {
        kind: result.plot(ax=new_figure(size), kind=kind, title=name)
        for kind, size in _SIZES.items()
    }


def _joint_rows(result) -> list[str]:
    """The joints and attachments of ``result`` as markdown table rows, bottom to top."""
    rows = [
        "| joint | kind | s (m) | x (m) | y (m) | z (m) | tension below (N) | tension above (N) |",
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for joint in result.joints:
        x, y, z = joint.position
        rows.append(
            f"| {joint.name} | {joint.kind} | {joint.s:.1f} | {x:.2f} | {y:.2f} | {z:.2f} "
            f"| {joint.tension_below:.0f} | {joint.tension_above:.0f} |"
        )
    return rows


def _case_text(name: str, result) -> list[str]:
    """The paragraph and the joints table of one case."""
    line = result.line
    kinds = [attachment.kind for attachment in line.attachments]
    parts = [f"{len(line.sections)} section{'s' if len(line.sections) > 1 else ''}"]
    for kind, word in (("mass", "clump weight"), ("float", "float"), ("body", "mid-line body")):
        count = kinds.count(kind)
        if count:
            parts.append(f"{count} {word}{'s' if count > 1 else ''}")
    text = (
        f"* **{name}** ({result.configuration.value}; {', '.join(parts)}; "
        f"{'planar' if result.planar else 'three-dimensional'}): top tension "
        f"{result.top_tension:.0f} N, bottom tension {result.bottom_tension:.0f} N, layback "
        f"{result.layback:.1f} m in x and {result.layback_y:.1f} m in y, depth "
        f"{result.depth:.1f} m"
    )
    touchdown = result.touchdown
    if touchdown is not None:
        text += (
            f"; {result.length_on_seabed:.1f} m on the seabed, touching down at "
            f"({touchdown[0]:.1f}, {touchdown[1]:.1f}, {touchdown[2]:.1f}) m"
        )
    lines = [text + "."]
    if result.joints:
        lines += ["", *_joint_rows(result)]
    return [*lines, ""]


def line_section(directory: Path, names: Sequence[str]):
    """End values, joints, and plan and 3D views of each composite or 3D case of ``names``."""
    from ..io.statics import statics_summary
    from ..statics import statics
    from .demo import SectionResult, case_progress, record_failure
    from .figures import save_figures

    summaries: dict[str, Any] = {}
    figures: list[Path] = []
    failures: list[str] = []
    lines = [
        "## Real lines: composite, with attachments, in three dimensions",
        "",
        "The joints between sections and the attachments (clump weights, floats, mid-line "
        "bodies) of each case, bottom to top, with the effective tension just below and "
        "just above each (an attachment's load makes them differ), and each line that "
        "leaves the x-z plane seen from above and in 3D, coloured by tension (every "
        "elevation is in the statics section). Layback in y is y top - y bottom.",
        "",
    ]
    selected = [(name, embedded_case(name)) for name in names]
    selected = [(name, case) for name, case in selected if is_line_case(case)]
    for index, (name, case) in enumerate(selected, 1):
        with case_progress(index, len(selected), name, "line statics") as progress:
            try:
                result = statics(case)
            except CablebodyError as error:  # reported in the section; the demo goes on
                message = record_failure(progress, name, "statics", error, summaries, failures)
                lines += [f"* {name}: failed: {message}", ""]
                continue
            summaries[name] = statics_summary(result)
            drawn = save_figures(line_figures(result, name), directory, name)
            figures += drawn
        lines += _case_text(name, result)
        lines += [*(f"![{path.stem}]({path.name})" for path in drawn), ""]
    if not selected:
        lines.append("No embedded case has a composite or three-dimensional line.")
    return SectionResult("line", summaries, "\n".join(lines), tuple(figures), tuple(failures))
