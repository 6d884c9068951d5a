"""A plain script (no ``if __name__ == "__main__":`` guard) that runs a sweep on worker
processes which re-import it (Dask always; local processes under ``spawn``): one line that
says what is wrong and how to fix it, not ``RuntimeError: Nanny failed to start`` and a page
of tracebacks (the newcomer review, issue 9 item 4)."""

from __future__ import annotations

import subprocess
import sys

import pytest

from conftest import EXAMPLES

HA = EXAMPLES / "hopland_HA_0.566.toml"
GUARD = 'if __name__ == "__main__":'


def script(executor: str, guarded: str) -> str:
    """A sweep script: ``guarded`` is "none" (no guard), "outside" (a guard, but the sweep
    before it) or "inside"."""
    start = (
        'import multiprocessing\nmultiprocessing.set_start_method("spawn", force=True)\n'
        if executor == "processes"
        else ""
    )
    call = (
        f"import cablebody as cb\ncase = cb.load_case({str(HA)!r})\n"
        f"ds = cb.sweep(case, {{'cable.length': [200.0, 300.0]}}, executor={executor!r}, "
        "workers=1, progress=False)\nprint('done', ds['top_tension'].values.size)\n"
    )
    if guarded == "none":
        return start + call
    if guarded == "outside":
        return start + call + f"{GUARD}\n    pass\n"
    body = "".join(f"    {line}\n" for line in (start + call).splitlines())
    return f"{GUARD}\n{body}"


def run_script(tmp_path, text: str) -> subprocess.CompletedProcess:
    path = tmp_path / "plain.py"
    path.write_text(text)
    return subprocess.run([sys.executable, str(path)], capture_output=True, text=True, cwd=tmp_path)


@pytest.mark.parametrize("executor", ["dask", "processes"])
def test_a_script_without_guard_gets_one_line_before_any_process(executor, tmp_path):
    if executor == "dask":
        pytest.importorskip("dask.distributed")
    done = run_script(tmp_path, script(executor, "none"))
    assert done.returncode == 1
    last = done.stderr.strip().splitlines()[-1]
    assert last.startswith("cablebody.case.CaseError: ")
    assert "plain.py" in last and GUARD in last
    assert "Nanny" not in done.stderr and done.stderr.count("Traceback") == 1


def test_processes_with_the_sweep_outside_the_guard_stop_at_once(tmp_path):
    """The guard is there but the sweep is above it: each spawned worker stops with one
    line, and the parent gives up after two pools that returned nothing (not ten)."""
    done = run_script(tmp_path, script("processes", "outside"))
    assert done.returncode == 1
    lines = done.stderr.strip().splitlines()
    assert lines[-1].startswith("cablebody.case.CaseError: processes: the worker processes died")
    workers = [line for line in lines if line.startswith("error: ")]
    assert 1 <= len(workers) <= 2 and all(GUARD in line for line in workers)
    assert "bootstrapping phase" not in done.stderr


def test_a_guarded_script_runs(tmp_path):
    done = run_script(tmp_path, script("processes", "inside"))
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "done 2"
