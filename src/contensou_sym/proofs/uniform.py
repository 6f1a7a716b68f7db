"""The uniform-pressure law in balls, and the maximum errors of its two-point Padé fits proved.

The derivation (:func:`contensou_sym.derive.uniform.branches`, :func:`~.uniform.elliptic_parts`) gives
X ∈ {F, M} of a flat punch as A(k)·E(m) + B(k)·K(m), A and B rational, m = k² on k ≤ 1 and m = 1/k² on
k > 1.  In x = k (k ≤ 1) or x = u = 1/k (k ≥ 1), m = x² on both sides, and the reduced value (F/k on
k ≤ 1, kM on k ≥ 1, as in :mod:`.law_error`) is a(x)·E(x²) + b(x)·K(x²).  Four pieces:

* **series**, x ∈ [0, 1/2] (k ≤ 1/2 and k ≥ 2): with K = (π/2) Σ κ_n m^n, κ_n = ((1/2)_n/n!)², and
  E = (π/2) Σ κ_n m^n/(1 − 2n), and (π/2)·a, (π/2)·b Laurent polynomials over ℚ, the reduced value is
  a power series in x with exact rational coefficients (the cancellation of the closed form near
  k = 0 and ∞, like 1/k² and k⁴, happens exactly; the negative powers vanish, checked), every
  coefficient at most Σ|(π/2) a_i| + Σ|(π/2) b_i| (|κ_n| ≤ 1), so the tail is bounded as in
  :class:`.exact_law.ExactSeries`;
* **elliptic**, x ∈ [1/2, 1] (1/2 ≤ k ≤ 2): the series of K(m + h) at a point by Arb
  (``acb_series.elliptic_k``) and of E by Legendre's E = (1 − m)(2m dK/dm + K).  On a ball of x the
  series in m are the coefficientwise unions of those at the two ends m_lo, m_hi (every derivative
  of K and of E is monotone on [0, 1): K = (π/2) Σ κ_n m^n has positive coefficients, E − E(0) negative
  ones — far tighter than Arb's K of a ball near 1), composed with m(ξ + h) − m(ξ) = 2ξh + h².
  At x = 1 (k = 1) K has a logarithmic
  singularity, and every derivative of X from some order on is infinite: a subinterval [1 − ε, 1]
  gets a zeroth-order enclosure only.  There b = (1 − m)·b̃ (the K coefficient vanishes at k = 1,
  checked), E ∈ [1, E(1 − δ)] (E decreases to E(1) = 1) and, with m_1 = 1 − m ∈ [0, δ],
  0 ≤ m_1 K ≤ δ ln(4/√δ)/(1 − δ), from K = Σ κ_n m_1^n (ln(4/√m_1) + r_n) (DLMF 19.12.1,
  r_n = −Σ_{j≤n} 1/(j(2j − 1)) ≤ 0), i.e. ln(4/√m_1) ≤ K ≤ ln(4/√m_1)/(1 − m_1), both sides
  increasing in m_1 on [0, 1/2].  The enclosure is O(ε ln(1/ε)) wide, so the subdivision goes to
  ε ~ 1e−13 at a maximum at k = 1 (where the fits (n = 1) have theirs).

:func:`fit_max_error` encloses max |fit/X − 1| over k ∈ [0, ∞] for the fits of
:func:`contensou_sym.derive.uniform.two_point_pade`.
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

import sympy as sp
from flint import acb, acb_series, arb, arb_series

from ..base.store import stored
from ..derive import uniform
from ..derive.calculus import DerivationError
from ..derive.symbols import k
from .exact_law import ExactSeries, laurent
from .law_error import KINDS, RationalLaw
from .maximum import Enclosure, Piece, enclose_max, interval_ball
from .polynomial import rational_function

__all__ = ["UniformLaw", "uniform_law", "fit_max_error", "elliptic_coefficients"]

HALF = Fraction(1, 2)
X = sp.Symbol("x", positive=True)   # k on k ≤ 1, 1/k on k ≥ 1


def elliptic_coefficients(n: int) -> tuple[list[Fraction], list[Fraction]]:
    """(κ_j, ε_j), j < n: K(m) = (π/2) Σ κ_j m^j, E(m) = (π/2) Σ ε_j m^j, κ_j = (C(2j, j)/4^j)²,
    ε_j = κ_j/(1 − 2j)."""
    kappa, c = [], Fraction(1)
    for j in range(n):
        if j:
            c *= Fraction(2 * j - 1, 2 * j)
        kappa.append(c * c)
    return kappa, [kj / (1 - 2 * j) for j, kj in enumerate(kappa)]


def _in_m_squared(coeffs: list[Fraction]) -> list[Fraction]:
    """Σ c_j m^j as a series in x, m = x²."""
    out = [Fraction(0)] * (2 * len(coeffs))
    out[::2] = coeffs
    return out


class UniformLaw:
    """F or M of the uniform pressure in balls: ``series_piece(side)`` and ``elliptic(side, x0, n, touches_one)``
    of the reduced value in x (side "inner": x = k, "outer": x = 1/k)."""

    def __init__(self, name: str, n_series: int = 520):
        self.name = name
        inner, outer = uniform.branches(name)
        self.parts = {}
        self.series = {}
        kappa, eps = elliptic_coefficients(n_series // 2 + 8)
        if any(abs(x) > 1 for x in kappa + eps):
            raise DerivationError("an elliptic coefficient exceeds 1")
        for side, branch in (("inner", inner), ("outer", outer)):
            A, B = uniform.elliptic_parts(branch, side)
            if side == "inner":
                w = 1 / k if name == "force" else 1
                a, b = (sp.cancel(w * P).subs(k, X) for P in (A, B))
            else:
                w = 1 if name == "force" else k
                a, b = (sp.cancel((w * P).subs(k, 1 / X)) for P in (A, B))
            btilde = sp.cancel(b / (1 - X**2))
            if sp.fraction(btilde)[1].subs(X, 1) == 0:
                raise DerivationError(f"{name} {side}: the K coefficient does not vanish at k = 1")
            self.parts[side] = (rational_function(a, X), rational_function(btilde, X), rational_function(b, X))
            # the series piece: (π/2)·a, (π/2)·b as Laurent polynomials over ℚ in x
            la, lb = (laurent(sp.expand(sp.pi / 2 * P), X) for P in (a, b))
            p = max(0, *(-j for part in (la, lb) for j in part))
            Pa, Pb = ([part.get(i - p, Fraction(0)) for i in range(max(part) + p + 1)] for part in (la, lb))
            self.series[side] = ExactSeries.of_products(((Pa, _in_m_squared(eps)), (Pb, _in_m_squared(kappa))),
                                                        p, n_series, f"uniform {name} {side}")

    def elliptic(self, side: str, x0: arb, n: int, touches_one: bool) -> arb_series:
        """The series (length n) of the reduced value at x = x0 + h, x0 ⊂ (0, 1]; if
        ``touches_one`` (x0 reaches 1) only the zeroth coefficient is finite: the enclosure over the
        ball."""
        a, btilde, b = self.parts[side]
        if touches_one:
            lo_x = x0.lower()
            dU = (1 - lo_x * lo_x).abs_upper()   # m_1 = 1 − x² ∈ [0, dU] on [lo_x, 1]
            if not dU < arb(1) / 2:
                return arb_series([arb("nan")] * n, prec=n)
            if dU == 0:                          # x = 1: E(1) = 1, m_1 K → 0
                E, m1K = arb(1), arb(0)
            else:
                E = arb(1).union(acb(1 - dU).elliptic_e().real.abs_upper())
                m1K = arb(0).union(dU * (4 / dU.sqrt()).log() / (1 - dU))
            return arb_series([a(x0) * E + btilde(x0) * m1K] + [arb("nan")] * (n - 1), prec=n)
        ends = (x0.lower(), x0.upper())
        Ks, Es = zip(*(_ke_series(x_end * x_end, n) for x_end in ends))
        K = arb_series([c0.union(c1) for c0, c1 in zip(Ks[0].coeffs(), Ks[1].coeffs())], prec=n)
        E = arb_series([c0.union(c1) for c0, c1 in zip(Es[0].coeffs(), Es[1].coeffs())], prec=n)
        shift = arb_series([0, 2 * x0, 1], prec=n)      # m(ξ + h) − m(ξ), m = x²
        xs = arb_series([x0, 1], prec=n)
        return a(xs) * E(shift) + b(xs) * K(shift)


def _ke_series(m: arb, n: int) -> tuple[arb_series, arb_series]:
    """The series (length n) of K(m + h) and E(m + h) at a point m < 1: K by Arb, E by Legendre's
    E = (1 − m)(2m dK/dm + K)."""
    Kc = acb_series([acb(m), 1], prec=n + 1).elliptic_k()
    K = arb_series([c.real for c in Kc.coeffs()], prec=n + 1)
    M = arb_series([m, 1], prec=n)
    K_n = arb_series(K.coeffs()[:n], prec=n)
    return K_n, (1 - M) * (2 * M * K.derivative() + K_n)


@lru_cache(maxsize=None)
def uniform_law(name: str) -> UniformLaw:
    return UniformLaw(name)


def pieces(name: str, kind: str, law: RationalLaw) -> list[Piece]:
    """The four pieces of e = R/X − 1 (or R − X) for the uniform law of ``name``."""
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
    Xu = uniform_law(name)
    force = name == "force"

    def combine(approx, value, factor):
        if kind == "rel":
            return approx / value - 1
        return (approx - value) * factor if factor is not None else approx - value

    def approx_of(side, x):
        return law.inner(x) if side == "inner" else law.far(x)

    def factor_of(side, x):
        return (x if force else None) if side == "inner" else (None if force else x)

    out = []
    for side in ("inner", "outer"):
        def series_piece(a, b, n, side=side):
            x = arb_series([interval_ball(a, b), 1], prec=n)
            return combine(approx_of(side, x), Xu.series[side](interval_ball(a, b), n), factor_of(side, x))

        def elliptic_piece(a, b, n, side=side):
            x0 = interval_ball(a, b)
            x = arb_series([x0, 1], prec=n)
            value = Xu.elliptic(side, x0, n, b == 1)
            if b == 1:
                v0 = value.coeffs()[0]
                e0 = combine(approx_of(side, x0), v0, factor_of(side, x0))
                return arb_series([e0] + [arb("nan")] * (n - 1), prec=n)
            return combine(approx_of(side, x), value, factor_of(side, x))

        if side == "inner":
            k_series, k_elliptic = (lambda a, b: (a, b)), (lambda a, b: (a, b))
        else:
            k_series = k_elliptic = (lambda a, b: (1 / b, 1 / a if a else None))
        out.append(Piece(f"{side} series", Fraction(0), HALF, series_piece, k_series))
        out.append(Piece(f"{side} elliptic", HALF, Fraction(1), elliptic_piece, k_elliptic))
    return out


def fit_max_error(name: str, n: int, a: int, kind: str = "rel") -> Enclosure:
    """The enclosure of max |e| over k ∈ [0, ∞] of the uniform-pressure two-point Padé fit of degree
    n matching a terms at 0 (:func:`contensou_sym.derive.uniform.two_point_pade`)."""
    law = uniform.two_point_pade(name, n, a)
    if law is None:
        raise ValueError(f"there is no two-point Padé law of degree {n} with a = {a} for {name}")
    return _fit_max_error(name, str(law), kind)


@stored
def _fit_max_error(name: str, law: str, kind: str) -> Enclosure:
    expr = sp.sympify(law, locals={"k": k})
    return enclose_max(pieces(name, kind, RationalLaw.of(name, expr)))
