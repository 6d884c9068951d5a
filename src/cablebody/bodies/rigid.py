r"""The body as a rigid body, for the stability analysis (DeLaurier CR-2021 chapter 2).

The statics sees a body as a point carrying weight, buoyancy, drag and lift
(:class:`~cablebody.bodies.Body`); the stability analysis also needs its inertia, where the
cable and the buoyancy act on it, how it is oriented, and how the fluid force changes when
it moves: the rigid-body keys of a case file's ``[body]`` and its ``[body.derivatives]``
table (:class:`~cablebody.bodies.Body` holds them and builds this model).

Geometry (DeLaurier's model, CR-2021 section 2.1): the body is symmetric about its x-z
plane; the cable is pinned at the *attachment point*, a distance ``attachment`` (``R_a``)
from the mass centre; the *reference axis* ``n1`` runs from the attachment point through
the mass centre; the centre of buoyancy lies on that axis at ``buoyancy_centre`` (``R_B``)
from the mass centre, positive beyond it (away from the attachment point). In equilibrium
``n1`` makes ``axis_angle`` with the +x axis, counted towards +z like the cable angle
``phi`` (DeLaurier's ``theta_0`` is ``-axis_angle`` when the stream runs along +x).

Two sets of axes can carry the inertia and the derivatives (``axes``):

``"wind"``
    Standard aircraft stability axes: x forward, into the relative wind; z down; y to the
    right (``y = z x x``). The usual source of estimated derivatives (Etkin, DATCOM).
``"body"``
    DeLaurier's body axes ``n1, n2, n3`` (CR-2021 Fig. 5): ``n1`` the reference axis,
    ``n2`` horizontal and normal to the stream (``e2 = e3 x e1`` with ``e1`` along the
    relative stream and ``e3`` up), ``n3 = n1 x n2``.

:func:`cablebody.bodies.axes.wind_to_body` converts the one set into the other (CR-2021
Appendix).

Example (a case file)::

    [body]
    mass = "0.02 slug"
    inertia = { xx = "2.57e-2 slug*ft^2", yy = "2.99e-2 slug*ft^2",
                zz = "5.50e-2 slug*ft^2", xz = "-0.177e-2 slug*ft^2" }
    attachment = "1.09 ft"
    axis_angle = "0.55 rad"
    span = "49 in"
    chord = "10.15 in"

    [body.derivatives]
    C_Z_alpha = -4.2
    C_m_q = -17.1
    C_Y_beta = -0.75
"""

from __future__ import annotations

import math
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from ..units import Angle, Length, MomentOfInertia
from .derivatives import LATERAL_VARIABLES, StabilityDerivatives

__all__ = ["Inertia", "RigidBody"]

_MODEL = ConfigDict(extra="forbid", frozen=True)


class Inertia(BaseModel):
    """Moments and product of inertia about the mass centre, in the body's ``axes``.

    ``xz`` is the product ``int x z dm``, entering the inertia tensor as ``-I_xz``
    (Etkin's convention, as DeLaurier's eqs 2.4-2.6).
    """

    model_config = _MODEL

    xx: MomentOfInertia = Field(gt=0)
    yy: MomentOfInertia = Field(gt=0)
    zz: MomentOfInertia = Field(gt=0)
    xz: MomentOfInertia = 0.0

    @model_validator(mode="after")
    def _physical(self):
        if self.xx * self.zz <= self.xz**2:
            raise ValueError(
                f"the inertia tensor is not positive definite (xx zz = {self.xx * self.zz:.6g}"
                f" <= xz^2 = {self.xz**2:.6g})"
            )
        # A rigid body's principal moments obey the triangle inequality (A + B >= C).
        mean = 0.5 * (self.xx + self.zz)
        half = math.hypot(0.5 * (self.xx - self.zz), self.xz)
        principal = sorted((mean - half, self.yy, mean + half))
        if principal[0] + principal[1] < principal[2] * (1 - 1e-2):
            raise ValueError(
                "the moments of inertia break the triangle inequality of a rigid body "
                f"(principal values {', '.join(f'{p:.6g}' for p in principal)}): check the "
                "axes and units"
            )
        return self


class RigidBody(BaseModel):
    """Inertia, geometry and stability derivatives of a towed or tethered body.

    Parameters
    ----------
    inertia : Inertia
        About the mass centre, in ``axes`` (kg m^2, or any units of moment of inertia).
    attachment : m
        ``R_a``: distance from the mass centre to the cable's attachment point.
    axis_angle : rad
        Equilibrium angle of the reference axis (attachment point -> mass centre) from +x,
        positive towards +z.
    buoyancy_centre : m
        ``R_B``: position of the centre of buoyancy on the reference axis, from the mass
        centre, positive away from the attachment point (0 unless given).
    span, chord : m, optional
        Reference lengths ``b`` and ``c`` of the derivatives (the span also makes
        DeLaurier's ``lambda b / (2U)``).
    axes : {"wind", "body"}
        Axes of ``inertia`` and ``derivatives`` (module docstring).
    lengths : {"standard", "span"}
        ``standard``: longitudinal derivatives on the chord, lateral on the span (Etkin);
        ``span``: all on the span (DeLaurier CR-2021 eqs 2.44-2.51).
    derivatives : StabilityDerivatives
        Nondimensional, ``C_<force>_<variable>``, 0 unless given.
    """

    model_config = _MODEL

    inertia: Inertia
    attachment: Length = Field(ge=0)
    axis_angle: Angle
    buoyancy_centre: Length = 0.0
    span: Length | None = Field(default=None, gt=0)
    chord: Length | None = Field(default=None, gt=0)
    axes: Literal["wind", "body"] = "wind"
    lengths: Literal["standard", "span"] = "standard"
    derivatives: StabilityDerivatives = StabilityDerivatives()

    @model_validator(mode="after")
    def _reference_lengths(self):
        given = self.derivatives.nonzero()
        if abs(self.axis_angle) > 2 * math.pi:
            raise ValueError(
                f"axis_angle = {self.axis_angle:.6g} rad is more than a turn: "
                'was it meant in degrees ("30 deg")?'
            )
        if not given:
            return self
        lateral = any(name.rsplit("_", 1)[-1] in LATERAL_VARIABLES for name in given)
        longitudinal = any(name.rsplit("_", 1)[-1] not in LATERAL_VARIABLES for name in given)
        needs_span = lateral or self.lengths == "span"
        if needs_span and self.span is None:
            raise ValueError("the derivatives need the reference 'span' (b)")
        if longitudinal and self.lengths == "standard" and self.chord is None:
            raise ValueError(
                "the longitudinal derivatives need the reference 'chord' (c), "
                "or lengths = 'span' to refer them to the span as DeLaurier does"
            )
        return self

    def reference_length(self, family: str) -> float:
        """The length ``l`` of a family's moments and rates, m (``"longitudinal"``: c)."""
        if family == "longitudinal" and self.lengths == "standard":
            return self.chord if self.chord is not None else float("nan")
        return self.span if self.span is not None else float("nan")
