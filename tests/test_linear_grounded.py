"""The linearised cable with part of the line on the seabed (issue 12 item 1): a moving
touchdown, the grounded part's stretch and friction (cablebody.linear.grounded,
docs/theory/grounded.md).

Its omega -> 0 limit is checked against three independent things: the analytic end
stiffness of the statics (``line_stiffness``, itself equal to MoorPy's to 1e-10), MoorPy's
own analytic fairlead stiffness of the same line (``getCoupledStiffnessA``), and central
differences of ``cb.statics`` in a current (where no analytic stiffness exists). At a
frequency the three transfers (constant-coefficient segments, Magnus, ``solve_ivp``) must
agree with one another, and the grounded bar's closed form with an integration of its ODE.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import cablebody as cb
from cablebody.errors import NotApplicableError
from cablebody.linear import LinearCable, LinearisationNotApplicable
from cablebody.linear.grounded import GroundedPart
from test_moorpy_composite import CHAIN, MOORINGS, Mooring
from test_statics_stiffness import case_of, moorpy_fairlead_stiffness

from conftest import EXAMPLES

#: Grounded lines: uniform chain without and with friction (the anchor still pulled, and
#: friction taking the whole tension before the anchor), composite lines (touchdown in
#: the bottom chain, its own friction; a clump weight hanging above the touchdown), and a
#: clump weight resting on the seabed with friction.
GROUNDED = {
    "frictionless": Mooring(((CHAIN, 600.0, None),), (), 560.0, 150.0, -10.0, 0.0),
    "friction_anchor_pulled": Mooring(((CHAIN, 600.0, None),), (), 560.0, 150.0, -10.0, 0.5),
    "friction_anchor_slack": Mooring(((CHAIN, 650.0, None),), (), 560.0, 150.0, -10.0, 1.0),
    "chain_wire_chain": MOORINGS["chain_wire_chain_friction"],
    "clump_above_touchdown": MOORINGS["clump_weight_at_joint"],
    "clump_on_seabed": Mooring(
        ((CHAIN, 600.0, None),),
        ({"kind": "mass", "at": 150.0, "mass": 5000.0, "volume": 0.5},),
        560.0,
        150.0,
        -10.0,
        0.3,
    ),
}

#: omega -> 0 against the statics' analytic stiffness: the exact-coefficient transfers
#: are integrated to rtol 1e-10 (Magnus) and 1e-8 (solve_ivp); both stiffnesses are exact
#: to their solves (1e-13).
EXACT_RTOL = {"magnus": 1e-8, "ode": 1e-6}


@pytest.fixture(scope="module")
def solved():
    return {name: cb.statics(case_of(mooring, 0.0)) for name, mooring in GROUNDED.items()}


def top_block(result) -> np.ndarray:
    """The fairlead's in-plane (x, z) block of the statics' analytic stiffness, N/m."""
    return np.asarray(result.stiffness().top)[np.ix_([0, 2], [0, 2])]


@pytest.mark.parametrize("name", list(GROUNDED))
def test_every_case_rests_on_the_seabed(solved, name):
    result = solved[name]
    assert result.length_on_seabed > 10.0
    grounded = LinearCable.from_statics(result).equilibrium.grounded
    assert grounded is not None and grounded.touchdown == result.length_on_seabed


def test_friction_holds_the_bar_where_the_tension_vanishes(solved):
    """With friction 1 the whole tension is taken before the anchor: the bar is held where
    the static tension reaches zero, ``T_d / (mu w')`` below the touchdown."""
    result = solved["friction_anchor_slack"]
    grounded = LinearCable.from_statics(result).equilibrium.grounded
    weight = result.line.sections[0].weight_in_fluid
    assert grounded.held_at > 0.0
    assert grounded.touchdown - grounded.held_at == pytest.approx(
        grounded.tension / weight, rel=1e-12
    )
    assert result.bottom_tension == pytest.approx(0.0, abs=1e-9 * result.top_tension)


@pytest.mark.parametrize("method", list(EXACT_RTOL))
@pytest.mark.parametrize("name", list(GROUNDED))
def test_zero_frequency_equals_the_statics_stiffness(solved, name, method):
    result = solved[name]
    cable = LinearCable.from_statics(result)
    ours = cable.quasi_static_stiffness(method=method, rtol=1e-10 if method == "magnus" else 1e-8)
    reference = top_block(result)
    assert np.max(np.abs(ours - reference)) < EXACT_RTOL[method] * np.max(np.abs(reference))


def test_segments_converge_to_the_statics_stiffness_at_second_order(solved):
    """DeLaurier's constant-coefficient segments: error ~ 1/n^2 (midpoint rule)."""
    result = solved["friction_anchor_pulled"]
    cable = LinearCable.from_statics(result)
    reference = top_block(result)
    errors = [
        np.max(np.abs(cable.quasi_static_stiffness(segments=n) - reference)) for n in (32, 64)
    ]
    assert errors[1] < 1e-3 * np.max(np.abs(reference))
    assert 3.0 < errors[0] / errors[1] < 5.0  # 4 for second order


@pytest.mark.parametrize("name", ["frictionless", "friction_anchor_pulled", "chain_wire_chain"])
def test_zero_frequency_equals_moorpy(solved, name):
    """MoorPy's analytic fairlead stiffness of the same line (its catenary's Jacobian,
    friction included), 1e-6 relative as the issue asks (both exact to 1e-10)."""
    result = solved[name]
    theirs = moorpy_fairlead_stiffness(result, GROUNDED[name].depth)[np.ix_([0, 2], [0, 2])]
    ours = LinearCable.from_statics(result).quasi_static_stiffness(method="ode")
    assert np.max(np.abs(ours - theirs)) < 1e-6 * np.max(np.abs(theirs))


@pytest.mark.parametrize("name", list(GROUNDED))
def test_zero_frequency_lateral_stiffness_is_h_over_span(solved, name):
    """Out of the plane the line turns about the anchor: ``H / span`` (the statics')."""
    result = solved[name]
    cable = LinearCable.from_statics(result)
    ours = -cable.end_impedance(np.array([0.0]), plane="lateral", method="ode")[0, 0, 0]
    assert ours.real == pytest.approx(result.stiffness().top[1, 1], rel=1e-8)


def _in_current(friction: float) -> cb.Case:
    """The chain of examples/chain_mooring_current.toml made longer (520 m), so that the
    0.5 m/s current and its weight lay 370 m of it on the seabed."""
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    return case.replace(
        {"cable.length": "520 m", "seabed": {"friction": friction}, "statics": {"rtol": 1e-12}}
    )


def _difference_stiffness(case: cb.Case, step: float = 0.02) -> np.ndarray:
    """``-dF_top/dr_top`` (x, z) by central differences of ``cb.statics``, N/m (error
    O(h^2): ~1e-8 relative at 2 cm on a 500 m line)."""
    top = np.asarray([case.ends.fairlead[0], case.ends.fairlead[-1]], float)
    columns = []
    for axis in np.eye(2):
        forces = []
        for sign in (1.0, -1.0):
            x, z = top + sign * step * axis
            moved = case.replace({"ends.fairlead": [f"{x} m", f"{z} m"]})
            forces.append(np.asarray(cb.statics(moved).top_force, float)[:2])
        columns.append(-(forces[0] - forces[1]) / (2 * step))
    return np.array(columns).T


@pytest.mark.parametrize("friction", [0.0, 0.4])
def test_zero_frequency_in_a_current_equals_differences_of_the_statics(friction):
    """In a current the stiffness is not symmetric and has no closed form: central
    differences of the statics (1e-6: the statics' rtol 1e-12 over a 2 cm step, the
    difference's own O(h^2) error ~1e-8)."""
    case = _in_current(friction)
    result = cb.statics(case)
    assert result.length_on_seabed > 100.0
    cable = LinearCable.from_statics(result)
    ours = cable.quasi_static_stiffness(method="ode")
    reference = _difference_stiffness(case)
    assert np.max(np.abs(ours - reference)) < 1e-6 * np.max(np.abs(reference))
    assert abs(reference[0, 1] - reference[1, 0]) > 1e-3 * abs(reference[0, 1])  # not symmetric


@pytest.mark.parametrize("plane", ["in-plane", "lateral"])
def test_the_three_transfers_agree_at_wave_frequencies(solved, plane):
    """Segments (error 1/n^2), Magnus and solve_ivp on the same grounded line at 0.3-1.5
    rad/s: the exact-coefficient ones to 1e-6, the segments (256) to 1e-3."""
    cable = LinearCable.from_statics(solved["chain_wire_chain"])
    lam = 1j * np.array([0.3, 0.8, 1.5])
    ode = cable.end_impedance(lam, plane=plane, method="ode", rtol=1e-10)
    magnus = cable.end_impedance(lam, plane=plane, method="magnus", rtol=1e-10)
    segments = cable.end_impedance(lam, plane=plane, segments=256)
    scale = np.max(np.abs(ode), axis=(1, 2))[:, None, None]
    assert np.max(np.abs(magnus - ode) / scale) < 1e-6
    assert np.max(np.abs(segments - ode) / scale) < 1e-3


def test_the_grounded_bar_is_its_ode_integrated():
    """``GroundedPart.axial``: the closed form of ``xi' = tau / EA, tau' = m lambda^2 xi``
    over two pieces with a point mass between them, against solve_ivp (1e-9), at growth
    rates where ``k l`` is far from small (an axial wave along a soft grounded part)."""
    bars = ((120.0, 1 / 2e6, 80.0, 0.0), (200.0, 1 / 5e5, 20.0, 3000.0))
    part = GroundedPart(300.0, 1e4, 0.01, 0.0, bars, 320.0)
    lam = np.array([0.05j, 2.0j, 0.7 + 3.0j, 1.5])
    xi, tau = part.axial(lam)
    for k, value in enumerate(lam):
        y = np.array([0.0, 1.0], complex)
        for length, compliance, mass, point_mass in bars:
            solution = solve_ivp(
                lambda s, y, c=compliance, m=mass, v=value: [c * y[1], m * v**2 * y[0]],
                (0.0, length),
                y,
                rtol=1e-12,
                atol=1e-14,
            )
            y = solution.y[:, -1]
            y[1] += point_mass * value**2 * y[0]
        assert xi[k] == pytest.approx(y[0], rel=1e-9)
        assert tau[k] == pytest.approx(y[1], rel=1e-9)
    # at lambda = 0 the compliance sum l / EA
    xi0, tau0 = part.axial(np.array([0.0]))
    assert xi0[0] == pytest.approx(part.compliance(), rel=1e-15) and tau0[0] == 1.0


def test_frequency_response_of_a_grounded_mooring_tends_to_its_stiffness():
    """``cb.frequency`` on a grounded line: the force operator at low frequencies tends to
    the statics' stiffness, the inertia's share growing as omega^2 (Jacobian drag: no
    damping in still water); with ``drag = "auto"`` (the equivalent linearisation in still
    water) it gains a damping about linear in omega, its real part within the
    linearisation's iteration tolerance (1e-3)."""
    case = cb.load_case(EXAMPLES / "mooring_two_point_seabed.toml").replace(
        {"cable.drag": {"law": "normal-tangential", "normal": 1.4}}
    )
    reference = top_block(cb.statics(case))
    scale = np.max(np.abs(reference))
    jacobian = -cb.frequency(
        case, omega=[1e-3, 1e-2], method="ode", drag="jacobian"
    ).cable.impedance
    errors = [np.max(np.abs(k - reference)) for k in jacobian]
    assert errors[0] < 1e-5 * scale
    assert 90.0 < errors[1] / errors[0] < 110.0  # omega^2
    auto = -cb.frequency(case, omega=[1e-3, 2e-3], method="ode").cable.impedance
    assert np.max(np.abs(auto[0].real - reference)) < 1e-3 * scale
    ratio = np.abs(auto[1].imag) / np.abs(auto[0].imag)
    assert np.all(auto.imag[:, [0, 1], [0, 1]] > 0)
    assert np.all((ratio > 3.9) & (ratio < 4.1))


def test_a_line_leaving_the_seabed_at_a_clump_weight_is_refused():
    mooring = Mooring(
        ((CHAIN, 600.0, None),),
        ({"kind": "mass", "at": 280.0, "mass": 1.0e4, "volume": 0.5},),
        560.0,
        150.0,
        -10.0,
        0.0,
    )
    result = cb.statics(case_of(mooring, 0.0))
    assert result.length_on_seabed == pytest.approx(280.0)  # it rests on the clump
    with pytest.raises(
        LinearisationNotApplicable, match="leaves the seabed at attachment"
    ) as raised:
        LinearCable.from_statics(result)
    # known only once the statics is solved: a sweep records the point, not an input error
    assert isinstance(raised.value, cb.NoAnswerError)
    assert not isinstance(raised.value, cb.InputError)


def test_the_grounded_bottom_end_cannot_be_the_end_that_moves(solved):
    cable = LinearCable.from_statics(solved["frictionless"])
    with pytest.raises(LinearisationNotApplicable, match="bottom end rests on the seabed"):
        cable.end_impedance(np.array([0.5j]), at="bottom")


def test_a_body_resting_on_the_seabed_is_refused():
    body = {"kind": "body", "at": 100.0, "mass": 500.0, "volume": 0.1, "name": "sled"}
    mooring = Mooring(((CHAIN, 600.0, None),), (body,), 560.0, 150.0, -10.0, 0.0)
    try:
        result = cb.statics(case_of(mooring, 0.0))
    except cb.CablebodyError as error:  # a body the case cannot take as an attachment
        pytest.skip(f"no such case: {error}")
    with pytest.raises(NotApplicableError, match="resting on the seabed"):
        LinearCable.from_statics(result)


def test_touchdown_geometry_is_the_catenarys(solved):
    """``kappa = w' / H`` at the touchdown of a still-water catenary; the reach is the
    grounded length stretched by ``T / EA`` (frictionless, uniform tension)."""
    result = solved["frictionless"]
    grounded = LinearCable.from_statics(result).equilibrium.grounded
    section = result.line.sections[0]
    assert grounded.curvature == pytest.approx(
        section.weight_in_fluid / grounded.tension, rel=1e-10
    )
    assert grounded.tension_rate == pytest.approx(0.0, abs=1e-9)
    stretched = grounded.touchdown * (1 + grounded.tension * section.compliance)
    assert grounded.reach == pytest.approx(stretched, rel=1e-10)
    assert math.isclose(grounded.held_at, 0.0, abs_tol=1e-12)
