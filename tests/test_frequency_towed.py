"""A towed system driven by the towing point's surge and heave (issue 12 item 2):
``cablebody.frequency.towed.towed_response`` against the towed statics."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

import cablebody as cb
from cablebody.frequency.towed import towed_response

from conftest import EXAMPLES

OMEGA = 1e-4  # rad/s: the quasi-static limit (the O(omega^2) departure is ~1e-5 here)


def _towed_sphere_like():
    """examples/towed_body_stability.toml with a body whose forces do not depend on its
    attitude (no lift slope, attachment at the mass centre), as the towed statics models
    it: drag C_D = 0.3 along the relative velocity (C_X_u = -2 C_D, C_Z_alpha = -C_D in
    wind axes). The exact (Magnus) transfer along the cable, not DeLaurier's segments."""
    case = cb.load_case(EXAMPLES / "towed_body_stability.toml")
    return case.replace(
        {
            "body.attachment": 0.0,
            "body.derivatives.C_X_alpha": 0.0,
            "body.derivatives.C_Z_alpha": -0.3,
            "body.derivatives.C_Z_q": 0.0,
            "body.derivatives.C_Z_alphadot": 0.0,
            "stability.method": "magnus",
        }
    )


def test_slow_motion_translates_the_system():
    """As omega -> 0 the whole system follows the towing point (a uniform stream has no
    preferred place): the body's mass centre moves with it, does not pitch, and the top
    force does not change. The departures are i omega times rates of the statics (the
    next test), up to 70 s here: 1e-2 at 1e-4 rad/s."""
    case = _towed_sphere_like()
    response = towed_response(case, [OMEGA])
    motion = response.body_motion[0]
    np.testing.assert_allclose(motion[:2, :], np.eye(2), atol=1e-2)
    assert np.all(np.abs(motion[2]) < 1e-2)
    assert np.all(np.abs(response.top_force[0]) < 1e-2 * cb.statics(case).top_tension)


def test_slow_surge_is_the_statics_at_the_changed_speed():
    """A slow surge u of the towing point is a tow speed changed by its velocity i omega
    u: the tension perturbations at both ends, the body's depth and its trail per unit
    surge velocity equal the derivatives of the towed statics with the tow speed
    (central differences, h = 1e-3 U: 1e-7). 1e-4: the remaining O(omega) terms."""
    case = _towed_sphere_like()
    response = towed_response(case, [OMEGA])
    speed = case.tow.initial_speed
    h = 1e-3 * speed
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        up, down = (cb.statics(case.replace({"tow.speed": speed + s * h})) for s in (1, -1))

    def rate(key):
        return (up.summary()[key] - down.summary()[key]) / (2 * h)

    velocity = 1j * OMEGA
    assert (response.top_tension[0, 0] / velocity).real == pytest.approx(
        rate("top_tension"), rel=1e-4
    )
    assert (response.body_tension[0, 0] / velocity).real == pytest.approx(
        rate("bottom_tension"), rel=1e-4
    )
    # the body sits at -depth and -layback from the towing point (it trails in -x)
    assert (response.body_motion[0, 1, 0] / velocity).real == pytest.approx(
        -rate("depth"), rel=1e-4
    )
    trail = (response.body_motion[0, 0, 0] - 1) / velocity
    assert trail.real == pytest.approx(-rate("layback"), rel=1e-4)


def test_the_forced_system_is_singular_at_the_stability_roots():
    """With the towing point held the forced system is the stability's: its smallest
    singular value (rows scaled to unit size) at each longitudinal root of cb.stability
    is below 1e-8 of its value half a root's distance away (the roots are polished to
    1e-13 of the region)."""
    from cablebody.frequency.towed import towed_system
    from cablebody.stability.problem import StabilityProblem

    case = cb.load_case(EXAMPLES / "towed_body_stability.toml")
    problem = StabilityProblem.from_case(case)
    roots = np.array([r.growth_rate for r in cb.stability(case, modes=False).longitudinal][:6])
    spacing = np.min(np.abs(np.diff(np.sort_complex(roots))))
    system, _ = towed_system(
        problem, problem.transfer(), np.concatenate([roots, roots + 0.5 * spacing])
    )
    system = system / np.abs(system).max(axis=2, keepdims=True)
    smallest = np.linalg.svd(system, compute_uv=False)[:, -1]
    assert np.all(smallest[: roots.size] < 1e-8 * smallest[roots.size :])


def test_cb_frequency_and_the_command_give_the_towed_response(tmp_path):
    """cb.frequency on a towed case is towed_response (bit for bit); the command prints
    its JSON; with [waves] and the ship's [rao] a unit heave RAO gives the towing point
    the sea's own significant amplitude Hs/2 (1e-3: the grid's quadrature)."""
    import json

    from typer.testing import CliRunner

    from cablebody.cli import app

    case = cb.load_case(EXAMPLES / "towed_body_stability.toml").replace(
        {"frequency": {"range": ["0.1 rad/s", "2 rad/s"], "count": 5}}
    )
    result = cb.frequency(case)
    direct = towed_response(case, result.omega)
    np.testing.assert_array_equal(result.top_tension, direct.top_tension)
    path = tmp_path / "towed.toml"
    text = (EXAMPLES / "towed_body_stability.toml").read_text()
    path.write_text(text + '\n[frequency]\nrange = ["0.1 rad/s", "2 rad/s"]\ncount = 5\n')
    done = CliRunner().invoke(app, ["frequency", str(path), "--json"])
    assert done.exit_code == 0, done.output
    summary = json.loads(done.stdout)
    assert summary["configuration"] == "towed"
    first = summary["frequencies"][0]["top_tension_per_x"]
    assert complex(first["real"], first["imag"]) == pytest.approx(result.top_tension[0, 0])
    sea = case.replace(
        {
            "waves": {"spectrum": "jonswap", "hs": "2 m", "tp": "10 s", "points": 200},
            "rao": {"frequency": ["0.05 rad/s", "10 rad/s"], "heave": {"amplitude": [1, 1]}},
        }
    )
    statistics = cb.frequency(sea).sea.statistics
    assert statistics["top_heave"].significant == pytest.approx(1.0, rel=1e-3)
    assert statistics["body_heave"].significant > 0
    assert statistics["body_tension"].significant > 0
    # a ship that sways as well: the lateral family's responses join the sea's
    sway = {"frequency": ["0.05 rad/s", "10 rad/s"], "sway": {"amplitude": [1, 1]}}
    statistics = cb.frequency(sea.replace({"rao": sway})).sea.statistics
    assert statistics["top_sway"].significant == pytest.approx(1.0, rel=1e-3)
    assert 0 < statistics["body_sway"].significant < statistics["top_sway"].significant
    assert statistics["top_tension"].significant == 0.0  # no tension change to first order


def test_slow_sway_is_the_statics_in_a_cross_stream():
    """A slow sway u of the towing point moves the ship across the stream at i omega u:
    in its frame a cross current of -i omega u. The body's sway less the towing point's,
    and the y force of the cable on the towing point, per unit sway velocity, equal the
    derivatives of the 3D towed statics with a cross current (central differences,
    h = 1e-3 U); the body neither rolls nor yaws in the limit. 1e-4: the remaining
    O(omega) terms (seen: 2e-5 and 8e-6)."""
    case = _towed_sphere_like()
    response = towed_response(case, [OMEGA])
    h = 1e-3 * case.tow.initial_speed
    layback, force = [], []
    for heading in ("90 deg", "270 deg"):  # +h and -h across the tow
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            moved = cb.statics(
                case.replace({"fluid.current": {"speed": f"{h} m/s", "heading": heading}})
            )
        layback.append(moved.layback_y)
        top = moved.shape([moved.line.length])[:, 0]
        force.append(-top[3] * top[5])  # y force of the cable on the towing point
    velocity = 1j * OMEGA
    sway, roll, yaw = response.lateral_motion[0]
    assert ((sway - 1) / velocity).real == pytest.approx(
        (layback[0] - layback[1]) / (2 * h), rel=1e-4
    )
    assert (response.top_force_y[0] / velocity).real == pytest.approx(
        -(force[0] - force[1]) / (2 * h), rel=1e-4
    )
    assert abs(roll) < 1e-6 and abs(yaw) < 1e-3


def test_the_lateral_forced_system_is_singular_at_the_lateral_roots():
    """The 5 x 5 lateral system with the top held is the stability's lateral one: its
    smallest singular value at the lateral roots is below 1e-8 of its value half a root's
    distance away."""
    from cablebody.frequency.towed import towed_system
    from cablebody.stability.problem import StabilityProblem

    case = cb.load_case(EXAMPLES / "towed_body_stability.toml")
    problem = StabilityProblem.from_case(case)
    roots = np.array([r.growth_rate for r in cb.stability(case, modes=False).lateral][:6])
    spacing = np.min(np.abs(np.diff(np.sort_complex(roots))))
    system, _ = towed_system(
        problem, problem.transfer(), np.concatenate([roots, roots + 0.5 * spacing]), "lateral"
    )
    assert system.shape[1:] == (5, 5)
    system = system / np.abs(system).max(axis=2, keepdims=True)
    smallest = np.linalg.svd(system, compute_uv=False)[:, -1]
    assert np.all(smallest[: roots.size] < 1e-8 * smallest[roots.size :])


# --------------------------------------------------------------------------- a point body
POINT_OMEGA = 1e-5  # rad/s: the point body's system has long time constants (O(omega) ~ 1e-5)


def _point_body():
    """examples/towed_body.toml: a body without rigid-body data (a point with its mass,
    drag coefficient and buoyancy) on 400 m of cable; the exact (Magnus) transfer."""
    return cb.load_case(EXAMPLES / "towed_body.toml").replace({"stability.method": "magnus"})


def test_a_point_body_slow_surge_and_sway_are_the_statics():
    """Without rigid-body data the body moves as a point (``point_body``). A slow surge is
    the statics at the changed tow speed (both tensions, depth, trail) and a slow sway the
    3D statics in a cross stream (lateral lag, y pull), each per unit velocity, within
    1e-4 (seen: 1e-5; the departure is O(omega))."""
    case = _point_body()
    response = towed_response(case, [POINT_OMEGA])
    speed = case.tow.initial_speed
    h = 1e-3 * speed
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        up, down = (cb.statics(case.replace({"tow.speed": speed + s * h})) for s in (1, -1))
        across = [
            cb.statics(case.replace({"fluid.current": {"speed": f"{h} m/s", "heading": a}}))
            for a in ("90 deg", "270 deg")
        ]

    def rate(key):
        return (up.summary()[key] - down.summary()[key]) / (2 * h)

    velocity = 1j * POINT_OMEGA
    pairs = [
        (response.top_tension[0, 0] / velocity, rate("top_tension")),
        (response.body_tension[0, 0] / velocity, rate("bottom_tension")),
        (response.body_motion[0, 1, 0] / velocity, -rate("depth")),
        ((response.body_motion[0, 0, 0] - 1) / velocity, -rate("layback")),
        (
            (response.lateral_motion[0, 0] - 1) / velocity,
            (across[0].layback_y - across[1].layback_y) / (2 * h),
        ),
    ]
    tops = [r.shape([r.line.length])[:, 0] for r in across]
    force = [-top[3] * top[5] for top in tops]
    pairs.append((response.top_force_y[0] / velocity, -(force[0] - force[1]) / (2 * h)))
    for ours, statics in pairs:
        assert ours.real == pytest.approx(statics, rel=1e-4)
    assert np.all(response.body_motion[0, 2] == 0) and np.all(response.lateral_motion[0, 1:] == 0)


@pytest.mark.parametrize(("motion", "column"), [("heave", 1), ("surge", 0)])
def test_a_point_body_tow_in_heave_and_surge_is_the_time_domain(motion, column):
    """The towing point heaving or surging 5 cm at 0.5 rad/s: the lumped time domain's
    steady top tension (40 elements, the last four periods of ten) against the towed
    frequency response, 1 % in amplitude and 2 deg in phase, the issue's tolerances
    (seen: 0.2 % and 0.06 deg; the drag is linear about the 2 m/s tow at 2.5 cm/s)."""
    import math

    from cablebody.transient.lumped import simulate
    from cablebody.transient.lumped.result import harmonic_amplitude

    omega, amplitude = 0.5, 0.05
    period = 2 * math.pi / omega
    case = _point_body()
    expected = towed_response(case, [omega]).top_tension[0, column] * amplitude
    moved = case.replace(
        {
            "motion": {
                motion: {"amplitude": f"{amplitude} m", "period": f"{period} s"},
                "ramp": f"{2 * period} s",
            }
        }
    )
    result = simulate(moved, 10 * period, elements=40, rtol=1e-5, max_step=period / 50)
    tension = np.linalg.norm(result.top_force, axis=1)
    after = result.time >= 6 * period
    measured = harmonic_amplitude(result.time[after], tension[after], omega)
    ratio = measured / expected
    assert abs(abs(ratio) - 1) < 0.01
    assert abs(math.degrees(np.angle(ratio))) < 2.0


def test_a_sphere_on_a_light_cable_is_the_closed_form_forced_pendulum():
    """A point body on 100 m of a nearly massless, dragless, inextensible line: the link
    keeps its length and turns, so across it the body is the forced oscillator
    ``(M lambda^2 + J_nn lambda + T/L) eta = (T/L) eta_t - J_ne lambda xi_t`` (``J`` the
    body's drag derivatives in the link's frame, ``xi_t, eta_t`` the towing point's motion
    along and across the link), along it ``xi = xi_t``, and the tension is what the
    along-link balance needs, ``dT = M lambda^2 xi_t + J_ee lambda xi_t + J_en lambda eta``.
    Within 3e-3 from 0.2 to 2 rad/s (seen 2.1e-3: the line's own 1 g/m, which a ten times
    heavier line makes ten times larger)."""
    import math

    from cablebody.frequency.towed import point_body

    case = _point_body().replace(
        {
            "cable": {
                "length": "100 m",
                "diameter": "0.3 mm",
                "mass_per_length": "0.001 kg/m",
                "drag": {"law": "normal-tangential", "normal": 0.0, "tangential": 0.0},
            }
        }
    )
    equilibrium = cb.statics(case)
    omega = np.array([0.2, 0.5, 1.0, 2.0])
    response = towed_response(case, omega, equilibrium)
    body = point_body(equilibrium)
    drag = body.coefficients[1][np.ix_([0, 2], [0, 2])]
    mass = body.coefficients[2][0, 0]
    tension, length = equilibrium.bottom_tension, case.cable.length
    phi = equilibrium.bottom_angle
    e = np.array([math.cos(phi), math.sin(phi)])  # along the link, body to towing point
    n = np.array([-math.sin(phi), math.cos(phi)])
    (j_ee, j_en), (j_ne, j_nn) = [[a @ drag @ b for b in (e, n)] for a in (e, n)]
    lam = 1j * omega
    for column, motion in enumerate(np.eye(2)):
        xi, eta_top = motion @ e, motion @ n
        eta = (tension / length * eta_top - j_ne * lam * xi) / (
            mass * lam**2 + j_nn * lam + tension / length
        )
        expected_tension = mass * lam**2 * xi + j_ee * lam * xi + j_en * lam * eta
        expected_body = xi * e[:, None] + eta[None, :] * n[:, None]  # (x, z) by frequency
        for k in range(2):
            np.testing.assert_allclose(
                response.body_motion[:, k, column], expected_body[k], rtol=3e-3, atol=1e-12
            )
        np.testing.assert_allclose(response.top_tension[:, column], expected_tension, rtol=3e-3)
