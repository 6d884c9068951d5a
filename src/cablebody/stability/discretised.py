r"""A discretised eigenproblem of the same linear system: the second, independent way.

The cable's first-order equations ``X' = A(s, lambda) X`` (``A = A0 + lambda A1 + lambda^2
A2`` from :mod:`cablebody.linear.coefficients`) are collocated on Chebyshev-Lobatto points
in each element (DeLaurier's segments with their constant coefficients, or, for the
``ode`` method, the exact coefficients at the points themselves). The elements are joined
by continuity of the state, the cable is held at its fixed end, and at the body end the
state gives the attachment point's displacement and the force on the body, which closes
the body's equations ``B(lambda) q = G^T dF_c``. Everything is a matrix polynomial of
degree 2 in ``lambda``,

    (P0 + lambda P1 + lambda^2 P2) v = 0 ,

whose finite eigenvalues (from its companion pencil, :func:`scipy.linalg.eig`) converge
spectrally to the roots of the characteristic function as the points per element grow
(tests/test_stability_methods.py). Unlike the root finders it needs no region: but it
says nothing about completeness and its high modes are spurious, so it seeds and checks
rather than replaces them.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import eig

from ..linear import in_plane_matrices, lateral_matrices
from ..linear.junctions import SAME_POINT, jump_polynomial
from .errors import StabilityInputError
from .problem import StabilityProblem

__all__ = ["chebyshev", "discretised_eigenvalues", "matrix_polynomial"]


def chebyshev(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Chebyshev-Lobatto points on [-1, 1] (ascending) and the differentiation matrix.

    Trefethen, *Spectral Methods in MATLAB* (2000), ``cheb``, with the points reordered.
    """
    if n < 1:
        raise StabilityInputError(f"Chebyshev points: n must be at least 1, got {n}")
    x = -np.cos(np.pi * np.arange(n + 1) / n)
    c = np.ones(n + 1)
    c[0] = c[-1] = 2.0
    c *= (-1.0) ** np.arange(n + 1)
    dx = x[:, None] - x[None, :]
    d = np.outer(c, 1.0 / c) / (dx + np.eye(n + 1))
    d -= np.diag(d.sum(axis=1))
    return x, d


def _elements(problem: StabilityProblem, family: str, points: int, elements: int | None):
    """Per element: its arc-length nodes and ``A0, A1, A2`` at each node (scaled state).

    The elements' edges include the line's junctions (where the top node of the element
    below takes the values just below the junction).
    """
    cable = problem.cable
    equilibrium = cable.equilibrium
    build = in_plane_matrices if family == "longitudinal" else lateral_matrices
    x, d = chebyshev(points)
    out = []
    if problem.settings.method == "segments" and elements is None:
        stations = cable.segments(problem.segments)
        a0, a1, a2 = build(stations, equilibrium.constants_at(stations.section))
        starts = stations.arc_length - 0.5 * stations.length
        for j in range(len(stations)):
            s = starts[j] + 0.5 * (x + 1.0) * stations.length[j]
            shape = (len(s), 1, 1)
            out.append((s, np.tile(a0[j], shape), np.tile(a1[j], shape), np.tile(a2[j], shape)))
    else:
        edges = np.linspace(0.0, equilibrium.length, (elements or 1) + 1)
        if equilibrium.junctions:
            edges = np.union1d(edges, [junction.at for junction in equilibrium.junctions])
        for j in range(len(edges) - 1):
            s = edges[j] + 0.5 * (x + 1.0) * (edges[j + 1] - edges[j])
            stations = cable.stations(s, below=np.arange(len(s)) == len(s) - 1)
            out.append((s, *build(stations, equilibrium.constants_at(stations.section))))
    return out, d


def matrix_polynomial(
    problem: StabilityProblem, family: str, points: int = 24, elements: int | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``P0, P1, P2`` of the collocated cable-body system of one family.

    Parameters
    ----------
    points : int
        Chebyshev intervals per element (``points + 1`` nodes).
    elements : int, optional
        For the exact-coefficient (``ode``) form: number of elements (default 1). With the
        ``segments`` method and no ``elements``, one element per DeLaurier segment.
    """
    body = problem.body.family(family)
    tension, angle = _end(problem)
    parts, d = _elements(problem, family, points, elements)
    ks = parts[0][1].shape[-1]  # state size: 4 in the plane, 2 out of it
    k = ks // 2
    length = problem.cable.length
    scale = np.array([length, length, tension, 1.0]) if ks == 4 else np.array([length, tension])
    nodes = len(parts[0][0])
    n_cable = len(parts) * nodes * ks
    size = n_cable + 3
    p = np.zeros((3, size, size))
    row = 0
    at_top = problem.body.end == "top"

    def index(element: int, node: int) -> slice:
        start = (element * nodes + node) * ks
        return slice(start, start + ks)

    # The node of each element nearest the fixed end carries the joining conditions
    # instead of the differential equation.
    joint = 0 if at_top else nodes - 1
    for j, (s, a0, a1, a2) in enumerate(parts):
        h = s[-1] - s[0]
        factor = scale[None, None, :] / scale[None, :, None]
        for i in range(nodes):
            if i == joint:
                continue
            rows = slice(row, row + ks)
            for m in range(nodes):
                p[0][rows, index(j, m)] += (2.0 / h) * d[i, m] * np.eye(ks)
            p[0][rows, index(j, i)] -= a0[i] * factor[0]
            p[1][rows, index(j, i)] -= a1[i] * factor[0]
            p[2][rows, index(j, i)] -= a2[i] * factor[0]
            row += ks
    # Continuity between neighbouring elements, or the jump across a junction
    # (cablebody.linear.junctions: y_above = (J0 + lambda J1 + lambda^2 J2) y_below).
    joining = _joining(problem, family, [part[0][-1] for part in parts[:-1]], scale)
    for j, polynomial in enumerate(joining):
        lower_end, upper_start = index(j, nodes - 1), index(j + 1, 0)
        rows = slice(row, row + ks)
        for order in range(3):
            p[order][rows, lower_end] += polynomial[order]
        p[0][rows, upper_start] -= np.eye(ks)
        row += ks
    fixed = index(0, 0) if at_top else index(len(parts) - 1, nodes - 1)
    end = index(len(parts) - 1, nodes - 1) if at_top else index(0, 0)
    # Fixed end: no displacement.
    for c in range(k):
        p[0][row, fixed.start + c] = 1.0
        row += 1
    # Attachment point displacement and force on the body from the end state.
    disp, force = _end_maps(ks, tension, angle, at_top, scale)
    g = body.attachment
    for c in range(k):
        p[0][row, n_cable : n_cable + 3] = g[c]
        p[0][row, end] -= disp[c]
        row += 1
    for c in range(3):
        for order in range(3):
            p[order][row, n_cable : n_cable + 3] = body.coefficients[order][c]
        p[0][row, end] -= g[:, c] @ force
        row += 1
    assert row == size
    return p[0], p[1], p[2]


def _joining(problem: StabilityProblem, family: str, tops, scale) -> list[np.ndarray]:
    """``J0, J1, J2`` (scaled) joining each element to the next, whose edges are ``tops``:
    the identity where the line is continuous, a junction's jump where there is one."""
    equilibrium = problem.cable.equilibrium
    plane = "in-plane" if family == "longitudinal" else "lateral"
    factor = scale[None, None, :] / scale[None, :, None]
    continuous = np.zeros((3, len(scale), len(scale)))
    continuous[0] = np.eye(len(scale))
    tolerance = SAME_POINT * equilibrium.length
    out = []
    for top in tops:
        on = [j for j in equilibrium.junctions if abs(j.at - top) <= tolerance]
        out.append(jump_polynomial(on[0], plane) * factor if on else continuous)
    return out


def _end(problem: StabilityProblem) -> tuple[float, float]:
    line = problem.cable.equilibrium.line
    at_top = problem.body.end == "top"
    s_end, section = (line.length, len(line.sections) - 1) if at_top else (0.0, 0)
    _, z, tension, angle = problem.equilibrium.at(s_end)[:, 0]
    # The tension the linear equations use at the end (as linear/'s end response does).
    tension = problem.cable.equilibrium.string_tension(tension, z, section)
    return float(tension), float(angle)


def _end_maps(ks, tension, angle, at_top, scale):
    """Rows giving the end displacement and the force on the body from the scaled state."""
    sign = -1.0 if at_top else 1.0
    if ks == 4:
        c, s = np.cos(angle), np.sin(angle)
        rotation = np.array([[c, -s], [s, c]])
        disp = np.zeros((2, 4))
        disp[:, 0:2] = rotation
        force = np.zeros((2, 4))
        force[:, 2] = sign * rotation[:, 0]
        force[:, 3] = sign * tension * rotation[:, 1]
    else:
        disp = np.array([[1.0, 0.0]])
        force = np.array([[0.0, sign]])
    return disp * scale[None, :], force * scale[None, :]


def discretised_eigenvalues(
    problem: StabilityProblem, family: str, points: int = 24, elements: int | None = None
) -> np.ndarray:
    """The finite eigenvalues of the collocated system (1/s), unsorted."""
    p0, p1, p2 = matrix_polynomial(problem, family, points, elements)
    size = p0.shape[0]
    eye, zero = np.eye(size), np.zeros((size, size))
    a = np.block([[zero, eye], [-p0, -p1]])
    b = np.block([[eye, zero], [zero, p2]])
    values = eig(a, b, right=False)
    return values[np.isfinite(values)]
