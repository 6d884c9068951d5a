"""A line in a current across its plane: cablebody's statics against MoorDyn run to a
steady state, at several segment counts (issue 10, "How it must be shown").

The line: 130 m of wire (50 mm, 8 kg/m, EA 1e8 N; normal drag 1.2, skin friction 0.008
on the perimeter) between an anchor 100 m down and a fairlead 10 m down, 80 m away at a
heading of 30 deg; a uniform current of 1 m/s flows at 75 deg, 45 deg to the line's
vertical plane, and pushes it out of that plane. Both ends are fixed.

MoorDyn 2.7 (the C++ library's Python wrapper, PEERS.md) is a lumped-mass model: N
segments, the weight and drag of half a segment at each end node. Its current is set with
``Currents = 1`` and a ``current_profile.txt`` beside the input file (MoorDyn's docs,
"Water Kinematics"), uniform here. Its initial-condition solver finds the still-water
shape (with its defaults it stopped after 4 s of pseudo-time, 2.3 m/s^2 from rest, and the
first time steps from there blew up: it runs to ``TmaxIC = 60`` s here); the time
integration (RK2, critical internal damping ``BA = -1``, a step below
segment length / sqrt(EA/m)) then runs until the end forces change by less than 1e-8 of
their size over 10 s. A fixed point reports no force (PEERS.md), so the force on each
support is the net force on the line's end node (``GetLineNodeForce``: its segment's
tension with half a segment's weight and drag), which at rest is what the support holds.

One difference of model, far below MoorDyn's discretisation error at 40 segments
(about 6e-4 of the end forces): MoorDyn takes the drag per unstretched length, cablebody
per stretched length (docs/theory/statics.md section 3), a relative difference of the
strain, under 1e-4 here (the stiff EA is chosen for that). (MoorDyn's drag at a node
takes the normal to the chord of its two neighbours: part of its 1/N^2 error.)

MoorDyn's error falls as 1/N^2 (PEERS.md): its end forces at 10, 20 and 40 segments must
converge to cablebody's at that order, and at 40 segments lie within MoorDyn's own error
estimated from its runs alone (Richardson: (F_40 - F_20) / 3).
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

import cablebody as cb

moordyn = pytest.importorskip("moordyn")

DENSITY, GRAVITY = 1025.0, 9.81
LENGTH, DIAMETER, MASS, STIFFNESS = 130.0, 0.05, 8.0, 1e8
NORMAL_DRAG, SKIN_FRICTION = 1.2, 0.008
ANCHOR = (0.0, 0.0, -100.0)
LINE_HEADING, SPAN, FAIRLEAD_Z = math.radians(30.0), 80.0, -10.0
FAIRLEAD = (SPAN * math.cos(LINE_HEADING), SPAN * math.sin(LINE_HEADING), FAIRLEAD_Z)
CURRENT_SPEED, CURRENT_HEADING = 1.0, math.radians(75.0)  # 45 deg to the line's plane
SEGMENTS = (10, 20, 40)
SETTLED = 1e-8  # relative change of the end forces over one 10 s chunk
LONGEST = 600.0  # s: MoorDyn not settled by then is a failure

CASE = cb.Case.model_validate(
    {
        "fluid": {
            "density": DENSITY,
            "gravity": GRAVITY,
            "current": {"speed": CURRENT_SPEED, "heading": f"{math.degrees(CURRENT_HEADING)} deg"},
        },
        "cable": {
            "length": LENGTH,
            "diameter": DIAMETER,
            "mass_per_length": MASS,
            "axial_stiffness": STIFFNESS,
            "drag": {
                "law": "normal-tangential",
                "normal": NORMAL_DRAG,
                "tangential": SKIN_FRICTION,
            },
        },
        "ends": {"anchor": list(ANCHOR), "fairlead": list(FAIRLEAD)},
    }
)

MOORDYN_INPUT = """--------------------- MoorDyn Input File ------------------------------------
A wire in a current across its plane (cablebody test)
----------------------- LINE TYPES ------------------------------------------
TypeName   Diam    Mass/m     EA     BA/-zeta    EI    Cd     Ca     CdAx    CaAx
(name)     (m)     (kg/m)     (N)    (N-s/-)     (-)   (-)    (-)    (-)     (-)
wire       {diameter}  {mass}  {stiffness}  -1  0  {normal}  1.0  {tangential}  0.0
---------------------- POINTS --------------------------------
ID     Attachment  X       Y     Z      M      V       CdA   CA
(#)    (-)         (m)     (m)   (m)    (kg)   (m^3)   (m^2) (-)
1      Fixed   {anchor[0]!r}   {anchor[1]!r}   {anchor[2]!r}   0   0   0   0
2      Fixed   {fairlead[0]!r} {fairlead[1]!r} {fairlead[2]!r} 0   0   0   0
---------------------- LINES --------------------------------------
ID   LineType   AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)  (name)     (#)      (#)      (m)       (-)      (-)
1    wire       1        2        {length}  {segments}   -
---------------------- OPTIONS -----------------------------------------
{time_step!r}   dtM
{gravity}    g
{density}    rho
1000         WtrDpth
1            Currents
60           TmaxIC
1e-6         threshIC
0            writeLog
------------------------- need this line -------------------------------------
"""


def moordyn_steady(segments: int, folder) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """MoorDyn's forces on the anchor and on the fairlead (N) and its node positions
    (``(segments + 1, 3)``, m) at rest in the current."""
    segment = LENGTH / segments
    time_step = 0.9 * segment / math.sqrt(STIFFNESS / MASS)  # below its stability limit
    (folder / "lines.txt").write_text(
        MOORDYN_INPUT.format(
            diameter=DIAMETER,
            mass=MASS,
            stiffness=STIFFNESS,
            normal=NORMAL_DRAG,
            tangential=SKIN_FRICTION,
            anchor=ANCHOR,
            fairlead=FAIRLEAD,
            length=LENGTH,
            segments=segments,
            time_step=time_step,
            gravity=GRAVITY,
            density=DENSITY,
        )
    )
    u = (CURRENT_SPEED * math.cos(CURRENT_HEADING), CURRENT_SPEED * math.sin(CURRENT_HEADING))
    rows = "".join(f"{z!r} {u[0]!r} {u[1]!r} 0.0\n" for z in (-1000.0, 0.0))
    (folder / "current_profile.txt").write_text(
        "MoorDyn steady currents\nuniform, flowing at 75 deg\nz (m) ux uy uz (m/s)\n" + rows
    )
    system = moordyn.Create(str(folder / "lines.txt"))
    try:
        moordyn.Init(system, [], [])
        line = moordyn.GetLine(system, 1)

        def forces():
            return np.array(
                [moordyn.GetLineNodeForce(line, 0), moordyn.GetLineNodeForce(line, segments)]
            )

        time, chunk, before = 0.0, 10.0, forces()
        while True:
            moordyn.Step(system, [], [], time, chunk)
            time += chunk
            now = forces()
            if np.abs(now - before).max() < SETTLED * np.abs(now).max():
                break
            assert time < LONGEST, f"MoorDyn ({segments} segments) not settled in {time} s"
            before = now
        nodes = np.array([moordyn.GetLineNodePos(line, i) for i in range(segments + 1)])
    finally:
        moordyn.Close(system)
    return now[0], now[1], nodes


@pytest.fixture(scope="module")
def moordyn_runs(tmp_path_factory):
    runs = {}
    for segments in SEGMENTS:
        folder = tmp_path_factory.mktemp(f"moordyn_{segments}")
        runs[segments] = moordyn_steady(segments, folder)
    return runs


@pytest.fixture(scope="module")
def ours():
    return cb.statics(CASE)


def end_forces(result) -> tuple[np.ndarray, np.ndarray]:
    """cablebody's forces of the line on the anchor and on the fairlead, N (3-vectors)."""
    bottom, top = result.shape([0.0, LENGTH]).T
    return bottom[3] * bottom[4:7], -top[3] * top[4:7]


def force_error(run, result) -> float:
    """The larger, over both ends, of MoorDyn's force difference relative to that end's
    force."""
    return max(
        float(np.linalg.norm(theirs - mine) / np.linalg.norm(mine))
        for theirs, mine in zip(run[:2], end_forces(result), strict=True)
    )


def halving_ratios(errors) -> list[float]:
    """Each error over the next (the segment count doubles from one to the next)."""
    return [coarse / fine for coarse, fine in itertools.pairwise(errors)]


def test_the_line_leaves_its_plane(ours):
    """The case is three-dimensional: the current pushes the line's middle well out of
    the vertical plane of its ends (more than 4 % of the length), towards the current."""
    x, y = ours.shape([LENGTH / 2])[:2, 0]
    across = -math.sin(LINE_HEADING) * (x - ANCHOR[0]) + math.cos(LINE_HEADING) * (y - ANCHOR[1])
    assert across > 0.04 * LENGTH


def test_moordyn_end_forces_converge_to_ours_at_second_order(moordyn_runs, ours):
    """Halving MoorDyn's segments divides its end-force error (against cablebody) by about
    four (its 1/N^2 convergence): the ratios lie within 3.4-4.6, a 15 % allowance for the
    pre-asymptotic terms and the difference of model (under 1e-4, against an error of
    about 6e-4 at 40 segments)."""
    errors = [force_error(moordyn_runs[n], ours) for n in SEGMENTS]
    ratios = halving_ratios(errors)
    assert all(3.4 < ratio < 4.6 for ratio in ratios), (errors, ratios)


def test_finest_moordyn_within_its_own_discretisation_error(moordyn_runs, ours):
    """At 40 segments MoorDyn differs from cablebody by no more than its own error,
    estimated from MoorDyn alone (Richardson at order 2: |F_40 - F_20| / 3), plus 25 %
    (the estimate's own uncertainty at these N and the difference of model); and
    MoorDyn extrapolated to infinitely many segments (F_40 + (F_40 - F_20) / 3) meets
    cablebody's forces to 1e-4, the size of the difference of model (the strain)."""
    coarse, fine = moordyn_runs[20], moordyn_runs[40]
    for k, expected in enumerate(end_forces(ours)):
        estimate = np.linalg.norm(fine[k] - coarse[k]) / 3
        assert np.linalg.norm(fine[k] - expected) < 1.25 * estimate
        extrapolated = fine[k] + (fine[k] - coarse[k]) / 3
        assert np.linalg.norm(extrapolated - expected) < 1e-4 * np.linalg.norm(expected)


def test_moordyn_nodes_converge_to_our_shape(moordyn_runs, ours):
    """MoorDyn's node i sits at unstretched arc length i L / N: the largest distance of
    its nodes from cablebody's shape falls by about four per halving (3 to 5: node
    positions carry the same 1/N^2 error as the forces, with more scatter since the
    largest difference moves along the line)."""
    distances = []
    for n in SEGMENTS:
        nodes = moordyn_runs[n][2]
        expected = ours.shape(np.linspace(0.0, LENGTH, n + 1))[:3].T
        distances.append(np.linalg.norm(nodes - expected, axis=1).max())
    ratios = halving_ratios(distances)
    assert all(3.0 < ratio < 5.0 for ratio in ratios), (distances, ratios)
