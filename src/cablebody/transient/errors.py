"""Why a transient run can fail: each a clear, one-line reason, never a silent NaN.

The error classes live in :mod:`cablebody.errors` (the one tree); they are named here too.
"""

from __future__ import annotations

from ..errors import SlackCableError, TransientError

__all__ = ["SlackCableError", "SlackWarning", "TransientError"]


class SlackWarning(UserWarning):
    """The cable went slack and the run went on because the case asked (``slack = "warn"``)."""
