"""Section 1: F (1.3), M (1.5) and M_h at k = 1 and their series at k = 0 and k = ∞.

Every expected value is computed here by a second route: SymPy limits of the derivatives of the
two branches, mpmath finite differences of the closed forms at 1 ± δ, mpmath Taylor coefficients,
remainders of the series at huge k in high precision, and direct summation of the general term.
"""

from functools import lru_cache

import mpmath as mp
import pytest
import sympy as sp

from contensou_sym import analysis as an
from contensou_sym import contact, paper, reference, verify
from contensou_sym.symbols import k

QUANTITIES = contact.QUANTITIES
ORDERS = range(6)


@lru_cache(maxsize=None)
def sympy_limits(quantity, order):
    """(left, right) limits at k = 1 of the order-th derivative, by sympy.limit on each branch.

    (simplifying the derivative first makes sympy.limit several times faster)
    """
    inner, outer = contact.branches(quantity)
    left = sp.limit(sp.diff(inner, k, order), k, 1, "-")
    right = sp.limit(sp.simplify(sp.diff(outer, k, order)), k, 1, "+")
    return left, right


def mp_branches(quantity):
    return tuple(sp.lambdify(k, b, "mpmath") for b in contact.branches(quantity))


def mp_derivative(func, x, order, delta):
    """order-th derivative at x by mpmath finite differences with step δ/1000 (δ = distance to 1)."""
    return mp.diff(func, x, order, h=delta / 1000) if order else func(x)


# ---------------------------------------------------------------- bad input ---------------------

@pytest.mark.parametrize("func", [an.one_sided_limits, an.jump])
def test_unknown_quantity_and_bad_order_raise(func):
    with pytest.raises(ValueError, match="quantity"):
        func("torque", 0)
    with pytest.raises(ValueError, match="order"):
        func("force", -1)
    with pytest.raises(ValueError, match="order"):
        func("force", 1.5)
    with pytest.raises(ValueError, match="order"):
        func("force", True)


@pytest.mark.parametrize("func", [an.smoothness_class, an.leading_singular_term,
                                  an.general_term_at_infinity, an.singularity_explanation])
def test_unknown_quantity_raises(func):
    with pytest.raises(ValueError, match="quantity"):
        func("torque")
    with pytest.raises(ValueError, match="quantity"):
        func(None)


@pytest.mark.parametrize("func", [an.series_at_zero, an.series_at_infinity])
def test_series_bad_input_raises(func):
    with pytest.raises(ValueError, match="quantity"):
        func("torque", 3)
    with pytest.raises(ValueError, match="n must be >= 1"):
        func("force", 0)
    with pytest.raises(ValueError, match="n must be >= 1"):
        func("force", -2)
    with pytest.raises(ValueError, match="n must be an integer"):
        func("force", 2.0)


# ---------------------------------------------------------------- k = 1 -------------------------

@pytest.mark.parametrize("quantity", QUANTITIES)
def test_one_sided_limits_match_sympy_limits_of_the_branches(quantity):
    for order in ORDERS:
        assert an.one_sided_limits(quantity, order) == sympy_limits(quantity, order), order


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_jumps_match_sympy_limits(quantity):
    for order in ORDERS:
        left, right = sympy_limits(quantity, order)
        expected = right if right.is_infinite else sp.simplify(right - left)
        assert an.jump(quantity, order) == expected, order


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_jumps_match_mpmath_finite_differences_at_1_plus_minus_delta(quantity):
    inner, outer = mp_branches(quantity)
    p = an.leading_singular_term(quantity).as_coeff_exponent(k - 1)[1]
    with mp.workdps(60):
        for order in ORDERS:
            left, right = an.one_sided_limits(quantity, order)
            d = mp.mpf("1e-20")
            assert abs(mp_derivative(inner, 1 - d, order, d) - mp.mpf(sp.N(left, 70))) < mp.mpf("1e-15")
            r1, r2 = (mp_derivative(outer, 1 + mp.mpf(x), order, mp.mpf(x)) for x in ("1e-8", "1e-12"))
            if right.is_infinite:
                # a (k − 1)^(p − order) blow-up: ×10^(4(order − p)) for δ ÷ 10⁴, with the sign of the limit
                assert mp.sign(r2) == (1 if right > 0 else -1), order
                growth = mp.mpf(10) ** (4 * mp.mpf(sp.N(order - p, 70)))
                assert abs(r2 / r1 / growth - 1) < mp.mpf("0.01"), order
            else:
                exact = mp.mpf(sp.N(right, 70))
                assert abs(r2 - exact) < mp.mpf("1e-5"), order
                assert abs(r2 - exact) < abs(r1 - exact) / 50 or abs(r2 - exact) < mp.mpf("1e-40"), order


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_smoothness_class_is_the_last_order_before_the_first_sympy_jump(quantity):
    n = next(o for o in ORDERS if sympy_limits(quantity, o)[0] != sympy_limits(quantity, o)[1]) - 1
    assert an.smoothness_class(quantity) == n


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_smoothness_class_matches_where_mpmath_derivatives_start_to_blow_up(quantity):
    # count the derivatives at 1 + δ that stay bounded as δ → 0 (growth ×10 per δ ÷ 100 = blow-up)
    _, outer = mp_branches(quantity)
    with mp.workdps(60):
        def grows(order):
            r1, r2 = (mp_derivative(outer, 1 + mp.mpf(x), order, mp.mpf(x)) for x in ("1e-8", "1e-10"))
            return abs(r2) > 5 * abs(r1)
        first = next(o for o in ORDERS if grows(o))
    assert an.smoothness_class(quantity) == first - 1


def test_paper_continuity_claims_hold_and_are_not_sharp():
    # (1.3): "both the first derivative of F and F itself are continuous"; (1.5): M continuous.
    # Both hold, and the second derivative is continuous too.
    assert an.smoothness_class("force") >= 1 and an.smoothness_class("moment") >= 0
    for quantity in ("force", "moment"):
        left, right = sympy_limits(quantity, 2)
        assert left == right


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_no_derivative_has_a_finite_nonzero_jump(quantity):
    # the k <= 1 branch is (π/2)·A(k), so outer − inner has only half-integer powers of k − 1
    for order in ORDERS:
        left, right = sympy_limits(quantity, order)
        assert right == left or right.is_infinite, order


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_leading_singular_term_against_mpmath(quantity):
    # (outer − inner)(1 + δ) = c δ^p (1 + O(δ)); compare the numbers c and p, and every derivative
    term = an.leading_singular_term(quantity)
    c, p = term.as_coeff_exponent(k - 1)
    assert p.q == 2 and c != 0
    inner, outer = mp_branches(quantity)
    with mp.workdps(60):
        for d in (mp.mpf("1e-6"), mp.mpf("1e-9")):
            ratio = (outer(1 + d) - inner(1 + d)) / (mp.mpf(sp.N(c, 70)) * d ** mp.mpf(sp.N(p, 70)))
            assert abs(ratio - 1) < 10 * d
        d = mp.mpf("1e-7")
        for order in ORDERS:
            diff = mp_derivative(outer, 1 + d, order, d) - mp_derivative(inner, 1 + d, order, d)
            predicted = mp.mpf(sp.N(sp.diff(term, k, order).subs(k, 1 + sp.Rational(1, 10**7)), 70))
            assert abs(diff / predicted - 1) < mp.mpf("1e-4"), order


def test_leading_singular_terms_obey_the_moment_transfer_rule():
    # M_h = M + k F (section 1), so D_h = D_M + k D_F: either the leading terms of D_M and D_F
    # cancel and D_h is smoother, or D_h starts with their sum
    f_, m_, mh = (an.leading_singular_term(q) for q in QUANTITIES)
    p_f, p_m, p_h = (t.as_coeff_exponent(k - 1)[1] for t in (f_, m_, mh))
    if p_f == p_m and sp.simplify(f_ + m_) == 0:
        assert p_h > p_f
    else:
        assert sp.simplify(mh - (f_ + m_)) == 0


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_singularity_explanation_names_the_blow_up(quantity):
    text = an.singularity_explanation(quantity)
    n = an.smoothness_class(quantity) + 1
    assert f"the one of order {n} behaves like (k−1)^(-1/2)" in text


# ---------------------------------------------------------------- k = 0 -------------------------

@pytest.mark.parametrize("quantity", QUANTITIES)
def test_series_at_zero_matches_mpmath_taylor_and_terminates(quantity):
    inner, _ = mp_branches(quantity)
    full = an.series_at_zero(quantity, 6)
    poly = sp.Poly(full, k)
    first = an.series_at_zero(quantity, 1)
    with mp.workdps(40):
        coeffs = mp.taylor(inner, 0, 8)
        nonzero = [(i, c) for i, c in enumerate(coeffs) if abs(c) > mp.mpf("1e-30")]
        assert len(poly.terms()) == len(nonzero) < 6  # a polynomial: fewer than 6 terms exist
        for i, c in nonzero:
            assert abs(mp.mpf(sp.N(poly.coeff_monomial(k**i), 50)) - c) < mp.mpf("1e-25")
        i0, c0 = nonzero[0]
        assert abs(mp.mpf(sp.N(first / k**i0, 50)) - c0) < mp.mpf("1e-25")
    assert an.series_at_zero(quantity, 50) == full


def test_F_small_k_remainder_is_order_k_cubed_not_k_squared():
    # the paper: F = (3/8)πk + O(k²); Taylor coefficients of the k <= 1 branch by mpmath
    inner, _ = mp_branches("force")
    with mp.workdps(40):
        c = mp.taylor(inner, 0, 4)
        assert abs(c[1] - 3 * mp.pi / 8) < mp.mpf("1e-30")
        assert abs(c[2]) < mp.mpf("1e-30") and abs(c[4]) < mp.mpf("1e-30")
        assert abs(c[3]) > 0.1
        two = an.series_at_zero("force", 2)
        assert abs(mp.mpf(sp.N(two.coeff(k, 3), 40)) - c[3]) < mp.mpf("1e-25")


# ---------------------------------------------------------------- k = ∞ -------------------------

def _exponents_and_coefficients(expr):
    terms = sp.expand(expr).as_coefficients_dict(k)
    return sorted(((sp.degree(sp.numer(m), k) - sp.degree(sp.denom(m), k), c) for m, c in terms.items()),
                  key=lambda t: -t[0])


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_series_at_infinity_remainders_at_huge_k(quantity):
    # after n exact terms the remainder, divided by the next power of k, tends to a non-zero
    # constant; a wrong coefficient among the n would leave a remainder larger by a power of k
    _, outer = mp_branches(quantity)
    full = _exponents_and_coefficients(an.series_at_infinity(quantity, 8))
    assert len(full) == 8
    with mp.workdps(120):
        K1, K2 = mp.mpf(10) ** 4, mp.mpf(10) ** 5
        for n in range(1, 8):
            partial = sp.lambdify(k, an.series_at_infinity(quantity, n), "mpmath")
            nxt = full[n][0]
            r1, r2 = ((outer(K) - partial(K)) / K**nxt for K in (K1, K2))
            # both estimates of the next coefficient agree to O(1/k²) and it is not zero
            assert abs(r1 - r2) < mp.mpf("1e-6") * abs(r2), n
            assert abs(r2 - mp.mpf(sp.N(full[n][1], 100))) < mp.mpf("1e-8") * abs(r2), n


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_series_at_infinity_against_sympy_series_at_oo(quantity):
    _, outer = contact.branches(quantity)
    reference = sp.series(outer, k, sp.oo, 14).removeO()
    ref_terms = _exponents_and_coefficients(reference)[:6]
    assert _exponents_and_coefficients(an.series_at_infinity(quantity, 6)) == ref_terms


def test_F_large_k_has_no_inverse_cube_term_and_remainder_is_minus_3_over_280k4():
    # the paper: F = 1 − 1/(10k²) + O(1/k³); measure the remainder at huge k in mpmath
    _, outer = mp_branches("force")
    three, two = an.series_at_infinity("force", 3), an.series_at_infinity("force", 2)
    with mp.workdps(80):  # the k > 1 form loses ~3·log10(k) digits to cancellation
        K = mp.mpf(10) ** 6
        rem = outer(K) - 1 + 1 / (10 * K**2)
        c4 = rem * K**4
        assert abs(c4) > mp.mpf("1e-3")
        assert abs(rem * K**3) < 2 * abs(c4) / K  # → 0 like 1/k: no 1/k³ term
        assert abs(mp.mpf(sp.N((three - two) * k**4, 40)) - c4) < mp.mpf("1e-11")
    assert sp.simplify(two - (1 - 1 / (10 * k**2))) == 0


def test_M_tends_to_one_over_5k_and_M0_is_3pi_over_16():
    inner, outer = mp_branches("moment")
    with mp.workdps(80):
        K = mp.mpf(10) ** 8
        assert abs(5 * K * outer(K) - 1) < mp.mpf("1e-15")
        assert abs(inner(0) - 3 * mp.pi / 16) < mp.mpf("1e-35")
    assert an.series_at_infinity("moment", 1) == 1 / (5 * k)
    assert an.series_at_zero("moment", 1) == 3 * sp.pi / 16


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_general_term_against_independent_series_coefficients(quantity):
    g = an.general_term_at_infinity(quantity)
    assert g is not None
    _, outer = contact.branches(quantity)
    reference = _exponents_and_coefficients(sp.series(outer, k, sp.oo, 30).removeO())
    for jj, (p, c) in enumerate(reference[:14]):
        assert g.term(jj) == (p, c), jj


@pytest.mark.parametrize("quantity", QUANTITIES)
@pytest.mark.parametrize("kk", ["1.5", "3"])
def test_general_term_sums_to_the_closed_form(quantity, kk):
    # the series converges for k > 1 like k^(−2j): 260 terms at k = 1.5 give far below 1e-40
    g = an.general_term_at_infinity(quantity)
    c = sp.lambdify(g.index, g.coefficient, "mpmath")
    e = sp.lambdify(g.index, g.exponent, "mpmath")
    _, outer = mp_branches(quantity)
    with mp.workdps(60):
        x = mp.mpf(kk)
        total = mp.fsum(c(mp.mpf(jj)) * x ** e(mp.mpf(jj)) for jj in range(260))
        assert abs(total - outer(x)) < mp.mpf("1e-40")


def test_general_term_is_a_rising_factorial_times_a_rational_function():
    for quantity in QUANTITIES:
        g = an.general_term_at_infinity(quantity)
        ratio = sp.simplify(g.coefficient / (sp.rf(sp.Rational(1, 2), g.index) / sp.factorial(g.index)))
        assert ratio.is_rational_function(g.index), quantity


# ---------------------------------------------------------------- first principles --------------
# reference.py integrates the elementary Coulomb forces over the disk (no closed form involved)

REFERENCE = {"force": reference.force, "moment": reference.moment, "moment_about_ic": reference.moment_about_ic}


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_leading_singular_term_from_first_principles_quadrature(quantity):
    # (quadrature at 1 + δ − the k <= 1 polynomial continued to 1 + δ) / (c δ^p) = 1 + O(δ)
    term = an.leading_singular_term(quantity)
    c, p = term.as_coeff_exponent(k - 1)
    inner, _ = mp_branches(quantity)
    with mp.workdps(40):
        d = mp.mpf("1e-4")
        value = REFERENCE[quantity](1 + d, dps=40)
        ratio = (value - inner(1 + d)) / (mp.mpf(sp.N(c, 50)) * d ** mp.mpf(sp.N(p, 50)))
        assert abs(ratio - 1) < 10 * d


def test_F_small_k_remainder_from_first_principles_quadrature():
    # (F − 3πk/8)/k² → 0 (the paper's O(k²) is not sharp); /k³ is the k³ coefficient of the series
    cubic = an.series_at_zero("force", 2).coeff(k, 3)
    with mp.workdps(40):
        for kk in (mp.mpf("1e-2"), mp.mpf("1e-3")):
            rem = reference.force(kk, dps=40) - 3 * mp.pi * kk / 8
            assert abs(rem / kk**3 - mp.mpf(sp.N(cubic, 50))) < mp.mpf("1e-25")


@pytest.mark.parametrize("quantity", QUANTITIES)
def test_series_at_infinity_from_first_principles_quadrature(quantity):
    # 8 terms at k = 100: the first omitted term is ~k^(−15), far below the 1e-25 asked
    partial = sp.lambdify(k, an.series_at_infinity(quantity, 8), "mpmath")
    with mp.workdps(40):
        K = mp.mpf(100)
        assert abs(REFERENCE[quantity](K, dps=40) - partial(K)) < mp.mpf("1e-25")


# ---------------------------------------------------------------- the paper's claims ------------

def test_paper_claims_records():
    claims = paper.paper_claims()
    by_claim = {c.subject: c for c in claims}
    assert len(claims) == 7
    assert {c.equation for c in claims} == {"(1.3)", "(1.5)"}
    # continuity of F, F' and M hold (jumps 0 by sympy limits above); M(0), M ~ 1/(5k) hold
    for name in ("F is continuous at k = 1", "F' is continuous at k = 1", "M is continuous at k = 1",
                 "M(0) = 3π/16", "M ~ 1/(5k) as k → ∞"):
        assert by_claim[name].status == "confirmed", name
    # the two remainders are sharper than printed
    small, large = by_claim["F = (3/8)πk + O(k²)"], by_claim["F = 1 − 1/(10k²) + O(1/k³)"]
    assert small.status == large.status == "corrected"
    assert "O(k³)" in small.detail and "3*pi*k**3/32" in small.detail
    assert "O(1/k⁴)" in large.detail and "3/(280*k**4)" in large.detail


def test_analysis_checks_pass():
    checks = [c for c in verify.load_checks() if c.func.__module__.endswith("02_analysis")]
    assert len(checks) >= 13
    for c in checks:
        for record in verify.run_one(c):
            assert record.status in ("confirmed", "corrected"), (record.name, record.detail)
