"""Why a transient run can fail: each a clear, one-line reason, never a silent NaN."""

from __future__ import annotations

__all__ = ["SlackCableError", "SlackWarning", "TransientError"]


class TransientError(RuntimeError):
    """The time integration could not go on; the message says why, when and where."""


class SlackCableError(TransientError):
    """The tension fell below zero somewhere in the cable (``[simulation] slack = "error"``).

    Attributes
    ----------
    time : float
        When the tension first crossed zero, s.
    arc_length : float
        Where: arc length of the element's midpoint from the free end, m.
    """

    def __init__(self, message: str, time: float, arc_length: float):
        super().__init__(message)
        self.time = time
        self.arc_length = arc_length


class SlackWarning(UserWarning):
    """The cable went slack and the run went on because the case asked (``slack = "warn"``)."""
