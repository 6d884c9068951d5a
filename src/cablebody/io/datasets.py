"""Results as labelled :class:`xarray.Dataset` objects, and NetCDF files of them.

A Dataset written by cablebody says what it is: each variable carries ``units`` and
``long_name``, and the global attributes hold the end values, the configuration, the
solver, the cablebody version and the whole case (as JSON, in SI), so that
``case_from_dict(json.loads(ds.attrs["case"]))`` rebuilds the problem that was solved.
"""

from __future__ import annotations

import json
from importlib import metadata
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import xarray as xr

if TYPE_CHECKING:
    from ..statics.result import StaticsResult

__all__ = ["NETCDF_ENGINE", "cablebody_version", "statics_dataset", "write_netcdf"]

#: The xarray engine used for NetCDF files. scipy writes NetCDF 3 in pure Python, so no
#: compiled netCDF or HDF5 library is needed (h5netcdf would need h5py).
NETCDF_ENGINE = "scipy"

_CONVENTIONS = (
    "x horizontal (along the stream), z up, m; s is the unstretched arc length from the "
    "bottom end (free end, towed body or anchor, s = 0) to the top end (towing point, "
    "tethered body or fairlead, s = length); angle is that of the tangent, pointing from "
    "bottom to top, from the +x axis; tension is the effective tension "
    "(docs/theory/statics.md)"
)


def cablebody_version() -> str:
    """The installed cablebody version (``"unknown"`` when run from an uninstalled tree)."""
    try:
        return metadata.version("cablebody")
    except metadata.PackageNotFoundError:
        return "unknown"


def statics_dataset(result: StaticsResult) -> xr.Dataset:
    """A statics result as a Dataset over arc length.

    Parameters
    ----------
    result : StaticsResult

    Returns
    -------
    xarray.Dataset
        Dimension ``s`` (unstretched arc length from the bottom end, m) and variables
        ``x``, ``z`` (m), ``tension``, ``wall_tension`` (N) and ``angle`` (rad), each with
        ``units`` and ``long_name``. Global attributes: the keys of ``result.summary()``
        (SI), ``solver``, ``iterations``, ``residual`` (m), ``cablebody_version``,
        ``conventions`` and ``case`` (the case as a JSON string, SI values).
    """
    s = np.asarray(result.arc_length, float)
    variables = {
        "x": (result.x, "m", "horizontal position"),
        "z": (result.z, "m", "height (positive up)"),
        "tension": (result.tension, "N", "effective tension"),
        "wall_tension": (result.wall_tension, "N", "wall (true) tension"),
        "angle": (result.angle, "rad", "tangent angle from the horizontal, bottom to top"),
    }
    data_vars = {
        name: ("s", np.asarray(values, float), {"units": units, "long_name": long_name})
        for name, (values, units, long_name) in variables.items()
    }
    s_attrs = {"units": "m", "long_name": "unstretched arc length from the bottom end"}
    coords = {"s": ("s", s, s_attrs)}
    attrs: dict[str, str | float | int] = {
        "title": f"cablebody statics: {result.configuration.value} cable",
        **result.summary(),
        "solver": result.solver,
        "iterations": int(result.iterations),
        "residual": float(result.residual),
        "cablebody_version": cablebody_version(),
        "conventions": _CONVENTIONS,
        "case": json.dumps(result.case.model_dump(mode="json", exclude_none=True)),
    }
    return xr.Dataset(data_vars, coords=coords, attrs=attrs)


def write_netcdf(dataset: xr.Dataset, path: str | Path) -> Path:
    """Write a Dataset to a NetCDF file without a compiled netCDF library.

    Parameters
    ----------
    dataset : xarray.Dataset
        Real-valued variables; attributes that are strings, numbers or arrays of numbers.
    path : str or Path
        The file to write (overwritten if it exists).

    Returns
    -------
    Path
        The path written.

    Raises
    ------
    TypeError
        If a variable is complex (NetCDF 3 has no complex type): store its real and
        imaginary parts as two variables.
    OSError
        If the file cannot be written.
    """
    complex_names = [
        name for name, variable in dataset.variables.items() if np.iscomplexobj(variable.values)
    ]
    if complex_names:
        raise TypeError(
            f"write_netcdf: variables {', '.join(map(str, complex_names))} are complex; "
            "NetCDF 3 has no complex type, store their real and imaginary parts separately"
        )
    path = Path(path)
    dataset.to_netcdf(path, engine=NETCDF_ENGINE)
    return path
