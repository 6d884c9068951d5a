"""Every example case still solves when its inputs move a little (issue 9).

A solvable line must not fail because its ends moved by a millimetre: the two-point
solver once refused ``chain_mooring_current`` with the fairlead 1 mm towards the anchor,
because scipy's hybr stopped "not making progress" (status 5) at a residual of 3.6e-12,
already inside the tolerance. Here every example's end points (two-point), tow speed
(towed) and current (all) are perturbed by up to 1e-3 relative (1e-3 m or m/s where the
value is 0), and the statics must return an equilibrium that meets the moved ends, checked
from the returned shape and a force balance re-integrated along it (conftest), not from
the solver's own residual.
"""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

import cablebody as cb
from cablebody.case import xyz
from cablebody.environment import CurrentProfile, UniformCurrent
from test_line_statics_3d import assert_balanced

from conftest import CASE_FILES, EXAMPLES, load_scale, net_force_on_cable

EXAMPLE_FILES = CASE_FILES
SMALL = st.floats(-1e-3, 1e-3, allow_nan=False)
PERTURBED = settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def _moved(value: float, fraction: float) -> float:
    """``value`` moved by ``fraction`` of itself (of 1, in SI, when it is 0)."""
    return value + fraction * (abs(value) if value != 0 else 1.0)


def _moved_speed(value: float, fraction: float) -> float:
    """A speed magnitude (a tow's, a current's with a heading) moved as :func:`_moved`,
    kept non-negative: a ship at rest (an ROV under a heaving ship) moves at |fraction|."""
    return abs(_moved(value, fraction))


def perturbed(case: cb.Case, ends: tuple[float, ...], speed: float) -> dict:
    """The dotted-path changes that move the case's ends, tow speed and current."""
    changes: dict = {}
    if case.ends is not None:
        anchor, fairlead = case.ends.anchor, case.ends.fairlead
        n = len(anchor)  # [x, z] or [x, y, z]: x and z move, y stays
        a, f = list(anchor), list(fairlead)
        a[0], a[-1] = _moved(anchor[0], ends[0]), _moved(anchor[-1], ends[1])
        f[0], f[-1] = _moved(fairlead[0], ends[2]), _moved(fairlead[-1], ends[3])
        changes.update({"ends.anchor": a[:n], "ends.fairlead": f[:n]})
    if case.tow is not None:
        if isinstance(case.tow.speed, float):
            changes["tow.speed"] = _moved_speed(case.tow.speed, speed)
        else:  # a manoeuvre: the statics is at its initial speed
            changes["tow.speed.initial"] = _moved_speed(case.tow.initial_speed, speed)
    current = case.fluid.current
    has_drag = all(section.drag is not None for section in case.cable.sections)
    if isinstance(current, CurrentProfile):
        changes["fluid.current.speed"] = [v * (1 + speed) for v in current.speed]
    elif isinstance(current, UniformCurrent):
        changes["fluid.current.speed"] = _moved_speed(current.speed, speed)
    elif current != 0 or has_drag:  # a still-water line needs no drag law
        changes["fluid.current"] = _moved(current, speed)
    return changes


def _solve_and_check(case: cb.Case) -> None:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # model-limit warnings are not failures
        result = cb.statics(case)
    length = case.cable.length
    assert np.all(np.isfinite(result.tension)) and np.min(result.tension) >= 0
    if case.ends is not None:
        # The ends where the moved case puts them (1e-8 of the length: the solver's 1e-9
        # acceptance on each coordinate, with margin for the dense output's interpolation).
        ends = result.shape([0.0, length])[:3].T
        np.testing.assert_allclose(ends[0], xyz(case.ends.anchor), rtol=0, atol=1e-8 * length)
        np.testing.assert_allclose(ends[1], xyz(case.ends.fairlead), rtol=0, atol=1e-8 * length)
    if result.line.is_uniform and result.planar:
        # Balanced to 1e-8 of the load scale, as the other property tests ask.
        assert np.max(np.abs(net_force_on_cable(result))) < 1e-8 * load_scale(result)
    else:  # piece by piece, attachments and ends (tests/test_line_statics_3d.py)
        assert_balanced(result, rtol=1e-8)


@pytest.mark.parametrize("path", EXAMPLE_FILES, ids=[p.stem for p in EXAMPLE_FILES])
@PERTURBED
@given(ends=st.tuples(SMALL, SMALL, SMALL, SMALL), speed=SMALL)
@example(ends=(0.0, 0.0, 0.0, 0.0), speed=0.0)
@example(ends=(-1e-3, -1e-3, 1e-3, 1e-3), speed=1e-3)
@example(ends=(1e-3, 1e-3, -1e-3, -1e-3), speed=-1e-3)
def test_small_changes_still_solve(path, ends, speed):
    case = cb.load_case(path)
    _solve_and_check(case.replace(perturbed(case, ends, speed)))


@pytest.mark.parametrize(
    ("length", "fairlead_x"),
    [("450 m", -0.001), ("450 m", -0.004862), ("450 m", 0.0), ("428 m", -0.001)],
    ids=["review-1mm", "review-4.862mm", "review-0", "shipped-1mm"],
)
def test_chain_mooring_current_with_the_fairlead_moved(length, fairlead_x):
    """The reviewer's reproducer, exactly: examples/chain_mooring_current.toml as it was
    (450 m) with ``ends.fairlead = [-0.001, -10.0]`` (and -4.862 mm) exited 1 with "no
    equilibrium found ... (continuation from still water failed)"; and the shipped 428 m."""
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    _solve_and_check(case.replace({"cable.length": length, "ends.fairlead": [fairlead_x, -10.0]}))
