"""F(k) and M(k) of the Hertz contact by a 1-D Gauss–Legendre θ-quadrature with an a-priori error bound.

See the notes of :mod:`.collocation` ("F and M by a 1-D quadrature", "Limits").
"""

from __future__ import annotations

import math
from functools import lru_cache

from mpmath import mp

from .errors import QuadratureError
from .gauss_legendre import gauss_legendre, log_error_bound

__all__ = ["ThetaRule", "theta_rule", "law", "law_limits", "law_coefficients"]


def _theta_bounds(rho: float) -> tuple:
    """ln of the four bounds on E_ρ: (k ≤ 1: g_F/k, g_M; k > 1: g_F, g_M/θ*), see the notes."""
    b, a = (rho - 1 / rho) / 2, (rho + 1 / rho) / 2
    y = math.pi / 2 * b
    lc2 = 2 * (y + math.log1p(math.exp(-2 * y)) - math.log(2))       # ln cosh²Y
    lq = math.log((math.pi * a / 2) ** 2 + math.sinh(y) ** 2)          # ln Q
    l1c2 = math.log1p(math.exp(lc2)) if lc2 < 700 else lc2            # ln(1 + C²)
    l1q = math.log1p(math.exp(lq)) if lq < 700 else lq
    half_pi = math.log(math.pi / 2)
    return (half_pi + math.log(3 / 4) + lc2 + l1c2, half_pi + math.log(3 / 16) + 2 * l1c2,
            half_pi + math.log(3 / 4) + lc2 + l1q, math.log(3 / 16) + 2 * l1q)


class ThetaRule:
    """The θ-rule at one precision: nodes, the k ≤ 1 lines, the error bounds, the limits."""

    __slots__ = ("nodes", "fixed", "target", "e1f", "e1m", "e2f", "e2m", "n")

    def __init__(self, prec: int):
        # value floors only choose n (F/k ≥ 1/2, M ≥ 1/10 for k ≤ 1; F ≥ 1/2, M/θ* ≥ 1/10 for k > 1);
        # each evaluation checks the bound against its own value
        log_target = -(prec - 8) * math.log(2)
        floors = (math.log(0.5), math.log(0.1), math.log(0.5), math.log(0.1))
        for n in range(8, 2000, 2):
            logs = [log_error_bound(n, lambda r, i=i: _theta_bounds(r)[i]) for i in range(4)]
            if all(lg - fl <= log_target for lg, fl in zip(logs, floors)):
                break
        else:
            raise QuadratureError(f"θ-rule: no n below 2000 for {prec} bits")
        self.n = n
        self.nodes = gauss_legendre(n, prec)
        self.target = mp.ldexp(1, -(prec - 8))
        self.e1f, self.e1m, self.e2f, self.e2m = (mp.exp(lg) for lg in logs)
        # k ≤ 1: θ = (π/2)(1 + x) for the nodes x > 0 (θ ∈ (π/2, π)); ∫_0^π = π Σ_{x>0} w g(θ)
        self.fixed = []
        for x, w in self.nodes:
            c, s = mp.cos_sin(mp.pi / 2 * (1 + x))
            self.fixed.append((mp.pi * w, c * c, s * s))


@lru_cache(maxsize=16)
def theta_rule(prec: int) -> ThetaRule:
    with mp.workprec(prec):
        return ThetaRule(prec)


def law(k, rule: ThetaRule) -> tuple:
    """(F(k), M(k)) for 0 ≤ k < ∞ by the θ-quadrature of the notes, at the working precision."""
    sF = sM = mp.zero
    if k <= 1:
        k2 = k * k
        for w, c2, s2 in rule.fixed:
            a2 = 1 - k2 * s2
            sF += w * c2 * a2
            sM += w * a2 * a2
        F, M = 3 * k * sF / 4, 3 * sM / 16
        err_F, err_M = k * rule.e1f, rule.e1m
    else:
        ts = mp.asin(1 / k)
        for x, w in rule.nodes:
            c, s = mp.cos_sin(ts * x)
            ks = k * s
            a2 = (1 - ks) * (1 + ks)
            sF += w * c * c * a2
            sM += w * a2 * a2
        F, M = 3 * k * ts * sF / 2, 3 * ts * sM / 8   # ∫_{−θ*}^{θ*} = 2θ* Σ_{x>0} w g(θ* x)
        err_F, err_M = rule.e2f, ts * rule.e2m
    if err_F > rule.target * F or err_M > rule.target * M:
        raise QuadratureError(f"θ-quadrature at k = {mp.nstr(k, 8)}: the error bound is not below the "
                              f"working precision ({rule.n} nodes)")
    return F, M


def law_limits(rule: ThetaRule) -> tuple:
    """(F(∞), lim kM) = (∫(3/4)(1 − x²) dx, ∫(3/16)(1 − x²)² dx) over [−1, 1], by the same rule."""
    sF = mp.fsum(w * (1 - x * x) for x, w in rule.nodes)
    sM = mp.fsum(w * (1 - x * x) ** 2 for x, w in rule.nodes)
    return 3 * sF / 2, 3 * sM / 8


def law_coefficients(rule: ThetaRule) -> tuple:
    """(f_1, f_3, m_0, m_2, m_4): F = f_1 k + f_3 k³, M = m_0 + m_2 k² + m_4 k⁴ on k ≤ 1.

    The θ-integrals (same rule) of the coefficients of the densities (3/4) k cos²θ (1 − k² sin²θ)
    and (3/16)(1 − k² sin²θ)² on each line.
    """
    f1 = 3 * mp.fsum(w * c2 for w, c2, _ in rule.fixed) / 4
    f3 = -3 * mp.fsum(w * c2 * s2 for w, c2, s2 in rule.fixed) / 4
    m0 = 3 * mp.fsum(w for w, _, _ in rule.fixed) / 16
    m2 = -3 * mp.fsum(w * s2 for w, _, s2 in rule.fixed) / 8
    m4 = 3 * mp.fsum(w * s2 * s2 for w, _, s2 in rule.fixed) / 16
    return f1, f3, m0, m2, m4
