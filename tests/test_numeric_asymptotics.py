"""numeric.asymptotics: float64 evaluators against mpmath, error bounds, composite trajectory.

References: the SymPy expressions of :mod:`asymptotics` evaluated in mpmath (for the float64
transcription), the exact ₂F₁ slip time of :mod:`similarity` and its exact orbit (for the
errors), mpmath's ``polylog`` (for Li₂).  Nothing is compared with the numeric code's own output.
"""

from __future__ import annotations

import math
import subprocess
import sys

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from contensou_sym import asymptotics as A
from contensou_sym.derive.slip_time_quadrature import reference_stop_time
from contensou_sym import similarity as S
from contensou_sym.numeric import asymptotics as N
from contensou_sym.symbols import mu, q_0, q_ratio, u_0, v_0


def test_generated_block_is_current():
    from contensou_sym import codegen

    assert codegen.is_current("numeric/_asymptotics_generated.py"), "stale: run `contensou-sym regenerate`"


def test_dilog_against_mpmath():
    z = np.concatenate([[0.0], np.geomspace(1e-8, 1e12, 400), [0.999999, 1.0, 1.000001]])
    got = N.dilog_neg(z)
    with mp.workdps(40):
        ref = [mp.polylog(2, -mp.mpf(float(x))) for x in z]
    rel = [abs(g - r) / abs(r) if r != 0 else abs(g) for g, r in zip(got, ref)]
    assert max(float(e) for e in rel) < 4e-16 * 8


@pytest.fixture(scope="module")
def orders_mp():
    return {n: sp.lambdify((mu, u_0, v_0), A.stop_time_asymptotic(n), "mpmath") for n in (0, 1, 2)}


@pytest.fixture(scope="module")
def exact_mp():
    return sp.lambdify((mu, u_0, v_0), S.stop_time(), "mpmath")


def test_float64_matches_the_expression(orders_mp):
    rng = np.random.default_rng(6)
    mus = 10 ** rng.uniform(-5, 0, 60)
    u0s = 10 ** rng.uniform(-3, 3, 60)
    k0s = 10 ** rng.uniform(-6, 8, 60)
    v0s = mus * u0s * k0s
    for n in (0, 1, 2):
        got = N.stop_time_asymptotic(mus, u0s, v0s, n)
        with mp.workdps(40):
            ref = [orders_mp[n](mp.mpf(float(m)), mp.mpf(float(u)), mp.mpf(float(v))) for m, u, v in zip(mus, u0s, v0s)]
        rel = max(float(abs(g - r) / r) for g, r in zip(got, ref))
        assert rel < 2e-15, (n, rel)


def test_axes_are_exact():
    m = 0.02
    for n in (0, 1, 2):
        assert N.stop_time_asymptotic(m, 0.0, 2.0, n) == pytest.approx(3 * math.pi * 2.0 / 7, rel=1e-15)
        assert N.stop_time_asymptotic(m, 2.0, 0.0, n) == pytest.approx(16 * 2.0 / (5 * m), rel=1e-15)


@pytest.mark.parametrize("n", [0, 1, 2])
def test_error_bound_holds(exact_mp, orders_mp, n):
    # the stored bound against the exact slip time, off the benchmark's grid of μ and k_0
    with mp.workdps(60):
        for m_ in (0.3, 0.047, 0.0021, 3.3e-5):
            M = mp.mpf(m_)
            bound = float(N.stop_time_error_bound(m_, n))
            for k0 in (0.0, 0.07, 1.3, 47.0, 2.2e3, 1.7e5, 3.1e7, 4.4e10):
                V0 = M * mp.mpf(k0)
                ref = exact_mp(M, mp.mpf(1), V0)
                err = float(abs(orders_mp[n](M, mp.mpf(1), V0) - ref) / ref)
                assert err <= bound, (n, m_, k0, err, bound)


def test_asymptotic_law_choice():
    law = N.asymptotic_law(1e-6, 0.01)
    assert law is not None and law.max_rel_error <= 1e-6
    # the order below does not meet the tolerance (cheapest that is good enough)
    assert law.order == 0 or float(N.stop_time_error_bound(0.01, law.order - 1)) > 1e-6
    assert N.asymptotic_law(1e-30, 0.3) is None
    assert float(law.stop_time(0.01, 1.0, 1.0)) == float(N.stop_time_asymptotic(0.01, 1.0, 1.0, law.order))


def test_bad_input():
    with pytest.raises(ValueError, match="mu"):
        N.stop_time_asymptotic(-0.1, 1, 1)
    with pytest.raises(ValueError, match="mu"):
        N.stop_time_asymptotic(2.0, 1, 1)
    with pytest.raises(ValueError, match="u0"):
        N.stop_time_asymptotic(0.1, float("nan"), 1)
    with pytest.raises(ValueError, match="v0"):
        N.stop_time_asymptotic(0.1, 1, -1)
    with pytest.raises(ValueError, match="both be 0"):
        N.stop_time_asymptotic(0.1, 0, 0)
    with pytest.raises(ValueError, match="order"):
        N.stop_time_asymptotic(0.1, 1, 1, order=3)
    with pytest.raises(ValueError, match="tau"):
        N.trajectory_asymptotic(0.1, 1, 1, [-1.0])
    with pytest.raises(ValueError, match="scalars"):
        N.trajectory_asymptotic([0.1, 0.2], 1, 1, 1.0)
    with pytest.raises(ValueError, match="mu"):
        N.stop_time_error_bound(0.5, 1)


def test_numeric_does_not_import_sympy_or_mpmath():
    code = ("import sys, contensou_sym.numeric as cn; cn.stop_time_asymptotic(0.1, 1, 1); "
            "cn.trajectory_asymptotic(0.1, 1, 1, [0.0, 1.0]); "
            "assert 'sympy' not in sys.modules and 'mpmath' not in sys.modules, sorted(sys.modules)")
    subprocess.run([sys.executable, "-c", code], check=True)


# ----------------------------------------------------------------- the composite trajectory

def _exact_trajectory(m_: float, q0: float, npts: int):
    """(τ, u, v) on the exact orbit through (1, q0), parametric in q, at 30 digits."""
    _, v_q = S.orbit()
    vf = sp.lambdify((mu, u_0, v_0, q_0, q_ratio), v_q, "mpmath")
    T = sp.lambdify((mu, u_0, v_0), S.stop_time(), "mpmath")
    with mp.workdps(30):
        M, V0 = mp.mpf(m_), mp.mpf(q0)
        tstar = T(M, mp.mpf(1), V0)
        depth = 14 * math.log(1e3) / (5 * m_ * m_) + 20  # until u ≈ 1e-3 u_0
        out = []
        for x in np.geomspace(1e-4, depth, npts):
            qq = V0 * mp.exp(-x)
            vv = vf(M, mp.mpf(1), V0, V0, qq)
            out.append((float(tstar - T(M, vv / qq, vv)), vv / qq, vv))
        return out, float(tstar)


@pytest.mark.parametrize("order, expected", [(0, 2), (1, 4)])
def test_composite_u_error_rate(order, expected):
    # max_τ |u_c(τ) − u(τ)|/u_0 shrinks like μ² (order 0) and μ⁴ (order 1), v_0 = u_0
    errs = []
    for m_ in (0.04, 0.01):
        pts, _ = _exact_trajectory(m_, 1.0, 30)
        uc, _ = N.trajectory_asymptotic(m_, 1.0, 1.0, np.array([p[0] for p in pts]), order=order)
        errs.append(max(abs(float(a) - float(p[1])) for a, p in zip(uc, pts)))
    slope = math.log(errs[0] / errs[1]) / math.log(4)
    assert expected - 0.5 < slope < expected + 0.5, (errs, slope)


def test_composite_shape():
    m_ = 0.05
    pts, tstar = _exact_trajectory(m_, 1.0, 25)
    taus = np.array([p[0] for p in pts])
    uc, vc = N.trajectory_asymptotic(m_, 1.0, 1.0, taus, order=1)
    _, lnv = N.trajectory_asymptotic(m_, 1.0, 1.0, taus, order=1, log_v=True)
    assert np.all(np.diff(uc) <= 0) and np.all(np.diff(vc) <= 0)
    assert np.allclose(np.exp(lnv), vc, rtol=1e-12, atol=0)
    # ln v in the pivot stage follows the exact one to O(μ²) relative
    for p, l in zip(pts, lnv):
        if float(p[2]) < 1e-30:
            assert abs(l - float(mp.log(p[2]))) < 0.05 * abs(float(mp.log(p[2])))
    # it stops at its own τ*_c, within the order-1 error of the exact τ*
    t_c = float(N.stop_time_asymptotic(m_, 1.0, 1.0, 1))
    assert abs(t_c - tstar) / tstar < float(N.stop_time_error_bound(m_, 1))
    u_end, v_end = N.trajectory_asymptotic(m_, 1.0, 1.0, [1.01 * tstar, 2 * tstar], order=1)
    assert np.all(u_end == 0) and np.all(v_end == 0)
    # axes: exact motions
    u_ax, v_ax = N.trajectory_asymptotic(m_, 0.0, 1.0, [0.5], order=1)
    assert u_ax[0] == 0 and v_ax[0] == pytest.approx(1 - 7 * 0.5 / (3 * math.pi), rel=1e-15)
    u_ax, v_ax = N.trajectory_asymptotic(m_, 1.0, 0.0, [2.0], order=0)
    assert v_ax[0] == 0 and u_ax[0] == pytest.approx(1 - 5 * m_ * 2.0 / 16, rel=1e-15)


def test_issue5_float64_exact_solution_agrees_with_the_references(exact_mp):
    # numeric.stop_time (float64 quadrature of the exact solution) against the ₂F₁ value
    # and the independent quadrature of the raw rates: all three agree, and the order-2 asymptotic
    # value is within its bound of it
    import contensou_sym.numeric as cn

    for m_, v0 in ((0.2, 0.05), (0.01, 0.003), (1e-4, 1.0), (0.05, 30.0)):
        f = float(cn.stop_time(m_, 1.0, v0, law="pade"))
        with mp.workdps(30):
            ref = exact_mp(mp.mpf(m_), mp.mpf(1), mp.mpf(v0))
        assert abs(f - ref) / ref < 1e-14, (m_, v0)
        assert abs(float(N.stop_time_asymptotic(m_, 1.0, v0, 2)) - f) / f <= float(N.stop_time_error_bound(m_, 2)) + 1e-15
    with mp.workdps(25):
        q = reference_stop_time(0.05, 1, 30.0, dps=20)
    assert abs(float(cn.stop_time(0.05, 1.0, 30.0, law="pade")) - q) / q < 1e-14
