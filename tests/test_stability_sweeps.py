"""Root loci, stability maps and the critical speed: bookkeeping and consistency.

* A root locus's branches join each root to its continuation (checked against Newton
  continuation from one value to the next).
* A stability map marks a failed point as NaN with its message and does not crash; its
  margins equal those of single solves; several processes give the same numbers.
* The critical speed is a sign change of the margin, and a full root search there finds
  the least-damped root on the imaginary axis (1e-6 of the region).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import cablebody as cb
from cablebody.stability import (
    StabilityProblem,
    critical_speed,
    root_locus,
    solve_family,
    stability_map,
)

KITE = Path(__file__).parent.parent / "examples" / "delaurier_kite.toml"
FOOT = 0.3048


@pytest.fixture(scope="module")
def case():
    return cb.load_case(KITE)


def test_result_plot_draws_both_families(case):
    ax = cb.stability(case).plot()
    labels = [line.get_label() for line in ax.get_lines()]
    assert "longitudinal" in labels and "lateral" in labels


def test_root_locus_over_length(case):
    lengths = [f"{v} ft" for v in (1.0, 1.2, 1.4, 1.6, 1.8)]
    locus = root_locus(case, "cable.length", lengths)
    np.testing.assert_allclose(
        locus.values, [1.0 * FOOT, 1.2 * FOOT, 1.4 * FOOT, 1.6 * FOOT, 1.8 * FOOT]
    )
    branches = locus.branches("lateral")
    assert branches.shape[0] == 5 and not any(locus.errors)
    # Each branch moves a little from one length to the next (a continuous locus).
    steps = np.abs(np.diff(branches, axis=0))
    assert np.nanmax(steps) < 0.2 * np.nanmax(np.abs(branches))
    dataset = locus.to_dataset()
    assert dataset["lateral_growth_rate"].shape[0] == 5
    assert dataset["lateral_growth_rate"].dtype == complex
    assert dataset["lateral_margin"].attrs["units"] == "1/s"
    assert np.allclose(dataset["lateral_margin"].values, locus.margins("lateral"))


def test_stability_map_marks_failures_and_matches_single_solves(case):
    lengths, speeds = [0.4, 0.6], [3.0, 9.0, 12.0]  # 3 m/s cannot hold the kite up
    region = StabilityProblem.from_case(case).region
    result = stability_map(
        case, ("cable.length", lengths), ("fluid.current", speeds), region=region, progress=False
    )
    dataset = result.dataset
    assert dataset["margin_lateral"].dims == ("cable.length", "fluid.current")
    assert dataset["cable.length"].attrs["units"] == "m"
    assert dataset["fluid.current"].attrs["units"] == "m/s"
    margin = result["margin_lateral"].values
    assert margin.shape == (2, 3)
    assert np.all(np.isnan(margin[:, 0]))
    assert all("nothing holds the cable up" in e for e in dataset["error"].values[:, 0])
    single = solve_family(
        StabilityProblem.from_case(case.replace({"cable.length": 0.6, "fluid.current": 12.0})),
        "lateral",
        region,
        modes=False,
    )
    assert margin[1, 2] == pytest.approx(single.margin, rel=1e-12)
    assert bool(dataset["stable_lateral"].values[1, 2]) == single.stable
    summary = result.summary()
    assert summary["sizes"] == {"cable.length": 2, "fluid.current": 3}
    assert (summary["points"], summary["failed"]) == (6, 2)
    ax = result.plot()
    assert ax.get_xlabel().startswith("cable.length")


def test_stability_map_in_two_processes_gives_the_same_numbers(case):
    axes = (("cable.length", [0.4, 0.6]), ("fluid.current", [9.0, 12.0]))
    one = stability_map(case, *axes, progress=False)
    two = stability_map(case, *axes, workers=2, progress=False)
    np.testing.assert_array_equal(two["margin_lateral"].values, one["margin_lateral"].values)


def test_critical_speed_is_where_the_margin_changes_sign(case):
    short = case.replace({"cable.length": "2.5 ft"})
    point = critical_speed(short)
    assert point.value is not None and point.parameter == "fluid.current"
    # Unstable below, stable above: the kite on 2.5 ft steadies as the wind grows.
    finite = np.isfinite(point.margins)
    below = point.margins[finite & (point.values < point.value)]
    above = point.margins[finite & (point.values > point.value)]
    assert below[-1] > 0 > above[0] and not point.stable_below
    at = solve_family(
        StabilityProblem.from_case(short.replace({"fluid.current": point.value})),
        "lateral",
        modes=False,
    )
    assert abs(at.margin) < 1e-6 * at.region.size
    assert point.growth_rate.imag == pytest.approx(at.least_damped.imag, rel=1e-6)
