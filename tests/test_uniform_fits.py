"""The uniform-pressure law's two-point Padé fits and the uniformly loaded annulus."""

from __future__ import annotations

import pytest
import sympy as sp
from mpmath import mp, mpf

from contensou_sym import reference, uniform
from contensou_sym.symbols import k


def test_first_fits_are_the_analogues_of_1_4_and_1_6():
    F1, M1 = uniform.two_point_pade("force", 1, 1), uniform.two_point_pade("moment", 1, 1)
    L = uniform.limits("uniform")
    # F ≈ F'(0)k/(1 + F'(0)k/F(∞)), M ≈ M(0)/(1 + M(0)k/lim kM): built from the exact limits
    assert sp.simplify(F1 - L["dF0"] * k / (1 + L["dF0"] * k / L["F_inf"])) == 0
    assert sp.simplify(M1 - L["M0"] / (1 + L["M0"] * k / L["kM_inf"])) == 0


@pytest.mark.parametrize("name, n, a", [("force", 2, 2), ("force", 3, 3), ("moment", 2, 2), ("moment", 3, 3)])
def test_fits_match_the_series_they_claim(name, n, a):
    """a coefficients at 0 and 2n − a at ∞ agree with the exact series (symbolically)."""
    law = uniform.two_point_pade(name, n, a)
    z, inf = uniform.exact_series(name, 2 * n + 2)
    w = uniform.w
    s0 = sp.series(law, k, 0, 2 * n + 2).removeO()
    s1 = sp.series(law.subs(k, 1 / w), w, 0, 2 * n + 2).removeO()
    lo, lo_inf = (1, 0) if name == "force" else (0, 1)
    b = 2 * n - a
    assert all(sp.simplify(s0.coeff(k, j) - z[j]) == 0 for j in range(lo, lo + a))
    assert all(sp.simplify(s1.coeff(w, j) - inf[j]) == 0 for j in range(lo_inf, lo_inf + b))


def test_max_error_of_the_first_fit_against_the_reference():
    """F ≈ k/(1 + k) is worst at k = 1: 1 − (1/2)/(8/(3π)) = 1 − 3π/16, checked by the quadrature."""
    law = uniform.two_point_pade("force", 1, 1)
    err, at = uniform.pade_max_error(law, "force", dps=20, npts=60)
    assert abs(at - 1) < 1e-6
    with mp.workdps(30):
        ref = abs(mpf(1) / 2 / reference.force(1, 30, "uniform") - 1)
        assert abs(err - ref) < 1e-12 and abs(ref - (1 - 3 * mp.pi / 16)) < mpf("1e-25")


def test_annulus_thresholds_reduce_to_the_disk():
    lo, hi = uniform.annulus_thresholds()
    beta = sp.Symbol("beta", nonnegative=True)
    assert (lo.subs(beta, 0), hi.subs(beta, 0)) == uniform.disk_thresholds("uniform")
    # a uniform annular body κ² = (1 + β²)/2 lies strictly between them for every β in [0, 1]
    kap = (1 + beta**2) / 2
    assert sp.simplify(kap - lo - (1 + beta**2) / 4) == 0
    assert sp.factor(hi - kap) == sp.factor(sp.Rational(1, 6) * (beta**2 + 4 * beta + 1))


def test_annulus_terminal_ratio_from_disk_to_ring():
    with mp.workdps(30):
        disk = uniform.annulus_terminal_ratio(0, dps=25)
        assert abs(disk - uniform.disk_terminal_ratio(sp.Rational(1, 2), dps=25)) < mpf("1e-22")
        values = [uniform.annulus_terminal_ratio(b, dps=20) for b in ("0.25", "0.5", "0.75", "0.99")]
        assert all(x < y for x, y in zip([disk, *values], values))  # increasing in β …
        assert abs(values[-1] - 1) < mpf("0.01")                     # … toward the ring's k* = 1


def test_annulus_law_tends_to_the_ring():
    """β → 1: the annulus law against the thin ring's integrals (uniform.ring_law_integrands)."""
    F_int, M_int = (sp.lambdify((uniform.psi, k), e, "mpmath") for e in uniform.ring_law_integrands())
    with mp.workdps(30):
        F, M = uniform.annulus_law(1 - mpf("1e-10"))
        for kk in (mpf("0.4"), mpf("2.5")):
            ring_F = mp.quad(lambda p: F_int(p, kk), [0, mp.pi, 2 * mp.pi])
            ring_M = mp.quad(lambda p: M_int(p, kk), [0, mp.pi, 2 * mp.pi])
            assert abs(F(kk) - ring_F) < mpf("1e-8") and abs(M(kk) - ring_M) < mpf("1e-8")


@pytest.mark.parametrize("beta", [-0.1, 1.0, 1.5, "x"])
def test_annulus_bad_beta(beta):
    with pytest.raises(ValueError, match="beta"):
        uniform.annulus_law(beta)


def test_force_reciprocity():
    """F(1/k) = F(k)/k exactly: the k > 1 branch at 1/k is the k ≤ 1 branch over k (so the two
    series of F, in k² and in 1/k², have the same coefficients)."""
    inner, outer = uniform.branches("force")
    assert sp.simplify(outer.subs(k, 1 / k) - inner / k) == 0
    z, inf = uniform.exact_series("force", 9)
    assert all(z[j + 1] == inf[j] for j in range(8))
