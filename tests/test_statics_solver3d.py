"""The statics solver for composite lines in 3D (issue 10): planar cases give the answers
of the planar solvers it replaced; composite lines and attachments against uniform lines
and the jump conditions; 3D configurations against planar ones and closed forms.

The planar answers were recorded before the 3D solver by
``tests/data/make_statics_2d_reference.py`` (commit 83aafca): every example the statics
solves and the planar cases of ``tests/test_statics_*.py``.
"""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np
import pytest

import cablebody as cb

from conftest import EXAMPLES

REFERENCE = json.loads((Path(__file__).parent / "data" / "statics_2d_reference.json").read_text())


def _case(entry: dict) -> cb.Case:
    if "example" in entry:
        return cb.load_case(EXAMPLES / entry["example"])
    return cb.Case.model_validate(entry["case"])


@pytest.mark.parametrize("name", sorted(REFERENCE))
def test_planar_cases_give_the_planar_solvers_answers(name):
    """Ends and the profile at 11 arc lengths equal the recorded planar answers to 1e-9
    relative (the issue's "a 2D case gives exactly today's answers"; the planar form and
    its arithmetic are kept, so the answers agree to round-off): positions to the line's
    length, tensions to the largest tension, angles to 1 rad."""
    entry = REFERENCE[name]
    case = _case(entry)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        result = cb.statics(case)
    assert result.solver == entry["solver"]
    ends, profile = np.array(entry["ends"]), np.array(entry["profile"])
    length = entry["arc_length"][-1]
    scale = np.array([length, length, np.max(np.abs(profile[2])), 1.0])[:, None]
    assert np.all(np.abs(result.ends - ends) <= 1e-9 * scale)
    assert np.all(np.abs(result.at(entry["arc_length"]) - profile) <= 1e-9 * scale)
    assert result.length_on_seabed == pytest.approx(entry["length_on_seabed"], abs=1e-9 * length)
