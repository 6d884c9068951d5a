r"""Orientation of a rigid body: MoorPy's and MoorDyn's roll, pitch and yaw.

The body frame is the earth frame turned by yaw ``psi`` about z, then pitch ``theta`` about
the new y, then roll ``phi`` about the newest x (intrinsic z-y'-x''), so that
``R = R_z(psi) R_y(theta) R_x(phi)`` maps body-frame vectors to the earth frame
(MoorPy's ``helpers.rotationMatrix``). A small rotation ``delta`` (a vector, rad, in the
earth frame) of the body turns ``R`` into ``(I + [delta]_x) R``; the angles change by
``E^{-1} delta``, where the columns of :func:`angular_map` ``E`` are the earth-frame axes
of the three rotations (docs/theory/system.md section 2).
"""

from __future__ import annotations

import numpy as np

__all__ = ["angles_of", "angular_map", "cross_matrix", "rotation_matrix", "turned"]


def rotation_matrix(angles) -> np.ndarray:
    """``R = R_z(yaw) R_y(pitch) R_x(roll)`` for ``angles = (roll, pitch, yaw)``, rad
    (MoorPy's ``helpers.rotationMatrix``)."""
    roll, pitch, yaw = angles
    cr, sr, cp, sp, cy, sy = (f(a) for a in (roll, pitch, yaw) for f in (np.cos, np.sin))
    return np.array(
        [
            [cy * cp, cy * sp * sr - cr * sy, sy * sr + cy * cr * sp],
            [cp * sy, cy * cr + sy * sp * sr, cr * sy * sp - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def angles_of(matrix: np.ndarray) -> np.ndarray:
    """``(roll, pitch, yaw)`` of a rotation matrix, rad (inverse of :func:`rotation_matrix`
    for pitch within +-90 degrees)."""
    roll = np.arctan2(matrix[2, 1], matrix[2, 2])
    pitch = -np.arcsin(np.clip(matrix[2, 0], -1.0, 1.0))
    yaw = np.arctan2(matrix[1, 0], matrix[0, 0])
    return np.array([roll, pitch, yaw])


def turned(angles, delta) -> np.ndarray:
    """The angles after a further rotation by the earth-frame vector ``delta`` (rad):
    ``R -> exp([delta]_x) R`` (Rodrigues' formula)."""
    delta = np.asarray(delta, float)
    angle = float(np.linalg.norm(delta))
    turn = np.eye(3)
    if angle > 0.0:
        axis = cross_matrix(delta / angle)
        turn = turn + np.sin(angle) * axis + (1.0 - np.cos(angle)) * axis @ axis
    return angles_of(turn @ rotation_matrix(angles))


def angular_map(angles) -> np.ndarray:
    """``E``, shape (3, 3): the earth-frame rotation vector of a change of the angles,
    ``delta = E d(roll, pitch, yaw)`` (columns: the roll axis ``R_z R_y e_x``, the pitch
    axis ``R_z e_y`` and the yaw axis ``e_z``)."""
    _, pitch, yaw = angles
    cy, sy, cp, sp = np.cos(yaw), np.sin(yaw), np.cos(pitch), np.sin(pitch)
    return np.array([[cy * cp, -sy, 0.0], [sy * cp, cy, 0.0], [-sp, 0.0, 1.0]])


def cross_matrix(vector) -> np.ndarray:
    """``[v]_x``, shape (3, 3): ``[v]_x u = v x u``."""
    x, y, z = vector
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
