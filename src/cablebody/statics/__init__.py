"""Statics: the equilibrium shape and tension of a cable in a stream.

The public verb is :func:`statics`; it picks the solver for the case's configuration and
returns a :class:`StaticsResult`. ``cablebody.statics`` is this package made callable, so
that ``cb.statics(case)`` is the verb while ``import cablebody.statics.catenary`` and
``cb.statics.StaticsResult`` keep working (a function of the same name would hide the
package).
"""

from __future__ import annotations

import math

import numpy as np

from ..case import Case, Configuration
from ..errors import NotApplicableError, NumericalError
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
from .profile import PiecewiseProfile
from .result import Segments, StaticsResult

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


def statics(case: Case, **overrides) -> StaticsResult:
    """Equilibrium of the case's cable (towed, tethered or two-point).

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
    case = apply_overrides(case, "statics", overrides)
    configuration = case.configuration
    if configuration is Configuration.TOWED:
        from .shooting import solve_towed

        return _result(case, solve_towed(case, _tow_speed(case)), "shooting")
    if configuration is Configuration.TETHERED:
        from .shooting import solve_tethered

        return _result(case, solve_tethered(case), "shooting")
    return _two_point(case)


def _tow_speed(case: Case) -> float:
    # A tow speed may be a manoeuvre (transient): the statics is at its initial speed.
    return case.tow.initial_speed


def _two_point(case: Case) -> StaticsResult:
    fluid = case.fluid
    props = case.cable.properties(fluid.density, fluid.gravity)
    anchor, fairlead = case.ends.anchor, case.ends.fairlead
    span = abs(fairlead[0] - anchor[0])
    height = fairlead[1] - anchor[1]
    chord = math.hypot(span, height)
    if props.axial_stiffness is None and chord > case.cable.length:
        raise NoEquilibriumError(
            f"the inextensible line ({case.cable.length:.12g} m) is shorter than the "
            f"distance between its ends ({chord:.12g} m) by {chord - case.cable.length:.3g} m"
        )
    if case.seabed is not None and height <= 0:
        raise NoEquilibriumError(
            "with a [seabed] at the anchor's depth the fairlead must be above the anchor"
        )
    catenary = solve_catenary(
        span,
        height,
        case.cable.length,
        props.weight_in_fluid,
        compliance=props.compliance,
        seabed=case.seabed is not None,
        friction=case.seabed.friction if case.seabed is not None else 0.0,
        # The closed form costs microseconds at any tolerance, and the shooting starts
        # from it: solve it to round-off whatever [statics] rtol asks of the integration.
        rtol=min(case.statics.rtol, 1e-12),
    )
    method = case.statics.method
    if method == "catenary" or (method == "auto" and fluid.is_quiescent):
        if method == "catenary" and not fluid.is_quiescent:
            raise NotApplicableError(
                "statics.method = 'catenary' ignores the current; use 'auto' or 'shooting'"
            )
        return _catenary_result(case, catenary, mirror=fairlead[0] < anchor[0])
    from .shooting import solve_two_point

    return _result(case, solve_two_point(case, first_guess=catenary), "shooting")


def _catenary_result(case: Case, catenary, mirror: bool) -> StaticsResult:
    """The closed-form answer, checked on its extremes, with its samples left to be
    computed when first read (the dense profile costs several times the solve)."""
    x_anchor, z_anchor = case.ends.anchor
    points = [(s, z + z_anchor, t) for s, z, t in catenary.extreme_points()]
    if not math.isfinite(math.fsum(value for point in points for value in point)):
        raise NumericalError("the catenary came out non-finite (a solver defect: please report)")
    check_equilibrium(case, Extremes.of_points(points))
    bottom, top = catenary.anchor_angle, catenary.fairlead_angle
    x_top = x_anchor + catenary.span
    if mirror:  # solved with the fairlead to the right of the anchor, reported as given
        bottom = math.atan2(math.sin(bottom), -math.cos(bottom))
        top = math.atan2(math.sin(top), -math.cos(top))
        x_top = x_anchor - catenary.span
    ends = np.array(
        [
            [x_anchor, x_top],
            [z_anchor, z_anchor + catenary.height],
            [catenary.anchor_tension, catenary.fairlead_tension],
            [bottom, top],
        ]
    )
    ends.flags.writeable = False  # the result's own array: no copy needed to freeze it
    profile = PiecewiseProfile(
        [(0.0, case.cable.length, catenary.profile)], offset=(x_anchor, z_anchor), mirror=mirror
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


def _result(case: Case, shot, solver: str) -> StaticsResult:
    """The integrated answer (a shooting ``Shot``), checked on its samples."""
    s = np.linspace(0.0, case.cable.length, case.statics.points)
    samples = shot.profile(s)
    if not np.all(np.isfinite(samples[:3])):
        raise NumericalError("the solution has non-finite values (a solver defect: please report)")
    _, z, tension, _ = samples
    check_equilibrium(case, Extremes.of_samples(s, z, tension))
    if np.min(tension) < 0:
        raise SlackCableError(
            f"the tension is negative at s = {s[np.argmin(tension)]:.6g} m: the cable "
            "would be in compression",
            arc_length=float(s[np.argmin(tension)]),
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
