"""A linked-element transient result as a labelled Dataset over ``time``, ``node``,
``element`` and ``joint`` (none: the cable is uniform); the lumped engine's is
:mod:`cablebody.transient.lumped.dataset`, with the same names where they mean the same."""

from __future__ import annotations

import json
from typing import TYPE_CHECKING

import numpy as np

from .datasets import labelled_dataset, provenance_attrs

if TYPE_CHECKING:
    import xarray as xr

    from ..transient.result import TransientResult

__all__ = ["scalar_attrs", "transient_dataset"]


def scalar_attrs(summary: dict) -> dict:
    """The numbers and strings of a summary, as NetCDF attributes take them (its lists,
    the events, are variables of the Dataset; a None is left out)."""
    return {key: value for key, value in summary.items() if isinstance(value, (int, float, str))}


_CONVENTIONS = (
    "x horizontal (along the stream and the tow), z up, m; nodes and elements are numbered "
    "from the free end (node 0, s = 0) to the towing point (node n, s = length); x is in the "
    "ship frame (the towing point stays at the tow's point), x_earth = x + ship_distance; "
    "angle is that of the element's tangent, pointing from bottom to top, from +x; tension "
    "is the effective tension at each element's mid-point; the top tension is the pull of "
    "the towing point on the cable (docs/theory/transient.md)"
)


def transient_dataset(result: TransientResult) -> xr.Dataset:
    """The histories over ``time``, ``node`` and ``element``.

    Returns
    -------
    xarray.Dataset
        Coordinates ``time`` (s), ``node``, ``element`` and their arc lengths ``s_node``,
        ``s_element`` (m from the free end), ``joint`` (empty). Variables: ``x``,
        ``x_earth``, ``y`` (zero), ``z`` (time, node; m), ``angle`` (rad) and
        ``angular_rate`` (rad/s) (time, element), ``tension`` (time, element; N),
        ``top_tension``, ``top_tension_x``, ``top_tension_y`` (zero), ``top_tension_z``,
        ``top_tension_horizontal``, ``top_tension_vertical`` (the same as x and z; N),
        ``top_angle`` (rad), ``ship_speed`` (m/s),
        ``ship_distance`` (m), each with ``units`` and ``long_name``. Global attributes: the
        summary (``result.summary()``), the settings, ``cablebody_version``,
        ``conventions`` and ``case`` (JSON, SI; a Python callable speed is given by name).
    """
    n = result.elements
    tn, te = ("time", "node"), ("time", "element")
    histories = {
        "x": (tn, result.x),
        "x_earth": (tn, result.x_earth),
        "y": (tn, np.zeros_like(result.x)),
        "z": (tn, result.z),
        "angle": (te, result.angle),
        "angular_rate": (te, result.angular_rate),
        "tension": (te, result.tension),
        "top_tension": ("time", result.top_tension),
        "top_tension_horizontal": ("time", result.top_tension_x),
        "top_tension_vertical": ("time", result.top_tension_z),
        "top_tension_x": ("time", result.top_tension_x),
        "top_tension_y": ("time", result.top_tension_y),
        "top_tension_z": ("time", result.top_tension_z),
        "top_angle": ("time", result.top_angle),
        "ship_speed": ("time", result.ship_speed),
        "ship_distance": ("time", result.ship_distance),
    }
    data = {name: (dims, np.asarray(values, float)) for name, (dims, values) in histories.items()}
    coords = {
        "time": ("time", np.asarray(result.time, float)),
        "node": ("node", np.arange(n + 1)),
        "element": ("element", np.arange(n)),
        "s_node": ("node", result.node_arc_length),
        "s_element": ("element", result.element_arc_length),
        "joint": ("joint", np.arange(0)),
    }
    settings = result.settings.model_dump(mode="json", exclude_none=True)
    attrs = {
        "title": "cablebody transient: towed cable under a change of speed",
        **scalar_attrs(result.summary()),
        "settings": json.dumps(settings),
        "conventions": _CONVENTIONS,
        **provenance_attrs(result.case),
    }
    return labelled_dataset(data, coords, attrs)
