"""Breslin's force operators: the cable's force on its top support per unit top motion.

At ``lambda = i omega`` the linearised cable (:class:`cablebody.linear.LinearCable`) gives
the force on the top support per unit top displacement, ``K(omega)`` (2 x 2, global
``x, z``, N/m). Breslin's force-velocity derivatives (eqs 74-82) are ``K / (i omega)``
(N s/m): ``dX/dxdot = K_xx / (i omega)`` and so on. The top tension and angle per unit
motion are ``-t . K`` and ``-n . K / T0`` (eq. 82 read backwards), and the dynamic tension
and angle along the cable are the states for a unit top displacement along x and along z.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .._frozen import freeze_arrays
from ..errors import InputError
from ..linear import LinearCable
from ..linear.equivalent import equivalent_response

__all__ = ["CableOperators", "cable_operators", "complex_json"]


def complex_json(value) -> dict[str, float]:
    """A complex number as JSON: ``{"real": ..., "imag": ...}``."""
    return {"real": float(np.real(value)), "imag": float(np.imag(value))}


@dataclass(frozen=True)
class CableOperators:
    """The cable's frequency response at ``n`` frequencies.

    Attributes
    ----------
    omega : ndarray, shape (n,), rad/s
    impedance : ndarray, shape (n, 2, 2), complex, N/m
        Force on the top support by the cable per unit top displacement, ``(x, z)``.
    lateral_impedance : ndarray, shape (n,), complex, N/m
        The same out of the plane (``y``).
    top_tension, top_angle : ndarray, shape (n, 2), complex
        Effective-tension (N/m) and angle (rad/m) perturbation at the top per unit top
        displacement along x and z.
    arc_length : ndarray, shape (p,), m
    tension, angle : ndarray, shape (n, 2, p), complex
        Dynamic tension (N/m) and angle (rad/m) along the cable per unit top displacement
        along x (index 0) and z (index 1).
    displacement : ndarray, shape (n, 2, p, 2), complex
        Global ``(x, z)`` displacement along the cable (m/m), the same two motions.
    iterations : ndarray, shape (n,), int
        Iterations of the equivalent linearisation (0 otherwise).
    static_impedance : ndarray, shape (2, 2), N/m
        The impedance at ``omega = 0``: minus the quasi-static stiffness.
    """

    omega: np.ndarray
    impedance: np.ndarray
    lateral_impedance: np.ndarray
    top_tension: np.ndarray
    top_angle: np.ndarray
    arc_length: np.ndarray
    tension: np.ndarray
    angle: np.ndarray
    displacement: np.ndarray
    iterations: np.ndarray
    static_impedance: np.ndarray

    def __post_init__(self):
        freeze_arrays(self)

    @property
    def velocity_operators(self) -> np.ndarray:
        """Breslin's force-velocity derivatives ``K / (i omega)``, (n, 2, 2), N s/m."""
        return self.impedance / (1j * self.omega)[:, None, None]


def _frames(cable: LinearCable, s: np.ndarray):
    _, _, tension, angle = cable.equilibrium.result.at(s)
    rotation = np.moveaxis(
        np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]]), -1, 0
    )
    return tension, angle, rotation


def _top_values(cable: LinearCable, impedance: np.ndarray):
    result = cable.equilibrium.result
    phi, tension = result.top_angle, result.top_tension
    tangent = np.array([np.cos(phi), np.sin(phi)])
    normal = np.array([-np.sin(phi), np.cos(phi)])
    # F = -(tau t + T0 theta n) at the top
    top_tension = -np.einsum("a,nab->nb", tangent, impedance)
    top_angle = -np.einsum("a,nab->nb", normal, impedance) / tension
    return top_tension, top_angle


def cable_operators(
    cable: LinearCable,
    omega,
    method: str = "magnus",
    segments: int = 64,
    rtol: float = 1e-8,
    points: int = 33,
    equivalent_amplitude: float | None = None,
) -> CableOperators:
    """Force operators, top tension and the dynamic state along the cable.

    Parameters
    ----------
    cable : LinearCable
    omega : array_like, shape (n,), rad/s
    method, segments, rtol, points
        As :meth:`LinearCable.end_response`.
    equivalent_amplitude : float, optional, m
        Iterate an equivalent linearisation of the drag for top motions of this amplitude
        (each column of the operators for its own motion; ``segments`` segments).
    """
    omega = np.atleast_1d(np.asarray(omega, float))
    if np.any(~(omega > 0)):
        raise InputError("frequency response: the frequencies must be positive")
    lam = 1j * omega
    n = omega.size
    if equivalent_amplitude is None:
        options = {"method": method, "segments": segments, "rtol": rtol, "points": points}
        response = cable.end_response(lam, at="top", plane="in-plane", **options)
        impedance = response.impedance
        lateral = cable.end_impedance(lam, at="top", plane="lateral", **options)[:, 0, 0]
        states = np.stack([response.states([1.0, 0.0]), response.states([0.0, 1.0])], axis=1)
        arc_length = response.arc_length
        iterations = np.zeros(n, int)
    else:
        a = float(equivalent_amplitude)
        impedance = np.empty((n, 2, 2), complex)
        lateral = np.empty(n, complex)
        iterations = np.zeros(n, int)
        arc_length = None
        states = None
        for i, w in enumerate(omega):
            for j in range(2):
                d = np.zeros(2)
                d[j] = a
                solved = equivalent_response(cable, w, d, "in-plane", "top", segments)
                r = solved.response
                impedance[i, :, j] = r.force[0] @ np.linalg.solve(r.displacement[0], d) / a
                column = r.states(d)[0] / a
                if states is None:
                    arc_length = r.arc_length
                    states = np.empty((n, 2, len(arc_length), 4), complex)
                states[i, j] = column
                iterations[i] = max(iterations[i], solved.iterations)
            side = equivalent_response(cable, w, [a], "lateral", "top", segments)
            lateral[i] = side.response.impedance[0, 0, 0]
    top_tension, top_angle = _top_values(cable, impedance)
    _, _, rotation = _frames(cable, arc_length)
    displacement = np.einsum("pab,nmpb->nmpa", rotation, states[..., :2])
    return CableOperators(
        omega=omega,
        impedance=impedance,
        lateral_impedance=lateral,
        top_tension=top_tension,
        top_angle=top_angle,
        arc_length=arc_length,
        tension=states[..., 2],
        angle=states[..., 3],
        displacement=displacement,
        iterations=iterations,
        static_impedance=cable.end_impedance(
            np.array([0.0]), method=method, segments=segments, rtol=rtol, points=points
        )[0].real,
    )
