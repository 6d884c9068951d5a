"""The numerical and modelling choices of a lumped-mass run, checked when built.

Every field is SI. A bad value is an :class:`~cablebody.errors.InputError` whose one line
names the field and what was expected; the lead's ``[simulation]`` section maps onto these
fields.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from ...errors import InputError

__all__ = ["LumpedSettings"]


@dataclass(frozen=True)
class LumpedSettings:
    """How a line is cut into lumped masses and integrated in time.

    Parameters
    ----------
    elements : int
        Target number of elements; each stretch between joints and attachments gets a share
        in proportion to its length, at least one (so the count can differ a little).
    rtol : float
        Local error allowed per step, relative: positions to ``rtol`` times the line's
        length, tensions to ``rtol`` times its largest static tension (unless the absolute
        tolerances below are given).
    atol_position : float, optional
        Absolute position error allowed per step, m.
    atol_tension : float, optional
        Absolute tension error allowed per step, N.
    first_step, max_step : float, optional
        First and largest time step, s (default: 1e-3 and 0.1 of the run's duration).
    output_interval : float, optional
        Time between stored states, s; the steps land on these times. None stores every
        accepted step.
    rho_inf : float
        Spectral radius of the generalised-alpha scheme at infinite frequency (0 to 1): 1
        keeps every frequency (no numerical damping), lower values damp the unresolved
        high frequencies (the axial waves) while the resolved ones keep second order.
    axial_damping : float
        Axial damping coefficient ``C``, N s: the tension gains ``C d(strain)/dt`` while
        taut.
    axial_damping_ratio : float, optional
        Instead of ``C``: the damping ratio ``zeta`` of each element's highest axial mode,
        ``C = zeta l sqrt(EA mu)`` (element length ``l``, mass per length ``mu``).
    seabed_stiffness, seabed_damping : float
        Normal contact stiffness and damping per unit area of line (length times
        diameter) and per metre of penetration, Pa/m and Pa s/m (MoorDyn's defaults,
        3e6 and 3e5).
    friction_velocity : float
        Slip velocity below which Coulomb friction is regularised, m/s:
        ``f = -mu N v / sqrt(v^2 + friction_velocity^2)`` on each of the axial and
        lateral slip components.
    lateral_friction_ratio : float
        Lateral (across the line) friction coefficient over the section's axial one.
    max_newton : int
        Newton iterations allowed per step before the step is retried shorter.
    progress : bool or "auto"
        A progress bar over simulated time on stderr (``"auto"``: on an interactive
        terminal, for runs longer than two seconds; default none).
    """

    elements: int = 40
    rtol: float = 1e-4
    atol_position: float | None = None
    atol_tension: float | None = None
    first_step: float | None = None
    max_step: float | None = None
    output_interval: float | None = None
    rho_inf: float = 0.5
    axial_damping: float = 0.0
    axial_damping_ratio: float | None = None
    seabed_stiffness: float = 3e6
    seabed_damping: float = 3e5
    friction_velocity: float = 1e-3
    lateral_friction_ratio: float = 1.0
    max_newton: int = 10
    progress: bool | str = False

    def __post_init__(self):
        if int(self.elements) != self.elements or not 1 <= self.elements <= 100_000:
            raise InputError(
                f"elements: expected an integer from 1 to 100000, got {self.elements!r}"
            )
        limits = {
            "rtol": (1e-12, 0.1),
            "rho_inf": (0.0, 1.0),
        }
        for name, (low, high) in limits.items():
            value = getattr(self, name)
            if not (_finite(value) and low <= value <= high):
                raise InputError(
                    f"{name}: expected a number from {low:g} to {high:g}, got {value!r}"
                )
        for field in fields(self):
            value = getattr(self, field.name)
            if field.name in ("elements", "max_newton", "rtol", "rho_inf", "progress"):
                continue
            if value is None:
                continue
            if not (_finite(value) and value >= 0):
                raise InputError(f"{field.name}: expected a finite number >= 0, got {value!r}")
        positive = ("atol_position", "atol_tension", "first_step", "max_step", "output_interval")
        for name in (*positive, "friction_velocity"):
            value = getattr(self, name)
            if value is not None and value <= 0:
                raise InputError(f"{name}: expected a positive number, got {value!r}")
        if self.progress not in (True, False, "auto"):
            raise InputError(f"progress: expected true, false or 'auto', got {self.progress!r}")
        if int(self.max_newton) != self.max_newton or self.max_newton < 2:
            raise InputError(f"max_newton: expected an integer >= 2, got {self.max_newton!r}")
        if self.axial_damping_ratio is not None and self.axial_damping != 0.0:
            raise InputError(
                "axial_damping_ratio: give the axial damping as a coefficient or a ratio, not both"
            )


def _finite(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
