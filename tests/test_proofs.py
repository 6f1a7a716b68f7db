"""The ball-arithmetic proofs (contensou_sym.proofs) against independent high-precision values.

The enclosures lo ≤ max |e| ≤ hi must contain the maximum located independently (mpmath at 50
digits on the derived closed forms, and the first-principles quadrature of the reference), no
point of k ∈ [0, ∞] may exceed hi, a law with a perturbed coefficient must get a different
enclosure, and the committed PROVED tables must bound the error at random points.
"""

from __future__ import annotations

import random
from fractions import Fraction

import mpmath as mp
import pytest
import sympy as sp

from contensou_sym import reference
from contensou_sym.derive import pade
from contensou_sym.derive.split_ladder import Y
from contensou_sym.derive.symbols import k
from contensou_sym.generate import _ladder_data, _split_ladder_data, ladder_laws, split_laws
from contensou_sym.numeric import laws as nlaws
from contensou_sym.proofs import ProofError, fit_max_error, ladders, maximum
from contensou_sym.proofs.ball import working
from contensou_sym.proofs.exact_law import U1, Y1, asin_coefficients, hertz_law, sqrt_coefficients
from contensou_sym.proofs.law_error import RationalLaw, SplitPolynomial, pieces
from contensou_sym.verification.verdicts import STATUSES, Verdict
from contensou_sym.verification.verify import JSON_SCHEMA

FITS = {"force": pade.force_pade, "moment": pade.moment_pade}


def mpf(x: Fraction) -> mp.mpf:
    return mp.mpf(x.numerator) / x.denominator


def error_function(name: str, kind: str, law: sp.Expr, dps: int = 50):
    R = sp.lambdify(k, law, "mpmath")

    def e(kk):
        d = max(dps, mp.mp.dps) + 10   # never below the caller's (mp.diff raises the precision)
        with mp.workdps(d):
            X = pade.exact_value(name, kk, d)
            return R(kk) / X - 1 if kind == "rel" else R(kk) - X
    return e


def random_ks(n: int, seed: int) -> list:
    """k = t/(1 − t) at random t in (0, 1) (k from 0 to ∞, both ends dense)."""
    rng = random.Random(seed)
    with mp.workdps(50):
        return [mp.mpf(t) / (1 - mp.mpf(t)) for t in (rng.random() for _ in range(n))]


# ---------------------------------------------------------------- the exact law in balls

@pytest.mark.parametrize("name", ["force", "moment"])
def test_exact_law_balls_contain_the_closed_forms_at_60_digits(name):
    X = hertz_law(name)
    rng = random.Random(7)
    with working(200, 4), mp.workdps(70):
        from flint import arb
        for _ in range(20):
            kk = mp.mpf(rng.random())
            ball = X.inner(arb(mp.nstr(kk, 65)))
            ref = pade.exact_value(name, kk, 65) / (kk if name == "force" else 1)
            assert ball.overlaps(arb(mp.nstr(ref, 65))) and ball.rad() < 1e-50
            y = mp.mpf(rng.random()) * mp.mpf(Y1.numerator) / Y1.denominator
            ball = X.near(arb(mp.nstr(y, 65)))
            ref = pade.exact_value(name, 1 / mp.sqrt(1 - y**2), 65)
            assert ball.overlaps(arb(mp.nstr(ref, 65))) and ball.rad() < 1e-50
            u = mp.mpf(rng.random()) * mp.mpf(U1.numerator) / U1.denominator
            series = X.far(arb(mp.nstr(u, 65)), 2)
            ref = pade.exact_value(name, 1 / u, 65) * (1 if name == "force" else 1 / u)
            value = series.coeffs()[0]
            assert value.overlaps(arb(mp.nstr(ref, 65))) and value.rad() < 1e-50


def test_series_coefficients_and_their_bounds():
    """asin u and sqrt(1 − u²) against mpmath's Taylor coefficients; the tail bounds |a_n| ≤ 1/n,
    |s_n| ≤ 1/2 (n ≥ 1) on the first 200."""
    a, s = asin_coefficients(200), sqrt_coefficients(200)
    with mp.workdps(40):
        ta = mp.taylor(mp.asin, 0, 12)
        ts = mp.taylor(lambda u: mp.sqrt(1 - u * u), 0, 12)
        assert all(abs(mpf(x) - y) < mp.mpf(10) ** -35 for x, y in zip(a, ta))
        assert all(abs(mpf(x) - y) < mp.mpf(10) ** -35 for x, y in zip(s, ts))
    assert all(abs(x) <= Fraction(1, n) for n, x in enumerate(a) if n)
    assert all(abs(x) <= Fraction(1, 2) for x in s[1:])


# ---------------------------------------------------------------- the fits (1.4), (1.6)

@pytest.mark.parametrize("name", ["force", "moment"])
@pytest.mark.parametrize("kind", ["rel", "abs"])
def test_fit_enclosure_contains_the_maximum_located_by_mpmath(name, kind):
    enc = fit_max_error(name, kind)
    assert enc.hi - enc.lo <= Fraction(1, 10**9) * enc.hi
    e = error_function(name, kind, FITS[name]())
    (k_lo, k_hi), = enc.k_intervals
    with mp.workdps(50):
        k_star = mp.findroot(lambda x: mp.diff(e, x), (mpf(k_lo) + mpf(k_hi)) / 2)
        peak = abs(e(k_star))
        assert mpf(enc.lo) <= peak <= mpf(enc.hi)
        assert mpf(k_lo) <= k_star <= mpf(k_hi)
        assert (e(k_star) > 0) == (enc.sign > 0)
        worst = max(abs(e(kk)) for kk in random_ks(300, 1))
        assert worst <= mpf(enc.hi)


@pytest.mark.parametrize("name", ["force", "moment"])
def test_fit_enclosure_against_the_first_principles_quadrature(name):
    """At the proved argmax the reference (2-D tanh-sinh of the Coulomb elements) gives |e| in [lo, hi]."""
    enc = fit_max_error(name, "rel")
    (k_lo, k_hi), = enc.k_intervals
    R = sp.lambdify(k, FITS[name](), "mpmath")
    e = error_function(name, "rel", FITS[name]())
    with mp.workdps(40):
        k_star = mp.findroot(lambda x: mp.diff(e, x), (mpf(k_lo) + mpf(k_hi)) / 2)
        X = (reference.force if name == "force" else reference.moment)(k_star, 30)
        value = abs(R(k_star) / X - 1)
    assert mpf(enc.lo) - mp.mpf("1e-25") <= value <= mpf(enc.hi) + mp.mpf("1e-25")


def test_fit_max_error_bad_arguments():
    with pytest.raises(ValueError, match="quantity"):
        fit_max_error("torque")
    with pytest.raises(ValueError, match="kind"):
        fit_max_error("force", "squared")


def test_a_perturbed_fit_gets_another_enclosure():
    """(1.4) with its slope 3π/8 changed by one part in 10^6: the enclosure moves, disjoint."""
    enc = fit_max_error("force", "rel")
    wrong = (3 * sp.pi * k * (1 + sp.Rational(1, 10**6))) / (8 + 3 * sp.pi * k)
    other = maximum.enclose_max(pieces("force", "rel", RationalLaw.of("force", wrong)))
    assert other.hi < enc.lo or other.lo > enc.hi


# ---------------------------------------------------------------- the ladders

def _ladder_error(law):
    return error_function(law.quantity, "rel", law.expr(), dps=40)


def _split_error(law):
    with mp.workdps(50):
        P = [mp.mpf(str(sp.N(c, 50))) for c in law.coeffs]

    def e(kk):
        with mp.workdps(50):
            if kk <= 1:
                return mp.mpf(0)
            y = mp.sqrt(1 - 1 / kk**2)
            X = pade.exact_value(law.quantity, kk, 45)
            value = mp.polyval(P[::-1], y) / (1 if law.quantity == "force" else kk)
            return value / X - 1
    return e


@pytest.mark.parametrize("name", ["force", "moment"])
def test_committed_ladder_bounds_hold_at_random_points(name):
    for law in ladder_laws.ladder(name):
        lo, hi, _ = (_ladder_data.PROVED[f"{name}:{law.family}:{law.n}"])
        e = _ladder_error(law)
        worst = max(abs(e(kk)) for kk in random_ks(40, law.n))
        assert worst <= mp.mpf(hi), law.name


@pytest.mark.parametrize("name", ["force", "moment"])
def test_committed_split_bounds_hold_at_random_points(name):
    for law in split_laws.split_ladder(name)[::3]:
        _, hi, _ = _split_ladder_data.PROVED[f"{name}:{law.degree}"]
        e = _split_error(law)
        worst = max(abs(e(1 + kk)) for kk in random_ks(40, law.degree))
        assert worst <= mp.mpf(hi), law.name


@pytest.mark.parametrize("name, family, n", [("force", "minimax", 2), ("moment", "pade", 3)])
def test_ladder_law_proved_again_equals_the_committed_row(name, family, n):
    law = (ladder_laws.minimax_law if family == "minimax" else ladder_laws.pade_rung)(name, n)
    assert ladders.proved_row(ladders.ladder_enclosure(law)) == _ladder_data.PROVED[f"{name}:{family}:{n}"]


def test_split_law_proved_again_equals_the_committed_row():
    law = split_laws.split_law("moment", 7)
    assert ladders.proved_row(ladders.split_enclosure(law)) == _split_ladder_data.PROVED["moment:7"]


def test_a_perturbed_split_law_gets_another_enclosure():
    law = split_laws.split_law("force", 8)
    enc = ladders.split_enclosure(law)
    coeffs = list(law.coeffs)
    coeffs[6] = coeffs[6] * (1 + sp.Rational(1, 10**4))
    other = maximum.enclose_max(pieces("force", "rel", SplitPolynomial.of(coeffs, Y)))
    assert other.hi < enc.lo or other.lo > enc.hi


def test_the_enclosure_raises_rather_than_return_a_wide_one(monkeypatch):
    monkeypatch.setattr(maximum, "MAX_EVALUATIONS", 10)
    with pytest.raises(ProofError, match="did not reach"):
        maximum.enclose_max(pieces("moment", "rel", RationalLaw.of("moment", pade.moment_pade())))


def test_data_check_flags_an_enclosure_that_misses_the_measured_maximum():
    key = "force:pade:1"
    val, kk = _ladder_data.CERTIFIED[key]
    lo, hi, ks = _ladder_data.PROVED[key]
    assert ladder_laws.proved_row_problems(key, (lo, hi, ks), val, kk) == []
    low = (str(Fraction(lo) / 2), str(Fraction(lo) / 2 * (1 + Fraction(1, 10**12))), ks)
    assert any("outside" in p for p in ladder_laws.proved_row_problems(key, low, val, kk))
    wide = (lo, str(Fraction(hi) * 2), ks)
    assert any("width" in p for p in ladder_laws.proved_row_problems(key, wide, val, kk))
    elsewhere = (lo, hi, (("5", "6"),))
    assert any("k-intervals" in p for p in ladder_laws.proved_row_problems(key, elsewhere, val, kk))
    assert "missing" in ladder_laws.proved_row_problems(key, None, val, kk)[0]


# ---------------------------------------------------------------- the numeric laws and the verdict

def test_every_numeric_rung_carries_its_proved_bound():
    for q in ("force", "moment"):
        for r in nlaws.ladder(q):
            assert r.proved and r.float64_proved
            assert r.max_error == ladder_laws.float_up(Fraction(_ladder_data.PROVED[r.key][1]))
        for r in nlaws.split_ladder(q):
            assert r.proved and not r.float64_proved
            assert r.max_error == ladder_laws.float_up(Fraction(_split_ladder_data.PROVED[f"{q}:{r.n}"][1]))


def test_a_chosen_law_is_proved_when_all_its_parts_are():
    chosen = nlaws.law(0.1)
    assert all(isinstance(r, nlaws.RationalLaw) and not isinstance(r, nlaws.SplitLaw)
               for r in (chosen.force_law, chosen.moment_law)) and chosen.proved
    assert not nlaws.law(nlaws.EXACT_MAX_REL).proved          # the exact law's float64 bound is measured


def test_proved_is_a_status():
    assert "proved" in STATUSES and "proved" in JSON_SCHEMA["items"]["properties"]["status"]["enum"]
    assert Verdict("a ball", "(1.4)", "proved").status == "proved"
