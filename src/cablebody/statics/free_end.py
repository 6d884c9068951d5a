"""The free end of a towed cable: its critical angle and the series that starts the
integration a short way up from it (docs/theory/statics.md, section 6.1).

At a free end the tension is zero and the normal balance ``T t' = N`` is singular; the
regular solution leaves it along the critical direction, where the normal load ``N``
vanishes. For an isotropic cylinder in a horizontal stream that direction lies in the
vertical plane of the local relative stream, so the planar critical angle and series apply
in that plane; a 3D line adds the rate at which its tangent leaves the plane (a current
that veers with depth).
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

from ..errors import NumericalError
from .equations import CableEquations, SpatialEquations
from .errors import NoEquilibriumError, SlackCableError

__all__ = ["critical_angle", "free_end_start"]

#: Fraction of the length over which the free end's series start replaces the ODE.
_FREE_END_START = 1e-6

#: Steps of the central differences of the normal load: in the angle (rad) and in the
#: height (relative to the length).
_ANGLE_STEP = 1e-7
_HEIGHT_STEP = 1e-4


def critical_angle(eqs: CableEquations, z: float) -> float:
    """Angle at which a free end carries no normal load: ``w' cos(phi) = f_n`` (rad).

    Vaz & Patel eq. 13a for the quadratic law: ``sin^2(phi)/cos(phi) = (H/V)^2``.
    """
    if eqs.weight <= 0:
        raise NoEquilibriumError(
            "a towed cable with a free end needs a positive weight in the fluid "
            f"(got {eqs.weight:.6g} N/m): a buoyant cable would rise above the towing point"
        )
    stream = float(eqs.stream(z))
    if stream == 0.0:
        return math.pi / 2
    # The net normal load is w' > 0 at phi = 0 and -w' at phi = pi, and at pi/2 it has the
    # sign of the stream: one root on the downstream side.
    lower, upper = (0.0, math.pi / 2) if stream < 0 else (math.pi / 2, math.pi)
    return brentq(lambda phi: eqs.normal_balance(z, phi), lower, upper, xtol=1e-15, rtol=1e-15)


def _free_end_start(eqs: CableEquations, z: float, length: float):
    """State a short way up from a free end, from the series ``T ~ T' s``, ``phi ~ phi_c + phi' s``.

    At the free end ``T = 0`` and the normal balance is singular; the regular solution has
    ``T'(0) = w' sin(phi_c) - f_t`` and
    ``phi'(0) = (N_z sin(phi_c) - T'(0) f_n / EA) / (T'(0) - N_phi)``, with
    ``N(phi, z) = w' cos(phi) - f_n`` (docs/theory/statics.md, section 6.1); the ``1/EA``
    term is the drag on the stretch, which bows an elastic towed cable.

    Returns
    -------
    s0 : float
        Arc length of the start, m.
    bottom, start : ndarray
        The states ``(x, z, T, phi)`` at the free end and at ``s0``.
    """
    phi_c = critical_angle(eqs, z)
    f_t, f_n = eqs.loads(z, phi_c)
    tension_rate = eqs.weight * math.sin(phi_c) - f_t
    if not all(map(math.isfinite, (f_t, f_n, tension_rate))):
        raise NumericalError(
            f"the fluid load at the free end overflowed (tangential {f_t:.6g} N/m, normal "
            f"{f_n:.6g} N/m, stream {float(eqs.stream(z)):.6g} m/s): the input is beyond "
            "floating-point range"
        )
    if tension_rate <= 0 and f_t <= 0:
        # w' sin(phi_c) - f_t > 0 whenever phi_c is in (0, pi): a rate <= 0 without a
        # tangential drag means phi_c rounded to 0 or pi, not a slack cable.
        raise NumericalError(
            f"the free end's critical angle ({phi_c:.3g} rad) is below floating-point "
            f"resolution: the stream ({float(eqs.stream(z)):.6g} m/s) is too strong for the "
            f"cable's weight ({eqs.weight:.6g} N/m) to be resolved"
        )
    if tension_rate <= 0:
        raise SlackCableError(
            "the tension would fall going up from the free end: the stream pushes the "
            "cable down its length faster than its weight pulls it",
            arc_length=0.0,
        )
    step = _ANGLE_STEP
    n_phi = (eqs.normal_balance(z, phi_c + step) - eqs.normal_balance(z, phi_c - step)) / (2 * step)
    dz = _HEIGHT_STEP * max(length, 1.0)
    n_z = (eqs.normal_balance(z + dz, phi_c) - eqs.normal_balance(z - dz, phi_c)) / (2 * dz)
    phi_rate = (n_z * math.sin(phi_c) - tension_rate * f_n * eqs.compliance) / (
        tension_rate - n_phi
    )
    s0 = _FREE_END_START * length
    bottom = np.array([0.0, z, 0.0, phi_c])
    stretch = 1.0  # zero tension at the end
    start = np.array(
        [
            stretch * math.cos(phi_c) * s0,
            z + stretch * math.sin(phi_c) * s0,
            tension_rate * s0,
            phi_c + phi_rate * s0,
        ]
    )
    return s0, bottom, start


def free_end_start(eqs: CableEquations | SpatialEquations, z: float, length: float):
    """The free end at height ``z`` and the state at ``s0`` a short way up (m), in the
    equations' form: ``(s0, bottom, start)``.

    In 3D, the planar series of :func:`_free_end_start` in the vertical plane of the
    relative stream ``U`` at the end (unit horizontal ``e``) gives the tension and the
    in-plane angle; the out-of-plane rotation rate of the tangent towards
    ``e_2 = e_z x e`` is, from ``T t' = N`` at first order in ``s`` (``N_2 = 0`` in the
    plane, and ``dN_2/da_1 = 0`` by the plane's mirror symmetry),
    ``a_2' = sin(phi_c) dN_2/dz / (T' - dN_2/da_2)``, with ``N_2`` the load along ``e_2``
    and ``a_2`` a tilt of the tangent towards it.
    """
    if isinstance(eqs, CableEquations):
        return _free_end_start(eqs, z, length)
    ux, uy, _ = eqs.stream(z)
    speed = math.hypot(ux, uy)
    e = np.array([ux / speed, uy / speed, 0.0]) if speed > 0.0 else np.array([1.0, 0.0, 0.0])
    e2 = np.array([-e[1], e[0], 0.0])
    plane = CableEquations(
        weight=eqs.weight,
        compliance=eqs.compliance,
        density=eqs.density,
        diameter=eqs.diameter,
        drag=eqs.drag,
        stream=lambda height: float(np.dot(eqs.stream(height), e)),
        uniform=eqs.uniform,
    )
    s0, bottom, start = _free_end_start(plane, z, length)
    phi_c = bottom[3]
    t_c = math.cos(phi_c) * e + np.array([0.0, 0.0, math.sin(phi_c)])

    def lateral(height: float, tilt: float) -> float:
        """The normal load along ``e_2`` at zero tension, N/m."""
        t = t_c + tilt * e2
        t /= np.linalg.norm(t)
        load = np.array(eqs.fluid_load(height, *t))
        rate = np.array([0.0, 0.0, eqs.weight]) - load
        return float(np.dot(rate - np.dot(rate, t) * t, e2))

    dz = _HEIGHT_STEP * max(length, 1.0)
    n_z = (lateral(z + dz, 0.0) - lateral(z - dz, 0.0)) / (2 * dz)
    n_tilt = (lateral(z, _ANGLE_STEP) - lateral(z, -_ANGLE_STEP)) / (2 * _ANGLE_STEP)
    tension_rate = start[2] / s0
    tilt_rate = math.sin(phi_c) * n_z / (tension_rate - n_tilt)
    xi, height, tension, phi = start
    tangent = math.cos(phi) * e + np.array([0.0, 0.0, math.sin(phi)]) + tilt_rate * s0 * e2
    tangent /= np.linalg.norm(tangent)
    spatial_bottom = np.concatenate([[0.0, 0.0, z, 0.0], t_c])
    spatial_start = np.concatenate([xi * e + [0.0, 0.0, height], [tension], tangent])
    return s0, spatial_bottom, spatial_start
