"""numeric.hypergeometric: F = ₂F₁(1, e; 1 + s; −z) of the Padé-law slip time against mpmath
``hyp2f1`` at 40 digits over the family's whole range (μ ∈ (0, 1], z ∈ [0, e^700]) on both paths
(numba loops, NumPy arrays), its truncation bounds against the exact tails, and the resulting
``numeric.stop_time(law="pade")`` against the ₂F₁ closed form of ``similarity.stop_time`` at 30
digits for k0 = v0/(μu0) → 0, → ∞ and near 1.

Bounds claimed (module docstring of ``numeric.hypergeometric``): |ΔF| ≤ 4ε absolute (the
parameters e, s enter as their float64 values from μ, a few ulp each; measured ≈ 1.5ε), G to 4ε
relative, τ* to 1e-14 relative (≤ 1.5|ΔF| plus the rounding of T's three positive terms).
"""

import io
import os
import subprocess
import sys

import mpmath as mp
import numpy as np
import pytest
import sympy as sp

from contensou_sym import similarity
from contensou_sym.numeric import hypergeometric as H
from contensou_sym.numeric import sphere as ns
from contensou_sym.numeric._sphere_generated import orbit_constants
from contensou_sym.symbols import mu as mu_s

EPS = np.finfo(float).eps


def _params(mu):
    c = orbit_constants(np.asarray(mu, dtype=float))
    return c["e"], c["s"]


def _mp_params(m):
    m = mp.mpf(float(m))
    return m**2 / (7 - m**2), 5 * m**2 / (14 - 5 * m**2)


def _sample(n, seed):
    rng = np.random.default_rng(seed)
    mu = 10 ** rng.uniform(-8, 0, n)
    mu[: n // 8] = 1.0
    mu[n // 8: n // 4] = rng.uniform(0.5, 1.0, n // 8)
    lz = np.concatenate([rng.uniform(-40, 700, n // 2), rng.uniform(-3, 3, n - n // 2 - 4),
                         [-np.inf, H.LZ_SPLIT, np.nextafter(H.LZ_SPLIT, 1), 0.0]])
    return mu, lz


def _check_against_mpmath(mu, lz, got):
    worst = 0.0
    with mp.workdps(40):
        for i in range(mu.size):
            em, sm = _mp_params(mu[i])
            z = mp.mpf(0) if lz[i] == -np.inf else mp.exp(mp.mpf(float(lz[i])))
            ref = mp.hyp2f1(1, em, 1 + sm, -z)
            err = float(abs(got[i] - ref)) / EPS
            worst = max(worst, err)
            assert err <= 4, (mu[i], lz[i], got[i], ref)
    assert worst > 0  # the comparison is not vacuous


def test_against_mpmath_hyp2f1():
    mu, lz = _sample(400, 3)
    e, s = _params(mu)
    _check_against_mpmath(mu, lz, H.slip_hyp2f1(e, s, lz))


def test_numpy_path_against_mpmath_and_the_compiled_path():
    """CONTENSOU_SYM_NO_NUMBA=1 in a fresh process: the NumPy path, to 4ε of mpmath and of the
    compiled path (same functions; NumPy's exp/log1p may differ from libm's by an ulp)."""
    mu, lz = _sample(400, 3)
    e, s = _params(mu)
    code = ("import sys, numpy as np; from contensou_sym.numeric import hypergeometric as H; "
            "import io; assert H.BACKEND == 'numpy'; "
            "e, s, lz = np.load(io.BytesIO(sys.stdin.buffer.read())).T; "
            "np.save(sys.stdout.buffer, H.slip_hyp2f1(e, s, lz))")
    buf = io.BytesIO()
    np.save(buf, np.stack([e, s, lz], axis=1))
    env = dict(os.environ, CONTENSOU_SYM_NO_NUMBA="1")
    out = subprocess.run([sys.executable, "-c", code], input=buf.getvalue(), capture_output=True,
                         env=env, check=True).stdout
    got = np.load(io.BytesIO(out))
    _check_against_mpmath(mu, lz, got)
    assert np.max(np.abs(got - H.slip_hyp2f1(e, s, lz))) <= 4 * EPS


@pytest.mark.parametrize("m", [1e-8, 1e-3, 0.1, 0.5, 0.9, 1.0])
def test_connection_constant_is_the_gamma_ratio(m):
    e, s = (float(v) for v in _params(m))
    n = H.terms(np.array([e]), np.array([s]), np.array([10.0]))
    g = H.connection(e, s, n["g_h"], n["g_s"])
    with mp.workdps(40):
        em, sm = _mp_params(m)
        ref = mp.gamma(1 + sm) * mp.gamma(1 - em) / mp.gamma(1 + sm - em)
    assert abs(g - ref) <= 4 * EPS * ref


@pytest.mark.parametrize("m", [1e-6, 0.2, 0.6, 1.0])
@pytest.mark.parametrize("x", [0.5, H.X_SPLIT, 0.3])
def test_truncation_bounds_hold(m, x):
    """The tail after the N terms chosen by the bound, computed exactly, is ≤ TAIL."""
    e, s = (float(v) for v in _params(m))
    with mp.workdps(40):
        em, sm = mp.mpf(e), mp.mpf(s)
        xm = mp.mpf(x)
        n = H._h_terms(e, s, x)
        partial = 1 + sm * mp.fsum(mp.rf(em, k) / mp.factorial(k) * xm**k / (sm + k) for k in range(1, n + 1))
        tail = mp.hyp2f1(em, sm, 1 + sm, xm) - partial
        assert 0 < tail <= H.TAIL, ("H", n, tail)
        y = 1 - x
        ym = 1 - xm
        n = H._s_terms(e, e, s, y)
        partial = mp.fsum(mp.rf(1 + sm - em, k) / mp.rf(2 - em, k) * ym**k for k in range(n + 1))
        tail = sm / (1 - em) * ym * (mp.hyp2f1(1, 1 + sm - em, 2 - em, ym) - partial)
        assert 0 < tail <= H.TAIL, ("S", n, tail)


def test_stop_time_parts_match_the_derivation():
    c = similarity.stop_time_parts()
    expected = (sp.simplify(mu_s * c["T0"]), sp.simplify(c["T1"]), sp.simplify(mu_s * c["K"]))
    for got, exact in zip(ns.STOP_TIME_PARTS, expected):
        assert exact.free_symbols == set()
        assert abs(got - float(exact)) <= EPS * abs(float(exact))


def _closed_form():
    expr = similarity.stop_time()
    syms = sorted(expr.free_symbols, key=str)
    return sp.lambdify(syms, expr, "mpmath"), [str(x) for x in syms]


def test_stop_time_against_the_closed_form_over_k0():
    f, names = _closed_form()
    rng = np.random.default_rng(11)
    mus = np.concatenate([10 ** rng.uniform(-6, 0, 60), [1.0] * 8])
    k0 = np.concatenate([10 ** rng.uniform(-14, 14, 40), 1 + rng.uniform(-1e-6, 1e-6, 14),
                         [1e-300, 1e-30, 1.0, 1e30, 1e250, np.nextafter(1, 0), np.nextafter(1, 2),
                          0.5, 2.0, 1e-3, 1e3, 1e-8, 1e8, 1.1]])
    u0 = 10 ** rng.uniform(-150, 150, mus.size)
    v0 = k0 * mus * u0
    got = ns.stop_time(mus, u0, v0, law="pade")
    worst = 0.0
    with mp.workdps(30):
        for i in range(mus.size):
            args = {"mu": mp.mpf(mus[i]), "u_0": mp.mpf(u0[i]), "v_0": mp.mpf(v0[i])}
            ref = f(*[args[k] for k in names])
            rel = float(abs(got[i] - ref) / ref)
            worst = max(worst, rel)
            assert rel <= 1e-14, (mus[i], u0[i], v0[i], got[i], ref)
    assert worst > 0


@pytest.mark.parametrize("mu, u0, v0", [(5e-324, 5e-324, 1.0), (1e-310, 5e-324, 1.0), (1e-100, 1e-310, 1.0),
                                        (1e-100, 1e-310, 1e-300), (0.3, 5e-324, 1e308), (1.0, 1e307, 5e-324)])
def test_stop_time_in_the_subnormal_corners(mu, u0, v0):
    # q = v0/u0 overflows (or u0/μ is not small): the logs of the speeds themselves give z
    f, names = _closed_form()
    with mp.workdps(30):
        args = {"mu": mp.mpf(mu), "u_0": mp.mpf(u0), "v_0": mp.mpf(v0)}
        ref = f(*[args[k] for k in names])
    got = ns.stop_time(mu, u0, v0, law="pade")
    assert abs(got - ref) <= 1e-14 * ref, (got, ref)


def test_stop_time_axes_and_scaling():
    assert ns.stop_time(0.3, 0.0, 2.0, law="pade") == 3 * np.pi * 2.0 / 7
    assert ns.stop_time(0.3, 2.0, 0.0, law="pade") == 2.0 / 0.3 * (16 / 5)
    assert ns.stop_time(0.3, 0.0, 0.0, law="pade") == 0.0
    a = ns.stop_time(0.2, np.array([1.0, 3.0]), np.array([2.0, 5.0]), law="pade")
    b = ns.stop_time(0.2, np.array([2.0 ** 40, 3 * 2.0 ** 40]), np.array([2.0 ** 41, 5 * 2.0 ** 40]), law="pade")
    assert np.array_equal(np.ldexp(a, 40), b)
