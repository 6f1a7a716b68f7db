"""The double-double helpers for operands with an exact-zero low part give the general helpers'
numbers (emit._dd_lines folds the zeros away; docs/numeric_speed.md), compiled and NumPy.

Random normalized double-doubles (hi = fl(hi + lo)) over many binades; equality is exact
(zero low parts compared by value, so +0 and −0 count as equal: the only allowed difference).
"""

import numpy as np
import pytest

from contensou_sym.numeric import _generated as g

RNG = np.random.default_rng(2024)
N = 4000


def _dd(n):
    """Normalized double-doubles (hi, lo) with hi in ±[1e-30, 1e30]."""
    hi = np.exp(RNG.uniform(-69, 69, n)) * RNG.choice([-1.0, 1.0], n)
    lo = hi * RNG.uniform(-1, 1, n) * 2.0**-54
    s = hi + lo
    return s, lo - (s - hi)


def _double(n):
    return np.exp(RNG.uniform(-69, 69, n)) * RNG.choice([-1.0, 1.0], n)


AH, AL = _dd(N)
BH, BL = _dd(N)
B = _double(N)
CASES = {
    "two_sum": (lambda p: p("_two_sum")(AH, B), lambda p: p("_dd_add")(AH, 0.0, B, 0.0)),
    "dd_add_d": (lambda p: p("_dd_add_d")(AH, AL, B), lambda p: p("_dd_add")(AH, AL, B, 0.0)),
    "dd_add_d, double first": (lambda p: p("_dd_add_d")(AH, AL, B), lambda p: p("_dd_add")(B, 0.0, AH, AL)),
    "two_prod": (lambda p: p("_two_prod")(AH, B), lambda p: p("_dd_mul")(AH, 0.0, B, 0.0)),
    "dd_mul_d": (lambda p: p("_dd_mul_d")(AH, AL, B), lambda p: p("_dd_mul")(AH, AL, B, 0.0)),
    "dd_mul_d, double first": (lambda p: p("_dd_mul_d")(AH, AL, B), lambda p: p("_dd_mul")(B, 0.0, AH, AL)),
    "dd_div_d": (lambda p: p("_dd_div_d")(AH, AL, B), lambda p: p("_dd_div")(AH, AL, B, 0.0)),
    "d_div_dd": (lambda p: p("_d_div_dd")(B, BH, BL), lambda p: p("_dd_div")(B, 0.0, BH, BL)),
    "power of two": (lambda p: (0.25 * BH, 0.25 * BL), lambda p: p("_dd_mul")(0.25, 0.0, BH, BL)),
    "minus one": (lambda p: (-1.0 * BH, -1.0 * BL), lambda p: p("_dd_mul")(-1.0, 0.0, BH, BL)),
}


def _numpy(name):
    return getattr(g, "_np" + name)


def _compiled(name):
    fn = getattr(g, name)
    return np.vectorize(fn, otypes=[float, float])


@pytest.mark.parametrize("path", ["numpy", "compiled"])
@pytest.mark.parametrize("case", list(CASES))
def test_folded_helper_gives_the_general_numbers(case, path):
    folded, general = CASES[case]
    p = _numpy if path == "numpy" else _compiled
    (fh, fl), (gh, gl) = folded(p), general(p)
    assert np.array_equal(fh, gh) and np.array_equal(fl, gl), case


def test_numpy_twin_gives_nan_for_nan():
    F, M = g.friction_array(np.array([np.nan, 0.5, 1.2, 1.7, 3.0]))
    assert np.isnan(F[0]) and np.isnan(M[0]) and np.isfinite(F[1:]).all() and np.isfinite(M[1:]).all()
