"""A body at a cable end: weight, buoyancy, drag and lift (the statics), added mass (the
transient), and inertia, geometry and stability derivatives (the stability analysis)."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, PrivateAttr, ValidationError, model_validator

from ..units import Angle, Area, Force, Length, Mass, Volume
from .derivatives import StabilityDerivatives
from .rigid import Inertia, RigidBody

#: The fields of a body that only the stability analysis reads (:class:`RigidBody`).
RIGID_FIELDS = (
    "inertia",
    "attachment",
    "axis_angle",
    "buoyancy_centre",
    "span",
    "chord",
    "axes",
    "lengths",
    "derivatives",
)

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

    ``added_mass`` (kg) is the fluid's added mass of the body, taken equal in every
    direction: the transient adds it to the mass in the vertical plane, and the stability
    analysis to the mass in x, y and z (the statics has no accelerations). Acceleration
    derivatives of the forces (``C_X_udot``, ``C_Z_alphadot``, ``C_Y_betadot``, ...) carry
    added mass as well: give one or the other (the stability analysis warns when both are
    given, :class:`cablebody.stability.body.AddedMassWarning`).

    For the stability analysis the body is also a rigid body (:mod:`cablebody.bodies.rigid`
    explains each quantity): ``inertia`` (``{ xx, yy, zz, xz }`` about the mass centre),
    ``attachment`` (``R_a``), ``axis_angle``, ``buoyancy_centre`` (``R_B``), the reference
    ``span`` and ``chord``, the ``axes`` of the inertia and derivatives (``"wind"`` or
    ``"body"``), ``lengths`` (``"standard"`` or ``"span"``) and the nondimensional
    ``derivatives`` (a ``[body.derivatives]`` table, ``C_<force>_<variable>``). ``rigid`` is
    that rigid body, or None when ``inertia`` is not given.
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
    inertia: Inertia | None = None
    attachment: Length | None = Field(default=None, ge=0)
    axis_angle: Angle | None = None
    buoyancy_centre: Length = 0.0
    span: Length | None = Field(default=None, gt=0)
    chord: Length | None = Field(default=None, gt=0)
    axes: Literal["wind", "body"] = "wind"
    lengths: Literal["standard", "span"] = "standard"
    derivatives: StabilityDerivatives = StabilityDerivatives()
    _rigid: RigidBody | None = PrivateAttr(default=None)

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
        self._rigid = self._rigid_body()
        return self

    def _rigid_body(self) -> RigidBody | None:
        needed = {
            "inertia": self.inertia,
            "attachment": self.attachment,
            "axis_angle": self.axis_angle,
        }
        if all(value is None for value in needed.values()):
            if self.derivatives.nonzero():
                raise ValueError(
                    "the body's stability derivatives need its 'inertia', 'attachment' "
                    "and 'axis_angle' too"
                )
            return None
        missing = [name for name, value in needed.items() if value is None]
        if missing:
            raise ValueError(
                f"the body's stability data need {', '.join(repr(m) for m in missing)} too "
                "(inertia, attachment and axis_angle go together)"
            )
        try:
            return RigidBody(**{name: getattr(self, name) for name in RIGID_FIELDS})
        except ValidationError as error:
            raise ValueError(error.errors()[0]["msg"].removeprefix("Value error, ")) from None

    @property
    def rigid(self) -> RigidBody | None:
        """The body as a rigid body for the stability analysis (None without ``inertia``)."""
        return self._rigid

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
