"""The ``./dev`` entry point: no argument prints its usage (it used to start the whole
suite), an unknown command too, both before any install step, with exit code 2."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.parametrize("arguments", [[], ["nonsense"]], ids=["no argument", "unknown"])
def test_dev_prints_usage_and_installs_nothing(arguments):
    done = subprocess.run(
        ["bash", str(ROOT / "dev"), *arguments], capture_output=True, text=True, cwd=ROOT
    )
    assert done.returncode == 2
    assert done.stderr.startswith("usage: ./dev demo")
    for command in ("test", "demo", "lint", "bench", "docs"):
        assert f"./dev {command}" in done.stderr
    assert "installing" not in done.stderr and done.stdout == ""


def test_dev_help_is_the_usage_on_stdout():
    done = subprocess.run(
        ["bash", str(ROOT / "dev"), "--help"], capture_output=True, text=True, cwd=ROOT
    )
    assert done.returncode == 0 and done.stdout.startswith("usage: ./dev demo")
