"""₂F₁(1, e; 1 + s; −z) of the Padé-law slip time, in float64 (NumPy; numba compiles the loops).

The slip time under the fits (1.4)/(1.6) is τ* = u_0 T(q), q = v_0/u_0 (:mod:`contensou_sym.similarity`):

    T(q) = 16/(5μ) + (3π/7) q + (24/(5μ)) (1 − F),   F = ₂F₁(1, e; 1 + s; −z),  z = bq/a,

s = 5μ²/(14 − 5μ²) ∈ (0, 5/9] and e = μ²/(7 − μ²) ∈ (0, 1/6] for μ ∈ (0, 1], z ∈ [0, ∞).  Every
term of T is ≥ 0 and T ≥ 16/(5μ), so an absolute error δ in F is a relative error ≤ 1.5δ in τ*.

Two expansions cover z ∈ [0, ∞), each with ratio ≤ 0.53 per term:

* z ≤ z_s (x = z/(1 + z) ≤ 0.53): Pfaff's transformation ₂F₁(a, b; c; −z) = (1+z)^(−b) ₂F₁(b, c − a;
  c; x) with b = e, c − a = s gives

      F = (1 + z)^(−e) H(x),   H(x) = ₂F₁(e, s; 1 + s; x) = 1 + s Σ_{k≥1} r_k x^k/(s + k),

  r_k = (e)_k/k! (r_k/r_(k−1) = (k − 1 + e)/k).  All terms are positive.
* z > z_s (y = 1/(1 + z) < 0.47): the 1 − x connection formula of H (c − a − b = 1 − e is not an
  integer; ₂F₁(e, s; e; ·) = (1 − ·)^(−s) and Γ(1 + s)/Γ(s) = s, Γ(e − 1)/Γ(e) = 1/(e − 1)) gives

      F = G z^(−e) (1 + 1/z)^(s − e) − (s/(1 − e)) y S(y),   S(y) = ₂F₁(1, 1 + s − e; 2 − e; y)
        = Σ_{k≥0} c_k y^k,  c_k/c_(k−1) = (k + s − e)/(k + 1 − e),

  G = Γ(1 + s)Γ(1 − e)/Γ(1 + s − e).  The two terms are positive; their cancellation is mild
  (the subtracted one is ≤ s/(1 − e)·y·S(y) ≤ 0.4 of the first, measured in the tests).
* G without a Γ function: both expansions hold at z = 1 (x = y = 1/2), so
  G = 2^(−s) H(1/2) + 2^(e − s − 1) (s/(1 − e)) S(1/2), a sum of positive terms.

Truncation (proved): r_k and s/(s + k) decrease, so Σ_{k>N} s r_k x^k/(s + k) ≤
s r_(N+1) x^(N+1)/((s + N + 1)(1 − x)); c_k decreases (s < 1), so Σ_{k>N} c_k y^k ≤
c_(N+1) y^(N+1)/(1 − y).  :func:`terms` picks the least N with each tail (and the tails of G at
1/2, times the factor 2^(s−e) ≥ z^(−e)(1 + 1/z)^(s−e) they meet, TAIL/2 each) below
``TAIL`` = 2^(−55), using
the largest s and e of the batch (the tails increase with s and e; c_k decreases with e, so its
bound takes the least e).  At μ = 1 this is 46 terms below the split, 47 above and 43 + 52 for G.

Rounding: each series is a sum of positive terms whose k-th term carries ≤ (4k + 3) roundings;
the terms fall geometrically, so the measured error of F over μ ∈ (0, 1], z ∈ [0, 1e300] is a
few ulp (``tests/test_numeric_pade_hyp2f1.py``: against mpmath ``hyp2f1`` at 40 digits).

The same functions evaluate scalars (compiled, in the numba loops) and arrays (the NumPy path,
``CONTENSOU_SYM_NO_NUMBA=1``), so the two paths do the same arithmetic; they differ only where
NumPy's exp/log1p differ from libm's by an ulp.
"""

from __future__ import annotations

import math

import numpy as np

from ._kernels import BACKEND, jit

__all__ = ["slip_hyp2f1", "terms", "X_SPLIT", "TAIL"]

#: x = z/(1 + z) at the split between the two expansions
X_SPLIT = 0.53
LZ_SPLIT = math.log(X_SPLIT / (1 - X_SPLIT))   # ln z there
#: truncation error allowed in each series (absolute, on F)
TAIL = 2.0 ** -55


@jit
def _h_series(x, e, s, n):
    """H(x) = ₂F₁(e, s; 1 + s; x) = 1 + s Σ_{k=1}^{n} r_k x^k/(s + k), r_k = (e)_k/k!."""
    r = 0.0 * e + 1.0  # scalar or array like the arguments (one type for numba)
    xp = 0.0 * x + 1.0
    acc = 0.0 * (x + e)
    for k in range(1, n + 1):
        r = r * ((k - 1 + e) / k)
        xp = xp * x
        acc = acc + r * xp / (s + k)
    return 1.0 + s * acc


@jit
def _s_series(y, e, s, n):
    """S(y) = ₂F₁(1, 1 + s − e; 2 − e; y) = Σ_{k=0}^{n} c_k y^k, c_k/c_(k−1) = (k + s − e)/(k + 1 − e)."""
    c = 0.0 * e + 1.0  # scalar or array like the arguments (one type for numba)
    yp = 0.0 * y + 1.0
    acc = 0.0 * (y + e) + 1.0
    d = s - e
    for k in range(1, n + 1):
        c = c * ((k + d) / (k + 1 - e))
        yp = yp * y
        acc = acc + c * yp
    return acc


@jit
def connection(e, s, na, nb):
    """G = Γ(1 + s)Γ(1 − e)/Γ(1 + s − e) = 2^(−s) H(1/2) + 2^(e−s−1) (s/(1 − e)) S(1/2)."""
    return (np.exp(-s * math.log(2.0)) * _h_series(0.5, e, s, na)
            + np.exp((e - s - 1.0) * math.log(2.0)) * (s / (1.0 - e)) * _s_series(0.5, e, s, nb))


@jit
def f_small(lz, e, s, n):
    """F for z = e^lz ≤ z_s: (1 + z)^(−e) H(z/(1 + z))."""
    z = np.exp(lz)
    return np.exp(-e * np.log1p(z)) * _h_series(z / (1.0 + z), e, s, n)


@jit
def f_large(lz, e, s, g, n):
    """F for z = e^lz > z_s: G z^(−e) (1 + 1/z)^(s−e) − (s/(1 − e)) y S(y), y = 1/(1 + z)."""
    w = np.exp(-lz)
    y = w / (1.0 + w)
    return g * np.exp(-e * lz + (s - e) * np.log1p(w)) - (s / (1.0 - e)) * y * _s_series(y, e, s, n)


@jit
def _connection_loop(e, s, na, nb, out):  # pragma: no cover - compiled
    for i in range(e.size):
        out[i] = connection(e[i], s[i], na, nb)


@jit
def _f_loop(lz, e, s, g, na, nb, out):  # pragma: no cover - compiled
    for i in range(lz.size):
        if lz[i] <= LZ_SPLIT:
            out[i] = f_small(lz[i], e[i], s[i], na)
        else:
            out[i] = f_large(lz[i], e[i], s[i], g[i], nb)


def _h_terms(e: float, s: float, x: float, tail: float = TAIL) -> int:
    """Least N with s r_(N+1) x^(N+1)/((s + N + 1)(1 − x)) ≤ tail (at most 400)."""
    r, xp = 1.0, 1.0
    for n in range(1, 401):
        r *= (n - 1 + e) / n
        xp *= x
        if s * r * xp / ((s + n) * (1 - x)) <= tail:
            return n - 1
    return 400


def _s_terms(e_lo: float, e_hi: float, s: float, y: float, tail: float = TAIL) -> int:
    """Least N with (s/(1 − e_hi)) y c_(N+1) y^(N+1)/(1 − y) ≤ tail, c from (s, e_lo) (at most 400)."""
    c, yp = 1.0, 1.0
    pre = s / (1 - e_hi) * y / (1 - y)
    for n in range(1, 401):
        c *= (n + s - e_lo) / (n + 1 - e_lo)
        yp *= y
        if pre * c * yp <= tail:
            return n - 1
    return 400


def terms(e: np.ndarray, s: np.ndarray, lz: np.ndarray) -> dict[str, int]:
    """Numbers of terms for a batch: ``"small"``, ``"large"`` (either side of the split, for the
    largest x resp. y of the batch there) and ``"g_h"``, ``"g_s"`` (G at 1/2).  An error δG moves F
    by ≤ 2^(s−e) δG; the two series of G, weighted 2^(−s) and 2^(e−s−1) s/(1 − e), get TAIL/2 each
    after that factor: 2^(−e) (tail of H(1/2)) and 2^(−1) s/(1 − e) (tail of S(1/2)), which is the
    bound of :func:`_s_terms` at y = 1/2.

    >>> mu = 0.1
    >>> e, s = np.full(3, mu**2 / (7 - mu**2)), np.full(3, 5 * mu**2 / (14 - 5 * mu**2))
    >>> terms(e, s, np.log([0.5, 1.0, 100.0]))
    {'small': 28, 'large': 5, 'g_h': 29, 'g_s': 42}
    """
    if e.size == 0:
        return {"small": 0, "large": 0, "g_h": 0, "g_s": 0}
    e_hi, e_lo, s_hi = float(e.max()), float(e.min()), float(s.max())
    small = lz <= LZ_SPLIT
    out = {"small": 0, "large": 0, "g_h": 0, "g_s": 0}
    if small.any():
        zx = math.exp(min(float(lz[small].max()), LZ_SPLIT))
        out["small"] = _h_terms(e_hi, s_hi, zx / (1 + zx))
    if (~small).any():
        w = math.exp(-max(float(lz[~small].min()), LZ_SPLIT))
        out["large"] = _s_terms(e_lo, e_hi, s_hi, w / (1 + w))
        out["g_h"] = _h_terms(e_hi, s_hi, 0.5, TAIL / 2)
        out["g_s"] = _s_terms(e_lo, e_hi, s_hi, 0.5, TAIL / 2)
    return out


def slip_hyp2f1(e: np.ndarray, s: np.ndarray, lz: np.ndarray) -> np.ndarray:
    """F = ₂F₁(1, e; 1 + s; −z), z = exp(lz), elementwise over 1-D float64 arrays of one size
    (lz may be ±inf: F(0) = 1, F(∞) = 0).  0 ≤ e < s < 1 (the family's parameters).

    >>> mu = 0.1
    >>> e, s = np.full(3, mu**2 / (7 - mu**2)), np.full(3, 5 * mu**2 / (14 - 5 * mu**2))
    >>> F = slip_hyp2f1(e, s, np.log([0.5, 1.0, 100.0]))
    >>> [f"{x:.10f}" for x in F]                 # mpmath.hyp2f1(1, e, 1 + s, -z): 0.9994219743, …
    ['0.9994219743', '0.9990118381', '0.9934273676']
    >>> slip_hyp2f1(e[:2], s[:2], np.array([-np.inf, np.inf]))      # F(0) = 1, F(∞) = 0
    array([1., 0.])
    """
    e, s, lz = (np.ascontiguousarray(a, dtype=np.float64) for a in (e, s, lz))
    out = np.empty_like(lz)
    if lz.size == 0:
        return out
    n = terms(e, s, lz)
    small = lz <= LZ_SPLIT
    large = np.flatnonzero(~small)
    # G depends on μ only: once for a batch of one μ
    one_mu = large.size > 1 and e[large].min() == e[large].max() and s[large].min() == s[large].max()
    sub = large[:1] if one_mu else large
    if BACKEND == "numba":
        g = np.zeros_like(lz)
        if large.size:
            gl = np.empty(sub.size)
            _connection_loop(e[sub], s[sub], n["g_h"], n["g_s"], gl)
            g[large] = gl
        _f_loop(lz, e, s, g, n["small"], n["large"], out)
        return out
    i = np.flatnonzero(small)
    if i.size:
        out[i] = f_small(lz[i], e[i], s[i], n["small"])
    if large.size:
        g = connection(e[sub], s[sub], n["g_h"], n["g_s"])
        out[large] = f_large(lz[large], e[large], s[large], g, n["large"])
    return out
