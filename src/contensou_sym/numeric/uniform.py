"""The uniform-pressure law and the sliding–spinning disk in float64 (NumPy only).

F(k), M(k), M_h(k) of a flat circular contact under uniform pressure (``contact.force(pressure=
"uniform")`` …), evaluated from the generated ``_uniform_generated.py``:

* k ≤ 0.85: Taylor series of F/k, M, M_h in m = k² (the elliptic form of F cancels like 1/k² there);
* k ≥ 1.2: series of F, kM, M_h/k in n = 1/k² (the elliptic form of M cancels like k⁴);
* between: A(k)·E(m) + B(k)·K(m) with E, K by the arithmetic–geometric mean
  K = π/(2 AGM(1, sqrt(1 − m))), E = K·(1 − Σ_j 2^(j−1) c_j²), c_0² = m, c_{j+1} = (a_j − b_j)/2;
  k = 1 is the derived limit.

:func:`disk_terminal_ratio` is the zero of g(k) = κ²F − kM (the disk's fixed point,
:mod:`contensou_sym.uniform`), by bisection in x = k/(1 + k) followed by the Illinois method.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _uniform_generated as _g
from ._validate import as_float_array, restore

# Accuracy (measured against mpmath, docs/uniform_pressure.md): ≤ 5 ulp; the worst points are on
# 1 < k < 1.2, the AGM part of the k > 1 branch.

__all__ = ["elliptic_ke", "force", "moment", "moment_about_ic", "friction", "disk_terminal_ratio"]

_SMALL_K, _LARGE_K = 0.85, 1.2
_AGM_STEPS = 12  # b_0 = sqrt(1 − m) ≥ 2^−27 for float64 k ≠ 1: the AGM has converged after 12 steps


def _agm(m: np.ndarray, mc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(K(m), Σ_j 2^(j−1) c_j²) by the AGM of 1 and sqrt(mc), mc = 1 − m (both given accurately)."""
    a, b = np.ones_like(m), np.sqrt(mc)
    total = m / 2.0  # 2^(−1) c_0²
    power = 0.5
    for _ in range(_AGM_STEPS):
        c = (a - b) / 2.0
        a, b = (a + b) / 2.0, np.sqrt(a * b)
        power *= 2.0
        total = total + power * c * c
    return np.pi / (2.0 * a), total


def elliptic_ke(m: Any, mc: Any = None) -> tuple[np.ndarray, np.ndarray]:
    """(K(m), E(m)) for 0 ≤ m < 1 (parameter m = k², as SymPy's elliptic_k/elliptic_e).

    ``mc`` = 1 − m, if known more accurately than by subtraction.  K = π/(2 AGM(1, sqrt(mc))).
    For m ≤ 1/2, E = K(1 − Σ) (Σ ≤ 0.6: no cancellation); for m > 1/2, where 1 − Σ = E/K → 0,
    Legendre's relation E K' + E' K − K K' = π/2 with K' = K(mc), E' = K'(1 − Σ') gives
    E = π/(2K') + K Σ', a sum of positive terms.
    """
    m = np.asarray(m, dtype=np.float64)
    mc = 1.0 - m if mc is None else np.asarray(mc, dtype=np.float64)
    K, total = _agm(m, mc)
    E = K * (1.0 - total)
    big = m > 0.5
    if np.any(big):
        Kc, total_c = _agm(mc[big], m[big])
        E[big] = np.pi / (2.0 * Kc) + K[big] * total_c
    return K, E


def _poly(coeffs: tuple, z: np.ndarray) -> np.ndarray:
    out = np.zeros_like(z)
    for c in reversed(coeffs):
        out = out * z + c
    return out


def _law(name: str, k: np.ndarray) -> np.ndarray:
    out = np.empty_like(k)
    small, large = k <= _SMALL_K, k >= _LARGE_K
    mid = ~(small | large)
    ks = k[small]
    s = _poly(getattr(_g, f"{name.upper()}_SMALL"), ks * ks)
    out[small] = s * ks if name == "force" else s
    kl = k[large]
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        n = np.where(np.isinf(kl), 0.0, 1.0 / (kl * kl))
        s = _poly(getattr(_g, f"{name.upper()}_LARGE"), n)
        out[large] = {"force": s, "moment": s / kl, "moment_about_ic": s * kl}[name]
    km = k[mid]
    inner, outer, one = km < 1.0, km > 1.0, km == 1.0
    vals = np.empty_like(km)
    ki, ko = km[inner], km[outer]
    K, E = elliptic_ke(ki * ki, (1.0 - ki) * (1.0 + ki))
    vals[inner] = getattr(_g, f"{name}_inner")(ki, E, K)
    K, E = elliptic_ke(1.0 / (ko * ko), (ko - 1.0) * (ko + 1.0) / (ko * ko))
    vals[outer] = getattr(_g, f"{name}_outer")(km[outer], E, K)
    vals[one] = getattr(_g, f"{name.upper()}_AT_ONE")
    out[mid] = vals
    return out


def _evaluate(name: str, k: Any) -> np.ndarray | np.float64:
    kk = as_float_array("k", k, nonnegative=True)
    flat = np.ascontiguousarray(kk, dtype=np.float64).reshape(-1)
    return restore(_law(name, flat).reshape(kk.shape), kk)


def force(k: Any) -> np.ndarray | np.float64:
    """F/(Nf) under uniform pressure; k ≥ 0 (inf: 1)."""
    return _evaluate("force", k)


def moment(k: Any) -> np.ndarray | np.float64:
    """M/(Nfε) about the contact centre under uniform pressure; k ≥ 0 (inf: 0)."""
    return _evaluate("moment", k)


def moment_about_ic(k: Any) -> np.ndarray | np.float64:
    """M_h/(Nfε) about the instantaneous centre under uniform pressure; k ≥ 0 (inf: inf)."""
    return _evaluate("moment_about_ic", k)


def friction(k: Any) -> tuple[np.ndarray | np.float64, np.ndarray | np.float64]:
    """(F, M) under uniform pressure."""
    return force(k), moment(k)


def _minus_two_thirds(kappa2: float) -> float:
    """κ² − 2/3 to a few ulp of the result (3κ² by Dekker's exact product, then Sterbenz)."""
    p = 3.0 * kappa2
    split = 134217729.0 * kappa2  # Veltkamp: κ² = hi + lo, 26 + 27 bits
    hi = split - (split - kappa2)
    lo = kappa2 - hi
    err = (3.0 * hi - p) + 3.0 * lo  # 3κ² − p, exactly
    return ((p - 2.0) + err) / 3.0


def _disk_g(k: float, kappa2: float, d0: float, dinf: float) -> float:
    """A positive multiple of g(k) = κ²F(k) − kM(k), the disk's fixed-point function (zero at k*).

    Near the ends the leading terms are taken out exactly so that g keeps its relative accuracy
    when κ² is close to a threshold (k* → 0 or ∞): for k ≤ 0.85, g/k = (κ² − M(0)/F'(0)) +
    Σ_{j≥1}(κ² f_j − m_j) k^(2j); for k ≥ 1.2, g = (κ² − lim kM) + Σ_{j≥1}(κ² F_j − (kM)_j) k^(−2j)
    (F'(0) = F(∞) = 1 for this law, checked by the generator's coefficients).
    """
    if k <= _SMALL_K:
        z, fs, ms, d = k * k, _g.FORCE_SMALL, _g.MOMENT_SMALL, d0
    elif k >= _LARGE_K:
        z, fs, ms, d = 1.0 / (k * k), _g.FORCE_LARGE, _g.MOMENT_LARGE, dinf
    else:
        kk = np.array([k])
        return float(kappa2 * _law("force", kk)[0] - k * _law("moment", kk)[0])
    rest = tuple(kappa2 * f - m for f, m in zip(fs[1:], ms[1:]))
    return d + z * float(_poly(rest, np.array([z]))[0])


def disk_terminal_ratio(kappa2: Any, pressure: str = "uniform") -> float:
    """k* = v/(aω) at which a disk with I = κ²ma² stops sliding and spinning together (float64).

    0.0 if κ² ≥ M(0)/F'(0) (sliding stops first), inf if κ² ≤ lim kM/F(∞) (spinning stops first).
    Only ``pressure="uniform"`` is evaluated here.
    """
    if pressure != "uniform":
        raise ValueError(f"pressure must be 'uniform' (the numeric disk), got {pressure!r}")
    arr = as_float_array("kappa2", kappa2, positive=True)
    if arr.ndim != 0:
        raise ValueError(f"kappa2 must be a scalar, got an array of shape {arr.shape}")
    kap = float(arr)
    if not np.isfinite(kap):
        raise ValueError(f"kappa2 must be finite, got {kap!r}")
    if kap >= _g.KAPPA2_SLIDE_FIRST:
        return 0.0
    if kap <= _g.KAPPA2_SPIN_FIRST:
        return float("inf")

    if _g.FORCE_SMALL[0] != 1.0 or _g.FORCE_LARGE[0] != 1.0 or _g.MOMENT_LARGE[0] != 0.25:
        raise ArithmeticError("the generated series do not start with F'(0) = F(∞) = 1, lim kM = 1/4")
    d0, dinf = _minus_two_thirds(kap), kap - 0.25  # Sterbenz: exact for 1/8 ≤ κ² ≤ 1/2

    def g(x: float) -> float:
        return _disk_g(x, kap, d0, dinf)

    # bracket by bisection in ln k on [e^−40, e^40] (k* is a smooth function of κ², from 0 to ∞
    # on (1/4, 2/3)), to a relative width 2^−10; then Illinois in k itself (full resolution)
    lo, hi = -40.0, 40.0
    if not (g(np.exp(lo)) < 0.0 < g(np.exp(hi))):
        raise ArithmeticError("the disk's fixed-point function does not change sign on its bracket")
    while hi - lo > 1e-3:
        mid = 0.5 * (lo + hi)
        if g(np.exp(mid)) < 0.0:
            lo = mid
        else:
            hi = mid
    a, b = float(np.exp(lo)), float(np.exp(hi))
    ga, gb = g(a), g(b)
    if not (ga < 0.0 < gb):  # exp rounding at the ends: widen by one part in 10^12
        a, b = a * (1 - 1e-12), b * (1 + 1e-12)
        ga, gb = g(a), g(b)
    side = 0
    x = 0.5 * (a + b)
    for _ in range(200):  # Illinois (regula falsi with halving of the retained end)
        x = (a * gb - b * ga) / (gb - ga)
        if not a < x < b:
            x = 0.5 * (a + b)
        gx = g(x)
        if gx == 0.0:
            break
        if gx < 0.0:
            a, ga = x, gx
            if side == -1:
                gb /= 2.0
            side = -1
        else:
            b, gb = x, gx
            if side == 1:
                ga /= 2.0
            side = 1
        if b - a <= 4e-16 * b:
            break
    return float(x)
