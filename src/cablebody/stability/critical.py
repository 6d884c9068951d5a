"""Critical cable length and critical speed: where the least-damped root crosses the axis.

DeLaurier (CR-2021 section 4.4, Fig. 13) drew the real part of the lateral root against
the cable length and read the critical length where it crossed zero. Here:

1. **Sample.** All roots of the family in its region at ``points`` values of the
   parameter (geometric spacing), giving the *margin* (largest real part) at each.
2. **Bracket.** The first pair of neighbouring values with the margin changing from
   negative (stable) to non-negative.
3. **Continue and solve.** The crossing root is followed from one end of the bracket by
   Newton's method in small steps of the parameter (continuation), and its real part is
   driven to zero by Brent's method, each evaluation warm-started from the nearest value
   already solved.
4. **Verify.** A full root search at the crossing confirms that no other root of the
   family is less damped there.

The parameter is any dotted case path: ``cable.length`` for the critical length,
``tow.speed`` or ``fluid.current`` (``fluid.current.speed`` for a current with a heading;
towed or tethered) for the critical speed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from .._frozen import freeze_arrays
from ..case import Case, Configuration
from ..environment import UniformCurrent
from ..errors import NoAnswerError, NumericalError
from ..line import line_of
from .errors import StabilityError, StabilityInputError
from .families import check_family
from .problem import StabilityProblem
from .roots import Region
from .solver import polish, solve_family

__all__ = ["CriticalPoint", "critical_length", "critical_speed", "critical_value"]


@dataclass(frozen=True)
class CriticalPoint:
    """Where a family's stability changes as a parameter grows (neutral stability).

    Attributes
    ----------
    parameter : str
        The dotted case path (``"cable.length"``).
    family : {"longitudinal", "lateral"}
    value : float or None
        The parameter at neutral stability (SI: m for a length, m/s for a speed); None if
        the family does not cross within the range.
    growth_rate : complex or None
        The crossing root there (real part ~ 0), 1/s.
    stable_below : bool
        The family was stable at every sampled value below ``value`` (and unstable just
        above it); False for a crossing from unstable to stable.
    values, margins : ndarray, shape (n,)
        The sampled parameter values and the margin (largest real part, 1/s) at each;
        NaN where the analysis failed.
    messages : tuple of str
        Why there is no crossing, or what failed at a sample.
    span, speed : float or None
        For :attr:`lambda_hat` (``b``, m; ``U`` at the crossing, m/s).
    """

    parameter: str
    family: str
    value: float | None
    growth_rate: complex | None
    stable_below: bool
    values: np.ndarray
    margins: np.ndarray
    messages: tuple[str, ...] = ()
    span: float | None = None
    speed: float | None = None

    def __post_init__(self):
        freeze_arrays(self)

    @property
    def frequency_hz(self) -> float | None:
        """``|Im lambda| / (2 pi)`` at the crossing, Hz."""
        return None if self.growth_rate is None else abs(self.growth_rate.imag) / (2 * math.pi)

    @property
    def lambda_hat(self) -> complex | None:
        """DeLaurier's ``lambda b / (2U)`` at the crossing."""
        if self.growth_rate is None or not self.span or not self.speed:
            return None
        return self.growth_rate * self.span / (2 * self.speed)

    @property
    def key(self) -> str:
        """The summary's name of the value: ``critical_length`` for ``cable.length``,
        ``critical_speed`` for a speed (``tow.speed``, ``fluid.current``), else
        ``critical_value``."""
        if self.parameter == "cable.length":
            return "critical_length"
        if self.parameter in ("tow.speed", "fluid.current", "fluid.current.speed"):
            return "critical_speed"
        return "critical_value"

    def summary(self) -> dict:
        """``{"critical_length" (or "critical_speed", "critical_value"): value,
        "critical_frequency_hz": ...}``, SI, None when there is no crossing."""
        return {self.key: self.value, "critical_frequency_hz": self.frequency_hz}

    def _repr_html_(self) -> str:
        """The summary as an HTML table, for Jupyter (:func:`cablebody.io.html.to_html`)."""
        from ..io.html import to_html

        return to_html(self)

    def plot(self, ax=None, **kwargs):
        """The sampled margins against the parameter with the crossing marked
        (:func:`cablebody.plotting.stability.plot_critical`); returns the Axes, writes
        nothing. ``**kwargs``: ``unit=("ft", 0.3048)``, ``title="case name"``."""
        from ..plotting.stability import plot_critical

        return plot_critical(self, ax=ax, **kwargs)

    def to_dataset(self):
        """The sampled margins over ``value`` and the crossing root, as an
        :class:`xarray.Dataset` (:func:`cablebody.io.stability.critical_dataset`)."""
        from ..io.stability import critical_dataset

        return critical_dataset(self)


def _problem(case: Case, path: str, value: float) -> StabilityProblem:
    return StabilityProblem.from_case(case.replace({path: float(value)}))


def critical_value(
    case: Case,
    path: str,
    bounds: tuple[float, float],
    family: str = "lateral",
    points: int = 16,
    region: Region | None = None,
    xtol: float = 1e-9,
) -> CriticalPoint:
    """The value of the case parameter ``path`` at which ``family`` becomes unstable.

    Parameters
    ----------
    case : Case
    path : str
        Dotted path of a numeric field (SI values), e.g. ``"cable.length"``.
    bounds : (low, high)
        The range searched (``0 < low < high``; geometric sampling).
    family : {"longitudinal", "lateral"}
    points : int
        Samples before bracketing.
    region : Region, optional
        Where roots are looked for at every sample (default: each sample's own region).
    xtol : float
        Relative tolerance on the critical value.

    A sample at which the analysis has no answer (no equilibrium, a failed search) is
    recorded as a NaN margin with its message.

    Raises
    ------
    StabilityInputError
        For bounds that are not ``0 < low < high``, or an unknown family.
    StabilityError
        If the crossing root cannot be followed across the bracket.
    """
    check_family(family)
    low, high = float(bounds[0]), float(bounds[1])
    if not 0 < low < high:
        raise StabilityInputError(f"bounds must satisfy 0 < low < high, got {bounds}")
    values = np.geomspace(low, high, int(points))
    margins = np.full(len(values), np.nan)
    leading: list[complex | None] = [None] * len(values)
    scales = np.full(len(values), np.nan)
    messages: list[str] = []
    span = speed = None
    for i, value in enumerate(values):
        try:
            problem = _problem(case, path, value)
            roots = solve_family(problem, family, region, modes=False)
        except (NoAnswerError, NumericalError) as error:
            messages.append(f"{path} = {value:.6g}: {' '.join(str(error).split())}")
            continue
        if not roots.complete:
            messages.append(f"{path} = {value:.6g}: " + "; ".join(roots.messages))
        margins[i] = roots.margin
        scales[i] = roots.region.size
        if roots.least_damped is not None:
            leading[i] = roots.least_damped.growth_rate
        span, speed = problem.body.span, problem.body.speed
    crossing = None
    for i in range(len(values) - 1):
        if np.isfinite(margins[i]) and np.isfinite(margins[i + 1]):
            if (margins[i] < 0) != (margins[i + 1] < 0):
                crossing = i
                break
    messages = _compact(messages)
    if crossing is None:
        finite = margins[np.isfinite(margins)]
        if finite.size and np.all(finite < 0):
            messages.append(f"stable over the whole range {path} = {low:.6g} to {high:.6g}")
        elif finite.size and np.all(finite >= 0):
            messages.append(f"unstable over the whole range {path} = {low:.6g} to {high:.6g}")
        return CriticalPoint(
            path, family, None, None, False, values, margins, tuple(messages), span, speed
        )
    stable_below = margins[crossing] < 0
    unstable = crossing + 1 if stable_below else crossing
    value, root, speed = _bracket(
        case, path, family, values[crossing], values[crossing + 1],
        values[unstable], leading[unstable], scales[unstable], xtol,
    )  # fmt: skip
    stable_below = bool(stable_below and np.all(margins[: crossing + 1] < 0))
    _verify(case, path, family, value, root, region)
    return CriticalPoint(
        path, family, value, root, stable_below, values, margins, tuple(messages), span, speed
    )


def _compact(messages: list[str]) -> list[str]:
    if len(messages) <= 2:
        return messages
    return [messages[0], f"(and {len(messages) - 1} more samples failed or were incomplete)"]


def _bracket(case, path, family, lower, upper, unstable, start, scale, xtol):
    """Follow the crossing root from the unstable end of the bracket to the other end,
    then drive its real part to zero (Brent)."""
    known: dict[float, complex] = {float(unstable): complex(start)}
    stable = lower if unstable == upper else upper

    def root_at(value: float) -> complex:
        nearest = min(known, key=lambda v: abs(math.log(v / value)))
        guess = known[nearest]
        # Continuation in a few steps, so that Newton stays on the same root.
        steps = max(1, math.ceil(abs(math.log(value / nearest)) / 0.02))
        for v in np.geomspace(nearest, value, steps + 1)[1:]:
            problem = _problem(case, path, v)
            roots, converged, _ = polish(problem, family, [guess], scale)
            if not converged[0]:
                raise StabilityError(
                    f"lost the crossing root while following it to {path} = {v:.6g}"
                )
            guess = roots[0]
            known[float(v)] = guess
        return guess

    def real_part(value: float) -> float:
        return root_at(value).real

    if real_part(stable) >= 0:
        raise StabilityError(
            f"the crossing root followed from {path} = {unstable:.6g} is not stable at "
            f"{stable:.6g}: another root crossed (sample more finely, length_points)"
        )
    value = brentq(real_part, lower, upper, xtol=xtol * lower, rtol=4 * np.finfo(float).eps)
    problem = _problem(case, path, value)
    return float(value), complex(root_at(value)), problem.body.speed


def _verify(case, path, family, value, root, region):
    problem = _problem(case, path, value)
    roots = solve_family(problem, family, region, modes=False)
    tolerance = 1e-6 * roots.region.size
    if roots.margin > abs(root.real) + tolerance:
        raise StabilityError(
            f"at {path} = {value:.6g} another {family} root is less damped than the one "
            "that crossed: the critical value is not where the first root crosses"
        )


def critical_length(
    case: Case,
    family: str = "lateral",
    bounds: tuple[float, float] | None = None,
    points: int | None = None,
    region: Region | None = None,
) -> CriticalPoint:
    """The cable length at which ``family`` becomes unstable (DeLaurier's ``L_cr``).

    ``bounds`` (m) and ``points`` default to the case's ``[stability]`` ``length_range``
    (0.1 to 5 times the case's length) and ``length_points``.

    Raises
    ------
    StabilityInputError
        For a composite line (vary one section's length with :func:`critical_value` and
        ``"cable.sections.<i>.length"``).
    """
    settings = case.stability
    line = line_of(case)
    if len(line.sections) > 1:
        raise StabilityInputError(
            "critical length: the line has several sections; vary one with "
            "critical_value(case, 'cable.sections.<i>.length', bounds)"
        )
    if bounds is None:
        given = settings.length_range
        length = line.length
        bounds = given if given is not None else (0.1 * length, 5.0 * length)
    return critical_value(
        case, "cable.length", bounds, family, points or settings.length_points, region
    )


def critical_speed(
    case: Case,
    family: str = "lateral",
    bounds: tuple[float, float] | None = None,
    points: int | None = None,
    region: Region | None = None,
) -> CriticalPoint:
    """The speed (tow speed, or the stream's for a tethered body) of neutral stability.

    ``bounds`` (m/s) default to the ``[stability]`` ``speed_range`` (0.2 to 3 times the
    case's speed).
    """
    line = line_of(case)
    stream = line.stream
    current = case.fluid.current  # the case's words name the path to vary
    if line.configuration is Configuration.TOWED:
        path, speed = "tow.speed", float(np.hypot(*stream.frame_velocity[:2]))
    elif isinstance(current, float):
        path, speed = "fluid.current", float(stream.along_x(0.0))
    elif isinstance(current, UniformCurrent):
        path, speed = "fluid.current.speed", float(np.hypot(*stream.current(0.0)[:2]))
    else:
        raise StabilityInputError("a critical speed needs a uniform stream (fluid.current)")
    if not speed > 0:
        raise StabilityInputError(f"{path} is {speed:g}: a critical speed needs a moving stream")
    given = case.stability.speed_range
    if bounds is None:
        bounds = given if given is not None else (0.2 * speed, 3.0 * speed)
    return critical_value(
        case, path, bounds, family, points or case.stability.length_points, region
    )
