"""Figures of a frequency response: force operators, Breslin's Fig. 2, RAOs.

Drawing only: every number comes from the :class:`FrequencyResult`. matplotlib is imported
inside the functions.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from ..frequency.result import FrequencyResult

__all__ = ["frequency_figures", "plot_operators", "plot_raos", "plot_spring_rates"]

_LABELS = (("dX/dxdot", "dX/dzdot"), ("dZ/dxdot", "dZ/dzdot"))


def plot_operators(result: FrequencyResult, axes=None):
    """Amplitude and phase of the four force-velocity derivatives against frequency."""
    import matplotlib.pyplot as plt

    if axes is None:
        _, axes = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    omega = result.omega
    operators = result.velocity_operators
    for row in range(2):
        for column in range(2):
            value = operators[:, row, column]
            label = _LABELS[row][column]
            axes[0].semilogy(omega, np.abs(value), label=label)
            axes[1].plot(omega, np.degrees(np.angle(value)), label=label)
    axes[0].set_ylabel("|force / top velocity| (N s/m)")
    axes[1].set_ylabel("phase (deg)")
    axes[1].set_xlabel("omega (rad/s)")
    axes[0].legend(fontsize=8)
    axes[0].set_title("Force operators (force on the top support by the cable)")
    return axes[0].figure


def plot_spring_rates(result: FrequencyResult, ax=None):
    """Breslin's Fig. 2: restoring rates ``-Re K_xx``, ``-Re K_zz`` over their static values.

    Against ``omega l / c`` (``c = sqrt(T0 / ((1 + T0/EA) m_n))``, top tension) for surge and
    ``omega l / kappa`` (``kappa = sqrt(EA / m)``) for heave (Breslin eqs 22-23), with
    Breslin's taut-cable curve ``x cot x`` for comparison.
    """
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(7, 4.5))
    case = result.case
    props = case.cable.properties(case.fluid.density, case.fluid.gravity)
    length = case.cable.length
    omega = result.omega
    impedance = result.impedance
    static = -result.cable.static_impedance
    tension = result.equilibrium.top_tension
    stretch = 1.0 + tension * props.compliance
    c = np.sqrt(tension / (stretch * (props.mass_per_length + props.added_mass_per_length)))
    x_surge = omega * length / c

    def masked(values):
        values = np.array(values, float)
        values[np.abs(values) > 20] = np.nan  # the poles at multiples of pi
        return values

    surge = masked(-impedance[:, 0, 0].real / static[0, 0])
    ax.plot(x_surge, surge, label="surge: -Re K_xx / K_xx(0)")
    if props.axial_stiffness is not None:
        kappa = np.sqrt(props.axial_stiffness / props.mass_per_length)
        x_heave = omega * length / kappa
        heave = masked(-impedance[:, 1, 1].real / static[1, 1])
        ax.plot(x_heave, heave, label="heave: -Re K_zz / K_zz(0)")
    top = max(x_surge.max(), 1e-3)
    x = np.linspace(1e-3, top, 2000)
    with np.errstate(divide="ignore", invalid="ignore"):
        curve = x / np.tan(x)
    curve[np.abs(curve) > 20] = np.nan
    ax.plot(x, curve, "k:", lw=1, label="x cot x (Breslin eq. 66)")
    ax.axhline(0, color="grey", lw=0.5)
    ax.set_ylim(-5, 2)
    ax.set_xlabel("omega l / c  (surge),  omega l / kappa  (heave)")
    ax.set_ylabel("normalised spring rate")
    ax.legend(fontsize=8)
    ax.set_title("Normalised spring rates (Breslin Fig. 2)")
    return ax.figure


def plot_raos(result: FrequencyResult, axes=None):
    """Amplitude and phase of the buoy's surge, heave and pitch per unit wave amplitude."""
    import matplotlib.pyplot as plt

    if axes is None:
        _, axes = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    for k, name in enumerate(("surge (m/m)", "heave (m/m)", "pitch (rad/m)")):
        value = result.buoy.rao[:, k]
        axes[0].plot(result.omega, np.abs(value), label=name)
        axes[1].plot(result.omega, np.degrees(np.angle(value)), label=name)
    axes[0].plot(
        result.omega,
        np.abs(result.buoy.top_tension) / max(result.equilibrium.top_tension, 1e-300),
        "k--",
        label="top tension / T0 (1/m)",
    )
    for w in result.natural_frequencies if result.natural_frequencies is not None else ():
        if np.isfinite(w):
            axes[0].axvline(w, color="grey", lw=0.5, ls=":")
    axes[0].set_ylabel("amplitude per wave amplitude")
    axes[1].set_ylabel("phase (deg)")
    axes[1].set_xlabel("omega (rad/s)")
    axes[0].legend(fontsize=8)
    axes[0].set_title("Moored buoy response (natural frequencies dotted)")
    return axes[0].figure


def frequency_figures(result: FrequencyResult, directory=None, dpi: int = 110) -> dict:
    """All the figures of a result, by name; written as PNG into ``directory`` if given."""
    import matplotlib.pyplot as plt

    figures = {"force_operators": plot_operators(result), "spring_rates": plot_spring_rates(result)}
    if result.buoy is not None:
        figures["raos"] = plot_raos(result)
    if directory is not None:
        directory = Path(directory)
        directory.mkdir(parents=True, exist_ok=True)
        for name, figure in figures.items():
            figure.savefig(directory / f"{name}.png", dpi=dpi)
            plt.close(figure)
    return figures
