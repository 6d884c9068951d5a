"""``cablebody import FILE --out SYSTEM.toml``: a MoorDyn or MoorPy input file as a
cablebody TOML system file (``import`` is a Python keyword, hence the module's name)."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from .common import EXIT_BAD_INPUT, FLAG, check_output_file, fail, load_case_or_fail, writing

__all__ = ["command"]


def command(
    source: Annotated[
        Path,
        typer.Argument(
            metavar="FILE",
            help="A MoorDyn v2 input file (.dat, .txt), a MoorPy YAML file (.yaml, .yml) "
            "or a TOML system file.",
            show_default=False,
        ),
    ],
    out: Annotated[
        Path | None,
        typer.Option(
            "--out",
            metavar="SYSTEM.toml",
            help="Write the TOML system file here (its folder must exist); without it the "
            "file is printed.",
        ),
    ] = None,
    force: Annotated[
        bool,
        typer.Option("--force", metavar=FLAG, help="Overwrite --out if it exists."),
    ] = False,
) -> None:
    """Convert a MoorDyn or MoorPy input file into a cablebody TOML system file.

    The TOML holds the same system: cablebody statics gives the same equilibrium for
    both files. Quantities are written in SI; what a MoorDyn file holds for a time-domain
    run only (damping, segment counts, options, output channels) is kept in the
    [moordyn] section, so the TOML can be written back as the same MoorDyn file. A feature
    the system cannot model is refused with one line naming the file and the line.
    """
    if out is not None:
        if out.suffix.lower() != ".toml":
            fail(
                f"--out {out}: expected a .toml file (a system file is read by its suffix)",
                EXIT_BAD_INPUT,
            )
        if out.exists() and not force:
            fail(f"--out {out}: the file exists; pass --force to overwrite it", EXIT_BAD_INPUT)
        check_output_file(out)
    system = load_case_or_fail(source)
    from ..system import System
    from ..system.toml_writer import to_toml

    if not isinstance(system, System):
        fail(
            f"{source}: a case of one line, not a system; cablebody import converts system "
            "files (MoorDyn .dat or .txt, MoorPy .yaml or .yml)",
            EXIT_BAD_INPUT,
        )
    header = f"A cablebody system file, imported from {Path(source).name} by cablebody import."
    text = to_toml(system, header=header)
    if out is None:
        typer.echo(text, nl=False)
        return
    with writing(out):
        out.write_text(text, encoding="utf-8")
    counts = [
        f"{len(items)} {word if len(items) == 1 else plural}"
        for items, word, plural in (
            (system.lines, "line", "lines"),
            (system.points, "point", "points"),
            (system.bodies, "body", "bodies"),
        )
    ]
    typer.echo(f"{source}: {', '.join(counts[:2])} and {counts[2]} written to {out}")
