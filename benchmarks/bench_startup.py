"""Start-up and per-call overhead: what a new user waits for, side by side with MoorPy.

Measured in one run, interleaved, as ratios (the machine is shared, so only ratios within
one run mean anything):

1. Cold-ish process times (each a fresh ``python``; the disk is warm after the first of
   ``REPEAT`` runs; minimum and median): ``python -c pass`` (the floor), ``import
   cablebody``, ``import moorpy``, ``cablebody --help``, ``cablebody statics CASE --json``
   on a towed and a two-point case (unit factors already in the cache file).
2. In-process: ``cb.statics(case)`` of a two-point line against its own closed-form solve
   (``solve_catenary`` on the same line, the same tolerance) and MoorPy's
   ``Catenary.catenary`` on the same line at ``Tol = 1e-9`` m.

Targets (issue 9): ``import cablebody`` < 0.3 s, ``cablebody --help`` < 0.5 s,
``cablebody statics CASE --json`` < 1 s; ``cb.statics`` within 2x of its own solve.

Run: ``.venv/bin/python benchmarks/bench_startup.py``
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

os.environ.setdefault("PYTHONBREAKPOINT", "0")  # MoorPy calls breakpoint() (PEERS.md)

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = Path(sys.executable).parent / "cablebody"
TOWED = ROOT / "examples" / "hopland_HA_0.566.toml"
TWO_POINT = ROOT / "examples" / "chain_catenary.toml"
REPEAT = 7


def wall(command: list[str]) -> tuple[float, float]:
    """Minimum and median wall time of a fresh process, s."""
    times = []
    for _ in range(REPEAT):
        start = time.perf_counter()
        done = subprocess.run(command, capture_output=True, text=True)
        times.append(time.perf_counter() - start)
        if done.returncode != 0:
            raise SystemExit(f"{' '.join(map(str, command))} failed: {done.stderr.strip()}")
    return min(times), statistics.median(times)


def processes() -> None:
    python = sys.executable
    rows = {
        "python -c pass": [python, "-c", "pass"],
        "import cablebody": [python, "-c", "import cablebody"],
        "import moorpy": [python, "-c", "import moorpy"],
        "cablebody --help": [str(SCRIPT), "--help"],
        "cablebody statics TOWED --json": [str(SCRIPT), "statics", str(TOWED), "--json"],
        "cablebody statics TWO-POINT --json": [str(SCRIPT), "statics", str(TWO_POINT), "--json"],
    }
    subprocess.run(rows["cablebody statics TOWED --json"], capture_output=True)  # fill caches
    measured = {name: wall(command) for name, command in rows.items()}
    floor = measured["python -c pass"][0]
    moorpy = measured["import moorpy"][0]
    print(f"{'process':38s} {'min s':>7s} {'median s':>9s} {'- floor s':>10s} {'/ moorpy':>9s}")
    for name, (low, median) in measured.items():
        print(f"{name:38s} {low:7.3f} {median:9.3f} {low - floor:10.3f} {low / moorpy:9.2f}")


def in_process() -> None:
    from bench_statics_two_point import per_solve  # the same timing loop, one copy
    from moorpy.Catenary import catenary

    import cablebody as cb
    from cablebody.statics.catenary import solve_catenary

    case = cb.load_case(TWO_POINT)
    props = case.cable.properties(case.fluid.density, case.fluid.gravity)
    anchor, fairlead = case.ends.anchor, case.ends.fairlead
    span, height = abs(fairlead[0] - anchor[0]), fairlead[1] - anchor[1]
    length, weight = case.cable.length, props.weight_in_fluid
    ea = 1.0 / props.compliance if props.compliance else 1e15
    rtol = min(case.statics.rtol, 1e-12)

    def ours_solve():
        return solve_catenary(span, height, length, weight, compliance=props.compliance,
                              seabed=case.seabed is not None, rtol=rtol)

    def theirs():
        return catenary(span, height, length, ea, weight, CB=-1e3 if case.seabed is None else 0,
                        Tol=1e-9, MaxIter=200)

    cb.statics(case)
    statics_time = per_solve(lambda: cb.statics(case))
    solve_time = per_solve(ours_solve)
    moorpy_time = per_solve(theirs)
    title = f"in-process (two-point, {TWO_POINT.name})"
    print(f"\n{title:46s} {'min us':>8s} {'median us':>10s}")
    for name, (low, median) in {"cb.statics(case)": statics_time,
                                "its solve_catenary": solve_time,
                                "MoorPy Catenary.catenary (Tol 1e-9)": moorpy_time}.items():
        print(f"{name:46s} {low * 1e6:8.1f} {median * 1e6:10.1f}")
    print(f"cb.statics / its own solve: {statics_time[1] / solve_time[1]:.2f} (target <= 2); "
          f"MoorPy catenary / cb.statics: {moorpy_time[1] / statics_time[1]:.2f}")


if __name__ == "__main__":
    processes()
    in_process()
