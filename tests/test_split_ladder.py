"""The split ladder: the join at k = 1 proved symbolically, the certified errors against an
independent mpmath evaluation of the *printed* (1.3)/(1.5), the float64 kernels in ulps, law(tol)
down to 1e-15."""

from __future__ import annotations

import functools

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

import contensou_sym.numeric as cn
from contensou_sym import contact, split_ladder
from contensou_sym.generate import _split_ladder_data
from contensou_sym.numeric import laws
from contensou_sym.symbols import k
from test_rational import _printed_exact  # the paper's printed (1.3)/(1.5) in mpmath
from contensou_sym.generate import split_laws

SPLIT = [(name, law) for name in ("force", "moment") for law in split_laws.split_ladder(name)]
IDS = [f"{name}-{law.name}" for name, law in SPLIT]
FLOATS = laws._SPLIT
printed_exact = functools.lru_cache(maxsize=None)(_printed_exact)

# k > 1 where the branch point is (1 + 2^-j), the bulk, and far out (y → 1)
K_OUT = [1 + mp.mpf(2) ** -j for j in range(1, 52, 2)] + [mp.mpf(10) ** (mp.mpf(i) / 20) for i in range(1, 241)]


def _printed_values(name: str) -> list:
    F = printed_exact(name)
    with mp.workdps(40):
        return [F(x) for x in K_OUT]


PRINTED = {name: _printed_values(name) for name in ("force", "moment")}


@functools.lru_cache(maxsize=None)
def _coeffs_50(name: str, degree: int) -> tuple[str, ...]:
    return tuple(str(sp.N(c, 50)) for c in split_laws.split_law(name, degree).coeffs)


def _law_mp(law, x):
    """The law at k = x (> 1) from its exact coefficients (to 50 digits), at the working precision."""
    y = mp.sqrt((x - 1) * (x + 1)) / x
    P = mp.polyval([mp.mpf(c) for c in _coeffs_50(law.quantity, law.degree)][::-1], y)
    return P if law.quantity == "force" else P / x


# ================================================================ symbolic claims ===============

def test_branch_point_is_removed_in_y():
    """H(y) is analytic at both ends: its series at y = 0 is a power series and joins the k ≤ 1
    polynomial through y⁴ (C²) but not at y⁵; at y = 1 it is even in u = 1/k."""
    for name in ("force", "moment"):
        h = split_ladder.join(name)
        assert h[1] == 0 and h[3] == 0
        assert split_ladder.even_at_infinity(name)
        inner, _ = contact.branches(name)
        assert sp.simplify(h[0] - (inner * (1 if name == "force" else k)).subs(k, 1)) == 0


@pytest.mark.parametrize("name", ["force", "moment"])
def test_each_law_joins_the_exact_law_c2_at_k_equal_1(name):
    """law(1 + ε) − inner(1 + ε) = c·ε^(5/2) + O(ε³), c ≠ 0, exactly (ℚ(π), on the series in ε):
    value, slope and curvature agree at k = 1; checked for every third committed degree."""
    inner, _ = contact.branches(name)
    eps = sp.Symbol("eps", positive=True)
    y = sp.sqrt(eps * (2 + eps)) / (1 + eps)
    for law in split_laws.split_ladder(name)[:: max(1, len(split_laws.split_ladder(name)) // 3)]:
        P = law.expr_y().subs(split_ladder.Y, y)
        value = P if name == "force" else P / (1 + eps)
        d = sp.series(value - inner.subs(k, 1 + eps), eps, 0, 3).removeO()
        c = sp.simplify(d / eps ** sp.Rational(5, 2))
        # no ε⁰, ε¹, ε², ε^(1/2), ε^(3/2) term; the ε^(5/2) term is there (like the exact law, not C³)
        assert not c.has(eps) and c != 0, (law.name, d)


@pytest.mark.parametrize("name,law", SPLIT, ids=IDS)
def test_end_conditions_hold_exactly(name, law):
    assert sp.simplify(sum(law.coeffs) - (1 if name == "force" else sp.Rational(1, 5))) == 0
    assert tuple(law.coeffs[:5]) == split_ladder.join(name)


# ================================================================ certified errors ==============

@pytest.mark.parametrize("name,law", SPLIT, ids=IDS)
def test_certified_error_against_the_printed_law(name, law):
    with mp.workdps(40):
        val, ys = (mp.mpf(x) for x in _split_ladder_data.SPLIT[f"{name}:{law.degree}"][1])
        worst = max(abs(_law_mp(law, x) / F - 1) for x, F in zip(K_OUT, PRINTED[name]))
        assert worst <= abs(val) * (1 + mp.mpf(10) ** -12)
        assert worst >= abs(val) * mp.mpf("0.5")  # the grid sees the level of the error
        kmax = 1 / mp.sqrt((1 - ys) * (1 + ys))
        F = printed_exact(name)

        def e(x):
            return _law_mp(law, x) / F(x) - 1
        assert abs(e(kmax) - val) <= abs(val) * mp.mpf(10) ** -12
        assert abs(e(mp.mpf(10) ** 30)) <= abs(val) * mp.mpf(10) ** -10  # e → 0 at ∞ (by construction)


def test_split_ladder_improves_with_degree_down_to_float64():
    for name in ("force", "moment"):
        errs = [abs(mp.mpf(_split_ladder_data.SPLIT[f"{name}:{law.degree}"][1][0]))
                for law in split_laws.split_ladder(name)]
        assert errs == sorted(errs, reverse=True)
        assert errs[-1] < 2.0**-53


# ================================================================ float64 ======================

KS_F = np.concatenate([1 + 2.0 ** -np.arange(1, 53), np.logspace(0.002, 8, 120), np.linspace(1.01, 3.0, 60),
                       [1e20, 1e100, 1e160, 1e300]])
KS_IN = np.concatenate([1 - 2.0 ** -np.arange(1, 54), np.logspace(-8, 0, 60), np.linspace(0.01, 1.0, 60), [0.0]])


def _ulps(v: float, ref) -> float:
    return float(abs(mp.mpf(v) - ref) / mp.mpf(np.spacing(abs(v)) if v else 2.0**-1074))


@pytest.mark.parametrize("r", FLOATS, ids=[f"{r.quantity}-{r.name}" for r in FLOATS])
def test_float_kernel_ulps_against_the_law_in_mpmath(r):
    """The float64 kernel against its own law at 40 digits on k > 1: the evaluation error alone."""
    law = split_laws.split_law(r.quantity, r.n)
    vals = r(KS_F)
    with mp.workdps(40):
        worst = max(_ulps(float(v), _law_mp(law, mp.mpf(float(x)))) for v, x in zip(vals, KS_F))
    assert worst <= laws.SPLIT_FLOAT64_ULP


@pytest.mark.parametrize("name", ["force", "moment"])
def test_float_kernels_are_the_exact_polynomial_on_k_le_1(name):
    """On k ≤ 1 every split kernel is the same code, the exact polynomial: ulps against mpmath."""
    inner, _ = contact.branches(name)
    f_in = sp.lambdify(k, inner, "mpmath")
    rs = laws.split_ladder(name)
    first = rs[0](KS_IN)
    for r in rs[1:]:
        np.testing.assert_array_equal(r(KS_IN), first)
    with mp.workdps(40):
        for v, x in zip(first, KS_IN):
            want = f_in(mp.mpf(float(x)))
            if want == 0:
                assert v == 0.0
                continue
            assert _ulps(float(v), want) <= 3


def test_float_kernels_at_the_ends():
    for r in FLOATS:
        if r.quantity == "force":
            # F(∞) = P(1) = 1 exactly for the law; float64 within its bound, never above 1
            assert r(0.0) == 0.0 and 1.0 - laws.SPLIT_FLOAT64_REL <= r(np.inf) <= 1.0 and np.all(r(KS_F) <= 1.0)
        else:
            assert r(np.inf) == 0.0 and abs(r(1e300) * 1e300 * 5 - 1) <= 4e-16
        with pytest.raises(ValueError, match="k"):
            r(-1.0)


# ================================================================ law(tol) ======================

@pytest.mark.parametrize("tol", list(np.logspace(-15, np.log10(0.5), 29)) + [1e-12, 1e-14])
def test_law_is_certified_for_every_tol(tol):
    chosen = cn.law(tol)
    assert chosen.max_error <= tol
    for r in (chosen.force_law, chosen.moment_law):
        if r is not None:
            assert laws.total_error(r) <= tol


def test_law_at_1e_12_is_the_cheapest_law_good_to_it():
    """law(1e-12) takes, for each quantity, the cheapest candidate whose total error is ≤ 1e-12:
    the exact law when it costs no more than every split or ladder law that qualifies."""
    chosen = cn.law(1e-12)
    for q, r in (("force", chosen.force_law), ("moment", chosen.moment_law)):
        ok = [x for x in laws.split_ladder(q) + laws.ladder(q) if laws.total_error(x) <= 1e-12]
        cheapest = min(x.cost for x in ok)
        if r is None:
            assert laws.exact_cost(q) <= cheapest
        else:
            assert r.cost == cheapest < laws.exact_cost(q)


K_PATHS = np.concatenate([np.logspace(-5, 5, 41), 1 + 2.0 ** -np.arange(1, 53, 3), [1e151, 1e200, np.inf]])
# the fused kernels of the pairs law(tol) picks at a few tolerances (each kernel compiles once)
PICKED = sorted({(cn.law(t).force_law.n, cn.law(t).moment_law.n) for t in (1e-3, 1e-5, 1e-6, 1e-7, 1e-8, 1e-12)
                 if isinstance(cn.law(t).force_law, laws.SplitLaw) and isinstance(cn.law(t).moment_law, laws.SplitLaw)})


def _numpy_path_values() -> tuple[list, list]:
    import os
    import subprocess
    import sys

    code = ("import numpy as np, contensou_sym.numeric.laws as L, contensou_sym.numeric._split_laws_generated as G; "
            f"ks = np.array({[repr(float(x)) for x in K_PATHS]!r}, dtype=float); "
            "print(repr(([list(r(ks)) for r in L._SPLIT], "
            f"[[list(v) for v in getattr(G, f'friction_split_{{a}}_{{b}}_array')(ks)] for a, b in {PICKED!r}])))")
    env = dict(os.environ, CONTENSOU_SYM_NO_NUMBA="1")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert res.returncode == 0, res.stderr
    return eval(res.stdout.replace("inf", "float('inf')"))  # noqa: S307 - our own repr of floats


def _worst_ulps(law, values) -> float:
    worst = 0.0
    with mp.workdps(40):
        for v, x in zip(values, K_PATHS):
            x = mp.mpf(float(x))
            if x <= 1:
                continue  # the exact polynomial: test_float_kernels_are_the_exact_polynomial_on_k_le_1
            want = _law_mp(law, x) if mp.isfinite(x) else mp.mpf(1 if law.quantity == "force" else 0)
            worst = max(worst, 0.0 if want == v == 0 else _ulps(float(v), want))
    return worst


def test_both_paths_and_the_fused_kernels_are_within_the_float64_bound():
    """The compiled loops, the NumPy twins and the fused F-and-M kernels (of the pairs law(tol)
    picks): each within SPLIT_FLOAT64_ULP of the law in mpmath."""
    singles, fused = _numpy_path_values()
    for r, row in zip(laws._SPLIT, singles):
        law = split_laws.split_law(r.quantity, r.n)
        assert _worst_ulps(law, row) <= laws.SPLIT_FLOAT64_ULP
        assert _worst_ulps(law, r(K_PATHS)) <= laws.SPLIT_FLOAT64_ULP
    both = {(r.quantity, r.n): r for r in laws._SPLIT}
    for (df, dm), (row_f, row_m) in zip(PICKED, fused):
        chosen = laws.Law("pair", 0.0, 0, both["force", df], both["moment", dm])
        F, M = chosen.force_and_moment(K_PATHS)
        for vals in (row_f, F):
            assert _worst_ulps(split_laws.split_law("force", df), vals) <= laws.SPLIT_FLOAT64_ULP
        for vals in (row_m, M):
            assert _worst_ulps(split_laws.split_law("moment", dm), vals) <= laws.SPLIT_FLOAT64_ULP
        np.testing.assert_array_equal(F[K_PATHS <= 1], chosen.force(K_PATHS[K_PATHS <= 1]))


def test_law_force_and_moment():
    for tol in (1e-5, 1e-8, 1e-12, 1e-3, 1e-15):  # split pair, split and exact, exact, rational, exact
        chosen = cn.law(tol)
        F, M = chosen.force_and_moment(KS_F)
        np.testing.assert_allclose(F, chosen.force(KS_F), rtol=4 * laws.SPLIT_FLOAT64_REL, atol=0)
        np.testing.assert_allclose(M, chosen.moment(KS_F), rtol=4 * laws.SPLIT_FLOAT64_REL, atol=0)
    pair = cn.law(1e-5)
    assert (pair.force_law.n, pair.moment_law.n) in __import__("contensou_sym.numeric._split_laws_generated",
                                                                 fromlist=["PAIRS"]).PAIRS
    with pytest.raises(ValueError, match="k"):
        pair.force_and_moment([1.0, -2.0])


def test_a_changed_digit_of_the_split_data_fails_its_check(monkeypatch):
    data = dict(_split_ladder_data.SPLIT)
    key = "force:10"
    free, cert = data[key]
    i = 8  # the 7th significant digit (free[0] is "±d.dddd…e±x")
    changed = free[0][:i] + ("1" if free[0][i] != "1" else "2") + free[0][i + 1:]
    data[key] = ((changed,) + free[1:], cert)
    monkeypatch.setattr(_split_ladder_data, "SPLIT", data)
    split_laws.split_law.cache_clear()
    try:
        assert any("force:10" in p for p in split_laws.data_problems())
    finally:
        split_laws.split_law.cache_clear()
