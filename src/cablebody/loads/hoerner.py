"""Hoerner's cross-flow loads on an inclined cylinder (DeLaurier, CR-2021 eqs 1.5-1.8)."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from .base import DragJacobian, DragLaw

__all__ = ["HoernerDrag"]


class HoernerDrag(DragLaw):
    r"""Hoerner cross-flow drag, as used by DeLaurier.

    With ``R = d/2``, relative speed ``|v|`` and ``alpha`` the angle between the relative
    velocity and the tangent, the load is ``C_a rho |v| v R`` along ``v`` plus
    ``C_b rho |v|^2 R`` normal to it, ``C_a = C_a0 + K sin^3 alpha``,
    ``C_b = K sin^2 alpha cos alpha``. Resolved on the cable this is

    .. math::
        \mathbf f = C_{a0} \rho R |v|\, \mathbf v + K \rho R\, |v_n|\, \mathbf v_n ,

    i.e. ``f_t = C_a0 rho R |v| v_t`` and ``f_n = rho R (C_a0 |v| v_n + K v_n |v_n|)``.

    Parameters
    ----------
    C_a0 : float
        Skin-friction (axial) coefficient; DeLaurier's nylon 0.035.
    K : float
        Cross-flow coefficient; DeLaurier's nylon 1.15.
    """

    law: Literal["hoerner"] = "hoerner"
    C_a0: float = Field(ge=0, allow_inf_nan=False)
    K: float = Field(ge=0, allow_inf_nan=False)

    def loads(self, density, diameter, v_t, v_n):
        r = 0.5 * diameter
        speed = (v_t * v_t + v_n * v_n) ** 0.5
        f_t = self.C_a0 * density * r * speed * v_t
        f_n = density * r * (self.C_a0 * speed * v_n + self.K * v_n * abs(v_n))
        return f_t, f_n

    def jacobian(self, density, diameter, v_t, v_n):
        r = 0.5 * diameter
        speed = (v_t * v_t + v_n * v_n) ** 0.5
        inv = 1.0 / (speed + (speed == 0))  # the terms it multiplies vanish with the speed
        c = self.C_a0 * density * r
        cross = c * v_t * v_n * inv
        return DragJacobian(
            c * (speed + v_t * v_t * inv),
            cross,
            cross,
            c * (speed + v_n * v_n * inv) + 2 * self.K * density * r * abs(v_n),
        )

    def normal_secant(self, density, diameter, v_t, v_n):
        r = 0.5 * diameter
        speed = (v_t * v_t + v_n * v_n) ** 0.5
        return density * r * (self.C_a0 * speed + self.K * abs(v_n))
