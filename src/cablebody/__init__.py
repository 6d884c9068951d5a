"""cablebody: cables in a fluid stream and the bodies they tow, tether or moor.

The public verbs follow one pattern: a :class:`Case` in, a result object out.

>>> import cablebody as cb
>>> case = cb.load_case("examples/hopland_HA_0.566.toml")   # doctest: +SKIP
>>> eq = cb.statics(case)                                    # doctest: +SKIP
>>> eq.top_tension, eq.top_angle, eq.layback                 # doctest: +SKIP
"""

from importlib.metadata import PackageNotFoundError, version

from . import statics  # the package is callable: cb.statics(case) (see statics/__init__.py)
from .bodies import Body
from .cable import Cable
from .case import Case, CaseError, Configuration, load_case
from .environment import CurrentProfile, Fluid
from .statics import StaticsError, StaticsResult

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
    "StaticsError",
    "StaticsResult",
    "__version__",
    "load_case",
    "statics",
]
