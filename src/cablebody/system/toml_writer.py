"""A system written as a cablebody TOML system file (what ``cablebody import`` writes).

The file holds the fields the system was built from (pydantic's ``exclude_unset``: what a
file or a constructor gave, not every default), every quantity a plain SI number written
with ``repr`` so that it reads back to the same float. A MoorDyn file's verbatim extras go
to the ``[moordyn]`` section, so the TOML can be written back as the same MoorDyn file.

:func:`to_toml` reads its text back and checks that it gives the same system before it
returns it: a file that would load as another system is never written.
"""

from __future__ import annotations

import enum
import json
import math
import re
import tomllib
from pathlib import Path

__all__ = ["to_toml", "write_toml"]

_BARE_KEY = re.compile(r"^[A-Za-z0-9_-]+$")


def _key(key) -> str:
    key = str(key)
    return key if _BARE_KEY.match(key) else json.dumps(key, ensure_ascii=False)


def _value(value) -> str:
    """A TOML value: a number (``repr``, so that it reads back exactly), a string, a
    boolean, an array or an inline table."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, enum.Enum):
        value = value.value
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)  # JSON's escapes are TOML's too
    if isinstance(value, dict):
        items = (f"{_key(k)} = {_value(v)}" for k, v in value.items() if v is not None)
        return "{" + ", ".join(items) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_value(item) for item in value) + "]"
    raise TypeError(f"no TOML value for {type(value).__name__}")


def _is_tables(value) -> bool:
    return (
        isinstance(value, (list, tuple)) and bool(value) and all(isinstance(v, dict) for v in value)
    )


def _table(data: dict, path: tuple[str, ...], out: list[str]) -> None:
    """The plain keys of ``data`` under its header, then its sub-tables and arrays of
    tables (TOML needs them after the plain keys)."""
    if "name" in data:  # a named entry reads best with its name first
        data = {"name": data["name"], **data}
    scalars = [
        (key, value)
        for key, value in data.items()
        if value is not None and not isinstance(value, dict) and not _is_tables(value)
    ]
    out.extend(f"{_key(key)} = {_value(value)}" for key, value in scalars)
    for key, value in data.items():
        inner = (*path, _key(key))
        if isinstance(value, dict):
            out.extend(["", f"[{'.'.join(inner)}]"])
            _table(value, inner, out)
        elif _is_tables(value):
            for item in value:
                out.extend(["", f"[[{'.'.join(inner)}]]"])
                _table(item, inner, out)


def dumps(data: dict, header: str = "") -> str:
    """The TOML text of a nested dictionary (``None`` values left out), after the comment
    lines of ``header``."""
    out = [f"# {line}".rstrip() for line in header.splitlines()]
    _table(data, (), out)
    return "\n".join(out).lstrip("\n") + "\n"


def to_toml(system, header: str = "") -> str:
    """The text of a TOML system file that reads back as ``system``.

    Parameters
    ----------
    system : System
    header : str
        Comment lines at the top of the file (without ``#``).

    Raises
    ------
    RuntimeError
        If the text would read back as another system (a defect of cablebody: the file
        is not written).
    """
    from .model import System

    for dump in (
        system.model_dump(exclude_unset=True),  # what was given: a readable file
        system.model_dump(),  # every field, if a default would not read back the same
    ):
        text = dumps(dump, header)
        if System.model_validate(tomllib.loads(text)) == system:
            return text
    raise RuntimeError("the system cannot be written as TOML that reads back the same")


def write_toml(system, path: str | Path, header: str = "") -> None:
    """Write the system as a TOML system file (:func:`to_toml`)."""
    Path(path).write_text(to_toml(system, header), encoding="utf-8")
