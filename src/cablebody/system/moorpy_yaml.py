"""MoorPy YAML files: read one into a system.

The layout is the one MoorPy reads (MoorPy 1.3, ``System(file="x.yaml")``, which calls
``System.parseYAML``): ``water_depth`` and ``rho`` (or ``water_density``), then lists of
``line_types``, ``points`` and ``lines``, quantities in SI::

    water_depth: 320
    rho: 1025
    line_types:
      - {name: chain, diameter: 0.09, mass_density: 77.7066, stiffness: 384243000,
         transverse_drag: 1.6, tangential_drag: 0.1}
    points:
      - {name: anchor1, type: fixed, location: [853.87, 0, -320]}
      - {name: fairlead1, type: vessel, location: [5.2, 0, -70]}
      - {name: float1, type: free, location: [210, 0, -70], mass: 500, volume: 2.5}
    lines:
      - {name: line1, endA: anchor1, endB: fairlead1, type: chain, length: 902.2}

What each key becomes, as MoorPy reads it:

* a line type's ``diameter``, ``mass_density`` (kg/m) and ``stiffness`` (EA, N) are the
  cable's ``diameter``, ``mass_per_length`` and ``axial_stiffness`` (its weight in water
  ``(m - rho pi d^2 / 4) g``, as MoorPy's); ``transverse_drag`` and ``tangential_drag`` a
  normal-tangential drag law (MoorDyn's ``Cd`` and ``CdAx``); ``transverse_added_mass`` the
  added mass coefficient (0 when not given, MoorPy's default). ``breaking_load``, ``cost``
  and ``tangential_added_mass`` are read by MoorPy but used by no static or linear
  analysis of cablebody: they are left out with a warning naming them.
* a point's ``type`` is matched as MoorPy matches it, in its order: a word with ``anch`` or
  ``fix`` is an anchor; ``fair`` or ``ves`` a point on the vessel; ``con`` or ``free`` a
  free point (with its ``mass`` and ``volume``). MoorPy attaches the vessel's points to a
  body of its own at the origin that has no mass or volume, so no equilibrium of its own;
  here it is the body ``vessel`` held at the origin (as MoorDyn's coupled body), and its
  ``stiffness`` is the mooring stiffness at the vessel.
* a line's ``endA`` and ``endB`` name its points; a line without a ``name`` is ``line1``,
  ``line2``, ... in the order of the file.
* ``file`` names a MoorDyn input file to read instead (MoorPy reads only that file), found
  beside the YAML file.

Anything else is refused with one line naming the file, its line and the key: MoorPy 1.3
passes over ``bodies`` and cannot attach points to one (``body1`` points), so neither is
read; nothing is dropped silently. PyYAML reads the file (``pip install pyyaml``).
"""

from __future__ import annotations

import warnings
from pathlib import Path

from ..case import CaseError

__all__ = ["read_moorpy_yaml"]

_TOP = ("water_depth", "rho", "water_density", "line_types", "points", "lines", "file")
_LINE_TYPE = (
    "name",
    "diameter",
    "mass_density",
    "stiffness",
    "transverse_drag",
    "tangential_drag",
    "transverse_added_mass",
    "tangential_added_mass",
    "breaking_load",
    "cost",
)
_UNUSED = ("breaking_load", "cost", "tangential_added_mass")
_POINT = ("name", "type", "location", "mass", "volume")
_LINE = ("name", "endA", "endB", "type", "length")
#: The name of the body that carries MoorPy's fairlead and vessel points.
VESSEL = "vessel"
#: cablebody's field names in a validation message -> the YAML's keys.
_YAML_KEYS = {
    "position": "location",
    "ends": "endA",
    "mass_per_length": "mass_density",
    "axial_stiffness": "stiffness",
    "added_mass_coefficient": "transverse_added_mass",
}


def _yaml():
    try:
        import yaml
    except ImportError:
        raise CaseError("reading a MoorPy YAML file needs PyYAML: pip install pyyaml") from None
    return yaml


class _Document:
    """The YAML file's data and its node tree, to name the line of any key."""

    def __init__(self, text: str, source: str):
        yaml = _yaml()
        self.source = source
        try:
            loader = yaml.SafeLoader(text)
            try:
                self.root = loader.get_single_node()
                self.data = loader.construct_document(self.root) if self.root else None
            finally:
                loader.dispose()
        except yaml.YAMLError as error:
            mark = getattr(error, "problem_mark", None)
            where = f", line {mark.line + 1}" if mark is not None else ""
            problem = getattr(error, "problem", None) or str(error)
            raise CaseError(f"{source}{where}: not valid YAML ({problem})") from None

    def line(self, path: tuple) -> int | None:
        """The line (from 1) where the key or item at ``path`` starts, or None."""
        node = self.root
        found = node
        for part in path:
            if node is None:
                break
            if isinstance(part, int) and node.id == "sequence" and part < len(node.value):
                node = node.value[part]
            elif isinstance(part, str) and node.id == "mapping":
                match = next((pair for pair in node.value if pair[0].value == part), None)
                if match is None:
                    break
                found = match[0]
                node = match[1]
                continue
            else:
                break
            found = node
        return None if found is None else found.start_mark.line + 1

    def fail(self, path: tuple, message: str):
        number = self.line(path) if path else None  # a missing top key has no line
        where = f"{self.source}, line {number}" if number is not None else self.source
        field = _dotted(path)
        raise CaseError(f"{where}: {field + ': ' if field else ''}{message}")


def _dotted(path: tuple) -> str:
    text = ""
    for part in path:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


def read_moorpy_yaml(path: str | Path, text: str | None = None):
    """The system of a MoorPy YAML file (``cb.load_case`` reads one too).

    Parameters
    ----------
    path : str or Path
    text : str, optional
        The file's text, if already read.

    Returns
    -------
    System

    Raises
    ------
    CaseError
        With one line naming the file, the line and the key it does not support.
    """
    from .model import system_from_dict
    from .moordyn import file_text, read_moordyn

    source = str(path)
    text = file_text(path, text, "YAML")
    document = _Document(text, source)
    data = document.data
    if not isinstance(data, dict):
        raise CaseError(
            f"{source}: expected a MoorPy YAML file (a mapping of line_types, points and lines)"
        )
    _known(document, (), data, _TOP, "a MoorPy YAML file")
    if "file" in data:
        others = [key for key in data if key != "file"]
        if others:
            document.fail(
                (others[0],),
                "a YAML file that names a MoorDyn 'file' holds nothing "
                "else (MoorPy reads that file only)",
            )
        moordyn = Path(path).parent / str(data["file"])
        return read_moordyn(moordyn)
    system = _system_data(document, data)
    try:
        return system_from_dict(system)
    except CaseError as error:
        raise _in_yaml_terms(document, str(error)) from None


def _known(document: _Document, path: tuple, entry, keys: tuple, what: str) -> None:
    if not isinstance(entry, dict):
        document.fail(path, f"expected a mapping of keys ({', '.join(keys)})")
    for key in entry:
        if key not in keys:
            document.fail(
                (*path, key),
                f"not a key of {what} that cablebody reads (expected one of {', '.join(keys)})"
                + (
                    "; MoorPy 1.3 passes over a YAML file's bodies: import the file "
                    "(cablebody import) and add them to the TOML system"
                    if key == "bodies"
                    else ""
                ),
            )


def _number(document: _Document, path: tuple, value) -> float:
    """A number as MoorPy reads one (``float(value)``)."""
    if isinstance(value, bool):
        document.fail(path, f"expected a number, got {value!r}")
    try:
        return float(value)
    except (TypeError, ValueError):
        document.fail(path, f"expected a number, got {value!r}")


def _list(document: _Document, data: dict, key: str) -> list:
    if key not in data:
        document.fail((), f"{key}: required key is missing")
    if not isinstance(data[key], list) or not data[key]:
        document.fail((key,), "expected a list of entries, one per item")
    return data[key]


def _system_data(document: _Document, data: dict) -> dict:
    """The dictionary a TOML system file would give for the YAML's data."""
    if "water_depth" not in data:
        document.fail((), "water_depth: required key is missing (the seabed's depth, m)")
    if "rho" in data and "water_density" in data:
        document.fail(("water_density",), "give rho or water_density, not both")
    density_key = "rho" if "rho" in data else "water_density"
    fluid = {"density": _number(document, (density_key,), data.get(density_key, 1025.0))}
    seabed = {"depth": _number(document, ("water_depth",), data["water_depth"])}

    line_types = []
    for index, entry in enumerate(_list(document, data, "line_types")):
        path = ("line_types", index)
        _known(document, path, entry, _LINE_TYPE, "a line type")
        for key in ("name", "diameter", "mass_density", "stiffness"):
            if key not in entry:
                document.fail(path, f"{key}: required key is missing")
        unused = [key for key in _UNUSED if entry.get(key)]
        if unused:
            warnings.warn(
                f"{document.source}, line {document.line(path)}: {_dotted(path)}: "
                f"{', '.join(unused)} not used by cablebody (left out)",
                UserWarning,
                stacklevel=4,
            )
        values = {
            key: _number(document, (*path, key), entry[key])
            for key in _LINE_TYPE[1:]
            if key in entry
        }
        line_type = {
            "name": str(entry["name"]),
            "diameter": values["diameter"],
            "mass_per_length": values["mass_density"],
            "axial_stiffness": values["stiffness"],
            "added_mass_coefficient": values.get("transverse_added_mass", 0.0),
        }
        normal = values.get("transverse_drag", 0.0)
        tangential = values.get("tangential_drag", 0.0)
        if normal or tangential:
            line_type["drag"] = {
                "law": "normal-tangential",
                "normal": normal,
                "tangential": tangential,
            }
        line_types.append(line_type)
    type_names = [line_type["name"] for line_type in line_types]

    points = []
    on_vessel = False
    for index, entry in enumerate(_list(document, data, "points")):
        path = ("points", index)
        _known(document, path, entry, _POINT, "a point")
        for key in ("name", "type", "location"):
            if key not in entry:
                document.fail(path, f"{key}: required key is missing")
        location = entry["location"]
        if not isinstance(location, list) or len(location) != 3:
            document.fail((*path, "location"), "expected [x, y, z] (m)")
        point: dict = {
            "name": str(entry["name"]),
            "position": [
                _number(document, (*path, "location", axis), value)
                for axis, value in enumerate(location)
            ],
        }
        word = str(entry["type"]).lower()
        if "anch" in word or "fix" in word:  # MoorPy's order of matching
            point["type"] = "fixed"
        elif "body" in word:
            document.fail(
                (*path, "type"),
                f"{entry['type']!r}: points on a body are not read (MoorPy 1.3 reads no "
                "bodies from a YAML file); use 'vessel', or a TOML system",
            )
        elif "fair" in word or "ves" in word:
            point["body"] = VESSEL
            on_vessel = True
        elif "con" in word or "free" in word:
            point["type"] = "free"
        else:
            document.fail(
                (*path, "type"),
                f"{entry['type']!r}: expected fixed or anchor, vessel or fairlead, free or "
                "connection",
            )
        for key in ("mass", "volume"):
            if key in entry:
                value = _number(document, (*path, key), entry[key])
                if point.get("type") != "free" and value:
                    document.fail(
                        (*path, key), "only a free (connection) point carries mass or volume"
                    )
                if point.get("type") == "free":
                    point[key] = value
        points.append(point)
    point_names = [point["name"] for point in points]

    lines = []
    for index, entry in enumerate(_list(document, data, "lines")):
        path = ("lines", index)
        _known(document, path, entry, _LINE, "a line")
        for key in ("endA", "endB", "type", "length"):
            if key not in entry:
                document.fail(path, f"{key}: required key is missing")
        for key in ("endA", "endB"):
            if str(entry[key]) not in point_names:
                document.fail(
                    (*path, key),
                    f"no point named {entry[key]!r} (points: {', '.join(point_names)})",
                )
        if str(entry["type"]) not in type_names:
            document.fail(
                (*path, "type"),
                f"no line type named {entry['type']!r} (line_types: {', '.join(type_names)})",
            )
        lines.append(
            {
                "name": str(entry.get("name", f"line{index + 1}")),
                "ends": [str(entry["endA"]), str(entry["endB"])],
                "type": str(entry["type"]),
                "length": _number(document, (*path, "length"), entry["length"]),
            }
        )
    system = {
        "fluid": fluid,
        "seabed": seabed,
        "line_types": line_types,
        "points": points,
        "lines": lines,
    }
    if on_vessel:
        system["bodies"] = [{"name": VESSEL, "fixed": True}]
    return system


def _in_yaml_terms(document: _Document, message: str) -> CaseError:
    """A system's validation message with the YAML's keys and the line of the entry."""
    import re

    match = re.match(r"^(line_types|points|lines)\[(\d+)\]\.(\w+)(.*)$", message, re.DOTALL)
    if match is None:
        return CaseError(f"{document.source}: {message}")
    group, index, key, rest = match[1], int(match[2]), match[3], match[4]
    key = _YAML_KEYS.get(key, key)
    number = document.line((group, index, key)) or document.line((group, index))
    return CaseError(f"{document.source}, line {number}: {group}[{index}].{key}{rest}")
