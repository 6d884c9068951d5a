r"""Irregular seas: wave spectra and the statistics of a linear response to them.

A sea state is a one-sided spectral density of the surface elevation, :math:`S(\omega)` in
m^2 s/rad, with :math:`\int_0^\infty S\,d\omega = m_0` and significant wave height
:math:`H_s = 4\sqrt{m_0}`:

* **Pierson-Moskowitz** (two-parameter, ITTC / Bretschneider form, DNV-RP-C205 eq. 3.5.1):
  :math:`S_{PM}(\omega) = \frac{5}{16} H_s^2 \omega_p^4 \omega^{-5}
  \exp\left(-\frac{5}{4}(\omega_p/\omega)^4\right)`, :math:`\omega_p = 2\pi/T_p`. Its
  zeroth moment is exactly :math:`H_s^2/16` and its peak is at :math:`\omega_p`.
* **JONSWAP** (DNV-RP-C205 eq. 3.5.3): :math:`S_J = A\,S_{PM}\,\gamma^{\exp(-(\omega -
  \omega_p)^2 / (2\sigma^2\omega_p^2))}` with :math:`\sigma = 0.07` below the peak and
  0.09 above. DNV's :math:`A = 1 - 0.287\ln\gamma` keeps :math:`m_0` within about 1 % of
  :math:`H_s^2/16`; here :math:`A` is computed so that it is exact (``normalise =
  "exact"``, the default) or taken as DNV's (``"dnv"``).
* **A table**: densities at given angular frequencies, frequencies or periods (a
  hindcast, a measured spectrum), interpolated linearly and zero outside.

The response of a linear system with transfer function :math:`H(\omega)` (an RAO, or a
force per metre of motion times the motion's RAO) has the spectrum :math:`|H|^2 S`, whose
moments :math:`m_n = \int \omega^n |H|^2 S\,d\omega` give (:func:`response_statistics`)
the significant amplitude :math:`2\sqrt{m_0}` (the mean of the highest third of the
amplitudes of a narrow-band Gaussian process), the mean zero up-crossing period
:math:`T_z = 2\pi\sqrt{m_0/m_2}`, and the most probable largest amplitude in a duration
:math:`\tau`, :math:`\sqrt{2 m_0 \ln(\tau/T_z)}` (Rayleigh-distributed peaks, one per
up-crossing). These are the narrow-band results; a broad-band response has more maxima
than up-crossings, so the most probable maximum is a slight overestimate of the peaks'
and an underestimate of the maxima's count (state it in a design review).
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from typing import Annotated, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, model_validator

from .settings.frequency import AngularFrequency
from .units import Angle, Time, bounded

__all__ = [
    "JONSWAP",
    "RAO",
    "SPECTRA",
    "AnySpectrum",
    "PiersonMoskowitz",
    "RAOComponent",
    "ResponseStatistics",
    "SpectrumTable",
    "WaveSpectrum",
    "response_statistics",
]

_MODEL = ConfigDict(extra="forbid", frozen=True)
_Height = bounded("length", 100.0)
_Period = bounded("time", 1e4)


class WaveSpectrum(BaseModel, ABC):
    """A one-sided wave elevation spectrum :math:`S(\\omega)`, m^2 s/rad: a short-term sea
    state (``[waves]`` in a case).

    Attributes
    ----------
    duration : s
        The sea state's duration, for the most probable maximum (3 hours unless given).
    points : int
        Frequencies at which a frequency response is computed to integrate a response
        spectrum over the sea (on :meth:`grid`; 300 unless given: enough for the moments
        of a damped response to 1e-3; raise it for a lightly damped resonance).
    """

    model_config = _MODEL

    duration: Time = Field(default=10800.0, gt=0)
    points: int = Field(default=300, ge=16, le=100_000)

    @abstractmethod
    def density(self, omega) -> np.ndarray:
        """:math:`S(\\omega)` at angular frequencies ``omega`` (rad/s), m^2 s/rad."""

    def grid(self, points: int = 2000) -> np.ndarray:
        """Angular frequencies (rad/s) that resolve the spectrum for quadrature: from a
        fifth of its peak frequency to ten times it, geometrically spaced (a constant
        relative resolution, finest at the peak's low side where the spectrum rises
        steeply). The ``omega^-5`` tail beyond leaves out ``1.25/10^4`` of a
        Pierson-Moskowitz sea's ``m0`` and 1.3 % of its ``m2`` (0.6 % on ``T_z``)."""
        peak = self.peak_frequency
        return np.geomspace(0.2 * peak, 10.0 * peak, points)

    @property
    @abstractmethod
    def peak_frequency(self) -> float:
        """Angular frequency of the spectral peak, rad/s."""

    def moment(self, n: int = 0, omega=None) -> float:
        """:math:`m_n = \\int \\omega^n S\\,d\\omega` by Simpson's rule on ``omega``
        (:meth:`grid` unless given)."""
        from scipy.integrate import simpson

        omega = self.grid() if omega is None else np.asarray(omega, float)
        return float(simpson(omega**n * self.density(omega), x=omega))

    @property
    def significant_height(self) -> float:
        """:math:`4\\sqrt{m_0}`, m."""
        return 4.0 * math.sqrt(self.moment(0))


class PiersonMoskowitz(WaveSpectrum):
    """Pierson-Moskowitz spectrum of significant height ``hs`` and peak period ``tp``."""

    spectrum: Literal["pierson-moskowitz"] = "pierson-moskowitz"
    hs: _Height = Field(gt=0)
    tp: _Period = Field(gt=0)

    @property
    def peak_frequency(self) -> float:
        return 2 * math.pi / self.tp

    def density(self, omega) -> np.ndarray:
        omega = np.asarray(omega, float)
        wp = self.peak_frequency
        safe = np.where(omega > 0, omega, 1.0)
        value = 5.0 / 16.0 * self.hs**2 * wp**4 * safe**-5 * np.exp(-1.25 * (wp / safe) ** 4)
        return np.where(omega > 0, value, 0.0)


class JONSWAP(WaveSpectrum):
    """JONSWAP spectrum: ``hs``, ``tp``, peak enhancement ``gamma`` (3.3 unless given)."""

    spectrum: Literal["jonswap"] = "jonswap"
    hs: _Height = Field(gt=0)
    tp: _Period = Field(gt=0)
    gamma: float = Field(default=3.3, ge=1.0, le=10.0)
    normalise: Literal["exact", "dnv"] = "exact"

    @property
    def peak_frequency(self) -> float:
        return 2 * math.pi / self.tp

    def _shape(self, omega) -> np.ndarray:
        omega = np.asarray(omega, float)
        wp = self.peak_frequency
        sigma = np.where(omega <= wp, 0.07, 0.09)
        peak = self.gamma ** np.exp(-((omega - wp) ** 2) / (2 * sigma**2 * wp**2))
        return PiersonMoskowitz(hs=self.hs, tp=self.tp).density(omega) * peak

    @property
    def normalisation(self) -> float:
        """:math:`A`: exact (m0 = Hs^2/16 on :meth:`grid`) or DNV's 1 - 0.287 ln(gamma)."""
        if self.normalise == "dnv":
            return 1.0 - 0.287 * math.log(self.gamma)
        from scipy.integrate import simpson

        omega = self.grid()
        return self.hs**2 / 16.0 / float(simpson(self._shape(omega), x=omega))

    def density(self, omega) -> np.ndarray:
        return self.normalisation * self._shape(omega)


class SpectrumTable(WaveSpectrum):
    """A tabulated spectrum: ``density`` (m^2 s/rad, per unit angular frequency) at the
    angular frequencies ``omega`` (rad/s), or ``density_hz`` (m^2/Hz) at frequencies
    ``frequency`` (Hz); increasing abscissae, non-negative densities."""

    spectrum: Literal["table"] = "table"
    omega: tuple[float, ...] | None = None
    density_values: tuple[float, ...] | None = Field(default=None, alias="density")
    frequency: tuple[float, ...] | None = None
    density_hz: tuple[float, ...] | None = None

    model_config = ConfigDict(extra="forbid", frozen=True, populate_by_name=True)

    @model_validator(mode="after")
    def _check(self):
        forms = (self.omega is not None, self.frequency is not None)
        if forms[0] == forms[1]:
            raise ValueError("give either 'omega' and 'density' or 'frequency' and 'density_hz'")
        x, y = self._table_raw()
        if y is None or len(x) != len(y) or len(x) < 2:
            raise ValueError("a spectrum table needs at least two points, one density each")
        if np.any(np.diff(x) <= 0) or np.any(np.asarray(x) < 0):
            raise ValueError("the table's frequencies must be non-negative and increasing")
        if np.any(np.asarray(y) < 0):
            raise ValueError("the table's densities cannot be negative")
        if not np.any(np.asarray(y) > 0):
            raise ValueError("the table's densities are all zero: a sea with no energy")
        return self

    def _table_raw(self):
        if self.omega is not None:
            return self.omega, self.density_values
        return self.frequency, self.density_hz

    def _table(self) -> tuple[np.ndarray, np.ndarray]:
        x, y = (np.asarray(v, float) for v in self._table_raw())
        if self.omega is not None:
            return x, y
        # S(omega) d omega = S(f) df with omega = 2 pi f.
        return 2 * math.pi * x, y / (2 * math.pi)

    @property
    def peak_frequency(self) -> float:
        omega, density = self._table()
        return float(omega[np.argmax(density)])

    def grid(self, points: int = 2000) -> np.ndarray:
        omega, _ = self._table()
        return np.unique(np.concatenate([np.linspace(omega[0], omega[-1], points), omega]))

    def density(self, omega) -> np.ndarray:
        x, y = self._table()
        return np.interp(np.asarray(omega, float), x, y, left=0.0, right=0.0)


#: Name (the ``spectrum`` key) to class.
SPECTRA: dict[str, type[WaveSpectrum]] = {
    "pierson-moskowitz": PiersonMoskowitz,
    "jonswap": JONSWAP,
    "table": SpectrumTable,
}

#: A case's wave spectrum, chosen by ``spectrum``.
AnySpectrum = Annotated[PiersonMoskowitz | JONSWAP | SpectrumTable, Field(discriminator="spectrum")]


class ResponseStatistics(BaseModel):
    """Short-term statistics of a linear response to a sea state (module docs).

    Attributes
    ----------
    m0, m2 : float
        Zeroth and second moments of the response spectrum (unit^2, unit^2/s^2).
    significant : float
        Significant amplitude :math:`2\\sqrt{m_0}` (single amplitude; the significant
        double amplitude, the analogue of :math:`H_s`, is twice it).
    zero_crossing_period : float
        :math:`T_z = 2\\pi\\sqrt{m_0/m_2}`, s.
    duration : float
        The duration of the most probable maximum, s.
    most_probable_maximum : float
        :math:`\\sqrt{2 m_0 \\ln(\\tau/T_z)}` (0 if the duration is shorter than
        :math:`T_z`).
    """

    model_config = _MODEL

    m0: float
    m2: float
    significant: float
    zero_crossing_period: float
    duration: float
    most_probable_maximum: float


def response_statistics(
    omega, transfer, spectrum: WaveSpectrum, duration: Time = 10800.0
) -> ResponseStatistics:
    """Statistics of the response ``|transfer|^2 S`` over the angular frequencies ``omega``.

    Parameters
    ----------
    omega : array, rad/s
        Increasing; must cover the spectrum's energy (the sea's :meth:`WaveSpectrum.grid`
        does), since the moments are integrated over it.
    transfer : complex array
        The response per metre of wave amplitude at ``omega`` (any unit per m).
    spectrum : WaveSpectrum
    duration : s
        For the most probable maximum (3 hours unless given).
    """
    from scipy.integrate import simpson

    omega = np.asarray(omega, float)
    if omega.ndim != 1 or omega.size < 3 or np.any(np.diff(omega) <= 0):
        raise ValueError("omega must be an increasing array of at least three frequencies")
    response = np.abs(np.asarray(transfer)) ** 2 * spectrum.density(omega)
    m0 = float(simpson(response, x=omega))
    m2 = float(simpson(omega**2 * response, x=omega))
    if not (m0 > 0 and m2 > 0):
        zero = ResponseStatistics(
            m0=m0,
            m2=m2,
            significant=0.0,
            zero_crossing_period=math.inf,
            duration=float(duration),
            most_probable_maximum=0.0,
        )
        return zero
    tz = 2 * math.pi * math.sqrt(m0 / m2)
    crossings = float(duration) / tz
    mpm = math.sqrt(2 * m0 * math.log(crossings)) if crossings > 1 else 0.0
    return ResponseStatistics(
        m0=m0,
        m2=m2,
        significant=2 * math.sqrt(m0),
        zero_crossing_period=tz,
        duration=float(duration),
        most_probable_maximum=mpm,
    )


class RAOComponent(BaseModel):
    """One motion's response amplitude operator: ``amplitude`` (m per m of wave amplitude)
    and ``phase`` (lead on the wave crest at the origin; 0 unless given) at each of the
    :class:`RAO`'s frequencies."""

    model_config = _MODEL

    amplitude: tuple[float, ...]
    phase: tuple[Angle, ...] | None = None

    @model_validator(mode="after")
    def _check(self):
        if any(not (math.isfinite(a) and a >= 0) for a in self.amplitude):
            raise ValueError("amplitude: expected finite non-negative values (m/m)")
        if self.phase is not None and len(self.phase) != len(self.amplitude):
            raise ValueError(
                f"phase: {len(self.phase)} values for {len(self.amplitude)} amplitudes"
            )
        return self


class RAO(BaseModel):
    """The top end's motion per metre of wave amplitude (``[rao]`` in a case): a vessel's
    fairlead or towing point, as its seakeeping program gives it.

    ``frequency`` lists the frequencies (angular "0.5 rad/s", "0.08 Hz", or periods
    "12 s"), ``surge``, ``sway`` and ``heave`` each ``{ amplitude = [...], phase =
    [...] }`` at them (a missing motion is zero). The displacement in a wave
    ``Re(a e^{i omega t})`` is ``Re(a A e^{i phase} e^{i omega t})``: the frequency
    domain's convention. Between the tabulated frequencies the amplitude and the
    (unwrapped) phase are interpolated linearly; outside them the RAO is unknown, and a
    sea with energy there is refused (:meth:`transfer`).
    """

    model_config = _MODEL

    frequency: tuple[AngularFrequency, ...]
    surge: RAOComponent | None = None
    sway: RAOComponent | None = None
    heave: RAOComponent | None = None

    @model_validator(mode="after")
    def _check(self):
        count = len(self.frequency)
        if count < 2:
            raise ValueError("frequency: an RAO needs at least two frequencies")
        if len(set(self.frequency)) != count:
            raise ValueError("frequency: the frequencies must be distinct")
        for name in ("surge", "sway", "heave"):
            component = getattr(self, name)
            if component is not None and len(component.amplitude) != count:
                raise ValueError(
                    f"{name}.amplitude: {len(component.amplitude)} values for {count} frequencies"
                )
        if all(getattr(self, name) is None for name in ("surge", "sway", "heave")):
            raise ValueError("give at least one of surge, sway, heave")
        return self

    @property
    def omega_range(self) -> tuple[float, float]:
        """The lowest and highest tabulated angular frequency, rad/s."""
        return min(self.frequency), max(self.frequency)

    def transfer(self, omega) -> np.ndarray:
        """Complex (surge, sway, heave) per metre of wave amplitude at ``omega`` (n,),
        shape (n, 3), m/m; zero outside the table (a sea with energy there is refused by
        :func:`cablebody.frequency.sea.sea_state_response`)."""
        omega = np.asarray(omega, float)
        order = np.argsort(self.frequency)
        table = np.asarray(self.frequency, float)[order]
        out = np.zeros((omega.size, 3), complex)
        inside = (omega >= table[0]) & (omega <= table[-1])
        for k, name in enumerate(("surge", "sway", "heave")):
            component = getattr(self, name)
            if component is None:
                continue
            amplitude = np.asarray(component.amplitude, float)[order]
            phase = (
                np.zeros(table.size)
                if component.phase is None
                else np.asarray(component.phase, float)[order]
            )
            a = np.interp(omega, table, amplitude)
            p = np.interp(omega, table, np.unwrap(phase))
            out[:, k] = np.where(inside, a * np.exp(1j * p), 0.0)
        return out


def energy_outside(spectrum: WaveSpectrum, low: float, high: float) -> float:
    """The fraction of the sea's variance at frequencies outside ``[low, high]`` rad/s."""
    omega = spectrum.grid()
    density = spectrum.density(omega)
    from scipy.integrate import simpson

    total = float(simpson(density, x=omega))
    outside = np.where((omega < low) | (omega > high), density, 0.0)
    return float(simpson(outside, x=omega)) / total if total > 0 else 0.0
