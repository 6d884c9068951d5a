r"""The variable-coefficient ODE to a tolerance by a sixth-order Magnus integrator.

Over a step ``[s, s + h]`` the exact coefficients are taken at the three Gauss points
``s + h (1/2 - sqrt(15)/10, 1/2, 1/2 + sqrt(15)/10)`` and the transfer over the step is
``expm(Omega)``, with ``Omega`` the sixth-order Magnus exponent built from them and their
commutators (:func:`magnus6`), accurate to ``O(h^7)`` per step. The steps are halved, for
each growth rate separately, until the end response of two successive grids agrees to
``rtol`` (the subspace of the carried solutions at the moving end, measured by its
orthogonal projector). Step edges are placed where the coefficients have a kink
(:func:`coefficient_kinks`: a level of a tabulated current, a sign change of a component
of the relative stream), which would otherwise cut the order down.

This is the fast way to the exact ODE for many frequencies;
:class:`~cablebody.linear.transfer.ode.SolveIvpTransfer` is the independent check.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
from scipy.optimize import brentq

from ...errors import NumericalError
from ..coefficients import Equilibrium, stations_at
from .base import STATE_SIZE, Transfer, TransferOptions
from .exponential import advance, expm_pieces

if TYPE_CHECKING:
    from ..model import LinearCable

__all__ = ["MagnusTransfer", "coefficient_kinks", "magnus6"]

_GAUSS = np.array([0.5 - np.sqrt(15) / 10, 0.5, 0.5 + np.sqrt(15) / 10])

#: Samples along the cable that bracket the sign changes behind the kinks (each then
#: solved by Brent's method): a kink is found when it is alone in one of these 400
#: intervals; two closer than 1/400 of the length can hide each other, which only slows
#: the Magnus grid's convergence there (the grid is still halved to ``rtol``).
_KINK_SAMPLES = 401

#: Steps shorter than this (relative to the line's length) next to a kink or a junction
#: are slivers, and their inner edge is dropped.
SLIVER = 1e-9


def _commutator(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a @ b - b @ a


def magnus6(h, a1, a2, a3):
    """Sixth-order Magnus exponent from the three Gauss points of a step.

    Blanes, Casas, Oteo & Ros, Phys. Rep. 470 (2009) eq. (253):
    ``alpha_1 = h A_2``, ``alpha_2 = sqrt(15) h / 3 (A_3 - A_1)``,
    ``alpha_3 = 10 h / 3 (A_3 - 2 A_2 + A_1)``, ``C_1 = [alpha_1, alpha_2]``,
    ``C_2 = -1/60 [alpha_1, 2 alpha_3 + C_1]``,
    ``Omega = alpha_1 + alpha_3 / 12 + 1/240 [-20 alpha_1 - alpha_3 + C_1, alpha_2 + C_2]``.
    """
    alpha1 = h * a2
    alpha2 = (np.sqrt(15) / 3) * h * (a3 - a1)
    alpha3 = (10 / 3) * h * (a3 - 2 * a2 + a1)
    c1 = _commutator(alpha1, alpha2)
    c2 = -_commutator(alpha1, 2 * alpha3 + c1) / 60
    return alpha1 + alpha3 / 12 + _commutator(-20 * alpha1 - alpha3 + c1, alpha2 + c2) / 240


def _crossings(values: np.ndarray, s: np.ndarray, function) -> list[float]:
    """Roots of ``function(s)`` bracketed by the sign changes of ``values`` on ``s``."""
    roots = []
    for i in np.nonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0)[0]:
        roots.append(brentq(function, s[i], s[i + 1], xtol=1e-12 * s[-1], rtol=1e-14))
    return roots


def coefficient_kinks(equilibrium: Equilibrium) -> np.ndarray:
    """Arc lengths (m) where the coefficients have a kink.

    Where the cable crosses a level of a tabulated current (its shear jumps), and where
    a component of the relative stream on the cable changes sign (``v_t = W cos phi`` or
    ``v_n = -W sin phi``: quadratic drag derivatives such as ``2 k |v_n|`` have a kink).
    The junctions (section joints, attachments) are not kinks but jumps: the transfer
    places them itself.
    """
    result, line = equilibrium.result, equilibrium.line
    s = np.linspace(0.0, line.length, _KINK_SAMPLES)
    z = result.at(s)[1]
    kinks: list[float] = []
    for level in line.stream.levels:
        kinks += _crossings(z - level, s, lambda x, h=level: result.at(x)[1, 0] - h)
    if any(section.drag is not None for section in line.sections):

        def components(x):
            _, z_x, _, phi_x = result.at(x)
            w = equilibrium.stream(z_x)[0]
            return w * np.cos(phi_x), w * np.sin(phi_x)

        v_t, v_n = components(s)
        kinks += _crossings(v_t, s, lambda x: components(x)[0][0])
        kinks += _crossings(v_n, s, lambda x: components(x)[1][0])
    return np.unique(np.asarray(kinks, float))


def _refine(edges: np.ndarray, level: int) -> np.ndarray:
    parts = 2**level
    fractions = np.arange(parts) / parts
    inner = edges[:-1, None] + np.diff(edges)[:, None] * fractions[None, :]
    return np.append(inner.ravel(), edges[-1])


def _projector(basis: np.ndarray) -> np.ndarray:
    return basis @ np.conj(np.swapaxes(basis, -1, -2))


@dataclass(frozen=True, kw_only=True)
class MagnusTransfer(Transfer):
    """The exact-coefficient ODE to ``rtol`` by a sixth-order Magnus integrator.

    Attributes
    ----------
    drag : {"jacobian", "breslin"}
        Linearisation of the drag (:mod:`cablebody.linear.drag`).
    rtol : float
        Target accuracy of the end response (agreement of successive grids).
    points : int
        Steps of the coarsest grid; their ``points + 1`` edges, with the kinks of the
        coefficients and the junctions (crossed by their jump matrices,
        :mod:`cablebody.linear.junctions`), are the stations at which ``states`` are
        reported.
    max_level : int
        The grid is halved at most this many times (``points * 2**max_level`` steps).
    """

    name: ClassVar[str] = "magnus"

    drag: str = "jacobian"
    rtol: float = 1e-8
    points: int = 33
    max_level: int = 9

    @classmethod
    def _options(cls, cable: LinearCable, options: TransferOptions) -> dict[str, Any]:
        return {"drag": cable.drag, "rtol": options.rtol, "points": options.points}

    def _propagate(self, lam, plane, at, scale):
        """Halve the grid for the growth rates whose end subspace has not settled.

        Raises
        ------
        NumericalError
            If some growth rate has not converged on the finest grid.
        """
        coarse = self._coarse_edges()
        k_state = STATE_SIZE[plane]
        k = k_state // 2
        p = len(coarse)
        bases = np.empty((p, lam.size, k_state, k), complex)
        triangles = np.empty((p, lam.size, k, k), complex)
        todo = np.arange(lam.size)
        previous = None
        for level in range(self.max_level + 1):
            b, t = self._on_grid(lam[todo], plane, at, scale, _refine(coarse, level), 2**level)
            end = b[-1] if at == "top" else b[0]
            if previous is not None:
                change = np.max(np.abs(_projector(end) - _projector(previous)), axis=(-2, -1))
                # sixth order: the finer grid is ~64 times closer than the change suggests
                # (and the projector carries round-off of ~1e-13: no finer target is met)
                done = change <= max(10.0 * self.rtol, 1e-12)
                bases[:, todo[done]], triangles[:, todo[done]] = b[:, done], t[:, done]
                todo, end = todo[~done], end[~done]
                if todo.size == 0:
                    break
            previous = end
        else:
            raise NumericalError(
                f"the linearised cable did not converge to rtol = {self.rtol:g} at lambda = "
                f"{lam[todo[0]]:.6g} 1/s with {(p - 1) * 2**self.max_level} steps"
            )
        return bases, triangles, coarse

    def _coarse_edges(self) -> np.ndarray:
        """The coarsest grid: equal steps, the kinks and the junctions (which are kept;
        other edges within a sliver of them are dropped)."""
        length, start = self.equilibrium.length, self.equilibrium.start
        kinks = coefficient_kinks(self.equilibrium)
        edges = np.union1d(np.linspace(start, length, self.points + 1), kinks[kinks > start])
        breaks = np.array([junction.at for junction in self.equilibrium.junctions])
        if breaks.size:
            near = np.min(np.abs(edges[:, None] - breaks[None, :]), axis=1) <= SLIVER * length
            edges = np.union1d(edges[~near], breaks)
        # drop slivers next to a kink
        keep = np.append(np.diff(edges) > SLIVER * length, True)
        keep[-1] = True
        return edges[keep | np.isin(edges, breaks)]

    def _on_grid(self, lam, plane, at, scale, edges, coarse_every):
        """Bases at every ``coarse_every``-th edge and the R products between them."""
        h = np.diff(edges)
        nodes = edges[:-1, None] + h[:, None] * _GAUSS[None, :]
        stations = stations_at(self.equilibrium, nodes.ravel(), self.drag)
        a0, a1, a2 = self._coefficients(stations, plane, scale)
        lam_ = lam[:, None, None, None]
        a = (a0[None] + lam_ * a1[None] + lam_**2 * a2[None]).reshape(
            lam.size, len(h), len(_GAUSS), *a0.shape[1:]
        )
        omega = magnus6(h[None, :, None, None], a[:, :, 0], a[:, :, 1], a[:, :, 2])
        if at == "bottom":
            omega = -omega  # the inverse transfer of each step
        transfers, pieces = expm_pieces(omega)  # (m, steps, k, k)

        def across(step, basis):
            return advance(transfers[:, step], pieces[step], basis)

        jumps = self._jumps(lam, plane, at, scale, edges)
        return self._carry(lam, plane, at, len(h), across, coarse_every, jumps, scale)
