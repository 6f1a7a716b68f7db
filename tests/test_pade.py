"""The fits (1.4), (1.6): coefficients from their conditions, what they keep, their errors.

The error maxima of :func:`pade.error_report` (findroot on e' of the derived closed forms) are
checked against an independent evaluation: the *printed* (1.3), (1.5) (transcribed in
:mod:`paper`, confirmed equal to the derivation by the errata), evaluated by mpmath on a dense
grid of its own and maximised by mpmath's numerical derivative.
"""

from __future__ import annotations

import mpmath as mp
import pytest
import sympy as sp

from contensou_sym import contact, pade, paper, reference
from contensou_sym.symbols import k


def test_force_pade_has_the_slope_and_limit_of_the_exact_force():
    F_in, F_out = contact.branches("force")
    fit = pade.force_pade()
    assert sp.simplify(sp.diff(fit, k).subs(k, 0) - sp.diff(F_in, k).subs(k, 0)) == 0
    assert sp.limit(fit, k, sp.oo) == sp.limit(F_out, k, sp.oo) == 1
    # ... and it is of the form alpha k/(1 + beta k), i.e. the printed (1.4)
    num, den = sp.fraction(sp.cancel(fit))
    assert sp.degree(num, k) == 1 and sp.degree(den, k) == 1 and num.subs(k, 0) == 0
    assert sp.simplify(fit - 3 * sp.pi * k / (8 + 3 * sp.pi * k)) == 0


def test_moment_pade_has_the_value_and_decay_of_the_exact_moment():
    M_in, M_out = contact.branches("moment")
    fit = pade.moment_pade()
    assert sp.simplify(fit.subs(k, 0) - M_in.subs(k, 0)) == 0
    assert sp.simplify(sp.limit(k * fit, k, sp.oo) - sp.limit(k * M_out, k, sp.oo)) == 0
    assert sp.simplify(fit - 3 * sp.pi / (16 + 15 * sp.pi * k)) == 0


def test_pade_conditions_are_exact_numbers():
    c = pade.pade_conditions()
    assert c == {"F'(0)": 3 * sp.pi / 8, "F(oo)": 1, "M(0)": 3 * sp.pi / 16, "kM(oo)": sp.Rational(1, 5)}


def test_preserved_properties_of_the_fits():
    pf = pade.preserved_properties(pade.force_pade(), "force")
    assert [pf[p][2] for p in pade.PROPERTY_NAMES] == [True, True, True, False]
    assert sp.simplify(pf["next term at ∞"][1] + 8 / (3 * sp.pi)) == 0  # 1 − 8/(3πk) + …, exact: no 1/k
    pm = pade.preserved_properties(pade.moment_pade(), "moment")
    assert [pm[p][2] for p in pade.PROPERTY_NAMES] == [True, False, True, False]
    assert pm["slope at 0"][0] == 0


def _independent(name: str, kind: str):
    """(e, e') from the printed (1.3)/(1.5) and the printed fits: sympy diff, mpmath values."""
    lo, hi = paper.printed_force() if name == "force" else paper.printed_moment()
    fit = (paper.printed_force_pade()[0] / paper._s.N / paper._s.f if name == "force"
           else paper.printed_moment_pade()[1].subs(paper._s.v, k * paper._s.eps * paper._s.omega)
           / (paper._s.N * paper._s.f * paper._s.eps))
    errs = [fit / F - 1 if kind == "rel" else fit - F for F in (lo, hi)]
    e_lo, e_hi = (sp.lambdify(k, x, "mpmath") for x in errs)
    d_lo, d_hi = (sp.lambdify(k, sp.diff(x, k), "mpmath") for x in errs)

    def pick(f_lo, f_hi):
        def g(x):
            with mp.workdps(mp.mp.dps + 10 + int(4 * max(0, mp.log10(max(x, 1))))):
                x = mp.mpf(x)
                return +(f_lo(x) if x <= 1 else f_hi(x))
        return g
    return pick(e_lo, e_hi), pick(d_lo, d_hi)


@pytest.mark.parametrize("name,kind", [("force", "rel"), ("force", "abs"), ("moment", "rel"), ("moment", "abs")])
def test_error_maxima_against_an_independent_dense_evaluation(name, kind):
    rep = pade.paper_fit_errors()[name, kind]
    e, de = _independent(name, kind)
    with mp.workdps(30):
        # a dense grid (log-spaced 1e-4 … 1e4, 25 a decade, plus steps of 0.01 on [0.05, 3])
        # never beats the maximum
        grid = [mp.mpf(10) ** (mp.mpf(i) / 25) for i in range(-100, 101)]
        grid += [mp.mpf(i) / 100 for i in range(5, 301)]
        worst = max(abs(e(x)) for x in grid)
        assert worst <= abs(rep.value) * (1 + mp.mpf(10) ** -20)
        assert worst >= abs(rep.value) * (1 - mp.mpf(10) ** -4)  # and the grid sees it
        # the location: root of the independent derivative, bracketed by the dense grid's best
        # point and its neighbours, to 8+ digits
        i = max(range(len(grid)), key=lambda j: abs(e(grid[j])))
        x_star = mp.findroot(de, (grid[i] * (1 - mp.mpf(1) / 50), grid[i] * (1 + mp.mpf(1) / 50)),
                             solver="anderson")
        assert abs(x_star - rep.k) < mp.mpf(10) ** -9 * rep.k
        assert abs(e(x_star) - rep.value) < mp.mpf(10) ** -12 * abs(rep.value)


def test_the_fits_underestimate_by_tens_of_percent():
    errs = pade.paper_fit_errors()
    assert -0.40 < errs["force", "rel"].value < -0.39
    assert -0.47 > errs["moment", "rel"].value > -0.48
    assert all(rep.value < 0 for rep in errs.values())


def test_error_report_bad_arguments():
    with pytest.raises(ValueError, match="kind"):
        pade.error_report(pade.force_pade(), "force", kind="squared")
    with pytest.raises(ValueError, match="quantity"):
        pade.error_report(pade.force_pade(), "torque")


def test_exact_value_keeps_its_digits_at_large_k():
    # F = 1 − 1/(10k²) − 3/(280k⁴) − …; the closed form cancels ~2·log10 k digits
    with mp.workdps(40):
        x = mp.mpf(10) ** 6
        series = 1 - 1 / (10 * x**2) - mp.mpf(3) / (280 * x**4)
        assert abs(pade.exact_value("force", x, 30) - series) < mp.mpf(10) ** -30
        m_series = 1 / (5 * x) + 1 / (70 * x**3)
        assert abs(pade.exact_value("moment", x, 30) / m_series - 1) < mp.mpf(10) ** -25


@pytest.mark.parametrize("kk", ["0.5", "2.5", "1e6"])
def test_exact_value_has_its_digits_whatever_the_callers_precision(kk):
    """exact_value(…, dps=40) called at mpmath's default 15 digits still carries 40 digits: against
    the series F = 1 − 1/(10k²) − 3/(280k⁴) − … at k = 1e6, and against the first-principles 2-D
    quadrature of reference.py (eq. 1.1) at 0.5 and 2.5."""
    with mp.workdps(15):
        low = pade.exact_value("force", kk, 40)
    with mp.workdps(60):
        x = mp.mpf(kk)
        want = (1 - 1 / (10 * x**2) - mp.mpf(3) / (280 * x**4) if x > 1e5
                else reference.force(kk, 45))
        assert abs(low / want - 1) < mp.mpf(10) ** -38
