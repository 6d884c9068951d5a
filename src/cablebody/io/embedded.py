"""The example cases that ship with cablebody, and finding a case by its name.

The case files live in one place, the repository's ``examples/`` folder. The wheel carries
that folder as ``cablebody/examples`` (``force-include`` in ``pyproject.toml``); a clone or
an editable install reads the folder itself. So ``cablebody statics hopland_HA_0.566``,
``cb.load_case("hopland_HA_0.566")`` and ``cablebody demo`` work from an installed wheel
anywhere, and ``cablebody examples DIR`` copies the files out to edit.

:data:`DEMO_CASES` is the one list of the cases ``cablebody demo`` runs.

Nothing heavy is imported here: reading a case (pydantic, pint) happens in the functions
that build one.
"""

from __future__ import annotations

import shutil
from importlib import resources
from pathlib import Path
from typing import TYPE_CHECKING

from ..errors import InputError

if TYPE_CHECKING:
    from ..case import Case

__all__ = [
    "DEMO_CASES",
    "copy_examples",
    "embedded_case",
    "embedded_case_names",
    "embedded_case_text",
    "example_case_path",
    "example_names",
    "examples_directory",
]

_SUFFIX = ".toml"

#: The cases ``cablebody demo`` runs, by example name (``examples/<name>.toml``).
DEMO_CASES: tuple[str, ...] = (
    "breslin_nylon_vertical",
    "buoy_catenary_mooring",
    "chain_catenary",
    "chain_mooring_current",
    "chain_polyester_chain_mooring",
    "cross_current_tow",
    "delaurier_kite",
    "depressor_towfish",
    "hopland_HA_0.566",
    "hopland_HA_1.235",
    "hopland_LA_0.463",
    "hopland_LA_1.286",
    "kite_tethered",
    "lazy_wave_floats",
    "mooring_depth_current",
    "mooring_two_point_seabed",
    "towed_body",
)

#: The source tree's examples folder (``src/cablebody/io/embedded.py`` -> ``examples/``).
_SOURCE_EXAMPLES = Path(__file__).resolve().parents[3] / "examples"


def examples_directory() -> Path:
    """The folder of the example files: inside the installed package, else the clone's.

    Raises
    ------
    InputError
        Neither exists (an installation without its data).
    """
    packaged = resources.files("cablebody") / "examples"
    if packaged.is_dir():
        return Path(str(packaged))
    if _SOURCE_EXAMPLES.is_dir():
        return _SOURCE_EXAMPLES
    raise InputError(
        "the example cases are not installed (no cablebody/examples in the package); "
        "reinstall cablebody from its wheel"
    )


def example_names() -> list[str]:
    """Names of every example file (case and sweep files, without ``.toml``), sorted."""
    return sorted(path.stem for path in examples_directory().glob(f"*{_SUFFIX}"))


def example_case_path(name: str | Path) -> Path | None:
    """The example file a bare name stands for (``"hopland_HA_0.566"``, with or without
    ``.toml``), or None when ``name`` has a folder in it or names no example."""
    name = Path(name)
    if name.parent != Path(".") or not name.name:
        return None
    stem = name.name.removesuffix(_SUFFIX)
    try:
        path = examples_directory() / f"{stem}{_SUFFIX}"
    except InputError:
        return None
    return path if path.is_file() else None


def embedded_case_names() -> list[str]:
    """The names of the cases the demo runs (:data:`DEMO_CASES`), sorted."""
    return sorted(DEMO_CASES)


def embedded_case_text(name: str) -> str:
    """The TOML text of an example case.

    Raises
    ------
    CaseError
        If there is no example of that name (the message lists those there are).
    """
    path = example_case_path(name)
    if path is None:
        from ..case import CaseError

        known = ", ".join(example_names())
        raise CaseError(f"no embedded case {name!r}; the example cases are: {known}")
    return path.read_text(encoding="utf-8")


def embedded_case(name: str) -> Case:
    """Read an example case by name, e.g. ``embedded_case("hopland_HA_0.566")``."""
    import tomllib

    from ..case import case_from_dict

    return case_from_dict(tomllib.loads(embedded_case_text(name)), source=f"{name}{_SUFFIX}")


def copy_examples(directory: str | Path, overwrite: bool = False) -> list[Path]:
    """Copy every example file into ``directory`` (created, with its parents); the copies.

    The sweep files name their case relative to themselves, so the copies run as they are.

    Raises
    ------
    InputError
        A file of the same name is already there (and ``overwrite`` is False), or the
        folder cannot be written.
    """
    directory = Path(directory)
    sources = sorted(examples_directory().glob(f"*{_SUFFIX}"))
    targets = [directory / source.name for source in sources]
    if not overwrite:
        there = [target.name for target in targets if target.exists()]
        if there:
            raise InputError(
                f"{directory}: already holds {', '.join(there[:3])}"
                f"{' and others' if len(there) > 3 else ''}; choose another folder or "
                "pass --force to overwrite"
            )
    try:
        directory.mkdir(parents=True, exist_ok=True)
        for source, target in zip(sources, targets, strict=True):
            shutil.copyfile(source, target)
    except OSError as error:
        raise InputError(
            f"{directory}: cannot write the examples ({error.strerror or error})"
        ) from None
    return targets
