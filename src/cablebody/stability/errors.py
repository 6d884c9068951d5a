"""Why a stability analysis has no answer (one line, in the user's words)."""

from __future__ import annotations

__all__ = ["StabilityError", "StabilityInputError"]


class StabilityError(ValueError):
    """The stability analysis could not give a complete, verified answer for this case."""


class StabilityInputError(StabilityError):
    """The case lacks something the stability analysis needs (a bad input, not a failure)."""
