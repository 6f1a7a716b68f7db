"""Quadrature rules in mpmath for the derivation-side checks (not the first-principles reference,
which keeps its own: :mod:`contensou_sym.reference` imports nothing of the package)."""

from __future__ import annotations

from functools import lru_cache

import mpmath

__all__ = ["gauss_legendre", "panels"]


@lru_cache(maxsize=None)
def gauss_legendre(n: int) -> tuple[list, list]:
    """Nodes and weights of the n-point Gauss–Legendre rule on [−1, 1] at the working precision."""
    with mpmath.workdps(mpmath.mp.dps):
        xs, ws = [], []
        for i in range(1, n + 1):
            x = mpmath.cos(mpmath.pi * (i - mpmath.mpf(1) / 4) / (n + mpmath.mpf(1) / 2))
            for _ in range(100):
                p0, p1 = mpmath.mpf(1), x
                for j in range(2, n + 1):
                    p0, p1 = p1, ((2 * j - 1) * x * p1 - (j - 1) * p0) / j
                dp = n * (x * p1 - p0) / (x * x - 1)
                dx = p1 / dp
                x -= dx
                if abs(dx) < mpmath.mpf(10) ** (-mpmath.mp.dps - 2):
                    break
            xs.append(x)
            ws.append(2 / ((1 - x * x) * dp * dp))
        return xs, ws


def panels(a, b, breaks: list) -> list[tuple]:
    """Panels of width ≤ 1 covering [a, b], graded geometrically (ratio 1/2, to 2^−23) at each break."""
    pts = {a, b}
    x = a
    while x + 1 < b:
        x += 1
        pts.add(x)
    for c in breaks:
        if a < c < b:
            for j in range(0, 24):
                d = mpmath.mpf(2) ** (-j)
                for y in (c - d, c + d):
                    if a < y < b:
                        pts.add(y)
            pts.add(c)
    s = sorted(pts)
    return list(zip(s[:-1], s[1:]))
