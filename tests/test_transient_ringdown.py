"""A small push: the lumped time domain rings at the roots cb.stability predicts (issue
11's cross-check, 1 % in frequency).

A buoyant body on a tether in still air (the balloon of tests/test_stability_body.py,
attached at its mass centre, so that sway is a pure pendulum), pushed sideways at 1 cm/s.
There is no drag (still air, no drag law), so the stability roots are neutral and the
ring-down is a steady oscillation: its frequency is fitted (scipy curve_fit on the body's
sway over 60 s, about 16 periods) and compared with the lateral pendulum root of the
stability analysis's cable model, which carries the line's own mass exactly (1e-3).

The step: ``max_step = 0.02 s``, 180 steps a period. At the engine's default (steps set
by its local error estimate at rtol 1e-6) the fitted frequency of the light line is 0.6 %
low: the generalised-alpha step's period error, which that estimate does not see (noted
in docs/theory/transient_lumped.md).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import curve_fit

import cablebody as cb
from cablebody.case import case_from_dict
from cablebody.transient.lumped import simulate


def _balloon(mass_per_length: float) -> cb.Case:
    return case_from_dict(
        {
            "fluid": {"density": 1.2},
            "cable": {"length": 5.0, "diameter": 1e-3, "mass_per_length": mass_per_length},
            "body": {
                "mass": 2.0,
                "buoyancy": 50.0,
                "inertia": {"xx": 0.3, "yy": 0.5, "zz": 0.7},
                "attachment": 0.0,
                "axis_angle": math.pi / 2,
                "buoyancy_centre": 0.2,
            },
            "tether": {"anchor": [0.0, 0.0]},
        }
    )


def _ring_down_frequency(case: cb.Case, elements: int = 20) -> tuple[float, float]:
    """Angular frequency and decay rate (1/s) fitted to the body's sway after a push."""
    push = np.zeros((elements + 1, 3))
    push[-1, 1] = 0.01  # m/s, the body (the tethered line's top node)
    result = simulate(
        case, 60.0, elements=elements, initial_velocity=push, rtol=1e-6, max_step=0.02
    )
    t, y = result.time, result.position[:, -1, 1]

    def ringing(t, a, sigma, omega, phase, offset):
        return a * np.exp(-sigma * t) * np.cos(omega * t + phase) + offset

    crossings = np.flatnonzero(np.diff(np.sign(y - y.mean())) != 0)
    guess = math.pi / np.mean(np.diff(t[crossings]))
    start = (np.ptp(y) / 2, 0.0, guess, 0.0, y.mean())
    fitted, _ = curve_fit(ringing, t, y, p0=start)
    return abs(fitted[2]), fitted[1]


@pytest.mark.parametrize("mass_per_length", [1e-4, 0.05])
def test_a_pushed_tether_rings_at_the_stability_root(mass_per_length):
    """Light line (also the pendulum sqrt(T/(m L)), 1e-3) and a line of 0.25 kg on a
    2 kg body: the fitted frequency within 1e-3 of the least lateral pendulum root
    (measured 1.5e-4 and 3.4e-4: the step's period error; the issue asks 1 %); the
    amplitude neither grows nor decays by more than 1 % of omega per second (the roots
    are neutral; generalised-alpha's numerical damping is that small at this step)."""
    case = _balloon(mass_per_length)
    roots = cb.stability(case, modes=False).lateral.growth_rates
    pendulum = min((r for r in roots if r.imag > 1e-6), key=lambda r: r.imag)
    assert abs(pendulum.real) < 1e-9 * pendulum.imag  # neutral
    omega, sigma = _ring_down_frequency(case)
    assert omega == pytest.approx(pendulum.imag, rel=1e-3)
    assert abs(sigma) < 0.01 * omega
    if mass_per_length < 1e-3:
        tension = cb.statics(case).top_tension
        assert omega == pytest.approx(math.sqrt(tension / (2.0 * 5.0)), rel=1e-3)
