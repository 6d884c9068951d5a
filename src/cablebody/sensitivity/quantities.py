"""What a sensitivity differentiates: each analysis's outputs as named arrays.

A :class:`Quantity` evaluates the nominal case once (:meth:`Quantity.nominal`, which may
keep state: the stability roots to follow) and then any perturbed case
(:meth:`Quantity.at`), giving the same names and shapes each time.
"""

from __future__ import annotations

import math
from numbers import Real
from typing import Any

import numpy as np

from ..case import Case
from ..errors import InputError, NoAnswerError

__all__ = ["QUANTITIES", "Quantity", "value_at"]


def value_at(case: Case, path: str) -> float:
    """The numeric value (SI) of the case field at a dotted path (``"tow.speed"``,
    ``"cable.sections.1.length"``, ``"body.derivatives.C_n_p"``).

    Raises
    ------
    InputError
        An unknown path, or a field that is not a number.
    """
    value: Any = case
    walked = []
    for part in path.split("."):
        walked.append(part)
        if isinstance(value, (tuple, list)) and part.isdigit() and int(part) < len(value):
            value = value[int(part)]
        elif hasattr(value, part) and not part.startswith("_"):
            value = getattr(value, part)
        else:
            raise InputError(f"sensitivity: {'.'.join(walked)!r} is not a field of the case")
    speed = getattr(value, "speed", None)  # a uniform current { speed, heading }
    if not isinstance(value, Real) and isinstance(speed, Real) and not isinstance(speed, bool):
        value = speed
    if isinstance(value, bool) or not isinstance(value, Real) or not math.isfinite(value):
        raise InputError(
            f"sensitivity: {path!r} is {value!r}, not a number: only numeric fields have "
            "derivatives"
        )
    return float(value)


class Quantity:
    """Outputs of one analysis, by name: arrays of fixed shapes."""

    #: Name of the analysis (``of=``).
    name: str

    def __init__(self, **options):
        self.options = options

    def nominal(self, case: Case) -> dict[str, np.ndarray]:
        return self.at(case)

    def at(self, case: Case) -> dict[str, np.ndarray]:
        raise NotImplementedError


class StaticsQuantity(Quantity):
    """The numbers of the statics summary (top tension, angles, layback, ...), SI."""

    name = "statics"

    def at(self, case):
        from ..statics import statics

        summary = statics(case).summary()
        return {
            key: np.asarray(float(value))
            for key, value in summary.items()
            if isinstance(value, Real) and not isinstance(value, bool)
        }


class StabilityQuantity(Quantity):
    """The roots of both families, 1/s: those of the nominal case, each followed to the
    perturbed case by Newton's method from where it was (so a root keeps its index)."""

    name = "stability"

    def nominal(self, case):
        from ..stability import stability

        result = stability(case, modes=False, **self.options)
        self.roots = {
            family: np.asarray(result.family(family).growth_rates, complex)
            for family in ("longitudinal", "lateral")
        }
        self.scales = {
            family: result.family(family).region.size for family in ("longitudinal", "lateral")
        }
        return dict(self.roots)

    def at(self, case):
        from ..stability.problem import StabilityProblem
        from ..stability.solver import polish

        problem = StabilityProblem.from_case(case)
        out = {}
        for family, roots in self.roots.items():
            if roots.size == 0:
                out[family] = roots
                continue
            moved, converged, _ = polish(problem, family, roots, self.scales[family])
            if not np.all(converged):
                lost = roots[~converged][0]
                raise NoAnswerError(
                    f"sensitivity: lost the {family} root {lost:.6g} 1/s while following it "
                    "to a perturbed case (give a smaller step)"
                )
            out[family] = moved
        return out


class FrequencyQuantity(Quantity):
    """The force operators (impedance, N/m) at the case's frequencies and, with a buoy,
    its RAOs and top tension per wave amplitude; for a towed case the transfer functions
    from the towing point's motion (body motion, top and body tension)."""

    name = "frequency"

    def at(self, case):
        from ..frequency import frequency
        from ..frequency.towed import TowedResponse

        result = frequency(case, **self.options)
        if isinstance(result, TowedResponse):
            return {
                "body_motion": result.body_motion,
                "top_tension": result.top_tension,
                "body_tension": result.body_tension,
            }
        out = {"impedance": result.impedance, "top_tension": result.cable.top_tension}
        if result.buoy is not None:
            out["rao"] = result.buoy.rao
            out["top_tension_per_wave_amplitude"] = result.buoy.top_tension
        return out


class CriticalQuantity(Quantity):
    """A critical length or speed (m, m/s) and the crossing root's frequency (1/s)."""

    def __init__(self, which: str, **options):
        super().__init__(**options)
        self.which = which
        self.name = which

    def at(self, case):
        from ..stability import critical

        point = getattr(critical, self.which)(case, **self.options)
        if point.value is None:
            raise NoAnswerError(
                f"sensitivity: no {self.which.replace('_', ' ')} within the range "
                f"({'; '.join(point.messages) or 'the family does not cross'})"
            )
        return {
            self.which: np.asarray(point.value),
            "crossing_frequency": np.asarray(abs(point.growth_rate.imag)),
        }


#: ``of=`` names and their quantities.
QUANTITIES = {
    "statics": StaticsQuantity,
    "stability": StabilityQuantity,
    "frequency": FrequencyQuantity,
    "critical_length": lambda **o: CriticalQuantity("critical_length", **o),
    "critical_speed": lambda **o: CriticalQuantity("critical_speed", **o),
}
