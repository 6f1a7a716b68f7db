"""The generated friction law in float64 against the closed forms in mpmath (≥ 40 digits)."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import contensou_sym.numeric as cn
from contensou_sym.verification import oracle
from contensou_sym.numeric import _friction_generated as g

FUNCS = {"force": cn.force, "moment": cn.moment, "moment_about_ic": cn.moment_about_ic}


@pytest.fixture(scope="module")
def points() -> np.ndarray:
    return oracle.sample_points(3000, seed=7)


@pytest.fixture(scope="module")
def refs(points):
    return {name: oracle.references(name, points) for name in FUNCS}


@pytest.mark.parametrize("name", list(FUNCS))
def test_within_3_ulp(name, points, refs):
    err = oracle.ulp_error(FUNCS[name](points), refs[name])
    worst = int(np.argmax(err))
    assert err.max() <= oracle.ULP_BOUND[name], f"{name}: {err.max():.2f} ulp at k = {points[worst]!r}"


def test_friction_is_force_and_moment(points):
    F, M = cn.friction(points)
    assert np.array_equal(F, cn.force(points)) and np.array_equal(M, cn.moment(points))


@pytest.mark.parametrize("name", ["force", "moment", "moment_about_ic", "friction", "force_pade", "moment_pade"])
def test_numpy_path_gives_the_same_numbers(name, points):
    """The NumPy twins (same expression trees) give the loop kernels' numbers bit for bit
    (the NumPy path calls libm atan elementwise, as the compiled one does)."""
    nout = 2 if name == "friction" else 1
    outs = [np.empty_like(points) for _ in range(nout)]
    assert getattr(g, f"{name}_loop")(points, *outs) == 0
    with np.errstate(all="ignore"):
        arr = getattr(g, f"{name}_array")(points)
    for a, b in zip(outs, arr):
        b = np.broadcast_to(b, a.shape)
        same = (a == b) | (np.isinf(a) & np.isinf(b))
        diff = np.abs(a[~same] - b[~same]) / np.spacing(np.abs(a[~same]))
        assert diff.size == 0, f"{name}: numpy path differs by up to {diff.max()} ulp at k = {points[~same][:3]}"


def test_numpy_fallback_in_subprocess(points):
    """With CONTENSOU_SYM_NO_NUMBA=1 the package runs without numba and gives the same values."""
    ks = points[::7]
    code = ("import json,sys,numpy as np; import contensou_sym.numeric as cn; "
            "k=np.array(json.loads(sys.stdin.read())); "
            "print(json.dumps([cn.backend(), cn.force(k).tolist(), cn.moment(k).tolist(), "
            "cn.moment_about_ic(k).tolist()]))")
    env = dict(os.environ, CONTENSOU_SYM_NO_NUMBA="1")
    out = subprocess.run([sys.executable, "-c", code], input=json.dumps(ks.tolist()), env=env,
                         capture_output=True, text=True, check=True)
    backend, *vals = json.loads(out.stdout.replace("Infinity", "1e999"))
    assert backend == "numpy"
    for name, v in zip(FUNCS, vals):
        here = FUNCS[name](ks)
        v = np.array(v, dtype=float)
        ok = v == here
        assert ok.all(), f"{name}: fallback differs at k = {ks[~ok][:3]}"


def test_import_does_not_pull_sympy_or_mpmath():
    code = "import sys, contensou_sym.numeric as cn; cn.friction(2.0); print(sorted(m for m in sys.modules if m.split('.')[0] in ('sympy', 'mpmath')))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_exact_limits_and_special_values():
    assert cn.force(np.inf) == 1.0 and cn.moment(np.inf) == 0.0 and cn.moment_about_ic(np.inf) == np.inf
    assert cn.force(0.0) == 0.0
    assert cn.force_pade(np.inf) == 1.0 and cn.moment_pade(np.inf) == 0.0
    assert cn.force(5e-324) > 0 and cn.moment(1e300) > 0


def test_scalars_arrays_broadcasting():
    assert isinstance(cn.force(0.5), float) and np.ndim(cn.force(0.5)) == 0
    k = np.linspace(0, 3, 12).reshape(3, 4)
    assert cn.moment(k).shape == (3, 4) and cn.moment(k).dtype == np.float64
    F, M = cn.friction([[0.5], [2.0]])
    assert F.shape == (2, 1) and M.shape == (2, 1)
    assert cn.force([]).shape == (0,)


@pytest.mark.parametrize("bad, why", [(-1.0, "non-negative"), (np.nan, "NaN"), ("x", "real"),
                                      ([1.0, -0.0, -2.0], "non-negative"), (1j, "real")])
@pytest.mark.parametrize("fn", [cn.force, cn.moment, cn.moment_about_ic, cn.friction, cn.force_pade])
def test_bad_k_raises(fn, bad, why):
    with pytest.raises(ValueError, match=f"k .*{why}|k must be a {why}"):
        fn(bad)


def test_pade_matches_its_formula():
    """The generated fits against (1.4), (1.6) as derived, in mpmath: ≤ 3 ulp, exact limits."""
    import mpmath as mp
    import sympy as sp

    from contensou_sym import pade
    from contensou_sym.symbols import k as K

    ks = np.concatenate([10 ** np.linspace(-300, 300, 601), [0.0, 1.0, np.inf]])
    for fn, expr in ((cn.force_pade, pade.force_pade()), (cn.moment_pade, pade.moment_pade())):
        f = sp.lambdify(K, expr, "mpmath")
        with mp.workdps(40):
            refs = [f(mp.mpf(x)) if np.isfinite(x) else mp.mpf(sp.limit(expr, K, sp.oo)) for x in ks]
        err = oracle.ulp_error(fn(ks), refs)
        assert err.max() <= oracle.ULP_BOUND[fn.__name__], f"{fn.__name__}: {err.max():.2f} ulp at k = {ks[np.argmax(err)]!r}"


# ------------------------------------------------------------------ dimensional law ------------

def test_contact_friction_directions_and_magnitudes():
    v = np.array([[3.0, 4.0], [0.0, -2.0]])
    omega = np.array([2.0, -1.0])
    force, mom = cn.contact_friction(v, omega, eps=0.5, N=10.0, f=0.3)
    k = np.array([5.0 / (0.5 * 2.0), 2.0 / 0.5])
    F, M = cn.friction(k)
    assert np.allclose(force, -(10 * 0.3 * F)[:, None] * v / np.hypot(*v.T)[:, None], rtol=1e-15)
    assert np.allclose(mom, -10 * 0.3 * 0.5 * M * np.sign(omega), rtol=1e-15)


def test_contact_friction_limits():
    f, m = cn.contact_friction([1.0, 0.0], 0.0, 1.0, 2.0, 0.5)  # pure sliding
    assert np.array_equal(f, [-1.0, 0.0]) and m == 0.0
    f, m = cn.contact_friction([0.0, 0.0], 3.0, 0.1, 2.0, 0.5)  # pure pivoting
    assert np.array_equal(f, [0.0, 0.0]) and m == pytest.approx(-2 * 0.5 * 0.1 * 3 * math.pi / 16, rel=1e-15)


def test_contact_friction_at_rest():
    with pytest.raises(ValueError, match="v = 0 and omega = 0"):
        cn.contact_friction([0.0, 0.0], 0.0, 1.0, 1.0, 1.0)
    f, m = cn.contact_friction([[0.0, 0.0], [1.0, 0.0]], 0.0, 1.0, 1.0, 1.0, at_rest="zero")
    assert np.array_equal(f, [[0.0, 0.0], [-1.0, 0.0]]) and np.array_equal(m, [0.0, 0.0])
    f, m = cn.contact_friction([0.0, 0.0], 0.0, 1.0, 1.0, 1.0, at_rest="nan")
    assert np.isnan(f).all() and np.isnan(m)


@pytest.mark.parametrize("kwargs, msg", [
    (dict(v=[1.0, 2.0, 3.0]), "v must have shape"), (dict(eps=0.0), "eps must be positive"),
    (dict(N=-1.0), "N must be non-negative"), (dict(f=np.nan), "f must not be NaN"),
    (dict(omega=np.inf), "omega must be finite"), (dict(at_rest="bogus"), "at_rest"),
])
def test_contact_friction_bad_input(kwargs, msg):
    args = dict(v=[1.0, 0.0], omega=1.0, eps=1.0, N=1.0, f=0.5) | kwargs
    with pytest.raises(ValueError, match=msg):
        cn.contact_friction(**args)
