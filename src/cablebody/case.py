"""The case: fluid, cable, optional body and the operating condition, read from TOML.

A case is a value. :func:`load_case` reads and checks a file once; ``case.replace`` returns
a new case with fields changed by dotted path (units allowed). Exactly one operating
condition is given: ``[tow]`` (a towed cable), ``[tether]`` (an anchored cable holding a
lifting or buoyant body up) or ``[ends]`` (both end positions given: a suspended or moored
line).
"""

from __future__ import annotations

import copy
import difflib
import enum
import math
import re
import tomllib
import typing
from pathlib import Path
from typing import TYPE_CHECKING, Any

from pydantic import (
    BaseModel,
    ConfigDict,
    Field,
    ValidationError,
    model_validator,
)

from .bodies import Body
from .bodies.buoy import Buoy
from .cable import AnyCable
from .environment import Fluid
from .errors import InputError
from .loads import DRAG_LAWS
from .motion import Motion
from .settings.frequency import FrequencySettings
from .settings.simulation import SimulationSettings
from .settings.stability import StabilitySettings
from .speed_profiles import ShipPath, SpeedProfile, TowSpeed, Track, Turn, as_profile
from .units import Angle, bounded
from .waves import RAO, AnySpectrum

if TYPE_CHECKING:
    from .system.model import System

__all__ = [
    "Case",
    "CaseError",
    "Configuration",
    "Ends",
    "Seabed",
    "StaticsSettings",
    "Tether",
    "Tow",
    "load_case",
]

_MODEL = ConfigDict(extra="forbid", frozen=True)


class CaseError(InputError):
    """A case that cannot be read or is not physically meaningful (one line, user's words)."""


class Configuration(enum.Enum):
    """How the cable's ends are held."""

    TOWED = "towed"
    TETHERED = "tethered"
    TWO_POINT = "two-point"


#: A coordinate, m: within 10,000 km of the origin (beyond, the case is a typing slip and
#: the squares of the distances overflow).
_Coordinate = bounded("length", 1e7)
#: A point ``[x, z]`` (in the vertical x-z plane, y = 0) or ``[x, y, z]``, m.
Point = tuple[_Coordinate, _Coordinate] | tuple[_Coordinate, _Coordinate, _Coordinate]


def xyz(point) -> tuple[float, float, float]:
    """A case's point as ``(x, y, z)``: a 2-value point ``(x, z)`` has ``y = 0``."""
    if len(point) == 2:
        return (float(point[0]), 0.0, float(point[1]))
    return (float(point[0]), float(point[1]), float(point[2]))


class Tow(BaseModel):
    """A towed cable: the top end moves with the ship at ``speed`` along +x.

    Parameters
    ----------
    speed : m/s, or a speed profile
        Tow speed (over ground): a plain speed, or a manoeuvre for the transient, e.g.
        ``{ profile = "linear", initial = "0.566 m/s", final = "1.235 m/s", start = "60 s",
        duration = "120 s" }`` (:mod:`cablebody.speed_profiles`). The statics of a
        manoeuvre is at its ``initial_speed``.
    point : (x, z) or (x, y, z) in m
        Position of the towing point, (0, 0) unless given (at the free surface).
    heading : angle
        The ship's direction of travel, from +x towards +y (0 unless given): the stream it
        sees is the current less its velocity, so a tow across a current trails out of the
        x-z plane.
    turn : dict, optional
        A turn for the transient, ``{ rate = "0.5 deg/s", start = "100 s", duration =
        "180 s" }`` (:class:`~cablebody.speed_profiles.Turn`).
    track : dict, optional
        The towing point's track for the transient, ``{ time = [...], x = [...], y =
        [...] }`` (:class:`~cablebody.speed_profiles.Track`); it gives the speed and the
        heading (``speed`` and ``heading``, if given, must be the track's at ``t = 0``).
    """

    model_config = _MODEL

    speed: TowSpeed
    point: Point = (0.0, 0.0)
    heading: Angle = 0.0
    turn: Turn | None = None
    track: Track | None = None

    @model_validator(mode="before")
    @classmethod
    def _speed_from_track(cls, data):
        if not isinstance(data, dict) or data.get("track") is None:
            return data
        if data.get("turn") is not None:
            raise ValueError("give a 'turn' or a 'track', not both")
        track = (
            data["track"]
            if isinstance(data["track"], Track)
            else Track.model_validate(data["track"])
        )
        given = {"speed": track.initial_speed, "heading": track.initial_heading}
        for name, value in given.items():
            if name in data and not _close(_as_float(data[name], name), value):
                raise ValueError(
                    f"track: gives the {name} at t = 0 ({value:.6g} "
                    f"{'m/s' if name == 'speed' else 'rad'}); leave out "
                    f"'{name}' or give that value (got {data[name]!r})"
                )
        return {**data, **given, "track": track}

    @property
    def path(self) -> ShipPath:
        """The towing point's motion over ground (speed history, heading, turn or track)."""
        return ShipPath(self.speed_profile, self.heading, self.turn, self.track)

    @property
    def initial_speed(self) -> float:
        """Tow speed at ``t = 0`` (the plain speed, or the profile's initial one), m/s."""
        return self.speed_profile.initial_speed

    @property
    def speed_profile(self) -> SpeedProfile:
        """The speed history (a plain speed is a constant profile)."""
        return as_profile(self.speed)


class Tether(BaseModel):
    """A tethered body: the lower end anchored at ``anchor``, the body at the top."""

    model_config = _MODEL

    anchor: Point = (0.0, 0.0)


class Ends(BaseModel):
    """A line between two given points: ``anchor`` (lower end) and ``fairlead`` (upper).

    Both ``[x, z]`` (the line's vertical plane is x-z) or both ``[x, y, z]``.
    """

    model_config = _MODEL

    anchor: Point
    fairlead: Point

    @model_validator(mode="after")
    def _distinct(self):
        if len(self.anchor) != len(self.fairlead):
            raise ValueError(
                f"'anchor' has {len(self.anchor)} coordinates and 'fairlead' "
                f"{len(self.fairlead)}: give both as [x, z] or both as [x, y, z]"
            )
        if self.anchor == self.fairlead:
            raise ValueError("'anchor' and 'fairlead' are the same point")
        return self


class Seabed(BaseModel):
    """A flat seabed at the anchor's depth, on which part of the line may rest.

    ``friction`` is the Coulomb coefficient of axial friction (0: frictionless).
    """

    model_config = _MODEL

    friction: float = Field(default=0.0, ge=0, allow_inf_nan=False)


class StaticsSettings(BaseModel):
    """Numerical settings of the statics.

    Parameters
    ----------
    method : "auto", "catenary" or "shooting"
        ``auto`` uses the closed-form elastic catenary when the fluid is at rest relative
        to the line and integrates the cable equations otherwise; ``shooting`` forces the
        integration (a cross-check). ``catenary`` is for two-point lines in still water
        only (refused for towed and tethered cases, and in a current).
    rtol : float
        Relative tolerance of the integration and of the end-condition solve.
    points : int
        Number of output points along the cable.
    """

    model_config = _MODEL

    method: str = Field(default="auto", pattern="^(auto|catenary|shooting)$")
    rtol: float = Field(default=1e-11, ge=1e-14, lt=1e-2)
    points: int = Field(default=201, ge=2, le=100_000)


class Case(BaseModel):
    """One problem: what is in the water (or air) and how it is held.

    Build it from Python (``cb.Case(fluid=..., cable=..., tow=...)``, quantities as numbers
    in SI or strings with units) or with :func:`load_case`.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    fluid: Fluid
    cable: AnyCable
    body: Body | None = None
    tow: Tow | None = None
    tether: Tether | None = None
    ends: Ends | None = None
    seabed: Seabed | None = None
    motion: Motion | None = None
    statics: StaticsSettings = StaticsSettings()
    simulation: SimulationSettings | None = None
    buoy: Buoy | None = None
    frequency: FrequencySettings | None = None
    stability: StabilitySettings = StabilitySettings()
    waves: AnySpectrum | None = None
    rao: RAO | None = None

    @model_validator(mode="after")
    def _one_configuration(self):
        given = [name for name in ("tow", "tether", "ends") if getattr(self, name) is not None]
        if len(given) != 1:
            raise ValueError(
                "give exactly one of [tow], [tether] or [ends] "
                f"(got {', '.join(given) if given else 'none'})"
            )
        if self.tether is not None and self.body is None:
            raise ValueError("a [tether] case needs the [body] it holds up")
        if self.seabed is not None and self.ends is None:
            raise ValueError("[seabed] is only used with [ends] (a moored line)")
        if self.ends is not None and self.body is not None:
            raise ValueError("a body is carried by [tow] or [tether] cases, not by [ends]")
        if self.motion is not None and self.motion.sea is not None:
            self._check_sea_motion()
        if self.rao is not None and self.buoy is not None:
            raise ValueError(
                "[rao] moves the top end of a line with a vessel; a [buoy] moves with the "
                "waves itself (give one of them)"
            )
        if self._stream_moves():
            for index, section in enumerate(self.cable.sections):
                if section.drag is None:
                    where = (
                        f"cable.sections[{index}].drag"
                        if self.cable.is_composite
                        else ("cable.drag")
                    )
                    raise ValueError(
                        f"{where}: the fluid moves relative to the cable, so a drag law is "
                        'needed (e.g. drag = { law = "normal-tangential", normal = 1.2 })'
                    )
        if self.statics.method == "catenary" and self.ends is None:
            raise ValueError(
                "statics.method: 'catenary' solves lines between two points ([ends]) only; "
                f"a {'towed' if self.tow is not None else 'tethered'} cable is solved by "
                "shooting (use 'auto' or 'shooting')"
            )
        try:
            self.cable.check_weight_in_water(self.fluid.gravity)
        except ValueError as error:
            raise ValueError(f"cable: {error}") from None
        return self

    def _check_sea_motion(self) -> None:
        """``[motion] sea`` needs the sea and the vessel's RAO, and an RAO that covers the
        sea (as the frequency domain's sea states: 1 % of its variance outside at most)."""
        from .waves import energy_outside

        if self.waves is None or self.rao is None:
            missing = " and ".join(
                f"[{name}]" for name in ("waves", "rao") if getattr(self, name) is None
            )
            raise ValueError(f"motion.sea: the top end moves with the sea: give {missing}")
        low, high = self.rao.omega_range
        outside = energy_outside(self.waves, low, high)
        if outside > 0.01:
            raise ValueError(
                f"motion.sea: the [rao] covers {low:.4g}-{high:.4g} rad/s, which leaves out "
                f"{100 * outside:.2g} % of the sea's variance (at most 1 %): extend its table"
            )
        self.motion.in_sea(self.waves, self.rao)  # a table given where the sea moves it

    def _stream_moves(self) -> bool:
        return not self.fluid.is_quiescent or (self.tow is not None and self.tow.speed != 0)

    @property
    def configuration(self) -> Configuration:
        if self.tow is not None:
            return Configuration.TOWED
        if self.tether is not None:
            return Configuration.TETHERED
        return Configuration.TWO_POINT

    def _repr_html_(self) -> str:
        """The summary as an HTML table, for Jupyter (:func:`cablebody.io.html.to_html`)."""
        from .io.html import to_html

        return to_html(self)

    def replace(self, changes: dict[str, Any]) -> Case:
        """A new case with fields changed by dotted path, e.g. ``{"tow.speed": "1.2 m/s"}``.

        Values may carry units. A path to a section that is absent creates it.
        """
        data = _listed(self.model_dump(exclude_none=True))
        for path, value in changes.items():
            _set_path(data, path, value, self)
        try:
            return Case.model_validate(data)
        except ValidationError as error:
            raise CaseError(format_validation_error(error)) from None


def _listed(value):
    """``value`` with every tuple made a list, so that entries can be set by index."""
    if isinstance(value, dict):
        return {key: _listed(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_listed(item) for item in value]
    return value


def _set_path(data: dict, path: str, value: Any, case: Case) -> None:
    """Set ``path`` (dotted; a list entry by its index, ``cable.sections.0.length``) in the
    dumped ``data`` of ``case``.

    Each key is checked against the model of the value it goes into: the case's own value
    where there is one (a union, such as a uniform or composite cable, is then the member
    the case holds), else the models the field's annotation allows (a section being added).
    """
    keys = path.split(".")
    node: Any = data
    value_here: Any = case
    models: list = [type(case)]
    for depth, key in enumerate(keys):
        where = ".".join(keys[: depth + 1])
        if isinstance(node, list):
            if not key.isdigit() or int(key) >= len(node):
                raise CaseError(
                    f"{path}: {'.'.join(keys[:depth])} is a list of {len(node)}; "
                    f"expected an index 0 to {len(node) - 1}, got {key!r}"
                )
            index = int(key)
            if depth == len(keys) - 1:
                node[index] = copy.deepcopy(value)
                return
            node = node[index]
            if isinstance(value_here, (tuple, list)):
                value_here = value_here[index]
                models = [type(value_here)] if isinstance(value_here, BaseModel) else models
            continue
        fields = {name: f for model in models for name, f in model.model_fields.items()}
        if models and key not in fields:
            if key == "length" and "sections" in node:
                raise CaseError(
                    f"{path}: a composite line's length is the sum of its sections' "
                    f"(set {where.rsplit('.', 1)[0]}.sections.N.length)"
                )
            raise CaseError(f"{path}: unknown field {key!r}{_suggest(key, fields)}")
        if depth == len(keys) - 1:
            node[key] = copy.deepcopy(value)
            return
        node = node.setdefault(key, {})
        if not isinstance(node, (dict, list)):
            raise CaseError(f"{path}: {where} is not a section")
        value_here = getattr(value_here, key, None)
        if isinstance(value_here, BaseModel):
            models = [type(value_here)]
        elif isinstance(value_here, (tuple, list)):
            models = []  # a list: its entries' models are found at the index
        else:
            models = _models_in(fields[key].annotation) if key in fields else []


def _suggest(key: str, options) -> str:
    close = difflib.get_close_matches(key, list(options), n=1)
    return f" (did you mean {close[0]!r}?)" if close else ""


def format_validation_error(error: ValidationError, source: str | None = None) -> str:
    """One line naming the field and what was expected (the first problem found)."""
    # A misspelt key also makes the right one "missing": name the misspelling first.
    problems = sorted(error.errors(), key=lambda e: e["type"] != "extra_forbidden")
    first = problems[0]
    loc = _user_location(first["loc"])
    field = _dotted(loc) if loc else "case"
    kind = first["type"]
    points = ("anchor", "fairlead", "point")
    if loc and isinstance(loc[-1], int) and kind in ("missing", "too_long", "too_short"):
        field = _dotted(loc[:-1])  # a point given with a wrong number of coordinates
    if field.rsplit(".", 1)[-1] in points and kind in ("missing", "too_long", "too_short"):
        message = "expected a point [x, z] or [x, y, z] of lengths"
    elif kind == "missing":
        message = "required field is missing"
    elif kind == "extra_forbidden":
        parent = _model_at(loc[:-1])
        options = parent.model_fields if parent is not None else ()
        message = f"unknown field{_suggest(str(first['loc'][-1]), options)}"
    elif kind in ("union_tag_invalid", "union_tag_not_found") and "kind" in str(
        first.get("ctx", {}).get("discriminator", "")
    ):
        kinds = ", ".join(map(repr, ATTACHMENT_KINDS))
        message = (
            f"unknown attachment kind; expected one of {kinds}"
            if kind == "union_tag_invalid"
            else f"an attachment needs a 'kind' key (one of {kinds})"
        )
    elif kind == "union_tag_invalid":
        message = f"unknown drag law; expected one of {', '.join(map(repr, DRAG_LAWS))}"
    elif kind == "union_tag_not_found":
        message = f"the drag law needs a 'law' key (one of {', '.join(map(repr, DRAG_LAWS))})"
    else:
        message = first["msg"].removeprefix("Value error, ")
        value = first.get("input")
        if kind.startswith(("greater", "less")) or kind in ("finite_number",):
            message = f"{message} (got {value!r})"
    more = f" (and {len(problems) - 1} more problem{'s' if len(problems) > 2 else ''})"
    prefix = f"{source}: " if source else ""
    if _NAMES_ITS_FIELD.match(message):  # a section's own check, naming its sub-field
        if field != "case":
            message = f"{field}.{message}"
        return f"{prefix}{message}{more if len(problems) > 1 else ''}"
    return f"{prefix}{field}: {message}{more if len(problems) > 1 else ''}"


#: The ``kind`` of each attachment (:mod:`cablebody.cable`).
ATTACHMENT_KINDS = ("mass", "float", "body")

#: Discriminator tags pydantic puts in an error's location, which the user never wrote.
_TAGS = {
    "cable": ("uniform", "composite"),
    "drag": tuple(DRAG_LAWS),
}


def _user_location(loc) -> list:
    """An error's location as the user wrote it: without discriminator tags and pydantic's
    internal validator names."""
    kept: list = []
    for part in loc:
        if isinstance(part, str) and (part.startswith("function-") or part.startswith("tuple[")):
            continue
        if kept and isinstance(part, str) and part in _TAGS.get(str(kept[-1]), ()):
            continue
        if (
            len(kept) >= 2
            and kept[-2] == "attachments"
            and isinstance(kept[-1], int)
            and part in ATTACHMENT_KINDS
        ):
            continue
        kept.append(part)
    return kept


def _dotted(loc) -> str:
    """``["cable", "sections", 0, "length"]`` -> ``"cable.sections[0].length"``."""
    text = ""
    for part in loc:
        text += f"[{part}]" if isinstance(part, int) else (f".{part}" if text else str(part))
    return text


#: A whole-case check whose message starts with the field it is about ("cable.drag: ...").
_NAMES_ITS_FIELD = re.compile(r"^[a-z_]+(\[\d+\])?(\.[a-z_]+(\[\d+\])?)*: ")


def _model_at(loc) -> type[BaseModel] | None:
    """The model at a user location (``_user_location``), for suggesting a field name."""
    models: list = [Case]
    for key in loc:
        if isinstance(key, int):
            continue
        found: list = []
        for model in models:
            field = model.model_fields.get(str(key))
            if field is not None:
                found.extend(_models_in(field.annotation))
            elif str(key) in DRAG_LAWS:
                found.append(DRAG_LAWS[str(key)])
        models = found
        if not models:
            return None
    return models[0]


def _models_in(annotation) -> list[type[BaseModel]]:
    """The pydantic models an annotation may hold (through unions, tuples, Annotated)."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return [annotation]
    found: list = []
    for arg in typing.get_args(annotation):
        found.extend(m for m in _models_in(arg) if m not in found)
    return found


def load_case(path: str | Path) -> Case | System:
    """Read a TOML case file, or an example case by its name (``"hopland_HA_0.566"``).

    A ``path`` that is no file but a bare name of one of the example cases
    (``cablebody examples --list``) reads that example. A file with ``[[lines]]`` or
    ``[[points]]``, a MoorDyn input file (``.dat``, ``.txt``) or a MoorPy YAML file
    (``.yaml``, ``.yml``), is a system of several lines: a :class:`cablebody.system.System`.

    Raises
    ------
    CaseError
        With one line naming the file, the field and what was expected.
    """
    path = Path(path)
    if not path.exists():
        from .io.embedded import example_case_path

        path = example_case_path(path) or path
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise CaseError(f"{path}: cannot read the case file ({error.strerror})") from None
    except UnicodeDecodeError:
        raise CaseError(f"{path}: not a text file (expected a TOML case file, UTF-8)") from None
    if path.suffix.lower() in (".dat", ".txt"):  # a MoorDyn input file: a system
        from .system.moordyn import read_moordyn

        return read_moordyn(path, text)
    if path.suffix.lower() in (".yaml", ".yml"):  # a MoorPy YAML file: a system
        from .system.moorpy_yaml import read_moorpy_yaml

        return read_moorpy_yaml(path, text)
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        raise CaseError(f"{path}: not valid TOML ({error})") from None
    if "lines" in data or "points" in data:  # [[lines]] and [[points]]: a system
        from .system.model import system_from_dict

        return system_from_dict(data, source=str(path))
    return case_from_dict(data, source=str(path))


def case_from_dict(data: dict, source: str | None = None) -> Case:
    """Build a case from a nested dictionary (as read from TOML)."""
    try:
        return Case.model_validate(data)
    except ValidationError as error:
        raise CaseError(format_validation_error(error, source)) from None


def _as_float(value, name: str) -> float:
    """A tow's plain speed or heading as SI, for the track's check (a profile is NaN)."""
    from .units import to_si

    if isinstance(value, (dict, SpeedProfile)):
        return math.nan
    return to_si(value, "speed" if name == "speed" else "angle")


def _close(a: float, b: float) -> bool:
    return math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12)


def _finite(value: float) -> bool:
    return math.isfinite(value)
