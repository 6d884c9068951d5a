"""The response of a moored buoy, or of a line under a vessel, to an irregular sea.

A linear response with transfer function ``H(omega)`` per metre of wave amplitude has the
spectrum ``|H|^2 S`` in a sea of spectrum ``S`` (:mod:`cablebody.waves`). Here ``H`` comes
from the frequency response computed on the sea's own frequency grid
(:meth:`~cablebody.waves.WaveSpectrum.grid`, ``[waves] points`` of them):

* with a ``[buoy]``: its surge, heave and pitch RAOs and the top tension per wave
  amplitude (Breslin's coupled buoy, eqs 85-90);
* without one, with an ``[rao]``: the top end follows the vessel, so the top tension per
  wave amplitude is the line's dynamic top tension per unit top displacement times the
  vessel's RAO, and the top end's surge and heave are the RAO itself; for a towed system
  (:mod:`.towed`) also the towed body's surge and heave and the tension at the body.

The statistics are the narrow-band ones of :func:`cablebody.waves.response_statistics`
(significant amplitude, zero up-crossing period, most probable maximum over the sea
state's ``duration``); for the top tension the most probable largest tension is the
static tension plus the most probable maximum of its dynamic part.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from .._frozen import freeze_arrays
from ..bodies.buoy import VectorTable
from ..errors import NotApplicableError
from ..waves import RAO, ResponseStatistics, WaveSpectrum, energy_outside, response_statistics
from .towed import TowedResponse

if TYPE_CHECKING:
    from .result import FrequencyResult

__all__ = ["SeaStateResponse", "sea_state_response"]

#: The fraction of a sea's variance that may lie outside a table of the response (an RAO,
#: a buoy's tabulated excitation): 1 %, at most 1 % on a response's variance and 0.5 % on
#: its significant amplitude.
COVERAGE = 1e-2

#: Units of the responses, by name.
UNITS = {
    "surge": "m",
    "heave": "m",
    "pitch": "rad",
    "top_surge": "m",
    "top_heave": "m",
    "top_tension": "N",
    "body_surge": "m",
    "body_heave": "m",
    "body_tension": "N",
}


@dataclass(frozen=True)
class SeaStateResponse:
    """Responses to one sea state.

    Attributes
    ----------
    spectrum : WaveSpectrum
    omega : ndarray, rad/s
        The frequencies the transfer functions were computed at.
    transfer : dict of str to ndarray (complex)
        Each response per metre of wave amplitude (:data:`UNITS` per m).
    statistics : dict of str to ResponseStatistics
    static_top_tension : float, N
    """

    spectrum: WaveSpectrum
    omega: np.ndarray
    transfer: dict[str, np.ndarray]
    statistics: dict[str, ResponseStatistics]
    static_top_tension: float

    def __post_init__(self):
        freeze_arrays(self)

    def response_spectrum(self, name: str) -> np.ndarray:
        """``|H|^2 S`` of a response at :attr:`omega` (its unit squared s/rad)."""
        return np.abs(self.transfer[name]) ** 2 * self.spectrum.density(self.omega)

    @property
    def most_probable_max_tension(self) -> float:
        """Static top tension plus the most probable maximum of its dynamic part, N."""
        return self.static_top_tension + self.statistics["top_tension"].most_probable_maximum

    def summary(self) -> dict[str, Any]:
        """``{"spectrum", "significant_height", "peak_period", "duration", "responses":
        {name: {"unit", "significant", "most_probable_maximum", "zero_crossing_period",
        "standard_deviation"}}, "most_probable_max_tension"}`` in SI."""
        responses = {
            name: {
                "unit": UNITS[name],
                "significant": s.significant,
                "most_probable_maximum": s.most_probable_maximum,
                "zero_crossing_period": s.zero_crossing_period,
                "standard_deviation": float(np.sqrt(s.m0)),
            }
            for name, s in self.statistics.items()
        }
        return {
            "spectrum": self.spectrum.spectrum,
            "significant_height": self.spectrum.significant_height,
            "peak_period": 2 * np.pi / self.spectrum.peak_frequency,
            "duration": self.spectrum.duration,
            "responses": responses,
            "most_probable_max_tension": self.most_probable_max_tension,
        }


def _transfers(result: FrequencyResult | TowedResponse, rao: RAO | None) -> dict[str, np.ndarray]:
    buoy = None if isinstance(result, TowedResponse) else result.buoy
    if buoy is not None:
        return {
            "surge": buoy.rao[:, 0],
            "heave": buoy.rao[:, 1],
            "pitch": buoy.rao[:, 2],
            "top_tension": buoy.top_tension,
        }
    if rao is None:
        raise NotApplicableError(
            "waves: a line without a [buoy] needs the [rao] of the vessel its top end follows"
        )
    motion = rao.transfer(result.omega)  # (n, 3): surge, sway, heave
    towed = isinstance(result, TowedResponse)
    if np.any(motion[:, 1] != 0) and not towed:
        raise NotApplicableError(
            "rao.sway: the frequency response of a line is in its plane (surge and heave); "
            "sway is modelled for a towed system only"
        )
    in_plane = motion[:, [0, 2]]
    out = {"top_surge": in_plane[:, 0], "top_heave": in_plane[:, 1]}
    if towed:
        out["body_surge"] = np.einsum("nm,nm->n", result.body_motion[:, 0], in_plane)
        out["body_heave"] = np.einsum("nm,nm->n", result.body_motion[:, 1], in_plane)
        out["body_tension"] = np.einsum("nm,nm->n", result.body_tension, in_plane)
        out["top_tension"] = np.einsum("nm,nm->n", result.top_tension, in_plane)
        if np.any(motion[:, 1] != 0):  # the lateral family, independent to first order
            out["top_sway"] = motion[:, 1]
            out["body_sway"] = result.lateral_motion[:, 0] * motion[:, 1]
    else:
        out["top_tension"] = np.einsum("nm,nm->n", result.cable.top_tension, in_plane)
    return out


def _check_covers(spectrum: WaveSpectrum, table, field: str, beyond: str) -> None:
    """Refuse a table of frequencies that leaves more of the sea's variance outside it
    than :data:`COVERAGE`."""
    low, high = min(table), max(table)
    outside = energy_outside(spectrum, low, high)
    if outside > COVERAGE:
        raise NotApplicableError(
            f"{field}: the table covers {low:.4g} to {high:.4g} rad/s, but "
            f"{100 * outside:.2g} % of the sea's variance lies outside it, where {beyond} "
            f"(at most {100 * COVERAGE:g} %): extend the table"
        )


def sea_state_response(
    result: FrequencyResult, spectrum: WaveSpectrum, rao: RAO | None = None
) -> SeaStateResponse:
    """Responses and their statistics in the sea ``spectrum``.

    Parameters
    ----------
    result : FrequencyResult
        Computed on frequencies covering the sea's energy (``spectrum.grid(points)``).
    spectrum : WaveSpectrum
    rao : RAO, optional
        The vessel's motion at the top end (for a line without a buoy).

    Raises
    ------
    NotApplicableError
        No buoy and no RAO; an RAO with sway; an RAO, or a buoy's tabulated excitation,
        whose table leaves more than 1 % of the sea's variance outside it.
    """
    buoy_response = None if isinstance(result, TowedResponse) else result.buoy
    if buoy_response is None and rao is not None:
        _check_covers(spectrum, rao.frequency, "rao.frequency", "the RAO is zero")
    buoy = result.case.buoy
    if buoy_response is not None and isinstance(buoy.excitation, VectorTable):
        _check_covers(spectrum, buoy.excitation.omega, "buoy.excitation.omega", "it is held")
    transfer = _transfers(result, rao)
    statistics = {
        name: response_statistics(result.omega, h, spectrum, spectrum.duration)
        for name, h in transfer.items()
    }
    return SeaStateResponse(
        spectrum=spectrum,
        omega=result.omega,
        transfer=transfer,
        statistics=statistics,
        static_top_tension=float(result.equilibrium.top_tension),
    )
