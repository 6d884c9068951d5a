"""A line's and a buoy's responses to an irregular sea (issue 12 item 3): ``[waves]`` and
``[rao]`` on ``cb.frequency``, against closed forms and the statics."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import simpson
from typer.testing import CliRunner

import cablebody as cb
from cablebody.cli import app
from cablebody.errors import NotApplicableError

from conftest import EXAMPLES

UNIT_HEAVE = {"frequency": ["0.001 rad/s", "5 rad/s"], "heave": {"amplitude": [1.0, 1.0]}}


def _chain(**replace):
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    return case.replace(replace)


def test_a_unit_heave_rao_gives_the_sea_itself():
    """A fairlead that heaves with the sea surface (RAO 1): its significant amplitude is
    Hs/2 and its Tz the sea's. Pierson-Moskowitz moments in closed form
    (m_n = Hs^2/16 wp^n 1.25^(n/4) Gamma(1 - n/4)), less the tail beyond the grid's 10 wp
    (exactly exp(-1.25/10^4) of m0 and erf(sqrt(1.25)/100) of m2 left out): 1e-4, the
    error of Simpson's rule on 300 geometric points."""
    hs, tp = 2.0, 300.0
    case = _chain(
        waves={"spectrum": "pierson-moskowitz", "hs": f"{hs} m", "tp": f"{tp} s"}, rao=UNIT_HEAVE
    )
    sea = cb.frequency(case).sea
    m0 = hs**2 / 16 * math.exp(-1.25 / 10**4)
    wp = 2 * math.pi / tp
    m2 = hs**2 / 16 * wp**2 * math.sqrt(1.25 * math.pi) * (1 - math.erf(math.sqrt(1.25) / 100))
    heave = sea.statistics["top_heave"]
    assert heave.significant == pytest.approx(2 * math.sqrt(m0), rel=1e-4)
    assert heave.zero_crossing_period == pytest.approx(2 * math.pi * math.sqrt(m0 / m2), rel=1e-4)
    assert heave.most_probable_maximum == pytest.approx(
        math.sqrt(2 * m0 * math.log(10800 / heave.zero_crossing_period)), rel=1e-4
    )
    assert sea.statistics["top_surge"].significant == 0.0


def test_a_long_swell_loads_the_line_with_its_static_stiffness():
    """A 300 s swell lies inside the quasi-static band of the chain: the top tension's
    significant amplitude is |dT/dz| times the fairlead's, with dT/dz from central
    differences of the statics (h = 5 cm: 1e-7). 1 %: the dynamic operator over the sea's
    band differs from the static one by less than that (the 5 % band reaches 0.025 rad/s,
    above the grid's 0.21 rad/s top only through the tail's weight in m0, 1e-4)."""
    case = _chain(
        waves={"spectrum": "pierson-moskowitz", "hs": "2 m", "tp": "300 s"}, rao=UNIT_HEAVE
    )
    sea = cb.frequency(case).sea
    h = 0.05
    tension = [
        cb.statics(_chain(**{"ends.fairlead": ["0 m", f"{-10 + sign * h} m"]})).top_tension
        for sign in (1, -1)
    ]
    stiffness = (tension[0] - tension[1]) / (2 * h)
    expected = abs(stiffness) * sea.statistics["top_heave"].significant
    assert sea.statistics["top_tension"].significant == pytest.approx(expected, rel=0.01)
    assert sea.most_probable_max_tension == pytest.approx(
        cb.statics(case).top_tension + sea.statistics["top_tension"].most_probable_maximum,
        rel=1e-12,
    )


def test_the_buoy_responses_are_its_raos_over_the_sea():
    """A moored buoy in a JONSWAP sea: each response's m0 is the integral of its RAO
    (computed separately on the sea's grid) squared times the spectrum (1e-12: the same
    quadrature), and the summary carries the statistics in SI."""
    case = cb.load_case(EXAMPLES / "buoy_catenary_mooring.toml").replace(
        {
            "frequency.drag": "jacobian",
            "waves": {"spectrum": "jonswap", "hs": "3 m", "tp": "12 s", "points": 80},
        }
    )
    result = cb.frequency(case)
    grid = case.waves.grid(80)
    separate = cb.frequency(case.replace({"waves": None}), omega=grid)
    density = case.waves.density(grid)
    for k, name in enumerate(("surge", "heave", "pitch")):
        m0 = simpson(np.abs(separate.buoy.rao[:, k]) ** 2 * density, x=grid)
        assert result.sea.statistics[name].m0 == pytest.approx(m0, rel=1e-12)
    summary = result.summary()["sea_state"]
    assert summary["responses"]["heave"]["unit"] == "m"
    assert summary["significant_height"] == pytest.approx(3.0, rel=1e-3)
    # the 120 requested frequencies are still the result's own
    assert result.omega.size == 120


def test_waves_without_a_buoy_or_rao_and_a_short_rao_are_refused():
    case = _chain(waves={"spectrum": "pierson-moskowitz", "hs": "2 m", "tp": "10 s"})
    with pytest.raises(NotApplicableError, match=r"needs the \[rao\]"):
        cb.frequency(case)
    short = {"frequency": ["20 s", "8 s"], "heave": {"amplitude": [1.0, 1.0]}}
    with pytest.raises(NotApplicableError, match=r"rao.frequency: the table covers"):
        cb.frequency(case.replace({"rao": short}))
    sway = {**UNIT_HEAVE, "sway": {"amplitude": [0.1, 0.1]}}
    with pytest.raises(NotApplicableError, match=r"rao.sway"):
        cb.frequency(case.replace({"rao": sway}))


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (
            '[waves]\nspectrum = "table"\nomega = [0.5, 1.0]\ndensity = [0, 0]\n',
            "no energy",
        ),
        ('[rao]\nfrequency = ["10 s"]\nheave = { amplitude = [1] }\n', "at least two"),
        (
            '[rao]\nfrequency = ["10 s", "5 s"]\nheave = { amplitude = [1, 1], phase = [0] }\n',
            "phase",
        ),
        ('[rao]\nfrequency = ["10 s", "5 s"]\n', "at least one of surge"),
    ],
)
def test_bad_sea_input_is_one_line_exit_2(tmp_path, extra, message):
    text = (EXAMPLES / "chain_mooring_current.toml").read_text() + "\n" + extra
    path = tmp_path / "sea.toml"
    path.write_text(text)
    result = CliRunner().invoke(app, ["frequency", str(path)])
    assert result.exit_code == 2
    (line,) = result.stderr.strip().splitlines()
    assert message in line and str(path) in line
    assert "Traceback" not in result.output
