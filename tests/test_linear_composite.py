"""The linearised cable across section joints and attachments (issue 10 item 4).

Every expected value is independent of the junction code: the uniform line's own answers
(a line split into identical sections, an attachment that weighs and drags nothing, an
attachment on the fixed end) and the transcendental frequency equation of a taut string
carrying a point mass, solved here by Brent's method. The equilibria are given, not
solved: the uniform line's own, or the closed form of a weightless taut line, so that
what is tested is the linearised cable alone.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import replace

import numpy as np
import pytest
from scipy.optimize import brentq

import cablebody as cb
from cablebody.errors import NotApplicableError
from cablebody.line import line_of
from cablebody.linear import LinearCable
from cablebody.statics import StaticsResult

from conftest import EXAMPLES

RHO = 1025.0

#: The split of the tests below lies on a station of every transfer's grid (16 segments,
#: 16 Magnus steps, 17 solve_ivp stations), so the two lines are carried on the same
#: stations and may agree to round-off.
FRACTION = 6 / 16
GRIDS = {"segments": {"segments": 16}, "magnus": {"points": 16}, "ode": {"points": 17}}


def _relative(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / np.max(np.abs(b)))


def _with_cable(case, cable: dict):
    data = case.model_dump(exclude_none=True)
    data["cable"] = cable
    return cb.Case.model_validate(data)


def _section(case) -> dict:
    """The plain ``[cable]`` of ``case`` as one section's keys."""
    cable = case.model_dump(exclude_none=True)["cable"]
    return {key: value for key, value in cable.items() if key != "attachments"}


@pytest.fixture(scope="module", params=["chain_mooring_current", "towed_body"])
def uniform(request):
    """A curved two-point line in a current, and a towed cable: case and equilibrium."""
    case = cb.load_case(EXAMPLES / f"{request.param}.toml")
    return case, cb.statics(case)


def _responses(case, equilibrium, method, at, plane):
    cable = LinearCable.from_statics(equilibrium)
    lam = np.array([0.0, 0.4j, 2.0j, -0.1 + 1.1j])
    # The same coefficients on the same stations: the integrations take the same steps
    # on both lines, so they agree to round-off at any tolerance.
    return cable.end_response(lam, at=at, plane=plane, method=method, rtol=1e-6, **GRIDS[method])


# --------------------------------------------------------------------------- no change
@pytest.mark.parametrize("method", list(GRIDS))
@pytest.mark.parametrize("at", ["top", "bottom"])
@pytest.mark.parametrize("plane", ["in-plane", "lateral"])
def test_a_line_split_into_identical_sections_is_the_uniform_line(uniform, method, at, plane):
    """Two identical sections joined at 6/16 of the length carry the state across a joint
    where nothing jumps: the uniform line's end response, to round-off (1e-12), on the
    same equilibrium given to both."""
    case, equilibrium = uniform
    section, length = _section(case), case.cable.length
    split = _with_cable(
        case,
        {
            "sections": [
                {**section, "length": FRACTION * length},
                {**section, "length": (1 - FRACTION) * length},
            ]
        },
    )
    assert line_of(split).breaks.size == 1
    expected = _responses(case, equilibrium, method, at, plane)
    found = _responses(split, replace(equilibrium, case=split), method, at, plane)
    assert _relative(found.force @ np.linalg.inv(found.displacement), expected.impedance) < 1e-12
    np.testing.assert_allclose(found.arc_length, expected.arc_length, rtol=0, atol=1e-9)


@pytest.mark.parametrize("where", ["inside", "fixed end"])
def test_an_attachment_of_nothing_changes_nothing(where):
    """A mid-line 'body' with no mass, volume, drag or lift (the jump is the identity to
    round-off), and a heavy clump weight on the anchor (which does not move), leave the
    frequency response of the line as it was: 1e-12."""
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    equilibrium = cb.statics(case)
    attachment = (
        {"kind": "body", "at": FRACTION * case.cable.length, "name": "nothing"}
        if where == "inside"
        else {"kind": "mass", "at": 0.0, "mass": 5000.0, "drag_area": 3.0}
    )
    attached = _with_cable(case, {**_section(case), "attachments": [attachment]})
    omega = np.array([0.3, 1.2])
    options = {"method": "segments", "segments": 16}
    expected = cb.frequency(case, omega=omega, equilibrium=equilibrium, **options)
    found = cb.frequency(
        attached, omega=omega, equilibrium=replace(equilibrium, case=attached), **options
    )
    assert _relative(found.impedance, expected.impedance) < 1e-12
    assert _relative(found.cable.lateral_impedance, expected.cable.lateral_impedance) < 1e-12
    assert _relative(found.cable.tension, expected.cable.tension) < 1e-12


# --------------------------------------------------------------------------- closed form
#: A taut weightless line in still water: a lower and an upper section, and a point mass
#: (with its added mass) between them or inside a uniform line.
TENSION = 2.0e4
STRINGS = {
    "joint": {
        "sections": [
            {"length": 40.0, "diameter": 0.03, "mass_per_length": 2.0, "axial_stiffness": 1e6},
            {"length": 60.0, "diameter": 0.05, "mass_per_length": 5.0, "axial_stiffness": 4e6},
        ],
        "attachments": [
            {"kind": "mass", "at": 40.0, "mass": 300.0, "volume": 300.0 / RHO, "added_mass": 50.0}
        ],
    },
    "inside": {
        "length": 100.0,
        "diameter": 0.03,
        "mass_per_length": 2.0,
        "axial_stiffness": 1e6,
        "attachments": [
            {
                "kind": "float",
                "at": 30.0,
                "buoyancy": 9.81 * 200.0,
                "mass": 200.0,
                "added_mass": 80.0,
            }
        ],
    },
}


def _taut_string(name: str):
    """The case and its closed-form equilibrium: straight and vertical, of uniform
    tension, each section stretched by ``1 + T/EA`` (weightless sections and a neutrally
    buoyant point: nothing loads the line but its end tension)."""
    cable = STRINGS[name]
    sections = cable.get("sections", [cable])
    for section in sections:
        section["weight_in_water"] = 0.0
    stretched = sum(s["length"] * (1 + TENSION / s["axial_stiffness"]) for s in sections)
    case = cb.Case(
        fluid={"density": RHO},
        cable=cable,
        ends={"anchor": (0.0, -stretched - 10.0), "fairlead": (0.0, -10.0)},
    )
    line = line_of(case)
    starts = np.array([s.start for s in line.sections])
    stretch = np.array([1 + TENSION * s.compliance for s in line.sections])
    heights = -stretched - 10.0 + np.concatenate([[0.0], np.cumsum(np.diff(starts) * stretch[:-1])])

    def profile(s):
        k = line.section_index(s)
        z = heights[k] + (s - starts[k]) * stretch[k]
        return np.vstack([0.0 * s, z, np.full(s.shape, TENSION), np.full(s.shape, math.pi / 2)])

    ends = profile(np.array([0.0, line.length]))
    return case, StaticsResult(case, 0.0, "closed form", 0, 0.0, profile, ends)


def _pieces(case):
    """Per side of the point: length, ``T/(1+e)``, transverse ``sqrt((1+e) m_n / T)``,
    ``EA``, axial ``sqrt(m/EA)`` (from the case's numbers); and the point's mass."""
    cable = case.cable
    point = cable.attachments[0]
    sections = cable.sections
    if len(sections) == 1:  # the point inside one section: the same section both sides
        sections = (sections[0].with_length(point.at), sections[0].with_length(100.0 - point.at))
    out = []
    for s in sections:
        strain = TENSION / s.axial_stiffness
        normal_mass = (
            s.mass_per_length + s.added_mass_coefficient * RHO * math.pi * s.diameter**2 / 4
        )
        out.append(
            (
                s.length,
                TENSION / (1 + strain),
                math.sqrt((1 + strain) * normal_mass / TENSION),
                s.axial_stiffness,
                math.sqrt(s.mass_per_length / s.axial_stiffness),
            )
        )
    return out, point.mass + point.added_mass


def _closed_form_frequencies(case, family: str, count: int) -> np.ndarray:
    """The first natural frequencies of the string held at both ends (rad/s): the roots of
    ``sum_i S_i k_i cot(k_i L_i) = M omega^2`` with ``k_i = omega / c_i`` (transverse:
    ``S = T/(1+e)``; axial: ``S = EA``), one between each pair of its poles, where it falls
    from +inf to -inf."""
    pieces, mass = _pieces(case)
    index = (1, 2) if family == "transverse" else (3, 4)
    terms = [(p[0], p[index[0]], p[index[1]]) for p in pieces]

    def mismatch(omega):
        return (
            sum(s * omega * r / math.tan(omega * r * length) for length, s, r in terms)
            - mass * omega**2
        )

    poles = sorted(
        {n * math.pi / (r * length) for length, _, r in terms for n in range(1, count + 2)}
    )
    edges = [0.0, *poles]
    roots = [
        brentq(mismatch, a + 1e-9 * b, b * (1 - 1e-12), xtol=1e-15)
        for a, b in itertools.pairwise(edges)
    ]
    return np.array(roots[:count])


def _fixed_fixed(cable, plane, method, omega) -> np.ndarray:
    """The analytic top displacement of the solutions held at the bottom (its determinant
    in the plane) at frequencies ``omega``: zero at a natural frequency of the line held at
    both ends. Real without damping; the QR normalisation is undone by the triangles."""
    response = cable.end_response(
        1j * omega, at="top", plane=plane, method=method, rtol=1e-10, **GRIDS[method]
    )
    normalisation = np.prod(np.linalg.det(response.triangles), axis=0)
    return np.real(np.linalg.det(response.displacement) * normalisation)


#: Half-width of the bracket around each closed-form frequency in which the linear model
#: must change sign: constant coefficients make the segments exact (round-off), and the
#: integrations run at rtol 1e-10.
BRACKET = 1e-9


@pytest.mark.parametrize("method", list(GRIDS))
@pytest.mark.parametrize("name", list(STRINGS))
def test_natural_frequencies_of_a_taut_string_carrying_a_point_mass(name, method):
    """A taut line held at both ends, with a point mass M at L1: the transverse modes are
    the roots of ``T/(1+e1) k1 cot k1 L1 + T/(1+e2) k2 cot k2 L2 = M w^2`` (the jump of the
    transverse force at the mass, its continuity of displacement), the axial ones of the
    same with ``EA q cot q L``. The added mass acts in both directions. The linear model
    (lateral plane; in the plane, both families) changes sign within 1e-9 of each.
    """
    case, equilibrium = _taut_string(name)
    cable = LinearCable.from_statics(equilibrium)
    transverse = _closed_form_frequencies(case, "transverse", 3)
    axial = _closed_form_frequencies(case, "axial", 1)
    for plane, expected in (("lateral", transverse), ("in-plane", np.r_[transverse, axial])):
        below = _fixed_fixed(cable, plane, method, expected * (1 - BRACKET))
        above = _fixed_fixed(cable, plane, method, expected * (1 + BRACKET))
        assert np.all(np.sign(below) != np.sign(above)), (plane, expected)


# --------------------------------------------------------------------------- refusals
def test_a_non_planar_case_is_refused_in_one_line():
    """A current across the line's vertical plane: the equilibrium is three-dimensional,
    and the frequency response says it needs a planar one before solving anything."""
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    across = case.replace({"fluid.current": {"speed": "0.5 m/s", "heading": "45 deg"}})
    with pytest.raises(NotApplicableError, match="planar equilibrium") as error:
        cb.frequency(across)
    assert "\n" not in str(error.value)


def test_an_attachment_on_the_moving_end_is_refused():
    """A float at the fairlead, whose motion the force operators give: its mass belongs
    to the buoy there."""
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    top = {"kind": "float", "at": case.cable.length, "buoyancy": 1e3, "name": "top float"}
    attached = _with_cable(case, {**_section(case), "attachments": [top]})
    equilibrium = replace(cb.statics(case), case=attached)
    with pytest.raises(NotApplicableError, match="'top float' is on the top end"):
        cb.frequency(attached, omega=[0.5], equilibrium=equilibrium)


def test_a_mid_line_body_with_rigid_body_data_is_refused():
    """A mid-line body enters as a point mass; one with inertia and stability derivatives
    is refused rather than analysed without its rotations."""
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    body = {
        "kind": "body",
        "at": 100.0,
        "name": "winged",
        "mass": 100.0,
        "inertia": {"xx": 1.0, "yy": 1.0, "zz": 1.0},
        "attachment": 0.1,
        "axis_angle": 0.0,
    }
    attached = _with_cable(case, {**_section(case), "attachments": [body]})
    with pytest.raises(NotApplicableError, match="'winged': a mid-line body enters"):
        cb.frequency(attached, omega=[0.5])
