"""An enclosure [lo, hi] of max |e| over a union of intervals, by subdivision and Taylor bounds in balls.

The error e is given on *pieces*: intervals [s_0, s_1] of a variable s in which e is analytic on
the closed interval, with a function returning the Arb power series of e at a ball (the
coefficients enclose e^(j)(ξ)/j! for every ξ of the ball).  On a subinterval [a, b] with midpoint
m and half-width r, Taylor's theorem with the Lagrange remainder gives, for every s in [a, b],

    |e(s)| ≤ Σ_{j<n} |e_j(m)| r^j + |c_n| r^n,

e_j(m) the coefficients at the point m (balls of tiny radius: the values of e and its
derivatives at m, computed at the working precision) and c_n the n-th coefficient at the ball
[a, b] (it encloses e^(n)(η)/n! for every η there).  This Taylor bound U is tight to O(r²) at a
maximum (where e'(m) = O(r)), and its only interval overestimation is in the remainder, r^n times
the width of c_n: the derivatives' cancellation (e = R/X − 1 with R ≈ X) is computed at points,
where the balls are tiny.  The smaller of U and the enclosure of e over the ball (the constant
coefficient at [a, b]) is kept: a piece on which e is not smooth up to an end (the uniform
pressure's logarithm at k = 1) gives only that enclosure there.  The *lower* bound is |e(m)|
itself (the lower end of its ball), and |e| at the ends of every piece.

Best-first search: the subinterval of largest U is split in two until U_max − lo ≤ (tol/2)·U_max,
lo the largest lower bound found; then every subinterval not discarded (U ≥ lo) is kept, and
their union contains every point where |e| reaches lo — in particular where the maximum lies.
The result is an :class:`Enclosure`: lo ≤ max |e| ≤ hi, the sign of e there, the k where it may
lie, and the count of ball evaluations (the proof's cost, a deterministic number).
"""

from __future__ import annotations

import heapq
import time
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable, Sequence

from flint import arb, arb_series, fmpq

from .ball import PREC, ProofError, lower, upper, working

__all__ = ["Piece", "Enclosure", "enclose_max", "ORDER", "REL_TOL"]

#: Taylor order n of the bound (the series of e at a point has n terms, at a ball n + 1)
ORDER = 12
#: the enclosures are made tight to this relative width: hi − lo ≤ REL_TOL · hi (the issue asks 1e−9)
REL_TOL = Fraction(1, 10**10)
#: give up (ProofError) beyond this many ball evaluations or below this subinterval width
MAX_EVALUATIONS = 400_000
MIN_WIDTH = Fraction(1, 2**110)
INF = float("inf")   # the bound of a subinterval on which the balls are not finite (it is split)


def interval_ball(a: Fraction, b: Fraction) -> arb:
    """A ball containing [a, b] (exact rational ends), at the working precision."""
    lo, hi = arb(fmpq(a.numerator, a.denominator)), arb(fmpq(b.numerator, b.denominator))
    return lo.union(hi)


@dataclass(frozen=True)
class Piece:
    """e on s ∈ [lo, hi]: ``series(a, b, n)`` is the Arb series (length n) of e at a ball containing
    [a, b] ⊂ [lo, hi] (a = b: at the point); ``k_of(a, b)`` the (k_lo, k_hi) of [a, b], None for ∞."""

    name: str
    lo: Fraction
    hi: Fraction
    series: Callable[[Fraction, Fraction, int], arb_series]
    k_of: Callable[[Fraction, Fraction], tuple]


@dataclass(frozen=True)
class Enclosure:
    """lo ≤ max |e| ≤ hi (exact rationals); ``sign`` of e at the maximum (0 when the candidates have
    both signs, as at the levelled extrema of a minimax law); ``k_intervals`` the k-intervals
    (k_lo, k_hi), k_hi None for ∞, whose union holds every point where |e| ≥ lo, hence every
    maximiser; ``k`` their hull; ``evaluations`` the count of ball evaluations (the proof's cost,
    deterministic) and ``seconds`` the processor time the proof took where it was made (for the
    record only)."""

    lo: Fraction
    hi: Fraction
    sign: int
    k_intervals: tuple
    evaluations: int
    pieces: tuple = field(default=())
    seconds: float = 0.0

    @property
    def width(self) -> Fraction:
        """(hi − lo)/hi: the relative width of the enclosure."""
        return (self.hi - self.lo) / self.hi if self.hi else Fraction(0)

    @property
    def k(self) -> tuple:
        """(k_lo, k_hi): the hull of :attr:`k_intervals` (k_hi None for ∞)."""
        his = [kh for _, kh in self.k_intervals]
        return (min(kl for kl, _ in self.k_intervals), None if None in his else max(his))

    @property
    def signed(self) -> tuple[Fraction, Fraction]:
        """The enclosure of the signed error at its maximum, sign·[lo, hi] (sign ≠ 0)."""
        if not self.sign:
            raise ValueError("the sign of the error at its maximum is not decided")
        return (self.lo, self.hi) if self.sign > 0 else (-self.hi, -self.lo)


def _coefficient(s: arb_series, j: int) -> arb:
    cs = s.coeffs()
    return cs[j] if j < len(cs) else arb(0)


def _bound(piece: Piece, a: Fraction, b: Fraction, order: int) -> tuple[Fraction, Fraction, int]:
    """(U, L, sign) on [a, b]: the Taylor upper bound of |e|, |e(m)| from below, and the sign of e
    on [a, b] if it is constant there (|e(s) − e(m)| ≤ U − |e(m)| < |e(m)|), else 0."""
    m = (a + b) / 2
    r = arb(fmpq(((b - a) / 2).numerator, ((b - a) / 2).denominator))
    at_m = piece.series(m, m, order)
    try:
        on_ab = piece.series(a, b, order + 1)
    except (ValueError, ZeroDivisionError):  # a ball of a denominator holds 0: no bound yet
        return INF, lower(abs(_coefficient(at_m, 0))), 0
    e0 = _coefficient(at_m, 0)
    spread = arb(0)                      # bounds |e(s) − e(m)| on [a, b]
    rj = arb(1)
    for j in range(1, order + 1):
        rj *= r
        c = _coefficient(at_m, j) if j < order else _coefficient(on_ab, order)
        spread += abs(c) * rj
    whole = _coefficient(on_ab, 0)       # e over the whole ball (a zeroth-order enclosure)
    direct = abs(whole)
    if not spread.is_finite():           # no Taylor bound (a piece may give only the enclosure)
        if not direct.is_finite():
            return INF, lower(abs(e0)), 0
        sign = 1 if whole > 0 else (-1 if whole < 0 else 0)
        return upper(direct), lower(abs(e0)), sign
    U = upper(abs(e0) + spread)
    if direct.is_finite():
        U = min(U, upper(direct))
    L = lower(abs(e0))
    constant_sign = L > upper(spread)
    sign = (1 if e0 > 0 else -1) if constant_sign else 0
    return U, L, sign


def _clusters(live: list) -> list:
    """The live subintervals (a, b, piece index, sign), merged per piece where they touch or nearly
    (gap ≤ the sum of the two widths)."""
    out: list[list] = []
    for a, b, i, _ in sorted(live, key=lambda w: (w[2], w[0])):
        if out and out[-1][2] == i and a - out[-1][1] <= (out[-1][1] - out[-1][0]) + (b - a):
            out[-1][1] = max(out[-1][1], b)
        else:
            out.append([a, b, i])
    return out


def enclose_max(pieces: Sequence[Piece], order: int = ORDER, rel_tol: Fraction = REL_TOL,
                initial: int = 16) -> Enclosure:
    """The :class:`Enclosure` of max |e| over the union of ``pieces`` (see the module docstring)."""
    t_start = time.process_time()
    heap: list = []
    count = 0
    lo = Fraction(0)
    with working(PREC, order + 2):
        def push(piece_index: int, a: Fraction, b: Fraction) -> None:
            nonlocal count, lo
            U, L, sign = _bound(pieces[piece_index], a, b, order)
            count += 2
            lo = max(lo, L)
            heapq.heappush(heap, (-U, a, b, piece_index, sign))

        for p in pieces:  # the ends of the pieces: lower bounds (a maximum may sit at an end)
            for end in (p.lo, p.hi):
                try:
                    value = _coefficient(p.series(end, end, 1), 0)
                except (ValueError, ZeroDivisionError):
                    continue
                count += 1
                if value.is_finite():
                    lo = max(lo, lower(abs(value)))
        for i, p in enumerate(pieces):
            step = (p.hi - p.lo) / initial
            for j in range(initial):
                push(i, p.lo + j * step, p.lo + (j + 1) * step)
        while True:
            negU, a, b, i, _ = heap[0]
            U = -negU
            if U != INF and U - lo <= rel_tol / 2 * U:
                break
            if count > MAX_EVALUATIONS or b - a < MIN_WIDTH:
                raise ProofError(f"the enclosure of the maximum did not reach a relative width of "
                                 f"{float(rel_tol):g} ({count} evaluations; [{float(lo)!r}, {float(U)!r}] "
                                 f"on {pieces[i].name} [{float(a)}, {float(b)}])")
            heapq.heappop(heap)
            m = (a + b) / 2
            push(i, a, m)
            push(i, m, b)
        hi = -heap[0][0]
        live = [(a, b, i, sign) for negU, a, b, i, sign in heap if -negU >= lo]
        ks = tuple(pieces[i].k_of(a, b) for a, b, i in _clusters(live))
    signs = {sign for *_, sign in live}
    sign = signs.pop() if len(signs) == 1 else 0
    return Enclosure(lo, hi, sign, ks, count, tuple(p.name for p in pieces), time.process_time() - t_start)
