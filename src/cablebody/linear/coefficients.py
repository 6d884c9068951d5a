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
``n`` stations along the cable. The stations are either points of the dense equilibrium
(:func:`stations_at`, for the integrated ODE) or the segments of DeLaurier's TN 68 model
(:func:`segment_stations`, constant coefficients per segment).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from ..statics.result import StaticsResult
from .drag import DragDerivatives, drag_derivatives
from .errors import LinearisationError, LinearisationNotApplicable

__all__ = [
    "CableConstants",
    "Equilibrium",
    "Stations",
    "in_plane_matrices",
    "lateral_matrices",
    "segment_stations",
    "stations_at",
]


@dataclass(frozen=True)
class CableConstants:
    """What the linear equations need of the cable and the fluid (SI).

    Attributes
    ----------
    length : m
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


@dataclass(frozen=True)
class Stations:
    """The equilibrium at ``n`` stations, with the drag derivatives there.

    Attributes
    ----------
    arc_length : ndarray, shape (n,), m
        Where the station is (a segment's midpoint).
    length : ndarray, shape (n,), m
        A segment's length (0 for point stations).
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
    """The statics result seen by the linear analysis: profile, stream and loads.

    Build with :meth:`from_statics`. ``wall_tension`` selects Breslin's Table 1 form: the
    wall tension ``T_e - rho g A (z_s - z)`` takes the place of the effective tension as
    the string tension (his computations, which drop the static-pressure curvature terms
    that his Table 2 restores); the default, the effective tension, is Table 2's physics
    and is consistent with the statics.
    """

    result: StaticsResult
    constants: CableConstants
    frame_speed: float
    wall_tension: bool = False

    def string_tension(self, tension, z) -> np.ndarray:
        """The tension the linear equations use at height ``z``: effective or wall, N."""
        tension = np.asarray(tension, float)
        if not self.wall_tension:
            return tension
        fluid = self.result.case.fluid
        area = self.result.case.cable.area
        return tension - fluid.density * fluid.gravity * area * (fluid.free_surface - np.asarray(z))

    @classmethod
    def from_statics(cls, result: StaticsResult, wall_tension: bool = False) -> Equilibrium:
        if result.length_on_seabed > 0:
            raise LinearisationNotApplicable(
                f"{result.length_on_seabed:.6g} m of the line rests on the seabed: the "
                "linear cable model covers fully suspended lines only"
            )
        case = result.case
        fluid = case.fluid
        props = case.cable.properties(fluid.density, fluid.gravity)
        tow = case.tow
        frame = float(getattr(tow, "initial_speed", tow.speed)) if tow is not None else 0.0
        constants = CableConstants(
            length=case.cable.length,
            mass=props.mass_per_length,
            normal_mass=props.mass_per_length + props.added_mass_per_length,
            added_mass=props.added_mass_per_length,
            weight=props.weight_in_fluid,
            compliance=props.compliance,
            density=fluid.density,
            diameter=case.cable.diameter,
        )
        return cls(result, constants, frame, bool(wall_tension))

    def stream(self, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Relative stream ``W(z)`` (m/s) and its shear ``dW/dz`` (1/s)."""
        fluid = self.result.case.fluid
        z = np.asarray(z, float)
        speed = np.asarray(fluid.current_at(z), float) + 0.0 * z - self.frame_speed
        if fluid.has_uniform_current:
            return speed, np.zeros_like(z)
        return speed, np.asarray(fluid.current.shear_at(z), float) + 0.0 * z

    def loads(self, z, angle) -> tuple[np.ndarray, np.ndarray]:
        """Equilibrium fluid load ``(f_t, f_n)`` per stretched length, N/m."""
        law = self.result.case.cable.drag
        w, _ = self.stream(z)
        if law is None:
            return np.zeros_like(w), np.zeros_like(w)
        c = self.constants
        f_t, f_n = law.loads(c.density, c.diameter, w * np.cos(angle), -w * np.sin(angle))
        return np.asarray(f_t, float) + 0.0 * w, np.asarray(f_n, float) + 0.0 * w

    def derivatives(self, z, angle, how: str) -> DragDerivatives:
        w, _ = self.stream(z)
        c = self.constants
        return drag_derivatives(
            self.result.case.cable.drag,
            how,
            c.density,
            c.diameter,
            w * np.cos(angle),
            -w * np.sin(angle),
        )


def stations_at(equilibrium: Equilibrium, s, how: str = "jacobian") -> Stations:
    """The equilibrium at points ``s`` (m from the bottom), curvature and gradient exact.

    ``dT0/ds`` and ``dphi0/ds`` are those of the statics equations at the point
    (docs/theory/statics.md eq. 4.2), so the dense ODE uses the equilibrium itself.
    """
    s = np.atleast_1d(np.asarray(s, float))
    _, z, tension, angle = equilibrium.result.at(s)
    c = equilibrium.constants
    stream, shear = equilibrium.stream(z)
    f_t, f_n = equilibrium.loads(z, angle)
    stretch = 1.0 + tension * c.compliance
    with np.errstate(divide="ignore", invalid="ignore"):
        curvature = (c.weight * np.cos(angle) - stretch * f_n) / tension
    return Stations(
        arc_length=s,
        length=np.zeros_like(s),
        tension=equilibrium.string_tension(tension, z),
        angle=angle,
        curvature=curvature,
        tension_gradient=c.weight * np.sin(angle) - stretch * f_t,
        stream=stream,
        shear=shear,
        load_t=f_t,
        load_n=f_n,
        drag=equilibrium.derivatives(z, angle, how),
    )


def segment_stations(equilibrium: Equilibrium, n: int, how: str = "jacobian") -> Stations:
    """DeLaurier's segments (TN 68): ``n`` equal segments with constant coefficients.

    Each segment has its length, mean tension, mean angle and tension gradient from
    :meth:`StaticsResult.segments`, and its mean curvature (angle change over length).
    The stream, shear, loads and drag derivatives are taken at the mean angle and the
    height of the segment's midpoint.
    """
    segments = equilibrium.result.segments(n)
    edges = np.append(segments.start, segments.start[-1] + segments.length[-1])
    end_angles = equilibrium.result.at(edges)[3]
    middle = segments.start + 0.5 * segments.length
    z = equilibrium.result.at(middle)[1]
    angle = segments.mean_angle
    stream, shear = equilibrium.stream(z)
    f_t, f_n = equilibrium.loads(z, angle)
    return Stations(
        arc_length=middle,
        length=segments.length,
        tension=equilibrium.string_tension(segments.mean_tension, z),
        angle=angle,
        curvature=np.diff(end_angles) / segments.length,
        tension_gradient=segments.tension_gradient,
        stream=stream,
        shear=shear,
        load_t=f_t,
        load_n=f_n,
        drag=equilibrium.derivatives(z, angle, how),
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
    """``A0, A1, A2``, each shape (n, 2, 2), of the out-of-plane equations.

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
