"""The statics' warnings about answers outside the model (cablebody.statics.checks): each
reproducer of issue 9 warns once, in one line, with its numbers; the shipped cases do not.

Every expected number is computed here independently of the check: the sag of a catenary
below its anchor from the closed form, the strain from the top tension and EA, the depth
reached from the case's own end points.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest

import cablebody as cb
from cablebody.statics import (
    AboveSurfaceWarning,
    BelowAnchorWarning,
    CurrentTableWarning,
    LargeStrainWarning,
    SeabedWarning,
)
from cablebody.statics.catenary import solve_catenary
from cablebody.statics.checks import LARGE_STRAIN, Extremes, check_equilibrium

from conftest import CASE_FILES, EXAMPLES

CHECKS = (AboveSurfaceWarning, SeabedWarning, LargeStrainWarning, CurrentTableWarning)


def _only(record, category):
    found = [w for w in record if issubclass(w.category, category)]
    assert len(found) == 1, [str(w.message) for w in record]
    message = str(found[0].message)
    assert "\n" not in message
    return found[0], message


def _sag_below_anchor(span, height, length, weight, compliance):
    """Depth of a catenary's lowest point below its anchor, from the closed form (the point
    where V = 0: z = (H/w)(1 - sqrt(1 + (V0/H)^2)) - C V0^2 / (2 w), cablebody.statics.catenary)."""
    line = solve_catenary(span, height, length, weight, compliance=compliance)
    h, v0 = line.horizontal_tension, line.vertical_tension
    assert v0 < 0  # leaves the anchor downwards
    return (h / weight) * (math.sqrt(1 + (v0 / h) ** 2) - 1) + compliance * v0**2 / (2 * weight)


def test_line_below_its_anchor_without_seabed_warns_with_the_sag():
    """The reviewer's reproducer: buoy_catenary_mooring as it was (330 m, no [seabed])
    sagged 25.2 m below its anchor. The warning quotes the closed-form sag (3 digits)."""
    case = cb.load_case(EXAMPLES / "buoy_catenary_mooring.toml")
    old = case.model_copy(update={"seabed": None}).replace({"cable.length": "330 m"})
    props = old.cable.properties(old.fluid.density, old.fluid.gravity)
    sag = _sag_below_anchor(280.0, 98.0, 330.0, props.weight_in_fluid, props.compliance)
    assert sag == pytest.approx(25.2, abs=0.05)  # the review's figure
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        cb.statics(old)
    caught, message = _only(record, BelowAnchorWarning)
    assert f"{sag:.3g} m below its anchor" in message
    assert "[seabed]" in message
    assert caught.filename == __file__  # attributed to the caller's line, not cablebody's


def test_fairlead_below_the_anchor_names_the_fairlead():
    """With the fairlead the lower end, the sag is measured from it."""
    case = cb.Case(
        fluid={"density": 1025.0},
        cable={"length": 400.0, "diameter": 0.1, "mass_per_length": 30.0},
        ends={"anchor": [-300.0, -50.0], "fairlead": [0.0, -130.0]},
    )
    with pytest.warns(BelowAnchorWarning, match="below its fairlead"):
        cb.statics(case)


def test_line_below_a_declared_seabed_warns():
    """The solvers keep a line with [seabed] above it; the check itself is tested on a
    shape dipping 2 m under the seabed at the anchor's depth (-80 m)."""
    case = cb.load_case(EXAMPLES / "mooring_two_point_seabed.toml")
    s = np.linspace(0.0, case.cable.length, 5)
    z = np.array([-80.0, -82.0, -60.0, -30.0, -2.0])
    tension = np.full(5, 1e4)
    with pytest.warns(SeabedWarning, match=r"2 m below the seabed \(z = -80 m\)"):
        check_equilibrium(case, Extremes.of_samples(s, z, tension))


def test_large_strain_warns_with_the_strain():
    """The reviewer's reproducer: EA = 1e3 N on Hopland's HA cable (300 m stretched to
    939 m). The strain quoted is the top tension (the largest, at a free-end tow) over EA,
    to the 3 digits printed."""
    case = cb.load_case(EXAMPLES / "hopland_HA_0.566.toml").replace({"cable.axial_stiffness": 1e3})
    with pytest.warns(LargeStrainWarning) as record:
        result = cb.statics(case)
    _, message = _only(record, LargeStrainWarning)
    assert np.argmax(result.tension) == result.tension.size - 1  # a free-end tow: at the top
    strain = result.top_tension / 1e3
    assert strain > 3  # the review saw 300 m stretched to 939 m
    assert f"up to {strain:.3g}" in message
    assert f"s = {case.cable.length:.6g} m" in message  # at the top


def test_strain_below_the_limit_is_quiet():
    """Breslin's nylon line stretches 8.2 %, under LARGE_STRAIN (10 %)."""
    case = cb.load_case(EXAMPLES / "breslin_nylon_vertical.toml")
    with warnings.catch_warnings():
        warnings.simplefilter("error", LargeStrainWarning)
        result = cb.statics(case)
    assert 0.05 < result.top_tension / case.cable.axial_stiffness < LARGE_STRAIN


def test_current_table_shorter_than_the_line_warns_once():
    """The reviewer's e26: a current table that stops at 50 m for a line anchored at 200 m
    holds the last speed below 50 m; the warning names both depths."""
    case = cb.load_case(EXAMPLES / "mooring_depth_current.toml").replace(
        {"fluid.current": {"depth": ["0 m", "50 m"], "speed": ["1.0 m/s", "0.6 m/s"]}}
    )
    with warnings.catch_warnings(record=True) as record:
        warnings.simplefilter("always")
        cb.statics(case)
    _, message = _only(record, CurrentTableWarning)
    anchor_depth = -case.ends.anchor[1]
    assert f"depth {anchor_depth:.6g} m" in message
    assert "last depth (50 m)" in message
    assert "held at 0.6 m/s" in message


def test_wind_table_below_the_kite_warns_by_height():
    """A wind profile given by height 'z' up to 100 m, a kite flying higher: named in z."""
    case = cb.load_case(EXAMPLES / "kite_tethered.toml").replace(
        {"fluid.current": {"z": [0.0, 100.0], "speed": [5.0, 10.0]}}
    )
    with pytest.warns(CurrentTableWarning, match=r"above its current table's highest level"):
        result = cb.statics(case)
    assert result.z.max() > 100.0


@pytest.mark.parametrize(
    "path",
    CASE_FILES,
    ids=lambda p: p.stem,
)
def test_shipped_examples_raise_no_model_warning(path):
    """Every example (and so every embedded demo case, their copies) is inside the model:
    no line through the seabed or below its anchor, no large strain, no held current."""
    with warnings.catch_warnings():
        for category in CHECKS:
            warnings.simplefilter("error", category)
        cb.statics(cb.load_case(path))


def test_warning_classes_are_user_warnings():
    assert issubclass(BelowAnchorWarning, SeabedWarning)
    for category in CHECKS:
        assert issubclass(category, UserWarning)


def test_a_tether_below_its_ground_anchor_is_warned():
    """A kite whose line is 16 times heavier leaves the anchor downwards (bottom angle
    < 0), so the line passes below the ground: warned with the depth the shape shows;
    the case as given stays above its anchor and is not warned."""
    from cablebody.statics.checks import BelowAnchorWarning

    case = cb.load_case(EXAMPLES / "kite_tethered.toml")
    heavy = case.replace({"cable.mass_per_length": 16 * case.cable.mass_per_length})
    with pytest.warns(BelowAnchorWarning, match="tether hangs") as caught:
        result = cb.statics(heavy)
    assert result.bottom_angle < 0
    depth = case.tether.anchor[1] - float(result.z.min())
    assert f"{depth:.3g} m below its anchor" in str(caught[0].message)
    with warnings.catch_warnings():
        warnings.simplefilter("error", BelowAnchorWarning)
        cb.statics(case)
