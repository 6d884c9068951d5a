"""Checkpoints: one small JSON file per completed point, written as results arrive.

A checkpoint folder holds ``sweep.json`` (what the sweep is: its fingerprint, size and
outputs) and ``points/<index>.json`` for each point done. A file is written under a
temporary name and renamed, so a killed process leaves either the whole record or none;
a point is never recorded twice. Resuming reads the records back and computes only the
missing points. Floats round-trip exactly through JSON (``repr``), NaN included.
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from pathlib import Path

from ..case import CaseError

__all__ = ["Checkpoint", "PointRecord"]


@dataclass(frozen=True)
class PointRecord:
    """The outcome of one point.

    Attributes
    ----------
    index : int
        Flat (C-order) index of the point.
    values : dict of str to float
        Output name to value (NaN where the point failed).
    error : str
        One line: why the point failed, or ``""``.
    """

    index: int
    values: dict[str, float]
    error: str = ""

    def to_json(self) -> str:
        return json.dumps({"index": self.index, "values": self.values, "error": self.error})

    @classmethod
    def from_json(cls, text: str) -> PointRecord:
        data = json.loads(text)
        return cls(int(data["index"]), {k: float(v) for k, v in data["values"].items()},
                   str(data["error"]))


@dataclass(frozen=True)
class Checkpoint:
    """A checkpoint folder of one sweep.

    Attributes
    ----------
    folder : Path
    """

    folder: Path

    @property
    def _points(self) -> Path:
        return self.folder / "points"

    def open(self, manifest: dict, resume: bool) -> dict[int, PointRecord]:
        """Create the folder, or check it belongs to this sweep; the records already there.

        Raises
        ------
        CaseError
            The folder holds another sweep, or holds points and ``resume`` is False.
        """
        path = self.folder / "sweep.json"
        if path.exists():
            try:
                existing = json.loads(path.read_text(encoding="utf-8"))
            except (OSError, ValueError) as error:
                raise CaseError(f"{path}: not a sweep checkpoint ({error})") from None
            if existing != manifest:
                raise CaseError(
                    f"{self.folder}: checkpoint of a different sweep (parameters, values, "
                    "analysis or outputs differ); remove it or choose another --checkpoint"
                )
            done = self.records()
            if done and not resume:
                raise CaseError(
                    f"{self.folder}: holds {len(done)} computed points; pass --resume "
                    "(resume=True) to complete the sweep, or remove the folder"
                )
            return done
        self._points.mkdir(parents=True, exist_ok=True)
        _atomic_write(path, json.dumps(manifest))
        return {}

    def records(self) -> dict[int, PointRecord]:
        """The records on disk, by index (a partial temporary file is ignored)."""
        out = {}
        if not self._points.is_dir():
            return out
        for path in self._points.glob("*.json"):
            record = PointRecord.from_json(path.read_text(encoding="utf-8"))
            out[record.index] = record
        return out

    def write(self, record: PointRecord) -> None:
        """Record one point (atomically)."""
        _atomic_write(self._points / f"{record.index}.json", record.to_json())


def _atomic_write(path: Path, text: str) -> None:
    temporary = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, path)
