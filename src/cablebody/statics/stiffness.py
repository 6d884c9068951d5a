r"""The end stiffness of a two-point line: how its end forces change as its ends move.

In still water the line lies in the vertical plane of its ends and its shape is the
piecewise elastic catenary of :mod:`.composite`: the fairlead's place ``(X, Z)`` from the
anchor is a function of the anchor force ``(H, V_0)`` with an analytic Jacobian
``J = d(X, Z)/d(H, V_0)`` (docs/theory/statics.md, section 8.8: MoorPy's ``catenary``
does this for one section; here the sum runs over the sections and point loads, with the
grounded part and its friction). Inverted, it gives the in-plane changes of the forces; a
move of the fairlead across the plane turns the plane about the anchor's vertical, which
gives the transverse stiffness ``H / span`` at the top (and ``H_A / span`` at the anchor,
``H_A`` its horizontal force).

Conventions: rows and columns are ordered (bottom x, y, z, top x, y, z) in the case's
axes, and ``matrix = -d(force_bottom, force_top)/d(r_bottom, r_top)``, the forces being
those the line exerts on its supports, so that a restoring line has a positive
semi-definite matrix. The seabed of a grounded line lies at the anchor's height and moves
with it, so a rigid translation of both ends changes nothing (``matrix @ [d, d] = 0``).

Symmetry: the whole matrix is symmetric for a line that is suspended from end to end in
still water (its flexibility ``J`` is the Hessian of the complementary energy). With part
of the line on the seabed the top block is symmetric without friction, but Coulomb
friction is not conservative, so with friction it is not; and the bottom rows of a
grounded line are not the transpose of the top's (the seabed's reaction, moved with the
anchor, is not a force on it). In a current the stiffness is in general not symmetric
(the drag is a follower load); it is not computed here (:class:`NotApplicableError`): a
system differences such a line's end forces instead (:mod:`cablebody.system.current`), and
the linearised cable gives its operators at any frequency, zero included
(:meth:`cablebody.linear.LinearCable.quasi_static_stiffness`, docs/theory/grounded.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .._frozen import freeze_arrays
from ..case import Configuration
from ..errors import NotApplicableError, NumericalError
from .composite import reach, still_stretches, touchdown_friction
from .seabed import Ungrounded

__all__ = ["LineStiffness", "line_stiffness"]


@dataclass(frozen=True)
class LineStiffness:
    """The end stiffness of a two-point line and its end forces (module docstring).

    Attributes
    ----------
    matrix : ndarray, shape (6, 6), N/m
        ``-d(force_bottom, force_top)/d(r_bottom, r_top)``, rows and columns (bottom x, y,
        z, top x, y, z) in the case's axes.
    force_bottom, force_top : ndarray, shape (3,), N
        The force the line exerts on its bottom support (the anchor: towards the line) and
        on its top support (the fairlead: down and towards the anchor for a hanging line).
    """

    matrix: np.ndarray
    force_bottom: np.ndarray
    force_top: np.ndarray

    def __post_init__(self):
        freeze_arrays(self)

    @property
    def top(self) -> np.ndarray:
        """The fairlead's 3x3 block (the anchor held), N/m: ``matrix[3:, 3:]``."""
        return self.matrix[3:, 3:]

    @property
    def bottom(self) -> np.ndarray:
        """The anchor's 3x3 block (the fairlead held), N/m: ``matrix[:3, :3]``."""
        return self.matrix[:3, :3]


def line_stiffness(result) -> LineStiffness:
    """The end stiffness of a solved two-point line (module docstring).

    Parameters
    ----------
    result : StaticsResult
        A two-point line's equilibrium in still water (any solver: the stiffness is that
        of the piecewise catenary through its end forces).

    Returns
    -------
    LineStiffness

    Raises
    ------
    NotApplicableError
        For a towed or tethered line (one end is not held), a line in a current, or a line
        with no horizontal tension (vertical or slack: no plane to turn).
    NumericalError
        If the equilibrium's end force gives no shape (a defect).
    """
    line = result.line
    if line.configuration is not Configuration.TWO_POINT:
        raise NotApplicableError(
            "line stiffness: needs a two-point line (both ends held, [ends]); a towed or "
            "tethered line has a free end"
        )
    if not line.stream.at_rest:
        raise NotApplicableError(
            "line stiffness: computed for a line in still water only (in a current it "
            "needs the shooting's sensitivities, not yet available)"
        )
    bottom, top = result.shape([0.0, line.length]).T
    force_bottom = bottom[3] * bottom[4:7]
    force_top = -top[3] * top[4:7]
    horizontal = math.hypot(force_top[0], force_top[1])
    dx, dy = (float(v) for v in line.top[:2] - line.bottom[:2])
    span = math.hypot(dx, dy)
    if not horizontal > 0.0 or span == 0.0:
        raise NotApplicableError(
            "line stiffness: the line has no horizontal tension (vertical or slack), so "
            "its vertical plane and transverse stiffness are not defined"
        )
    stretches = still_stretches(line)
    hung = math.fsum(s.section.weight_in_fluid * (s.end - s.start) for s in stretches)
    hung += math.fsum(s.load.net_weight for s in stretches if s.load is not None)
    vertical = -float(force_top[2]) - hung  # V_0 = V_top less what hangs below it
    try:
        found = reach(stretches, line.seabed, horizontal, vertical)
    except Ungrounded as error:
        raise NumericalError(f"line stiffness: the end force gives no shape ({error})") from None
    flexibility = found.jacobian  # d(X, Z)/d(H, V_0), m/N
    in_plane = np.linalg.inv(flexibility)  # d(H, V_0)/d(X, Z), N/m
    top_local = _local(in_plane, horizontal / span)
    if found.ground is None:
        bottom_local = top_local  # the anchor force is (H, V_0)
    else:
        # The anchor force is (T_A, 0) along the seabed: T_A = H less the friction drop,
        # which moves with the touchdown (dT_A/dV_0 = mu there), and none once slack.
        anchor_tension = found.ground.pieces[0].lower_tension
        rates = np.zeros(2)
        if anchor_tension > 0.0:
            rates = np.array([1.0, touchdown_friction(found.ground, stretches)])
        rows = np.vstack([rates @ in_plane, np.zeros(2)])
        bottom_local = _local(rows, anchor_tension / span)
    turn = np.array([[dx / span, -dy / span, 0.0], [dy / span, dx / span, 0.0], [0.0, 0.0, 1.0]])
    bottom_block = turn @ bottom_local @ turn.T
    top_block = turn @ top_local @ turn.T
    matrix = np.block([[bottom_block, -bottom_block], [-top_block, top_block]])
    return LineStiffness(matrix, force_bottom, force_top)


def _local(in_plane: np.ndarray, transverse: float) -> np.ndarray:
    """The 3x3 block in the line's axes (along, across, up) from the in-plane 2x2 block
    (along, up) and the transverse stiffness, N/m."""
    block = np.zeros((3, 3))
    block[np.ix_([0, 2], [0, 2])] = in_plane
    block[1, 1] = transverse
    return block
