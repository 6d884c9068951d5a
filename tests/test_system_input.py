"""System files on the command line: ``cablebody statics SYSTEM --json`` prints the
issue's schema, the summary prints the tables, and bad input ends with one line naming the
file and the field, exit code 2."""

from __future__ import annotations

import json
import tomllib

import numpy as np
import pytest
from typer.testing import CliRunner

import cablebody as cb
import cablebody.system as cs
from cablebody.cli import app

from conftest import EXAMPLES

runner = CliRunner()
OC3 = EXAMPLES / "system_oc3_hywind.toml"


def run(*args):
    return runner.invoke(app, [str(arg) for arg in args])


def test_json_has_the_schema_of_the_issue():
    """``{"bodies": {NAME: {"position", "stiffness"}}, "points": {NAME: {"position"}},
    "lines": {NAME: {"top_tension", "bottom_tension", "length_on_seabed"}}}``, the values
    those of the Python result."""
    result = run("statics", OC3, "--json")
    assert result.exit_code == 0, result.output
    printed = json.loads(result.stdout)
    assert set(printed) == {"bodies", "points", "lines"}
    expected = cs.statics(cs.load_system(OC3))
    assert set(printed["bodies"]) == {"spar"}
    assert set(printed["bodies"]["spar"]) == {"position", "stiffness"}
    np.testing.assert_array_equal(
        printed["bodies"]["spar"]["position"], expected.body_positions["spar"]
    )
    np.testing.assert_array_equal(
        printed["bodies"]["spar"]["stiffness"], expected.stiffness["spar"]
    )
    assert set(printed["points"]) == {point.name for point in expected.system.points}
    for point in printed["points"].values():
        assert set(point) == {"position"} and len(point["position"]) == 3
    assert set(printed["lines"]) == {"line1", "line2", "line3"}
    for name, line in printed["lines"].items():
        assert set(line) == {"top_tension", "bottom_tension", "length_on_seabed"}
        assert line["top_tension"] == expected.top_tension(name)
        assert line["top_tension"] > line["bottom_tension"] > 0  # the top carries the weight


def test_summary_prints_stiffness_points_and_lines():
    result = run("statics", OC3)
    assert result.exit_code == 0, result.output
    for heading in ("body spar", "mooring stiffness", "fairlead1", "top T (N)", "line3"):
        assert heading in result.stdout


def test_load_case_reads_a_system():
    assert isinstance(cb.load_case(OC3), cs.System)


def test_a_case_is_not_a_system():
    with pytest.raises(cb.CaseError, match="a case of one line, not a system"):
        cs.load_system(EXAMPLES / "mooring_two_point_seabed.toml")


def test_damaged_system_without_a_line():
    system = cs.load_system(OC3).without_line("line2")
    assert [line.name for line in system.lines] == ["line1", "line3"]
    with pytest.raises(cb.CaseError, match="no line named 'line9'"):
        system.without_line("line9")


# --------------------------------------------------------------------------- bad input
TEXT = OC3.read_text()

BAD = {
    "missing_point": (
        ('ends = ["anchor1", "fairlead1"]', 'ends = ["anchor9", "fairlead1"]'),
        "lines[0].ends: no point named 'anchor9'",
    ),
    "same_body": (
        ('ends = ["anchor1", "fairlead1"]', 'ends = ["fairlead2", "fairlead1"]'),
        "lines[0].ends: both ends are on body 'spar'",
    ),
    "body_without_mass": (
        ('mass = "8066048 kg"', ""),
        "bodies[0].mass: a free body needs its mass",
    ),
    "body_without_inertia": (
        ('inertia = ["6.8e9 kg*m^2", "6.8e9 kg*m^2", "1.6e8 kg*m^2"]', ""),
        "bodies[0].inertia: a free body needs its inertia",
    ),
    "unknown_line_type": (
        ('type = "chain"', 'type = "wire"'),
        "lines[0].type: no line type named 'wire'",
    ),
    "unknown_body": (('body = "spar"', 'body = "hull"'), "points[0].body: no body named 'hull'"),
    "anchor_below_seabed": (
        ("position = [853.87, 0.0, -320.0]", "position = [853.87, 0.0, -330.0]"),
        "points[1].position: z = -330 m is below the seabed",
    ),
    "misspelt_key": (
        ('waterplane_area = "33.18 m^2"', 'waterplane_aera = "33.18 m^2"'),
        "bodies[0].waterplane_aera: unknown field (did you mean 'waterplane_area'?)",
    ),
    "duplicate_name": (('name = "line2"', 'name = "line1"'), "lines[1].name: 'line1' is also"),
    # a point named as a body would share its place in the coordinates
    "point_named_as_body": (
        ('name = "fairlead1"', 'name = "spar"'),
        "points[0].name: 'spar' is also a body's name",
    ),
}


def assert_one_line_error(path, text: str, where: str, expected: str) -> None:
    """``cablebody statics`` of ``text`` written to ``path`` ends with exit code 2 and one
    line, ``error: PATH<where>...``, holding ``expected``."""
    path.write_text(text)
    result = run("statics", path, "--json")
    assert result.exit_code == 2, result.output
    message = result.stderr.strip()
    assert len(message.splitlines()) == 1
    assert message.startswith(f"error: {path}{where}")
    assert expected in message


@pytest.mark.parametrize("name", BAD)
def test_bad_input_is_one_line_exit_2(name, tmp_path):
    (old, new), expected = BAD[name]
    assert old in TEXT
    assert_one_line_error(tmp_path / "system.toml", TEXT.replace(old, new, 1), ":", expected)


def test_dataset_and_plot_carry_the_result():
    """The Dataset holds the result's numbers under their names; the plan view draws one
    line collection (every line, coloured by tension) on the Axes it returns."""
    import matplotlib

    matplotlib.use("Agg")
    result = cs.statics(cs.load_system(EXAMPLES / "system_buoy_three_legs.toml"))
    data = result.to_dataset()
    np.testing.assert_array_equal(
        data["mooring_stiffness"].sel(body="buoy"), result.stiffness["buoy"]
    )
    np.testing.assert_array_equal(
        data["top_tension"].sel(line="rope2"), result.top_tension("rope2")
    )
    assert data["point_position"].sel(point="float1", axis="z") < 0
    axes = result.plot()
    assert len(axes.collections) == 1
    from cablebody.system.plot import plot_offset_curve

    curve = cs.offset_curve(result.system, "buoy", [-1.0, 0.0, 1.0])
    panels = plot_offset_curve(curve)
    assert len(panels) == 2 and len(panels[1].lines) == len(result.system.lines)


def test_a_current_without_a_drag_law_is_refused_naming_the_line():
    """A system in a current solves its lines by the shooting, with their drag: a line
    type without a drag law is refused in one line naming the line and the key."""
    text = TEXT.replace('gravity = "9.81 m/s^2"', 'gravity = "9.81 m/s^2"\ncurrent = "0.5 m/s"')
    system = cs.system_from_dict(tomllib.loads(text))
    with pytest.raises(cb.InputError, match=r"^lines\[0\] \('line1'\): cable\.drag: [^\n]*$"):
        cs.statics(system)
