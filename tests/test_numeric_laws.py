"""numeric.laws: the float64 ladder and law(tol), against mpmath at 30 digits."""

from __future__ import annotations

import os
import subprocess
import sys

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

import contensou_sym.numeric as cn
from contensou_sym import pade, rational
from contensou_sym.numeric import laws
from contensou_sym.symbols import k
from contensou_sym.generate import ladder_laws

KS = np.concatenate([[0.0], np.logspace(-8, 8, 161), np.linspace(0.01, 3.0, 300)])


def _exact(name: str, ks: np.ndarray) -> list:
    return [pade.exact_value(name, float(x), 30) for x in ks]


REF = {name: _exact(name, KS) for name in ("force", "moment")}


def _max_rel(values: np.ndarray, name: str) -> float:
    worst = 0.0
    for v, x, ref in zip(values, KS, REF[name]):
        if ref == 0:  # F(0) = 0: exact in every law
            assert v == 0.0
            continue
        worst = max(worst, abs(float(mp.mpf(float(v)) / ref - 1)))
    return worst


def test_numeric_laws_import_neither_sympy_nor_mpmath():
    code = ("import sys; import contensou_sym.numeric.laws as L; L.law(1e-2).force(1.0); "
            "bad = [m for m in ('sympy', 'mpmath') if m in sys.modules]; print(bad); sys.exit(bool(bad))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def _rounding_bound(r, t) -> float:
    """Relative rounding bound of the float64 evaluation at t: coefficients, Horner (2 flops per
    degree), t = k/(1 + k) and the last product/quotient; cond(P) = Σ|p_j| t^j / |P(t)|, same Q."""
    u = 2.0**-53
    cP = sum(abs(c) * t**j for j, c in enumerate(r.num)) / abs(mp.polyval(r.num[::-1], t))
    cQ = sum(abs(c) * t**j for j, c in enumerate(r.den)) / abs(mp.polyval(r.den[::-1], t))
    return float((2 * r.n + 3) * u * (cP + cQ) + 6 * u)


@pytest.mark.parametrize("r", laws._LADDER, ids=[f"{r.quantity}-{r.name}" for r in laws._LADDER])
def test_each_float_law_matches_its_exact_law_and_its_certified_error(r):
    exact_law = {(x.family, x.n): x for x in ladder_laws.ladder(r.quantity)}[(r.key.split(":")[1], r.n)]
    vals = r(KS)
    with mp.workdps(30):
        # the exact law in its t-form, coefficients to 40 digits (exact rationals / Q(pi) values)
        num = [mp.mpf(str(sp.N(c, 40))) for c in exact_law.num][::-1]
        den = [mp.mpf(str(sp.N(c, 40))) for c in exact_law.den][::-1]

        def R(x):
            t = x / (1 + x)
            return (t if r.quantity == "force" else 1 - t) * mp.polyval(num, t) / mp.polyval(den, t)
        for v, x in zip(vals, KS):
            want = R(mp.mpf(float(x)))
            if want == 0:
                assert v == 0.0
                continue
            # rounding bound of the float64 evaluation: coefficients, Horner (2 flops per degree),
            # t = k/(1+k) (its error propagates with the slope) and the last products/quotient;
            # cond(P) = Σ|p_j| t^j / |P(t)|, likewise Q
            t = mp.mpf(float(x)) / (1 + mp.mpf(float(x))) if mp.isfinite(float(x)) else mp.mpf(1)
            assert abs(mp.mpf(float(v)) / want - 1) <= _rounding_bound(r, t)
            # and within the kernel's generated (proved, t-independent) rounding bound
            assert abs(mp.mpf(float(v)) / want - 1) <= r.float64_error
    assert _max_rel(vals, r.quantity) <= r.max_error


def test_float_laws_at_the_ends():
    for r in laws.ladder("force"):
        tol = _rounding_bound(r, mp.mpf(1))
        assert r(0.0) == 0.0 and 1.0 - tol <= r(np.inf) <= 1.0
        assert 1.0 - tol <= r(1e300) <= 1.0
        assert np.all(r(KS) <= 1.0) and np.all(np.diff(r(np.sort(KS))) >= -2 * tol)  # monotone up to rounding
    for r in laws.ladder("moment"):
        tol = _rounding_bound(r, mp.mpf(1))
        assert r(np.inf) == 0.0 and abs(r(0.0) / (3 * np.pi / 16) - 1) <= _rounding_bound(r, mp.mpf(0))
        assert abs(r(1e300) * 1e300 * 5 - 1) <= tol
        assert np.all(np.diff(r(np.sort(KS))) <= 2 * tol * r(np.sort(KS))[1:])  # decreasing up to rounding


def test_float_laws_bad_input():
    r = laws.ladder("force")[0]
    for bad in (-1.0, np.nan, [0.5, -0.1], "x"):
        with pytest.raises(ValueError, match="k"):
            r(bad)
    assert r(np.array([[0.5, 2.0]])).shape == (1, 2)
    assert isinstance(r(0.5), np.float64)


@pytest.mark.parametrize("quantity", ["force", "moment", "both"])
@pytest.mark.parametrize("tol", [1.0, 0.4, 0.1, 3e-2, 1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-6, 1e-12, 1e-15])
def test_law_never_returns_a_law_worse_than_tol(tol, quantity):
    chosen = cn.law(tol, quantity)
    assert chosen.max_error <= tol
    names = ("force", "moment") if quantity == "both" else (quantity,)
    for name in names:
        vals = chosen.force(KS) if name == "force" else chosen.moment(KS)
        assert _max_rel(vals, name) <= tol
    assert isinstance(chosen.name, str) and chosen.name


def test_law_is_the_cheapest_that_qualifies():
    """Ranked by the deterministic operation count (numeric/cost.py), ties to the lower degree;
    the candidates are the rational ladder and the split ladder (whose float64 error counts)."""
    for q in ("force", "moment"):
        exact = laws.exact_cost(q)
        for tol in (0.5, 0.05, 5e-3, 5e-4, 1e-4, 1e-8, 1e-12, 1e-14):
            chosen = cn.law(tol, q)
            picked = chosen.force_law if q == "force" else chosen.moment_law
            ok = [r for r in laws.ladder(q) + laws.split_ladder(q) if laws.total_error(r) <= tol]
            if picked is not None:
                assert picked in ok and picked.cost < exact
                assert all((picked.cost, picked.n) <= (r.cost, r.n) for r in ok)
                assert chosen.cost == picked.cost
            else:
                assert not ok or all(r.cost >= exact for r in ok)
                assert chosen.cost == exact


def test_law_costs_are_operation_counts():
    """A rational law of degree n costs its Horner sums: 2 flops per coefficient plus the
    division forming t (or w) and the final one: cost grows by 4 per degree, the same on every
    machine; the exact law, a few hundred, is dearer than every rung."""
    for q in ("force", "moment"):
        rungs = laws.ladder(q)
        for a, b in zip(rungs, rungs[1:]):
            assert b.cost - a.cost == 4 * (b.n - a.n)
        assert all(r.cost < laws.exact_cost(q) for r in rungs)


def test_law_at_half_is_the_papers_fits_or_no_costlier():
    """law(0.5): the Padé fits (1.4) and (1.6) qualify (errors 0.39 and 0.48), and nothing costs less."""
    chosen = cn.law(0.5)
    pade_f = next(r for r in laws.ladder("force") if r.name == "pade[1/1]")
    pade_m = next(r for r in laws.ladder("moment") if r.name == "pade[0/1]")
    assert pade_f.max_error <= 0.5 and pade_m.max_error <= 0.5
    assert chosen.force_law.cost <= pade_f.cost and chosen.moment_law.cost <= pade_m.cost
    assert chosen.moment_law is pade_m


def test_law_falls_back_on_the_exact_law():
    chosen = cn.law(1e-15)
    assert chosen.force_law is None and chosen.moment_law is None
    assert chosen.max_error == laws.EXACT_MAX_REL
    np.testing.assert_array_equal(chosen.force(KS), cn.force(KS))
    np.testing.assert_array_equal(chosen.moment(KS), cn.moment(KS))


def test_exact_law_meets_its_stated_bound():
    for name, fn in (("force", cn.force), ("moment", cn.moment)):
        assert _max_rel(fn(KS), name) <= laws.EXACT_MAX_REL


@pytest.mark.parametrize("tol", [-1.0, 0.0, 1e-16, float("nan"), "0.1", None, True])
def test_law_bad_tol(tol):
    with pytest.raises(ValueError, match="tol"):
        cn.law(tol)


def test_law_bad_quantity():
    with pytest.raises(ValueError, match="quantity"):
        cn.law(0.1, "torque")


def test_numpy_path_agrees_with_the_compiled_one():
    code = ("import numpy as np, contensou_sym.numeric.laws as L; ks = np.logspace(-5, 5, 41); "
            "print(repr([list(r(np.append(ks, np.inf))) for r in L._LADDER]))")
    env = dict(os.environ, CONTENSOU_SYM_NO_NUMBA="1")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    other = eval(r.stdout)  # noqa: S307 - our own repr of floats
    ks = np.append(np.logspace(-5, 5, 41), np.inf)
    for row, law_ in zip(other, laws._LADDER):
        np.testing.assert_allclose(row, law_(ks), rtol=4e-16, atol=0)


# ------------------------------------------------------------------ the stated bound on every float

DMAX = float(np.finfo(np.float64).max)
SUBNORMAL_SPACING = 2.0**-1074
#: subnormal k and results, the smallest normals, tiny and huge k, the top binade and inf
END_KS = np.array([5e-324, 1e-323, 1e-320, 1e-315, 1e-310, 2.2e-308, 2.2250738585072014e-308, 2.3e-308, 1e-307,
                   1e-300, 1e-200, 1.5e-154, 1e-100, 1e-20, 1e-8, 1e8, 1e20, 1e100, 1.4e154, 1e200, 1e300, 1e305,
                   1e307, 1e308, 1.7e308, DMAX, np.inf])
with mp.workdps(40):
    END_REF = {name: [mp.mpf(int(name == "force")) if np.isinf(x) else pade.exact_value(name, float(x), 30)
                      for x in END_KS] for name in ("force", "moment")}


def _within_stated_bound(vals, name: str, bound: float) -> list:
    """The k where |value − exact| > bound·|exact| + 2^-1074: the stated relative bound, and where
    the result is subnormal the spacing of the subnormals (no float is nearer than that)."""
    with mp.workdps(40):
        return [float(x) for v, x, ref in zip(vals, END_KS, END_REF[name])
                if not abs(mp.mpf(float(v)) - ref) <= bound * ref + mp.mpf(SUBNORMAL_SPACING)]


ALL_RUNGS = laws._LADDER + laws._SPLIT


@pytest.mark.parametrize("r", ALL_RUNGS, ids=[r.key for r in ALL_RUNGS])
def test_every_rung_keeps_its_stated_bound_at_the_ends_of_the_floats(r):
    """Each law law(tol) can pick, on both paths (the compiled loop, the NumPy twin), within the error
    law(tol) states for it, from the smallest subnormal through the top binade to inf."""
    bound = laws.total_error(r)
    name = r.key.replace(":", "_")
    loop = np.empty_like(END_KS)
    getattr(r._module, f"{name}_loop")(END_KS, loop)
    for vals in (r(END_KS), loop, getattr(r._module, f"{name}_array")(END_KS)):
        assert np.all(np.isfinite(vals))
        assert not _within_stated_bound(vals, r.quantity, bound)


@pytest.mark.parametrize("tol", [0.5, 0.3, 0.1, 3e-2, 1e-2, 1e-3, 1e-4, 1e-6, 1e-9, 1e-12, 5e-15, 1e-15])
def test_law_keeps_its_max_error_at_the_ends_of_the_floats(tol):
    chosen = cn.law(tol)
    F, M = chosen.force_and_moment(END_KS)
    for name, vals in (("force", chosen.force(END_KS)), ("moment", chosen.moment(END_KS)), ("force", F),
                       ("moment", M)):
        assert not _within_stated_bound(vals, name, chosen.max_error), (chosen.name, name)
