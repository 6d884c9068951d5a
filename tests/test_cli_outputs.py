"""The command line's outputs, inputs and start-up (issue 9, item 4; the newcomer review,
sections 1, 3, 4 and 7, items 1, 3, 9 and 10).

Every bad output path or figure format ends the command before any work with one line on
stderr and exit code 2: the tests give a case path that does not exist, so an error about
the output proves it was checked first. Example cases are reachable by name; warnings are
one line; the CLI imports nothing heavy to start.
"""

from __future__ import annotations

import json
import subprocess
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

import cablebody as cb
from cablebody.cli import app
from cablebody.commands.common import one_line_warnings, significant
from cablebody.io.embedded import DEMO_CASES, example_names, examples_directory

from conftest import EXAMPLES

runner = CliRunner()
HA = EXAMPLES / "hopland_HA_0.566.toml"
KITE = EXAMPLES / "delaurier_kite.toml"
ANALYSES = ("statics", "stability", "frequency", "transient")
SWEEP_EXAMPLE = EXAMPLES / "sweep_towed_statics.toml"
UNWRITABLE = Path("/proc/cablebody-test")  # /proc refuses new files, even to root


def run(*args):
    return runner.invoke(app, [str(arg) for arg in args])


def one_line(result, code: int, *fragments: str) -> str:
    assert result.exit_code == code, result.output
    lines = result.stderr.splitlines()
    assert len(lines) == 1, result.stderr
    assert "Traceback" not in result.output
    for fragment in fragments:
        assert fragment in lines[0], lines[0]
    return lines[0]


# ----------------------------------------------------------------------------- --plot, --out
@pytest.mark.parametrize("command", [*ANALYSES, "sweep"])
def test_unknown_figure_format_is_one_line_before_any_work(command, tmp_path):
    """The review's 3(a): ``--plot shape.jpgg`` gave a 64-line traceback (after the sweep)."""
    missing = tmp_path / "no_case.toml"
    line = one_line(run(command, missing, "--plot", tmp_path / "x.jpgg"), 2, "x.jpgg", "'jpgg'")
    assert "png" in line and "pdf" in line  # the formats matplotlib writes


@pytest.mark.parametrize("command", ["stability", "frequency", "transient"])
def test_a_figure_file_for_a_command_of_several_figures_asks_for_a_folder(command, tmp_path):
    one_line(
        run(command, tmp_path / "no_case.toml", "--plot", tmp_path / "x.png"), 2, "give a folder"
    )


@pytest.mark.parametrize("command", [*ANALYSES, "sweep"])
def test_unwritable_out_is_one_line_before_any_work(command, tmp_path):
    """The review's 3(b): ``sweep --out /proc/x.nc`` gave a FileNotFoundError traceback."""
    if not Path("/proc").is_dir():
        pytest.skip("needs /proc")
    target = UNWRITABLE / "x.nc"
    source = tmp_path / "no_case.toml" if command != "sweep" else SWEEP_EXAMPLE
    one_line(run(command, source, "--out", target), 2, "--out", str(target), "cannot write")


@pytest.mark.parametrize("command", [*ANALYSES, "sweep"])
def test_out_in_a_missing_folder_is_refused_by_every_command(command, tmp_path):
    """``sweep --out`` used to create missing parents while the others refused them."""
    target = tmp_path / "missing" / "x.nc"
    source = tmp_path / "no_case.toml" if command != "sweep" else SWEEP_EXAMPLE
    one_line(run(command, source, "--out", target), 2, "there is no folder")
    assert not target.parent.exists()


def test_unwritable_checkpoint_is_one_line_before_any_work(tmp_path):
    if not Path("/proc").is_dir():
        pytest.skip("needs /proc")
    result = run(
        "sweep",
        EXAMPLES / "sweep_towed_statics.toml",
        "--checkpoint",
        UNWRITABLE,
        "--out",
        tmp_path / "x.nc",
    )
    one_line(result, 2, "--checkpoint", "cannot write")
    assert not (tmp_path / "x.nc").exists()


@pytest.mark.parametrize("command", ["statics", "stability"])
def test_plot_folder_holds_case_figure_pngs(command, tmp_path):
    """--plot DIR: the folder is made and receives <case>_<figure>.png (as for transient
    and frequency, tested in their own files)."""
    case = HA if command == "statics" else KITE
    args = ["--plot", tmp_path / "figures", "--json"]
    result = run(command, case, *args)
    assert result.exit_code == 0, result.output
    names = sorted(p.name for p in (tmp_path / "figures").iterdir())
    assert names and all(n.startswith(f"{case.stem}_") and n.endswith(".png") for n in names)
    json.loads(result.stdout)  # stdout stays JSON: the files are listed on stderr
    assert all(line.startswith("plot written to ") for line in result.stderr.splitlines())


def test_statics_plot_file_in_another_format(tmp_path):
    path = tmp_path / "shape.svg"
    result = run("statics", HA, "--plot", path)
    assert result.exit_code == 0, result.output
    assert path.read_text().lstrip().startswith("<?xml")


# ----------------------------------------------------------------------------- sweep
SWEEP_2D = """case = "{case}"
analysis = "statics"
outputs = ["top_tension"]
executor = "serial"
[parameters]
"cable.length" = ["200 m", "300 m", "400 m"]
"tow.speed" = ["0.5 m/s", "1 m/s"]
"""


def test_two_parameter_statics_sweep_plots_a_line_per_second_value(tmp_path):
    """The review's defect 1: the README's ``sweep ... --plot tension.png`` failed after
    computing every point, having written the Dataset silently."""
    sweep_file = tmp_path / "grid.toml"
    sweep_file.write_text(SWEEP_2D.format(case=HA))
    plot = tmp_path / "tension.png"
    result = run("sweep", sweep_file, "--plot", plot)
    assert result.exit_code == 0, result.output
    assert f"dataset written to {tmp_path / 'grid.nc'}" in result.stdout
    assert f"plot written to {plot}" in result.stdout
    assert plot.stat().st_size > 0


def test_sweep_line_plot_draws_one_line_per_value_of_the_second_parameter(tmp_path):
    from cablebody.plotting.sweep import plot_sweep

    case = cb.load_case(HA)
    result = cb.sweep(
        case,
        {"cable.length": ["200 m", "300 m"], "tow.speed": [0.5, 1.0, 1.5]},
        outputs=["top_tension"],
        executor="serial",
        progress=False,
    )
    ax = plot_sweep(result.dataset)
    lines = [line for line in ax.get_lines() if line.get_label() != "failed"]
    assert len(lines) == 3
    for k, line in enumerate(lines):
        np.testing.assert_array_equal(line.get_xdata(), [200.0, 300.0])
        np.testing.assert_array_equal(line.get_ydata(), result["top_tension"].values[:, k])
    assert [t.get_text() for t in ax.get_legend().get_texts()] == [
        "tow.speed = 0.5 m/s",
        "tow.speed = 1 m/s",
        "tow.speed = 1.5 m/s",
    ]
    assert ax.get_xlabel() == "cable.length (m)"


def test_sweep_json_says_where_the_dataset_went(tmp_path):
    sweep_file = tmp_path / "grid.toml"
    sweep_file.write_text(SWEEP_2D.format(case=HA))
    result = run("sweep", sweep_file, "--json", "--plot", tmp_path)
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["out"] == str(tmp_path / "grid.nc")
    assert data["plot"] == str(tmp_path / "grid_sweep.png")
    assert Path(data["plot"]).is_file()


def test_resume_without_a_checkpoint_says_so(tmp_path):
    sweep_file = tmp_path / "grid.toml"
    sweep_file.write_text(SWEEP_2D.format(case=HA))
    result = run("sweep", sweep_file, "--resume", "--json")
    assert result.exit_code == 0, result.output
    (line,) = result.stderr.splitlines()
    assert line.startswith("warning: --resume: no checkpoint in ") and "every point" in line


def test_a_sweep_that_fails_before_any_point_leaves_no_checkpoint(tmp_path):
    """The review: a Dask scheduler out of reach left an empty ``map2.points/`` behind."""
    from cablebody.case import CaseError
    from cablebody.sweep import Executor

    class Unreachable(Executor):
        def _results(self, function, tasks):
            raise CaseError("dask: cannot reach the scheduler tcp://host:8786")
            yield

    folder = tmp_path / "map2.points"
    with pytest.raises(CaseError, match="cannot reach"):
        cb.sweep(
            cb.load_case(HA),
            {"cable.length": [200.0, 300.0]},
            executor=Unreachable(),
            checkpoint=folder,
            progress=False,
        )
    assert not folder.exists()


def test_checkpoint_that_cannot_be_made_is_refused_at_the_start(tmp_path):
    from cablebody.case import CaseError

    blocker = tmp_path / "a file"
    blocker.write_text("")
    with pytest.raises(CaseError, match="cannot make the checkpoint folder"):
        cb.sweep(
            cb.load_case(HA),
            {"cable.length": [200.0]},
            executor="serial",
            checkpoint=blocker / "cp",
            progress=False,
        )


def test_a_sweep_over_three_parameters_refuses_plot_before_any_work(tmp_path):
    sweep_file = tmp_path / "cube.toml"
    sweep_file.write_text(SWEEP_2D.format(case=HA) + '"fluid.density" = [1000, 1025]\n')
    result = run("sweep", sweep_file, "--plot", tmp_path / "x.png")
    one_line(result, 2, "--plot", "3")
    assert not (tmp_path / "cube.nc").exists()


# ----------------------------------------------------------------------------- the map
@pytest.fixture(scope="module")
def kite_map():
    case = cb.load_case(KITE)
    grid = {"cable.length": [0.3, 0.45, 0.6, 0.9], "fluid.current": [3.0, 9.0, 12.0]}
    return cb.sweep(
        case,
        grid,
        "stability",
        ["damping_ratio_lateral", "stable_lateral"],
        executor="serial",
        progress=False,
    ).dataset


def test_stability_map_colours_are_centred_on_neutral_with_unstable_red(kite_map):
    from matplotlib.collections import QuadMesh
    from matplotlib.colors import TwoSlopeNorm

    from cablebody.plotting.sweep import plot_sweep

    ax = plot_sweep(kite_map, title="delaurier_kite")
    (mesh,) = [c for c in ax.collections if isinstance(c, QuadMesh)]
    values = kite_map["damping_ratio_lateral"].values
    drawn = mesh.get_array()
    np.testing.assert_array_equal(drawn.filled(np.nan).ravel(), values.T.ravel())
    assert isinstance(mesh.norm, TwoSlopeNorm) and mesh.norm.vcenter == 0.0
    cmap = mesh.get_cmap()
    unstable_colour = cmap(mesh.norm(-1e-6))  # just unstable: clearly red, not white
    stable_colour = cmap(mesh.norm(1e-6))
    assert unstable_colour[0] > 0.85 and unstable_colour[2] < 0.7
    assert stable_colour[2] >= stable_colour[0]
    assert ax.get_title().startswith("delaurier_kite: lateral stability")
    assert ax.get_xlabel() == "cable.length (m)" and ax.get_ylabel() == "fluid.current (m/s)"
    (colourbar_ax,) = [a for a in ax.figure.axes if a is not ax]
    label = colourbar_ax.get_ylabel()
    assert label.endswith("(-)") and "damping ratio" in label


def test_stability_map_hatches_exactly_the_unstable_cells(kite_map):
    from matplotlib.collections import QuadMesh

    from cablebody.plotting.sweep import plot_sweep

    ax = plot_sweep(kite_map)
    (mesh,) = [c for c in ax.collections if isinstance(c, QuadMesh)]
    corners = mesh.get_coordinates()  # (ny + 1, nx + 1, 2): the drawn cell edges
    stable = kite_map["stable_lateral"].values
    expected = {(i, j) for i, j in zip(*np.nonzero(stable == 0), strict=True)}
    assert expected, "the test needs unstable points"
    (hatch,) = [c for c in ax.collections if c.get_gid() == "unstable"]
    assert hatch.get_hatch() == "//"
    found = set()
    for path in hatch.get_paths():
        (x0, y0), (x1, y1) = path.vertices.min(axis=0), path.vertices.max(axis=0)
        i = int(np.argmin(np.abs(corners[0, :, 0] - x0)))
        j = int(np.argmin(np.abs(corners[:, 0, 1] - y0)))
        assert (x0, y0, x1, y1) == pytest.approx(
            (corners[0, i, 0], corners[j, 0, 1], corners[0, i + 1, 0], corners[j + 1, 0, 1])
        )
        found.add((i, j))
    assert found == expected


# ----------------------------------------------------------------------------- example cases
def test_every_command_takes_an_example_by_name(tmp_path):
    """The review's defect 10: a name from ``demo --list`` was "cannot read the case file"."""
    result = run("statics", "hopland_HA_0.566", "--json")
    assert result.exit_code == 0, result.output
    summary = cb.statics(cb.load_case(HA)).summary()
    assert {key: json.loads(result.stdout)[key] for key in summary} == summary
    assert run("stability", "delaurier_kite", "--json").exit_code == 0
    assert run("frequency", "breslin_nylon_vertical.toml", "--json").exit_code == 0


def test_load_case_takes_an_example_by_name():
    assert cb.load_case("hopland_HA_0.566") == cb.load_case(HA)
    assert cb.load_case("hopland_HA_0.566.toml") == cb.load_case(HA)


def test_an_unknown_name_says_how_to_list_the_examples(tmp_path):
    one_line(run("statics", "hopland_XX"), 2, "hopland_XX", "cablebody examples --list")


def test_examples_are_the_one_copy_in_examples_and_the_demo_list_is_in_it():
    """No second copy kept equal by a test: the package reads examples/ (or its copy in the
    wheel); every demo case is one of them."""
    assert examples_directory() == EXAMPLES.resolve()
    assert set(DEMO_CASES) <= set(example_names())
    assert len(example_names()) == len(list(EXAMPLES.glob("*.toml")))
    assert not (Path(cb.__file__).parent / "data" / "cases").exists()


def test_examples_command_copies_and_lists(tmp_path):
    target = tmp_path / "mine"
    result = run("examples", target)
    assert result.exit_code == 0, result.output
    copied = sorted(p.name for p in target.iterdir())
    assert copied == sorted(p.name for p in EXAMPLES.glob("*.toml"))
    assert (target / "hopland_HA_0.566.toml").read_text() == HA.read_text()
    again = run("examples", target)
    one_line(again, 2, "already holds", "--force")
    assert run("examples", target, "--force").exit_code == 0
    listed = run("examples", "--list")
    assert listed.exit_code == 0
    names = [line.split()[0] for line in listed.stdout.splitlines()]
    assert names == example_names()


def test_a_copied_example_sweep_runs_where_it_was_copied(tmp_path):
    run("examples", tmp_path)
    result = run(
        "sweep", tmp_path / "sweep_towed_speed_points.toml", "--executor", "serial", "--json"
    )
    assert result.exit_code == 0, result.output
    with xr.open_dataset(tmp_path / "sweep_towed_speed_points.nc", engine="scipy") as dataset:
        assert dataset["error"].size == json.loads(result.stdout)["points"]


# ----------------------------------------------------------------------------- text
def test_warnings_are_one_line_naming_the_file(tmp_path):
    """The review: AboveSurfaceWarning printed in raw ``warnings`` form with a source line."""
    path = tmp_path / "soft.toml"
    path.write_text(
        HA.read_text().replace(
            'diameter = "33.2 mm"', 'diameter = "33.2 mm"\naxial_stiffness = "1e3 N"'
        )
    )
    result = run("statics", path)
    assert result.exit_code == 0, result.output
    (line,) = result.stderr.splitlines()
    assert line.startswith(f"warning: {path}: the cable is stretched")
    assert "Warning:" not in line and "warnings.warn" not in result.stderr


def test_one_line_warnings_joins_the_lines(capsys):
    with one_line_warnings("case.toml"), warnings.catch_warnings():
        warnings.simplefilter("always")
        warnings.warn("first\n  second", UserWarning, stacklevel=1)
    assert capsys.readouterr().err == "warning: case.toml: first second\n"


@pytest.mark.parametrize(
    ("value", "text"),
    [
        (4840.760115, "4840.76"),
        (125.33214, "125.332"),
        (0.0, "0"),
        (1e300, "1.00000e+300"),
        (-2.5e-7, "-2.50000e-07"),
        (float("nan"), "nan"),
        (123456789.0, "123456789"),
    ],
)
def test_summaries_use_significant_digits(value, text):
    """The review: a 1e300 m cable printed 300-digit numbers (``%.2f``)."""
    assert significant(value) == text


@pytest.mark.parametrize("command", [*ANALYSES, "sweep", "examples"])
def test_help_shows_no_bool_types(command):
    result = run(command, "--help")
    assert result.exit_code == 0
    assert "<bool>" not in result.stdout
    assert "needs a rigid-body data" not in result.stdout


# ----------------------------------------------------------------------------- start-up
def test_the_cli_imports_nothing_heavy_to_start():
    """``cablebody --help`` and loading a command import neither numpy, scipy, pint,
    xarray, matplotlib nor pydantic (measured by the modules loaded, not by a clock)."""
    code = (
        "import sys; from typer.testing import CliRunner; from cablebody.cli import app, "
        "load_command; r = CliRunner().invoke(app, ['--help']); assert r.exit_code == 0; "
        "[load_command(n) for n in ('statics', 'stability', 'frequency', 'transient', "
        "'sweep', 'examples')]; "
        "print(sorted({m.split('.')[0] for m in sys.modules} & {'numpy', 'scipy', 'pint', "
        "'xarray', 'matplotlib', 'pydantic'}))"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"
