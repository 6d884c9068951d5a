"""Why a linear analysis has no answer (one line, in the user's words)."""

from __future__ import annotations

__all__ = ["LinearisationError"]


class LinearisationError(ValueError):
    """The linearised cable cannot be built or solved for this equilibrium or input."""
