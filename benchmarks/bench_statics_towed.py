"""Towed cable in a sheared current: cost of cablebody's statics against its accuracy.

MoorPy cannot model a towed cable (its current folds into a tilted weight, PEERS.md), so
this benchmark measures cablebody alone: wall time per solve at the tolerance that gives
the accuracy of a 100-segment lumped model (about 1e-4 relative, segments' 1/N^2 error)
and at the default tolerance, against a reference at rtol = 1e-13.

Run: ``.venv/bin/python benchmarks/bench_statics_towed.py``
"""

from __future__ import annotations

import time

import cablebody as cb

CASE = {
    "fluid": {
        "density": 1025.0,
        "current": {"depth": [0.0, 50.0, 150.0, 300.0], "speed": [0.6, 0.3, 0.1, 0.0]},
    },
    "cable": {
        "length": 300.0,
        "diameter": 0.0332,
        "weight_in_air": 26.49,
        "weight_in_water": 17.76,
        "drag": {"law": "normal-tangential", "normal": 1.649, "tangential": 0.005},
    },
    "body": {"mass": 500.0, "volume": 0.2, "drag_coefficient": 0.9, "reference_area": 0.4},
    "tow": {"speed": 1.235},
}


def timed(case, repeat=20):
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        result = cb.statics(case)
        best = min(best, time.perf_counter() - start)
    return best, result


def main() -> None:
    base = cb.Case.model_validate(CASE)
    reference = cb.statics(base.replace({"statics.rtol": 1e-13}))
    print("towed HA cable + body in a sheared current (4-level table), 300 m")
    print(f"{'rtol':>8} {'time/solve (ms)':>16} {'top tension error':>18} {'layback error':>14}")
    for rtol in (1e-5, 1e-6, 1e-8, 1e-11):
        seconds, result = timed(base.replace({"statics.rtol": rtol}))
        t_err = abs(result.top_tension / reference.top_tension - 1)
        x_err = abs(result.layback / reference.layback - 1)
        print(f"{rtol:8.0e} {seconds * 1e3:16.2f} {t_err:18.1e} {x_err:14.1e}")


if __name__ == "__main__":
    main()
