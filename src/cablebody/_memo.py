"""A small memo of values derived from frozen objects, keyed by the object's identity.

Frozen pydantic models cannot hold a cache of their own without it taking part in their
equality (pydantic compares private attributes too), and hashing a whole case costs more
than some of the values derived from it. The memo keeps the object itself with each entry,
so an ``id`` is never reused while its entry lives, and keeps only the newest entries.
"""

from __future__ import annotations

from collections.abc import Callable, Hashable
from typing import Any

__all__ = ["IdentityMemo"]


class IdentityMemo:
    """``memo(obj, compute, *extra)``: ``compute(obj, *extra)``, computed once per object,
    function and extra arguments.

    Parameters
    ----------
    kept : int
        Entries kept; the oldest goes first.
    """

    def __init__(self, kept: int = 64):
        self._kept = kept
        self._entries: dict = {}

    def __call__(self, obj: Any, compute: Callable, *extra: Hashable):
        key = (id(obj), compute, *extra)
        known = self._entries.get(key)
        if known is not None and known[0] is obj:
            return known[1]
        value = compute(obj, *extra)
        self._entries[key] = (obj, value)
        if len(self._entries) > self._kept:
            try:  # the oldest goes (another thread may have taken it first)
                self._entries.pop(next(iter(self._entries)), None)
            except (RuntimeError, StopIteration):
                pass
        return value
