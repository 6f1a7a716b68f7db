"""A-priori bounds on the rounding error of a straight-line float64 program (:mod:`.straight_line`).

For inputs in a box (each an interval of floats) the analysis follows the program node by node
and keeps, for every value, an interval enclosing its exact value (the program run in exact real
arithmetic, coefficients as the float64 numbers printed) and bounds on the distance of the
computed float64 value from it: absolute ``e`` and, where the exact value keeps one sign, relative
``ρ`` (|computed − exact| ≤ ρ |exact|).  The standard model of IEEE-754 arithmetic, rounding to
nearest with unit roundoff u = 2⁻⁵³: fl(a ∘ b) = (a ∘ b)(1 + δ), |δ| ≤ u, for ∘ ∈ {+, −, ×, ÷,
sqrt} when the result is normal, plus an absolute η ≤ 2⁻¹⁰⁷⁴ where a product or quotient may be
subnormal (sums of floats are exact there).  The rules, with â = a(1 + α), b̂ = b(1 + β),
|α| ≤ ρ_a, |β| ≤ ρ_b:

* a·b: (1 + ρ_a)(1 + ρ_b)(1 + u) − 1; a/b: (1 + ρ_a)/(1 − ρ_b)·(1 + u) − 1; a product by a power
  of two is exact (no rounding) where it cannot be subnormal;
* sqrt(a): |sqrt(1 + α) − 1| ≤ ρ_a/(2 − ρ_a), then the rounding;
* a ± b: e_a + e_b, relative (e_a + e_b)/min|a ± b| where the exact sum keeps away from 0, and
  for terms of one sign also max(ρ_a, ρ_b) (the smaller is kept), then the rounding; a difference
  of two exact floats within a factor 2 of each other is exact (Sterbenz);
* an operation on two exact numbers whose float result is the exact one (checked in rationals)
  is exact; adding 0 or multiplying by 0 (exact) is exact;
* min, max are 1-Lipschitz: the larger absolute error; a comparison must be decided on the box
  (the cover is cut at every constant a program compares with), and a selection follows the
  branch it takes.

Each bound holds for the whole box: the enclosures and the bounds are computed in float64 interval
arithmetic, every result moved one float outwards (``math.nextafter``; the basic operations are
correctly rounded, so the exact result lies within one float of the computed one), and a box is
small enough (the callers cover their domains by many) that the
slack of taking maxima and minima over it stays small.  Higher-order terms are kept, not dropped.

An input that is itself computed (its error a bound δ) enters best through :func:`slopes`: the
program run on the exact input (its box widened by δ) has the rounding error :func:`analyse`
bounds, and the exact program moves by at most max|∂/∂input|·δ over the widened box (the mean
value theorem), a bound that sees the cancellations between the terms of the derivative which
the absolute rules cannot.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction
from typing import Mapping

from .straight_line import Bin, Call, Const, Node, Program, Var, Where

__all__ = ["Interval", "Bound", "analyse", "slopes", "U", "ETA", "RoundingError", "up", "down", "add_up", "mul_up",
           "div_up"]

U = 2.0**-53
ETA = 2.0**-1074
_NORMAL = 2.0**-1022


class RoundingError(ArithmeticError):
    """The analysis cannot bound a value on the box (an undecided comparison, a division by an
    interval containing 0, ...).

    >>> x = Var("x")
    >>> analyse(Program(("x",), (("y", Where(x < 1.5, x, Const(1.0))),), ("y",)), {"x": Interval(1.0, 2.0)})
    Traceback (most recent call last):
        ...
    contensou_sym.generate.rounding.RoundingError: comparison < not decided on the box
    >>> issubclass(RoundingError, ArithmeticError)
    True
    """


def up(x: float) -> float:
    """The next float above x (a rigorous upper bound of a correctly rounded result x).

    >>> up(1.0) == 1 + 2.0**-52, up(0.0) == 2.0**-1074               # one ulp; the least subnormal
    (True, True)
    """
    return math.nextafter(x, math.inf)


def down(x: float) -> float:
    """The next float below x.

    >>> down(1.0) == 1 - 2.0**-53, down(-0.0) == -2.0**-1074
    (True, True)
    """
    return math.nextafter(x, -math.inf)


def add_up(*xs: float) -> float:
    """x₁ + … + x_n rounded up (each partial sum moved one float up): ≥ the exact sum of the floats.

    >>> from fractions import Fraction
    >>> s = add_up(0.1, 0.2)
    >>> s, 0.1 + 0.2, Fraction(s) >= Fraction(0.1) + Fraction(0.2)
    (0.3000000000000001, 0.30000000000000004, True)
    >>> add_up(1.0, 2.0), add_up()                       # moved up even where the sum is exact
    (3.0000000000000004, 0.0)
    """
    out = 0.0
    for x in xs:
        out = up(out + x)
    return out


def mul_up(a: float, b: float) -> float:
    """a·b rounded up, a, b ≥ 0.

    >>> from fractions import Fraction
    >>> mul_up(0.1, 3.0), 0.1 * 3.0, Fraction(mul_up(0.1, 3.0)) >= 3 * Fraction(0.1)
    (0.3000000000000001, 0.30000000000000004, True)
    """
    return up(a * b)


def div_up(a: float, b: float) -> float:
    """a/b rounded up, a ≥ 0, b > 0.

    >>> div_up(1.0, 3.0), 1.0 / 3.0                     # fl(1/3) < 1/3, the next float above it
    (0.33333333333333337, 0.3333333333333333)
    """
    return up(a / b)


@dataclass(frozen=True)
class Interval:
    """[lo, hi], floats; each operation's result moved one float outwards, so that it encloses the
    exact result for every pair of points of the operands.

    >>> from fractions import Fraction
    >>> s = Interval.of(0.1) + Interval.of(0.2)
    >>> s, s.lo <= Fraction(0.1) + Fraction(0.2) <= s.hi
    (Interval(lo=0.3, hi=0.3000000000000001), True)
    >>> Interval(1.0, 2.0) * Interval(-1.0, 3.0)           # [−2, 6], moved out
    Interval(lo=-2.0000000000000004, hi=6.000000000000001)
    >>> r = Interval.of(2.0).sqrt()
    >>> r, Fraction(r.lo)**2 <= 2 <= Fraction(r.hi)**2
    (Interval(lo=1.414213562373095, hi=1.4142135623730954), True)
    >>> Interval(-1.0, 3.0).mag(), Interval(-1.0, 3.0).mig(), Interval(2.0, 3.0).mig()
    (3.0, 0.0, 2.0)
    >>> Interval.of(1.0) / Interval(-1.0, 1.0)
    Traceback (most recent call last):
        ...
    contensou_sym.generate.rounding.RoundingError: division by an interval containing 0
    """

    lo: float
    hi: float

    @staticmethod
    def of(lo, hi=None) -> "Interval":
        lo = float(lo)
        return Interval(lo, float(hi) if hi is not None else lo)

    def mag(self) -> float:
        return max(abs(self.lo), abs(self.hi))

    def mig(self) -> float:
        """min |x| over the interval (0 if it contains 0)."""
        if self.lo <= 0 <= self.hi:
            return 0.0
        return min(abs(self.lo), abs(self.hi))

    def __add__(self, o):
        return Interval(down(self.lo + o.lo), up(self.hi + o.hi))

    def __neg__(self):
        return Interval(-self.hi, -self.lo)

    def __sub__(self, o):
        return self + (-o)

    def __mul__(self, o):
        ps = [(self.lo, o.lo), (self.lo, o.hi), (self.hi, o.lo), (self.hi, o.hi)]
        return Interval(min(down(a * b) for a, b in ps), max(up(a * b) for a, b in ps))

    def __truediv__(self, o):
        if o.lo <= 0 <= o.hi:
            raise RoundingError("division by an interval containing 0")
        qs = [(self.lo, o.lo), (self.lo, o.hi), (self.hi, o.lo), (self.hi, o.hi)]
        return Interval(min(down(a / b) for a, b in qs), max(up(a / b) for a, b in qs))

    def sqrt(self):
        if self.lo < 0:
            raise RoundingError("square root of an interval reaching below 0")
        return Interval(max(0.0, down(math.sqrt(self.lo))), up(math.sqrt(self.hi)))


@dataclass(frozen=True)
class Bound:
    """The exact value's enclosure, and the computed value's absolute and relative distance from
    it (``rel`` None where the exact value may be 0); ``exact``: computed = exact value.

    An input x ∈ [1, 2] computed to within u = 2⁻⁵³ relative: its square is within
    (1 + u)²(1 + u) − 1 ≈ 3u.

    >>> x = Var("x")
    >>> xin = Bound(Interval(1.0, 2.0), 2 * U, U)
    >>> b = analyse(Program(("x",), (("y", x * x),), ("y",)), {"x": xin})["y"]
    >>> b.exact, round(b.rel / U, 6)
    (False, 3.0)
    """

    value: Interval
    abs: float
    rel: float | None
    exact: bool = False


def _rel_of(value: Interval, e: float) -> float | None:
    m = value.mig()
    return None if m == 0 else div_up(e, m)


def _rounded(value: Interval, pre_abs: float, pre_rel: float | None, can_be_subnormal: bool) -> Bound:
    """The bound after one rounding of a value whose distance from the exact one, before the
    rounding, is at most ``pre_abs`` and (when not None) ``pre_rel`` relative: both paths are
    followed and the smaller bound of each kind kept."""
    e = add_up(pre_abs, mul_up(U, add_up(value.mag(), pre_abs)))
    rel = _rel_of(value, e)
    if pre_rel is not None:
        rho = add_up(pre_rel, U, mul_up(pre_rel, U))
        e = min(e, mul_up(rho, value.mag()))
        rel = rho if rel is None else min(rel, rho)
    if can_be_subnormal:
        e = add_up(e, ETA)
        rel = _rel_of(value, e)
    return Bound(value, e, rel)


def _power_of_two(c: float) -> bool:
    m, _ = math.frexp(abs(c))
    return c != 0 and m == 0.5


def _may_be_subnormal(v: Interval) -> bool:
    return v.mig() < _NORMAL


def _decided(op: str, A: Interval, B: Interval) -> bool:
    true = {"<=": A.hi <= B.lo, "<": A.hi < B.lo, ">=": A.lo >= B.hi, ">": A.lo > B.hi}[op]
    false = {"<=": A.lo > B.hi, "<": A.lo >= B.hi, ">=": A.hi < B.lo, ">": A.hi <= B.lo}[op]
    if not (true or false):
        raise RoundingError(f"comparison {op} not decided on the box")
    return true


def analyse(program: Program, box: Mapping[str, "Interval | Bound"], calls: Mapping | None = None) -> dict[str, Bound]:
    """The bound of every value of ``program`` for inputs in ``box``: an :class:`Interval` of exact
    floats, or a :class:`Bound` (a computed input: its exact value's enclosure and its errors).
    ``calls`` maps a further function (a macro such as ``log``) to its rule: (argument bounds) →
    the result's bound.

    For exact inputs x, y ∈ [1, 2]: x·y, x + y and x/y are rounded once (u), x − y is exact
    (Sterbenz: y/2 ≤ x ≤ 2y), as is 2x:

    >>> x, y = Var("x"), Var("y")
    >>> prog = Program(("x", "y"), (("p", x * y), ("s", x + y), ("q", x / y), ("d", x - y), ("t", 2.0 * x)), ())
    >>> b = analyse(prog, {"x": Interval(1.0, 2.0), "y": Interval(1.0, 2.0)})
    >>> [round(b[n].rel / U, 6) for n in "psq"], b["d"].exact, b["t"].exact
    ([1.0, 1.0, 1.0], True, True)

    S = sqrt((k − 1)(k + 1)) on k ∈ [5/4, 3/2]: k − 1 exact (Sterbenz), k + 1 and the product
    rounded (2u), the square root halving that and rounding once more: 2u.

    >>> from contensou_sym.generate.straight_line import sqrt
    >>> k = Var("k")
    >>> S = Program(("k",), (("S", sqrt((k - 1.0) * (k + 1.0))),), ("S",))
    >>> round(analyse(S, {"k": Interval(1.25, 1.5)})["S"].rel / U, 6)
    2.0
    """
    env: dict[str, Bound] = {name: (iv if isinstance(iv, Bound) else Bound(iv, 0.0, 0.0, True))
                             for name, iv in box.items()}

    def node(e: Node) -> Bound:
        if isinstance(e, Var):
            return env[e.name]
        if isinstance(e, Const):
            return Bound(Interval.of(e.value), 0.0, 0.0, True)
        if isinstance(e, Bin):
            return _binary(e.op, node(e.a), node(e.b), e)
        if isinstance(e, Call):
            args = [node(x) for x in e.args]
            if e.fn == "sqrt":
                (a,) = args
                v = a.value.sqrt()
                if a.exact:
                    return _rounded(v, 0.0, 0.0, False)
                if a.rel is None or a.rel >= 1:
                    raise RoundingError("square root of a value without a relative bound")
                pre = div_up(a.rel, down(2 - a.rel))
                return _rounded(v, mul_up(pre, v.mag()), pre, False)
            if e.fn in ("min", "max"):
                a, b = args
                pick = min if e.fn == "min" else max
                v = Interval(pick(a.value.lo, b.value.lo), pick(a.value.hi, b.value.hi))
                if a.exact and b.exact and (a.value.hi <= b.value.lo or b.value.hi <= a.value.lo):
                    first = a.value.hi <= b.value.lo          # one side on the whole box
                    return (a if first else b) if e.fn == "min" else (b if first else a)
                err = max(a.abs, b.abs)
                return Bound(v, err, _rel_of(v, err), a.exact and b.exact and err == 0)
            if calls and e.fn in calls:
                return calls[e.fn][0](*args)
            raise RoundingError(f"no rule for {e.fn}")
        if isinstance(e, Where):
            a, b = node(e.cond.a), node(e.cond.b)
            if not (a.exact and b.exact):
                raise RoundingError("a comparison of rounded values")
            return node(e.a) if _decided(e.cond.op, a.value, b.value) else node(e.b)
        raise RoundingError(f"no rule for {e!r}")

    def _binary(op: str, a: Bound, b: Bound, e: Bin) -> Bound:
        if a.exact and b.exact and a.value.lo == a.value.hi and b.value.lo == b.value.hi:
            # two exact numbers: the operation is exact when the float result is the exact one
            x, y = a.value.lo, b.value.lo
            r = {"+": x + y, "-": x - y, "*": x * y, "/": x / y if y else math.nan}[op]
            fx, fy = Fraction(x), Fraction(y)
            exact = {"+": fx + fy, "-": fx - fy, "*": fx * fy, "/": fx / fy if y else None}[op]
            if exact is not None and math.isfinite(r) and Fraction(r) == exact:
                return Bound(Interval(r, r), 0.0, 0.0, True)
        for zero, other in ((a, b), (b, a)):  # x ± 0 and 0 + x are x; x·0 is 0 (x finite)
            if zero.exact and zero.value.lo == zero.value.hi == 0.0:
                if op == "+" or (op == "-" and zero is b):
                    return other
                if op == "-":
                    return Bound(-other.value, other.abs, other.rel, other.exact)
                if op == "*":
                    return Bound(Interval(0.0, 0.0), 0.0, 0.0, True)
        if op in "+-":
            v = a.value + b.value if op == "+" else a.value - b.value
            if a.exact and b.exact:
                sterbenz = (op == "-" and a.value.lo > 0 and b.value.lo > 0 and 2 * a.value.lo >= b.value.hi
                            and a.value.hi <= 2 * b.value.lo)
                zero = (isinstance(e.a, Const) and e.a.value == 0) or (isinstance(e.b, Const) and e.b.value == 0)
                if sterbenz or zero:
                    return Bound(v, 0.0, 0.0, True)
            bb = b.value if op == "+" else -b.value
            same = (a.value.lo >= 0 and bb.lo >= 0) or (a.value.hi <= 0 and bb.hi <= 0)
            rel = max(a.rel, b.rel) if same and a.rel is not None and b.rel is not None else None
            return _rounded(v, add_up(a.abs, b.abs), rel, False)
        if op == "*":
            v = a.value * b.value
            for c, other in ((e.a, b), (e.b, a)):
                if isinstance(c, Const) and _power_of_two(c.value) and not _may_be_subnormal(v):
                    return Bound(v, mul_up(abs(c.value), other.abs), other.rel, other.exact)
            sub = _may_be_subnormal(v) and v.mag() > 0
            pre = add_up(mul_up(a.value.mag(), b.abs), mul_up(b.value.mag(), a.abs), mul_up(a.abs, b.abs))
            rel = add_up(a.rel, b.rel, mul_up(a.rel, b.rel)) if a.rel is not None and b.rel is not None else None
            return _rounded(v, pre, rel, sub)
        if op == "/":
            v = a.value / b.value
            sub = _may_be_subnormal(v) and v.mag() > 0
            if b.rel is None or b.rel >= 1:
                raise RoundingError("division by a value without a relative bound")
            m = down(b.value.mig() - b.abs)
            if m <= 0:
                raise RoundingError("division by a value that may vanish")
            pre = div_up(add_up(a.abs, mul_up(v.mag(), b.abs)), m)
            rel = div_up(add_up(a.rel, b.rel), down(1 - b.rel)) if a.rel is not None else None
            return _rounded(v, pre, rel, sub)
        raise RoundingError(f"no rule for {op}")

    out = dict(env)
    for name, e in program.body:
        env[name] = node(e)
        out[name] = env[name]
    return out


def slopes(program: Program, box: Mapping[str, Interval], wrt: str,
           calls: Mapping | None = None) -> dict[str, tuple[Interval, Interval]]:
    """(value, d value/d ``wrt``) enclosures of every value of the exact-arithmetic program over the
    box (forward differentiation in interval arithmetic): by the mean value theorem the exact
    program moves by at most max|slope|·|δ| when the input ``wrt`` moves by δ within the box.
    ``calls[name][1]`` gives a further function's (value, slope) from its argument's.

    >>> x = Var("x")
    >>> slopes(Program(("x",), (("y", x * x),), ("y",)), {"x": Interval(1.0, 2.0)}, "x")["y"]   # ⊇ ([1, 4], [2, 4])
    (Interval(lo=0.9999999999999999, hi=4.000000000000001), Interval(lo=1.9999999999999996, hi=4.000000000000002))
    """
    zero = Interval(0.0, 0.0)
    env = {name: (iv, Interval(1.0, 1.0) if name == wrt else zero) for name, iv in box.items()}

    def hull(a: Interval, b: Interval) -> Interval:
        return Interval(min(a.lo, b.lo), max(a.hi, b.hi))

    def node(e: Node) -> tuple[Interval, Interval]:
        if isinstance(e, Var):
            return env[e.name]
        if isinstance(e, Const):
            return Interval.of(e.value), zero
        if isinstance(e, Bin):
            (A, sa), (B, sb) = node(e.a), node(e.b)
            if e.op == "+":
                return A + B, sa + sb
            if e.op == "-":
                return A - B, sa - sb
            if e.op == "*":
                return A * B, sa * B + A * sb
            Q = A / B
            return Q, (sa - Q * sb) / B
        if isinstance(e, Call):
            args = [node(x) for x in e.args]
            if e.fn == "sqrt":
                ((A, sa),) = args
                R = A.sqrt()
                return R, sa / (R + R)
            if e.fn in ("min", "max"):
                (A, sa), (B, sb) = args
                pick = min if e.fn == "min" else max
                v = Interval(pick(A.lo, B.lo), pick(A.hi, B.hi))
                if A.hi <= B.lo:
                    return v, (sa if e.fn == "min" else sb)
                if B.hi <= A.lo:
                    return v, (sb if e.fn == "min" else sa)
                return v, hull(sa, sb)
            if calls and e.fn in calls:
                return calls[e.fn][1](*args)
            raise RoundingError(f"no slope rule for {e.fn}")
        if isinstance(e, Where):
            (A, _), (B, _) = node(e.cond.a), node(e.cond.b)
            return node(e.a) if _decided(e.cond.op, A, B) else node(e.b)
        raise RoundingError(f"no slope rule for {e!r}")

    out = {}
    for name, e in program.body:
        env[name] = node(e)
        out[name] = env[name]
    return out
