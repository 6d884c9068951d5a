"""Complex root finders behind one small interface, chosen by name (``ROOT_FINDERS``)."""

from .argument import ArgumentPrinciple
from .base import FoundRoots, LogFunction, Region, Root, RootFinder, newton
from .eigen import EigenSeeded

#: Name (the ``root_finder`` of the ``[stability]`` settings) to class.
ROOT_FINDERS: dict[str, type[RootFinder]] = {
    ArgumentPrinciple.name: ArgumentPrinciple,
    EigenSeeded.name: EigenSeeded,
}

__all__ = [
    "ROOT_FINDERS",
    "ArgumentPrinciple",
    "EigenSeeded",
    "FoundRoots",
    "LogFunction",
    "Region",
    "Root",
    "RootFinder",
    "newton",
]
