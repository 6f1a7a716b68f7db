"""Small-μ asymptotics: the expansions symbolically, their errors against exact references.

Expected coefficients are the hand derivation (matched expansion written out on paper), not the
code's output; numeric rates are measured against two independent exact values — the
hypergeometric slip time of :mod:`similarity` and the mpmath quadrature of the raw rates of (2.6)
(:func:`slip_time_quadrature.reference_stop_time`), which are first shown to agree.
"""

from __future__ import annotations

import math

import mpmath as mp
import pytest
import sympy as sp

from contensou_sym import asymptotics as A
from contensou_sym.derive.slip_time_quadrature import reference_stop_time
from contensou_sym import similarity as S
from contensou_sym.symbols import Z_0, k, k_0, mu, q_ratio, u_0, v_0

pi = sp.pi
L = sp.log(1 + Z_0)
#: the hand derivation: τ*/u_0 = 16/(5μ) + μ c_1 + μ³ c_3 + O(μ⁵), Z_0 = 15πk_0/16
C1 = 16 * Z_0 / 35 + sp.Rational(24, 35) * L
C3 = sp.Rational(6, 245) * (6 * Z_0 / (1 + Z_0) + 4 * L + 3 * L**2 + 10 * sp.polylog(2, -Z_0))


def _zero(e) -> bool:
    return sp.simplify(sp.expand_func(A._split_logs(sp.sympify(e)))) == 0


def test_time_along_orbit():
    t = A.time_along_orbit()
    assert sp.simplify(t["dtau/du"] + (16 * mu + 15 * pi * q_ratio) / (5 * mu**2)) == 0
    assert sp.simplify(t["dtau/dv"] + (8 * mu / q_ratio + 3 * pi) / 7) == 0


def test_law_form_and_orbit_functions():
    lf = A.law_form()
    assert lf["c_v"] == -7 / (3 * pi) and lf["c_u"] == -5 / (3 * pi)
    of = A.orbit_functions()
    assert sp.simplify(of["gamma"] - sp.Rational(5, 7) * (8 + 3 * pi * k) / (16 + 15 * pi * k)) == 0
    assert sp.simplify(of["delta"] - (8 + 3 * pi * k) / 7) == 0
    assert of["gamma_0"] == sp.Rational(5, 14) and of["delta_0"] == sp.Rational(8, 7)
    assert A.z_scale() == 15 * pi / 16


def test_harmonic_sum_lemmas():
    for name, r in A.dilog_lemmas().items():
        assert sp.simplify(r) == 0, name


def test_matched_expansion_coefficients():
    c = A.stop_time_matched(3)
    assert c[-1] == sp.Rational(16, 5)
    assert _zero(c[1] - C1)
    assert _zero(c[3] - C3)


def test_exact_expansion_coefficients():
    c = A.stop_time_from_exact(3)
    assert c[-1] == sp.Rational(16, 5)
    sub = {k_0: 16 * Z_0 / (15 * pi)}
    assert _zero(c[1].subs(sub) - C1)
    assert _zero(c[3].subs(sub) - C3)


def test_agreed_coefficients_vanish_on_the_pivot_axis():
    c = A.stop_time_coefficients()
    # τ*(u_0, 0) = 16u_0/(5μ) exactly: every correction vanishes at k_0 = 0
    assert sp.limit(c[1], Z_0, 0) == 0 and sp.limit(c[3], Z_0, 0) == 0
    # c_3 ~ −(12/245) ln² Z_0 at Z_0 → ∞ (Li₂(−Z) ~ −½ ln² Z): the leading logarithm e^(−eL) − 1, e ~ μ²/7
    # (inversion Li₂(−Z) = −π²/6 − ½ln²Z − Li₂(−1/Z), the last term → 0)
    inv = c[3].subs(sp.polylog(2, -Z_0), -pi**2 / 6 - sp.log(Z_0) ** 2 / 2)
    assert sp.limit(inv / sp.log(Z_0) ** 2, Z_0, sp.oo) == sp.Rational(-12, 245)


def test_stage_solutions():
    sl = A.slip_stage()
    assert sp.simplify(sl["v_a"] - (v_0 - 7 * sp.Symbol("tau", nonnegative=True) / (3 * pi))) == 0
    assert sl["tau_1"] == 3 * pi * v_0 / 7
    pv = A.pivot_stage()
    assert pv["du/dsigma"] == sp.Rational(-5, 16)
    assert sp.simplify(pv["v exponent in u"] - 14 / (5 * mu**2)) == 0
    la = A.inner_layer()
    K = la["K"]
    assert sp.simplify(la["dK/dT"] + 7 * K / (u_0 * (8 + 3 * pi * K))) == 0
    m = A.matching()
    # the layer decays at the pivot stage's rate: 7/(8μu_0) in τ
    assert sp.simplify(m["pivot decay rate of ln v"] - 7 / (8 * mu * u_0)) == 0


def test_composite_limits():
    c1 = A.composite(1)
    assert c1["kappa"] == 5 * mu**2 / 14 and c1["lambda"] == 3 * mu**2 / 14
    v = sp.Symbol("v", positive=True)
    # τ_c at v = 0 is 3πv_0/7 + (16u_0/(5μ))(1 + Z_0)^(3μ²/14) = order-1 τ* + O(μ³)
    tstar = c1["tau"].subs(v, 0)
    order1 = A.stop_time_asymptotic(1)
    diff = sp.series((tstar - order1).subs(v_0, mu * u_0 * k_0), mu, 0, 3).removeO()
    assert sp.simplify(diff) == 0
    # pivot stage: u_c ∝ v^κ exactly and dτ_c/du_c → −16/(5μ) as v → 0
    c0 = A.composite(0)
    dt_du = (sp.diff(c0["tau"], v) / sp.diff(c0["u"], v)).subs(mu, sp.Rational(1, 10))
    assert sp.limit(sp.powsimp(sp.expand(dt_du), force=True), v, 0) == -32


# ----------------------------------------------------------------- numeric, against references

@pytest.fixture(scope="module")
def exact():
    return sp.lambdify((mu, u_0, v_0), S.stop_time(), "mpmath")


@pytest.fixture(scope="module")
def orders():
    return {n: sp.lambdify((mu, u_0, v_0), A.stop_time_asymptotic(n), "mpmath") for n in (0, 1, 2)}


def test_the_two_exact_references_agree(exact):
    # the ₂F₁ closed form and the quadrature of the raw rates of (2.6): independent
    with mp.workdps(30):
        for m_, v0 in (("0.2", "0.05"), ("0.01", "0.003")):
            a = exact(mp.mpf(m_), mp.mpf(1), mp.mpf(v0))
            b = reference_stop_time(m_, 1, v0, dps=25)
            assert abs(a - b) < mp.mpf(10) ** -22 * a


def _rel_errors(exact, f, mus, v0_of):
    out = []
    with mp.workdps(60):
        for m_ in mus:
            M = mp.mpf(m_)
            V0 = v0_of(M)
            ref = exact(M, mp.mpf(1), V0)
            out.append(float(abs(f(M, mp.mpf(1), V0) - ref) / ref))
    return out


@pytest.mark.parametrize("k0", ["0.3", "3"])
@pytest.mark.parametrize("n", [0, 1, 2])
def test_error_rate_at_fixed_k0(exact, orders, n, k0):
    mus = ["1e-2", "1e-3", "1e-4"]
    errs = _rel_errors(exact, orders[n], mus, lambda M: M * mp.mpf(k0))
    for e1, e2 in zip(errs, errs[1:]):
        slope = math.log10(e1 / e2)  # per decade of μ
        assert abs(slope - (2 * n + 2)) < 0.02, (n, k0, errs)


@pytest.mark.parametrize("n", [0, 1, 2])
def test_error_rate_at_fixed_ratio(exact, orders, n):
    # v_0 = u_0: k_0 = 1/μ → ∞, the gauge is μ^(2n+2) ln^(n+1)(1/μ) (relative)
    mus = ["1e-3", "1e-4", "1e-5"]
    errs = _rel_errors(exact, orders[n], mus, lambda M: mp.mpf(1))
    scaled = [e / (float(m_) ** (2 * n + 2) * math.log(1 / float(m_)) ** (n + 1)) for e, m_ in zip(errs, mus)]
    assert max(scaled) / min(scaled) < 1.35, (n, errs, scaled)
    # and it is not a pure power: without the logarithm the slope is visibly below 2n + 2
    assert math.log10(errs[0] / errs[-1]) / 2 < 2 * n + 2 - 0.05


def test_fixed_ratio_gauges_leading_logs():
    g = A.fixed_ratio_gauges()
    assert g["mu^-1 ell^0"] == sp.Rational(16, 5)
    assert sp.simplify(g["mu^1 ell^1"] - sp.Rational(24, 35)) == 0
    assert sp.simplify(g["mu^3 ell^2"] + sp.Rational(12, 245)) == 0


def test_exact_law_terms():
    e = A.exact_law_stop_time()
    for law in ("pade", "exact"):
        assert e[law]["pivot coefficient (of u0/mu)"] == sp.Rational(16, 5)
        assert e[law]["slip coefficient (of v0)"] == 3 * pi / 7
    assert e["pade"]["log coefficient A"] == sp.Rational(24, 35)
    assert e["exact"]["log coefficient A"] == sp.Rational(-16, 35)
    assert e["pade"]["Psi'(0)"] == 9 * pi / 14 and e["exact"]["Psi'(0)"] == -3 * pi / 7
    hand = 6 * k_0**2 / 7 - 3 * pi * k_0 / 7 + sp.Rational(8, 7) * sp.log(1 - k_0**2 / 4)
    hand_pade = sp.Rational(24, 35) * sp.log(1 + 15 * pi * k_0 / 16)
    for law, h in (("exact", hand), ("pade", hand_pade)):
        d = e[law]["Psi(k0), k0<=1"] - h  # equal derivative and equal value at 0
        assert sp.simplify(sp.diff(d, k_0)) == 0 and sp.simplify(d.subs(k_0, 0)) == 0, law


def test_exact_law_against_quadrature():
    # τ* under (1.3)/(1.5) by quadrature vs 16u_0/(5μ) + 3πv_0/7 + μu_0Ψ(k_0): the error is O(μ³)
    psi = sp.lambdify(k_0, A.exact_law_stop_time()["exact"]["Psi(k0), k0<=1"], "mpmath")
    errs = []
    with mp.workdps(20):
        for m_ in ("0.02", "0.005"):
            M, K0 = mp.mpf(m_), mp.mpf("0.5")
            ref = reference_stop_time(M, 1, M * K0, dps=18, law="exact")
            approx = 16 / (5 * M) + 3 * mp.pi * M * K0 / 7 + M * psi(K0)
            errs.append(abs(ref - approx))
            # the Padé-law slip time differs at O(μ): Ψ_pade(0.5) − Ψ_exact(0.5) ≈ 1.27
            assert abs(ref - (16 / (5 * M) + 3 * mp.pi * M * K0 / 7 + M * mp.mpf(24) / 35 * mp.log(1 + 15 * mp.pi * K0 / 16))) > M
    assert errs[1] < float(errs[0]) / 40  # ratio 64 for O(μ³)
    assert errs[0] < mp.mpf("0.02") ** 3 * 10


def test_psi_quadrature_reproduces_the_pade_closed_form():
    with mp.workdps(30):
        for k0 in ("0.3", "5", "1e4"):
            K0 = mp.mpf(k0)
            assert abs(A.psi(K0, "pade") - mp.mpf(24) / 35 * mp.log(1 + 15 * mp.pi * K0 / 16)) < mp.mpf(10) ** -25
        A_, B = A.psi_large_k0("pade")
        assert A_ == sp.Rational(24, 35)
        assert abs(B - mp.mpf(24) / 35 * mp.log(15 * mp.pi / 16)) < mp.mpf(10) ** -25


def test_exact_law_psi_at_large_k0():
    A_, B = A.psi_large_k0("exact")
    assert A_ == sp.Rational(-16, 35)
    with mp.workdps(30):
        for k0 in (mp.mpf(10) ** 5,):
            # Ψ − (A ln k0 + B) = O(1/k0)
            assert abs(A.psi(k0, "exact") - (mp.mpf(-16) / 35 * mp.log(k0) + B)) < 10 / k0


def test_exact_law_beyond_k_equal_1():
    # k0 = 5: the orbit crosses k = 1, where the exact law changes branch
    M, K0 = mp.mpf("0.01"), 5
    with mp.workdps(15):
        ref = reference_stop_time(M, 1, M * K0, dps=12, law="exact")
        lead = 16 / (5 * M) + 3 * mp.pi * M * K0 / 7
        assert abs(ref - (lead + M * A.psi(K0, "exact", dps=15))) < M**3
        assert abs(ref - (lead + M * A.psi(K0, "pade", dps=15))) > M  # the Padé O(μ) term is wrong here
