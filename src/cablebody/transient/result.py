"""The result of a transient run: histories of the cable's shape and tension.

Every array is ordered as the statics orders the cable: nodes from the free end (index 0,
``s = 0``) to the towing point (index ``n``, ``s = L``), elements likewise; angles are
those of the tangent pointing from the bottom to the top, from +x. The top tension is the
pull of the towing point on the cable (its magnitude and its horizontal and vertical
components), which includes the loads on the half element the ship carries directly.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from .._frozen import freeze_arrays

if TYPE_CHECKING:
    import xarray as xr

    from ..case import Case
    from ..settings.simulation import SimulationSettings

__all__ = ["History", "SlackEvent", "TransientResult", "settling_time"]


@dataclass(frozen=True)
class SlackEvent:
    """A crossing of zero tension.

    Attributes
    ----------
    time : float
        When, s.
    element : int
        Which element, counted from the free end (0) as in the result arrays.
    arc_length : float
        Arc length of that element's mid-point from the free end, m.
    going_slack : bool
        True when the tension falls through zero, False when it recovers.
    """

    time: float
    element: int
    arc_length: float
    going_slack: bool

    def describe(self, elements: int, length: float) -> str:
        """One line: when, where, which way."""
        below_top = length - self.arc_length
        what = "goes slack" if self.going_slack else "is taut again"
        return (
            f"the cable {what} at t = {self.time:.6g} s in element {self.element + 1} of "
            f"{elements} from the free end (s = {self.arc_length:.4g} m, "
            f"{below_top:.4g} m along the cable from the towing point)"
        )


def settling_time(time: np.ndarray, values: np.ndarray, band: float = 0.01) -> float:
    """When ``values`` last enters and then stays within ``band`` (relative) of its last value.

    Linear interpolation between the last sample outside the band and the next gives the
    entry time; 0 if the history never leaves the band.

    Parameters
    ----------
    time, values : ndarray, shape (m,)
    band : float
        Relative half-width of the band around the final value.
    """
    final = values[-1]
    width = band * abs(final)
    outside = np.flatnonzero(np.abs(values - final) > width)
    if outside.size == 0:
        return float(time[0])
    last = outside[-1]
    if last == len(values) - 1:  # pragma: no cover - the final value is inside its band
        return float(time[-1])
    t0, t1 = time[last], time[last + 1]
    d0, d1 = abs(values[last] - final), abs(values[last + 1] - final)
    fraction = (d0 - width) / (d0 - d1) if d0 != d1 else 1.0
    return float(t0 + fraction * (t1 - t0))


class History:
    """What every transient result gives, whichever model ran it: the top tension's
    magnitude and angle, the summary of ``cablebody transient --json``, the plots.

    A result class provides ``case``, ``time``, ``top_tension_x``, ``top_tension_y``,
    ``top_tension_z`` (the pull of the top support on the line, N), ``tension`` (element
    mid-points, N), ``slack_events``, ``snap_events``, ``min_seabed_clearance``, ``method``,
    ``elements``, and the arrays the plots read (``angle``, ``x``, ``z``, ``x_earth``,
    ``ship_speed``, ``element_arc_length``).
    """

    @property
    def top_tension(self) -> np.ndarray:
        """Magnitude of the top tension, N, shape (m,)."""
        return np.hypot(np.hypot(self.top_tension_x, self.top_tension_y), self.top_tension_z)

    @property
    def top_angle(self) -> np.ndarray:
        """Angle of the top tension from the horizontal, rad, (m,): from +x in the statics'
        convention, ``atan2(T_z, T_x)``, while it stays in the x-z plane; its elevation
        above the horizontal, ``atan2(T_z, hypot(T_x, T_y))``, once it leaves it."""
        if not np.any(self.top_tension_y):
            return np.arctan2(self.top_tension_z, self.top_tension_x)
        return np.arctan2(self.top_tension_z, np.hypot(self.top_tension_x, self.top_tension_y))

    @property
    def max_tension(self) -> float:
        """The largest tension anywhere in the line over the run, N."""
        return float(max(np.max(self.tension), np.max(self.top_tension)))

    def summary(self) -> dict[str, Any]:
        """The keys of ``cablebody transient --json`` (SI: N, rad, m, s): the top tension's
        final value, angle and range, the settling time, the largest tension anywhere, the
        final lateral top tension, the slack and snap events, the lowest seabed clearance
        (None without a seabed)."""
        top = self.top_tension
        return {
            "final_top_tension": float(top[-1]),
            "final_top_angle": float(self.top_angle[-1]),
            "max_top_tension": float(top.max()),
            "min_top_tension": float(top.min()),
            "settling_time": settling_time(self.time, top),
            "end_time": float(self.time[-1]),
            "elements": self.elements,
            "method": self.method,
            "slack_events": sum(event.going_slack for event in self.slack_events),
            "max_tension": self.max_tension,
            "top_tension_y": float(self.top_tension_y[-1]),
            "snap_events": [
                {"time": e.time, "arc_length": e.arc_length, "peak_tension": e.peak_tension}
                for e in self.snap_events
            ],
            "min_seabed_clearance": self.min_seabed_clearance,
        }

    def event_lines(self) -> list[str]:
        """The events in words, one line each: slack, every snap, seabed contact."""
        lines = []
        going = [event for event in self.slack_events if event.going_slack]
        if going:
            first = going[0]
            lines.append(
                f"warning: {len(going)} element(s) went slack, the first at t = "
                f"{first.time:.6g} s, s = {first.arc_length:.4g} m from the bottom end"
            )
        lines += [
            f"snap at t = {e.time:.6g} s, s = {e.arc_length:.4g} m: peak tension "
            f"{e.peak_tension:.6g} N at t = {e.peak_time:.6g} s, s = {e.peak_arc_length:.4g} m"
            for e in self.snap_events
        ]
        if self.contact_events:
            down = sum(event.touching for event in self.contact_events)
            lines.append(
                f"seabed: {down} touch-down(s), {len(self.contact_events) - down} lift-off(s)"
            )
        return lines

    def _repr_html_(self) -> str:
        """The summary as an HTML table, for Jupyter (:func:`cablebody.io.html.to_html`)."""
        from ..io.html import to_html

        return to_html(self)

    def plot(self, ax=None, kind: str = "overview", **kwargs):
        """Draw the run with :mod:`cablebody.plotting.transient`; writes nothing.

        Parameters
        ----------
        ax : matplotlib Axes or Figure, optional
            Where to draw; a new pyplot figure if not given. The overview needs a Figure:
            given a single Axes, it draws the top tension there (``kind="top_tension"``).
        kind : {"overview", "top_tension", "angles", "snapshots"}
            ``"overview"``: the three panels on one figure
            (:func:`~cablebody.plotting.transient.plot_transient`), returns an array of
            three Axes; the others one Axes each: top tension and tow speed against time
            (:func:`~cablebody.plotting.transient.plot_top_tension`), element angles
            (:func:`~cablebody.plotting.transient.plot_angles`), line shapes at chosen
            times (:func:`~cablebody.plotting.transient.plot_snapshots`, ``times=``).
        **kwargs
            Passed to that function (e.g. ``title="case name"``, ``times=[0, 200]``).
        """
        from ..plotting import transient as plots

        functions = {
            "overview": plots.plot_transient,
            "top_tension": plots.plot_top_tension,
            "angles": plots.plot_angles,
            "snapshots": plots.plot_snapshots,
        }
        if kind not in functions:
            raise ValueError(f"kind must be one of {', '.join(functions)}, got {kind!r}")
        if kind == "overview" and hasattr(ax, "plot"):  # one Axes: the one-panel history
            kind = "top_tension"
            kwargs.pop("times", None)
        return functions[kind](self, ax=ax, **kwargs)


@dataclass(frozen=True)
class TransientResult(History):
    """Histories of a towed cable while the ship changes speed.

    Attributes
    ----------
    case : Case
    settings : SimulationSettings
        What was run (elements, tolerances, method).
    time : ndarray, shape (m,), s
    ship_speed, ship_distance : ndarray, shape (m,), m/s and m
        Tow speed and distance run since ``t = 0``.
    angle, angular_rate : ndarray, shape (m, n), rad and rad/s
        Element angles and their rates, elements from the free end up.
    tension : ndarray, shape (m, n), N
        Effective tension at each element's mid-point.
    x, z : ndarray, shape (m, n + 1), m
        Node positions in the ship frame (the towing point stays at the tow's ``point``),
        nodes from the free end up.
    top_tension_x, top_tension_z : ndarray, shape (m,), N
        Horizontal and vertical components of the top tension.
    slack_events : tuple of SlackEvent
        Zero-tension crossings (only with ``slack = "warn"``; an error stops the run).
    method : str
        The ``solve_ivp`` method used.
    evaluations : dict
        ``nfev``, ``njev``, ``nlu`` (right-hand sides, Jacobians, LU factorisations).
    wall_time : float
        Seconds the integration took (for information; not part of the physics).
    """

    case: Case
    settings: SimulationSettings
    time: np.ndarray
    ship_speed: np.ndarray
    ship_distance: np.ndarray
    angle: np.ndarray
    angular_rate: np.ndarray
    tension: np.ndarray
    x: np.ndarray
    z: np.ndarray
    top_tension_x: np.ndarray
    top_tension_z: np.ndarray
    slack_events: tuple[SlackEvent, ...] = ()
    method: str = ""
    evaluations: dict[str, int] = field(default_factory=dict)
    wall_time: float = float("nan")

    def __post_init__(self):
        freeze_arrays(self)

    # ----------------------------------------------------------------- sizes and axes
    @property
    def elements(self) -> int:
        return self.angle.shape[1]

    @property
    def node_arc_length(self) -> np.ndarray:
        """Arc length of each node from the free end, m, shape (n + 1,)."""
        return np.linspace(0.0, self.case.cable.length, self.elements + 1)

    @property
    def element_arc_length(self) -> np.ndarray:
        """Arc length of each element's mid-point from the free end, m, shape (n,)."""
        nodes = self.node_arc_length
        return 0.5 * (nodes[:-1] + nodes[1:])

    # ----------------------------------------------------------------- derived histories
    @property
    def top_tension_y(self) -> np.ndarray:
        """The planar model's lateral top tension: zero, N, shape (m,)."""
        return np.zeros_like(self.top_tension_x)

    @property
    def position(self) -> np.ndarray:
        """Node positions ``(x, y, z)`` in the ship frame, m, shape (m, n + 1, 3)."""
        return np.stack([self.x, np.zeros_like(self.x), self.z], axis=-1)

    @property
    def top_position(self) -> np.ndarray:
        """The towing point in the ship frame, m, shape (m, 3)."""
        return self.position[:, -1]

    @property
    def joints(self) -> tuple:
        """The uniform cable has no joints or attachments."""
        return ()

    @property
    def joint_tension(self) -> np.ndarray:
        """Tension below and above each joint: none, shape (m, 0, 2)."""
        return np.zeros((len(self.time), 0, 2))

    #: The linked-element model has no stretch, seabed or snap (slack is an error or a
    #: warning with its events).
    snap_events = ()
    contact_events = ()
    min_seabed_clearance = None

    @property
    def x_earth(self) -> np.ndarray:
        """Node positions along x in the earth frame (origin: the towing point at t = 0)."""
        return self.x + self.ship_distance[:, None]

    @property
    def effort(self) -> str:
        """What the integration cost, in words."""
        return f"{self.evaluations.get('nfev', 0)} right-hand sides"

    def event_lines(self) -> list[str]:
        """Each zero-tension crossing in words (a warning: the model carried compression)."""
        length = self.case.cable.length
        return ["warning: " + event.describe(self.elements, length) for event in self.slack_events]

    # ----------------------------------------------------------------- output
    def to_dataset(self) -> xr.Dataset:
        """The histories as an :class:`xarray.Dataset` over time, node and element."""
        from ..io.transient import transient_dataset

        return transient_dataset(self)
