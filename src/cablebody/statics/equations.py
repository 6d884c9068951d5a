"""The cable equilibrium equations in the vertical plane, integrated in arc length.

State ``y = (x, z, T, phi)`` along the unstretched arc length ``s`` (docs/theory/statics.md,
section 3): with the effective tension ``T`` and the weight in the fluid ``w'``,

    dT/ds      = w' sin(phi) - (1 + T/EA) f_t
    T dphi/ds  = w' cos(phi) - (1 + T/EA) f_n
    dx/ds      = (1 + T/EA) cos(phi)
    dz/ds      = (1 + T/EA) sin(phi)

(Breslin 1974 eqs A8-A9 and A3-A5 at rest, rewritten with the effective tension as at the
end of his Appendix A; Vaz & Patel 1995 eqs 7a-7b with no motion).
The loads ``(f_t, f_n)`` come from the case's drag law for the relative stream ``W(z)``
resolved on the tangent and normal: ``v_t = W cos(phi)``, ``v_n = -W sin(phi)``. The drag acts
on the stretched length, the weight on the unstretched length.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.integrate import OdeSolution, solve_ivp

from ..errors import NumericalError
from ..loads import DragLaw
from .errors import NoEquilibriumError, SlackCableError, StaticsError

__all__ = ["CableEquations", "Trajectory"]

#: The integrators tried in turn, each with its budget of right-hand-side evaluations (a
#: regular cable needs a few hundred to a few thousand).
_METHODS = (("DOP853", 20_000), ("LSODA", 50_000), ("Radau", 50_000))


@dataclass(frozen=True)
class CableEquations:
    """The right-hand side of the equilibrium ODE for one cable in one stream.

    Parameters
    ----------
    weight : float
        Weight in the fluid per unit unstretched length ``w'``, N/m.
    compliance : float
        ``1/EA``, 1/N (0: inextensible).
    density, diameter : float
        Fluid density (kg/m^3) and cable diameter (m), for the drag law.
    drag : DragLaw or None
        The case's drag law (None: no fluid load, e.g. a catenary in still water).
    stream : callable
        ``stream(z)``: velocity of the fluid relative to the cable's frame along +x, m/s.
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
    stream: Callable[[float], float]
    uniform: bool
    levels: tuple[float, ...] = ()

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

    def integrate(
        self,
        start: float,
        end: float,
        y0,
        rtol: float,
        tension_scale: float,
        length_scale: float,
        dense: bool = False,
    ) -> Trajectory:
        """Integrate from arc length ``start`` to ``end`` (either direction).

        Stops with :class:`SlackCableError` if the tension reaches zero on the way, with
        :class:`NoEquilibriumError` if the cable would wind into a loop, and with
        :class:`StaticsError` if no integrator of :data:`_METHODS` finishes within its
        budget (a tension close to zero makes the equations singular): never an endless
        solve.

        Parameters
        ----------
        y0 : sequence of 4 floats
            ``(x, z, T, phi)`` at ``start``.
        tension_scale, length_scale : float
            Typical tension (N) and length (m), for the absolute tolerances.
        """
        atol = rtol * np.array([length_scale, length_scale, tension_scale, 1.0])

        def slack(s, y):
            return y[2]

        slack.terminal = True
        slack.direction = -1
        phi_start = float(y0[3])

        def loop(s, y):
            return abs(y[3] - phi_start) - 2 * math.pi

        loop.terminal = True

        crossings = [_level_crossing(level) for level in self.levels]
        pieces, steps = [], 0
        s_now, y_now = start, np.asarray(y0, float)
        # The level just crossed (or started on) would fire again at once: skip it.
        skip = next(
            (
                c
                for c, level in zip(crossings, self.levels, strict=True)
                if abs(y_now[1] - level) <= atol[1]
            ),
            None,
        )
        while True:
            events = [slack, loop] + [c for c in crossings if c is not skip]
            solution = _solve_within_budget(
                self.rhs, (s_now, end), y_now, rtol, atol, dense, events
            )
            steps += len(solution.t) - 1
            if solution.status not in (0, 1):
                raise StaticsError(
                    f"the integration of the cable equations failed: {solution.message}"
                )
            if dense and solution.t[-1] != solution.t[0]:
                pieces.append(solution.sol)
            if solution.status == 0:
                break
            if solution.t_events[0].size:
                where = float(solution.t_events[0][0])
                raise SlackCableError(
                    f"the tension falls to zero at s = {where:.6g} m from the bottom end: "
                    "the cable would be slack (in compression) there"
                )
            if solution.t_events[1].size:
                where = float(solution.t_events[1][0])
                raise NoEquilibriumError(
                    f"the cable would wind into a loop by s = {where:.6g} m from the bottom "
                    "end: no equilibrium in this stream"
                )
            # The stream's shear jumps at a level of its table: restart the integrator
            # there, so that no step straddles the kink (its error estimate would not see it).
            fired = next(i for i, t in enumerate(solution.t_events[2:]) if t.size)
            skip = events[2 + fired]
            s_now, y_now = float(solution.t[-1]), solution.y[:, -1]
        final = solution.y[:, -1]
        if not np.all(np.isfinite(final)):
            raise NumericalError(
                "the integration of the cable equations gave non-finite values (overflow: "
                f"end state {final.tolist()})"
            )
        return Trajectory(final=final, solution=_joined(pieces) if dense else None, steps=steps)


def _solve_within_budget(rhs, span, y_start, rtol, atol, dense, events):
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


def _level_crossing(level: float):
    def crossing(s, y):
        return y[1] - level

    crossing.terminal = True
    return crossing


def _joined(pieces: list[OdeSolution]) -> OdeSolution:
    """One dense solution from consecutive ones (integrated in the same direction)."""
    if len(pieces) == 1:
        return pieces[0]
    ts = np.concatenate([pieces[0].ts] + [p.ts[1:] for p in pieces[1:]])
    interpolants = [interpolant for p in pieces for interpolant in p.interpolants]
    return OdeSolution(ts, interpolants)


@dataclass(frozen=True)
class Trajectory:
    """An integrated stretch of cable: the end state and, if asked, the dense solution."""

    final: np.ndarray
    solution: Callable | None
    steps: int
