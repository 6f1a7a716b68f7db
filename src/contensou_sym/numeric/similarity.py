"""The rolling sphere under any friction law, by the similarity reduction (float64).

Eq. (2.6) for a law F(k), M(k) of k = v/(μu) (u = R|ω_z|, v the slip speed, τ = (3πNf/(2m)) t):

    du/dτ = −(5μ/3π) M(k),      dv/dτ = −(7/3π) F(k).

Both rates are homogeneous of degree 0 in (u, v), so along an orbit everything is a function of
k alone (:func:`contensou_sym.similarity.general_orbit_integrands`, generated into
``_sphere_generated.orbit_rates``):

    d ln u/d ln k = α(k) = 5μ²kM/(7F − 5μ²kM),    dτ = −u β(k) d ln k,    β = 3πμk/(7F − 5μ²kM).

With α_0 = α(0), c(k) = ∫_0^k (α − α_0) dt/t and H(k) = ∫_0^k t^(α_0−1) e^(c(t)) β(t) dt,

    u(k) = u_0 (k/k_0)^(α_0) e^(c(k) − c(k_0)),   v = μku,
    time left at k:  R(k) = C H(k),   C = u_0 k_0^(−α_0) e^(−c(k_0)),   τ* = R(k_0),
    slip distance:   S = ∫ v dτ = μ C² ∫ t^(2α_0) e^(2c(t)) β(t) dt.

Quadrature (sums of positive terms; no ODE solver):

* k ∈ [0, k_L], k_L = min(k_0, 1), where every law is analytic (the exact law (1.3)/(1.5) is a
  polynomial there).  In x = k/k_L: on [0, 1/2] a product Gauss rule for the weight x^(α_0) — the
  k → 0 end, where the integrand of H decays only like k^(α_0 − 1) with α_0 ~ 5μ²/14, is summed
  exactly as H = k^(α_0) (β_0/α_0 + ∫_0^1 x^(α_0) (g(kx) − β_0)/x dx), g = e^c β; on [1/2, 1]
  Gauss–Legendre.
* k ∈ [1, k_0] in z = arccosh k: the branch point of the exact law at k = 1 (F and M only C²
  there) is removed, sqrt(k² − 1) = sinh z, asin(1/k) = π/2 − atan(sinh z); fixed panels in z
  up to z = 40, where ln k is z − ln 2 to 1e−35.
* k > cosh 40 ≈ 1.2e17: F = F(∞) and kM = lim kM to O(1/k), so α and β/k are constants and the
  piece is integrated in closed form.

c(k) at the nodes of a panel comes from its spectral integration matrix (the integral of the
interpolating polynomial).  :func:`stop_time`, :func:`trajectory` and :func:`slip_distance` take
validated, broadcast float64 arrays of interior points (u_0, v_0 > 0) scaled so that
max(u_0, v_0) ∈ [1/2, 1); :mod:`contensou_sym.numeric.sphere` does the validation, the scaling
and the axes.

τ* under the exact law has a compiled path (numba, ``_kernels.BACKEND == "numba"``): the same
quadrature one point at a time, with k, tanh z, ln cosh z and the law's F, M tabulated once at the
nodes of every whole z-panel and of the left part for k_L = 1 (only α, β, c and the exponentials
depend on μ).  Other laws, :func:`solve` and the NumPy backend use the array code below.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any, Callable, NamedTuple

import numpy as np

from ._kernels import BACKEND
from ._sphere_generated import orbit_rates, orbit_rates_at_zero

__all__ = ["LawFunctions", "law_functions", "stop_time", "solve", "Solution", "quadrature_cost"]

_N = 16                   # Gauss–Legendre nodes per panel (the fits (1.4)/(1.6), whose poles at
                          # k = −0.34, −0.85 are the nearest seen, need 16 for 3e−14)
_Z_EDGES = (0.0, 1.0, 2.0, 3.5, 5.0, 7.0, 9.5, 12.5, 16.0, 20.0, 25.0, 31.0, 40.0)
_Z_CAP = _Z_EDGES[-1]     # k > cosh(_Z_CAP): the law at its k → ∞ limits
_K_TINY = 1e-250          # laws are evaluated at k ≥ this (the rates are O(k) there: no underflow)
_LN2 = np.log(2.0)
_MAX_NEWTON = 100


# ------------------------------------------------------------------ quadrature rules ----------

class QuadratureRule(NamedTuple):
    x: np.ndarray   # nodes on [0, 1]
    w: np.ndarray   # weights on [0, 1] (sum 1)
    S: np.ndarray   # S[i, j] = ∫_0^{x_i} ℓ_j: cumulative integral of the interpolant
    B: np.ndarray   # B[n, i] = (2n + 1) P̃_n(x_i) w_i: Legendre coefficients from node values


@lru_cache(maxsize=None)
def quadrature_rule(n: int) -> QuadratureRule:
    leg = np.polynomial.legendre
    xi, wi = leg.leggauss(n)
    x, w = (xi + 1) / 2, wi / 2
    V = leg.legvander(xi, n - 1)                       # P_m(ξ_i)
    B = (2 * np.arange(n)[:, None] + 1) * V.T * w      # p = Σ_m a_m P̃_m, a = B @ p(x)
    # ∫_0^{x_i} P̃_m = ½ ∫_{−1}^{ξ_i} P_m
    I = np.stack([leg.legval(xi, leg.legint(np.eye(n)[m], lbnd=-1)) / 2 for m in range(n)], axis=1)
    return QuadratureRule(x, w, I @ B, B)


def _power_weights(a: np.ndarray) -> np.ndarray:
    """W[..., i] with ∫_0^1 x^a h(x) dx = Σ_i W_i h(x_i) for h of degree < N (product rule).

    m_n = ∫_0^1 x^a P̃_n(x) dx = a(a − 1)⋯(a − n + 1)/((a + 1)(a + 2)⋯(a + n + 1)).
    """
    r = quadrature_rule(_N)
    a = np.asarray(a, dtype=np.float64)[..., None]
    n = np.arange(1, _N)
    ratios = (a - n + 1) / (a + n + 1)
    m = np.concatenate([1 / (a + 1), np.cumprod(ratios, axis=-1) / (a + 1)], axis=-1)
    return m @ r.B


# ------------------------------------------------------------------ the law -------------------

class LawFunctions(NamedTuple):
    """A friction law for the quadrature: ``pair(k)`` → (F, M) and its limits.

    ``F1`` = F'(0), ``M0`` = M(0), ``F_inf`` = F(∞), ``kM_inf`` = lim kM — read off the law's own
    float64 values (so that α − α_0 and β/k − β_∞ vanish at the ends in the same arithmetic).

    The exact law's: F'(0) = 3π/8, M(0) = 3π/16, F(∞) = 1, lim kM = 1/5 (to an ulp):

    >>> lf = law_functions("exact")
    >>> print(lf.name, lf.F1, 3 * np.pi / 8, lf.M0, 3 * np.pi / 16, lf.F_inf, lf.kM_inf)
    exact 1.1780972450961724 1.1780972450961724 0.5890486225480862 0.5890486225480862 1.0 0.19999999999999998
    >>> F, M = lf.pair(np.array([0.0, 1.0]))
    >>> F, M
    (array([0.        , 0.88357293]), array([0.58904862, 0.22089323]))
    """

    name: str
    pair: Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]
    F1: float
    M0: float
    F_inf: float
    kM_inf: float


def _exact_pair(k: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    from .hertz import friction

    return friction(k)


_LAW_RULE = ("law must be 'exact' or a law object with force(k) and moment(k) "
             "(the Padé law: sphere.stop_time(..., law='pade'))")


def law_functions(law: Any) -> LawFunctions:
    """``"exact"`` ((1.3), (1.5)) or a law object with ``force(k)`` and ``moment(k)`` (e.g. the
    result of :func:`contensou_sym.numeric.law`).

    >>> from contensou_sym.numeric import law
    >>> lf = law_functions(law(1e-6))
    >>> print(lf.name, lf.F1, lf.M0, lf.F_inf, lf.kM_inf)
    force split[y^9], moment split[y^10] 1.1780972450961724 0.5890486225480862 0.9999999999999999 0.19999999999999998
    >>> law_functions(3.0)
    Traceback (most recent call last):
        ...
    ValueError: law must be 'exact' or a law object with force(k) and moment(k) (the Padé law:
    sphere.stop_time(..., law='pade')), got 3.0

    A law must slide and pivot (F(∞) > 0, M(0) > 0, …):

    >>> class NoForce:
    ...     def force(self, k):
    ...         return np.zeros_like(np.asarray(k, dtype=float))
    ...     def moment(self, k):
    ...         return np.ones_like(np.asarray(k, dtype=float))
    >>> law_functions(NoForce())
    Traceback (most recent call last):
        ...
    ValueError: law 'NoForce' must have F'(0) > 0, M(0) > 0, F(∞) > 0 and lim kM > 0,
    got 0.0, 1.0, 0.0, 1e+200
    """
    if isinstance(law, str):
        if law != "exact":
            raise ValueError(f"{_LAW_RULE}, got {law!r}")
        pair, name = _exact_pair, "exact"
    elif callable(getattr(law, "force", None)) and callable(getattr(law, "moment", None)):
        def pair(k, _law=law):
            return np.asarray(_law.force(k), dtype=np.float64), np.asarray(_law.moment(k), dtype=np.float64)
        name = str(getattr(law, "name", type(law).__name__))
    else:
        raise ValueError(f"{_LAW_RULE}, got {law!r}")
    small, big = 1e-200, 1e200
    F, M = pair(np.array([small, 0.0, big]))
    out = LawFunctions(name, pair, float(F[0] / small), float(M[1]), float(F[2]), float(big * M[2]))
    if not (out.F1 > 0 and out.M0 > 0 and out.F_inf > 0 and out.kM_inf > 0 and all(np.isfinite(out[2:]))):
        raise ValueError(f"law {name!r} must have F'(0) > 0, M(0) > 0, F(∞) > 0 and lim kM > 0, "
                         f"got {out.F1}, {out.M0}, {out.F_inf}, {out.kM_inf}")
    return out


class Rates:
    """α, β of a law for a batch of μ (shape (n,)), and their limits at k = 0 and k = ∞."""

    def __init__(self, law: LawFunctions, mu: np.ndarray) -> None:
        self.law, self.mu = law, mu
        self.a0, self.b0 = orbit_rates_at_zero(mu, law.F1, law.M0)
        # k → ∞: F → F_inf, kM → kM_inf; α → α_∞ and β/k → β_∞ (orbit_rates is linear in 1/k there)
        self.a_inf, self.b_inf = orbit_rates(1.0, mu, law.F_inf, law.kM_inf)

    def subset(self, idx: np.ndarray) -> "Rates":
        out = object.__new__(Rates)
        out.law, out.mu = self.law, self.mu[idx]
        out.a0, out.b0, out.a_inf, out.b_inf = self.a0[idx], self.b0[idx], self.a_inf[idx], self.b_inf[idx]
        return out

    def at(self, k: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(α, β) at k of shape (n, m)."""
        kk = np.maximum(k, _K_TINY)
        F, M = self.law.pair(kk.ravel())
        return orbit_rates(kk, self.mu[:, None], F.reshape(kk.shape), M.reshape(kk.shape))


# ------------------------------------------------------------------ the panels ----------------

class _Left(NamedTuple):
    """[0, k] (k ≤ 1): c(k), Ĵ with H(k) = k^(α_0)(β_0/α_0 + Ĵ), K̂ with ∫_0^k t^(2α_0) e^(2c) β dt
    = k^(1 + 2α_0) K̂, and g(k) = e^(c(k)) β(k)."""

    c: np.ndarray
    J: np.ndarray
    K2: np.ndarray
    g: np.ndarray


def _left(rates: Rates, k: np.ndarray) -> _Left:
    r = quadrature_rule(_N)
    a0, b0 = rates.a0[:, None], rates.b0[:, None]
    xa, xb = r.x / 2, 0.5 + r.x / 2                          # [0, 1/2] and [1/2, 1] in x = t/k
    x = np.concatenate([xa, xb, [1.0]])
    alpha, beta = rates.at(k[:, None] * x)
    f = (alpha - a0) / x                                     # dc/dx
    fa, fb = f[:, :_N], f[:, _N:2 * _N]
    c_half = 0.5 * fa @ r.w
    ca = 0.5 * fa @ r.S.T
    cb = c_half[:, None] + 0.5 * fb @ r.S.T
    c_end = c_half + 0.5 * fb @ r.w
    ga, gb = np.exp(ca) * beta[:, :_N], np.exp(cb) * beta[:, _N:2 * _N]
    half_a0 = np.exp(-rates.a0 * _LN2)                       # (1/2)^α_0
    W1, W2 = _power_weights(rates.a0), _power_weights(2 * rates.a0)
    # ∫_0^{1/2} x^(α_0 − 1) g dx = (1/2)^α_0 [β_0/α_0 + (1/2) Σ W_i (g(x_i/2) − β_0)/(x_i/2)]
    J = (rates.b0 * np.expm1(-rates.a0 * _LN2) / rates.a0
         + half_a0 * 0.5 * np.sum(W1 * (ga - b0) / xa, axis=1)
         + 0.5 * np.sum(r.w * xb ** (a0 - 1) * gb, axis=1))
    K2 = (half_a0 ** 2 * 0.5 * np.sum(W2 * np.exp(ca) * ga, axis=1)
          + 0.5 * np.sum(r.w * xb ** (2 * a0) * np.exp(cb) * gb, axis=1))
    return _Left(c_end, J, K2, np.exp(c_end) * beta[:, -1])


class _Panel(NamedTuple):
    """[z_a, z_b] in z = arccosh k: c at both ends, ∫ of the H and S integrands, g and ln k at the end
    named by ``at``."""

    c_a: np.ndarray
    c_b: np.ndarray
    H: np.ndarray
    K2: np.ndarray
    g: np.ndarray
    lk: np.ndarray


def _ln_cosh(z: np.ndarray) -> np.ndarray:
    return z + np.log1p(np.exp(-2 * z)) - _LN2


def _panel(rates: Rates, za: np.ndarray, d: np.ndarray, c_known: np.ndarray, known_at_a: bool,
           at_b: bool = True) -> _Panel:
    """Gauss–Legendre on [z_a, z_a + d] with c given at z_a (``known_at_a``) or at z_a + d.

    In z: d ln k = tanh z dz, dk = sinh z dz; the H integrand is k^(α_0) e^c β tanh z, the S
    integrand k^(2α_0) e^(2c) β sinh z.  ``g`` and ``lk`` are that H integrand and ln k at the upper
    end (``at_b``) or the lower one.  The length d is passed, not the upper end, so that a short
    piece next to a known point keeps its relative accuracy.
    """
    r = quadrature_rule(_N)
    d = d[:, None]
    z = np.concatenate([za[:, None] + d * r.x, (za + d[:, 0] if at_b else za)[:, None]], axis=1)
    k = np.cosh(z)
    th = np.tanh(z)
    alpha, beta = rates.at(k)
    a0 = rates.a0[:, None]
    f = (alpha - a0) * th
    tot = d[:, 0] * (f[:, :_N] @ r.w)
    c_a = c_known if known_at_a else c_known - tot
    c_b = c_a + tot
    cz = c_a[:, None] + d * (f[:, :_N] @ r.S.T)
    c_end = (c_b if at_b else c_a)[:, None]
    cz = np.concatenate([cz, c_end], axis=1)
    lk = _ln_cosh(z)
    e1 = np.exp(a0 * lk + cz)
    g = e1 * beta * th
    s = e1 * e1 * beta * np.sinh(z)
    return _Panel(c_a, c_b, d[:, 0] * (g[:, :_N] @ r.w), d[:, 0] * (s[:, :_N] @ r.w), g[:, -1], lk[:, -1])


def _below_kL(rates: Rates, yL: np.ndarray, delta: np.ndarray, cL: np.ndarray) -> _Panel:
    """[k, k_L] with ln k = ln k_L + δ (−ln 4 ≤ δ ≤ 0), Gauss–Legendre in ln t, c known at k_L.

    Returns c and g = e^c β at k, and the H and S integrals over the piece (H: t^(α_0) e^c β d ln t
    over k_L^(α_0), S: t^(2α_0) e^(2c) β dt over k_L^(1 + 2α_0), like Ĵ and K̂ of :class:`_Left`, so
    that neither underflows nor needs the large C): a short piece next to k_L keeps its relative
    accuracy.
    """
    r = quadrature_rule(_N)
    d = -delta[:, None]
    t = np.concatenate([(yL + delta)[:, None] + d * r.x, (yL + delta)[:, None]], axis=1)
    alpha, beta = rates.at(np.exp(t))
    a0 = rates.a0[:, None]
    f = alpha[:, :_N] - a0                                    # dc/d ln t
    tot = d[:, 0] * (f @ r.w)
    c = cL[:, None] - tot[:, None] + d * (f @ r.S.T)
    c = np.concatenate([c, (cL - tot)[:, None]], axis=1)
    ts = t - yL[:, None]                                      # ln(t/k_L)
    e1s = np.exp(a0 * ts + c)
    H = d[:, 0] * ((e1s * beta)[:, :_N] @ r.w)
    K2 = d[:, 0] * ((e1s * e1s * beta * np.exp(ts))[:, :_N] @ r.w)
    return _Panel(cL - tot, cL, H, K2, np.exp(c[:, -1]) * beta[:, -1], t[:, -1])


# ------------------------------------------------------------------ slip time -----------------

class _Pass(NamedTuple):
    """One pass from k = 0 to k_0 for interior points (all arrays of shape (n,) or (n, P))."""

    rates: Rates
    y0: np.ndarray          # ln k_0
    z0: np.ndarray          # arccosh k_0 (0 if k_0 ≤ 1)
    kL: np.ndarray          # min(k_0, 1)
    left: _Left
    c_edge: np.ndarray      # c at the lower edge of each z-panel (n, P)
    dH: np.ndarray          # ∫ of the H integrand over each z-panel (0 where inactive)
    dK2: np.ndarray         # ∫ of the S integrand over each z-panel
    c0: np.ndarray          # c(k_0) (c at the cap when k_0 > cosh 40)
    H_cap: np.ndarray       # H at min(k_0, cosh 40)
    K2_cap: np.ndarray
    lnC: np.ndarray         # ln C, C = u_0 k_0^(−α_0) e^(−c(k_0)), for the part below the cap
    yL: np.ndarray          # ln k_L = min(ln k_0, 0)
    lnCL: np.ndarray        # ln(C k_L^(α_0)), formed without the large logarithms (= ln u_0 − c(k_0), k_0 ≤ 1)
    R_left: np.ndarray      # time left at k_L: C k_L^(α_0) (β_0/α_0 + Ĵ(k_L))
    top_time: np.ndarray    # time spent above the cap (0 if k_0 ≤ cosh 40)
    tstar: np.ndarray


def _pass(law: LawFunctions, mu: np.ndarray, u0: np.ndarray, v0: np.ndarray) -> _Pass:
    rates = Rates(law, mu)
    y0 = np.log(v0) - np.log(mu) - np.log(u0)
    n = mu.size
    yL = np.minimum(y0, 0.0)
    kL = np.exp(yL)    # may be subnormal or 0: only the nodes of the left part use it
    left = _left(rates, kL)
    z0 = np.arccosh(np.exp(np.clip(y0, 0.0, 700.0)))
    z0 = np.where(y0 > 700.0, y0 + _LN2, z0)   # arccosh k = ln k + ln 2 + O(1/k²)
    P = len(_Z_EDGES) - 1
    c_edge, dH, dK2 = np.zeros((n, P)), np.zeros((n, P)), np.zeros((n, P))
    c = left.c.copy()
    for p in range(P):
        lo, hi = _Z_EDGES[p], _Z_EDGES[p + 1]
        idx = np.flatnonzero(z0 > lo)
        if idx.size == 0:
            break
        c_edge[idx, p] = c[idx]
        zb = np.minimum(z0[idx], hi)
        pan = _panel(rates.subset(idx), np.full(idx.size, lo), zb - lo, c[idx], known_at_a=True)
        c[idx] = pan.c_b
        dH[idx, p], dK2[idx, p] = pan.H, pan.K2
    H_cap = kL ** rates.a0 * (rates.b0 / rates.a0 + left.J) + dH.sum(axis=1)
    K2_cap = kL ** (1 + 2 * rates.a0) * left.K2 + dK2.sum(axis=1)
    capped = z0 > _Z_CAP
    lk_cap = np.where(capped, _ln_cosh(np.full(n, _Z_CAP)), y0)      # ln k at the top of the quadrature
    # above the cap: u = u_0 (k/k_0)^α_∞, dτ = −u β_∞ k d ln k (closed form)
    ln_rho = np.where(capped, lk_cap - y0, 0.0)                      # ln(K/k_0) ≤ 0
    lnu_cap = np.log(u0) + rates.a_inf * ln_rho
    top_time = np.where(capped, (v0 / mu) * rates.b_inf / (1 + rates.a_inf)
                        * -np.expm1((1 + rates.a_inf) * ln_rho), 0.0)
    lnC = lnu_cap - rates.a0 * lk_cap - c
    # C k_L^(α_0) in logs: for k_0 ≤ 1 the terms ∓α_0 ln k_0 of ln C and of ln k_L^(α_0) (each up
    # to ~400 for μ = 1, k_0 ~ 1e-300, and k_L itself subnormal below 1e-308) cancel exactly
    lnCL = lnu_cap - c + rates.a0 * (yL - lk_cap)
    R_left = np.exp(lnCL) * (rates.b0 / rates.a0 + left.J)
    tstar = top_time + R_left + np.exp(lnC) * dH.sum(axis=1)
    return _Pass(rates, y0, z0, kL, left, c_edge, dH, dK2, c, H_cap, K2_cap, lnC, yL, lnCL, R_left,
                 top_time, tstar)


class _ExactNodes(NamedTuple):
    """What the exact law's τ* needs that does not depend on the point: the rule, and at the nodes
    of the left part for k_L = 1 (k = x) and of every full z-panel (k = cosh z) the law's F, M,
    with tanh z and ln cosh z.  Arrays of float64 for the compiled loop."""

    x: np.ndarray        # (N,) nodes on [0, 1]
    w: np.ndarray        # (N,) weights
    St: np.ndarray       # (N, N) S transposed: St[j, i] = ∫_0^{x_i} ℓ_j
    B: np.ndarray        # (N, N) Legendre coefficients from node values
    lx: np.ndarray       # (2N,) the left nodes x/2, 1/2 + x/2
    ln_xb: np.ndarray    # (N,) ln(1/2 + x/2)
    lF: np.ndarray       # (2N,) F, M at k = lx
    lM: np.ndarray
    edges: np.ndarray    # (P + 1,) the z-panel edges
    zk: np.ndarray       # (P, N) k = cosh z at the nodes z = z_a + (z_b − z_a) x of each panel
    zth: np.ndarray      # tanh z
    zlk: np.ndarray      # ln cosh z
    zF: np.ndarray       # F, M at k
    zM: np.ndarray
    lk_cap: float        # ln cosh 40
    k_tiny: float        # the least k at which the law is evaluated


@lru_cache(maxsize=None)
def _exact_nodes(n: int, edges: tuple[float, ...]) -> _ExactNodes:
    r = quadrature_rule(n)
    lx = np.concatenate([r.x / 2, 0.5 + r.x / 2])
    lF, lM = _exact_pair(lx)
    e = np.asarray(edges)
    z = e[:-1, None] + (e[1:] - e[:-1])[:, None] * r.x        # the nodes of _panel for z_0 ≥ z_b
    zk = np.cosh(z)
    zF, zM = _exact_pair(zk.ravel())
    return _ExactNodes(r.x, r.w, np.ascontiguousarray(r.S.T), np.ascontiguousarray(r.B), lx,
                       np.log(0.5 + r.x / 2), lF, lM, e, zk, np.tanh(z), _ln_cosh(z),
                       zF.reshape(z.shape), zM.reshape(z.shape), float(_ln_cosh(np.array(edges[-1]))),
                       _K_TINY)


@lru_cache(maxsize=None)
def _loop() -> Callable:
    """The compiled loop (:mod:`._similarity_loop`), imported on first use with the generated law."""
    from ._similarity_loop import stop_time_loop

    return stop_time_loop


def _exact_stop_time(law: LawFunctions, mu: np.ndarray, u0: np.ndarray, v0: np.ndarray) -> np.ndarray:
    """τ* of :func:`_pass` under the exact law by the compiled loop (flat float64 arrays)."""
    rates = Rates(law, mu)
    t = _exact_nodes(_N, _Z_EDGES)
    out = np.empty(mu.size)
    _loop()(mu, u0, v0, rates.a0, rates.b0, rates.a_inf, rates.b_inf, *t, out)
    return out


def _compiled() -> bool:
    """The compiled loop is used: numba is the backend and imports (not the Python fallback)."""
    return BACKEND == "numba" and _loop().dispatcher is not _loop().py_func


def stop_time(law: LawFunctions, mu: np.ndarray, u0: np.ndarray, v0: np.ndarray) -> np.ndarray:
    """τ* for interior points (u_0, v_0 > 0), arrays of one shape (scaled: max(u_0, v_0) ∈ [1/2, 1)).

    τ* = C H(k_0) + (time above the cap), eq. (2.6) reduced as in the module docstring.  Under the
    exact law with numba this is the compiled loop of :mod:`._similarity_loop` (to ~1e−15 of the
    NumPy quadrature of :func:`_pass`, which every other law and the NumPy backend use).

    :func:`contensou_sym.numeric.sphere.stop_time` calls it, so the values are the same (for
    u_0 = v_0 = 1/2 under the exact law, half of 33.168379093446 …, against the mpmath reference):

    >>> from contensou_sym.numeric import sphere
    >>> tau = stop_time(law_functions("exact"), np.array([0.1, 0.5]), np.array([0.5, 0.5]), np.array([0.5, 0.75]))
    >>> print(np.array2string(tau, precision=12), np.array_equal(tau, sphere.stop_time([0.1, 0.5], 0.5, [0.5, 0.75])))
    [16.584189546723  3.905274978935] True
    >>> from contensou_sym import reference
    >>> bool(abs(tau[0] - reference.stop_time(0.1, 0.5, 0.5, dps=20)) < 1e-13 * tau[0])
    True
    >>> bool(abs(tau[1] - reference.stop_time(0.5, 0.5, 0.75, dps=20)) < 1e-13 * tau[1])
    True
    """
    shape = np.shape(mu)
    flat = [np.ravel(a).astype(np.float64) for a in (mu, u0, v0)]
    if law.pair is _exact_pair and _compiled():
        return _exact_stop_time(law, *flat).reshape(shape)
    return _pass(law, *flat).tstar.reshape(shape)


def quadrature_cost(law_cost: int) -> int:
    """Operations (:mod:`.cost`) per τ* in the worst case, k_0 > cosh 40 (every z-panel in use):
    the nodes times (the law, the rates α, β, one row of the integration matrix and of the
    product weights, and five transcendental functions: cosh, tanh, ln cosh, two exp).

    Affine in the law's cost, with slope the number of nodes, (2·16 + 1) + 12·(16 + 1) = 237:

    >>> quadrature_cost(1) - quadrature_cost(0)
    237
    >>> from contensou_sym.numeric.laws import exact_cost
    >>> quadrature_cost(exact_cost("force") + exact_cost("moment"))
    75129
    """
    from .cost import WEIGHTS, op_count

    nodes = (2 * _N + 1) + (len(_Z_EDGES) - 1) * (_N + 1)
    per_node = law_cost + op_count(orbit_rates) + 2 * 2 * _N + 5 * WEIGHTS["transcendental"]
    return nodes * per_node


# ------------------------------------------------------------------ the position at a time ----

class Solution(NamedTuple):
    """(u, v) at τ, the slip distance S(τ) = ∫_0^τ v dτ', and τ* (interior points).

    >>> Solution._fields
    ('u', 'v', 'S', 'tstar')
    """

    u: np.ndarray
    v: np.ndarray
    S: np.ndarray
    tstar: np.ndarray


def _newton(f: Callable, x: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, Any]:
    """Solve ln(V(x)/target) = 0 elementwise for V increasing on [lo, hi] (lo may be −inf).

    ``f(x, idx)`` → (ln(V/target), d ln V/dx, payload).  Newton with a bracket; bisection (or an
    expanding step towards −inf) whenever a step leaves it.  Converged when the residual is at
    rounding level, the step is below 2 ulp of x, or the bracket has closed; returns x and the
    payload of the last evaluation.
    """
    x, lo, hi = x.copy(), lo.copy(), hi.copy()
    pending = np.arange(x.size)
    payload = None
    for _ in range(_MAX_NEWTON):
        if pending.size == 0:
            break
        xp = x[pending]
        res, slope, pay = f(xp, pending)
        if payload is None:
            payload = {key: np.zeros(x.size) for key in pay}
        for key, val in pay.items():
            payload[key][pending] = val
        hi[pending] = np.where(res > 0, np.minimum(hi[pending], xp), hi[pending])
        lo[pending] = np.where(res < 0, np.maximum(lo[pending], xp), lo[pending])
        l, h = lo[pending], hi[pending]
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            new = xp - res / slope
        bad = ~np.isfinite(new) | (new >= h) | (new <= l)
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            # x ≥ 0 and V more than e times the target: a step in ln x.  Where V ∝ x^p near 0 (a
            # target far below the bracket's scale, e.g. τ = 1e-100 τ*) the step in x leaves the
            # bracket and bisection would need hundreds of halvings; in ln x it is Newton's step
            # for the power law (p = d ln V/d ln x, at least 1: where V is concave, e.g. nearly
            # saturated, x·target/V(x) stays above the root)
            lstep = xp * np.exp(np.clip(-res / np.maximum(slope * xp, 1.0), -700.0, 700.0))
        use_log = bad & (res > 1) & (l >= 0) & (xp > 0) & np.isfinite(lstep) & (lstep > l) & (lstep < h)
        new = np.where(use_log, lstep, new)
        bad = bad & ~use_log
        with np.errstate(invalid="ignore"):
            step_out = np.where(np.isfinite(h), h - 2 * np.maximum(1.0, h - xp), l + 2 * np.maximum(1.0, xp - l))
            new = np.where(bad, np.where(np.isfinite(l) & np.isfinite(h), 0.5 * (l + h), step_out), new)
        scale = np.maximum(np.abs(xp), 1e-300)
        done = (np.abs(res) <= 4e-16) | (np.abs(new - xp) <= 2e-16 * scale) | (h - l <= 4e-16 * scale)
        x[pending] = np.where(done, xp, new)
        pending = pending[~done]
    if pending.size:
        raise RuntimeError(f"trajectory: Newton did not converge for {pending.size} points")
    return x, payload


def _left_late(rt: Rates, lnCL, yL, target):
    """Left part, τ > τ*/2: ln R(y) = ln C + α_0 y + ln(β_0/α_0 + Ĵ(e^y)) = ln target, y = ln k
    (ln C + α_0 y as ln(C k_L^(α_0)) + α_0 (y − ln k_L))."""
    def f(y, j):
        r = rt.subset(j)
        lf = _left(r, np.maximum(np.exp(y), _K_TINY))
        h = r.b0 / r.a0 + lf.J
        res = (lnCL[j] + r.a0 * (y - yL[j]) - np.log(target[j])) + np.log(h)
        return res, lf.g / h, {"c": lf.c, "K2": np.exp((1 + 2 * rt.a0[j]) * (y - yL[j])) * lf.K2}
    return f


def _left_early(rt: Rates, CL, target, yL, E_left, left: _Left):
    """Left part, τ ≤ τ*/2, in x = −δ = ln(k_L/k) ≥ 0: the elapsed time E = E(k_L) + C (H(k_L) − H(k))
    = target.  For δ ≥ −ln 4 the piece [k, k_L] is integrated directly (:func:`_below_kL`), below
    that H(k_L) − H(k) = β_0 k_L^(α_0) (1 − e^(α_0 δ))/α_0 + k_L^(α_0) Ĵ(k_L) − k^(α_0) Ĵ(k) (no
    cancellation: H(k) ≤ H(k_L)/4^(α_0) … the Ĵ terms are O(k_L)).  Both over k_L^(α_0), times
    CL = C k_L^(α_0) (:class:`_Pass`)."""
    def f(x, j):
        delta = -x
        r = rt.subset(j)
        y = yL[j] + delta
        near = delta >= -2 * _LN2
        dH, c, g, K2 = (np.zeros(j.size) for _ in range(4))
        ka = np.exp(r.a0 * delta)                 # (k/k_L)^(α_0)
        if near.any():
            m = np.flatnonzero(near)
            pc = _below_kL(r.subset(m), yL[j[m]], delta[m], left.c[j[m]])
            dH[m], c[m], g[m], K2[m] = pc.H, pc.c_a, pc.g, pc.K2
        if (~near).any():
            m = np.flatnonzero(~near)
            rm = r.subset(m)
            lf = _left(rm, np.maximum(np.exp(y[m]), _K_TINY))
            dH[m] = rm.b0 * -np.expm1(rm.a0 * delta[m]) / rm.a0 + left.J[j[m]] - ka[m] * lf.J
            c[m], g[m] = lf.c, lf.g
            K2[m] = np.exp((1 + 2 * rm.a0) * delta[m]) * lf.K2      # over k_L^(1 + 2α_0)
        E = np.maximum(E_left[j] + CL[j] * dH, 1e-300)
        return np.log(E / target[j]), CL[j] * ka * g / E, {"c": c, "K2": K2}
    return f


def _panel_late(rt: Rates, za, ca, C, R_lower, target):
    """A z-panel, τ > τ*/2, in w = z − z_a: R = R(z_a) + C ∫_{z_a}^{z} = target (c known at z_a)."""
    def f(w, j):
        pan = _panel(rt.subset(j), za[j], w, ca[j], known_at_a=True, at_b=True)
        R = R_lower[j] + C[j] * pan.H
        return np.log(R / target[j]), C[j] * pan.g / R, {"c": pan.c_b, "lk": pan.lk}
    return f


def _panel_early(rt: Rates, zb, cb, C, E_upper, target):
    """A z-panel, τ ≤ τ*/2, in w = z_b − z: E = E(z_b) + C ∫_{z}^{z_b} = target (c known at z_b)."""
    def f(w, j):
        pan = _panel(rt.subset(j), zb[j] - w, w, cb[j], known_at_a=False, at_b=False)
        E = E_upper[j] + C[j] * pan.H
        return np.log(E / target[j]), C[j] * pan.g / E, {"c": pan.c_a, "lk": pan.lk}
    return f


def solve(law: LawFunctions, mu: np.ndarray, u0: np.ndarray, v0: np.ndarray, tau: np.ndarray) -> Solution:
    """(u, v, S) at τ for interior points: arrays of one shape.

    For τ ≤ τ*/2 the elapsed time E(k) = τ is solved, later the time left R(k) = τ* − τ, each from
    its own positive quadrature (never a difference of two large times).  The segment — the left
    part, a z-panel or the part above the cap — is found from the panel sums of the pass; inside
    it, Newton's method in ln k (left part) or z, or the closed form above the cap.

    At τ = 0.1 (against the mpmath reference) and after τ*, where S is the whole slip distance
    (a quarter of 0.682211924494 for the speeds halved: S scales like λ²):

    >>> sol = solve(law_functions("exact"), np.array([0.1, 0.1]), np.array([0.5, 0.5]),
    ...             np.array([0.5, 0.5]), np.array([0.1, 100.0]))
    >>> for name in sol._fields:
    ...     print(name, np.array2string(getattr(sol, name), precision=12))
    u [0.499885064099 0.            ]
    v [0.425814996451 0.            ]
    S [0.046290516375 0.170552981123]
    tstar [16.584189546723 16.584189546723]
    >>> from contensou_sym import reference
    >>> ur, vr = reference.trajectory(0.1, 0.5, 0.5, 0.1, dps=20)
    >>> bool(abs(sol.u[0] - ur) < 1e-14 and abs(sol.v[0] - vr) < 1e-14)
    True
    """
    shape = np.shape(mu)
    mu, u0, v0, tau = (np.ravel(a).astype(np.float64) for a in (mu, u0, v0, tau))
    ps = _pass(law, mu, u0, v0)
    n, P = mu.size, ps.dH.shape[1]
    rt = ps.rates
    C = np.exp(ps.lnC)
    late = tau > 0.5 * ps.tstar
    target = np.where(late, ps.tstar - tau, tau)
    active = (tau > 0) & (tau < ps.tstar)
    capped = ps.z0 > _Z_CAP
    on = ps.dH > 0                                            # active z-panels
    # segments 0 (left part), 1..P (z-panels), P + 1 (above the cap): time left at each lower
    # edge, elapsed time at each upper edge (inactive segments +inf: never chosen)
    R_left = ps.R_left
    cum = np.cumsum(ps.dH, axis=1)
    R_lower = np.concatenate([np.zeros((n, 1)), R_left[:, None] + C[:, None] * (cum - ps.dH),
                              (R_left + C * ps.dH.sum(axis=1))[:, None]], axis=1)
    above = ps.dH.sum(axis=1)[:, None] - cum                  # Σ of the panels above panel p
    E_upper = np.concatenate([(ps.top_time + C * ps.dH.sum(axis=1))[:, None],
                              ps.top_time[:, None] + C[:, None] * above, np.zeros((n, 1))], axis=1)
    valid = np.concatenate([np.ones((n, 1), bool), on, capped[:, None]], axis=1)
    R_lower = np.where(valid, R_lower, np.inf)
    E_upper = np.where(valid, E_upper, np.inf)
    cols = np.arange(P + 2)
    seg_late = np.max(np.where(R_lower < target[:, None], cols, 0), axis=1)
    seg_early = np.min(np.where(E_upper < target[:, None], cols, P + 1), axis=1)
    seg = np.where(late, seg_late, seg_early)

    lk = np.zeros(n)          # ln k at the solution
    cc = np.zeros(n)          # c(k) at the solution
    K2_above = np.zeros(n)    # ∫_k^{k_top} t^(2α_0) e^(2c) β dt over the z-panels
    K2_left = np.zeros(n)     # the part of it below k_L, over k_L^(1 + 2α_0)
    for phase in (True, False):
        # --- left part: y = ln k ∈ (−∞, ln k_L] (late), δ = y − ln k_L (early)
        idx = np.flatnonzero(active & (seg == 0) & (late == phase))
        if idx.size:
            r = rt.subset(idx)
            yL, tg, Ci = ps.yL[idx], target[idx], C[idx]
            if phase:
                f = _left_late(r, ps.lnCL[idx], yL, tg)
                y = yL + (np.log(tg) - ps.lnCL[idx] - np.log(r.b0 / r.a0)) / r.a0
                y, pay = _newton(f, np.minimum(y, yL), np.full(idx.size, -np.inf), yL)
                delta = y - yL
            else:
                CL = np.exp(ps.lnCL[idx])
                f = _left_early(r, CL, tg, yL, E_upper[idx, 0], _Left(*(a[idx] for a in ps.left)))
                rho = (tg - E_upper[idx, 0]) * r.a0 / (CL * r.b0)
                delta = np.log1p(-np.clip(rho, 0.0, 0.5)) / r.a0
                x, pay = _newton(f, np.maximum(-delta, 0.0), np.zeros(idx.size), np.full(idx.size, np.inf))
                delta = -x
                y = yL + delta
            lk[idx], cc[idx] = y, pay["c"]
            # ∫_k^{k_L} over k_L^(1 + 2α_0): directly near k_L, else as the difference (then ≥ 3/4
            # of the whole); the z-panels above k_L in K2_above
            K2_left[idx] = ps.left.K2[idx] - pay["K2"]
            K2_above[idx] = ps.dK2[idx].sum(axis=1)
            near = delta >= -2 * _LN2
            if near.any():
                j = np.flatnonzero(near)
                K2_left[idx[j]] = _below_kL(r.subset(j), yL[j], delta[j], ps.left.c[idx[j]]).K2
        # --- z-panel p: z ∈ [edge_p, min(edge_(p+1), z_0)], w = z − z_a (late) or z_b − z (early)
        for p in range(P):
            idx = np.flatnonzero(active & (seg == p + 1) & (late == phase))
            if idx.size == 0:
                continue
            r = rt.subset(idx)
            za = np.full(idx.size, _Z_EDGES[p])
            zb = np.minimum(ps.z0[idx], _Z_EDGES[p + 1])
            tg, Ci, dH = target[idx], C[idx], ps.dH[idx, p]
            nxt = p + 1 < P
            c_top = np.where(ps.z0[idx] > _Z_EDGES[p + 1], ps.c_edge[idx, p + 1] if nxt else ps.c0[idx],
                             ps.c0[idx])
            if phase:
                f = _panel_late(r, za, ps.c_edge[idx, p], Ci, R_lower[idx, p + 1], tg)
                lo_, hi_ = np.log(R_lower[idx, p + 1]), np.log(R_lower[idx, p + 1] + Ci * dH)
            else:
                f = _panel_early(r, zb, c_top, Ci, E_upper[idx, p + 1], tg)
                lo_ = np.log(np.maximum(E_upper[idx, p + 1], 1e-300))
                hi_ = np.log(E_upper[idx, p + 1] + Ci * dH)
            with np.errstate(invalid="ignore", divide="ignore"):
                frac = np.clip(np.nan_to_num((np.log(tg) - lo_) / (hi_ - lo_), nan=0.5), 0.01, 0.99)
            w, pay = _newton(f, (zb - za) * frac, np.zeros(idx.size), zb - za)
            lk[idx], cc[idx] = pay["lk"], pay["c"]
            if phase:   # S above the point: the rest of this panel, then the panels above
                upper = _panel(r, za + w, zb - (za + w), c_top, known_at_a=False, at_b=False).K2
            else:
                upper = _panel(r, zb - w, w, c_top, known_at_a=False, at_b=False).K2
            K2_above[idx] = upper + ps.dK2[idx, p + 1:].sum(axis=1)
    below = active & (seg <= P)
    with np.errstate(over="ignore", under="ignore"):
        lnu = ps.lnCL + rt.a0 * (lk - ps.yL) + cc     # = ln C + α_0 ln k + c, without large logs
        u = np.where(below, np.exp(lnu), 0.0)
        v = np.where(below, np.exp(np.log(mu) + lk + lnu), 0.0)
    # above the cap (k > cosh 40): u = u_0 ρ^α_∞, v = v_0 ρ^(1+α_∞), ρ = k/k_0, from the elapsed time
    ap1 = 1 + rt.a_inf
    top = active & (seg == P + 1)
    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        ln_rho = np.log1p(-np.minimum(tau * ap1 * mu / (v0 * rt.b_inf), 1.0)) / ap1
    u = np.where(top, u0 * np.exp(rt.a_inf * ln_rho), u)
    v = np.where(top, v0 * np.exp(ap1 * ln_rho), v)
    # slip distance: above the cap (v_0²/μ) β_∞ (1 − ρ^(2+2α_∞))/(2 + 2α_∞), below it μ C² ∫ t^(2α_0) e^(2c) β
    ln_rho_cap = np.where(capped, _ln_cosh(np.full(n, _Z_CAP)) - ps.y0, 0.0)
    S_top = (v0 * v0 / mu) * rt.b_inf / (2 * ap1) * -np.expm1(2 * ap1 * np.where(top, ln_rho, ln_rho_cap))
    S_top = np.where(capped, S_top, 0.0)
    # the left part as μ k_L (C k_L^(α_0))² K̂ (C² alone overflows for k_0 ≪ 1 when α_0 ln k_0 ≪ −354)
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        S_unit = mu * np.exp(2 * ps.lnCL + ps.yL)

        def panels(K2):
            return np.where(K2 > 0, mu * C * C * K2, 0.0)
        S_total = S_top + S_unit * ps.left.K2 + panels(ps.dK2.sum(axis=1))
        S = np.where(top, S_top, np.where(below, S_top + panels(K2_above) + S_unit * K2_left, 0.0))
    S = np.where(tau >= ps.tstar, S_total, S)
    start = tau <= 0
    u, v = np.where(start, u0, u), np.where(start, v0, v)
    return Solution(*(a.reshape(shape) for a in (u, v, S, ps.tstar)))
