"""Equilibrium of a line in a stream by integrating its equations (shooting).

One solver per configuration (docs/theory/statics.md, section 6), each reading only the
SI record of the line (:func:`cablebody.line.line_of`) and the ``[statics]`` settings, in
the vertical plane for a planar line and in 3D otherwise (:mod:`.line_equations`):

* **towed**: integrate up from the lower end, whose state is known (a free end sits at the
  critical angle with zero tension, :mod:`.free_end`; a towed body fixes the end force).
  In a uniform stream the shape does not depend on where it starts, so no iteration is
  needed (the top is translated to the towing point); in a depth-varying stream the
  height of the lower end is found by a bracketed 1-D solve.
* **tethered**: integrate down from the body, whose force fixes the top state; likewise a
  1-D solve on the body's height in a depth-varying stream.
* **two-point**: shoot from the anchor on the anchor force (:mod:`.two_point`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import brentq

from ..case import Case
from ..line import Line, body_force, line_of
from .equations import CableEquations
from .errors import NoEquilibriumError, SlackCableError
from .free_end import (
    _free_end_start,  # noqa: F401  (the towed tests read it here)
    critical_angle,
    free_end_start,
)
from .line_equations import LineEquations, Path, line_equations, planar_stream, section_equations
from .profile import PiecewiseProfile, SpatialProfile, unit_tangent
from .result import Joint

__all__ = ["Shot", "cable_equations", "critical_angle", "solve_tethered", "solve_towed"]

#: Margin on the stretched length of a cable for the bracket of its free end's height: the
#: end lies within one stretched length of the other end; 1 % more keeps the bracket's
#: ends strictly outside every possible height.
_BRACKET_MARGIN = 1.01

#: Tension (N) added to the tethered body's bracket: the body's force is not known before
#: its height is, and the weight scale alone could under-estimate the stretch.
_BODY_TENSION_ALLOWANCE = 1e3

#: Secant steps on the starting end's height before the bracketed solve takes over: the
#: secant from slope 1 converges in 3-5 steps when the rise hardly depends on the height.
_SECANT_STEPS = 12


@dataclass(frozen=True)
class Shot:
    """What a shooting solver found: a dense profile (with the joints) and the iteration
    record."""

    profile: PiecewiseProfile | SpatialProfile
    length_on_seabed: float
    iterations: int
    residual: float


def cable_equations(case: Case, frame_speed: float = 0.0, mirror: bool = False) -> CableEquations:
    """The planar equations of the bottom section of ``case``'s line in the current seen
    from a frame moving at ``frame_speed`` along +x (``mirror``: reflected in x)."""
    line = line_of(case)
    stream = planar_stream(line.stream, -1.0 if mirror else 1.0, frame_speed)
    return section_equations(CableEquations, line, line.sections[0], stream)


# --------------------------------------------------------------------------- shared
def weight_scale(line: Line) -> float:
    """The size of the line's weights, N: ``sum |w'| L`` over the sections plus the
    attachments' ``|W|``."""
    sections = math.fsum(abs(s.weight_in_fluid) * s.length for s in line.sections)
    return sections + math.fsum(abs(a.net_weight) for a in line.attachments)


def scales(line: Line, end_force: float = 0.0) -> tuple[float, float]:
    """Typical tension (N) and length (m) of the line, for the integration's tolerances."""
    return weight_scale(line) + end_force + 1.0, line.length


def _stretched_length(line: Line, tension: float) -> float:
    return math.fsum(s.length * (1.0 + tension * s.compliance) for s in line.sections)


def profile_of(
    eqs: LineEquations, pieces: list, offset, heading=(1.0, 0.0)
) -> PiecewiseProfile | SpatialProfile:
    """The dense profile of integrated pieces ``(start, end, f)`` (their states in the
    solving frame), translated by ``offset`` ``(x, y, z)``; a planar line's solving frame
    is turned to ``heading`` (``(-1, 0)``: solved mirrored in x)."""
    if eqs.planar:
        return PiecewiseProfile(pieces, origin=tuple(offset), heading=heading)
    wrapped = [(a, b, _unit(f)) for a, b, f in pieces]
    return SpatialProfile(wrapped, offset=tuple(offset))


def _unit(solution):
    return lambda s: unit_tangent(solution(s))


def _linear_piece(s0: float, bottom: np.ndarray, start: np.ndarray):
    def piece(s):
        frac = np.clip(np.asarray(s, float) / s0, 0.0, 1.0)
        return bottom[:, None] + frac[None, :] * (start - bottom)[:, None]

    return piece


def records_of(eqs: LineEquations, path: Path) -> dict[float, tuple[float, float]]:
    """``s -> (tension below, tension above)`` at the breaks the path crossed."""
    tension = eqs.form.TENSION
    return {j.s: (float(j.below[tension]), float(j.above[tension])) for j in path.joints}


def end_records(line: Line, profile) -> dict:
    """The records of attachments at the line's ends (the side beyond an end is what its
    support or end body carries: ``F(s-) = F(s+) + P``)."""
    records = {}
    for attachment in line.attachments:
        if 0.0 < attachment.at < line.length:
            continue
        row = profile.shape([min(attachment.at, line.length)])[:, 0]
        force = row[3] * row[4:7]
        load = attachment.force(line.density, line.gravity, line.stream.velocity(row[2]))
        at_bottom = attachment.at <= 0.0
        beyond = float(np.linalg.norm(force + load if at_bottom else force - load))
        records[attachment.at] = (beyond, float(row[3])) if at_bottom else (float(row[3]), beyond)
    return records


def with_joints(line: Line, profile, records: dict):
    """``profile`` with the line's :class:`Joint` s, bottom to top, from the tensions at
    each break (``records``: ``s -> (below, above)``)."""
    sections = {float(s): index for index, s in enumerate(line.joints)}
    joints = []
    for s in sorted(records):
        below, above = records[s]
        position = profile.shape([s])[:3, 0]
        if s in sections:
            index = sections[s]
            joints.append(Joint(s, "joint", f"joint {index}-{index + 1}", position, below, above))
        for attachment in line.attachments:
            if attachment.at == s:
                joints.append(Joint(s, attachment.kind, attachment.name, position, below, above))
    return replace(profile, joints=tuple(joints))


def _end_body_force(eqs: LineEquations, line: Line, z: float) -> np.ndarray:
    """The end body's external force at height ``z`` in the solving frame, N (the planar
    law of :meth:`Body.force` with the signed stream along x for a planar line)."""
    body = line.end_body
    if body is None:
        return np.zeros(3)
    stream = eqs.stream(z)
    if eqs.planar:
        fx, fz = body.force(line.density, line.gravity, float(stream[0]))
        return np.array([fx, 0.0, fz])
    return body_force(body, line.density, line.gravity, stream)


def _end_loads(eqs: LineEquations, line: Line, z: float, bottom: bool) -> np.ndarray:
    """The sum of the external forces of the attachments at the bottom (or top) end, N."""
    total = np.zeros(3)
    for attachment in line.attachments:
        if (attachment.at <= 0.0) if bottom else (attachment.at >= line.length):
            total = total + eqs.point_force(attachment, z)
    return total


# --------------------------------------------------------------------------- towed
def solve_towed(line: Line, rtol: float) -> Shot:
    """A towed line: top at the towing point (the frame of the stream moves with it); free
    end or body below."""
    eqs = line_equations(line)
    form = eqs.form
    length = line.length
    top = line.top
    attached = any(a.at <= 0.0 for a in line.attachments)
    # The free end's series holds up to the first break (the whole line when uniform).
    series_reach = float(min([length, *line.breaks]))

    def shoot(z_bottom: float, dense: bool):
        force = -_end_body_force(eqs, line, z_bottom)
        if attached:
            force = force - _end_loads(eqs, line, z_bottom, bottom=True)
        if not np.any(force):
            s0, bottom, start = free_end_start(eqs.at(0.0), z_bottom, series_reach)
            end_force = 0.0
        else:
            # The line holds the body: F = T t = -F_body at s = 0.
            s0 = 0.0
            start = bottom = form.state((0.0, 0.0, z_bottom), force)
            end_force = float(start[form.TENSION])
        tension_scale, length_scale = scales(line, end_force)
        path = eqs.integrate(s0, length, start, rtol, tension_scale, length_scale, dense=dense)
        return s0, bottom, start, path

    iterations = 0
    height = form.HEIGHT
    if line.stream.uniform:
        z_bottom = 0.0
    else:
        span = _BRACKET_MARGIN * _stretched_length(line, scales(line)[0])

        def mismatch(z_bottom):
            nonlocal iterations
            iterations += 1
            return shoot(z_bottom, dense=False)[3].final[height] - top[2]

        z_bottom = _solve_height(
            mismatch, top[2], top[2] - span, top[2] + span, rtol * length, "towed"
        )
    s0, bottom, start, path = shoot(z_bottom, dense=True)
    pieces = list(path.pieces)
    if s0 > 0:
        pieces.insert(0, (0.0, s0, _linear_piece(s0, bottom, start)))
    return _placed(line, eqs, path, pieces, top, iterations)


# --------------------------------------------------------------------------- tethered
def solve_tethered(line: Line, rtol: float) -> Shot:
    """An anchored line holding up a body with lift or buoyancy: integrate down from it."""
    eqs = line_equations(line)
    form = eqs.form
    length = line.length
    anchor = line.bottom

    def body_state(z_top: float):
        force = _end_body_force(eqs, line, z_top) + _end_loads(eqs, line, z_top, bottom=False)
        if force[2] <= 0:
            raise NoEquilibriumError(
                f"the tethered body's lift and buoyancy do not exceed its weight at height "
                f"{z_top:.6g} m (net vertical force {force[2]:.6g} N): nothing holds the "
                "cable up"
            )
        # The line pulls the body towards the anchor: F_body = T t at s = L.
        return form.state((0.0, 0.0, z_top), force)

    def shoot(z_top: float, dense: bool):
        top = body_state(z_top)
        tension_scale, length_scale = scales(line, float(top[form.TENSION]))
        path = eqs.integrate(length, 0.0, top, rtol, tension_scale, length_scale, dense=dense)
        return top, path

    iterations = 0
    height = form.HEIGHT
    if line.stream.uniform:
        z_top = 0.0
    else:
        span = _BRACKET_MARGIN * _stretched_length(line, scales(line)[0] + _BODY_TENSION_ALLOWANCE)

        def mismatch(z_top):
            nonlocal iterations
            iterations += 1
            return shoot(z_top, dense=False)[1].final[height] - anchor[2]

        z_top = _solve_height(
            mismatch, anchor[2], anchor[2] - span, anchor[2] + span, rtol * length, "tethered"
        )
    path = shoot(z_top, dense=True)[1]
    return _placed(line, eqs, path, path.pieces, anchor, iterations)


def _placed(line: Line, eqs: LineEquations, path: Path, pieces, fixed, iterations: int) -> Shot:
    """The shot of a line integrated to its fixed end's height (depth-varying stream) or
    from height 0 (uniform: the shape does not depend on its height), put there: translated
    so that the end of ``path`` is at ``fixed`` ``(x, y, z)``."""
    final = eqs.form.position(path.final)
    offset = (
        fixed[0] - final[0],
        fixed[1] - final[1],
        fixed[2] - final[2] if line.stream.uniform else 0.0,
    )
    residual = abs(final[2] + offset[2] - fixed[2])
    profile = profile_of(eqs, pieces, offset)
    records = records_of(eqs, path) | end_records(line, profile)
    return Shot(with_joints(line, profile, records), 0.0, iterations, residual)


def _solve_height(function, start, lower, upper, xtol, what) -> float:
    """The height ``z`` of the integration's starting end that puts the other end where it
    must be: ``function(z) = 0``.

    ``function`` is the other end's height error, ``z +- rise(z) - target``, whose slope is
    close to 1 (the rise of the cable changes little with where it starts): a secant
    iteration from the slope 1 converges in a few integrations. If it does not, a bracketed
    solve on ``[lower, upper]`` (which contains every possible height) decides.
    """
    try:
        z, f, slope = start, function(start), 1.0
        for _ in range(_SECANT_STEPS):
            if abs(f) <= xtol:
                return z
            z_next = min(max(z - f / slope, lower), upper)
            f_next = function(z_next)
            if z_next != z and f_next != f:
                slope = (f_next - f) / (z_next - z)
            if not slope > 0:  # a non-monotone stretch: let the bracket decide
                break
            z, f = z_next, f_next
    except SlackCableError:
        pass  # a trial height made the cable slack; the bracketed solve will say so
    return _bracketed(function, lower, upper, xtol, what)


def _bracketed(function, lower: float, upper: float, xtol: float, what: str) -> float:
    try:
        f_lower, f_upper = function(lower), function(upper)
    except SlackCableError as error:
        raise SlackCableError(
            f"{what} cable in a depth-varying stream: {error}", arc_length=error.arc_length
        ) from None
    if f_lower * f_upper > 0:
        raise NoEquilibriumError(
            f"{what} cable in a depth-varying stream: no height of the free end "
            "puts the other end where it must be"
        )
    return brentq(function, lower, upper, xtol=xtol, rtol=1e-15, maxiter=200)
