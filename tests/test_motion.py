"""Prescribed top-end motion (``[motion]``): the frequency domain's convention, derivatives
consistent with the displacement, a smooth start, one-line errors."""

from __future__ import annotations

import cmath
import math

import numpy as np
import pytest
from typer.testing import CliRunner

import cablebody as cb
from cablebody.cli import app
from cablebody.motion import Motion

MOTION = Motion(
    heave={"amplitude": "0.15 m", "period": "12 s", "phase": "30 deg"},
    surge=[{"amplitude": "1 m", "period": "60 s"}, {"amplitude": "0.2 m", "period": "9 s"}],
    sway={"time": ["0 s", "10 s", "20 s", "40 s"], "value": ["0 m", "0.5 m", "0.1 m", "0.3 m"]},
)


def test_harmonic_is_the_real_part_of_the_complex_amplitude():
    """After the ramp, heave = Re(A e^{i phase} e^{i omega t}) (closed form, round-off)."""
    t = np.linspace(61.0, 200.0, 7)
    expected = [
        (0.15 * cmath.exp(1j * math.radians(30)) * cmath.exp(2j * math.pi * u / 12)).real for u in t
    ]
    # 1e-14 m: round-off of omega t ~ 100 rad in two different evaluations.
    np.testing.assert_allclose(MOTION.displacement(t)[2], expected, rtol=0, atol=1e-14)


def test_velocity_and_acceleration_are_the_derivatives_of_the_displacement():
    """Central differences of the displacement (step 1e-4 s: truncation ~1e-8 of the
    amplitudes, round-off ~1e-11) match the analytic derivatives, ramp included."""
    t = np.array([0.5, 7.3, 15.0, 33.3, 59.0, 75.0])
    h = 1e-4
    d = lambda u: MOTION.displacement(u)  # noqa: E731
    v_num = (d(t + h) - d(t - h)) / (2 * h)
    a_num = (d(t + h) - 2 * d(t) + d(t - h)) / h**2
    np.testing.assert_allclose(MOTION.velocity(t), v_num, atol=1e-7)
    np.testing.assert_allclose(MOTION.acceleration(t), a_num, atol=2e-5)


def test_the_ramp_starts_from_rest_at_the_static_position():
    """The longest period (60 s) is the default ramp: displacement and velocity are 0 at
    t = 0 and continuous at the ramp's end."""
    assert MOTION.ramp_duration == 60.0
    np.testing.assert_array_equal(MOTION.derivatives(0.0)[:2], np.zeros((2, 3)))
    before, after = MOTION.derivatives(60.0 - 1e-9), MOTION.derivatives(60.0 + 1e-9)
    np.testing.assert_allclose(before[:2], after[:2], atol=1e-8)
    no_ramp = Motion(heave={"amplitude": 1.0, "period": 10.0}, ramp="0 s")
    assert no_ramp.displacement(0.0)[2] == 1.0


def test_a_table_is_held_beyond_its_ends():
    late = MOTION.derivatives(100.0)
    assert late[0, 1] == pytest.approx(0.3) and late[1, 1] == 0.0 and late[2, 1] == 0.0


TETHER = """
[fluid]
density = "1025 kg/m^3"

[cable]
length = "100 m"
diameter = "0.02 m"
mass_per_length = "1 kg/m"

[body]
volume = "1 m^3"
mass = "200 kg"

[tether]
anchor = ["0 m", "-120 m"]

[motion]
"""


@pytest.mark.parametrize(
    ("motion", "fragments"),
    [
        (
            'heave = { time = ["0 s", "5 s", "3 s"], value = ["0 m", "1 m", "0 m"] }',
            ["motion.heave", "times must increase"],
        ),
        ('heave = { amplitude = "1 m", period = "-3 s" }', ["motion.heave", "period"]),
        ('heave = { amplitude = "1 m", period = "3 m" }', ["motion.heave.period", "time"]),
        ('heave = { amplitude = "1 m", period = "3 s", phase = "1 m" }', ["phase", "angle"]),
        ("", ["motion", "at least one of 'surge', 'sway', 'heave' and 'sea'"]),
    ],
)
def test_bad_motion_is_one_line_exit_2(tmp_path, motion, fragments):
    path = tmp_path / "motion.toml"
    path.write_text(TETHER + motion + "\n")
    result = CliRunner().invoke(app, ["statics", str(path)])
    assert result.exit_code == 2, result.output
    assert len(result.stderr.splitlines()) == 1 and "Traceback" not in result.stderr
    for fragment in fragments:
        assert fragment in result.stderr, result.stderr


def test_a_case_carries_its_motion(tmp_path):
    path = tmp_path / "motion.toml"
    path.write_text(TETHER + 'heave = { amplitude = "0.5 m", period = "8 s" }\n')
    case = cb.load_case(path)
    assert case.motion.heave.amplitude == 0.5 and case.motion.ramp_duration == 8.0


def test_the_lumped_engine_follows_the_case_motion(tmp_path):
    """A taut two-point line whose fairlead heaves by the case's [motion]: the top node of
    the time-domain run is where the motion puts it (the prescribed end, to round-off)."""
    from cablebody.transient.lumped import simulate

    text = """
[fluid]
density = "1025 kg/m^3"

[cable]
length = "100 m"
diameter = "0.05 m"
mass_per_length = "10 kg/m"
axial_stiffness = "50 MN"

[ends]
anchor = ["0 m", "-100 m"]
fairlead = ["20 m", "0 m"]

[motion]
heave = { amplitude = "0.2 m", period = "8 s" }
"""
    path = tmp_path / "heave.toml"
    path.write_text(text)
    case = cb.load_case(path)
    result = simulate(case, 12.0, elements=10)
    expected = case.motion.displacement(result.time)[2]
    top_z = result.to_dataset()["z"].isel(node=-1).values
    np.testing.assert_allclose(top_z - 0.0, expected, atol=1e-9)
