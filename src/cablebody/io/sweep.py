"""The points of a sweep as a labelled Dataset.

One dimension per swept parameter (named by its dotted path, with the SI values as the
coordinate), or a ``point`` dimension for an explicit list of points with one coordinate
per parameter. One variable per output, labelled by the analysis's
:class:`~cablebody.sweep.Output` (its units and long name), and ``error``: the one-line
message of each failed point (``""`` elsewhere). A failed point is NaN.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from .datasets import labelled_dataset, provenance_attrs
from .variables import Variable

if TYPE_CHECKING:
    import xarray as xr

    from ..case import Case
    from ..sweep.checkpoint import PointRecord
    from ..sweep.grid import SweepGrid
    from ..sweep.outputs import Analysis

__all__ = ["sweep_dataset"]


def sweep_dataset(
    case: Case,
    grid: SweepGrid,
    analysis: Analysis,
    outputs: tuple[str, ...],
    records: Mapping[int, PointRecord],
    options: Mapping | None = None,
) -> xr.Dataset:
    """Assemble the records of every point (by index, whatever order they arrived in).

    A point without a record is NaN with the error ``"not computed"``.
    """
    dims = ("point",) if grid.explicit else grid.parameters
    values = {name: np.full(grid.size, math.nan) for name in outputs}
    errors = np.full(grid.size, "", dtype=object)
    for index in range(grid.size):
        record = records.get(index)
        if record is None:
            errors[index] = "not computed"
            continue
        for name in outputs:
            values[name][index] = record.values[name]
        errors[index] = record.error
    data = {name: (dims, values[name].reshape(grid.shape)) for name in outputs}
    data["error"] = (dims, errors.reshape(grid.shape).astype(str))
    declared = {
        name: Variable(analysis.outputs[name].units, analysis.outputs[name].long_name)
        for name in outputs
    }
    coords = {}
    for path, si, units in zip(grid.parameters, grid.coordinates, grid.units, strict=True):
        coords[path] = ("point" if grid.explicit else path, si)
        declared[path] = Variable(units, path)
    if grid.explicit:
        coords["point"] = ("point", np.arange(grid.size))
    attrs = {
        "title": f"cablebody sweep: {analysis.name}",
        "analysis": analysis.name,
        "parameters": " ".join(grid.parameters),
        "failed_points": int(sum(1 for e in errors if e)),
        **provenance_attrs(case),
    }
    if options:
        attrs["options"] = json.dumps({k: str(v) for k, v in options.items()})
    return labelled_dataset(data, coords, attrs, declared=declared)
