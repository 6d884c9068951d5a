"""Quantities with units at the edge, plain SI floats inside.

A case file may give any physical quantity as a number (read as SI) or as a string with
units, ``"1.09 ft"``, ``"0.566 m/s"``, ``"2.5 knot"``. This module turns such values into
SI floats once, checking the dimension, so that the numerical core never sees a unit.
"""

from __future__ import annotations

import math
from functools import lru_cache
from typing import Any

import pint

from .errors import InputError

__all__ = ["DIMENSIONS", "UnitError", "bounded", "registry", "to_si"]


@lru_cache(maxsize=1)
def registry() -> pint.UnitRegistry:
    """The one pint registry of cablebody (created lazily; pint is slow to import)."""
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
    expected = f"a {dimension.replace('_', ' ')} such as {example}"
    if isinstance(value, bool):
        raise UnitError(f"expected {expected}, got {value!r}")
    if isinstance(value, (int, float)):
        number = float(value)
    elif isinstance(value, str):
        ureg = registry()
        try:
            quantity = ureg.Quantity(value.strip())
        except Exception:
            raise UnitError(f"expected {expected}, got {value!r} (not a quantity)") from None
        if dimension == "angle" and quantity.dimensionless:
            number = float(quantity.to("radian").magnitude)
        else:
            try:
                number = (
                    float(quantity.to(unit).magnitude)
                    if unit
                    else float(quantity.to("dimensionless").magnitude)
                )
            except pint.DimensionalityError:
                raise UnitError(
                    f"expected {expected}, got {value!r} (dimension {quantity.dimensionality})"
                ) from None
    else:
        raise UnitError(f"expected {expected}, got {value!r}")
    if not math.isfinite(number):
        raise UnitError(f"expected {expected}, got {value!r} (not finite)")
    return number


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
MomentOfInertia = quantity("moment_of_inertia")
Dimensionless = quantity("dimensionless")
