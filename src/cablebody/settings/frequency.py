"""The ``[frequency]`` section of a case: which frequencies, and how the cable is linearised.

Frequencies are given as a ``range`` (two ends) with a ``count`` and a ``spacing``, or as a
list of ``values``. Each may be a number (rad/s), a string with units of angular frequency
(``"0.5 rad/s"``, ``"30 rpm"``), of frequency (``"0.1 Hz"``: times 2 pi) or of time, read
as a wave *period* (``"12 s"``: 2 pi / T)::

    [frequency]
    range = ["25 s", "3 s"]      # periods
    count = 200
    spacing = "log"
"""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, model_validator

from ..units import Length, UnitError, registry

__all__ = ["FrequencySettings", "angular_frequency"]


def angular_frequency(value: Any) -> float:
    """A frequency, angular frequency or period as an angular frequency, rad/s.

    Raises
    ------
    UnitError
        If the value is none of these, or not positive and finite.
    """
    expected = 'a frequency such as "0.5 rad/s", "0.1 Hz" or a period "10 s"'
    if isinstance(value, bool):
        raise UnitError(f"expected {expected}, got {value!r}")
    if isinstance(value, (int, float)):
        omega = float(value)
    elif isinstance(value, str):
        try:
            quantity = registry().Quantity(value.strip())
        except Exception:
            raise UnitError(f"expected {expected}, got {value!r} (not a quantity)") from None
        dimensionality = quantity.dimensionality
        if dimensionality == registry().second.dimensionality:
            period = float(quantity.to("s").magnitude)
            omega = 2 * math.pi / period if period != 0 else math.inf
        elif dimensionality == (1 / registry().second).dimensionality:
            if "hertz" in str(quantity.units):
                omega = 2 * math.pi * float(quantity.to("Hz").magnitude)
            else:
                omega = float(quantity.to("rad/s").magnitude)
        else:
            raise UnitError(f"expected {expected}, got {value!r} (dimension {dimensionality})")
    else:
        raise UnitError(f"expected {expected}, got {value!r}")
    if not (math.isfinite(omega) and omega > 0):
        raise UnitError(f"expected {expected} (positive), got {value!r}")
    return omega


AngularFrequency = Annotated[float, BeforeValidator(angular_frequency)]


class FrequencySettings(BaseModel):
    """Frequencies and linearisation of a frequency response (``[frequency]``).

    Parameters
    ----------
    range : (low, high), optional
        Ends of the band, each a number (rad/s) or a string in rad/s, Hz or a period.
    count : int
        Frequencies in the band (default 100).
    spacing : "linear" or "log"
    values : list, optional
        Explicit frequencies instead of a ``range``.
    method : "magnus", "segments" or "ode"
        Transfer along the cable (:class:`cablebody.linear.LinearCable`): the exact ODE to
        ``rtol`` (sixth-order Magnus, default; ``ode`` uses ``solve_ivp``) or DeLaurier's
        constant-coefficient ``segments``.
    segments : int
        Number of segments of the ``segments`` method and of the equivalent linearisation.
    rtol : float
        Relative accuracy of the force operators (``magnus``, ``ode``).
    points : int
        Stations along the cable at which dynamic tension and angle are reported.
    drag : "auto", "jacobian", "breslin" or "equivalent"
        Linearisation of the drag (:mod:`cablebody.linear.drag`). ``equivalent`` iterates
        an amplitude-dependent linearisation to the response to a top motion of
        ``amplitude`` (without a buoy) or to waves of ``wave_amplitude`` (with one).
        ``auto`` (default): ``equivalent`` in still water, where the derivatives of a
        quadratic drag about zero velocity vanish and the Jacobian would leave the line
        with no damping at all; ``jacobian`` in a stream.
    amplitude : m
        Amplitude of the imposed top motion for ``drag = "equivalent"`` (default 1 m: give
        the motion the line will see; the damping grows with it).
    wave_amplitude : m
        Wave amplitude for ``drag = "equivalent"`` with a ``[buoy]`` (default 1 m).
    rotating_stream : bool
        Breslin's added-mass force of the turning stream (App. A eq. A21; default off).
    wall_tension : bool
        String the cable with the wall tension (Breslin's Table 1, as he computed) instead
        of the effective tension (Table 2, with the static-pressure curvature terms;
        default, consistent with the statics).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    range: tuple[AngularFrequency, AngularFrequency] | None = None
    count: int = Field(default=100, ge=1, le=100_000)
    spacing: Literal["linear", "log"] = "linear"
    values: tuple[AngularFrequency, ...] | None = None
    # the keys of cablebody.linear.TRANSFERS (a test keeps them equal; the models layer
    # does not import the linear cable)
    method: Literal["magnus", "segments", "ode"] = "magnus"
    segments: int = Field(default=64, ge=1, le=100_000)
    rtol: float = Field(default=1e-8, ge=1e-13, lt=1e-2)
    points: int = Field(default=33, ge=2, le=10_000)
    drag: Literal["auto", "jacobian", "breslin", "equivalent"] = "auto"
    amplitude: Length = Field(default=1.0, gt=0)
    wave_amplitude: Length = Field(default=1.0, gt=0)
    rotating_stream: bool = False
    wall_tension: bool = False

    @model_validator(mode="after")
    def _one_way(self):
        if (self.range is None) == (self.values is None):
            raise ValueError("give the frequencies as a 'range' (with 'count') or as 'values'")
        if self.values is not None and len(self.values) == 0:
            raise ValueError("'values' is empty")
        return self

    def angular_frequencies(self) -> np.ndarray:
        """The frequencies, rad/s, ascending."""
        if self.values is not None:
            return np.sort(np.asarray(self.values, float))
        low, high = sorted(self.range)
        if self.spacing == "log":
            return np.geomspace(low, high, self.count)
        return np.linspace(low, high, self.count)
