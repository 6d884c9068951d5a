"""Prescribed motions of the top end and of the supports' frame.

A motion is any callable ``motion(t) -> (position, velocity)`` or ``(position, velocity,
acceleration)``, 3-vectors in m, m/s, m/s^2 (an acceleration not given is found by
central differences of the velocity). :class:`HarmonicMotion` is the usual one: a small
harmonic motion about a point, faded in smoothly so that the run starts from rest.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ...errors import InputError

__all__ = ["HarmonicMotion", "evaluate_motion"]

#: Half-width of the central difference of a motion's velocity, s.
_DIFFERENCE = 1e-4


def evaluate_motion(motion: Callable, t: float, name: str = "motion"):
    """``(position, velocity, acceleration)`` of ``motion`` at ``t``, each a (3,) array.

    Raises
    ------
    InputError
        If ``motion`` does not return two or three 3-vectors of finite numbers.
    """
    values = _checked(motion(t), name, t)
    if len(values) == 3:
        return values
    position, velocity = values
    later = _checked(motion(t + _DIFFERENCE), name, t)[1]
    earlier = _checked(motion(t - _DIFFERENCE), name, t)[1]
    return position, velocity, (later - earlier) / (2 * _DIFFERENCE)


def _checked(values, name: str, t: float):
    try:
        arrays = tuple(np.asarray(v, float).reshape(3) for v in values)
    except (TypeError, ValueError):
        raise InputError(
            f"{name}: expected (position, velocity[, acceleration]), each 3 numbers, at "
            f"t = {t:.6g} s, got {values!r}"
        ) from None
    if len(arrays) not in (2, 3) or not np.isfinite(np.array(arrays)).all():
        raise InputError(
            f"{name}: expected 2 or 3 finite 3-vectors (position, velocity[, acceleration]) at "
            f"t = {t:.6g} s, got {values!r}"
        )
    return arrays


@dataclass(frozen=True)
class HarmonicMotion:
    """``origin + Re(amplitude exp(i omega t)) w(t)``, faded in over ``ramp`` seconds.

    The fade ``w`` rises from 0 to 1 as the quintic ``x^3 (10 - 15 x + 6 x^2)``,
    ``x = t / ramp``, whose first two derivatives vanish at both ends: the end starts from
    rest at ``origin``, and its position, velocity and acceleration are continuous (a jump
    of acceleration would ring the line's stiff axial modes).

    Parameters
    ----------
    origin : (3,) array_like, m
    amplitude : (3,) array_like of complex, m
        Complex amplitudes of x, y, z: ``|A|`` and phase ``arg A``.
    omega : float, rad/s
    ramp : float, s
        0: no fade (the motion starts at full amplitude).
    """

    origin: tuple[float, float, float]
    amplitude: tuple[complex, complex, complex]
    omega: float
    ramp: float = 0.0

    def __post_init__(self):
        if not (math.isfinite(self.omega) and self.omega > 0):
            raise InputError(f"omega: expected a positive angular frequency, got {self.omega!r}")
        if not (math.isfinite(self.ramp) and self.ramp >= 0):
            raise InputError(f"ramp: expected a duration >= 0, got {self.ramp!r}")

    def __call__(self, t: float):
        origin = np.asarray(self.origin, float)
        amplitude = np.asarray(self.amplitude, complex)
        w = self.omega
        phasor = amplitude * np.exp(1j * w * t)
        x, dx, ddx = phasor.real, (1j * w * phasor).real, (-(w**2) * phasor).real
        fade, dfade, ddfade = self._fade(t)
        return (
            origin + fade * x,
            fade * dx + dfade * x,
            fade * ddx + 2 * dfade * dx + ddfade * x,
        )

    def _fade(self, t: float) -> tuple[float, float, float]:
        if self.ramp == 0 or t >= self.ramp:
            return 1.0, 0.0, 0.0
        if t <= 0:
            return 0.0, 0.0, 0.0
        x, r = t / self.ramp, self.ramp
        return (
            x**3 * (10 - 15 * x + 6 * x**2),
            30 * x**2 * (1 - x) ** 2 / r,
            60 * x * (1 - x) * (1 - 2 * x) / r**2,
        )
