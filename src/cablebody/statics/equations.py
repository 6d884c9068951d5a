r"""The cable equilibrium equations of one uniform section, integrated in arc length.

**In the vertical plane** (a planar line, :attr:`cablebody.line.Line.planar`): state
``y = (x, z, T, phi)`` along the unstretched arc length ``s`` (docs/theory/statics.md,
section 3): with the effective tension ``T`` and the weight in the fluid ``w'``,

    dT/ds      = w' sin(phi) - (1 + T/EA) f_t
    T dphi/ds  = w' cos(phi) - (1 + T/EA) f_n
    dx/ds      = (1 + T/EA) cos(phi)
    dz/ds      = (1 + T/EA) sin(phi)

(Breslin 1974 eqs A8-A9 and A3-A5 at rest, rewritten with the effective tension as at the
end of his Appendix A; Vaz & Patel 1995 eqs 7a-7b with no motion). The loads ``(f_t, f_n)``
come from the section's drag law for the relative stream ``W(z)`` along x resolved on the
tangent and normal: ``v_t = W cos(phi)``, ``v_n = -W sin(phi)``. The drag acts on the
stretched length, the weight on the unstretched length.

**In three dimensions**: state ``y = (x, y, z, T, t_x, t_y, t_z)``, the position ``r``, the
effective tension and the unit tangent ``t`` (bottom to top). The force that the line above
``s`` exerts on the line below is ``F = T t``, and (DeLaurier TN 68 section 1.1, eqs
1.5-1.8 in vector form)

.. math::

    \frac{d\mathbf r}{ds} = (1 + T C)\,\mathbf t, \qquad
    \frac{d\mathbf F}{ds} = w'\,\mathbf e_z - (1 + T C)\,\mathbf f(\mathbf t, \mathbf U(z)),

with ``C = 1/EA`` and the fluid load per stretched length ``f = f_t t + f_n n`` for the
relative stream ``U(z)`` (a 3-vector): ``v_t = U.t``, the normal part
``v_n n = U - v_t t`` with ``v_n = |U - v_t t| >= 0`` (``f_n = 0`` when ``v_n = 0``: the
load of an isotropic cylinder lies along the normal flow), ``(f_t, f_n)`` from the drag
law. Since ``F' = T' t + T t'`` with ``t' . t = 0``,

.. math::

    \frac{dT}{ds} = \mathbf t \cdot \mathbf F', \qquad
    T\,\frac{d\mathbf t}{ds} = \mathbf F' - (\mathbf t \cdot \mathbf F')\,\mathbf t .

``T`` and ``t`` are integrated rather than ``F``, so that a slack point is where ``T``
changes sign, as in the plane (``|F|`` would touch zero without crossing it). With
``t = (cos phi, 0, sin phi)`` and ``n = (-sin phi, 0, cos phi)``, ``t' = phi' n`` and the
two projections are the planar equations above: the 3D form reduces to them exactly. The
planar ``v_n`` is signed (``U . n``) and the 3D one is its magnitude along ``n`` or ``-n``;
every law of :mod:`cablebody.loads` has ``f_n`` odd and ``f_t`` even in ``v_n``, so both are
the same law.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
from scipy.integrate import OdeSolution, solve_ivp

from ..errors import NumericalError
from ..loads import DragLaw
from .errors import NoEquilibriumError, SlackCableError, StaticsError

__all__ = ["CableEquations", "SpatialEquations", "Trajectory"]

#: The integrators tried in turn, each with its budget of right-hand-side evaluations (a
#: regular cable needs a few hundred to a few thousand).
_METHODS = (("DOP853", 20_000), ("LSODA", 50_000), ("Radau", 50_000))


@dataclass(frozen=True)
class _SectionEquations:
    """What both forms share: one section's properties, the stream, the integration.

    Parameters
    ----------
    weight : float
        Weight in the fluid per unit unstretched length ``w'``, N/m.
    compliance : float
        ``1/EA``, 1/N (0: inextensible).
    density, diameter : float
        Fluid density (kg/m^3) and section diameter (m), for the drag law.
    drag : DragLaw or None
        The section's drag law (None: no fluid load, e.g. a catenary in still water).
    stream : callable
        ``stream(z)``: velocity of the fluid relative to the line's supports, m/s: its x
        component (a float) in the plane, the vector ``(u_x, u_y, u_z)`` in 3D.
    uniform : bool
        True when ``stream`` does not depend on ``z``.
    levels : tuple of float
        Heights where the stream's shear jumps (its table's levels), m: the integration
        restarts there.
    """

    weight: float
    compliance: float
    density: float
    diameter: float
    drag: DragLaw | None
    stream: Callable
    uniform: bool
    levels: tuple[float, ...] = ()

    #: Index of the height and of the tension in the state.
    HEIGHT: ClassVar[int]
    TENSION: ClassVar[int]

    def rhs(self, s: float, y: np.ndarray) -> np.ndarray:
        raise NotImplementedError

    def _scales(self, tension_scale: float, length_scale: float) -> np.ndarray:
        """The absolute size of each state component (for the integration's ``atol``)."""
        raise NotImplementedError

    def _events(self, y0: np.ndarray, phi_start: float | None) -> list:
        """Terminal events of the form besides the slack cable and the stream's levels."""
        return []

    def _kinks(self) -> list:
        """Where the drag load is only C1 along the line: ``|v_t| v_t`` where the stream
        across the tangent vanishes, ``|v_n| v_n`` where the line is level (in a
        horizontal stream ``v_n`` can vanish only there). Event functions of the state,
        dimensionless; the integration restarts at their zeros, so that no step straddles
        a kink (its error estimate and its dense output assume a smooth load)."""
        raise NotImplementedError

    def integrate(
        self,
        start: float,
        end: float,
        y0,
        rtol: float,
        tension_scale: float,
        length_scale: float,
        dense: bool = False,
        phi_start: float | None = None,
        first_step: float | None = None,
    ) -> Trajectory:
        """Integrate from arc length ``start`` to ``end`` (either direction).

        Stops with :class:`SlackCableError` if the tension reaches zero on the way, with
        :class:`NoEquilibriumError` if a planar cable would wind into a loop, and with
        :class:`StaticsError` if no integrator of :data:`_METHODS` finishes within its
        budget (a tension close to zero makes the equations singular): never an endless
        solve.

        Parameters
        ----------
        y0 : sequence of floats
            The state at ``start``.
        tension_scale, length_scale : float
            Typical tension (N) and length (m), for the absolute tolerances.
        phi_start : float, optional
            The planar angle at the start of the whole line (the loop check counts the turn
            from there); ``y0``'s own angle if not given.
        first_step : float, optional
            The integrator's first step, m (the last one of the stretch before, across a
            break); scipy's own choice if not given.
        """
        atol = rtol * self._scales(tension_scale, length_scale)
        height, tension = self.HEIGHT, self.TENSION

        def slack(s, y):
            return y[tension]

        slack.terminal = True
        slack.direction = -1
        own = self._events(np.asarray(y0, float), phi_start)
        crossings = [_level_crossing(level, height, atol[height]) for level in self.levels]
        still = self.uniform and not np.any(self.stream(0.0))
        if self.drag is not None and not still:
            crossings += self._kinks()
        pieces, steps = [], 0
        s_now, y_now = start, np.asarray(y0, float)
        # The levels or kinks just crossed (or started on) would fire again at once: skip
        # them until the next restart.
        skip = _on(crossings, start, y_now)
        fixed = 1 + len(own)
        while True:
            events = [slack, *own] + [c for c in crossings if c not in skip]
            solution = _solve_within_budget(
                self.rhs, (s_now, end), y_now, rtol, atol, dense, events, first_step
            )
            first_step = None
            steps += len(solution.t) - 1
            if solution.status not in (0, 1):
                raise StaticsError(
                    f"the integration of the cable equations failed: {solution.message}"
                )
            if solution.status == 0:
                if dense and solution.t[-1] != solution.t[0]:
                    pieces.append(solution.sol)
                break
            if solution.t_events[0].size:
                where = float(solution.t_events[0][0])
                raise SlackCableError(
                    f"the tension falls to zero at s = {where:.6g} m from the bottom end: "
                    "the cable would be slack (in compression) there",
                    arc_length=where,
                )
            if own and solution.t_events[1].size:
                where = float(solution.t_events[1][0])
                raise NoEquilibriumError(
                    f"the cable would wind into a loop by s = {where:.6g} m from the bottom "
                    "end: no equilibrium in this stream"
                )
            # The stream's shear jumps at a level of its table, or the drag law has a kink:
            # restart the integrator there, so that no step straddles it. The step that
            # found the event did straddle it (its end state is its interpolant's), so it
            # is taken again from its start to the event, where the new integration ends.
            fired = next(i for i, t in enumerate(solution.t_events[fixed:]) if t.size)
            at = float(solution.t[-1])
            before, y_before = float(solution.t[-2]), solution.y[:, -2]
            if dense and before != solution.t[0]:
                pieces.append(_truncated(solution.sol))
            s_now, y_now = at, y_before
            if at != before:
                solution = _solve_within_budget(
                    self.rhs, (before, at), y_before, rtol, atol, dense, [], None
                )
                steps += len(solution.t) - 1
                if dense:
                    pieces.append(solution.sol)
                y_now = solution.y[:, -1]
            skip = _on(crossings, at, y_now) | {events[fixed + fired]}
        final = solution.y[:, -1]
        if not np.all(np.isfinite(final)):
            raise NumericalError(
                "the integration of the cable equations gave non-finite values (overflow: "
                f"end state {final.tolist()})"
            )
        last_step = abs(float(solution.t[-1] - solution.t[-2])) if solution.t.size > 1 else None
        return Trajectory(
            final=final,
            solution=_joined(pieces) if dense else None,
            steps=steps,
            last_step=last_step,
        )


@dataclass(frozen=True)
class CableEquations(_SectionEquations):
    """The planar equations ``y = (x, z, T, phi)`` of one section (module docstring)."""

    HEIGHT: ClassVar[int] = 1
    TENSION: ClassVar[int] = 2

    def loads(self, z: float, phi: float) -> tuple[float, float]:
        """Fluid load per unit stretched length ``(f_t, f_n)`` on an element at rest, N/m."""
        if self.drag is None:
            return 0.0, 0.0
        w = float(self.stream(z))
        return self.drag.loads(self.density, self.diameter, w * math.cos(phi), -w * math.sin(phi))

    def normal_balance(self, z: float, phi: float) -> float:
        """``w' cos(phi) - f_n``: the net normal load on an element at rest (T = 0 end), N/m."""
        return self.weight * math.cos(phi) - self.loads(z, phi)[1]

    def rhs(self, s: float, y: np.ndarray) -> np.ndarray:
        _, z, tension, phi = y
        stretch = 1.0 + tension * self.compliance
        f_t, f_n = self.loads(z, phi)
        cos_phi, sin_phi = math.cos(phi), math.sin(phi)
        return np.array(
            [
                stretch * cos_phi,
                stretch * sin_phi,
                self.weight * sin_phi - stretch * f_t,
                (self.weight * cos_phi - stretch * f_n) / tension,
            ]
        )

    def _scales(self, tension_scale, length_scale):
        return np.array([length_scale, length_scale, tension_scale, 1.0])

    def _kinks(self) -> list:
        # v_t = W cos(phi) and v_n = -W sin(phi): the tangent vertical, and level.
        return [_terminal(lambda s, y: math.cos(y[3])), _terminal(lambda s, y: math.sin(y[3]))]

    # The state from the earth-frame-like quantities of the solving frame (the plane is x-z).
    @staticmethod
    def state(position, force, like=None) -> np.ndarray:
        """The state at ``position`` ``(x, y, z)`` where the line carries ``force`` (3-vector,
        N); the angle is taken on the branch nearest ``like``'s, if given."""
        phi = math.atan2(force[2], force[0])
        if like is not None:
            phi = like[3] + math.remainder(phi - like[3], 2 * math.pi)
        return np.array([position[0], position[2], math.hypot(force[0], force[2]), phi])

    @staticmethod
    def directed(position, tension: float, elevation: float, azimuth: float) -> np.ndarray:
        """The state at ``position`` with ``tension`` along the elevation angle (rad) from
        +x (the azimuth is the plane's, 0)."""
        return np.array([position[0], position[2], tension, elevation])

    @staticmethod
    def force(y) -> np.ndarray:
        """``F = T t`` of a state, N (3-vector, ``F_y = 0``)."""
        return y[2] * np.array([math.cos(y[3]), 0.0, math.sin(y[3])])

    @staticmethod
    def position(y) -> np.ndarray:
        """``(x, y, z)`` of a state, m (``y = 0`` in the solving frame)."""
        return np.array([y[0], 0.0, y[1]])

    def _events(self, y0, phi_start):
        start = float(y0[3]) if phi_start is None else phi_start

        def loop(s, y):
            return abs(y[3] - start) - 2 * math.pi

        loop.terminal = True
        return [loop]


@dataclass(frozen=True)
class SpatialEquations(_SectionEquations):
    """The 3D equations ``y = (x, y, z, T, t_x, t_y, t_z)`` of one section (module
    docstring). The tangent is integrated unnormalised and normalised where read: the
    equations keep its length, so it drifts only by the integration's error."""

    HEIGHT: ClassVar[int] = 2
    TENSION: ClassVar[int] = 3

    def fluid_load(self, z: float, tx: float, ty: float, tz: float) -> tuple:
        """Fluid load per unit stretched length ``f`` on an element at rest with unit
        tangent ``(tx, ty, tz)``, a 3-tuple in N/m."""
        if self.drag is None:
            return 0.0, 0.0, 0.0
        ux, uy, uz = self.stream(z)
        v_t = ux * tx + uy * ty + uz * tz
        nx, ny, nz = ux - v_t * tx, uy - v_t * ty, uz - v_t * tz
        v_n = math.sqrt(nx * nx + ny * ny + nz * nz)
        f_t, f_n = self.drag.loads(self.density, self.diameter, v_t, v_n)
        along = f_n / v_n if v_n > 0.0 else 0.0
        return f_t * tx + along * nx, f_t * ty + along * ny, f_t * tz + along * nz

    def rhs(self, s: float, y: np.ndarray) -> np.ndarray:
        _, _, z, tension, tx, ty, tz = y
        norm = math.sqrt(tx * tx + ty * ty + tz * tz)
        tx, ty, tz = tx / norm, ty / norm, tz / norm
        stretch = 1.0 + tension * self.compliance
        fx, fy, fz = self.fluid_load(z, tx, ty, tz)
        gx, gy, gz = -stretch * fx, -stretch * fy, self.weight - stretch * fz  # F'
        rate = tx * gx + ty * gy + tz * gz  # dT/ds
        return np.array(
            [
                stretch * tx,
                stretch * ty,
                stretch * tz,
                rate,
                (gx - rate * tx) / tension,
                (gy - rate * ty) / tension,
                (gz - rate * tz) / tension,
            ]
        )

    def _scales(self, tension_scale, length_scale):
        return np.array([length_scale] * 3 + [tension_scale, 1.0, 1.0, 1.0])

    def _kinks(self) -> list:
        stream = self.stream

        def across(s, y):  # v . t / (|v| |t|), 0 where the tangent is across the stream
            ux, uy, uz = stream(y[2])
            speed = math.sqrt(ux * ux + uy * uy + uz * uz)
            if speed == 0.0:
                return 1.0
            norm = math.sqrt(y[4] * y[4] + y[5] * y[5] + y[6] * y[6])
            return (ux * y[4] + uy * y[5] + uz * y[6]) / (speed * norm)

        def level(s, y):
            return y[6] / math.sqrt(y[4] * y[4] + y[5] * y[5] + y[6] * y[6])

        return [_terminal(across), _terminal(level)]

    @staticmethod
    def state(position, force, like=None) -> np.ndarray:
        """The state at ``position`` ``(x, y, z)`` where the line carries ``force`` (N)."""
        tension = math.sqrt(force[0] ** 2 + force[1] ** 2 + force[2] ** 2)
        return np.concatenate([position, [tension], np.asarray(force, float) / tension])

    @staticmethod
    def directed(position, tension: float, elevation: float, azimuth: float) -> np.ndarray:
        """The state at ``position`` with ``tension`` along the elevation (from horizontal)
        and azimuth (from +x towards +y) angles, rad."""
        horizontal = math.cos(elevation)
        tangent = [horizontal * math.cos(azimuth), horizontal * math.sin(azimuth)]
        return np.array([*position, tension, *tangent, math.sin(elevation)])

    @staticmethod
    def force(y) -> np.ndarray:
        """``F = T t`` of a state, N (3-vector)."""
        return y[3] * y[4:7] / math.sqrt(y[4] ** 2 + y[5] ** 2 + y[6] ** 2)

    @staticmethod
    def position(y) -> np.ndarray:
        """``(x, y, z)`` of a state, m."""
        return np.array(y[:3], float)


def _solve_within_budget(rhs, span, y_start, rtol, atol, dense, events, first_step=None):
    """``solve_ivp`` by the methods of :data:`_METHODS` in turn, each within its budget.

    An explicit method first (the usual, non-stiff cable); a light cable near a free end can
    be stiff, and LSODA, then Radau, take over when it runs out of evaluations.
    """
    for method, budget in _METHODS:
        count = [budget]

        def counted(s, y, count=count):
            count[0] -= 1
            if count[0] < 0:
                raise _BudgetExceeded(s)
            return rhs(s, y)

        try:
            return solve_ivp(
                counted,
                span,
                y_start,
                method=method,
                rtol=rtol,
                atol=atol,
                dense_output=dense,
                events=events,
                first_step=None if first_step is None else min(first_step, abs(span[1] - span[0])),
            )
        except _BudgetExceeded as stop:
            where = float(stop.args[0])
    raise StaticsError(
        f"the cable equations became singular near s = {where:.6g} m (no integrator finished "
        "within its budget): the tension there is too close to zero for an equilibrium"
    )


class _BudgetExceeded(NumericalError):
    """Raised inside the right-hand side to stop a runaway integration (caught above; a
    ``NumericalError`` should one ever escape)."""


def _level_crossing(level: float, height: int, tolerance: float):
    def crossing(s, y):
        return y[height] - level

    return _terminal(crossing, tolerance)


#: A kink event's value (a cosine) below which the integration is taken to start on it.
_KINK_TOLERANCE = 1e-12


def _terminal(event, tolerance: float = _KINK_TOLERANCE):
    """``event`` made terminal, with the size of its value at which a start is on it."""
    event.terminal = True
    event.tolerance = tolerance
    return event


def _on(crossings: list, s: float, y: np.ndarray) -> set:
    """The crossings (levels, kinks) whose value at ``(s, y)`` is within their tolerance."""
    return {c for c in crossings if abs(c(s, y)) <= c.tolerance}


def _truncated(solution: OdeSolution) -> OdeSolution:
    """``solution`` without its last step."""
    return OdeSolution(solution.ts[:-1], solution.interpolants[:-1])


def _joined(pieces: list[OdeSolution]) -> OdeSolution:
    """One dense solution from consecutive ones (integrated in the same direction)."""
    if len(pieces) == 1:
        return pieces[0]
    ts = np.concatenate([pieces[0].ts] + [p.ts[1:] for p in pieces[1:]])
    interpolants = [interpolant for p in pieces for interpolant in p.interpolants]
    return OdeSolution(ts, interpolants)


@dataclass(frozen=True)
class Trajectory:
    """An integrated stretch of cable: the end state, if asked the dense solution, the
    steps taken and the last step's length (m)."""

    final: np.ndarray
    solution: Callable | None
    steps: int
    last_step: float | None = None
