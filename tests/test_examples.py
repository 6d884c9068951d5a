"""Every case file in examples/ runs through ``cablebody statics --json`` to a finite,
balanced answer.

"Balanced" is checked three ways, none of them the solver's own bookkeeping: the end
condition of the configuration (free end unloaded, body forces carried, end positions
reached), the force balance of the whole cable (conftest.net_force_on_cable: end forces
plus the drag and weight re-integrated along the returned shape), and for Hopland's cables
Vaz & Patel's closed form for a straight towed cable.
"""

from __future__ import annotations

import json
import math
import re

import numpy as np
import pytest
from typer.testing import CliRunner

import cablebody as cb
from cablebody.cli import app

from conftest import EXAMPLES, net_force_on_cable

# Sweep files (examples/sweep_*.toml) are not cases: tests/test_sweep.py checks them.
EXAMPLE_FILES = sorted(p for p in EXAMPLES.glob("*.toml") if not p.name.startswith("sweep_"))
# The stationary Hopland cases (the manoeuvres, hopland_*_{linear,parabolic}.toml, are
# checked by tests/test_transient_validation.py; here only their statics runs).
HOPLAND_FILES = [p for p in EXAMPLE_FILES if re.fullmatch(r"hopland_(LA|HA)_[0-9.]+\.toml", p.name)]
REQUIRED = [
    "hopland_LA_0.463",
    "hopland_LA_1.286",
    "hopland_LA_1.235",
    "hopland_HA_0.566",
    "hopland_HA_1.235",
    "hopland_HA_1.286",
    "hopland_HA_0.514",
    "mooring_two_point_seabed",
]

runner = CliRunner()


def cli_json(path) -> dict:
    result = runner.invoke(app, ["statics", str(path), "--json"])
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


@pytest.fixture(scope="module", params=EXAMPLE_FILES, ids=[p.stem for p in EXAMPLE_FILES])
def solved(request):
    """(case, JSON printed by the CLI, the same case solved from Python)."""
    case = cb.load_case(request.param)
    return case, cli_json(request.param), cb.statics(case)


@pytest.mark.parametrize("name", REQUIRED)
def test_required_example_exists(name):
    assert (EXAMPLES / f"{name}.toml").is_file()


def test_json_is_finite_and_the_python_answer(solved):
    case, data, result = solved
    assert data == result.summary()
    assert data["configuration"] == case.configuration.value
    numbers = {key: value for key, value in data.items() if key != "configuration"}
    assert all(math.isfinite(value) for value in numbers.values())
    assert data["top_tension"] > 0 and data["bottom_tension"] >= 0
    assert all(abs(data[key]) <= math.pi for key in ("top_angle", "bottom_angle"))


def test_whole_cable_is_in_balance(solved):
    _, data, result = solved
    assert np.max(np.abs(net_force_on_cable(result))) < 1e-9 * data["top_tension"]


def test_end_conditions_hold(solved):
    """Each configuration's end condition, from the printed end values."""
    case, data, result = solved
    fluid = case.fluid
    top = data["top_tension"] * np.array([math.cos(data["top_angle"]), math.sin(data["top_angle"])])
    bottom = data["bottom_tension"] * np.array(
        [math.cos(data["bottom_angle"]), math.sin(data["bottom_angle"])]
    )
    if case.tow is not None:
        assert (result.x[-1], result.z[-1]) == pytest.approx(case.tow.point, abs=1e-9)
        if case.body is None:  # a free end carries no tension
            assert data["bottom_tension"] == pytest.approx(0.0, abs=1e-9 * data["top_tension"])
        else:  # the cable holds the body against its drag and weight in water
            stream = float(fluid.current_at(result.z[0])) - case.tow.initial_speed
            body = np.array(case.body.force(fluid.density, fluid.gravity, stream))
            np.testing.assert_allclose(bottom, -body, rtol=1e-9, atol=1e-9 * np.abs(body).max())
    elif case.tether is not None:  # the body pulls the top end with its lift, drag, buoyancy
        assert (result.x[0], result.z[0]) == pytest.approx(case.tether.anchor, abs=1e-9)
        stream = float(fluid.current_at(result.z[-1]))
        body = np.array(case.body.force(fluid.density, fluid.gravity, stream))
        np.testing.assert_allclose(top, body, rtol=1e-9, atol=1e-9 * np.abs(body).max())
    else:  # both ends where the case puts them
        (x0, z0), (x1, z1) = case.ends.anchor, case.ends.fairlead
        assert data["layback"] == pytest.approx(x1 - x0, abs=1e-8 * case.cable.length)
        assert data["depth"] == pytest.approx(z1 - z0, abs=1e-8 * case.cable.length)


def critical_angle(case: cb.Case) -> float:
    """Vaz & Patel's straight towed cable: sin^2(theta)/cos(theta) = (H/V)^2, with
    H = sqrt(2 w'/(rho C_D d)); as a quadratic in cos(theta), c^2 + r c - 1 = 0."""
    props = case.cable.properties(case.fluid.density, case.fluid.gravity)
    hydrodynamic_constant = math.sqrt(
        2 * props.weight_in_fluid / (case.fluid.density * case.cable.drag.normal * props.diameter)
    )
    ratio = (hydrodynamic_constant / case.tow.initial_speed) ** 2
    return math.acos((-ratio + math.sqrt(ratio**2 + 4)) / 2)


@pytest.mark.parametrize("path", HOPLAND_FILES, ids=[p.stem for p in HOPLAND_FILES])
def test_hopland_top_tension_is_the_straight_cable_formula(path):
    """Top tension L w' sin(theta) and the angle theta everywhere (Vaz & Patel).

    With no tangential drag and an inextensible cable this straight line is the exact
    equilibrium, so the solver must give it to its own accuracy (1e-9), far inside the
    0.2 % asked of the published numbers.
    """
    case = cb.load_case(path)
    assert case.cable.drag.tangential == 0 and case.cable.axial_stiffness is None
    theta = critical_angle(case)
    props = case.cable.properties(case.fluid.density, case.fluid.gravity)
    data = cli_json(path)
    expected = case.cable.length * props.weight_in_fluid * math.sin(theta)
    assert data["top_tension"] == pytest.approx(expected, rel=1e-9)
    assert data["top_angle"] == pytest.approx(theta, rel=1e-9)
    assert data["bottom_angle"] == pytest.approx(theta, rel=1e-9)


@pytest.mark.parametrize("path", HOPLAND_FILES, ids=[p.stem for p in HOPLAND_FILES])
def test_hopland_matches_vaz_patel_table_2(path, vaz_patel):
    """The published stationary angle and top tension (Table 2), within 0.2 %."""
    cable, speed = re.fullmatch(r"hopland_(LA|HA)_([0-9.]+)\.toml", path.name).groups()
    assert cb.load_case(path).tow.speed == float(speed)
    published = [
        (m[f"angle_{state}_rad"], m[f"top_tension_{state}_N"])
        for m in vaz_patel["manoeuvres"]
        for state in ("initial", "final")
        if m["cable"] == cable and m[f"speed_{state}_m_s"] == float(speed)
    ]
    assert published, f"{path.name}: no Table 2 entry for {cable} at {speed} m/s"
    data = cli_json(path)
    for angle, tension in published:
        assert data["top_angle"] == pytest.approx(angle, rel=2e-3)
        assert data["top_tension"] == pytest.approx(tension, rel=2e-3)
