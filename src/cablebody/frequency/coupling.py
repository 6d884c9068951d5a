r"""The buoy with its cable: altered buoy matrix (Breslin eq. 85), RAOs, natural frequencies.

The cable is attached at ``(x_c, z_c)`` from the buoy's centre of mass; the attachment
point moves by ``d = G q`` with ``G = [[1, 0, z_c], [0, 1, -x_c]]`` for the buoy motion
``q = (x, z, theta)`` (:meth:`Buoy.kinematics`). The cable's force on the buoy is
``K(omega) d`` (:mod:`cablebody.frequency.operators`), whose generalised force is
``G^T K G q``; the mean cable force ``F0`` at the attachment, turned by the pitch, adds the
moment ``-(x_c F0x + z_c F0z) theta``. So the buoy-cable system is a new buoy

.. math::
    A'(\omega) = -\omega^2 (M + A) + i\omega B + C - G^T K G + (x_c F_{0x} + z_c F_{0z}) e_3 e_3^T,
    \qquad A' q = F a ,

(Breslin eqs 83-86, which write ``K = i omega dF/d(velocity)`` term by term in eq. 85),
whose solution per unit wave amplitude ``a`` gives the RAOs, the attachment motion and the
top tension ``-t . K G q``.

**Natural frequencies** (eq. 90, generalised to the three coupled motions): the undamped
system with the cable's frequency-dependent stiffness ``-Re(G^T K G)`` solves
``det(C'(omega) - omega^2 (M + A(omega))) = 0``. Each root is found by iterating on the
frequency (a secant iteration on ``omega^2 = eig_i(omega)``), as Breslin prescribes, from
the buoy-alone frequencies with the cable's static stiffness.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigvals
from scipy.optimize import root_scalar

from .._frozen import freeze_arrays
from ..bodies.buoy import Buoy

__all__ = ["BuoyResponse", "altered_matrix", "buoy_response", "natural_frequencies"]

DOFS = ("surge", "heave", "pitch")


@dataclass(frozen=True)
class BuoyResponse:
    """The moored buoy's response to waves at ``n`` frequencies.

    Attributes
    ----------
    rao : ndarray, shape (n, 3), complex
        Surge (m/m), heave (m/m) and pitch (rad/m) per unit wave amplitude.
    attachment_motion : ndarray, shape (n, 2), complex, m/m
    top_tension : ndarray, shape (n,), complex, N/m
        Effective-tension perturbation at the top per unit wave amplitude.
    matrix : ndarray, shape (n, 3, 3), complex
        The altered buoy matrix ``A'`` of eq. 85.
    """

    rao: np.ndarray
    attachment_motion: np.ndarray
    top_tension: np.ndarray
    matrix: np.ndarray

    def __post_init__(self):
        freeze_arrays(self)


def _mean_load_moment(buoy: Buoy, top_force) -> float:
    x_c, z_c = buoy.attachment
    return x_c * top_force[0] + z_c * top_force[1]


def altered_matrix(buoy: Buoy, omega, impedance, top_force) -> np.ndarray:
    """``A'`` of eq. 85 at ``omega`` (n,), with the cable impedance (n, 2, 2), (n, 3, 3).

    ``top_force`` is the mean force of the cable on the buoy ``(F0x, F0z)``, N.
    """
    omega = np.atleast_1d(np.asarray(omega, float))
    inertia, damping, stiffness, _ = buoy.matrices(omega)
    g = buoy.kinematics()
    w = omega[:, None, None]
    matrix = -(w**2) * inertia + 1j * w * damping + stiffness - g.T @ impedance @ g
    matrix[:, 2, 2] += _mean_load_moment(buoy, top_force)
    return matrix


def buoy_response(buoy: Buoy, omega, impedance, top_force, top_angle: float) -> BuoyResponse:
    """RAOs, attachment motion and top tension per unit wave amplitude.

    Parameters
    ----------
    buoy : Buoy
    omega : array_like, shape (n,), rad/s
    impedance : ndarray, shape (n, 2, 2)
        Force on the buoy by the cable per unit attachment displacement, N/m.
    top_force : (F0x, F0z), N
        Mean force of the cable on the buoy.
    top_angle : float, rad
        Equilibrium angle of the cable at the top.
    """
    omega = np.atleast_1d(np.asarray(omega, float))
    matrix = altered_matrix(buoy, omega, impedance, top_force)
    excitation = buoy.matrices(omega)[3]
    rao = np.linalg.solve(matrix, excitation[..., None])[..., 0]
    motion = np.einsum("ab,nb->na", buoy.kinematics(), rao)
    force = np.einsum("nab,nb->na", impedance, motion)
    tangent = np.array([np.cos(top_angle), np.sin(top_angle)])
    return BuoyResponse(rao, motion, -force @ tangent, matrix)


def natural_frequencies(
    buoy: Buoy,
    impedance_at: Callable[[float], np.ndarray],
    top_force,
    dofs=(0, 1, 2),
    tol: float = 1e-10,
) -> np.ndarray:
    """Undamped natural frequencies of the buoy on its cable (eq. 90), rad/s.

    Parameters
    ----------
    buoy : Buoy
    impedance_at : callable
        ``impedance_at(omega) -> (2, 2)``: the cable's force per unit displacement.
    top_force : (F0x, F0z), N
    dofs : sequence of int
        The buoy motions kept (``(1,)``: heave alone, Breslin's uncoupled eq. 90).

    Returns
    -------
    ndarray, shape (len(dofs),)
        Ascending; NaN where a mode has no positive stiffness.
    """
    dofs = list(dofs)
    g = buoy.kinematics()

    def eigen(omega: float) -> np.ndarray:
        inertia, _, stiffness, _ = buoy.matrices(np.array([omega]))
        cable = g.T @ impedance_at(omega) @ g
        k = stiffness[0] - cable.real
        k[2, 2] += _mean_load_moment(buoy, top_force)
        m = inertia[0]
        values = eigvals(k[np.ix_(dofs, dofs)], m[np.ix_(dofs, dofs)])
        return np.sort(values.real)

    start = eigen(1e-6)
    frequencies = np.full(len(dofs), np.nan)
    for mode, value in enumerate(start):
        if not value > 0:
            continue

        def mismatch(omega, mode=mode):
            squared = eigen(omega)[mode]
            return np.sqrt(squared) - omega if squared > 0 else -omega

        guess = np.sqrt(value)
        found = root_scalar(mismatch, x0=guess, x1=1.05 * guess, method="secant", xtol=tol * guess)
        if found.converged and found.root > 0:
            frequencies[mode] = found.root
    return frequencies
