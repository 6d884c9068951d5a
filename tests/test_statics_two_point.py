"""Two-point (moored / suspended) lines: integrated equations against the closed-form
catenary, in a current, on a seabed; symmetry; failures that say why."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

import cablebody as cb
from cablebody.statics.errors import StaticsError

from conftest import load_scale, net_force_on_cable

DRAG = {"law": "normal-tangential", "normal": 1.2, "tangential": 0.01}

# These lines have no [seabed] on purpose (anchors on piles, U-shapes): that they hang
# below their lower end is the geometry under test, not a finding
# (tests/test_statics_checks.py tests the warning itself).
pytestmark = pytest.mark.filterwarnings("ignore::cablebody.statics.BelowAnchorWarning")


def line(
    anchor,
    fairlead,
    length=250.0,
    ea=None,
    seabed=None,
    current=0.0,
    drag=None,
    mass=30.0,
    **statics,
):
    cable = {"length": length, "diameter": 0.1, "mass_per_length": mass}
    if ea is not None:
        cable["axial_stiffness"] = ea
    if drag is not None:
        cable["drag"] = drag
    data = {
        "fluid": {"density": 1025.0, "gravity": 9.81, "current": current},
        "cable": cable,
        "ends": {"anchor": anchor, "fairlead": fairlead},
        "statics": statics,
    }
    if seabed is not None:
        data["seabed"] = {"friction": seabed}
    return cb.Case.model_validate(data)


GEOMETRIES = {
    "suspended": dict(anchor=[-200.0, -80.0], fairlead=[0.0, -2.0]),
    "suspended-elastic": dict(anchor=[-200.0, -80.0], fairlead=[0.0, -2.0], ea=2e7),
    "u-shape": dict(anchor=[-100.0, -50.0], fairlead=[0.0, -40.0]),
    "mirrored": dict(anchor=[200.0, -80.0], fairlead=[0.0, -2.0], ea=2e7),
    "seabed-frictionless": dict(anchor=[-200.0, -80.0], fairlead=[0.0, -2.0], seabed=0.0),
    "seabed-friction-elastic": dict(
        anchor=[-220.0, -80.0], fairlead=[0.0, -2.0], seabed=0.3, ea=5e6
    ),
    "nearly-taut": dict(anchor=[-230.0, -80.0], fairlead=[0.0, -2.0], ea=1e9),
}


@pytest.mark.parametrize("name", GEOMETRIES)
def test_shooting_equals_closed_form_catenary(name):
    """Still water: the integrated equations reproduce the closed-form elastic catenary,
    shape and end forces, to 1e-8 relative (integration tolerance 1e-11)."""
    geometry = GEOMETRIES[name]
    exact = cb.statics(line(**geometry))
    shot = cb.statics(line(**geometry, method="shooting"))
    assert exact.solver == "catenary" and shot.solver == "shooting"
    scale_t = exact.top_tension
    assert np.allclose(shot.tension, exact.tension, rtol=0, atol=1e-8 * scale_t)
    assert np.allclose(shot.x, exact.x, rtol=0, atol=1e-8 * 250.0)
    assert np.allclose(shot.z, exact.z, rtol=0, atol=1e-8 * 250.0)
    assert np.allclose(shot.top_force, exact.top_force, rtol=0, atol=1e-8 * scale_t)
    assert np.allclose(shot.bottom_force, exact.bottom_force, rtol=0, atol=1e-8 * scale_t)
    assert shot.length_on_seabed == pytest.approx(exact.length_on_seabed, abs=1e-8 * 250.0)


@pytest.mark.parametrize("name", GEOMETRIES)
@pytest.mark.parametrize("current", [0.4, -0.8])
def test_line_in_current_is_balanced_and_meets_its_ends(name, current):
    """A current: the ends are where they must be (1e-9 L) and end forces plus integrated
    loads vanish to 1e-9 of the top tension."""
    case = line(**GEOMETRIES[name], current=current, drag=DRAG)
    result = cb.statics(case)
    assert (result.x[0], result.z[0]) == pytest.approx(tuple(case.ends.anchor), abs=1e-9 * 250)
    assert (result.x[-1], result.z[-1]) == pytest.approx(tuple(case.ends.fairlead), abs=1e-9 * 250)
    assert np.max(np.abs(net_force_on_cable(result))) < 1e-9 * load_scale(result)


def test_mirror_symmetry_with_current():
    """Reflecting the line and the current about x = 0 reflects the answer (1e-9)."""
    right = cb.statics(line([-200.0, -80.0], [0.0, -2.0], current=0.5, drag=DRAG, ea=2e7))
    left = cb.statics(line([200.0, -80.0], [0.0, -2.0], current=-0.5, drag=DRAG, ea=2e7))
    assert np.allclose(left.x, -right.x, atol=1e-9 * 250)
    assert np.allclose(left.z, right.z, atol=1e-9 * 250)
    assert np.allclose(left.tension, right.tension, rtol=1e-9)
    assert np.allclose(np.cos(left.angle), -np.cos(right.angle), atol=1e-9)


def test_current_effect_vanishes_quadratically():
    """Quadratic drag: the change of top tension from still water goes as U^2 (ratio 4
    when U doubles, to 2 %: the next term is O(U^4))."""
    base = cb.statics(line(**GEOMETRIES["suspended-elastic"], drag=DRAG)).top_tension
    changes = [
        cb.statics(line(**GEOMETRIES["suspended-elastic"], drag=DRAG, current=u)).top_tension - base
        for u in (0.02, 0.04)
    ]
    assert changes[1] / changes[0] == pytest.approx(4.0, rel=2e-2)


def test_depth_profile_current():
    """A sheared current (strong at the surface): balanced, ends met."""
    case = line(
        **GEOMETRIES["seabed-frictionless"],
        drag=DRAG,
        current={"depth": [0.0, 40.0, 80.0], "speed": [1.0, 0.4, 0.0]},
    )
    result = cb.statics(case)
    assert np.max(np.abs(net_force_on_cable(result))) < 1e-9 * load_scale(result)
    assert result.length_on_seabed > 0


@pytest.mark.parametrize(
    ("geometry", "message"),
    [
        (dict(anchor=[-300.0, -80.0], fairlead=[0.0, -2.0]), "shorter than the distance"),
        (dict(anchor=[-100.0, -2.0], fairlead=[0.0, -80.0], seabed=0.0), "must be above"),
    ],
)
def test_no_equilibrium_says_why(geometry, message):
    with pytest.raises(StaticsError, match=message):
        cb.statics(line(**geometry))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@example(span=179.0, height=3.515625, slack=2.009765625, current=1.263671875, seabed=False, ea=1e8)
@example(span=5.0, height=104.0, slack=1.001, current=-1.0, seabed=False, ea=None)
@example(span=5.0, height=27.0, slack=1.001, current=-1.0, seabed=False, ea=None)
@given(
    span=st.floats(5.0, 400.0),
    height=st.floats(-100.0, 150.0),
    slack=st.floats(1.001, 2.5),
    current=st.floats(-1.5, 1.5),
    seabed=st.booleans(),
    ea=st.sampled_from([None, 1e6, 1e8]),
)
def test_property_every_answer_is_an_equilibrium(span, height, slack, current, seabed, ea):
    """Over wide ranges: every returned equilibrium meets its ends and is balanced; every
    failure is a StaticsError with a reason, never a wrong answer."""
    if seabed and height <= 0:
        height = abs(height) + 1.0
    length = slack * float(np.hypot(span, height))
    # The fairlead 150 m down: the line stays below the free surface (height >= -100 m).
    case = line(
        [-span, -height - 150.0],
        [0.0, -150.0],
        length=length,
        ea=ea,
        seabed=0.2 if seabed else None,
        current=current,
        drag=DRAG,
    )
    try:
        result = cb.statics(case)
    except StaticsError as error:
        assert str(error)
        return
    assert (result.x[-1], result.z[-1]) == pytest.approx((0.0, -150.0), abs=1e-8 * length)
    assert np.min(result.tension) >= 0
    # 3e-8 of the loads: DOP853 at the default rtol = 1e-11 leaves up to 1.02e-8 on a line
    # found by hypothesis (span 179 m, slack 2.01, current 1.26 m/s, EA 1e8 N: the explicit
    # example above); the imbalance is not monotonic in rtol there (2e-9 at 1e-10, 1.7e-10
    # at 1e-12), so it is the integration's achieved accuracy, not a solver defect.
    assert np.max(np.abs(net_force_on_cable(result))) < 3e-8 * load_scale(result)


def test_continuation_halves_its_step_where_it_loses_the_branch():
    """A 400 m tow cable in a 4 knot current from its towed depth up to the ship (a leg
    of a bridle tow system): still water to the full stream in tenths loses the branch at
    70 %; halving the step there reaches it. The answer is an equilibrium (1e-9 of the
    load scale) that meets its ends, and the end a little nearer gives the same tension
    within the change of geometry (the solution is continuous: 5185 N vs 5188 N)."""
    cable = {
        "length": 400.0,
        "diameter": 0.0173,
        "mass_per_length": 0.95,
        "axial_stiffness": 1.5e7,
        "drag": {"law": "normal-tangential", "normal": 1.5, "tangential": 0.01},
    }
    fluid = {"density": 1025.0, "current": {"speed": "4 knot", "heading": "180 deg"}}
    tensions = []
    for end in ([-334.48, 0.0, -199.4], [-334.5, 0.0, -199.4]):
        case = cb.Case.model_validate(
            {"fluid": fluid, "cable": cable, "ends": {"anchor": end, "fairlead": [0.0, 0.0, 0.0]}}
        )
        result = cb.statics(case)
        assert np.max(np.abs(net_force_on_cable(result))) < 1e-9 * load_scale(result)
        np.testing.assert_allclose(result.shape([0.0])[:3, 0], end, atol=1e-6)
        tensions.append(result.top_tension)
    assert tensions[1] == pytest.approx(tensions[0], rel=2e-3)
