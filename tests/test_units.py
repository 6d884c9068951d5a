"""Unit strings: the memoised factors give pint's own answers, and errors are unchanged.

``cablebody.units`` converts ``"<number> <unit>"`` as ``number * factor`` with the factor
taken from pint once and kept in a cache file; anything else goes to pint whole. The
reference here is pint itself, asked for the whole string.
"""

from __future__ import annotations

import json
import math

import pytest

from cablebody import units
from cablebody.units import UnitError, to_si

STRINGS = [
    ("300 m", "length"),
    ("33.2 mm", "length"),
    ("1.09 ft", "length"),
    ("-5 m", "length"),
    (".5 m", "length"),
    ("1e3 km", "length"),
    ("2 µm", "length"),
    ("12 inch", "length"),
    ("2.4 knot", "speed"),
    ("0.566 m/s", "speed"),
    ("3 ft/s", "speed"),
    ("1025 kg/m^3", "density"),
    ("1.94 slug/ft**3", "density"),
    ("9.81 m/s^2", "acceleration"),
    ("32.2 ft/s**2", "acceleration"),
    ("10 deg", "angle"),
    ("0.3", "angle"),
    ("1 turn", "angle"),
    ("2.5 kg*m^2", "moment_of_inertia"),
    ("1e-6 m**2/s", "kinematic_viscosity"),
    ("17.76 N/m", "force_per_length"),
    ("1.2 lbf/ft", "force_per_length"),
    ("1 min", "time"),
    ("2 h", "time"),
    ("0.5", "dimensionless"),
    ("3 m + 2 ft", "length"),
    ("3 s^-1 * s * m", "length"),
    ("1500 N", "force"),
    ("120 kg", "mass"),
]


def pint_value(text: str, dimension: str) -> float:
    quantity = units.registry().Quantity(text)
    unit = units.DIMENSIONS[dimension][0]
    if dimension == "angle" and quantity.dimensionless:
        return float(quantity.to("radian").magnitude)
    return float(quantity.to(unit or "dimensionless").magnitude)


@pytest.mark.parametrize(("text", "dimension"), STRINGS)
def test_memoised_factor_is_pints_answer(text, dimension):
    """To 4 ulp: number * factor(1 unit) and pint's conversion of the whole string round
    differently in the last bits only."""
    assert to_si(text, dimension) == pytest.approx(pint_value(text, dimension), rel=1e-15, abs=0.0)


@pytest.mark.parametrize(
    ("text", "dimension", "why"),
    [
        ("300 kg", "length", r"dimension \[mass\]"),
        ("300 qq", "length", "not a quantity"),
        ("abc", "length", "not a quantity"),
        ("1e999 m", "length", "not finite"),
        ("10 m/s", "angle", "dimension"),
    ],
)
def test_errors_name_the_users_string(text, dimension, why):
    with pytest.raises(UnitError, match=why) as caught:
        to_si(text, dimension)
    assert repr(text) in str(caught.value)


def test_cache_file_is_reused_and_tied_to_pint(tmp_path, monkeypatch):
    monkeypatch.setenv("CABLEBODY_CACHE_DIR", str(tmp_path))
    units._factors.cache_clear()
    to_si("7 mile", "length")
    stored = json.loads((tmp_path / "unit-factors.json").read_text())
    assert stored["pint"] == units._pint_stamp()
    assert math.isclose(stored["factors"]["length|mile"], 1609.344, rel_tol=1e-12)
    # Another pint: the stored factors are not used.
    stored["pint"] = "another pint"
    stored["factors"]["length|mile"] = 1.0
    (tmp_path / "unit-factors.json").write_text(json.dumps(stored))
    units._factors.cache_clear()
    assert math.isclose(to_si("7 mile", "length"), 7 * 1609.344, rel_tol=1e-12)
    units._factors.cache_clear()


def test_an_unwritable_cache_is_not_an_error(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("CABLEBODY_CACHE_DIR", str(blocker / "below"))
    units._factors.cache_clear()
    assert to_si("2 yard", "length") == pytest.approx(1.8288, rel=1e-12)
    monkeypatch.setenv("CABLEBODY_CACHE_DIR", "")
    units._factors.cache_clear()
    assert to_si("3 yard", "length") == pytest.approx(2.7432, rel=1e-12)
    units._factors.cache_clear()
