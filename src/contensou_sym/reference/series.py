"""Truncated power series as lists of mpf coefficients (n terms): product, reciprocal, exp, integral."""

from __future__ import annotations

from mpmath import mp


__all__ = ["s_mul", "s_recip", "s_exp", "s_integrate", "polyval"]


def s_mul(a: list, b: list) -> list:
    """The product of two series of n terms, truncated to n terms (the Cauchy product).

    >>> one_plus_x = [mp.mpf(c) for c in (1, 1, 0)]
    >>> print(*s_mul(one_plus_x, one_plus_x))                 # (1 + x)²
    1.0 2.0 1.0
    """
    return [mp.fsum(a[j] * b[k - j] for j in range(k + 1)) for k in range(len(a))]


def s_recip(d: list) -> list:
    """The series of 1/d (d[0] ≠ 0), n terms.

    >>> print(*s_recip([mp.mpf(c) for c in (1, -1, 0, 0)]))   # 1/(1 − x)
    1.0 1.0 1.0 1.0
    """
    r = [1 / d[0]]
    for k in range(1, len(d)):
        r.append(-mp.fsum(d[j] * r[k - j] for j in range(1, k + 1)) * r[0])
    return r


def s_exp(L: list, value0) -> list:
    """Series of e^L given e^(L_0) = value0 (L[0] is not used): E' = L' E term by term.

    >>> x = [mp.mpf(c) for c in (0, 1, 0, 0, 0)]
    >>> print(*(mp.nstr(c, 10) for c in s_exp(x, mp.mpf(1))))   # e^x
    1.0 1.0 0.5 0.1666666667 0.04166666667
    """
    E = [value0]
    for k in range(1, len(L)):
        E.append(mp.fsum(j * L[j] * E[k - j] for j in range(1, k + 1)) / k)
    return E


def s_integrate(a: list, c0) -> list:
    """The series of c0 + ∫_0^x a, truncated to n terms.

    >>> print(*s_integrate([mp.mpf(c) for c in (1, 2, 3)], 5))   # 5 + ∫(1 + 2x + 3x²), 3 terms
    5 1.0 1.0
    """
    return [c0] + [a[k] / (k + 1) for k in range(len(a) - 1)]


def polyval(c: list, x):
    """Σ c[j] x^j (coefficients in increasing powers).

    >>> polyval([mp.mpf(c) for c in (1, 2, 3)], 2)            # 1 + 2·2 + 3·4
    mpf('17.0')
    """
    return mp.polyval(c[::-1], x)
