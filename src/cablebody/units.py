"""Quantities with units at the edge, plain SI floats inside.

A case file may give any physical quantity as a number (read as SI) or as a string with
units, ``"1.09 ft"``, ``"0.566 m/s"``, ``"2.5 knot"``. This module turns such values into
SI floats once, checking the dimension, so that the numerical core never sees a unit.

pint is the authority on every unit; its import and registry cost about half a second,
which a command-line call should not pay for ``"300 m"``. So a string of the plain form
``<number> <unit expression>`` is converted as ``number * factor(unit, dimension)``, where
the factor is pint's own answer for one unit of that expression, memoised in the process
and in a small JSON file in the user's cache folder (``$CABLEBODY_CACHE_DIR``, default
``$XDG_CACHE_HOME/cablebody`` or ``~/.cache/cablebody``; set it to an empty string to keep
nothing on disk). The file is tied to the installed pint (its path and modification time),
so a new pint recomputes every factor. Any other string (an expression pint must evaluate
whole, an error) goes to pint directly.
"""

from __future__ import annotations

import json
import math
import os
import re
import tempfile
from functools import lru_cache
from typing import TYPE_CHECKING, Any

from .errors import InputError

if TYPE_CHECKING:
    import pint

__all__ = ["DIMENSIONS", "UnitError", "bounded", "registry", "to_si"]


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    """The one pint registry of cablebody (created lazily; pint is slow to import)."""
    import pint

    ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
    return ureg


class UnitError(InputError):
    """A value that is not a quantity of the expected dimension."""


#: The dimensions cablebody accepts, by name: (SI unit, example for error messages).
DIMENSIONS: dict[str, tuple[str, str]] = {
    "length": ("m", '"300 m"'),
    "speed": ("m/s", '"0.566 m/s"'),
    "acceleration": ("m/s^2", '"9.81 m/s^2"'),
    "density": ("kg/m^3", '"1025 kg/m^3"'),
    "kinematic_viscosity": ("m^2/s", '"1.19e-6 m^2/s"'),
    "mass": ("kg", '"120 kg"'),
    "mass_per_length": ("kg/m", '"30 kg/m"'),
    "force": ("N", '"1500 N"'),
    "force_per_length": ("N/m", '"17.76 N/m"'),
    "area": ("m^2", '"0.5 m^2"'),
    "volume": ("m^3", '"0.2 m^3"'),
    "time": ("s", '"60 s"'),
    "angle": ("rad", '"10 deg"'),
    "angular_rate": ("rad/s", '"0.5 deg/s"'),
    "moment_of_inertia": ("kg*m^2", '"2.5 kg*m^2"'),
    "dimensionless": ("", "0.5"),
}


def to_si(value: Any, dimension: str) -> float:
    """Convert a number or a quantity string to an SI float of the given dimension.

    Parameters
    ----------
    value : float, int or str
        A plain number (taken as SI) or a string such as ``"33.2 mm"``.
    dimension : str
        A key of :data:`DIMENSIONS`.

    Returns
    -------
    float
        The value in SI units.

    Raises
    ------
    UnitError
        If the value is not a finite number or has the wrong dimension.
    """
    unit, example = DIMENSIONS[dimension]
    name = dimension.replace("_", " ")
    expected = f"{'an' if name[0] in 'aeiou' else 'a'} {name} such as {example}"
    if isinstance(value, bool):
        raise UnitError(f"expected {expected}, got {value!r}")
    if isinstance(value, (int, float)):
        number = float(value)
    elif isinstance(value, str):
        number = _string_to_si(value, dimension, unit, expected)
    else:
        raise UnitError(f"expected {expected}, got {value!r}")
    if not math.isfinite(number):
        raise UnitError(f"expected {expected}, got {value!r} (not finite)")
    return number


#: ``<number> <unit expression>``: a unit expression of names, ``*``, ``/``, powers and
#: parentheses, with a minus sign only in an exponent, so that ``number * factor(unit)``
#: is exactly what pint makes of the whole string (``"3 m + 2 ft"`` does not match).
_PLAIN = re.compile(
    r"\s*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)\s*"
    r"((?:[A-Za-z_\u00b0\u00b5\u03bc][A-Za-z0-9_\u00b0\u00b5\u03bc]*|\*\*-?|\^-?|[*/().\s]|\d)+)\s*"
)


def _string_to_si(value: str, dimension: str, unit: str, expected: str) -> float:
    match = _PLAIN.fullmatch(value)
    if match is not None and re.search(r"[A-Za-z_\u00b0\u00b5\u03bc]", match.group(2)):
        factor = _factor(match.group(2).strip(), dimension, unit, expected, value)
        return float(match.group(1)) * factor
    return _pint_to_si(value, dimension, unit, expected)


def _pint_to_si(value: str, dimension: str, unit: str, expected: str) -> float:
    import pint

    ureg = registry()
    try:
        quantity = ureg.Quantity(value.strip())
    except Exception:
        raise UnitError(f"expected {expected}, got {value!r} (not a quantity)") from None
    if dimension == "angle" and quantity.dimensionless:
        return float(quantity.to("radian").magnitude)
    try:
        return (
            float(quantity.to(unit).magnitude)
            if unit
            else float(quantity.to("dimensionless").magnitude)
        )
    except pint.DimensionalityError:
        raise UnitError(
            f"expected {expected}, got {value!r} (dimension {quantity.dimensionality})"
        ) from None


def _factor(unit_text: str, dimension: str, unit: str, expected: str, value: str) -> float:
    """SI value of one ``unit_text`` as a ``dimension``: pint's answer, memoised."""
    key = f"{dimension}|{unit_text}"
    cache = _factors()
    factor = cache.get(key)
    if factor is None:
        # Errors name the user's whole string, as pint's path does.
        try:
            factor = _pint_to_si(f"1 {unit_text}", dimension, unit, expected)
        except UnitError as error:
            raise UnitError(str(error).replace(repr(f"1 {unit_text}"), repr(value))) from None
        cache[key] = factor
        _save_factors(cache)
    return factor


def _cache_file() -> str | None:
    folder = os.environ.get("CABLEBODY_CACHE_DIR")
    if folder is None:
        base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
        folder = os.path.join(base, "cablebody")
    return os.path.join(folder, "unit-factors.json") if folder else None


def _pint_stamp() -> str:
    """Which pint the factors came from: its package file and modification time."""
    from importlib.util import find_spec

    spec = find_spec("pint")
    origin = spec.origin if spec is not None and spec.origin else ""
    try:
        return f"{origin}:{os.stat(origin).st_mtime_ns}"
    except OSError:
        return origin


@lru_cache(maxsize=1)
def _factors() -> dict[str, float]:
    path = _cache_file()
    if path is None:
        return {}
    try:
        with open(path, encoding="utf-8") as handle:
            stored = json.load(handle)
    except (OSError, ValueError):
        return {}
    if not isinstance(stored, dict) or stored.get("pint") != _pint_stamp():
        return {}
    factors = stored.get("factors", {})
    return {str(k): float(v) for k, v in factors.items() if isinstance(v, (int, float))}


def _save_factors(factors: dict[str, float]) -> None:
    """Write the memo atomically; a cache that cannot be written is simply not kept."""
    path = _cache_file()
    if path is None:
        return
    try:
        folder = os.path.dirname(path)
        os.makedirs(folder, exist_ok=True)
        descriptor, temporary = tempfile.mkstemp(dir=folder, suffix=".tmp")
        with os.fdopen(descriptor, "w", encoding="utf-8") as handle:
            json.dump({"pint": _pint_stamp(), "factors": factors}, handle)
        os.replace(temporary, path)
    except OSError:
        pass


# --- pydantic field types: a quantity is parsed once, where the input enters -------------

from typing import Annotated  # noqa: E402

from pydantic import AfterValidator, BeforeValidator  # noqa: E402


def _parser(dimension: str):
    def parse(value: Any) -> Any:
        return to_si(value, dimension)

    return parse


def quantity(dimension: str):
    """The pydantic type of a field holding a quantity of this dimension (an SI float)."""
    return Annotated[float, BeforeValidator(_parser(dimension))]


def bounded(dimension: str, largest: float):
    """A quantity type whose magnitude may not exceed ``largest`` (SI).

    A range check at the edge for values no physical case can have (a length of 1e300 m):
    they would overflow in the solvers and come back as a misleading physical verdict.
    """
    unit = DIMENSIONS[dimension][0]

    def check(value: float) -> float:
        if abs(value) > largest:
            raise ValueError(
                f"{value:.6g} {unit} is beyond the plausible range (magnitude up to "
                f"{largest:g} {unit})"
            )
        return value

    return Annotated[float, BeforeValidator(_parser(dimension)), AfterValidator(check)]


Length = quantity("length")
Speed = quantity("speed")
Acceleration = quantity("acceleration")
Density = quantity("density")
KinematicViscosity = quantity("kinematic_viscosity")
Mass = quantity("mass")
MassPerLength = quantity("mass_per_length")
Force = quantity("force")
ForcePerLength = quantity("force_per_length")
Area = quantity("area")
Volume = quantity("volume")
Time = quantity("time")
Angle = quantity("angle")
AngularRate = quantity("angular_rate")
MomentOfInertia = quantity("moment_of_inertia")
Dimensionless = quantity("dimensionless")
