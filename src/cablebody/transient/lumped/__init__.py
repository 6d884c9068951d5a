"""The general time-domain engine: a 3D lumped-mass model of any line, implicit in time.

Every line the record describes (:mod:`cablebody.line`: towed, tethered, two-point;
composite sections, attachments, an end body; 3D streams) is cut into lumped masses joined
by axial springs or length constraints (:mod:`.model`), loaded by the fluid, its weight
and the seabed (:mod:`.loads`, :mod:`.assembly`), and integrated by the generalised-alpha
scheme (:mod:`.integrator`) with banded Newton solves (:mod:`.banded`), so a step costs
``O(n)`` and its length follows the accuracy asked, not the axial wave speed. A run starts
from the model's own static equilibrium (:mod:`.equilibrium`) and returns a
:class:`LumpedResult` (:mod:`.result`) with its events (:mod:`.events`).

>>> result = simulate(case, 600.0, motion=HarmonicMotion(top, (0, 0, 0.5), 0.5, ramp=20))
... # doctest: +SKIP

Theory: ``docs/theory/transient_lumped.md``.
"""

from .events import ContactEvent, SlackEvent, SnapEvent
from .model import Joint, LumpedLine, NodeLoad
from .motion import HarmonicMotion
from .result import LumpedResult, harmonic_amplitude
from .run import simulate
from .settings import LumpedSettings

__all__ = [
    "ContactEvent",
    "HarmonicMotion",
    "Joint",
    "LumpedLine",
    "LumpedResult",
    "LumpedSettings",
    "NodeLoad",
    "SlackEvent",
    "SnapEvent",
    "harmonic_amplitude",
    "simulate",
]
