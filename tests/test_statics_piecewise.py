"""Composite two-point lines in still water: the piecewise elastic catenary (the answer of
``method = "auto"``) against the shooting (``method = "shooting"``, the 3D integration of
the same line at a tight tolerance), two independent solutions of one equilibrium.

The shooting integrates the cable equations with scipy's error control at
``rtol = 1e-12`` and meets the fairlead to ``100 rtol`` of the length (its acceptance,
statics/two_point.py); its answers are compared to 1e-9 (forces to the fairlead tension,
positions to the line's length), three decades above its tolerance for the integration
error accumulated along the line, and far below any modelling difference (a load at the
wrong point or with the wrong sign moves the answer by percents). The piecewise catenary
itself meets the fairlead to 1e-12 of the length (its residual, checked).
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import cablebody as cb
from test_moorpy_composite import MOORINGS, PLACEMENTS, cablebody_result

TIGHT = 1e-12  # the shooting's rtol
RTOL = 1e-9  # three decades above it (module docstring)

#: The moorings of tests/test_moorpy_composite.py, and one whose grounded part goes slack
#: towards the anchor: 250 m of chain with friction 1.0 on the seabed, most of it grounded.
SLACK_ANCHOR = {
    "fluid": {"density": 1025.0},
    "cable": {
        "sections": [
            {"length": 250.0, "diameter": 0.09, "mass_per_length": 80.0, "friction": 1.0},
            {"length": 120.0, "diameter": 0.07, "mass_per_length": 40.0, "axial_stiffness": 6e8},
        ]
    },
    "ends": {"anchor": [-330.0, -100.0], "fairlead": [0.0, -10.0]},
    "seabed": {"friction": 0.3},
}


def both(case: cb.Case):
    """The piecewise catenary's answer and the shooting's."""
    return cb.statics(case), cb.statics(case, method="shooting", rtol=TIGHT)


def assert_same_equilibrium(exact, shot):
    line = exact.line
    scale = exact.top_tension
    s = np.linspace(0.0, line.length, 301)
    ours, theirs = exact.shape(s), shot.shape(s)
    np.testing.assert_allclose(ours[:3], theirs[:3], rtol=0, atol=RTOL * line.length)
    np.testing.assert_allclose(ours[3], theirs[3], rtol=0, atol=RTOL * scale)
    np.testing.assert_allclose(ours[4:], theirs[4:], rtol=0, atol=RTOL * 10)  # unit tangent
    assert exact.length_on_seabed == pytest.approx(shot.length_on_seabed, abs=RTOL * line.length)
    assert len(exact.joints) == len(shot.joints)
    for mine, other in zip(exact.joints, shot.joints, strict=True):
        assert (mine.s, mine.kind, mine.name) == (other.s, other.kind, other.name)
        np.testing.assert_allclose(mine.position, other.position, atol=RTOL * line.length)
        assert mine.tension_below == pytest.approx(other.tension_below, abs=RTOL * scale)
        assert mine.tension_above == pytest.approx(other.tension_above, abs=RTOL * scale)


@pytest.mark.parametrize("placement", PLACEMENTS)
@pytest.mark.parametrize("name", MOORINGS)
def test_piecewise_catenary_equals_the_shooting(name, placement):
    """Shape, tension, tangent, joints and grounded length of the two solutions agree to
    1e-9; the piecewise catenary is the ``auto`` answer and meets its fairlead to 1e-12 of
    the length."""
    exact = cablebody_result(name, placement)
    assert exact.solver == "catenary"
    assert exact.residual <= 1e-12 * exact.line.length
    shot = cb.statics(exact.case, method="shooting", rtol=TIGHT)
    assert shot.solver == "shooting"
    assert_same_equilibrium(exact, shot)


def test_grounded_part_goes_slack_towards_the_anchor():
    """With friction 1.0 the grounded chain's tension falls by ``mu w'`` per metre from the
    touchdown and reaches zero before the anchor: the anchor tension is 0, the slack part
    has no tension, and the shooting agrees."""
    case = cb.Case.model_validate(SLACK_ANCHOR)
    exact, shot = both(case)
    section = exact.line.sections[0]
    drop = section.friction * section.weight_in_fluid
    grounded = exact.length_on_seabed
    touchdown_tension = exact.shape(grounded)[3, 0]
    assert exact.bottom_tension == 0.0
    slack_from = grounded - touchdown_tension / drop
    assert 0.0 < slack_from < grounded
    s = np.linspace(0.0, grounded, 50)
    expected = np.maximum(touchdown_tension - drop * (grounded - s), 0.0)  # eq. (8.10)
    np.testing.assert_allclose(exact.shape(s)[3], expected, rtol=0, atol=1e-9 * touchdown_tension)
    assert_same_equilibrium(exact, shot)


def test_both_give_the_same_warnings():
    """The checks of the solved shape are made on the samples of either answer: a line
    hanging below its anchor (no [seabed]) warns alike."""
    data = {key: value for key, value in SLACK_ANCHOR.items() if key != "seabed"}
    data["ends"] = {"anchor": [-250.0, -100.0], "fairlead": [0.0, -10.0]}
    case = cb.Case.model_validate(data)
    caught = []
    for method in ("auto", "shooting"):
        with warnings.catch_warnings(record=True) as found:
            warnings.simplefilter("always")
            cb.statics(case, method=method)
        caught.append(sorted(type(w.message).__name__ for w in found))
    assert caught[0] == caught[1] == ["BelowAnchorWarning"]


@pytest.mark.parametrize("name", MOORINGS)
def test_shooting_stops_at_the_integrations_precision(name):
    """The shooting's root finder stops once the fairlead is met to the integration's
    own rtol: as many shots at rtol 1e-12 as at 1e-8, give or take two (it took 15-20 at
    1e-11 and 1e-12 against 7-9 at 1e-8 while it stepped on the integration's noise),
    and the answer is as accurate as the tolerance asks (1e-9 of the piecewise one)."""
    exact = cablebody_result(name, "heading_30")
    loose = cb.statics(exact.case, method="shooting", rtol=1e-8)
    tight = cb.statics(exact.case, method="shooting", rtol=TIGHT)
    assert tight.iterations <= loose.iterations + 2
    assert tight.top_tension == pytest.approx(exact.top_tension, rel=RTOL)
