"""Random composite two-point lines: every answer is an equilibrium, every failure says why.

Lines of 2 to 4 sections (random lengths, weights in water, some buoyant, EA or none,
diameters and drag laws), with 0 to 3 clump weights, floats and mid-line bodies at random
points (a joint or inside a section), between two points in any direction, in still water
or a current at a random heading. Whenever ``cb.statics`` answers:

* every piece, attachment and end is balanced to 1e-9 of its loads
  (:func:`test_line_statics_3d.assert_balanced`, the same independent check as for the
  chosen cases there);
* the tension is positive where the line is suspended (it may fall to 0 on the seabed,
  where friction holds it);
* the line is continuous at every joint and attachment (to 1e-9 of its length: ``shape``
  just below and at the point);
* ``joints`` lists every section joint and attachment once, bottom to top;
* in still water the line lies in the vertical plane of its ends (no load leaves it).

Whenever it does not, it raises a ``NoAnswerError`` (no equilibrium, slack) or an
``InputError`` with a one-line message, never anything else. Half the lines have a seabed
with friction at the anchor's height, where part of the line may rest (tension >= 0 there,
the grounded part level, an attachment resting there held within Coulomb friction).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

import cablebody as cb
from cablebody.errors import InputError, NoAnswerError
from test_line_statics_3d import RTOL, assert_balanced, assert_grounded

RHO, G = 1025.0, 9.81
# A composite 3D solve takes about a second of CPU: 16 examples keep the file near 20 s.
PROPERTY = settings(max_examples=16, deadline=None, suppress_health_check=[HealthCheck.too_slow])

# Random lines may hang below their anchor, rise near the surface or stretch beyond 10 %:
# the statics warns of those limits of the model; they are not under test here.
pytestmark = pytest.mark.filterwarnings("ignore::UserWarning")

LAWS = [
    {"law": "normal-tangential", "normal": 1.2, "tangential": 0.01},
    {"law": "hoerner", "C_a0": 0.035, "K": 1.15},
    {"law": "breslin", "normal": 1.2},
]


@st.composite
def sections(draw) -> list[dict]:
    count = draw(st.integers(2, 4))
    drawn = []
    for _ in range(count):
        diameter = draw(st.floats(0.02, 0.15))
        wet = draw(st.one_of(st.floats(5.0, 1500.0), st.floats(-60.0, -5.0)))
        section = {
            "length": draw(st.floats(20.0, 300.0)),
            "diameter": diameter,
            # heavier than the displaced water by exactly ``wet``, so w' is as drawn
            "mass_per_length": max(wet, 0.0) / G + RHO * math.pi * diameter**2 / 4,
            "weight_in_water": wet,
            "drag": draw(st.sampled_from(LAWS)),
        }
        stiffness = draw(st.one_of(st.none(), st.floats(1e7, 1e10)))
        if stiffness is not None:
            section["axial_stiffness"] = stiffness
        drawn.append(section)
    return drawn


def attachment(kind: str, at: float, size: float) -> dict:
    """A clump weight, float or body at ``at`` (m), its load scaled by ``size`` (N)."""
    if kind == "mass":
        return {"kind": kind, "at": at, "weight": size, "drag_area": 0.5}
    if kind == "float":
        return {"kind": kind, "at": at, "buoyancy": size, "mass": 0.01 * size / G}
    return {
        "kind": kind,
        "at": at,
        "mass": size / G,
        "volume": 0.5 * size / (RHO * G),
        "drag_coefficient": 0.8,
        "reference_area": 0.5,
    }


@st.composite
def composite_lines(draw) -> dict:
    cable = draw(sections())
    length = sum(s["length"] for s in cable)
    joints = list(np.cumsum([s["length"] for s in cable])[:-1])
    candidates = sorted(
        {round(float(p), 6) for p in joints + [k * length / 50 for k in range(1, 50)]}
    )
    points = draw(st.lists(st.sampled_from(candidates), unique=True, max_size=3))
    attachments = [
        attachment(
            draw(st.sampled_from(["mass", "float", "body"])), at, draw(st.floats(100.0, 3e4))
        )
        for at in points
    ]
    seabed = draw(st.booleans())
    reach = draw(st.floats(0.3, 0.95)) * length
    elevation = draw(st.floats(0.1, 1.3) if seabed else st.floats(-1.0, 1.3))
    azimuth = draw(st.floats(-math.pi, math.pi))
    anchor = np.array([0.0, 0.0, -2000.0])
    fairlead = anchor + reach * np.array(
        [
            math.cos(elevation) * math.cos(azimuth),
            math.cos(elevation) * math.sin(azimuth),
            math.sin(elevation),
        ]
    )
    current = draw(
        st.one_of(
            st.just(0.0),
            st.builds(
                lambda speed, heading: {"speed": speed, "heading": heading},
                st.floats(0.05, 1.5),
                st.floats(-math.pi, math.pi),
            ),
        )
    )
    data = {
        "fluid": {"density": RHO, "gravity": G, "current": current},
        "cable": {"sections": cable, "attachments": attachments},
        "ends": {"anchor": [float(v) for v in anchor], "fairlead": [float(v) for v in fairlead]},
    }
    if seabed:
        data["seabed"] = {"friction": draw(st.floats(0.0, 1.0))}
    return data


def check(data: dict):
    """The properties of the module's docstring, for one random line."""
    case = cb.Case.model_validate(data)
    try:
        result = cb.statics(case)
    except (NoAnswerError, InputError) as error:
        message = str(error)
        assert message and "\n" not in message
        return
    line = result.line
    length = line.length
    s = np.linspace(0.0, length, 401)
    rows = result.shape(s)
    assert np.all(np.isfinite(rows))
    grounded = s <= result.length_on_seabed
    assert np.all(rows[3][~grounded] > 0) and np.all(rows[3] >= 0)

    assert_balanced(result)
    assert_grounded(result)

    breaks = sorted({float(b) for b in line.breaks})
    for point in breaks:
        below = result.shape([point - 1e-12 * length])[:3, 0]
        np.testing.assert_allclose(result.shape([point])[:3, 0], below, rtol=0, atol=RTOL * length)

    joints = result.joints
    assert [j.s for j in joints] == sorted(j.s for j in joints)
    names = [j.name for j in joints]
    expected = [f"joint {k}-{k + 1}" for k in range(len(line.sections) - 1)]
    expected += [a.name for a in line.attachments]
    assert sorted(names) == sorted(expected)

    if case.fluid.is_quiescent:
        chord = line.top - line.bottom
        across = np.array([-chord[1], chord[0], 0.0]) / math.hypot(chord[0], chord[1])
        np.testing.assert_allclose(
            across @ (rows[:3] - line.bottom[:, None]), 0.0, atol=RTOL * length
        )


# Found by a local run (and one like it in 80 further random lines): the upper, light
# section (tension 0.4-1.2 kN, the line's largest 62 kN) balances only to 2e-8 of its loads
# at statics.rtol = 1e-11 (8e-9 and 2e-10 at 1e-12, 2e-11 at 1e-13, the quadrature
# unchanged at four times the points): the solver's error follows the line's largest
# tension, not the loads of the piece (issue 10 asks 1e-9 of the loads balanced).
SMALL_LOADS_ON_A_HEAVY_LINE = {
    "fluid": {"density": RHO, "gravity": G, "current": {"speed": 0.6787, "heading": 2.5587}},
    "cable": {
        "sections": [
            {
                "length": 93.104,
                "diameter": 0.10416,
                "mass_per_length": 9.7529,
                "weight_in_water": 10.0,
                "drag": LAWS[0],
            },
            {
                "length": 69.280,
                "diameter": 0.12796,
                "mass_per_length": 120.377,
                "weight_in_water": 1051.59,
                "drag": LAWS[0],
            },
            {
                "length": 100.0,
                "diameter": 0.069448,
                "mass_per_length": 5.1887,
                "weight_in_water": 12.812,
                "drag": LAWS[0],
            },
        ],
        "attachments": [
            {"kind": "mass", "at": 5.2477, "weight": 13121.7, "drag_area": 0.5},
            {"kind": "float", "at": 157.431, "buoyancy": 26727.6, "mass": 27.245},
            {"kind": "mass", "at": 99.706, "weight": 1000.0, "drag_area": 0.5},
        ],
    },
    "ends": {"anchor": [0.0, 0.0, -2000.0], "fairlead": [-28.1954, 43.9117, -2059.8226]},
}


# Found by a local run (5 of 44 random lines in a current): a light section (6.1 N/m)
# under 20 m of a heavy one (1203 N/m), in a current nearly along the line's plane, balanced
# only to 1.2e-9 of its loads at statics.rtol = 1e-11, on a piece that ends where the
# tangent crosses the stream (``v . t = 0``: the drag law's ``|v_t| v_t`` is only C1 there).
# The integrator stepped across that kink (and across a current table's levels it stopped
# at the event by its step's interpolant): restarting it at every kink, and retaking the
# step that found an event up to the event exactly, balances it to 2e-12.
LIGHT_SECTION_ACROSS_A_KINK = {
    "fluid": {"density": RHO, "gravity": G, "current": {"speed": 0.41602, "heading": -2.85886}},
    "cable": {
        "sections": [
            {
                "length": 256.248,
                "diameter": 0.066907,
                "mass_per_length": 4.223412,
                "weight_in_water": 6.078619,
                "drag": LAWS[0],
                "axial_stiffness": 9.75285e9,
            },
            {
                "length": 20.0,
                "diameter": 0.051561,
                "mass_per_length": 124.75914,
                "weight_in_water": 1202.8919,
                "drag": LAWS[0],
                "axial_stiffness": 2.6831e9,
            },
        ],
        "attachments": [],
    },
    "ends": {"anchor": [0.0, 0.0, -2000.0], "fairlead": [85.05005, 1e-9, -2000.0]},
}


# Found by a local run: a small body (net weight 50 N) resting on the slack grounded part
# of a line, in a current. The model has no current on the grounded part (its drag, 54 N,
# would exceed the friction 0.44 x 50 N); the balance check now reads the model so.
BODY_RESTING_IN_A_CURRENT = {
    "fluid": {"density": RHO, "gravity": G, "current": {"speed": 0.51348, "heading": 0.0}},
    "cable": {
        "sections": [
            {
                "length": 259.062,
                "diameter": 0.036139,
                "mass_per_length": 95.865126,
                "weight_in_water": 930.12268,
                "drag": LAWS[2],
            },
            {
                "length": 275.715,
                "diameter": 0.128008,
                "mass_per_length": 13.700920,
                "weight_in_water": 5.0,
                "drag": LAWS[1],
            },
            {
                "length": 199.834,
                "diameter": 0.076421,
                "mass_per_length": 5.211216,
                "weight_in_water": 5.0,
                "drag": LAWS[1],
            },
        ],
        "attachments": [attachment("body", 146.922, 100.0)],
    },
    "ends": {"anchor": [0.0, 0.0, -2000.0], "fairlead": [338.7313, 25.9367, -1860.3525]},
    "seabed": {"friction": 0.435467},
}


def test_light_section_is_balanced_across_a_kink_of_the_drag():
    """The regression of :data:`LIGHT_SECTION_ACROSS_A_KINK`: every piece, cut at the
    kinks, balanced to 1e-9 of its loads."""
    result = cb.statics(cb.Case.model_validate(LIGHT_SECTION_ACROSS_A_KINK))
    assert_balanced(result)


@PROPERTY
@example(data=SMALL_LOADS_ON_A_HEAVY_LINE)
@example(data=LIGHT_SECTION_ACROSS_A_KINK)
@example(data=BODY_RESTING_IN_A_CURRENT)
@given(data=composite_lines())
def test_random_composite_line(data):
    check(data)
