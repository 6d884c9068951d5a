"""The closed-form elastic catenary: its own identities, independent checks, error cases.

Every check here is independent of the solver's iteration: the differential equations of
the line (by finite differences of the returned profile), an ODE integration from the
anchor, classical inextensible closed forms, force and moment balance of the whole line,
finite differences of re-solves for the stiffness, and the mirror/reversal symmetries.
"""

from __future__ import annotations

import math
from dataclasses import FrozenInstanceError

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from scipy.integrate import quad, solve_ivp

from cablebody.statics.catenary import CatenarySolution, solve_catenary
from cablebody.statics.errors import NoEquilibriumError

# Lines of every profile type: (span, height, length, weight, compliance, seabed, friction)
LINES = {
    "suspended": (400.0, 200.0, 500.0, 1000.0, 1e-9, False, 0.0),
    "suspended_inextensible": (400.0, 200.0, 500.0, 1000.0, 0.0, False, 0.0),
    "u_shaped": (300.0, 50.0, 500.0, 800.0, 2e-9, False, 0.0),
    "fairlead_below": (300.0, -80.0, 400.0, 800.0, 2e-9, False, 0.0),
    "taut_stretched": (600.0, 150.0, 615.0, 300.0, 1e-8, False, 0.0),
    "buoyant": (100.0, 50.0, 130.0, -200.0, 1e-8, False, 0.0),
    "buoyant_fairlead_below": (100.0, -30.0, 130.0, -200.0, 1e-8, False, 0.0),
    "seabed_frictionless": (800.0, 150.0, 900.0, 1200.0, 5e-10, True, 0.0),
    "seabed_friction": (800.0, 150.0, 900.0, 1200.0, 5e-10, True, 0.6),
    "seabed_friction_slack_anchor": (760.0, 150.0, 900.0, 1200.0, 5e-10, True, 1.0),
    "seabed_inextensible": (800.0, 150.0, 900.0, 1200.0, 0.0, True, 0.3),
    "seabed_but_suspended": (450.0, 200.0, 500.0, 1000.0, 1e-9, True, 0.5),
    "soft_rope": (80.0, 30.0, 100.0, 5.0, 1e-3, False, 0.0),
}


def solve(name: str) -> CatenarySolution:
    span, height, length, weight, compliance, seabed, friction = LINES[name]
    return solve_catenary(span, height, length, weight, compliance, seabed, friction)


def fourth_order_derivative(f, s, ds):
    """Central difference of f at s, error O(ds^4)."""
    return (-f(s + 2 * ds) + 8 * f(s + ds) - 8 * f(s - ds) + f(s - 2 * ds)) / (12 * ds)


def moment_about_anchor(sol: CatenarySolution) -> tuple[float, float]:
    """Net moment on the whole line about the anchor, N m, and its scale.

    On the line: the fairlead pulls with (H, V_F) at (span, height); the anchor force acts
    at the origin; on the seabed weight and normal reaction cancel point by point and the
    friction acts at z = 0 (no moment). What is left is the weight of the suspended part at
    the returned shape, integrated by adaptive quadrature split at the vertex (V = 0), where
    a slack line turns sharply.
    """
    lower, upper = sol.length_on_seabed, sol.length
    points = None
    if sol.weight != 0:
        vertex = lower - sol.vertical_tension / sol.weight
        points = [vertex] if lower < vertex < upper else None
    integral = quad(
        lambda s: sol.profile([s])[0, 0],
        lower,
        upper,
        points=points,
        epsabs=1e-14 * upper * max(sol.span, 1e-300),
        epsrel=1e-12,
        limit=400,
    )[0]
    weight_moment = -sol.weight * integral
    fairlead = sol.span * sol.fairlead_vertical_tension - sol.height * sol.horizontal_tension
    scale = (
        abs(sol.span * sol.fairlead_vertical_tension)
        + abs(sol.height * sol.horizontal_tension)
        + abs(sol.weight) * sol.length * sol.span
    )
    return fairlead + weight_moment, scale


# ----------------------------------------------------------------------- the ODEs
@pytest.mark.parametrize("name", LINES)
def test_profile_satisfies_the_cable_equations(name):
    """dx/ds = (1 + T/EA) cos phi, dz/ds = (1 + T/EA) sin phi, d(T sin phi)/ds = w and
    T cos phi = H on the suspended part; on the seabed z = phi = 0 and dT/ds = mu w where
    taut. Fourth-order differences with ds = L/2000: truncation ~ (ds * curvature)^4 and
    rounding ~ 1e-16 L / ds, both below the 1e-8 tolerance (relative to the stretch factor,
    the weight and H)."""
    sol = solve(name)
    L, w, C = sol.length, sol.weight, sol.compliance
    # a step well below the smallest radius of curvature H/|w| (at the touchdown or vertex)
    ds = min(L / 2000, 2e-3 * sol.horizontal_tension / abs(w))
    lb = sol.length_on_seabed
    s = np.linspace(3 * ds, L - 3 * ds, 301)
    suspended = s[s > lb + 3 * ds]
    grounded = s[s < lb - 3 * ds]

    def row(k):
        return lambda arg: sol.profile(arg)[k]

    _, _, tension, phi = sol.profile(suspended)
    stretch = 1 + tension * C
    np.testing.assert_allclose(
        fourth_order_derivative(row(0), suspended, ds), stretch * np.cos(phi), rtol=0, atol=1e-8
    )
    np.testing.assert_allclose(
        fourth_order_derivative(row(1), suspended, ds), stretch * np.sin(phi), rtol=0, atol=1e-8
    )
    vertical = lambda arg: sol.profile(arg)[2] * np.sin(sol.profile(arg)[3])  # noqa: E731
    np.testing.assert_allclose(
        fourth_order_derivative(vertical, suspended, ds), w, rtol=1e-8, atol=0
    )
    np.testing.assert_allclose(tension * np.cos(phi), sol.horizontal_tension, rtol=1e-12)
    if grounded.size:
        _, zg, tg, phig = sol.profile(grounded)
        assert np.all(zg == 0) and np.all(phig == 0)
        # keep the stencils off the kink where the friction brings the tension to zero
        if sol.friction > 0:
            slack_end = lb - sol.horizontal_tension / (sol.friction * w)
            smooth = np.abs(grounded - slack_end) > 3 * ds
        else:
            smooth = np.ones_like(grounded, dtype=bool)
        np.testing.assert_allclose(
            fourth_order_derivative(row(0), grounded[smooth], ds),
            1 + tg[smooth] * C,
            rtol=0,
            atol=1e-9,
        )
        taut = smooth & (tg > 0)
        slope = fourth_order_derivative(row(2), grounded[taut], ds)
        np.testing.assert_allclose(slope, sol.friction * w, rtol=0, atol=1e-8 * w)


@pytest.mark.parametrize("name", LINES)
def test_ode_integration_from_the_anchor_reaches_the_fairlead(name):
    """Integrating the cable equations from the touchdown (or anchor) with the returned H and
    V_0 by an adaptive Runge-Kutta method (rtol 1e-12) lands on the fairlead to 1e-9 L: an
    independent method for the suspended part."""
    sol = solve(name)
    w, C, H = sol.weight, sol.compliance, sol.horizontal_tension
    x0 = sol.profile([sol.length_on_seabed])[0, 0]

    def rhs(s, y):
        v = sol.vertical_tension + w * (s - sol.length_on_seabed)
        t = math.hypot(H, v)
        return [(1 + t * C) * H / t, (1 + t * C) * v / t]

    out = solve_ivp(
        rhs,
        (sol.length_on_seabed, sol.length),
        [x0, 0.0],
        method="DOP853",
        rtol=1e-12,
        atol=1e-12 * sol.length,
    )
    np.testing.assert_allclose(out.y[:, -1], [sol.span, sol.height], rtol=0, atol=1e-9 * sol.length)


@pytest.mark.parametrize("name", LINES)
def test_end_positions(name):
    """The profile starts at the anchor and ends at the requested fairlead to 1e-10 of L."""
    sol = solve(name)
    start, end = sol.profile([0.0, sol.length])[:2].T
    np.testing.assert_allclose(start, [0.0, 0.0], rtol=0, atol=1e-10 * sol.length)
    np.testing.assert_allclose(end, [sol.span, sol.height], rtol=0, atol=1e-10 * sol.length)
    assert sol.residual <= 1e-12 * max(sol.length, math.hypot(sol.span, sol.height))


@pytest.mark.parametrize("name", LINES)
def test_end_tensions_match_the_profile(name):
    """The reported end tensions and angles are those of the profile (to 1e-12)."""
    sol = solve(name)
    _, _, tension, phi = sol.profile([0.0, sol.length])
    np.testing.assert_allclose(tension, [sol.anchor_tension, sol.fairlead_tension], rtol=1e-12)
    np.testing.assert_allclose(phi[1], sol.fairlead_angle, rtol=0, atol=1e-12)
    if sol.anchor_tension > 0:
        np.testing.assert_allclose(phi[0], sol.anchor_angle, rtol=0, atol=1e-12)


# ----------------------------------------------------------------------- balance
@pytest.mark.parametrize("name", LINES)
def test_force_balance_of_the_whole_line(name):
    """Anchor force + fairlead force + weight + seabed reaction and friction = 0, with the
    friction within the Coulomb bound mu N (N = w L_b), and the moment about the anchor of
    the fairlead force and the weight at the returned shape = 0 to 1e-11 of its scale."""
    sol = solve(name)
    w, lb = sol.weight, sol.length_on_seabed
    on_line = -sol.anchor_force - sol.fairlead_force  # the supports' forces on the line
    weight = np.array([0.0, -w * sol.length])
    normal = np.array([0.0, w * lb])
    friction = -(on_line + weight + normal)
    assert friction[1] == pytest.approx(0.0, abs=1e-12 * abs(w) * sol.length)
    assert -1e-9 * sol.fairlead_tension <= -friction[0] <= sol.friction * w * lb * (1 + 1e-12)
    if sol.friction == 0:
        assert friction[0] == pytest.approx(0.0, abs=1e-12 * sol.fairlead_tension)
    moment, scale = moment_about_anchor(sol)
    assert abs(moment) <= 1e-11 * scale


# ----------------------------------------------------------------------- independent closed forms
@pytest.mark.parametrize(
    "span, height, length", [(400, 200, 500), (100, -60, 300), (50, 0, 51), (10, 9, 200)]
)
def test_inextensible_suspended_line_matches_the_classical_catenary(span, height, length):
    """Inextensible, no seabed: sqrt(L^2 - h^2) = (2H/w) sinh(w span / (2H)) (the classical
    identity, e.g. Irvine, Cable Structures, 1981), to 1e-12."""
    w = 37.0
    sol = solve_catenary(span, height, length, w)
    H = sol.horizontal_tension
    assert 2 * H / w * math.sinh(w * span / (2 * H)) == pytest.approx(
        math.sqrt(length**2 - height**2), rel=1e-12
    )


@pytest.mark.parametrize("height", [20.0, 150.0, 400.0])
def test_inextensible_grounded_line_matches_the_classical_catenary(height):
    """Inextensible, frictionless seabed: the suspended part is a catenary with its vertex at
    the touchdown, h = (H/w)(cosh(w a/H) - 1), L_s = (H/w) sinh(w a/H), and the layback is
    L - L_s + a (a the suspended part's span); checked to 1e-11."""
    w, length = 500.0, 1000.0
    span = length - 0.6 * height  # between the slack limit L - h and the taut one
    sol = solve_catenary(span, height, length, w, seabed=True)
    H, suspended = sol.horizontal_tension, length - sol.length_on_seabed
    a = H / w * math.asinh(w * suspended / H)
    assert H / w * (math.cosh(w * a / H) - 1) == pytest.approx(height, rel=1e-11)
    assert sol.length_on_seabed + a == pytest.approx(span, rel=1e-11)
    assert sol.vertical_tension == 0.0 and sol.anchor_tension == pytest.approx(H, rel=1e-15)


@pytest.mark.parametrize("name", ["suspended", "u_shaped", "seabed_friction", "taut_stretched"])
def test_inextensible_limit(name):
    """As EA -> infinity the elastic solution tends to the inextensible one linearly in
    1/EA (the first-order stretch): H's departure from the inextensible value at 1/EA = c
    (strain ~1e-5) is 10 times that at c/10, to 1 %. (taut_stretched is lengthened so that
    it can exist without stretch.)"""
    span, height, length, weight, _, seabed, friction = LINES[name]
    if name == "taut_stretched":
        length = 640.0
    rigid = solve_catenary(span, height, length, weight, 0.0, seabed, friction)
    c = 1e-5 / rigid.horizontal_tension  # a strain T/EA of ~1e-5
    h1, h2 = (
        solve_catenary(span, height, length, weight, k, seabed, friction).horizontal_tension
        for k in (c, c / 10)
    )
    first, second = h1 - rigid.horizontal_tension, h2 - rigid.horizontal_tension
    assert first / second == pytest.approx(10.0, rel=1e-2)
    assert abs(second) / rigid.horizontal_tension < 1e-4


# ----------------------------------------------------------------------- stiffness
@pytest.mark.parametrize("name", LINES)
def test_stiffness_against_finite_differences(name):
    """The analytic 2x2 fairlead stiffness equals central differences of re-solves with
    steps of 2e-5 L (truncation ~ 4e-10, rounding ~ 1e-12 L K/(K 2e-5 L) ~ 5e-8), to 1e-6
    of its norm."""
    span, height, length, weight, compliance, seabed, friction = LINES[name]
    sol = solve(name)
    step = 2e-5 * length
    k_fd = np.empty((2, 2))
    for j, (dx, dz) in enumerate([(step, 0.0), (0.0, step)]):
        plus = solve_catenary(span + dx, height + dz, length, weight, compliance, seabed, friction)
        minus = solve_catenary(span - dx, height - dz, length, weight, compliance, seabed, friction)
        k_fd[:, j] = (
            np.array([plus.horizontal_tension, plus.fairlead_vertical_tension])
            - np.array([minus.horizontal_tension, minus.fairlead_vertical_tension])
        ) / (2 * step)
    k = sol.stiffness()
    np.testing.assert_allclose(k, k_fd, rtol=0, atol=1e-6 * np.abs(k_fd).max())


@pytest.mark.parametrize("name", ["suspended", "u_shaped", "seabed_frictionless", "buoyant"])
def test_stiffness_is_symmetric_positive_definite_without_friction(name):
    """Without friction the line is conservative: K is symmetric and positive definite."""
    k = solve(name).stiffness()
    assert k[0, 1] == pytest.approx(k[1, 0], rel=1e-10)
    assert np.all(np.linalg.eigvalsh(0.5 * (k + k.T)) > 0)


# ----------------------------------------------------------------------- symmetries
@pytest.mark.parametrize("height", [60.0, -60.0, 0.0])
def test_buoyant_line_is_the_mirror_image(height):
    """A line with weight -w is the z-mirror of the line with weight w and height -h: the
    same H, opposite vertical tensions, mirrored profile (to 1e-12)."""
    floating = solve_catenary(200, height, 260, -40.0, 1e-7)
    sinking = solve_catenary(200, -height, 260, 40.0, 1e-7)
    assert floating.horizontal_tension == pytest.approx(sinking.horizontal_tension, rel=1e-12)
    assert floating.vertical_tension == pytest.approx(-sinking.vertical_tension, rel=1e-12)
    s = np.linspace(0, 260, 7)
    np.testing.assert_allclose(
        floating.profile(s), np.diag([1, -1, 1, -1]) @ sinking.profile(s), rtol=1e-12, atol=1e-9
    )


@pytest.mark.parametrize("height", [90.0, -90.0, 0.0])
def test_reversed_line(height):
    """Swapping the ends (height -> -height) gives the same line run backwards: the same H,
    the anchor's vertical tension becomes minus the fairlead's (to 1e-12)."""
    forward = solve_catenary(250, height, 330, 75.0, 3e-8)
    backward = solve_catenary(250, -height, 330, 75.0, 3e-8)
    assert forward.horizontal_tension == pytest.approx(backward.horizontal_tension, rel=1e-12)
    assert forward.vertical_tension == pytest.approx(
        -backward.fairlead_vertical_tension, rel=1e-12, abs=1e-9
    )


@pytest.mark.parametrize("friction", [0.0, 0.8])
def test_seabed_irrelevant_when_the_line_is_off_it(friction):
    """With V at the anchor >= 0 the seabed case is the free-hanging one (to 1e-13)."""
    free = solve_catenary(450, 200, 500, 1000, 1e-9)
    assert free.vertical_tension > 0
    on = solve_catenary(450, 200, 500, 1000, 1e-9, seabed=True, friction=friction)
    assert on.length_on_seabed == 0
    assert on.horizontal_tension == pytest.approx(free.horizontal_tension, rel=1e-13)
    assert on.vertical_tension == pytest.approx(free.vertical_tension, rel=1e-13)


# ----------------------------------------------------------------------- special shapes
@pytest.mark.parametrize("height", [0.0, 120.0, -120.0])
def test_vertical_slack_line(height):
    """Span 0, slack: two vertical legs meeting at the bottom, H = 0 and, inextensible,
    V at the anchor = -w (L - h)/2 (the anchor leg's weight), V at the fairlead w (L + h)/2."""
    w, length = 30.0, 400.0
    sol = solve_catenary(0.0, height, length, w)
    assert sol.horizontal_tension == 0.0
    assert sol.vertical_tension == pytest.approx(-w * (length - height) / 2, rel=1e-13)
    assert sol.fairlead_vertical_tension == pytest.approx(w * (length + height) / 2, rel=1e-13)
    bottom = sol.profile([(length - height) / 2])[:, 0]
    assert bottom[1] == pytest.approx(-(length - height) / 2, rel=1e-12)
    assert bottom[2] == pytest.approx(0.0, abs=1e-9 * w * length)


@pytest.mark.parametrize("seabed", [False, True])
def test_vertical_taut_elastic_line(seabed):
    """Span 0, elastic line shorter than the height: straight up, stretched by its tension;
    h = L + (V_A + V_F) L/(2 EA) with V_F = V_A + w L (a seabed is not touched)."""
    w, length, ea, height = 50.0, 100.0, 1e6, 101.0
    sol = solve_catenary(0.0, height, length, w, 1 / ea, seabed=seabed)
    assert sol.length_on_seabed == 0.0
    mean_tension = (height / length - 1) * ea
    assert sol.horizontal_tension == 0.0
    assert sol.vertical_tension == pytest.approx(mean_tension - w * length / 2, rel=1e-12)


def test_u_shape_dips_below_the_anchor():
    """Without seabed a slack line leaves the anchor downwards (V < 0) and dips below it."""
    sol = solve("u_shaped")
    assert sol.vertical_tension < 0
    z = sol.profile(np.linspace(0, sol.length, 201))[1]
    assert z.min() < -1.0


@pytest.mark.parametrize("name", ["seabed_frictionless", "seabed_friction", "seabed_inextensible"])
def test_grounded_line_stays_on_or_above_the_seabed(name):
    """With a seabed no point of the line is below it, and the line leaves it tangentially."""
    sol = solve(name)
    z = sol.profile(np.linspace(0, sol.length, 2001))[1]
    assert z.min() >= -1e-12 * sol.length
    assert sol.profile([sol.length_on_seabed])[3, 0] == pytest.approx(0.0, abs=1e-12)


def test_friction_slack_anchor():
    """With enough friction the tension reaches zero before the anchor (max(0, ...))."""
    sol = solve("seabed_friction_slack_anchor")
    assert sol.anchor_tension == 0.0
    slack_from = sol.length_on_seabed - sol.horizontal_tension / (sol.friction * sol.weight)
    assert slack_from > 0
    tension = sol.profile(np.linspace(0, 0.99 * slack_from, 5))[2]
    assert np.all(tension == 0.0)


def test_weightless_elastic_line():
    """w = 0: a straight bar, T = EA (chord/L - 1)."""
    sol = solve_catenary(30.0, 40.0, 49.0, 0.0, 1e-6)
    assert sol.fairlead_tension == pytest.approx((50.0 / 49.0 - 1) * 1e6, rel=1e-14)
    np.testing.assert_allclose(sol.profile([49.0])[:2, 0], [30.0, 40.0], rtol=1e-14)


def test_nearly_taut_inextensible_line():
    """Slack of 1e-9 of the length: a very large but finite tension, ends still exact."""
    length = 500.0
    span = length * (1 - 1e-9)
    sol = solve_catenary(span, 0.0, length, 10.0)
    # parabolic sag: L - span = w^2 span^3 / (24 H^2)
    assert sol.horizontal_tension == pytest.approx(
        math.sqrt(10.0**2 * span**3 / (24 * (length - span))), rel=1e-6
    )
    assert sol.residual <= 1e-12 * length


def test_result_is_frozen():
    with pytest.raises(FrozenInstanceError):
        solve("suspended").horizontal_tension = 1.0


# ----------------------------------------------------------------------- errors
@pytest.mark.parametrize(
    "args, kwargs, match",
    [
        ((400, 300, 499, 10.0), {}, "cannot span a chord"),  # inextensible, too short
        ((300, 400, 500, 10.0), {}, "cannot span a chord"),  # inextensible, exactly taut
        ((0, 500, 400, 10.0), {}, "cannot span a chord"),  # vertical, too short
        ((300, -10, 500, 10.0, 1e-6, True), {}, "above the anchor"),  # fairlead below seabed
        ((300, 0, 500, 10.0, 1e-6, True), {}, "above the anchor"),  # fairlead on the seabed
        ((30, 40, 60, 0.0, 1e-6), {}, "weightless"),  # weightless, slack
        ((30, 40, 40, 0.0, 0.0), {}, "cannot span a chord"),  # weightless inextensible, short
        ((30, 40, 60, 0.0, 0.0), {}, "weightless"),  # weightless inextensible, slack
        ((100, 50, 500, 10.0, 0.0, True), {}, "pile up"),  # longer than L-shape on seabed
        ((0, 50, 500, 10.0, 1e-7, True), {}, "pile up"),  # vertical over the anchor, slack
    ],
)
def test_no_equilibrium(args, kwargs, match):
    with pytest.raises(NoEquilibriumError, match=match):
        solve_catenary(*args, **kwargs)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(span=-1.0), "span must be >= 0"),
        (dict(length=0.0), "length must be > 0"),
        (dict(height=math.nan), "height must be finite"),
        (dict(weight=math.inf), "weight must be finite"),
        (dict(compliance=-1e-9), "compliance"),
        (dict(friction=0.5), "friction needs seabed"),
        (dict(friction=-0.1, seabed=True), "friction must be >= 0"),
        (dict(rtol=0.0), "rtol"),
    ],
)
def test_invalid_input(kwargs, match):
    args = dict(span=100.0, height=20.0, length=150.0, weight=10.0) | kwargs
    with pytest.raises(ValueError, match=match):
        solve_catenary(**args)


def test_profile_rejects_arc_lengths_off_the_line():
    with pytest.raises(ValueError, match="arc lengths must lie in"):
        solve("suspended").profile([-1.0, 10.0])


# ----------------------------------------------------------------------- properties
lengths = st.floats(1.0, 5000.0)
fractions = st.floats(0.0, 1.3)
heights = st.floats(-1.3, 1.3)
weights = st.floats(-3.0, 4.5).map(lambda e: 10.0**e) | st.floats(-3.0, 4.5).map(
    lambda e: -(10.0**e)
)
strains = st.just(0.0) | st.floats(-9.0, -1.0).map(lambda e: 10.0**e)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(
    length=lengths,
    span_fraction=fractions,
    height_fraction=heights,
    weight=weights,
    strain=strains,
    seabed=st.booleans(),
    friction=st.floats(0.0, 1.5),
)
def test_every_answer_is_an_equilibrium(
    length, span_fraction, height_fraction, weight, strain, seabed, friction
):
    """Over wide ranges (L 1 m-5 km, w 1e-3-3e4 N/m either sign, strains wL/EA to 0.1, any
    geometry): a returned line meets both ends to 1e-10 L, balances moments to 1e-10 of
    their scale, never has negative tension nor dips below a seabed; a failure is a
    NoEquilibriumError, raised exactly when the geometry admits no equilibrium."""
    span, height = span_fraction * length, height_fraction * length
    compliance = strain / (abs(weight) * length)
    friction = friction if seabed else 0.0
    try:
        sol = solve_catenary(span, height, length, weight, compliance, seabed, friction)
    except NoEquilibriumError:
        assert not _certainly_feasible(span, height, length, weight, compliance, seabed)
        return
    assert not _certainly_infeasible(span, height, length, compliance, seabed)
    s = np.linspace(0.0, length, 401)
    x, z, tension, _ = sol.profile(s)
    np.testing.assert_allclose([x[0], z[0]], [0.0, 0.0], atol=1e-10 * length)
    np.testing.assert_allclose([x[-1], z[-1]], [span, height], atol=1e-10 * length)
    assert np.all(tension >= 0)
    if seabed and weight > 0:
        assert z.min() >= -1e-10 * length
    moment, scale = moment_about_anchor(sol)
    # plus what the position tolerance (1e-12 L) allows at the fairlead
    assert abs(moment) <= 1e-10 * scale + 1e-11 * length * sol.fairlead_tension


def _certainly_feasible(span, height, length, weight, compliance, seabed):
    """Geometry that admits an equilibrium with a margin (the solver must not refuse it)."""
    chord = math.hypot(span, height)
    margin = 1e-6 * length
    if compliance == 0 and chord > length - margin:
        return False
    if seabed and height < margin:
        return False
    if not seabed or weight < 0:
        return True
    # lying straight on the seabed and hanging vertically must not be too long (inextensible
    # bound; stretch only shortens the hanging length, so allow for it)
    hanging = height if compliance == 0 else 0.0
    return span > length - hanging + margin


def _certainly_infeasible(span, height, length, compliance, seabed):
    chord = math.hypot(span, height)
    return (compliance == 0 and chord > length * (1 + 1e-12)) or (seabed and height < 0)


# --------------------------------------------------------------------------- issue 9
@pytest.mark.parametrize("compliance", [0.0, 1e-6], ids=["inextensible", "elastic"])
def test_pile_up_message_gives_the_longest_feasible_line(compliance):
    """The reviewer's e15: 1000 m of line on a seabed, span 200 m, fairlead 78 m up. The
    longest line that reaches is the L-shape: the span along the seabed plus a vertical leg
    rising l + C w l^2/2 = 78 m under its own weight (inextensible: 200 + 78 = 278 m). Just
    below that length the line solves, just above it is refused (1e-6 either side: far
    beyond the solve's 1e-12 tolerance)."""
    span, height, weight = 200.0, 78.0, 300.0
    leg = (
        height
        if compliance == 0
        else (math.sqrt(1 + 2 * compliance * weight * height) - 1) / (compliance * weight)
    )
    longest = span + leg
    with pytest.raises(NoEquilibriumError, match="pile up") as info:
        solve_catenary(span, height, 1000.0, weight, compliance=compliance, seabed=True)
    assert f"at most {longest:.6g} m reaches it" in str(info.value)
    fits = solve_catenary(
        span, height, longest * (1 - 1e-6), weight, compliance=compliance, seabed=True
    )
    assert fits.length_on_seabed > 0
    with pytest.raises(NoEquilibriumError, match="pile up"):
        solve_catenary(
            span, height, longest * (1 + 1e-6), weight, compliance=compliance, seabed=True
        )


def test_taut_inextensible_message_tells_the_two_lengths_apart():
    """e14: "(214.672 m) ... (214.672 m)". A line 1e-7 m shorter than its chord: the message
    prints 12 digits and the difference."""
    span, height = 200.0, 78.0
    chord = math.hypot(span, height)
    with pytest.raises(NoEquilibriumError) as info:
        solve_catenary(span, height, chord - 1e-7, 300.0)
    message = str(info.value)
    assert f"{chord - 1e-7:.12g} m" in message and f"{chord:.12g} m" in message
    assert "length - chord = -1e-07 m" in message
