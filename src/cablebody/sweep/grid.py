"""The points of a sweep: a full grid over some case parameters, or an explicit list.

A parameter is a dotted case path (``"cable.length"``, ``"tow.speed"``,
``"body.derivatives.C_n_p"``) and its values may carry units (``"300 m"``). Every
value is checked against the case when the grid is built, so that an unknown path or a
value of the wrong dimension is one :class:`~cablebody.case.CaseError` before any work.
"""

from __future__ import annotations

import hashlib
import json
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..case import Case, CaseError
from ..units import DIMENSIONS

__all__ = ["SweepGrid"]


@dataclass(frozen=True)
class SweepGrid:
    """Where a sweep goes: the swept parameters and the points.

    Attributes
    ----------
    parameters : tuple of str
        Dotted case paths, in the order of the Dataset's dimensions.
    values : tuple of tuple
        Per parameter, the values as given (numbers in SI or strings with units). For a
        list of points, every parameter has one value per point.
    explicit : bool
        True: ``values[k][i]`` is the k-th parameter of point ``i`` (dimension ``point``);
        False: the points are the full grid (one dimension per parameter).
    coordinates : tuple of ndarray
        The values in SI, per parameter (NaN where a value is not a number).
    units : tuple of str
        The SI unit of each parameter (``""`` when dimensionless or unknown).
    """

    parameters: tuple[str, ...]
    values: tuple[tuple[Any, ...], ...]
    explicit: bool
    coordinates: tuple[np.ndarray, ...]
    units: tuple[str, ...]

    @classmethod
    def full(cls, case: Case, parameters: Mapping[str, Sequence[Any]]) -> SweepGrid:
        """Every combination of the values of each parameter (checked against ``case``)."""
        if not parameters:
            raise CaseError("parameters: give at least one case path and its values")
        paths, values = [], []
        for path, given in parameters.items():
            given = tuple(_as_list(path, given))
            if not given:
                raise CaseError(f"parameters: {path}: no values")
            paths.append(path)
            values.append(given)
        coordinates = tuple(
            np.array([_si_value(case, p, v) for v in vs])
            for p, vs in zip(paths, values, strict=True)
        )
        units = tuple(_units(case, p, c[0]) for p, c in zip(paths, coordinates, strict=True))
        return cls(tuple(paths), tuple(values), False, coordinates, units)

    @classmethod
    def points(cls, case: Case, points: Sequence[Mapping[str, Any]]) -> SweepGrid:
        """An explicit list of points, each a ``{path: value}`` with the same paths."""
        points = list(points)
        if not points:
            raise CaseError("points: give at least one point")
        paths = tuple(points[0])
        for index, point in enumerate(points):
            if tuple(point) != paths:
                raise CaseError(
                    f"points[{index}]: sets {', '.join(point)}; every point must set "
                    f"{', '.join(paths)}"
                )
            case.replace(dict(point))  # the combination must make a case
        values = tuple(tuple(point[p] for point in points) for p in paths)
        coordinates = tuple(
            np.array([_si_value(case, p, v) for v in vs])
            for p, vs in zip(paths, values, strict=True)
        )
        units = tuple(_units(case, p, c[0]) for p, c in zip(paths, coordinates, strict=True))
        return cls(paths, values, True, coordinates, units)

    @property
    def shape(self) -> tuple[int, ...]:
        """The shape of each output array: one axis per parameter, or ``(points,)``."""
        if self.explicit:
            return (len(self.values[0]),)
        return tuple(len(v) for v in self.values)

    @property
    def size(self) -> int:
        return int(np.prod(self.shape))

    def changes(self, index: int) -> dict[str, Any]:
        """The ``{path: value}`` of point ``index`` (C order over :attr:`shape`)."""
        if self.explicit:
            return {p: vs[index] for p, vs in zip(self.parameters, self.values, strict=True)}
        position = np.unravel_index(index, self.shape)
        return {
            p: vs[int(i)] for p, vs, i in zip(self.parameters, self.values, position, strict=True)
        }

    def __iter__(self) -> Iterator[dict[str, Any]]:
        return (self.changes(i) for i in range(self.size))

    def fingerprint(self) -> str:
        """A short hash of the parameters and values (to match a checkpoint to its sweep)."""
        text = json.dumps([self.parameters, self.values, self.explicit], default=str)
        return hashlib.sha256(text.encode()).hexdigest()[:16]


def _as_list(path: str, given) -> list:
    if isinstance(given, (str, bytes)) or not hasattr(given, "__iter__"):
        raise CaseError(f"parameters: {path}: expected a list of values, got {given!r}")
    return list(given.tolist() if isinstance(given, np.ndarray) else given)


def _si_value(case: Case, path: str, value: Any) -> float:
    """The value in SI as the case stores it (checks the path and the dimension)."""
    node: Any = case.replace({path: value})
    for key in path.split("."):
        node = getattr(node, key, None)
    try:
        return float(node)
    except (TypeError, ValueError):
        return float("nan")  # e.g. a speed profile: the Dataset indexes it by position


def _units(case: Case, path: str, si_value: float) -> str:
    """The SI unit of a case field, found by the quantity strings it accepts."""
    if not np.isfinite(si_value):
        return ""
    ordered = [d for d in DIMENSIONS if d not in ("angle", "dimensionless")] + ["angle"]
    for dimension in ordered:
        unit = DIMENSIONS[dimension][0]
        try:
            case.replace({path: f"{float(si_value)!r} {unit}"})
        except CaseError:
            continue
        return unit
    return ""
