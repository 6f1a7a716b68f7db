"""Gauss–Legendre rules at any precision, the Legendre polynomials, and Trefethen's error bound."""

from __future__ import annotations

import math
from functools import lru_cache

from mpmath import mp

from .errors import QuadratureError

__all__ = ["gauss_legendre", "legendre_values", "log_error_bound"]


@lru_cache(maxsize=64)
def gauss_legendre(n: int, prec: int) -> tuple:
    """The n-point Gauss–Legendre rule on [−1, 1] (n even): its n/2 nodes x > 0 and their weights.

    Newton's method on P_n (three-term recurrence) from Tricomi's guess cos(π(4i − 1)/(4n + 2)), at
    prec + 20 bits; w = 2/((1 − x²) P_n'(x)²).  The other nodes are −x, with the same weights.

    The 2-point rule: x = 1/√3, w = 1; the 4-point rule: x² = (3 ∓ 2√(6/5))/7, w = (18 ± √30)/36.

    >>> gauss_legendre(2, 53)
    ((mpf('0.57735026918962576'), mpf('1.0')),)
    >>> [(mp.nstr(x, 15), mp.nstr(w, 15)) for x, w in gauss_legendre(4, 53)]
    [('0.861136311594053', '0.347854845137454'), ('0.339981043584856', '0.652145154862546')]
    >>> gauss_legendre(3, 53)
    Traceback (most recent call last):
        ...
    ValueError: n must be an even number >= 2, got 3
    """
    if n < 2 or n % 2:
        raise ValueError(f"n must be an even number >= 2, got {n!r}")
    with mp.workprec(prec + 20):
        tiny = mp.ldexp(1, -prec - 12)
        out = []
        for i in range(1, n // 2 + 1):
            x = mp.cos(mp.pi * (4 * i - 1) / (4 * n + 2))
            for _ in range(100):
                p0, p1 = mp.one, x
                for j in range(2, n + 1):
                    p0, p1 = p1, ((2 * j - 1) * x * p1 - (j - 1) * p0) / j
                dp = n * (x * p1 - p0) / (x * x - 1)
                dx = p1 / dp
                x -= dx
                if abs(dx) <= tiny:
                    break
            else:
                raise QuadratureError(f"Gauss–Legendre nodes: Newton did not converge (n = {n})")
            out.append((x, 2 / ((1 - x * x) * dp * dp)))
    return tuple(out)


def log_error_bound(n: int, log_b) -> float:
    """min over ρ of ln[(64/15) B(ρ) ρ^(−2n)/(ρ² − 1)] with ln B(ρ) = log_b(ρ) (Trefethen's bound).

    The bound on the error of the n-point rule for an integrand analytic, and bounded by B(ρ),
    inside the Bernstein ellipse E_ρ; ρ runs over a fixed grid up to 128.  For B = 1 the
    minimum is at ρ = 128: ln(64/15) − 20 ln 128 − ln 16383 = −105.2937718869551… (n = 10).

    >>> round(log_error_bound(10, lambda rho: 0.0), 10)
    -105.293771887
    """
    best = math.inf
    for rho in (1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 24.0, 32.0, 48.0, 64.0, 96.0, 128.0):
        best = min(best, math.log(64 / 15) + log_b(rho) - 2 * n * math.log(rho) - math.log(rho * rho - 1))
    return best

def legendre_values(y, n: int) -> list:
    """[P_0(y), …, P_n(y)] by the three-term recurrence j P_j = (2j − 1) y P_{j−1} − (j − 1) P_{j−2}.

    >>> legendre_values(mp.mpf(0.5), 3)      # 1, y, (3y² − 1)/2, (5y³ − 3y)/2
    [mpf('1.0'), mpf('0.5'), mpf('-0.125'), mpf('-0.4375')]
    """

    out = [mp.one, y]
    for j in range(2, n + 1):
        out.append(((2 * j - 1) * y * out[-1] - (j - 1) * out[-2]) / j)
    return out[: n + 1]
