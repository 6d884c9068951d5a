"""Equilibrium of a cable in a stream by integrating the cable equations (shooting).

One solver per configuration (docs/theory/statics.md, section 6):

* **towed**: integrate up from the lower end, whose state is known (a free end sits at the
  critical angle with zero tension; a towed body fixes the end force). In a uniform stream
  the shape does not depend on where it starts, so no iteration is needed; in a
  depth-varying stream the height of the lower end is found by a bracketed 1-D solve.
* **tethered**: integrate down from the body, whose force fixes the top tension and angle;
  likewise a 1-D solve on the body's height in a depth-varying stream.
* **two-point**: shoot from the anchor on the two components of the anchor force, from the
  closed-form catenary as the first guess, with continuation in the stream when the direct
  solve does not converge. Part of the line may rest on a seabed.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import brentq, root

from ..case import Case
from ..errors import NumericalError
from .equations import CableEquations
from .errors import NoEquilibriumError, SlackCableError, StaticsError
from .profile import GroundedPiece, PiecewiseProfile

__all__ = ["Shot", "solve_tethered", "solve_towed", "solve_two_point"]

#: Fraction of the length over which the free end's series start replaces the ODE.
_FREE_END_START = 1e-6

#: Margin on the stretched length of a cable for the bracket of its free end's height: the
#: end lies within one stretched length of the other end; 1 % more keeps the bracket's
#: ends strictly outside every possible height.
_BRACKET_MARGIN = 1.01

#: Tension (N) added to the tethered body's bracket: the body's force is not known before
#: its height is, and the weight scale alone could under-estimate the stretch.
_BODY_TENSION_ALLOWANCE = 1e3

#: Secant steps on the starting end's height before the bracketed solve takes over: the
#: secant from slope 1 converges in 3-5 steps when the rise hardly depends on the height.
_SECANT_STEPS = 12

#: Two-point lines: the end-position mismatch (relative to the length) at which a root is
#: accepted, in units of the integration's ``rtol``. The mismatch is the integration's
#: accumulated error, about ``rtol`` per unit length times a few hundred steps at most.
_ACCEPT_FACTOR = 100

#: Relative mismatch returned for a trial that has no shape (slack, or all on the seabed):
#: far larger than any real mismatch (at most about 2, the line's length against the
#: span), so the root finder steps back from it, and finite, so that it can.
_NO_SHAPE_RESIDUAL = 10.0

#: Continuation in the stream when the direct two-point solve fails: the stream is brought
#: in from this fraction of its strength to all of it, in this many steps, each solve
#: starting from the previous one (10 % steps keep each start within hybr's reach).
_CONTINUATION_START = 0.1
_CONTINUATION_STEPS = 10


@dataclass(frozen=True)
class Shot:
    """What a shooting solver found: a dense profile and the iteration record."""

    profile: PiecewiseProfile
    length_on_seabed: float
    iterations: int
    residual: float


def cable_equations(case: Case, frame_speed: float = 0.0, mirror: bool = False) -> CableEquations:
    """The equilibrium ODE of the case's cable in the stream seen from a frame moving at
    ``frame_speed`` along +x (the tow speed; 0 for anchored cables).

    ``mirror`` reflects x (for a line solved with its top end to the right of its anchor).
    """
    fluid = case.fluid
    props = case.cable.properties(fluid.density, fluid.gravity)
    sign = -1.0 if mirror else 1.0
    if fluid.has_uniform_current:
        relative = sign * (float(fluid.current_at(0.0)) - frame_speed)

        def stream(z: float) -> float:
            return relative
    else:
        table = fluid.current

        def stream(z: float) -> float:
            return sign * (float(table.speed_at(z)) - frame_speed)

    return CableEquations(
        weight=props.weight_in_fluid,
        compliance=props.compliance,
        density=fluid.density,
        diameter=case.cable.diameter,
        drag=case.cable.drag,
        stream=stream,
        uniform=fluid.has_uniform_current,
        levels=() if fluid.has_uniform_current else tuple(float(z) for z in fluid.current.levels),
    )


def _scales(case: Case, eqs: CableEquations, end_force: float = 0.0) -> tuple[float, float]:
    length = case.cable.length
    return abs(eqs.weight) * length + end_force + 1.0, length


def _stretched_length(case: Case, tension: float) -> float:
    props = case.cable.properties(case.fluid.density, case.fluid.gravity)
    return case.cable.length * (1.0 + tension * props.compliance)


# --------------------------------------------------------------------------- towed
def critical_angle(eqs: CableEquations, z: float) -> float:
    """Angle at which a free end carries no normal load: ``w' cos(phi) = f_n`` (rad).

    Vaz & Patel eq. 13a for the quadratic law: ``sin^2(phi)/cos(phi) = (H/V)^2``.
    """
    if eqs.weight <= 0:
        raise NoEquilibriumError(
            "a towed cable with a free end needs a positive weight in the fluid "
            f"(got {eqs.weight:.6g} N/m): a buoyant cable would rise above the towing point"
        )
    stream = float(eqs.stream(z))
    if stream == 0.0:
        return math.pi / 2
    # The net normal load is w' > 0 at phi = 0 and -w' at phi = pi, and at pi/2 it has the
    # sign of the stream: one root on the downstream side.
    lower, upper = (0.0, math.pi / 2) if stream < 0 else (math.pi / 2, math.pi)
    return brentq(lambda phi: eqs.normal_balance(z, phi), lower, upper, xtol=1e-15, rtol=1e-15)


def _free_end_start(eqs: CableEquations, z: float, length: float):
    """State a short way up from a free end, from the series ``T ~ T' s``, ``phi ~ phi_c + phi' s``.

    At the free end ``T = 0`` and the normal balance is singular; the regular solution has
    ``T'(0) = w' sin(phi_c) - f_t`` and
    ``phi'(0) = (N_z sin(phi_c) - T'(0) f_n / EA) / (T'(0) - N_phi)``, with
    ``N(phi, z) = w' cos(phi) - f_n`` (docs/theory/statics.md, section 6.1); the ``1/EA``
    term is the drag on the stretch, which bows an elastic towed cable.
    """
    phi_c = critical_angle(eqs, z)
    f_t, f_n = eqs.loads(z, phi_c)
    tension_rate = eqs.weight * math.sin(phi_c) - f_t
    if not all(map(math.isfinite, (f_t, f_n, tension_rate))):
        raise NumericalError(
            f"the fluid load at the free end overflowed (tangential {f_t:.6g} N/m, normal "
            f"{f_n:.6g} N/m, stream {float(eqs.stream(z)):.6g} m/s): the input is beyond "
            "floating-point range"
        )
    if tension_rate <= 0 and f_t <= 0:
        # w' sin(phi_c) - f_t > 0 whenever phi_c is in (0, pi): a rate <= 0 without a
        # tangential drag means phi_c rounded to 0 or pi, not a slack cable.
        raise NumericalError(
            f"the free end's critical angle ({phi_c:.3g} rad) is below floating-point "
            f"resolution: the stream ({float(eqs.stream(z)):.6g} m/s) is too strong for the "
            f"cable's weight ({eqs.weight:.6g} N/m) to be resolved"
        )
    if tension_rate <= 0:
        raise SlackCableError(
            "the tension would fall going up from the free end: the stream pushes the "
            "cable down its length faster than its weight pulls it"
        )
    step = 1e-7
    n_phi = (eqs.normal_balance(z, phi_c + step) - eqs.normal_balance(z, phi_c - step)) / (2 * step)
    dz = 1e-4 * max(length, 1.0)
    n_z = (eqs.normal_balance(z + dz, phi_c) - eqs.normal_balance(z - dz, phi_c)) / (2 * dz)
    phi_rate = (n_z * math.sin(phi_c) - tension_rate * f_n * eqs.compliance) / (
        tension_rate - n_phi
    )
    s0 = _FREE_END_START * length
    bottom = np.array([0.0, z, 0.0, phi_c])
    stretch = 1.0  # zero tension at the end
    start = np.array(
        [
            stretch * math.cos(phi_c) * s0,
            z + stretch * math.sin(phi_c) * s0,
            tension_rate * s0,
            phi_c + phi_rate * s0,
        ]
    )
    return s0, bottom, start


def _linear_piece(s0: float, bottom: np.ndarray, start: np.ndarray):
    def piece(s):
        frac = np.clip(np.asarray(s, float) / s0, 0.0, 1.0)
        return bottom[:, None] + frac[None, :] * (start - bottom)[:, None]

    return piece


def solve_towed(case: Case, speed: float) -> Shot:
    """A towed cable: top at the towing point moving at ``speed``; free end or body below."""
    eqs = cable_equations(case, frame_speed=speed)
    length = case.cable.length
    rtol = case.statics.rtol
    top_x, top_z = case.tow.point
    body = case.body
    fluid = case.fluid

    def shoot(z_bottom: float, dense: bool):
        if body is None:
            s0, bottom, start = _free_end_start(eqs, z_bottom, length)
            end_force = 0.0
        else:
            fx, fz = body.force(fluid.density, fluid.gravity, float(eqs.stream(z_bottom)))
            end_force = math.hypot(fx, fz)
            if end_force == 0.0:
                s0, bottom, start = _free_end_start(eqs, z_bottom, length)
            else:
                # The cable holds the body: T t = -F_body at s = 0.
                s0 = 0.0
                start = bottom = np.array([0.0, z_bottom, end_force, math.atan2(-fz, -fx)])
        tension_scale, length_scale = _scales(case, eqs, end_force)
        trajectory = eqs.integrate(
            s0, length, start, rtol, tension_scale, length_scale, dense=dense
        )
        return s0, bottom, start, trajectory

    iterations = 0
    if eqs.uniform:
        z_bottom = 0.0
    else:
        span = _BRACKET_MARGIN * _stretched_length(case, _scales(case, eqs)[0])

        def mismatch(z_bottom):
            nonlocal iterations
            iterations += 1
            return shoot(z_bottom, dense=False)[3].final[1] - top_z

        z_bottom = _solve_height(
            mismatch, top_z, top_z - span, top_z + span, rtol * length, "towed"
        )
    s0, bottom, start, trajectory = shoot(z_bottom, dense=True)
    pieces = [(s0, length, trajectory.solution)]
    if s0 > 0:
        pieces.insert(0, (0.0, s0, _linear_piece(s0, bottom, start)))
    offset = (top_x - trajectory.final[0], 0.0 if not eqs.uniform else top_z - trajectory.final[1])
    residual = abs(trajectory.final[1] + offset[1] - top_z)
    return Shot(PiecewiseProfile(pieces, offset=offset), 0.0, iterations, residual)


# --------------------------------------------------------------------------- tethered
def solve_tethered(case: Case) -> Shot:
    """An anchored cable holding up a body with lift or buoyancy: integrate down from it."""
    eqs = cable_equations(case)
    length = case.cable.length
    rtol = case.statics.rtol
    anchor_x, anchor_z = case.tether.anchor
    fluid = case.fluid
    body = case.body

    def body_state(z_top: float):
        fx, fz = body.force(fluid.density, fluid.gravity, float(eqs.stream(z_top)))
        if fz <= 0:
            raise NoEquilibriumError(
                f"the tethered body's lift and buoyancy do not exceed its weight at height "
                f"{z_top:.6g} m (net vertical force {fz:.6g} N): nothing holds the cable up"
            )
        # The cable pulls the body towards the anchor: F_body = T t at s = L.
        return np.array([0.0, z_top, math.hypot(fx, fz), math.atan2(fz, fx)])

    def shoot(z_top: float, dense: bool):
        top = body_state(z_top)
        tension_scale, length_scale = _scales(case, eqs, top[2])
        return eqs.integrate(length, 0.0, top, rtol, tension_scale, length_scale, dense=dense)

    iterations = 0
    if eqs.uniform:
        z_top = 0.0
    else:
        span = _BRACKET_MARGIN * _stretched_length(
            case, _scales(case, eqs)[0] + _BODY_TENSION_ALLOWANCE
        )

        def mismatch(z_top):
            nonlocal iterations
            iterations += 1
            return shoot(z_top, dense=False).final[1] - anchor_z

        z_top = _solve_height(
            mismatch, anchor_z, anchor_z - span, anchor_z + span, rtol * length, "tethered"
        )
    trajectory = shoot(z_top, dense=True)
    offset = (
        anchor_x - trajectory.final[0],
        anchor_z - trajectory.final[1] if eqs.uniform else 0.0,
    )
    residual = abs(trajectory.final[1] + offset[1] - anchor_z)
    profile = PiecewiseProfile([(0.0, length, trajectory.solution)], offset=offset)
    return Shot(profile, 0.0, iterations, residual)


def _solve_height(function, start, lower, upper, xtol, what) -> float:
    """The height ``z`` of the integration's starting end that puts the other end where it
    must be: ``function(z) = 0``.

    ``function`` is the other end's height error, ``z +- rise(z) - target``, whose slope is
    close to 1 (the rise of the cable changes little with where it starts): a secant
    iteration from the slope 1 converges in a few integrations. If it does not, a bracketed
    solve on ``[lower, upper]`` (which contains every possible height) decides.
    """
    try:
        z, f, slope = start, function(start), 1.0
        for _ in range(_SECANT_STEPS):
            if abs(f) <= xtol:
                return z
            z_next = min(max(z - f / slope, lower), upper)
            f_next = function(z_next)
            if z_next != z and f_next != f:
                slope = (f_next - f) / (z_next - z)
            if not slope > 0:  # a non-monotone stretch: let the bracket decide
                break
            z, f = z_next, f_next
    except SlackCableError:
        pass  # a trial height made the cable slack; the bracketed solve will say so
    return _bracketed(function, lower, upper, xtol, what)


def _bracketed(function, lower: float, upper: float, xtol: float, what: str) -> float:
    try:
        f_lower, f_upper = function(lower), function(upper)
    except SlackCableError as error:
        raise SlackCableError(f"{what} cable in a depth-varying stream: {error}") from None
    if f_lower * f_upper > 0:
        raise NoEquilibriumError(
            f"{what} cable in a depth-varying stream: no height of the free end "
            "puts the other end where it must be"
        )
    return brentq(function, lower, upper, xtol=xtol, rtol=1e-15, maxiter=200)


# --------------------------------------------------------------------------- two-point
def solve_two_point(case: Case, first_guess=None) -> Shot:
    """A line between a given anchor and fairlead, in a stream, optionally on a seabed.

    Parameters
    ----------
    first_guess : CatenarySolution, optional
        The closed-form catenary of the same line in still water (the starting point).
    """
    anchor = np.asarray(case.ends.anchor, float)
    fairlead = np.asarray(case.ends.fairlead, float)
    mirror = fairlead[0] < anchor[0]
    span = abs(fairlead[0] - anchor[0])
    length = case.cable.length
    rtol = case.statics.rtol
    seabed = case.seabed
    eqs_full = cable_equations(case, mirror=mirror)
    weight = eqs_full.weight
    if seabed is not None and weight <= 0:
        raise NoEquilibriumError("a line on the seabed needs a positive weight in the fluid")
    friction = seabed.friction * weight if seabed is not None else 0.0

    if first_guess is not None:
        h0, v0 = first_guess.horizontal_tension, first_guess.vertical_tension
        v0 -= weight * first_guess.length_on_seabed
    else:
        h0, v0 = abs(weight) * length, 0.5 * weight * length
    scale = max(math.hypot(h0, v0), abs(weight) * length * 1e-3, 1e-3)
    guess = np.array([math.log(max(math.hypot(h0, v0), 1e-6 * scale) / scale), math.atan2(v0, h0)])

    def shoot(q, eqs: CableEquations, dense: bool):
        tension0, phi0 = scale * math.exp(q[0]), q[1]
        grounded = None
        s_start = 0.0
        state = np.array([0.0, anchor[1], tension0, phi0])
        if seabed is not None and phi0 < 0:
            grounded_length = -tension0 * math.sin(phi0) / weight
            touchdown = tension0 * math.cos(phi0)
            if grounded_length >= length or touchdown <= 0:
                return None
            grounded = GroundedPiece(
                grounded_length, touchdown, friction, eqs.compliance, seabed_height=anchor[1]
            )
            s_start = grounded_length
            x_td = float(grounded.stretched_position(np.array([grounded_length]))[0])
            state = np.array([x_td, anchor[1], touchdown, 0.0])
        tension_scale = tension0 + abs(weight) * length
        trajectory = eqs.integrate(s_start, length, state, rtol, tension_scale, length, dense=dense)
        return grounded, s_start, trajectory

    def residual(q, eqs):
        try:
            shot = shoot(q, eqs, dense=False)
        except SlackCableError:
            shot = None
        if shot is None:
            return np.array([_NO_SHAPE_RESIDUAL, _NO_SHAPE_RESIDUAL])
        final = shot[2].final
        return np.array([final[0] - span, final[1] - fairlead[1]]) / length

    tolerance = _ACCEPT_FACTOR * rtol
    iterations = 0

    def solve_at(eqs, start):
        """hybr from ``start``; accepted on the mismatch recomputed at its answer.

        hybr's own verdict is not used: it may stop "not making good progress" (status 5)
        at a root already inside the tolerance, and its last ``fun`` need not be at ``x``.
        """
        nonlocal iterations
        result = root(residual, start, args=(eqs,), method="hybr", options={"xtol": rtol})
        iterations += int(result.nfev) + 1
        mismatch = np.max(np.abs(residual(result.x, eqs)))
        return bool(mismatch < tolerance), result.x

    ok, q = solve_at(eqs_full, guess)
    if not ok:
        # Continuation: bring the stream in gradually from still water.
        q = guess
        for factor in np.linspace(_CONTINUATION_START, 1.0, _CONTINUATION_STEPS):
            eqs = _scaled_stream(eqs_full, factor)
            ok, q = solve_at(eqs, q)
            if not ok:
                raise NoEquilibriumError(
                    f"no equilibrium found for the line in {factor:.0%} of the stream "
                    "(continuation from still water failed)"
                )
    check = residual(q, eqs_full)
    if np.max(np.abs(check)) >= tolerance:
        raise StaticsError(
            f"two-point solve did not converge (mismatch {np.max(np.abs(check)) * length:.3g} m)"
        )
    grounded, s_start, trajectory = shoot(q, eqs_full, dense=True)
    pieces = [(s_start, length, trajectory.solution)]
    if grounded is not None:
        pieces.insert(0, (0.0, s_start, grounded))
    if seabed is not None:
        lowest = float(np.min(trajectory.solution(np.linspace(s_start, length, 201))[1]))
        if lowest < anchor[1] - 1e-6 * length:
            raise NoEquilibriumError(
                "the line would pass below the seabed in this stream (not modelled)"
            )
    profile = PiecewiseProfile(pieces, offset=(anchor[0], 0.0), mirror=mirror)
    seabed_length = grounded.grounded_length if grounded is not None else 0.0
    return Shot(profile, seabed_length, iterations, float(np.max(np.abs(check)) * length))


def _scaled_stream(eqs: CableEquations, factor: float) -> CableEquations:
    base = eqs.stream
    return replace(eqs, stream=lambda z: factor * base(z))
