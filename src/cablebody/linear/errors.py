"""Why a linear analysis has no answer (one line, in the user's words).

The class lives in :mod:`cablebody.errors` (the one tree); it is named here too.
"""

from __future__ import annotations

from ..errors import LinearisationError

__all__ = ["LinearisationError"]
