"""The ``cablebody`` command line: summaries, JSON, plots, NetCDF, the demo, and errors.

Bad input must end in one line on stderr naming the file, the field and what was expected,
exit code 2 and no traceback; an analysis that finds no equilibrium in one line and exit
code 1 (issue 2, "Case files and CLI").
"""

from __future__ import annotations

import json
import math
import subprocess
import sysconfig
from pathlib import Path

import pytest
import xarray as xr
from typer.testing import CliRunner

import cablebody as cb
from cablebody.cli import app
from cablebody.commands.common import significant

from conftest import EXAMPLES, numeric_keys

HA = EXAMPLES / "hopland_HA_0.566.toml"
MOORING = EXAMPLES / "mooring_two_point_seabed.toml"
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
SUMMARY_KEYS = {
    "configuration",
    "top_tension",
    "top_angle",
    "bottom_tension",
    "bottom_angle",
    "layback",
    "depth",
}
#: What ``--json`` adds to ``summary()`` for lines in 3D (issue 10, item 5).
LINE_KEYS = {"layback_y", "joints"}

runner = CliRunner()


def run(*args):
    return runner.invoke(app, [str(arg) for arg in args])


def assert_one_line_error(result, code: int, *fragments: str) -> str:
    assert result.exit_code == code, result.output
    assert result.stdout == ""
    lines = result.stderr.splitlines()
    assert len(lines) == 1, result.stderr
    assert "Traceback" not in result.stderr
    for fragment in fragments:
        assert fragment in lines[0]
    return lines[0]


# ----------------------------------------------------------------------------- success
def test_summary_names_ends_angles_and_lengths():
    result = run("statics", HA)
    assert result.exit_code == 0, result.output
    solved = cb.statics(cb.load_case(HA))
    text = result.stdout
    assert "towed cable of 300 m" in text
    assert f"{solved.top_tension:.2f} N" in text  # 4840.76: six significant digits
    assert f"{solved.top_angle:.5f} rad" in text
    assert f"{math.degrees(solved.top_angle):.3f} deg" in text
    assert f"{significant(solved.layback)} m" in text
    assert f"{significant(solved.depth)} m" in text
    assert "top (towing point)" in text and "bottom (free end)" in text
    assert "solved by shooting" in text
    assert "on seabed" not in text


def test_summary_of_a_seabed_case_gives_the_length_on_the_seabed():
    result = run("statics", MOORING)
    assert result.exit_code == 0, result.output
    solved = cb.statics(cb.load_case(MOORING))
    (line,) = [line for line in result.stdout.splitlines() if "length on seabed" in line]
    assert line.split()[-2:] == [significant(solved.length_on_seabed), "m"]
    assert "top (fairlead)" in result.stdout and "bottom (anchor)" in result.stdout


@pytest.mark.parametrize(
    ("path", "keys"),
    [(HA, SUMMARY_KEYS), (MOORING, SUMMARY_KEYS | {"length_on_seabed"})],
    ids=["towed", "seabed"],
)
def test_json_has_exactly_the_summary_keys_in_si(path, keys):
    result = run("statics", path, "--json")
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert set(data) == keys | LINE_KEYS
    # The keys of before issue 10, unchanged; a uniform line in the x-z plane (both ends
    # at y = 0 in the case file) has no joints and no lateral layback.
    assert {key: data[key] for key in keys} == cb.statics(cb.load_case(path)).summary()
    assert data["layback_y"] == 0.0 and data["joints"] == []


def test_plot_writes_a_png(tmp_path):
    path = tmp_path / "shape.png"
    result = run("statics", HA, "--plot", path)
    assert result.exit_code == 0, result.output
    assert path.stat().st_size > 10_000
    assert path.read_bytes()[:8] == PNG_SIGNATURE
    assert f"plot written to {path}" in result.stdout


def test_out_writes_a_netcdf_with_the_same_top_tension(tmp_path):
    path = tmp_path / "towed.nc"
    result = run("statics", HA, "--out", path, "--json")
    assert result.exit_code == 0, result.output
    top_tension = json.loads(result.stdout)["top_tension"]
    ds = xr.load_dataset(path)
    assert ds.attrs["top_tension"] == top_tension
    assert float(ds["tension"][-1]) == top_tension
    assert ds.attrs["case_file"] == str(HA)
    assert ds["tension"].attrs["units"] == "N"


@pytest.mark.parametrize("option", ["--plot", "--out"])
def test_unwritable_output_is_bad_input(option, tmp_path):
    target = tmp_path / "no such folder" / "file"
    line = assert_one_line_error(run("statics", HA, option, target), 2, str(target))
    assert "cannot write" in line


# ----------------------------------------------------------------------------- bad input
def edited(tmp_path: Path, name: str, old: str, new: str) -> Path:
    text = HA.read_text()
    assert old in text
    path = tmp_path / f"{name}.toml"
    path.write_text(text.replace(old, new))
    return path


BAD_FIELDS = {
    # name: (text in the HA example, replacement, what the message must contain)
    "missing": ('diameter = "33.2 mm"\n', "", ["cable.diameter", "missing"]),
    "misspelt": ("diameter =", "diamter =", ["cable.diamter", "unknown field", "'diameter'"]),
    "dimension": ('length = "300 m"', 'length = "300 kg"', ["cable.length", "length", "300 kg"]),
    "negative-length": ('"300 m"', '"-300 m"', ["cable.length", "greater than 0"]),
    "zero-diameter": ('diameter = "33.2 mm"', "diameter = 0", ["cable.diameter", "greater than 0"]),
    "nan": ('length = "300 m"', "length = nan", ["cable.length", "not finite"]),
    "nan-string": ('length = "300 m"', 'length = "nan m"', ["cable.length", "not finite"]),
    "bad-section": ("[tow]", "[towing]", ["towing", "unknown field"]),
    "negative-speed": ('speed = "0.566 m/s"', 'speed = "-1 m/s"', ["tow.speed"]),
}


@pytest.mark.parametrize("kind", list(BAD_FIELDS))
def test_bad_field_is_one_line_naming_file_and_field(kind, tmp_path):
    old, new, fragments = BAD_FIELDS[kind]
    path = edited(tmp_path, kind, old, new)
    assert_one_line_error(run("statics", path), 2, str(path), *fragments)


@pytest.mark.parametrize(
    ("kind", "content", "fragment"),
    [
        ("not-toml", b"this is [not toml\n", "not valid TOML"),
        ("binary", bytes(range(128, 256)), "not a text file"),
        ("empty", b"", "fluid"),
    ],
)
def test_unreadable_file_is_one_line(kind, content, fragment, tmp_path):
    path = tmp_path / f"{kind}.toml"
    path.write_bytes(content)
    assert_one_line_error(run("statics", path), 2, str(path), fragment)


@pytest.mark.parametrize("kind", ["missing-file", "directory"])
def test_missing_file_is_one_line(kind, tmp_path):
    path = tmp_path / "nowhere.toml" if kind == "missing-file" else tmp_path
    assert_one_line_error(run("statics", path), 2, str(path), "cannot read the case file")


def test_no_equilibrium_is_one_line_with_exit_code_1(tmp_path):
    """A kite without lift is heavier than air: no tethered equilibrium (StaticsError)."""
    path = tmp_path / "sinking_kite.toml"
    path.write_text(
        (EXAMPLES / "kite_tethered.toml")
        .read_text()
        .replace("lift_coefficient = 0.8", "lift_coefficient = 0.0")
    )
    assert_one_line_error(run("statics", path), 1, str(path), "statics failed")


@pytest.mark.parametrize("args", [["statics", "--help"], ["--help"], ["demo", "--help"]])
def test_help_documents_the_exit_codes(args):
    result = run(*args)
    assert result.exit_code == 0
    flat = " ".join(result.stdout.replace("│", " ").split())
    assert "Exit codes: 0 success; 1 the analysis found no answer" in flat
    assert "2 bad input" in flat


# ----------------------------------------------------------------------------- demo
def test_demo_on_two_cases_writes_the_report(tmp_path):
    out = tmp_path / "report"
    result = run("demo", "--out", out, "--case", "hopland_LA_1.286", "--case", "towed_body")
    assert result.exit_code == 0, result.output
    assert f"report written to {out}" in result.stdout
    for name in ("hopland_LA_1.286", "towed_body"):
        assert (out / f"{name}_statics.png").read_bytes()[:8] == PNG_SIGNATURE
    summary = json.loads((out / "summary.json").read_text())
    assert summary["cases"] == ["hopland_LA_1.286", "towed_body"]
    expected = cb.statics(cb.load_case(EXAMPLES / "hopland_LA_1.286.toml")).summary()
    assert summary["statics"]["hopland_LA_1.286"] == expected
    # One unit system, said in the file: every number of the statics summary has its unit.
    numbers = [k for k, v in expected.items() if isinstance(v, float)]
    assert {k: summary["units"][k] for k in numbers} == {
        "top_tension": "N",
        "bottom_tension": "N",
        "top_angle": "rad",
        "bottom_angle": "rad",
        "layback": "m",
        "depth": "m",
    }
    markdown = (out / "summary.md").read_text()
    (row,) = [line for line in markdown.splitlines() if line.startswith("| hopland_LA_1.286 ")]
    cells = [cell.strip() for cell in row.strip("|").split("|")]
    assert len(cells) == 11
    # Vaz & Patel Table 2, LA accelerating, final state: 0.470 rad and 1727 N.
    assert cells[7] == "0.470" and cells[9] == "1727"
    assert abs(float(cells[8].removesuffix(" %"))) < 0.2
    assert abs(float(cells[10].removesuffix(" %"))) < 0.2
    assert "![towed_body_statics](towed_body_statics.png)" in markdown


def test_demo_reports_a_failed_case_and_goes_on(tmp_path, monkeypatch):
    """A case without equilibrium is a marked entry, not a crashed demo; exit code 1."""
    import cablebody.commands.demo as demo

    sinking = cb.load_case(EXAMPLES / "kite_tethered.toml").replace({"body.lift_coefficient": 0.0})
    real = demo.embedded_case
    monkeypatch.setattr(
        demo, "embedded_case", lambda name: sinking if name == "kite_tethered" else real(name)
    )
    out = tmp_path / "report"
    result = run("demo", "--out", out, "--case", "kite_tethered", "--case", "towed_body")
    assert result.exit_code == 1
    (line,) = [line for line in result.stderr.splitlines() if line.startswith("error:")]
    assert line.startswith("error: kite_tethered: statics failed: ")
    # One progress line per case as it goes, the failed one marked.
    assert "[1/2] kite_tethered: statics ... failed (" in result.stderr
    assert "[2/2] towed_body: statics ... done (" in result.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary["statics"]["kite_tethered"]) == {"error"}
    assert summary["statics"]["towed_body"]["configuration"] == "towed"
    assert (out / "towed_body_statics.png").is_file()
    assert not (out / "kite_tethered_statics.png").exists()
    assert "| kite_tethered | failed: " in (out / "summary.md").read_text()


def test_demo_rejects_an_unknown_case(tmp_path):
    result = run("demo", "--out", tmp_path, "--case", "hopland_XX")
    assert_one_line_error(result, 2, "--case", "hopland_XX", "hopland_HA_0.566")


def test_demo_lists_its_cases():
    result = run("demo", "--list")
    assert result.exit_code == 0
    assert "hopland_HA_0.566" in result.stdout.split()


# ----------------------------------------------------------------------------- the real script
SCRIPT = Path(sysconfig.get_path("scripts")) / "cablebody"


def test_console_script_json_and_exit_codes(tmp_path):
    good = subprocess.run([SCRIPT, "statics", HA, "--json"], capture_output=True, text=True)
    assert good.returncode == 0, good.stderr
    assert set(json.loads(good.stdout)) == SUMMARY_KEYS | LINE_KEYS
    path = edited(tmp_path, "dimension", 'length = "300 m"', 'length = "300 kg"')
    bad = subprocess.run([SCRIPT, "statics", path], capture_output=True, text=True)
    assert bad.returncode == 2
    assert bad.stdout == ""
    assert bad.stderr.count("\n") == 1 and "Traceback" not in bad.stderr
    assert f"{path}: cable.length" in bad.stderr


def test_console_script_full_demo(tmp_path):
    """The whole demo, as a user runs it: every embedded case (no wall-clock limit: the
    suite runs on loaded, shared machines)."""
    out = tmp_path / "demo"
    done = subprocess.run([SCRIPT, "demo", "--out", out], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert set(summary["statics"]) == set(summary["cases"])
    assert len(list(out.glob("*_statics.png"))) == len(summary["cases"]) >= 9
    assert all("error" not in entry for entry in summary["statics"].values())
    # Every number in the report has its unit in the file's "units" block.
    numeric = numeric_keys({k: v for k, v in summary.items() if k != "units"})
    assert numeric <= set(summary["units"]), numeric - set(summary["units"])
