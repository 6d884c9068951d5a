"""The statics of a system against itself and against one-line cases: the analytic 6x6
mooring stiffness against central differences of the system's equilibrium, its symmetry,
a one-line system against today's two-point case, offset curves, failure reports.

The finite differences hold the body at displaced positions (``System.with_body_held``),
let the free points find their equilibrium, and difference the lines' force and moment on
the body: ``K[:, j] = -dF/dq_j``, a rotation being a small earth-frame rotation vector
(``rotation.turned``). Richardson's extrapolation of two central differences (steps h and
h/2) leaves a truncation error O(h^4): with h = 0.04 m and 4e-4 rad, about 1e-9 of the
entries here, and a round-off error of (force accuracy ~1e-10 of the largest force)/h,
about 1e-8 of them: both well inside the issue's 1e-6.
"""

from __future__ import annotations

import numpy as np
import pytest

import cablebody as cb
import cablebody.system as cs
from cablebody.statics.stiffness import line_stiffness
from cablebody.system.rotation import cross_matrix, turned

from conftest import EXAMPLES

RTOL = 1e-6  # issue 13: stiffness against central differences
STEPS = (0.04, 4e-4)  # m, rad: the finite-difference steps (module docstring)

BLOCKS = [(slice(0, 3), slice(0, 3)), (slice(0, 3), slice(3, 6)), (slice(3, 6), slice(0, 3))]
BLOCKS.append((slice(3, 6), slice(3, 6)))


def held_force(system: cs.System, body: str, position) -> np.ndarray:
    """The lines' force and moment on ``body`` held at ``position`` (free points in
    equilibrium)."""
    return cs.statics(system.with_body_held(body, position)).line_forces[body]


def displaced(position: np.ndarray, dof: int, step: float) -> np.ndarray:
    """``position`` moved by ``step`` along translation ``dof`` (0-2) or turned by
    ``step`` about the earth axis ``dof - 3`` (3-5)."""
    moved = position.copy()
    if dof < 3:
        moved[dof] += step
    else:
        moved[3:] = turned(position[3:], step * np.eye(3)[dof - 3])
    return moved


def richardson_stiffness(system: cs.System, body: str, position: np.ndarray) -> np.ndarray:
    stiffness = np.zeros((6, 6))
    for dof in range(6):
        h = STEPS[0] if dof < 3 else STEPS[1]

        def central(step, dof=dof):
            plus = held_force(system, body, displaced(position, dof, step))
            minus = held_force(system, body, displaced(position, dof, -step))
            return (plus - minus) / (2 * step)

        stiffness[:, dof] = -(4 * central(h / 2) - central(h)) / 3
    return stiffness


FILES = ["system_buoy_three_legs", "system_oc4_semisubmersible"]


@pytest.fixture(scope="module", params=FILES)
def equilibrium(request):
    system = cs.load_system(EXAMPLES / f"{request.param}.toml")
    return cs.statics(system)


def test_stiffness_matches_central_differences(equilibrium):
    """Every block of the analytic 6x6 to 1e-6 of its largest entry (the buoy's has free
    points to condense; the semi-submersible is loaded in surge, sway and yaw, so its
    angles and the geometric term are not zero)."""
    (body,) = equilibrium.system.bodies
    position = np.array(equilibrium.body_positions[body.name])
    expected = richardson_stiffness(equilibrium.system, body.name, position)
    actual = equilibrium.stiffness[body.name]
    for rows, columns in BLOCKS:
        block = expected[rows, columns]
        np.testing.assert_allclose(
            actual[rows, columns], block, rtol=0, atol=RTOL * np.abs(block).max()
        )


def test_stiffness_asymmetry_is_the_moment_of_the_lines(equilibrium):
    """``K - K^T`` is ``[M]_x`` in the rotation block, ``M`` the lines' moment on the body
    (the geometric term ``-[F]_x [r]_x`` of each line force ``F`` at lever ``r``: its
    antisymmetric part is ``[r x F]_x / 2``), and zero elsewhere: the lines' own end
    stiffness is symmetric (suspended or frictionless on the seabed). To 1e-9 of the
    rotation block (round-off of sums of products of order 1e9 N m/rad)."""
    (body,) = equilibrium.system.bodies
    stiffness = equilibrium.stiffness[body.name]
    expected = np.zeros((6, 6))
    expected[3:, 3:] = cross_matrix(equilibrium.line_forces[body.name][3:])
    scale = np.abs(stiffness[3:, 3:]).max()
    np.testing.assert_allclose(stiffness - stiffness.T, expected, rtol=0, atol=1e-9 * scale)


def test_unloaded_spar_stiffness_is_symmetric():
    """OC3 in still water with no load: the lines' moment on the spar vanishes by symmetry,
    so its stiffness is symmetric (to 1e-9 of the largest entry of each block)."""
    result = cs.statics(cs.load_system(EXAMPLES / "system_oc3_hywind.toml"))
    stiffness = result.stiffness["spar"]
    for rows, columns in BLOCKS:
        scale = max(np.abs(stiffness[rows, columns]).max(), np.abs(stiffness[columns, rows]).max())
        np.testing.assert_allclose(
            stiffness[rows, columns], stiffness[columns, rows].T, rtol=0, atol=1e-9 * scale
        )


# --------------------------------------------------------------------------- one line
ONE_LINE_CASE = EXAMPLES / "mooring_two_point_seabed.toml"


def one_line_system(fairlead_on_body: bool) -> cs.System:
    """``mooring_two_point_seabed.toml`` as a system: its anchor, its fairlead (fixed, or
    on a fixed body at (0, 0, -2) whose reference point is 2 m above it), its cable."""
    case = cb.load_case(ONE_LINE_CASE)
    fairlead = {"name": "fairlead", "type": "fixed", "position": [0.0, 0.0, -2.0]}
    bodies = []
    if fairlead_on_body:
        fairlead = {"name": "fairlead", "body": "vessel", "position": [0.0, 0.0, -2.0]}
        bodies = [{"name": "vessel", "fixed": True, "position": [0, 0, 0, 0, 0, 0]}]
    return cs.System.model_validate(
        {
            "fluid": case.fluid,
            "seabed": {"depth": 80.0, "friction": case.seabed.friction},
            "bodies": bodies,
            "points": [
                {"name": "anchor", "type": "fixed", "position": [-200.0, 0.0, -80.0]},
                fairlead,
            ],
            "lines": [{"name": "line", "ends": ["fairlead", "anchor"], "cable": case.cable}],
        }
    )


def test_one_line_system_is_the_two_point_case():
    """A system of one line between fixed points is the two-point case (same solver): end
    tensions and length on the seabed to round-off (1e-12 relative), its top found at the
    fairlead although listed second."""
    expected = cb.statics(cb.load_case(ONE_LINE_CASE))
    result = cs.statics(one_line_system(fairlead_on_body=False))
    assert result.line_tops["line"] == "fairlead"
    line = result.lines["line"]
    assert line.top_tension == pytest.approx(expected.top_tension, rel=1e-12)
    assert line.bottom_tension == pytest.approx(expected.bottom_tension, rel=1e-12)
    assert line.length_on_seabed == pytest.approx(expected.length_on_seabed, rel=1e-12)


def test_one_line_body_stiffness_is_the_line_end_stiffness():
    """A fixed body holding one line at lever ``r``: its translation block is the line's
    top stiffness, its coupling block ``-K [r]_x`` and its rotation block
    ``-[r]_x K [r]_x - [F]_x [r]_x`` (docs/theory/system.md eq. 3.2), to round-off."""
    expected = line_stiffness(cb.statics(cb.load_case(ONE_LINE_CASE)))
    result = cs.statics(one_line_system(fairlead_on_body=True))
    stiffness = result.stiffness["vessel"]
    top = expected.top
    lever = cross_matrix([0.0, 0.0, -2.0])
    scale = np.abs(top).max()
    np.testing.assert_allclose(stiffness[:3, :3], top, rtol=0, atol=1e-12 * scale)
    np.testing.assert_allclose(stiffness[:3, 3:], -top @ lever, rtol=0, atol=1e-12 * scale)
    rotation = -lever @ top @ lever - cross_matrix(expected.force_top) @ lever
    np.testing.assert_allclose(stiffness[3:, 3:], rotation, rtol=0, atol=1e-12 * scale * 4)
    np.testing.assert_allclose(result.line_forces["vessel"][:3], expected.force_top, rtol=1e-12)


# --------------------------------------------------------------------------- offsets
def test_offset_curve_is_odd_across_a_plane_of_symmetry():
    """OC3 moved in sway (heading 90 deg): the system is symmetric about y = 0, so the
    restoring force is odd in the offset and the tensions of lines 2 and 3 swap (1e-9
    relative: each point is solved to 1e-10)."""
    system = cs.load_system(EXAMPLES / "system_oc3_hywind.toml")
    curve = cs.offset_curve(system, "spar", [-20.0, -5.0, 0.0, 5.0, 20.0], heading=np.pi / 2)
    force = curve["restoring_force"].values
    np.testing.assert_allclose(force, -force[::-1], rtol=0, atol=1e-9 * np.abs(force).max())
    assert force[-1] < 0 < force[0]  # restoring
    tension = curve["top_tension"]
    np.testing.assert_allclose(
        tension.sel(line="line2").values, tension.sel(line="line3").values[::-1], rtol=1e-9
    )


def test_offset_curve_slope_is_the_stiffness():
    """The slope of the surge restoring force at zero offset (Richardson of central
    differences, 0.5 m and 0.25 m) is minus the surge stiffness at the held position, to
    1e-6 (truncation O(h^4) ~ 1e-9)."""
    system = cs.load_system(EXAMPLES / "system_oc3_hywind.toml")
    steps = [-0.5, -0.25, 0.0, 0.25, 0.5]
    curve = cs.offset_curve(system, "spar", steps)
    force = curve["restoring_force"].values
    slope = (4 * (force[3] - force[1]) / 0.5 - (force[4] - force[0]) / 1.0) / 3
    assert -slope == pytest.approx(float(curve["mooring_stiffness"][2, 0, 0]), rel=RTOL)


# --------------------------------------------------------------------------- failures
def test_no_convergence_names_the_coordinate():
    system = cs.load_system(EXAMPLES / "system_oc4_semisubmersible.toml")
    with pytest.raises(cs.SystemEquilibriumError, match=r"after 1 Newton iterations.*body 'semi'"):
        cs.statics(system, max_iterations=1)


def test_unknown_override_is_refused():
    system = cs.load_system(EXAMPLES / "system_oc3_hywind.toml")
    with pytest.raises(cb.InputError, match=r"unknown option 'tolerance'.*max_iterations"):
        cs.statics(system, tolerance=1e-3)


def test_restricted_dofs_give_the_symmetric_equilibrium():
    """OC3 pushed in surge is symmetric about y = 0, so sway, roll and yaw stay zero: the
    spar free in surge, heave and pitch only (``dofs``) finds the same equilibrium as free
    in six, to the solve's tolerance (1e-9 m, 1e-12 rad)."""
    system = cs.load_system(EXAMPLES / "system_oc3_hywind.toml")
    pushed = system.body("spar").model_copy(update={"external_force": (1e6, 0.0, 0.0)})
    free = cs.statics(system.with_sections(bodies=[pushed]))
    planar = pushed.model_copy(update={"dofs": ("x", "z", "pitch")})
    restricted = cs.statics(system.with_sections(bodies=[planar]))
    np.testing.assert_allclose(
        restricted.body_positions["spar"][:3], free.body_positions["spar"][:3], atol=1e-9
    )
    np.testing.assert_allclose(
        restricted.body_positions["spar"][3:], free.body_positions["spar"][3:], atol=1e-12
    )


def test_a_line_below_the_seabed_is_warned_of():
    """The buoy's ropes made 40 m longer sag from their floats below the seabed, which
    only a line anchored on it can touch: the statics says so, naming the line."""
    system = cs.load_system(EXAMPLES / "system_buoy_three_legs.toml")
    longer = [
        line.model_copy(update={"length": line.length + 40.0}) if line.type == "rope" else line
        for line in system.lines
    ]
    with pytest.warns(
        cs.SystemSeabedWarning, match=r"line 'rope1' reaches z = .* below the seabed"
    ):
        cs.statics(system.with_sections(lines=longer))


# --------------------------------------------------------------------------- quick lines
def two_point_system(anchor, fairlead, seabed_depth, **cable) -> cs.System:
    """One uniform line between two fixed points (the anchor on a seabed if given)."""
    data = {
        "fluid": {"density": 1025.0},
        "points": [
            {"name": "anchor", "type": "fixed", "position": anchor},
            {"name": "fairlead", "type": "fixed", "position": fairlead},
        ],
        "lines": [{"name": "line", "ends": ["anchor", "fairlead"], "cable": cable}],
    }
    if seabed_depth is not None:
        data["seabed"] = {"depth": seabed_depth, "friction": cable.pop("seabed_friction", 0.0)}
    return cs.System.model_validate(data)


CHAIN = {"diameter": 0.076, "mass_per_length": 110.0, "axial_stiffness": 6e8}
QUICK_LINES = {
    "grounded": ([-400.0, 30.0, -100.0], [0.0, 0.0, -2.0], 100.0, {"length": 420.0}),
    "grounded_friction": (
        [-400.0, 30.0, -100.0],
        [0.0, 0.0, -2.0],
        100.0,
        {"length": 420.0, "seabed_friction": 0.8},
    ),
    "suspended": ([-300.0, -50.0, -100.0], [0.0, 0.0, -2.0], None, {"length": 360.0}),
    "buoyant": (
        [-100.0, 20.0, -100.0],
        [0.0, 0.0, -20.0],
        None,
        {"length": 150.0, "diameter": 0.5, "mass_per_length": 60.0},
    ),
}


@pytest.mark.parametrize("name", list(QUICK_LINES))
def test_quick_line_is_the_full_line(name):
    """The Newton iterations' closed-form line (``forces._quick_line``) gives the same end
    forces and 6x6 end stiffness as the line's two-point ``StaticsResult`` and its
    ``line_stiffness`` (the same closed form: to 1e-12 of the largest entry)."""
    from cablebody.system import forces

    anchor, fairlead, depth, cable = QUICK_LINES[name]
    system = two_point_system(anchor, fairlead, depth, **{**CHAIN, **cable})
    positions = {point.name: np.array(point.position, float) for point in system.points}
    record = forces._uniform_record(system, "line")
    quick, operator = forces._quick_line(system, 0, positions, record)
    result = forces._solve_line(system, 0, positions).result
    expected = line_stiffness(result)
    assert (result.length_on_seabed > 0) == name.startswith("grounded")
    scale = np.abs(expected.matrix).max()
    np.testing.assert_allclose(operator.matrix, expected.matrix, rtol=0, atol=1e-12 * scale)
    for mine, theirs in ((operator.force_bottom, expected.force_bottom),
                         (operator.force_top, expected.force_top)):  # fmt: skip
        np.testing.assert_allclose(mine, theirs, rtol=0, atol=1e-12 * result.top_tension)
    assert quick.top_tension == pytest.approx(result.top_tension, rel=1e-12)
    assert quick.bottom_tension == pytest.approx(result.bottom_tension, rel=1e-12)
