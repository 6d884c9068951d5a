r"""The coefficients of the linearised cable equations, station by station.

The perturbation of the equilibrium is written in the equilibrium's own tangent-normal
frame (docs/theory/linear_cable.md): in the plane, the state is

    y = (xi, eta, tau, theta)

(tangential and normal displacement of a material point, m; effective-tension
perturbation, N; tangent-angle perturbation, rad); out of the plane it is

    y = (zeta, sigma)

(out-of-plane displacement, m; out-of-plane component of the tension vector, N). With time
dependence ``exp(lambda t)`` the equations are ``dy/ds = A(s, lambda) y`` with

    A(s, lambda) = A0(s) + lambda A1(s) + lambda^2 A2(s).

This module evaluates ``A0, A1, A2`` from a :class:`Stations` table: the equilibrium
(tension, angle, curvature, tension gradient, stream, shear, loads, drag derivatives) at
``n`` stations along the cable, and the constants of the section each lies in
(:meth:`Equilibrium.constants_at`: the coefficients are piecewise constant in the
section's mass, added mass, weight, diameter, drag law and ``EA``). The stations are either
points of the dense equilibrium (:func:`stations_at`, for the integrated ODE) or the
segments of DeLaurier's TN 68 model (:func:`segment_stations`, constant coefficients per
segment). Where the coefficients jump (section joints, attachments: the junctions of
:mod:`cablebody.linear.junctions`) the transfers carry the state across by a matrix.

Everything is read from the case's line record (:func:`cablebody.line.line_of`), never
from the case's own sections, drag laws or stream.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, fields, replace
from functools import cached_property

import numpy as np

from ..errors import NotApplicableError
from ..line import Line, LineSection
from ..statics.result import StaticsResult
from .drag import DragDerivatives, drag_derivatives, equivalent_derivatives
from .errors import LinearInputError, LinearisationError
from .grounded import GroundedPart, grounded_part
from .junctions import SAME_POINT, Junction, junctions_of

#: Gauss-Legendre nodes and weights of the segments' means (those of
#: :meth:`StaticsResult.segments`).
_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(12)

__all__ = [
    "CableConstants",
    "Equilibrium",
    "Stations",
    "check_linearisable",
    "in_plane_matrices",
    "lateral_matrices",
    "segment_edges",
    "segment_stations",
    "stations_at",
]


@dataclass(frozen=True)
class CableConstants:
    """What the linear equations need of a section of the line and of the fluid (SI).

    One section's constants are floats (:attr:`Equilibrium.sections`); at stations along
    a composite line (:meth:`Equilibrium.constants_at`) each field but ``density`` is an
    array, shape (n,), of the values of the section each station lies in.

    Attributes
    ----------
    length : m
        The section's unstretched length.
    mass : kg/m
        Physical mass per unit length (tangential inertia).
    normal_mass : kg/m
        Mass plus added mass per unit length (normal inertia).
    added_mass : kg/m
        Added mass per unit length (for Breslin's rotating-stream term).
    weight : N/m
        Weight in the fluid ``w'`` (effective tension throughout, Breslin App. A).
    compliance : 1/N
        ``1/EA``; 0 for an inextensible cable (the equations stay regular).
    density, diameter : kg/m^3, m
    """

    length: float
    mass: float
    normal_mass: float
    added_mass: float
    weight: float
    compliance: float
    density: float
    diameter: float

    @classmethod
    def of(cls, section: LineSection, density: float) -> CableConstants:
        """The constants of one section of the line record, in a fluid of ``density``."""
        return cls(
            length=section.length,
            mass=section.mass_per_length,
            normal_mass=section.mass_per_length + section.added_mass_per_length,
            added_mass=section.added_mass_per_length,
            weight=section.weight_in_fluid,
            compliance=section.compliance,
            density=density,
            diameter=section.diameter,
        )

    @property
    def area(self):
        """Displacement area ``pi d^2 / 4``, m^2."""
        return math.pi * self.diameter**2 / 4


@dataclass(frozen=True)
class Stations:
    """The equilibrium at ``n`` stations, with the drag derivatives there.

    Attributes
    ----------
    arc_length : ndarray, shape (n,), m
        Where the station is (a segment's midpoint).
    length : ndarray, shape (n,), m
        A segment's length (0 for point stations).
    section : ndarray, shape (n,), int
        The section of the line each station lies in (0 at the bottom).
    tension, angle, curvature, tension_gradient : ndarray, shape (n,)
        ``T0`` (N), ``phi0`` (rad), ``dphi0/ds`` (1/m), ``dT0/ds`` (N/m).
    stream, shear : ndarray, shape (n,)
        Relative stream ``W`` along +x seen by the cable (m/s) and ``dW/dz`` (1/s).
    load_t, load_n : ndarray, shape (n,), N/m
        Equilibrium fluid load per stretched length, on the tangent and normal.
    drag : DragDerivatives
    """

    arc_length: np.ndarray
    length: np.ndarray
    section: np.ndarray
    tension: np.ndarray
    angle: np.ndarray
    curvature: np.ndarray
    tension_gradient: np.ndarray
    stream: np.ndarray
    shear: np.ndarray
    load_t: np.ndarray
    load_n: np.ndarray
    drag: DragDerivatives

    def __len__(self) -> int:
        return len(self.arc_length)

    def with_drag(self, drag: DragDerivatives) -> Stations:
        """The same stations with other drag derivatives."""
        return replace(self, drag=drag)

    def relative_velocity(self) -> tuple[np.ndarray, np.ndarray]:
        """Equilibrium relative velocity ``(v_t, v_n) = (W cos phi, -W sin phi)``, m/s."""
        return self.stream * np.cos(self.angle), -self.stream * np.sin(self.angle)


@dataclass(frozen=True)
class Equilibrium:
    """The statics result seen by the linear analysis: the line record, profile, stream
    and loads.

    Build with :meth:`from_statics`. Everything physical is read from the line record
    (:func:`cablebody.line.line_of`): the sections' properties and drag laws, the
    attachments, the relative stream. ``wall_tension`` selects Breslin's Table 1 form:
    the wall tension ``T_e - rho g A (z_s - z)`` takes the place of the effective tension
    as the string tension (his computations, which drop the static-pressure curvature
    terms that his Table 2 restores); the default, the effective tension, is Table 2's
    physics and is consistent with the statics.

    Attributes
    ----------
    result : StaticsResult
    sections : tuple of CableConstants
        One per section of the line, bottom to top.
    wall_tension : bool
    """

    result: StaticsResult
    sections: tuple[CableConstants, ...]
    wall_tension: bool = False
    grounded: GroundedPart | None = None

    @classmethod
    def from_statics(cls, result: StaticsResult, wall_tension: bool = False) -> Equilibrium:
        """The equilibrium of ``result`` for the linear analysis; a line resting on the
        seabed has its :attr:`grounded` part (:mod:`cablebody.linear.grounded`), and the
        linear equations hold on its suspended part, from :attr:`start` up.

        Raises
        ------
        NotApplicableError
            For a line the linearised cable does not model, known from the case
            (:func:`check_linearisable`), or a body resting on the seabed.
        LinearisationNotApplicable
            If the line leaves the seabed at an attachment, not tangentially.
        """
        line = result.line
        check_linearisable(line)
        sections = tuple(CableConstants.of(section, line.density) for section in line.sections)
        equilibrium = cls(result, sections, bool(wall_tension))
        if result.length_on_seabed > 0:
            above = stations_at(equilibrium, [result.length_on_seabed])
            part = grounded_part(result, above.curvature[0], above.tension_gradient[0])
            equilibrium = replace(equilibrium, grounded=part)
        return equilibrium

    @property
    def start(self) -> float:
        """Arc length where the suspended line begins, m: the touchdown, or 0 (the bottom
        end) for a line clear of the seabed."""
        return 0.0 if self.grounded is None else self.grounded.touchdown

    @property
    def line(self) -> Line:
        """The line record of the case (:class:`cablebody.line.Line`)."""
        return self.result.line

    @property
    def length(self) -> float:
        """Unstretched length of the line, m."""
        return self.line.length

    @property
    def constants(self) -> CableConstants:
        """The constants of a uniform line's one section.

        Raises
        ------
        LinearInputError
            For a line of several sections: use :attr:`sections` or :meth:`constants_at`.
        """
        if len(self.sections) != 1:
            raise LinearInputError(
                f"the line has {len(self.sections)} sections, each with its constants: "
                "use Equilibrium.sections or constants_at(section)"
            )
        return self.sections[0]

    def constants_at(self, section) -> CableConstants:
        """The constants at stations lying in sections ``section`` (int array, shape (n,)):
        arrays of each section's values (the one section's floats for a uniform line)."""
        if len(self.sections) == 1:
            return self.sections[0]
        index = np.asarray(section, int)
        values = {name: column[index] for name, column in self._columns.items()}
        return CableConstants(**values, density=self.sections[0].density)

    @cached_property
    def _columns(self) -> dict[str, np.ndarray]:
        """Each field of the sections' constants (but the fluid's density), by section."""
        return {
            f.name: np.array([getattr(c, f.name) for c in self.sections])
            for f in fields(CableConstants)
            if f.name != "density"
        }

    @cached_property
    def junctions(self) -> tuple[Junction, ...]:
        """The section joints and attachments inside the suspended line, bottom to top
        (:mod:`cablebody.linear.junctions`; those on the seabed belong to
        :attr:`grounded`)."""
        above = self.start + SAME_POINT * self.length
        return tuple(j for j in junctions_of(self) if self.grounded is None or j.at > above)

    def end_frame(self, at: str) -> tuple[float, float]:
        """The string tension (N) and angle (rad) of the equilibrium at an end (``"top"``
        or ``"bottom"``)."""
        line = self.line
        s_end, section = (line.length, len(line.sections) - 1) if at == "top" else (0.0, 0)
        _, z, tension, angle = self.result.at(s_end)[:, 0]
        return float(self.string_tension(tension, z, section)), float(angle)

    def string_tension(self, tension, z, section) -> np.ndarray:
        """The tension the linear equations use at height ``z`` in ``section`` (index,
        or array of indices): effective or wall, N."""
        tension = np.asarray(tension, float)
        if not self.wall_tension:
            return tension
        line = self.line
        area = self.constants_at(section).area
        return tension - line.density * line.gravity * area * (line.free_surface - np.asarray(z))

    def stream(self, z) -> tuple[np.ndarray, np.ndarray]:
        """Relative stream ``W(z)`` along +x (m/s) and its shear ``dW/dz`` (1/s)."""
        z = np.asarray(z, float)
        stream = self.line.stream
        return np.asarray(stream.along_x(z), float) + 0.0 * z, stream.shear(z)

    def loads(self, v_t, v_n, section) -> tuple[np.ndarray, np.ndarray]:
        """Equilibrium fluid load ``(f_t, f_n)`` per stretched length, N/m, at relative
        velocities ``(v_t, v_n)`` (m/s, arrays), each station with its section's drag law
        and diameter."""

        def load(k, where):
            law, c = self.line.sections[k].drag, self.sections[k]
            if law is None:
                return np.zeros(np.count_nonzero(where)), np.zeros(np.count_nonzero(where))
            f_t, f_n = law.loads(c.density, c.diameter, v_t[where], v_n[where])
            zero = 0.0 * v_t[where]
            return np.asarray(f_t, float) + zero, np.asarray(f_n, float) + zero

        return _by_section(section, v_t.shape, load)

    def drag_derivatives(self, v_t, v_n, section, how: str, amplitudes=None) -> DragDerivatives:
        """The drag derivatives at relative velocities ``(v_t, v_n)`` (m/s, arrays), each
        station with its section's drag law and diameter: ``how`` is ``"jacobian"`` or
        ``"breslin"`` (:func:`~cablebody.linear.drag.drag_derivatives`), or
        ``"equivalent"`` for the describing functions at ``amplitudes`` ``(a_t, a_n,
        a_b)`` (:func:`~cablebody.linear.drag.equivalent_derivatives`)."""

        def derivative(k, where):
            law, c = self.line.sections[k].drag, self.sections[k]
            if how == "equivalent":
                parts = (np.asarray(a)[where] for a in amplitudes)
                d = equivalent_derivatives(
                    law, c.density, c.diameter, v_t[where], v_n[where], *parts
                )
            else:
                d = drag_derivatives(law, how, c.density, c.diameter, v_t[where], v_n[where])
            return d.velocity, d.flow, d.velocity_secant, d.flow_secant

        return DragDerivatives(*_by_section(section, v_t.shape, derivative))

    def below(self, s, tension, angle, section, where):
        """``(tension, angle, section)`` at arc lengths ``s`` (effective tension, N; rad;
        index), replaced by the values just below a junction where ``where`` (bool array)
        is true and ``s`` lies on one (the profile gives those just above)."""
        tension, angle, section = (np.array(a) for a in (tension, angle, section))
        for junction in self.junctions:
            on = where & (np.abs(s - junction.at) <= SAME_POINT * self.length)
            tension[on], angle[on] = junction.tension_below, junction.angle_below
            section[on] = junction.section_below
        return tension, angle, section


def check_linearisable(line: Line) -> None:
    """Refuse a line the linearised cable does not model (known from the case alone).

    Raises
    ------
    NotApplicableError
        A non-planar problem (the linear analyses perturb a planar equilibrium), or a
        mid-line body with rigid-body data (a mid-line body enters as a point mass with
        its drag and lift; its rotations are not modelled).
    """
    if not line.planar:
        why = (
            "its relative stream (current or tow) is not along x"
            if not line.stream.planar
            else "its ends are not in one vertical x-z plane"
        )
        raise NotApplicableError(
            "the linear analyses need a planar equilibrium (the ends in one vertical x-z "
            f"plane and the relative stream along x): {why}, so it is three-dimensional"
        )
    for point in line.attachments:
        if point.body is not None and point.body.rigid is not None:
            raise NotApplicableError(
                f"attachment {point.name!r}: a mid-line body enters the linear analyses as a "
                "point mass with its drag and lift; its rigid-body data (inertia, attachment, "
                "axis_angle, derivatives) are not modelled: remove them"
            )


def _by_section(section, shape, compute) -> tuple[np.ndarray, ...]:
    """Per-station arrays, each section's stations filled by ``compute(k, where)`` (a tuple
    of arrays for the stations ``where`` of section ``k``)."""
    section = np.broadcast_to(np.asarray(section, int), shape)
    out = None
    for k in np.unique(section):
        where = section == k
        parts = compute(int(k), where)
        if out is None:
            out = [np.empty(shape + np.shape(part)[1:], float) for part in parts]
        for array, part in zip(out, parts, strict=True):
            array[where] = part
    return tuple(out)


def stations_at(equilibrium: Equilibrium, s, how: str = "jacobian", below=False) -> Stations:
    """The equilibrium at points ``s`` (m from the bottom), curvature and gradient exact.

    ``dT0/ds`` and ``dphi0/ds`` are those of the statics equations at the point
    (docs/theory/statics.md eq. 4.2), so the dense ODE uses the equilibrium itself. A
    point on a junction takes the values just above it, or just below where ``below``
    (bool, or array like ``s``) is true.
    """
    s = np.atleast_1d(np.asarray(s, float))
    _, z, tension, angle = equilibrium.result.at(s)
    section = equilibrium.line.section_index(s)
    if np.any(below) and equilibrium.junctions:
        where = np.broadcast_to(np.asarray(below, bool), s.shape)
        tension, angle, section = equilibrium.below(s, tension, angle, section, where)
    c = equilibrium.constants_at(section)
    stream, shear = equilibrium.stream(z)
    v_t, v_n = stream * np.cos(angle), -stream * np.sin(angle)
    f_t, f_n = equilibrium.loads(v_t, v_n, section)
    stretch = 1.0 + tension * c.compliance
    with np.errstate(divide="ignore", invalid="ignore"):
        curvature = (c.weight * np.cos(angle) - stretch * f_n) / tension
    return Stations(
        arc_length=s,
        length=np.zeros_like(s),
        section=section,
        tension=equilibrium.string_tension(tension, z, section),
        angle=angle,
        curvature=curvature,
        tension_gradient=c.weight * np.sin(angle) - stretch * f_t,
        stream=stream,
        shear=shear,
        load_t=f_t,
        load_n=f_n,
        drag=equilibrium.drag_derivatives(v_t, v_n, section, how),
    )


def segment_edges(line: Line, n: int, start: float = 0.0) -> np.ndarray:
    """Edges of about ``n`` segments (m) from ``start`` (the touchdown of a grounded line)
    to the top: ``n`` equal ones on a uniform line; on a line with junctions each piece
    between them cut into equal segments, their number in proportion to its length and
    at least one."""
    if int(n) != n or n < 1:
        raise LinearInputError(f"segments: n must be a positive integer, got {n!r}")
    inside = line.breaks[line.breaks > start + SAME_POINT * line.length]
    cuts = np.concatenate([[start], inside, [line.length]])
    if len(cuts) == 2:
        return np.linspace(start, line.length, int(n) + 1)
    span = line.length - start
    pieces = [
        np.linspace(a, b, max(1, round(n * (b - a) / span)) + 1)[:-1]
        for a, b in itertools.pairwise(cuts)
    ]
    return np.append(np.concatenate(pieces), line.length)


def segment_stations(equilibrium: Equilibrium, n: int, how: str = "jacobian") -> Stations:
    """DeLaurier's segments (TN 68): about ``n`` segments with constant coefficients
    (:func:`segment_edges`: ``n`` equal ones on a uniform line, the junctions at edges).

    Each segment has its length, its arc-length mean tension and angle (12-point
    Gauss-Legendre, as :meth:`StaticsResult.segments`), its tension gradient (change of
    tension over its length) and its mean curvature (change of angle over its length),
    with the values just below a junction at its top. The stream, shear, loads and drag
    derivatives are taken at the mean angle and the height of the segment's midpoint.
    """
    result = equilibrium.result
    edges = segment_edges(equilibrium.line, n, equilibrium.start)
    lower, upper = edges[:-1], edges[1:]
    half = 0.5 * (upper - lower)
    nodes = (lower + half)[:, None] + half[:, None] * _GAUSS_NODES[None, :]
    _, _, node_tension, node_angle = result.at(nodes.ravel())
    weights = 0.5 * _GAUSS_WEIGHTS
    mean_tension = (node_tension.reshape(len(lower), -1) * weights).sum(axis=1)
    angle = (node_angle.reshape(len(lower), -1) * weights).sum(axis=1)
    _, _, end_tension, end_angle = result.at(edges)
    section = equilibrium.line.section_index(edges)
    top = np.arange(len(edges)) > 0
    top_tension, top_angle, _ = equilibrium.below(edges, end_tension, end_angle, section, top)
    middle = lower + half
    z = result.at(middle)[1]
    section = equilibrium.line.section_index(middle)
    length = upper - lower
    stream, shear = equilibrium.stream(z)
    v_t, v_n = stream * np.cos(angle), -stream * np.sin(angle)
    f_t, f_n = equilibrium.loads(v_t, v_n, section)
    return Stations(
        arc_length=middle,
        length=length,
        section=section,
        tension=equilibrium.string_tension(mean_tension, z, section),
        angle=angle,
        curvature=(top_angle[1:] - end_angle[:-1]) / length,
        tension_gradient=(top_tension[1:] - end_tension[:-1]) / length,
        stream=stream,
        shear=shear,
        load_t=f_t,
        load_n=f_n,
        drag=equilibrium.drag_derivatives(v_t, v_n, section, how),
    )


def _check_tension(stations: Stations) -> None:
    if np.any(~(stations.tension > 0)):
        tension = np.where(np.isnan(stations.tension), -1.0, stations.tension)
        where = stations.arc_length[np.argmin(tension)]
        raise LinearisationError(
            f"the equilibrium tension is not positive at s = {where:.6g} m: the linearised "
            "cable equations are singular there (a free end must not be inside the span)"
        )


def in_plane_matrices(
    stations: Stations, constants: CableConstants, rotating_stream: bool = False
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``A0, A1, A2``, each shape (n, 4, 4), of the in-plane equations (physical units).

    ``constants`` are one section's (floats), or the stations' own
    (:meth:`Equilibrium.constants_at`, arrays of shape (n,)).

    Rows (docs/theory/linear_cable.md eqs 2.3-2.6; Breslin Table 1 with effective tension):

    * ``xi'    = phi0' eta + tau / EA``
    * ``eta'   = -phi0' xi + (1 + eps0) theta``
    * ``tau'   = m lambda^2 xi + (T0 phi0' + (1+eps0) f_n0) theta - (1+eps0) df_t - f_t0 tau/EA``
    * ``T0 theta' = m_n lambda^2 eta - (T0' + (1+eps0) f_t0) theta - phi0' tau
      - (1+eps0) df_n - f_n0 tau/EA [- m_a lambda dW_n]``

    ``df`` is the perturbed drag (velocity and stream parts, :mod:`cablebody.linear.drag`),
    ``dW_n`` the change of the stream's normal component (Breslin's rotating-stream
    added-mass term, eq. A21/A23, when ``rotating_stream``).
    """
    _check_tension(stations)
    c = constants
    n = len(stations)
    sin, cos = np.sin(stations.angle), np.cos(stations.angle)
    w, wz = stations.stream, stations.shear
    stretch = 1.0 + stations.tension * c.compliance
    inv_t = 1.0 / stations.tension
    # Stream part of the relative-velocity change, as rows acting on (xi, eta, tau, theta).
    depth_row = np.stack([sin, cos, 0 * sin, 0 * sin], axis=-1)  # delta z
    theta_row = np.zeros((n, 4))
    theta_row[:, 3] = 1.0
    flow_t = (wz * cos)[:, None] * depth_row - (w * sin)[:, None] * theta_row
    flow_n = -(wz * sin)[:, None] * depth_row - (w * cos)[:, None] * theta_row
    jf, jv = stations.drag.flow, stations.drag.velocity
    dft_flow = jf[:, 0, 0, None] * flow_t + jf[:, 0, 1, None] * flow_n
    dfn_flow = jf[:, 1, 0, None] * flow_t + jf[:, 1, 1, None] * flow_n
    a0 = np.zeros((n, 4, 4))
    a1 = np.zeros((n, 4, 4))
    a2 = np.zeros((n, 4, 4))
    a0[:, 0, 1] = stations.curvature
    a0[:, 0, 2] = c.compliance
    a0[:, 1, 0] = -stations.curvature
    a0[:, 1, 3] = stretch
    a0[:, 2, :] = -stretch[:, None] * dft_flow
    a0[:, 2, 3] += stations.tension * stations.curvature + stretch * stations.load_n
    a0[:, 2, 2] -= stations.load_t * c.compliance
    a0[:, 3, :] = -stretch[:, None] * dfn_flow
    a0[:, 3, 3] -= stations.tension_gradient + stretch * stations.load_t
    a0[:, 3, 2] -= stations.curvature + stations.load_n * c.compliance
    a0[:, 3, :] *= inv_t[:, None]
    # The element's own velocity -lambda (xi, eta) in the drag.
    a1[:, 2, 0] = stretch * jv[:, 0, 0]
    a1[:, 2, 1] = stretch * jv[:, 0, 1]
    a1[:, 3, 0] = stretch * jv[:, 1, 0] * inv_t
    a1[:, 3, 1] = stretch * jv[:, 1, 1] * inv_t
    if rotating_stream:
        a1[:, 3, :] -= (c.added_mass * inv_t)[:, None] * flow_n
    a2[:, 2, 0] = c.mass
    a2[:, 3, 1] = c.normal_mass * inv_t
    return a0, a1, a2


def lateral_matrices(
    stations: Stations, constants: CableConstants, rotating_stream: bool = False
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``A0, A1, A2``, each shape (n, 2, 2), of the out-of-plane equations (``constants``
    as :func:`in_plane_matrices`).

    * ``zeta'  = (1 + eps0) sigma / T0``
    * ``sigma' = (m_n lambda^2 + (1+eps0) S_v lambda) zeta
      - (1+eps0) (f_t0 - S_f W cos phi0) sigma / T0 [+ m_a lambda W cos phi0 sigma / T0]``

    ``S`` is the out-of-plane secant (``f_n / v_n``) of the drag; the ``f_t0`` term is the
    tangential load turning with the tangent, the ``S_f W cos phi0`` term the stream's
    normal component that the tilted element sees.
    """
    _check_tension(stations)
    c = constants
    n = len(stations)
    cos = np.cos(stations.angle)
    stretch = 1.0 + stations.tension * c.compliance
    inv_t = 1.0 / stations.tension
    a0 = np.zeros((n, 2, 2))
    a1 = np.zeros((n, 2, 2))
    a2 = np.zeros((n, 2, 2))
    a0[:, 0, 1] = stretch * inv_t
    a0[:, 1, 1] = (
        -stretch * (stations.load_t - stations.drag.flow_secant * stations.stream * cos) * inv_t
    )
    a1[:, 1, 0] = stretch * stations.drag.velocity_secant
    if rotating_stream:
        a1[:, 1, 1] = c.added_mass * stations.stream * cos * inv_t
    a2[:, 1, 0] = c.normal_mass
    return a0, a1, a2
