"""The result of a lumped-mass run: histories of the line's shape, tensions and end forces,
and what happened (slack, snap, seabed contact).

Arrays are ordered as the statics orders the line: nodes from the bottom end (node 0,
``s = 0``) to the top, elements likewise. Positions are in the supports' frame (the
earth for anchored lines, the ship's translating frame for a towed one). The top force is
the pull of the top support (the fairlead, the towing point, or the tethered body) on the
line, N; the bottom force that of the anchor or the towed body.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ..._frozen import freeze_arrays
from .events import ContactEvent, SlackEvent, SnapEvent
from .model import Joint, LumpedLine
from .settings import LumpedSettings

if TYPE_CHECKING:
    import xarray as xr

    from ...case import Case

__all__ = ["LumpedResult", "Record", "harmonic_amplitude"]


class Record:
    """The stored states of a run, appended step by step."""

    def __init__(self):
        self.time, self.position, self.tension = [], [], []
        self.end_tension, self.top_force, self.bottom_force = [], [], []

    @classmethod
    def start(cls, state, ev) -> Record:
        record = cls()
        record.append(state, ev)
        return record

    def append(self, state, ev) -> None:
        self.time.append(state.time)
        self.position.append(state.position.copy())
        self.tension.append(state.tension.copy())
        self.end_tension.append(np.sqrt(np.einsum("kji,kji->kj", ev.end_force, ev.end_force)))
        self.top_force.append(ev.end_force[-1, 1].copy())
        self.bottom_force.append(-ev.end_force[0, 0])


def harmonic_amplitude(time, values, omega: float) -> np.ndarray:
    """Complex amplitudes ``A`` of ``values ~ c + Re(A exp(i omega t))`` by least squares.

    Parameters
    ----------
    time : ndarray, shape (m,), s
    values : ndarray, shape (m, ...)
    omega : float, rad/s

    Returns
    -------
    ndarray, shape (...), complex
    """
    time = np.asarray(time, float)
    basis = np.stack([np.ones_like(time), np.cos(omega * time), np.sin(omega * time)], axis=1)
    flat = np.asarray(values, float).reshape(len(time), -1)
    coefficients = np.linalg.lstsq(basis, flat, rcond=None)[0]
    amplitude = coefficients[1] - 1j * coefficients[2]
    return amplitude.reshape(np.shape(values)[1:])


@dataclass(frozen=True)
class LumpedResult:
    """Histories of a lumped-mass run.

    Attributes
    ----------
    case : Case
    model : LumpedLine
        The discretised line (node and element arc lengths, joints, properties).
    settings : LumpedSettings
    time : ndarray, shape (m,), s
    position : ndarray, shape (m, n + 1, 3), m
        Node positions in the supports' frame.
    tension : ndarray, shape (m, n), N
        Effective tension of each element (its mid-point).
    end_tension : ndarray, shape (m, n, 2), N
        Tension at each element's bottom and top end: the mid-point tension with half the
        element's loads and inertia.
    top_force, bottom_force : ndarray, shape (m, 3), N
        The pull of the top support (or tethered body) and of the bottom support (or
        towed body) on the line: the force across its end element's outer end (a point
        load at the end node itself is not in it).
    slack_events, snap_events, contact_events : tuple
        :class:`SlackEvent`, :class:`SnapEvent`, :class:`ContactEvent`, in time order.
    min_seabed_clearance : float or None
        The lowest height of any node above the seabed over the run (negative: the
        contact's penetration), m; None without a seabed.
    statistics : dict
        ``steps``, ``rejected``, ``newton_iterations``, ``static_iterations``.
    """

    case: Case
    model: LumpedLine = field(repr=False)
    settings: LumpedSettings
    time: np.ndarray
    position: np.ndarray = field(repr=False)
    tension: np.ndarray = field(repr=False)
    end_tension: np.ndarray = field(repr=False)
    top_force: np.ndarray = field(repr=False)
    bottom_force: np.ndarray = field(repr=False)
    slack_events: tuple[SlackEvent, ...] = ()
    snap_events: tuple[SnapEvent, ...] = ()
    contact_events: tuple[ContactEvent, ...] = ()
    min_seabed_clearance: float | None = None
    statistics: dict[str, int] = field(default_factory=dict)

    def __post_init__(self):
        freeze_arrays(self)

    @classmethod
    def build(cls, case, model, settings, record, log, min_seabed_clearance, statistics):
        """The result from a run's :class:`Record` and :class:`~.events.EventLog`."""
        return cls(
            case=case,
            model=model,
            settings=settings,
            time=np.array(record.time),
            position=np.array(record.position),
            tension=np.array(record.tension),
            end_tension=np.array(record.end_tension),
            top_force=np.array(record.top_force),
            bottom_force=np.array(record.bottom_force),
            slack_events=tuple(log.slack_events),
            snap_events=tuple(sorted(log.snap_events, key=lambda e: e.time)),
            contact_events=tuple(log.contact_events),
            min_seabed_clearance=min_seabed_clearance,
            statistics=dict(statistics),
        )

    # ----------------------------------------------------------------- derived
    @property
    def elements(self) -> int:
        return self.tension.shape[1]

    @property
    def joints(self) -> tuple[Joint, ...]:
        """Every section joint and attachment, bottom to top."""
        return self.model.joints

    @property
    def top_tension(self) -> np.ndarray:
        """Magnitude of the top force, N, shape (m,)."""
        return np.linalg.norm(self.top_force, axis=1)

    @property
    def joint_tension(self) -> np.ndarray:
        """Tension just below and just above each joint, N, shape (m, joints, 2) (NaN where
        the joint is an end of the line)."""
        out = np.full((len(self.time), len(self.joints), 2), np.nan)
        for j, joint in enumerate(self.joints):
            if joint.node > 0:
                out[:, j, 0] = self.end_tension[:, joint.node - 1, 1]
            if joint.node < self.elements:
                out[:, j, 1] = self.end_tension[:, joint.node, 0]
        return out

    def harmonic(self, omega: float, since: float = 0.0) -> np.ndarray:
        """Complex amplitude of the top force at ``omega`` over ``t >= since``, (3,), N:
        ``top_force ~ mean + Re(A exp(i omega t))``."""
        keep = self.time >= since
        return harmonic_amplitude(self.time[keep], self.top_force[keep], omega)

    def summary(self) -> dict[str, Any]:
        """The run's key numbers in SI (N, m, s)."""
        top = self.top_tension
        half_range = 0.5 * (self.top_force.max(axis=0) - self.top_force.min(axis=0))
        peaks = [event.peak_tension for event in self.snap_events]
        return {
            "final_top_tension": float(top[-1]),
            "max_top_tension": float(top.max()),
            "min_top_tension": float(top.min()),
            "max_tension": float(max(self.tension.max(), self.end_tension.max())),
            "top_force_amplitude": float(0.5 * (top.max() - top.min())),
            "top_force_amplitude_x": float(half_range[0]),
            "top_force_amplitude_y": float(half_range[1]),
            "top_force_amplitude_z": float(half_range[2]),
            "snap_events": len(self.snap_events),
            "max_snap_tension": float(max(peaks)) if peaks else None,
            "slack_events": sum(event.going_slack for event in self.slack_events),
            "min_seabed_clearance": self.min_seabed_clearance,
            "end_time": float(self.time[-1]),
            "elements": self.elements,
            "steps": int(self.statistics.get("steps", 0)),
        }

    def to_dataset(self) -> xr.Dataset:
        """The histories as an :class:`xarray.Dataset` over time, node, element and joint,
        units in attrs (:func:`.dataset.lumped_dataset`)."""
        from .dataset import lumped_dataset

        return lumped_dataset(self)
