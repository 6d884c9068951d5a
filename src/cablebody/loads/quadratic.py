"""Normal/tangential quadratic drag (Vaz & Patel 1995, eqs 6a-6b)."""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field

from .base import DragJacobian, DragLaw

__all__ = ["NormalTangentialDrag"]


class NormalTangentialDrag(DragLaw):
    r"""Independent quadratic drag on the normal and tangential relative velocity.

    .. math::
        f_n = \tfrac12 \rho C_D d\, v_n |v_n|, \qquad
        f_t = \tfrac12 \rho C_f \pi d\, v_t |v_t|

    (Vaz & Patel eqs 6a, 6b). ``C_f`` is referred to the wetted perimeter ``pi d``.

    Parameters
    ----------
    normal : float
        Normal drag coefficient ``C_D`` (on the diameter).
    tangential : float
        Tangential (skin-friction) coefficient ``C_f`` (on the perimeter).
    """

    law: Literal["normal-tangential"] = "normal-tangential"
    normal: float = Field(ge=0, allow_inf_nan=False)
    tangential: float = Field(default=0.0, ge=0, allow_inf_nan=False)

    def loads(self, density, diameter, v_t, v_n):
        kn = 0.5 * density * self.normal * diameter
        kt = 0.5 * density * self.tangential * math.pi * diameter
        return kt * v_t * abs(v_t), kn * v_n * abs(v_n)

    def jacobian(self, density, diameter, v_t, v_n):
        kn = 0.5 * density * self.normal * diameter
        kt = 0.5 * density * self.tangential * math.pi * diameter
        zero = 0.0 * v_t
        return DragJacobian(2 * kt * abs(v_t), zero, zero * v_n, 2 * kn * abs(v_n))

    def normal_secant(self, density, diameter, v_t, v_n):
        return 0.5 * density * self.normal * diameter * abs(v_n) + 0.0 * v_t
