"""The demo report as one self-contained HTML file: ``index.html`` beside ``summary.md``.

:func:`write_report` turns the demo's markdown summary into HTML and embeds every PNG
figure of the report folder as a base64 ``data:`` URI, so the page can be mailed or
archived alone: it references no stylesheet, script, font or image outside itself, and
it has no link that leaves the page (a web address is shown as text).

The markdown is the small subset the demo writes (``commands/demo.py`` and its
sections): ``#`` headings, paragraphs, ``*``/``-`` bullet lists (continuation lines
indented), pipe tables with an alignment row, fenced code blocks, images
``![alt](figure.png)`` on their own line, and inline ``code``, ``**bold**`` and
``*italic*``. Anything else is shown as text, escaped: this is not a general markdown
renderer, and it needs no dependency beyond the standard library.
"""

from __future__ import annotations

import base64
import html
import re
from collections.abc import Iterable
from pathlib import Path

__all__ = ["markdown_to_html", "write_report"]

_STYLE = """
body { font-family: system-ui, -apple-system, "Segoe UI", sans-serif; max-width: 72em;
       margin: 2em auto; padding: 0 1em; line-height: 1.45; color: #222; }
h1, h2, h3 { line-height: 1.2; }
h2 { border-bottom: 1px solid #ddd; padding-bottom: 0.2em; margin-top: 2em; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.92em;
        font-variant-numeric: tabular-nums; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; }
th { background: #f4f4f4; }
code, pre { font-family: ui-monospace, Menlo, Consolas, monospace; background: #f6f6f6; }
pre { padding: 0.6em; overflow-x: auto; }
figure { margin: 1em 0; }
figure img { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { font-size: 0.85em; color: #555; }
"""

_IMAGE = re.compile(r"^!\[(?P<alt>[^\]]*)\]\((?P<src>[^)\s]+)\)$")
_HEADING = re.compile(r"^(?P<level>#{1,6})\s+(?P<text>.*?)\s*#*$")
_BULLET = re.compile(r"^[*-]\s+(?P<text>.*)$")
_RULE = re.compile(r"^\|?\s*:?-{3,}:?\s*(\|\s*:?-{3,}:?\s*)*\|?$")


def _inline(text: str) -> str:
    """Escape a line of text, then mark up ``code``, **bold**, *italic* and links
    (a link keeps its text and shows its target as text: the page links nowhere)."""
    pieces = re.split(r"(`[^`]+`)", text)
    out = []
    for piece in pieces:
        if len(piece) > 1 and piece.startswith("`") and piece.endswith("`"):
            out.append(f"<code>{html.escape(piece[1:-1])}</code>")
            continue
        piece = html.escape(piece, quote=False)
        piece = re.sub(r"\[([^\]]+)\]\(([^)\s]+)\)", r"\1 (\2)", piece)
        piece = re.sub(r"\*\*(.+?)\*\*", r"<strong>\1</strong>", piece)
        piece = re.sub(r"(?<![\w*])\*(?!\s)(.+?)(?<!\s)\*(?![\w*])", r"<em>\1</em>", piece)
        out.append(piece)
    return "".join(out)


def _cells(line: str) -> list[str]:
    line = line.strip()
    if line.startswith("|"):
        line = line[1:]
    if line.endswith("|"):
        line = line[:-1]
    return [cell.strip() for cell in line.split("|")]


def _table(lines: list[str]) -> str:
    header = _cells(lines[0])
    aligns = []
    for cell in _cells(lines[1]):
        right, left = cell.endswith(":"), cell.startswith(":")
        aligns.append("center" if left and right else "right" if right else "left")
    aligns += ["left"] * (len(header) - len(aligns))

    def row(cells: list[str], tag: str) -> str:
        return (
            "<tr>"
            + "".join(
                f'<{tag} style="text-align:{align}">{_inline(cell)}</{tag}>'
                for cell, align in zip(cells, aligns, strict=False)
            )
            + "</tr>"
        )

    body = "".join(row(_cells(line), "td") for line in lines[2:])
    return f"<table><thead>{row(header, 'th')}</thead><tbody>{body}</tbody></table>"


def _data_uri(path: Path) -> str:
    return "data:image/png;base64," + base64.b64encode(path.read_bytes()).decode("ascii")


def _figure(alt: str, source: str, directory: Path, embedded: set[Path]) -> str:
    path = (directory / source).resolve()
    caption = html.escape(alt or Path(source).stem)
    if path.suffix.lower() != ".png" or not path.is_file() or "://" in source:
        return f"<p><em>[figure {caption}: {html.escape(source)} not embedded]</em></p>"
    embedded.add(path)
    return (
        f'<figure><img alt="{caption}" src="{_data_uri(path)}">'
        f"<figcaption>{caption}</figcaption></figure>"
    )


def markdown_to_html(markdown: str, directory: Path, embedded: set[Path] | None = None) -> str:
    """The demo's markdown as HTML body content, its PNG images embedded.

    Parameters
    ----------
    markdown : str
        The subset described in the module docstring.
    directory : Path
        Where relative image paths are found.
    embedded : set of Path, optional
        Filled with the resolved paths of the images embedded.

    Returns
    -------
    str
        HTML elements (no ``<html>`` or ``<body>``), every piece of text escaped.
    """
    embedded = set() if embedded is None else embedded
    lines = markdown.splitlines()
    out: list[str] = []
    paragraph: list[str] = []
    items: list[str] = []

    def flush() -> None:
        if paragraph:
            out.append(f"<p>{_inline(' '.join(paragraph))}</p>")
            paragraph.clear()
        if items:
            out.append("<ul>" + "".join(f"<li>{_inline(i)}</li>" for i in items) + "</ul>")
            items.clear()

    i = 0
    while i < len(lines):
        line = lines[i]
        stripped = line.strip()
        if stripped.startswith("```"):
            flush()
            code = []
            i += 1
            while i < len(lines) and not lines[i].strip().startswith("```"):
                code.append(lines[i])
                i += 1
            out.append(f"<pre><code>{html.escape(chr(10).join(code))}</code></pre>")
        elif not stripped:
            flush()
        elif (heading := _HEADING.match(stripped)) is not None:
            flush()
            level = len(heading["level"])
            out.append(f"<h{level}>{_inline(heading['text'])}</h{level}>")
        elif (image := _IMAGE.match(stripped)) is not None:
            flush()
            out.append(_figure(image["alt"], image["src"], directory, embedded))
        elif stripped.startswith("|") and i + 1 < len(lines) and _RULE.match(lines[i + 1].strip()):
            flush()
            table = [stripped]
            i += 1
            while i < len(lines) and lines[i].strip().startswith("|"):
                table.append(lines[i].strip())
                i += 1
            out.append(_table(table))
            continue
        elif (bullet := _BULLET.match(stripped)) is not None and not line.startswith(" "):
            if paragraph:
                flush()
            items.append(bullet["text"])
        elif items and line.startswith((" ", "\t")):
            items[-1] += " " + stripped  # a bullet's continuation line
        else:
            if items:
                flush()
            paragraph.append(stripped)
        i += 1
    flush()
    return "\n".join(out)


def _other_figures(directory: Path, embedded: set[Path]) -> Iterable[str]:
    for path in sorted(directory.glob("*.png")):
        if path.resolve() not in embedded:
            yield _figure(path.stem, path.name, directory, embedded)


def write_report(path: Path, markdown: str, *, title: str = "cablebody demo") -> Path:
    """Write the report page: ``markdown`` as HTML, every PNG of its folder embedded.

    The figures the markdown shows are embedded where it shows them; any other PNG of
    the folder follows under "Other figures", so the page holds every figure of the
    report.

    Parameters
    ----------
    path : Path
        The page to write (``DIR/index.html``); images are read from its folder.
    markdown : str
        The report's markdown (the demo's ``summary.md``).
    title : str
        The page's ``<title>``.

    Returns
    -------
    Path
        ``path``.

    Raises
    ------
    OSError
        If the page cannot be written or a figure cannot be read.
    """
    path = Path(path)
    directory = path.parent
    embedded: set[Path] = set()
    body = markdown_to_html(markdown, directory, embedded)
    others = list(_other_figures(directory, embedded))
    if others:
        body += "\n<h2>Other figures</h2>\n" + "\n".join(others)
    page = (
        "<!DOCTYPE html>\n"
        '<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        '<meta name="viewport" content="width=device-width, initial-scale=1">\n'
        f"<title>{html.escape(title)}</title>\n<style>{_STYLE}</style>\n</head>\n"
        f"<body>\n{body}\n</body>\n</html>\n"
    )
    path.write_text(page, encoding="utf-8")
    return path
