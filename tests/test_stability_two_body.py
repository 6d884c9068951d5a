"""Stability of a two-body tow: a depressor part-way along the cable, a towfish at its end.

The depressor is a ``kind = "body"`` attachment, a point mass with its drag and lift law
(docs/theory/linear_cable.md section 5); the towfish is the case's ``[body]`` with its
rigid-body data. Two checks independent of the junction code's answer: as the depressor's
mass and size go to zero the roots converge, at first order, to those of the one-body tow
(DeLaurier's single body, tests/test_stability_*.py); and the roots of the exact
characteristic function are eigenvalues of the discretised eigenproblem, whose elements
are joined at the depressor by the jump conditions instead of by the transfer.
"""

from __future__ import annotations

import numpy as np
import pytest

import cablebody as cb
from cablebody.stability import StabilityProblem, solve_family
from cablebody.stability.discretised import discretised_eigenvalues
from cablebody.stability.solver import polish

from conftest import EXAMPLES

#: The depressor of examples/depressor_towfish.toml, halfway along the towfish's 200 m
#: cable; ``size`` scales its mass, volume and reference area (drag and lift) together.
DEPRESSOR = {"kind": "body", "at": 100.0, "name": "depressor", "mass": 1500.0, "volume": 0.2,
             "drag_coefficient": 0.8, "lift_coefficient": -1.2, "reference_area": 0.8}  # fmt: skip


def _two_body(size: float, segments: int = 16):
    """examples/towed_body_stability.toml with the depressor scaled by ``size`` (0: a body
    of no mass, volume or area), on ``segments`` segments (half on either side of it)."""
    case = cb.load_case(EXAMPLES / "towed_body_stability.toml")
    case = case.replace({"stability.segments": segments})
    data = case.model_dump(exclude_none=True)
    scaled = {key: DEPRESSOR[key] * size for key in ("mass", "volume", "reference_area")}
    depressor = {**DEPRESSOR, **scaled} if size else {"kind": "body", "at": 100.0}
    data["cable"] = {**data["cable"], "attachments": [depressor]}
    return cb.Case.model_validate(data)


@pytest.fixture(scope="module")
def one_body():
    """The towfish alone: its problem and every root of both families in the region."""
    problem = StabilityProblem.from_case(_two_body(1.0).replace({"cable.attachments": []}))
    return problem, {f: solve_family(problem, f, modes=False) for f in ("longitudinal", "lateral")}


@pytest.mark.parametrize("family", ["longitudinal", "lateral"])
def test_a_weightless_dragless_depressor_is_no_depressor(one_body, family):
    """With no mass, volume or area the depressor's jump is the identity (to round-off)
    and the characteristic function is the one-body tow's: 1e-10 (log F, complex)."""
    problem, _ = one_body
    lam = problem.time_scale * np.array([0.3j, -0.2 + 1.1j, 0.05 + 0.4j])
    expected = problem.characteristic(family).log_value(lam)
    found = StabilityProblem.from_case(_two_body(0.0)).characteristic(family).log_value(lam)
    assert np.max(np.abs(found - expected)) < 1e-10


@pytest.mark.parametrize("family", ["longitudinal", "lateral"])
def test_two_body_tow_reduces_to_the_one_body_answer(one_body, family):
    """As the depressor shrinks (mass, volume, area scaled by eps = 1e-3, 1e-4, 1e-5) the
    roots, followed from the one-body roots by Newton's method, converge to them at first
    order: the largest relative change falls tenfold per decade (7 to 13). At 1e-5 the
    body's modes and the slow cable modes (Re > -2 1/s) are within 1e-4 of the one-body
    roots, and all within 1e-2 (the heavily damped cable modes of the cluster near
    -4.5 1/s are close together, hence sensitive)."""
    problem, roots = one_body
    guesses = roots[family].growth_rates
    slow = guesses.real > -2.0
    changes = []
    for size in (1e-3, 1e-4, 1e-5):
        found, converged, _ = polish(
            StabilityProblem.from_case(_two_body(size)), family, guesses, problem.time_scale
        )
        assert np.all(converged)
        changes.append(np.abs(found - guesses) / np.abs(guesses))
    largest = np.array([np.max(change) for change in changes])
    ratios = largest[:-1] / largest[1:]
    assert np.all((7 < ratios) & (ratios < 13)), largest
    assert np.max(changes[-1][slow]) < 1e-4 and largest[-1] < 1e-2


#: Segments, and Chebyshev intervals per segment, at which the collocation has converged
#: below 1e-8 for every root in the region (measured 2e-9 and 1e-9; it converges
#: spectrally, and the short lateral waves of the cable modes near 25 rad/s need more).
COLLOCATION = {"longitudinal": (4, 32), "lateral": (8, 24)}


@pytest.mark.parametrize("family", ["longitudinal", "lateral"])
def test_two_body_roots_are_eigenvalues_of_the_discretised_problem(family):
    """The full-size depressor: every root the argument principle finds is an eigenvalue
    of the collocated cable-body system joined at the depressor by its jump, to 1e-8."""
    segments, points = COLLOCATION[family]
    problem = StabilityProblem.from_case(_two_body(1.0, segments))
    roots = solve_family(problem, family, modes=False)
    assert roots.complete and len(roots) > 0
    values = discretised_eigenvalues(problem, family, points=points)
    for root in roots:
        nearest = np.min(np.abs(values - root.growth_rate))
        assert nearest < 1e-8 * abs(root.growth_rate), (root.growth_rate, nearest)


def test_a_two_body_tow_in_the_light_cable_model_is_refused():
    """The light-cable model (a weightless straight line) has no place for a depressor."""
    case = _two_body(1.0).replace({"stability.model": "light-cable"})
    with pytest.raises(cb.errors.NotApplicableError, match="light-cable model has no place"):
        cb.stability(case)
