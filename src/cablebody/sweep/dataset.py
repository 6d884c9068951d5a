"""The result of a sweep as an :class:`xarray.Dataset`.

One dimension per swept parameter (named by its dotted path, with the SI values as the
coordinate), or a ``point`` dimension for an explicit list of points with one coordinate
per parameter. One variable per output, with ``units`` and ``long_name``, and ``error``:
the one-line message of each failed point (``""`` elsewhere).
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from ..case import Case
from .checkpoint import PointRecord
from .grid import SweepGrid
from .outputs import Analysis

if TYPE_CHECKING:
    import xarray as xr

__all__ = ["failures", "sweep_dataset"]


def sweep_dataset(
    case: Case,
    grid: SweepGrid,
    analysis: Analysis,
    outputs: tuple[str, ...],
    records: Mapping[int, PointRecord],
    options: Mapping | None = None,
) -> xr.Dataset:
    """Assemble the records of every point (by index, whatever order they arrived in)."""
    import xarray as xr

    from ..io.datasets import cablebody_version

    shape = grid.shape
    dims = ("point",) if grid.explicit else grid.parameters
    values = {name: np.full(grid.size, np.nan) for name in outputs}
    errors = np.full(grid.size, "", dtype=object)
    for index in range(grid.size):
        record = records.get(index)
        if record is None:
            errors[index] = "not computed"
            continue
        for name in outputs:
            values[name][index] = record.values[name]
        errors[index] = record.error
    data = {
        name: (dims, values[name].reshape(shape), {
            "units": analysis.outputs[name].units,
            "long_name": analysis.outputs[name].long_name,
        })
        for name in outputs
    }
    data["error"] = (dims, errors.reshape(shape).astype(str), {
        "long_name": "why the point failed (empty where it succeeded)",
    })
    coords = {}
    for path, si, units in zip(grid.parameters, grid.coordinates, grid.units, strict=True):
        attrs = {"units": units, "long_name": path}
        if grid.explicit:
            coords[path] = ("point", si, attrs)
        else:
            coords[path] = (path, si, attrs)
    if grid.explicit:
        coords["point"] = ("point", np.arange(grid.size), {"long_name": "point number"})
    attrs = {
        "title": f"cablebody sweep: {analysis.name}",
        "analysis": analysis.name,
        "parameters": " ".join(grid.parameters),
        "failed_points": int(sum(1 for e in errors if e)),
        "cablebody_version": cablebody_version(),
        "case": json.dumps(case.model_dump(mode="json", exclude_none=True)),
    }
    if options:
        attrs["options"] = json.dumps({k: str(v) for k, v in options.items()})
    return xr.Dataset(data, coords=coords, attrs=attrs)


def failures(dataset: xr.Dataset) -> dict[str, int]:
    """Failure messages and how many points failed with each (most frequent first)."""
    counts: dict[str, int] = {}
    for message in np.asarray(dataset["error"].values).ravel():
        if message:
            counts[str(message)] = counts.get(str(message), 0) + 1
    return dict(sorted(counts.items(), key=lambda item: -item[1]))
