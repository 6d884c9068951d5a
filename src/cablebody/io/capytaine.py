"""A :class:`~cablebody.bodies.buoy.Buoy` from a capytaine hydrodynamic dataset.

capytaine (``capytaine.assemble_dataset``) tabulates the added mass, radiation damping and
wave exciting forces of a floating body over frequency. :func:`buoy_from_capytaine` reads
such a dataset, in memory or from the NetCDF file capytaine writes, into the buoy's
frequency tables. Only xarray is needed (imported when a dataset is read); capytaine
itself is not imported.

capytaine writes ``Re(X exp(-i omega t))``; cablebody uses ``exp(+i omega t)``, so the
complex forces are conjugated here. A NetCDF file keeps each complex variable as real and
imaginary parts along a ``complex`` dimension (``"re"``, ``"im"``,
``capytaine.io.xarray.separate_complex_values``); they are merged back on reading.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from pydantic import ValidationError

from ..bodies.buoy import Buoy, MatrixTable, VectorTable
from ..errors import InputError

if TYPE_CHECKING:
    import xarray as xr

__all__ = ["buoy_from_capytaine"]

#: The buoy's degrees of freedom, as capytaine names them, in cablebody's order.
DOFS = ("Surge", "Heave", "Pitch")
_MATRICES = ("added_mass", "radiation_damping")
_FORCES = ("diffraction_force", "Froude_Krylov_force")
_EXPECTED = (
    "expected a capytaine dataset with added_mass, radiation_damping and diffraction_force "
    "and/or Froude_Krylov_force over omega, radiating_dof and influenced_dof"
)


def buoy_from_capytaine(
    dataset_or_path,
    mass: float,
    pitch_inertia: float,
    attachment=(0.0, 0.0),
    hydrostatic=None,
    wave_direction: float = 0.0,
) -> Buoy:
    """A buoy from a capytaine hydrodynamic dataset (``capytaine.assemble_dataset``).

    Parameters
    ----------
    dataset_or_path : xarray.Dataset or path
        With ``omega``, ``radiating_dof``, ``influenced_dof`` and the variables
        ``added_mass``, ``radiation_damping`` and ``diffraction_force`` (plus
        ``Froude_Krylov_force``), with dofs named ``Surge``, ``Heave``, ``Pitch``.
        A NetCDF file written by capytaine (complex parts along a ``complex``
        dimension) is read too.
    mass, pitch_inertia : kg, kg m^2
    attachment : (x_c, z_c), m
    hydrostatic : 3 x 3, optional
        Default: the dataset's ``hydrostatic_stiffness`` if present.
    wave_direction : rad
        Which wave heading of the dataset (0: waves travelling towards +x).

    Returns
    -------
    Buoy
        Added mass, damping and exciting force tabulated at the dataset's ``omega``
        (ascending).

    Raises
    ------
    InputError
        The file cannot be read or is not NetCDF, or the dataset lacks a variable,
        coordinate or dof named above; the message names the file (or "the capytaine
        dataset") and what was expected.

    Notes
    -----
    capytaine writes ``Re(X exp(-i omega t))``; cablebody uses ``exp(+i omega t)``,
    so its complex forces are conjugated here.
    """
    dataset, source = _open(dataset_or_path)
    dataset = _merge_complex(dataset)
    _check(dataset, source)
    data = dataset.sortby("omega")
    omega = tuple(float(w) for w in data["omega"].values)
    dofs = list(DOFS)

    def matrix(name: str) -> MatrixTable:
        values = data[name].sel(radiating_dof=dofs, influenced_dof=dofs)
        values = values.transpose("omega", "influenced_dof", "radiating_dof").values
        return MatrixTable(omega=omega, values=_rows(np.real(values)))

    force = exciting_force(data, dofs, wave_direction)
    if hydrostatic is None and "hydrostatic_stiffness" in data:
        stiffness = data["hydrostatic_stiffness"].sel(radiating_dof=dofs, influenced_dof=dofs)
        hydrostatic = stiffness.transpose("influenced_dof", "radiating_dof").values.real
    if hydrostatic is None:
        hydrostatic = np.zeros((3, 3))
    try:
        return Buoy(
            mass=mass,
            pitch_inertia=pitch_inertia,
            added_mass=matrix("added_mass"),
            damping=matrix("radiation_damping"),
            hydrostatic=_rows(np.asarray(hydrostatic, float)),
            excitation=VectorTable(
                omega=omega, real=_rows(np.real(force)), imag=_rows(np.imag(force))
            ),
            attachment=attachment,
        )
    except ValidationError as error:
        first = error.errors()[0]
        field = ".".join(str(p) for p in first["loc"]) or "buoy"
        raise InputError(f"{source}: {field}: {first['msg']}") from None


def exciting_force(data: xr.Dataset, dofs, wave_direction: float) -> np.ndarray:
    """The exciting force per metre of wave amplitude on ``dofs``, ``(omega, dof)``:
    diffraction plus Froude-Krylov (those present) at the nearest wave heading, conjugated
    to ``exp(+i omega t)``."""
    force = np.zeros((data.sizes["omega"], len(dofs)), complex)
    for name in _FORCES:
        if name in data:
            part = data[name].sel(influenced_dof=list(dofs))
            if "wave_direction" in part.dims:
                part = part.sel(wave_direction=wave_direction, method="nearest")
            force = force + np.conj(part.transpose("omega", "influenced_dof").values)
    return force


def _open(dataset_or_path) -> tuple[xr.Dataset, str]:
    """The dataset in memory (a file is read and closed) and how to name it in errors."""
    import xarray as xr

    if isinstance(dataset_or_path, xr.Dataset):
        return dataset_or_path, "the capytaine dataset"
    if not isinstance(dataset_or_path, str | os.PathLike):
        raise InputError(
            "expected an xarray.Dataset or the path of a capytaine NetCDF file, got "
            f"{type(dataset_or_path).__name__}"
        )
    path = Path(dataset_or_path)
    if not path.is_file():
        raise InputError(f"{path}: no such file (expected a capytaine NetCDF file)")
    try:
        return xr.load_dataset(path), str(path)
    except OSError as error:
        reason = error.strerror or str(error)
        raise InputError(f"{path}: cannot read the file ({reason})") from None
    except (ValueError, TypeError) as error:
        # xarray finds no backend for the file, or the backend rejects it.
        reason = str(error).splitlines()[0] if str(error) else type(error).__name__
        raise InputError(
            f"{path}: not a NetCDF file xarray can read (expected a capytaine NetCDF "
            f"dataset; {reason})"
        ) from None


def _merge_complex(dataset: xr.Dataset) -> xr.Dataset:
    """Undo capytaine's ``separate_complex_values``: ``re + i im`` along ``complex``."""
    if "complex" not in dataset.dims:
        return dataset
    real, imag = dataset.sel(complex="re"), dataset.sel(complex="im")
    merged = real.copy()
    for name, variable in dataset.data_vars.items():
        if "complex" in variable.dims:
            merged[name] = real[name] + 1j * imag[name]
    return merged


def _check(dataset: xr.Dataset, source: str, dofs=DOFS) -> None:
    """An :class:`InputError` naming what the dataset lacks (of ``dofs``, by default the
    buoy's)."""
    for name in ("omega", "radiating_dof", "influenced_dof", *_MATRICES):
        if name not in dataset.variables:
            raise InputError(f"{source}: no variable {name!r} ({_EXPECTED})")
    if not any(name in dataset for name in _FORCES):
        raise InputError(
            f"{source}: no exciting force, neither {' nor '.join(map(repr, _FORCES))} ({_EXPECTED})"
        )
    for coordinate in ("radiating_dof", "influenced_dof"):
        present = [str(d) for d in np.atleast_1d(dataset[coordinate].values)]
        missing = [d for d in dofs if d not in present]
        if missing:
            raise InputError(
                f"{source}: no dof {', '.join(missing)} along "
                f"{coordinate} (expected {', '.join(dofs)}; found {', '.join(present)})"
            )


def _rows(values: np.ndarray) -> tuple:
    """A (nested) array as nested tuples of floats, as the pydantic models take them."""
    return tuple(map(tuple, np.asarray(values).tolist()))
