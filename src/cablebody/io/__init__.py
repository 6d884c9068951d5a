"""Input and output at the edges: results as labelled Datasets, NetCDF files, and the case
files that ship inside the package.

* :mod:`.variables`: the one table (:data:`VARIABLES`) of units and long names.
* :mod:`.datasets`: what every Dataset shares (:func:`labelled_dataset`,
  :func:`provenance_attrs`) and the NetCDF files (:func:`write_netcdf` splits complex
  variables, :func:`read_netcdf` merges them back).
* One builder module per analysis: :mod:`.statics`, :mod:`.stability`, :mod:`.frequency`,
  :mod:`.transient`, :mod:`.sweep`. The results' ``to_dataset()`` call them.
* :mod:`.embedded`: the case files inside the package.
* :mod:`.capytaine`: a buoy from a capytaine hydrodynamic dataset or NetCDF file
  (:func:`buoy_from_capytaine`).

xarray is imported only here, and only when a Dataset is built or read: the names below
are loaded on first use, so ``import cablebody`` does not import xarray.
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

#: Public name -> the module of this package that defines it.
_NAMES = {
    "VARIABLES": "variables",
    "Variable": "variables",
    "NETCDF_ENGINE": "datasets",
    "cablebody_version": "datasets",
    "labelled_dataset": "datasets",
    "provenance_attrs": "datasets",
    "read_netcdf": "datasets",
    "write_netcdf": "datasets",
    "statics_dataset": "statics",
    "segments_dataset": "statics",
    "roots_dataset": "stability",
    "locus_dataset": "stability",
    "critical_dataset": "stability",
    "map_dataset": "stability",
    "frequency_dataset": "frequency",
    "transient_dataset": "transient",
    "sweep_dataset": "sweep",
    "buoy_from_capytaine": "capytaine",
}

__all__ = sorted(_NAMES)


def __getattr__(name: str) -> Any:
    try:
        module = _NAMES[name]
    except KeyError:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}") from None
    return getattr(import_module(f".{module}", __name__), name)


def __dir__() -> list[str]:
    return sorted({*globals(), *_NAMES})
