"""The line model as the user writes it: composite sections, attachments, 3D points and
headings; and the SI record (:mod:`cablebody.line`) built from it.

The record's numbers are checked against hand-written formulas (buoyancy rho g V, the
stream a ship sees), the bad inputs against the one-line contract of the CLI (exit 2).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from typer.testing import CliRunner

import cablebody as cb
from cablebody.cli import app
from cablebody.line import line_of

FLUID = '[fluid]\ndensity = "1025 kg/m^3"\n'

# A chain-wire-chain mooring with a clump weight at the lower joint and a float on the
# wire: the numbers are plausible, the test is of the reading, not of the physics.
COMPOSITE = (
    FLUID
    + """
[[cable.sections]]
length = "100 m"
diameter = "0.076 m"
mass_per_length = "126 kg/m"
axial_stiffness = "580 MN"

[[cable.sections]]
length = "400 m"
diameter = "0.1 m"
mass_per_length = "8 kg/m"
axial_stiffness = "60 MN"
friction = 0.3

[[cable.sections]]
length = "50 m"
diameter = "0.076 m"
mass_per_length = "126 kg/m"

[[cable.attachments]]
kind = "mass"
at = "100 m"
mass = "5 t"
volume = "0.6 m^3"
name = "clump"

[[cable.attachments]]
kind = "float"
at = "300 m"
buoyancy = "20 kN"
mass = "500 kg"
drag_area = "1.2 m^2"

[ends]
anchor = ["-500 m", "10 m", "-150 m"]
fairlead = ["0 m", "0 m", "-10 m"]

[seabed]
friction = 0.8
"""
)


def write(tmp_path, text, name="case.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_composite_line_reads_into_its_sections_and_attachments(tmp_path):
    case = cb.load_case(write(tmp_path, COMPOSITE))
    assert case.cable.is_composite
    assert case.cable.length == pytest.approx(550.0)
    assert [s.length for s in case.cable.sections] == [100.0, 400.0, 50.0]
    assert case.ends.anchor == (-500.0, 10.0, -150.0)


def test_record_holds_the_sections_in_si(tmp_path):
    """Each section's SI numbers are those of the same uniform cable
    (:meth:`CableSection.properties`), placed end to end from the bottom."""
    case = cb.load_case(write(tmp_path, COMPOSITE))
    line = line_of(case)
    assert line_of(case) is line  # built once per case
    assert [s.start for s in line.sections] == [0.0, 100.0, 500.0]
    assert line.length == 550.0
    np.testing.assert_array_equal(line.joints, [100.0, 500.0])
    np.testing.assert_array_equal(line.breaks, [100.0, 300.0, 500.0])
    for given, section in zip(case.cable.sections, line.sections, strict=True):
        props = given.properties(1025.0, 9.81)
        assert section.weight_in_fluid == props.weight_in_fluid
        assert section.mass_per_length == props.mass_per_length
        assert section.axial_stiffness == props.axial_stiffness
    # Friction: the section's own, else the [seabed] one.
    assert [s.friction for s in line.sections] == [0.8, 0.3, 0.8]
    assert line.sections[2].compliance == 0.0  # no EA: inextensible
    assert line.section_at(100.0).index == 1 and line.section_at(100.0, above=False).index == 0
    np.testing.assert_array_equal(
        line.section_index([0.0, 99.0, 100.0, 549.0, 550.0]), [0, 0, 1, 2, 2]
    )
    assert not line.planar  # the ends are at different y


def test_record_attachments_net_weight_is_weight_less_buoyancy(tmp_path):
    """Clump: m g - rho g V; float: m g - B (hand formulas)."""
    line = line_of(cb.load_case(write(tmp_path, COMPOSITE)))
    clump, float_ = line.attachments
    assert (clump.name, clump.kind, clump.at) == ("clump", "mass", 100.0)
    assert clump.net_weight == pytest.approx(5000 * 9.81 - 1025 * 9.81 * 0.6, rel=1e-15)
    assert float_.name == "float 1"
    assert float_.net_weight == pytest.approx(500 * 9.81 - 20e3, rel=1e-15)
    # Its force in a stream: drag rho CdA |U| U / 2 along the stream, net weight down.
    force = float_.force(1025.0, 9.81, np.array([0.3, -0.4, 0.0]))
    np.testing.assert_allclose(
        force,
        [0.5 * 1025 * 1.2 * 0.5 * 0.3, 0.5 * 1025 * 1.2 * 0.5 * -0.4, 20e3 - 4905.0],
        rtol=1e-14,
    )


def test_a_body_attachment_faces_the_stream(tmp_path):
    """A mid-line body's drag lies along the stream whatever its heading; its net lift
    is vertical (Body.force written for a stream along +x, turned)."""
    text = TOWED_WITH_DEPRESSOR
    line = line_of(cb.load_case(write(tmp_path, text)))
    (depressor,) = line.attachments
    along = depressor.force(1025.0, 9.81, np.array([-2.0, 0.0, 0.0]))
    turned = depressor.force(1025.0, 9.81, np.array([0.0, -2.0, 0.0]))
    np.testing.assert_allclose(turned, [along[1], along[0], along[2]], atol=1e-12)
    assert along[0] < 0 and along[2] < 0  # drag downstream, heavier than water


TOWED_WITH_DEPRESSOR = (
    FLUID
    + """
[cable]
length = "300 m"
diameter = "0.02 m"
mass_per_length = "1.2 kg/m"
drag = { law = "normal-tangential", normal = 1.2, tangential = 0.01 }

[[cable.attachments]]
kind = "body"
at = "20 m"
mass = "400 kg"
volume = "0.05 m^3"
drag_coefficient = 0.8
reference_area = "0.5 m^2"

[tow]
speed = "2 m/s"
heading = "90 deg"
"""
)


def test_stream_seen_by_a_ship_is_current_less_its_velocity(tmp_path):
    """U_rel = U_c - V (cos psi, sin psi, 0): a ship heading +y at 2 m/s in a current of
    0.5 m/s towards 45 deg."""
    text = TOWED_WITH_DEPRESSOR.replace(
        FLUID, FLUID + 'current = { speed = "0.5 m/s", heading = "45 deg" }\n'
    )
    line = line_of(cb.load_case(write(tmp_path, text)))
    c = 0.5 / math.sqrt(2)
    np.testing.assert_allclose(line.stream.velocity(-10.0), [c, c - 2.0, 0.0], rtol=1e-15)
    np.testing.assert_array_equal(line.stream.frame_velocity, [0.0, 2.0, 0.0])  # exact
    assert not line.planar and line.stream.uniform


def test_a_veering_current_table_interpolates_speed_and_heading(tmp_path):
    """Between two levels the speed and the heading are linear in depth."""
    text = COMPOSITE.replace(
        FLUID,
        FLUID + "current = { depth = [0, 100], speed = [1.0, 0.5], "
        'heading = ["0 deg", "90 deg"] }\n',
    )
    drag = '\ndrag = { law = "normal-tangential", normal = 1.2 }'
    for diameter in ('diameter = "0.076 m"', 'diameter = "0.1 m"'):
        text = text.replace(diameter, diameter + drag)  # a current needs drag laws
    line = line_of(cb.load_case(write(tmp_path, text)))
    speed, heading = 0.75, math.radians(45)
    np.testing.assert_allclose(
        line.stream.velocity(-50.0),
        [speed * math.cos(heading), speed * math.sin(heading), 0.0],
        rtol=1e-14,
    )
    assert line.stream.levels == (-100.0, 0.0)
    assert not line.stream.uniform and not line.stream.planar


def test_a_plain_case_is_one_section_and_planar():
    case = cb.load_case("mooring_depth_current")
    line = line_of(case)
    assert line.is_uniform and line.planar and not case.cable.is_composite
    assert line.sections[0].length == case.cable.length
    np.testing.assert_array_equal(line.bottom, [-500.0, 0.0, -200.0])  # [x, z] -> y = 0


def test_current_heading_along_minus_x_stays_planar():
    """180 deg is exactly -x: the stream and the line stay in the x-z plane."""
    case = cb.load_case("mooring_depth_current")
    turned = case.replace({"fluid.current": {"speed": "0.4 m/s", "heading": "180 deg"}})
    line = line_of(turned)
    assert line.planar
    np.testing.assert_array_equal(line.stream.velocity(-20.0), [-0.4, 0.0, 0.0])


def test_replace_reaches_sections_and_attachments_by_index(tmp_path):
    case = cb.load_case(write(tmp_path, COMPOSITE))
    changed = case.replace({"cable.sections.1.length": "350 m", "cable.attachments.0.mass": "6 t"})
    assert changed.cable.length == pytest.approx(500.0)
    assert changed.cable.attachments[0].mass == 6000.0
    assert line_of(changed).attachments[0].net_weight == pytest.approx(
        6000 * 9.81 - 1025 * 9.81 * 0.6
    )


@pytest.mark.parametrize(
    ("path", "fragment"),
    [
        ("cable.sections.3.length", "cable.sections is a list of 3; expected an index 0 to 2"),
        ("cable.sections.0.lenght", "did you mean 'length'"),
        ("cable.length", "sum of its sections"),
    ],
)
def test_replace_refuses_paths_off_the_line(tmp_path, path, fragment):
    case = cb.load_case(write(tmp_path, COMPOSITE))
    with pytest.raises(cb.CaseError, match=fragment):
        case.replace({path: "10 m"})


# --------------------------------------------------------------------------- bad input
BAD = {
    "attachment-beyond-the-line": (
        'at = "300 m"',
        'at = "600 m"',
        ["cable.attachments[1].at", "beyond the line's length (550 m)"],
    ),
    "overlapping-attachments": (
        'at = "300 m"',
        'at = "100 m"',
        ["attachments[0] and attachments[1]", "both at 100 m"],
    ),
    "negative-at": ('at = "300 m"', 'at = "-1 m"', ["cable.attachments[1].at"]),
    "zero-length-section": (
        'length = "400 m"',
        'length = "0 m"',
        ["cable.sections[1].length", "greater than 0"],
    ),
    "unknown-kind": (
        'kind = "float"',
        'kind = "balloon"',
        ["cable.attachments[1]", "unknown attachment kind"],
    ),
    "clump-without-mass": (
        'mass = "5 t"\n',
        "",
        ["cable.attachments[0]", "'mass' or its 'weight'"],
    ),
    "float-with-both": (
        'buoyancy = "20 kN"',
        'buoyancy = "20 kN"\nvolume = "2 m^3"',
        ["cable.attachments[1]", "'volume' or its 'buoyancy'"],
    ),
    "misspelt-section-key": (
        "friction = 0.3",
        "fricton = 0.3",
        ["cable.sections[1].fricton", "did you mean 'friction'"],
    ),
    "mixed-point-sizes": (
        'fairlead = ["0 m", "0 m", "-10 m"]',
        'fairlead = ["0 m", "-10 m"]',
        ["ends", "'anchor' has 3 coordinates and 'fairlead' 2"],
    ),
    "four-value-point": (
        'anchor = ["-500 m", "10 m", "-150 m"]',
        'anchor = ["-500 m", "10 m", "-150 m", "1 m"]',
        ["ends.anchor", "expected a point [x, z] or [x, y, z]"],
    ),
    "heading-not-an-angle": (
        FLUID,
        FLUID + 'current = { speed = "0.5 m/s", heading = "45 m" }\n',
        ["fluid.current", "heading", "angle"],
    ),
    "section-without-drag-in-a-current": (
        FLUID,
        FLUID + 'current = "0.5 m/s"\n',
        ["cable.sections[0].drag", "drag law is needed"],
    ),
}


@pytest.mark.parametrize("kind", list(BAD))
def test_bad_line_model_is_one_line_naming_the_field_exit_2(kind, tmp_path):
    old, new, fragments = BAD[kind]
    assert old in COMPOSITE
    path = write(tmp_path, COMPOSITE.replace(old, new, 1), f"{kind}.toml")
    result = CliRunner().invoke(app, ["statics", str(path)])
    assert result.exit_code == 2, result.output
    lines = result.stderr.splitlines()
    assert len(lines) == 1 and "Traceback" not in result.stderr, result.stderr
    assert str(path) in lines[0]
    for fragment in fragments:
        assert fragment in lines[0], lines[0]


def test_tow_heading_not_an_angle_is_one_line(tmp_path):
    path = write(tmp_path, TOWED_WITH_DEPRESSOR.replace('"90 deg"', '"90 m/s"'))
    result = CliRunner().invoke(app, ["statics", str(path)])
    assert result.exit_code == 2
    assert "tow.heading" in result.stderr and "angle" in result.stderr
    assert len(result.stderr.splitlines()) == 1


def test_cases_stay_equal_after_their_derived_values_are_built():
    """Memoised records and tables live outside the models: two equal cases stay equal
    (and comparable: no arrays in a model's ``__dict__``) once each has been used."""
    a, b = cb.load_case("mooring_depth_current"), cb.load_case("mooring_depth_current")
    for case in (a, b):
        line_of(case)
        case.fluid.current_at(-3.0)
        case.cable.properties(1025.0, 9.81)
    assert a == b
    assert a != a.replace({"cable.length": "545 m"})


def test_a_table_turning_from_0_to_180_deg_is_not_planar():
    """Between a heading of 0 and one of 180 deg the interpolated heading passes 90 deg:
    the stream has a y component there, so the line is not planar; all-180 deg is."""
    from cablebody.environment import Fluid

    turning = Fluid(
        density=1025, current={"depth": [0, 100], "speed": [1, 1], "heading": ["0 deg", "180 deg"]}
    )
    assert not turning.has_planar_current
    assert abs(turning.current_velocity(-50.0)[1]) == pytest.approx(1.0)
    backwards = Fluid(
        density=1025,
        current={"depth": [0, 100], "speed": [1, 0.5], "heading": ["180 deg", "180 deg"]},
    )
    assert backwards.has_planar_current
    np.testing.assert_array_equal(backwards.current_velocity(-100.0), (-0.5, 0.0))
