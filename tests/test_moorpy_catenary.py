"""cablebody's closed-form catenary against MoorPy's, run side by side (not copied numbers).

MoorPy's ``moorpy.Catenary.catenary(XF, ZF, L, EA, W, CB, Tol)`` returns the forces of the
line on its ends, ``(F_x, F_z)`` at the anchor (end A) and at the fairlead (end B), and in
``info`` the fairlead stiffness ``stiffnessB`` and, with ``plots=1``, the node positions and
tensions. ``CB`` selects the seabed: ``> 0`` friction coefficient with the anchor on the
seabed, ``0`` frictionless seabed, ``< 0`` no contact with the seabed that far below the
anchor (here ten line lengths, out of reach). ``Tol`` is an absolute position tolerance in
m; at 1e-9 m MoorPy converges far below the 1e-5 relative agreement asked of the forces.
"""

from __future__ import annotations

import os

import numpy as np
import pytest

from cablebody.statics.catenary import solve_catenary

os.environ.setdefault("PYTHONBREAKPOINT", "0")  # MoorPy calls breakpoint() (PEERS.md)
catenary = pytest.importorskip("moorpy.Catenary").catenary

RTOL = 1e-5  # MoorPy's own tolerance level (issue 2)

# span (m), height (m), length (m), weight in water (N/m), EA (N), seabed, friction
LINES = {
    "fully_suspended": (400.0, 200.0, 500.0, 1000.0, 1e9, False, 0.0),
    "u_shaped": (300.0, 50.0, 500.0, 800.0, 5e8, False, 0.0),
    "fairlead_below_anchor": (300.0, -80.0, 400.0, 800.0, 5e8, False, 0.0),
    "buoyant": (100.0, 50.0, 130.0, -200.0, 1e8, False, 0.0),
    "seabed_frictionless": (800.0, 150.0, 900.0, 1200.0, 2e9, True, 0.0),
    "seabed_friction": (800.0, 150.0, 900.0, 1200.0, 2e9, True, 0.6),
    "seabed_friction_slack_anchor": (760.0, 150.0, 900.0, 1200.0, 2e9, True, 1.0),
    "seabed_but_suspended": (450.0, 200.0, 500.0, 1000.0, 1e9, True, 0.5),
    "nearly_taut": (480.0, 130.0, 500.0, 500.0, 1e9, False, 0.0),
    "extensible_stretched": (600.0, 150.0, 615.0, 300.0, 1e8, False, 0.0),
    "soft_rope": (80.0, 30.0, 100.0, 5.0, 1e3, False, 0.0),
    "near_inextensible": (400.0, 200.0, 500.0, 1000.0, 1e14, False, 0.0),
}


def both(name, **moorpy_options):
    span, height, length, weight, ea, seabed, friction = LINES[name]
    seabed_code = friction if seabed else -10 * length
    moorpy = catenary(
        span, height, length, ea, weight, CB=seabed_code, Tol=1e-9, MaxIter=200, **moorpy_options
    )
    ours = solve_catenary(span, height, length, weight, 1 / ea, seabed=seabed, friction=friction)
    return ours, moorpy


@pytest.mark.parametrize("name", LINES)
def test_end_forces_agree_with_moorpy(name):
    """Anchor and fairlead (F_x, F_z) agree to 1e-5 relative; a component that vanishes
    (the anchor's vertical force on the seabed) to 1e-5 of the fairlead tension."""
    ours, (fax, faz, fbx, fbz, _) = both(name)
    expected = np.array([fax, faz, fbx, fbz], dtype=float)
    actual = np.concatenate([ours.anchor_force, ours.fairlead_force])
    tolerance = RTOL * np.maximum(np.abs(expected), ours.fairlead_tension * (expected == 0))
    np.testing.assert_array_less(np.abs(actual - expected), tolerance + 1e-300)


@pytest.mark.parametrize("name", LINES)
def test_length_on_seabed_agrees_with_moorpy(name):
    ours, moorpy = both(name)
    assert ours.length_on_seabed == pytest.approx(
        moorpy[4]["LBot"], rel=RTOL, abs=RTOL * ours.length
    )


@pytest.mark.parametrize("name", LINES)
def test_stiffness_agrees_with_moorpy(name):
    """The analytic fairlead stiffness matches MoorPy's ``stiffnessB`` (``Line.KB`` in
    2-D) to 1e-5 of its norm."""
    ours, moorpy = both(name)
    expected = moorpy[4]["stiffnessB"]
    np.testing.assert_allclose(
        ours.stiffness(), expected, rtol=0, atol=RTOL * np.abs(expected).max()
    )


@pytest.mark.parametrize(
    "name",
    [
        "fully_suspended",
        "u_shaped",
        "seabed_friction",
        "seabed_frictionless",
        "extensible_stretched",
    ],
)
def test_profile_agrees_with_moorpy_nodes(name):
    """Node positions (to 1e-5 of the length) and tensions (to 1e-5 of the fairlead
    tension) at MoorPy's unstretched arc lengths.

    MoorPy 1.3.0 draws the grounded nodes of a frictionless line at x = s, leaving out their
    stretch H s/EA (its friction formula carries the stretch, multiplied by CB = 0); its end
    forces and suspended nodes include it. There the grounded nodes are checked against
    the exact x = s (1 + H/EA) instead.
    """
    ours, moorpy = both(name, plots=1, nNodes=41)
    info = moorpy[4]
    s = np.asarray(info["s"])
    x, z, tension, _ = ours.profile(s)
    scale = ours.length
    compared = np.ones_like(s, dtype=bool)
    if ours.length_on_seabed > 0 and ours.friction == 0:
        compared = s > ours.length_on_seabed
        grounded = ~compared
        np.testing.assert_allclose(
            x[grounded],
            s[grounded] * (1 + ours.horizontal_tension * ours.compliance),
            rtol=1e-14,
        )
    np.testing.assert_allclose(x[compared], info["X"][compared], rtol=0, atol=RTOL * scale)
    np.testing.assert_allclose(z, info["Z"], rtol=0, atol=RTOL * scale)
    np.testing.assert_allclose(tension, info["Te"], rtol=0, atol=RTOL * ours.fairlead_tension)
