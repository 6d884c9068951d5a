"""Sensitivities and uncertainty: how the answers move with the case's parameters.

:func:`sensitivity` gives derivatives of an analysis's outputs (the statics' summary
numbers, the stability roots, the force operators and RAOs, a critical length or speed)
with respect to any numeric case field by its dotted path, by central differences
extrapolated by Richardson's method, with an error estimate (:mod:`.derivatives`).
:func:`uncertainty` propagates parameter ranges or distributions to the same outputs: a
Latin-hypercube sample run on the sweep executors, and the vertex bounds of the ranges
(:mod:`.uncertainty`). Theory: ``docs/theory/sensitivity.md``.
"""

from ..verbs import callable_package
from .derivatives import QUANTITIES, SensitivityResult, sensitivity
from .uncertainty import UncertaintyResult, uncertainty

__all__ = ["QUANTITIES", "SensitivityResult", "UncertaintyResult", "sensitivity", "uncertainty"]

callable_package(__name__, sensitivity)  # cb.sensitivity(...) is the verb
