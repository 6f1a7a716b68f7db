"""reference.stop_time / trajectory under the exact law (1.3)/(1.5), and the law switch.

The exact-law sphere of :mod:`contensou_sym.reference` is checked against things it does not use:
the 2-D quadrature of the model (for its fast θ-densities), the derived closed forms of F and M
(at large k), the Taylor-series Padé solver of the same module (by driving the exact-law ODE
machinery with the Padé law), the slow mpmath quadratures of :func:`similarity.law_stop_time`,
and properties the motion must have (scaling, the semigroup property τ*(u(τ₁), v(τ₁)) = τ* − τ₁,
the unit rate of the remaining time, the axes, the end-of-slip exponents).
"""

from __future__ import annotations

import importlib
import math
from fractions import Fraction

import mpmath as mp
import pytest

from contensou_sym import reference as ref
from contensou_sym.reference import collocation, series, theta_rule

checks = importlib.import_module("contensou_sym.verification.checks.03_reference")


def rel(a, b):
    with mp.workdps(80):
        return abs(mp.mpf(a) - mp.mpf(b)) / abs(mp.mpf(b))


# ---------------------------------------------------------------- the fast θ-quadrature of F, M

@pytest.mark.parametrize("k", ["0", "0.3", "1", "1.7", "50"])
def test_theta_densities_agree_with_the_2d_quadrature(k):
    """F, M from the 1-D θ-integrals of the chord moments against the 2-D tanh-sinh of the model."""
    F2, M2 = ref.force(k, 35), ref.moment(k, 35)
    with mp.workdps(45):
        F1, M1 = theta_rule.law(mp.mpf(k), theta_rule.theta_rule(mp.mp.prec))
        assert abs(M1 - M2) <= mp.mpf("1e-28") * M2
        if k == "0":
            assert F1 == 0 and abs(F2) <= mp.mpf("1e-33")
        else:
            assert abs(F1 - F2) <= mp.mpf("1e-28") * F2


@pytest.mark.parametrize("k", ["0.999999", "1.000001", "1e12"])
def test_theta_quadrature_keeps_all_digits_near_k_1_and_at_large_k(k):
    """Where F and M are nearly singular (k ≈ 1) or small against their parts (M ~ 1/(5k) at k = 1e12):
    dps digits, against the 2-D quadrature (whose exact chord sums absorb the cancellation)."""
    F2, M2 = ref.force(k, 35), ref.moment(k, 35)
    with mp.workdps(42):
        F1, M1 = theta_rule.law(mp.mpf(k), theta_rule.theta_rule(mp.mp.prec))
    assert rel(F1, F2) <= mp.mpf("1e-33") and rel(M1, M2) <= mp.mpf("1e-33")


@pytest.mark.slow
@pytest.mark.parametrize("k", ["0.999999", "1.000001", "1e6", "1e12", "1e20"])
def test_theta_quadrature_keeps_all_digits_where_the_closed_forms_cancel(k):
    """The same against the derived closed forms (1.3)/(1.5), evaluated with the extra digits their
    cancellation needs (F → 1 − 1/(10k²), M → 1/(5k)), at dps 30 and 45."""
    for dps in (30, 45):
        with mp.workdps(dps + 12):
            F, M = theta_rule.law(mp.mpf(k), theta_rule.theta_rule(mp.mp.prec))
        for value, quantity in ((F, "force"), (M, "moment")):
            exact = checks.closed_form_value(quantity, k, dps + 5)
            assert rel(value, exact) <= mp.mpf(10) ** -(dps + 2), (k, quantity, dps)


def test_limits_from_the_same_rule():
    """F(∞) = 1 (the normal load), lim kM = 1/5, M(0) = 3π/16: the axes use these."""
    with mp.workdps(52):
        rule = theta_rule.theta_rule(mp.mp.prec)
        F_inf, kM_inf = theta_rule.law_limits(rule)
        M0 = theta_rule.law(mp.mpf(0), rule)[1]
        assert abs(F_inf - 1) <= mp.mpf("1e-50") and abs(kM_inf - mp.mpf(1) / 5) <= mp.mpf("1e-50")
        assert abs(M0 - 3 * mp.pi / 16) <= mp.mpf("1e-50")
        assert abs(F_inf - ref.normal_load(40)) <= mp.mpf("1e-38")
        # the approach to the limits, by the quadrature at finite k
        k = mp.mpf(10) ** 8
        F, M = theta_rule.law(k, rule)
        assert abs((1 - F) * 10 * k**2 - 1) <= mp.mpf("1e-10")
        assert abs(k * M * 5 - 1) <= mp.mpf("1e-10")


def test_polynomial_branch_coefficients_reproduce_the_law():
    """The tail's k-coefficients (θ-integrals of the densities' coefficients) against the rule at k."""
    with mp.workdps(52):
        rule = theta_rule.theta_rule(mp.mp.prec)
        f1, f3, m0, m2, m4 = theta_rule.law_coefficients(rule)
        for k in (mp.mpf("0.01"), mp.mpf("0.4"), mp.mpf(1)):
            F, M = theta_rule.law(k, rule)
            assert abs(F - (f1 * k + f3 * k**3)) <= mp.mpf("1e-48")
            assert abs(M - (m0 + m2 * k**2 + m4 * k**4)) <= mp.mpf("1e-48")


def test_uncertified_quadrature_raises(monkeypatch):
    with mp.workdps(52):
        rule = theta_rule.ThetaRule(mp.mp.prec)
        rule.e2m = mp.mpf(1)        # pretend the error bound of M on k > 1 were large
        with pytest.raises(ref.QuadratureError, match="error bound"):
            theta_rule.law(mp.mpf(3), rule)
        theta_rule.law(mp.mpf("0.5"), rule)  # the k ≤ 1 branch is unaffected


# ---------------------------------------------------------------- the ODE machinery, driven by the Padé law

def _pade_law(k, rule):
    return 3 * mp.pi * k / (8 + 3 * mp.pi * k), 3 * mp.pi / (16 + 15 * mp.pi * k)


def _pade_tail(self, digits):
    """The tail series of ExactSlip for the Padé law: F/k = 3π/(8 + 3πk), M = 3π/(16 + 15πk)."""
    mu, n = self.mu, int(digits / 0.5) + 20
    Fk = [c * 3 * mp.pi for c in series.s_recip([mp.mpf(8), 3 * mp.pi] + [mp.mpf(0)] * (n - 2))]
    M = [c * 3 * mp.pi for c in series.s_recip([mp.mpf(16), 15 * mp.pi] + [mp.mpf(0)] * (n - 2))]
    rP = series.s_recip([7 * f - 5 * mu**2 * m for f, m in zip(Fk, M)])
    al = [5 * mu**2 * c for c in series.s_mul(M, rP)]
    be = [3 * mp.pi * mu * c for c in rP]
    t = []
    for j in range(n):
        t.append((be[j] - mp.fsum(al[i] * t[j - i] for i in range(1, j + 1))) / (j + al[0]))
    self.t_ser, self.al_ser, self.be_ser = t, al, be


@pytest.mark.parametrize("mu, u0, v0", [(0.05, 1.0, 1.0), (0.9, 0.2, 3.0)])
def test_collocation_with_the_pade_law_reproduces_the_taylor_solver(monkeypatch, mu, u0, v0):
    """The general system du/dτ = −(5μ/3π)M, dv/dτ = −(7/3π)F with the Padé F, M is (2.6); the exact-law
    collocation solver run on it must give the Padé Taylor-series solver's τ* and trajectory."""
    pade_T = ref.stop_time(mu, u0, v0, law="pade", dps=30)
    with mp.workdps(40):
        tau1 = pade_T * mp.mpf("0.37")
    pade_uv = ref.trajectory(mu, u0, v0, tau1, law="pade", dps=30)
    monkeypatch.setattr(collocation, "law", _pade_law)
    monkeypatch.setattr(collocation.ExactSlip, "_tail_series", _pade_tail)
    with mp.workdps(42):
        sol = collocation.ExactSlip(mp.mpf(mu), mp.mpf(u0), mp.mpf(v0), 38)
        assert rel(sol.stop, pade_T) <= mp.mpf("1e-29")
        u, v, _ = sol.at_time(mp.mpf(tau1))
    assert rel(u, pade_uv[0]) <= mp.mpf("1e-28") and rel(v, pade_uv[1]) <= mp.mpf("1e-28")


def test_general_rates_are_the_pade_system_for_the_pade_law():
    """The comment's consistency statement, at a few points."""
    with mp.workdps(40):
        for mu, u, v in ((mp.mpf("0.3"), mp.mpf(2), mp.mpf("0.7")), (mp.mpf(1), mp.mpf("0.01"), mp.mpf(5))):
            F, M = _pade_law(v / (mu * u), None)
            du, dv = -5 * mu / (3 * mp.pi) * M, -7 / (3 * mp.pi) * F
            assert abs(du + 5 * mu**2 * u / (16 * mu * u + 15 * mp.pi * v)) < mp.mpf("1e-38")
            assert abs(dv + 7 * v / (8 * mu * u + 3 * mp.pi * v)) < mp.mpf("1e-38")


# ---------------------------------------------------------------- τ* under the exact law

@pytest.mark.parametrize("mu, u0, v0", [(0.7, 0.3, 2.5), (1e-4, 1e-3, 1e3), (1.0, 1e3, 1e-3)])
def test_stop_time_is_a_rounding_of_the_higher_precision_value(mu, u0, v0):
    lo, hi = ref.stop_time(mu, u0, v0, dps=30), ref.stop_time(mu, u0, v0, law="exact", dps=40)
    assert rel(lo, hi) <= mp.mpf("1e-29")


def test_far_range_in_closed_form_matches_the_collocation():
    """k_0 = 1e25: beyond k_far at dps 30 (frozen rates), inside the collocation range at dps 40."""
    lo, hi = ref.stop_time(0.4, 1, 0.4e25, dps=30), ref.stop_time(0.4, 1, 0.4e25, dps=40)
    assert rel(lo, hi) <= mp.mpf("1e-29")


def test_huge_k0_costs_no_more_and_tends_to_pure_slip():
    """k_0 = 3e59 and 3e199: beyond k_far the rates are frozen, the cost is that of k_0 = k_far; and
    τ* = 3πv_0/7 (1 + O(k_0^(−1−e))) to all digits."""
    for v0 in ("1e60", "1e200"):
        with mp.workdps(40):
            slip = 3 * mp.pi * mp.mpf(v0) / 7
        assert rel(ref.stop_time(0.3, 1, v0, dps=20), slip) <= mp.mpf("1e-19")
    with mp.workdps(32):
        counts = [collocation.exact_slip(mp.mpf("0.3"), mp.mpf(1), mp.mpf(v0), 28).evaluations
                  for v0 in ("1e60", "1e200")]
    assert counts[0] == counts[1]


@pytest.mark.slow
@pytest.mark.parametrize("mu, u0, v0", [(0.5, 1.0, 1.0), (1.0, 1.0, 0.5)])
def test_stop_time_agrees_with_the_derivation_side_quadrature(mu, u0, v0):
    """similarity.law_stop_time: nested tanh-sinh quadratures of the closed-form law (~30 s a value);
    k_0 = 2 (across k = 1) and k_0 = 1/2.  Measured: 26.3 and 26.5 digits (its dps = 25 is the limit)."""
    from contensou_sym import similarity

    quad = similarity.law_stop_time(mu, u0, v0, law="exact", dps=25)
    assert rel(ref.stop_time(mu, u0, v0, dps=30), quad) <= mp.mpf("1e-23")


def test_scaling():
    """(u, v, τ) → (λu, λv, λτ) maps motions to motions: τ*(λu_0, λv_0) = λ τ*(u_0, v_0)."""
    base = ref.stop_time("0.7", "0.3", "2.5", dps=30)
    with mp.workdps(40):
        assert rel(ref.stop_time("0.7", "3", "25", dps=30), 10 * base) <= mp.mpf("1e-29")
        small = ref.stop_time(1, 0.1875, 0.0125, dps=30)
        assert rel(ref.stop_time(1, 0.75, 0.05, dps=30), 4 * small) <= mp.mpf("1e-29")


def test_axes():
    """u_0 = 0: τ* = 3πv_0/7 (F(∞) = 1); v_0 = 0: τ* = 16u_0/(5μ) (M(0) = 3π/16); both laws."""
    with mp.workdps(60):
        slip, pivot = 6 * mp.pi / 7, 32 / (5 * mp.mpf("0.3"))
        v1, u1 = 2 - 7 / (3 * mp.pi), 2 - 5 * mp.mpf("0.3") / 16
    for law in ("exact", "pade"):
        assert rel(ref.stop_time(0.5, 0, 2, law=law, dps=40), slip) <= mp.mpf("1e-39")
        assert rel(ref.stop_time("0.3", 2, 0, law=law, dps=40), pivot) <= mp.mpf("1e-39")
        assert ref.stop_time(0.3, 0, 0, law=law) == 0
        u, v = ref.trajectory(0.3, 0, 2, 1, law=law, dps=40)
        assert u == 0 and rel(v, v1) <= mp.mpf("1e-39")
        u, v = ref.trajectory("0.3", 2, 0, 1, law=law, dps=40)
        assert v == 0 and rel(u, u1) <= mp.mpf("1e-39")
        assert ref.trajectory(0.3, 2, 0, 100, law=law) == (0, 0)
        assert ref.trajectory(0.3, 0, 2, 100, law=law) == (0, 0)


def test_how_the_stop_time_leaves_the_axes():
    """Near v_0 = 0: F/k and M are even in k (polynomials in k² on k ≤ 1), so τ* − 16u_0/(5μ) = O(k_0²)
    (no linear term, unlike the Padé law's 15π/14).  Near u_0 = 0: F = 1 + O(k^(−2)), kM = 1/5 + O(k^(−2)),
    so τ* − 3πv_0/7 ∝ u_0^(1 + e), e = α(∞) = μ²/(7 − μ²) (again no linear term)."""
    with mp.workdps(40):
        pivot, slip = mp.mpf(32) / 5, 3 * mp.pi / 7
    d1, d2 = (ref.stop_time(0.5, 1, v0, dps=40) - pivot for v0 in ("0.5e-6", "1e-6"))
    assert d1 > 0 and abs(d2 / d1 - 4) <= 1e-5
    with mp.workdps(40):
        e = mp.mpf("0.25") / (7 - mp.mpf("0.25"))
        d1, d2 = (ref.stop_time(0.5, u0, 1, dps=30) - slip for u0 in ("1e-16", "2e-16"))
        assert abs(d2 / d1 / 2 ** (1 + e) - 1) <= 1e-6
    # the Padé law does have the linear terms (15π/14 and 8/μ)
    with mp.workdps(40):
        d = ref.stop_time(0.5, 1, "1e-10", law="pade", dps=40) - pivot
        assert abs(d / mp.mpf("1e-10") / (15 * mp.pi / 14) - 1) <= 1e-6


# ---------------------------------------------------------------- the trajectory

@pytest.mark.parametrize("frac", ["0.3", "0.97"])
def test_trajectory_semigroup(frac):
    """From the point reached at τ₁ the remaining slip time is τ* − τ₁ (the orbit is one solution)."""
    mu, u0, v0 = 0.7, 0.3, 2.5
    T = ref.stop_time(mu, u0, v0, dps=30)
    with mp.workdps(30):
        tau1 = T * mp.mpf(frac)
    u1, v1 = ref.trajectory(mu, u0, v0, tau1, dps=30)
    assert 0 < u1 < u0 and 0 < v1 < v0
    T1 = ref.stop_time(mu, u1, v1, dps=30)
    with mp.workdps(40):
        assert abs(T1 - (T - tau1)) <= mp.mpf("1e-27") * T


def test_remaining_time_decreases_at_unit_rate():
    """d/dτ τ*(u(τ), v(τ)) = −1 with du/dτ = −(5μ/3π)M(k), dv/dτ = −(7/3π)F(k) and F, M from the
    2-D quadrature of the model: a central difference along the rate vector."""
    mu, u, v = mp.mpf("0.7"), mp.mpf("0.3"), mp.mpf("2.5")
    with mp.workdps(40):
        k = v / (mu * u)
        F, M = ref.force(k, 30), ref.moment(k, 30)
        du, dv = -5 * mu / (3 * mp.pi) * M, -7 / (3 * mp.pi) * F
        d = mp.mpf("1e-7")
        plus = ref.stop_time(mu, u + d * du, v + d * dv, dps=30)
        minus = ref.stop_time(mu, u - d * du, v - d * dv, dps=30)
        assert abs((plus - minus) / (2 * d) + 1) <= mp.mpf("1e-11")


def test_trajectory_ends():
    mu, u0, v0 = 0.7, 0.3, 2.5
    T = ref.stop_time(mu, u0, v0, dps=30)
    u, v = ref.trajectory(mu, u0, v0, 0, dps=30)
    assert rel(u, u0) <= mp.mpf("1e-30") and rel(v, v0) <= mp.mpf("1e-30")
    with mp.workdps(40):
        assert ref.trajectory(mu, u0, v0, T * (1 + mp.mpf("1e-20"))) == (0, 0)
        assert ref.trajectory(mu, u0, v0, T + 1) == (0, 0)


@pytest.mark.parametrize("mu, u0, v0", [(1.0, 1.0, 1e-6), (0.05, 1.0, 1.0)])
def test_end_of_slip_exponents(mu, u0, v0):
    """u ~ (5μ/16)(τ* − τ) and v ~ C (τ* − τ)^(14/(5μ²)) (v ~ 1e-6712 for μ = 0.05: returned, not 0)."""
    T = ref.stop_time(mu, u0, v0, dps=40)
    pts = []
    for e in (6, 7):
        with mp.workdps(50):
            rem = T * mp.mpf(10) ** -e
            tau = T - rem
        u, v = ref.trajectory(mu, u0, v0, tau, dps=30)
        assert v > 0
        pts.append((rem, u, v))
    (r1, u1, v1), (r2, u2, v2) = pts
    with mp.workdps(40):
        assert abs(u1 / r1 / (5 * mp.mpf(mu) / 16) - 1) <= mp.mpf("1e-4")
        nu = mp.log(v1 / v2) / mp.log(r1 / r2)
        assert abs(nu / (14 / (5 * mp.mpf(mu) ** 2)) - 1) <= mp.mpf("1e-4")


def test_end_of_slip_digits_are_resolved():
    """τ_rem = 1e-12 τ* for μ = 0.05: v ~ 1e-13432, conditioned by κ ~ 1e15; dps 30 and dps 36 agree."""
    T = ref.stop_time(0.05, 1, 1, dps=50)
    with mp.workdps(50):
        tau = T * (1 - mp.mpf(10) ** -12)
    a, b = ref.trajectory(0.05, 1, 1, tau, dps=30), ref.trajectory(0.05, 1, 1, tau, dps=36)
    assert mp.mpf("1e-14000") < a[1] < mp.mpf("1e-13000")
    assert rel(a[0], b[0]) <= mp.mpf("1e-29") and rel(a[1], b[1]) <= mp.mpf("1e-29")


# ---------------------------------------------------------------- the Padé law is unchanged

def _pade_closed_form(mu, u0, v0):
    """τ* = u_0 T(v_0/u_0) of similarity.stop_time(): T(q) = 16/(5μ) + (3π/7) q − (24/(5μ))(₂F₁(1, e; 1 + s;
    −bq/a) − 1), a = 8μ(14 − 5μ²), b = 15π(7 − μ²), s = 5μ²/(14 − 5μ²), e = μ²/(7 − μ²) (the constants that
    tests/test_similarity.py asserts of the derivation)."""
    a, b = 8 * mu * (14 - 5 * mu**2), 15 * mp.pi * (7 - mu**2)
    s, e = 5 * mu**2 / (14 - 5 * mu**2), mu**2 / (7 - mu**2)
    q = v0 / u0
    return u0 * (16 / (5 * mu) + 3 * mp.pi / 7 * q - 24 / (5 * mu) * (mp.hyp2f1(1, e, 1 + s, -b * q / a) - 1))


@pytest.mark.parametrize("mu, u0, v0", [(0.05, 1.0, 1.0), (0.7, 0.3, 2.5)])
def test_pade_law_equals_the_2f1_closed_form(mu, u0, v0):
    with mp.workdps(50):
        closed = _pade_closed_form(mp.mpf(mu), mp.mpf(u0), mp.mpf(v0))
    assert rel(ref.stop_time(mu, u0, v0, law="pade", dps=30), closed) <= mp.mpf("1e-29")
    assert ref.sphere_stop_time(mu, u0, v0, "pade", 30) == ref.stop_time(mu, u0, v0, law="pade", dps=30)
    # and the laws differ (the fits are off by up to ~10% at k ~ 10)
    assert 1e-4 < rel(ref.stop_time(mu, u0, v0), closed) < 0.5


@pytest.mark.slow
def test_pade_law_equals_the_lambdified_closed_form():
    import sympy as sp

    from contensou_sym import similarity
    from contensou_sym.symbols import mu, u_0, v_0

    f = sp.lambdify((mu, u_0, v_0), similarity.stop_time(), "mpmath")
    with mp.workdps(30):
        closed = f(mp.mpf(0.7), mp.mpf(0.3), mp.mpf(2.5))
    assert rel(ref.stop_time(0.7, 0.3, 2.5, law="pade", dps=30), closed) <= mp.mpf("1e-26")


def test_pade_trajectory_semigroup():
    T = ref.stop_time(0.9, 0.2, 3.0, law="pade", dps=30)
    with mp.workdps(30):
        tau1 = T / 3
    u1, v1 = ref.trajectory(0.9, 0.2, 3.0, tau1, law="pade", dps=30)
    with mp.workdps(40):
        assert abs(ref.stop_time(0.9, u1, v1, law="pade", dps=30) - (T - tau1)) <= mp.mpf("1e-27") * T


def test_pade_slip_distance_is_the_quadrature_of_v_and_adds_along_the_motion():
    mu, u0, v0 = 0.9, 0.2, 3.0
    T = ref.stop_time(mu, u0, v0, law="pade", dps=30)
    with mp.workdps(30):
        t1 = T / 3
        quad = mp.quad(lambda t: ref.trajectory(mu, u0, v0, t, law="pade", dps=30)[1], [0, t1 / 4, t1])
    S1 = ref.slip_distance(mu, u0, v0, t1, dps=30)
    assert rel(S1, quad) <= mp.mpf("1e-27")
    # the distance left from the state at t1 is the total from that state
    u1, v1 = ref.trajectory(mu, u0, v0, t1, law="pade", dps=30)
    total = ref.slip_distance(mu, u0, v0, 2 * T, dps=30)
    with mp.workdps(40):
        rest = ref.slip_distance(mu, u1, v1, 2 * T, dps=30)
        assert rel(S1 + rest, total) <= mp.mpf("1e-27")
    # in the q-series tail (τ near τ*): the closed form of the distance left
    with mp.workdps(30):
        t2 = T * (1 - mp.mpf("1e-6"))
    u2, v2 = ref.trajectory(mu, u0, v0, t2, law="pade", dps=30)
    with mp.workdps(40):
        left = ref.slip_distance(mu, u2, v2, 2 * T, dps=30)
        assert abs(ref.slip_distance(mu, u0, v0, t2, dps=30) + left - total) <= mp.mpf("1e-28") * total


def test_pade_slip_distance_on_the_axes():
    with mp.workdps(40):
        nu = 7 / (3 * mp.pi)
        half = 3 * mp.pi / 7
        assert rel(ref.slip_distance(0.5, 0, 2, half, dps=30), 2 * half - nu * half**2 / 2) <= mp.mpf("1e-29")
        assert rel(ref.slip_distance(0.5, 0, 2, 10, dps=30), 3 * mp.pi * 4 / 14) <= mp.mpf("1e-29")
    assert ref.slip_distance(0.5, 2, 0, 1, dps=30) == 0
    with pytest.raises(ValueError, match="law must be 'pade'"):
        ref.slip_distance(0.5, 1, 1, 1, law="exact")
    with pytest.raises(ValueError, match="law must be 'exact'"):
        ref.slip_distance(0.5, 1, 1, 1, law="fit")


def test_aliases():
    assert ref.stop_time is ref.sphere_stop_time and ref.trajectory is ref.sphere_trajectory
    assert ref.slip_distance is ref.sphere_slip_distance


# ---------------------------------------------------------------- inputs

@pytest.mark.parametrize("law", ["exact", "pade"])
def test_decimal_strings_are_exact_at_the_working_precision(law):
    """'0.1' is one tenth to all working digits; the float 0.1 is its binary64 neighbour (1 + 5.55e-17)."""
    with mp.workdps(60):
        tenth = mp.mpf(1) / 10
        pivot_mu, pivot_u = 16 / (5 * tenth), 16 * tenth / 5 * 2
        slip_v, v_tau = 3 * mp.pi * tenth / 7, 1 - 7 * tenth / (3 * mp.pi)
    # mu (v_0 = 0: τ* = 16u_0/(5μ))
    assert rel(ref.stop_time("0.1", 1, 0, law=law, dps=40), pivot_mu) <= mp.mpf("1e-39")
    assert rel(ref.stop_time(0.1, 1, 0, law=law, dps=40), pivot_mu) > mp.mpf("1e-17")
    # u0
    assert rel(ref.stop_time(0.5, "0.1", 0, law=law, dps=40), pivot_u) <= mp.mpf("1e-39")
    assert rel(ref.stop_time(0.5, 0.1, 0, law=law, dps=40), pivot_u) > mp.mpf("1e-17")
    # v0 (u_0 = 0: τ* = 3πv_0/7)
    assert rel(ref.stop_time(0.5, 0, "0.1", law=law, dps=40), slip_v) <= mp.mpf("1e-39")
    assert rel(ref.stop_time(0.5, 0, 0.1, law=law, dps=40), slip_v) > mp.mpf("1e-17")
    # tau (u_0 = 0: v = v_0 − 7τ/(3π))
    assert rel(ref.trajectory(0.5, 0, 1, "0.1", law=law, dps=40)[1], v_tau) <= mp.mpf("1e-39")
    assert rel(ref.trajectory(0.5, 0, 1, 0.1, law=law, dps=40)[1], v_tau) > mp.mpf("1e-18")
    # an interior point (tail only for the exact law): string == Fraction != float
    s = ref.stop_time(1, 1, "0.1", law=law, dps=40)
    assert s == ref.stop_time(1, 1, Fraction(1, 10), law=law, dps=40)
    assert rel(s, ref.stop_time(1, 1, 0.1, law=law, dps=40)) > mp.mpf("1e-19")
    assert ref.stop_time(1, 1, "0.25", law=law, dps=20) == ref.stop_time(1, 1, mp.mpf(1) / 4, law=law, dps=20)


BAD = [
    ("mu", -0.1, r"mu must be positive"), ("mu", 0, r"mu must be positive"),
    ("mu", 1.5, r"mu must be at most 1"), ("mu", math.nan, r"mu must be finite"),
    ("mu", "inf", r"mu must be finite"), ("mu", "abc", r"mu must be a real.*'abc'"),
    ("u0", -1, r"u0 must be >= 0"), ("u0", "nan", r"u0 must be finite"),
    ("u0", math.inf, r"u0 must be finite"), ("u0", "1,5", r"u0 must be a real"),
    ("u0", None, r"u0 must be a real"), ("u0", True, r"u0 must be a real"),
    ("v0", "-1e-30", r"v0 must be >= 0"), ("v0", math.nan, r"v0 must be finite"),
    ("v0", "x1", r"v0 must be a real"), ("v0", 1j, r"v0 must be a real"),
    ("tau", -1, r"tau must be >= 0"), ("tau", "nan", r"tau must be finite"),
    ("tau", math.inf, r"tau must be finite"), ("tau", "soon", r"tau must be a real"),
    ("law", "Exact", r"law must be 'exact'"), ("law", None, r"law must be 'exact'"),
    ("law", 30, r"law must be"),
    ("dps", 14, r"dps must be >= 15"), ("dps", 30.0, r"dps must be an integer"),
    ("dps", "30", r"dps must be an integer"),
]


@pytest.mark.parametrize("name, bad, message", BAD)
@pytest.mark.parametrize("law", ["exact", "pade"])
def test_bad_inputs_raise_naming_the_argument(name, bad, message, law):
    args = {"mu": 0.5, "u0": 1.0, "v0": 1.0, "tau": 0.5, "law": law, "dps": 20}
    args[name] = bad
    before = (mp.mp.dps, mp.mp.prec)
    with pytest.raises(ValueError, match=message):
        ref.trajectory(args["mu"], args["u0"], args["v0"], args["tau"], law=args["law"], dps=args["dps"])
    if name != "tau":
        with pytest.raises(ValueError, match=message):
            ref.stop_time(args["mu"], args["u0"], args["v0"], law=args["law"], dps=args["dps"])
    assert (mp.mp.dps, mp.mp.prec) == before


def test_dps_positional_is_not_taken_as_a_law():
    with pytest.raises(ValueError, match="law must be"):
        ref.stop_time(0.5, 1, 1, 30)


def test_global_precision_untouched():
    before = (mp.mp.dps, mp.mp.prec)
    ref.stop_time(0.7, 0.3, 2.5, dps=30)
    ref.trajectory(0.7, 0.3, 2.5, 1.0, dps=30)
    ref.trajectory(1.0, 1.0, 1e-6, 3.19, dps=25)
    ref.stop_time(0.7, 0.3, 2.5, law="pade", dps=20)
    assert (mp.mp.dps, mp.mp.prec) == before
    with mp.workdps(100):   # a caller's higher precision is left alone too
        ref.stop_time(1, 1, "0.1", dps=20)
        assert mp.mp.dps == 100
