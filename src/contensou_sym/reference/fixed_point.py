"""A linear solve in fixed-point integers: the collocation systems at the speed of Python's ints."""

from __future__ import annotations

from mpmath import mp, mpf
from mpmath.libmp import from_man_exp, to_fixed

__all__ = ["solve_fixed", "to_fx", "from_fx"]


def solve_fixed(A_fx: list, f_fx: list, r_fx: list, p: int) -> list:
    """Solve (I + diag(f) A) z = r in fixed point (ints scaled by 2^p; Gaussian elimination, pivoting).

    The collocation matrix has entries of size O(1) and is well conditioned (I plus h times a
    bounded matrix), so p = prec + 40 fraction bits carry the working precision through the
    O(s³) operations, which run at the speed of Python's integers instead of mpf arithmetic.

    (I + ½ [[0, 1], [1, 0]]) z = (3/2, 3/2) has the solution z = (1, 1), exactly in fixed point:

    >>> p = 40
    >>> A = [[to_fx(mp.mpf(a), p) for a in row] for row in ([0, 1], [1, 0])]
    >>> f, r = [to_fx(mp.mpf(0.5), p)] * 2, [to_fx(mp.mpf(1.5), p)] * 2
    >>> [from_fx(z, p) for z in solve_fixed(A, f, r, p)]
    [mpf('1.0'), mpf('1.0')]
    >>> one = 1 << p
    >>> solve_fixed([[-one, 0], [0, 0]], [one, one], r, p)     # I − diag(1, 0)
    Traceback (most recent call last):
        ...
    ArithmeticError: collocation system is singular
    """
    one = 1 << p
    n = len(r_fx)
    M = [[(f_fx[i] * A_fx[i][j]) >> p for j in range(n)] for i in range(n)]
    for i in range(n):
        M[i][i] += one
    r = list(r_fx)
    for col in range(n):
        piv = max(range(col, n), key=lambda i: abs(M[i][col]))
        if M[piv][col] == 0:
            raise ArithmeticError("collocation system is singular")
        if piv != col:
            M[col], M[piv] = M[piv], M[col]
            r[col], r[piv] = r[piv], r[col]
        row, d, rc = M[col], M[col][col], r[col]
        for i in range(col + 1, n):
            Mi = M[i]
            f = (Mi[col] << p) // d
            if f:
                for j in range(col + 1, n):
                    Mi[j] -= (f * row[j]) >> p
                r[i] -= (f * rc) >> p
    z = [0] * n
    for i in range(n - 1, -1, -1):
        Mi = M[i]
        acc = r[i] - sum((Mi[j] * z[j]) >> p for j in range(i + 1, n))
        z[i] = (acc << p) // Mi[i]
    return z


def to_fx(x, p: int) -> int:
    """The mpf x as a fixed-point integer: x·2^p rounded to an integer.

    >>> to_fx(mp.mpf(0.75), 4), to_fx(mp.mpf(-0.5), 10)
    (12, -512)
    """
    return to_fixed(x._mpf_, p)


def from_fx(n: int, p: int) -> mpf:
    """The fixed-point integer n (scaled by 2^p) as an mpf, n·2^−p (rounded to the working precision).

    >>> from_fx(12, 4)
    mpf('0.75')
    """

    return mp.mpf(from_man_exp(n, -p))
