"""Rich Jupyter representations: a case or a result as one small HTML table.

Every result's ``_repr_html_`` (and the :class:`~cablebody.case.Case`'s) calls
:func:`to_html`, so a notebook cell that ends with ``cb.statics(case)`` shows a table of
the result's ``summary()`` under a title naming the result, the case and its
configuration (and, for a statics result, its lateral layback and a table of its section
joints and attachments). The table is built from the JSON-able dict that
``cablebody <analysis> --json`` prints (SI), so it never disagrees with the CLI.

Nested dicts become nested tables, lists of records (the roots of a family, the
frequencies of a response) one table with a column per key, cut to :data:`MAX_ROWS` rows.
Every piece of text, keys and values alike, is escaped with :func:`html.escape`. No CSS
file, script or image is referenced: the output is self-contained and safe to embed.
"""

from __future__ import annotations

import html
import math
from collections.abc import Mapping, Sequence
from typing import Any

__all__ = ["MAX_ROWS", "case_label", "format_value", "summary_table", "to_html"]

#: Rows shown of a list of records (a long frequency response); the rest are counted.
MAX_ROWS = 12

_STYLE = "border-collapse:collapse;margin:0.2em 0;font-size:0.9em;font-variant-numeric:tabular-nums"
_CELL = "padding:0.15em 0.6em;border:1px solid #ccc;text-align:left;vertical-align:top"


def format_value(value: Any) -> str:
    """One scalar as text: floats to 6 significant digits, ``None`` as an em dash.

    Parameters
    ----------
    value : float, int, complex, bool, str or None

    Returns
    -------
    str
        Not yet escaped.
    """
    if value is None:
        return "\u2014"
    if isinstance(value, bool):
        return str(value)
    if isinstance(value, complex):
        return f"{value.real:.6g}{value.imag:+.6g}j"
    if isinstance(value, float):
        return f"{value:.6g}" if math.isfinite(value) else str(value)
    if hasattr(value, "value") and not isinstance(value, (str, int)):  # an enum
        return str(value.value)
    return str(value)


def _is_complex_record(value: Any) -> bool:
    return isinstance(value, Mapping) and set(value) == {"real", "imag"}


def _is_scalar(value: Any) -> bool:
    return not isinstance(value, (Mapping, list, tuple)) or _is_complex_record(value)


def _cell(value: Any) -> str:
    """The HTML of one table cell's content (escaped)."""
    if _is_complex_record(value):
        return html.escape(format_value(complex(value["real"], value["imag"])))
    if isinstance(value, Mapping):
        return summary_table(value) if value else ""
    if isinstance(value, (list, tuple)):
        if all(_is_scalar(v) for v in value):
            return html.escape(", ".join(_plain(v) for v in value)) or "[]"
        if all(isinstance(v, Mapping) for v in value):
            return _records_table(value)
        return "<br>".join(_cell(v) for v in value)
    return html.escape(format_value(value))


def _plain(value: Any) -> str:
    if _is_complex_record(value):
        return format_value(complex(value["real"], value["imag"]))
    return format_value(value)


def _records_table(records: Sequence[Mapping]) -> str:
    """A list of dicts as one table, a column per key (first-seen order)."""
    columns: list[str] = []
    for record in records:
        columns.extend(k for k in record if k not in columns)
    head = "".join(f'<th style="{_CELL}">{html.escape(str(k))}</th>' for k in columns)
    rows = []
    for record in records[:MAX_ROWS]:
        cells = "".join(f'<td style="{_CELL}">{_cell(record.get(k))}</td>' for k in columns)
        rows.append(f"<tr>{cells}</tr>")
    if len(records) > MAX_ROWS:
        rows.append(
            f'<tr><td style="{_CELL}" colspan="{len(columns)}">'
            f"\u2026 and {len(records) - MAX_ROWS} more</td></tr>"
        )
    return f'<table style="{_STYLE}"><tr>{head}</tr>{"".join(rows)}</table>'


def summary_table(summary: Mapping[str, Any]) -> str:
    """A ``summary()`` dict as an HTML table of key and value (nested tables for nested
    dicts and lists of records).

    Parameters
    ----------
    summary : mapping
        JSON-able: str keys; values scalars, ``{"real", "imag"}`` records, lists or dicts.

    Returns
    -------
    str
        A ``<table>`` element, everything escaped.
    """
    rows = "".join(
        f'<tr><th style="{_CELL}">{html.escape(str(key))}</th>'
        f'<td style="{_CELL}">{_cell(value)}</td></tr>'
        for key, value in summary.items()
    )
    return f'<table style="{_STYLE}">{rows}</table>'


def case_label(case: Any) -> str:
    """The case's name (when it has one) and configuration, e.g. ``"kite (tethered)"``.

    A :class:`~cablebody.case.Case` has no name field today: a case without one is
    described by its configuration and cable (``"towed: cable 500 m"``).
    """
    configuration = format_value(case.configuration)
    name = getattr(case, "name", None)
    if name:
        return f"{name} ({configuration})"
    return f"{configuration}: cable {case.cable.length:.6g} m"


def _case_summary(case: Any) -> dict[str, Any]:
    return {
        "configuration": format_value(case.configuration),
        **case.model_dump(mode="json", exclude_none=True),
    }


def _summary(obj: Any) -> dict[str, Any]:
    """What ``cablebody <analysis> --json`` prints of a result: its ``summary()``; for a
    line's statics (a result with ``joints``), also its lateral layback and the table of
    its joints and attachments (:func:`cablebody.io.statics.statics_summary`)."""
    if hasattr(obj, "joints") and hasattr(obj, "layback_y"):
        from .statics import statics_summary

        return statics_summary(obj)
    return obj.summary() if hasattr(obj, "summary") else {}


def to_html(obj: Any, *, title: str | None = None) -> str:
    """The rich (Jupyter) representation of a case or a result.

    Parameters
    ----------
    obj : Case or a result
        A result needs ``summary()``; its ``case`` (if any) names the title, otherwise
        its ``parameter`` and ``family`` (a critical point, a root locus) do.
    title : str, optional
        Replaces the generated title.

    Returns
    -------
    str
        A ``<div>`` with a title line and the summary table; self-contained, escaped.
    """
    from ..case import Case

    kind = type(obj).__name__
    if isinstance(obj, Case):
        summary = _case_summary(obj)
        label = case_label(obj)
    else:
        summary = _summary(obj)
        case = getattr(obj, "case", None)
        if case is not None:
            label = case_label(case)
        else:
            parts = [getattr(obj, name, None) for name in ("parameter", "analysis", "family")]
            label = ", ".join(p for p in parts if isinstance(p, str) and p)
    if title is None:
        title = f"{kind}: {label}" if label else kind
    return (
        f'<div class="cablebody-repr"><p style="margin:0.2em 0"><strong>'
        f"{html.escape(title)}</strong> <small>(SI units)</small></p>"
        f"{summary_table(summary)}</div>"
    )
