"""Systems in a current: each line solved by the shooting, its end stiffness by
Richardson-extrapolated central differences of its end forces (src/cablebody/system/
current.py, docs/theory/system.md section 6).

Checked against: the one-line case (``cb.statics`` of the same two-point line: the same
solver, so to round-off), central differences of the system's forces on a held body (an
independent difference of the whole assembly, with its own steps), and the symmetry and
the direction of a buoy's drift on three legs.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import cablebody as cb
import cablebody.system as cs
from cablebody.system.forces import Layout, _end_forces, evaluate
from cablebody.system.rotation import turned

from conftest import EXAMPLES

ONE_LINE = EXAMPLES / "chain_mooring_current.toml"  # 428 m of chain in a 0.5 m/s current
ROPE = {
    "diameter": 0.05,
    "mass_per_length": 8.0,
    "axial_stiffness": 5e7,
    "drag": {"law": "normal-tangential", "normal": 1.2, "tangential": 0.01},
}


@pytest.fixture(scope="module")
def one_line():
    """The chain of ``chain_mooring_current.toml`` from its anchor to a free point, pulled
    by the force its fairlead feels there, started 2 m away from it."""
    case = cb.load_case(ONE_LINE)
    expected = cb.statics(case)
    _, force_top = _end_forces(expected)
    anchor, fairlead = case.ends.anchor, case.ends.fairlead
    system = cs.System.model_validate(
        {
            "fluid": case.fluid,
            "points": [
                {"name": "anchor", "type": "fixed", "position": [anchor[0], 0.0, anchor[-1]]},
                {
                    "name": "fairlead",
                    "type": "free",
                    "position": [fairlead[0] + 1.5, 1.0, fairlead[-1] - 1.0],
                    "external_force": list(-force_top),
                },
            ],
            "lines": [{"name": "line", "ends": ["anchor", "fairlead"], "cable": case.cable}],
        }
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the chain sags below its pile anchor (known)
        return expected, cs.statics(system)


def test_one_line_system_in_a_current_is_the_one_line_case(one_line):
    """The free point comes back to the case's fairlead (the force balance at 1e-10 of the
    tension moves it by 1e-10 of the tension over the stiffness, ~1e-9 m; asked 1e-7 m),
    with the case's tensions (1e-9: the same solver at a point 1e-9 m away)."""
    expected, result = one_line
    fairlead = expected.case.ends.fairlead
    np.testing.assert_allclose(
        result.point_positions["fairlead"], [fairlead[0], 0.0, fairlead[-1]], rtol=0, atol=1e-7
    )
    assert result.top_tension("line") == pytest.approx(expected.top_tension, rel=1e-9)
    assert result.bottom_tension("line") == pytest.approx(expected.bottom_tension, rel=1e-9)
    assert result.iterations >= 2  # it did have to move


# --------------------------------------------------------------------------- stiffness
def held_body_system() -> cs.System:
    """A fixed frame holding a rope at a lever of (3, -2, -4) m from an anchor 80 m away
    across a 0.8 m/s current at 30 deg to the line's plane."""
    return cs.System.model_validate(
        {
            "fluid": {"density": 1025.0, "current": {"speed": "0.8 m/s", "heading": "30 deg"}},
            "bodies": [{"name": "frame", "fixed": True, "position": [0, 0, 0, 0.02, -0.03, 0.1]}],
            "points": [
                {"name": "anchor", "type": "fixed", "position": [-80.0, 10.0, -60.0]},
                {"name": "fairlead", "body": "frame", "position": [3.0, -2.0, -4.0]},
            ],
            "lines": [
                {"name": "rope", "ends": ["anchor", "fairlead"], "cable": ROPE | {"length": 110.0}}
            ],
        }
    )


def line_forces(system: cs.System, position) -> np.ndarray:
    """The lines' force and moment on the frame held at ``position``."""
    held = system.with_body_held("frame", position)
    layout = Layout.of(held)
    state = evaluate(held, layout, layout.start(held), jacobian=False)
    return state.line_force[:6]


def test_stiffness_in_a_current_matches_differences_of_the_system():
    """The frame's 6x6 (each line's stiffness by differences of its end forces, mapped
    through the lever with the geometric term) against Richardson's extrapolation of
    central differences of the system's force and moment on the held frame (steps 0.05 m
    and 5e-4 rad, then halved: truncation O(h^4) ~ 1e-9, round-off ~1e-8 of the entries),
    every 3x3 block to 1e-7 of its largest entry (the brief asks 1e-5; measured 5e-11:
    both sides are differences of the same shooting, each within 1e-8 by its own error
    estimate). The matrix is not symmetric (1.3 % in its translation block: drag is a
    follower load), which the comparison sees."""
    system = held_body_system()
    result = cs.statics(system)
    position = np.array(result.body_positions["frame"])
    expected = np.zeros((6, 6))
    for dof in range(6):
        h = 0.05 if dof < 3 else 5e-4

        def central(step, dof=dof):
            moved = [position.copy(), position.copy()]
            for sign, where in zip((1, -1), moved, strict=True):
                if dof < 3:
                    where[dof] += sign * step
                else:
                    where[3:] = turned(position[3:], sign * step * np.eye(3)[dof - 3])
            return (line_forces(system, moved[0]) - line_forces(system, moved[1])) / (2 * step)

        expected[:, dof] = -(4 * central(h / 2) - central(h)) / 3
    actual = result.stiffness["frame"]
    translation = actual[:3, :3]
    assert np.abs(translation - translation.T).max() > 1e-3 * np.abs(translation).max()
    for rows in (slice(0, 3), slice(3, 6)):
        for columns in (slice(0, 3), slice(3, 6)):
            block = expected[rows, columns]
            np.testing.assert_allclose(
                actual[rows, columns], block, rtol=0, atol=1e-7 * np.abs(block).max()
            )


# --------------------------------------------------------------------------- drift
def three_leg_buoy(current: str) -> cs.System:
    """A subsurface buoy (a free point: 30 m^3, 2 t, drag area 10 m^2) on three ropes of
    105 m from anchors 100 m away at headings 0, 120, 240 deg, 50 m down; the current
    along +x."""
    points = [
        {
            "name": "buoy",
            "type": "free",
            "position": [0.0, 0.0, -20.0],
            "mass": 2000.0,
            "volume": 30.0,
            "drag_area": 10.0,
        }
    ]
    lines = []
    for k, heading in enumerate((0.0, 120.0, 240.0), start=1):
        angle = np.radians(heading)
        anchor = [100.0 * np.cos(angle), 100.0 * np.sin(angle), -50.0]
        points.append({"name": f"anchor{k}", "type": "fixed", "position": anchor})
        lines.append(
            {"name": f"rope{k}", "ends": [f"anchor{k}", "buoy"], "type": "rope", "length": 105.0}
        )
    return cs.System.model_validate(
        {
            "fluid": {"density": 1025.0, "current": current},
            "line_types": [{"name": "rope", **ROPE}],
            "points": points,
            "lines": lines,
        }
    )


@pytest.fixture(scope="module")
def drift():
    return cs.statics(three_leg_buoy("0 m/s")), cs.statics(three_leg_buoy("1 m/s"))


def test_buoy_in_a_current_drifts_downstream(drift):
    """In still water the buoy sits on the axis (to 1e-9 m); in the current it moves
    downstream (+x) by far more than the solve's tolerance, stays on y = 0 (the system is
    symmetric about it: 1e-9 m), the leg towards +x slackens and the other two carry the
    same tension (1e-9)."""
    still, flowing = drift
    np.testing.assert_allclose(still.point_positions["buoy"][:2], 0.0, atol=1e-9)
    x, y, _ = flowing.point_positions["buoy"]
    assert x > 1e-3
    assert abs(y) < 1e-9
    tensions = [flowing.top_tension(f"rope{k}") for k in (1, 2, 3)]
    assert tensions[0] < still.top_tension("rope1") < tensions[1]
    assert tensions[1] == pytest.approx(tensions[2], rel=1e-9)


def test_buoy_in_a_current_is_in_balance(drift):
    """The lines' forces on the buoy, its net buoyancy and its drag ``rho C_d A U^2 / 2``
    (1 m/s, 10 m^2) add up to zero, to 1e-9 of the largest (issue: force balance)."""
    _, flowing = drift
    lines = np.zeros(3)
    for name, line in flowing.lines.items():
        bottom, top = _end_forces(line)
        lines += top if flowing.line_tops[name] == "buoy" else bottom
    gravity = flowing.system.fluid.gravity
    buoyancy = (1025.0 * 30.0 - 2000.0) * gravity
    drag = 0.5 * 1025.0 * 10.0 * 1.0**2
    total = lines + np.array([drag, 0.0, buoyancy])
    assert np.abs(total).max() < 1e-9 * buoyancy
