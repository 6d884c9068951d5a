"""The linearised cable of one equilibrium: the object the stability and frequency analyses use."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..statics.result import StaticsResult
from .coefficients import Equilibrium, Stations, segment_stations, stations_at
from .drag import DragDerivatives
from .errors import LinearisationError
from .magnus import magnus_response
from .transfer import EndResponse, ode_response, segment_response

__all__ = ["METHODS", "LinearCable"]

#: The ways of transferring the state along the cable (see :mod:`cablebody.linear.transfer`).
METHODS = ("segments", "magnus", "ode")


@dataclass(frozen=True)
class LinearCable:
    """First-order perturbation of a cable about its statics equilibrium.

    Build it with :meth:`from_statics`. All quantities SI; perturbations vary as
    ``exp(lambda t)`` with complex ``lambda`` (``i omega`` for a frequency response).

    Attributes
    ----------
    equilibrium : Equilibrium
    drag : {"jacobian", "breslin"}
        Linearisation of the drag (:mod:`cablebody.linear.drag`).
    rotating_stream : bool
        Include Breslin's added-mass force of the stream whose normal component changes
        as the element turns (App. A, eq. A21; off by default, as in DeLaurier and in the
        transient model).

    The string tension is the effective tension (Breslin's Table 2, with the curvature
    terms of the static pressure); ``from_statics(..., wall_tension=True)`` uses the wall
    tension instead, Breslin's Table 1 as he computed with it.
    """

    equilibrium: Equilibrium
    drag: str = "jacobian"
    rotating_stream: bool = False

    @classmethod
    def from_statics(
        cls,
        result: StaticsResult,
        drag: str = "jacobian",
        rotating_stream: bool = False,
        wall_tension: bool = False,
    ) -> LinearCable:
        """The linearised cable about ``result`` (a :class:`StaticsResult`).

        ``wall_tension=True``: Breslin's Table 1 (wall tension as the string tension, no
        static-pressure curvature terms) instead of Table 2 (effective tension, default).

        Raises
        ------
        LinearisationError
            If part of the line rests on the seabed (not modelled), or ``drag`` is unknown.
        """
        if drag not in ("jacobian", "breslin"):
            raise LinearisationError(
                f"drag linearisation {drag!r}: expected 'jacobian' or 'breslin' "
                "(the amplitude-dependent 'equivalent' one is cablebody.linear.equivalent)"
            )
        equilibrium = Equilibrium.from_statics(result, wall_tension=wall_tension)
        return cls(equilibrium, drag, bool(rotating_stream))

    @property
    def length(self) -> float:
        return self.equilibrium.constants.length

    def segments(self, n: int) -> Stations:
        """DeLaurier's ``n`` constant-coefficient segments of this cable."""
        return segment_stations(self.equilibrium, n, self.drag)

    def stations(self, s) -> Stations:
        """The exact coefficients at arc lengths ``s`` (m from the bottom)."""
        return stations_at(self.equilibrium, s, self.drag)

    def end_response(
        self,
        growth_rate,
        at: str = "top",
        plane: str = "in-plane",
        method: str = "segments",
        segments: int = 64,
        rtol: float = 1e-8,
        points: int = 33,
        drag_derivatives: DragDerivatives | None = None,
    ) -> EndResponse:
        """The response at one end (``at``) with the other end fixed, for many ``lambda``.

        Parameters
        ----------
        growth_rate : complex or array_like, shape (m,), 1/s
            ``lambda``; ``1j * omega`` for harmonic motion.
        at : {"top", "bottom"}
            The end that moves (and carries the body): ``"top"`` for a buoy on a mooring
            or a tethered body, ``"bottom"`` for a towed body below a fixed towing point.
        plane : {"in-plane", "lateral"}
            In the vertical plane of the stream (``x, z``), or out of it (``y``).
        method : {"segments", "magnus", "ode"}
            Constant coefficients on ``segments`` equal segments (exact ``expm`` each,
            DeLaurier TN 68; error ~ 1/n^2), or the exact-coefficient ODE to ``rtol``:
            by a fourth-order Magnus integrator that refines its grid per growth rate
            (``points`` coarse steps, the stations of ``states``), or by ``solve_ivp``
            (``points`` stations; slower, the independent check).
        drag_derivatives : DragDerivatives, optional
            Replace the drag derivatives of the segments (one row per segment), e.g. by
            an amplitude-dependent equivalent linearisation.

        Returns
        -------
        EndResponse
            ``.impedance`` (force on the end's support per unit end displacement,
            ``(m, 2, 2)`` or ``(m, 1, 1)``), the bases ``.displacement`` and ``.force``,
            and ``.states(d)`` along the cable.
        """
        if method == "segments":
            stations = self.segments(segments)
            if drag_derivatives is not None:
                stations = stations.with_drag(drag_derivatives)
            return segment_response(
                growth_rate, stations, self.equilibrium, plane, at, self.rotating_stream
            )
        if drag_derivatives is not None:
            raise LinearisationError("drag_derivatives apply to the 'segments' method only")
        if method == "magnus":
            return magnus_response(
                growth_rate,
                self.equilibrium,
                self.drag,
                plane,
                at,
                self.rotating_stream,
                rtol=rtol,
                steps=points,
            )
        if method == "ode":
            return ode_response(
                growth_rate,
                self.equilibrium,
                self.drag,
                plane,
                at,
                self.rotating_stream,
                rtol=rtol,
                points=points,
            )
        raise LinearisationError(f"method {method!r}: expected one of {METHODS}")

    def end_impedance(self, growth_rate, at: str = "top", plane: str = "in-plane", **options):
        """Force on the end's support per unit end displacement, shape ``(m, k, k)``, N/m.

        Shorthand for ``end_response(...).impedance`` (same options).
        """
        return self.end_response(growth_rate, at=at, plane=plane, **options).impedance

    def quasi_static_stiffness(self, at: str = "top", **options) -> np.ndarray:
        """``-impedance`` at ``lambda = 0``: the end's static stiffness matrix, N/m (2 x 2).

        The sign of :meth:`CatenarySolution.stiffness` and MoorPy's ``Line.KB``.
        """
        return -self.end_impedance(np.array([0.0]), at=at, **options)[0]
