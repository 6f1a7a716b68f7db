"""Checks of section 1's claims on F(k) (1.3) and M(k) (1.5): behaviour at k = 1, series at 0 and ∞.

Each check takes the exact result of :mod:`contensou_sym.analysis` and confirms it numerically
with mpmath on the closed forms of :mod:`contensou_sym.contact` (one-sided values and
derivatives at 1 ± δ, remainders of the series at small / huge k), so that a wrong symbolic
step cannot pass.
"""

from __future__ import annotations

import mpmath as mp
import sympy as sp

from ...derive import analysis as an
from ...derive.symbols import k
from .. import paper
from ..verdicts import note
from ..verify import check, passed

_EQUATION = {"force": "(1.3)", "moment": "(1.5)", "moment_about_ic": "M_h"}


def _sup(n: int) -> str:
    return str(n).translate(str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹"))


def _claim(func) -> tuple[str, str]:
    c = func()
    return c.status, c.note or c.detail


def _right_derivative(quantity: str, order: int, delta: mp.mpf) -> mp.mpf:
    """d^order/dk^order of the k > 1 closed form at 1 + δ, by mpmath finite differences."""
    _, outer = an.mpmath_branches(quantity)
    return mp.diff(outer, 1 + delta, order, h=delta / 1000) if order else outer(1 + delta)


def _numeric_limits_agree(quantity: str, order: int) -> bool:
    """The exact one-sided limits of the order-th derivative against mpmath at k = 1 ± δ."""
    inner, _ = an.mpmath_branches(quantity)
    left, right = an.one_sided_limits(quantity, order)
    with mp.workdps(50):
        d_left = mp.diff(inner, 1 - mp.mpf("1e-20"), order)
        ok = abs(d_left - mp.mpf(sp.N(left, 60))) < mp.mpf("1e-15")
        r1, r2 = (_right_derivative(quantity, order, mp.mpf(d)) for d in ("1e-8", "1e-10"))
        if right.is_infinite:
            # blows up like (k − 1)^(−1/2): ×10 per factor 100 in δ, with the sign of the limit
            sign = 1 if right > 0 else -1
            return ok and sign * r2 > 0 and abs(r2 / r1 - 10) < mp.mpf("0.01")
        # converges like a positive power of δ (at least δ^(1/2): ÷10 per factor 100 in δ)
        exact = mp.mpf(sp.N(right, 60))
        err1, err2 = abs(r1 - exact), abs(r2 - exact)
        return ok and err2 < mp.mpf("1e-3") and (err2 < mp.mpf("1e-30") or err2 < err1 / 5)


def _continuity(quantity: str, func) -> tuple[str, str]:
    status, detail = _claim(func)
    ok = status == "confirmed" and _numeric_limits_agree(quantity, 0)
    return passed(ok, detail)


@check("F continuous at k = 1", "(1.3)")
def force_continuous():
    return _continuity("force", paper.claim_force_continuous)


@check("F' continuous at k = 1", "(1.3)")
def force_derivative_continuous():
    status, detail = _claim(paper.claim_force_derivative_continuous)
    return passed(status == "confirmed" and _numeric_limits_agree("force", 1), detail)


@check("M continuous at k = 1", "(1.5)")
def moment_continuous():
    return _continuity("moment", paper.claim_moment_continuous)


@check("F = (3/8)πk + O(k²) as k -> 0", "(1.3)")
def force_small_k():
    # the paper's leading term holds; the remainder is O(k³): (F − 3πk/8)/k³ → const ≠ 0
    status, detail = _claim(paper.claim_force_small_k)
    inner, _ = an.mpmath_branches("force")
    with mp.workdps(40):
        c1, c2, c3, c4 = mp.taylor(inner, 0, 3)
        lead_ok = abs(c2 - 3 * mp.pi / 8) < mp.mpf("1e-30")
        k2_zero, k3_nonzero = abs(c3) < mp.mpf("1e-30"), abs(c4) > mp.mpf("1e-3")
    ok = status == "corrected" and lead_ok and k2_zero and k3_nonzero and abs(c1) < mp.mpf("1e-30")
    return passed(ok, detail, printed_differs=True)


@check("F = 1 - 1/(10k²) + O(1/k³) as k -> oo", "(1.3)")
def force_large_k():
    # numerically: (F − 1 + 1/(10k²))·k⁴ at k = 10⁵ is the true next coefficient, not O(k)
    status, detail = _claim(paper.claim_force_large_k)
    _, outer = an.mpmath_branches("force")
    remainder = an.series_at_infinity("force", 3) - an.series_at_infinity("force", 2)
    with mp.workdps(60):
        big = mp.mpf(10) ** 5
        scaled = (outer(big) - 1 + 1 / (10 * big**2)) * big**4
        expected = mp.mpf(sp.N(remainder * k**4, 60))
        ok = status == "corrected" and abs(scaled - expected) < mp.mpf("1e-8") and abs(expected) > 0
    return passed(ok, detail, printed_differs=True)


@check("M(0) = 3π/16 (value kept by (1.6))", "(1.5)")
def moment_at_zero():
    status, detail = _claim(paper.claim_moment_at_zero)
    inner, _ = an.mpmath_branches("moment")
    with mp.workdps(30):
        ok = status == "confirmed" and abs(inner(0) - 3 * mp.pi / 16) < mp.mpf("1e-25")
    return passed(ok, detail)


@check("M ~ 1/(5k) as k -> oo (kept by (1.6))", "(1.5)")
def moment_large_k():
    status, detail = _claim(paper.claim_moment_large_k)
    _, outer = an.mpmath_branches("moment")
    with mp.workdps(40):
        big = mp.mpf(10) ** 6
        ok = status == "confirmed" and abs(5 * big * outer(big) - 1) < mp.mpf("1e-11")
    return passed(ok, detail)


def _smoothness(quantity: str) -> tuple[str, str]:
    n = an.smoothness_class(quantity)
    orders = range(n + 2)
    exact = all(an.jump(quantity, o) == 0 for o in range(n + 1)) and an.jump(quantity, n + 1) != 0
    numeric = all(_numeric_limits_agree(quantity, o) for o in orders)
    detail = note(f"C{_sup(n)} at k = 1, not C{_sup(n + 1)}. ", *paper.singularity_note(quantity))
    # the paper states only continuity of M and C¹ of F: the sharp class is more than it says
    return passed(exact and numeric, detail, printed_differs=quantity in ("force", "moment"))


@check("smoothness class of F at k = 1", "(1.3)")
def smoothness_force():
    return _smoothness("force")


@check("smoothness class of M at k = 1", "(1.5)")
def smoothness_moment():
    return _smoothness("moment")


@check("smoothness class of M_h at k = 1", _EQUATION["moment_about_ic"])
def smoothness_moment_about_ic():
    return _smoothness("moment_about_ic")


def _series(quantity: str) -> tuple[str, str]:
    """Series at 0 (the polynomial branch) and at ∞ (6 terms), and the general term at ∞."""
    inner, outer = an.mpmath_branches(quantity)
    zero = an.series_at_zero(quantity, 6)
    at_inf = an.series_at_infinity(quantity, 7)
    six = an.series_at_infinity(quantity, 6)
    general = an.general_term_at_infinity(quantity)
    with mp.workdps(80):  # the k > 1 form loses ~3·log10(k) digits to cancellation at large k
        x = mp.mpf("0.3")
        zero_ok = abs(inner(x) - sp.lambdify(k, zero, "mpmath")(x)) < mp.mpf("1e-70")
        # remainder after 6 terms over the 7th power = the 7th coefficient + O(1/k²), at k = 10³
        big = mp.mpf(10) ** 3
        p7, c7 = sp.Poly(sp.expand((at_inf - six) * k**40), k).terms()[0]
        rem = (outer(big) - sp.lambdify(k, six, "mpmath")(big)) / big ** (p7[0] - 40)
        inf_ok = abs(rem / mp.mpf(sp.N(c7, 80)) - 1) < mp.mpf("1e-5")
    gen_ok = general is not None and sp.expand(general.partial_sum(7) - at_inf) == 0
    detail = note("at 0: ", zero, " (terminates); at ∞: ", six, " + …; general term ",
                  *((sp.Mul(general.coefficient, k**general.exponent, evaluate=False),) if general else ("none",)))
    return passed(zero_ok and inf_ok and gen_ok, detail)


@check("series of F at 0 and ∞, general term", "(1.3)")
def series_force():
    return _series("force")


@check("series of M at 0 and ∞, general term", "(1.5)")
def series_moment():
    return _series("moment")


@check("series of M_h at 0 and ∞, general term", _EQUATION["moment_about_ic"])
def series_moment_about_ic():
    return _series("moment_about_ic")
