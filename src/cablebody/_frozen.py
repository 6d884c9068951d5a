"""Results are values: the arrays of a frozen result cannot be written either.

``@dataclass(frozen=True)`` stops ``result.x = ...`` but not ``result.x[0] = ...``. A
result calls :func:`freeze_arrays` in its ``__post_init__``: every ndarray field becomes
read-only, so ``result.x[0] = 1.0`` raises ``ValueError: assignment destination is
read-only``. A writable array is copied first, so that the array the solver (or the user,
e.g. an ``omega`` passed in) still holds stays writable and cannot change the result.
"""

from __future__ import annotations

import dataclasses

import numpy as np

__all__ = ["freeze_arrays", "read_only"]


def read_only(array: np.ndarray) -> np.ndarray:
    """``array`` if it is read-only already, else a read-only copy of it."""
    if not array.flags.writeable:
        return array
    copy = array.copy()
    copy.flags.writeable = False
    return copy


def freeze_arrays(instance) -> None:
    """Make every ndarray field of the (frozen) dataclass ``instance`` read-only, in place."""
    for field in dataclasses.fields(instance):
        value = getattr(instance, field.name)
        if isinstance(value, np.ndarray):
            object.__setattr__(instance, field.name, read_only(value))
