"""Transient: the towed cable in the time domain while the ship changes speed.

Vaz & Patel's linked-element model (:mod:`.model`), started from its exact steady tow at
the initial speed (:mod:`.equilibrium`), integrated by scipy's ``solve_ivp``
(:mod:`.integrators`, :mod:`.solver`) under a speed history
(:mod:`cablebody.speed_profiles`), giving a :class:`TransientResult` (:mod:`.result`).
The verb is :func:`transient` (``cablebody.transient`` is this package made callable).
Theory: ``docs/theory/transient.md``.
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
from .result import SlackEvent, TransientResult
from .solver import transient

__all__ = [
    "INTEGRATORS",
    "SPEED_PROFILES",
    "ConstantSpeed",
    "FunctionSpeed",
    "LinearRamp",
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
