"""The error of an approximate friction law against the exact Hertz law, as pieces for :func:`enclose_max`.

For X ∈ {F (1.3), M (1.5)} and an approximation R the error is e = R/X − 1 (``kind="rel"``) or
e = R − X (``kind="abs"``) over k ∈ [0, ∞], on the three pieces of :mod:`.exact_law`.  On each
piece both sides are taken *reduced* (divided by the same factor φ: φ = k for the force on k ≤ 1,
φ = u = 1/k for the moment on k ≥ K_1, else 1), so that e = R̃/X̃ − 1 or e = φ·(R̃ − X̃) has no 0/0
(F(0) = 0, M(∞) = 0).  The approximations:

* :class:`RationalLaw` — a rational function R(k) (the fits (1.4), (1.6), the ladder of
  :mod:`contensou_sym.generate.ladder_laws`): reduced on each piece by SymPy (``cancel``), e.g.
  R(1/u)/u for the moment on the far piece, then evaluated with ball coefficients;
* :class:`SplitPolynomial` — the split laws of :mod:`contensou_sym.generate.split_laws`: the exact
  polynomial on k ≤ 1 (no error there: that piece is left out), F ≈ P(y), M ≈ P(y)/k on k > 1
  (y = sqrt(1 − 1/k²) on the near piece, sqrt(1 − u²) on the far piece).
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Sequence

import sympy as sp
from flint import arb, arb_series, fmpq

from ..derive.symbols import k
from .ball import lower, upper
from .exact_law import U, U1, Y1, HertzLaw, hertz_law
from .maximum import Piece, interval_ball
from .polynomial import Polynomial, RationalFunction, polynomial, rational_function

__all__ = ["RationalLaw", "SplitPolynomial", "pieces", "KINDS"]

KINDS = ("rel", "abs")


@dataclass(frozen=True)
class RationalLaw:
    """R(k), a rational function of k, reduced for each piece (ball coefficients)."""

    inner: RationalFunction
    near: RationalFunction
    far: RationalFunction

    @classmethod
    def of(cls, name: str, expr: sp.Expr) -> "RationalLaw":
        inner = sp.cancel(expr / k) if name == "force" else expr
        far = sp.cancel(expr.subs(k, 1 / U) * (1 if name == "force" else 1 / U))
        return cls(rational_function(inner, k), rational_function(expr, k), rational_function(far, U))


@dataclass(frozen=True)
class SplitPolynomial:
    """P(y) of a split law, y = sqrt(1 − 1/k²): F ≈ P(y), M ≈ P(y)/k on k > 1, exact on k ≤ 1."""

    P: Polynomial

    @classmethod
    def of(cls, coeffs: Sequence[sp.Expr], var: sp.Symbol) -> "SplitPolynomial":
        return cls(polynomial(sum(c * var**j for j, c in enumerate(coeffs)), var))


def _k_of_y(y: Fraction, up: bool) -> Fraction:
    """A bound on k = 1/sqrt(1 − y²) (from above if ``up``)."""
    value = (1 - arb(fmpq(y.numerator, y.denominator)) ** 2).rsqrt()
    return upper(value) if up else lower(value)


def _series_variable(a: Fraction, b: Fraction, n: int) -> arb_series:
    return arb_series([interval_ball(a, b), 1], prec=n)


def pieces(name: str, kind: str, law, exact: HertzLaw | None = None) -> list[Piece]:
    """The pieces of e = R/X − 1 or R − X for ``law`` (:class:`RationalLaw` or
    :class:`SplitPolynomial`) against the Hertz law of ``name`` ("force" or "moment")."""
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
    X = exact or hertz_law(name)
    force = name == "force"

    def combine(approx, value, factor):
        if kind == "rel":
            return approx / value - 1
        return (approx - value) * factor if factor is not None else approx - value

    out = []
    if isinstance(law, RationalLaw):
        def inner(a, b, n):
            x = _series_variable(a, b, n)
            return combine(law.inner(x), X.inner(x), x if force else None)

        out.append(Piece("inner", Fraction(0), Fraction(1), inner, lambda a, b: (a, b)))

    def near(a, b, n):
        y = _series_variable(a, b, n)
        if isinstance(law, RationalLaw):
            approx = law.near((1 - y * y).rsqrt())
        else:
            approx = law.P(y) if force else law.P(y) * (1 - y * y).sqrt()
        return combine(approx, X.near(y), None)

    out.append(Piece("near", Fraction(0), Y1, near, lambda a, b: (_k_of_y(a, False), _k_of_y(b, True))))

    def far(a, b, n):
        u = _series_variable(a, b, n)
        if isinstance(law, RationalLaw):
            approx = law.far(u)
        else:
            approx = law.P((1 - u * u).sqrt())
        return combine(approx, X.far(interval_ball(a, b), n), None if force else u)

    out.append(Piece("far", Fraction(0), U1, far, lambda a, b: (1 / b if b else None, 1 / a if a else None)))
    return out
