"""Statics: the equilibrium shape and tension of a cable in a stream.

The public verb is :func:`statics`; it picks the solver for the case's configuration and
returns a :class:`StaticsResult`. ``cablebody.statics`` is this package made callable, so
that ``cb.statics(case)`` is the verb while ``import cablebody.statics.catenary`` and
``cb.statics.StaticsResult`` keep working (a function of the same name would hide the
package).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .._memo import IdentityMemo
from ..case import Case, Configuration
from ..errors import NotApplicableError, NumericalError
from ..line import Line, line_of
from ..verbs import apply_overrides, callable_package
from .catenary import solve_catenary
from .checks import (
    LIQUID_DENSITY,
    AboveSurfaceWarning,
    BelowAnchorWarning,
    CurrentTableWarning,
    Extremes,
    LargeStrainWarning,
    SeabedWarning,
    check_equilibrium,
)
from .errors import NoEquilibriumError, SlackCableError, StaticsError
from .profile import PiecewiseProfile, plane_angle
from .result import Segments, StaticsResult

if TYPE_CHECKING:
    from ..system.model import System
    from ..system.result import SystemStaticsResult

# The shooting solvers (scipy's integrators and root finders, a few tenths of a second to
# import) are imported where used: a two-point line in still water needs only the closed
# form.

__all__ = [
    "LIQUID_DENSITY",
    "AboveSurfaceWarning",
    "BelowAnchorWarning",
    "CurrentTableWarning",
    "LargeStrainWarning",
    "NoEquilibriumError",
    "SeabedWarning",
    "Segments",
    "SlackCableError",
    "StaticsError",
    "StaticsResult",
    "statics",
]


def statics(case: Case | System, **overrides) -> StaticsResult | SystemStaticsResult:
    """Equilibrium of the case's line (towed, tethered or two-point), in the vertical plane
    or in three dimensions; or of a system of several lines, points and bodies
    (:func:`cablebody.system.statics`).

    The statics is the equilibrium the other analyses take as ``equilibrium=``; it takes
    none itself (the verbs' contract: :mod:`cablebody.verbs`).

    Parameters
    ----------
    case : Case
    **overrides
        Fields of the case's ``[statics]`` settings (``method``, ``rtol``, ``points``):
        ``cb.statics(case, rtol=1e-8)``.

    Returns
    -------
    StaticsResult

    Raises
    ------
    StaticsError
        With the reason, when no equilibrium exists or the solve fails: never a wrong answer.
    UnknownOptionError
        An override that is not a ``[statics]`` setting.
    """
    from ..system.model import System  # lazily: the system package is built on this one

    if isinstance(case, System):
        from ..system import statics as system_statics

        return system_statics(case, **overrides)
    case = apply_overrides(case, "statics", overrides)
    line = line_of(case)
    configuration = case.configuration
    if configuration is Configuration.TOWED:
        from .shooting import solve_towed

        return _result(case, solve_towed(line, case.statics.rtol))
    if configuration is Configuration.TETHERED:
        from .shooting import solve_tethered

        return _result(case, solve_tethered(line, case.statics.rtol))
    return _two_point(case, line)


def _two_point(case: Case, line: Line) -> StaticsResult:
    (x_anchor, y_anchor, z_anchor), (x_top, y_top, z_top) = line.bottom.tolist(), line.top.tolist()
    dx, dy = x_top - x_anchor, y_top - y_anchor
    span = math.hypot(dx, dy)
    height = z_top - z_anchor
    chord = math.hypot(span, height)
    if all(s.axial_stiffness is None for s in line.sections) and chord > line.length:
        raise NoEquilibriumError(
            f"the inextensible line ({line.length:.12g} m) is shorter than the "
            f"distance between its ends ({chord:.12g} m) by {chord - line.length:.3g} m"
        )
    if line.seabed and height <= 0:
        raise NoEquilibriumError(
            "with a [seabed] at the anchor's depth the fairlead must be above the anchor"
        )
    method = case.statics.method
    still = _AT_REST(line.stream, _at_rest)
    if method == "catenary" and not line.is_uniform:
        raise NotApplicableError(
            "statics.method = 'catenary' solves a uniform line (one section, no "
            "attachments); use 'auto' or 'shooting'"
        )
    # The closed form costs microseconds at any tolerance, and the shooting starts from it:
    # solve it to round-off whatever [statics] rtol asks of the integration.
    rtol = min(case.statics.rtol, 1e-12)
    if not line.is_uniform:
        from .composite import anchor_force, solve_still
        from .shooting import weight_scale
        from .two_point import solve_two_point

        # In still water the piecewise catenary is the answer; in a current (or asked for
        # the shooting) its anchor force is the shooting's first guess.
        if method == "auto" and still:
            return _result(case, solve_still(line, rtol), solver="catenary")
        guess = anchor_force(line, span, height, weight_scale(line))
        return _result(case, solve_two_point(line, case.statics.rtol, first_guess=guess))
    section = line.sections[0]
    catenary = solve_catenary(
        span,
        height,
        line.length,
        section.weight_in_fluid,
        compliance=section.compliance,
        seabed=line.seabed,
        friction=section.friction if line.seabed else 0.0,
        rtol=rtol,
    )
    if method == "catenary" or (method == "auto" and still):
        if method == "catenary" and not still:
            raise NotApplicableError(
                "statics.method = 'catenary' ignores the current; use 'auto' or 'shooting'"
            )
        if line.planar or span == 0.0:
            heading = (-1.0 if dx < 0 else 1.0, 0.0)
        else:
            heading = (dx / span, dy / span)
        return _catenary_result(case, line, catenary, heading)
    from .two_point import solve_two_point

    guess = (
        catenary.horizontal_tension,
        catenary.vertical_tension - catenary.weight * catenary.length_on_seabed,
    )
    return _result(case, solve_two_point(line, case.statics.rtol, first_guess=guess))


#: Whether a line's stream is at rest, kept per stream (the record computes it each time).
_AT_REST = IdentityMemo()


def _at_rest(stream) -> bool:
    return stream.at_rest


def _catenary_result(case: Case, line: Line, catenary, heading) -> StaticsResult:
    """The closed-form answer, checked on its extremes, with its samples left to be
    computed when first read (the dense profile costs several times the solve). The line
    lies in the vertical plane through its ends, along ``heading`` ``(c, s)``."""
    x_anchor, y_anchor, z_anchor = line.bottom.tolist()
    points = [(s, z + z_anchor, t) for s, z, t in catenary.extreme_points()]
    if not math.isfinite(math.fsum(value for point in points for value in point)):
        raise NumericalError("the catenary came out non-finite (a solver defect: please report)")
    check_equilibrium(case, Extremes.of_points(points))
    c = heading[0]
    bottom = plane_angle(catenary.anchor_angle, c)
    top = plane_angle(catenary.fairlead_angle, c)
    ends = np.array(
        [
            [x_anchor, x_anchor + c * catenary.span],
            [z_anchor, z_anchor + catenary.height],
            [catenary.anchor_tension, catenary.fairlead_tension],
            [bottom, top],
        ]
    )
    ends.flags.writeable = False  # the result's own array: no copy needed to freeze it
    profile = PiecewiseProfile(
        [(0.0, line.length, catenary.profile)],
        origin=(x_anchor, y_anchor, z_anchor),
        heading=heading,
    )
    return StaticsResult(
        case=case,
        length_on_seabed=catenary.length_on_seabed,
        solver="catenary",
        iterations=catenary.iterations,
        residual=catenary.residual,
        profile=profile,
        ends=ends,
    )


def _result(case: Case, shot, solver: str = "shooting") -> StaticsResult:
    """The answer of a ``Shot`` (integrated, or the piecewise catenary's), checked on its
    samples."""
    line = line_of(case)
    s = np.linspace(0.0, line.length, case.statics.points)
    samples = shot.profile(s)
    if not np.all(np.isfinite(samples[:3])):
        raise NumericalError("the solution has non-finite values (a solver defect: please report)")
    _, z, tension, _ = samples
    check_equilibrium(case, Extremes.of_samples(s, z, tension, line.per_length("compliance", s)))
    if np.min(tension) < 0:
        where = float(s[np.argmin(tension)])
        raise SlackCableError(
            f"the tension is negative at s = {where:.6g} m: the cable would be in compression",
            arc_length=where,
        )
    return StaticsResult(
        case=case,
        length_on_seabed=shot.length_on_seabed,
        solver=solver,
        iterations=shot.iterations,
        residual=shot.residual,
        profile=shot.profile,
        ends=samples[:, [0, -1]],
        samples=samples,
    )


callable_package(__name__, statics)
