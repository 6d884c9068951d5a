"""The demo report's stability section (listed in ``commands.demo.SECTIONS``).

Runs every embedded case whose body has rigid-body data: the roots of both families
(DeLaurier's zero curves with the roots found), the lateral root locus over the cable
length, the real part against the length with the critical length marked (CR-2021 Fig.
13), and, for DeLaurier's kite, his theoretical critical lengths beside ours.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import CablebodyError
from ..io.embedded import embedded_case

__all__ = ["stability_section"]


def _stability_cases(names: Sequence[str]) -> list[tuple[str, Any]]:
    """The cases of ``names`` whose body has rigid-body data."""
    cases = [(name, embedded_case(name)) for name in names]
    return [(name, c) for name, c in cases if c.body is not None and c.body.rigid is not None]


def stability_section(directory: Path, names: Sequence[str]):
    """Roots, lateral locus over length and critical length of each case with a rigid body."""
    from ..stability import root_locus, stability
    from ..stability.critical import critical_length
    from .demo import SectionResult, case_progress, record_failure
    from .figures import save_figures, stability_figures
    from .reference import FOOT, delaurier_critical_lengths

    summaries: dict[str, Any] = {}
    figures: list[Path] = []
    failures: list[str] = []
    lines = ["## Stability (DeLaurier)", ""]
    selected = _stability_cases(names)
    for index, (name, case) in enumerate(selected, 1):
        with case_progress(index, len(selected), name, "stability") as progress:
            try:
                result = stability(case)
                critical = critical_length(case, family="lateral")
                length = case.cable.length
                bounds = case.stability.length_range or (0.1 * length, 5.0 * length)
                lengths = np.geomspace(*bounds, 25)
                locus = root_locus(case, "cable.length", lengths, region=result.lateral.region)
            except CablebodyError as error:  # reported in the section; the demo goes on
                message = record_failure(progress, name, "stability", error, summaries, failures)
                lines.append(f"* {name}: failed: {message}")
                continue
            entry = result.summary()
            entry["lateral"].update(critical.summary())
            summaries[name] = entry
            drawn = stability_figures(result, name, locus, critical)
            figures += save_figures(drawn, directory, name)
        lateral = result.lateral.least_damped
        text = f"* **{name}**: lateral {'stable' if result.lateral.stable else 'unstable'}"
        if lateral is not None:
            text += f", least-damped root {lateral.growth_rate:.4g} 1/s"
            if lateral.lambda_hat is not None:
                text += f" (lambda b/2U = {lateral.lambda_hat:.3f})"
        if critical.value is None:
            text += "; no lateral critical length in the range searched"
        else:
            text += (
                f"; lateral critical length {critical.value:.3g} m "
                f"({critical.value / FOOT:.3g} ft) at {critical.frequency_hz:.3g} Hz"
            )
            if critical.lambda_hat is not None:
                text += f" (lambda_j b/2U = {critical.lambda_hat.imag:.3f})"
        lines.append(text + ".")
        if name.startswith("delaurier"):
            speed, published = delaurier_critical_lengths()
            lines.append(
                f"  DeLaurier's theory at U = {speed:.2f} m/s ({speed / FOOT:.0f} ft/s) gives "
                "L_cr = "
                + ", ".join(
                    f"{value:.3f} m ({value / FOOT:.2f} ft) for R_a = {attachment:.3f} m "
                    f"({attachment / FOOT:.3g} ft)"
                    for attachment, value in published
                )
                + f"; this case is U = {case.fluid.current:.2f} m/s "
                f"({case.fluid.current / FOOT:.0f} ft/s), R_a = {case.body.attachment:.3f} m "
                f"({case.body.attachment / FOOT:.3g} ft), with the mass and most "
                "derivatives reconstructed (docs/theory/stability.md section 8)."
            )
    if not selected:
        lines.append("No embedded case has a body with rigid-body data (inertia, derivatives).")
    lines.append("")
    lines.extend(f"![{path.stem}]({path.name})" for path in figures)
    return SectionResult("stability", summaries, "\n".join(lines), tuple(figures), tuple(failures))
