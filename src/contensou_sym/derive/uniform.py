"""The uniform-pressure law and the sliding–spinning disk.

The law is :func:`contact.force`, :func:`contact.moment`, :func:`contact.moment_about_ic` with
``pressure="uniform"`` (σ = N/(πε²)); each branch is A(k)·E(m) + B(k)·K(m) with A, B rational,
m = k² for k ≤ 1 and m = 1/k² for k > 1 (SymPy's parameter convention, K(m) = ∫_0^{π/2} dφ/
sqrt(1 − m sin²φ)).  Nothing is typed in: every value below is computed from those branches.

**At k = 1.**  E(1) = 1 and K(m) ≤ (π/2)/sqrt(1 − m), so (1 − m)K(m) → 0: a branch whose K
coefficient B(k) vanishes at k = 1 has the limit A(1).  Derivatives stay of the same form
(dK/dm = (E − (1 − m)K)/(2m(1 − m)), dE/dm = (E − K)/(2m)); the first derivative whose K
coefficient D_j does not vanish at k = 1 diverges logarithmically, since
K(k²) = −½ ln(1 − k) + O(1) and K(1/k²) = −½ ln(k − 1) + O(1):

    d^jX/dk^j = −(D_j(1)/2)·ln|k − 1| + O(1)     on each side.

**Series.**  At k = 0 the k ≤ 1 branch is analytic in k (F odd, M even); at ∞ the k > 1 branch is
analytic in w = 1/k.  Both are SymPy series of the closed forms, with exact rational coefficients.

**The disk.**  A rigid disk of radius a (= ε, the contact is its whole face) and radius of gyration
κa slides with speed v and spins with ω on a plane; with k = v/(aω),

    dv/dt = −f g F(k),     dω/dt = −f g M(k)/(κ² a),
    dk/dt = (f g/(a ω)) · (k M(k)/κ² − F(k))                      (derived in :func:`disk_rates`).

A fixed point 0 < k* < ∞ solves κ² F(k*) = k* M(k*).  In every regime v and ω vanish at the same
instant (:func:`disk_orbit_rates`: k only tends to its terminal value 0, k* or ∞ as u + v → 0).
Near k = 0 the sign of dk/dt is that of M(0)/κ² − F'(0), near ∞ that of lim kM/κ² − F(∞), so
with κ_0² = M(0)/F'(0) and κ_∞² = lim kM / F(∞): κ² ≥ κ_0² ⇒ k → 0 (the slip dies faster);
κ² ≤ κ_∞² ⇒ k → ∞ (the spin dies faster); in between k → k* (when k M/F decreases strictly, which
:func:`disk_terminal_ratio` checks by the sign of g at its bracket ends and the tests on a grid).
"""

from __future__ import annotations

import numbers
from functools import lru_cache

import mpmath
import sympy as sp

from ..base import args as _args
from . import contact
from .calculus import DerivationError, is_zero
from .symbols import c_psi, eps, f, g_grav, k, kappa2, m_param, psi, time
from .symbols import w_inf as w
from ..base.store import stored

__all__ = [
    "branches",
    "parameter",
    "constant_factor",
    "elliptic_coefficients",
    "parameter_series",
    "agm_steps",
    "elliptic_parts",
    "value_at_one",
    "smoothness_at_one",
    "series_at_zero",
    "series_at_infinity",
    "limits",
    "disk_rates",
    "disk_orbit_rates",
    "disk_thresholds",
    "disk_fixed_point_function",
    "disk_terminal_ratio",
    "disk_motion_reference",
    "mpmath_law",
    "exact_series",
    "two_point_pade",
    "pade_max_error",
    "pade_fits",
    "annulus_law",
    "annulus_thresholds",
    "annulus_terminal_ratio",
    "ring_law_integrands",
    "ring_terminal_ratio",
]



def _name(quantity: object) -> str:
    if not isinstance(quantity, str) or quantity not in contact.QUANTITIES:
        contact.quantity(quantity)  # the ValueError naming the argument
    return quantity


def branches(quantity: str) -> tuple[sp.Expr, sp.Expr]:
    """(k ≤ 1 branch, k > 1 branch) of the uniform-pressure ``quantity``.

    >>> inner, outer = branches("force")
    >>> inner
    4*(k - 1)*(k + 1)*elliptic_k(k**2)/(3*pi*k) + 4*(k**2 + 1)*elliptic_e(k**2)/(3*pi*k)
    """
    return contact.branches(_name(quantity), "uniform")


def parameter(side: str) -> sp.Expr:
    """The parameter m of E(m), K(m) on a branch: k² for ``side="inner"`` (k ≤ 1), 1/k² otherwise.

    >>> parameter("inner"), parameter("outer")
    (k**2, k**(-2))
    """
    return k**2 if side == "inner" else 1 / k**2


def elliptic_parts(expr: sp.Expr, side: str) -> tuple[sp.Expr, sp.Expr]:
    """(A, B) with expr = A·E(m) + B·K(m), m = k² (``side="inner"``) or 1/k² (``"outer"``).

    >>> elliptic_parts(branches("force")[0], "inner")          # (A, B): F = A·E(k²) + B·K(k²)
    (4*(k**2 + 1)/(3*pi*k), 4*(k - 1)*(k + 1)/(3*pi*k))
    """
    m = parameter(side)
    E, K = sp.elliptic_e(m), sp.elliptic_k(m)
    e_, k_ = sp.Dummy("E"), sp.Dummy("K")
    num, den = sp.fraction(sp.cancel(sp.together(expr.subs({E: e_, K: k_}))))
    if num.has(sp.elliptic_e, sp.elliptic_k) or den.has(e_, k_, sp.elliptic_e, sp.elliptic_k):
        raise DerivationError(f"{expr} is not A·E + B·K on the {side} branch")
    P = sp.Poly(num, e_, k_)
    if any(sum(mon) != 1 for mon in P.monoms()):
        raise DerivationError(f"{expr} is not A·E + B·K on the {side} branch")
    A, B = sp.factor(P.coeff_monomial(e_) / den), sp.factor(P.coeff_monomial(k_) / den)
    if sp.cancel(A * e_ + B * k_ - num / den) != 0:
        raise DerivationError(f"{expr} is not A·E + B·K on the {side} branch")
    return A, B


def _at_one(expr: sp.Expr) -> sp.Expr:
    value = sp.simplify(sp.cancel(expr).subs(k, 1))
    if value.has(sp.zoo, sp.oo, sp.nan) or not value.is_finite:
        raise DerivationError(f"{expr} has a pole at k = 1")
    return value


@lru_cache(maxsize=None)
def _derivative_parts(quantity: str, order: int, side: str) -> tuple[sp.Expr, sp.Expr]:
    expr = branches(quantity)[0 if side == "inner" else 1]
    return elliptic_parts(sp.diff(expr, k, order), side)


def value_at_one(quantity: str, order: int = 0) -> tuple[sp.Expr, sp.Expr]:
    """(left, right) limits at k = 1 of the order-th derivative; ``oo``·sign if it diverges (log).

    >>> value_at_one("force"), value_at_one("force", 2)          # F(1) = 8/(3π); F'' → (2/π) ln|k − 1|
    ((8/(3*pi), 8/(3*pi)), (-oo, -oo))
    """
    order = _args.integer("order", order, minimum=0)
    out = []
    for side in ("inner", "outer"):
        A, B = _derivative_parts(_name(quantity), order, side)
        d = _at_one(B)
        out.append(_at_one(A) if d == 0 else sp.sign(d) * sp.oo)  # −(d/2) ln|k − 1| → sign(d)·∞
    return tuple(out)


def smoothness_at_one(quantity: str, max_order: int = 4) -> dict:
    """The smoothness of ``quantity`` at k = 1: the first derivative that is not continuous.

    Returns {"continuous_derivatives": j − 1, "order": j, "log_coefficients": (c_left, c_right)}
    with d^jX/dk^j = c·ln|k − 1| + O(1) on each side (c = −D_j(1)/2), and the common limits of the
    lower derivatives under "limits".

    >>> smoothness_at_one("force")
    {'continuous_derivatives': 1, 'order': 2, 'log_coefficients': (2/pi, 2/pi), 'limits': (8/(3*pi), 4/(3*pi))}
    """
    quantity = _name(quantity)
    limits_ = []
    for j in range(max_order + 1):
        coeffs = []
        values = []
        for side in ("inner", "outer"):
            A, B = _derivative_parts(quantity, j, side)
            coeffs.append(-_at_one(B) / 2)
            values.append(_at_one(A))
        if any(c != 0 for c in coeffs):
            return {"continuous_derivatives": j - 1, "order": j, "log_coefficients": tuple(coeffs),
                    "limits": tuple(limits_)}
        if not is_zero(values[0] - values[1]):
            return {"continuous_derivatives": j - 1, "order": j, "jump": values[1] - values[0],
                    "log_coefficients": (0, 0), "limits": tuple(limits_)}
        limits_.append(values[0])
    raise DerivationError(f"{quantity}: no singular derivative up to order {max_order}")


def series_at_zero(quantity: str, n: int) -> sp.Expr:
    """Taylor polynomial of the k ≤ 1 branch at k = 0 up to (excluding) k^n, exact coefficients.

    >>> series_at_zero("force", 4)
    -k**3/8 + k
    """
    n = _args.integer("n", n, minimum=1)
    return sp.series(branches(quantity)[0], k, 0, n).removeO()


def series_at_infinity(quantity: str, n: int) -> sp.Expr:
    """The k > 1 branch in powers of w = 1/k up to (excluding) w^n, exact coefficients.

    >>> series_at_infinity("force", 4)
    1 - w**2/8
    """
    n = _args.integer("n", n, minimum=1)
    return sp.series(branches(quantity)[1].subs(k, 1 / w), w, 0, n).removeO()


@stored
def limits(pressure: str = "uniform") -> dict:
    """F'(0), M(0), F(∞), lim_{k→∞} kM, F(1), M(1), M_h(1) of the law, exact.

    Hertz: from the polynomial k ≤ 1 branch and the w-series of the k > 1 branch; uniform: the same
    from the elliptic branches (:func:`series_at_zero`, :func:`series_at_infinity`).

    >>> limits()
    {'dF0': 1, 'M0': 2/3, 'F_inf': 1, 'kM_inf': 1/4, 'F1': 8/(3*pi), 'M1': 8/(9*pi), 'Mh1': 32/(9*pi)}
    """
    if _args.pressure(pressure) == "uniform":
        br = {name: branches(name) for name in contact.QUANTITIES}
        one = {name: value_at_one(name)[0] for name in contact.QUANTITIES}
    else:
        br = {name: contact.branches(name, "hertz") for name in contact.QUANTITIES}
        one = {name: sp.simplify(br[name][0].subs(k, 1)) for name in contact.QUANTITIES}
    F0, F1 = br["force"]
    M0, M1 = br["moment"]
    dF0 = sp.series(F0, k, 0, 2).removeO().coeff(k, 1)
    M_zero = sp.series(M0, k, 0, 1).removeO()
    F_inf = sp.series(F1.subs(k, 1 / w), w, 0, 1).removeO()
    kM_inf = sp.series((M1 / w).subs(k, 1 / w), w, 0, 1).removeO()
    return {"dF0": sp.nsimplify(sp.simplify(dF0)) if dF0.is_rational else sp.simplify(dF0),
            "M0": sp.simplify(M_zero), "F_inf": sp.simplify(F_inf), "kM_inf": sp.simplify(kM_inf),
            "F1": one["force"], "M1": one["moment"], "Mh1": one["moment_about_ic"]}


# ---------------------------------------------------------------- the disk --------------------

def disk_rates() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(dv/dt, dω/dt, dk/dt) of the disk, with F, M as undefined functions of k.

    Newton for the centre and Euler about the axis: m dv/dt = −F̂ = −f m g F(k),
    κ² m a² dω/dt = −M̂ = −f m g a M(k); k = v/(aω) differentiated and simplified.  The contact is
    the whole face, so the disk's radius a is the contact radius ε.

    >>> disk_rates()[2]                                          # dk/dt
    f*g*(k*M(k)/kappa2 - F(k))/(epsilon*omega(t))
    """
    g, a, t = g_grav, eps, time
    V, W = sp.Function("v")(t), sp.Function("omega")(t)
    Ff, Mf = sp.Function("F"), sp.Function("M")
    kk = V / (a * W)
    dv = -f * g * Ff(kk)
    dw = -f * g * Mf(kk) / (kappa2 * a)
    dk = sp.diff(kk, t).subs({sp.Derivative(V, t): dv, sp.Derivative(W, t): dw})
    dk = sp.simplify(dk.subs(V, k * a * W))
    expected = f * g / (a * W) * (k * Mf(k) / kappa2 - Ff(k))
    if not is_zero(dk - expected):
        raise DerivationError(f"dk/dt = {dk}")
    return dv, dw, expected


def disk_orbit_rates() -> tuple[sp.Expr, sp.Expr]:
    """(dx/dσ, ds/dσ · e^σ/N_0) of the disk along its orbit, derived from :func:`disk_rates`.

    With u = aω, s = f g t, N = u + v, x = v/N = k/(1 + k) and σ = ln(N_0/N):

        dx/dσ = ψ = −(κ²F − kM)/((1 + k)(κ²F + M)),     ds/dσ = N_0 e^(−σ) κ²/(κ²F + M),

    in terms of k (F, M undefined functions of k): both rates depend on k alone.

    >>> disk_orbit_rates()
    ((k*M(k) - kappa2*F(k))/((k + 1)*(kappa2*F(k) + M(k))), kappa2/(kappa2*F(k) + M(k)))
    """
    s_, u_, v_ = sp.symbols("s u v", positive=True)
    Ff, Mf = sp.Function("F"), sp.Function("M")
    kk = v_ / u_
    dv, du = -Ff(kk), -Mf(kk) / kappa2          # d/ds: the rates of disk_rates over f g, u = aω
    dv0, dw0, _ = disk_rates()
    W = sp.Function("omega")(time)
    if not is_zero(dv0 / (f * g_grav) - (-Ff(sp.Function("v")(time) / (eps * W)))) or \
            not is_zero(eps * dw0 / (f * g_grav) - (-Mf(sp.Function("v")(time) / (eps * W)) / kappa2)):
        raise DerivationError("disk_orbit_rates: the rates are not those of disk_rates")
    N_ = u_ + v_
    dN = du + dv
    dx = sp.simplify((dv * N_ - v_ * dN) / N_**2)
    dsigma = -dN / N_                            # dσ/ds
    psi_ = sp.simplify((dx / dsigma).subs(v_, k * u_))
    ds = sp.simplify((1 / dsigma).subs(v_, k * u_) / (u_ * (1 + k)))  # ds/dσ / N
    psi_expected = -(kappa2 * Ff(k) - k * Mf(k)) / ((1 + k) * (kappa2 * Ff(k) + Mf(k)))
    ds_expected = kappa2 / (kappa2 * Ff(k) + Mf(k))
    if not is_zero(psi_ - psi_expected) or not is_zero(ds - ds_expected):
        raise DerivationError(f"disk orbit: dx/dσ = {psi_}, ds/dσ/N = {ds}")
    return psi_expected, ds_expected


@lru_cache(maxsize=None)
def disk_thresholds(pressure: str = "uniform") -> tuple[sp.Expr, sp.Expr]:
    """(κ_∞², κ_0²) = (lim kM / F(∞), M(0)/F'(0)): the regimes of the disk in κ² (module notes).

    >>> disk_thresholds()                                        # (κ_∞², κ_0²) of the uniform disk
    (1/4, 2/3)
    """
    L = limits(pressure)
    return sp.simplify(L["kM_inf"] / L["F_inf"]), sp.simplify(L["M0"] / L["dF0"])


def disk_fixed_point_function(pressure: str = "uniform") -> tuple[sp.Expr, sp.Expr]:
    """g(k) = κ² F(k) − k M(k) on (k ≤ 1, k > 1): its zero is the terminal ratio k* (module notes).

    >>> disk_fixed_point_function("hertz")[0]
    -9*pi*k**5/128 - 3*pi*k**3*kappa2/32 + 3*pi*k**3/16 + 3*pi*k*kappa2/8 - 3*pi*k/16
    """
    pressure = _args.pressure(pressure)
    Fb = contact.branches("force", pressure)
    Mb = contact.branches("moment", pressure)
    return tuple(sp.expand(kappa2 * Fv - k * Mv) for Fv, Mv in zip(Fb, Mb))


@lru_cache(maxsize=None)
def _mp_functions(pressure: str) -> tuple:
    inner, outer = disk_fixed_point_function(pressure)
    return (sp.lambdify((k, kappa2), inner, "mpmath"), sp.lambdify((k, kappa2), outer, "mpmath"))


def mpmath_law(quantity: str, pressure: str = "uniform"):
    """X(k) from the closed forms, for mpmath numbers (k = 1 by its exact limit).

    >>> F = mpmath_law("force")
    >>> mpmath.nstr(F(mpmath.mpf(1) / 2), 12), mpmath.nstr(F(1), 12), mpmath.nstr(8 / (3 * mpmath.pi), 12)
    ('0.48384375563', '0.848826363157', '0.848826363157')
    """
    inner, outer = (sp.lambdify(k, b, "mpmath") for b in contact.branches(_name(quantity), pressure))
    at_one = limits(pressure)[{"force": "F1", "moment": "M1", "moment_about_ic": "Mh1"}[quantity]]

    def value(x):
        x = mpmath.mpf(x)
        if x == 1:
            return mpmath.mpf(sp.N(at_one, mpmath.mp.dps + 10))
        return inner(x) if x < 1 else outer(x)

    return value


def disk_terminal_ratio(kappa2_value: object, pressure: str = "uniform", dps: int = 30):
    """The terminal ratio k* = v/(aω) of the sliding–spinning disk: exact where it is algebraic,
    else an mpmath mpf to ``dps`` digits.

    κ² is taken exactly: a rational (int, ``fractions.Fraction``, SymPy ``Rational``) as itself, a
    float as its binary value (``0.3`` is 5404319552844595/2^54, not 3/10).  Returned:

    * ``sympy.S.Zero`` for κ² ≥ κ_0² (the slip dies faster), ``sympy.oo`` for κ² ≤ κ_∞² (the spin
      dies faster), both exact;
    * Hertz pressure, k* ≤ 1 (κ² ≥ 1/4, where κ²F(1) = M(1)): on k ≤ 1 F and M are polynomials
      and g/k = (κ²F − kM)/k a quadratic in k², so k* is the exact root, a SymPy expression
      (√6/3 at κ² = 3/10);
    * otherwise (uniform pressure, whose branches hold E and K; Hertz with 1/5 < κ² < 1/4, where
      k* > 1 lies on the branch with asin(1/k)) an mpf, the zero of g(k) = κ² F − k M of the
      closed forms bracketed in x = k/(1 + k) and refined by the Anderson–Björck method.

    >>> disk_terminal_ratio(sp.Rational(3, 10), "hertz")
    sqrt(6)/3
    >>> mpmath.nstr(disk_terminal_ratio(sp.Rational(1, 2), dps=15), 12)    # the uniform disk, κ² = 1/2
    '0.653001789206'
    >>> disk_terminal_ratio(1), disk_terminal_ratio(sp.Rational(1, 5))
    (0, oo)
    >>> disk_terminal_ratio(-1)
    Traceback (most recent call last):
        ...
    ValueError: kappa2 must be positive, got -1.0
    """
    pressure = _args.pressure(pressure)
    dps = _args.integer("dps", dps, minimum=15)
    kap = _args.real("kappa2", kappa2_value, positive=True)
    exact_input = _args.scalar(kappa2_value)
    kap_exact = sp.Rational(exact_input) if isinstance(exact_input, numbers.Rational) else sp.Rational(kap)
    lo, hi = disk_thresholds(pressure)
    if kap_exact >= hi:
        return sp.S.Zero
    if kap_exact <= lo:
        return sp.oo
    if pressure == "hertz":
        inner = disk_fixed_point_function("hertz")[0]
        roots = [r for r in sp.solve(sp.cancel(inner.subs(kappa2, kap_exact) / k), k)
                 if r.is_positive and r <= 1]
        if roots:
            return min(roots, key=lambda r: sp.N(r, 30))
    f_in, f_out = _mp_functions(pressure)
    with mpmath.workdps(dps + 15):
        kv = mpmath.mpf(sp.N(kap_exact, dps + 20))

        def g(x):
            kk = x / (1 - x)
            if kk == 1:
                L = limits(pressure)
                return kv * mpmath.mpf(sp.N(L["F1"], dps + 20)) - mpmath.mpf(sp.N(L["M1"], dps + 20))
            return f_in(kk, kv) if kk < 1 else f_out(kk, kv)

        kstar = _root_in_x(g, dps)
    with mpmath.workdps(dps):
        return +kstar


def _terminal_ratio_mpf(kappa2_value: object, pressure: str, dps: int):
    """:func:`disk_terminal_ratio` as an mpf at the working precision (0, +inf, or k* to ``dps`` digits)."""
    kstar = disk_terminal_ratio(kappa2_value, pressure, dps=dps)
    if kstar is sp.oo:
        return mpmath.inf
    return mpmath.mpf(sp.N(kstar, dps + 10)) if isinstance(kstar, sp.Basic) else kstar


def _root_in_x(g, dps: int):
    """k* from the zero of g(x), x = k/(1 + k), g < 0 near x = 0 and > 0 near 1: bisection to a
    small bracket, then a bracketing secant method (Anderson–Björck)."""
    a_, b_ = mpmath.mpf("1e-6"), 1 - mpmath.mpf("1e-6")
    if not (g(a_) < 0 < g(b_)):  # g ≈ k(κ²F'(0) − M(0)) < 0 at 0, → κ²F(∞) − lim kM > 0 at ∞
        raise DerivationError("g(k) = κ²F − kM does not change sign from − to + on the bracket")
    for _ in range(40):
        mid = (a_ + b_) / 2
        if g(mid) < 0:
            a_ = mid
        else:
            b_ = mid
    x = mpmath.findroot(g, (a_, b_), solver="anderson", tol=mpmath.mpf(10) ** (-dps - 8))
    return x / (1 - x)


# ---------------------------------------------------------------- the annulus ------------------

def annulus_law(beta: object) -> tuple:
    """(F, M) of a uniformly loaded annulus b ≤ ρ ≤ a, β = b/a ∈ [0, 1), in units of N f and N f a,
    as functions of k = v/(aω) for mpmath numbers.

    Uniform pressure is additive: the annulus is the disk of radius a less the disk of radius b at
    the same σ, and a disk of radius r contributes f σ π r² F(v/(rω)) and f σ π r³ M(v/(rω)).
    With N = σπa²(1 − β²):

        F_β(k) = (F(k) − β² F(k/β))/(1 − β²),     M_β(k) = (M(k) − β³ M(k/β))/(1 − β²).

    >>> F, M = annulus_law(0.5)
    >>> mpmath.nstr(F(1), 12), mpmath.nstr(M(1), 12)
    ('0.809205980456', '0.355954628356')
    >>> annulus_law(1)
    Traceback (most recent call last):
        ...
    ValueError: beta must be < 1 (beta = 1 is the thin ring: ring_terminal_ratio)
    """
    b = _args.mp_real("beta", beta, nonnegative=True, maximum=mpmath.mpf(1))
    if b == 1:
        raise ValueError("beta must be < 1 (beta = 1 is the thin ring: ring_terminal_ratio)")
    F, M = mpmath_law("force"), mpmath_law("moment")

    def force(x):
        return (F(x) - (b**2 * F(x / b) if b else 0)) / (1 - b**2)

    def moment(x):
        return (M(x) - (b**3 * M(x / b) if b else 0)) / (1 - b**2)

    return force, moment


def annulus_thresholds(beta: object = None) -> tuple[sp.Expr, sp.Expr]:
    """(κ_∞², κ_0²) of the annulus (:func:`annulus_law`), exact in β (a symbol if not given):
    F_β'(0) = (1 − β)F'(0)/(1 − β²), M_β(0) = (1 − β³)M(0)/(1 − β²), F_β(∞) = F(∞),
    lim kM_β = (1 − β⁴) lim kM/(1 − β²), from the disk's :func:`limits`.

    >>> annulus_thresholds()
    ((beta**2 + 1)/4, 2*(beta**2 + beta + 1)/3)
    """
    b = sp.Symbol("beta", nonnegative=True) if beta is None else sp.nsimplify(beta)
    L = limits("uniform")
    dF0 = (1 - b) * L["dF0"] / (1 - b**2)
    M0 = (1 - b**3) * L["M0"] / (1 - b**2)
    kM = (1 - b**4) * L["kM_inf"] / (1 - b**2)
    return sp.factor(sp.cancel(kM / L["F_inf"])), sp.factor(sp.cancel(M0 / dF0))


def annulus_terminal_ratio(beta: object, kappa2_value: object = None, dps: int = 30):
    """k* of a disk whose face is a uniformly loaded annulus β = b/a (:func:`annulus_law`), to
    ``dps`` digits; κ² defaults to (1 + β²)/2, a uniform annular body (I = m(a² + b²)/2).

    >>> mpmath.nstr(annulus_terminal_ratio(0.5, dps=15), 12)
    '0.774468869913'
    """
    dps = _args.integer("dps", dps, minimum=15)
    with mpmath.workdps(dps + 15):
        b = _args.mp_real("beta", beta, nonnegative=True, maximum=mpmath.mpf(1))
        kap = (1 + b**2) / 2 if kappa2_value is None else _args.mp_real("kappa2", kappa2_value, positive=True)
        lo, hi = annulus_thresholds_mp(b)
        if kap >= hi:
            return mpmath.mpf(0)
        if kap <= lo:
            return mpmath.inf
        F, M = annulus_law(b)
        kstar = _root_in_x(lambda x: kap * F(x / (1 - x)) - x / (1 - x) * M(x / (1 - x)), dps)
    with mpmath.workdps(dps):
        return +kstar


def annulus_thresholds_mp(b) -> tuple:
    """:func:`annulus_thresholds` at an mpmath β."""
    lo, hi = annulus_thresholds()
    beta = sp.Symbol("beta", nonnegative=True)
    return tuple(sp.lambdify(beta, t, "mpmath")(b) for t in (lo, hi))


def _gauss_legendre(n: int) -> list:
    """(x, w) of n-point Gauss–Legendre on [0, 1], at the working precision (Newton from NumPy's)."""
    import numpy as np

    out = []
    for x0 in np.polynomial.legendre.leggauss(n)[0]:
        x = mpmath.findroot(lambda t: mpmath.legendre(n, t), mpmath.mpf(float(x0)))
        dP = mpmath.diff(lambda t: mpmath.legendre(n, t), x)
        out.append(((x + 1) / 2, 1 / ((1 - x**2) * dP**2)))
    return out


def _tanh_sinh(a, b, level: int) -> list:
    """(x, w, x − a, b − x) of the tanh-sinh rule on [a, b], step 2^−level, |t| ≤ 4."""
    h = mpmath.mpf(2) ** (-level)
    half = (b - a) / 2
    out = []
    for j in range(-(4 * 2**level), 4 * 2**level + 1):
        t = j * h
        z = mpmath.pi / 2 * mpmath.sinh(t)
        w = half * (mpmath.pi / 2) * mpmath.cosh(t) / mpmath.cosh(z) ** 2 * h
        to_b = 2 * half / (1 + mpmath.exp(2 * z))      # b − x, without cancellation
        to_a = 2 * half / (1 + mpmath.exp(-2 * z))     # x − a
        out.append((a + to_a if to_a < to_b else b - to_b, w, to_a, to_b))
    return out


def disk_motion_reference(kappa2_value: object, k0: object, k_end: object = None,
                          pressure: str = "uniform", dps: int = 30, level: int = 6) -> tuple:
    """(s/u_0, u/u_0) of the disk when k = v/u reaches ``k_end`` from ``k0`` (s = f g t, u = aω);
    ``k_end=None``: at the stop (k → k*, u → 0; for 0 < k* < ∞).

    From the rates alone (:func:`disk_rates`; not the σ-quadrature of the float64 code):
    d ln u/dk = M/g and ds = −κ² u dk/g, g = κ²F − kM, so with p = M(k*)/g'(k*) (0 if k* is 0
    or ∞)

        ln(u/u_0) = p ln((k* − k)/(k* − k_0)) + ∫_{k_0}^{k} (M/g − p/(k' − k*)) dk',
        s = −κ² ∫_{k_0}^{k} u/g dk;

    the outer integral by tanh-sinh (step 2^−``level``; split at k = 1, where the law is not
    analytic; the endpoint singularity |k − k*|^(p−1) at the stop is the rule's strength), the
    inner one accumulated between consecutive outer nodes by 6-point Gauss–Legendre, in mpmath
    at dps + 10 digits, on the closed forms (:func:`mpmath_law`).

    >>> s, u = disk_motion_reference(sp.Rational(1, 2), 1, dps=15, level=4)    # from k_0 = 1 to the stop
    >>> mpmath.nstr(s, 12), u
    ('1.34029828212', mpf('0.0'))
    """
    pressure = _args.pressure(pressure)
    dps = _args.integer("dps", dps, minimum=15)
    level = _args.integer("level", level, minimum=2)
    with mpmath.workdps(dps + 10):
        kap = _args.mp_real("kappa2", kappa2_value, positive=True)
        kk0 = _args.mp_real("k0", k0, positive=True)
        kstar = _terminal_ratio_mpf(kap, pressure, dps + 10)
        F, M = mpmath_law("force", pressure), mpmath_law("moment", pressure)

        def g(x):
            return kap * F(x) - x * M(x)

        finite = 0 < kstar < mpmath.inf
        if k_end is None:
            if not finite:
                raise ValueError("k_end must be given when the terminal ratio is 0 or inf")
            kend = kstar
        else:
            kend = _args.mp_real("k_end", k_end, positive=True)
            if not (min(kk0, kstar) <= kend <= max(kk0, kstar)) or kend == kstar:
                raise ValueError(f"k_end must lie between k0 = {mpmath.nstr(kk0, 15)} and the "
                                 f"terminal ratio {mpmath.nstr(kstar, 15)} (k* itself: k_end=None)")
        p = M(kstar) / mpmath.diff(g, kstar) if finite else mpmath.mpf(0)
        sign = 1 if kend > kk0 else -1
        cuts = [mpmath.mpf(1)] if min(kk0, kend) < 1 < max(kk0, kend) else []
        ends = sorted([kk0, kend, *cuts])
        nodes = []  # (x, weight, |x − k*|)
        for a, b in zip(ends[:-1], ends[1:]):
            for x, wt, to_a, to_b in _tanh_sinh(a, b, level):
                dist = (to_b if b == kstar else to_a if a == kstar else abs(x - kstar)) if finite else None
                nodes.append((x, wt, dist))
        nodes.sort(key=lambda t: t[0], reverse=sign < 0)
        gl = _gauss_legendre(6)

        def reg(x):
            return M(x) / g(x) - (p / (x - kstar) if finite else 0)

        inner, prev = mpmath.mpf(0), kk0
        s_total = mpmath.mpf(0)
        d_stop = mpmath.mpf(10) ** (-dps) * max(1, kstar) if finite else 0
        u_last = None
        for x, wt, dist in nodes:
            if finite and dist < d_stop:
                # beyond: u ≈ u_c (d/d_c)^p, |g| ≈ g'(k*) d: the rest is κ² u_c/(g'(k*) p) (1 + O(d_c))
                s_total += u_last / M(kstar) if u_last is not None else 0  # g'(k*) p = M(k*)
                break
            inner += (x - prev) * mpmath.fsum(wj * reg(prev + (x - prev) * xj) for xj, wj in gl)
            prev = x
            log_u = inner + (p * mpmath.log(dist / abs(kstar - kk0)) if finite else 0)
            gx = g(x)
            if gx == 0:
                continue
            s_total += wt * mpmath.exp(log_u) / abs(gx)   # −(u/g) dk > 0 along the motion
            u_last = mpmath.exp(log_u)
        s_total *= kap
        if k_end is None:
            u_end = mpmath.mpf(0)
        else:
            inner += (kend - prev) * mpmath.fsum(wj * reg(prev + (kend - prev) * xj) for xj, wj in gl)
            u_end = mpmath.exp(inner + (p * mpmath.log(abs(kstar - kend) / abs(kstar - kk0)) if finite else 0))
    with mpmath.workdps(dps):
        return +s_total, +u_end


# ---------------------------------------------------------------- two-point Padé fits -----------

@lru_cache(maxsize=None)
def exact_series(name: str, order: int) -> tuple[tuple, tuple]:
    """(coefficients of k^0 … at 0, of k^0, k^−1, … at ∞) of the uniform-pressure law, exact
    (:func:`series_at_zero`, :func:`series_at_infinity`), in the convention of pade.exact_series.

    >>> exact_series("force", 3)
    ((0, 1, 0), (1, 0, -1/8))
    """
    order = _args.integer("order", order, minimum=1)
    s0, s1 = series_at_zero(_name(name), order), series_at_infinity(name, order)
    return (tuple(sp.expand(s0).coeff(k, j) for j in range(order)),
            tuple(sp.expand(s1).coeff(w, j) for j in range(order)))


def two_point_pade(name: str, n: int, a: int) -> sp.Expr | None:
    """The two-point Padé law of the uniform pressure: type [n/n] (F) or [n−1/n] (M) matching
    ``a`` series coefficients at k = 0 and 2n − a at ∞ (:func:`rational.two_point_pade` with the
    series of this law); None if no such law exists.  n = 1, a = 1 is the analogue of (1.4), (1.6):
    F ≈ k/(1 + k), M ≈ 2/(3 + 8k).

    >>> two_point_pade("force", 1, 1), two_point_pade("moment", 1, 1)
    (k/(k + 1), 2/(3*(8*k/3 + 1)))
    """
    from . import rational

    n = _args.integer("n", n, minimum=1)
    return rational.two_point_pade(_name(name), n, a, series=exact_series(name, 2 * n + 3))


def _has_positive_pole(law: sp.Expr) -> bool:
    den = sp.fraction(sp.cancel(law))[1]
    return any(r.is_real and r > 0 for r in sp.Poly(den, k).nroots(n=30)) if sp.degree(den, k) > 0 else False


def pade_max_error(law: sp.Expr, name: str, dps: int = 30, npts: int = 400) -> tuple[float, float]:
    """(max |law/X − 1| over k ≥ 0, the k where it is attained) against the exact uniform law:
    *measured*, not proved (a sample and a refinement of its largest point; the Hertz fits and
    ladders are proved by :mod:`contensou_sym.proofs`).

    Sampled at ``npts`` Chebyshev points in t = k/(1 + k) ∈ (0, 1) (both ends included through
    the limits: the fits match the exact values there), the largest refined by golden-section
    search on its two neighbouring intervals; the closed forms in mpmath (:func:`mpmath_law`).

    >>> err, at = pade_max_error(two_point_pade("force", 1, 1), "force", dps=15, npts=100)
    >>> print(f"{err:.6f} at k = {at:.6f}")                     # 1/2 against F(1) = 8/(3π)
    0.410951 at k = 1.000000
    """
    R = sp.lambdify(k, law, "mpmath")
    X = mpmath_law(name)
    with mpmath.workdps(dps):
        def err(t):
            kk = t / (1 - t)
            return abs(R(kk) / X(kk) - 1)

        ts = [(1 - mpmath.cospi(mpmath.mpf(i) / npts)) / 2 for i in range(1, npts)]
        es = [err(t) for t in ts]
        i = max(range(len(es)), key=lambda j: es[j])
        lo, hi = ts[max(i - 1, 0)], ts[min(i + 1, len(ts) - 1)]
        phi = (mpmath.sqrt(5) - 1) / 2
        for _ in range(60):
            m1, m2 = hi - phi * (hi - lo), lo + phi * (hi - lo)
            if err(m1) > err(m2):
                hi = m2
            else:
                lo = m1
        t = (lo + hi) / 2
        return float(max(err(t), es[i])), float(t / (1 - t))


def pade_fits(max_n: int = 3) -> dict:
    """{(name, n): [(a, law, max rel. error, at k) for every split a that gives a law without
    a pole on k ≥ 0]}: the uniform-pressure two-point Padé family (:func:`two_point_pade`).

    >>> fits = pade_fits(1)
    >>> [(a, law) for a, law, err, at in fits[("moment", 1)]]
    [(1, 2/(3*(8*k/3 + 1)))]
    """
    max_n = _args.integer("max_n", max_n, minimum=1)
    out = {}
    for name in ("force", "moment"):
        for n in range(1, max_n + 1):
            rows = []
            for a in range(1, 2 * n):
                law = two_point_pade(name, n, a)
                if law is None or _has_positive_pole(law):
                    continue
                rows.append((a, law, *pade_max_error(law, name)))
            out[(name, n)] = rows
    return out


# ---------------------------------------------------------------- the thin ring -----------------

def ring_law_integrands() -> tuple[sp.Expr, sp.Expr]:
    """(F, M) integrands per dψ of a thin ring contact (radius a = ε, line load N/(2πa)), per N f.

    The point P = C + a(cos ψ, sin ψ) slips with v ŷ + ω ẑ × (P − C), i.e. aω·(−sin ψ, k + cos ψ);
    Coulomb's element −(N f/2π) û dψ gives F = (1/2π)∫(k + cos ψ)/|u| dψ and, with the lever
    (P − C) × dF, M = (1/2π)∫(1 + k cos ψ)/|u| dψ, |u| = sqrt(1 + k² + 2k cos ψ).

    >>> ring_law_integrands()[0]
    (k + cos(psi))/(2*pi*sqrt(k**2 + 2*k*cos(psi) + 1))
    """
    u = sp.Matrix([-sp.sin(psi), k + sp.cos(psi)])
    norm = sp.sqrt(sp.simplify(u.dot(u)))
    dF = -u / norm / (2 * sp.pi)
    lever = sp.Matrix([sp.cos(psi), sp.sin(psi)])
    F_int = sp.simplify(-dF[1])
    M_int = sp.simplify(-(lever[0] * dF[1] - lever[1] * dF[0]))
    return F_int, M_int


def ring_terminal_ratio() -> sp.Integer:
    """k* = 1 for a thin ring (κ² = 1, contact on the rim), derived.

    κ²F − kM has the integrand (1 − k²) cos ψ /(2π|u|) (checked exactly), and
    ∫_0^{2π} cos ψ/|u| dψ < 0 for k > 0: pairing ψ with π − ψ (cos ψ = c ↦ −c) gives
    c·(1/|u|(c) − 1/|u|(−c)) < 0 for c > 0, since |u|²(c) − |u|²(−c) = 4kc > 0.  So the sign of
    κ²F − kM is that of k² − 1: k rises below 1 and falls above it.

    >>> ring_terminal_ratio()
    1
    """
    F_int, M_int = ring_law_integrands()
    norm = sp.sqrt(1 + k**2 + 2 * k * sp.cos(psi))
    combination = 1 * F_int - k * M_int
    if not is_zero(combination - (1 - k**2) * sp.cos(psi) / (2 * sp.pi * norm)):
        raise DerivationError(f"ring: κ²F − kM integrand is {combination}")
    c_pos = c_psi
    gap = sp.expand((1 + k**2 + 2 * k * c_pos) - (1 + k**2 - 2 * k * c_pos))
    if not gap.is_positive:
        raise DerivationError(f"ring: |u|²(c) − |u|²(−c) = {gap} is not positive")
    return sp.Integer(1)


# ---------------------------------------------------------------- series and constants of the float64 code

def constant_factor(expr: sp.Expr, side: str) -> tuple[sp.Expr, sp.Expr]:
    """(c, A'·E + B'·K) with expr = c·(A'E + B'K), c the constant factor of A (one rounding in float64).

    >>> constant_factor(branches("force")[0], "inner")
    (4/(3*pi), (k - 1)*(k + 1)*elliptic_k(k**2)/k + (k**2 + 1)*elliptic_e(k**2)/k)
    """
    A, B = elliptic_parts(expr, side)
    c = sp.factor(A).as_independent(k)[0]
    m = parameter(side)
    rest = sp.factor(A / c) * sp.elliptic_e(m) + sp.factor(B / c) * sp.elliptic_k(m)
    if not is_zero(c * rest - expr) or rest.has(sp.pi):
        raise DerivationError(f"cannot take a constant factor out of {expr}")
    return c, rest


def elliptic_coefficients(n: int) -> tuple[list, list]:
    """Taylor coefficients in m of K(m) and E(m): (π/2)((1/2)_j/j!)² and the same/(1 − 2j).

    (The binomial series of (1 − m sin²φ)^(∓1/2) integrated termwise with the Wallis integrals
    ∫_0^{π/2} sin^{2j} = (π/2)(1/2)_j/j!.)  The first terms are checked against SymPy's series.

    >>> K, E = elliptic_coefficients(6)
    >>> K[:3], E[:3]
    ([pi/2, pi/8, 9*pi/128], [pi/2, -pi/8, -3*pi/128])
    """
    c = [sp.pi / 2 * (sp.rf(sp.Rational(1, 2), j) / sp.factorial(j)) ** 2 for j in range(n)]
    Kc, Ec = c, [cj / (1 - 2 * j) for j, cj in enumerate(c)]
    mm = m_param
    for coeffs, fn in ((Kc, sp.elliptic_k), (Ec, sp.elliptic_e)):
        ser = sp.series(fn(mm), mm, 0, 6).removeO()
        if not is_zero(ser - sum(coeffs[j] * mm**j for j in range(6))):
            raise DerivationError(f"the series of {fn.__name__} is not the binomial–Wallis one")
    return Kc, Ec


def parameter_series(expr: sp.Expr, side: str, n: int) -> list:
    """Coefficients c_0 … c_{n−1} of expr = Σ c_j p^j, p = k² (inner) or 1/k² (outer), exact.

    expr = A·E(p) + B·K(p) with A, B Laurent polynomials in p; the negative powers must cancel
    (checked exactly on the truncated series).

    >>> parameter_series(branches("force")[0] / k, "inner", 5)    # F/k in powers of k²
    [1, -1/8, -1/64, -5/1024, -35/16384]
    """
    A, B = elliptic_parts(expr, side)
    p = m_param
    to_p = {k: sp.sqrt(p)} if side == "inner" else {k: 1 / sp.sqrt(p)}
    A, B = (sp.expand(sp.simplify(X.subs(to_p))) for X in (A, B))
    low = min(int(sp.Poly(sp.expand(X * p**8), p).monoms()[-1][0]) - 8 for X in (A, B) if X != 0)
    Kc, Ec = elliptic_coefficients(n - low + 1)
    out = {}
    for X, series in ((A, Ec), (B, Kc)):
        for (e,), c in sp.Poly(sp.expand(X * p ** (-low)), p).terms():
            for j, s in enumerate(series):
                out[e + low + j] = out.get(e + low + j, 0) + c * s
    for e in range(low, 0):
        if not is_zero(out.get(e, 0)):
            raise DerivationError(f"{expr}: the p^{e} terms do not cancel")
    if any(sp.sympify(out.get(j, 0)).has(sp.sqrt(p)) for j in range(n)):
        raise DerivationError(f"{expr}: not a series in p")
    return [sp.expand(out.get(j, 0)) for j in range(n)]


def agm_steps(mc_min: object = sp.Rational(1, 2**53), bits: int = 110) -> int:
    """The least n such that n AGM steps give K(m) and Σ_j 2^(j−1) c_j² to 2^(−bits) for mc ≥ mc_min.

    AGM(1, b_0), b_0 = sqrt(mc): the tail after step n is bounded by its first neglected term
    times 2 (c_{j+1} ≤ c_j²/(4 a_{j+1}) once c_j < a_j: each later term is below the square of the
    one before), and the terms decrease with b_0 at every j (a smaller b_0 is farther from the
    mean), so mc_min is the worst case.  Computed in mpmath at 60 digits; a_n − b_n is bounded too.

    >>> agm_steps()
    9
    """
    with mpmath.workdps(60):
        a, b = mpmath.mpf(1), mpmath.sqrt(mpmath.mpf(sp.N(sp.sympify(mc_min), 70)))
        power = mpmath.mpf(1) / 2
        tol = mpmath.mpf(2) ** (-bits)
        for n in range(1, 40):
            c = (a - b) / 2
            a, b = (a + b) / 2, mpmath.sqrt(a * b)
            power *= 2
            nxt = (a - b) / 2
            if c < a / 4 and 2 * power * 2 * nxt**2 < tol and (a - b) / a < tol:
                return n
    raise DerivationError("the AGM did not converge in 40 steps")
