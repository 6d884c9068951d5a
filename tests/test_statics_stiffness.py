"""The end stiffness of a two-point line (``StaticsResult.stiffness()``, issue 13 item 2)
against MoorPy's analytic stiffness, against central differences of ``cb.statics`` with
an end moved, and its identities (symmetry, the sum rule).

MoorPy 1.3.0: a System with the anchor fixed, the fairlead a coupled point and a free
point at every joint and attachment of a composite line (as in
tests/test_moorpy_composite.py); ``System.getCoupledStiffnessA(lines_only=True)`` is the
fairlead's 3x3 stiffness, each line's ``KB`` the inverse of its catenary's analytic
Jacobian (``moorpy.Catenary.catenary``, ``stiffnessB``) turned into 3D with the transverse
term ``H / span``, the free points condensed out (Guyan). It is exact to the catenary's
solve: its lines are re-solved here to 1e-12 m, so the comparison's 1e-9 relative is
limited by neither code (their end forces agree to about 1e-10, test_moorpy_composite).
MoorPy's anchor-end matrices of a grounded line are approximations (its ``stiffnessA``
for a line on the seabed, NaN with friction), so only the fairlead block is compared; the
anchor's are checked against differences of cablebody's own statics.
"""

from __future__ import annotations

import contextlib
import functools
import io
import math
import warnings

import numpy as np
import pytest

import cablebody as cb
from cablebody.errors import NotApplicableError
from cablebody.statics.line_equations import stretches_of
from test_moorpy_composite import CHAIN, DENSITY, GRAVITY, MOORINGS, Mooring, moorpy_friction

from conftest import EXAMPLES

mp = pytest.importorskip("moorpy")

#: Uniform lines besides the composite ones: a chain partly on a frictionless seabed, the
#: same with friction 0.5 (its anchor still in tension), and a suspended chain between two
#: points in mid-water (no seabed in reach).
UNIFORM = {
    "chain_on_seabed": Mooring(((CHAIN, 600.0, None),), (), 560.0, 150.0, -10.0, 0.0),
    "chain_on_seabed_friction": Mooring(((CHAIN, 600.0, None),), (), 560.0, 150.0, -10.0, 0.5),
}
LINES = {**UNIFORM, **MOORINGS}
SUSPENDED = Mooring(((CHAIN, 268.0, None),), (), 250.0, 100.0, -10.0, 0.0)

#: Planes of the line: along +x, and turned 30 degrees in plan.
HEADINGS = {"planar": 0.0, "heading_30": math.radians(30.0)}

MOORPY_RTOL = 1e-9  # of the block's largest entry: both exact to their solves (6e-11 seen)
DIFFERENCE_RTOL = 1e-6  # Richardson-extrapolated central differences (error O(h^4))
STEP = 0.05  # m: the end moved by +-h and +-h/2


def placed(mooring: Mooring, heading: float):
    """Anchor and fairlead ``(x, y, z)`` (m): the fairlead at ``(0, 0, fairlead_z)``."""
    direction = np.array([math.cos(heading), math.sin(heading), 0.0])
    fairlead = np.array([0.0, 0.0, mooring.fairlead_z])
    anchor = fairlead - mooring.span * direction
    anchor[2] = -mooring.depth
    return anchor, fairlead


def case_of(mooring: Mooring, heading: float, seabed: bool = True) -> cb.Case:
    anchor, fairlead = placed(mooring, heading)
    sections = [
        {"length": length, **kind, **({} if own is None else {"friction": own})}
        for kind, length, own in mooring.sections
    ]
    data = {
        "fluid": {"density": DENSITY, "gravity": GRAVITY},
        "cable": {"sections": sections, "attachments": list(mooring.attachments)},
        "ends": {"anchor": anchor.tolist(), "fairlead": fairlead.tolist()},
        "statics": {"rtol": 1e-13},
    }
    if seabed:
        data["seabed"] = {"friction": mooring.friction}
    return cb.Case.model_validate(data)


@functools.cache
def solved(name: str, heading: str):
    if name == "suspended":
        return cb.statics(case_of(SUSPENDED, HEADINGS[heading], seabed=False))
    return cb.statics(case_of(LINES[name], HEADINGS[heading]))


def moorpy_fairlead_stiffness(result, depth: float) -> np.ndarray:
    """The fairlead's 3x3 stiffness of the solved line as a MoorPy System (module
    docstring), built from cablebody's record of it: one MoorPy line per stretch, a free
    point at each break carrying the attachment's net weight there (first guess: the
    equilibrium's joints)."""
    line = result.line
    stretches = stretches_of(line)
    system = mp.System(depth=depth, rho=DENSITY, g=GRAVITY)
    system.addPoint(1, line.bottom)
    for stretch in stretches[:-1]:
        weight = stretch.load.net_weight if stretch.load is not None else 0.0
        mass, volume = max(weight, 0.0) / GRAVITY, max(-weight, 0.0) / (DENSITY * GRAVITY)
        system.addPoint(0, result.shape([stretch.end])[:3, 0], m=mass, v=volume)
    system.addPoint(-1, line.top)
    for k, stretch in enumerate(stretches):
        section = stretch.section
        system.setLineType(
            dnommm=1e3 * section.diameter,
            name=f"section{section.index}",
            mass=section.mass_per_length,
            d_vol=section.diameter,
            EA=section.axial_stiffness,
        )
        length = stretch.end - stretch.start
        system.addLine(length, f"section{section.index}", pointA=k + 1, pointB=k + 2)
    system.initialize()
    with (
        moorpy_friction(line.sections[0].friction),
        warnings.catch_warnings(),
        contextlib.redirect_stdout(io.StringIO()),
    ):
        warnings.simplefilter("ignore")
        system.solveEquilibrium(tol=1e-10, maxIter=500)
        for line in system.lineList:
            line.staticSolve(tol=1e-12)
        return np.array(system.getCoupledStiffnessA(lines_only=True))


def differences(case: cb.Case, end: str) -> np.ndarray:
    """``-d(force_bottom, force_top)/d(r_end)`` (6x3, N/m) by central differences of the
    statics with the end moved by +-h and +-h/2, Richardson-extrapolated (error O(h^4))."""

    def forces(offset):
        ends = {"anchor": list(case.ends.anchor), "fairlead": list(case.ends.fairlead)}
        ends[end] = (np.asarray(ends[end], float) + offset).tolist()
        moved = case.replace({"ends.anchor": ends["anchor"], "ends.fairlead": ends["fairlead"]})
        k = cb.statics(moved).stiffness()
        return np.concatenate([k.force_bottom, k.force_top])

    columns = []
    for axis in np.eye(3):
        wide = (forces(STEP * axis) - forces(-STEP * axis)) / (2 * STEP)
        narrow = (forces(0.5 * STEP * axis) - forces(-0.5 * STEP * axis)) / STEP
        columns.append(-(4 * narrow - wide) / 3)
    return np.column_stack(columns)


# --------------------------------------------------------------------------- tests
@pytest.mark.parametrize("heading", HEADINGS)
@pytest.mark.parametrize("name", [*LINES, "suspended"])
def test_fairlead_block_agrees_with_moorpy(name, heading):
    """The fairlead's 3x3 block equals MoorPy's analytic coupled stiffness to 1e-9 of its
    largest entry (uniform and composite lines, on the seabed with and without friction,
    suspended; in the x-z plane and turned 30 degrees)."""
    result = solved(name, heading)
    depth = 1e4 if name == "suspended" else LINES[name].depth  # no seabed within reach
    theirs = moorpy_fairlead_stiffness(result, depth)
    ours = result.stiffness().top
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=MOORPY_RTOL * np.abs(theirs).max())


@pytest.mark.parametrize("end", ["fairlead", "anchor"])
@pytest.mark.parametrize(
    "name", ["chain_on_seabed_friction", "clump_weight_at_joint", "lazy_wave_floats", "suspended"]
)
def test_stiffness_equals_differences_of_the_statics(name, end):
    """The columns of either end equal Richardson-extrapolated central differences of the
    end forces of ``cb.statics`` with that end moved (h = 0.05 m, line turned 30 degrees),
    to 1e-6 of the largest entry: the anchor's columns check the grounded part's friction
    and the seabed moving with the anchor. Their sum is the sum rule: moving both ends
    together changes no force."""
    result = solved(name, "heading_30")
    matrix = result.stiffness().matrix
    columns = slice(0, 3) if end == "anchor" else slice(3, 6)
    expected = differences(result.case, end)
    scale = np.abs(matrix).max()
    np.testing.assert_allclose(matrix[:, columns], expected, rtol=0, atol=DIFFERENCE_RTOL * scale)


@pytest.mark.parametrize("name", ["chain_on_seabed_friction", "lazy_wave_floats"])
def test_rigid_translation_changes_no_force(name):
    """The sum rule, on differences independent of the matrix's construction: the anchor's
    and the fairlead's difference columns cancel (the seabed moves with the anchor), to
    1e-6 of the largest entry; the matrix annihilates ``[d, d]``."""
    case = solved(name, "heading_30").case
    total = differences(case, "anchor") + differences(case, "fairlead")
    matrix = solved(name, "heading_30").stiffness().matrix
    assert np.abs(total).max() <= DIFFERENCE_RTOL * np.abs(matrix).max()
    shift = np.array([0.3, -0.2, 0.5])
    np.testing.assert_allclose(matrix @ np.concatenate([shift, shift]), 0.0, atol=1e-9)


@pytest.mark.parametrize("heading", HEADINGS)
def test_suspended_line_is_symmetric_and_restoring(heading):
    """A line suspended from end to end in still water: the 6x6 is symmetric (to 1e-12 of
    its largest entry: round-off of the inverse) and positive semi-definite, with the
    rigid translations as its null space (3 zero eigenvalues)."""
    matrix = solved("suspended", heading).stiffness().matrix
    scale = np.abs(matrix).max()
    np.testing.assert_allclose(matrix, matrix.T, rtol=0, atol=1e-12 * scale)
    eigenvalues = np.linalg.eigvalsh(0.5 * (matrix + matrix.T))
    assert eigenvalues.min() >= -1e-10 * scale
    assert np.sum(np.abs(eigenvalues) <= 1e-10 * scale) == 3


def test_grounded_frictionless_fairlead_block_is_symmetric():
    """On a frictionless seabed the fairlead's block is symmetric (to 1e-12 relative);
    with friction it is not (Coulomb friction is not conservative: MoorPy's agrees)."""
    plain = solved("chain_on_seabed", "heading_30").stiffness().top
    rough = solved("chain_on_seabed_friction", "heading_30").stiffness().top
    np.testing.assert_allclose(plain, plain.T, rtol=0, atol=1e-12 * np.abs(plain).max())
    assert np.abs(rough - rough.T).max() > 1e-6 * np.abs(rough).max()


def test_transverse_stiffness_is_tension_over_span():
    """Across the line's plane the fairlead's stiffness is ``H / span`` (the plane turns
    about the anchor's vertical), and the plane's other terms do not couple to it."""
    result = solved("clump_weight_at_joint", "heading_30")
    k = result.stiffness()
    across = np.array([-math.sin(HEADINGS["heading_30"]), math.cos(HEADINGS["heading_30"]), 0.0])
    horizontal = math.hypot(*k.force_top[:2])
    span = MOORINGS["clump_weight_at_joint"].span
    assert across @ k.top @ across == pytest.approx(horizontal / span, rel=1e-12)
    np.testing.assert_allclose(k.top @ across, horizontal / span * across, atol=1e-9)


def test_end_forces_are_the_results():
    """``force_bottom`` and ``force_top`` are the line's pull on its supports: for a
    hanging line, the fairlead is pulled down and towards the anchor."""
    result = solved("suspended", "planar")
    k = result.stiffness()
    assert k.force_top[2] < 0 and k.force_top[0] < 0  # the anchor is towards -x
    np.testing.assert_allclose(k.force_top[[0, 2]], result.top_force, rtol=1e-15)
    np.testing.assert_allclose(k.force_bottom[[0, 2]], result.bottom_force, rtol=1e-15)


@pytest.mark.parametrize("example", ["hopland_HA_0.566.toml", "chain_mooring_current.toml"])
def test_stiffness_needs_a_two_point_line_in_still_water(example):
    """A towed line and a line in a current: one-line NotApplicableErrors."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = cb.statics(cb.load_case(EXAMPLES / example))
    with pytest.raises(NotApplicableError, match=r"two-point|still water"):
        result.stiffness()
