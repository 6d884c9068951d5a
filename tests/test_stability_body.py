"""The rigid body's linearised equations: axis conversion, frames, closed-form pendulums.

Independent references: the one CR-2021 Appendix formula the scan kept whole; the same
body described in wind axes and in DeLaurier's body axes (two routes through the code that
share nothing but the physics); the mirror image of a case (stream the other way); and
pendulums in still air whose frequencies are known in closed form.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import cablebody as cb
from cablebody.bodies.axes import (
    delaurier_theta0,
    inertia_tensor,
    wind_to_body,
    wind_to_body_rotation,
)
from cablebody.bodies.derivatives import StabilityDerivatives
from cablebody.case import case_from_dict
from cablebody.stability import StabilityInputError, StabilityProblem, stability
from cablebody.stability.body import linear_body

EXAMPLES = Path(__file__).parent.parent / "examples"
KITE = EXAMPLES / "delaurier_kite.toml"


def test_appendix_formula_for_c_x_u():
    """CR-2021 Appendix: C_X_u = C_xu cos^2 + C_zw sin^2 - (C_xw + C_zu) sin cos (exact)."""
    wind = StabilityDerivatives(C_X_u=-0.18, C_Z_alpha=-4.2, C_X_alpha=0.26, C_Z_u=-1.5)
    theta0 = -0.579
    body = wind_to_body(wind, theta0)
    c, s = math.cos(theta0), math.sin(theta0)
    expected = -0.18 * c * c + -4.2 * s * s - (0.26 + -1.5) * s * c
    assert body.C_X_u == pytest.approx(expected, rel=1e-14)


def test_conversion_is_a_rotation_about_y():
    """Rolling moment per sideslip in body axes is -C_l_beta cos + C_n_beta sin (the
    fragment the scan kept of the Appendix's lateral formulas), and the pitch derivatives,
    about the unchanged y axis, are unchanged."""
    wind = StabilityDerivatives(C_l_beta=-0.2, C_n_beta=0.3, C_m_q=-17.1, C_m_alpha=-1.0)
    theta0 = 0.4
    body = wind_to_body(wind, theta0)
    c, s = math.cos(theta0), math.sin(theta0)
    assert body.C_l_beta == pytest.approx(0.2 * c + 0.3 * s, rel=1e-14)
    assert body.C_m_q == pytest.approx(-17.1, rel=1e-14)
    rotation = wind_to_body_rotation(theta0)
    np.testing.assert_allclose(rotation @ rotation.T, np.eye(3), atol=1e-15)
    assert np.linalg.det(rotation) == pytest.approx(1.0)


def _kite_data() -> dict:
    import tomllib

    return tomllib.loads(KITE.read_text())


def test_wind_and_body_axes_give_the_same_equations():
    """The kite's derivatives and inertia converted to DeLaurier's body axes (Appendix)
    and entered as such give the same body matrices to 1e-12 (rounding)."""
    data = _kite_data()
    wind_case = case_from_dict(data)
    rigid = wind_case.body.rigid
    eq = cb.statics(wind_case)
    theta0 = delaurier_theta0(30 * 0.3048, rigid.axis_angle)
    rotation = wind_to_body_rotation(theta0)
    inertia = rotation @ inertia_tensor(rigid) @ rotation.T
    body_axes = dict(data)
    body_axes["body"] = dict(data["body"])
    body_axes["body"].update(
        {
            "axes": "body",
            "inertia": {
                "xx": inertia[0, 0],
                "yy": inertia[1, 1],
                "zz": inertia[2, 2],
                "xz": -inertia[0, 2],
            },
            "derivatives": wind_to_body(rigid.derivatives, theta0).model_dump(),
        }
    )
    body_case = case_from_dict(body_axes)
    a = linear_body(eq).coefficients
    b = linear_body(cb.statics(body_case)).coefficients
    np.testing.assert_allclose(b, a, rtol=0, atol=1e-12 * np.max(np.abs(a)))


def test_mirror_image_has_the_same_roots():
    """The kite in a stream along -x, flying the other way: the same roots (1e-9)."""
    data = _kite_data()
    mirrored = dict(data)
    mirrored["fluid"] = dict(data["fluid"], current="-30 ft/s")
    mirrored["body"] = dict(data["body"], axis_angle=math.pi - 0.579)
    one = stability(case_from_dict(data), modes=False)
    two = stability(case_from_dict(mirrored), modes=False)
    for family in ("longitudinal", "lateral"):
        a, b = one.family(family).growth_rates, two.family(family).growth_rates
        assert len(a) == len(b) > 0
        np.testing.assert_allclose(np.sort_complex(b), np.sort_complex(a), rtol=1e-9)


def _balloon_in_still_air(attachment: float = 0.0) -> cb.Case:
    """A buoyant sphere-like body on a short light line in still air: pendulums only."""
    return case_from_dict(
        {
            "fluid": {"density": 1.2},
            "cable": {"length": 5.0, "diameter": 1e-3, "mass_per_length": 1e-6},
            "body": {
                "mass": 2.0,
                "buoyancy": 50.0,
                "inertia": {"xx": 0.3, "yy": 0.5, "zz": 0.7},
                "attachment": attachment,
                "axis_angle": math.pi / 2,
                "buoyancy_centre": 0.2,
            },
            "tether": {"anchor": [0.0, 0.0]},
            "stability": {"model": "light-cable"},
        }
    )


def test_pendulums_in_still_air_light_cable():
    """Attachment at the mass centre: sway and surge are string pendulums
    ``omega^2 = T / (m L)``, roll and pitch buoyancy pendulums ``omega^2 = B R_B / I``,
    yaw free (a double zero). Closed form, to 1e-10."""
    case = _balloon_in_still_air()
    result = stability(case)
    tension = 50.0 - 2.0 * 9.81  # the light line's weight is 5e-6 N (1e-7 relative)
    line = 5.0
    sway = math.sqrt(cb.statics(case).top_tension / (2.0 * line))
    assert sway == pytest.approx(math.sqrt(tension / (2.0 * line)), rel=1e-6)
    roll, pitch = math.sqrt(50.0 * 0.2 / 0.3), math.sqrt(50.0 * 0.2 / 0.5)
    lateral = sorted(r.imag for r in result.lateral if r.imag > 1e-9)
    longitudinal = sorted(r.imag for r in result.longitudinal if r.imag > 1e-9)
    np.testing.assert_allclose(lateral, sorted([sway, roll]), rtol=1e-10)
    np.testing.assert_allclose(longitudinal, sorted([sway, pitch]), rtol=1e-10)
    assert all(abs(r.real) < 1e-9 * sway for r in result.lateral)


def test_compound_pendulum_with_offset_attachment():
    """Attachment R_a below the mass centre, light vertical line, still air: the lateral
    sway-roll pair is the double pendulum ``det([[m w^2 - k, -k R], [-k R, I w^2 - k R^2
    - B (R + R_B)... ]])``, written here from scratch (k = T/L) and solved by numpy."""
    r_a = 0.4
    case = _balloon_in_still_air(attachment=r_a)
    eq = cb.statics(case)
    t, line, m, i_xx, b, r_b = eq.top_tension, 5.0, 2.0, 0.3, 50.0, 0.2
    k = t / line
    # Coordinates: sway y of the mass centre and roll phi about x. The attachment point
    # (R_a below) moves by y + R_a phi; the cable pulls it back with -k (y + R_a phi).
    # Moments about the mass centre: the cable force at R_a below gives -k R_a (y + R_a
    # phi); buoyancy B at R_B above gives -B R_B phi; the tension T at the attachment
    # point, turned with the body, gives -T R_a phi.
    stiffness = np.array([[k, k * r_a], [k * r_a, k * r_a**2 + b * r_b + t * r_a]])
    mass = np.diag([m, i_xx])
    omega2 = np.sort(np.linalg.eigvals(np.linalg.solve(mass, stiffness)).real)
    expected = np.sqrt(omega2)
    found = sorted(r.imag for r in stability(case).lateral if r.imag > 1e-9)
    np.testing.assert_allclose(found, expected, rtol=1e-10)


def test_a_case_without_rigid_data_is_a_one_line_input_error():
    case = cb.load_case(EXAMPLES / "kite_tethered.toml")
    with pytest.raises(StabilityInputError, match=r"inertia"):
        StabilityProblem.from_case(case)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"span": None}, "span"),
        ({"chord": None}, "chord"),
        ({"axis_angle": 30.0}, "degrees"),
        ({"inertia": {"xx": 1.0, "yy": 1.0, "zz": 3.0}}, "triangle"),
        ({"inertia": {"xx": 1.0, "yy": 1.0, "zz": 1.0, "xz": 2.0}}, "positive definite"),
        ({"derivatives": {"C_Z_alfa": 1.0}}, "C_Z_alpha"),
    ],
)
def test_rigid_body_checks_its_input(change, message):
    data = _kite_data()
    body = dict(data["body"])
    for key, value in change.items():
        if value is None:
            body.pop(key)
        else:
            body[key] = value
    data["body"] = body
    with pytest.raises(cb.CaseError, match=message):
        case_from_dict(data, source="kite.toml")


@pytest.mark.parametrize("model", ["light-cable", "cable"])
def test_pendulum_on_an_extensible_line_uses_the_stretched_length(model):
    """EA = 1000 N under about 30 N (3 % strain): sway is the string pendulum
    ``omega^2 = T / (m l)`` with the stretched length ``l = L (1 + T/EA)`` (issue 12: the
    light-cable model used ``L``, an error of T/EA in omega^2), and heave the axial spring
    ``omega^2 = (EA / L) / m``. The light-cable model to 1e-10 (closed form); the full
    model, whose light line has a little mass and drag, to 1e-4."""
    case = _balloon_in_still_air().replace(
        {"cable.axial_stiffness": 1000.0, "stability.model": model}
    )
    tension = cb.statics(case).top_tension
    stretched = 5.0 * (1 + tension / 1000.0)
    sway = math.sqrt(tension / (2.0 * stretched))
    heave = math.sqrt(1000.0 / 5.0 / 2.0)
    tolerance = 1e-10 if model == "light-cable" else 1e-4
    lateral = [r.imag for r in stability(case).lateral if r.imag > 1e-9]
    longitudinal = [r.imag for r in stability(case).longitudinal if r.imag > 1e-9]
    assert min(abs(w - sway) for w in lateral) < tolerance * sway
    assert min(abs(w - heave) for w in longitudinal) < tolerance * heave
    # The unstretched length would be off by the strain, far outside the tolerance.
    assert abs(math.sqrt(tension / (2.0 * 5.0)) - sway) > 100 * tolerance * sway


@pytest.mark.parametrize("model", ["light-cable", "cable"])
def test_undamped_and_free_motions_are_neutral_not_decided_by_round_off(model):
    """Still air, no drag: the pendulums are undamped and yaw is free (a double zero). The
    full model finds their real parts at round-off (+2e-29, -6e-25, ...), which the sign
    alone would call unstable or stable at random (issue 12): every root is within the
    neutral tolerance, and each family's verdict is "neutral" (not stable, not unstable),
    in the JSON summary too."""
    result = stability(_balloon_in_still_air().replace({"stability.model": model}))
    for name in ("longitudinal", "lateral"):
        family = result.family(name)
        assert len(family.neutral) == len(family) > 0
        assert family.verdict == "neutral" and not family.stable
        summary = family.summary()
        assert summary["verdict"] == "neutral" and summary["neutral_roots"] == len(family)
    assert result.verdict == "neutral"


def test_a_damped_body_is_stable_or_unstable_by_its_margin():
    """DeLaurier's kite at his test length: damped roots, well clear of the axis, so the
    verdict is the sign of the margin (none neutral)."""
    result = stability(cb.load_case(EXAMPLES / "delaurier_kite.toml"))
    for name in ("longitudinal", "lateral"):
        family = result.family(name)
        assert not family.neutral
        assert family.verdict == ("stable" if family.margin < 0 else "unstable")


def test_added_mass_given_twice_is_warned():
    """The balloon example carries its added mass in C_X_udot, C_Z_alphadot, C_Y_betadot;
    a [body] added_mass on top would count it twice: one warning naming both. Without the
    overlap (the example as given), no warning."""
    import warnings

    from cablebody.stability.body import AddedMassWarning

    case = cb.load_case(EXAMPLES / "tethered_balloon_stability.toml")
    with warnings.catch_warnings():
        warnings.simplefilter("error", AddedMassWarning)
        StabilityProblem.from_case(case).model("lateral")
    doubled = case.replace({"body.added_mass": "50 kg"})
    with pytest.warns(AddedMassWarning, match=r"50 kg.*C_X_udot, C_Z_alphadot, C_Y_betadot"):
        StabilityProblem.from_case(doubled).model("lateral")
