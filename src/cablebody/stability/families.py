"""The two families of small motions of a body on its cable (DeLaurier CR-2021 section 3).

A body whose cable hangs in the vertical plane of the stream has motions that separate
into the *longitudinal* family (surge, heave, pitch; the cable moving in that plane) and
the *lateral* family (sway, roll, yaw; the cable moving across it). This is the one list
of their names, and the plane of :mod:`cablebody.linear` each moves the cable in.
"""

from __future__ import annotations

from .errors import StabilityInputError

__all__ = ["CABLE_PLANES", "FAMILIES", "check_family"]

#: The families, in the order results list them.
FAMILIES = ("longitudinal", "lateral")

#: The cable's plane of motion in each family (``plane`` of :mod:`cablebody.linear`).
CABLE_PLANES = {"longitudinal": "in-plane", "lateral": "lateral"}


def check_family(family: str) -> str:
    """``family`` if it is one of :data:`FAMILIES`.

    Raises
    ------
    StabilityInputError
        For any other name.
    """
    if family not in FAMILIES:
        raise StabilityInputError(
            f"family must be one of {', '.join(map(repr, FAMILIES))}, got {family!r}"
        )
    return family
