r"""The variable-coefficient ODE to a tolerance by a sixth-order Magnus integrator.

Over a step ``[s, s + h]`` the exact coefficients are taken at the three Gauss points
``s + h (1/2 - sqrt(15)/10, 1/2, 1/2 + sqrt(15)/10)`` and the transfer over the step is
``expm(Omega)``, with ``Omega`` the sixth-order Magnus exponent built from them and their
commutators (:func:`_magnus6`), accurate to ``O(h^7)`` per step. The steps are halved, for
each growth rate separately, until the end response of two successive grids agrees to
``rtol`` (the subspace of the carried solutions at the moving end, measured by its
orthogonal projector). Step edges are placed where the coefficients have a kink
(:func:`coefficient_kinks`: a level of a tabulated current, a sign change of a component
of the relative stream), which would otherwise cut the order down.

This is the fast way to the exact ODE for many frequencies; :func:`ode_response`
(``solve_ivp``) is the independent check.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from .coefficients import Equilibrium, stations_at
from .errors import LinearisationError
from .transfer import (
    EndResponse,
    _advance,
    _check,
    _end_frame,
    _expm_pieces,
    _finish,
    _matrices,
    _scales,
    _start_basis,
)

__all__ = ["coefficient_kinks", "magnus_response"]

_GAUSS = np.array([0.5 - np.sqrt(15) / 10, 0.5, 0.5 + np.sqrt(15) / 10])


def _commutator(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    return a @ b - b @ a


def _magnus6(h, a1, a2, a3):
    """Sixth-order Magnus exponent from the three Gauss points of a step.

    Blanes, Casas, Oteo & Ros, Phys. Rep. 470 (2009) eq. (253):
    ``alpha_1 = h A_2``, ``alpha_2 = sqrt(15) h / 3 (A_3 - A_1)``,
    ``alpha_3 = 10 h / 3 (A_3 - 2 A_2 + A_1)``, ``C_1 = [alpha_1, alpha_2]``,
    ``C_2 = -1/60 [alpha_1, 2 alpha_3 + C_1]``,
    ``Omega = alpha_1 + alpha_3 / 12 + 1/240 [-20 alpha_1 - alpha_3 + C_1, alpha_2 + C_2]``.
    """
    alpha1 = h * a2
    alpha2 = (np.sqrt(15) / 3) * h * (a3 - a1)
    alpha3 = (10 / 3) * h * (a3 - 2 * a2 + a1)
    c1 = _commutator(alpha1, alpha2)
    c2 = -_commutator(alpha1, 2 * alpha3 + c1) / 60
    return alpha1 + alpha3 / 12 + _commutator(-20 * alpha1 - alpha3 + c1, alpha2 + c2) / 240


def _crossings(values: np.ndarray, s: np.ndarray, function) -> list[float]:
    """Roots of ``function(s)`` bracketed by the sign changes of ``values`` on ``s``."""
    roots = []
    for i in np.nonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0)[0]:
        roots.append(brentq(function, s[i], s[i + 1], xtol=1e-12 * s[-1], rtol=1e-14))
    return roots


def coefficient_kinks(equilibrium: Equilibrium) -> np.ndarray:
    """Arc lengths (m) where the coefficients have a kink.

    Where the cable crosses a level of a tabulated current (its shear jumps), and where
    a component of the relative stream on the cable changes sign (``v_t = W cos phi`` or
    ``v_n = -W sin phi``: quadratic drag derivatives such as ``2 k |v_n|`` have a kink).
    """
    result = equilibrium.result
    s = np.linspace(0.0, equilibrium.constants.length, 401)
    z = result.at(s)[1]
    kinks: list[float] = []
    fluid = result.case.fluid
    if not fluid.has_uniform_current:
        for level in fluid.current.levels:
            kinks += _crossings(z - level, s, lambda x, h=level: result.at(x)[1, 0] - h)
    if result.case.cable.drag is not None:

        def components(x):
            _, z_x, _, phi_x = result.at(x)
            w = equilibrium.stream(z_x)[0]
            return w * np.cos(phi_x), w * np.sin(phi_x)

        v_t, v_n = components(s)
        kinks += _crossings(v_t, s, lambda x: components(x)[0][0])
        kinks += _crossings(v_n, s, lambda x: components(x)[1][0])
    return np.unique(np.asarray(kinks, float))


def _base_edges(equilibrium: Equilibrium, steps: int) -> np.ndarray:
    length = equilibrium.constants.length
    edges = np.union1d(np.linspace(0.0, length, steps + 1), coefficient_kinks(equilibrium))
    # drop slivers next to a kink
    keep = np.append(np.diff(edges) > 1e-9 * length, True)
    keep[-1] = True
    return edges[keep]


def _refine(edges: np.ndarray, level: int) -> np.ndarray:
    parts = 2**level
    fractions = np.arange(parts) / parts
    inner = edges[:-1, None] + np.diff(edges)[:, None] * fractions[None, :]
    return np.append(inner.ravel(), edges[-1])


def _propagate(lam, equilibrium, how, plane, at, rotating, scale, edges, coarse_every):
    """Bases at every ``coarse_every``-th edge and the R products between them."""
    c = equilibrium.constants
    h = np.diff(edges)
    nodes = edges[:-1, None] + h[:, None] * _GAUSS[None, :]
    stations = stations_at(equilibrium, nodes.ravel(), how)
    a0, a1, a2 = _matrices(stations, c, plane, rotating, scale)
    lam_ = lam[:, None, None, None]
    a = (a0[None] + lam_ * a1[None] + lam_**2 * a2[None]).reshape(
        lam.size, len(h), len(_GAUSS), *a0.shape[1:]
    )
    omega = _magnus6(h[None, :, None, None], a[:, :, 0], a[:, :, 1], a[:, :, 2])
    if at == "bottom":
        omega = -omega  # the inverse transfer of each step
    transfers, pieces = _expm_pieces(omega)  # (m, steps, k, k)
    m = lam.size
    basis = _start_basis(plane, m)
    k = basis.shape[2]
    steps = len(h)
    p = steps // coarse_every + 1
    bases = np.empty((p, m, basis.shape[1], k), complex)
    triangles = np.empty((p, m, k, k), complex)
    triangles[:] = np.eye(k)
    product = np.broadcast_to(np.eye(k, dtype=complex), (m, k, k)).copy()
    if at == "top":
        bases[0] = basis
        for step in range(steps):
            basis, r = _advance(transfers[:, step], pieces[step], basis)
            product = r @ product
            if (step + 1) % coarse_every == 0:
                j = (step + 1) // coarse_every
                bases[j], triangles[j] = basis, product
                product = np.broadcast_to(np.eye(k, dtype=complex), (m, k, k)).copy()
    else:
        bases[-1] = basis
        for step in range(steps - 1, -1, -1):
            basis, r = _advance(transfers[:, step], pieces[step], basis)
            product = r @ product
            if step % coarse_every == 0:
                j = step // coarse_every
                bases[j], triangles[j] = basis, product
                product = np.broadcast_to(np.eye(k, dtype=complex), (m, k, k)).copy()
    return bases, triangles


def _projector(basis: np.ndarray) -> np.ndarray:
    return basis @ np.conj(np.swapaxes(basis, -1, -2))


def magnus_response(
    lam,
    equilibrium: Equilibrium,
    how: str = "jacobian",
    plane: str = "in-plane",
    at: str = "top",
    rotating_stream: bool = False,
    rtol: float = 1e-8,
    steps: int = 16,
    max_level: int = 9,
) -> EndResponse:
    """End response of the exact-coefficient ODE, to ``rtol``, for many growth rates.

    Parameters
    ----------
    lam : array_like, shape (m,), complex, 1/s
    equilibrium : Equilibrium
    how : {"jacobian", "breslin"}
    plane, at, rotating_stream
        As :func:`cablebody.linear.transfer.segment_response`.
    rtol : float
        Target accuracy of the end response (agreement of successive grids).
    steps : int
        Steps of the coarsest grid; also the stations at which ``states`` are reported
        (plus the shear kinks of a tabulated current).
    max_level : int
        At most ``steps * 2**max_level`` steps.

    Raises
    ------
    LinearisationError
        If some growth rate has not converged on the finest grid.
    """
    _check(plane, at)
    lam = np.atleast_1d(np.asarray(lam, complex))
    c = equilibrium.constants
    _, tension, angle = _end_frame(equilibrium, at)
    scale = _scales(plane, c, float(np.max(equilibrium.result.tension)))
    coarse = _base_edges(equilibrium, steps)
    k_state = 4 if plane == "in-plane" else 2
    k = k_state // 2
    p = len(coarse)
    bases = np.empty((p, lam.size, k_state, k), complex)
    triangles = np.empty((p, lam.size, k, k), complex)
    todo = np.arange(lam.size)
    previous = None
    for level in range(max_level + 1):
        edges = _refine(coarse, level)
        b, t = _propagate(
            lam[todo], equilibrium, how, plane, at, rotating_stream, scale, edges, 2**level
        )
        end = b[-1] if at == "top" else b[0]
        if previous is not None:
            change = np.max(np.abs(_projector(end) - _projector(previous)), axis=(-2, -1))
            # sixth order: the finer grid is ~64 times closer than the change suggests
            # (and the projector carries round-off of ~1e-13: no finer target is met)
            done = change <= max(10.0 * rtol, 1e-12)
            bases[:, todo[done]], triangles[:, todo[done]] = b[:, done], t[:, done]
            todo, end = todo[~done], end[~done]
            if todo.size == 0:
                break
        previous = end
    else:
        worst = lam[todo[0]]
        raise LinearisationError(
            f"the linearised cable did not converge to rtol = {rtol:g} at lambda = "
            f"{worst:.6g} 1/s with {(p - 1) * 2**max_level} steps"
        )
    return _finish(lam, at, plane, bases, triangles, coarse, scale, tension, angle)
