"""The result of a sweep: the labelled Dataset of its points, as a value.

:func:`cablebody.sweep.sweep` returns a :class:`SweepResult`. ``result["top_tension"]``
reads a variable of the Dataset, ``result.to_dataset()`` gives a copy of the whole
Dataset (to change or write), ``result.summary()`` the sizes and the failed points, and
``result.plot()`` the natural plot (:func:`cablebody.plotting.sweep.plot_sweep`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from ..io.datasets import failures, grid_summary, read_only_dataset

if TYPE_CHECKING:
    import xarray as xr

__all__ = ["SweepResult", "failures"]


@dataclass(frozen=True, eq=False)
class SweepResult:
    """One analysis at every point of a grid (or list) of case parameters.

    Attributes
    ----------
    dataset : xarray.Dataset
        One dimension per parameter (named by its dotted path, SI coordinates) or
        ``point``; one variable per output (units in attrs), NaN where a point failed;
        ``error``: the one-line message of each failed point (``""`` elsewhere). Its
        arrays are read-only; :meth:`to_dataset` gives a copy to change.
    analysis : str
        The analysis run at each point.
    parameters : tuple of str
        The swept case paths, in the order of the dimensions.
    outputs : tuple of str
    """

    dataset: xr.Dataset
    analysis: str
    parameters: tuple[str, ...]
    outputs: tuple[str, ...]

    def __post_init__(self):
        read_only_dataset(self.dataset)

    def __getitem__(self, name: str) -> xr.DataArray:
        """A variable or coordinate of the Dataset: ``result["top_tension"]``."""
        return self.dataset[name]

    def __contains__(self, name: object) -> bool:
        return name in self.dataset

    @property
    def failed(self) -> int:
        """How many points failed."""
        return sum(failures(self.dataset).values())

    def summary(self) -> dict[str, Any]:
        """``analysis``, ``parameters``, ``outputs``, and the Dataset's ``dims``,
        ``sizes``, ``points``, ``failed`` and ``failures`` (message: count), JSON-able."""
        return {
            "analysis": self.analysis,
            "parameters": list(self.parameters),
            "outputs": list(self.outputs),
            **grid_summary(self.dataset),
        }

    def _repr_html_(self) -> str:
        """The summary as an HTML table, for Jupyter (:func:`cablebody.io.html.to_html`)."""
        from ..io.html import to_html

        return to_html(self)

    def to_dataset(self) -> xr.Dataset:
        """A (deep, writable) copy of the Dataset, e.g. for :func:`cablebody.io.write_netcdf`."""
        return self.dataset.copy(deep=True)

    def plot(self, ax=None, **kwargs):
        """The natural plot of the sweep (:func:`cablebody.plotting.sweep.plot_sweep`)."""
        from ..plotting.sweep import plot_sweep

        return plot_sweep(self.dataset, ax=ax, **kwargs)
