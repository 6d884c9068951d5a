"""Transient: any line in the time domain, from its equilibrium.

Two models behind one verb, :func:`transient` (``cablebody.transient`` is this package
made callable), chosen by ``[simulation] method`` (:mod:`.engine`): the 3D lumped-mass
engine (:mod:`.lumped`: towed, tethered and two-point lines, composite, stretch, slack
and snap, the seabed, a moving top, turns and tracks; generalised-alpha with banded
Newton solves, ``docs/theory/transient_lumped.md``), and Vaz & Patel's planar
linked-element model of the towed cable (:mod:`.model`, started from its exact steady tow
at the initial speed, :mod:`.equilibrium`, integrated by scipy's ``solve_ivp``,
:mod:`.integrators`, :mod:`.solver`; ``docs/theory/transient.md``). Both results,
:class:`LumpedResult` and :class:`TransientResult` (:mod:`.result`), keep one contract
(:class:`History`).
"""

from ..settings.simulation import SimulationSettings
from ..speed_profiles import (
    SPEED_PROFILES,
    ConstantSpeed,
    FunctionSpeed,
    LinearRamp,
    ParabolicRamp,
    SpeedProfile,
    TableSpeed,
)
from ..verbs import callable_package
from .errors import SlackCableError, SlackWarning, TransientError
from .integrators import INTEGRATORS
from .lumped import LumpedResult
from .result import History, SlackEvent, TransientResult
from .solver import transient

__all__ = [
    "INTEGRATORS",
    "SPEED_PROFILES",
    "ConstantSpeed",
    "FunctionSpeed",
    "History",
    "LinearRamp",
    "LumpedResult",
    "ParabolicRamp",
    "SimulationSettings",
    "SlackCableError",
    "SlackEvent",
    "SlackWarning",
    "SpeedProfile",
    "TableSpeed",
    "TransientError",
    "TransientResult",
    "transient",
]

callable_package(__name__, transient)
