"""The uniform-pressure law in balls and the proved maxima of its two-point Padé fits (proofs.uniform),
against mpmath at high precision (the derived closed forms with guard digits) and exact values."""

from __future__ import annotations

import random
from fractions import Fraction

import mpmath as mp
import pytest
import sympy as sp
from flint import arb

from contensou_sym.derive import uniform
from contensou_sym.derive.symbols import k
from contensou_sym.proofs import maximum
from contensou_sym.proofs import uniform as pu
from contensou_sym.proofs.ball import working
from contensou_sym.proofs.law_error import RationalLaw


def exact(name: str, kk) -> mp.mpf:
    """The uniform law from its closed forms, with the digits its cancellation costs (k^±4)."""
    kk = mp.mpf(kk)
    with mp.workdps(max(90, mp.mp.dps + 20) + 10 * abs(int(mp.log10(kk)))):
        return +uniform.mpmath_law(name)(kk)


def reduced(name: str, kk, side: str) -> mp.mpf:
    kk = mp.mpf(kk)
    if side == "inner":
        return exact(name, kk) / (kk if name == "force" else 1)
    return exact(name, kk) * (1 if name == "force" else kk)


def mpf(x: Fraction) -> mp.mpf:
    return mp.mpf(x.numerator) / x.denominator


@pytest.mark.parametrize("name", ["force", "moment"])
@pytest.mark.parametrize("side", ["inner", "outer"])
def test_uniform_balls_contain_the_closed_forms(name, side):
    law = pu.uniform_law(name)
    rng = random.Random(3)
    xs = [rng.random() for _ in range(8)] + ["0.001", "0.5", "0.9999", "0.99999999"]
    with working(200, 4), mp.workdps(100):
        for x in xs:
            xb = arb(str(x))
            kk = mp.mpf(str(x)) if side == "inner" else 1 / mp.mpf(str(x))
            ref = reduced(name, kk, side)
            if mp.mpf(str(x)) <= mp.mpf(1) / 2:
                value = law.series[side](xb, 2).coeffs()[0]
            else:
                value = law.elliptic(side, xb, 2, False).coeffs()[0]
            assert value.overlaps(arb(mp.nstr(ref, 95))), (side, x, value, ref)
            assert value.rad() < 1e-40 * abs(value).upper()


@pytest.mark.parametrize("name", ["force", "moment"])
def test_the_enclosure_at_k_equal_one_holds_the_values_there(name):
    """The zeroth-order enclosure of the reduced value on x ∈ [1 − ε, 1] holds it at points there
    and at x = 1 itself (the limit: A(1), since (1 − m)K → 0 and E(1) = 1)."""
    law = pu.uniform_law(name)
    with working(200, 4), mp.workdps(60):
        for eps in ("1e-3", "1e-9"):
            x0 = arb(1 - mp.mpf(eps)).union(arb(1))
            box = law.elliptic("inner", x0, 2, True).coeffs()[0]
            for t in ("0", "0.5", "0.999999"):
                kk = 1 - mp.mpf(eps) * mp.mpf(t)
                assert box.overlaps(arb(mp.nstr(reduced(name, kk, "inner"), 55)))
        inner, outer = uniform.branches(name)
        A, _ = uniform.elliptic_parts(inner, "inner")
        at_one = sp.N((A / k if name == "force" else A).subs(k, 1), 60)
        assert law.elliptic("inner", arb(1), 2, True).coeffs()[0].overlaps(arb(str(at_one)))


def test_the_first_force_fit_is_proved_worst_at_k_equal_one():
    """F ≈ k/(1 + k): max |e| = 1 − 3π/16, at k = 1 (an exact value, independent of any sampling)."""
    enc = pu.fit_max_error("force", 1, 1)
    with mp.workdps(40):
        exact_max = 1 - 3 * mp.pi / 16
        assert mpf(enc.lo) <= exact_max <= mpf(enc.hi)
    assert enc.width <= Fraction(1, 10**9)
    assert any(lo <= 1 and (hi is None or hi >= 1) for lo, hi in enc.k_intervals)


@pytest.mark.parametrize("name, n, a", [("moment", 1, 1), ("force", 2, 1), ("moment", 3, 3)])
def test_fit_enclosure_contains_the_maximum_located_by_mpmath(name, n, a):
    enc = pu.fit_max_error(name, n, a)
    R = sp.lambdify(k, uniform.two_point_pade(name, n, a), "mpmath")

    def e(kk):
        with mp.workdps(max(50, mp.mp.dps) + 10):
            return R(kk) / exact(name, kk) - 1

    (k_lo, k_hi), = enc.k_intervals
    with mp.workdps(40):
        k_star = mp.findroot(lambda x: mp.diff(e, x), (mpf(k_lo) + mpf(k_hi)) / 2)
        assert mpf(enc.lo) <= abs(e(k_star)) <= mpf(enc.hi)
        rng = random.Random(n)
        worst = max(abs(e(mp.mpf(t) / (1 - mp.mpf(t)))) for t in (rng.random() for _ in range(60)))
        assert worst <= mpf(enc.hi)


def test_a_perturbed_uniform_fit_gets_another_enclosure():
    enc = pu.fit_max_error("moment", 1, 1)
    wrong = uniform.two_point_pade("moment", 1, 1) * (1 + sp.Rational(1, 10**6))
    other = maximum.enclose_max(pu.pieces("moment", "rel", RationalLaw.of("moment", wrong)))
    assert other.hi < enc.lo or other.lo > enc.hi


def test_no_such_fit():
    with pytest.raises(ValueError, match="a must be"):
        pu.fit_max_error("force", 1, 5)
