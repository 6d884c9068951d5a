"""Frequency response (Breslin 1974): cable force operators and the moored buoy's response.

The verb is :func:`frequency` (``cablebody.frequency`` is this package made callable):

>>> fr = cb.frequency(case)                # doctest: +SKIP
>>> fr.velocity_operators                   # (n, 2, 2) dF/d(velocity), N s/m
>>> fr.buoy.rao                             # (n, 3) with a [buoy]
>>> fr.to_dataset(); fr.plot()             # doctest: +SKIP

Modules: :mod:`.solver` (the verb), :mod:`.operators` (force operators from the linearised cable),
:mod:`.taut_vertical` (Breslin's closed form), :mod:`.coupling` (buoy matrix of eq. 85,
RAOs, natural frequencies of eq. 90), :mod:`.result`.
"""

from __future__ import annotations

from ..settings.frequency import FrequencySettings
from ..verbs import callable_package
from .coupling import BuoyResponse, buoy_response, natural_frequencies
from .errors import LinearisationError
from .operators import CableOperators, cable_operators
from .result import FrequencyResult
from .solver import frequency
from .taut_vertical import TautVerticalCable

__all__ = [
    "BuoyResponse",
    "CableOperators",
    "FrequencyResult",
    "FrequencySettings",
    "LinearisationError",
    "TautVerticalCable",
    "buoy_response",
    "cable_operators",
    "frequency",
    "natural_frequencies",
]


callable_package(__name__, frequency)
