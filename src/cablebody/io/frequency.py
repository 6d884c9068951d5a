"""A frequency response as a labelled Dataset over ``omega``.

The operators, tensions and RAOs are complex amplitudes (``exp(i omega t)``) and stay
complex in memory; :func:`cablebody.io.write_netcdf` splits them for the file. A natural
frequency that does not exist is NaN.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .datasets import labelled_dataset, provenance_attrs

if TYPE_CHECKING:
    import xarray as xr

    from ..frequency.result import FrequencyResult

__all__ = ["frequency_dataset"]

_CONVENTIONS = (
    "exp(i omega t); x horizontal (along the stream), z up; forces are those of the cable on "
    "the top support (the buoy); motion along x or z of the top end; pitch about +y, turning "
    "+z towards +x; tension is the effective tension; s is the unstretched arc length from "
    "the anchor"
)


def frequency_dataset(result: FrequencyResult) -> xr.Dataset:
    """Dataset over ``omega`` (rad/s): force operators, top tension, the state along the
    cable, and with a buoy the RAOs and top tension per unit wave amplitude (complex).

    Global attributes with a buoy: ``natural_frequencies`` (rad/s, NaN where a mode has
    none) and ``heave_natural_frequency`` (rad/s, NaN if none).
    """
    cable = result.cable
    coords = {
        "omega": ("omega", cable.omega),
        "force": ("force", ["X", "Z"]),
        "motion": ("motion", ["x", "z"]),
        "s": ("s", cable.arc_length),
    }
    data = {
        "force_velocity": (("omega", "force", "motion"), cable.velocity_operators),
        "force_displacement": (("omega", "force", "motion"), cable.impedance),
        "lateral_force_displacement": ("omega", cable.lateral_impedance),
        "dynamic_top_tension": (("omega", "motion"), cable.top_tension),
        "dynamic_tension": (("omega", "motion", "s"), cable.tension),
        "dynamic_angle": (("omega", "motion", "s"), cable.angle),
    }
    attrs = {
        "title": "cablebody frequency response",
        "drag_linearisation": result.drag,
        **({} if result.drag_amplitude is None else {"drag_amplitude_m": result.drag_amplitude}),
        "top_tension_static": float(result.equilibrium.top_tension),
        "top_angle_static": float(result.equilibrium.top_angle),
        "conventions": _CONVENTIONS,
        **provenance_attrs(result.case),
    }
    if result.buoy is not None:
        coords["dof"] = ("dof", ["surge", "heave", "pitch"])
        data["rao"] = (("omega", "dof"), result.buoy.rao)
        data["top_tension_per_wave"] = ("omega", result.buoy.top_tension)
        heave = result.heave_natural_frequency
        attrs["natural_frequencies"] = np.asarray(result.natural_frequencies, float)
        attrs["heave_natural_frequency"] = math.nan if heave is None else float(heave)
    return labelled_dataset(data, coords, attrs)
