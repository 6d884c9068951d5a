"""A frequency response as a labelled :class:`xarray.Dataset` (NetCDF-3 ready).

Complex amplitudes are stored with a ``part`` dimension (``real``, ``imag``), since NetCDF 3
has no complex type (:func:`cablebody.io.datasets.write_netcdf`).
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING

import numpy as np
import xarray as xr

from .datasets import cablebody_version

if TYPE_CHECKING:
    from ..frequency.result import FrequencyResult

__all__ = ["frequency_dataset"]

_CONVENTIONS = (
    "exp(i omega t); x horizontal (along the stream), z up; forces are those of the cable on "
    "the top support (the buoy); motion along x or z of the top end; pitch about +y, turning "
    "+z towards +x; tension is the effective tension; s is the unstretched arc length from "
    "the anchor"
)


def _split(values: np.ndarray) -> np.ndarray:
    values = np.asarray(values)
    return np.stack([values.real, values.imag], axis=-1)


def frequency_dataset(result: FrequencyResult) -> xr.Dataset:
    """Dataset over ``omega`` (rad/s): force operators, top tension, state along the cable,
    and with a buoy the RAOs and top tension per unit wave amplitude."""
    cable = result.cable
    coords = {
        "omega": ("omega", cable.omega, {"units": "rad/s", "long_name": "angular frequency"}),
        "force": ("force", ["X", "Z"], {"long_name": "force component on the top support"}),
        "motion": ("motion", ["x", "z"], {"long_name": "top motion component"}),
        "s": ("s", cable.arc_length, {"units": "m", "long_name": "arc length from the anchor"}),
        "part": ("part", ["real", "imag"]),
    }
    variables = {
        "force_velocity": (
            ("omega", "force", "motion", "part"),
            _split(cable.velocity_operators),
            {"units": "N s/m", "long_name": "force per unit top velocity (Breslin dX/dxdot ...)"},
        ),
        "force_displacement": (
            ("omega", "force", "motion", "part"),
            _split(cable.impedance),
            {"units": "N/m", "long_name": "force per unit top displacement"},
        ),
        "lateral_force_displacement": (
            ("omega", "part"),
            _split(cable.lateral_impedance),
            {"units": "N/m", "long_name": "out-of-plane force per unit out-of-plane displacement"},
        ),
        "top_tension": (
            ("omega", "motion", "part"),
            _split(cable.top_tension),
            {"units": "N/m", "long_name": "top tension amplitude per unit top displacement"},
        ),
        "tension": (
            ("omega", "motion", "s", "part"),
            _split(cable.tension),
            {"units": "N/m", "long_name": "dynamic tension along the cable per unit top motion"},
        ),
        "angle": (
            ("omega", "motion", "s", "part"),
            _split(cable.angle),
            {"units": "rad/m", "long_name": "dynamic angle along the cable per unit top motion"},
        ),
    }
    attrs = {
        "title": "cablebody frequency response",
        "drag_linearisation": result.drag,
        "top_tension_static": float(result.equilibrium.top_tension),
        "top_angle_static": float(result.equilibrium.top_angle),
        "cablebody_version": cablebody_version(),
        "conventions": _CONVENTIONS,
        "case": json.dumps(result.case.model_dump(mode="json", exclude_none=True)),
    }
    if result.buoy is not None:
        coords["dof"] = ("dof", ["surge", "heave", "pitch"])
        variables["rao"] = (
            ("omega", "dof", "part"),
            _split(result.buoy.rao),
            {"units": "m/m, m/m, rad/m", "long_name": "buoy response per unit wave amplitude"},
        )
        variables["top_tension_per_wave"] = (
            ("omega", "part"),
            _split(result.buoy.top_tension),
            {"units": "N/m", "long_name": "top tension amplitude per unit wave amplitude"},
        )
        natural = result.natural_frequencies
        attrs["natural_frequencies"] = np.where(np.isfinite(natural), natural, -1.0)
        attrs["heave_natural_frequency"] = float(result.heave_natural_frequency or -1.0)
    return xr.Dataset(variables, coords=coords, attrs=attrs)
