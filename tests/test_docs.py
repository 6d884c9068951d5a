"""The documentation: the user guide's Python examples run as written (from the repository
root), and the API reference lists every public name of ``cablebody``.

The Sphinx build itself (``./dev docs``, warnings as errors) is not run here: it takes
about a minute; run it when the docstrings or ``docs/`` change.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import cablebody as cb

ROOT = Path(__file__).parent.parent
GUIDE = ROOT / "docs" / "guide"
PAGES = sorted(GUIDE.glob("*.md"))


def python_blocks(page: Path) -> list[str]:
    return re.findall(r"^```python\n(.*?)^```", page.read_text(encoding="utf-8"), re.S | re.M)


@pytest.mark.parametrize("page", [p for p in PAGES if python_blocks(p)], ids=lambda p: p.stem)
def test_guide_page_examples_run(page, tmp_path, monkeypatch):
    """Every ``python`` block of the page, in order, in one namespace (a page is one
    session); the working directory is a scratch folder that sees ``examples/``."""
    (tmp_path / "examples").symlink_to(ROOT / "examples")
    monkeypatch.chdir(tmp_path)
    namespace: dict = {"__name__": f"guide_{page.stem}"}
    for index, block in enumerate(python_blocks(page)):
        exec(compile(block, f"{page.name} block {index}", "exec"), namespace)


def test_every_analysis_has_a_guide_page_with_an_example():
    for name in (
        "statics",
        "stability",
        "frequency",
        "transient",
        "sweep",
        "contract",
        "case_files",
    ):
        page = GUIDE / f"{name}.md"
        assert page.is_file(), page
        assert python_blocks(page), f"{page.name} has no runnable example"


def _documented_name(name: str) -> str:
    obj = getattr(cb, name)
    obj = getattr(obj, "__wrapped__", obj)  # a callable package: its verb
    return f"{obj.__module__}.{obj.__name__}"


@pytest.mark.parametrize("name", [n for n in cb.__all__ if n != "__version__"])
def test_api_reference_lists_the_public_name(name):
    """``docs/api/index.rst`` names each ``cb.<name>`` where it is defined."""
    index = (ROOT / "docs" / "api" / "index.rst").read_text(encoding="utf-8")
    assert f"~{_documented_name(name)}\n" in index


def test_sphinx_configuration_imports():
    """``docs/conf.py`` is valid Python and names the extensions the docs extra installs."""
    source = (ROOT / "docs" / "conf.py").read_text(encoding="utf-8")
    namespace: dict = {"__file__": str(ROOT / "docs" / "conf.py")}
    exec(compile(source, "docs/conf.py", "exec"), namespace)
    for extension in ("numpydoc", "myst_parser", "sphinx.ext.autosummary"):
        assert extension in namespace["extensions"]
    assert "dollarmath" in namespace["myst_enable_extensions"]
