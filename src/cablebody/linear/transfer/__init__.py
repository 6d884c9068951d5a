r"""Transfer of the linearised cable's state along its length, and its end response.

Three ways of carrying the fixed end's admissible states to the moving end
(docs/theory/linear_cable.md, section 4), each a :class:`Transfer` named in
:data:`TRANSFERS`:

* ``"segments"``, :class:`SegmentTransfer` (DeLaurier TN 68): constant coefficients per
  segment, so the transfer over a segment is exactly ``expm(A h)``; converges to the
  exact ODE as ``1/n^2``;
* ``"magnus"``, :class:`MagnusTransfer`: the exact coefficients by a sixth-order Magnus
  integrator whose grid is halved, per growth rate, until the end response settles to
  ``rtol`` (the fast accurate one);
* ``"ode"``, :class:`SolveIvpTransfer`: the exact coefficients by
  :func:`scipy.integrate.solve_ivp` (the independent check).

A fourth way is one subclass of :class:`Transfer` that fills ``_propagate``;
:meth:`cablebody.linear.LinearCable.end_response` takes it as ``method`` as it takes a
name of :data:`TRANSFERS`.
"""

from __future__ import annotations

from ..errors import LinearInputError
from .base import ENDS, PLANES, Transfer, TransferOptions
from .magnus import MagnusTransfer, coefficient_kinks
from .ode import SolveIvpTransfer
from .response import EndResponse
from .segments import SegmentTransfer

__all__ = [
    "ENDS",
    "PLANES",
    "TRANSFERS",
    "EndResponse",
    "MagnusTransfer",
    "SegmentTransfer",
    "SolveIvpTransfer",
    "Transfer",
    "TransferOptions",
    "coefficient_kinks",
    "transfer_class",
]

#: Name (the ``method`` of the ``[stability]`` and ``[frequency]`` settings, and of
#: :meth:`LinearCable.end_response`) to transfer class.
TRANSFERS: dict[str, type[Transfer]] = {
    cls.name: cls for cls in (SegmentTransfer, MagnusTransfer, SolveIvpTransfer)
}


def transfer_class(method: str | type[Transfer]) -> type[Transfer]:
    """The transfer class of ``method``: a name of :data:`TRANSFERS` or a :class:`Transfer`
    subclass (returned as it is).

    Raises
    ------
    LinearInputError
        For an unknown name, or a class that is not a concrete :class:`Transfer`.
    """
    if isinstance(method, type):
        if issubclass(method, Transfer) and not getattr(method, "__abstractmethods__", None):
            return method
        raise LinearInputError(
            f"method {method.__name__}: a transfer class must be a concrete subclass of "
            "cablebody.linear.Transfer"
        )
    try:
        return TRANSFERS[method]
    except (KeyError, TypeError):
        raise LinearInputError(
            f"method {method!r}: expected one of {', '.join(map(repr, TRANSFERS))} "
            "or a cablebody.linear.Transfer subclass"
        ) from None
