"""Sensitivities and uncertainty propagation (issue 12 item 5) against closed forms, a
sweep's own finite differences and the vertex bounds."""

from __future__ import annotations

import math

import numpy as np
import pytest

import cablebody as cb
from cablebody.errors import InputError
from cablebody.sensitivity import sensitivity, uncertainty
from cablebody.sensitivity.derivatives import richardson
from test_stability_body import _balloon_in_still_air

from conftest import EXAMPLES


def test_richardson_removes_the_even_error_terms():
    """sin at 1 by central differences at h = 0.1, 0.05, 0.025: three levels leave an
    O(h^6) error, ~1e-10 here (closed form cos 1)."""
    x, first = 1.0, 0.1
    differences = [
        (math.sin(x + first / 2**k) - math.sin(x - first / 2**k)) / (2 * first / 2**k)
        for k in range(3)
    ]
    best, error = richardson([np.asarray(d) for d in differences])
    assert abs(best - math.cos(x)) < 1e-10
    assert abs(best - math.cos(x)) <= error


def test_pendulum_roots_move_as_the_closed_form_says():
    """The balloon on a light line in still air (test_stability_body): sway is a string
    pendulum omega = sqrt(T/(m L)) with T = B - m g, roll a buoyancy pendulum
    omega = sqrt(B R_B / I_xx). Their derivatives in closed form:
    d omega/dL = -omega/(2L), d omega/dm = -B/(2 omega m^2 L), d omega/dI = -omega/(2I).
    1e-7: the roots are polished to 1e-13 of the region, Richardson's error is ~1e-9."""
    case = _balloon_in_still_air()
    result = sensitivity(case, ["cable.length", "body.mass", "body.inertia.xx"], of="stability")
    buoyancy, mass, length, inertia, arm = 50.0, 2.0, 5.0, 0.3, 0.2
    tension = cb.statics(case).top_tension
    sway = math.sqrt(tension / (mass * length))
    roll = math.sqrt(buoyancy * arm / inertia)
    lateral = result.nominal["lateral"]
    i_sway = int(np.argmin(abs(lateral.imag - sway)))
    i_roll = int(np.argmin(abs(lateral.imag - roll)))
    d = result.derivative["lateral"]
    assert d[0, i_sway].imag == pytest.approx(-sway / (2 * length), rel=1e-7)
    # T = B - m g - (line weight 5e-6 N): dT/dm = -g
    d_sway_d_mass = (-9.81 / (mass * length) - tension / (mass**2 * length)) / (2 * sway)
    assert d[1, i_sway].imag == pytest.approx(d_sway_d_mass, rel=1e-7)
    assert d[2, i_roll].imag == pytest.approx(-roll / (2 * inertia), rel=1e-7)
    assert d[2, i_sway] == pytest.approx(0, abs=1e-9)  # roll inertia leaves sway alone
    assert np.all(result.error["lateral"] < 1e-7 * np.max(abs(d)))


def test_statics_sensitivity_equals_a_sweeps_differences():
    """d(top tension)/d(tow speed) and d/d(cable length) of the towed body against a
    Richardson-extrapolated central difference of the sweep's own top tensions
    (cb.sweep at p +- h, +- h/2: independent of the sensitivity code). 1e-5 relative."""
    case = cb.load_case(EXAMPLES / "towed_body.toml")
    result = sensitivity(case, ["tow.speed", "cable.length"], of="statics")
    for k, (path, value) in enumerate(zip(result.parameters, result.values, strict=True)):
        h = 2e-2 * value
        offsets = [h, -h, h / 2, -h / 2]
        swept = cb.sweep(
            case,
            {path: [value + o for o in offsets]},
            "statics",
            ["top_tension"],
            executor="serial",
            progress=False,
        )["top_tension"].values
        coarse = (swept[0] - swept[1]) / (2 * h)
        fine = (swept[2] - swept[3]) / h
        expected = fine + (fine - coarse) / 3
        assert result["top_tension", path] == pytest.approx(expected, rel=1e-5)
        assert result.error["top_tension"][k] < 1e-5 * abs(expected)
    elasticity = result.elasticity("top_tension")
    assert elasticity.shape == (2,)
    assert result.summary()["of"] == "statics"
    dataset = result.to_dataset()
    assert list(dataset["parameter"].values) == ["tow.speed", "cable.length"]


def test_uncertainty_of_a_monotone_output_stays_in_its_vertex_bounds():
    """Top tension and depth of the towed body both grow monotonically with tow speed
    over 2.3-2.8 m/s (tension) and with cable length: every one of 24 Latin-hypercube
    points lies inside the bounds from the 4 corners; the sample's mean lies between the
    bounds' ends; the Latin hypercube puts exactly one point in each of the 24 strata
    of each parameter."""
    case = cb.load_case(EXAMPLES / "towed_body.toml")
    result = uncertainty(
        case,
        {"tow.speed": ("2.3 m/s", "2.8 m/s"), "cable.length": (280.0, 340.0)},
        "statics",
        ["top_tension", "depth"],
        samples=24,
        executor="serial",
        progress=False,
    )
    for name in ("top_tension", "depth"):
        assert result.outside(name) == 0
        low, high = result.bounds(name)
        assert low < result.summary()[name]["mean"] < high
    speeds = np.asarray(result.sample["tow.speed"], float)
    strata = np.floor((speeds - 2.3) / 0.5 * 24).astype(int)
    assert sorted(strata.tolist()) == list(range(24))


def test_a_normal_parameter_has_its_spread():
    """A normal tow speed (mean 2.5, sd 0.05 m/s): the top tension's sample standard
    deviation is |dT/dU| sd within 15 %. The tension is linear in U to 1e-3 over +-3 sd,
    and a one-dimensional Latin hypercube of 32 strata through the normal quantile
    function spreads the sample like the normal to a few %; 15 % is loose, but a wrong
    quantile mapping (a uniform, a variance for a deviation) fails it."""
    case = cb.load_case(EXAMPLES / "towed_body.toml")
    result = uncertainty(
        case,
        {"tow.speed": {"distribution": "normal", "mean": "2.5 m/s", "std": "0.05 m/s"}},
        "statics",
        ["top_tension"],
        samples=32,
        executor="serial",
        progress=False,
    )
    slope = sensitivity(case.replace({"tow.speed": 2.5}), "tow.speed")["top_tension", "tow.speed"]
    assert result.summary()["top_tension"]["std"] == pytest.approx(abs(slope) * 0.05, rel=0.15)
    assert result.vertices is None


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda c: sensitivity(c, "body.axes", of="stability"), "not a number"),
        (lambda c: sensitivity(c, "body.nothing"), "not a field"),
        (lambda c: sensitivity(c, "tow.speed", of="roots"), "of='roots'"),
        (lambda c: uncertainty(c, {"tow.speed": (3.0, 2.0)}), "not below its high"),
        (
            lambda c: uncertainty(
                c, {"tow.speed": {"distribution": "normal", "mean": 2, "std": 0}}
            ),
            "std must be positive",
        ),
    ],
)
def test_bad_requests_are_one_line_errors(call, message):
    case = cb.load_case(EXAMPLES / "towed_body_stability.toml")
    with pytest.raises(InputError, match=message) as error:
        call(case)
    assert "\n" not in str(error.value)


def test_the_command_prints_json_and_refuses_a_non_numeric_field():
    import json

    from typer.testing import CliRunner

    from cablebody.cli import app

    path = str(EXAMPLES / "towed_body.toml")
    runner = CliRunner()
    result = runner.invoke(app, ["sensitivity", path, "-p", "tow.speed", "--json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    direct = sensitivity(cb.load_case(path), "tow.speed")
    assert summary["derivatives"]["top_tension"]["tow.speed"] == pytest.approx(
        float(direct["top_tension", "tow.speed"]), rel=1e-12
    )
    bad = runner.invoke(app, ["sensitivity", path, "-p", "body.axes"])
    assert bad.exit_code == 2
    (line,) = bad.stderr.strip().splitlines()
    assert "body.axes" in line and "not a number" in line and path in line


def test_frequency_sensitivity_of_a_towed_system():
    """of="frequency" on a towed case differentiates its transfer functions: the top
    tension per unit surge against a central difference of cb.frequency with the tow
    speed moved by +-1 % (Richardson's answer has the smaller error: 1e-4 between them)."""
    case = cb.load_case(EXAMPLES / "towed_body_stability.toml").replace(
        {"frequency": {"values": ["0.5 rad/s"]}}
    )
    result = sensitivity(case, "tow.speed", of="frequency")
    speed = case.tow.initial_speed
    h = 1e-2 * speed
    up, down = (cb.frequency(case.replace({"tow.speed": speed + s * h})) for s in (1, -1))
    difference = (up.top_tension - down.top_tension) / (2 * h)
    np.testing.assert_allclose(result.derivative["top_tension"][0], difference, rtol=1e-4)
