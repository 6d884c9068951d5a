"""The one contract of the analysis verbs, written once.

Every analysis is a verb of the same form (python-control writes its pattern down the
same way and tests it; so do we, in ``tests/test_api.py``)::

    result = cb.<analysis>(case, *, equilibrium=None, **overrides)

``case``
    A :class:`~cablebody.case.Case`.
``equilibrium``
    The :class:`~cablebody.statics.StaticsResult` of ``case``, when the caller has
    already solved it (the analyses downstream of the statics: stability, frequency,
    transient). It must be the statics of the same physical case (its settings may
    differ): a statics of another case is refused (:class:`EquilibriumMismatchError`),
    never used silently.
``**overrides``
    Fields of the analysis's own settings section (``[statics]``, ``[stability]``,
    ``[frequency]``, ``[simulation]``), units allowed: ``cb.transient(case, elements=40,
    end_time="900 s")`` is ``case`` with those two ``[simulation]`` fields changed. An
    unknown name is refused with the valid ones (:class:`UnknownOptionError`, also a
    ``TypeError``, as Python refuses an unknown keyword).

and returns a frozen result with ``summary()`` (a JSON-able dict, SI), ``to_dataset()``
(an :mod:`xarray` Dataset with units) and ``plot(ax=None)`` (matplotlib objects; writes
nothing). The packages that hold the verbs are made callable here
(:func:`callable_package`), so ``cb.statics(case)`` is the verb while
``import cablebody.statics.catenary`` keeps working.
"""

from __future__ import annotations

import functools
import inspect
import sys
import types
from collections.abc import Callable, Mapping
from typing import TYPE_CHECKING, Any

from .errors import InputError

if TYPE_CHECKING:
    from .case import Case
    from .statics import StaticsResult

__all__ = [
    "ANALYSIS_SECTIONS",
    "EquilibriumMismatchError",
    "UnknownOptionError",
    "apply_overrides",
    "callable_package",
    "check_equilibrium",
]

#: The case section that holds each analysis's settings (the names of the verbs).
ANALYSIS_SECTIONS: dict[str, str] = {
    "statics": "statics",
    "stability": "stability",
    "frequency": "frequency",
    "transient": "simulation",
}

#: Sections of a case that are settings of an analysis, not the physical system.
_SETTINGS_SECTIONS = frozenset(ANALYSIS_SECTIONS.values())


class UnknownOptionError(InputError, TypeError):
    """A keyword that is not a setting of the analysis (the message lists the valid ones)."""


class EquilibriumMismatchError(InputError):
    """``equilibrium=`` is not the statics of the case given."""


def _settings_model(section: str):
    from .case import Case

    annotation = Case.model_fields[section].annotation
    # ``SimulationSettings | None``: the model is the one non-None member of the union.
    members = [a for a in getattr(annotation, "__args__", (annotation,)) if a is not type(None)]
    return members[0]


def apply_overrides(case: Case, analysis: str, overrides: Mapping[str, Any]) -> Case:
    """``case`` with fields of the analysis's settings section replaced.

    Parameters
    ----------
    case : Case
    analysis : str
        A key of :data:`ANALYSIS_SECTIONS` (``"statics"``, ``"stability"``, ...).
    overrides : mapping
        Field name -> value (units allowed, as in a case file).

    Returns
    -------
    Case
        ``case`` itself when there is nothing to override.

    Raises
    ------
    UnknownOptionError
        A name that is not a field of the section.
    CaseError
        A value the section refuses (named as in a case file, ``simulation.elements``).
    """
    if not overrides:
        return case
    from pydantic import ValidationError

    from .case import CaseError, format_validation_error

    section = ANALYSIS_SECTIONS[analysis]
    model = _settings_model(section)
    unknown = sorted(set(overrides) - set(model.model_fields))
    if unknown:
        valid = ", ".join(sorted(model.model_fields))
        raise UnknownOptionError(
            f"{analysis}: unknown option {unknown[0]!r}; the [{section}] settings are: {valid}"
        )
    current = getattr(case, section)
    base = {} if current is None else current.model_dump(exclude_none=True)
    try:
        settings = model.model_validate({**base, **overrides})
    except ValidationError as error:
        message = format_validation_error(error).replace("case: ", "", 1)
        raise CaseError(f"{analysis}: {section}.{message}") from None
    return case.model_copy(update={section: settings})


def physical_part(case: Case) -> dict:
    """The case without its analyses' settings sections: the physical system."""
    return case.model_dump(exclude=set(_SETTINGS_SECTIONS))


def check_equilibrium(case: Case, equilibrium: StaticsResult | None) -> StaticsResult | None:
    """Refuse an ``equilibrium=`` that is not the statics of ``case``.

    The physical system must be equal; the settings sections may differ (an
    equilibrium solved with ``cb.statics(case, rtol=1e-8)`` or with more output points is
    the statics of the same case, solved as its caller chose; a stability analysis of a
    solved case may change its ``[stability]`` section).

    Raises
    ------
    EquilibriumMismatchError
        Naming the first field that differs.
    """
    if equilibrium is None:
        return None
    from .statics import StaticsResult

    if not isinstance(equilibrium, StaticsResult):
        raise EquilibriumMismatchError(
            f"equilibrium: expected a StaticsResult (cb.statics(case)), "
            f"got {type(equilibrium).__name__}"
        )
    theirs = equilibrium.case
    if theirs is case:
        return equilibrium
    mine, other = physical_part(case), physical_part(theirs)
    if mine != other:
        path = _first_difference(mine, other) or "the case"
        raise EquilibriumMismatchError(
            f"equilibrium: it is the statics of another case ({path} differs); "
            "solve cb.statics(case) for this case or leave equilibrium out"
        )
    return equilibrium


def _first_difference(a: Any, b: Any, path: str = "") -> str | None:
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            found = _first_difference(a.get(key), b.get(key), f"{path}.{key}" if path else key)
            if found:
                return found
        return None
    return None if a == b else path


def callable_package(module_name: str, verb: Callable) -> None:
    """Make the package ``module_name`` callable as ``verb``.

    A function bound to the package's own name in ``cablebody`` would be replaced by the
    package the first time a submodule is imported (``import cablebody.statics.catenary``
    sets the attribute ``statics`` of ``cablebody``); a callable module is both. The
    package keeps the verb's signature and docstring, so ``help(cb.statics)`` and
    ``inspect.signature(cb.statics)`` show the verb.
    """
    module = sys.modules[module_name]

    class _VerbPackage(types.ModuleType):
        __doc__ = verb.__doc__

        @functools.wraps(verb)
        def __call__(self, *args, **kwargs):
            return verb(*args, **kwargs)

    _VerbPackage.__name__ = f"{verb.__name__}_package"
    module.__class__ = _VerbPackage
    module.__signature__ = inspect.signature(verb)
    module.__wrapped__ = verb
