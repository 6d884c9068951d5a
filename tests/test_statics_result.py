"""The two-point statics result built from the closed form, without a dense profile.

``cb.statics`` of a line in still water takes its end values from the catenary's closed
form and checks the line on its closed-form extremes (``CatenarySolution.extreme_points``);
the samples along the line are computed only when read. Both must equal what the dense
profile says: the end values to round-off, the extremes to the profile's own sampling.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import cablebody as cb
from cablebody.statics.catenary import solve_catenary


def line(anchor, fairlead, length, weight, ea=None, seabed=None):
    cable = {
        "length": length,
        "diameter": 0.05,
        "weight_in_air": abs(weight) + 100.0,
        "weight_in_water": weight,
    }
    if ea is not None:
        cable["axial_stiffness"] = ea
    data = {
        "fluid": {"density": 1025.0, "gravity": 9.81},
        "cable": cable,
        "ends": {"anchor": anchor, "fairlead": fairlead},
    }
    if seabed is not None:
        data["seabed"] = {"friction": seabed}
    return cb.Case.model_validate(data)


LINES = st.tuples(
    st.floats(-400.0, 400.0).filter(lambda v: abs(v) > 1.0),  # span (either side: mirror)
    st.floats(-150.0, 150.0),  # height
    st.floats(1.01, 2.0),  # slack: length / chord
    st.sampled_from([800.0, -300.0, 50.0]),  # weight in water, N/m
    st.sampled_from([None, 1e7, 1e9]),  # EA, N
    st.sampled_from([None, 0.0, 0.5]),  # seabed friction
)


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(LINES)
def test_end_values_are_the_dense_profiles_ends(geometry):
    """Closed-form ends against the profile evaluated at s = 0 and L: position to 1e-9 of
    the length (the solve's residual is below 1e-12 of it), tension and angle to 1e-9."""
    span, height, slack, weight, ea, friction = geometry
    if friction is not None and (height <= 1.0 or weight <= 0):
        friction = None  # a seabed under the anchor needs a heavy line and a higher fairlead
    length = slack * float(np.hypot(span, height))
    case = line([-span, -200.0], [0.0, -200.0 + height], length, weight, ea, friction)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            result = cb.statics(case)
        except cb.StaticsError:
            return
    assert result.solver == "catenary" and result.samples is None
    dense = result.profile(np.array([0.0, length]))
    scale = np.array([length, length, max(result.top_tension, result.bottom_tension), 1.0])
    assert np.all(np.abs(result.ends - dense) <= 1e-9 * scale[:, None])
    # And the lazily built samples are the profile at the arc lengths.
    np.testing.assert_array_equal(
        np.vstack([result.x, result.z, result.tension, result.angle]),
        result.profile(result.arc_length),
    )


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(LINES)
def test_extremes_bound_the_dense_profile(geometry):
    """No height or tension of a 20001-point profile lies beyond the closed-form extremes
    (beyond round-off, 1e-9 of the scale), and each extreme is reached by the profile to
    its sampling error (1e-6 of the scale at 20001 points)."""
    span, height, slack, weight, ea, friction = geometry
    seabed = friction is not None and height > 1.0 and weight > 0
    chord = float(np.hypot(span, height))
    try:
        solution = solve_catenary(
            abs(span),
            height,
            slack * chord,
            weight,
            compliance=0.0 if ea is None else 1.0 / ea,
            seabed=seabed,
            friction=friction if seabed else 0.0,
        )
    except cb.StaticsError:
        return
    s = np.linspace(0.0, solution.length, 20001)
    _, z, tension, _ = solution.profile(s)
    _, z_ext, t_ext = np.array(solution.extreme_points()).T
    z_scale, t_scale = max(np.ptp(z), 1.0), max(tension.max(), 1.0)
    assert z_ext.min() <= z.min() + 1e-9 * z_scale and z_ext.max() >= z.max() - 1e-9 * z_scale
    assert t_ext.max() >= tension.max() - 1e-9 * t_scale
    assert z_ext.min() == pytest.approx(z.min(), abs=1e-6 * z_scale)
    assert z_ext.max() == pytest.approx(z.max(), abs=1e-6 * z_scale)
    assert t_ext.max() == pytest.approx(tension.max(), abs=1e-6 * t_scale)


def test_a_sagging_line_below_its_anchor_is_found_from_the_closed_form():
    """The vertex below the anchor (not an end) is what the below-anchor check reads: the
    warning's depth is the dense profile's lowest point."""
    from cablebody.statics.checks import BelowAnchorWarning

    case = line([-200.0, -100.0], [0.0, -10.0], 400.0, 500.0)
    with pytest.warns(BelowAnchorWarning) as caught:
        result = cb.statics(case)
    depth = -100.0 - float(result.profile(np.linspace(0, 400.0, 40001))[1].min())
    assert f"{depth:.3g} m below its anchor" in str(caught[0].message)
