"""Checkpoints: one small JSON file per completed point, written as results arrive.

A checkpoint folder holds ``sweep.json`` (what the sweep is: its fingerprint, size and
outputs) and ``points/<index>.json`` for each point done. A file is written under a
temporary name and renamed, so a killed process leaves either the whole record or none;
a point is never recorded twice. Resuming reads the records back and computes only the
missing points. Floats round-trip exactly through JSON (``repr``), NaN included.

The folder is made when the first point arrives, not when the sweep starts: a sweep that
fails before computing anything (a scheduler out of reach, an interrupt) leaves no empty
checkpoint behind. Whether it can be made is checked at the start.
"""

from __future__ import annotations

import json
import os
import tempfile
from dataclasses import dataclass, field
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
        return cls(
            int(data["index"]), {k: float(v) for k, v in data["values"].items()}, str(data["error"])
        )


@dataclass(frozen=True)
class Checkpoint:
    """A checkpoint folder of one sweep.

    Attributes
    ----------
    folder : Path
    """

    folder: Path
    _manifest: dict = field(default_factory=dict, init=False, repr=False, compare=False)

    @property
    def _points(self) -> Path:
        return self.folder / "points"

    def open(self, manifest: dict, resume: bool) -> dict[int, PointRecord]:
        """Check the folder belongs to this sweep, or can be made; the records already
        there. A new folder is made by the first :meth:`write`.

        Raises
        ------
        CaseError
            The folder holds another sweep, holds points and ``resume`` is False, or
            cannot be made.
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
        _check_can_make(self.folder)
        self._manifest.clear()
        self._manifest.update(manifest)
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
        """Record one point (atomically); the first one makes the folder."""
        if self._manifest or not self._points.is_dir():
            try:
                self._points.mkdir(parents=True, exist_ok=True)
            except OSError as error:
                raise CaseError(
                    f"{self.folder}: cannot make the checkpoint folder ({error.strerror or error})"
                ) from None
        if self._manifest:
            _atomic_write(self.folder / "sweep.json", json.dumps(self._manifest))
            self._manifest.clear()
        _atomic_write(self._points / f"{record.index}.json", record.to_json())


def _check_can_make(folder: Path) -> None:
    """CaseError unless ``folder`` exists as a writable folder or can be made (the nearest
    existing parent is a writable folder; tried for real, as root passes ``os.access``)."""
    parent = folder
    while not parent.exists() and parent != parent.parent:
        parent = parent.parent
    reason = None
    if not parent.is_dir():
        reason = f"{parent} is not a folder"
    else:
        try:
            with tempfile.TemporaryFile(dir=parent):
                pass
        except OSError as error:
            reason = f"cannot create files in {parent}: {error.strerror or error}"
    if reason is not None:
        raise CaseError(f"{folder}: cannot make the checkpoint folder ({reason})")


def _atomic_write(path: Path, text: str) -> None:
    temporary = path.with_name(f".{path.name}.{os.getpid()}.tmp")
    temporary.write_text(text, encoding="utf-8")
    os.replace(temporary, path)
