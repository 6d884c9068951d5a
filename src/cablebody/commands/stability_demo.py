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

from ..case import CaseError
from ..io.embedded import embedded_case
from .common import writing

__all__ = ["DELAURIER_CRITICAL_LENGTHS", "stability_section"]

#: DeLaurier CR-2021 section 4.4: theoretical lateral critical lengths (ft) legible in the
#: scan at U = 25 ft/s, by attachment distance R_a (ft) (shared/reference/delaurier_kite.toml
#: [results]; "unsure but consistent").
DELAURIER_CRITICAL_LENGTHS = {1.24: 1.30, 1.09: 1.82, 0.948: 2.28}

_FOOT = 0.3048


def stability_section(directory: Path, names: Sequence[str]):
    """Roots, lateral locus over length and critical length of each case with a rigid body."""
    import matplotlib.pyplot as plt

    from ..plotting.stability import plot_locus, plot_real_part, plot_zero_curves
    from ..stability import StabilityError, StabilityProblem, root_locus, stability
    from ..stability.critical import critical_length
    from ..statics import StaticsError
    from .demo import SectionResult

    summaries: dict[str, Any] = {}
    figures: list[Path] = []
    failures: list[str] = []
    lines = ["## Stability (DeLaurier)", ""]

    def save(figure, name):
        path = directory / name
        with writing(path):
            figure.savefig(path, dpi=100, bbox_inches="tight")
        plt.close(figure)
        figures.append(path)

    for name in names:
        case = embedded_case(name)
        if case.body is None or case.body.rigid is None:
            continue
        try:
            result = stability(case)
            critical = critical_length(case, family="lateral")
            length = case.cable.length
            bounds = case.stability.length_range or (0.1 * length, 5.0 * length)
            lengths = np.geomspace(*bounds, 25)
            locus = root_locus(case, "cable.length", lengths, region=result.lateral.region)
        except (StaticsError, CaseError, StabilityError) as error:
            message = " ".join(str(error).split())
            summaries[name] = {"error": message}
            failures.append(f"{name}: stability failed: {message}")
            lines.append(f"* {name}: failed: {message}")
            continue
        entry = result.summary()
        entry["lateral"].update(critical.summary())
        summaries[name] = entry
        problem = StabilityProblem.from_case(case, result.equilibrium)
        figure, axes = plt.subplots(1, 2, figsize=(11, 4.5))
        for ax, family in zip(axes, ("longitudinal", "lateral"), strict=True):
            roots = result.family(family)
            plot_zero_curves(problem.model(family), roots.region, roots.roots, ax=ax,
                             title=f"{name}: {family}")  # fmt: skip
        save(figure, f"{name}_stability_roots.png")
        figure, axes = plt.subplots(2, 1, sharex=True, figsize=(6, 6))
        feet = name.startswith("delaurier")
        unit = ("ft", _FOOT) if feet else ("m", 1.0)
        plot_real_part(locus, "lateral", critical, axes=axes, unit=unit)
        save(figure, f"{name}_lateral_critical_length.png")
        figure, ax = plt.subplots(figsize=(6, 5))
        plot_locus(locus, "lateral", ax=ax)
        save(figure, f"{name}_lateral_locus.png")
        lateral = result.lateral.least_damped
        text = f"* **{name}**: lateral {'stable' if result.lateral.stable else 'unstable'}"
        if lateral is not None:
            text += f", least-damped root {lateral.growth_rate:.4g} 1/s"
            if lateral.lambda_hat is not None:
                text += f" (lambda b/2U = {lateral.lambda_hat:.3f})"
        if critical.value is None:
            text += "; no lateral critical length in the range searched"
        else:
            shown = critical.value / unit[1]
            text += (
                f"; lateral critical length {shown:.3g} {unit[0]} at {critical.frequency_hz:.3g} Hz"
            )
            if feet and critical.lambda_hat is not None:
                text += f" (lambda_j b/2U = {critical.lambda_hat.imag:.3f})"
        lines.append(text + ".")
        if feet:
            lines.append(
                "  DeLaurier's theory at U = 25 ft/s gives L_cr = "
                + ", ".join(f"{v} ft (R_a = {k} ft)" for k, v in DELAURIER_CRITICAL_LENGTHS.items())
                + "; this case is U = 30 ft/s, R_a = 1.09 ft, with the mass and most "
                "derivatives reconstructed (docs/theory/stability.md section 8)."
            )
    if len(lines) == 2:
        lines.append("No embedded case has a body with rigid-body data (inertia, derivatives).")
    lines.append("")
    lines.extend(f"![{path.stem}]({path.name})" for path in figures)
    return SectionResult("stability", summaries, "\n".join(lines), tuple(figures), tuple(failures))
