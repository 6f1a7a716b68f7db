"""The exact law's closed forms (1.3), (1.5) and M_h in mpmath, with guard digits from their conditioning.

Every module that needs F, M or M_h at high precision from the derived closed forms evaluates
them here.  For k ≤ 1 each quantity is a polynomial in k (well conditioned on [0, 1]).  For k > 1
it is A(k)·asin(1/k) + B(k)·sqrt(k² − 1), whose terms are of size k³ for the moment while the sum
is ≈ 1/(5k): about 4·log10 k decimal digits cancel (2·log10 k for the force, fewer for M_h), so
the branch is evaluated with :func:`guard_digits` more digits than asked for.

(The reference, :mod:`contensou_sym.reference`, does not use this: it integrates the Coulomb
elements from first principles.)
"""

from __future__ import annotations

from functools import lru_cache
from typing import Callable

import mpmath
import sympy as sp

from . import contact
from .symbols import k

__all__ = ["guard_digits", "branch_callables", "law_value", "guarded"]


def guard_digits(kk) -> int:
    """Extra decimal digits for the closed form at ``kk``: 5, plus 4·log10 k on the k > 1 branch.

    >>> guard_digits(1), guard_digits(100)
    (5, 13)
    """
    kk = mpmath.mpf(kk)
    return 5 + (int(4 * mpmath.log10(kk)) if kk > 1 else 0)


@lru_cache(maxsize=None)
def branch_callables(name: str) -> tuple[Callable, Callable, Callable, Callable]:
    """mpmath callables (value k ≤ 1, value k > 1, slope k ≤ 1, slope k > 1) of ``name``, one of
    :data:`contensou_sym.contact.QUANTITIES`, lambdified from :func:`contensou_sym.contact.branches`
    (evaluated at the caller's precision: no guard digits).

    >>> inner, outer, d_inner, d_outer = branch_callables("force")
    >>> mpmath.nstr(inner(mpmath.mpf(1) / 2), 12), mpmath.nstr(outer(mpmath.mpf(2)), 12)
    ('0.552233083639', '0.974278579257')
    """
    inner, outer = contact.branches(name)
    return tuple(sp.lambdify(k, e, "mpmath") for e in (inner, outer, sp.diff(inner, k), sp.diff(outer, k)))


def law_value(name: str, kk, dps: int, derivative: bool = False) -> mpmath.mpf:
    """``name`` (or its k-derivative) at the finite ``kk`` ≥ 0, correct to ``dps`` digits
    whatever the caller's precision (rounded to ``dps`` digits, or to the caller's if it has more).

    No argument checks (the error scans call it thousands of times): the public wrappers
    (:func:`contensou_sym.pade.exact_value`) check.

    >>> mpmath.nstr(law_value("moment", 0, 20), 15), mpmath.nstr(3 * mpmath.pi / 16, 15)
    ('0.589048622548086', '0.589048622548086')
    >>> mpmath.nstr(law_value("moment", 10**6, 20), 15)     # 1/(5k) + 1/(70k³) + …: 24 digits cancel
    '2.00000000000014e-7'
    """
    f_in, f_out, d_in, d_out = branch_callables(name)
    keep = max(dps, mpmath.mp.dps)
    with mpmath.workdps(dps + guard_digits(kk)):
        x = mpmath.mpf(kk)
        if derivative:
            val = d_in(x) if x <= 1 else d_out(x)
        else:
            val = f_in(x) if x <= 1 else f_out(x)
    with mpmath.workdps(keep):
        return +val


def guarded(f: Callable, dps: int, extra: int = 5) -> Callable:
    """``f`` (a function of k built from the k > 1 branches, e.g. an integrand) evaluated with
    ``dps + extra + guard_digits(k)`` digits, the result rounded to the caller's precision.

    >>> inner, outer, _, _ = branch_callables("moment")
    >>> mpmath.nstr(guarded(outer, 15)(mpmath.mpf(10)**6), 15)
    '2.00000000000014e-7'
    """
    def g(kk):
        with mpmath.workdps(dps + extra + guard_digits(kk)):
            return +f(kk)
    return g
