"""A moored body's 6-DOF response to waves with its mooring's impedance (issue 13 item 3:
``cablebody.system.body_response`` with a Capytaine-shaped dataset), against closed forms:
the rigid-body mass matrix by the parallel-axis rule, the restoring by the textbook
hydrostatics, and the heave of the symmetric OC3 spar, which decouples."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

import cablebody as cb
import cablebody.system as cs
from cablebody.errors import NotApplicableError
from cablebody.system.response import CAPYTAINE_DOFS

from conftest import EXAMPLES

OMEGA = np.linspace(0.05, 1.5, 12)
#: Invented, plausible hydrodynamics of the OC3 spar (diagonal: a symmetric body).
ADDED = np.diag([8.2e6, 8.2e6, 2.3e5, 4.9e9, 4.9e9, 1.0e3])
DAMPING = np.diag([1.0e5, 1.0e5, 1.3e4, 1.0e8, 1.0e8, 1.0])


def _capytaine(omega=OMEGA) -> xr.Dataset:
    """A dataset as ``capytaine.assemble_dataset`` lays it out (exp(-i omega t) forces)."""
    n = omega.size
    forces = np.zeros((n, 1, 6), complex)
    forces[:, 0, 0] = 2.0e6 * np.exp(-0.3j)  # surge, per metre of wave amplitude
    forces[:, 0, 2] = 3.0e5 * np.exp(0.1j)  # heave
    forces[:, 0, 4] = -8.0e7 * np.exp(-0.3j)  # pitch
    dofs = list(CAPYTAINE_DOFS)
    matrix = ("omega", "radiating_dof", "influenced_dof")
    return xr.Dataset(
        {
            "added_mass": (matrix, np.broadcast_to(ADDED, (n, 6, 6)).copy()),
            "radiation_damping": (matrix, np.broadcast_to(DAMPING, (n, 6, 6)).copy()),
            "diffraction_force": (("omega", "wave_direction", "influenced_dof"), forces),
        },
        coords={
            "omega": omega,
            "radiating_dof": dofs,
            "influenced_dof": dofs,
            "wave_direction": [0.0],
        },
    )


@pytest.fixture(scope="module")
def spar():
    system = cs.load_system(EXAMPLES / "system_oc3_hywind.toml")
    impedance = cb.frequency(system, omega=OMEGA, drag="jacobian")
    return system, impedance, cs.body_response(impedance, _capytaine())


def test_the_mass_matrix_is_the_parallel_axis_rule(spar):
    system, _, response = spar
    body = system.bodies[0]
    m, (ixx, iyy, izz), z_g = body.mass, body.inertia, body.center_of_gravity[2]
    assert response.mass[0, 0] == m and response.mass[2, 2] == m
    assert response.mass[0, 4] == pytest.approx(m * z_g) and response.mass[4, 0] == pytest.approx(
        m * z_g
    )
    assert response.mass[1, 3] == pytest.approx(-m * z_g)
    assert response.mass[3, 3] == pytest.approx(ixx + m * z_g**2)
    assert response.mass[4, 4] == pytest.approx(iyy + m * z_g**2)
    assert response.mass[5, 5] == pytest.approx(izz)
    np.testing.assert_allclose(response.mass, response.mass.T)


def test_the_restoring_is_the_textbook_hydrostatics(spar):
    """Heave rho g A_wp; roll and pitch rho g I + rho g V z_B - m g z_G (1e-9)."""
    system, _, response = spar
    body, fluid = system.bodies[0], system.fluid
    rho_g = fluid.density * fluid.gravity
    c = response.restoring
    assert c[2, 2] == pytest.approx(rho_g * body.waterplane_area, rel=1e-9)
    z_b, z_g = body.center_of_buoyancy[2], body.center_of_gravity[2]
    for k, moment in ((3, body.waterplane_moments[0]), (4, body.waterplane_moments[1])):
        expected = rho_g * moment + rho_g * body.volume * z_b - body.mass * fluid.gravity * z_g
        assert c[k, k] == pytest.approx(expected, rel=1e-6)


def test_the_spars_heave_decouples_and_is_the_one_degree_oscillator(spar):
    """For the symmetric spar heave is alone: ``F3 / (-w^2 (m + A33) + i w B33 + C33 +
    K33(w))`` (1e-8: the mooring's round-off couplings of heave with surge and pitch, 1e-10
    of its diagonal, remain), the exciting force conjugated from Capytaine's convention."""
    system, impedance, response = spar
    k = impedance.dynamic_stiffness["spar"][:, 2, 2]
    w = OMEGA
    m = system.bodies[0].mass
    expected = np.conj(3.0e5 * np.exp(0.1j)) / (
        -(w**2) * (m + ADDED[2, 2]) + 1j * w * DAMPING[2, 2] + response.restoring[2, 2] + k
    )
    np.testing.assert_allclose(response.rao[:, 2], expected, rtol=1e-8)
    assert np.max(np.abs(response.rao[:, [1, 3, 5]])) < 1e-9 * np.max(np.abs(response.rao))


def test_the_equations_hold_and_the_mooring_force_is_minus_k_x(spar):
    _, impedance, response = spar
    k = impedance.dynamic_stiffness["spar"]
    np.testing.assert_allclose(
        response.mooring_force, -np.einsum("nij,nj->ni", k, response.rao), rtol=1e-12
    )
    dataset = response.to_dataset()
    assert dataset["rao"].dims == ("omega", "dof")
    assert response.summary()["frequencies"][0]["rao"]["z"]["real"] == pytest.approx(
        response.rao[0, 2].real
    )


def test_a_dataset_that_does_not_cover_the_frequencies_is_refused(spar):
    _, impedance, _ = spar
    with pytest.raises(NotApplicableError, match="do not cover"):
        cs.body_response(impedance, _capytaine(np.linspace(0.2, 1.0, 5)))
    short = _capytaine().sel(radiating_dof=["Surge", "Heave", "Pitch"])
    with pytest.raises(cb.InputError, match="no dof Sway"):
        cs.body_response(impedance, short)
