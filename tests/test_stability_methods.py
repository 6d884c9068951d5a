"""Two independent ways to the same roots: the exact characteristic function (transfer
matrices along the cable, determinant, argument principle, Newton) and a discretised
eigenproblem of the same linear system (Chebyshev collocation of the cable's equations,
joined to the body's, solved as one companion eigenproblem by LAPACK).

They share only the coefficient matrices ``A0, A1, A2`` of the cable and ``B0, B1, B2`` of
the body. The collocation converges spectrally (exponentially in the points per element),
so with 24 points the two agree to the rounding of the eigenproblem, 1e-9 relative.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import cablebody as cb
from cablebody.stability import StabilityProblem, solve_family
from cablebody.stability.discretised import chebyshev, discretised_eigenvalues

EXAMPLES = Path(__file__).parent.parent / "examples"
KITE = EXAMPLES / "delaurier_kite.toml"

CASES = {
    "kite 1.5 ft, 1 segment": (KITE, {}),
    "kite 30 ft, 4 segments": (KITE, {"cable.length": "30 ft", "stability.segments": 4}),
    "kite 30 ft, exact coefficients": (KITE, {"cable.length": "30 ft", "stability.method": "ode"}),
    "balloon 500 m, 3 segments": (EXAMPLES / "tethered_balloon_stability.toml", {}),
}


@pytest.mark.parametrize("name", CASES)
@pytest.mark.parametrize("family", ["longitudinal", "lateral"])
def test_exact_roots_are_eigenvalues_of_the_discretised_problem(name, family):
    path, changes = CASES[name]
    case = cb.load_case(path)
    if changes:
        case = case.replace(changes)
    problem = StabilityProblem.from_case(case)
    roots = solve_family(problem, family, modes=False)
    assert roots.complete and len(roots) > 0
    ode = problem.settings.method == "ode"
    values = discretised_eigenvalues(problem, family, points=24, elements=3 if ode else None)
    # The ODE's own integration is to 1e-8 (linear/ default), the collocation exact.
    tolerance = 1e-6 if ode else 1e-9
    for root in roots:
        nearest = np.min(np.abs(values - root.growth_rate))
        assert nearest < tolerance * abs(root.growth_rate), (root.growth_rate, nearest)


def test_chebyshev_differentiates_polynomials_exactly():
    x, d = chebyshev(8)
    np.testing.assert_allclose(d @ x**5, 5 * x**4, atol=1e-12)


@pytest.mark.parametrize("name", ["kite 1.5 ft, 1 segment", "kite 30 ft, 4 segments"])
def test_eigen_seeded_finder_finds_the_same_roots(name):
    """root_finder = "eigen": the discretised eigenvalues, polished and counted, are the
    roots the argument principle finds (1e-10)."""
    path, changes = CASES[name]
    case = cb.load_case(path).replace(changes) if changes else cb.load_case(path)
    one = cb.stability(case, modes=False)
    two = cb.stability(case.replace({"stability.root_finder": "eigen"}), modes=False)
    for family in ("longitudinal", "lateral"):
        a, b = one.family(family), two.family(family)
        assert b.complete and not b.messages
        np.testing.assert_allclose(
            np.sort_complex(b.growth_rates), np.sort_complex(a.growth_rates), rtol=1e-10
        )
