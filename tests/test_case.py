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


@pytest.mark.parametrize(
    ("anchor", "message"),
    [
        ('["-200 m"]', r"ends\.anchor: expected a point \[x, z\] or \[x, y, z\]"),
        ('["-200 m", "1 m", "-80 m", "0 m"]', r"ends\.anchor: expected a point \[x, z\] or"),
        ('["-200 m", "0 m", "-80 m"]', r"ends: 'anchor' has 3 coordinates and 'fairlead' 2"),
    ],
)
def test_point_with_wrong_number_of_coordinates(tmp_path, anchor, message):
    """A point is [x, z] or [x, y, z], and both ends of a line are given alike."""
    path = tmp_path / "point.toml"
    path.write_text(
        TOWED.split("[tow]")[0] + f'[ends]\nanchor = {anchor}\nfairlead = ["0 m", "-2 m"]\n'
    )
    with pytest.raises(cb.CaseError, match=message):
        cb.load_case(path)


# --------------------------------------------------------------------------- issue 9
# Bad input a new user hit (review newcomer-2026-12, sections 5-7): each gives one line
# naming the field and what is expected, and nothing is computed.


def _load_error(tmp_path, text) -> str:
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(cb.CaseError) as info:
        cb.load_case(path)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith(f"{path}: ")
    return message


def _with_current(table: str) -> str:
    return _mutate(TOWED, 'density = "1025 kg/m^3"', f'density = "1025 kg/m^3"\ncurrent = {table}')


@pytest.mark.parametrize(
    ("table", "says"),
    [
        # the reviewer's reproducer (b29): accepted, with a changed answer
        (
            '{ depth = ["0 m", "200 m", "100 m"], speed = ["0.5 m/s", "0.2 m/s", "0 m/s"] }',
            "the 'depth' levels must be in order, increasing or decreasing, without repeats "
            "(got [0, 200, 100] m)",
        ),
        (  # b31: a depth above the surface
            '{ depth = ["-50 m", "100 m", "300 m"], speed = ["0.5 m/s", "0.2 m/s", "0 m/s"] }',
            "'depth' is measured down from the surface and cannot be negative",
        ),
        (  # b30: the message dumped the dict
            '{ depth = ["0 m", "100 m"], speed = ["0.5 m/s", "0.2 m/s", "0 m/s"] }',
            "the 'depth' and 'speed' lists differ in length (2 levels, 3 speeds)",
        ),
        (
            "{ z = [0, -50, 10], speed = [0.5, 0.2, 0.1] }",
            "the 'z' levels must be in order",
        ),
        (
            '{ depth = ["0 m", "100 kg"], speed = ["0.5 m/s", "0.2 m/s"] }',
            "current table field 'depth[1]': expected a length",
        ),
        (
            '{ depth = ["0 m", "100 m"], sped = ["0.5 m/s", "0.2 m/s"] }',
            "current table field 'sped': unknown field",
        ),
    ],
    ids=["out-of-order", "negative-depth", "length-mismatch", "z-out-of-order", "unit", "typo"],
)
def test_bad_current_table_is_refused(tmp_path, table, says):
    message = _load_error(tmp_path, _with_current(table))
    assert "fluid.current: " in message
    assert says in message
    assert "{'depth'" not in message  # no dict dump


def test_current_table_in_either_order_is_the_same_stream(tmp_path):
    """A table listed from the seabed up is the same stream as from the surface down: the
    statics are identical (the table is sorted once; no tolerance needed)."""
    down = '{ depth = ["0 m", "100 m", "300 m"], speed = ["0.5 m/s", "0.2 m/s", "0 m/s"] }'
    up = '{ depth = ["300 m", "100 m", "0 m"], speed = ["0 m/s", "0.2 m/s", "0.5 m/s"] }'
    results = []
    for name, table in (("down", down), ("up", up)):
        path = tmp_path / f"{name}.toml"
        path.write_text(_with_current(table))
        results.append(cb.statics(cb.load_case(path)).summary())
    assert results[0] == results[1]


@pytest.mark.parametrize(
    ("old", "new", "says"),
    [
        # b50: weight in water 50 N/m > weight in air 26.49 N/m
        (
            'weight_in_water = "17.76 N/m"',
            'weight_in_water = "50 N/m"',
            "cable: weight_in_water (50 N/m) exceeds the weight in air (26.49 N/m",
        ),
        # the same through mass_per_length: 2.7 kg/m x 9.81 = 26.487 N/m
        (
            'weight_in_air = "26.49 N/m"',
            'mass_per_length = "2.7 kg/m"',
            None,
        ),
    ],
    ids=["weight-in-air", "mass-per-length"],
)
def test_weight_in_water_above_weight_in_air_is_refused(tmp_path, old, new, says):
    text = _mutate(TOWED, old, new)
    if says is None:  # mass given: 50 N/m in water against m g = 26.487 N/m in air
        text = _mutate(text, 'weight_in_water = "17.76 N/m"', 'weight_in_water = "50 N/m"')
        says = f"cable: weight_in_water (50 N/m) exceeds the weight in air ({2.7 * 9.81:.6g} N/m"
    message = _load_error(tmp_path, text)
    assert says in message
    assert "negative" in message


def test_weight_in_water_equal_to_weight_in_air_is_accepted():
    """No buoyancy (a cable in vacuum, or a measured weight with the buoyancy neglected)."""
    cable = cb.Cable(length=10.0, diameter=0.01, weight_in_air=5.0, weight_in_water=5.0)
    assert cable.properties(1.225, 9.81).weight_in_fluid == 5.0


@pytest.mark.parametrize(
    ("old", "new", "field", "says"),
    [
        ('length = "300 m"', "length = 1e300", "cable.length", "(magnitude up to 1e+06 m)"),
        ('speed = "0.566 m/s"', "speed = 1e300", "tow.speed", "(up to 1000 m/s)"),
        (
            'density = "1025 kg/m^3"',
            "density = 1e300",
            "fluid.density",
            "(magnitude up to 100000 kg/m^3)",
        ),
        ('diameter = "33.2 mm"', 'diameter = "1 km"', "cable.diameter", "(magnitude up to 10 m)"),
    ],
    ids=["length", "speed", "density", "diameter"],
)
def test_absurd_magnitudes_are_refused_with_the_plausible_range(tmp_path, old, new, field, says):
    """The reviewer's b32-b34: a length of 1e300 m ran (300-digit output) and a speed or
    density of 1e300 overflowed into a physical-sounding verdict."""
    message = _load_error(tmp_path, _mutate(TOWED, old, new))
    assert f"{field}: " in message
    assert "beyond the plausible range" in message
    assert says in message


def test_catenary_method_on_a_towed_case_is_refused(tmp_path):
    """b43: statics.method = "catenary" was silently replaced by shooting."""
    message = _load_error(tmp_path, TOWED + '\n[statics]\nmethod = "catenary"\n')
    assert (
        f"{tmp_path / 'bad.toml'}: statics.method: 'catenary' solves lines between two "
        "points ([ends]) only" in message
    )
    assert "towed" in message


TABLE_FORM = '{ profile = "table", time = ["0 s", "100 s"], speed = ["0.566 m/s", "1.0 m/s"] }'


@pytest.mark.parametrize(
    "speed",
    [
        '{ profile = "table", table = [["0 s", "0.566 m/s"], ["100 s", "1.0 m/s"]] }',
        '[["0 s", "0.566 m/s"], ["100 s", "1.0 m/s"]]',
        '{ profile = "table", time = ["0 s"], speed = ["0.566 m/s"] }',
    ],
    ids=["readme-pairs-in-table", "bare-pairs", "one-point"],
)
def test_speed_table_errors_show_the_right_form(tmp_path, speed):
    """t07/t11: the README's old `table = [[t, V]]` spelling failed with messages that did
    not show the form the code reads."""
    message = _load_error(tmp_path, _mutate(TOWED, 'speed = "0.566 m/s"', f"speed = {speed}"))
    assert "tow.speed: " in message
    assert TABLE_FORM in message


def test_the_form_shown_for_a_speed_table_is_valid(tmp_path):
    path = tmp_path / "table.toml"
    path.write_text(_mutate(TOWED, 'speed = "0.566 m/s"', f"speed = {TABLE_FORM}"))
    profile = cb.load_case(path).tow.speed_profile
    assert profile.speed(0.0) == pytest.approx(0.566) and profile.speed(100.0) == 1.0
