"""Systems of several lines: bodies in six degrees of freedom, connection points, lines.

A mooring or towing system (issue 13) is read from a TOML file with ``[[bodies]]``,
``[[points]]`` and ``[[lines]]`` (:func:`load_system`, docs/systems.md); its statics
(:func:`statics`) finds the equilibrium of every free body and point with each line solved
as a two-point line between its ends, and the 6x6 mooring stiffness of each body from the
lines' analytic end stiffness (docs/theory/system.md); its frequency-dependent 6x6
mooring impedance at each body (:func:`mooring_impedance`, ``cb.frequency(system,
omega=...)``) from the lines linearised about it.

>>> import cablebody.system as cs
>>> system = cs.load_system("examples/system_oc3_hywind.toml")  # doctest: +SKIP
>>> result = cs.statics(system)                                 # doctest: +SKIP
>>> result.summary()["bodies"]["spar"]["position"]              # doctest: +SKIP
"""

from __future__ import annotations

from .impedance import SystemImpedance, line_dynamic_stiffness, mooring_impedance
from .model import (
    LineType,
    System,
    SystemBody,
    SystemLine,
    SystemPoint,
    SystemSeabed,
    SystemStaticsSettings,
    load_system,
    system_from_dict,
)
from .moordyn import MoorDynExtras, read_moordyn, to_moordyn, write_moordyn
from .moorpy_yaml import read_moorpy_yaml
from .newton import SystemEquilibriumError, SystemSeabedWarning, offset_curve, statics
from .plot import plot_offset_curve, plot_plan
from .response import BodyResponse, body_response
from .result import SystemStaticsResult
from .toml_writer import to_toml, write_toml

__all__ = [
    "BodyResponse",
    "LineType",
    "MoorDynExtras",
    "System",
    "SystemBody",
    "SystemEquilibriumError",
    "SystemImpedance",
    "SystemLine",
    "SystemPoint",
    "SystemSeabed",
    "SystemSeabedWarning",
    "SystemStaticsResult",
    "SystemStaticsSettings",
    "body_response",
    "line_dynamic_stiffness",
    "load_system",
    "mooring_impedance",
    "offset_curve",
    "plot_offset_curve",
    "plot_plan",
    "read_moordyn",
    "read_moorpy_yaml",
    "statics",
    "system_from_dict",
    "to_moordyn",
    "to_toml",
    "write_moordyn",
    "write_toml",
]
