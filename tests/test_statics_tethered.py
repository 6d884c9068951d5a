"""Statics of tethered bodies: balloons and kites held by an anchored cable."""

from __future__ import annotations

import math

import numpy as np
import pytest

import cablebody as cb
from cablebody.statics import AboveSurfaceWarning
from cablebody.statics.errors import SlackCableError

from conftest import load_scale, net_force_on_cable


def tethered_case(body: dict, fluid: dict | None = None, drag=None, **cable) -> cb.Case:
    cable_data = {"length": 150.0, "diameter": 0.004, "mass_per_length": 0.012} | cable
    if drag is not None:
        cable_data["drag"] = drag
    return cb.Case.model_validate(
        {
            "fluid": fluid or {"density": 1.225},
            "cable": cable_data,
            "body": body,
            "tether": {"anchor": [10.0, 5.0]},
        }
    )


def test_balloon_in_still_air_hangs_vertically():
    """Buoyancy B, weight W, no wind: the tether is vertical and T(s) = B - W - w' (L - s)
    exactly (1e-12 relative)."""
    case = tethered_case({"buoyancy": 400.0, "mass": 10.0})
    result = cb.statics(case)
    props = case.cable.properties(1.225, 9.81)
    expected = 400.0 - 10.0 * 9.81 - props.weight_in_fluid * (150.0 - result.arc_length)
    assert np.allclose(result.tension, expected, rtol=1e-12)
    assert np.allclose(result.angle, math.pi / 2, atol=1e-12)
    assert result.x[0] == pytest.approx(10.0) and result.z[0] == pytest.approx(5.0)
    assert result.depth == pytest.approx(150.0, rel=1e-12)


def test_kite_on_a_dragless_line_is_a_catenary():
    """A kite (lift L, drag D, weight W) on a line without drag: T cos(phi) = D all along,
    T sin(phi) = L - W - w' (L_c - s) (closed form, 1e-9)."""
    kite = {"mass": 1.2, "lift_coefficient": 0.9, "drag_coefficient": 0.15, "reference_area": 3.0}
    case = tethered_case(
        kite, {"density": 1.225, "current": 8.0}, drag={"law": "normal-tangential", "normal": 0.0}
    )
    result = cb.statics(case)
    q = 0.5 * 1.225 * 8.0**2 * 3.0
    drag_force, lift = 0.15 * q, 0.9 * q
    w = case.cable.properties(1.225, 9.81).weight_in_fluid
    assert np.allclose(result.tension * np.cos(result.angle), drag_force, rtol=1e-9)
    vertical = lift - 1.2 * 9.81 - w * (150.0 - result.arc_length)
    assert np.allclose(result.tension * np.sin(result.angle), vertical, rtol=1e-9)


@pytest.mark.parametrize(
    "wind",
    [8.0, {"z": [0.0, 50.0, 200.0], "speed": [4.0, 8.0, 10.0]}],
    ids=["uniform", "shear"],
)
def test_kite_with_line_drag_is_balanced(wind):
    """Hoerner cross-flow drag on the line (DeLaurier's nylon): end forces plus integrated
    loads vanish (1e-9 of the top tension), the anchor is where it must be."""
    kite = {"mass": 1.2, "lift_coefficient": 0.9, "drag_coefficient": 0.15, "reference_area": 3.0}
    case = tethered_case(
        kite, {"density": 1.225, "current": wind}, drag={"law": "hoerner", "C_a0": 0.035, "K": 1.15}
    )
    result = cb.statics(case)
    assert np.max(np.abs(net_force_on_cable(result))) < 1e-9 * load_scale(result)
    assert (result.x[0], result.z[0]) == pytest.approx((10.0, 5.0), abs=1e-8)
    # The line sags under its weight: steeper at the kite than at the anchor.
    assert 0 < result.bottom_angle < result.top_angle < math.pi / 2


def test_sinking_body_cannot_be_tethered():
    case = tethered_case({"buoyancy": 10.0, "mass": 10.0})
    with pytest.raises(cb.StaticsError, match="do not exceed its weight"):
        cb.statics(case)


def test_balloon_too_weak_for_its_tether_is_slack():
    """Net lift 5 N cannot hold 150 m of 0.012 kg/m line (17.6 N): slack, with the place."""
    case = tethered_case({"buoyancy": 5.0 + 0.0})
    with pytest.raises(SlackCableError, match="tension falls to zero at s ="):
        cb.statics(case)


def test_a_buoy_above_the_surface_is_warned_about():
    """A tethered buoy in water whose line would rise above the free surface: modelled as
    submerged, and the statics says so (AboveSurfaceWarning); below it, no warning."""

    def buoy(anchor_z):
        return cb.Case.model_validate(
            {
                "fluid": {"density": 1025.0},
                "cable": {"length": 50.0, "diameter": 0.02, "mass_per_length": 0.5},
                "body": {"buoyancy": 2000.0, "mass": 50.0},
                "tether": {"anchor": [0.0, anchor_z]},
            }
        )

    with pytest.warns(AboveSurfaceWarning, match="above the free surface"):
        cb.statics(buoy(-40.0))
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("error", AboveSurfaceWarning)
        cb.statics(buoy(-60.0))
