"""The uniform-pressure law and the sliding–spinning disk in float64 (NumPy only).

F(k), M(k), M_h(k) of a flat circular contact under uniform pressure (``contact.force(pressure=
"uniform")`` …), evaluated from the generated ``_uniform_generated.py``:

* k ≤ 0.85: Taylor series of F/k, M, M_h in m = k² (the elliptic form of F cancels like 1/k² there);
* k ≥ 1.2: series of F, kM, M_h/k in n = 1/k² (the elliptic form of M cancels like k⁴);
* between: A(k)·E(m) + B(k)·K(m) in double-double arithmetic, rounded once, with K and E by the
  arithmetic–geometric mean in double-double: K = π/(2 AGM(1, sqrt(1 − m))), and by Legendre's
  relation E = π/(2K') + K·Σ_j 2^(j−1) c_j'² (the AGM of the complementary parameter,
  c_0'² = 1 − m, c_{j+1} = (a_j − b_j)/2); m and 1 − m are formed in double-double from k;
  k = 1 is the derived limit.

:func:`disk_terminal_ratio` is the zero of g(k) = κ²F − kM (the disk's fixed point,
:mod:`contensou_sym.uniform`), by bisection in x = k/(1 + k) followed by the Illinois method.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _uniform_generated as _g
from ._validate import as_float_array, restore

# Accuracy (measured against mpmath, docs/uniform_pressure.md): ≤ 3 ulp over [0, inf].

__all__ = ["elliptic_ke", "force", "moment", "moment_about_ic", "friction", "disk_terminal_ratio"]

_SMALL_K, _LARGE_K = 0.85, 1.2


def _dd_agm(bh: np.ndarray, bl: np.ndarray, m_h: np.ndarray, m_l: np.ndarray) -> tuple:
    """(K, Σ_j 2^(j−1) c_j²) in double-double from the AGM of 1 and b = sqrt(1 − m), c_0² = m.

    ``AGM_STEPS_DD`` steps: converged to 2^−110 for 1 − m ≥ 2^−53 (:func:`uniform.agm_steps`).
    """
    ah, al = np.ones_like(bh), np.zeros_like(bh)
    th, tl = m_h / 2.0, m_l / 2.0  # 2^(−1) c_0²
    power = 0.5
    for _ in range(_g.AGM_STEPS_DD):
        ch, cl = _g._np_dd_add(ah, al, -bh, -bl)
        ch, cl = ch / 2.0, cl / 2.0
        sh, sl = _g._np_dd_add(ah, al, bh, bl)
        ph, pl = _g._np_dd_mul(ah, al, bh, bl)
        ah, al = sh / 2.0, sl / 2.0
        bh, bl = _g._np_dd_sqrt(ph, pl)
        power *= 2.0
        qh, ql = _g._np_dd_mul(ch, cl, ch, cl)
        th, tl = _g._np_dd_add(th, tl, power * qh, power * ql)
    Kh, Kl = _g._np_dd_div(_g.PI_DD[0] / 2.0, _g.PI_DD[1] / 2.0, ah, al)
    return Kh, Kl, th, tl


def _dd_elliptic_ke(m_h, m_l, mc_h, mc_l) -> tuple:
    """(K, E) of parameter m = m_h + m_l, 1/2 < m < 1, mc = 1 − m, all in double-double.

    K = π/(2 AGM(1, sqrt(mc))); E by Legendre's relation E K' + E' K − K K' = π/2 with
    K' = K(mc), E' = K'(1 − Σ'): E = π/(2K') + K Σ', a sum of positive terms.
    """
    Kh, Kl, _, _ = _dd_agm(*_g._np_dd_sqrt(mc_h, mc_l), m_h, m_l)
    Kch, Kcl, tch, tcl = _dd_agm(*_g._np_dd_sqrt(m_h, m_l), mc_h, mc_l)
    qh, ql = _g._np_dd_div(_g.PI_DD[0] / 2.0, _g.PI_DD[1] / 2.0, Kch, Kcl)
    rh, rl = _g._np_dd_mul(Kh, Kl, tch, tcl)
    Eh, El = _g._np_dd_add(qh, ql, rh, rl)
    return Kh, Kl, Eh, El


def elliptic_ke(m: Any, mc: Any = None) -> tuple[np.ndarray, np.ndarray]:
    """(K(m), E(m)) for 0 ≤ m < 1 (parameter m = k², as SymPy's elliptic_k/elliptic_e).

    ``mc`` = 1 − m, if known more accurately than by subtraction.  In double-double, rounded once:
    for m ≤ 1/2, E = K(1 − Σ) (Σ ≤ 0.6: no cancellation); for m > 1/2 :func:`_dd_elliptic_ke`.
    """
    m = np.atleast_1d(np.asarray(m, dtype=np.float64))
    mc = 1.0 - m if mc is None else np.atleast_1d(np.asarray(mc, dtype=np.float64))
    K, E = np.empty_like(m), np.empty_like(m)
    zero = np.zeros_like(m)
    big = m > 0.5
    K[big], _, E[big], _ = _dd_elliptic_ke(m[big], zero[big], mc[big], zero[big])
    sm = ~big
    Kh, Kl, th, tl = _dd_agm(*_g._np_dd_sqrt(mc[sm], zero[sm]), m[sm], zero[sm])
    K[sm] = Kh
    E[sm] = _g._np_dd_mul(Kh, Kl, *_g._np_dd_add(np.ones_like(th), zero[sm], -th, -tl))[0]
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
    # inner: m = k² and 1 − m = (1 − k)(1 + k) (1 − k exact by Sterbenz) in double-double
    ki = km[inner]
    zero = np.zeros_like(ki)
    m_h, m_l = _g._np_two_prod(ki, ki)
    s_h, s_l = _g._np_dd_add(np.ones_like(ki), zero, ki, zero)
    mc_h, mc_l = _g._np_dd_mul(1.0 - ki, zero, s_h, s_l)
    Kh, Kl, Eh, El = _dd_elliptic_ke(m_h, m_l, mc_h, mc_l)
    vals[inner] = getattr(_g, f"{name}_inner_dd")(ki, Eh, El, Kh, Kl)
    # outer: m = 1/k², 1 − m = (k − 1)(k + 1)/k²
    ko = km[outer]
    zero = np.zeros_like(ko)
    ph, pl = _g._np_two_prod(ko, ko)
    m_h, m_l = _g._np_dd_div(np.ones_like(ko), zero, ph, pl)
    s_h, s_l = _g._np_dd_add(np.ones_like(ko), zero, ko, zero)
    w_h, w_l = _g._np_dd_mul(ko - 1.0, zero, s_h, s_l)
    mc_h, mc_l = _g._np_dd_div(w_h, w_l, ph, pl)
    Kh, Kl, Eh, El = _dd_elliptic_ke(m_h, m_l, mc_h, mc_l)
    vals[outer] = getattr(_g, f"{name}_outer_dd")(ko, Eh, El, Kh, Kl)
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
