"""Uncertainty propagation: parameter ranges or distributions to an analysis's outputs.

Each uncertain parameter (a dotted case path) has a range ``(low, high)`` (uniform) or a
distribution (``{"distribution": "normal", "mean": ..., "std": ...}``, or ``"uniform"``
with ``low`` and ``high``). :func:`uncertainty` draws a Latin-hypercube sample (scipy's
``qmc.LatinHypercube``, mapped through each distribution's quantile function), runs the
analysis at every point on a sweep executor (:func:`cablebody.sweep.sweep`: processes or
Dask) and, when every parameter is a range, also at the ``2^k`` corners of the box: the
vertex bounds. Those bound an output that is monotone in each parameter over the box (a
tension against a speed and a length, say); an output with an extremum inside the box
can leave them, which the sample shows (:attr:`UncertaintyResult.outside`).
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..case import Case
from ..errors import InputError
from .quantities import value_at

__all__ = ["UncertaintyResult", "uncertainty"]

#: The most parameters whose 2^k corners are run.
MAX_VERTEX_PARAMETERS = 10


@dataclass(frozen=True)
class _Spec:
    path: str
    kind: str  # "range", "uniform" or "normal"
    a: float  # low, or the mean
    b: float  # high, or the standard deviation

    def quantile(self, u: np.ndarray) -> np.ndarray:
        if self.kind == "normal":
            from scipy.stats import norm

            return norm.ppf(u, loc=self.a, scale=self.b)
        return self.a + u * (self.b - self.a)


def _si(case: Case, path: str, value: Any, field: str) -> float:
    """A value (number in SI or a string with units) as the field's SI number."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    try:
        return value_at(case.replace({path: value}), path)
    except Exception as error:  # a CaseError or UnitError naming the problem
        raise InputError(f"uncertainty: {path}.{field}: {error}") from None


def _spec(case: Case, path: str, given: Any) -> _Spec:
    value_at(case, path)  # a numeric field of the case
    if isinstance(given, Mapping):
        kind = given.get("distribution", "uniform")
        if kind == "normal":
            mean, std = (_si(case, path, given.get(k), k) for k in ("mean", "std"))
            if not std > 0:
                raise InputError(f"uncertainty: {path}.std must be positive, got {std!r}")
            return _Spec(path, "normal", mean, std)
        if kind != "uniform":
            raise InputError(
                f"uncertainty: {path}.distribution is {kind!r}: expected 'uniform' or 'normal'"
            )
        low, high = (_si(case, path, given.get(k), k) for k in ("low", "high"))
        kind = "uniform"
    elif isinstance(given, Sequence) and not isinstance(given, str) and len(given) == 2:
        low, high = (_si(case, path, v, k) for v, k in zip(given, ("low", "high"), strict=True))
        kind = "range"
    else:
        raise InputError(
            f"uncertainty: {path}: expected a range (low, high) or a distribution "
            f"{{distribution, ...}}, got {given!r}"
        )
    if not low < high:
        raise InputError(
            f"uncertainty: {path}: the range's low {low:g} is not below its high {high:g}"
        )
    return _Spec(path, kind, low, high)


def _quantiles(values: np.ndarray) -> dict[str, float] | None:
    """The 5, 50 and 95 % quantiles of the sample (None when it is empty)."""
    if not values.size:
        return None
    levels = np.quantile(values, [0.05, 0.5, 0.95]).tolist()
    return dict(zip(("5%", "50%", "95%"), levels, strict=True))


@dataclass(frozen=True)
class UncertaintyResult:
    """A sampled propagation of parameter uncertainty.

    Attributes
    ----------
    parameters : tuple of str
    sample : xarray.Dataset
        The sweep over the sample's points (dimension ``point``; the parameters as
        coordinates; NaN and ``error`` at a failed point).
    vertices : xarray.Dataset or None
        The sweep over the corners of the ranges (all parameters ranges, at most
        :data:`MAX_VERTEX_PARAMETERS`), else None.
    outputs : tuple of str
    """

    parameters: tuple[str, ...]
    sample: Any
    vertices: Any
    outputs: tuple[str, ...]

    def bounds(self, output: str) -> tuple[float, float]:
        """The vertex bounds of an output (its least and greatest value at the corners)."""
        if self.vertices is None:
            raise InputError(
                "uncertainty: vertex bounds need every parameter as a range (low, high)"
            )
        values = np.asarray(self.vertices[output], float)
        return float(np.nanmin(values)), float(np.nanmax(values))

    def outside(self, output: str) -> int:
        """How many sampled values of an output lie outside its vertex bounds."""
        low, high = self.bounds(output)
        values = np.asarray(self.sample[output], float)
        span = max(high - low, abs(high), 1e-300)
        slack = 1e-9 * span
        return int(np.count_nonzero((values < low - slack) | (values > high + slack)))

    def summary(self) -> dict[str, Any]:
        """Per output: mean, standard deviation, 5/50/95 % quantiles, min and max of the
        sample, the vertex bounds (or None), and the failed points."""
        out: dict[str, Any] = {}
        for name in self.outputs:
            values = np.asarray(self.sample[name], float)
            good = values[np.isfinite(values)]
            entry = {
                "mean": float(good.mean()) if good.size else None,
                "std": float(good.std(ddof=1)) if good.size > 1 else None,
                "quantiles": dict(
                    zip(
                        ("5%", "50%", "95%"),
                        np.quantile(good, [0.05, 0.5, 0.95]).tolist(),
                        strict=True,
                    )
                )
                if good.size
                else None,
                "min": float(good.min()) if good.size else None,
                "max": float(good.max()) if good.size else None,
                "vertex_bounds": list(self.bounds(name)) if self.vertices is not None else None,
                "failed": int(values.size - good.size),
            }
            out[name] = entry
        return out


def uncertainty(
    case: Case,
    parameters: Mapping[str, Any],
    analysis: str = "statics",
    outputs: Sequence[str] | None = None,
    *,
    samples: int = 64,
    seed: int | None = 0,
    vertices: bool = True,
    **sweep_options,
) -> UncertaintyResult:
    """Propagate parameter ranges or distributions through an analysis.

    Parameters
    ----------
    case : Case
    parameters : dict of str to range or distribution
        ``{"tow.speed": ("2.4 m/s", "2.7 m/s"), "body.derivatives.C_n_p": {"distribution":
        "normal", "mean": -0.03, "std": 0.005}}``.
    analysis, outputs
        As for :func:`cablebody.sweep.sweep` (``"stability"``,
        ``["critical_length_lateral"]``, ...).
    samples : int
        Points of the Latin-hypercube sample.
    seed : int or None
        Of the sample (0 unless given: the same sample every run).
    vertices : bool
        Also run the corners of the ranges (when every parameter is a range).
    **sweep_options
        ``executor``, ``workers``, ``address``, ``progress``, ``options``, ... of the sweep.

    Raises
    ------
    InputError
        A path that is not a numeric field, a range with low >= high, a distribution
        that is not known or has no spread.
    """
    from scipy.stats import qmc

    from ..sweep import sweep

    if not parameters:
        raise InputError("uncertainty: give at least one uncertain parameter")
    if samples < 2:
        raise InputError(f"uncertainty: samples must be at least 2, got {samples!r}")
    specs = [_spec(case, path, given) for path, given in parameters.items()]
    paths = tuple(s.path for s in specs)
    unit = qmc.LatinHypercube(d=len(specs), seed=seed).random(samples)
    columns = [s.quantile(unit[:, k]) for k, s in enumerate(specs)]
    points = [
        {path: float(column[i]) for path, column in zip(paths, columns, strict=True)}
        for i in range(samples)
    ]
    sample = sweep(case, points, analysis, outputs, **sweep_options).dataset
    corners = None
    ranges = all(s.kind in ("range", "uniform") for s in specs)
    if vertices and ranges and len(specs) <= MAX_VERTEX_PARAMETERS:
        corner_points = [
            dict(zip(paths, corner, strict=True))
            for corner in itertools.product(*((s.a, s.b) for s in specs))
        ]
        corners = sweep(case, corner_points, analysis, outputs, **sweep_options).dataset
    names = tuple(v for v in sample.data_vars if v != "error")
    return UncertaintyResult(paths, sample, corners, names)
