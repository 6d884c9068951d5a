"""Statics of towed cables: published numbers, closed forms and force balance."""

from __future__ import annotations

import math

import numpy as np
import pytest

import cablebody as cb

from conftest import EXAMPLES, load_scale, net_force_on_cable


def towed_case(cable: dict, speed: float, drag: dict | None = None, **extra) -> cb.Case:
    data = {
        "fluid": {"density": 1025.0},
        "cable": {
            "length": cable["length_m"],
            "diameter": cable["diameter_m"],
            "weight_in_air": cable["weight_in_air_N_m"],
            "weight_in_water": cable["weight_in_sea_N_m"],
            "drag": drag
            or {"law": "normal-tangential", "normal": cable["normal_drag_coefficient"]},
        },
        "tow": {"speed": speed},
    }
    for key, value in extra.items():
        data[key] = value
    return cb.Case.model_validate(data)


def _stationary_states():
    import tomllib

    from conftest import DATA

    table = tomllib.loads((DATA / "vaz_patel_1995.toml").read_text())
    for m in table["manoeuvres"]:
        for when in ("initial", "final"):
            yield pytest.param(
                m["cable"],
                m[f"speed_{when}_m_s"],
                m[f"angle_{when}_rad"],
                m[f"top_tension_{when}_N"],
                id=f"{m['cable']}-{m['kind']}-{when}",
            )


@pytest.mark.parametrize(("cable", "speed", "angle", "tension"), list(_stationary_states()))
def test_vaz_patel_table_2(vaz_patel, cable, speed, angle, tension):
    """Vaz & Patel (1995) Table 2: stationary angle and top tension, within 0.2 %.

    Their numbers are printed to 3-4 digits (e.g. 0.470 rad, 1727 N): 0.2 % is above that
    rounding and well below any modelling difference.
    """
    result = cb.statics(towed_case(vaz_patel["cables"][cable], speed))
    assert result.top_angle == pytest.approx(angle, rel=2e-3)
    assert result.top_tension == pytest.approx(tension, rel=2e-3)


@pytest.mark.parametrize("speed", [0.2, 0.566, 1.235, 3.0])
def test_straight_cable_closed_form(vaz_patel, speed):
    """Quadratic normal drag, no tangential drag: the cable is straight at the angle of
    sin^2/cos = (H/V)^2 (Vaz & Patel eq. 13a) with T = w' s sin(theta).

    Tolerance 1e-9: ten times the integration tolerance (statics.rtol = 1e-11)."""
    data = vaz_patel["cables"]["HA"]
    result = cb.statics(towed_case(data, speed))
    ratio = (
        2
        * data["weight_in_sea_N_m"]
        / (1025.0 * data["normal_drag_coefficient"] * data["diameter_m"] * speed**2)
    )
    cos_theta = (-ratio + math.sqrt(ratio**2 + 4)) / 2
    theta = math.acos(cos_theta)
    assert np.allclose(result.angle, theta, rtol=1e-9, atol=0)
    expected = data["weight_in_sea_N_m"] * result.arc_length * math.sin(theta)
    assert np.allclose(result.tension, expected, rtol=1e-9, atol=1e-9 * expected[-1])
    assert result.layback == pytest.approx(data["length_m"] * cos_theta, rel=1e-9)
    assert result.depth == pytest.approx(data["length_m"] * math.sin(theta), rel=1e-9)


@pytest.mark.parametrize("tangential", [0.003, 0.01])
def test_tangential_drag_keeps_the_cable_straight(vaz_patel, tangential):
    """Tangential drag leaves the normal balance (and the angle) unchanged but adds
    1/2 rho C_f pi d (V cos theta)^2 per unit length to dT/ds; closed form to 1e-9."""
    data = vaz_patel["cables"]["LA"]
    speed = 1.286
    drag = {
        "law": "normal-tangential",
        "normal": data["normal_drag_coefficient"],
        "tangential": tangential,
    }
    result = cb.statics(towed_case(data, speed, drag))
    plain = cb.statics(towed_case(data, speed))
    theta = plain.top_angle
    assert result.top_angle == pytest.approx(theta, rel=1e-12)
    rate = (
        data["weight_in_sea_N_m"] * math.sin(theta)
        + 0.5 * 1025.0 * tangential * math.pi * data["diameter_m"] * (speed * math.cos(theta)) ** 2
    )
    assert result.top_tension == pytest.approx(rate * data["length_m"], rel=1e-9)


@pytest.mark.parametrize(
    "drag",
    [
        {"law": "normal-tangential", "normal": 1.6, "tangential": 0.01},
        {"law": "hoerner", "C_a0": 0.035, "K": 1.15},
        {"law": "breslin", "normal": 1.6},
    ],
    ids=["normal-tangential", "hoerner", "breslin"],
)
@pytest.mark.parametrize("current", [0.0, 0.3, -0.4])
def test_free_end_is_at_the_critical_angle(vaz_patel, drag, current):
    """At the free end the tension is zero, so the normal load must vanish there: the
    angle satisfies w' cos(phi) = f_n(phi) for the law (to 1e-10 of w')."""
    data = vaz_patel["cables"]["HA"]
    case = towed_case(data, 1.0, drag, fluid={"density": 1025.0, "current": current})
    result = cb.statics(case)
    phi = result.bottom_angle
    w = current - 1.0
    _, f_n = case.cable.drag.loads(
        1025.0, data["diameter_m"], w * math.cos(phi), -w * math.sin(phi)
    )
    assert data["weight_in_sea_N_m"] * math.cos(phi) - f_n == pytest.approx(
        0.0, abs=1e-10 * data["weight_in_sea_N_m"]
    )
    assert result.bottom_tension == 0.0
    assert 0 < result.top_angle < math.pi / 2


def body_on_dragless_cable(w_wet, length, drag_force, body_weight) -> cb.Case:
    """A towed body (weight, fixed drag) on a cable without drag: a catenary."""
    return cb.Case.model_validate(
        {
            "fluid": {"density": 1025.0},
            "cable": {
                "length": length,
                "diameter": 0.03,
                "weight_in_air": 30.0,
                "weight_in_water": w_wet,
                "drag": {"law": "normal-tangential", "normal": 0.0},
            },
            "body": {"weight": body_weight, "drag": drag_force},
            "tow": {"speed": 2.0},
        }
    )


def test_towed_body_without_cable_drag_is_a_catenary():
    """No drag on the cable, a body with drag D and weight W below: the cable is a
    catenary with horizontal tension D and vertical tension W + w' s (closed form, 1e-9)."""
    w_wet, length, drag_force, body_weight = 20.0, 400.0, 3000.0, 5000.0
    case = body_on_dragless_cable(w_wet, length, drag_force, body_weight)
    result = cb.statics(case)
    horizontal = result.tension * np.cos(result.angle)
    vertical = result.tension * np.sin(result.angle)
    assert np.allclose(horizontal, drag_force, rtol=1e-9)
    assert np.allclose(vertical, body_weight + w_wet * result.arc_length, rtol=1e-9)
    a = drag_force / w_wet
    x_expected = a * (
        np.arcsinh((body_weight + w_wet * length) / drag_force)
        - np.arcsinh(body_weight / drag_force)
    )
    assert result.layback == pytest.approx(x_expected, rel=1e-9)


@pytest.mark.parametrize(
    "fluid",
    [
        {"density": 1025.0, "current": 0.25},
        {"density": 1025.0, "current": {"depth": [0.0, 100.0, 300.0], "speed": [0.5, 0.2, 0.0]}},
    ],
    ids=["uniform", "profile"],
)
@pytest.mark.parametrize(
    "body",
    [None, {"mass": 800.0, "volume": 0.3, "drag_coefficient": 0.8, "reference_area": 0.5}],
    ids=["free", "body"],
)
def test_towed_force_balance(vaz_patel, fluid, body):
    """End forces plus integrated weight and drag on the whole cable vanish to 1e-9 of
    the top tension (loads recomputed from the law, adaptive quadrature)."""
    extra = {"fluid": fluid}
    if body is not None:
        extra["body"] = body
    case = towed_case(vaz_patel["cables"]["HA"], 1.0, **extra)
    result = cb.statics(case)
    assert np.max(np.abs(net_force_on_cable(result))) < 1e-9 * load_scale(result)
    assert result.z[-1] == pytest.approx(0.0, abs=1e-9 * case.cable.length)
    assert result.x[-1] == pytest.approx(0.0, abs=1e-9 * case.cable.length)


def test_depth_profile_result_is_independent_of_tolerance(vaz_patel):
    """Halving the digits of the tolerance moves the answer by no more than it allows."""
    fluid = {"density": 1025.0, "current": {"depth": [0.0, 50.0, 300.0], "speed": [0.6, 0.1, -0.1]}}
    case = towed_case(vaz_patel["cables"]["LA"], 1.0, fluid=fluid)
    fine = cb.statics(case)
    coarse = cb.statics(case.replace({"statics.rtol": 1e-6}))
    assert coarse.top_tension == pytest.approx(fine.top_tension, rel=1e-5)
    assert coarse.layback == pytest.approx(fine.layback, rel=1e-5)


def test_extensible_towed_cable_tends_to_the_inextensible_one(vaz_patel):
    """Drag acts on the stretched length, so an elastic towed cable bows slightly; the
    change from the inextensible answer is first order in 1/EA (ratio 2 +- 1 % when EA
    doubles), and the elastic answer is balanced like any other (1e-9)."""
    data = vaz_patel["cables"]["HA"]
    stiff = towed_case(data, 1.235)
    r0 = cb.statics(stiff)
    changes = []
    for ea in (2e6, 4e6):
        elastic = stiff.replace({"cable.axial_stiffness": ea})
        r1 = cb.statics(elastic)
        assert np.max(np.abs(net_force_on_cable(r1))) < 1e-9 * load_scale(r1)
        changes.append(r1.top_tension - r0.top_tension)
    assert changes[0] / changes[1] == pytest.approx(2.0, rel=1e-2)


@pytest.mark.parametrize("n", [1, 3, 8])
def test_segments_of_a_straight_cable(vaz_patel, n):
    """Straight cable, linear tension: each segment's mean angle is theta, its mean tension
    the tension at its middle, its gradient w' sin(theta) (closed form, 1e-9)."""
    data = vaz_patel["cables"]["LA"]
    result = cb.statics(towed_case(data, 0.463))
    segments = result.segments(n)
    theta, rate = result.top_angle, data["weight_in_sea_N_m"] * math.sin(result.top_angle)
    assert len(segments) == n
    assert segments.length == pytest.approx(np.full(n, data["length_m"] / n))
    assert segments.mean_angle == pytest.approx(np.full(n, theta), rel=1e-9)
    middle = segments.start + segments.length / 2
    assert segments.mean_tension == pytest.approx(rate * middle, rel=1e-9)
    assert segments.tension_gradient == pytest.approx(np.full(n, rate), rel=1e-9)


def test_segments_of_a_curved_cable_converge_to_its_integrals():
    """A catenary-shaped towed cable (body, no cable drag): the segments' mean tension
    and angle are the arc-length integrals of the closed form (1e-9)."""
    w, length, drag_force, weight = 20.0, 400.0, 3000.0, 5000.0
    case = body_on_dragless_cable(w, length, drag_force, weight)
    segments = cb.statics(case).segments(4)
    from scipy.integrate import quad

    def tension(s):
        return math.hypot(drag_force, weight + w * s)

    def angle(s):
        return math.atan2(weight + w * s, drag_force)

    for k in range(4):
        a, b = segments.start[k], segments.start[k] + segments.length[k]
        assert segments.mean_tension[k] == pytest.approx(quad(tension, a, b)[0] / (b - a), rel=1e-9)
        assert segments.mean_angle[k] == pytest.approx(quad(angle, a, b)[0] / (b - a), rel=1e-9)


@pytest.mark.parametrize("stream", [1e150, 1e300])
def test_unresolvable_free_end_is_a_numerical_error_not_physics(stream):
    """The reviewer's b33/b34 (speed or density 1e300): the critical angle rounds to 0, the
    tension rate w' sin(phi_c) to 0, and this was reported as a slack cable ("the stream
    pushes the cable down its length", with no tangential drag at all). Such inputs are now
    refused at the edge (tests/test_case.py); the guard behind it says NumericalError."""
    import dataclasses

    from cablebody.errors import NumericalError
    from cablebody.statics import shooting

    case = cb.load_case(EXAMPLES / "hopland_HA_0.566.toml")
    equations = dataclasses.replace(
        shooting.cable_equations(case, frame_speed=0.566), stream=lambda z: -stream
    )
    with pytest.raises(NumericalError, match="below floating-point resolution"):
        shooting._free_end_start(equations, 0.0, case.cable.length)
