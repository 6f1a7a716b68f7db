"""Fractional-linear (Padé) fits of the friction law, eqs. (1.4) and (1.6).

The paper chooses the fits by their behaviour at the two ends of the range of k:

* (1.4)  F ≈ α k / (1 + β k) with the slope at 0 and the limit at ∞ of the exact F (1.3);
* (1.6)  M ≈ A / (1 + B k)   with the value at 0 and the leading term ~ c/k at ∞ of the exact M (1.5).

Both are derived here by solving these conditions for the coefficients, with the conditions
read off the derived closed forms of :mod:`contensou_sym.contact`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import mpmath
import sympy as sp

from . import contact
from .closed_forms import law_value
from ..base.args import choice, dps as _dps, flag, integer, mp_real, scalar
from .symbols import k
from ..base.store import stored

__all__ = [
    "force_pade",
    "moment_pade",
    "pade_conditions",
    "exact_value",
    "error_report",
    "ErrorReport",
    "Extremum",
    "preserved_properties",
    "paper_fit_errors",
]


@lru_cache(maxsize=None)
def pade_conditions() -> dict[str, sp.Expr]:
    """The exact data the fits preserve: F'(0), F(∞), M(0) and lim k·M(k) as k → ∞.

    >>> pade_conditions()
    {"F'(0)": 3*pi/8, 'F(oo)': 1, 'M(0)': 3*pi/16, 'kM(oo)': 1/5}
    """
    F_in, F_out = contact.branches("force")
    M_in, M_out = contact.branches("moment")
    return {
        "F'(0)": sp.diff(F_in, k).subs(k, 0),
        "F(oo)": sp.limit(F_out, k, sp.oo),
        "M(0)": M_in.subs(k, 0),
        "kM(oo)": sp.limit(k * M_out, k, sp.oo),
    }


@lru_cache(maxsize=None)
def force_pade() -> sp.Expr:
    """Eq. (1.4): F/(Nf) ≈ 3πk/(8 + 3πk), from αk/(1+βk) with α = F'(0), α/β = F(∞).

    >>> force_pade()
    3*pi*k/(3*pi*k + 8)
    """
    al, be = sp.symbols("alpha beta", positive=True)
    c = pade_conditions()
    law = al * k / (1 + be * k)
    sol = sp.solve([sp.Eq(sp.diff(law, k).subs(k, 0), c["F'(0)"]),
                    sp.Eq(sp.limit(law, k, sp.oo), c["F(oo)"])], [al, be], dict=True)
    return sp.cancel(law.subs(sol[0]))


@lru_cache(maxsize=None)
def moment_pade() -> sp.Expr:
    """Eq. (1.6): M/(Nfε) ≈ 3π/(16 + 15πk), from A/(1+Bk) with A = M(0), A/B = lim kM.

    >>> moment_pade()
    3*pi/(15*pi*k + 16)
    """
    A, B = sp.symbols("A B", positive=True)
    c = pade_conditions()
    law = A / (1 + B * k)
    sol = sp.solve([sp.Eq(law.subs(k, 0), c["M(0)"]),
                    sp.Eq(sp.limit(k * law, k, sp.oo), c["kM(oo)"])], [A, B], dict=True)
    return sp.cancel(law.subs(sol[0]))


# ================================================================ error analysis ===============
# Everything below is mpmath at explicit precision (``mp.workdps``), fed by the derived closed
# forms of :mod:`contact`.  The variable t = k/(1 + k) maps k ∈ [0, ∞) onto t ∈ [0, 1]; grids and
# root brackets live in t, values and derivatives are taken in k.

QUANTITY_NAMES = ("force", "moment")
ERROR_KINDS = ("rel", "abs")


def check_quantity(name: str) -> None:
    """ValueError naming ``quantity`` unless ``name`` is "force" or "moment"."""
    choice("quantity", name, QUANTITY_NAMES)


def _check_approx(approx: object) -> None:
    """``approx`` must be a SymPy expression in k alone (a rational function for error_report)."""
    if not isinstance(approx, sp.Expr) or not approx.free_symbols <= {k}:
        raise ValueError(f"approx must be a SymPy expression in k, got {approx!r}")


def exact_value(name: str, kk, dps: int = 30, derivative: bool = False) -> mpmath.mpf:
    """The exact law (1.3) / (1.5) (or its k-derivative) at ``kk``, good to ``dps`` digits.

    ``name`` "force" or "moment"; ``kk`` a finite real >= 0 (float, int, mpf or decimal string);
    ``dps`` a positive integer; ``derivative`` True or False.

    >>> mpmath.nstr(exact_value("force", 2, 30), 20)
    '0.97427857925749347761'
    >>> exact_value("force", -1)
    Traceback (most recent call last):
        ...
    ValueError: kk must be >= 0, got -1
    """
    check_quantity(name)
    dps, derivative = _dps(dps), flag("derivative", derivative)
    kk = scalar(kk)  # NumPy numbers and 0-d arrays as Python numbers
    with mpmath.workdps(20):
        mp_real("kk", kk, nonnegative=True)
    return _exact_value(name, kk, dps, derivative)


def _exact_value(name: str, kk, dps: int = 30, derivative: bool = False) -> mpmath.mpf:
    """:func:`exact_value` without the argument checks (the error scans call it thousands of times)."""
    return law_value(name, kk, dps, derivative)


@dataclass(frozen=True)
class Extremum:
    """One local extremum of an error function: location (k and t = k/(1+k)) and value.

    >>> e = error_report(force_pade(), "force", n=50, dps=15).extrema[0]
    >>> mpmath.nstr(e.k, 12), mpmath.nstr(e.t, 12), mpmath.nstr(e.value, 12)
    ('0.905918500383', '0.475318593214', '-0.391400253934')
    """

    k: mpmath.mpf
    t: mpmath.mpf
    value: mpmath.mpf


@dataclass(frozen=True)
class ErrorReport:
    """Max |error| of an approximation of F or M over k ∈ [0, ∞), and every local extremum.

    ``kind`` is ``"rel"`` (approx/exact − 1) or ``"abs"`` (approx − exact); ``value`` is the
    signed error at ``k`` where |error| is largest (k = ∞ when the sup is the limit at ∞).

    >>> r = error_report(moment_pade(), "moment", kind="abs", n=50, dps=15)
    >>> r.quantity, r.kind, mpmath.nstr(r.k, 12), mpmath.nstr(r.max_abs, 12)
    ('moment', 'abs', '0.373186190114', '0.230680992369')
    """

    quantity: str
    kind: str
    value: mpmath.mpf
    k: mpmath.mpf
    extrema: tuple[Extremum, ...]
    samples: int

    @property
    def max_abs(self) -> mpmath.mpf:
        return abs(self.value)


def _ratio_polys(approx: sp.Expr) -> tuple[sp.Poly, sp.Poly]:
    num, den = sp.fraction(sp.together(approx))
    return sp.Poly(num, k), sp.Poly(den, k)


def error_callables(approx: sp.Expr, name: str, kind: str):
    """(e(k), e'(k)) as mpmath callables for the rational approximation ``approx`` of ``name``.

    The numerator and denominator coefficients are rounded once to 60 digits and evaluated with
    ``mpmath.polyval`` (value and derivative), which is exact enough for dps ≤ 50.
    """
    choice("kind", kind, ERROR_KINDS)
    Pn, Pd = _ratio_polys(approx)
    with mpmath.workdps(60):
        cn = [mpmath.mpf(str(sp.N(c, 60))) for c in Pn.all_coeffs()]
        cd = [mpmath.mpf(str(sp.N(c, 60))) for c in Pd.all_coeffs()]

    def R_dR(kk):
        n, dn = mpmath.polyval(cn, kk, derivative=True)
        d, dd = mpmath.polyval(cd, kk, derivative=True)
        return n / d, (dn * d - n * dd) / d**2

    def err(kk, dps):
        F = _exact_value(name, kk, dps)
        with mpmath.workdps(dps):
            r = R_dR(mpmath.mpf(kk))[0]
            return r / F - 1 if kind == "rel" else r - F

    def derr(kk, dps):
        F, dF = _exact_value(name, kk, dps), _exact_value(name, kk, dps, derivative=True)
        with mpmath.workdps(dps):
            r, dr = R_dR(mpmath.mpf(kk))
            return (dr * F - r * dF) / F**2 if kind == "rel" else dr - dF

    return err, derr


def _limit_at_infinity(expr: sp.Expr, power: int = 0) -> sp.Expr:
    """lim_{k→∞} k^power · expr for a rational function of k (from the leading coefficients)."""
    num, den = _ratio_polys(expr)  # a common factor would not change the limit
    gap = den.degree() - num.degree() - power
    if gap < 0:
        return sp.oo
    return num.LC() / den.LC() if gap == 0 else sp.Integer(0)


def end_values(approx: sp.Expr, name: str, kind: str) -> tuple[sp.Expr, sp.Expr]:
    """Exact limits of the error at k → 0 and k → ∞ (the rational approx is cheap to expand)."""
    e_in, _ = contact.branches(name)
    c = pade_conditions()
    at_inf = _limit_at_infinity(approx)
    if kind == "abs":
        exact_inf = c["F(oo)"] if name == "force" else 0
        return (approx - e_in).subs(k, 0), at_inf - exact_inf
    Pn, Pd = _ratio_polys(approx)
    Pe = sp.Poly(e_in, k)
    j = 0  # strip the common zero at k = 0 (F(0) = 0 for the force)
    while Pe.coeff_monomial(k**j) == 0:
        j += 1
    e0 = (Pn.coeff_monomial(k**j) / Pd.coeff_monomial(1)) / Pe.coeff_monomial(k**j) - 1 if j else \
        Pn.coeff_monomial(1) / Pd.coeff_monomial(1) / Pe.coeff_monomial(1) - 1
    if name == "force":
        einf = at_inf / c["F(oo)"] - 1
    else:
        einf = _limit_at_infinity(approx, 1) / c["kM(oo)"] - 1
    return e0, einf


def t_grid(n: int) -> list[mpmath.mpf]:
    """n + 1 points of [0, 1] in t = k/(1+k), Chebyshev-clustered at both ends, plus
    geometric points down to 1e-12 from each end (k from 1e-12 to 1e12)."""
    n = integer("n", n, minimum=2)
    pts = {mpmath.mpf(0), mpmath.mpf(1)}
    pts |= {(1 - mpmath.cospi(mpmath.mpf(i) / n)) / 2 for i in range(1, n)}
    pts |= {mpmath.mpf(10) ** -j for j in range(3, 13)} | {1 - mpmath.mpf(10) ** -j for j in range(3, 13)}
    return sorted(pts)


def error_report(approx: sp.Expr, name: str, kind: str = "rel", n: int = 1500, dps: int = 30) -> ErrorReport:
    """Max |error| of ``approx`` over [0, ∞): sample e' on a dense grid in t, locate every sign
    change of e' with a bracketing root finder (mpmath ``findroot``, Anderson–Björck), and compare
    the local extrema with the exact limits of e at k = 0 and k = ∞.

    ``approx`` a SymPy rational function of k; ``name`` "force" or "moment"; ``kind`` "rel" or
    "abs"; ``n`` (grid size) an integer >= 2; ``dps`` a positive integer.

    >>> r = error_report(force_pade(), "force", n=50, dps=15)     # (1.4): 39 % low near k = 0.9
    >>> mpmath.nstr(r.value, 12), mpmath.nstr(r.k, 12), len(r.extrema)
    ('-0.391400253934', '0.905918500383', 1)
    """
    _check_approx(approx)
    check_quantity(name)
    choice("kind", kind, ERROR_KINDS)
    n, dps = integer("n", n, minimum=2), _dps(dps)
    err, derr = error_callables(approx, name, kind)
    e0, einf = end_values(approx, name, kind)
    with mpmath.workdps(dps):
        ts = t_grid(n)
        inner = ts[1:-1]
        kt = [t / (1 - t) for t in inner]
        d = [derr(kk, dps) for kk in kt]
        samples = [err(kk, dps) for kk in kt]
        extrema = []
        for i in range(len(inner) - 1):
            if d[i] == 0 or d[i] * d[i + 1] < 0:
                ta, tb = inner[i], inner[i + 1]
                g = lambda tt: derr(tt / (1 - tt), dps)  # noqa: E731 - sign of e'(k) = sign of de/dt
                tr = ta if d[i] == 0 else mpmath.findroot(g, (ta, tb), solver="anderson")
                kr = tr / (1 - tr)
                extrema.append(Extremum(kr, tr, err(kr, dps)))
        cands = [Extremum(mpmath.mpf(0), mpmath.mpf(0), mpmath.mpf(sp.N(e0, dps)))]
        cands += extrema
        cands.append(Extremum(mpmath.inf, mpmath.mpf(1), mpmath.mpf(sp.N(einf, dps))))
        best = max(cands, key=lambda c: abs(c.value))
        worst_sample = max(abs(s) for s in samples)
        if worst_sample > abs(best.value) * (1 + mpmath.mpf(10) ** (-dps // 2)):
            raise ArithmeticError(f"a sample exceeds every located extremum ({worst_sample} > {best.value})")
    return ErrorReport(name, kind, best.value, best.k, tuple(extrema), len(ts))


# ================================================================ what the fits preserve ======

def series_at_zero(expr: sp.Expr, order: int) -> list[sp.Expr]:
    """Coefficients c_0 … c_{order-1} of expr = Σ c_j k^j at k = 0."""
    s = sp.series(expr, k, 0, order).removeO()
    return [sp.simplify(s.coeff(k, j)) for j in range(order)]


def series_at_infinity(expr: sp.Expr, order: int) -> list[sp.Expr]:
    """Coefficients d_0 … d_{order-1} of expr = Σ d_j k^{−j} as k → ∞."""
    u = sp.Symbol("u", positive=True)
    s = sp.series(sp.simplify(expr.subs(k, 1 / u)), u, 0, order).removeO()
    return [sp.simplify(s.coeff(u, j)) for j in range(order)]


@stored
def exact_series(name: str, order: int = 6) -> tuple[tuple[sp.Expr, ...], tuple[sp.Expr, ...]]:
    """(coefficients at 0 in k, coefficients at ∞ in 1/k) of the exact F or M."""
    e_in, e_out = contact.branches(name)
    return tuple(series_at_zero(e_in, order)), tuple(series_at_infinity(e_out, order))


PROPERTY_NAMES = ("value at 0", "slope at 0", "leading term at ∞", "next term at ∞")


def preserved_properties(approx: sp.Expr, name: str) -> dict[str, tuple[sp.Expr, sp.Expr, bool]]:
    """For each of PROPERTY_NAMES: (exact, approx, equal?).

    The leading term at ∞ is k^0 for F (→ 1) and k^{−1} for M (~ 1/(5k)); the next term is the
    following power of 1/k (whose exact coefficient is 0 for both: F = 1 − 1/(10k²) + …,
    M = 1/(5k) + 1/(70k³) + …).

    >>> for name, (exact, fit, same) in preserved_properties(force_pade(), "force").items():
    ...     print(f"{name}: {exact}, {fit}, {same}")
    value at 0: 0, 0, True
    slope at 0: 3*pi/8, 3*pi/8, True
    leading term at ∞: 1, 1, True
    next term at ∞: 0, -8/(3*pi), False
    """
    _check_approx(approx)
    check_quantity(name)
    z_ex, i_ex = exact_series(name, 4)
    z_ap, i_ap = series_at_zero(approx, 2), series_at_infinity(approx, 4)
    lead = 0 if name == "force" else 1
    pairs = [(z_ex[0], z_ap[0]), (z_ex[1], z_ap[1]), (i_ex[lead], i_ap[lead]), (i_ex[lead + 1], i_ap[lead + 1])]
    return {p: (e, a, sp.simplify(e - a) == 0) for p, (e, a) in zip(PROPERTY_NAMES, pairs)}


def paper_fit_errors(dps: int = 30) -> dict[tuple[str, str], ErrorReport]:
    """Max abs and rel error of (1.4) for F and (1.6) for M over k ∈ [0, ∞) (``dps`` a positive integer).

    >>> errors = paper_fit_errors(30)
    >>> {key: mpmath.nstr(r.value, 6) for key, r in errors.items()}
    {('force', 'rel'): '-0.3914', ('force', 'abs'): '-0.343703', ('moment', 'rel'): '-0.478532', ('moment', 'abs'): '-0.230681'}
    """
    return _paper_fit_errors(_dps(dps))


@lru_cache(maxsize=None)
def _paper_fit_errors(dps: int) -> dict[tuple[str, str], ErrorReport]:
    fits = {"force": force_pade(), "moment": moment_pade()}
    return {(q, kind): error_report(fits[q], q, kind, dps=dps) for q in QUANTITY_NAMES for kind in ERROR_KINDS}
