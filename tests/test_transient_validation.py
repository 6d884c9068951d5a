"""The transient against independent answers: Vaz & Patel's Table 2 and the statics after
each manoeuvre, the heavy chain's Bessel frequencies and its energy, convergence in the
number of elements, and independence of the integrator and its tolerance.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
from scipy.special import j0, jn_zeros

import cablebody as cb
from cablebody.case import case_from_dict
from cablebody.transient import transient
from cablebody.transient.model import LinkedElementModel

from conftest import EXAMPLES

MANOEUVRES = sorted(EXAMPLES.glob("hopland_*_*ating_*.toml"))


def table2_entry(path, vaz_patel) -> dict:
    cable, kind = re.fullmatch(
        r"hopland_(LA|HA)_(\w+?)_(linear|parabolic)\.toml", path.name
    ).groups()[:2]
    (entry,) = [m for m in vaz_patel["manoeuvres"] if m["cable"] == cable and m["kind"] == kind]
    return entry


@pytest.fixture(scope="module", params=MANOEUVRES, ids=[p.stem for p in MANOEUVRES])
def manoeuvre(request):
    """(case, run) of each example manoeuvre, as its file says but with 10 elements: the
    stationary states are straight, so their equilibria are exact for any n."""
    case = cb.load_case(request.param)
    return request.param, case, transient(case, elements=10, rtol=1e-8, output_interval=10)


def test_manoeuvre_ends_at_table_2(manoeuvre, vaz_patel):
    """Final angle and top tension within 0.5 % of Vaz & Patel's Table 2 (the issue's bound;
    Table 2 rounds to 3 digits and its H to 4)."""
    path, _, run = manoeuvre
    entry = table2_entry(path, vaz_patel)
    summary = run.summary()
    assert summary["final_top_angle"] == pytest.approx(entry["angle_final_rad"], rel=5e-3)
    assert summary["final_top_tension"] == pytest.approx(entry["top_tension_final_N"], rel=5e-3)


def test_manoeuvre_ends_at_the_statics_of_the_final_speed(manoeuvre):
    """Against cablebody.statics at the final speed: 1e-4 (the slowest mode, the free fall
    of the decelerated cable, has decayed below that by the end time of each file)."""
    _, case, run = manoeuvre
    final = cb.statics(case.replace({"tow.speed": case.tow.speed.final}))
    assert run.top_tension[-1] == pytest.approx(final.top_tension, rel=1e-4)
    assert run.top_angle[-1] == pytest.approx(final.top_angle, rel=1e-4)
    assert run.angle[-1] == pytest.approx(final.top_angle, rel=1e-4)  # straight again


def test_manoeuvre_starts_at_table_2(manoeuvre, vaz_patel):
    path, _, run = manoeuvre
    entry = table2_entry(path, vaz_patel)
    assert run.top_angle[0] == pytest.approx(entry["angle_initial_rad"], rel=5e-3)
    assert run.top_tension[0] == pytest.approx(entry["top_tension_initial_N"], rel=5e-3)


def test_deceleration_settles_more_slowly(vaz_patel):
    """Vaz & Patel's observation (section 4.3): the transient is longer when the ship
    decelerates (the cable falls through the water under its own weight). Counted from
    the moment the ship reaches its final speed: 750 s against 440 s for the HA cable."""
    settle = {}
    for kind in ("accelerating", "decelerating"):
        case = cb.load_case(EXAMPLES / f"hopland_HA_{kind}_linear.toml")
        run = transient(case, elements=6, rtol=1e-6, output_interval=5)
        ramp_end = case.tow.speed.start + case.tow.speed.duration
        settle[kind] = run.summary()["settling_time"] - ramp_end
    assert settle["decelerating"] > 1.5 * settle["accelerating"]


# ------------------------------------------------------------------ element convergence
HA_LINEAR = EXAMPLES / "hopland_HA_accelerating_linear.toml"


def top_tension_history(elements: int, rtol: float = 1e-8, end_time: float = 1200.0):
    case = cb.load_case(HA_LINEAR)
    return transient(
        case, elements=elements, rtol=rtol, output_interval=5, end_time=end_time
    ).top_tension


@pytest.fixture(scope="module")
def fine_history():
    return top_tension_history(40)


def test_convergence_in_the_number_of_elements(fine_history):
    """Top-tension histories approach the 40-element one as 1/n^2 (the lumped pins):
    each doubling from 5 to 20 elements cuts the largest difference by more than 3."""
    errors = [np.max(np.abs(top_tension_history(n) / fine_history - 1)) for n in (5, 10, 20)]
    assert errors[0] / errors[1] > 3 and errors[1] / errors[2] > 3, errors
    assert errors[0] < 1e-2  # 5 elements: within 1 % of the fine history already


@pytest.fixture(scope="module")
def hundred_elements():
    """The first 600 s (the ramp and the relaxation) with 100 elements (RK45, by "auto")."""
    return top_tension_history(100, rtol=1e-6, end_time=600.0)


@pytest.mark.slow
@pytest.mark.parametrize("elements", [5, 6])
def test_five_or_six_elements_against_a_hundred(hundred_elements, elements):
    """Vaz & Patel: "the results using five and six elements virtually coincided". Here
    the largest difference of the HA top-tension history from 100 elements is 0.45 % (5)
    and 0.32 % (6) of the tension (2 elements: 2.3 %); asserted below 0.6 % and 0.4 %."""
    history = top_tension_history(elements, end_time=600.0)
    difference = np.max(np.abs(history / hundred_elements - 1))
    assert difference < {5: 6e-3, 6: 4e-3}[elements]
    assert difference > {5: 3e-3, 6: 2e-3}[elements]  # the quoted numbers, not zero


# ------------------------------------------------------------------ tolerance, integrator
@pytest.fixture(scope="module")
def tight_history():
    # Radau at 1e-9 (1 s); at 1e-10 it takes a minute for a history no more useful here.
    return top_tension_history(8, rtol=1e-9)


@pytest.mark.parametrize(
    "method, rtol",
    [("Radau", 1e-6), ("Radau", 1e-8), ("LSODA", 1e-8), ("RK45", 1e-7), ("DOP853", 1e-8)],
)
def test_response_is_independent_of_the_integrator(tight_history, method, rtol):
    """Each integrator at its tolerance against Radau at 1e-9: within 30 rtol of the
    tension (the global error of an error-controlled run is a modest multiple of rtol; the
    reference's own error, a few 1e-9, is well inside the tightest bound, 3e-7)."""
    case = cb.load_case(HA_LINEAR)
    if method in ("RK45", "DOP853"):  # explicit: the drag damping bounds the step anyway
        case = case.replace({"simulation.end_time": "400 s"})
    run = transient(case, elements=8, rtol=rtol, method=method, output_interval=5)
    reference = tight_history[: run.time.size]
    assert np.max(np.abs(run.top_tension / reference - 1)) < 30 * rtol


# ------------------------------------------------------------------ the heavy chain
CHAIN = {
    "fluid": {"density": 1025.0},
    "cable": {
        "length": 100.0,
        "diameter": 0.03,
        "mass_per_length": 2.0,
        "added_mass_coefficient": 0.0,
    },
    "tow": {"speed": 0.0},
}


def released_chain(mode: int, elements: int, periods: float = 5, rtol: float = 1e-10):
    """A hanging chain (no drag, no added mass, top fixed) released at rest from a small
    offset in its k-th continuous mode, u(s) = a J0(2 w sqrt(s/g_e)), a = 1e-3 L."""
    case = case_from_dict(CHAIN)
    props = case.cable.properties(case.fluid.density, case.fluid.gravity)
    g_e = props.weight_in_fluid / props.mass_per_length
    length = case.cable.length
    omega = jn_zeros(0, mode)[-1] / 2 * math.sqrt(g_e / length)
    s = np.linspace(0.0, length, elements + 1)
    offset = 1e-3 * length * j0(2 * omega * np.sqrt(s / g_e))
    angles = np.arccos(np.diff(offset) / (length / elements))  # dx/ds = cos(phi)
    period = 2 * math.pi / omega
    run = transient(
        case,
        elements=elements,
        end_time=periods * period,
        output_interval=period / 100,
        method="DOP853",
        rtol=rtol,
        atol=rtol * 1e-2,
        initial_state=(angles, np.zeros(elements)),
    )
    return case, run, omega


def swing_frequency(run) -> float:
    """From the zero crossings of the free end's offset (linear interpolation)."""
    offset = run.x[:, 0] - run.x[:, -1]
    i = np.flatnonzero(np.sign(offset[:-1]) * np.sign(offset[1:]) < 0)
    crossings = run.time[i] - offset[i] * (run.time[i + 1] - run.time[i]) / (
        offset[i + 1] - offset[i]
    )
    return math.pi / np.mean(np.diff(crossings))


@pytest.mark.parametrize(
    "mode, bound",
    [(1, 3e-4), pytest.param(2, 3e-3, marks=pytest.mark.slow)],
    ids=["mode1", "mode2"],
)
def test_heavy_chain_swings_at_the_bessel_frequencies(mode, bound):
    """w_k = (j_0k / 2) sqrt(g_e / L): the discrete chain's frequency approaches it as
    1/n^2 (error ratio above 3 per doubling) and is within ``bound`` at 40 elements."""
    errors = []
    for elements in (10, 20, 40):
        _, run, omega = released_chain(mode, elements)
        errors.append(abs(swing_frequency(run) / omega - 1))
    assert errors[0] / errors[1] > 3 and errors[1] / errors[2] > 3, errors
    assert errors[-1] < bound


@pytest.mark.parametrize("rtol", [1e-7, 1e-10])
def test_heavy_chain_conserves_its_energy(rtol):
    """Kinetic plus potential energy (weight in water) over five periods: its drift is
    within 100 rtol of the swing energy and shrinks with the tolerance."""
    case, run, _ = released_chain(1, 12, rtol=rtol)
    model = LinkedElementModel.from_case(case, 12)
    states = np.vstack([run.angle[:, ::-1].T, run.angular_rate[:, ::-1].T])
    energy = model.mechanical_energy(run.time, states)
    hanging = model.mechanical_energy(0.0, np.concatenate([np.full(12, np.pi / 2), np.zeros(12)]))[
        0
    ]
    swing = energy[0] - hanging  # the potential energy of the initial offset
    assert swing > 0
    assert np.max(np.abs(energy - energy[0])) < 100 * rtol * swing


# ------------------------------------------------------------------ body, current
def test_towed_body_settles_on_the_discrete_steady_tow():
    """A towed body (examples/towed_body.toml) accelerated from 3 to 4 knots: the run ends
    on the steady tow of the same discrete model at 4 knots, found independently by the
    free-end-up sweep (the difference decays with a 116 s time constant: below 1e-7 rad
    after 2000 s), and that is the continuous statics to O(1/n^2) (1e-3 at 16 elements)."""
    from cablebody.transient.equilibrium import discrete_equilibrium, statics_seed

    case = cb.load_case(EXAMPLES / "towed_body.toml")
    final_speed = case.tow.speed
    manoeuvre = case.replace(
        {
            "tow.speed": {
                "profile": "parabolic",
                "initial": "3 knot",
                "final": final_speed,
                "start": 10,
                "duration": 60,
            }
        }
    )
    # the linked elements by name: "auto" runs this extensible cable on the lumped masses
    run = transient(
        manoeuvre, elements=16, end_time=2000, output_interval=50, rtol=1e-9, method="Radau"
    )
    model = LinkedElementModel.from_case(case, 16)
    steady = discrete_equilibrium(model, final_speed, statics_seed(case, 16))
    np.testing.assert_allclose(run.angle[-1], steady.angle[::-1], rtol=0, atol=1e-7)
    assert run.top_tension[-1] == pytest.approx(cb.statics(case).top_tension, rel=2e-3)


def test_a_uniform_current_is_a_change_of_frame():
    """Galilean invariance: towing at V through a current U is towing at V - U through
    still water, for the whole history (same accelerations, same relative stream): to 1e-6,
    100 times the integrator tolerance (the two runs take different adaptive steps)."""
    still = cb.load_case(HA_LINEAR)
    profile = still.tow.speed
    current = 0.3
    moving = still.replace(
        {
            "fluid.current": current,
            "tow.speed.initial": profile.initial + current,
            "tow.speed.final": profile.final + current,
        }
    )
    a = transient(still, elements=6, rtol=1e-8, end_time=400, output_interval=5)
    b = transient(moving, elements=6, rtol=1e-8, end_time=400, output_interval=5)
    np.testing.assert_allclose(b.top_tension, a.top_tension, rtol=1e-6)
    np.testing.assert_allclose(b.x, a.x, atol=1e-4)
