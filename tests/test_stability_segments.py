"""DeLaurier's segmented cable (TN 68): exact for identical segments, second order otherwise.

* One segment cut into n identical segments is the same constant-coefficient problem, so
  the roots agree to 1e-10 (the transfer of a segment is exact, ``expm``).
* A curved cable with varying tension (the kite on 100 ft of line, where the drag bows it)
  converges as the number of segments grows: each doubling divides the error by about 4
  (second order, TN 68's piecewise-constant coefficients), towards the roots of the
  variable-coefficient ODE integrated to 1e-10.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import cablebody as cb
from cablebody.linear import SegmentTransfer
from cablebody.stability import StabilityProblem, solve_family
from cablebody.stability.characteristic import CharacteristicFunction
from cablebody.stability.problem import refined
from cablebody.stability.roots import ArgumentPrinciple
from cablebody.stability.solver import polish

KITE = Path(__file__).parent.parent / "examples" / "delaurier_kite.toml"


@pytest.fixture(scope="module")
def long_kite():
    return cb.load_case(KITE).replace({"cable.length": "30 ft", "stability.segments": 1})


def _function(problem, family, stations):
    plane = "in-plane" if family == "longitudinal" else "lateral"
    equilibrium, at = problem.cable.equilibrium, problem.body.end

    transfer = SegmentTransfer(equilibrium=equilibrium, stations=stations)

    def cable_end(lam):
        return transfer.end_response(lam, at=at, plane=plane)

    return CharacteristicFunction.build(
        problem.body.family(family), cable_end, reference=problem.reference_rate
    )


@pytest.mark.parametrize("family", ["longitudinal", "lateral"])
@pytest.mark.parametrize("pieces", [2, 5, 16])
def test_identical_segments_give_the_same_roots(long_kite, family, pieces):
    problem = StabilityProblem.from_case(long_kite)
    one = problem.cable.segments(1)
    region = problem.region
    finder = ArgumentPrinciple()
    single = finder.find(_function(problem, family, one).log_value, region)
    split = finder.find(_function(problem, family, refined(one, pieces)).log_value, region)
    a = np.array([r.value for r in single.roots])
    b = np.array([r.value for r in split.roots])
    assert single.complete and split.complete and len(a) == len(b) > 0
    order_a, order_b = np.lexsort((a.imag, a.real)), np.lexsort((b.imag, b.real))
    np.testing.assert_allclose(b[order_b], a[order_a], rtol=1e-10)


def test_curved_cable_converges_at_second_order():
    """Least-damped lateral root of the kite on 100 ft (cable bowed by its drag)."""
    base = cb.load_case(KITE).replace({"cable.length": "100 ft"})
    reference_problem = StabilityProblem.from_case(base.replace({"stability.method": "ode"}))
    start = solve_family(StabilityProblem.from_case(base), "lateral", modes=False)
    guess = start.least_damped.growth_rate
    scale = start.region.size
    exact, ok, _ = polish(reference_problem, "lateral", [guess], scale)
    assert ok[0]
    errors = []
    for n in (2, 4, 8, 16, 32):
        problem = StabilityProblem.from_case(base.replace({"stability.segments": n}))
        root, ok, _ = polish(problem, "lateral", [exact[0]], scale)
        assert ok[0]
        errors.append(abs(root[0] - exact[0]) / abs(exact[0]))
    errors = np.array(errors)
    order = np.log2(errors[:-1] / errors[1:])
    # Second order once the segments resolve the bow (the first halving is pre-asymptotic).
    assert np.all(np.abs(order[1:] - 2.0) < 0.3), (errors, order)
    assert errors[-1] < 1e-3
