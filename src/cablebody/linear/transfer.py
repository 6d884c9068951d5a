r"""Transfer of the linearised cable's state along its length, and its end response.

Two ways to go from one end to the other (docs/theory/linear_cable.md, section 5):

* **segments** (DeLaurier TN 68): constant coefficients per segment, so the transfer over
  a segment of length ``h`` is exactly ``expm(A h)``; evaluated for all growth rates at
  once, in closed form for the 2 x 2 lateral state and by eigen-decomposition in the
  plane, with :func:`scipy.linalg.expm` wherever the eigenvectors are ill-conditioned (a
  defective matrix, e.g. at ``lambda = 0``);
* **ode**: the variable-coefficient ODE ``y' = A(s, lambda) y`` integrated along the dense
  equilibrium by :func:`scipy.integrate.solve_ivp` (DOP853, complex states, all growth
  rates in one system) to a tolerance.

Either way only the solutions that vanish in displacement at the *fixed* end are carried
(two in the plane, one out of it), and they are re-orthonormalised (QR) at every station,
so that exponentially growing and decaying parts do not swamp one another: the end
response depends only on the subspace they span. The R factors are kept, so that the
state along the cable for a given end displacement is recovered by back-substitution.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import expm

from .coefficients import (
    CableConstants,
    Equilibrium,
    Stations,
    in_plane_matrices,
    lateral_matrices,
    stations_at,
)
from .errors import LinearisationError

__all__ = ["EndResponse", "ode_response", "segment_response"]

PLANES = ("in-plane", "lateral")
ENDS = ("top", "bottom")


@dataclass(frozen=True)
class EndResponse:
    """The cable's response at one end, the other end held fixed, at ``m`` growth rates.

    Attributes
    ----------
    growth_rate : ndarray, shape (m,), complex, 1/s
        ``lambda`` (``i omega`` for a frequency response).
    at : {"top", "bottom"}
        The end that moves.
    plane : {"in-plane", "lateral"}
    displacement, force : ndarray, shape (m, k, k), complex
        ``k = 2`` in the plane (global ``x, z``), 1 out of it (``y``). Column ``j`` of the
        two is one admissible pair: an end displacement (m) and the force that the cable
        then applies to whatever holds that end (N). Any end motion is a combination of
        the columns. This form stays regular where the impedance does not exist (a
        straight inextensible cable cannot be moved along itself).
    arc_length : ndarray, shape (p,), m
        The stations at which :meth:`states` reports the state, from the bottom.
    scale : ndarray, shape (k_state,)
        Internal scaling of the state (state = scale * scaled state).
    bases : ndarray, shape (p, m, k_state, k), complex
        At each of ``arc_length``, an orthonormal basis of the scaled states the fixed end
        admits, carried towards the moving end.
    triangles : ndarray, shape (p, m, k, k), complex
        The re-orthonormalisation factors: the transfer of ``bases[j - 1]`` (towards the
        moving end) is ``bases[j] @ triangles[j]``. Their determinants restore the
        analytic dependence on lambda that the normalisation removes (the stability's
        characteristic function uses them); :meth:`states` walks them back.
    """

    growth_rate: np.ndarray
    at: str
    plane: str
    displacement: np.ndarray
    force: np.ndarray
    arc_length: np.ndarray
    scale: np.ndarray
    bases: np.ndarray
    triangles: np.ndarray

    @property
    def impedance(self) -> np.ndarray:
        """Force on the end's support by the cable per unit end displacement, ``(m, k, k)``.

        ``K[i, j] = dF_i / d(d_j)`` in N/m, global components (``x, z``; or ``y``).

        Raises
        ------
        LinearisationError
            Where the end cannot be moved in some direction (a singular displacement
            basis, e.g. along a straight inextensible cable): use ``displacement`` and
            ``force`` directly there.
        """
        cond = np.linalg.cond(self.displacement)
        if np.any(~np.isfinite(cond)) or np.any(cond > 1e13):
            bad = self.growth_rate[np.argmax(np.where(np.isfinite(cond), cond, np.inf))]
            raise LinearisationError(
                f"the {self.at} end cannot be moved freely at lambda = {bad:.6g} 1/s "
                "(e.g. along a straight inextensible cable): its impedance does not exist; "
                "use the displacement and force bases instead"
            )
        return self.force @ np.linalg.inv(self.displacement)

    def states(self, end_displacement) -> np.ndarray:
        """The state along the cable for a given displacement of the moving end.

        Parameters
        ----------
        end_displacement : array_like, shape (k,) or (m, k), complex, m
            Global end displacement (``x, z``; or ``y``) per growth rate.

        Returns
        -------
        ndarray, shape (m, p, k_state), complex
            At each of :attr:`arc_length`: ``(xi, eta, tau, theta)`` in the plane (m, m, N,
            rad, in the equilibrium's tangent-normal frame) or ``(zeta, sigma)`` out of it
            (m, N).
        """
        m = len(self.growth_rate)
        d = np.broadcast_to(np.asarray(end_displacement, complex), (m, self.displacement.shape[1]))
        coefficients = np.linalg.solve(self.displacement, d[..., None])[..., 0]
        p = len(self.arc_length)
        out = np.empty((m, p, self.bases.shape[2]), complex)
        # Back from the moving end: basis_raw[j] = basis[j] R[j] with basis_raw[j] the
        # transfer of basis[j - 1] (towards the moving end), so c[j - 1] = R[j]^-1 c[j].
        order = list(range(p - 1, -1, -1)) if self.at == "top" else list(range(p))
        for step, j in enumerate(order):
            if step > 0:
                triangle = self.triangles[order[step - 1]]
                coefficients = np.linalg.solve(triangle, coefficients[..., None])[..., 0]
            out[:, j, :] = np.einsum("mab,mb->ma", self.bases[j], coefficients)
        return out * self.scale


def _scales(plane: str, constants: CableConstants, tension_scale: float) -> np.ndarray:
    if plane == "in-plane":
        return np.array([constants.length, constants.length, tension_scale, 1.0])
    return np.array([constants.length, tension_scale])


def _matrices(stations, constants, plane, rotating_stream, scale):
    build = in_plane_matrices if plane == "in-plane" else lateral_matrices
    a0, a1, a2 = build(stations, constants, rotating_stream)
    # Scaled state y_hat = y / scale: A_hat = D^-1 A D with D = diag(scale).
    factor = scale[None, None, :] / scale[None, :, None]
    return a0 * factor, a1 * factor, a2 * factor


#: Largest spread of the real parts of a transfer exponent's eigenvalues over one piece:
#: beyond it the fastest-growing solution would swamp the others (e^8 ~ 3000).
_MAX_GROWTH_SPREAD = 8.0


def _expm_pieces(exponents: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``expm(M / p)`` and ``p`` (see :func:`_expm_pieces_general`); closed form for 2 x 2."""
    if exponents.shape[-1] == 2:
        return _expm_pieces_2x2(exponents)
    return _expm_pieces_general(exponents)


def _expm_pieces_2x2(exponents: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The 2 x 2 case in closed form: for ``B`` with eigenvalues ``t +- d``,
    ``expm(B) = e^t [cosh d I + (sinh d / d)(B - t I)]``, an entire function of ``d^2``
    (so exact at a defective ``B`` too, where the eigen-decomposition is not)."""
    b11, b12 = exponents[..., 0, 0], exponents[..., 0, 1]
    b21, b22 = exponents[..., 1, 0], exponents[..., 1, 1]
    mean = 0.5 * (b11 + b22)
    half = 0.5 * (b11 - b22)
    root = np.sqrt(half * half + b12 * b21)
    spread = 2.0 * np.abs(root.real)
    spread = np.where(np.isfinite(spread), spread, 0.0)
    pieces = np.maximum(np.ceil(np.max(spread, axis=0) / _MAX_GROWTH_SPREAD), 1.0)
    p = pieces[None, :]
    d = root / p
    with np.errstate(all="ignore"):
        small = np.abs(d) < 1e-4
        sinhc = np.where(small, 1.0 + d * d / 6.0, np.sinh(d) / np.where(small, 1.0, d))
        growth = np.exp(mean / p)
        cosh = np.cosh(d)
        out = np.empty(exponents.shape, complex)
        out[..., 0, 0] = growth * (cosh + sinhc * half / p)
        out[..., 1, 1] = growth * (cosh - sinhc * half / p)
        out[..., 0, 1] = growth * sinhc * b12 / p
        out[..., 1, 0] = growth * sinhc * b21 / p
    return out, pieces.astype(int)


def _expm_pieces_general(exponents: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``expm(M / p)`` for a stack ``M`` of shape ``(m, steps, k, k)``, and ``p`` per step.

    ``p`` (shape ``(steps,)``) is the number of equal pieces each step is cut into, so
    that no piece lets one solution outgrow another by more than ``e^8`` (the carried
    basis is re-orthonormalised after every piece). The exponential is by
    eigen-decomposition, and by :func:`scipy.linalg.expm` where the eigenvectors are
    ill-conditioned (a defective matrix, e.g. at ``lambda = 0``).
    """
    values, vectors = np.linalg.eig(exponents)
    spread = np.max(values.real, axis=-1) - np.min(values.real, axis=-1)
    spread = np.where(np.isfinite(spread), spread, 0.0)
    pieces = np.maximum(np.ceil(np.max(spread, axis=0) / _MAX_GROWTH_SPREAD), 1.0)
    parts = exponents / pieces[None, :, None, None]
    # expm(M / p) = V exp(w / p) V^-1 with the eigen-decomposition of M itself
    with np.errstate(all="ignore"):
        inverse = np.linalg.inv(vectors)
        cond = np.linalg.norm(vectors, axis=(-2, -1)) * np.linalg.norm(inverse, axis=(-2, -1))
        scaled = values / pieces[None, :, None]
        out = (vectors * np.exp(scaled)[..., None, :]) @ inverse
    poor = ~np.isfinite(cond) | (cond > 1e6) | ~np.all(np.isfinite(out), axis=(-2, -1))
    if np.any(poor):
        out[poor] = expm(parts[poor])
    return out, pieces.astype(int)


def _advance(transfer: np.ndarray, pieces: int, basis: np.ndarray):
    """Apply a piece transfer ``pieces`` times with QR after each; the R product."""
    product = None
    for _ in range(pieces):
        basis, r = _qr(transfer @ basis)
        product = r if product is None else r @ product
    return basis, product


def _qr(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Thin QR of a stack ``(m, n, k)`` with ``k`` = 1 or 2 (Gram-Schmidt, orthogonalised
    twice), ``R`` with a real positive diagonal; ``numpy.linalg.qr`` otherwise. Only the
    subspace and ``det R`` matter downstream, so any unitary choice of ``Q`` will do."""
    k = a.shape[-1]
    if k == 1:
        norm = np.sqrt(np.sum(a.real**2 + a.imag**2, axis=-2, keepdims=True))
        return a / norm, norm.astype(complex)
    if k != 2:
        return np.linalg.qr(a)
    first, second = a[..., 0], a[..., 1]
    r11 = np.sqrt(np.sum(first.real**2 + first.imag**2, axis=-1))
    q1 = first / r11[..., None]
    r12 = np.sum(q1.conj() * second, axis=-1)
    v = second - q1 * r12[..., None]
    again = np.sum(q1.conj() * v, axis=-1)  # the second pass restores orthogonality
    v = v - q1 * again[..., None]
    r12 = r12 + again
    r22 = np.sqrt(np.sum(v.real**2 + v.imag**2, axis=-1))
    q = np.stack([q1, v / r22[..., None]], axis=-1)
    r = np.zeros((*a.shape[:-2], 2, 2), complex)
    r[..., 0, 0], r[..., 0, 1], r[..., 1, 1] = r11, r12, r22
    return q, r


def _end_frame(equilibrium: Equilibrium, at: str) -> tuple[float, float, float]:
    result = equilibrium.result
    s_end = equilibrium.constants.length if at == "top" else 0.0
    _, z, tension, angle = result.at(s_end)[:, 0]
    return s_end, float(equilibrium.string_tension(tension, z)), float(angle)


def _finish(lam, at, plane, bases, triangles, arc_length, scale, tension, angle) -> EndResponse:
    end = bases[-1] if at == "top" else bases[0]
    physical = end * scale[None, :, None]
    sign = -1.0 if at == "top" else 1.0
    if plane == "in-plane":
        if not tension > 0:
            raise LinearisationError(
                f"the {at} end has no tension (a free end): it has no impedance"
            )
        rotation = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
        displacement = rotation @ physical[:, 0:2, :]
        force = sign * rotation @ (np.array([1.0, tension])[:, None] * physical[:, 2:4, :])
    else:
        displacement = physical[:, 0:1, :]
        force = sign * physical[:, 1:2, :]
    if not (np.all(np.isfinite(displacement)) and np.all(np.isfinite(force))):
        raise LinearisationError(
            "the transfer along the cable overflowed: use more segments (or the 'ode' method)"
        )
    return EndResponse(lam, at, plane, displacement, force, arc_length, scale, bases, triangles)


def _start_basis(plane: str, m: int) -> np.ndarray:
    k_state = 4 if plane == "in-plane" else 2
    k = k_state // 2
    basis = np.zeros((m, k_state, k), complex)
    for j in range(k):
        basis[:, k + j, j] = 1.0  # zero displacement, unit force components
    return basis


def _check(plane: str, at: str) -> None:
    if plane not in PLANES:
        raise ValueError(f"plane must be one of {PLANES}, got {plane!r}")
    if at not in ENDS:
        raise ValueError(f"at must be one of {ENDS}, got {at!r}")


def segment_response(
    lam,
    stations: Stations,
    equilibrium: Equilibrium,
    plane: str = "in-plane",
    at: str = "top",
    rotating_stream: bool = False,
) -> EndResponse:
    """End response with constant coefficients per segment (``stations.length`` > 0).

    Parameters
    ----------
    lam : array_like, shape (m,), complex, 1/s
    stations : Stations
        Segments covering the cable from the bottom up (:func:`segment_stations`).
    equilibrium : Equilibrium
    plane, at : str
    rotating_stream : bool
        Breslin's added-mass term of the turning stream (App. A, eq. A23).
    """
    _check(plane, at)
    lam = np.atleast_1d(np.asarray(lam, complex))
    c = equilibrium.constants
    _, tension, angle = _end_frame(equilibrium, at)
    scale = _scales(plane, c, float(np.max(stations.tension)))
    a0, a1, a2 = _matrices(stations, c, plane, rotating_stream, scale)
    lam_ = lam[None, :, None, None]
    lengths = stations.length[:, None, None, None]
    sign = 1.0 if at == "top" else -1.0  # propagate away from the fixed end
    exponents = sign * lengths * (a0[:, None] + lam_ * a1[:, None] + lam_**2 * a2[:, None])
    transfers, pieces = _expm_pieces(np.swapaxes(exponents, 0, 1))
    n = len(stations)
    m = lam.size
    basis = _start_basis(plane, m)
    k = basis.shape[2]
    bases = np.empty((n + 1, m, basis.shape[1], k), complex)
    triangles = np.empty((n + 1, m, k, k), complex)
    triangles[:] = np.eye(k)
    order = range(n) if at == "top" else range(n - 1, -1, -1)
    index = 0 if at == "top" else n
    bases[index] = basis
    for segment in order:
        basis, r = _advance(transfers[:, segment], pieces[segment], basis)
        index = segment + 1 if at == "top" else segment
        bases[index], triangles[index] = basis, r
    edges = np.append(stations.arc_length - 0.5 * stations.length, c.length)
    return _finish(lam, at, plane, bases, triangles, edges, scale, tension, angle)


def ode_response(
    lam,
    equilibrium: Equilibrium,
    how: str = "jacobian",
    plane: str = "in-plane",
    at: str = "top",
    rotating_stream: bool = False,
    rtol: float = 1e-8,
    points: int = 33,
) -> EndResponse:
    """End response by integrating the variable-coefficient ODE along the equilibrium.

    Parameters
    ----------
    lam : array_like, shape (m,), complex, 1/s
    equilibrium : Equilibrium
    how : {"jacobian", "breslin"}
        Drag linearisation.
    plane, at, rotating_stream
        As :func:`segment_response`.
    rtol : float
        Relative tolerance of the integration (of the orthonormalised states).
    points : int
        Stations (equally spaced, ends included) at which the states are
        re-orthonormalised and reported.
    """
    _check(plane, at)
    lam = np.atleast_1d(np.asarray(lam, complex))
    c = equilibrium.constants
    _, tension, angle = _end_frame(equilibrium, at)
    profile_tension = equilibrium.result.tension
    scale = _scales(plane, c, float(np.max(profile_tension)))
    m = lam.size
    basis = _start_basis(plane, m)
    k_state, k = basis.shape[1], basis.shape[2]
    lam_ = lam[:, None, None]

    def rhs(s, y):
        st = stations_at(equilibrium, s, how)
        a0, a1, a2 = _matrices(st, c, plane, rotating_stream, scale)
        a = a0[0] + lam_ * a1[0] + lam_**2 * a2[0]
        return (a @ y.reshape(m, k_state, k)).ravel()

    edges = np.linspace(0.0, c.length, max(int(points), 2))
    p = len(edges)
    bases = np.empty((p, m, k_state, k), complex)
    triangles = np.empty((p, m, k, k), complex)
    triangles[:] = np.eye(k)
    order = list(range(p - 1)) if at == "top" else list(range(p - 1, 0, -1))
    bases[0 if at == "top" else p - 1] = basis
    for j in order:
        start, end = (edges[j], edges[j + 1]) if at == "top" else (edges[j], edges[j - 1])
        solution = solve_ivp(
            rhs, (start, end), basis.ravel(), method="DOP853", rtol=rtol, atol=rtol * 1e-3
        )
        if solution.status != 0:
            raise LinearisationError(
                f"the integration of the linearised cable failed: {solution.message}"
            )
        raw = solution.y[:, -1].reshape(m, k_state, k)
        basis, r = np.linalg.qr(raw)
        target = j + 1 if at == "top" else j - 1
        bases[target], triangles[target] = basis, r
    return _finish(lam, at, plane, bases, triangles, edges, scale, tension, angle)
