"""A body at a cable end, as far as the statics needs it: weight, buoyancy, drag and lift."""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field, model_validator

from ..units import Area, Force, Mass, Volume
from .rigid import RigidBody

__all__ = ["Body"]


class Body(BaseModel):
    """A towed or tethered body: the forces it puts on the cable end in a steady stream.

    Give the mass as ``mass`` or ``weight`` (in air), the buoyancy as ``buoyancy`` (a force)
    or ``volume`` (displaced, so that the buoyancy is ``rho g V``), and the fluid force either
    as fixed forces (``drag``, ``lift``) or as coefficients on ``reference_area``
    (``drag_coefficient``, ``lift_coefficient``), ``1/2 rho C A W^2`` with ``W`` the stream
    speed relative to the body at its height.

    Directions: drag acts along the relative stream; lift acts upwards (+z) when positive
    (a depressor has negative lift).

    ``added_mass`` (kg) is the fluid's added mass of the body, taken equal in every direction
    of the vertical plane; only the transient uses it (the statics has no accelerations).

    ``rigid`` (``[body.rigid]``): inertia, geometry and stability derivatives, for the
    stability analysis (:mod:`cablebody.bodies.rigid`).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    mass: Mass | None = Field(default=None, ge=0)
    weight: Force | None = Field(default=None, ge=0)
    buoyancy: Force | None = Field(default=None, ge=0)
    volume: Volume | None = Field(default=None, ge=0)
    drag: Force | None = Field(default=None, ge=0)
    lift: Force | None = None
    drag_coefficient: float | None = Field(default=None, ge=0, allow_inf_nan=False)
    lift_coefficient: float | None = Field(default=None, allow_inf_nan=False)
    reference_area: Area | None = Field(default=None, gt=0)
    added_mass: Mass | None = Field(default=None, ge=0)
    rigid: RigidBody | None = None

    @model_validator(mode="after")
    def _consistent(self):
        if self.mass is not None and self.weight is not None:
            raise ValueError("give the body's 'mass' or its 'weight', not both")
        if self.buoyancy is not None and self.volume is not None:
            raise ValueError("give the body's 'buoyancy' or its 'volume', not both")
        if self.drag is not None and self.drag_coefficient is not None:
            raise ValueError("give the body's 'drag' or its 'drag_coefficient', not both")
        if self.lift is not None and self.lift_coefficient is not None:
            raise ValueError("give the body's 'lift' or its 'lift_coefficient', not both")
        uses_area = self.drag_coefficient is not None or self.lift_coefficient is not None
        if uses_area and self.reference_area is None:
            raise ValueError("the body's force coefficients need a 'reference_area'")
        return self

    def weight_in_air(self, gravity: float) -> float:
        """Weight, N (0 if neither mass nor weight is given)."""
        if self.weight is not None:
            return self.weight
        return (self.mass or 0.0) * gravity

    def buoyancy_force(self, density: float, gravity: float) -> float:
        """Buoyancy, N."""
        if self.buoyancy is not None:
            return self.buoyancy
        return density * gravity * (self.volume or 0.0)

    def force(self, density: float, gravity: float, stream: float) -> tuple[float, float]:
        """Net external force on the body in the vertical plane, ``(F_x, F_z)`` in N.

        Parameters
        ----------
        stream : float
            Velocity of the fluid relative to the body along +x, m/s.
        """
        q_area = 0.5 * density * stream * abs(stream) * (self.reference_area or 0.0)
        q_lift = 0.5 * density * stream * stream * (self.reference_area or 0.0)
        if self.drag_coefficient is not None:
            drag_x = self.drag_coefficient * q_area
        else:
            drag_x = (self.drag or 0.0) * (1.0 if stream > 0 else -1.0 if stream < 0 else 0.0)
        lift = self.lift if self.lift is not None else (self.lift_coefficient or 0.0) * q_lift
        net_z = self.buoyancy_force(density, gravity) - self.weight_in_air(gravity) + lift
        return drag_x, net_z
