"""The small-μ asymptotics of the sphere's slip phase (the paper's last paragraph).

For u, v ≥ 0 the slip phase of (2.6) (taken from :func:`sphere.reduced_system`, never retyped) is

    du/dτ = −5μ²u/(16μu + 15πv),      dv/dτ = −7v/(8μu + 3πv),

and for μ = ε/R → 0 it has three regions:

* **slip stage**, τ = O(1), v ≫ μu:  dv/dτ ≈ −7/(3π), u frozen to O(μ²);
* **inner layer**, v ~ μu, τ − τ_1 = O(μ):  v/(μu) relaxes to 0 exponentially;
* **pivot stage**, τ = O(1/μ), v ≪ μu:  du/dτ ≈ −5μ/16, v ∝ u^(14/(5μ²)).

Everything is written in the variable k = v/(μu) — the paper's section-1 k = v/(ε|ω|), the
distance of the instantaneous centre from the contact centre in contact radii — with
k_0 = v_0/(μu_0).  Along an orbit the exact identities (derived in :func:`orbit_functions`)

    d ln u/dp = μ² γ(k),   dτ/dp = −μ u δ(k),   d ln k/dp = 1 − μ² γ(k),   p = ln v,

with γ = (5/7) kM(k)/F(k) and δ = (3π/7) k/F(k) for a friction law (F, M), reduce the slip
time to one quadrature (:func:`stop_time_identity`),

    τ*/u_0 = μ [Ω(0)/β + ∫_0^{k_0} (k/k_0)^β (Ω(k) − Ω(0)) dk/k],    β = μ²γ(0)/(1 − μ²γ(0)),

where Ω is regular at k = 0: the term Ω(0)/β is the pivot stage (matched to the inner region
by subtracting Ω(0)), the integral the slip stage and the layer.  Expanding it in μ² at fixed
k_0 (:func:`stop_time_matched`) and expanding the exact hypergeometric slip time of
:mod:`similarity` (:func:`stop_time_from_exact`) give the same series (Padé law, Z_0 = 15πk_0/16):

    τ*/u_0 = 16/(5μ) + μ [3πk_0/7 + (24/35) ln(1 + Z_0)]
             + μ³ (6/245)[6Z_0/(1 + Z_0) + 4 ln(1 + Z_0) + 3 ln²(1 + Z_0) + 10 Li₂(−Z_0)] + O(μ⁵ …).

At fixed k_0 the gauge functions are the odd powers μ^(2j−1) (coefficients elementary and
polylogarithmic in Z_0); at fixed v_0/u_0 (k_0 = q_0/μ → ∞) logarithms of μ appear:
μ⁻¹, 1, μ ln μ, μ, μ³ ln²μ, … (:func:`fixed_ratio_gauges`).  The expansion is uniform in k_0 ∈ [0, ∞)
(each coefficient vanishes at k_0 = 0, and grows only like ln^j k_0 as k_0 → ∞ next to 3πk_0/7).

Public API:

    time_along_orbit()        dτ/du, dτ/dv along an orbit, in q = v/u
    law_form()                (2.6) as dv/dτ = c_v F(k), du/dτ = c_u μ M(k), F, M the Padé laws
    orbit_functions(F, M)     γ(k), δ(k) for any law (F, M)
    slip_stage(), inner_layer(), pivot_stage(), matching()   the three regions in time
    composite(order)          uniformly valid (u(v), τ(v)) with v = e^p as parameter
    stop_time_identity(F, M)  the exact quadrature above (pieces)
    stop_time_matched(F, M, terms)     coefficients of τ*/u_0 from the matched expansion
    stop_time_from_exact(terms)        the same from the hypergeometric closed form
    stop_time_coefficients()  the agreed Padé coefficients {−1: …, 1: …, 3: …} in k_0
    stop_time_asymptotic(order)   τ*_n(μ, u_0, v_0), n = 0, 1, 2
    fixed_ratio_gauges()      the same expansion at fixed q_0 = v_0/u_0 (logs of μ)
    exact_law_stop_time()     item 4: the leading and next terms under the exact law (1.3)/(1.5)
    numeric_constants(), stop_time_error_constants()   what numeric.asymptotics evaluates

The mpmath quadrature of the rates that checks these expansions is
:func:`contensou_sym.derive.slip_time_quadrature.reference_stop_time`.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Callable

import mpmath
import sympy as sp

from . import closed_forms, contact, pade, similarity
from ..base.args import choice, dps as _dps, integer, mp_real
from .calculus import DerivationError, antiderivative, is_zero
from .quadrature import gauss_legendre
from .symbols import T_layer, Z_0, k, k_0, mu, mu2, q_0, q_ratio, sigma_slow, tau, u_0, up, v, v_0
from ..base.store import stored

__all__ = [
    "time_along_orbit",
    "law_form",
    "orbit_functions",
    "slip_stage",
    "inner_layer",
    "pivot_stage",
    "matching",
    "composite",
    "stop_time_identity",
    "stop_time_matched",
    "stop_time_from_exact",
    "stop_time_coefficients",
    "stop_time_asymptotic",
    "fixed_ratio_gauges",
    "exact_law_stop_time",
    "psi",
    "psi_large_k0",
    "numeric_constants",
    "stop_time_error_constants",
    "z_scale",
    "dilog_lemmas",
]

q = q_ratio


# ======================================================================== A. the orbit =======

@lru_cache(maxsize=None)
def time_along_orbit() -> dict[str, sp.Expr]:
    """dτ = −(16μ + 15πq) du/(5μ²) = −(8μ/q + 3π) dv/7 along an orbit, q = v/u.

    1/(du/dτ) and 1/(dv/dτ) of :func:`similarity.planar_rates` with v = qu: both depend on q
    only (the similarity group), so τ* = 16u_0/(5μ) + (3π/μ²)∫ q du = 3πv_0/7 + (8μ/7)∫ (u/v) dv.

    >>> time_along_orbit()
    {'dtau/du': -(16*mu + 15*pi*q)/(5*mu**2), 'dtau/dv': -(8*mu + 3*pi*q)/(7*q)}
    """
    du, dv = similarity.planar_rates()
    out = {"dtau/du": sp.factor(sp.simplify((1 / du).subs(v, q * up))),
           "dtau/dv": sp.factor(sp.simplify((1 / dv).subs(v, q * up)))}
    if any(e.has(up) for e in out.values()):
        raise DerivationError(f"dτ/du or dτ/dv depends on u at fixed q: {out}")
    return out


@lru_cache(maxsize=None)
def law_form() -> dict[str, sp.Expr]:
    """(2.6) as dv/dτ = c_v F(k), du/dτ = μ c_u M(k) with k = v/(μu), F, M the laws (1.4), (1.6).

    The ratios (dv/dτ)/F_pade(k) and (du/dτ)/(μ M_pade(k)) at v = μku are constants:
    c_v = −7/(3π), c_u = −5/(3π).  (2.6) is linear in the law — F enters only the slip
    equation and M only the spin equation — so any law (F, M) gives the same form.

    >>> lf = law_form()
    >>> lf["c_v"], lf["c_u"]
    (-7/(3*pi), -5/(3*pi))
    """
    du, dv = similarity.planar_rates()
    at = {v: mu * k * up}
    c_v = sp.simplify(dv.subs(at) / pade.force_pade())
    c_u = sp.simplify(du.subs(at) / (mu * pade.moment_pade()))
    if c_v.free_symbols or c_u.free_symbols:
        raise DerivationError(f"(2.6) is not c·F(k), c·μM(k): ratios {c_v}, {c_u}")
    return {"c_v": c_v, "c_u": c_u, "F": pade.force_pade(), "M": pade.moment_pade()}


def _law_expr(name: str, value: object) -> sp.Expr:
    """A law given as a SymPy expression of k (or a number); anything else is a ValueError."""
    if isinstance(value, bool) or not isinstance(value, (sp.Expr, int, float)):
        raise ValueError(f"{name} must be a SymPy expression in k (or None for the Padé law), got {value!r}")
    value = sp.sympify(value)
    if not value.free_symbols <= {k}:
        raise ValueError(f"{name} must be an expression in k alone, got {value}")
    return value


def orbit_functions(F: sp.Expr | None = None, M: sp.Expr | None = None) -> dict[str, sp.Expr]:
    """γ(k), δ(k) of d ln u/dp = μ²γ(k), dτ/dp = −μ u δ(k) for the law (F, M) (default Padé).

    With dv/dτ = c_v F(k), du/dτ = μ c_u M(k), v = μku and p = ln v:
    d ln u/dp = v (du/dτ)/(u dv/dτ) = μ² (c_u/c_v) kM/F,   dτ/dp = v/(dv/dτ) = μ u k/(c_v F).
    Also returned: γ_0 = γ(0), δ_0 = δ(0) and δ_∞ = lim δ/k (the slip-stage speed).

    >>> of = orbit_functions()                  # the Padé law (1.4), (1.6)
    >>> of["gamma"], of["delta"]
    (5*(3*pi*k + 8)/(7*(15*pi*k + 16)), 3*pi*k/7 + 8/7)
    >>> of["gamma_0"], of["delta_0"], of["delta_inf"]
    (5/14, 8/7, 3*pi/7)
    >>> orbit_functions(F="k")
    Traceback (most recent call last):
        ...
    ValueError: F must be a SymPy expression in k (or None for the Padé law), got 'k'
    """
    lf = law_form()
    F = lf["F"] if F is None else _law_expr("F", F)
    M = lf["M"] if M is None else _law_expr("M", M)
    vk = mu * k * up
    G = sp.simplify(vk * mu * lf["c_u"] * M / (up * lf["c_v"] * F))
    D = sp.simplify(-vk / (lf["c_v"] * F) / up)
    gamma, delta = sp.simplify(G / mu**2), sp.simplify(D / mu)
    if gamma.has(mu) or delta.has(mu) or gamma.has(up) or delta.has(up):
        raise DerivationError(f"γ, δ are not functions of k alone: {gamma}, {delta}")
    return {"gamma": gamma, "delta": delta,
            "gamma_0": sp.limit(gamma, k, 0), "delta_0": sp.limit(delta, k, 0),
            "delta_inf": sp.limit(delta / k, k, sp.oo)}


@lru_cache(maxsize=None)
def z_scale() -> sp.Expr:
    """Z = bq/a of :mod:`similarity` at q = μk, as μ → 0: Z_0 = (15π/16) k_0.

    >>> z_scale()
    15*pi/16
    """
    c = similarity.orbit_constants()
    return sp.limit(c["b"] * mu / c["a"], mu, 0)


# ======================================================================== B. the three stages

@lru_cache(maxsize=None)
def slip_stage() -> dict[str, sp.Expr]:
    """τ = O(1), v = O(1): u = u_0 + μ²u_2(τ) + …, v = v_a(τ) + μ v_b(τ) + ….

    The regular expansion of (2.6) at fixed (τ, u, v):  v_a' = −7/(3π), v_a(0) = v_0;
    v_b' = (∂/∂μ of dv/dτ at μ = 0), v_b(0) = 0;  u_2' = (½ ∂²/∂μ² of du/dτ at μ = 0).
    v_b = (8u_0/(3π)) ln(1 − 7τ/(3πv_0)) is singular at τ_1 = 3πv_0/7: the expansion fails
    where v ~ μu (the inner layer), as it must.

    >>> s = slip_stage()
    >>> s["v_a"], s["tau_1"]
    (-7*tau/(3*pi) + v_0, 3*pi*v_0/7)
    >>> s["v_b"]
    -8*u_0*log(-7*tau/(3*pi*v_0) + 1)/(3*pi)
    """
    du, dv = similarity.planar_rates()
    s = sp.Symbol("s", nonnegative=True)
    va_rate = sp.limit(dv, mu, 0)
    va = v_0 + sp.integrate(va_rate.subs(v, 1), (s, 0, tau)) if not va_rate.has(v) else None
    if va is None:
        raise DerivationError(f"leading slip rate depends on v: {va_rate}")
    # integrate in y = v_a(s)/v_0 ∈ (y(τ), 1] (positive), so that the logarithms come out real
    y = sp.Symbol("y", positive=True)
    s_of_y = sp.solve(sp.Eq(va.subs(tau, s) / v_0, y), s)[0]
    jac = -sp.diff(s_of_y, y)
    y_tau = sp.simplify(va / v_0)

    def along(rate: sp.Expr) -> sp.Expr:
        A_ = antiderivative(sp.simplify(rate.subs(s, s_of_y) * jac), y)
        return sp.simplify(sp.expand_log(A_.subs(y, 1) - A_.subs(y, y_tau), force=True))

    vb = along(sp.diff(dv, mu).subs(mu, 0).subs({up: u_0, v: va.subs(tau, s)}))
    u2 = along((sp.diff(du, mu, 2) / 2).subs(mu, 0).subs({up: u_0, v: va.subs(tau, s)}))
    tau1 = sp.solve(sp.Eq(va, 0), tau)[0]
    return {"v_a": va, "v_b": vb, "u_2": u2, "tau_1": tau1}


@lru_cache(maxsize=None)
def inner_layer() -> dict[str, sp.Expr]:
    """v = μu_0 K(T), τ = μT, u = u_0 + O(μ²):  dK/dT = −7K/(u_0(8 + 3πK)) at leading order.

    Separating the variables gives the first integral 3πK + 8 ln K + 7T/u_0 = const; with the
    unknown W = 3πK/8 it is W e^W = (3πK_c/8) e^(3πK_c/8) e^(−7(T − T_c)/(8u_0)): the Lambert W
    function.  Returned: the rate, the first integral H(K, T) (dH/dT = 0 along solutions) and
    the Lambert form.

    >>> layer = inner_layer()
    >>> layer["dK/dT"]
    -7*K/(u_0*(3*pi*K + 8))
    >>> layer["first_integral"]
    3*pi*K*u_0 + 7*T + 8*u_0*log(K)
    """
    du, dv = similarity.planar_rates()
    K = sp.Symbol("K", positive=True)
    # dv/dτ at v = μu_0K, u = u_0, d/dτ = (1/μ) d/dT, v = μu_0 K  ⇒  dK/dT = (dv/dτ)/u_0
    rate = sp.simplify(dv.subs({v: mu * u_0 * K, up: u_0}) / u_0)
    if rate.has(mu):
        raise DerivationError(f"layer rate depends on μ: {rate}")
    H = antiderivative(sp.cancel(1 / rate), K) - T_layer
    if not is_zero(sp.diff(H, K) * rate + sp.diff(H, T_layer)):
        raise DerivationError("the layer's first integral is not conserved")
    u_rate = sp.limit(du.subs({v: mu * u_0 * K, up: u_0}) / mu**2, mu, 0)  # du/dT = μ² · this
    return {"dK/dT": rate, "first_integral": sp.expand(-7 * H / u_0 * u_0), "du/dT over mu^2": u_rate,
            "K": K}


@lru_cache(maxsize=None)
def pivot_stage() -> dict[str, sp.Expr]:
    """τ = σ/μ, v ≪ μu:  du/dσ = −5/16 at leading order, and v ∝ u^(14/(5μ²)) exactly as v/u → 0.

    Rates of (2.6) at v = 0: du/dτ = −5μ/16 exactly; d ln v/d ln u → (dv/v)/(du/u) at v → 0
    = 14/(5μ²).  So u = (5μ/16)(τ* − τ) and v = v_1 (u/u_1)^(14/(5μ²)) (astronomically small).

    >>> p = pivot_stage()
    >>> p["du/dsigma"], p["v exponent in u"]
    (-5/16, 14/(5*mu**2))
    """
    du, dv = similarity.planar_rates()
    du_dsigma = sp.simplify(du.subs(v, 0) / mu)
    exponent = sp.simplify(sp.limit((dv / v) / (du / up), v, 0))
    return {"du/dsigma": du_dsigma, "v exponent in u": exponent,
            "u": -du_dsigma * (sp.Symbol("sigma_star") - sigma_slow)}


@lru_cache(maxsize=None)
def matching() -> dict[str, sp.Expr]:
    """The layer's first integral matches both outer regions.

    * T → −∞ (K → ∞): 3πK + 8 ln K + 7T/u_0 = C gives v = μu_0K ≈ (7/(3π))(τ_1 − τ) − (8μu_0/(3π)) ln K:
      the slip stage v_a + μ v_b with ln K = ln(v/(μu_0)), iff C = 3πk_0 + 8 ln k_0 (the layer's
      initial point is k_0 = v_0/(μu_0)) — returned as the residual τ_layer(v) − (τ_a + μτ_b)(v) of the
      inverted slip stage against the layer: it is identically 0 (the layer contains the two-term slip stage);
    * T → +∞ (K → 0): ln K = (C − 7T/u_0)/8 − 3πK/8 → the pivot stage's exponential decay of v
      with rate 7/(8μu_0) = (14/(5μ²)) · (5μ/16)/u_0: the pivot stage's v ∝ u^(14/(5μ²)) at u = u_0.

    >>> m = matching()
    >>> m["slip residual"], m["layer decay rate of ln K"], m["pivot decay rate of ln v"]
    (0, 7/(8*u_0), 7/(8*mu*u_0))
    """
    sl, la, pv = slip_stage(), inner_layer(), pivot_stage()
    K = la["K"]
    Cst = la["first_integral"].subs({K: k_0, T_layer: 0})
    # slip stage, rewritten through the layer: τ = μT, K = v/(μu_0)
    vv = sp.Symbol("vv", positive=True)
    T_of_v = sp.solve(sp.Eq(la["first_integral"].subs(K, vv / (mu * u_0)), Cst), T_layer)[0]
    tau_layer = sp.expand(sp.expand_log(mu * T_of_v, force=True).subs(k_0, v_0 / (mu * u_0)))
    tau_layer = sp.expand(sp.expand_log(tau_layer, force=True))
    # invert the slip-stage v_a + μv_b for τ to O(μ): τ = τ_a(v) + μ τ_b(v)
    va, vb = sl["v_a"], sl["v_b"]
    tau_a = sp.solve(sp.Eq(va, vv), tau)[0]
    tau_b = sp.simplify(-vb.subs(tau, tau_a) / sp.diff(va, tau))
    slip_residual = sp.simplify(sp.expand_log(tau_layer - (tau_a + mu * tau_b), force=True))
    decay = sp.simplify(-sp.diff(sp.solve(sp.Eq(la["first_integral"], Cst), T_layer)[0], K) ** -1)
    rate_pivot = sp.simplify(pv["v exponent in u"] * (-pv["du/dsigma"]) * mu / u_0)
    return {"layer constant": Cst, "slip residual": slip_residual,
            "layer decay rate of ln K": sp.limit(decay / K, K, 0),
            "pivot decay rate of ln v": rate_pivot}


# ======================================================================== C. the composite ====

def composite(order: int = 1) -> dict[str, sp.Expr]:
    """A uniformly valid trajectory with v as parameter (v from v_0 down to 0, p = ln v).

    Integrating d ln u/dp = μ²γ(k) with u frozen to u_0 *inside* γ (k ≈ v/(μu_0)) — exact in the
    pivot stage, where γ = γ_0 is constant, and O(μ²) off only in the slip stage and the layer,
    where u − u_0 = O(μ²) — and dτ/dp = −μuδ(k) term by term:

        u_c(v) = u_0 (v/v_0)^κ Λ(v)^λ,      τ_c(v) = (3π/7)(v_0 − v) + (16u_0/(5μ)) Λ(0)^λ (1 − (v/v_0)^κ),

    κ = μ²γ_0 = 5μ²/14, Λ(v) = (16μu_0 + 15πv_0)/(16μu_0 + 15πv), λ = 3μ²/14 (order 1; λ = 0 at order 0).
    Its stage limits are the stage solutions: v ≫ μu_0: the slip stage; (v ~ μu_0): the layer's
    first integral; v → 0: u = (5μ/16)(τ*_c − τ), v ∝ u^(1/κ) (pivot stage).
    Returns {"u": u_c(v), "tau": τ_c(v), "kappa", "lambda", "Lambda"}.

    >>> c = composite(1)
    >>> c["kappa"], c["lambda"], c["Lambda"]
    (5*mu**2/14, 3*mu**2/14, (16*mu*u_0 + 15*pi*v_0)/(16*mu*u_0 + 15*pi*v))
    >>> composite(2)
    Traceback (most recent call last):
        ...
    ValueError: order must be one of 0, 1, got 2
    """
    return _composite(integer("order", order, allowed=(0, 1)))


@lru_cache(maxsize=None)
def _composite(order: int) -> dict[str, sp.Expr]:
    of = orbit_functions()
    gamma, delta = of["gamma"], of["delta"]
    kappa = mu**2 * of["gamma_0"]
    w = sp.Symbol("w", positive=True)
    # ln u − ln u_0 = −μ² ∫_v^{v_0} γ(v'/(μu_0)) dv'/v' = κ ln(v/v_0) − μ² ∫_v^{v_0} (γ − γ_0) dv'/v'
    dev = sp.simplify((gamma - of["gamma_0"]).subs(k, w / (mu * u_0)) / w)
    A = antiderivative(dev, w)
    log_u_dev = sp.simplify(-mu**2 * (A.subs(w, v_0) - A.subs(w, v)))   # = λ ln Λ(v)
    arg = sp.logcombine(log_u_dev, force=True)
    if not (isinstance(arg, sp.log) and isinstance(arg.args[0], sp.Pow)):
        raise DerivationError(f"ln(u_c/u_0) − κ ln(v/v_0) is not λ ln Λ: {log_u_dev}")
    Lambda, lam_val = arg.args[0].base, arg.args[0].exp
    if lam_val.has(v) or lam_val.has(u_0) or not is_zero(sp.expand_log(lam_val * sp.log(Lambda) - log_u_dev, force=True)):
        raise DerivationError(f"ln(u_c/u_0) − κ ln(v/v_0) is not λ ln Λ: {log_u_dev}")
    if order == 0:
        lam_val = sp.Integer(0)
    u_c = u_0 * (v / v_0) ** kappa * Lambda**lam_val
    # τ: −dτ/dp = μ u δ(k), split μ u δ = μu δ_∞ k + μu (δ − δ_∞ k); the first is exactly dv·δ_∞
    # (slip stage), the second → μ u δ_0 in the pivot stage, integrated with u ≈ u_0 (v/v_0)^κ Λ(0)^λ
    rest = sp.simplify(delta - of["delta_inf"] * k)
    if not is_zero(rest - of["delta_0"]):
        raise DerivationError(f"δ(k) − δ_∞ k is not constant for this law: {rest}")
    tau_c = of["delta_inf"] * (v_0 - v) + mu * of["delta_0"] * u_0 * Lambda.subs(v, 0) ** lam_val \
        * (1 - (v / v_0) ** kappa) / kappa
    return {"u": u_c, "tau": sp.simplify(tau_c), "kappa": kappa, "lambda": lam_val, "Lambda": Lambda}


# ======================================================================== D. the slip time ====

def stop_time_identity(F: sp.Expr | None = None, M: sp.Expr | None = None) -> dict[str, sp.Expr]:
    """The exact quadrature of τ*/u_0 in k, for the law (F, M) (default Padé), as its pieces.

    With d ln k/dp = 1 − μ²γ:  ln(u/u_0) = −∫_k^{k_0} μ²γ/(1 − μ²γ) dk'/k' = β ln(k/k_0) + ℓ̃(k),
    β = μ²γ_0/(1 − μ²γ_0), ℓ̃(k) = −∫_k^{k_0} [μ²γ/(1 − μ²γ) − β] dk'/k' (regular at 0), and

        τ*/u_0 = ∫_{−∞}^{p_0} μ (u/u_0) δ dp = μ ∫_0^{k_0} (k/k_0)^β Ω(k) dk/k,
        Ω(k) = e^{ℓ̃(k)} δ(k)/(1 − μ²γ(k)),   ∫_0^{k_0} (k/k_0)^β dk/k = 1/β.

    Returned: {"gamma", "delta", "beta", "ell integrand", "Omega without exp"} (Ω = e^{ℓ̃} · that).

    >>> ident = stop_time_identity()
    >>> ident["beta"]
    -5*mu**2/(5*mu**2 - 14)
    """
    of = orbit_functions(F, M)
    G = mu**2 * of["gamma"]
    beta_ = sp.simplify(mu**2 * of["gamma_0"] / (1 - mu**2 * of["gamma_0"]))
    return {"gamma": of["gamma"], "delta": of["delta"], "beta": beta_,
            "ell integrand": sp.simplify((G / (1 - G) - beta_) / k),
            "Omega without exp": sp.simplify(of["delta"] / (1 - G))}


_z = sp.Symbol("z", positive=True)  # z = (15π/16) k: the Padé law's natural variable (Z_0 at k_0)


def _split_logs(expr: sp.Expr) -> sp.Expr:
    """Factor the arguments of logarithms and expand: ln(16 + 16z) → ln 16 + ln(1 + z)."""
    expr = expr.replace(lambda e: isinstance(e, sp.log), lambda e: sp.log(sp.factor(e.args[0])))
    expr = sp.expand(sp.expand_log(expr, force=True))
    # ln of a rational → Σ e_p ln p, so that constants like 5 ln 224 − 20 ln 2 − 5 ln 14 cancel
    return sp.expand(expr.replace(
        lambda e: isinstance(e, sp.log) and e.args[0].is_Rational and e.args[0] > 0,
        lambda e: sum(m * sp.log(b) for b, m in sp.factorint(e.args[0].p).items())
        - sum(m * sp.log(b) for b, m in sp.factorint(e.args[0].q).items())))


def _log_rational_antiderivative(term: sp.Expr, mono: sp.Expr) -> sp.Expr:
    """An antiderivative in z of term·mono, term a partial fraction, mono ∈ {1, ln z, ln(1+z)}."""
    c, rest = term.as_independent(_z)
    if mono == sp.log(1 + _z) and rest == 1 / _z:
        return -c * sp.polylog(2, -_z)
    if mono == sp.log(_z) and rest == 1 / (1 + _z):
        return c * (sp.log(_z) * sp.log(1 + _z) + sp.polylog(2, -_z))
    G = sp.integrate(term * mono, _z, manual=True)
    if G.has(sp.Integral):
        G = sp.integrate(term * mono, _z)
    if G.has(sp.Integral):
        raise DerivationError(f"cannot integrate {term * mono}")
    return G


def _int_dz_0_to_Z0(expr: sp.Expr) -> sp.Expr:
    """∫_0^{Z_0} expr dz for expr = Σ R_i(z)·{1, ln z, ln(1 + z)} (R_i rational), checked.

    Partial fractions term by term; ln(1+z)/z and ln z/(1+z) give the dilogarithm Li₂(−z).  The
    whole antiderivative is differentiated back and compared with the integrand (``is_zero``),
    and its limit at z → 0+ is taken (the singular parts of the separate terms cancel).
    """
    expr = _split_logs(expr)
    L0, L1 = sp.log(_z), sp.log(1 + _z)
    parts = sp.collect(expr, [L0, L1], evaluate=False)
    G = sp.Integer(0)
    for mono, coeff in parts.items():
        if mono not in (sp.Integer(1), L0, L1):
            raise DerivationError(f"integrand outside the class R(z)·{{1, ln z, ln(1+z)}}: {mono}")
        for term in sp.Add.make_args(sp.apart(sp.together(coeff), _z)):
            G += _log_rational_antiderivative(term, mono)
    if not is_zero(sp.expand_func(sp.diff(G, _z)) - expr):
        raise DerivationError("antiderivative of the inner integrand failed its check")
    low = sp.limit(sp.expand_func(G), _z, 0, "+")
    if not low.is_finite:
        raise DerivationError(f"the inner integral diverges at 0: {low}")
    return G.subs(_z, Z_0) - low


def stop_time_matched(terms: int = 3) -> dict[int, sp.Expr]:
    """Coefficients of τ*/u_0 = Σ μ^(2j−1) c_(2j−1)(k_0), j = 0 … terms−1, from the identity (Padé law).

    Outer (pivot stage) part μΩ(0)/β and inner part μ∫_0^{k_0}(k/k_0)^β (Ω − Ω(0)) dk/k, each
    expanded in μ² at fixed k and k_0 (every term of the inner integrand is integrable at 0),
    integrated term by term (:func:`_int_dz_0_to_Z0` in z = 15πk/16, nested: ℓ̃(k) first); returned in Z_0.

    >>> stop_time_matched(2)
    {-1: 16/5, 1: 16*Z_0/35 + 24*log(Z_0 + 1)/35}
    """
    return _stop_time_matched(integer("terms", terms, allowed=(1, 2, 3)))


@stored
def _stop_time_matched(terms: int) -> dict[int, sp.Expr]:
    pieces = stop_time_identity()
    sub = {mu: sp.sqrt(mu2)}
    N = terms  # orders ε^0 … ε^(N−1) inside the bracket; Ω(0)/β has a 1/ε in front
    ker = pieces["ell integrand"].subs(sub)
    # ℓ̃(k) = −∫_k^{k_0} ker dk': expand ker in ε, integrate each coefficient
    ker_ser = sp.series(ker, mu2, 0, N).removeO()
    w = sp.Symbol("w", positive=True)
    ell = sp.Integer(0)
    for j in range(1, N):
        cj = sp.simplify(ker_ser.coeff(mu2, j))
        if cj == 0:
            continue
        A = antiderivative(sp.cancel(cj.subs(k, w)), w)
        ell += -mu2**j * sp.expand_log(A.subs(w, k_0) - A.subs(w, k), force=True)
    ell0 = sp.Integer(0)
    for j in range(1, N):
        cj = sp.expand(ell.coeff(mu2, j))
        ell0 += mu2**j * sp.limit(cj, k, 0, "+")
    Om_rest = pieces["Omega without exp"].subs(sub)
    beta_ = pieces["beta"].subs(sub)
    # outer part: μ Ω(0)/β, Ω(0) = e^{ℓ̃(0)} δ_0/(1 − εγ_0)
    outer = sp.exp(ell0) * Om_rest.subs(k, 0) / beta_
    outer_ser = sp.expand(sp.series(outer, mu2, 0, N - 1).removeO())
    # inner part: (k/k_0)^β (Ω(k) − Ω(0)) expanded in ε (exp of ℓ̃ and β ln(k/k_0))
    Lk = sp.Symbol("L")  # L = ln(k/k_0)
    inner = sp.exp(beta_ * Lk) * (sp.exp(ell) * Om_rest - sp.exp(ell0) * Om_rest.subs(k, 0))
    inner_ser = sp.series(inner, mu2, 0, N - 1).removeO() if N > 1 else inner.subs(mu2, 0)
    inner_ser = sp.expand(inner_ser).subs(Lk, sp.log(k) - sp.log(k_0))
    out: dict[int, sp.Expr] = {}
    for j in range(-1, N - 1):
        oc = outer_ser.coeff(mu2, j) if j >= 0 else sp.expand(outer_ser * mu2).coeff(mu2, 0)
        if j == -1:
            out[-1] = sp.simplify(oc)
            continue
        ic = sp.expand(inner_ser.coeff(mu2, j))
        zs = z_scale()
        ic_z = _split_logs(ic.subs({k: _z / zs, k_0: Z_0 / zs}) / _z)
        out[2 * j + 1] = sp.simplify(_split_logs(oc.subs(k_0, Z_0 / zs)) + _int_dz_0_to_Z0(ic_z))
    return out


def dilog_lemmas() -> dict[str, sp.Expr]:
    """Generating functions of the harmonic sums, as residuals that are 0 (checked in the tests).

    S_0(Z) = Σ_{n≥1} (−Z)^n/n = −ln(1+Z),  S_1 = Σ (−Z)^n H_(n−1)/n = ½ ln²(1+Z),
    S_2 = Σ (−Z)^n H_n/n = Li₂(−Z) + ½ ln²(1+Z).  Proof: each vanishes at Z = 0 and Z d/dZ of it
    is Σ (−Z)^n {1, H_(n−1), H_n} = −Z/(1+Z), Z ln(1+Z)/(1+Z), −ln(1+Z)/(1+Z) (the Cauchy products
    of Σ x^n with Σ x^n/n); the residuals below are those ODEs, and the first 10 Taylor
    coefficients against the harmonic numbers.

    >>> set(dilog_lemmas().values())
    {0}
    """
    Z = sp.Symbol("Z", positive=True)
    S = _harmonic_sums(Z)
    odes = {
        "S0": Z * sp.diff(S["1/n"], Z) + Z / (1 + Z),
        "S1": Z * sp.diff(S["H(n-1)/n"], Z) - Z * sp.log(1 + Z) / (1 + Z),
        "S2": sp.expand_func(Z * sp.diff(S["H(n)/n"], Z)) + sp.log(1 + Z) / (1 + Z),
    }
    nn = 10
    taylor = {}
    for key, f in (("1/n", lambda j: sp.Integer(1) / j), ("H(n-1)/n", lambda j: sp.harmonic(j - 1) / j),
                   ("H(n)/n", lambda j: sp.harmonic(j) / j)):
        ser = sp.series(sp.expand_func(S[key]), Z, 0, nn + 1).removeO()
        taylor["taylor " + key] = sp.expand(ser - sum((-Z) ** j * f(j) for j in range(1, nn + 1)))
    return {**{k_: sp.simplify(e) for k_, e in odes.items()}, **taylor,
            **{"at 0 " + k_: sp.expand_func(e).subs(Z, 0) for k_, e in S.items()}}


def _harmonic_sums(Z: sp.Symbol) -> dict[str, sp.Expr]:
    L = sp.log(1 + Z)
    return {"1/n": -L, "H(n-1)/n": L**2 / 2, "H(n)/n": sp.polylog(2, -Z) + L**2 / 2}


def stop_time_from_exact(terms: int = 3) -> dict[int, sp.Expr]:
    """The same coefficients from the exact slip time τ* = u_0[T_0 + T_1 q + K(F − 1)] of :mod:`similarity`.

    F = ₂F₁(1, e; 1+s; −Z) = 1 + Σ_{n≥1} c_n (−Z)^n, c_n = (e)_n/(1+s)_n; with e, s = O(μ²),
    c_n = (e/n)[1 + e H_(n−1) − s H_n + O(μ⁴)] (series of the Γ ratio, ψ(n) = H_(n−1) − γ_E),
    summed with :func:`dilog_lemmas`, then Z = Z(μ) k_0 expanded (q = μk_0).

    >>> stop_time_from_exact(2)
    {-1: 16/5, 1: 3*pi*k_0/7 + 24*log(15*pi*k_0/16 + 1)/35}
    """
    return _stop_time_from_exact(integer("terms", terms, allowed=(1, 2, 3)))


@stored
def _stop_time_from_exact(terms: int) -> dict[int, sp.Expr]:
    parts, oc = similarity.stop_time_parts(), similarity.orbit_constants()
    Fh = parts["F"]
    (a1, a2), (b1,), zarg = Fh.ap, Fh.bq, Fh.argument
    if a1 != 1:
        raise DerivationError(f"expected ₂F₁(1, e; 1+s; z), got {Fh}")
    n = sp.Symbol("n", integer=True, positive=True)
    es, ss, tt = sp.symbols("e_s s_s t_s", positive=True)
    # c_n(t e, t s) = (te)_n/(1+ts)_n to O(t^terms) (t bookkeeping, then t = 1): c_n = O(μ²) gives μ¹,
    # its relative O(μ²) gives μ³; beyond that weight-3 harmonic sums would be needed (not implemented)
    cn = sp.gammasimp((sp.rf(tt * es, n) / sp.rf(1 + tt * ss, n)).rewrite(sp.gamma))
    cser = sp.expand(sp.gammasimp(sp.series(cn, tt, 0, terms).removeO().subs(tt, 1)))
    Hn, Hn1 = sp.Symbol("Hn"), sp.Symbol("Hn1")
    cser = sp.expand(cser.subs({sp.polygamma(0, n + 1): Hn - sp.EulerGamma,
                                sp.polygamma(0, n): Hn1 - sp.EulerGamma}))
    if cser.has(sp.polygamma):
        raise DerivationError(f"unexpected polygamma in c_n: {cser}")
    Zs = sp.Symbol("Z", positive=True)
    S = _harmonic_sums(Zs)
    summed = sp.Integer(0)
    for term in sp.Add.make_args(cser):
        c, rest = term.as_independent(n, Hn, Hn1)
        key = {1 / n: "1/n", Hn1 / n: "H(n-1)/n", Hn / n: "H(n)/n"}.get(rest)
        if key is None:
            raise DerivationError(f"unexpected term of c_n: {term}")
        summed += c * S[key]
    # everything but the prefactors is a function of x = μ²: Taylor coefficients by differentiation
    x = sp.Symbol("x", positive=True)

    def in_x(e: sp.Expr) -> sp.Expr:
        return sp.simplify(e.subs(mu, sp.sqrt(x)))

    Zx = in_x(-zarg.subs(q, mu * k_0))
    summed_x = summed.subs({es: in_x(a2), ss: in_x(b1 - 1)}).subs(Zs, Zx)
    pre = {name: sp.simplify(parts[name] * mu) for name in ("T0", "K")}
    if any(e.has(mu) for e in pre.values()) or parts["T1"].has(mu):
        raise DerivationError(f"T_0, K are not c/μ or T_1 not constant: {parts}")
    taylor = [sp.simplify(sp.diff(summed_x, x, j).subs(x, 0) / sp.factorial(j)) for j in range(terms)]
    if taylor[0] != 0:
        raise DerivationError("F − 1 does not vanish at μ = 0")
    # τ*/u_0 = T0 + T1 μk_0 + K (F − 1) = μ⁻¹ [T0μ + Kμ Σ_j x^j a_j] + T1 μ k_0
    out = {-1: pre["T0"]}
    if terms > 1:
        out[1] = sp.simplify(parts["T1"] * k_0 + pre["K"] * taylor[1])
    if terms > 2:
        out[3] = sp.simplify(pre["K"] * taylor[2])
    return out


def _in_Z0(expr: sp.Expr) -> sp.Expr:
    """Rewrite a coefficient in k_0 in terms of Z_0 = (15π/16) k_0."""
    e = sp.expand_log(expr.subs(k_0, Z_0 / z_scale()), force=True)
    return sp.simplify(sp.logcombine(sp.expand(e), force=True))


@stored
def stop_time_coefficients() -> dict[int, sp.Expr]:
    """c_j(k_0) of τ*/u_0 = 16/(5μ) + μ c_1 + μ³ c_3 + O(μ⁵): matched = exact (checked), in Z_0.

    c_{−1} = 16/5,  c_1 = 3πk_0/7 + (24/35) ln(1 + Z_0),
    c_3 = (6/245)[6Z_0/(1 + Z_0) + 4 ln(1 + Z_0) + 3 ln²(1 + Z_0) + 10 Li₂(−Z_0)].

    >>> c = stop_time_coefficients()
    >>> c[-1], c[1]
    (16/5, 16*Z_0/35 + 24*log(Z_0 + 1)/35)
    >>> c[3]
    6*(3*Z_0*log(Z_0 + 1)**2 + 4*Z_0*log(Z_0 + 1) + 10*Z_0*polylog(2, -Z_0) + 6*Z_0 + 3*log(Z_0 + 1)**2 + 4*log(Z_0 + 1) + 10*polylog(2, -Z_0))/(245*(Z_0 + 1))
    """
    m_, e_ = stop_time_matched(3), stop_time_from_exact(3)
    for j in e_:
        if not is_zero(sp.expand_func(_split_logs(m_[j] - _in_Z0(e_[j])))):
            raise DerivationError(f"matched and exact expansions differ at μ^{j}: {m_[j]} vs {e_[j]}")
    return {j: m_[j] for j in sorted(m_)}


def stop_time_asymptotic(order: int) -> sp.Expr:
    """τ*_n(μ, u_0, v_0), the truncations used by ``numeric.stop_time_asymptotic``.

    order 0: 16u_0/(5μ) + 3πv_0/7 (the two stages as if independent; exact on both axes);
    order 1: + (24/35) μu_0 ln(1 + 15πv_0/(16μu_0));   order 2: + μ³u_0 c_3.
    The error of order n is O(μ^(2n+1) u_0) at fixed k_0, i.e. O(μ^(2n+2)) relative.

    >>> stop_time_asymptotic(0)
    u_0*(3*pi*v_0/(7*u_0) + 16/(5*mu))
    >>> at = {mu: sp.Rational(1, 10), u_0: 1, v_0: 1}       # exact slip time 33.5801868286 (similarity)
    >>> [f"{float(stop_time_asymptotic(n).subs(at)):.10f}" for n in (0, 1, 2)]
    ['33.3463968515', '33.5806482228', '33.5801865821']
    """
    order = integer("order", order, allowed=(0, 1, 2))
    c = {j: e.subs(Z_0, z_scale() * k_0) for j, e in stop_time_coefficients().items()}
    of = orbit_functions()
    slip = of["delta_inf"] * k_0
    parts = [c[-1] / mu + mu * slip, mu * sp.expand(c[1] - slip), mu**3 * c[3]]
    return sum(u_0 * e.subs(k_0, v_0 / (mu * u_0)) for e in parts[: order + 1])


def fixed_ratio_gauges() -> dict[str, sp.Expr]:
    """The expansion at fixed q_0 = v_0/u_0 (k_0 = q_0/μ → ∞): logarithms of μ appear.

    With Z = Z_0 = (15π/16) q_0/μ: ln(1 + Z) = ln Z + ln(1 + w), w = 1/Z, and the inversion
    Li₂(−Z) = −π²/6 − ½ ln²Z − Li₂(−w) (checked by differentiation and at Z = 1); each coefficient
    c_j is expanded in w at fixed ln Z and its w⁰ part kept (the w-terms are higher powers of μ,
    e.g. μ·w = O(μ²)); then ln Z = ln(15πq_0/16) + ℓ, ℓ = ln(1/μ).  Returns {"mu^j ell^b": coefficient}
    of τ*/u_0 for the c_j of :func:`stop_time_coefficients` (j = −1, 1, 3).

    >>> g = fixed_ratio_gauges()
    >>> g["mu^-1 ell^0"], g["mu^0 ell^0"], g["mu^1 ell^1"]
    (16/5, 3*pi*q_0/7, 24/35)
    """
    Z, w, Lz = sp.symbols("Z w L_Z", positive=True)
    inv = sp.polylog(2, -Z) - (-sp.pi**2 / 6 - sp.log(Z) ** 2 / 2 - sp.polylog(2, -1 / Z))
    if not is_zero(sp.expand_func(sp.diff(inv, Z))) or abs(sp.N(inv.subs(Z, 1), 30)) > 1e-25:
        raise DerivationError("dilogarithm inversion failed")
    ell = sp.Symbol("ell", positive=True)  # ℓ = ln(1/μ)
    out: dict[str, sp.Expr] = {}
    for j, cj in stop_time_coefficients().items():
        e = cj.subs(Z_0, Z)
        e = e.subs(sp.polylog(2, -Z), -sp.pi**2 / 6 - Lz**2 / 2 - sp.polylog(2, -w))
        e = e.subs(sp.log(Z + 1), Lz + sp.log(1 + w)).subs(Z, 1 / w)
        lead = sp.expand(sp.series(sp.expand_func(e), w, 0, 1).removeO())
        # the term linear in Z (3πk_0/7 = (16/35) Z) is the slip term: μ·Z = (15π/16) q_0 at order μ⁰
        slip = sp.expand(lead).coeff(w, -1)
        lead0 = sp.expand(lead - slip / w)
        if lead0.has(w):
            raise DerivationError(f"c_{j} at Z → ∞ has other negative powers of w: {lead}")
        lead0 = sp.expand(lead0.subs(Lz, sp.log(z_scale() * q_0) + ell))
        lead0 = sp.expand(sp.expand_log(lead0, force=True))
        if slip != 0:
            out[f"mu^{j - 1} ell^0"] = sp.simplify(slip * z_scale() * q_0)
        for b in range(0, 4):
            cb = lead0.coeff(ell, b)
            if cb != 0:
                out[f"mu^{j} ell^{b}"] = sp.simplify(cb)
    return out


# ======================================================================== E. the exact law ====

@stored
def exact_law_stop_time() -> dict[str, object]:
    """Item 4: τ* under the exact law (1.3)/(1.5) vs the Padé law, from the same identity.

    For any law, τ* = μu_0[δ_0/(μ²γ_0) + δ_∞ k_0 + Ψ(k_0)] + O(μ³u_0 …) with
        Ψ(k_0) = ∫_0^{k_0} (δ − δ_0 − δ_∞ k) dk/k − (δ_0/γ_0) ∫_0^{k_0} (γ − γ_0) dk/k,
    i.e. τ* ≈ 3πu_0/(5μM(0)) + 3πv_0/(7F(∞)) + μu_0Ψ(k_0): the leading terms depend on M(0) and F(∞)
    only (F'(0) cancels in δ_0/γ_0); Ψ depends on the whole law on [0, k_0]: as k_0 → 0 on F''(0)
    and M'(0) (Ψ ~ Ψ'(0) k_0), as k_0 → ∞ through Ψ ~ A ln k_0 + B with
        A = (δ_∞·0 + lim(δ − δ_∞k) − δ_0) − (δ_0/γ_0)(γ_∞ − γ_0),
    where lim(δ − δ_∞k) = (3π/7) lim k(1/F − 1/F(∞)) is the 1/k term of F at ∞ (8/(3π) for the Padé,
    0 for the exact law, whose F = 1 − 1/(10k²) + …) and γ_∞ = (5/7) lim kM.
    Returned: leading terms and A, Ψ'(0), and Ψ in closed form on k_0 ≤ 1, for both laws.

    >>> terms = exact_law_stop_time()["exact"]
    >>> terms["pivot coefficient (of u0/mu)"], terms["slip coefficient (of v0)"], terms["log coefficient A"]
    (16/5, 3*pi/7, -16/35)
    >>> terms["Psi(k0), k0<=1"]
    6*k_0**2/7 - 3*pi*k_0/7 + 8*log(4 - k_0**2)/7 - 16*log(2)/7
    """
    return {name: law_stop_time_terms(name) for name in ("pade", "exact")}


def law_stop_time_terms(name: str) -> dict[str, object]:
    """One law's entry of :func:`exact_law_stop_time` (``"pade"`` or ``"exact"``)."""
    return _law_stop_time_terms(choice("law", name, LAWS))


LAWS = ("pade", "exact")


@stored
def _law_stop_time_terms(name: str) -> dict[str, object]:
    if name == "pade":
        F, M = pade.force_pade(), pade.moment_pade()
        Fsmall, Msmall, Fbig, Mbig = F, M, F, M
    elif name == "exact":
        (Fsmall, Fbig), (Msmall, Mbig) = contact.branches("force"), contact.branches("moment")
    else:
        raise ValueError(f"law must be 'pade' or 'exact', got {name!r}")
    of = orbit_functions(Fsmall, Msmall)  # k ≤ 1 branch: γ_0, δ_0 and Ψ on [0, 1]
    of_big = _large_k_limits(Fbig, Mbig)
    d0, g0 = of["delta_0"], of["gamma_0"]
    lead = sp.simplify(d0 / g0)
    integrand = sp.simplify((of["delta"] - d0 - of_big["delta_inf"] * k) / k
                            - lead * (of["gamma"] - g0) / k)
    psi_small = _definite(integrand)
    A = sp.simplify(of_big["delta_rest_inf"] - d0 - lead * (of_big["gamma_inf"] - g0))
    return {"pivot coefficient (of u0/mu)": lead, "slip coefficient (of v0)": of_big["delta_inf"],
            "Psi integrand": integrand, "Psi(k0), k0<=1": psi_small,
            "Psi'(0)": sp.limit(integrand, k, 0), "log coefficient A": A,
            "F'(0)": sp.diff(Fsmall, k).subs(k, 0), "M(0)": Msmall.subs(k, 0)}


@lru_cache(maxsize=None)
def _psi_integrands(law: str) -> tuple[Callable, Callable, object]:
    """mpmath callables of the Ψ integrand on k ≤ 1 and k > 1, and the log coefficient A."""
    e = law_stop_time_terms(law)
    if law == "pade":
        f = sp.lambdify(k, e["Psi integrand"], "mpmath")
        return f, f, e["log coefficient A"]
    F_in, F_out = contact.branches("force")
    M_in, M_out = contact.branches("moment")
    d0g0 = e["pivot coefficient (of u0/mu)"]
    of_out = orbit_functions(F_out, M_out)
    big = _large_k_limits(F_out, M_out)
    of_in = orbit_functions(F_in, M_in)
    out_expr = ((of_out["delta"] - of_in["delta_0"] - big["delta_inf"] * k) / k
                - d0g0 * (of_out["gamma"] - of_in["gamma_0"]) / k)
    return (sp.lambdify(k, e["Psi integrand"], "mpmath"), sp.lambdify(k, out_expr, "mpmath"),
            e["log coefficient A"])


@lru_cache(maxsize=None)
def _psi_tail(law: str, K: int = 10**4, terms: int = 8) -> tuple[sp.Expr, sp.Expr]:
    """(∫_K^∞ (Ψ' − A/k) dk, the truncation bound) from the series of Ψ' at k = ∞ (SymPy)."""
    from . import analysis

    e = law_stop_time_terms(law)
    w = sp.Symbol("w", positive=True)
    if law == "pade":
        expr = e["Psi integrand"]
    else:
        # the k > 1 branches replaced by their series at ∞ (analysis.py, exact coefficients):
        # F and M to O(k^−(2·terms)), ample for Ψ' to O(k^−terms)
        F_s, M_s = analysis.series_at_infinity("force", terms), analysis.series_at_infinity("moment", terms)
        of_out = orbit_functions(F_s, M_s)
        of_in = orbit_functions(contact.branches("force")[0], contact.branches("moment")[0])
        expr = ((of_out["delta"] - of_in["delta_0"] - sp.limit(of_out["delta"] / k, k, sp.oo) * k) / k
                - e["pivot coefficient (of u0/mu)"] * (of_out["gamma"] - of_in["gamma_0"]) / k)
    ser = sp.series((expr - e["log coefficient A"] / k).subs(k, 1 / w), w, 0, terms + 1).removeO()
    tail = sum(ser.coeff(w, j) * sp.Integer(K) ** (1 - j) / (j - 1) for j in range(2, terms + 1))
    if ser.coeff(w, 1) != 0 or ser.coeff(w, 0) != 0:
        raise DerivationError(f"Ψ' − A/k is not O(1/k²) at ∞: {ser}")
    return tail, abs(ser.coeff(w, terms)) * sp.Integer(K) ** (1 - terms)


def psi(k0: object, law: str = "exact", dps: int = 30) -> mpmath.mpf:
    """Ψ(k_0) of :func:`exact_law_stop_time` for any k_0 ≥ 0, by mpmath quadrature (split at k = 1).

    τ* = 16u_0/(5μ) + 3πv_0/7 + μu_0Ψ(k_0) + O(μ³u_0) for both laws (the leading terms are the
    same); ``psi(k0, "pade")`` is (24/35) ln(1 + 15πk_0/16).  The k > 1 closed forms cancel for
    large k, so they are evaluated with 4·log10(k) guard digits.  ``k0`` a finite real >= 0
    (float, int, mpf or decimal string), ``dps`` a positive integer.

    >>> mpmath.nstr(psi(1, "pade", 20), 12), mpmath.nstr(mpmath.mpf(24) / 35 * mpmath.log(1 + 15 * mpmath.pi / 16), 12)
    ('0.941150110584', '0.941150110584')
    """
    law, dps = choice("law", law, LAWS), _dps(dps)
    with mpmath.workdps(dps + 5):
        K0 = mp_real("k0", k0, nonnegative=True)  # before the (cached, slow) integrands
    f_in, f_out, _ = _psi_integrands(law)
    with mpmath.workdps(dps + 5):
        if K0 <= 1:
            return +mpmath.quad(f_in, [0, K0])
        return +(mpmath.quad(f_in, [0, 1]) + mpmath.quad(closed_forms.guarded(f_out, dps), _log_points(K0)))


def psi_chebyshev(n: int = 28, dps: int = 30) -> dict[str, object]:
    """Ψ(k_0) of the exact law for k_0 ≥ 1 as A ln k_0 + G(w), w = 1/(k_0 + sqrt(k_0² − 1)) ∈ (0, 1].

    In z = arccosh k_0 = −ln w the law's branch point at k = 1 is removed (sqrt(k² − 1) = sinh z,
    asin(1/k) = π/2 − atan(sinh z)), and Ψ' − A/k = O(1/k²) at ∞; so G = Ψ − A ln k_0 is analytic
    on w ∈ [0, 1] (its nearest singularities are at w = ±i, z = ∓iπ/2), G(0) = B of
    :func:`psi_large_k0`.  G is interpolated at the n Chebyshev points of the first kind on
    [0, 1]; the values Ψ(k) = Ψ(1) + ∫_0^z ψ(cosh t) sinh t dt come from Gauss–Legendre panels
    (width ≤ 1/2, 20 nodes, guard digits growing with log k) of the k > 1 integrand of
    :func:`_psi_integrands`.

    Returns ``{"A", "coefficients", "max_error"}``: A exact, the Chebyshev coefficients of G in
    x = 2w − 1 rounded to float64, and the largest difference between that float64 series and G
    at the n − 1 points between the nodes.  Raises :class:`DerivationError` if it exceeds 1e−15.
    ``n`` an integer >= 2, ``dps`` a positive integer.
    """
    n, dps = integer("n", n, minimum=2), _dps(dps)
    _, f_out, A_ = _psi_integrands("exact")
    e = law_stop_time_terms("exact")
    with mpmath.workdps(dps + 10):
        theta = [mpmath.pi * (j + mpmath.mpf(1) / 2) / n for j in range(n)]
        mids = [mpmath.pi * j / n for j in range(1, n)]
        ws = [(1 + mpmath.cos(t)) / 2 for t in theta + mids]
        zs = [-mpmath.log(w) for w in ws]
        psi1 = mpmath.mpf(sp.N(e["Psi(k0), k0<=1"].subs(k_0, 1), dps + 15))
        g = closed_forms.guarded(f_out, dps)
        xg, wg = gauss_legendre(20)
        order = sorted(range(len(zs)), key=lambda i: zs[i])
        values = [mpmath.mpf(0)] * len(zs)
        z, total = mpmath.mpf(0), psi1
        for i in order:
            while z < zs[i]:
                b = min(z + mpmath.mpf(1) / 2, zs[i])
                h = (b - z) / 2
                total += h * mpmath.fsum(w_ * g(mpmath.cosh(z + h * (t + 1))) * mpmath.sinh(z + h * (t + 1))
                                         for t, w_ in zip(xg, wg))
                z = b
            values[i] = total
        a = mpmath.mpf(sp.N(A_, dps + 15))
        G = [val - a * mpmath.log((1 / w + w) / 2) for val, w in zip(values, ws)]
        coef = [2 * mpmath.fsum(G[j] * mpmath.cos(m * theta[j]) for j in range(n)) / n for m in range(n)]
        coef[0] /= 2
        coef = [float(c) for c in coef]
        worst = max(abs(mpmath.fsum(c * mpmath.cos(m * t) for m, c in enumerate(coef)) - Gv)
                    for t, Gv in zip(mids, G[n:]))
    if worst > 1e-15:
        raise DerivationError(f"Chebyshev series of Ψ − A ln k0 off by {mpmath.nstr(worst, 3)} between the nodes")
    return {"A": A_, "coefficients": coef, "max_error": float(worst)}


def _log_points(K0) -> list:
    pts, x = [mpmath.mpf(1)], mpmath.mpf(2)
    while x < K0:
        pts.append(x)
        x *= 8
    return pts + [K0]


def psi_large_k0(law: str = "exact", dps: int = 30) -> tuple[object, mpmath.mpf]:
    """(A, B) with Ψ(k_0) = A ln k_0 + B + o(1) as k_0 → ∞.

    B = Ψ(1) + ∫_1^K (Ψ' − A/k) dk + ∫_K^∞ (series of Ψ' − A/k at ∞), K = 10⁴.

    >>> A, B = psi_large_k0("pade", 20)         # Ψ = (24/35) ln(1 + 15πk_0/16) = A ln k_0 + B + o(1)
    >>> A, mpmath.nstr(B, 12), mpmath.nstr(A * mpmath.log(15 * mpmath.pi / 16), 12)
    (24/35, '0.740702650088', '0.740702650088')
    """
    law, dps = choice("law", law, LAWS), _dps(dps)
    f_in, f_out, A_ = _psi_integrands(law)
    tail, bound = _psi_tail(law)
    with mpmath.workdps(dps + 5):
        a = mpmath.mpf(sp.N(A_, dps + 10))
        g = closed_forms.guarded(f_out, dps)
        B = (mpmath.quad(f_in, [0, 1]) + mpmath.quad(lambda kk: g(kk) - a / kk, _log_points(mpmath.mpf(10**4)))
             + mpmath.mpf(sp.N(tail, dps + 10)))
        if mpmath.mpf(sp.N(bound, 20)) > mpmath.mpf(10) ** (-dps + 5):
            raise DerivationError("series tail of Ψ' at ∞ not accurate enough")
        return A_, +B


def _definite(integrand: sp.Expr) -> sp.Expr:
    """∫_0^{k_0} integrand dk for 0 < k_0 ≤ 1 (antiderivative checked by differentiation), real form."""
    A = antiderivative(sp.cancel(integrand) if not integrand.has(sp.log) else integrand, k)
    val = sp.expand(sp.expand_log(A.subs(k, k_0) - sp.limit(A, k, 0, "+"), force=True))
    half = sp.Rational(1, 2)
    # ln of an argument that is negative on (0, 1]: ln(a) = ln(−a) + iπ
    val = val.replace(lambda e: isinstance(e, sp.log) and e.has(k_0) and (e.args[0].subs(k_0, half) < 0) is sp.true,
                      lambda e: sp.log(sp.expand(-e.args[0])) + sp.I * sp.pi)
    val = sp.simplify(sp.expand(val))
    if val.has(sp.I):
        raise DerivationError(f"Ψ(k_0) is not real on (0, 1]: {val}")
    return val


def _large_k_limits(F: sp.Expr, M: sp.Expr) -> dict[str, sp.Expr]:
    of = orbit_functions(F, M)
    d_inf = sp.limit(of["delta"] / k, k, sp.oo)
    return {"delta_inf": d_inf, "delta_rest_inf": sp.limit(of["delta"] - d_inf * k, k, sp.oo),
            "gamma_inf": sp.limit(of["gamma"], k, sp.oo)}


# ======================================================================== F. constants of the float64 code

@stored
def numeric_constants() -> dict[str, sp.Expr]:
    """The derived constants and coefficient functions that ``numeric.asymptotics`` uses.

    PIVOT, SLIP: τ*_0 = PIVOT u_0/μ + SLIP v_0;  Z_SCALE: Z_0 = Z_SCALE k_0;  C1_LOG: the μ-term
    C1_LOG μu_0 ln(1 + Z_0);  KAPPA, LAMBDA: κ = KAPPA μ², λ = LAMBDA μ² of the composite;
    C3: c_3 as a function of (Z, L = ln(1+Z), li2 = Li₂(−Z));  C3_TAYLOR: its Taylor coefficients at Z = 0.

    >>> c = numeric_constants()
    >>> c["PIVOT"], c["SLIP"], c["Z_SCALE"], c["C1_LOG"], c["KAPPA"], c["LAMBDA"]
    (16/5, 3*pi/7, 15*pi/16, 24/35, 5/14, 3/14)
    >>> c["C3_TAYLOR"][:5]
    [0, 0, -3/49, 58/735, -87/980]
    """
    c = stop_time_coefficients()
    of = orbit_functions()
    zs = z_scale()
    rest = sp.expand(c[1] - of["delta_inf"] * Z_0 / zs)
    c1_log = sp.simplify(rest / sp.log(1 + Z_0))
    if c1_log.free_symbols:
        raise DerivationError(f"c_1 − SLIP k_0 is not C·ln(1 + Z_0): {rest}")
    comp = composite(1)
    Lsym, li2 = sp.symbols("L li2")
    c3 = sp.expand(c[3]).subs(sp.polylog(2, -Z_0), li2).subs(sp.log(Z_0 + 1), Lsym)
    if c3.has(sp.polylog) or c3.has(sp.log):
        raise DerivationError(f"c_3 not in (Z, L, li2): {c3}")
    taylor = sp.series(sp.expand_func(c[3]), Z_0, 0, 30).removeO()
    coeffs = [sp.nsimplify(taylor.coeff(Z_0, j)) for j in range(30)]
    return {"PIVOT": c[-1], "SLIP": of["delta_inf"], "Z_SCALE": zs, "C1_LOG": c1_log,
            "KAPPA": sp.simplify(comp["kappa"] / mu**2), "LAMBDA": sp.simplify(comp["lambda"] / mu**2),
            "C3": sp.simplify(c3), "C3_TAYLOR": coeffs, "_symbols": (Z_0, Lsym, li2)}


#: the μ-range on which the error bounds of :func:`stop_time_error_constants` are claimed
ERROR_BOUND_MU_MAX = sp.Rational(3, 10)


def stop_time_error_constants() -> dict[int, sp.Rational]:
    """C_n of the bound |τ*_n − τ*|/τ* ≤ C_n μ^(2n+2) (1 + ln(1 + 1/μ²))^(n+1), 0 < μ ≤ 0.3, all k_0.

    The leading logarithms give the μ → 0 limit of the worst ratio over k_0: with
    T(q) = T0 + T1 q + K (F − 1) (:func:`similarity.stop_time_parts`) and, at k_0 → ∞,
    F − 1 ~ Z^(−e) − 1, e ~ ε μ² (ε = lim e/μ², from :func:`similarity.orbit_constants`), the
    order-n remainder of τ*/u_0 is ~ K (−ε μ² ln Z)^(n+1)/(n+1)! while τ* ~ T0 u_0, so the ratio
    tends to (−K/T0) ε^(n+1)/(n+1)! (= (3/2)/(7^(n+1) (n+1)!)).  C_n is 1.1 times that limit,
    rounded up to 4 digits; ``benchmarks/bench_asymptotics.py`` measures the ratio at 60
    digits for μ ∈ [1e-5, 0.3], k_0 ∈ {0} ∪ [1e-3, 1e12] (max below C_n/1.25 at every order) and
    ``tests/test_numeric_asymptotics.py`` re-checks the bound against the exact slip time.

    >>> stop_time_error_constants()
    {0: 1179/5000, 1: 421/25000, 2: 4009/5000000}
    """
    parts = similarity.stop_time_parts()
    ratio = sp.simplify(-parts["K"] / parts["T0"])
    rate = sp.limit(similarity.orbit_constants()["e"] / mu**2, mu, 0)
    if not (ratio.is_number and rate.is_number and ratio > 0 and rate > 0):
        raise DerivationError(f"the leading-log constants are not positive numbers: {ratio}, {rate}")
    out = {}
    for n in (0, 1, 2):
        c = sp.Rational(11, 10) * ratio * rate ** (n + 1) / sp.factorial(n + 1)
        scale = 10 ** (3 - sp.floor(sp.log(c, 10)))
        out[n] = sp.ceiling(c * scale) / scale
    return out
