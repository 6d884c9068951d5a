"""Dense equilibrium profiles, piece by piece: the planar ``(x, z, T, phi)`` of the result's
contract and the 3D ``shape`` ``(x, y, z, T, t_x, t_y, t_z)`` at any arc length."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["GroundedPiece", "PiecewiseProfile", "PlanePiece", "SpatialProfile", "unit_tangent"]

#: A piece ``(start, end, f)``: ``f(s)`` gives the rows of a profile at arc lengths ``s``.
Piece = tuple[float, float, Callable[[np.ndarray], np.ndarray]]


@dataclass(frozen=True)
class GroundedPiece:
    """A uniform stretch of line resting on a flat seabed, ``start <= s <= start + length``.

    Coulomb friction lowers the tension towards the anchor by ``mu w'`` per unit length
    (never below zero); the position along the seabed accumulates the elastic stretch.

    Parameters
    ----------
    grounded_length : m
        Length of the stretch (from the anchor to the touchdown for a uniform line).
    touchdown_tension : N
        Tension at its upper end (the horizontal tension of the suspended part at the
        touchdown, for the stretch that ends there).
    friction_per_length : N/m
        ``mu w'``.
    compliance : 1/N
    seabed_height : m
        ``z`` of the seabed.
    start : m
        Arc length of its lower end (0 at the anchor).
    x_start : m
        Position along the seabed of its lower end (from the anchor, stretched).
    """

    grounded_length: float
    touchdown_tension: float
    friction_per_length: float
    compliance: float
    seabed_height: float = 0.0
    start: float = 0.0
    x_start: float = 0.0

    def tension(self, s: np.ndarray) -> np.ndarray:
        """Tension at ``s`` measured from the stretch's lower end, N."""
        drop = self.friction_per_length * (self.grounded_length - s)
        return np.maximum(self.touchdown_tension - drop, 0.0)

    def stretched_position(self, s: np.ndarray) -> np.ndarray:
        """``x(s) = s + (1/EA) int_0^s T ds`` from the stretch's lower end, m."""
        if self.compliance == 0.0:
            return np.asarray(s, float)
        h, mu_w, lb = self.touchdown_tension, self.friction_per_length, self.grounded_length
        # T = max(h - mu_w (lb - s), 0): zero up to s0, then linear.
        s0 = max(lb - h / mu_w, 0.0) if mu_w > 0 else 0.0
        span = np.clip(s - s0, 0.0, None)
        tension_at_s0 = h - mu_w * (lb - s0)
        integral = tension_at_s0 * span + 0.5 * mu_w * span**2
        return s + self.compliance * integral

    @property
    def lower_tension(self) -> float:
        """Tension at its lower end, N."""
        return float(self.tension(np.array([0.0]))[0])

    @property
    def x_end(self) -> float:
        """Position along the seabed of its upper end, m."""
        return self.x_start + float(self.stretched_position(np.array([self.grounded_length]))[0])

    def __call__(self, s: np.ndarray) -> np.ndarray:
        """Rows ``(x, z, T, phi)`` in the vertical plane along the seabed (phi = 0)."""
        local = np.asarray(s, float) - self.start
        zeros = np.zeros_like(local)
        heights = zeros + self.seabed_height
        x = self.x_start + self.stretched_position(local)
        return np.vstack([x, heights, self.tension(local), zeros])


def unit_tangent(rows: np.ndarray) -> np.ndarray:
    """3D state rows ``(x, y, z, T, t_x, t_y, t_z)`` with the tangent made unit (the
    integrated tangent drifts from unit length by the integration's error)."""
    rows = np.array(rows, float)
    rows[4:7] /= np.sqrt(np.sum(rows[4:7] ** 2, axis=0))
    return rows


@dataclass(frozen=True)
class PlanePiece:
    """A planar piece (rows ``(xi, zeta, T, phi)`` in a vertical plane) in 3D: the plane
    through ``origin`` along the horizontal unit vector ``heading`` ``(c, s)``."""

    piece: Callable[[np.ndarray], np.ndarray]
    origin: tuple[float, float, float]
    heading: tuple[float, float]

    def __call__(self, s: np.ndarray) -> np.ndarray:
        return _into_space(self.piece(s), self.origin, self.heading)


def _into_space(rows: np.ndarray, origin, heading) -> np.ndarray:
    """``(x, y, z, T, t_x, t_y, t_z)`` of planar rows ``(xi, zeta, T, phi)`` (see
    :class:`PlanePiece`)."""
    xi, zeta, tension, phi = rows
    c, s = heading
    cos_phi = np.cos(phi)
    x = xi + origin[0] if c == 1.0 else c * xi + origin[0]
    return np.vstack(
        [x, s * xi + origin[1], zeta + origin[2], tension, c * cos_phi, s * cos_phi, np.sin(phi)]
    )


def _select(pieces: Sequence[Piece], s: np.ndarray, rows: int) -> np.ndarray:
    """Each piece evaluated where it holds ``s``: at a boundary the piece above it; before
    the first piece the first, beyond the last the last."""
    out = np.empty((rows, s.size))
    for index, (start, end, piece) in enumerate(pieces):
        last = index == len(pieces) - 1
        mask = (s >= start) & ((s <= end) if last else (s < end))
        if index == 0:
            mask |= s < start
        if last:
            mask |= s > end
        if np.any(mask):
            out[:, mask] = piece(s[mask])
    return out


@dataclass(frozen=True)
class PiecewiseProfile:
    """A line in one vertical plane: pieces ``(start, end, f)`` covering ``[0, L]`` in order,
    each ``f(s) -> (4, m)`` rows ``(xi, zeta, T, phi)`` in the plane's own frame, and the
    line's :class:`~.result.Joint` s between them (``joints``, bottom to top).

    The plane passes through ``origin`` ``(x, y, z)`` (added to ``(xi, zeta)``) along the
    horizontal unit vector ``heading`` ``(c, s)``: ``(1, 0)`` is +x, ``(-1, 0)`` a problem
    solved mirrored in x and reported in the case's frame. ``profile(s)`` gives the planar
    contract ``(x, z, T, phi)`` with ``phi = atan2(t_z, t_x)`` (the plane's own angle when
    the plane is along +x).
    """

    pieces: Sequence[Piece]
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0)
    heading: tuple[float, float] = (1.0, 0.0)
    joints: tuple = ()

    def __call__(self, s) -> np.ndarray:
        s = np.atleast_1d(np.asarray(s, float))
        out = _select(self.pieces, s, 4)
        c = self.heading[0]
        if c != 1.0:
            out[0] = c * out[0]
            out[3] = np.arctan2(np.sin(out[3]), c * np.cos(out[3]))
        out[0] += self.origin[0]
        out[1] += self.origin[2]
        return out

    def shape(self, s) -> np.ndarray:
        """``(x, y, z, T, t_x, t_y, t_z)`` at arc lengths ``s``, shape (7, m)."""
        s = np.atleast_1d(np.asarray(s, float))
        return _into_space(_select(self.pieces, s, 4), self.origin, self.heading)


@dataclass(frozen=True)
class SpatialProfile:
    """A line in 3D: pieces ``(start, end, f)`` covering ``[0, L]`` in order, each
    ``f(s) -> (7, m)`` rows ``(x, y, z, T, t_x, t_y, t_z)`` (unit tangent), translated by
    ``offset`` ``(x, y, z)``, and the line's :class:`~.result.Joint` s (``joints``)."""

    pieces: Sequence[Piece]
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    joints: tuple = ()

    def shape(self, s) -> np.ndarray:
        """``(x, y, z, T, t_x, t_y, t_z)`` at arc lengths ``s``, shape (7, m)."""
        s = np.atleast_1d(np.asarray(s, float))
        out = _select(self.pieces, s, 7)
        out[:3] += np.asarray(self.offset, float)[:, None]
        return out

    def __call__(self, s) -> np.ndarray:
        """The planar contract ``(x, z, T, phi)``, ``phi = atan2(t_z, t_x)``, shape (4, m)."""
        x, _, z, tension, t_x, _, t_z = self.shape(s)
        return np.vstack([x, z, tension, np.arctan2(t_z, t_x)])


def plane_angle(phi: float, c: float) -> float:
    """``atan2(t_z, t_x)`` of the tangent at angle ``phi`` in a vertical plane along
    ``(c, s)`` (``phi`` itself in a plane along +x)."""
    return phi if c == 1.0 else math.atan2(math.sin(phi), c * math.cos(phi))
