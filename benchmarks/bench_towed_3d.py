"""A towed body across a veering current: the cost of cablebody's 3D statics, and its
ratio to the planar solve of the same cable.

The case is ``examples/cross_current_tow.toml``: 600 m of 17.3 mm armoured cable and a
500 kg body, the ship at 4 knots on a heading of 30 deg, a current that veers and weakens
with depth (0.8 m/s towards 120 deg at the surface, 0.5 m/s towards 100 deg at 100 m,
0.2 m/s towards 60 deg at 400 m). The cable trails out of the ship's vertical plane and
twists as the current veers. No peer code solves it (MoorPy's current is a tilted weight,
MoorDyn a time-domain model, PEERS.md): cablebody is measured against itself.

Its planar twin: the same cable, body and ship speed on a heading of 0, in a current
along the track whose relative stream has, at each level of the table, the speed of the
3D case's (so the two load the cable alike); it lies in the x-z plane and takes the planar
solver. In one run, for each ``[statics] rtol``: the wall time per solve of each (best and
median of ``REPEAT`` x ``NUMBER``), their ratio, and the errors of the top tension and of
the body's position (relative to the cable's length) against a reference at
``rtol = 1e-13``.

Run: ``.venv/bin/python benchmarks/bench_towed_3d.py``
"""

from __future__ import annotations

import math
import os
import platform
import warnings

import numpy as np
from bench_composite import timings  # the same timing loop, one copy

import cablebody as cb
from cablebody.io.embedded import example_case_path

NUMBER, REPEAT = 3, 5
TOLERANCES = (1e-5, 1e-6, 1e-8, 1e-11)


def planar_twin(case: cb.Case) -> cb.Case:
    """The same cable, body and ship speed in the x-z plane: at each level of the current
    table, a current along x whose relative stream has the 3D case's speed."""
    table, ship = case.fluid.current, case.tow.initial_speed
    heading = case.tow.heading
    relative = []
    for speed, flow in zip(table.speed, table.heading, strict=True):
        along = speed * math.cos(flow - heading) - ship
        across = speed * math.sin(flow - heading)
        relative.append(math.hypot(along, across))
    current = {"depth": list(table.depth), "speed": [ship - r for r in relative]}
    return case.replace({"fluid.current": current, "tow.heading": 0.0})


def body_position(result) -> np.ndarray:
    """The towed body (the bottom end), ``(x, y, z)`` m."""
    return result.shape([0.0])[:3, 0]


def main() -> None:
    # At rtol 1e-5 the planar twin's top end is met 1.5 mm above the surface (within the
    # height search's tolerance rtol L = 6 mm), which the statics' checks report.
    warnings.simplefilter("ignore", cb.statics.AboveSurfaceWarning)
    warnings.simplefilter("ignore", cb.statics.CurrentTableWarning)
    three_d = cb.load_case(example_case_path("cross_current_tow"))
    planar = planar_twin(three_d)
    length = three_d.cable.length
    print(
        f"cablebody {cb.__version__}; Python {platform.python_version()}, "
        f"{platform.machine()}, load average {os.getloadavg()[0]:.1f}; "
        f"{NUMBER} solves x {REPEAT} timings"
    )
    references = {}
    for name, case in (("3D", three_d), ("planar", planar)):
        result = cb.statics(case, rtol=1e-13)
        references[name] = result
        x, y, z = body_position(result)
        print(
            f"{name:>6}: top tension {result.top_tension:.1f} N, body at ({x:.1f}, {y:.1f}, "
            f"{z:.1f}) m, planar = {result.planar}"
        )
    print(
        "\n| rtol | 3D best / median (ms) | planar best / median (ms) | ratio (medians) "
        "| 3D tension error | 3D body error | planar tension error | planar body error |"
    )
    print("| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |")
    for rtol in TOLERANCES:
        cells, medians = [], []
        for name, case in (("3D", three_d), ("planar", planar)):
            tuned = case.replace({"statics.rtol": rtol})
            best, median = timings(lambda tuned=tuned: cb.statics(tuned), NUMBER, REPEAT)
            medians.append(median)
            cells.append(f"{best * 1e3:.1f} / {median * 1e3:.1f}")
            result, reference = cb.statics(tuned), references[name]
            tension = abs(result.top_tension / reference.top_tension - 1)
            body = np.linalg.norm(body_position(result) - body_position(reference)) / length
            cells.append(f"{tension:.1e} | {body:.1e}")
        print(
            f"| {rtol:g} | {cells[0]} | {cells[2]} | {medians[0] / medians[1]:.2f} "
            f"| {cells[1]} | {cells[3]} |"
        )


if __name__ == "__main__":
    main()
