"""The similarity reduction of the sphere's slip phase: exact orbits and slip time (section 2).

For u = Rω_z > 0 the pair (u, v) of (2.6) obeys

    du/dτ = −5μ²u/(16μu + 15πv),      dv/dτ = −7v/(8μu + 3πv),

whose right-hand sides are homogeneous of degree 0: the group (u, v, τ) → (λu, λv, λτ) maps
solutions to solutions.  Its canonical coordinates q = v/u, p = ln v separate the variables:

    dp/dq = 7(16μ + 15πq) / (q (a + bq)),   a = 8μ(14 − 5μ²),  b = 15π(7 − μ²),

which integrates in elementary functions (:func:`orbit`):

    v = v_0 (q/q_0)^(n_q) ((a + bq)/(a + bq_0))^(n_b),   u = v/q,
    n_q = 14/(14 − 5μ²),  n_b = −21μ²/((7 − μ²)(14 − 5μ²)).

Along an orbit dτ/dq = −u(q) P(q)/(q (a + bq)), P(q) = (16μ + 15πq)(8μ + 3πq), and the slip time
from (u, v), τ* = u T(v/u), is (:func:`stop_time`)

    T(q) = 16/(5μ) + (3π/7) q + K (₂F₁(1, e; 1 + s; −bq/a) − 1),

with s = n_q − 1 = 5μ²/(14 − 5μ²), e = s + n_b = μ²/(7 − μ²) and K a rational function of μ
(:func:`stop_time_parts`).  ₂F₁ is Gauss's hypergeometric function; equivalently
₂F₁(1, e; 1+s; −bq/a) = (1 − x)^e ₂F₁(s, e; 1 + s; x) = (1 − x)^e s x^(−s) B(x; s, 1 − e) with
x = bq/(a + bq) (Pfaff's transformation, then the incomplete beta function): see
:func:`stop_time_beta_form`.

Public API (the small-μ asymptotics of :mod:`asymptotics` builds on it):

    planar_rates()          (du/dτ, dv/dτ) for u > 0, from :func:`sphere.reduced_system`
    scaling_residuals()     the group symmetry, residuals that are 0
    canonical_equation()    dp/dq
    orbit_constants()       {'a', 'b', 'n_q', 'n_b', 's', 'e'}
    orbit()                 (u(q), v(q)) through (u_0, v_0), q_0 = v_0/u_0
    time_density()          dτ/dq along the orbit through (u_0, v_0)
    stop_time()             τ*(u_0, v_0) closed form (SymPy ``hyper``)
    stop_time_parts()       {'T0', 'T1', 'K', 'F'}: T(q) = T0 + T1 q + K (F − 1)
    homogeneous_system()    (2.7): d/dβ of (u, v), and dτ/dβ (2.8)
    ray_solutions()         every u = A/β, v = B/β of (2.7)
    end_of_slip()           exponents of u, v near τ* (in β and in τ*−τ)
"""

from __future__ import annotations

from functools import lru_cache

import mpmath as mp
import sympy as sp

from ..base import args as _args
from . import closed_forms, sphere
from .calculus import DerivationError, is_zero
from .symbols import A_ray, B_ray, alpha, beta, lam, mu, q_0, q_ratio, u, u_0, up, v, v_0
from ..base.store import stored

__all__ = [
    "planar_rates",
    "scaling_residuals",
    "canonical_equation",
    "orbit_constants",
    "orbit",
    "time_density",
    "stop_time",
    "stop_time_parts",
    "stop_time_beta_form",
    "stop_time_rate_residual",
    "axis_limits",
    "homogeneous_system",
    "ray_solutions",
    "end_of_slip",
]

q = q_ratio


@lru_cache(maxsize=None)
def planar_rates() -> tuple[sp.Expr, sp.Expr]:
    """(du/dτ, dv/dτ) of (2.6) on u > 0 (α drops out): −5μ²u/(16μu + 15πv), −7v/(8μu + 3πv).

    >>> planar_rates()
    (-5*mu**2*u/(16*mu*u + 15*pi*v), -7*v/(8*mu*u + 3*pi*v))
    """
    rhs = sphere.reduced_system()
    du, dv = (sp.simplify(rhs[s].subs(u, up)) for s in (u, v))
    if du.has(alpha) or dv.has(alpha):
        raise DerivationError("the (u, v) subsystem depends on α")
    return du, dv


def scaling_residuals() -> tuple[sp.Expr, sp.Expr]:
    """The group (u, v, τ) → (λu, λv, λτ): d(λu)/d(λτ) = du/dτ at (λu, λv); both residuals are 0.

    >>> scaling_residuals()
    (0, 0)
    """
    du, dv = planar_rates()
    scaled = {up: lam * up, v: lam * v}
    return (sp.simplify(lam * du.subs(scaled, simultaneous=True) / lam - du),
            sp.simplify(lam * dv.subs(scaled, simultaneous=True) / lam - dv))


@lru_cache(maxsize=None)
def canonical_equation() -> sp.Expr:
    """dp/dq with q = v/u, p = ln v: (d ln v/dτ)/(dq/dτ), a function of q alone (separable).

    >>> canonical_equation()
    -7*(16*mu + 15*pi*q)/(q*(40*mu**3 + 15*pi*mu**2*q - 112*mu - 105*pi*q))
    """
    du, dv = planar_rates()
    dlnv = dv / v
    dq = (dv * up - v * du) / up**2
    expr = sp.cancel((dlnv / dq).subs(v, q * up))
    if expr.has(up):
        raise DerivationError(f"dp/dq still depends on u: {expr}")
    return sp.factor(expr)


@stored
def orbit_constants() -> dict[str, sp.Expr]:
    """a, b with dp/dq = 7(16μ + 15πq)/(q(a + bq)), and the exponents of the orbit.

    From the partial fractions dp/dq = n_q/q + n_b b/(a + bq):  n_q = 14/(14 − 5μ²),
    n_b = −21μ²/((7 − μ²)(14 − 5μ²)); s = n_q − 1 (exponent of u in q near q = 0) and
    e = s + n_b = μ²/(7 − μ²) (exponent of u in 1/q as q → ∞, up to the factor q).

    >>> c = orbit_constants()
    >>> c["a"], c["b"], c["e"]
    (-8*mu*(5*mu**2 - 14), -15*pi*(mu**2 - 7), -mu**2/(mu**2 - 7))
    """
    expr = canonical_equation()
    num, den = sp.fraction(sp.cancel(expr))
    den_poly = sp.Poly(den, q)
    if den_poly.degree() != 2 or den_poly.coeff_monomial(1) != 0:
        raise DerivationError(f"dp/dq denominator is not q(a + bq): {den}")
    lead = sp.Poly(num, q).LC() / 105 / sp.pi  # normalise the numerator to 7(16μ + 15πq)
    a_ = sp.factor(den_poly.coeff_monomial(q) * lead)
    b_ = sp.factor(den_poly.coeff_monomial(q**2) * lead)
    pf = sp.apart(expr, q)
    n_q = sp.factor(sp.limit(q * expr, q, 0))
    n_b = sp.factor(sp.simplify((pf - n_q / q).subs(q, 0) * a_ / b_))
    if not is_zero(expr - (n_q / q + n_b * b_ / (a_ + b_ * q))):
        raise DerivationError("partial fractions of dp/dq do not recombine")
    s = sp.factor(n_q - 1)
    return {"a": a_, "b": b_, "n_q": n_q, "n_b": n_b, "s": s, "e": sp.factor(s + n_b)}


@lru_cache(maxsize=None)
def orbit() -> tuple[sp.Expr, sp.Expr]:
    """(u(q), v(q)) through (u_0, v_0): p = ∫ dp/dq dq, v = e^p, u = v/q.

    v = v_0 (q/q_0)^(n_q) ((a + bq)/(a + bq_0))^(n_b),  q_0 = v_0/u_0.  Built from the partial
    fractions of :func:`orbit_constants` and checked: d ln v/dq = dp/dq, v(q_0) = v_0.

    >>> u_q, v_q = orbit()
    >>> sp.simplify(u_q.subs(q, q_0) - v_0 / q_0), sp.simplify(v_q.subs(q, q_0) - v_0)
    (0, 0)
    """
    c = orbit_constants()
    v_q = v_0 * (q / q_0) ** c["n_q"] * ((c["a"] + c["b"] * q) / (c["a"] + c["b"] * q_0)) ** c["n_b"]
    if not is_zero(sp.diff(sp.expand_log(sp.log(v_q), force=True), q) - canonical_equation()):
        raise DerivationError("d ln v/dq of the orbit is not dp/dq")
    if not is_zero(v_q.subs(q, q_0) - v_0):
        raise DerivationError("the orbit does not pass through (u_0, v_0)")
    return v_q / q, v_q


@lru_cache(maxsize=None)
def time_density() -> sp.Expr:
    """dτ/dq along the orbit through (u_0, v_0): 1/(dq/dτ) with u = u(q); negative (q decreases).

    >>> sp.simplify(time_density().subs({q: q_0, v_0: q_0 * u_0, mu: 1}))     # −u P/(q(a + bq)) at q_0
    -u_0*(3*pi*q_0 + 8)*(15*pi*q_0 + 16)/(18*q_0*(5*pi*q_0 + 4))
    """
    du, dv = planar_rates()
    dq_dtau = sp.factor(sp.simplify(((dv * up - v * du) / up**2).subs(v, q * up)))
    u_q, _ = orbit()
    return (1 / dq_dtau).subs(up, u_q)


def _polynomial_P() -> sp.Expr:
    """P(q) = (16μ + 15πq)(8μ + 3πq): dτ/dq = −u(q) P(q)/(q (a + bq))."""
    c = orbit_constants()
    u_q, _ = orbit()
    P = sp.factor(sp.cancel(sp.powsimp(-time_density() * q * (c["a"] + c["b"] * q) / u_q, force=True)))
    if P.has(u_0) or P.has(v_0) or sp.Poly(P, q).degree() != 2:
        raise DerivationError(f"dτ/dq is not −u P/(q(a+bq)) with P quadratic: {P}")
    return P


@lru_cache(maxsize=None)
def stop_time_parts() -> dict[str, sp.Expr]:
    """T(q) = τ*/u at q = v/u:  T = T0 + T1 q + K (F − 1),  F = ₂F₁(1, e; 1 + s; −bq/a).

    Derivation.  τ* = ∫_0^{q_0} u(q) P(q)/(q(a + bq)) dq, u(q) = u_0 Π(q_0)/Π(q) ... written with
    I_j = ∫_0^{q_0} t^(s−1+j) (a + bt)^(n_b − 1) dt and P = P_0 + P_1 t + P_2 t².  The identity
    d/dt [t^(s+j) (a+bt)^(n_b)] = t^(s+j−1)(a+bt)^(n_b−1) [(s+j) a + (s+j+n_b) b t]  reduces I_1, I_2
    to I_0 plus elementary terms, and I_0 = q_0^s a^(n_b−1) ₂F₁(1 − n_b, s; 1 + s; −bq_0/a)/s, which
    Pfaff's transformation turns into (a+bq_0)^(n_b) q_0^s ₂F₁(1, e; 1+s; −bq_0/a)/(a s).

    >>> c = stop_time_parts()
    >>> c["T0"], c["T1"], c["K"]
    (16/(5*mu), 3*pi/7, -24/(5*mu))
    """
    c = orbit_constants()
    a_, b_, s, nb = c["a"], c["b"], c["s"], c["n_b"]
    P = sp.Poly(_polynomial_P(), q)
    P0, P1, P2 = (P.coeff_monomial(q**j) for j in range(3))
    # normalised integrals J_j = I_j · q_0^(−s) (a + bq_0)^(−n_b); J_0 is the unknown F-term
    J0 = sp.Symbol("J_0")
    J1 = (1 - s * a_ * J0) / ((s + nb) * b_)
    J2 = (q_0 - (s + 1) * a_ * J1) / ((s + 1 + nb) * b_)
    T = P0 * J0 + P1 * J1 + P2 * J2  # linear in J_0 and in q_0
    coeff_J0 = sp.cancel(sp.diff(T, J0))
    T1 = sp.factor(sp.cancel(sp.diff(T, q_0)))
    Tc = sp.cancel(T.subs({J0: 0, q_0: 0}))
    # J_0 = F/(a s):  T = Tc + T1 q + coeff/(a s) · F = (Tc + K) + T1 q + K (F − 1)
    K = sp.factor(sp.cancel(coeff_J0 / (a_ * s)))
    T0 = sp.factor(sp.cancel(Tc + K))
    F = sp.hyper([1, c["e"]], [1 + s], -b_ * q / a_)
    return {"T0": T0, "T1": T1, "K": K, "F": F}


@lru_cache(maxsize=None)
def stop_time() -> sp.Expr:
    """τ*(u_0, v_0) = u_0 T(v_0/u_0), T of :func:`stop_time_parts` (closed form with ₂F₁).

    >>> tau = stop_time().subs({mu: sp.Rational(1, 10), u_0: 1, v_0: 1})
    >>> print(f"{float(tau):.12g}")
    33.5801868286
    """
    c = stop_time_parts()
    T = c["T0"] + c["T1"] * q + c["K"] * (c["F"] - 1)
    return u_0 * T.subs(q, v_0 / u_0)


def stop_time_beta_form() -> sp.Expr:
    """T(q) with the ₂F₁ written as an incomplete beta function: F = (1−x)^(1−e) x^(−s) s B(x; s, 1 − e),

    x = bq/(a + bq) (Euler's integral with t = x-substitution; B(x; A, B) = ∫_0^x t^(A−1)(1−t)^(B−1) dt).

    >>> stop_time_beta_form().atoms(sp.Integral)              # B(x; s, 1 − e)
    {Integral(t**(-5*mu**2/(5*mu**2 - 14) - 1)*(1 - t)**(mu**2/(mu**2 - 7)), (t, 0, -15*pi*q*(mu**2 - 7)/(-8*mu*(5*mu**2 - 14) - 15*pi*q*(mu**2 - 7))))}
    """
    c, o = stop_time_parts(), orbit_constants()
    xx = o["b"] * q / (o["a"] + o["b"] * q)
    tt = sp.Symbol("t", positive=True)
    Bx = sp.Integral(tt ** (o["s"] - 1) * (1 - tt) ** (-o["e"]), (tt, 0, xx))
    F = (1 - xx) ** (1 - o["e"]) * xx ** (-o["s"]) * o["s"] * Bx
    return c["T0"] + c["T1"] * q + c["K"] * (F - 1)


def stop_time_rate_residual() -> tuple[sp.Expr, sp.Expr]:
    """Two residuals that are 0 iff :func:`stop_time` is the slip time.

    * along a solution the remaining time decreases at unit rate:
      (du/dτ) ∂τ*/∂u + (dv/dτ) ∂τ*/∂v + 1 = 0 (u, v in place of u_0, v_0);
    * at v = 0 the motion is du/dτ = −5μ/16, so τ*(u, 0) = 16u/(5μ).

    F'(z) is eliminated with the hypergeometric equation of F = ₂F₁(1, e; 1+s; z) reduced to first
    order, z(1 − z)F' + (s − e z)F = s (proved term by term in
    :func:`hypergeometric_identity_residual`).

    >>> stop_time_rate_residual()
    (0, 0)
    """
    du, dv = planar_rates()
    c, o = stop_time_parts(), orbit_constants()
    s_, e_ = o["s"], o["e"]
    zs = sp.Symbol("z", negative=True)
    Fs, dFs = sp.symbols("F dF")  # F(z) and F'(z) as plain symbols
    zval = -o["b"] * v / (o["a"] * up)
    T = c["T0"] + c["T1"] * v / up + c["K"] * (Fs - 1)
    G = up * T
    # chain rule by hand: ∂G/∂u = explicit + ∂G/∂F · F'(z) ∂z/∂u, likewise for v
    dG_du = sp.diff(G, up) + sp.diff(G, Fs) * dFs * sp.diff(zval, up)
    dG_dv = sp.diff(G, v) + sp.diff(G, Fs) * dFs * sp.diff(zval, v)
    rate = du * dG_du + dv * dG_dv + 1
    rate = rate.subs(dFs, (s_ - (s_ - e_ * zs) * Fs) / (zs * (1 - zs))).subs(zs, zval)
    r1 = sp.cancel(sp.together(rate))
    F0 = sp.hyperexpand(c["F"].subs(q, 0))
    r2 = sp.simplify(u_0 * (c["T0"] + c["K"] * (F0 - 1)) - axis_limits()["pure_pivot"])
    return r1, r2


def hypergeometric_identity_residual() -> sp.Expr:
    """(n + s) c_n − (n − 1 + e) c_(n−1), c_n = (1)_n (e)_n/((1+s)_n n!) the z^n coefficient of F.

    This is the coefficient of z^n (n ≥ 1) in z(1 − z)F' + (s − ez)F − s; the z^0 coefficient is
    s c_0 − s = 0.  Identically 0 in n.
    """
    o = orbit_constants()
    s_, e_ = o["s"], o["e"]
    n = sp.Symbol("n", integer=True, positive=True)

    def c(j):  # (1)_j (e)_j / ((1+s)_j j!) = Γ(e+j) Γ(1+s) / (Γ(e) Γ(1+s+j))
        return sp.gamma(e_ + j) * sp.gamma(1 + s_) / (sp.gamma(e_) * sp.gamma(1 + s_ + j))

    ratio = sp.gammasimp((n + s_) * c(n) / ((n - 1 + e_) * c(n - 1)))
    return sp.simplify(ratio - 1)


@lru_cache(maxsize=None)
def axis_limits() -> dict[str, sp.Expr]:
    """Motions on the axes and the limits of τ* there.

    * ``"pure_slip"``: u ≡ 0 solves (2.6) (du/dτ = 0), dv/dτ = −7/(3π): τ* = 3πv_0/7;
    * ``"pure_pivot"``: v ≡ 0, du/dτ = −5μ/16: τ* = 16u_0/(5μ);
    * ``"T(0)"``: lim T(q) as q → 0 (equals 16/(5μ): τ* is analytic in v_0 at v_0 = 0);
    * ``"slope_inf"``: lim T(q)/q as q → ∞ (equals 3π/7: τ* → 3πv_0/7 as u_0 → 0);
    * ``"slope_at_v0=0"``: ∂τ*/∂v_0 at v_0 = 0, T'(0) (= 15π/14, independent of μ);
    * ``"slope_at_u0=0"``: ∂τ*/∂u_0 at u_0 = 0, T0 − K (= 8/μ; ₂F₁ → 0 as q → ∞), approached like u_0^e;
    * ``"u0_exponent"``: the first non-analytic power of u_0 in τ* near u_0 = 0, 1 + e.

    >>> lim = axis_limits()
    >>> lim["pure_slip"], lim["pure_pivot"], lim["slope_at_v0=0"], lim["slope_at_u0=0"]
    (3*pi*v_0/7, 16*u_0/(5*mu), 15*pi/14, 8/mu)
    """
    du, dv = planar_rates()
    c, o = stop_time_parts(), orbit_constants()
    slip_rate = sp.limit(dv, up, 0)
    pivot_rate = sp.limit(du.subs(v, 0), up, 0) if du.subs(v, 0).has(up) else du.subs(v, 0)
    return {
        "pure_slip": sp.simplify(-v_0 / slip_rate),
        "pure_pivot": sp.simplify(-u_0 / pivot_rate),
        "u_rate_on_slip_axis": sp.limit(du, up, 0),
        "T(0)": sp.simplify(c["T0"] + c["K"] * (sp.hyperexpand(c["F"].subs(q, 0)) - 1)),
        "slope_inf": sp.simplify(c["T1"]),
        "slope_at_v0=0": sp.simplify(sp.hyperexpand(sp.diff(c["T0"] + c["T1"] * q + c["K"] * (c["F"] - 1), q)
                                                    .subs(q, 0))),
        "slope_at_u0=0": sp.simplify(c["T0"] - c["K"]),
        "u0_exponent": 1 + o["e"],
    }


# ------------------------------------------------------------------ (2.7), (2.8) ------------

@lru_cache(maxsize=None)
def homogeneous_system() -> dict[str, sp.Expr]:
    """(2.7) and (2.8): dβ = dτ/((16μu + 15πv)(8μu + 3πv)) clears the denominators of (2.6).

    Returns ``{"du/dbeta", "dv/dbeta", "dtau/dbeta"}``; the right-hand sides of (2.7) are
    homogeneous quadratic polynomials (the OCR copy's "elliptic right-hand side").

    >>> homogeneous_system()["du/dbeta"]
    -5*mu**2*u*(8*mu*u + 3*pi*v)
    """
    du, dv = planar_rates()
    den = sp.Mul(*[d for d in (sp.denom(du), sp.denom(dv))])
    den = sp.factor(den)
    return {"du/dbeta": sp.factor(sp.cancel(du * den)), "dv/dbeta": sp.factor(sp.cancel(dv * den)),
            "dtau/dbeta": den}


@lru_cache(maxsize=None)
def ray_solutions() -> list[tuple[sp.Expr, sp.Expr]]:
    """All solutions u = A/β, v = B/β of (2.7) with (A, B) ≠ (0, 0).

    Substituting gives A = −A·(RHS_u at (A, B)), B = −B·(RHS_v at (A, B))... solved exactly:
    (0, 1/(105π)), (1/(40μ³), 0) and ((7 − μ²)/(168μ³), (5μ² − 14)/(315πμ²)).

    >>> ray_solutions()
    [(0, 1/(105*pi)), (1/(40*mu**3), 0), (-(mu**2 - 7)/(168*mu**3), (5*mu**2 - 14)/(315*pi*mu**2))]
    """
    h = homogeneous_system()
    eqs = [sp.expand(h["du/dbeta"].subs({up: A_ray, v: B_ray}) + A_ray),
           sp.expand(h["dv/dbeta"].subs({up: A_ray, v: B_ray}) + B_ray)]
    sols = sp.solve(eqs, [A_ray, B_ray], dict=True)
    out = [(sp.factor(s_[A_ray]), sp.factor(s_[B_ray])) for s_ in sols]
    return [r for r in out if not (r[0] == 0 and r[1] == 0)]


@lru_cache(maxsize=None)
def end_of_slip() -> dict[str, sp.Expr]:
    """How u and v reach 0 (for u_0 > 0), from the behaviour of q = v/u.

    * ``"dq/dbeta over q u"``: (dq/dβ)/(q u) = −(a + bq) < 0 for μ² < 7: q → 0, orbits end tangent to the u axis;
    * ``"u_beta"``: u ~ A_u/β, A_u = 1/(40μ³) (the ray on the u axis);
    * ``"v_beta_exponent"``: v ~ β^(−ν), ν = 14/(5μ²) (from d ln v/d ln β → −7·16μ A_u);
    * ``"u_tau_exponent"``: u ~ (5μ/16)(τ* − τ), exponent 1;
    * ``"v_tau_exponent"``: v ~ C (τ* − τ)^(14/(5μ²));
    * ``"u_tau_slope"``: −du/dτ at v = 0, 5μ/16.

    >>> ends = end_of_slip()
    >>> ends["u_beta"], ends["v_tau_exponent"], ends["u_tau_slope"]
    (1/(40*beta*mu**3), 14/(5*mu**2), 5*mu/16)
    """
    h = homogeneous_system()
    dq = sp.factor(sp.simplify(((h["dv/dbeta"] * up - v * h["du/dbeta"]) / up**2).subs(v, q * up) / (q * up)))
    A_u = [r[0] for r in ray_solutions() if r[1] == 0][0]
    nu = sp.simplify(-sp.limit(beta * (h["dv/dbeta"] / v).subs(up, A_u / beta), v, 0))
    du, dv = planar_rates()
    slope = sp.simplify(-du.subs(v, 0))
    # v-exponent in (τ* − τ): d ln v/dτ → −7/(8μu), u = slope·(τ* − τ)
    v_tau = sp.simplify(sp.limit(-dv / v, v, 0) * up)  # = 7/(8μ); times 1/slope
    return {"dq/dbeta over q u": dq, "u_beta": A_u / beta, "v_beta_exponent": nu,
            "u_tau_exponent": sp.Integer(1), "v_tau_exponent": sp.simplify(v_tau / slope),
            "u_tau_slope": slope}


# ------------------------------------------------------------------ the exact law (1.3)/(1.5) --

@lru_cache(maxsize=None)
def general_rates() -> tuple[sp.Expr, sp.Expr]:
    """(du/dτ, dv/dτ) on u > 0 for any law F̂(k), M̂(k), k = v/(μu): −(5μ/3π) M̂(k), −(7/3π) F̂(k).

    Still homogeneous of degree 0 in (u, v): the similarity reduction applies to the exact law too.
    """
    rhs = sphere.reduced_system("general")
    du = sp.piecewise_fold(rhs[u].subs(u, up))
    du = du.args[-1].expr if isinstance(du, sp.Piecewise) else du
    return sp.simplify(du), sp.simplify(rhs[v].subs(u, up))


@stored
def general_orbit_integrands() -> dict[str, sp.Expr]:
    """In the variable k = q/μ = v/(μu) along an orbit (k decreases in time to 0):

    * ``"alpha"``: α(k) = k · d ln u/dk = 5μ²k M̂/(7F̂ − 5μ²k M̂)  (→ (5μ²/14)(16/3π)·M̂(0)/F̂'(0)… at 0);
    * ``"beta"``:  β(k) = −k (dτ/dk)/u = 3πμk/(7F̂ − 5μ²k M̂) — the slip time is
      τ* = ∫_0^{k_0} u(k) β(k) dk/k with u(k) = u_0 exp(−∫_k^{k_0} α dk'/k');
    * ``"alpha0"``, ``"beta0"``: their limits at k = 0 for a law with F̂ ~ F'(0) k, M̂(0) finite,
      in terms of the symbols F1 = F'(0), M0 = M̂(0) (shared by (1.3)/(1.5) and the Padé fits).
    """
    du, dv = general_rates()
    kk = sp.Symbol("k_", positive=True)
    dq = sp.simplify((dv * up - v * du) / up**2)          # dq/dτ
    sub = {v: mu * kk * up}
    dk = sp.simplify(dq.subs(sub) / mu)                   # dk/dτ
    alpha_k = sp.simplify(kk * (du / up).subs(sub) / dk)
    beta_k = sp.simplify(-kk / (dk * up))
    from .symbols import k as k_sym

    F1, M0 = sp.symbols("F1 M0", positive=True)
    small = {sp.Function("Fhat")(kk): F1 * kk, sp.Function("Mhat")(kk): M0}
    return {"alpha": sp.simplify(alpha_k.subs(kk, k_sym)), "beta": sp.simplify(beta_k.subs(kk, k_sym)),
            "alpha0": sp.simplify(sp.limit(alpha_k.subs(small), kk, 0)),
            "beta0": sp.simplify(sp.limit(beta_k.subs(small), kk, 0))}


def _law_functions(law: str):
    """mpmath callables F̂(k), M̂(k) for law 'exact' ((1.3), (1.5) from contact) or 'pade' ((1.4), (1.6))."""
    from . import contact, pade
    from .symbols import k as k_sym

    if law == "exact":
        exprs = (contact.force(), contact.moment())
    elif law == "pade":
        exprs = (pade.force_pade(), pade.moment_pade())
    else:
        raise ValueError(f"law must be 'exact' or 'pade', got {law!r}")
    return tuple(sp.lambdify(k_sym, e_, "mpmath") for e_ in exprs)


@lru_cache(maxsize=None)
def _integrand_functions(law: str):
    from .symbols import k as k_sym

    Fh, Mh = _law_functions(law)
    g = general_orbit_integrands()
    F_, M_ = sp.Function("Fhat"), sp.Function("Mhat")
    fa = sp.lambdify((k_sym, mu, "F", "M"), g["alpha"].subs({F_(k_sym): sp.Symbol("F"), M_(k_sym): sp.Symbol("M")}), "mpmath")
    fb = sp.lambdify((k_sym, mu, "F", "M"), g["beta"].subs({F_(k_sym): sp.Symbol("F"), M_(k_sym): sp.Symbol("M")}), "mpmath")

    from . import pade

    cond = pade.pade_conditions()  # F'(0), M(0): the same for (1.3)/(1.5) and the Padé fits
    vals = {sp.Symbol("F1", positive=True): cond["F'(0)"], sp.Symbol("M0", positive=True): cond["M(0)"]}
    a0 = sp.lambdify(mu, g["alpha0"].subs(vals), "mpmath")
    b0 = sp.lambdify(mu, g["beta0"].subs(vals), "mpmath")

    def law_at(kv):
        # guard digits growing with log10 k (closed_forms.guarded): the k > 1 branches cancel,
        # F = 1 − 1/(10k²) out of terms of size k², M = 1/(5k) out of terms of size k³ (about 2
        # and 4 log10 k digits)
        return closed_forms.guarded(Fh, mp.mp.dps)(kv), closed_forms.guarded(Mh, mp.mp.dps)(kv)

    def alpha(kv, m_):
        return fa(kv, m_, *law_at(kv)) if kv > 0 else a0(m_)

    def beta(kv, m_):
        return fb(kv, m_, *law_at(kv)) if kv > 0 else b0(m_)

    return alpha, beta


_CHEB_N = 64  # Chebyshev nodes per piece (the integrands are analytic a distance ~1 around each)


def _chebyshev(f, lo, hi, n: int = _CHEB_N) -> tuple:
    """f at the n Chebyshev points of the first kind on [lo, hi]: (nodes, values, coefficients a_m of
    f = Σ a_m T_m(x), x = (2t − lo − hi)/(hi − lo)); at the working precision."""
    theta = [mp.pi * (j + mp.mpf(1) / 2) / n for j in range(n)]
    xs = [mp.cos(t) for t in theta]
    nodes = [(lo + hi) / 2 + (hi - lo) / 2 * x for x in xs]
    vals = [f(t) for t in nodes]
    coef = [2 * mp.fsum(v * mp.cos(m * t) for v, t in zip(vals, theta)) / n for m in range(n)]
    coef[0] /= 2
    return nodes, vals, coef


def _chebyshev_antiderivative(a: list) -> list:
    """b with Σ b_m T_m(x) = ∫_{−1}^{x} Σ a_m T_m: ∫T_0 = T_1, ∫T_1 = T_2/4, ∫T_m = T_(m+1)/(2(m+1))
    − T_(m−1)/(2(m−1)); the constant makes it 0 at x = −1 (T_m(−1) = (−1)^m)."""
    n = len(a)
    b = [mp.mpf(0)] * (n + 1)
    for m, am in enumerate(a):
        if m == 0:
            b[1] += am
        elif m == 1:
            b[2] += am / 4
        else:
            b[m + 1] += am / (2 * (m + 1))
            b[m - 1] -= am / (2 * (m - 1))
    b[0] -= mp.fsum(bm * (-1) ** m for m, bm in enumerate(b))
    return b


def _chebyshev_value(b: list, x):
    """Σ b_m T_m(x) by Clenshaw's recurrence."""
    b1 = b2 = mp.mpf(0)
    for bm in reversed(b[1:]):
        b1, b2 = 2 * x * b1 - b2 + bm, b1
    return x * b1 - b2 + b[0]


def law_stop_time(mu_: float, u0: float, v0: float, law: str = "exact", dps: int = 20):
    """τ* of the sphere under the exact law (1.3)/(1.5) (or the Padé law), as quadratures (mpmath).

    With k = v/(μu), α(k), β(k) of :func:`general_orbit_integrands` and α_0 = α(0), c(k) = ∫_0^k (α − α_0) dk'/k':
        u(k) = u_0 (k/k_0)^(α_0) e^(c(k) − c(k_0)),
        τ* = u_0 k_0^(−α_0) e^(−c(k_0)) [β_0 k_0^(α_0)/α_0 + ∫_0^{k_0} k^(α_0−1) (e^(c(k)) β(k) − β_0) dk]
    (the k → 0 end, where the integrand decays only like k^(α_0 − 1), α_0 ~ μ², summed exactly).

    Quadratures split at k = 1, where the exact law is only C²:

    * on [0, k_L], k_L = min(k_0, 1), where the law is analytic (a polynomial for (1.3)/(1.5)), c is
      the antiderivative of the Chebyshev interpolant of (α − α_0)/k and the outer integral is
      tanh-sinh (the factor k^(α_0 − 1) at 0);
    * on [1, k_0] in z = arccosh k (which removes the branch point at k = 1), pieces of width 1 in
      z: c and the integral of k^(α_0) e^c β tanh z dz (= k^(α_0 − 1) e^c β dk) from the Chebyshev
      interpolants at the same nodes; then τ* = C [β_0/α_0 + ∫_0^1 … + ∫_1^{k_0} k^(α_0−1) e^c β dk].

    The law is evaluated with guard digits growing with log10 k (the k > 1 branches cancel).
    """
    dps = _args.dps(dps)
    law = _args.choice("law", law, ("exact", "pade"))
    with mp.workdps(dps + 10):
        m_ = _args.mp_real("mu", mu_, positive=True, maximum=1)
        u_ = _args.mp_real("u0", u0, nonnegative=True)
        v_ = _args.mp_real("v0", v0, nonnegative=True)
        if u_ == 0 or v_ == 0:  # both laws have F̂(∞) = 1, M̂(0) = 3π/16: the axis motions of axis_limits()
            lim = axis_limits()
            out = lim["pure_slip"].subs(v_0, v_) if u_ == 0 else lim["pure_pivot"].subs({u_0: u_, mu: m_})
            return mp.mpf(sp.N(out, dps))
        alpha, beta = _integrand_functions(law)
        a0, b0 = alpha(mp.mpf(0), m_), beta(mp.mpf(0), m_)
        k0 = v_ / (m_ * u_)
        kL = min(k0, mp.mpf(1))
        # [0, k_L]: c(t) = (k_L/2) B((2t − k_L)/k_L), B the antiderivative of (α − α_0)/k
        _, _, ga = _chebyshev(lambda t: (alpha(t, m_) - a0) / t, mp.mpf(0), kL)
        gb = _chebyshev_antiderivative(ga)

        def c_left(t):
            return kL / 2 * _chebyshev_value(gb, (2 * t - kL) / kL)

        left = mp.quad(lambda t: t ** (a0 - 1) * (mp.exp(c_left(t)) * beta(t, m_) - b0), [0, kL])
        c = kL / 2 * _chebyshev_value(gb, mp.mpf(1))
        if k0 <= 1:
            bracket = b0 * k0**a0 / a0 + left
        else:
            z0 = mp.acosh(k0)
            edges = [mp.mpf(j) for j in range(int(mp.floor(z0)) + 1)]
            edges = edges + [z0] if z0 - edges[-1] > mp.mpf(10) ** (-dps) else edges[:-1] + [z0]
            right = []
            for za, zb in zip(edges, edges[1:]):
                h = (zb - za) / 2

                def dc(z):  # dc/dz = (α − α_0) tanh z
                    return (alpha(mp.cosh(z), m_) - a0) * mp.tanh(z)

                zs, _, ca = _chebyshev(dc, za, zb)
                cb = _chebyshev_antiderivative(ca)
                c_nodes = [c + h * _chebyshev_value(cb, (z - za) / h - 1) for z in zs]
                # k^(α_0) e^c β tanh z at the nodes, integrated through its interpolant
                w = [mp.exp(a0 * mp.log(mp.cosh(z)) + cz) * beta(mp.cosh(z), m_) * mp.tanh(z)
                     for z, cz in zip(zs, c_nodes)]
                n = len(zs)
                theta = [mp.pi * (j + mp.mpf(1) / 2) / n for j in range(n)]
                wa = [2 * mp.fsum(v * mp.cos(m * t) for v, t in zip(w, theta)) / n for m in range(n)]
                wa[0] /= 2
                right.append(h * mp.fsum(am * 2 / (1 - m * m) for m, am in enumerate(wa) if m % 2 == 0))
                c = c + h * _chebyshev_value(cb, mp.mpf(1))
            bracket = b0 / a0 + left + mp.fsum(right)
        out = u_ * k0 ** (-a0) * mp.exp(-c) * bracket
    with mp.workdps(dps):
        return +out


def law_orbit(mu_: float, u0: float, v0: float, ks, law: str = "exact", dps: int = 20) -> list:
    """(u, v, τ) at the points k (0 < k ≤ k_0) of the orbit through (u_0, v_0), exact or Padé law.

    τ(k) is the time at which the orbit reaches k: τ*(u_0, v_0) − τ*(u(k), v(k)).
    """
    dps = _args.dps(dps)
    law = _args.choice("law", law, ("exact", "pade"))
    with mp.workdps(dps + 10):
        m_ = _args.mp_real("mu", mu_, positive=True, maximum=1)
        u_ = _args.mp_real("u0", u0, nonnegative=True)
        v_ = _args.mp_real("v0", v0, nonnegative=True)
        alpha, _ = _integrand_functions(law)
        k0 = v_ / (m_ * u_)
        T0 = law_stop_time(mu_, u0, v0, law, dps + 10)
        out = []
        for kv in ks:
            kv = mp.mpf(kv)
            brk = [kv, 1, k0] if kv < 1 < k0 else [kv, k0]
            uk = u_ * mp.exp(-mp.quad(lambda t: alpha(t, m_) / t, brk))
            vk = m_ * kv * uk
            out.append((uk, vk, T0 - law_stop_time(mu_, uk, vk, law, dps + 10)))
    return out
