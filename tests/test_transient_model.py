"""The linked-element model: its algebra against a dense solve written from first
principles, its tension solver, Jacobian, exact steady tow, and linear cost in n.

The reference in ``dense_dynamics`` builds the node balances and link constraints of
docs/theory/transient.md (T1-T4, T9) as one dense linear system with 2x2 mass matrices,
without the complex-number form, the tridiagonal elimination or any of the model's code.
"""

from __future__ import annotations

import math
import tracemalloc

import numpy as np
import pytest

import cablebody as cb
from cablebody.case import case_from_dict
from cablebody.transient import transient
from cablebody.transient.equilibrium import discrete_equilibrium, statics_seed
from cablebody.transient.model import LinkedElementModel
from cablebody.transient.tridiagonal import solve_link_tensions

HA_CABLE = {
    "length": "300 m",
    "diameter": "33.2 mm",
    "weight_in_air": "26.49 N/m",
    "weight_in_water": "17.76 N/m",
    "drag": {"law": "normal-tangential", "normal": 1.649, "tangential": 0.01},
}


def towed(speed=0.566, body=None, current=0.0, cable=HA_CABLE) -> cb.Case:
    data = {
        "fluid": {"density": 1025.0, "current": current},
        "cable": cable,
        "tow": {"speed": speed},
    }
    if body is not None:
        data["body"] = body
    return case_from_dict(data)


SHEARED = {"depth": [0.0, 100.0, 400.0], "speed": [0.3, 0.1, 0.0]}
BODY = {
    "mass": 400.0,
    "volume": 0.1,
    "drag_coefficient": 0.8,
    "reference_area": 0.3,
    "lift_coefficient": -0.4,
    "added_mass": 150.0,
}
CASES = {
    "HA": towed(),
    "HA-accelerating": towed(
        {"profile": "linear", "initial": 0.566, "final": 1.235, "duration": 120}
    ),
    "body-in-shear": towed(1.0, body=BODY, current=SHEARED),
    "hoerner": towed(1.0, cable={**HA_CABLE, "drag": {"law": "hoerner", "C_a0": 0.035, "K": 1.15}}),
}


def dense_dynamics(case: cb.Case, t: float, angle: np.ndarray, rate: np.ndarray):
    """Angular accelerations, link tensions and the ship's pull by one dense solve."""
    fluid = case.fluid
    props = case.cable.properties(fluid.density, fluid.gravity)
    n = angle.size
    length = props.length / n
    speed = case.tow.speed_profile.speed(t)
    accel = case.tow.speed_profile.acceleration(t)
    tangents = np.column_stack([np.cos(angle), np.sin(angle)])
    normals = np.column_stack([-np.sin(angle), np.cos(angle)])
    nodes = np.zeros((n + 1, 2))
    velocity = np.zeros((n + 1, 2))
    nodes[0] = case.tow.point
    velocity[0] = (speed, 0.0)
    for e in range(n):
        nodes[e + 1] = nodes[e] - length * tangents[e]
        velocity[e + 1] = velocity[e] - length * rate[e] * normals[e]
    loads = np.zeros((n, 2))
    for e in range(n):
        mid_v = 0.5 * (velocity[e] + velocity[e + 1])
        mid_z = 0.5 * (nodes[e, 1] + nodes[e + 1, 1])
        water = np.array([float(fluid.current_at(mid_z)), 0.0]) - mid_v
        f_t, f_n = case.cable.drag.loads(
            fluid.density, props.diameter, water @ tangents[e], water @ normals[e]
        )
        weight = np.array([0.0, length * props.weight_in_fluid])
        loads[e] = length * (f_t * tangents[e] + f_n * normals[e]) - weight
    masses = []
    forces = []
    for q in range(1, n + 1):
        adjacent = [q - 1] + ([q] if q < n else [])
        mass = sum(0.5 * props.mass_per_length * length * np.eye(2) for _ in adjacent)
        mass = mass + sum(
            0.5 * props.added_mass_per_length * length * np.outer(normals[e], normals[e])
            for e in adjacent
        )
        force = sum(0.5 * loads[e] for e in adjacent)
        if q == n and case.body is not None:
            body = case.body
            mass = mass + (
                body.weight_in_air(fluid.gravity) / fluid.gravity + (body.added_mass or 0.0)
            ) * np.eye(2)
            stream = np.array([float(fluid.current_at(nodes[n, 1])), 0.0]) - velocity[n]
            w = np.linalg.norm(stream)
            q_area = 0.5 * fluid.density * body.reference_area * w * w
            across = np.sign(stream[0]) * np.array([-stream[1], stream[0]]) / w
            force = force + body.drag_coefficient * q_area * stream / w
            force = force + body.lift_coefficient * q_area * across
            net = body.buoyancy_force(fluid.density, fluid.gravity) - body.weight_in_air(
                fluid.gravity
            )
            force = force + np.array([0.0, net])
        masses.append(mass)
        forces.append(force)
    # Unknowns: a_1..a_n (2n), T_0..T_{n-1} (n).
    size = 3 * n
    matrix = np.zeros((size, size))
    rhs = np.zeros(size)
    for q in range(1, n + 1):
        rows = slice(2 * (q - 1), 2 * q)
        matrix[rows, rows] = masses[q - 1]
        matrix[rows, 2 * n + q - 1] = -tangents[q - 1]
        if q < n:
            matrix[rows, 2 * n + q] = tangents[q]
        rhs[rows] = forces[q - 1]
    for e in range(n):
        row = 2 * n + e
        if e >= 1:
            matrix[row, 2 * (e - 1) : 2 * e] = tangents[e]
        matrix[row, 2 * e : 2 * e + 2] = -tangents[e]
        rhs[row] = -length * rate[e] ** 2 - (tangents[e, 0] * accel if e == 0 else 0.0)
    solution = np.linalg.solve(matrix, rhs)
    node_accel = np.vstack([[accel, 0.0], solution[: 2 * n].reshape(n, 2)])
    tension = solution[2 * n :]
    angular = np.array(
        [normals[e] @ (node_accel[e] - node_accel[e + 1]) / length for e in range(n)]
    )
    top_mass = 0.5 * props.mass_per_length * length * np.eye(2) + 0.5 * (
        props.added_mass_per_length * length * np.outer(normals[0], normals[0])
    )
    pull = top_mass @ node_accel[0] + tension[0] * tangents[0] - 0.5 * loads[0]
    return angular, tension, pull


@pytest.mark.parametrize("name", list(CASES))
@pytest.mark.parametrize("n", [1, 2, 7])
def test_dynamics_match_a_dense_solve(name, n):
    """Random angles and rates, t inside the ramp: agreement to 1e-10 (rounding)."""
    case = CASES[name]
    rng = np.random.default_rng(n)
    angle = 0.9 + 0.3 * rng.standard_normal(n)
    rate = 0.05 * rng.standard_normal(n)
    model = LinkedElementModel.from_case(case, n)
    got = model.dynamics(90.0, angle[:, None], rate[:, None])
    angular, tension, pull = dense_dynamics(case, 90.0, angle, rate)
    scale = np.max(np.abs(tension))
    np.testing.assert_allclose(got.tension[:, 0], tension, rtol=1e-10, atol=1e-12 * scale)
    np.testing.assert_allclose(
        got.angular_acceleration[:, 0], angular, rtol=1e-9, atol=1e-12 * np.max(np.abs(angular))
    )
    np.testing.assert_allclose([got.top_force_x[0], got.top_force_z[0]], pull, rtol=1e-10)


@pytest.mark.parametrize("n", [1, 2, 5, 64])
@pytest.mark.parametrize("columns", [1, 3])
def test_tension_solver_matches_a_dense_solve(n, columns):
    """Both paths (LAPACK dptsv for one column, the vectorised recursion for several)."""
    rng = np.random.default_rng(n + columns)
    off = -rng.uniform(0.1, 1.0, (n - 1, columns))
    diagonal = rng.uniform(2.0, 3.0, (n, columns))
    rhs = rng.standard_normal((n, columns))
    got = solve_link_tensions(diagonal, off, rhs)
    for k in range(columns):
        dense = np.diag(diagonal[:, k]) + np.diag(off[:, k], 1) + np.diag(off[:, k], -1)
        np.testing.assert_allclose(
            got[:, k], np.linalg.solve(dense, rhs[:, k]), rtol=1e-12, atol=1e-12
        )


@pytest.mark.parametrize("name", list(CASES))
def test_vectorised_and_single_states_agree(name):
    model = LinkedElementModel.from_case(CASES[name], 6)
    rng = np.random.default_rng(0)
    states = np.vstack(
        [0.9 + 0.2 * rng.standard_normal((6, 4)), 0.01 * rng.standard_normal((6, 4))]
    )
    together = model.rhs(100.0, states)
    apart = np.column_stack([model.rhs(100.0, states[:, k].copy()) for k in range(4)])
    np.testing.assert_allclose(together, apart, rtol=1e-13, atol=1e-15)


@pytest.mark.parametrize("name", list(CASES))
def test_jacobian_matches_central_differences(name):
    """Forward differences (step 1.5e-8) against central ones (step 1e-5): 1e-5 of the
    largest entry (the forward difference is first order)."""
    model = LinkedElementModel.from_case(CASES[name], 5)
    rng = np.random.default_rng(1)
    state = np.concatenate([0.9 + 0.2 * rng.standard_normal(5), 0.02 * rng.standard_normal(5)])
    jacobian = model.jacobian(100.0, state)
    step = 1e-5
    central = np.column_stack(
        [
            (model.rhs(100.0, state + step * unit) - model.rhs(100.0, state - step * unit))
            / (2 * step)
            for unit in np.eye(state.size)
        ]
    )
    np.testing.assert_allclose(jacobian, central, atol=1e-5 * np.abs(central).max())


def critical_angle(case: cb.Case, speed: float) -> float:
    """Vaz & Patel eq. 13a: cos(theta) = sqrt(1 + (H/V)^4/4) - (H/V)^2/2."""
    props = case.cable.properties(case.fluid.density, case.fluid.gravity)
    ratio = (
        2
        * props.weight_in_fluid
        / (case.fluid.density * case.cable.drag.normal * props.diameter)
        / speed**2
    )
    return math.acos(math.sqrt(1 + ratio**2 / 4) - ratio / 2)


@pytest.mark.parametrize("n", [1, 5, 37, 300])
@pytest.mark.parametrize("speed", [0.463, 1.286])
def test_straight_tow_is_the_exact_discrete_equilibrium(n, speed):
    """No tangential drag, uniform stream: every element at eq. 13a's angle, and the ship
    pulls with L w' sin(theta), for any n (1e-12; rounding grows like n)."""
    case = towed(speed, cable={**HA_CABLE, "drag": {"law": "normal-tangential", "normal": 1.649}})
    model = LinkedElementModel.from_case(case, n)
    steady = discrete_equilibrium(model, speed, statics_seed(case, n))
    theta = critical_angle(case, speed)
    np.testing.assert_allclose(steady.angle, theta, rtol=1e-13)
    state = np.concatenate([steady.angle, np.zeros(n)])
    dyn = model.dynamics(0.0, state[:n, None], state[n:, None])
    top = math.hypot(dyn.top_force_x[0], dyn.top_force_z[0])
    assert top == pytest.approx(300 * 17.76 * math.sin(theta), rel=1e-12)
    assert steady.residual < 1e-12 * max(1, n / 100)


@pytest.mark.parametrize("name", ["HA", "body-in-shear", "hoerner"])
def test_nothing_moves_at_constant_speed(name):
    """600 s at constant speed from the discrete equilibrium: top tension constant to 1e-6
    relative (the issue's bound), angles to 1e-9 rad."""
    run = transient(CASES[name], elements=12, end_time=600, output_interval=10)
    top = run.top_tension
    assert np.max(np.abs(top / top[0] - 1)) < 1e-6
    assert np.max(np.abs(run.angle - run.angle[0])) < 1e-9


def test_steady_tow_with_a_body_in_shear_converges_to_the_statics():
    """Curved cable (body, sheared stream): the discrete equilibrium's top tension and angle
    approach the continuous statics as 1/n^2: observed order over 8 -> 32 elements between
    1.6 and 2.4 (the stream's shear kinks at the table's levels make single doublings
    irregular)."""
    case = CASES["body-in-shear"]
    exact = cb.statics(case)
    errors = []
    for n in (8, 16, 32):
        model = LinkedElementModel.from_case(case, n)
        steady = discrete_equilibrium(model, 1.0, statics_seed(case, n))
        state = np.concatenate([steady.angle, np.zeros(n)])
        dyn = model.dynamics(0.0, state[:n, None], state[n:, None])
        top = math.hypot(dyn.top_force_x[0], dyn.top_force_z[0])
        angle = math.atan2(dyn.top_force_z[0], dyn.top_force_x[0])
        errors.append((abs(top / exact.top_tension - 1), abs(angle - exact.top_angle)))
    errors = np.array(errors)
    order = np.log2(errors[0] / errors[-1]) / 2
    assert np.all(order > 1.6) and np.all(order < 2.4), errors
    assert errors[-1, 0] < 1e-3


@pytest.mark.parametrize("n", [4000])
def test_memory_of_a_right_hand_side_is_linear_in_n(n):
    """No n-by-n array: a dense 4000^2 system would take 128 MB; one evaluation must stay
    within a few hundred bytes per element."""
    model = LinkedElementModel.from_case(CASES["HA"], n)
    state = np.concatenate([np.full(n, 1.0), np.zeros(n)])
    model.rhs(10.0, state)
    tracemalloc.start()
    model.rhs(10.0, state)
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    assert peak < 400 * n
