"""The result of a statics solve: shape and tension along the cable, end forces, segments."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from .._frozen import freeze_arrays, read_only
from ..case import Case, Configuration

__all__ = ["Joint", "Segments", "StaticsResult"]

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
class Joint:
    """A point of the line where its properties or loads change: a joint between sections,
    or an attachment (clump weight, float, mid-line body).

    Attributes
    ----------
    s : float
        Arc length from the bottom end, m.
    kind : str
        ``"joint"`` (between two sections), or the attachment's ``"mass"``, ``"float"`` or
        ``"body"``.
    name : str
        ``"joint 0-1"`` (between sections 0 and 1) or the attachment's name.
    position : (3,) ndarray
        ``(x, y, z)``, m.
    tension_below, tension_above : float
        Effective tension just below and just above the point, N (equal at a plain joint;
        an attachment's load makes them differ).
    """

    s: float
    kind: str
    name: str
    position: np.ndarray
    tension_below: float
    tension_above: float

    @property
    def tension(self) -> float:
        """The larger of the two tensions at the point, N (the one a connector must carry)."""
        return max(self.tension_below, self.tension_above)

    def summary(self) -> dict:
        """``{"s", "x", "y", "z", "tension", ...}`` in SI, for ``statics --json``."""
        x, y, z = (float(v) for v in self.position)
        return {
            "s": float(self.s),
            "kind": self.kind,
            "name": self.name,
            "x": x,
            "y": y,
            "z": z,
            "tension": self.tension,
            "tension_below": float(self.tension_below),
            "tension_above": float(self.tension_above),
        }


@dataclass(frozen=True)
class StaticsResult:
    """Equilibrium of a line in a stream, in the vertical plane or in three dimensions.

    Conventions (docs/theory/statics.md): x horizontal, z up; arc length ``s`` (unstretched)
    runs from the bottom end (free end, towed body or anchor) to the top end (towing point,
    tethered body or fairlead); ``angle`` is that of the tangent, pointing from bottom to top,
    from the +x axis; ``tension`` is the effective tension (docs/theory/statics.md section 3).

    The end values are part of the answer; the samples along the cable (``arc_length``,
    ``x``, ``z``, ``tension``, ``angle``) are computed from the dense ``profile`` the first
    time one is read, unless the solver already has them (the closed-form catenary does
    not need them to check its answer, and they cost several times its solve).

    Attributes
    ----------
    case : Case
    length_on_seabed : float
        Length of line resting on the seabed, m (0 unless the case has a seabed).
    solver : str
        ``"catenary"`` (closed form) or ``"shooting"`` (integrated cable equations).
    iterations : int
        Iterations of the end-condition solve.
    residual : float
        Final end-condition mismatch, m (0 when no iteration was needed).
    profile : callable
        ``profile(s)`` -> ``(x, z, tension, angle)`` at arc lengths ``s`` (m from the
        bottom), shape ``(4, len(s))``; the solvers' profiles also have
        ``profile.shape(s)`` -> ``(x, y, z, tension, t_x, t_y, t_z)``, shape ``(7, len(s))``
        (a plain function is a line in the plane ``y = 0``).
    ends : ndarray, shape (4, 2)
        ``(x, z, tension, angle)`` at the bottom (column 0) and top (column 1) ends.
    samples : ndarray, shape (4, n), optional
        ``profile(arc_length)``, when the solver has it.
    joints : tuple of Joint
        Every section joint and attachment, bottom to top (the solver's profile carries
        them: ``profile.joints``).
    arc_length, x, z, tension, angle : ndarray, shape (n,)
        Samples along the cable at ``case.statics.points`` equally spaced arc lengths,
        m, m, m, N, rad (read-only).
    """

    case: Case
    length_on_seabed: float
    solver: str
    iterations: int
    residual: float
    profile: Profile = field(repr=False, compare=False)
    ends: np.ndarray = field(repr=False)
    samples: np.ndarray | None = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        # The two array fields, frozen by name (freeze_arrays' loop over the fields costs
        # as much as a closed-form catenary solve).
        object.__setattr__(self, "ends", read_only(np.asarray(self.ends, float)))
        if self.samples is not None:
            object.__setattr__(self, "samples", read_only(np.asarray(self.samples, float)))

    # ----------------------------------------------------------------- samples
    @cached_property
    def arc_length(self) -> np.ndarray:
        """Arc lengths of the samples from the bottom end, m, shape (n,)."""
        if self.samples is not None:
            count = self.samples.shape[1]
        else:
            count = self.case.statics.points
        return read_only(np.linspace(0.0, self.line.length, count))

    @cached_property
    def _sampled(self) -> np.ndarray:
        if self.samples is not None:
            return self.samples
        return read_only(np.asarray(self.profile(self.arc_length), float))

    @property
    def x(self) -> np.ndarray:
        """Horizontal position of the samples, m, shape (n,)."""
        return self._sampled[0]

    @property
    def z(self) -> np.ndarray:
        """Height of the samples, m (up), shape (n,)."""
        return self._sampled[1]

    @property
    def tension(self) -> np.ndarray:
        """Effective tension at the samples, N, shape (n,)."""
        return self._sampled[2]

    @property
    def angle(self) -> np.ndarray:
        """Tangent angle at the samples from +x, rad, shape (n,)."""
        return self._sampled[3]

    # ----------------------------------------------------------------- in three dimensions
    @property
    def line(self):
        """The SI record of the case's line (:class:`cablebody.line.Line`)."""
        from ..line import line_of

        return line_of(self.case)

    @property
    def planar(self) -> bool:
        """True when the equilibrium lies in the vertical plane ``y = const`` (x-z)."""
        return self.line.planar

    @cached_property
    def _shape_samples(self) -> np.ndarray:
        return read_only(self.shape(self.arc_length))

    @property
    def y(self) -> np.ndarray:
        """Lateral position of the samples, m, shape (n,) (constant for a planar line)."""
        return self._shape_samples[1]

    @cached_property
    def tangent(self) -> np.ndarray:
        """Unit tangent at the samples, bottom to top, shape (n, 3)."""
        return read_only(np.ascontiguousarray(self._shape_samples[4:7].T))

    def shape(self, s) -> np.ndarray:
        """``(x, y, z, tension, t_x, t_y, t_z)`` at arc lengths ``s`` (m from the bottom),
        shape (7, m): the position, effective tension and unit tangent (bottom to top). At
        a joint or attachment, the value just above it."""
        s = np.atleast_1d(np.asarray(s, float))
        shape = getattr(self.profile, "shape", None)
        if shape is not None:
            return shape(s)
        x, z, tension, angle = self.profile(s)  # a line in the plane y = 0
        zeros = np.zeros_like(x)
        return np.vstack([x, zeros, z, tension, np.cos(angle), zeros, np.sin(angle)])

    @cached_property
    def joints(self) -> tuple[Joint, ...]:
        """Every section joint and attachment, bottom to top (:class:`Joint`)."""
        return tuple(getattr(self.profile, "joints", ()))

    @property
    def touchdown(self) -> np.ndarray | None:
        """``(x, y, z)`` where the line leaves the seabed, m (None if none rests on it)."""
        if self.length_on_seabed <= 0.0:
            return None
        return read_only(self.shape(self.length_on_seabed)[:3, 0])

    @property
    def layback_y(self) -> float:
        """Lateral distance from the bottom end to the top end, ``y_top - y_bottom``, m."""
        return float(self.y[-1] - self.y[0])

    # ----------------------------------------------------------------- end values
    @property
    def configuration(self) -> Configuration:
        return self.case.configuration

    @property
    def top_tension(self) -> float:
        """Tension at the top end (towing point, tethered body or fairlead), N."""
        return float(self.ends[2, 1])

    @property
    def top_angle(self) -> float:
        """Angle of the tangent at the top end from the horizontal, rad."""
        return float(self.ends[3, 1])

    @property
    def bottom_tension(self) -> float:
        """Tension at the bottom end (free end, towed body or anchor), N."""
        return float(self.ends[2, 0])

    @property
    def bottom_angle(self) -> float:
        """Angle of the tangent at the bottom end from the horizontal, rad."""
        return float(self.ends[3, 0])

    @property
    def top_force(self) -> np.ndarray:
        """Force of the cable on the top support, ``(F_x, F_z)`` in N (of a line out of the
        x-z plane, the x and z components of ``-T t`` at the top)."""
        if not self.planar:
            return -self._end_force(self.line.length)
        return -self.top_tension * np.array([np.cos(self.top_angle), np.sin(self.top_angle)])

    @property
    def bottom_force(self) -> np.ndarray:
        """Force of the cable on the bottom support or body, ``(F_x, F_z)`` in N (of a line
        out of the x-z plane, the x and z components of ``T t`` at the bottom)."""
        if not self.planar:
            return self._end_force(0.0)
        return self.bottom_tension * np.array(
            [np.cos(self.bottom_angle), np.sin(self.bottom_angle)]
        )

    def _end_force(self, s: float) -> np.ndarray:
        row = self.shape(s)[:, 0]
        return row[3] * row[[4, 6]]

    @property
    def layback(self) -> float:
        """Horizontal distance from the bottom end to the top end, ``x_top - x_bottom``, m."""
        return float(self.ends[0, 1] - self.ends[0, 0])

    @property
    def depth(self) -> float:
        """Height of the top end above the bottom end, ``z_top - z_bottom``, m."""
        return float(self.ends[1, 1] - self.ends[1, 0])

    @property
    def wall_tension(self) -> np.ndarray:
        """True (wall) tension ``T = T_e + rho g A (z - z_surface)``, N."""
        line = self.line
        area = np.pi * line.per_length("diameter", self.arc_length) ** 2 / 4
        return self.tension + line.density * line.gravity * area * (self.z - line.free_surface)

    # ----------------------------------------------------------------- along the cable
    def at(self, s) -> np.ndarray:
        """``(x, z, tension, angle)`` at arc lengths ``s`` (m from the bottom), shape (4, m)."""
        return self.profile(np.atleast_1d(np.asarray(s, float)))

    def segments(self, n: int) -> Segments:
        """The cable as ``n`` equal segments with their mean angle, tension and gradient."""
        if int(n) != n or n < 1:
            raise ValueError(f"segments: n must be a positive integer, got {n!r}")
        n = int(n)
        edges = np.linspace(0.0, self.line.length, n + 1)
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

    def stiffness(self):
        """The end stiffness of a two-point line (a ``LineStiffness``: the 6x6 matrix, N/m,
        and the end forces), computed when asked: :func:`.stiffness.line_stiffness`."""
        from .stiffness import line_stiffness

        return line_stiffness(self)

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

    def _repr_html_(self) -> str:
        """The summary as an HTML table, for Jupyter (:func:`cablebody.io.html.to_html`)."""
        from ..io.html import to_html

        return to_html(self)

    def to_dataset(self):
        """The result as an :class:`xarray.Dataset` over arc length, units in attrs."""
        from ..io.statics import statics_dataset

        return statics_dataset(self)

    def plot(self, ax=None, kind: str = "shape", **kwargs):
        """Draw the result with :mod:`cablebody.plotting.statics`; writes nothing.

        Parameters
        ----------
        ax : matplotlib Axes, sequence of Axes or Figure, optional
            Where to draw; a new pyplot figure if not given.
        kind : {"shape", "plan", "3d", "tension", "overview"}
            ``"shape"``: the elevation coloured by tension, an Axes; ``"plan"``: the plan
            view, an Axes; ``"3d"``: a 3D view, a 3D Axes; ``"tension"``: tension and angle
            along the line, an array of two Axes; ``"overview"``: all of them that apply,
            an array of Axes (:func:`cablebody.plotting.statics.plot`).
        **kwargs
            Passed to the plotting function (e.g. ``title="case name"``).
        """
        from ..plotting import statics as plots

        return plots.plot(self, ax=ax, kind=kind, **kwargs)
