"""Cost of the lumped-mass engine against the number of elements (issue 11, item 4).

What it measures: the wall time per simulated second of ``cablebody.transient.lumped.
simulate`` for n = 8 ... 512 elements, at one accuracy (``rtol``), on two systems:

1. the chain catenary in a 0.5 m/s current (``examples/chain_mooring_current.toml``:
   428 m of 76 mm chain, EA 4.9e8 N) with a 0.5 m fairlead heave at a 12.6 s period,
   faded in over 10 s, 60 s simulated: extensible, axially stiff (the axial wave crosses
   an element of the 512-element line in 0.4 ms);
2. Vaz & Patel's HA manoeuvre (``examples/hopland_HA_accelerating_linear.toml``: the
   inextensible 300 m cable towed from 0.566 to 1.235 m/s), the first 300 s, in the
   ship's accelerating frame.

For each n: steps, Newton iterations, wall time (best of ``REPEAT``), and the fitted
exponent ``p`` of ``cost ~ n^p`` (least squares on log-log over all n, and over n >= 64,
where the fixed Python cost per step no longer dominates). Target: ``p <= 1.2``. The
linked-element transient (``cb.transient``: Radau with its dense Jacobian) runs the
manoeuvre beside it up to 64 elements, both against the same reference, for the ratio.

Run: ``.venv/bin/python benchmarks/bench_transient_lumped.py``
"""

from __future__ import annotations

import platform
from pathlib import Path

import numpy as np
from bench_frequency import _timed

import cablebody as cb
from cablebody.line import line_of
from cablebody.transient.lumped import HarmonicMotion, simulate

EXAMPLES = Path(__file__).parent.parent / "examples"
ELEMENTS = (8, 16, 32, 64, 128, 256, 512)
REPEAT = 2
RTOL = 1e-4


def heaving_chain():
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    top = line_of(case).top
    motion = HarmonicMotion(tuple(top), (0.0, 0.0, 0.5), 0.5, ramp=10.0)
    return case, 60.0, {"motion": motion}


def manoeuvre():
    case = cb.load_case(EXAMPLES / "hopland_HA_accelerating_linear.toml")
    profile = case.tow.speed_profile

    def frame(t):
        return (
            np.array([float(profile.speed(t)), 0.0, 0.0]),
            np.array([float(profile.acceleration(t)), 0.0, 0.0]),
        )

    return case, 300.0, {"frame": frame}


def timed(call):
    """Best wall time of ``REPEAT`` calls and the last call's value."""
    return _timed(call, REPEAT)


def exponent(n, cost) -> float:
    return float(np.polyfit(np.log(n), np.log(cost), 1)[0])


def table(name, system):
    case, duration, drive = system()
    print(f"\n{name}: {duration:.0f} s simulated, rtol {RTOL:g}")
    print("| n | steps | Newton iterations | wall s | s per simulated s |")
    print("| --- | --- | --- | --- | --- |")
    costs = []
    for n in ELEMENTS:
        wall, result = timed(lambda n=n: simulate(case, duration, elements=n, rtol=RTOL, **drive))
        stats = result.statistics
        costs.append(wall / duration)
        print(
            f"| {result.elements} | {stats['steps']} | {stats['newton_iterations']} | "
            f"{wall:.3f} | {wall / duration:.2e} |"
        )
    n = np.array(ELEMENTS, float)
    costs = np.array(costs)
    large = n >= 64
    print(
        f"fitted exponent: {exponent(n, costs):.2f} (all n), "
        f"{exponent(n[large], costs[large]):.2f} (n >= 64)"
    )


def linked_element_ratio():
    """The manoeuvre by both engines, output every second, each error the largest top
    tension difference from the lumped engine at rtol 1e-8 (same n), relative to the final
    tension: the two discretise the same physics (half of each element's loads at its
    pins, inextensible links) and agree to that reference's accuracy."""
    case, duration, drive = manoeuvre()
    final = cb.statics(case.replace({"tow.speed": "1.235 m/s"})).top_tension
    print(
        "\nthe manoeuvre, lumped (rtol 1e-5) and linked-element (cb.transient, Radau, its"
        " default rtol 1e-6), same run"
    )
    print("| n | lumped s | lumped error | linked-element s | linked-element error | ratio |")
    print("| --- | --- | --- | --- | --- | --- |")
    for n in ELEMENTS[:4]:
        options = {"elements": n, "output_interval": 1.0, **drive}
        reference = simulate(case, duration, rtol=1e-8, **options).top_tension
        lumped_wall, lumped = timed(lambda o=options: simulate(case, duration, rtol=1e-5, **o))
        linked_wall, linked = timed(
            lambda n=n: cb.transient(case, elements=n, end_time=duration, output_interval=1.0)
        )
        lumped_error = np.max(np.abs(lumped.top_tension - reference)) / final
        linked_error = np.max(np.abs(linked.top_tension - reference)) / final
        print(
            f"| {n} | {lumped_wall:.3f} | {lumped_error:.1e} | {linked_wall:.3f} | "
            f"{linked_error:.1e} | {linked_wall / lumped_wall:.0f} |"
        )


if __name__ == "__main__":
    print(f"Python {platform.python_version()}, {platform.machine()}")
    table("chain catenary, fairlead heave", heaving_chain)
    table("HA manoeuvre (inextensible, accelerating frame)", manoeuvre)
    linked_element_ratio()
