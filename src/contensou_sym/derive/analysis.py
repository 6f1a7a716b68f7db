"""Behaviour of F(k), M(k), M_h(k) at k = 1 and their series at k = 0 and k = ∞ (section 1).

Everything is computed from the ``Piecewise`` results of :mod:`contact` (no closed form is typed
in here); each quantity is

    inner(k)                        k ≤ 1   (a polynomial in k),
    outer(k) = A(k)·asin(1/k) + B(k)·sqrt(k² − 1)   k > 1   (A, B rational in k).

**At k = 1.**  Put k = 1 + e², e = sqrt(k − 1) > 0.  For k > 1

    asin(1/k) = π/2 − atan(sqrt(k² − 1)),   sqrt(k² − 1) = e·sqrt(2 + e²),

so D(e) = outer − inner, the difference between the k > 1 branch and the analytic continuation
of the k ≤ 1 polynomial, is analytic in e: a Puiseux series D = Σ d_m (k − 1)^(m/2).  An even
term d_{2i}(k − 1)^i makes the i-th derivative jump by i!·d_{2i}; an odd term d_{2i+1}(k − 1)^(i+1/2)
leaves the derivatives up to the i-th continuous and sends the (i+1)-th to ±∞ like
(k − 1)^(−1/2) from the right.  For the three quantities all even d_m vanish (the k ≤ 1 branch is
exactly (π/2)·A(k)), so no derivative has a finite non-zero jump: the first discontinuous one
blows up.  Found: F and M are C² (d_5 = ±4√2/5), M_h is C³ (d_7 = 8√2/35).

**At k = ∞.**  With w = 1/k, the binomial series (1 − w²)^(±1/2) = Σ binom(±1/2, j)(−w²)^j give
asin(w) = Σ_j (1/2)_j/(j!(2j+1)) w^(2j+1) (termwise integral of (1 − w²)^(−1/2)) and
sqrt(k² − 1) = k·Σ_j (−1)^j binom(1/2, j) w^(2j).  Multiplying by the finitely many monomials of
A and B and re-indexing gives the general coefficient as (1/2)_j/j! times a rational function of j.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache, wraps
from typing import Callable

import sympy as sp

from ..base import args as _args
from . import closed_forms, contact
from .uniform import disk_terminal_ratio
from .calculus import DerivationError, is_zero
from .symbols import e_k1 as e
from .symbols import j_index as j
from .symbols import k
from .symbols import w_inf as w

__all__ = [
    "one_sided_limits",
    "jump",
    "smoothness_class",
    "leading_singular_term",
    "singularity_explanation",
    "series_at_zero",
    "series_at_infinity",
    "GeneralTerm",
    "general_term_at_infinity",
    "inner_polynomial",
    "terms_at_infinity",
    "mpmath_branches",
    "disk_terminal_ratio",
]

_MAX_PUISEUX_ORDER = 48  # far beyond the leading term of any quantity here


# ---------------------------------------------------------------- input checks -----------------

def _branches(quantity: str) -> tuple[sp.Expr, sp.Expr]:
    """(inner, outer) of ``quantity``; ValueError for an unknown name (from contact.quantity)."""
    return contact.branches(quantity)


def _checks_quantity(fn: Callable) -> Callable:
    """``fn`` with its first argument, the quantity's name, checked before anything is cached.

    An lru_cache'd function hashes its arguments first, so a list would raise TypeError there.
    """
    @wraps(fn)
    def checked(quantity, *args):
        if not isinstance(quantity, str) or quantity not in contact.QUANTITIES:
            contact.quantity(quantity)  # raises the ValueError naming the argument
        return fn(quantity, *args)
    return checked


# ---------------------------------------------------------------- the k ≤ 1 branch as a polynomial -

def inner_polynomial(quantity: str) -> sp.Poly:
    """The k ≤ 1 branch of ``quantity`` as a ``Poly`` in k (DerivationError if it is not one).

    >>> inner_polynomial("force")
    Poly(-3*pi/32*k**3 + 3*pi/8*k, k, domain='QQ[pi]')
    """
    inner, _ = _branches(quantity)
    if not inner.is_polynomial(k):
        raise DerivationError(f"{quantity}: the k ≤ 1 branch {inner} is not a polynomial in k")
    return sp.Poly(sp.expand(inner), k)


@_checks_quantity
@lru_cache(maxsize=None)
def mpmath_branches(quantity: str) -> tuple[Callable, Callable]:
    """(inner, outer) of ``quantity`` as mpmath functions of k (for numeric cross-checks).

    >>> import mpmath
    >>> inner, outer = mpmath_branches("force")
    >>> mpmath.nstr(outer(mpmath.mpf(2)), 12)
    '0.974278579257'
    """
    return closed_forms.branch_callables(quantity)[:2]


# ---------------------------------------------------------------- k = 1: Puiseux expansion -----

@lru_cache(maxsize=1)
def _unfolding_identities() -> None:
    """Check, for k = 1 + e² (e > 0), the two rewrites that make D(e) analytic at e = 0.

    (i) asin(1/k) + atan(sqrt(k² − 1)) = π/2 for k > 1: the derivative in k vanishes and the
        value at k = 2 is π/6 + π/3;  (ii) sqrt(k² − 1) = e·sqrt(2 + e²) (k² − 1 = e²(2 + e²)).
    """
    lhs = sp.asin(1 / k) + sp.atan(sp.sqrt(k**2 - 1))
    if not (is_zero(sp.diff(lhs, k)) and is_zero(lhs.subs(k, 2) - sp.pi / 2)):
        raise DerivationError("asin(1/k) = π/2 − atan(sqrt(k² − 1)) fails for k > 1")
    if not is_zero(sp.sqrt(k**2 - 1).subs(k, 1 + e**2) - e * sp.sqrt(2 + e**2)):
        raise DerivationError("sqrt(k² − 1) ≠ e·sqrt(2 + e²) at k = 1 + e²")


def _difference_in_e(quantity: str) -> sp.Expr:
    """D(e) = outer(1 + e²) − inner(1 + e²), written so that it is analytic at e = 0."""
    _unfolding_identities()
    A, B = contact.asin_sqrt_parts(quantity)
    if any(sp.denom(sp.together(p)).subs(k, 1) == 0 for p in (A, B)):
        raise DerivationError(f"{quantity}: A or B has a pole at k = 1; D(e) would not be analytic")
    inner, _ = _branches(quantity)
    at = {k: 1 + e**2}
    asin = sp.pi / 2 - sp.atan(e * sp.sqrt(2 + e**2))
    return A.subs(at) * asin + B.subs(at) * e * sp.sqrt(2 + e**2) - inner.subs(at)


@lru_cache(maxsize=None)
def _puiseux_to(quantity: str, order: int) -> tuple[sp.Expr, ...]:
    series = sp.expand(sp.series(_difference_in_e(quantity), e, 0, order).removeO())
    if series.has(sp.log, sp.atan) or not series.is_polynomial(e):
        raise DerivationError(f"{quantity}: D(e) is not a power series in e: {series}")
    return tuple(sp.simplify(sp.radsimp(series.coeff(e, m))) for m in range(order))


def _puiseux(quantity: str, order: int) -> tuple[sp.Expr, ...]:
    """(d_0, …, d_{order−1}): D(e) = Σ d_m e^m + O(e^order), i.e. D = Σ d_m (k − 1)^(m/2)."""
    size = 12
    while size < order:
        size *= 2  # a few cached sizes instead of one series per order
    return _puiseux_to(quantity, size)[:order]


def _leading_index(quantity: str) -> int | None:
    """Smallest m with d_m ≠ 0, or None when D ≡ 0 (the two branches are one analytic function)."""
    order = 12
    while order <= _MAX_PUISEUX_ORDER:
        for m, dm in enumerate(_puiseux(quantity, order)):
            if dm != 0:
                return m
        order *= 2
    if is_zero(_difference_in_e(quantity)):
        return None
    raise DerivationError(f"{quantity}: D(e) = O(e^{_MAX_PUISEUX_ORDER}) but not identically 0")


def _right_limit_of_difference(quantity: str, order: int) -> sp.Expr:
    """lim_{k→1+} d^order D/dk^order from D = Σ d_m (k − 1)^(m/2).

    The term m contributes d_m·ff(m/2, order)·(k − 1)^(m/2 − order): it vanishes in the limit when
    m > 2·order, gives order!·d_{2·order} when m = 2·order, is 0 (a polynomial of degree < order)
    when m is even and smaller, and diverges when m is odd and m < 2·order; the smallest such m
    dominates.
    """
    d = _puiseux(quantity, 2 * order + 1)
    for m in range(1, 2 * order, 2):
        if d[m] != 0:
            return sp.sign(d[m] * sp.ff(sp.Rational(m, 2), order)) * sp.oo
    return sp.factorial(order) * d[2 * order]


@_checks_quantity
def one_sided_limits(quantity: str, order: int) -> tuple[sp.Expr, sp.Expr]:
    """(lim_{k→1−}, lim_{k→1+}) of d^order/dk^order of the quantity (F: eq. 1.3, M: eq. 1.5).

    The left limit is the derivative of the k ≤ 1 polynomial at 1; the right one is that plus the
    limit of the derivative of D = outer − inner from its Puiseux series (module docstring).
    Exact: a SymPy number or ±oo.

    >>> one_sided_limits("force", 1)
    (3*pi/32, 3*pi/32)
    >>> one_sided_limits("force", 3)
    (-9*pi/16, oo)
    """
    order = _args.integer("order", order, minimum=0)
    left = sp.diff(inner_polynomial(quantity).as_expr(), k, order).subs(k, 1)
    right_extra = _right_limit_of_difference(quantity, order)
    right = right_extra if right_extra.is_infinite else sp.simplify(left + right_extra)
    return sp.simplify(left), right


@_checks_quantity
def jump(quantity: str, order: int) -> sp.Expr:
    """Jump (right − left limit) at k = 1 of the order-th derivative: 0, a number, or ±oo.

    >>> jump("force", 2), jump("force", 3)
    (0, oo)
    """
    left, right = one_sided_limits(quantity, order)
    return right if right.is_infinite else sp.simplify(right - left)


@_checks_quantity
def smoothness_class(quantity: str) -> int | sp.Expr:
    """Largest n with the quantity C^n at k = 1 (all derivatives up to n continuous).

    From the leading Puiseux term d_m (k − 1)^(m/2) of D: m = 2i + 1 gives C^i (the (i+1)-th
    derivative blows up), m = 2i gives C^(i−1) (the i-th derivative jumps by i!·d_{2i}); −1 means
    the quantity itself jumps, ``sympy.oo`` that the branches are one analytic function.

    >>> smoothness_class("force")
    2
    """
    m = _leading_index(quantity)
    if m is None:
        return sp.oo
    return (m - 1) // 2 if m % 2 else m // 2 - 1


@_checks_quantity
def leading_singular_term(quantity: str) -> sp.Expr:
    """Leading term d_m·(k − 1)^(m/2) of outer − (analytic continuation of inner) as k → 1+.

    E.g. F: (4√2/5)(k − 1)^(5/2).  Returns 0 when the two branches are one analytic function.

    >>> leading_singular_term("force")
    4*sqrt(2)*(k - 1)**(5/2)/5
    """
    m = _leading_index(quantity)
    if m is None:
        return sp.Integer(0)
    return _puiseux(quantity, m + 1)[m] * (k - 1) ** sp.Rational(m, 2)


@_checks_quantity
def singularity_explanation(quantity: str) -> str:
    """One sentence: which derivative is first discontinuous at k = 1 and why, from the leading term.

    >>> print(singularity_explanation("force"))
    force: outer − inner = 4*sqrt(2)*(k - 1)**(5/2)/5 + …, a half-integer power (k−1)^(5/2): its derivatives of order 0..2 vanish at k = 1+, the one of order 3 behaves like (k−1)^(-1/2) and tends to oo; no derivative has a finite non-zero jump.
    """
    m = _leading_index(quantity)
    if m is None:
        return f"{quantity}: both branches are one analytic function; C^∞ at k = 1"
    term = leading_singular_term(quantity)
    n = smoothness_class(quantity) + 1
    if m % 2:
        return (f"{quantity}: outer − inner = {sp.sstr(term)} + …, a half-integer power "
                f"(k−1)^({m}/2): its derivatives of order 0..{n - 1} vanish at k = 1+, the one of order "
                f"{n} behaves like (k−1)^(-1/2) and tends to {sp.sstr(jump(quantity, n))}; "
                f"no derivative has a finite non-zero jump.")
    return (f"{quantity}: outer − inner = {sp.sstr(term)} + …, an integer power: the derivative of "
            f"order {n} jumps by {sp.sstr(jump(quantity, n))}")


# ---------------------------------------------------------------- k = 0 ------------------------

@_checks_quantity
def series_at_zero(quantity: str, n: int) -> sp.Expr:
    """First n non-zero terms of the Taylor series at k = 0 (F: (3/8)πk − (3/32)πk³, eq. 1.3).

    Near 0 the quantity is its k ≤ 1 branch, a polynomial, so the series terminates: it *is* that
    polynomial.  If it has fewer than n non-zero terms, all of them are returned (F and M_h have 2,
    M has 3), and the result is then exact for 0 ≤ k ≤ 1, with no remainder.

    >>> series_at_zero("force", 5)              # the whole k ≤ 1 polynomial: two terms
    -3*pi*k**3/32 + 3*pi*k/8
    >>> series_at_zero("torque", 2)
    Traceback (most recent call last):
        ...
    ValueError: quantity must be one of 'force', 'moment', 'moment_about_ic', got 'torque'
    """
    n = _args.integer("n", n, minimum=1)
    poly = inner_polynomial(quantity)
    terms = sorted(poly.terms(), key=lambda t: t[0][0])
    return sp.Add(*[c * k**i for (i,), c in terms[:n]])


# ---------------------------------------------------------------- k = ∞ ------------------------

@lru_cache(maxsize=None)
def _series_in_w(quantity: str, order: int) -> sp.Expr:
    """outer(1/w) expanded in w > 0 up to O(w^order) (a Laurent polynomial in w)."""
    _, outer = _branches(quantity)
    series = sp.expand(sp.series(outer.subs(k, 1 / w), w, 0, order).removeO())
    if series.has(sp.asin, sp.log) or not sp.expand(series * w**4).is_polynomial(w):
        raise DerivationError(f"{quantity}: outer(1/w) is not a Laurent series in w: {series}")
    return series


def terms_at_infinity(quantity: str, n: int) -> list[tuple[int, sp.Expr]]:
    """[(exponent of k, coefficient), …]: the first n non-zero terms of outer as k → ∞.

    >>> terms_at_infinity("force", 3)
    [(0, 1), (-2, -1/10), (-4, -3/280)]
    """
    order = 2 * n + 4
    while order <= 64 * (n + 2):
        series = _series_in_w(quantity, order)
        terms = sorted(((-int(p.as_base_exp()[1]) if p != 1 else 0, c)
                        for p, c in series.as_coefficients_dict(w).items()), key=lambda t: -t[0])
        terms = [(p, sp.radsimp(c)) for p, c in terms if c != 0]
        # exponents of k are −(exponent of w); terms with exponent of w below `order` are complete
        if len(terms) >= n and -terms[n - 1][0] < order:
            return terms[:n]
        order *= 2
    raise DerivationError(f"{quantity}: fewer than {n} non-zero terms up to O(1/k^{order // 2})")


@_checks_quantity
def series_at_infinity(quantity: str, n: int) -> sp.Expr:
    """First n non-zero terms of the k > 1 branch as k → ∞, in powers of 1/k (exact).

    F = 1 − 1/(10k²) − 3/(280k⁴) − 1/(336k⁶) − …  (the paper's (1.3) remark stops at O(1/k³));
    M = 1/(5k) + 1/(70k³) + …;  M_h = k + 1/(10k) + … .

    >>> series_at_infinity("force", 4)
    1 - 1/(10*k**2) - 3/(280*k**4) - 1/(336*k**6)
    """
    n = _args.integer("n", n, minimum=1)
    return sp.Add(*[c * k**p for p, c in terms_at_infinity(quantity, n)])


@dataclass(frozen=True)
class GeneralTerm:
    """outer(k) = Σ_{j ≥ 0} coefficient(j)·k^exponent(j) for k > 1 (convergent for k > 1).

    >>> g = general_term_at_infinity("force")
    >>> g.coefficient, g.exponent
    (-3*RisingFactorial(1/2, j)/((2*j - 1)*(2*j + 1)*(2*j + 3)*factorial(j)), -2*j)
    """

    quantity: str
    index: sp.Symbol
    coefficient: sp.Expr
    exponent: sp.Expr

    def term(self, jj: int) -> tuple[int, sp.Expr]:
        """(exponent of k, exact coefficient) of the term with index jj.

        >>> general_term_at_infinity("force").term(2)
        (-4, -3/280)
        """
        return int(self.exponent.subs(self.index, jj)), sp.radsimp(sp.expand_func(self.coefficient.subs(self.index, jj)))

    def partial_sum(self, n: int) -> sp.Expr:
        """Σ_{j < n} coefficient(j)·k^exponent(j).

        >>> general_term_at_infinity("force").partial_sum(3)
        1 - 1/(10*k**2) - 3/(280*k**4)
        """
        return sp.Add(*[c * k**p for p, c in (self.term(i) for i in range(n))])


def _base(idx: sp.Expr) -> sp.Expr:
    """(1/2)_j / j! = (−1)^j binom(−1/2, j): the coefficient of w^(2j) in (1 − w²)^(−1/2)."""
    return sp.rf(sp.Rational(1, 2), idx) / sp.factorial(idx)


def _ratio_to_base(shift: int) -> sp.Expr:
    """base(j + shift)/base(j) = (j + 1/2)_shift/(j + 1)_shift, a rational function of j."""
    return sp.rf(j + sp.Rational(1, 2), shift) / sp.rf(j + 1, shift)


@lru_cache(maxsize=1)
def _binomial_series_checked() -> tuple[sp.Expr, sp.Expr]:
    """Coefficients a_j of asin(w) = Σ a_j w^(2j+1) and b_j of sqrt(1 − w²) = Σ b_j w^(2j).

    (1 − w²)^(−1/2) = Σ (−1)^j binom(−1/2, j) w^(2j) integrated termwise from 0 (asin 0 = 0) gives
    a_j = (−1)^j binom(−1/2, j)/(2j + 1); the binomial series gives b_j = (−1)^j binom(1/2, j).
    Both are rewritten as base(j) × rational (binom(1/2, j) = binom(−1/2, j)·(−1/2)/(j − 1/2)) and
    checked against SymPy's own series of asin and sqrt to w^24.
    """
    a_j = sp.factor(sp.gammasimp(((-1) ** j * sp.binomial(-sp.Rational(1, 2), j) / (2 * j + 1) / _base(j))
                                 .rewrite(sp.gamma)))
    b_j = sp.factor(sp.gammasimp(((-1) ** j * sp.binomial(sp.Rational(1, 2), j) / _base(j)).rewrite(sp.gamma)))
    if a_j.has(sp.gamma) or b_j.has(sp.gamma):
        raise DerivationError(f"binomial series ratios not rational: {a_j}, {b_j}")
    asin_s = sp.series(sp.asin(w), w, 0, 25).removeO()
    sqrt_s = sp.series(sp.sqrt(1 - w**2), w, 0, 25).removeO()
    for i in range(12):
        if asin_s.coeff(w, 2 * i + 1) != (_base(j) * a_j).subs(j, i) or \
           sqrt_s.coeff(w, 2 * i) != (_base(j) * b_j).subs(j, i):
            raise DerivationError(f"binomial series coefficient {i} of asin/sqrt disagrees")
    return a_j, b_j


@_checks_quantity
@lru_cache(maxsize=None)
def general_term_at_infinity(quantity: str) -> GeneralTerm | None:
    """Closed form of the general term of the k > 1 branch at k = ∞, derived from binomial series.

    With w = 1/k: A(k)·asin(w) = Σ_i α_i k^i Σ_j a_j k^(−2j−1) and
    B(k)·sqrt(k² − 1) = Σ_i β_i k^(i+1) Σ_j b_j k^(−2j); each monomial shifts the index, and with
    base(j) = (1/2)_j/j!, base(j + s) = base(j)·(j + 1/2)_s/(j + 1)_s.  The sum of the shifted
    rational factors is factored; the result is re-indexed so that j = 0 is the leading term and
    checked against the first 12 non-zero coefficients of :func:`series_at_infinity` (which also
    covers the few low indices where a shifted index would be negative).  Results:

        F   = Σ_j −3 (1/2)_j / (j! (2j−1)(2j+1)(2j+3)) · k^(−2j)
        M   = Σ_j  3 (1/2)_j / (j! (2j+1)(2j+3)(2j+5)) · k^(−2j−1)
        M_h = Σ_j  3 (1/2)_j / (j! (2j−1)²(2j+1)(2j+3)) · k^(1−2j)

    Returns None (no closed form derived here) if the exponents do not share one parity.

    >>> general_term_at_infinity("force").term(3)
    (-6, -1/336)
    """
    A, B = contact.asin_sqrt_parts(quantity)
    a_j, b_j = _binomial_series_checked()
    pieces = []  # (coefficient, exponent of k at index 0, rational factor in j)
    for poly, power0, factor in ((A, -1, a_j), (sp.expand(B * k), 0, b_j)):
        num, den = sp.fraction(sp.together(poly))
        if not den.is_polynomial(k) or len(sp.Poly(den, k).terms()) != 1:
            return None  # not a Laurent polynomial
        for (i,), c in sp.Poly(sp.expand(num), k).terms():
            i -= sp.Poly(den, k).degree()
            pieces.append((c / sp.Poly(den, k).LC(), i + power0, factor))
    top = max(p for _, p, _ in pieces)
    if any((top - p) % 2 for _, p, _ in pieces):
        return None
    # coefficient of k^(top − 2J): a piece with exponent p at its index 0 contributes at index
    # J − (top − p)/2 of its own series.
    raw = sp.Integer(0)
    shifts = []
    for c, p, factor in pieces:
        s = -(top - p) // 2
        shifts.append(s)
        raw += c * _ratio_to_base(s) * factor.subs(j, j + s)
    raw = sp.factor(sp.cancel(raw))
    checked = 12
    expected = terms_at_infinity(quantity, checked)
    lead = (top - expected[0][0]) // 2
    if (top - expected[0][0]) % 2:
        return None
    # The re-indexing is an identity only where every shifted index j + s is >= 0, i.e. from
    # j = max(−s) − lead on; the indices below that are covered by the explicit comparison below.
    if max(0, max(-s for s in shifts) - lead) >= checked:
        raise DerivationError(f"{quantity}: general term not proven below j = {max(-s for s in shifts) - lead}")
    coefficient = sp.factor(sp.cancel(raw.subs(j, j + lead) * _ratio_to_base(lead))) * _base(j)
    result = GeneralTerm(quantity, j, coefficient, expected[0][0] - 2 * j)
    for jj, (p, c) in enumerate(expected):
        pj, cj = result.term(jj)
        if pj != p or not is_zero(cj - c):
            raise DerivationError(f"{quantity}: general term at j = {jj} gives {cj}·k^{pj}, series {c}·k^{p}")
    return result
