"""One point of a sweep: change the case, run the analysis, read the outputs.

:func:`compute_points` is what an executor runs, in whatever process: a pure function of
its task (the case, the analysis, the outputs, the points), so the same point gives the
same bits on every executor. A failure the analysis can meet (the ``failures`` of the
:class:`~cablebody.sweep.outputs.Analysis`: a :class:`~cablebody.errors.NoAnswerError` such
as no equilibrium, a slack cable or unverified roots, or a
:class:`~cablebody.errors.NumericalError`) is caught and recorded as NaN with its message;
bad input (:class:`~cablebody.errors.InputError`) and defects rise.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from ..case import Case
from .checkpoint import PointRecord
from .outputs import Analysis, analysis_named

__all__ = ["PointTask", "compute_points"]


@dataclass(frozen=True)
class PointTask:
    """Some points of one sweep, computed together by one worker.

    Attributes
    ----------
    case : Case
        The base case.
    analysis : str or Analysis
        A name of :data:`~cablebody.sweep.outputs.ANALYSES` (or a picklable Analysis).
    outputs : tuple of str
    options : dict
        Passed to the analysis (e.g. ``frequency`` for the frequency analysis).
    points : tuple of (int, dict)
        Flat index and ``{path: value}`` changes of each point.
    """

    case: Case
    analysis: str | Analysis
    outputs: tuple[str, ...]
    options: Mapping[str, Any]
    points: tuple[tuple[int, dict[str, Any]], ...]


def compute_points(task: PointTask) -> list[PointRecord]:
    """The record of each point of the task (NaN and a message where it failed)."""
    analysis = analysis_named(task.analysis)
    return [_one(task, analysis, index, changes) for index, changes in task.points]


def _one(task: PointTask, analysis: Analysis, index: int, changes) -> PointRecord:
    try:
        result = analysis.run(task.case.replace(changes), task.options)
        values = {}
        for name in task.outputs:
            values[name] = float(analysis.outputs[name].read(result, task.options))
    except analysis.failures as error:
        message = " ".join(f"{type(error).__name__}: {error}".split())
        return PointRecord(index, {name: math.nan for name in task.outputs}, message)
    return PointRecord(index, values)
