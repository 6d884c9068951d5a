"""The ``cablebody`` command line: one thin command per analysis, assembled here.

Each command lives in :mod:`cablebody.commands` (parse, call a verb, print) as a function
``command(...)`` that typer turns into ``cablebody <name>``. Adding one is a line in
:data:`COMMANDS`.

The commands are loaded when they run, not when the program starts: ``cablebody --help``
lists them from their docstrings (read from the source, not imported), and ``cablebody
statics ...`` imports only :mod:`cablebody.commands.statics`. So the start-up costs typer
and nothing of numpy, pint, pydantic, xarray or matplotlib.
"""

from __future__ import annotations

import ast
import importlib
import importlib.util
from typing import Any

import typer
from typer.core import TyperCommand, TyperGroup

from .commands.common import EXIT_CODES_HELP

__all__ = ["COMMANDS", "app", "main"]

#: ``cablebody <name>`` -> the module of :mod:`cablebody.commands` whose ``command`` it runs.
COMMANDS: dict[str, str] = {
    "statics": "statics",
    "stability": "stability",
    "frequency": "frequency",
    "transient": "transient",
    "sweep": "sweep",
    "sensitivity": "sensitivity",
    "import": "import_",
    "demo": "demo",
    "examples": "examples",
}

_PACKAGE = "cablebody.commands"


def _docstring(module: str) -> str:
    """The docstring of ``command`` in ``cablebody.commands.<module>``, read without
    importing the module (its imports may be heavy); ``""`` if it cannot be read."""
    spec = importlib.util.find_spec(f"{_PACKAGE}.{module}")
    try:
        with open(spec.origin, encoding="utf-8") as file:
            source = file.read()
        tree = ast.parse(source)
    except (AttributeError, TypeError, OSError, SyntaxError, ValueError):
        return ""
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name == "command":
            return ast.get_docstring(node) or ""
    return ""


def _hide_flag_types(command: Any) -> None:
    """No ``<bool>`` beside ``--help`` (typer shows the type of every option)."""
    original = command.get_help_option

    def get_help_option(ctx):
        option = original(ctx)
        if option is not None:
            option.metavar = ""
        return option

    command.get_help_option = get_help_option


def load_command(name: str):
    """The click command of ``cablebody <name>`` (imports its module)."""
    module = importlib.import_module(f"{_PACKAGE}.{COMMANDS[name]}")
    single = typer.Typer(
        add_completion=False, pretty_exceptions_show_locals=False, rich_markup_mode=None
    )
    single.command(name, epilog=EXIT_CODES_HELP)(module.command)
    command = typer.main.get_command(single)
    _hide_flag_types(command)
    return command


class LazyGroup(TyperGroup):
    """A group whose commands are listed from their docstrings and imported when run."""

    def __init__(self, **kwargs: Any):
        super().__init__(**kwargs)
        _hide_flag_types(self)
        for name, module in COMMANDS.items():
            if name not in self.commands:
                self.commands[name] = TyperCommand(
                    name, help=_docstring(module), rich_markup_mode=None
                )
        self._loaded: set[str] = set()

    def resolve_command(self, ctx, args):
        name = args[0] if args else None
        if name in COMMANDS and name not in self._loaded:
            self.commands[name] = load_command(name)
            self._loaded.add(name)
        return super().resolve_command(ctx, args)


app = typer.Typer(
    name="cablebody",
    cls=LazyGroup,
    help=(
        "Cables in a fluid stream and the bodies they tow, tether or moor. "
        'Case files are TOML; quantities may carry units ("300 m", "2.5 knot"). '
        "A CASE may also be the name of an example case (cablebody examples --list)."
    ),
    epilog=EXIT_CODES_HELP,
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_show_locals=False,
    rich_markup_mode=None,
)


@app.callback()
def _group() -> None:
    """Cables in a fluid stream and the bodies they tow, tether or moor."""


def main() -> None:
    """Entry point of the ``cablebody`` console script."""
    app()


if __name__ == "__main__":
    main()
