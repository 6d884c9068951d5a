"""The case files that ship inside the package (``cablebody/data/cases/*.toml``).

They are read with :mod:`importlib.resources`, so ``cablebody demo`` works from an
installed wheel (or a zip) anywhere, not only from a clone of the repository.
"""

from __future__ import annotations

import tomllib
from importlib import resources

from ..case import Case, CaseError, case_from_dict

__all__ = ["embedded_case", "embedded_case_names", "embedded_case_text"]

_SUFFIX = ".toml"


def _directory():
    return resources.files("cablebody") / "data" / "cases"


def embedded_case_names() -> list[str]:
    """Names of the embedded cases (file names without ``.toml``), sorted."""
    return sorted(
        entry.name.removesuffix(_SUFFIX)
        for entry in _directory().iterdir()
        if entry.name.endswith(_SUFFIX)
    )


def embedded_case_text(name: str) -> str:
    """The TOML text of an embedded case.

    Raises
    ------
    CaseError
        If there is no embedded case of that name (the message lists those there are).
    """
    entry = _directory() / f"{name}{_SUFFIX}"
    if not entry.is_file():
        known = ", ".join(embedded_case_names())
        raise CaseError(f"no embedded case {name!r}; the embedded cases are: {known}")
    return entry.read_text(encoding="utf-8")


def embedded_case(name: str) -> Case:
    """Read an embedded case by name, e.g. ``embedded_case("hopland_HA_0.566")``."""
    return case_from_dict(tomllib.loads(embedded_case_text(name)), source=f"{name}{_SUFFIX}")
