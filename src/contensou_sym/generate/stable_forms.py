"""Stable float64 forms of the derived friction law, each proved against the derivation.

The closed forms of :mod:`contensou_sym.contact` are exact but not all good float64 code.  On
k ≤ 1 each quantity is a polynomial in k; this module writes it as ``c · k^j · E(v)`` with E in
Horner form in the variable v ∈ {k², 1 − k² = (1 − k)(1 + k)} whose Horner evaluation has the
smallest condition number on [0, 1] (:func:`inner_form`), *checks the rewrite symbolically against
the derived expression*, and proves the compensated variant of it (:func:`compensated_rewrite_holds`:
v and c split exactly in two floats).  :mod:`contensou_sym.generate.friction_kernels` prints them;
on k > 1 the kernels evaluate a minimax polynomial (:mod:`contensou_sym.derive.hertz_fits`).

The Padé fits (1.4), (1.6) get their far forms here too (:func:`pade_far_bound`).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import sympy as sp

from ..derive import contact
from ..derive.calculus import is_zero
from ..derive.symbols import k
from ..derive.symbols import x_horner as x
from ..base.store import stored

__all__ = ["RewriteError", "PolyForm", "VARIABLES", "inner_form", "has_compensated_form", "compensated_rewrite_holds", "PADE_BIG",
           "pade_far_bound"]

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


def has_compensated_form(name: str) -> bool:
    """The k ≤ 1 form c·E(v) has a compensated variant: j = 0 and E of degree 2 (the moments).

    >>> [has_compensated_form(n) for n in ("force", "moment", "moment_about_ic")]
    [False, True, True]
    """
    form = inner_form(name)
    return form.j == 0 and len(form.coeffs) == 3


def compensated_rewrite_holds(name: str) -> bool:
    """The compensated k ≤ 1 code is the checked PolyForm up to terms below 2⁻¹⁰⁰: with
    K_i = c·e_i, c·E(v) = K_0 + K_1 v + K_2 v² (E of degree 2, j = 0), and at v = vh + vl the code's
    head K_0 + K_1 vh and tail K_1 vl + 2K_2 vh vl + K_2 vh² differ from it only by terms of degree
    ≥ 2 in vl (exact polynomial identities); each split constant K_i,hi + K_i,lo (i = 0, 1) is within
    2⁻¹⁰⁰|K_i| of K_i.

    >>> compensated_rewrite_holds("moment"), compensated_rewrite_holds("moment_about_ic")
    (True, True)
    >>> compensated_rewrite_holds("force")                    # F = c·k·E(v): no compensated form
    False
    """
    if not has_compensated_form(name):
        return False
    form = inner_form(name)
    vh, vl = sp.symbols("vh vl")
    K = [form.const * e for e in form.coeffs]
    E = form.const * sum(e * x**i for i, e in enumerate(form.coeffs))
    polynomial = sp.expand(E - (K[0] + K[1] * x + K[2] * x**2)) == 0
    code = K[0] + K[1] * vh + K[1] * vl + 2 * K[2] * vh * vl + K[2] * vh**2
    rest = sp.Poly(sp.expand(E.subs(x, vh + vl) - code), vl)
    taylor_ok = rest.is_zero or min(m[0] for m in rest.monoms()) >= 2
    close = True
    for Ki in K[:2]:
        hi = sp.Rational(float(sp.N(Ki, 40)))
        lo = sp.Rational(float(sp.N(Ki - hi, 40)))
        close = close and abs(sp.N(hi + lo - Ki, 60)) <= sp.N(abs(Ki), 60) * sp.Rational(1, 2**100)
    return bool(polynomial and taylor_ok and close and is_zero(form.expr() - contact.branches(name)[0]))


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
