"""The split ladder: the exact law on k ≤ 1, a certified polynomial in y = sqrt(1 − 1/k²) on k > 1.

Why split.  On k ≤ 1 the exact F (1.3) and M (1.5) are polynomials in k
(F = 3πk(4 − k²)/32, M = 3π(3k⁴ − 8k² + 8)/128): nothing to approximate.  On k > 1 they are
A(k)·asin(1/k) + B(k)·sqrt(k² − 1) (:func:`contensou_sym.contact.asin_sqrt_parts`), with a branch
point at k = 1 (F''' is infinite there), which is why one rational in t = k/(1 + k) across k = 1
converges slowly (the ladder of :mod:`contensou_sym.rational` stalls near 1e−4).

The variable.  With 1/k = cos φ (φ ∈ [0, π/2) for k ∈ [1, ∞)) put

    y = sin φ = sqrt(1 − 1/k²) = sqrt((k − 1)(k + 1))/k ∈ [0, 1],
    asin(1/k) = acos(y),   sqrt(k² − 1) = y·k,   k = 1/sqrt(1 − y²),

and let H(y) = F(k) for the force, H(y) = k·M(k) for the moment (so M = H/k).  H is analytic on
the whole closed interval y ∈ [0, 1]:

* at y = 0 (k = 1): acos(y) and (1 − y²)^(−1/2) are analytic at y = 0, so H is a power series in
  y; the square root (k − 1)^(1/2) ~ y/sqrt(2) that makes F''' infinite is absorbed by the
  variable (k − 1 = y²/2 + O(y⁴)).  :func:`join` proves that the Taylor coefficients of H at
  y = 0 agree with those of the k ≤ 1 polynomial taken at k(y) through y⁴ and differ at y⁵: the
  law is C² at k = 1 and not C³, as the exact law is;
* at y = 1 (k = ∞): with u = 1/k = sqrt(1 − y²), F is an even and k·M an even function of u,
  analytic at u = 0 (:func:`even_at_infinity` proves the parity), i.e. power series in
  u² = 1 − y², hence analytic in y at y = 1.

The nearest singularity is y = −1 (the far end of the other sheet, where the continued
acos(y) → π makes A(k)·π blow up), so polynomials in y converge geometrically, about a factor 6.5
per degree: a degree-16 polynomial is good to ≈ 1e−12.  Polynomials, not ratios: no division, no
pole to exclude, and the Remez iteration is linear.

The laws.  P_d(y) of degree d matches exactly, in ℚ(π),

* at y = 0 the Taylor coefficients h_0 … h_4 of H (value, and the C² join: F, F', F'' of the law
  equal those of the exact law at k = 1 from both sides),
* at y = 1 the limit H(1) (F → 1, k·M → 1/5: the leading term of the series at ∞),

and its other coefficients a_5 … a_{d−1} minimise the maximum relative error P_d/H − 1 over
y ∈ [0, 1] (Remez, linear in (a, E)); the coefficient of y^d is re-derived from the condition at
y = 1, so the end conditions hold exactly.  The certified error is the approximation error of
the law (30-digit coefficients, exact pivots) against the exact law, over k ∈ (1, ∞] (both ends
included: e(0) = e(1) = 0 by construction); the float64 evaluation error is separate (a few ulp,
measured by the tests against mpmath).

Float64 evaluation (:func:`numeric_source`): branch-free loops (both branches computed, one
selected, so that they vectorise), y = sqrt((k − 1)(k + 1))·(1/k) (k − 1 exact near k = 1),
P in z = y − 1/2 (condition number ≤ 1.2, against up to 100 in powers of y) as
E(z²) + z·O(z²) (second-order Horner: two chains of half the length, since the latency of one
chain is what bounds the vectorised loop), compiled
without fma contraction (:data:`contensou_sym.numeric._kernels.jit`: the NumPy twins give the same
numbers bit for bit); for every pair of degrees that ``numeric.law(tol)`` picks, a fused kernel computes F and M with one y.

``python -m contensou_sym.generate.split_laws`` refits and certifies (a few minutes) and writes
:mod:`contensou_sym._split_ladder_data`; :func:`data_problems` re-certifies the committed numbers
cheaply (``contensou-sym regenerate --check``); :func:`numeric_source` prints the float64 kernels
``numeric/_split_laws_generated.py``.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Sequence

import mpmath
import sympy as sp

from . import contact, pade
from .calculus import DerivationError, is_zero
from .closed_forms import law_value
from .minimax import alternant
from .pade import QUANTITY_NAMES
from .symbols import k

__all__ = ["Y", "outer_in_y", "join", "even_at_infinity", "limit_at_one", "SplitLaw", "law_from_free",
           "h_value", "relative_error", "mp_coeffs", "remez_poly", "certify", "fit_all", "DEGREES"]

Y = sp.Symbol("y", nonnegative=True)  # y = sqrt(1 − 1/k²): a private variable of the fits
JOIN_ORDER = 5  # Taylor coefficients h_0 … h_4 matched at y = 0 (value and C² join)
DEGREES = tuple(range(6, 24))  # to below 2^-53 for both quantities
K_OF_Y = 1 / sp.sqrt(1 - Y**2)


def _weight(name: str) -> sp.Expr:
    """H = F for the force, H = k·M for the moment."""
    return sp.Integer(1) if name == "force" else k


def asin_is_acos_y() -> bool:
    """asin(1/k) = acos(sqrt(1 − 1/k²)) for k > 1: equal derivatives, equal at k = 2."""
    lhs, rhs = sp.acos(sp.sqrt(1 - 1 / k**2)), sp.asin(1 / k)
    kp = sp.Symbol("kp", positive=True)  # k = 1 + kp > 1
    same_slope = is_zero((sp.diff(lhs, k) - sp.diff(rhs, k)).subs(k, 1 + kp))
    return same_slope and is_zero(lhs.subs(k, 2) - rhs.subs(k, 2))


@lru_cache(maxsize=None)
def outer_in_y(name: str) -> sp.Expr:
    """H(y) = weight · (A(k)·acos(y) + B(k)·y·k) at k = 1/sqrt(1 − y²), from the k > 1 branch.

    Checked: asin(1/k) = acos(y) (:func:`asin_is_acos_y`), sqrt(k² − 1) = y·k (both positive and
    with equal squares), and H(y(k)) rebuilds weight·branch at rational points k > 1 to 40 digits.

    >>> outer_in_y("force")
    3*y*(2 + 1/(1 - y**2))/16 - 3*(-2 + 1/sqrt(1 - y**2))*(2 + 1/sqrt(1 - y**2))*acos(y)/(16*sqrt(1 - y**2))
    """
    pade.check_quantity(name)
    A, B = contact.asin_sqrt_parts(name)
    if not asin_is_acos_y():
        raise DerivationError("asin(1/k) = acos(sqrt(1 - 1/k^2)) does not hold")
    y_k = sp.sqrt(1 - 1 / k**2)
    if not is_zero((y_k * k) ** 2 - (k**2 - 1)):
        raise DerivationError("sqrt(k^2 - 1) = y k does not hold")
    H = (_weight(name) * (A * sp.acos(Y) + B * Y * k)).subs(k, K_OF_Y)
    _, outer = contact.branches(name)
    for kk in (sp.Rational(11, 10), sp.Integer(3), sp.Integer(1000)):
        diff = (H.subs(Y, y_k.subs(k, kk)) - (_weight(name) * outer).subs(k, kk)).evalf(40)
        if abs(diff) > sp.Float(10) ** -35:
            raise DerivationError(f"{name}: H(y(k)) differs from the branch at k = {kk}")
    return H


@lru_cache(maxsize=None)
def join(name: str) -> tuple[sp.Expr, ...]:
    """h_0 … h_4, the Taylor coefficients of H at y = 0, proved equal to those of the k ≤ 1 branch
    (weight · polynomial at k = 1/sqrt(1 − y²)), with the y⁵ coefficients proved different.

    Since k − 1 = y²/2 + O(y⁴), agreement through y⁴ is agreement of F, F', F'' at k = 1 (the law
    is C²) and the difference at y⁵ ∝ (k − 1)^(5/2) is the infinite F''' of the exact law.

    >>> join("force")                           # H = F = 9π/32 + (3π/64) y² − (9π/256) y⁴ + O(y⁵)
    (9*pi/32, 0, 3*pi/64, 0, -9*pi/256)
    """
    inner, _ = contact.branches(name)
    A, B = (_weight(name) * part for part in contact.asin_sqrt_parts(name))
    outer_in_y(name)  # H = A(k(y))·acos(y) + B(k(y))·y·k(y), checked there

    def taylor(e: sp.Expr) -> sp.Expr:
        """e(k(y)) to y^5 for a Laurent polynomial e in k: k^j = (1 − y²)^(−j/2), binomial series."""
        out = sp.Integer(0)
        for term in sp.Add.make_args(sp.expand(e)):
            c, j = term.as_coeff_exponent(k)
            if c.has(k) or not j.is_Integer:
                raise DerivationError(f"{name}: {e} is not a Laurent polynomial in k")
            out += c * sum(sp.ff(-j / sp.Integer(2), m) / sp.factorial(m) * (-Y**2) ** m
                           for m in range(JOIN_ORDER // 2 + 1))
        return sp.expand(out)

    # the series of H as the truncated product of the series of its algebraic and acos factors
    acos_series = sp.series(sp.acos(Y), Y, 0, JOIN_ORDER + 1).removeO()
    s_out = sp.expand(taylor(A) * acos_series + taylor(B * k) * Y)
    s_in = taylor(_weight(name) * inner)
    h = tuple(sp.expand(s_out.coeff(Y, j)) for j in range(JOIN_ORDER + 1))
    g = tuple(sp.expand(s_in.coeff(Y, j)) for j in range(JOIN_ORDER + 1))
    if not all(is_zero(a - b) for a, b in zip(h[:JOIN_ORDER], g[:JOIN_ORDER])):
        raise DerivationError(f"{name}: the branches do not join C² at k = 1 in y")
    if is_zero(h[JOIN_ORDER] - g[JOIN_ORDER]):
        raise DerivationError(f"{name}: the y^5 coefficients agree (F''' would be finite)")
    return h[:JOIN_ORDER]


@lru_cache(maxsize=None)
def limit_at_one(name: str) -> sp.Expr:
    """H(1): lim F = 1, lim k·M = 1/5 as k → ∞ (:func:`pade.pade_conditions`).

    >>> limit_at_one("force"), limit_at_one("moment")
    (1, 1/5)
    """
    c = pade.pade_conditions()
    return c["F(oo)"] if name == "force" else c["kM(oo)"]


def even_at_infinity(name: str) -> bool:
    """With u = 1/k the k > 1 branch (times the weight) is f(u) = w·A·asin(u) + w·B·sqrt(1 − u²)/u
    (the same function for u > 0, proved); f is even in u and its Laurent series at u = 0 has no
    negative power, so f is a power series in u² = 1 − y²: H is analytic at y = 1.

    >>> even_at_infinity("force")
    True
    """
    _, outer = contact.branches(name)
    u = sp.Symbol("u", positive=True)
    A, B = (_weight(name) * part for part in contact.asin_sqrt_parts(name))

    def f_of(s):
        return A.subs(k, 1 / s) * sp.asin(s) + B.subs(k, 1 / s) * sp.sqrt(1 - s**2) / s

    same = is_zero((_weight(name) * outer).subs(k, 1 / u) - f_of(u))
    even = is_zero(f_of(u) - f_of(-u))
    ser = sp.series(f_of(u), u, 0, 4).removeO()
    regular = ser.is_polynomial(u)  # no negative power, no log
    return same and even and bool(regular)


# ================================================================ the laws ======================

@dataclass(frozen=True)
class SplitLaw:
    """The exact polynomial on k ≤ 1 and, on k > 1, F ≈ P(y) or M ≈ P(y)/k, y = sqrt(1 − 1/k²).

    ``coeffs`` are the exact coefficients of P (increasing powers of y, in ℚ(π)), ``free`` the
    30-digit decimals of a_5 … a_{d−1} they come from.

    >>> law = law_from_free("force", 6, ["0.138050187698237036066445057799"])
    >>> law.name, law.coeffs[:5]
    ('split[y^6]', (9*pi/32, 0, 3*pi/64, 0, -9*pi/256))
    >>> sp.simplify(law.expr_y().subs(Y, 1))                 # P(1) = F(∞) = 1, exactly
    1
    """

    quantity: str
    degree: int
    free: tuple[str, ...]
    coeffs: tuple[sp.Expr, ...]

    @property
    def name(self) -> str:
        return f"split[y^{self.degree}]"

    def expr_y(self) -> sp.Expr:
        return sum(c * Y**j for j, c in enumerate(self.coeffs))


def law_from_free(name: str, degree: int, free: Sequence[str]) -> SplitLaw:
    """The law with a_5 … a_{d−1} = ``free`` (decimal strings) and the pivots re-derived exactly:
    p_j = h_j (j < 5), p_d = H(1) − Σ_{j<d} p_j.

    >>> law_from_free("force", 6, ["0.125"]).coeffs[5:]       # a_5, and the pivot p_6 = 1 − Σ p_j
    (1/8, 7/8 - 75*pi/256)
    >>> law_from_free("force", 6, ["1", "2"])
    Traceback (most recent call last):
        ...
    ValueError: free must hold 1 coefficients for degree 6, got 2
    """
    if len(free) != degree - JOIN_ORDER:
        raise ValueError(f"free must hold {degree - JOIN_ORDER} coefficients for degree {degree}, got {len(free)}")
    h = list(join(name))
    a = [sp.Rational(x) for x in free]
    top = sp.expand(limit_at_one(name) - sum(h) - sum(a))
    return SplitLaw(name, degree, tuple(free), tuple(h + a + [top]))


def mp_coeffs(law_or_coeffs) -> list[mpmath.mpf]:
    """The coefficients of a :class:`SplitLaw` (or a list of SymPy numbers) as mpf at the working precision.

    >>> [mpmath.nstr(c, 8) for c in mp_coeffs(law_from_free("force", 6, ["0.125"]))]
    ['0.88357293', '0.0', '0.14726216', '0.0', '-0.11044662', '0.125', '-0.045388473']
    """
    cs = law_or_coeffs.coeffs if isinstance(law_or_coeffs, SplitLaw) else law_or_coeffs
    return [c if isinstance(c, mpmath.mpf) else mpmath.mpf(str(sp.N(c, mpmath.mp.dps + 10))) for c in cs]


def h_value(name: str, y, dps: int) -> tuple[mpmath.mpf, mpmath.mpf]:
    """(H(y), H'(y)) of the exact law to ``dps`` digits; dk/dy = y·k³, d(kM)/dk = M + k·M'.

    >>> H, dH = h_value("force", mpmath.mpf(1) / 2, 20)      # F and dF/dy at k = 2/sqrt(3)
    >>> mpmath.nstr(H, 12), mpmath.nstr(dH, 12)
    ('0.917099788078', '0.125')
    """
    with mpmath.workdps(dps + 10):
        y = mpmath.mpf(y)
        if y == 1:
            h1 = mpmath.mpf(str(sp.N(limit_at_one(name), dps + 10)))
            return h1, mpmath.mpf(0)  # H'(1) is not used: e(1) = 0 is an end condition
        kk = 1 / mpmath.sqrt((1 - y) * (1 + y))
        v, dv = law_value(name, kk, dps + 5), law_value(name, kk, dps + 5, derivative=True)
        if name == "moment":
            v, dv = kk * v, v + kk * dv
        return +v, +(dv * y * kk**3)


def relative_error(name: str, p: list, y, dps: int) -> tuple[mpmath.mpf, mpmath.mpf]:
    """(e, de/dy) with e = P(y)/H(y) − 1.

    >>> p = mp_coeffs(law_from_free("force", 6, ["0.138050187698237036066445057799"]))
    >>> e, de = relative_error("force", p, mpmath.mpf(1) / 2, 20)
    >>> mpmath.nstr(e, 8)
    '-0.00023254241'
    """
    H, dH = h_value(name, y, dps)
    with mpmath.workdps(dps):
        P, dP = mpmath.polyval(p[::-1], y, derivative=True)
        return P / H - 1, (dP * H - P * dH) / H**2


def _grid(n: int) -> list[mpmath.mpf]:
    """Chebyshev points of [0, 1] (clustered at both ends), endpoints excluded."""
    return [(1 - mpmath.cospi(mpmath.mpf(i) / n)) / 2 for i in range(1, n)]


def _extrema(name: str, p: list, dps: int, cache: dict, n: int) -> list[tuple]:
    """Every interior local extremum (y, e) of e on [0, 1]: sign changes of e' on the grid, refined
    by a bracketing root finder; ``cache`` holds (H, H') on the grid."""
    ys = _grid(n)
    des = []
    for y in ys:
        if y not in cache:
            cache[y] = h_value(name, y, dps)
        H, dH = cache[y]
        P, dP = mpmath.polyval(p[::-1], y, derivative=True)
        des.append((dP * H - P * dH) / H**2)
    out = []
    for i in range(len(ys) - 1):
        if des[i] == 0 or des[i] * des[i + 1] < 0:
            yr = ys[i] if des[i] == 0 else mpmath.findroot(lambda yy: relative_error(name, p, yy, dps)[1],
                                                            (ys[i], ys[i + 1]), solver="anderson")
            out.append((yr, relative_error(name, p, yr, dps)[0]))
    return out


def remez_poly(name: str, degree: int, dps: int = 50, n: int = 1200, maxiter: int = 40):
    """Free coefficients a_5 … a_{d−1}, levelled error E and max |e| of the minimax P_d (see the
    module docstring): Remez exchange, each step one linear solve of
    P(y_i) = H(y_i)(1 + (−1)^i E) at the m = d − 4 reference points.

    >>> a, E, emax = remez_poly("force", 6, dps=20, n=200)
    >>> mpmath.nstr(a[0], 12), mpmath.nstr(E, 8), mpmath.nstr(emax, 8)
    ('0.138050187698', '0.00027305125', '0.00027305125')
    """
    free_idx = list(range(JOIN_ORDER, degree))
    m = len(free_idx) + 1
    with mpmath.workdps(dps):
        h = mp_coeffs(list(join(name)))
        h1 = mpmath.mpf(str(sp.N(limit_at_one(name), dps + 10)))

        def coeffs(a):
            return h + list(a) + [h1 - mpmath.fsum(h) - mpmath.fsum(a)]

        # start: Chebyshev-like points pushed away from y = 0, where e = O(y^5) is small
        ref = [mpmath.sinpi(mpmath.mpf(i + 1) / (2 * (m + 1))) for i in range(m)]
        cache: dict = {}
        E = mpmath.mpf(0)
        emax = mpmath.inf
        for _ in range(maxiter):
            A = mpmath.matrix(m, m)
            rhs = mpmath.matrix(m, 1)
            for i, y in enumerate(ref):
                H = h_value(name, y, dps)[0]
                for c, j in enumerate(free_idx):
                    A[i, c] = y**j - y**degree
                A[i, m - 1] = -((-1) ** i) * H
                rhs[i] = H - mpmath.polyval((h + [mpmath.mpf(0)] * (degree - JOIN_ORDER) + [h1 - mpmath.fsum(h)])[::-1], y)
            sol = mpmath.lu_solve(A, rhs)
            a, E = [sol[i] for i in range(m - 1)], sol[m - 1]
            ext = _extrema(name, coeffs(a), dps, cache, n)
            emax = max(abs(e) for _, e in ext)
            merged = alternant(ext, m)
            if abs(emax - abs(E)) <= mpmath.mpf(10) ** -10 * abs(E):
                break
            if len(merged) < m:
                raise ArithmeticError(f"{name} degree {degree}: {len(merged)} alternation points of {m}")
            ref = [y for y, _ in merged]
        return a, abs(E), emax


def certify(law: SplitLaw, dps: int = 50, n: int = 1500) -> tuple[str, str]:
    """(signed max relative error over y ∈ [0, 1], y where it occurs) as 20-digit strings (``dps``
    digits absolute: ≥ 20 significant down to errors of 1e−30): every
    local extremum of e located (sign changes of e' on a dense Chebyshev grid, bracketing root
    finder), e(0) = e(1) = 0 by construction; no grid sample may exceed the maximum found.

    >>> certify(law_from_free("force", 6, ["0.138050187698237036066445057799"]), dps=20, n=200)
    ('-0.00027305125394090638388', '0.58774950586596568044')
    """
    with mpmath.workdps(dps):
        p = mp_coeffs(law)
        ext = _extrema(law.quantity, p, dps, {}, n)
        best = max(ext, key=lambda pt: abs(pt[1]))
        worst = max(abs(relative_error(law.quantity, p, y, dps)[0]) for y in _grid(n // 3))
        if worst > abs(best[1]) * (1 + mpmath.mpf(10) ** -10):
            raise ArithmeticError(f"{law.name}: a sample exceeds every located extremum")
        return mpmath.nstr(best[1], 20), mpmath.nstr(best[0], 20)


def fit_all(degrees: Sequence[int] = DEGREES, dps: int = 50) -> dict:
    """{"name:degree": (free coefficients (30 digits), (signed max rel. error, y at max))}.

    >>> fit_all(())                                        # no degree: nothing to fit
    {}
    >>> data = fit_all((6,), dps=20)                       # doctest: +SKIP
    force degree 6: E = 0.000273051, certified -0.000273051 at y = 0.5877495058
    moment degree 6: E = 0.00138183, certified 0.0013818294 at y = 0.5947957439
    >>> data["force:6"][1][0][:12]                         # doctest: +SKIP
    '-0.000273051'
    """
    out = {}
    for name in QUANTITY_NAMES:
        for d in degrees:
            a, E, emax = remez_poly(name, d, dps)
            free = tuple(mpmath.nstr(x, 30, min_fixed=1, max_fixed=0) for x in a)
            cert = certify(law_from_free(name, d, free))
            print(f"{name} degree {d}: E = {mpmath.nstr(E, 6)}, certified {cert[0][:12]} at y = {cert[1][:12]}",
                  flush=True)
            out[f"{name}:{d}"] = (free, cert)
    return out
