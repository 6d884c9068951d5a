"""Roots seeded by a discretised eigenproblem, verified by the argument principle.

The eigenvalues of a discretised form of the same linear system
(:mod:`cablebody.stability.discretised`, given by the problem as ``seeds``) are close to
the roots; Newton's method on the exact ``F`` polishes them. Completeness is not taken on
trust: the argument principle counts the roots inside the region's contour, and if the
polished seeds fall short of the count (a spurious or missing eigenvalue), the region is
searched by subdivision by the finder's fallback, an
:class:`~cablebody.stability.roots.argument.ArgumentPrinciple`.
"""

from __future__ import annotations

import numpy as np

from .argument import ArgumentPrinciple
from .base import SEARCH_MARGIN, LogFunction, Region, Root, RootFinder, newton, residual
from .contour import Unresolved, closed, group, winding

__all__ = ["EigenSeeded"]


class EigenSeeded(RootFinder):
    """Eigenvalue seeds polished by Newton, the count checked on the region's contour.

    Parameters
    ----------
    tolerance, margin
        See :class:`RootFinder`.
    fallback : ArgumentPrinciple, optional
        Counts the roots on the contour (its sampler) and searches the region when the
        seeds fall short or are not given (default: one with the same tolerance and
        margin).
    """

    name = "eigen"
    needs_seeds = True

    def __init__(
        self,
        tolerance: float = 1e-12,
        margin: float = SEARCH_MARGIN,
        fallback: ArgumentPrinciple | None = None,
    ):
        super().__init__(tolerance, margin)
        self.fallback = ArgumentPrinciple(tolerance, margin) if fallback is None else fallback

    def _search(self, function: LogFunction, region: Region, seeds):
        if seeds is None:
            return self.fallback.roots_inside(function, region)
        seeds = np.asarray(seeds, complex)
        seeds = seeds[region.contains(seeds)]
        try:
            sides = self.fallback.sampler.sides(function, region, region.size)
        except Unresolved:  # a root on the contour: the fallback moves it
            return self._searched(function, region, "a root lies on the region's contour")
        total = winding(closed(sides)[1])
        polished, converged = newton(
            function, seeds, np.ones(len(seeds)), region.size, self.tolerance
        )
        keep = converged & region.contains(polished, 1e-9 * region.size)
        values = polished[keep]
        groups = group(values, 1e-9 * region.size)
        distinct = np.array([values[g].mean() for g in groups], complex)
        if len(distinct) == total:
            res = residual(function, distinct, 1e-4 * region.size)
            roots = [Root(complex(z), 1, float(r)) for z, r in zip(distinct, res, strict=True)]
            return roots, total, True, []
        return self._searched(
            function,
            region,
            f"the eigenvalue seeds gave {len(distinct)} of the {total} roots counted",
        )

    def _searched(self, function: LogFunction, region: Region, why: str):
        roots, count, complete, messages = self.fallback.roots_inside(function, region)
        return roots, count, complete, [f"{why}; the region was searched by subdivision", *messages]
