"""Amplitude-dependent equivalent linearisation of the drag, iterated to the response.

Real cable damping depends on the size of the motion: a quadratic drag ``k v |v|`` about a
mean relative velocity ``v0`` acts on a harmonic perturbation of amplitude ``a`` like the
linear coefficient of its first Fourier harmonic (the describing function,
:func:`cablebody.linear.drag.equivalent_derivatives`). Those amplitudes are the response's
own relative-velocity amplitudes along the cable, so the linearisation is iterated: start
from the Jacobian, solve the linear cable for the given end motion, take the amplitudes
at every segment, rebuild the derivatives, repeat until the end force settles.

This works on DeLaurier's constant-coefficient segments (one set of derivatives per
segment, each with its section's drag law) at one frequency at a time
(``lambda = i omega``). The attachments of a composite line keep their Jacobian
linearisation (:mod:`cablebody.linear.junctions`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .coefficients import Stations
from .drag import DragDerivatives
from .errors import LinearisationError
from .junctions import jump
from .model import LinearCable
from .transfer import EndResponse, SegmentTransfer

__all__ = ["EquivalentResponse", "equivalent_response", "relative_velocity_amplitudes"]


@dataclass(frozen=True)
class EquivalentResponse:
    """The converged equivalent linearisation at one frequency.

    Attributes
    ----------
    response : EndResponse
        Of the cable linearised about the motion (``impedance`` is the secant-like
        force per displacement at that amplitude).
    drag : DragDerivatives
        The converged derivatives, one row per segment.
    iterations : int
    """

    response: EndResponse
    drag: DragDerivatives
    iterations: int


def relative_velocity_amplitudes(
    stations: Stations, states: np.ndarray, lam: complex, plane: str, upper=None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Amplitudes of the relative-velocity perturbation at the segments' midpoints, m/s.

    The state at a midpoint is the mean of the segment's two ends.

    Parameters
    ----------
    stations : Stations
        The ``n`` segments.
    states : ndarray, shape (n + 1, k_state)
        The state at the segment edges (from ``EndResponse.states``: just above a
        junction).
    lam : complex
    plane : {"in-plane", "lateral"}
    upper : ndarray, shape (n, k_state), optional
        The state at each segment's top edge just below it, where it differs from
        ``states[1:]`` (at a junction: :func:`_below_junctions`).

    Returns
    -------
    (a_t, a_n, a_b) : ndarrays, shape (n,)
        Along the tangent, the in-plane normal and out of the plane (zeros for the plane
        not solved).
    """
    middle = 0.5 * (states[:-1] + (states[1:] if upper is None else upper))
    sin, cos = np.sin(stations.angle), np.cos(stations.angle)
    w, wz = stations.stream, stations.shear
    zero = np.zeros(len(stations))
    if plane == "lateral":
        zeta, sigma = middle[:, 0], middle[:, 1]
        v_b = -lam * zeta - w * cos * sigma / stations.tension
        return zero, zero, np.abs(v_b)
    xi, eta, _, theta = middle.T
    depth = sin * xi + cos * eta
    v_t = -lam * xi + wz * cos * depth - w * sin * theta
    v_n = -lam * eta - wz * sin * depth - w * cos * theta
    return np.abs(v_t), np.abs(v_n), zero


def equivalent_response(
    cable: LinearCable,
    omega: float,
    end_displacement,
    plane: str = "in-plane",
    at: str = "top",
    segments: int = 64,
    tol: float = 1e-6,
    max_iterations: int = 100,
) -> EquivalentResponse:
    """Iterate the equivalent linearisation for a harmonic end motion.

    Parameters
    ----------
    cable : LinearCable
    omega : float, rad/s
    end_displacement : array_like, shape (k,), complex, m
        The moving end's displacement amplitude (global ``x, z``; or ``y``).
    plane, at : str
    segments : int
    tol : float
        Convergence of the end force (relative).
    max_iterations : int

    Raises
    ------
    LinearisationError
        If the iteration does not settle.
    """
    equilibrium = cable.equilibrium
    stations = cable.segments(segments)
    lam = 1j * float(omega)
    d = np.atleast_1d(np.asarray(end_displacement, complex))
    v_t0, v_n0 = stations.relative_velocity()
    drag = stations.drag
    force = None
    amplitudes = None
    for iteration in range(1, max_iterations + 1):
        transfer = SegmentTransfer(
            equilibrium=equilibrium,
            rotating_stream=cable.rotating_stream,
            stations=stations.with_drag(drag),
        )
        response = transfer.end_response(np.array([lam]), at=at, plane=plane)
        new_force = response.force[0] @ np.linalg.solve(response.displacement[0], d)
        if force is not None:
            change = np.max(np.abs(new_force - force)) / max(np.max(np.abs(new_force)), 1e-300)
            if change < tol:
                return EquivalentResponse(response, drag, iteration)
        force = new_force
        states = response.states(d)[0]
        upper = _below_junctions(cable, response.arc_length, states, lam, plane)
        found = relative_velocity_amplitudes(stations, states, lam, plane, upper)
        # Averaging successive amplitudes damps the fixed-point iteration.
        amplitudes = (
            found
            if amplitudes is None
            else tuple(0.5 * (old + new) for old, new in zip(amplitudes, found, strict=True))
        )
        drag = equilibrium.drag_derivatives(v_t0, v_n0, stations.section, "equivalent", amplitudes)
    raise LinearisationError(
        f"the equivalent linearisation did not settle at omega = {omega:.6g} rad/s "
        f"within {max_iterations} iterations"
    )


def _below_junctions(cable: LinearCable, edges, states, lam: complex, plane: str) -> np.ndarray:
    """``states[1:]`` with the state at each junction taken just below it (the edges carry
    the state just above), by the junction's downward jump matrix."""
    upper = np.array(states[1:])
    for junction in cable.equilibrium.junctions:
        edge = int(np.argmin(np.abs(edges - junction.at)))
        downward = jump(junction, np.array([lam]), plane, upward=False)[0]
        upper[edge - 1] = downward @ states[edge]
    return upper
