"""The uniform-pressure law (contact, uniform, reference, numeric) and the sliding–spinning disk."""

from __future__ import annotations

import inspect

import numpy as np
import pytest
import sympy as sp
from mpmath import mp, mpf

from contensou_sym import analysis, codegen, contact, reference, uniform
from contensou_sym import numeric
from contensou_sym.calculus import DerivationError, _on_the_curve, elliptic_antiderivative, is_zero
from contensou_sym.numeric import uniform as nu
from contensou_sym.symbols import N, k, theta

NAMES = contact.QUANTITIES


# ---------------------------------------------------------------- symbolic ---------------------

def test_hertz_is_the_default():
    """The Hertz results themselves are tested in test_contact.py (unchanged)."""
    for fn in (contact.force, contact.moment, contact.moment_about_ic, contact.quantity, contact.branches,
               reference.force, reference.moment, numeric.force, numeric.moment):
        assert inspect.signature(fn).parameters["pressure"].default == "hertz"


def test_normalisation_and_symmetry():
    assert sp.simplify(contact.normal_load("uniform") - N) == 0
    assert contact.transverse_force("uniform") == 0


@pytest.mark.parametrize("side", [0, 1])
def test_moment_about_ic_is_moment_plus_k_force(side):
    F, M, Mh = (contact.branches(n, "uniform")[side] for n in NAMES)
    assert is_zero(sp.expand(Mh - M - k * F))


def test_force_matches_the_printed_formula_of_farkas_et_al():
    """Farkas et al. (2003) print F = (4/3π)[(1+ε²)E(ε) − (1−ε²)K(ε)]/ε for ε < 1 (modulus ε,
    i.e. parameter ε²); compared, not used."""
    printed = sp.Rational(4, 3) / sp.pi * ((1 + k**2) * sp.elliptic_e(k**2) - (1 - k**2) * sp.elliptic_k(k**2)) / k
    assert sp.simplify(contact.branches("force", "uniform")[0] - printed) == 0


def test_elliptic_antiderivative_refuses_other_forms():
    m = sp.Symbol("m", positive=True)
    with pytest.raises(DerivationError):
        elliptic_antiderivative(sp.cos(theta) / (1 - m * sp.sin(theta) ** 2), theta, m)
    with pytest.raises(DerivationError):  # odd in sin θ
        elliptic_antiderivative(sp.sin(theta) * sp.sqrt(1 - m * sp.sin(theta) ** 2), theta, m)


def test_elliptic_check_can_fail():
    """The exact zero test of the antiderivative check tells a wrong derivative from a right one."""
    m = sp.Symbol("m", positive=True)
    root = sp.sqrt(1 - m * sp.sin(theta) ** 2)
    good = sp.diff(sp.elliptic_e(theta, m), theta) - root
    bad = sp.diff(sp.elliptic_e(theta, m) + sp.sin(theta) * root, theta) - root
    assert _on_the_curve(good, theta, m)[0] == 0
    assert _on_the_curve(bad, theta, m)[0] != 0


def test_elliptic_reduction_by_quadrature():
    m = sp.Symbol("m", positive=True)
    integrand = sp.cos(theta) ** 4 / sp.sqrt(1 - m * sp.sin(theta) ** 2)
    G = elliptic_antiderivative(integrand, theta, m)
    value = sp.lambdify(m, G.subs(theta, sp.pi / 2) - G.subs(theta, 0), "mpmath")
    f = sp.lambdify((theta, m), integrand, "mpmath")
    with mp.workdps(40):
        mm = mpf("0.37")
        assert abs(value(mm) - mp.quad(lambda t: f(t, mm), [0, mp.pi / 2])) < mpf("1e-35")


def test_limits_are_exact():
    L = uniform.limits("uniform")
    assert (L["dF0"], L["M0"], L["F_inf"], L["kM_inf"]) == (1, sp.Rational(2, 3), 1, sp.Rational(1, 4))
    assert sp.simplify(L["F1"] - 8 / (3 * sp.pi)) == 0 and sp.simplify(L["M1"] - 8 / (9 * sp.pi)) == 0
    assert uniform.disk_thresholds("uniform") == (sp.Rational(1, 4), sp.Rational(2, 3))


def test_limits_against_the_reference():
    L = uniform.limits("uniform")
    with mp.workdps(40):
        tiny, huge = mpf("1e-15"), mpf("1e15")
        assert abs(reference.force(tiny, 40, "uniform") / tiny - mpf(sp.N(L["dF0"], 45))) < mpf("1e-25")
        assert abs(reference.moment(0, 40, "uniform") - mpf(sp.N(L["M0"], 45))) < mpf("1e-35")
        assert abs(reference.moment(huge, 40, "uniform") * huge - mpf(sp.N(L["kM_inf"], 45))) < mpf("1e-25")
        assert abs(reference.force(1, 40, "uniform") - mpf(sp.N(L["F1"], 45))) < mpf("1e-35")
        assert abs(reference.moment(1, 40, "uniform") - mpf(sp.N(L["M1"], 45))) < mpf("1e-35")


def test_series_coefficients():
    """Series of the closed forms against the reference at a small and a large k."""
    F0 = sp.lambdify(k, uniform.series_at_zero("force", 12), "mpmath")
    Minf = sp.lambdify(uniform.w, uniform.series_at_infinity("moment", 12), "mpmath")
    with mp.workdps(40):
        kk = mpf("1e-3")
        assert abs(F0(kk) - reference.force(kk, 40, "uniform")) < kk**12
        kk = mpf("1e3")
        assert abs(Minf(1 / kk) - reference.moment(kk, 40, "uniform")) < kk**-12


@pytest.mark.parametrize("name, order, coeff", [("force", 2, 2 / sp.pi), ("moment", 2, -2 / sp.pi),
                                                ("moment_about_ic", 3, 2 / sp.pi)])
def test_logarithmic_singularity_at_one(name, order, coeff):
    """d^jX/dk^j = c ln|k − 1| + O(1): the exact c against mpmath differences of the closed form."""
    s = uniform.smoothness_at_one(name)
    assert s["order"] == order and s["continuous_derivatives"] == order - 1
    assert all(sp.simplify(c - coeff) == 0 for c in s["log_coefficients"])
    X = uniform.mpmath_law(name)
    with mp.workdps(60):
        c = mpf(sp.N(coeff, 60))
        for sign in (-1, 1):
            d1, d2 = mpf("1e-8"), mpf("1e-10")
            D1 = mp.diff(X, 1 + sign * d1, order, h=d2 / 100)
            D2 = mp.diff(X, 1 + sign * d2, order, h=d2 / 1000)
            slope = (D2 - D1) / (mp.log(d2) - mp.log(d1))
            assert abs(slope - c) < mpf("1e-6")
    with mp.workdps(40):  # the continuous derivatives: left and right limits agree
        for j, value in enumerate(s["limits"]):
            for sign in (-1, 1):
                got = mp.diff(X, 1 + sign * mpf("1e-20"), j, h=mpf("1e-24")) if j else X(1 + sign * mpf("1e-20"))
                assert abs(got - mpf(sp.N(value, 40))) < mpf("1e-12")


# ---------------------------------------------------------------- reference agreement ----------

@pytest.mark.parametrize("kk", ["0", "1e-12", "0.3", "1-1e-10", "1", "1+1e-10", "2.5", "1e8"])
def test_reference_agrees_with_closed_forms(kk):
    with mp.workdps(200):
        x = mpf(1) + (-1 if "-" in kk else 1) * mpf("1e-10") if kk.startswith("1") and len(kk) > 5 else mpf(kk)
        for name in NAMES:
            got = getattr(reference, name)(x, 40, "uniform")
            if x == 0:
                exact = 0 if name == "force" else mpf(2) / 3
            else:
                exact = uniform.mpmath_law(name)(x)
            err = abs(got - exact) if exact == 0 else abs(got / exact - 1)
            assert err < mpf("1e-32"), (name, kk, err)


def test_reference_pure_sliding():
    assert reference.force("inf", 30, "uniform") == 1 and reference.moment("inf", 30, "uniform") == 0


# ---------------------------------------------------------------- the disk ---------------------

def test_disk_rates():
    _, _, dk = uniform.disk_rates()
    assert dk.has(uniform.kappa2)


def _reference_terminal_ratio(kappa2, dps=36):
    """k* from the reference's quadrature alone: a secant root of κ²F − kM."""
    with mp.workdps(dps):
        return mp.findroot(lambda x: kappa2 * reference.force(x, dps, "uniform")
                           - x * reference.moment(x, dps, "uniform"), (mpf("0.65"), mpf("0.66")),
                           solver="secant", tol=mpf(10) ** (-2 * dps + 10))


def test_terminal_ratio_uniform_disk_reproduces_the_published_value():
    ks = analysis.disk_terminal_ratio(sp.Rational(1, 2), "uniform", dps=32)
    assert round(float(ks), 3) == 0.653  # Farkas et al. PRL 90, 248302 (2003): 0.653
    with mp.workdps(40):
        ref = _reference_terminal_ratio(mpf(1) / 2)
        assert abs(ks / ref - 1) < mpf("1e-30")


@pytest.mark.parametrize("kap", [0.25 + 1e-12, 0.25 + 1e-8, 0.2501, 0.26, 0.3, 0.4, 0.5, 0.6, 0.66,
                                 0.6666, 2 / 3 - 1e-8, 2 / 3 - 1e-12])
def test_numeric_terminal_ratio(kap):
    with mp.workdps(40):
        exact = uniform.disk_terminal_ratio(kap, dps=30)
        assert abs(mpf(numeric.disk_terminal_ratio(kap)) / exact - 1) < mpf("1e-14")


def test_regimes():
    assert numeric.disk_terminal_ratio(2 / 3) == 0.0 and numeric.disk_terminal_ratio(1.0) == 0.0
    assert numeric.disk_terminal_ratio(0.25) == np.inf and numeric.disk_terminal_ratio(0.1) == np.inf
    assert uniform.disk_terminal_ratio(1) is sp.S.Zero and uniform.disk_terminal_ratio(sp.Rational(1, 5)) is sp.oo
    # k M / F decreases strictly from 2/3 to 1/4: one fixed point for each κ² in between
    ks = np.geomspace(1e-4, 1e4, 400)
    r = ks * nu.moment(ks) / nu.force(ks)
    assert np.all(np.diff(r) < 0) and abs(r[0] - 2 / 3) < 1e-7 and abs(r[-1] - 0.25) < 1e-7


def test_thin_ring_terminal_ratio_is_one():
    assert uniform.ring_terminal_ratio() == 1
    F_int, M_int = (sp.lambdify((uniform.psi, k), e, "mpmath") for e in uniform.ring_law_integrands())
    with mp.workdps(30):
        def g(kk):
            return mp.quad(lambda p: F_int(p, kk) - kk * M_int(p, kk), [0, mp.pi, 2 * mp.pi])
        assert g(mpf("0.5")) < 0 < g(mpf(2))
        # F(0) = 0, M(0) = 1, F(∞) = 1: the ring's own limits, by quadrature
        assert abs(mp.quad(lambda p: M_int(p, 0), [0, 2 * mp.pi]) - 1) < mpf("1e-25")


# ---------------------------------------------------------------- numeric law ------------------

def test_numeric_law_ulps():
    """≤ 3 ulp against the closed forms in mpmath at 80 digits, k = 1 ± 2^−j included."""
    rng = np.random.default_rng(7)
    j = np.arange(1, 53)
    ks = np.concatenate([np.geomspace(1e-6, 1e6, 60), rng.uniform(0, 3, 60), rng.uniform(0.8, 1.25, 60),
                         1 + 2.0**-j, 1 - 2.0**-np.arange(1, 54), [0.85, np.nextafter(0.85, 1), 1.2,
                         np.nextafter(1.2, 0), 1.0, np.nextafter(1.0, 0), np.nextafter(1.0, 2)]])
    for name in NAMES:
        got = getattr(numeric, name)(ks, pressure="uniform")
        X = uniform.mpmath_law(name)
        with mp.workdps(80):
            for kk, g in zip(ks, got):
                exact = X(mpf(float(kk)))
                assert abs(mpf(float(g)) - exact) <= 3 * np.spacing(float(exact)), (name, kk)


def test_agm_steps_is_the_convergence_count():
    """The step count converges for the smallest 1 − m, and more are needed for a smaller one."""
    n = uniform.agm_steps()
    assert uniform.agm_steps(sp.Rational(1, 2**53), bits=200) > n


def test_numeric_law_limits():
    assert numeric.force(0.0, pressure="uniform") == 0.0 and numeric.force(np.inf, pressure="uniform") == 1.0
    assert numeric.moment(0.0, pressure="uniform") == 2 / 3 and numeric.moment(np.inf, pressure="uniform") == 0.0
    assert numeric.moment_about_ic(np.inf, pressure="uniform") == np.inf
    assert numeric.friction(1.0, pressure="uniform")[0] == float(8 / (3 * np.pi))


def test_generated_file_is_current():
    assert codegen.is_current("numeric/_uniform_generated.py"), "stale: run `contensou-sym regenerate`"


# ---------------------------------------------------------------- bad input --------------------

@pytest.mark.parametrize("call", [
    lambda: contact.force("flat"),
    lambda: contact.quantity("moment", ["uniform"]),
    lambda: reference.force(0.5, 30, "flat"),
    lambda: numeric.force(0.5, pressure="flat"),
    lambda: numeric.disk_terminal_ratio(0.5, pressure="flat"),
])
def test_bad_pressure(call):
    with pytest.raises(ValueError, match="pressure"):
        call()


@pytest.mark.parametrize("value", [-0.5, 0.0, float("nan"), float("inf"), "half", True])
def test_bad_kappa2(value):
    with pytest.raises(ValueError, match="kappa2"):
        numeric.disk_terminal_ratio(value)
    with pytest.raises(ValueError, match="kappa2"):
        uniform.disk_terminal_ratio(value)


def test_kappa2_must_be_a_scalar():
    with pytest.raises(ValueError, match="kappa2 must be a scalar"):
        numeric.disk_terminal_ratio([0.5, 0.6])


def test_bad_k():
    with pytest.raises(ValueError, match="k"):
        numeric.force(-1.0, pressure="uniform")
