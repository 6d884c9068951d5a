"""The demo report's frequency-response section (listed in ``commands.demo.SECTIONS``).

Runs every embedded case that has a ``[frequency]`` section, draws its force operators,
normalised spring rates (Breslin Fig. 2) and, with a buoy, its RAOs, and puts Breslin's
published numbers for his nylon line beside ours.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

from ..errors import CablebodyError
from ..io.embedded import embedded_case

__all__ = ["frequency_section"]


def frequency_section(directory: Path, names: Sequence[str]):
    """Force operators of each embedded case with a [frequency] section."""
    from ..frequency import TautVerticalCable, frequency
    from .demo import SectionResult, case_progress, record_failure
    from .figures import frequency_figures, save_figures
    from .reference import breslin_nylon

    published = breslin_nylon()  # Breslin (1974) eqs 67-71: sign changes, rad/s

    summaries: dict[str, Any] = {}
    figures: list[Path] = []
    failures: list[str] = []
    lines = ["## Frequency response (Breslin)", ""]
    selected = [(name, embedded_case(name)) for name in names]
    selected = [(name, case) for name, case in selected if case.frequency is not None]
    for index, (name, case) in enumerate(selected, 1):
        with case_progress(index, len(selected), name, "frequency") as progress:
            try:
                result = frequency(case)
            except CablebodyError as error:  # reported in the section; the demo goes on
                message = record_failure(
                    progress, name, "frequency response", error, summaries, failures
                )
                lines.append(f"* {name}: failed: {message}")
                continue
            figures += save_figures(frequency_figures(result, name), directory, name)
        static = -result.cable.static_impedance
        entry: dict[str, Any] = {
            "frequencies": int(result.omega.size),
            "quasi_static_stiffness": static.tolist(),
        }
        text = (
            f"* **{name}**: {result.omega.size} frequencies; quasi-static stiffness "
            f"K_xx = {static[0, 0]:.4g} N/m, K_zz = {static[1, 1]:.4g} N/m"
        )
        if result.buoy is not None:
            entry["natural_frequencies"] = result.natural_frequencies.tolist()
            entry["heave_natural_frequency"] = result.heave_natural_frequency
            text += (
                f"; coupled natural frequencies "
                f"{', '.join(f'{w:.4g}' for w in result.natural_frequencies)} rad/s"
            )
        if name.startswith("breslin_nylon"):
            taut = TautVerticalCable.from_case(case)
            heave, surge = taut.sign_changes("heave")[0], taut.sign_changes("surge")[0]
            entry["heave_sign_change"] = float(heave)
            entry["surge_sign_change"] = float(surge)
            text += (
                f"; heave rate changes sign at {heave:.3f} rad/s (Breslin "
                f"{published['heave']}), surge at {surge:.3f} rad/s (Breslin "
                f"{published['surge']}, who drops the strain in c: "
                f"{TautVerticalCable.from_case(case, strain=False).sign_changes('surge')[0]:.3f})"
            )
        summaries[name] = entry
        lines.append(text)
    if len(lines) == 2:
        lines.append("No embedded case has a [frequency] section.")
    lines += ["", *(f"![{path.stem}]({path.name})" for path in figures)]
    return SectionResult("frequency", summaries, "\n".join(lines), tuple(figures), tuple(failures))
