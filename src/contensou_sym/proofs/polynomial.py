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
    """Σ c_j x^j with ball coefficients ``coeffs`` (increasing powers)."""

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
    """num(x)/den(x)."""

    num: Polynomial
    den: Polynomial

    def __call__(self, x):
        return self.num(x) / self.den(x)


def polynomial(expr: sp.Expr, var: sp.Symbol) -> Polynomial:
    """``expr``, a polynomial in ``var`` with constant coefficients (ℚ(π)), with ball coefficients."""
    poly = sp.Poly(sp.expand(expr), var)
    with working(PREC):
        return Polynomial(tuple(constant(sp.sympify(c)) for c in reversed(poly.all_coeffs())))


def rational_function(expr: sp.Expr, var: sp.Symbol) -> RationalFunction:
    """``expr``, a rational function of ``var``, as num/den (cancelled) with ball coefficients."""
    num, den = sp.fraction(sp.cancel(sp.together(expr)))
    return RationalFunction(polynomial(num, var), polynomial(den, var))
