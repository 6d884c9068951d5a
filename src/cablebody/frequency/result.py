"""The result of a frequency response: force operators, and RAOs when the case has a buoy."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from .._frozen import freeze_arrays
from ..case import Case
from ..errors import InputError
from ..statics.result import StaticsResult
from .coupling import BuoyResponse
from .operators import CableOperators, complex_json
from .sea import SeaStateResponse

__all__ = ["QUASI_STATIC_TOLERANCES", "FrequencyResult", "QuasiStaticBand"]

OPERATOR_KEYS = ("dX_dxdot", "dX_dzdot", "dZ_dxdot", "dZ_dzdot")


@dataclass(frozen=True)
class QuasiStaticBand:
    """Up to what frequency the static stiffness stands for the dynamic operator.

    Breslin's conjecture is that the force operators equal the static stiffness "in the
    wave range of practical interest"; this says where, for one line. The deviation at a
    frequency is the largest entry of ``|K(i omega) - K0|``, each entry scaled by
    ``sqrt(|K0_ii K0_jj|)`` (so surge and heave are each judged against their own
    stiffness, however different the two are), ``K`` the impedance and ``K0`` its
    ``omega -> 0`` limit.

    Attributes
    ----------
    tolerance : float
        The relative deviation allowed (0.05: 5 %).
    omega : float or None
        The first frequency at which the deviation reaches ``tolerance`` (linear between
        the computed frequencies), rad/s; the highest computed frequency when it is never
        reached (``beyond_range``); None when the lowest computed frequency already
        deviates more (``below_range``).
    beyond_range, below_range : bool
    """

    tolerance: float
    omega: float | None
    beyond_range: bool = False
    below_range: bool = False

    @classmethod
    def of(
        cls, omega: np.ndarray, impedance: np.ndarray, static: np.ndarray, tolerance: float
    ) -> QuasiStaticBand:
        scale = np.sqrt(np.abs(np.outer(np.diag(static), np.diag(static))))
        scale = np.where(scale > 0, scale, np.max(np.abs(static)) or 1.0)
        deviation = np.max(np.abs(impedance - static[None]) / scale[None], axis=(1, 2))
        outside = np.flatnonzero(deviation >= tolerance)
        if outside.size == 0:
            return cls(tolerance, float(omega[-1]), beyond_range=True)
        first = int(outside[0])
        if first == 0:
            return cls(tolerance, None, below_range=True)
        low, high = deviation[first - 1], deviation[first]
        fraction = (tolerance - low) / (high - low)
        below, above = omega[first - 1], omega[first]
        return cls(tolerance, float(below + fraction * (above - below)))

    def summary(self) -> float | None:
        """The limit in rad/s, or None when it lies below the computed frequencies."""
        return self.omega

    def describe(self) -> str:
        """``"0.123 rad/s"``, ``"beyond 2 rad/s (the highest computed)"``, or ``"below ..."``."""
        if self.below_range:
            return "below the lowest computed frequency"
        if self.beyond_range:
            return f"beyond {self.omega:.4g} rad/s (the highest computed)"
        return f"{self.omega:.4g} rad/s"


#: The tolerances the summary reports the quasi-static band at (5 % and 1 %).
QUASI_STATIC_TOLERANCES = (0.05, 0.01)


@dataclass(frozen=True)
class FrequencyResult:
    """Breslin's force operators of a cable over frequency, and the moored buoy's response.

    Conventions: ``exp(i omega t)``; force on the top support (the buoy) by the cable;
    global ``x`` (horizontal, along the stream) and ``z`` (up); pitch about +y (turning
    +z towards +x); tensions are effective tensions.

    Attributes
    ----------
    case : Case
    equilibrium : StaticsResult
    cable : CableOperators
        ``impedance`` (per displacement, N/m), ``velocity_operators`` (N s/m), top
        tension and angle, and the dynamic state along the cable.
    buoy : BuoyResponse or None
        RAOs, attachment motion, top tension per unit wave amplitude, altered matrix.
    natural_frequencies : ndarray, shape (3,), or None
        Undamped coupled natural frequencies of the buoy on its cable (eq. 90), rad/s.
    heave_natural_frequency : float or None
        Breslin's uncoupled heave frequency (eq. 90 with heave alone), rad/s.
    drag : str
        The drag linearisation used (``"auto"`` resolved: ``"equivalent"`` in still water).
    sea : SeaStateResponse or None
        With ``[waves]``: the responses' spectra and statistics in that sea
        (:mod:`cablebody.frequency.sea`).
    """

    case: Case
    equilibrium: StaticsResult
    cable: CableOperators
    buoy: BuoyResponse | None
    natural_frequencies: np.ndarray | None
    heave_natural_frequency: float | None
    drag: str
    sea: SeaStateResponse | None = None

    def __post_init__(self):
        freeze_arrays(self)

    @property
    def omega(self) -> np.ndarray:
        """Frequencies, rad/s."""
        return self.cable.omega

    @property
    def drag_amplitude(self) -> float | None:
        """The motion the equivalent linearisation is taken at, m: the top motion's
        amplitude (without a buoy) or the wave amplitude (with one); None for the others."""
        if self.drag != "equivalent":
            return None
        settings = self.case.frequency
        return settings.amplitude if self.buoy is None else settings.wave_amplitude

    def describe_drag(self) -> str:
        """``"jacobian"``, or ``"equivalent at a 1 m top motion"`` (``"... 1 m waves"``)."""
        amplitude = self.drag_amplitude
        if amplitude is None:
            return self.drag
        motion = "top motion" if self.buoy is None else "waves"
        return f"equivalent at {amplitude:g} m {motion}"

    @property
    def velocity_operators(self) -> np.ndarray:
        """``dF/d(velocity)`` (n, 2, 2), N s/m: rows X, Z; columns xdot, zdot."""
        return self.cable.velocity_operators

    @property
    def impedance(self) -> np.ndarray:
        """``dF/d(displacement)`` (n, 2, 2), N/m."""
        return self.cable.impedance

    def quasi_static_band(self, tolerance: float = 0.05) -> QuasiStaticBand:
        """Up to what frequency the quasi-static stiffness (what a static mooring tool
        gives) is within ``tolerance`` of the dynamic operator (:class:`QuasiStaticBand`).

        Parameters
        ----------
        tolerance : float
            Relative deviation, e.g. 0.05 for 5 %.
        """
        if not 0 < tolerance < 1:
            raise InputError(f"quasi_static_band: tolerance must be in (0, 1), got {tolerance!r}")
        return QuasiStaticBand.of(
            self.omega, self.impedance, self.cable.static_impedance, tolerance
        )

    def summary(self) -> dict[str, Any]:
        """The JSON of ``cablebody frequency --json``: ``{"frequencies": [...]}``."""
        entries = []
        operators = self.velocity_operators
        for i, omega in enumerate(self.omega):
            entry: dict[str, Any] = {"omega": float(omega)}
            for key, (row, column) in zip(OPERATOR_KEYS, np.ndindex(2, 2), strict=True):
                entry[key] = complex_json(operators[i, row, column])
            entry["top_tension_per_x"] = complex_json(self.cable.top_tension[i, 0])
            entry["top_tension_per_z"] = complex_json(self.cable.top_tension[i, 1])
            if self.buoy is not None:
                entry["rao"] = {
                    name: complex_json(self.buoy.rao[i, k])
                    for k, name in enumerate(("surge", "heave", "pitch"))
                }
                entry["top_tension_per_wave_amplitude"] = complex_json(self.buoy.top_tension[i])
            entries.append(entry)
        out: dict[str, Any] = {
            "units": {
                "omega": "rad/s",
                "force_velocity_derivatives": "N s/m (force on the top support by the cable)",
                "top_tension_per_x": "N/m",
                "rao": "m/m (surge, heave), rad/m (pitch)",
                "top_tension_per_wave_amplitude": "N/m",
            },
            "drag_linearisation": self.drag,
            "drag_amplitude": self.drag_amplitude,  # m, None unless equivalent
            "frequencies": entries,
            # rad/s (None: below the lowest computed frequency); "_beyond_range": never
            # reached within the computed frequencies.
            "quasi_static_band": {
                f"{100 * t:g}%": self.quasi_static_band(t).summary()
                for t in QUASI_STATIC_TOLERANCES
            },
            "quasi_static_band_beyond_range": any(
                self.quasi_static_band(t).beyond_range for t in QUASI_STATIC_TOLERANCES
            ),
        }
        if self.natural_frequencies is not None:
            out["natural_frequencies"] = [
                None if not np.isfinite(w) else float(w) for w in self.natural_frequencies
            ]
            out["heave_natural_frequency"] = self.heave_natural_frequency
        if self.sea is not None:
            out["sea_state"] = self.sea.summary()
        return out

    def _repr_html_(self) -> str:
        """The summary as an HTML table, for Jupyter (:func:`cablebody.io.html.to_html`)."""
        from ..io.html import to_html

        return to_html(self)

    def to_dataset(self):
        """The result as an :class:`xarray.Dataset` over ``omega``, complex amplitudes
        complex (:func:`cablebody.io.write_netcdf` splits them for the file)."""
        from ..io.frequency import frequency_dataset

        return frequency_dataset(self)

    def plot(self, ax=None, kind: str = "force_operators", **kwargs):
        """Draw the result with :mod:`cablebody.plotting.frequency`; writes nothing.

        Parameters
        ----------
        ax : Axes, sequence of two Axes or Figure, optional
            Where to draw; a new pyplot figure if not given. A single Axes gets the
            amplitude panel alone (force operators, RAOs).
        kind : {"force_operators", "spring_rates", "raos"}
            The force operators' amplitude and phase
            (:func:`~cablebody.plotting.frequency.plot_operators`), the normalised spring
            rates (Breslin Fig. 2, :func:`~cablebody.plotting.frequency.plot_spring_rates`)
            or, with a buoy, its RAOs (:func:`~cablebody.plotting.frequency.plot_raos`).
        **kwargs
            Passed to that function (e.g. ``title="case name"``).

        Returns
        -------
        ndarray of matplotlib Axes
            The panels drawn (two; one for a single given Axes). To write the files,
            as ``cablebody frequency --plot DIR`` does:
            ``result.plot(kind=k)[0].figure.savefig(...)`` for each ``k`` in
            :func:`~cablebody.plotting.frequency.frequency_plot_kinds`.
        """
        from ..plotting import frequency as plots

        functions = {
            "force_operators": plots.plot_operators,
            "spring_rates": plots.plot_spring_rates,
            "raos": plots.plot_raos,
        }
        if kind not in functions:
            raise ValueError(f"kind must be one of {', '.join(functions)}, got {kind!r}")
        return functions[kind](self, ax=ax, **kwargs)
