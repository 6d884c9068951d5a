"""Case files: units at the edge, one-line errors in the user's words, dotted replace."""

from __future__ import annotations

import math

import pytest

import cablebody as cb
from cablebody.units import UnitError, to_si

TOWED = """
[fluid]
density = "1025 kg/m^3"

[cable]
length = "300 m"
diameter = "33.2 mm"
weight_in_air = "26.49 N/m"
weight_in_water = "17.76 N/m"
drag = { law = "normal-tangential", normal = 1.649, tangential = 0.0 }

[tow]
speed = "0.566 m/s"
"""


@pytest.mark.parametrize(
    ("text", "dimension", "expected"),
    [
        ("1.09 ft", "length", 0.332232),
        ("2.5 knot", "speed", 2.5 * 1852 / 3600),
        ("0.0034 slug/ft", "mass_per_length", 0.0034 * 14.5939029 / 0.3048),
        ("80000 psi", "force", None),
        ("10 deg", "angle", math.radians(10)),
        ("0.11 lbf/ft", "force_per_length", 0.11 * 4.4482216 / 0.3048),
        (3.5, "length", 3.5),
    ],
)
def test_units_convert_to_si(text, dimension, expected):
    """pint conversions against hand-computed factors (NIST values, 1e-6)."""
    if expected is None:
        with pytest.raises(UnitError, match="expected a force"):
            to_si(text, dimension)
    else:
        assert to_si(text, dimension) == pytest.approx(expected, rel=1e-6)


def test_issue_towed_example_loads(tmp_path):
    path = tmp_path / "towed.toml"
    path.write_text(TOWED)
    case = cb.load_case(path)
    assert case.configuration is cb.Configuration.TOWED
    assert case.cable.diameter == pytest.approx(0.0332)
    assert case.tow.speed == pytest.approx(0.566)


def _mutate(text, old, new):
    assert old in text
    return text.replace(old, new)


@pytest.mark.parametrize(
    ("old", "new", "field", "says"),
    [
        ('length = "300 m"', 'length = "300 kg"', "cable.length", "expected a length"),
        ('length = "300 m"', 'length = "-3 m"', "cable.length", "greater than 0"),
        ('diameter = "33.2 mm"', 'diameter = "0 mm"', "cable.diameter", "greater than 0"),
        ('length = "300 m"', "length = nan", "cable.length", "not finite"),
        ('speed = "0.566 m/s"', 'sped = "0.566 m/s"', "tow.sped", "did you mean 'speed'"),
        ('length = "300 m"\n', "", "cable.length", "required field is missing"),
        (
            'law = "normal-tangential"',
            'law = "normal-tangentail"',
            "cable.drag",
            "unknown drag law",
        ),
        ("normal = 1.649", "normall = 1.649", "cable.drag.normall", "unknown field"),
        ('density = "1025 kg/m^3"', 'density = "1025 m/s"', "fluid.density", "expected a density"),
        ("[tow]", "[towing]", "towing", "unknown field"),
    ],
)
def test_bad_input_gives_one_line_naming_the_field(tmp_path, old, new, field, says):
    path = tmp_path / "bad.toml"
    path.write_text(_mutate(TOWED, old, new))
    with pytest.raises(cb.CaseError) as info:
        cb.load_case(path)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith(f"{path}: ")
    assert field in message
    assert says in message


def test_unreadable_and_invalid_files(tmp_path):
    with pytest.raises(cb.CaseError, match="cannot read the case file"):
        cb.load_case(tmp_path / "missing.toml")
    path = tmp_path / "broken.toml"
    path.write_text("[fluid\ndensity = 3")
    with pytest.raises(cb.CaseError, match="not valid TOML"):
        cb.load_case(path)


def test_exactly_one_configuration(tmp_path):
    path = tmp_path / "two.toml"
    path.write_text(TOWED + '\n[ends]\nanchor = ["-200 m", "-80 m"]\nfairlead = ["0 m", "0 m"]\n')
    with pytest.raises(cb.CaseError, match="exactly one of"):
        cb.load_case(path)


def test_moving_stream_needs_a_drag_law(tmp_path):
    path = tmp_path / "nodrag.toml"
    path.write_text(
        TOWED.replace(
            'drag = { law = "normal-tangential", normal = 1.649, tangential = 0.0 }\n', ""
        )
    )
    with pytest.raises(cb.CaseError, match=r"cable\.drag: the fluid moves"):
        cb.load_case(path)


def test_replace_returns_a_new_case_with_units(tmp_path):
    path = tmp_path / "towed.toml"
    path.write_text(TOWED)
    case = cb.load_case(path)
    faster = case.replace({"tow.speed": "2.4 knot", "cable.drag.normal": 1.7})
    assert faster.tow.speed == pytest.approx(2.4 * 1852 / 3600)
    assert faster.cable.drag.normal == 1.7
    assert case.tow.speed == pytest.approx(0.566)  # the original is unchanged
    with pytest.raises(cb.CaseError, match="unknown field 'sped'"):
        case.replace({"tow.sped": 1.0})
    with pytest.raises(cb.CaseError, match="expected a speed"):
        case.replace({"tow.speed": "3 kg"})


def test_weight_in_water_derived_from_mass_and_diameter():
    """w' = m g - rho g pi d^2 / 4 when no weight in water is given."""
    cable = cb.Cable(length="250 m", diameter="0.1 m", mass_per_length="30 kg/m")
    props = cable.properties(1025.0, 9.81)
    assert props.weight_in_fluid == pytest.approx(30 * 9.81 - 1025 * 9.81 * math.pi * 0.01 / 4)


@pytest.mark.parametrize("anchor", ['["-200 m"]', '["-200 m", "-80 m", "0 m"]'])
def test_point_with_wrong_number_of_coordinates(tmp_path, anchor):
    path = tmp_path / "point.toml"
    path.write_text(
        TOWED.split("[tow]")[0] + f'[ends]\nanchor = {anchor}\nfairlead = ["0 m", "-2 m"]\n'
    )
    with pytest.raises(cb.CaseError, match=r"ends\.anchor: expected a point \[x, z\]"):
        cb.load_case(path)
