"""Statics results as labelled Datasets: the profile over arc length, and its segments."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from .datasets import labelled_dataset, provenance_attrs

if TYPE_CHECKING:
    import xarray as xr

    from ..statics.result import Segments, StaticsResult

__all__ = ["segments_dataset", "statics_dataset"]

_CONVENTIONS = (
    "x horizontal (along the stream), z up, m; s is the unstretched arc length from the "
    "bottom end (free end, towed body or anchor, s = 0) to the top end (towing point, "
    "tethered body or fairlead, s = length); angle is that of the tangent, pointing from "
    "bottom to top, from the +x axis; tension is the effective tension "
    "(docs/theory/statics.md)"
)


def statics_dataset(result: StaticsResult) -> xr.Dataset:
    """A statics result as a Dataset over arc length.

    Parameters
    ----------
    result : StaticsResult

    Returns
    -------
    xarray.Dataset
        Dimension ``s`` (unstretched arc length from the bottom end, m) and variables
        ``x``, ``z`` (m), ``tension``, ``wall_tension`` (N) and ``angle`` (rad), each with
        ``units`` and ``long_name``. Global attributes: the keys of ``result.summary()``
        (SI), ``solver``, ``iterations``, ``residual`` (m), ``cablebody_version``,
        ``conventions`` and ``case`` (the case as a JSON string, SI values).
    """
    data = {
        name: ("s", np.asarray(values, float))
        for name, values in (
            ("x", result.x),
            ("z", result.z),
            ("tension", result.tension),
            ("wall_tension", result.wall_tension),
            ("angle", result.angle),
        )
    }
    attrs = {
        "title": f"cablebody statics: {result.configuration.value} cable",
        **result.summary(),
        "solver": result.solver,
        "iterations": int(result.iterations),
        "residual": float(result.residual),
        "conventions": _CONVENTIONS,
        **provenance_attrs(result.case),
    }
    return labelled_dataset(data, {"s": ("s", np.asarray(result.arc_length, float))}, attrs)


def segments_dataset(segments: Segments) -> xr.Dataset:
    """The cable's straight segments (DeLaurier's model) over ``segment``, bottom first."""
    names = ("start", "length", "mean_angle", "mean_tension", "tension_gradient")
    data = {name: ("segment", getattr(segments, name)) for name in names}
    coords = {"segment": ("segment", np.arange(len(segments)))}
    attrs = {"title": "cablebody segments of a statics result", **provenance_attrs()}
    return labelled_dataset(data, coords, attrs)
