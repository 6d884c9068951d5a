"""Statics results as labelled Datasets: the profile over arc length, and its segments."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .datasets import labelled_dataset, provenance_attrs

if TYPE_CHECKING:
    import xarray as xr

    from ..statics.result import Segments, StaticsResult

__all__ = ["segments_dataset", "statics_dataset", "statics_summary"]

_CONVENTIONS = (
    "x, y horizontal (x along the stream of a planar case), z up, m; s is the unstretched "
    "arc length from the bottom end (free end, towed body or anchor, s = 0) to the top end "
    "(towing point, tethered body or fairlead, s = length); the tangent is the unit vector "
    "pointing from bottom to top, and angle = atan2(tangent_z, tangent_x); tension is the "
    "effective tension (docs/theory/statics.md); at a joint or attachment the values along "
    "s are those just above it, and the joint dimension gives the tensions on both sides"
)


def statics_summary(result: StaticsResult) -> dict:
    """What ``cablebody statics --json`` prints (and a notebook's table shows), SI.

    Returns
    -------
    dict
        The keys of ``result.summary()``, ``layback_y`` (``y_top - y_bottom``, m) and
        ``joints``: one :meth:`~cablebody.statics.result.Joint.summary` per section joint
        and attachment, bottom to top (``s``, ``kind``, ``name``, ``x``, ``y``, ``z``,
        ``tension``, ``tension_below``, ``tension_above``; an empty list for a uniform
        line).
    """
    return {
        **result.summary(),
        "layback_y": result.layback_y,
        "joints": [joint.summary() for joint in result.joints],
    }


def statics_dataset(result: StaticsResult) -> xr.Dataset:
    """A statics result as a Dataset over arc length, and over its joints.

    Parameters
    ----------
    result : StaticsResult

    Returns
    -------
    xarray.Dataset
        Dimension ``s`` (unstretched arc length from the bottom end, m) and variables
        ``x``, ``y``, ``z`` (m), ``tension``, ``wall_tension`` (N), ``angle`` (rad), the
        unit tangent ``tangent_x``, ``tangent_y``, ``tangent_z`` and ``section`` (the
        section's number from the bottom, the upper one at a joint). Dimension ``joint``
        (every section joint and attachment, bottom to top; length 0 for a uniform line):
        ``joint_s``, ``joint_kind``, ``joint_name``, ``joint_x``, ``joint_y``, ``joint_z``,
        ``tension_below``, ``tension_above``. Scalars ``layback_y`` and ``touchdown_x``,
        ``touchdown_y``, ``touchdown_z`` (NaN when no line rests on the seabed). Each
        variable has ``units`` and ``long_name``. Global attributes: the keys of
        ``result.summary()`` (SI), ``solver``, ``iterations``, ``residual`` (m),
        ``cablebody_version``, ``conventions`` and ``case`` (the case as a JSON string, SI
        values).
    """
    s = np.asarray(result.arc_length, float)
    tangent = np.asarray(result.tangent, float)
    along = {
        "x": result.x,
        "y": result.y,
        "z": result.z,
        "tension": result.tension,
        "wall_tension": result.wall_tension,
        "angle": result.angle,
        "tangent_x": tangent[:, 0],
        "tangent_y": tangent[:, 1],
        "tangent_z": tangent[:, 2],
    }
    data = {name: ("s", np.asarray(values, float)) for name, values in along.items()}
    data["section"] = ("s", np.asarray(result.line.section_index(s), int))
    data.update(_joint_variables(result.joints))
    touchdown = np.full(3, np.nan) if result.touchdown is None else result.touchdown
    data["layback_y"] = ((), result.layback_y)
    for axis, value in zip("xyz", touchdown, strict=True):
        data[f"touchdown_{axis}"] = ((), float(value))
    attrs = {
        "title": f"cablebody statics: {result.configuration.value} cable",
        **result.summary(),
        "solver": result.solver,
        "iterations": int(result.iterations),
        "residual": float(result.residual),
        "conventions": _CONVENTIONS,
        **provenance_attrs(result.case),
    }
    coords = {"s": ("s", s), "joint": ("joint", np.arange(len(result.joints)))}
    return labelled_dataset(data, coords, attrs)


def _joint_variables(joints) -> dict:
    """The joints' variables over ``joint`` (kinds and names as str arrays, so that the
    variables of a line without joints still have a type)."""
    numbers = np.array(
        [(j.s, *j.position, j.tension_below, j.tension_above) for j in joints], float
    ).reshape(-1, 6)
    s, x, y, z, below, above = numbers.T
    return {
        name: ("joint", values)
        for name, values in (
            ("joint_s", s),
            ("joint_kind", np.array([joint.kind for joint in joints], str)),
            ("joint_name", np.array([joint.name for joint in joints], str)),
            ("joint_x", x),
            ("joint_y", y),
            ("joint_z", z),
            ("tension_below", below),
            ("tension_above", above),
        )
    }


def segments_dataset(segments: Segments) -> xr.Dataset:
    """The cable's straight segments (DeLaurier's model) over ``segment``, bottom first."""
    names = ("start", "length", "mean_angle", "mean_tension", "tension_gradient")
    data = {name: ("segment", getattr(segments, name)) for name in names}
    coords = {"segment": ("segment", np.arange(len(segments)))}
    attrs = {"title": "cablebody segments of a statics result", **provenance_attrs()}
    return labelled_dataset(data, coords, attrs)
