r"""The body's linearised equations of motion about its equilibrium (DeLaurier CR-2021 ch. 2).

Everything is written in cablebody's fixed frame (x along the stream, y, z up), about the
mass centre, with the generalised coordinates

    q = (d_x, d_y, d_z, w_x, w_y, w_z)

(displacement of the mass centre, m, and small rotation vector, rad). With time
dependence ``exp(lambda t)`` the equations are

    B(lambda) q = G^T dF_c,      B(lambda) = lambda^2 B2 + lambda B1 + B0,

where ``dF_c`` is the perturbation of the cable's force on the body at the attachment
point, whose displacement is ``d_a = G q``, ``G = [I, -[r_a]x]``. ``B`` collects inertia,
the fluid force (stability derivatives rotated into the fixed frame), buoyancy and the
turning of the equilibrium forces with the body (docs/theory/stability.md section 3).
The problem separates (the body is symmetric about its x-z plane): the **longitudinal**
coordinates are ``(d_x, d_z, w_y)``, the **lateral** ``(d_y, w_x, w_z)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..bodies.axes import derivative_tensors, frame, inertia_tensor
from ..bodies.rigid import RigidBody
from ..case import Configuration
from ..statics.result import StaticsResult
from .errors import StabilityInputError
from .families import check_family

__all__ = [
    "FAMILY_SLOTS",
    "AddedMassWarning",
    "BodyEquations",
    "FamilyEquations",
    "cross",
    "linear_body",
]

#: The force derivatives with respect to translational accelerations: they carry the
#: body's added mass (``-M_a dv/dt``, bodies/derivatives.py), as ``[body] added_mass`` does.
_TRANSLATIONAL_ACCELERATION_DERIVATIVES = (
    "C_X_udot", "C_X_alphadot", "C_Z_udot", "C_Z_alphadot", "C_Y_betadot",
)  # fmt: skip


class AddedMassWarning(UserWarning):
    """``[body] added_mass`` and acceleration derivatives both given: counted twice."""


def _warn_if_added_mass_is_counted_twice(added: float, rigid: RigidBody) -> None:
    import warnings

    if added <= 0.0:
        return
    given = [name for name in _TRANSLATIONAL_ACCELERATION_DERIVATIVES
             if getattr(rigid.derivatives, name) != 0.0]  # fmt: skip
    if given:
        warnings.warn(
            f"[body] added_mass ({added:.6g} kg) is added to the mass in x, y and z, and the "
            f"derivatives {', '.join(given)} carry added mass too: it is counted twice; give "
            "one or the other",
            AddedMassWarning,
            stacklevel=2,
        )


#: The coordinates (indices into q) and cable-force components (indices into x, y, z) of
#: each of the two families (:data:`cablebody.stability.families.FAMILIES`).
FAMILY_SLOTS: dict[str, tuple[tuple[int, int, int], tuple[int, ...]]] = {
    "longitudinal": ((0, 2, 4), (0, 2)),
    "lateral": ((1, 3, 5), (1,)),
}

#: Names of the coordinates of each family, in order (for mode shapes and tables).
COORDINATE_NAMES = {
    "longitudinal": ("surge x", "heave z", "pitch (about y)"),
    "lateral": ("sway y", "roll (about x)", "yaw (about z)"),
}


def cross(vector) -> np.ndarray:
    """The matrix ``[v]x`` with ``[v]x w = v x w``."""
    x, y, z = vector
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


@dataclass(frozen=True)
class FamilyEquations:
    """One family's body equations: ``B(lambda) q = G^T dF_c`` on three coordinates.

    Attributes
    ----------
    name : {"longitudinal", "lateral"}
    coefficients : ndarray, shape (3, 3, 3)
        ``B0, B1, B2`` (N/m, N s/m, kg and the rotational counterparts).
    attachment : ndarray, shape (k, 3)
        ``G`` restricted to the family: attachment-point displacement components (x, z; or
        y) per coordinate.
    coordinates : tuple of str
    """

    name: str
    coefficients: np.ndarray
    attachment: np.ndarray
    coordinates: tuple[str, ...]

    def matrix(self, lam) -> np.ndarray:
        """``B(lambda)`` for an array of growth rates, shape (m, 3, 3), complex."""
        lam = np.atleast_1d(np.asarray(lam, complex))[:, None, None]
        b0, b1, b2 = self.coefficients
        return b0 + lam * b1 + lam * lam * b2


@dataclass(frozen=True)
class BodyEquations:
    """The body's linearised equations in the fixed frame, with the equilibrium they rest on.

    Attributes
    ----------
    coefficients : ndarray, shape (3, 6, 6)
        ``B0, B1, B2`` for ``q = (d, w)``.
    attachment_map : ndarray, shape (3, 6)
        ``G``: ``d_a = G q``.
    end : {"top", "bottom"}
        The cable end that carries the body.
    tension : float
        Cable tension at the body, N.
    tangent : ndarray, shape (3,)
        Cable tangent at the body (bottom to top).
    stream : float
        Relative stream ``W`` at the body along +x, m/s.
    span : float or None
        DeLaurier's reference length ``b``, m (for ``lambda b / (2U)``).
    mass : float
        Body mass (with its added mass), kg.
    cable_force : ndarray, shape (3,)
        Equilibrium force of the cable on the body, N.
    attachment_offset : ndarray, shape (3,)
        ``r_a``: attachment point from the mass centre, m.
    """

    coefficients: np.ndarray
    attachment_map: np.ndarray
    end: str
    tension: float
    tangent: np.ndarray
    stream: float
    span: float | None
    mass: float
    cable_force: np.ndarray
    attachment_offset: np.ndarray

    def family(self, name: str) -> FamilyEquations:
        """The equations of one family (``"longitudinal"`` or ``"lateral"``)."""
        coords, components = FAMILY_SLOTS[check_family(name)]
        index = np.ix_(range(3), coords, coords)
        return FamilyEquations(
            name,
            self.coefficients[index].copy(),
            self.attachment_map[np.ix_(components, coords)].copy(),
            COORDINATE_NAMES[name],
        )

    @property
    def speed(self) -> float:
        """``U = |W|``, the relative speed at the body, m/s."""
        return abs(self.stream)


def body_end(result: StaticsResult) -> str:
    """The end of the cable that carries the body: ``"top"`` (tethered) or ``"bottom"``."""
    configuration = result.line.configuration
    if configuration is Configuration.TETHERED:
        return "top"
    if configuration is Configuration.TOWED:
        return "bottom"
    raise StabilityInputError(
        "the stability analysis needs a towed ([tow]) or tethered ([tether]) body; "
        "a line between two fixed points ([ends]) has no body"
    )


def linear_body(result: StaticsResult) -> BodyEquations:
    """The body's linearised equations about the equilibrium ``result``.

    Raises
    ------
    StabilityError
        If the case has no body, no rigid-body data (``inertia``, ``attachment``,
        ``axis_angle``), no mass, or the derivatives need a reference area the body does
        not have.
    """
    line = result.line
    end = body_end(result)
    body = line.end_body
    if body is None:
        raise StabilityInputError("the stability analysis needs a [body] at the cable end")
    rigid: RigidBody | None = body.rigid
    if rigid is None:
        raise StabilityInputError(
            "the stability analysis needs the body's inertia, attachment point and "
            "stability derivatives: add inertia, attachment, axis_angle and a "
            "[body.derivatives] table to [body] (cablebody.bodies.rigid)"
        )
    density, gravity = line.density, line.gravity
    mass = body.weight_in_air(gravity) / gravity
    if not mass > 0:
        raise StabilityInputError(
            "the stability analysis needs the body's mass (body.mass or weight)"
        )
    s_end = line.length if end == "top" else 0.0
    _, z_end, tension, angle = result.at(s_end)[:, 0]
    tangent = np.array([math.cos(angle), 0.0, math.sin(angle)])
    cable_force = (-tension if end == "top" else tension) * tangent
    stream = float(line.stream.along_x(z_end))
    speed = abs(stream)

    axis = np.array([math.cos(rigid.axis_angle), 0.0, math.sin(rigid.axis_angle)])
    r_a = -rigid.attachment * axis
    r_b = rigid.buoyancy_centre * axis
    buoyancy = np.array([0.0, 0.0, body.buoyancy_force(density, gravity)])
    weight = np.array([0.0, 0.0, -mass * gravity])
    # Equilibrium (CR-2021 eq. 2.67): the fluid force and moment balance the rest.
    fluid_force = -(cable_force + buoyancy + weight)
    fluid_moment = -(np.cross(r_a, cable_force) + np.cross(r_b, buoyancy))

    axes = frame(rigid, stream)
    dims = _dimensional(rigid, density, speed, body.reference_area)
    rotate = {key: axes @ value @ axes.T for key, value in dims.items()}
    dv = np.vstack([rotate["F_v"], rotate["M_v"]])
    dw = np.vstack([rotate["F_w"], rotate["M_w"]])
    dvd = np.vstack([rotate["F_vdot"], rotate["M_vdot"]])
    dwd = np.vstack([rotate["F_wdot"], rotate["M_wdot"]])

    pick_d = np.hstack([np.eye(3), np.zeros((3, 3))])
    pick_w = np.hstack([np.zeros((3, 3)), np.eye(3)])
    # Velocity of the body relative to the fluid, fixed-frame components of its body-axis
    # perturbation: lambda d + [V0]x w with V0 = -W x (docs/theory/stability.md eq. 3.4).
    v_cross = cross([-stream, 0.0, 0.0]) @ pick_w
    turning = np.zeros((6, 6))
    turning[0:3, 3:6] = -cross(fluid_force)
    turning[3:6, 3:6] = (
        -cross(fluid_moment) + cross(buoyancy) @ cross(r_b) + cross(cable_force) @ cross(r_a)
    )
    load0 = dv @ v_cross + turning
    load1 = dv @ pick_d + dw @ pick_w + dvd @ v_cross
    load2 = dvd @ pick_d + dwd @ pick_w

    added = body.added_mass or 0.0
    _warn_if_added_mass_is_counted_twice(added, rigid)
    inertia = np.zeros((6, 6))
    inertia[0:3, 0:3] = (mass + added) * np.eye(3)
    inertia[3:6, 3:6] = axes @ inertia_tensor(rigid) @ axes.T
    coefficients = np.stack([-load0, -load1, inertia - load2])
    attachment_map = np.hstack([np.eye(3), -cross(r_a)])
    _check_separation(coefficients)
    return BodyEquations(
        coefficients=coefficients,
        attachment_map=attachment_map,
        end=end,
        tension=float(tension),
        tangent=tangent,
        stream=stream,
        span=rigid.span,
        mass=mass + added,
        cable_force=cable_force,
        attachment_offset=r_a,
    )


def _dimensional(rigid: RigidBody, density, speed, area) -> dict[str, np.ndarray]:
    """The derivatives in SI, in the derivatives' own axes (docs/theory/stability.md 3.3)."""
    tensors = derivative_tensors(rigid.derivatives)
    if any(np.any(value != 0) for value in tensors.values()) and area is None:
        raise StabilityInputError("the body's stability derivatives need its 'reference_area' (S)")
    area = area or 0.0
    span = rigid.span or 0.0
    longitudinal = rigid.reference_length("longitudinal")
    longitudinal = 0.0 if math.isnan(longitudinal) else longitudinal
    # Length of each velocity / rate column and of each moment row: index 1 (v, q, m) is
    # lateral for velocities but longitudinal for rates and moments.
    velocity_length = np.array([longitudinal, span, longitudinal])
    rate_length = np.array([span, longitudinal, span])
    moment_length = np.array([span, longitudinal, span])[:, None]
    rho_s = density * area
    return {
        "F_v": 0.5 * rho_s * speed * tensors["F_v"],
        "M_v": 0.5 * rho_s * speed * moment_length * tensors["M_v"],
        "F_w": 0.25 * rho_s * speed * rate_length * tensors["F_w"],
        "M_w": 0.25 * rho_s * speed * moment_length * rate_length * tensors["M_w"],
        "F_vdot": 0.25 * rho_s * velocity_length * tensors["F_vdot"],
        "M_vdot": 0.25 * rho_s * moment_length * velocity_length * tensors["M_vdot"],
        "F_wdot": 0.125 * rho_s * rate_length**2 * tensors["F_wdot"],
        "M_wdot": 0.125 * rho_s * moment_length * rate_length**2 * tensors["M_wdot"],
    }


def _check_separation(coefficients: np.ndarray) -> None:
    long, lat = FAMILY_SLOTS["longitudinal"][0], FAMILY_SLOTS["lateral"][0]
    coupling = np.max(np.abs(coefficients[np.ix_(range(3), long, lat)]))
    coupling = max(coupling, np.max(np.abs(coefficients[np.ix_(range(3), lat, long)])))
    scale = np.max(np.abs(coefficients)) or 1.0
    if coupling > 1e-12 * scale:  # a defect, not a user error: the frames keep y apart
        raise AssertionError("the longitudinal and lateral body equations do not separate")
