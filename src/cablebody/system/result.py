"""The equilibrium of a system: where its bodies and points sit, its lines, its stiffness."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from .._frozen import read_only
from .model import DOF_NAMES, System

__all__ = ["SystemStaticsResult"]


def _frozen_map(mapping: dict) -> MappingProxyType:
    return MappingProxyType(
        {
            key: read_only(np.asarray(value, float)) if isinstance(value, np.ndarray) else value
            for key, value in mapping.items()
        }
    )


@dataclass(frozen=True, eq=False)
class SystemStaticsResult:
    """Equilibrium of a mooring or towing system (docs/systems.md).

    Attributes
    ----------
    system : System
    body_positions : mapping of str to ndarray, shape (6,)
        ``[x, y, z, roll, pitch, yaw]`` of each body's reference point, m and rad.
    point_positions : mapping of str to ndarray, shape (3,)
        Every point's position in the earth frame, m.
    lines : mapping of str to StaticsResult
        Each line solved between its ends; its top is the end at the higher point.
    line_tops : mapping of str to str
        The name of the point at each line's top.
    stiffness : mapping of str to ndarray, shape (6, 6)
        The mooring stiffness of each body: ``-d(F, M)/d(x, y, z, rotation)`` of the
        lines alone, about the reference point in the earth frame, rotations as small
        earth-frame rotation vectors, with the free points in equilibrium and the other
        bodies held (N/m, N/rad, N m/m, N m/rad).
    line_forces : mapping of str to ndarray, shape (6,)
        The force and moment of the lines on each body about its reference point, earth
        frame, N and N m.
    iterations : int
        Newton iterations.
    residual : float
        Largest scaled force imbalance left on a free coordinate (relative to the largest
        force on the system).
    """

    system: System = field(repr=False)
    body_positions: MappingProxyType
    point_positions: MappingProxyType
    lines: MappingProxyType = field(repr=False)
    line_tops: MappingProxyType = field(repr=False)
    stiffness: MappingProxyType = field(repr=False)
    line_forces: MappingProxyType = field(repr=False)
    iterations: int
    residual: float

    def __post_init__(self):
        for name in (
            "body_positions",
            "point_positions",
            "lines",
            "line_tops",
            "stiffness",
            "line_forces",
        ):
            object.__setattr__(self, name, _frozen_map(dict(getattr(self, name))))

    # ----------------------------------------------------------------- values
    def top_tension(self, line: str) -> float:
        """Tension at the line's top (its end at the higher point), N."""
        return self.lines[line].top_tension

    def bottom_tension(self, line: str) -> float:
        """Tension at the line's bottom (its end at the lower point), N."""
        return self.lines[line].bottom_tension

    def summary(self) -> dict:
        """``{"bodies": {NAME: {"position", "stiffness"}}, "points": {NAME: {"position"}},
        "lines": {NAME: {"top_tension", "bottom_tension", "length_on_seabed"}}}``, SI:
        what ``cablebody statics SYSTEM --json`` prints."""
        return {
            "bodies": {
                name: {
                    "position": self.body_positions[name].tolist(),
                    "stiffness": self.stiffness[name].tolist(),
                }
                for name in self.body_positions
            },
            "points": {
                name: {"position": position.tolist()}
                for name, position in self.point_positions.items()
            },
            "lines": {
                name: {
                    "top_tension": result.top_tension,
                    "bottom_tension": result.bottom_tension,
                    "length_on_seabed": result.length_on_seabed,
                }
                for name, result in self.lines.items()
            },
        }

    def to_json(self) -> str:
        """:meth:`summary` as a JSON text."""
        return json.dumps(self.summary(), indent=2)

    def to_dataset(self):
        """The result as an :class:`xarray.Dataset`: body positions and stiffness over
        ``body`` and ``dof``, point positions over ``point``, line tensions over ``line``."""
        import xarray as xr

        bodies = list(self.body_positions)
        points = list(self.point_positions)
        lines = list(self.lines)
        data = {
            "body_position": (
                ("body", "dof"),
                np.array([self.body_positions[b] for b in bodies]).reshape(len(bodies), 6),
                {"long_name": "body position (x, y, z m; roll, pitch, yaw rad)"},
            ),
            "mooring_stiffness": (
                ("body", "dof", "dof_"),
                np.array([self.stiffness[b] for b in bodies]).reshape(len(bodies), 6, 6),
                {"long_name": "mooring stiffness -dF_i/dq_j", "units": "SI (N/m, N/rad, N m/rad)"},
            ),
            "point_position": (
                ("point", "axis"),
                np.array([self.point_positions[p] for p in points]),
                {"long_name": "point position", "units": "m"},
            ),
            "top_tension": (
                "line",
                [self.lines[n].top_tension for n in lines],
                {"long_name": "tension at the line's top", "units": "N"},
            ),
            "bottom_tension": (
                "line",
                [self.lines[n].bottom_tension for n in lines],
                {"long_name": "tension at the line's bottom", "units": "N"},
            ),
            "length_on_seabed": (
                "line",
                [self.lines[n].length_on_seabed for n in lines],
                {"long_name": "length on the seabed", "units": "m"},
            ),
        }
        coords = {
            "body": bodies,
            "dof": list(DOF_NAMES),
            "dof_": list(DOF_NAMES),
            "point": points,
            "axis": ["x", "y", "z"],
            "line": lines,
        }
        return xr.Dataset(data, coords=coords, attrs={"iterations": self.iterations})

    def plot(self, ax=None, **kwargs):
        """The plan view, lines coloured by their top tension
        (:func:`cablebody.system.plot.plot_plan`)."""
        from .plot import plot_plan

        return plot_plan(self, ax=ax, **kwargs)
