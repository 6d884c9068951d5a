"""The line as the case file gives it: sections, and attachments along it.

A plain ``[cable]`` is one uniform section (:class:`Cable`). A composite line lists its
sections from the bottom end to the top in ``[[cable.sections]]`` (:class:`CompositeCable`,
each a :class:`CableSection`); either may carry ``[[cable.attachments]]``: clump weights,
buoyancy modules and bodies part-way along the line, at an arc length ``at`` from the
bottom end. These are the user's words; the solvers read the SI record built from them
once (:mod:`cablebody.line`).
"""

from __future__ import annotations

import itertools
import math
from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Discriminator, Field, Tag, model_validator

from ._memo import IdentityMemo
from .bodies import Body
from .loads import AnyDragLaw
from .units import Area, Force, Mass, Volume, bounded

# Plausible magnitudes, SI, generous by orders of magnitude (the longest towed arrays and
# deepest moorings are about 10 km, the heaviest chains about 1000 kg/m): beyond them no
# cable exists, and the squares of such values overflow in the solvers.
_Length = bounded("length", 1e6)
_Diameter = bounded("length", 10.0)
_MassPerLength = bounded("mass_per_length", 1e5)
_ForcePerLength = bounded("force_per_length", 1e6)

__all__ = [
    "AnyAttachment",
    "AnyCable",
    "BodyAttachment",
    "Cable",
    "CableProperties",
    "CableSection",
    "CompositeCable",
    "FloatAttachment",
    "MassAttachment",
]


#: Memo of :meth:`CableSection.properties`, by the section and the fluid.
_PROPERTIES = IdentityMemo()


class CableSection(BaseModel):
    """A uniform stretch of line: one ``[[cable.sections]]`` entry (or a whole plain ``[cable]``).

    Give the mass as ``mass_per_length`` or ``weight_in_air`` (one of them). The weight in
    the fluid is ``weight_in_water`` if given (a measured value, as in Vaz & Patel Table 1),
    otherwise the weight in air less the buoyancy of a cylinder of the cable's diameter.

    Parameters
    ----------
    length : m
        Unstretched length, up to 1e6 m (larger values are refused as implausible).
    diameter : m
        Hydrodynamic and displacement diameter, up to 10 m.
    mass_per_length : kg/m, optional
    weight_in_air : N/m, optional
    weight_in_water : N/m, optional
        Weight in the fluid per unit length (negative for a buoyant line); not more than
        the weight in air (the buoyancy cannot be negative).
    axial_stiffness : N, optional
        ``EA``. Absent means inextensible.
    added_mass_coefficient : float
        ``C_a`` on normal acceleration; 1 is the potential-flow value of a circular cylinder.
    drag : drag law, optional
        One of ``normal-tangential``, ``hoerner``, ``breslin`` (see :mod:`cablebody.loads`).
        Required whenever the fluid moves relative to the cable.
    friction : float, optional
        Coulomb coefficient of this section's friction on the seabed; the ``[seabed]``
        friction unless given.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    length: _Length = Field(gt=0)
    diameter: _Diameter = Field(gt=0)
    mass_per_length: _MassPerLength | None = Field(default=None, gt=0)
    weight_in_air: _ForcePerLength | None = Field(default=None, gt=0)
    weight_in_water: _ForcePerLength | None = None
    axial_stiffness: Force | None = Field(default=None, gt=0)
    added_mass_coefficient: float = Field(default=1.0, ge=0, allow_inf_nan=False)
    drag: AnyDragLaw | None = None
    friction: float | None = Field(default=None, ge=0, allow_inf_nan=False)

    @model_validator(mode="after")
    def _mass_given_once(self):
        if self.mass_per_length is None and self.weight_in_air is None:
            raise ValueError("give the cable's 'mass_per_length' or its 'weight_in_air'")
        if self.mass_per_length is not None and self.weight_in_air is not None:
            raise ValueError("give the cable's 'mass_per_length' or its 'weight_in_air', not both")
        if self.weight_in_air is not None:
            self.check_weight_in_water(gravity=None)
        return self

    def check_weight_in_water(self, gravity: float | None) -> None:
        """Refuse a weight in the fluid above the weight in air (a negative displacement).

        ``weight_in_air - weight_in_water`` is the buoyancy ``rho g V`` of the displaced
        volume, which cannot be negative. ``gravity`` (m/s^2) converts ``mass_per_length``;
        with ``None`` only a given ``weight_in_air`` is checked.
        """
        if self.weight_in_water is None:
            return
        if self.weight_in_air is not None:
            in_air, source = self.weight_in_air, "weight_in_air"
        elif gravity is not None:
            in_air = self.mass_per_length * gravity
            source = f"mass_per_length {self.mass_per_length:.6g} kg/m x g {gravity:.6g} m/s^2"
        else:
            return
        if self.weight_in_water > in_air * (1 + 1e-12):  # 1e-12: round-off of m g
            raise ValueError(
                f"weight_in_water ({self.weight_in_water:.6g} N/m) exceeds the weight in air "
                f"({in_air:.6g} N/m, {source}): the buoyancy, their difference, would be "
                "negative (a negative displaced volume)"
            )

    @property
    def area(self) -> float:
        """Displacement area ``pi d^2 / 4``, m^2."""
        return math.pi * self.diameter**2 / 4

    def with_length(self, length: float) -> CableSection:
        """The same cable with another unstretched length (m)."""
        return self.model_copy(update={"length": float(length)})

    def properties(self, density: float, gravity: float) -> CableProperties:
        """The SI numbers the solvers use, for a fluid of this density and gravity.

        The last few are kept (the cable is frozen, so they cannot change, and the solvers
        ask on every call: a closed-form catenary solve takes only ten times as long as
        building them). The memo is outside the model, so equality and ``model_dump`` are
        untouched; it holds the cable itself, so an ``id`` is never reused while kept.
        """
        return _PROPERTIES(self, CableSection._compute_properties, density, gravity)

    def _compute_properties(self, density: float, gravity: float) -> CableProperties:
        if self.mass_per_length is not None:
            mass = self.mass_per_length
        else:
            mass = self.weight_in_air / gravity
        if self.weight_in_water is not None:
            wet = self.weight_in_water
        else:
            wet = mass * gravity - density * gravity * self.area
        return CableProperties(
            length=self.length,
            diameter=self.diameter,
            mass_per_length=mass,
            weight_in_air=mass * gravity,
            weight_in_fluid=wet,
            axial_stiffness=self.axial_stiffness,
            added_mass_per_length=self.added_mass_coefficient * density * self.area,
        )


class CableProperties(BaseModel):
    """Derived SI properties of a cable in a given fluid (what the numerical core reads)."""

    model_config = ConfigDict(frozen=True)

    length: float
    diameter: float
    mass_per_length: float
    weight_in_air: float
    weight_in_fluid: float
    axial_stiffness: float | None
    added_mass_per_length: float

    @property
    def compliance(self) -> float:
        """``1/EA`` (0 for an inextensible cable), 1/N."""
        return 0.0 if self.axial_stiffness is None else 1.0 / self.axial_stiffness


# --------------------------------------------------------------------------- attachments
_Position = bounded("length", 1e6)


class _Attachment(BaseModel):
    """What every attachment has: where it is along the line."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    at: _Position = Field(ge=0)
    name: str | None = None


class MassAttachment(_Attachment):
    """A clump weight (``kind = "mass"``): a point mass on the line.

    Parameters
    ----------
    at : m
        Arc length (unstretched) from the line's bottom end.
    mass : kg, or weight : N
        One of them (the weight in air).
    volume : m^3
        Displaced volume (its buoyancy is subtracted from the weight), 0 unless given.
    drag_area : m^2
        ``C_d A``: the drag is ``rho C_d A |U| U / 2`` in the relative stream ``U``.
    added_mass : kg
        Added mass, for the dynamic analyses.
    """

    kind: Literal["mass"]
    mass: Mass | None = Field(default=None, gt=0)
    weight: Force | None = Field(default=None, gt=0)
    volume: Volume = Field(default=0.0, ge=0)
    drag_area: Area = Field(default=0.0, ge=0)
    added_mass: Mass = Field(default=0.0, ge=0)

    @model_validator(mode="after")
    def _mass_given_once(self):
        if (self.mass is None) == (self.weight is None):
            raise ValueError("a clump weight needs its 'mass' or its 'weight' (one of them)")
        return self


class FloatAttachment(_Attachment):
    """A buoyancy module (``kind = "float"``): a point of net buoyancy on the line.

    Parameters
    ----------
    volume : m^3, or buoyancy : N
        One of them: the displaced volume, or the buoyancy force itself.
    mass : kg
        The module's own mass, 0 unless given.
    drag_area, added_mass
        As for a clump weight (:class:`MassAttachment`).
    """

    kind: Literal["float"]
    volume: Volume | None = Field(default=None, gt=0)
    buoyancy: Force | None = Field(default=None, gt=0)
    mass: Mass = Field(default=0.0, ge=0)
    drag_area: Area = Field(default=0.0, ge=0)
    added_mass: Mass = Field(default=0.0, ge=0)

    @model_validator(mode="after")
    def _buoyancy_given_once(self):
        if (self.volume is None) == (self.buoyancy is None):
            raise ValueError("a float needs its 'volume' or its 'buoyancy' (one of them)")
        return self


class BodyAttachment(Body):
    """A body part-way along the line (``kind = "body"``), e.g. the depressor of a two-body
    tow, with the keys of a ``[body]`` (:class:`~cablebody.bodies.Body`)."""

    kind: Literal["body"]
    at: _Position = Field(ge=0)
    name: str | None = None


#: One attachment, chosen by its ``kind``.
AnyAttachment = Annotated[
    MassAttachment | FloatAttachment | BodyAttachment, Field(discriminator="kind")
]

#: Attachments closer than this (relative to the line's length) are at the same point.
_SAME_POINT = 1e-9


class _Line(BaseModel):
    """What every line has: its attachments, checked against its length."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    attachments: tuple[AnyAttachment, ...] = ()

    def _check_attachments(self, length: float) -> None:
        for index, attachment in enumerate(self.attachments):
            if attachment.at > length * (1 + _SAME_POINT):
                raise ValueError(
                    f"attachments[{index}].at: {attachment.at:.6g} m is beyond the line's "
                    f"length ({length:.6g} m); 'at' is the arc length from the bottom end"
                )
        order = sorted(range(len(self.attachments)), key=lambda i: self.attachments[i].at)
        for first, second in itertools.pairwise(order):
            gap = self.attachments[second].at - self.attachments[first].at
            if gap <= _SAME_POINT * length:
                raise ValueError(
                    f"attachments[{first}] and attachments[{second}] are both at "
                    f"{self.attachments[first].at:.6g} m: give one attachment per point "
                    "(combine their masses, volumes and drag areas)"
                )


class Cable(CableSection, _Line):
    """A uniform cable (a plain ``[cable]``): one section, with optional attachments."""

    @model_validator(mode="after")
    def _attachments_on_the_line(self):
        self._check_attachments(self.length)
        return self

    @property
    def sections(self) -> tuple[CableSection, ...]:
        """The one section (the cable without its attachments)."""
        fields = {k: getattr(self, k) for k in CableSection.model_fields}
        return (CableSection.model_construct(**fields),)

    @property
    def is_composite(self) -> bool:
        return False


class CompositeCable(_Line):
    """A line of several sections, listed from the bottom end to the top.

    ``[[cable.sections]]`` in a case file; each section has the keys of a plain ``[cable]``
    (:class:`CableSection`). Attachments sit at an arc length ``at`` from the bottom end, at
    a joint or inside a section.
    """

    sections: tuple[CableSection, ...] = Field(min_length=1)

    @model_validator(mode="after")
    def _attachments_on_the_line(self):
        self._check_attachments(self.length)
        return self

    @property
    def length(self) -> float:
        """Unstretched length of the whole line, m."""
        return math.fsum(section.length for section in self.sections)

    @property
    def is_composite(self) -> bool:
        return True

    def check_weight_in_water(self, gravity: float | None) -> None:
        for index, section in enumerate(self.sections):
            try:
                section.check_weight_in_water(gravity)
            except ValueError as error:
                raise ValueError(f"sections[{index}]: {error}") from None


def _cable_form(value) -> str:
    if isinstance(value, dict):
        return "composite" if "sections" in value else "uniform"
    return "composite" if isinstance(value, CompositeCable) else "uniform"


#: A case's ``[cable]``: uniform, or composite when it lists ``sections``.
AnyCable = Annotated[
    Annotated[Cable, Tag("uniform")] | Annotated[CompositeCable, Tag("composite")],
    Discriminator(_cable_form),
]
