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
    """min over ρ of ln[(64/15) B(ρ) ρ^(−2n)/(ρ² − 1)] with ln B(ρ) = log_b(ρ) (Trefethen's bound)."""
    best = math.inf
    for rho in (1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 24.0, 32.0, 48.0, 64.0, 96.0, 128.0):
        best = min(best, math.log(64 / 15) + log_b(rho) - 2 * n * math.log(rho) - math.log(rho * rho - 1))
    return best

def legendre_values(y, n: int) -> list:
    """[P_0(y), …, P_n(y)]."""
    out = [mp.one, y]
    for j in range(2, n + 1):
        out.append(((2 * j - 1) * y * out[-1] - (j - 1) * out[-2]) / j)
    return out[: n + 1]
