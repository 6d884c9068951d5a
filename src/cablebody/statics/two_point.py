"""A line between a given anchor and fairlead, in a stream, optionally on a seabed.

Shooting from the anchor on the anchor force ``F(0) = T_0 t_0``: its size (as
``log(T_0/scale)``) and elevation, and in 3D its azimuth from the anchor-fairlead
direction; the mismatch of the line's top with the fairlead (2 components for a planar
line, with ``y = 0`` exactly; 3 in 3D) is solved by scipy's ``hybr`` from the closed-form
catenary of the line (or of a uniform line of the same length, weight and stretch), with
continuation in the stream when the direct solve does not converge. A force pointing into a
``[seabed]`` stands for a grounded part (:mod:`.seabed`). A planar line whose fairlead lies
towards -x of its anchor is solved mirrored in x.
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from contextvars import ContextVar

import numpy as np
from scipy.optimize import root

from ..line import Line
from .errors import NoEquilibriumError, SlackCableError, StaticsError
from .line_equations import LineEquations, line_equations, stretches_of
from .profile import PlanePiece
from .seabed import Ungrounded, check_clear_of_seabed, grounding
from .shooting import Shot, end_records, profile_of, records_of, weight_scale, with_joints

__all__ = ["solve_two_point", "warm_start"]

#: The end-position mismatch (relative to the length) at which a root is accepted, in
#: units of the integration's ``rtol``. The mismatch is the integration's accumulated
#: error, about ``rtol`` per unit length times a few hundred steps at most.
_ACCEPT_FACTOR = 100

#: Relative mismatch returned for a trial that has no shape (slack, or all on the seabed):
#: far larger than any real mismatch (at most about 2, the line's length against the
#: span), so the root finder steps back from it, and finite, so that it can.
_NO_SHAPE_RESIDUAL = 10.0
#: The largest size of the log of the anchor force over its scale a shot is taken at
#: (e^60 ~ 1e26: no line holds that, and e^-60 of it is no force at all, a division by
#: zero in the equations; a hybr step out there is a step into nowhere, not an answer).
_LARGEST_LOG_FORCE = 60.0

#: Continuation in the stream when the direct solve fails: the stream is brought in from
#: this fraction of its strength to all of it, in this many steps, each solve starting
#: from the previous one (10 % steps keep each start within hybr's reach).
_CONTINUATION_START = 0.1
_CONTINUATION_STEPS = 10
#: The smallest step of the stream's factor the continuation takes (halving from 0.1).
_SMALLEST_CONTINUATION_STEP = 0.1 / 64


#: A warm start for repeated solves of one line at nearby ends (a system's Newton,
#: :func:`warm_start`): the anchor force ``(T_0, phi_0, heading)`` of its last answer.
_WARM: ContextVar[dict | None] = ContextVar("two_point_warm_start", default=None)


@contextmanager
def warm_start(memory: dict):
    """Within the block, :func:`solve_two_point` starts from the anchor force kept in
    ``memory`` (one dict per line; filled by the first solve) before its usual first guess
    and continuation, and keeps its answer there: a line solved again at nearby ends
    converges in a few shots instead of bringing a current in from still water. The
    answer is the same equilibrium to the solve's tolerance; outside such a block nothing
    changes."""
    token = _WARM.set(memory)
    try:
        yield memory
    finally:
        _WARM.reset(token)


def solve_two_point(
    line: Line, rtol: float, first_guess: tuple[float, float] | None = None
) -> Shot:
    """The equilibrium of a two-point line (module docstring).

    Parameters
    ----------
    line : Line
        Its SI record (``line.bottom`` the anchor, ``line.top`` the fairlead).
    rtol : float
        Relative tolerance of the integration; the fairlead is met to ``100 rtol`` of the
        length.
    first_guess : (float, float), optional
        The anchor force ``(H, V_0)`` of the line in still water (N; ``V_0 < 0`` on a
        seabed, minus the grounded weight), from its closed form: the starting point.
    """
    anchor, fairlead = line.bottom, line.top
    length = line.length
    if line.planar:
        sign = -1.0 if fairlead[0] < anchor[0] else 1.0
        target = np.array([abs(fairlead[0] - anchor[0]), 0.0, fairlead[2]])
        azimuth, axes = 0.0, [0, 2]
    else:
        sign = 1.0
        target = np.array([fairlead[0] - anchor[0], fairlead[1] - anchor[1], fairlead[2]])
        azimuth, axes = math.atan2(target[1], target[0]), [0, 1, 2]
    eqs_full = line_equations(line, sign)
    form = eqs_full.form
    if line.seabed and not any(section.weight_in_fluid > 0 for section in line.sections):
        raise NoEquilibriumError("a line on the seabed needs a positive weight in the fluid")
    weights = weight_scale(line)
    stretches = stretches_of(line)

    if first_guess is not None:
        h0, v0 = first_guess
    else:
        net = math.fsum(s.weight_in_fluid * s.length for s in line.sections) + math.fsum(
            a.net_weight for a in line.attachments
        )
        h0, v0 = abs(net), 0.5 * net
    scale = max(math.hypot(h0, v0), weights * 1e-3, 1e-3)
    # The size of the force as 1 + log(T_0/scale): hybr's step test is relative to the
    # size of the unknowns (xtol), and log(T_0/scale) is about 0 from a good first guess,
    # so that an unknown of size 1 lets the test pass at the integration's own precision
    # instead of iterating on noise until hybr reports no progress.
    guess = [1.0 + math.log(max(math.hypot(h0, v0), 1e-6 * scale) / scale), math.atan2(v0, h0)]
    guess = np.array(guess if line.planar else [*guess, 0.0])

    def shoot(q, eqs: LineEquations, dense: bool):
        tension0, phi0 = scale * math.exp(q[0] - 1.0), q[1]
        heading = 0.0 if line.planar else azimuth + q[2]
        grounded, s_start = None, 0.0
        state = form.directed((0.0, 0.0, anchor[2]), tension0, phi0, heading)
        if line.seabed and phi0 < 0:
            horizontal = tension0 * math.cos(phi0)
            grounded = grounding(stretches, horizontal, tension0 * math.sin(phi0), anchor[2])
            s_start = grounded.length
            c, s = (1.0, 0.0) if line.planar else (math.cos(heading), math.sin(heading))
            position = (grounded.touchdown * c, grounded.touchdown * s, anchor[2])
            if grounded.lift == 0.0:
                state = form.directed(position, horizontal, 0.0, heading)
            else:  # leaving the seabed at an attachment, with the rest of its weight
                state = form.state(position, (horizontal * c, horizontal * s, grounded.lift))
        tension_scale = tension0 + weights
        path = eqs.integrate(s_start, length, state, rtol, tension_scale, length, dense=dense)
        return grounded, heading, path

    # hybr asks for its start more than once, and the answer's mismatch is asked again:
    # each shot is kept by its point (and its equations, so that an id is never reused).
    shots: dict = {}

    evaluated: list[int] = []  # one entry per shot taken (the iterations reported)

    def residual(q, eqs):
        key = (id(eqs), np.asarray(q, float).tobytes())
        if key not in shots:
            if len(shots) > 8:
                shots.clear()
            shots[key] = (eqs, _mismatch(q, eqs))
            evaluated.append(1)
        return shots[key][1].copy()

    blocked: list[str] = []  # why the latest trial without a shape had none

    def _mismatch(q, eqs):
        if not abs(q[0] - 1.0) < _LARGEST_LOG_FORCE:  # hybr stepped to an absurd force
            blocked[:] = [f"the anchor force left e^+-{_LARGEST_LOG_FORCE:g} of its scale"]
            return np.full(len(axes), _NO_SHAPE_RESIDUAL)
        try:
            shot = shoot(q, eqs, dense=False)
        except (SlackCableError, Ungrounded) as error:
            blocked[:] = [str(error)]
            return np.full(len(axes), _NO_SHAPE_RESIDUAL)
        return (form.position(shot[2].final) - target)[axes] / length

    tolerance = _ACCEPT_FACTOR * rtol
    iterations = 0

    def stopping(q, eqs):
        """The residual, stopping hybr at a point whose mismatch is within the
        integration's own ``rtol``: below it, hybr's steps (its test is relative to the
        unknowns) would only chase the integration's error, a dozen more shots at
        ``rtol = 1e-11`` where the answer is found in six."""
        mismatch = residual(q, eqs)
        if np.max(np.abs(mismatch)) <= rtol:
            raise _Converged(np.array(q, float))
        return mismatch

    def solve_at(eqs, start):
        """hybr from ``start``; accepted on the mismatch recomputed at its answer.

        hybr's own verdict is not used: it may stop "not making good progress" (status 5)
        at a root already inside the tolerance, and its last ``fun`` need not be at ``x``.
        """
        nonlocal iterations
        count = len(evaluated)
        try:
            result = root(stopping, start, args=(eqs,), method="hybr", options={"xtol": rtol})
            answer = result.x
        except _Converged as converged:
            answer = converged.point
        iterations += len(evaluated) - count
        mismatch = np.max(np.abs(residual(answer, eqs)))
        return bool(mismatch < tolerance), answer

    memory = _WARM.get()
    ok = False
    if memory is not None and "anchor_force" in memory:  # the same line's last answer
        tension0, phi0, heading0 = memory["anchor_force"]
        warm = [1.0 + math.log(max(tension0, 1e-6 * scale) / scale), phi0]
        ok, q = solve_at(eqs_full, np.array(warm if line.planar else [*warm, heading0 - azimuth]))
    if not ok:
        ok, q = solve_at(eqs_full, guess)
    if not ok and line.stream.at_rest:
        raise NoEquilibriumError(f"no equilibrium found for the line{_why(blocked)}")
    if not ok:
        # Continuation: bring the stream in gradually from still water, the step halved
        # where hybr loses the branch (down to 1/64 of the first step).
        q, reached = guess, 0.0
        step = (1.0 - _CONTINUATION_START) / (_CONTINUATION_STEPS - 1)
        factor = _CONTINUATION_START
        while True:
            ok, trial = solve_at(eqs_full.scaled(factor), q)
            if ok:
                q, reached = trial, factor
                if factor >= 1.0:
                    break
                factor = min(1.0, factor + step)
                continue
            step *= 0.5
            if step < _SMALLEST_CONTINUATION_STEP:
                raise NoEquilibriumError(
                    f"no equilibrium found for the line in {factor:.0%} of the stream "
                    f"(continuation from still water failed){_why(blocked)}"
                )
            factor = reached + step if reached > 0.0 else 0.5 * factor
    check = residual(q, eqs_full)
    if np.max(np.abs(check)) >= tolerance:
        raise StaticsError(
            f"two-point solve did not converge (mismatch {np.max(np.abs(check)) * length:.3g} m)"
        )
    if memory is not None:
        heading0 = azimuth + (0.0 if line.planar else float(q[2]))
        memory["anchor_force"] = (scale * math.exp(q[0] - 1.0), float(q[1]), heading0)
    grounded, heading, path = shoot(q, eqs_full, dense=True)
    pieces = list(path.pieces)
    if grounded is not None:
        on_seabed = [(p.start, p.start + p.grounded_length, p) for p in grounded.pieces]
        if not line.planar:
            turn = (math.cos(heading), math.sin(heading))
            on_seabed = [(a, b, PlanePiece(p, (0.0, 0.0, 0.0), turn)) for a, b, p in on_seabed]
        pieces = on_seabed + pieces
    profile = profile_of(eqs_full, pieces, (anchor[0], anchor[1], 0.0), heading=(sign, 0.0))
    seabed_length = grounded.length if grounded is not None else 0.0
    check_clear_of_seabed(line, profile, seabed_length)
    records = records_of(eqs_full, path) | end_records(line, profile)
    if grounded is not None:
        records |= {s: (below, above) for s, below, above in grounded.joints}
    profile = with_joints(line, profile, records)
    return Shot(profile, seabed_length, iterations, float(np.max(np.abs(check)) * length))


class _Converged(Exception):
    """Raised from the residual to stop hybr at ``point`` (see ``stopping``)."""

    def __init__(self, point: np.ndarray):
        super().__init__()
        self.point = point


def _why(blocked: list[str]) -> str:
    """The reason the solve's latest shapeless trial gave, as a clause (or nothing)."""
    return f" (a trial on the way had no shape: {blocked[0]})" if blocked else ""
