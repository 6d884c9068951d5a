"""Dense equilibrium profiles: ``(x, z, T, phi)`` at any arc length, piece by piece."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

__all__ = ["GroundedPiece", "PiecewiseProfile"]


@dataclass(frozen=True)
class GroundedPiece:
    """Line resting on a flat seabed from the anchor (s = 0) to the touchdown (s = L_b).

    Coulomb friction lowers the tension towards the anchor by ``mu w'`` per unit length
    (never below zero); the horizontal position accumulates the elastic stretch.

    Parameters
    ----------
    grounded_length : m
    touchdown_tension : N
        Tension at the touchdown point (the horizontal tension of the suspended part).
    friction_per_length : N/m
        ``mu w'``.
    compliance : 1/N
    seabed_height : m
        ``z`` of the seabed.
    """

    grounded_length: float
    touchdown_tension: float
    friction_per_length: float
    compliance: float
    seabed_height: float = 0.0

    def tension(self, s: np.ndarray) -> np.ndarray:
        drop = self.friction_per_length * (self.grounded_length - s)
        return np.maximum(self.touchdown_tension - drop, 0.0)

    def stretched_position(self, s: np.ndarray) -> np.ndarray:
        """``x(s) = s + (1/EA) int_0^s T ds`` along the seabed, m."""
        if self.compliance == 0.0:
            return np.asarray(s, float)
        h, mu_w, lb = self.touchdown_tension, self.friction_per_length, self.grounded_length
        # T = max(h - mu_w (lb - s), 0): zero up to s0, then linear.
        s0 = max(lb - h / mu_w, 0.0) if mu_w > 0 else 0.0
        span = np.clip(s - s0, 0.0, None)
        tension_at_s0 = h - mu_w * (lb - s0)
        integral = tension_at_s0 * span + 0.5 * mu_w * span**2
        return s + self.compliance * integral

    def __call__(self, s: np.ndarray) -> np.ndarray:
        s = np.asarray(s, float)
        zeros = np.zeros_like(s)
        heights = zeros + self.seabed_height
        return np.vstack([self.stretched_position(s), heights, self.tension(s), zeros])


@dataclass(frozen=True)
class PiecewiseProfile:
    """Pieces ``(start, end, f)`` covering ``[0, L]`` in order, each ``f(s) -> (4, m)``.

    ``offset`` translates ``(x, z)``; ``mirror`` reflects ``x -> -x`` (and ``phi -> pi - phi``),
    so that a problem solved in a convenient frame is reported in the case's frame.
    """

    pieces: Sequence[tuple[float, float, Callable[[np.ndarray], np.ndarray]]]
    offset: tuple[float, float] = (0.0, 0.0)
    mirror: bool = False

    def __call__(self, s) -> np.ndarray:
        s = np.atleast_1d(np.asarray(s, float))
        out = np.empty((4, s.size))
        for index, (start, end, piece) in enumerate(self.pieces):
            last = index == len(self.pieces) - 1
            mask = (s >= start) & ((s <= end) if last else (s < end))
            if index == 0:
                mask |= s < start
            if last:
                mask |= s > end
            if np.any(mask):
                out[:, mask] = piece(s[mask])
        if self.mirror:
            out[0] = -out[0]
            out[3] = np.arctan2(np.sin(out[3]), -np.cos(out[3]))
        out[0] += self.offset[0]
        out[1] += self.offset[1]
        return out
