"""The rolling sphere (float64, NumPy only): τ*, (u, v)(τ), slip distance, full motion, for any law.

Section 2 of Zhuravlev (1999), eq. (2.6) in the units of τ = (3πNf/(2m)) t.  Every function takes
``law=``: ``"exact"`` (the default: the law (1.3)/(1.5) itself), ``"pade"`` (the fits (1.4)/(1.6),
whose solution is in closed form, below) or a law object from :func:`contensou_sym.numeric.law`
(anything with ``force(k)`` and ``moment(k)``).  Under a law other than ``"pade"`` the motion comes
from the similarity reduction, u(k) and τ as quadratures in k = v/(μu)
(:mod:`contensou_sym.numeric.similarity`).

Under the Padé law the solution is that of :mod:`contensou_sym.similarity`: with ζ = bq/a, q = v/u
(so ζ is q in units of a/b),

    orbit      u = u_0 (ζ/ζ_0)^s ((1+ζ)/(1+ζ_0))^(n_b),   v = u q,
    time       dτ = h dlnζ,  h = u P(ζ)/(a(1 + ζ)),  P = (16μ + 15π(a/b)ζ)(8μ + 3π(a/b)ζ),

a = 8μ(14 − 5μ²), b = 15π(7 − μ²), s = 5μ²/(14 − 5μ²), n_b = −21μ²/((7 − μ²)(14 − 5μ²)).  Every
time is a quadrature ∫ ζ^σ (1+ζ)^(γ−1) P(ζ) dlnζ of positive terms, evaluated exactly in three
pieces: a convergent power series in ζ for ζ < 1/20 (the end of slip: q → 0 is the infinitely
long ln ζ → −∞ tail, summed in closed form), a series in 1/ζ for ζ > 20, and 2×16-point
Gauss–Legendre in ln ζ between (the integrand is analytic in |Im ln ζ| < π).  No ODE solver.
The whole time τ* is the closed form T(q) of :mod:`contensou_sym.similarity` instead, with its
₂F₁ evaluated by :mod:`.hypergeometric` (two series; trajectories use that τ* too).

The constants above are those derived by :func:`contensou_sym.similarity.orbit_constants`
(``tests/test_numeric_sphere.py`` compares them).

Public functions:

    stop_time(mu, u0, v0, law)             τ*, the end of slip (u = v = 0)
    trajectory(mu, u0, v0, tau, law)       (u, v) at τ; 0 after τ*
    slip_distance(mu, u0, v0, tau, law)    ∫_0^τ v dτ' (the slip path of the contact point)
    motion(mu, state0, tau, R=1, law)      ω_x, ω_y, ω_z, ẋ, ẏ, x, y at τ from any initial state
    orbit(mu, u0, v0, q)                   (u, v) on the Padé-law orbit where v/u = q (no time)
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from . import similarity as _sim
from ._sphere_generated import AXIS_PIVOT, AXIS_SLIP, PADE_F_DENOMINATOR, PADE_M_DENOMINATOR, STOP_TIME_PARTS, orbit_constants
from .hypergeometric import slip_hyp2f1
from ._validate import as_float_array, broadcast, restore

__all__ = ["stop_time", "trajectory", "orbit", "slip_distance", "motion", "Motion", "MU_MAX", "MU_MIN_QUADRATURE"]

#: Largest μ = ε/R accepted (physically ε ≪ R; the closed form needs μ² < 14/5).
MU_MAX = 1.0
#: Least μ the quadrature of a law accepts (the Padé closed form takes any μ > 0): the rates α of
#: the similarity reduction carry μ², which is subnormal below 2^-511 and loses its digits there
MU_MIN_QUADRATURE = 2.0**-500

_ZETA_SMALL = np.log(1 / 20)   # series in ζ below, in 1/ζ above ln 20
_ZETA_LARGE = np.log(20.0)
_N_SERIES = 16                 # (1/20)^16 ≈ 1.5e-21
_GL_X, _GL_W = np.polynomial.legendre.leggauss(16)
_GL_PANELS = 2
_MAX_NEWTON = 200


# ------------------------------------------------------------------ constants of the orbit ----

class _Orbit:
    """μ-dependent constants, as arrays broadcast to the batch."""

    def __init__(self, mu: np.ndarray) -> None:
        m2 = mu * mu
        self.mu = mu
        c = orbit_constants(mu)  # generated from similarity.orbit_constants()
        self.a, self.b, self.s = c["a"], c["b"], c["s"]
        self.n_b, self.n_q, self.e = c["n_b"], c["n_q"], c["e"]
        self.ln_ba = np.log(self.b / self.a)
        ab = self.a / self.b
        (m0, m1), (f0, f1) = PADE_M_DENOMINATOR, PADE_F_DENOMINATOR
        c1, c2 = m1 * ab, f1 * ab  # P = (16μ + c1 ζ)(8μ + c2 ζ): the denominators of (1.6), (1.4)
        self.P = (m0 * f0 * m2, m0 * mu * c2 + f0 * mu * c1, c1 * c2)
        self.lnP_parts = ((np.log(m0 * mu), np.log(c1)), (np.log(f0 * mu), np.log(c2)))

    def ln_P(self, lz: np.ndarray) -> np.ndarray:
        (l0, l1), (m0, m1) = self.lnP_parts
        return np.logaddexp(l0, l1 + lz) + np.logaddexp(m0, m1 + lz)


def _softplus(x: np.ndarray) -> np.ndarray:
    """ln(1 + e^x) without overflow."""
    return np.logaddexp(0.0, x)


def _binomial_series(power: np.ndarray, n: int) -> list[np.ndarray]:
    """Coefficients of (1 + w)^power = Σ β_k w^k, k < n."""
    out = [np.ones_like(power)]
    for k in range(1, n):
        out.append(out[-1] * (power - (k - 1)) / k)
    return out


def _series_coefficients(orb: _Orbit, gamma: np.ndarray, large: bool) -> list[np.ndarray]:
    """(1+ζ)^(γ−1) P(ζ) = Σ d_n ζ^n (small ζ), or ζ^(γ+1) Σ D_m ζ^(−m) (large ζ)."""
    beta = _binomial_series(gamma - 1, _N_SERIES)
    zero = np.zeros_like(gamma)
    p = orb.P
    out = []
    for n in range(_N_SERIES):
        if large:  # ζ^(γ−1+j−k) = ζ^(γ+1−m), m = 2 − j + k
            terms = [p[j] * beta[n - 2 + j] for j in range(3) if 0 <= n - 2 + j < _N_SERIES]
        else:
            terms = [p[j] * beta[n - j] for j in range(3) if n - j >= 0]
        out.append(sum(terms, zero))
    return out


def _power_piece(coef: list[np.ndarray], k0: np.ndarray, step: int, base, lz0: np.ndarray,
                 la: np.ndarray, lb: np.ndarray, length: np.ndarray) -> np.ndarray:
    """Σ_n coef_n ∫_{la}^{lb} e^(base(k_n) + p_n (l − lz0)) dl,  k_n = k0 + step·n,  p_n = k_n + c_u s.

    ``base(k)`` is the log of the integrand's factor at ζ_0 for the power ζ^p (see :class:`_Base`);
    each term is anchored at the end of [la, lb] where it is largest, so any length is exact.
    """
    total = np.zeros_like(lz0)
    for n, c in enumerate(coef):
        k = k0 + step * n
        sig = k + base.cs
        anchor = np.where(sig > 0, lb, la)  # the end where e^(σ l) is largest
        with np.errstate(over="ignore", invalid="ignore"):
            rel = np.where(anchor == lz0, 0.0, anchor - lz0)
            mag = np.exp(base(k) + sig * rel)
            frac = -np.expm1(-np.abs(sig) * length) / np.abs(sig)
            term = np.where(length > 0, c * mag * frac, 0.0)
        total = total + term
    return total


class _Base:
    """The integrand e^(c0) u(ζ)^(c_u) ζ^j (1+ζ)^(−1) P(ζ) dlnζ, u(ζ) = u_0 (ζ/ζ_0)^s ((1+ζ)/(1+ζ_0))^(n_b).

    Written as ζ^σ (1+ζ)^(γ−1) P with σ = c_u s + j, γ = c_u n_b, and the constant in logs,
    ``base(k)`` = ln of the coefficient of ζ^(k + c_u s) measured from ζ_0:
    c_u ln u_0 + k ln ζ_0 − γ ln(1+ζ_0) + c0, with c_u ln u_0 + k ln ζ_0 evaluated as
    (c_u − k) ln u_0 + k (ln(b/a) + ln v_0) so that no large logarithms cancel (for ζ_0 > 1 with
    k − γ in place of k and −γ ln(1 + 1/ζ_0) for the rest).
    """

    def __init__(self, orb: _Orbit, cu: int, j: int, c0: np.ndarray, lu0, lv0, lz0) -> None:
        self.cu, self.j = cu, j
        self.cs = cu * orb.s
        self.sigma = self.cs + j
        self.gamma = cu * orb.n_b
        self.lu0, self.lw0 = lu0, orb.ln_ba + lv0
        # ln(1+ζ_0)^(−γ): for ζ_0 > 1 its part −γ ln ζ_0 is merged with ζ_0^k (so ζ_0^(k−γ))
        self.big = lz0 > 0
        self.shift = np.where(self.big, self.gamma, 0.0)
        self.const = c0 - self.gamma * np.where(self.big, _softplus(-lz0), _softplus(lz0))

    def __call__(self, k):
        kk = k - self.shift
        return (self.cu - kk) * self.lu0 + kk * self.lw0 + self.const


def _clipped(length, la, lb, lo, hi):
    """Length of [la, lb] ∩ [lo, hi], given ``length`` = lb − la (exact, also where la is rounded).

    Clipped at la < lo, the length is the difference of the two ends min(lb, hi) − lo, one of them
    the constant lo: never ``length`` − (lo − la), which cancels the whole length (ln ζ_0 − ln ζ
    is ~4e8 in the pivot stage at small μ) down to the ln 400 of the middle piece.  Not clipped
    there, it is ``length`` − max(0, lb − hi) (= ``length`` unclipped)."""
    with np.errstate(invalid="ignore"):
        direct = np.minimum(lb, hi) - lo
        right = length - np.maximum(0.0, lb - hi)
    return np.where(la < lo, direct, right)


def _integral(orb: _Orbit, base: _Base, lz0: np.ndarray,
              la: np.ndarray, lb: np.ndarray, length: np.ndarray) -> np.ndarray:
    """∫_{la}^{lb} of the integrand of ``base`` in ln ζ (la may be −∞; ``length`` = lb − la exactly)."""
    total = np.zeros_like(lz0)
    # --- ζ < 1/20: Σ d_n ζ^(σ+n)/(σ+n)
    ln_ = _clipped(length, la, lb, -np.inf, _ZETA_SMALL)
    m = ln_ > 0
    if m.any():
        coef = _series_coefficients(orb, base.gamma, large=False)
        piece = _power_piece(coef, base.j, 1, base, lz0, la, np.minimum(lb, _ZETA_SMALL), np.where(m, ln_, 0.0))
        total = total + np.where(m, piece, 0.0)
    # --- ζ > 20: Σ D_m ζ^(σ+γ+1−m)/(σ+γ+1−m)
    ln_ = _clipped(length, la, lb, _ZETA_LARGE, np.inf)
    m = ln_ > 0
    if m.any():
        coef = _series_coefficients(orb, base.gamma, large=True)
        piece = _power_piece(coef, base.j + base.gamma + 1, -1, base, lz0, np.maximum(la, _ZETA_LARGE), lb,
                             np.where(m, ln_, 0.0))
        total = total + np.where(m, piece, 0.0)
    # --- between: Gauss–Legendre in ln ζ
    lo = np.maximum(la, _ZETA_SMALL)
    ln_ = _clipped(length, la, lb, _ZETA_SMALL, _ZETA_LARGE)
    m = ln_ > 0
    if m.any():
        ln_ = np.where(m, ln_, 0.0)
        lo = np.where(m, lo, 0.0)
        width = ln_ / _GL_PANELS
        acc = np.zeros_like(lz0)
        lead = base(base.j)  # coefficient of ζ^σ, measured from ζ_0
        for i in range(_GL_PANELS):
            centre = lo + (i + 0.5) * width
            for x, w in zip(_GL_X, _GL_W):
                lz = centre + 0.5 * width * x
                acc = acc + w * np.exp(lead + base.sigma * (lz - lz0) + (base.gamma - 1) * _softplus(lz)
                                       + orb.ln_P(lz))
        total = total + np.where(m, 0.5 * width * acc, 0.0)
    return total


def _log_h(orb: _Orbit, base: _Base, lz0: np.ndarray, lz: np.ndarray) -> np.ndarray:
    """ln of the integrand of ``base`` (per dlnζ) at ln ζ = lz."""
    return base(base.j) + base.sigma * (lz - lz0) + (base.gamma - 1) * _softplus(lz) + orb.ln_P(lz)


def closed_form_cost() -> int:
    """Operations (:mod:`.cost`, read off the code) per τ* of the Padé closed form, as
    :func:`stop_time` computes it: :func:`_stop_time`'s own work (the orbit constants, the
    scaled logarithms, τ* from F) and F = ₂F₁(1, e; 1 + s; −z) by
    :func:`.hypergeometric.slip_hyp2f1` on the dearer side of its split, with the term counts
    of :func:`.hypergeometric.terms` at their largest (μ = 1, z at the split); on the large side
    with the connection constant G per value (a batch of several μ)."""
    from . import hypergeometric as H
    from .cost import op_count
    from ._sphere_generated import orbit_constants

    c = orbit_constants(np.array([1.0, 1.0]))
    lz = np.array([H.LZ_SPLIT, np.nextafter(H.LZ_SPLIT, np.inf)])
    n = H.terms(c["e"], c["s"], lz)
    small = op_count(H.f_small, (("_h_series", n["small"]),))
    large = (op_count(H.f_large, (("_s_series", n["large"]),))
             + op_count(H.connection, (("_h_series", n["g_h"]), ("_s_series", n["g_s"]))))
    return op_count(_stop_time) + op_count(orbit_constants) + max(small, large)


# ------------------------------------------------------------------ input handling ------------

def _inputs(mu, u0, v0, *extra):
    mu_ = as_float_array("mu", mu, positive=True, allow_inf=False)
    if (mu_ > MU_MAX).any():
        raise ValueError(f"mu must be at most {MU_MAX} (μ = ε/R), got max {float(mu_.max())!r}")
    u0_ = as_float_array("u0", u0, nonnegative=True, allow_inf=False)
    v0_ = as_float_array("v0", v0, nonnegative=True, allow_inf=False)
    named = {"mu": mu_, "u0": u0_, "v0": v0_}
    for name, value in extra:
        named[name] = as_float_array(name, value, nonnegative=True, allow_inf=False)
    return broadcast(**named)


def _law(law, mu: np.ndarray) -> _sim.LawFunctions | None:
    """None for the Padé closed form, else the law's functions for the quadrature (which needs
    μ ≥ MU_MIN_QUADRATURE).

    >>> _law("exact", np.array([0.1, 1e-160]))
    Traceback (most recent call last):
        ...
    ValueError: mu must be at least 2**-500 (3.05e-151) for law='exact' (the quadrature's rates carry μ², subnormal below that), got min 1e-160; law='pade' (the closed form) takes it
    """
    if isinstance(law, str) and law == "pade":
        return None
    if np.size(mu) and float(np.min(mu)) < MU_MIN_QUADRATURE:
        raise ValueError(f"mu must be at least 2**-500 ({MU_MIN_QUADRATURE:.3g}) for law={law!r} (the quadrature's "
                         f"rates carry μ², subnormal below that), got min {float(np.min(mu))!r}; law='pade' "
                         "(the closed form) takes it")
    return _sim.law_functions(law)


def _axis_rates(lf: _sim.LawFunctions, mu: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(−du/dτ at v = 0, −dv/dτ at u = 0) of a law: α_0/β_0 and μ(1 + α_∞)/β_∞ (the k → 0 and
    k → ∞ ends of the reduction; 5μ M(0)/(3π) and 7 F(∞)/(3π))."""
    r = _sim.Rates(lf, np.ravel(mu))
    shape = np.shape(mu)
    return (r.a0 / r.b0).reshape(shape), (np.ravel(mu) * (1 + r.a_inf) / r.b_inf).reshape(shape)


def _on_subset(fn, nout: int, inside: np.ndarray, *arrays) -> list[np.ndarray]:
    """The ``nout`` results of fn(*arrays[inside]) scattered back (0 elsewhere)."""
    idx = np.flatnonzero(inside)
    outs = fn(*(np.ravel(a)[idx] for a in arrays)) if idx.size else [np.zeros(0)] * nout
    results = []
    for out in outs[:nout]:
        full = np.zeros(np.shape(inside))
        full.ravel()[idx] = out
        results.append(full)
    return results


def _scaled(u0: np.ndarray, v0: np.ndarray, tau: np.ndarray | None = None):
    """Exact power-of-two rescaling by the group (u, v, τ) → (λu, λv, λτ): max(u0, v0) ∈ [1/2, 1).

    Returns (E, u0/λ, v0/λ, τ/λ) with λ = 2^E; times scale back with ldexp(·, E), the slip
    distance with ldexp(·, 2E).  Removes the size of the initial speeds from all logarithms.
    The smaller speed underflows to 0 when it is below 2^(−1075) of the larger: such a point is
    treated as on the axis of the larger one (its τ* is the axis value to rounding), so callers
    test u0/λ > 0 and v0/λ > 0, not u0 and v0.
    """
    _, E = np.frexp(np.maximum(u0, v0))
    E = np.where(np.maximum(u0, v0) > 0, E, 0)
    out = [E, np.ldexp(u0, -E), np.ldexp(v0, -E)]
    if tau is not None:
        out.append(np.ldexp(tau, -E))
    return out


def _interior(mu, u0, v0):
    """Orbit constants, ln ζ_0 and the time integrand for u0 > 0, v0 > 0 (placeholders elsewhere)."""
    inside = (u0 > 0) & (v0 > 0)
    lu, lv = np.log(np.where(inside, u0, 1.0)), np.log(np.where(inside, v0, 1.0))
    orb = _Orbit(mu)
    lz0 = orb.ln_ba + lv - lu
    # dτ = u P/(a(1+ζ)) dlnζ
    time_base = _Base(orb, 1, 0, -np.log(orb.a), lu, lv, lz0)
    return inside, orb, lz0, time_base


def _stop_time(mu, u0, v0) -> np.ndarray:
    """τ* = (u_0/μ)(μT0 − μK (1 − F)) + T1 v_0, F = ₂F₁(1, e; 1 + s; −bq/a) by
    :func:`.hypergeometric.slip_hyp2f1` at ln z = ln b − ln a + ln v_0 − ln u_0 (finite for every
    pair of positive floats); F = 1 on v_0 = 0 (z = 0), 0 on u_0 = 0 (z = ∞).  Every term ≥ 0."""
    mu, u0, v0 = (np.ravel(a) for a in np.broadcast_arrays(mu, u0, v0))
    inside = (u0 > 0) & (v0 > 0)
    F = np.where(v0 > 0, 0.0, 1.0)
    idx = np.flatnonzero(inside)
    if idx.size:
        c = orbit_constants(mu[idx])
        # the logs of the speeds scaled by 2^(−E) (so that λ = 2^j maps τ* to λτ* exactly), of
        # the speeds themselves where the smaller one underflows in the scaling
        _, us, vs = _scaled(u0[idx], v0[idx])
        ok = (us > 0) & (vs > 0)
        lq = np.log(np.where(ok, vs, v0[idx])) - np.log(np.where(ok, us, u0[idx]))
        lz = np.log(c["b"]) - np.log(c["a"]) + lq
        F[idx] = slip_hyp2f1(c["e"], c["s"], lz)
    t0, t1, k = STOP_TIME_PARTS
    with np.errstate(over="ignore"):  # τ* > the largest float: inf
        return (u0 / mu) * (t0 - k * (1.0 - F)) + t1 * v0


def stop_time(mu, u0, v0, law="exact"):
    """Slip time τ* of the sphere: the τ at which u = Rω_z and v reach 0 together, eq. (2.6).

    Any law: τ* = C H(k_0) of the similarity reduction (:mod:`.similarity`), the time integral
    ∫ u β d ln k along the orbit (under the exact law compiled when numba is the backend).  Padé law: τ* = u_0 T(v_0/u_0) with
    T(q) = 16/(5μ) + (3π/7)q + (24/(5μ))(1 − ₂F₁(1, e; 1+s; −bq/a)) (:mod:`contensou_sym.similarity`).
    On the axes τ* = 3πv_0/(7F(∞)) (u_0 = 0) and 3πu_0/(5μM(0)) (v_0 = 0): 3πv_0/7 and
    16u_0/(5μ) for (1.3)/(1.5) and for the fits.

    Parameters: ``mu`` ∈ (0, 1], ``u0`` = R|ω_z(0)| ≥ 0, ``v0`` = slip speed ≥ 0, broadcast
    together; ``law`` as in the module docstring.  Returns float64 (scalar for scalar input).

    On the axes (3π/7 = 1.346396851538…, 16/(5·0.5) = 6.4), and off them against the mpmath
    reference (first principles: the model's F, M and a collocation solution of (2.6)):

    >>> print(f"{stop_time(0.5, 0.0, 1.0):.12f} {3 * np.pi / 7:.12f} {stop_time(0.5, 1.0, 0.0):.12f}")
    1.346396851538 1.346396851538 6.400000000000
    >>> from contensou_sym import reference
    >>> tau = stop_time(0.1, 1.0, 1.0)
    >>> print(f"{tau:.12f}", bool(abs(tau - reference.stop_time(0.1, 1.0, 1.0, dps=20)) < 1e-13 * tau))
    33.168379093446 True
    >>> tau = stop_time(0.1, 1.0, 1.0, law="pade")           # the fits (1.4)/(1.6): the closed form
    >>> print(f"{tau:.12f}", bool(abs(tau - reference.stop_time(0.1, 1.0, 1.0, law="pade", dps=20)) < 1e-13 * tau))
    33.580186828554 True

    τ* is homogeneous of degree 1 in (u_0, v_0), exactly for powers of two; a law from
    :func:`contensou_sym.numeric.law` gives τ* to about its own accuracy:

    >>> bool(stop_time(0.1, 2.0, 2.0) == 2 * stop_time(0.1, 1.0, 1.0))
    True
    >>> from contensou_sym.numeric import law
    >>> bool(abs(stop_time(0.1, 1.0, 1.0, law=law(1e-6)) / stop_time(0.1, 1.0, 1.0) - 1) < 1e-6)
    True
    >>> stop_time([0.1, 0.5, 1.0], 1.0, [0.0, 1.0, 2.0])    # broadcast; 32 = 16/(5·0.1)
    array([32.        ,  7.21561619,  4.93058112])
    >>> stop_time(2.0, 1.0, 1.0)
    Traceback (most recent call last):
        ...
    ValueError: mu must be at most 1.0 (μ = ε/R), got max 2.0
    """
    mu_, u0_, v0_ = _inputs(mu, u0, v0)
    lf = _law(law, mu_)
    E, us, vs = _scaled(u0_, v0_)
    if lf is None:
        shape = np.broadcast_shapes(np.shape(mu_), np.shape(u0_), np.shape(v0_))
        return restore(_stop_time(mu_, u0_, v0_).reshape(shape), mu_ + u0_ + v0_)
    inside = (us > 0) & (vs > 0)   # not the unscaled values: see _scaled
    (t,) = _on_subset(lambda m, a, b: (_sim.stop_time(lf, m, a, b),), 1, inside, mu_, us, vs)
    pivot, slip = _axis_rates(lf, mu_)
    axes = np.where(us == 0, v0_ / slip, u0_ / pivot)
    return restore(np.where(inside, np.ldexp(t, E), axes), mu_ + u0_ + v0_)


def _solve(mu, u0, v0, tau):
    """(u, v, Δ, inside, orb, lz0, τ*): Δ = ln(q/q_0) at time τ on the orbit (interior points).

    For τ ≤ τ*/2 the elapsed time E(Δ) = ∫_{ln ζ_0 + Δ}^{ln ζ_0} h = τ is solved; later, the
    remaining time W(Δ) = ∫_{−∞}^{ln ζ_0 + Δ} h = τ* − τ.  Both are positive quadratures, so Δ is
    as well conditioned as the problem; Newton's method in Δ with a bracket.
    """
    inside, orb, lz0, tb = _interior(mu, u0, v0)
    tstar = np.where(inside, _stop_time(mu, u0, v0).reshape(np.shape(lz0)), 1.0)  # as stop_time
    active = inside & (tau > 0) & (tau < tstar)
    early = tau <= 0.5 * tstar
    rem = tstar - tau
    target = np.log(np.where(active, np.where(early, tau, rem), 1.0))
    # first guesses: E ≈ h(ζ_0)(−Δ); W ≈ e^(base(0)) (ζ/ζ_0)^s P(0)/s, the ζ → 0 tail
    guess_early = -np.exp(target - _log_h(orb, tb, lz0, lz0))
    guess_late = np.minimum((target - tb(0) - np.log(orb.P[0] / orb.s)) / orb.s, 0.0)
    delta = np.where(early, np.maximum(guess_early, -1.0), guess_late)
    idx = np.flatnonzero(active)
    sub = [np.ravel(x)[idx] for x in (mu, tb.lu0, tb.lw0 - orb.ln_ba, lz0, early, target, delta)]
    mu_a, lu_a, lv_a, lz0_a, early_a, target_a, delta_a = sub
    lo_a, hi_a = np.full_like(delta_a, -np.inf), np.zeros_like(delta_a)
    pending = np.arange(idx.size)
    for _ in range(_MAX_NEWTON):
        if pending.size == 0:
            break
        o = _Orbit(mu_a[pending])
        z0, ea, d = lz0_a[pending], early_a[pending], delta_a[pending]
        b = _Base(o, 1, 0, -np.log(o.a), lu_a[pending], lv_a[pending], z0)
        lz = z0 + d
        with np.errstate(over="ignore", divide="ignore", invalid="ignore"):
            # early: E = ∫_{lz}^{lz0} h (length −Δ exactly); late: W = ∫_{−∞}^{lz} h
            E = _integral(o, b, z0, np.where(ea, lz, -np.inf), np.where(ea, z0, lz), np.where(ea, -d, np.inf))
            r = np.log(E) - target_a[pending]
            slope = np.exp(_log_h(o, b, z0, lz) - np.log(E)) * np.where(ea, -1.0, 1.0)
        rising = np.where(ea, -r, r)  # increasing in Δ
        hi = np.where(rising > 0, np.minimum(hi_a[pending], d), hi_a[pending])
        lo = np.where(rising < 0, np.maximum(lo_a[pending], d), lo_a[pending])
        new = d - r / slope
        bad = ~np.isfinite(new) | (new >= hi) | (new <= lo)
        new = np.where(bad, np.where(np.isfinite(lo), 0.5 * (lo + hi), hi - 2 * np.maximum(1.0, hi - d)), new)
        conv = ((np.abs(new - d) <= 4e-16 * np.maximum(1.0, np.abs(d))) | (r == 0)
                | (hi - lo <= 4e-16 * np.maximum(1.0, np.abs(hi))))
        delta_a[pending], lo_a[pending], hi_a[pending] = new, lo, hi
        pending = pending[~conv]
    if pending.size:
        raise RuntimeError(f"trajectory: Newton did not converge for {pending.size} points")
    delta = np.zeros(np.shape(lz0))
    delta.ravel()[idx] = delta_a
    # the orbit at Δ: ln((1+ζ)/(1+ζ_0)) = ln(1 − x_0 + x_0 e^Δ), x_0 = ζ_0/(1+ζ_0)
    sp0 = _softplus(lz0)
    with np.errstate(divide="ignore", invalid="ignore"):
        ratio_small = np.log1p(np.exp(lz0 - sp0) * np.expm1(delta))
        ratio_far = np.logaddexp(-sp0, lz0 - sp0 + delta)
    lnratio = np.where(delta > -1.0, ratio_small, ratio_far)
    with np.errstate(over="ignore", invalid="ignore"):
        u = np.where(active, u0 * np.exp(orb.s * delta + orb.n_b * lnratio), 0.0)
        v = np.where(active, v0 * np.exp(orb.n_q * delta + orb.n_b * lnratio), 0.0)
    start = inside & (tau == 0)
    u, v = np.where(start, u0, u), np.where(start, v0, v)
    delta = np.where(active, delta, np.where(start, 0.0, -np.inf))
    return u, v, delta, inside, orb, lz0, tstar


def orbit(mu, u0, v0, q):
    """(u, v) on the integral curve of (2.6) through (u0, v0) at the ratio v/u = q (0 < q ≤ v0/u0).

    The exact orbit u = u_0 (q/q_0)^s ((a + bq)/(a + bq_0))^(n_b), v = q u (:func:`similarity.orbit`).
    Requires u0 > 0 and v0 > 0 (on the axes the orbit is the axis itself); q = 0 gives (0, 0),
    the end of slip where every orbit ends.

    >>> u, v = orbit(0.1, 1.0, 1.0, [1.0, 0.5, 0.0])             # q = q_0: the start; q = 0: the end
    >>> print(np.array2string(u, precision=12), np.array2string(v, precision=12))
    [1.             0.998939493746 0.            ] [1.             0.499469746873 0.            ]

    The point of :func:`trajectory` (Padé law) at τ = 10 lies on the orbit:

    >>> u, v = trajectory(0.1, 1.0, 1.0, 10.0, law="pade")
    >>> uo, vo = orbit(0.1, 1.0, 1.0, v / u)
    >>> bool(np.isclose(uo, u, rtol=1e-14, atol=0) and np.isclose(vo, v, rtol=1e-14, atol=0))
    True
    >>> orbit(0.1, 0.0, 1.0, 0.5)
    Traceback (most recent call last):
        ...
    ValueError: u0 and v0 must be positive for orbit (the axes are invariant lines)
    """
    mu_, u0_, v0_, q_ = _inputs(mu, u0, v0, ("q", q))
    if ((u0_ == 0) | (v0_ == 0)).any():
        raise ValueError("u0 and v0 must be positive for orbit (the axes are invariant lines)")
    orb = _Orbit(mu_)
    ln_ratio = np.log(orb.a + orb.b * q_) - np.log(orb.a + orb.b * (v0_ / u0_))
    with np.errstate(divide="ignore"):  # q = 0: ln q = −inf, u = 0
        u = u0_ * np.exp(orb.s * (np.log(q_) - np.log(v0_ / u0_)) + orb.n_b * ln_ratio)
    like = mu_ + u0_ + v0_ + q_
    return restore(u, like), restore(q_ * u, like)


def _axes(mu, u0, v0, tau, pivot, slip):
    """(u, v) on the axes: u ≡ 0, v = v_0 − slip·τ; v ≡ 0, u = u_0 − pivot·τ (both clipped at 0);
    Padé and exact law: slip = 7/(3π), pivot = 5μ/16."""
    v_axis = np.maximum(v0 - slip * tau, 0.0)
    u_axis = np.maximum(u0 - pivot * tau, 0.0)
    return np.where(u0 == 0, 0.0, u_axis), np.where(u0 == 0, v_axis, 0.0)


def trajectory(mu, u0, v0, tau, law="exact"):
    """(u, v) at the times ``tau`` on the solution of (2.6) from (u0, v0); (0, 0) for τ ≥ τ*.

    u = Rω_z ≥ 0 and v the slip speed, both in the velocity unit of τ.  All arguments broadcast.
    Any law: the point of the orbit where the elapsed time (τ ≤ τ*/2) or the time left equals
    the target, by Newton's method on the quadratures of :mod:`.similarity`.  Padé law: the exact
    orbit of :func:`contensou_sym.similarity.orbit` and its time quadrature (:func:`_solve`).
    v decays like (τ* − τ)^(1/α_0), 1/α_0 ≈ 14/(5μ²), at the end and underflows to 0 long before
    τ*; u ≈ (5μM(0)/(3π))(τ* − τ).

    Pure sliding, v = v_0 − 7τ/(3π) (1 − 7/(6π) at τ = 1/2), then at rest:

    >>> u, v = trajectory(0.5, 0.0, 1.0, [0.0, 0.5, 10.0])
    >>> print(u, np.array2string(v, precision=12), f"{1 - 7 / (6 * np.pi):.12f}")
    [0. 0. 0.] [1.             0.628638466119 0.            ] 0.628638466119

    Off the axes, against the mpmath reference, under the exact law and under the fits:

    >>> from contensou_sym import reference
    >>> u, v = trajectory(0.1, 1.0, 1.0, 0.2)
    >>> ur, vr = reference.trajectory(0.1, 1.0, 1.0, 0.2, dps=20)
    >>> print(f"{u:.12f} {v:.12f}", bool(abs(u - ur) < 1e-14 and abs(v - vr) < 1e-14))
    0.999770128197 0.851629992902 True
    >>> u, v = trajectory(0.1, 1.0, 1.0, 0.2, law="pade")
    >>> ur, vr = reference.trajectory(0.1, 1.0, 1.0, 0.2, law="pade", dps=20)
    >>> print(f"{u:.12f} {v:.12f}", bool(abs(u - ur) < 1e-14 and abs(v - vr) < 1e-14))
    0.999779926486 0.863874689954 True
    >>> [float(x) for x in trajectory(0.1, 1.0, 1.0, 40.0)]      # after τ* ≈ 33.17
    [0.0, 0.0]
    """
    mu_, u0_, v0_, tau_ = _inputs(mu, u0, v0, ("tau", tau))
    u, v = _uv(mu_, u0_, v0_, tau_, _law(law, mu_))
    like = mu_ + u0_ + v0_ + tau_
    return restore(u, like), restore(v, like)


def _uv(mu, u0, v0, tau, lf=None):
    """(u, v) at τ for validated, broadcast arrays (interior and axes), with exact rescaling."""
    if lf is not None:
        _, u, v, _ = _slip_distance_scaled(mu, u0, v0, tau, lf)
        return u, v
    E, us, vs, ts = _scaled(u0, v0, tau)
    u, v, *_ = _solve(mu, us, vs, ts)
    ua, va = _axes(mu, np.where(us > 0, u0, 0.0), v0, tau, mu / AXIS_PIVOT, 1 / AXIS_SLIP)
    inside = (us > 0) & (vs > 0)
    return np.where(inside, np.ldexp(u, E), ua), np.where(inside, np.ldexp(v, E), va)


def _slip_distance(mu, u0, v0, tau):
    """∫_0^τ v dτ' and (u, v) for interior points (the total after τ*); unscaled."""
    u, v, delta, inside, orb, lz0, tstar = _solve(mu, u0, v0, tau)
    # v dτ = (u²/b) ζ P/(1+ζ) dlnζ
    lu, lv = np.log(np.where(inside, u0, 1.0)), np.log(np.where(inside, v0, 1.0))
    base = _Base(orb, 2, 1, -np.log(orb.b), lu, lv, lz0)
    fin = np.isfinite(delta)
    lz = np.where(fin, lz0 + np.where(fin, delta, 0.0), -np.inf)
    S = _integral(orb, base, lz0, lz, lz0, np.where(fin, -np.where(fin, delta, 0.0), np.inf))
    return np.where(inside & (tau > 0), S, 0.0), u, v, inside


def slip_distance(mu, u0, v0, tau, law="exact"):
    """∫_0^τ v dτ': the path length slid by the contact point up to τ (constant after τ*).

    Any law: S = μ C² ∫ t^(2α_0) e^(2c) β dt over the part of the orbit passed (:mod:`.similarity`).
    Padé law: v dτ = (u²/b) ζ P(ζ)/(1+ζ) dlnζ on the exact orbit.  On the slip axis u ≡ 0,
    v_0 τ − (ν/2)τ², ν = 7F(∞)/(3π).  Used by :func:`motion` for the position of the centre.

    Pure sliding: S(1/2) = 1/2 − (7/(6π))/4 and, in all, 3πv_0²/14:

    >>> S = slip_distance(0.5, 0.0, 1.0, [0.5, 100.0])
    >>> print(np.array2string(S, precision=12), f"{0.5 - 7 / (24 * np.pi):.12f} {3 * np.pi / 14:.12f}")
    [0.40715961653  0.673198425769] 0.407159616530 0.673198425769

    Under the fits, against the mpmath reference (S(1) and the whole slide), and under the exact law:

    >>> from contensou_sym import reference
    >>> S = slip_distance(0.1, 1.0, 1.0, [1.0, 100.0], law="pade")
    >>> ref = [reference.slip_distance(0.1, 1.0, 1.0, t, dps=20) for t in (1.0, 100.0)]
    >>> print(np.array2string(S, precision=12), max(abs(s - r) for s, r in zip(S, ref)) < 1e-14)
    [0.666696248195 0.787292911408] True
    >>> print(np.array2string(slip_distance(0.1, 1.0, 1.0, [1.0, 100.0]), precision=12))
    [0.629465435233 0.682211924494]
    """
    mu_, u0_, v0_, tau_ = _inputs(mu, u0, v0, ("tau", tau))
    S, *_ = _slip_distance_scaled(mu_, u0_, v0_, tau_, _law(law, mu_))
    return restore(S, mu_ + u0_ + v0_ + tau_)


def _slip_distance_scaled(mu, u0, v0, tau, lf=None):
    """(S, u, v, inside) at τ, with the exact rescaling of :func:`_scaled` (S scales like λ²);
    ``lf`` None for the Padé closed form."""
    E, us, vs, ts = _scaled(u0, v0, tau)
    inside = (us > 0) & (vs > 0)
    u0 = np.where(us > 0, u0, 0.0)   # on the slip axis when u0 underflows in the scaling
    if lf is None:
        S, u, v, _ = _slip_distance(mu, us, vs, ts)
        pivot, slip = mu / AXIS_PIVOT, 1 / AXIS_SLIP
    else:
        u, v, S = _on_subset(lambda *a: _sim.solve(lf, *a), 3, inside, mu, us, vs, ts)
        pivot, slip = _axis_rates(lf, mu)
    ua, va = _axes(mu, u0, v0, tau, pivot, slip)
    t_axis = np.minimum(tau, v0 / slip)
    S_axis = np.where(u0 == 0, v0 * t_axis - slip * t_axis**2 / 2, 0.0)
    return (np.where(inside, np.ldexp(S, 2 * E), S_axis), np.where(inside, np.ldexp(u, E), ua),
            np.where(inside, np.ldexp(v, E), va), inside)


class Motion(NamedTuple):
    """State of the sphere at the times τ (velocities are d/dτ; R the radius).

    >>> Motion._fields
    ('omega_x', 'omega_y', 'omega_z', 'xdot', 'ydot', 'x', 'y')
    >>> m = motion(0.1, [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0], 40.0)
    >>> print(f"{m.omega_z:.12f} {m.xdot:.12f} {m.x:.12f}")
    0.000000000000 0.714285714286 28.766346264141
    """

    omega_x: np.ndarray
    omega_y: np.ndarray
    omega_z: np.ndarray
    xdot: np.ndarray
    ydot: np.ndarray
    x: np.ndarray
    y: np.ndarray


def motion(mu, state0, tau, R: float = 1.0, law="exact") -> Motion:
    """Full motion of the sphere from ``state0`` = (ω_x, ω_y, ω_z, ẋ, ẏ, x, y) (last axis, length 7).

    Time is τ (dots are d/dτ, i.e. velocities in units where 3πNf/(2m) = 1).  With the slip
    v (cos α, sin α) = (ẋ − Rω_y, ẏ + Rω_x) (2.1)–(2.2), u = R|ω_z|, and (u, v)(τ) from
    :func:`trajectory`, the first integrals of (2.5) give (K_x = 2Rω_y + 5ẋ, K_y = 2Rω_x − 5ẏ):

        ẋ = (K_x + 2v cos α)/7,   Rω_y = (K_x − 5v cos α)/7,
        ẏ = (2v sin α − K_y)/7,   Rω_x = (K_y + 5v sin α)/7,   ω_z = sign(ω_z(0)) u/R,
        x = x_0 + (K_x τ + 2 cos α S)/7,   y = y_0 + (2 sin α S − K_y τ)/7,   S = ∫_0^τ v dτ'.

    After τ* the sphere rolls without slipping: ẋ = K_x/7, ẏ = −K_y/7, constant.  Any α and
    either sign of spin; ``tau`` broadcasts against ``state0[..., 0]``; ``law`` as in the module
    docstring.

    A sphere thrown along x without spin slides until τ* = 3π/7, then rolls at ẋ = Rω_y = 5/7;
    at τ = 10 it is at x = (5τ + 2·3π/14)/7:

    >>> m = motion(0.5, [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0], [0.0, 10.0])
    >>> print(np.array2string(m.xdot, precision=12), np.array2string(m.omega_y, precision=12), f"{5 / 7:.12f}")
    [1.             0.714285714286] [0.             0.714285714286] 0.714285714286
    >>> round(float(m.x[1]), 12), round((50 + 3 * np.pi / 7) / 7, 12)
    (7.33519955022, 7.33519955022)

    With spin ω_z(0) = 1 (u_0 = v_0 = 1, μ = 1/10): at τ = 40 > τ* the spin is gone, the sphere
    rolls at 5/7, and x = (5τ + 2S)/7 with S the whole slip distance:

    >>> m = motion(0.1, [0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 0.0], 40.0)
    >>> S = slip_distance(0.1, 1.0, 1.0, 40.0)
    >>> print(f"{m.omega_z:.12f} {m.xdot:.12f}", bool(np.isclose(m.x, (200 + 2 * S) / 7, rtol=1e-15)))
    0.000000000000 0.714285714286 True
    >>> motion(0.1, [0.0, 0.0, 1.0], 1.0)
    Traceback (most recent call last):
        ...
    ValueError: state0 must have shape (..., 7), got shape (3,)
    """
    st = as_float_array("state0", state0, allow_inf=False, last_dim=7)
    R_ = as_float_array("R", R, positive=True, allow_inf=False)
    if R_.ndim:
        raise ValueError(f"R must be a scalar (the sphere's radius), got shape {R_.shape}")
    R_ = float(R_)
    wx, wy, wz, xd, yd, x0, y0 = np.moveaxis(st, -1, 0)
    vx, vy = xd - R_ * wy, yd + R_ * wx
    v0 = np.hypot(vx, vy)
    with np.errstate(invalid="ignore", divide="ignore"):
        ca = np.where(v0 > 0, vx / v0, 1.0)
        sa = np.where(v0 > 0, vy / v0, 0.0)
    u0 = R_ * np.abs(wz)
    broadcast(mu=as_float_array("mu", mu, check_values=False), state0=wx,
              tau=as_float_array("tau", tau, check_values=False))  # shapes named as given
    mu_, u0_, v0_, tau_ = _inputs(mu, u0, v0, ("tau", tau))
    S, u, v, inside = _slip_distance_scaled(mu_, u0_, v0_, tau_, _law(law, mu_))
    Kx, Ky = 2 * R_ * wy + 5 * xd, 2 * R_ * wx - 5 * yd
    return Motion(
        omega_x=(Ky + 5 * v * sa) / (7 * R_),
        omega_y=(Kx - 5 * v * ca) / (7 * R_),
        omega_z=np.sign(wz) * u / R_,
        xdot=(Kx + 2 * v * ca) / 7,
        ydot=(2 * v * sa - Ky) / 7,
        x=x0 + (Kx * tau_ + 2 * ca * S) / 7,
        y=y0 + (2 * sa * S - Ky * tau_) / 7,
    )
