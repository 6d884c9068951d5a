"""Why a statics solve can fail: each a clear, one-line reason, never a wrong number."""

from __future__ import annotations

__all__ = ["NoEquilibriumError", "SlackCableError", "StaticsError"]


class StaticsError(RuntimeError):
    """The statics could not find an equilibrium; the message says why."""


class NoEquilibriumError(StaticsError):
    """No equilibrium exists for this case (line too short, body sinks, ...)."""


class SlackCableError(StaticsError):
    """The equilibrium would need compression (negative tension) somewhere in the cable."""
