r"""The elastic catenary in closed form, and a robust two-point solve.

A uniform line of unstretched length ``L``, weight ``w`` per unit unstretched length (in the
fluid, so that the tension is the effective tension) and compliance ``C = 1/EA`` hangs
between an anchor at the origin and a fairlead at ``(span, height)``; x is horizontal,
z up, ``s`` the unstretched arc length from the anchor and ``phi`` the angle of the tangent
(pointing from anchor to fairlead) from +x.

Suspended part
--------------
With no current the horizontal tension ``H`` is constant and the vertical component grows
with the weight hung below, ``V(s) = V_0 + w (s - s_0)``, where ``V_0`` is the vertical
tension at the lower end ``s_0`` of the suspended part (the anchor, ``s_0 = 0``, or the
touchdown point, ``s_0 = L_b`` and ``V_0 = 0``). Then ``T = sqrt(H^2 + V^2)``,
``tan phi = V/H`` and, integrating ``dx/ds = (1 + T C) cos phi``,
``dz/ds = (1 + T C) sin phi`` with ``l = s - s_0``:

.. math::

    x(s) &= x_0 + \frac{H}{w}\left[\operatorname{asinh}\frac{V}{H}
            - \operatorname{asinh}\frac{V_0}{H}\right] + H C\, l \\
    z(s) &= z_0 + \frac{H}{w}\left[\sqrt{1 + (V/H)^2} - \sqrt{1 + (V_0/H)^2}\right]
            + \frac{C}{2 w}\left(V^2 - V_0^2\right)

These are evaluated in forms free of cancellation when ``w l`` is small against the
tension (a nearly straight line), using ``V - V_0 = w l``:

.. math::

    z - z_0 = l\,\frac{V_0 + V}{T_0 + T} + \frac{C}{2}\, l\,(V_0 + V), \qquad
    x - x_0 = \frac{H}{w}\operatorname{asinh}\delta + H C l, \quad
    \delta = \frac{w\, l\,(V_0 + V)}{V T_0 + V_0 T}

(the asinh subtraction formula, used when ``V_0`` and ``V`` have the same sign; a U-shaped
piece with ``V_0 < 0 < V`` uses the direct difference, which then has no cancellation).

Grounded part and friction
--------------------------
With a seabed at the anchor's height, a length ``L_b`` may rest on it (``z = 0``,
``phi = 0``); the suspended part leaves it tangentially with ``V_0 = 0``, so that
``L - L_b = V_F / w`` where ``V_F`` is the fairlead's vertical tension. Coulomb friction
(coefficient ``mu``, on the normal reaction ``w``) makes the tension fall towards the
anchor and never below zero (MoorPy's model):

.. math::

    T(s) = \max\left(0,\; H - \mu w (L_b - s)\right), \qquad 0 \le s \le L_b,

and the stretched grounded line ends at ``x(s) = s + C \int_0^s T``, which is exact as
``C l_+ (T(s) + T_A) / 2`` with ``l_+`` the part of ``[0, s]`` under tension and ``T_A`` the
anchor tension. The touchdown point is ``x_0 = x(L_b)``.

Limits
------
``H = 0`` (span 0, or the slack limit on a seabed): vertical legs, ``x = x_0`` and
``z - z_0 = l (V_0 + V)/(|V_0| + |V|) + C l (V_0 + V)/2``; a slack line without seabed is
two legs meeting at ``T = 0``. ``w = 0``: a straight bar, ``T = EA (chord/L - 1)``.

The solve
---------
The unknowns are ``H`` and ``V_F``. For a fixed ``H`` the height reached is strictly
increasing in ``V_F`` (each element's ``sin phi`` and stretch grow with ``V``); the
vertical equation is solved for ``V_F`` by a safeguarded Newton iteration inside a bracket.
Along that solution the span is increasing in ``H``: without friction its derivative is a
Schur complement of the symmetric positive-definite flexibility matrix; with friction this
was checked numerically. The horizontal equation is solved the same way, Newton with the
implicit derivative ``dX/dH - (dX/dV)(dZ/dH)/(dZ/dV)`` inside a bracket that starts at the
slack limit ``H = 0`` (both legs vertical, or the line lying straight on the seabed and
hanging vertically from the fairlead) and widens until it holds the root. The result
therefore does not depend on the first guess (Peyrot & Goulois, Computers & Structures 10,
1979, from the parabolic sag), only the number of iterations does. A buoyant line
(``w < 0``) is the mirror image in z of a sinking one; a fairlead below the anchor (no
seabed) is the same line run backwards, ``V_0 -> -V_F``.

No equilibrium (:class:`~cablebody.statics.errors.NoEquilibriumError`): an inextensible
line not longer than the chord; a slack weightless line; with a seabed, a fairlead on or
below it, or a line longer than the L-shape (straight on the seabed, vertical to the
fairlead), which would pile up in an undetermined shape.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import NoEquilibriumError, StaticsError

__all__ = ["CatenarySolution", "solve_catenary"]

_EPS = np.finfo(float).eps
_MAX_OUTER = 200
_MAX_INNER = 200


# ----------------------------------------------------------------------- closed forms
def _asinhc(d: float) -> float:
    """``asinh(d)/d``, 1 at 0 (series below 1e-3, where the quotient loses digits)."""
    if abs(d) < 1e-3:
        d2 = d * d
        return 1.0 - d2 / 6.0 + 0.075 * d2 * d2
    return math.asinh(d) / d


def _suspended(h_tension, v_low, v_high, ell, w, compliance):
    """Extent of a suspended catenary piece and its partial derivatives.

    Parameters
    ----------
    h_tension : float
        ``H >= 0``, N.
    v_low, v_high : float
        Vertical tension at the lower and upper end of the piece, ``v_high = v_low + w ell``, N.
    ell : float
        Unstretched length of the piece, m.
    w : float
        Weight per unit length, > 0, N/m.
    compliance : float
        ``1/EA``, 1/N.

    Returns
    -------
    tuple of float
        ``(dx, dz, dx/dH, dx/dV, dz/dH, dz/dV)``: the horizontal and vertical extent (m) and
        their derivatives (m/N) at fixed ``ell``, with both end vertical tensions moving
        together (``dV``).
    """
    H, va, vf = h_tension, v_low, v_high
    ta = math.hypot(H, va)
    tf = math.hypot(H, vf)
    vsum = va + vf
    tsum = ta + tf
    if tsum == 0.0:  # a piece of zero length with no tension
        return 0.0, 0.0, math.inf, 0.0, 0.0, ell * compliance
    dz_rigid = ell * vsum / tsum
    if va >= 0.0 or vf <= 0.0:
        denom = vf * ta + va * tf  # no cancellation: both terms have one sign
        q = ell * vsum / denom if denom != 0.0 else 0.0
        dx_rigid = H * q * _asinhc(w * q)
        # (sin phi_f - sin phi_a)/w without cancellation
        dsin = H * H * q / (ta * tf) if H > 0.0 else 0.0
    else:  # U-shaped piece: the direct differences have no cancellation
        dx_rigid = (H / w) * (math.asinh(vf / H) - math.asinh(va / H)) if H > 0.0 else 0.0
        dsin = (vf / tf - va / ta) / w
    dx = dx_rigid + H * ell * compliance
    dz = dz_rigid + 0.5 * ell * vsum * compliance
    if H > 0.0:
        dx_dh = dx_rigid / H - dsin + ell * compliance
        dx_dv = -H * ell * vsum / (ta * tf * tsum)
    else:
        dx_dh, dx_dv = math.inf, 0.0
    dz_dv = dsin + ell * compliance
    return dx, dz, dx_dh, dx_dv, dx_dv, dz_dv


def _line_ends(H, vf, w, length, compliance, friction, seabed):
    """Fairlead position and its Jacobian for given ``H`` and fairlead vertical tension.

    Returns ``(X, Z, dX/dH, dX/dV_F, dZ/dH, dZ/dV_F)``, m and m/N, for a sinking line
    (``w > 0``) with the anchor at the origin.
    """
    if not seabed or vf >= w * length:
        return _suspended(H, vf - w * length, vf, length, w, compliance)
    # part of the line on the seabed, leaving it with V = 0 at the touchdown
    hanging = vf / w
    grounded = length - hanging
    dx, dz, dx_dh, _, dz_dh, _ = _suspended(H, 0.0, vf, hanging, w, compliance)
    drop = friction * w * grounded
    anchor_tension = max(0.0, H - drop)
    taut = grounded if drop <= H else H / (friction * w)  # grounded length under tension
    x = grounded + compliance * taut * (H + anchor_tension) / 2 + dx
    tf = math.hypot(H, vf)
    # 1 - cos(phi_f) and sin(phi_f) at the fairlead, exact forms
    one_minus_cos = vf * vf / (tf * (tf + H)) if tf > 0.0 else 1.0
    sin_f = vf / tf if tf > 0.0 else 1.0
    dx_dv = (-one_minus_cos + compliance * (H - anchor_tension)) / w
    dz_dv = (sin_f + compliance * vf) / w
    return x, dz, dx_dh + compliance * taut, dx_dv, dz_dh, dz_dv


# ----------------------------------------------------------------------- result
@dataclass(frozen=True)
class CatenarySolution:
    """An elastic catenary between an anchor at the origin and a fairlead.

    Attributes
    ----------
    horizontal_tension : float
        ``H``, N, constant along the suspended part.
    vertical_tension : float
        Vertical tension component at the lower end of the suspended part, N: at the anchor
        when nothing rests on the seabed (negative when the line leaves the anchor
        downwards), 0 at the touchdown point otherwise.
    anchor_tension, fairlead_tension : float
        Tension at the two ends, N.
    length_on_seabed : float
        Unstretched length resting on the seabed, m.
    iterations : int
        Iterations of the horizontal (outer) equation; 0 for a closed-form answer.
    residual : float
        Largest mismatch of the fairlead's position, m.
    span, height, length, weight, compliance, friction : float
        The line solved: anchor-to-fairlead horizontal and vertical distance (m), unstretched
        length (m), weight in the fluid (N/m, negative if buoyant), ``1/EA`` (1/N) and the
        seabed friction coefficient.
    """

    horizontal_tension: float
    vertical_tension: float
    anchor_tension: float
    fairlead_tension: float
    length_on_seabed: float
    iterations: int
    residual: float
    span: float
    height: float
    length: float
    weight: float
    compliance: float
    friction: float = 0.0

    # ------------------------------------------------------------------ end values
    @property
    def fairlead_vertical_tension(self) -> float:
        """Vertical tension component at the fairlead, ``V_0 + w (L - L_b)``, N."""
        return self.vertical_tension + self.weight * (self.length - self.length_on_seabed)

    @property
    def anchor_horizontal_tension(self) -> float:
        """Horizontal tension at the anchor (less than ``H`` with seabed friction), N."""
        if self.length_on_seabed > 0.0:
            return self.anchor_tension
        return self.horizontal_tension

    @property
    def anchor_vertical_tension(self) -> float:
        """Vertical tension component at the anchor, N (0 with line on the seabed)."""
        return 0.0 if self.length_on_seabed > 0.0 else self.vertical_tension

    @property
    def anchor_force(self) -> np.ndarray:
        """Force of the line on the anchor, ``(F_x, F_z)``, N (along the tangent)."""
        return np.array([self.anchor_horizontal_tension, self.anchor_vertical_tension])

    @property
    def fairlead_force(self) -> np.ndarray:
        """Force of the line on the fairlead, ``(F_x, F_z)``, N (towards the line)."""
        return -np.array([self.horizontal_tension, self.fairlead_vertical_tension])

    @property
    def anchor_angle(self) -> float:
        """Tangent angle at the anchor from +x, rad."""
        return math.atan2(self.anchor_vertical_tension, self.anchor_horizontal_tension)

    @property
    def fairlead_angle(self) -> float:
        """Tangent angle at the fairlead from +x, rad."""
        return math.atan2(self.fairlead_vertical_tension, self.horizontal_tension)

    # ------------------------------------------------------------------ along the line
    def profile(self, s) -> np.ndarray:
        """Position, tension and angle at unstretched arc lengths from the anchor.

        Parameters
        ----------
        s : array_like, shape (n,), m
            Arc lengths in ``[0, length]``.

        Returns
        -------
        ndarray, shape (4, n)
            Rows ``x`` (m), ``z`` (m), effective tension ``T`` (N) and tangent angle ``phi``
            (rad), anchor at the origin.
        """
        s = np.atleast_1d(np.asarray(s, dtype=float))
        if s.ndim != 1:
            raise ValueError(f"profile: s must be one-dimensional, got shape {s.shape}")
        slack = 1e-12 * self.length
        if s.size and (s.min() < -slack or s.max() > self.length + slack):
            raise ValueError(
                f"profile: arc lengths must lie in [0, {self.length:g}] m, "
                f"got [{s.min():g}, {s.max():g}]"
            )
        s = np.clip(s, 0.0, self.length)
        if self.weight == 0.0:
            return self._straight_profile(s)
        sign = 1.0 if self.weight > 0.0 else -1.0  # a buoyant line is the mirror image in z
        w = abs(self.weight)
        H = self.horizontal_tension
        v0 = sign * self.vertical_tension
        C = self.compliance
        grounded_length = self.length_on_seabed
        with np.errstate(divide="ignore", invalid="ignore"):
            # grounded part (tension falling by mu w per metre towards the anchor)
            mu_w = self.friction * w
            if grounded_length > 0.0 and mu_w > 0.0:
                tension_g = np.maximum(0.0, H - mu_w * (grounded_length - s))
                slack_end = max(0.0, grounded_length - H / mu_w)
            else:
                tension_g = np.full_like(s, H)
                slack_end = 0.0
            taut = np.maximum(s - slack_end, 0.0)
            x_g = s + C * taut * (tension_g + self.anchor_tension) / 2
            x_touchdown = (
                grounded_length
                + C * max(0.0, grounded_length - slack_end) * (H + self.anchor_tension) / 2
            )
            # suspended part
            ell = np.maximum(s - grounded_length, 0.0)
            v = v0 + w * ell
            t0 = math.hypot(H, v0)
            t = np.hypot(H, v)
            vsum = v0 + v
            tsum = t0 + t
            dz = np.where(tsum > 0.0, ell * vsum / np.where(tsum > 0, tsum, 1.0), 0.0)
            dz = dz + 0.5 * C * ell * vsum
            if H > 0.0:
                denom = v * t0 + v0 * t
                q = np.where(denom != 0.0, ell * vsum / np.where(denom != 0, denom, 1.0), 0.0)
                d = w * q
                small = np.abs(d) < 1e-3
                asinhc = np.where(
                    small, 1.0 - d * d / 6.0 + 0.075 * d**4, np.arcsinh(d) / np.where(small, 1, d)
                )
                same_sign = (v0 >= 0.0) | (v <= 0.0)
                dx_same = H * q * asinhc
                dx_u = (H / w) * (np.arcsinh(v / H) - np.arcsinh(v0 / H))
                dx = np.where(same_sign, dx_same, dx_u) + H * C * ell
                phi_s = np.arctan2(v, H)
            else:
                dx = np.zeros_like(s)
                phi_s = np.where(v > 0, np.pi / 2, np.where(v < 0, -np.pi / 2, 0.0))
        on_seabed = s < grounded_length
        x = np.where(on_seabed, x_g, x_touchdown + dx)
        z = np.where(on_seabed, 0.0, dz)
        tension = np.where(on_seabed, tension_g, t)
        phi = np.where(on_seabed, 0.0, phi_s)
        return np.vstack([x, sign * z, tension, sign * phi])

    def extreme_points(self) -> list[tuple[float, float, float]]:
        """The points where the line's height or tension can be extreme, in closed form.

        On a grounded part the height is the seabed's and the tension rises towards the
        touchdown; on the suspended part ``T = hypot(H, V)`` with ``V`` linear in ``s``,
        and the height is monotonic except through the vertex ``V = 0``. So the ends, the
        touchdown point and the vertex (when the vertical tension changes sign along the
        suspended part) hold every extreme of ``z`` and ``T``: the statics' checks read
        them here instead of sampling a dense profile.

        Returns
        -------
        list of (s, z, T), 2 to 4 of them
            Unstretched arc length from the anchor (m), height above the anchor (m),
            effective tension (N), as plain floats.
        """
        H = self.horizontal_tension
        grounded = self.length_on_seabed
        points = [
            (0.0, 0.0, self.anchor_tension),
            (self.length, self.height, self.fairlead_tension),
        ]
        if grounded > 0.0:
            points.append((grounded, 0.0, H))
        if self.weight != 0.0 and H > 0.0:
            sign = 1.0 if self.weight > 0.0 else -1.0
            w = abs(self.weight)
            v0 = sign * self.vertical_tension
            suspended = self.length - grounded
            if v0 < 0.0 < v0 + w * suspended:
                ell = -v0 / w  # the vertex, where V = 0 (profile(): dz with v = 0)
                dz = ell * v0 / (math.hypot(H, v0) + H) + 0.5 * self.compliance * ell * v0
                points.append((grounded + ell, sign * dz, H))
        return points

    def _straight_profile(self, s: np.ndarray) -> np.ndarray:
        fraction = s / self.length
        angle = math.atan2(self.height, self.span)
        return np.vstack(
            [
                fraction * self.span,
                fraction * self.height,
                np.full_like(s, self.fairlead_tension),
                np.full_like(s, angle),
            ]
        )

    # ------------------------------------------------------------------ stiffness
    def stiffness(self) -> np.ndarray:
        """Analytic end stiffness of the fairlead (the anchor held fixed).

        Returns
        -------
        ndarray, shape (2, 2), N/m
            ``K[i, j] = d(tension component i at the fairlead)/d(fairlead coordinate j)``
            with components ``(H, V_F)`` and coordinates ``(x, z)``: minus the derivative of
            the force on the fairlead, the sign of MoorPy's ``Line.KB``. Symmetric and
            positive definite without friction; zero horizontal rows and columns for a
            slack line with ``H = 0``.
        """
        if self.weight == 0.0:
            chord = math.hypot(self.span, self.height)
            n = np.array([self.span, self.height]) / chord
            axial = 1.0 / (self.compliance * self.length)
            return axial * np.outer(n, n) + self.fairlead_tension / chord * (
                np.eye(2) - np.outer(n, n)
            )
        sign = 1.0 if self.weight > 0.0 else -1.0
        w = abs(self.weight)
        vf = sign * self.fairlead_vertical_tension
        H = self.horizontal_tension
        _, _, x_h, x_v, z_h, z_v = _line_ends(
            H, vf, w, self.length, self.compliance, self.friction, self.length_on_seabed > 0
        )
        if H == 0.0 or not math.isfinite(x_h):
            k = np.array([[0.0, 0.0], [0.0, 1.0 / z_v]])
        else:
            k = np.linalg.inv(np.array([[x_h, x_v], [z_h, z_v]]))
        mirror = np.diag([1.0, sign])  # z -> -z for a buoyant line
        return mirror @ k @ mirror


# ----------------------------------------------------------------------- the solve
def _check_inputs(span, height, length, weight, compliance, friction, rtol, seabed):
    values = dict(
        span=span,
        height=height,
        length=length,
        weight=weight,
        compliance=compliance,
        friction=friction,
        rtol=rtol,
    )
    for name, value in values.items():
        if not math.isfinite(value):
            raise ValueError(f"solve_catenary: {name} must be finite, got {value!r}")
    if span < 0:
        raise ValueError(f"solve_catenary: span must be >= 0 (mirror the line), got {span!r}")
    if length <= 0:
        raise ValueError(f"solve_catenary: length must be > 0, got {length!r}")
    if compliance < 0:
        raise ValueError(f"solve_catenary: compliance 1/EA must be >= 0, got {compliance!r}")
    if friction < 0:
        raise ValueError(f"solve_catenary: friction must be >= 0, got {friction!r}")
    if friction > 0 and not seabed:
        raise ValueError("solve_catenary: friction needs seabed=True")
    if not 0 < rtol < 1:
        raise ValueError(f"solve_catenary: rtol must be in (0, 1), got {rtol!r}")


def solve_catenary(
    span: float,
    height: float,
    length: float,
    weight: float,
    compliance: float = 0.0,
    seabed: bool = False,
    friction: float = 0.0,
    rtol: float = 1e-12,
) -> CatenarySolution:
    """Equilibrium of a uniform line hung between an anchor and a fairlead, no current.

    Parameters
    ----------
    span : float
        Horizontal distance from the anchor to the fairlead, >= 0, m.
    height : float
        ``z_fairlead - z_anchor``, m; any sign without seabed, > 0 with one.
    length : float
        Unstretched length, > 0, m.
    weight : float
        Weight in the fluid per unit unstretched length, N/m: > 0 sinks, < 0 floats (the
        mirror image in z), 0 a straight elastic line.
    compliance : float
        ``1/EA``, 1/N; 0 for an inextensible line.
    seabed : bool
        A flat seabed at the anchor's height on which part of a sinking line may rest.
    friction : float
        Coulomb friction coefficient of the seabed (needs ``seabed``).
    rtol : float
        Tolerance on the fairlead position relative to the larger of the length and the
        chord.

    Returns
    -------
    CatenarySolution

    Raises
    ------
    NoEquilibriumError
        If no equilibrium exists or its tension is not determined: an inextensible line not
        longer than the chord, a slack weightless line, a seabed case with the fairlead on
        or below the seabed, or a line so long that it would pile up on the seabed.
    StaticsError
        If the iteration did not converge (a bug: the problem is bracketed).
    ValueError
        For inputs outside the domain above (negative span or length, NaN, ...).
    """
    span, height, length, weight = float(span), float(height), float(length), float(weight)
    compliance, friction, rtol = float(compliance), float(friction), float(rtol)
    _check_inputs(span, height, length, weight, compliance, friction, rtol, seabed)
    chord = math.hypot(span, height)
    line = dict(
        span=span,
        height=height,
        length=length,
        weight=weight,
        compliance=compliance,
        friction=friction,
    )
    if seabed and height <= 0.0:
        raise NoEquilibriumError(
            f"catenary: with a seabed the fairlead must be above the anchor, got height "
            f"{height:g} m"
        )
    if compliance == 0.0 and chord >= length * (1.0 - 16 * _EPS):
        # 12 digits: the two lengths may agree to 6 (a line cut to the chord).
        raise NoEquilibriumError(
            f"catenary: an inextensible line of length {length:.12g} m cannot span a chord "
            f"of {chord:.12g} m (length - chord = {length - chord:.3g} m) with a finite "
            "tension"
        )
    if weight == 0.0:
        return _straight_line(**line)
    sign = 1.0 if weight > 0.0 else -1.0
    w = abs(weight)
    seabed = bool(seabed) and weight > 0.0  # a buoyant line rises off a seabed below it
    tol = rtol * max(length, chord)

    # reduce to a sinking line with the fairlead not below the anchor
    z_target = sign * height
    reversed_line = z_target < 0.0 and not seabed
    z_target = abs(z_target)
    v_floor = 0.0 if seabed else 0.5 * w * length  # vertical equation: V_F above this

    def height_solve(H, vf):
        """V_F with Z(H, V_F) = z_target: safeguarded Newton in a bracket."""
        lo, hi = v_floor, math.inf
        vf = max(vf, lo)
        for _ in range(_MAX_INNER):
            ends = _line_ends(H, vf, w, length, compliance, friction, seabed)
            mismatch = ends[1] - z_target
            if abs(mismatch) <= 0.1 * tol:
                return vf, ends
            if mismatch < 0.0:
                lo = vf
            else:
                hi = vf
            if hi - lo <= 4 * _EPS * hi < math.inf:
                return vf, ends
            slope = ends[5]
            new = vf - mismatch / slope if slope > 0.0 else math.nan
            if not lo < new < hi:
                new = 0.5 * (lo + hi) if hi < math.inf else 2.0 * vf + w * length
            vf = new
        raise StaticsError(f"catenary: vertical equation did not converge for {line}")

    # the slack limit H = 0 (both legs vertical, or hanging straight down to the seabed)
    vf_slack, ends_slack = height_solve(0.0, w * length)
    if span <= ends_slack[0] + tol:
        if span < ends_slack[0] - tol:
            raise NoEquilibriumError(
                f"catenary: the line ({length:.6g} m) is longer than needed to reach the "
                f"fairlead lying straight on the seabed; it would pile up there (at most "
                f"{_longest_on_seabed(span, z_target, w, compliance):.6g} m reaches it)"
            )
        H, vf, iterations = 0.0, vf_slack, 0
    else:
        H, vf, iterations = _horizontal_solve(
            span, z_target, length, w, compliance, tol, height_solve, line
        )
    if reversed_line:  # the reversed line: the anchor's vertical tension becomes -V_F
        vf = w * length - vf
    return _solution(H, vf, iterations, sign, line, w, seabed)


def _longest_on_seabed(span: float, height: float, w: float, compliance: float) -> float:
    """The longest line that reaches the fairlead from the anchor on a seabed, m.

    The L-shaped slack limit ``H = 0``: straight and unloaded along the seabed for the
    whole span, then hanging vertically to the fairlead, where the leg of unstretched
    length ``l`` rises ``l + C w l^2 / 2 = height`` under its own weight; the root is
    written ``2 h / (1 + sqrt(1 + 2 C w h))`` to stay exact as ``C -> 0``.
    """
    leg = 2.0 * height / (1.0 + math.sqrt(1.0 + 2.0 * compliance * w * height))
    return span + leg


def _horizontal_solve(span, z_target, length, w, compliance, tol, height_solve, line):
    """H with X(H, V_F(H)) = span, by safeguarded Newton with the implicit derivative."""
    # first guess: Peyrot & Goulois (1979), from the parabolic sag of a suspended line
    chord2 = span * span + z_target * z_target
    if length * length > chord2:
        lam = math.sqrt(3.0 * ((length * length - z_target * z_target) / (span * span) - 1.0))
        lam = min(lam, 1e6)
    else:
        lam = 0.2
    H = max(abs(w * span / (2.0 * lam)), 1e-12 * w * length)
    if compliance > 0.0 and chord2 > length * length:  # taut: the straight line's stretch
        chord = math.sqrt(chord2)
        H = max(H, (chord / length - 1.0) / compliance * span / chord)
    vf = 0.5 * w * (z_target / math.tanh(lam) + length)
    lo, hi = 0.0, math.inf
    for iterations in range(1, _MAX_OUTER + 1):
        vf, ends = height_solve(H, vf)
        x, _, x_h, x_v, z_h, z_v = ends
        mismatch = x - span
        if abs(mismatch) <= tol:
            return H, vf, iterations
        if mismatch < 0.0:
            lo = H
        else:
            hi = H
        if hi - lo <= 4 * _EPS * hi < math.inf:
            break
        slope = x_h - x_v * z_h / z_v  # dX/dH along Z = z_target
        new = H - mismatch / slope if slope > 0.0 else math.nan
        if not lo < new < hi:
            if hi == math.inf:
                new = 10.0 * H
            elif lo == 0.0:
                new = 0.1 * hi
            else:
                new = math.sqrt(lo * hi) if hi > 4.0 * lo else 0.5 * (lo + hi)
        # predictor for V_F along the constraint, kept inside the vertical bracket by the solve
        vf = vf - z_h / z_v * (new - H)
        H = new
    raise StaticsError(
        f"catenary: horizontal equation did not converge (mismatch {mismatch:.3g} m) for {line}"
    )


def _solution(H, vf, iterations, sign, line, w, seabed):
    """Package a solved state (sinking frame), with the residual recomputed at it."""
    length, compliance, friction = line["length"], line["compliance"], line["friction"]
    x, z, *_ = _line_ends(H, vf, w, length, compliance, friction, seabed)
    residual = max(abs(x - line["span"]), abs(z - sign * line["height"]))
    if seabed and vf < w * length:
        grounded = length - vf / w
        v0 = 0.0
        anchor_tension = max(0.0, H - friction * w * grounded)
    else:
        grounded = 0.0
        v0 = vf - w * length
        anchor_tension = math.hypot(H, v0)
    return CatenarySolution(
        horizontal_tension=H,
        vertical_tension=sign * v0,
        anchor_tension=anchor_tension,
        fairlead_tension=math.hypot(H, vf),
        length_on_seabed=grounded,
        iterations=iterations,
        residual=residual,
        **line,
    )


def _straight_line(span, height, length, weight, compliance, friction):
    """A weightless elastic line: straight, with the tension of its stretch."""
    chord = math.hypot(span, height)
    if compliance == 0.0 or chord <= length:
        raise NoEquilibriumError(
            f"catenary: a weightless line of length {length:g} m over a chord of {chord:g} m "
            "is slack (or inextensible): its shape and tension are not determined"
        )
    tension = (chord / length - 1.0) / compliance
    return CatenarySolution(
        horizontal_tension=tension * span / chord,
        vertical_tension=tension * height / chord,
        anchor_tension=tension,
        fairlead_tension=tension,
        length_on_seabed=0.0,
        iterations=0,
        residual=0.0,
        span=span,
        height=height,
        length=length,
        weight=weight,
        compliance=compliance,
        friction=friction,
    )
