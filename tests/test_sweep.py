"""Sweeps (issue 6): grids and points, outputs, failures, executors, checkpoints, the CLI.

The references are single analyses run directly (``cb.statics``, ``cb.stability``): a
sweep point must be that analysis at the changed case, to the bit.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

import cablebody as cb
from cablebody.cli import app
from cablebody.sweep import ANALYSES, Analysis, Checkpoint, Output, SweepGrid, sweep

EXAMPLES = Path(__file__).parent.parent / "examples"
TOWED = EXAMPLES / "hopland_HA_0.566.toml"
KITE = EXAMPLES / "delaurier_kite.toml"
runner = CliRunner()

GRID = {"cable.length": ["200 m", "300 m"], "tow.speed": [0.5, "1 m/s", "2 knot"]}


@pytest.fixture(scope="module")
def towed():
    return cb.load_case(TOWED)


@pytest.fixture(scope="module")
def kite():
    return cb.load_case(KITE)


# --- a test analysis whose runs leave a trace (to count what was computed) ---------------


def _traced_statics(case, options):
    """The statics, writing the point's length to ``options["log"]`` (one line per run);
    raises KeyboardInterrupt at ``options["interrupt_at"]`` (an interrupt mid-sweep)."""
    if case.cable.length == options.get("interrupt_at"):
        raise KeyboardInterrupt
    result = cb.statics(case)
    with open(options["log"], "a") as log:
        log.write(f"{case.cable.length!r}\n")
    return result


def _top_tension(result, options):
    return result.top_tension


TRACED = Analysis(
    "statics",
    _traced_statics,
    {"top_tension": Output(_top_tension, "N", "top tension")},
    ANALYSES["statics"].failures,
)


def _log_lengths(path: Path) -> list[float]:
    return [float(line) for line in path.read_text().split()] if path.exists() else []


# --- grids, units and outputs ------------------------------------------------------------


def test_grid_dataset_has_one_dimension_per_parameter_with_units(towed):
    dataset = sweep(
        towed, GRID, outputs=["top_tension", "layback"], executor="serial", progress=False
    )
    assert dataset["top_tension"].dims == ("cable.length", "tow.speed")
    assert dataset["top_tension"].shape == (2, 3)
    # "2 knot" = 1852/3600 m/s (definition of the knot).
    np.testing.assert_allclose(dataset["tow.speed"].values, [0.5, 1.0, 2 * 1852 / 3600])
    assert dataset["cable.length"].attrs["units"] == "m"
    assert dataset["tow.speed"].attrs["units"] == "m/s"
    assert dataset["top_tension"].attrs["units"] == "N"
    assert dataset["layback"].attrs["units"] == "m"


@pytest.mark.parametrize(
    "output", ["top_tension", "top_angle", "layback", "depth", "bottom_tension"]
)
def test_statics_outputs_are_the_single_solve(towed, output):
    dataset = sweep(towed, GRID, outputs=[output], executor="serial", progress=False)
    single = cb.statics(towed.replace({"cable.length": "300 m", "tow.speed": "1 m/s"}))
    assert dataset[output].values[1, 1] == single.summary()[output]


def test_explicit_points_use_a_point_dimension(towed):
    points = [
        {"cable.length": "200 m", "tow.speed": 0.5},
        {"cable.length": 300.0, "tow.speed": "1.235 m/s"},
    ]
    dataset = sweep(towed, points, outputs=["top_tension"], executor="serial", progress=False)
    assert dataset["top_tension"].dims == ("point",)
    np.testing.assert_array_equal(dataset["cable.length"].values, [200.0, 300.0])
    single = cb.statics(towed.replace({"cable.length": 300.0, "tow.speed": "1.235 m/s"}))
    assert dataset["top_tension"].values[1] == single.top_tension


def test_stability_outputs_match_the_single_analysis(kite):
    outputs = ["real_lateral", "imag_lateral", "damping_ratio_lateral", "stable_lateral"]
    dataset = sweep(
        kite, {"cable.length": [0.4, 0.6]}, "stability", outputs, executor="serial", progress=False
    )
    root = cb.stability(kite.replace({"cable.length": 0.6}), modes=False).lateral
    lead = root.least_damped
    assert dataset["real_lateral"].values[1] == lead.real
    assert dataset["imag_lateral"].values[1] == lead.imag
    assert dataset["damping_ratio_lateral"].values[1] == lead.damping_ratio
    assert dataset["stable_lateral"].values[1] == float(root.stable)


def test_frequency_output_at_a_named_frequency():
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    dataset = sweep(
        case,
        {"cable.length": [case.cable.length]},
        "frequency",
        ["dX_dxdot_real", "dZ_dzdot_abs"],
        options={"frequency": "0.5 rad/s"},
        executor="serial",
        progress=False,
    )
    single = cb.frequency(case, omega=[0.5]).velocity_operators[0]
    assert dataset["dX_dxdot_real"].values[0] == single[0, 0].real
    assert dataset["dZ_dzdot_abs"].values[0] == abs(single[1, 1])


def test_towed_frequency_outputs_are_the_towed_response():
    """A frequency sweep of a towed case reads the towing point's transfer functions
    (``TowedResponse``), each point bit for bit the single ``cb.frequency`` at the changed
    case; by default it offers only those."""
    case = cb.load_case(EXAMPLES / "towed_body_stability.toml")
    names = ["top_tension_per_z_abs", "body_heave_per_x_real", "body_pitch_per_z_imag"]
    dataset = sweep(
        case,
        {"tow.speed": [2.0, 2.5]},
        "frequency",
        names,
        options={"frequency": "0.5 rad/s"},
        executor="serial",
        progress=False,
    )
    for i, speed in enumerate((2.0, 2.5)):
        single = cb.frequency(case.replace({"tow.speed": speed}), omega=[0.5])
        assert dataset["top_tension_per_z_abs"].values[i] == abs(single.top_tension[0, 1])
        assert dataset["body_heave_per_x_real"].values[i] == single.body_motion[0, 1, 0].real
        assert dataset["body_pitch_per_z_imag"].values[i] == single.body_motion[0, 2, 1].imag
    assert dataset["top_tension_per_z_abs"].attrs["units"] == "N/m"
    default = ANALYSES["frequency"].check_outputs(None, case)
    assert "top_tension_per_x_real" in default and "dX_dxdot_real" not in default


@pytest.mark.parametrize(
    ("example", "output"),
    [
        ("towed_body_stability.toml", "dX_dxdot_real"),
        ("towed_body_stability.toml", "quasi_static_band_5"),
        ("chain_mooring_current.toml", "top_tension_per_z_abs"),
    ],
)
def test_frequency_outputs_of_the_other_kind_of_case_are_refused(example, output):
    """An anchored line's operators asked of a towed case (which has none: it raised
    AttributeError at every point) and a towed output asked of a mooring: one line,
    before any point is computed."""
    case = cb.load_case(EXAMPLES / example)
    with pytest.raises(cb.NotApplicableError, match=rf"outputs: '{output}' is an output of"):
        sweep(
            case,
            {"cable.length": [case.cable.length]},
            "frequency",
            [output],
            options={"frequency": "0.5 rad/s"},
            executor="serial",
            progress=False,
        )


def test_transient_outputs_are_the_single_simulation():
    case = cb.load_case(EXAMPLES / "hopland_HA_accelerating_linear.toml").replace(
        {"simulation.elements": 5, "simulation.end_time": "200 s"}
    )
    dataset = sweep(
        case, {"cable.length": ["300 m"]}, "transient", executor="serial", progress=False
    )
    summary = cb.transient(case.replace({"cable.length": "300 m"}), progress=False).summary()
    for name in ("max_top_tension", "min_top_tension", "final_top_tension", "settling_time"):
        assert dataset[name].values[0] == summary[name]


def test_stability_map_plot_marks_unstable_and_failed_points(kite):
    from cablebody.plotting.sweep import plot_sweep

    result = sweep(
        kite,
        {"cable.length": [0.4, 0.6, 0.9], "fluid.current": [3.0, 9.0, 12.0]},
        "stability",
        ["damping_ratio_lateral", "stable_lateral"],
        executor="serial",
        progress=False,
    )
    ax = plot_sweep(result.dataset)
    assert ax.get_xlabel() == "cable.length (m)" and ax.get_ylabel() == "fluid.current (m/s)"
    assert any(line.get_label() == "failed" for line in ax.get_lines())
    # result.plot() is that plot.
    again = result.plot()
    assert (again.get_xlabel(), again.get_ylabel()) == (ax.get_xlabel(), ax.get_ylabel())


def test_every_analysis_has_outputs_with_units():
    for analysis in ANALYSES.values():
        assert analysis.outputs
        for output in analysis.outputs.values():
            assert isinstance(output.units, str) and output.long_name


# --- failures ----------------------------------------------------------------------------


def test_a_failing_point_is_nan_with_its_message_and_the_sweep_goes_on(kite, capsys):
    dataset = sweep(
        kite,
        {"fluid.current": [3.0, 9.0]},
        "stability",
        ["real_lateral"],
        executor="serial",
        progress=True,
    )
    assert math.isnan(dataset["real_lateral"].values[0])
    assert "nothing holds the cable up" in dataset["error"].values[0]
    assert np.isfinite(dataset["real_lateral"].values[1]) and dataset["error"].values[1] == ""
    assert dataset.dataset.attrs["failed_points"] == 1
    assert "1 of 2 points failed" in capsys.readouterr().err
    summary = dataset.summary()
    assert (summary["points"], summary["failed"]) == (2, 1)
    assert summary["dims"] == ["fluid.current"] and summary["sizes"] == {"fluid.current": 2}
    (message,) = summary["failures"]
    assert message.startswith("NoEquilibriumError:") and summary["failures"][message] == 1
    json.dumps(summary)  # JSON-able


@pytest.mark.parametrize(
    ("parameters", "analysis", "outputs", "message"),
    [
        ({"cable.lenght": [1.0]}, "statics", None, "unknown field 'lenght'"),
        ({"cable.length": ["300 kg"]}, "statics", None, "expected a length"),
        ({"cable.length": "300 m"}, "statics", None, "expected a list of values"),
        ({"cable.length": [300.0]}, "statics", ["peak_tension"], "not an output"),
        ({"cable.length": [300.0]}, "statix", None, "not one of"),
    ],
)
def test_bad_sweeps_fail_before_any_work(towed, tmp_path, parameters, analysis, outputs, message):
    log = tmp_path / "log"
    with pytest.raises(cb.CaseError, match=message):
        sweep(
            towed,
            parameters,
            analysis,
            outputs,
            options={"log": log},
            executor="serial",
            progress=False,
        )
    assert not log.exists()


# --- executors ---------------------------------------------------------------------------


def test_serial_and_processes_are_bit_identical(towed):
    serial = sweep(towed, GRID, executor="serial", progress=False)
    processes = sweep(towed, GRID, executor="processes", workers=2, chunk=1, progress=False)
    xr.testing.assert_identical(serial.dataset, processes.dataset)


def test_stability_map_runs_on_the_sweep_executors(kite):
    from cablebody.stability import stability_map

    axes = (("cable.length", [0.4, 0.6]), ("fluid.current", [9.0, 12.0]))
    one = stability_map(kite, *axes, executor="serial", progress=False)
    two = stability_map(kite, *axes, workers=2, progress=False)
    xr.testing.assert_identical(one.dataset, two.dataset)


# --- checkpoints and resume --------------------------------------------------------------


def test_interrupted_sweep_resumes_computing_only_the_rest(towed, tmp_path):
    lengths = [100.0, 150.0, 200.0, 250.0, 300.0]
    log, folder = tmp_path / "runs.log", tmp_path / "points"
    options = {"log": str(log), "interrupt_at": 250.0}
    with pytest.raises(KeyboardInterrupt):
        sweep(
            towed,
            {"cable.length": lengths},
            TRACED,
            options=options,
            executor="serial",
            checkpoint=folder,
            progress=False,
        )
    assert sorted(Checkpoint(folder).records()) == [0, 1, 2]
    assert _log_lengths(log) == [100.0, 150.0, 200.0]
    # The same sweep without --resume refuses to overwrite what was computed.
    with pytest.raises(cb.CaseError, match="--resume"):
        sweep(
            towed,
            {"cable.length": lengths},
            TRACED,
            options=options,
            executor="serial",
            checkpoint=folder,
            progress=False,
        )
    options["interrupt_at"] = None  # a different option: the checkpoint must not match
    with pytest.raises(cb.CaseError, match="different sweep"):
        sweep(
            towed,
            {"cable.length": lengths},
            TRACED,
            options=options,
            executor="serial",
            checkpoint=folder,
            resume=True,
            progress=False,
        )
    options["interrupt_at"] = 250.0
    # Resume on processes: only the two missing points run.
    dataset = _resume_without_interrupt(towed, lengths, options, folder)
    assert sorted(_log_lengths(log)) == [100.0, 150.0, 200.0, 250.0, 300.0]
    reference = sweep(
        towed,
        {"cable.length": lengths},
        "statics",
        ["top_tension"],
        executor="serial",
        progress=False,
    )
    np.testing.assert_array_equal(dataset["top_tension"].values, reference["top_tension"].values)


def _resume_without_interrupt(towed, lengths, options, folder):
    """Resume the sweep of the checkpoint, the interrupt disarmed in the workers only."""
    disarmed = Analysis("statics", _disarmed, TRACED.outputs, TRACED.failures)
    manifest = json.loads((folder / "sweep.json").read_text())
    assert manifest["points"] == len(lengths)
    return sweep(
        towed,
        {"cable.length": lengths},
        disarmed,
        options=options,
        executor="processes",
        workers=2,
        checkpoint=folder,
        resume=True,
        progress=False,
    )


def _disarmed(case, options):
    return _traced_statics(case, dict(options, interrupt_at=None))


def _dies_once(case, options):
    """The statics; the first run at ``options["die_at"]`` kills its worker process."""
    if case.cable.length == options["die_at"]:
        marker = Path(options["marker"])
        if not marker.exists():
            marker.write_text("killed")
            os._exit(1)  # a lost worker: no exception, no result, the process is gone
    return _traced_statics(case, options)


DIES_ONCE = Analysis("statics", _dies_once, TRACED.outputs, TRACED.failures)


def test_a_killed_worker_loses_no_point_and_records_none_twice(towed, tmp_path):
    lengths = [100.0 + 20.0 * k for k in range(12)]
    log, folder = tmp_path / "runs.log", tmp_path / "points"
    options = {"log": str(log), "die_at": 200.0, "marker": str(tmp_path / "died")}
    dataset = sweep(
        towed,
        {"cable.length": lengths},
        DIES_ONCE,
        options=options,
        executor="processes",
        workers=2,
        chunk=1,
        checkpoint=folder,
        progress=False,
    )
    assert (tmp_path / "died").exists()  # the worker was killed
    assert sorted(Checkpoint(folder).records()) == list(range(12))
    assert len(list((folder / "points").glob("*.json"))) == 12
    reference = sweep(
        towed,
        {"cable.length": lengths},
        "statics",
        ["top_tension"],
        executor="serial",
        progress=False,
    )
    np.testing.assert_array_equal(dataset["top_tension"].values, reference["top_tension"].values)
    # Every point ran to completion at least once; only those in flight when the pool
    # broke (at most two per worker) ran again.
    runs = _log_lengths(log)
    assert set(runs) == set(lengths)
    assert len(runs) - len(lengths) <= 4


# --- the command line --------------------------------------------------------------------


def _sweep_file(tmp_path: Path, body: str) -> Path:
    path = tmp_path / "sweep.toml"
    path.write_text(f'case = "{TOWED}"\n' + body)
    return path


GRID_FILE = """analysis = "statics"
outputs = ["top_tension", "layback"]
executor = "serial"
[parameters]
"cable.length" = ["200 m", "300 m"]
"tow.speed" = ["0.5 m/s", "1 m/s"]
"""


def test_cli_writes_the_dataset_and_a_plot(tmp_path, towed):
    path = _sweep_file(tmp_path, GRID_FILE.replace('"tow.speed" = ["0.5 m/s", "1 m/s"]', ""))
    result = runner.invoke(app, ["sweep", str(path), "--plot", str(tmp_path / "line.png")])
    assert result.exit_code == 0, result.output
    dataset = xr.open_dataset(tmp_path / "sweep.nc", engine="scipy")
    single = cb.statics(towed.replace({"cable.length": "300 m"}))
    assert dataset["top_tension"].values[1] == single.top_tension
    assert (tmp_path / "line.png").stat().st_size > 0
    assert not (tmp_path / "sweep.points").exists()  # removed once the Dataset is written


def test_cli_resume_computes_only_the_missing_points(tmp_path):
    path = _sweep_file(tmp_path, GRID_FILE)
    first = runner.invoke(app, ["sweep", str(path), "--keep-checkpoint", "--json"])
    assert first.exit_code == 0, first.output
    points = tmp_path / "sweep.points" / "points"
    kept = {p.name: p.stat().st_mtime_ns for p in points.glob("*.json")}
    assert len(kept) == 4
    (points / "1.json").unlink()  # as if interrupted before point 1 arrived
    (points / "3.json").unlink()
    again = runner.invoke(app, ["sweep", str(path)])
    assert again.exit_code == 2 and "--resume" in again.output
    resumed = runner.invoke(app, ["sweep", str(path), "--resume", "--keep-checkpoint"])
    assert resumed.exit_code == 0, resumed.output
    for name in ("0.json", "2.json"):  # untouched: not computed again
        assert (points / name).stat().st_mtime_ns == kept[name]
    assert sorted(p.name for p in points.glob("*.json")) == sorted(kept)
    assert json.loads(first.stdout)["failed"] == 0


@pytest.mark.parametrize(
    ("body", "message"),
    [
        (GRID_FILE.replace("cable.length", "cable.lenght"), "unknown field 'lenght'"),
        (GRID_FILE.replace('"200 m"', '"200 kg"'), "expected a length"),
        (GRID_FILE.replace('"layback"', '"peak_tension"'), "not an output"),
        (GRID_FILE.replace('"serial"', '"cluster"'), "not one of"),
        (GRID_FILE.replace("[parameters]", "[parameter]"), "unknown key 'parameter'"),
        ("analysis = 'statics'\n", "give either [parameters]"),
        ("[parameters\n", "not a TOML sweep file"),
    ],
)
def test_cli_bad_sweep_file_is_one_line_and_exit_code_2(tmp_path, body, message):
    path = _sweep_file(tmp_path, body)
    result = runner.invoke(app, ["sweep", str(path)])
    assert result.exit_code == 2
    lines = result.output.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and message in lines[0]
    assert not (tmp_path / "sweep.points").exists()  # no work started


@pytest.mark.parametrize("example", sorted(EXAMPLES.glob("sweep_*.toml")), ids=lambda p: p.stem)
def test_example_sweep_files_are_valid(example):
    from cablebody.sweep import prepare
    from cablebody.sweep.file import read_sweep_file

    spec = read_sweep_file(example)
    grid, _, _ = prepare(spec.case, spec.parameters, spec.analysis, spec.outputs or None)
    assert isinstance(grid, SweepGrid) and grid.size > 0


def test_ctrl_c_on_the_command_line_then_resume(tmp_path):
    """A real SIGINT to ``cablebody sweep``: exit 130, the points done kept, --resume
    computes the rest (the records already there are not rewritten). The signal goes as
    soon as the first record appears; should the whole sweep have finished before this
    process got the CPU back (a loaded machine), it is tried again four times longer."""
    import signal
    import subprocess
    import sys
    import time

    script = Path(sys.executable).parent / "cablebody"  # the console script
    for count in (40, 160):
        folder = tmp_path / str(count)
        folder.mkdir()
        path = folder / "map.toml"
        lengths = ", ".join(str(0.3 + 0.005 * 40 * k / count) for k in range(count))
        path.write_text(
            f'case = "{KITE}"\nanalysis = "stability"\nexecutor = "serial"\n'
            'outputs = ["real_lateral"]\n'
            f'[parameters]\n"cable.length" = [{lengths}]\n"fluid.current" = [8.0, 10.0, 12.0]\n'
        )
        points = folder / "map.points" / "points"
        command = [str(script), "sweep", str(path), "--json"]
        process = subprocess.Popen(
            command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
        )
        while process.poll() is None and not (points.is_dir() and any(points.glob("*.json"))):
            time.sleep(0.05)
        if process.poll() is not None:  # finished before the signal could be sent
            process.communicate()
            continue
        process.send_signal(signal.SIGINT)
        _, err = process.communicate()
        if process.returncode == 0:  # the signal came after the last point
            continue
        break
    else:
        pytest.fail("every sweep finished before the signal reached it")
    total = 3 * count
    assert process.returncode == 130, err
    assert "--resume" in err
    kept = {p.name: p.stat().st_mtime_ns for p in points.glob("*.json")}
    assert 0 < len(kept) < total
    resumed = subprocess.run(
        [*command, "--resume", "--keep-checkpoint"], capture_output=True, text=True
    )
    assert resumed.returncode == 0, resumed.stderr
    assert len(list(points.glob("*.json"))) == total
    for name, mtime in kept.items():
        assert (points / name).stat().st_mtime_ns == mtime


def test_quasi_static_band_outputs_are_the_results_own():
    """The sweep's quasi-static band outputs equal FrequencyResult.quasi_static_band over
    the case's [frequency] band (bit for bit: the same computation), and the operator
    outputs refuse a band (they are read at one frequency)."""
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml").replace(
        {"frequency.range": ["0.001 rad/s", "2 rad/s"], "frequency.count": 30}
    )
    dataset = sweep(
        case,
        {"cable.length": [case.cable.length]},
        "frequency",
        ["quasi_static_band_5", "quasi_static_band_1"],
        executor="serial",
        progress=False,
    ).dataset
    direct = cb.frequency(case)
    assert dataset["quasi_static_band_5"].values[0] == direct.quasi_static_band(0.05).omega
    assert dataset["quasi_static_band_1"].values[0] == direct.quasi_static_band(0.01).omega
    with pytest.raises(cb.CaseError, match="read at one frequency"):
        sweep(
            case,
            {"cable.length": [case.cable.length]},
            "frequency",
            ["dX_dxdot_real"],
            executor="serial",
            progress=False,
        )


def test_the_demos_answer_to_breslin_is_the_drag_damping():
    """The demo says the chain's operators leave its static stiffness through the
    current's drag damping: at low frequency K(omega) - K0 is imaginary (its real part,
    the inertia and stiffness change, is below a tenth of it) and grows as omega (the
    ratio between 0.01 and 0.02 rad/s is 2 within 1 %). The band grows with the weight
    and shrinks with the length (the table's trends, checked on its corners)."""
    from cablebody.commands.frequency_demo import quasi_static_band_sweep
    from cablebody.io.embedded import embedded_case

    case = embedded_case("chain_mooring_current")
    result = cb.frequency(case, omega=[0.01, 0.02])
    departure = result.impedance - result.cable.static_impedance[None]
    imag = np.abs(departure.imag).max(axis=(1, 2))
    real = np.abs(departure.real).max(axis=(1, 2))
    assert np.all(real < 0.1 * imag)
    assert imag[1] / imag[0] == pytest.approx(2.0, rel=0.01)
    _, summary = quasi_static_band_sweep(case)
    band = np.array(summary["band_5_percent"], float)
    assert band[0, -1] > band[0, 0] and band[-1, -1] > band[-1, 0]  # heavier: wider
    assert band[0, 0] > band[-1, 0] and band[0, -1] > band[-1, -1]  # longer: narrower
