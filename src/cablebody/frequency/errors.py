"""Why a frequency response has no answer: the linearised cable's errors (the one tree)."""

from __future__ import annotations

from ..errors import LinearisationError, NotApplicableError

__all__ = ["LinearisationError", "NotApplicableError"]
