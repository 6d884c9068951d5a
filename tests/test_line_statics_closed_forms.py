"""Composite lines in still water against piecewise catenaries solved here, independently.

Without a stream the load on a line is its weight in water ``w'`` per (unstretched) metre
and the point loads of its attachments, all vertical. The force ``F = T t`` that the line
above ``s`` exerts on the line below (docs/architecture.md, "The statics result in three
dimensions") then obeys ``dF/ds = w' e_z`` along a section and ``F(s+) = F(s-) - P`` at an
attachment of external force ``P = (0, 0, -W)`` (``W`` its net weight). So the line lies in
the vertical plane of its ends, its horizontal force ``H`` is the same everywhere, its
vertical force ``V`` grows by ``w'`` per metre and jumps by ``W`` at each attachment, and
each stretch between two jumps is an elastic catenary, docs/theory/statics.md eq. (5.2):

    dx = H/w' [asinh(V1/H) - asinh(V0/H)] + H l / EA
    dz = (T1 - T0)/w' + (V0 l + w' l^2 / 2) / EA

with ``V1 = V0 + w' l`` and ``T = hypot(H, V)``. A two-point line is solved here on
``(H, V)`` at its lower end by nested bracketed root finds (scipy's ``brentq``, to a few
ulps): the rise ``Z`` grows strictly with the lower end's ``V`` at fixed ``H`` (every
``sin phi`` grows), and the span ``X`` along that solution is bracketed by doubling ``H``.
A line on a flat seabed (anchor's height) leaves it tangentially at the touchdown
(``V = 0``, docs/theory/statics.md section 5.3), so the unknowns are ``H`` and the grounded
length (solved by Powell's hybrid method); the top's ``V`` follows from the vertical
balance, eq. (5.5), and Coulomb friction ``mu w'`` per metre lowers the tension towards the
anchor without making it negative, eqs (5.7)-(5.8).

The solver's tolerance is ``statics.rtol = 1e-11``; its answers are compared to ``1e-8``
relative (forces to the largest force, positions to the line's length): three decades
above its tolerance, for the conditioning of the end-condition solve, and eight below any
modelling error these tests would catch (a load applied with the wrong sign or at the
wrong point moves the answer by percents).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest
from scipy.optimize import brentq, root

import cablebody as cb

# The suspended lines dip below their anchor near it (no seabed: anchors on piles), which
# the statics warns about; that geometry is under test here.
pytestmark = pytest.mark.filterwarnings("ignore::cablebody.statics.BelowAnchorWarning")

RHO, G = 1025.0, 9.81
RTOL = 1e-8  # three decades above statics.rtol = 1e-11 (module docstring)


# ----------------------------------------------------------------------------- the model
@dataclass(frozen=True)
class Section:
    """A uniform section as the tests give it: length (m), weight in water (N/m), EA (N,
    None: inextensible) and the diameter (m), which matters only to the stream."""

    length: float
    weight: float
    stiffness: float | None = None
    diameter: float = 0.08

    @property
    def compliance(self) -> float:
        return 0.0 if self.stiffness is None else 1.0 / self.stiffness

    def entry(self) -> dict:
        """Its ``[[cable.sections]]`` entry (the weight in water given as measured, so that
        ``w'`` is exactly ``weight``)."""
        entry = {
            "length": self.length,
            "diameter": self.diameter,
            "mass_per_length": max(self.weight, 0.0) / G + RHO * math.pi * self.diameter**2 / 4,
            "weight_in_water": self.weight,
        }
        if self.stiffness is not None:
            entry["axial_stiffness"] = self.stiffness
        return entry


@dataclass(frozen=True)
class Load:
    """A point load: arc length from the bottom (m), its net weight ``W`` (N, + down)."""

    at: float
    weight: float
    name: str

    def entry(self) -> dict:
        """A clump weight given by its weight (no volume) or a float by its buoyancy (no
        mass): either way the net weight is exactly ``weight``."""
        if self.weight > 0:
            return {"kind": "mass", "at": self.at, "weight": self.weight, "name": self.name}
        return {"kind": "float", "at": self.at, "buoyancy": -self.weight, "name": self.name}


@dataclass(frozen=True)
class Stretch:
    """A suspended uniform stretch between point loads: length (m), ``w'`` (N/m), 1/EA."""

    length: float
    weight: float
    compliance: float

    def extent(self, H: float, V0: float, length: float | None = None):
        """``(dx, dz, V1)`` over ``length`` (default: the whole stretch) from a start with
        vertical force ``V0``: eq. (5.2) in cancellation-free forms, ``T1 - T0 = w' l (V0 +
        V1)/(T0 + T1)`` and, for ``V0, V1`` of one sign, ``asinh(V1/H) - asinh(V0/H) =
        asinh(w' l (V0 + V1) / (V1 T0 + V0 T1))`` (both from ``V1^2 - V0^2 = T1^2 - T0^2``)."""
        l = self.length if length is None else length
        w, c = self.weight, self.compliance
        V1 = V0 + w * l
        T0, T1 = math.hypot(H, V0), math.hypot(H, V1)
        if V0 * V1 > 0:
            turn = math.asinh(w * l * (V0 + V1) / (V1 * T0 + V0 * T1))
        else:
            turn = math.asinh(V1 / H) - math.asinh(V0 / H)
        dx = H / w * turn + H * l * c
        dz = l * (V0 + V1) / (T0 + T1) + c * (V0 * l + 0.5 * w * l * l)
        return dx, dz, V1


@dataclass(frozen=True)
class Catenaries:
    """Suspended stretches bottom to top, starting at arc length ``start`` (m), with the
    net weight ``jumps[i]`` (N) between stretch ``i`` and ``i + 1``."""

    stretches: tuple[Stretch, ...]
    jumps: tuple[float, ...]
    start: float = 0.0

    @classmethod
    def of(cls, sections, loads, start: float = 0.0) -> Catenaries:
        """The suspended part of a line above arc length ``start``: its sections cut at
        every point load."""
        cuts, top = [], 0.0
        for section in sections:
            cuts.append((top, top + section.length, section))
            top += section.length
        points = sorted({top for _, top, _ in cuts[:-1]} | {load.at for load in loads})
        stretches, jumps, lower = [], [], start
        for point in [p for p in points if p > start] + [top]:
            section = next(section for begin, end, section in cuts if begin <= lower < end)
            stretches.append(Stretch(point - lower, section.weight, section.compliance))
            jumps.append(sum(load.weight for load in loads if load.at == point))
            lower = point
        return cls(tuple(stretches), tuple(jumps[:-1]), start)

    def walk(self, H: float, V0: float, s: float):
        """``(x, z, V)`` at arc length ``s`` from the start of the first stretch, relative to
        it (m, m, N), ``V`` just above a point load that sits at ``s``."""
        x = z = 0.0
        V, lower = V0, self.start
        for stretch, jump in zip(self.stretches, (*self.jumps, 0.0), strict=True):
            length = min(stretch.length, s - lower)
            dx, dz, V = stretch.extent(H, V, length)
            x, z = x + dx, z + dz
            lower += stretch.length
            if s < lower or (s == lower and stretch is self.stretches[-1]):
                return x, z, V
            V += jump
        return x, z, V

    def top(self, H: float, V0: float):
        return self.walk(H, V0, self.start + sum(p.length for p in self.stretches))


def _root(function, low: float, high: float) -> float:
    """A root of ``function`` in ``[low, high]`` to a few ulps (brentq's finest)."""
    return brentq(function, low, high, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)


def _bracket_up(function, start: float) -> tuple[float, float]:
    """``(low, high)`` with ``function`` < 0 at low and >= 0 at high, doubling from start."""
    low, high = start, 2 * start
    while function(high) < 0:
        low, high = high, 2 * high
    return low, high


def solve_two_point(line: Catenaries, X: float, Z: float) -> tuple[float, float]:
    """``(H, V)`` at the lower end of a wholly suspended line reaching ``(X, Z)``, N."""
    scale = sum(abs(p.weight) * p.length for p in line.stretches) + sum(map(abs, line.jumps))

    def bottom_force(H):
        reach = 1.0
        while line.top(H, -reach * scale)[1] > Z or line.top(H, reach * scale)[1] < Z:
            reach *= 10
        return _root(lambda V: line.top(H, V)[1] - Z, -reach * scale, reach * scale)

    def span_gap(H):
        return line.top(H, bottom_force(H))[0] - X

    H = _root(span_gap, *_bracket_up(span_gap, 1e-6 * scale))
    return H, bottom_force(H)


@dataclass(frozen=True)
class Grounded:
    """A line whose lowest section rests on the seabed from the anchor to the touchdown
    (its point loads all on the sections above)."""

    sections: tuple[Section, ...]
    loads: tuple[Load, ...]
    friction: float

    def suspended(self, grounded: float) -> Catenaries:
        return Catenaries.of(self.sections, self.loads, start=grounded)

    @property
    def above(self) -> float:
        """The weight of everything above the lowest section, N."""
        return sum(s.weight * s.length for s in self.sections[1:]) + sum(
            load.weight for load in self.loads
        )

    def top_force(self, grounded: float) -> float:
        """Eq. (5.5): the top's vertical force carries all that hangs above the touchdown."""
        first = self.sections[0]
        return first.weight * (first.length - grounded) + self.above

    def anchor_tension(self, H: float, grounded: float) -> float:
        """Eq. (5.7) at the anchor."""
        return max(0.0, H - self.friction * self.sections[0].weight * grounded)

    def reach(self, H: float, grounded: float):
        """``(X, Z)`` of the top relative to the anchor: grounded length, its stretch under
        the tension of eq. (5.7) (eq. 5.8: ``l+ (H + T_A)/2 EA``), and the suspended part."""
        first = self.sections[0]
        taut = grounded if self.friction == 0 else min(grounded, H / (self.friction * first.weight))
        stretch = first.compliance * taut * (H + self.anchor_tension(H, grounded)) / 2
        x, z, _ = self.suspended(grounded).top(H, 0.0)
        return grounded + stretch + x, z

    def solve(self, X: float, Z: float) -> tuple[float, float]:
        """``(H, grounded length)`` of the line reaching ``(X, Z)`` from its anchor (N, m),
        with the touchdown inside the lowest section: Powell's hybrid method on ``(ln H,
        logit of the grounded fraction)`` from the best point of a coarse grid, to a
        residual of 1e-13 of the length (where it stops for round-off, whatever its
        success flag says)."""
        first = self.sections[0]
        scale, length = first.weight * first.length, sum(s.length for s in self.sections)

        def unknowns(q):
            return scale * math.exp(q[0]), first.length / (1 + math.exp(-q[1]))

        def gap(q):
            x, z = self.reach(*unknowns(q))
            return [(x - X) / length, (z - Z) / length]

        grid = [(h, g) for h in np.linspace(-7, 7, 29) for g in np.linspace(-4, 4, 17)]
        found = root(gap, min(grid, key=lambda q: np.hypot(*gap(q))), method="hybr", tol=1e-15)
        assert np.max(np.abs(gap(found.x))) < 1e-13, found.message
        return unknowns(found.x)


# ----------------------------------------------------------------------------- the cases
def composite_case(sections, loads, anchor, fairlead, friction=None) -> cb.Case:
    data = {
        "fluid": {"density": RHO, "gravity": G},
        "cable": {
            "sections": [section.entry() for section in sections],
            "attachments": [load.entry() for load in loads],
        },
        "ends": {"anchor": list(anchor), "fairlead": list(fairlead)},
    }
    if friction is not None:
        data["seabed"] = {"friction": friction}
    return cb.Case.model_validate(data)


def plane(anchor, fairlead):
    """``(X, Z, e_h)``: span and rise of the top over the anchor, and the unit horizontal
    vector from the anchor towards it."""
    chord = np.asarray(fairlead, float) - np.asarray(anchor, float)
    X = math.hypot(chord[0], chord[1])
    return X, float(chord[2]), np.array([chord[0] / X, chord[1] / X, 0.0])


def force_at(result, s: float) -> np.ndarray:
    """``F = T t`` of the result at ``s`` (just above a point load there), N."""
    row = result.shape([s])[:, 0]
    return row[3] * row[4:7]


E_Z = np.array([0.0, 0.0, 1.0])


def expected_state(anchor, e_h, x: float, z: float, H: float, V: float):
    """Position and force ``F`` of a closed-form point in the earth frame (m, N)."""
    return np.asarray(anchor, float) + x * e_h + z * E_Z, H * e_h + V * E_Z


def assert_joints(result, expected, length: float, force_scale: float):
    """Each listed joint at its closed-form position with its closed-form tensions; they are
    listed bottom to top. ``expected``: name -> (position, tension below, tension above)."""
    joints = result.joints
    assert [j.s for j in joints] == sorted(j.s for j in joints)
    assert {j.name for j in joints} == set(expected)
    for joint in joints:
        position, below, above = expected[joint.name]
        np.testing.assert_allclose(joint.position, position, rtol=0, atol=RTOL * length)
        if below is not None:
            assert joint.tension_below == pytest.approx(below, rel=0, abs=RTOL * force_scale)
            assert joint.tension_above == pytest.approx(above, rel=0, abs=RTOL * force_scale)


# ------------------------------------------------------- 1. piecewise catenary, suspended
CHAIN, WIRE = (120.0, 500.0, 6e8), (180.0, 60.0, 1.2e8)
SUSPENDED = {
    # two sections of different weights, a clump weight at their joint
    "clump-at-joint": (
        [Section(*CHAIN), Section(*WIRE)],
        [Load(120.0, 15000.0, "clump")],
        (220.0, 95.0),
    ),
    # chain-wire-chain, a clump at the lower joint and a float inside the wire
    "chain-wire-chain": (
        [Section(100.0, 400.0, 5e8), Section(150.0, 50.0, 1e8), Section(100.0, 400.0, 5e8)],
        [Load(100.0, 8000.0, "clump"), Load(175.0, -5000.0, "float")],
        (280.0, 120.0),
    ),
}


def _inextensible(sections):
    return [Section(s.length, s.weight, None, s.diameter) for s in sections]


@pytest.mark.parametrize("heading", [0.0, 0.6], ids=["x-z plane", "plane at 0.6 rad"])
@pytest.mark.parametrize("elastic", [True, False], ids=["elastic", "inextensible"])
@pytest.mark.parametrize("name", SUSPENDED)
def test_suspended_composite_line_is_a_piecewise_catenary(name, elastic, heading):
    """End forces, joint positions and tensions, and the shape along the line equal the
    piecewise catenary to 1e-8 (module docstring), in the x-z plane and in a plane turned
    about z (3-value points)."""
    sections, loads, (X, Z) = SUSPENDED[name]
    if not elastic:
        sections = _inextensible(sections)
    anchor = np.array([12.0, 0.0 if heading == 0 else -7.0, -150.0])
    fairlead = anchor + np.array([X * math.cos(heading), X * math.sin(heading), Z])
    points = (anchor[[0, 2]], fairlead[[0, 2]]) if heading == 0 else (anchor, fairlead)
    result = cb.statics(composite_case(sections, loads, *points))

    X, Z, e_h = plane(anchor, fairlead)
    line = Catenaries.of(sections, loads)
    H, V0 = solve_two_point(line, X, Z)
    length = sum(s.length for s in sections)
    _, _, V_top = line.top(H, V0)
    scale = max(math.hypot(H, V0), math.hypot(H, V_top))

    np.testing.assert_allclose(force_at(result, 0.0), H * e_h + V0 * E_Z, atol=RTOL * scale)
    np.testing.assert_allclose(force_at(result, length), H * e_h + V_top * E_Z, atol=RTOL * scale)
    for s in length * (np.arange(40) + 0.5) / 40:
        x, z, V = line.walk(H, V0, s)
        position, force = expected_state(anchor, e_h, x, z, H, V)
        np.testing.assert_allclose(result.shape([s])[:3, 0], position, atol=RTOL * length)
        np.testing.assert_allclose(force_at(result, s), force, atol=RTOL * scale)

    expected = {}
    for k, top in enumerate(np.cumsum([s.length for s in sections])[:-1]):
        x, z, V = line.walk(H, V0, top)
        # a plain joint carries one tension; where a load sits too, the load's entry says
        tension = None if any(load.at == top for load in loads) else math.hypot(H, V)
        position = expected_state(anchor, e_h, x, z, H, V)[0]
        expected[f"joint {k}-{k + 1}"] = (position, tension, tension)
    for load in loads:
        x, z, V = line.walk(H, V0, load.at)
        position = expected_state(anchor, e_h, x, z, H, V)[0]
        expected[load.name] = (position, math.hypot(H, V - load.weight), math.hypot(H, V))
    assert_joints(result, expected, length, scale)


# ------------------------------------------------------------ 2. lazy wave on a seabed
# Heavy lower section partly on the seabed, light upper section with a float inside it
# large enough that the vertical force turns negative above it: the line rises to the
# float, falls to a sag bend and rises again to the fairlead (checked below).
LAZY = (
    [Section(250.0, 300.0, 8e8), Section(200.0, 40.0, 1e8)],
    [Load(310.0, -12000.0, "float")],
    (390.0, 80.0),
)


@pytest.mark.parametrize(
    "friction",
    [0.0, 0.02, 0.5],
    ids=["frictionless", "friction (anchor taut)", "friction (slack near the anchor)"],
)
def test_lazy_wave_is_grounded_plus_three_catenaries(friction):
    """A float on the upper section: grounded chain, then three catenaries (chain to the
    joint, rope to the float, rope to the fairlead). End forces, grounded length,
    touchdown, joints and shape to 1e-8 (module docstring)."""
    sections, loads, (X, Z) = LAZY
    anchor = np.array([30.0, 40.0, -100.0])
    heading = 2.3
    fairlead = anchor + np.array([X * math.cos(heading), X * math.sin(heading), Z])
    result = cb.statics(composite_case(sections, loads, anchor, fairlead, friction=friction))

    X, Z, e_h = plane(anchor, fairlead)
    model = Grounded(tuple(sections), tuple(loads), friction)
    H, grounded = model.solve(X, Z)
    V_top = model.top_force(grounded)
    line = model.suspended(grounded)
    length = sum(s.length for s in sections)
    scale = math.hypot(H, V_top)
    x_touchdown = model.reach(H, grounded)[0] - line.top(H, 0.0)[0]

    # The case is a lazy wave: touchdown on the chain, V < 0 just above the float, and the
    # sag bend (V = 0 above the float) well clear of the seabed.
    _, _, V_float = line.walk(H, 0.0, loads[0].at)
    assert 0 < grounded < sections[0].length and V_float < 0
    sag = loads[0].at - V_float / sections[1].weight
    assert line.walk(H, 0.0, sag)[1] > 0.2 * Z

    assert result.length_on_seabed == pytest.approx(grounded, rel=0, abs=RTOL * length)
    np.testing.assert_allclose(
        result.touchdown, anchor + x_touchdown * e_h, rtol=0, atol=RTOL * length
    )
    np.testing.assert_allclose(
        force_at(result, 0.0), model.anchor_tension(H, grounded) * e_h, atol=RTOL * scale
    )
    np.testing.assert_allclose(force_at(result, length), H * e_h + V_top * E_Z, atol=RTOL * scale)
    assert result.top_tension == pytest.approx(scale, rel=RTOL)
    for s in grounded + (length - grounded) * (np.arange(40) + 0.5) / 40:
        x, z, V = line.walk(H, 0.0, s)
        position, force = expected_state(anchor, e_h, x_touchdown + x, z, H, V)
        np.testing.assert_allclose(result.shape([s])[:3, 0], position, atol=RTOL * length)
        np.testing.assert_allclose(force_at(result, s), force, atol=RTOL * scale)

    x, z, V = line.walk(H, 0.0, sections[0].length)
    x_float, z_float, V_float = line.walk(H, 0.0, loads[0].at)
    expected = {
        "joint 0-1": (
            expected_state(anchor, e_h, x_touchdown + x, z, H, V)[0],
            math.hypot(H, V),
            math.hypot(H, V),
        ),
        "float": (
            expected_state(anchor, e_h, x_touchdown + x_float, z_float, H, V_float)[0],
            math.hypot(H, V_float - loads[0].weight),
            math.hypot(H, V_float),
        ),
    }
    assert_joints(result, expected, length, scale)


# --------------------------------------------------------------- the model checks itself
def test_stretch_extent_integrates_the_tangent():
    """The cancellation-free forms of eq. (5.2) equal the integrals of ``(1 + T/EA)(H, V)/T``
    over the stretch (adaptive quadrature to 1e-13) for every sign of ``V0``, ``V1``, ``w'``."""
    from scipy.integrate import quad

    for V0, w in [(-2e4, 300.0), (2e4, 300.0), (2e4, -100.0), (-2e4, -100.0), (-3e4, 300.0)]:
        H, length, c = 3e4, 150.0, 1e-7
        dx, dz, V1 = Stretch(length, w, c).extent(H, V0)

        def tangent(s, k, V0=V0, w=w, H=H, c=c):
            V = V0 + w * s
            T = math.hypot(H, V)
            return (H, V)[k] / T * (1 + c * T)

        for k, value in enumerate((dx, dz)):
            assert value == pytest.approx(
                quad(tangent, 0, length, args=(k,), epsabs=0, epsrel=1e-13)[0], rel=1e-12
            )
        assert V1 == V0 + w * length
