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

"""

from __future__ import annotations

from typing import Any

import numpy as np

from . import _uniform_generated as _g
from ._kernels import evaluate

# Accuracy (measured against mpmath, docs/uniform_pressure.md): ≤ 3 ulp over [0, inf].

__all__ = ["elliptic_ke", "force", "moment", "moment_about_ic", "friction", "horner", "SMALL_K", "LARGE_K"]

SMALL_K, LARGE_K = _g.SMALL_K, _g.LARGE_K


def _dd_agm(bh: np.ndarray, bl: np.ndarray, m_h: np.ndarray, m_l: np.ndarray,
            steps: int = _g.AGM_STEPS_DD) -> tuple:
    """(K, Σ_j 2^(j−1) c_j²) in double-double from the AGM of 1 and b = sqrt(1 − m), c_0² = m.

    ``steps``: ``AGM_STEPS_DD`` converges to 2^−110 for 1 − m ≥ 2^−53, ``AGM_STEPS_DD_COMPLEMENT``
    for 1 − m ≥ the least parameter of the elliptic branches (:func:`uniform.agm_steps`).
    """
    ah, al = np.ones_like(bh), np.zeros_like(bh)
    th, tl = m_h / 2.0, m_l / 2.0  # 2^(−1) c_0²
    power = 0.5
    for _ in range(steps):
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
    if m_h.size == 0:
        return m_h, m_h, m_h, m_h
    Kh, Kl, _, _ = _dd_agm(*_g._np_dd_sqrt(mc_h, mc_l), m_h, m_l)
    steps = _g.AGM_STEPS_DD_COMPLEMENT if m_h.min() >= _g.M_MIN else _g.AGM_STEPS_DD
    Kch, Kcl, tch, tcl = _dd_agm(*_g._np_dd_sqrt(m_h, m_l), mc_h, mc_l, steps)
    qh, ql = _g._np_dd_div(_g.PI_DD[0] / 2.0, _g.PI_DD[1] / 2.0, Kch, Kcl)
    rh, rl = _g._np_dd_mul(Kh, Kl, tch, tcl)
    Eh, El = _g._np_dd_add(qh, ql, rh, rl)
    return Kh, Kl, Eh, El


def elliptic_ke(m: Any, mc: Any = None) -> tuple[np.ndarray, np.ndarray]:
    """(K(m), E(m)) for 0 ≤ m < 1 (parameter m = k², as SymPy's elliptic_k/elliptic_e).

    ``mc`` = 1 − m, if known more accurately than by subtraction.  In double-double, rounded once:
    for m ≤ 1/2, E = K(1 − Σ) (Σ ≤ 0.6: no cancellation); for m > 1/2 :func:`_dd_elliptic_ke`.
    """
    shape = np.shape(m)
    m = np.asarray(m, dtype=np.float64).reshape(-1)
    mc = 1.0 - m if mc is None else np.broadcast_to(np.asarray(mc, dtype=np.float64), shape).reshape(-1)
    K, E = np.empty_like(m), np.empty_like(m)
    zero = np.zeros_like(m)
    big = m > 0.5
    K[big], _, E[big], _ = _dd_elliptic_ke(m[big], zero[big], mc[big], zero[big])
    sm = ~big
    Kh, Kl, th, tl = _dd_agm(*_g._np_dd_sqrt(mc[sm], zero[sm]), m[sm], zero[sm])
    K[sm] = Kh
    E[sm] = _g._np_dd_mul(Kh, Kl, *_g._np_dd_add(np.ones_like(th), zero[sm], -th, -tl))[0]
    return K.reshape(shape), E.reshape(shape)


def horner(coeffs: tuple, z: np.ndarray) -> np.ndarray:
    """Σ_j coeffs[j] z^j by Horner's scheme."""
    out = np.zeros_like(z)
    for c in reversed(coeffs):
        out = out * z + c
    return out


def _laws(names: tuple[str, ...], k: np.ndarray) -> list[np.ndarray]:
    """The quantities ``names`` at the flat array k ≥ 0 (one E, K evaluation shared by all)."""
    outs = [np.empty_like(k) for _ in names]
    small, large = k <= SMALL_K, k >= LARGE_K
    mid = ~(small | large)
    ks, kl, km = k[small], k[large], k[mid]
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        n = np.where(np.isinf(kl), 0.0, 1.0 / (kl * kl))
    inner, outer, one = km < 1.0, km > 1.0, km == 1.0
    # inner: m = k² and 1 − m = (1 − k)(1 + k) (1 − k exact by Sterbenz) in double-double
    ki = km[inner]
    zero = np.zeros_like(ki)
    m_h, m_l = _g._np_two_prod(ki, ki)
    s_h, s_l = _g._np_dd_add(np.ones_like(ki), zero, ki, zero)
    mc_h, mc_l = _g._np_dd_mul(1.0 - ki, zero, s_h, s_l)
    ke_inner = _dd_elliptic_ke(m_h, m_l, mc_h, mc_l)
    # outer: m = 1/k², 1 − m = (k − 1)(k + 1)/k²
    ko = km[outer]
    zero = np.zeros_like(ko)
    ph, pl = _g._np_two_prod(ko, ko)
    m_h, m_l = _g._np_dd_div(np.ones_like(ko), zero, ph, pl)
    s_h, s_l = _g._np_dd_add(np.ones_like(ko), zero, ko, zero)
    w_h, w_l = _g._np_dd_mul(ko - 1.0, zero, s_h, s_l)
    mc_h, mc_l = _g._np_dd_div(w_h, w_l, ph, pl)
    ke_outer = _dd_elliptic_ke(m_h, m_l, mc_h, mc_l)
    for name, out in zip(names, outs):
        s = horner(getattr(_g, f"{name.upper()}_SMALL"), ks * ks)
        out[small] = s * ks if name == "force" else s
        with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
            s = horner(getattr(_g, f"{name.upper()}_LARGE"), n)
            out[large] = {"force": s, "moment": s / kl, "moment_about_ic": s * kl}[name]
        vals = np.empty_like(km)
        Kh, Kl, Eh, El = ke_inner
        vals[inner] = getattr(_g, f"{name}_inner_dd")(ki, Eh, El, Kh, Kl)
        Kh, Kl, Eh, El = ke_outer
        vals[outer] = getattr(_g, f"{name}_outer_dd")(ko, Eh, El, Kh, Kl)
        vals[one] = getattr(_g, f"{name.upper()}_AT_ONE")
        out[mid] = vals
    return outs


def _law(name: str, k: np.ndarray) -> np.ndarray:
    return _laws((name,), k)[0]


def _evaluate(name: str, k: Any, out: Any = None) -> np.ndarray | np.float64:
    return evaluate(k, lambda flat: _law(name, flat), out=out)[0]


def force(k: Any, *, out: np.ndarray | None = None) -> np.ndarray | np.float64:
    """F/(Nf) under uniform pressure; k ≥ 0 (inf: 1)."""
    return _evaluate("force", k, out)


def moment(k: Any, *, out: np.ndarray | None = None) -> np.ndarray | np.float64:
    """M/(Nfε) about the contact centre under uniform pressure; k ≥ 0 (inf: 0)."""
    return _evaluate("moment", k, out)


def moment_about_ic(k: Any, *, out: np.ndarray | None = None) -> np.ndarray | np.float64:
    """M_h/(Nfε) about the instantaneous centre under uniform pressure; k ≥ 0 (inf: inf)."""
    return _evaluate("moment_about_ic", k, out)


def friction(k: Any, *, out: tuple | None = None) -> tuple[np.ndarray | np.float64, np.ndarray | np.float64]:
    """(F, M) under uniform pressure (one evaluation of E and K for both)."""
    F, M = evaluate(k, lambda flat: _laws(("force", "moment"), flat), 2, out=out)
    return F, M

