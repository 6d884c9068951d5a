"""Shared test fixtures: the published reference numbers and physical checks."""

from __future__ import annotations

import os
import tempfile
import tomllib
from pathlib import Path

import numpy as np
import pytest
from hypothesis import settings
from scipy.integrate import quad

os.environ.setdefault("PYTHONBREAKPOINT", "0")  # MoorPy calls breakpoint() (PEERS.md)
os.environ.setdefault("MPLBACKEND", "Agg")
# Unit factors are memoised in a cache file (cablebody.units): keep the suite's own, away
# from the user's, and the same for every subprocess the tests start.
os.environ.setdefault("CABLEBODY_CACHE_DIR", tempfile.mkdtemp(prefix="cablebody-cache-"))

# Property tests explore new random examples on every local run; CI (CI=true) replays a
# fixed sequence, so that a submission is judged on the examples it was tested with and a
# new counterexample is found by a developer, not by a landing.
settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    settings.load_profile("ci")

# The published reference numbers: package data, read by the demo report too (one copy).
DATA = Path(__file__).parent.parent / "src" / "cablebody" / "data" / "reference"
EXAMPLES = Path(__file__).parent.parent / "examples"
#: The example case files of one line (sweep files and systems of several lines,
#: ``system_*.toml``, checked by tests/test_sweep*.py and tests/test_system*.py, left out).
CASE_FILES = sorted(
    p for p in EXAMPLES.glob("*.toml") if not p.name.startswith(("sweep_", "system_"))
)


@pytest.fixture(scope="session")
def vaz_patel() -> dict:
    """Vaz & Patel (1995) Tables 1 and 2."""
    return tomllib.loads((DATA / "vaz_patel_1995.toml").read_text())


def net_force_on_cable(result) -> np.ndarray:
    """End forces plus the integrated weight and fluid load on the whole cable, N.

    Independent of the solver's own bookkeeping: the loads are recomputed from the case's
    drag law at the returned shape and integrated by adaptive quadrature.
    """
    case = result.case
    fluid = case.fluid
    props = case.cable.properties(fluid.density, fluid.gravity)
    frame = case.tow.initial_speed if case.tow is not None else 0.0
    drag = case.cable.drag

    def load(s, component):
        _, z, tension, phi = result.at(s)[:, 0]
        w = float(fluid.current_at(z)) - frame
        f_t, f_n = (0.0, 0.0)
        if drag is not None:
            f_t, f_n = drag.loads(
                fluid.density, case.cable.diameter, w * np.cos(phi), -w * np.sin(phi)
            )
        stretch = 1.0 + tension * props.compliance
        t = np.array([np.cos(phi), np.sin(phi)])
        n = np.array([-np.sin(phi), np.cos(phi)])
        total = stretch * (f_t * t + f_n * n) + np.array([0.0, -props.weight_in_fluid])
        return total[component]

    length = case.cable.length
    points = [result.length_on_seabed] if result.length_on_seabed > 0 else []
    current = fluid.current
    if hasattr(current, "levels"):
        # The stream's shear jumps at the table's levels: split the quadrature there.
        for level in current.levels:
            crossings = np.nonzero(np.diff(np.sign(result.z - level)))[0]
            for i in crossings:
                points.append(
                    float(
                        np.interp(level, result.z[i : i + 2], result.arc_length[i : i + 2])
                        if result.z[i] < result.z[i + 1]
                        else np.interp(
                            level, result.z[i : i + 2][::-1], result.arc_length[i : i + 2][::-1]
                        )
                    )
                )
    # quad wants break points strictly inside the interval (one at an end spoils it).
    margin = 1e-9 * length
    inside = [p for p in points if result.length_on_seabed + margin < p < length - margin]
    points = sorted(inside) or None
    integrated = np.array(
        [
            quad(
                load,
                result.length_on_seabed,
                length,
                args=(k,),
                epsabs=0,
                epsrel=1e-12,
                limit=400,
                points=points,
            )[0]
            for k in (0, 1)
        ]
    )
    top = result.top_tension * np.array([np.cos(result.top_angle), np.sin(result.top_angle)])
    if result.length_on_seabed > 0:
        # From the touchdown down, the seabed carries the line: count the touchdown force.
        _, _, tension, phi = result.at(result.length_on_seabed)[:, 0]
        bottom = -tension * np.array([np.cos(phi), np.sin(phi)])
    else:
        bottom = -result.bottom_tension * np.array(
            [np.cos(result.bottom_angle), np.sin(result.bottom_angle)]
        )
    return integrated + top + bottom


def load_scale(result) -> float:
    """The size of the forces the cable balances, N: its end tensions and its weight.

    A force-balance residual is relative to this (a light cable carrying a heavy drag, or a
    grounded line, can have a top tension far below the loads it balances)."""
    case = result.case
    props = case.cable.properties(case.fluid.density, case.fluid.gravity)
    return max(
        result.top_tension, result.bottom_tension, abs(props.weight_in_fluid) * case.cable.length
    )


def numeric_keys(value, key=None) -> set:
    """The keys under which a JSON-like summary holds floats (anywhere in it): each needs
    its unit in the summary's units table."""
    if isinstance(value, dict):
        return set().union(*(numeric_keys(item, name) for name, item in value.items()))
    if isinstance(value, list):
        return set().union(*(numeric_keys(item, key) for item in value))
    return {key} if isinstance(value, float) and key is not None else set()
