"""The physical line in SI, built once from a case: what every analysis reads.

A :class:`~cablebody.case.Case` is the user's words (units, defaults, two ways to give a
mass, a plain ``[cable]`` or ``[[cable.sections]]``). :func:`line_of` turns it, once, into
a :class:`Line`: its sections bottom to top with their SI properties in the case's fluid,
its attachments as point loads, the stream as the velocity of the fluid relative to the
frame of the line's supports, the ends as ``(x, y, z)`` points, and the end body. Statics,
the linearised cable, stability, frequency response and the transient read this record,
never the case's sections or drag laws directly (docs/architecture.md, "One record").

Conventions: arc length ``s`` is unstretched and runs from the bottom end (``s = 0``: the
anchor, the free end or the towed body) to the top (``s = L``: the towing point, the
fairlead, or the tethered body). Points are ``(x, y, z)`` in the earth frame, ``z`` up; a
heading is measured from +x towards +y.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ._memo import IdentityMemo
from .bodies import Body
from .case import Case, Configuration, xyz
from .environment import CurrentProfile, direction
from .loads import DragLaw

__all__ = ["Line", "LineSection", "PointLoad", "Stream", "body_force", "line_of"]


@dataclass(frozen=True)
class LineSection:
    """One uniform section of the line, in SI, in the case's fluid.

    Attributes
    ----------
    index : int
        Position in the line, 0 at the bottom.
    start, length : float
        Arc length of its bottom end and its unstretched length, m.
    diameter : float
        Hydrodynamic and displacement diameter, m.
    mass_per_length, weight_in_air, weight_in_fluid, added_mass_per_length : float
        kg/m, N/m, N/m (negative: buoyant), kg/m (``C_a rho pi d^2 / 4``).
    axial_stiffness : float or None
        ``EA``, N (None: inextensible).
    drag : DragLaw or None
        The section's drag law (None: no fluid load).
    friction : float
        Coulomb coefficient on the seabed (0: frictionless).
    """

    index: int
    start: float
    length: float
    diameter: float
    mass_per_length: float
    weight_in_air: float
    weight_in_fluid: float
    added_mass_per_length: float
    axial_stiffness: float | None
    drag: DragLaw | None
    friction: float

    @property
    def end(self) -> float:
        """Arc length of its top end, m."""
        return self.start + self.length

    @property
    def compliance(self) -> float:
        """``1/EA``, 1/N (0: inextensible)."""
        return 0.0 if self.axial_stiffness is None else 1.0 / self.axial_stiffness


@dataclass(frozen=True)
class PointLoad:
    """An attachment on the line, in SI: a point mass, float or body at arc length ``at``.

    Attributes
    ----------
    at : float
        Arc length from the bottom end, m.
    kind : str
        ``"mass"``, ``"float"`` or ``"body"``.
    name : str
        The case's name for it, or ``"<kind> <index>"``.
    mass, added_mass : float
        kg.
    net_weight : float
        Weight in air less buoyancy, N (negative: it lifts the line).
    drag_area : float
        ``C_d A``, m^2: drag ``rho C_d A |U| U / 2`` in the relative stream ``U``
        (0 for a body, whose drag is its own law).
    body : Body or None
        For ``kind = "body"``: the body, whose force in the stream is :meth:`Body.force`.
    """

    at: float
    kind: str
    name: str
    mass: float
    added_mass: float
    net_weight: float
    drag_area: float
    body: Body | None = None

    def force(self, density: float, gravity: float, stream) -> np.ndarray:
        """External force on the attachment at rest in the relative stream ``stream``
        (a 3-vector, m/s, horizontal), N: weight, buoyancy and drag (a body's own law,
        in the vertical plane of the stream)."""
        stream = np.asarray(stream, float)
        if self.body is not None:
            return body_force(self.body, density, gravity, stream)
        speed = math.hypot(*stream)
        drag = 0.5 * density * self.drag_area * speed * stream
        return drag + np.array([0.0, 0.0, -self.net_weight])


def body_force(body: Body, density: float, gravity: float, stream: np.ndarray) -> np.ndarray:
    """A body's force in a horizontal stream of any heading: its law is written for a
    stream along +x (:meth:`Body.force`); the body faces the stream, so its drag lies along
    the stream and its lift is vertical."""
    speed = math.hypot(stream[0], stream[1])
    along, up = body.force(density, gravity, speed)
    if speed == 0.0:
        return np.array([0.0, 0.0, up])
    return np.array([along * stream[0] / speed, along * stream[1] / speed, up])


@dataclass(frozen=True)
class Stream:
    """The velocity of the fluid relative to the frame of the line's supports, m/s.

    For a towed line the frame moves with the ship, so the stream is the current less the
    ship's velocity; for anchored lines it is the current. Horizontal everywhere.

    Attributes
    ----------
    frame_velocity : (3,) ndarray
        Velocity of the frame over ground (the ship's), m/s.
    planar : bool
        True when the stream is along +-x at every depth (the line can stay in x-z).
    uniform : bool
        True when it does not depend on depth.
    levels : tuple of float
        Heights where a current table's shear jumps, m (the statics restarts there).
    """

    frame_velocity: np.ndarray
    planar: bool
    uniform: bool
    levels: tuple[float, ...]
    _uniform_current: tuple[float, float] | None
    _table: CurrentProfile | None

    def current(self, z):
        """The current over ground at height ``z``: a 3-vector (or ``(n, 3)``), m/s."""
        if self._table is None:
            u = self._uniform_current
            if np.ndim(z) == 0:
                return np.array([u[0], u[1], 0.0])
            out = np.zeros((np.size(z), 3))
            out[:, 0], out[:, 1] = u
            return out
        horizontal = self._table.velocity_at(z)
        if np.ndim(z) == 0:
            return np.array([float(horizontal[0]), float(horizontal[1]), 0.0])
        return np.concatenate([horizontal, np.zeros((np.size(z), 1))], axis=-1)

    def velocity(self, z):
        """The relative stream (current less frame velocity) at height ``z``, m/s."""
        return self.current(z) - self.frame_velocity

    def along_x(self, z):
        """The relative stream's x component, m/s: the whole stream of a planar line."""
        return self.velocity(z)[..., 0]

    @property
    def table(self) -> CurrentProfile | None:
        """The case's current table (None for a uniform current)."""
        return self._table

    def shear(self, z) -> np.ndarray:
        """``dW_x/dz`` at heights ``z`` (array), 1/s: piecewise constant between the levels
        of a current table, zero outside them and for a uniform stream."""
        z = np.asarray(z, float)
        levels = np.asarray(self.levels, float)
        if levels.size < 2:
            return np.zeros_like(z)
        slopes = np.diff(self.current(levels)[:, 0]) / np.diff(levels)
        index = np.clip(np.searchsorted(levels, z) - 1, 0, len(slopes) - 1)
        inside = (z > levels[0]) & (z < levels[-1])
        return np.where(inside, slopes[index], 0.0) + 0.0 * z

    @property
    def at_rest(self) -> bool:
        """True when the fluid does not move relative to the supports anywhere."""
        if self._table is None:
            return not np.any(self.velocity(0.0))
        return not np.any(self.frame_velocity) and all(v == 0 for v in self._table.speed)


@dataclass(frozen=True)
class Line:
    """The physical line of a case in SI (see the module's docstring for conventions).

    Attributes
    ----------
    configuration : Configuration
        Towed, tethered or two-point.
    sections : tuple of LineSection
        Bottom to top, contiguous from ``s = 0`` to ``s = length``.
    attachments : tuple of PointLoad
        Sorted by ``at``.
    stream : Stream
    density, gravity, free_surface : float
        kg/m^3, m/s^2, m.
    bottom, top : (3,) ndarray or None
        Fixed end positions: the anchor (tethered and two-point lines) and the fairlead or
        towing point (two-point and towed); None where the end is free (found by the
        statics).
    end_body : Body or None
        The towed body at the bottom end, or the tethered body at the top.
    seabed : bool
        A flat seabed at the anchor's height (two-point lines).
    planar : bool
        True when the whole problem lies in a vertical plane ``y = const`` with the stream
        along x: the equilibrium stays in it (and the 2D solvers and linear analyses
        apply).
    """

    configuration: Configuration
    sections: tuple[LineSection, ...]
    attachments: tuple[PointLoad, ...]
    stream: Stream
    density: float
    gravity: float
    free_surface: float
    bottom: np.ndarray | None
    top: np.ndarray | None
    end_body: Body | None
    seabed: bool
    planar: bool

    @property
    def length(self) -> float:
        """Unstretched length, m."""
        return self.sections[-1].end

    @property
    def is_uniform(self) -> bool:
        """One section and no attachments (today's single cable)."""
        return len(self.sections) == 1 and not self.attachments

    @cached_property
    def joints(self) -> np.ndarray:
        """Arc lengths of the joints between sections, bottom to top (m)."""
        return np.array([section.start for section in self.sections[1:]])

    @cached_property
    def breaks(self) -> np.ndarray:
        """Every arc length where the line's properties or loads jump: the joints and the
        attachments, sorted, without the ends (m)."""
        points = {float(s) for s in self.joints} | {a.at for a in self.attachments}
        return np.array(sorted(p for p in points if 0.0 < p < self.length))

    def section_at(self, s: float, above: bool = True) -> LineSection:
        """The section containing arc length ``s`` (at a joint: the one above it, or the one
        below with ``above=False``)."""
        starts = [section.start for section in self.sections]
        index = np.searchsorted(starts, s, side="right" if above else "left") - 1
        return self.sections[int(min(max(index, 0), len(self.sections) - 1))]

    def section_index(self, s) -> np.ndarray:
        """Index of the section containing each arc length ``s`` (array), the upper one at a
        joint."""
        starts = np.array([section.start for section in self.sections])
        index = np.searchsorted(starts, np.asarray(s, float), side="right") - 1
        return np.clip(index, 0, len(self.sections) - 1)

    def per_length(self, name: str, s) -> np.ndarray:
        """A section property (an attribute of :class:`LineSection`) at arc lengths ``s``."""
        values = np.array([getattr(section, name) for section in self.sections], float)
        return values[self.section_index(s)]


#: Records already built (a case is frozen: its record cannot change).
_LINES = IdentityMemo()


def line_of(case: Case) -> Line:
    """The SI record of ``case``'s line (built on first call, then kept with the case)."""
    return _LINES(case, _build)


def _build(case: Case) -> Line:
    fluid = case.fluid
    density, gravity = fluid.density, fluid.gravity
    friction = case.seabed.friction if case.seabed is not None else 0.0
    sections, start = [], 0.0
    for index, given in enumerate(case.cable.sections):
        props = given.properties(density, gravity)
        sections.append(
            LineSection(
                index=index,
                start=start,
                length=props.length,
                diameter=props.diameter,
                mass_per_length=props.mass_per_length,
                weight_in_air=props.weight_in_air,
                weight_in_fluid=props.weight_in_fluid,
                added_mass_per_length=props.added_mass_per_length,
                axial_stiffness=props.axial_stiffness,
                drag=given.drag,
                friction=given.friction if given.friction is not None else friction,
            )
        )
        start += props.length
    attachments = tuple(
        sorted(
            (_point_load(a, i, density, gravity) for i, a in enumerate(case.cable.attachments)),
            key=lambda a: a.at,
        )
    )
    stream = _stream(case)
    configuration = case.configuration
    if configuration is Configuration.TOWED:
        bottom, top = None, np.array(xyz(case.tow.point))
    elif configuration is Configuration.TETHERED:
        bottom, top = np.array(xyz(case.tether.anchor)), None
    else:
        bottom, top = np.array(xyz(case.ends.anchor)), np.array(xyz(case.ends.fairlead))
    for point in (bottom, top):
        if point is not None:
            point.flags.writeable = False
    ys = {float(p[1]) for p in (bottom, top) if p is not None}
    planar = stream.planar and len(ys) <= 1
    return Line(
        configuration=configuration,
        sections=tuple(sections),
        attachments=attachments,
        stream=stream,
        density=density,
        gravity=gravity,
        free_surface=fluid.free_surface,
        bottom=bottom,
        top=top,
        end_body=case.body,
        seabed=case.seabed is not None,
        planar=planar,
    )


def _point_load(attachment, index: int, density: float, gravity: float) -> PointLoad:
    kind = attachment.kind
    name = attachment.name or f"{kind} {index}"
    if kind == "body":
        body = attachment
        return PointLoad(
            at=float(attachment.at),
            kind=kind,
            name=name,
            mass=body.weight_in_air(gravity) / gravity,
            added_mass=body.added_mass or 0.0,
            net_weight=body.weight_in_air(gravity) - body.buoyancy_force(density, gravity),
            drag_area=0.0,
            body=body,
        )
    if kind == "mass":
        mass = attachment.mass if attachment.mass is not None else attachment.weight / gravity
        buoyancy = density * gravity * attachment.volume
    else:
        mass = attachment.mass
        buoyancy = (
            attachment.buoyancy
            if attachment.buoyancy is not None
            else density * gravity * attachment.volume
        )
    return PointLoad(
        at=float(attachment.at),
        kind=kind,
        name=name,
        mass=float(mass),
        added_mass=float(attachment.added_mass),
        net_weight=float(mass * gravity - buoyancy),
        drag_area=float(attachment.drag_area),
    )


def _stream(case: Case) -> Stream:
    fluid = case.fluid
    if case.tow is not None:
        cos, sin = direction(case.tow.heading)
        speed = case.tow.initial_speed
        frame = np.array([speed * cos, speed * sin, 0.0])
    else:
        frame = np.zeros(3)
    frame.flags.writeable = False
    planar_frame = frame[1] == 0.0
    table = fluid.current if isinstance(fluid.current, CurrentProfile) else None
    uniform = None if table is not None else tuple(map(float, fluid.current_velocity(0.0)))
    levels = () if table is None or table.is_uniform else tuple(float(z) for z in table.levels)
    return Stream(
        frame_velocity=frame,
        planar=planar_frame and fluid.has_planar_current,
        uniform=fluid.has_uniform_current,
        levels=levels,
        _uniform_current=uniform,
        _table=table,
    )
