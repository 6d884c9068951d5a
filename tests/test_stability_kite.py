"""DeLaurier's kite (NASA CR-2021 chapter 4): units, and the findings of his comparison.

The reconstruction (examples/delaurier_kite.toml, docs/theory/stability.md section 8)
takes the clear data of shared/reference/delaurier_kite.toml, his equilibrium relations
(eqs 4.1-4.3), a mass and the derivatives the scan lost. Each (U, R_a) of his lateral test
matrix uses his clear mean cable angle, and T0_hat and theta_0 from the legible column of
his equilibrium table. What is checked are his findings ([results] findings), not numbers
we chose:

* a lateral critical length within the range of his theory and tunnel tests, the system
  stable below it;
* L_cr growing as the attachment point moves towards the mass centre (his R_a trend) and
  with the speed; lambda_j = lambda b/(2U) at L_cr decreasing with the speed;
* at L = 100 ft laterally unstable with a low lateral frequency;
* the longitudinal frequency sigma_j about 0.45 with no definite trend in U and R_a.
"""

from __future__ import annotations

import math
import re
import tomllib
from pathlib import Path

import numpy as np
import pytest

import cablebody as cb
from cablebody.case import case_from_dict
from cablebody.stability import critical_length, stability
from cablebody.units import to_si

KITE = Path(__file__).parent.parent / "examples" / "delaurier_kite.toml"
FOOT = 0.3048
RHO, AREA, G, MASS = 0.002377, 3.454, 32.174, 0.020  # slug/ft^3, ft^2, ft/s^2, slug

#: Mean cable angle (rad), CR-2021 section 4.3 (clear table), by U (ft/s) and R_a (ft).
ALPHA_BAR = {
    30: {1.24: 1.351, 1.09: 1.406, 0.948: 1.422},
    28: {1.24: 1.358, 1.09: 1.408, 0.948: 1.412},
    25: {1.24: 1.364, 1.09: 1.405, 0.948: 1.380},
}
#: T0_hat and theta_0 (rad) by R_a: the legible column of his equilibrium table.
T_HAT = {1.24: 0.407, 1.09: 0.564, 0.948: 0.903}
THETA0 = {1.24: -0.523, 1.09: -0.579, 0.948: -0.592}


def kite(speed: float, attachment: float, length: float) -> cb.Case:
    """The kite at ``speed`` ft/s, ``attachment`` ft, on ``length`` ft of cable."""
    data = tomllib.loads(KITE.read_text())
    alpha, t_hat = ALPHA_BAR[speed][attachment], T_HAT[attachment]
    dynamic = 0.5 * RHO * speed**2
    c_d = t_hat * math.cos(alpha)  # CR-2021 eq. 4.3
    c_l = t_hat * math.sin(alpha) + MASS * G / (dynamic * AREA)  # eq. 4.2
    data["fluid"]["current"] = f"{speed} ft/s"
    data["cable"]["length"] = f"{length} ft"
    data["body"].update(drag_coefficient=c_d, lift_coefficient=c_l)
    body = data["body"]
    body.update(attachment=f"{attachment} ft", axis_angle=-THETA0[attachment])
    body["derivatives"].update(C_X_u=-2 * c_d, C_Z_u=-2 * c_l, C_Z_alpha=-4.12 - c_d)
    return case_from_dict(data)


def test_the_example_is_the_representative_case():
    """examples/delaurier_kite.toml is kite(30, 1.09, 1.5) up to the rounding of its
    coefficients (1e-4), and its statics has DeLaurier's cable angle 1.406 rad."""
    example, built = cb.load_case(KITE), kite(30, 1.09, 1.5)
    assert example.body.lift_coefficient == pytest.approx(built.body.lift_coefficient, abs=1e-4)
    assert cb.statics(example).top_angle == pytest.approx(1.406, abs=2e-3)


def _si_numbers(node):
    """Every quantity string of a parsed TOML replaced by its SI number (pint)."""
    if isinstance(node, dict):
        return {key: _si_numbers(value) for key, value in node.items()}
    if isinstance(node, list):
        return [_si_numbers(value) for value in node]
    if isinstance(node, str) and re.match(r"^-?[0-9.]+(e-?[0-9]+)?\s+\S", node):
        quantity = node.split(maxsplit=1)[1]
        for dimension in ("length", "speed", "density", "mass", "mass_per_length", "area",
                          "moment_of_inertia", "angle"):  # fmt: skip
            try:
                return to_si(node, dimension)
            except ValueError:
                continue
        raise AssertionError(f"no dimension for {quantity!r}")
    return node


def test_feet_and_slugs_give_the_same_dimensional_roots_as_si():
    """The kite entered in ft/slug and in SI: the same roots (1/s) to 1e-10."""
    data = tomllib.loads(KITE.read_text())
    imperial = case_from_dict(data)
    metric = case_from_dict(_si_numbers(data))
    assert metric.cable.length == pytest.approx(1.5 * FOOT, rel=1e-15)
    one, two = stability(imperial, modes=False), stability(metric, modes=False)
    for family in ("longitudinal", "lateral"):
        a, b = one.family(family).growth_rates, two.family(family).growth_rates
        assert len(a) == len(b) > 0
        np.testing.assert_allclose(b, a, rtol=1e-10)


@pytest.fixture(scope="module")
def critical_lengths():
    """L_cr (ft) and lambda_j at L_cr for DeLaurier's lateral test matrix."""
    out = {}
    for speed in (25, 28, 30):
        for attachment in (1.24, 1.09, 0.948):
            point = critical_length(
                kite(speed, attachment, 2.0), bounds=(0.3 * FOOT, 8 * FOOT), points=10
            )
            out[speed, attachment] = point
    return out


def test_lateral_critical_length_in_the_range_of_his_tests(critical_lengths):
    """His theory gives 1.30 to 2.58 ft, his tunnel tests up to 80 % more (to 4.5 ft):
    ours are within 1.0 to 4.5 ft, and the system is stable below them."""
    for key, point in critical_lengths.items():
        assert point.value is not None, key
        assert 1.0 < point.value / FOOT < 4.5, (key, point.value / FOOT)
        assert point.stable_below, key


def test_critical_length_grows_as_the_attachment_nears_the_mass_centre(critical_lengths):
    """DeLaurier at U = 25 ft/s: 1.30, 1.82, 2.28 ft for R_a = 1.24, 1.09, 0.948 ft."""
    for speed in (25, 28, 30):
        lengths = [critical_lengths[speed, a].value for a in (1.24, 1.09, 0.948)]
        assert lengths[0] < lengths[1] < lengths[2], (speed, lengths)


def test_trends_with_speed(critical_lengths):
    """L_cr grows with U (his 1.30-2.28 ft at 25 ft/s against 2.38-2.58 ft at 28-30 ft/s);
    lambda_j at L_cr falls with U ("both theory and experiment show lambda_j decreasing
    with U"; his trend in R_a is inconclusive, so only R_a = 1.24 and 1.09 are checked)."""
    for attachment in (1.24, 1.09, 0.948):
        lengths = [critical_lengths[u, attachment].value for u in (25, 28, 30)]
        assert lengths[0] < lengths[2], (attachment, lengths)
    for attachment in (1.24, 1.09):
        frequencies = [critical_lengths[u, attachment].lambda_hat.imag for u in (25, 28, 30)]
        assert frequencies[0] > frequencies[1] > frequencies[2], (attachment, frequencies)
        assert 0.25 < frequencies[-1] < 0.5  # his lambda_j: 0.27 to 0.40


def test_unstable_at_100_ft_with_a_low_lateral_frequency(critical_lengths):
    result = stability(kite(30, 1.09, 100.0), modes=False)
    unstable = [r for r in result.lateral if r.real > 0]
    assert unstable and result.lateral.complete
    slowest = max(unstable, key=lambda r: r.real)
    at_critical = critical_lengths[30, 1.09].lambda_hat.imag
    assert slowest.lambda_hat.imag < 0.5 * at_critical


def test_longitudinal_frequency_as_his():
    """His sigma_j for (U, R_a, L) = (25 and 28 ft/s) x ((1.09, 2.35), (1.24, 1.76) ft):
    0.435 to 0.472, no definite variation with U and R_a; ours within 0.42-0.48 and
    spread less than 0.02."""
    sigmas = []
    for speed in (25, 28):
        for attachment, length in ((1.09, 2.35), (1.24, 1.76)):
            result = stability(kite(speed, attachment, length), modes=False)
            oscillatory = [r for r in result.longitudinal if r.imag > 0]
            sigmas.append(max(oscillatory, key=lambda r: r.real).lambda_hat.imag)
    sigmas = np.array(sigmas)
    assert np.all((sigmas > 0.42) & (sigmas < 0.48)), sigmas
    assert np.ptp(sigmas) < 0.02
