"""``out=``: the friction functions and the Law methods write into given float64 arrays (NumPy's
convention) and return them, with the same numbers as without ``out``, on both paths."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

import contensou_sym.numeric as cn

KS = np.concatenate([[0.0, 0.5, 1.0, 1.0 + 2.0**-52, 3.0, 1e10, 1e300, np.inf], np.logspace(-3, 3, 37)])
SINGLE = ("force", "moment", "moment_about_ic")


@pytest.mark.parametrize("pressure", ["hertz", "uniform"])
@pytest.mark.parametrize("name", SINGLE)
def test_out_receives_the_same_numbers(name, pressure):
    f = getattr(cn, name)
    out = np.full_like(KS, -7.0)
    res = f(KS, pressure=pressure, out=out)
    assert res is out
    assert np.array_equal(out, f(KS, pressure=pressure))


@pytest.mark.parametrize("pressure", ["hertz", "uniform"])
def test_friction_out_pair(pressure):
    F, M = np.empty_like(KS), np.empty_like(KS)
    rf, rm = cn.friction(KS, pressure=pressure, out=(F, M))
    assert rf is F and rm is M
    F2, M2 = cn.friction(KS, pressure=pressure)
    assert np.array_equal(F, F2) and np.array_equal(M, M2)


def test_out_of_other_layouts():
    """A non-contiguous out and a 2-d one (k of the same shape), and out = k (in place)."""
    big = np.empty(2 * KS.size)
    strided = big[::2]
    cn.force(KS, out=strided)
    assert np.array_equal(strided, cn.force(KS))
    k2 = KS[:44].reshape(4, 11)
    o2 = np.empty((4, 11))
    assert np.array_equal(cn.moment(k2, out=o2), cn.moment(k2))
    k = KS.copy()
    want = cn.force(KS)
    cn.force(k, out=k)
    assert np.array_equal(k, want)


def test_law_methods_take_out():
    for tol in (1e-3, 1e-5, 1e-12):
        law = cn.law(tol)
        F, M = np.empty_like(KS), np.empty_like(KS)
        assert law.force(KS, out=F) is F and np.array_equal(F, law.force(KS))
        assert law.moment(KS, out=M) is M and np.array_equal(M, law.moment(KS))
        F2, M2 = np.empty_like(KS), np.empty_like(KS)
        rf, rm = law.force_and_moment(KS, out=(F2, M2))
        assert rf is F2 and rm is M2
        F3, M3 = law.force_and_moment(KS)
        assert np.array_equal(F2, F3) and np.array_equal(M2, M3)


def test_bad_out_names_out():
    with pytest.raises(ValueError, match="out must have the shape"):
        cn.force(KS, out=np.empty(3))
    with pytest.raises(ValueError, match="out must have dtype float64"):
        cn.force(KS, out=np.empty(KS.size, dtype=np.float32))
    with pytest.raises(ValueError, match="out must be a tuple of 2"):
        cn.friction(KS, out=np.empty_like(KS))
    with pytest.raises(ValueError, match="out must be a tuple of 2"):
        cn.law(1e-5).force_and_moment(KS, out=(np.empty_like(KS),))


def test_numpy_path_fills_out_too():
    code = ("import json, numpy as np, contensou_sym.numeric as cn; "
            f"k = np.array({KS.tolist()!r}); F = np.empty_like(k); M = np.empty_like(k); "
            "r = cn.friction(k, out=(F, M)); o = np.empty_like(k); cn.moment_about_ic(k, out=o); "
            "print(json.dumps([cn.backend(), r[0] is F, F.tolist(), M.tolist(), o.tolist()]))")
    env = dict(os.environ, CONTENSOU_SYM_NO_NUMBA="1")
    res = subprocess.run([sys.executable, "-c", code.replace("[inf", "[float('inf')").replace(", inf", ", float('inf')")],
                         capture_output=True, text=True, env=env)
    assert res.returncode == 0, res.stderr
    backend, same, F, M, o = json.loads(res.stdout.replace("Infinity", "1e999"))
    assert backend == "numpy" and same
    F0, M0 = cn.friction(KS)
    assert np.array_equal(np.array(F), F0) and np.array_equal(np.array(M), M0)
    assert np.array_equal(np.array(o), cn.moment_about_ic(KS))
