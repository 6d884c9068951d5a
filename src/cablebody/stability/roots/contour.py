"""``log F`` sampled around rectangles: the boundary the argument principle counts on.

Shared by :class:`~cablebody.stability.roots.argument.ArgumentPrinciple` (which also cuts
rectangles and reuses the samples of their sides) and
:class:`~cablebody.stability.roots.eigen.EigenSeeded` (which only counts). A *side* is a
pair ``(points, values)``: the sample points from its start corner to its end, and
``log F`` there. The names are public to the package, not to the user.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import NumericalError
from .base import LogFunction, Region, wrap_phase

__all__ = ["ContourSampler", "Side", "Unresolved", "closed", "group", "reversed_side", "winding"]

#: ``(points, values)``: sample points along a side, in its direction, and ``log F`` there.
Side = tuple[np.ndarray, np.ndarray]


class Unresolved(NumericalError):
    """An edge passes (numerically) through a root: the caller moves the edge.

    Caught inside the root finders; a ``NumericalError`` should one ever escape."""


@dataclass(frozen=True)
class ContourSampler:
    """Adaptive sampling of ``log F`` along the sides of rectangles.

    An interval is halved until the argument changes by less than ``max_step`` and
    ``log |F|`` by less than ``max_log_step`` across it, so that no winding is hidden
    between two samples.

    Attributes
    ----------
    max_step : float
        Largest change of ``arg F`` between neighbouring samples, rad.
    max_log_step : float
        Largest change of ``log |F|`` between neighbouring samples.
    points : int
        Initial samples on the boundary of a rectangle.
    """

    max_step: float = np.pi / 5
    max_log_step: float = 1.5
    points: int = 64

    def side(self, function: LogFunction, a: complex, b: complex, n: float, scale: float) -> Side:
        """Samples from ``a`` to ``b`` (ends included), refined and checked."""
        points = np.linspace(a, b, max(int(n), 4) + 1)
        return self.refine(function, points, function(points), scale, check=True)

    def sides(self, function: LogFunction, box: Region, scale: float) -> list[Side]:
        """The four sides of ``box``, counter-clockwise from the lower left corner."""
        corners = box.corners()
        n = max(4, self.points // 4)
        return [self.side(function, corners[i], corners[(i + 1) % 4], n, scale) for i in range(4)]

    def contour(self, function: LogFunction, box: Region, scale: float) -> Side:
        """Samples around ``box`` (closed, counter-clockwise) and ``log F`` there."""
        return closed(self.sides(function, box, scale))

    def refine(self, function: LogFunction, points, values, scale: float, check: bool = True):
        """Halve the intervals across which ``log F`` changes too much; with ``check``,
        then halve every interval once more to make sure that no winding hid between two
        samples (a change of ``2 pi k + small`` looks small), and go on until that holds.

        Raises
        ------
        Unresolved
            When an interval shorter than ``1e-13 * scale`` still changes too much (a root
            on the edge), or after 80 rounds of halving.
        """
        floor = 1e-13 * scale
        verified = not check
        for _ in range(80):
            d = np.diff(values)
            jump = (np.abs(wrap_phase(d.imag)) > self.max_step) | (
                np.abs(d.real) > self.max_log_step
            )
            jump |= ~np.isfinite(d)
            if not np.any(jump):
                if verified:
                    return points, values
                jump[:] = True  # the a-posteriori check: every interval halved once
                verified = True
            else:
                verified = not check
            idx = np.flatnonzero(jump)
            if np.min(np.abs(points[idx + 1] - points[idx])) < floor:
                raise Unresolved
            middle = 0.5 * (points[idx] + points[idx + 1])
            new = function(middle)
            points = np.insert(points, idx + 1, middle)
            values = np.insert(values, idx + 1, new)
        raise Unresolved

    def piece(
        self, function: LogFunction, side: Side, start: complex, end: complex, scale: float
    ) -> Side:
        """The part of a sampled side between two of its points (in the side's direction
        or against it), with the samples it already has; the ends must be sampled points
        of the side or of a cut through it (their values are looked up)."""
        points, values = side
        a, b = points[0], points[-1]
        t = ((points - a) / (b - a)).real
        ts, te = ((start - a) / (b - a)).real, ((end - a) / (b - a)).real
        low, high = min(ts, te), max(ts, te)
        inside = (t > low + 1e-12) & (t < high - 1e-12)
        ends = function(np.array([start, end]))
        pts = np.concatenate([[start], points[inside][:: 1 if te > ts else -1], [end]])
        vals = np.concatenate([[ends[0]], values[inside][:: 1 if te > ts else -1], [ends[1]]])
        return self.refine(function, pts, vals, scale, check=False)


def winding(values) -> int:
    """The winding number of ``F`` around a closed contour, from ``log F`` along it.

    Raises
    ------
    NumericalError
        If the change of argument is not a whole number of turns (the sampling rule makes
        this impossible; a guard).
    """
    total = np.sum(wrap_phase(np.diff(values.imag))) / (2 * np.pi)
    count = round(total)
    if abs(total - count) > 0.05:
        raise NumericalError(f"the winding number {total:.3f} is not an integer")
    return count


def closed(sides: list[Side]) -> Side:
    """The closed contour of four sides (each from its start corner to its end)."""
    points = np.concatenate([side[0][:-1] for side in sides] + [sides[0][0][:1]])
    values = np.concatenate([side[1][:-1] for side in sides] + [sides[0][1][:1]])
    return points, values


def reversed_side(side: Side) -> Side:
    """The same side walked the other way."""
    return side[0][::-1].copy(), side[1][::-1].copy()


def group(values: np.ndarray, distance: float) -> list[list[int]]:
    """Indices of values within ``distance`` of each other (single linkage)."""
    groups: list[list[int]] = []
    for i, v in enumerate(values):
        for members in groups:
            if np.min(np.abs(values[members] - v)) <= distance:
                members.append(i)
                break
        else:
            groups.append([i])
    return groups
