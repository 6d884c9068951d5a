"""Sweeps: a 50 x 50 statics sweep and a 50 x 50 stability map, serial vs all local cores,
and the per-point overhead of the Dask executor against the process executor.

Cases: Hopland's cable HA (examples/hopland_HA_0.566.toml) over cable length 100-400 m and
tow speed 0.3-1.5 m/s (statics: top tension, angle, layback, depth), and DeLaurier's kite
(examples/delaurier_kite.toml) over cable length 1-4 ft and wind 4-15 m/s (stability:
least-damped lateral and longitudinal roots, stable flags). Each sweep is run once per
executor; every executor must give the same bits (checked). The Dask executor starts its
own LocalCluster of single-threaded worker processes (its start-up is timed separately).
The overhead per point is also measured on an analysis that does nothing, one point per
task, so that only the executor's bookkeeping is left.

Run: ``.venv/bin/python benchmarks/bench_sweep.py [--quick] [--map]`` (``--quick``: 20 x 20
grids; ``--map``: the stability map only).
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

import numpy as np
import xarray as xr

import cablebody as cb
from cablebody.sweep import Analysis, DaskExecutor, Output, ProcessExecutor, sweep

EXAMPLES = Path(__file__).parent.parent / "examples"


def _nothing(case, options):
    return None


def _zero(result, options):
    return 0.0


NOTHING = Analysis("nothing", _nothing, {"zero": Output(_zero, "", "zero")})


def timed(function):
    start = time.perf_counter()
    out = function()
    return time.perf_counter() - start, out


def run(name, case, grid, analysis, outputs, cores, cluster_address):
    points = int(np.prod([len(v) for v in grid.values()]))
    print(f"\n{name}: {points} points")
    runs = {}
    serial_time, serial = timed(lambda: sweep(case, grid, analysis, outputs,
                                              executor="serial", progress=False))
    runs["serial"] = serial_time
    process_time, processes = timed(lambda: sweep(case, grid, analysis, outputs,
                                                  executor=ProcessExecutor(cores),
                                                  progress=False))
    runs[f"processes ({cores})"] = process_time
    dask_time, dask = timed(lambda: sweep(case, grid, analysis, outputs,
                                          executor=DaskExecutor(cluster_address),
                                          progress=False))
    runs[f"dask ({cores} workers)"] = dask_time
    xr.testing.assert_identical(serial.dataset, processes.dataset)
    xr.testing.assert_identical(serial.dataset, dask.dataset)
    failed = serial.summary()["failed"]
    print(f"  {'executor':22} {'wall (s)':>9} {'per point (ms)':>15} {'speed-up':>9}")
    for label, seconds in runs.items():
        print(f"  {label:22} {seconds:9.2f} {1e3 * seconds / points:15.2f} "
              f"{serial_time / seconds:9.2f}")
    print(f"  identical on every executor; {failed} failed points")
    print(f"  Dask minus processes: {1e3 * (dask_time - process_time) / points:+.2f} ms/point")


def main(quick: bool = False, only_map: bool = False) -> None:
    from dask.distributed import LocalCluster

    n = 20 if quick else 50
    cores = os.cpu_count() or 1
    print(f"{cores} cores; grids of {n} x {n}")
    start = time.perf_counter()
    cluster = LocalCluster(n_workers=cores, threads_per_worker=1, processes=True,
                           dashboard_address=None)
    print(f"LocalCluster of {cores} processes started in {time.perf_counter() - start:.1f} s")
    try:
        towed = cb.load_case(EXAMPLES / "hopland_HA_0.566.toml")
        statics_grid = {} if only_map else {"cable.length": np.linspace(100.0, 400.0, n).tolist(),
                        "tow.speed": np.linspace(0.3, 1.5, n).tolist()}
        if statics_grid:
            run("statics, HA cable, length x speed", towed, statics_grid, "statics",
                ["top_tension", "top_angle", "layback", "depth"], cores,
                cluster.scheduler_address)

        kite = cb.load_case(EXAMPLES / "delaurier_kite.toml")
        map_grid = {"cable.length": np.linspace(0.3048, 4 * 0.3048, n).tolist(),
                    "fluid.current": np.linspace(4.0, 15.0, n).tolist()}
        run("stability map, kite, length x wind", kite, map_grid, "stability",
            ["real_lateral", "damping_ratio_lateral", "stable_lateral", "real_longitudinal",
             "damping_ratio_longitudinal", "stable_longitudinal"], cores,
            cluster.scheduler_address)

        if only_map:
            return
        grid = {"cable.length": np.linspace(100.0, 400.0, 1000).tolist()}
        print("\nexecutor overhead, an analysis that does nothing, one point per task:")
        for label, executor in (("processes", ProcessExecutor(cores)),
                                ("dask", DaskExecutor(cluster.scheduler_address))):
            seconds, _ = timed(lambda e=executor: sweep(towed, grid, NOTHING, executor=e,
                                                        chunk=1, progress=False))
            print(f"  {label:10} {1e3 * seconds / 1000:6.2f} ms/point")
    finally:
        cluster.close()


if __name__ == "__main__":
    main(quick="--quick" in sys.argv, only_map="--map" in sys.argv)
