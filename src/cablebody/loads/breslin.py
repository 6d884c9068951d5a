"""Breslin's fitted normal-force law (Breslin 1974, Appendix B)."""

from __future__ import annotations

import math
from typing import Literal

from pydantic import Field

from .base import DragJacobian, DragLaw

__all__ = ["BreslinDrag"]


class BreslinDrag(DragLaw):
    r"""Normal force ``F = 1/2 rho d C_D V^2 (a sin psi + b sin^3 psi)`` (Breslin, App. B).

    ``psi`` is the angle between the relative velocity and the tangent, so
    ``V sin psi = |v_n|`` and, with signs,

    .. math::
        f_n = \tfrac12 \rho d C_D \left(a |v| v_n + b\, v_n^3 / |v|\right).

    Breslin fits ``a = 1/3``, ``b = 2/3``. His law has no tangential force; an optional
    quadratic skin friction ``f_t = 1/2 rho C_f pi d v_t |v_t|`` (as Vaz & Patel) is offered.

    Parameters
    ----------
    normal : float
        ``C_D``, the normal drag coefficient of the cable at right angles to the flow.
    a, b : float
        Coefficients of the fit; ``a + b`` should be 1 for ``F`` to equal the cross-flow
        drag at ``psi = 90 deg``.
    tangential : float
        Optional ``C_f`` (on the perimeter); 0 as in Breslin.
    """

    law: Literal["breslin"] = "breslin"
    normal: float = Field(ge=0, allow_inf_nan=False)
    a: float = Field(default=1.0 / 3.0, allow_inf_nan=False)
    b: float = Field(default=2.0 / 3.0, allow_inf_nan=False)
    tangential: float = Field(default=0.0, ge=0, allow_inf_nan=False)

    def loads(self, density, diameter, v_t, v_n):
        k = 0.5 * density * diameter * self.normal
        kt = 0.5 * density * self.tangential * math.pi * diameter
        speed = (v_t * v_t + v_n * v_n) ** 0.5
        inv = 1.0 / (speed + (speed == 0))
        return kt * v_t * abs(v_t), k * (self.a * speed * v_n + self.b * v_n**3 * inv)

    def jacobian(self, density, diameter, v_t, v_n):
        k = 0.5 * density * diameter * self.normal
        kt = 0.5 * density * self.tangential * math.pi * diameter
        speed = (v_t * v_t + v_n * v_n) ** 0.5
        inv = 1.0 / (speed + (speed == 0))
        dfn_dvt = k * (self.a * v_n * v_t * inv - self.b * v_n**3 * v_t * inv**3)
        dfn_dvn = k * (
            self.a * (speed + v_n * v_n * inv) + self.b * (3 * v_n * v_n * inv - v_n**4 * inv**3)
        )
        return DragJacobian(2 * kt * abs(v_t), 0.0 * v_n, dfn_dvt, dfn_dvn)

    def normal_secant(self, density, diameter, v_t, v_n):
        k = 0.5 * density * diameter * self.normal
        speed = (v_t * v_t + v_n * v_n) ** 0.5
        inv = 1.0 / (speed + (speed == 0))
        return k * (self.a * speed + self.b * v_n * v_n * inv)
