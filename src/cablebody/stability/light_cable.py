r"""The classical light-cable model: a rigid body on a massless cable in instantaneous
equilibrium (Glauert 1932, Bryant, Brown & Sweeting 1942; CR-2021 Introduction).

The cable is a straight, weightless, dragless line of length ``L`` from the fixed end to
the attachment point, under the equilibrium tension ``T``. Moving its end by ``d_a`` turns
it, so the cable force on the body changes by

    dF_c = -(T / l) (d_a - (t . d_a) t)        (across the cable)

with ``l = L (1 + T/EA)`` the stretched length (``L`` if inextensible), and along it the
cable is rigid (inextensible: ``t . d_a = 0``) or a spring ``EA / L``.
The body's equations then close without any cable dynamics,

    [B(lambda) + G^T K G] q = 0 ,

a matrix polynomial of degree 2 in ``lambda``: the characteristic equation is a polynomial
(degree 4 for the longitudinal family with a rigid cable, 6 for the lateral), whose roots
are all found at once as the eigenvalues of its companion pencil. It is both the cheap
first estimate and, as the cable gets light and short, the limit of DeLaurier's theory
(tests/test_stability_light_cable.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import eig, null_space

from .body import FamilyEquations
from .characteristic import ModeShape

__all__ = ["LightCableFamily"]


@dataclass(frozen=True)
class LightCableFamily:
    """One family of the light-cable model.

    Attributes
    ----------
    body : FamilyEquations
    coefficients : ndarray, shape (3, r, r)
        ``P0, P1, P2`` of the (reduced) matrix polynomial; ``r`` = 2 for the longitudinal
        family on an inextensible cable (the tangential motion removed), 3 otherwise.
    basis : ndarray, shape (3, r)
        Body coordinates ``q = basis @ r`` of the reduced coordinates.
    length : float
        Cable length ``L``, m.
    tangent : ndarray, shape (k,)
        The cable tangent in the family's attachment components (x, z; or y).
    end : {"top", "bottom"}
        The cable end that carries the body.
    """

    body: FamilyEquations
    coefficients: np.ndarray
    basis: np.ndarray
    length: float
    tangent: np.ndarray
    end: str

    @classmethod
    def build(
        cls,
        body: FamilyEquations,
        tension: float,
        length: float,
        stretched: float,
        tangent_xz: np.ndarray,
        axial_spring: float | None,
        end: str,
    ) -> LightCableFamily:
        """The model of one family.

        Parameters
        ----------
        tension : float
            Cable tension at the body, N.
        length : float
            Unstretched cable length ``L``, m.
        stretched : float
            Stretched length ``l`` at that tension, m (``L (1 + T/EA)`` for one section).
        tangent_xz : ndarray, shape (2,)
            Cable tangent (x, z) at the body.
        axial_spring : float or None
            ``dT/dl``, N/m: ``EA / L`` for one section, the series spring of several
            (None: inextensible).
        end : {"top", "bottom"}
        """
        g = body.attachment
        k = g.shape[0]
        # Across the cable the restoring force is T over the line's *stretched* length
        # l = L (1 + T/EA), the distance between its ends; along it a weightless elastic
        # line is a spring EA / L (T = EA (l - L) / L, so dT/dl = EA / L).
        if k == 2:
            t = np.asarray(tangent_xz, float)
            across = np.eye(2) - np.outer(t, t)
            stiffness = (tension / stretched) * across
            if axial_spring is not None:
                stiffness = stiffness + axial_spring * np.outer(t, t)
        else:
            t = np.zeros(1)
            stiffness = np.array([[tension / stretched]])
        p0, p1, p2 = body.coefficients
        p0 = p0 + g.T @ stiffness @ g
        if k == 2 and axial_spring is None:
            basis = null_space((t @ g)[None, :])  # rigid along the cable: t . d_a = 0
        else:
            basis = np.eye(3)
        reduced = np.stack([basis.T @ p @ basis for p in (p0, p1, p2)])
        return cls(body, reduced, basis, float(length), t, end)

    @property
    def family(self) -> str:
        return self.body.name

    def polynomial_roots(self) -> np.ndarray:
        """All roots of ``det P(lambda) = 0`` (companion pencil eigenvalues), 1/s."""
        p0, p1, p2 = self.coefficients
        r = p0.shape[0]
        eye, zero = np.eye(r), np.zeros((r, r))
        a = np.block([[zero, eye], [-p0, -p1]])
        b = np.block([[eye, zero], [zero, p2]])
        values = eig(a, b, right=False)
        return values[np.isfinite(values)]

    def all_roots(self) -> np.ndarray:
        """Every root: :meth:`polynomial_roots` (the model's characteristic equation is a
        polynomial, so no search is needed)."""
        return self.polynomial_roots()

    def log_value(self, lam) -> np.ndarray:
        """``log det P(lambda)``, shape (m,), complex (for the root finders' interface)."""
        lam = np.atleast_1d(np.asarray(lam, complex))[:, None, None]
        p0, p1, p2 = self.coefficients
        sign, logabs = np.linalg.slogdet(p0 + lam * p1 + lam * lam * p2)
        with np.errstate(divide="ignore"):
            return logabs + np.log(np.where(sign == 0, 1.0, sign))

    def mode_shape(self, lam: complex, points: int = 33) -> ModeShape:
        """Body coordinates of a root, and the straight cable between its ends."""
        p0, p1, p2 = self.coefficients
        matrix = p0 + lam * p1 + lam * lam * p2
        _, _, vh = np.linalg.svd(matrix)
        q = self.basis @ vh[-1].conj()
        attachment = self.body.attachment @ q
        size = np.max(np.abs(attachment)) or 1.0
        flat = attachment[np.argmax(np.abs(attachment))]
        phase = flat / abs(flat) if flat != 0 else 1.0
        q = q / (size * phase)
        attachment = attachment / (size * phase)
        s = np.linspace(0.0, self.length, points)
        # The straight cable: zero at the fixed end, the attachment's motion at the body.
        fraction = s / self.length if self.end == "top" else 1.0 - s / self.length
        if len(attachment) == 2:
            normal = np.array([-self.tangent[1], self.tangent[0]])
            components = np.array([attachment @ self.tangent, attachment @ normal])
        else:
            components = attachment
        cable = fraction[:, None] * components[None, :]
        return ModeShape(complex(lam), self.body.coordinates, q, s, cable)
