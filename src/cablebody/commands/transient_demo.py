"""The demo report's transient section (listed in ``commands.demo.SECTIONS``).

Vaz & Patel's HA manoeuvre: Hopland's heavy armoured cable (the embedded case
``hopland_HA_0.566``) with the ship accelerating linearly from 0.566 to 1.235 m/s over
120 s, from t = 60 s; 1200 s simulated. The report shows the top tension, element angles
and cable shapes, and puts Vaz & Patel's Table 2 and our statics at the final speed beside
the final state. Then the lumped-mass engine's examples (:data:`EXAMPLES`), each run
briefly: a moored buoy in heave, an ROV umbilical under a heaving ship, a turning tow, a
tether that goes slack and snaps.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..errors import CablebodyError
from ..io.embedded import embedded_case

__all__ = ["EXAMPLES", "MANOEUVRE", "transient_section"]

#: The embedded case the section starts from, and the manoeuvre applied to it.
BASE_CASE = "hopland_HA_0.566"
MANOEUVRE = {
    "tow.speed": {
        "profile": "linear",
        "initial": "0.566 m/s",
        "final": "1.235 m/s",
        "start": "60 s",
        "duration": "120 s",
    },
    "simulation.elements": 20,
    "simulation.end_time": "1200 s",
    "simulation.output_interval": "1 s",
    "simulation.progress": False,
}
#: The cable and final speed (m/s) of the manoeuvre in Vaz & Patel's Table 2.
TABLE2_FINAL_STATE = ("HA", 1.235)
#: The lumped-mass examples the section runs, with the simulated time of the demo (s):
#: long enough to show the motion, short enough for a few seconds each.
EXAMPLES = {
    "moored_buoy_heave": 15.0,
    "rov_umbilical_heave": 12.0,
    "turning_tow": 1200.0,
    "slack_snap_tether": 9.0,
}


def transient_section(directory: Path, names: Sequence[str]):
    """The HA manoeuvre's histories and shapes (when its base case is among ``names``),
    then the lumped-mass examples."""
    from .demo import SectionResult

    lines, summaries, figures, failures = _manoeuvre(directory, names)
    more = _examples(summaries, failures)
    return SectionResult(
        "transient", summaries, "\n".join([*lines, *more]), tuple(figures), tuple(failures)
    )


def _manoeuvre(directory: Path, names: Sequence[str]):
    """The HA manoeuvre: report lines, summaries, figures, failures."""
    from ..statics import statics
    from ..transient import transient
    from .demo import case_progress, record_failure
    from .figures import save_figures, transient_figures
    from .reference import vaz_patel_table2

    lines = ["## Transient (Vaz & Patel)", ""]
    summaries: dict[str, Any] = {}
    failures: list[str] = []
    if BASE_CASE not in names:
        lines.append(f"Not run: its case {BASE_CASE} was not selected.")
        return lines, summaries, [], failures
    name = "hopland_HA_accelerating_linear"
    with case_progress(1, 1, name, "transient") as progress:
        try:
            case = embedded_case(BASE_CASE).replace(MANOEUVRE)
            run = transient(case)
            final = statics(case.replace({"tow.speed": "1.235 m/s"}))
        except CablebodyError as error:
            message = record_failure(progress, name, "transient", error, summaries, failures)
            lines.append(f"* {name}: failed: {message}")
            return lines, summaries, [], failures
        drawn = transient_figures(run, name, kinds=("overview", "top_tension"))
        figures = save_figures(drawn, directory, name)
    summary: dict[str, Any] = run.summary()
    summary["statics_final_top_tension"] = final.top_tension
    summary["statics_final_top_angle"] = final.top_angle
    angle, tension = vaz_patel_table2()[TABLE2_FINAL_STATE]
    summary["vaz_patel_final_top_tension"] = tension
    summary["vaz_patel_final_angle"] = angle
    summaries[name] = summary
    lines += [
        f"Hopland's HA cable, {run.elements} elements; the ship accelerates linearly from "
        "0.566 to 1.235 m/s between t = 60 s and 180 s (Vaz & Patel eq. 14a, Fig. 7). "
        f"Integrated by {run.method} in {run.wall_time:.2f} s.",
        "",
        "| quantity | transient at 1200 s | statics at 1.235 m/s | Vaz & Patel Table 2 |",
        "| --- | ---: | ---: | ---: |",
        f"| top tension (N) | {summary['final_top_tension']:.1f} | {final.top_tension:.1f} "
        f"| {tension:.0f} |",
        f"| top angle (rad) | {summary['final_top_angle']:.4f} | {final.top_angle:.4f} "
        f"| {angle:.3f} |",
        "",
        f"Top tension from {summary['max_top_tension']:.0f} N down to "
        f"{summary['min_top_tension']:.0f} N; within 1 % of its final value from "
        f"t = {summary['settling_time']:.0f} s on.",
        "",
        *(f"![{path.stem}]({path.name})" for path in figures),
    ]
    return lines, summaries, list(figures), failures


def _examples(summaries: dict, failures: list[str]) -> list[str]:
    """Run :data:`EXAMPLES` briefly; their report lines (summaries and failures added)."""
    from ..transient import transient
    from .demo import case_progress, record_failure

    lines = [
        "",
        "### The lumped-mass engine's examples",
        "",
        "Each run briefly (`cablebody transient examples/<name>.toml` runs it whole).",
        "",
        "| example | simulated (s) | top tension (N) | largest tension (N) | snaps | steps |",
        "| --- | ---: | ---: | ---: | ---: | ---: |",
    ]
    for index, (name, end_time) in enumerate(EXAMPLES.items(), start=1):
        with case_progress(index, len(EXAMPLES), name, "transient") as progress:
            try:
                run = transient(embedded_case(name), end_time=end_time)
            except CablebodyError as error:
                message = record_failure(progress, name, "transient", error, summaries, failures)
                lines.append(f"| {name} | failed: {message} | | | | |")
                continue
        summary = summaries[name] = run.summary()
        lines.append(
            f"| {name} | {end_time:g} | {summary['min_top_tension']:.0f} to "
            f"{summary['max_top_tension']:.0f} | {summary['max_tension']:.0f} | "
            f"{len(summary['snap_events'])} | {summary['steps']} |"
        )
    return lines
