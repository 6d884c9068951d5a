"""A transient run as a user meets it: slack detection, the result and its Dataset, the
plots, ``cablebody transient``, the demo section and the Python keywords.
"""

from __future__ import annotations

import json
import math
import warnings

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

import cablebody as cb
from cablebody.case import case_from_dict
from cablebody.cli import app
from cablebody.io.datasets import NETCDF_ENGINE, write_netcdf
from cablebody.transient import SlackCableError, SlackWarning, TransientError, transient
from cablebody.transient.result import settling_time

from conftest import EXAMPLES

HA_LINEAR = EXAMPLES / "hopland_HA_accelerating_linear.toml"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
JSON_KEYS = {
    "final_top_tension",
    "final_top_angle",
    "max_top_tension",
    "min_top_tension",
    "settling_time",
}

runner = CliRunner()


@pytest.fixture(scope="module")
def run():
    """The HA manoeuvre, 8 elements, first 400 s."""
    return transient(cb.load_case(HA_LINEAR), elements=8, end_time=400, output_interval=2)


# ----------------------------------------------------------------------------- slack
OVERRUN = {
    "fluid": {"density": 1025.0},
    "cable": {
        "length": 100.0,
        "diameter": 0.0173,
        "mass_per_length": 0.95,
        "drag": {"law": "normal-tangential", "normal": 1.5, "tangential": 0.01},
    },
    # A heavy, neutrally buoyant body whose drag cannot stop it as fast as the ship stops.
    "body": {
        "mass": 2000.0,
        "volume": 2000.0 / 1025.0,
        "drag_coefficient": 0.5,
        "reference_area": 0.5,
        "added_mass": 200.0,
    },
    "tow": {
        "speed": {"profile": "linear", "initial": 2.0, "final": 0.0, "start": 10, "duration": 2}
    },
    "simulation": {"elements": 10, "end_time": 40, "output_interval": 0.5},
}


def test_slack_stops_the_run_with_time_and_place():
    """The ship stops in 2 s; the body overruns the cable within 0.1 s of the stop starting,
    at the body end: momentum 2200 kg x 1 m/s^2 against 510 N of drag."""
    with pytest.raises(SlackCableError) as error:
        transient(case_from_dict(OVERRUN))
    message = str(error.value)
    assert "\n" not in message and "goes slack at t = " in message
    assert 10.0 < error.value.time < 10.2
    assert error.value.arc_length == pytest.approx(5.0)  # the element at the free end
    assert "element 1 of 10 from the free end" in message


def test_slack_can_be_a_warning_and_the_run_goes_on():
    case = case_from_dict({**OVERRUN, "simulation": {**OVERRUN["simulation"], "slack": "warn"}})
    with pytest.warns(SlackWarning, match="goes slack at t = 10.0"):
        result = transient(case)
    assert result.slack_events[0].going_slack and not result.slack_events[1].going_slack
    assert result.tension.min() < 0 and np.all(np.isfinite(result.tension))
    assert result.time[-1] == 40.0


def test_a_taut_run_has_no_slack_events(run):
    assert run.slack_events == () and run.tension.min() > 0


def test_a_non_finite_speed_is_a_clear_error_not_a_nan():
    case = cb.load_case(EXAMPLES / "hopland_HA_0.566.toml").replace(
        {"tow.speed": lambda t: math.nan if t > 5 else 0.566}
    )
    with pytest.raises(TransientError, match="non-finite speed"):
        transient(case, end_time=20)


# ----------------------------------------------------------------------------- result
def test_result_starts_in_the_statics_convention(run):
    """Top angle positive and equal to the statics' at the initial speed; bottom-up order."""
    steady = cb.statics(run.case)
    assert run.top_angle[0] == pytest.approx(steady.top_angle, rel=1e-12)
    assert run.top_tension[0] == pytest.approx(steady.top_tension, rel=1e-12)
    assert run.x[0, -1] == 0.0 and run.z[0, -1] == 0.0  # the towing point, last node
    assert run.z[0, 0] == pytest.approx(-300 * math.sin(steady.top_angle), rel=1e-12)
    np.testing.assert_allclose(run.element_arc_length[[0, -1]], [18.75, 281.25])


def test_top_tension_components(run):
    np.testing.assert_allclose(run.top_tension_x, run.top_tension * np.cos(run.top_angle))
    np.testing.assert_allclose(run.top_tension_z, run.top_tension * np.sin(run.top_angle))


def test_earth_frame_is_the_ship_frame_plus_the_distance_run(run):
    """The towing point over ground is the integral of the ship speed (trapezoids, 2 s)."""
    run_distance = np.concatenate(
        [[0.0], np.cumsum(np.diff(run.time) * 0.5 * (run.ship_speed[1:] + run.ship_speed[:-1]))]
    )
    np.testing.assert_allclose(run.x_earth[:, -1], run_distance, atol=1e-3)


def test_summary_and_settling_time(run):
    summary = run.summary()
    assert JSON_KEYS <= set(summary)
    assert summary["max_top_tension"] >= summary["final_top_tension"] >= summary["min_top_tension"]
    assert summary["settling_time"] == settling_time(run.time, run.top_tension)


@pytest.mark.parametrize("tau", [20.0, 75.0])
def test_settling_time_of_an_exponential(tau):
    """T = Tf (1 + A e^(-t/tau)) enters the 1 % band at tau ln(A / 0.01)."""
    time = np.linspace(0.0, 2000.0, 20001)
    values = 3000.0 * (1 + 0.4 * np.exp(-time / tau))
    assert settling_time(time, values) == pytest.approx(tau * math.log(40.0), abs=0.1)


def test_dataset_has_the_histories_with_units(run, tmp_path):
    data = run.to_dataset()
    n = run.elements
    assert data.sizes == {"time": run.time.size, "node": n + 1, "element": n, "joint": 0}
    for name in (
        "x",
        "x_earth",
        "z",
        "angle",
        "tension",
        "top_tension",
        "top_tension_horizontal",
        "top_tension_vertical",
        "ship_speed",
    ):
        assert "units" in data[name].attrs, name
    assert data["tension"].dims == ("time", "element") and data["x"].dims == ("time", "node")
    np.testing.assert_allclose(data["top_tension"], run.top_tension)
    path = write_netcdf(data, tmp_path / "run.nc")
    with xr.open_dataset(path, engine=NETCDF_ENGINE) as back:
        np.testing.assert_allclose(back["angle"].values, run.angle)
        assert json.loads(back.attrs["case"])["tow"]["speed"]["profile"] == "linear"
        assert back.attrs["final_top_tension"] == pytest.approx(run.top_tension[-1])


def test_plots_return_axes(run):
    import matplotlib.pyplot as plt

    for kind in ("top_tension", "angles", "snapshots"):
        ax = run.plot(kind=kind)
        assert ax.lines
        plt.close(ax.figure)
    axes = run.plot(times=[0, 200, 400])  # the overview: three panels
    assert len(axes) == 3
    np.testing.assert_array_equal(axes[0].get_lines()[0].get_ydata(), run.top_tension)
    plt.close(axes[0].figure)


# ----------------------------------------------------------------------------- Python API
def test_unknown_keyword_is_a_one_line_input_error():
    with pytest.raises(cb.UnknownOptionError, match="transient: unknown option 'elemnts'"):
        transient(cb.load_case(HA_LINEAR), elemnts=5)


def test_keywords_take_units():
    result = transient(
        cb.load_case(HA_LINEAR), elements=3, end_time="1 min", output_interval="0.5 min"
    )
    np.testing.assert_allclose(result.time, [0.0, 30.0, 60.0])


def test_the_linked_elements_refuse_a_case_that_is_not_towed():
    """Named explicitly, Vaz & Patel's model says it is for towed cases and what runs the
    others ("auto" runs a moored line on the lumped engine: tests/test_transient_verb.py)."""
    with pytest.raises(ValueError, match=r"for towed cases: use method = 'lumped'"):
        transient(cb.load_case(EXAMPLES / "chain_catenary.toml"), method="Radau")


def test_no_progress_bar_off_a_terminal(capsys):
    transient(cb.load_case(HA_LINEAR), elements=4, end_time=60, progress="auto")
    assert capsys.readouterr().err == ""


def test_top_level_verb():
    assert cb.transient.__wrapped__ is transient


# ----------------------------------------------------------------------------- CLI
def invoke(*args):
    return runner.invoke(app, [str(arg) for arg in args])


def test_cli_json_plots_and_dataset(tmp_path):
    result = invoke(
        "transient",
        HA_LINEAR,
        "--elements",
        6,
        "--end-time",
        "300 s",
        "--json",
        "--out",
        tmp_path / "run.nc",
        "--plot",
        tmp_path / "plots",
        "--snapshot",
        0,
        "--snapshot",
        200,
    )
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert JSON_KEYS <= set(data)
    python = transient(cb.load_case(HA_LINEAR), elements=6, end_time=300).summary()
    assert data["final_top_tension"] == pytest.approx(python["final_top_tension"], rel=1e-12)
    assert 0 < data["final_top_angle"] < math.pi / 2
    for name in ("top_tension", "angles", "snapshots", "overview"):  # prefixed with the case
        path = tmp_path / "plots" / f"{HA_LINEAR.stem}_{name}.png"
        assert path.read_bytes()[:8] == PNG_SIGNATURE
    with xr.open_dataset(tmp_path / "run.nc", engine=NETCDF_ENGINE) as back:
        assert back.sizes["element"] == 6


def test_cli_summary_is_readable():
    result = invoke("transient", HA_LINEAR, "--elements", 4, "--end-time", "100 s")
    assert result.exit_code == 0, result.output
    assert "final top tension" in result.stdout and "settling time" in result.stdout


@pytest.mark.parametrize(
    "args, code, fragment",
    [
        (["--method", "Euler"], 2, "unknown integrator 'Euler'"),
        (["--end-time", "3 kg"], 2, "end_time"),
        (["--elements", "0"], 2, "--elements"),
    ],
    ids=["method", "unit", "elements"],
)
def test_cli_bad_options_are_one_line_errors(args, code, fragment):
    result = invoke("transient", HA_LINEAR, *args)
    assert result.exit_code == code, result.output
    assert fragment in result.stderr and "Traceback" not in result.stderr


def test_cli_slack_is_exit_code_1(tmp_path):
    path = tmp_path / "overrun.toml"
    path.write_text(
        """
[fluid]
density = 1025.0
[cable]
length = 100.0
diameter = 0.0173
mass_per_length = 0.95
drag = { law = "normal-tangential", normal = 1.5, tangential = 0.01 }
[body]
mass = 2000.0
volume = 1.9512195
drag_coefficient = 0.5
reference_area = 0.5
[tow]
speed = { profile = "linear", initial = 2.0, final = 0.0, start = 10, duration = 2 }
[simulation]
elements = 10
end_time = 30
"""
    )
    result = invoke("transient", path)
    assert result.exit_code == 1
    (line,) = result.stderr.splitlines()
    assert "transient failed" in line and "goes slack at t = " in line


def test_cli_linked_elements_refuse_a_moored_case():
    result = invoke("transient", EXAMPLES / "chain_catenary.toml", "--method", "Radau")
    assert result.exit_code == 2 and "for towed cases" in result.stderr


# ----------------------------------------------------------------------------- demo
def test_demo_section_writes_the_ha_manoeuvre(tmp_path):
    from cablebody.commands.transient_demo import transient_section

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        section = transient_section(tmp_path, ["hopland_HA_0.566"])
    assert section.failures == ()
    entry = section.summary["hopland_HA_accelerating_linear"]
    assert entry["final_top_tension"] == pytest.approx(entry["statics_final_top_tension"], rel=1e-4)
    assert entry["final_top_tension"] == pytest.approx(3096.0, rel=5e-3)  # Table 2
    for path in section.figures:
        assert path.read_bytes()[:8] == PNG_SIGNATURE
    assert "Transient" in section.markdown


def test_demo_section_skips_the_manoeuvre_without_its_case(tmp_path, monkeypatch):
    from cablebody.commands import transient_demo

    monkeypatch.setattr(transient_demo, "EXAMPLES", {})  # the lumped examples: their own test
    section = transient_demo.transient_section(tmp_path, ["chain_catenary"])
    assert section.summary == {} and section.figures == ()
    assert "Not run: its case hopland_HA_0.566 was not selected" in section.markdown


def test_dataset_of_a_python_callable_speed_names_it(tmp_path):
    def ramp(t):
        return 0.566 + 1e-3 * t

    case = cb.load_case(EXAMPLES / "hopland_HA_0.566.toml").replace({"tow.speed": ramp})
    data = transient(case, elements=3, end_time=30, output_interval=10).to_dataset()
    speed = json.loads(data.attrs["case"])["tow"]["speed"]
    assert speed["profile"] == "function" and "ramp" in speed["function"]
    write_netcdf(data, tmp_path / "callable.nc")
