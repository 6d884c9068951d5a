"""``cablebody examples DIR``: copy the example case and sweep files out, or list them.

The examples ship inside the package (:mod:`cablebody.io.embedded`); every command also
takes an example's name in place of a file (``cablebody statics hopland_HA_0.566``).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ..errors import InputError
from .common import EXIT_BAD_INPUT, FLAG, fail

__all__ = ["command", "describe"]


def describe(path: Path) -> str:
    """The first comment line of an example file (what it is), without the ``#``."""
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("#"):
            return line.lstrip("# ").rstrip()
        if line.strip():
            break
    return ""


def command(
    directory: Annotated[
        Path | None,
        typer.Argument(
            metavar="DIR",
            help="Where to copy the example files (created if missing).",
            show_default=False,
        ),
    ] = None,
    list_only: Annotated[
        bool,
        typer.Option("--list", metavar=FLAG, help="List the examples and exit."),
    ] = False,
    force: Annotated[
        bool,
        typer.Option("--force", metavar=FLAG, help="Overwrite files of the same name in DIR."),
    ] = False,
) -> None:
    """Copy the example cases and sweep files into DIR, or list them (--list).

    Each name also works in place of a file: cablebody statics hopland_HA_0.566, cablebody
    sweep sweep_towed_statics, cb.load_case("hopland_HA_0.566").
    """
    from ..io.embedded import copy_examples, example_case_path, example_names

    try:
        if list_only:
            names = example_names()
            width = max(map(len, names))
            for name in names:
                typer.echo(f"{name:<{width}}  {describe(example_case_path(name))}")
            return
        if directory is None:
            fail("give the folder to copy the examples into (or --list)", EXIT_BAD_INPUT)
        copied = copy_examples(directory, overwrite=force)
    except InputError as error:
        fail(str(error), EXIT_BAD_INPUT)
    typer.echo(f"{len(copied)} example files copied to {directory}")
