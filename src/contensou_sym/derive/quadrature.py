"""Quadrature rules in mpmath for the derivation-side checks (not the first-principles reference,
which keeps its own: :mod:`contensou_sym.reference` imports nothing of the package)."""

from __future__ import annotations

from functools import lru_cache

import mpmath

__all__ = ["gauss_legendre", "panels"]


@lru_cache(maxsize=None)
def gauss_legendre(n: int) -> tuple[list, list]:
    """Nodes and weights of the n-point Gauss–Legendre rule on [−1, 1] at the working precision.

    >>> xs, ws = gauss_legendre(3)       # ±sqrt(3/5), 0 with weights 5/9, 8/9, 5/9
    >>> [mpmath.nstr(x, 12) for x in xs], [mpmath.nstr(w, 12) for w in ws]
    (['0.774596669241', '0.0', '-0.774596669241'], ['0.555555555556', '0.888888888889', '0.555555555556'])
    """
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
    """Panels of width ≤ 1 covering [a, b], graded geometrically (ratio 1/2, to 2^−23) at each break.

    >>> panels(0, 3, [])
    [(0, 1), (1, 2), (2, 3)]
    >>> p = panels(mpmath.mpf(0), mpmath.mpf(2), [mpmath.mpf(1)])
    >>> len(p), [(float(a), float(b)) for a, b in p[:2]], p[22][1] == 1 - mpmath.mpf(2)**-23
    (48, [(0.0, 0.5), (0.5, 0.75)], True)
    """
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
