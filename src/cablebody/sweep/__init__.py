"""Parametric sweeps: one analysis over a grid or a list of case parameters.

:func:`sweep` changes the case at each point (any field by its dotted path, units
allowed), runs an analysis (:data:`ANALYSES`: statics, stability, frequency, transient),
reads the chosen outputs and returns a :class:`SweepResult`: an :class:`xarray.Dataset`
with one dimension per parameter (built in :mod:`cablebody.io.sweep`). The points run on
an executor (:data:`EXECUTORS`: serial, local processes, Dask), are checkpointed one file
each as they arrive, and a failed point is NaN with its message. Guide: docs/sweep.md.
"""

from __future__ import annotations

from ..verbs import callable_package
from .checkpoint import Checkpoint, PointRecord
from .executors import (
    EXECUTORS,
    DaskExecutor,
    Executor,
    ProcessExecutor,
    SerialExecutor,
    make_executor,
)
from .grid import SweepGrid
from .outputs import ANALYSES, Analysis, Output, analysis_named
from .result import SweepResult, failures
from .run import prepare, sweep

__all__ = [
    "ANALYSES",
    "EXECUTORS",
    "Analysis",
    "Checkpoint",
    "DaskExecutor",
    "Executor",
    "Output",
    "PointRecord",
    "ProcessExecutor",
    "SerialExecutor",
    "SweepGrid",
    "SweepResult",
    "analysis_named",
    "failures",
    "make_executor",
    "prepare",
    "sweep",
]

callable_package(__name__, sweep)  # cb.sweep(...) is the verb; the package stays importable
