"""Reading a capytaine hydrodynamic dataset into a Buoy (``cablebody.io.capytaine``)."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

import cablebody as cb
import cablebody.io
from cablebody.bodies.buoy import Buoy
from cablebody.io.capytaine import buoy_from_capytaine

xr = pytest.importorskip("xarray")

DOFS = ["Surge", "Heave", "Pitch"]
OMEGA = np.array([1.0, 0.5, 1.5])  # not sorted: the tables must come out ascending
ADDED = np.arange(27.0).reshape(3, 3, 3) + 1  # [omega, influenced, radiating]
DAMPING = 0.5 * ADDED
STIFFNESS = np.array([[0.0, 0.0, 0.0], [0.0, 2.0e4, 10.0], [0.0, 10.0, 3.0e3]])
DIFFRACTION = np.array([[1 + 2j, 3 - 1j, 0.5j], [2 + 1j, 1 - 2j, 0.1], [4 - 1j, 2j, 1.0]])
FROUDE_KRYLOV = np.array([[0.5j, 1.0, 2 - 1j], [1j, 2.0, 0.3], [1 + 1j, 3.0, -1j]])
HEADINGS = [0.0, np.pi / 2]


def capytaine_like() -> xr.Dataset:
    """A dataset laid out as ``capytaine.assemble_dataset`` lays it out (exp(-i w t)),
    with two wave headings; the second carries other forces, to be ignored."""
    matrix = ("omega", "radiating_dof", "influenced_dof")
    force = ("omega", "wave_direction", "influenced_dof")
    return xr.Dataset(
        {
            "added_mass": (matrix, np.swapaxes(ADDED, 1, 2)),
            "radiation_damping": (matrix, np.swapaxes(DAMPING, 1, 2)),
            "diffraction_force": (force, np.stack([DIFFRACTION, 7 * DIFFRACTION], axis=1)),
            "Froude_Krylov_force": (force, np.stack([FROUDE_KRYLOV, -FROUDE_KRYLOV], axis=1)),
            "hydrostatic_stiffness": (("influenced_dof", "radiating_dof"), STIFFNESS),
        },
        coords={
            "omega": OMEGA,
            "radiating_dof": DOFS,
            "influenced_dof": DOFS,
            "wave_direction": HEADINGS,
        },
    )


def as_capytaine_file(dataset: xr.Dataset, path) -> None:
    """Write as capytaine does: complex variables split along ``complex`` (re, im)."""
    split = dataset.copy()
    for name, variable in dataset.data_vars.items():
        if np.iscomplexobj(variable.values):
            split[name] = xr.concat([variable.real, variable.imag], dim="complex")
    split = split.assign_coords(complex=["re", "im"])
    split.to_netcdf(path, engine="scipy")


def expected_tables():
    order = np.argsort(OMEGA)
    force = np.conj(DIFFRACTION + FROUDE_KRYLOV)[order]
    return OMEGA[order], ADDED[order], DAMPING[order], force


def test_an_in_memory_dataset_gives_sorted_tables_and_conjugate_forces():
    buoy = buoy_from_capytaine(capytaine_like(), mass=10.0, pitch_inertia=5.0)
    omega, added, damping, force = expected_tables()
    inertia, b, c, f = buoy.matrices(omega)
    assert buoy.added_mass.omega == tuple(omega)
    assert np.allclose(inertia - np.diag([10.0, 10.0, 5.0]), added)
    assert np.allclose(b, damping)
    assert np.allclose(c, STIFFNESS)  # the dataset's, as none is given
    assert np.allclose(f, force)  # heading 0 only, diffraction + Froude-Krylov


def test_a_capytaine_netcdf_file_reads_as_the_dataset(tmp_path):
    path = tmp_path / "hydrodynamics.nc"
    as_capytaine_file(capytaine_like(), path)
    from_file = buoy_from_capytaine(path, mass=10.0, pitch_inertia=5.0, attachment=(0.0, -1.0))
    from_string = buoy_from_capytaine(
        str(path), mass=10.0, pitch_inertia=5.0, attachment=(0.0, -1.0)
    )
    in_memory = buoy_from_capytaine(
        capytaine_like(), mass=10.0, pitch_inertia=5.0, attachment=(0.0, -1.0)
    )
    assert from_file == in_memory == from_string


def test_the_wave_heading_and_a_given_stiffness_are_used():
    buoy = buoy_from_capytaine(
        capytaine_like(),
        mass=1.0,
        pitch_inertia=1.0,
        hydrostatic=np.eye(3),
        wave_direction=np.pi / 2,
    )
    omega, *_ = expected_tables()
    _, _, c, f = buoy.matrices(omega)
    order = np.argsort(OMEGA)
    assert np.allclose(f, np.conj(7 * DIFFRACTION - FROUDE_KRYLOV)[order])
    assert np.allclose(c, np.eye(3))


def test_the_classmethod_calls_the_io_function():
    dataset = capytaine_like()
    kwargs = dict(mass=10.0, pitch_inertia=5.0, attachment=(0.5, -1.0), wave_direction=0.0)
    assert Buoy.from_capytaine(dataset, **kwargs) == buoy_from_capytaine(dataset, **kwargs)


def test_the_io_package_exposes_the_name_lazily():
    assert cablebody.io.buoy_from_capytaine is buoy_from_capytaine
    assert "buoy_from_capytaine" in cablebody.io.__all__
    assert "buoy_from_capytaine" in dir(cablebody.io)


def test_the_bodies_import_no_xarray():
    """The models layer reads no files: importing the buoy (and the reader's module) loads
    no xarray; only reading a dataset does."""
    code = (
        "import sys\n"
        "import cablebody.bodies, cablebody.bodies.buoy\n"
        "assert 'xarray' not in sys.modules, 'cablebody.bodies imported xarray'\n"
        "import cablebody.io.capytaine\n"
        "assert 'xarray' not in sys.modules, 'cablebody.io.capytaine imported xarray'\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


# ------------------------------------------------------------------------------- errors
def test_a_missing_file_is_an_input_error_naming_it(tmp_path):
    path = tmp_path / "nowhere.nc"
    with pytest.raises(cb.InputError, match=r"nowhere\.nc: no such file.*capytaine NetCDF"):
        buoy_from_capytaine(path, mass=1.0, pitch_inertia=1.0)


def test_a_file_that_is_not_netcdf_is_an_input_error_naming_it(tmp_path):
    path = tmp_path / "notes.nc"
    path.write_text("not a NetCDF file\n")
    with pytest.raises(cb.InputError, match=r"notes\.nc: not a NetCDF file"):
        Buoy.from_capytaine(path, mass=1.0, pitch_inertia=1.0)


def test_something_that_is_neither_a_dataset_nor_a_path_is_an_input_error():
    with pytest.raises(cb.InputError, match=r"xarray\.Dataset or the path"):
        buoy_from_capytaine(42, mass=1.0, pitch_inertia=1.0)


@pytest.mark.parametrize("name", ["added_mass", "radiation_damping", "influenced_dof"])
def test_a_missing_variable_is_named(name, tmp_path):
    path = tmp_path / "partial.nc"
    as_capytaine_file(capytaine_like().drop_vars(name), path)
    with pytest.raises(cb.InputError, match=rf"partial\.nc: no variable '{name}'"):
        buoy_from_capytaine(path, mass=1.0, pitch_inertia=1.0)


def test_no_exciting_force_is_named():
    dataset = capytaine_like().drop_vars(["diffraction_force", "Froude_Krylov_force"])
    with pytest.raises(cb.InputError, match="the capytaine dataset: no exciting force"):
        buoy_from_capytaine(dataset, mass=1.0, pitch_inertia=1.0)


def test_a_missing_dof_is_named():
    dataset = capytaine_like().sel(influenced_dof=["Surge", "Heave"])
    with pytest.raises(cb.InputError, match="no dof Pitch along influenced_dof"):
        buoy_from_capytaine(dataset, mass=1.0, pitch_inertia=1.0)


def test_an_invalid_buoy_is_an_input_error():
    with pytest.raises(cb.InputError, match="mass"):
        buoy_from_capytaine(capytaine_like(), mass=-1.0, pitch_inertia=1.0)
