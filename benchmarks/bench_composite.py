"""A three-section mooring with a clump weight: cablebody's statics against a MoorPy System.

The line (still water: MoorPy has no current on its lines, PEERS.md) is the chain-
polyester-chain of ``examples/chain_polyester_chain_mooring.toml``: 250 m of 76 mm chain
from an anchor on the seabed 150 m down, 480 m of polyester, 50 m of chain to a fairlead
15 m down, 770 m away; a 5 t clump weight (0.64 m^3 of steel) at the chain-polyester
joint, which then hangs about 12 m above the seabed. Frictionless seabed (a MoorPy System
drops its lines' friction coefficients, tests/test_moorpy_composite.py).

MoorPy is a System of three lines joined at two free points (the clump a point mass with
volume), first guess on the chord, solved by ``System.solveEquilibrium(tol)``, ``tol``
an absolute tolerance on the point positions (m). cablebody is ``cb.statics(case)`` at
``[statics] rtol``: in still water the piecewise elastic catenary, solved to round-off
whatever the rtol (``statics/composite.py``); the shooting (``method = "shooting"``, the
line's equations integrated) is timed beside it, outside the ratios. In one run:

1. a converged reference: cablebody at ``rtol = 1e-13`` (and MoorPy at ``tol = 1e-10`` m,
   whose difference from it is printed);
2. per solve: the case or System already built, the solve only (MoorPy's free points put
   back on their first guess before each solve, so that it iterates from the same start
   every time); the error is the largest difference of the six end-force components from
   the reference, relative to the fairlead tension, and of the joint positions, relative
   to the line's length;
3. end to end: from plain numbers to the answer (cablebody: the case validated from a
   dict, then solved; MoorPy: the line types, points and lines added, initialised, then
   solved);
4. at equal accuracy (1e-6 and 1e-9), the cheapest setting of each code and the ratio.

Timings: best and median of ``REPEAT`` timings of ``NUMBER`` calls.

Run: ``.venv/bin/python benchmarks/bench_composite.py``
"""

from __future__ import annotations

import contextlib
import importlib.metadata
import io
import math
import os
import platform
import statistics
import timeit
import warnings

import numpy as np

import cablebody as cb

os.environ.setdefault("PYTHONBREAKPOINT", "0")  # MoorPy calls breakpoint() (PEERS.md)

NUMBER, REPEAT = 5, 7
DENSITY, GRAVITY = 1025.0, 9.81
CHAIN = {"diameter": 0.1368, "mass_per_length": 115.5, "axial_stiffness": 4.94e8}
POLYESTER = {"diameter": 0.1108, "mass_per_length": 13.31, "axial_stiffness": 8.45e7}
SECTIONS = ((CHAIN, 250.0), (POLYESTER, 480.0), (CHAIN, 50.0))
CLUMP = {"kind": "mass", "at": 250.0, "mass": 5000.0, "volume": 5000.0 / 7850.0}
ANCHOR, FAIRLEAD, DEPTH = (-770.0, 0.0, -150.0), (0.0, 0.0, -15.0), 150.0
LENGTH = math.fsum(length for _, length in SECTIONS)
JOINTS = (250.0, 730.0)  # arc lengths of the free points, m

CASE = {
    "fluid": {"density": DENSITY, "gravity": GRAVITY},
    "cable": {
        "sections": [{"length": length, **kind} for kind, length in SECTIONS],
        "attachments": [CLUMP],
    },
    "ends": {"anchor": list(ANCHOR), "fairlead": list(FAIRLEAD)},
    "seabed": {"friction": 0.0},
}


def timings(call, number: int = NUMBER, repeat: int = REPEAT) -> tuple[float, float]:
    """Best and median wall time of one call, s (``repeat`` timings of ``number`` calls)."""
    totals = timeit.repeat(call, number=number, repeat=repeat)
    return min(totals) / number, statistics.median(totals) / number


# ---------------------------------------------------------------------------- answers
def cablebody_answer(result) -> np.ndarray:
    """Anchor force, fairlead force (N) and joint positions (m), flattened (a joint that
    carries the clump is two of ``result.joints``, at one point)."""
    bottom, top = result.shape([0.0, LENGTH]).T
    positions = {joint.s: joint.position for joint in result.joints}.values()
    return np.concatenate([bottom[3] * bottom[4:7], -top[3] * top[4:7], *positions])


def moorpy_answer(system) -> np.ndarray:
    lines = system.lineList
    positions = [point.r for point in system.pointList if point.type == 0]
    return np.concatenate([lines[0].fA, lines[-1].fB, *positions])


def errors(answer: np.ndarray, reference: np.ndarray) -> tuple[float, float]:
    """Largest end-force difference / fairlead tension, largest joint-position
    difference / length."""
    tension = np.linalg.norm(reference[3:6])
    difference = np.abs(answer - reference)
    return difference[:6].max() / tension, difference[6:].max() / LENGTH


# ---------------------------------------------------------------------------- MoorPy
def moorpy_system():
    """The line as a MoorPy System (built and initialised, not solved)."""
    import moorpy

    system = moorpy.System(depth=DEPTH, rho=DENSITY, g=GRAVITY)
    anchor, fairlead = np.array(ANCHOR), np.array(FAIRLEAD)
    system.addPoint(1, anchor)
    for s in JOINTS:
        clump = s == CLUMP["at"]
        system.addPoint(
            0,
            anchor + s / LENGTH * (fairlead - anchor),
            m=CLUMP["mass"] if clump else 0.0,
            v=CLUMP["volume"] if clump else 0.0,
        )
    system.addPoint(1, fairlead)
    for k, (kind, length) in enumerate(SECTIONS):
        name = f"section{k}"
        system.setLineType(  # MoorPy derives the weight in water from mass and d_vol
            dnommm=1e3 * kind["diameter"],
            name=name,
            mass=kind["mass_per_length"],
            d_vol=kind["diameter"],
            EA=kind["axial_stiffness"],
        )
        system.addLine(length, name, pointA=k + 1, pointB=k + 2)
    system.initialize()
    return system


def moorpy_solve(system, tol: float):
    with (
        warnings.catch_warnings(),
        contextlib.redirect_stdout(io.StringIO()),  # MoorPy prints its Newton diagnostics
    ):
        warnings.simplefilter("ignore")
        system.solveEquilibrium(tol=tol, maxIter=500)
    return system


def moorpy_from_guess(system, guesses, tol: float):
    """Put the free points back on their first guess, then solve."""
    for point, guess in zip(system.pointList[1:-1], guesses, strict=True):
        point.setPosition(guess)
    return moorpy_solve(system, tol)


# ---------------------------------------------------------------------------- main
def main() -> None:
    print(
        f"cablebody {cb.__version__} vs MoorPy {importlib.metadata.version('moorpy')}; "
        f"Python {platform.python_version()}, {platform.machine()}, "
        f"load average {os.getloadavg()[0]:.1f}; {NUMBER} calls x {REPEAT} timings"
    )
    case = cb.Case.model_validate(CASE)
    reference = cablebody_answer(cb.statics(case, rtol=1e-13))
    tight = moorpy_answer(moorpy_solve(moorpy_system(), 1e-10))
    force, position = errors(tight, reference)
    print(
        f"reference: cablebody rtol 1e-13; MoorPy tol 1e-10 m differs by {force:.1e} "
        f"(forces) and {position:.1e} (joint positions)"
    )
    free = [point.r.copy() for point in moorpy_system().pointList[1:-1]]

    print("\n| code | setting | per solve best / median (ms) | force error | position error |")
    print("| --- | --- | ---: | ---: | ---: |")
    tuned = {rtol: case.replace({"statics.rtol": rtol}) for rtol in (1e-4, 1e-8, 1e-11)}
    rows = [
        measured("cablebody", rtol, lambda c=c: cb.statics(c), cablebody_answer, reference)
        for rtol, c in tuned.items()
    ]
    shooting = {rtol: c.replace({"statics.method": "shooting"}) for rtol, c in tuned.items()}
    for rtol, c in shooting.items():  # the integration, not in the ratios below
        measured("shooting", rtol, lambda c=c: cb.statics(c), cablebody_answer, reference)
    system = moorpy_system()
    rows += [
        measured(
            "MoorPy",
            tol,
            lambda tol=tol: moorpy_from_guess(system, free, tol),
            moorpy_answer,
            reference,
        )
        for tol in (1e-2, 1e-4, 1e-6, 1e-8, 1e-10)
    ]

    print("\nat equal accuracy (per solve, medians)")
    for accuracy in (1e-6, 1e-9):
        cheapest = {}
        for code in ("cablebody", "MoorPy"):
            within = [row for row in rows if row[0] == code and row[3] <= accuracy]
            cheapest[code] = min(within, key=lambda row: row[2]) if within else None
        if None in cheapest.values():
            print(f"  {accuracy:g}: not reached by {[k for k, v in cheapest.items() if not v]}")
            continue
        ours, theirs = cheapest["cablebody"], cheapest["MoorPy"]
        print(
            f"  {accuracy:g}: cablebody rtol {ours[1]:g} {ours[2] * 1e3:.2f} ms, MoorPy tol "
            f"{theirs[1]:g} m {theirs[2] * 1e3:.2f} ms: MoorPy / cablebody = "
            f"{theirs[2] / ours[2]:.1f}"
        )
        end_to_end(ours[1], theirs[1])


def measured(code: str, setting: float, solve, answer, reference) -> tuple:
    """Time ``solve``, print its row; ``(code, setting, median s, force error)``."""
    best, median = timings(solve)
    force, position = errors(answer(solve()), reference)
    unit = "tol (m)" if code == "MoorPy" else "rtol"
    print(
        f"| {code} | {unit} {setting:g} | {best * 1e3:.2f} / {median * 1e3:.2f} | "
        f"{force:.1e} | {position:.1e} |"
    )
    return code, setting, median, force


def end_to_end(rtol: float, tol: float) -> None:
    """From plain numbers to the answer, at the settings of equal accuracy."""
    data = CASE | {"statics": {"rtol": rtol}}
    _, ours = timings(lambda: cb.statics(cb.Case.model_validate(data)))
    _, theirs = timings(lambda: moorpy_solve(moorpy_system(), tol))
    print(
        f"    end to end (build + solve, medians): cablebody {ours * 1e3:.2f} ms, "
        f"MoorPy {theirs * 1e3:.2f} ms: MoorPy / cablebody = {theirs / ours:.1f}"
    )


if __name__ == "__main__":
    main()
