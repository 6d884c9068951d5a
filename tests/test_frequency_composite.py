"""Frequency response of composite lines: the transfer restarts at every joint and jumps at
every attachment (issue 10 item 4).

The expected response is built here by hand: each uniform piece between two junctions is
a uniform line of its own (its own case, the composite equilibrium's piece as its
equilibrium), whose DeLaurier segments give its 4 x 4 (or 2 x 2) transfer matrix by
``scipy.linalg.expm``; the matrices are multiplied with the jump matrices of the joints
and attachments written out below from the physics (docs/theory/linear_cable.md section
5: displacement continuous, the force jumping by ``(M lambda^2 + lambda J) dr``), and the
impedance read off the product. None of the package's junction code, carried bases or QR
is used.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest
from scipy.linalg import expm

import cablebody as cb
from cablebody.linear import LinearCable, in_plane_matrices, lateral_matrices
from cablebody.statics import StaticsResult

RHO = 1025.0
GRAVITY = 9.81
#: A uniform current along x, or one sheared linearly from 0.8 m/s at the surface to
#: 0.3 m/s at 200 m (``dU/dz`` = 2.5e-3 1/s), as a function of height: (U, dU/dz).
CURRENTS = {
    "uniform": (0.6, lambda z: (0.6, 0.0)),
    "sheared": (
        {"depth": [0.0, 200.0], "speed": [0.8, 0.3]},
        lambda z: (0.8 + 2.5e-3 * z, 2.5e-3),
    ),
}
DRAG = {"law": "normal-tangential", "normal": 1.4, "tangential": 0.02}
CHAIN = {"diameter": 0.1, "mass_per_length": 60.0, "axial_stiffness": 5e8, "drag": DRAG}
WIRE = {"diameter": 0.05, "mass_per_length": 12.0, "axial_stiffness": 2e8, "drag": DRAG}
#: Chain, wire, chain from the anchor, a clump weight inside the wire and a float at the
#: upper joint. The pieces between junctions (50, 100, 150, 50, 50 m) take 5, 10, 15, 5, 5
#: of 40 segments, so the composite line and the pieces have the same segments.
SECTIONS = [{**CHAIN, "length": 50.0}, {**WIRE, "length": 300.0}, {**CHAIN, "length": 50.0}]
CLUMP = {"kind": "mass", "at": 150.0, "name": "clump", "mass": 4000.0, "volume": 0.5,
         "drag_area": 1.5, "added_mass": 600.0}  # fmt: skip
FLOAT = {"kind": "float", "at": 350.0, "name": "float", "buoyancy": 2.0e4, "mass": 500.0,
         "drag_area": 2.0, "added_mass": 1500.0}  # fmt: skip
SEGMENTS = 40
OMEGA = np.array([0.15, 0.6, 1.4])


def _case(cable: dict, current="uniform", anchor=(-330.0, -160.0), fairlead=(0.0, -8.0)):
    return cb.Case(
        fluid={"density": RHO, "current": CURRENTS[current][0]},
        cable=cable,
        ends={"anchor": anchor, "fairlead": fairlead},
    )


def _composite(current: str):
    case = _case({"sections": SECTIONS, "attachments": [CLUMP, FLOAT]}, current)
    return case, cb.statics(case)


@pytest.fixture(scope="module")
def composite():
    """The composite case in the uniform current and its equilibrium."""
    return _composite("uniform")


# --------------------------------------------------------------------------- by hand
def _rotation(angle: float) -> np.ndarray:
    return np.array([[math.cos(angle), -math.sin(angle)], [math.sin(angle), math.cos(angle)]])


def _below(attachment: dict, tension: float, angle: float, stream: float):
    """Tension and angle just below an attachment from its equilibrium
    ``T_b t_b = T_a t_a + F`` (weight, buoyancy, drag ``rho C_d A U |U| / 2``)."""
    mass = attachment["mass"]
    buoyancy = attachment.get("buoyancy", RHO * GRAVITY * attachment.get("volume", 0.0))
    force = np.array([0.5 * RHO * attachment["drag_area"] * stream * abs(stream),
                      buoyancy - mass * GRAVITY])  # fmt: skip
    pull = tension * np.array([math.cos(angle), math.sin(angle)]) + force
    return float(np.hypot(*pull)), float(math.atan2(pull[1], pull[0]))


def _load(attachment: dict | None, lam: complex, stream: float, shear: float) -> np.ndarray:
    """``K(lambda)`` (3 x 3, global x, y, z) of an attachment in a current ``U`` along x:
    inertia ``(m + m_a) lambda^2`` in every direction, the quadratic drag's damping,
    ``rho C_d A |U|`` along the stream and half that across it, and in a shear the drag's
    change with depth, ``dF_x = rho C_d A |U| U_z dz``, as a stiffness ``-dF/dr``."""
    if attachment is None:
        return np.zeros((3, 3), complex)
    inertia = (attachment["mass"] + attachment["added_mass"]) * lam**2
    along = RHO * attachment["drag_area"] * abs(stream)
    out = np.diag(inertia + lam * np.array([along, along / 2, along / 2]))
    out[0, 2] -= along * shear
    return out


def _jump(plane: str, lam: complex, load: np.ndarray, below, above) -> np.ndarray:
    """The state from just below to just above a junction: ``dr`` continuous, the force
    ``f = tau t + T theta n`` jumping by ``K dr`` (each side in its own frame)."""
    if plane == "lateral":
        return np.array([[1.0, 0.0], [load[1, 1], 1.0]])
    (t_b, phi_b), (t_a, phi_a) = below, above
    r_b, r_a = _rotation(phi_b), _rotation(phi_a)
    out = np.zeros((4, 4), complex)
    out[0:2, 0:2] = r_a.T @ r_b
    to_force = np.diag([1.0, 1.0 / t_a]) @ r_a.T
    out[2:4, 0:2] = to_force @ load[np.ix_([0, 2], [0, 2])] @ r_b
    out[2:4, 2:4] = to_force @ r_b @ np.diag([1.0, t_b])
    return out


def _piece(section: dict, equilibrium: StaticsResult, start: float, end: float, top, current):
    """The uniform piece ``[start, end]`` as a line of its own: its case between its end
    points, its equilibrium the composite one's (just below ``end``: ``top``)."""
    length = end - start
    x0, z0 = equilibrium.at(start)[:2, 0]
    x1, z1 = equilibrium.at(end)[:2, 0]
    case = _case({**section, "length": length}, current, anchor=(x0, z0), fairlead=(x1, z1))

    def profile(s):
        rows = equilibrium.at(start + np.asarray(s, float))
        rows[2:4, np.asarray(s) >= length] = np.array(top)[:, None]
        return rows

    return StaticsResult(case, 0.0, "piece", 0, 0.0, profile, profile(np.array([0.0, length])))


def _by_hand(case, equilibrium, plane: str, current: str) -> np.ndarray:
    """The impedance at the top, the anchor fixed: the product of the pieces' transfer
    matrices and the junctions' jump matrices, shape (n, k, k)."""
    attachments = {a["at"]: a for a in (CLUMP, FLOAT)}
    starts = np.cumsum([0.0] + [s["length"] for s in SECTIONS])
    cuts = sorted({*starts, *attachments})
    build = in_plane_matrices if plane == "in-plane" else lateral_matrices
    out = []
    for lam in 1j * OMEGA:
        product = np.eye(4 if plane == "in-plane" else 2, dtype=complex)
        for start, end in itertools.pairwise(cuts):
            section = SECTIONS[int(np.searchsorted(starts, start, side="right")) - 1]
            _, height, tension, angle = equilibrium.at(end)[:, 0]
            stream, shear = CURRENTS[current][1](height)
            point = attachments.get(end)
            below = (tension, angle) if point is None else _below(point, tension, angle, stream)
            piece = _piece(section, equilibrium, start, end, below, current)
            piece = LinearCable.from_statics(piece)
            stations = piece.segments(round(SEGMENTS * (end - start) / starts[-1]))
            a0, a1, a2 = build(stations, piece.equilibrium.constants)
            for j, h in enumerate(stations.length):
                product = expm(h * (a0[j] + lam * a1[j] + lam**2 * a2[j])) @ product
            if end < starts[-1]:
                load = _load(point, lam, stream, shear)
                product = _jump(plane, lam, load, below, (tension, angle)) @ product
        top_tension, top_angle = equilibrium.top_tension, equilibrium.top_angle
        if plane == "in-plane":
            # bottom fixed: the solutions (0, 0, tau, theta); at the top d = R (xi, eta) and
            # the force on the support -R (tau, T theta)
            rotation = _rotation(top_angle)
            displacement = rotation @ product[0:2, 2:4]
            force = -rotation @ np.diag([1.0, top_tension]) @ product[2:4, 2:4]
        else:
            displacement, force = product[0:1, 1:2], -product[1:2, 1:2]
        out.append(force @ np.linalg.inv(displacement))
    return np.array(out)


@pytest.mark.parametrize("current", list(CURRENTS))
def test_composite_response_is_the_pieces_multiplied_by_hand(composite, current):
    """The force operators of chain-wire-chain with a clump weight and a float, in a
    uniform or a sheared current, equal the product of the uniform pieces' transfer
    matrices and the jump matrices by hand: 1e-10 (the same segments in both; the rest is
    round-off in products of 40 exponentials)."""
    case, equilibrium = composite if current == "uniform" else _composite(current)
    result = cb.frequency(case, omega=OMEGA, equilibrium=equilibrium, method="segments",
                          segments=SEGMENTS)  # fmt: skip
    in_plane = _by_hand(case, equilibrium, "in-plane", current)
    lateral = _by_hand(case, equilibrium, "lateral", current)[:, 0, 0]
    scale = np.max(np.abs(in_plane))
    assert np.max(np.abs(result.impedance - in_plane)) / scale < 1e-10
    assert np.max(np.abs(result.cable.lateral_impedance / lateral - 1)) < 1e-10


def test_composite_response_by_the_exact_transfers(composite):
    """Across the same junctions the two exact-coefficient transfers, independent of each
    other (sixth-order Magnus steps; DOP853), agree to 1e-8 at rtol 1e-10, and DeLaurier's
    segments converge to them: four times the segments cut the error by more than 8 (the
    order is 2, less near the kinks of the quadratic drag's derivatives)."""
    case, equilibrium = composite
    options = {"omega": OMEGA, "equilibrium": equilibrium}
    magnus = cb.frequency(case, method="magnus", rtol=1e-10, **options).impedance
    ode = cb.frequency(case, method="ode", rtol=1e-10, **options).impedance
    scale = np.max(np.abs(magnus))
    assert np.max(np.abs(ode - magnus)) / scale < 1e-8
    errors = [
        np.max(
            np.abs(cb.frequency(case, method="segments", segments=n, **options).impedance - magnus)
        )
        for n in (SEGMENTS, 4 * SEGMENTS)
    ]
    assert errors[1] < errors[0] / 8


def test_equivalent_linearisation_of_a_composite_line_tends_to_the_jacobian(composite):
    """The amplitude-dependent drag, each segment with its section's law and the state
    taken just below each junction, tends to the Jacobian as the amplitude vanishes. The
    describing function differs from the derivative at second order in the motion's
    share of the relative velocity (omega a / U ~ 2e-4 at a = 0.1 mm): 1e-7."""
    case, equilibrium = composite
    options = {"omega": OMEGA[:2], "equilibrium": equilibrium, "segments": SEGMENTS}
    jacobian = cb.frequency(case, method="segments", **options).impedance
    small = cb.frequency(case, drag="equivalent", amplitude=1e-4, **options).impedance
    assert np.max(np.abs(small - jacobian)) / np.max(np.abs(jacobian)) < 1e-7
