"""Fractional-linear (Padé) fits of the friction law, eqs. (1.4) and (1.6).

The paper chooses the fits by their behaviour at the two ends of the range of k:

* (1.4)  F ≈ α k / (1 + β k) with the slope at 0 and the limit at ∞ of the exact F (1.3);
* (1.6)  M ≈ A / (1 + B k)   with the value at 0 and the leading term ~ c/k at ∞ of the exact M (1.5).

Both are derived here by solving these conditions for the coefficients, with the conditions
read off the derived closed forms of :mod:`contensou_sym.contact`.
"""

from __future__ import annotations

from functools import lru_cache

import sympy as sp

from . import contact
from .symbols import k

__all__ = ["force_pade", "moment_pade", "pade_conditions"]


@lru_cache(maxsize=None)
def pade_conditions() -> dict[str, sp.Expr]:
    """The exact data the fits preserve: F'(0), F(∞), M(0) and lim k·M(k) as k → ∞."""
    F_in, F_out = contact.branches("force")
    M_in, M_out = contact.branches("moment")
    return {
        "F'(0)": sp.diff(F_in, k).subs(k, 0),
        "F(oo)": sp.limit(F_out, k, sp.oo),
        "M(0)": M_in.subs(k, 0),
        "kM(oo)": sp.limit(k * M_out, k, sp.oo),
    }


@lru_cache(maxsize=None)
def force_pade() -> sp.Expr:
    """Eq. (1.4): F/(Nf) ≈ 3πk/(8 + 3πk), from αk/(1+βk) with α = F'(0), α/β = F(∞)."""
    al, be = sp.symbols("alpha beta", positive=True)
    c = pade_conditions()
    law = al * k / (1 + be * k)
    sol = sp.solve([sp.Eq(sp.diff(law, k).subs(k, 0), c["F'(0)"]),
                    sp.Eq(sp.limit(law, k, sp.oo), c["F(oo)"])], [al, be], dict=True)
    return sp.cancel(law.subs(sol[0]))


@lru_cache(maxsize=None)
def moment_pade() -> sp.Expr:
    """Eq. (1.6): M/(Nfε) ≈ 3π/(16 + 15πk), from A/(1+Bk) with A = M(0), A/B = lim kM."""
    A, B = sp.symbols("A B", positive=True)
    c = pade_conditions()
    law = A / (1 + B * k)
    sol = sp.solve([sp.Eq(law.subs(k, 0), c["M(0)"]),
                    sp.Eq(sp.limit(k * law, k, sp.oo), c["kM(oo)"])], [A, B], dict=True)
    return sp.cancel(law.subs(sol[0]))
