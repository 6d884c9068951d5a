"""Every case file in examples/ runs through ``cablebody statics --json`` to a finite,
balanced answer.

"Balanced" is checked three ways, none of them the solver's own bookkeeping: the end
condition of the configuration (free end unloaded, body forces carried, end positions
reached), the force balance of the whole line in three dimensions (``net_force_on_line``:
end forces, plus the weight and the drag re-integrated along the returned shape from each
section's own law, plus every attachment's load), and for Hopland's cables Vaz & Patel's
closed form for a straight towed cable. The composite and three-dimensional examples are
also checked at each joint and attachment (the jump in the line's force is the
attachment's load) and against what their files say to expect, with the physics that
decides it (per-section seabed friction, a lazy wave's hog and sag bends, a two-body
tow's trail, a cross-current tow out of the track's plane).
"""

from __future__ import annotations

import functools
import itertools
import json
import math
import re

import numpy as np
import pytest
from scipy.integrate import quad_vec
from scipy.optimize import brentq
from typer.testing import CliRunner

import cablebody as cb
from cablebody.case import xyz
from cablebody.cli import app
from cablebody.io.statics import statics_summary
from cablebody.line import body_force

from conftest import CASE_FILES, EXAMPLES

# Sweep files (examples/sweep_*.toml) are not cases: tests/test_sweep.py checks them.
EXAMPLE_FILES = CASE_FILES
# The stationary Hopland cases (the manoeuvres, hopland_*_{linear,parabolic}.toml, are
# checked by tests/test_transient_validation.py; here only their statics runs).
HOPLAND_FILES = [p for p in EXAMPLE_FILES if re.fullmatch(r"hopland_(LA|HA)_[0-9.]+\.toml", p.name)]
#: The examples of the line model (issue 10): composite lines, attachments, 3D.
LINE_EXAMPLES = [
    "chain_polyester_chain_mooring",
    "lazy_wave_floats",
    "depressor_towfish",
    "cross_current_tow",
]
REQUIRED = [
    "hopland_LA_0.463",
    "hopland_LA_1.286",
    "hopland_LA_1.235",
    "hopland_HA_0.566",
    "hopland_HA_1.235",
    "hopland_HA_1.286",
    "hopland_HA_0.514",
    "mooring_two_point_seabed",
    *LINE_EXAMPLES,
]

runner = CliRunner()


def cli_json(path) -> dict:
    result = runner.invoke(app, ["statics", str(path), "--json"])
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


@functools.cache
def solve(name: str):
    """The statics of ``examples/<name>.toml``, solved once for the whole module."""
    return cb.statics(cb.load_case(EXAMPLES / f"{name}.toml"))


@pytest.fixture(scope="module", params=EXAMPLE_FILES, ids=[p.stem for p in EXAMPLE_FILES])
def solved(request):
    """(case, JSON printed by the CLI, the same case solved from Python)."""
    result = solve(request.param.stem)
    return result.case, cli_json(request.param), result


@pytest.fixture(scope="module", params=LINE_EXAMPLES)
def line_example(request):
    """(name, the statics of a line-model example)."""
    return request.param, solve(request.param)


# ----------------------------------------------------------------------------- helpers
def position(result, s) -> np.ndarray:
    """``(x, y, z)`` at arc length ``s``, m."""
    return result.shape(s)[:3, 0]


def force(result, s) -> np.ndarray:
    """``F = T t`` at arc length ``s`` (just above a joint), N: the pull of the line above
    on the line below."""
    row = result.shape(s)[:, 0]
    return row[3] * row[4:7]


#: How far below a joint the force "just below" it is read, relative to the line's length:
#: the force changes by at most (w' + drag) per metre, so the value read is within 1e-8 m
#: of load per metre of the limit, far inside the 1e-7 tolerance of the jump tests.
_BELOW = 1e-11


def force_below(result, s) -> np.ndarray:
    return force(result, s - _BELOW * result.line.length)


def height_above(s: float, result, level: float) -> float:
    return position(result, s)[2] - level


def level_crossings(result, start: float) -> list[float]:
    """Arc lengths above ``start`` where the line crosses a level of its current table
    (where the stream's shear jumps, so the load has a kink)."""
    found = []
    s, z = result.arc_length, result.z
    for level in result.line.stream.levels:
        for i in np.nonzero(np.diff(np.sign(z - level)))[0]:
            crossing = brentq(height_above, s[i], s[i + 1], args=(result, level), xtol=1e-12)
            if crossing > start:
                found.append(crossing)
    return found


def line_load(result, s: float) -> np.ndarray:
    """Weight and fluid load per unit unstretched length at ``s``, N/m (3-vector).

    The normal load lies along the normal part of the relative stream (an isotropic
    cylinder), with the magnitude the section's own drag law gives; drag acts on the
    stretched length ``(1 + T/EA) ds``, the weight on ``ds`` (docs/theory/statics.md).
    """
    line = result.line
    section = line.section_at(s)
    _, _, z, tension, *tangent = result.shape(s)[:, 0]
    tangent = np.array(tangent)
    total = np.array([0.0, 0.0, -section.weight_in_fluid])
    if section.drag is None:
        return total
    stream = line.stream.velocity(z)
    v_t = float(stream @ tangent)
    normal = stream - v_t * tangent
    v_n = float(np.linalg.norm(normal))
    f_t, f_n = section.drag.loads(line.density, section.diameter, v_t, v_n)
    fluid = f_t * tangent + (f_n / v_n * normal if v_n > 0 else 0.0)
    return total + (1.0 + tension * section.compliance) * fluid


def attachment_load(result, attachment) -> np.ndarray:
    """The external load on an attachment at rest where the result puts it, N."""
    line = result.line
    where = position(result, attachment.at)
    return attachment.force(line.density, line.gravity, line.stream.velocity(where[2]))


def net_force_on_line(result) -> np.ndarray:
    """Net external force on the whole suspended line, N (3-vector): zero in equilibrium.

    The pull of the top support, ``T(L) t(L)``, and of the bottom support or body,
    ``-T t`` at the bottom (at the touchdown for a line resting on the seabed: from there
    down the seabed carries it), plus the loads per unit length integrated by adaptive
    quadrature along the returned shape, split at every joint, attachment and current
    level, plus each attachment's load.
    """
    line = result.line
    start = result.length_on_seabed
    inside = [*line.breaks, *level_crossings(result, start)]
    edges = sorted({start, line.length, *(p for p in inside if start < p < line.length)})
    # An absolute floor far below the 1e-9 asked of the balance, for a weightless line in
    # still water (whose load vanishes, so that no relative accuracy can be met).
    floor = 1e-14 * load_scale(result)
    integrated = sum(
        quad_vec(lambda s: line_load(result, s), lower, upper, epsabs=floor, epsrel=1e-12)[0]
        for lower, upper in itertools.pairwise(edges)
    )
    attached = sum(
        (attachment_load(result, a) for a in line.attachments if a.at > start), np.zeros(3)
    )
    return integrated + attached + force(result, line.length) - force(result, start)


def load_scale(result) -> float:
    """The size of the forces the line balances, N: its end tensions, its weight and its
    attachments' loads (a balance residual is relative to this)."""
    line = result.line
    weights = sum(abs(section.weight_in_fluid) * section.length for section in line.sections)
    attached = sum(abs(a.net_weight) for a in line.attachments)
    return max(result.top_tension, result.bottom_tension, weights + attached)


def _finite_numbers(value) -> bool:
    if isinstance(value, dict):
        return all(_finite_numbers(item) for item in value.values())
    if isinstance(value, list):
        return all(_finite_numbers(item) for item in value)
    return isinstance(value, str) or math.isfinite(value)


# ----------------------------------------------------------------------------- every example
@pytest.mark.parametrize("name", REQUIRED)
def test_required_example_exists(name):
    assert (EXAMPLES / f"{name}.toml").is_file()


def test_json_is_finite_and_the_python_answer(solved):
    case, data, result = solved
    assert data == json.loads(json.dumps(statics_summary(result)))
    assert data["configuration"] == case.configuration.value
    assert _finite_numbers(data)
    assert data["top_tension"] > 0 and data["bottom_tension"] >= 0
    assert all(abs(data[key]) <= math.pi for key in ("top_angle", "bottom_angle"))


def test_whole_line_is_in_balance(solved):
    """1e-9 of the loads: the solver integrates to rtol 1e-11, and the quadrature of the
    loads along its dense output is good to about 1e-12."""
    _, _, result = solved
    assert np.max(np.abs(net_force_on_line(result))) < 1e-9 * load_scale(result)


def test_end_conditions_hold(solved):
    """Each configuration's end condition, from the returned shape (1e-9: the solver's
    acceptance of its end conditions, with margin for the dense output)."""
    case, data, result = solved
    line = result.line
    length = line.length
    bottom, top = result.shape([0.0, length]).T
    scale = max(data["top_tension"], 1.0)
    if case.tow is not None:
        np.testing.assert_allclose(top[:3], xyz(case.tow.point), rtol=0, atol=1e-9 * length)
        if case.body is None:  # a free end carries no tension
            assert data["bottom_tension"] == pytest.approx(0.0, abs=1e-9 * scale)
        else:  # the cable holds the body against its drag and weight in water
            stream = line.stream.velocity(bottom[2])
            body = body_force(case.body, line.density, line.gravity, stream)
            np.testing.assert_allclose(bottom[3] * bottom[4:], -body, rtol=0, atol=1e-9 * scale)
    elif case.tether is not None:  # the body pulls the top end with its lift, drag, buoyancy
        np.testing.assert_allclose(bottom[:3], xyz(case.tether.anchor), rtol=0, atol=1e-9 * length)
        stream = line.stream.velocity(top[2])
        body = body_force(case.body, line.density, line.gravity, stream)
        np.testing.assert_allclose(top[3] * top[4:], body, rtol=0, atol=1e-9 * scale)
    else:  # both ends where the case puts them
        np.testing.assert_allclose(bottom[:3], xyz(case.ends.anchor), rtol=0, atol=1e-8 * length)
        np.testing.assert_allclose(top[:3], xyz(case.ends.fairlead), rtol=0, atol=1e-8 * length)
        assert data["layback"] == pytest.approx(top[0] - bottom[0], abs=1e-8 * length)
        assert data["depth"] == pytest.approx(top[2] - bottom[2], abs=1e-8 * length)


# ----------------------------------------------------------------------------- Hopland
def critical_angle(case: cb.Case) -> float:
    """Vaz & Patel's straight towed cable: sin^2(theta)/cos(theta) = (H/V)^2, with
    H = sqrt(2 w'/(rho C_D d)); as a quadratic in cos(theta), c^2 + r c - 1 = 0."""
    props = case.cable.properties(case.fluid.density, case.fluid.gravity)
    hydrodynamic_constant = math.sqrt(
        2 * props.weight_in_fluid / (case.fluid.density * case.cable.drag.normal * props.diameter)
    )
    ratio = (hydrodynamic_constant / case.tow.initial_speed) ** 2
    return math.acos((-ratio + math.sqrt(ratio**2 + 4)) / 2)


@pytest.mark.parametrize("path", HOPLAND_FILES, ids=[p.stem for p in HOPLAND_FILES])
def test_hopland_top_tension_is_the_straight_cable_formula(path):
    """Top tension L w' sin(theta) and the angle theta everywhere (Vaz & Patel).

    With no tangential drag and an inextensible cable this straight line is the exact
    equilibrium, so the solver must give it to its own accuracy (1e-9), far inside the
    0.2 % asked of the published numbers.
    """
    case = cb.load_case(path)
    assert case.cable.drag.tangential == 0 and case.cable.axial_stiffness is None
    theta = critical_angle(case)
    props = case.cable.properties(case.fluid.density, case.fluid.gravity)
    data = cli_json(path)
    expected = case.cable.length * props.weight_in_fluid * math.sin(theta)
    assert data["top_tension"] == pytest.approx(expected, rel=1e-9)
    assert data["top_angle"] == pytest.approx(theta, rel=1e-9)
    assert data["bottom_angle"] == pytest.approx(theta, rel=1e-9)


@pytest.mark.parametrize("path", HOPLAND_FILES, ids=[p.stem for p in HOPLAND_FILES])
def test_hopland_matches_vaz_patel_table_2(path, vaz_patel):
    """The published stationary angle and top tension (Table 2), within 0.2 %."""
    cable, speed = re.fullmatch(r"hopland_(LA|HA)_([0-9.]+)\.toml", path.name).groups()
    assert cb.load_case(path).tow.speed == float(speed)
    published = [
        (m[f"angle_{state}_rad"], m[f"top_tension_{state}_N"])
        for m in vaz_patel["manoeuvres"]
        for state in ("initial", "final")
        if m["cable"] == cable and m[f"speed_{state}_m_s"] == float(speed)
    ]
    assert published, f"{path.name}: no Table 2 entry for {cable} at {speed} m/s"
    data = cli_json(path)
    for angle, tension in published:
        assert data["top_angle"] == pytest.approx(angle, rel=2e-3)
        assert data["top_tension"] == pytest.approx(tension, rel=2e-3)


# ----------------------------------------------------------------------------- the line model
def test_joints_are_every_joint_and_attachment(line_example):
    """One joint per section joint and attachment, bottom to top, where the shape is."""
    _, result = line_example
    line = result.line
    expected = sorted(
        [(float(s), "joint") for s in line.joints] + [(a.at, a.kind) for a in line.attachments]
    )
    found = sorted((joint.s, joint.kind) for joint in result.joints)
    assert [joint.s for joint in result.joints] == sorted(joint.s for joint in result.joints)
    assert [kind for _, kind in found] == [kind for _, kind in expected]
    assert [s for s, _ in found] == pytest.approx([s for s, _ in expected], rel=1e-12)
    for joint in result.joints:
        np.testing.assert_allclose(joint.position, position(result, joint.s), atol=1e-9)
        assert joint.tension_above == pytest.approx(result.shape(joint.s)[3, 0], rel=1e-9)


def test_an_attachment_changes_the_force_by_its_load(line_example):
    """F(s+) = F(s-) - P at every attachment, and F continuous at a plain joint, from the
    returned shape (1e-7 of the tension: the force is read 1e-11 L below the point)."""
    _, result = line_example
    line = result.line
    loads = {a.at: attachment_load(result, a) for a in line.attachments}
    for joint in result.joints:
        below, above = force_below(result, joint.s), force(result, joint.s)
        expected = below - loads.get(joint.s, np.zeros(3))
        np.testing.assert_allclose(above, expected, rtol=0, atol=1e-7 * result.top_tension)
        assert joint.tension_below == pytest.approx(np.linalg.norm(below), rel=1e-7)


def test_mooring_rests_its_bottom_chain_on_the_seabed_with_the_chain_friction():
    """The grounded part is bottom chain only, the polyester clear of the seabed, and the
    anchor tension the touchdown tension less the chain's Coulomb friction, mu w' L_b
    (the chain section's own 0.7, not the seabed's 0.25): to 1e-9 of the tension."""
    result = solve("chain_polyester_chain_mooring")
    line = result.line
    chain, polyester = line.sections[0], line.sections[1]
    grounded = result.length_on_seabed
    assert 0 < grounded < chain.length
    assert chain.friction == 0.7 and polyester.friction == 0.25
    seabed = line.bottom[2]
    s = np.linspace(polyester.start, polyester.end, 201)
    assert result.shape(s)[2].min() > seabed + 1.0
    touchdown = result.shape(grounded)[3, 0]
    expected = max(0.0, touchdown - chain.friction * chain.weight_in_fluid * grounded)
    assert result.bottom_tension == pytest.approx(expected, rel=1e-9)
    # The current, 30 deg across the vertical plane of the line's ends, pushes the
    # suspended line out of it, to the current's side; the grounded part lies straight.
    along = (line.top - line.bottom)[:2] / np.linalg.norm((line.top - line.bottom)[:2])
    across = np.array([-along[1], along[0]])  # horizontal, to the left of the line
    assert line.stream.velocity(-100.0)[:2] @ across > 0
    suspended = np.linspace(grounded, line.length, 101)[1:-1]
    assert np.min((result.shape(suspended)[:2].T - line.bottom[:2]) @ across) > 0
    assert (result.touchdown - line.bottom)[:2] @ across > 0


def test_lazy_wave_has_a_hog_bend_among_its_floats_and_a_sag_bend_above():
    """The floats lift more than the line below them weighs, so z rises to a maximum among
    the floats (the hog bend) and falls to a minimum above them (the sag bend); the line
    touches down below its first float."""
    result = solve("lazy_wave_floats")
    floats = [a.at for a in result.line.attachments]
    s = np.linspace(result.length_on_seabed, result.line.length, 2001)
    z = result.shape(s)[2]
    hog = int(np.argmax(z[s <= floats[-1]]))
    sag = hog + int(np.argmin(z[hog:]))
    assert floats[0] < s[hog] < floats[-1] and floats[-1] < s[sag] < result.line.length
    seabed = result.line.bottom[2]
    assert z[hog] > z[sag] > seabed + 10.0
    assert 0 < result.length_on_seabed < floats[0]
    assert result.planar and np.all(result.y == 0)


def test_two_body_tow_trails_the_fish_behind_and_below_the_depressor():
    """The near-neutral fish, towed by the depressor through still water, trails behind it
    (towards -x) and below it; the depressor carries most of the top tension."""
    result = solve("depressor_towfish")
    (depressor,) = [joint for joint in result.joints if joint.kind == "body"]
    fish = position(result, 0.0)
    assert fish[0] < depressor.position[0] and fish[2] < depressor.position[2]
    assert depressor.tension_above - depressor.tension_below > 0.5 * result.top_tension
    assert result.planar and result.layback_y == 0


def test_cross_current_tow_trails_out_of_the_track_plane():
    """The relative stream has a -x and a -y component at every depth (the ship at 4 knots
    towards 30 deg, the current at most 0.8 m/s), so the body trails towards -x and -y
    of the towing point, off the line of the ship's wake (-150 deg) towards the stream."""
    result = solve("cross_current_tow")
    line = result.line
    levels = np.linspace(result.z.min(), 0.0, 50)
    assert np.all(line.stream.velocity(levels)[:, :2] < 0)
    assert not result.planar
    trail = position(result, 0.0) - position(result, line.length)
    assert trail[0] < 0 and trail[1] < 0 and trail[2] < 0
    wake = math.radians(30 - 180)
    assert math.atan2(trail[1], trail[0]) < wake
    assert result.layback_y == pytest.approx(-trail[1], abs=1e-9 * line.length)


def test_demo_shows_the_line_examples(tmp_path):
    """The demo's line section runs a composite and a 3D example (the quickest two; the
    full demo runs all of them) and passes over a uniform planar case: the JSON summary
    and joints of each, a plan and a 3D view of the 3D one."""
    from cablebody.commands.line_demo import line_section

    names, views = ["depressor_towfish", "cross_current_tow"], ("plan", "3d")
    section = line_section(tmp_path, [*names, "hopland_HA_0.566"])
    assert not section.failures
    assert set(section.summary) == set(names)
    expected = {tmp_path / f"cross_current_tow_{view}.png" for view in views}
    assert set(section.figures) == expected and all(path.is_file() for path in expected)
    for name in names:
        result = solve(name)
        assert section.summary[name] == statics_summary(result)
        rows = [f"| {joint.name} | {joint.kind} |" for joint in result.joints]
        assert all(row in section.markdown for row in rows)
