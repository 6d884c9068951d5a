"""Fluid loads on a cable element: drag laws behind one interface.

The law is a choice of the case (``cable.drag.law`` in a case file), never a constant in
the code. :data:`DRAG_LAWS` is the name-to-class table.
"""

from typing import Annotated

from pydantic import Field

from .base import DragJacobian, DragLaw
from .breslin import BreslinDrag
from .hoerner import HoernerDrag
from .quadratic import NormalTangentialDrag

#: Name (the ``law`` key of a case file) to class.
DRAG_LAWS: dict[str, type[DragLaw]] = {
    "normal-tangential": NormalTangentialDrag,
    "hoerner": HoernerDrag,
    "breslin": BreslinDrag,
}

#: The pydantic type of a case's ``cable.drag``: one of the laws, chosen by ``law``.
AnyDragLaw = Annotated[NormalTangentialDrag | HoernerDrag | BreslinDrag, Field(discriminator="law")]

__all__ = [
    "DRAG_LAWS",
    "AnyDragLaw",
    "BreslinDrag",
    "DragJacobian",
    "DragLaw",
    "HoernerDrag",
    "NormalTangentialDrag",
]
