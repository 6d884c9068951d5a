"""MoorDyn v2 input files: read into a system, written back, run by MoorDyn itself
(issue 13, item 5)."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

import cablebody as cb
import cablebody.system as cs
from cablebody.cli import app
from test_system_input import assert_one_line_error

from conftest import EXAMPLES

OC3_DAT = EXAMPLES / "system_oc3_hywind.dat"
runner = CliRunner()


def physical(system: cs.System) -> dict:
    """A system's fields without the MoorDyn extras (what the statics reads)."""
    return system.model_dump(exclude={"moordyn"})


def test_read_gives_the_toml_system():
    """The MoorDyn file of OC3 holds the numbers of the TOML example: line type, anchors,
    fairleads on the body, lengths, water depth (the body is the coupled code's: held)."""
    system = cb.load_case(OC3_DAT)
    toml = cs.load_system(EXAMPLES / "system_oc3_hywind.toml")
    (chain,) = system.line_types
    expected = toml.line_types[0]
    for field in ("diameter", "mass_per_length", "axial_stiffness"):
        assert getattr(chain, field) == getattr(expected, field)
    assert system.seabed.depth == toml.seabed.depth
    assert system.body("body1").fixed
    assert system.point("point4").body == "body1"
    assert [line.length for line in system.lines] == [902.2] * 3
    anchors = [p.position for p in system.points if p.kind == "fixed"]
    np.testing.assert_allclose(anchors, [p.position for p in toml.points if p.kind == "fixed"])


def test_round_trip_is_identical(tmp_path):
    """Read, write, read: the same system, and the second file is the first, byte for
    byte."""
    system = cs.load_system(OC3_DAT)
    first = tmp_path / "first.dat"
    cs.write_moordyn(system, first)
    again = cs.load_system(first)
    assert again == system
    assert cs.to_moordyn(again) == first.read_text()


def test_a_system_with_free_points_goes_to_moordyn_and_back(tmp_path):
    """The buoy on three legs (its buoy held, without the waterplane and loads MoorDyn has
    no words for), written and read back: MoorDyn numbers its points and lines, so the
    names change, but point for point and line for line it is the same system, with the
    same equilibrium (tensions equal to round-off, 1e-12)."""
    system = cs.load_system(EXAMPLES / "system_buoy_three_legs.toml")
    buoy = system.body("buoy").model_copy(
        update={
            "fixed": True,
            "waterplane_area": 0.0,
            "waterplane_moments": (0.0, 0.0),
            "center_of_buoyancy": (0.0, 0.0, 0.0),
            "external_force": (0.0, 0.0, 0.0),
        }
    )
    system = system.with_sections(bodies=[buoy])
    path = tmp_path / "buoy.dat"
    cs.write_moordyn(system, path)
    back = cs.load_system(path)
    fields = ("kind", "position", "mass", "volume", "drag_area")
    for ours, theirs in zip(system.points, back.points, strict=True):
        assert [getattr(ours, f) for f in fields] == [getattr(theirs, f) for f in fields]
    index = {point.name: n for n, point in enumerate(system.points)}
    index_back = {point.name: n for n, point in enumerate(back.points)}
    for ours, theirs in zip(system.lines, back.lines, strict=True):
        assert (ours.type, ours.length) == (theirs.type, theirs.length)
        assert [index[end] for end in ours.ends] == [index_back[end] for end in theirs.ends]
    expected = cs.statics(system)
    result = cs.statics(back)
    for ours, theirs in zip(system.lines, back.lines, strict=True):
        assert result.top_tension(theirs.name) == pytest.approx(
            expected.top_tension(ours.name), rel=1e-12
        )


def test_what_moordyn_cannot_hold_is_named():
    system = cs.load_system(EXAMPLES / "system_oc4_semisubmersible.toml")
    with pytest.raises(cb.CaseError, match=r"bodies\[0\]\.waterplane_area: MoorDyn bodies"):
        cs.to_moordyn(system)


OC3_TEXT = OC3_DAT.read_text()
UNSUPPORTED = {
    "bending": ("384243000   -0.8       0", "384243000   -0.8       5e3", "bending stiffness (EI)"),
    "nonlinear_ea": ("384243000", "384243000|4e8", "a nonlinear or bar-separated value"),
    "currents": ("60        TmaxIC", "1 Currents\n60 TmaxIC", "Currents = 1"),
    "rod_end": ("1    chain     1        4", "1    chain     R1A      4", "rod ends"),
    "pinned_body": ("1    Coupled     0", "1    Pinned      0", "body attachment 'Pinned'"),
    "bathymetry": ("320.0     WtrDpth", "bathy.txt WtrDpth", "bathymetry"),
    "rods": (
        "---------------------- POINTS",
        "---------------------- RODS ----\nID Type\n(#) (-)\n1 can Body1 0 0 0 0 0 1 4 -\n"
        "---------------------- POINTS",
        "MoorDyn rods are not supported",
    ),
}


@pytest.mark.parametrize("name", UNSUPPORTED)
def test_unsupported_feature_is_one_line_exit_2(name, tmp_path):
    """Named with the file and the line, never dropped: exit code 2 on the command line."""
    old, new, expected = UNSUPPORTED[name]
    assert old in OC3_TEXT
    text = OC3_TEXT.replace(old, new, 1)
    assert_one_line_error(tmp_path / "lines.dat", text, ", line ", expected)


def test_statics_of_a_moordyn_file_prints_the_schema():
    result = runner.invoke(app, ["statics", str(OC3_DAT), "--json"])
    assert result.exit_code == 0, result.output
    printed = json.loads(result.stdout)
    assert set(printed) == {"bodies", "points", "lines"}
    assert len(printed["bodies"]["body1"]["stiffness"]) == 6


@pytest.mark.slow
def test_moordyn_runs_the_file_to_the_same_fairlead_tensions(tmp_path):
    """MoorDyn (v2.7, lumped mass, its stationary initial-condition solver) run on the file
    cablebody wrote, with 20 segments a line: the net force on each fairlead node equals
    cablebody's top tension to 3e-3. That is MoorDyn's discretisation error: measured
    2.0e-3 at 20 segments and 4.9e-4 at 40 (a ratio of 4.1, second order), so the two
    agree in the limit; 40 segments take twice as long to run."""
    moordyn = pytest.importorskip("moordyn")
    system = cs.load_system(OC3_DAT)
    options = (("dtM", "0.0005"), ("TmaxIC", "120"), ("threshIC", "1e-9"), ("writeLog", "0"))
    extras = system.moordyn.model_copy(update={"options": options})
    path = tmp_path / "oc3.dat"
    cs.write_moordyn(system.model_copy(update={"moordyn": extras}), path)
    segments = int(extras.lines["line1"][0])
    run = moordyn.Create(str(path))
    try:
        moordyn.Init(run, [0.0] * 6, [0.0] * 6)  # the coupled body at its position, at rest
        forces = [
            np.linalg.norm(moordyn.GetLineNodeForce(moordyn.GetLine(run, index), segments))
            for index in (1, 2, 3)
        ]
    finally:
        moordyn.Close(run)
    result = cs.statics(system)
    expected = [result.top_tension(f"line{index}") for index in (1, 2, 3)]
    np.testing.assert_allclose(forces, expected, rtol=3e-3)


def test_a_text_file_that_is_not_moordyn_says_so(tmp_path):
    path = tmp_path / "case.txt"
    path.write_text((EXAMPLES / "mooring_two_point_seabed.toml").read_text())
    with pytest.raises(cb.CaseError, match="not a MoorDyn input file"):
        cb.load_case(path)
