"""Drag laws: each against its defining formula and its derivatives against differences."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cablebody.loads import BreslinDrag, HoernerDrag, NormalTangentialDrag

RHO, D = 1025.0, 0.03
LAWS = [
    NormalTangentialDrag(normal=1.5, tangential=0.01),
    HoernerDrag(C_a0=0.035, K=1.15),
    BreslinDrag(normal=1.5, tangential=0.004),
]
VELOCITIES = [(0.7, 0.4), (-1.2, 0.3), (0.2, -0.9), (-0.5, -0.5), (1.0, 0.0), (0.0, 1.3)]


def test_hoerner_matches_delaurier_resolution():
    """DeLaurier's Hoerner load, C_a rho |v| v R along v plus C_b rho |v|^2 R normal to v
    (C_a = C_a0 + K sin^3 a, C_b = K sin^2 a cos a; CR-2021 eqs 1.5-1.8), resolved on the
    cable, equals the implementation's (f_t, f_n) to round-off."""
    law = LAWS[1]
    r = D / 2
    for v_t, v_n in VELOCITIES:
        speed = math.hypot(v_t, v_n)
        alpha = math.atan2(abs(v_n), v_t)  # angle between v and the tangent, in [0, pi]
        c_a = law.C_a0 + law.K * math.sin(alpha) ** 3
        c_b = law.K * math.sin(alpha) ** 2 * math.cos(alpha)
        along = c_a * RHO * speed * r * np.array([v_t, v_n])
        # Unit vector normal to v, in the plane of v and t, on the cable-normal side of v.
        normal_dir = np.array([-math.sin(alpha), math.cos(alpha) * math.copysign(1.0, v_n)])
        total = along + c_b * RHO * speed**2 * r * normal_dir
        assert law.loads(RHO, D, v_t, v_n) == pytest.approx(tuple(total), rel=1e-12, abs=1e-12)


@pytest.mark.parametrize("phi0", [0.2, 0.7, 1.2, math.pi / 2])
def test_breslin_appendix_b_derivatives(phi0):
    """MISSION.md section 1 (Breslin App. B): F_v = rho d C_D U (1 + 7 s^2 - 2 s^4)/6 and
    F_phi = rho d C_D U^2 (1 + 6 s^2) cos(phi0)/6 for a cable at phi0 in a current U."""
    law = BreslinDrag(normal=1.2)
    current = 0.8
    s = math.sin(phi0)
    jac = law.jacobian(RHO, D, current * math.cos(phi0), current * s)
    assert jac.dfn_dvn == pytest.approx(
        RHO * D * 1.2 * current * (1 + 7 * s**2 - 2 * s**4) / 6, rel=1e-12
    )
    h = 1e-6
    f = lambda p: law.loads(RHO, D, current * math.cos(p), current * math.sin(p))[1]  # noqa: E731
    f_phi = (f(phi0 + h) - f(phi0 - h)) / (2 * h)
    expected = RHO * D * 1.2 * current**2 * (1 + 6 * s**2) * math.cos(phi0) / 6
    assert f_phi == pytest.approx(expected, rel=1e-7, abs=1e-9)


@pytest.mark.parametrize("law", LAWS, ids=lambda law: law.law)
@pytest.mark.parametrize(("v_t", "v_n"), VELOCITIES)
def test_jacobian_matches_central_differences(law, v_t, v_n):
    """Analytic derivatives against central differences: step 1e-7, so the difference's
    own error (at most rho C d h at a kink of v|v|, ~1e-6 of the scale) is below 1e-6."""
    h = 1e-7
    jac = law.jacobian(RHO, D, v_t, v_n)
    d_vt = (np.array(law.loads(RHO, D, v_t + h, v_n)) - law.loads(RHO, D, v_t - h, v_n)) / (2 * h)
    d_vn = (np.array(law.loads(RHO, D, v_t, v_n + h)) - law.loads(RHO, D, v_t, v_n - h)) / (2 * h)
    scale = RHO * D * (abs(v_t) + abs(v_n))
    assert jac.dft_dvt == pytest.approx(d_vt[0], abs=1e-6 * scale)
    assert jac.dfn_dvt == pytest.approx(d_vt[1], abs=1e-6 * scale)
    assert jac.dft_dvn == pytest.approx(d_vn[0], abs=1e-6 * scale)
    assert jac.dfn_dvn == pytest.approx(d_vn[1], abs=1e-6 * scale)


@pytest.mark.parametrize("law", LAWS, ids=lambda law: law.law)
@pytest.mark.parametrize(("v_t", "v_n"), [(0.7, 0.4), (-1.2, 0.3), (0.5, 0.0)])
def test_out_of_plane_secant(law, v_t, v_n):
    """An isotropic cylinder: a small out-of-plane velocity v_b turns the normal load with
    it, so d f_b / d v_b = f_n / v_n. Checked by evaluating the law on the rotated normal
    velocity (magnitude sqrt(v_n^2 + v_b^2)) with v_b = 1e-9, to 1e-6."""
    v_b = 1e-9
    magnitude = math.hypot(v_n, v_b)
    _, f_mag = law.loads(RHO, D, v_t, magnitude)
    f_b = f_mag * v_b / magnitude
    scale = RHO * D * (abs(v_t) + abs(v_n))
    assert law.normal_secant(RHO, D, v_t, v_n) == pytest.approx(
        f_b / v_b, rel=1e-6, abs=1e-6 * scale
    )


@pytest.mark.parametrize("law", LAWS, ids=lambda law: law.law)
def test_loads_are_odd_and_vectorised(law):
    """Drag follows the flow (odd in each component) and arrays give the same numbers."""
    v_t = np.array([v[0] for v in VELOCITIES])
    v_n = np.array([v[1] for v in VELOCITIES])
    f_t, f_n = law.loads(RHO, D, v_t, v_n)
    g_t, g_n = law.loads(RHO, D, -v_t, -v_n)
    assert np.allclose(f_t, -g_t) and np.allclose(f_n, -g_n)
    for i, (a, b) in enumerate(VELOCITIES):
        assert (f_t[i], f_n[i]) == pytest.approx(law.loads(RHO, D, a, b), rel=1e-14)
    assert np.all(f_t * v_t >= 0) and np.all(f_n * v_n >= 0)
