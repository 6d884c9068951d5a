"""The demo report's transient section (listed in ``commands.demo.SECTIONS``).

Vaz & Patel's HA manoeuvre: Hopland's heavy armoured cable (the embedded case
``hopland_HA_0.566``) with the ship accelerating linearly from 0.566 to 1.235 m/s over
120 s, from t = 60 s; 1200 s simulated. The report shows the top tension, element angles
and cable shapes, and puts Vaz & Patel's Table 2 and our statics at the final speed beside
the final state.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..errors import CablebodyError
from ..io.embedded import embedded_case

__all__ = ["MANOEUVRE", "transient_section"]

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


def transient_section(directory: Path, names: Sequence[str]):
    """The HA manoeuvre's histories and shapes (when its base case is among ``names``)."""
    from ..statics import statics
    from ..transient import transient
    from .demo import SectionResult, case_progress
    from .figures import save_figures, transient_figures
    from .reference import vaz_patel_table2

    lines = ["## Transient (Vaz & Patel)", ""]
    if BASE_CASE not in names:
        lines.append(f"Not run: its case {BASE_CASE} was not selected.")
        return SectionResult("transient", {}, "\n".join(lines))
    name = "hopland_HA_accelerating_linear"
    try:
        with case_progress(1, 1, name, "transient") as progress:
            try:
                case = embedded_case(BASE_CASE).replace(MANOEUVRE)
                run = transient(case)
                final = statics(case.replace({"tow.speed": "1.235 m/s"}))
            except CablebodyError:
                progress["status"] = "failed"
                raise
            drawn = transient_figures(run, name, kinds=("overview", "top_tension"))
            figures = save_figures(drawn, directory, name)
    except CablebodyError as error:
        message = " ".join(str(error).split())
        lines.append(f"* {name}: failed: {message}")
        return SectionResult(
            "transient",
            {name: {"error": message}},
            "\n".join(lines),
            failures=(f"{name}: transient failed: {message}",),
        )
    summary: dict[str, Any] = run.summary()
    summary["statics_final_top_tension"] = final.top_tension
    summary["statics_final_top_angle"] = final.top_angle
    angle, tension = vaz_patel_table2()[TABLE2_FINAL_STATE]
    summary["vaz_patel_final_top_tension"] = tension
    summary["vaz_patel_final_angle"] = angle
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
    return SectionResult("transient", {name: summary}, "\n".join(lines), tuple(figures))
