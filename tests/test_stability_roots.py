"""The complex root finders on functions whose roots are known exactly.

Each function is given by its logarithm, as the stability analysis gives the
characteristic function: ``log F = sum log(z - r_k) + g(z)`` with ``g`` entire, so ``F`` has
exactly the roots ``r_k``. The tolerances are those the finder promises: roots to 1e-10 of
the region's size (Newton converges quadratically; the limit is rounding), multiplicities
exact, and a root 1e-9 inside the edge found while one 1e-9 outside is not.
"""

from __future__ import annotations

import numpy as np
import pytest

from cablebody.stability.roots import (
    ROOT_FINDERS,
    ArgumentPrinciple,
    EigenSeeded,
    Region,
    newton,
)

REGION = Region((-4.0, 4.0), (-4.0, 4.0))


def log_function(roots, extra=lambda z: 0.3 * z + 0.05 * z * z):
    roots = np.asarray(roots, complex)

    def f(z):
        z = np.asarray(z, complex)
        with np.errstate(divide="ignore"):
            return np.sum(np.log(z[:, None] - roots[None, :]), axis=1) + extra(z)

    return f


def _expected(roots, region=REGION):
    roots = np.asarray(roots, complex)
    return roots[region.contains(roots)]


CASES = {
    "four simple": [1 + 1j, -2 + 0.5j, 0.3 - 2j, 3.9 + 3.9j],
    "conjugate pairs": [-0.1 + 2j, -0.1 - 2j, 0.5 + 0.1j, 0.5 - 0.1j, -3.0],
    "25 on a circle": list(3 * np.exp(2j * np.pi * (np.arange(25) + 0.1) / 25)),
    "cluster of five": [0.5 + 0.5j + 0.05 * k for k in range(5)],
    "outside only": [5 + 5j, -6.0],
}


@pytest.mark.parametrize("name", CASES)
def test_every_root_found_to_1e_10(name):
    roots = CASES[name]
    found = ArgumentPrinciple().find(log_function(roots), REGION)
    expected = _expected(roots)
    assert found.complete, found.messages
    assert found.count >= len(expected)  # the search contour is slightly larger
    values = np.array([r.value for r in found.roots])
    assert len(values) == len(expected)
    for r in expected:
        assert np.min(np.abs(values - r)) < 1e-10 * REGION.size
    assert all(r.multiplicity == 1 for r in found.roots)


def test_double_root_has_multiplicity_two():
    found = ArgumentPrinciple().find(log_function([1 + 1j, 1 + 1j, -1 - 1j]), REGION)
    assert found.complete
    double = [r for r in found.roots if r.multiplicity == 2]
    assert len(double) == 1
    # Newton with the multiplicity converges quadratically to the double root.
    assert abs(double[0].value - (1 + 1j)) < 1e-8


@pytest.mark.parametrize("separation", [1e-3, 1e-5, 1e-6])
def test_near_coincident_roots_are_not_lost(separation):
    """Two roots closer than 1e-6 of the region: both found, or one of multiplicity 2."""
    roots = [1 + 1j, 1 + 1j + separation, -1.5]
    found = ArgumentPrinciple().find(log_function(roots), REGION)
    assert found.complete
    assert sum(r.multiplicity for r in found.roots) == 3
    near = [r for r in found.roots if abs(r.value - (1 + 1j)) < 10 * separation + 1e-9]
    assert sum(r.multiplicity for r in near) == 2
    if len(near) == 2:  # separated: each to well below the separation
        values = sorted(np.array([r.value for r in near]), key=lambda z: z.real)
        assert abs(values[0] - (1 + 1j)) < 1e-3 * separation
        assert abs(values[1] - (1 + 1j + separation)) < 1e-3 * separation


@pytest.mark.parametrize(
    ("root", "inside"),
    [
        (4.0 - 1e-9 + 2j, True),
        (4.0 + 1e-9 + 2j, False),
        (-1.0 - 4j + 1e-9j, True),
        (0.0 + 4.0j, True),  # on the edge: the region is closed
        (-4.0 - 1e-9 - 3j, False),
    ],
)
def test_roots_at_the_edge(root, inside):
    """The search contour is grown by a margin, so an edge root is not on it."""
    found = ArgumentPrinciple().find(log_function([root, 0.1j]), REGION)
    assert found.complete
    values = np.array([r.value for r in found.roots])
    assert (np.min(np.abs(values - root)) < 1e-9) == inside


def test_transcendental_function_sin():
    """sin(z) has its roots at k pi: three in [-4, 4] along the real axis."""

    def f(z):
        return np.log(np.sin(np.asarray(z, complex)))

    found = ArgumentPrinciple().find(f, Region((-4.0, 4.0), (-1.0, 1.0)))
    values = np.sort(np.array([r.value for r in found.roots]).real)
    assert found.complete
    np.testing.assert_allclose(values, [-np.pi, 0.0, np.pi], atol=1e-12)


def test_function_that_would_overflow_if_exponentiated():
    """|F| ~ exp(800) on the contour: the log form never overflows."""
    found = ArgumentPrinciple().find(log_function([0.5j], extra=lambda z: 800.0 + 0 * z), REGION)
    assert found.complete
    assert abs(found.roots[0].value - 0.5j) < 1e-12


def test_residuals_are_small_and_evaluations_counted():
    found = ArgumentPrinciple().find(log_function(CASES["four simple"]), REGION)
    assert all(r.residual < 1e-8 for r in found.roots)
    assert found.evaluations > 0


def test_newton_converges_quadratically_to_a_simple_root():
    f = log_function([0.7 + 0.2j])
    roots, converged = newton(f, [0.6 + 0.1j], [1], scale=1.0)
    assert converged[0]
    assert abs(roots[0] - (0.7 + 0.2j)) < 1e-13


def test_name_table():
    assert ROOT_FINDERS["argument"] is ArgumentPrinciple
    assert all(name == cls.name for name, cls in ROOT_FINDERS.items())


@pytest.mark.parametrize(
    ("seeds", "fallback"),
    [
        (CASES["four simple"], False),  # every root seeded, within Newton's reach
        (CASES["four simple"][:3], True),  # one short of the count: subdivision
        (None, True),  # no seeds: subdivision
    ],
    ids=["seeded", "one-missing", "none"],
)
def test_eigen_seeded_finds_every_root(seeds, fallback):
    """The seeded finder polishes its seeds and checks their number against the count;
    short of it (or with no seeds) its fallback, an ArgumentPrinciple, searches the
    region. Either way every root is found to 1e-10 of the region's size."""
    roots = CASES["four simple"]
    assert EigenSeeded.needs_seeds and not ArgumentPrinciple.needs_seeds
    start = None if seeds is None else np.asarray(seeds) * (1 + 1e-3)
    found = EigenSeeded().find(log_function(roots), REGION, seeds=start)
    assert found.complete
    assert any("subdivision" in m for m in found.messages) == (fallback and seeds is not None)
    values = np.array([r.value for r in found.roots])
    expected = _expected(roots)
    assert len(values) == len(expected)
    for r in expected:
        assert np.min(np.abs(values - r)) < 1e-10 * REGION.size


@pytest.mark.parametrize(
    ("real", "imag"), [((1.0, 1.0), (0.0, 1.0)), ((0.0, 1.0), (2.0, 1.0)), ((0.0, np.inf), (0, 1))]
)
def test_region_rejects_empty_or_infinite_rectangles(real, imag):
    with pytest.raises(ValueError, match="region"):
        Region(real, imag)


# A tall region like the towed body's (examples/towed_body_stability.toml): roots along
# the real axis and the imaginary axis, and F growing like exp(tau lambda) (tau = 6.5 s,
# a wave's time along a long cable), which turns the argument 27 times along each long
# side. The initial samples of a side are 1.7 apart there, 11 rad of turn: aliased.
TALL = Region((-6.5, 6.5), (-0.3, 26.0))
TALL_ROOTS = [-0.03, -0.5, -1.2 + 0.8j, -2.5, -4.7, -5.8] + [
    -0.4 + 1j * (1.3 + 1.45 * k) for k in range(17)
]


@pytest.mark.parametrize("tau", [0.0, 6.5, -6.5, 6.5j])
def test_a_fast_turning_trend_neither_hides_nor_adds_roots(tau):
    """Every root, to 1e-10 of the region's size, whatever the exponential trend (which
    has no roots of its own, so must neither add nor hide one): the finder takes a
    fitted trend out of the contour before sampling it, and Newton polishes on F."""
    roots = TALL_ROOTS + [r.conjugate() for r in TALL_ROOTS if r.imag > 0]
    found = ArgumentPrinciple().find(log_function(roots, lambda z: tau * z), TALL)
    expected = _expected(roots, TALL)
    assert found.complete, found.messages
    values = np.array([r.value for r in found.roots])
    assert len(values) == len(expected)
    for r in expected:
        assert np.min(np.abs(values - r)) < 1e-10 * TALL.size


def test_sampling_meets_the_rule_near_its_least_cost():
    """Every final interval turns by at most ``max_step``, and the sampling stays near
    the least that the rule allows: on ``log F = 40 i z`` over a unit side (40 rad of
    turn, pi/5 per interval at most: 64 intervals, 128 once every one is checked by
    halving) within a factor 2.5 of it."""
    from cablebody.stability.roots.contour import ContourSampler

    sampler = ContourSampler()

    def f(z):
        return 40j * np.asarray(z, complex)

    points, values = sampler.side(f, 0.0, 1.0, 16, 1.0)
    turns = np.abs(np.diff(values.imag))
    assert np.all(turns <= sampler.max_step)
    assert 128 <= len(points) - 1 <= 2.5 * 128
