"""DeLaurier's constant-coefficient segments (TN 68): an exact exponential per segment."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np

from ..coefficients import Stations
from .base import Transfer, TransferOptions
from .exponential import advance, expm_pieces

if TYPE_CHECKING:
    from ..model import LinearCable

__all__ = ["SegmentTransfer"]


@dataclass(frozen=True, kw_only=True)
class SegmentTransfer(Transfer):
    """Constant coefficients per segment, so the transfer over a segment is ``expm(A h)``.

    Evaluated for all growth rates at once, in closed form for the 2 x 2 lateral state and
    in the plane by a batched scaling-and-squaring Pade exponential of the balanced
    exponents (:func:`~cablebody.linear.transfer.exponential.expm_pieces_general`), exact
    at a defective matrix too (e.g. at ``lambda = 0``). The
    coefficients are the mean values over each segment, a midpoint rule: the end
    response converges to the exact ODE's as ``1/n^2``. The states are reported at the
    segments' edges.

    At a junction (a section joint or an attachment, always a segment edge) the state is
    carried across by the jump matrix of :mod:`cablebody.linear.junctions`.

    Attributes
    ----------
    stations : Stations
        Segments covering the cable from the bottom up, each with ``length > 0``, with
        an edge at every junction (:meth:`LinearCable.segments`).
    """

    name: ClassVar[str] = "segments"
    takes_drag_derivatives: ClassVar[bool] = True

    stations: Stations

    @classmethod
    def _options(cls, cable: LinearCable, options: TransferOptions) -> dict[str, Any]:
        stations = cable.segments(options.segments)
        if options.drag_derivatives is not None:
            stations = stations.with_drag(options.drag_derivatives)
        return {"stations": stations}

    def _tension_scale(self) -> float:
        return float(np.max(self.stations.tension))

    def _propagate(self, lam, plane, at, scale):
        stations = self.stations
        a0, a1, a2 = self._coefficients(stations, plane, scale)
        lam_ = lam[None, :, None, None]
        lengths = stations.length[:, None, None, None]
        sign = 1.0 if at == "top" else -1.0  # propagate away from the fixed end
        exponents = sign * lengths * (a0[:, None] + lam_ * a1[:, None] + lam_**2 * a2[:, None])
        transfers, pieces = expm_pieces(np.swapaxes(exponents, 0, 1))

        def across(segment, basis):
            return advance(transfers[:, segment], pieces[segment], basis)

        edges = np.append(stations.arc_length - 0.5 * stations.length, self.equilibrium.length)
        jumps = self._jumps(lam, plane, at, scale, edges)
        bases, triangles = self._carry(
            lam, plane, at, len(stations), across, jumps=jumps, scale=scale
        )
        return bases, triangles, edges
