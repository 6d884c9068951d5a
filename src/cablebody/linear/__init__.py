"""The linearised cable: one implementation for stability (complex lambda) and frequency
response (lambda = i omega).

``LinearCable`` (one equilibrium), its transfers along the cable (:mod:`.transfer`: a
``Transfer`` family named in ``TRANSFERS``) and their ``EndResponse`` (``impedance``,
``displacement``/``force`` bases, ``states``). Derivation: docs/theory/linear_cable.md.

Usage
-----
>>> import cablebody as cb
>>> from cablebody.linear import LinearCable
>>> eq = cb.statics(case)                                        # doctest: +SKIP
>>> cable = LinearCable.from_statics(eq, drag="jacobian")         # doctest: +SKIP
>>> lam = np.array([0.1 + 1.0j, -0.2 + 3.0j])                      # 1/s, exp(lambda t)
>>> resp = cable.end_response(lam, at="top", plane="in-plane")    # doctest: +SKIP
>>> resp.impedance            # (2, 2, 2): dF/dd, force ON the support BY the cable, N/m
>>> resp.states([1.0, 0.0])   # (2, p, 4): (xi, eta, tau, theta) along resp.arc_length
>>> cable.end_impedance(lam, at="bottom", plane="lateral")         # (2, 1, 1), N/m

* ``at`` is the end that moves (and carries the body); the other end is held fixed:
  ``"top"`` (s = L) for a buoy or tethered body on an anchored line, ``"bottom"`` (s = 0)
  for a towed body below a fixed towing point. The end must have a positive tension.
* ``plane="in-plane"``: 2 x 2 in global (x, z); ``"lateral"``: 1 x 1 in y.
* ``method``: a name of ``TRANSFERS`` or a ``Transfer`` subclass.
  ``"segments"`` (default, ``segments=64``): DeLaurier TN 68's constant-coefficient
  segments from ``StaticsResult.segments(n)``, exact ``expm`` in each (converges as
  ``1/n^2``); ``"magnus"`` integrates the exact coefficients to ``rtol`` (sixth order,
  grid refined per lambda: the fast accurate one); ``"ode"`` does the same with
  ``solve_ivp`` (the independent check). ``cable.transfer(method, **options)`` is the
  transfer itself, whose ``end_response(lam, at, plane)`` is the same response.
* ``LinearCable.from_statics(eq, drag="breslin")``: Breslin's App. B (F_u = 0);
  ``rotating_stream=True``: his turning-stream added-mass term (A21);
  ``wall_tension=True``: his Table 1 (default: Table 2, the effective tension).
* ``cablebody.linear.equivalent.equivalent_response``: amplitude-dependent equivalent
  linearisation of the drag at one frequency (segments), iterated to the response.
* The impedance is regular at ``lambda = 0`` (the quasi-static stiffness is
  ``-impedance``) and for an inextensible cable. Where it does not exist (a straight
  inextensible cable moved along itself) ``.impedance`` raises and the pair of bases
  ``resp.displacement``, ``resp.force`` (columns = admissible end motions and the forces
  that go with them) gives a characteristic function without inverting anything:
  ``det(body_matrix(lam) @ resp.displacement - resp.force) = 0``.
* Force per unit end *velocity* is ``impedance / lambda``.
* A composite line (sections with their own mass, added mass, weight, diameter, drag law
  and ``EA``; clump weights, floats and mid-line bodies as point masses with their drag
  and lift) is carried across each joint and attachment by its jump matrix
  (:mod:`.junctions`: displacement continuous, the force jumping by the attachment's
  linearised load), in every transfer. The equilibrium must be planar
  (``check_linearisable``). A line resting on the seabed is modelled from its touchdown
  up: the grounded part and the moving touchdown are the boundary condition there
  (:mod:`.grounded`).
"""

from .coefficients import (
    CableConstants,
    Equilibrium,
    Stations,
    check_linearisable,
    in_plane_matrices,
    lateral_matrices,
    segment_edges,
    segment_stations,
    stations_at,
)
from .drag import DRAG_LINEARISATIONS, DragDerivatives, drag_derivatives, equivalent_derivatives
from .errors import LinearInputError, LinearisationError, LinearisationNotApplicable
from .junctions import Junction, jump, jump_polynomial
from .model import LinearCable
from .transfer import (
    TRANSFERS,
    EndResponse,
    MagnusTransfer,
    SegmentTransfer,
    SolveIvpTransfer,
    Transfer,
    TransferOptions,
    coefficient_kinks,
)

__all__ = [
    "DRAG_LINEARISATIONS",
    "TRANSFERS",
    "CableConstants",
    "DragDerivatives",
    "EndResponse",
    "Equilibrium",
    "Junction",
    "LinearCable",
    "LinearInputError",
    "LinearisationError",
    "LinearisationNotApplicable",
    "MagnusTransfer",
    "SegmentTransfer",
    "SolveIvpTransfer",
    "Stations",
    "Transfer",
    "TransferOptions",
    "check_linearisable",
    "coefficient_kinks",
    "drag_derivatives",
    "equivalent_derivatives",
    "in_plane_matrices",
    "jump",
    "jump_polynomial",
    "lateral_matrices",
    "segment_edges",
    "segment_stations",
    "stations_at",
]
