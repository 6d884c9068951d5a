"""The lumped-mass engine's examples (issue 11): a moored buoy in heave, an ROV umbilical
under a heaving ship, a turning tow, a tether that goes slack and snaps; each run for the
demo's length, checked against what does not depend on the engine, and the demo section.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import cablebody as cb
from cablebody.commands import transient_demo
from cablebody.line import line_of

from conftest import EXAMPLES


@pytest.fixture(scope="module", params=list(transient_demo.EXAMPLES))
def run(request):
    name = request.param
    case = cb.load_case(EXAMPLES / f"{name}.toml")
    return name, case, cb.transient(case, end_time=transient_demo.EXAMPLES[name])


def test_each_starts_from_the_statics(run):
    """The lumped line's equilibrium is the statics to its discretisation error (1/n^2:
    below 1e-2 at the examples' 20-30 elements)."""
    _, case, result = run
    assert result.top_tension[0] == pytest.approx(cb.statics(case).top_tension, rel=1e-2)


def test_the_top_end_follows_the_case_motion(run):
    """Where a ``[motion]`` drives the top end, it is at its static place plus the motion
    (cablebody.motion, evaluated independently) at every output time, to round-off."""
    _, case, result = run
    if case.motion is None:
        pytest.skip("no [motion]")
    expected = line_of(case).top + case.motion.displacement(result.time).T
    np.testing.assert_allclose(result.top_position, expected, atol=1e-9)


def test_the_heave_moves_the_top_tension(run):
    """A heave of the top end changes the top tension by more than 1 % (the line's inertia,
    drag and stretch answer it)."""
    _, case, result = run
    if case.motion is None or case.motion.heave is None:
        pytest.skip("no heave")
    assert result.summary()["max_top_tension"] > 1.01 * result.top_tension[0]


def test_the_turning_tow_ends_near_the_straight_tow_at_the_new_heading(run):
    """After the 90 deg turn (ending at 280 s) the body settles towards the statics of the
    tow at 90 deg (1.4 % off at 600 s); at 1200 s it is within 1 %
    (tests/test_transient_verb.py settles a turn to 1e-4)."""
    name, case, result = run
    if name != "turning_tow":
        pytest.skip("not the turning tow")
    final = cb.statics(case.replace({"tow.heading": case.tow.turn.angle}))
    assert result.top_tension[-1] == pytest.approx(final.top_tension, rel=1e-2)
    heading = result.frame_velocity[-1]
    assert math.atan2(heading[1], heading[0]) == pytest.approx(math.pi / 2, abs=1e-9)


def test_the_tether_snaps_below_the_wave_bound(run):
    """The tether goes slack in the trough and snaps as the buoy lifts: the largest snap
    peak exceeds the static tension and stays below it plus twice the impedance jump
    ``sqrt(EA mu) v`` at the lift's fastest speed ``v`` (elementary wave theory, as in
    tests/test_transient_lumped_snap.py)."""
    name, case, result = run
    if name != "slack_snap_tether":
        pytest.skip("not the snapping tether")
    assert result.summary()["slack_events"] > 0 and result.snap_events
    peak = max(event.peak_tension for event in result.snap_events)
    section = line_of(case).sections[0]
    speed = 1.5 * math.pi / (2 * 1.0)  # a 1.5 m lift in 1 s by the table's monotone cubic
    static = cb.statics(case).top_tension
    impedance = math.sqrt(section.axial_stiffness * section.mass_per_length)
    assert static < peak < static + 2 * impedance * speed


def test_demo_section_runs_the_examples(tmp_path, monkeypatch):
    """The section's table has a row per example (each run 5 s here, for speed)."""
    monkeypatch.setattr(transient_demo, "EXAMPLES", dict.fromkeys(transient_demo.EXAMPLES, 5.0))
    section = transient_demo.transient_section(tmp_path, names=[])
    assert not section.failures
    for name in transient_demo.EXAMPLES:
        assert f"| {name} | 5 |" in section.markdown
        assert section.summary[name]["end_time"] == pytest.approx(5.0)
