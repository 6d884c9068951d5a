"""Stability results as labelled Datasets: roots, root loci, critical points and maps.

Roots are complex (``lambda``, 1/s) and stay complex in memory; :func:`write_netcdf` splits
them for the file. Root lists of different lengths are padded with NaN (real and imaginary
parts) along the root dimension.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

import numpy as np

from .datasets import labelled_dataset, provenance_attrs
from .variables import FAMILIES, Variable

if TYPE_CHECKING:
    import xarray as xr

    from ..case import Case
    from ..stability.critical import CriticalPoint
    from ..stability.locus import RootLocus
    from ..stability.result import StabilityResult

__all__ = ["critical_dataset", "locus_dataset", "map_dataset", "roots_dataset"]

_CONVENTIONS = (
    "perturbations vary as exp(lambda t); lambda = growth rate + i angular frequency, 1/s; "
    "each conjugate pair is listed once, by its member with imag >= 0; damping_ratio = "
    "-real/|lambda|; lambda_hat = lambda b / (2U) (DeLaurier CR-2021)"
)


def _padded(rows: Sequence[np.ndarray], width: int) -> np.ndarray:
    out = np.full((len(rows), width), complex(math.nan, math.nan))
    for i, row in enumerate(rows):
        out[i, : len(row)] = row
    return out


def _root_variables(values: np.ndarray, dims: tuple[str, ...], family: str) -> dict:
    size = np.abs(values)
    with np.errstate(invalid="ignore", divide="ignore"):
        damping = np.where(size > 0, -values.real / size, 0.0)
    damping = np.where(np.isnan(values.real), np.nan, damping)
    return {
        f"{family}_growth_rate": (dims, values),
        f"{family}_frequency": (dims, np.abs(values.imag) / (2 * np.pi)),
        f"{family}_damping_ratio": (dims, damping),
    }


def roots_dataset(result: StabilityResult) -> xr.Dataset:
    """The roots of both families over ``root`` (NaN-padded), with the case in the attrs."""
    families = {name: result.family(name) for name in FAMILIES}
    width = max(1, *(len(f) for f in families.values()))
    data = {}
    for name, roots in families.items():
        data.update(_root_variables(_padded([roots.growth_rates], width)[0], ("root",), name))
    attrs = {
        "title": "cablebody stability roots",
        "conventions": _CONVENTIONS,
        "segments": int(result.segments),
        **{f"{name}_complete": int(roots.complete) for name, roots in families.items()},
        **provenance_attrs(result.case),
    }
    return labelled_dataset(data, {"root": ("root", np.arange(width))}, attrs)


def _parameter(path: str, units: str = "") -> dict[str, Variable]:
    return {"value": Variable(units, f"{path} (SI)")}


def locus_dataset(locus: RootLocus) -> xr.Dataset:
    """A root locus over ``(value, <family>_root)``, NaN-padded; ``error`` per value.

    The ``value`` coordinate is the parameter in SI (its unit is not known to the locus,
    so ``units`` is ``""``; ``long_name`` names the parameter).
    """
    data = {}
    for name in FAMILIES:
        rows = [np.array([]) if r is None else r.growth_rates for r in locus.family(name)]
        values = _padded(rows, max(1, *(len(r) for r in rows)))
        data.update(_root_variables(values, ("value", f"{name}_root"), name))
        data[f"{name}_margin"] = ("value", locus.margins(name))
    data["error"] = ("value", np.array(locus.errors, dtype=str))
    attrs = {
        "title": f"cablebody root locus over {locus.parameter}",
        "parameter": locus.parameter,
        "conventions": _CONVENTIONS,
        **provenance_attrs(),
    }
    coords = {"value": ("value", locus.values)}
    return labelled_dataset(data, coords, attrs, declared=_parameter(locus.parameter))


def critical_dataset(point: CriticalPoint) -> xr.Dataset:
    """A critical point: the sampled margins over ``value`` and the crossing root.

    Global attributes ``critical_value`` (SI) and ``critical_frequency_hz`` are NaN when
    the family does not cross within the range.
    """
    family = point.family
    root = complex(math.nan, math.nan) if point.growth_rate is None else point.growth_rate
    data = {
        f"{family}_margin": ("value", point.margins),
        f"{family}_critical_growth_rate": ((), np.asarray(root, complex)),
    }
    attrs = {
        "title": f"cablebody critical {point.parameter} of the {family} family",
        "parameter": point.parameter,
        "family": family,
        "critical_value": math.nan if point.value is None else float(point.value),
        "critical_frequency_hz": (
            math.nan if point.frequency_hz is None else float(point.frequency_hz)
        ),
        "stable_below": int(point.stable_below),
        "messages": "\n".join(point.messages),
        "conventions": _CONVENTIONS,
        **provenance_attrs(),
    }
    coords = {"value": ("value", point.values)}
    return labelled_dataset(data, coords, attrs, declared=_parameter(point.parameter))


def map_dataset(
    case: Case,
    parameters: tuple[str, str],
    coordinates: tuple[np.ndarray, np.ndarray],
    units: tuple[str, str],
    families: Mapping[str, Mapping[str, np.ndarray]],
    errors: np.ndarray,
    region,
) -> xr.Dataset:
    """A stability map over two case parameters (dimensions named by their paths).

    Parameters
    ----------
    case : Case
        The base case.
    parameters, coordinates, units : pairs
        Dotted paths, their SI values and SI units.
    families : dict of str to dict
        Per family, ``margin`` (1/s), ``frequency`` (Hz) and ``stable`` arrays, shape
        ``(len(x), len(y))``.
    errors : ndarray of str, the same shape
    region : Region
        Where the roots were looked for.
    """
    dims = tuple(parameters)
    data = {}
    for name, values in families.items():
        for quantity in ("margin", "frequency", "stable"):
            data[f"{quantity}_{name}"] = (dims, values[quantity])
    data["error"] = (dims, np.asarray(errors, dtype=str))
    coords = {path: (path, values) for path, values in zip(dims, coordinates, strict=True)}
    declared = {path: Variable(unit, path) for path, unit in zip(dims, units, strict=True)}
    attrs = {
        "title": "cablebody stability map",
        "analysis": "stability",
        "parameters": " ".join(dims),
        "x_parameter": dims[0],
        "y_parameter": dims[1],
        "region_real": list(region.real),
        "region_imag": list(region.imag),
        "failed_points": int(sum(1 for e in np.ravel(errors) if e)),
        **provenance_attrs(case),
    }
    return labelled_dataset(data, coords, attrs, declared=declared)
