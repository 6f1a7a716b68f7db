"""The uniform-pressure kernels' building blocks: the log form of each branch (symbolic), the
committed fits and their check, the straight-line logarithm (against mpmath, within its a-priori
bound), the NumPy twin against the compiled loops (bit for bit), and the stated budget against
the measured errors."""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

import contensou_sym.numeric as cn
from contensou_sym.derive import contact, uniform_fits
from contensou_sym.derive.symbols import m_param
from contensou_sym.generate import _uniform_kernel_data, logarithm, uniform_kernels as uk
from contensou_sym.generate import straight_line as sl
from contensou_sym.numeric import _uniform_generated as ug
from contensou_sym.numeric._kernels import BACKEND
from contensou_sym.verification import oracle

NAMES = contact.QUANTITIES


def test_the_force_is_one_function_of_m_on_both_sides():
    assert uniform_fits.force_is_one_function()


@pytest.mark.parametrize("name, side", uniform_fits.TARGETS)
def test_target_times_weight_is_the_branch(name, side):
    """w(k)·G(m) at m = k^±2 is the branch of contact.branches (symbolically)."""
    from contensou_sym.derive.symbols import k

    G = uniform_fits.target(name, side).subs(m_param, k**2 if side == "inner" else 1 / k**2)
    branch = contact.branches(name, "uniform")[0 if side == "inner" else 1]
    for kk in ((sp.Rational(1, 3), sp.Rational(4, 5)) if side == "inner" else (sp.Rational(5, 4), sp.Integer(3))):
        val = (uniform_fits.weight(name, side) * G - branch).subs(k, kk)
        assert abs(sp.N(val, 40)) < 1e-35


@pytest.mark.parametrize("name, side", uniform_fits.TARGETS)
def test_target_value_is_the_closed_form(name, side):
    """target_value(m₁) against mpmath's K, E directly (a different path: no lambdify)."""
    a, b = uniform_fits.parts(name, side)
    A, B = sp.lambdify(m_param, a, "mpmath"), sp.lambdify(m_param, b, "mpmath")
    with mp.workdps(60):
        for m1 in (mp.mpf("1e-9"), mp.mpf("0.3"), mp.mpf("0.999")):
            m = 1 - m1
            want = A(m) * mp.ellipe(m) + B(m) * mp.ellipk(m)
            got, _ = uniform_fits.target_value((name, side), m1, 40)
            assert abs(got / want - 1) < mp.mpf(10) ** -35


def test_committed_fits_certify_and_a_changed_digit_fails(monkeypatch):
    assert uk.data_problems() == []
    fits = dict(_uniform_kernel_data.FITS)
    n, r, t, cert = fits["moment:inner"]
    t = list(t)
    t[2] = t[2] * (1 + 2.0**-30)  # a coefficient of T1 moved by 2^-30
    fits["moment:inner"] = (n, r, tuple(t), cert)
    monkeypatch.setattr(_uniform_kernel_data, "FITS", fits)
    problems = uk.data_problems()
    assert any("FITS['moment:inner']" in p for p in problems), problems


@pytest.mark.parametrize("key", list(_uniform_kernel_data.FITS))
def test_model_error_is_a_quarter_ulp(key):
    *_, (val, _) = _uniform_kernel_data.FITS[key]
    assert abs(float(val)) <= 2.0**-55


# ------------------------------------------------------------------ the logarithm ---------------

def _log_program() -> sl.Program:
    body, out = logarithm.log_statements(sl.Var("x"), "t")
    return sl.Program(("x",), tuple(body), (out.name,))


def _log_array(x: np.ndarray) -> np.ndarray:
    body = _log_program().body
    ns = {"numpy": np, "math": math, **sl.tables([body])}     # the coefficient table LN_P
    src = "def f(x):\n" + "\n".join(sl.array_lines(body, "    ")) + "\n    return t_log\n"
    exec(src, ns)
    return ns["f"](x)


def test_logarithm_within_its_bound():
    """The straight-line ln against mpmath on floats of its domain [2^-63·√½, 1]: every binade
    down to 2^-63, the floats next to 1, √½ and its neighbours; within the a-priori relative bound
    (which is small)."""
    assert logarithm.model_holds()
    rho = logarithm.relative_bound()
    assert rho < 2.0**-51
    rng = np.random.default_rng(1)
    x = np.concatenate([np.ldexp(rng.uniform(1.0, 2.0, 3000), rng.integers(-63, 0, 3000)),
                        1.0 - np.arange(1, 200) * 2.0**-53, [1.0, 2.0**-63, logarithm.SQRT_HALF * 2.0**-63],
                        np.nextafter(logarithm.SQRT_HALF, [0.0, 1.0]), 1.0 - 2.0**-np.arange(1, 54)])
    x = x[(x > 0) & (x <= 1)]
    got = _log_array(x)
    assert got[x == 1.0].tolist() == [0.0] * int((x == 1.0).sum())
    with mp.workdps(40):
        for xx, g in zip(x.tolist(), got.tolist()):
            if xx == 1.0:
                continue
            want = mp.log(mp.mpf(xx))
            assert abs(mp.mpf(g) / want - 1) <= rho, xx


def test_logarithm_bound_can_fail():
    """A polynomial too short (3 coefficients) is caught by the bound of its model error."""
    assert logarithm.model_holds()
    old = logarithm.NTERMS
    try:
        logarithm.NTERMS = 3
        assert not logarithm.model_holds()
    finally:
        logarithm.NTERMS = old


# ------------------------------------------------------------------ the kernels -----------------

def _samples() -> np.ndarray:
    rng = np.random.default_rng(8)
    j = np.arange(1, 54)
    return np.unique(np.concatenate([
        np.ldexp(rng.uniform(1.0, 2.0, 3000), rng.integers(-1074, 1024, 3000)),
        np.ldexp(rng.uniform(1.0, 2.0, 3000), rng.integers(-10, 10, 3000)),
        1 + 2.0**-j[:-1], 1 - 2.0**-j, 1 + np.arange(1, 50) * 2.0**-52, 1 - np.arange(1, 50) * 2.0**-53,
        [0.0, 5e-324, 1.0, 0.85, 1.2, uk.K_BIG, np.nextafter(uk.K_BIG, 0), np.nextafter(uk.K_BIG, np.inf),
         np.finfo(np.float64).max, np.inf]]))


@pytest.mark.skipif(BACKEND != "numba", reason="numba is not installed (the NumPy twin is the only path)")
@pytest.mark.parametrize("fname, nout", [("force", 1), ("moment", 1), ("moment_about_ic", 1), ("friction", 2)])
def test_numpy_twin_is_the_compiled_loop_bit_for_bit(fname, nout):
    ks = _samples()
    outs = [np.empty_like(ks) for _ in range(nout)]
    assert getattr(ug, f"{fname}_loop")(ks, *outs) == 0
    with np.errstate(all="ignore"):
        twins = getattr(ug, f"{fname}_array")(ks)
    for a, b in zip(outs, twins):
        assert (a.view(np.uint64) == b.view(np.uint64)).all()


def test_friction_is_force_and_moment():
    ks = _samples()
    F, M = cn.friction(ks, pressure="uniform")
    assert (F == cn.force(ks, pressure="uniform")).all() and (M == cn.moment(ks, pressure="uniform")).all()


def test_limits_and_k_one():
    L = {"force": (0.0, 1.0), "moment": (2 / 3, 0.0), "moment_about_ic": (2 / 3, math.inf)}
    for name, (at0, atinf) in L.items():
        f = getattr(cn, name)
        assert f(0.0, pressure="uniform") == at0 and f(math.inf, pressure="uniform") == atinf
    from contensou_sym.derive.uniform import mpmath_law

    with mp.workdps(40):
        for name in NAMES:
            X = mpmath_law(name)(mp.mpf(1))
            got = float(getattr(cn, name)(1.0, pressure="uniform"))
            assert abs(mp.mpf(got) - X) <= math.ulp(float(X)), name


@pytest.mark.parametrize("name", NAMES)
def test_measured_error_within_the_stated_budget(name):
    """On every-float samples (normal values) the error of each range is within its model error
    plus its a-priori bound (as stated in the generated file's header), and within ULP_BOUND;
    the reference: the closed forms with guard digits, their series beyond 2^±30."""
    ks = _samples()
    ks = ks[np.isfinite(ks) & (ks > 2.0**-1022)][::4]
    got = getattr(cn, name)(ks, pressure="uniform")
    refs = [uk.reference(name, float(x)) for x in ks]
    err = oracle.ulp_error(got, refs)
    normal = np.abs(got) >= 2.0**-1022
    b = uk.evaluation_bound(name)
    for label, lo, hi in uk.domains(name):
        key = {"[0, 1]": "inner", "(1, 2]": "outer", "(1, inf]": "outer", "(2, inf]": "far"}[label]
        key = {"far": "moment:outer:far"}.get(key, f"{name}:{'inner' if name == 'force' else key}")
        model = abs(float(_uniform_kernel_data.FITS[key][3][0])) * 2**53
        part = ((ks > lo) | (lo == 0)) & (ks <= hi) & normal
        assert err[part].max() <= model + b[label], label
    assert err.max() <= oracle.ULP_BOUND[f"uniform.{name}"]
