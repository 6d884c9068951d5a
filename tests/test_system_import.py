"""The input files users already have (issue 13, item 5): ``cablebody import`` writes a
MoorDyn or MoorPy file as a TOML system file that is the same system, and MoorPy YAML files
read as MoorPy reads them (checked against MoorPy loading the same file)."""

from __future__ import annotations

import contextlib
import io
import os
import tomllib
import warnings

import numpy as np
import pytest
from typer.testing import CliRunner

import cablebody as cb
import cablebody.system as cs
from cablebody.cli import app
from cablebody.system.toml_writer import to_toml
from test_system_input import assert_one_line_error

from conftest import EXAMPLES

runner = CliRunner()
OC3_DAT = EXAMPLES / "system_oc3_hywind.dat"
OC3_YAML = EXAMPLES / "system_oc3_hywind.yaml"
BUOY_YAML = EXAMPLES / "system_buoy_three_legs.yaml"
#: Files to import: MoorDyn, MoorPy YAML, and TOML systems with bodies, free points and
#: waterplanes (every kind of entry the writer meets).
SOURCES = [
    OC3_DAT,
    OC3_YAML,
    BUOY_YAML,
    EXAMPLES / "system_buoy_three_legs.toml",
    EXAMPLES / "system_oc4_semisubmersible.toml",
]


def run(*args):
    return runner.invoke(app, [str(arg) for arg in args])


@pytest.fixture(scope="module", params=SOURCES, ids=lambda path: path.name)
def imported(request, tmp_path_factory):
    """A source file, the TOML that ``cablebody import`` wrote for it, and both solved."""
    source = request.param
    out = tmp_path_factory.mktemp("import") / "system.toml"
    done = run("import", source, "--out", out)
    assert done.exit_code == 0, done.output
    assert f"written to {out}" in done.stdout
    original, again = cb.load_case(source), cb.load_case(out)
    return original, again, cs.statics(original), cs.statics(again)


def test_the_toml_is_the_same_system(imported):
    """Field for field (SI numbers written with repr read back to the same floats)."""
    original, again, _, _ = imported
    assert again == original


def test_the_toml_has_the_same_equilibrium(imported):
    """Tensions and positions of bodies and points equal to 1e-12 relative (the issue's
    check: the same system, so only round-off could differ, and none does)."""
    _, _, expected, result = imported
    for name in expected.lines:
        assert result.top_tension(name) == pytest.approx(expected.top_tension(name), rel=1e-12)
        assert result.bottom_tension(name) == pytest.approx(
            expected.bottom_tension(name), rel=1e-12
        )
    for name, position in expected.body_positions.items():
        np.testing.assert_allclose(result.body_positions[name], position, rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(result.stiffness[name], expected.stiffness[name], rtol=1e-12)
    for name, position in expected.point_positions.items():
        np.testing.assert_allclose(result.point_positions[name], position, rtol=1e-12)


def test_a_moordyn_file_imported_writes_back_as_the_same_moordyn_file(tmp_path):
    """The [moordyn] section carries what only a time-domain run uses: MoorDyn file ->
    TOML -> MoorDyn file is the file that MoorDyn file -> MoorDyn file gives."""
    out = tmp_path / "oc3.toml"
    assert run("import", OC3_DAT, "--out", out).exit_code == 0
    assert "[moordyn]" in out.read_text()
    assert cs.to_moordyn(cb.load_case(out)) == cs.to_moordyn(cb.load_case(OC3_DAT))


def test_without_out_the_toml_is_printed():
    done = run("import", BUOY_YAML)
    assert done.exit_code == 0, done.output
    assert cs.system_from_dict(tomllib.loads(done.stdout)) == cb.load_case(BUOY_YAML)


def test_to_toml_keeps_a_system_changed_in_python():
    """A system made by a change (the damaged OC3, a body held) is written as it is."""
    system = cs.load_system(EXAMPLES / "system_oc3_hywind.toml").without_line("line2")
    system = system.with_body_held("spar", [3.0, 0, 0, 0, 0, 0.01])
    assert cs.system_from_dict(tomllib.loads(to_toml(system))) == system


# --------------------------------------------------------------------------- the command
def test_out_is_not_overwritten_without_force(tmp_path):
    out = tmp_path / "oc3.toml"
    out.write_text("# mine\n")
    done = run("import", OC3_DAT, "--out", out)
    assert done.exit_code == 2
    assert (
        done.stderr.strip() == f"error: --out {out}: the file exists; pass --force to overwrite it"
    )
    assert out.read_text() == "# mine\n"
    assert run("import", OC3_DAT, "--out", out, "--force").exit_code == 0
    assert cb.load_case(out) == cb.load_case(OC3_DAT)


def test_out_must_be_toml(tmp_path):
    """A system file is read by its suffix: a .dat written as TOML would not read back."""
    done = run("import", OC3_YAML, "--out", tmp_path / "oc3.dat")
    assert done.exit_code == 2
    assert "expected a .toml file" in done.stderr
    assert not (tmp_path / "oc3.dat").exists()


def test_a_case_of_one_line_is_refused(tmp_path):
    done = run("import", EXAMPLES / "mooring_two_point_seabed.toml", "--out", tmp_path / "x.toml")
    assert done.exit_code == 2
    assert "a case of one line, not a system" in done.stderr
    assert len(done.stderr.strip().splitlines()) == 1


def test_bad_input_names_the_file_and_line_exit_2(tmp_path):
    source = tmp_path / "lines.dat"
    source.write_text(OC3_DAT.read_text().replace("384243000   -0.8       0", "384243000 -0.8 5e3"))
    done = run("import", source, "--out", tmp_path / "x.toml")
    assert done.exit_code == 2
    (message,) = done.stderr.strip().splitlines()
    assert message.startswith(f"error: {source}, line 6: ") and "bending stiffness" in message
    assert not (tmp_path / "x.toml").exists()


# --------------------------------------------------------------------------- MoorPy YAML
os.environ.setdefault("PYTHONBREAKPOINT", "0")  # MoorPy calls breakpoint() (PEERS.md)


@pytest.fixture(scope="module", params=[OC3_YAML, BUOY_YAML], ids=lambda path: path.stem)
def with_moorpy(request):
    """cablebody's statics of a YAML file, and MoorPy's of the same file: MoorPy 1.3
    ``System(file=...)``, its vessel body held (MoorPy makes it free with no mass, which has
    no equilibrium; cablebody holds it), solved to 1e-10 m."""
    mp = pytest.importorskip("moorpy")
    with contextlib.redirect_stdout(io.StringIO()):  # MoorPy prints as it reads
        ms = mp.System(file=str(request.param))
        for body in ms.bodyList:
            body.type = 1
        ms.initialize()
        ms.solveEquilibrium(tol=1e-10, maxIter=500)
    return cs.statics(cb.load_case(request.param)), ms


def test_yaml_fairlead_tensions_agree_with_moorpy(with_moorpy):
    """Both ends of every line to 1e-6 relative (issue 13; both solve the same elastic
    catenaries to 1e-10 and better, measured 2e-14). MoorPy's end B is the line's second."""
    ours, ms = with_moorpy
    for index, line in enumerate(ours.system.lines):
        theirs = ms.lineList[index]
        top_is_b = ours.line_tops[line.name] == line.ends[1]
        top, bottom = (theirs.TB, theirs.TA) if top_is_b else (theirs.TA, theirs.TB)
        assert ours.top_tension(line.name) == pytest.approx(top, rel=1e-6)
        assert ours.bottom_tension(line.name) == pytest.approx(bottom, rel=1e-6)


def test_yaml_equilibrium_agrees_with_moorpy(with_moorpy):
    """The free points (the buoy's floats) to 1e-6 of the longest line; the held points
    where the file puts them."""
    ours, ms = with_moorpy
    size = max(ours.system.cable(line.name).length for line in ours.system.lines)
    for index, point in enumerate(ours.system.points):
        np.testing.assert_allclose(
            ours.point_positions[point.name], ms.pointList[index].r, rtol=0, atol=1e-6 * size
        )


def test_yaml_stiffness_agrees_with_moorpy(with_moorpy):
    """The 6x6 mooring stiffness at the vessel against MoorPy's analytic
    ``getCoupledStiffnessA`` (the body coupled, free points condensed), to 1e-6 of its
    largest entry."""
    ours, ms = with_moorpy
    for body in ms.bodyList:
        body.type = -1
    expected = ms.getCoupledStiffnessA(lines_only=True)
    np.testing.assert_allclose(
        ours.stiffness["vessel"], expected, rtol=0, atol=1e-6 * np.abs(expected).max()
    )


def test_yaml_reads_the_numbers_of_the_toml_example():
    """The YAML buoy is the TOML buoy's mooring: same line types, points and lines."""
    yaml_system = cb.load_case(BUOY_YAML)
    toml_system = cb.load_case(EXAMPLES / "system_buoy_three_legs.toml")
    for ours, theirs in zip(yaml_system.line_types, toml_system.line_types, strict=True):
        for field in ("name", "diameter", "mass_per_length", "axial_stiffness"):
            assert getattr(ours, field) == getattr(theirs, field)
    for ours, theirs in zip(yaml_system.points, toml_system.points, strict=True):
        assert (ours.name, ours.position, ours.mass, ours.volume) == (
            theirs.name,
            theirs.position,
            theirs.mass,
            theirs.volume,
        )
    assert [(line.ends, line.type, line.length) for line in yaml_system.lines] == [
        (line.ends, line.type, line.length) for line in toml_system.lines
    ]


def test_yaml_that_names_a_moordyn_file_reads_it(tmp_path):
    (tmp_path / "lines.dat").write_text(OC3_DAT.read_text())
    (tmp_path / "system.yaml").write_text("file: lines.dat\n")
    assert cb.load_case(tmp_path / "system.yaml") == cb.load_case(OC3_DAT)


def test_what_cablebody_does_not_use_is_named_in_a_warning(tmp_path):
    path = tmp_path / "system.yaml"
    text = OC3_YAML.read_text().replace(
        "tangential_drag: 0.1", "tangential_drag: 0.1\n    cost: 2.5"
    )
    path.write_text(text)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        system = cb.load_case(path)
    (warning,) = caught
    assert f"{path}, line 13: line_types[0]: cost not used by cablebody" in str(warning.message)
    assert system == cb.load_case(OC3_YAML)


YAML_TEXT = OC3_YAML.read_text()
#: edit of the OC3 YAML -> (line of the error, what it says)
BAD_YAML = {
    "unknown_top_key": (
        ("rho: 1025.0", "rho: 1025.0\ncurrent: [1, 0, 0]"),
        11,
        "current: not a key",
    ),
    "bodies": (
        ("rho: 1025.0", "rho: 1025.0\nbodies: []"),
        11,
        "MoorPy 1.3 passes over a YAML file's bodies",
    ),
    "unknown_point_key": (
        ("type: fixed, location: [853.87", "type: fixed, CdA: 2, location: [853.87"),
        22,
        "points[0].CdA: not a key of a point",
    ),
    "point_on_a_body": (
        ("fairlead1, type: vessel", "fairlead1, type: body1"),
        25,
        "points[3].type: 'body1': points on a body are not read",
    ),
    "unknown_point_type": (
        ("fairlead1, type: vessel", "fairlead1, type: pinned"),
        25,
        "points[3].type: 'pinned': expected fixed",
    ),
    "missing_point": (
        ("endA: anchor1", "endA: anchor9"),
        30,
        "lines[0].endA: no point named 'anchor9'",
    ),
    "unknown_line_type": (
        ("endB: fairlead2, type: chain", "endB: fairlead2, type: wire"),
        31,
        "lines[1].type: no line type named 'wire'",
    ),
    "not_a_number": (("length: 902.2}", "length: long}"), 30, "lines[0].length: expected a number"),
    "negative_length": (
        ("length: 902.2}", "length: -902.2}"),
        30,
        "lines[0].length: Input should be greater than 0",
    ),
    "missing_depth": (("water_depth: 320.0\n", ""), None, "water_depth: required key is missing"),
    "mass_on_an_anchor": (
        ("location: [853.87, 0.0, -320.0]}", "location: [853.87, 0.0, -320.0], mass: 10}"),
        22,
        "points[0].mass: only a free (connection) point carries mass",
    ),
    "invalid_yaml": (("lines:\n", "lines: [\n"), 30, "not valid YAML"),
}


@pytest.mark.parametrize("name", BAD_YAML)
def test_bad_yaml_is_one_line_naming_file_and_line_exit_2(name, tmp_path):
    (old, new), line, expected = BAD_YAML[name]
    assert old in YAML_TEXT
    text = YAML_TEXT.replace(old, new, 1)
    where = ": " if line is None else f", line {line}: "  # a missing key has no line
    assert_one_line_error(tmp_path / "system.yaml", text, where, expected)


DAT_TEXT = OC3_DAT.read_text()
BODY_ROW = "1    Coupled     0    0    0    0    0    0    0     0    0    0"
#: edit of the OC3 MoorDyn file -> (line of the error, what it says): what the system
#: refuses, named at the row of the file it comes from.
BAD_DAT = {
    "missing_point": (
        ("1    chain     1        4", "1    chain     9        4"),
        23,
        "lines[0].ends: no point named 'point9'",
    ),
    "free_body_without_mass": (
        (BODY_ROW, BODY_ROW.replace("Coupled", "Free   ")),
        10,
        "bodies[0].mass: a free body needs its mass",
    ),
    "free_body_without_inertia": (
        (BODY_ROW, "1    Free     0    0    0    0    0    0    8066048     0    0    0"),
        10,
        "bodies[0].inertia: a free body needs its inertia",
    ),
    "negative_length": (("902.2     20", "-902.2     20"), 23, "lines[0].length: Input should be"),
}


@pytest.mark.parametrize("name", BAD_DAT)
def test_bad_moordyn_rows_name_file_and_line_exit_2(name, tmp_path):
    (old, new), line, expected = BAD_DAT[name]
    assert old in DAT_TEXT
    text = DAT_TEXT.replace(old, new, 1)
    assert_one_line_error(tmp_path / "lines.dat", text, f", line {line}: ", expected)
