"""Reports at the edge: the demo's markdown summary and figures as one self-contained
HTML page (:func:`cablebody.report.html.write_report`).

Standard library only; nothing below the edges imports this package.
"""

from __future__ import annotations

from .html import markdown_to_html, write_report

__all__ = ["markdown_to_html", "write_report"]
