"""The interface every drag law of a cable element fills.

A drag law maps the velocity of the fluid relative to a cable element, resolved on the
element's tangent (``v_t``) and in-plane normal (``v_n``), to the fluid load per unit length
along the same two directions (``f_t``, ``f_n``, N/m). The cable is an isotropic cylinder, so
the normal load lies along the normal part of the relative velocity: a velocity component
out of the plane (``v_b``) gets the load ``f_n / v_n`` per unit ``v_b`` at first order, the
*secant* coefficient used by the out-of-plane (lateral) linear analyses.

All methods are written with plain arithmetic, so that they accept Python floats (fast in
the statics ODE) and numpy arrays alike.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import NamedTuple

from pydantic import BaseModel, ConfigDict

__all__ = ["DragJacobian", "DragLaw"]


class DragJacobian(NamedTuple):
    """Partial derivatives of the loads with respect to the relative velocity, N s/m^2."""

    dft_dvt: object
    dft_dvn: object
    dfn_dvt: object
    dfn_dvn: object


class DragLaw(BaseModel, ABC):
    """Fluid load per unit length on a cable element from the relative velocity.

    Subclasses fill :meth:`loads`, :meth:`jacobian` and :meth:`normal_secant`. Sign
    convention: ``v`` is the velocity of the fluid relative to the element, and the load is
    the force of the fluid on the element; each component of the load has the sign of the
    matching velocity component (drag pushes the cable along with the flow).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    @abstractmethod
    def loads(self, density: float, diameter: float, v_t, v_n) -> tuple:
        """Tangential and normal load per unit length, ``(f_t, f_n)`` in N/m.

        Parameters
        ----------
        density : float
            Fluid density, kg/m^3.
        diameter : float
            Cable diameter, m.
        v_t, v_n : float or ndarray
            Relative velocity of the fluid along the tangent and the in-plane normal, m/s.
        """

    @abstractmethod
    def jacobian(self, density: float, diameter: float, v_t, v_n) -> DragJacobian:
        """Derivatives of ``(f_t, f_n)`` with respect to ``(v_t, v_n)``, N s/m^2."""

    @abstractmethod
    def normal_secant(self, density: float, diameter: float, v_t, v_n):
        """``f_n / v_n``: the load per unit out-of-plane normal velocity, N s/m^2.

        Finite at ``v_n = 0`` (its limit there).
        """
