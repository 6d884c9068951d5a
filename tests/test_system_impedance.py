"""The mooring's 6x6 impedance at a body (issue 13 item 3: ``cb.frequency(system, omega=)``,
cablebody.system.impedance) against the statics and against the one-line operators.

* omega -> 0: the dynamic stiffness tends to the statics' analytic 6x6 mooring stiffness
  (``SystemStaticsResult.stiffness``, itself checked against MoorPy and central differences
  in tests/test_system_*.py) with an error growing as omega^2 (the lines' and the free
  points' inertia): on the OC3 spar (grounded chains), the semi-submersible and the buoy on
  three legs (free floats between chain and rope: the two-ended line operator and the
  condensation of the floats);
* a line's two-ended dynamic stiffness at omega -> 0 is its analytic 6x6 end stiffness;
* a one-line system is the one-line case's force operators (``cb.frequency``), turned and
  carried to the body through the lever;
* the OC3 spar's three-fold symmetry makes its impedance isotropic in the horizontal;
* with a drag law the lines dissipate: the Hermitian part of ``Im K`` is positive
  semi-definite.
"""

from __future__ import annotations

import math
import tomllib

import numpy as np
import pytest

import cablebody as cb
import cablebody.system as cs
from cablebody.errors import InputError, NotApplicableError
from cablebody.io import read_netcdf, write_netcdf
from cablebody.statics.stiffness import line_stiffness
from cablebody.system.impedance import SystemImpedance, line_dynamic_stiffness
from cablebody.system.rotation import cross_matrix
from test_system_statics import ONE_LINE_CASE, one_line_system

from conftest import EXAMPLES

SYSTEMS = ["system_oc3_hywind", "system_oc4_semisubmersible", "system_buoy_three_legs"]
LOW = (1e-4, 1e-3)  # rad/s: the error of K(omega) - K(0) ~ omega^2 (100 times between)
EXACT = {"method": "magnus", "rtol": 1e-10, "segments": 64}


@pytest.fixture(scope="module", params=SYSTEMS)
def equilibrium(request):
    return cb.statics(cb.load_case(EXAMPLES / f"{request.param}.toml"))


def test_zero_frequency_is_the_static_stiffness(equilibrium):
    """At 1e-4 rad/s within 1e-7 of the largest entry (the inertia's share ~ (omega /
    omega_line)^2), and the error grows as omega^2 to 1e-3 rad/s (ratio 100 +- 1 %)."""
    impedance = cb.frequency(
        equilibrium.system, equilibrium=equilibrium, omega=LOW, drag="jacobian", rtol=1e-10
    )
    for body in impedance.bodies:
        static = impedance.static_stiffness[body]
        errors = [np.max(np.abs(k - static)) for k in impedance.dynamic_stiffness[body]]
        scale = np.max(np.abs(static))
        assert errors[0] < 1e-7 * scale
        assert errors[1] / errors[0] == pytest.approx(100.0, rel=0.01)


def test_a_lines_two_ended_operator_tends_to_its_end_stiffness():
    """The rope between a float and the buoy (both ends move): all four 3x3 blocks of
    ``-d(F_b, F_t)/d(r_b, r_t)`` at 1e-5 rad/s equal the analytic ``line_stiffness`` (1e-8
    of its largest entry: the soft rope's inertia share is 3e-9 there, 3e-7 at 1e-4)."""
    result = cb.statics(cb.load_case(EXAMPLES / "system_buoy_three_legs.toml"))
    statics = result.lines["rope1"]
    assert statics.length_on_seabed == 0.0
    ours = line_dynamic_stiffness(statics, [1e-5], "jacobian", 1.0, ("bottom", "top"), EXACT)[0]
    reference = line_stiffness(statics).matrix
    assert np.max(np.abs(ours - reference)) < 1e-8 * np.max(np.abs(reference))


def test_one_line_system_is_the_one_line_operators():
    """A body holding the line of mooring_two_point_seabed.toml at lever (0, 0, -2) m: at
    wave frequencies its translation block is minus the case's own force operators
    (``cb.frequency(case).cable``, x-z and lateral), its coupling block ``-K [r]_x`` and its
    rotation block ``-[r]_x K [r]_x - [F]_x [r]_x`` (system.md eq. 3.2), to 1e-9."""
    omega = [0.2, 0.6, 1.2]
    case = cb.load_case(ONE_LINE_CASE)
    cable = cb.frequency(case, omega=omega, method="magnus", rtol=1e-10, drag="jacobian").cable
    system = one_line_system(fairlead_on_body=True)
    impedance = cb.frequency(system, omega=omega, drag="jacobian", rtol=1e-10)
    k = impedance.dynamic_stiffness["vessel"]
    expected = np.zeros((len(omega), 3, 3), complex)
    expected[:, 0, 0], expected[:, 0, 2] = -cable.impedance[:, 0, 0], -cable.impedance[:, 0, 1]
    expected[:, 2, 0], expected[:, 2, 2] = -cable.impedance[:, 1, 0], -cable.impedance[:, 1, 1]
    expected[:, 1, 1] = -cable.lateral_impedance
    lever = cross_matrix([0.0, 0.0, -2.0])
    force = line_stiffness(cb.statics(case)).force_top
    scale = np.max(np.abs(expected))
    np.testing.assert_allclose(k[:, :3, :3], expected, rtol=0, atol=1e-9 * scale)
    np.testing.assert_allclose(k[:, :3, 3:], -expected @ lever, rtol=0, atol=1e-9 * scale)
    rotation = -lever @ expected @ lever - cross_matrix(force) @ lever
    np.testing.assert_allclose(k[:, 3:, 3:], rotation, rtol=0, atol=4e-9 * scale)


def _oc3_with_drag() -> cs.System:
    """OC3 Hywind with a chain drag law (C_D 2.4 normal, 0.4 tangential, on the nominal
    diameter): a drag law makes the lines dissipate."""
    data = tomllib.loads((EXAMPLES / "system_oc3_hywind.toml").read_text())
    for kind in data["line_types"]:
        kind["drag"] = {"law": "normal-tangential", "normal": 2.4, "tangential": 0.4}
    return cs.system_from_dict(data)


@pytest.fixture(scope="module")
def oc3_drag():
    system = _oc3_with_drag()
    return cb.frequency(system, omega=[0.05, 0.3, 0.8], amplitude=2.0)


def test_oc3_is_isotropic_in_the_horizontal(oc3_drag):
    """Three lines at 120 deg: surge = sway and roll = pitch to 1e-8 of the entry, at every
    frequency, damped or not."""
    k = oc3_drag.dynamic_stiffness["spar"]
    for a, b in ((0, 1), (3, 4)):
        assert np.max(np.abs(k[:, a, a] - k[:, b, b]) / np.abs(k[:, a, a])) < 1e-8


def test_lines_with_drag_dissipate(oc3_drag):
    """The default (``"auto"``) is the equivalent linearisation in still water: the lines
    damp every translation, and the Hermitian part of ``Im K`` (the power they absorb)
    is positive semi-definite."""
    assert oc3_drag.drag == "equivalent" and oc3_drag.amplitude == 2.0
    damping = oc3_drag.damping("spar")
    assert np.all(np.diagonal(damping, axis1=1, axis2=2)[:, :3] > 0)
    for matrix in oc3_drag.dynamic_stiffness["spar"].imag:
        hermitian = 0.5 * (matrix + matrix.T)
        eigenvalues = np.linalg.eigvalsh(hermitian)
        assert eigenvalues.min() > -1e-9 * np.abs(eigenvalues).max()


def test_added_mass_and_damping_rebuild_the_dynamic_stiffness(oc3_drag):
    k = oc3_drag.dynamic_stiffness["spar"]
    w = oc3_drag.omega[:, None, None]
    rebuilt = oc3_drag.static_stiffness["spar"] - w**2 * oc3_drag.added_mass("spar")
    rebuilt = rebuilt + 1j * w * oc3_drag.damping("spar")
    np.testing.assert_allclose(rebuilt, k, rtol=1e-12, atol=1e-9 * np.abs(k).max())


def test_the_dataset_has_capytaines_dimensions_and_survives_a_file(oc3_drag, tmp_path):
    dataset = oc3_drag.to_dataset()
    assert dataset["mooring_added_mass"].dims == (
        "body",
        "omega",
        "influenced_dof",
        "radiating_dof",
    )
    assert list(dataset["influenced_dof"].values) == [
        "Surge",
        "Sway",
        "Heave",
        "Roll",
        "Pitch",
        "Yaw",
    ]
    path = tmp_path / "mooring.nc"
    write_netcdf(dataset, path)
    back = read_netcdf(path)
    np.testing.assert_array_equal(
        back["mooring_dynamic_stiffness"].values, dataset["mooring_dynamic_stiffness"].values
    )
    assert back["mooring_damping"].attrs["long_name"].startswith("Im K")


def test_summary_and_plot(oc3_drag):
    summary = oc3_drag.summary()
    spar = summary["bodies"]["spar"]
    assert len(spar["frequencies"]) == 3
    assert spar["frequencies"][0]["diagonal"]["x"]["imag"] > 0
    ax = oc3_drag.plot()
    assert ax.get_xlabel() == "omega (rad/s)"


def test_a_system_needs_its_frequencies_and_known_settings():
    system = one_line_system(fairlead_on_body=True)
    with pytest.raises(cb.CaseError, match="omega="):
        cb.frequency(system)
    with pytest.raises(cb.CaseError, match="not a setting"):
        cb.frequency(system, omega=[0.5], points=3)
    with pytest.raises(InputError, match="positive"):
        cb.frequency(system, omega=[0.0, 0.5])
    with pytest.raises(InputError, match="drag"):
        cb.frequency(system, omega=[0.5], drag="linear")


def test_a_system_in_a_current_is_refused():
    """Still water only: the system's equilibrium in a current (here: the still-water one
    handed over with the system given a current) is refused in one line."""
    import dataclasses

    equilibrium = cb.statics(cb.load_case(EXAMPLES / "system_oc3_hywind.toml"))
    data = tomllib.loads((EXAMPLES / "system_oc3_hywind.toml").read_text())
    data.setdefault("fluid", {})["current"] = "0.5 m/s"
    for kind in data["line_types"]:
        kind["drag"] = {"law": "normal-tangential", "normal": 2.4, "tangential": 0.4}
    moved = dataclasses.replace(equilibrium, system=cs.system_from_dict(data))
    with pytest.raises(NotApplicableError, match="still water"):
        cs.mooring_impedance(moved, [0.5])


def test_the_result_type():
    impedance = cb.frequency(one_line_system(fairlead_on_body=True), omega=[0.5])
    assert isinstance(impedance, SystemImpedance)
    assert impedance.bodies == ("vessel",)
    assert math.isfinite(abs(impedance.dynamic_stiffness["vessel"][0, 0, 0]))


def test_the_command_line_reads_the_systems_frequency_section(tmp_path):
    """``cablebody frequency SYSTEM`` with a ``[frequency]`` section: the summary, the
    JSON (the same numbers as ``cb.frequency``), the NetCDF file and a figure per body;
    without the section: one line, exit 2."""
    import json

    from typer.testing import CliRunner

    from cablebody.cli import app
    from cablebody.io import read_netcdf

    text = (EXAMPLES / "system_oc3_hywind.toml").read_text()
    path = tmp_path / "oc3.toml"
    path.write_text(
        text + '\n[frequency]\nvalues = ["0.2 rad/s", "0.6 rad/s"]\ndrag = "jacobian"\n'
    )
    runner = CliRunner()
    shown = runner.invoke(
        app,
        [
            "frequency",
            str(path),
            "--out",
            str(tmp_path / "k.nc"),
            "--plot",
            str(tmp_path / "plots"),
        ],
    )
    assert shown.exit_code == 0, shown.output
    assert "mooring impedance at 1 body" in shown.output
    assert (tmp_path / "plots" / "oc3_impedance_spar.png").stat().st_size > 0
    stored = read_netcdf(tmp_path / "k.nc")
    expected = cb.frequency(cb.load_case(path))
    np.testing.assert_allclose(
        stored["mooring_dynamic_stiffness"].values[0],
        expected.dynamic_stiffness["spar"],
        rtol=1e-12,
    )
    printed = runner.invoke(app, ["frequency", str(path), "--json"])
    summary = json.loads(printed.stdout)
    first = summary["bodies"]["spar"]["frequencies"][0]
    assert first["omega"] == pytest.approx(0.2)
    assert first["diagonal"]["z"]["real"] == pytest.approx(
        expected.dynamic_stiffness["spar"][0, 2, 2].real, rel=1e-12
    )
    missing = runner.invoke(app, ["frequency", str(EXAMPLES / "system_oc3_hywind.toml")])
    assert missing.exit_code == 2
    assert "no [frequency] section" in missing.stderr and len(missing.stderr.splitlines()) == 1
