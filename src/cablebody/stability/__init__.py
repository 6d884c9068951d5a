"""Linear stability of towed and tethered bodies on their cables (DeLaurier).

The public verb is :func:`stability`: the roots of the longitudinal and lateral
characteristic equations in a region of the complex plane, each verified, with frequency,
damping, DeLaurier's ``lambda b / (2U)`` and mode shape. Around it: the critical cable
length and speed (:func:`critical_length`, :func:`critical_speed`), root loci
(:func:`root_locus`) and stability maps (:func:`stability_map`). ``cablebody.stability``
is this package made callable, so ``cb.stability(case)`` is the verb while
``cb.stability.critical_length`` and ``import cablebody.stability.roots`` keep working.
Derivation: docs/theory/stability.md.
"""

from __future__ import annotations

from ..verbs import callable_package
from .critical import CriticalPoint, critical_length, critical_speed, critical_value
from .errors import StabilityError, StabilityInputError
from .locus import RootLocus, root_locus, stability_map
from .problem import StabilityProblem
from .result import FamilyRoots, StabilityResult, StabilityRoot
from .solver import solve_family, stability

__all__ = [
    "CriticalPoint",
    "FamilyRoots",
    "RootLocus",
    "StabilityError",
    "StabilityInputError",
    "StabilityProblem",
    "StabilityResult",
    "StabilityRoot",
    "critical_length",
    "critical_speed",
    "critical_value",
    "root_locus",
    "solve_family",
    "stability",
    "stability_map",
]


callable_package(__name__, stability)
