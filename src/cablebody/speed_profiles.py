"""Ship speed histories V(t): constant, linear and parabolic ramps, a table, a function.

Each profile gives the tow speed ``speed(t)`` (m/s, over ground, along +x), its time
derivative ``acceleration(t)`` (m/s^2) and the distance run since ``t = 0``,
``distance(t)`` (m), plus the times where the history is not smooth (``breakpoints``), so
that the integrator can restart there instead of stepping through a kink. A profile is a
choice of the case (``[tow] speed = { profile = "linear", ... }``); :data:`SPEED_PROFILES`
is the name-to-class table. A plain speed is a :class:`ConstantSpeed`.

Vaz & Patel (1995) eqs 14a-b, with ``tau = (t - start)/duration`` in [0, 1]:

* linear:    ``V = V0 + (Vf - V0) tau``,              ``dV/dt = (Vf - V0)/T``
* parabolic: ``V = V0 + (Vf - V0) (2 tau - tau^2)``,  ``dV/dt = 2 (1 - tau)(Vf - V0)/T``

(their ``T`` is our ``duration``; before ``start`` the speed is ``initial``, after
``start + duration`` it is ``final``).
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable
from functools import lru_cache
from itertools import pairwise
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import (
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    PlainSerializer,
    SerializeAsAny,
    ValidationError,
    model_validator,
)

from .units import AngularRate, Length, Time, UnitError, bounded, to_si

#: Tow speeds above this (m/s) are refused as implausible: no towed cable moves at 1 km/s,
#: and the drag's square of such a speed overflows.
_SPEED_LIMIT = 1e3
Speed = bounded("speed", _SPEED_LIMIT)

#: How a speed table is written in a case file (shown when another spelling is tried).
_TABLE_FORM = '{ profile = "table", time = ["0 s", "100 s"], speed = ["0.566 m/s", "1.0 m/s"] }'

__all__ = [
    "SPEED_PROFILES",
    "ConstantSpeed",
    "FunctionSpeed",
    "LinearRamp",
    "ParabolicRamp",
    "ShipPath",
    "SpeedProfile",
    "TableSpeed",
    "TowSpeed",
    "Track",
    "Turn",
    "as_profile",
]


class SpeedProfile(BaseModel, ABC):
    """A tow speed history. Subclasses fill :meth:`speed`, :meth:`acceleration`.

    ``t`` may be a float or an array (s); the results have its shape.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    @abstractmethod
    def speed(self, t):
        """Tow speed at time ``t``, m/s."""

    @abstractmethod
    def acceleration(self, t):
        """``dV/dt`` at time ``t``, m/s^2 (the right-hand value at a breakpoint)."""

    def distance(self, t):
        """Distance run by the towing point since ``t = 0``, m (numerical quadrature)."""
        from scipy.integrate import quad

        times = np.atleast_1d(np.asarray(t, float))
        knots = sorted({0.0, *self.breakpoints})
        out = np.empty_like(times)
        for index, time in enumerate(times):
            inner = [k for k in knots if 0.0 < k < time] if time > 0 else []
            edges = [0.0, *inner, time] if time > 0 else [time, 0.0]
            total = sum(
                quad(lambda u: float(self.speed(u)), a, b, epsabs=0, epsrel=1e-12)[0]
                for a, b in pairwise(edges)
            )
            out[index] = total if time > 0 else -total
        return out.reshape(np.shape(t)) if np.ndim(t) else float(out[0])

    @property
    def initial_speed(self) -> float:
        """Speed at ``t = 0``, m/s: the speed of the initial equilibrium."""
        return float(self.speed(0.0))

    @property
    def breakpoints(self) -> tuple[float, ...]:
        """Times (s) where the acceleration jumps; the integration restarts there."""
        return ()


class ConstantSpeed(SpeedProfile):
    """A steady tow at ``value`` (m/s)."""

    profile: Literal["constant"] = "constant"
    value: Speed = Field(ge=0)

    def speed(self, t):
        return self.value if isinstance(t, (float, int)) else self.value + 0.0 * np.asarray(t)

    def acceleration(self, t):
        return 0.0 if isinstance(t, (float, int)) else 0.0 * np.asarray(t)

    def distance(self, t):
        return self.value * np.asarray(t, float) if np.ndim(t) else self.value * float(t)


class _Ramp(SpeedProfile):
    """From ``initial`` (m/s) to ``final`` (m/s) between ``start`` and ``start + duration``."""

    initial: Speed = Field(ge=0)
    final: Speed = Field(ge=0)
    start: Time = Field(default=0.0, ge=0)
    duration: Time = Field(gt=0)

    @property
    def breakpoints(self) -> tuple[float, ...]:
        return tuple(b for b in (self.start, self.start + self.duration) if b > 0)

    def _tau(self, t):
        return np.clip((np.asarray(t, float) - self.start) / self.duration, 0.0, 1.0)

    def _inside(self, t):
        t = np.asarray(t, float)
        return (t >= self.start) & (t < self.start + self.duration)

    @staticmethod
    @abstractmethod
    def _shape(tau):
        """Fraction of the speed change reached at ``tau``, and its ``tau`` derivative."""

    @staticmethod
    @abstractmethod
    def _shape_integral(tau):
        """``integral_0^tau shape``."""

    def speed(self, t):
        if isinstance(t, (float, int)):  # the integrator's scalar call: plain arithmetic
            tau = min(max((t - self.start) / self.duration, 0.0), 1.0)
            return self.initial + (self.final - self.initial) * self._shape(tau)[0]
        shape, _ = self._shape(self._tau(t))
        return self.initial + (self.final - self.initial) * shape

    def acceleration(self, t):
        if isinstance(t, (float, int)):
            if not self.start <= t < self.start + self.duration:
                return 0.0
            tau = (t - self.start) / self.duration
            return (self.final - self.initial) * self._shape(tau)[1] / self.duration
        _, slope = self._shape(self._tau(t))
        return np.where(self._inside(t), (self.final - self.initial) * slope / self.duration, 0.0)

    def distance(self, t):
        t = np.asarray(t, float)
        tau = self._tau(t)
        change = self.final - self.initial
        ramp = self.duration * (self.initial * tau + change * self._shape_integral(tau))
        before = self.initial * np.minimum(t, self.start)
        after = self.final * np.maximum(t - self.start - self.duration, 0.0)
        out = before + ramp + after
        return out if np.ndim(t) else float(out)


class LinearRamp(_Ramp):
    """Linear ramp (Vaz & Patel eq. 14a): constant acceleration over ``duration``."""

    profile: Literal["linear"] = "linear"

    @staticmethod
    def _shape(tau):
        return tau, 1.0 + 0.0 * tau

    @staticmethod
    def _shape_integral(tau):
        return 0.5 * tau**2


class ParabolicRamp(_Ramp):
    """Parabolic ramp (Vaz & Patel eq. 14b): the acceleration falls linearly to zero."""

    profile: Literal["parabolic"] = "parabolic"

    @staticmethod
    def _shape(tau):
        return 2 * tau - tau**2, 2 * (1 - tau)

    @staticmethod
    def _shape_integral(tau):
        return tau**2 - tau**3 / 3


class TableSpeed(SpeedProfile):
    """A measured or planned history: ``(time, speed)`` pairs, interpolated smoothly.

    Between the points the speed follows a monotone cubic (PCHIP: no overshoot between
    points, continuous acceleration); before the first time and after the last it is held.
    """

    profile: Literal["table"] = "table"
    time: tuple[Time, ...]
    speed_values: tuple[Speed, ...] = Field(alias="speed")

    model_config = ConfigDict(
        extra="forbid", frozen=True, populate_by_name=True, serialize_by_alias=True
    )

    @model_validator(mode="after")
    def _check(self):
        if len(self.time) != len(self.speed_values) or len(self.time) < 2:
            raise ValueError(
                f"a speed table needs at least two (time, speed) pairs of equal length "
                f"(got {len(self.time)} times and {len(self.speed_values)} speeds)"
            )
        if any(b <= a for a, b in zip(self.time[:-1], self.time[1:], strict=True)):
            raise ValueError(f"the table's times must increase (got {list(self.time)})")
        if any(v < 0 for v in self.speed_values):
            raise ValueError(f"the table's speeds must be >= 0 (got {list(self.speed_values)})")
        return self

    @property
    def _spline(self):
        return _pchip(self.time, self.speed_values)[0]

    @property
    def _antiderivative(self):
        return _pchip(self.time, self.speed_values)[1]

    def _clipped(self, t):
        return np.clip(np.asarray(t, float), self.time[0], self.time[-1])

    def speed(self, t):
        out = self._spline(self._clipped(t))
        return out if np.ndim(t) else float(out)

    def acceleration(self, t):
        t_array = np.asarray(t, float)
        inside = (t_array >= self.time[0]) & (t_array < self.time[-1])
        out = np.where(inside, self._spline(self._clipped(t), 1), 0.0)
        return out if np.ndim(t) else float(out)

    def distance(self, t):
        t_array = np.asarray(t, float)
        first, last = self.time[0], self.time[-1]
        anti = self._antiderivative

        def from_first(u):  # distance run since the first table time
            inside = anti(np.clip(u, first, last)) - anti(first)
            before = self.speed_values[0] * np.minimum(u - first, 0.0)
            after = self.speed_values[-1] * np.maximum(u - last, 0.0)
            return inside + before + after

        out = from_first(t_array) - from_first(0.0)
        return out if np.ndim(t) else float(out)

    @property
    def breakpoints(self) -> tuple[float, ...]:
        return tuple(b for b in (self.time[0], self.time[-1]) if b > 0)


def _callable_name(function) -> str | None:
    if function is None:
        return None
    return f"<python callable {getattr(function, '__qualname__', repr(function))}>"


#: A callable is written to JSON (a result file's ``case`` attribute) by its name.
_NAMED_IN_JSON = PlainSerializer(_callable_name, when_used="json")


@lru_cache(maxsize=64)
def _pchip(times: tuple[float, ...], speeds: tuple[float, ...]):
    """The monotone cubic through a table and its antiderivative (built once per table)."""
    from scipy.interpolate import PchipInterpolator

    spline = PchipInterpolator(np.asarray(times), np.asarray(speeds))
    return spline, spline.antiderivative()


class FunctionSpeed(SpeedProfile):
    """Any Python callable ``speed(t) -> m/s`` (from Python only, not from a case file).

    ``acceleration`` may be given as a second callable; otherwise it is the central finite
    difference of ``speed`` (step ``1e-4 s``), accurate to about 1e-8 of the speed for a
    smooth history. ``breakpoints`` lists the times (s) where the history has a kink.
    """

    profile: Literal["function"] = "function"
    function: Annotated[Callable[[float], float], _NAMED_IN_JSON]
    derivative: Annotated[Callable[[float], float] | None, _NAMED_IN_JSON] = None
    kinks: tuple[float, ...] = ()

    def speed(self, t):
        if np.ndim(t):
            return np.array([float(self.function(float(u))) for u in np.ravel(t)]).reshape(
                np.shape(t)
            )
        return float(self.function(float(t)))

    def acceleration(self, t):
        if self.derivative is not None:
            if np.ndim(t):
                return np.array([float(self.derivative(float(u))) for u in np.ravel(t)]).reshape(
                    np.shape(t)
                )
            return float(self.derivative(float(t)))
        step = 1e-4
        return (self.speed(np.asarray(t) + step) - self.speed(np.asarray(t) - step)) / (2 * step)

    @property
    def breakpoints(self) -> tuple[float, ...]:
        return tuple(k for k in self.kinks if k > 0)


#: Name (the ``profile`` key of a case file) to class.
SPEED_PROFILES: dict[str, type[SpeedProfile]] = {
    "constant": ConstantSpeed,
    "linear": LinearRamp,
    "parabolic": ParabolicRamp,
    "table": TableSpeed,
    "function": FunctionSpeed,
}


def as_profile(speed: float | SpeedProfile) -> SpeedProfile:
    """The speed history of a tow: a profile as given, a plain speed as a constant."""
    return speed if isinstance(speed, SpeedProfile) else ConstantSpeed(value=speed)


def _parse_tow_speed(value: Any) -> Any:
    """A plain speed (number or quantity string), a profile table, a profile or a callable."""
    if isinstance(value, SpeedProfile):
        return value
    if isinstance(value, dict):
        kind = value.get("profile")
        if kind is None:
            raise ValueError(
                "a speed table needs a 'profile' key "
                f"(one of {', '.join(repr(k) for k in SPEED_PROFILES if k != 'function')})"
            )
        if kind == "table" and "table" in value:
            raise ValueError(
                "a speed table gives its times and speeds as two lists, not pairs: "
                f"speed = {_TABLE_FORM}"
            )
        cls = SPEED_PROFILES.get(kind)
        if cls is None:
            raise ValueError(
                f"unknown speed profile {kind!r}; expected one of "
                f"{', '.join(repr(k) for k in SPEED_PROFILES if k != 'function')}"
            )
        try:
            return cls.model_validate(value)
        except ValidationError as error:
            first = error.errors()[0]
            where = ".".join(str(p) for p in first["loc"])
            if first["type"] == "missing":
                message = "required field is missing"
            elif first["type"] == "extra_forbidden":
                message = "unknown field"
            else:
                message = first["msg"].removeprefix("Value error, ")
                if first["type"].startswith(("greater", "less")):
                    message = f"{message} (got {first.get('input')!r})"
            prefix = f"{kind} profile" + (f" field {where!r}" if where else "")
            form = f" (the form: speed = {_TABLE_FORM})" if kind == "table" else ""
            raise ValueError(f"{prefix}: {message}{form}") from None
    if callable(value) and not isinstance(value, (str, int, float)):
        return FunctionSpeed(function=value)
    if isinstance(value, (list, tuple)):
        raise ValueError(
            f'expected a speed such as "0.566 m/s" or a speed profile, got the list '
            f"{value!r}; a table of speeds is written speed = {_TABLE_FORM}"
        )
    try:
        speed = to_si(value, "speed")
    except UnitError as error:
        raise ValueError(str(error)) from None
    if speed < 0:
        raise ValueError(f"the tow speed must be >= 0 (got {value!r})")
    if speed > _SPEED_LIMIT:
        raise ValueError(
            f"{speed:.6g} m/s is beyond the plausible range (up to {_SPEED_LIMIT:g} m/s)"
        )
    return speed


#: The pydantic type of ``[tow] speed``: a plain speed (an SI float) or a speed profile.
TowSpeed = Annotated[float | SerializeAsAny[SpeedProfile], BeforeValidator(_parse_tow_speed)]


# ----------------------------------------------------------------------------- the ship's path
class Turn(BaseModel):
    """A turn at a steady rate: the heading changes by ``rate`` (positive from +x towards
    +y) from ``start`` for ``duration``, the speed following the speed profile.

    ``[tow] turn = { rate = "0.5 deg/s", start = "100 s", duration = "180 s" }``
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    rate: AngularRate = Field(allow_inf_nan=False)
    start: Time = Field(default=0.0, ge=0)
    duration: Time = Field(gt=0)

    @property
    def angle(self) -> float:
        """The total change of heading, rad."""
        return self.rate * self.duration

    def heading_change(self, t):
        """The change of heading since ``t = 0`` (rad) and its rate (rad/s) at ``t``."""
        t = np.asarray(t, float)
        turning = (t >= self.start) & (t < self.start + self.duration)
        return self.rate * np.clip(t - self.start, 0.0, self.duration), np.where(
            turning, self.rate, 0.0
        )


class Track(BaseModel):
    """The towing point's track over ground: ``time`` (s, increasing), ``x``, ``y`` (m).

    Interpolated by monotone cubics (PCHIP: no overshoot between points, continuous
    velocity); the heading is the track's direction and the tow speed its speed. Before the
    first time and after the last the towing point runs straight on at the track's end
    velocity.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    time: tuple[Time, ...]
    x: tuple[Length, ...]
    y: tuple[Length, ...]

    @model_validator(mode="after")
    def _check(self):
        if not len(self.time) == len(self.x) == len(self.y) or len(self.time) < 2:
            raise ValueError(
                "a track needs at least two (time, x, y) points in lists of equal length "
                f"(got {len(self.time)} times, {len(self.x)} x and {len(self.y)} y)"
            )
        if any(b <= a for a, b in pairwise(self.time)):
            raise ValueError(f"the track's times must increase (got {list(self.time)})")
        return self

    @property
    def _splines(self):
        return _track_splines(self.time, self.x, self.y)

    def kinematics(self, t):
        """Position, velocity and acceleration over ground at ``t``: rows of (3,) vectors
        (z = 0), shape (3, 3) for a float or (3, 3, m) for an array."""
        t_array = np.atleast_1d(np.asarray(t, float))
        first, last = self.time[0], self.time[-1]
        inside = np.clip(t_array, first, last)
        out = np.zeros((3, 3, t_array.size))
        for axis, spline in enumerate(self._splines):
            position, velocity = spline(inside), spline(inside, 1)
            held = (t_array < first) | (t_array > last)
            out[0, axis] = position + velocity * (t_array - inside)
            out[1, axis] = velocity
            out[2, axis] = np.where(held, 0.0, spline(inside, 2))
        return out[..., 0] if np.ndim(t) == 0 else out

    @property
    def initial_speed(self) -> float:
        """The towing point's speed at ``t = 0``, m/s."""
        velocity = self.kinematics(0.0)[1]
        return float(math.hypot(velocity[0], velocity[1]))

    @property
    def initial_heading(self) -> float:
        """The track's direction at ``t = 0`` (0 if it starts at rest), rad."""
        velocity = self.kinematics(0.0)[1]
        return float(math.atan2(velocity[1], velocity[0])) if velocity.any() else 0.0


@lru_cache(maxsize=64)
def _track_splines(times, xs, ys):
    from scipy.interpolate import PchipInterpolator

    return tuple(PchipInterpolator(np.asarray(times), np.asarray(v)) for v in (xs, ys))


class ShipPath:
    """The towing point's motion over ground: a speed history along a heading that a turn
    may change, or a track. The frame of a towed line's supports translates with it.

    Parameters
    ----------
    profile : SpeedProfile
    heading : float
        Initial heading, rad.
    turn : Turn, optional
    track : Track, optional
        Replaces the speed profile, the heading and the turn.
    """

    def __init__(self, profile: SpeedProfile, heading: float, turn=None, track=None):
        self.profile, self.heading, self.turn, self.track = profile, heading, turn, track

    @property
    def straight(self) -> bool:
        """True when the heading never changes."""
        return self.turn is None and self.track is None

    @property
    def breakpoints(self) -> tuple[float, ...]:
        """Times (s) where the acceleration jumps."""
        if self.track is not None:
            return tuple(b for b in (self.track.time[0], self.track.time[-1]) if b > 0)
        turn = () if self.turn is None else (self.turn.start, self.turn.start + self.turn.duration)
        return tuple(sorted({*self.profile.breakpoints, *(b for b in turn if b > 0)}))

    def kinematics(self, t):
        """Velocity and acceleration over ground at ``t`` (s): two (3,) arrays, m/s, m/s^2."""
        if self.track is not None:
            _, velocity, acceleration = self.track.kinematics(float(t))
            return velocity, acceleration
        heading, rate = self._heading(float(t))
        speed, dv = float(self.profile.speed(t)), float(self.profile.acceleration(t))
        along = np.array([math.cos(heading), math.sin(heading), 0.0])
        across = np.array([-along[1], along[0], 0.0])
        return speed * along, dv * along + speed * rate * across  # tangential, centripetal

    def _heading(self, t: float) -> tuple[float, float]:
        if self.turn is None:
            return self.heading, 0.0
        change, rate = self.turn.heading_change(t)
        return self.heading + float(change), float(rate)

    def speed(self, t) -> np.ndarray:
        """The towing point's speed over ground at times ``t`` (array), m/s."""
        return np.array([np.linalg.norm(self.kinematics(u)[0]) for u in np.atleast_1d(t)])

    def position(self, times) -> np.ndarray:
        """The towing point's displacement over ground since ``t = 0`` at increasing
        ``times`` (s, from 0), shape (m, 3), m: the track's own, or the velocity integrated
        (Simpson's rule on a grid ten times finer than the times' spacing)."""
        times = np.asarray(times, float)
        if self.track is not None:
            return self.track.kinematics(times)[0].T - self.track.kinematics(0.0)[0]
        from scipy.integrate import cumulative_simpson

        count = 10 * max(len(times) - 1, 1) + 1
        grid = np.union1d(np.linspace(0.0, float(times[-1]), count), times)
        velocity = np.array([self.kinematics(u)[0] for u in grid])
        path = cumulative_simpson(velocity, x=grid, axis=0, initial=0.0)
        return path[np.searchsorted(grid, times)]
