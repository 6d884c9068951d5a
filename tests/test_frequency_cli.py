"""``cablebody frequency CASE.toml``: JSON schema of issue 5, files, one-line errors."""

from __future__ import annotations

import json

import numpy as np
import pytest
import xarray as xr
from typer.testing import CliRunner

import cablebody as cb
from cablebody.cli import app

from conftest import EXAMPLES

runner = CliRunner()
KEYS = ("dX_dxdot", "dX_dzdot", "dZ_dxdot", "dZ_dzdot")


@pytest.fixture(scope="module")
def buoy_json():
    result = runner.invoke(
        app, ["frequency", str(EXAMPLES / "buoy_catenary_mooring.toml"), "--json"]
    )
    assert result.exit_code == 0, result.output
    return json.loads(result.stdout)


def test_json_has_the_issue_schema(buoy_json):
    """One entry per frequency with omega and the four derivatives as {real, imag}, plus
    the RAOs with a [buoy]; the numbers are the Python answer's (N s/m)."""
    entries = buoy_json["frequencies"]
    case = cb.load_case(EXAMPLES / "buoy_catenary_mooring.toml")
    assert len(entries) == case.frequency.count
    for entry in entries:
        assert set(KEYS) <= set(entry)
        assert all(set(entry[key]) == {"real", "imag"} for key in KEYS)
        assert set(entry["rao"]) == {"surge", "heave", "pitch"}
    result = cb.frequency(case)
    operators = result.velocity_operators
    got = np.array([[[e[k]["real"] + 1j * e[k]["imag"] for k in KEYS]] for e in entries])
    np.testing.assert_allclose(got.reshape(-1, 2, 2), operators, rtol=1e-12)


def test_json_without_buoy_has_no_rao():
    result = runner.invoke(
        app, ["frequency", str(EXAMPLES / "breslin_nylon_vertical.toml"), "--json"]
    )
    assert result.exit_code == 0
    entries = json.loads(result.stdout)["frequencies"]
    assert "rao" not in entries[0]
    assert entries[0]["omega"] == pytest.approx(0.01)


def test_out_and_plot(tmp_path):
    out, plots = tmp_path / "fr.nc", tmp_path / "figures"
    result = runner.invoke(
        app,
        [
            "frequency",
            str(EXAMPLES / "buoy_catenary_mooring.toml"),
            "--out",
            str(out),
            "--plot",
            str(plots),
        ],
    )
    assert result.exit_code == 0, result.output
    assert "natural frequencies" in result.stdout
    with xr.open_dataset(out, engine="scipy") as dataset:
        assert dataset["force_velocity"].attrs["units"] == "N s/m"
        assert dataset.sizes["omega"] == 120
    assert {p.name for p in plots.iterdir()} == {  # prefixed with the case's name
        "buoy_catenary_mooring_force_operators.png",
        "buoy_catenary_mooring_spring_rates.png",
        "buoy_catenary_mooring_raos.png",
    }


@pytest.mark.parametrize(
    ("changes", "message"),
    [
        ({"frequency": {"values": ["3 kg"]}}, "frequency.values"),
        ({"frequency": {"count": 10}}, "range"),
        ({"frequency": {"values": [0.5], "drag": "quadratic"}}, "frequency.drag"),
    ],
)
def test_bad_input_is_one_line_and_exit_2(tmp_path, changes, message):
    text = (EXAMPLES / "breslin_nylon_vertical.toml").read_text()
    text = text.split("[frequency]")[0]
    section = changes["frequency"]
    lines = ["[frequency]"] + [f"{key} = {json.dumps(value)}" for key, value in section.items()]
    path = tmp_path / "bad.toml"
    path.write_text(text + "\n".join(lines) + "\n")
    result = runner.invoke(app, ["frequency", str(path)])
    assert result.exit_code == 2
    assert message in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_no_frequencies_is_exit_2():
    result = runner.invoke(app, ["frequency", str(EXAMPLES / "chain_catenary.toml")])
    assert result.exit_code == 2
    assert "frequencies" in result.stderr


def test_a_case_without_frequency_section_names_the_file_not_the_api():
    """The review's reproducer: the message named no file and spoke of the API's omega=."""
    path = EXAMPLES / "hopland_HA_0.566.toml"
    result = runner.invoke(app, ["frequency", str(path)])
    assert result.exit_code == 2
    (line,) = result.stderr.splitlines()
    assert line.startswith(f"error: {path}: frequency: ") and "[frequency]" in line
    assert "omega" not in line and "Traceback" not in result.output
