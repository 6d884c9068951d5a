"""The lumped line's own static equilibrium: the state a run starts from.

The continuous statics (:func:`cablebody.statics`), where it has an answer, gives the
first guess: positions and tensions at the nodes and element mid-points. Otherwise a
catenary-like guess is made (the elastic catenary of the line's mean weight between its
ends, or a straight line trailing down the stream). Newton's method on the discrete
static equations then finds the lumped model's exact equilibrium, with the banded
Jacobian of :mod:`.assembly`; a pseudo-inertia ``sigma M`` added to the matrix (pseudo-
transient continuation, "switched evolution relaxation": ``sigma`` follows the
residual's decrease) carries it from a poor guess, and vanishes as it converges, so that
the last iterations are plain Newton (docs/theory/transient_lumped.md, section 5).
"""

from __future__ import annotations

import math

import numpy as np

from ...case import Configuration
from ...errors import CablebodyError, NumericalError
from ...statics.catenary import solve_catenary
from .assembly import LineSystem

__all__ = ["first_guess", "static_equilibrium"]

_UP = np.array([0.0, 0.0, 1.0])


def first_guess(model, top: np.ndarray | None, equilibrium=None):
    """Node positions ``(n + 1, 3)`` and element tensions ``(n,)`` to start Newton from.

    Parameters
    ----------
    model : LumpedLine
    top : (3,) ndarray or None
        Where the top end is held (None: free, a tethered body).
    equilibrium : StaticsResult, optional
        The continuous statics of the line, when it solves it.
    """
    if equilibrium is not None:
        rows = equilibrium.shape(model.node_s)
        tension = equilibrium.shape(model.element_s)[3]
        position = rows[:3].T.copy()
        if top is not None:  # the top held elsewhere: shift the shape's top part over
            position += (top - position[-1]) * (model.node_s / model.node_s[-1])[:, None]
        return position, np.abs(tension)
    line = model.line
    if line.configuration is Configuration.TWO_POINT:
        guess = _catenary_guess(model, line.bottom, top)
        if guess is not None:
            return guess
    return _straight_guess(model, top)


def _net_weight(model, size: bool = False) -> float:
    """The line's weight in the fluid with its point loads' net weights, N (with
    ``size``: the sum of their magnitudes)."""
    part = abs if size else float
    weights = [part(w) for w in model.weight * model.length]
    return math.fsum(weights) + math.fsum(part(a.net_weight) for a in model.line.attachments)


def _catenary_guess(model, anchor, top):
    """The elastic catenary of the mean weight, in the vertical plane of the two ends."""
    chord = top - anchor
    span = math.hypot(chord[0], chord[1])
    horizontal = chord * np.array([1.0, 1.0, 0.0]) / span if span > 0 else np.array([1.0, 0, 0])
    length = float(model.node_s[-1])
    extensible = model.stiffness > 0
    compliance = np.where(extensible, 1.0 / np.where(extensible, model.stiffness, 1.0), 0.0)
    try:
        catenary = solve_catenary(
            span,
            float(chord[2]),
            length,
            _net_weight(model) / length,
            compliance=float(np.mean(compliance)),
            seabed=model.seabed is not None,
        )
    except CablebodyError:
        return None
    x, z, _, _ = catenary.profile(model.node_s)
    position = anchor + x[:, None] * horizontal + z[:, None] * _UP
    tension = catenary.profile(model.element_s)[2]
    return position, np.abs(tension)


def _straight_guess(model, top):
    """A straight line down the stream from the top, or up from the anchor, at 45 deg."""
    line = model.line
    length = float(model.node_s[-1])
    anchor = line.bottom
    end = top if top is not None else anchor
    stream = line.stream.velocity(float(end[2]))
    speed = math.hypot(stream[0], stream[1])
    along = stream / speed if speed > 0 else np.zeros(3)
    slope = math.sqrt(0.5) if speed > 0 else 1.0
    lean = math.sqrt(1.0 - slope**2)
    if top is not None:  # trailing below the top, towards the stream
        direction = -(lean * along - slope * _UP)
        position = top - (length - model.node_s)[:, None] * direction
    else:  # rising from the anchor, leaning with the stream
        direction = lean * along + slope * _UP
        position = anchor + model.node_s[:, None] * direction
    weight = np.abs(model.weight * model.length)
    below = np.concatenate([[0.0], np.cumsum(weight)])
    tension = 0.5 * (below[:-1] + below[1:]) + 0.05 * weight.sum() + 1.0
    if top is None:  # the tethered body pulls from the top
        tension = tension[::-1]
    return position, tension


def static_equilibrium(
    system: LineSystem,
    position: np.ndarray,
    tension: np.ndarray,
    frame_velocity: np.ndarray,
    rtol: float = 1e-11,
    max_iterations: int = 300,
):
    """Newton's method on the static equations from a guess.

    Parameters
    ----------
    system : LineSystem
    position : ndarray, shape (n + 1, 3)
        First guess; the fixed nodes are already where they are held.
    tension : ndarray, shape (n,)
    frame_velocity : ndarray, shape (3,)
        Velocity of the supports' frame (the stream the line sees is the current less it).
    rtol : float
        Converged when every residual is below ``rtol`` times the tension scale.

    Returns
    -------
    position, tension : ndarray
    tension_scale : float
        The largest tension, N.
    iterations : int

    Raises
    ------
    NumericalError
        If Newton does not converge within ``max_iterations``.
    """
    model = system.model
    position, tension = position.copy(), tension.astype(float).copy()
    zero = np.zeros_like(position)
    scale = max(float(np.max(np.abs(tension))), _net_weight(model, size=True), 1.0)
    node_mass = system.isotropic_mass.max()
    sigma0 = scale / (float(model.length.min()) * node_mass) if node_mass > 0 else 0.0
    sigma, previous = sigma0, None
    shortest = float(model.length.min())
    for iteration in range(max_iterations):
        ev = system.evaluate(
            position,
            zero,
            zero,
            tension,
            frame_velocity,
            np.zeros(3),
            sigma,
            0.0,
            scale,
            inertia=False,
        )
        norm = float(np.max(np.abs(ev.residual)))
        if not math.isfinite(norm):
            break
        if norm <= max(rtol * scale, _round_off(model, position, scale)):
            return position, tension, scale, iteration
        if previous is not None:
            sigma = sigma * min(norm / previous, 10.0)
            sigma = 0.0 if sigma < 1e-9 * sigma0 else sigma
        previous = norm
        layout = system.layout
        step = layout.solve(layout.factor(ev.banded), -ev.residual)
        d_position, d_tension = system.layout.split(step)
        largest = float(np.max(np.abs(d_position)))
        shrink = min(1.0, 0.5 * shortest / largest) if largest > 0 else 1.0
        position += shrink * d_position
        tension += shrink * d_tension
        scale = max(scale, float(np.max(np.abs(tension))))
    raise NumericalError(
        "transient: the lumped line's static equilibrium did not converge "
        f"(residual {norm:.3g} N after {max_iterations} Newton iterations)"
    )


def _round_off(model, position, scale: float) -> float:
    """The residual round-off leaves, N: a position's rounding ``eps |q|`` over an
    element's length, times the axial stiffness (or the tension, if larger)."""
    stiffness = max(float(np.max(model.stiffness)), scale)
    reach = float(np.max(np.abs(position))) + float(model.node_s[-1])
    return 8 * np.finfo(float).eps * stiffness * reach / float(model.length.min())
