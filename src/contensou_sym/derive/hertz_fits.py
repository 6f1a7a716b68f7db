"""The exact Hertz law on k > 1 as one polynomial in t = 3S/(2k + S): the variable, the targets, the fits.

On k > 1 each quantity is A(k)·asin(1/k) + B(k)·S, S = sqrt((k − 1)(k + 1)).  With
y = S/k = sqrt(1 − 1/k²) ∈ [0, 1) it is analytic on the closed interval y ∈ [0, 1] (the split
ladder, :mod:`contensou_sym.derive.split_ladder`: F and k·M are power series in y at k = 1 and in
1 − y² at k = ∞), and its singularities nearest to [0, 1] are y = −1 (the other sheet's k = ∞)
and y = ∞ (acos(y) ~ −i log 2y).  A polynomial in y converges like 5.8^(−d) (the Bernstein
ellipse of [0, 1] through −1).  The Möbius map

    t = 3y/(2 + y) = 3S/(2k + S),      y = 2t/(3 − t),

keeps [0, 1] (k = 1 ↦ 0, k = ∞ ↦ 1) and sends y = −1 to t = −3, y = ∞ to t = 3: the ellipse
through t = 3 has ρ = 5 + sqrt(24) ≈ 9.9, so a polynomial in t needs about 3/4 of the degree
(17 instead of 22 for F to below 2⁻⁵⁵).  It costs what y costs: one square root and one
division, r = 1/(2k + S), and 2k is exact.  The kernels evaluate

    F = P_F(t),      M = P_M(t)·r,      M_h = P_G(t)·k,

so the targets of the fits are (:func:`target`)

    Ĥ_F(t) = F,   Ĥ_M(t) = M·(2k + S) = k·M·(2 + y),   Ĥ_G(t) = M_h/k,

each analytic on [0, 1] with the singularities of F (the factor 2 + y vanishes only at y = −2,
t = ∞), with end values Ĥ(1) = 1, 3/5, 1 (F → 1, k·M → 1/5, M_h/k → 1) that the fits keep exactly
(:func:`end_value`).  Folding 1/k into r saves the second division.

:func:`fit` is the minimax polynomial of a degree in z = t − 1/2 (:func:`contensou_sym.derive.
minimax.remez`); the kernel's error is that of its float64 coefficients
(:func:`contensou_sym.derive.minimax.located_maximum`), committed with them by
:mod:`contensou_sym.generate.friction_kernels`.
"""

from __future__ import annotations

from functools import lru_cache

import mpmath
import sympy as sp

from . import contact
from .calculus import DerivationError, is_zero
from .closed_forms import law_value
from .minimax import remez
from .symbols import k

__all__ = ["T", "CENTRE", "t_of_k", "y_of_t", "k_of_t", "moebius_holds", "target", "end_value", "target_value",
           "fit"]

T = sp.Symbol("t", nonnegative=True)  # the kernels' variable on k > 1 (a private symbol of the fits)
CENTRE = sp.Rational(1, 2)  # P is a polynomial in z = t − 1/2
_Y = sp.Symbol("y", nonnegative=True)


def t_of_k() -> sp.Expr:
    """t = 3S/(2k + S), S = sqrt((k − 1)(k + 1)).

    >>> t_of_k().subs(k, 1), sp.limit(t_of_k(), k, sp.oo)       # k = 1 ↦ 0, k = ∞ ↦ 1
    (0, 1)
    >>> t_of_k().subs(k, sp.Rational(5, 4))                        # S = 3/4, y = 3/5
    9/13
    """
    S = sp.sqrt((k - 1) * (k + 1))
    return 3 * S / (2 * k + S)


def y_of_t() -> sp.Expr:
    """y = sqrt(1 − 1/k²) as a function of t: 2t/(3 − t).

    >>> [y_of_t().subs(T, t) for t in (0, sp.Rational(9, 13), 1, -3)]   # t = −3 is y = −1 (k = ∞, other sheet)
    [0, 3/5, 1, -1]
    """
    return 2 * T / (3 - T)


def k_of_t() -> sp.Expr:
    """k = 1/sqrt(1 − y²) at y = 2t/(3 − t).

    >>> k_of_t().subs(T, 0), k_of_t().subs(T, sp.Rational(9, 13))
    (1, 5/4)
    >>> sp.simplify(k_of_t().subs(T, t_of_k().subs(k, 2)))           # the inverse of t_of_k
    2
    """
    return 1 / sp.sqrt(1 - y_of_t() ** 2)


def moebius_holds() -> bool:
    """t(k) = 3y/(2 + y) with y = S/k, and y(t(k)) = S/k: exact identities for k > 1 (rational
    functions of k and S with S² = (k − 1)(k + 1) substituted).

    >>> moebius_holds()
    True
    """
    S = sp.Symbol("S", positive=True)
    y = S / k
    t = 3 * S / (2 * k + S)
    first = is_zero(sp.together(t - 3 * y / (2 + y)))
    back = sp.together(y_of_t().subs(T, t) - y)
    return bool(first and is_zero(back))


def _weight(name: str) -> sp.Expr:
    S = sp.sqrt((k - 1) * (k + 1))
    return {"force": sp.Integer(1), "moment": 2 * k + S, "moment_about_ic": 1 / k}[name]


@lru_cache(maxsize=None)
def target(name: str) -> sp.Expr:
    """Ĥ_q as a function of k > 1: the k > 1 branch times its weight (1, 2k + S, 1/k).

    >>> target("force")
    (3*k/16 + 3/(8*k))*sqrt(k**2 - 1) + (-3*k**3/16 + 3*k/4)*asin(1/k)
    >>> [target(q).subs(k, 1) for q in contact.QUANTITIES]      # t = 0: F(1), 2M(1), M_h(1)
    [9*pi/32, 9*pi/64, 45*pi/128]
    """
    if name not in contact.QUANTITIES:
        raise ValueError(f"name must be one of {contact.QUANTITIES}, got {name!r}")
    return _weight(name) * contact.branches(name)[1]


@lru_cache(maxsize=None)
def end_value(name: str) -> sp.Expr:
    """Ĥ_q(1) = lim_{k→∞} of :func:`target`: 1, 3/5, 1.

    >>> [end_value(q) for q in contact.QUANTITIES]              # F → 1, k·M·(2 + y) → 3/5, M_h/k → 1
    [1, 3/5, 1]
    """
    val = sp.limit(target(name), k, sp.oo)
    if not val.is_Rational:
        raise DerivationError(f"{name}: the limit of the target at k = oo is not rational: {val}")
    return val


def target_value(name: str, t, dps: int) -> tuple[mpmath.mpf, mpmath.mpf]:
    """(Ĥ_q(t), dĤ_q/dt) at 0 ≤ t < 1 to ``dps`` digits (t = 1: the end value and a zero slope,
    which the fits never use: the end is a fixed value there).

    With y = 2t/(3 − t), k = 1/sqrt((1 − y)(1 + y)): dy/dt = 6/(3 − t)², dk/dy = y k³, and the
    closed forms and their k-derivatives from :func:`contensou_sym.derive.closed_forms.law_value`.

    At t = 1/2 (y = 2/5, k = 5/sqrt(21)), against :func:`target` and its derivative in t
    (sympy, mpmath's numerical differentiation):

    >>> H, dH = target_value("moment", 0.5, 30)
    >>> mpmath.nstr(H, 15), mpmath.nstr(dH, 15)
    ('0.518277491761848', '0.157545156069694')
    >>> with mpmath.workdps(40):
    ...     g = sp.lambdify(T, target("moment").subs(k, k_of_t()), "mpmath")
    ...     abs(H - g(mpmath.mpf(0.5))) < 1e-29, abs(dH - mpmath.diff(g, mpmath.mpf(0.5))) < 1e-29
    (True, True)
    >>> abs(target_value("force", 0, 20)[0] - 9 * mpmath.pi / 32) < 1e-15    # t = 0: F(1) = 9π/32
    True
    """
    with mpmath.workdps(dps + 10):
        t = mpmath.mpf(t)
        if t == 1:
            return mpmath.mpf(sp.N(end_value(name), dps + 10)), mpmath.mpf(0)
        y = 2 * t / (3 - t)
        kk = 1 / mpmath.sqrt((1 - y) * (1 + y)) if t > 0 else mpmath.mpf(1)
        dy = 6 / (3 - t) ** 2
        dk = y * kk**3 * dy
        v, dv = law_value(name, kk, dps + 5), law_value(name, kk, dps + 5, derivative=True)
        if name == "force":
            H, dH = v, dv * dk
        elif name == "moment":
            H = v * kk * (2 + y)
            dH = dv * dk * kk * (2 + y) + v * dk * (2 + y) + v * kk * dy
        else:
            H = v / kk
            dH = (dv / kk - v / kk**2) * dk
        return +H, +dH


def fit(name: str, degree: int, dps: int = 50) -> tuple[list[mpmath.mpf], mpmath.mpf]:
    """The minimax polynomial of ``degree`` in z = t − 1/2 for Ĥ_q on t ∈ [0, 1] with
    P(1) = Ĥ_q(1): (coefficients, levelled relative error).

    A cubic for F at 20 digits (a fast instance), its end value kept:

    >>> p, E = fit("force", 3, dps=20)
    >>> [mpmath.nstr(c, 10) for c in p], mpmath.nstr(E, 8)
    (['0.9054230272', '0.0998059129', '0.1450754298', '0.06724127102'], '0.00021409039')
    >>> mpmath.nstr(sum(c * mpmath.mpf(0.5)**j for j, c in enumerate(p)), 15)   # P(1) = F(∞) = 1
    '1.0'

    The kernel's degree (a few seconds): below 2⁻⁵⁵ at degree 17.

    >>> p, E = fit("force", 17)                          # doctest: +SKIP
    >>> mpmath.nstr(E, 8), E < mpmath.mpf(2)**-55        # doctest: +SKIP
    ('2.4885337e-18', True)
    """
    return remez(lambda t, d: target_value(name, t, d), 0, 1, degree, CENTRE, fix_end=end_value(name), dps=dps)
