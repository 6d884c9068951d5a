"""Small harmonic fairlead motion of the lumped line against the frequency-domain force
operators (issue 11's cross-check: 1 % in amplitude, 2 deg in phase).

Like for like: both models carry the case's quadratic drag about the steady current.
The frequency analysis linearises it there (``drag = "jacobian"``); the time-domain line
keeps the full law, so with a motion whose velocity (``A omega`` = 0.01 m/s) is small
against the current (0.3-0.5 m/s) its response at the forcing frequency is the
linearised one to ``(A omega / U)^2`` ~ 1e-3. The current's drag also damps the start-up
transient, so the steady state is reached in a few periods. The remaining differences are
the lumped model's discretisation (40 elements: a few 1e-3 at these frequencies) and the
integration (``rtol`` 1e-4 on a 2 cm motion).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import cablebody as cb
from cablebody.line import line_of
from cablebody.transient.lumped import HarmonicMotion, simulate

from conftest import EXAMPLES

OMEGA = 0.5  # rad/s: a wave period of 12.6 s
AMPLITUDE = 0.02  # m


def _taut_nylon():
    """Breslin's taut vertical nylon line (examples/breslin_nylon_vertical.toml) in a
    0.3 m/s current with DeLaurier's nylon law (Hoerner, C_a0 0.035, K 1.15): the current
    damps the transverse and, through the skin friction, the axial motion."""
    case = cb.load_case(EXAMPLES / "breslin_nylon_vertical.toml")
    return case.replace(
        {"fluid.current": "0.3 m/s", "cable.drag": {"law": "hoerner", "C_a0": 0.035, "K": 1.15}}
    )


CASES = {
    "chain catenary": lambda: cb.load_case(EXAMPLES / "chain_mooring_current.toml"),
    "taut nylon": _taut_nylon,
}


@pytest.mark.parametrize("motion", ["surge", "heave"])
@pytest.mark.parametrize("name", list(CASES))
def test_steady_harmonic_top_force_matches_the_force_operator(name, motion):
    case = CASES[name]()
    column = {"surge": 0, "heave": 1}[motion]
    impedance = cb.frequency(case, omega=[OMEGA]).cable.impedance[0]  # (x, z) force on the
    # support per unit top displacement; the line's pull is its opposite
    expected = -impedance[:, column] * AMPLITUDE
    period = 2 * math.pi / OMEGA
    amplitude = np.zeros(3, complex)
    amplitude[2 * column] = AMPLITUDE
    top = line_of(case).top
    duration = 8 * period
    result = simulate(
        case,
        duration,
        elements=40,
        motion=HarmonicMotion(tuple(top), tuple(amplitude), OMEGA, ramp=2 * period),
        rtol=1e-4,
        atol_position=1e-4 * AMPLITUDE,
    )
    # the last three periods, two periods after the fade-in ended
    measured = result.harmonic(OMEGA, since=duration - 3 * period)[[0, 2]]
    largest = np.max(np.abs(expected))
    for component in range(2):
        if abs(expected[component]) < 0.1 * largest:
            continue  # a cross term too small to judge at 1 %
        ratio = measured[component] / expected[component]
        assert abs(abs(ratio) - 1) < 0.01, (component, abs(ratio))
        assert abs(math.degrees(np.angle(ratio))) < 2.0, (component, np.angle(ratio, deg=True))
    # the motion stayed in the plane of the current: no lateral force
    assert np.max(np.abs(result.top_force[:, 1])) < 1e-6 * np.max(np.abs(result.top_force))
