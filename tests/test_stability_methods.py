"""Two independent ways to the same roots: the exact characteristic function (transfer
matrices along the cable, determinant, argument principle, Newton) and a discretised
eigenproblem of the same linear system (Chebyshev collocation of the cable's equations,
joined to the body's, solved as one companion eigenproblem by LAPACK).

They share only the coefficient matrices ``A0, A1, A2`` of the cable and ``B0, B1, B2`` of
the body. The collocation converges spectrally (exponentially in the points per element),
so with 24 points the two agree to the rounding of the eigenproblem, 1e-9 relative.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from typing import ClassVar

import numpy as np
import pytest

import cablebody as cb
from cablebody.stability import StabilityProblem, solve_family
from cablebody.stability.characteristic import CharacteristicModel
from cablebody.stability.discretised import chebyshev, discretised_eigenvalues
from cablebody.stability.roots import ROOT_FINDERS, ArgumentPrinciple, RootFinder

EXAMPLES = Path(__file__).parent.parent / "examples"
KITE = EXAMPLES / "delaurier_kite.toml"

CASES = {
    "kite 1.5 ft, 1 segment": (KITE, {}),
    "kite 30 ft, 4 segments": (KITE, {"cable.length": "30 ft", "stability.segments": 4}),
    "kite 30 ft, exact coefficients": (KITE, {"cable.length": "30 ft", "stability.method": "ode"}),
    "kite 30 ft, Magnus": (KITE, {"cable.length": "30 ft", "stability.method": "magnus"}),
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
    ode = problem.settings.method != "segments"  # the exact coefficients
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


# --------------------------------------------------------------------------- the contracts
class _Recording(RootFinder):
    """A finder known to the solver only by its contract: it records the seeds it is
    given and searches as the argument principle does."""

    name = "recording"
    received: ClassVar[list] = []

    def _search(self, function, region, seeds):
        type(self).received.append(seeds)
        return ArgumentPrinciple(self.tolerance, self.margin).roots_inside(function, region)


@pytest.mark.parametrize("needs_seeds", [True, False])
def test_any_finder_that_needs_seeds_gets_the_problems(monkeypatch, needs_seeds):
    """The solver gives seeds by the finder's ``needs_seeds``, not by its name or type:
    the problem's own (identical arrays) when it asks, None when it does not; the roots
    are the argument principle's (the same search: identical values)."""
    finder = type("Custom", (_Recording,), {"needs_seeds": needs_seeds, "received": []})
    monkeypatch.setitem(ROOT_FINDERS, "recording", finder)
    case = cb.load_case(KITE)
    problem = StabilityProblem.from_case(case.replace({"stability.root_finder": "recording"}))
    found = solve_family(problem, "lateral", modes=False)
    (seeds,) = finder.received
    if needs_seeds:
        np.testing.assert_array_equal(seeds, problem.seeds("lateral"))
    else:
        assert seeds is None
    default = solve_family(StabilityProblem.from_case(case), "lateral", modes=False)
    np.testing.assert_array_equal(found.growth_rates, default.growth_rates)


@pytest.mark.parametrize("model", ["cable", "light-cable"])
@pytest.mark.parametrize("family", ["longitudinal", "lateral"])
def test_both_models_are_characteristic_models(model, family):
    """DeLaurier's function and the light-cable polynomial both give what the solver
    needs; only the polynomial gives all its roots at once (and no finder is called:
    no evaluations)."""
    case = cb.load_case(KITE).replace({"stability.model": model})
    problem = StabilityProblem.from_case(case)
    function = problem.model(family)
    assert isinstance(function, CharacteristicModel) and function.family == family
    assert (function.all_roots() is None) == (model == "cable")
    roots = solve_family(problem, family, modes=False)
    assert (roots.evaluations == 0) == (model == "light-cable")


@pytest.mark.parametrize("carried", [True, False], ids=["carried", "rebuilt"])
def test_result_gives_its_characteristic_function(carried):
    """``result.characteristic(family)`` is the function whose roots the result lists:
    the same values as one built afresh from the case and its equilibrium (identical),
    whether the result carries its problem or rebuilds it; it vanishes at the roots
    (``|F|`` there below 1e-6 of ``|F|`` at 1e-3 of the region's size away: the roots are
    good to 1e-12 of it, so the ratio is ~1e-9)."""
    result = cb.stability(cb.load_case(KITE), modes=False)
    assert result.problem is not None
    if not carried:
        result = dataclasses.replace(result, problem=None)
    fresh = StabilityProblem.from_case(result.case, result.equilibrium)
    for family in ("longitudinal", "lateral"):
        function = result.characteristic(family)
        z = np.array([0.3 + 2.0j, -1.0 + 0.5j, 4.0j])
        np.testing.assert_array_equal(function.log_value(z), fresh.model(family).log_value(z))
        roots = result.family(family).growth_rates
        near = roots + 1e-3 * result.family(family).region.size
        ratio = function.log_value(roots).real - function.log_value(near).real
        assert np.all(ratio < np.log(1e-6))
