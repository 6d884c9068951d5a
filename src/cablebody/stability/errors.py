"""Why a stability analysis has no answer (one line, in the user's words).

The classes live in :mod:`cablebody.errors` (the one tree); they are named here too.
"""

from __future__ import annotations

from ..errors import NotApplicableError, StabilityError

__all__ = ["StabilityError", "StabilityInputError"]


class StabilityInputError(NotApplicableError):
    """The case lacks something the stability analysis needs (a bad input, not a failure)."""
