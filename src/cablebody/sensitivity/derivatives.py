r"""Derivatives of an analysis's outputs with respect to case parameters.

Central differences ``D(h) = (q(p + h) - q(p - h)) / 2h`` have the error
``c_2 h^2 + c_4 h^4 + ...``; at the steps ``h, h/2, h/4, ...`` Richardson's table

.. math:: R_{k,j} = R_{k,j-1} + \frac{R_{k,j-1} - R_{k-1,j-1}}{4^j - 1}

removes one term per column, and the last two entries of the last row differ by an
estimate of the error of the best one (:attr:`SensitivityResult.error`). The first step
is ``step`` times the parameter (or ``step`` itself, in SI, for a parameter that is zero).
No complex step: the analyses run through scipy's real solvers.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..case import Case
from ..errors import InputError
from .quantities import QUANTITIES, value_at

__all__ = ["QUANTITIES", "SensitivityResult", "richardson", "sensitivity"]


@dataclass(frozen=True)
class SensitivityResult:
    """Derivatives of named outputs with respect to parameters.

    Attributes
    ----------
    case : Case
    of : str
        The analysis (``"statics"``, ``"stability"``, ...).
    parameters : tuple of str
        Dotted paths.
    values : ndarray, shape (p,)
        The parameters' nominal values, SI.
    nominal : dict of str to ndarray
        Each output at the nominal case.
    derivative : dict of str to ndarray
        ``d output / d parameter``, shape ``(p, *output.shape)`` (SI units per SI unit).
    error : dict of str to ndarray
        Richardson's estimate of each derivative's error, same shape.
    """

    case: Case
    of: str
    parameters: tuple[str, ...]
    values: np.ndarray
    nominal: dict[str, np.ndarray]
    derivative: dict[str, np.ndarray]
    error: dict[str, np.ndarray]

    def __getitem__(self, key: tuple[str, str]) -> np.ndarray:
        """``result["top_tension", "tow.speed"]``: one derivative."""
        name, parameter = key
        return self.derivative[name][self.parameters.index(parameter)]

    def elasticity(self, name: str) -> np.ndarray:
        """``(p / q) dq/dp``, the relative change of an output per relative change of each
        parameter (shape ``(p, *output.shape)``; inf where the output is zero)."""
        q = self.nominal[name]
        p = self.values.reshape((-1,) + (1,) * np.ndim(q))
        with np.errstate(divide="ignore", invalid="ignore"):
            return self.derivative[name] * p / q

    def summary(self) -> dict[str, Any]:
        """JSON-ready: ``{"of", "parameters": {path: value}, "derivatives": {output:
        {path: value or {"real", "imag"}}}, "errors": ...}`` (arrays as nested lists)."""

        def plain(array):
            array = np.asarray(array)
            if np.iscomplexobj(array):
                return {"real": array.real.tolist(), "imag": array.imag.tolist()}
            return array.tolist()

        return {
            "of": self.of,
            "parameters": dict(zip(self.parameters, self.values.tolist(), strict=True)),
            "derivatives": {
                name: {p: plain(d[i]) for i, p in enumerate(self.parameters)}
                for name, d in self.derivative.items()
            },
            "errors": {
                name: {p: plain(e[i]) for i, p in enumerate(self.parameters)}
                for name, e in self.error.items()
            },
        }

    def to_dataset(self):
        """An :class:`xarray.Dataset`: ``d_<output>`` and ``error_<output>`` over
        ``parameter`` and the output's own dimensions."""
        import xarray as xr

        variables = {}
        for name, d in self.derivative.items():
            dims = ("parameter", *(f"{name}_{k}" for k in range(d.ndim - 1)))
            variables[f"d_{name}"] = (dims, d)
            variables[f"error_{name}"] = (dims, self.error[name])
            variables[name] = (dims[1:], self.nominal[name])
        return xr.Dataset(
            variables,
            coords={"parameter": list(self.parameters), "value": ("parameter", self.values)},
            attrs={"title": f"cablebody sensitivity of the {self.of}"},
        )


def richardson(differences: Sequence[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """The extrapolated derivative and its error estimate from central differences at
    steps halving from one to the next."""
    rows = [[np.asarray(d)] for d in differences]
    for k in range(1, len(rows)):
        for j in range(1, k + 1):
            previous, above = rows[k][j - 1], rows[k - 1][j - 1]
            rows[k].append(previous + (previous - above) / (4**j - 1))
    best = rows[-1][-1]
    if len(rows) == 1:
        return best, np.full(np.shape(best), np.inf)
    error = np.maximum(np.abs(best - rows[-1][-2]), np.abs(best - rows[-2][-1]))
    return best, error


def sensitivity(
    case: Case,
    parameters: str | Sequence[str],
    of: str = "statics",
    *,
    step: float = 1e-2,
    levels: int = 3,
    **options,
) -> SensitivityResult:
    """Derivatives of an analysis's outputs with respect to case parameters.

    Parameters
    ----------
    case : Case
    parameters : str or sequence of str
        Dotted paths of numeric fields: ``["body.derivatives.C_n_p", "tow.speed"]``.
    of : {"statics", "stability", "frequency", "critical_length", "critical_speed"}
        The outputs: the statics summary's numbers; both families' roots (each followed
        from its nominal value); the force operators, top tension and, with a buoy, the
        RAOs at the case's frequencies; a critical length or speed and the crossing
        root's frequency.
    step : float
        The first step, relative to the parameter (absolute, SI, for a zero parameter).
    levels : int
        Steps ``step, step/2, ...`` (``2 * levels`` evaluations per parameter).
    **options
        For the analysis (``family="longitudinal"`` for a critical length, the
        frequency's ``omega=``, ...).

    Returns
    -------
    SensitivityResult

    Raises
    ------
    InputError
        An unknown ``of``, an unknown path or one to a field that is not a number.
    NoAnswerError
        An analysis without an answer at a perturbed case, or a root lost on the way.
    """
    if of not in QUANTITIES:
        raise InputError(f"sensitivity: of={of!r} is not one of {', '.join(QUANTITIES)}")
    if not 0 < step < 1:
        raise InputError(f"sensitivity: step must be in (0, 1), got {step!r}")
    if not 1 <= levels <= 8:
        raise InputError(f"sensitivity: levels must be 1 to 8, got {levels!r}")
    paths = (parameters,) if isinstance(parameters, str) else tuple(parameters)
    if not paths:
        raise InputError("sensitivity: give at least one parameter")
    values = np.array([value_at(case, path) for path in paths])
    quantity = QUANTITIES[of](**options)
    nominal = quantity.nominal(case)
    derivative = {name: [] for name in nominal}
    error = {name: [] for name in nominal}
    for path, value in zip(paths, values, strict=True):
        first = step * abs(value) if value != 0 else step
        differences = []
        for level in range(levels):
            h = first / 2**level
            up = quantity.at(case.replace({path: value + h}))
            down = quantity.at(case.replace({path: value - h}))
            differences.append({name: (up[name] - down[name]) / (2 * h) for name in nominal})
        for name in nominal:
            best, err = richardson([d[name] for d in differences])
            derivative[name].append(best)
            error[name].append(err)
    return SensitivityResult(
        case=case,
        of=of,
        parameters=paths,
        values=values,
        nominal=nominal,
        derivative={name: np.array(d) for name, d in derivative.items()},
        error={name: np.array(e) for name, e in error.items()},
    )
