"""The natural logarithm as a straight-line float64 program (no libm): the same bits in numba,
NumPy and C, with an a-priori bound.

For 2⁻⁶³·√½ ≤ x ≤ 1 (the uniform law's m₁ = 1 − m, down to 2⁻⁵⁴): the exponent is taken out by
exact scalings, a binary search by selections (a vectorised loop keeps its lanes) on y = x/√½,

    x ← 2^s·x  where  x < 2^(1−s)·√½,   s = 32, 16, 8, 4, 2, 1,                      (1)

each step taking the exponent E of y ∈ [2^E, 2^(E+1)) from [−2s + 1, 0] to [−s + 1, 0], so that
x = 2^e·x', x' ∈ [√½, √2), e ∈ [−63, 0] an exact integer (six steps for the 64 exponents; √½ is
the float SQRT_HALF and 2^(1−s)·SQRT_HALF is exact).  With f = x' − 1 (exact, Sterbenz) and
s = f/(2 + f) (fdlibm's reduction),

    ln(1 + f) = 2 atanh s = 2s + s·R = f − s·(f − R),   R = Σ_{j≥1} 2 s^{2j}/(2j + 1),     (2)

(2s = f − f·s), R ≈ z·P(z), z = s² ≤ z_max = ((√2 − 1)/(√2 + 1))², P the minimax polynomial of
degree NTERMS − 1 of f_R(z) = R/z = Σ_{j≥0} 2z^j/(2j + 3) in relative error (:func:`coefficients`),
evaluated as E(z²) + z·O(z²) (two chains of half the length), and

    ln x = e·ln2_hi + (e·ln2_lo + ln(1 + f))                                              (3)

with ln2_hi holding 32 bits (e·ln2_hi is exact for |e| < 2²¹).  At x = 0 the program gives a
finite number, not ln 0 (every scaling taken: x' = 0, e = −63, f = −1, s = −1, z = 1): the
uniform kernels multiply it by m₁ = 0.

The model error of P is bounded, not sampled (:func:`model_error`: exact rationals, P against the
Taylor polynomial of f_R on boxes of z plus the series' geometric tail); in ln it is that relative
error times R/(2 + R) ≤ z_max/(3(1 − z_max)) (:func:`model_effect`).  :func:`relative_bound` is
the a-priori relative error of the program over every float x' and every e ∈ [−63, 0], by
:mod:`.rounding` on boxes of f (log-spaced to ±2⁻⁵³), plus the model's effect; :func:`log_rule`
gives :func:`.rounding.analyse` its rule for a ``log`` call.
"""

from __future__ import annotations

import math
from fractions import Fraction
from functools import lru_cache

import mpmath

from .rounding import Bound, Interval, RoundingError, add_up, analyse, div_up, down, mul_up, up
from .straight_line import Const, Node, Program, Var, coefficient_table, horner2, where

__all__ = ["LN2_HI", "LN2_LO", "NTERMS", "TABLE", "coefficients", "model_error", "model_effect", "model_holds",
           "log_statements", "relative_bound", "log_rule", "log_slope", "log_interval", "CALLS"]

LN2_HI = float.fromhex("0x1.62e42fee00000p-1")   # ln 2 to 32 bits (fdlibm's ln2_hi)
LN2_LO = float.fromhex("0x1.a39ef35793c76p-33")  # ln 2 − LN2_HI, rounded
SQRT_HALF = float.fromhex("0x1.6a09e667f3bcdp-1")
#: coefficients of P (degree NTERMS − 1 in z)
NTERMS = 7
#: the name of P's coefficient table in the generated files
TABLE = "LN_P"
STEPS = (32, 16, 8, 4, 2, 1)
#: the budget of the model in ln, relative (:func:`model_holds`)
MODEL_BUDGET = Fraction(1, 2**57)
# s² ≤ ((√2 − 1)/(√2 + 1))² = 17 − 12√2 (exact, with √2 > 1.414213562373095), and a margin for
# the rounding of s
_Z_MAX = (17 - 12 * Fraction(1414213562373095, 10**15)) * (1 + Fraction(1, 2**40))


def _f_r(z, dps: int) -> tuple:
    """(f_R(z), f_R'(z)), f_R = Σ_{j≥0} 2z^j/(2j + 3), summed until the terms are below 10^−dps."""
    with mpmath.workdps(dps + 5):
        z = mpmath.mpf(z)
        v = d = mpmath.mpf(0)
        j, term = 0, mpmath.mpf(1)
        while j < 4 or abs(term) > mpmath.mpf(10) ** -(dps + 5):
            term = 2 * z**j / (2 * j + 3)
            v += term
            if j:
                d += j * 2 * z ** (j - 1) / (2 * j + 3)
            j += 1
        return +v, +d


@lru_cache(maxsize=None)
def _coefficients(n: int) -> tuple[float, ...]:
    from ..derive.minimax import remez, rounded

    p, _ = remez(_f_r, 0, mpmath.mpf(_Z_MAX.numerator) / _Z_MAX.denominator, n - 1, 0, dps=40, n=120)
    return rounded(p)


def coefficients() -> tuple[float, ...]:
    """p_0 … p_{NTERMS−1} of P, the minimax polynomial of f_R on [0, z_max] in relative error
    (Remez at 40 digits, :func:`contensou_sym.derive.minimax.remez`), rounded once; R = z·P(z),
    each p_j near the series' 2/(2j + 3) (p_0 three floats above 2/3: the levelled error at z = 0):

    >>> c = coefficients()
    >>> len(c), [round(x * (2 * j + 3) / 2, 5) for j, x in enumerate(c)][:4]
    (7, [1.0, 1.0, 1.0, 1.0])
    >>> c[0] == math.nextafter(math.nextafter(math.nextafter(2 / 3, 1), 1), 1)
    True
    """
    return _coefficients(NTERMS)


def _taylor(n: int) -> list[Fraction]:
    return [Fraction(2, 2 * j + 3) for j in range(n)]


@lru_cache(maxsize=None)
def _model_error(p: tuple[float, ...]) -> Fraction:
    # D = P − T_N (T_N: the first N terms of f_R), on boxes [m − h, m + h] of [0, z_max]:
    # |D(z)| ≤ |D(m)| + |D'(m)|·h + sup|D''|·h²/2, sup|D''| ≤ Σ j(j − 1)|d_j| z_max^(j−2); the tail
    # Σ_{j≥N} 2z^j/(2j + 3) ≤ 2z_max^N/((2N + 3)(1 − z_max)); f_R ≥ f_R(0) = 2/3
    N, boxes = 24, 2048
    d = [Fraction(x) for x in p] + [Fraction(0)] * (N - len(p))
    d = [a - b for a, b in zip(d, _taylor(N))]
    zmax = _Z_MAX
    d2 = sum(j * (j - 1) * abs(c) * zmax ** (j - 2) for j, c in enumerate(d) if j >= 2)
    h = zmax / (2 * boxes)
    worst = Fraction(0)
    for i in range(boxes):
        m = (2 * i + 1) * h
        v = dv = Fraction(0)
        for c in reversed(d):
            dv = dv * m + v
            v = v * m + c
        worst = max(worst, abs(v) + abs(dv) * h + d2 * h * h / 2)
    tail = 2 * zmax**N / ((2 * N + 3) * (1 - zmax))
    return (worst + tail) / Fraction(2, 3)


def model_error() -> Fraction:
    """A bound of |P(z)/f_R(z) − 1| over z ∈ [0, z_max] for the float64 coefficients taken as
    exact (rationals: :func:`_model_error`'s boxes and tail).  Below 2⁻⁵⁰ with seven coefficients:

    >>> e = model_error()
    >>> e < Fraction(1, 2**50), float(e) > 4e-16           # the levelled error of P is 4.6e-16
    (True, True)
    """
    return _model_error(coefficients())


def model_effect() -> Fraction:
    """The model's relative error in ln(1 + f) = s·(2 + R), (2): |δR|/(2 + R) ≤ model_error·R/2 with
    R ≤ z·(2/3)/(1 − z) ≤ z_max·(2/3)/(1 − z_max).

    >>> model_effect() <= MODEL_BUDGET
    True
    """
    return model_error() * _Z_MAX / (3 * (1 - _Z_MAX))


def model_holds() -> bool:
    """The model moves ln by at most 2⁻⁵⁷ of itself (:func:`model_effect`; exact rationals).

    >>> model_holds()
    True
    """
    return model_effect() <= MODEL_BUDGET


def log_statements(x: Node, tag: str) -> tuple[list[tuple[str, Node]], Var]:
    """Statements computing ln x (2⁻⁶³·√½ ≤ x ≤ 1) into ``<tag>_log``; names start with ``tag``.

    Six scalings (1) (a compare and two selections each), then f, s, z = s², R = z·P(z) by two
    Horner chains in z² and the sum (3) with e·ln 2: one division, no libm:

    >>> from contensou_sym.generate.straight_line import operation_count, scalar_lines
    >>> body, out = log_statements(Var("x"), "m1")
    >>> len(body), out, operation_count(body)
    (18, Var(name='m1_log'), {'select': 12, 'compare': 12, '*': 18, '+': 18, '/': 1})

    Run as Python (the same bits as NumPy and C): ln 1 = 0 exactly, and the correctly rounded
    ln(1/2) = −ln 2 and ln 2⁻⁵⁴ (x' = 1: e·ln2_hi + e·ln2_lo):

    >>> code = compile("\\n".join(scalar_lines(body)), "ln", "exec")
    >>> def ln(x):
    ...     env = {"x": x, "LN_P": coefficients()}            # the polynomial's coefficient table
    ...     exec(code, env)
    ...     return env["m1_log"]
    >>> ln(1.0), ln(0.5), ln(2.0**-54), math.isfinite(ln(0.0))
    (0.0, -0.6931471805599453, -37.42994775023705, True)
    >>> with mpmath.workdps(30):
    ...     ln(0.5) == float(mpmath.log(0.5)), ln(2.0**-54) == float(mpmath.log(2.0**-54))
    (True, True)
    """
    body: list[tuple[str, Node]] = []
    xv, ev = x, Const(0.0)
    for i, s in enumerate(STEPS):
        c = xv < SQRT_HALF * 2.0 ** (1 - s)
        body += [(f"{tag}_x{i}", where(c, xv * 2.0**s, xv)), (f"{tag}_e{i}", where(c, ev - float(s), ev))]
        xv, ev = Var(f"{tag}_x{i}"), Var(f"{tag}_e{i}")
    body += _reduced(xv, ev, tag)
    return body, Var(f"{tag}_log")


def _reduced(x: Var, e: Var, tag: str) -> list[tuple[str, Node]]:
    f, s, z, w, R = (Var(f"{tag}_{n}") for n in ("f", "s", "z", "w", "R"))
    even, odd = horner2(coefficient_table(TABLE, coefficients()), z, w)
    return [(f.name, x - 1.0), (s.name, f / (2.0 + f)), (z.name, s * s), (w.name, z * z),
            (R.name, z * (even if odd is None else even + z * odd)),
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
    """The largest relative error of the computed ln x over every float x ∈ [2⁻⁶³·√½, 1] (the
    scalings are exact: the reduced program for every e ∈ [−63, 0], on fine boxes of f where
    e·ln 2 and ln(1 + f) may cancel (e = −1) or ln is small (e = 0), on six boxes elsewhere),
    the model's effect (:func:`model_effect`) included.

    >>> from contensou_sym.generate.rounding import U
    >>> round(relative_bound() / U, 4)                 # under 4 units of 2⁻⁵³
    3.9254

    The computed ln within it at a thousand floats of (0, 1] (against mpmath at 30 digits; the
    largest error seen is two fifths of the bound):

    >>> from contensou_sym.generate.straight_line import scalar_lines
    >>> body, _ = log_statements(Var("x"), "l")
    >>> code = compile("\\n".join(scalar_lines(body)), "ln", "exec")
    >>> worst = 0.0
    >>> with mpmath.workdps(30):
    ...     for x in [i / 1000 for i in range(1, 1000)] + [2.0**-60 * 1.1]:
    ...         env = {"x": x, "LN_P": coefficients()}
    ...         exec(code, env)
    ...         worst = max(worst, abs(env["l_log"] / mpmath.log(x) - 1))
    >>> mpmath.nstr(worst / U, 3), worst <= relative_bound()
    ('1.52', True)
    """
    if not model_holds():
        raise RoundingError("the polynomial of ln(1 + f) is too short")
    model = up(float(model_effect()))
    prog = Program(("x", "e"), tuple(_reduced(Var("x"), Var("e"), "l")), ("l_log",))
    worst = 0.0
    fine = _f_boxes()
    coarse = [(-0.2928932188134524, -0.15), (-0.15, 0.0), (0.0, 0.15), (0.15, 0.2), (0.2, 0.3), (0.3, 0.41421356237309515)]
    for e in range(-63, 1):
        for lo, hi in (fine if e >= -1 else coarse):
            b = analyse(prog, {"x": Interval(min(1.0 + lo, 1.0 + hi), max(1.0 + lo, 1.0 + hi)),
                               "e": Interval.of(float(e))})["l_log"]
            if b.rel is None:
                raise RoundingError(f"ln: no relative bound for f in [{lo}, {hi}], e = {e}")
            worst = max(worst, add_up(b.rel, model))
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
    (9.2936, 9.2936)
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
