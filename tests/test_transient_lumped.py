"""The lumped-mass engine (issue 11, first part): the discretisation, the exactness of its
Newton matrix, its static equilibrium against the continuous statics, runs that must stay
still or settle on the statics, the towed manoeuvre against Vaz & Patel's linked-element
model, the result, and bad input.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

import cablebody as cb
from cablebody.errors import InputError
from cablebody.line import line_of
from cablebody.transient.lumped import HarmonicMotion, LumpedLine, LumpedSettings, simulate
from cablebody.transient.lumped.assembly import LineSystem
from cablebody.transient.lumped.loads import seabed_load
from cablebody.verbs import EquilibriumMismatchError, UnknownOptionError

from conftest import EXAMPLES


def example(name: str):
    return cb.load_case(EXAMPLES / f"{name}.toml")


# ----------------------------------------------------------------------------- the nodes
@pytest.mark.parametrize("name", ["lazy_wave_floats", "chain_polyester_chain_mooring"])
def test_every_joint_and_attachment_is_a_node(name):
    line = line_of(example(name))
    model = LumpedLine.from_line(line, LumpedSettings(elements=50))
    for s in line.breaks:
        assert np.min(np.abs(model.node_s - s)) == 0.0
    # elements equal within each stretch, in proportion to its length (at least one)
    edges = np.concatenate([[0.0], line.breaks, [line.length]])
    for low, high in itertools.pairwise(edges):
        inside = model.length[(model.element_s > low) & (model.element_s < high)]
        assert inside.size == max(1, round(50 * (high - low) / line.length))
        np.testing.assert_allclose(inside, (high - low) / inside.size, rtol=1e-12)


# ----------------------------------------------------------------------------- the matrix
def _jacobian_cases():
    """Lines whose every load has its exact derivative in the Newton matrix (the friction's
    direction and the current's shear are left out by design, so none has them)."""
    tethered = example("aerostat_tethered")
    floats = example("lazy_wave_floats").replace(
        {"seabed.friction": 0.0, "fluid.current": {"speed": 0.3, "heading": 180.0}}
    )
    return {
        "chain in current": example("chain_mooring_current"),
        "seabed, no friction": example("mooring_two_point_seabed").replace(
            {"seabed.friction": 0.0}
        ),
        "inextensible towed": example("hopland_HA_1.235"),
        "tethered body": tethered,
        "floats, 3D current": floats.replace({"fluid.current.heading": 150.0}),
        "axial damping, body": example("cross_current_tow").replace(
            {"fluid.current": {"speed": 0.5, "heading": 100.0}}
        ),
    }


@pytest.mark.parametrize("name", list(_jacobian_cases()))
def test_newton_matrix_is_the_derivative_of_the_residual(name):
    """Against central differences of the residual (step 1e-6 of each unknown's scale:
    truncation ~1e-12, round-off ~1e-10 of the entries), at a random state where elements
    are taut, slack, held and free, nodes on and off the seabed; 1e-6 of the largest entry
    allows for both."""
    case = _jacobian_cases()[name]
    settings = LumpedSettings(elements=6, axial_damping=2e4 if "damping" in name else 0.0)
    model = LumpedLine.from_line(line_of(case), settings)
    system = LineSystem(model, settings)
    rng = np.random.default_rng(7)
    n = model.elements
    position = np.linspace(0, 1, n + 1)[:, None] * np.array([0.7, 0.1, 0.7]) * model.node_s[-1]
    position += rng.normal(size=position.shape)
    if model.seabed is not None:
        position[:, 2] = model.seabed + rng.normal(size=n + 1) * 0.01
    velocity = rng.normal(size=position.shape) * 0.3
    tension = np.abs(rng.normal(size=n)) * 1e4 + 10.0
    frame_velocity = np.array([0.2, 0.1, 0.0])
    c_acc, c_vel = 3.0, 0.7
    layout = system.layout

    def residual(x):
        q, t = layout.split(x)
        # velocity and acceleration follow the positions as in a step: dv/dq = c_v, da/dq = c_a
        v = velocity + c_vel * (q - position)
        a = c_acc * (q - position)
        return system.evaluate(q, v, a, t, frame_velocity, np.zeros(3), c_acc, c_vel, 1e4).residual

    x0 = layout.join(position, tension)
    ev = system.evaluate(
        position,
        velocity,
        np.zeros_like(position),
        tension,
        frame_velocity,
        np.zeros(3),
        c_acc,
        c_vel,
        1e4,
    )
    exact = layout.dense(ev.banded)
    numeric = np.empty_like(exact)
    for j in range(x0.size):
        h = 1e-6 * max(1.0, abs(x0[j]))
        up, down = x0.copy(), x0.copy()
        up[j] += h
        down[j] -= h
        numeric[:, j] = (residual(up) - residual(down)) / (2 * h)
    free = np.ones(x0.size, bool)
    free[layout.fixed_rows] = False
    assert np.max(np.abs(exact - numeric)[free]) <= 1e-6 * np.max(np.abs(numeric))


def test_seabed_friction_is_coulomb_regularised_and_its_derivative_exact():
    """A node sliding at 0.5 m/s along and 0.2 m/s across the line, 1 mm into the seabed:
    the normal force is k delta A, the friction mu N (lateral: ratio mu N) against each slip
    component within (slip / v)^2 / 2 (the regularisation), and the velocity derivative
    agrees with central differences to 1e-7 of its size."""
    k, c, mu, ratio, slip, area = 3e6, 3e5, 0.6, 1.5, 1e-3, 2.0
    axis = np.array([[1.0, 0.0, 0.0]])
    position = np.array([[0.0, 0.0, -1e-3]])
    velocity = np.array([[0.5, 0.2, 0.0]])

    def load(v):
        return seabed_load(
            0.0, k, c, np.array([mu]), ratio, slip, np.array([area]), axis, position, v
        )

    force, _, d_velocity = load(velocity)
    normal = k * 1e-3 * area
    assert force[0, 2] == pytest.approx(normal, rel=1e-12)
    assert force[0, 0] == pytest.approx(-mu * normal, rel=(slip / 0.5) ** 2)
    assert force[0, 1] == pytest.approx(-ratio * mu * normal, rel=(slip / 0.2) ** 2)
    numeric = np.empty((3, 3))
    for j in range(3):
        step = np.zeros((1, 3))
        step[0, j] = 1e-7
        numeric[:, j] = (load(velocity + step)[0][0] - load(velocity - step)[0][0]) / 2e-7
    np.testing.assert_allclose(d_velocity[0], numeric, atol=1e-7 * np.max(np.abs(numeric)))


# ----------------------------------------------------------------------------- statics
@pytest.mark.parametrize(
    "name",
    ["chain_catenary", "chain_mooring_current", "towed_body", "cross_current_tow"],
)
def test_static_state_converges_on_the_statics_as_one_over_n_squared(name):
    """The lumped model's own equilibrium against ``cb.statics`` (closed-form catenary;
    shooting in a current; a towed body; a towed body trailing out of the x-z plane in a
    veering current, in 3D): the top tension's error falls by 4 (3.6 to 4.4) each time the
    elements double, and is below the issue's 1e-4 at 160 elements."""
    case = example(name)
    exact = cb.statics(case).top_tension
    errors = []
    for n in (20, 40, 80, 160):
        result = simulate(case, 1e-3, elements=n)
        errors.append(abs(result.top_tension[0] / exact - 1))
    ratios = np.array(errors[:-1]) / np.array(errors[1:])
    assert np.all((ratios > 3.6) & (ratios < 4.4)), ratios
    assert errors[-1] < 1e-4


@pytest.mark.parametrize(
    ("name", "changes"),
    [
        ("depressor_towfish", {}),
        (
            "chain_polyester_chain_mooring",
            {f"cable.sections.{i}.friction": 0.0 for i in (0, 2)} | {"seabed.friction": 0.0},
        ),
    ],
)
def test_composite_lines_match_the_statics_with_enough_elements(name, changes):
    """Composite lines at 160 elements, against the composite statics: the two-body tow
    (tether, depressor, tow cable, towfish) and the chain-polyester-chain mooring in a
    crossing current, on a frictionless seabed (friction holds no force at rest in the time
    domain): top force within 1e-4 of the top tension, component by component (the
    touchdown inside an element makes the mooring's error O(1/n), 2.5e-5 here)."""
    case = example(name).replace(changes) if changes else example(name)
    statics = cb.statics(case)
    result = simulate(case, 1e-3, elements=160, equilibrium=statics)
    expected = statics.top_tension * statics.tangent[-1]
    np.testing.assert_allclose(result.top_force[0], expected, atol=1e-4 * statics.top_tension)


def test_top_force_is_the_pull_along_the_statics_top_tangent():
    """At rest the pull of the fairlead on the line is the statics' top tension along the
    top tangent (to the 1/n^2 discretisation error, 2.5e-4 at 40 elements)."""
    case = example("chain_catenary")
    statics = cb.statics(case)
    pull = simulate(case, 1e-3, elements=40).top_force[0]
    expected = statics.top_tension * np.array(
        [math.cos(statics.top_angle), 0.0, math.sin(statics.top_angle)]
    )
    np.testing.assert_allclose(pull, expected, atol=4e-4 * statics.top_tension)


@pytest.mark.parametrize(
    "name",
    [
        "chain_mooring_current",
        "towed_body",
        "aerostat_tethered",
        "lazy_wave_floats",
        "chain_polyester_chain_mooring",
        "depressor_towfish",
        "hopland_HA_1.235",
    ],
)
def test_a_run_with_no_motion_stays_still(name):
    """Started from its discrete static equilibrium, a line with nothing moving drifts less
    than 1e-6 of its length in 100 s (the brief's criterion)."""
    case = example(name)
    result = simulate(case, 100.0, elements=30)
    drift = np.max(np.abs(result.position - result.position[0]))
    assert drift < 1e-6 * line_of(case).length


def test_moved_fairlead_settles_on_the_statics_at_its_new_place():
    """The chain in a current, its fairlead moved 6 m out and 2 m down over 20 s: after
    200 s the top tension is the statics' at the new fairlead within the issue's 1e-4 (80
    elements: discretisation 3.7e-5), and the lumped model's own equilibrium there within
    1e-6 (settled)."""
    case = example("chain_mooring_current")
    start, end, ramp = np.array([0.0, 0.0, -10.0]), np.array([6.0, 0.0, -12.0]), 20.0

    def motion(t):
        x = min(max(t / ramp, 0.0), 1.0)
        shape = x**3 * (10 - 15 * x + 6 * x**2)
        rate = 30 * x**2 * (1 - x) ** 2 / ramp
        curvature = 60 * x * (1 - x) * (1 - 2 * x) / ramp**2
        return start + shape * (end - start), rate * (end - start), curvature * (end - start)

    moved = case.replace({"ends.fairlead": [6.0, -12.0]})
    result = simulate(case, 200.0, elements=80, motion=motion, rtol=1e-5)
    final = result.top_tension[-1]
    assert final == pytest.approx(cb.statics(moved).top_tension, rel=1e-4)
    assert final == pytest.approx(simulate(moved, 1e-3, elements=80).top_tension[0], rel=1e-6)


# ----------------------------------------------------------------------------- towed
@pytest.fixture(scope="module")
def manoeuvre():
    """Vaz & Patel's HA manoeuvre (inextensible cable, 0.566 -> 1.235 m/s), 20 elements:
    the ship's frame accelerates, the lumped model is integrated in it."""
    case = example("hopland_HA_accelerating_linear")
    profile = case.tow.speed_profile

    def frame(t):
        return (
            np.array([float(profile.speed(t)), 0.0, 0.0]),
            np.array([float(profile.acceleration(t)), 0.0, 0.0]),
        )

    return case, simulate(case, 1200.0, elements=20, frame=frame, output_interval=5.0)


def test_towed_manoeuvre_agrees_with_the_linked_element_model(manoeuvre):
    """The same lumping (half of each element's loads at its pins, inextensible links) by
    another formulation and integrator (``cb.transient``: link angles, Radau): the top
    tension histories agree within 1e-3 of the final tension (each integrator's error at
    its tolerance, rtol 1e-4 here)."""
    case, result = manoeuvre
    reference = cb.transient(case, elements=20, end_time=1200.0, output_interval=5.0)
    assert np.allclose(reference.time, result.time)
    difference = np.max(np.abs(result.top_tension - reference.top_tension))
    assert difference < 1e-3 * reference.top_tension[-1]


def test_towed_manoeuvre_ends_on_the_statics_at_the_final_speed(manoeuvre):
    """After the manoeuvre the cable settles on the statics at 1.235 m/s: an inextensible
    lumped line straight in a uniform stream is exact for any n, so within 1e-4."""
    case, result = manoeuvre
    final = cb.statics(case.replace({"tow.speed": "1.235 m/s"}))
    assert result.top_tension[-1] == pytest.approx(final.top_tension, rel=1e-4)
    assert not result.snap_events and not result.slack_events


# ----------------------------------------------------------------------------- the result
def test_result_is_frozen_and_its_dataset_labelled(tmp_path):
    case = example("lazy_wave_floats")
    top = line_of(case).top
    result = simulate(
        case, 20.0, elements=40, motion=HarmonicMotion(tuple(top), (0.3, 0, 0.2), 0.6, ramp=5)
    )
    with pytest.raises(ValueError):
        result.position[0, 0, 0] = 1.0
    summary = result.summary()
    assert summary["max_tension"] >= summary["max_top_tension"]
    assert summary["min_seabed_clearance"] < 0  # the grounded stretch rests in the seabed
    assert len(result.joints) == 12 and result.joint_tension.shape == (len(result.time), 12, 2)
    # across a float the tension changes by at most its net force (11.3 kN lift at rest)
    lift = -line_of(case).attachments[0].net_weight
    jump = np.abs(result.joint_tension[0, :, 1] - result.joint_tension[0, :, 0])
    assert np.all(jump <= lift * (1 + 1e-9)) and np.all(jump > 0.1 * lift)
    dataset = result.to_dataset()
    for name, variable in {**dataset.data_vars, **dataset.coords}.items():
        assert "units" in variable.attrs, name
    np.testing.assert_array_equal(dataset["top_tension_z"], result.top_force[:, 2])
    from cablebody.io.datasets import read_netcdf, write_netcdf

    write_netcdf(dataset, tmp_path / "run.nc")
    np.testing.assert_array_equal(read_netcdf(tmp_path / "run.nc")["z"], dataset["z"])


def test_seabed_penetration_of_a_resting_line_is_its_weight_over_the_contact_stiffness():
    """A grounded stretch rests where its weight meets the contact: delta = w' / (k d)."""
    case = example("mooring_two_point_seabed").replace({"seabed.friction": 0.0})
    line = line_of(case)
    section = line.sections[0]
    result = simulate(case, 1e-3, elements=60)
    expected = section.weight_in_fluid / (LumpedSettings().seabed_stiffness * section.diameter)
    assert result.min_seabed_clearance == pytest.approx(-expected, rel=1e-6)


# ----------------------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    ("options", "field"),
    [
        ({"elements": 0}, "elements"),
        ({"rtol": 0.5}, "rtol"),
        ({"rho_inf": 1.5}, "rho_inf"),
        ({"seabed_stiffness": -1.0}, "seabed_stiffness"),
        ({"axial_damping": 1.0, "axial_damping_ratio": 0.1}, "axial_damping_ratio"),
        ({"output_interval": 0.0}, "output_interval"),
    ],
)
def test_bad_settings_are_one_line_errors_naming_the_field(options, field):
    with pytest.raises(InputError, match=rf"^{field}: "):
        LumpedSettings(**options)


def test_bad_runs_are_one_line_input_errors():
    case = example("chain_catenary")
    with pytest.raises(InputError, match=r"^duration: "):
        simulate(case, -1.0)
    with pytest.raises(InputError, match=r"^motion: "):
        simulate(case, 1.0, motion=lambda t: (np.zeros(2), np.zeros(3)))
    with pytest.raises(InputError, match=r"^motion: a tethered"):
        simulate(example("aerostat_tethered"), 1.0, motion=lambda t: (np.zeros(3),) * 2)
    with pytest.raises(InputError, match=r"^simulate: "):
        simulate(case, 1.0, settings=LumpedSettings(), elements=4)
    with pytest.raises(UnknownOptionError, match=r"^simulate: unknown option 'element'"):
        simulate(case, 1.0, element=4)
    with pytest.raises(EquilibriumMismatchError):
        simulate(case, 1.0, equilibrium=cb.statics(example("chain_mooring_current")))
