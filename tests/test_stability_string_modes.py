"""Body held fixed: the roots are the cable segment's own string modes, in closed form.

A body of enormous mass and inertia does not move, so the cable is held at both ends and
the characteristic function's roots are the clamped modes of the segment. For one
segment with constant coefficients the displacement obeys (docs/theory/stability.md 2.6)

    m q_tt + c_t q_t + c_s q_s - T q_ss = 0 ,

so ``q = exp(Lam s) sinh(Om s)`` with ``sinh(Om L) = 0``, i.e.

    m lambda^2 + c_t lambda + T (Lam^2 + (k pi / L)^2) = 0,   Lam = c_s / (2 T):

damped (``c_t``) and convected (``c_s``). The coefficients are computed here from the drag
law and the statics, not read from ``linear/``. Tolerance 1e-8 relative: the finite mass
shifts the roots by ~ m_cable L / M ~ 1e-15, the rest is the root finder's rounding.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from cablebody.case import case_from_dict
from cablebody.linear import SegmentTransfer
from cablebody.stability import StabilityProblem
from cablebody.stability.characteristic import CharacteristicFunction
from cablebody.stability.roots import ArgumentPrinciple, Region

KITE = Path(__file__).parent.parent / "examples" / "delaurier_kite.toml"
HUGE = 1e12  # kg and kg m^2


def _fixed_body_case():
    import tomllib

    data = tomllib.loads(KITE.read_text())
    body = dict(data["body"])
    g = 9.81
    body["mass"] = HUGE
    body["buoyancy"] = HUGE * g + 2.0  # weight balanced; the kite's lift still flies it
    body["inertia"] = {"xx": HUGE, "yy": 1.2 * HUGE, "zz": 2.1 * HUGE}
    data["body"] = body
    data["stability"] = {"segments": 1}
    return case_from_dict(data)


def _segment_constants(problem: StabilityProblem):
    """(m_n, T, L, phi, W, f_t, T') of the one segment, from the case and the statics."""
    case = problem.case
    fluid = case.fluid
    props = case.cable.properties(fluid.density, fluid.gravity)
    segment = problem.equilibrium.segments(1)
    phi = float(segment.mean_angle[0])
    tension = float(segment.mean_tension[0])
    w = float(fluid.current)
    f_t, _ = case.cable.drag.loads(
        fluid.density, case.cable.diameter, w * math.cos(phi), -w * math.sin(phi)
    )
    mass = props.mass_per_length + props.added_mass_per_length
    return mass, tension, case.cable.length, phi, w, f_t, float(segment.tension_gradient[0])


def _clamped_modes(mass, c_t, c_s, tension, length, modes=(1, 2, 3)):
    lam = c_s / (2 * tension)
    out = []
    for k in modes:
        stiffness = tension * (lam**2 + (k * math.pi / length) ** 2)
        out.append((-c_t + np.sqrt(complex(c_t**2 - 4 * mass * stiffness))) / (2 * mass))
    return np.array(out)


def _region(modes):
    spread = np.abs(modes.real).max()
    return Region(
        (-3 * spread, spread), (0.5 * modes[0].imag, modes[-1].imag + 0.5 * modes[0].imag)
    )


def test_lateral_clamped_string_modes():
    problem = StabilityProblem.from_case(_fixed_body_case())
    mass, tension, length, phi, w, f_t, _ = _segment_constants(problem)
    case = problem.case
    d = case.cable.drag
    secant = d.normal_secant(
        case.fluid.density, case.cable.diameter, w * math.cos(phi), -w * math.sin(phi)
    )
    # Out of the plane: damping is the secant; convection the stream seen by the tilted
    # element less the turning tangential load (no tension gradient within a segment).
    c_t, c_s = secant, secant * w * math.cos(phi) - f_t
    expected = _clamped_modes(mass, c_t, c_s, tension, length)
    found = ArgumentPrinciple().find(problem.characteristic("lateral").log_value, _region(expected))
    values = np.array([r.value for r in found.roots])
    assert found.complete and len(values) == 3
    np.testing.assert_allclose(values[np.argsort(values.imag)], expected, rtol=1e-8)


def test_in_plane_clamped_string_modes():
    """In the plane a straight segment (zero curvature) decouples the normal motion from
    the tension; the segment keeps the statics' mean tension gradient."""
    problem = StabilityProblem.from_case(_fixed_body_case())
    mass, tension, length, phi, w, f_t, gradient = _segment_constants(problem)
    case = problem.case
    jac = case.cable.drag.jacobian(
        case.fluid.density, case.cable.diameter, w * math.cos(phi), -w * math.sin(phi)
    )
    c_t = jac.dfn_dvn
    c_s = w * (jac.dfn_dvt * math.sin(phi) + jac.dfn_dvn * math.cos(phi)) - (gradient + f_t)
    expected = _clamped_modes(mass, c_t, c_s, tension, length)
    straight = dataclasses.replace(problem.cable.segments(1), curvature=np.zeros(1))
    equilibrium = problem.cable.equilibrium

    transfer = SegmentTransfer(equilibrium=equilibrium, stations=straight)

    def cable_end(lam):
        return transfer.end_response(lam, at="top", plane="in-plane")

    function = CharacteristicFunction.build(
        problem.body.family("longitudinal"), cable_end, reference=1j * expected[0].imag
    )
    found = ArgumentPrinciple().find(function.log_value, _region(expected))
    values = np.array([r.value for r in found.roots])
    assert found.complete and len(values) == 3
    np.testing.assert_allclose(values[np.argsort(values.imag)], expected, rtol=1e-8)


def test_mode_shape_of_a_clamped_lateral_mode_is_a_sine():
    """The first clamped lateral mode is exp(Lam s) sinh(i pi s / L): its magnitude
    divided by exp(Lam s) is |sin(pi s / L)| at the 32 stations of the mode shape (1e-6,
    the null vector's accuracy)."""
    problem = StabilityProblem.from_case(_fixed_body_case())
    mass, tension, length, phi, w, f_t, _ = _segment_constants(problem)
    case = problem.case
    secant = case.cable.drag.normal_secant(
        case.fluid.density, case.cable.diameter, w * math.cos(phi), -w * math.sin(phi)
    )
    c_s = secant * w * math.cos(phi) - f_t
    first = _clamped_modes(mass, secant, c_s, tension, length, modes=(1,))[0]
    mode = problem.characteristic("lateral").mode_shape(first)
    s = mode.arc_length
    shape = np.abs(mode.cable[:, 0]) / np.exp(c_s / (2 * tension) * s)
    shape /= shape.max()
    np.testing.assert_allclose(shape, np.abs(np.sin(np.pi * s / length)), atol=1e-6)
    assert len(s) >= 32
    assert np.max(np.abs(mode.body)) < 1e-6  # the body hardly moves
