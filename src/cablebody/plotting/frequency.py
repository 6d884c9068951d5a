"""Figures of a frequency response: force operators, Breslin's Fig. 2, RAOs.

Drawing only: every number comes from the :class:`FrequencyResult`. matplotlib is imported
inside the functions. The axes policy (``ax=None``: a pyplot figure; a Figure or a
sequence of Axes: drawn there) is that of :mod:`cablebody.plotting._axes`; nothing here
writes a file.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..line import line_of
from ._axes import multi_axes, plain_ticks

if TYPE_CHECKING:
    from ..frequency.result import FrequencyResult

__all__ = [
    "ZERO_OPERATOR_TOLERANCE",
    "frequency_plot_kinds",
    "is_taut_vertical",
    "plot_operators",
    "plot_raos",
    "plot_spring_rates",
]

_LABELS = (("dX/dxdot", "dX/dzdot"), ("dZ/dxdot", "dZ/dzdot"))
_STYLES = {(0, 0): ("C0", "-"), (0, 1): ("C1", "-"), (1, 0): ("C2", "--"), (1, 1): ("C3", "-")}

#: A force operator whose largest magnitude over frequency is below this fraction of the
#: largest of the four is zero (by symmetry, e.g. the cross terms of a vertical line, found
#: at 1e-19 to 1e-11 of 1e4 N s/m): it is listed, not drawn.
ZERO_OPERATOR_TOLERANCE = 1e-9
#: Breslin's Fig. 2 range of the normalised spring rate; beyond it (near the poles at
#: multiples of pi, or a resonance) the curve leaves the axis.
SPRING_RATE_LIMITS = (-5.0, 2.0)
#: A tangent within this angle of the vertical everywhere makes a taut vertical line, rad.
VERTICAL_TOLERANCE = 1e-3


def _titled(ax, title: str | None, text: str) -> None:
    ax.set_title(f"{title}: {text}" if title else text, fontsize=10)


def _two_panels(ax, figsize=(7, 6)):
    """``(amplitude_axes, phase_axes)``; a single Axes given gets the amplitude alone
    (phase None)."""
    if hasattr(ax, "plot"):
        return ax, None
    return tuple(multi_axes(ax, 2, lambda figure: figure.subplots(2, 1, sharex=True), figsize))


def _finish_phase(amplitude_ax, phase_ax, omega, legend_loc: str) -> np.ndarray:
    """Labels, limits and legends of the phase panel (the x axis on the amplitude panel
    when it is alone); the drawn panels as an array."""
    panels = [amplitude_ax] if phase_ax is None else [amplitude_ax, phase_ax]
    bottom = panels[-1]
    if phase_ax is not None:
        phase_ax.set_ylabel("phase (deg)")
        phase_ax.set_ylim(-200, 200)
        phase_ax.set_yticks([-180, -90, 0, 90, 180])
    bottom.set_xlabel("omega (rad/s)")
    for panel in panels:
        panel.set_xlim(omega.min(), omega.max())
        panel.legend(fontsize=8, loc=legend_loc)
        panel.grid(alpha=0.3)
    return np.asarray(panels, dtype=object)


def frequency_plot_kinds(result: FrequencyResult) -> tuple[str, ...]:
    """The kinds of :meth:`FrequencyResult.plot` this result has (``"raos"`` needs a buoy)."""
    kinds = ("force_operators", "spring_rates")
    return (*kinds, "raos") if result.buoy is not None else kinds


def plot_operators(
    result: FrequencyResult,
    ax=None,
    *,
    title: str | None = None,
    zero_tolerance: float = ZERO_OPERATOR_TOLERANCE,
) -> np.ndarray:
    """Amplitude and phase of the four force-velocity derivatives against frequency.

    Parameters
    ----------
    result : FrequencyResult
    ax : pair of Axes or Figure, optional
        ``(amplitude_axes, phase_axes)``; a single Axes gets the amplitude alone; a new
        pyplot figure if not given.
    title : str, optional
        The case name, put before the description in the title.
    zero_tolerance : float
        An operator below ``zero_tolerance`` times the largest of the four, at every
        frequency, is zero to round-off: it is not drawn, and a note on the amplitude panel
        names it.

    Returns
    -------
    ndarray of two matplotlib Axes
        Amplitude (N s/m, log scale) and phase (deg) against omega (rad/s) (the amplitude
        alone when a single Axes was given). Equal cross
        terms (reciprocity, ``dX/dzdot = dZ/dxdot``) are both drawn, the second dashed, and
        the legend says they coincide.
    """
    amplitude_ax, phase_ax = _two_panels(ax)
    omega = result.omega
    operators = np.asarray(result.velocity_operators)
    largest = float(np.nanmax(np.abs(operators))) if operators.size else 0.0
    omitted = []
    reciprocal = np.allclose(operators[:, 0, 1], operators[:, 1, 0], rtol=1e-6, atol=0.0)
    for row, column in np.ndindex(2, 2):
        value = operators[:, row, column]
        label = _LABELS[row][column]
        if np.nanmax(np.abs(value)) <= zero_tolerance * largest:
            omitted.append(label)
            continue
        if (row, column) == (1, 0) and reciprocal and _LABELS[0][1] not in omitted:
            label += " (= dX/dzdot)"
        colour, style = _STYLES[row, column]
        amplitude_ax.semilogy(omega, np.abs(value), style, color=colour, label=label)
        if phase_ax is not None:
            phase_ax.plot(omega, np.degrees(np.angle(value)), style, color=colour, label=label)
    if omitted:
        amplitude_ax.text(
            0.01, 0.02,
            f"{', '.join(omitted)}: zero by symmetry (below {zero_tolerance:.0e} of the "
            "largest operator), not drawn",
            transform=amplitude_ax.transAxes, fontsize=7, color="0.3",
        )  # fmt: skip
    amplitude_ax.set_ylabel("|force / top velocity| (N s/m)")
    panels = _finish_phase(amplitude_ax, phase_ax, omega, "best")
    _titled(amplitude_ax, title, "force operators (force on the top support by the cable)")
    return panels


def is_taut_vertical(result: FrequencyResult) -> bool:
    """Whether the line is taut and vertical (every tangent within
    :data:`VERTICAL_TOLERANCE` of the vertical) with an axial stiffness: the case for
    which Breslin's closed form (``x cot x``, eq. 66) holds: a uniform line."""
    angle = np.asarray(result.equilibrium.angle, float)
    vertical = bool(np.all(np.abs(np.abs(angle) - np.pi / 2) < VERTICAL_TOLERANCE))
    line = line_of(result.case)
    return (
        vertical
        and line.is_uniform
        and line.sections[0].axial_stiffness is not None
        and not line.seabed
    )


def _broken_at_poles(x, y, jump: float):
    """``(x, y)`` with NaN inserted between neighbours more than ``jump`` apart, so that a
    pole is not drawn as a vertical line; values beyond -+20 are dropped (the poles)."""
    x, y = np.asarray(x, float), np.array(y, float)
    y[np.abs(y) > 20] = np.nan
    cuts = np.flatnonzero(np.abs(np.diff(y)) > jump) + 1
    return np.insert(x, cuts, np.nan), np.insert(y, cuts, np.nan)


def plot_spring_rates(result: FrequencyResult, ax=None, *, title: str | None = None):
    """Restoring rates ``-Re K_xx``, ``-Re K_zz`` over their static values (Breslin Fig. 2).

    For a taut vertical line (:func:`is_taut_vertical`) against Breslin's variables,
    ``omega l / c`` (``c = sqrt(T0 / ((1 + T0/EA) m_n))``) for surge and ``omega l / kappa``
    (``kappa = sqrt(EA / m)``) for heave (eqs 22-23), each with his closed form
    ``x cot x`` (eq. 66). For any other line (a catenary) against omega (rad/s), without
    the closed form, which does not apply to it.

    Parameters
    ----------
    result : FrequencyResult
    ax : pair of Axes or Figure, optional
        ``(surge_axes, heave_axes)``; a new pyplot figure if not given.
    title : str, optional
        The case name, put before the description in the title.

    Returns
    -------
    ndarray of two matplotlib Axes
        Surge and heave. The y range is Breslin's, :data:`SPRING_RATE_LIMITS` (-5 to 2
        times the static rate); near a pole or a resonance the curve leaves it, and is
        broken there rather than joined by a vertical line.
    """
    surge_ax, heave_ax = multi_axes(ax, 2, lambda figure: figure.subplots(2, 1), figsize=(7, 6))
    line = line_of(result.case)
    props, length = line.sections[0], line.length  # the closed form's: a uniform line
    omega = np.asarray(result.omega, float)
    impedance = result.impedance
    static = -result.cable.static_impedance
    taut = is_taut_vertical(result)
    rates = {
        "surge": -impedance[:, 0, 0].real / static[0, 0],
        "heave": -impedance[:, 1, 1].real / static[1, 1],
    }
    if taut:
        tension = result.equilibrium.top_tension
        stretch = 1.0 + tension * props.compliance
        c = np.sqrt(tension / (stretch * (props.mass_per_length + props.added_mass_per_length)))
        kappa = np.sqrt(props.axial_stiffness / props.mass_per_length)
        abscissae = {"surge": omega * length / c, "heave": omega * length / kappa}
        names = {"surge": "omega l / c (-)", "heave": "omega l / kappa (-)"}
    else:
        abscissae = {"surge": omega, "heave": omega}
        names = {"surge": "omega (rad/s)", "heave": "omega (rad/s)"}
    jump = SPRING_RATE_LIMITS[1] - SPRING_RATE_LIMITS[0]
    for panel, key, symbol in ((surge_ax, "surge", "K_{xx}"), (heave_ax, "heave", "K_{zz}")):
        x = abscissae[key]
        panel.plot(*_broken_at_poles(x, rates[key], jump), color="C0" if key == "surge" else "C1",
                   label=f"{key}: $-\\mathrm{{Re}}\\,{symbol} / {symbol}(0)$")  # fmt: skip
        if taut:
            grid = np.linspace(max(x.min(), 1e-6), x.max(), 2000)
            with np.errstate(divide="ignore", invalid="ignore"):
                curve = grid / np.tan(grid)
            panel.plot(*_broken_at_poles(grid, curve, jump), "k:", lw=1,
                       label="taut string x cot x (Breslin eq. 66)")  # fmt: skip
        panel.axhline(0, color="grey", lw=0.5)
        panel.set_ylim(*SPRING_RATE_LIMITS)
        panel.set_xlim(x.min(), x.max())
        panel.set_xlabel(names[key])
        panel.set_ylabel(f"{key} rate / static rate (-)")
        panel.legend(fontsize=8, loc="upper left" if key == "heave" else "lower left")
        panel.grid(alpha=0.3)
        plain_ticks(panel, "both")
    if not taut:
        surge_ax.text(
            0.99, 0.97,
            "not a taut vertical line: Breslin's x cot x (eq. 66) does not apply",
            transform=surge_ax.transAxes, ha="right", va="top", fontsize=7, color="0.3",
        )  # fmt: skip
    heave_ax.text(
        0.99, 0.03,
        f"y range {SPRING_RATE_LIMITS[0]:g} to {SPRING_RATE_LIMITS[1]:g} (Breslin Fig. 2); "
        "the curve leaves it near poles and resonances",
        transform=heave_ax.transAxes, ha="right", va="bottom", fontsize=7, color="0.3",
    )  # fmt: skip
    _titled(surge_ax, title, "normalised spring rates (Breslin Fig. 2)")
    return np.asarray([surge_ax, heave_ax], dtype=object)


def plot_raos(result: FrequencyResult, ax=None, *, title: str | None = None) -> np.ndarray:
    """Amplitude and phase of the buoy's surge, heave and pitch per unit wave amplitude.

    Parameters
    ----------
    result : FrequencyResult
        With a buoy (``result.buoy``).
    ax : pair of Axes or Figure, optional
        ``(amplitude_axes, phase_axes)``; a single Axes gets the amplitude alone; a new
        pyplot figure if not given.
    title : str, optional
        The case name, put before the description in the title.

    Returns
    -------
    ndarray of two matplotlib Axes
        The x axis is the computed range of omega; the natural frequencies inside it are
        dotted, those outside it are listed in a note.
    """
    if result.buoy is None:
        raise ValueError("plot_raos: this result has no buoy (the case has no [buoy])")
    amplitude_ax, phase_ax = _two_panels(ax)
    omega = np.asarray(result.omega, float)
    for k, name in enumerate(("surge (m/m)", "heave (m/m)", "pitch (rad/m)")):
        value = result.buoy.rao[:, k]
        amplitude_ax.plot(omega, np.abs(value), label=name)
        if phase_ax is not None:
            phase_ax.plot(omega, np.degrees(np.angle(value)), label=name)
    amplitude_ax.plot(
        omega,
        np.abs(result.buoy.top_tension) / max(result.equilibrium.top_tension, 1e-300),
        "k--",
        label="top tension / T0 (1/m)",
    )
    natural = [] if result.natural_frequencies is None else list(result.natural_frequencies)
    natural = [float(w) for w in natural if np.isfinite(w)]
    inside = [w for w in natural if omega.min() <= w <= omega.max()]
    outside = [w for w in natural if w not in inside]
    for i, w in enumerate(inside):
        amplitude_ax.axvline(w, color="grey", lw=0.8, ls=":",
                             label="natural frequency" if i == 0 else None)  # fmt: skip
    if outside:
        amplitude_ax.text(
            0.99, 0.97,
            "outside the range: natural frequency "
            + ", ".join(f"{w:.3g}" for w in outside) + " rad/s",
            transform=amplitude_ax.transAxes, ha="right", va="top", fontsize=7, color="0.3",
        )  # fmt: skip
    amplitude_ax.set_ylabel("amplitude per unit wave amplitude\n(m/m, rad/m, 1/m)")
    panels = _finish_phase(amplitude_ax, phase_ax, omega, "upper left")
    plain_ticks(amplitude_ax)
    _titled(amplitude_ax, title, "moored buoy response")
    return panels
