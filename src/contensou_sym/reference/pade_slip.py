"""The rolling sphere under the Padé fits (1.4)/(1.6): the system (2.6) by a high-order Taylor method."""

# =================================================================== rolling sphere =================
#
# The model is the system (2.6) itself, for u = Rω_z ≥ 0 and the slip speed v ≥ 0:
#
#     du/dτ = −5μ²u/(16μu + 15πv),      dv/dτ = −7v/(8μu + 3πv).
#
# Nothing of the closed-form solution (orbits, ₂F₁) is used.  The only fact used is that the
# right-hand sides are homogeneous of degree 0, read off from the formulas above: with
# y = ln(v/u) and L = ln u as functions of w = y_0 − y (w grows as the motion proceeds),
#
#     dL/dw = −φ_u/(φ_v − φ_u),      dτ/dw = −e^L/(φ_v − φ_u),
#     φ_u = (du/dτ)/u and φ_v = (dv/dτ)/v at (u, v) = (1, e^y)   (both scale like 1/u),
#
# a smooth, non-stiff system whose right-hand side is singular only at complex w (q = e^y on the
# negative real axis, |Im w| = π).  It is integrated by a high-order Taylor method: q(w) = q_c e^(−h)
# has known Taylor coefficients, and truncated power-series arithmetic (reciprocal, product,
# exponential) gives those of L and τ, so each step of length h = 1/2 ≤ π/6 is exact to the
# working precision with ~(dps + 15)/0.8 terms.  The end of slip, y → −∞ (u, v → 0 together at τ*),
# is an infinitely long tail in w; below q_t = μ/50 (a quarter of the radius of convergence
# in q, whose nearest singularity is at |q| ≈ 0.25μ…0.34μ) the same rates are expanded in powers of q,
#     dL/dq = α(q)/q,  α = −A,   dτ/dq = −e^L B(q)/q,
# and integrated term by term: e^L = C q^(α_0) G(q), τ_rem(q) = C Σ_k (G·B)_k q^(k+α_0)/(k+α_0).
# The slip distance S = ∫ v dτ rides along: dS/dw = v dτ/dw = q e^(2L) B in the steps, and in the
# tail dS/dq = −e^(2L) B(q), so the distance left S_rem(q) = C² Σ_k (G²·B)_k q^(k+2α_0+1)/(k+2α_0+1).
# On the axes the motion is elementary: u ≡ 0, v = v_0 − 7τ/(3π); v ≡ 0, u = u_0 − 5μτ/16.


from __future__ import annotations

from functools import lru_cache

from mpmath import mp, mpf

from .series import polyval, s_exp, s_integrate, s_mul, s_recip

__all__ = ["SlipSolution", "slip_solution"]

_TAYLOR_STEP = mpf(1) / 2


def _rates_series(mu, qser: list) -> tuple:
    """Series of A = dL/dw and B = e^(−L) dτ/dw when q has the series ``qser``."""
    d1 = [15 * mp.pi * c for c in qser]
    d1[0] += 16 * mu
    d2 = [3 * mp.pi * c for c in qser]
    d2[0] += 8 * mu
    phi_u = [-5 * mu**2 * c for c in s_recip(d1)]   # (du/dτ)/u at u = 1
    phi_v = [-7 * c for c in s_recip(d2)]           # (dv/dτ)/v at u = 1
    rden = s_recip([pv - pu for pu, pv in zip(phi_u, phi_v)])
    A = [-c for c in s_mul(phi_u, rden)]
    B = [-c for c in rden]
    return A, B



class SlipSolution:
    """The solution of (2.6) from (u_0, v_0) (u_0, v_0 > 0): Taylor steps in w, then the q-series tail."""

    def __init__(self, mu, u0, v0, dps):
        self.mu = mu
        n = int((dps + 5) / 0.79) + 4     # (h/π)^n ≤ 10^−(dps+5) for h = 1/2
        self.y0 = mp.log(v0 / u0)
        q_t = mu / 50
        self.steps = []                    # (w_start, h, L series, τ series, S series)
        w, L, T, S = mp.zero, mp.log(u0), mp.zero, mp.zero
        w_tail = max(self.y0 - mp.log(q_t), mp.zero)
        while w < w_tail:
            h = min(_TAYLOR_STEP, w_tail - w)
            q_c = mp.exp(self.y0 - w)
            qser = [q_c * (-1) ** k / mp.factorial(k) for k in range(n)]
            A, B = _rates_series(mu, qser)
            Ls = s_integrate(A, L)
            Ts = s_integrate(s_mul(s_exp(Ls, mp.exp(L)), B), T)
            Ss = s_integrate(s_mul(s_mul(s_exp([2 * c for c in Ls], mp.exp(2 * L)), qser), B), S)
            self.steps.append((w, h, Ls, Ts, Ss))
            w, L, T, S = w + h, polyval(Ls, h), polyval(Ts, h), polyval(Ss, h)
        self.q_tail = mp.exp(self.y0 - w)
        self.T_tail, self.L_tail = T, L
        # tail: series in q about 0 (ratio q_t / radius ≤ 1/4: n_t terms)
        n_t = int((dps + 5) / 0.6) + 4
        A, B = _rates_series(mu, [mp.zero, mp.one] + [mp.zero] * (n_t - 2))
        self.alpha = [-c for c in A]       # dL/dq = α(q)/q
        logG = [mp.zero] + [self.alpha[k] / k for k in range(1, n_t)]
        G = s_exp(logG, mp.one)
        self.GB = s_mul(G, B)
        self.logG = logG
        a0 = self.alpha[0]
        qt = self.q_tail
        self.C = mp.exp(L) * qt ** (-a0) / mp.exp(polyval(logG, qt))
        self.stop = T + self.tail_time(qt)
        self.GGB = s_mul(G, self.GB)
        self.distance = S + self.tail_distance(qt)

    def tail_time(self, q):
        """Remaining time from the point q ≤ q_t of the orbit."""
        a0 = self.alpha[0]
        return self.C * mp.fsum(c * q ** (k + a0) / (k + a0) for k, c in enumerate(self.GB))

    def tail_distance(self, q):
        """Remaining slip distance ∫ v dτ from the point q ≤ q_t of the orbit."""
        p = 2 * self.alpha[0] + 1
        return self.C**2 * mp.fsum(c * q ** (k + p) / (k + p) for k, c in enumerate(self.GGB))

    def tail_L(self, q):
        return mp.log(self.C) + self.alpha[0] * mp.log(q) + polyval(self.logG, q)

    def at_time(self, tau):
        """(u, v, S) at τ (0 ≤ τ < τ*), S = ∫_0^τ v dτ'."""
        if tau <= self.T_tail:
            for w0, h, Ls, Ts, Ss in self.steps:
                if polyval(Ts, h) >= tau:
                    break
            dTs = [(k + 1) * Ts[k + 1] for k in range(len(Ts) - 1)]
            x = h * (tau - Ts[0]) / (polyval(Ts, h) - Ts[0]) if polyval(Ts, h) > Ts[0] else mp.zero
            for _ in range(100):
                dx = (polyval(Ts, x) - tau) / polyval(dTs, x)
                x -= dx
                if abs(dx) <= 16 * mp.eps * (1 + abs(tau) / abs(polyval(dTs, x))):
                    break
            else:
                raise ArithmeticError("sphere_trajectory: Newton on a Taylor step did not converge")
            u = mp.exp(polyval(Ls, x))
            return u, u * mp.exp(self.y0 - w0 - x), polyval(Ss, x)
        rem = self.stop - tau
        a0 = self.alpha[0]
        lq = mp.log(rem * a0 / (self.C * self.GB[0])) / a0      # leading term of the tail
        lq = min(lq, mp.log(self.q_tail))
        for _ in range(200):
            q = mp.exp(lq)
            tr = self.tail_time(q)
            slope = mp.exp(self.tail_L(q)) * polyval(self.GB, q) / mp.exp(polyval(self.logG, q)) / tr
            dl = (mp.log(tr) - mp.log(rem)) / slope
            lq -= dl
            # converged to the working precision: the residual's rounding is eps·|ln rem|
            if abs(dl) <= 16 * mp.eps * (1 + abs(lq) + abs(mp.log(rem)) / slope):
                break
        else:
            raise ArithmeticError("sphere_trajectory: Newton in the tail did not converge")
        q = mp.exp(lq)
        u = mp.exp(self.tail_L(q))
        return u, q * u, self.distance - self.tail_distance(q)


@lru_cache(maxsize=256)
def slip_solution(mu, u0, v0, dps):
    return SlipSolution(mu, u0, v0, dps)
