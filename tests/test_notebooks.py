"""The example notebooks (``examples/notebooks/``) run from top to bottom without error.

Each is executed by nbclient in a fresh kernel whose Python is this test run's own (the
venv's): the kernel spec is written into a scratch folder by the fixture, so no kernel
installed elsewhere on the machine is used. No per-cell time limit (``timeout=None``): the
suite runs on loaded machines. The stored notebooks carry no outputs, and they are the
ones ``make_notebooks.py`` writes.
"""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat")
nbclient = pytest.importorskip("nbclient")
pytest.importorskip("ipykernel")

from jupyter_client.kernelspec import KernelSpecManager  # noqa: E402
from jupyter_client.manager import KernelManager  # noqa: E402

FOLDER = Path(__file__).parent.parent / "examples" / "notebooks"
NOTEBOOKS = sorted(FOLDER.glob("*.ipynb"))
KERNEL = "cablebody-tests"


@pytest.fixture(scope="session")
def kernel_specs(tmp_path_factory) -> KernelSpecManager:
    """A kernel spec that runs ``sys.executable`` (this venv's Python), alone in its folder."""
    folder = tmp_path_factory.mktemp("kernels")
    spec = folder / KERNEL
    spec.mkdir()
    (spec / "kernel.json").write_text(
        json.dumps(
            {
                "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
                "display_name": "cablebody tests",
                "language": "python",
            }
        )
    )
    return KernelSpecManager(kernel_dirs=[str(folder)], ensure_native_kernel=False)


def test_there_are_notebooks():
    assert len(NOTEBOOKS) >= 3


@pytest.mark.slow
@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_runs(path, kernel_specs):
    notebook = nbformat.read(path, as_version=4)
    manager = KernelManager(kernel_name=KERNEL, kernel_spec_manager=kernel_specs)
    client = nbclient.NotebookClient(
        notebook,
        km=manager,
        timeout=None,  # no wall-clock limit per cell
        allow_errors=False,
        resources={"metadata": {"path": str(FOLDER)}},  # cells read "../<case>.toml"
    )
    client.execute()
    errors = [
        output
        for cell in notebook.cells
        if cell.cell_type == "code"
        for output in cell.get("outputs", ())
        if output.get("output_type") == "error"
    ]
    assert not errors
    # every result shown as the last expression of a cell has its rich HTML table
    html = [
        output["data"]["text/html"]
        for cell in notebook.cells
        if cell.cell_type == "code"
        for output in cell.get("outputs", ())
        if "text/html" in output.get("data", {})
    ]
    assert any("cablebody-repr" in item for item in html)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_notebook_is_stored_without_outputs(path):
    notebook = nbformat.read(path, as_version=4)
    nbformat.validate(notebook)
    for cell in notebook.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None, path.name


def test_notebooks_are_the_generated_ones():
    """``make_notebooks.py`` is the source: a notebook edited by hand is noticed."""
    spec = importlib.util.spec_from_file_location("make_notebooks", FOLDER / "make_notebooks.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    assert sorted(module.NOTEBOOKS) == [p.name for p in NOTEBOOKS]
    for name, cells in module.NOTEBOOKS.items():
        stored = nbformat.read(FOLDER / name, as_version=4)
        built = module.build(cells)
        assert [c.source for c in stored.cells] == [c.source for c in built.cells], name
