"""Force operators of a curved mooring line in a sheared current at 500 frequencies.

Issue 5's target: 500 frequencies for a curved cable in current resolved to 1e-6 in under
2 s. The case is ``examples/mooring_depth_current.toml`` (544 m wire in 200 m of water,
current 1.0 -> 0.1 m/s with depth, Breslin's drag law), 0.01-3 rad/s (up to ~4 transverse
wavelengths along the line). Timed: the in-plane force operators (``K(i omega)``, 2 x 2)
by each transfer method of :class:`cablebody.linear.LinearCable`; error: the largest
entry difference, relative to each frequency's largest entry, from a reference by
``solve_ivp`` (DOP853) at rtol 1e-11. No peer code computes cable force operators in the
frequency domain (MoorPy is quasi-static; MoorDyn is a time-domain code), so this
measures cablebody alone; one statics solve (~0.1 s) is not included.

Run: ``.venv/bin/python benchmarks/bench_frequency.py``
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

import cablebody as cb
from cablebody.linear import LinearCable

CASE = Path(__file__).parent.parent / "examples" / "mooring_depth_current.toml"
OMEGA = np.linspace(0.01, 3.0, 500)


def _error(impedance, reference) -> float:
    scale = np.abs(reference).max(axis=(1, 2))[:, None, None]
    return float(np.max(np.abs(impedance - reference) / scale))


def _timed(function, repeats: int = 3):
    best, value = np.inf, None
    for _ in range(repeats):
        start = time.perf_counter()
        value = function()
        best = min(best, time.perf_counter() - start)
    return best, value


def main() -> None:
    cable = LinearCable.from_statics(cb.statics(cb.load_case(CASE)))
    lam = 1j * OMEGA
    start = time.perf_counter()
    reference = cable.end_impedance(lam, method="ode", rtol=1e-11)
    print(f"reference (solve_ivp DOP853, rtol 1e-11): {time.perf_counter() - start:.1f} s")
    rows = [
        ("magnus", {"method": "magnus", "rtol": 1e-6, "points": 16}),
        ("magnus", {"method": "magnus", "rtol": 1e-6, "points": 33}),
        ("magnus", {"method": "magnus", "rtol": 1e-8, "points": 16}),
        ("segments (DeLaurier TN 68)", {"method": "segments", "segments": 64}),
        ("segments (DeLaurier TN 68)", {"method": "segments", "segments": 512}),
        ("ode (solve_ivp)", {"method": "ode", "rtol": 1e-7, "points": 17}),
    ]
    print(f"{'method':<28} {'setting':<16} {'time (s)':>9} {'max rel. error':>15}")
    for name, options in rows:
        repeats = 1 if options["method"] == "ode" else 3
        seconds, impedance = _timed(lambda o=options: cable.end_impedance(lam, **o), repeats)
        setting = ", ".join(f"{k}={v:g}" for k, v in options.items() if k != "method")
        print(f"{name:<28} {setting:<16} {seconds:9.3f} {_error(impedance, reference):15.2e}")


if __name__ == "__main__":
    main()
