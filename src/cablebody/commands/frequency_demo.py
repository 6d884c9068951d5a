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

__all__ = ["BAND_CASE", "frequency_section", "quasi_static_band_sweep"]

#: The case whose scope and weight the quasi-static band sweep varies.
BAND_CASE = "chain_mooring_current"
#: Its lengths (m; the chord is 424 m) and masses per length (kg/m).
BAND_LENGTHS = (428.0, 440.0, 460.0)
BAND_MASSES = (60.0, 115.0, 170.0)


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
    if BAND_CASE in names:
        band_lines, band_summary = quasi_static_band_sweep(embedded_case(BAND_CASE))
        lines += ["", *band_lines]
        summaries["quasi_static_band_sweep"] = band_summary
    lines += ["", *(f"![{path.stem}]({path.name})" for path in figures)]
    return SectionResult("frequency", summaries, "\n".join(lines), tuple(figures), tuple(failures))


def quasi_static_band_sweep(case) -> tuple[list[str], dict[str, Any]]:
    """Breslin's question over scopes and weights: the frequency up to which the static
    stiffness is within 5 % (and 1 %) of the force operator, for the chain in its current
    (a sweep over length and mass per length, 40 frequencies from 0.001 to 2 rad/s)."""
    import math
    import warnings

    import numpy as np

    from ..sweep import sweep

    band = case.replace({"frequency.range": ["0.001 rad/s", "2 rad/s"], "frequency.count": 40})
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the longer lines sag below the pile anchor: known
        data = sweep(
            band,
            {"cable.length": list(BAND_LENGTHS), "cable.mass_per_length": list(BAND_MASSES)},
            "frequency",
            ["quasi_static_band_5", "quasi_static_band_1"],
            executor="serial",
            progress=False,
        ).dataset

    def cell(value: float) -> str:
        if math.isnan(value):
            return "< 0.001"
        return "> 2" if math.isinf(value) else f"{value:.3g} ({2 * math.pi / value:.0f} s)"

    lines = [
        "### Breslin's question: where does the static stiffness stand for the operator?",
        "",
        f"{BAND_CASE} in its {float(np.linalg.norm(case.fluid.current_velocity(0.0))):g} m/s "
        "current, varying its length (scope) and weight: the frequency "
        "(rad/s, and its period) up to which the quasi-static stiffness is within 5 % of "
        "the force operator (within 1 % in brackets). The departure is almost all "
        "imaginary and grows in proportion to the frequency: it is the current's drag "
        "damping, not the line's inertia, and it leaves the static stiffness good only "
        "at slow-drift periods, well below the wave range.",
        "",
        "| length (m) | " + " | ".join(f"{m:g} kg/m" for m in BAND_MASSES) + " |",
        "| --- |" + " --- |" * len(BAND_MASSES),
    ]
    five, one = data["quasi_static_band_5"].values, data["quasi_static_band_1"].values
    for i, length in enumerate(BAND_LENGTHS):
        row = [f"{cell(five[i, j])} [{cell(one[i, j])}]" for j in range(len(BAND_MASSES))]
        lines.append(f"| {length:g} | " + " | ".join(row) + " |")
    summary = {
        "band_lengths": list(BAND_LENGTHS),
        "band_masses_per_length": list(BAND_MASSES),
        # rad/s, lengths by row, masses by column; None: below 0.001 rad/s
        "band_5_percent": [[None if math.isnan(v) else v for v in r] for r in five.tolist()],
        "band_1_percent": [[None if math.isnan(v) else v for v in r] for r in one.tolist()],
    }
    return lines, summary
