"""The result of a statics solve: shape and tension along the cable, end forces, segments."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from .._frozen import freeze_arrays
from ..case import Case, Configuration

__all__ = ["Segments", "StaticsResult"]

# A profile maps unstretched arc lengths s (m, from the bottom end) to the rows
# (x, z, tension, angle), shape (4, len(s)).
Profile = Callable[[np.ndarray], np.ndarray]

_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(12)


@dataclass(frozen=True)
class Segments:
    """The cable cut into straight segments of its equilibrium (DeLaurier, TN 68 section 3).

    Attributes
    ----------
    start, length : ndarray, shape (n,), m
        Arc length of each segment's lower end (from the bottom of the cable) and length.
    mean_angle : ndarray, shape (n,), rad
        Arc-length mean of the tangent angle from the horizontal over the segment.
    mean_tension : ndarray, shape (n,), N
        Arc-length mean of the (effective) tension.
    tension_gradient : ndarray, shape (n,), N/m
        ``(T_upper - T_lower) / length``: the mean ``dT/ds`` over the segment.
    """

    start: np.ndarray
    length: np.ndarray
    mean_angle: np.ndarray
    mean_tension: np.ndarray
    tension_gradient: np.ndarray

    def __post_init__(self):
        freeze_arrays(self)

    def __len__(self) -> int:
        return len(self.length)

    def to_dataset(self):
        """The segments as an :class:`xarray.Dataset` over ``segment``, units in attrs."""
        from ..io.statics import segments_dataset

        return segments_dataset(self)


@dataclass(frozen=True)
class StaticsResult:
    """Equilibrium of a cable in the vertical plane of the stream.

    Conventions (docs/theory/statics.md): x horizontal, z up; arc length ``s`` (unstretched)
    runs from the bottom end (free end, towed body or anchor) to the top end (towing point,
    tethered body or fairlead); ``angle`` is that of the tangent, pointing from bottom to top,
    from the +x axis; ``tension`` is the effective tension (docs/theory/statics.md section 3).

    Attributes
    ----------
    case : Case
    arc_length, x, z, tension, angle : ndarray, shape (n,)
        Samples along the cable, m, m, m, N, rad.
    length_on_seabed : float
        Length of line resting on the seabed, m (0 unless the case has a seabed).
    solver : str
        ``"catenary"`` (closed form) or ``"shooting"`` (integrated cable equations).
    iterations : int
        Iterations of the end-condition solve.
    residual : float
        Final end-condition mismatch, m (0 when no iteration was needed).
    """

    case: Case
    arc_length: np.ndarray
    x: np.ndarray
    z: np.ndarray
    tension: np.ndarray
    angle: np.ndarray
    length_on_seabed: float
    solver: str
    iterations: int
    residual: float
    profile: Profile = field(repr=False, compare=False)

    def __post_init__(self):
        freeze_arrays(self)

    # ----------------------------------------------------------------- end values
    @property
    def configuration(self) -> Configuration:
        return self.case.configuration

    @property
    def top_tension(self) -> float:
        """Tension at the top end (towing point, tethered body or fairlead), N."""
        return float(self.tension[-1])

    @property
    def top_angle(self) -> float:
        """Angle of the tangent at the top end from the horizontal, rad."""
        return float(self.angle[-1])

    @property
    def bottom_tension(self) -> float:
        """Tension at the bottom end (free end, towed body or anchor), N."""
        return float(self.tension[0])

    @property
    def bottom_angle(self) -> float:
        """Angle of the tangent at the bottom end from the horizontal, rad."""
        return float(self.angle[0])

    @property
    def top_force(self) -> np.ndarray:
        """Force of the cable on the top support, ``(F_x, F_z)`` in N."""
        return -self.top_tension * np.array([np.cos(self.top_angle), np.sin(self.top_angle)])

    @property
    def bottom_force(self) -> np.ndarray:
        """Force of the cable on the bottom support or body, ``(F_x, F_z)`` in N."""
        return self.bottom_tension * np.array(
            [np.cos(self.bottom_angle), np.sin(self.bottom_angle)]
        )

    @property
    def layback(self) -> float:
        """Horizontal distance from the bottom end to the top end, ``x_top - x_bottom``, m."""
        return float(self.x[-1] - self.x[0])

    @property
    def depth(self) -> float:
        """Height of the top end above the bottom end, ``z_top - z_bottom``, m."""
        return float(self.z[-1] - self.z[0])

    @property
    def wall_tension(self) -> np.ndarray:
        """True (wall) tension ``T = T_e + rho g A (z - z_surface)``, N."""
        fluid = self.case.fluid
        area = self.case.cable.area
        return self.tension + fluid.density * fluid.gravity * area * (self.z - fluid.free_surface)

    # ----------------------------------------------------------------- along the cable
    def at(self, s) -> np.ndarray:
        """``(x, z, tension, angle)`` at arc lengths ``s`` (m from the bottom), shape (4, m)."""
        return self.profile(np.atleast_1d(np.asarray(s, float)))

    def segments(self, n: int) -> Segments:
        """The cable as ``n`` equal segments with their mean angle, tension and gradient."""
        if int(n) != n or n < 1:
            raise ValueError(f"segments: n must be a positive integer, got {n!r}")
        n = int(n)
        edges = np.linspace(0.0, self.case.cable.length, n + 1)
        lower, upper = edges[:-1], edges[1:]
        half = 0.5 * (upper - lower)
        nodes = (lower + half)[:, None] + half[:, None] * _GAUSS_NODES[None, :]
        _, _, tension, angle = self.profile(nodes.ravel())
        weights = 0.5 * _GAUSS_WEIGHTS
        mean_tension = (tension.reshape(n, -1) * weights).sum(axis=1)
        mean_angle = (angle.reshape(n, -1) * weights).sum(axis=1)
        end_tension = self.profile(edges)[2]
        return Segments(
            start=lower,
            length=upper - lower,
            mean_angle=mean_angle,
            mean_tension=mean_tension,
            tension_gradient=np.diff(end_tension) / (upper - lower),
        )

    # ----------------------------------------------------------------- output
    def summary(self) -> dict[str, float]:
        """End values in SI, the keys of ``cablebody statics --json``."""
        out = {
            "configuration": self.configuration.value,
            "top_tension": self.top_tension,
            "top_angle": self.top_angle,
            "bottom_tension": self.bottom_tension,
            "bottom_angle": self.bottom_angle,
            "layback": self.layback,
            "depth": self.depth,
        }
        if self.case.seabed is not None:
            out["length_on_seabed"] = self.length_on_seabed
        return out

    def to_dataset(self):
        """The result as an :class:`xarray.Dataset` over arc length, units in attrs."""
        from ..io.statics import statics_dataset

        return statics_dataset(self)

    def plot(self, ax=None, **kwargs):
        """Cable shape coloured by tension (see :func:`cablebody.plotting.statics.plot_shape`)."""
        from ..plotting.statics import plot_shape

        return plot_shape(self, ax=ax, **kwargs)
