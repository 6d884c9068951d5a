"""Composite two-point lines in still water: cablebody's statics against a MoorPy System,
run side by side (issue 10, "How it must be shown").

MoorPy 1.3.0 (NREL) solves a mooring ``System``: uniform lines, each an elastic catenary
(``moorpy.Catenary.catenary``), joined at points; the positions of the free points are
found by Newton iterations on the System's analytic stiffness (``solveEquilibrium``). A
composite line is built here as one MoorPy line per uniform stretch, joined at free points
at every section joint and attachment: a clump weight is a free point with mass (and
volume), a float one with volume. ``Line.fA`` and ``Line.fB`` are the forces of a line on
its ends A (lower) and B (upper), 3-vectors in the earth frame, as cablebody's
``T t(0)`` on the anchor and ``-T t(L)`` on the fairlead (``t`` the unit tangent, bottom
to top).

MoorPy's statics has no current on its lines (its current is a tilted weight, PEERS.md),
so every line here is in still water. What MoorPy does, read from its source, and how
these tests meet it:

* ``Line.staticSolve`` overwrites the friction coefficient given to ``System.addLine``
  (``cb``) with the height of end A above the seabed (0 when it rests on it), so a System
  solves every grounded line frictionless. :func:`moorpy_friction` restores it for the
  grounded line: MoorPy's catenary is called with ``CB`` = the coefficient where MoorPy
  passes ``CB = 0`` (end A on the seabed: here only the anchor's line).
* A free point less than ``Point.zTol`` (2 m) above the seabed is partly carried by it (a
  smoothed contact) when it is heavy: every clump weight is checked to hang higher.
* A free point gets its whole buoyancy more than 1 m below the surface (``zSpan``).
* The weight in water is ``(m - rho pi d^2 / 4) g`` (from a line type's mass and
  ``d_vol``), as cablebody derives it from the mass and diameter when no
  ``weight_in_water`` is given.

Tolerances: MoorPy's equilibrium is solved to ``tol = 1e-10`` m on the point positions
(its catenaries to ``1e-12`` m); the residual force on every free point is checked below
1e-9 of the fairlead tension, so MoorPy's own error is far below the 1e-6 asked of the
comparison, which is then limited by neither code's tolerance.
"""

from __future__ import annotations

import contextlib
import functools
import io
import itertools
import math
import os
import warnings
from dataclasses import dataclass

import numpy as np
import pytest

import cablebody as cb

os.environ.setdefault("PYTHONBREAKPOINT", "0")  # MoorPy calls breakpoint() (PEERS.md)
mp = pytest.importorskip("moorpy")
moorpy_line = pytest.importorskip("moorpy.line")

DENSITY, GRAVITY = 1025.0, 9.81
RTOL = 1e-6  # issue 10: end forces to 1e-6
MOORPY_TOL = 1e-10  # m, MoorPy's equilibrium tolerance on point positions
MOORPY_RESIDUAL = 1e-9  # of the fairlead tension: the check that MoorPy converged

# Line types (mass per length kg/m, diameter m, EA N): a studless chain and a steel wire.
CHAIN = {"diameter": 0.09, "mass_per_length": 80.0, "axial_stiffness": 3e9}
WIRE = {"diameter": 0.07, "mass_per_length": 40.0, "axial_stiffness": 6e8}


@dataclass(frozen=True)
class Mooring:
    """A composite two-point line, as plain numbers both codes are built from.

    ``sections``: (line type, length m, own seabed friction or None) bottom to top;
    ``attachments``: case-file attachments; the anchor on the seabed ``depth`` m down,
    the fairlead ``span`` m away horizontally at height ``fairlead_z``; ``friction``: the
    ``[seabed]`` coefficient.
    """

    sections: tuple
    attachments: tuple
    span: float
    depth: float
    fairlead_z: float
    friction: float

    @property
    def length(self) -> float:
        return math.fsum(length for _, length, _ in self.sections)

    @property
    def grounded_friction(self) -> float:
        """The coefficient of the bottom section, the one that rests on the seabed."""
        own = self.sections[0][2]
        return self.friction if own is None else own


MOORINGS = {
    # 300 m of chain (about 226 m of it on the seabed, its own friction 0.8 against the
    # [seabed] 0.3), 250 m of wire, 30 m of chain; the chain-wire joint 10 m up.
    "chain_wire_chain_friction": Mooring(
        sections=((CHAIN, 300.0, 0.8), (WIRE, 250.0, None), (CHAIN, 30.0, None)),
        attachments=(),
        span=545.0,
        depth=150.0,
        fairlead_z=-10.0,
        friction=0.3,
    ),
    # A 2 t clump weight (0.25 m^3) at the chain-wire joint, hanging 9 m above the seabed.
    "clump_weight_at_joint": Mooring(
        sections=((CHAIN, 250.0, None), (WIRE, 300.0, None), (CHAIN, 30.0, None)),
        attachments=({"kind": "mass", "at": 250.0, "mass": 2000.0, "volume": 0.25},),
        span=551.0,
        depth=150.0,
        fairlead_z=-10.0,
        friction=0.0,
    ),
    # Lazy wave: three floats of 1.5 m^3 inside the wire section, 50-70 m along it from
    # the chain-wire joint: the line rises to a hog bend among them, falls to a sag bend
    # beyond them and climbs to the fairlead.
    "lazy_wave_floats": Mooring(
        sections=((CHAIN, 100.0, None), (WIRE, 200.0, None)),
        attachments=tuple(
            {"kind": "float", "at": at, "volume": 1.5, "name": f"float {k}"}
            for k, at in enumerate((150.0, 160.0, 170.0), start=1)
        ),
        span=200.0,
        depth=100.0,
        fairlead_z=-10.0,
        friction=0.0,
    ),
}

#: Where the line lies: the heading of the anchor-to-fairlead plane (rad, from +x towards
#: +y) and the fairlead's (x, y). ``planar`` is written with 2-value points.
PLACEMENTS = {
    "planar": (0.0, (0.0, 0.0)),
    "heading_30": (math.radians(30.0), (40.0, -25.0)),
    "heading_210": (math.radians(210.0), (-15.0, 60.0)),
}
CASES = [(mooring, placement) for mooring in MOORINGS for placement in PLACEMENTS]


def ends(mooring: Mooring, placement: str) -> tuple[np.ndarray, np.ndarray]:
    """Anchor and fairlead ``(x, y, z)``, m."""
    heading, (x0, y0) = PLACEMENTS[placement]
    direction = np.array([math.cos(heading), math.sin(heading), 0.0])
    fairlead = np.array([x0, y0, mooring.fairlead_z])
    anchor = fairlead - mooring.span * direction
    anchor[2] = -mooring.depth
    return anchor, fairlead


# --------------------------------------------------------------------------- cablebody
@functools.cache
def cablebody_result(name: str, placement: str):
    """``cb.statics`` of the mooring, as a case file gives it (2-value points in plane)."""
    mooring = MOORINGS[name]
    anchor, fairlead = ends(mooring, placement)
    points = (anchor, fairlead)
    if placement == "planar":
        points = tuple([float(p[0]), float(p[2])] for p in points)
    else:
        points = tuple([float(v) for v in p] for p in points)
    sections = [
        {"length": length, **kind, **({} if own is None else {"friction": own})}
        for kind, length, own in mooring.sections
    ]
    case = cb.Case.model_validate(
        {
            "fluid": {"density": DENSITY, "gravity": GRAVITY},
            "cable": {"sections": sections, "attachments": list(mooring.attachments)},
            "ends": {"anchor": points[0], "fairlead": points[1]},
            "seabed": {"friction": mooring.friction},
        }
    )
    return cb.statics(case)


def end_forces(result) -> tuple[np.ndarray, np.ndarray]:
    """Forces of the line on the anchor and on the fairlead, N (3-vectors)."""
    bottom, top = result.shape([0.0, result.line.length]).T
    return bottom[3] * bottom[4:7], -top[3] * top[4:7]


# --------------------------------------------------------------------------- MoorPy
@contextlib.contextmanager
def moorpy_friction(coefficient: float):
    """Give the grounded line its seabed friction in a MoorPy System (see the module's
    docstring): MoorPy's catenary gets ``CB = coefficient`` where MoorPy passes ``CB = 0``
    (end A on the seabed)."""
    catenary = moorpy_line.catenary

    def with_friction(*args, CB=0.0, **kwargs):
        return catenary(*args, CB=coefficient if CB == 0 else CB, **kwargs)

    moorpy_line.catenary = with_friction
    try:
        yield
    finally:
        moorpy_line.catenary = catenary


@dataclass(frozen=True)
class MoorPySolution:
    """What the comparison reads from a solved System, in the earth frame (N, m)."""

    anchor_force: np.ndarray
    fairlead_force: np.ndarray
    joints: list  # (s, position, tension below, tension above), bottom to top
    length_on_seabed: float


@functools.cache
def moorpy_solution(name: str, placement: str) -> MoorPySolution:
    """The mooring as a MoorPy System: one line per stretch between joints and
    attachments, free points at them (first guess: on the chord at their share of the
    length)."""
    mooring = MOORINGS[name]
    anchor, fairlead = ends(mooring, placement)
    starts = np.cumsum([0.0] + [length for _, length, _ in mooring.sections])
    cuts = {float(s): (0.0, 0.0) for s in starts[1:-1]}
    for attachment in mooring.attachments:
        cuts[float(attachment["at"])] = (attachment.get("mass", 0.0), attachment["volume"])
    cuts = dict(sorted(cuts.items()))
    system = mp.System(depth=mooring.depth, rho=DENSITY, g=GRAVITY)
    system.addPoint(1, anchor)
    free = [
        system.addPoint(0, anchor + s / mooring.length * (fairlead - anchor), m=mass, v=volume)
        for s, (mass, volume) in cuts.items()
    ]
    system.addPoint(1, fairlead)
    edges = [0.0, *cuts, mooring.length]
    for k, (lower, upper) in enumerate(itertools.pairwise(edges)):
        index = int(np.searchsorted(starts, 0.5 * (lower + upper)) - 1)
        kind = mooring.sections[index][0]
        name = f"section{index}"
        system.setLineType(  # MoorPy derives the weight in water from mass and d_vol
            dnommm=1e3 * kind["diameter"],
            name=name,
            mass=kind["mass_per_length"],
            d_vol=kind["diameter"],
            EA=kind["axial_stiffness"],
        )
        system.addLine(upper - lower, name, pointA=k + 1, pointB=k + 2)
    system.initialize()
    with (
        moorpy_friction(mooring.grounded_friction),
        warnings.catch_warnings(),
        contextlib.redirect_stdout(io.StringIO()),  # MoorPy prints its Newton diagnostics
    ):
        warnings.simplefilter("ignore")  # numpy's RankWarning from MoorPy's step control
        system.solveEquilibrium(tol=MOORPY_TOL, maxIter=500)
    lines = system.lineList
    tension = np.linalg.norm(lines[-1].fB)
    residual = max(np.abs(p.getForces(xyz=True)).max() for p in free)
    assert residual < MOORPY_RESIDUAL * tension, f"MoorPy did not converge ({residual} N)"
    for point in free:
        if point.m > 0:  # a clump within zTol of the seabed would be partly carried by it
            assert point.r[2] > -mooring.depth + point.zTol
    joints = [
        (s, np.array(point.r), np.linalg.norm(below.fB), np.linalg.norm(above.fA))
        for s, point, below, above in zip(cuts, free, lines[:-1], lines[1:], strict=True)
    ]
    return MoorPySolution(
        anchor_force=np.array(lines[0].fA),
        fairlead_force=np.array(lines[-1].fB),
        joints=joints,
        length_on_seabed=float(lines[0].LBot),
    )


# --------------------------------------------------------------------------- tests
@pytest.mark.parametrize(("name", "placement"), CASES)
def test_end_forces_agree_with_moorpy(name, placement):
    """Anchor and fairlead forces, three components each, within 1e-6 of that end's
    force (the issue's tolerance; MoorPy's residual is below 1e-9, checked)."""
    theirs = moorpy_solution(name, placement)
    anchor, fairlead = end_forces(cablebody_result(name, placement))
    for ours, expected in ((anchor, theirs.anchor_force), (fairlead, theirs.fairlead_force)):
        np.testing.assert_allclose(ours, expected, rtol=0, atol=RTOL * np.linalg.norm(expected))


@pytest.mark.parametrize(("name", "placement"), CASES)
def test_joints_agree_with_moorpy(name, placement):
    """Every section joint and attachment (MoorPy's free points): position within 1e-6
    of the line's length, and the tensions just below and above within 1e-6 of the
    fairlead tension (at a clump or float they differ by its load). A joint that carries
    an attachment is two of cablebody's ``joints`` at the same ``s``, bottom to top: the
    tension below the first and above the last are MoorPy's."""
    mooring = MOORINGS[name]
    theirs = moorpy_solution(name, placement)
    joints = cablebody_result(name, placement).joints
    scale = np.linalg.norm(theirs.fairlead_force)
    assert sorted({joint.s for joint in joints}) == pytest.approx([s for s, *_ in theirs.joints])
    for s, position, below, above in theirs.joints:
        here = [joint for joint in joints if joint.s == pytest.approx(s)]
        for joint in here:
            np.testing.assert_allclose(joint.position, position, rtol=0, atol=RTOL * mooring.length)
        assert here[0].tension_below == pytest.approx(below, rel=0, abs=RTOL * scale)
        assert here[-1].tension_above == pytest.approx(above, rel=0, abs=RTOL * scale)


@pytest.mark.parametrize(("name", "placement"), CASES)
def test_length_on_seabed_agrees_with_moorpy(name, placement):
    """The bottom chain's grounded length (MoorPy's ``LBot``), within 1e-6 of the line's
    length; it lies inside the bottom section (MoorPy's other lines are suspended)."""
    mooring = MOORINGS[name]
    theirs = moorpy_solution(name, placement).length_on_seabed
    ours = cablebody_result(name, placement)
    assert 0 < theirs < mooring.sections[0][1]
    assert ours.length_on_seabed == pytest.approx(theirs, rel=0, abs=RTOL * mooring.length)


@pytest.mark.parametrize("placement", ["planar", "heading_30"])
def test_lazy_wave_has_its_hog_and_sag(placement):
    """The floats make the lazy wave the case is named for: along the line the height
    rises to a hog bend among the floats, falls to a sag bend above them, and climbs to
    the fairlead (checked on MoorPy's free points and cablebody's shape alike)."""
    theirs = moorpy_solution("lazy_wave_floats", placement)
    float_heights = [position[2] for s, position, *_ in theirs.joints if s > 100.0]
    assert float_heights[1] > max(float_heights[0], float_heights[2])  # hog at the middle
    result = cablebody_result("lazy_wave_floats", placement)
    s = np.linspace(170.0, result.line.length, 401)
    z = result.shape(s)[2]
    sag = int(np.argmin(z))
    assert 0 < sag < s.size - 1  # the lowest point above the floats is inside: a sag bend
