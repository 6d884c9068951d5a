"""The linked-element towed cable: n pinned rigid links, loads lumped at the pins.

This is the *problem* of the transient, discretised: what moves, what pushes it, and the
right-hand side of the ODE in the element angles. The derivation, with Vaz & Patel's
equation numbers, is in ``docs/theory/transient.md``; the symbols below follow it.

Numbering (internal, as Vaz & Patel): elements ``e = 0 .. n-1`` from the towing point
down, element ``e`` joins node ``e`` (above) to node ``e + 1`` (below); node 0 is the
towing point, node ``n`` the free end (with the towed body, if any). The element angle
``phi_e`` is the statics one: the tangent pointing from the lower node to the upper node,
from +x, so a towed cable has ``0 < phi < pi/2``. Results handed to users are re-ordered
from the bottom up (:mod:`cablebody.transient.result`).

Every array function takes angles of shape ``(n, k)``: ``k`` independent states at once
(the stiff integrators' finite-difference Jacobian, or all the output times).

Vectors of the vertical plane are complex numbers ``x + i z`` (theory section 5): the
tangent is ``exp(i phi)``, the normal ``i exp(i phi)``, a dot product ``Re(conj(a) b)``,
and a lumped mass matrix ``m I + a n n^T`` acts as ``z -> p z + q conj(z)``. This halves
the number of array operations per right-hand side, which is what its cost is for the
few tens of elements a towed cable needs.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

from ..errors import NotApplicableError
from ..line import line_of
from ..loads import DragLaw
from ..speed_profiles import SpeedProfile
from .errors import TransientError
from .tridiagonal import solve_link_tensions

if TYPE_CHECKING:
    from ..case import Case

__all__ = ["ChainDynamics", "LinkedElementModel"]


class ChainDynamics(NamedTuple):
    """Everything the model knows at one instant, for ``k`` states (columns).

    Attributes
    ----------
    angular_acceleration : ndarray, shape (n, k), rad/s^2
    tension : ndarray, shape (n, k), N
        Effective tension of each link (the element's mid-length tension).
    x, z : ndarray, shape (n + 1, k), m
        Node positions in the ship frame, node 0 the towing point.
    velocity_x, velocity_z : ndarray, shape (n + 1, k), m/s
        Node velocities in the earth frame.
    top_force_x, top_force_z : ndarray, shape (k,), N
        Pull of the towing point on the cable: the top tension vector, pointing along the
        top of the cable (positive ``x`` and ``z`` for a towed cable).
    """

    angular_acceleration: np.ndarray
    tension: np.ndarray
    x: np.ndarray | None = None
    z: np.ndarray | None = None
    velocity_x: np.ndarray | None = None
    velocity_z: np.ndarray | None = None
    top_force_x: np.ndarray | None = None
    top_force_z: np.ndarray | None = None


def _pair_sum(values: np.ndarray) -> np.ndarray:
    """At each node 1..n: its element above plus the element below (none below node n)."""
    out = values.copy()
    out[:-1] += values[1:]
    return out


@dataclass(frozen=True, eq=False)
class LinkedElementModel:
    """A towed cable of ``n`` equal rigid links with lumped masses and loads (SI inside).

    Build it with :meth:`from_case`.

    Attributes
    ----------
    element_length : float
        ``l = L / n``, m.
    half_mass, half_added_mass : float
        ``mu l / 2`` and ``mu_a l / 2``, kg: what each element puts on each of its nodes
        (the added mass acting along the element's normal only).
    node_mass : ndarray, shape (n, 1)
        Isotropic part of the mass at nodes 1..n, kg: ``mu l`` (``mu l / 2`` at the free
        end) plus half of each adjacent element's added mass, plus the body's mass and
        added mass at node n (the ``p`` of the theory, section 5).
    """

    case: Case
    profile: SpeedProfile
    elements: int
    element_length: float
    half_mass: float
    half_added_mass: float
    node_mass: np.ndarray
    weight_per_length: float  # N/m, weight in the fluid w'
    density: float
    diameter: float
    drag: DragLaw | None
    top: complex  # towing point in the ship frame, x + i z
    uniform_current: float | None  # m/s, or None for a depth profile
    body_mass: float
    body_added_mass: float
    body_net_lift: float  # N, buoyancy - weight of the body (up positive)

    @classmethod
    def from_case(cls, case: Case, elements: int) -> LinkedElementModel:
        """Discretise a towed case's cable into ``elements`` equal links.

        Reads the case's SI record (:func:`cablebody.line.line_of`). The model is the
        planar, inextensible, uniform towed cable of Vaz & Patel: a composite line, an
        attachment or a stream out of the x-z plane is refused: ``method = "lumped"`` runs
        those (:mod:`cablebody.transient.lumped`).
        """
        if case.tow is None:
            raise NotApplicableError(
                "the linked-element model is for towed cases: use method = 'lumped' (or 'auto') "
                "for a tethered or two-point line"
            )
        line = line_of(case)
        if not line.is_uniform:
            raise NotApplicableError(
                "the linked-element model is for a uniform towed cable: this line has "
                f"{len(line.sections)} section(s) and {len(line.attachments)} attachment(s); "
                "use method = 'lumped' (or 'auto')"
            )
        if not line.planar:
            raise NotApplicableError(
                "the linked-element model is for a tow in the vertical x-z plane: this case's "
                "stream or tow heading is not along x; use method = 'lumped' (or 'auto')"
            )
        section, body = line.sections[0], line.end_body
        gravity = line.gravity
        n = int(elements)
        length = section.length / n
        half_mass = 0.5 * section.mass_per_length * length
        half_added = 0.5 * section.added_mass_per_length * length
        body_mass = body_added = body_lift = 0.0
        if body is not None:
            body_mass = body.weight_in_air(gravity) / gravity
            body_added = body.added_mass or 0.0
            body_lift = body.buoyancy_force(line.density, gravity) - body.weight_in_air(gravity)
        node_mass = np.full((n, 1), 2 * half_mass + half_added)
        node_mass[-1] = half_mass + 0.5 * half_added + body_mass + body_added
        x_top, _, z_top = line.top
        return cls(
            case=case,
            profile=case.tow.speed_profile,
            elements=n,
            element_length=length,
            half_mass=half_mass,
            half_added_mass=half_added,
            node_mass=node_mass,
            weight_per_length=section.weight_in_fluid,
            density=line.density,
            diameter=section.diameter,
            drag=section.drag,
            top=complex(x_top, z_top),
            uniform_current=(float(line.stream.current(0.0)[0]) if line.stream.uniform else None),
            body_mass=body_mass,
            body_added_mass=body_added,
            body_net_lift=body_lift,
        )

    @property
    def cable_length(self) -> float:
        return self.element_length * self.elements

    # ------------------------------------------------------------------ loads
    def current_at(self, z):
        """Stream velocity along +x at height ``z`` (earth frame), m/s."""
        if self.uniform_current is not None:
            return self.uniform_current
        return line_of(self.case).stream.current(np.ravel(z))[:, 0].reshape(np.shape(z))

    def element_loads(self, tangent, mid_velocity, mid_z):
        """Drag plus weight in the fluid on each element, complex ``E_x + i E_z`` in N.

        Parameters
        ----------
        tangent : complex ndarray, shape (n, k)
            ``exp(i phi)`` of each element.
        mid_velocity : complex ndarray, shape (n, k)
            Velocity of each element's mid-point, earth frame, m/s (Vaz & Patel eq. 10).
        mid_z : ndarray, shape (n, k)
            Height of each element's mid-point, m (for a depth-varying current).

        The drag is that of the case's law at the mid-point relative velocity (eq. 6).
        """
        local = (self.current_at(mid_z) - mid_velocity) * tangent.conjugate()
        drag = self.drag
        if drag is None:
            return (-1j * self.element_length * self.weight_per_length) + 0.0 * tangent
        f_t, f_n = drag.loads(self.density, self.diameter, local.real, local.imag)
        return self.element_length * ((f_t + 1j * f_n) * tangent - 1j * self.weight_per_length)

    def body_force(self, z, velocity):
        """Fluid force plus weight in the fluid of the towed body, complex, N.

        Drag acts along the body's relative stream ``W`` (``1/2 rho C_D A |W| W``, or a fixed
        force along ``W``); coefficient lift acts across it, upwards for a horizontal stream,
        and a fixed lift upwards, as in the statics (:meth:`cablebody.bodies.Body.force`).
        """
        body = line_of(self.case).end_body
        if body is None:
            return 0.0 * velocity
        stream = self.current_at(z) - velocity
        speed = np.abs(stream)
        unit = np.divide(stream, speed, out=np.zeros_like(stream), where=speed > 0)
        area = body.reference_area or 0.0
        if body.drag_coefficient is not None:
            drag = 0.5 * self.density * body.drag_coefficient * area * speed**2
        else:
            drag = (body.drag or 0.0) + 0.0 * speed
        force = drag * unit + 1j * self.body_net_lift
        if body.lift_coefficient is not None:
            lift = 0.5 * self.density * body.lift_coefficient * area * speed**2
            force = force + 1j * lift * np.sign(stream.real) * unit
        elif body.lift is not None:
            force = force + 1j * body.lift
        return force

    # ------------------------------------------------------------------ dynamics
    def dynamics(self, t, angle: np.ndarray, rate: np.ndarray, full: bool = True):
        """Link tensions and angular accelerations (docs/theory/transient.md section 4-5).

        Parameters
        ----------
        t : float or ndarray, shape (k,)
            Time, s (sets the ship's speed and acceleration), one per column or shared.
        angle, rate : ndarray, shape (n, k)
            Element angles (rad) and their rates (rad/s).
        full : bool
            Also return positions, velocities and the top force (else only the
            accelerations and tensions, for the right-hand side).

        Returns
        -------
        ChainDynamics
        """
        speed = self.profile.speed(t)
        accel = self.profile.acceleration(t)
        length = self.element_length
        tangent = np.exp(1j * angle)
        swing = length * rate * tangent  # l omega t: i times it is a link's velocity jump
        drift = np.cumsum(swing, axis=0)
        mid_velocity = speed - 1j * (drift - 0.5 * swing)  # Vaz & Patel eq. 10
        if self.uniform_current is None or full or self.case.body is not None:
            nodes = self.top - np.cumsum(length * tangent, axis=0)
            mid_z = (nodes + 0.5 * length * tangent).imag
        else:
            nodes, mid_z = None, 0.0
        load = self.element_loads(tangent, mid_velocity, mid_z)
        force = 0.5 * _pair_sum(load)  # lumped loads at nodes 1..n
        if self.case.body is not None:
            force[-1] += self.body_force(nodes[-1].imag, speed - 1j * drift[-1])
        # Lumped mass at each node as z -> p z + q conj(z); its inverse (theory eq. T9).
        twist = -0.5 * self.half_added_mass * _pair_sum(tangent * tangent)  # q
        mass = self.node_mass  # p
        det = mass * mass - (twist * twist.conjugate()).real
        twist_bar = twist / det
        mass_bar = mass / det
        free = mass_bar * force - twist_bar * force.conjugate()  # B F
        pull_up = mass_bar * tangent - twist_bar * tangent.conjugate()  # B t_e at node e+1
        below = tangent[1:]
        pull_down = mass_bar[:-1] * below - twist_bar[:-1] * below.conjugate()  # B t_{e+1}
        # Inextensibility of each link: K T = r, K SPD tridiagonal (theory eq. T7).
        tangent_bar = tangent.conjugate()
        diagonal = (tangent_bar * pull_up).real
        diagonal[1:] += (below.conjugate() * pull_down).real
        off_diagonal = -(tangent_bar[:-1] * pull_down).real
        upper_free = np.empty_like(free)
        upper_free[0] = accel  # the towing point's acceleration
        upper_free[1:] = free[:-1]
        rhs = length * rate * rate + (tangent_bar * (upper_free - free)).real
        tension = solve_link_tensions(diagonal, off_diagonal, rhs)
        # Node accelerations a = B (T_above t_above - T_below t_below + F), then the angles.
        node_accel = tension * pull_up + free
        node_accel[:-1] -= tension[1:] * pull_down
        gap = -node_accel
        gap[0] += accel
        gap[1:] += node_accel[:-1]
        angular = (tangent_bar * gap).imag / length
        if not full:
            return ChainDynamics(angular, tension)
        # Pull of the ship on node 0: M_0 a_0 + T_0 t_0 - F_0 (node 0 carries half of e = 0).
        top_mass = self.half_mass + 0.5 * self.half_added_mass
        top = (
            top_mass * accel
            - 0.5 * self.half_added_mass * tangent[0] * tangent[0] * accel
            + tension[0] * tangent[0]
            - 0.5 * load[0]
        )
        k = angle.shape[1]
        positions = np.vstack([np.full((1, k), self.top), nodes])
        velocities = np.vstack([np.zeros((1, k)) + speed, speed - 1j * drift])
        return ChainDynamics(
            angular_acceleration=angular,
            tension=tension,
            x=positions.real,
            z=positions.imag,
            velocity_x=velocities.real,
            velocity_z=velocities.imag,
            top_force_x=top.real,
            top_force_z=top.imag,
        )

    def rhs(self, t: float, state: np.ndarray) -> np.ndarray:
        """``d/dt (angles, rates)``: the ODE solve_ivp integrates.

        Parameters
        ----------
        state : ndarray, shape (2 n,) or (2 n, k)
            Element angles (rad) then their rates (rad/s).
        """
        n = self.elements
        columns = state.reshape(2 * n, -1)
        rate = columns[n:]
        angular = self.dynamics(t, columns[:n], rate, full=False).angular_acceleration
        if not np.isfinite(angular).all():
            raise TransientError(self._non_finite(t, columns))
        return np.concatenate([rate, angular]).reshape(state.shape)

    def _non_finite(self, t: float, columns: np.ndarray) -> str:
        """Why the right-hand side is not finite, in the user's words."""
        speed, accel = self.profile.speed(t), self.profile.acceleration(t)
        if not (np.all(np.isfinite(speed)) and np.all(np.isfinite(accel))):
            return (
                f"the tow speed profile gives a non-finite speed ({speed}) or acceleration "
                f"({accel}) at t = {float(np.max(t)):.6g} s"
            )
        if not np.all(np.isfinite(columns)):
            return f"the state became non-finite at t = {float(np.max(t)):.6g} s"
        return (
            f"the equations of motion gave a non-finite acceleration at t = "
            f"{float(np.max(t)):.6g} s (the link tensions have no solution there)"
        )

    def min_tension(self, t: float, state: np.ndarray) -> float:
        """Smallest link tension, N (the slack watch)."""
        n = self.elements
        return float(self.dynamics(t, state[:n, None], state[n:, None], full=False).tension.min())

    def jacobian(self, t: float, state: np.ndarray) -> np.ndarray:
        """``d rhs / d state`` by forward differences in one vectorised call, shape (2n, 2n).

        The Jacobian is dense (every angle moves every node below it), so a banded form does
        not exist in these coordinates; the ``2 n`` perturbed states are evaluated together.
        """
        step = 1.5e-8 * np.maximum(1.0, np.abs(state))
        perturbed = state[:, None] + np.diag(step)
        both = self.rhs(t, np.hstack([state[:, None], perturbed]))
        return (both[:, 1:] - both[:, :1]) / step[None, :]

    def mechanical_energy(self, t: float, state: np.ndarray) -> np.ndarray:
        """Kinetic energy (with added mass) plus potential energy of the weight in the fluid.

        Conserved when there is no drag and the towing point is fixed; J, shape (k,).
        """
        n = self.elements
        columns = state.reshape(2 * n, -1)
        angle, rate = columns[:n], columns[n:]
        dyn = self.dynamics(t, angle, rate)
        c, s = np.cos(angle), np.sin(angle)
        vx, vz = dyn.velocity_x, dyn.velocity_z
        # Each element's halves ride on its two end nodes (mass, and added mass on its normal).
        upper_normal = -s * vx[:-1] + c * vz[:-1]
        lower_normal = -s * vx[1:] + c * vz[1:]
        kinetic = np.sum(
            0.5 * self.half_mass * (vx[:-1] ** 2 + vz[:-1] ** 2 + vx[1:] ** 2 + vz[1:] ** 2)
            + 0.5 * self.half_added_mass * (upper_normal**2 + lower_normal**2),
            axis=0,
        )
        kinetic += 0.5 * (self.body_mass + self.body_added_mass) * (vx[-1] ** 2 + vz[-1] ** 2)
        half_weight = 0.5 * self.weight_per_length * self.element_length
        potential = np.sum(half_weight * (dyn.z[:-1] + dyn.z[1:]), axis=0)
        potential -= self.body_net_lift * dyn.z[-1]
        return kinetic + potential
