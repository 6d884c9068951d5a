"""The kernels the exponential transfers share: ``expm`` of a stack in pieces, and QR.

:class:`~cablebody.linear.transfer.segments.SegmentTransfer` and
:class:`~cablebody.linear.transfer.magnus.MagnusTransfer` both carry the basis across a
step by ``expm`` of an exponent (``A h`` of a segment, the Magnus ``Omega`` of a step),
cut into pieces so that no piece lets one solution outgrow another too far, with a QR
after every piece. The names are public to the package, not to the user.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import expm

__all__ = ["advance", "expm_pieces", "expm_pieces_2x2", "expm_pieces_general", "thin_qr"]

#: Largest spread of the real parts of a transfer exponent's eigenvalues over one piece:
#: beyond it the fastest-growing solution would swamp the others (e^8 ~ 3000).
_MAX_GROWTH_SPREAD = 8.0

#: Largest condition number of the eigenvectors for which ``expm`` is taken from the
#: eigen-decomposition, whose error grows as ``cond * eps`` (2e-10 at 1e6); above it (a
#: nearly defective exponent, e.g. at ``lambda = 0``) the slower but backward-stable
#: :func:`scipy.linalg.expm` is used.
_MAX_EIGENVECTOR_CONDITION = 1e6


def expm_pieces(exponents: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``expm(M / p)`` and ``p`` (see :func:`expm_pieces_general`); closed form for 2 x 2."""
    if exponents.shape[-1] == 2:
        return expm_pieces_2x2(exponents)
    return expm_pieces_general(exponents)


def expm_pieces_2x2(exponents: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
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
        # sinh(d)/d = 1 + d^2/6 + d^4/120: the series' next term is below 1e-17 here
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


def expm_pieces_general(exponents: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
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
    poor = (
        ~np.isfinite(cond)
        | (cond > _MAX_EIGENVECTOR_CONDITION)
        | ~np.all(np.isfinite(out), axis=(-2, -1))
    )
    if np.any(poor):
        out[poor] = expm(parts[poor])
    return out, pieces.astype(int)


def advance(transfer: np.ndarray, pieces: int, basis: np.ndarray):
    """Apply a piece transfer ``pieces`` times with QR after each; the R product."""
    product = None
    for _ in range(pieces):
        basis, r = thin_qr(transfer @ basis)
        product = r if product is None else r @ product
    return basis, product


def thin_qr(a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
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
