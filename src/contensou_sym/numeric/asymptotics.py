"""Small-μ asymptotic slip time and trajectory of the sphere, float64 (NumPy only).

The formulas are derived in :mod:`contensou_sym.asymptotics`; the constants and the coefficient
c_3 are generated from that derivation into ``_asymptotics_generated.py`` (``contensou-sym
regenerate``; a test fails when it is stale).  With k_0 = v_0/(μu_0) and Z_0 = (15π/16) k_0:

    τ*_0 = 16u_0/(5μ) + 3πv_0/7                                   (error O(μ u_0 ln(1 + Z_0)))
    τ*_1 = τ*_0 + (24/35) μ u_0 ln(1 + Z_0)                       (error O(μ³ u_0 ln²(1 + Z_0)))
    τ*_2 = τ*_1 + μ³ u_0 c_3(Z_0),                                (error O(μ⁵ u_0 ln³(1 + Z_0)))
    c_3 = (6/245)[6Z/(1 + Z) + 4 ln(1 + Z) + 3 ln²(1 + Z) + 10 Li₂(−Z)].

The composite trajectory (order 0 or 1) is, with v as parameter and w = 1 − (v/v_0)^κ,

    u = u_0 (1 − w) Λ(v)^λ,    τ = (3π/7) v_0 (1 − (1 − w)^(1/κ)) + (16u_0/(5μ)) Λ(0)^λ w,
    κ = 5μ²/14,  λ = 3μ²/14 (0 at order 0),  Λ(v) = (1 + Z_0)/(1 + (15π/16) v/(μu_0)),

solved for w at each τ (τ is increasing and concave in w: Newton from the left converges
monotonically).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from ..base.args import choice, flag, integer, real
from ._asymptotics_generated import C1_LOG, C3_TAYLOR, ERROR_BOUND, KAPPA, LAMBDA, MU_MAX, PIVOT, SLIP, Z_SCALE
from ._asymptotics_generated import c3_closed as _c3_closed
from ._psi_generated import PSI_CHEBYSHEV, PSI_LOG, psi_small
from ._validate import as_float_array, broadcast, restore

__all__ = [
    "stop_time_asymptotic",
    "trajectory_asymptotic",
    "stop_time_error_bound",
    "AsymptoticLaw",
    "asymptotic_law",
    "dilog_neg",
    "psi",
    "ERROR_BOUND",
]


# The error bound |τ*_n − τ*|/τ* ≤ C_n μ^(2n+2) (1 + ln(1 + 1/μ²))^(n+1) for 0 < μ ≤ MU_MAX and
# all u_0, v_0 ≥ 0: C_n = ERROR_BOUND[n] from asymptotics.stop_time_error_constants (generated).


def _as_array(name: str, x, positive: bool = False) -> np.ndarray:
    return as_float_array(name, x, positive=positive, nonnegative=True, allow_inf=False)


def _inputs(mu, u0, v0) -> list[np.ndarray]:
    m = _as_array("mu", mu, positive=True)
    if np.any(m > 1):
        raise ValueError(f"mu = ε/R must be ≤ 1 (the contact radius cannot exceed the sphere's), got max {float(m.max())!r}")
    u, v = _as_array("u0", u0), _as_array("v0", v0)
    m, u, v = broadcast(mu=m, u0=u, v0=v)
    if np.any((u == 0) & (v == 0)):
        raise ValueError("u0 and v0 must not both be 0 (no motion: v = ω = 0)")
    return [m, u, v]


def dilog_neg(z) -> np.ndarray:
    """Li₂(−z) for z ≥ 0, float64 (a few ulps).

    z ≤ 1: Landen's identity Li₂(−z) = −Li₂(y) − ½ ln²(1 + z), y = z/(1 + z) ∈ [0, ½], and the
    power series Li₂(y) = Σ yⁿ/n² (55 terms: y⁵⁵/55² < 2⁻⁶⁰);  z > 1: the inversion
    Li₂(−z) = −π²/6 − ½ ln² z − Li₂(−1/z).

    >>> print(f"{float(dilog_neg(1.0)):.12g}", f"{-np.pi**2 / 12:.12g}")      # Li₂(−1) = −π²/12
    -0.822467033424 -0.822467033424
    """
    z = _as_array("z", z)
    big = z > 1
    x = np.where(big, 1 / np.where(big, z, 1), z)
    y = x / (1 + x)
    s = np.zeros_like(y)
    for n in range(55, 0, -1):  # Horner in y: Σ yⁿ/n²
        s = y * (s + 1.0 / (n * n))
    li = -s - 0.5 * np.log1p(x) ** 2
    lz = np.log(np.where(big, z, 1))
    return restore(np.where(big, -np.pi**2 / 6 - 0.5 * lz**2 - li, li), z)


def psi(k0) -> np.ndarray:
    """Ψ(k_0), the O(μu_0) term of the slip time under the exact law (1.3)/(1.5), float64.

    τ* = 16u_0/(5μ) + 3πv_0/7 + μu_0 Ψ(k_0) + O(μ³u_0 …), k_0 = v_0/(μu_0)
    (:func:`contensou_sym.asymptotics.exact_law_stop_time`).  Generated (``_psi_generated``):
    Ψ = (6/7)k_0² − (3π/7)k_0 + (8/7) ln(1 − k_0²/4) on k_0 ≤ 1, and for k_0 > 1
    Ψ = −(16/35) ln k_0 + G(w) with G a Chebyshev series in w = 1/(k_0 + sqrt(k_0² − 1)) ∈ (0, 1).
    ``k0`` ≥ 0 and finite.

    >>> print(f"{float(psi(2.0)):.10f}")
    -1.0933377239
    """
    k = _as_array("k0", k0)
    small = k <= 1
    out_small = psi_small(np.where(small, k, 0.0))
    kb = np.where(small, 2.0, k)
    w = 1 / (kb * (1 + np.sqrt(1 - (1 / kb) ** 2)))
    x = 2 * w - 1
    b1 = b2 = np.zeros_like(x)
    for c in PSI_CHEBYSHEV[:0:-1]:  # Clenshaw: Σ c_m T_m(x)
        b1, b2 = 2 * x * b1 - b2 + c, b1
    G = x * b1 - b2 + PSI_CHEBYSHEV[0]
    return restore(np.where(small, out_small, PSI_LOG * np.log(kb) + G), k)


def _c3(Z: np.ndarray) -> np.ndarray:
    """c_3(Z): the closed form, or its Taylor series for Z < 0.25 (the closed form cancels as Z²)."""
    small = Z < 0.25
    Zs = np.where(small, Z, 0.0)
    t = np.zeros_like(Zs)
    for cj in reversed(C3_TAYLOR):
        t = t * Zs + cj
    Zb = np.where(small, 1.0, Z)
    closed = _c3_closed(Zb, np.log1p(Zb), dilog_neg(Zb))
    return np.where(small, t, closed)


def stop_time_asymptotic(mu, u0, v0, order: int = 2, law: str = "pade") -> np.ndarray:
    """τ*_n(μ, u_0, v_0), the small-μ slip time of (2.6) to order n ∈ {0, 1, 2} (see module doc).

    ``law="pade"`` (the paper's (2.6), orders 0–2) or ``"exact"`` ((1.3)/(1.5), orders 0 and 1:
    τ*_1 = τ*_0 + μu_0 Ψ(k_0), :func:`psi`).  Order 0 is the same for both laws.

    Exact on both axes (u_0 = 0: 3πv_0/7; v_0 = 0: 16u_0/(5μ)) at every order.  The relative
    error is ≤ :func:`stop_time_error_bound` for μ ≤ 0.3 and all u_0, v_0 ≥ 0: O(μ^(2n+2)) at
    fixed k_0 = v_0/(μu_0), O(μ^(2n+2) ln^(n+1)(1/μ)) at fixed v_0/u_0 (the worst k_0 is ~1/μ²).
    Measured (v_0 = u_0): order 0/1/2 err 3.9e-2/5.1e-4/4.4e-7 at μ = 0.3, 1.2e-4/4.0e-9/5.7e-14
    at μ = 0.01; float64 reaches its floor (~1e-16) for μ ≲ 1e-3 at order 2.  Where it fails: only
    for μ not small — the expansion is uniform in k_0, including v_0 ≫ μu_0 and v_0 ≪ μu_0.

    >>> [f"{float(stop_time_asymptotic(0.1, 1.0, 1.0, order=n)):.10f}" for n in (0, 1, 2)]
    ['33.3463968515', '33.5806482228', '33.5801865821']
    >>> print(f"{float(stop_time_asymptotic(0.1, 1.0, 1.0, order=1, law='exact')):.6f}")   # exact law: 33.168379
    33.168020
    >>> stop_time_asymptotic(0.1, 0.0, 0.0)
    Traceback (most recent call last):
        ...
    ValueError: u0 and v0 must not both be 0 (no motion: v = ω = 0)
    """
    order = integer("order", order, allowed=(0, 1, 2))
    law = choice("law", law, ("pade", "exact"))
    if law == "exact" and order == 2:
        raise ValueError("order 2 is derived for the Padé law only (law='pade'); the exact law has orders 0 and 1")
    m, u, v = _inputs(mu, u0, v0)
    out = PIVOT * u / m + SLIP * v
    if order == 0:
        return restore(out, m)
    safe_u = np.where(u > 0, u, 1.0)
    if law == "exact":
        k0 = np.where(u > 0, v / (m * safe_u), 0.0)
        with np.errstate(over="ignore", divide="ignore"):
            term = np.where(u > 0, m * u * psi(np.where(np.isfinite(k0), k0, 1.0)), 0.0)
            # k0 overflowing: Ψ = A ln k0 + G(0) + O(1/k0²), G(0) the series at w = 0
            big = m * u * (PSI_LOG * (np.log(np.where(v > 0, v, 1.0)) - np.log(m * safe_u))
                           + sum(c * (-1) ** j for j, c in enumerate(PSI_CHEBYSHEV)))
        return restore(out + np.where(np.isfinite(k0), term, big), m)
    Z = np.where(u > 0, Z_SCALE * v / (m * safe_u), 0.0)
    # u ln(1 + Z) → 0 as u → 0 at fixed v: evaluate with u = 0 giving 0
    out = out + np.where(u > 0, C1_LOG * m * u * np.log1p(Z), 0.0)
    if order == 2:
        out = out + np.where(u > 0, m**3 * u * _c3(Z), 0.0)
    return restore(out, m)


def trajectory_asymptotic(mu, u0, v0, tau, order: int = 1, log_v: bool = False):
    """(u(τ), v(τ)) of the composite solution (order 0 or 1), float64; after its stop time, (0, 0).

    μ, u_0, v_0 are scalars; ``tau`` a scalar or an array (τ ≥ 0).  With ``log_v`` the second
    result is ln v (v itself underflows to 0 in the pivot stage, where ln v ~ −1/μ²); ln v = −inf
    after the stop.  Exact on both axes (u_0 = 0 or v_0 = 0).

    Measured against the exact solution (``benchmarks/bench_asymptotics.py``, v_0 = u_0):
    max_τ |u_c − u|/u_0 = O(μ²) at order 0 (1.2e-4 at μ = 0.01) and O(μ⁴) at order 1 (1.1e-8);
    max_τ |v_c − v|/v_0 ≈ O(μ^2.5) at both orders (~1e-6 at μ = 0.01); its own stop time has the
    error of ``stop_time_asymptotic`` of the same order.  Where it fails: μ not small (5 % in u at
    μ = 0.3, order 0); near the stop, where u → 0, the *relative* error of u grows like
    (error of τ*)/(τ* − τ); in the pivot stage v is only meaningful as ln v (relative error O(μ²)).

    >>> u, v = trajectory_asymptotic(0.1, 1.0, 1.0, [0.0, 10.0, 40.0])       # stops at τ ≈ 33.58
    >>> np.array2string(u, precision=6), np.array2string(v, precision=6)
    ('[1.       0.736922 0.      ]', '[1.00000e+00 9.72461e-39 0.00000e+00]')
    """
    order, log_v = integer("order", order, allowed=(0, 1)), flag("log_v", log_v)
    args = _inputs(mu, u0, v0)
    if any(a.ndim for a in args):
        raise ValueError("mu, u0 and v0 must be scalars (tau may be an array)")
    m, u, v = (float(a) for a in args)
    t0 = _as_array("tau", tau)
    t = np.atleast_1d(t0)
    u_out, second = _composite_at(m, u, v, t, order, log_v)
    return restore(u_out, t0), restore(second, t0)


def _composite_at(m: float, u: float, v: float, t: np.ndarray, order: int, log_v: bool):
    """The composite (u, v or ln v) at the times t (1-d array), for scalar μ, u_0, v_0."""
    kappa = KAPPA * m * m
    lam = LAMBDA * m * m if order == 1 else 0.0
    if u == 0:  # pure slip: u ≡ 0, v = v_0 − 7τ/(3π) (exact)
        vv = np.maximum(v - t / SLIP, 0.0)
        return np.zeros_like(t), (np.log(vv) if log_v else vv)
    if v == 0:  # pure pivoting: v ≡ 0, u = u_0 − 5μτ/16 (exact)
        uu = np.maximum(u - m * t / PIVOT, 0.0)
        return uu, (np.full_like(t, -np.inf) if log_v else np.zeros_like(t))
    Z0 = Z_SCALE * v / (m * u)
    A = SLIP * v
    B = PIVOT * u / m * np.exp(lam * np.log1p(Z0))
    stop = t >= A + B
    tt = np.where(stop, 0.0, t)
    # τ(w) = A (1 − (1 − w)^(1/κ)) + B w on [0, 1): root bracket [(τ − A)/B, τ/B]; start on the left
    w = np.clip((tt - A) / B, 0.0, 1.0)
    for _ in range(200):
        s = np.log1p(-w) / kappa  # ln(v/v_0)
        e = np.exp(s)
        f = A * (1 - e) + B * w - tt
        df = A * e / (kappa * (1 - w)) + B
        step = -f / df
        w_new = np.clip(w + step, w, 1.0)
        done = np.all(np.abs(w_new - w) <= 4e-16 * np.maximum(w_new, 1e-300))
        w = w_new
        if done:
            break
    else:
        raise RuntimeError("trajectory_asymptotic: Newton iteration did not converge")
    ln_ratio = np.log1p(-w) / kappa
    lnv = np.log(v) + ln_ratio
    vv = np.exp(lnv)
    Lam = (1 + Z0) / (1 + Z_SCALE * vv / (m * u))
    uu = u * (1 - w) * np.exp(lam * np.log(Lam))
    uu = np.where(stop, 0.0, uu)
    second = np.where(stop, -np.inf, lnv) if log_v else np.where(stop, 0.0, vv)
    return uu, second


def stop_time_error_bound(mu, order: int) -> np.ndarray:
    """Bound of |τ*_n − τ*|/τ* over all u_0, v_0 ≥ 0: C_n μ^(2n+2) (1 + ln(1 + 1/μ²))^(n+1), μ ≤ 0.3.

    >>> print(f"{float(stop_time_error_bound(0.1, 1)):.6g}")
    5.30958e-05
    """
    order = integer("order", order, allowed=tuple(ERROR_BOUND))
    m = _as_array("mu", mu, positive=True)
    if np.any(m > MU_MAX):
        raise ValueError(f"mu must be ≤ {MU_MAX} (the bound was measured there), got max {float(m.max())!r}")
    return restore(ERROR_BOUND[order] * m ** (2 * order + 2) * (1 + np.log1p(1 / (m * m))) ** (order + 1), m)


class AsymptoticLaw(NamedTuple):
    """The lowest order whose error bound meets the tolerance: order, bound, domain.

    >>> law = asymptotic_law(1e-6, 0.01)
    >>> law.order, f"{law.max_rel_error:.4g}"
    (1, '1.756e-08')
    >>> print(f"{float(law.stop_time(0.01, 1.0, 1.0)):.9f}")
    321.385405431
    """

    order: int
    max_rel_error: float
    domain: str

    def stop_time(self, mu, u0, v0) -> np.ndarray:
        return stop_time_asymptotic(mu, u0, v0, self.order)


def asymptotic_law(tol: float, mu_max: float) -> AsymptoticLaw | None:
    """Lowest order n with relative error ≤ tol for all μ ≤ mu_max and all u_0, v_0 ≥ 0; None if none.

    The bound is increasing in μ on (0, 0.3], so its value at mu_max bounds the whole domain.

    >>> asymptotic_law(1e-6, 0.01).order, asymptotic_law(1e-20, 0.3)
    (1, None)
    """
    tol = real("tol", tol, positive=True, finite=False)
    mu_max = real("mu_max", mu_max)
    if not (0 < mu_max <= MU_MAX):
        raise ValueError(f"mu_max must be in (0, {MU_MAX}], got {mu_max!r}")
    for n in sorted(ERROR_BOUND):
        b = float(stop_time_error_bound(mu_max, n))
        if b <= tol:
            return AsymptoticLaw(n, b, f"0 < mu <= {mu_max:g}, u0, v0 >= 0 (all k0 = v0/(mu u0))")
    return None
