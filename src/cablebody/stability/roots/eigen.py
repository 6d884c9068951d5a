"""Roots seeded by a discretised eigenproblem, verified by the argument principle.

The eigenvalues of a discretised form of the same linear system
(:mod:`cablebody.stability.discretised`) are close to the roots; Newton's method on the
exact ``F`` polishes them. Completeness is not taken on trust: the argument principle
counts the roots inside the region's contour, and if the polished seeds fall short of the
count (a spurious or missing eigenvalue), the region is searched by subdivision as
:class:`~cablebody.stability.roots.argument.ArgumentPrinciple` does.
"""

from __future__ import annotations

import numpy as np

from .argument import ArgumentPrinciple, _closed, _group
from .base import LogFunction, Region, Root, newton, residual

__all__ = ["EigenSeeded"]


class EigenSeeded(ArgumentPrinciple):
    """Eigenvalue seeds polished by Newton, the count checked on the region's contour."""

    name = "eigen"

    #: Chebyshev intervals per segment of the discretisation that makes the seeds.
    discretisation_points = 12

    def _search(self, function: LogFunction, region: Region, seeds):
        if seeds is None:
            return super()._search(function, region, seeds)
        seeds = np.asarray(seeds, complex)
        seeds = seeds[region.contains(seeds)]
        sides = self._sides(function, region, region.size)
        total = self._winding(_closed(sides)[1])
        polished, converged = newton(
            function, seeds, np.ones(len(seeds)), region.size, self.tolerance
        )
        keep = converged & region.contains(polished, 1e-9 * region.size)
        values = polished[keep]
        groups = _group(values, 1e-9 * region.size)
        distinct = np.array([values[g].mean() for g in groups], complex)
        if len(distinct) == total:
            res = residual(function, distinct, 1e-4 * region.size)
            roots = [Root(complex(z), 1, float(r)) for z, r in zip(distinct, res, strict=True)]
            return roots, total, True, []
        roots, count, complete, messages = super()._search(function, region, None)
        messages = [
            f"the eigenvalue seeds gave {len(distinct)} of the {total} roots counted; "
            "the region was searched by subdivision",
            *messages,
        ]
        return roots, count, complete, messages
