"""Prescribed motion of a line's top end (fairlead or towing point): ``[motion]``.

The top end moves about its static position by a displacement ``d(t) = (surge, sway,
heave)``, each component a harmonic, a sum of harmonics, or a table::

    [motion]
    heave = { amplitude = "0.15 m", period = "12 s", phase = "0 deg" }
    surge = [ { amplitude = "1 m", period = "60 s" }, { amplitude = "0.2 m", period = "9 s" } ]
    sway = { time = ["0 s", "10 s", "20 s"], value = ["0 m", "0.5 m", "0 m"] }
    ramp = "24 s"

A harmonic is ``A cos(2 pi t / T + phase)``: the real part of ``A e^{i phase} e^{i omega t}``,
the frequency domain's convention, so its complex amplitude is ``A e^{i phase}``. A table is
interpolated by a monotone cubic (PCHIP) and held at its end values. Surge, sway and heave
are along the earth's x, y and z axes.

With ``[waves]`` and ``[rao]`` in the case, ``sea = { seed = 1, harmonics = 200 }`` adds the
top end's response to that sea: one realisation of the random sea as a sum of
``harmonics`` harmonics (:class:`SeaMotion`), each wave component moving the top end
through the RAO::

    [motion]
    sea = { seed = 7 }

``ramp`` multiplies the displacement by a half-cosine rising from 0 to 1 over its duration,
so that the motion starts from rest at the static position (without it a harmonic with
``cos(phase) != 0`` would jump at ``t = 0``). Unless given it lasts the longest harmonic
period (0 for tables only, which start where they start); ``ramp = "0 s"`` turns it off.
"""

from __future__ import annotations

import math
from itertools import pairwise

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from ._memo import IdentityMemo
from .units import Angle, Length, Time, bounded

__all__ = ["Harmonic", "Motion", "MotionTable", "SeaMotion"]

_MODEL = ConfigDict(extra="forbid", frozen=True)
#: Interpolants of the motion tables (kept outside the models: see :mod:`cablebody._memo`).
_SPLINES = IdentityMemo()
_Amplitude = bounded("length", 1e4)
_Period = bounded("time", 1e7)


class Harmonic(BaseModel):
    """``amplitude cos(2 pi t / period + phase)``, m."""

    model_config = _MODEL

    amplitude: _Amplitude = Field(ge=0)
    period: _Period = Field(gt=0)
    phase: Angle = 0.0

    @property
    def omega(self) -> float:
        """Angular frequency, rad/s."""
        return 2 * math.pi / self.period

    def derivatives(self, t) -> np.ndarray:
        """Displacement, velocity and acceleration at ``t`` (rows), m, m/s, m/s^2."""
        angle = self.omega * np.asarray(t, float) + self.phase
        a, w = self.amplitude, self.omega
        return np.array([a * np.cos(angle), -a * w * np.sin(angle), -a * w * w * np.cos(angle)])


class MotionTable(BaseModel):
    """A displacement history: ``time`` (s, increasing) and ``value`` (m) lists."""

    model_config = _MODEL

    time: tuple[Time, ...]
    value: tuple[Length, ...]

    @model_validator(mode="after")
    def _check(self):
        if len(self.time) != len(self.value) or len(self.time) < 2:
            raise ValueError(
                "a motion table needs at least two (time, value) pairs of equal length "
                f"(got {len(self.time)} times and {len(self.value)} values)"
            )
        if any(b <= a for a, b in pairwise(self.time)):
            raise ValueError(f"the table's times must increase (got {list(self.time)})")
        return self

    @property
    def _spline(self):
        return _SPLINES(self, MotionTable._interpolant)

    def _interpolant(self):
        from scipy.interpolate import PchipInterpolator

        return PchipInterpolator(self.time, self.value, extrapolate=False)

    def derivatives(self, t) -> np.ndarray:
        """Displacement, velocity and acceleration at ``t`` (rows); held beyond the table."""
        t = np.asarray(t, float)
        inside = np.clip(t, self.time[0], self.time[-1])
        spline = self._spline
        held = (t < self.time[0]) | (t > self.time[-1])
        rows = [spline(inside), spline.derivative(1)(inside), spline.derivative(2)(inside)]
        return np.array([rows[0], np.where(held, 0.0, rows[1]), np.where(held, 0.0, rows[2])])


Component = Harmonic | tuple[Harmonic, ...] | MotionTable | None


class SeaMotion(BaseModel):
    r"""One realisation of the case's random sea (``[waves]``) moving the top end through
    the case's ``[rao]``.

    The spectrum's band (:meth:`~cablebody.waves.WaveSpectrum.grid`: a fifth of the peak
    frequency to ten times it) is cut into ``harmonics`` bins, geometrically; in bin ``k``
    of width :math:`\Delta\omega_k` a wave component of a frequency drawn uniformly in the
    bin and a phase :math:`\varepsilon_k` drawn uniformly in :math:`[0, 2\pi)` (both from
    ``seed``) has the amplitude :math:`a_k = \sqrt{2 S(\omega_k) \Delta\omega_k}`, so that
    the elevation's variance :math:`\sum a_k^2 / 2` is the spectrum's :math:`m_0` (the
    random-phase model; the drawn frequencies keep the record from repeating within
    :math:`2\pi/\Delta\omega`). The top end moves by
    :math:`\mathrm{Re}(\mathrm{RAO}(\omega_k)\, a_k e^{i(\omega_k t + \varepsilon_k)})`
    along each axis: a harmonic of the motion (those below 1e-6 of an axis's largest are
    left out).

    Attributes
    ----------
    seed : int
        Of the random frequencies and phases (the same seed gives the same sea).
    harmonics : int
        Wave components.
    """

    model_config = _MODEL

    seed: int = Field(default=0, ge=0)
    harmonics: int = Field(default=200, ge=10, le=5000)

    def components(self, spectrum, rao) -> tuple[tuple[Harmonic, ...], ...]:
        """The (surge, sway, heave) harmonics of this realisation, m."""
        rng = np.random.default_rng(self.seed)
        edges = spectrum.grid(self.harmonics + 1)
        width = np.diff(edges)
        omega = edges[:-1] + width * rng.uniform(size=width.size)
        phase = rng.uniform(0.0, 2.0 * math.pi, size=width.size)
        amplitude = np.sqrt(2.0 * np.asarray(spectrum.density(omega), float) * width)
        transfer = rao.transfer(omega)  # (k, 3) complex, m/m
        out = []
        for axis in range(3):
            motion = transfer[:, axis] * amplitude
            # components a million times below the largest add nothing but cost
            keep = np.abs(motion) > 1e-6 * np.max(np.abs(motion), initial=0.0)
            motion, omega_kept, phase_kept = motion[keep], omega[keep], phase[keep]
            terms = tuple(
                Harmonic(
                    amplitude=float(abs(m)),
                    period=float(2.0 * math.pi / w),
                    phase=float((e + np.angle(m)) % (2.0 * math.pi)),
                )
                for m, w, e in zip(motion, omega_kept, phase_kept, strict=True)
            )
            out.append(terms)
        return tuple(out)


class Motion(BaseModel):
    """Prescribed displacement of the top end about its static position (module docs).

    Parameters
    ----------
    surge, sway, heave : harmonic, list of harmonics, or table, optional
        Along x, y and z.
    ramp : s, optional
        Duration of the half-cosine start (the longest harmonic period unless given).
    """

    model_config = _MODEL

    surge: Component = None
    sway: Component = None
    heave: Component = None
    sea: SeaMotion | None = None
    ramp: Time | None = Field(default=None, ge=0)

    @field_validator("surge", "sway", "heave", mode="before")
    @classmethod
    def _one_form(cls, value):
        if isinstance(value, dict) and "time" in value:
            return MotionTable.model_validate(value)
        if isinstance(value, dict):
            return Harmonic.model_validate(value)
        return value

    @model_validator(mode="after")
    def _something_moves(self):
        if all(c is None for c in self.components) and self.sea is None:
            raise ValueError("give at least one of 'surge', 'sway', 'heave' and 'sea'")
        return self

    def in_sea(self, spectrum, rao) -> Motion:
        """This motion with its ``sea`` realised as harmonics of the three components
        (added to those given), for the case's ``spectrum`` and ``rao``; itself without a
        ``sea``.

        Raises
        ------
        ValueError
            When a component given as a table would have the sea added to it.
        """
        if self.sea is None:
            return self
        fields = {"ramp": self.ramp}
        for name, given, waves in zip(
            ("surge", "sway", "heave"),
            self.components,
            self.sea.components(spectrum, rao),
            strict=True,
        ):
            if isinstance(given, MotionTable) and waves:
                raise ValueError(
                    f"motion.{name}: a table cannot take the sea's motion as well (give "
                    "the sea alone, or harmonics)"
                )
            own = given if isinstance(given, tuple) else (() if given is None else (given,))
            terms = tuple(own) + waves
            fields[name] = terms if terms else None
        if all(fields[name] is None for name in ("surge", "sway", "heave")):
            raise ValueError("motion.sea: the [rao] moves the top end in no direction")
        return Motion(**fields)

    @property
    def components(self) -> tuple[Component, Component, Component]:
        return (self.surge, self.sway, self.heave)

    @property
    def harmonics(self) -> tuple[Harmonic, ...]:
        """Every harmonic of the three components."""
        out: list[Harmonic] = []
        for component in self.components:
            if isinstance(component, Harmonic):
                out.append(component)
            elif isinstance(component, tuple):
                out.extend(component)
        return tuple(out)

    @property
    def ramp_duration(self) -> float:
        """The ramp's duration, s (see the module docs)."""
        if self.ramp is not None:
            return float(self.ramp)
        return max((h.period for h in self.harmonics), default=0.0)

    def derivatives(self, t) -> np.ndarray:
        """Displacement, velocity and acceleration of the top end at times ``t``, shape
        (3, 3, len(t)) or (3, 3) for a float: ``[order, axis]``, in m, m/s, m/s^2."""
        t_array = np.atleast_1d(np.asarray(t, float))
        out = np.zeros((3, 3, t_array.size))
        for axis, component in enumerate(self.components):
            if isinstance(component, tuple):  # a sum of harmonics, in one array operation
                a, w, phase = _SPLINES(component, _harmonic_arrays)
                angle = w[:, None] * t_array[None, :] + phase[:, None]
                cos, sin = np.cos(angle), np.sin(angle)
                out[0, axis, :] += a @ cos
                out[1, axis, :] -= (a * w) @ sin
                out[2, axis, :] -= (a * w * w) @ cos
            elif component is not None:
                out[:, axis, :] += component.derivatives(t_array)
        out = _ramped(out, t_array, self.ramp_duration)
        return out[..., 0] if np.ndim(t) == 0 else out

    def displacement(self, t) -> np.ndarray:
        """``(surge, sway, heave)`` at ``t``, m."""
        return self.derivatives(t)[0]

    def velocity(self, t) -> np.ndarray:
        """Velocity of the top end at ``t``, m/s."""
        return self.derivatives(t)[1]

    def acceleration(self, t) -> np.ndarray:
        """Acceleration of the top end at ``t``, m/s^2."""
        return self.derivatives(t)[2]


def _harmonic_arrays(terms: tuple[Harmonic, ...]) -> tuple[np.ndarray, ...]:
    """Amplitudes (m), angular frequencies (rad/s) and phases (rad) of a sum of harmonics."""
    return tuple(
        np.array([getattr(h, name) for h in terms], float)
        for name in ("amplitude", "omega", "phase")
    )


def _ramped(rows: np.ndarray, t: np.ndarray, duration: float) -> np.ndarray:
    """``r(t) d(t)`` and its derivatives (product rule) for the half-cosine ramp
    ``r = (1 - cos(pi t / D)) / 2`` on ``[0, D]``, 1 after it (and 0 before ``t = 0``)."""
    if duration <= 0:
        return rows
    tau = np.clip(t / duration, 0.0, 1.0)
    inside = (t > 0) & (t < duration)
    k = math.pi / duration
    r = 0.5 * (1 - np.cos(math.pi * tau))
    dr = np.where(inside, 0.5 * k * np.sin(math.pi * tau), 0.0)
    ddr = np.where(inside, 0.5 * k * k * np.cos(math.pi * tau), 0.0)
    d, v, a = rows
    return np.array([r * d, r * v + dr * d, r * a + 2 * dr * v + ddr * d])
