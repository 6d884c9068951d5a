"""cablebody: cables in a fluid stream and the bodies they tow, tether or moor.

The public verbs follow one pattern: a :class:`Case` in, a result object out.

>>> import cablebody as cb
>>> case = cb.load_case("examples/hopland_HA_0.566.toml")   # doctest: +SKIP
>>> eq = cb.statics(case)                                    # doctest: +SKIP
>>> eq.top_tension, eq.top_angle, eq.layback                 # doctest: +SKIP
"""

from importlib.metadata import PackageNotFoundError, version

from . import (
    stability,  # callable too: cb.stability(case) (see stability/__init__.py)
    statics,  # the package is callable: cb.statics(case) (see statics/__init__.py)
)
from .bodies import Body
from .cable import Cable
from .case import Case, CaseError, Configuration, load_case
from .environment import CurrentProfile, Fluid
from .frequency import frequency_response as frequency_response  # the verb (Breslin)
from .stability import StabilityError, StabilityResult, critical_length, root_locus
from .statics import StaticsError, StaticsResult
from .sweep import sweep as sweep  # the verb: one analysis over many cases
from .transient import simulate as simulate  # the verb (Vaz & Patel)

try:
    __version__ = version("cablebody")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0+unknown"

__all__ = [
    "Body",
    "Cable",
    "Case",
    "CaseError",
    "Configuration",
    "CurrentProfile",
    "Fluid",
    "StabilityError",
    "StabilityResult",
    "StaticsError",
    "StaticsResult",
    "__version__",
    "critical_length",
    "load_case",
    "root_locus",
    "simulate",
    "stability",
    "statics",
    "sweep",
]
