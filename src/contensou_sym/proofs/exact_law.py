"""The exact Hertz law (1.3), (1.5) in balls, from its derived closed forms, on three pieces of [0, ∞].

The derivation (:func:`contensou_sym.derive.contact.branches`) gives each quantity X ∈ {F, M} as a
polynomial in k on k ≤ 1 and as A(k)·asin(1/k) + B(k)·sqrt(k² − 1) on k > 1, A and B rational
(:func:`contensou_sym.derive.contact.asin_sqrt_parts`).  The proofs need X and its derivatives on
intervals, in balls, without evaluating across the branch point k = 1 and without the
cancellation of the k > 1 form at large k.  Three pieces, each in a variable in which X is analytic
on the whole closed piece:

* **inner**, k ∈ [0, 1], variable k: the polynomial (F/k for the force: the "reduced" value, so
  that a relative error at k = 0 is a ratio of nonzero numbers);
* **near**, k ∈ [1, K_1], variable y = sqrt(1 − 1/k²) ∈ [0, Y_1]: with asin(1/k) = acos(y) and
  sqrt(k² − 1) = y·k (:func:`contensou_sym.derive.split_ladder.asin_is_acos_y`), k = 1/sqrt(1 − y²),
  X = A(k)·acos(y) + B(k)·y·k is analytic at y = 0 (the square-root branch point of k = 1 is
  absorbed by the variable) and on [0, Y_1] (the singularities of k(y) are y = ±1);
* **far**, k ∈ [K_1, ∞], variable u = 1/k ∈ [0, U_1]: the reduced value G = F or G = kM is
  [N(u)·asin(u) + D(u)·sqrt(1 − u²)]/u^p with N, D polynomials over ℚ, so G = Σ g_j u^j with
  g_j = Σ_i N_i a_{j+p−i} + Σ_i D_i s_{j+p−i} *exact rationals* (a_n, s_n the Taylor
  coefficients of asin u and sqrt(1 − u²)); the coefficients below u^p cancel exactly (checked).
  The tail beyond u^N is bounded rigorously: |a_n| ≤ 1 (a_{2m+1} = C(2m, m)/(4^m (2m + 1)) and
  C(2m, m) ≤ 4^m) and |s_n| ≤ 1 (|C(1/2, m)| ≤ 1/2 for m ≥ 1), so |g_j| ≤ C_G = Σ|N_i| + Σ|D_i|,
  and for |ξ| ≤ b the i-th Taylor coefficient of the tail at ξ is at most C_G times that of
  Σ_{n>N} u^n = u^(N+1)/(1 − u) at u = b (a series with positive coefficients).  N is chosen per
  interval so that the tail is below 2^−(PREC+20).

U_1 = 5/13 and Y_1 = 12/13 = sqrt(1 − U_1²) (K_1 = 13/5): a Pythagorean pair, so the pieces meet
exactly; the far series converges like (5/13)^N.
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache
from math import comb

import sympy as sp
from flint import arb, arb_series, fmpq

from ..derive import contact, split_ladder
from ..derive.calculus import DerivationError
from ..derive.symbols import k
from .ball import PREC, ProofError, ball, upper, working
from .polynomial import Polynomial, polynomial, rational_function

__all__ = ["U1", "Y1", "K1", "U", "Y", "HertzLaw", "ExactSeries", "hertz_law", "asin_coefficients",
           "sqrt_coefficients", "laurent"]

U1 = Fraction(5, 13)
Y1 = Fraction(12, 13)
K1 = 1 / U1
U = sp.Symbol("u", nonnegative=True)   # 1/k on the far piece
Y = split_ladder.Y                      # sqrt(1 − 1/k²) on the near piece
_TAIL_BITS = PREC + 20


def asin_coefficients(n: int) -> list[Fraction]:
    """a_0 … a_{n−1} of asin u = Σ a_j u^j: a_{2m+1} = C(2m, m)/(4^m (2m + 1))."""
    return [Fraction(comb(j - 1, (j - 1) // 2), 4 ** ((j - 1) // 2) * j) if j % 2 else Fraction(0)
            for j in range(n)]


def sqrt_coefficients(n: int) -> list[Fraction]:
    """s_0 … s_{n−1} of sqrt(1 − u²) = Σ s_j u^j: s_{2m} = (−1)^m C(1/2, m)."""
    out = []
    for j in range(n):
        if j % 2:
            out.append(Fraction(0))
            continue
        m, c = j // 2, Fraction(1)
        for i in range(m):  # C(1/2, m) = Π (1/2 − i)/(i + 1)
            c *= (Fraction(1, 2) - i) / (i + 1)
        out.append((-1) ** m * c)
    return out


def _check_series_bounds(a: list[Fraction], s: list[Fraction]) -> None:
    """The bounds the tail uses, on every coefficient computed (they hold for all n: see above)."""
    if any(abs(x) > 1 for x in a) or any(abs(x) > 1 for x in s):
        raise ProofError("a Taylor coefficient of asin or sqrt(1 − u²) exceeds its bound")


class HertzLaw:
    """F (``name="force"``) or M (``"moment"``) of the Hertz contact in balls on the three pieces.

    ``inner(x)``: F/k or M at k = x (a ball or a series in k), k ∈ [0, 1];
    ``near(x)``: X at y = x, y ∈ [0, Y_1];
    ``far(x0, n)``: the series (length n) of F or kM at u = x0 + h, for a ball x0 ⊂ [0, U_1].
    """

    def __init__(self, name: str, n_far: int = 240):
        self.name = name
        inner, _ = contact.branches(name)
        A, B = contact.asin_sqrt_parts(name)
        if not split_ladder.asin_is_acos_y():
            raise DerivationError("asin(1/k) = acos(sqrt(1 - 1/k^2)) does not hold")
        reduced = sp.cancel(inner / k) if name == "force" else inner
        if reduced.has(1 / k) or not sp.sympify(reduced).is_polynomial(k):
            raise DerivationError(f"{name}: the k <= 1 branch is not a polynomial (times k)")
        self.inner_poly = polynomial(reduced, k)
        self.A = rational_function(A, k)
        self.Bk = rational_function(B * k, k)
        # the far piece: G(u) = w·(A(1/u) asin u + B(1/u) sqrt(1 − u²)/u), w = 1 (F) or 1/u (kM)
        w = 1 if name == "force" else 1 / U
        e_asin = sp.expand(w * A.subs(k, 1 / U))
        e_sqrt = sp.expand(w * B.subs(k, 1 / U) / U)
        parts = [laurent(e) for e in (e_asin, e_sqrt)]
        p = max(0, *(-j for part in parts for j in part))
        N, D = ([part.get(i - p, Fraction(0)) for i in range(max(part) + p + 1)] for part in parts)
        # the same function as w·(A(k)·asin(1/k) + B(k)·sqrt(k² − 1)) at k = 1/u (asin_sqrt_parts
        # proved that this rebuilds the branch): with asin(1/k) = asin(u) and sqrt(k² − 1) =
        # sqrt(1 − u²)/u (u > 0) as symbols, a rational identity
        AS, S = sp.symbols("AS S")
        rebuilt = (sum(sp.Rational(c.numerator, c.denominator) * U**i for i, c in enumerate(N)) * AS
                   + sum(sp.Rational(c.numerator, c.denominator) * U**i for i, c in enumerate(D)) * S) / U**p
        same = sp.cancel(rebuilt - w * (A.subs(k, 1 / U) * AS + B.subs(k, 1 / U) * S / U)) == 0
        if not same:
            raise DerivationError(f"{name}: the far form does not rebuild the k > 1 branch")
        total = n_far + p + max(len(N), len(D))
        a, s = asin_coefficients(total), sqrt_coefficients(total)
        _check_series_bounds(a, s)
        self.far_series = ExactSeries.of_products(((N, a), (D, s)), p, n_far, name)

    @property
    def far_coeffs(self) -> list[Fraction]:
        return self.far_series.coeffs

    @property
    def far_bound(self) -> Fraction:
        return self.far_series.bound

    # ---------------------------------------------------------------- the pieces

    def inner(self, x):
        """F/k (force) or M (moment) at k = x ∈ [0, 1]."""
        return self.inner_poly(x)

    def near(self, y):
        """X at y = sqrt(1 − 1/k²) = x ∈ [0, Y_1] (a ball or a series)."""
        kk = (1 - y * y).rsqrt()
        return self.A(kk) * y.acos() + self.Bk(kk) * y

    def far(self, x0: arb, n: int) -> arb_series:
        """Series (length n) of G = F or kM at u = x0 + h, x0 a ball in [−U_1, U_1] (:class:`ExactSeries`)."""
        return self.far_series(x0, n)


class ExactSeries:
    """G(x) = Σ g_j x^j with exact rational ``coeffs`` g_0 … g_{N_max} and a ``bound`` C ≥ |g_j| for
    every j (also beyond N_max): evaluated as the truncated series plus a ball for the tail."""

    def __init__(self, coeffs: list[Fraction], bound: Fraction, name: str = ""):
        self.coeffs, self.bound, self.name = coeffs, bound, name
        with working(PREC):
            self._balls = tuple(arb(fmpq(c.numerator, c.denominator)) for c in coeffs)

    @classmethod
    def of_products(cls, parts, p: int, n: int, name: str = "") -> "ExactSeries":
        """The series of Σ_i P_i(x)·S_i(x)/x^p for polynomials P_i (coefficient lists) and series
        S_i (coefficient lists with |coefficient| ≤ 1): the coefficients below x^p must cancel
        (checked, exactly); the bound is Σ_i Σ_j |P_ij|."""
        bracket = [sum((P[i] * S[j - i] for P, S in parts for i in range(len(P)) if 0 <= j - i < len(S)),
                       Fraction(0)) for j in range(n + p)]
        if any(bracket[j] != 0 for j in range(p)):
            raise DerivationError(f"{name}: the series has a pole at 0")
        return cls(bracket[p:], sum((abs(c) for P, _ in parts for c in P), Fraction(0)), name)

    def terms(self, b: Fraction) -> int:
        """The number of terms N for which the tail on [−b, b] is below 2^−(PREC+20)."""
        if not 0 <= b < 1:
            raise ValueError(f"b must be in [0, 1), got {b}")
        target = Fraction(1, 2**_TAIL_BITS)
        n = 1
        while self.bound * b**n / (1 - b) > target:
            n += 1
            if n >= len(self.coeffs):
                raise ProofError(f"{self.name}: the series needs more than {len(self.coeffs)} terms at {float(b)}")
        return n

    def __call__(self, x0: arb, n: int) -> arb_series:
        """The series (length n) of G at x = x0 + h: the truncated series plus, coefficient by
        coefficient, the ball of the tail, whose j-th Taylor coefficient at any ξ with |ξ| ≤ b is at
        most C times that of Σ_{i≥N} x^i = x^N/(1 − x) at b (b the exact upper bound of |x0|)."""
        b = upper(abs(x0))
        terms = self.terms(b)
        h = arb_series([x0, 1], prec=n)
        out = Polynomial(self._balls[:terms])(h)
        hb = arb_series([ball(b), 1], prec=n)
        majorant = hb**terms * (1 - hb).inv() * ball(self.bound)
        unit = arb(0, 1)
        return out + arb_series([c.abs_upper() * unit for c in majorant.coeffs()], prec=n)


def laurent(e: sp.Expr, var: sp.Symbol = U) -> dict[int, Fraction]:
    """{exponent: coefficient} of a Laurent polynomial in ``var`` over ℚ."""
    out: dict[int, Fraction] = {}
    for term in sp.Add.make_args(sp.expand(e)):
        c, j = term.as_coeff_exponent(var)
        if c.has(var) or not j.is_Integer or not sp.sympify(c).is_Rational:
            raise DerivationError(f"{e} is not a Laurent polynomial in {var} over Q")
        out[int(j)] = out.get(int(j), Fraction(0)) + Fraction(int(c.p), int(c.q))
    return out


@lru_cache(maxsize=None)
def hertz_law(name: str) -> HertzLaw:
    """The :class:`HertzLaw` of ``name`` (built once per process)."""
    return HertzLaw(name)
