"""The time integrators a transient may use: scipy's ``solve_ivp`` methods, by name.

Each is a tiny class that says which ``solve_ivp`` method it is and what extra it needs
from the model (the implicit ones: the Jacobian). :data:`INTEGRATORS` is the name-to-class
table; ``"auto"`` is :data:`DEFAULT_INTEGRATOR` (Radau), the fastest at equal accuracy on
the Hopland manoeuvres (benchmarks/README.md, "Transient"), or RK45 above 64 elements.

scipy's ``BDF`` is left out on purpose: started at the exact steady tow (where the
right-hand side is zero to rounding), its Newton convergence test reads the rounding noise
as divergence and the step size collapses within the first second.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
from scipy.integrate import Radau as ScipyRadau
from scipy.linalg import get_lapack_funcs

if TYPE_CHECKING:
    from .model import LinkedElementModel

__all__ = [
    "AUTO_EXPLICIT_ABOVE",
    "DEFAULT_EXPLICIT",
    "DEFAULT_INTEGRATOR",
    "INTEGRATORS",
    "Integrator",
    "integrator",
]


class Integrator:
    """A ``solve_ivp`` method and the options it needs from the model.

    Subclasses set :attr:`method` (the ``solve_ivp`` name) and :attr:`implicit`, and may
    extend :meth:`options`.
    """

    method: ClassVar[str]
    implicit: ClassVar[bool] = False
    description: ClassVar[str] = ""

    def options(self, model: LinkedElementModel) -> dict[str, Any]:
        """Extra keyword arguments for ``solve_ivp``."""
        return {}

    @property
    def solver_class(self):
        """What ``solve_ivp`` is given as ``method``: the scipy name, or a solver class."""
        return self.method


class ExplicitRungeKutta(Integrator):
    """An explicit embedded Runge-Kutta pair: its step is bounded by the drag damping rate."""


class RK45(ExplicitRungeKutta):
    method = "RK45"
    description = "Dormand-Prince 5(4), explicit (Vaz & Patel used a 4(5) Runge-Kutta)"


class DOP853(ExplicitRungeKutta):
    method = "DOP853"
    description = "Dormand-Prince 8(5,3), explicit, for tight tolerances"


class ImplicitWithJacobian(Integrator):
    """An implicit (stiff) method, given the model's Jacobian (one vectorised call)."""

    implicit = True

    def options(self, model: LinkedElementModel) -> dict[str, Any]:
        return {"jac": model.jacobian}


class _RadauDirectLapack(ScipyRadau):
    """scipy's Radau IIA with its dense LU factorisations made straight to LAPACK.

    The scheme, error control and Newton iteration are scipy's; only the two linear-algebra
    calls change: ``scipy.linalg.lu_factor``/``lu_solve`` check and batch their arguments,
    which for the 10-40 unknowns of a towed cable costs more than the factorisation itself
    (a quarter of the run time). ``getrf``/``getrs`` are what they call underneath.
    """

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        if not isinstance(self.J, np.ndarray):  # pragma: no cover - the Jacobian is dense
            return

        def lu(matrix):
            self.nlu += 1
            (getrf, getrs) = get_lapack_funcs(("getrf", "getrs"), (matrix,))
            factors, pivots, _ = getrf(matrix, overwrite_a=True)
            return factors, pivots, getrs

        def solve_lu(factorisation, rhs):
            factors, pivots, getrs = factorisation
            solution, _ = getrs(factors, pivots, rhs, overwrite_b=True)
            return solution

        self.lu = lu
        self.solve_lu = solve_lu


class Radau(ImplicitWithJacobian):
    method = "Radau"
    description = "Radau IIA order 5, implicit (L-stable)"

    @property
    def solver_class(self):
        return _RadauDirectLapack


class LSODA(ImplicitWithJacobian):
    method = "LSODA"
    description = "ODEPACK LSODA: Adams, switching to BDF when the problem turns stiff"


#: Name (``[simulation] method``) to class.
INTEGRATORS: dict[str, type[Integrator]] = {
    "RK45": RK45,
    "DOP853": DOP853,
    "Radau": Radau,
    "LSODA": LSODA,
}

#: What ``method = "auto"`` means: the implicit method up to :data:`AUTO_EXPLICIT_ABOVE`
#: elements, the explicit one above (the implicit method's dense LU grows as n^3, the
#: explicit one's step count only as n, through the chain's highest frequency).
DEFAULT_INTEGRATOR = "Radau"
DEFAULT_EXPLICIT = "RK45"
AUTO_EXPLICIT_ABOVE = 64


def integrator(name: str, elements: int = 1) -> Integrator:
    """The integrator of a name of :data:`INTEGRATORS`, or of ``"auto"`` for ``elements``."""
    if name == "auto":
        name = DEFAULT_INTEGRATOR if elements <= AUTO_EXPLICIT_ABOVE else DEFAULT_EXPLICIT
    return INTEGRATORS[name]()
