r"""Nondimensional stability derivatives of a body symmetric about its x-z plane.

The body is symmetric, so the derivatives split into a **longitudinal** set (forces ``X``,
``Z`` and pitching moment ``m`` with respect to the velocity along ``x`` and ``z``, the
pitch rate and their rates of change) and a **lateral** set (side force ``Y``, rolling and
yawing moments ``l``, ``n`` with respect to the side velocity, the roll and yaw rates and
their rates of change); the cross derivatives vanish (DeLaurier CR-2021 eqs 2.82-2.83).

Each derivative is the field ``C_<force>_<variable>``, e.g. ``C_Z_alpha``, ``C_n_r``,
``C_m_alphadot``. What it means, in the axes named by :class:`~cablebody.bodies.RigidBody`
``axes`` (``u, v, w``: velocity of the body relative to the fluid on ``x, y, z``; ``p, q,
r``: angular velocity; ``U``: the equilibrium relative speed; ``q_inf = rho U^2 / 2``):

* ``C_F = F / (q_inf S)``: force coefficient (``F`` = X, Y, Z);
* ``C_M = M / (q_inf S l_M)``: moment coefficient, ``l_M`` = ``c`` for ``m`` and ``b``
  for ``l`` and ``n`` (``b`` for all with ``lengths = "span"``, DeLaurier's convention);
* ``u``, ``alpha``, ``beta``: ``u / U``, ``w / U``, ``v / U``;
* ``q``, ``p``, ``r``: ``q c / (2U)``, ``p b / (2U)``, ``r b / (2U)``;
* ``udot``, ``alphadot``, ``betadot``: ``du/dt c / (2U^2)``, ``dw/dt c / (2U^2)``,
  ``dv/dt b / (2U^2)`` (rates of change of the body-axis velocity components);
* ``qdot``, ``pdot``, ``rdot``: ``dq/dt c^2 / (4U^2)``, ``dp/dt b^2 / (4U^2)``,
  ``dr/dt b^2 / (4U^2)``.

A velocity derivative is the derivative of the *dimensional* force divided by the
*reference* dynamic pressure (Etkin 1959, and DeLaurier CR-2021 eq. 2.70): so it includes
the change of dynamic pressure, e.g. ``C_X_u = -2 C_D`` and ``C_Z_u = -2 C_L`` in wind
axes for a body whose coefficients do not change with speed.

The acceleration derivatives carry the added mass (``-M_a dv/dt``); the other added-mass
terms of a body in a stream (the Munk moment, the force of the turning flow) belong in the
angle and rate derivatives.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field, create_model

__all__ = [
    "LATERAL_FORCES",
    "LATERAL_VARIABLES",
    "LONGITUDINAL_FORCES",
    "LONGITUDINAL_VARIABLES",
    "StabilityDerivatives",
    "derivative_name",
]

#: Force and moment symbols of the longitudinal set: along x, along z, about y.
LONGITUDINAL_FORCES = ("X", "Z", "m")
#: Their variables: velocity along x and z, pitch rate, and the rates of change of the three.
LONGITUDINAL_VARIABLES = ("u", "alpha", "q", "udot", "alphadot", "qdot")
#: Force and moment symbols of the lateral set: along y, about x, about z.
LATERAL_FORCES = ("Y", "l", "n")
#: Their variables: side velocity, roll rate, yaw rate, and the rates of change of the three.
LATERAL_VARIABLES = ("beta", "p", "r", "betadot", "pdot", "rdot")


def derivative_name(force: str, variable: str) -> str:
    """The field name of a derivative, e.g. ``derivative_name("Z", "alpha") == "C_Z_alpha"``."""
    return f"C_{force}_{variable}"


def _fields() -> dict:
    fields = {}
    for forces, variables in (
        (LONGITUDINAL_FORCES, LONGITUDINAL_VARIABLES),
        (LATERAL_FORCES, LATERAL_VARIABLES),
    ):
        for force in forces:
            for variable in variables:
                fields[derivative_name(force, variable)] = (
                    float,
                    Field(default=0.0, allow_inf_nan=False),
                )
    return fields


class _Base(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    def longitudinal(self):
        """The longitudinal derivatives as a 3 x 6 array: rows X, Z, m; columns
        :data:`LONGITUDINAL_VARIABLES`."""
        return [
            [getattr(self, derivative_name(f, v)) for v in LONGITUDINAL_VARIABLES]
            for f in LONGITUDINAL_FORCES
        ]

    def lateral(self):
        """The lateral derivatives as a 3 x 6 array: rows Y, l, n; columns
        :data:`LATERAL_VARIABLES`."""
        return [
            [getattr(self, derivative_name(f, v)) for v in LATERAL_VARIABLES]
            for f in LATERAL_FORCES
        ]

    def nonzero(self) -> dict[str, float]:
        """The derivatives that are not zero, by name."""
        return {key: value for key, value in self.model_dump().items() if value != 0.0}


#: All 36 derivatives, each a float defaulting to 0 (see the module docstring).
StabilityDerivatives = create_model(
    "StabilityDerivatives",
    __base__=_Base,
    __doc__=(
        "Nondimensional stability derivatives ``C_<force>_<variable>`` (all 0 unless "
        "given); see :mod:`cablebody.bodies.derivatives` for their definitions."
    ),
    **_fields(),
)
