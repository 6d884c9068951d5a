"""The linearised cable (cablebody.linear) against closed forms and against itself.

Every expected value is independent of the code under test: the closed-form catenary's
analytic stiffness, the taut string, DeLaurier's ``Om coth Om`` segment solution built
here from the drag law, mirror symmetry, and the two transfer methods against each other.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, replace
from typing import get_args

import numpy as np
import pytest
from scipy.linalg import expm

import cablebody as cb
from cablebody.linear import (
    TRANSFERS,
    LinearCable,
    LinearInputError,
    LinearisationError,
    SegmentTransfer,
    Stations,
    Transfer,
    drag_derivatives,
    equivalent_derivatives,
)
from cablebody.settings.frequency import FrequencySettings
from cablebody.settings.stability import StabilitySettings
from cablebody.statics.catenary import solve_catenary

from conftest import EXAMPLES

RHO = 1025.0


def _relative(a, b) -> float:
    return float(np.max(np.abs(np.asarray(a) - np.asarray(b))) / np.max(np.abs(b)))


# --------------------------------------------------------------------------- cases
def taut_vertical(length=100.0, axial=1e6, tension=2e4, mass=2.0):
    """A weightless vertical line in still water, stretched to ``tension``."""
    stretched = length * (1 + tension / axial)
    return cb.Case(
        fluid={"density": RHO},
        cable={
            "length": length,
            "diameter": 0.02,
            "mass_per_length": mass,
            "weight_in_water": 0.0,
            "axial_stiffness": axial,
        },
        ends={"anchor": (0.0, -stretched - 10.0), "fairlead": (0.0, -10.0)},
    )


def suspended(axial=1e9, current=0.0, anchor=(-200.0, -80.0), fairlead=(0.0, -2.0)):
    cable = {"length": 250.0, "diameter": 0.1, "mass_per_length": 30.0}
    if axial is not None:
        cable["axial_stiffness"] = axial
    if current:
        cable["drag"] = {"law": "normal-tangential", "normal": 1.2, "tangential": 0.01}
    return cb.Case(
        fluid={"density": RHO, "current": current},
        cable=cable,
        ends={"anchor": anchor, "fairlead": fairlead},
    )


@pytest.fixture(scope="module")
def curved_in_current():
    """A U-shaped line in a 0.8 m/s current: its normal flow changes sign near the anchor."""
    return LinearCable.from_statics(cb.statics(suspended(current=0.8)))


@pytest.fixture(scope="module")
def smooth_in_current():
    """A curved line in a 0.8 m/s current whose normal flow keeps its sign (smooth drag)."""
    return LinearCable.from_statics(
        cb.statics(suspended(current=0.8).replace({"cable.length": 218.0}))
    )


@dataclass(frozen=True, kw_only=True)
class ScipySegments(Transfer):
    """A user's transfer: DeLaurier's segments by scipy's Pade ``expm`` and numpy's
    Householder QR, one growth rate at a time, with none of the package's kernels (closed
    2 x 2 form, the balanced Taylor exponential, pieces, Gram-Schmidt)."""

    stations: Stations

    @classmethod
    def _options(cls, cable, options):
        return {"stations": cable.segments(options.segments)}

    def _tension_scale(self):  # the state scaled as by "segments", to compare the bases
        return float(np.max(self.stations.tension))

    def _propagate(self, lam, plane, at, scale):
        a0, a1, a2 = self._coefficients(self.stations, plane, scale)
        sign = 1.0 if at == "top" else -1.0

        def across(i, basis):
            h = sign * self.stations.length[i]
            steps = np.stack([expm(h * (a0[i] + z * a1[i] + z * z * a2[i])) for z in lam])
            return np.linalg.qr(steps @ basis)

        bases, triangles = self._carry(lam, plane, at, len(self.stations), across)
        edges = self.stations.arc_length - 0.5 * self.stations.length
        return bases, triangles, np.append(edges, self.equilibrium.constants.length)


#: Every transfer of the table, and a user's class passed as ``method``.
EVERY_TRANSFER = pytest.mark.parametrize(
    "method", [*TRANSFERS, ScipySegments], ids=[*TRANSFERS, "user-class"]
)


# --------------------------------------------------------------------------- lambda = 0
@pytest.mark.parametrize("axial", [1e9, 1e7, None], ids=["stiff", "elastic", "inextensible"])
@pytest.mark.parametrize("method", ["ode", "magnus"])
def test_static_limit_is_the_catenary_stiffness(axial, method):
    """lambda = 0: -impedance equals the closed-form catenary's analytic end stiffness.

    Tolerance 1e-8: both are exact; the ODE is integrated to rtol 1e-11.
    """
    case = suspended(axial=axial)
    props = case.cable.properties(RHO, 9.81)
    catenary = solve_catenary(200.0, 78.0, 250.0, props.weight_in_fluid, props.compliance)
    cable = LinearCable.from_statics(cb.statics(case))
    stiffness = cable.quasi_static_stiffness(method=method, rtol=1e-11)
    assert _relative(stiffness, catenary.stiffness()) < 1e-8


def test_impedance_is_continuous_at_zero(curved_in_current):
    """The displacement formulation is regular at lambda = 0 (no 1/lambda anywhere).

    At |lambda| = 1e-7 1/s the impedance differs from the static one by O(lambda): < 1e-5.
    """
    k0 = curved_in_current.end_impedance(0.0, method="magnus")
    k1 = curved_in_current.end_impedance(1e-7j, method="magnus")
    assert _relative(k1, k0) < 1e-5


# --------------------------------------------------------------------------- taut string
@EVERY_TRANSFER
@pytest.mark.parametrize(
    "lam", [0.7j, 2.5j, -0.1 + 1.3j, 0.4 - 0.2j], ids=["w0.7", "w2.5", "damped", "growing"]
)
def test_taut_string_closed_form(method, lam):
    """Weightless vertical line, no drag: transverse ``-T/(1+e) k coth kL`` with
    ``k = lambda sqrt((1+e) m_n / T)`` and axial ``-EA q coth qL`` with ``q = lambda sqrt(m/EA)``
    (Breslin eqs 18-23, 33, 35 at lambda = i w). Exact for any segments: 1e-10.
    """
    length, axial, tension, mass = 100.0, 1e6, 2e4, 2.0
    case = taut_vertical(length, axial, tension, mass)
    props = case.cable.properties(RHO, 9.81)
    normal_mass = mass + props.added_mass_per_length
    strain = tension / axial
    k = lam * np.sqrt((1 + strain) * normal_mass / tension)
    q = lam * np.sqrt(mass / axial)
    transverse = -tension / (1 + strain) * k / np.tanh(k * length)
    axial_rate = -axial * q / np.tanh(q * length)
    cable = LinearCable.from_statics(cb.statics(case))
    options = {"segments": 3, "rtol": 1e-11}
    k_plane = cable.end_impedance(lam, method=method, **options)[0]
    assert _relative(k_plane, np.diag([transverse, axial_rate])) < 1e-10
    k_lateral = cable.end_impedance(lam, plane="lateral", method=method, **options)[0, 0, 0]
    assert abs(k_lateral / transverse - 1) < 1e-10


# --------------------------------------------------------------------------- DeLaurier
def _segment_constants(cable: LinearCable, stations):
    c = cable.equilibrium.constants
    law = cable.equilibrium.result.case.cable.drag
    v_t, v_n = stations.relative_velocity()
    f_t, f_n = law.loads(RHO, c.diameter, v_t, v_n)
    jac = law.jacobian(RHO, c.diameter, v_t, v_n)
    secant = law.normal_secant(RHO, c.diameter, v_t, v_n)
    return c, float(f_t[0]), float(f_n[0]), jac, float(np.atleast_1d(secant)[0])


@pytest.mark.parametrize("lam", [0.5j, 2.0j, -0.05 + 0.8j], ids=["w0.5", "w2", "damped"])
@pytest.mark.parametrize("at", ["top", "bottom"])
def test_lateral_segment_is_delauriers_om_coth_om(lam, at):
    """One constant-coefficient segment, out of the plane: DeLaurier's damped, convected
    string, ``Z = exp(Lam s)(A exp(Om s) + B exp(-Om s))`` (CR-2021 eqs 3.3, 3.11).

    Built here from the drag law: damping ``c_t = (1+e) f_n/v_n``, convection
    ``c_s = -(f_t - (f_n/v_n) W cos phi)``, tension ``T/(1+e)``. Exact: 1e-10.
    """
    case = cb.load_case(EXAMPLES / "towed_body.toml")
    cable = LinearCable.from_statics(cb.statics(case))
    stations = cable.segments(1)
    c, f_t, _, _, secant = _segment_constants(cable, stations)
    tension = float(stations.tension[0])
    strain = tension * c.compliance
    t_eff = tension / (1 + strain)
    stream, angle = float(stations.stream[0]), float(stations.angle[0])
    damping = (1 + strain) * secant
    # sigma = (T/(1+e)) zeta' and sigma' carries -(1+e)(...) sigma/T: the (1+e) cancel.
    convection = -(f_t - secant * stream * math.cos(angle))
    big_lambda = convection / (2 * t_eff)
    omega = np.sqrt(big_lambda**2 + (c.normal_mass * lam**2 + damping * lam) / t_eff)
    coth = 1 / np.tanh(omega * c.length)
    if at == "top":
        expected = -t_eff * (big_lambda + omega * coth)
    else:
        expected = t_eff * (big_lambda - omega * coth)
    transfer = SegmentTransfer(equilibrium=cable.equilibrium, stations=stations)
    response = transfer.end_response(lam, at=at, plane="lateral")
    assert abs(response.impedance[0, 0, 0] / expected - 1) < 1e-10


@pytest.mark.parametrize("lam", [0.3j, 1.5j, -0.1 + 0.6j], ids=["w0.3", "w1.5", "damped"])
def test_in_plane_straight_segment_normal_motion(lam):
    """A straight inextensible towed cable (Vaz & Patel, one segment): only normal motion
    is possible at the top; its force per displacement is ``-T_L (Lam + Om coth Om L)`` with
    ``c_t = df_n/dv_n`` and ``c_s = -(T' + f_t) - df_n/dphi`` (DeLaurier's in-plane form,
    built here from the drag law). The tension reaction needs no motion. 1e-9.
    """
    case = cb.load_case(EXAMPLES / "hopland_HA_0.566.toml")
    cable = LinearCable.from_statics(cb.statics(case))
    stations = cable.segments(1)
    c, f_t, _, jac, _ = _segment_constants(cable, stations)
    tension, gradient = float(stations.tension[0]), float(stations.tension_gradient[0])
    stream, angle = float(stations.stream[0]), float(stations.angle[0])
    dfn_dphi = -stream * (
        math.sin(angle) * float(jac.dfn_dvt[0]) + math.cos(angle) * float(jac.dfn_dvn[0])
    )
    convection = -(gradient + f_t) - dfn_dphi
    big_lambda = convection / (2 * tension)
    omega = np.sqrt(
        big_lambda**2 + (c.normal_mass * lam**2 + float(jac.dfn_dvn[0]) * lam) / tension
    )
    # theta / eta at the top from the segment's solution; the force uses the top tension.
    top_tension = cable.equilibrium.result.top_tension
    expected = -top_tension * (big_lambda + omega / np.tanh(omega * c.length))
    transfer = SegmentTransfer(equilibrium=cable.equilibrium, stations=stations)
    response = transfer.end_response(lam, at="top", plane="in-plane")
    top_angle = cable.equilibrium.result.top_angle
    normal = np.array([-math.sin(top_angle), math.cos(top_angle)])
    for column in range(2):
        moved = normal @ response.displacement[0, :, column]
        pushed = normal @ response.force[0, :, column]
        if abs(moved) > 1e-6 * np.abs(response.displacement[0]).max():
            assert abs(pushed / moved / expected - 1) < 1e-9
    with pytest.raises(LinearisationError, match="cannot be moved freely"):
        response.impedance


@pytest.mark.parametrize("plane", ["in-plane", "lateral"])
@pytest.mark.parametrize("pieces", [2, 5, 16])
def test_one_segment_split_into_identical_segments(plane, pieces):
    """Cutting a constant-coefficient segment into identical pieces changes nothing (the
    transfer is a semigroup; QR between pieces keeps the subspace): 1e-10."""
    case = cb.load_case(EXAMPLES / "towed_body.toml")
    cable = LinearCable.from_statics(cb.statics(case))
    one = cable.segments(1)
    repeat = {
        name: np.repeat(getattr(one, name), pieces)
        for name in (
            *("tension", "angle", "curvature", "tension_gradient"),
            *("stream", "shear", "load_t", "load_n"),
        )
    }
    drag = replace(
        one.drag,
        velocity=np.repeat(one.drag.velocity, pieces, axis=0),
        flow=np.repeat(one.drag.flow, pieces, axis=0),
        velocity_secant=np.repeat(one.drag.velocity_secant, pieces),
        flow_secant=np.repeat(one.drag.flow_secant, pieces),
    )
    h = cable.length / pieces
    split = replace(
        one,
        arc_length=(np.arange(pieces) + 0.5) * h,
        length=np.full(pieces, h),
        drag=drag,
        **repeat,
    )
    lam = np.array([0.0, 0.8j, 3.0j, -0.2 + 1.1j])
    for at in ("top", "bottom"):
        transfers = [
            SegmentTransfer(equilibrium=cable.equilibrium, stations=s) for s in (one, split)
        ]
        whole, cut = (t.end_response(lam, at=at, plane=plane).impedance for t in transfers)
        assert _relative(cut, whole) < 1e-10


# --------------------------------------------------------------------------- convergence
@pytest.mark.parametrize("plane", ["in-plane", "lateral"])
def test_segments_converge_to_the_ode(smooth_in_current, plane):
    """DeLaurier's segments converge to the integrated ODE at second order (mean values
    over each segment are a midpoint rule): the error falls 3.5-4.5 times per doubling,
    and is below 2e-3 at 64 segments (a curved line in a 0.8 m/s current)."""
    lam = np.array([0.05j, 0.6j, -0.1 + 1.5j])
    exact = smooth_in_current.end_impedance(lam, plane=plane, method="ode", rtol=1e-11)
    errors = [
        _relative(smooth_in_current.end_impedance(lam, plane=plane, segments=n), exact)
        for n in (16, 32, 64)
    ]
    assert errors[-1] < 2e-3
    for coarse, fine in itertools.pairwise(errors):
        assert 3.5 < coarse / fine < 4.5


@pytest.mark.parametrize("plane", ["in-plane", "lateral"])
def test_magnus_agrees_with_solve_ivp(curved_in_current, plane):
    """Two independent integrations of the same ODE (sixth-order Magnus with grid halving,
    and DOP853): agree to 1e-7 at rtol 1e-9 / 1e-11, across the kink of the drag
    derivatives where the normal flow changes sign."""
    lam = np.array([0.01j, 0.4j, 2.0j, -0.3 + 0.9j])
    ode = curved_in_current.end_impedance(lam, plane=plane, method="ode", rtol=1e-11)
    magnus = curved_in_current.end_impedance(lam, plane=plane, method="magnus", rtol=1e-9)
    assert _relative(magnus, ode) < 1e-7


# --------------------------------------------------------------------------- identities
@pytest.mark.parametrize("lam", [0.0, 0.5j, 0.2 + 1.0j])
def test_symmetric_line_reversed(lam):
    """A line hung between two points at the same height is its own mirror image: the
    bottom end's impedance is the top end's with x reversed (1e-9)."""
    case = suspended(anchor=(-200.0, -50.0), fairlead=(0.0, -50.0), axial=1e8)
    cable = LinearCable.from_statics(cb.statics(case))
    top = cable.end_impedance(lam, at="top", method="magnus", rtol=1e-11)[0]
    bottom = cable.end_impedance(lam, at="bottom", method="magnus", rtol=1e-11)[0]
    mirror = np.diag([-1.0, 1.0])
    assert _relative(mirror @ bottom @ mirror, top) < 1e-9


@EVERY_TRANSFER
def test_states_meet_both_end_conditions(curved_in_current, method):
    """The state along the cable vanishes in displacement at the fixed end and equals the
    imposed displacement at the moving end (to 1e-12 of it), whatever the transfer."""
    lam = np.array([0.3j, 1.2j])
    response = curved_in_current.end_response(lam, method=method, rtol=1e-10, segments=16)
    d = np.array([0.3, -1.0 + 0.2j])
    states = response.states(d)
    assert np.max(np.abs(states[:, 0, :2])) < 1e-12
    phi = curved_in_current.equilibrium.result.top_angle
    rotation = np.array([[math.cos(phi), -math.sin(phi)], [math.sin(phi), math.cos(phi)]])
    top = np.einsum("ab,mb->ma", rotation, states[:, -1, :2])
    assert np.max(np.abs(top - d)) < 1e-12


def test_grounded_line_is_linearised_from_its_touchdown():
    """Part of the line on the seabed: the linear equations hold from the touchdown up,
    the grounded part enters as the touchdown's boundary condition (tests/
    test_linear_grounded.py checks it against the statics and MoorPy)."""
    case = suspended(anchor=(-280.0, -80.0), fairlead=(0.0, -2.0)).replace(
        {"cable.length": 300.0, "seabed": {"friction": 0.0}}
    )
    result = cb.statics(case)
    cable = LinearCable.from_statics(result)
    assert result.length_on_seabed > 0
    assert cable.equilibrium.start == result.length_on_seabed
    assert cable.segments(16).arc_length[0] > result.length_on_seabed


# --------------------------------------------------------------------------- the family
@pytest.mark.parametrize("settings", [StabilitySettings, FrequencySettings])
def test_case_file_methods_are_the_transfer_table(settings):
    """The settings list the transfer names without importing linear/ (the models layer
    does not): the literals and the table must be the same."""
    assert set(get_args(settings.model_fields["method"].annotation)) == set(TRANSFERS)


@pytest.mark.parametrize("plane", ["in-plane", "lateral"])
@pytest.mark.parametrize("at", ["top", "bottom"])
def test_users_transfer_agrees_with_the_segments(smooth_in_current, plane, at):
    """The same 16 constant-coefficient segments by the user's class (Pade ``expm``,
    Householder QR) and by ``segments`` (closed forms, the Taylor exponential, Gram-Schmidt):
    the impedances agree to rounding, 1e-10, and so do the analytic normalisations
    ``sum log |det R|`` that the stability's characteristic function adds (1e-10 of the
    largest: they depend on the state's scaling, which is the same, but not on the
    orthonormal bases, which the two QRs choose differently)."""
    lam = np.array([0.0, 0.05j, 0.6j, -0.1 + 1.5j])
    mine = smooth_in_current.transfer(ScipySegments, segments=16)
    assert isinstance(mine, ScipySegments)
    ours = smooth_in_current.transfer("segments", segments=16)
    a, b = (t.end_response(lam, at=at, plane=plane) for t in (mine, ours))
    assert _relative(a.impedance, b.impedance) < 1e-10
    logs = [np.log(np.abs(np.linalg.det(r.triangles))).sum(axis=0) for r in (a, b)]
    assert np.max(np.abs(logs[0] - logs[1])) < 1e-10 * np.max(np.abs(logs[1]))


@pytest.mark.parametrize(
    ("options", "message"),
    [
        ({"method": "rk4"}, "method 'rk4'"),
        ({"method": dict}, "subclass of cablebody.linear.Transfer"),
        ({"method": Transfer}, "concrete subclass"),
        ({"method": "magnus", "drag_derivatives": "any"}, "drag_derivatives"),
        ({"plane": "vertical"}, "plane must be"),
        ({"at": "middle"}, "at must be"),
    ],
    ids=["unknown-name", "not-a-transfer", "abstract", "drag-derivatives", "plane", "end"],
)
def test_bad_arguments_are_input_errors(curved_in_current, options, message):
    """A bad argument is an InputError (and so a ValueError) naming what was wrong."""
    with pytest.raises(LinearInputError, match=message) as raised:
        curved_in_current.end_response(0.5j, **options)
    assert isinstance(raised.value, cb.InputError) and isinstance(raised.value, ValueError)


# --------------------------------------------------------------------------- drag
def test_breslin_mode_gives_his_appendix_b_derivatives():
    """drag = "breslin" with Breslin's law: the velocity derivative is (B7), the angle
    derivative (B8), and the tangential-velocity one (B6) is zero. 1e-12."""
    law = cb.Cable(
        length=1, diameter=0.05, mass_per_length=1, drag={"law": "breslin", "normal": 1.2}
    ).drag
    phi = np.array([0.2, 0.7, 1.3])
    speed, d = 0.9, 0.05
    derivatives = drag_derivatives(
        law, "breslin", RHO, d, speed * np.cos(phi), -speed * np.sin(phi)
    )
    s2 = np.sin(phi) ** 2
    f_v = RHO * d * 1.2 * speed * (1 + 7 * s2 - 2 * s2**2) / 6
    f_phi = RHO * d * 1.2 * speed**2 * (1 + 6 * s2) * np.cos(phi) / 6
    jf = derivatives.flow
    angle_derivative = speed * (np.sin(phi) * jf[:, 1, 0] + np.cos(phi) * jf[:, 1, 1])
    assert np.allclose(derivatives.velocity[:, 1, 1], f_v, rtol=1e-12, atol=0)
    assert np.allclose(angle_derivative, f_phi, rtol=1e-12, atol=0)
    assert np.all(derivatives.velocity[:, 1, 0] == 0)


@pytest.mark.parametrize("law", ["normal-tangential", "hoerner", "breslin"])
def test_equivalent_linearisation_limits(law):
    """Describing functions: tend to the Jacobian as the amplitude vanishes (1e-6 at
    1e-5 m/s), and with no current a quadratic normal drag gives Morison's
    ``8/(3 pi) k a`` (1e-6; the trapezoidal rule on the periodic integrand)."""
    coefficients = {
        "normal-tangential": {"normal": 1.2, "tangential": 0.02},
        "hoerner": {"C_a0": 0.035, "K": 1.15},
        "breslin": {"normal": 1.2},
    }[law]
    drag = cb.Cable(
        length=1, diameter=0.05, mass_per_length=1, drag={"law": law, **coefficients}
    ).drag
    v_t, v_n = np.array([0.6]), np.array([-0.5])
    small = equivalent_derivatives(drag, RHO, 0.05, v_t, v_n, [1e-5], [1e-5], [1e-5])
    exact = drag_derivatives(drag, "jacobian", RHO, 0.05, v_t, v_n)
    assert _relative(small.flow, exact.flow) < 1e-6
    assert abs(small.flow_secant[0] / exact.flow_secant[0] - 1) < 1e-6
    if law == "normal-tangential":
        amplitude = 0.4
        still = equivalent_derivatives(
            drag, RHO, 0.05, [0.0], [0.0], [0.0], [amplitude], [amplitude]
        )
        morison = 8 / (3 * np.pi) * 0.5 * RHO * 1.2 * 0.05 * amplitude
        assert abs(still.flow[0, 1, 1] / morison - 1) < 1e-6
        assert abs(still.flow_secant[0] / morison - 1) < 1e-6


@pytest.mark.parametrize("plane", ["in-plane", "lateral"])
def test_wall_tension_option_is_breslins_table_1(plane):
    """``wall_tension=True`` (Breslin's Table 1) strings the cable with the wall tension
    ``T_e - rho g A (z_s - z)``: a weightless horizontal line 500 m deep is then a taut
    string of that (smaller) tension, ``-T_w/(1+e_w) k coth kL`` (Breslin's A5 strain on the
    wall tension), to 1e-10; the default (Table 2, effective tension) is not (by ~4 %)."""
    length, axial, depth = 100.0, 1e8, 500.0
    stretched = length * (1 + 2e4 / axial)
    case = cb.Case(
        fluid={"density": RHO},
        cable={
            "length": length,
            "diameter": 0.05,
            "mass_per_length": 2.0,
            "weight_in_water": 0.0,
            "axial_stiffness": axial,
        },
        ends={"anchor": (-stretched, -depth), "fairlead": (0.0, -depth)},
    )
    equilibrium = cb.statics(case)
    props = case.cable.properties(RHO, 9.81)
    wall = equilibrium.top_tension - RHO * 9.81 * case.cable.area * depth
    strain = wall / axial
    lam = 0.9j
    k = lam * np.sqrt((1 + strain) * (2.0 + props.added_mass_per_length) / wall)
    expected = -wall / (1 + strain) * k / np.tanh(k * length)
    table_1 = LinearCable.from_statics(equilibrium, wall_tension=True)
    table_2 = LinearCable.from_statics(equilibrium)
    index = (1, 1) if plane == "in-plane" else (0, 0)
    got = table_1.end_impedance(lam, plane=plane, segments=2)[0][index]
    assert abs(got / expected - 1) < 1e-10
    default = table_2.end_impedance(lam, plane=plane, segments=2)[0][index]
    assert abs(default / expected - 1) > 0.01


# --------------------------------------------------------------------------- transfer kernels
# The fast 2 x 2 exponential and the small thin QR of linear/transfer/exponential.py against scipy's
# Pade expm and numpy's Householder QR (independent implementations).
_TWO_BY_TWO = {
    "random": np.array([[0.3 + 1.2j, -0.7 + 0.1j], [2.1 - 0.4j, -0.5 + 0.9j]]),
    "defective": np.array([[0.4 + 0.2j, 1.0], [0.0, 0.4 + 0.2j]]),  # one Jordan block
    "nilpotent": np.array([[0.0, 3.0], [0.0, 0.0]]),  # a cable segment at lambda = 0
    "nearly-defective": np.array([[1e-6, 1.0], [1e-9, -1e-6]]),
    "spread-20": np.array([[0.0, 1.0], [100.0, 0.0]]),  # eigenvalues +-10: 3 pieces
}


@pytest.mark.parametrize("name", list(_TWO_BY_TWO))
def test_closed_form_2x2_exponential_is_expm(name):
    from scipy.linalg import expm

    from cablebody.linear.transfer.exponential import expm_pieces_2x2, expm_pieces_general

    matrix = _TWO_BY_TWO[name]
    stack = matrix[None, None]
    out, pieces = expm_pieces_2x2(stack)
    _, expected_pieces = expm_pieces_general(stack)
    assert np.array_equal(pieces, expected_pieces)
    # scipy's Pade approximant itself is good to about 1e-13 here (spread-20: 1.2e-13)
    assert _relative(out[0, 0], expm(matrix / pieces[0])) < 1e-12
    assert _relative(np.linalg.matrix_power(out[0, 0], int(pieces[0])), expm(matrix)) < 1e-12


def test_closed_form_2x2_exponential_of_a_string_segment():
    """``[[0, 1], [k^2, 0]]`` over ``h``: ``[[cosh kh, sinh kh / k], [k sinh kh, cosh kh]]``."""
    from cablebody.linear.transfer.exponential import expm_pieces_2x2

    k, h = 10.0, 1.0
    out, pieces = expm_pieces_2x2(np.array([[[[0.0, h], [k * k * h, 0.0]]]]))
    x = k * h / pieces[0]  # 20 / 8 rounded up: 3 pieces
    exact = np.array([[np.cosh(x), np.sinh(x) / k], [k * np.sinh(x), np.cosh(x)]])
    assert pieces[0] == 3
    assert _relative(out[0, 0], exact) < 1e-15


@pytest.mark.parametrize("k", [1, 2])
def test_small_thin_qr(k):
    from cablebody.linear.transfer.exponential import thin_qr

    rng = np.random.default_rng(4)
    a = rng.normal(size=(7, 4, k)) + 1j * rng.normal(size=(7, 4, k))
    a[0, :, -1] = a[0, :, 0] * (1 + 1e-6)  # nearly dependent columns
    q, r = thin_qr(a)
    assert _relative(q @ r, a) < 1e-14
    eye = np.broadcast_to(np.eye(k), (7, k, k))
    assert np.max(np.abs(np.swapaxes(q.conj(), -1, -2) @ q - eye)) < 1e-12
    assert np.all(np.tril(r, -1) == 0) and np.all(np.diagonal(r, axis1=-2, axis2=-1).real > 0)
    # The same subspace and |det R| as Householder's QR.
    _, r_householder = np.linalg.qr(a)
    assert _relative(np.abs(np.linalg.det(r)), np.abs(np.linalg.det(r_householder))) < 1e-12
