"""A small push: the lumped time domain rings at the roots cb.stability predicts (issue
11's cross-check: 1 % in frequency, 5 % in decay).

A buoyant body on a tether in still air (the balloon of tests/test_stability_body.py,
attached at its mass centre, so that sway is a pure pendulum), pushed sideways at 1 cm/s.
There is no drag (still air, no drag law), so the stability roots are neutral and the
ring-down is a steady oscillation: its frequency is fitted (scipy curve_fit on the body's
sway over 60 s, about 16 periods) and compared with the lateral pendulum root of the
stability analysis's cable model, which carries the line's own mass exactly (1e-3).

With damping (the second half): the same balloon in a 5 m/s wind, and a sphere towed at
2 m/s on 10 m of light line, pushed sideways (and the balloon along the wind), ring down
at the damped root: frequency and decay rate fitted, against the root's imaginary and
real parts. The two body models are made the same physics: the time domain's body is a
point mass whose drag ``1/2 rho C_D A |U| U`` acts along the relative stream ``U``;
the stability analysis's is a rigid body with derivatives, here those of that law in wind
axes (``C_X_u = -2 C_D``, ``C_Z_alpha = C_Y_beta = -C_D``: the speed's change of the
drag, and the drag turned with the stream), attached at its mass centre, with no moment
derivatives and no added mass. Its translation then puts no moment on it (no moment arm,
no moment derivative): the equations are block-triangular, and the translational roots
are the point body's whatever the rotations do (a push that does not rotate it never
starts them).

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


#: The damped cases' body drag: a drag coefficient on its reference area, and the
#: derivatives of that point-body law in wind axes (module docstring).
DRAG_COEFFICIENT = 0.5
POINT_BODY = {
    "attachment": 0.0,
    "span": 1.0,
    "chord": 1.0,
    "derivatives": {
        "C_X_u": -2 * DRAG_COEFFICIENT,
        "C_Z_alpha": -DRAG_COEFFICIENT,
        "C_Y_beta": -DRAG_COEFFICIENT,
    },
}


def _balloon_in_wind() -> cb.Case:
    """The balloon in a 5 m/s wind (drag 3.75 N on 0.5 m^2, against a net lift of 30 N:
    the tether leans 7 deg downwind); the tether's own drag (1 mm, C_n 1.2) damps its
    string modes."""
    return case_from_dict(
        {
            "fluid": {"density": 1.2, "current": 5.0},
            "cable": {
                "length": 5.0,
                "diameter": 1e-3,
                "mass_per_length": 1e-4,
                "drag": {"law": "normal-tangential", "normal": 1.2},
            },
            "body": {
                "mass": 2.0,
                "buoyancy": 50.0,
                "drag_coefficient": DRAG_COEFFICIENT,
                "reference_area": 0.5,
                "inertia": {"xx": 0.3, "yy": 0.5, "zz": 0.7},
                "axis_angle": math.pi / 2,
                "buoyancy_centre": 0.2,
                **POINT_BODY,
            },
            "tether": {"anchor": [0.0, 0.0]},
        }
    )


def _towed_sphere() -> cb.Case:
    """A 0.3 m sphere (100 kg, 0.02 m^3: 780 N in water; drag 72 N) towed at 2 m/s on 10 m
    of 5 mm line (0.1 kg/m, C_n 1.2)."""
    return case_from_dict(
        {
            "fluid": {"density": 1025.0},
            "cable": {
                "length": 10.0,
                "diameter": 0.005,
                "mass_per_length": 0.1,
                "drag": {"law": "normal-tangential", "normal": 1.2},
            },
            "body": {
                "mass": 100.0,
                "volume": 0.02,
                "drag_coefficient": DRAG_COEFFICIENT,
                "reference_area": math.pi * 0.15**2,
                "inertia": {"xx": 1.0, "yy": 1.0, "zz": 1.0},
                "axis_angle": -math.pi / 2,
                **POINT_BODY,
            },
            "tow": {"speed": 2.0},
        }
    )


def _damped_ring_down(case: cb.Case, node: int, direction: int, elements: int = 20):
    """Angular frequency and decay rate (1/s) of ``node``'s motion along ``direction``
    after a 1 cm/s push of it there: a damped sinusoid fitted by least squares over 20 s
    (3.8 to 7.5 e-foldings of these roots)."""
    push = np.zeros((elements + 1, 3))
    push[node, direction] = 0.01
    result = simulate(
        case, 20.0, elements=elements, initial_velocity=push, rtol=1e-6, max_step=0.02
    )
    t, y = result.time, result.position[:, node, direction]

    def ringing(t, a, sigma, omega, phase, offset):
        return a * np.exp(-sigma * t) * np.cos(omega * t + phase) + offset

    crossings = np.flatnonzero(np.diff(np.sign(y - y[-1])) != 0)
    guess = math.pi / np.mean(np.diff(t[crossings[:6]]))
    start = (np.ptp(y) / 2, 0.1, guess, 0.0, y[-1])
    fitted, _ = curve_fit(ringing, t, y, p0=start, maxfev=20000)
    return abs(fitted[2]), fitted[1]


DAMPED = {
    # name: (case, family, pushed node (-1 the top, 0 the bottom), direction)
    "balloon in wind, sideways": (_balloon_in_wind, "lateral", -1, 1),
    "balloon in wind, along the wind": (_balloon_in_wind, "longitudinal", -1, 0),
    "towed sphere, sideways": (_towed_sphere, "lateral", 0, 1),
    "balloon in wind on a heavy tether, sideways": (
        lambda: _balloon_in_wind().replace({"cable.mass_per_length": 0.2}),
        "lateral",
        -1,
        1,
    ),
}


@pytest.mark.parametrize("name", list(DAMPED))
def test_a_damped_push_rings_down_at_the_stability_root(name):
    """The fitted frequency within 2e-3 and decay rate within 1e-2 of the family's damped
    oscillatory root of lowest frequency, the body's pendulum (the others: the neutral
    rotations, a zero root, and on the heavy tether its string modes, 7.5 and 14.4 rad/s)
    (measured: 1.5e-4 and 5e-4 for the balloon sideways, root -0.189 + 1.739i; 1.5e-4 and
    3e-4 along the wind, -0.375 + 1.709i; 1.5e-4 and 4e-4 for the towed sphere,
    -0.284 + 0.849i; 9e-4 and 1.7e-3 on the tether of half the body's mass,
    -0.159 + 1.456i, the 20 elements' discretisation; the issue asks 1 % and 5 %)."""
    build, family, node, direction = DAMPED[name]
    case = build()
    roots = getattr(cb.stability(case, modes=False), family).growth_rates
    root = min((r for r in roots if r.imag > 1e-6 and r.real < -1e-6), key=lambda r: r.imag)
    omega, sigma = _damped_ring_down(case, node, direction)
    assert omega == pytest.approx(root.imag, rel=2e-3)
    assert sigma == pytest.approx(-root.real, rel=1e-2)
