"""Statics in three dimensions: identities of the physics, and the force balance of every
section and attachment, all computed here independently of the solver.

* **The cable plane follows the relative stream.** A towed line sees the stream
  ``U_rel = U_c - V (cos psi, sin psi, 0)``. Its loads depend on ``U_rel`` only (the drag
  laws are isotropic about the cable axis, a body's drag lies along the stream and its
  lift is vertical), so in a uniform ``U_rel`` the line is the planar line towed at
  ``|U_rel|`` through still water, turned about z onto ``U_rel``.
* **Rotation about z.** Weight is vertical and the drag laws isotropic, so turning the
  ends, the current and the tow about the z axis turns the answer and leaves every
  tension as it was.
* **A 2D case gives today's answers.** Sections that are all alike are one uniform cable;
  a 3-value point with ``y = 0``, a line shifted in ``y``, or a current given with
  ``heading = 0`` change nothing.
* **Force balance.** The force ``F = T t`` that the line above ``s`` exerts on the line
  below obeys ``dF/ds = w' e_z - (1 + T/EA) f`` along a section (docs/theory/statics.md
  eqs 3.4, 4.2 in vector form) and ``F(s+) = F(s-) - P`` at an attachment of external
  force ``P``; the ends meet their supports or hold their bodies. The fluid load ``f`` is
  recomputed here from the section's drag law at the result's tangent and the stream: the
  law maps the tangential relative velocity ``v_t`` and the size of the normal part
  ``|v_N|`` to ``(f_t, f_n)``, and the normal load lies along ``v_N`` (the cylinder is
  isotropic, docs/theory/statics.md section 2.5). It is integrated by Gauss-Legendre
  quadrature on ``shape(s)`` between every joint, attachment, touchdown, level where a
  current table's shear jumps, and point where ``v_t`` or ``|v_N|`` passes through zero
  (the laws' ``|v|`` make the load only C1 there): between them the integrand is smooth.

Tolerances: the solver works to ``statics.rtol = 1e-11``. Identities (same equations,
other frame) are asked to ``1e-9`` relative: two decades above that tolerance, for the
conditioning of the end-condition solve, and far below the size of any physics error
(a load resolved in the wrong plane moves the answer by percents). The force balance is
asked to ``1e-9`` of the loads balanced (issue 10): the quadrature's own error is far
below (16 x 20 Gauss points per piece, where the integrand is smooth: about 1e-12 on
the cases here, checked by doubling the points).
"""

from __future__ import annotations

import copy
import functools
import itertools
import json
import math

import numpy as np
import pytest
from scipy.optimize import brentq

import cablebody as cb
from cablebody.case import xyz
from cablebody.environment import CurrentProfile
from cablebody.line import body_force, line_of

RTOL = 1e-9  # two decades above statics.rtol = 1e-11 (module docstring)
RHO = 1025.0

# The moorings dip below their anchor near it before the seabed takes them, or rest on
# it; the statics' warnings about that geometry are not under test here.
pytestmark = pytest.mark.filterwarnings("ignore::cablebody.statics.SeabedWarning")

NT_WIRE = {"law": "normal-tangential", "normal": 1.2, "tangential": 0.008}
NT_CHAIN = {"law": "normal-tangential", "normal": 2.4, "tangential": 0.1}
HOERNER = {"law": "hoerner", "C_a0": 0.035, "K": 1.15}


def _section(length, diameter, mass, wet, stiffness, drag):
    return {
        "length": length,
        "diameter": diameter,
        "mass_per_length": mass,
        "weight_in_water": wet,
        "axial_stiffness": stiffness,
        "drag": drag,
    }


CHAIN = functools.partial(_section, diameter=0.1, mass=140.0, wet=1200.0, stiffness=8e8)
WIRE = functools.partial(_section, diameter=0.05, mass=12.0, wet=95.0, stiffness=2e8)
TOW_CABLE = {
    "length": 400.0,
    "diameter": 0.0173,
    "mass_per_length": 0.95,
    "axial_stiffness": 1.5e7,
    "drag": {"law": "normal-tangential", "normal": 1.5, "tangential": 0.01},
}
TOWFISH = {"mass": 500.0, "volume": 0.15, "drag_coefficient": 0.6, "reference_area": 0.5}
DEPRESSOR = {
    "kind": "body",
    "at": 60.0,
    "name": "depressor",
    "mass": 800.0,
    "volume": 0.1,
    "drag_coefficient": 0.9,
    "reference_area": 0.4,
    "lift_coefficient": -0.4,
}


# ------------------------------------------------------------------------ the cases
def composite_mooring(heading: float) -> dict:
    """Chain-wire-chain on a seabed with friction, a clump weight at the lower joint and a
    float in the wire, in a current of the given heading (the line's plane is x-z). In
    still water it touches down 254 m along the 300 m bottom chain."""
    heavy = {"mass": 90.0, "wet": 800.0, "drag": NT_CHAIN}
    return {
        "fluid": {"density": RHO, "current": {"speed": 0.6, "heading": heading}},
        "cable": {
            "sections": [
                CHAIN(length=300.0, **heavy),
                WIRE(length=150.0, mass=24.0, wet=200.0, drag=NT_WIRE),
                CHAIN(length=30.0, **heavy),
            ],
            "attachments": [
                {"kind": "mass", "at": 300.0, "name": "clump", "mass": 1000.0, "volume": 0.13},
                {
                    "kind": "float",
                    "at": 380.0,
                    "name": "float",
                    "volume": 1.2,
                    "mass": 250.0,
                    "drag_area": 1.5,
                },
            ],
        },
        "ends": {"anchor": [-420.0, 0.0, -150.0], "fairlead": [0.0, 0.0, -5.0]},
        "seabed": {"friction": 0.3},
    }


def tethered_buoy(heading: float) -> dict:
    """A buoy held up on a composite tether (chain, rope) with a clump at the joint and a
    float on the rope, in a current of the given heading."""
    return {
        "fluid": {"density": RHO, "current": {"speed": 1.0, "heading": heading}},
        "cable": {
            "sections": [
                _section(30.0, 0.05, 25.0, 200.0, 2e8, NT_CHAIN),
                _section(150.0, 0.03, 1.2, 5.0, 2e7, HOERNER),
            ],
            "attachments": [
                {"kind": "mass", "at": 30.0, "name": "clump", "weight": 2000.0},
                {"kind": "float", "at": 100.0, "name": "float", "buoyancy": 800.0},
            ],
        },
        "body": {"mass": 500.0, "volume": 2.0, "drag_coefficient": 0.8, "reference_area": 1.5},
        "tether": {"anchor": [0.0, 0.0, -200.0]},
    }


def two_body_tow(heading: float) -> dict:
    """A towfish below a depressor (a body at the joint of two sections), towed along +x at
    2.5 m/s in a current of the given heading."""
    lower = {**TOW_CABLE, "length": 60.0}
    return {
        "fluid": {"density": RHO, "current": {"speed": 0.8, "heading": heading}},
        "cable": {
            "sections": [lower, {**TOW_CABLE, "diameter": 0.025}],
            "attachments": [DEPRESSOR],
        },
        "body": TOWFISH,
        "tow": {"speed": 2.5, "heading": 0.0, "point": [0.0, 0.0, 0.0]},
    }


def two_point_wire(heading: float) -> dict:
    """A wire between two points in mid-water, in a current of the given heading."""
    return {
        "fluid": {"density": RHO, "current": {"speed": 0.6, "heading": heading}},
        "cable": WIRE(length=400.0, drag=NT_WIRE),
        "ends": {"anchor": [-300.0, 0.0, -150.0], "fairlead": [0.0, 0.0, -5.0]},
    }


def seabed_chain(heading: float) -> dict:
    """A chain resting partly on a seabed with friction, in a current of the given heading."""
    return {
        "fluid": {"density": RHO, "current": {"speed": 0.5, "heading": heading}},
        "cable": CHAIN(length=500.0, drag=NT_CHAIN),
        "ends": {"anchor": [-450.0, 0.0, -150.0], "fairlead": [0.0, 0.0, -5.0]},
        "seabed": {"friction": 0.3},
    }


def veering_wire() -> dict:
    """A composite wire in mid-water in a current that veers and slows with depth (a table:
    the shear jumps at 50 m)."""
    data = two_point_wire(0.0)
    data["fluid"]["current"] = {
        "depth": [0.0, 50.0, 200.0],
        "speed": [0.8, 0.5, 0.2],
        "heading": [0.3, 0.9, 1.6],
    }
    data["cable"] = {
        "sections": [WIRE(length=150.0, drag=NT_WIRE), WIRE(length=250.0, drag=HOERNER)],
        "attachments": [{"kind": "mass", "at": 200.0, "name": "clump", "weight": 3000.0}],
    }
    return data


# The cases turned about z: each with its current along x (a 2D case) or at CROSS to it.
BUILDERS = {
    "two-point wire": two_point_wire,
    "seabed chain": seabed_chain,
    "composite mooring": composite_mooring,
    "tethered buoy": tethered_buoy,
    "two-body tow": two_body_tow,
}
CROSS = {
    "two-point wire": math.pi / 4,
    "seabed chain": math.pi / 3,
    "composite mooring": math.pi / 4,
    "tethered buoy": 0.7,
    "two-body tow": 2.0,
}


_SOLVED: dict = {}


def solve(data: dict):
    """``cb.statics`` of the case ``data``, kept (several tests share the base cases)."""
    key = json.dumps(data, sort_keys=True)
    if key not in _SOLVED:
        _SOLVED[key] = cb.statics(cb.Case.model_validate(data))
    return _SOLVED[key]


# ------------------------------------------------------------------------ helpers
def turn(angle: float) -> np.ndarray:
    """The rotation by ``angle`` (rad) about z."""
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def moved(data: dict, move) -> dict:
    """A copy of the case with each of its points ``p`` (as ``(x, y, z)``) at ``move(p)``."""
    data = copy.deepcopy(data)
    if "tow" in data:
        data["tow"].setdefault("point", [0.0, 0.0])
    for section, key in (
        ("ends", "anchor"),
        ("ends", "fairlead"),
        ("tether", "anchor"),
        ("tow", "point"),
    ):
        if key in data.get(section, {}):
            data[section][key] = [float(v) for v in move(np.array(xyz(data[section][key])))]
    return data


def rotated(data: dict, angle: float) -> dict:
    """The case turned about the z axis: its points, current and tow heading."""
    data = moved(data, lambda point: turn(angle) @ point)
    current = data["fluid"]["current"]
    if isinstance(current["heading"], list):
        current["heading"] = [h + angle for h in current["heading"]]
    else:
        current["heading"] += angle
    if "tow" in data:
        data["tow"]["heading"] = data["tow"].get("heading", 0.0) + angle
    return data


def samples(result, count: int = 41) -> np.ndarray:
    """Arc lengths to compare at: equally spaced and every joint, m."""
    joints = [joint.s for joint in result.joints]
    return np.union1d(np.linspace(0.0, result.line.length, count), joints)


def force_of(rows: np.ndarray) -> np.ndarray:
    """``F = T t`` from ``shape`` rows, shape (3, m), N."""
    return rows[3] * rows[4:7]


def assert_same_line(
    result, reference, rotation=None, origin=(0, 0, 0), reference_origin=(0, 0, 0)
):
    """``result`` is ``reference`` turned by ``rotation`` (about ``reference_origin``, onto
    ``origin``): positions to 1e-9 of the length, tensions and forces to 1e-9 of the largest
    tension, joints likewise."""
    rotation = np.eye(3) if rotation is None else rotation
    length = reference.line.length
    s = samples(reference)
    ours, theirs = result.shape(s), reference.shape(s)
    scale = max(np.max(theirs[3]), 1e-300)
    moved = rotation @ (theirs[:3] - np.asarray(reference_origin, float)[:, None])
    np.testing.assert_allclose(
        ours[:3] - np.asarray(origin, float)[:, None], moved, rtol=0, atol=RTOL * length
    )
    np.testing.assert_allclose(ours[3], theirs[3], rtol=0, atol=RTOL * scale)
    np.testing.assert_allclose(
        force_of(ours), rotation @ force_of(theirs), rtol=0, atol=RTOL * scale
    )
    assert result.length_on_seabed == pytest.approx(reference.length_on_seabed, abs=RTOL * length)
    assert len(result.joints) == len(reference.joints)
    for mine, other in zip(result.joints, reference.joints, strict=True):
        assert (mine.s, mine.kind, mine.name) == (other.s, other.kind, other.name)
        expected = rotation @ (other.position - np.asarray(reference_origin, float))
        np.testing.assert_allclose(
            mine.position - np.asarray(origin, float), expected, rtol=0, atol=RTOL * length
        )
        assert mine.tension_below == pytest.approx(other.tension_below, abs=RTOL * scale)
        assert mine.tension_above == pytest.approx(other.tension_above, abs=RTOL * scale)


# ------------------------------------------------------------------------ the balance
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(20)
# 16 panels left 5e-6 N of quadrature error on a long light section (1.6e-7 N at 64 panels,
# the same as adaptive quadrature).
_PANELS = 64


def relative_stream(case, z) -> np.ndarray:
    """Velocity of the water relative to the supports' frame at heights ``z``, (m, 3), m/s:
    the case's current less the ship's velocity (a tow's frame moves with the ship)."""
    z = np.atleast_1d(np.asarray(z, float))
    stream = np.zeros((z.size, 3))
    stream[:, :2] = np.asarray(case.fluid.current_velocity(z)).reshape(z.size, 2)
    if case.tow is not None:
        speed, heading = case.tow.initial_speed, case.tow.heading
        stream[:, 0] -= speed * math.cos(heading)
        stream[:, 1] -= speed * math.sin(heading)
    return stream


def fluid_load(section, density: float, stream: np.ndarray, tangent: np.ndarray) -> np.ndarray:
    """The fluid's force per stretched metre on the section at rest, (m, 3), N/m: the law's
    ``(f_t, f_n)`` from ``v_t = v . t`` and ``|v_N|``, ``v_N = v - v_t t``, with the normal
    load along ``v_N``."""
    if section.drag is None:
        return np.zeros_like(tangent)
    along = np.einsum("ij,ij->i", stream, tangent)
    normal_part = stream - along[:, None] * tangent
    across = np.linalg.norm(normal_part, axis=1)
    f_t, f_n = section.drag.loads(density, section.diameter, along, across)
    direction = np.divide(
        normal_part, across[:, None], out=np.zeros_like(tangent), where=across[:, None] > 0
    )
    return np.asarray(f_t)[:, None] * tangent + np.asarray(f_n)[:, None] * direction


def load_density(result, s: np.ndarray) -> np.ndarray:
    """``w' e_z - (1 + T/EA) f`` at arc lengths ``s`` inside one section, (3, m), N/m."""
    line = result.line
    section = line.section_at(float(np.mean(s)))
    rows = result.shape(s)
    tangent = rows[4:7].T
    stream = relative_stream(result.case, rows[2])
    f = fluid_load(section, line.density, stream, tangent)
    stretch = 1.0 + rows[3] * section.compliance
    return (np.array([0.0, 0.0, section.weight_in_fluid]) - stretch[:, None] * f).T


def integrate(function, low: float, high: float) -> np.ndarray:
    """``integral of function(s) ds`` over ``[low, high]`` (composite Gauss-Legendre),
    together with the integral of its norm: a (2, 3) array."""
    edges = np.linspace(low, high, _PANELS + 1)
    half = 0.5 * np.diff(edges)
    nodes = ((edges[:-1] + half)[:, None] + half[:, None] * _NODES).ravel()
    weights = (half[:, None] * _WEIGHTS).ravel()
    values = function(nodes)
    return np.array([values @ weights, np.linalg.norm(values, axis=0) @ weights * np.ones(3)])


def sign_changes(result, value, low: float, high: float) -> list[float]:
    """Arc lengths in ``(low, high)`` where ``value(rows)`` (of ``shape`` rows, one value
    per column) changes sign: bracketed on 400 intervals, refined by brentq."""
    grid = np.linspace(low, high, 401)
    signs = np.sign(value(result.shape(grid)))
    found = []
    for i in np.nonzero(signs[:-1] * signs[1:] < 0)[0]:
        found.append(
            brentq(lambda s: value(result.shape([s]))[0], grid[i], grid[i + 1], xtol=1e-14 * high)
        )
    return found


def kinks(result, low: float, high: float) -> list[float]:
    """Where the load is not smooth inside a section: where the line crosses a level of a
    current table (the shear jumps), and where the drag law's ``|v_t|`` or ``|v_N|`` pass
    through zero (``v . t = 0``; in a horizontal stream ``v_N`` can vanish only where the
    line is level, ``t_z = 0``). Across them the integrand is only C1, and Gauss-Legendre
    would converge slowly."""
    case = result.case

    def along(rows):
        return np.einsum("ij,ji->i", relative_stream(case, rows[2]), rows[4:7])

    values = [along, lambda rows: rows[6]]
    current = case.fluid.current
    if isinstance(current, CurrentProfile):
        values += [lambda rows, level=level: rows[2] - level for level in current.levels]
    found = (s for value in values for s in sign_changes(result, value, low, high))
    # a tangent that jumps through level at a point load is a sign change at the piece's
    # end, not a kink inside it
    margin = RTOL * result.line.length
    return sorted(s for s in found if low + margin < s < high - margin)


def pieces(result) -> list[tuple[float, float]]:
    """The suspended line cut where its integrand is not smooth: joints, attachments, the
    touchdown and the :func:`kinks` inside sections."""
    line = result.line
    cuts = {0.0, line.length, result.length_on_seabed} | {float(b) for b in line.breaks}
    cuts = sorted(c for c in cuts if c >= result.length_on_seabed)
    edges = []
    for low, high in itertools.pairwise(cuts):
        edges.extend([low, *kinks(result, low, high)])
    edges.append(cuts[-1])
    return list(itertools.pairwise(edges))


def force_below(result, s: float) -> np.ndarray:
    """``F`` just below arc length ``s`` (``shape`` gives the value above a point load):
    ``1e-12`` of the length below, where ``F`` differs by that times ``dF/ds``."""
    return force_of(result.shape([s - 1e-12 * result.line.length]))[:, 0]


def force_above(result, s: float) -> np.ndarray:
    return force_of(result.shape([s]))[:, 0]


def assert_balanced(result, rtol: float = RTOL):
    """Every suspended piece, attachment and end of ``result`` is in equilibrium to ``rtol``
    of the loads it balances (module docstring)."""
    line, case = result.line, result.case
    length = line.length
    for low, high in pieces(result):
        total, size = integrate(lambda s: load_density(result, s), low, high)
        top = force_above(result, high) if high == length else force_below(result, high)
        bottom = force_above(result, low)
        scale = np.linalg.norm(top) + np.linalg.norm(bottom) + size[0]
        np.testing.assert_allclose(
            top - bottom, total, rtol=0, atol=rtol * scale, err_msg=f"piece {low:.6g}-{high:.6g} m"
        )
    for load in line.attachments:
        below, above = force_below(result, load.at), force_above(result, load.at)
        where = result.shape([load.at])
        grounded = on_seabed(result, load.at)
        # No current acts on the grounded part (docs/theory/statics.md, 6.5 and 8.5): an
        # attachment resting there carries its weight alone.
        stream = np.zeros(3) if grounded else relative_stream(case, where[2])[0]
        P = load.force(line.density, line.gravity, stream)
        scale = np.linalg.norm(below) + np.linalg.norm(above) + np.linalg.norm(P)
        if grounded:
            assert_held_by_seabed(result, load, P + above - below, rtol * scale)
        else:
            np.testing.assert_allclose(
                above - below, -P, rtol=0, atol=rtol * scale, err_msg=load.name
            )
        joint = next(j for j in result.joints if j.name == load.name)
        np.testing.assert_allclose(joint.position, where[:3, 0], rtol=0, atol=rtol * length)
        assert joint.tension_below == pytest.approx(np.linalg.norm(below), abs=rtol * scale)
        assert joint.tension_above == pytest.approx(np.linalg.norm(above), abs=rtol * scale)
    assert_ends(result, rtol)


def on_seabed(result, s: float) -> bool:
    """True where ``s`` rests on the seabed (the touchdown included, to 1e-9 of the line)."""
    return s <= result.length_on_seabed + RTOL * result.line.length


def assert_held_by_seabed(result, load, excess: np.ndarray, tolerance: float):
    """An attachment resting on the seabed (often exactly at the touchdown, where it holds
    the line down) is also held by the seabed's reaction ``R = -excess``, ``excess = P +
    F(s+) - F(s-)``: upwards, at most the attachment's net weight, and within Coulomb
    friction of the section below, ``|R_h| <= mu R_z``."""
    reaction = -excess
    friction = result.line.section_at(load.at, above=False).friction
    assert -tolerance <= reaction[2] <= max(load.net_weight, 0.0) + tolerance, load.name
    assert math.hypot(reaction[0], reaction[1]) <= friction * reaction[2] + tolerance, load.name


def assert_ends(result, rtol: float = RTOL):
    """The ends meet their supports; an end body is held by the line's end force
    (``F(0) = -P`` below a towed body, ``F(L) = P`` under a tethered one)."""
    line, case = result.line, result.case
    ends = result.shape([0.0, line.length])
    scale = max(np.max(ends[3]), 1e-300)
    for fixed, column in ((line.bottom, 0), (line.top, 1)):
        if fixed is not None:
            np.testing.assert_allclose(ends[:3, column], fixed, rtol=0, atol=rtol * line.length)
    if line.end_body is None and line.bottom is None:
        assert ends[3, 0] == pytest.approx(0.0, abs=rtol * scale)  # free end: T = 0
    elif line.end_body is not None:
        column = 0 if line.bottom is None else 1
        stream = relative_stream(case, ends[2, column])[0]
        P = body_force(line.end_body, line.density, line.gravity, stream)
        expected = -P if column == 0 else P
        np.testing.assert_allclose(force_of(ends)[:, column], expected, rtol=0, atol=rtol * scale)


def assert_grounded(result, rtol: float = RTOL):
    """The grounded part lies on the seabed (the anchor's height) and leaves it level, unless
    an attachment at the touchdown puts a kink there."""
    if result.length_on_seabed <= 0:
        return
    line = result.line
    rows = result.shape(np.linspace(0.0, result.length_on_seabed, 21))
    np.testing.assert_allclose(rows[2], line.bottom[2], rtol=0, atol=rtol * line.length)
    touchdown = result.length_on_seabed
    if not any(abs(load.at - touchdown) <= rtol * line.length for load in line.attachments):
        assert abs(rows[6, -1]) < rtol  # F is continuous there and horizontal below


# ------------------------------------------------------- 1. the plane of the relative stream
TOWS = {
    "free end": {"cable": TOW_CABLE},
    "towed body": {"cable": TOW_CABLE, "body": TOWFISH},
    "depressor and towfish": {
        "cable": {
            "sections": [{**TOW_CABLE, "length": 60.0}, TOW_CABLE],
            "attachments": [DEPRESSOR],
        },
        "body": TOWFISH,
    },
}
# (tow speed, tow heading, current speed, current heading): across, and against from aft
STREAMS = {"across": (2.0, 0.3, 0.7, 1.9), "quartering": (1.5, -2.2, 1.2, 0.4)}


@pytest.mark.parametrize("stream", STREAMS)
@pytest.mark.parametrize("name", TOWS)
def test_towed_line_lies_in_the_plane_of_the_relative_stream(name, stream):
    """A tow at heading psi in a current at another heading: the line lies in the vertical
    plane of ``U_rel`` and equals the planar line towed at ``|U_rel|`` in still water,
    turned onto ``U_rel`` (positions, tensions, joints to 1e-9)."""
    speed, heading, current, towards = STREAMS[stream]
    relative = current * np.array([math.cos(towards), math.sin(towards)]) - speed * np.array(
        [math.cos(heading), math.sin(heading)]
    )
    point = [15.0, -40.0, -3.0]
    crossed = {
        **TOWS[name],
        "fluid": {"density": RHO, "current": {"speed": current, "heading": towards}},
        "tow": {"speed": speed, "heading": heading, "point": point},
    }
    planar = {
        **TOWS[name],
        "fluid": {"density": RHO},
        "tow": {"speed": float(np.hypot(*relative)), "point": [0.0, -3.0]},
    }
    result, reference = solve(crossed), solve(planar)

    # in the vertical plane of U_rel through the towing point
    trail = result.shape(samples(result))[:2] - np.array(point[:2])[:, None]
    along = relative / np.hypot(*relative)
    np.testing.assert_allclose(
        trail[0] * along[1] - trail[1] * along[0], 0.0, atol=RTOL * result.line.length
    )
    # ... and the planar line turned from -x onto U_rel
    angle = math.atan2(relative[1], relative[0]) - math.pi
    assert_same_line(
        result, reference, turn(angle), origin=point, reference_origin=[0.0, 0.0, -3.0]
    )


# ---------------------------------------------------------------- 1. rotation about z
ANGLES = [0.5, math.pi / 2, 2.5]


@pytest.mark.parametrize("angle", ANGLES, ids=["0.5 rad", "quarter turn", "2.5 rad"])
@pytest.mark.parametrize("crossed", [False, True], ids=["2D case turned", "3D case turned"])
@pytest.mark.parametrize("name", BUILDERS)
def test_rotation_about_z_turns_the_answer(name, crossed, angle):
    """Ends, current and tow turned about z together: positions turned, tensions equal
    (1e-9). From a planar case this is a 2D case turned into 3D."""
    base = BUILDERS[name](CROSS[name] if crossed else 0.0)
    assert_same_line(solve(rotated(base, angle)), solve(base), turn(angle))


# ------------------------------------------------------------ 4. a 2D case gives today's
def _split(data: dict, fractions=(0.3, 0.5, 0.2)) -> dict:
    """The case with its uniform cable cut into identical sections."""
    data = copy.deepcopy(data)
    cable = data.pop("cable")
    data["cable"] = {"sections": [{**cable, "length": f * cable["length"]} for f in fractions]}
    return data


def _shift_y(data: dict, y: float = 25.0) -> dict:
    """The case moved by ``y`` across its plane (3-value points)."""
    return moved(data, lambda point: point + np.array([0.0, y, 0.0]))


def _headed_current(data: dict) -> dict:
    """The case's current given as ``{ speed, heading = "0 deg" }``."""
    data = copy.deepcopy(data)
    data["fluid"]["current"] = {"speed": data["fluid"]["current"], "heading": "0 deg"}
    return data


PLANAR = {
    "two-point still water": {
        "fluid": {"density": RHO},
        "cable": WIRE(length=400.0, drag=NT_WIRE),
        "ends": {"anchor": [-300.0, -150.0], "fairlead": [0.0, -5.0]},
    },
    "seabed with friction in a current": {
        "fluid": {"density": RHO, "current": 0.5},
        "cable": CHAIN(length=500.0, drag=NT_CHAIN),
        "ends": {"anchor": [-450.0, -150.0], "fairlead": [0.0, -5.0]},
        "seabed": {"friction": 0.3},
    },
    "towed body": {
        "fluid": {"density": RHO, "current": -0.3},
        "cable": TOW_CABLE,
        "body": TOWFISH,
        "tow": {"speed": 2.0},
    },
    "towed free end": {
        "fluid": {"density": RHO, "current": 0.4},
        "cable": TOW_CABLE,
        "tow": {"speed": 1.5},
    },
    "tethered kite": {
        "fluid": {"density": 1.225, "current": 10.0},
        "cable": {"length": 300.0, "diameter": 0.003, "mass_per_length": 0.006, "drag": HOERNER},
        "body": {
            "mass": 1.5,
            "lift_coefficient": 0.8,
            "drag_coefficient": 0.15,
            "reference_area": 6.0,
        },
        "tether": {"anchor": [0.0, 0.0]},
    },
}
VARIANTS = {
    "identical sections": _split,
    "shifted in y": _shift_y,
    "current with heading 0": _headed_current,
}


@pytest.mark.parametrize(
    ("name", "variant"),
    [
        (name, variant)
        for name in PLANAR
        for variant in VARIANTS
        if PLANAR[name]["fluid"].get("current") or variant != "current with heading 0"
    ],
)
def test_planar_case_gives_the_uniform_answer(name, variant):
    """The same physical line said another way gives the uniform planar answer to 1e-10
    (a decade above statics.rtol: the same equations, so only the solve's round-off
    differs); plain joints between identical sections carry the uniform line's tension."""
    data = VARIANTS[variant](PLANAR[name])
    result, reference = solve(data), solve(PLANAR[name])
    shift = [0.0, 25.0, 0.0] if variant == "shifted in y" else [0.0, 0.0, 0.0]
    s = np.linspace(0.0, reference.line.length, 101)
    ours, theirs = result.shape(s), reference.shape(s)
    length, scale = reference.line.length, np.max(theirs[3])
    np.testing.assert_allclose(
        ours[:3], theirs[:3] + np.array(shift)[:, None], rtol=0, atol=1e-10 * length
    )
    np.testing.assert_allclose(ours[3], theirs[3], rtol=0, atol=1e-10 * scale)
    np.testing.assert_allclose(ours[4:], theirs[4:], rtol=0, atol=1e-10)
    assert result.length_on_seabed == pytest.approx(reference.length_on_seabed, abs=1e-10 * length)
    assert result.layback_y == pytest.approx(0.0, abs=1e-10 * length)
    for joint in result.joints:
        (x, y, z, tension), *_ = reference.shape([joint.s])[:4].T
        assert joint.kind == "joint"
        np.testing.assert_allclose(
            joint.position, np.array([x, y, z]) + shift, rtol=0, atol=1e-10 * length
        )
        assert joint.tension_below == pytest.approx(tension, abs=1e-10 * scale)
        assert joint.tension_above == pytest.approx(tension, abs=1e-10 * scale)


# --------------------------------------------------------------------- 2. force balance
BALANCED = {
    "composite mooring, current at 45 deg": composite_mooring(math.pi / 4),
    "tethered buoy, cross current": tethered_buoy(0.7),
    "two-body tow, cross current": two_body_tow(2.0),
    "wire in a veering current": veering_wire(),
}


@pytest.mark.parametrize("name", BALANCED)
def test_every_section_and_attachment_is_balanced(name):
    """``F(top) - F(bottom) = integral of (w' e_z - (1 + T/EA) f) ds`` over every piece,
    ``F(s+) - F(s-) = -P`` at every attachment, the ends held: 1e-9 of the loads."""
    result = solve(BALANCED[name])
    assert not result.planar and np.max(np.abs(result.y)) > 1.0  # out of the x-z plane
    assert_balanced(result)
    assert_grounded(result)


class _Misread:
    """A result read against another case (its shape, the other case's loads)."""

    def __init__(self, result, case):
        self._result, self.case = result, case

    @property
    def line(self):
        return line_of(self.case)

    def __getattr__(self, name):
        return getattr(self._result, name)


@pytest.mark.parametrize(
    ("path", "factor"),
    [(("cable", "sections", 1, "weight_in_water"), 1.001), (("fluid", "current", "speed"), 1.001)],
    ids=["wire 0.1 % heavier", "current 0.1 % faster"],
)
def test_the_balance_check_sees_a_wrong_load(path, factor):
    """The check is not vacuous: the answer of the composite mooring fails it against the
    same case with one load 0.1 % larger."""
    data = copy.deepcopy(BALANCED["composite mooring, current at 45 deg"])
    result = solve(data)
    *parents, key = path
    node = functools.reduce(lambda node, k: node[k], parents, data)
    node[key] *= factor
    with pytest.raises(AssertionError):
        assert_balanced(_Misread(result, cb.Case.model_validate(data)))
