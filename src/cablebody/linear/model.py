"""The linearised cable of one equilibrium: the object the stability and frequency analyses use."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..statics.result import StaticsResult
from .coefficients import Equilibrium, Stations, segment_stations, stations_at
from .drag import DragDerivatives
from .errors import LinearInputError
from .transfer import EndResponse, Transfer, TransferOptions, transfer_class

__all__ = ["LinearCable"]


@dataclass(frozen=True)
class LinearCable:
    """First-order perturbation of a cable about its statics equilibrium.

    Build it with :meth:`from_statics`. All quantities SI; perturbations vary as
    ``exp(lambda t)`` with complex ``lambda`` (``i omega`` for a frequency response).

    The line may be composite: piecewise-constant section properties, and attachments
    (clump weights, floats, mid-line bodies as point masses with their drag and lift);
    the state is carried across each junction by its jump matrix
    (:mod:`cablebody.linear.junctions`). The equilibrium must be planar; part of the line
    may rest on the seabed (:mod:`cablebody.linear.grounded`: the equations hold from the
    touchdown up).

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
        LinearInputError
            If ``drag`` is unknown.
        NotApplicableError
            For a non-planar equilibrium, or a mid-line body with rigid-body data
            (:func:`~cablebody.linear.coefficients.check_linearisable`).
        LinearisationNotApplicable
            If the line leaves the seabed at an attachment, not tangentially
            (:func:`~cablebody.linear.grounded.grounded_part`).
        """
        if drag not in ("jacobian", "breslin"):
            raise LinearInputError(
                f"drag linearisation {drag!r}: expected 'jacobian' or 'breslin' "
                "(the amplitude-dependent 'equivalent' one is cablebody.linear.equivalent)"
            )
        equilibrium = Equilibrium.from_statics(result, wall_tension=wall_tension)
        return cls(equilibrium, drag, bool(rotating_stream))

    @property
    def length(self) -> float:
        """Unstretched length of the line, m."""
        return self.equilibrium.length

    def segments(self, n: int) -> Stations:
        """DeLaurier's constant-coefficient segments of this cable: ``n`` equal ones on a
        uniform line, about ``n`` with an edge at every junction on a composite one
        (:func:`~cablebody.linear.coefficients.segment_edges`)."""
        return segment_stations(self.equilibrium, n, self.drag)

    def stations(self, s, below=False) -> Stations:
        """The exact coefficients at arc lengths ``s`` (m from the bottom); on a junction
        those just above it, or just below where ``below`` is true."""
        return stations_at(self.equilibrium, s, self.drag, below)

    def transfer(self, method: str | type[Transfer] = "segments", **options) -> Transfer:
        """The transfer along this cable by ``method``, with the options of
        :meth:`end_response` (``segments``, ``rtol``, ``points``, ``drag_derivatives``).

        Raises
        ------
        LinearInputError
            For an unknown ``method``, or ``drag_derivatives`` to a transfer that does not
            take them.
        """
        return transfer_class(method).from_cable(self, TransferOptions(**options))

    def end_response(
        self,
        growth_rate,
        at: str = "top",
        plane: str = "in-plane",
        method: str | type[Transfer] = "segments",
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
        method : {"segments", "magnus", "ode"} or Transfer subclass
            A name of :data:`cablebody.linear.TRANSFERS`: constant coefficients on
            ``segments`` segments (exact ``expm`` each, DeLaurier TN 68; error ~
            1/n^2; equal on a uniform line, :meth:`segments`), or the exact-coefficient
            ODE to ``rtol``, by a sixth-order Magnus integrator that refines its grid
            per growth rate, or by ``solve_ivp`` (slower, the independent check). Or a
            :class:`~cablebody.linear.Transfer` subclass, built by its ``from_cable``.
        segments : int
            Segments of the ``segments`` method.
        rtol : float
            Relative tolerance of the ``magnus`` and ``ode`` methods.
        points : int
            Stations of ``states`` for the ``magnus`` and ``ode`` methods: ``magnus``
            reports at the ``points + 1`` edges of its coarsest grid (and the kinks of the
            coefficients), ``ode`` at ``points`` equally spaced stations.
        drag_derivatives : DragDerivatives, optional
            Replace the drag derivatives of the segments (one row per segment), e.g. by
            an amplitude-dependent equivalent linearisation (``segments`` only).

        Returns
        -------
        EndResponse
            ``.impedance`` (force on the end's support per unit end displacement,
            ``(m, 2, 2)`` or ``(m, 1, 1)``), the bases ``.displacement`` and ``.force``,
            and ``.states(d)`` along the cable.

        Raises
        ------
        LinearInputError
            For an unknown ``method``, ``at`` or ``plane``.
        NumericalError
            If the transfer overflowed or did not converge to ``rtol``.
        """
        transfer = self.transfer(
            method, segments=segments, rtol=rtol, points=points, drag_derivatives=drag_derivatives
        )
        return transfer.end_response(growth_rate, at=at, plane=plane)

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
