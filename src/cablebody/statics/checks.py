"""Checks of a solved equilibrium against what the model leaves out: warnings, not errors.

The statics solves the cable equations as posed; some answers are valid solutions of those
equations but lie where the model does not hold. Each such answer comes with one warning
of its own class (one line: how far, and where), so that a script can filter or escalate
one kind without silencing the others:

* :class:`AboveSurfaceWarning`: part of a cable in a liquid rises above the free surface
  (it is still given the liquid's weight and drag).
* :class:`SeabedWarning`: a two-point line passes below the ``[seabed]`` it rests on
  (the seabed is only modelled where the line touches down).
* :class:`BelowAnchorWarning` (a :class:`SeabedWarning`): a two-point line with no
  ``[seabed]`` hangs below its lower end, or a tether below its anchor. That is right
  for an anchor on a pile or a rock, but an anchor on the seabed would have that chain
  buried: declare ``[seabed]``.
* :class:`LargeStrainWarning`: the strain ``T/EA`` exceeds :data:`LARGE_STRAIN`, where a
  linear-elastic ``EA`` no longer describes a real rope or chain.
* :class:`CurrentTableWarning`: the cable reaches beyond the levels of its current table,
  where the current is held at the table's end value.
"""

from __future__ import annotations

import sys
import warnings
from dataclasses import dataclass

import numpy as np

from ..case import Case, Configuration
from ..environment import CurrentProfile
from ..line import Line, line_of

__all__ = [
    "LARGE_STRAIN",
    "LIQUID_DENSITY",
    "AboveSurfaceWarning",
    "BelowAnchorWarning",
    "CurrentTableWarning",
    "Extremes",
    "LargeStrainWarning",
    "SeabedWarning",
    "check_equilibrium",
]

#: A fluid denser than this is a liquid, with a free surface the cable may not cross, kg/m^3.
LIQUID_DENSITY = 100.0

#: Strain ``T/EA`` above which the linear-elastic model is not credible (synthetic ropes
#: reach about 10-20 % at break, steel wire and chain 1-3 %; beyond this the stretch, and
#: the drag on the stretched length, are extrapolated far outside any rope's linear range).
LARGE_STRAIN = 0.10

#: Distances below this fraction of the cable's length are round-off, not a finding.
_TOLERANCE = 1e-6


class AboveSurfaceWarning(UserWarning):
    """Part of a cable in a liquid lies above the free surface (modelled as submerged)."""


class SeabedWarning(UserWarning):
    """A two-point line passes below its seabed (declared, or presumed at the anchor)."""


class BelowAnchorWarning(SeabedWarning):
    """A two-point line without ``[seabed]`` hangs below its lower end."""


class LargeStrainWarning(UserWarning):
    """The strain exceeds :data:`LARGE_STRAIN`: the linear-elastic ``EA`` is extrapolated."""


class CurrentTableWarning(UserWarning):
    """The cable reaches beyond its current table, where the current is held constant."""


@dataclass(frozen=True)
class Extremes:
    """Where a solved line is lowest, highest and most tense: all the checks read.

    Attributes
    ----------
    lowest, lowest_at : float
        Lowest height (m) and its arc length from the bottom end (m).
    highest : float
        Highest height, m.
    largest_tension, largest_tension_at : float
        Largest effective tension (N) and its arc length (m).
    strained_tension, strained_at : float or None
        The tension (N) and arc length (m) where the strain ``T/EA`` is largest, when the
        line's sections differ in ``EA`` (None: where the tension is largest).
    """

    lowest: float
    lowest_at: float
    highest: float
    largest_tension: float
    largest_tension_at: float
    strained_tension: float | None = None
    strained_at: float | None = None

    @classmethod
    def of_samples(
        cls, s: np.ndarray, z: np.ndarray, tension: np.ndarray, compliance=None
    ) -> Extremes:
        """From samples along the line (arrays of shape (n,): m, m, N, and optionally each
        sample's ``1/EA``, 1/N)."""
        low, most = int(np.argmin(z)), int(np.argmax(tension))
        strained = {}
        if compliance is not None and np.ptp(compliance) > 0:
            index = int(np.argmax(tension * compliance))
            strained = dict(strained_tension=float(tension[index]), strained_at=float(s[index]))
        return cls(
            float(z[low]),
            float(s[low]),
            float(np.max(z)),
            float(tension[most]),
            float(s[most]),
            **strained,
        )

    @classmethod
    def of_points(cls, points) -> Extremes:
        """From a few ``(s, z, tension)`` points that hold every extreme (a closed form's
        ends, touchdown and vertex), as plain floats: no array work for four numbers."""
        low = min(points, key=lambda p: p[1])
        most = max(points, key=lambda p: p[2])
        return cls(low[1], low[0], max(p[1] for p in points), most[2], most[0])


def check_equilibrium(case: Case, extremes: Extremes) -> None:
    """Warn about a solved shape where the model does not hold (see the module docstring).

    Parameters
    ----------
    case : Case
    extremes : Extremes
        Where the line is lowest, highest and most tense.
    """
    line = line_of(case)
    _warn_if_above_the_surface(line, extremes)
    _warn_if_below_the_seabed(line, extremes)
    _warn_if_strain_is_large(line, extremes)
    _warn_if_beyond_the_current_table(case.fluid.current, line, extremes)


def _warn(message: str, category: type[Warning]) -> None:
    """Warn, attributed to the first caller outside cablebody (the user's own line)."""
    level, frame = 2, sys._getframe(1)  # stacklevel 1 is this function, 2 its caller
    while frame is not None and frame.f_globals.get("__name__", "").startswith("cablebody"):
        frame, level = frame.f_back, level + 1
    warnings.warn(message, category, stacklevel=level)


def _warn_if_above_the_surface(line: Line, extremes: Extremes) -> None:
    highest = extremes.highest
    margin = _TOLERANCE * line.length
    if line.density > LIQUID_DENSITY and highest > line.free_surface + margin:
        _warn(
            f"part of the cable lies above the free surface (up to z = {highest:.6g} m, "
            f"surface at {line.free_surface:.6g} m): it is modelled as submerged, with "
            "its weight in the liquid and the liquid's drag",
            AboveSurfaceWarning,
        )


def _warn_if_below_the_seabed(line: Line, extremes: Extremes) -> None:
    configuration = line.configuration
    if configuration is Configuration.TETHERED:
        _warn_if_below_the_tether_anchor(line, extremes)
        return
    if configuration is not Configuration.TWO_POINT:
        return
    z_anchor, z_fairlead = float(line.bottom[2]), float(line.top[2])
    lowest, at = extremes.lowest, extremes.lowest_at
    margin = _TOLERANCE * line.length
    if line.seabed:  # the seabed is at the anchor's depth
        depth_below = z_anchor - lowest
        if depth_below > margin:
            _warn(
                f"the line passes {depth_below:.3g} m below the seabed (z = {z_anchor:.6g} m), "
                f"lowest at z = {lowest:.6g} m, s = {at:.6g} m from the anchor: "
                "the seabed is modelled only where the line touches down",
                SeabedWarning,
            )
        return
    end, z_end = ("anchor", z_anchor) if z_anchor <= z_fairlead else ("fairlead", z_fairlead)
    depth_below = z_end - lowest
    if depth_below > margin:
        _warn(
            f"the line hangs {depth_below:.3g} m below its {end} (z = {z_end:.6g} m), lowest "
            f"at z = {lowest:.6g} m, s = {at:.6g} m from the anchor: right for an "
            "anchor on a pile or a rock, but if the seabed is there that chain is buried; "
            "declare [seabed] to let the line rest on it",
            BelowAnchorWarning,
        )


def _warn_if_below_the_tether_anchor(line: Line, extremes: Extremes) -> None:
    z_anchor = float(line.bottom[2])
    depth_below = z_anchor - extremes.lowest
    if depth_below > _TOLERANCE * line.length:
        _warn(
            f"the tether hangs {depth_below:.3g} m below its anchor (z = {z_anchor:.6g} m), "
            f"lowest at z = {extremes.lowest:.6g} m, s = {extremes.lowest_at:.6g} m from "
            "the anchor: if the "
            "anchor is on the ground or the seabed, that part of the line would lie in it "
            "(the model has no ground contact for a tether)",
            BelowAnchorWarning,
        )


def _warn_if_strain_is_large(line: Line, extremes: Extremes) -> None:
    tension, at = extremes.largest_tension, extremes.largest_tension_at
    if extremes.strained_at is not None:
        tension, at = extremes.strained_tension, extremes.strained_at
    section = line.sections[0] if len(line.sections) == 1 else line.section_at(at)
    stiffness = section.axial_stiffness
    if stiffness is None:
        return
    strain = tension / stiffness
    if strain > LARGE_STRAIN:
        _warn(
            f"the cable is stretched by up to {strain:.3g} ({100 * strain:.3g} %, at "
            f"s = {at:.6g} m, tension {tension:.6g} N, EA {stiffness:.6g} N): "
            f"beyond {100 * LARGE_STRAIN:g} % a linear-elastic EA does not describe a real "
            "rope, so the stretched shape is an extrapolation",
            LargeStrainWarning,
        )


def _warn_if_beyond_the_current_table(current, line: Line, extremes: Extremes) -> None:
    if not isinstance(current, CurrentProfile):
        return
    levels = current.levels
    margin = _TOLERANCE * line.length
    by_depth = current.depth is not None
    ends = (
        (extremes.lowest, levels[0], "below", "last depth" if by_depth else "lowest level"),
        (extremes.highest, levels[-1], "above", "first depth" if by_depth else "highest level"),
    )
    for reached, level, side, name in ends:
        outside = reached < level - margin if side == "below" else reached > level + margin
        if not outside:
            continue
        where = f"depth {-reached:.6g} m" if by_depth else f"z = {reached:.6g} m"
        table_end = f"{-level + 0.0:.6g} m" if by_depth else f"z = {level:.6g} m"
        _warn(
            f"the cable reaches {where}, {side} its current table's {name} ({table_end}): "
            f"the current there is held at {float(current.speed_at(level)):.6g} m/s",
            CurrentTableWarning,
        )
