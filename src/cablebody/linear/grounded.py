r"""The part of a line that rests on the seabed, as the linear analyses see it.

A catenary mooring leaves the seabed tangentially at its touchdown ``s_d`` (unstretched
arc length from the anchor). Perturbed, the touchdown slides to ``s_d + delta``: line is
laid down (``delta > 0``) or lifted off. The suspended part obeys the linearised cable
equations on ``[s_d + delta, L]``; to first order they hold on the fixed interval
``[s_d, L]`` for the analytic continuation of the suspended solution, and the touchdown
enters through the state that continuation has at ``s_d`` (docs/theory/grounded.md):

* ``eta(s_d) = 0``: the continuation is tangent to the seabed at the new touchdown, so at
  ``s_d`` it lies ``kappa delta^2 / 2`` above it (second order);
* ``theta(s_d) = -kappa delta``: the suspended angle grows from the seabed's with the
  curvature ``kappa = dphi0/ds`` just above the touchdown;
* ``tau(s_d) = tau_g + (T0_g' - T0_s') delta``: the tension is continuous at the new
  touchdown, where the grounded and suspended static tensions have the gradients
  ``T0_g'`` (the friction, ``mu w'``) and ``T0_s'`` (``w' sin phi`` less the tangential
  drag: 0 in still water);
* ``xi(s_d) = xi_g``: the grounded part's axial displacement at the touchdown.

The grounded part is a bar along the seabed: ``xi' = tau / EA`` and ``tau' = m lambda^2
xi`` (its mass ``m`` per metre; a point mass ``M`` at a grounded attachment adds ``M
lambda^2 xi`` to the tension above it), from the point where it is held (``xi = 0``): the
anchor, or, when friction takes the whole tension before the anchor, the point where the
static tension reaches zero (the line below it does not move). The friction stays at its
static value, fully mobilised towards the anchor: the tangent of a monotonic loading, as in
the statics' stiffness (:func:`cablebody.statics.stiffness.line_stiffness`) and MoorPy.

Out of the plane, the grounded part turns about the anchor as a straight line (the statics'
model: lateral friction holds it straight; it has no lateral inertia), so at the touchdown
the lateral force is ``H zeta / X_g`` (``H`` the touchdown tension, ``X_g`` the stretched
distance from the anchor): at ``lambda = 0`` the line's transverse stiffness is ``H /
span``, as the statics'.

Limits (named in docs/theory/grounded.md): a flat seabed at the anchor's height (the
statics' model); the line leaves the seabed tangentially, not at an attachment; no drag or
added mass on the grounded part; Coulomb friction held at its static value (small
oscillations about a mean may make the real seabed stick, which is stiffer: the
frictionless and the stuck grounded part bound it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import NotApplicableError
from ..statics.result import StaticsResult
from .errors import LinearisationNotApplicable
from .junctions import SAME_POINT

__all__ = ["GroundedPart", "grounded_part"]

#: Below this ``|k l|^2`` the bar's closed form is taken from its series (relative error
#: below 1e-17: the next terms are ``z^3 / 5040`` and ``z^3 / 720``).
_SERIES = 1e-4


@dataclass(frozen=True)
class GroundedPart:
    """The grounded part of a line about its statics equilibrium (module docstring).

    Attributes
    ----------
    touchdown : float
        Unstretched arc length of the touchdown from the anchor, m.
    tension : float
        Effective tension at the touchdown, N (horizontal on the flat seabed).
    curvature : float
        ``kappa = dphi0/ds`` just above the touchdown, 1/m.
    tension_rate : float
        ``T0_g' - T0_s'`` at the touchdown: the static tension gradient on the seabed
        (friction) less that of the suspended line, N/m.
    bars : tuple of (length, compliance, mass, point_mass)
        The pieces of the bar from where it is held up to the touchdown: unstretched
        length (m), ``1/EA`` (1/N), mass per length (kg/m), and the point mass at the
        piece's top (kg; an attachment resting on the seabed, 0 elsewhere).
    reach : float
        Stretched distance from the anchor to the touchdown along the seabed, m.
    """

    touchdown: float
    tension: float
    curvature: float
    tension_rate: float
    bars: tuple[tuple[float, float, float, float], ...]
    reach: float

    @property
    def held_at(self) -> float:
        """Arc length where the grounded bar is held (the anchor, 0, or where friction has
        taken the whole tension), m."""
        return self.touchdown - sum(bar[0] for bar in self.bars)

    def compliance(self) -> float:
        """Axial compliance of the grounded part at ``lambda = 0``: ``sum l / EA``, m/N."""
        return float(sum(length * c for length, c, _, _ in self.bars))

    def axial(self, lam: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(xi, tau)`` at the touchdown, each shape (m,), for unit tension where the bar
        is held (``xi = 0, tau = 1`` there), m/N and 1: analytic in ``lambda``."""
        lam = np.asarray(lam, complex)
        xi = np.zeros(lam.shape, complex)
        tau = np.ones(lam.shape, complex)
        for length, compliance, mass, point_mass in self.bars:
            z = mass * compliance * (lam * length) ** 2  # (k l)^2
            cosh, shc = _cosh_shc(z)
            xi, tau = (
                cosh * xi + compliance * length * shc * tau,
                mass * lam**2 * length * shc * xi + cosh * tau,
            )
            tau = tau + point_mass * lam**2 * xi
        return xi, tau

    def basis(self, lam: np.ndarray, plane: str, tension_scale: float) -> np.ndarray:
        """The states the grounded end admits at the touchdown, shape (m, k_state, k):
        physical ``(xi, eta, tau, theta)`` in the plane, ``(zeta, sigma)`` out of it, with
        ``tau`` (or ``sigma``) of order ``tension_scale`` and ``theta`` of order 1, so that
        the scaled columns are of order one."""
        lam = np.atleast_1d(np.asarray(lam, complex))
        m = lam.size
        if plane == "lateral":
            out = np.empty((m, 2, 1), complex)
            out[:, 0, 0] = self.reach / self.tension * tension_scale
            out[:, 1, 0] = tension_scale
            return out
        xi, tau = self.axial(lam)
        out = np.zeros((m, 4, 2), complex)
        out[:, 0, 0] = xi * tension_scale  # the grounded part pulled: tension continuous
        out[:, 2, 0] = tau * tension_scale
        out[:, 2, 1] = -self.tension_rate / self.curvature  # the touchdown moved by -1/kappa
        out[:, 3, 1] = 1.0
        return out


def _cosh_shc(z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``cosh(sqrt(z))`` and ``sinh(sqrt(z)) / sqrt(z)``: entire functions of ``z``."""
    z = np.asarray(z, complex)
    small = np.abs(z) < _SERIES
    root = np.sqrt(np.where(small, 1.0, z))
    cosh = np.where(small, 1.0 + z / 2 + z**2 / 24, np.cosh(root))
    shc = np.where(small, 1.0 + z / 6 + z**2 / 120, np.sinh(root) / root)
    return cosh, shc


def grounded_part(result: StaticsResult, curvature: float, gradient: float) -> GroundedPart:
    """The grounded part of ``result``'s line (module docstring).

    ``curvature`` and ``gradient`` are ``dphi0/ds`` and ``dT0/ds`` of the suspended line
    just above the touchdown (from its statics equations).

    Raises
    ------
    LinearisationNotApplicable
        When the line leaves the seabed at an attachment, or not tangentially (no
        curvature at the touchdown).
    NotApplicableError
        For a mid-line body resting on the seabed.
    """
    line = result.line
    touchdown = float(result.length_on_seabed)
    tolerance = SAME_POINT * line.length
    for point in line.attachments:
        if abs(point.at - touchdown) <= tolerance:
            raise LinearisationNotApplicable(
                f"the line leaves the seabed at attachment {point.name!r} (s = "
                f"{point.at:.6g} m), not tangentially: the moving touchdown is not modelled "
                "there"
            )
        if point.at < touchdown and point.body is not None:
            raise NotApplicableError(
                f"attachment {point.name!r} is a body resting on the seabed (s = "
                f"{point.at:.6g} m): the linear analyses do not model it there"
            )
    if not (math.isfinite(curvature) and abs(curvature) > 0.0):
        raise LinearisationNotApplicable(
            f"the line has no curvature at its touchdown (s = {touchdown:.6g} m): it does "
            "not leave the seabed as a catenary, and the moving touchdown is not modelled"
        )
    x, _, tension, _ = result.at(np.array([0.0, touchdown]))
    top_tension = float(tension[1])
    section = line.section_at(touchdown, above=False)
    rate = section.friction * section.weight_in_fluid - gradient
    bars = _bars(line, touchdown, top_tension)
    return GroundedPart(
        touchdown=touchdown,
        tension=top_tension,
        curvature=float(curvature),
        tension_rate=float(rate),
        bars=bars,
        reach=float(abs(x[1] - x[0])),
    )


def _bars(line, touchdown: float, tension: float) -> tuple[tuple[float, float, float, float], ...]:
    """The grounded bar's pieces from where it is held up to the touchdown: the statics'
    friction (:func:`cablebody.statics.seabed.grounding`) walked down from the touchdown
    tension: ``mu w'`` per metre, ``mu W`` at a grounded attachment (the friction of the
    section below it), never below zero."""
    masses = {point.at: point for point in line.attachments if point.at < touchdown}
    cuts = sorted({0.0, *(float(s) for s in line.breaks if s < touchdown), touchdown})
    pieces = []
    top, point_mass = touchdown, 0.0
    for bottom in reversed(cuts[:-1]):
        section = line.section_at(0.5 * (bottom + top))
        drop = section.friction * section.weight_in_fluid
        if drop > 0.0 and tension <= drop * (top - bottom):
            held = top - tension / drop
            pieces.append((top - held, section.compliance, section.mass_per_length, point_mass))
            break
        pieces.append((top - bottom, section.compliance, section.mass_per_length, point_mass))
        tension -= drop * (top - bottom)
        point = masses.get(bottom)
        point_mass = 0.0
        if point is not None and bottom > 0.0:
            below = line.section_at(bottom, above=False)
            tension -= below.friction * point.net_weight
            if tension <= 0.0:
                break  # held at the attachment
            point_mass = point.mass
        top = bottom
    return tuple(reversed(pieces))
