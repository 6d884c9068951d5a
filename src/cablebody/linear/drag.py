"""How the drag of a cable element is linearised about the equilibrium.

The perturbed fluid load on an element depends on the perturbed relative velocity
``delta v = (delta v_t, delta v_n)`` (in the plane) and ``delta v_b`` (out of it), which has
two parts (docs/theory/linear_cable.md, section 3):

* the element's own velocity, ``-lambda (xi, eta)`` and ``-lambda zeta``;
* the change of the stream it sees: its tangent turns (``theta``, out of plane the slope
  ``a``) and it moves to a depth with another current (``W'(z) delta z``).

A :class:`DragDerivatives` holds the coefficients that multiply each part, at every
station of the cable: ``velocity`` and ``flow`` 2 x 2 matrices ``d(f_t, f_n)/d(v_t, v_n)``
and the out-of-plane ``velocity_secant`` and ``flow_secant`` (``f_b / v_b``). Three ways
to fill them, by name (:data:`DRAG_LINEARISATIONS`):

``"jacobian"``
    The exact first derivatives of the case's drag law (``DragLaw.jacobian`` in the plane,
    ``DragLaw.normal_secant`` out of it), the same for both parts.
``"breslin"``
    As ``"jacobian"`` but with Breslin's assumption (B6) ``F_u = 0``: the element's own
    *tangential* velocity does not change the normal force. With Breslin's law (App. B)
    the remaining derivatives are his (B7) and (B8) exactly.
``"equivalent"``
    An amplitude-dependent equivalent linearisation (describing function) of the drag
    law: for a harmonic velocity of amplitude ``a`` along a component, the first Fourier
    coefficient of the load, ``(1 / (pi a)) int_0^{2 pi} f(v_0 + a cos t) cos t dt``. It
    tends to the Jacobian as ``a -> 0`` and to Morison's ``8/(3 pi) k a`` for a quadratic
    law with no current. The amplitudes come from the response itself (an iteration, see
    :func:`cablebody.linear.equivalent.equivalent_response`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..loads import DragLaw
from .errors import LinearInputError

__all__ = [
    "DRAG_LINEARISATIONS",
    "DragDerivatives",
    "drag_derivatives",
    "equivalent_derivatives",
]

#: The names a case may give for the linearisation of the drag.
DRAG_LINEARISATIONS = ("jacobian", "breslin", "equivalent")

#: Points of the periodic trapezoidal rule of the describing functions (spectrally accurate
#: for smooth loads; the kink of ``v |v|`` at a flow reversal costs ~1e-6 at 128 points).
_PHASES = 128


@dataclass(frozen=True)
class DragDerivatives:
    """Drag derivatives at ``n`` stations, N s/m^2.

    Attributes
    ----------
    velocity, flow : ndarray, shape (n, 2, 2)
        ``[[df_t/dv_t, df_t/dv_n], [df_n/dv_t, df_n/dv_n]]`` applied to the element's own
        velocity and to the change of the stream it sees, respectively.
    velocity_secant, flow_secant : ndarray, shape (n,)
        Out-of-plane load per unit out-of-plane relative velocity, for the two parts.
    """

    velocity: np.ndarray
    flow: np.ndarray
    velocity_secant: np.ndarray
    flow_secant: np.ndarray


def _jacobian_matrix(law: DragLaw, density, diameter, v_t, v_n) -> np.ndarray:
    jac = law.jacobian(density, diameter, v_t, v_n)
    rows = [
        [np.broadcast_to(jac.dft_dvt, v_t.shape), np.broadcast_to(jac.dft_dvn, v_t.shape)],
        [np.broadcast_to(jac.dfn_dvt, v_t.shape), np.broadcast_to(jac.dfn_dvn, v_t.shape)],
    ]
    return np.moveaxis(np.asarray(rows, float), (0, 1), (-2, -1))


def drag_derivatives(
    law: DragLaw | None, how: str, density: float, diameter: float, v_t, v_n
) -> DragDerivatives:
    """The ``"jacobian"`` or ``"breslin"`` derivatives at relative velocities ``(v_t, v_n)``.

    Parameters
    ----------
    law : DragLaw or None
        The case's drag law (None: no drag, all derivatives zero).
    how : {"jacobian", "breslin"}
    density, diameter : float
        kg/m^3, m.
    v_t, v_n : array_like, shape (n,), m/s
        Equilibrium relative velocity of the fluid on the tangent and normal.
    """
    v_t = np.atleast_1d(np.asarray(v_t, float))
    v_n = np.atleast_1d(np.asarray(v_n, float))
    n = v_t.size
    if law is None:
        zero = np.zeros((n, 2, 2))
        return DragDerivatives(zero, zero, np.zeros(n), np.zeros(n))
    if how not in ("jacobian", "breslin"):
        raise LinearInputError(f"drag linearisation {how!r}: expected 'jacobian' or 'breslin' here")
    flow = _jacobian_matrix(law, density, diameter, v_t, v_n)
    velocity = flow.copy()
    if how == "breslin":
        velocity[:, 1, 0] = 0.0  # Breslin (B6): F_u = 0
    secant = np.broadcast_to(
        np.asarray(law.normal_secant(density, diameter, v_t, v_n), float), v_t.shape
    ).copy()
    return DragDerivatives(velocity, flow, secant, secant.copy())


def equivalent_derivatives(
    law: DragLaw | None,
    density: float,
    diameter: float,
    v_t,
    v_n,
    amplitude_t,
    amplitude_n,
    amplitude_b,
) -> DragDerivatives:
    """Describing-function derivatives for harmonic relative velocities of given amplitudes.

    Parameters
    ----------
    law : DragLaw or None
    density, diameter : float
    v_t, v_n : array_like, shape (n,), m/s
        Equilibrium relative velocity.
    amplitude_t, amplitude_n, amplitude_b : array_like, shape (n,), m/s
        Amplitudes of the perturbation of the relative velocity along the tangent, the
        in-plane normal and out of the plane. Zero gives the Jacobian (the limit).

    Returns
    -------
    DragDerivatives
        The same matrix for both parts (the nonlinearity acts on the whole relative
        velocity).
    """
    v_t = np.atleast_1d(np.asarray(v_t, float))
    v_n = np.atleast_1d(np.asarray(v_n, float))
    if law is None:
        return drag_derivatives(None, "jacobian", density, diameter, v_t, v_n)
    exact = drag_derivatives(law, "jacobian", density, diameter, v_t, v_n)
    phase = 2 * np.pi * np.arange(_PHASES) / _PHASES
    cosine = np.cos(phase)[None, :]
    result = exact.flow.copy()
    for column, amplitude in enumerate((amplitude_t, amplitude_n)):
        a = np.atleast_1d(np.asarray(amplitude, float))
        use = a > 0
        if not np.any(use):
            continue
        da = a[use, None] * cosine
        vt = v_t[use, None] + (da if column == 0 else 0.0)
        vn = v_n[use, None] + (da if column == 1 else 0.0)
        f_t, f_n = law.loads(density, diameter, vt, vn)
        for row, load in enumerate((f_t, f_n)):
            load = np.broadcast_to(load, da.shape)
            result[use, row, column] = 2 * np.mean(load * cosine, axis=1) / a[use]
    secant = exact.flow_secant.copy()
    a = np.atleast_1d(np.asarray(amplitude_b, float))
    use = a > 0
    if np.any(use):
        vb = a[use, None] * cosine
        speed_normal = np.hypot(v_n[use, None], vb)
        vt = np.broadcast_to(v_t[use, None], vb.shape)
        _, f_normal = law.loads(density, diameter, vt, speed_normal)
        with np.errstate(invalid="ignore", divide="ignore"):
            f_b = np.where(speed_normal > 0, f_normal * vb / speed_normal, 0.0)
        secant[use] = 2 * np.mean(f_b * cosine, axis=1) / a[use]
    return DragDerivatives(result, result.copy(), secant, secant.copy())
