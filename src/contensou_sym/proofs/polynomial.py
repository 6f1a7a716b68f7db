"""Polynomials and rational functions with ball coefficients, evaluated by Horner's rule in Arb.

The coefficients come from SymPy (exact, in ℚ(π)) and are turned into balls once, at the proofs'
working precision; the argument may be a ball or an Arb power series (then the result is the
series of the composition).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp
from flint import arb

from .ball import PREC, constant, working

__all__ = ["Polynomial", "RationalFunction", "polynomial", "rational_function"]


@dataclass(frozen=True)
class Polynomial:
    """Σ c_j x^j with ball coefficients ``coeffs`` (increasing powers).

    >>> p = Polynomial((arb(1), arb(-3), arb(2)))          # 1 − 3x + 2x² = (1 − x)(1 − 2x)
    >>> p(arb(3)), p.degree
    (10.0000000000000, 2)
    >>> from flint import arb_series
    >>> p(arb_series([0, 1], prec=3))                      # a series argument: the series of p
    1.00000000000000 + (-3.00000000000000)*x + 2.00000000000000*x^2 + O(x^3)
    """

    coeffs: tuple[arb, ...]

    def __call__(self, x):
        out = None
        for c in reversed(self.coeffs):
            out = c + 0 * x if out is None else out * x + c
        return out if out is not None else arb(0) + 0 * x

    @property
    def degree(self) -> int:
        return len(self.coeffs) - 1


@dataclass(frozen=True)
class RationalFunction:
    """num(x)/den(x).

    >>> r = RationalFunction(Polynomial((arb(1),)), Polynomial((arb(1), arb(1))))    # 1/(1 + x)
    >>> print(r(arb(3)))
    0.250000000000000
    """

    num: Polynomial
    den: Polynomial

    def __call__(self, x):
        return self.num(x) / self.den(x)


def polynomial(expr: sp.Expr, var: sp.Symbol) -> Polynomial:
    """``expr``, a polynomial in ``var`` with constant coefficients (ℚ(π)), with ball coefficients.

    The k ≤ 1 branch of (1.3) divided by k, 3π/8 − (3π/32) k², is 9π/32 at k = 1:

    >>> k = sp.Symbol("k")
    >>> p = polynomial(3 * sp.pi / 8 - 3 * sp.pi * k**2 / 32, k)
    >>> p.degree, p(arb(1)).overlaps(9 * arb.pi() / 32)
    (2, True)
    """
    poly = sp.Poly(sp.expand(expr), var)
    with working(PREC):
        return Polynomial(tuple(constant(sp.sympify(c)) for c in reversed(poly.all_coeffs())))


def rational_function(expr: sp.Expr, var: sp.Symbol) -> RationalFunction:
    """``expr``, a rational function of ``var``, as num/den (cancelled) with ball coefficients.

    The fit (1.4), 3πk/(8 + 3πk), is 1/2 at k = 8/(3π):

    >>> k = sp.Symbol("k")
    >>> fit = rational_function(3 * sp.pi * k / (8 + 3 * sp.pi * k), k)
    >>> fit.num.degree, fit.den.degree, fit(8 / (3 * arb.pi())).overlaps(arb(1) / 2)
    (1, 1, True)
    """

    num, den = sp.fraction(sp.cancel(sp.together(expr)))
    return RationalFunction(polynomial(num, var), polynomial(den, var))
