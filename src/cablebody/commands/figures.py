"""The figures the command line and the demo write, and the one place they are written.

The plotting functions draw and return Axes (:mod:`cablebody.plotting`); here each figure
of a report is made without pyplot (:func:`~cablebody.commands.common.new_figure`), drawn
by the result's ``plot``, and :func:`save_figures` writes them as ``<case>_<figure>.png``,
so that two cases written into one folder never overwrite each other.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from .common import new_figure, writing

__all__ = [
    "figure_of",
    "frequency_figures",
    "save_figures",
    "stability_figures",
    "statics_figures",
    "transient_figures",
]


def figure_of(drawn: Any):
    """The Figure of what a plotting function returned: an Axes, an array of Axes or a
    Figure."""
    if isinstance(drawn, (np.ndarray, list, tuple)):
        drawn = np.asarray(drawn, dtype=object).ravel()[0]
    return getattr(drawn, "figure", drawn)


def save_figures(
    figures: Mapping[str, Any], directory: Path, prefix: str, dpi: int = 100
) -> list[Path]:
    """Write each figure as ``directory / f"{prefix}_{key}.png"``.

    Parameters
    ----------
    figures : mapping of str to Axes, array of Axes or Figure
        By figure name (``"force_operators"``), what was drawn.
    directory : Path
        Created if needed.
    prefix : str
        The case name.
    dpi : int

    Returns
    -------
    list of Path
        The files written, in the order of ``figures``. An unwritable folder ends the
        command with one line (:func:`~cablebody.commands.common.writing`).
    """
    paths = []
    with writing(directory):
        directory.mkdir(parents=True, exist_ok=True)
    for key, drawn in figures.items():
        path = directory / f"{prefix}_{key}.png"
        with writing(path):
            figure_of(drawn).savefig(path, dpi=dpi)
        paths.append(path)
    return paths


def statics_figures(result, name: str) -> dict[str, Any]:
    """``{"statics": ...}``: shape, tension and angle on one figure."""
    return {"statics": result.plot(ax=new_figure((12, 5)), kind="overview", title=name)}


def frequency_figures(result, name: str) -> dict[str, Any]:
    """Force operators, spring rates and, with a buoy, RAOs, by their ``kind``."""
    from ..plotting.frequency import frequency_plot_kinds

    return {
        kind: result.plot(ax=new_figure((7, 6)), kind=kind, title=name)
        for kind in frequency_plot_kinds(result)
    }


#: The transient figures and their sizes (inches).
_TRANSIENT_SIZES = {"top_tension": (8, 5), "angles": (8, 5), "snapshots": (8, 6),
                    "overview": (13, 8)}  # fmt: skip


def transient_figures(result, name: str, times=None, kinds=None) -> dict[str, Any]:
    """Top tension, element angles and snapshots, each alone and on one overview (or only
    ``kinds``); ``times`` are the snapshot times, s."""
    figures = {}
    for kind in kinds or _TRANSIENT_SIZES:
        extra = {"times": times} if kind in ("snapshots", "overview") else {}
        figures[kind] = result.plot(ax=new_figure(_TRANSIENT_SIZES[kind]), kind=kind,
                                    title=name, **extra)  # fmt: skip
    return figures


def stability_figures(result, name: str, locus=None, critical=None) -> dict[str, Any]:
    """Both families' zero curves; with a locus over the cable length, the lateral real
    part against it (the critical length marked) and the lateral locus."""
    roots = result.plot(ax=new_figure((11, 4.5)), kind="root_extraction", title=name)
    figures = {"stability_roots": roots}
    if locus is not None:
        figures["lateral_critical_length"] = locus.plot(
            ax=new_figure((6.5, 6)), kind="real_part", critical=critical, title=name
        )
        figures["lateral_locus"] = locus.plot(ax=new_figure((6.5, 5)), title=name)
    return figures
