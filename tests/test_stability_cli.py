"""``cablebody stability``: the table, the JSON the issue specifies, --critical-length,
--plot, --out, and one-line errors with their exit codes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
import xarray as xr
from typer.testing import CliRunner

import cablebody as cb
from cablebody.case import case_from_dict
from cablebody.cli import app

EXAMPLES = Path(__file__).parent.parent / "examples"
KITE = EXAMPLES / "delaurier_kite.toml"
runner = CliRunner()


def test_table_lists_both_families():
    result = runner.invoke(app, ["stability", str(KITE)])
    assert result.exit_code == 0, result.output
    assert "longitudinal: stable" in result.stdout
    assert "lateral: stable" in result.stdout
    assert "lambda b/2U" in result.stdout


def test_json_has_the_issue_keys_and_matches_python():
    result = runner.invoke(app, ["stability", str(KITE), "--json", "--critical-length"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert set(data) == {"longitudinal", "lateral"}
    python = cb.stability(cb.load_case(KITE))
    for family in ("longitudinal", "lateral"):
        roots = data[family]["roots"]
        assert roots and all(
            {"real", "imag", "frequency_hz", "damping_ratio"} <= set(root) for root in roots
        )
        expected = python.family(family)
        assert [r["real"] for r in roots] == pytest.approx([r.real for r in expected], rel=1e-9)
        assert {"critical_length", "critical_frequency_hz"} <= set(data[family])
    lateral = data["lateral"]
    assert lateral["critical_length"] == pytest.approx(1.88 * 0.3048, rel=0.01)
    assert lateral["critical_frequency_hz"] > 0
    assert data["longitudinal"]["critical_length"] is None


def test_plot_and_out(tmp_path):
    out = tmp_path / "roots.nc"
    result = runner.invoke(
        app, ["stability", str(KITE), "--plot", str(tmp_path / "plots"), "--out", str(out)]
    )
    assert result.exit_code == 0, result.output
    names = {p.name for p in (tmp_path / "plots").iterdir()}
    for family in ("longitudinal", "lateral"):
        assert f"{KITE.stem}_{family}_roots.png" in names  # prefixed with the case's name
        assert f"{KITE.stem}_{family}_real_part_against_length.png" in names
    dataset = xr.open_dataset(out, engine="scipy")
    assert dataset["lateral_growth_rate"].attrs["units"] == "1/s"
    case = case_from_dict(json.loads(dataset.attrs["case"]))
    assert case.cable.length == pytest.approx(1.5 * 0.3048)


@pytest.mark.parametrize(
    ("example", "code", "message"),
    [
        ("kite_tethered.toml", 2, "inertia"),
        ("chain_catenary.toml", 2, "towed ([tow]) or tethered"),
    ],
)
def test_cases_the_analysis_cannot_take_are_one_line_errors(example, code, message):
    result = runner.invoke(app, ["stability", str(EXAMPLES / example)])
    assert result.exit_code == code
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and message in lines[0]


def test_unknown_root_finder_is_a_bad_input(tmp_path):
    path = tmp_path / "kite.toml"
    path.write_text(KITE.read_text().replace("[stability]", '[stability]\nroot_finder = "magic"'))
    result = runner.invoke(app, ["stability", str(path)])
    assert result.exit_code == 2
    assert "expected one of 'argument', 'eigen'" in result.stderr


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ('region = { real = ["5 1/s", "-5 1/s"], imag = [0, 10] }', "real[0] < real[1]"),
        ('region = { real = ["-5 m", "5 1/s"], imag = [0, 10] }', "rate"),
        ("segments = 0", "segments"),
    ],
)
def test_stability_settings_are_checked(tmp_path, text, message):
    path = tmp_path / "kite.toml"
    path.write_text(KITE.read_text().replace("[stability]", f"[stability]\n{text}"))
    result = runner.invoke(app, ["stability", str(path)])
    assert result.exit_code == 2
    assert message in result.stderr


def test_region_with_units_is_used():
    case = cb.load_case(KITE).replace(
        {"stability.region": {"real": ["-1 1/s", "1 1/s"], "imag": ["-0.1 rad/s", "1.5 Hz"]}}
    )
    result = cb.stability(case)
    assert result.lateral.region.imag[1] == pytest.approx(2 * 3.141592653589793 * 1.5)
    assert all(-1 <= r.real <= 1 for r in result.lateral)
