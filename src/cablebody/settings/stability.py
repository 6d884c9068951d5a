"""The ``[stability]`` section of a case: model, cable discretisation, region, root finder.

All optional; a case without the section gets the defaults::

    [stability]
    model = "cable"              # or "light-cable" (Glauert, Bryant)
    segments = "auto"            # DeLaurier TN 68 segments, or a number
    region = { real = ["-40 1/s", "20 1/s"], imag = ["-1 1/s", "60 1/s"] }
    length_range = ["0.3 ft", "6 ft"]   # where --critical-length looks

Growth rates (``lambda``, perturbations ``~ exp(lambda t)``) are numbers in 1/s or strings
in ``1/s`` or ``rad/s``; a string in Hz is read as ``2 pi f``.
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, model_validator

from ..units import Length, Speed, UnitError, registry

__all__ = ["RegionSettings", "StabilitySettings", "growth_rate"]

_MODEL = ConfigDict(extra="forbid", frozen=True)


def growth_rate(value: Any) -> float:
    """A growth rate or angular frequency as a number in 1/s.

    Raises
    ------
    UnitError
        If the value is not a finite number or a quantity of dimension 1/time.
    """
    expected = 'a rate such as 2.5 (1/s), "2.5 1/s" or "3 rad/s"'
    if isinstance(value, bool):
        raise UnitError(f"expected {expected}, got {value!r}")
    if isinstance(value, (int, float)):
        number = float(value)
    elif isinstance(value, str):
        try:
            quantity = registry().Quantity(value.strip())
        except Exception:
            raise UnitError(f"expected {expected}, got {value!r} (not a quantity)") from None
        if quantity.dimensionality != (1 / registry().second).dimensionality:
            raise UnitError(
                f"expected {expected}, got {value!r} (dimension {quantity.dimensionality})"
            )
        if "hertz" in str(quantity.units):
            number = 2 * math.pi * float(quantity.to("Hz").magnitude)
        else:
            number = float(quantity.to("1/s").magnitude)
    else:
        raise UnitError(f"expected {expected}, got {value!r}")
    if not math.isfinite(number):
        raise UnitError(f"expected {expected}, got {value!r} (not finite)")
    return number


GrowthRate = Annotated[float, BeforeValidator(growth_rate)]


class RegionSettings(BaseModel):
    """A rectangle of the complex ``lambda`` plane: ``real = [low, high]``, ``imag = [...]``."""

    model_config = _MODEL

    real: tuple[GrowthRate, GrowthRate]
    imag: tuple[GrowthRate, GrowthRate]

    @model_validator(mode="after")
    def _ordered(self):
        if not (self.real[0] < self.real[1] and self.imag[0] < self.imag[1]):
            raise ValueError(
                f"the region needs real[0] < real[1] and imag[0] < imag[1] "
                f"(got real = {list(self.real)}, imag = {list(self.imag)})"
            )
        return self


class StabilitySettings(BaseModel):
    """How the stability analysis is made (``[stability]``).

    Parameters
    ----------
    model : {"cable", "light-cable"}
        ``cable``: DeLaurier's theory, the cable's own dynamics closing the body's
        equations (a transcendental characteristic equation). ``light-cable``: the
        classical model of a rigid body on a massless cable in instantaneous equilibrium
        (Glauert, Bryant; a polynomial).
    segments : int or "auto"
        DeLaurier TN 68's constant-coefficient segments of the equilibrium. ``auto`` uses
        enough that no segment turns by more than 0.05 rad or changes its tension by more
        than 5 % (at least 1, at most 32).
    method : {"segments", "magnus", "ode"}
        Transfer along the cable (a name of :data:`cablebody.linear.TRANSFERS`): exact
        per DeLaurier segment, or the variable-coefficient ODE to ``rtol = 1e-8`` by the
        sixth-order Magnus integrator or by ``solve_ivp``.
    drag : {"jacobian", "breslin"}
        Linearisation of the cable's drag (:mod:`cablebody.linear.drag`).
    root_finder : str
        A name of :data:`cablebody.stability.roots.ROOT_FINDERS`: ``"argument"`` (argument
        principle with subdivision, the default) or ``"eigen"`` (seeds from a discretised
        eigenproblem polished by Newton, the count checked by the argument principle).
    tolerance : float
        Relative accuracy of the roots (in units of the region's size).
    region : RegionSettings, optional
        Where to look for roots, 1/s. By default a rectangle from the system's time scales
        (docs/theory/stability.md section 6).
    length_range : (m, m), optional
        Cable lengths searched for a critical length (default 0.1 to 5 times the case's).
    length_points : int
        Lengths sampled over ``length_range`` before the crossing is bracketed.
    speed_range : (m/s, m/s), optional
        Speeds searched for a critical speed (default 0.2 to 3 times the case's).
    """

    model_config = _MODEL

    model: Literal["cable", "light-cable"] = "cable"
    segments: int | Literal["auto"] = "auto"
    # the keys of cablebody.linear.TRANSFERS (a test keeps them equal; the models layer
    # does not import the linear cable)
    method: Literal["segments", "magnus", "ode"] = "segments"
    drag: Literal["jacobian", "breslin"] = "jacobian"
    root_finder: str = "argument"
    tolerance: float = Field(default=1e-12, ge=1e-15, lt=1e-3)
    region: RegionSettings | None = None
    length_range: tuple[Length, Length] | None = None
    length_points: int = Field(default=16, ge=3, le=10_000)
    speed_range: tuple[Speed, Speed] | None = None

    @model_validator(mode="after")
    def _check(self):
        # root_finder is checked against ROOT_FINDERS by the verb (the models layer does
        # not import the stability package).
        if isinstance(self.segments, int) and not 1 <= self.segments <= 100_000:
            raise ValueError(f"segments must be 'auto' or from 1 to 100000 (got {self.segments})")
        for name in ("length_range", "speed_range"):
            bounds = getattr(self, name)
            if bounds is not None and not 0 < bounds[0] < bounds[1]:
                raise ValueError(f"{name} needs 0 < low < high (got {list(bounds)})")
        return self
