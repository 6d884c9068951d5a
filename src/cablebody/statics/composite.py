r"""The piecewise catenary of a composite two-point line in still water: the first guess
of its shooting.

Without a stream the loads on a line are its weights, all vertical: the line lies in the
vertical plane of its ends, the horizontal force ``H`` is the same everywhere, and the
vertical force ``V`` grows by ``w'`` per metre along a section and by ``W`` (the net
weight) at an attachment. Each stretch between two jumps is an elastic catenary
(docs/theory/statics.md, eq. 5.2; :func:`~.catenary._suspended` in its cancellation-free
forms), a buoyant one the mirror image in ``z`` of a sinking one and a weightless one
straight. With a seabed, the anchor's vertical force ``V_0 < 0`` stands for the weight
resting on it (:mod:`.seabed`). For a fixed ``H`` the rise of the line grows with ``V_0``
(every element's ``sin(phi)`` grows), and along that solution the span grows with ``H``:
two nested bracketed solves (scipy's ``brentq``) find the anchor force.
"""

from __future__ import annotations

import math

from scipy.optimize import brentq

from ..line import Line
from .catenary import _suspended
from .line_equations import Stretch, stretches_of
from .seabed import Ungrounded, grounding

__all__ = ["anchor_force", "reach"]

#: Relative tolerance of the guess (the shooting refines it to its own tolerance).
_RTOL = 1e-10

#: Widening of a bracket per step, and the most steps taken (4^60: 36 decades).
_WIDEN = 4.0
_STEPS = 60


def _extent(horizontal: float, v_low: float, length: float, weight: float, compliance: float):
    """``(dx, dz)`` of a suspended uniform stretch from its lower end's vertical force, m."""
    if weight > 0.0:
        v_high = v_low + weight * length
        return _suspended(horizontal, v_low, v_high, length, weight, compliance)[:2]
    if weight < 0.0:
        w = -weight
        dx, dz = _suspended(horizontal, -v_low, -v_low + w * length, length, w, compliance)[:2]
        return dx, -dz
    tension = math.hypot(horizontal, v_low)
    stretch = length * (1.0 / tension + compliance)
    return horizontal * stretch, v_low * stretch


def reach(stretches: tuple[Stretch, ...], seabed: bool, horizontal: float, vertical: float):
    """``(X, Z)``, the fairlead's horizontal distance and height from the anchor (m), for
    the anchor force ``(H, V_0)`` (N) on a line of these stretches in still water (on a
    seabed at the anchor's height if ``seabed``); None if it gives no shape on the seabed."""
    start, x, v = 0.0, 0.0, vertical
    if seabed and vertical < 0:
        try:
            ground = grounding(stretches, horizontal, vertical, 0.0)
        except Ungrounded:
            return None
        start, x, v = ground.length, ground.touchdown, ground.lift
    z = 0.0
    for stretch in stretches:
        if stretch.end <= start:
            continue
        section = stretch.section
        length = stretch.end - max(stretch.start, start)
        dx, dz = _extent(horizontal, v, length, section.weight_in_fluid, section.compliance)
        x, z = x + dx, z + dz
        v += section.weight_in_fluid * length
        if stretch.load is not None:
            v += stretch.load.net_weight
    return x, z


def anchor_force(line: Line, span: float, height: float, scale: float):
    """The anchor force ``(H, V_0)`` (N) of the line between its ends in still water (module
    docstring), or None where the brackets find no equilibrium.

    Parameters
    ----------
    span, height : float
        The fairlead's horizontal distance and height from the anchor, m.
    scale : float
        The size of the line's weights, N (the brackets start from it).
    """
    tolerance = _RTOL * max(line.length, math.hypot(span, height))
    stretches = stretches_of(line)

    def reach_of(horizontal, vertical):
        return reach(stretches, line.seabed, horizontal, vertical)

    # A force that puts a float or the whole line on the seabed has no shape: it is taken
    # as far too low (a finite value, so that the brackets can step back from it).
    too_low = -10.0 * (line.length + abs(height))

    def rise(horizontal, vertical):
        found = reach_of(horizontal, vertical)
        return too_low if found is None else found[1] - height

    def vertical(horizontal):
        low, high = -scale, scale
        for _ in range(_STEPS):
            if rise(horizontal, low) < 0:
                break
            low *= _WIDEN
        for _ in range(_STEPS):
            if rise(horizontal, high) > 0:
                break
            high *= _WIDEN
        if rise(horizontal, low) >= 0 or rise(horizontal, high) <= 0:
            return None
        v = _solve(lambda v: rise(horizontal, v), low, high, tolerance * scale)
        return v if v is not None and abs(rise(horizontal, v)) <= 1e3 * tolerance else None

    def gap(horizontal):
        # No anchor force reaching the fairlead's height without a float on the seabed: the
        # line would rest on it too far, so the horizontal tension is too small.
        v = vertical(horizontal)
        return too_low if v is None else reach_of(horizontal, v)[0] - span

    low = 1e-9 * scale
    high = scale
    if not gap(low) < 0:
        return None
    for _ in range(_STEPS):
        if gap(high) > 0:
            break
        low, high = high, _WIDEN * high
    else:
        return None
    horizontal = _solve(gap, low, high, tolerance * scale)
    if horizontal is None or not abs(gap(horizontal)) <= 1e3 * tolerance:
        return None
    return horizontal, vertical(horizontal)


def _solve(function, low, high, xtol):
    """A root of ``function`` in ``[low, high]``, or None if it has none there (a grounding
    limit inside the bracket makes a step)."""
    try:
        return brentq(function, low, high, xtol=xtol, rtol=_RTOL)
    except ValueError:
        return None
