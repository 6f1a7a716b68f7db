"""The natural logarithm as a straight-line float64 program (no libm): the same bits in numba,
NumPy and C, with an a-priori bound.

For 0 < x ≤ 1 (the uniform law's m₁ = 1 − m, down to 2⁻⁵⁴): the exponent is taken out by exact
scalings, x·2^s where x < 2^−s for s = 32, 16, …, 1 (a binary search by selections, so a
vectorised loop keeps its lanes), then x < √½ doubles once more: x = 2^e·x', x' ∈ [√½, √2), e an
exact integer.  With f = x' − 1 (exact, Sterbenz) and s = f/(2 + f) (fdlibm's reduction),

    ln(1 + f) = 2 atanh s = f − s·(f − R),   R = Σ_{j≥1} 2 s^{2j}/(2j + 1),

(2s = f − f·s), R by Horner in z = s² ≤ ((√2 − 1)/(√2 + 1))² to NTERMS terms, whose tail moves
ln by less than 2⁻⁵⁷ of itself (:func:`tail_holds`, exact), and ln x = e·ln2_hi + (e·ln2_lo + ln(1 + f)) with ln2_hi
holding 32 bits (e·ln2_hi is exact for |e| < 2²¹).  x = 0 is the caller's affair (the uniform
kernels pass 1 there: ln 1 = 0).

:func:`relative_bound` is the a-priori relative error of the program over every float x' and
every e ≥ −64, by :mod:`.rounding` on boxes of f (log-spaced to ±2⁻⁵³), plus the tail;
:func:`log_rule` gives :func:`.rounding.analyse` its rule for a ``log`` call.
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import lru_cache

import mpmath

from .rounding import Bound, Interval, RoundingError, add_up, analyse, div_up, down, mul_up, up
from .straight_line import Const, Node, Program, Var, horner, where

__all__ = ["LN2_HI", "LN2_LO", "NTERMS", "log_statements", "tail_holds", "relative_bound", "log_rule",
           "log_slope", "log_interval", "CALLS"]

LN2_HI = float.fromhex("0x1.62e42fee00000p-1")   # ln 2 to 32 bits (fdlibm's ln2_hi)
LN2_LO = float.fromhex("0x1.a39ef35793c76p-33")  # ln 2 − LN2_HI, rounded
SQRT_HALF = float.fromhex("0x1.6a09e667f3bcdp-1")
NTERMS = 10
STEPS = (32, 16, 8, 4, 2, 1)
# s² ≤ ((√2 − 1)/(√2 + 1))² = 17 − 12√2 (exact, with √2 > 1.414213562373095), and a margin for
# the rounding of s
_Z_MAX = (17 - 12 * Fraction(1414213562373095, 10**15)) * (1 + Fraction(1, 2**40))


def _coefficients() -> list[float]:
    """2/(2j + 1), j = 1 … NTERMS, rounded once (R = z·Σ c_j z^(j−1))."""
    return [float(Fraction(2, 2 * j + 1)) for j in range(1, NTERMS + 1)]


def tail_holds() -> bool:
    """Σ_{j > NTERMS} 2z^j/(2j + 1) ≤ 2⁻⁵⁰ · 2z/3 ≤ 2⁻⁵⁰·R for 0 < z ≤ z_max: the tail is below
    2z^(NTERMS+1)/(2 NTERMS + 3) · 1/(1 − z) (a geometric bound), exact rationals.  In ln(1 + f)
    the term s·R is at most 0.0035|f| and |ln(1 + f)| ≥ 0.83|f|, so the tail moves ln by less
    than 2⁻⁵⁷ of itself.

    >>> tail_holds()
    True
    """
    z = _Z_MAX
    tail = Fraction(2, 2 * NTERMS + 3) * z ** (NTERMS + 1) / (1 - z)
    return tail <= Fraction(1, 2**50) * Fraction(2, 3) * z


def log_statements(x: Node, tag: str) -> tuple[list[tuple[str, Node]], Var]:
    """Statements computing ln x (0 < x ≤ 1) into ``<tag>_log``; names start with ``tag``.

    Six scalings and the one at √½ (a compare and two selections each), then f, s, z = s², R by
    Horner (NTERMS coefficients) and the sum with e·ln 2: one division, no libm:

    >>> from contensou_sym.generate.straight_line import operation_count, scalar_lines
    >>> body, out = log_statements(Var("x"), "m1")
    >>> len(body), out, operation_count(body)
    (19, Var(name='m1_log'), {'select': 14, 'compare': 14, '*': 21, '+': 22, '/': 1})

    Run as Python (the same bits as NumPy and C): ln 1 = 0 exactly, and the correctly rounded
    ln(1/2) = −ln 2 and ln 2⁻⁵⁴ (x' = 1: e·ln2_hi + e·ln2_lo):

    >>> code = compile("\\n".join(scalar_lines(body)), "ln", "exec")
    >>> def ln(x):
    ...     env = {"x": x}
    ...     exec(code, env)
    ...     return env["m1_log"]
    >>> ln(1.0), ln(0.5), ln(2.0**-54)
    (0.0, -0.6931471805599453, -37.42994775023705)
    >>> with mpmath.workdps(30):
    ...     ln(0.5) == float(mpmath.log(0.5)), ln(2.0**-54) == float(mpmath.log(2.0**-54))
    (True, True)
    """
    body: list[tuple[str, Node]] = []
    xv, ev = x, Const(0.0)
    for i, s in enumerate(STEPS):
        c = xv < 2.0**-s
        body += [(f"{tag}_x{i}", where(c, xv * 2.0**s, xv)), (f"{tag}_e{i}", where(c, ev - float(s), ev))]
        xv, ev = Var(f"{tag}_x{i}"), Var(f"{tag}_e{i}")
    c = xv < SQRT_HALF
    body += [(f"{tag}_xr", where(c, xv * 2.0, xv)), (f"{tag}_er", where(c, ev - 1.0, ev))]
    body += _reduced(Var(f"{tag}_xr"), Var(f"{tag}_er"), tag)
    return body, Var(f"{tag}_log")


def _reduced(x: Var, e: Var, tag: str) -> list[tuple[str, Node]]:
    f, s, z, R = (Var(f"{tag}_{n}") for n in ("f", "s", "z", "R"))
    return [(f.name, x - 1.0), (s.name, f / (2.0 + f)), (z.name, s * s), (R.name, z * horner(_coefficients(), z)),
            (f"{tag}_log", e * LN2_HI + (e * LN2_LO + (f - s * (f - R))))]


def _f_boxes() -> list[tuple[float, float]]:
    """Boxes of f = x' − 1, x' ∈ [√½, √2): log-spaced from 2⁻⁵² and −2⁻⁵³ (the floats next to 1)
    to ±2⁻⁶, then equal (the relative bound of ln is set where f is large and e = −1)."""
    out = []
    for lo, hi, sign in ((2.0**-52, math.sqrt(2) - 1, 1.0), (2.0**-53, 1 - SQRT_HALF, -1.0)):
        with mpmath.workdps(30):
            a, b = mpmath.log(lo), mpmath.log(2.0**-6)
            geo = [lo, *(float(mpmath.exp(a + (b - a) * i / 60)) for i in range(1, 60))]
            lin = [float(2.0**-6 + (mpmath.mpf(hi) - 2.0**-6) * i / 200) for i in range(201)]
        pts = sorted(set(geo + lin[:-1] + [hi]))
        out += [(sign * p, sign * q) if sign > 0 else (sign * q, sign * p) for p, q in zip(pts[:-1], pts[1:])]
    return out


@lru_cache(maxsize=None)
def relative_bound() -> float:
    """The largest relative error of the computed ln x over every float x ∈ [2⁻⁶⁴, 1] (the
    scalings are exact: the reduced program for every e ∈ [−64, 0], on fine boxes of f where
    e·ln 2 and ln(1 + f) may cancel (e = −1) or ln is small (e = 0), on six boxes elsewhere),
    the tail of R included.

    >>> from contensou_sym.generate.rounding import U
    >>> round(relative_bound() / U, 4)                 # under 4 units of 2⁻⁵³
    3.9323

    The computed ln within it at a thousand floats of (0, 1] (against mpmath at 30 digits; the
    largest error seen, at x = 0.692, is a third of the bound):

    >>> from contensou_sym.generate.straight_line import scalar_lines
    >>> body, _ = log_statements(Var("x"), "l")
    >>> code = compile("\\n".join(scalar_lines(body)), "ln", "exec")
    >>> worst = 0.0
    >>> with mpmath.workdps(30):
    ...     for x in [i / 1000 for i in range(1, 1000)] + [2.0**-60 * 1.1]:
    ...         env = {"x": x}
    ...         exec(code, env)
    ...         worst = max(worst, abs(env["l_log"] / mpmath.log(x) - 1))
    >>> mpmath.nstr(worst / U, 3), worst <= relative_bound()
    ('1.38', True)
    """
    if not tail_holds():
        raise RoundingError("the series of ln(1 + f) is cut too early")
    prog = Program(("x", "e"), tuple(_reduced(Var("x"), Var("e"), "l")), ("l_log",))
    worst = 0.0
    fine = _f_boxes()
    coarse = [(-0.2928932188134524, -0.15), (-0.15, 0.0), (0.0, 0.15), (0.15, 0.2), (0.2, 0.3), (0.3, 0.41421356237309515)]
    for e in range(-64, 1):
        for lo, hi in (fine if e >= -1 else coarse):
            b = analyse(prog, {"x": Interval(min(1.0 + lo, 1.0 + hi), max(1.0 + lo, 1.0 + hi)),
                               "e": Interval.of(float(e))})["l_log"]
            if b.rel is None:
                raise RoundingError(f"ln: no relative bound for f in [{lo}, {hi}], e = {e}")
            worst = max(worst, add_up(b.rel, 2.0**-57))  # and the tail of R (tail_holds)
    return worst


def log_interval(a: Interval) -> Interval:
    """An enclosure of ln over a positive interval (mpmath at 30 digits, moved one float out).

    >>> v = log_interval(Interval(0.5, 2.0))
    >>> v
    Interval(lo=-0.6931471805599455, hi=0.6931471805599455)
    >>> with mpmath.workdps(30):
    ...     v.lo < -mpmath.log(2) and mpmath.log(2) < v.hi
    True
    >>> log_interval(Interval(0.0, 1.0))
    Traceback (most recent call last):
        ...
    contensou_sym.generate.rounding.RoundingError: ln of an interval reaching 0
    """
    if a.lo <= 0:
        raise RoundingError("ln of an interval reaching 0")
    with mpmath.workdps(30):
        lo, hi = float(mpmath.log(mpmath.mpf(a.lo))), float(mpmath.log(mpmath.mpf(a.hi)))
    return Interval(down(down(lo)), up(up(hi)))


def log_slope(a: tuple[Interval, Interval]) -> tuple[Interval, Interval]:
    """(ln A, slope of ln = slope of the argument / A) for :func:`.rounding.slopes`.

    >>> log_slope((Interval(2.0, 4.0), Interval(1.0, 1.0)))      # (⊇ [ln 2, ln 4], ⊇ [1/4, 1/2])
    (Interval(lo=0.6931471805599451, hi=1.386294361119891),
     Interval(lo=0.24999999999999997, hi=0.5000000000000001))
    """
    A, sa = a
    return log_interval(A), sa / A


def log_rule(a: Bound) -> Bound:
    """The bound of the computed ln of a computed argument: |ln(a(1 + θ)) − ln a| ≤ ρ_a/(1 − ρ_a)
    (|θ| ≤ ρ_a), then the program's own relative error.

    Of an exact argument: the program's own bound r (:func:`relative_bound`); of an argument in
    [1/4, 1/2] within u relative: ln moves by u/(1 − u), and on the box the bound is
    (u + r·max|ln a|)/min|ln a| = (u + r ln 4)/ln 2:

    >>> from contensou_sym.generate.rounding import U
    >>> exact = log_rule(Bound(Interval.of(0.5), 0.0, 0.0, True))
    >>> exact.rel / relative_bound() - 1 < 1e-14
    True
    >>> rounded = log_rule(Bound(Interval(0.25, 0.5), 0.25 * U, U))
    >>> round(rounded.rel / U, 4), round((U + relative_bound() * math.log(4)) / math.log(2) / U, 4)
    (9.3072, 9.3072)
    """
    v = log_interval(a.value)
    if a.rel is None or a.rel >= 1:
        raise RoundingError("ln of a value without a relative bound")
    moved = div_up(a.rel, down(1 - a.rel))
    e = add_up(moved, mul_up(relative_bound(), add_up(v.mag(), moved)))
    m = v.mig()
    return Bound(v, e, None if m == 0 else div_up(e, m))


#: the rules of a ``log`` call for :func:`.rounding.analyse` and :func:`.rounding.slopes`
CALLS = {"log": (log_rule, log_slope)}
