"""τ* under the exact law (1.3)/(1.5) by the quadrature of :mod:`.similarity`, compiled (numba).

The same sums as ``similarity._pass``, one point at a time, for eq. (2.6) reduced to k = v/(μu):

    τ* = C H(k_0) + (the time above k = cosh 40),   C = u_0 k_0^(−α_0) e^(−c(k_0)),
    H(k_0) = k_L^(α_0) (β_0/α_0 + Ĵ(k_L)) + Σ over the z-panels of ∫ k^(α_0) e^c β tanh z dz,

with c = ∫_0^k (α − α_0) dt/t at the nodes from the panel's integration matrix S, Ĵ by the product
rule for the weight x^(α_0) on [0, 1/2] and Gauss–Legendre on [1/2, 1] (x = t/k_L).  k, tanh z,
ln cosh z and the law's F, M come from the tables (``similarity._exact_nodes``) at the nodes of the
left part when k_L = 1 and of every whole z-panel; the law is :func:`friction_scalar` (the
arithmetic of ``hertz.friction``) at the other nodes.  α, β are ``orbit_rates``.

Imported by ``similarity`` on first use (it imports the generated law).
"""

from __future__ import annotations

import math

import numpy as np

from ._friction_generated import friction_scalar
from ._kernels import jit
from ._sphere_generated import orbit_rates

__all__: list[str] = []

_rates = jit(orbit_rates)


@jit
def _matvec_add(St, f, scale, base, out):  # pragma: no cover - compiled
    """out_i = base + scale Σ_j S_ij f_j: c at the nodes of a panel (the integral of its interpolant)."""
    n = f.shape[0]
    for i in range(n):
        out[i] = 0.0
    for j in range(n):
        fj = f[j]
        for i in range(n):
            out[i] += St[j, i] * fj
    for i in range(n):
        out[i] = base + scale * out[i]


@jit
def stop_time_loop(mu, u0, v0, a0, b0, a_inf, b_inf, x, w, St, B, lx, ln_xb, lF, lM,
                   edges, zk, zth, zlk, zF, zM, lk_cap, k_tiny, out):  # pragma: no cover - compiled
    """out[i] = τ* at (mu[i], u0[i], v0[i]) (interior, scaled), given α_0, β_0, α_∞, β_∞ of
    :class:`.similarity.Rates` and the tables of :class:`.similarity._ExactNodes` (unpacked)."""
    n = x.shape[0]
    P = edges.shape[0] - 1
    f = np.empty(2 * n)
    beta = np.empty(2 * n)
    q = np.empty(n)
    cz = np.empty(n)
    ln2 = math.log(2.0)
    for p_ in range(mu.shape[0]):
        m, a, b = mu[p_], a0[p_], b0[p_]
        y0 = math.log(v0[p_]) - math.log(m) - math.log(u0[p_])
        yL = min(y0, 0.0)
        kL = math.exp(yL)
        # --- [0, k_L] in x = t/k_L: dc/dx = (α − α_0)/x
        for j in range(2 * n):
            if yL == 0.0:
                k, F, M = lx[j], lF[j], lM[j]
            else:
                k = max(kL * lx[j], k_tiny)
                F, M = friction_scalar(k)
            al, be = _rates(k, m, F, M)
            f[j] = (al - a) / lx[j]
            beta[j] = be
        c_half = 0.0
        c_end = 0.0
        for j in range(n):
            c_half += f[j] * w[j]
        c_half *= 0.5
        for j in range(n):
            c_end += f[n + j] * w[j]
        c_end = c_half + 0.5 * c_end
        # Ĵ = β_0 (2^(−α_0) − 1)/α_0 + 2^(−α_0) ½ Σ W_i (g(x_i/2) − β_0)/(x_i/2)
        #     + ½ Σ w_i x_i'^(α_0 − 1) g(x_i'),  g = e^c β, x' = 1/2 + x/2,
        # W the product rule for x^(α_0): Σ_i W_i h_i = Σ_k m_k (B h)_k,
        # m_k = ∫_0^1 x^(α_0) P̃_k = m_(k−1) (α_0 − k + 1)/(α_0 + k + 1)
        _matvec_add(St, f[:n], 0.5, 0.0, cz)
        half_a0 = math.exp(-a * ln2)
        mk = 1.0 / (a + 1.0)
        sa = 0.0
        for i in range(n):
            q[i] = (math.exp(cz[i]) * beta[i] - b) / (0.5 * x[i])
        for kk in range(n):
            wk = 0.0
            for i in range(n):
                wk += B[kk, i] * q[i]
            sa += mk * wk
            mk *= (a - kk) / (a + kk + 2.0)
        _matvec_add(St, f[n:], 0.5, c_half, cz)
        sb = 0.0
        for i in range(n):
            sb += w[i] * math.exp((a - 1.0) * ln_xb[i] + cz[i]) * beta[n + i]
        J = b * math.expm1(-a * ln2) / a + half_a0 * 0.5 * sa + 0.5 * sb
        # --- z-panels, z = arccosh k: dc/dz = (α − α_0) tanh z, H integrand k^(α_0) e^c β tanh z
        if y0 > 700.0:
            z0 = y0 + ln2
        else:
            z0 = math.acosh(math.exp(max(y0, 0.0)))
        c = c_end
        H = 0.0
        for p in range(P):
            lo = edges[p]
            if not z0 > lo:
                break
            whole = z0 >= edges[p + 1]
            d = min(z0, edges[p + 1]) - lo
            for j in range(n):
                if whole:
                    k, th, lk, F, M = zk[p, j], zth[p, j], zlk[p, j], zF[p, j], zM[p, j]
                else:
                    z = lo + d * x[j]
                    k, th = math.cosh(z), math.tanh(z)
                    lk = z + math.log1p(math.exp(-2.0 * z)) - ln2
                    F, M = friction_scalar(k)
                al, be = _rates(k, m, F, M)
                f[j] = (al - a) * th
                q[j] = a * lk
                beta[j] = be * th
            tot = 0.0
            for j in range(n):
                tot += f[j] * w[j]
            _matvec_add(St, f[:n], d, c, cz)
            h = 0.0
            for j in range(n):
                h += w[j] * (math.exp(q[j] + cz[j]) * beta[j])
            H += d * h
            c = c + d * tot
        # --- above the cap: u = u_0 (k/k_0)^α_∞, time (v_0/μ) β_∞ (1 − (K/k_0)^(1+α_∞))/(1 + α_∞)
        lnu = math.log(u0[p_])
        top = 0.0
        lkc = y0
        if z0 > edges[P]:
            lkc = lk_cap
            ln_rho = lk_cap - y0
            lnu += a_inf[p_] * ln_rho
            top = (v0[p_] / m) * b_inf[p_] / (1.0 + a_inf[p_]) * -math.expm1((1.0 + a_inf[p_]) * ln_rho)
        # τ* = (time above the cap) + C k_L^(α_0) (β_0/α_0 + Ĵ) + C Σ_panels, C k_L^(α_0) in logs
        lnC = lnu - a * lkc - c
        lnCL = lnu - c + a * (yL - lkc)
        out[p_] = top + math.exp(lnCL) * (b / a + J) + math.exp(lnC) * H
