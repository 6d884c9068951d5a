"""The line cut into lumped masses: nodes at every joint and attachment, elements between.

Nodes are numbered from the bottom end (node 0, ``s = 0``: the anchor, the free end or the
towed body) to the top (node ``n``, ``s = L``: the fairlead, the towing point or the
tethered body), as the statics orders the line; element ``e`` joins node ``e`` to node
``e + 1``. Every section joint and attachment is a node, and each stretch between two of
them gets elements in proportion to its length (at least one), all equal within it, so an
element never straddles a change of section (docs/theory/transient_lumped.md, section 1).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..._frozen import freeze_arrays
from ...bodies import Body
from ...case import Configuration
from ...line import Line, PointLoad
from .settings import LumpedSettings

__all__ = ["Joint", "LumpedLine", "NodeLoad"]


@dataclass(frozen=True)
class NodeLoad:
    """A point load carried by one node: an attachment or the end body.

    Attributes
    ----------
    node : int
    mass, added_mass : float
        kg (the added mass acts in every direction, as :class:`~cablebody.bodies.Body`
        takes it).
    attachment : PointLoad or None
        An attachment of the line (its :meth:`~cablebody.line.PointLoad.force`).
    body : Body or None
        A body (the end body, or a mid-line body's own law).
    """

    node: int
    mass: float
    added_mass: float
    attachment: PointLoad | None = None
    body: Body | None = None


@dataclass(frozen=True)
class Joint:
    """A node where the line's properties or loads change: a section joint or an attachment.

    Attributes
    ----------
    node : int
    s : float
        Arc length from the bottom end, m.
    kind : str
        ``"joint"`` or the attachment's ``"mass"``, ``"float"``, ``"body"``.
    name : str
    """

    node: int
    s: float
    kind: str
    name: str


@dataclass(frozen=True)
class LumpedLine:
    """The discretised line: element and node properties in SI, arrays bottom to top.

    Build it with :meth:`from_line`.

    Attributes
    ----------
    line : Line
        The record it was cut from.
    node_s : ndarray, shape (n + 1,), m
        Unstretched arc length of each node from the bottom end.
    length : ndarray, shape (n,), m
        Unstretched element lengths ``l``.
    section : ndarray, shape (n,), int
        The section each element belongs to.
    mass, added_mass, weight, diameter : ndarray, shape (n,)
        Per unstretched length: kg/m, kg/m (on normal acceleration), N/m (in the fluid),
        and m.
    stiffness : ndarray, shape (n,), N
        ``EA``; 0 marks an inextensible element (its length is a constraint).
    damping : ndarray, shape (n,), N s
        Axial damping coefficient ``C``.
    friction : ndarray, shape (n + 1,)
        Axial Coulomb coefficient at each node (the mean of its elements' sections).
    loads : tuple of NodeLoad
        Attachments and the end body.
    fixed : ndarray, shape (n + 1,), bool
        Nodes whose motion is given: the anchor, and the fairlead or towing point.
    seabed : float or None
        Height of the flat seabed, m (the anchor's, when the case has one).
    joints : tuple of Joint
    """

    line: Line
    node_s: np.ndarray
    length: np.ndarray
    section: np.ndarray
    mass: np.ndarray
    added_mass: np.ndarray
    weight: np.ndarray
    diameter: np.ndarray
    stiffness: np.ndarray
    damping: np.ndarray
    friction: np.ndarray
    loads: tuple[NodeLoad, ...]
    fixed: np.ndarray
    seabed: float | None
    joints: tuple[Joint, ...]

    def __post_init__(self):
        freeze_arrays(self)

    @classmethod
    def from_line(cls, line: Line, settings: LumpedSettings | None = None) -> LumpedLine:
        """Cut ``line`` into about ``settings.elements`` elements."""
        settings = settings or LumpedSettings()
        node_s = _node_arc_lengths(line, settings.elements)
        length = np.diff(node_s)
        section = line.section_index(0.5 * (node_s[:-1] + node_s[1:]))

        def per_element(name):
            return line.per_length(name, 0.5 * (node_s[:-1] + node_s[1:]))

        mass = per_element("mass_per_length")
        stiffness = np.array([line.sections[i].axial_stiffness or 0.0 for i in section], float)
        if settings.axial_damping_ratio is not None:
            damping = settings.axial_damping_ratio * length * np.sqrt(stiffness * mass)
        else:
            damping = np.where(stiffness > 0, settings.axial_damping, 0.0)
        element_friction = per_element("friction")
        friction = np.empty(len(node_s))
        friction[1:-1] = 0.5 * (element_friction[:-1] + element_friction[1:])
        friction[0], friction[-1] = element_friction[0], element_friction[-1]
        fixed = np.zeros(len(node_s), bool)
        configuration = line.configuration
        fixed[0] = configuration is not Configuration.TOWED
        fixed[-1] = configuration is not Configuration.TETHERED
        return cls(
            line=line,
            node_s=node_s,
            length=length,
            section=section,
            mass=mass,
            added_mass=per_element("added_mass_per_length"),
            weight=per_element("weight_in_fluid"),
            diameter=per_element("diameter"),
            stiffness=stiffness,
            damping=damping,
            friction=friction,
            loads=_node_loads(line, node_s),
            fixed=fixed,
            seabed=float(line.bottom[2]) if line.seabed else None,
            joints=_joints(line, node_s),
        )

    @property
    def elements(self) -> int:
        return len(self.length)

    @property
    def nodes(self) -> int:
        return len(self.node_s)

    @property
    def element_s(self) -> np.ndarray:
        """Arc length of each element's mid-point from the bottom end, m, shape (n,)."""
        return 0.5 * (self.node_s[:-1] + self.node_s[1:])

    @property
    def extensible(self) -> np.ndarray:
        """True for elements with an axial stiffness, shape (n,)."""
        return self.stiffness > 0

    @property
    def snap_window(self) -> float:
        """Four travel times of the slowest axial wave along the line, ``4 L / c``, s (0 for
        an inextensible line): how long a snap's peak is looked for."""
        extensible = self.extensible
        if not extensible.any():
            return 0.0
        speed = np.sqrt(self.stiffness[extensible] / self.mass[extensible]).min()
        return 4.0 * float(self.node_s[-1]) / float(speed)

    @property
    def point_mass(self) -> np.ndarray:
        """Mass plus added mass of the point loads at each node, kg, shape (n + 1,)."""
        mass = np.zeros(self.nodes)
        for load in self.loads:
            mass[load.node] += load.mass + load.added_mass
        return mass

    def sections_slices(self):
        """``(section, slice of elements)`` for each section with a drag law."""
        for section in self.line.sections:
            if section.drag is None:
                continue
            elements = np.flatnonzero(self.section == section.index)
            if elements.size:
                yield section, slice(int(elements[0]), int(elements[-1]) + 1)


def _node_arc_lengths(line: Line, elements: int) -> np.ndarray:
    total = line.length
    edges = np.concatenate([[0.0], line.breaks, [total]])
    pieces = np.diff(edges)
    counts = np.maximum(1, np.rint(elements * pieces / total).astype(int))
    starts = np.repeat(edges[:-1], counts)
    steps = np.repeat(pieces / counts, counts)
    within = np.concatenate([np.arange(m) for m in counts])
    return np.concatenate([starts + within * steps, [total]])


def _node_at(node_s: np.ndarray, s: float) -> int:
    return int(np.argmin(np.abs(node_s - s)))


def _node_loads(line: Line, node_s: np.ndarray) -> tuple[NodeLoad, ...]:
    loads = [
        NodeLoad(
            node=_node_at(node_s, attachment.at),
            mass=attachment.mass,
            added_mass=attachment.added_mass,
            attachment=attachment,
            body=attachment.body,
        )
        for attachment in line.attachments
    ]
    body = line.end_body
    if body is not None:
        node = len(node_s) - 1 if line.configuration is Configuration.TETHERED else 0
        mass = body.weight_in_air(line.gravity) / line.gravity
        loads.append(NodeLoad(node=node, mass=mass, added_mass=body.added_mass or 0.0, body=body))
    return tuple(loads)


def _joints(line: Line, node_s: np.ndarray) -> tuple[Joint, ...]:
    joints = [
        Joint(_node_at(node_s, s), float(s), "joint", f"joint {i}-{i + 1}")
        for i, s in enumerate(line.joints)
    ]
    joints += [Joint(_node_at(node_s, a.at), a.at, a.kind, a.name) for a in line.attachments]
    return tuple(sorted(joints, key=lambda joint: (joint.s, joint.kind != "joint")))
