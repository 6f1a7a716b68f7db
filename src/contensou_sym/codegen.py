"""Numeric code generated from the derivation: stable rewrites, error bounds, printers.

The closed forms of :mod:`contensou_sym.contact` are exact but not good float64 code: the k > 1
branch A(k)·asin(1/k) + B(k)·sqrt(k² − 1) cancels catastrophically for large k (F loses about
2·log10 k digits, M about 4·log10 k), ``asin(1/k)`` is ill-conditioned just above k = 1, and
``k**2`` overflows.  This module rewrites each branch into forms that are stable on their own
range, *checks every rewrite symbolically against the derived expression*, derives the series
truncation orders from a rigorous bound on the tail, and prints the result with SymPy's code
printers (the ``math`` printer for scalar kernels that numba compiles, the NumPy printer for
the array fallback) into ``numeric/_generated.py``.

Pieces of each quantity Q ∈ {F, M, M_h} (k = h/ε):

* ``k ≤ 1``: the polynomial branch, written as ``c · k^j · E(v)`` with E in Horner form in the
  variable v ∈ {k², 1 − k² = (1 − k)(1 + k)} whose Horner evaluation has the smallest
  condition number on [0, 1];
* ``1 < k ≤ k_c``: the closed form ``A(k)·θ* + B(k)·S`` with ``S = sqrt((k − 1)(k + 1))`` and
  ``θ* = 2 atan(1/(k + S))`` (= asin(1/k), but well conditioned at k → 1), evaluated in
  double-double.  ``k_c`` is the first root > 1 of A or B, so on this piece both terms are ≥ 0
  and nothing cancels;
* ``k > k_c``: the convergent series ``Q = k^p Σ c_n z^n`` in ``z = 1/k²`` (derived from the
  general terms of the series of asin and sqrt, checked coefficient by coefficient against
  ``sympy.series`` of the closed form), cut in segments of k; on each segment the order N is the
  least for which the tail bound ``|c_N| z^N / (1 − z)`` (valid because |c_{n+1}/c_n| ≤ 1 for
  n ≥ N, proved on the rational ratio) is below 2⁻⁵⁶ of a lower bound of |Σ c_n z^n|.

``regenerate(check)`` rewrites (or, with ``check``, compares) every registered target.
"""

from __future__ import annotations

import difflib
import re
import sys
from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache
from pathlib import Path
from typing import Callable

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.pycode import PythonCodePrinter

from . import contact, pade, uniform
from .calculus import DerivationError, is_zero
from .symbols import k

__all__ = [
    "TARGETS",
    "register",
    "regenerate",
    "inner_form",
    "near_form",
    "large_k_series",
    "series_segments",
    "tail_bound",
    "pieces",
    "build_friction_module",
]

PACKAGE_DIR = Path(__file__).resolve().parent
TAIL_TOL = sp.Rational(1, 2**56)  # series truncation: tail ≤ 2⁻⁵⁶ |value| (1/8 ulp)
# k at which the segments of the large-k series start (after k_c); beyond the last, one term.
# Where the series segments start (after k_c).  From the last start on, one truncation (the
# one its start needs) serves every larger k: that piece is evaluated together with the k ≤ 1
# piece without a branch for nearly all inputs, and extra terms cost less than a branch.
SEGMENT_KS = (2,)
# z = 1/k² is computed from min(k, Z_CLIP_K): k·k stays finite up to the largest float, and
# from Z_CLIP_K on the computed series is exactly 1 with the true z or the clipped one
# (far_clip_holds), so the clip changes no result; Z_CLIP_K² ≤ 2^1022 keeps z normal too.
Z_CLIP_K = 2**32

s = sp.Symbol("s", positive=True)  # 1/k
z = sp.Symbol("z", positive=True)  # 1/k²
n = sp.Symbol("n", integer=True, nonnegative=True)
x = sp.Symbol("x", nonnegative=True)  # k² (or 1 − k²): the Horner variable of a polynomial piece
S = sp.Symbol("S", nonnegative=True)  # sqrt((k − 1)(k + 1))
T = sp.Symbol("T", positive=True)  # θ* = 2 atan(1/(k + S))
km1 = sp.Symbol("km1", real=True)  # the variable named w below: (1 − k)(1 + k) or (k − 1)(k + 1)


class RewriteError(RuntimeError):
    """A stable rewrite failed its symbolic check against the derived expression."""


# ============================================================ polynomial pieces =================

@dataclass(frozen=True)
class PolyForm:
    """c · k^j · E(v) with E a polynomial with integer coefficients in the variable v(k)."""

    const: sp.Expr
    j: int
    var: str  # "k2" (v = k²), "w_in" (v = (1 − k)(1 + k)), "w_out" (v = (k − 1)(k + 1))
    coeffs: tuple[int, ...]  # E(v) = Σ coeffs[i] v^i
    cond: float  # max over the range of Σ|e_i| |v|^i, over max |E(v)|

    def expr(self) -> sp.Expr:
        """The form as a SymPy expression in k (for the symbolic check)."""
        v = VARIABLES[self.var]
        return self.const * k**self.j * sum(c * v**i for i, c in enumerate(self.coeffs))

    def horner(self, v: sp.Symbol) -> sp.Expr:
        """E in Horner form in the symbol ``v``."""
        return sp.horner(sum(c * v**i for i, c in enumerate(self.coeffs)), wrt=v)


VARIABLES = {"k2": k**2, "w_in": (1 - k) * (1 + k), "w_out": (k - 1) * (k + 1)}


def _poly_form(expr: sp.Expr, lo: sp.Expr, hi: sp.Expr, variables: tuple[str, ...]) -> PolyForm:
    """Write a Laurent polynomial c k^j E(k²) in the best-conditioned variable on [lo, hi]."""
    expr = sp.expand(expr)
    num, den = sp.fraction(sp.together(expr))
    j = -int(sp.degree(den, k)) if den.has(k) else 0
    if den.has(k) and sp.expand(den - sp.LC(sp.Poly(den, k)) * k ** (-j)) != 0:
        raise RewriteError(f"not a Laurent polynomial: {expr}")
    P = sp.Poly(sp.expand(expr * k ** (-j)), k)
    low = min(m[0] for m in P.monoms())
    j += low
    P = sp.Poly(sp.expand(expr * k ** (-j)), k)
    if any(m[0] % 2 for m in P.monoms()):
        raise RewriteError(f"{expr} is not k^j times a polynomial in k²")
    best = None
    flo, fhi = float(lo), float(hi)
    samples = [flo + (fhi - flo) * i / 64 for i in range(65)]
    for name in variables:
        v = VARIABLES[name]
        # E(k²) in terms of v: v = k² (+ shift) is linear in k²
        Ek2 = sp.Poly(P.as_expr().subs(k, sp.sqrt(x)), x).as_expr()
        shift = sp.expand(v).coeff(k, 0)  # v = sign·k² + shift
        sign = sp.expand(v).coeff(k, 2)
        Ev = sp.Poly(sp.expand(Ek2.subs(x, (x - shift) / sign)), x)
        lead = Ev.all_coeffs()[-1] if Ev.all_coeffs()[-1] != 0 else Ev.LC()
        ratios = [sp.nsimplify(c / lead) for c in reversed(Ev.all_coeffs())]
        if not all(r.is_Rational for r in ratios):
            raise RewriteError(f"coefficients of {expr} are not rational multiples of one constant")
        fr = [Fraction(int(r.p), int(r.q)) for r in ratios]
        den_l = 1
        for f_ in fr:
            den_l = den_l * f_.denominator // _gcd(den_l, f_.denominator)
        ints = [int(f_ * den_l) for f_ in fr]
        g = 0
        for c in ints:
            g = _gcd(g, abs(c))
        ints = [c // g for c in ints]
        const = sp.nsimplify(lead * g / den_l)
        # Σ|e_i||v|^i over max|E|: the Horner rounding error relative to the size of the term
        # (an E that vanishes at an end of the range, as A does at k_c, stays finite); floats
        # suffice for choosing, the rewrite itself is checked exactly below
        vf = sp.lambdify(k, v, "math")
        vals = [vf(kk) for kk in samples]
        absv = max(sum(abs(c) * abs(vv) ** i for i, c in enumerate(ints)) for vv in vals)
        top = max(abs(sum(c * vv**i for i, c in enumerate(ints))) for vv in vals)
        cond = float(absv / top)
        form = PolyForm(const, j, name, tuple(ints), cond)
        if not is_zero(form.expr() - expr):
            raise RewriteError(f"rewrite of {expr} in {name} is not equal to it")
        if best is None or form.cond < best.cond - 1e-12:
            best = form
    return best


def _gcd(a: int, b: int) -> int:
    while b:
        a, b = b, a % b
    return abs(a)


@lru_cache(maxsize=None)
def inner_form(name: str) -> PolyForm:
    """The k ≤ 1 branch of ``name`` as c · k^j · E(v), v ∈ {k², 1 − k²}, checked equal to it."""
    inner, _ = contact.branches(name)
    return _poly_form(inner, sp.Integer(0), sp.Integer(1), ("k2", "w_in"))


# ============================================================ near k = 1 (k > 1) ===============

@dataclass(frozen=True)
class NearForm:
    """A(k)·θ* + B(k)·S on (1, k_c], with A, B as PolyForms; both ≥ 0 there."""

    A: PolyForm
    B: PolyForm
    k_c: sp.Expr  # first root > 1 of A·B


def _split_out(name: str) -> tuple[sp.Expr, sp.Expr]:
    """(A, B) with the k > 1 branch = A(k)·asin(1/k) + B(k)·sqrt(k² − 1), A, B rational in k."""
    _, out = contact.branches(name)
    e = sp.expand(out)
    parts = sp.collect(e, [sp.asin(1 / k), sp.sqrt(k**2 - 1)], evaluate=False)
    A = parts.pop(sp.asin(1 / k), sp.Integer(0))
    B = parts.pop(sp.sqrt(k**2 - 1), sp.Integer(0))
    if parts or A.has(sp.asin) or B.has(sp.sqrt) or B.has(sp.asin) or A.has(sp.sqrt):
        raise RewriteError(f"k > 1 branch of {name} is not A asin(1/k) + B sqrt(k²−1): {out}")
    if not is_zero(A * sp.asin(1 / k) + B * sp.sqrt(k**2 - 1) - out):
        raise RewriteError(f"split of {name} does not add up")
    return sp.factor(A), sp.factor(B)


def theta_star_rewrite_holds() -> bool:
    """θ* = asin(1/k) = 2 atan(1/(k + sqrt((k−1)(k+1)))) for k > 1 (the half-angle form, whose
    argument lies in (0.27, 1) on (1, 2] and is computed without cancellation; libm's atan is
    also much faster than atan2): equal derivatives, and equal at k = 2."""
    lhs = 2 * sp.atan(1 / (k + sp.sqrt((k - 1) * (k + 1))))
    rhs = contact.theta_star()
    same_slope = is_zero(sp.diff(lhs, k) - sp.diff(rhs, k))
    return same_slope and is_zero(lhs.subs(k, 2) - rhs.subs(k, 2))


@lru_cache(maxsize=None)
def near_form(name: str) -> NearForm:
    """The k > 1 branch as A·θ* + B·S on (1, k_c], k_c the first root > 1 of A or B."""
    A, B = _split_out(name)
    roots = []
    for expr in (A, B):
        num = sp.numer(sp.together(expr))
        roots += [r for r in sp.real_roots(sp.Poly(num, k)) if r > 1]
    if not roots:
        raise RewriteError(f"{name}: A and B never change sign for k > 1")
    k_c = sp.nsimplify(sp.simplify(min(roots)))
    mid = (1 + k_c) / 2
    if not (A.subs(k, mid) > 0 and B.subs(k, mid) > 0):
        raise RewriteError(f"{name}: A, B are not both positive on (1, k_c)")
    variables = ("k2", "w_out")
    return NearForm(_poly_form(A, sp.Integer(1), k_c, variables),
                    _poly_form(B, sp.Integer(1), k_c, variables), k_c)


# ============================================================ large k: series in z = 1/k² ======

@dataclass(frozen=True)
class Series:
    """Q(k) = k^p Σ_{n≥0} c_n z^n, z = 1/k², with the general term and the proved ratio bound."""

    p: int
    term: sp.Expr  # c_n as an expression in n (valid for n ≥ n_valid)
    n_valid: int
    head: tuple[sp.Rational, ...]  # c_0 .. c_{n_valid + 11} from sympy.series (exact)
    ratio: sp.Expr  # c_{n+1}/c_n, rational in n
    n_mono: int  # |ratio(n)| ≤ 1 for every n ≥ n_mono

    def coeff(self, m: int) -> sp.Rational:
        """c_m: from the checked head, then by the recurrence c_(m+1) = ratio(m) c_m."""
        return _coeffs(self, m + 1)[m]


@lru_cache(maxsize=None)
def _coeffs(ser: "Series", count: int) -> tuple[sp.Rational, ...]:
    out = list(ser.head[:count])
    while len(out) < count:
        m = len(out) - 1
        out.append(sp.Rational(ser.ratio.subs(n, m)) * out[m])
    return tuple(out)


@lru_cache(maxsize=None)
def _fps(func: sp.Expr) -> tuple[sp.Symbol, sp.Expr]:
    ser = sp.fps(func, s)
    (var,) = ser.ak.variables
    return var, ser.ak.formula


def _fps_term(func: sp.Expr, index: sp.Expr) -> sp.Expr:
    """Coefficient of s**index in the formal power series of func(s) (sympy.fps), index symbolic."""
    var, formula = _fps(func)
    return sp.piecewise_fold(formula.subs(var, index))


@lru_cache(maxsize=None)
def _taylor(func: sp.Expr, order: int) -> sp.Poly:
    """sympy.series of func(s) to O(s**order), as a polynomial."""
    return sp.Poly(sp.series(func, s, 0, order).removeO(), s)


def _laurent_terms(expr: sp.Expr) -> list[tuple[sp.Rational, int]]:
    out = []
    for t in sp.Add.make_args(sp.expand(expr)):
        c, pw = t.as_coeff_exponent(s)
        if c.has(s) or not pw.is_Integer:
            raise RewriteError(f"not a Laurent monomial in s: {t}")
        out.append((c, int(pw)))
    return out


def _positive_for(poly_expr: sp.Expr, n0: int) -> bool:
    """Sufficient test that a rational function of n is > 0 for all n ≥ n0: after n = n0 + m,
    numerator and denominator are polynomials in m whose coefficients all have one sign."""
    m = sp.Symbol("m", nonnegative=True)
    num, den = sp.fraction(sp.together(poly_expr))
    ok = []
    for part in (num, den):
        cs = sp.Poly(sp.expand(part.subs(n, n0 + m)), m).all_coeffs()
        cs = [c for c in cs if c != 0]
        if all(c > 0 for c in cs):
            ok.append(1)
        elif all(c < 0 for c in cs):
            ok.append(-1)
        else:
            return False
    return ok[0] * ok[1] > 0


@lru_cache(maxsize=None)
def large_k_series(name: str) -> Series:
    """The k > 1 branch of ``name`` as k^p Σ c_n (1/k²)^n, with a proved bound on the ratio.

    With k = 1/s the branch is Σ a_i s^{α_i} asin(s) + Σ b_j s^{β_j} sqrt(1 − s²) (α, β integers);
    the coefficient of s^m is Σ a_i [s^{m−α_i}] asin + Σ b_j [s^{m−β_j}] sqrt(1 − s²), with the
    general terms of asin and sqrt from ``sympy.fps``.  Checked against ``sympy.series`` of the
    closed form for the first 16 coefficients past the point where the general term applies.
    """
    A, B = _split_out(name)
    e_s = sp.expand(A.subs(k, 1 / s) * sp.asin(s) + B.subs(k, 1 / s) * sp.sqrt(1 - s**2) / s)
    if not is_zero(e_s.subs(s, 1 / k) - contact.branches(name)[1]):
        raise RewriteError(f"{name}: the form in s = 1/k is not the k > 1 branch")
    a_terms = _laurent_terms(A.subs(k, 1 / s))
    b_terms = [(c, pw - 1) for c, pw in _laurent_terms(B.subs(k, 1 / s))]
    low = min(pw for _, pw in a_terms + b_terms)
    order = 2 * 14 + 8  # enough for the 12 checked coefficients past n_valid
    # the series of the closed form, term by term: Σ a_i s^α_i series(asin) + Σ b_j s^β_j series(sqrt)
    ser = sp.Integer(0)
    for terms, func in ((a_terms, sp.asin(s)), (b_terms, sp.sqrt(1 - s**2))):
        base = _taylor(func, order - low + 1).as_expr()
        ser += sum(c * s**pw for c, pw in terms) * base
    ser = sp.expand(ser)
    ser = sum(t_ for t_ in sp.Add.make_args(ser) if t_.as_coeff_exponent(s)[1] <= order)
    lead_pow = min(t.as_coeff_exponent(s)[1] for t in sp.Add.make_args(ser))
    p = -int(lead_pow)  # Q ~ c_0 k^p
    # coefficient of z^n is that of s^(2n − p)
    m_of_n = 2 * n - p
    term = sp.Integer(0)
    for c, pw in a_terms:
        term += c * _fps_term(sp.asin(s), m_of_n - pw)
    for c, pw in b_terms:
        term += c * _fps_term(sp.sqrt(1 - s**2), m_of_n - pw)
    n_valid = max(0, max((pw + p + 1) // 2 + 1 for _, pw in a_terms + b_terms))
    poly = sp.Poly(sp.expand(ser * s**p), s)
    head = []
    n_head = n_valid + 12
    for i in range(n_head):
        head.append(sp.Rational(poly.coeff_monomial(s ** (2 * i))))
        if poly.coeff_monomial(s ** (2 * i + 1)) != 0:
            raise RewriteError(f"{name}: odd power in the series in 1/k")
    if 2 * n_head - p > order - low:
        raise RewriteError("series order too low for the coefficient check")
    t0 = (sp.RisingFactorial(sp.Rational(1, 2), n) / sp.factorial(n))
    rational = sp.factor(sp.simplify(sp.expand_func((term / t0).rewrite(sp.gamma))))
    if rational.has(sp.gamma, sp.factorial, sp.RisingFactorial):
        raise RewriteError(f"{name}: c_n / ((1/2)_n / n!) is not rational in n: {rational}")
    ratio = sp.factor(sp.cancel((n + sp.Rational(1, 2)) / (n + 1) * rational.subs(n, n + 1) / rational))
    for i in range(n_valid, n_head):
        if sp.nsimplify(sp.expand_func(term.subs(n, i))) != head[i]:
            raise RewriteError(f"{name}: general term disagrees with sympy.series at n = {i}")
        if i > n_valid and ratio.subs(n, i - 1) * head[i - 1] != head[i]:
            raise RewriteError(f"{name}: the ratio recurrence disagrees with sympy.series at n = {i}")
    for n_mono in range(n_valid, 60):
        if _positive_for(1 - ratio, n_mono) and _positive_for(1 + ratio, n_mono):
            break
    else:
        raise RewriteError(f"{name}: could not prove |c_(n+1)/c_n| ≤ 1")
    return Series(p, term, n_valid, tuple(head), ratio, n_mono)


def near_end(name: str) -> sp.Expr:
    """End of the closed-form piece: k_c, or the first series start if that comes first (the
    closed form is cancellation-free up to k_c, but the series from 2 on is cheaper)."""
    k_c = near_form(name).k_c
    return min(k_c, sp.Integer(SEGMENT_KS[0]), key=lambda v: float(sp.N(v)))


def tail_bound(name: str, N: int, zmax: Fraction) -> Fraction:
    """Bound on Σ_{n≥N} |c_n| z^n for 0 ≤ z ≤ zmax: |c_N| zmax^N / (1 − zmax), valid for N ≥ n_mono."""
    ser = large_k_series(name)
    if N < ser.n_mono:
        raise ValueError(f"N = {N} is below n_mono = {ser.n_mono}, where the ratio bound starts")
    zmax = Fraction(zmax) if not isinstance(zmax, sp.Basic) else _frac(sp.Rational(zmax))
    return abs(_frac(ser.coeff(N))) * zmax**N / (1 - zmax)


@lru_cache(maxsize=None)
def series_segments(name: str) -> tuple[tuple[sp.Expr, int], ...]:
    """((k_lo, N), ...): on k ≥ k_lo (up to the next k_lo) the series is cut after N terms.

    N is the least order ≥ n_mono with tail_bound ≤ 2⁻⁵⁶ · (|c_0| − Σ_{1≤n<N} |c_n| z^n − tail),
    a lower bound of |Σ c_n z^n| on the segment, so the truncation costs ≤ 1/8 ulp.
    """
    ser = large_k_series(name)
    k_c = near_end(name)
    starts = [k_c] + [sp.Integer(v) for v in SEGMENT_KS if v > k_c]
    out = []
    tol = Fraction(int(TAIL_TOL.p), int(TAIL_TOL.q))
    for k_lo in starts:
        zmax = _zmax(k_lo)
        for N in range(max(1, ser.n_mono), 400):
            tail = Fraction(tail_bound(name, N, zmax))
            c = [abs(_frac(ser.coeff(i))) for i in range(N)]
            lower = c[0] - sum(c[i] * zmax**i for i in range(1, N)) - tail
            if lower > 0 and tail <= tol * lower:
                break
        else:
            raise RewriteError(f"{name}: no order reaches the tolerance at k = {k_lo}")
        out.append((k_lo, N))
    # merge consecutive segments with the same order
    merged: list[tuple[sp.Expr, int]] = []
    for k_lo, N in out:
        if merged and merged[-1][1] == N:
            continue
        merged.append((k_lo, N))
    return tuple(merged)


def _frac(r: sp.Rational) -> Fraction:
    return Fraction(int(r.p), int(r.q))


def _zmax(k_lo: sp.Expr) -> Fraction:
    """A rational upper bound of 1/k_lo² (exact when k_lo² is rational)."""
    k2 = sp.nsimplify(k_lo**2)
    if k2.is_Rational:
        return 1 / _frac(k2)
    lower_k2 = Fraction(sp.floor(k2 * 10**30)) / 10**30
    return 1 / lower_k2


def series_form(name: str, N: int, coeffs: tuple[Fraction, ...] | None = None) -> sp.Expr:
    """k^p c_0 (1 + z R(z)) with R in Horner form, as an expression in k and z (floats later);
    R is the Taylor polynomial of N terms, or the polynomial with monomial ``coeffs``."""
    ser = large_k_series(name)
    c0 = ser.coeff(0)
    if coeffs is None:
        rest = sum(ser.coeff(i) / c0 * z ** (i - 1) for i in range(1, N))
    else:
        rest = sum(sp.Rational(a.numerator, a.denominator) * z**i for i, a in enumerate(coeffs))
        N = len(coeffs) + 1
    poly = 1 + z * sp.horner(rest, wrt=z) if N > 1 else sp.Integer(1)
    inv = 1 / c0
    if ser.p <= 0 and inv.is_Integer:
        # divide by the exact integer 1/c_0, then by k (−p times): one rounding fewer than
        # c_0 · … / k, and no overflow of (1/c_0)·k near the largest float (M = 1/(5k) > 0 there)
        out = poly if inv == 1 else sp.Mul(poly, sp.Pow(sp.UnevaluatedExpr(inv), -1), evaluate=False)
        for _ in range(-ser.p):
            out = sp.Mul(out, sp.Pow(sp.UnevaluatedExpr(k), -1), evaluate=False)
        return out
    return sp.Mul(c0 * k**ser.p, poly, evaluate=False)


def _sum_lower_bound(name: str, zmax: Fraction, terms: int = 400) -> Fraction:
    """A lower bound of |Σ c_n z^n| on 0 ≤ z ≤ zmax: |c_0| when every c_n has c_0's sign (the
    sum only grows), else |c_0| − Σ_{n≥1} |c_n| zmax^n (with the tail bound beyond ``terms``)."""
    ser = large_k_series(name)
    c = [_frac(ser.coeff(i)) for i in range(terms)]
    if all(ci * c[0] >= 0 for ci in c[ser.n_mono:]) and all(ci * c[0] >= 0 for ci in c):
        # the signs beyond ``terms`` follow from the ratio: positive for n ≥ n_mono
        if _positive_for(ser.ratio, ser.n_mono):
            return abs(c[0])
    low = abs(c[0]) - sum(abs(ci) * zmax**i for i, ci in enumerate(c) if i) - Fraction(tail_bound(name, terms, zmax))
    if low <= 0:
        raise RewriteError(f"{name}: no positive lower bound of the series at z = {zmax}")
    return low


def _cheb_monomials(n: int) -> list[list[Fraction]]:
    """Monomial coefficients of T_0 .. T_n (T_{j+1} = 2t T_j − T_{j−1})."""
    T = [[Fraction(1)], [Fraction(0), Fraction(1)]]
    while len(T) <= n:
        a, b = T[-1], T[-2]
        nxt = [Fraction(0)] + [2 * c for c in a]
        for i, c in enumerate(b):
            nxt[i] -= c
        T.append(nxt)
    return T[: n + 1]


def _binom(n: int, j: int) -> int:
    from math import comb

    return comb(n, j)


@lru_cache(maxsize=None)
def economized(name: str, k_lo: sp.Expr, k_hi: sp.Expr) -> tuple[tuple[Fraction, ...], Fraction, int]:
    """R(z) = (Σ c_n z^n / c_0 − 1)/z on z ∈ [1/k_hi², 1/k_lo²] by a polynomial of low degree:
    the Taylor series cut where its tail is ≤ 2⁻⁶⁰ of the value, rewritten exactly in Chebyshev
    polynomials of the interval, the highest of which are dropped while the tail plus the sum
    of the dropped |coefficients| (|T_j| ≤ 1 there) stays ≤ 2⁻⁵⁶ of a lower bound of the sum
    (Lanczos economization).  Returns (monomial coefficients in z, error bound, Taylor order)."""
    ser = large_k_series(name)
    zb = _zmax(k_lo)
    za = Fraction(0) if k_hi == sp.oo else 1 / Fraction(sp.ceiling(sp.N(k_hi**2, 40) * 10**30), 10**30)
    c = [_frac(ser.coeff(i)) for i in range(400)]
    lower = _sum_lower_bound(name, zb)
    for NT in range(max(2, ser.n_mono), 400):
        tail = Fraction(tail_bound(name, NT, zb))
        if tail <= Fraction(1, 2**60) * lower:
            break
    r = [c[i + 1] / c[0] for i in range(NT - 1)]  # R(z) = Σ r_i z^i
    m, h = (za + zb) / 2, (zb - za) / 2
    deg = len(r) - 1
    q = [sum(r[i] * _binom(i, j) * m ** (i - j) * h**j for i in range(j, deg + 1)) for j in range(deg + 1)]
    Tm = _cheb_monomials(deg)
    b = [Fraction(0)] * (deg + 1)
    # monomials → Chebyshev: t^j = 2^(1−j) Σ_i binom(j, i) T_(j−2i), the T_0 term halved
    for j, qj in enumerate(q):
        for i in range(j // 2 + 1):
            w = Fraction(_binom(j, i), 2 ** (j - 1)) if j else Fraction(1)
            if j and 2 * i == j:
                w /= 2
            b[j - 2 * i] += qj * w
    budget = (Fraction(1, 2**56) * lower - tail) / (abs(c[0]) * zb)  # on Σ|dropped b_j|
    dropped = Fraction(0)
    top = deg
    while top > 0 and dropped + abs(b[top]) <= budget:
        dropped += abs(b[top])
        top -= 1
    # back to monomials in t, then in z: t = (z − m)/h
    mono_t = [Fraction(0)] * (top + 1)
    for j in range(top + 1):
        for i, cc in enumerate(Tm[j]):
            mono_t[i] += b[j] * cc
    mono_z = [Fraction(0)] * (top + 1)
    for i, a in enumerate(mono_t):  # a ((z − m)/h)^i
        for j in range(i + 1):
            mono_z[j] += a * _binom(i, j) * (-m) ** (i - j) / h**i
    err = abs(c[0]) * zb * dropped + tail
    return tuple(mono_z), err, NT


def far_clip_holds(name: str) -> bool:
    """The far piece's computed series 1 + z·R(z) (Horner) is exactly 1.0 for every
    0 ≤ z ≤ 1/Z_CLIP_K², so evaluating z from min(k, Z_CLIP_K) changes no result for k ≥ Z_CLIP_K.

    Proof: |fl(z·R)| ≤ z Σ|a_i| z^i (1 + 2⁻⁴⁰) (Horner's roundings: fewer than 2⁹ of them), which
    is increasing in z; if it is < 2⁻⁵⁴ at z = 1/Z_CLIP_K², then fl(1 + fl(z·R)) = 1 (a sum within
    half an ulp of 1 below it, and less than half an ulp above it, rounds to 1).  The last piece
    must start below Z_CLIP_K, so that the clip touches no other piece."""
    segs = series_segments(name)
    k_lo = segs[-1][0]
    if not float(sp.N(k_lo)) < Z_CLIP_K:
        return False
    coeffs, _, _ = economized(name, k_lo, sp.oo)
    zc = Fraction(1, Z_CLIP_K**2)
    bound = zc * sum(abs(a) * zc**i for i, a in enumerate(coeffs)) * (1 + Fraction(1, 2**40))
    return bound < Fraction(1, 2**54)


def series_rewrite_holds(name: str, N: int = 12) -> bool:
    """The truncated series equals the closed form to O(z^N): exact coefficient identity."""
    _, out = contact.branches(name)
    ser = large_k_series(name)
    e_s = out.subs(k, 1 / s)
    e_s = e_s.subs(sp.sqrt(-1 + s**-2), sp.sqrt(1 - s**2) / s)
    exact = sp.series(e_s * s**ser.p, s, 0, 2 * N).removeO()
    trunc = sum(ser.coeff(i) * s ** (2 * i) for i in range(N))
    return sp.expand(exact - trunc) == 0


TARGET_ULP = 3.0


def plain_error_bound(form: PolyForm) -> float:
    """First-order a-priori bound, in ulps at the least favourable ulp granularity, of
    evaluating c·k^j·E(v) plainly: 1 (rounding of c) + 1 (the product) + 2κ_v (v = k² or
    1 − k² carries ≤ 2 roundings, κ_v = max |v E'(v)/E(v)|) + Σ 2i|e_i||v|^i/|E(v)| (Horner),
    maximised over v on a fine grid of [0, 1].  Above TARGET_ULP the piece is compensated."""
    E = sum(c * x**i for i, c in enumerate(form.coeffs))
    Ef, dEf = sp.lambdify(x, E, "math"), sp.lambdify(x, sp.diff(E, x), "math")
    vs = [i / 400 for i in range(401)]
    kappa = max(abs(v * dEf(v) / Ef(v)) for v in vs)
    horner = max(sum(2 * i * abs(c) * v**i for i, c in enumerate(form.coeffs)) / abs(Ef(v)) for v in vs)
    return 2 + 2 * kappa + horner


def compensated_rewrite_holds(name: str) -> bool:
    """The compensated k ≤ 1 code is the checked PolyForm up to terms below 2⁻¹⁰⁰:
    E(vh) + E'(vh)·vl differs from E(vh + vl) only by terms of degree ≥ 2 in vl (exact
    polynomial identity), and the split constant c_hi + c_lo is within 2⁻¹⁰⁰|c| of c."""
    form = inner_form(name)
    vh, vl = sp.symbols("vh vl")
    E = sum(c * x**i for i, c in enumerate(form.coeffs))
    first_order = E.subs(x, vh) + sp.diff(E, x).subs(x, vh) * vl
    rest = sp.Poly(sp.expand(E.subs(x, vh + vl) - first_order), vl)
    taylor_ok = rest.is_zero or min(m[0] for m in rest.monoms()) >= 2
    c_hi = sp.Rational(float(sp.N(form.const, 40)))
    c_lo = sp.Rational(float(sp.N(form.const - c_hi, 40)))
    close = abs(sp.N(c_hi + c_lo - form.const, 60)) < sp.N(abs(form.const), 60) * sp.Rational(1, 2**100)
    return bool(taylor_ok and close and is_zero(form.expr() - contact.branches(name)[0]))


# ============================================================ pieces and code ===================

@dataclass(frozen=True)
class Piece:
    """One piece of the evaluation: k in (lo, hi]; ``expr`` uses k and the symbols S, T, z."""

    hi: sp.Expr
    expr: sp.Expr
    note: str


def _poly_code(form: PolyForm) -> sp.Expr:
    v = {"k2": sp.Symbol("k2"), "w_in": sp.Symbol("w_in"), "w_out": sp.Symbol("w_out")}[form.var]
    # the constant multiplies last, so that a subnormal k is not flushed by c·k first
    return sp.Mul(form.const, sp.UnevaluatedExpr(k**form.j * form.horner(v)), evaluate=False)


@lru_cache(maxsize=None)
def pieces(name: str) -> tuple[Piece, ...]:
    """The pieces of ``name``: k ≤ 1, (1, k_c], then the series segments, the last up to ∞."""
    inner = inner_form(name)
    near = near_form(name)
    bound = plain_error_bound(inner)
    compensate = bound > TARGET_ULP
    out = [Piece(sp.Integer(1), _compensated_poly_code(inner) if compensate else _poly_code(inner),
                 f"k <= 1: {inner.var} Horner form, condition number {inner.cond:.3g}; "
                 f"plain error bound {bound:.2f} ulp" + (", so compensated" if compensate else "")),
           Piece(near_end(name), DoubleDouble(_poly_code(near.A) * T + _poly_code(near.B) * S),
                 f"1 < k <= {near_end(name)} (k_c = {near.k_c}): A(k) theta* + B(k) S, A, B >= 0, "
                 "in double-double")]
    segs = series_segments(name)
    if not far_clip_holds(name):
        raise RewriteError(f"{name}: the series is not exactly 1 in float64 beyond Z_CLIP_K = {Z_CLIP_K}")
    for i, (k_lo, N) in enumerate(segs):
        hi = segs[i + 1][0] if i + 1 < len(segs) else sp.oo
        coeffs, err, NT = economized(name, k_lo, hi)
        out.append(Piece(hi, series_form(name, N, coeffs),
                         f"k > {k_lo}: the series in z = 1/k^2 to {NT} terms (tail bound), "
                         f"economized to degree {len(coeffs)} in z; error <= {float(err):.3g}"))
    return tuple(out)


def _is_exact(c: sp.Expr) -> bool:
    """A rational that float64 holds exactly (small dyadic)."""
    return c.is_Rational and abs(c.p) < 2**53 and (c.q & (c.q - 1)) == 0


def _const(c: sp.Expr) -> sp.Expr:
    if _is_exact(c):
        return c if c.is_Integer else sp.Float(float(c), 17)
    return sp.Float(float(sp.N(c, 40)), 17)



def _integer_division(a: sp.Expr) -> bool:
    """Is ``a`` the factor 1/n of an exact division by an integer n (series_form's 1/c_0)?"""
    return (isinstance(a, sp.Pow) and a.exp == -1 and isinstance(a.base, sp.UnevaluatedExpr)
            and a.base.args[0].is_Integer)

def _floatify(expr: sp.Expr) -> sp.Expr:
    """Replace each constant factor/term by the float64 nearest to its exact value (integers
    and small dyadic rationals are kept exact; exponents are left alone)."""
    if expr.is_number:
        return _const(expr)
    if isinstance(expr, (sp.Add, sp.Mul)):
        # a division by an exact integer, Pow(UnevaluatedExpr(n), -1), is kept as it is
        keep = [a for a in expr.args if _integer_division(a)]
        consts = [a for a in expr.args if a.is_number and not _integer_division(a)]
        others = [_floatify(a) for a in expr.args if not a.is_number] + keep
        if consts:
            c = expr.func(*consts)
            if not (isinstance(expr, sp.Mul) and c == 1) and not (isinstance(expr, sp.Add) and c == 0):
                others.insert(0, _const(c))
        return expr.func(*others, evaluate=False)
    if isinstance(expr, sp.Pow):
        return sp.Pow(_floatify(expr.base), expr.exp, evaluate=False)
    if expr.args:
        return expr.func(*[_floatify(a) for a in expr.args])
    return expr


class _ExactFloats:
    """Printer mixin: floats printed to round-trip exactly, small powers as products."""

    def _print_Float(self, expr):  # noqa: N802 - SymPy printer protocol
        return repr(float(expr))

    def _print_Pow(self, expr, rational=False):  # noqa: N802
        if expr.exp == 1:
            return self.parenthesize(expr.base, 100)
        if expr.exp.is_Integer and 1 < expr.exp <= 4:
            b = self.parenthesize(expr.base, 100)
            return "(" + "*".join([b] * int(expr.exp)) + ")"
        if expr.exp.is_Integer and -4 <= expr.exp < 0:
            return "(1.0/" + self._print_Pow(sp.Pow(expr.base, -expr.exp, evaluate=False)) + ")"
        return super()._print_Pow(expr, rational=rational)


    def _print_Mul(self, expr):  # noqa: N802
        # poly · UnevaluatedExpr(d)^-1 is printed as one division: (poly)/(d)
        dens = [a for a in expr.args if isinstance(a, sp.Pow) and a.exp == -1
                and isinstance(a.base, sp.UnevaluatedExpr)]
        if len(dens) == 1:
            num = sp.Mul(*[a for a in expr.args if a is not dens[0]], evaluate=False)
            return f"({self._print(num)})/({self._print(dens[0].base.args[0])})"
        return super()._print_Mul(expr)


    _eft_prefix = ""
    _min = "min"

    def _print_ClipAbove(self, expr):  # noqa: N802
        a, b = (self._print(x) for x in expr.args)
        return f"{self._min}({a}, {b})"

    def _print_ProductError(self, expr):  # noqa: N802
        a, b = (self._print(x) for x in expr.args)
        return f"{self._eft_prefix}_tp_lo({a}, {b})"

    def _print_SumError(self, expr):  # noqa: N802
        a, b = (self._print(x) for x in expr.args)
        return f"{self._eft_prefix}_ts_lo({a}, {b})"


class _ScalarPrinter(_ExactFloats, PythonCodePrinter):
    """lambdify's ``math``-module printer (scalar code that numba compiles)."""


class _ArrayPrinter(_ExactFloats, NumPyPrinter):
    """lambdify's NumPy printer: the same expression trees on arrays.  atan is the libm one
    applied elementwise (NumPy's SIMD arctan can differ from libm, which numba calls, by 1 ulp)."""

    _eft_prefix = "_np"
    _min = "numpy.minimum"

    def _print_atan(self, expr):  # noqa: N802
        return f"_libm_atan({self._print(expr.args[0])})"


def _common(names: tuple[str, ...]) -> list[tuple[str, sp.Expr]]:
    """Definitions of the helper variables the pieces use, in dependency order."""
    return [
        ("k2", k * k),
        ("w_in", (1 - k) * (1 + k)),
        ("w_out", (k - 1) * (k + 1)),
        ("S", sp.sqrt(sp.Symbol("w_out"))),
        ("T", 2 * sp.atan(1 / (k + S))),
        # z = 1/k² from k clipped at Z_CLIP_K: k·k never overflows, and the computed series is
        # exactly 1 + 0 there either way (far_clip_holds), so the clip changes no result
        ("kz", ClipAbove(k, sp.Float(float(Z_CLIP_K)))),
        ("z", 1 / (sp.Symbol("kz") * sp.Symbol("kz"))),
        # k² = ph + pl and 1 − k² = wh + wl exactly (error-free transformations)
        ("ph", k * k),
        ("pl", ProductError(k, k)),
        ("wh", 1 - sp.Symbol("ph")),
        ("wl", sp.Add(SumError(1, -sp.Symbol("ph")), -sp.Symbol("pl"), evaluate=False)),
    ]


class ClipAbove(sp.Function):
    """min(a, b): printed as ``min`` (scalar code) or ``numpy.minimum`` (array code)."""


class ProductError(sp.Function):
    """a·b − fl(a·b), exact (Dekker): printed as a call of ``_tp_lo``."""


class SumError(sp.Function):
    """a + b − fl(a + b), exact (Knuth): printed as a call of ``_ts_lo``."""


def _compensated_poly_code(form: PolyForm) -> sp.Expr:
    """c · k^j · E(v) with the rounding of v and of the constant compensated:

        v = vh + vl exactly, E(v) = E(vh) + E'(vh) vl + O(vl²)   (|vl| ≤ 2⁻⁵³|v|, so the
        neglected term is below 2⁻¹⁰⁰ relative), and c·P = c_hi P + (err(c_hi·P) + c_lo P)
        with c = c_hi + c_lo to 106 bits; what is left is E's Horner rounding and the last one.
    """
    vh, vl = {"k2": (sp.Symbol("ph"), sp.Symbol("pl")), "w_in": (sp.Symbol("wh"), sp.Symbol("wl"))}[form.var]
    E = sum(c * x**i for i, c in enumerate(form.coeffs))
    Eh = sp.horner(E, wrt=x).subs(x, vh)
    dE = sp.horner(sp.diff(E, x), wrt=x).subs(x, vh) if sp.diff(E, x).free_symbols else sp.diff(E, x)
    P = sp.Add(sp.UnevaluatedExpr(Eh), sp.Mul(dE, vl), evaluate=False)
    if form.j:
        P = sp.Mul(k**form.j, sp.UnevaluatedExpr(P), evaluate=False)
    c_hi = sp.Float(float(sp.N(form.const, 40)), 17)
    c_lo = sp.Float(float(sp.N(form.const - sp.Rational(float(c_hi)), 40)), 17)
    Pu = sp.UnevaluatedExpr(P)
    return sp.Add(sp.Mul(c_hi, Pu, evaluate=False),
                  sp.UnevaluatedExpr(sp.Add(ProductError(c_hi, Pu), sp.Mul(c_lo, Pu, evaluate=False),
                                            evaluate=False)), evaluate=False)


class DoubleDouble(sp.Function):
    """Marker: evaluate the wrapped expression in double-double arithmetic (error-free
    transformations), so that its only rounding errors are libm atan's and the final one."""


_DD_PRIMS = {sp.Add: "_dd_add", sp.Mul: "_dd_mul"}


def _dd_lines(exprs: list[sp.Expr], indent: str, array: bool = False, tag: str = "d") -> tuple[list[str], list[str]]:
    """Code evaluating ``exprs`` (in k and the helpers S, T, w_out, k2) in double-double, sharing
    common subexpressions (S and θ* for F and M together); returns (lines, names of the hi
    parts of the results)."""
    lines: list[str] = []
    memo: dict = {}
    counter = [0]
    pre = "_np" if array else ""
    atan = "_libm_atan" if array else "math.atan"
    defs = dict(_common(()))

    def new() -> str:
        counter[0] += 1
        return f"{tag}{counter[0]}"

    def emit(e: sp.Expr) -> str:
        if e in memo:
            return memo[e]
        if isinstance(e, sp.UnevaluatedExpr):
            name = emit(e.args[0])
        elif e == k:
            name = new()
            lines.append(f"{indent}{name}h, {name}l = k, 0.0")
        elif e.is_number:
            hi = float(sp.N(e, 40))
            lo = float(sp.N(e - sp.Rational(hi), 40))
            name = new()
            lines.append(f"{indent}{name}h, {name}l = {hi!r}, {lo!r}")
        elif e == T:
            # θ* = 2 atan(u), u = 1/(k + S) (half-angle; see theta_star_rewrite_holds): u in
            # double-double, hi from libm atan, lo from d(2 atan u)/du = 2/(1 + u²) times u's low part
            kk, ss = emit(k), emit(S)
            den, u, name = new(), new(), new()
            lines.append(f"{indent}{den}h, {den}l = {pre}_dd_add({kk}h, {kk}l, {ss}h, {ss}l)")
            lines.append(f"{indent}{u}h, {u}l = {pre}_dd_div(1.0, 0.0, {den}h, {den}l)")
            lines.append(f"{indent}{name}h = 2.0*{atan}({u}h)")
            lines.append(f"{indent}{name}l = 2.0*{u}l/(1.0 + {u}h*{u}h)")
        elif e == S:
            w = emit(sp.Symbol("w_out"))
            name = new()
            lines.append(f"{indent}{name}h, {name}l = {pre}_dd_sqrt({w}h, {w}l)")
        elif isinstance(e, sp.Symbol) and e.name in defs:
            name = emit(defs[e.name])
        elif isinstance(e, (sp.Add, sp.Mul)):
            args = list(e.args)
            if isinstance(e, sp.Mul):
                dens = [a.base for a in args if isinstance(a, sp.Pow) and a.exp == -1]
                args = [a for a in args if not (isinstance(a, sp.Pow) and a.exp == -1)]
            else:
                dens = []
            name = emit(args[0])
            for a in args[1:]:
                b = emit(a)
                nn_ = new()
                lines.append(f"{indent}{nn_}h, {nn_}l = {pre}{_DD_PRIMS[type(e)]}({name}h, {name}l, {b}h, {b}l)")
                name = nn_
            for d in dens:
                b = emit(d)
                nn_ = new()
                lines.append(f"{indent}{nn_}h, {nn_}l = {pre}_dd_div({name}h, {name}l, {b}h, {b}l)")
                name = nn_
        elif isinstance(e, sp.Pow) and e.exp.is_Integer and e.exp > 0:
            base = emit(e.base)
            name = base
            for _ in range(int(e.exp) - 1):
                nn_ = new()
                lines.append(f"{indent}{nn_}h, {nn_}l = {pre}_dd_mul({name}h, {name}l, {base}h, {base}l)")
                name = nn_
        elif isinstance(e, sp.Pow) and e.exp == -1:
            return emit(sp.Mul(1, e, evaluate=False))
        else:
            raise RewriteError(f"no double-double rule for {e!r}")
        memo[e] = name
        return name

    return lines, [f"{emit(e)}h" for e in exprs]


def _body(exprs: list[sp.Expr], printer, indent: str) -> list[str]:
    """Lines computing the helper variables the expressions need, then ``return``."""
    dd_lines: list[str] = []
    plain = []
    dds = [e.args[0] for e in exprs if isinstance(e, DoubleDouble)]
    if dds:
        dd_lines, names = _dd_lines(dds, indent, array=isinstance(printer, _ArrayPrinter))
        names = iter(names)
    for e in exprs:
        plain.append(sp.Symbol(next(names)) if isinstance(e, DoubleDouble) else e)
    exprs = plain
    defs = _common(())
    needed: set[str] = set()
    frontier = set().union(*[{str(v) for v in e.free_symbols} for e in exprs])
    while frontier:
        needed |= frontier
        new = set()
        for nm, d in defs:
            if nm in frontier:
                new |= {str(v) for v in d.free_symbols}
        frontier = new - needed
    lines = list(dd_lines)
    for nm, d in defs:
        if nm in needed:
            lines.append(f"{indent}{nm} = {printer.doprint(_floatify(d))}")
    rets = ", ".join(printer.doprint(_floatify(e)) for e in exprs)
    lines.append(f"{indent}return {rets}")
    return lines


def _bounds(pcs: tuple[Piece, ...]) -> list[float]:
    return [float(sp.N(p.hi, 30)) if p.hi != sp.oo else float("inf") for p in pcs]


def _piece_floats(hi: sp.Expr) -> str:
    return "math.inf" if hi == sp.oo else repr(float(sp.N(hi, 30)))


def _merged(names: tuple[str, ...]) -> list[tuple[sp.Expr, list[Piece]]]:
    """Common refinement of the pieces of several quantities: (hi, [piece of each])."""
    his = sorted({p.hi for nm in names for p in pieces(nm)}, key=lambda h: float(sp.N(h)) if h != sp.oo else 1e999)
    out = []
    for hi in his:
        chosen = []
        for nm in names:
            for p in pieces(nm):
                if (p.hi == sp.oo) or (hi != sp.oo and sp.N(hi) <= sp.N(p.hi)):
                    chosen.append(p)
                    break
        out.append((hi, chosen))
    return out


def _scalar_function(fname: str, names: tuple[str, ...], doc: str) -> list[str]:
    """Scalar function of one float k (see :func:`_piecewise_lines`)."""
    lines = [f"def {fname}(k):", f'    """{doc}"""']
    return lines + _piecewise_lines(names, "    ", lambda vals: f"return {', '.join(vals)}")


def _piecewise_lines(names: tuple[str, ...], ind: str, sink: Callable[[list[str]], str]) -> list[str]:
    """The pieces as scalar code.  The two common pieces (k ≤ 1 and the far series) are both
    evaluated and one is selected without a branch; the middle pieces follow in an if-chain
    (the rare case, so the one hard-to-predict branch is the first test).  ``sink(values)``
    gives the statement that delivers the values (``return …`` or stores into arrays)."""
    pr = _ScalarPrinter()
    merged = _merged(names)
    (hi0, first), mids, (_, last) = merged[0], merged[1:-1], merged[-1]
    k_far = mids[-1][0]
    i2 = ind + "    "
    lines = [f"{ind}if k <= {_piece_floats(hi0)} or k > {_piece_floats(k_far)}:",
             f"{i2}# " + "; ".join(f"{nm}: {p.note}" for nm, p in zip(names, first)),
             f"{i2}# " + "; ".join(f"{nm}: {p.note}" for nm, p in zip(names, last))]
    body = _body([p.expr for p in first] + [p.expr for p in last], pr, i2)
    lines += body[:-1]
    vals = _split_top(body[-1].split("return ", 1)[1])
    nn = len(names)
    for j in range(nn):
        lines.append(f"{i2}a{j} = {vals[j]}")
        lines.append(f"{i2}b{j} = {vals[nn + j]}")
    lines.append(i2 + sink([f"a{j} if k <= {_piece_floats(hi0)} else b{j}" for j in range(nn)]))
    for i, (hi, chosen) in enumerate(mids):
        head = f"{ind}elif k <= {_piece_floats(hi)}:" if i < len(mids) - 1 else f"{ind}else:"
        lines.append(head)
        lines.append(f"{i2}# " + "; ".join(f"{nm}: {p.note}" for nm, p in zip(names, chosen)))
        body = _body([p.expr for p in chosen], pr, i2)
        lines += body[:-1]
        lines.append(i2 + sink(_split_top(body[-1].split("return ", 1)[1])))
    return lines


def _split_top(text: str) -> list[str]:
    """Split ``a, b, c`` at the commas outside parentheses."""
    out, depth, cur = [], 0, ""
    for ch in text:
        if ch == "," and depth == 0:
            out.append(cur.strip())
            cur = ""
            continue
        depth += ch in "([" 
        depth -= ch in ")]"
        cur += ch
    out.append(cur.strip())
    return out


def _array_function(fname: str, names: tuple[str, ...], doc: str) -> list[str]:
    pr = _ArrayPrinter()
    merged = _merged(names)
    lines = [f"def {fname}(k):", f'    """{doc}"""',
             "    outs = tuple(numpy.empty_like(k) for _ in range(%d))" % len(names),
             "    piece = numpy.searchsorted(_BOUNDS_%s, k, side='left')" % "_".join(names).upper()]
    for i, (hi, chosen) in enumerate(merged):
        lines.append(f"    sel = piece == {i}")
        lines.append("    if sel.any():")
        lines.append(f"        vals = _piece_{fname}_{i}(k[sel])")
        for j in range(len(names)):
            lines.append(f"        outs[{j}][sel] = vals[{j}]")
    lines.append("    return outs")
    for i, (hi, chosen) in enumerate(merged):
        lines.append("")
        lines.append("")
        lines.append(f"def _piece_{fname}_{i}(k):")
        body = _body([p.expr for p in chosen], pr, "    ")
        lines += body[:-1]
        lines.append(f"    return ({body[-1].split('return ', 1)[1]},)")
    return lines


def _loop(fname: str, names: tuple[str, ...] | None, nout: int, scalar: str = "") -> list[str]:
    """Loop kernel over a 1-D array; returns the number of inputs that are not ≥ 0 (NaN,
    negative), so the wrapper validates without another pass.

    Per block of BLOCK inputs: a branch-free loop (which the compiler vectorizes) evaluates the
    two common pieces (k ≤ 1 and the series for k > 2) for every k and selects one; a second
    loop lists, without a branch, the few k in the middle pieces (1 < k ≤ 2, or k_c), which a
    third loop evaluates with an if-chain.  Random k thus cost few mispredicted branches."""
    outs = ", ".join(f"out{j}" for j in range(nout))
    lines = ["@jit", f"def {fname}(karr, {outs}):",
             f'    """Fill {outs} from karr; return the number of karr[i] that are not >= 0."""',
             "    n = karr.shape[0]",
             "    bad = 0"]
    if names is None:
        lines += ["    for i in range(n):", "        k = karr[i]", "        bad += not k >= 0.0",
                  f"        out0[i] = {scalar}(k)", "    return bad"]
        return lines
    pr = _ScalarPrinter()
    merged = _merged(names)
    (hi0, first), mids, (_, last) = merged[0], merged[1:-1], merged[-1]
    k_far = mids[-1][0]
    nn = len(names)
    # blocks of BLOCK inputs: the index buffer stays small and in cache
    lines += [f"    mid = numpy.empty({BLOCK}, numpy.int64)",
              f"    for blo in range(0, n, {BLOCK}):",
              f"        bhi = min(n, blo + {BLOCK})",
              "        nmid = 0",
              "        for i in range(blo, bhi):",
              "            k = karr[i]",
              "            bad += not k >= 0.0",
              "            # " + "; ".join(f"{nm}: {p.note}" for nm, p in zip(names, first)),
              "            # " + "; ".join(f"{nm}: {p.note}" for nm, p in zip(names, last))]
    body = _body([p.expr for p in first] + [p.expr for p in last], pr, "            ")
    lines += body[:-1]
    vals = _split_top(body[-1].split("return ", 1)[1])
    for j in range(nn):  # both values first, so that the choice is a select, not a branch
        lines.append(f"            a{j} = {vals[j]}")
        lines.append(f"            b{j} = {vals[nn + j]}")
    for j in range(nn):
        lines.append(f"            out{j}[i] = a{j} if k <= {_piece_floats(hi0)} else b{j}")
    lines += ["        for i in range(blo, bhi):  # apart from the loop above, which then vectorizes",
              "            k = karr[i]",
              "            mid[nmid] = i",
              f"            nmid += (k > {_piece_floats(hi0)}) & (k <= {_piece_floats(k_far)})"]
    lines += _lanes(mids, names, pr, LANES)
    lines += [f"        for j in range(nmid - nmid % {LANES}, nmid):",
              "            i = mid[j]",
              "            k = karr[i]"]
    for q, (hi, chosen) in enumerate(mids):
        head = f"            if k <= {_piece_floats(hi)}:" if q == 0 else (
            f"            elif k <= {_piece_floats(hi)}:" if q < len(mids) - 1 else "            else:")
        if len(mids) == 1:
            head = "            if True:"
        lines += [head, "                # " + "; ".join(f"{nm}: {p.note}" for nm, p in zip(names, chosen))]
        body = _body([p.expr for p in chosen], pr, "                ")
        lines += body[:-1]
        for j, v in enumerate(_split_top(body[-1].split("return ", 1)[1])):
            lines.append(f"                out{j}[i] = {v}")
    lines.append("    return bad")
    return lines


BLOCK = 512  # inputs per block of the loop kernels
LANES = 4  # rare inputs evaluated together, statement by statement interleaved


def _lanes(mids, names: tuple[str, ...], pr, lanes: int) -> list[str]:
    """The rare pieces for ``lanes`` inputs at a time, branch-free: every rare piece is
    evaluated for every lane (the double-double chains are long and latency-bound, so
    independent lanes interleaved statement by statement run in parallel), then a select per
    lane picks the piece its k belongs to."""
    nn = len(names)
    exprs = [p.expr for _, chosen in mids for p in chosen]
    body = _body(exprs, pr, "")
    stmts, vals = body[:-1], _split_top(body[-1].split("return ", 1)[1])
    assigned = {"k"}
    for st in stmts:
        lhs = st.split(" = ", 1)[0]
        assigned |= {v.strip() for v in lhs.split(",")}
    pat = re.compile(r"\b(" + "|".join(sorted(map(re.escape, assigned), key=len, reverse=True)) + r")\b")

    def lane(text: str, q: int) -> str:
        return pat.sub(lambda m: f"{m.group(1)}_{q}", text)

    ind = "            "
    out = [f"        for j in range(0, nmid - nmid % {lanes}, {lanes}):",
           ind + "# " + " | ".join("; ".join(f"{nm}: {p.note}" for nm, p in zip(names, chosen))
                                   for _, chosen in mids)]
    for q in range(lanes):
        out.append(f"{ind}i_{q} = mid[j + {q}]")
        out.append(f"{ind}k_{q} = karr[i_{q}]")
    for st in stmts:
        out += [ind + lane(st, q) for q in range(lanes)]
    his = [hi for hi, _ in mids]
    for q in range(lanes):
        for j in range(nn):
            choice = vals[(len(mids) - 1) * nn + j]
            for m in range(len(mids) - 2, -1, -1):
                choice = f"({vals[m * nn + j]} if k <= {_piece_floats(his[m])} else {choice})"
            out.append(f"{ind}out{j}[i_{q}] = {lane(choice, q)}")
    return out


def npieces_of(names: tuple[str, ...]) -> int:
    return len(_merged(names)) - 2


# (public name, quantities, docstring)
FUNCTIONS = (
    ("force", ("force",), "F/(Nf), eq. (1.3)"),
    ("moment", ("moment",), "M/(Nf eps) about the contact centre, eq. (1.5)"),
    ("moment_about_ic", ("moment_about_ic",), "M_h/(Nf eps) about the instantaneous centre"),
    ("friction", ("force", "moment"), "(F/(Nf), M/(Nf eps)) sharing the common work"),
)


PADE_BIG = 2**1000  # beyond it a fit is evaluated as its limit L, or as L1/k when it decays (pade_far_bound)


def pade_far_bound(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """(L, C) with L = lim_{k→∞} fit and |fit − L| ≤ C/k for k ≥ 1 (C = sup k|fit − L| over
    k ≥ 1, a rational function bounded by its values at 1 and ∞ when monotone)."""
    L = sp.limit(expr, k, sp.oo)
    g = sp.cancel(k * (expr - L))
    C = sp.Max(abs(g.subs(k, 1)), abs(sp.limit(g, k, sp.oo)))
    if sp.solve(sp.diff(g, k), k) and any(r.is_real and r > 1 for r in sp.solve(sp.diff(g, k), k)):
        raise RewriteError(f"k(fit − L) is not monotone on [1, ∞) for {expr}")
    return L, C


def _pade_lines() -> list[str]:
    """The fits in their printed form, one division, for k ≤ PADE_BIG; beyond it the leading
    term of the fit at infinity: its limit L when deg p = deg q (p/q would give ∞/∞ at k = ∞),
    L1/k when deg q = deg p + 1 (15πk in (1.6) overflows near the largest float, where the fit
    ≈ 1/(5k) is still a subnormal number); |fit − far form| ≤ 2⁻⁶⁰ |far form| there.  The array
    code evaluates each form at k clipped to its own range (then selects), so neither overflows
    nor divides by zero."""
    pr_s, pr_a = _ScalarPrinter(), _ArrayPrinter()
    kc, kf = sp.Symbol("kc"), sp.Symbol("kf")
    big = repr(float(PADE_BIG))
    lines = []
    for fname, expr, eq in (("force_pade", pade.force_pade(), "(1.4)"),
                            ("moment_pade", pade.moment_pade(), "(1.6)")):
        num, den = sp.fraction(sp.cancel(expr))
        drop = sp.degree(den, k) - sp.degree(num, k)
        if drop not in (0, 1):
            raise RewriteError(f"no far form for a fit with deg q - deg p = {drop}: {expr}")
        L, C = pade_far_bound(sp.cancel(expr * k**drop))  # |k^drop fit − L| ≤ C/k for k ≥ 1
        if L == 0 or not C / PADE_BIG < sp.Rational(1, 2**60) * abs(L):
            raise RewriteError("PADE_BIG too small")
        near = _floatify(expr)
        if drop:
            far = _floatify(L / k)
            far_s, far_a = pr_s.doprint(far), pr_a.doprint(far.subs(k, kf))
            note = f"; for k > 2**1000 ({L})/k (|k fit - {L}| <= {C}/k)"
        else:
            far_s = far_a = repr(float(L))
            note = f"; for k > 2**1000 the limit {L} (|fit - L| <= {C}/k)"
        body_s = f"{pr_s.doprint(near)} if k <= {big} else {far_s}"
        body_a = f"numpy.where(k <= {big}, {pr_a.doprint(near.subs(k, kc))}, {far_a})"
        lines += ["", "", "@jit", f"def {fname}_scalar(k):", f'    """Eq. {eq}: {expr}{note}."""',
                  f"    return {body_s}", "", "",
                  f"def {fname}_array(k):", f'    """Eq. {eq}: {expr}, NumPy."""',
                  f"    kc = numpy.minimum(k, {big})"]
        if drop:
            lines.append(f"    kf = numpy.maximum(k, {big})")
        lines += [f"    return ({body_a},)"]
        lines += [""] * 2 + _loop(f"{fname}_loop", None, 1, f"{fname}_scalar")
    return lines


_DD_HELPERS = '''
# double-double arithmetic (Dekker, Knuth): error-free transformations, which give the same
# exact values with or without FMA, so the compiled and the NumPy paths give the same numbers;
# valid for |values| < 1e300
@jit
def _two_prod(a, b):
    return a*b, product_error(a, b)


@jit
def _tp_lo(a, b):
    return _two_prod(a, b)[1]


@jit
def _ts_lo(a, b):
    s = a + b
    bb = s - a
    return (a - (s - bb)) + (b - bb)


@jit
def _fast_two_sum(a, b):
    s = a + b
    return s, b - (s - a)


@jit
def _dd_add(ah, al, bh, bl):
    s = ah + bh
    bb = s - ah
    e = (ah - (s - bb)) + (bh - bb)
    return _fast_two_sum(s, e + (al + bl))


@jit
def _dd_mul(ah, al, bh, bl):
    p, e = _two_prod(ah, bh)
    return _fast_two_sum(p, e + (ah*bl + al*bh))


@jit
def _dd_div(ah, al, bh, bl):
    q = ah/bh
    p, e = _two_prod(q, bh)
    return _fast_two_sum(q, (((ah - p) - e) + al - q*bl)/bh)


@jit
def _dd_sqrt(ah, al):
    s = numpy.sqrt(ah)
    p, e = _two_prod(s, s)
    return _fast_two_sum(s, (((ah - p) - e) + al)/(2.0*s))
'''


_NP_TWO_PROD = '''
def _np_two_prod(a, b):
    return a*b, dekker_product_error(a, b)
'''


def _dd_helpers() -> str:
    """The double-double helpers twice: compiled (``_dd_*``, the product error by one fused
    multiply-add) and plain NumPy (``_np_dd_*``, Dekker's splitting: the same exact value)."""
    plain = _DD_HELPERS.replace("@jit\n", "").replace("_two_prod", "_np_two_prod")
    start = plain.index("def _np_two_prod")
    end = plain.index("\n\n", start)
    plain = plain[:start] + _NP_TWO_PROD.strip() + plain[end:]
    plain = plain.replace("_fast_two_sum", "_np_fast_two_sum").replace("_dd_", "_np_dd_")
    plain = plain.replace("_tp_lo", "_np_tp_lo").replace("_ts_lo", "_np_ts_lo")
    plain = plain.replace("# double-double arithmetic", "# the same, for the NumPy path; double-double arithmetic")
    return _DD_HELPERS + "\n\n" + plain


HEADER = '''"""Generated by ``contensou-sym regenerate`` from contensou_sym.codegen; DO NOT EDIT.

Each function evaluates a piece-wise stable rewrite of a derived closed form (see codegen.py for
the rewrites, their symbolic checks and the series error bounds).  ``*_scalar`` take one float
(compiled by numba when available), ``*_loop`` fill output arrays from a 1-D input, ``*_array``
are the pure-NumPy twins (same expression trees, printed by SymPy's NumPy printer).
"""
# fmt: off
# ruff: noqa
import math

import numpy

from ._kernels import dekker_product_error, jit, product_error


def _libm_atan(x):
    """math.atan elementwise, so that the NumPy path gives the compiled path's numbers
    (NumPy's SIMD arctan can differ from libm, which numba calls, by 1 ulp)."""
    return numpy.frompyfunc(math.atan, 1, 1)(x).astype(numpy.float64)


'''


def build_friction_module() -> str:
    """Text of ``numeric/_generated.py``."""
    lines = [HEADER, _dd_helpers()]
    for nm in ("force", "moment", "moment_about_ic"):
        bounds = ", ".join(_piece_floats(p.hi).replace("math.inf", "math.inf") for p in pieces(nm)[:-1])
        lines.append(f"_BOUNDS_{nm.upper()} = numpy.array([{bounds}])")
    names_fm = ("force", "moment")
    bounds = ", ".join(_piece_floats(h) for h, _ in _merged(names_fm)[:-1])
    lines.append(f"_BOUNDS_FORCE_MOMENT = numpy.array([{bounds}])")
    for fname, names, doc in FUNCTIONS:
        lines += ["", ""]
        lines += ["@jit"] + _scalar_function(f"{fname}_scalar", names, doc)
        lines += ["", ""] + _loop(f"{fname}_loop", names, len(names))
        lines += ["", ""] + _array_function(f"{fname}_array", names, doc + " (NumPy)")
    lines += _pade_lines()
    return "\n".join(lines) + "\n"


# ============================================================ the registry ======================

TARGETS: dict[str, Callable[[], str]] = {}


def register(path: str, builder: Callable[[], str]) -> None:
    """Register a generated file: ``path`` relative to the package directory, ``builder`` → text."""
    TARGETS[path] = builder


register("numeric/_generated.py", build_friction_module)
def _laws_module() -> str:
    from . import rational  # the ladder: two-point Padé and minimax laws, committed coefficients

    return rational.build_laws_module()


register("numeric/_laws_generated.py", _laws_module)
def _sphere_module() -> str:
    """numeric/_sphere_generated.py: the μ-dependent constants of the exact orbit and the orbit
    rates α(k), β(k) of any law (similarity.py)."""
    import sympy as sp

    from . import similarity
    from .symbols import k, mu

    consts = similarity.orbit_constants()
    printer = NumPyPrinter({"fully_qualified_modules": True})
    body = [f"        {name!r}: {printer.doprint(consts[name])}," for name in ("a", "b", "s", "n_b", "n_q", "e")]
    g = similarity.general_orbit_integrands()
    F, M, F1, M0 = sp.symbols("F M F1 M0", positive=True)
    plain = {sp.Function("Fhat")(k): F, sp.Function("Mhat")(k): M}
    ends = {sp.Symbol("F1", positive=True): F1, sp.Symbol("M0", positive=True): M0}
    rates = [printer.doprint(g[name].subs(plain)) for name in ("alpha", "beta")]
    rates0 = [printer.doprint(g[name].subs(ends)) for name in ("alpha0", "beta0")]
    return "\n".join([
        '"""Generated by ``contensou-sym regenerate`` from contensou_sym.similarity; DO NOT EDIT.',
        "",
        "orbit_constants: dp/dq = 7(16μ + 15πq)/(q(a + bq)) along an orbit of (2.6) under the Padé law,",
        "q = v/u, p = ln v; the orbit is v ∝ q^n_q (a + bq)^n_b; s = n_q − 1 and e = s + n_b are the",
        "exponents of the slip time (orbit_constants).",
        "",
        "orbit_rates: for any law F(k), M(k), k = v/(μu), α = d ln u/d ln k and β = −(dτ/d ln k)/u along",
        "an orbit (general_orbit_integrands); orbit_rates_at_zero: their limits at k = 0 in terms of",
        "F1 = F'(0) and M0 = M(0).",
        '"""',
        "# fmt: off",
        "import numpy",
        "",
        "",
        f"def orbit_constants({mu.name}):",
        '    """a, b, s, n_b, n_q, e as NumPy expressions in μ (broadcasting)."""',
        "    return {",
        *body,
        "    }",
        "",
        "",
        f"def orbit_rates({k.name}, {mu.name}, F, M):",
        '    """(α, β) at k for the law values F = F(k), M = M(k) (broadcasting)."""',
        f"    return ({rates[0]},",
        f"            {rates[1]})",
        "",
        "",
        f"def orbit_rates_at_zero({mu.name}, F1, M0):",
        '    """(α(0), β(0)) for a law with F ~ F1·k and M → M0 as k → 0."""',
        f"    return ({rates0[0]},",
        f"            {rates0[1]})",
        "",
    ])


register("numeric/_sphere_generated.py", _sphere_module)


def _psi_module() -> str:
    """numeric/_psi_generated.py: Ψ(k_0), the exact-law O(μu_0) term of the slip time (asymptotics.py)."""
    import sympy as sp
    from sympy.codegen.cfunctions import log1p

    from . import asymptotics
    from .symbols import k_0

    e = asymptotics.law_stop_time_terms("exact")
    small = e["Psi(k0), k0<=1"]

    def stable_log(arg):  # ln a(k0) = ln a(0) + log1p(a/a(0) − 1): no cancellation at small k0
        a0 = arg.subs(k_0, 0)
        return sp.log(a0) + log1p(sp.cancel(arg / a0 - 1)) if a0.is_nonzero and arg.has(k_0) else sp.log(arg)

    stable = sp.expand_log(sp.expand(small.replace(sp.log, stable_log)), force=True)
    back = stable.replace(log1p, lambda a: sp.log(1 + a))  # equal iff same derivative and value at 0
    if not (is_zero(sp.diff(back - small, k_0)) and is_zero((back - small).subs(k_0, 0))):
        raise DerivationError("the log1p form of Ψ on k0 ≤ 1 differs from the derived one")
    cheb = asymptotics.psi_chebyshev()
    printer = NumPyPrinter({"fully_qualified_modules": True})
    coef = "".join(f"    {c!r},\n" for c in cheb["coefficients"])
    return "\n".join([
        '"""Generated by ``contensou-sym regenerate`` from contensou_sym.asymptotics; DO NOT EDIT.',
        "",
        "Ψ(k_0), the O(μu_0) term of the slip time under the exact law (1.3)/(1.5):",
        "τ* = 16u_0/(5μ) + 3πv_0/7 + μu_0 Ψ(k_0) + O(μ³u_0 …), k_0 = v_0/(μu_0).",
        "psi_small: the closed form on 0 ≤ k_0 ≤ 1 (law_stop_time_terms).  For k_0 ≥ 1,",
        "Ψ = PSI_LOG ln k_0 + Σ PSI_CHEBYSHEV[m] T_m(2w − 1), w = 1/(k_0 + sqrt(k_0² − 1))",
        f"(psi_chebyshev: interpolation at {len(cheb['coefficients'])} Chebyshev points, "
        f"max error {cheb['max_error']:.1e} between them).",
        '"""',
        "# fmt: off",
        "import numpy",
        "",
        f"PSI_LOG = {float(cheb['A'])!r}  # {cheb['A']}",
        "PSI_CHEBYSHEV = (",
        coef.rstrip("\n"),
        ")",
        "",
        "",
        f"def psi_small({k_0.name}):",
        '    """Ψ(k_0) for 0 ≤ k_0 ≤ 1 (NumPy, broadcasting)."""',
        f"    return {printer.doprint(stable)}",
        "",
    ])


register("numeric/_psi_generated.py", _psi_module)


def _slip_model_module() -> str:
    from . import model_choice

    return model_choice.build_module()


register("numeric/_slip_model_generated.py", _slip_model_module)


def _asymptotics_module() -> str:
    from . import asymptotics

    return asymptotics.numeric_source()


register("numeric/_asymptotics_generated.py", _asymptotics_module)


register("numeric/_uniform_generated.py", uniform.numeric_source)


def is_current(rel: str) -> bool:
    """Is the committed generated file ``rel`` (a registered target) what its builder writes?"""
    path = PACKAGE_DIR / rel
    return path.exists() and path.read_text(encoding="utf-8") == TARGETS[rel]()


def regenerate(check: bool = False, stream=sys.stdout) -> int:
    """Rewrite every registered target; with ``check``, write nothing and return 1 (with a
    unified diff) if any committed file differs from what the derivation generates."""
    stale = 0
    for rel, builder in TARGETS.items():
        path = PACKAGE_DIR / rel
        new = builder()
        old = path.read_text(encoding="utf-8") if path.exists() else ""
        if old == new:
            print(f"up to date: {path.relative_to(PACKAGE_DIR.parent.parent)}", file=stream)
            continue
        if check:
            stale += 1
            diff = difflib.unified_diff(old.splitlines(True), new.splitlines(True),
                                        f"{rel} (committed)", f"{rel} (from the derivation)", n=2)
            stream.writelines(list(diff)[:400])
            print(f"\nSTALE: {rel}; run `contensou-sym regenerate` to update it", file=stream)
        else:
            path.write_text(new, encoding="utf-8")
            print(f"wrote {path}", file=stream)
    return 1 if stale else 0
