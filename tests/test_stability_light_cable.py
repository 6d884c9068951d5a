"""The light-cable model (Glauert, Bryant) is the light, short-cable limit of DeLaurier's.

Scaling the kite's cable mass and diameter by ``eps`` (so its inertia, weight and drag all
vanish with ``eps``) makes the cable's end response tend to the massless string's
``T / L`` across it: the full model's roots converge to the polynomial roots of the
light-cable model, the error falling in proportion to ``eps`` (first order: the cable's
mass and drag enter linearly). Reference: the light-cable polynomial, solved as a
companion eigenproblem (independent of the root finder).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import cablebody as cb
from cablebody.stability import StabilityProblem, solve_family

KITE = Path(__file__).parent.parent / "examples" / "delaurier_kite.toml"


def _scaled(eps: float):
    case = cb.load_case(KITE)
    cable = case.cable
    return case.replace(
        {
            "cable.mass_per_length": cable.mass_per_length * eps,
            "cable.diameter": cable.diameter * eps,
        }
    )


def _max_error(eps: float, family: str) -> float:
    problem = StabilityProblem.from_case(_scaled(eps))
    light = problem.light_cable(family).polynomial_roots()
    light = light[problem.region.contains(light) & (light.imag >= 0)]
    full = solve_family(problem, family, modes=False).growth_rates
    assert len(full) == len(light) > 0
    return max(np.min(np.abs(full - z)) / abs(z) for z in light)


@pytest.mark.parametrize("family", ["longitudinal", "lateral"])
def test_full_model_converges_to_the_light_cable_polynomial(family):
    errors = np.array([_max_error(eps, family) for eps in (1e-1, 1e-2, 1e-3)])
    # First order in eps: each decade divides the error by ~10 (8 to 12 allowed).
    ratios = errors[:-1] / errors[1:]
    assert np.all((ratios > 8) & (ratios < 12)), errors
    assert errors[-1] < 1e-4


def test_light_cable_model_from_the_case_file():
    """``[stability] model = "light-cable"``: the polynomial's roots, each pair once."""
    case = cb.load_case(KITE).replace({"stability.model": "light-cable"})
    result = cb.stability(case)
    problem = StabilityProblem.from_case(case)
    for family in ("longitudinal", "lateral"):
        expected = problem.light_cable(family).polynomial_roots()
        expected = expected[problem.region.contains(expected) & (expected.imag >= -1e-12)]
        got = result.family(family).growth_rates
        assert result.family(family).model == "light-cable"
        np.testing.assert_allclose(
            np.sort_complex(got), np.sort_complex(expected.real + 1j * np.abs(expected.imag)),
            rtol=1e-12,
        )  # fmt: skip
    assert result.segments == 0
