"""A ladder of rational friction laws between the fits (1.4), (1.6) and the exact law (1.3), (1.5).

Two families, both indexed by the degree n of the denominator in k:

* **two-point Padé** ``pade[m/n]``: F ≈ k A(k)/B(k) of type [n/n] and M ≈ A(k)/B(k) of type
  [n−1/n], with the 2n free coefficients fixed by matching a terms of the series at k = 0 and
  b = 2n − a terms at k = ∞ (the Zhuravlev–Kireenkov route; (1.4) and (1.6) are n = 1, a = b = 1).
  Of the splits (a, b) the one with the smallest maximum relative error among those that keep
  the physics is the ladder's rung;
* **minimax** ``minimax[m/n]``: the best approximation of the same type in relative error on
  [0, ∞), computed by the Remez algorithm in mpmath after the change of variable
  t = k/(1 + k) ∈ [0, 1].

Every law keeps F(0) = 0, F → 1, M(0) = 3π/16, M ~ 1/(5k) *exactly* (they are built in), and
:func:`physical_checks` proves the rest (no pole on [0, ∞), F ≤ 1, F increasing, M decreasing)
with Sturm sequences over ℚ(π).

Representation.  In t the laws read F = t·P(t)/Q(t) and M = (1 − t)·P(t)/Q(t) with deg P = n − 1,
deg Q = n and Q(0) = 1: the form evaluated in float64 by :mod:`contensou_sym.numeric.laws`
(t and 1 − t are bounded, so nothing overflows at large k).  The minimax coefficients are
computed once by :func:`fit_all` and committed in :mod:`contensou_sym.generate._ladder_data` as 30-digit
decimals; the constrained coefficients (P(1) = Q(1) for F; P(0) = 3π/16, P(1) = Q(1)/5 for M)
are not stored but re-derived exactly, so the constraints hold exactly.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from functools import lru_cache
from typing import Sequence

import mpmath
import sympy as sp

from . import contact, pade
from .minimax import alternant
from .pade import QUANTITY_NAMES, error_report, exact_value
from .symbols import k
from ..base.store import stored

__all__ = [
    "Law",
    "two_point_pade",
    "derive_pade_rung",
    "law_from_free",
    "physical_checks",
    "fit_all",
    "remez",
]

T = sp.Symbol("t", nonnegative=True)  # t = k/(1 + k): a private variable of the fits
MAX_DEGREE = 7


def _weight(name: str, var: sp.Expr = T) -> sp.Expr:
    """F = t·S(t), M = (1 − t)·S(t)."""
    return var if name == "force" else 1 - var


@dataclass(frozen=True)
class Law:
    """One rational law, F ≈ t·P(t)/Q(t) or M ≈ (1 − t)·P(t)/Q(t) with t = k/(1 + k).

    ``num`` and ``den`` are the exact coefficients of P and Q in increasing powers of t
    (den[0] = 1); ``split`` is (a, b), the series terms matched at k = 0 and k = ∞, for a
    two-point Padé law, and (c0, c1), the Taylor coefficients of S matched at t = 0 and t = 1
    (see :func:`end_conditions`), for a minimax law.

    >>> law = law_from_free(("force", 1, 0, 1), ["0.5"])     # F = t·P/Q, P(1) = Q(1) re-derived
    >>> law
    Law(quantity='force', family='minimax', n=1, num=(3/2,), den=(1, 1/2), split=(0, 1))
    >>> law.name, law.degree, law.expr()
    ('minimax[1/1]', (1, 1), 3*k/(2*(3*k/2 + 1)))
    """

    quantity: str
    family: str
    n: int
    num: tuple[sp.Expr, ...]
    den: tuple[sp.Expr, ...]
    split: tuple[int, int] | None = field(default=None)

    @property
    def degree(self) -> tuple[int, int]:
        """Type [m/n] in k: [n/n] for F, [n−1/n] for M."""
        return (self.n if self.quantity == "force" else self.n - 1, self.n)

    @property
    def name(self) -> str:
        m, n = self.degree
        return f"{self.family}[{m}/{n}]"

    def expr_t(self) -> sp.Expr:
        P = sum(c * T**j for j, c in enumerate(self.num))
        Q = sum(c * T**j for j, c in enumerate(self.den))
        return _weight(self.quantity) * P / Q

    def expr(self) -> sp.Expr:
        """The law as a rational function of k (numerator and denominator expanded, B(0) = 1).

        >>> law_from_free(("force", 1, 0, 1), ["0.5"]).expr()
        3*k/(2*(3*k/2 + 1))
        """
        return _normalise_k(self.expr_t().subs(T, k / (1 + k)))


def _normalise_k(expr: sp.Expr) -> sp.Expr:
    num, den = sp.fraction(sp.cancel(sp.together(expr)))
    c0 = sp.Poly(den, k).eval(0)
    return sp.expand(num / c0) / sp.expand(den / c0)


def _from_k(expr: sp.Expr, name: str, n: int, family: str, split=None) -> Law:
    """Law from a rational function of k: S(t) = law(t/(1−t)) / weight, normalised Q(0) = 1."""
    S = sp.cancel(sp.together(expr.subs(k, T / (1 - T)) / _weight(name)))
    P, Q = (sp.Poly(p, T) for p in sp.fraction(S))
    q0 = Q.eval(0)
    num = tuple(sp.simplify(c / q0) for c in reversed(P.all_coeffs()))
    den = tuple(sp.simplify(c / q0) for c in reversed(Q.all_coeffs()))
    num += (sp.Integer(0),) * (n - len(num))
    den += (sp.Integer(0),) * (n + 1 - len(den))
    return Law(name, family, n, num, den, split)


# ================================================================ two-point Padé ===============

def two_point_pade(name: str, n: int, a: int, series: tuple | None = None) -> sp.Expr | None:
    """The rational law of type [n/n] (F, with F(0) = 0) or [n−1/n] (M) matching ``a`` series
    coefficients at k = 0 and b = 2n − a at k = ∞, or None if no such law exists.

    F: matched at 0 are the coefficients of k¹ … k^a, at ∞ those of k⁰ … k^{−(b−1)};
    M: at 0 those of k⁰ … k^{a−1}, at ∞ those of k^{−1} … k^{−b}.  (1.4), (1.6) are n = 1, a = 1.
    The conditions are linearised (B·F − numerator = O(·) at both ends) and solved exactly over
    ℚ(π) (π kept as a symbol while solving); the linearised conditions are the true ones when
    B(0) ≠ 0 and deg B = n, which is checked.  ``series``: (coefficients at 0 in k, at ∞ in
    1/k), at least 2n + 3 of each, of another law (default: the Hertz law's, pade.exact_series).

    >>> two_point_pade("force", 1, 1)                         # (1.4), normalised B(0) = 1
    3*pi*k/(8*(3*pi*k/8 + 1))
    >>> two_point_pade("force", 1, 2)
    Traceback (most recent call last):
        ...
    ValueError: a must be in 1..1 for n = 1, got 2
    """
    pade.check_quantity(name)
    b = 2 * n - a
    if not (1 <= a <= 2 * n - 1):
        raise ValueError(f"a must be in 1..{2 * n - 1} for n = {n}, got {a}")
    PI = sp.Symbol("PI", positive=True)
    ca = sp.symbols(f"a0:{n}")
    cb = sp.symbols(f"b1:{n + 1}")
    A = sum(c * k**j for j, c in enumerate(ca))
    B = 1 + sum(c * k ** (j + 1) for j, c in enumerate(cb))
    num = k * A if name == "force" else A
    z, inf = pade.exact_series(name, 2 * n + 3) if series is None else series
    ser0 = sum(c.subs(sp.pi, PI) * k**j for j, c in enumerate(z))
    u = sp.Symbol("u", positive=True)
    ser_inf = sum(d.subs(sp.pi, PI) * u**j for j, d in enumerate(inf))
    lo, lo_inf = (1, 0) if name == "force" else (0, 1)
    eqs = [sp.expand(B * ser0 - num).coeff(k, j) for j in range(lo, lo + a)]
    # at ∞ multiply by u^n: B̂(u) = u^n B(1/u), N̂(u) = u^n num(1/u); match u^lo_inf … of B̂·F∞ − N̂
    Bh = sp.expand(B.subs(k, 1 / u) * u**n)
    Nh = sp.expand(num.subs(k, 1 / u) * u**n)
    ex = sp.expand(Bh * ser_inf - Nh)
    eqs += [ex.coeff(u, j) for j in range(lo_inf, lo_inf + b)]
    sol = sp.linsolve(eqs, [*ca, *cb])
    if not sol:
        return None
    (vals,) = sol
    if any(v.free_symbols & set(ca + cb) for v in vals):
        return None  # underdetermined: the linearised system is singular
    if sp.simplify(vals[-1]) == 0:
        return None  # deg B < n: the conditions at ∞ are not met by the true quotient
    law = (num / B).subs(dict(zip([*ca, *cb], vals)))
    return _normalise_k(sp.cancel(law).subs(PI, sp.pi))


@lru_cache(maxsize=None)
def pade_candidates(name: str, n: int) -> tuple[tuple[int, sp.Expr | None], ...]:
    """(a, law or None) for every split a = 1 … 2n − 1."""
    return tuple((a, two_point_pade(name, n, a)) for a in range(1, 2 * n))


def _float_max_rel(law: sp.Expr, name: str, npts: int = 400) -> float:
    """A quick sampled max |rel. error| (15 digits) used only to rank the splits."""
    R = sp.lambdify(k, law, "mpmath")
    worst = 0.0
    with mpmath.workdps(20):
        for i in range(1, npts):
            t = (1 - mpmath.cospi(mpmath.mpf(i) / npts)) / 2
            kk = t / (1 - t)
            worst = max(worst, abs(float(R(kk) / exact_value(name, kk, 20) - 1)))
    return worst


# ================================================================ physics ======================

# Exact root exclusion for polynomials in k with coefficients in ℚ[π]: each coefficient is kept
# as {power of π: Fraction}; its sign is decided by evaluating at 60 digits (a nonzero element of
# ℚ[π] is nonzero, π being transcendental, and its value is far above the rounding error).
# Roots in (0, ∞) are excluded by Descartes' rule of signs on the Möbius images of (0, 1) and
# (1, ∞) (Vincent's theorem: the recursion ends for square-free polynomials).

PI = sp.Symbol("PI", positive=True)  # π as a plain symbol inside the exact polynomial arithmetic


def kpi_poly(poly) -> sp.Poly:
    """``poly`` (an expression in k and π, or such a Poly) as a Poly in (k, PI) over ℚ."""
    if isinstance(poly, sp.Poly) and poly.gens == (k, PI):
        P = poly
    else:
        # coefficients in ℚ(π): clear the π-denominator, keeping signs (multiply by |d(π)|)
        expr = poly.as_expr() if isinstance(poly, sp.Poly) else sp.sympify(poly)
        n, d = sp.fraction(sp.together(sp.expand(expr.subs(sp.pi, PI))))
        if d.has(k):
            raise ValueError(f"poly must be a polynomial in k, got denominator {d}")
        sd = _csign(_pi_coeffs(sp.Poly(d, k, PI))[0])
        P = sp.Poly(sp.expand(n * sd), k, PI)
    if not (P.domain.is_QQ or P.domain.is_ZZ):
        raise ValueError(f"poly must be a polynomial in k over Q[pi], got domain {P.domain}")
    return P


def _pi_coeffs(poly, square_free: bool = False) -> list[dict[int, Fraction]]:
    """Coefficients in increasing powers of k, each as {power of π: Fraction} (of the
    square-free part if ``square_free``)."""
    P = kpi_poly(poly)
    if P.is_zero:
        return [dict()]
    if square_free and P.degree(k) > 1:
        P = sp.Poly(sp.sqf_part(P), k, PI)
    out: list[dict[int, Fraction]] = [dict() for _ in range(P.degree(k) + 1)]
    for (ek, ep), c in P.terms():
        out[ek][ep] = Fraction(int(c.p), int(c.q))
    return out


def _csign(c: dict[int, Fraction]) -> int:
    c = {e: r for e, r in c.items() if r != 0}
    if not c:
        return 0
    with mpmath.workdps(60):
        v = sum(mpmath.mpf(r.numerator) / r.denominator * mpmath.pi**e for e, r in c.items())
        scale = sum(abs(mpmath.mpf(r.numerator) / r.denominator) * mpmath.pi**e for e, r in c.items())
        if abs(v) <= scale * mpmath.mpf(10) ** -50:
            raise ArithmeticError("sign of a coefficient not decided at 60 digits")
        return 1 if v > 0 else -1


def _cadd(a: dict, b: dict) -> dict:
    out = dict(a)
    for e, r in b.items():
        out[e] = out.get(e, 0) + r
    return out


def _shift1(cs: list[dict]) -> list[dict]:
    """p(k) → p(k + 1) (Taylor shift by repeated synthetic division)."""
    cs = [dict(c) for c in cs]
    d = len(cs) - 1
    for i in range(d):
        for j in range(d - 1, i - 1, -1):
            cs[j] = _cadd(cs[j], cs[j + 1])
    return cs


def _sign_changes(cs: list[dict]) -> int:
    s = [x for x in (_csign(c) for c in cs) if x != 0]
    return sum(1 for x, y in zip(s, s[1:]) if x != y)


def has_positive_root(poly: sp.Expr, max_depth: int = 40) -> bool:
    """True iff the polynomial ``poly`` (in k, coefficients in ℚ[π]) has a root in (0, ∞)."""
    try:
        return _descartes_search(_pi_coeffs(poly), max_depth)
    except ArithmeticError:  # a multiple root stops Vincent's recursion: use the square-free part
        return _descartes_search(_pi_coeffs(poly, square_free=True), max_depth)


def _descartes_search(cs: list[dict], max_depth: int) -> bool:
    if all(_csign(c) == 0 for c in cs):
        raise ValueError("poly must not vanish identically")
    stack = [(cs, 0)]
    while stack:
        cs, depth = stack.pop()
        while cs and _csign(cs[0]) == 0:  # a root at the left end of the interval: not inside
            cs = cs[1:]
        v = _sign_changes(cs)
        if v == 0:
            continue
        if v % 2 == 1:
            return True  # Descartes: an odd number of sign changes ⇒ a root
        if depth >= max_depth:
            raise ArithmeticError("root isolation did not terminate (multiple root?)")
        if _csign(_sum(cs)) == 0:
            return True  # a root at the split point
        right = _shift1(cs)  # roots in (1, ∞) of this image
        left = _shift1(cs[::-1])  # roots in (0, 1): (1 + x)^d p(1/(1 + x))
        stack += [(right, depth + 1), (left, depth + 1)]
    return False


def _sum(cs: list[dict]) -> dict:
    out: dict = {}
    for c in cs:
        out = _cadd(out, c)
    return out


def physical_checks(law: sp.Expr, name: str) -> dict[str, bool]:
    """The physics a law A(k)/B(k) must keep, each proved exactly (polynomials over ℚ[π]):

    * ``value at 0``, ``limit at ∞``: F(0) = 0, F → 1 | M(0) = 3π/16, kM → 1/5;
    * ``no pole``: B(0) ≠ 0 and B has no root in (0, ∞);
    * ``monotone``: the numerator A'B − AB' of the derivative has no root in (0, ∞) and the
      right sign at k = 1 (F increasing, M decreasing);
    * ``F <= 1`` (force only): 1 − F = (B − A)/B with B − A free of roots in (0, ∞) and of the
      sign of B at 0; ``M > 0`` (moment only): A(0)B(0) > 0 and A has no root in (0, ∞).

    >>> physical_checks(pade.force_pade(), "force")
    {'value at 0': True, 'limit at ∞': True, 'no pole': True, 'monotone': True, 'F <= 1': True}
    >>> physical_checks(k / (1 - k), "force")
    {'value at 0': True, 'limit at ∞': False, 'no pole': False, 'monotone': True, 'F <= 1': False}
    """
    pade.check_quantity(name)
    c = pade.pade_conditions()
    num, den = sp.fraction(sp.together(law))
    A, B = kpi_poly(num), kpi_poly(den)

    def target(x: sp.Expr) -> sp.Poly:
        return sp.Poly(sp.sympify(x).subs(sp.pi, PI), PI)

    out = {}
    gap_deg = B.degree(k) - A.degree(k)
    # lim k^j·A/B at ∞ = LC(A)/LC(B) when deg B − deg A = j; the leading coefficients are in ℚ[π]
    lcA, lcB = (sp.Poly(P.as_expr().coeff(k, P.degree(k)), PI) for P in (A, B))
    A0, B0 = (sp.Poly(P.as_expr().subs(k, 0), PI) for P in (A, B))
    if name == "force":
        out["value at 0"] = A0.is_zero
        out["limit at ∞"] = gap_deg == 0 and (lcA - lcB * target(c["F(oo)"])).is_zero
    else:
        out["value at 0"] = (A0 - B0 * target(c["M(0)"])).is_zero
        out["limit at ∞"] = gap_deg == 1 and (lcA - lcB * target(c["kM(oo)"])).is_zero
    out["no pole"] = pi_value(B, 0) != 0 and not has_positive_root(B)
    dA = A.diff(k) * B - A * B.diff(k)
    want = 1 if name == "force" else -1
    out["monotone"] = not has_positive_root(dA) and pi_value(dA, 1) == want
    if name == "force":
        gap = B - A  # 1 − F = (B − A)/B
        out["F <= 1"] = gap.is_zero or (not has_positive_root(gap) and pi_value(gap, 0) * pi_value(B, 0) > 0)
    else:
        out["M > 0"] = pi_value(A, 0) * pi_value(B, 0) > 0 and not has_positive_root(A)
    return out


def pi_value(P: sp.Poly, x: int) -> int:
    """Exact sign of P(x, π) for a Poly in (k, PI) and an integer x."""
    cs = _pi_coeffs(P)
    acc: dict = {}
    for j, cj in enumerate(cs):
        acc = _cadd(acc, {e: r * x**j for e, r in cj.items()})
    return _csign(acc)


def select_pade_split(name: str, n: int) -> tuple[int, int] | None:
    """(a, b) of the two-point Padé law of degree n to put on the ladder: of the splits that keep
    the physics (:func:`physical_checks`), the one with the smallest sampled max rel. error."""
    best = None
    for a, law in pade_candidates(name, n):
        if law is None or not all(physical_checks(law, name).values()):
            continue
        err = _float_max_rel(law, name)
        if best is None or err < best[0]:
            best = (err, a)
    return None if best is None else (best[1], 2 * n - best[1])


def derive_pade_rung(name: str, n: int, split: tuple[int, int]) -> Law:
    """The two-point Padé law of degree n for the split (a, b), from scratch.

    >>> derive_pade_rung("force", 1, (1, 1))
    Law(quantity='force', family='pade', n=1, num=(3*pi/8,), den=(1, -1 + 3*pi/8), split=(1, 1))
    """
    return _from_k(two_point_pade(name, n, split[0]), name, n, "pade", tuple(split))


# ================================================================ minimax (Remez) ==============

def _s_exact(name: str, t: mpmath.mpf, dps: int) -> tuple[mpmath.mpf, mpmath.mpf]:
    """(S(t), dS/dt) of the exact law: S = F/t or M/(1 − t), k = t/(1 − t), dk/dt = 1/(1 − t)².

    At t = 0 the force's S = F/t is taken at t = 10^−dps (an error of that order).
    """
    with mpmath.workdps(dps + 5):
        if name == "force" and t == 0:
            t = mpmath.mpf(10) ** -dps
        kk = t / (1 - t)
        F = exact_value(name, kk, dps + 5)
        dF = exact_value(name, kk, dps + 5, derivative=True) / (1 - t) ** 2
        if name == "force":
            return F / t, (dF * t - F) / t**2
        return F / (1 - t), (dF * (1 - t) + F) / (1 - t) ** 2


# A minimax fit is specified by ``spec = (name, n, c0, c1)``: S = P/Q with deg P = n − 1,
# deg Q = n, Q(0) = 1, matching c0 Taylor coefficients of the exact S at t = 0 and c1 at t = 1
# (c1 ≥ 1 always: F → 1, M ~ 1/(5k); for M c0 ≥ 1: M(0) = 3π/16).  For F, c0 = 1 fixes F'(0)
# and c1 = 2 removes the 1/k term at ∞; for M, c0 = 2 gives M'(0) = 0 and c1 = 2 removes the
# 1/k² term.  The matched coefficients are solved for exactly ("pivots") in terms of the rest.

@stored
def s_series(name: str, order: int) -> tuple[tuple[sp.Expr, ...], tuple[sp.Expr, ...]]:
    """Taylor coefficients of the exact S(t) at t = 0 (in t) and at t = 1 (in w = 1 − t)."""
    w = sp.Symbol("w", positive=True)
    z, inf = pade.exact_series(name, order + 2)
    e_in, _ = contact.branches(name)
    s0 = sp.series(sp.cancel(e_in.subs(k, T / (1 - T)) / _weight(name)), T, 0, order).removeO()
    u = w / (1 - w)  # 1/k at t = 1 − w
    s1 = sp.series(sum(d * u**j for j, d in enumerate(inf)) / _weight(name, 1 - w), w, 0, order).removeO()
    return (tuple(sp.simplify(s0.coeff(T, j)) for j in range(order)),
            tuple(sp.simplify(s1.coeff(w, j)) for j in range(order)))


def _symbols(n: int) -> tuple[tuple[sp.Symbol, ...], tuple[sp.Symbol, ...]]:
    return sp.symbols(f"p0:{n}"), sp.symbols(f"q1:{n + 1}")


@stored
def end_conditions(spec: tuple) -> tuple[tuple[sp.Symbol, ...], dict[sp.Symbol, sp.Expr]]:
    """(free symbols, {pivot: exact linear expression in the free ones}) for ``spec``."""
    name, n, c0, c1 = spec
    ps, qs = _symbols(n)
    w = sp.Symbol("w", positive=True)
    S0, S1 = s_series(name, max(c0, c1) + 1)
    P = sum(c * T**j for j, c in enumerate(ps))
    Q = 1 + sum(c * T ** (j + 1) for j, c in enumerate(qs))
    r0 = sp.expand(P - sum(c * T**j for j, c in enumerate(S0)) * Q)
    r1 = sp.expand((P - sum(c * w**j for j, c in enumerate(S1)) * Q).subs(T, 1 - w))
    eqs = [r0.coeff(T, j) for j in range(c0)] + [r1.coeff(w, j) for j in range(c1)]
    if c0 + c1 <= n:
        pivots = list(ps[:c0]) + list(ps[n - c1:])
    else:
        pivots = list(ps) + list(qs[n - (c0 + c1 - n):])
    sol = sp.linsolve(eqs, pivots)
    if not sol:
        raise ValueError(f"end conditions {spec} cannot be met")
    (vals,) = sol
    free = tuple(x for x in (*ps, *qs) if x not in pivots)
    if any(v.free_symbols - set(free) for v in vals):
        raise ValueError(f"end conditions {spec} do not fix the pivots")
    return free, {pv: sp.expand(v) for pv, v in zip(pivots, vals)}


@lru_cache(maxsize=None)
def _pivot_funcs(spec: tuple):
    free, piv = end_conditions(spec)
    return tuple((pv, sp.lambdify(free, e, "mpmath")) for pv, e in piv.items())


def _unpack(spec: tuple, free: Sequence) -> tuple[list, list]:
    """Coefficients (P, Q) at the working precision from the free ones (pivots re-derived)."""
    name, n, c0, c1 = spec
    fsyms, _ = end_conditions(spec)
    vals = dict(zip(fsyms, free))
    for pv, fn in _pivot_funcs(spec):
        vals[pv] = fn(*free) if fsyms else fn()
    ps, qs = _symbols(n)
    return [mpmath.mpf(vals[x]) for x in ps], [mpmath.mpf(1)] + [mpmath.mpf(vals[x]) for x in qs]


def _n_free(spec: tuple) -> int:
    return len(end_conditions(spec)[0])


def _rel_err(name, p, q, t, dps, with_derivative=False):
    S, dS = _s_exact(name, t, dps)
    P, dP = mpmath.polyval(p[::-1], t, derivative=True)
    Q, dQ = mpmath.polyval(q[::-1], t, derivative=True)
    e = P / (Q * S) - 1
    if not with_derivative:
        return e
    de = (dP * Q * S - P * (dQ * S + Q * dS)) / (Q * S) ** 2
    return e, de


def _extrema(name, p, q, dps, npts=600):
    """(t, e(t)) at every local extremum of the relative error, the endpoints included."""
    ts = [(1 - mpmath.cospi(mpmath.mpf(i) / npts)) / 2 for i in range(npts + 1)]
    ts[-1] = 1 - mpmath.mpf(10) ** -12
    vals = [_rel_err(name, p, q, t, dps, True) for t in ts]
    out = [(ts[0], vals[0][0])]
    for i in range(1, npts - 1):
        d0, d1 = vals[i][1], vals[i + 1][1]
        if d0 * d1 < 0:
            tr = mpmath.findroot(lambda tt: _rel_err(name, p, q, tt, dps, True)[1], (ts[i], ts[i + 1]),
                                 solver="anderson")
            out.append((tr, _rel_err(name, p, q, tr, dps)))
    out.append((mpmath.mpf(1), mpmath.mpf(0)))
    return out


def _affine(spec: tuple) -> tuple:
    """The affine maps free → (P coefficients, Q coefficients) as float arrays (c, M): c + M x."""
    import numpy as np

    nf = _n_free(spec)
    with mpmath.workdps(20):
        p0, q0 = _unpack(spec, [mpmath.mpf(0)] * nf)
        cols = [_unpack(spec, [mpmath.mpf(int(i == j)) for i in range(nf)]) for j in range(nf)]
    c = np.array([float(x) for x in p0 + q0])
    M = np.array([[float(x) for x in pj + qj] for pj, qj in cols]).T - c[:, None]
    return c, M


def lawson_seed(spec: tuple, npts: int = 2000, iters: int = 300) -> list[float]:
    """Near-minimax start for Remez (float64): linearised least squares of P − S·Q with
    Sanathanan–Koerner weights 1/(S·Q_old)² (the residual is then the relative error), then a
    damped Lawson update of the weights, w ← w·|e|^½.  Returns the iterate of smallest max |e|
    (the iteration is not monotone)."""
    import numpy as np

    name, n = spec[:2]
    c, M = _affine(spec)
    ts = (1 - np.cos(np.pi * (np.arange(npts) + 0.5) / npts)) / 2
    with mpmath.workdps(20):
        S = np.array([float(_s_exact(name, mpmath.mpf(float(t)), 20)[0]) for t in ts])
    V = np.vander(ts, n + 1, increasing=True)
    Vp, Vq = V[:, :n], V
    # residual P(t_i) − S_i·Q(t_i) = A x + b, with (p, q) = c + M x
    A = np.hstack([Vp, -S[:, None] * Vq]) @ M
    b = np.hstack([Vp, -S[:, None] * Vq]) @ c
    w = np.full(npts, 1.0 / npts)
    qvals = np.ones(npts)
    best = (np.inf, None)
    for it in range(iters):
        sw = np.sqrt(w) / (S * np.abs(qvals))
        x = np.linalg.lstsq(A * sw[:, None], -b * sw, rcond=None)[0]
        coef = c + M @ x
        qvals = Vq @ coef[n:]
        e = (Vp @ coef[:n]) / (S * qvals) - 1
        if np.all(qvals > 0) and np.abs(e).max() < best[0]:
            best = (np.abs(e).max(), x)
        if it >= 20:  # plain SK iterations first, then Lawson
            w = w * np.sqrt(np.abs(e))
            w /= w.sum()
    if best[1] is None:
        raise ArithmeticError(f"no pole-free seed for {spec}")
    return list(best[1])


def remez(spec: tuple, dps: int = 40, tol: float = 1e-14, maxiter: int = 40):
    """Best rational approximation S = P/Q (t-form) in relative error under the end conditions
    of ``spec``, by Remez exchange seeded with :func:`lawson_seed`.

    Unknowns: the free coefficients and the levelled error E; equations
    P(t_i) = S_exact(t_i)·(1 + σ(−1)^i E)·Q(t_i) at m = n_free + 1 reference points, solved by
    Newton (mpmath ``findroot``); the reference is exchanged for the alternant of the new error.
    Returns (free coefficients, E, max |e| found) at ``dps`` digits.

    >>> free, E, emax = remez(("force", 1, 0, 1), dps=20)    # F ≈ t(1 + q)/(1 + q t)
    >>> mpmath.nstr(free[0], 12), mpmath.nstr(E, 12), mpmath.nstr(emax, 12)
    ('0.547269691117', '0.313363304733', '0.313363304733')
    """
    name, n = spec[:2]
    m = _n_free(spec) + 1
    with mpmath.workdps(dps):
        free = [mpmath.mpf(x) for x in lawson_seed(spec)]
        E = mpmath.mpf(0)
        for it in range(maxiter):
            p, q = _unpack(spec, free)
            ext = _extrema(name, p, q, dps)
            ref = alternant(ext, m)
            emax = max(abs(e) for _, e in ext)
            if it > 0 and abs(emax - abs(E)) <= tol * abs(E):
                break
            if len(ref) < m:
                raise ArithmeticError(f"{spec}: only {len(ref)} alternation points of {m}")
            E0 = max(abs(e) for _, e in ref)
            sgn0 = mpmath.sign(ref[0][1])
            tref = [t for t, _ in ref]
            Sref = [_s_exact(name, t, dps)[0] for t in tref]

            def system(*x):
                pp, qq = _unpack(spec, list(x[:-1]))
                return [mpmath.polyval(pp[::-1], t) - S * (1 + sgn0 * (-1) ** i * x[-1]) * mpmath.polyval(qq[::-1], t)
                        for i, (t, S) in enumerate(zip(tref, Sref))]

            sol = mpmath.findroot(system, free + [E0], tol=mpmath.mpf(10) ** (-dps + 8), maxsteps=50)
            sol = [sol] if m == 1 else list(sol)
            free, E = sol[:-1], sol[-1]
            qroots = [r for r in mpmath.polyroots(_unpack(spec, free)[1][::-1], maxsteps=200, extraprec=60)
                      if abs(mpmath.im(r)) < 1e-20 and 0 <= mpmath.re(r) <= 1]
            if qroots:
                raise ArithmeticError(f"Remez step put a pole in [0, 1] at t = {qroots}")
        p, q = _unpack(spec, free)
        emax = max(abs(e) for _, e in _extrema(name, p, q, dps))
        return free, abs(E), emax


def law_from_free(spec: tuple, free_str: Sequence[str]) -> Law:
    """Exact law from decimal strings of the free coefficients; the pivots are re-derived
    exactly, so the end conditions (F(0) = 0, F → 1, M(0) = 3π/16, M ~ 1/(5k), …) hold exactly.

    >>> law_from_free(("force", 1, 0, 1), ["0.5"]).num      # P(1) = Q(1) = 3/2: F → 1
    (3/2,)
    """
    name, n = spec[:2]
    fsyms, piv = end_conditions(spec)
    vals = dict(zip(fsyms, (sp.Rational(x) for x in free_str)))
    vals.update({pv: e.subs(vals) for pv, e in piv.items()})
    ps, qs = _symbols(n)
    return Law(name, "minimax", n, tuple(sp.expand(vals[x]) for x in ps),
               (sp.Integer(1),) + tuple(sp.expand(vals[x]) for x in qs), tuple(spec[2:]))


# ================================================================ generation ===================

# End conditions for the minimax fits, by increasing total contact c0 + c1: the unconstrained fit
# first, then more contact at the ends until the law keeps the physics (:func:`physical_checks`);
# among the valid fits with the least total contact the one with the smallest error is kept.
END_CONDITIONS = {"force": ((0, 1), (0, 2), (1, 1), (0, 3), (1, 2), (2, 1), (0, 4), (1, 3), (2, 2),
                            (1, 4), (2, 3)),
                  "moment": ((1, 1), (1, 2), (2, 1), (1, 3), (2, 2), (3, 1), (2, 3), (3, 2), (1, 4),
                             (3, 3), (2, 4))}


def fit_minimax(name: str, n: int, dps: int = 40, digits: int = 30):
    """((c0, c1), 30-digit free coefficients) of the minimax law of degree n that keeps the
    physics with the least contact at the ends, or None."""
    best = None
    for c0, c1 in END_CONDITIONS[name]:
        if best is not None and c0 + c1 > sum(best[1]):
            break
        spec = (name, n, c0, c1)
        try:
            if _n_free(spec) == 0:
                continue
            free, E, emax = remez(spec, dps=dps)
        except (ArithmeticError, ZeroDivisionError, ValueError) as exc:
            print(f"{spec}: no fit ({exc})", flush=True)
            continue
        strs = [mpmath.nstr(c, digits, min_fixed=1, max_fixed=0) for c in free]
        checks = physical_checks(law_from_free(spec, strs).expr(), name)
        print(f"{spec}: levelled E = {mpmath.nstr(E, 12)}, max |e| = {mpmath.nstr(emax, 12)}; "
              f"broken: {[c for c, ok in checks.items() if not ok]}", flush=True)
        if all(checks.values()) and (best is None or emax < best[0]):
            best = (emax, (c0, c1), strs)
    return None if best is None else best[1:]


def fit_all(max_degree: int = MAX_DEGREE, dps: int = 40) -> dict:
    """Everything :mod:`contensou_sym._ladder_data` holds, computed from scratch (minutes):
    the Padé splits with their exact coefficients, the Remez fits as 30-digit strings, and the
    certified max relative error of every law (:func:`pade.error_report`, findroot on e').

    >>> fit_all(0)                                            # no degree: nothing to fit
    {'PADE': {}, 'MINIMAX': {}, 'CERTIFIED': {}}
    >>> data = fit_all(1, dps=20)                  # doctest: +SKIP
    certified force pade[1/1]: -0.391400253934 at k = 0.905918500383
    ('force', 1, 0, 1): levelled E = 0.313363304733, max |e| = 0.313363304733; broken: []
    ...
    >>> data["CERTIFIED"]["force:pade:1"]          # doctest: +SKIP
    ('-0.39140025393449132058', '0.90591850038277097425')
    """
    pade_laws, minimax, certified = {}, {}, {}
    for name in QUANTITY_NAMES:
        for n in range(1, max_degree + 1):
            split = select_pade_split(name, n)
            if split is not None:
                law = derive_pade_rung(name, n, split)
                pade_laws[f"{name}:{n}"] = (split, tuple(str(c) for c in law.num), tuple(str(c) for c in law.den))
                certified[f"{name}:pade:{n}"] = _certify(law)
            fit = fit_minimax(name, n, dps)
            if fit is not None:
                law = law_from_free((name, n, *fit[0]), fit[1])
                minimax[f"{name}:{n}"] = (*fit, tuple(str(c) for c in law.num), tuple(str(c) for c in law.den))
                certified[f"{name}:minimax:{n}"] = _certify(law_from_free((name, n, *fit[0]), fit[1]))
    return {"PADE": pade_laws, "MINIMAX": minimax, "CERTIFIED": certified}


def _certify(law: Law, dps: int = 30) -> tuple[str, str]:
    """(signed max rel. error, k where it occurs) as 20-digit strings."""
    rep = error_report(law.expr(), law.quantity, "rel", n=1500, dps=dps)
    print(f"certified {law.quantity} {law.name}: {mpmath.nstr(rep.value, 12)} at k = {mpmath.nstr(rep.k, 12)}",
          flush=True)
    return mpmath.nstr(rep.value, 20), mpmath.nstr(rep.k, 20)
