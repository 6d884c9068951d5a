"""The ``[simulation]`` section of a case: how a transient is discretised and integrated."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from ..units import Time

__all__ = ["INTEGRATOR_NAMES", "LUMPED_METHODS", "METHODS", "SimulationSettings"]

#: The integrators of the linked-element model a case may name: the keys of
#: ``transient.integrators.INTEGRATORS`` (a test keeps the two equal; the models layer does
#: not import the transient).
INTEGRATOR_NAMES = ("RK45", "DOP853", "Radau", "LSODA")
#: The names of the general lumped-mass engine (generalised-alpha, banded Newton).
LUMPED_METHODS = ("lumped", "generalized-alpha")
#: Every ``method`` a case may give.
METHODS = ("auto", *LUMPED_METHODS, *INTEGRATOR_NAMES)


class SimulationSettings(BaseModel):
    """Numerical settings of a transient run (``[simulation]`` in a case file).

    Parameters
    ----------
    elements : int
        Number of elements the line is cut into (Vaz & Patel found 5-6 links enough for
        Hopland's cables; the default 20 keeps the top-tension history within about 0.1 %
        of the continuous cable's; a catenary's lumped masses converge as ``1/n^2``).
    end_time : s
        Simulated time; the run starts at ``t = 0`` from the equilibrium at the initial
        conditions.
    output_interval : s
        Spacing of the output times (the integrator's own steps are adaptive).
    method : str
        ``"auto"``: Vaz & Patel's linked-element model for the planar, uniform,
        inextensible towed cable with no prescribed top motion or turn (the case it was
        written for; its numbers are the recorded ones), the lumped-mass engine for
        everything else. ``"lumped"`` (or ``"generalized-alpha"``): the 3D lumped-mass
        engine for any line (docs/theory/transient_lumped.md). ``"RK45"``, ``"DOP853"``
        (explicit), ``"Radau"``, ``"LSODA"`` (stiff-capable): the linked-element model with
        that ``solve_ivp`` integrator (docs/theory/transient.md).
    rtol, atol : float
        Relative and absolute tolerances of the error control. Linked elements: ``atol``
        on the element angles (rad) and rates (rad/s), default ``rtol / 1000``. Lumped
        masses: the local error per step allowed on positions, ``rtol`` times the line's
        length, and on tensions, ``rtol`` times the largest static tension (``atol`` is
        not used).
    slack : "error" or "warn"
        Linked elements: what a tension below zero does, stop with an error naming the time
        and place, or carry on and warn (the model can carry compression; a real cable
        cannot). The lumped engine lets elements go slack and reports the events.
    progress : bool or "auto"
        A progress bar over simulated time on stderr (both engines); ``"auto"`` shows it
        on an interactive terminal for runs longer than a couple of seconds.
    max_step : s, optional
        Lumped masses: the longest time step (default a tenth of ``end_time``).
    axial_damping : N s
        Lumped masses: axial damping coefficient ``C`` of extensible elements (the tension
        gains ``C d(strain)/dt``).
    axial_damping_ratio : float, optional
        Lumped masses: instead of ``C``, the damping ratio of each element's highest axial
        mode, ``C = zeta l sqrt(EA mu)``.
    seabed_stiffness, seabed_damping : Pa/m, Pa s/m
        Lumped masses: normal contact stiffness and damping of the seabed per unit area of
        line and per metre of penetration (MoorDyn's defaults).
    rho_inf : float
        Lumped masses: spectral radius at infinite frequency of the generalised-alpha
        scheme (1: no numerical damping; lower values damp unresolved axial waves).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    elements: int = Field(default=20, ge=1, le=100_000)
    end_time: Time = Field(default=600.0, gt=0)
    output_interval: Time = Field(default=1.0, gt=0)
    method: str = "auto"
    rtol: float = Field(default=1e-6, gt=0, lt=1e-1)
    atol: float | None = Field(default=None, gt=0, lt=1e-1)
    slack: Literal["error", "warn"] = "error"
    progress: bool | Literal["auto"] = "auto"
    max_step: Time | None = Field(default=None, gt=0)
    axial_damping: float = Field(default=0.0, ge=0, allow_inf_nan=False)
    axial_damping_ratio: float | None = Field(default=None, ge=0, allow_inf_nan=False)
    seabed_stiffness: float = Field(default=3e6, ge=0, allow_inf_nan=False)
    seabed_damping: float = Field(default=3e5, ge=0, allow_inf_nan=False)
    rho_inf: float = Field(default=0.5, ge=0, le=1)

    @field_validator("method")
    @classmethod
    def _known_method(cls, value: str) -> str:
        if value not in METHODS:
            raise ValueError(
                f"unknown integrator {value!r}; expected one of "
                f"{', '.join(repr(name) for name in METHODS)}"
            )
        return value

    @model_validator(mode="after")
    def _outputs(self):
        if self.output_interval > self.end_time:
            raise ValueError(
                f"output_interval ({self.output_interval:g} s) is longer than end_time "
                f"({self.end_time:g} s)"
            )
        if self.axial_damping_ratio is not None and self.axial_damping != 0.0:
            raise ValueError(
                "axial_damping_ratio: give the axial damping as a coefficient or a ratio, not both"
            )
        return self

    @property
    def absolute_tolerance(self) -> float:
        """``atol``, or ``rtol / 1000`` when not given."""
        return self.atol if self.atol is not None else self.rtol * 1e-3
