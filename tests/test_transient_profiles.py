"""Ship speed histories and the case-file sections of the transient.

The profiles are checked against Vaz & Patel's eqs 14a-b written out here, against their
own calculus (acceleration = the derivative of the speed, distance = its integral, by
independent finite differences and quadrature), and through the case file: units, one-line
errors, the statics reading the initial speed.
"""

from __future__ import annotations

import math
from itertools import pairwise

import numpy as np
import pytest
from scipy.integrate import quad

import cablebody as cb
from cablebody.case import CaseError, case_from_dict
from cablebody.transient import (
    ConstantSpeed,
    FunctionSpeed,
    LinearRamp,
    ParabolicRamp,
    SimulationSettings,
    TableSpeed,
)

from conftest import EXAMPLES

V0, VF, START, DURATION = 0.566, 1.235, 60.0, 120.0

PROFILES = {
    "constant": ConstantSpeed(value=V0),
    "linear": LinearRamp(initial=V0, final=VF, start=START, duration=DURATION),
    "parabolic": ParabolicRamp(initial=V0, final=VF, start=START, duration=DURATION),
    "decelerating": ParabolicRamp(initial=1.286, final=0.514, start=0.0, duration=60.0),
    "table": TableSpeed(time=(0.0, 30.0, 90.0, 200.0), speed=(0.5, 0.6, 1.2, 1.3)),
    "function": FunctionSpeed(function=lambda t: 1.0 + 0.2 * math.sin(0.05 * t), derivative=None),
}


def vaz_patel_eq14(kind: str, t: float) -> float:
    """Eqs 14a-b with tau = (t - start)/T, held before and after the ramp."""
    tau = min(max((t - START) / DURATION, 0.0), 1.0)
    if kind == "linear":
        return V0 + (VF - V0) * tau
    return V0 + 2 * (VF - V0) * tau - (VF - V0) * tau**2


@pytest.mark.parametrize("kind", ["linear", "parabolic"])
@pytest.mark.parametrize("t", [0.0, 30.0, 60.0, 75.0, 120.0, 179.0, 180.0, 500.0])
def test_ramps_are_vaz_patel_eq_14(kind, t):
    assert PROFILES[kind].speed(t) == pytest.approx(vaz_patel_eq14(kind, t), rel=1e-15)


@pytest.mark.parametrize("kind", ["linear", "parabolic"])
def test_ramp_acceleration_is_eq_14_derivative(kind):
    """Linear: (Vf - V0)/T; parabolic: 2 (1 - tau)(Vf - V0)/T (Vaz & Patel, both 14)."""
    for tau in (0.0, 0.25, 0.5, 0.99):
        t = START + tau * DURATION
        expected = (VF - V0) / DURATION * (1.0 if kind == "linear" else 2 * (1 - tau))
        assert PROFILES[kind].acceleration(t) == pytest.approx(expected, rel=1e-13)
    assert PROFILES[kind].acceleration(START - 1) == 0.0
    assert PROFILES[kind].acceleration(START + DURATION + 1) == 0.0


def _smooth_times(profile) -> np.ndarray:
    times = np.linspace(0.5, 400.0, 57)
    kinks = np.asarray(profile.breakpoints)
    if kinks.size:
        times = times[np.min(np.abs(times[:, None] - kinks[None, :]), axis=1) > 1.0]
    return times


@pytest.mark.parametrize("name", list(PROFILES))
def test_acceleration_is_the_derivative_of_the_speed(name):
    """Central differences, step 1e-3 s: truncation ~1e-9 of the change of speed."""
    profile = PROFILES[name]
    step = 1e-3
    for t in _smooth_times(profile):
        numeric = (profile.speed(t + step) - profile.speed(t - step)) / (2 * step)
        assert profile.acceleration(t) == pytest.approx(numeric, abs=1e-8)


@pytest.mark.parametrize("name", list(PROFILES))
def test_distance_is_the_integral_of_the_speed(name):
    """Adaptive quadrature, split at the kinks: agreement to 1e-10 relative."""
    profile = PROFILES[name]
    for end in (0.0, 45.0, 100.0, 250.0, 600.0):
        edges = sorted({0.0, end, *(k for k in profile.breakpoints if 0 < k < end)})
        expected = sum(
            quad(profile.speed, a, b, epsabs=0, epsrel=1e-13)[0] for a, b in pairwise(edges)
        )
        assert profile.distance(end) == pytest.approx(expected, rel=1e-10, abs=1e-12)


@pytest.mark.parametrize("name", list(PROFILES))
def test_scalar_and_array_calls_agree(name):
    profile = PROFILES[name]
    times = np.array([0.0, 10.0, 61.0, 130.0, 179.5, 300.0])
    for method in ("speed", "acceleration", "distance"):
        array = getattr(profile, method)(times)
        scalars = [getattr(profile, method)(float(t)) for t in times]
        np.testing.assert_allclose(array, scalars, rtol=1e-14, atol=1e-14)


def test_table_is_monotone_between_its_points():
    """PCHIP: between two table points the speed stays between their values."""
    table = PROFILES["table"]
    times, speeds = np.asarray(table.time), np.asarray(table.speed_values)
    for (t0, t1), (v0, v1) in zip(pairwise(times), pairwise(speeds), strict=True):
        inside = table.speed(np.linspace(t0, t1, 101))
        assert inside.min() >= min(v0, v1) - 1e-12 and inside.max() <= max(v0, v1) + 1e-12
    assert table.speed(-5.0) == speeds[0] and table.speed(1e4) == speeds[-1]


def test_initial_speed_of_each_profile():
    assert [PROFILES[k].initial_speed for k in ("constant", "linear", "parabolic")] == [V0] * 3
    assert PROFILES["table"].initial_speed == 0.5
    assert PROFILES["function"].initial_speed == pytest.approx(1.0)


# ---------------------------------------------------------------------------- case files
HA = {
    "fluid": {"density": "1025 kg/m^3"},
    "cable": {
        "length": "300 m",
        "diameter": "33.2 mm",
        "weight_in_air": "26.49 N/m",
        "weight_in_water": "17.76 N/m",
        "drag": {"law": "normal-tangential", "normal": 1.649},
    },
}


def ha_case(speed, **extra) -> cb.Case:
    return case_from_dict({**HA, "tow": {"speed": speed}, **extra})


@pytest.mark.parametrize(
    "speed, kind",
    [
        (
            {
                "profile": "linear",
                "initial": "1.1 knot",
                "final": "2.4 knot",
                "start": "1 min",
                "duration": "2 min",
            },
            LinearRamp,
        ),
        (
            {
                "profile": "parabolic",
                "initial": "0.566 m/s",
                "final": "1.235 m/s",
                "duration": "120 s",
            },
            ParabolicRamp,
        ),
        ({"profile": "table", "time": ["0 s", "1 min"], "speed": ["1 knot", "2 knot"]}, TableSpeed),
        ({"profile": "constant", "value": "0.566 m/s"}, ConstantSpeed),
    ],
    ids=["linear", "parabolic", "table", "constant"],
)
def test_profile_tables_in_case_files(speed, kind):
    case = ha_case(speed)
    assert isinstance(case.tow.speed, kind)
    assert case.tow.speed_profile is case.tow.speed


def test_units_of_a_profile_are_converted_once():
    case = ha_case(
        {
            "profile": "linear",
            "initial": "1.1 knot",
            "final": "2.4 knot",
            "start": "1 min",
            "duration": "2 min",
        }
    )
    profile = case.tow.speed
    assert (profile.initial, profile.final) == pytest.approx((1.1 * 1852 / 3600, 2.4 * 1852 / 3600))
    assert (profile.start, profile.duration) == (60.0, 120.0)


def test_plain_speed_stays_a_float_and_is_the_initial_speed():
    case = ha_case("0.566 m/s")
    assert case.tow.speed == pytest.approx(0.566) and isinstance(case.tow.speed, float)
    assert case.tow.initial_speed == pytest.approx(0.566)


def test_statics_of_a_manoeuvre_is_at_its_initial_speed():
    """The statics of the case before the manoeuvre: identical numbers to the plain case."""
    manoeuvre = ha_case({"profile": "linear", "initial": 0.566, "final": 1.235, "duration": 120})
    plain = ha_case(0.566)
    assert cb.statics(manoeuvre).top_tension == cb.statics(plain).top_tension
    assert cb.statics(manoeuvre).top_angle == cb.statics(plain).top_angle


def test_replace_changes_a_profile_field():
    case = ha_case({"profile": "linear", "initial": 0.566, "final": 1.235, "duration": 120})
    faster = case.replace({"tow.speed.final": "1.3 m/s"})
    assert faster.tow.speed.final == pytest.approx(1.3) and case.tow.speed.final == 1.235


def test_a_python_callable_speed():
    case = ha_case(0.566).replace({"tow.speed": lambda t: 0.566 + 1e-3 * t})
    assert isinstance(case.tow.speed, FunctionSpeed)
    assert case.tow.initial_speed == pytest.approx(0.566)
    assert case.tow.speed.acceleration(10.0) == pytest.approx(1e-3, rel=1e-6)


@pytest.mark.parametrize(
    "speed, words",
    [
        (
            {"profile": "lineal", "initial": 1, "final": 2, "duration": 1},
            ["tow.speed", "unknown speed profile 'lineal'", "'linear'"],
        ),
        ({"initial": 1, "final": 2, "duration": 1}, ["tow.speed", "'profile' key"]),
        (
            {"profile": "linear", "initial": "1 kg", "final": 2, "duration": 1},
            ["tow.speed", "'initial'", "speed"],
        ),
        ({"profile": "linear", "initial": 1, "final": 2}, ["tow.speed", "'duration'", "missing"]),
        (
            {"profile": "linear", "initial": 1, "final": 2, "duration": 0},
            ["tow.speed", "'duration'", "greater than 0"],
        ),
        (
            {"profile": "linear", "initial": 1, "final": 2, "duration": 1, "durtion": 2},
            ["tow.speed", "'durtion'", "unknown field"],
        ),
        ({"profile": "table", "time": [0, 1], "speed": [1]}, ["tow.speed", "pairs"]),
        ({"profile": "table", "time": [1, 0], "speed": [1, 2]}, ["tow.speed", "increase"]),
        ("-1 m/s", ["tow.speed", ">= 0"]),
    ],
    ids=[
        "unknown",
        "no-profile-key",
        "wrong-unit",
        "missing",
        "zero-duration",
        "misspelt",
        "table-lengths",
        "table-order",
        "negative",
    ],
)
def test_bad_speed_profiles_are_one_line_errors(speed, words):
    with pytest.raises(CaseError) as error:
        ha_case(speed)
    message = str(error.value)
    assert "\n" not in message
    for word in words:
        assert word in message, message


@pytest.mark.parametrize(
    "section, words",
    [
        ({"method": "Euler"}, ["simulation.method", "unknown integrator 'Euler'", "'Radau'"]),
        ({"elements": 0}, ["simulation.elements", "greater than or equal to 1"]),
        ({"end_time": "10 m"}, ["simulation.end_time", "time"]),
        ({"output_interval": "20 s", "end_time": "10 s"}, ["output_interval", "longer"]),
        ({"slack": "ignore"}, ["simulation.slack"]),
        ({"rtol": 0.5}, ["simulation.rtol"]),
        ({"elemnts": 5}, ["simulation", "unknown field", "'elements'"]),
    ],
    ids=["method", "elements", "end-time-unit", "interval", "slack", "rtol", "misspelt"],
)
def test_bad_simulation_sections_are_one_line_errors(section, words):
    with pytest.raises(CaseError) as error:
        ha_case(0.566, simulation=section)
    message = str(error.value)
    assert "\n" not in message
    for word in words:
        assert word in message, message


def test_simulation_section_defaults_and_units():
    settings = ha_case(0.566, simulation={"end_time": "20 min", "output_interval": "0.5 s"})
    assert settings.simulation.end_time == 1200.0
    assert settings.simulation.output_interval == 0.5
    assert SimulationSettings().absolute_tolerance == pytest.approx(1e-9)


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("hopland_*_*_*.toml")), ids=lambda p: p.stem)
def test_manoeuvre_examples_read(path):
    """Each of the eight manoeuvre files is a profile between Table 2's two speeds."""
    case = cb.load_case(path)
    assert isinstance(case.tow.speed, (LinearRamp, ParabolicRamp))
    assert path.stem.endswith(case.tow.speed.profile)
    assert case.simulation is not None and case.simulation.end_time >= 1200


def test_case_file_integrator_names_are_the_integrator_table():
    """The models layer lists the integrator names without importing the transient; the
    two lists must be the same."""
    from cablebody.settings.simulation import INTEGRATOR_NAMES
    from cablebody.transient.integrators import INTEGRATORS

    assert set(INTEGRATOR_NAMES) == set(INTEGRATORS)
