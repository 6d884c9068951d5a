r"""Where the linearised state jumps: section joints and attachments (linear_cable.md §5).

Inside a section the state ``(xi, eta, tau, theta)`` (or ``(zeta, sigma)``) obeys
``y' = A(s, lambda) y``; at a *junction* the coefficients jump and the state is carried
across by a matrix instead. Two facts fix it (DeLaurier CR-2021 §4.5: "the end conditions
on the two adjacent cable segments are found from the equations of motion of the
midcable body"):

* the displacement ``dr`` of the point is continuous;
* the perturbed force of the line on either side, ``f = d(T t) = tau t0 + T0 theta n0``,
  jumps by the attachment's linearised load (its equation of motion):
  ``f_above = f_below + K(lambda) dr``, with
  ``K(lambda) = lambda^2 M I + lambda J - J (dU/dz) e_z^T``.

``M`` is the attachment's mass plus its added mass, the same in x, y and z (a point
attachment's ``added_mass`` is isotropic, as a ``[body]``'s is); ``J = dF/dU`` (N s/m)
is the derivative of its fluid force with respect to the relative stream ``U``, whose
perturbation is ``-lambda dr`` (its own motion) plus ``(dU/dz) dz`` (a sheared current
seen at its new depth). Weight and buoyancy do not change. A plain joint has ``K = 0``.

The frames of the two sides differ where the equilibrium angle jumps (at an attachment),
so the jump matrix rotates ``(xi, eta)`` and ``(tau, T theta)`` from one frame to the
other. Everything is polynomial in ``lambda``: :func:`jump_polynomial` gives its three
coefficient matrices.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from ..line import PointLoad

if TYPE_CHECKING:
    from .coefficients import Equilibrium

__all__ = ["Junction", "attachment_load", "jump", "jump_polynomial", "junctions_of"]

#: Points of a line closer than this to a junction (relative to the line's length) are on it.
SAME_POINT = 1e-9


@dataclass(frozen=True)
class Junction:
    """A point inside the line where the linearised state jumps.

    Attributes
    ----------
    at : float
        Arc length from the bottom end, m.
    name : str
        ``"joint 0-1"`` or the attachment's name.
    height : float
        ``z`` of the point, m.
    section_below, section_above : int
        The sections on either side (equal at an attachment inside a section).
    tension_below, tension_above : float
        Effective tension just below and above, N.
    angle_below, angle_above : float
        Tangent angle just below and above, rad.
    string_below, string_above : float
        The tension the linear equations use on either side (effective, or wall with
        ``wall_tension``), N.
    load : ndarray, shape (3, 3, 3)
        ``K0, K1, K2`` of ``K(lambda)`` in global ``(x, y, z)``: N/m, N s/m, kg (zero
        at a plain joint).
    """

    at: float
    name: str
    height: float
    section_below: int
    section_above: int
    tension_below: float
    tension_above: float
    angle_below: float
    angle_above: float
    string_below: float
    string_above: float
    load: np.ndarray


def junctions_of(equilibrium: Equilibrium) -> tuple[Junction, ...]:
    """The junctions of the equilibrium's line, bottom to top (none for a uniform line).

    The value just above a junction is the statics profile's there; the one just below
    follows from the point's equilibrium ``T_b t_b = T_a t_a + F`` with ``F`` the
    attachment's external force at rest in the stream (:meth:`PointLoad.force`).
    """
    line, result = equilibrium.line, equilibrium.result
    points = {a.at: a for a in line.attachments}
    out = []
    for s in line.breaks:
        _, z, tension, angle = result.at(s)[:, 0]
        below, above = line.section_at(s, above=False).index, line.section_at(s).index
        point = points.get(float(s))
        stream = line.stream.velocity(z)
        if point is None:
            name = f"joint {below}-{above}"
            tension_below, angle_below = tension, angle
            load = np.zeros((3, 3, 3))
        else:
            name = point.name
            force = point.force(line.density, line.gravity, stream)
            pull_x = tension * math.cos(angle) + force[0]
            pull_z = tension * math.sin(angle) + force[2]
            tension_below, angle_below = math.hypot(pull_x, pull_z), math.atan2(pull_z, pull_x)
            shear = np.array([equilibrium.stream(z)[1], 0.0, 0.0])
            load = attachment_load(point, line.density, line.gravity, stream, shear)
        out.append(
            Junction(
                at=float(s),
                name=name,
                height=float(z),
                section_below=int(below),
                section_above=int(above),
                tension_below=float(tension_below),
                tension_above=float(tension),
                angle_below=float(angle_below),
                angle_above=float(angle),
                string_below=float(equilibrium.string_tension(tension_below, z, below)),
                string_above=float(equilibrium.string_tension(tension, z, above)),
                load=load,
            )
        )
    return tuple(out)


def attachment_load(
    point: PointLoad, density: float, gravity: float, stream: np.ndarray, shear: np.ndarray
) -> np.ndarray:
    """``K0, K1, K2`` (3, 3, 3) of an attachment's linearised load (module docstring).

    The fluid force is ``D(u) e + L(u) n``: drag ``D`` along the relative stream's
    direction ``e`` (``u = |U|``) and lift ``L`` across it in the vertical plane, upwards,
    both turning with the stream (a point or a body that faces the stream). A clump
    weight or float has ``D = rho C_d A u^2 / 2``, ``L = 0``; a body its own law
    (:meth:`Body.force`): a coefficient on ``rho u^2 / 2`` (``D' = 2 D / u``) or a fixed
    force (``D' = 0``). Then
    ``J = D' e e^T + (D/u)(I - e e^T) + L' e_z e^T - (L/u) e e_z^T``, zero in a fluid at
    rest relative to the point.

    Parameters
    ----------
    stream, shear : ndarray, shape (3,)
        Relative stream ``U`` (m/s, horizontal) at the point and its shear ``dU/dz`` (1/s).
    """
    load = np.zeros((3, 3, 3))
    load[2] = (point.mass + point.added_mass) * np.eye(3)
    speed = math.hypot(stream[0], stream[1])
    if speed == 0.0:
        return load
    drag, drag_rate, lift, lift_rate = _law(point, density, gravity, speed)
    e = np.asarray(stream, float) / speed
    up = np.array([0.0, 0.0, 1.0])
    along = np.outer(e, e)
    jacobian = (
        drag_rate * along
        + (drag / speed) * (np.eye(3) - along)
        + lift_rate * np.outer(up, e)
        - (lift / speed) * np.outer(e, up)
    )
    load[1] = jacobian
    load[0] = -np.outer(jacobian @ shear, up)
    return load


def _law(point: PointLoad, density: float, gravity: float, speed: float):
    """``(D, dD/du, L, dL/du)`` of the attachment's fluid force at relative speed ``u``."""
    body = point.body
    if body is None:
        drag = 0.5 * density * point.drag_area * speed * speed
        return drag, 2.0 * drag / speed, 0.0, 0.0
    drag, up = body.force(density, gravity, speed)
    lift = up - (body.buoyancy_force(density, gravity) - body.weight_in_air(gravity))
    drag_rate = 2.0 * drag / speed if body.drag_coefficient is not None else 0.0
    lift_rate = 2.0 * lift / speed if body.lift_coefficient is not None else 0.0
    return drag, drag_rate, lift, lift_rate


def jump_polynomial(junction: Junction, plane: str, upward: bool = True) -> np.ndarray:
    """``P0, P1, P2`` (3, k_state, k_state): the state across ``junction`` is
    ``(P0 + lambda P1 + lambda^2 P2) y``, from below to above (``upward``) or back.

    In the plane (``y = (xi, eta, tau, theta)``, each side in its own tangent-normal
    frame ``R = [t0 n0]``):

    * ``(xi, eta)_to = R_to^T R_from (xi, eta)_from`` (the displacement is continuous);
    * ``(tau, T theta)_to = R_to^T [R_from (tau, T theta)_from +- K R_from (xi, eta)_from]``
      (``+K`` upwards, ``-K`` downwards; ``K`` restricted to ``x, z``).

    Out of the plane (``y = (zeta, sigma)``): ``zeta`` is continuous and
    ``sigma_to = sigma_from +- K_yy zeta``.
    """
    sign = 1.0 if upward else -1.0
    load = sign * junction.load
    if plane == "lateral":
        out = np.zeros((3, 2, 2))
        out[0] = np.eye(2)
        out[:, 1, 0] += load[:, 1, 1]
        return out
    sides = [
        (junction.string_below, junction.angle_below),
        (junction.string_above, junction.angle_above),
    ]
    (t_from, phi_from), (t_to, phi_to) = sides if upward else sides[::-1]
    r_from, r_to = _rotation(phi_from), _rotation(phi_to)
    turn = r_to.T @ r_from
    force_row = np.diag([1.0, 1.0 / t_to]) @ r_to.T
    out = np.zeros((3, 4, 4))
    out[0, 0:2, 0:2] = turn
    out[0, 2:4, 2:4] = force_row @ r_from @ np.diag([1.0, t_from])
    for order in range(3):
        out[order, 2:4, 0:2] += force_row @ load[order][np.ix_([0, 2], [0, 2])] @ r_from
    return out


def jump(junction: Junction, lam: np.ndarray, plane: str, upward: bool = True) -> np.ndarray:
    """The jump matrix at growth rates ``lam`` (m,), shape (m, k_state, k_state), complex."""
    p0, p1, p2 = jump_polynomial(junction, plane, upward)
    lam = np.asarray(lam, complex)[:, None, None]
    return p0 + lam * p1 + lam * lam * p2


def _rotation(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s], [s, c]])
