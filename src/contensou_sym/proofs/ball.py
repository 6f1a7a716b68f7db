"""Balls of Arb (python-flint): the working precision, exact bounds, and SymPy expressions evaluated in balls.

A ball ``arb(m, r)`` is the set [m − r, m + r]; every operation of Arb returns a ball that contains
every result of the operation on points of its arguments (rounding included).  So a value computed
here is a theorem about the exact value: it lies in the ball.

* :func:`working` sets Arb's precision (bits) and the length of its power series locally (the
  context is global state of python-flint, like mpmath's; it is restored on exit);
* :func:`upper`, :func:`lower` turn a ball into an exact rational bound (:class:`fractions.Fraction`),
  :func:`ball` turns an exact number (int, Fraction, SymPy Rational or a SymPy constant) into a ball;
* :func:`evaluate` evaluates a SymPy expression in balls or in Arb power series (``arb_series``):
  +, ×, integer and half-integer powers, π, asin, acos, elliptic K and E; the symbols are given
  values by the caller.  It is the "printer" from the derivation's expressions to Arb, so that the
  proofs evaluate the derived closed forms themselves, not a transcription of them.
"""

from __future__ import annotations

from contextlib import contextmanager
from fractions import Fraction
from typing import Iterator, Mapping

import sympy as sp
from flint import acb, arb, arb_series, ctx, fmpq

__all__ = ["PREC", "working", "ball", "upper", "lower", "exact", "evaluate", "constant", "ProofError"]

#: Working precision of the proofs, in bits (60 decimal digits): the smallest maximum proved is
#: ~1e−18 and its enclosure must be good to 1e−10 of itself, i.e. the exact law to ~1e−28.
PREC = 200


class ProofError(ArithmeticError):
    """An enclosure could not be made as tight as asked (or a premise of the proof failed)."""


@contextmanager
def working(prec: int = PREC, cap: int | None = None) -> Iterator[None]:
    """Arb's precision ``prec`` (bits) and, if given, power-series length ``cap``, restored on exit."""
    old_prec, old_cap = ctx.prec, ctx.cap
    ctx.prec = prec
    if cap is not None:
        ctx.cap = cap
    try:
        yield
    finally:
        ctx.prec, ctx.cap = old_prec, old_cap


def _fraction_of(x: arb) -> Fraction:
    """The exact value of an exact ball (radius 0)."""
    if x.rad() != 0:
        raise ProofError(f"not an exact bound: {x}")
    man, exp = x.mid().man_exp()
    return Fraction(int(man)) * (Fraction(2) ** int(exp))


def upper(x: arb) -> Fraction:
    """An exact rational ≥ every point of the ball ``x`` (a ProofError if x is not finite)."""
    if not x.is_finite():
        raise ProofError(f"the ball {x} is not finite")
    return _fraction_of(x.upper())


def lower(x: arb) -> Fraction:
    """An exact rational ≤ every point of the ball ``x``."""
    if not x.is_finite():
        raise ProofError(f"the ball {x} is not finite")
    return _fraction_of(x.lower())


def ball(x) -> arb:
    """The ball of an exact number: int, Fraction, fmpq, SymPy Rational, or a SymPy constant
    expression (π, square roots, …; evaluated by :func:`evaluate`)."""
    if isinstance(x, arb):
        return x
    if isinstance(x, bool):
        raise TypeError("ball of a bool")
    if isinstance(x, int):
        return arb(x)
    if isinstance(x, Fraction):
        return arb(fmpq(x.numerator, x.denominator))
    if isinstance(x, fmpq):
        return arb(x)
    return constant(sp.sympify(x))


def exact(x) -> Fraction:
    """An exact rational (int, Fraction, SymPy Rational) as a Fraction."""
    if isinstance(x, Fraction):
        return x
    if isinstance(x, int) and not isinstance(x, bool):
        return Fraction(x)
    r = sp.Rational(x)
    return Fraction(int(r.p), int(r.q))


def constant(expr: sp.Expr) -> arb:
    """A SymPy constant (no free symbols) as a ball at the working precision."""
    if expr.free_symbols:
        raise ValueError(f"expr must be a constant, got {expr}")
    return evaluate(expr, {})


def _power(base, n: int):
    """base**n for an integer n, by repeated squaring (balls and series alike)."""
    if n < 0:
        return _power(_inverse(base), -n)
    out = None
    sq = base
    while n:
        if n & 1:
            out = sq if out is None else out * sq
        n >>= 1
        if n:
            sq = sq * sq
    return arb(1) if out is None else out


def _inverse(x):
    return x.inv() if isinstance(x, arb_series) else 1 / x


def _elliptic(kind: str, m):
    """K(m) or E(m) (parameter m, SymPy's convention) of a real ball m < 1."""
    if isinstance(m, arb_series):
        raise ValueError("elliptic integrals are evaluated on balls, not on series")
    z = acb(m)
    value = z.elliptic_k() if kind == "K" else z.elliptic_e()
    if not value.imag.contains(0):
        raise ProofError(f"elliptic {kind}({m}) is not real")
    return value.real


def evaluate(expr: sp.Expr, env: Mapping[sp.Symbol, object]):
    """``expr`` with each free symbol replaced by its ball or series in ``env``, in Arb arithmetic.

    Integer powers by repeated multiplication, x^(j/2) as sqrt(x)^j, x^(−1/2) by rsqrt; asin, acos
    of balls and of series; elliptic_k, elliptic_e of balls.  Anything else raises ValueError.
    """
    if expr.is_Symbol:
        if expr not in env:
            raise ValueError(f"no value for the symbol {expr}")
        return env[expr]
    if expr.is_Integer:
        return arb(int(expr))
    if expr.is_Rational:
        return arb(fmpq(int(expr.p), int(expr.q)))
    if expr is sp.pi:
        return arb.pi()
    if expr.is_Add:
        out = None
        for term in expr.args:
            v = evaluate(term, env)
            out = v if out is None else out + v
        return out
    if expr.is_Mul:
        out = None
        for factor in expr.args:
            v = evaluate(factor, env)
            out = v if out is None else out * v
        return out
    if expr.is_Pow:
        base, e = expr.args
        if e.is_Integer:
            return _power(evaluate(base, env), int(e))
        if e.is_Rational and e.q == 2:
            b = evaluate(base, env)
            if e == sp.Rational(-1, 2):
                return b.rsqrt()
            return _power(b.sqrt(), int(e.p))
        raise ValueError(f"cannot evaluate the power {expr} in balls")
    if isinstance(expr, sp.asin):
        return evaluate(expr.args[0], env).asin()
    if isinstance(expr, sp.acos):
        return evaluate(expr.args[0], env).acos()
    if isinstance(expr, sp.elliptic_k):
        return _elliptic("K", evaluate(expr.args[0], env))
    if isinstance(expr, sp.elliptic_e) and len(expr.args) == 1:
        return _elliptic("E", evaluate(expr.args[0], env))
    raise ValueError(f"cannot evaluate {expr!r} in balls")
