"""Frequency response (Breslin 1974): force operators, closed forms, buoy coupling, peers.

Each expected value comes from somewhere else: finite differences of the statics, the
closed-form taut cable, Breslin's published numbers (shared/reference/breslin_1974.toml),
MoorPy run here, or an energy balance computed from the drag law along the cable.
"""

from __future__ import annotations

import math
import os

import numpy as np
import pytest
from scipy.integrate import simpson
from scipy.optimize import brentq

import cablebody as cb
from cablebody.bodies.buoy import Buoy
from cablebody.frequency import TautVerticalCable, frequency
from cablebody.frequency.coupling import natural_frequencies
from cablebody.linear import LinearCable
from cablebody.settings.frequency import FrequencySettings, angular_frequency

from conftest import DATA, EXAMPLES

os.environ.setdefault("PYTHONBREAKPOINT", "0")  # MoorPy (PEERS.md)
FT, LBF, SLUG = 0.3048, 4.4482216152605, 14.59390293720636


def _relative(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / np.max(np.abs(b)))


@pytest.fixture(scope="module")
def breslin():
    import tomllib

    return tomllib.loads((DATA / "breslin_1974.toml").read_text())["nylon_vertical_line"]


@pytest.fixture(scope="module")
def nylon():
    return cb.load_case(EXAMPLES / "breslin_nylon_vertical.toml")


@pytest.fixture(scope="module")
def nylon_closed_form(nylon):
    return TautVerticalCable.from_case(nylon)


# --------------------------------------------------------------------------- omega -> 0
def _statics_stiffness(case, step):
    """-d(top force)/d(fairlead) by central differences of the statics, N/m."""
    fairlead = np.asarray(case.ends.fairlead, float)
    columns = []
    for axis in range(2):
        forces = []
        for sign in (1, -1):
            moved = fairlead.copy()
            moved[axis] += sign * step
            forces.append(cb.statics(case.replace({"ends.fairlead": moved.tolist()})).top_force)
        columns.append((forces[0] - forces[1]) / (2 * step))
    return -np.array(columns).T


@pytest.mark.parametrize(
    "name", ["chain_mooring_current", "mooring_depth_current", "buoy_catenary_mooring"]
)
def test_low_frequency_limit_is_the_statics_stiffness(name):
    """omega -> 0: i omega (force-velocity operators) tends to the quasi-static stiffness
    from finite differences of the statics with the top end moved (issue 5), to 1e-4
    relative (central differences of 1 cm on lines of 330-560 m: error ~1e-9; the
    operators at omega = 1e-5 rad/s differ from their limit by ~1e-9)."""
    case = cb.load_case(EXAMPLES / f"{name}.toml")
    expected = _statics_stiffness(case, 1e-2)
    result = frequency(case, omega=[1e-5], rtol=1e-10)
    operators_times_i_omega = result.velocity_operators[0] * 1j * result.omega[0]
    assert _relative(-operators_times_i_omega.real, expected) < 1e-4
    assert _relative(-result.cable.static_impedance, expected) < 1e-4


def test_quasi_static_stiffness_agrees_with_moorpy():
    """A suspended line without current: the linear cable's static stiffness (in-plane 2 x 2
    and the lateral y-y term) equals MoorPy's ``Line.KB`` for the same line, computed
    here (MoorPy's catenary is converged to ~1e-9; tolerance 1e-6 of the norm)."""
    mp = pytest.importorskip("moorpy")
    length, diameter, mass, axial = 250.0, 0.1, 30.0, 1e9
    anchor, fairlead = (-200.0, -80.0), (0.0, -2.0)
    system = mp.System(depth=300, rho=1025, g=9.81)
    line_type = {"m": mass, "d_vol": diameter, "EA": axial, "w": 0.0, "name": "lt"}
    system.setLineType(name="lt", lineType={**line_type, "material": "x", "input_d": diameter})
    system.addPoint(1, [anchor[0], 0.0, anchor[1]])
    system.addPoint(-1, [fairlead[0], 0.0, fairlead[1]])
    system.addLine(length, "lt", pointA=1, pointB=2)
    system.initialize()
    system.solveEquilibrium()
    moorpy_stiffness = np.asarray(system.lineList[0].KB)
    case = cb.Case(
        fluid={"density": 1025.0},
        cable={
            "length": length,
            "diameter": diameter,
            "mass_per_length": mass,
            "axial_stiffness": axial,
        },
        ends={"anchor": anchor, "fairlead": fairlead},
    )
    cable = LinearCable.from_statics(cb.statics(case))
    in_plane = cable.quasi_static_stiffness(method="magnus", rtol=1e-11)
    lateral = -cable.end_impedance(0.0, plane="lateral", method="magnus", rtol=1e-11)[0, 0, 0]
    scale = np.abs(moorpy_stiffness).max()
    assert np.max(np.abs(in_plane - moorpy_stiffness[np.ix_([0, 2], [0, 2])])) < 1e-6 * scale
    assert abs(lateral - moorpy_stiffness[1, 1]) < 1e-6 * scale


# --------------------------------------------------------------------------- taut cable
def test_taut_vertical_numerical_equals_closed_form(nylon, nylon_closed_form):
    """Breslin's nylon line (weightless, still water): the general linearised cable equals
    the closed form (eqs 18-37, 61-66) to 1e-6 over 0 < w l / c < 3 pi, away from the
    singular frequencies (|sin(w l / c)|, |sin(w l / kappa)| > 0.05)."""
    taut = nylon_closed_form
    length = nylon.cable.length
    omega = np.linspace(1e-3, 3 * math.pi * taut.transverse_speed / length, 400)[1:-1]
    regular = (np.abs(np.sin(omega * length / taut.transverse_speed)) > 0.05) & (
        np.abs(np.sin(omega * length / taut.longitudinal_speed)) > 0.05
    )
    omega = omega[regular]
    result = frequency(nylon, omega=omega, rtol=1e-10)
    expected = taut.impedance(omega)
    for row, column in ((0, 0), (1, 1)):
        assert (
            np.max(np.abs(result.impedance[:, row, column] / expected[:, row, column] - 1)) < 1e-6
        )
    assert np.max(np.abs(result.impedance[:, 0, 1])) < 1e-9 * np.max(np.abs(expected))


def test_taut_vertical_states_along_the_cable(nylon, nylon_closed_form):
    """Tension and angle along the cable for a unit top motion: eqs 30-31, to 1e-6."""
    omega = 0.37
    result = frequency(nylon, omega=[omega], rtol=1e-11)
    s = result.cable.arc_length
    horizontal = nylon_closed_form.states(omega, s, (1.0, 0.0))
    vertical = nylon_closed_form.states(omega, s, (0.0, 1.0))
    assert _relative(result.cable.angle[0, 0], horizontal["angle"]) < 1e-6
    assert _relative(result.cable.tension[0, 1], vertical["tension"]) < 1e-6


def test_breslin_nylon_sign_changes(nylon, breslin, nylon_closed_form):
    """Breslin's nylon line: the heave spring rate of the full model changes sign at
    0.84 rad/s (2 digits, as published; the wave there is 287 ft by his eq. 69), and the
    surge rate at the closed form's w l / c = pi/2 (1e-6): 0.155 rad/s with the strain
    in c, 0.161 without it (Breslin drops it: his 0.16). The upper end of his negative
    surge band, w l / c = 3 pi / 2, is 0.46 rad/s (0.48 without strain), not his 0.96,
    which is w l / c = 3 pi (to 1 %)."""
    case = nylon
    cable = LinearCable.from_statics(cb.statics(case))

    def rate(omega, row):
        k = cable.end_impedance(np.array([1j * omega]), method="magnus", rtol=1e-10)
        return -k[0, row, row].real

    heave = brentq(rate, 0.7, 1.0, args=(1,), xtol=1e-8)
    surge = brentq(rate, 0.12, 0.2, args=(0,), xtol=1e-9)
    assert round(heave, 2) == breslin["heave_stiffness_sign_change_rad_s"]
    assert round(202.2 / round(heave, 2) ** 2) == breslin["wave_length_at_that_frequency_ft"]
    assert abs(surge / nylon_closed_form.sign_changes("surge")[0] - 1) < 1e-6
    no_strain = TautVerticalCable.from_case(case, strain=False)
    low, high = breslin["surge_negative_band_rad_s"]
    assert round(no_strain.sign_changes("surge")[0], 2) == low
    upper_with_strain = nylon_closed_form.sign_changes("surge")[1]
    assert 0.45 < upper_with_strain < 0.47
    assert abs(high / (3 * math.pi * no_strain.transverse_speed / case.cable.length) - 1) < 0.01


def test_breslin_static_rates(nylon_closed_form):
    """Eqs 65, 72-73: the zero-frequency rates are T0/l (0.40 lb/ft, his eq. 73) and
    EA/l = 80000 x 0.306 / 5000 = 4.90 lb/ft (his eq. 72 prints 0.58: a misprint of his
    own numbers). Without strain in c, T0/l (1e-6: the example's fairlead height is
    given to 0.1 mm, which sets T0 to 1e-7)."""
    no_strain = TautVerticalCable(**{**nylon_closed_form.__dict__, "strain": False})
    surge = no_strain.surge_rate(1e-7) * FT / LBF
    heave = no_strain.heave_rate(1e-7) * FT / LBF
    assert abs(surge - 0.40) < 1e-6
    assert abs(heave - 80000 * 0.306 / 5000) < 1e-6


@pytest.mark.parametrize("damping", [0.0, 3000.0])
def test_pure_heave_magnification(nylon, nylon_closed_form, damping):
    """Breslin eq. 73a-c: a buoy heaving alone on the taut cable; with the wave force taken
    as the buoyancy force (Nath) the heave RAO is the magnification factor (1e-6), which
    tends to 1 / (1 + (EA/l) / C) as omega -> 0 (73c)."""
    heave_stiffness, inertia = 2000.0, 800.0
    buoy = Buoy(
        mass=600.0,
        pitch_inertia=1e3,
        added_mass=((0, 0, 0), (0, 200.0, 0), (0, 0, 0)),
        damping=((0, 0, 0), (0, damping, 0), (0, 0, 0)),
        hydrostatic=((0, 0, 0), (0, heave_stiffness, 0), (0, 0, 5e3)),
        excitation={"real": (0.0, heave_stiffness, 0.0)},
    )
    case = nylon.replace({"buoy": buoy.model_dump()})
    omega = np.array([1e-4, 0.3, 0.6, 1.2, 2.0])
    result = frequency(case, omega=omega, rtol=1e-11)
    expected = nylon_closed_form.heave_magnification(omega, inertia, heave_stiffness, damping)
    assert np.max(np.abs(result.buoy.rao[:, 1] / expected - 1)) < 1e-6
    limit = 1 / (1 + (nylon_closed_form.axial_stiffness / nylon.cable.length) / heave_stiffness)
    if damping == 0:  # 73c is the undamped limit (the damping shifts it by ~i w b / C)
        assert abs(result.buoy.rao[0, 1] / limit - 1) < 1e-6


def test_heave_natural_frequency_iterates_the_cable_stiffness(nylon, nylon_closed_form):
    """Eq. 90 solved by iteration on the frequency-dependent stiffness: for the taut cable
    the heave root solves C + mu w kappa cot(w l / kappa) = w^2 (m + a) (brentq here), 1e-8."""
    buoy = Buoy(
        mass=3800.0,
        added_mass=((0, 0, 0), (0, 200.0, 0), (0, 0, 0)),
        hydrostatic=((0, 0, 0), (0, 2000.0, 0), (0, 0, 0)),
    )
    cable = LinearCable.from_statics(cb.statics(nylon))

    def impedance_at(w):
        return cable.end_impedance(np.array([1j * w]), method="magnus", rtol=1e-11)[0]

    found = natural_frequencies(buoy, impedance_at, (0.0, -nylon_closed_form.tension), dofs=(1,))
    expected = brentq(
        lambda w: 2000.0 + nylon_closed_form.heave_rate(w) - 4000.0 * w**2, 1e-3, 0.84
    )
    assert abs(found[0] / expected - 1) < 1e-8


# --------------------------------------------------------------------------- energy
def _dissipation(cable: LinearCable, omega: float, response, d):
    """-1/2 Re int dF_fluid . conj(V) ds from the state and the drag law (not the code's
    coefficient matrices): the perturbed fluid load per unit length, global."""
    e = cable.equilibrium
    c = e.constants
    law = e.result.case.cable.drag
    s = response.arc_length
    state = response.states(d)[0]
    xi, eta, tau, theta = state.T
    _, z, tension, phi = e.result.at(s)
    w, _ = e.stream(z)
    v_t, v_n = w * np.cos(phi), -w * np.sin(phi)
    f_t, f_n = law.loads(c.density, c.diameter, v_t, v_n)
    jac = law.jacobian(c.density, c.diameter, v_t, v_n)
    lam = 1j * omega
    dv_t = -lam * xi - w * np.sin(phi) * theta
    dv_n = -lam * eta - w * np.cos(phi) * theta
    df_t = jac.dft_dvt * dv_t + jac.dft_dvn * dv_n
    df_n = jac.dfn_dvt * dv_t + jac.dfn_dvn * dv_n
    stretch = 1 + tension * c.compliance
    load_t = stretch * (df_t - f_n * theta) + c.compliance * tau * f_t
    load_n = stretch * (df_n + f_t * theta) + c.compliance * tau * f_n
    integrand = -0.5 * np.real(load_t * np.conj(lam * xi) + load_n * np.conj(lam * eta))
    return simpson(integrand, x=s)


@pytest.mark.parametrize("omega", [0.2, 0.7, 1.5])
@pytest.mark.parametrize("direction", [(1.0, 0.0), (0.3, 1.0j)], ids=["surge", "elliptic"])
def test_power_in_equals_damping_work(omega, direction):
    """Time-averaged power put in at the top, 1/2 Re(F_on_cable . conj(v_top)), equals the
    work done against the perturbed fluid loads along the cable (tension, weight and
    inertia do no net work over a cycle). Simpson on 801 stations: 1e-5."""
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    cable = LinearCable.from_statics(cb.statics(case))
    response = cable.end_response(1j * omega, method="magnus", rtol=1e-11, points=800)
    d = np.asarray(direction, complex)
    force_on_cable = -response.impedance[0] @ d
    power_in = 0.5 * np.real(force_on_cable @ np.conj(1j * omega * d))
    assert power_in > 0
    assert abs(_dissipation(cable, omega, response, d) / power_in - 1) < 1e-5


# --------------------------------------------------------------------------- drag
def test_equivalent_linearisation_small_amplitude_is_the_jacobian():
    """drag = "equivalent" at a 1e-6 m top motion gives the Jacobian operators (same
    segments) to 1e-6; at 5 m the cable damping (Im of the operators) is larger."""
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    omega = (0.3, 0.9)
    base = dict(omega=omega, method="segments", segments=32)
    jacobian = frequency(case, **base)
    small = frequency(case, **base, drag="equivalent", amplitude=1e-6)
    large = frequency(case, **base, drag="equivalent", amplitude=5.0)
    assert _relative(small.impedance, jacobian.impedance) < 1e-6
    assert np.all(np.abs(large.impedance[:, 0, 0].imag) > np.abs(jacobian.impedance[:, 0, 0].imag))
    assert np.all(large.cable.iterations > 2)


def test_breslin_drag_differs_only_by_the_tangential_velocity_term():
    """drag = "breslin" (F_u = 0) against the Jacobian for Breslin's own law: different
    (the tangential-velocity derivative is not zero at these angles) but close (< 5 %)."""
    case = cb.load_case(EXAMPLES / "mooring_depth_current.toml")
    exact = frequency(case, omega=(0.2, 0.8), rtol=1e-9)
    breslin = frequency(case, omega=(0.2, 0.8), rtol=1e-9, drag="breslin")
    difference = _relative(breslin.impedance, exact.impedance)
    assert 1e-8 < difference < 5e-2


# --------------------------------------------------------------------------- inputs
@pytest.mark.parametrize(
    ("text", "omega"),
    [
        ("0.5 rad/s", 0.5),
        ("0.1 Hz", 0.2 * math.pi),
        ("10 s", 0.2 * math.pi),
        (2.0, 2.0),
        ("60 rpm", 2 * math.pi),
    ],
)
def test_frequency_units(text, omega):
    assert angular_frequency(text) == pytest.approx(omega, rel=1e-12)


@pytest.mark.parametrize("bad", ["3 m", "-1 rad/s", "0 s", "nan rad/s"])
def test_bad_frequencies_are_refused(bad):
    with pytest.raises(ValueError):
        FrequencySettings(values=(bad,))


def test_settings_need_range_or_values():
    with pytest.raises(ValueError, match="range"):
        FrequencySettings()
    assert np.allclose(
        FrequencySettings(range=("25 s", "5 s"), count=3).angular_frequencies(),
        np.linspace(2 * math.pi / 25, 2 * math.pi / 5, 3),
    )


def test_buoy_needs_a_moored_line():
    case = cb.load_case(EXAMPLES / "kite_tethered.toml").replace(
        {"buoy": {"mass": 100.0}, "frequency": {"values": [0.5]}}
    )
    with pytest.raises(cb.NotApplicableError, match="buoy"):
        frequency(case)


def test_capytaine_dataset_is_read_and_conjugated():
    """A dataset laid out as capytaine's (dofs Surge, Heave, Pitch; exp(-i w t)) gives the
    same matrices and the conjugate exciting force."""
    import xarray as xr

    dofs = ["Surge", "Heave", "Pitch"]
    omega = np.array([0.5, 1.0])
    added = np.arange(18.0).reshape(2, 3, 3) + 1
    damping = 0.5 * added
    force = np.array([[1 + 2j, 3 - 1j, 0.5j], [2 + 1j, 1 - 2j, 0.1]])[:, None, :]
    dims = ("omega", "radiating_dof", "influenced_dof")
    dataset = xr.Dataset(
        {
            "added_mass": (dims, np.swapaxes(added, 1, 2)),
            "radiation_damping": (dims, np.swapaxes(damping, 1, 2)),
            "diffraction_force": (("omega", "wave_direction", "influenced_dof"), force),
        },
        coords={
            "omega": omega,
            "radiating_dof": dofs,
            "influenced_dof": dofs,
            "wave_direction": [0.0],
        },
    )
    buoy = Buoy.from_capytaine(dataset, mass=10.0, pitch_inertia=5.0, hydrostatic=np.eye(3))
    inertia, b, _, f = buoy.matrices(omega)
    assert np.allclose(inertia - np.diag([10.0, 10.0, 5.0]), added)
    assert np.allclose(b, damping)
    assert np.allclose(f, np.conj(force[:, 0, :]))


# --------------------------------------------------------------------------- interface
def test_python_interface_and_dataset(tmp_path):
    case = cb.load_case(EXAMPLES / "buoy_catenary_mooring.toml")
    result = cb.frequency(case, omega=[0.3, 0.8])
    dataset = result.to_dataset()
    assert dataset["force_velocity"].shape == (2, 2, 2)
    assert dataset["rao"].attrs["units"].startswith("m/m")
    np.testing.assert_allclose(
        dataset["force_velocity"].sel(force="X", motion="z").values.imag,
        result.velocity_operators[:, 0, 1].imag,
    )
    from cablebody.io.datasets import write_netcdf

    write_netcdf(dataset, tmp_path / "fr.nc")
    from matplotlib.figure import Figure

    from cablebody.plotting.frequency import frequency_plot_kinds

    assert frequency_plot_kinds(result) == ("force_operators", "spring_rates", "raos")
    amplitude, _ = result.plot(ax=Figure(), kind="raos")  # draws, writes nothing
    surge = amplitude.get_lines()[0].get_ydata()
    np.testing.assert_array_equal(surge, np.abs(result.buoy.rao[:, 0]))


# ----------------------------------------------------------------- quasi-static band
@pytest.mark.parametrize("tolerance", [0.05, 0.01])
def test_quasi_static_band_of_the_taut_line_is_the_closed_form(nylon, nylon_closed_form, tolerance):
    """Breslin's question for his nylon line: the static stiffness is within 5 % (1 %) of
    the dynamic operator up to the first omega where ``|x cot x - 1|`` (surge, eq. 66, the
    heave wave being much faster) reaches it, ``x = omega l / c``. The closed-form crossing
    by brentq; the computed band from 200 frequencies around it (linear between them:
    error below 1e-4 of it) and the operators (1e-6 of the closed form): to 1e-3."""
    from scipy.optimize import brentq

    surge = lambda w: abs(nylon_closed_form.normalised_rates(w)[0] - 1.0) - tolerance  # noqa: E731
    exact = brentq(surge, 1e-4, 0.2)
    result = frequency(nylon, omega=np.linspace(0.5 * exact, 1.5 * exact, 200), rtol=1e-10)
    band = result.quasi_static_band(tolerance)
    assert not band.below_range and not band.beyond_range
    assert band.omega == pytest.approx(exact, rel=1e-3)
    assert result.summary()["quasi_static_band"][f"{100 * tolerance:g}%"] == band.omega


def test_quasi_static_band_outside_the_computed_frequencies_is_said(nylon):
    """All frequencies within 5 %: the band reaches beyond the highest one computed (said
    as such); all outside 1 %: it lies below the lowest one (None in the summary)."""
    low = frequency(nylon, omega=[1e-4, 2e-4])
    assert low.quasi_static_band(0.05).beyond_range
    high = frequency(nylon, omega=[0.5, 0.6])
    band = high.quasi_static_band(0.01)
    assert band.below_range and band.omega is None
    assert high.summary()["quasi_static_band"]["1%"] is None
    with pytest.raises(cb.InputError, match="tolerance"):
        high.quasi_static_band(1.5)
