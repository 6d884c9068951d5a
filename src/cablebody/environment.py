"""The fluid: density, viscosity, gravity and the stream (a current or a wind)."""

from __future__ import annotations

import math

import numpy as np
from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    field_validator,
    model_validator,
)

from ._memo import IdentityMemo
from .units import Angle, KinematicViscosity, bounded, to_si

# Plausible magnitudes, SI, generous by orders of magnitude: no fluid is denser than 1e5
# kg/m^3 (osmium: 22,600), no stream faster than 1e3 m/s in this model, and levels lie
# within 10,000 km; beyond them the squares of the values overflow in the solvers.
_Level = bounded("length", 1e7)
_Speed = bounded("speed", 1e3)
_Density = bounded("density", 1e5)
_Gravity = bounded("acceleration", 1e3)
_STREAM_LIMIT = 1e3

__all__ = ["CurrentProfile", "Fluid", "UniformCurrent", "direction", "planar_sign"]

_MODEL = ConfigDict(extra="forbid", frozen=True)

#: A heading within this of 0 or pi (rad) is along the x axis: the stream is in the x-z plane.
_PLANAR_HEADING = 1e-12


def planar_sign(heading: float) -> float | None:
    """+1 or -1 if ``heading`` (rad) points along +x or -x, None otherwise."""
    turn = math.remainder(heading, 2 * math.pi)
    if abs(turn) <= _PLANAR_HEADING:
        return 1.0
    if abs(abs(turn) - math.pi) <= _PLANAR_HEADING:
        return -1.0
    return None


def direction(heading):
    """``(cos, sin)`` of a heading (rad, float or array), exact at quarter turns (a heading
    along an axis gives exactly 0 and +-1)."""
    heading = np.asarray(heading, float)
    quarters = np.round(heading / (math.pi / 2))
    exact = np.abs(heading - quarters * (math.pi / 2)) <= _PLANAR_HEADING
    turn = np.remainder(quarters, 4)
    cos = np.where(exact, np.choose(turn.astype(int), [1.0, 0.0, -1.0, 0.0]), np.cos(heading))
    sin = np.where(exact, np.choose(turn.astype(int), [0.0, 1.0, 0.0, -1.0]), np.sin(heading))
    if cos.ndim == 0:
        return float(cos), float(sin)
    return cos, sin


class UniformCurrent(BaseModel):
    """A current of one speed and heading at every depth: ``{ speed = "0.5 m/s", heading =
    "45 deg" }``. The heading is the direction the water flows to, from +x towards +y."""

    model_config = _MODEL

    speed: _Speed
    heading: Angle = 0.0

    @property
    def velocity(self) -> tuple[float, float]:
        """``(u_x, u_y)``, m/s."""
        cos, sin = direction(self.heading)
        return self.speed * cos, self.speed * sin


#: The sorted tables of current profiles (:attr:`CurrentProfile._table`).
_TABLES = IdentityMemo()


class CurrentProfile(BaseModel):
    """A horizontal stream varying with height: a table of ``(z, speed)`` pairs.

    Give either ``z`` (height, m, positive up; the free surface is at ``z = 0``) or ``depth``
    (positive down, ``z = -depth``, so not negative), and ``speed`` (m/s, along +x) at each
    level: one speed per level, the levels in order (increasing or decreasing). Between
    levels the speed is interpolated linearly; beyond the table it is held at the end value
    (the statics warns, :class:`~cablebody.statics.CurrentTableWarning`, when the cable
    reaches there).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    z: tuple[_Level, ...] | None = None
    depth: tuple[_Level, ...] | None = None
    speed: tuple[_Speed, ...]
    heading: tuple[Angle, ...] | None = None

    @model_validator(mode="after")
    def _check(self):
        if (self.z is None) == (self.depth is None):
            raise ValueError("give the levels as either 'z' or 'depth', not both or neither")
        name = "z" if self.z is not None else "depth"
        levels = self.z if self.z is not None else self.depth
        listed = f"[{', '.join(f'{level:g}' for level in levels)}] m"
        if len(levels) != len(self.speed):
            raise ValueError(
                f"the '{name}' and 'speed' lists differ in length ({len(levels)} levels, "
                f"{len(self.speed)} speeds): give one speed per level"
            )
        if self.heading is not None and len(self.heading) != len(levels):
            raise ValueError(
                f"the '{name}' and 'heading' lists differ in length ({len(levels)} levels, "
                f"{len(self.heading)} headings): give one heading per level"
            )
        if len(levels) < 2:
            raise ValueError(
                "a current table needs at least two levels; a uniform current is a plain "
                'speed, e.g. current = "0.3 m/s"'
            )
        if self.depth is not None and min(self.depth) < 0:
            raise ValueError(
                f"'depth' is measured down from the surface and cannot be negative "
                f"(got {listed}); give levels above the surface as heights 'z'"
            )
        steps = np.diff(np.asarray(levels, float))
        if not (np.all(steps > 0) or np.all(steps < 0)):
            raise ValueError(
                f"the '{name}' levels must be in order, increasing or decreasing, without "
                f"repeats (got {listed})"
            )
        return self

    @property
    def _table(self) -> tuple[np.ndarray, np.ndarray]:
        """Levels (sorted) and speeds, kept outside the model (an array in its ``__dict__``
        would break the model's equality)."""
        return _TABLES(self, CurrentProfile._sorted_table)

    def _sorted_table(self) -> tuple[np.ndarray, np.ndarray]:
        z = np.asarray(self.z if self.z is not None else [-d for d in self.depth], float)
        order = np.argsort(z)
        return z[order], np.asarray(self.speed, float)[order]

    @property
    def _headings(self) -> np.ndarray:
        """Headings at the sorted levels (rad), unwrapped (each step the shorter way round)."""
        return _TABLES(self, CurrentProfile._sorted_headings)

    def _sorted_headings(self) -> np.ndarray:
        if self.heading is None:
            return np.zeros(len(self.speed))
        z = np.asarray(self.z if self.z is not None else [-d for d in self.depth], float)
        return np.unwrap(np.asarray(self.heading, float)[np.argsort(z)])

    def heading_at(self, z):
        """Heading of the stream at height ``z`` (float or array), rad."""
        return np.interp(z, self._table[0], self._headings)

    @property
    def is_planar(self) -> bool:
        """True when the stream flows along the x axis at every depth (the x-z plane): every
        heading along +x, or every one along -x (between a heading of 0 and one of 180 deg
        the interpolated heading turns through 90 deg, out of the plane)."""
        if self.heading is None:
            return True
        signs = {planar_sign(h) for h in self.heading}
        return len(signs) == 1 and None not in signs

    def velocity_at(self, z):
        """Horizontal velocity ``(u_x, u_y)`` at height ``z``, m/s (arrays: last axis 2)."""
        cos, sin = direction(self.heading_at(z))
        speed = self.speed_at(z)
        return np.stack([speed * cos, speed * sin], axis=-1)

    def speed_at(self, z):
        """Stream speed at height ``z`` (float or array), m/s (along the heading)."""
        levels, speeds = self._table
        return np.interp(z, levels, speeds)

    def shear_at(self, z):
        """``dU/dz`` at height ``z``, 1/s (piecewise constant)."""
        levels, speeds = self._table
        slopes = np.diff(speeds) / np.diff(levels)
        index = np.clip(np.searchsorted(levels, z) - 1, 0, len(slopes) - 1)
        inside = (np.asarray(z) > levels[0]) & (np.asarray(z) < levels[-1])
        return np.where(inside, slopes[index], 0.0)

    @property
    def is_uniform(self) -> bool:
        same_heading = self.heading is None or len(set(self.heading)) == 1
        return len(set(self.speed)) == 1 and same_heading

    @property
    def levels(self) -> np.ndarray:
        """Heights of the table, sorted (m); the stream's shear changes there."""
        return self._table[0]


class Fluid(BaseModel):
    """The fluid the cable is in.

    Parameters
    ----------
    density : kg/m^3
    kinematic_viscosity : m^2/s, optional
        Only needed by Reynolds-number-dependent models; reported in results.
    gravity : m/s^2
        9.81 unless given.
    current : m/s, ``{ speed, heading }`` or a :class:`CurrentProfile`
        Velocity of the fluid in the earth frame: an ocean current, or the wind or
        wind-tunnel stream for a case in air. A plain speed flows along +x; a
        :class:`UniformCurrent` or a table gives the heading too (the direction the water
        flows to, from +x towards +y). A towed cable sees this minus the ship's velocity.
    free_surface : m
        Height of the free surface (the level of zero gauge pressure), 0 unless given. The
        effective tension is referred to it (docs/theory/statics.md).
    """

    model_config = _MODEL

    density: _Density = Field(gt=0)
    kinematic_viscosity: KinematicViscosity | None = Field(default=None, gt=0)
    gravity: _Gravity = Field(default=9.81, gt=0)
    current: _Speed | UniformCurrent | CurrentProfile = 0.0
    free_surface: _Level = 0.0

    @field_validator("current", mode="before")
    @classmethod
    def _current(cls, value):
        if isinstance(value, dict) and not any(
            isinstance(v, (list, tuple)) for v in value.values()
        ):
            try:
                return UniformCurrent.model_validate(value)
            except ValidationError as error:
                raise ValueError(
                    _table_error(error, "a current has 'speed' and 'heading'", "current")
                ) from None
        if isinstance(value, dict):
            # Validated here, so that an error names the table's problem rather than
            # failing both members of the union (a speed and a table) at once.
            try:
                return CurrentProfile.model_validate(value)
            except ValidationError as error:
                raise ValueError(_table_error(error)) from None
        speed = to_si(value, "speed")
        if abs(speed) > _STREAM_LIMIT:
            raise ValueError(
                f"{speed:.6g} m/s is beyond the plausible range (magnitude up to "
                f"{_STREAM_LIMIT:g} m/s)"
            )
        return speed

    def current_at(self, z):
        """The stream's velocity component along +x at height ``z``, m/s."""
        if isinstance(self.current, CurrentProfile):
            if self.current.heading is None:
                return self.current.speed_at(z)
            return self.current.velocity_at(z)[..., 0]
        speed = (
            self.current.velocity[0] if isinstance(self.current, UniformCurrent) else (self.current)
        )
        return speed + 0.0 * np.asarray(z) if np.ndim(z) else speed

    def current_velocity(self, z):
        """The stream's horizontal velocity ``(u_x, u_y)`` at height ``z``, m/s (for an
        array ``z``, an array with a last axis of 2)."""
        if isinstance(self.current, CurrentProfile):
            velocity = self.current.velocity_at(z)
            return (float(velocity[0]), float(velocity[1])) if np.ndim(z) == 0 else velocity
        if isinstance(self.current, UniformCurrent):
            u = self.current.velocity
        else:
            u = (self.current, 0.0)
        if np.ndim(z) == 0:
            return u
        return np.stack([np.full(np.shape(z), u[0]), np.full(np.shape(z), u[1])], axis=-1)

    @property
    def has_uniform_current(self) -> bool:
        return not isinstance(self.current, CurrentProfile) or self.current.is_uniform

    @property
    def has_planar_current(self) -> bool:
        """True when the stream flows along +x or -x at every depth."""
        if isinstance(self.current, CurrentProfile):
            return self.current.is_planar
        if isinstance(self.current, UniformCurrent):
            return self.current.speed == 0 or planar_sign(self.current.heading) is not None
        return True

    @property
    def is_quiescent(self) -> bool:
        """True when the fluid is at rest everywhere (no current or wind)."""
        if isinstance(self.current, CurrentProfile):
            return all(v == 0 for v in self.current.speed)
        if isinstance(self.current, UniformCurrent):
            return self.current.speed == 0.0
        return self.current == 0.0


def _table_error(
    error: ValidationError,
    fields: str = "a current table has 'depth' or 'z', 'speed' and 'heading'",
    what: str = "current table",
) -> str:
    """One line for the first problem of a current table, naming its field."""
    # A misspelt key also makes the right one "missing": name the misspelling first.
    first = min(error.errors(), key=lambda e: e["type"] != "extra_forbidden")
    message = first["msg"].removeprefix("Value error, ")
    where = [str(p) for p in first["loc"]]
    if first["type"] == "missing":
        message = "required field is missing"
    elif first["type"] == "extra_forbidden":
        message = f"unknown field ({fields})"
    if not where:
        return message
    field = where[0] + "".join(f"[{p}]" for p in where[1:])
    return f"{what} field '{field}': {message}"
