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
from ..verbs import apply_overrides, callable_package
from .checks import (
    LIQUID_DENSITY,
    AboveSurfaceWarning,
    BelowAnchorWarning,
    CurrentTableWarning,
    LargeStrainWarning,
    SeabedWarning,
    check_equilibrium,
)
from .errors import NoEquilibriumError, SlackCableError, StaticsError
from .profile import PiecewiseProfile
from .result import Segments, StaticsResult
from .shooting import Shot, solve_tethered, solve_towed, solve_two_point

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
        shot = solve_towed(case, _tow_speed(case))
        solver = "shooting"
    elif configuration is Configuration.TETHERED:
        shot = solve_tethered(case)
        solver = "shooting"
    else:
        shot, solver = _two_point(case)
    return _result(case, shot, solver)


def _tow_speed(case: Case) -> float:
    # A tow speed may be a manoeuvre (transient): the statics is at its initial speed.
    return case.tow.initial_speed


def _two_point(case: Case) -> tuple[Shot, str]:
    from .catenary import solve_catenary

    fluid = case.fluid
    props = case.cable.properties(fluid.density, fluid.gravity)
    anchor, fairlead = case.ends.anchor, case.ends.fairlead
    span = abs(fairlead[0] - anchor[0])
    height = fairlead[1] - anchor[1]
    chord = math.hypot(span, height)
    if props.axial_stiffness is None and chord > case.cable.length:
        raise NoEquilibriumError(
            f"the inextensible line ({case.cable.length:.6g} m) is shorter than the "
            f"distance between its ends ({chord:.6g} m)"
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
        rtol=min(case.statics.rtol, 1e-12),
    )
    method = case.statics.method
    if method == "catenary" or (method == "auto" and fluid.is_quiescent):
        if method == "catenary" and not fluid.is_quiescent:
            raise StaticsError(
                "statics.method = 'catenary' ignores the current; use 'auto' or 'shooting'"
            )
        mirror = fairlead[0] < anchor[0]
        profile = PiecewiseProfile(
            [(0.0, case.cable.length, catenary.profile)],
            offset=(anchor[0], anchor[1]),
            mirror=mirror,
        )
        shot = Shot(profile, catenary.length_on_seabed, catenary.iterations, catenary.residual)
        return shot, "catenary"
    return solve_two_point(case, first_guess=catenary), "shooting"


def _result(case: Case, shot: Shot, solver: str) -> StaticsResult:
    s = np.linspace(0.0, case.cable.length, case.statics.points)
    x, z, tension, angle = shot.profile(s)
    if not (np.all(np.isfinite(tension)) and np.all(np.isfinite(x)) and np.all(np.isfinite(z))):
        raise StaticsError("the solution has non-finite values (a solver defect: please report)")
    check_equilibrium(case, s, z, tension)
    if np.min(tension) < 0:
        raise SlackCableError(
            f"the tension is negative at s = {s[np.argmin(tension)]:.6g} m: the cable "
            "would be in compression"
        )
    return StaticsResult(
        case=case,
        arc_length=s,
        x=x,
        z=z,
        tension=tension,
        angle=angle,
        length_on_seabed=shot.length_on_seabed,
        solver=solver,
        iterations=shot.iterations,
        residual=shot.residual,
        profile=shot.profile,
    )


callable_package(__name__, statics)
