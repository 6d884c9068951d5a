"""The top end moved by a random sea through a vessel's RAO in the time domain (issue 11
item 2: ``[motion] sea`` with ``[waves]`` and ``[rao]``), against the spectrum and against
the frequency domain's force operators.

The realisation is a sum of harmonics (cablebody.motion.SeaMotion); its variance is the
spectrum's. The cross-check: the lumped line's top tension under that motion against the
linear superposition, harmonic by harmonic, of the force operators of ``cb.frequency``
(Jacobian drag about the 0.5 m/s current) for the same realisation, sample by sample. The
sea is small (Hs 3 cm) so that the drag stays linear about the current near the anchor,
where the chain lies almost along it, and the vessel's RAO falls to zero above 1.2 rad/s
(as a ship's heave does), where 30 lumped elements would lose accuracy (6 % at 4 rad/s).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import cablebody as cb
from cablebody.transient.lumped import simulate

from conftest import EXAMPLES

VESSEL_RAO = {
    "frequency": ["0.05 rad/s", "0.6 rad/s", "1.2 rad/s", "10 rad/s"],
    "heave": {"amplitude": [1.0, 1.0, 0.0, 0.0]},
    "surge": {"amplitude": [0.5, 0.5, 0.0, 0.0], "phase": ["90 deg"] * 4},
}


def _in_sea(hs: str = "0.03 m", harmonics: int = 40, rao=None, **more) -> cb.Case:
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    return case.replace(
        {
            "waves": {"spectrum": "jonswap", "hs": hs, "tp": "12 s"},
            "rao": VESSEL_RAO if rao is None else rao,
            "motion": {"sea": {"seed": 3, "harmonics": harmonics}},
            **more,
        }
    )


def test_the_realisation_carries_the_spectrums_variance():
    """A unit heave RAO: the harmonics' variance sum a_k^2 / 2 is the spectrum's m0 within
    1.5 % (the bins' midpoint rule on 200 geometric bins, and the band's tails), and an
    hour of the record has that standard deviation within 3 % (a sample of about 300
    wave periods)."""
    unit = {"frequency": ["0.05 rad/s", "10 rad/s"], "heave": {"amplitude": [1.0, 1.0]}}
    case = _in_sea(hs="2 m", harmonics=200, rao=unit)
    motion = case.motion.in_sea(case.waves, case.rao)
    assert motion.surge is None and motion.sway is None
    variance = sum(h.amplitude**2 / 2 for h in motion.heave)
    m0 = case.waves.moment(0)
    assert variance == pytest.approx(m0, rel=0.015)
    t = np.arange(motion.ramp_duration, motion.ramp_duration + 3600.0, 0.25)
    heave = motion.displacement(t)[2]
    assert heave.std() == pytest.approx(math.sqrt(m0), rel=0.03)
    assert abs(heave.mean()) < 0.05 * heave.std()
    # the same seed, the same sea; another seed, another one
    again = case.motion.in_sea(case.waves, case.rao).displacement(t[:100])
    np.testing.assert_array_equal(again, motion.displacement(t[:100]))
    other = case.replace({"motion.sea.seed": 4}).motion.in_sea(case.waves, case.rao)
    assert not np.allclose(other.displacement(t[:100]), again)


def test_top_tension_in_a_sea_is_the_superposed_force_operators():
    """30 elements, 40 harmonics, 250 s: after the ramp and a minute, the top tension's
    fluctuation equals the superposed operators within 4 % rms of its standard deviation
    (seen: 2.3 %; the lumped line at 30 elements is within 1-2 % of the operators at these
    frequencies, its static tension within 2e-4 of the continuous statics, which is why
    the fluctuation is taken about the run's own first value)."""
    case = _in_sea()
    motion = case.motion.in_sea(case.waves, case.rao)
    omega = np.array([h.omega for h in motion.heave])
    assert np.allclose([h.omega for h in motion.surge], omega)
    surge = np.array([h.amplitude * np.exp(1j * h.phase) for h in motion.surge])
    heave = np.array([h.amplitude * np.exp(1j * h.phase) for h in motion.heave])
    per_motion = cb.frequency(case, omega=omega, drag="jacobian").cable.top_tension  # (n, 2)
    result = simulate(case, 250.0, elements=30, rtol=1e-4, max_step=0.1)
    t = result.time
    tension = np.linalg.norm(result.top_force, axis=1)
    complex_tension = per_motion[:, 0] * surge + per_motion[:, 1] * heave
    predicted = np.real(np.exp(1j * np.outer(t, omega)) @ complex_tension)
    after = t > motion.ramp_duration + 60.0
    error = tension[after] - tension[0] - predicted[after]
    scale = predicted[after].std()
    assert scale > 100.0  # N: a real fluctuation
    assert math.sqrt(np.mean(error**2)) < 0.04 * scale


def test_the_sea_needs_waves_and_an_rao_that_covers_it():
    case = cb.load_case(EXAMPLES / "chain_mooring_current.toml")
    with pytest.raises(cb.CaseError, match=r"motion.sea: .*give \[waves\] and \[rao\]"):
        case.replace({"motion": {"sea": {"seed": 1}}})
    narrow = {"frequency": ["0.5 rad/s", "0.6 rad/s"], "heave": {"amplitude": [1.0, 1.0]}}
    with pytest.raises(cb.CaseError, match="leaves out"):
        _in_sea(rao=narrow)


def test_a_table_cannot_take_the_sea_as_well():
    table = {"time": ["0 s", "10 s"], "value": ["0 m", "1 m"]}
    with pytest.raises(cb.CaseError, match=r"motion\.heave: a table cannot take the sea"):
        _in_sea(**{"motion": {"sea": {"seed": 1}, "heave": table}})


def test_harmonics_given_with_the_sea_add_to_it():
    case = _in_sea(
        **{
            "motion": {
                "sea": {"seed": 3, "harmonics": 40},
                "sway": {"amplitude": "0.1 m", "period": "20 s"},
            }
        }
    )
    motion = case.motion.in_sea(case.waves, case.rao)
    assert len(motion.sway) == 1 and motion.sway[0].amplitude == pytest.approx(0.1)
    # the vessel's RAO is zero above 1.2 rad/s, the spectrum all but zero far below its
    # peak: those of the 40 wave components drop out (below 1e-6 of the largest)
    assert 10 <= len(motion.heave) < 40
    assert max(h.omega for h in motion.heave) < 1.2
