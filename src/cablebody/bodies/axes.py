r"""The body's axes in equilibrium, and the conversion of derivatives between them.

Three frames, all with components in cablebody's fixed frame (x along the stream, y, z
up; docs/theory/stability.md section 1):

* DeLaurier's *reference* frame ``e1, e2, e3`` (CR-2021 Fig. 5): ``e1`` along the
  relative stream (``sign(W) x``), ``e3`` up, ``e2 = e3 x e1``;
* the *wind* (stability) axes of aircraft practice: ``x_w = -e1`` (into the wind),
  ``y_w = e2``, ``z_w = -e3`` (down);
* DeLaurier's *body* axes ``n1`` (from the attachment point through the mass centre, at
  ``axis_angle`` from +x), ``n2 = e2``, ``n3 = n1 x n2``.

In ``e`` components ``n1 = (cos theta0, 0, -sin theta0)``, ``n3 = (sin theta0, 0,
cos theta0)`` (CR-2021 eqs 2.9-2.11 at zero roll and yaw), so the matrix taking
wind-axis components to body-axis components is

.. math::
    R = \begin{pmatrix} -\cos\theta_0 & 0 & \sin\theta_0 \\ 0 & 1 & 0 \\
        -\sin\theta_0 & 0 & -\cos\theta_0 \end{pmatrix},

and a derivative of a force (or moment) component with respect to a velocity (or rate)
component converts as the tensor ``R D R^T``. For example
``C_X_u = C_x_u cos^2 + C_z_w sin^2 - (C_x_w + C_z_u) sin cos``, the one formula of the
CR-2021 Appendix that the scan kept whole.
"""

from __future__ import annotations

import math

import numpy as np

from .derivatives import (
    LATERAL_FORCES,
    LATERAL_VARIABLES,
    LONGITUDINAL_FORCES,
    LONGITUDINAL_VARIABLES,
    StabilityDerivatives,
    derivative_name,
)
from .rigid import RigidBody

__all__ = [
    "body_frame",
    "delaurier_theta0",
    "frame",
    "inertia_tensor",
    "reference_frame",
    "wind_frame",
    "wind_to_body",
    "wind_to_body_rotation",
]


def _sign(stream: float) -> float:
    return -1.0 if stream < 0 else 1.0


def reference_frame(stream: float) -> np.ndarray:
    """DeLaurier's ``e1, e2, e3`` as the columns of a 3 x 3 matrix (fixed components).

    Parameters
    ----------
    stream : float
        Relative stream ``W`` at the body along +x, m/s (its sign sets ``e1``).
    """
    s = _sign(stream)
    return np.array([[s, 0.0, 0.0], [0.0, s, 0.0], [0.0, 0.0, 1.0]])


def wind_frame(stream: float) -> np.ndarray:
    """The wind axes ``x_w, y_w, z_w`` as columns (fixed components)."""
    e = reference_frame(stream)
    return np.column_stack([-e[:, 0], e[:, 1], -e[:, 2]])


def body_frame(stream: float, axis_angle: float) -> np.ndarray:
    """DeLaurier's body axes ``n1, n2, n3`` as columns (fixed components)."""
    n1 = np.array([math.cos(axis_angle), 0.0, math.sin(axis_angle)])
    n2 = reference_frame(stream)[:, 1]
    return np.column_stack([n1, n2, np.cross(n1, n2)])


def frame(body: RigidBody, stream: float) -> np.ndarray:
    """The axes of ``body.inertia`` and ``body.derivatives`` as columns (fixed components)."""
    if body.axes == "wind":
        return wind_frame(stream)
    return body_frame(stream, body.axis_angle)


def delaurier_theta0(stream: float, axis_angle: float) -> float:
    """DeLaurier's equilibrium pitch ``theta_0`` of the body axes, rad (CR-2021 eq. 2.19)."""
    return math.atan2(-math.sin(axis_angle), _sign(stream) * math.cos(axis_angle))


def wind_to_body_rotation(theta0: float) -> np.ndarray:
    """``R``: wind-axis components -> body-axis components (module docstring)."""
    c, s = math.cos(theta0), math.sin(theta0)
    return np.array([[-c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, -c]])


def inertia_tensor(body: RigidBody) -> np.ndarray:
    """The inertia tensor about the mass centre in ``body.axes``, kg m^2 (3 x 3)."""
    i = body.inertia
    return np.array([[i.xx, 0.0, -i.xz], [0.0, i.yy, 0.0], [-i.xz, 0.0, i.zz]])


# Index of each variable among the velocity (u, v, w) or rate (p, q, r) components, and of
# each force among (X, Y, Z) / moment among (l, m, n).
_VARIABLE = {"u": 0, "alpha": 2, "q": 1, "beta": 1, "p": 0, "r": 2}
_OUTPUT = {"X": 0, "Y": 1, "Z": 2, "l": 0, "m": 1, "n": 2}


def derivative_tensors(derivatives: StabilityDerivatives) -> dict[str, np.ndarray]:
    """The derivatives as 3 x 3 tensors (rows: output component; columns: variable).

    Keys ``"F_v", "F_w", "M_v", "M_w"`` (force / moment with respect to velocity / rate)
    and the same with ``"dot"`` appended for the rates of change. Nondimensional, in the
    derivatives' own axes.
    """
    out = {key: np.zeros((3, 3)) for key in ("F_v", "F_w", "M_v", "M_w")}
    out.update({f"{key}dot": np.zeros((3, 3)) for key in ("F_v", "F_w", "M_v", "M_w")})
    for name, key, row, column in _tensor_slots():
        out[key][row, column] = getattr(derivatives, name)
    return out


def _tensor_slots():
    """Each derivative's place in the tensors: ``(name, key, row, column)``."""
    for forces, variables in (
        (LONGITUDINAL_FORCES, LONGITUDINAL_VARIABLES),
        (LATERAL_FORCES, LATERAL_VARIABLES),
    ):
        for force in forces:
            kind = "F" if force in ("X", "Y", "Z") else "M"
            for variable in variables:
                base = variable.removesuffix("dot")
                rate = "_w" if base in ("p", "q", "r") else "_v"
                key = kind + rate + ("dot" if variable.endswith("dot") else "")
                yield derivative_name(force, variable), key, _OUTPUT[force], _VARIABLE[base]


def from_tensors(tensors: dict[str, np.ndarray]) -> StabilityDerivatives:
    """The inverse of :func:`derivative_tensors` (cross terms must vanish)."""
    values = {name: float(tensors[key][row, column]) for name, key, row, column in _tensor_slots()}
    return StabilityDerivatives(**values)


def wind_to_body(derivatives: StabilityDerivatives, theta0: float) -> StabilityDerivatives:
    """Wind-axis derivatives as DeLaurier's body-axis derivatives (CR-2021 Appendix).

    Parameters
    ----------
    derivatives : StabilityDerivatives
        In wind (stability) axes.
    theta0 : float
        DeLaurier's equilibrium pitch of the body axes, rad (:func:`delaurier_theta0`).

    Notes
    -----
    Both sets must use the same reference lengths: the rotation is about y, so it mixes
    X with Z, u with w, l with n and p with r, each pair on one length.
    """
    rotation = wind_to_body_rotation(theta0)
    tensors = derivative_tensors(derivatives)
    return from_tensors({key: rotation @ value @ rotation.T for key, value in tensors.items()})
