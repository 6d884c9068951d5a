"""Properties over wide physical ranges, for every configuration: each answer is an
equilibrium, each failure a StaticsError with a reason; answers do not depend on the
integration tolerance beyond what it allows."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import cablebody as cb
from cablebody.statics.errors import StaticsError

from conftest import load_scale, net_force_on_cable

LAWS = st.sampled_from(
    [
        {"law": "normal-tangential", "normal": 1.5, "tangential": 0.01},
        {"law": "hoerner", "C_a0": 0.035, "K": 1.15},
        {"law": "breslin", "normal": 1.2},
    ]
)
PROPERTY = settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _check(result, case, end):
    assert np.all(np.isfinite(result.tension)) and np.min(result.tension) >= 0
    assert (result.x[end], result.z[end]) == pytest.approx(
        tuple(case.tow.point if case.tow else case.tether.anchor), abs=1e-8 * case.cable.length
    )
    assert np.max(np.abs(net_force_on_cable(result))) < 1e-8 * load_scale(result)


@PROPERTY
@given(
    length=st.floats(10.0, 3000.0),
    diameter=st.floats(0.005, 0.1),
    wet_fraction=st.floats(0.1, 0.9),
    speed=st.floats(0.05, 6.0),
    current=st.floats(-1.0, 1.0),
    law=LAWS,
    body_mass=st.one_of(st.none(), st.floats(1.0, 5000.0)),
    sheared=st.booleans(),
)
def test_towed_property(length, diameter, wet_fraction, speed, current, law, body_mass, sheared):
    mass = 1025.0 * np.pi * diameter**2 / 4 / (1 - wet_fraction)  # denser than water
    fluid = {"density": 1025.0, "current": current}
    if sheared:
        fluid["current"] = {"depth": [0.0, length / 3, length], "speed": [current, 0.0, -current]}
    data = {
        "fluid": fluid,
        "cable": {"length": length, "diameter": diameter, "mass_per_length": mass, "drag": law},
        "tow": {"speed": speed},
    }
    if body_mass is not None:
        data["body"] = {
            "mass": body_mass,
            "volume": 0.5 * body_mass / 1025.0,
            "drag_coefficient": 0.8,
            "reference_area": 0.3,
        }
    case = cb.Case.model_validate(data)
    try:
        result = cb.statics(case)
    except StaticsError as error:
        assert str(error)
        return
    _check(result, case, -1)


# A sheared wind table from z = 0 up: a heavy line may sag below it (the wind is then held).
@pytest.mark.filterwarnings("ignore::cablebody.statics.CurrentTableWarning")
@PROPERTY
@given(
    length=st.floats(5.0, 1000.0),
    wind=st.floats(2.0, 25.0),
    lift=st.floats(0.0, 1.5),
    buoyancy=st.floats(0.0, 500.0),
    law=LAWS,
    sheared=st.booleans(),
)
def test_tethered_property(length, wind, lift, buoyancy, law, sheared):
    fluid = {"density": 1.225, "current": wind}
    if sheared:
        fluid["current"] = {"z": [0.0, length / 2, 2 * length], "speed": [0.5 * wind, wind, wind]}
    case = cb.Case.model_validate(
        {
            "fluid": fluid,
            "cable": {"length": length, "diameter": 0.003, "mass_per_length": 0.006, "drag": law},
            "body": {
                "mass": 2.0,
                "buoyancy": buoyancy,
                "lift_coefficient": lift,
                "drag_coefficient": 0.2,
                "reference_area": 2.0,
            },
            "tether": {"anchor": [0.0, 0.0]},
        }
    )
    try:
        result = cb.statics(case)
    except StaticsError as error:
        assert str(error)
        return
    _check(result, case, 0)


CASES = {
    "towed-sheared-body": {
        "fluid": {"density": 1025.0, "current": {"depth": [0, 80, 300], "speed": [0.5, 0.1, 0]}},
        "cable": {
            "length": 300.0,
            "diameter": 0.0332,
            "weight_in_air": 26.49,
            "weight_in_water": 17.76,
            "axial_stiffness": 5e6,
            "drag": {"law": "normal-tangential", "normal": 1.649, "tangential": 0.01},
        },
        "body": {"mass": 400.0, "volume": 0.1, "drag_coefficient": 1.0, "reference_area": 0.3},
        "tow": {"speed": 1.0},
    },
    "tethered-kite-shear": {
        "fluid": {"density": 1.225, "current": {"z": [0, 100], "speed": [5.0, 12.0]}},
        "cable": {
            "length": 300.0,
            "diameter": 0.003,
            "mass_per_length": 0.006,
            "drag": {"law": "hoerner", "C_a0": 0.035, "K": 1.15},
        },
        "body": {
            "mass": 2.0,
            "lift_coefficient": 1.0,
            "drag_coefficient": 0.2,
            "reference_area": 2.0,
        },
        "tether": {},
    },
    "two-point-current-seabed": {
        "fluid": {"density": 1025.0, "current": 0.7},
        "cable": {
            "length": 250.0,
            "diameter": 0.1,
            "mass_per_length": 30.0,
            "axial_stiffness": 1e8,
            "drag": {"law": "breslin", "normal": 1.2},
        },
        "ends": {"anchor": [-200.0, -80.0], "fairlead": [0.0, -2.0]},
        "seabed": {"friction": 0.4},
    },
}


# The kite's wind table stops at 100 m, below the kite: the held wind is part of the case.
@pytest.mark.filterwarnings("ignore::cablebody.statics.CurrentTableWarning")
@pytest.mark.parametrize("name", CASES)
def test_answer_is_independent_of_the_tolerance(name):
    """rtol 1e-7 against the default 1e-11: the end values agree to 1e-6 (ten times the
    looser tolerance: errors accumulate over the steps)."""
    case = cb.Case.model_validate(CASES[name])
    fine = cb.statics(case)
    coarse = cb.statics(case.replace({"statics.rtol": 1e-7}))
    for key, value in fine.summary().items():
        if key != "configuration":
            assert coarse.summary()[key] == pytest.approx(value, rel=1e-6, abs=1e-6)


@pytest.mark.parametrize(
    ("length", "diameter", "wet_fraction", "speed", "current"),
    [
        # Stiff near the free end (light line, strong stream): explicit steps collapse.
        (2309.7457753743556, 0.005, 0.46564769637231096, 4.236386942136998, -0.6458568270903653),
        # LSODA alone crawls here (stiff/non-stiff switching); the explicit method does not.
        (10.0, 0.005, 0.5, 0.5, 0.5),
    ],
    ids=["stiff-free-end", "lsoda-crawl"],
)
def test_hard_towed_cases_found_by_hypothesis(length, diameter, wet_fraction, speed, current):
    """Regression: sheared-stream tows that once made the integration run away. They must
    give a balanced equilibrium (or a StaticsError), never hang."""
    mass = 1025.0 * np.pi * diameter**2 / 4 / (1 - wet_fraction)
    fluid = {
        "density": 1025.0,
        "current": {"depth": [0.0, length / 3, length], "speed": [current, 0.0, -current]},
    }
    case = cb.Case.model_validate(
        {
            "fluid": fluid,
            "cable": {
                "length": length,
                "diameter": diameter,
                "mass_per_length": mass,
                "drag": {"law": "breslin", "normal": 1.2},
            },
            "tow": {"speed": speed},
        }
    )
    _check(cb.statics(case), case, -1)
