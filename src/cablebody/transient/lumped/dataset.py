"""A lumped-mass run as a labelled Dataset over ``time``, ``node``, ``element``, ``joint``
and ``snap``.

Names shared with the other Datasets take their units and long names from
:data:`cablebody.io.variables.VARIABLES`; the names this one defines are declared here
(:data:`DECLARED`), with their SI units.
"""

from __future__ import annotations

import dataclasses
import json
from typing import TYPE_CHECKING

import numpy as np

from ...io.datasets import labelled_dataset, provenance_attrs
from ...io.transient import scalar_attrs
from ...io.variables import Variable

if TYPE_CHECKING:
    import xarray as xr

    from .result import LumpedResult

__all__ = ["DECLARED", "lumped_dataset"]

_FROM_BOTTOM = "from the bottom end (the anchor, the free end or the towed body)"

#: The variables of a lumped-mass run that the shared table does not define.
DECLARED = {
    "node": Variable("1", f"node number {_FROM_BOTTOM}"),
    "element": Variable("1", f"element number {_FROM_BOTTOM}"),
    "s_node": Variable("m", f"unstretched arc length of the node {_FROM_BOTTOM}"),
    "s_element": Variable("m", f"unstretched arc length of the element's mid-point {_FROM_BOTTOM}"),
    "tension_bottom_end": Variable("N", "effective tension at the element's bottom end"),
    "tension_top_end": Variable("N", "effective tension at the element's top end"),
    **{
        f"top_{axis}": Variable("m", f"{axis} of the top end, in the supports' frame")
        for axis in "xyz"
    },
    **{
        f"frame_{axis}": Variable("m", f"{axis} displacement of the supports' frame over ground")
        for axis in "xyz"
    },
    **{
        f"bottom_force_{axis}": Variable(
            "N", f"{axis} of the pull of the bottom support (or towed body) on the line"
        )
        for axis in "xyz"
    },
    "snap": Variable("1", "snap event number, in time order"),
    "snap_time": Variable("s", "when the slack line was taut again"),
    "snap_s": Variable("m", f"arc length of the element that re-tightened, {_FROM_BOTTOM}"),
    "snap_peak_tension": Variable("N", "highest tension in the line after the re-tightening"),
    "snap_peak_time": Variable("s", "when the snap's peak tension was reached"),
    "snap_peak_s": Variable("m", f"arc length of the snap's peak tension, {_FROM_BOTTOM}"),
}

_CONVENTIONS = (
    "x, y horizontal, z up, m, in the frame of the line's supports (the earth for an "
    "anchored line, the ship's translating frame for a towed one); nodes and elements are "
    "numbered from the bottom end (node 0, s = 0) to the top; tension is the effective "
    "tension at each element's mid-point; the top force is the pull of the top support (or "
    "the tethered body) on the line (docs/theory/transient_lumped.md)"
)


def lumped_dataset(result: LumpedResult) -> xr.Dataset:
    """The histories and events of ``result`` (:class:`~.result.LumpedResult`).

    Returns
    -------
    xarray.Dataset
        Coordinates ``time`` (s), ``node``, ``element``, ``joint``, ``snap`` with the arc
        lengths ``s_node``, ``s_element``, ``joint_s`` (m) and ``joint_kind``,
        ``joint_name``. Variables: ``x``, ``y``, ``z`` (time, node; m); ``tension``,
        ``tension_bottom_end``, ``tension_top_end`` (time, element; N); ``top_tension``,
        ``top_tension_x/y/z``, ``bottom_force_x/y/z`` (time; N); ``top_x/y/z`` (the top
        end, m) and, for a moving frame, ``frame_x/y/z`` (its displacement, m); ``tension_below``,
        ``tension_above`` (time, joint; N); the snap events' ``snap_time``, ``snap_s``,
        ``snap_peak_tension``, ``snap_peak_time``, ``snap_peak_s``. Global attributes: the
        summary's numbers, the settings (JSON), ``conventions`` and the provenance.
    """
    model = result.model
    tn, te, tj = ("time", "node"), ("time", "element"), ("time", "joint")
    joints = result.joints
    joint_tension = result.joint_tension
    data = {
        "x": (tn, result.position[..., 0]),
        "y": (tn, result.position[..., 1]),
        "z": (tn, result.position[..., 2]),
        "tension": (te, result.tension),
        "tension_bottom_end": (te, result.end_tension[..., 0]),
        "tension_top_end": (te, result.end_tension[..., 1]),
        "top_tension": ("time", result.top_tension),
        "tension_below": (tj, joint_tension[..., 0]),
        "tension_above": (tj, joint_tension[..., 1]),
        **{f"top_tension_{a}": ("time", result.top_force[:, i]) for i, a in enumerate("xyz")},
        **{f"top_{a}": ("time", result.top_position[:, i]) for i, a in enumerate("xyz")},
        **{f"bottom_force_{a}": ("time", result.bottom_force[:, i]) for i, a in enumerate("xyz")},
    }
    if result.frame_position is not None:
        for i, a in enumerate("xyz"):
            data[f"frame_{a}"] = ("time", result.frame_position[:, i])
    snaps = result.snap_events
    for name, field in (
        ("snap_time", "time"),
        ("snap_s", "arc_length"),
        ("snap_peak_tension", "peak_tension"),
        ("snap_peak_time", "peak_time"),
        ("snap_peak_s", "peak_arc_length"),
    ):
        data[name] = ("snap", np.array([getattr(e, field) for e in snaps], float))
    coords = {
        "time": ("time", result.time),
        "node": ("node", np.arange(model.nodes)),
        "element": ("element", np.arange(model.elements)),
        "s_node": ("node", model.node_s),
        "s_element": ("element", model.element_s),
        "joint": ("joint", np.arange(len(joints))),
        "joint_s": ("joint", np.array([j.s for j in joints], float)),
        "joint_kind": ("joint", np.array([j.kind for j in joints], str)),
        "joint_name": ("joint", np.array([j.name for j in joints], str)),
        "snap": ("snap", np.arange(len(snaps))),
    }
    attrs = {
        "title": "cablebody lumped-mass transient",
        **scalar_attrs(result.summary()),
        "settings": json.dumps(dataclasses.asdict(result.settings)),
        "conventions": _CONVENTIONS,
        **provenance_attrs(result.case),
    }
    return labelled_dataset(data, coords, attrs, declared=DECLARED)
