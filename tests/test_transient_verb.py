"""One verb for every configuration (issue 11): ``cb.transient`` picks the model, both
results keep one contract, ``cablebody transient`` runs any case with its errors as exit
codes, the ship turns or follows a track, and every run ends on the statics at its final
conditions.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

import cablebody as cb
from cablebody.case import case_from_dict
from cablebody.cli import app
from cablebody.errors import InputError
from cablebody.io.datasets import NETCDF_ENGINE
from cablebody.line import line_of
from cablebody.transient import LumpedResult, TransientResult

from conftest import EXAMPLES

runner = CliRunner()


def example(name: str) -> cb.Case:
    return cb.load_case(EXAMPLES / f"{name}.toml")


def invoke(*args):
    return runner.invoke(app, [str(arg) for arg in args])


def _without(case: cb.Case, section: str, keys, **changes) -> cb.Case:
    """``case`` with ``[section] keys`` removed and other keys set (``replace`` keeps
    every key it does not set)."""
    data = case.model_dump(exclude_none=True)
    for key in keys:
        data[section].pop(key, None)
    data[section].update(changes)
    return case_from_dict(data)


TURN = {"rate": "0.5 deg/s", "start": "20 s", "duration": "180 s"}


# ----------------------------------------------------------------------------- the model
@pytest.mark.parametrize(
    ("name", "changes", "expected"),
    [
        ("hopland_HA_accelerating_linear", {}, TransientResult),
        ("hopland_HA_1.235", {"tow.turn": TURN}, LumpedResult),
        ("hopland_HA_1.235", {"simulation.method": "lumped"}, LumpedResult),
        ("hopland_HA_1.235", {"simulation.method": "generalized-alpha"}, LumpedResult),
        ("towed_body", {}, LumpedResult),  # extensible
        ("depressor_towfish", {}, LumpedResult),  # composite
        ("cross_current_tow", {}, LumpedResult),  # 3D
        ("aerostat_tethered", {}, LumpedResult),
        ("chain_catenary", {}, LumpedResult),
        ("chain_polyester_chain_mooring", {}, LumpedResult),
    ],
)
def test_auto_keeps_the_linked_elements_for_the_planar_inextensible_tow_only(
    name, changes, expected
):
    case = example(name).replace(changes) if changes else example(name)
    result = cb.transient(case, elements=8, end_time=2.0, output_interval=1.0)
    assert type(result) is expected
    np.testing.assert_allclose(result.time, [0.0, 1.0, 2.0])


def test_the_linked_elements_refuse_a_turn_or_a_motion():
    case = example("hopland_HA_1.235")
    with pytest.raises(InputError, match=r"^simulation.method: .*'lumped'"):
        cb.transient(case.replace({"tow.turn": TURN}), method="Radau")
    moving = case.replace({"motion": {"heave": {"amplitude": 0.1, "period": 10.0}}})
    with pytest.raises(InputError, match=r"^simulation.method: "):
        cb.transient(moving, method="RK45")


def test_one_contract_for_both_results(tmp_path):
    """The same summary keys, the same Dataset dimensions and top-tension variables, with
    units, for the linked elements and the lumped masses."""
    linked = cb.transient(example("hopland_HA_accelerating_linear"), elements=4, end_time=20.0)
    lumped = cb.transient(example("chain_polyester_chain_mooring"), elements=20, end_time=4.0)
    keys = set(linked.summary())
    assert keys <= set(lumped.summary())
    assert {"max_tension", "snap_events", "min_seabed_clearance", "top_tension_y"} <= keys
    for result in (linked, lumped):
        data = result.to_dataset()
        assert {"time", "node", "element", "joint"} <= set(data.sizes)
        for name in ("x", "y", "z", "tension", "top_tension", *(f"top_tension_{a}" for a in "xyz")):
            assert data[name].attrs["units"], name
        np.testing.assert_array_equal(data["top_tension"], result.top_tension)
        assert result.top_position.shape == (len(result.time), 3)
        assert result.joint_tension.shape == (len(result.time), len(result.joints), 2)
        path = tmp_path / f"{type(result).__name__}.nc"
        data.to_netcdf(path, engine=NETCDF_ENGINE)
        with xr.open_dataset(path, engine=NETCDF_ENGINE) as back:
            assert back["tension"].attrs["units"] == "N"
    # the section joints are joints of the Dataset
    assert len(lumped.joints) == lumped.to_dataset().sizes["joint"] > 0
    assert lumped.summary()["min_seabed_clearance"] < 0  # the grounded stretch rests in it


def test_plots_of_a_lumped_run_return_axes():
    import matplotlib

    matplotlib.use("Agg")
    result = cb.transient(example("chain_catenary"), elements=10, end_time=2.0)
    axes = result.plot()
    assert len(axes) == 3
    assert result.plot(kind="snapshots", times=[0.0]).get_ylabel()


# ----------------------------------------------------------------------------- CLI
def test_cli_json_of_a_moored_line_has_the_new_keys():
    result = invoke(
        "transient", EXAMPLES / "mooring_two_point_seabed.toml", "--end-time", "2 s", "--json"
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    for key in ("final_top_tension", "max_tension", "top_tension_y", "settling_time"):
        assert isinstance(data[key], float), key
    assert data["snap_events"] == [] and data["min_seabed_clearance"] < 0
    assert data["max_tension"] >= data["max_top_tension"]


def test_cli_text_prints_the_joints_and_the_seabed():
    result = invoke(
        "transient", EXAMPLES / "chain_polyester_chain_mooring.toml", "--end-time", "2 s"
    )
    assert result.exit_code == 0, result.output
    assert result.stdout.count("joint ") == 2 and "lowest seabed clearance" in result.stdout


def test_cli_animates_the_line_on_request(tmp_path):
    path = tmp_path / "shape.gif"
    result = invoke(
        "transient", EXAMPLES / "chain_catenary.toml", "--end-time", "2 s", "--animate", path
    )
    assert result.exit_code == 0, result.output
    assert path.read_bytes()[:6] == b"GIF89a"


def _case_file(tmp_path, text: str) -> str:
    base = (EXAMPLES / "chain_catenary.toml").read_text()
    path = tmp_path / "case.toml"
    path.write_text(base + text)
    return path


@pytest.mark.parametrize(
    ("extra", "fragment"),
    [
        ('[motion]\nheave = { time = ["10 s", "0 s"], value = ["0 m", "1 m"] }\n', "increase"),
        ('[simulation]\nmethod = "Euler"\n', "unknown integrator 'Euler'"),
    ],
    ids=["table-out-of-order", "unknown-method"],
)
def test_cli_bad_input_is_exit_2_in_one_line(tmp_path, extra, fragment):
    result = invoke("transient", _case_file(tmp_path, extra))
    assert result.exit_code == 2, result.output
    assert fragment in result.stderr and len(result.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize(
    ("old", "new", "field"),
    [
        ('speed = "0.566 m/s"', 'speed = "0.566 m/s"\nheading = "3 m"', "tow.heading"),
        ('diameter = "33.2 mm"', 'diameter = "33.2 mm"\naxial_stiffness = "-1e8 N"', "cable"),
    ],
    ids=["heading-not-an-angle", "negative-EA"],
)
def test_cli_bad_tow_or_cable_is_exit_2(tmp_path, old, new, field):
    text = (EXAMPLES / "hopland_HA_0.566.toml").read_text()
    assert old in text
    path = tmp_path / "case.toml"
    path.write_text(text.replace(old, new))
    result = invoke("transient", path)
    assert result.exit_code == 2, result.output
    assert field in result.stderr and len(result.stderr.strip().splitlines()) == 1


def test_cli_a_run_that_cannot_go_on_is_exit_1(monkeypatch):
    """An integrator whose every step fails (Newton never converges) ends the run with one
    line saying why, exit code 1, never with a result."""
    from cablebody.transient.lumped import run

    monkeypatch.setattr(run._Run, "_step", lambda self, state, step: run._FAILED)
    result = invoke("transient", EXAMPLES / "chain_catenary.toml", "--end-time", "2 s")
    assert result.exit_code == 1, result.output
    assert "transient failed" in result.stderr and "time step fell below" in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


# ----------------------------------------------------------------------------- the ship
def _crossing(case: cb.Case) -> cb.Case:
    """Hopland's HA cable towed at 1.235 m/s through a 0.3 m/s current flowing along +y:
    free end, no body, uniform relative stream, so the inextensible cable is straight at
    its critical angle and the lumped line is the statics exactly at any n."""
    return case.replace({"fluid.current": {"speed": 0.3, "heading": 90.0}})


def test_a_turning_tow_settles_on_the_straight_tow_at_the_new_heading():
    """0.5 deg/s for 180 s: the ship turns from +x to +y, into the current. The difference
    from the statics at heading 90 deg decays with a time constant of about 140 s
    (measured), so after 2500 s it is below 1e-7; the issue's 1e-4 on the top force,
    component by component, is the test (an error in the frame's velocity or
    acceleration, the stream it makes, would leave the wrong steady tow)."""
    case = _crossing(example("hopland_HA_1.235"))
    result = cb.transient(case.replace({"tow.turn": TURN}), end_time=2500.0, output_interval=50.0)
    final = cb.statics(case.replace({"tow.heading": "90 deg"}))
    expected = final.top_tension * final.tangent[-1]
    np.testing.assert_allclose(result.top_force[-1], expected, atol=1e-4 * final.top_tension)
    assert abs(result.top_tension[0] / cb.statics(case).top_tension - 1) < 1e-9
    # the towing point turned by the angle: its track over ground ends heading along +y
    velocity = result.frame_velocity[-1]
    assert math.degrees(math.atan2(velocity[1], velocity[0])) == pytest.approx(90.0, abs=1e-9)


def test_a_straight_track_is_the_tow_at_its_heading():
    """A track run straight at 30 deg and 1.235 m/s is the tow with ``heading = 30 deg``:
    the same frame velocity, so the same run (top force to 1e-9 of the tension: both
    integrate the same equations with the same steps)."""
    case = _crossing(example("hopland_HA_1.235"))
    heading = math.radians(30.0)
    speed = case.tow.speed
    times = [0.0, 100.0, 200.0, 400.0]
    along = np.array([math.cos(heading), math.sin(heading)]) * speed
    track = {"time": times, "x": [along[0] * t for t in times], "y": [along[1] * t for t in times]}
    tracked = _without(case, "tow", ("speed", "heading"), track=track)
    assert tracked.tow.heading == pytest.approx(heading, rel=1e-12)
    steady = case.replace({"tow.heading": heading})
    a = cb.transient(tracked, end_time=60.0, output_interval=10.0, method="lumped")
    b = cb.transient(steady, end_time=60.0, output_interval=10.0, method="lumped")
    np.testing.assert_allclose(a.top_force, b.top_force, atol=1e-9 * b.top_tension[0])
    np.testing.assert_allclose(a.frame_position[-1, :2], along * 60.0, rtol=1e-9)


def test_a_track_with_another_speed_is_refused():
    track = {"time": [0.0, 10.0], "x": [0.0, 10.0], "y": [0.0, 0.0]}
    with pytest.raises(InputError, match=r"^tow.track: gives the speed at t = 0 \(1 m/s\)"):
        example("hopland_HA_1.235").replace({"tow.track": track})
    with pytest.raises(InputError, match=r"tow.turn.rate: expected an angular rate"):
        example("hopland_HA_1.235").replace({"tow.turn": {**TURN, "rate": "3 m"}})


# ----------------------------------------------------------------------------- end states
def test_a_lifted_fairlead_ends_on_the_statics_at_its_new_place():
    """Breslin's taut nylon line (weightless in water, so straight: the lumped line is the
    statics at any n, to round-off), its fairlead lifted 1 m by a ``[motion]`` table
    held at 1 m under a 20 s ramp: after 200 s (axial damping ratio 0.5) the top tension
    is the statics' at the new fairlead within the issue's 1e-4 (3e-8 measured) and the
    top is where the table put it."""
    base = example("breslin_nylon_vertical")
    lift = {"heave": {"time": [0.0, 1.0], "value": [1.0, 1.0]}, "ramp": 20.0}
    result = cb.transient(
        base.replace({"motion": lift}),
        elements=20,
        end_time=200.0,
        output_interval=10.0,
        rtol=1e-5,
        axial_damping_ratio=0.5,
    )
    top = line_of(base).top
    moved = base.replace({"ends.fairlead": [float(top[0]), float(top[2]) + 1.0]})
    assert result.top_tension[-1] == pytest.approx(cb.statics(moved).top_tension, rel=1e-4)
    np.testing.assert_allclose(result.top_position[-1], line_of(moved).top, atol=1e-12)
    # the closed form of a straight elastic line: 1 m more stretch is EA / L more tension
    section = line_of(base).sections[0]
    rise = result.top_tension[-1] - result.top_tension[0]
    assert rise == pytest.approx(section.axial_stiffness / section.length, rel=1e-4)


def test_a_pushed_tethered_balloon_ends_on_the_statics():
    """The aerostat pushed sideways and up at 1 m/s: it swings out of the wind's plane and
    back (the wind's drag damps it within a minute), and after 60 s its tether's top
    tension is the statics' within the issue's 1e-4 (8e-6 measured; the straight tether
    of a uniform wind is exact at any n). The tether's axial modes (0.03 kg/m on EA
    1.2e6 N) are damped (ratio 0.5) so that the steps follow the swing."""
    case = example("aerostat_tethered")
    elements = 20
    push = np.zeros((elements + 1, 3))
    push[-1] = (0.0, 1.0, 0.5)
    result = cb.transient(
        case,
        elements=elements,
        end_time=60.0,
        output_interval=10.0,
        rtol=1e-4,
        axial_damping_ratio=0.5,
        initial_state=push,
    )
    assert np.max(np.abs(result.top_tension_y)) > 1.0  # it did swing out of the plane
    assert result.top_tension[-1] == pytest.approx(cb.statics(case).top_tension, rel=1e-4)


def test_a_composite_tow_ends_on_the_statics_at_the_final_speed():
    """The two-body tow (tether, depressor, tow cable, towfish) accelerated from 2.5 to 3
    knots: it settles on the statics at 3 knots with a time constant of about 400 s
    (measured: 4.3e-4 off at 900 s), so at 2500 s within the issue's 1e-4 (80 elements:
    the lumped line's own error is 3.5e-5 at the initial speed)."""
    case = example("depressor_towfish")
    ramp = {"profile": "linear", "initial": "2.5 knot", "final": "3 knot", "duration": "60 s"}
    result = cb.transient(
        case.replace({"tow.speed": ramp}),
        elements=80,
        end_time=2500.0,
        output_interval=50.0,
        rtol=1e-4,
    )
    final = cb.statics(case.replace({"tow.speed": "3 knot"}))
    assert result.top_tension[-1] == pytest.approx(final.top_tension, rel=1e-4)


def test_the_lumped_engine_shows_a_progress_bar_on_request(capsys):
    """``progress=True`` draws the tqdm bar over simulated time on stderr (full at the
    end: "100%" and "t = 20/20 s"); ``progress=False`` writes nothing there."""
    case = cb.load_case(EXAMPLES / "moored_buoy_heave.toml")
    cb.transient(case, end_time="20 s", progress=True)
    shown = capsys.readouterr().err
    assert "100%" in shown and "t = 20/20 s" in shown
    cb.transient(case, end_time="20 s", progress=False)
    assert capsys.readouterr().err == ""
