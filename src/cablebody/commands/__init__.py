"""The command-line commands, one small module each (``statics``, ``demo``, ...).

A module defines ``command(...)``, a function typer turns into ``cablebody <name>``, and
:mod:`cablebody.cli` registers it. Shared exit codes and error handling: :mod:`.common`.
"""
