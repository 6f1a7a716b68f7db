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
    return to_fixed(x._mpf_, p)


def from_fx(n: int, p: int) -> mpf:
    return mp.mpf(from_man_exp(n, -p))
