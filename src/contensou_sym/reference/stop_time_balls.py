"""Enclosures of the sphere's slip time τ* from first principles, in Arb balls.

The model is the system (2.6) (the sphere under the Padé fits (1.4)/(1.6), as in :mod:`.pade_slip`):

    du/dτ = −c_1 μ² u/(c_2 μ u + c_3 v),      dv/dτ = −c_4 v/(c_5 μ u + c_6 v),

(c_1 … c_6) = (5, 16, 15π, 7, 8, 3π).  With q = v/u (it decreases to 0 along the motion):

    dq/dτ = −(q/u) L(q)/((c_2 μ + c_3 q)(c_5 μ + c_6 q)),   L(q) = c_4(c_2 μ + c_3 q) − c_1 μ²(c_5 μ + c_6 q) = a + b q,
    d ln u/dq = c_1 μ² (c_5 μ + c_6 q)/(q L(q)) = α_1/q + α_2 b/L(q),
    α_1 = c_1 c_5 μ³/a,   α_1 + α_2 = c_1 c_6 μ²/b   (the residue at 0 and the limit of q·d ln u/dq),

so u = u_0 (q/q_0)^(α_1) (L(q)/L(q_0))^(α_2) and the slip time is the integral of dτ/dq over the orbit,

    τ* = u_0 q_0^(−α_1) L(q_0)^(−α_2) ∫_0^{q_0} q^(α_1 − 1) G(q) dq,    G = L^(α_2 − 1) (c_2 μ + c_3 q)(c_5 μ + c_6 q)

(a, b > 0 for 0 < μ ≤ 1, checked).  The integrand is singular like q^(α_1 − 1) at the end of slip
(α_1 ~ 5μ²/14 may be tiny), so the integral is split at q_1 = min(q_0, a/(4b)):

* [0, q_1]: G is analytic for |q| < a/b; its Taylor coefficients g_j (an Arb power series of
  exp((α_2 − 1) log L)·P) are integrated against q^(α_1 − 1) exactly, Σ g_j q_1^(α_1+j)/(α_1 + j), and
  the tail beyond N terms is bounded by Cauchy's estimate on |q| = ρ = a/(2b): |g_j| ≤ M ρ^(−j) with
  M = max((a/2)^(α_2−1), (3a/2)^(α_2−1))·(c_2 μ + c_3 ρ)(c_5 μ + c_6 ρ) (|L| ∈ [a/2, 3a/2] there), so
  the tail is at most M q_1^(α_1) 2^(−N) · 2/(α_1 + N);
* [q_1, q_0]: Arb's rigorous quadrature (``acb.integral``) in s = ln q, where the integrand
  e^(α_1 s) G(e^s) is analytic in the strip |Im s| < π/2.

On the axes the motion is elementary: u_0 = 0 gives τ* = 3π v_0/7 (= c_3 … : dv/dτ = −c_4/c_6), v_0 = 0
gives τ* = c_2 u_0/(c_1 μ) = 16 u_0/(5μ).  Nothing here comes from the derivation's closed form (the
₂F₁ of :func:`contensou_sym.derive.similarity.stop_time`); the term-by-term integral of the series
*is* that hypergeometric series, the quadrature its continuation.

The exact law's τ* (F, M of the model in place of the fits) has no such one-dimensional form: it is
enclosed only where a rigorous bound is at hand (see :func:`stop_time_ball`).
"""

from __future__ import annotations

from fractions import Fraction
from functools import lru_cache

from flint import acb, arb, arb_series, ctx, fmpq

from .balls import exact_ball, working_bits
from .errors import QuadratureError

__all__ = ["pade_stop_time_ball"]


def _model_constants() -> tuple:
    """(c_1, …, c_6) of the rates (2.6)."""
    pi = arb.pi()
    return arb(5), arb(16), 15 * pi, arb(7), arb(8), 3 * pi


def _ball_of(q: Fraction) -> arb:
    return arb(fmpq(q.numerator, q.denominator))


@lru_cache(maxsize=128)
def _pade(mu: Fraction, u0: Fraction, v0: Fraction, bits: int) -> arb:
    c1, c2, c3, c4, c5, c6 = _model_constants()
    m, u, v = _ball_of(mu), _ball_of(u0), _ball_of(v0)
    if u0 == 0:
        return c6 * v / c4                   # k = ∞: dv/dτ = −c_4/c_6
    if v0 == 0:
        return c2 * u / (c1 * m)             # k = 0: du/dτ = −c_1 μ/c_2
    a = c4 * c2 * m - c1 * c5 * m**3
    b = c4 * c3 - c1 * c6 * m**2
    if not (a > 0 and b > 0):
        raise QuadratureError(f"the orbit constants a = {a}, b = {b} are not positive (mu = {mu})")
    al1 = c1 * c5 * m**3 / a
    al2 = c1 * c6 * m**2 / b - al1
    q0 = _ball_of(v0 / u0)
    R0 = a / b                               # the singularity of G at q = −a/b
    q1 = R0 / 4
    split = bool(q0 > q1)                    # else q0 ≤ q1 up to the radii: the series alone
    qe = q1 if split else q0
    # [0, qe]: the series of G at 0, integrated term by term, with Cauchy's tail bound
    n = bits + 16
    x = arb_series([0, 1], prec=n)
    L = a + b * x
    G = ((al2 - 1) * L.log()).exp() * (c2 * m + c3 * x) * (c5 * m + c6 * x)
    g = G.coeffs()
    total = arb(0)
    qpow = (al1 * qe.log()).exp()            # qe^(α_1)
    for j, gj in enumerate(g):
        total += gj * qpow / (al1 + j)
        qpow *= qe
    rho = R0 / 2
    M = ((a / 2) ** (al2 - 1)).max((3 * a / 2) ** (al2 - 1)) * (c2 * m + c3 * rho) * (c5 * m + c6 * rho)
    ratio = qe / rho                         # ≤ 1/2
    tail = M * (al1 * qe.log()).exp() * ratio**n / ((1 - ratio) * (al1 + n))
    total += tail * arb(0, 1)
    if split:
        def f(s, analytic):
            q = s.exp()
            Lq = a + b * q
            return (al1 * s).exp() * ((al2 - 1) * Lq.log(analytic=analytic)).exp() * (c2 * m + c3 * q) * (c5 * m + c6 * q)
        part = acb.integral(f, acb(q1.log()), acb(q0.log()), rel_tol=arb(2) ** -(bits - 10), abs_tol=arb(0))
        if not part.imag.contains(0):
            raise QuadratureError(f"the slip-time quadrature gave {part}")
        total += part.real
    L0 = a + b * q0
    return u * (-al1 * q0.log()).exp() * (-al2 * L0.log()).exp() * total


def pade_stop_time_ball(mu: object, u0: object, v0: object, dps: int) -> arb:
    """τ* of (2.6) from (u_0, v_0) as an Arb ball of relative radius ≤ 10^−(dps−3) (arguments checked by
    the caller; floats and mpf exactly, decimal strings as the rationals they spell)."""
    bits = working_bits(dps)
    old_cap = ctx.cap
    try:
        with ctx.workprec(bits):
            ctx.cap = bits + 16                  # the series of G has that many terms
            (_, m), (_, u), (_, v) = exact_ball(mu), exact_ball(u0), exact_ball(v0)
            out = _pade(m, u, v, bits)
    finally:
        ctx.cap = old_cap
    with ctx.workprec(bits):
        if not out.is_finite() or (not out.is_zero() and not out.rad() <= arb(10) ** (3 - dps) * abs(out).lower()):
            raise QuadratureError(f"the ball of τ* is {out.str(10)}, wider than 10^-{dps - 3} relative")
        return out
