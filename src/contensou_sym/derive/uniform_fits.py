"""The uniform-pressure law as one log form per branch: w(k)·[R(m₁) − ln(m₁)·T(m₁)], m₁ = 1 − m.

Each branch of the uniform law is A(k)·E(m) + B(k)·K(m), m = k² (k ≤ 1) or 1/k² (k > 1).  Taken
out its weight w(k) ∈ {1, k, 1/k}, it is a function G(m) of the parameter alone
(:func:`target`): for the force F = k·Φ(k²) on k ≤ 1 and F = Φ(1/k²) on k > 1 with one and the
same Φ (:func:`force_is_one_function`), for the moment M = Ψ(k²) and M = Ψ₃(1/k²)/k, for M_h
M_h = Λ(k²) and M_h = k·Λ₃(1/k²).  G is analytic at m = 0 (the negative powers of m in A, B
cancel, :func:`contensou_sym.derive.uniform.parameter_series`) and has at m = 1 (k = 1) the
logarithm of K and E: near m₁ = 1 − m = 0,

    K(m) = Σ a_n² m₁^n [ln 4 − ½ ln m₁ − …],   E(m) = 1 + …,   a_n = (½)_n/n!,

so G = R(m₁) − ln(m₁)·T(m₁) with R, T analytic at m₁ = 0 and T(0) = 0 (G is continuous at
k = 1, its derivative diverges like ln m₁).  As the classic kernels of K and E do (Cephes'
ellpk, ellpe: P(m₁) − ln(m₁) Q(m₁) on the whole of [0, 1]), one pair of polynomials fitted on all
of m₁ ∈ [0, 1] converges fast: degree 11 to below 2⁻⁵⁵ relative (the product of the logarithm
and T tames the logarithmic singularity of T at m₁ = 1) — where the parts of G are polynomials or
of order 1/m.  The moment on k > 1 has parts of order 1/m² (:func:`parts`), T a double pole at
m₁ = 1, and the fitted polynomials grow large coefficients whose rounding alone is an ulp: there
H = G·m (parts of order 1/m) is fitted in the log form on m₁ ≤ 3/4 and G as a polynomial on
m₁ ≥ 3/4 (:data:`SPECS`).  :func:`fit` is that fit: R in powers of
z = m₁ − 1/2, T = m₁·T₁(z), the coefficients minimising the largest relative error on a grid
(weighted least squares and Lawson's reweighting towards the minimax); the error of the rounded
coefficients is then located (:func:`contensou_sym.derive.minimax.located_maximum_of`).
"""

from __future__ import annotations

from functools import lru_cache
from typing import Callable, NamedTuple, Sequence

import mpmath
import sympy as sp

from . import contact
from .calculus import DerivationError, is_zero
from .symbols import k, m_param

__all__ = ["SIDES", "TARGETS", "Spec", "SPECS", "weight", "parts", "target", "force_is_one_function", "target_value",
           "log_form", "fit", "fit_grid", "CENTRE"]

SIDES = ("inner", "outer")
#: (quantity, side) of every function fitted (the force's outer branch is the inner Φ)
TARGETS = (("force", "inner"), ("moment", "inner"), ("moment", "outer"), ("moment_about_ic", "inner"),
           ("moment_about_ic", "outer"))
CENTRE = sp.Rational(1, 2)  # R and T₁ are polynomials in z = m₁ − 1/2


def weight(name: str, side: str) -> sp.Expr:
    """w(k) with branch = w·G(m): k for F on k ≤ 1, 1/k for M on k > 1, k for M_h on k > 1, else 1.

    >>> [weight(name, side) for name, side in TARGETS]
    [k, 1, 1/k, 1, k]
    """
    return {("force", "inner"): k, ("force", "outer"): sp.Integer(1), ("moment", "inner"): sp.Integer(1),
            ("moment", "outer"): 1 / k, ("moment_about_ic", "inner"): sp.Integer(1),
            ("moment_about_ic", "outer"): k}[name, side]


@lru_cache(maxsize=None)
def parts(name: str, side: str) -> tuple[sp.Expr, sp.Expr]:
    """(a(m), b(m)) with G(m) = a·E(m) + b·K(m) = branch/w at k = sqrt(m) (inner) or 1/sqrt(m)
    (outer): the branch's A(k), B(k) (:func:`contensou_sym.derive.uniform.elliptic_parts`) over
    the weight, rational in m (checked: no odd power of sqrt(m) is left).

    >>> parts("force", "inner")                        # F/k = Φ(k²), Φ = a·E + b·K
    (4*(m_ell + 1)/(3*pi*m_ell), 4*(m_ell - 1)/(3*pi*m_ell))
    >>> parts("moment", "outer")                       # the parts of order 1/m² (SPECS)
    (8*(2*m_ell - 1)/(9*pi*m_ell**2), 4*(m_ell - 1)*(3*m_ell - 2)/(9*pi*m_ell**2))
    """
    from .uniform import elliptic_parts

    branch = contact.branches(name, "uniform")[0 if side == "inner" else 1]
    A, B = elliptic_parts(branch, side)
    kk = sp.sqrt(m_param) if side == "inner" else 1 / sp.sqrt(m_param)
    out = []
    for X in (A, B):
        x = sp.cancel(sp.together((X / weight(name, side)).subs(k, kk)))
        if x.has(sp.sqrt(m_param)) or x.has(k):
            raise DerivationError(f"{name} ({side}): the weighted branch is not a function of m = k^±2: {x}")
        out.append(sp.factor(x))
    return out[0], out[1]


def target(name: str, side: str) -> sp.Expr:
    """G(m) = a(m)·E(m) + b(m)·K(m) (:func:`parts`).

    >>> target("force", "inner")
    4*(m_ell - 1)*elliptic_k(m_ell)/(3*pi*m_ell) + 4*(m_ell + 1)*elliptic_e(m_ell)/(3*pi*m_ell)
    >>> sp.limit(target("force", "inner"), m_param, 0)     # Φ(0) = F(∞) = 1: the 1/m of a and b cancels
    1
    """
    a, b = parts(name, side)
    return a * sp.elliptic_e(m_param) + b * sp.elliptic_k(m_param)


def force_is_one_function() -> bool:
    """F/k on k ≤ 1 and F on k > 1 are the same function Φ of m: equal parts (exact).

    >>> force_is_one_function()
    True
    """
    return all(is_zero(x - y) for x, y in zip(parts("force", "inner"), parts("force", "outer")))


@lru_cache(maxsize=None)
def _callables(name: str, side: str) -> tuple[Callable, Callable]:
    g = target(name, side)
    return sp.lambdify(m_param, g, "mpmath"), sp.lambdify(m_param, sp.diff(g, m_param), "mpmath")


class Spec(NamedTuple):
    """One fitted function: H = G·m^power of a branch (:func:`target`) on m₁ ∈ [lo, hi], as the log
    form R(z) − ln(m₁)·m₁·T₁(z) (``log``) or the polynomial R(z) alone, z = m₁ − centre.

    >>> Spec("force", "inner")
    Spec(name='force', side='inner', power=0, lo=0, hi=1, centre=1/2, log=True)
    >>> SPECS["moment:outer"]                          # H = G·m = M/k on 1 < k ≤ 2
    Spec(name='moment', side='outer', power=1, lo=0, hi=3/4, centre=1/2, log=True)
    """

    name: str
    side: str
    power: int = 0
    lo: sp.Rational = sp.Integer(0)
    hi: sp.Rational = sp.Integer(1)
    centre: sp.Rational = CENTRE
    log: bool = True


#: the fits of the kernels.  M on k > 1 has G = kM with parts of order 1/m² (the logarithm's
#: coefficient T has a double pole at m₁ = 1): H = G·m = M/k (parts of order 1/m, as F's) in the
#: log form on m₁ ≤ 3/4 (1 < k ≤ 2), and G, analytic at m = 0, as a polynomial in m₁ − 7/8 =
#: 1/8 − m on m₁ ≥ 3/4 (k ≥ 2, m ≤ 1/4; the nearest singularity m = 1 is 7 half-widths away)
SPECS = {"force:inner": Spec("force", "inner"),
         "moment:inner": Spec("moment", "inner"),
         "moment:outer": Spec("moment", "outer", power=1, hi=sp.Rational(3, 4)),
         "moment:outer:far": Spec("moment", "outer", lo=sp.Rational(3, 4), centre=sp.Rational(7, 8), log=False),
         "moment_about_ic:inner": Spec("moment_about_ic", "inner"),
         "moment_about_ic:outer": Spec("moment_about_ic", "outer")}


def _mp(x: sp.Rational) -> mpmath.mpf:
    return mpmath.mpf(int(sp.Rational(x).p)) / int(sp.Rational(x).q)


def target_value(spec: "Spec | tuple", m1, dps: int) -> tuple[mpmath.mpf, mpmath.mpf]:
    """(H, dH/dm₁), H = G·m^power, at m₁ = 1 − m ∈ (0, 1] to ``dps`` digits (the A·E + B·K form
    cancels like 1/m as m → 0: evaluated with 2·log10(1/m) guard digits; m → 0 from the series).
    ``spec`` a :class:`Spec` or (name, side).

    At m₁ = 1 (m = 0) from the series: Φ = 1 − m/8 + … (F = 1 − 1/(8k²) + … as k → ∞), and
    M(0) = M_h(0) = 2/3 (the uniform disk's pivot moment, ∫ r dA / A on the unit disk):

    >>> [mpmath.nstr(x, 15) for x in target_value(("force", "inner"), 1, 20)]
    ['1.0', '0.125']
    >>> [mpmath.nstr(target_value((q, "inner"), 1, 20)[0], 15) for q in ("moment", "moment_about_ic")]
    ['0.666666666666667', '0.666666666666667']
    >>> target_value(("force", "inner"), 0, 20)
    Traceback (most recent call last):
        ...
    ValueError: m1 = 0 (k = 1): the log form's end, not a value of the fit
    """
    spec = spec if isinstance(spec, Spec) else Spec(*spec)
    name, side, p = spec.name, spec.side, spec.power
    if side == "outer" and name == "force":
        side = "inner"
    g, dg = _callables(name, side)
    with mpmath.workdps(dps + 10):
        m1 = mpmath.mpf(m1)
        m = 1 - m1
        if m1 == 0:
            raise ValueError("m1 = 0 (k = 1): the log form's end, not a value of the fit")
        if m < mpmath.mpf(10) ** -(dps // 2):
            c = [mpmath.mpf(sp.N(x, dps + 10)) for x in _series(name, side)]
            G, dG = +(c[0] + m * (c[1] + m * (c[2] + m * c[3]))), -(c[1] + m * (2 * c[2] + 3 * m * c[3]))
        else:
            guard = int(2 * mpmath.log10(1 / m)) + 10 if m < 1 else 10
            with mpmath.workdps(dps + guard):
                m = 1 - mpmath.mpf(m1)
                G, dG = +g(m), -dg(m)
        if p == 0:
            return G, dG
        return G * m**p, dG * m**p - p * G * m ** (p - 1)


@lru_cache(maxsize=None)
def _series(name: str, side: str) -> tuple:
    """G's first Taylor coefficients in m at m = 0 (exact; the branch's series in k^±2)."""
    from .uniform import parameter_series

    expr = contact.branches(name, "uniform")[0 if side == "inner" else 1] / weight(name, side)
    return tuple(parameter_series(expr, side, 8)[:4])


def log_form(r: Sequence, t: Sequence, m1, centre=CENTRE) -> tuple[mpmath.mpf, mpmath.mpf]:
    """(R − ln(m₁)·T, its m₁-derivative) with R = Σ r_i z^i, T = m₁ Σ t_j z^j, z = m₁ − centre
    (no t: R alone).

    R = 1 + 2z, T = 3m₁ at m₁ = 1/2: 1 + (3/2) ln 2, and 2 − 3 − 3 ln(1/2) = 3 ln 2 − 1:

    >>> with mpmath.workdps(30):
    ...     v, dv = log_form([1, 2], [3], 0.5)
    ...     abs(v - (1 + 1.5 * mpmath.log(2))) < 1e-29, abs(dv - (3 * mpmath.log(2) - 1)) < 1e-29
    (True, True)

    The kernel's committed fit of Φ (:mod:`contensou_sym.generate._uniform_kernel_data`, r₀ as two
    floats) against :func:`target_value`, and at the m₁ of its committed located maximum:

    >>> from contensou_sym.generate._uniform_kernel_data import FITS
    >>> n, c, t, (emax, at) = FITS["force:inner"]
    >>> with mpmath.workdps(30):
    ...     r = [mpmath.mpf(c[0]) + c[1], *c[2:]]
    ...     e = [log_form(r, t, x)[0] / target_value(SPECS["force:inner"], x, 30)[0] - 1 for x in (1e-12, 0.25, at)]
    >>> [abs(x) < 1e-17 for x in e], mpmath.nstr(e[2], 8), emax
    ([True, True, True], '-8.3478548e-18', '-8.3478547721264277766e-18')
    """
    m1 = mpmath.mpf(m1)
    z = m1 - _mp(centre)
    R = dR = T1 = dT1 = mpmath.mpf(0)
    for c in reversed(r):
        dR = dR * z + R
        R = R * z + c
    if not t:
        return R, dR
    for c in reversed(t):
        dT1 = dT1 * z + T1
        T1 = T1 * z + c
    L = mpmath.log(m1)
    T, dT = m1 * T1, T1 + m1 * dT1
    return R - L * T, dR - T / m1 - L * dT


def fit_grid(spec: "Spec | None" = None, n: int = 400) -> list[mpmath.mpf]:
    """Chebyshev points of m₁ ∈ (lo, hi) and, where lo = 0, log-spaced ones down to 1e-18 (where
    ln m₁ is large).

    >>> g = fit_grid()                                  # 400 Chebyshev points, 61 from 10⁻³ to 10⁻¹⁸
    >>> len(g), mpmath.nstr(min(g), 5)
    (461, '1.0e-18')
    >>> [mpmath.nstr(x, 12) for x in fit_grid(SPECS["moment:outer:far"], 4)]    # m₁ ∈ (3/4, 1): no log points
    ['0.759515058436', '0.827164570954', '0.922835429046', '0.990484941564']
    """
    spec = spec or Spec("force", "inner")
    lo, hi = _mp(spec.lo), _mp(spec.hi)
    cheb = [lo + (hi - lo) * (1 - mpmath.cospi((mpmath.mpf(i) + mpmath.mpf(1) / 2) / n)) / 2 for i in range(n)]
    return cheb + ([mpmath.mpf(10) ** (-mpmath.mpf(j) / 4) for j in range(12, 73)] if spec.lo == 0 else [])


def fit(spec: Spec, nr: int, nt: int, dps: int = 40, lawson: int = 40) -> tuple[list, list, mpmath.mpf]:
    """(r_0 … r_nr, t_0 … t_{nt−1}, max relative error on the grid) of the log form (or the
    polynomial, nt = 0) closest to H in relative error: weighted least squares on
    :func:`fit_grid`, then Lawson's iteration (each point's weight times its error), which tends
    to the minimax.

    A fast instance (15 digits, three reweightings): with seven coefficients the log form is 20
    times closer to Φ than the polynomial of degree 6, which the logarithm at m₁ = 0 holds back:

    >>> r, t, e = fit(Spec("force", "inner"), 3, 3, dps=15, lawson=3)
    >>> len(r), len(t), mpmath.nstr(e, 3)
    (4, 3, '1.15e-6')
    >>> mpmath.nstr(fit(Spec("force", "inner"), 6, 0, dps=15, lawson=3)[2], 3)
    '2.49e-5'

    The kernel's fit (a minute and a half): below 2⁻⁵⁵ on the grid at n = 11.

    >>> r, t, e = fit(SPECS["force:inner"], 11, 11)           # doctest: +SKIP
    >>> mpmath.nstr(e, 8), e < mpmath.mpf(2)**-55             # doctest: +SKIP
    ('7.8744785e-19', True)
    """
    with mpmath.workdps(dps):
        pts = fit_grid(spec)
        vals = [target_value(spec, x, dps)[0] for x in pts]
        c = _mp(spec.centre)
        rows = []
        for x, g in zip(pts, vals):
            z, L = x - c, mpmath.log(x)
            rows.append([z**i / g for i in range(nr + 1)] + [-L * x * z**j / g for j in range(nt)])
        w = [mpmath.mpf(1)] * len(pts)
        best = None
        for _ in range(lawson):
            A = mpmath.matrix([[wi * a for a in row] for wi, row in zip(w, rows)])
            b = mpmath.matrix([wi for wi in w])
            sol = mpmath.qr_solve(A, b)[0]
            err = [sum(a * s for a, s in zip(row, sol)) - 1 for row in rows]
            emax = max(abs(e) for e in err)
            if best is None or emax < best[2]:
                best = ([sol[i] for i in range(nr + 1)], [sol[nr + 1 + j] for j in range(nt)], emax)
            total = mpmath.fsum(wi * abs(e) for wi, e in zip(w, err))
            w = [wi * abs(e) / total * len(w) for wi, e in zip(w, err)]
            w = [mpmath.sqrt(wi) for wi in w]
        return best
