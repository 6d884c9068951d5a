r"""Breslin's closed form: a taut, vertical, weightless elastic cable (eqs 18-37, 61-66).

Anchored at the bottom, moved harmonically (``exp(i omega t)``) at the top, no weight, no
drag. The tangential (vertical) and normal (horizontal) motions uncouple (Breslin eqs
14-17); with the longitudinal and transverse wave speeds

.. math::
    \kappa = \sqrt{EA/\mu} \quad (22), \qquad c = \sqrt{T_0 / ((1 + \epsilon_0)\mu')} \quad (23)

(``mu`` the mass and ``mu'`` the mass plus added mass per unstretched length, ``eps0 =
T0/EA``), the velocities along the cable are ``u = A sin(omega s / kappa)`` and
``v = B sin(omega s / c)`` (18, 19), and the restoring force rates at the top are (63, 64)

.. math::
    \frac{\partial X}{\partial x} = \mu' \omega c \cot\frac{\omega l}{c}, \qquad
    \frac{\partial Z}{\partial z} = \mu \omega \kappa \cot\frac{\omega l}{\kappa},

which tend to ``T0/l`` and ``EA/l`` as ``omega -> 0`` (65). Normalised by those limits
they are ``(omega l / c) cot(omega l / c)`` and the same in ``kappa`` (66, Fig. 2).

Breslin drops ``eps0`` in (23) ("in most cases eps0 << 1", his footnote): ``strain=False``
does the same. With ``strain=True`` (default) the formulas are the exact limit of the
general linearised cable for this case.

Sign: a *restoring* rate is positive; the force on the buoy is ``-rate * displacement``,
so the force operators per unit velocity (force on the support by the cable, as in
:mod:`cablebody.frequency`) are ``-rate / (i omega)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import NotApplicableError

__all__ = ["TautVerticalCable"]


@dataclass(frozen=True)
class TautVerticalCable:
    """Breslin's taut vertical cable.

    Attributes
    ----------
    length : m
        Unstretched length ``l``.
    axial_stiffness : N
        ``EA``.
    tension : N
        Equilibrium tension ``T0``.
    mass : kg/m
        ``mu``, per unstretched length.
    normal_mass : kg/m
        ``mu' = mu + added mass``.
    strain : bool
        Keep ``(1 + eps0)`` in the transverse wave speed (23).
    """

    length: float
    axial_stiffness: float
    tension: float
    mass: float
    normal_mass: float
    strain: bool = True

    @classmethod
    def from_case(cls, case, strain: bool = True) -> TautVerticalCable:
        """From a case whose line is vertical; the tension is the fairlead's (statics).

        Raises
        ------
        NotApplicableError
            For a line of several sections or with attachments (the closed form is for
            one uniform line).
        ValueError
            If the line has no axial stiffness.
        """
        from ..line import line_of
        from ..statics import statics

        line = line_of(case)
        if not line.is_uniform:
            raise NotApplicableError(
                "the taut vertical closed form is for one uniform section without attachments"
            )
        section = line.sections[0]
        if section.axial_stiffness is None:
            raise ValueError("the taut vertical cable needs an axial stiffness EA")
        result = statics(case)
        return cls(
            length=section.length,
            axial_stiffness=section.axial_stiffness,
            tension=result.top_tension,
            mass=section.mass_per_length,
            normal_mass=section.mass_per_length + section.added_mass_per_length,
            strain=strain,
        )

    @property
    def longitudinal_speed(self) -> float:
        """``kappa = sqrt(EA / mu)`` (eq. 22), m/s per unstretched length."""
        return math.sqrt(self.axial_stiffness / self.mass)

    @property
    def transverse_speed(self) -> float:
        """``c = sqrt(T0 / ((1 + eps0) mu'))`` (eq. 23), m/s per unstretched length."""
        stretch = 1.0 + self.tension / self.axial_stiffness if self.strain else 1.0
        return math.sqrt(self.tension / (stretch * self.normal_mass))

    def surge_rate(self, omega) -> np.ndarray:
        """Restoring horizontal force per unit top displacement ``mu' w c cot(w l / c)``, N/m."""
        omega = np.asarray(omega, float)
        c = self.transverse_speed
        return self.normal_mass * c * _x_cot_x(omega * self.length / c) / self.length * c / 1.0

    def heave_rate(self, omega) -> np.ndarray:
        """Restoring vertical force per unit top displacement ``mu w kappa cot(w l/kappa)``, N/m."""
        omega = np.asarray(omega, float)
        k = self.longitudinal_speed
        return self.mass * k * _x_cot_x(omega * self.length / k) / self.length * k

    def normalised_rates(self, omega) -> tuple[np.ndarray, np.ndarray]:
        """Eq. 66: ``(l/T0) dX/dx = (w l/c) cot(w l/c)`` and ``(l/EA) dZ/dz`` likewise."""
        omega = np.asarray(omega, float)
        return (
            _x_cot_x(omega * self.length / self.transverse_speed),
            _x_cot_x(omega * self.length / self.longitudinal_speed),
        )

    def impedance(self, omega) -> np.ndarray:
        """Force on the top support by the cable per unit top displacement, (n, 2, 2), N/m.

        ``diag(-dX/dx, -dZ/dz)`` in global ``(x, z)``.
        """
        omega = np.atleast_1d(np.asarray(omega, float))
        out = np.zeros((omega.size, 2, 2), complex)
        out[:, 0, 0] = -self.surge_rate(omega)
        out[:, 1, 1] = -self.heave_rate(omega)
        return out

    def sign_changes(self, which: str, count: int = 3) -> np.ndarray:
        """Frequencies (rad/s) where a rate changes sign through zero: ``w l / v = (2n-1) pi/2``.

        ``which`` is ``"surge"`` (``v = c``) or ``"heave"`` (``v = kappa``). The rates also
        change sign through infinity at ``w l / v = n pi``.
        """
        speed = self.transverse_speed if which == "surge" else self.longitudinal_speed
        n = np.arange(1, count + 1)
        return (2 * n - 1) * (math.pi / 2) * speed / self.length

    def states(self, omega, s, top_displacement=(1.0, 0.0)) -> dict[str, np.ndarray]:
        """Velocities, angle and tension along the cable (eqs 28-31), per the top motion.

        Parameters
        ----------
        omega : float, rad/s
        s : array_like, m
            Unstretched arc length from the anchor.
        top_displacement : (x, z), m
            Complex amplitude of the top's horizontal and vertical displacement.

        Returns
        -------
        dict
            ``tangential_velocity`` (up) and ``normal_velocity`` (towards -x: the normal
            of a vertical cable, ``(-sin phi, cos phi)``), m/s; ``angle`` (rad) and
            ``tension`` (N) perturbations.
        """
        s = np.asarray(s, float)
        x_top, z_top = top_displacement
        kappa, c = self.longitudinal_speed, self.transverse_speed
        stretch = 1.0 + self.tension / self.axial_stiffness if self.strain else 1.0
        lw = omega * self.length
        u = 1j * omega * z_top * np.sin(omega * s / kappa) / math.sin(lw / kappa)  # (28)
        v = -1j * omega * x_top * np.sin(omega * s / c) / math.sin(lw / c)  # (29)
        # v = d(eta)/dt and eta' = (1 + eps0) theta: theta = v' / (i w (1 + eps0))   (30)
        angle = -x_top * (np.cos(omega * s / c) / math.sin(lw / c)) * (omega / c) / stretch
        # tau = EA xi' with xi = u / (i w)                                           (31)
        tension = self.axial_stiffness * z_top * (omega / kappa) * np.cos(omega * s / kappa)
        tension = tension / math.sin(lw / kappa)
        return {
            "tangential_velocity": u,
            "normal_velocity": v,
            "angle": angle,
            "tension": tension,
        }

    def heave_magnification(
        self, omega, inertia: float, hydrostatic: float, damping: float = 0.0
    ) -> np.ndarray:
        """Breslin eq. 73b: pure-heave response over the buoy's static deflection ``Z_w/C``.

        ``C / (C - w^2 (m + a) + i w b + mu w kappa cot(w l / kappa))``, which tends to
        ``1 / (1 + (EA/l) / C)`` as ``w -> 0`` (73c).

        Parameters
        ----------
        inertia : kg
            Buoy mass plus heave added mass (``A_44`` of eq. 73a).
        hydrostatic : N/m
            Heave restoring coefficient (``A_46``, ``rho g A_w``).
        damping : N s/m
            Heave damping (``A_45``; Nath's case: 0).
        """
        omega = np.asarray(omega, float)
        return hydrostatic / (
            hydrostatic - omega**2 * inertia + 1j * omega * damping + self.heave_rate(omega)
        )


def _x_cot_x(x: np.ndarray) -> np.ndarray:
    """``x cot x`` with its limit 1 at 0."""
    x = np.asarray(x, float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(np.abs(x) < 1e-8, 1.0 - x * x / 3.0, x / np.tan(x))
