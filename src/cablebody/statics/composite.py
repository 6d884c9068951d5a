r"""The piecewise elastic catenary of a composite two-point line in still water: its answer.

Without a stream the loads on a line are its weights, all vertical: the line lies in the
vertical plane of its ends, the horizontal force ``H`` is the same everywhere, and the
vertical force ``V`` grows by ``w'`` per metre along a section and by ``W`` (the net
weight) at an attachment. Each stretch between two jumps is an elastic catenary
(docs/theory/statics.md, eq. 5.2; :func:`~.catenary._suspended` in its cancellation-free
forms), a buoyant one the mirror image in ``z`` of a sinking one and a weightless one
straight. With a seabed, the anchor's vertical force ``V_0 < 0`` stands for the weight
resting on it (:mod:`.seabed`).

The fairlead's place ``(X, Z)`` from the anchor is a sum over the stretches, and so is its
Jacobian with respect to the anchor force ``(H, V_0)`` (docs/theory/statics.md, section
8.8). The solve is Newton steps on that Jacobian to round-off, from the closed form of the
uniform line of the same length, weight and stretch; where they do not converge (a lazy
wave, whose floats the uniform line does not have), from two nested bracketed solves
(scipy's ``brentq``: for a fixed ``H`` the rise grows with ``V_0``, and along that
solution the span grows with ``H``), which do not depend on a first guess. The same
Jacobian, inverted, is the line's end stiffness (:mod:`.stiffness`). In a current, the
bracketed anchor force is the shooting's first guess (:mod:`.two_point`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import brentq

from ..errors import NoEquilibriumError, NumericalError, StaticsError
from ..line import Line
from .catenary import CatenarySolution, _suspended, solve_catenary
from .line_equations import Stretch, stretches_of
from .profile import PiecewiseProfile
from .seabed import Grounding, Ungrounded, check_clear_of_seabed, grounding
from .shooting import Shot, end_records, weight_scale, with_joints

__all__ = [
    "Reach",
    "anchor_force",
    "piecewise_pieces",
    "reach",
    "solve_anchor_force",
    "solve_still",
    "still_stretches",
    "touchdown_friction",
]

#: Relative tolerance of the bracketed solves (Newton steps take it to round-off).
_RTOL = 1e-8

#: Widening of a bracket per step, and the most steps taken (4^60: 36 decades).
_WIDEN = 4.0
_STEPS = 60

#: Newton steps after the bracketed solves (from 1e-8 two or three reach round-off), and
#: from the uniform line's closed form (which they reach in 4-8 when they do).
_NEWTON_STEPS = 12
_GUESS_STEPS = 30

#: Halvings of a Newton step before it is given up.
_HALVINGS = 12


@dataclass(frozen=True)
class Reach:
    """The fairlead's place from the anchor for an anchor force, and its derivatives.

    Attributes
    ----------
    x, z : float
        Horizontal distance and height of the fairlead from the anchor, m.
    jacobian : ndarray, shape (2, 2), m/N
        ``d(x, z)/d(H, V_0)``.
    ground : Grounding or None
        The grounded part (None when nothing rests on the seabed).
    """

    x: float
    z: float
    jacobian: np.ndarray
    ground: Grounding | None


def still_stretches(line: Line) -> tuple[Stretch, ...]:
    """The line's stretches (:func:`~.line_equations.stretches_of`) with each attachment's
    ``net_weight`` its load in still water: a mid-line body's given lift counts (its
    :meth:`~cablebody.line.PointLoad.force` at rest is vertical)."""
    zero = np.zeros(3)
    out = []
    for stretch in stretches_of(line):
        load = stretch.load
        if load is not None and load.body is not None:
            still = -float(load.force(line.density, line.gravity, zero)[2])
            stretch = replace(stretch, load=replace(load, net_weight=still))
        out.append(stretch)
    return tuple(out)


def _extent(horizontal: float, v_low: float, length: float, weight: float, compliance: float):
    """``(dx, dz, dx/dH, dx/dV, dz/dH, dz/dV)`` of a suspended uniform stretch from its
    lower end's vertical force ``v_low`` (m and m/N; ``dV`` moves both ends' ``V``)."""
    if weight > 0.0:
        v_high = v_low + weight * length
        return _suspended(horizontal, v_low, v_high, length, weight, compliance)
    if weight < 0.0:  # the mirror image in z of a sinking stretch: V -> -V, z -> -z
        w = -weight
        dx, dz, x_h, x_v, z_h, z_v = _suspended(
            horizontal, -v_low, -v_low + w * length, length, w, compliance
        )
        return dx, -dz, x_h, -x_v, -z_h, z_v
    tension = math.hypot(horizontal, v_low)
    stretch = length * (1.0 / tension + compliance)
    cross = -horizontal * v_low * length / tension**3
    return (
        horizontal * stretch,
        v_low * stretch,
        stretch - horizontal**2 * length / tension**3,
        cross,
        cross,
        stretch - v_low**2 * length / tension**3,
    )


def _grounded_terms(ground: Grounding, stretches: tuple[Stretch, ...]) -> tuple[float, float]:
    """``(int C ds, mu)`` of a grounded part: the compliance integrated over its length in
    tension (where ``dT/dH = 1``), and the friction coefficient of the section at the
    touchdown (``dT/dV_0 = mu`` there: docs/theory/statics.md, section 8.8)."""
    taut = 0.0
    for piece in ground.pieces:
        if piece.touchdown_tension <= 0.0:
            continue
        length = piece.grounded_length
        if piece.friction_per_length > 0.0:
            length = min(length, piece.touchdown_tension / piece.friction_per_length)
        taut += piece.compliance * length
    return taut, touchdown_friction(ground, stretches)


def touchdown_friction(ground: Grounding, stretches: tuple[Stretch, ...]) -> float:
    """The friction coefficient of the section just below the touchdown."""
    return next(s.section.friction for s in stretches if s.start < ground.length <= s.end)


def reach(stretches: tuple[Stretch, ...], seabed: bool, horizontal: float, vertical: float):
    """The fairlead's place (:class:`Reach`) for the anchor force ``(H, V_0)`` (N) on a line
    of these stretches in still water (on a seabed at the anchor's height if ``seabed``).

    Raises
    ------
    Ungrounded
        If that force gives no shape on the seabed (with the reason).
    """
    start, x, v, ground = 0.0, 0.0, vertical, None
    if seabed and vertical < 0:
        ground = grounding(stretches, horizontal, vertical, 0.0)
        start, x, v = ground.length, ground.touchdown, ground.lift
    z = x_h = x_v = z_h = z_v = 0.0
    for stretch in stretches:
        if stretch.end <= start:
            continue
        section = stretch.section
        length = stretch.end - max(stretch.start, start)
        dx, dz, dx_h, dx_v, dz_h, dz_v = _extent(
            horizontal, v, length, section.weight_in_fluid, section.compliance
        )
        x, z = x + dx, z + dz
        x_h, x_v, z_h, z_v = x_h + dx_h, x_v + dx_v, z_h + dz_h, z_v + dz_v
        v += section.weight_in_fluid * length
        if stretch.load is not None:
            v += stretch.load.net_weight
    if ground is not None:
        taut, friction = _grounded_terms(ground, stretches)
        x_h, x_v = x_h + taut, x_v + friction * taut
    return Reach(x, z, np.array([[x_h, x_v], [z_h, z_v]]), ground)


def anchor_force(
    line: Line,
    span: float,
    height: float,
    scale: float,
    rtol: float = _RTOL,
    blocked: list[str] | None = None,
):
    """The anchor force ``(H, V_0)`` (N) of the line between its ends in still water, to
    ``rtol`` of the length by two nested bracketed solves (module docstring), or None
    where the brackets find no equilibrium.

    Parameters
    ----------
    span, height : float
        The fairlead's horizontal distance and height from the anchor, m.
    scale : float
        The size of the line's weights, N (the brackets start from it).
    rtol : float
        Tolerance on the fairlead's place, relative to the length.
    blocked : list of str, optional
        Filled with the reason the latest trial without a shape had none.
    """
    tolerance = rtol * max(line.length, math.hypot(span, height))
    stretches = still_stretches(line)
    blocked = [] if blocked is None else blocked

    def reach_of(horizontal, vertical):
        try:
            return reach(stretches, line.seabed, horizontal, vertical)
        except Ungrounded as error:
            blocked[:] = [str(error)]
            return None

    # A force that puts a float or the whole line on the seabed has no shape: it is taken
    # as far too low (a finite value, so that the brackets can step back from it).
    too_low = -10.0 * (line.length + abs(height))

    def rise(horizontal, vertical):
        found = reach_of(horizontal, vertical)
        return too_low if found is None else found.z - height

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
        v = _solve(lambda v: rise(horizontal, v), low, high, tolerance * scale, rtol)
        return v if v is not None and abs(rise(horizontal, v)) <= 1e3 * tolerance else None

    def gap(horizontal):
        # No anchor force reaching the fairlead's height without a float on the seabed: the
        # line would rest on it too far, so the horizontal tension is too small.
        v = vertical(horizontal)
        return too_low if v is None else reach_of(horizontal, v).x - span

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
    horizontal = _solve(gap, low, high, tolerance * scale, rtol)
    if horizontal is None or not abs(gap(horizontal)) <= 1e3 * tolerance:
        return None
    return horizontal, vertical(horizontal)


def solve_anchor_force(line: Line, span: float, height: float, scale: float, rtol: float):
    """The anchor force ``(H, V_0)`` (N) to ``rtol`` of the length, with its
    :class:`Reach` and the number of Newton steps.

    Newton steps on the reach's Jacobian, from the closed-form catenary of a uniform line
    of the same length, weight and stretch (a few steps, most often); if they do not
    converge, from the bracketed solves of :func:`anchor_force` (within 1e-8), which do
    not depend on a first guess.

    Raises
    ------
    NoEquilibriumError
        Where the brackets find no equilibrium (with the reason a trial gave, if any).
    NumericalError
        If the Newton steps from the brackets do not reach ``rtol`` (a defect).
    """
    stretches = still_stretches(line)
    tolerance = rtol * max(line.length, math.hypot(span, height))
    target = np.array([span, height])
    guess = _uniform_guess(line, stretches, span, height)
    if guess is not None:
        solved = _newton(stretches, line.seabed, guess, target, tolerance, _GUESS_STEPS)
        if solved is not None:
            return solved
    blocked: list[str] = []
    start = anchor_force(line, span, height, scale, blocked=blocked)
    if start is None:
        why = f" (a trial on the way had no shape: {blocked[0]})" if blocked else ""
        raise NoEquilibriumError(
            "no equilibrium of the line between its ends in still water: its piecewise "
            f"catenary has no anchor force reaching the fairlead{why}"
        )
    solved = _newton(stretches, line.seabed, start, target, tolerance, _NEWTON_STEPS)
    if solved is None:
        raise NumericalError(
            "the piecewise catenary did not reach its tolerance from its bracketed "
            "solution: a solver defect, please report"
        )
    return solved


def _uniform_guess(line: Line, stretches, span: float, height: float):
    """``(H, V_0)`` of the uniform line of the same length, weight in water and stretch
    (closed form, :func:`~.catenary.solve_catenary`), or None if it has no equilibrium."""
    weight = math.fsum(s.section.weight_in_fluid * (s.end - s.start) for s in stretches)
    weight += math.fsum(s.load.net_weight for s in stretches if s.load is not None)
    compliance = math.fsum(s.section.compliance * (s.end - s.start) for s in stretches)
    length = line.length
    try:
        uniform = solve_catenary(
            span, height, length, weight / length, compliance / length, seabed=line.seabed
        )
    except StaticsError:
        return None
    grounded = uniform.weight * uniform.length_on_seabed
    return uniform.horizontal_tension, uniform.vertical_tension - grounded


def _newton(stretches, seabed: bool, force, target, tolerance: float, steps: int):
    """Newton steps on ``(H, V_0)`` until the fairlead is met to ``tolerance`` (m), each
    halved until the mismatch falls (a kink of the grounding, a shapeless trial):
    ``(force, reach, steps)``, or None if they do not get there."""
    force = np.array(force, float)
    try:
        found = reach(stretches, seabed, *force) if force[0] > 0 else None
    except Ungrounded:
        found = None
    if found is None:
        return None
    mismatch = np.array([found.x, found.z]) - target
    for count in range(steps + 1):
        if np.max(np.abs(mismatch)) <= tolerance:
            return (float(force[0]), float(force[1])), found, count
        if count == steps:
            return None
        step = np.linalg.solve(found.jacobian, mismatch)
        for _ in range(_HALVINGS):
            trial = force - step
            try:
                candidate = reach(stretches, seabed, *trial) if trial[0] > 0 else None
            except Ungrounded:
                candidate = None
            if candidate is not None:
                new = np.array([candidate.x, candidate.z]) - target
                if np.max(np.abs(new)) < np.max(np.abs(mismatch)):
                    force, found, mismatch = trial, candidate, new
                    break
            step = 0.5 * step
        else:
            return None
    return None


def _solve(function, low, high, xtol, rtol):
    """A root of ``function`` in ``[low, high]``, or None if it has none there (a grounding
    limit inside the bracket makes a step)."""
    try:
        return brentq(function, low, high, xtol=xtol, rtol=rtol)
    except ValueError:
        return None


# --------------------------------------------------------------------------- the shape
def piecewise_pieces(line: Line, horizontal: float, vertical: float):
    """The dense pieces of the solved line, in its vertical plane from the anchor, and the
    tensions at its breaks.

    Returns
    -------
    pieces : list of (start, end, f)
        ``f(s)`` -> rows ``(xi, zeta, T, phi)`` from the anchor (m, m, N, rad), bottom to
        top: the grounded pieces, then one elastic catenary per suspended stretch.
    records : dict
        ``s -> (tension below, tension above)`` at every break, N.
    length_on_seabed : float
        m.
    """
    stretches = still_stretches(line)
    found = reach(stretches, line.seabed, horizontal, vertical)
    ground = found.ground
    pieces, records = [], {}
    start, x, v = 0.0, 0.0, vertical
    if ground is not None:
        pieces = [(p.start, p.start + p.grounded_length, p) for p in ground.pieces]
        records = {s: (below, above) for s, below, above in ground.joints}
        start, x, v = ground.length, ground.touchdown, ground.lift
    z = 0.0
    for stretch in stretches:
        if stretch.end <= start:
            continue
        section = stretch.section
        begin = max(stretch.start, start)
        length = stretch.end - begin
        weight, compliance = section.weight_in_fluid, section.compliance
        dx, dz, *_ = _extent(horizontal, v, length, weight, compliance)
        arc = CatenarySolution(
            horizontal_tension=horizontal,
            vertical_tension=v,
            anchor_tension=math.hypot(horizontal, v),
            fairlead_tension=math.hypot(horizontal, v + weight * length),
            length_on_seabed=0.0,
            iterations=0,
            residual=0.0,
            span=dx,
            height=dz,
            length=length,
            weight=weight,
            compliance=compliance,
        )
        pieces.append((begin, stretch.end, _placed(arc, begin, x, z)))
        x, z = x + dx, z + dz
        v += weight * length
        if stretch.load is not None:
            below = math.hypot(horizontal, v)
            v += stretch.load.net_weight
            records[stretch.end] = (below, math.hypot(horizontal, v))
        elif stretch.end < line.length:
            records[stretch.end] = (math.hypot(horizontal, v),) * 2
    return pieces, records, (ground.length if ground is not None else 0.0)


def _placed(arc: CatenarySolution, start: float, x: float, z: float):
    """The catenary ``arc`` of a stretch from arc length ``start`` with its lower end at
    ``(x, z)``: ``f(s)`` -> rows ``(xi, zeta, T, phi)``."""

    def piece(s):
        rows = arc.profile(np.asarray(s, float) - start)
        rows[0] += x
        rows[1] += z
        return rows

    return piece


def solve_still(line: Line, rtol: float) -> Shot:
    """The equilibrium of a composite two-point line in still water (module docstring),
    with the fairlead met to ``rtol`` of the length.

    Raises
    ------
    NoEquilibriumError
        When the brackets find none, or the line would pass below its seabed.
    """
    anchor, fairlead = line.bottom, line.top
    dx, dy = float(fairlead[0] - anchor[0]), float(fairlead[1] - anchor[1])
    span, height = math.hypot(dx, dy), float(fairlead[2] - anchor[2])
    (horizontal, vertical), found, steps = solve_anchor_force(
        line, span, height, weight_scale(line), rtol
    )
    pieces, records, seabed_length = piecewise_pieces(line, horizontal, vertical)
    if line.planar or span == 0.0:
        heading = (-1.0 if dx < 0 else 1.0, 0.0)
    else:
        heading = (dx / span, dy / span)
    profile = PiecewiseProfile(pieces, origin=tuple(map(float, anchor)), heading=heading)
    check_clear_of_seabed(line, profile, seabed_length)
    records |= end_records(line, profile)
    residual = max(abs(found.x - span), abs(found.z - height))
    return Shot(with_joints(line, profile, records), seabed_length, steps, residual)
