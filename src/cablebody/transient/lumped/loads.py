"""External loads of the lumped line and their derivatives: fluid drag on the elements,
point loads at nodes, seabed contact and friction (docs/theory/transient_lumped.md,
section 2).

Each function returns the force and its Jacobians so that the implicit step's Newton
matrix is exact (up to the terms named in the theory note as left out).
"""

from __future__ import annotations

import math

import numpy as np

from ...bodies import Body
from ...loads import DragLaw
from .model import NodeLoad

__all__ = ["body_force", "fluid_load", "point_force", "point_jacobian", "seabed_load"]

_EYE = np.eye(3)
_UP = np.array([0.0, 0.0, 1.0])


def _outer(a, b):
    return a[:, :, None] * b[:, None, :]


def fluid_load(
    law: DragLaw, density: float, diameter: float, stream, tangent, derivatives: bool = True
):
    """Fluid load per stretched length on elements, and its derivatives.

    The relative velocity ``U`` is resolved on the element, ``v_t = U . t`` and
    ``v_n = |U - v_t t|`` along ``n = (U - v_t t) / v_n``; the law gives ``(f_t, f_n)`` and
    the load is ``f = f_t t + f_n n`` (as in the statics, docs/architecture.md).

    Parameters
    ----------
    law : DragLaw
    density, diameter : float
        kg/m^3, m.
    stream : ndarray, shape (k, 3)
        Velocity of the fluid relative to each element, m/s.
    tangent : ndarray, shape (k, 3)
        Unit tangents.
    derivatives : bool
        Return the derivatives too (else they are None).

    Returns
    -------
    load : ndarray, shape (k, 3), N/m
    d_stream : ndarray, shape (k, 3, 3), N s/m^2
        ``df/dU``.
    d_tangent : ndarray, shape (k, 3, 3), N/m
        ``df/dt`` (only its action on changes of ``t`` normal to ``t`` matters).
    """
    v_t = np.einsum("ki,ki->k", stream, tangent)
    normal_part = stream - v_t[:, None] * tangent
    v_n = np.sqrt(np.einsum("ki,ki->k", normal_part, normal_part))
    normal = normal_part / np.where(v_n > 0, v_n, 1.0)[:, None]
    f_t, f_n = (np.asarray(f, float)[..., None] for f in law.loads(density, diameter, v_t, v_n))
    load = f_t * tangent + f_n * normal
    if not derivatives:
        return load, None, None
    secant = np.asarray(law.normal_secant(density, diameter, v_t, v_n), float)[..., None]
    a_tt, a_tn, a_nt, a_nn = (
        np.asarray(j, float)[..., None] for j in law.jacobian(density, diameter, v_t, v_n)
    )
    # df/dU = t (a_tt t + a_tn n)^T + n (a_nt t + a_nn n)^T + s (I - t t^T - n n^T)
    d_stream = _outer(tangent, (a_tt - secant) * tangent + a_tn * normal) + _outer(
        normal, a_nt * tangent + (a_nn - secant) * normal
    )
    d_stream += secant[..., None] * _EYE
    # df/dt = t (a_tt U - a_tn v_t n)^T + f_t I + n (a_nt U - a_nn v_t n)^T - s t U^T
    #         - s v_t (I - n n^T)
    vt = v_t[:, None]
    d_tangent = _outer(tangent, (a_tt - secant) * stream - (a_tn * vt) * normal) + _outer(
        normal, a_nt * stream + ((secant - a_nn) * vt) * normal
    )
    d_tangent += (f_t - secant * vt)[..., None] * _EYE
    return load, d_stream, d_tangent


def body_force(body: Body, density: float, gravity: float, stream) -> np.ndarray:
    """A body's force in a relative stream of any direction, N: its drag along the stream,
    at the stream's speed (:meth:`Body.force`), and its lift, buoyancy and weight vertical.
    For a horizontal stream this is :func:`cablebody.line.body_force` of the statics."""
    speed = math.sqrt(float(stream @ stream))
    along, up = body.force(density, gravity, speed)
    if speed == 0.0:
        return np.array([0.0, 0.0, up])
    return along * np.asarray(stream) / speed + up * _UP


def point_force(load: NodeLoad, density: float, gravity: float, stream) -> np.ndarray:
    """External force on a point load in the relative stream ``stream`` (3,), N."""
    if load.body is not None:
        return body_force(load.body, density, gravity, stream)
    return load.attachment.force(density, gravity, stream)


def point_jacobian(load: NodeLoad, density: float, gravity: float, stream) -> np.ndarray:
    """``dF/dU`` of :func:`point_force`, (3, 3), N s/m, by central differences.

    A point load is a few nodes at most, and a body's law (fixed forces, coefficients)
    has no derivative of its own; the step ``1e-6 (1 + |U|)`` m/s is far below any
    velocity scale of the motion and far above round-off.
    """
    step = 1e-6 * (1.0 + math.sqrt(float(stream @ stream)))
    columns = [
        point_force(load, density, gravity, stream + step * e)
        - point_force(load, density, gravity, stream - step * e)
        for e in _EYE
    ]
    return np.array(columns).T / (2 * step)


def seabed_load(
    height: float,
    stiffness: float,
    damping: float,
    friction: np.ndarray,
    lateral_ratio: float,
    slip: float,
    area: np.ndarray,
    axis: np.ndarray,
    position: np.ndarray,
    velocity: np.ndarray,
):
    """Contact and friction of the seabed on the nodes, and their derivatives.

    A node below the seabed height by ``delta`` is pushed up by
    ``N = max(0, (k delta - c v_z) A)`` (``A`` its contact area, length times diameter).
    Coulomb friction ``mu N`` opposes the slip along the line's horizontal axis and, with
    ``lateral_ratio mu N``, across it, each regularised as ``v / sqrt(v^2 + slip^2)``.

    Parameters
    ----------
    height, stiffness, damping : float
        Seabed height (m), ``k`` (Pa/m), ``c`` (Pa s/m).
    friction : ndarray, shape (m,)
        Axial Coulomb coefficient at each node.
    lateral_ratio, slip : float
        Lateral over axial coefficient; regularising slip velocity, m/s.
    area : ndarray, shape (m,), m^2
    axis : ndarray, shape (m, 3)
        Unit horizontal direction of the line at each node.
    position, velocity : ndarray, shape (m, 3)

    Returns
    -------
    force : ndarray, shape (m, 3), N
    d_position, d_velocity : ndarray, shape (m, 3, 3)
    """
    m = len(area)
    force = np.zeros((m, 3))
    d_position = np.zeros((m, 3, 3))
    d_velocity = np.zeros((m, 3, 3))
    depth = height - position[:, 2]
    normal = (stiffness * depth - damping * velocity[:, 2]) * area
    touching = (depth > 0) & (normal > 0)
    if not touching.any():
        return force, d_position, d_velocity
    normal = np.where(touching, normal, 0.0)
    dn_dz = np.where(touching, -stiffness * area, 0.0)
    dn_dvz = np.where(touching, -damping * area, 0.0)
    horizontal = velocity * np.array([1.0, 1.0, 0.0])
    along = np.einsum("ki,ki->k", horizontal, axis)
    across = horizontal - along[:, None] * axis
    root_along = np.sqrt(along**2 + slip**2)
    root_across = np.sqrt(np.einsum("ki,ki->k", across, across) + slip**2)
    mu_along, mu_across = friction, lateral_ratio * friction
    # friction per unit normal force
    unit = (
        -(mu_along * along / root_along)[:, None] * axis
        - (mu_across / root_across)[:, None] * across
    )
    force[:, 2] = normal
    force += normal[:, None] * unit
    flat = np.diag([1.0, 1.0, 0.0])
    across_projector = flat - _outer(axis, axis)
    d_unit = -(mu_along * slip**2 / root_along**3)[:, None, None] * _outer(axis, axis) - (
        mu_across / root_across
    )[:, None, None] * (across_projector - _outer(across, across) / root_across[:, None, None] ** 2)
    d_velocity += normal[:, None, None] * d_unit
    push = unit + _UP
    d_position[:, :, 2] += push * dn_dz[:, None]
    d_velocity[:, :, 2] += push * dn_dvz[:, None]
    return force, d_position, d_velocity
