"""Root loci over one case parameter and stability maps over two.

:func:`root_locus` finds all roots of both families at each value of a dotted case path
(``"cable.length"``, ``"tow.speed"``, ``"body.attachment"``,
``"body.derivatives.C_n_p"``...) and joins them into branches; :func:`stability_map`
gives the margin (largest real part) of each family over a grid of two parameters, with a
progress bar and, optionally, several processes. A value at which the analysis fails is a
marked entry (NaN and its message), not a crashed sweep.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy.optimize import linear_sum_assignment

from .._frozen import freeze_arrays
from ..case import Case, CaseError
from ..errors import NoAnswerError, NumericalError
from .families import FAMILIES as FAMILY_NAMES
from .families import check_family
from .problem import StabilityProblem
from .result import FamilyRoots
from .roots import Region
from .solver import solve_family

__all__ = ["RootLocus", "StabilityMap", "root_locus", "stability_map"]

_FAILURES = (NoAnswerError, NumericalError)  # a failed point is a value (errors.py)


@dataclass(frozen=True)
class RootLocus:
    """The roots of both families along one parameter.

    Attributes
    ----------
    parameter : str
        The dotted case path.
    values : ndarray, shape (n,)
        Its values (SI).
    longitudinal, lateral : tuple of (FamilyRoots or None)
        Per value (None where the analysis failed).
    errors : tuple of str
        Per value: the failure's message, or ``""``.
    """

    parameter: str
    values: np.ndarray
    longitudinal: tuple[FamilyRoots | None, ...]
    lateral: tuple[FamilyRoots | None, ...]
    errors: tuple[str, ...]

    def __post_init__(self):
        freeze_arrays(self)

    def family(self, name: str) -> tuple[FamilyRoots | None, ...]:
        """The roots of family ``name`` at each value (None where the analysis failed)."""
        return getattr(self, check_family(name))

    def summary(self) -> dict:
        """``{"parameter", "values", "<family>_margin": [...], "failures"}``: the largest
        real part of each family at each value (1/s; None where the analysis failed), SI."""
        out: dict = {"parameter": self.parameter, "values": [float(v) for v in self.values]}
        for name in FAMILY_NAMES:
            out[f"{name}_margin"] = [None if np.isnan(m) else float(m) for m in self.margins(name)]
        out["failures"] = {
            f"{v:.6g}": e for v, e in zip(self.values, self.errors, strict=True) if e
        }
        return out

    def margins(self, family: str = "lateral") -> np.ndarray:
        """Largest real part of the family at each value, 1/s (NaN where it failed)."""
        return np.array([np.nan if r is None else r.margin for r in self.family(family)])

    def branches(self, family: str = "lateral") -> np.ndarray:
        """The roots joined into branches, shape (n, b), complex (NaN where absent).

        Roots at neighbouring values are paired by least total distance (Hungarian
        assignment); a root with no partner starts a new branch.
        """
        rows = [np.array([]) if r is None else r.growth_rates for r in self.family(family)]
        columns: list[list[complex]] = []
        previous: np.ndarray = np.array([], complex)
        owners: list[int] = []
        for i, roots in enumerate(rows):
            assigned = [-1] * len(roots)
            if len(previous) and len(roots):
                cost = np.abs(roots[:, None] - previous[None, :])
                rr, cc = linear_sum_assignment(cost)
                for r, c in zip(rr, cc, strict=True):
                    assigned[r] = owners[c]
            for r, owner in enumerate(assigned):
                if owner < 0:
                    columns.append([complex(np.nan, np.nan)] * i)
                    assigned[r] = len(columns) - 1
            for column in columns:
                column.append(complex(np.nan, np.nan))
            for r, owner in enumerate(assigned):
                columns[owner][i] = roots[r]
            previous, owners = roots, assigned
        if not columns:
            return np.full((len(rows), 0), np.nan, complex)
        return np.array(columns, complex).T

    def _repr_html_(self) -> str:
        """The summary as an HTML table, for Jupyter (:func:`cablebody.io.html.to_html`)."""
        from ..io.html import to_html

        return to_html(self)

    def to_dataset(self):
        """An :class:`xarray.Dataset` over (value, root), NaN-padded, units in attrs."""
        from ..io.stability import locus_dataset

        return locus_dataset(self)

    def plot(self, ax=None, family: str = "lateral", kind: str = "locus", **kwargs):
        """Draw the locus with :mod:`cablebody.plotting.stability`; writes nothing.

        Parameters
        ----------
        ax : matplotlib Axes, pair of Axes or Figure, optional
            Where to draw; a new pyplot figure if not given.
        family : {"longitudinal", "lateral"}
        kind : {"locus", "real_part"}
            ``"locus"``: the branches in the complex plane, coloured by the parameter
            (:func:`~cablebody.plotting.stability.plot_locus`), returns an Axes;
            ``"real_part"``: real and imaginary parts against the parameter (CR-2021
            Fig. 13, :func:`~cablebody.plotting.stability.plot_real_part`, ``critical=``
            to mark a :class:`CriticalPoint`), an array of two Axes.
        **kwargs
            Passed to that function (``unit=("ft", 0.3048)``, ``title="case name"``).
        """
        from ..plotting import stability as plots

        functions = {"locus": plots.plot_locus, "real_part": plots.plot_real_part}
        if kind not in functions:
            raise ValueError(f"kind must be one of {', '.join(functions)}, got {kind!r}")
        return functions[kind](self, family=family, ax=ax, **kwargs)


def _solve(case: Case, region: Region | None, families) -> tuple[dict, str]:
    try:
        problem = StabilityProblem.from_case(case)
        return {f: solve_family(problem, f, region, modes=False) for f in families}, ""
    except _FAILURES as error:
        return {}, " ".join(str(error).split())


def root_locus(
    case: Case,
    parameter: str,
    values,
    region: Region | None = None,
    progress: bool = False,
) -> RootLocus:
    """All roots of both families at each value of a case parameter.

    Parameters
    ----------
    case : Case
    parameter : str
        Dotted case path (SI numbers, or strings with units).
    values : sequence
    region : Region, optional
        Searched at every value (default: the region of the case itself, so that the loci
        are comparable).
    progress : bool
        Show a progress bar (tqdm).
    """
    values = list(values)
    if region is None:
        region = StabilityProblem.from_case(case).region
    found = {name: [] for name in FAMILY_NAMES}
    errors = []
    for value in _progress(values, progress, f"root locus over {parameter}"):
        families, error = _solve(case.replace({parameter: value}), region, FAMILY_NAMES)
        for name in FAMILY_NAMES:
            found[name].append(families.get(name))
        errors.append(error)
    numeric = np.array([_number(case, parameter, v) for v in values])
    return RootLocus(
        parameter, numeric, tuple(found["longitudinal"]), tuple(found["lateral"]), tuple(errors)
    )


def _number(case: Case, parameter: str, value) -> float:
    if isinstance(value, (int, float)):
        return float(value)
    node = case.replace({parameter: value})
    for key in parameter.split("."):
        node = getattr(node, key)
    return float(node)


def _progress(items, show: bool, description: str, total: int | None = None):
    if not show:
        return items
    from tqdm import tqdm

    return tqdm(items, desc=description, unit="case", total=total)


def _map_point(job):
    case, x_path, x, y_path, y, region, families = job
    try:
        changed = case.replace({x_path: x, y_path: y})
    except CaseError as error:
        return {}, " ".join(str(error).split())
    result, error = _solve(changed, region, families)
    out = {}
    for name, roots in result.items():
        lead = roots.least_damped
        out[name] = (
            roots.margin,
            math.nan if lead is None else lead.frequency_hz,
            bool(roots.complete),
        )
    return out, error


def stability_map(
    case: Case,
    x: tuple[str, object],
    y: tuple[str, object],
    families=FAMILY_NAMES,
    region: Region | None = None,
    workers: int = 1,
    progress: bool = True,
    executor=None,
) -> StabilityMap:
    """Stable / unstable and the margin of each family over a grid of two parameters.

    Parameters
    ----------
    case : Case
    x, y : (str, sequence)
        Dotted case path and its values, for each axis of the grid.
    families : sequence of str
    region : Region, optional
        Searched at every point (default: the case's own region).
    workers : int
        Processes (1: in this process).
    progress : bool
        Show a progress bar (tqdm).
    executor : str or cablebody.sweep.Executor, optional
        Where the points run (:data:`cablebody.sweep.EXECUTORS`: ``"serial"``,
        ``"processes"``, ``"dask"``); default serial for one worker, else processes.

    Returns
    -------
    StabilityMap
        Its Dataset over the two paths (SI coordinates with units):
        ``margin_<family>`` (1/s; negative is stable), ``frequency_<family>`` (Hz, of the
        least-damped root), ``stable_<family>``, and ``error`` (the message where the
        analysis failed, else ``""``); NaN where the analysis failed.

    Raises
    ------
    CaseError
        Before any work: an unknown path or a value of the wrong dimension.
    """
    (x_path, x_values), (y_path, y_values) = x, y
    x_values, y_values = list(x_values), list(y_values)
    families = tuple(families)
    # The points run on the sweep's executors and grid (cablebody.sweep), the one way to
    # run many cases; imported here because the sweep sits above the analyses.
    from ..sweep.executors import make_executor
    from ..sweep.grid import SweepGrid

    grid = SweepGrid.full(case, {x_path: x_values, y_path: y_values})
    if region is None:
        region = StabilityProblem.from_case(case).region
    jobs = [(case, x_path, xv, y_path, yv, region, families) for xv in x_values for yv in y_values]
    description = f"stability map {x_path} x {y_path}"
    runner = make_executor(executor or ("processes" if workers > 1 else "serial"), workers)
    results: list = [None] * len(jobs)
    arrivals = _progress(
        runner.map(_map_point, dict(enumerate(jobs))), progress, description, total=len(jobs)
    )
    for index, result in arrivals:
        results[index] = result
    shape = grid.shape
    maps = {}
    for name in families:
        margin = np.full(shape, np.nan)
        frequency = np.full(shape, np.nan)
        stable = np.zeros(shape, bool)
        for index, (values, _) in enumerate(results):
            if name in values:
                i, j = divmod(index, len(y_values))
                margin[i, j], frequency[i, j], complete = values[name]
                stable[i, j] = complete and margin[i, j] < 0
        maps[name] = {"margin": margin, "frequency": frequency, "stable": stable}
    errors = np.array([error for _, error in results], dtype=object).reshape(shape)
    from ..io.stability import map_dataset

    dataset = map_dataset(
        case, grid.parameters, grid.coordinates, grid.units, maps, errors.astype(str), region
    )
    return StabilityMap(dataset, grid.parameters, families)


@dataclass(frozen=True, eq=False)
class StabilityMap:
    """The stability of each family over a grid of two case parameters.

    Attributes
    ----------
    dataset : xarray.Dataset
        Over the two paths (see :func:`stability_map`); its arrays are read-only,
        :meth:`to_dataset` gives a copy to change.
    parameters : (str, str)
        The two dotted case paths, in the order of the dimensions.
    families : tuple of str
    """

    dataset: Any
    parameters: tuple[str, ...]
    families: tuple[str, ...]

    def __post_init__(self):
        from ..io.datasets import read_only_dataset

        read_only_dataset(self.dataset)

    def __getitem__(self, name: str):
        """A variable or coordinate of the Dataset: ``result["margin_lateral"]``."""
        return self.dataset[name]

    def __contains__(self, name: object) -> bool:
        return name in self.dataset

    def summary(self) -> dict[str, Any]:
        """``parameters``, ``families``, and the Dataset's ``dims``, ``sizes``, ``points``,
        ``failed`` and ``failures`` (message: count), JSON-able."""
        from ..io.datasets import grid_summary

        return {
            "parameters": list(self.parameters),
            "families": list(self.families),
            **grid_summary(self.dataset),
        }

    def _repr_html_(self) -> str:
        """The summary as an HTML table, for Jupyter (:func:`cablebody.io.html.to_html`)."""
        from ..io.html import to_html

        return to_html(self)

    def to_dataset(self):
        """A (deep, writable) copy of the Dataset, e.g. for :func:`cablebody.io.write_netcdf`."""
        return self.dataset.copy(deep=True)

    def plot(self, ax=None, **kwargs):
        """The map (:func:`cablebody.plotting.sweep.plot_sweep`)."""
        from ..plotting.sweep import plot_sweep

        return plot_sweep(self.dataset, ax=ax, **kwargs)
