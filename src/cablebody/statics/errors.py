"""Why a statics solve can fail: each a clear, one-line reason, never a wrong number.

The classes live in :mod:`cablebody.errors` (the one tree); they are named here too.
"""

from __future__ import annotations

from ..errors import NoEquilibriumError, SlackCableError, StaticsError

__all__ = ["NoEquilibriumError", "SlackCableError", "StaticsError"]
