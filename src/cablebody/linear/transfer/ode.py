"""The variable-coefficient ODE by :func:`scipy.integrate.solve_ivp`: the independent check."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
from scipy.integrate import solve_ivp

from ...errors import NumericalError
from ..coefficients import stations_at
from .base import STATE_SIZE, Transfer, TransferOptions

if TYPE_CHECKING:
    from ..model import LinearCable

__all__ = ["SolveIvpTransfer"]


@dataclass(frozen=True, kw_only=True)
class SolveIvpTransfer(Transfer):
    """``y' = A(s, lambda) y`` with the exact coefficients, integrated by DOP853.

    Complex states, all growth rates in one system, from station to station along the
    dense equilibrium; the basis is re-orthonormalised (Householder QR) at each station.
    The junctions (section joints, attachments) are stations too, crossed by their jump
    matrices (:mod:`cablebody.linear.junctions`).
    Slower than :class:`~cablebody.linear.transfer.magnus.MagnusTransfer` and independent
    of it.

    Attributes
    ----------
    drag : {"jacobian", "breslin"}
        Linearisation of the drag (:mod:`cablebody.linear.drag`).
    rtol : float
        Relative tolerance of the integration (of the orthonormalised states); the
        absolute one is ``rtol / 1000``.
    points : int
        Stations (equally spaced, ends included; with the junctions) at which the states
        are re-orthonormalised and reported.
    """

    name: ClassVar[str] = "ode"

    drag: str = "jacobian"
    rtol: float = 1e-8
    points: int = 33

    @classmethod
    def _options(cls, cable: LinearCable, options: TransferOptions) -> dict[str, Any]:
        return {"drag": cable.drag, "rtol": options.rtol, "points": options.points}

    def _propagate(self, lam, plane, at, scale):
        equilibrium = self.equilibrium
        m, k_state = lam.size, STATE_SIZE[plane]
        k = k_state // 2
        lam_ = lam[:, None, None]

        def rhs(s, y, top):
            # the interval's top edge takes the values just below a junction there
            st = stations_at(equilibrium, s, self.drag, below=s >= top)
            a0, a1, a2 = self._coefficients(st, plane, scale)
            a = a0[0] + lam_ * a1[0] + lam_**2 * a2[0]
            return (a @ y.reshape(m, k_state, k)).ravel()

        edges = np.linspace(equilibrium.start, equilibrium.length, max(int(self.points), 2))
        if equilibrium.junctions:
            edges = np.union1d(edges, [junction.at for junction in equilibrium.junctions])

        def across(i, basis):
            span = (edges[i], edges[i + 1]) if at == "top" else (edges[i + 1], edges[i])
            solution = solve_ivp(
                rhs,
                span,
                basis.ravel(),
                method="DOP853",
                rtol=self.rtol,
                atol=self.rtol * 1e-3,
                args=(edges[i + 1],),
            )
            if solution.status != 0:
                raise NumericalError(
                    f"the integration of the linearised cable failed: {solution.message}"
                )
            return np.linalg.qr(solution.y[:, -1].reshape(m, k_state, k))

        jumps = self._jumps(lam, plane, at, scale, edges)
        bases, triangles = self._carry(
            lam, plane, at, len(edges) - 1, across, jumps=jumps, scale=scale
        )
        return bases, triangles, edges
