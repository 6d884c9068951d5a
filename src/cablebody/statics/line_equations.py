"""The equations of a whole line: its sections' equations between the breaks, and the
point loads of its attachments at them.

A composite line is integrated piece by piece between the arc lengths where its properties
or loads jump (:attr:`cablebody.line.Line.breaks`), restarting the integrator at each. At a
section joint the position and the force ``F = T t`` are continuous and the properties
change; at an attachment of external force ``P`` (its weight less buoyancy and its drag in
the relative stream, :meth:`cablebody.line.PointLoad.force`), the position is continuous and

.. math::

    \\mathbf F(s_a^+) = \\mathbf F(s_a^-) - \\mathbf P ,

the balance of the attachment between the line above (which pulls it with ``F(s_a+)``) and
below (``-F(s_a-)``). A planar line (:attr:`cablebody.line.Line.planar`) is integrated in the
vertical plane, ``(x, z, T, phi)`` (:class:`~.equations.CableEquations`), any other in 3D
(:class:`~.equations.SpatialEquations`); the solving frame of a planar line may be its
mirror image in x (``sign = -1``).
"""

from __future__ import annotations

import bisect
import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from ..line import Line, LineSection, PointLoad, Stream
from .equations import CableEquations, SpatialEquations
from .errors import SlackCableError

__all__ = [
    "JointState",
    "LineEquations",
    "Path",
    "Stretch",
    "line_equations",
    "planar_stream",
    "section_equations",
    "stretches_of",
]

#: The quarter turns of a heading, exact (as :func:`cablebody.environment.direction`).
_QUARTERS = ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))
_AXIS_HEADING = 1e-12


@dataclass(frozen=True)
class Stretch:
    """A uniform stretch of a line between two of its breaks (or its ends).

    Attributes
    ----------
    start, end : float
        Arc lengths, m.
    section : LineSection
    load : PointLoad or None
        The attachment at ``end``, if ``end`` is a break that holds one.
    """

    start: float
    end: float
    section: LineSection
    load: PointLoad | None


def stretches_of(line: Line) -> tuple[Stretch, ...]:
    """The line cut at every break, bottom to top."""
    edges = [0.0, *map(float, line.breaks), line.length]
    loads = {a.at: a for a in line.attachments if 0.0 < a.at < line.length}
    return tuple(
        Stretch(start, end, line.section_at(0.5 * (start + end)), loads.get(end))
        for start, end in itertools.pairwise(edges)
    )


@dataclass(frozen=True)
class JointState:
    """The states just below and just above a break of the line (solving frame)."""

    s: float
    below: np.ndarray
    above: np.ndarray


@dataclass(frozen=True)
class Path:
    """An integrated stretch of line: its end state, dense pieces ``(start, end, solution)``
    in increasing arc length, the states at the breaks crossed, and the steps taken."""

    final: np.ndarray
    pieces: list
    joints: list[JointState]
    steps: int


@dataclass(frozen=True)
class LineEquations:
    """A line's equations in its solving frame.

    Attributes
    ----------
    stretches : tuple of (start, end, equations)
        Bottom to top, covering ``[0, L]``; split at every break.
    attachments : tuple of PointLoad
        Those strictly inside the line (at a break).
    stream : callable
        ``stream(z)``, the relative stream as a 3-vector in the solving frame, m/s (for the
        attachments' drag and the end bodies).
    density, gravity : float
    planar : bool
        True for the planar form.
    """

    stretches: tuple[tuple[float, float, CableEquations | SpatialEquations], ...]
    attachments: tuple[PointLoad, ...]
    stream: Callable[[float], np.ndarray]
    density: float
    gravity: float
    planar: bool

    @property
    def form(self):
        """The class of the section equations (its state layout: ``state``, ``force``...)."""
        return type(self.stretches[0][2])

    @property
    def length(self) -> float:
        return self.stretches[-1][1]

    def at(self, s: float, above: bool = True):
        """The section equations at arc length ``s`` (at a break: the stretch above it, or
        below with ``above=False``)."""
        for _, end, equations in self.stretches:
            if (s < end) if above else (s <= end):
                return equations
        return self.stretches[-1][2]

    def point_force(self, attachment: PointLoad, z: float) -> np.ndarray:
        """The attachment's external force at height ``z`` in the solving frame, N."""
        return attachment.force(self.density, self.gravity, self.stream(z))

    def scaled(self, factor: float) -> LineEquations:
        """The same line in ``factor`` times the stream (continuation from still water)."""

        def scale(stream):
            if self.planar:
                return lambda z: factor * stream(z)
            return lambda z: tuple(factor * v for v in stream(z))

        stretches = tuple(
            (start, end, replace(equations, stream=scale(equations.stream)))
            for start, end, equations in self.stretches
        )
        stream = self.stream
        return replace(self, stretches=stretches, stream=lambda z: factor * stream(z))

    def integrate(
        self,
        start: float,
        end: float,
        y0,
        rtol: float,
        tension_scale: float,
        length_scale: float,
        dense: bool = False,
    ) -> Path:
        """Integrate from arc length ``start`` to ``end`` (either direction), across the
        breaks between them (:class:`~.equations.CableEquations.integrate` on each
        stretch, the jump of the module docstring at each attachment).

        ``tension_scale`` (N) sets the absolute tolerance of the tension: on a line of
        several stretches each takes the smaller of it and its own (the tension it starts
        with plus its weight, N), so that a light section is integrated to the accuracy
        of the loads it carries rather than the heavy line's.
        """
        up = end >= start
        low, high = min(start, end), max(start, end)
        spans = [(max(a, low), min(b, high), eqs) for a, b, eqs in self.stretches]
        spans = [span for span in spans if span[0] < span[1]]
        if not up:
            spans.reverse()
        form = self.form
        y, pieces, joints, steps = np.asarray(y0, float), [], [], 0
        phi_start = float(y[3]) if self.planar else None
        step = None  # across a break, the integrator starts with its last step
        for index, (a, b, equations) in enumerate(spans):
            begin, finish = (a, b) if up else (b, a)
            scale = tension_scale
            if len(self.stretches) > 1:
                # Each stretch to the accuracy of its own loads: the tension it starts with
                # and its weight, when smaller than the whole line's (a light section).
                own = abs(y[form.TENSION]) + abs(equations.weight) * (b - a) + 1.0
                scale = min(tension_scale, own)
            trajectory = equations.integrate(
                begin, finish, y, rtol, scale, length_scale, dense, phi_start, step
            )
            step = trajectory.last_step
            steps += trajectory.steps
            if dense:
                pieces.append((a, b, trajectory.solution))
            y = trajectory.final
            if index == len(spans) - 1:
                break
            after = self._jump(finish, y, form, up)
            below, above = (y, after) if up else (after, y)
            joints.append(JointState(finish, below, above))
            y = after
        if not up:
            pieces.reverse()
            joints.reverse()
        return Path(final=y, pieces=pieces, joints=joints, steps=steps)

    def _jump(self, s: float, y: np.ndarray, form, up: bool) -> np.ndarray:
        """The state on the far side of the break at ``s`` (module docstring)."""
        attachment = next((a for a in self.attachments if a.at == s), None)
        if attachment is None:
            return y
        load = self.point_force(attachment, float(y[form.HEIGHT]))
        force = form.force(y) + (-load if up else load)
        if not np.any(force):
            raise SlackCableError(
                f"the line carries no force next to {attachment.name} at s = {s:.6g} m: "
                "its load balances the line below it exactly",
                arc_length=s,
            )
        return form.state(form.position(y), force, like=y)


def line_equations(line: Line, sign: float = 1.0) -> LineEquations:
    """The equations of ``line`` in its solving frame: planar (``line.planar``) in the
    x-z plane, mirrored in x for ``sign = -1``, or in 3D."""
    if line.planar:
        along = planar_stream(line.stream, sign, float(line.stream.frame_velocity[0]))

        def stream(z: float) -> np.ndarray:
            return np.array([along(z), 0.0, 0.0])

        form, section_stream = CableEquations, along
    else:
        section_stream = _spatial_stream(line.stream)

        def stream(z: float) -> np.ndarray:
            return np.array(section_stream(z))

        form = SpatialEquations
    pieces = stretches_of(line)
    return LineEquations(
        stretches=tuple(
            (p.start, p.end, section_equations(form, line, p.section, section_stream))
            for p in pieces
        ),
        attachments=tuple(p.load for p in pieces if p.load is not None),
        stream=stream,
        density=line.density,
        gravity=line.gravity,
        planar=line.planar,
    )


def section_equations(form, line: Line, section: LineSection, stream: Callable):
    """The equations (``form``: :class:`CableEquations` or :class:`SpatialEquations`) of one
    section of ``line`` in the solving frame's ``stream``."""
    return form(
        weight=section.weight_in_fluid,
        compliance=section.compliance,
        density=line.density,
        diameter=section.diameter,
        drag=section.drag,
        stream=stream,
        uniform=line.stream.uniform,
        levels=line.stream.levels,
    )


def planar_stream(stream: Stream, sign: float, frame_speed: float) -> Callable[[float], float]:
    """A planar line's stream in its solving frame: ``sign`` times the current's x
    component less ``frame_speed``, m/s (a constant in a uniform stream)."""
    current = _current(stream, planar=True)
    if stream.uniform:
        relative = sign * (current(0.0) - frame_speed)
        return lambda z: relative
    return lambda z: sign * (current(z) - frame_speed)


def _spatial_stream(stream: Stream) -> Callable[[float], tuple]:
    """The relative stream ``(u_x, u_y, u_z)`` at height ``z`` (m/s), fast for a float."""
    if stream.uniform:
        constant = tuple(float(v) for v in stream.velocity(0.0))
        return lambda z: constant
    current = _current(stream, planar=False)
    fx, fy = (float(v) for v in stream.frame_velocity[:2])

    def relative(z: float) -> tuple:
        cx, cy = current(z)
        return cx - fx, cy - fy, 0.0

    return relative


def _current(stream: Stream, planar: bool) -> Callable:
    """The current over ground at height ``z``, fast for a float ``z`` (the right-hand side
    asks for it at every evaluation): its x component for a planar line, else ``(u_x,
    u_y)``. The same numbers as :meth:`Stream.current`, whose array arithmetic costs some
    40 us a call on a table."""
    table = stream.table  # the record's current table (None: uniform)
    if table is None:
        ux, uy, _ = (float(v) for v in stream.current(0.0))
        return (lambda z: ux) if planar else (lambda z: (ux, uy))
    # The table's own values at its sorted levels, interpolated as it does (np.interp).
    levels = [float(z) for z in table.levels]
    speeds = [float(v) for v in table.speed_at(np.array(levels))]
    headings = [0.0] if table.heading is None else [float(h) for h in table.heading_at(levels)]
    veers = len(set(headings)) > 1
    cos, sin = _direction(headings[0])

    def velocity(z: float) -> tuple[float, float]:
        speed = _interp(z, levels, speeds)
        if veers:
            c, s = _direction(_interp(z, levels, headings))
            return speed * c, speed * s
        return speed * cos, speed * sin

    if planar:
        return lambda z: velocity(z)[0]
    return velocity


def _interp(x: float, xp: list[float], fp: list[float]) -> float:
    """:func:`numpy.interp` of one float, in its arithmetic (held at the ends), without its
    per-call overhead."""
    if x <= xp[0]:
        return fp[0]
    if x >= xp[-1]:
        return fp[-1]
    j = bisect.bisect_right(xp, x) - 1
    if xp[j] == x:
        return fp[j]
    slope = (fp[j + 1] - fp[j]) / (xp[j + 1] - xp[j])
    return slope * (x - xp[j]) + fp[j]


def _direction(heading: float) -> tuple[float, float]:
    """``(cos, sin)`` of a heading, exact at quarter turns: the scalar of
    :func:`cablebody.environment.direction` (which works on arrays, slowly on one float)."""
    quarters = round(heading / (math.pi / 2))
    if abs(heading - quarters * (math.pi / 2)) <= _AXIS_HEADING:
        return _QUARTERS[quarters % 4]
    return math.cos(heading), math.sin(heading)
