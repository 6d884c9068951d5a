"""Wave spectra and response statistics against their closed forms and a simulated sea."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from pydantic import ValidationError

from cablebody.waves import JONSWAP, PiersonMoskowitz, SpectrumTable, response_statistics


def test_pierson_moskowitz_has_its_height_and_peak():
    """m0 = Hs^2/16 exactly (substitute u = (5/4)(wp/w)^4): the fraction of m0 above
    k wp is 1 - exp(-5/(4 k^4)) and below wp/5 exp(-781), so the grid (wp/5 to 10 wp)
    holds m0 (1 - 1.25e-4), to Simpson's error (1e-6 here). The peak, where dS/domega = 0,
    is at wp (1e-6 on a fine scan)."""
    sea = PiersonMoskowitz(hs="4 m", tp="10 s")
    # Tail above k wp: the exact fraction of m0 is 1 - exp(-5/(4 k^4)) = 1.25e-4 for k = 10.
    tail = 1 - math.exp(-5 / (4 * 10**4))
    assert sea.moment(0) == pytest.approx(16 / 16 * (1 - tail), rel=1e-6)
    omega = np.linspace(0.5, 0.8, 300_001)
    assert omega[np.argmax(sea.density(omega))] == pytest.approx(2 * math.pi / 10, rel=1e-6)


def test_jonswap_with_gamma_one_is_pierson_moskowitz():
    pm = PiersonMoskowitz(hs=3.0, tp=9.0)
    js = JONSWAP(hs=3.0, tp=9.0, gamma=1.0, normalise="dnv")  # A = 1 - 0.287 ln 1 = 1
    omega = np.linspace(0.1, 4.0, 50)
    np.testing.assert_allclose(js.density(omega), pm.density(omega), rtol=1e-15)


def test_jonswap_is_normalised_to_its_height():
    """'exact' makes m0 = Hs^2/16 on its grid (1e-12); DNV's A is within 2 % (its stated
    accuracy for gamma up to 7 is about 1 %; on our finite grid slightly more)."""
    for gamma in (1.0, 3.3, 7.0):
        exact = JONSWAP(hs=5.0, tp=12.0, gamma=gamma)
        assert exact.moment(0) == pytest.approx(25 / 16, rel=1e-12)
        dnv = JONSWAP(hs=5.0, tp=12.0, gamma=gamma, normalise="dnv")
        assert dnv.moment(0) == pytest.approx(25 / 16, rel=2e-2)
    peaked = JONSWAP(hs=5.0, tp=12.0, gamma=3.3)
    wp = 2 * math.pi / 12
    # At the peak the enhancement is gamma A, A = 1 - 0.287 ln gamma to 2 %.
    ratio = peaked.density(wp) / PiersonMoskowitz(hs=5.0, tp=12.0).density(wp)
    assert ratio == pytest.approx(3.3 * (1 - 0.287 * math.log(3.3)), rel=2e-2)


def test_table_in_hertz_is_the_same_sea():
    """S(omega) = S(f) / (2 pi): the same m0 from either form."""
    sea = PiersonMoskowitz(hs=2.0, tp=8.0)
    omega = sea.grid(400)
    by_omega = SpectrumTable(omega=omega.tolist(), density=sea.density(omega).tolist())
    by_hz = SpectrumTable(
        frequency=(omega / (2 * math.pi)).tolist(),
        density_hz=(2 * math.pi * sea.density(omega)).tolist(),
    )
    assert by_hz.moment(0) == pytest.approx(by_omega.moment(0), rel=1e-12)
    assert by_omega.moment(0) == pytest.approx(sea.moment(0), rel=1e-4)


@pytest.mark.parametrize(
    "bad",
    [
        {"omega": [0.5, 0.4], "density": [1.0, 1.0]},
        {"omega": [0.5, 0.6], "density": [1.0, -1.0]},
        {"omega": [0.5, 0.6]},
        {"omega": [0.5, 0.6], "density": [1, 2], "frequency": [1, 2]},
    ],
)
def test_bad_tables_are_refused(bad):
    with pytest.raises(ValidationError):
        SpectrumTable(**bad)


def test_response_statistics_match_a_simulated_narrow_band_sea():
    """A simulated Gaussian record of a narrow-band response (JONSWAP gamma 7 through a
    unit RAO): the mean of the highest third of its crest heights is 2 sqrt(m0) within 5 %
    (a 4-hour record has ~1700 crests: sampling error ~2 %, and the narrow-band idealisation
    ~2 %); Tz from zero up-crossings within 3 %."""
    sea = JONSWAP(hs=4.0, tp=10.0, gamma=7.0)
    omega = sea.grid(4000)
    stats = response_statistics(omega, np.ones_like(omega), sea, duration=4 * 3600.0)
    assert stats.significant == pytest.approx(2 * math.sqrt(sea.moment(0, omega)), rel=1e-12)
    rng = np.random.default_rng(20261216)
    d_omega = np.gradient(omega)  # each component's share of the (geometric) grid
    amplitudes = np.sqrt(2 * sea.density(omega) * d_omega)
    phases = rng.uniform(0, 2 * math.pi, omega.size)
    t = np.arange(0.0, 4 * 3600.0, 0.5)
    eta = np.zeros_like(t)
    for start in range(0, omega.size, 500):  # in blocks: memory
        block = slice(start, start + 500)
        eta += (amplitudes[block, None] * np.cos(omega[block, None] * t + phases[block, None])).sum(
            0
        )
    ups = np.flatnonzero((eta[:-1] < 0) & (eta[1:] >= 0))
    crests = np.array([eta[a:b].max() for a, b in itertools.pairwise(ups)])
    highest_third = np.sort(crests)[-len(crests) // 3 :].mean()
    assert highest_third == pytest.approx(stats.significant, rel=0.05)
    tz = (t[ups[-1]] - t[ups[0]]) / (len(ups) - 1)
    assert tz == pytest.approx(stats.zero_crossing_period, rel=0.03)
    # The largest crest of the record is near the most probable maximum (its spread is
    # ~10 % for this many crests).
    assert crests.max() == pytest.approx(stats.most_probable_maximum, rel=0.2)


def test_a_zero_response_has_zero_statistics():
    sea = PiersonMoskowitz(hs=1.0, tp=6.0)
    omega = sea.grid(100)
    stats = response_statistics(omega, np.zeros_like(omega), sea)
    assert stats.significant == 0 and stats.most_probable_maximum == 0
