"""The generalised-alpha scheme, in the form that holds the equations at the step's end.

Chung & Hulbert's (1993) generalised-alpha method, written as Arnold & Brüls (2007) do for
constrained mechanical systems: with positions ``q``, velocities ``v``, the true
accelerations ``q''`` and the scheme's acceleration-like variable ``a``,

    q_{k+1} = q_k + h v_k + h^2 (1/2 - beta) a_k + h^2 beta a_{k+1}
    v_{k+1} = v_k + h (1 - gamma) a_k + h gamma a_{k+1}
    (1 - alpha_m) a_{k+1} + alpha_m a_k = (1 - alpha_f) q''_{k+1} + alpha_f q''_k

and the equations of motion and the element constraints hold at ``t_{k+1}`` exactly. The
parameters follow from ``rho_inf``, the spectral radius at infinite frequency:
``alpha_m = (2 rho - 1)/(rho + 1)``, ``alpha_f = rho/(rho + 1)``,
``gamma = 1/2 - alpha_m + alpha_f``, ``beta = (gamma + 1/2)^2 / 4``: second order, and
unconditionally stable (docs/theory/transient_lumped.md, section 4). Each step solves
the equations at ``t_{k+1}`` for ``q_{k+1}`` and the tensions by Newton's method, with the
banded Jacobian, so a step costs ``O(n)``; the step is chosen from the local error
estimate, not from the axial wave speed.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

__all__ = ["GeneralisedAlpha", "State"]


@dataclass(frozen=True)
class GeneralisedAlpha:
    """The scheme's parameters for a spectral radius ``rho_inf`` (0 to 1)."""

    rho_inf: float

    @cached_property
    def alpha_m(self) -> float:
        return (2 * self.rho_inf - 1) / (self.rho_inf + 1)

    @cached_property
    def alpha_f(self) -> float:
        return self.rho_inf / (self.rho_inf + 1)

    @cached_property
    def gamma(self) -> float:
        return 0.5 - self.alpha_m + self.alpha_f

    @cached_property
    def beta(self) -> float:
        return 0.25 * (self.gamma + 0.5) ** 2

    @cached_property
    def error_constant(self) -> float:
        """``C`` of the local position error ``C h^2 (a_{k+1} - a_k)``.

        With ``a_k`` close to ``q''(t_k + (alpha_m - alpha_f) h)``, one step leaves the
        position in error by ``h^3 q''' (beta + (alpha_m - alpha_f)/2 - 1/6)``, and
        ``a_{k+1} - a_k`` is ``h q'''`` (Zienkiewicz & Xie's estimate, 1991, for Newmark's
        scheme, where the constant is ``beta - 1/6``); the velocity's ``h^2`` term vanishes
        for this ``gamma``.
        """
        return abs(self.beta + 0.5 * (self.alpha_m - self.alpha_f) - 1.0 / 6.0)

    def factors(self, step: float) -> tuple[float, float]:
        """``dq''/dq`` and ``dv/dq`` at the step's end, 1/s^2 and 1/s."""
        da = 1.0 / (self.beta * step**2)
        return (1 - self.alpha_m) / (1 - self.alpha_f) * da, self.gamma / (self.beta * step)

    def predict(self, state: State, step: float) -> np.ndarray:
        """Positions at the step's end with ``a`` unchanged."""
        return state.position + step * state.velocity + 0.5 * step**2 * state.pseudo

    def update(self, state: State, step: float, position: np.ndarray):
        """``(a, v, q'')`` at the step's end from its positions."""
        gamma, alpha_m, alpha_f, beta = self.gamma, self.alpha_m, self.alpha_f, self.beta
        pseudo = position - state.position
        pseudo -= step * state.velocity
        pseudo -= (step**2 * (0.5 - beta)) * state.pseudo
        pseudo *= 1.0 / (beta * step**2)
        velocity = state.velocity + step * ((1 - gamma) * state.pseudo + gamma * pseudo)
        acceleration = (1 - alpha_m) * pseudo
        acceleration += alpha_m * state.pseudo
        acceleration -= alpha_f * state.acceleration
        acceleration *= 1.0 / (1 - alpha_f)
        return pseudo, velocity, acceleration

    def rescaled(self, state: State, old_step: float, new_step: float) -> State:
        """The state with ``a`` moved to the next step's length.

        ``a_k - q''_k`` is ``(alpha_m - alpha_f) h q'''``: it scales with the step, so a
        change of step keeps the scheme's second order.
        """
        if new_step == old_step:
            return state
        pseudo = state.acceleration + (new_step / old_step) * (state.pseudo - state.acceleration)
        return State(
            state.time, state.position, state.velocity, pseudo, state.acceleration, state.tension
        )


@dataclass(frozen=True)
class State:
    """The line at one instant (arrays of nodes ``(n + 1, 3)`` and elements ``(n,)``).

    Attributes
    ----------
    time : float, s
    position, velocity, pseudo, acceleration : ndarray
        m, m/s, the scheme's ``a`` and the true acceleration (m/s^2), relative to the
        supports' frame.
    tension : ndarray, N
    """

    time: float
    position: np.ndarray
    velocity: np.ndarray
    pseudo: np.ndarray
    acceleration: np.ndarray
    tension: np.ndarray
