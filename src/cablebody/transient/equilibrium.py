"""The exact steady tow of the discrete model: the initial state of a transient.

At constant speed every node moves with the ship, so each node's lumped loads balance the
tensions of its two links. Going from the free end upward (the order of Vaz & Patel's
Appendix B), node ``p`` knows the pull of the link below it, and the only unknown is the
angle of the link above: the tension of that link must point along it. That is one scalar
equation per node, solved to machine precision from the statics' angle as the first guess.
The heights of the elements (which the current may depend on) are those of the previous
sweep; a uniform stream needs a single sweep.

The result is the discrete model's own equilibrium, not the continuous cable's: starting
there, nothing moves at constant speed (tests/test_transient_equilibrium.py).
"""

from __future__ import annotations

import dataclasses
import math
from typing import NamedTuple

import numpy as np
from scipy.optimize import brentq

from ..speed_profiles import ConstantSpeed
from .errors import TransientError
from .model import LinkedElementModel

__all__ = ["DiscreteEquilibrium", "discrete_equilibrium", "statics_seed"]


class DiscreteEquilibrium(NamedTuple):
    """Steady tow of the linked-element model at one speed.

    Attributes
    ----------
    angle : ndarray, shape (n,), rad
        Element angles, from the towing point down (the model's order).
    tension : ndarray, shape (n,), N
        Link tensions, same order.
    speed : float
        Tow speed, m/s.
    sweeps : int
        Free-end-to-top sweeps needed (1 in a uniform stream).
    residual : float
        Largest angular acceleration left at the equilibrium, rad/s^2.
    """

    angle: np.ndarray
    tension: np.ndarray
    speed: float
    sweeps: int
    residual: float


def statics_seed(case, elements: int, equilibrium=None) -> np.ndarray:
    """First guess of the element angles: the statics' mean angles, from the top down.

    The statics (``equilibrium``, or solved here) is the continuous cable at the tow's
    initial speed. If it finds no equilibrium, the guess is ``pi/4`` everywhere and the
    sweep brackets each angle itself.
    """
    from ..statics import StaticsError, statics

    try:
        result = equilibrium if equilibrium is not None else statics(case)
    except StaticsError:
        return np.full(elements, math.pi / 4)
    return np.asarray(result.segments(elements).mean_angle, float)[::-1].copy()


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


def _node_angle(direction, seed: float, where: str) -> float:
    """Angle ``phi`` with ``direction(phi)`` pointing along ``phi`` (positive tension)."""

    def mismatch(phi: float) -> float:
        gx, gz = direction(phi)
        return _wrap(math.atan2(gz, gx) - phi)

    # Newton from the seed (finite-difference slope, damped steps); a scan if that fails.
    phi = seed
    for _ in range(60):
        value = mismatch(phi)
        slope = (mismatch(phi + 1e-7) - value) / 1e-7
        if abs(slope) < 1e-14:
            break
        update = -value / slope
        phi += max(-0.5, min(0.5, update))
        if abs(update) < 1e-15:
            break
    if abs(mismatch(phi)) < 1e-13:
        return phi
    grid = np.linspace(-math.pi, math.pi, 1441)
    values = np.array([mismatch(g) for g in grid])
    roots = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], values[:-1], values[1:], strict=True):
        if fa == 0.0:
            roots.append(a)
        elif fa * fb < 0 and abs(fa - fb) < 1.0:  # a sign change, not the wrap-around jump
            roots.append(brentq(mismatch, a, b, xtol=1e-15, rtol=4 * np.finfo(float).eps))
    if not roots:
        raise TransientError(f"no steady tow of the discrete cable at {where}")
    return min(roots, key=lambda r: abs(_wrap(r - seed)))


def discrete_equilibrium(
    model: LinkedElementModel, speed: float, seed: np.ndarray, max_sweeps: int = 100
) -> DiscreteEquilibrium:
    """The steady tow of ``model`` at ``speed`` (m/s), each node balanced exactly.

    Parameters
    ----------
    seed : ndarray, shape (n,)
        First guess of the element angles from the top down (e.g. :func:`statics_seed`).

    Raises
    ------
    TransientError
        If no steady tow exists (a link would need compression) or the sweeps do not settle.
    """
    n = model.elements
    length = model.element_length
    angle = np.asarray(seed, float).copy()
    tension = np.zeros(n)
    one = np.ones((1, 1))  # the model's loads take (n, k) arrays; here one element at a time

    def half_load(phi: float, height: float) -> tuple[float, float]:
        load = model.element_loads(
            complex(math.cos(phi), math.sin(phi)) * one, speed * one, height * one
        )
        return 0.5 * float(load[0, 0].real), 0.5 * float(load[0, 0].imag)

    for sweeps in range(1, max_sweeps + 1):  # noqa: B007 - reported
        node_z = model.top.imag - np.cumsum(length * np.sin(angle))
        mid_z = node_z + 0.5 * length * np.sin(angle)
        previous = angle.copy()
        body = complex(np.ravel(model.body_force(node_z[-1] * one, speed * one + 0j))[0])
        pull_x, pull_z = -body.real, -body.imag
        for e in range(n - 1, -1, -1):
            if e < n - 1:  # the link below, less the half of its element this node carries
                below_x, below_z = half_load(angle[e + 1], mid_z[e + 1])
                pull_x = tension[e + 1] * math.cos(angle[e + 1]) - below_x
                pull_z = tension[e + 1] * math.sin(angle[e + 1]) - below_z

            def direction(phi, px=pull_x, pz=pull_z, height=mid_z[e]):
                hx, hz = half_load(phi, height)
                return px - hx, pz - hz

            angle[e] = _node_angle(direction, angle[e], f"element {e + 1} from the top")
            gx, gz = direction(angle[e])
            tension[e] = gx * math.cos(angle[e]) + gz * math.sin(angle[e])
            if tension[e] <= 0:
                raise TransientError(
                    f"no steady tow at {speed:g} m/s: element {e + 1} from the top "
                    f"would need compression ({tension[e]:.4g} N)"
                )
        if model.case.fluid.has_uniform_current or np.max(np.abs(angle - previous)) < 1e-14:
            break
    else:
        raise TransientError(
            f"the steady tow of the discrete cable did not settle in {max_sweeps} sweeps"
        )
    steady = dataclasses.replace(model, profile=ConstantSpeed(value=speed))
    state = np.concatenate([angle, np.zeros(n)])
    residual = float(np.max(np.abs(steady.rhs(0.0, state))))
    return DiscreteEquilibrium(angle, tension, float(speed), sweeps, residual)
