r"""The frequency-dependent 6x6 impedance of a mooring at each of its bodies (issue 13 item 3).

Each line of the system, solved in its equilibrium (:func:`cablebody.statics` of the
system), is linearised about it (:class:`cablebody.linear.LinearCable`, its grounded part
and moving touchdown included: docs/theory/grounded.md) in the vertical plane of its ends,
where its top's force per unit top displacement is the in-plane 2x2 operator and the
lateral one (:func:`cablebody.frequency.operators.cable_operators`). Turned into the earth
frame and mapped onto the body's six coordinates through the fairlead's lever ``rho``
(``G = [I, -[rho]x]``, docs/theory/system.md section 3), with the static geometric term of
the line's constant pull under rotation, the lines add up to

.. math::

    K(\omega) = \sum_{\text{lines}} G^T K_\ell(\omega) G - [f]_\times [\rho]_\times ,
    \qquad F = -K(\omega)\,\hat x ,

the mooring's *dynamic stiffness* at the body: the force and moment the lines exert on it
per unit harmonic motion ``x(t) = Re(x_hat e^{i omega t})`` of its reference point (m and
rad, earth frame, small rotation vectors). Its real part is the stiffness less the lines'
added inertia, its imaginary part their damping:

.. math::

    K(\omega) = K(0) - \omega^2 A(\omega) + i \omega B(\omega) ,

the decomposition a radiation solver's users add to their body's (Capytaine's
``added_mass`` and ``radiation_damping``, WEC-Sim's mooring matrices). ``K(0)`` is the
static 6x6 stiffness of the system's statics (:attr:`SystemStaticsResult.stiffness`), to
which the linear operators tend as omega -> 0 (tested).

Limits: every line runs from a fixed point (an anchor) up to a body, in still water (a
line between two bodies or to a free connection point needs the two-ended operator of the
line; a current across a line's plane makes its equilibrium three-dimensional, which the
linear cable does not model): both are refused in one line. The drag is linearised as in
``cb.frequency``: ``"auto"`` (the default) is the equivalent linearisation for a fairlead
motion of ``amplitude`` in each direction (still water), ``"jacobian"`` gives no damping
in still water.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np

from .._frozen import read_only
from ..errors import InputError, NotApplicableError
from .model import DOF_NAMES
from .result import SystemStaticsResult

__all__ = ["SystemImpedance", "mooring_impedance"]

_DRAGS = ("auto", "jacobian", "breslin", "equivalent")


@dataclass(frozen=True, eq=False)
class SystemImpedance:
    """The mooring's dynamic stiffness at each body over ``omega`` (module docstring).

    Attributes
    ----------
    omega : ndarray, shape (n,), rad/s
    dynamic_stiffness : mapping of str to ndarray, shape (n, 6, 6), complex
        ``K(omega)`` of each body: ``-dF/dx`` of the lines per unit harmonic motion of the
        body's reference point (earth frame, rotations as small rotation vectors), N/m,
        N/rad, N m/m, N m/rad.
    static_stiffness : mapping of str to ndarray, shape (6, 6)
        ``K(0)``: the statics' mooring stiffness of the body.
    drag : str
        The drag linearisation used (``"jacobian"``, ``"breslin"`` or ``"equivalent"``).
    amplitude : float or None
        The fairlead motion amplitude of the equivalent linearisation, m.
    statics : SystemStaticsResult
        The equilibrium the lines are linearised about.
    """

    omega: np.ndarray
    dynamic_stiffness: MappingProxyType
    static_stiffness: MappingProxyType
    drag: str
    amplitude: float | None
    statics: SystemStaticsResult = field(repr=False)

    def __post_init__(self):
        object.__setattr__(self, "omega", read_only(np.asarray(self.omega, float)))
        for name in ("dynamic_stiffness", "static_stiffness"):
            frozen = {k: read_only(np.asarray(v)) for k, v in dict(getattr(self, name)).items()}
            object.__setattr__(self, name, MappingProxyType(frozen))

    @property
    def bodies(self) -> tuple[str, ...]:
        return tuple(self.dynamic_stiffness)

    def damping(self, body: str) -> np.ndarray:
        """``B(omega) = Im K / omega``, (n, 6, 6), N s/m ...: the lines' radiation-like
        damping at the body."""
        return self.dynamic_stiffness[body].imag / self.omega[:, None, None]

    def added_mass(self, body: str) -> np.ndarray:
        """``A(omega) = (K(0) - Re K(omega)) / omega^2``, (n, 6, 6), kg, kg m, kg m^2: the
        lines' inertia (and the change of their stiffness with frequency) at the body."""
        change = self.static_stiffness[body][None] - self.dynamic_stiffness[body].real
        return change / self.omega[:, None, None] ** 2

    def summary(self) -> dict:
        """Per body: the static stiffness, and at each frequency the diagonal of ``K``
        (real, imaginary), SI."""
        out = {"units": {"omega": "rad/s", "stiffness": "N/m, N/rad, N m/m, N m/rad"}}
        out["drag_linearisation"] = self.drag
        out["drag_amplitude"] = self.amplitude
        out["bodies"] = {
            name: {
                "static_stiffness": np.asarray(self.static_stiffness[name]).tolist(),
                "frequencies": [
                    {
                        "omega": float(w),
                        "diagonal": {
                            dof: {"real": float(k[i, i].real), "imag": float(k[i, i].imag)}
                            for i, dof in enumerate(DOF_NAMES)
                        },
                    }
                    for w, k in zip(self.omega, self.dynamic_stiffness[name], strict=True)
                ],
            }
            for name in self.bodies
        }
        return out

    def to_dataset(self):
        """An xarray Dataset over ``(body, omega, influenced_dof, radiating_dof)`` with
        Capytaine's dof names: ``mooring_added_mass``, ``mooring_damping``, the complex
        ``mooring_dynamic_stiffness`` (split into real and imaginary parts on writing:
        :func:`cablebody.io.write_netcdf`) and the static ``mooring_stiffness``."""
        from ..io.datasets import labelled_dataset, provenance_attrs
        from ..io.variables import Variable

        names = list(self.bodies)
        dofs = ["Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"]
        matrix = ("body", "omega", "influenced_dof", "radiating_dof")
        units = "SI (N/m, N/rad, N m/m, N m/rad per dof pair)"
        declared = {
            "body": Variable("", "body the mooring holds"),
            "omega": Variable("rad/s", "angular frequency"),
            "influenced_dof": Variable("", "degree of freedom the force acts on"),
            "radiating_dof": Variable("", "degree of freedom that moves"),
            "mooring_dynamic_stiffness": Variable(
                units, "K(omega) of the lines: force on the body is -K x (exp(i omega t))"
            ),
            "mooring_added_mass": Variable(
                "SI (kg, kg m, kg m^2)", "(K(0) - Re K(omega)) / omega^2 of the lines"
            ),
            "mooring_damping": Variable("SI (N s/m, ...)", "Im K(omega) / omega of the lines"),
            "mooring_stiffness": Variable(units, "static stiffness K(0) of the lines"),
        }
        data = {
            "mooring_dynamic_stiffness": (
                matrix,
                np.stack([self.dynamic_stiffness[n] for n in names]),
            ),
            "mooring_added_mass": (matrix, np.stack([self.added_mass(n) for n in names])),
            "mooring_damping": (matrix, np.stack([self.damping(n) for n in names])),
            "mooring_stiffness": (
                ("body", "influenced_dof", "radiating_dof"),
                np.stack([self.static_stiffness[n] for n in names]),
            ),
        }
        coords = {
            "body": ("body", names),
            "omega": ("omega", self.omega),
            "influenced_dof": ("influenced_dof", dofs),
            "radiating_dof": ("radiating_dof", dofs),
        }
        attrs = {
            "title": "cablebody mooring impedance",
            "drag_linearisation": self.drag,
            "conventions": (
                "exp(i omega t); earth frame, z up; motion of each body's reference point, "
                "rotations as small rotation vectors; force on the body = -K(omega) x"
            ),
            **({} if self.amplitude is None else {"drag_amplitude_m": self.amplitude}),
            **provenance_attrs(None),
        }
        return labelled_dataset(data, coords, attrs, declared=declared)

    def plot(self, ax=None, body: str | None = None, **kwargs):
        """The diagonal of ``Re K`` and of ``omega B`` against omega for one body."""
        import matplotlib.pyplot as plt

        body = self.bodies[0] if body is None else body
        if ax is None:
            _, ax = plt.subplots(figsize=(7, 4))
        k = self.dynamic_stiffness[body]
        for i, dof in enumerate(DOF_NAMES[:3]):
            (line,) = ax.plot(self.omega, k[:, i, i].real, label=f"Re K {dof}", **kwargs)
            ax.plot(
                self.omega, k[:, i, i].imag, ls="--", color=line.get_color(), label=f"Im K {dof}"
            )
        ax.set_xlabel("omega (rad/s)")
        ax.set_ylabel("mooring dynamic stiffness (N/m)")
        ax.set_title(f"mooring impedance at {body!r}")
        ax.legend(fontsize="small")
        return ax


def mooring_impedance(
    result: SystemStaticsResult,
    omega,
    drag: str = "auto",
    amplitude: float = 1.0,
    method: str = "magnus",
    segments: int = 64,
    rtol: float = 1e-8,
) -> SystemImpedance:
    """The mooring's dynamic stiffness at every body (module docstring).

    Parameters
    ----------
    result : SystemStaticsResult
        The system's equilibrium (``cb.statics(system)``).
    omega : array_like, rad/s
        Positive frequencies.
    drag : {"auto", "jacobian", "breslin", "equivalent"}
        As ``[frequency] drag``: ``"auto"`` is the equivalent linearisation in still water
        (the Jacobian for lines without a drag law).
    amplitude : float, m
        Motion amplitude of each line end for the equivalent linearisation (each
        direction).
    method, segments, rtol
        The transfer along each line (:meth:`cablebody.linear.LinearCable.end_response`).

    Raises
    ------
    InputError
        For frequencies that are not positive, an unknown ``drag`` or a bad amplitude.
    NotApplicableError
        For a system in a current, or a vertical line.
    LinearisationError
        When a line's linearisation has no answer (e.g. the bottom of a grounded line
        would move).
    """
    from ..statics.stiffness import line_stiffness
    from .forces import Layout, _points, _turn_lever
    from .newton import _condensed

    omega = np.atleast_1d(np.asarray(omega, float))
    if omega.ndim != 1 or omega.size == 0 or np.any(~(omega > 0)):
        raise InputError("omega: expected positive frequencies, rad/s")
    if drag not in _DRAGS:
        raise InputError(f"drag: expected one of {', '.join(_DRAGS)}, got {drag!r}")
    if not (math.isfinite(amplitude) and amplitude > 0):
        raise InputError(f"amplitude: expected a positive length in m, got {amplitude!r}")
    system = result.system
    if not system.fluid.is_quiescent:
        raise NotApplicableError(
            "mooring impedance: computed in still water (a current across a line's plane "
            "makes its equilibrium three-dimensional, which the linear cable does not model)"
        )
    if drag == "auto":  # as cb.frequency in still water: the Jacobian of no drag law is 0
        has_drag = any(
            section.drag is not None
            for name in result.lines
            for section in result.lines[name].line.sections
        )
        linearisation = "equivalent" if has_drag else "jacobian"
    else:
        linearisation = drag
    options = {"method": method, "segments": segments, "rtol": rtol}
    layout = Layout.of(system)
    u = _coordinates(result, layout)
    _, levers, maps = _points(system, layout, u)
    moving = {name for name, g in maps.items() if np.any(g)}
    n = layout.size
    total = np.zeros((omega.size, n, n), complex)
    geometric = np.zeros((n, n))
    for line in system.lines:
        top = result.line_tops[line.name]
        bottom = line.ends[0] if line.ends[1] == top else line.ends[1]
        ends = tuple(end for end, name in (("bottom", bottom), ("top", top)) if name in moving)
        if not ends:
            continue
        statics = result.lines[line.name]
        matrix = line_dynamic_stiffness(statics, omega, linearisation, amplitude, ends, options)
        G = np.vstack([maps[bottom], maps[top]])
        total += np.einsum("ai,nab,bj->nij", G, matrix, G)
        ends_static = line_stiffness(statics)  # the static pulls (still water)
        force_bottom, force_top = ends_static.force_bottom, ends_static.force_top
        for name, force in ((bottom, force_bottom), (top, force_top)):
            if name in levers:  # the static pull's moment as its lever turns
                _turn_lever(geometric, *levers[name], np.asarray(force, float))
    total += geometric
    for point in system.points:  # the free points' inertia
        if point.kind == "free" and point.mass > 0:
            at = layout.offsets[point.name]
            total[:, at : at + 3, at : at + 3] -= (omega**2)[:, None, None] * point.mass * np.eye(3)
    out = {}
    condensed = _condensed(layout, total)
    for body in system.bodies:
        at = layout.offsets[body.name]
        out[body.name] = condensed[:, at : at + 6, at : at + 6]
    return SystemImpedance(
        omega=omega,
        dynamic_stiffness=out,
        static_stiffness={name: np.asarray(result.stiffness[name]) for name in out},
        drag=linearisation,
        amplitude=amplitude if linearisation == "equivalent" else None,
        statics=result,
    )


def line_dynamic_stiffness(
    statics, omega, drag: str, amplitude: float, ends=("top",), options=None
) -> np.ndarray:
    """A line's dynamic stiffness on its two ends, ``(n, 6, 6)`` complex, earth frame:
    ``-d(F_bottom, F_top)/d(r_bottom, r_top)`` per unit harmonic end motion (rows and
    columns bottom x, y, z, top x, y, z; the forces the line exerts on its supports), the
    dynamic counterpart of :func:`cablebody.statics.stiffness.line_stiffness`.

    Only the columns of the ``ends`` that move are computed, and the rows of those ends
    (the others' stay zero): the line is linearised in the vertical plane of its ends
    (:class:`cablebody.linear.LinearCable`), each moving end's response with the other
    end held (:meth:`~cablebody.linear.LinearCable.end_response`) gives the force at both
    ends. With ``drag="equivalent"`` each column is linearised for its own end motion of
    ``amplitude`` m.
    """
    from ..linear.equivalent import equivalent_response

    options = dict(options or {})
    omega = np.atleast_1d(np.asarray(omega, float))
    cable, heading = _planar_cable(statics, drag)
    frames = {end: cable.equilibrium.end_frame(end) for end in ("bottom", "top")}
    local = np.zeros((omega.size, 6, 6), complex)
    rows = {"bottom": [0, 1, 2], "top": [3, 4, 5]}
    for end in ends:
        far = "bottom" if end == "top" else "top"
        for plane, components in (("in-plane", [0, 2]), ("lateral", [1])):
            k = len(components)
            for j in range(k):
                near, other = _column(
                    cable,
                    omega,
                    end,
                    plane,
                    j,
                    k,
                    drag,
                    amplitude,
                    options,
                    frames[far],
                    equivalent_response,
                )
                column = rows[end][components[j]]
                local[:, [rows[end][c] for c in components], column] = -near
                if far in ends:
                    local[:, [rows[far][c] for c in components], column] = -other
    c, s = math.cos(heading), math.sin(heading)
    turn = np.kron(np.eye(2), np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]))
    return np.einsum("ab,nbc,dc->nad", turn, local, turn)


def _column(cable, omega, end, plane, j, k, drag, amplitude, options, far_frame, equivalent):
    """The forces on the moving end's and on the other end's supports (local components,
    ``(n, k)`` each) per unit displacement of the moving end along its component ``j``."""
    unit = np.zeros(k)
    unit[j] = 1.0
    n = omega.size
    near = np.empty((n, k), complex)
    other = np.empty((n, k), complex)
    if drag == "equivalent":
        responses = []
        for w in omega:
            solved = equivalent(cable, w, amplitude * unit, plane, end, options["segments"])
            responses.append((solved.response, amplitude))
    else:
        lam = 1j * omega
        responses = [(cable.end_response(lam, at=end, plane=plane, **options), 1.0)]
    start = 0
    for response, a in responses:
        m = len(response.growth_rate)
        d = np.broadcast_to(a * unit, (m, k))
        coefficients = np.linalg.solve(response.displacement, d[..., None])[..., 0]
        near[start : start + m] = np.einsum("mab,mb->ma", response.force, coefficients) / a
        states = response.states_of(coefficients)
        state = states[:, 0] if end == "top" else states[:, -1]
        other[start : start + m] = _far_force(state, plane, far_frame, end) / a
        start += m
    return near, other


def _far_force(state, plane, frame, moving_end):
    """The force on the held end's support from the state there (the sign of
    :meth:`Transfer._finish`: the line pulls the bottom support towards it, and the top
    one)."""
    tension, angle = frame
    sign = 1.0 if moving_end == "top" else -1.0  # the held end is the bottom, or the top
    if plane == "lateral":
        return sign * state[:, 1:2]
    rotation = np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])
    return sign * (rotation @ (np.array([1.0, tension])[:, None] * state[:, 2:4].T)).T


def _coordinates(result: SystemStaticsResult, layout) -> np.ndarray:
    """The system's coordinates at its equilibrium."""
    system = result.system
    u = layout.start(system)
    for body in system.bodies:
        at = layout.offsets[body.name]
        u[at : at + 6] = result.body_positions[body.name]
    for point in system.points:
        if point.kind == "free":
            at = layout.offsets[point.name]
            u[at : at + 3] = result.point_positions[point.name]
    return u


def _cross(v) -> np.ndarray:
    from .rotation import cross_matrix

    return cross_matrix(np.asarray(v, float))


def _planar_cable(statics, drag: str):
    """The line's linearised cable in the vertical plane of its ends, and that plane's
    heading (rad from +x): the same case with the anchor at the origin of the plane and
    the fairlead at ``(span, z)``, solved again (the same line, turned)."""
    from .. import statics as solve
    from ..linear import LinearCable

    case = statics.case
    anchor = np.asarray(statics.line.bottom, float)
    top = np.asarray(statics.line.top, float)
    dx, dy = top[:2] - anchor[:2]
    span = math.hypot(dx, dy)
    if span == 0.0:
        raise NotApplicableError(
            "mooring impedance: a vertical line (fairlead above its anchor) has no plane"
        )
    planar = case.replace(
        {"ends.anchor": [0.0, float(anchor[2])], "ends.fairlead": [span, float(top[2])]}
    )
    with warnings.catch_warnings():  # the system's statics has reported this line's
        warnings.simplefilter("ignore")
        turned = solve(planar)
    cable = LinearCable.from_statics(turned, drag="jacobian" if drag == "equivalent" else drag)
    return cable, math.atan2(dy, dx)
