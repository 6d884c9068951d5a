"""Two-point line in still water: cablebody's closed-form catenary against MoorPy's.

The same lines (fully suspended, U-shaped, on a seabed with and without friction, nearly
taut, stretched, buoyant) are solved in one run by ``cablebody.statics.catenary.
solve_catenary`` (default ``rtol = 1e-12`` on the fairlead position) and by
``moorpy.Catenary.catenary`` at its default ``Tol = 1e-6`` m and at ``Tol = 1e-9`` m. Each
solve is repeated ``NUMBER`` times per timing and the timing ``REPEAT`` times; the table
gives the per-solve minimum and median and the MoorPy/cablebody ratio of the medians, and
the largest difference of the four end-force components relative to the fairlead tension.

Run: ``.venv/bin/python benchmarks/bench_statics_two_point.py``
"""

from __future__ import annotations

import importlib.metadata
import os
import platform
import statistics
import time

import numpy as np

from cablebody.statics.catenary import solve_catenary

os.environ.setdefault("PYTHONBREAKPOINT", "0")  # MoorPy calls breakpoint() (PEERS.md)

NUMBER = 200
REPEAT = 7

# span (m), height (m), length (m), weight in water (N/m), EA (N), seabed, friction
LINES = {
    "fully suspended": (400.0, 200.0, 500.0, 1000.0, 1e9, False, 0.0),
    "U-shaped": (300.0, 50.0, 500.0, 800.0, 5e8, False, 0.0),
    "seabed, frictionless": (800.0, 150.0, 900.0, 1200.0, 2e9, True, 0.0),
    "seabed, friction 0.6": (800.0, 150.0, 900.0, 1200.0, 2e9, True, 0.6),
    "seabed, slack anchor": (760.0, 150.0, 900.0, 1200.0, 2e9, True, 1.0),
    "nearly taut": (480.0, 130.0, 500.0, 500.0, 1e9, False, 0.0),
    "stretched": (600.0, 150.0, 615.0, 300.0, 1e8, False, 0.0),
    "buoyant": (100.0, 50.0, 130.0, -200.0, 1e8, False, 0.0),
}


def per_solve(call) -> tuple[float, float]:
    """Minimum and median wall time of one call, s."""
    times = []
    for _ in range(REPEAT):
        start = time.perf_counter()
        for _ in range(NUMBER):
            call()
        times.append((time.perf_counter() - start) / NUMBER)
    return min(times), statistics.median(times)


def main() -> None:
    from moorpy.Catenary import catenary

    print(
        f"cablebody solve_catenary vs MoorPy {importlib.metadata.version('moorpy')} catenary; "
        f"Python {platform.python_version()}, {platform.machine()}; "
        f"{NUMBER} solves x {REPEAT} repeats"
    )
    header = (
        f"{'line':22} {'cablebody us':>14} {'MoorPy 1e-6 us':>15} {'ratio':>6} "
        f"{'MoorPy 1e-9 us':>15} {'ratio':>6} {'force diff':>11}"
    )
    print(header)
    print("-" * len(header))
    ratios = []
    for name, (span, height, length, weight, ea, seabed, friction) in LINES.items():
        seabed_code = friction if seabed else -10 * length  # < 0: seabed out of reach

        def ours(
            span=span,
            height=height,
            length=length,
            weight=weight,
            ea=ea,
            seabed=seabed,
            friction=friction,
        ):
            return solve_catenary(span, height, length, weight, 1 / ea, seabed, friction)

        def theirs(
            tol, span=span, height=height, length=length, weight=weight, ea=ea, code=seabed_code
        ):
            return catenary(span, height, length, ea, weight, CB=code, Tol=tol, MaxIter=200)

        solution = ours()
        forces = np.concatenate([solution.anchor_force, solution.fairlead_force])
        reference = np.array(theirs(1e-9)[:4], dtype=float)
        difference = np.abs(forces - reference).max() / solution.fairlead_tension
        cb_min, cb_med = per_solve(ours)
        mp_min, mp_med = per_solve(lambda: theirs(1e-6))
        tight_min, tight_med = per_solve(lambda: theirs(1e-9))
        ratios.append(mp_med / cb_med)
        print(
            f"{name:22} {cb_min * 1e6:6.1f}/{cb_med * 1e6:6.1f} "
            f"{mp_min * 1e6:7.1f}/{mp_med * 1e6:6.1f} {mp_med / cb_med:6.1f} "
            f"{tight_min * 1e6:7.1f}/{tight_med * 1e6:6.1f} {tight_med / cb_med:6.1f} "
            f"{difference:11.1e}"
        )
    print("(times: min/median per solve; ratio: MoorPy median / cablebody median;")
    print(" force diff: max |F_cablebody - F_MoorPy(Tol 1e-9)| / fairlead tension)")
    print(f"MoorPy (Tol 1e-6) is {min(ratios):.1f}-{max(ratios):.1f} times slower per solve")
    end_to_end()


def end_to_end() -> None:
    """The whole public path, ``cb.statics(case)`` on a validated case: the solve plus the
    result (201 points along the line), against MoorPy's catenary for the same line."""
    from moorpy.Catenary import catenary

    import cablebody as cb

    case = cb.Case.model_validate(
        {
            "fluid": {"density": 1025.0, "gravity": 9.81},
            "cable": {
                "length": 250.0,
                "diameter": 0.1,
                "mass_per_length": 30.0,
                "axial_stiffness": 1e9,
            },
            "ends": {"anchor": [-200.0, -80.0], "fairlead": [0.0, -2.0]},
            "seabed": {"friction": 0.5},
        }
    )
    weight = case.cable.properties(1025.0, 9.81).weight_in_fluid
    ours = per_solve(lambda: cb.statics(case))
    theirs = per_solve(lambda: catenary(200.0, 78.0, 250.0, 1e9, weight, CB=0.5, Tol=1e-6))
    print(
        f"end to end, cb.statics(case) on the issue's mooring: {ours[1] * 1e6:.0f} us "
        f"(median) vs MoorPy catenary {theirs[1] * 1e6:.0f} us: ratio {theirs[1] / ours[1]:.1f}"
    )


if __name__ == "__main__":
    main()
