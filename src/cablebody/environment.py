"""The fluid: density, viscosity, gravity and the stream (a current or a wind)."""

from __future__ import annotations

from functools import cached_property

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from .units import Acceleration, Density, KinematicViscosity, Length, Speed, to_si

__all__ = ["CurrentProfile", "Fluid"]

_MODEL = ConfigDict(extra="forbid", frozen=True)


class CurrentProfile(BaseModel):
    """A horizontal stream varying with height: a table of ``(z, speed)`` pairs.

    Give either ``z`` (height, m, positive up; the free surface is at ``z = 0``) or ``depth``
    (positive down, ``z = -depth``), and ``speed`` (m/s, along +x) at each level. Between
    levels the speed is interpolated linearly; beyond the table it is held at the end value.
    """

    model_config = ConfigDict(extra="forbid", frozen=True, ignored_types=(cached_property,))

    z: tuple[Length, ...] | None = None
    depth: tuple[Length, ...] | None = None
    speed: tuple[Speed, ...]

    @model_validator(mode="after")
    def _check(self):
        if (self.z is None) == (self.depth is None):
            raise ValueError("give the levels as either 'z' or 'depth', not both or neither")
        levels = self.z if self.z is not None else self.depth
        if len(levels) != len(self.speed) or len(levels) < 2:
            raise ValueError(
                f"'speed' needs one value per level and at least two levels "
                f"(got {len(levels)} levels and {len(self.speed)} speeds)"
            )
        if len(set(levels)) != len(levels):
            raise ValueError("the levels of the profile must be distinct")
        return self

    @cached_property
    def _table(self) -> tuple[np.ndarray, np.ndarray]:
        z = np.asarray(self.z if self.z is not None else [-d for d in self.depth], float)
        order = np.argsort(z)
        return z[order], np.asarray(self.speed, float)[order]

    def speed_at(self, z):
        """Stream speed at height ``z`` (float or array), m/s."""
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
        return len(set(self.speed)) == 1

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
    current : m/s, or a :class:`CurrentProfile`
        Velocity of the fluid along +x in the earth frame: an ocean current, or the wind or
        wind-tunnel stream for a case in air. A towed cable sees this minus the tow speed.
    free_surface : m
        Height of the free surface (the level of zero gauge pressure), 0 unless given. The
        effective tension is referred to it (docs/theory/statics.md).
    """

    model_config = _MODEL

    density: Density = Field(gt=0)
    kinematic_viscosity: KinematicViscosity | None = Field(default=None, gt=0)
    gravity: Acceleration = Field(default=9.81, gt=0)
    current: Speed | CurrentProfile = 0.0
    free_surface: Length = 0.0

    @field_validator("current", mode="before")
    @classmethod
    def _current(cls, value):
        if isinstance(value, dict):
            return value
        return to_si(value, "speed")

    def current_at(self, z):
        """Stream velocity along +x at height ``z``, m/s."""
        if isinstance(self.current, CurrentProfile):
            return self.current.speed_at(z)
        return self.current + 0.0 * np.asarray(z) if np.ndim(z) else self.current

    @property
    def has_uniform_current(self) -> bool:
        return not isinstance(self.current, CurrentProfile) or self.current.is_uniform

    @property
    def is_quiescent(self) -> bool:
        """True when the fluid is at rest everywhere (no current or wind)."""
        if isinstance(self.current, CurrentProfile):
            return all(v == 0 for v in self.current.speed)
        return self.current == 0.0
