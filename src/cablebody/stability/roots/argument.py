r"""All roots in a rectangle by the argument principle, with subdivision (the default finder).

1. **Count.** The number of roots inside a rectangle (with multiplicity) is the winding
   number of ``F`` around its boundary, ``(1/2 pi) Delta arg F``. The boundary is sampled
   adaptively: an interval is halved until the argument changes by less than ``max_step``
   and ``log |F|`` by less than ``max_log_step`` across it, so that no winding is hidden
   between two samples. A root so close to an edge that the refinement cannot resolve it
   makes the edge *unresolved*: the cut is moved (sub-rectangles) or the margin grown
   (the outer contour) and the count made again, so a root at the edge is not lost.
2. **Separate.** A rectangle with more than ``max_cluster`` roots is cut in two across its
   longer side and each half counted.
3. **Locate.** In a rectangle with ``n <= max_cluster`` roots, the contour moments
   ``s_p = (1/2 pi i) oint z^p F'/F dz = sum of the roots' p-th powers`` (Delves & Lyness
   1967) give the roots as those of a degree-``n`` polynomial; Newton's method on ``F``
   polishes them. The rectangle is accepted when the polished roots are inside it and
   their number, with multiplicity, is ``n``; otherwise it is cut again.
4. **Near-coincident roots.** Two seeds that polish to the same point are checked by
   counting on a small square around it: ``m`` roots there are reported as one root of
   multiplicity ``m`` with its ``cluster_radius``. A rectangle that is still unresolved at
   ``min_box`` of the region's size is reported the same way (never silently dropped).
"""

from __future__ import annotations

import numpy as np

from .base import LogFunction, Region, Root, RootFinder, _wrap, newton, residual

__all__ = ["ArgumentPrinciple"]


class _Unresolved(Exception):
    """An edge passes (numerically) through a root."""


class ArgumentPrinciple(RootFinder):
    """Argument principle with adaptive boundary sampling, subdivision and Newton polishing.

    Parameters
    ----------
    tolerance, margin
        See :class:`RootFinder`.
    max_step : float
        Largest change of ``arg F`` between neighbouring boundary samples, rad.
    max_log_step : float
        Largest change of ``log |F|`` between neighbouring samples.
    max_cluster : int
        Largest number of roots located together from the contour moments.
    points : int
        Initial samples on the boundary of each rectangle.
    min_box : float
        Smallest rectangle, as a fraction of the region's size.
    """

    name = "argument"

    def __init__(
        self,
        tolerance: float = 1e-12,
        margin: float = 0.0173,
        max_step: float = np.pi / 5,
        max_log_step: float = 1.5,
        max_cluster: int = 3,
        points: int = 64,
        min_box: float = 1e-9,
    ):
        super().__init__(tolerance, margin)
        self.max_step = float(max_step)
        self.max_log_step = float(max_log_step)
        self.max_cluster = int(max_cluster)
        self.points = int(points)
        self.min_box = float(min_box)

    # ------------------------------------------------------------------ the search
    def _search(self, function: LogFunction, region: Region, seeds):
        messages: list[str] = []
        outer = None
        scale = region.size
        for attempt, grow in enumerate((0.0, 0.011, 0.029, 0.061)):
            box = region.expanded(grow) if grow else region
            try:
                outer = (box, self._sides(function, box, scale))
                break
            except _Unresolved:
                if attempt == 3:
                    raise RuntimeError(
                        "a root lies on the boundary of the search region and moving the "
                        "boundary did not help; choose another region"
                    ) from None
        box, sides = outer
        total = self._winding(_closed(sides)[1])
        roots: list[Root] = []
        pending = [(box, sides, total)]
        while pending:
            box, sides, count = pending.pop()
            if count == 0:
                continue
            points, values = _closed(sides)
            if count <= self.max_cluster:
                located = self._locate(function, box, points, values, count, scale)
                if located is not None:
                    roots.extend(located)
                    continue
            if box.size < self.min_box * scale:
                roots.append(self._cluster(function, box, points, values, count))
                messages.append(
                    f"{count} roots within {box.size:.3g} of {box.centre:.6g} could not be "
                    "separated (reported as one root of that multiplicity)"
                )
                continue
            pending.extend(self._split(function, box, sides, count, scale))
        found = sum(r.multiplicity for r in roots)
        complete = found == total
        if not complete:
            messages.append(f"found {found} of the {total} roots counted in the region")
        return roots, total, complete, messages

    # ------------------------------------------------------------------ the contour
    def _side(self, function, a: complex, b: complex, n: int, scale: float):
        """Samples from ``a`` to ``b`` (ends included), refined and checked."""
        points = np.linspace(a, b, max(int(n), 4) + 1)
        return self._refine(function, points, function(points), scale, check=True)

    def _sides(self, function, box: Region, scale: float):
        """The four sides of ``box``, counter-clockwise from the lower left corner."""
        corners = box.corners()
        n = max(4, self.points // 4)
        return [self._side(function, corners[i], corners[(i + 1) % 4], n, scale) for i in range(4)]

    def _contour(self, function, box: Region, scale: float):
        """Samples around ``box`` (closed, counter-clockwise) and ``log F`` there."""
        return _closed(self._sides(function, box, scale))

    def _refine(self, function, points, values, scale, check: bool = True):
        """Halve the intervals across which ``log F`` changes too much; with ``check``,
        then halve every interval once more to make sure that no winding hid between two
        samples (a change of ``2 pi k + small`` looks small), and go on until that holds."""
        floor = 1e-13 * scale
        verified = not check
        for _ in range(80):
            d = np.diff(values)
            jump = (np.abs(_wrap(d.imag)) > self.max_step) | (np.abs(d.real) > self.max_log_step)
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
                raise _Unresolved
            middle = 0.5 * (points[idx] + points[idx + 1])
            new = function(middle)
            points = np.insert(points, idx + 1, middle)
            values = np.insert(values, idx + 1, new)
        raise _Unresolved

    @staticmethod
    def _winding(values) -> int:
        total = np.sum(_wrap(np.diff(values.imag))) / (2 * np.pi)
        count = round(total)
        if abs(total - count) > 0.05:  # the sampling rule makes this impossible; a guard
            raise RuntimeError(f"the winding number {total:.3f} is not an integer")
        return count

    def _split(self, function, box: Region, sides, count: int, scale: float):
        """Cut ``box`` across its longer side, reusing the samples of its sides."""
        bottom, right, top, left = sides
        (x0, x1), (y0, y1) = box.real, box.imag
        perimeter = 2 * (box.width + box.height)
        for fraction in (0.5, 0.4617, 0.5383, 0.4231, 0.5769, 0.3846):
            halves = box.split(fraction)
            try:
                if box.width >= box.height:
                    c = x0 + fraction * box.width
                    n = self.points * box.height / perimeter
                    cut = self._side(function, complex(c, y0), complex(c, y1), n, scale)
                    lower, upper = cut[0][0], cut[0][-1]
                    first = [
                        _piece(function, bottom, box.corners()[0], lower, self, scale),
                        cut,
                        _piece(function, top, upper, box.corners()[3], self, scale),
                        left,
                    ]
                    second = [
                        _piece(function, bottom, lower, box.corners()[1], self, scale),
                        right,
                        _piece(function, top, box.corners()[2], upper, self, scale),
                        _reverse(cut),
                    ]
                else:
                    d = y0 + fraction * box.height
                    n = self.points * box.width / perimeter
                    cut = self._side(function, complex(x0, d), complex(x1, d), n, scale)
                    west, east = cut[0][0], cut[0][-1]
                    first = [
                        bottom,
                        _piece(function, right, box.corners()[1], east, self, scale),
                        _reverse(cut),
                        _piece(function, left, west, box.corners()[0], self, scale),
                    ]
                    second = [
                        cut,
                        _piece(function, right, east, box.corners()[2], self, scale),
                        top,
                        _piece(function, left, box.corners()[3], west, self, scale),
                    ]
            except _Unresolved:
                continue
            children = (first, second)
            counts = [self._winding(_closed(child)[1]) for child in children]
            if sum(counts) != count:  # a root on the cut was counted twice or not at all
                continue
            return [(h, c, n) for h, c, n in zip(halves, children, counts, strict=True)]
        raise RuntimeError(f"could not cut the rectangle around {box.centre:.6g} cleanly")

    # ------------------------------------------------------------------ locating
    def _moments(self, points, values, count):
        d = np.diff(values)
        d = d.real + 1j * _wrap(d.imag)
        z0 = points.mean()
        z = points - z0  # moments about the centre, for accuracy
        sums = []
        for p in range(1, count + 1):
            zp = z**p
            sums.append(np.sum(0.5 * (zp[:-1] + zp[1:]) * d) / (2j * np.pi))
        # Newton's identities: power sums -> monic polynomial coefficients.
        e = [1.0 + 0j]
        for k in range(1, count + 1):
            e.append(sum((-1) ** (i - 1) * e[k - i] * sums[i - 1] for i in range(1, k + 1)) / k)
        coefficients = [(-1) ** k * e[k] for k in range(count + 1)]
        return np.roots(coefficients) + z0

    def _locate(self, function, box: Region, points, values, count, scale):
        seeds = self._moments(points, values, count)
        if not np.all(np.isfinite(seeds)):
            return None
        roots, converged = newton(
            function,
            seeds,
            np.ones(len(seeds)),
            box.size,
            tolerance=self.tolerance * scale / box.size,
        )
        if not np.all(converged) or not np.all(box.contains(roots, 1e-9 * box.size)):
            return None
        groups = _group(roots, 1e-7 * box.size)
        out = []
        for members in groups:
            centre = roots[members].mean()
            m = len(members)
            if m > 1:
                # Polish as an m-fold root, then confirm the count on a small square.
                polished, _ok = newton(function, [centre], [m], box.size, self.tolerance)
                centre = polished[0]
                radius = 1e-5 * box.size
                small = Region(
                    (centre.real - radius, centre.real + radius),
                    (centre.imag - radius, centre.imag + radius),
                )
                try:
                    _, vals = self._contour(function, small, scale)
                except _Unresolved:
                    return None
                if self._winding(vals) != m:
                    return None
                out.extend(self._separate(function, small, centre, m, scale))
            else:
                out.append(Root(complex(centre), 1))
        if sum(r.multiplicity for r in out) != count:
            return None
        values_at = np.array([r.value for r in out])
        res = residual(function, values_at, 1e-4 * box.size)
        return [
            Root(r.value, r.multiplicity, float(q), r.cluster_radius)
            for r, q in zip(out, res, strict=True)
        ]

    def _separate(self, function, small: Region, centre, m: int, scale: float) -> list[Root]:
        """``m`` roots counted in the small square ``small``: distinct if Newton can tell
        them apart from the square's own (accurate) moments, else one ``m``-fold root."""
        try:
            points, values = self._contour(function, small, scale)
        except _Unresolved:
            points = None
        if points is not None:
            seeds = self._moments(points, values, m)
            roots, converged = newton(function, seeds, np.ones(m), small.size, self.tolerance)
            groups = _group(roots, 1e-6 * small.size)
            if (
                np.all(converged)
                and np.all(small.contains(roots, 1e-9 * small.size))
                and len(groups) == m
            ):
                return [Root(complex(z), 1) for z in roots]
        return [Root(complex(centre), m, 0.0, 0.5 * small.size)]

    def _cluster(self, function, box, points, values, count) -> Root:
        centre = np.mean(self._moments(points, values, count))
        if not box.contains(centre):
            centre = box.centre
        return Root(
            complex(centre), count, float(residual(function, [centre], box.size)[0]), box.size
        )


def _closed(sides) -> tuple[np.ndarray, np.ndarray]:
    """The closed contour of four sides (each from its start corner to its end)."""
    points = np.concatenate([side[0][:-1] for side in sides] + [sides[0][0][:1]])
    values = np.concatenate([side[1][:-1] for side in sides] + [sides[0][1][:1]])
    return points, values


def _reverse(side):
    return side[0][::-1].copy(), side[1][::-1].copy()


def _piece(function, side, start: complex, end: complex, finder, scale):
    """The part of a sampled side between two of its points (in the side's direction or
    against it), with the samples it already has; the ends must be sampled points of the
    side or of a cut through it (their values are looked up)."""
    points, values = side
    a, b = points[0], points[-1]
    t = ((points - a) / (b - a)).real
    ts, te = ((start - a) / (b - a)).real, ((end - a) / (b - a)).real
    low, high = min(ts, te), max(ts, te)
    inside = (t > low + 1e-12) & (t < high - 1e-12)
    ends = function(np.array([start, end]))
    pts = np.concatenate([[start], points[inside][:: 1 if te > ts else -1], [end]])
    vals = np.concatenate([[ends[0]], values[inside][:: 1 if te > ts else -1], [ends[1]]])
    return finder._refine(function, pts, vals, scale, check=False)


def _group(values: np.ndarray, distance: float) -> list[list[int]]:
    """Indices of values within ``distance`` of each other (single linkage)."""
    groups: list[list[int]] = []
    for i, v in enumerate(values):
        for group in groups:
            if np.min(np.abs(values[group] - v)) <= distance:
                group.append(i)
                break
        else:
            groups.append([i])
    return groups
