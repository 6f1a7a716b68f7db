"""Stable float64 forms of the derived friction law, each proved against the derivation.

The closed forms of :mod:`contensou_sym.contact` are exact but not good float64 code: the k > 1
branch A(k)·asin(1/k) + B(k)·sqrt(k² − 1) cancels catastrophically for large k (F loses about
2·log10 k digits, M about 4·log10 k), ``asin(1/k)`` is ill-conditioned just above k = 1, and
``k**2`` overflows.  This module rewrites each branch into forms that are stable on their own
range, *checks every rewrite symbolically against the derived expression*, and derives the
series truncation orders from a rigorous bound on the tail.  :mod:`contensou_sym.emit` prints
them as code.

Pieces of each quantity Q ∈ {F, M, M_h} (k = h/ε):

* ``k ≤ 1``: the polynomial branch, written as ``c · k^j · E(v)`` with E in Horner form in the
  variable v ∈ {k², 1 − k² = (1 − k)(1 + k)} whose Horner evaluation has the smallest
  condition number on [0, 1];
* ``1 < k ≤ k_e = min(k_c, √2)``: the closed form ``A(k)·θ* + B(k)·S`` with
  ``S = sqrt((k − 1)(k + 1))`` and ``θ* = 2 atan(1/(k + S))`` (= asin(1/k), but well conditioned
  at k → 1), evaluated in double-double.  ``k_c`` is the first root > 1 of A or B, so on this
  piece both terms are ≥ 0 and nothing cancels;
* ``k > k_e``: the convergent series ``Q = k^p Σ c_n z^n`` in ``z = 1/k²`` (derived from the
  general terms of the series of asin and sqrt, checked coefficient by coefficient against
  ``sympy.series`` of the closed form), cut in segments of k; on each segment the order N is the
  least for which the tail bound ``|c_N| z^N / (1 − z)`` (valid because |c_{n+1}/c_n| ≤ 1 for
  n ≥ N, proved on the rational ratio) is below 2⁻⁵⁶ of a lower bound of |Σ c_n z^n|.

The Padé fits (1.4), (1.6) get their far forms here too (:func:`pade_far_bound`).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import lru_cache

import sympy as sp

from ..derive import contact
from ..derive.calculus import is_zero
from ..derive.symbols import j_index as n
from ..derive.symbols import k
from ..derive.symbols import w_inf as s
from ..derive.symbols import x_horner as x
from ..derive.symbols import z_inf as z
from ..base.store import stored

__all__ = [
    "RewriteError",
    "PolyForm",
    "inner_form",
    "NearForm",
    "near_form",
    "theta_star_rewrite_holds",
    "Series",
    "large_k_series",
    "near_end",
    "tail_bound",
    "series_segments",
    "series_form",
    "economized",
    "far_clip_holds",
    "series_rewrite_holds",
    "plain_error_bound",
    "compensated_rewrite_holds",
    "TARGET_ULP",
    "PADE_BIG",
    "pade_far_bound",
    "Z_CLIP_K",
]

TAIL_TOL = sp.Rational(1, 2**56)  # series truncation: tail ≤ 2⁻⁵⁶ |value| (1/8 ulp)
# Where the series segments start (after k_c).  From the last start on, one truncation (the
# one its start needs) serves every larger k: that piece is evaluated together with the k ≤ 1
# piece without a branch for nearly all inputs, and extra terms cost less than a branch.
# The first start, √2 (z ≤ 1/2), ends the double-double piece there for every quantity (the
# moment's k_c): the economized series costs a Horner sum where the closed form costs a
# double-double chain with a square root, a division and an atan.
SEGMENT_KS = (sp.sqrt(2), sp.Integer(2))
# z = 1/k² is computed from min(k, Z_CLIP_K): k·k stays finite up to the largest float, and
# from Z_CLIP_K on the computed series is exactly 1 with the true z or the clipped one
# (far_clip_holds), so the clip changes no result; Z_CLIP_K² ≤ 2^1022 keeps z normal too.
Z_CLIP_K = 2**32


class RewriteError(RuntimeError):
    """A stable rewrite failed its symbolic check against the derived expression.

    >>> _poly_form(k**3 + k**2, sp.Integer(0), sp.Integer(1), ("k2",))
    Traceback (most recent call last):
        ...
    contensou_sym.generate.stable_forms.RewriteError: k**3 + k**2 is not k^j times a polynomial in k²
    """


# ============================================================ polynomial pieces =================

@dataclass(frozen=True)
class PolyForm:
    """c · k^j · E(v) with E a polynomial with integer coefficients in the variable v(k).

    >>> f = inner_form("force")                  # F = (3π/32) k (3 + (1 − k²)), k ≤ 1
    >>> f
    PolyForm(const=3*pi/32, j=1, var='w_in', coeffs=(3, 1), cond=1.0)
    >>> f.expr(), f.horner(sp.Symbol("v"))
    (3*pi*k*((1 - k)*(k + 1) + 3)/32, v + 3)
    """

    const: sp.Expr
    j: int
    var: str  # "k2" (v = k²), "w_in" (v = (1 − k)(1 + k)), "w_out" (v = (k − 1)(k + 1))
    coeffs: tuple[int, ...]  # E(v) = Σ coeffs[i] v^i
    cond: float  # max over the range of Σ|e_i| |v|^i, over max |E(v)|

    def expr(self) -> sp.Expr:
        """The form as a SymPy expression in k (for the symbolic check).

        >>> sp.expand(inner_form("force").expr())
        -3*pi*k**3/32 + 3*pi*k/8
        """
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


@stored
def inner_form(name: str) -> PolyForm:
    """The k ≤ 1 branch of ``name`` as c · k^j · E(v), v ∈ {k², 1 − k²}, checked equal to it.

    >>> inner_form("moment")
    PolyForm(const=3*pi/128, j=0, var='w_in', coeffs=(3, 2, 3), cond=1.0)
    """
    inner, _ = contact.branches(name)
    return _poly_form(inner, sp.Integer(0), sp.Integer(1), ("k2", "w_in"))


# ============================================================ near k = 1 (k > 1) ===============

@dataclass(frozen=True)
class NearForm:
    """A(k)·θ* + B(k)·S on (1, k_c], with A, B as PolyForms; both ≥ 0 there.

    >>> nf = near_form("force")                  # A = (3k/16)(3 − (k² − 1)), B = (3/(16k))(2 + k²)
    >>> nf.A, nf.k_c
    (PolyForm(const=3/16, j=1, var='w_out', coeffs=(3, -1), cond=2.0), 2)
    """

    A: PolyForm
    B: PolyForm
    k_c: sp.Expr  # first root > 1 of A·B


def theta_star_rewrite_holds() -> bool:
    """θ* = asin(1/k) = 2 atan(1/(k + sqrt((k−1)(k+1)))) for k > 1 (the half-angle form, whose
    argument lies in (0.27, 1) on (1, 2] and is computed without cancellation; libm's atan is
    also much faster than atan2): equal derivatives, and equal at k = 2.

    >>> theta_star_rewrite_holds()
    True
    """
    lhs = 2 * sp.atan(1 / (k + sp.sqrt((k - 1) * (k + 1))))
    rhs = contact.theta_star()
    same_slope = is_zero(sp.diff(lhs, k) - sp.diff(rhs, k))
    return same_slope and is_zero(lhs.subs(k, 2) - rhs.subs(k, 2))


@stored
def near_form(name: str) -> NearForm:
    """The k > 1 branch as A·θ* + B·S on (1, k_c], k_c the first root > 1 of A or B.

    >>> near_form("force").B
    PolyForm(const=3/16, j=-1, var='k2', coeffs=(2, 1), cond=1.0)
    """
    A, B = contact.asin_sqrt_parts(name)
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
    """Q(k) = k^p Σ_{n≥0} c_n z^n, z = 1/k², with the general term and the proved ratio bound.

    >>> ser = large_k_series("force")            # F = Σ c_n k^(−2n)
    >>> ser.p, ser.ratio, ser.n_mono
    (0, (2*j - 1)*(2*j + 1)/(2*(j + 1)*(2*j + 5)), 1)
    """

    p: int
    term: sp.Expr  # c_n as an expression in n (valid for n ≥ n_valid)
    n_valid: int
    head: tuple[sp.Rational, ...]  # c_0 .. c_{n_valid + 11} from sympy.series (exact)
    ratio: sp.Expr  # c_{n+1}/c_n, rational in n
    n_mono: int  # |ratio(n)| ≤ 1 for every n ≥ n_mono

    def coeff(self, m: int) -> sp.Rational:
        """c_m: from the checked head, then by the recurrence c_(m+1) = ratio(m) c_m.

        >>> [large_k_series("force").coeff(i) for i in range(4)]
        [1, -1/10, -3/280, -1/336]
        """
        return _coeffs(self, _COEFF_BLOCK * (m // _COEFF_BLOCK + 1))[m]


_COEFF_BLOCK = 512  # coefficients are made in blocks, so that c_0 … c_m costs O(m), not O(m²)


@lru_cache(maxsize=None)
def _ratio_polys(ser: "Series") -> tuple[tuple[Fraction, ...], tuple[Fraction, ...]]:
    """The numerator and denominator of ratio(n) as Fraction coefficients (highest first)."""
    num, den = sp.fraction(sp.cancel(ser.ratio))
    return tuple(tuple(_frac(c) for c in sp.Poly(part, n).all_coeffs()) for part in (num, den))


def _poly_at(coeffs: tuple[Fraction, ...], x: int) -> Fraction:
    acc = Fraction(0)
    for c in coeffs:
        acc = acc * x + c
    return acc


@lru_cache(maxsize=None)
def _coeffs(ser: "Series", count: int) -> tuple[sp.Rational, ...]:
    """c_0 … c_(count−1): the head, then c_(m+1) = ratio(m) c_m in exact rationals."""
    num, den = _ratio_polys(ser)
    out = [_frac(c) for c in ser.head[:count]]
    while len(out) < count:
        m = len(out) - 1
        out.append(_poly_at(num, m) / _poly_at(den, m) * out[m])
    return tuple(sp.Rational(c.numerator, c.denominator) for c in out)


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


@stored
def large_k_series(name: str) -> Series:
    """The k > 1 branch of ``name`` as k^p Σ c_n (1/k²)^n, with a proved bound on the ratio.

    With k = 1/s the branch is Σ a_i s^{α_i} asin(s) + Σ b_j s^{β_j} sqrt(1 − s²) (α, β integers);
    the coefficient of s^m is Σ a_i [s^{m−α_i}] asin + Σ b_j [s^{m−β_j}] sqrt(1 − s²), with the
    general terms of asin and sqrt from ``sympy.fps``.  Checked against ``sympy.series`` of the
    closed form for the first 16 coefficients past the point where the general term applies.

    >>> large_k_series("moment").head[:3]        # M = 1/(5k) + 1/(70k³) + 1/(280k⁵) + …
    (1/5, 1/70, 1/280)
    """
    A, B = contact.asin_sqrt_parts(name)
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
    closed form is cancellation-free up to k_c, but the series from √2 on is cheaper).

    >>> near_end("force")
    sqrt(2)
    """
    k_c = near_form(name).k_c
    return min(k_c, SEGMENT_KS[0], key=lambda v: float(sp.N(v)))


def tail_bound(name: str, N: int, zmax: Fraction) -> Fraction:
    """Bound on Σ_{n≥N} |c_n| z^n for 0 ≤ z ≤ zmax: |c_N| zmax^N / (1 − zmax), valid for N ≥ n_mono.

    >>> tail_bound("force", 10, Fraction(1, 4))
    Fraction(2431, 33191507263488)
    >>> tail_bound("force", 0, Fraction(1, 4))
    Traceback (most recent call last):
        ...
    ValueError: N = 0 is below n_mono = 1, where the ratio bound starts
    """
    ser = large_k_series(name)
    if N < ser.n_mono:
        raise ValueError(f"N = {N} is below n_mono = {ser.n_mono}, where the ratio bound starts")
    zmax = Fraction(zmax) if not isinstance(zmax, sp.Basic) else _frac(sp.Rational(zmax))
    return abs(_frac(ser.coeff(N))) * zmax**N / (1 - zmax)


@stored
def series_segments(name: str) -> tuple[tuple[sp.Expr, int], ...]:
    """((k_lo, N), ...): on k ≥ k_lo (up to the next k_lo) the series is cut after N terms.

    N is the least order ≥ n_mono with tail_bound ≤ 2⁻⁵⁶ · (|c_0| − Σ_{1≤n<N} |c_n| z^n − tail),
    a lower bound of |Σ c_n z^n| on the segment, so the truncation costs ≤ 1/8 ulp.

    >>> series_segments("force")                 # 37 terms on [√2, 2), 20 from 2 on
    ((sqrt(2), 37), (2, 20))
    """
    ser = large_k_series(name)
    k_c = near_end(name)
    starts = [k_c] + [v for v in SEGMENT_KS if float(sp.N(v)) > float(sp.N(k_c))]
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
    R is the Taylor polynomial of N terms, or the polynomial with monomial ``coeffs``.

    >>> series_form("force", 4)
    z*(z*(-z/336 - 3/280) - 1/10) + 1
    """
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
    (Lanczos economization).  Returns (monomial coefficients in z, error bound, Taylor order).

    >>> coeffs, err, taylor_order = economized("force", sp.Integer(2), sp.oo)
    >>> len(coeffs), taylor_order, float(err) < 2**-56
    (11, 22, True)
    """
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
    must start below Z_CLIP_K, so that the clip touches no other piece.

    >>> far_clip_holds("force")
    True
    """
    segs = series_segments(name)
    k_lo = segs[-1][0]
    if not float(sp.N(k_lo)) < Z_CLIP_K:
        return False
    coeffs, _, _ = economized(name, k_lo, sp.oo)
    zc = Fraction(1, Z_CLIP_K**2)
    bound = zc * sum(abs(a) * zc**i for i, a in enumerate(coeffs)) * (1 + Fraction(1, 2**40))
    return bound < Fraction(1, 2**54)


def series_rewrite_holds(name: str, N: int = 12) -> bool:
    """The truncated series equals the closed form to O(z^N): exact coefficient identity.

    >>> series_rewrite_holds("force")
    True
    """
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
    maximised over v on a fine grid of [0, 1].  Above TARGET_ULP the piece is compensated.

    >>> plain_error_bound(inner_form("force")), plain_error_bound(inner_form("moment"))
    (3.0, 6.0)
    """
    E = sum(c * x**i for i, c in enumerate(form.coeffs))
    Ef, dEf = sp.lambdify(x, E, "math"), sp.lambdify(x, sp.diff(E, x), "math")
    vs = [i / 400 for i in range(401)]
    kappa = max(abs(v * dEf(v) / Ef(v)) for v in vs)
    horner = max(sum(2 * i * abs(c) * v**i for i, c in enumerate(form.coeffs)) / abs(Ef(v)) for v in vs)
    return 2 + 2 * kappa + horner


def compensated_rewrite_holds(name: str) -> bool:
    """The compensated k ≤ 1 code is the checked PolyForm up to terms below 2⁻¹⁰⁰:
    E(vh) + E'(vh)·vl differs from E(vh + vl) only by terms of degree ≥ 2 in vl (exact
    polynomial identity), and the split constant c_hi + c_lo is within 2⁻¹⁰⁰|c| of c.

    >>> compensated_rewrite_holds("moment")
    True
    """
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


# ============================================================ the Padé fits at large k ==========

PADE_BIG = 2**1000  # beyond it a fit is evaluated as its limit L, or as L1/k when it decays (pade_far_bound)


def pade_far_bound(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr]:
    """(L, C) with L = lim_{k→∞} fit and |fit − L| ≤ C/k for k ≥ 1 (C = sup k|fit − L| over
    k ≥ 1, a rational function bounded by its values at 1 and ∞ when monotone).

    >>> from contensou_sym.derive import pade
    >>> pade_far_bound(pade.force_pade())        # |F_pade − 1| ≤ (8/(3π))/k
    (1, 8/(3*pi))
    """
    L = sp.limit(expr, k, sp.oo)
    g = sp.cancel(k * (expr - L))
    C = sp.Max(abs(g.subs(k, 1)), abs(sp.limit(g, k, sp.oo)))
    if sp.solve(sp.diff(g, k), k) and any(r.is_real and r > 1 for r in sp.solve(sp.diff(g, k), k)):
        raise RewriteError(f"k(fit − L) is not monotone on [1, ∞) for {expr}")
    return L, C
