"""Sweep files: a TOML file naming the case, the parameters, the analysis and the outputs.

.. code-block:: toml

    case = "hopland_HA_0.566.toml"      # relative to this file
    analysis = "statics"                # statics | stability | frequency | transient
    outputs = ["top_tension", "layback"]
    executor = "processes"              # processes (default) | serial | dask
    # workers = 2                       # default: every core
    # dask = "tcp://host:8786"          # an existing scheduler (executor dask)
    # out = "sweep.nc"                  # default: next to this file, <name>.nc
    # checkpoint = "sweep.points"       # default: <out without .nc>.points

    [parameters]                        # the full grid: one dimension per path
    "cable.length" = ["200 m", "300 m", "400 m"]
    "tow.speed" = ["0.5 m/s", "1 m/s"]

    # or an explicit list of points instead of [parameters]:
    # [[points]]
    # "cable.length" = "200 m"
    # "tow.speed" = "0.5 m/s"

    [options]                           # for the analysis, e.g. frequency = "0.84 rad/s"
"""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ..case import Case, CaseError, load_case

__all__ = ["SweepFile", "read_sweep_file"]

_KEYS = {
    "case",
    "analysis",
    "outputs",
    "executor",
    "workers",
    "dask",
    "out",
    "checkpoint",
    "parameters",
    "points",
    "options",
}


@dataclass(frozen=True)
class SweepFile:
    """What a sweep file asks for (paths resolved against the file's folder)."""

    source: Path
    case: Case
    parameters: Any
    analysis: str = "statics"
    outputs: tuple[str, ...] = ()
    executor: str | None = None
    workers: int | None = None
    address: str | None = None
    out: Path | None = None
    checkpoint: Path | None = None
    options: dict[str, Any] = field(default_factory=dict)


def read_sweep_file(path: str | Path) -> SweepFile:
    """Read and check a sweep file (not the points yet: :func:`cablebody.sweep.prepare`).

    Raises
    ------
    CaseError
        One line naming the file and what is wrong.
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as error:
        raise CaseError(f"{path}: cannot read the sweep file ({error.strerror})") from None
    except (UnicodeDecodeError, tomllib.TOMLDecodeError) as error:
        raise CaseError(f"{path}: not a TOML sweep file ({error})") from None
    unknown = sorted(set(data) - _KEYS)
    if unknown:
        raise CaseError(f"{path}: unknown key {unknown[0]!r} (expected {', '.join(sorted(_KEYS))})")
    if "case" not in data:
        raise CaseError(f'{path}: case: name the case file, e.g. case = "towed.toml"')
    if ("parameters" in data) == ("points" in data):
        raise CaseError(
            f"{path}: give either [parameters] (a full grid) or [[points]], not both or neither"
        )
    folder = path.parent
    try:
        case = load_case(folder / str(data["case"]))
        parameters = (
            _flatten(data["parameters"])
            if "parameters" in data
            else [_flatten(p) for p in _list_of_tables(data["points"])]
        )
        outputs = data.get("outputs", [])
        if isinstance(outputs, str):
            outputs = [outputs]
        workers = data.get("workers")
        if workers is not None and (not isinstance(workers, int) or workers < 1):
            raise CaseError(f"workers: expected a positive integer, got {workers!r}")
        options = data.get("options", {})
        if not isinstance(options, Mapping):
            raise CaseError("options: expected a table")
    except CaseError as error:
        message = str(error)
        raise CaseError(
            message
            if message.startswith(str(folder)) or message.startswith(str(path))
            else f"{path}: {message}"
        ) from None
    return SweepFile(
        source=path,
        case=case,
        parameters=parameters,
        analysis=str(data.get("analysis", "statics")),
        outputs=tuple(map(str, outputs)),
        executor=data.get("executor"),
        workers=workers,
        address=data.get("dask"),
        out=folder / data["out"] if "out" in data else None,
        checkpoint=folder / data["checkpoint"] if "checkpoint" in data else None,
        options=dict(options),
    )


def _flatten(table, prefix: str = "") -> dict[str, Any]:
    """``{"cable": {"length": [...]}}`` and ``{"cable.length": [...]}`` alike."""
    if not isinstance(table, Mapping):
        raise CaseError(f"parameters: expected a table of case paths, got {table!r}")
    out = {}
    for key, value in table.items():
        name = f"{prefix}{key}"
        if isinstance(value, Mapping):
            out.update(_flatten(value, name + "."))
        else:
            out[name] = value
    return out


def _list_of_tables(points) -> list:
    if not isinstance(points, list) or not all(isinstance(p, Mapping) for p in points):
        raise CaseError("points: expected [[points]] tables, one per point")
    return points
