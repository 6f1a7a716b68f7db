"""The sliding–spinning disk (float64, NumPy only): its terminal ratio k* and its motion to the stop.

A rigid disk of radius a and radius of gyration κa lies on a plane, its whole face the contact,
under the pressure law ``"uniform"`` or ``"hertz"`` (:mod:`contensou_sym.uniform`).  With the rim
speed u = aω, the slip speed v and s = f g t (a speed):

    dv/ds = −F(k),     du/ds = −M(k)/κ²,     k = v/u.

Both rates are homogeneous of degree 0 in (u, v), so along the motion everything is a function of
k; with N = u + v, σ = ln(N_0/N) and y = ln k (:func:`contensou_sym.uniform.disk_orbit_rates`,
dx/dσ divided by x(1 − x), x = k/(1 + k)):

    dy/dσ = φ(k) = −(g(k)/k)(1 + k)/(κ²F + M),     ds/dσ = N_0 e^(−σ) H(k),   H = κ²/(κ²F + M),

g = κ²F − kM.  y runs monotonically to y* = ln k* (k* the zero of g, or 0, or ∞: the module notes
of :mod:`contensou_sym.uniform`), which it reaches only as σ → ∞: u and v vanish together at

    s* = N_0 ∫_0^∞ e^(−σ) H dσ.

**Quadrature** (no ODE solver).  σ(y) = ∫ dy/φ and s(y) = N_0 ∫ e^(−σ) H dy/φ on panels in y with
16-point Gauss–Legendre nodes; σ at the nodes from the panel's cumulative integration matrix
(:func:`contensou_sym.numeric.similarity.quadrature_rule`).  The panels are graded geometrically (ratio 1/2)
toward y = 0 (k = 1, where the law has a logarithmic singularity of a higher derivative) from both
sides and toward an interior y*, where 1/φ ≈ 1/(φ'(y*)(y − y*)); each panel is cut so that σ grows
by at most 2 on it (e^(−σ) is then a tame factor).  Toward k* = 0 or ∞ the orbit is a straight
line in y at the end (φ → const), so the panels march on until e^(−σ) < 2^−64.

Beyond |y| = 575 (k* ∈ {0, ∞}) F and M are at their limits to O(e^−575) and the rest is the
tail N_0 e^(−σ_e) H(k_e).

**Tail** at an interior y*: the panels stop at |y − y*| = 2^−17; beyond, φ ≈ λ(y − y*) with
λ = φ(y_e)/(y_e − y*) and H ≈ H* + H'(y − y*), so the remaining time is

    N_0 e^(−σ_e) (H* + (H(y_e) − H*)/(1 − λ))  + O(|y_e − y*|²),

and on it N falls linearly to 0 while y − y* = (y_e − y*)(N/N_e)^(−λ).

**Trajectory.**  At a time s the panel holding it is found in the cumulative times and the point
inside by bisection on the Legendre interpolant of the panel's time density; then
N = N_0 e^(−σ), u = N/(1 + k), v = Nk/(1 + k).
"""

from __future__ import annotations

from typing import Any, NamedTuple

import numpy as np

from ..base.args import real
from ..base.args import pressure as pressure_name
from . import _uniform_generated as _g
from ._validate import as_float_array
from .friction import friction
from .similarity import quadrature_rule
from .uniform import LARGE_K, SMALL_K, horner

__all__ = ["disk_terminal_ratio", "disk_motion", "DiskMotion"]

_N = 16                  # Gauss–Legendre nodes per panel
_D_END = 2.0**-17        # distance in y = ln k at which the tail takes over (interior k*)
_H_ONE = 2.0**-10        # panels touching k = 1 (y = 0) are at most this long
_SIGMA_STEP = 2.0        # σ grows by at most this on a panel
_SIGMA_END = 45.0        # k* ∈ {0, ∞}: march until σ > this (e^−45 < 2^−64) …
_Y_CAP = 575.0           # … or |ln k| > this: F, M are at their limits to O(e^−575) (the tail)
_MAX_PANELS = 20000


# ------------------------------------------------------------------ the law and g --------------

def _minus_two_thirds(kappa2: float) -> float:
    """κ² − 2/3 to a few ulp of the result (3κ² by Dekker's exact product, then Sterbenz)."""
    p = 3.0 * kappa2
    split = 134217729.0 * kappa2  # Veltkamp: κ² = hi + lo, 26 + 27 bits
    hi = split - (split - kappa2)
    lo = kappa2 - hi
    err = (3.0 * hi - p) + 3.0 * lo  # 3κ² − p, exactly
    return ((p - 2.0) + err) / 3.0


class _Law:
    """F, M and the scaled g of one pressure law at one κ² (arrays of k > 0, inf allowed)."""

    def __init__(self, pressure: str, kappa2: float) -> None:
        self.pressure, self.kappa2 = pressure, kappa2
        self.limits = _g.DISK_UNIFORM if pressure == "uniform" else _g.DISK_HERTZ
        if pressure == "uniform":
            if _g.FORCE_SMALL[0] != 1.0 or _g.FORCE_LARGE[0] != 1.0 or _g.MOMENT_LARGE[0] != 0.25:
                raise ArithmeticError("the generated series do not start with F'(0) = F(∞) = 1, lim kM = 1/4")
            # the leading terms of g/k at 0 and of g at ∞, exact or nearly (Sterbenz for 1/8 ≤ κ² ≤ 1/2)
            self.d0, self.dinf = _minus_two_thirds(kappa2), kappa2 - 0.25
            self.rest_small = tuple(kappa2 * f - m for f, m in zip(_g.FORCE_SMALL[1:], _g.MOMENT_SMALL[1:]))
            self.rest_large = tuple(kappa2 * f - m for f, m in zip(_g.FORCE_LARGE[1:], _g.MOMENT_LARGE[1:]))

    def fm(self, k: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        F, M = friction(k, pressure=self.pressure)
        return np.asarray(F), np.asarray(M)

    def g_scaled(self, k: np.ndarray, F: np.ndarray, M: np.ndarray) -> np.ndarray:
        """g/k for k ≤ 1 and g for k > 1, g = κ²F − kM (for the uniform law with its leading
        terms taken out exactly near 0 and ∞, so that it keeps its relative accuracy near the
        thresholds of κ²)."""
        kap = self.kappa2
        with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
            out = np.where(k <= 1.0, kap * F / k - M, kap * F - np.where(np.isinf(k), self.limits["kM_inf"], k * M))
        if self.pressure == "uniform":
            small, large = k <= SMALL_K, k >= LARGE_K
            z = k[small] ** 2
            out[small] = self.d0 + z * horner(self.rest_small, z)
            with np.errstate(divide="ignore", over="ignore"):
                z = np.where(np.isinf(k[large]), 0.0, 1.0 / (k[large] * k[large]))
            out[large] = self.dinf + z * horner(self.rest_large, z)
        return out

    def rates(self, k: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(φ = dy/dσ, H = ds/dσ per N) at k (module notes)."""
        F, M = self.fm(k)
        G = self.g_scaled(k, F, M)
        den = self.kappa2 * F + M
        with np.errstate(divide="ignore", over="ignore"):
            factor = np.where(k <= 1.0, 1.0 + k, 1.0 + 1.0 / k)
        return -G * factor / den, self.kappa2 / den


def _validated_kappa2(kappa2: Any) -> float:
    arr = as_float_array("kappa2", kappa2, positive=True)
    if arr.ndim != 0:
        raise ValueError(f"kappa2 must be a scalar, got an array of shape {arr.shape}")
    kap = float(arr)
    if not np.isfinite(kap):
        raise ValueError(f"kappa2 must be finite, got {kap!r}")
    return kap


def disk_terminal_ratio(kappa2: Any, pressure: str = "uniform") -> float:
    """k* = v/(aω) at which a disk with I = κ²ma² stops sliding and spinning together (float64).

    0.0 if κ² ≥ M(0)/F'(0) (the slip dies faster on the way to the common stop), inf if
    κ² ≤ lim kM/F(∞); in between the zero of g = κ²F − kM, by bisection in ln k and the Illinois
    method in k.  ``pressure``: "uniform" (thresholds 1/4, 2/3) or "hertz" (1/5, 1/2).

    >>> print(f"{disk_terminal_ratio(0.5):.12f}", f"{disk_terminal_ratio(0.3, 'hertz'):.12f}")   # Hertz: √6/3
    0.653001789206 0.816496580928
    >>> disk_terminal_ratio(1.0), disk_terminal_ratio(0.2)       # κ² ≥ 2/3: slip dies first; κ² ≤ 1/4: spin
    (0.0, inf)
    >>> disk_terminal_ratio(0.5, "flat")
    Traceback (most recent call last):
        ...
    ValueError: pressure must be one of 'hertz', 'uniform', got 'flat'
    """
    pressure = pressure_name(pressure)
    kap = _validated_kappa2(kappa2)
    law = _Law(pressure, kap)
    if kap >= law.limits["kappa2_slide_first"]:
        return 0.0
    if kap <= law.limits["kappa2_spin_first"]:
        return float("inf")
    return _root(law)


def _root(law: _Law) -> float:
    def g(x: float) -> float:
        kk = np.array([x])
        F, M = law.fm(kk)
        return float(law.g_scaled(kk, F, M)[0])

    # bracket by bisection in ln k on [e^−40, e^40] (k* is a smooth function of κ², from 0 to ∞
    # between the thresholds), to a relative width 2^−10; then Illinois in k itself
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


# ------------------------------------------------------------------ the orbit's panels ---------

class _Panels(NamedTuple):
    y_start: np.ndarray      # panel start in y (the motion goes from y_start to y_start + length)
    length: np.ndarray       # signed length in y
    sigma: np.ndarray        # σ at the panel starts, and at the end of the last (len + 1)
    time: np.ndarray         # s/N_0 at the panel starts, and at the end of the last (len + 1)
    a_coef: np.ndarray       # Legendre coefficients (on [0, 1]) of dσ/dξ per panel
    b_coef: np.ndarray       # … of ds/dξ per N_0
    tail: float              # time left after the last panel, per N_0
    lam: float               # λ of the tail (0 if k* ∈ {0, ∞})
    y_star: float            # ln k* (±inf at the ends)
    y_end: float             # y at the end of the last panel (y0 if there is none)


def _panel(law: _Law, y0: float, length: float, sigma0: float) -> tuple:
    r = quadrature_rule(_N)
    y = y0 + length * r.x
    phi, H = law.rates(np.exp(y))
    a = length / phi                        # dσ/dξ > 0
    sig = sigma0 + r.S @ a
    b = np.exp(-sig) * H * a                # ds/dξ per N_0
    return float(r.w @ a), float(r.w @ b), r.B @ a, r.B @ b, float(phi[-1])


def _orbit(law: _Law, y0: float, y_star: float) -> _Panels:
    """The panels from y0 to y* (module notes)."""
    direction = 1.0 if y_star > y0 else -1.0
    starts, lengths, sigmas, times, acs, bcs = [], [], [0.0], [0.0], [], []
    y = y0
    interior = np.isfinite(y_star)
    phi_y = float(law.rates(np.exp(np.array([y0])))[0][0])
    while len(starts) < _MAX_PANELS:
        if interior and abs(y_star - y) <= _D_END:
            break
        if not interior and (sigmas[-1] > _SIGMA_END or abs(y) > _Y_CAP):
            break
        if phi_y == 0.0:  # the fixed point reached in float64 (at a threshold of κ²)
            break
        one_ahead = -y * direction > 0
        to_one = abs(y) if one_ahead else np.inf
        behind = np.inf if one_ahead else max(abs(y), _H_ONE)  # doubling away from k = 1
        to_star = abs(y_star - y) if interior else np.inf
        # geometric toward k = 1 until a panel of _H_ONE ends on it; toward y* to _D_END
        near_one = to_one if to_one <= _H_ONE else to_one / 2.0
        step = min(behind, near_one, to_star / 2.0, 8.0, _SIGMA_STEP * abs(phi_y))
        while True:
            dsig, dt, ac, bc, phi_last = _panel(law, y, direction * step, sigmas[-1])
            if dsig <= _SIGMA_STEP or step < 1e-300:
                break
            step /= 2.0
        starts.append(y)
        lengths.append(direction * step)
        sigmas.append(sigmas[-1] + dsig)
        times.append(times[-1] + dt)
        acs.append(ac)
        bcs.append(bc)
        y = 0.0 if step == to_one else y + direction * step
        phi_y = float(law.rates(np.exp(np.array([y])))[0][0]) if y == 0.0 else phi_last
    else:
        raise ArithmeticError("the disk's orbit needs more panels than allowed")
    sig_e = sigmas[-1]
    phi_e, H_e = law.rates(np.exp(np.array([y])))
    lam = 0.0
    if interior and y != y_star:
        lam = float(phi_e[0]) / (y - y_star)
        _, H_star = law.rates(np.exp(np.array([y_star])))
        Hs = float(H_star[0])
        tail = np.exp(-sig_e) * (Hs + (float(H_e[0]) - Hs) / (1.0 - lam))
    else:
        tail = np.exp(-sig_e) * float(H_e[0])
    return _Panels(np.array(starts), np.array(lengths), np.array(sigmas), np.array(times),
                   np.array(acs).reshape(-1, _N), np.array(bcs).reshape(-1, _N), float(tail), lam,
                   y_star, y)


def _legint_at(coef: np.ndarray, xi: np.ndarray) -> np.ndarray:
    """∫_0^ξ Σ_n c_n P̃_n, P̃_n(ξ) = P_n(2ξ − 1), for rows of coefficients and ξ of the same rows."""
    leg = np.polynomial.legendre
    out = np.empty_like(xi)
    for i in range(coef.shape[0]):
        out[i] = leg.legval(2 * xi[i] - 1, leg.legint(coef[i], lbnd=-1)) / 2
    return out


# ------------------------------------------------------------------ the motion ----------------

class DiskMotion(NamedTuple):
    """The disk's motion: its stop time, terminal ratio and (v, ω) at the requested times.

    >>> m = disk_motion(0.5, 1.0, 1.0, [0.0, 0.5, 2.0])          # a uniform disk, v0 = aω0
    >>> print(f"{m.stop_time:.12f}", f"{m.terminal_ratio:.12f}")
    1.340298282117 0.653001789206
    >>> np.array2string(m.v, precision=8), np.array2string(m.omega, precision=8)
    ('[1.         0.59321799 0.        ]', '[1.         0.68348245 0.        ]')
    """

    stop_time: float
    terminal_ratio: float
    t: np.ndarray
    v: np.ndarray
    omega: np.ndarray


def disk_motion(kappa2: Any, v0: Any, omega0: Any, t: Any = (), *, radius: Any = 1.0, fg: Any = 1.0,
                pressure: str = "uniform") -> DiskMotion:
    """The sliding–spinning disk from (v0, ω0) to its stop: v(t), ω(t), the stop time, k*.

    dv/dt = −f g F(k), dω/dt = −f g M(k)/(κ² a), k = v/(aω) (``radius`` = a, ``fg`` = f·g, the
    friction coefficient times gravity); v0 ≥ 0, ω0 ≥ 0 (a spin of either sign: pass |ω0|), not
    both 0; ``t`` ≥ 0 any shape (v = ω = 0 from the stop on).  On the axes the motion is uniform
    deceleration: ω0 = 0 gives t* = v0/(f g F(∞)), v0 = 0 gives t* = κ² a ω0/(f g M(0)).
    Elsewhere the quadrature of the module notes; the terminal ratio is :func:`disk_terminal_ratio`.

    >>> disk_motion(0.5, 1.0, 0.0).stop_time, disk_motion(0.5, 0.0, 1.0).stop_time    # v0/F(∞), κ²aω0/M(0)
    (1.0, 0.75)
    >>> disk_motion(0.5, 0.0, 0.0)
    Traceback (most recent call last):
        ...
    ValueError: v0 and omega0 must not both be 0 (the disk is at rest)
    """
    pressure = pressure_name(pressure)
    kap = _validated_kappa2(kappa2)
    v0_ = real("v0", v0, nonnegative=True)
    w0_ = real("omega0", omega0, nonnegative=True)
    a_ = real("radius", radius, positive=True)
    fg_ = real("fg", fg, positive=True)
    if v0_ == 0.0 and w0_ == 0.0:
        raise ValueError("v0 and omega0 must not both be 0 (the disk is at rest)")
    tt = as_float_array("t", t, nonnegative=True, allow_inf=True)
    law = _Law(pressure, kap)
    kstar = disk_terminal_ratio(kap, pressure)
    u0 = a_ * w0_
    N0 = u0 + v0_
    s_t = tt * fg_ / N0                                 # times in units of N_0/(f g)
    if u0 == 0.0 or v0_ == 0.0:                          # the axes: k stays ∞ or 0
        rate = law.limits["F_inf"] if u0 == 0.0 else law.limits["M0"] / kap   # d(v or u)/ds
        stop = N0 / rate
        left = np.maximum(1.0 - s_t * rate, 0.0) * N0
        v = left if u0 == 0.0 else np.zeros_like(left)
        u = left if v0_ == 0.0 else np.zeros_like(left)
        return DiskMotion(stop / fg_, float("inf") if u0 == 0.0 else 0.0, tt, v, u / a_)
    y0 = float(np.log(v0_) - np.log(u0))
    y_star = float(np.log(kstar)) if 0.0 < kstar < np.inf else (-np.inf if kstar == 0.0 else np.inf)
    pn = _orbit(law, y0, y_star)
    s_panels = float(pn.time[-1])
    stop_unit = s_panels + pn.tail
    v, u = _state(pn, s_t, stop_unit)
    return DiskMotion(stop_unit * N0 / fg_, kstar, tt, v * N0, u * N0 / a_)


def _state(pn: _Panels, s: np.ndarray, stop: float) -> tuple[np.ndarray, np.ndarray]:
    """(v, u) per N_0 at the unit times s."""
    flat = s.reshape(-1)
    v, u = np.zeros_like(flat), np.zeros_like(flat)
    s_end = float(pn.time[-1])
    inside = flat < s_end
    if inside.any():
        st = flat[inside]
        j = np.clip(np.searchsorted(pn.time, st, side="right") - 1, 0, len(pn.length) - 1)
        target = st - pn.time[j]
        lo, hi = np.zeros_like(st), np.ones_like(st)
        bc = pn.b_coef[j]
        for _ in range(60):  # bisection on the (increasing) interpolant of the elapsed time
            mid = 0.5 * (lo + hi)
            below = _legint_at(bc, mid) < target
            lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
        xi = 0.5 * (lo + hi)
        sig = pn.sigma[j] + _legint_at(pn.a_coef[j], xi)
        y = pn.y_start[j] + pn.length[j] * xi
        N = np.exp(-sig)
        k = np.exp(y)
        u[inside] = N / (1.0 + k)
        v[inside] = N * k / (1.0 + k)
    tail = (~inside) & (flat < stop)
    if tail.any():
        N_e = float(np.exp(-pn.sigma[-1]))
        N = N_e * (1.0 - (flat[tail] - s_end) / (stop - s_end))
        if np.isfinite(pn.y_star):
            y = pn.y_star + (pn.y_end - pn.y_star) * (N / N_e) ** (-pn.lam)
        else:
            y = np.full_like(N, pn.y_end)
        k = np.exp(y)
        u[tail] = N / (1.0 + k)
        v[tail] = N * k / (1.0 + k)
    return v.reshape(s.shape), u.reshape(s.shape)
