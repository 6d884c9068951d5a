r"""The forces on a system's bodies and points at given positions, and their derivatives.

The coordinates of a system are the six of every body (``x, y, z`` of its reference point
and roll, pitch, yaw: :mod:`cablebody.system.rotation`) and the three of every free point;
the unknowns of the statics are the free ones among them. At given coordinates each line
is solved as the two-point line between its end points (``cb.statics`` of a case with
``[ends]``, and a ``[seabed]`` when its lower end rests on the system's seabed), and its
analytic end stiffness (:func:`cablebody.statics.stiffness.line_stiffness`) is mapped onto
the coordinates through the lever arms (docs/theory/system.md section 3):

* ``generalised_force``: the force and the moment about the reference point (earth frame)
  on each body, the force on each free point, N and N m;
* ``line_stiffness``: ``-d(force)/d(displacement)`` of the lines alone, with the rotations
  as small earth-frame rotation vectors (MoorPy's convention), with the geometric term of
  the moment of a constant force under rotation;
* ``body_stiffness``: the same for the bodies' own weight and buoyancy (geometric terms);
* ``hydrostatic``: the waterplane matrices, on the bodies' displacement in coordinates.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from ..case import Case, CaseError, Ends, Seabed, StaticsSettings
from ..errors import InputError, NotApplicableError, StaticsError
from .model import DOF_NAMES, System
from .rotation import angular_map, cross_matrix, rotation_matrix

__all__ = ["Layout", "LineState", "State", "evaluate", "line_end_stiffness"]


def line_end_stiffness(result):
    """The line's end forces and 6x6 stiffness, a
    :class:`~cablebody.statics.stiffness.LineStiffness` (``force_bottom``, ``force_top``,
    ``matrix`` on bottom xyz, top xyz)."""
    from ..statics.stiffness import line_stiffness

    return line_stiffness(result)


@dataclass(frozen=True)
class Layout:
    """Where each body's and free point's coordinates sit in the system's vector.

    Attributes
    ----------
    offsets : dict
        Name -> index of the first coordinate (bodies: 6 each, then free points: 3 each).
    size : int
        Number of coordinates.
    free : ndarray of int
        Indices of the unknowns (the free bodies' free DOFs and the free points').
    points : ndarray of int
        Indices of the free points' coordinates.
    """

    offsets: dict
    size: int
    free: np.ndarray
    points: np.ndarray

    @classmethod
    def of(cls, system: System) -> Layout:
        offsets, free, points, at = {}, [], [], 0
        for body in system.bodies:
            offsets[body.name] = at
            free.extend(at + dof for dof in body.free_dofs)
            at += 6
        for point in system.points:
            if point.kind == "free":
                offsets[point.name] = at
                free.extend(range(at, at + 3))
                points.extend(range(at, at + 3))
                at += 3
        return cls(offsets, at, np.array(free, int), np.array(points, int))

    def start(self, system: System) -> np.ndarray:
        """The coordinates given in the file (the reference positions and first guesses)."""
        u = np.zeros(self.size)
        for body in system.bodies:
            u[self.offsets[body.name] : self.offsets[body.name] + 6] = body.position
        for point in system.points:
            if point.kind == "free":
                u[self.offsets[point.name] : self.offsets[point.name] + 3] = point.position
        return u

    def names(self, system: System) -> list[str]:
        """A label for every coordinate: ``"spar roll"``, ``"buoy z"``."""
        labels = [""] * self.size
        for body in system.bodies:
            for dof, name in enumerate(DOF_NAMES):
                labels[self.offsets[body.name] + dof] = f"body {body.name!r} {name}"
        for point in system.points:
            if point.kind == "free":
                for dof, name in enumerate("xyz"):
                    labels[self.offsets[point.name] + dof] = f"point {point.name!r} {name}"
        return labels


@dataclass(frozen=True)
class LineState:
    """One line solved between its ends: the result, which end is its top, and the warnings
    of its statics (kept, so that the system's statics reports those of its answer only)."""

    result: object  # StaticsResult
    top: str  # the name of the point at the line's top (the higher end)
    bottom: str
    warnings: tuple = ()  # what its statics warned of (warnings.WarningMessage)


@dataclass(frozen=True)
class State:
    """The system at given coordinates ``u`` (see the module's docstring)."""

    u: np.ndarray
    positions: dict  # point name -> (3,) earth-frame position
    lines: dict  # line name -> LineState
    generalised_force: np.ndarray
    line_force: np.ndarray
    line_stiffness: np.ndarray
    body_stiffness: np.ndarray
    hydrostatic: np.ndarray
    force_scale: float
    length_scale: float

    def jacobian(self, system: System, layout: Layout) -> np.ndarray:
        """``d(generalised_force)/du`` with the angles as coordinates, shape (n, n)."""
        incremental = (self.line_stiffness + self.body_stiffness) @ _angle_map(
            system, layout, self.u
        )
        return -(incremental + self.hydrostatic)


def _angle_map(system: System, layout: Layout, u: np.ndarray) -> np.ndarray:
    """``d(displacement, rotation vector)/du``: the identity but for each body's angles."""
    mapping = np.eye(layout.size)
    for body in system.bodies:
        at = layout.offsets[body.name]
        mapping[at + 3 : at + 6, at + 3 : at + 6] = angular_map(u[at + 3 : at + 6])
    return mapping


def evaluate(system: System, layout: Layout, u: np.ndarray) -> State:
    """Solve every line at coordinates ``u`` and assemble forces and stiffnesses.

    Raises
    ------
    StaticsError
        When a line has no equilibrium between its ends at these positions.
    CaseError
        When a line's cable does not suit its case (e.g. no drag law in a current).
    """
    n = layout.size
    positions, levers, maps = _points(system, layout, u)
    line_force = np.zeros(n)
    stiffness = np.zeros((n, n))
    lines, scales = {}, [0.0]
    for index, line in enumerate(system.lines):
        state = _solve_line(system, index, positions)
        lines[line.name] = state
        try:
            operator = line_end_stiffness(state.result)
        except NotApplicableError as error:
            raise NotApplicableError(f"line {line.name!r}: {error}") from None
        G = np.vstack([maps[state.bottom], maps[state.top]])
        stiffness += G.T @ np.asarray(operator.matrix, float) @ G  # eq. 3.1
        for name, force in ((state.bottom, operator.force_bottom), (state.top, operator.force_top)):
            line_force += maps[name].T @ force
            if name in levers:  # the geometric term of eq. 3.1
                _turn_lever(stiffness, *levers[name], np.asarray(force, float))
        scales.append(max(state.result.top_tension, state.result.bottom_tension))
    force = line_force.copy()
    body_stiffness = np.zeros((n, n))
    hydrostatic = np.zeros((n, n))
    arms = [1.0, *(float(np.linalg.norm(lever)) for lever, _ in levers.values())]
    for body in system.bodies:
        at = layout.offsets[body.name]
        matrix = _hydrostatic_matrix(body, system.fluid.density, system.fluid.gravity)
        hydrostatic[at : at + 6, at : at + 6] = matrix
        loads = _body_loads(system, body, u[at : at + 6], matrix, force[at : at + 6])
        for lever, load in loads:
            _turn_lever(body_stiffness, lever, at, load)
            scales.append(abs(load[2]))
            arms.append(float(np.linalg.norm(lever)))
        scales.append(float(np.linalg.norm(body.external_force)))
    for point in system.points:
        if point.kind == "free":
            at = layout.offsets[point.name]
            load = _point_load(point, positions[point.name], system)
            force[at : at + 3] += load
            scales.append(float(np.linalg.norm(load)))
    return State(
        u=u,
        positions=positions,
        lines=lines,
        generalised_force=force,
        line_force=line_force,
        line_stiffness=stiffness,
        body_stiffness=body_stiffness,
        hydrostatic=hydrostatic,
        force_scale=max(scales),
        length_scale=max(arms),
    )


def _points(system: System, layout: Layout, u: np.ndarray) -> tuple[dict, dict, dict]:
    """Every point's earth-frame position, the lever ``R p`` and body offset of each point
    on a body, and each point's map ``G = dr/d(displacement, rotation vector)``, (3, n)
    (section 3)."""
    poses = {}
    for body in system.bodies:
        at = layout.offsets[body.name]
        poses[body.name] = (u[at : at + 3], rotation_matrix(u[at + 3 : at + 6]), at)
    positions, levers, maps = {}, {}, {}
    for point in system.points:
        position = np.array(point.position, float)
        mapping = np.zeros((3, layout.size))
        if point.kind == "body":
            origin, rotation, at = poses[point.body]
            lever = rotation @ position
            position = origin + lever
            levers[point.name] = (lever, at)
            mapping[:, at : at + 3] = np.eye(3)
            mapping[:, at + 3 : at + 6] = -cross_matrix(lever)
        elif point.kind == "free":
            at = layout.offsets[point.name]
            position = u[at : at + 3].copy()
            mapping[:, at : at + 3] = np.eye(3)
        positions[point.name] = position
        maps[point.name] = mapping
    return positions, levers, maps


def _turn_lever(stiffness: np.ndarray, lever: np.ndarray, at: int, force: np.ndarray) -> None:
    """Add ``-[f]_x [l]_x`` to the rotation block of the body at ``at``: the change of the
    moment ``l x f`` of a constant force when its lever turns (eq. 3.1)."""
    stiffness[at + 3 : at + 6, at + 3 : at + 6] -= cross_matrix(force) @ cross_matrix(lever)


def _body_loads(system, body, q, matrix, force) -> list[tuple[np.ndarray, np.ndarray]]:
    """Add a body's weight, buoyancy, waterplane restoring (``matrix``) and external loads
    to its generalised ``force`` (a view, (6,)) at coordinates ``q``; the weight's and the
    buoyancy's ``(lever, force)``, for their geometric stiffness."""
    gravity = system.fluid.gravity
    rotation = rotation_matrix(q[3:])
    centres = [(body.center_of_buoyancy, system.fluid.density * gravity * body.volume)]
    if body.mass is not None:
        centres.append((body.center_of_gravity, -body.mass * gravity))
    loads = []
    for centre, vertical in centres:
        load = np.array([0.0, 0.0, vertical])
        lever = rotation @ np.asarray(centre, float)
        force[:3] += load
        force[3:] += np.cross(lever, load)
        loads.append((lever, load))
    force -= matrix @ (q - np.asarray(body.position, float))
    force[:3] += body.external_force
    force[3:] += body.external_moment
    return loads


def _hydrostatic_matrix(body, density: float, gravity: float) -> np.ndarray:
    """The waterplane's restoring matrix of a body, 6x6 SI (given, or from the area and
    moments of its waterplane: ``rho g A`` in heave, ``rho g I_xx``, ``rho g I_yy`` in roll
    and pitch)."""
    if body.hydrostatic_stiffness is not None:
        return np.array(body.hydrostatic_stiffness, float)
    matrix = np.zeros((6, 6))
    weight = density * gravity
    matrix[2, 2] = weight * body.waterplane_area
    matrix[3, 3] = weight * body.waterplane_moments[0]
    matrix[4, 4] = weight * body.waterplane_moments[1]
    return matrix


def _point_load(point, position: np.ndarray, system: System) -> np.ndarray:
    """Weight less buoyancy, drag in the current at the point's depth and the external
    force of a free point, N (constant under small displacements in a uniform current)."""
    fluid = system.fluid
    current = np.zeros(3)
    current[:2] = np.ravel(fluid.current_velocity(float(position[2])))[:2]
    drag = 0.5 * fluid.density * point.drag_area * math.hypot(*current) * current
    weight = (point.mass - fluid.density * point.volume) * fluid.gravity
    return drag + np.array([0.0, 0.0, -weight]) + np.asarray(point.external_force, float)


#: Ends within this height of the seabed rest on it, relative to the depth.
_ON_SEABED = 1e-9


def _solve_line(system: System, index: int, positions: dict) -> LineState:
    """Statics of line ``index`` between its ends' positions: the lower end is its anchor
    (bottom), the higher its fairlead (top); ties keep the order of ``ends``."""
    from .. import statics

    line = system.lines[index]
    first, second = line.ends
    if positions[second][2] < positions[first][2]:
        first, second = second, first
    anchor, fairlead = positions[first], positions[second]
    seabed = None
    if system.seabed is not None:
        level = system.seabed_level
        if abs(anchor[2] - level) <= _ON_SEABED * system.seabed.depth:
            seabed = Seabed(friction=system.seabed.friction)
    try:
        case = Case(
            fluid=system.fluid,
            cable=system.cable(line.name),
            ends=Ends(anchor=tuple(anchor), fairlead=tuple(fairlead)),
            seabed=seabed,
            statics=StaticsSettings(rtol=system.statics.line_rtol, points=101),
        )
    except (ValueError, InputError) as error:
        raise CaseError(f"lines[{index}] ({line.name!r}): {_first_line(error)}") from None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            result = statics(case)
        except StaticsError as error:
            raise type(error)(f"line {line.name!r} from {first!r} to {second!r}: {error}") from None
    return LineState(result=result, top=second, bottom=first, warnings=tuple(caught))


def _first_line(error: Exception) -> str:
    """A pydantic error's message without its headers: ``field: reason``."""
    if hasattr(error, "errors"):
        from ..case import format_validation_error

        return format_validation_error(error)
    return str(error)
