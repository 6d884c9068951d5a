"""Sweeps on Dask (issue 6): one LocalCluster of two worker processes for this module.

The cluster is started here (no external service); the sweeps reach it by its address, as
``cablebody sweep --dask tcp://host:8786`` reaches a remote scheduler. References: the same
sweeps on the serial executor, which must be bit-identical.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
import xarray as xr

import cablebody as cb
from cablebody.sweep import ANALYSES, Analysis, Checkpoint, sweep

distributed = pytest.importorskip("dask.distributed")

EXAMPLES = Path(__file__).parent.parent / "examples"


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as local:
        yield local


@pytest.fixture(scope="module")
def towed():
    return cb.load_case(EXAMPLES / "hopland_HA_0.566.toml")


def test_dask_statics_sweep_is_bit_identical_to_serial_and_processes(cluster, towed):
    grid = {"cable.length": ["200 m", "300 m", "400 m"], "tow.speed": [0.5, 1.0, "2 knot"]}
    serial = sweep(towed, grid, executor="serial", progress=False)
    processes = sweep(towed, grid, executor="processes", workers=2, progress=False)
    dask = sweep(
        towed, grid, executor="dask", address=cluster.scheduler_address, chunk=1, progress=False
    )
    xr.testing.assert_identical(serial.dataset, processes.dataset)
    xr.testing.assert_identical(serial.dataset, dask.dataset)


def test_dask_stability_sweep_with_a_failing_point_is_identical(cluster):
    kite = cb.load_case(EXAMPLES / "delaurier_kite.toml")
    grid = {"cable.length": [0.4, 0.6], "fluid.current": [3.0, 12.0]}  # 3 m/s fails
    outputs = ["real_lateral", "damping_ratio_lateral", "stable_lateral"]
    serial = sweep(kite, grid, "stability", outputs, executor="serial", progress=False)
    dask = sweep(
        kite, grid, "stability", outputs, address=cluster.scheduler_address, progress=False
    )
    xr.testing.assert_identical(serial.dataset, dask.dataset)
    assert np.isnan(dask["real_lateral"].values[:, 0]).all()
    assert all(dask["error"].values[:, 0])


def _dies_once(case, options):
    """The statics; the first run at ``options["die_at"]`` kills its worker process."""
    if case.cable.length == options["die_at"]:
        marker = Path(options["marker"])
        if not marker.exists():
            marker.write_text("killed")
            os._exit(1)  # the worker process is gone; its nanny starts another
    result = cb.statics(case)
    with open(options["log"], "a") as log:
        log.write(f"{case.cable.length!r}\n")
    return result


def _top_tension(result, options):
    return result.top_tension


def test_a_killed_dask_worker_loses_no_point(cluster, towed, tmp_path):
    dies_once = Analysis(
        "statics", _dies_once, {"top_tension": _output()}, ANALYSES["statics"].failures
    )
    lengths = [100.0 + 25.0 * k for k in range(10)]
    log, folder = tmp_path / "runs.log", tmp_path / "points"
    options = {"log": str(log), "die_at": 200.0, "marker": str(tmp_path / "died")}
    dataset = sweep(
        towed,
        {"cable.length": lengths},
        dies_once,
        options=options,
        address=cluster.scheduler_address,
        chunk=1,
        checkpoint=folder,
        progress=False,
    )
    assert (tmp_path / "died").exists()
    assert sorted(Checkpoint(folder).records()) == list(range(10))
    reference = sweep(
        towed,
        {"cable.length": lengths},
        "statics",
        ["top_tension"],
        executor="serial",
        progress=False,
    )
    np.testing.assert_array_equal(dataset["top_tension"].values, reference["top_tension"].values)
    # Every point ran to completion; the scheduler reran the lost point and any result held
    # in the dead worker's memory that had not been gathered yet.
    runs = [float(v) for v in log.read_text().split()]
    assert set(runs) == set(lengths) and len(runs) - len(lengths) <= 4


def _output():
    from cablebody.sweep import Output

    return Output(_top_tension, "N", "top tension")
