"""The frequency-response verb: the force operators of the case's cable (Breslin 1974) and,
with a ``[buoy]``, the moored buoy's response to waves."""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

import numpy as np

from ..case import Case, CaseError, Configuration
from ..errors import LinearisationError, NotApplicableError
from ..line import line_of
from ..linear import LinearCable, check_linearisable
from ..settings.frequency import FrequencySettings
from ..statics import statics
from ..statics.result import StaticsResult
from ..verbs import apply_overrides, check_equilibrium

if TYPE_CHECKING:
    from ..system.model import System
from .coupling import buoy_response, natural_frequencies
from .operators import CableOperators, cable_operators
from .result import FrequencyResult
from .sea import sea_state_response
from .towed import TowedResponse, towed_response

__all__ = ["drag_linearisation", "frequency"]


def frequency(
    case: Case | System,
    *,
    equilibrium: StaticsResult | None = None,
    omega=None,
    **overrides,
) -> FrequencyResult:
    """Force operators of the case's cable and, with a ``[buoy]``, the buoy's response; of a
    system (:class:`cablebody.System`), the mooring's 6x6 impedance at each body
    (:func:`cablebody.system.mooring_impedance`, with ``omega=`` given).

    Parameters
    ----------
    case : Case
        An anchored line (``[ends]``: the fairlead is the top, held by the buoy) or a
        tethered body; the bottom end is held fixed. The line may be composite, with
        clump weights, floats and mid-line bodies (point masses with their drag and
        lift) along it; its equilibrium must be planar. Part of it may rest on the seabed
        (the moving touchdown, docs/theory/grounded.md).
    equilibrium : StaticsResult, optional
        The statics of ``case``, if already solved.
    omega : array_like, optional, rad/s
        Frequencies (the ``[frequency] values``); default those of the case's
        ``[frequency]`` section.
    **overrides
        Fields of the case's ``[frequency]`` settings (``method="segments"``,
        ``drag="equivalent"``, ``range=[0.1, 2.0]``, ...), as in a case file.

    Returns
    -------
    FrequencyResult

    Raises
    ------
    CaseError
        No frequencies, or a bad setting.
    NotApplicableError
        A buoy on a configuration other than ``[ends]``, a non-planar
        case, a mid-line body with rigid-body data, or an attachment on the top end.
    StaticsError, LinearisationError
        When the equilibrium or the linearised cable has no answer.
    """
    from ..system.model import System  # lazily: the system package is built on this one

    if isinstance(case, System):
        return _system(case, equilibrium, omega, overrides)
    if omega is not None:
        overrides = {
            **overrides,
            "values": tuple(np.atleast_1d(np.asarray(omega, float))),
            "range": None,
        }
    elif "values" in overrides or "range" in overrides:
        overrides = {"range": None, "values": None, **overrides}
    case = apply_overrides(case, "frequency", overrides)
    if case.frequency is None and case.waves is not None:
        # a sea state alone: the response on its own grid
        grid = tuple(case.waves.grid(case.waves.points).tolist())
        case = case.model_copy(update={"frequency": FrequencySettings(values=grid)})
    settings = case.frequency
    if settings is None:
        raise CaseError(
            "frequency: give the frequencies (a [frequency] section, [waves] or omega=)"
        )
    omega = settings.angular_frequencies()
    if case.buoy is not None and case.configuration is not Configuration.TWO_POINT:
        raise NotApplicableError("buoy: a [buoy] is moored by a line between [ends] (its fairlead)")
    if case.configuration is Configuration.TOWED:
        return _towed(case, omega, equilibrium)
    try:
        check_linearisable(line_of(case))
    except NotApplicableError as error:
        raise NotApplicableError(f"frequency: {error}") from None
    equilibrium = check_equilibrium(case, equilibrium) or statics(case)
    result = _respond(case, omega, equilibrium)
    if case.waves is None:
        return result
    sea_omega = case.waves.grid(case.waves.points)
    on_sea = result if np.array_equal(sea_omega, omega) else _respond(case, sea_omega, equilibrium)
    sea = sea_state_response(on_sea, case.waves, case.rao)
    return dataclasses.replace(result, sea=sea)


def _system(system, equilibrium, omega, overrides):
    """A system's mooring impedance at its bodies (:func:`cablebody.system.mooring_impedance`):
    ``omega`` is needed; the overrides are its ``drag``, ``amplitude``, ``method``,
    ``segments`` and ``rtol``."""
    from ..system.impedance import mooring_impedance
    from ..system.result import SystemStaticsResult

    known = {"drag", "amplitude", "method", "segments", "rtol"}
    unknown = sorted(set(overrides) - known)
    if unknown:
        raise CaseError(
            f"frequency: {unknown[0]!r} is not a setting of a system's impedance "
            f"(expected one of {', '.join(sorted(known))})"
        )
    settings = system.frequency
    if omega is None:
        if settings is None:
            raise CaseError(
                "frequency: a system needs its frequencies: a [frequency] section or "
                "omega=[...] (rad/s)"
            )
        omega = settings.angular_frequencies()
    if settings is not None:
        overrides = {name: getattr(settings, name) for name in known} | overrides
    if equilibrium is not None and not isinstance(equilibrium, SystemStaticsResult):
        raise CaseError("frequency: equilibrium= must be the system's cb.statics result")
    equilibrium = equilibrium if equilibrium is not None else statics(system)
    return mooring_impedance(equilibrium, omega, **overrides)


def _towed(case: Case, omega: np.ndarray, equilibrium: StaticsResult | None) -> TowedResponse:
    """A towed system's transfer functions from its towing point's motion and, with
    ``[waves]`` and ``[rao]``, its responses in that sea."""
    equilibrium = check_equilibrium(case, equilibrium) or statics(case)
    result = towed_response(case, omega, equilibrium)
    if case.waves is None:
        return result
    on_sea = towed_response(case, case.waves.grid(case.waves.points), equilibrium)
    return dataclasses.replace(result, sea=sea_state_response(on_sea, case.waves, case.rao))


def _respond(case: Case, omega: np.ndarray, equilibrium: StaticsResult) -> FrequencyResult:
    """The frequency response of ``case`` at ``omega`` about ``equilibrium``."""
    settings = case.frequency
    linearisation = drag_linearisation(case)
    drag = "jacobian" if linearisation == "equivalent" else linearisation
    cable = LinearCable.from_statics(
        equilibrium,
        drag=drag,
        rotating_stream=settings.rotating_stream,
        wall_tension=settings.wall_tension,
    )
    options = {
        "method": settings.method,
        "segments": settings.segments,
        "rtol": settings.rtol,
        "points": settings.points,
    }
    equivalent = linearisation == "equivalent"
    buoy = case.buoy
    if not equivalent or buoy is None:
        operators = cable_operators(
            cable, omega, equivalent_amplitude=settings.amplitude if equivalent else None, **options
        )
    else:
        operators = _coupled_equivalent(cable, buoy, omega, settings, options)
    response = None
    frequencies = None
    heave = None
    if buoy is not None:
        top_force = equilibrium.top_force  # of the cable on the buoy (the top support)
        response = buoy_response(buoy, omega, operators.impedance, top_force, equilibrium.top_angle)

        def impedance_at(w: float) -> np.ndarray:
            return cable.end_impedance(np.array([1j * w]), **options)[0]

        frequencies = natural_frequencies(buoy, impedance_at, top_force)
        heave = float(natural_frequencies(buoy, impedance_at, top_force, dofs=(1,))[0])
    return FrequencyResult(
        case=case,
        equilibrium=equilibrium,
        cable=operators,
        buoy=response,
        natural_frequencies=frequencies,
        heave_natural_frequency=heave,
        drag=linearisation,
    )


def drag_linearisation(case: Case) -> str:
    """The drag linearisation a frequency response of ``case`` uses: its ``[frequency]
    drag``, with ``"auto"`` resolved to ``"equivalent"`` in still water (the Jacobian of a
    quadratic drag about zero velocity is zero: no damping) and ``"jacobian"`` in a stream
    or for a line with no drag law at all.
    """
    name = case.frequency.drag
    if name != "auto":
        return name
    line = line_of(case)
    dragged = any(section.drag is not None for section in line.sections)
    # a line without a drag law has no damping to linearise either way
    return "equivalent" if line.stream.at_rest and dragged else "jacobian"


def _coupled_equivalent(cable, buoy, omega, settings, options) -> CableOperators:
    """Equivalent linearisation about the buoy's own motion in waves of given amplitude.

    The operators (and so the RAOs, which are per unit wave amplitude of the system
    linearised at ``wave_amplitude``) are iterated with the buoy; the dynamic state along
    the cable reported is that of the Jacobian linearisation.
    """
    from ..linear.equivalent import equivalent_response

    base = cable_operators(cable, omega, **options)
    equilibrium = cable.equilibrium.result
    a = settings.wave_amplitude
    impedance = base.impedance.copy()
    iterations = np.zeros(omega.size, int)
    for i, w in enumerate(omega):
        k = impedance[i]
        motion = None
        for _ in range(50):
            rao = buoy_response(buoy, [w], k[None], equilibrium.top_force, equilibrium.top_angle)
            new_motion = a * rao.attachment_motion[0]
            if motion is not None and np.max(np.abs(new_motion - motion)) <= 1e-6 * np.max(
                np.abs(new_motion)
            ):
                break
            motion = new_motion
            solved = equivalent_response(cable, w, motion, "in-plane", "top", settings.segments)
            k = solved.response.impedance[0]
            iterations[i] += solved.iterations
        else:
            raise LinearisationError(
                f"the buoy and the equivalent linearisation did not settle at omega = {w:.6g} rad/s"
            )
        impedance[i] = k
    from .operators import _top_values

    top_tension, top_angle = _top_values(cable, impedance)
    return CableOperators(
        omega=base.omega,
        impedance=impedance,
        lateral_impedance=base.lateral_impedance,
        top_tension=top_tension,
        top_angle=top_angle,
        arc_length=base.arc_length,
        tension=base.tension,
        angle=base.angle,
        displacement=base.displacement,
        iterations=iterations,
        static_impedance=base.static_impedance,
    )
