"""The statics solver on composite lines and in 3D (issue 10), against independent answers:
the uniform line a composite one must equal, the point loads of the attachments computed
here from the line record, the planar solve turned about z, and the free end's and the
seabed's own conditions.

The solver integrates to ``statics.rtol = 1e-11``. Two answers of the same physics by
different integrations (a line cut at a joint restarts its integrator there, a turned line
is integrated in 3D rather than in its plane) are compared to ``1e-10`` when the
integration is all that differs and ``1e-9`` when an end-condition solve of 2 or 3
unknowns is in between (its conditioning); the observed differences are below 3e-11.
"""

from __future__ import annotations

import copy
import itertools
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import cablebody as cb
from cablebody.line import body_force, line_of
from cablebody.loads import DRAG_LAWS
from test_line_statics_3d import load_density

RHO = 1025.0
TOW_CABLE = {
    "length": 300.0,
    "diameter": 0.0332,
    "weight_in_air": 26.49,
    "weight_in_water": 17.76,
    "axial_stiffness": 5e6,
    "drag": {"law": "normal-tangential", "normal": 1.649, "tangential": 0.01},
}
BODY = {"mass": 400.0, "volume": 0.1, "drag_coefficient": 1.0, "reference_area": 0.3}
MOORING = {
    "length": 250.0,
    "diameter": 0.1,
    "mass_per_length": 30.0,
    "axial_stiffness": 1e8,
    "drag": {"law": "breslin", "normal": 1.2},
}
KITE_LINE = {
    "length": 150.0,
    "diameter": 0.004,
    "mass_per_length": 0.012,
    "drag": {"law": "hoerner", "C_a0": 0.035, "K": 1.15},
}
KITE = {"mass": 1.2, "lift_coefficient": 0.9, "drag_coefficient": 0.15, "reference_area": 3.0}

#: A uniform cable in each configuration, planar and in 3D.
UNIFORM = {
    "towed free end": {"fluid": {"density": RHO}, "cable": TOW_CABLE, "tow": {"speed": 1.0}},
    "towed body, sheared": {
        "fluid": {"density": RHO, "current": {"depth": [0, 100, 300], "speed": [0.5, 0.2, 0]}},
        "cable": TOW_CABLE,
        "body": BODY,
        "tow": {"speed": 1.0},
    },
    "towed across a current": {
        "fluid": {"density": RHO, "current": {"speed": 0.5, "heading": 1.2}},
        "cable": TOW_CABLE,
        "tow": {"speed": 1.5, "heading": 0.3},
    },
    "tethered kite, 3D": {
        "fluid": {"density": 1.225, "current": {"speed": 8.0, "heading": 0.7}},
        "cable": KITE_LINE,
        "body": KITE,
        "tether": {"anchor": [10.0, 2.0, 5.0]},
    },
    "two-point on a seabed": {
        "fluid": {"density": RHO, "current": 0.7},
        "cable": MOORING,
        "ends": {"anchor": [-200.0, -80.0], "fairlead": [0.0, -2.0]},
        "seabed": {"friction": 0.4},
    },
    "two-point on a seabed, 3D": {
        "fluid": {"density": RHO, "current": {"speed": 0.7, "heading": 0.8}},
        "cable": MOORING,
        "ends": {"anchor": [-200.0, 30.0, -80.0], "fairlead": [0.0, 0.0, -2.0]},
        "seabed": {"friction": 0.4},
    },
}


def solve(data: dict):
    return cb.statics(cb.Case.model_validate(data))


def with_cable(data: dict, cable: dict) -> dict:
    data = copy.deepcopy(data)
    data["cable"] = cable
    return data


def assert_same_line(result, reference, tolerance: float, rotation=None, centre=(0, 0, 0)):
    """``result`` is ``reference`` (turned by ``rotation`` about the vertical through
    ``centre``) along the whole line: positions to ``tolerance`` of the length, tensions
    to it of the largest tension, tangents to it."""
    rotation = np.eye(3) if rotation is None else rotation
    length = reference.line.length
    s = np.linspace(0.0, length, 41)
    ours, theirs = result.shape(s), reference.shape(s)
    centre = np.asarray(centre, float)[:, None]
    moved = rotation @ (theirs[:3] - centre) + centre
    np.testing.assert_allclose(ours[:3], moved, rtol=0, atol=tolerance * length)
    np.testing.assert_allclose(ours[3], theirs[3], rtol=0, atol=tolerance * np.max(theirs[3]))
    np.testing.assert_allclose(ours[4:], rotation @ theirs[4:], rtol=0, atol=tolerance)


def turn(angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


# ----------------------------------------------------------------- the drag laws in 3D
#: A law of each name in the table, with coefficients that switch on every term.
LAWS = {
    "normal-tangential": {"normal": 1.2, "tangential": 0.01},
    "hoerner": {"C_a0": 0.035, "K": 1.15},
    "breslin": {"normal": 1.2, "tangential": 0.01},
}


@pytest.mark.parametrize("name", sorted(DRAG_LAWS))
def test_every_drag_law_is_odd_in_the_normal_flow(name):
    """The 3D statics passes the size of the normal flow ``|v_n|`` where the planar one
    passed it signed: the same law only if ``f_n`` is odd and ``f_t`` even in ``v_n``
    (docs/theory/statics.md 2.5). Exactly, for each law of the table, at any ``v_t``."""
    law = DRAG_LAWS[name](**LAWS[name])
    v_t = np.array([-1.3, -0.2, 0.0, 0.4, 2.0])[:, None] * np.ones(5)
    v_n = np.array([0.0, 0.1, 0.7, 1.5, 3.0])[None, :] * np.ones((5, 1))
    f_t, f_n = law.loads(RHO, 0.05, v_t, v_n)
    g_t, g_n = law.loads(RHO, 0.05, v_t, -v_n)
    np.testing.assert_array_equal(g_t, f_t)
    np.testing.assert_array_equal(g_n, -f_n)


# ----------------------------------------------------------------- composite = uniform
@pytest.mark.parametrize("name", UNIFORM)
def test_two_identical_sections_are_the_uniform_line(name):
    """The uniform cable cut into two sections of the same properties at 37 % of its
    length: the same line to 1e-10 (module docstring), and one joint, where the tension is
    continuous (to round-off: the state is carried across)."""
    data = UNIFORM[name]
    cable = data["cable"]
    lower = dict(cable, length=0.37 * cable["length"])
    upper = dict(cable, length=cable["length"] - lower["length"])
    uniform, composite = solve(data), solve(with_cable(data, {"sections": [lower, upper]}))
    assert_same_line(composite, uniform, 1e-10)
    (joint,) = composite.joints
    assert (joint.s, joint.kind, joint.name) == (lower["length"], "joint", "joint 0-1")
    assert joint.tension_below == joint.tension_above
    np.testing.assert_allclose(joint.position, uniform.shape(joint.s)[:3, 0], atol=1e-10 * 300)


@pytest.mark.parametrize("name", UNIFORM)
def test_attachments_without_load_change_nothing(name):
    """A clump weight as heavy as the water it displaces and a float whose buoyancy is its
    weight, neither with drag: the line of no attachments to 1e-10, and at each the
    tension below equals the tension above to round-off of the jump (1e-12)."""
    data = UNIFORM[name]
    length = data["cable"]["length"]
    density = data["fluid"]["density"]
    neutral = [
        {"kind": "mass", "at": 0.3 * length, "mass": 50.0, "volume": 50.0 / density},
        {"kind": "float", "at": 0.8 * length, "buoyancy": 200.0, "mass": 200.0 / 9.81},
    ]
    bare = solve(data)
    loaded = solve(with_cable(data, dict(data["cable"], attachments=neutral)))
    assert_same_line(loaded, bare, 1e-10)
    assert [j.kind for j in loaded.joints] == ["mass", "float"]
    for joint in loaded.joints:
        assert joint.tension_below == pytest.approx(joint.tension_above, rel=1e-12)


# ----------------------------------------------------------------- the jump at a load
JUMPS = {
    "two-point, clump and float in a cross current": {
        "fluid": {"density": RHO, "current": {"speed": 0.8, "heading": 2.0}},
        "cable": {
            "sections": [
                dict(MOORING, length=120.0),
                dict(MOORING, length=140.0, mass_per_length=12),
            ],
            "attachments": [
                {"kind": "mass", "at": 120.0, "mass": 900.0, "volume": 0.1, "drag_area": 0.6},
                {"kind": "float", "at": 200.0, "volume": 1.2, "mass": 200.0, "drag_area": 1.1},
            ],
        },
        "ends": {"anchor": [-180.0, 40.0, -90.0], "fairlead": [0.0, 0.0, -5.0]},
    },
    "depressor ahead of a towfish, across a current": {
        "fluid": {"density": RHO, "current": {"speed": 0.6, "heading": 1.0}},
        "cable": dict(
            TOW_CABLE,
            attachments=[
                {
                    "kind": "body",
                    "at": 60.0,
                    "name": "depressor",
                    "mass": 800.0,
                    "volume": 0.1,
                    "drag_coefficient": 0.9,
                    "reference_area": 0.4,
                    "lift_coefficient": -0.4,
                }
            ],
        ),
        "body": BODY,
        "tow": {"speed": 2.0, "heading": -0.4},
    },
}


# The two-point line sags below its anchor (an anchor on a pile): the geometry under test.
@pytest.mark.filterwarnings("ignore::cablebody.statics.BelowAnchorWarning")
@pytest.mark.parametrize("name", JUMPS)
def test_the_force_jumps_by_the_load_at_an_attachment(name):
    """``F(s+) - F(s-) = -P`` with ``P`` the attachment's force at rest in the relative
    stream where the line puts it (:meth:`PointLoad.force` with the record's stream, not
    the solver's): to 1e-10 of the forces (``F(s-)`` read 1e-12 of the length below, where
    ``F`` differs from its limit by less than that times its load per metre); the joint's
    tensions are those two forces' sizes."""
    result = solve(JUMPS[name])
    assert not result.planar
    line = line_of(result.case)
    for attachment in line.attachments:
        above = result.shape(attachment.at)[:, 0]
        below = result.shape(attachment.at - 1e-12 * line.length)[:, 0]
        force_above, force_below = above[3] * above[4:], below[3] * below[4:]
        load = attachment.force(line.density, line.gravity, line.stream.velocity(above[2]))
        scale = np.linalg.norm(force_above) + np.linalg.norm(force_below) + np.linalg.norm(load)
        np.testing.assert_allclose(force_above - force_below, -load, rtol=0, atol=1e-10 * scale)
        joint = next(j for j in result.joints if j.name == attachment.name)
        assert joint.tension_below == pytest.approx(below[3], rel=1e-10)
        assert joint.tension_above == pytest.approx(above[3], rel=1e-10)


# ----------------------------------------------------------------- 3D = planar, turned
@pytest.mark.parametrize("body", [None, BODY], ids=["free end", "towed body"])
@pytest.mark.parametrize("heading", [0.3, 2.0, -2.2])
def test_a_tow_at_a_heading_is_the_planar_tow_turned(body, heading):
    """Still water, the ship heading ``psi``: the planar tow along +x turned by ``psi``
    about the towing point (the loads depend on the relative stream only), to 1e-9."""
    planar = {"fluid": {"density": RHO}, "cable": TOW_CABLE, "tow": {"speed": 1.2}}
    planar["tow"]["point"] = [5.0, 3.0, -1.0]
    if body is not None:
        planar["body"] = body
    turned = copy.deepcopy(planar)
    turned["tow"]["heading"] = heading
    reference, result = solve(planar), solve(turned)
    assert reference.planar and not result.planar
    assert_same_line(result, reference, 1e-9, turn(heading), centre=(5.0, 3.0, -1.0))


def test_a_kite_in_a_turned_wind_is_the_planar_kite_turned():
    """The tethered kite in a wind at 0.7 rad: the kite in the wind along +x turned about
    the anchor, to 1e-9."""
    planar = copy.deepcopy(UNIFORM["tethered kite, 3D"])
    planar["fluid"]["current"] = 8.0
    reference, result = solve(planar), solve(UNIFORM["tethered kite, 3D"])
    assert not result.planar
    assert_same_line(result, reference, 1e-9, turn(0.7), centre=(10.0, 2.0, 5.0))


def test_a_turned_composite_mooring_is_the_planar_one_turned():
    """A chain-wire line on a seabed with friction, a clump at the joint and a float, in a
    current along its plane, turned about the fairlead by 2.3 rad with its current: the
    planar answer turned (3 unknowns against 2), to 1e-9; grounded length likewise."""
    planar = {
        "fluid": {"density": RHO, "current": 0.5},
        "cable": {
            "sections": [
                dict(MOORING, length=120.0, mass_per_length=80.0),
                dict(MOORING, length=160.0),
            ],
            "attachments": [
                {"kind": "mass", "at": 120.0, "mass": 1500.0, "volume": 0.2},
                {"kind": "float", "at": 230.0, "volume": 1.5, "mass": 300.0, "drag_area": 1.0},
            ],
        },
        "ends": {"anchor": [-240.0, 0.0, -90.0], "fairlead": [0.0, 0.0, -5.0]},
        "seabed": {"friction": 0.3},
    }
    heading = 2.3
    turned = copy.deepcopy(planar)
    turned["fluid"]["current"] = {"speed": 0.5, "heading": heading}
    turned["ends"]["anchor"] = list(turn(heading) @ np.array([-240.0, 0.0, -90.0]))
    reference, result = solve(planar), solve(turned)
    assert reference.planar and not result.planar and reference.length_on_seabed > 0
    assert_same_line(result, reference, 1e-9, turn(heading))
    assert result.length_on_seabed == pytest.approx(reference.length_on_seabed, abs=1e-9 * 280)
    for mine, theirs in zip(result.joints, reference.joints, strict=True):
        assert mine.tension_below == pytest.approx(theirs.tension_below, rel=1e-9)
        assert mine.tension_above == pytest.approx(theirs.tension_above, rel=1e-9)


def test_a_planar_tow_lies_in_the_plane_of_its_towing_point():
    """A tow along x from a towing point at y = 3 m: the whole line at y = 3 m exactly."""
    data = {"fluid": {"density": RHO}, "cable": TOW_CABLE, "tow": {"speed": 1.0}}
    data["tow"]["point"] = [0.0, 3.0, -2.0]
    result = solve(data)
    assert result.planar
    np.testing.assert_array_equal(result.y, 3.0)
    assert result.layback_y == 0.0


# ----------------------------------------------------------------- ends and seabed
def test_the_free_end_in_a_veering_current_is_critical():
    """A tow in a current veering by 90 degrees over 400 m of depth: at the free end the
    tangent lies in the vertical plane of the local relative stream and the normal load
    vanishes, ``(w' e_z - f)`` along ``t`` (the end carries no tension), to 1e-9 of w'."""
    data = {
        "fluid": {
            "density": RHO,
            "current": {"depth": [0.0, 400.0], "speed": [0.8, 0.8], "heading": [0.0, 1.5708]},
        },
        "cable": TOW_CABLE,
        "tow": {"speed": 1.0, "heading": 0.5},
    }
    result = solve(data)
    line = line_of(result.case)
    _, _, z, tension, *tangent = result.shape(0.0)[:, 0]
    tangent = np.array(tangent)
    assert tension == 0.0
    stream = line.stream.velocity(z)
    section = line.sections[0]
    v_t = float(stream @ tangent)
    normal = stream - v_t * tangent
    f_t, f_n = section.drag.loads(RHO, section.diameter, v_t, float(np.linalg.norm(normal)))
    load = np.array([0.0, 0.0, section.weight_in_fluid]) - (
        f_t * tangent + f_n * normal / np.linalg.norm(normal)
    )
    across = load - (load @ tangent) * tangent
    assert np.linalg.norm(across) < 1e-9 * section.weight_in_fluid
    plane_normal = np.array([-stream[1], stream[0], 0.0]) / math.hypot(*stream[:2])
    assert abs(tangent @ plane_normal) < 1e-9
    np.testing.assert_allclose(result.shape(300.0)[:3, 0], line.top, atol=1e-9 * 300)


def test_a_grounded_clump_lowers_the_tension_by_its_friction():
    """Still water, a clump on the grounded chain: across it the tension falls by
    ``mu W`` towards the anchor, and from the touchdown to the anchor by ``mu w'`` per
    metre (docs/theory/statics.md, 6.5), never below zero: to round-off (1e-12)."""
    friction, clump_weight, chain = 0.3, 2000.0, dict(MOORING, length=150.0, mass_per_length=60)
    data = {
        "fluid": {"density": RHO},
        "cable": {
            "sections": [chain, dict(MOORING, length=150.0)],
            "attachments": [{"kind": "mass", "at": 40.0, "weight": clump_weight, "name": "clump"}],
        },
        "ends": {"anchor": [-270.0, -90.0], "fairlead": [0.0, -5.0]},
        "seabed": {"friction": friction},
    }
    result = solve(data)
    line = line_of(result.case)
    grounded = result.length_on_seabed
    assert 40.0 < grounded < 150.0
    (joint,) = [j for j in result.joints if j.name == "clump"]
    touchdown = result.shape(grounded)[3, 0]
    w = line.sections[0].weight_in_fluid
    assert joint.tension_above == pytest.approx(
        touchdown - friction * w * (grounded - 40.0), rel=1e-12
    )
    assert joint.tension_below == pytest.approx(
        joint.tension_above - friction * clump_weight, rel=1e-12
    )
    anchor = max(joint.tension_below - friction * w * 40.0, 0.0)
    assert result.bottom_tension == pytest.approx(anchor, rel=1e-12, abs=1e-9)


@pytest.mark.parametrize(("at", "lifts"), [(20.0, False), (200.0, True)])
def test_a_float_never_rests_on_the_seabed(at, lifts):
    """A 300 m line that would lie 188 m on the seabed, a float of 1.5 kN on it: 200 m from
    the anchor, the line leaves the seabed below the float; 20 m from it, the float would
    need a second grounded part (the model has one, from the anchor), and the statics
    says so, naming the float."""
    data = {
        "fluid": {"density": RHO},
        "cable": dict(
            MOORING,
            length=300.0,
            attachments=[{"kind": "float", "at": at, "buoyancy": 1500.0, "name": "float"}],
        ),
        "ends": {"anchor": [-250.0, -90.0], "fairlead": [0.0, -5.0]},
        "seabed": {"friction": 0.2},
    }
    if lifts:
        result = solve(data)
        assert 0.0 < result.length_on_seabed < at
        return
    with pytest.raises(cb.statics.NoEquilibriumError, match=r"float at s = 20 m .* cannot rest"):
        solve(data)


def test_a_slack_tether_in_3d_says_where():
    """A balloon of net lift 5 N on 150 m of 0.012 kg/m line (17.7 N) in a wind at 1 rad
    that neither it nor the line feels (no drag): the line hangs straight up from where the
    tension is zero, ``L - 5 N / w'`` from the bottom (3D form; 1e-6 m, the event's
    location tolerance), and the statics says so with that arc length."""
    data = {
        "fluid": {"density": 1.225, "current": {"speed": 3.0, "heading": 1.0}},
        "cable": dict(KITE_LINE, drag={"law": "normal-tangential", "normal": 0.0}),
        "body": {"buoyancy": 5.0},
        "tether": {"anchor": [0.0, 0.0, 0.0]},
    }
    case = cb.Case.model_validate(data)
    assert not line_of(case).planar
    with pytest.raises(cb.statics.SlackCableError) as caught:
        cb.statics(case)
    weight = line_of(case).sections[0].weight_in_fluid
    assert caught.value.arc_length == pytest.approx(150.0 - 5.0 / weight, abs=1e-6)


# ----------------------------------------------------------------- random lines in 3D
def _load_per_length(result, s: float) -> np.ndarray:
    """``w' e_z - (1 + T/EA) f`` at ``s`` (N/m): tests/test_line_statics_3d.py's, from the
    case's current and the section's drag law at the result's tangent."""
    return load_density(result, np.array([s]))[:, 0]


def assert_balanced_3d(result, rtol: float = 1e-9):
    """Between breaks, ``F(b) - F(a)`` is the integral of the load per length (adaptive
    quadrature, ``scipy.integrate.quad_vec``, to 1e-13, split where the stream's shear jumps);
    at an attachment ``F(s+) - F(s-) = -P``; each to ``rtol`` of the forces and loads."""
    from scipy.integrate import quad_vec
    from scipy.optimize import brentq

    line = line_of(result.case)
    edges = [0.0, *map(float, line.breaks), line.length]
    for low, high in itertools.pairwise(edges):
        grid = np.linspace(low, high, 65)
        z = result.shape(grid)[2]
        kinks = [
            brentq(lambda s, lv=level: result.shape(s)[2, 0] - lv, grid[i], grid[i + 1])
            for level in line.stream.levels
            for i in np.nonzero(np.diff(np.sign(z - level)))[0]
        ]
        total, _ = quad_vec(
            lambda s: _load_per_length(result, s),
            low,
            high,
            epsabs=0.0,
            epsrel=1e-13,
            points=sorted(kinks) or None,
        )
        size = quad_vec(lambda s: np.linalg.norm(_load_per_length(result, s)), low, high)[0]
        top = result.shape(high - (1e-12 * line.length if high < line.length else 0.0))[:, 0]
        bottom = result.shape(low)[:, 0]
        top, bottom = top[3] * top[4:], bottom[3] * bottom[4:]
        scale = np.linalg.norm(top) + np.linalg.norm(bottom) + size
        np.testing.assert_allclose(top - bottom, total, rtol=0, atol=rtol * scale)
    for attachment in line.attachments:
        above = result.shape(attachment.at)[:, 0]
        below = result.shape(attachment.at - 1e-12 * line.length)[:, 0]
        load = attachment.force(line.density, line.gravity, line.stream.velocity(above[2]))
        jump = above[3] * above[4:] - below[3] * below[4:]
        scale = above[3] + below[3] + np.linalg.norm(load)
        np.testing.assert_allclose(jump, -load, rtol=0, atol=rtol * scale)


DEPRESSOR = {
    "kind": "body",
    "at": 80.0,
    "name": "depressor",
    "mass": 600.0,
    "volume": 0.08,
    "drag_coefficient": 0.9,
    "reference_area": 0.4,
    "lift_coefficient": -0.3,
}
PROPERTY = settings(max_examples=12, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@PROPERTY
@given(
    speed=st.floats(0.3, 3.0),
    heading=st.floats(-math.pi, math.pi),
    current=st.floats(0.0, 1.0),
    current_heading=st.floats(-math.pi, math.pi),
    veer=st.floats(-1.5, 1.5),
    body=st.booleans(),
    depressor=st.booleans(),
)
def test_random_tows_in_3d_are_in_equilibrium(
    speed, heading, current, current_heading, veer, body, depressor
):
    """Tows at any heading in a current veering with depth, with or without a towed body
    and a depressor part-way: the top at the towing point, a free end unloaded and a body
    held (F(0) = -F_body), every piece and attachment balanced to 1e-9 (or a StaticsError
    with a reason)."""
    data = {
        "fluid": {
            "density": RHO,
            "current": {
                "depth": [0.0, 400.0],
                "speed": [current, 0.5 * current],
                "heading": [current_heading, current_heading + veer],
            },
        },
        "cable": dict(TOW_CABLE, attachments=[DEPRESSOR] if depressor else []),
        "tow": {"speed": speed, "heading": heading, "point": [1.0, -2.0, 0.0]},
    }
    if body:
        data["body"] = BODY
    case = cb.Case.model_validate(data)
    try:
        result = cb.statics(case)
    except cb.StaticsError as error:
        assert str(error) and "\n" not in str(error)
        return
    line = line_of(case)
    np.testing.assert_allclose(result.shape(300.0)[:3, 0], line.top, atol=1e-9 * 300)
    bottom = result.shape(0.0)[:, 0]
    if body:
        held = body_force(line.end_body, RHO, 9.81, line.stream.velocity(bottom[2]))
        np.testing.assert_allclose(bottom[3] * bottom[4:], -held, atol=1e-9 * np.linalg.norm(held))
    else:
        assert bottom[3] == 0.0
    assert_balanced_3d(result)
