"""A ladder of rational friction laws between the fits (1.4), (1.6) and the exact law (1.3), (1.5).

Two families, both indexed by the degree n of the denominator in k:

* **two-point Padé** ``pade[m/n]``: F ≈ k A(k)/B(k) of type [n/n] and M ≈ A(k)/B(k) of type
  [n−1/n], with the 2n free coefficients fixed by matching a terms of the series at k = 0 and
  b = 2n − a terms at k = ∞ (the Zhuravlev–Kireenkov route; (1.4) and (1.6) are n = 1, a = b = 1).
  Of the splits (a, b) the one with the smallest maximum relative error among those that keep
  the physics is the ladder's rung;
* **minimax** ``minimax[m/n]``: the best approximation of the same type in relative error on
  [0, ∞), computed by the Remez algorithm in mpmath after the change of variable
  t = k/(1 + k) ∈ [0, 1].

Every law keeps F(0) = 0, F → 1, M(0) = 3π/16, M ~ 1/(5k) *exactly* (they are built in), and
:func:`physical_checks` proves the rest (no pole on [0, ∞), F ≤ 1, F increasing, M decreasing)
with Sturm sequences over ℚ(π).

Representation.  In t the laws read F = t·P(t)/Q(t) and M = (1 − t)·P(t)/Q(t) with deg P = n − 1,
deg Q = n and Q(0) = 1: the form evaluated in float64 by :mod:`contensou_sym.numeric.laws`
(t and 1 − t are bounded, so nothing overflows at large k).  The minimax coefficients are
computed once by :func:`fit_all` and committed in :mod:`contensou_sym._ladder_data` as 30-digit
decimals; the constrained coefficients (P(1) = Q(1) for F; P(0) = 3π/16, P(1) = Q(1)/5 for M)
are not stored but re-derived exactly, so the constraints hold exactly.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction
from functools import lru_cache
from typing import Sequence

import mpmath
import sympy as sp

from . import contact, pade
from .pade import QUANTITY_NAMES, error_report, exact_value
from .symbols import k

__all__ = [
    "Law",
    "two_point_pade",
    "pade_rung",
    "minimax_law",
    "ladder",
    "physical_checks",
    "fit_all",
    "remez",
]

T = sp.Symbol("t", nonnegative=True)  # t = k/(1 + k): a private variable of the fits
MAX_DEGREE = 6


def _weight(name: str, var: sp.Expr = T) -> sp.Expr:
    """F = t·S(t), M = (1 − t)·S(t)."""
    return var if name == "force" else 1 - var


def _targets(name: str) -> tuple[sp.Expr | None, sp.Expr]:
    """(S(0) if fixed, S(1)): S(1) = F(∞) = 1 for F; S(0) = M(0), S(1) = lim kM for M."""
    c = pade.pade_conditions()
    return (None, c["F(oo)"]) if name == "force" else (c["M(0)"], c["kM(oo)"])


@dataclass(frozen=True)
class Law:
    """One rational law, F ≈ t·P(t)/Q(t) or M ≈ (1 − t)·P(t)/Q(t) with t = k/(1 + k).

    ``num`` and ``den`` are the exact coefficients of P and Q in increasing powers of t
    (den[0] = 1); ``split`` is (a, b) for a two-point Padé law, ``None`` for a minimax law.
    """

    quantity: str
    family: str
    n: int
    num: tuple[sp.Expr, ...]
    den: tuple[sp.Expr, ...]
    split: tuple[int, int] | None = field(default=None)

    @property
    def degree(self) -> tuple[int, int]:
        """Type [m/n] in k: [n/n] for F, [n−1/n] for M."""
        return (self.n if self.quantity == "force" else self.n - 1, self.n)

    @property
    def name(self) -> str:
        m, n = self.degree
        return f"{self.family}[{m}/{n}]"

    def expr_t(self) -> sp.Expr:
        P = sum(c * T**j for j, c in enumerate(self.num))
        Q = sum(c * T**j for j, c in enumerate(self.den))
        return _weight(self.quantity) * P / Q

    def expr(self) -> sp.Expr:
        """The law as a rational function of k (numerator and denominator expanded, B(0) = 1)."""
        return _normalise_k(self.expr_t().subs(T, k / (1 + k)))


def _normalise_k(expr: sp.Expr) -> sp.Expr:
    num, den = sp.fraction(sp.cancel(sp.together(expr)))
    c0 = sp.Poly(den, k).eval(0)
    return sp.expand(num / c0) / sp.expand(den / c0)


def _from_k(expr: sp.Expr, name: str, n: int, family: str, split=None) -> Law:
    """Law from a rational function of k: S(t) = law(t/(1−t)) / weight, normalised Q(0) = 1."""
    S = sp.cancel(sp.together(expr.subs(k, T / (1 - T)) / _weight(name)))
    P, Q = (sp.Poly(p, T) for p in sp.fraction(S))
    q0 = Q.eval(0)
    num = tuple(sp.simplify(c / q0) for c in reversed(P.all_coeffs()))
    den = tuple(sp.simplify(c / q0) for c in reversed(Q.all_coeffs()))
    num += (sp.Integer(0),) * (n - len(num))
    den += (sp.Integer(0),) * (n + 1 - len(den))
    return Law(name, family, n, num, den, split)


# ================================================================ two-point Padé ===============

def two_point_pade(name: str, n: int, a: int) -> sp.Expr | None:
    """The rational law of type [n/n] (F, with F(0) = 0) or [n−1/n] (M) matching ``a`` series
    coefficients at k = 0 and b = 2n − a at k = ∞, or None if no such law exists.

    F: matched at 0 are the coefficients of k¹ … k^a, at ∞ those of k⁰ … k^{−(b−1)};
    M: at 0 those of k⁰ … k^{a−1}, at ∞ those of k^{−1} … k^{−b}.  (1.4), (1.6) are n = 1, a = 1.
    The conditions are linearised (B·F − numerator = O(·) at both ends) and solved exactly over
    ℚ(π) (π kept as a symbol while solving); the linearised conditions are the true ones when
    B(0) ≠ 0 and deg B = n, which is checked.
    """
    pade._check_quantity(name)
    b = 2 * n - a
    if not (1 <= a <= 2 * n - 1):
        raise ValueError(f"a must be in 1..{2 * n - 1} for n = {n}, got {a}")
    PI = sp.Symbol("PI", positive=True)
    ca = sp.symbols(f"a0:{n}")
    cb = sp.symbols(f"b1:{n + 1}")
    A = sum(c * k**j for j, c in enumerate(ca))
    B = 1 + sum(c * k ** (j + 1) for j, c in enumerate(cb))
    num = k * A if name == "force" else A
    z, inf = pade.exact_series(name, 2 * n + 3)
    ser0 = sum(c.subs(sp.pi, PI) * k**j for j, c in enumerate(z))
    u = sp.Symbol("u", positive=True)
    ser_inf = sum(d.subs(sp.pi, PI) * u**j for j, d in enumerate(inf))
    lo, lo_inf = (1, 0) if name == "force" else (0, 1)
    eqs = [sp.expand(B * ser0 - num).coeff(k, j) for j in range(lo, lo + a)]
    # at ∞ multiply by u^n: B̂(u) = u^n B(1/u), N̂(u) = u^n num(1/u); match u^lo_inf … of B̂·F∞ − N̂
    Bh = sp.expand(B.subs(k, 1 / u) * u**n)
    Nh = sp.expand(num.subs(k, 1 / u) * u**n)
    ex = sp.expand(Bh * ser_inf - Nh)
    eqs += [ex.coeff(u, j) for j in range(lo_inf, lo_inf + b)]
    sol = sp.linsolve(eqs, [*ca, *cb])
    if not sol:
        return None
    (vals,) = sol
    if any(v.free_symbols & set(ca + cb) for v in vals):
        return None  # underdetermined: the linearised system is singular
    if sp.simplify(vals[-1]) == 0:
        return None  # deg B < n: the conditions at ∞ are not met by the true quotient
    law = (num / B).subs(dict(zip([*ca, *cb], vals)))
    return _normalise_k(sp.cancel(law).subs(PI, sp.pi))


@lru_cache(maxsize=None)
def pade_candidates(name: str, n: int) -> tuple[tuple[int, sp.Expr | None], ...]:
    """(a, law or None) for every split a = 1 … 2n − 1."""
    return tuple((a, two_point_pade(name, n, a)) for a in range(1, 2 * n))


def _float_max_rel(law: sp.Expr, name: str, npts: int = 400) -> float:
    """A quick sampled max |rel. error| (15 digits) used only to rank the splits."""
    R = sp.lambdify(k, law, "mpmath")
    worst = 0.0
    with mpmath.workdps(20):
        for i in range(1, npts):
            t = (1 - mpmath.cospi(mpmath.mpf(i) / npts)) / 2
            kk = t / (1 - t)
            worst = max(worst, abs(float(R(kk) / exact_value(name, kk, 20) - 1)))
    return worst


# ================================================================ physics ======================

# Exact root exclusion for polynomials in k with coefficients in ℚ[π]: each coefficient is kept
# as {power of π: Fraction}; its sign is decided by evaluating at 60 digits (a nonzero element of
# ℚ[π] is nonzero, π being transcendental, and its value is far above the rounding error).
# Roots in (0, ∞) are excluded by Descartes' rule of signs on the Möbius images of (0, 1) and
# (1, ∞) (Vincent's theorem: the recursion ends for square-free polynomials).

def _pi_coeffs(poly: sp.Expr, square_free: bool = False) -> list[dict[int, Fraction]]:
    """Coefficients in increasing powers of k, each as {power of π: Fraction} (of the
    square-free part if ``square_free``)."""
    PI = sp.Symbol("PI", positive=True)
    P = sp.Poly(sp.expand(sp.sympify(poly).subs(sp.pi, PI)), k, PI)
    if square_free and P.degree(k) > 1:
        P = sp.Poly(sp.sqf_part(P), k, PI)
    if P.free_symbols - {k, PI} or not P.domain.is_QQ and not P.domain.is_ZZ:
        raise ValueError(f"poly must be a polynomial in k over Q[pi], got domain {P.domain}")
    out: list[dict[int, Fraction]] = [dict() for _ in range(P.degree(k) + 1)]
    for (ek, ep), c in P.terms():
        out[ek][ep] = Fraction(int(c.p), int(c.q))
    return out


def _csign(c: dict[int, Fraction]) -> int:
    c = {e: r for e, r in c.items() if r != 0}
    if not c:
        return 0
    with mpmath.workdps(60):
        v = sum(mpmath.mpf(r.numerator) / r.denominator * mpmath.pi**e for e, r in c.items())
        scale = sum(abs(mpmath.mpf(r.numerator) / r.denominator) * mpmath.pi**e for e, r in c.items())
        if abs(v) <= scale * mpmath.mpf(10) ** -50:
            raise ArithmeticError("sign of a coefficient not decided at 60 digits")
        return 1 if v > 0 else -1


def _cadd(a: dict, b: dict) -> dict:
    out = dict(a)
    for e, r in b.items():
        out[e] = out.get(e, 0) + r
    return out


def _shift1(cs: list[dict]) -> list[dict]:
    """p(k) → p(k + 1) (Taylor shift by repeated synthetic division)."""
    cs = [dict(c) for c in cs]
    d = len(cs) - 1
    for i in range(d):
        for j in range(d - 1, i - 1, -1):
            cs[j] = _cadd(cs[j], cs[j + 1])
    return cs


def _sign_changes(cs: list[dict]) -> int:
    s = [x for x in (_csign(c) for c in cs) if x != 0]
    return sum(1 for x, y in zip(s, s[1:]) if x != y)


def has_positive_root(poly: sp.Expr, max_depth: int = 80) -> bool:
    """True iff the polynomial ``poly`` (in k, coefficients in ℚ[π]) has a root in (0, ∞)."""
    cs = _pi_coeffs(poly, square_free=True)
    if all(_csign(c) == 0 for c in cs):
        raise ValueError("poly must not vanish identically")
    stack = [(cs, 0)]
    while stack:
        cs, depth = stack.pop()
        while cs and _csign(cs[0]) == 0:  # a root at the left end of the interval: not inside
            cs = cs[1:]
        v = _sign_changes(cs)
        if v == 0:
            continue
        if v % 2 == 1:
            return True  # Descartes: an odd number of sign changes ⇒ a root
        if depth >= max_depth:
            raise ArithmeticError("root isolation did not terminate (multiple root?)")
        if _csign(_sum(cs)) == 0:
            return True  # a root at the split point
        right = _shift1(cs)  # roots in (1, ∞) of this image
        left = _shift1(cs[::-1])  # roots in (0, 1): (1 + x)^d p(1/(1 + x))
        stack += [(right, depth + 1), (left, depth + 1)]
    return False


def _sum(cs: list[dict]) -> dict:
    out: dict = {}
    for c in cs:
        out = _cadd(out, c)
    return out


def _sign(x: sp.Expr) -> int:
    """Exact sign of a constant of ℚ[π]."""
    return _csign(_pi_coeffs(x)[0]) if sp.sympify(x) != 0 else 0


def physical_checks(law: sp.Expr, name: str) -> dict[str, bool]:
    """The physics a law must keep, each proved exactly:

    * ``value at 0``, ``limit at ∞``: F(0) = 0, F → 1 | M(0) = 3π/16, kM → 1/5;
    * ``no pole``: the denominator B has no root on [0, ∞) (B(0) ≠ 0, Sturm count on (0, ∞));
    * ``monotone``: the numerator of the derivative has no root in (0, ∞) and the right sign at
      k = 1 (F increasing, M decreasing);
    * ``F <= 1`` (force only): 1 − F = (B − kA)/B with B − kA free of roots on (0, ∞), > 0 at 0;
      ``M > 0`` (moment only): the numerator has no root in [0, ∞).
    """
    pade._check_quantity(name)
    c = pade.pade_conditions()
    num, den = sp.fraction(sp.cancel(law))
    out = {}
    if name == "force":
        out["value at 0"] = sp.simplify(law.subs(k, 0)) == 0
        out["limit at ∞"] = sp.simplify(sp.limit(law, k, sp.oo) - c["F(oo)"]) == 0
    else:
        out["value at 0"] = sp.simplify(law.subs(k, 0) - c["M(0)"]) == 0
        out["limit at ∞"] = sp.simplify(sp.limit(k * law, k, sp.oo) - c["kM(oo)"]) == 0
    out["no pole"] = _sign(den.subs(k, 0)) != 0 and not has_positive_root(den)
    dnum = sp.expand(sp.diff(num, k) * den - num * sp.diff(den, k))
    want = 1 if name == "force" else -1
    sign_at_1 = _sign(dnum.subs(k, 1)) * _sign(den.subs(k, 1)) ** 2
    out["monotone"] = not has_positive_root(dnum) and sign_at_1 == want
    if name == "force":
        gap = sp.expand(den - num)  # (B − kA): 1 − F = gap/B
        out["F <= 1"] = (gap == 0) or (not has_positive_root(gap) and _sign(gap.subs(k, 0)) * _sign(den.subs(k, 0)) > 0)
    else:
        out["M > 0"] = _sign(num.subs(k, 0)) * _sign(den.subs(k, 0)) > 0 and not has_positive_root(num)
    return out


@lru_cache(maxsize=None)
def pade_rung(name: str, n: int) -> Law | None:
    """The two-point Padé law of degree n: of the splits that keep the physics, the one with the
    smallest (sampled) max relative error."""
    best = None
    for a, law in pade_candidates(name, n):
        if law is None or not all(physical_checks(law, name).values()):
            continue
        err = _float_max_rel(law, name)
        if best is None or err < best[0]:
            best = (err, a, law)
    if best is None:
        return None
    _, a, law = best
    return _from_k(law, name, n, "pade", (a, 2 * n - a))


# ================================================================ minimax (Remez) ==============

def _mpf(x) -> mpmath.mpf:
    """A sympy constant as an mpf at the working precision (via its decimal string)."""
    return mpmath.mpf(str(sp.N(x, mpmath.mp.dps + 5)))


def _s_exact(name: str, t: mpmath.mpf, dps: int) -> tuple[mpmath.mpf, mpmath.mpf]:
    """(S(t), dS/dt) of the exact law: S = F/t or M/(1 − t), k = t/(1 − t), dk/dt = 1/(1 − t)².

    At t = 0 the force's S = F/t is taken at t = 10^−dps (an error of that order).
    """
    with mpmath.workdps(dps + 5):
        if name == "force" and t == 0:
            t = mpmath.mpf(10) ** -dps
        kk = t / (1 - t)
        F = exact_value(name, kk, dps + 5)
        dF = exact_value(name, kk, dps + 5, derivative=True) / (1 - t) ** 2
        if name == "force":
            return F / t, (dF * t - F) / t**2
        return F / (1 - t), (dF * (1 - t) + F) / (1 - t) ** 2


def _unpack(name: str, n: int, free: Sequence) -> tuple[list, list]:
    """Coefficients (P, Q) from the free ones; the constrained ones follow from S(0), S(1)."""
    s0, s1 = (None if v is None else _mpf(v) for v in _targets(name))
    if name == "force":  # free = p0 … p_{n−2}, q1 … qn;  p_{n−1} from P(1) = Q(1)
        p, q = list(free[: n - 1]), [mpmath.mpf(1)] + list(free[n - 1:])
        p.append(s1 * sum(q) - sum(p))
    else:  # free = p1 … p_{n−2}, q1 … qn;  p0 = M(0), p_{n−1} from P(1) = Q(1)/5
        p, q = [s0] + list(free[: n - 2]), [mpmath.mpf(1)] + list(free[n - 2:])
        p.append(s1 * sum(q) - sum(p))
    return p, q


def _n_free(name: str, n: int) -> int:
    return 2 * n - 1 if name == "force" else 2 * n - 2


def _rel_err(name, p, q, t, dps, with_derivative=False):
    S, dS = _s_exact(name, t, dps)
    P, dP = mpmath.polyval(p[::-1], t, derivative=True)
    Q, dQ = mpmath.polyval(q[::-1], t, derivative=True)
    e = P / (Q * S) - 1
    if not with_derivative:
        return e
    de = (dP * Q * S - P * (dQ * S + Q * dS)) / (Q * S) ** 2
    return e, de


def _extrema(name, p, q, dps, npts=600):
    """(t, e(t)) at every local extremum of the relative error, the endpoints included."""
    ts = [(1 - mpmath.cospi(mpmath.mpf(i) / npts)) / 2 for i in range(npts + 1)]
    ts[-1] = 1 - mpmath.mpf(10) ** -12
    vals = [_rel_err(name, p, q, t, dps, True) for t in ts]
    out = [(ts[0], vals[0][0])]
    for i in range(1, npts - 1):
        d0, d1 = vals[i][1], vals[i + 1][1]
        if d0 * d1 < 0:
            tr = mpmath.findroot(lambda tt: _rel_err(name, p, q, tt, dps, True)[1], (ts[i], ts[i + 1]),
                                 solver="anderson")
            out.append((tr, _rel_err(name, p, q, tr, dps)))
    out.append((mpmath.mpf(1), mpmath.mpf(0)))
    return out


def _alternant(points, m):
    """m points with alternating signs of e, largest |e| kept (the Remez exchange)."""
    pts = [pt for pt in points if pt[1] != 0]
    merged = []
    for pt in pts:
        if merged and mpmath.sign(merged[-1][1]) == mpmath.sign(pt[1]):
            if abs(pt[1]) > abs(merged[-1][1]):
                merged[-1] = pt
        else:
            merged.append(pt)
    while len(merged) > m:  # drop the smaller end
        merged.pop(0 if abs(merged[0][1]) < abs(merged[-1][1]) else -1)
    return merged


def remez(name: str, n: int, start: Law, dps: int = 40, tol: float = 1e-14, maxiter: int = 40):
    """Best rational approximation S = P/Q (t-form) in relative error, by Remez exchange.

    Unknowns: the free coefficients and the levelled error E; equations
    P(t_i) = S_exact(t_i)·(1 + (−1)^i E)·Q(t_i) at the m = n_free + 1 reference points.
    ``start`` (e.g. the two-point Padé rung) seeds both the coefficients and the reference.
    Returns (free coefficients, E, max |e| found) — at ``dps`` digits.
    """
    m = _n_free(name, n) + 1
    with mpmath.workdps(dps):
        p = [_mpf(c) for c in start.num]
        q = [_mpf(c) for c in start.den]
        free = p[: n - 1] + q[1:] if name == "force" else p[1: n - 1] + q[1:]
        for it in range(maxiter):
            p, q = _unpack(name, n, free)
            ext = _extrema(name, p, q, dps)
            ref = _alternant(ext, m)
            emax = max(abs(e) for _, e in ext)
            if len(ref) < m:  # not enough alternation yet: pad with points between the extrema
                ts = sorted({t for t, _ in ref} | {mpmath.mpf(i + 1) / (m + 1) for i in range(m - len(ref))})
                ref = [(t, None) for t in ts[:m]]
            E0 = max(abs(e) for _, e in ref if e is not None) if any(e is not None for _, e in ref) else emax
            sgn0 = mpmath.sign(ref[0][1]) if ref[0][1] is not None else 1
            tref = [t for t, _ in ref]
            Sref = [_s_exact(name, t, dps)[0] for t in tref]

            def system(*x):
                fr, E = list(x[:-1]), x[-1]
                pp, qq = _unpack(name, n, fr)
                return [mpmath.polyval(pp[::-1], t) - S * (1 + sgn0 * (-1) ** i * E) * mpmath.polyval(qq[::-1], t)
                        for i, (t, S) in enumerate(zip(tref, Sref))]

            sol = mpmath.findroot(system, free + [E0], tol=mpmath.mpf(10) ** (-dps + 8), maxsteps=50)
            sol = [sol] if m == 1 else list(sol)
            free, E = sol[:-1], sol[-1]
            if abs(emax - abs(E)) <= tol * abs(E) and it > 0:
                break
        p, q = _unpack(name, n, free)
        emax = max(abs(e) for _, e in _extrema(name, p, q, dps))
        return free, abs(E), emax


def _law_from_free(name: str, n: int, free_str: Sequence[str]) -> Law:
    """Exact law from 30-digit decimal strings of the free coefficients (constraints exact)."""
    free = [sp.Rational(s) for s in free_str]
    s0, s1 = _targets(name)
    if name == "force":
        p, q = free[: n - 1], [sp.Integer(1)] + free[n - 1:]
    else:
        p, q = [s0] + free[: n - 2], [sp.Integer(1)] + free[n - 2:]
    p.append(sp.expand(s1 * sum(q) - sum(p)))
    return Law(name, "minimax", n, tuple(p), tuple(q))


@lru_cache(maxsize=None)
def minimax_law(name: str, n: int) -> Law | None:
    """The committed minimax law of degree n (None if not fitted); M of degree 1 is (1.6) itself."""
    from . import _ladder_data

    key = f"{name}:{n}"
    if key not in _ladder_data.MINIMAX:
        return None
    return _law_from_free(name, n, _ladder_data.MINIMAX[key])


def ladder(name: str) -> list[Law]:
    """Every committed law for ``name``, two-point Padé and minimax, by increasing degree."""
    pade._check_quantity(name)
    out = []
    for n in range(1, MAX_DEGREE + 1):
        for law in (pade_rung(name, n), minimax_law(name, n)):
            if law is not None:
                out.append(law)
    return out


# ================================================================ generation ===================

def fit_all(max_degree: int = MAX_DEGREE, dps: int = 40, digits: int = 30) -> dict[str, list[str]]:
    """Run Remez for every (quantity, n) seeded by the two-point Padé rung; 30-digit strings."""
    out = {}
    for name in QUANTITY_NAMES:
        for n in range(1, max_degree + 1):
            if _n_free(name, n) == 0:
                continue  # fully fixed by the constraints: that law is (1.6)
            start = pade_rung(name, n)
            if start is None:
                continue
            free, E, emax = remez(name, n, start, dps=dps)
            out[f"{name}:{n}"] = [mpmath.nstr(c, digits, min_fixed=1, max_fixed=0) for c in free]
            print(f"{name} n={n}: levelled E = {mpmath.nstr(E, 12)}, max |e| = {mpmath.nstr(emax, 12)}", flush=True)
    return out
