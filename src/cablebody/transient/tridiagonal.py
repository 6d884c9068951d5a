"""The link tensions of the chain: a symmetric positive definite tridiagonal solve, O(n).

Each row is the inextensibility of one link (docs/theory/transient.md section 4). The
elimination runs from the free end upward, as Vaz & Patel's Appendix B recursion does: the
bottom link's equation is folded into the one above it, and so on to the towing point,
then the tensions are recovered downwards. One system is solved with LAPACK ``dptsv``; a
stack of systems (one per column, when the integrator asks for many states at once) with
the same recursion written over numpy columns.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg.lapack import dptsv

from .errors import TransientError

__all__ = ["solve_link_tensions"]


def solve_link_tensions(diagonal: np.ndarray, off_diagonal: np.ndarray, rhs: np.ndarray):
    """Solve ``K T = rhs`` for a symmetric positive definite tridiagonal ``K``.

    Parameters
    ----------
    diagonal : ndarray, shape (n, k)
        ``K[e, e]`` for each of ``k`` independent systems.
    off_diagonal : ndarray, shape (n - 1, k)
        ``K[e, e + 1] = K[e + 1, e]``.
    rhs : ndarray, shape (n, k)

    Returns
    -------
    ndarray, shape (n, k)
        The solution, one column per system.
    """
    n, k = diagonal.shape
    if n == 1:
        return rhs / diagonal
    if k == 1:
        _, _, solution, info = dptsv(diagonal[:, 0], off_diagonal[:, 0], rhs[:, 0])
        if info != 0:
            raise TransientError(
                f"the link-tension system is singular (LAPACK dptsv info {info}): "
                "check that the cable's mass per length is positive and finite"
            )
        return solution[:, None]
    # Elimination from the free end (row n - 1) upward ...
    pivot = np.empty_like(diagonal)
    reduced = np.empty_like(rhs)
    pivot[-1] = diagonal[-1]
    reduced[-1] = rhs[-1]
    for e in range(n - 2, -1, -1):
        factor = off_diagonal[e] / pivot[e + 1]
        pivot[e] = diagonal[e] - factor * off_diagonal[e]
        reduced[e] = rhs[e] - factor * reduced[e + 1]
    # ... then back-substitution from the towing point downward.
    solution = np.empty_like(rhs)
    solution[0] = reduced[0] / pivot[0]
    for e in range(1, n):
        solution[e] = (reduced[e] - off_diagonal[e - 1] * solution[e - 1]) / pivot[e]
    return solution
