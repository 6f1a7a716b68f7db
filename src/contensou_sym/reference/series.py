"""Truncated power series as lists of mpf coefficients (n terms): product, reciprocal, exp, integral."""

from __future__ import annotations

from mpmath import mp

__all__ = ["s_mul", "s_recip", "s_exp", "s_integrate", "polyval"]


def s_mul(a: list, b: list) -> list:
    return [mp.fsum(a[j] * b[k - j] for j in range(k + 1)) for k in range(len(a))]


def s_recip(d: list) -> list:
    r = [1 / d[0]]
    for k in range(1, len(d)):
        r.append(-mp.fsum(d[j] * r[k - j] for j in range(1, k + 1)) * r[0])
    return r


def s_exp(L: list, value0) -> list:
    """Series of e^L given e^(L_0) = value0 (L[0] is not used)."""
    E = [value0]
    for k in range(1, len(L)):
        E.append(mp.fsum(j * L[j] * E[k - j] for j in range(1, k + 1)) / k)
    return E


def s_integrate(a: list, c0) -> list:
    return [c0] + [a[k] / (k + 1) for k in range(len(a) - 1)]


def polyval(c: list, x):
    return mp.polyval(c[::-1], x)
