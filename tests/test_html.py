"""Rich Jupyter representations (``_repr_html_``, :mod:`cablebody.io.html`): the HTML of a
case and of every result parses, is balanced, names the case and its configuration, and
shows the values of the result's ``summary()``."""

from __future__ import annotations

from html.parser import HTMLParser
from pathlib import Path
from types import SimpleNamespace

import pytest

import cablebody as cb
from cablebody.io.html import MAX_ROWS, case_label, format_value, summary_table, to_html

EXAMPLES = Path(__file__).parent.parent / "examples"

#: Elements that have no end tag.
_VOID = {"br", "hr", "img", "meta", "link", "input"}


class _Checker(HTMLParser):
    """Collects the text and checks that every element is closed in order."""

    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack: list[str] = []
        self.text: list[str] = []
        self.tags: list[str] = []

    def handle_starttag(self, tag, attrs):
        self.tags.append(tag)
        if tag not in _VOID:
            self.stack.append(tag)

    def handle_endtag(self, tag):
        assert self.stack and self.stack[-1] == tag, f"</{tag}> closes {self.stack[-1:]}"
        self.stack.pop()

    def handle_data(self, data):
        self.text.append(data)


def parse(markup: str) -> _Checker:
    checker = _Checker()
    checker.feed(markup)
    checker.close()
    assert checker.stack == [], f"unclosed elements: {checker.stack}"
    return checker


def shown_values(summary, out=None) -> list[str]:
    """The formatted scalars of a summary that the table shows (lists of records are cut
    to MAX_ROWS rows)."""
    out = [] if out is None else out
    if isinstance(summary, dict):
        if set(summary) == {"real", "imag"}:
            out.append(format_value(complex(summary["real"], summary["imag"])))
            return out
        for value in summary.values():
            shown_values(value, out)
    elif isinstance(summary, (list, tuple)):
        for value in summary[:MAX_ROWS]:
            shown_values(value, out)
    else:
        out.append(format_value(summary))
    return out


# --------------------------------------------------------------------------- the objects
@pytest.fixture(scope="module")
def towed():
    return cb.load_case(EXAMPLES / "hopland_HA_0.566.toml")


@pytest.fixture(scope="module")
def kite():
    return cb.load_case(EXAMPLES / "delaurier_kite.toml")


def _statics(towed, kite):
    return cb.statics(towed)


def _moored(towed, kite):
    return cb.statics(cb.load_case(EXAMPLES / "mooring_two_point_seabed.toml"))


def _stability(towed, kite):
    return cb.stability(kite)


def _critical(towed, kite):
    return cb.critical_length(kite, family="lateral")


def _locus(towed, kite):
    return cb.root_locus(kite, "cable.length", ["1 ft", "2 ft"])


def _frequency(towed, kite):
    return cb.frequency(cb.load_case(EXAMPLES / "breslin_nylon_vertical.toml"), count=4)


def _transient(towed, kite):
    return cb.transient(towed, elements=5, end_time="20 s", output_interval="5 s")


RESULTS = {
    "statics": _statics,
    "statics-moored": _moored,
    "stability": _stability,
    "critical-length": _critical,
    "root-locus": _locus,
    "frequency": _frequency,
    "transient": _transient,
}


@pytest.mark.parametrize("name", list(RESULTS))
def test_result_html_parses_and_shows_the_summary(name, towed, kite):
    result = RESULTS[name](towed, kite)
    markup = result._repr_html_()
    checker = parse(markup)
    text = " ".join(checker.text)
    assert "table" in checker.tags
    assert type(result).__name__ in text
    case = getattr(result, "case", None)
    if case is not None:
        assert case_label(case) in text
        assert case.configuration.value in text
    else:  # a critical point or a locus: named by its parameter
        assert result.parameter in text
    if hasattr(result, "summary"):
        for value in shown_values(result.summary()):
            assert value in text, f"{value!r} of the summary is not shown"


def test_case_html_names_the_configuration_and_the_fields(towed):
    checker = parse(towed._repr_html_())
    text = " ".join(checker.text)
    assert case_label(towed) in text
    assert "towed" in text
    assert format_value(towed.cable.length) in text  # 300 m, from the case file
    assert "normal-tangential" in text  # the drag law


def test_sweep_result_html():
    result = cb.sweep(
        cb.load_case(EXAMPLES / "hopland_HA_0.566.toml"),
        {"tow.speed": ["0.566 m/s", "1.0 m/s"]},
        analysis="statics",
        outputs=["top_tension"],
        executor="serial",
        progress=False,
    )
    if not hasattr(result, "_repr_html_"):  # cb.sweep returns a bare Dataset
        pytest.skip("cb.sweep returns an xarray.Dataset (its own rich repr)")
    checker = parse(result._repr_html_())
    text = " ".join(checker.text)
    assert "statics" in text and "tow.speed" in text


def test_a_named_case_is_named_in_the_title(towed):
    """A case with a name (duck-typed: the Case model has no name field today)."""
    named = SimpleNamespace(name="Hopland HA", configuration=towed.configuration, cable=towed.cable)
    assert case_label(named) == "Hopland HA (towed)"


def test_everything_is_escaped():
    markup = summary_table({"<key>": "<script>alert(1)</script>", "n": [{"a&b": "<i>"}]})
    checker = parse(markup)
    assert "script" not in checker.tags and "i" not in checker.tags
    assert "<script>alert(1)</script>" in " ".join(checker.text)
    assert "&lt;key&gt;" in markup and "a&amp;b" in markup
    titled = to_html(SimpleNamespace(summary=lambda: {}), title="<b>&")
    assert "<b>" not in titled and "&lt;b&gt;&amp;" in titled


def test_long_lists_of_records_are_cut():
    records = [{"omega": float(i)} for i in range(MAX_ROWS + 5)]
    text = " ".join(parse(summary_table({"frequencies": records})).text)
    assert format_value(float(MAX_ROWS - 1)) in text
    assert "and 5 more" in text


def test_no_external_reference():
    markup = summary_table({"a": 1.0, "b": [1, 2], "c": {"real": 1.0, "imag": -2.0}})
    assert "http" not in markup and "<script" not in markup and "<link" not in markup
    assert "1-2j" in markup


# --------------------------------------------------------------------------- demo report
@pytest.mark.slow
def test_demo_writes_a_self_contained_index_html(tmp_path):
    """``cablebody demo --case hopland_HA_0.566`` writes ``index.html`` beside
    ``summary.md``: it parses, embeds every PNG of the folder, and references nothing
    outside itself."""
    import base64

    from typer.testing import CliRunner

    from cablebody.cli import app

    out = tmp_path / "report"
    done = CliRunner().invoke(app, ["demo", "--case", "hopland_HA_0.566", "--out", str(out)])
    assert done.exit_code == 0, done.output
    page = (out / "index.html").read_text(encoding="utf-8")
    assert (out / "summary.md").is_file()
    checker = parse(page)
    text = " ".join(checker.text)
    assert "hopland_HA_0.566" in text and "Vaz &amp; Patel" not in text  # unescaped once
    pngs = sorted(out.glob("*.png"))
    assert pngs
    for png in pngs:
        assert base64.b64encode(png.read_bytes()).decode("ascii") in page, png.name
    assert page.count("<img") == len(pngs)
    lowered = page.lower()
    assert 'src="http' not in lowered and "src='http" not in lowered
    assert 'href="http' not in lowered and "<link" not in lowered and "<script" not in lowered
    assert "url(" not in lowered and "@import" not in lowered


def test_report_embeds_figures_the_markdown_does_not_show(tmp_path):
    from cablebody.report.html import write_report

    (tmp_path / "shown.png").write_bytes(b"\x89PNG shown")
    (tmp_path / "extra.png").write_bytes(b"\x89PNG extra")
    markdown = (
        "# Title <x>\n\nSome **bold** and `code` and [a link](https://example.org).\n\n"
        "| a | b |\n| --- | ---: |\n| 1 | 2 |\n\n* one\n  more\n* two\n\n![shown](shown.png)\n"
    )
    page = write_report(tmp_path / "index.html", markdown).read_text()
    checker = parse(page)
    assert page.count("<img") == 2 and "Other figures" in page
    assert "<strong>bold</strong>" in page and "<code>code</code>" in page
    assert "&lt;x&gt;" in page and 'href="' not in page
    assert "<li>one more</li>" in page and "text-align:right" in page
    assert "td" in checker.tags
