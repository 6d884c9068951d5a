"""What every cablebody Dataset shares: labels from one table, provenance, NetCDF files.

A Dataset written by cablebody says what it is: each variable and coordinate carries the
``units`` and ``long_name`` of :data:`cablebody.io.variables.VARIABLES`
(:func:`labelled_dataset`), and the global attributes hold the cablebody version and the
whole case, as JSON in SI (:func:`provenance_attrs`), so that
``case_from_dict(json.loads(ds.attrs["case"]))`` rebuilds the problem that was solved.

Complex values (impedances, roots, RAOs) stay complex in memory. NetCDF has no complex
type, so :func:`write_netcdf` stores each complex variable as a real one with a trailing
``part`` dimension (``"real"``, ``"imag"``), and :func:`read_netcdf` merges them back, bit
for bit, as capytaine's ``separate_complex_values`` and ``merge_complex_values`` do.
Missing values are NaN, never a sentinel.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from importlib import metadata
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from .variables import VARIABLES, Variable

if TYPE_CHECKING:
    import xarray as xr

    from ..case import Case

__all__ = [
    "NETCDF_ENGINE",
    "PART",
    "cablebody_version",
    "failures",
    "grid_summary",
    "labelled_dataset",
    "merge_complex",
    "provenance_attrs",
    "read_netcdf",
    "read_only_dataset",
    "separate_complex",
    "write_netcdf",
]

#: The xarray engine used for NetCDF files. scipy writes NetCDF 3 in pure Python, so no
#: compiled netCDF or HDF5 library is needed (h5netcdf would need h5py).
NETCDF_ENGINE = "scipy"

#: The dimension that holds the real and imaginary parts of a complex variable in a file.
PART = "part"
_PARTS = ("real", "imag")


def cablebody_version() -> str:
    """The installed cablebody version (``"unknown"`` when run from an uninstalled tree)."""
    try:
        return metadata.version("cablebody")
    except metadata.PackageNotFoundError:
        return "unknown"


def provenance_attrs(case: Case | None = None) -> dict[str, str]:
    """``cablebody_version`` and, given a case, ``case``: the case as JSON (SI values)."""
    attrs = {"cablebody_version": cablebody_version()}
    if case is not None:
        attrs["case"] = json.dumps(case.model_dump(mode="json", exclude_none=True))
    return attrs


def labelled_dataset(
    data_vars: Mapping[str, tuple[Any, Any]],
    coords: Mapping[str, tuple[Any, Any]] | None = None,
    attrs: Mapping[str, Any] | None = None,
    declared: Mapping[str, Variable] | None = None,
) -> xr.Dataset:
    """A Dataset whose every variable and coordinate is labelled from the one table.

    Parameters
    ----------
    data_vars, coords : dict of str to (dims, values)
        The values are copied (the Dataset owns writable arrays; a result's stay
        read-only), complex ones kept complex.
    attrs : dict, optional
        Global attributes.
    declared : dict of str to Variable, optional
        Units and long names of names the Dataset defines itself (a sweep's outputs and
        swept parameters), looked up before :data:`VARIABLES`.

    Raises
    ------
    LookupError
        A name in neither ``declared`` nor :data:`VARIABLES` (a defect of the builder).
    """
    import xarray as xr

    def labelled(items):
        out = {}
        for name, (dims, values) in (items or {}).items():
            out[name] = (dims, np.array(values), _variable(name, declared).attrs())
        return out

    return xr.Dataset(labelled(data_vars), coords=labelled(coords), attrs=dict(attrs or {}))


def _variable(name: str, declared: Mapping[str, Variable] | None) -> Variable:
    if declared is not None and name in declared:
        return declared[name]
    try:
        return VARIABLES[name]
    except KeyError:
        raise LookupError(
            f"Dataset variable {name!r} is not in cablebody.io.variables.VARIABLES: give it "
            "its units and long_name there"
        ) from None


def failures(dataset: xr.Dataset) -> dict[str, int]:
    """The messages of the ``error`` variable and how many points failed with each (most
    frequent first); ``{}`` when every point succeeded."""
    counts: dict[str, int] = {}
    for message in np.asarray(dataset["error"].values).ravel():
        if message:
            counts[str(message)] = counts.get(str(message), 0) + 1
    return dict(sorted(counts.items(), key=lambda item: -item[1]))


def grid_summary(dataset: xr.Dataset) -> dict[str, Any]:
    """The summary of a Dataset over points with an ``error`` variable (a sweep or a
    stability map): ``dims``, ``sizes``, ``points``, ``failed`` and ``failures``."""
    counts = failures(dataset)
    dims = [str(d) for d in dataset["error"].dims]
    return {
        "dims": dims,
        "sizes": {d: int(dataset.sizes[d]) for d in dims},
        "points": int(dataset["error"].size),
        "failed": sum(counts.values()),
        "failures": counts,
    }


def read_only_dataset(dataset: xr.Dataset) -> xr.Dataset:
    """``dataset`` with the arrays of its data variables made read-only (in place): the
    Dataset a result holds (``result.to_dataset()`` gives a writable copy)."""
    for variable in dataset.data_vars.values():
        data = variable.variable.data
        if isinstance(data, np.ndarray):
            data.flags.writeable = False
    return dataset


# --------------------------------------------------------------------------- NetCDF files


def separate_complex(dataset: xr.Dataset) -> xr.Dataset:
    """A copy with each complex data variable real, its parts along a trailing ``part``.

    Raises
    ------
    TypeError
        A complex coordinate or attribute (neither can be split).
    ValueError
        The Dataset already has a ``part`` dimension and a complex variable.
    """
    complex_names = [n for n, v in dataset.data_vars.items() if np.iscomplexobj(v.values)]
    for name, coordinate in dataset.coords.items():
        if np.iscomplexobj(coordinate.values):
            raise TypeError(f"coordinate {name!r} is complex: NetCDF cannot store it")
    for owner, attributes in [("the Dataset", dataset.attrs)] + [
        (f"variable {n!r}", v.attrs) for n, v in dataset.variables.items()
    ]:
        for key, value in attributes.items():
            if np.iscomplexobj(value):
                raise TypeError(f"attribute {key!r} of {owner} is complex: NetCDF cannot store it")
    if not complex_names:
        return dataset.copy()
    if PART in dataset.dims:
        raise ValueError(f"the Dataset has a {PART!r} dimension already: cannot split")
    out = dataset.copy()
    for name in complex_names:
        variable = dataset[name].variable
        parts = np.stack([variable.values.real, variable.values.imag], axis=-1)
        out[name] = ((*variable.dims, PART), parts, dict(variable.attrs))
    label = {"units": "", "long_name": "part of a complex variable (real, imag)"}
    return out.assign_coords({PART: (PART, list(_PARTS), label)})


def merge_complex(dataset: xr.Dataset) -> xr.Dataset:
    """The inverse of :func:`separate_complex`: variables along ``part`` become complex."""
    if PART not in dataset.dims:
        return dataset
    out = dataset.copy()
    for name, variable in dataset.data_vars.items():
        if PART not in variable.dims:
            continue
        ordered = variable.transpose(..., PART)
        parts = ordered.sel({PART: list(_PARTS)}).values
        # Assigned part by part: ``real + 1j * imag`` would turn an infinite imaginary
        # part into a NaN real one (0 * inf).
        values = np.empty(parts.shape[:-1], complex)
        values.real, values.imag = parts[..., 0], parts[..., 1]
        out[name] = (ordered.dims[:-1], values, dict(variable.attrs))
    return out.drop_vars(PART)


def write_netcdf(dataset: xr.Dataset, path: str | Path) -> Path:
    """Write a Dataset to a NetCDF file without a compiled netCDF library.

    Complex variables are written as real ones with a trailing ``part`` dimension
    (:func:`separate_complex`); :func:`read_netcdf` makes them complex again.

    Parameters
    ----------
    dataset : xarray.Dataset
        Attributes that are strings, numbers or arrays of numbers.
    path : str or Path
        The file to write (overwritten if it exists).

    Returns
    -------
    Path
        The path written.

    Raises
    ------
    TypeError
        A complex coordinate or attribute.
    OSError
        If the file cannot be written.
    """
    path = Path(path)
    separate_complex(dataset).to_netcdf(path, engine=NETCDF_ENGINE)
    return path


def read_netcdf(path: str | Path) -> xr.Dataset:
    """A Dataset written by :func:`write_netcdf`, in memory, its complex variables merged.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    xarray.Dataset
        The file closed; variables along ``part`` complex again.
    """
    import xarray as xr

    dataset = xr.load_dataset(Path(path), engine=NETCDF_ENGINE, decode_timedelta=False)
    return merge_complex(dataset)
