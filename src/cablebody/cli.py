"""The ``cablebody`` command line: one thin command per analysis, assembled here.

Each command lives in :mod:`cablebody.commands` (parse, call a verb, print). Adding one is
an import and a registration line below.
"""

from __future__ import annotations

import typer

from .commands import demo, frequency, stability, statics, sweep, transient
from .commands.common import EXIT_CODES_HELP

__all__ = ["app", "main"]

app = typer.Typer(
    name="cablebody",
    help=(
        "Cables in a fluid stream and the bodies they tow, tether or moor. "
        'Case files are TOML; quantities may carry units ("300 m", "2.5 knot").'
    ),
    epilog=EXIT_CODES_HELP,
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_show_locals=False,
    rich_markup_mode="markdown",
)

app.command("statics", epilog=EXIT_CODES_HELP)(statics.command)
app.command("demo", epilog=EXIT_CODES_HELP)(demo.command)
app.command("frequency", epilog=EXIT_CODES_HELP)(frequency.command)
app.command("stability", epilog=EXIT_CODES_HELP)(stability.command)
app.command("transient", epilog=EXIT_CODES_HELP)(transient.command)
app.command("sweep", epilog=EXIT_CODES_HELP)(sweep.command)


def main() -> None:
    """Entry point of the ``cablebody`` console script."""
    app()
