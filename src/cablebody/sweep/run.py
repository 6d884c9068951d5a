"""The verb :func:`sweep`: one analysis at many points of a case, on any executor."""

from __future__ import annotations

import math
import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from ..case import Case
from .checkpoint import Checkpoint, PointRecord
from .executors import Executor, make_executor
from .grid import SweepGrid
from .outputs import Analysis, analysis_named
from .points import PointTask, compute_points
from .result import SweepResult, failures

__all__ = ["prepare", "sweep"]


def prepare(
    case: Case,
    parameters: Mapping[str, Sequence[Any]] | Sequence[Mapping[str, Any]],
    analysis: str | Analysis = "statics",
    outputs: Sequence[str] | None = None,
) -> tuple[SweepGrid, Analysis, tuple[str, ...]]:
    """Check a sweep before any work: the grid, the analysis and the output names.

    Raises
    ------
    CaseError
        One line: an unknown path, a value of the wrong dimension, an unknown analysis or
        output.
    NotApplicableError
        An output the case cannot give (a towed case's frequency response has transfer
        functions from the towing point, not an anchored line's force operators).
    """
    chosen = analysis_named(analysis)
    names = chosen.check_outputs(outputs, case)
    if isinstance(parameters, Mapping):
        grid = SweepGrid.full(case, parameters)
    else:
        grid = SweepGrid.points(case, parameters)
    return grid, chosen, names


def sweep(
    case: Case,
    parameters: Mapping[str, Sequence[Any]] | Sequence[Mapping[str, Any]],
    analysis: str | Analysis = "statics",
    outputs: Sequence[str] | None = None,
    *,
    options: Mapping[str, Any] | None = None,
    executor: str | Executor | None = None,
    workers: int | None = None,
    address: str | None = None,
    checkpoint: str | Path | None = None,
    resume: bool = False,
    progress: bool = True,
    chunk: int | None = None,
) -> SweepResult:
    """Run one analysis at every point of a grid (or list) of case parameters.

    Parameters
    ----------
    case : Case
        The base case; each point changes it with :meth:`Case.replace`.
    parameters : dict of str to sequence, or sequence of dict
        ``{"cable.length": ["200 m", "300 m"], "tow.speed": [0.5, 1.0]}``: the full grid
        (one Dataset dimension per path, in this order); or a list of points
        ``[{"cable.length": "200 m", "tow.speed": 0.5}, ...]`` (dimension ``point``).
        Values in SI or strings with units.
    analysis : {"statics", "stability", "frequency", "transient"} or Analysis
    outputs : sequence of str, optional
        Names from the analysis's outputs (``ANALYSES[analysis].outputs``); default all.
    options : dict, optional
        For the analysis: ``frequency`` (``"0.84 rad/s"``, the frequency analysis) or
        ``region`` (a :class:`~cablebody.stability.roots.Region`, the stability analysis).
    executor : {"processes", "serial", "dask"} or Executor, optional
        Default ``"processes"`` (all cores), or ``"dask"`` when ``address`` is given.
    workers : int, optional
        Processes (default: every core).
    address : str, optional
        An existing Dask scheduler, ``"tcp://host:8786"``.
    checkpoint : str or Path, optional
        A folder where each point is written as it completes.
    resume : bool
        Compute only the points the checkpoint does not hold yet.
    progress : bool
        A progress bar (tqdm, with the time remaining) and a summary of failures on stderr.
    chunk : int, optional
        Points per task sent to a worker (default: about eight tasks per worker, at most
        16 points each).

    Returns
    -------
    SweepResult
        Its Dataset (``result.dataset``, ``result["top_tension"]``): one variable per
        output (units in attrs), NaN at a failed point, ``error`` (one line per failed
        point, ``""`` elsewhere), coordinates in SI.

    Raises
    ------
    CaseError
        Before any work: an unknown path, a value of the wrong dimension, an unknown
        analysis, output or executor, or a checkpoint of another sweep.
    """
    grid, chosen, names = prepare(case, parameters, analysis, outputs)
    options = dict(options or {})
    runner = make_executor(executor, workers=workers, address=address)
    store = Checkpoint(Path(checkpoint)) if checkpoint is not None else None
    records: dict[int, PointRecord] = {}
    if store is not None:
        manifest = {
            "sweep": grid.fingerprint(),
            "analysis": chosen.name,
            "outputs": list(names),
            "points": grid.size,
            "options": {k: str(v) for k, v in options.items()},
        }
        records = store.open(manifest, resume)
    missing = [i for i in range(grid.size) if i not in records]
    size = chunk or max(1, min(16, math.ceil(len(missing) / (8 * runner.workers))))
    label = chosen if isinstance(analysis, Analysis) else chosen.name
    tasks = {
        start: PointTask(
            case,
            label,
            names,
            options,
            tuple((i, grid.changes(i)) for i in missing[start : start + size]),
        )
        for start in range(0, len(missing), size)
    }
    bar = _bar(grid.size, len(records), f"{chosen.name} sweep", progress)
    try:
        for _, computed in runner.map(compute_points, tasks):
            for record in computed:
                if record.index in records:
                    continue  # a retried task: the first answer is kept
                if store is not None:
                    store.write(record)
                records[record.index] = record
            if bar is not None:
                bar.update(len(computed))
    finally:
        if bar is not None:
            bar.close()
    from ..io.sweep import sweep_dataset

    dataset = sweep_dataset(case, grid, chosen, names, records, options)
    if progress:
        _print_failures(dataset)
    return SweepResult(dataset, chosen.name, grid.parameters, names)


def _bar(total: int, initial: int, description: str, show: bool):
    if not show:
        return None
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, desc=description, unit="point", file=sys.stderr)


def _print_failures(dataset) -> None:
    counts = failures(dataset)
    if not counts:
        return
    total = sum(counts.values())
    print(f"{total} of {dataset['error'].size} points failed:", file=sys.stderr)
    for message, count in list(counts.items())[:10]:
        print(f"  {count:5d} x {message}", file=sys.stderr)
