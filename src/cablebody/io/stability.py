"""Stability results as labelled :class:`xarray.Dataset` objects.

Roots are complex; a Dataset stores their real and imaginary parts as two variables (1/s)
so that the scipy NetCDF engine can write them. Root lists of different lengths are padded
with NaN along the ``root`` dimension.
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING

import numpy as np
import xarray as xr

from .datasets import cablebody_version

if TYPE_CHECKING:
    from ..stability.locus import RootLocus
    from ..stability.result import FamilyRoots, StabilityResult

__all__ = ["locus_dataset", "roots_dataset"]

_CONVENTIONS = (
    "perturbations vary as exp(lambda t); lambda = real + i imag, 1/s; each conjugate pair "
    "is listed once, by its member with imag >= 0; damping_ratio = -real/|lambda|; "
    "lambda_hat = lambda b / (2U) (DeLaurier CR-2021)"
)


def _padded(rows: list[np.ndarray], width: int) -> np.ndarray:
    out = np.full((len(rows), width), np.nan + 0j)
    for i, row in enumerate(rows):
        out[i, : len(row)] = row
    return out


def _root_variables(values: np.ndarray, dims: tuple[str, ...], family: str) -> dict:
    size = np.abs(values)
    with np.errstate(invalid="ignore", divide="ignore"):
        damping = np.where(size > 0, -values.real / size, 0.0)
    damping = np.where(np.isnan(values.real), np.nan, damping)

    def variable(values, units, long_name):
        return (dims, values, {"units": units, "long_name": f"{family} root {long_name}"})

    return {
        f"{family}_real": variable(values.real, "1/s", "real part"),
        f"{family}_imag": variable(values.imag, "1/s", "imaginary part"),
        f"{family}_frequency": variable(np.abs(values.imag) / (2 * np.pi), "Hz", "frequency"),
        f"{family}_damping_ratio": variable(damping, "1", "damping ratio"),
    }


def roots_dataset(result: StabilityResult) -> xr.Dataset:
    """The roots of both families, over ``root`` (NaN-padded), with the case in the attrs."""
    families: dict[str, FamilyRoots] = {
        "longitudinal": result.longitudinal,
        "lateral": result.lateral,
    }
    width = max(1, *(len(f) for f in families.values()))
    data = {}
    for name, roots in families.items():
        values = _padded([roots.growth_rates], width)[0]
        data.update(_root_variables(values, ("root",), name))
    dataset = xr.Dataset(data, coords={"root": np.arange(width)})
    dataset.attrs.update(
        {
            "title": "cablebody stability roots",
            "conventions": _CONVENTIONS,
            "segments": int(result.segments),
            "longitudinal_complete": int(result.longitudinal.complete),
            "lateral_complete": int(result.lateral.complete),
            "cablebody_version": cablebody_version(),
            "case": json.dumps(result.case.model_dump(mode="json", exclude_none=True)),
        }
    )
    return dataset


def locus_dataset(locus: RootLocus) -> xr.Dataset:
    """A root locus over ``(value, root)``, NaN-padded; ``error`` per value."""
    data = {}
    for name in ("longitudinal", "lateral"):
        rows = [np.array([]) if r is None else r.growth_rates for r in locus.family(name)]
        width = max(1, *(len(r) for r in rows))
        values = _padded(rows, width)
        renamed = _root_variables(values, ("value", f"{name}_root"), name)
        data.update(renamed)
        data[f"{name}_margin"] = (
            ("value",),
            locus.margins(name),
            {"units": "1/s", "long_name": f"largest real part of the {name} roots"},
        )
    data["error"] = (("value",), np.array(locus.errors, dtype=str), {"long_name": "failure"})
    coords = {"value": ("value", locus.values, {"long_name": locus.parameter})}
    dataset = xr.Dataset(data, coords=coords)
    dataset.attrs.update(
        {
            "title": f"cablebody root locus over {locus.parameter}",
            "parameter": locus.parameter,
            "conventions": _CONVENTIONS,
            "cablebody_version": cablebody_version(),
        }
    )
    return dataset
