"""What a sweep computes at each point: an analysis and the outputs read from its result.

Each analysis is a name in :data:`ANALYSES`: a function ``run(case, options)`` giving the
analysis's result, and a table of outputs, each a small function of that result giving
one float (SI) with its units. ``cb.sweep(..., analysis="statics", outputs=["layback"])``
looks both up by name; an unknown name is a :class:`~cablebody.case.CaseError` before
any point is computed.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from ..case import CaseError
from ..errors import NoAnswerError, NotApplicableError, NumericalError
from ..settings.frequency import angular_frequency  # the one parser of a frequency

__all__ = ["ANALYSES", "Analysis", "Output", "analysis_named", "angular_frequency"]


@dataclass(frozen=True)
class Output:
    """One number read from an analysis result.

    Attributes
    ----------
    read : callable
        ``read(result, options) -> float`` (SI).
    units : str
    long_name : str
    """

    read: Callable[[Any, Mapping[str, Any]], float]
    units: str
    long_name: str


@dataclass(frozen=True)
class Analysis:
    """An analysis a sweep can run at each point, and the outputs it offers.

    Attributes
    ----------
    name : str
    run : callable
        ``run(case, options) -> result``; raises on failure (the point becomes NaN).
    outputs : dict of str to Output
    failures : tuple of exception types
        What counts as a failed point (anything else is a defect and is raised).
    """

    name: str
    run: Callable[[Any, Mapping[str, Any]], Any]
    outputs: Mapping[str, Output]
    failures: tuple[type[BaseException], ...] = field(default=(NoAnswerError, NumericalError))
    applies: Callable[[Any, str], str | None] | None = None

    def check_outputs(self, names, case=None) -> tuple[str, ...]:
        """The names, checked against :attr:`outputs` and, given the base ``case``,
        against what that case can give (default: every output that applies to it).

        Raises
        ------
        CaseError
            For an unknown name.
        NotApplicableError
            For an output this kind of case does not have (e.g. a moored line's force
            operators asked of a towed case).
        """
        if not names:
            names = tuple(self.outputs)
            if case is not None and self.applies is not None:
                names = tuple(n for n in names if self.applies(case, n) is None)
            return names
        names = tuple(names)
        for name in names:
            if name not in self.outputs:
                raise CaseError(
                    f"outputs: {name!r} is not an output of the {self.name} analysis "
                    f"(one of {', '.join(self.outputs)})"
                )
            why = None if case is None or self.applies is None else self.applies(case, name)
            if why is not None:
                raise NotApplicableError(f"outputs: {name!r} {why}")
        return names


# --- statics -----------------------------------------------------------------------------


def _run_statics(case, options):
    from ..statics import statics

    return statics(case)


def _summary(key: str):
    def read(result, options) -> float:
        return float(result.summary().get(key, math.nan))

    return read


_STATICS = {
    "top_tension": Output(_summary("top_tension"), "N", "effective tension at the top end"),
    "top_angle": Output(_summary("top_angle"), "rad", "cable angle at the top end"),
    "bottom_tension": Output(_summary("bottom_tension"), "N", "tension at the bottom end"),
    "bottom_angle": Output(_summary("bottom_angle"), "rad", "cable angle at the bottom end"),
    "layback": Output(_summary("layback"), "m", "horizontal distance bottom to top"),
    "depth": Output(_summary("depth"), "m", "vertical distance bottom to top"),
    "length_on_seabed": Output(
        lambda r, o: float(getattr(r, "length_on_seabed", math.nan)), "m", "length on the seabed"
    ),
}


# --- stability ---------------------------------------------------------------------------


def _run_stability(case, options):
    from ..stability import stability

    return stability(case, modes=False, region=options.get("region"))


def _least_damped(family: str, attribute: str):
    def read(result, options) -> float:
        root = result.family(family).least_damped
        return math.nan if root is None else float(getattr(root, attribute))

    return read


def _stable(family: str):
    def read(result, options) -> float:
        return float(result.family(family).stable)

    return read


def _critical_length(family: str):
    def read(result, options) -> float:
        point = result.critical_length(family=family)
        return math.nan if point.value is None else float(point.value)

    return read


_STABILITY: dict[str, Output] = {}
for _family in ("longitudinal", "lateral"):
    _STABILITY.update(
        {
            f"critical_length_{_family}": Output(
                _critical_length(_family), "m", f"critical cable length, {_family} family"
            ),
            f"real_{_family}": Output(
                _least_damped(_family, "real"),
                "1/s",
                f"real part of the least-damped {_family} root (negative: stable)",
            ),
            f"imag_{_family}": Output(
                _least_damped(_family, "imag"),
                "rad/s",
                f"imaginary part of the least-damped {_family} root",
            ),
            f"damping_ratio_{_family}": Output(
                _least_damped(_family, "damping_ratio"),
                "",
                f"damping ratio of the least-damped {_family} root",
            ),
            f"stable_{_family}": Output(
                _stable(_family), "", f"{_family} family stable (1) or not (0)"
            ),
        }
    )
_STABILITY["critical_length"] = Output(
    _critical_length("lateral"), "m", "critical cable length, lateral family"
)


# --- frequency response ------------------------------------------------------------------


def _run_frequency(case, options):
    """At the sweep's ``frequency`` option; without it over the case's own [frequency]
    band (for the quasi-static band outputs)."""
    from ..frequency import frequency

    omega = options.get("frequency")
    if omega is None:
        if case.frequency is None:
            raise CaseError(
                'frequency: give the frequency of the outputs, e.g. "0.84 rad/s" (or a '
                "[frequency] band in the case, for the quasi-static band)"
            )
        return frequency(case)
    return frequency(case, omega=[angular_frequency(omega)])


_COMPONENTS = {"dX_dxdot": (0, 0), "dX_dzdot": (0, 1), "dZ_dxdot": (1, 0), "dZ_dzdot": (1, 1)}


def _at_one_frequency(result) -> None:
    if result.omega.size != 1:
        raise CaseError(
            'frequency: the operators are read at one frequency: give options={"frequency":'
            ' "0.84 rad/s"}'
        )


def _part(value: complex, part: str) -> float:
    return {"real": value.real, "imag": value.imag, "abs": abs(value)}[part]


def _operator(row: int, column: int, part: str):
    def read(result, options) -> float:
        _at_one_frequency(result)
        return _part(complex(result.velocity_operators[0, row, column]), part)

    return read


_FREQUENCY = {
    f"{name}_{part}": Output(
        _operator(row, column, part),
        "N s/m",
        f"{part} of the force-velocity operator {name} at the sweep's frequency",
    )
    for name, (row, column) in _COMPONENTS.items()
    for part in ("real", "imag", "abs")
}


def _band(tolerance: float):
    def read(result, options) -> float:
        band = result.quasi_static_band(tolerance)
        if band.below_range:
            return math.nan  # not a failure of the point: the band starts below the range
        return math.inf if band.beyond_range else band.omega

    return read


for _tolerance in (0.05, 0.01):
    _FREQUENCY[f"quasi_static_band_{100 * _tolerance:g}"] = Output(
        _band(_tolerance),
        "rad/s",
        f"highest frequency at which the static stiffness is within {100 * _tolerance:g} % "
        "of the force operator (inf: beyond the case's band, NaN: below it); over the "
        "case's own [frequency] band",
    )


#: A towed case's transfer functions (:class:`cablebody.frequency.towed.TowedResponse`)
#: per metre of the towing point's surge (``x``) or heave (``z``): name -> (attribute,
#: index of the quantity or None, units, description).
_TOWED_QUANTITIES = {
    "body_surge": ("body_motion", 0, "m/m", "the body's surge"),
    "body_heave": ("body_motion", 1, "m/m", "the body's heave"),
    "body_pitch": ("body_motion", 2, "rad/m", "the body's pitch"),
    "top_tension": ("top_tension", None, "N/m", "the tension at the towing point"),
    "body_tension": ("body_tension", None, "N/m", "the tension at the body"),
}
_MOTIONS = {"x": (0, "surge"), "z": (1, "heave")}


def _towed_transfer(attribute: str, index: int | None, column: int, part: str):
    def read(result, options) -> float:
        _at_one_frequency(result)
        values = getattr(result, attribute)[0]
        value = values[index, column] if index is not None else values[column]
        return _part(complex(value), part)

    return read


_TOWED_OUTPUTS = {
    f"{name}_per_{motion}_{part}": Output(
        _towed_transfer(attribute, index, column, part),
        units,
        f"{part} of {description} per metre of the towing point's {label} at the "
        "sweep's frequency (towed cases)",
    )
    for name, (attribute, index, units, description) in _TOWED_QUANTITIES.items()
    for motion, (column, label) in _MOTIONS.items()
    for part in ("real", "imag", "abs")
}


def _frequency_applies(case, name: str) -> str | None:
    """Why output ``name`` does not apply to ``case`` (None if it does): a towed case
    gives the transfer functions from the towing point's motion, an anchored line or a
    tethered body its force operators and quasi-static band."""
    from ..case import Configuration

    towed = case.configuration is Configuration.TOWED
    if towed and name not in _TOWED_OUTPUTS:
        return (
            "is an output of an anchored line or tethered body; a towed case gives the "
            "transfer functions from the towing point's motion, e.g. "
            "'top_tension_per_z_abs', 'body_heave_per_z_abs'"
        )
    if not towed and name in _TOWED_OUTPUTS:
        return "is an output of a towed case (the transfer from the towing point's motion)"
    return None


_FREQUENCY.update(_TOWED_OUTPUTS)


# --- transient ---------------------------------------------------------------------------


def _run_transient(case, options):
    from ..transient import transient

    return transient(case, progress=False)


_TRANSIENT = {
    "max_top_tension": Output(_summary("max_top_tension"), "N", "largest top tension"),
    "min_top_tension": Output(_summary("min_top_tension"), "N", "smallest top tension"),
    "final_top_tension": Output(_summary("final_top_tension"), "N", "final top tension"),
    "final_top_angle": Output(_summary("final_top_angle"), "rad", "final top angle"),
    "settling_time": Output(
        _summary("settling_time"), "s", "time the top tension stays within 1 % of its final value"
    ),
}


def _failures():
    # A failed point is an answer: the physics has none there (NoAnswerError: statics,
    # stability, linearisation, transient) or a solver gave up (NumericalError). Bad input
    # (InputError) and defects (a bare ValueError, IndexError, ...) rise.
    return (NoAnswerError, NumericalError)


def _table() -> dict[str, Analysis]:
    failures = _failures()
    return {
        "statics": Analysis("statics", _run_statics, _STATICS, failures),
        "stability": Analysis("stability", _run_stability, _STABILITY, failures),
        "frequency": Analysis(
            "frequency", _run_frequency, _FREQUENCY, failures, _frequency_applies
        ),
        "transient": Analysis("transient", _run_transient, _TRANSIENT, failures),
    }


#: The analyses a sweep can run, by name.
ANALYSES: dict[str, Analysis] = _table()


def analysis_named(analysis: str | Analysis) -> Analysis:
    """The :class:`Analysis` of a name (or the analysis itself); CaseError if unknown."""
    if isinstance(analysis, Analysis):
        return analysis
    try:
        return ANALYSES[analysis]
    except KeyError:
        raise CaseError(f"analysis: {analysis!r} is not one of {', '.join(ANALYSES)}") from None
