"""Why a linear analysis has no answer, or cannot take its input (one line, in the user's words).

The branches live in :mod:`cablebody.errors` (the one tree); the linear ones are named here:

* :class:`LinearInputError` (an ``InputError``): a bad argument to the linearised cable;
* :class:`LinearisationNotApplicable` (a ``LinearisationError``): an equilibrium the model
  does not cover (found only once the statics is solved, so a "no answer", not a bad
  input: a sweep records such a point and goes on);
* ``LinearisationError`` (a ``NoAnswerError``): the linearised cable has no answer (an
  impedance that does not exist, a tension that vanishes inside the span);
* ``NumericalError``: a transfer overflowed or did not converge.
"""

from __future__ import annotations

from ..errors import InputError, LinearisationError, NumericalError

__all__ = [
    "LinearInputError",
    "LinearisationError",
    "LinearisationNotApplicable",
    "NumericalError",
]


class LinearInputError(InputError):
    """A bad argument to the linearised cable: an unknown transfer method, plane, end or
    drag linearisation, or an option the transfer does not take. Nothing was computed."""


class LinearisationNotApplicable(LinearisationError):
    """An equilibrium the linearised cable does not model: part of the line on the seabed,
    or a moving end without tension.

    A ``NoAnswerError``, not an ``InputError``: whether an equilibrium touches down is
    known only once it is solved (a sweep over the line's length may cross into it), so
    the analysis has no answer for that equilibrium rather than a wrong input. The
    message names the limit of the model.
    """
