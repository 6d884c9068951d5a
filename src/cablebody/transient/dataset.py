"""A transient result as a labelled :class:`xarray.Dataset` (saved with ``io.write_netcdf``)."""

from __future__ import annotations

import json
from typing import TYPE_CHECKING

import numpy as np
import xarray as xr

if TYPE_CHECKING:
    from .result import TransientResult

__all__ = ["transient_dataset"]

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
        ``s_element`` (m from the free end). Variables: ``x``, ``x_earth``, ``z`` (time,
        node; m), ``angle`` (rad) and ``angular_rate`` (rad/s) (time, element),
        ``tension`` (time, element; N), ``top_tension``, ``top_tension_horizontal``,
        ``top_tension_vertical`` (N), ``top_angle`` (rad), ``ship_speed`` (m/s),
        ``ship_distance`` (m), each with ``units`` and ``long_name``. Global attributes: the
        summary (``result.summary()``), the settings, ``cablebody_version``,
        ``conventions`` and ``case`` (JSON, SI; a Python callable speed is given by name).
    """
    from ..io.datasets import cablebody_version

    n = result.elements
    node = ("node", np.arange(n + 1))
    element = ("element", np.arange(n))

    def var(dims, values, units, long_name):
        return (dims, np.asarray(values, float), {"units": units, "long_name": long_name})

    tn, te = ("time", "node"), ("time", "element")
    data = {
        "x": var(tn, result.x, "m", "node position along x, ship frame"),
        "x_earth": var(tn, result.x_earth, "m", "node position along x, earth frame"),
        "z": var(tn, result.z, "m", "node height (positive up)"),
        "angle": var(te, result.angle, "rad", "element angle from +x, bottom to top"),
        "angular_rate": var(te, result.angular_rate, "rad/s", "element angular velocity"),
        "tension": var(te, result.tension, "N", "effective tension at element mid-point"),
        "top_tension": var("time", result.top_tension, "N", "top tension"),
        "top_tension_horizontal": var(
            "time", result.top_tension_x, "N", "horizontal component of the top tension"
        ),
        "top_tension_vertical": var(
            "time", result.top_tension_z, "N", "vertical component of the top tension"
        ),
        "top_angle": var("time", result.top_angle, "rad", "angle of the top tension from +x"),
        "ship_speed": var("time", result.ship_speed, "m/s", "tow speed"),
        "ship_distance": var("time", result.ship_distance, "m", "distance run since t = 0"),
    }
    coords = {
        "time": ("time", np.asarray(result.time, float), {"units": "s", "long_name": "time"}),
        "node": node,
        "element": element,
        "s_node": ("node", result.node_arc_length, {"units": "m", "long_name": "arc length"}),
        "s_element": (
            "element",
            result.element_arc_length,
            {"units": "m", "long_name": "arc length of element mid-point"},
        ),
    }
    summary = result.summary()
    settings = result.settings.model_dump(mode="json", exclude_none=True)
    attrs = {
        "title": "cablebody transient: towed cable under a change of speed",
        **{key: value for key, value in summary.items()},
        "settings": json.dumps(settings),
        "cablebody_version": cablebody_version(),
        "conventions": _CONVENTIONS,
        "case": json.dumps(result.case.model_dump(mode="json", exclude_none=True)),
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)
