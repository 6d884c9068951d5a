"""The ``[simulation]`` section of a case: how a transient is discretised and integrated."""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, field_validator, model_validator

from ..units import Time

__all__ = ["INTEGRATOR_NAMES", "SimulationSettings"]

#: The integrators a case may name: the keys of ``transient.integrators.INTEGRATORS``
#: (a test keeps the two equal; the models layer does not import the transient).
INTEGRATOR_NAMES = ("RK45", "DOP853", "Radau", "LSODA")


class SimulationSettings(BaseModel):
    """Numerical settings of a transient run (``[simulation]`` in a case file).

    Parameters
    ----------
    elements : int
        Number of straight links the cable is cut into (Vaz & Patel found 5-6 enough for
        Hopland's cables; the default 20 keeps the top-tension history within about 0.1 %
        of the continuous cable's).
    end_time : s
        Simulated time; the run starts at ``t = 0`` from the steady tow at the initial speed.
    output_interval : s
        Spacing of the output times (the integrator's own steps are adaptive).
    method : str
        ``"auto"`` (Radau up to 64 elements, RK45 above), ``"RK45"``, ``"DOP853"`` (explicit),
        ``"Radau"`` or ``"LSODA"`` (stiff-capable, with the model's Jacobian).
    rtol, atol : float
        Relative and absolute tolerances of the integrator's error control. ``atol`` is on
        the element angles (rad) and their rates (rad/s); default ``rtol / 1000``.
    slack : "error" or "warn"
        What a tension below zero does: stop with an error naming the time and place, or
        carry on and warn (the linked-element model can carry compression; a real cable
        cannot, so the results past that point are not physical).
    progress : bool or "auto"
        A progress bar on the terminal; ``"auto"`` shows it on an interactive terminal for
        runs longer than a couple of seconds.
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

    @field_validator("method")
    @classmethod
    def _known_method(cls, value: str) -> str:
        if value != "auto" and value not in INTEGRATOR_NAMES:
            raise ValueError(
                f"unknown integrator {value!r}; expected 'auto' or one of "
                f"{', '.join(repr(name) for name in INTEGRATOR_NAMES)}"
            )
        return value

    @model_validator(mode="after")
    def _outputs(self):
        if self.output_interval > self.end_time:
            raise ValueError(
                f"output_interval ({self.output_interval:g} s) is longer than end_time "
                f"({self.end_time:g} s)"
            )
        return self

    @property
    def absolute_tolerance(self) -> float:
        """``atol``, or ``rtol / 1000`` when not given."""
        return self.atol if self.atol is not None else self.rtol * 1e-3
