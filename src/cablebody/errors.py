"""The one tree of cablebody's errors: bad input, no answer, numerical failure.

Every error cablebody raises on purpose is a :class:`CablebodyError`, in one of three
branches, so a caller (a script, the CLI's exit codes, a sweep's failed points) can tell
them apart without knowing which analysis raised them:

``InputError`` (also a ``ValueError``)
    The input is wrong or does not suit the analysis: a missing or misspelt field, a
    quantity of the wrong dimension, a towed case given to an analysis of anchored lines.
    Nothing was computed. The CLI exits 2; a sweep refuses to start.
``NoAnswerError`` (also a ``RuntimeError``)
    The input is valid but the physics has no answer: no equilibrium, a slack cable, a
    body that sinks, roots that cannot be verified. The CLI exits 1; a sweep records the
    point as NaN with the message.
``NumericalError`` (also a ``RuntimeError``)
    A solver failed (no convergence within its budget, a non-finite value): not a
    statement about the physics. The CLI exits 1; a sweep records the point.

The line between the first two: a ``NotApplicableError`` is known from the case's
structure before anything is solved (a towed case for the force operators of an anchored
line, no ``[body]`` for a stability analysis); what is found only while solving (a line
that touches down, which the linearised cable does not model) is a ``NoAnswerError``.

Each analysis has its own class under ``NoAnswerError`` (``StaticsError``,
``StabilityError``, ``LinearisationError``, ``TransientError``), and there is one
:class:`SlackCableError`, for the statics and the transient alike.

Anything else that escapes (``TypeError``, ``IndexError``, a bare ``ValueError``) is a
defect of cablebody: it is not caught, and a sweep lets it rise.
"""

from __future__ import annotations

__all__ = [
    "CablebodyError",
    "InputError",
    "LinearisationError",
    "NoAnswerError",
    "NoEquilibriumError",
    "NotApplicableError",
    "NumericalError",
    "SlackCableError",
    "StabilityError",
    "StaticsError",
    "TransientError",
]


class CablebodyError(Exception):
    """Base of every error cablebody raises on purpose; the message is one line."""


class InputError(CablebodyError, ValueError):
    """The input is wrong or does not suit the analysis; nothing was computed."""


class NotApplicableError(InputError):
    """A valid case that this analysis cannot take (e.g. a towed case for the force
    operators of an anchored line); the message names what the analysis needs."""


class NoAnswerError(CablebodyError, RuntimeError):
    """The input is valid but the physics has no answer; the message says why."""


class NumericalError(CablebodyError, RuntimeError):
    """A solver failed (no convergence within its budget, a non-finite value)."""


# --- one class per analysis, under NoAnswerError -------------------------------------


class StaticsError(NoAnswerError):
    """The statics could not find an equilibrium; the message says why."""


class NoEquilibriumError(StaticsError):
    """No equilibrium exists for this case (line too short, body sinks, ...)."""


class StabilityError(NoAnswerError):
    """The stability analysis could not give a complete, verified answer for this case."""


class LinearisationError(NoAnswerError):
    """The linearised cable cannot be built or solved for this equilibrium."""


class TransientError(NoAnswerError):
    """The time integration could not go on; the message says why, when and where."""


class SlackCableError(StaticsError, TransientError):
    """The cable would need compression (negative tension) somewhere.

    Raised by the statics (no taut equilibrium) and by the transient (the tension fell
    below zero during the run, with ``[simulation] slack = "error"``); ``except
    StaticsError`` and ``except TransientError`` both catch it.

    Attributes
    ----------
    arc_length : float or None
        Where, m (statics: from the bottom end; transient: the element's midpoint from the
        free end).
    time : float or None
        When the tension first crossed zero, s (transient only).
    """

    def __init__(self, message: str, time: float | None = None, arc_length: float | None = None):
        super().__init__(message)
        self.time = time
        self.arc_length = arc_length
