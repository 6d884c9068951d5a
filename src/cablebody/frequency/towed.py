r"""A towed system's response to the towing point's motion (surge, heave and sway).

The stability analysis closes the towed body's equations ``B(lambda) q = G^T dF`` with the
cable's response at the body while the towing point is held (DeLaurier; the
characteristic function of :mod:`cablebody.stability.characteristic`). A harmonic motion
``u e^{i omega t}`` of the towing point (in the frame moving with the ship's mean
velocity, in which the equilibrium is steady) is the same system with the top no longer
held. Its solutions along the cable are spanned by two pairs (:class:`EndResponse`):

* ``c``: the towing point held, the body's end free (``at = "bottom"``): at the body the
  displacement ``D_b c`` and force ``F_b c``, at the top the force of their fixed end;
* ``d``: the body's end held, the top free (``at = "top"``): at the top ``D_t d`` and
  ``F_t d``, at the body the force of their fixed end ``F_h d`` (and no displacement).

With the body's coordinates ``q = (d_x, d_z, w_y)`` (mass centre and pitch) the
conditions are

.. math::

    B q - G^T (F_b c + F_h d) = 0, \qquad G q - D_b c = 0, \qquad D_t d = u,

seven equations in the seven unknowns, solved for ``u`` along ``x`` and along ``z``; the
lateral family (the body's sway, roll and yaw, the cable's lateral state) makes the same
system of five, solved for ``u`` along ``y``. The
transfer functions follow: the body's motion per unit top motion, the force of the cable
on the towing point, the tension perturbations at both ends. As ``omega -> 0`` the system
translates with the towing point (the stream is uniform), and its first-order departure
is that of the statics with the tow speed changed by the surge velocity
(``tests/test_frequency_towed.py``). Theory: docs/theory/frequency.md section 6.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from .._frozen import freeze_arrays
from .operators import complex_json

if TYPE_CHECKING:
    from ..case import Case
    from ..statics.result import StaticsResult
    from .sea import SeaStateResponse

__all__ = ["TowedResponse", "point_body", "towed_response", "towed_system"]


#: Units of the transfer functions (per metre of the towing point's motion).
UNITS = {
    "omega": "rad/s",
    "body_motion": "m/m (surge, heave), rad/m (pitch)",
    "top_force": "N/m (force of the cable on the towing point)",
    "top_tension": "N/m",
    "body_tension": "N/m",
    "body_sway_per_y": "m/m",
    "body_roll_per_y": "rad/m",
    "body_yaw_per_y": "rad/m",
    "top_force_y_per_y": "N/m (y force of the cable on the towing point)",
}


@dataclass(frozen=True)
class TowedResponse:
    """Transfer functions of a towed system from the towing point's motion.

    Columns are the top motion: surge (x) and heave (z), per metre of displacement.

    Attributes
    ----------
    case : Case
    equilibrium : StaticsResult
    omega : ndarray, shape (n,), rad/s
    body_motion : ndarray, shape (n, 3, 2), complex
        The body's mass-centre surge and heave (m/m) and pitch (rad/m).
    top_force : ndarray, shape (n, 2, 2), complex, N/m
        The force of the cable on the towing point (x, z).
    top_tension, body_tension : ndarray, shape (n, 2), complex, N/m
        The tension perturbation at the towing point and at the body.
    lateral_motion : ndarray, shape (n, 3), complex
        The body's sway (m/m), roll and yaw (rad/m) per metre of the towing point's sway
        (y); the tensions do not change with it to first order.
    top_force_y : ndarray, shape (n,), complex, N/m
        The y force of the cable on the towing point per metre of its sway.
    sea : SeaStateResponse or None
        With ``[waves]`` and the ship's ``[rao]``: the responses in that sea.
    """

    case: Case
    equilibrium: StaticsResult
    omega: np.ndarray
    body_motion: np.ndarray
    top_force: np.ndarray
    top_tension: np.ndarray
    body_tension: np.ndarray
    lateral_motion: np.ndarray | None = None
    top_force_y: np.ndarray | None = None
    sea: SeaStateResponse | None = None

    def __post_init__(self):
        freeze_arrays(self)

    def summary(self) -> dict[str, Any]:
        """The JSON of ``cablebody frequency --json`` for a towed case: per frequency the
        transfer functions per metre of the towing point's surge (``_per_x``) and heave
        (``_per_z``), complex as ``{"real", "imag"}``."""
        entries = []
        for i, omega in enumerate(self.omega):
            entry: dict[str, Any] = {"omega": float(omega)}
            for j, motion in enumerate(("x", "z")):
                for k, name in enumerate(("surge", "heave", "pitch")):
                    entry[f"body_{name}_per_{motion}"] = complex_json(self.body_motion[i, k, j])
                entry[f"top_tension_per_{motion}"] = complex_json(self.top_tension[i, j])
                entry[f"body_tension_per_{motion}"] = complex_json(self.body_tension[i, j])
            if self.lateral_motion is not None:
                for k, name in enumerate(("sway", "roll", "yaw")):
                    entry[f"body_{name}_per_y"] = complex_json(self.lateral_motion[i, k])
                entry["top_force_y_per_y"] = complex_json(self.top_force_y[i])
            entries.append(entry)
        out: dict[str, Any] = {"configuration": "towed", "units": UNITS, "frequencies": entries}
        if self.sea is not None:
            out["sea_state"] = self.sea.summary()
        return out

    def _repr_html_(self) -> str:
        from ..io.html import to_html

        return to_html(self)

    def to_dataset(self):
        """An :class:`xarray.Dataset` over ``omega`` and ``motion`` (x, z), complex, with
        the responses to the towing point's sway (``*_per_y``) over ``omega``."""
        import xarray as xr

        motion = ["x", "z"]
        dataset = xr.Dataset(
            {
                "body_surge": (("omega", "motion"), self.body_motion[:, 0]),
                "body_heave": (("omega", "motion"), self.body_motion[:, 1]),
                "body_pitch": (("omega", "motion"), self.body_motion[:, 2]),
                "top_force_x": (("omega", "motion"), self.top_force[:, 0]),
                "top_force_z": (("omega", "motion"), self.top_force[:, 1]),
                "top_tension": (("omega", "motion"), self.top_tension),
                "body_tension": (("omega", "motion"), self.body_tension),
            },
            coords={"omega": self.omega, "motion": motion},
            attrs={"title": "cablebody towed frequency response", "units": str(UNITS)},
        )
        if self.lateral_motion is not None:
            for k, name in enumerate(("sway", "roll", "yaw")):
                dataset[f"body_{name}_per_y"] = ("omega", self.lateral_motion[:, k])
            dataset["top_force_y_per_y"] = ("omega", self.top_force_y)
        return dataset

    def plot(self, ax=None):
        """Amplitudes against frequency: the body's heave and the top tension per metre
        of the towing point's surge and heave. Returns the Axes."""
        from ..plotting._axes import single_axes

        ax = single_axes(ax)
        for j, motion in enumerate(("surge", "heave")):
            label = f"body heave / {motion}"
            ax.semilogy(self.omega, np.abs(self.body_motion[:, 1, j]), label=label)
        ax.set_xlabel("omega (rad/s)")
        ax.set_ylabel("m/m")
        ax.legend()
        return ax


def _rotation(angle: float) -> np.ndarray:
    return np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])


def _fixed_end_force(response, transfer, coefficients, end: str) -> np.ndarray:
    """The force (global, N) at the *fixed* end of ``response`` for each unit coefficient,
    with the sign convention of an end response there (force on that end's support): the
    ``(x, z)`` force in the plane, the ``y`` force out of it."""
    tension, angle = transfer.end_frame(end)
    index = 0 if end == "bottom" else -1
    sign = 1.0 if end == "bottom" else -1.0
    k = coefficients.shape[-1]
    out = np.empty((len(response.growth_rate), k, k), complex)
    for j in range(k):
        state = response.states_of(coefficients[:, :, j])[:, index, :]  # physical
        if response.plane == "lateral":
            out[:, :, j] = sign * state[:, 1:2]
            continue
        local = np.stack([state[:, 2], tension * state[:, 3]], axis=-1)
        out[:, :, j] = sign * local @ _rotation(angle).T
    return out


def towed_system(problem, transfer, lam: np.ndarray, family: str = "longitudinal"):
    """The matrix of the forced towed system at growth rates ``lam`` (unknowns ``q, c, d``;
    rows: the body, the attachment, the top), and the end responses it is made of: 7 x 7
    for the ``"longitudinal"`` family (surge, heave, pitch; the cable in its plane), 5 x 5
    for the ``"lateral"`` one (sway, roll, yaw; the cable across it). With the top held
    (``u = 0``) it is singular exactly at that family's stability roots."""
    plane = "in-plane" if family == "longitudinal" else "lateral"
    body = problem.body.family(family)
    at_body = transfer.end_response(lam, at="bottom", plane=plane)  # top held
    at_top = transfer.end_response(lam, at="top", plane=plane)  # body end held
    m, k = lam.size, 2 if plane == "in-plane" else 1
    unit = np.broadcast_to(np.eye(k, dtype=complex), (m, k, k))
    held_body_force = _fixed_end_force(at_top, transfer, unit, "bottom")  # F_h
    held_top_force = _fixed_end_force(at_body, transfer, unit, "top")
    b, g = body.matrix(lam), body.attachment  # (m, 3, 3), (k, 3)
    c, d = slice(3, 3 + k), slice(3 + k, 3 + 2 * k)
    system = np.zeros((m, 3 + 2 * k, 3 + 2 * k), complex)
    system[:, :3, :3] = b
    system[:, :3, c] = -np.einsum("ji,mjk->mik", g, at_body.force)
    system[:, :3, d] = -np.einsum("ji,mjk->mik", g, held_body_force)
    system[:, c, :3] = g
    system[:, c, c] = -at_body.displacement
    system[:, d, d] = at_top.displacement
    return system, (at_body, at_top, held_body_force, held_top_force)


def _solve(system: np.ndarray, k: int) -> np.ndarray:
    """The forced system's solution for a unit top motion along each of its ``k``
    directions, shape (m, 3 + 2k, k); rows scaled (the body's are forces, the others
    displacements)."""
    m, size = system.shape[0], system.shape[1]
    rhs = np.zeros((m, size, k), complex)
    rhs[:, size - k :, :] = np.eye(k)
    scale = 1.0 / np.maximum(np.abs(system).max(axis=2, keepdims=True), 1e-300)
    return np.linalg.solve(system * scale, rhs * scale)


def point_body(result: StaticsResult):
    r"""The linearised equations of a towed body without rigid-body data: a point at the
    cable's end with its mass and added mass, and its fluid force linearised about the
    relative stream (a :class:`~cablebody.stability.body.BodyEquations` whose rotations
    are held at zero).

    The force is the time domain's law (:func:`cablebody.transient.lumped.loads.body_force`):
    the body's drag ``D(|U|)`` along the relative velocity ``U`` and its lift, buoyancy and
    weight ``V(|U|)`` vertical, at the speed ``|U|`` (:meth:`Body.force`). With ``U = W -
    d'``, ``dF = -J lambda q`` where

    .. math::

        J = \frac{\partial F}{\partial U} = D' e e^T + \frac{D}{|U|}(I - e e^T) + V' \hat z e^T ,

    ``e`` the stream's direction, ``D'`` and ``V'`` by central differences in speed (1e-6 of
    it). So ``(M lambda^2 + J lambda) q = dF_cable``, ``M`` the mass plus the added mass.

    Raises
    ------
    StabilityInputError
        Without a body, a body without mass, or a body at rest in the fluid.
    """
    import math

    from ..stability.body import BodyEquations, body_end
    from ..stability.errors import StabilityInputError

    line = result.line
    end = body_end(result)
    body = line.end_body
    if body is None:
        raise StabilityInputError("a towed frequency response needs the [body] at the end")
    density, gravity = line.density, line.gravity
    mass = body.weight_in_air(gravity) / gravity
    if not mass > 0:
        raise StabilityInputError("body: the towed frequency response needs its mass")
    s_end = line.length if end == "top" else 0.0
    _, z_end, tension, angle = result.at(s_end)[:, 0]
    stream = float(line.stream.along_x(z_end))
    speed = abs(stream)
    if not speed > 0:
        raise StabilityInputError("body: at rest in the fluid, it has no linearised drag")
    step = 1e-6 * speed
    up, down = (np.array(body.force(density, gravity, speed + h)) for h in (step, -step))
    drag, _ = body.force(density, gravity, speed)
    d_drag, d_vertical = (up - down) / (2 * step)
    e = np.array([math.copysign(1.0, stream), 0.0, 0.0])
    jacobian = d_drag * np.outer(e, e) + drag / speed * (np.eye(3) - np.outer(e, e))
    jacobian += d_vertical * np.outer([0.0, 0.0, 1.0], e)
    added = body.added_mass or 0.0
    coefficients = np.zeros((3, 6, 6))
    coefficients[0, 3:, 3:] = np.eye(3)  # the rotations: held
    coefficients[1, :3, :3] = jacobian
    coefficients[2, :3, :3] = (mass + added) * np.eye(3)
    attachment = np.hstack([np.eye(3), np.zeros((3, 3))])
    tangent = np.array([math.cos(angle), 0.0, math.sin(angle)])
    cable_force = (-tension if end == "top" else tension) * tangent
    return BodyEquations(
        coefficients=coefficients,
        attachment_map=attachment,
        end=end,
        tension=float(tension),
        tangent=tangent,
        stream=stream,
        span=None,
        mass=mass + added,
        cable_force=cable_force,
        attachment_offset=np.zeros(3),
    )


def towed_response(case: Case, omega, equilibrium: StaticsResult | None = None) -> TowedResponse:
    """The towed system's transfer functions from the towing point's surge and heave.

    Parameters
    ----------
    case : Case
        A towed case: a ``[body]`` with rigid-body data (as the stability analysis needs)
        moves in six coordinates; one without moves as a point (:func:`point_body`). Its
        ``[stability]`` settings choose the cable's transfer.
    omega : array_like, rad/s
    equilibrium : StaticsResult, optional

    Raises
    ------
    StabilityInputError
        A line the linearised cable does not model, or a point body without mass or at
        rest in the fluid (:func:`point_body`).
    """
    from ..line import line_of
    from ..stability.problem import StabilityProblem

    omega = np.atleast_1d(np.asarray(omega, float))
    body = line_of(case).end_body
    if body is not None and body.rigid is None:  # a point body: its translations only
        from ..statics import statics

        equilibrium = equilibrium if equilibrium is not None else statics(case)
        problem = StabilityProblem(case, equilibrium, point_body(equilibrium), case.stability)
    else:
        problem = StabilityProblem.from_case(case, equilibrium)
    transfer = problem.transfer()
    system, parts = towed_system(problem, transfer, 1j * omega)
    solution = _solve(system, 2)
    at_body, at_top, held_body_force, held_top_force = parts
    q, c, d = solution[:, :3], solution[:, 3:5], solution[:, 5:7]
    top_force = held_top_force @ c + at_top.force @ d
    body_force = at_body.force @ c + held_body_force @ d
    _, top_angle = transfer.end_frame("top")
    _, bottom_angle = transfer.end_frame("bottom")
    top_tangent = np.array([np.cos(top_angle), np.sin(top_angle)])
    bottom_tangent = np.array([np.cos(bottom_angle), np.sin(bottom_angle)])
    side, (_, side_top, _, side_held_top) = towed_system(problem, transfer, 1j * omega, "lateral")
    lateral = _solve(side, 1)
    side_top_force = side_held_top @ lateral[:, 3:4] + side_top.force @ lateral[:, 4:5]
    return TowedResponse(
        case=case,
        equilibrium=problem.equilibrium,
        omega=omega,
        body_motion=q,
        top_force=top_force,
        top_tension=-np.einsum("a,mab->mb", top_tangent, top_force),
        body_tension=np.einsum("a,mab->mb", bottom_tangent, body_force),
        lateral_motion=lateral[:, :3, 0],
        top_force_y=side_top_force[:, 0, 0],
    )
