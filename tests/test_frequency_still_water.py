"""Damping in still water (issue 12 item 7): the default drag linearisation there is the
amplitude-dependent equivalent one, confirmed against the nonlinear time domain.

The Jacobian of a quadratic drag about zero velocity is zero, so the force operators of a
line in still water linearised that way carry no drag damping at all: a resonance-free
chain catenary's operators come out several times too large and up to 90 deg out of phase
against the time domain at a realistic motion. ``drag = "auto"`` (the default) takes the
equivalent linearisation there, at the ``[frequency] amplitude`` of the top motion.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import cablebody as cb
from cablebody.frequency.solver import drag_linearisation
from cablebody.line import line_of
from cablebody.transient.lumped import HarmonicMotion, simulate

from conftest import EXAMPLES

OMEGA = 0.5  # rad/s: a 12.6 s wave period
AMPLITUDE = 1.0  # m: the top motion, and the [frequency] amplitude of the linearisation


def _still_chain():
    """examples/chain_mooring_current.toml with the current stopped: a suspended 428 m
    chain between a pile anchor and a fairlead."""
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    return case.replace({"fluid.current": "0 m/s", "frequency.amplitude": f"{AMPLITUDE} m"})


def test_auto_is_equivalent_in_still_water_and_jacobian_in_a_stream():
    still = _still_chain()
    flowing = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    assert drag_linearisation(still) == "equivalent"
    assert drag_linearisation(flowing) == "jacobian"
    result = cb.frequency(still, omega=[OMEGA])
    assert result.drag == "equivalent"
    assert result.describe_drag() == "equivalent at 1 m top motion"
    assert result.summary()["drag_amplitude"] == AMPLITUDE
    # the same numbers as asking for it by name
    named = cb.frequency(still, omega=[OMEGA], drag="equivalent")
    np.testing.assert_array_equal(result.impedance, named.impedance)
    # and in a stream, auto is the Jacobian bit for bit
    np.testing.assert_array_equal(
        cb.frequency(flowing, omega=[OMEGA]).impedance,
        cb.frequency(flowing, omega=[OMEGA], drag="jacobian").impedance,
    )


@pytest.mark.parametrize("motion", ["surge", "heave"])
def test_still_water_operators_match_the_time_domain(motion):
    """A 1 m harmonic surge or heave of the fairlead, 40 lumped masses with the full
    quadratic drag, steady state over the last three of 14 periods: the first harmonic of
    the top force against the default (equivalent) operators within 2.5 % in amplitude and
    1.5 deg in phase. The remaining difference (1.1-1.7 %, 0.1-0.7 deg; unchanged at 80
    elements and 20 periods, so it is not the time domain's discretisation) is the
    describing function's: it keeps one harmonic of each segment's relative velocity. The
    Jacobian linearisation is off by a factor of 1.8 to 7 and by 60 to 90 deg."""
    case = _still_chain()
    column = {"surge": 0, "heave": 1}[motion]
    expected = {
        drag: -cb.frequency(case, omega=[OMEGA], drag=drag).cable.impedance[0][:, column]
        * AMPLITUDE
        for drag in ("auto", "jacobian")
    }
    period = 2 * math.pi / OMEGA
    amplitude = np.zeros(3, complex)
    amplitude[2 * column] = AMPLITUDE
    duration = 14 * period
    result = simulate(
        case,
        duration,
        elements=40,
        motion=HarmonicMotion(tuple(line_of(case).top), tuple(amplitude), OMEGA, ramp=2 * period),
        rtol=1e-4,
        atol_position=1e-4 * AMPLITUDE,
    )
    measured = result.harmonic(OMEGA, since=duration - 3 * period)[[0, 2]]
    ratio = measured / expected["auto"]
    assert np.all(np.abs(np.abs(ratio) - 1) < 0.025), np.abs(ratio)
    assert np.all(np.abs(np.angle(ratio, deg=True)) < 1.5), np.angle(ratio, deg=True)
    jacobian = measured / expected["jacobian"]
    far_off = (np.abs(np.abs(jacobian) - 1) > 0.5) | (np.abs(np.angle(jacobian, deg=True)) > 30)
    assert np.all(far_off)
