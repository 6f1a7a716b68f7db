"""The rolling sphere under the exact law: Gauss–Legendre collocation of the one-variable reduction."""

# ============================================================ rolling sphere, exact law =====
#
# The model.  In the time τ = (3πNf/(2m)) t, with u = R|ω_z| ≥ 0, the slip speed v ≥ 0 and
# μ = ε/R ∈ (0, 1], the slip phase of the sphere is (section 2: (2.5) with the friction force
# F̂ = Nf F(k) of eq. (1.1)/(1.3) and the friction moment M̂ = Nfε M(k) about the contact centre
# of eq. (1.5), k = h/ε = v/(ε|ω_z|) = v/(μu)):
#
#     du/dτ = −(5μ/(3π)) M(k),      dv/dτ = −(7/(3π)) F(k),      k = v/(μu).
#
# With the Padé fits F = 3πk/(8 + 3πk), M = 3π/(16 + 15πk) this is the system of the section
# above: −(5μ/3π)·3π/(16 + 15πv/(μu)) = −5μ²u/(16μu + 15πv) and −(7/3π)·3πk/(8 + 3πk) =
# −7v/(8μu + 3πv).  Here F and M are the model's own, evaluated as below (nothing is taken from
# the closed forms of the derivation).
#
# F and M by a 1-D quadrature.  In the coordinates of the friction-law section (lines through I
# at angle θ, chord r = m + a t, m = k cos θ, a = sqrt(1 − k² sin²θ), σ = (3/2π) a sqrt(1 − t²),
# dr = a dt) the per-line integrands are F: σ r cos θ and M: σ r a t per unit dr dθ.  Along a chord
# only t varies, and with the semicircle moments
#     ∫_{−1}^{1} sqrt(1 − t²) dt = π/2,   ∫ sqrt(1 − t²) t dt = 0,   ∫ sqrt(1 − t²) t² dt = π/8
# (t = sin φ: ∫ cos²φ dφ = π/2, ∫ sin²φ cos²φ dφ = π/8 over [−π/2, π/2]) they integrate to
#     F: (3/2π) a · a · cos θ · ∫ sqrt(1 − t²)(m + a t) dt = (3/2π) a² cos θ (π/2) m
#          = (3/4) k cos²θ (1 − k² sin²θ),
#     M: (3/2π) a · a · a · ∫ sqrt(1 − t²)(m + a t) t dt = (3/2π) a³ · a π/8
#          = (3/16) (1 − k² sin²θ)²,
# per unit θ (σ's amplitude (3/2π) a, the Jacobian dr = a dt, then the chord moment).  Both are
# trigonometric polynomials in θ; they are integrated numerically, by an n-point Gauss–Legendre
# rule, over θ ∈ [0, π] for k ≤ 1 and over θ = θ* x, x ∈ [−1, 1], θ* = asin(1/k), for k > 1
# (both densities are even in θ and even about π/2, so only the nodes x > 0 are evaluated).
#
# The rule's error is bounded a priori (Trefethen, SIAM Rev. 50 (2008), Thm 4.5): if g is analytic
# in the Bernstein ellipse E_ρ (foci ±1, semi-axes sum ρ) and |g| ≤ B there, the n-point rule errs
# by at most (64/15) B ρ^(−2n)/(ρ² − 1).  The densities are entire; on E_ρ, |Im x| ≤ b = (ρ − 1/ρ)/2
# and |Re x| ≤ A = (ρ + 1/ρ)/2, and with |cos θ|, |sin θ| ≤ cosh(Im θ):
#   * k ≤ 1, θ = (π/2)(1 + x): |Im θ| ≤ Y = (π/2) b, so with C = cosh Y
#       |g_F| ≤ k (π/2)(3/4) C² (1 + C²),   |g_M| ≤ (π/2)(3/16)(1 + C²)²;
#   * k > 1, g = θ*·density(θ* x): kθ* ≤ π/2 (asin y ≤ πy/2), |k sin(Re θ)| ≤ kθ*A ≤ πA/2 and
#     k sinh(θ* b) ≤ sinh((π/2) b) (sinh(tb)/t increases with t ≤ π/2), so k²|sin θ|² ≤ Q =
#     (πA/2)² + sinh²Y and
#       |g_F| ≤ (π/2)(3/4) C² (1 + Q),   |g_M| ≤ θ* (3/16)(1 + Q)².
# n is the smallest even number for which these bounds (minimised over ρ) are below the working
# precision relative to F and M; every evaluation checks its bound against the value it computed
# and raises QuadratureError rather than return a value the bound does not certify.  n ≈ 0.6 times
# the working digits (26 nodes, 13 evaluated, at dps = 30).  No cancellation: both sums have
# positive terms (1 − k² sin²θ ≥ 0 on the range); at large k (F → 1, M ~ 1/(5k)) the factor
# 1 − (k sin θ)² is formed as (1 − k sin θ)(1 + k sin θ), accurate to the working precision
# relative to 1, and M's factor θ* ~ 1/k is kept outside the sum, so M has full relative accuracy.
#
# Limits, from the same rule: k = 0: F = 0, M(0) = ∫_0^π 3/16 dθ (= 3π/16).  k → ∞ on θ = θ* x:
# kθ* → 1, k sin θ → x, cos θ → 1, so F → ∫_{−1}^{1} (3/4)(1 − x²) dx (= 1, which is also the
# normal load ∬σ dA) and kM → ∫ (3/16)(1 − x²)² dx (= 1/5).  On the axes the motion is therefore
# elementary: u ≡ 0 (k = ∞, du/dτ = 0): v = v_0 − 7F(∞)τ/(3π), τ* = 3πv_0/(7F(∞)); v ≡ 0 (k = 0):
# u = u_0 − 5μM(0)τ/(3π), τ* = 3πu_0/(5μM(0)).
#
# Smoothness in k.  For k ≤ 1 the θ-range is fixed and both densities are polynomials in k on each
# line: F = f_1 k + f_3 k³, M = m_0 + m_2 k² + m_4 k⁴ with the coefficients θ-integrals of the
# densities' coefficients — an entire function of k, evaluated on this branch only for k ≤ 1.  For
# k > 1 the range shrinks: compared with that polynomial, the lines |θ − π/2| ≲ δ = sqrt(2(k − 1))
# are lost, where the densities are O(δ²·δ²) (F: a² cos²θ, a² ≤ δ², cos²θ ≤ δ²; M: a⁴), so F and M
# differ from the continued polynomial by O(δ⁵) = O((k − 1)^(5/2)): C², with F''' ~ (k − 1)^(−1/2).
# Beyond k = 1, F and kM are analytic in z = 1/k for |z| < 1 and even in z (θ* = asin z is odd;
# k sin(θ* x) = sin(θ* x)/z, cos(θ* x) and kθ* are even), so F = F(∞) + O(k^(−2)) and
# kM = (kM)(∞) + O(k^(−2)).
#
# Reduction to one variable.  The rates are homogeneous of degree 0 in (u, v), so along the motion
# (k decreases from k_0 to 0; x = ln k)
#     dk/dτ = −D/(3πμu),   D(k) = 7F − 5μ²kM > 0,
#     d ln u/dx = α(k) = 5μ²kM/D,        dτ/dx = −u k b(k),   b = 3πμ/D,
# and the remaining slip time from a point of the motion is τ_rem = u k S(x) with S a function of
# k alone (the remaining time from (u, v) is u T(k) by homogeneity, T = kS).  d τ_rem/dx = u k b
# gives the linear ODE
#     dS/dx = b − (1 + α) S,     A(x) = ∫ α dx,   u(x) = u_0 e^(A(x) − A(x_0)),
# and τ* = u_0 k_0 S(ln k_0).  S is integrated in the direction of increasing x, from the end of
# slip (k → 0) to k_0, in which direction the ODE is stable (1 + α > 0).
#
# The end of slip, k ≤ K_T = 1/8: series in k.  At k → 0, α → α_0 = 5μ²m_0/(7f_1 − 5μ²m_0) ~ μ², so
# u ~ k^(α_0) and x = ln k → −∞ is an infinitely long tail.  There α = 5μ²M/P and kb = 3πμk/D =
# 3πμ/P are power series in k (P = D/k = 7(f_1 + f_3 k²) − 5μ²(m_0 + m_2 k² + m_4 k⁴)), and
# T = kS solves k dT/dk = kb − αT; its only solution bounded at k = 0 is the power series
#     T = Σ t_j k^j,   (j + α_0) t_j = β_j − Σ_{i=1..j} α_i t_{j−i},   β_j the coefficients of 3πμ/P
# (t_0 = β_0/α_0 = 3π/(5μm_0): the pivoting time 16/(5μ)).  The series converge for |k| below the
# nearest zero of P (|k| ≳ 1.3 for μ ≤ 1), so at K_T each term is ≲ 10× smaller than the last; the
# truncation is checked on the terms and raises if they have not decayed.  In the tail
#     A(k) = −α_0 ln(K_T/k) − Σ_{j≥1} α_j (K_T^j − k^j)/j,      τ_rem = u T(k).
#
# K_T ≤ k ≤ min(k_0, k_far): an implicit Runge–Kutta method, the s-stage Gauss–Legendre
# collocation method (order 2s; s ≈ 0.6·digits, 24 at dps = 30) for (S, A), at the working
# precision.  The ODE is linear in S, so each step solves the s×s linear system of the collocation
# conditions (in fixed-point integers).  Steps are controlled by step doubling: a step h and its two
# halves are computed, the halves are kept if the two results differ by ≤ 10^(−digits) (relative
# for S, absolute for A = ln u), and the next h follows from the error ∝ h^(2s+1).  No step crosses
# k = 1, where F and M are only C²:
#   * K_T ≤ k ≤ 1 in t = x: the polynomial branch is smooth up to and beyond the end k = 1;
#   * 1 ≤ k ≤ e in t = ζ = sqrt(x) (dx = 2ζ dζ).  On θ = θ* x the densities are entire functions
#     of (θ*, k), and θ* = π/2 − acos(1/k) with acos(1/k) = sqrt(k − 1)·(a function analytic at
#     k = 1); k − 1 = e^(ζ²) − 1 = ζ²·(analytic, ≠ 0), so sqrt(k − 1) and with it F, M, α, b are
#     analytic in ζ at ζ = 0: the (k − 1)^(5/2 + j) terms become odd powers ζ^(5 + 2j);
#   * k ≥ e in t = x: the singularities of the rates in the x-plane are at distance ≥ x (k = ±1,
#     i.e. x = iπm) or at the complex zeros of D, so the steps grow with x.
#
# k > k_far = 10^(digits/2 + 3): α and b are constant to the working precision (O(k^(−2)) from their
# limits at k = ∞), and the ODE is solved in closed form with those constants:
#     S = S_p + (S_far − S_p) e^(−(1+α)(x − x_far)),  S_p = b/(1 + α),   A = A_far + α (x − x_far),
# so the cost does not grow with k_0.
#
# The trajectory: (u, v) at τ is the point where τ_rem = τ* − τ.  τ_rem increases with x (its
# logarithmic derivative is b/S > 0), so the step (or the tail, or the far range) is found from the
# values at the step ends, x is solved by Newton's method — first on the collocation polynomial of
# the step (its dense output, ~half the digits), then with a fresh collocation step from the step
# start to the Newton iterate — and u = u_0 e^(A − A(x_0)), v = μ k u.  Near the end of slip
# v ~ (τ* − τ)^(14/(5μ²)) is astronomically small and ill-conditioned: an error δ in τ* moves ln v
# by κ δ/τ*, κ = (τ*/τ_rem)(1 + α) S/b (→ (τ*/τ_rem)(1 + 1/α_0) in the tail).  The point is
# recomputed with log10 κ more digits (cached solutions at each precision) until the working digits
# cover κ; if τ agrees with τ* to more digits than that can afford, ArithmeticError is raised.
#
# Cost (one core, dps = 30): ~600–1300 evaluations of F, M (0.2–0.7 ms each) and ~50–100 s×s
# solves, 1–3 s per τ*, for k_0 > K_T; ~0.02 s in the tail alone (k_0 ≤ 1/8).  A trajectory point
# reuses the cached solution (~0.1 s) unless the end of slip asks for more digits.


from __future__ import annotations

import math
from functools import lru_cache

from mpmath import mp, mpf

from .errors import QuadratureError
from .fixed_point import from_fx, solve_fixed, to_fx
from .gauss_legendre import gauss_legendre, legendre_values
from .series import polyval, s_mul, s_recip
from .theta_rule import law, law_coefficients, law_limits, theta_rule

__all__ = ["ExactSlip", "exact_slip", "exact_stop", "exact_point", "EXACT_DIGITS", "MAX_EXTRA_DIGITS"]

_TAIL_K = mpf(1) / 8           # the k-series of the tail is used for k ≤ 1/8
EXACT_DIGITS = 8              # ODE tolerance 10^−(dps + 8); working precision dps + 12
MAX_EXTRA_DIGITS = 80         # the trajectory's extra digits for the end of slip, at most


def _rk_stages(digits: int) -> int:
    """Stages of the collocation method for a tolerance of 10^(−digits): even, ≈ 0.6·digits (24 at dps 30)."""
    return max(16, 2 * math.ceil(0.3 * digits))


@lru_cache(maxsize=16)
def _rk_tableau(s: int, prec: int) -> tuple:
    """The s-stage Gauss–Legendre Runge–Kutta method on [0, 1]: (c, b, A, y, P).

    c_i = (1 + y_i)/2 at the Gauss nodes y_i of [−1, 1], b_i = w_i/2, and A_ij = ∫_0^{c_i} ℓ_j with
    ℓ_j the Lagrange basis; from ℓ_j(t) = b_j Σ_{m<s} (2m + 1) P_m(y_j) P_m(2t − 1) and
    ∫_0^c P_m(2t − 1) dt = (P_{m+1} − P_{m−1})(2c − 1)/(2(2m + 1)) (m ≥ 1; c for m = 0),
        A_ij = b_j [c_i + ½ Σ_{m=1}^{s−1} P_m(y_j) (P_{m+1}(y_i) − P_{m−1}(y_i))].
    P[i] = [P_0(y_i), …, P_s(y_i)].
    """
    half = gauss_legendre(s, prec)
    with mp.workprec(prec + 10):
        ys = [-x for x, _ in half] + [x for x, _ in reversed(half)]
        ws = [w for _, w in half] + [w for _, w in reversed(half)]
        c = [(1 + y) / 2 for y in ys]
        b = [w / 2 for w in ws]
        P = [legendre_values(y, s) for y in ys]
        A = [[b[j] * (c[i] + mp.fsum(P[j][m] * (P[i][m + 1] - P[i][m - 1]) for m in range(1, s)) / 2)
              for j in range(s)] for i in range(s)]
    return c, b, A, ys, P


class _Step:
    """One accepted collocation step in the variable t ∈ [t0, t0 + h] (x = t, or x = t² near k = 1).

    S, A at the start, the stage slopes dS/dt (K) and dA/dt (dA), and S, A at the end.
    """

    __slots__ = ("kind", "t", "h", "S", "A", "K", "dA", "S1", "A1")

    def __init__(self, kind, t, h, S, A, K, dA, S1, A1):
        self.kind, self.t, self.h, self.S, self.A = kind, t, h, S, A
        self.K, self.dA, self.S1, self.A1 = K, dA, S1, A1

    def x_of(self, t):
        return t * t if self.kind == "z" else t


def _x_and_jacobian(kind: str, t) -> tuple:
    """x(t) and dx/dt: t = x, or t = ζ = sqrt(x) on the first segment past k = 1."""
    return (t * t, 2 * t) if kind == "z" else (t, mp.one)


class ExactSlip:
    """The slip phase under the exact law from (u_0, v_0), u_0, v_0 > 0 (see the notes above)."""

    def __init__(self, mu, u0, v0, digits: int, stages: int = 0):
        self.mu, self.u0 = mu, u0
        self.tol = mp.mpf(10) ** (-digits)
        self.rule = theta_rule(mp.prec)
        self.tab = _rk_tableau(stages or _rk_stages(digits), mp.prec)
        self.p = mp.prec + 40
        self.A_fx = [[to_fx(a, self.p) for a in row] for row in self.tab[2]]
        self.evaluations = 0
        self.k0 = k0 = v0 / (mu * u0)
        self.x0 = x0 = mp.log(k0)
        self._tail_series(digits)
        self.x_t = x_t = mp.log(_TAIL_K)
        self.steps: list = []
        self.far = None
        if k0 <= _TAIL_K:
            self.A_end = self.tail_A(x0)
            self.stop = u0 * self.tail_T(k0)
            self._step_rem = []
            return
        S, A = self.tail_T(_TAIL_K) / _TAIL_K, mp.zero
        x_far = (mp.mpf(digits) / 2 + 3) * mp.ln10
        x_end = min(x0, x_far)
        S, A = self._integrate("x", x_t, min(x_end, mp.zero), S, A, mp.mpf(1) / 2)
        if x_end > 0:
            S, A = self._integrate("z", mp.zero, mp.sqrt(min(x_end, mp.one)), S, A, mp.mpf(1) / 2)
        if x_end > 1:
            S, A = self._integrate("x", mp.one, x_end, S, A, mp.mpf(1) / 2)
        if x0 > x_far:
            F_inf, kM_inf = law_limits(self.rule)
            D = 7 * F_inf - 5 * mu**2 * kM_inf
            al, b = 5 * mu**2 * kM_inf / D, 3 * mp.pi * mu / D
            self.far = (x_far, S, A, al, b / (1 + al))
            S, A = self._far_values(x0)
        self.A_end = A
        self.stop = u0 * k0 * S
        self._step_rem = [self.rem_at(st.x_of(st.t), st.S, st.A) for st in self.steps]

    # --- the rates ---------------------------------------------------------------------------

    def rates(self, k) -> tuple:
        """(α, b) at k: α = 5μ²kM/D, b = 3πμ/D, D = 7F − 5μ²kM."""
        self.evaluations += 1
        F, M = law(k, self.rule)
        kM = 5 * self.mu**2 * k * M
        D = 7 * F - kM
        return kM / D, 3 * mp.pi * self.mu / D

    # --- the tail k ≤ K_T ----------------------------------------------------------------------

    def _tail_series(self, digits: int) -> None:
        mu = self.mu
        f1, f3, m0, m2, m4 = law_coefficients(self.rule)
        n = int(digits / 0.9) + 16
        for _attempt in range(2):
            P = [7 * f1 - 5 * mu**2 * m0, mp.zero, 7 * f3 - 5 * mu**2 * m2, mp.zero, -5 * mu**2 * m4]
            P += [mp.zero] * (n - len(P))
            rP = s_recip(P[:n])
            Mser = ([m0, mp.zero, m2, mp.zero, m4] + [mp.zero] * n)[:n]
            al = [5 * mu**2 * c for c in s_mul(Mser, rP)]
            be = [3 * mp.pi * mu * c for c in rP]
            t = []
            for j in range(n):
                t.append((be[j] - mp.fsum(al[i] * t[j - i] for i in range(1, j + 1))) / (j + al[0]))
            # the truncation: the last terms at K_T must be negligible
            ok = True
            for ser in (t, al, be):
                scale = max(abs(c) * _TAIL_K**j for j, c in enumerate(ser))
                tail = max(abs(ser[j]) * _TAIL_K**j for j in range(n - 6, n))
                ok = ok and tail <= self.tol * mp.mpf(10) ** -3 * scale
            if ok:
                break
            n *= 2
        else:
            raise QuadratureError("the k-series of the end of slip did not converge at k = 1/8")
        self.t_ser, self.al_ser, self.be_ser = t, al, be

    def tail_T(self, k):
        return polyval(self.t_ser, k)

    def tail_A(self, lk):
        """A at ln k = lk ≤ ln K_T (A = 0 at K_T)."""
        k = mp.exp(lk)
        a = self.al_ser
        return (-a[0] * (mp.log(_TAIL_K) - lk)
                - mp.fsum(a[j] * (_TAIL_K**j - k**j) / j for j in range(1, len(a))))

    # --- the collocation steps -----------------------------------------------------------------

    def _gl_step(self, kind, t, h, S, A):
        """One s-stage Gauss–Legendre step of dS/dt = J (b − (1 + α) S), dA/dt = J α, J = dx/dt."""
        c, b, _, _, _ = self.tab
        p = self.p
        f_fx, r_fx, dA = [], [], []
        for ci in c:
            x, J = _x_and_jacobian(kind, t + ci * h)
            al, bb = self.rates(mp.exp(x))
            fac = J * (1 + al)
            f_fx.append(to_fx(h * fac, p))
            r_fx.append(to_fx(J * bb - fac * S, p))
            dA.append(J * al)
        # K_i = dS/dt at stage i = J_i b_i − J_i (1 + α_i)(S + h Σ_j A_ij K_j)
        K = [from_fx(z, p) for z in solve_fixed(self.A_fx, f_fx, r_fx, p)]
        S1 = S + h * mp.fsum(bi * Ki for bi, Ki in zip(b, K))
        A1 = A + h * mp.fsum(bi * ai for bi, ai in zip(b, dA))
        return _Step(kind, t, h, S, A, K, dA, S1, A1)

    def _integrate(self, kind, ta, tb, S, A, h):
        """Controlled steps in t from ta to tb (appended to self.steps); returns (S, A) at tb."""
        expo = mp.one / (2 * len(self.tab[0]) + 1)
        t = ta
        for _ in range(10000):
            if t >= tb:
                return S, A
            last = h >= tb - t
            if last:
                h = tb - t
            full = self._gl_step(kind, t, h, S, A)
            first = self._gl_step(kind, t, h / 2, S, A)
            second = self._gl_step(kind, t + h / 2, h / 2, first.S1, first.A1)
            err = max(abs(full.S1 - second.S1) / abs(second.S1), abs(full.A1 - second.A1))
            fac = mp.mpf(3) if err == 0 else min(mp.mpf(3), mp.mpf("0.9") * (self.tol / err) ** expo)
            if err <= self.tol:
                self.steps += [first, second]
                t = tb if last else t + h
                S, A = second.S1, second.A1
                h *= max(fac, mp.mpf("0.5"))
            else:
                h *= max(mp.mpf("0.1"), min(fac, mp.mpf("0.9")))
        raise QuadratureError("collocation: too many steps")

    # --- the far range -------------------------------------------------------------------------

    def _far_values(self, x) -> tuple:
        x_far, S_far, A_far, al, Sp = self.far
        return Sp + (S_far - Sp) * mp.exp(-(1 + al) * (x - x_far)), A_far + al * (x - x_far)

    # --- the trajectory ------------------------------------------------------------------------

    def rem_at(self, x, S, A):
        """τ_rem at the point x of the motion where S, A are known."""
        return self.u0 * mp.exp(A - self.A_end + x) * S

    def at_time(self, tau) -> tuple:
        """(u, v, κ) at 0 < τ < τ*: κ = (τ*/τ_rem)·d ln v/d ln τ_rem (the conditioning of v)."""
        rem = self.stop - tau
        target = mp.log(rem)
        if self.far is not None and rem >= self.rem_at(self.far[0], self.far[1], self.far[2]):
            x, u, ldv = self._solve_far(target)
        elif self.steps and rem > self._step_rem[0]:
            j = max(i for i, r in enumerate(self._step_rem) if r <= rem)
            x, u, ldv = self._solve_step(self.steps[j], target)
        else:
            x, u, ldv = self._solve_tail(target)
        v = self.mu * mp.exp(x) * u
        return u, v, self.stop / rem * ldv

    def _solve_far(self, target):
        x_far, _, _, al, Sp = self.far
        x = self.x0
        for _ in range(200):
            S, A = self._far_values(x)
            g = mp.log(self.rem_at(x, S, A))
            slope = al + 1 + (Sp - S) * (1 + al) / S      # d ln τ_rem/dx
            dx = (target - g) / slope
            x = min(x + dx, self.x0)
            if abs(dx) <= 16 * mp.eps * (1 + abs(x)):
                break
        else:
            raise ArithmeticError("sphere trajectory: Newton in the far range did not converge")
        S, A = self._far_values(x)
        return x, self.u0 * mp.exp(A - self.A_end), S / Sp

    def _dense(self, st: _Step, theta) -> tuple:
        """(S, A, dS/dt, dA/dt) of the step's collocation polynomial at t = st.t + θ h."""
        c, b, _, _, P = self.tab
        s = len(c)
        PY = legendre_values(2 * theta - 1, s)
        Sv, Av, dS, dA = st.S, st.A, mp.zero, mp.zero
        for j in range(s):
            Pj = P[j]
            integral = b[j] * (theta + mp.fsum(Pj[m] * (PY[m + 1] - PY[m - 1]) for m in range(1, s)) / 2)
            basis = b[j] * mp.fsum((2 * m + 1) * Pj[m] * PY[m] for m in range(s))
            Sv += st.h * integral * st.K[j]
            Av += st.h * integral * st.dA[j]
            dS += basis * st.K[j]
            dA += basis * st.dA[j]
        return Sv, Av, dS, dA

    def _solve_step(self, st: _Step, target):
        # Newton in θ on the collocation polynomial (about half the digits) ...
        theta = mp.mpf(1) / 2
        for _ in range(100):
            Sv, Av, dS, dA = self._dense(st, theta)
            x, J = _x_and_jacobian(st.kind, st.t + theta * st.h)
            slope = (dA + J + dS / Sv) * st.h            # d ln τ_rem/dθ
            if slope <= 0:
                break
            dth = (target - mp.log(self.rem_at(x, Sv, Av))) / slope
            theta = min(max(theta + dth, mp.zero), mp.one)
            if abs(dth) <= mp.mpf(10) ** (-(mp.dps // 3)):
                break
        # ... then in x, each iterate with a fresh collocation step from the step start, and a
        # linearised last update (its error is the square of a step below 10^(−dps/2))
        x_lo, x_hi = st.x_of(st.t), st.x_of(st.t + st.h)
        x, _ = _x_and_jacobian(st.kind, st.t + theta * st.h)
        for _ in range(30):
            t = x if st.kind == "x" else mp.sqrt(x)
            if t > st.t:
                sub = self._gl_step(st.kind, st.t, t - st.t, st.S, st.A)
                S, A = sub.S1, sub.A1
            else:
                S, A = st.S, st.A
            al, b = self.rates(mp.exp(x))
            dx = (target - mp.log(self.rem_at(x, S, A))) / (b / S)   # d ln τ_rem/dx = b/S
            if abs(dx) <= mp.mpf(10) ** (-(mp.dps // 2) - 2):
                break
            x = min(max(x + dx, x_lo), x_hi)
        else:
            raise ArithmeticError("sphere trajectory: Newton on a collocation step did not converge")
        S *= 1 + (b - (1 + al) * S) / S * dx
        A += al * dx
        return x + dx, self.u0 * mp.exp(A - self.A_end), (1 + al) * S / b

    def _solve_tail(self, target):
        lk_top = min(self.x0, self.x_t)
        lA_top = self.A_end if self.x0 <= self.x_t else mp.zero
        g_top = mp.log(self.u0 * mp.exp(lA_top - self.A_end) * self.tail_T(mp.exp(lk_top)))
        lk = min(lk_top + (target - g_top) / self.al_ser[0], lk_top)
        for _ in range(200):
            k = mp.exp(lk)
            T = self.tail_T(k)
            g = mp.log(self.u0 * T) + self.tail_A(lk) - self.A_end
            slope = polyval(self.be_ser, k) / T     # d ln τ_rem/d ln k = kb/T
            dl = (target - g) / slope
            lk = min(lk + dl, lk_top)
            if abs(dl) <= 16 * mp.eps * (1 + abs(lk) + abs(target) / slope):
                break
        else:
            raise ArithmeticError("sphere trajectory: Newton in the tail did not converge")
        k = mp.exp(lk)
        T = self.tail_T(k)
        u = self.u0 * mp.exp(self.tail_A(lk) - self.A_end)
        return lk, u, (1 + polyval(self.al_ser, k)) * T / polyval(self.be_ser, k)


@lru_cache(maxsize=64)
def exact_slip(mu, u0, v0, digits: int) -> ExactSlip:
    """The solution, cached per (μ, u_0, v_0, digits); the caller sets the working precision digits + 4."""
    return ExactSlip(mu, u0, v0, digits)


def exact_stop(mu, u0, v0, digits: int):
    """τ* under the exact law, at the working precision (axes from the law's own limits)."""
    rule = theta_rule(mp.prec)
    if u0 == 0:
        return 3 * mp.pi * v0 / (7 * law_limits(rule)[0])
    if v0 == 0:
        return 3 * mp.pi * u0 / (5 * mu * law(mp.zero, rule)[1])
    return exact_slip(mu, u0, v0, digits).stop


def exact_point(mu, u0, v0, tau, digits: int):
    """(u, v, d): (u, v) at τ under the exact law and d, the digits the end of slip costs (None if
    τ is too close to τ* to tell which side it is on)."""
    rule = theta_rule(mp.prec)
    if u0 == 0:   # k = ∞: du/dτ = −(5μ/3π) M(∞) = 0
        return mp.zero, max(v0 - 7 * law_limits(rule)[0] * tau / (3 * mp.pi), mp.zero), 0
    if v0 == 0:   # k = 0: dv/dτ = −(7/3π) F(0) = 0
        return max(u0 - 5 * mu * law(mp.zero, rule)[1] * tau / (3 * mp.pi), mp.zero), mp.zero, 0
    if tau == 0:
        return u0, v0, 0
    sol = exact_slip(mu, u0, v0, digits)
    rem = sol.stop - tau
    fuzz = sol.stop * mp.mpf(10) ** (4 - digits)
    if rem <= fuzz:
        return (mp.zero, mp.zero, 0) if rem < -fuzz else (None, None, None)
    u, v, kappa = sol.at_time(tau)
    return u, v, mp.log10(kappa)
