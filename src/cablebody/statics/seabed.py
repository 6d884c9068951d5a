"""The part of a two-point line that rests on a flat seabed (docs/theory/statics.md, 6.5).

The two-point solve shoots from the anchor on the anchor's force. When that force points
into the seabed (elevation ``phi_0 < 0``) it stands for a line lying on the seabed: its
horizontal part ``H = T_0 cos(phi_0)`` is the tension at the touchdown, and its vertical
part ``V_0 = T_0 sin(phi_0) < 0`` is minus the weight resting on the seabed, so the
grounded length ``L_b`` is where the weight from the anchor up (each section's ``w'`` per
metre, each attachment's net weight) reaches ``-V_0``. The suspended line leaves the seabed
tangentially (``V = 0``), or, when ``-V_0`` falls within an attachment's weight, at that
attachment with the rest of its weight as its lift, ``V = W - R`` (``R`` the seabed's
reaction on it).

Assumptions, as in MoorPy's model: the grounded part lies straight along the horizontal
direction of the touchdown force (lateral friction holds it there), and Coulomb friction
acts along it, lowering the tension towards the anchor by ``mu w'`` per unit length and by
``mu W`` at a grounded attachment, never below zero (each section's own ``mu``). A buoyant
section or a float cannot rest on the seabed: a trial force that would put one there has
no grounded shape (the line must leave the seabed below it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..line import Line
from .errors import NoEquilibriumError
from .line_equations import Stretch
from .profile import GroundedPiece

__all__ = ["Grounding", "Ungrounded", "check_clear_of_seabed", "grounding"]


class Ungrounded(NoEquilibriumError):
    """A trial anchor force that would put on the seabed what cannot rest there (with the
    reason: a float, a buoyant section, the whole line)."""


@dataclass(frozen=True)
class Grounding:
    """The grounded part of a line.

    Attributes
    ----------
    length : float
        Unstretched grounded length ``L_b``, m (the touchdown's arc length).
    pieces : tuple of GroundedPiece
        Bottom to top, one per section or between attachments.
    touchdown : float
        Stretched distance from the anchor to the touchdown along the seabed, m.
    lift : float
        Vertical force of the line just above the touchdown, N (0 unless the line leaves
        the seabed at an attachment).
    joints : tuple of (s, tension below, tension above)
        At each break on the seabed (and at the touchdown attachment), m, N, N.
    """

    length: float
    pieces: tuple[GroundedPiece, ...]
    touchdown: float
    lift: float
    joints: tuple[tuple[float, float, float], ...]


def grounding(
    stretches: tuple[Stretch, ...], horizontal: float, vertical: float, seabed_height: float
) -> Grounding:
    """The grounded part of a line (its :func:`~.line_equations.stretches_of`) on a seabed
    at ``seabed_height`` (m) for the anchor force ``(H, V_0)`` (N, ``V_0 < 0``; module
    docstring).

    Raises
    ------
    Ungrounded
        When that force gives no grounded shape: ``H <= 0``, or the grounded weight would
        take a buoyant section, a float or the whole line.
    """
    if horizontal <= 0:
        raise Ungrounded("the line would leave the seabed with no horizontal tension")
    need, grounded, lift, partial = -vertical, [], 0.0, None
    for stretch in stretches:
        start, end, section = stretch.start, stretch.end, stretch.section
        weight = section.weight_in_fluid
        if weight <= 0:
            raise Ungrounded(
                f"section {section.index} (from s = {start:.6g} m) is buoyant "
                f"(w' = {weight:.6g} N/m) and cannot rest on the seabed"
            )
        touchdown = start + need / weight
        if touchdown < end:
            grounded.append((start, touchdown, section))
            break
        grounded.append((start, end, section))
        need -= weight * (end - start)
        load = stretch.load
        if load is None:
            continue
        if load.net_weight < 0:
            raise Ungrounded(
                f"{load.name} at s = {load.at:.6g} m lifts the line and cannot rest on the seabed"
            )
        if need <= load.net_weight:
            lift, partial = load.net_weight - need, load
            break
        need -= load.net_weight
    else:
        raise Ungrounded("the whole line would rest on the seabed")
    loads = {s.end: s.load for s in stretches if s.load is not None}
    tensions, joints = _tensions(grounded, loads, horizontal, lift, partial)
    pieces, x = [], 0.0
    for (start, end, section), top_tension in zip(grounded, tensions, strict=True):
        piece = GroundedPiece(
            end - start,
            top_tension,
            section.friction * section.weight_in_fluid,
            section.compliance,
            seabed_height=seabed_height,
            start=start,
            x_start=x,
        )
        pieces.append(piece)
        x = piece.x_end
    return Grounding(grounded[-1][1], tuple(pieces), x, lift, tuple(joints))


def _tensions(stretches, loads, horizontal, lift, partial):
    """The tension at the top of each grounded stretch (bottom to top) and the breaks'
    tensions, from the touchdown down: friction ``mu w'`` per metre along a section, ``mu W``
    at a grounded attachment (``mu R`` at one the line leaves from), never below zero."""
    tension = horizontal
    joints = []
    if partial is not None:
        below = stretches[-1][2]
        reaction = partial.net_weight - lift
        tension = max(0.0, horizontal - below.friction * reaction)
        joints.append((partial.at, tension, math.hypot(horizontal, lift)))
    tops = []
    for index in range(len(stretches) - 1, -1, -1):
        start, end, section = stretches[index]
        tops.append(tension)
        tension = max(0.0, tension - section.friction * section.weight_in_fluid * (end - start))
        if index == 0:
            break
        load = loads.get(start)
        above = tension
        if load is not None:
            friction = stretches[index - 1][2].friction
            tension = max(0.0, tension - friction * load.net_weight)
        joints.append((start, tension, above))
    joints.reverse()
    return tops[::-1], joints


def check_clear_of_seabed(line: Line, profile, grounded_length: float) -> None:
    """Refuse a solved line on a seabed whose suspended part dips below it (the model has
    one grounded part, from the anchor): checked at 201 points of ``profile`` (absolute
    heights) from the touchdown up, to 1e-6 of the length.

    Raises
    ------
    NoEquilibriumError
    """
    if not line.seabed:
        return
    length = line.length
    lowest = float(np.min(profile(np.linspace(grounded_length, length, 201))[1]))
    if lowest < line.bottom[2] - 1e-6 * length:
        raise NoEquilibriumError(
            "the line would pass below the seabed: it would touch it again above its "
            "touchdown, and the model has one grounded part, from the anchor"
        )
