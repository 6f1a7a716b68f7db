"""reference.force/moment/moment_about_ic(..., ball=True): Arb balls from first principles.

Each ball must contain the value of the derived closed forms at 45 digits (an independent route:
SymPy's integration of the same model, evaluated by mpmath) at points chosen here and at random
ones, be of relative radius ≤ 10^−(dps−3), and the reference must raise where it cannot be tight.
"""

from __future__ import annotations

import random

import mpmath as mp
import pytest
from flint import arb

from contensou_sym import reference as ref
from contensou_sym.derive import uniform
from contensou_sym.derive.closed_forms import law_value
from contensou_sym.reference import QuadratureError

POINTS = ["0", "1e-25", "0.3", "0.999999", "1", "1.000001", "1.7", "13", "1e8", "3e40"]


def _random_points(seed: int, n: int = 6) -> list[str]:
    rng = random.Random(seed)
    return [repr(10 ** rng.uniform(-6, 6)) for _ in range(n)]


def _closed_form(name: str, kk: str, pressure: str):
    with mp.workdps(50):
        if pressure == "hertz":
            return law_value(name, mp.mpf(kk), 45)
        if mp.mpf(kk) == 0:  # the closed form is 0/0 there: its limit
            return {"force": 0, "moment": mp.mpf(str(uniform.limits("uniform")["M0"].evalf(50)))}[name]
        guard = 10 * abs(int(mp.log10(mp.mpf(kk))))   # the A·E + B·K forms cancel like k^±4
        with mp.workdps(50 + guard):
            return uniform.mpmath_law(name)(mp.mpf(kk))


def _contains(ball: arb, value) -> bool:
    return ball.overlaps(arb(mp.nstr(value, 48)))


@pytest.mark.parametrize("pressure", ["hertz", "uniform"])
@pytest.mark.parametrize("kk", POINTS + _random_points(11))
def test_balls_contain_the_closed_forms(pressure, kk):
    dps = 30
    funcs = {"force": ref.force, "moment": ref.moment, "moment_about_ic": ref.moment_about_ic}
    for name, f in funcs.items():
        if pressure == "uniform" and name == "moment_about_ic":
            continue  # no closed form of M_h under uniform pressure in the derivation's mpmath law
        b = f(kk, dps, pressure, ball=True)
        value = _closed_form(name, kk, pressure)
        if kk == "0" and name == "force":
            assert b == 0
            continue
        assert _contains(b, value), (name, kk, b, value)
        assert b.rad() <= abs(b).lower() * arb(10) ** (3 - dps), (name, kk, b)


@pytest.mark.parametrize("kk", ["0.25", "2.5"])
def test_balls_contain_the_mpmath_quadrature(kk):
    """The 2-D tanh-sinh quadrature of the same module (no Arb) at 35 digits lies in the ball."""
    for f in (ref.force, ref.moment, ref.moment_about_ic):
        assert _contains(f(kk, 30, ball=True), f(kk, 35))


def test_limits_at_infinity():
    assert ref.force("inf", 30, ball=True) == 1 and ref.moment(float("inf"), 30, ball=True) == 0
    with pytest.raises(ValueError, match="infinite"):
        ref.moment_about_ic("inf", 30, ball=True)


def test_tighter_with_more_digits():
    lo, hi = ref.moment("0.7", 20, ball=True), ref.moment("0.7", 60, ball=True)
    assert hi.rad() < lo.rad() * arb(10) ** -35 and lo.contains(hi)


def test_a_k_indistinguishable_from_one_raises():
    """A decimal k within 2^−130 of 1: the ball cannot tell the branch, so it raises (no wide ball)."""
    with pytest.raises(QuadratureError, match="too close to 1"):
        ref.force("1." + "0" * 60 + "1", 30, ball=True)


@pytest.mark.parametrize("bad", ["yes", 1, None])
def test_ball_flag_is_a_bool(bad):
    with pytest.raises(ValueError, match="ball"):
        ref.force(0.5, 30, ball=bad)


def test_bad_k_still_raises_with_ball():
    with pytest.raises(ValueError, match="k"):
        ref.moment(-1, 30, ball=True)


# ---------------------------------------------------------------- the slip time τ* (Padé law)

STOP_POINTS = [(0.05, 1.0, 1.0), (0.9, 0.2, 3.0), (0.3, 1.0, 1e-3), (1e-3, 1.0, 1e3), (1.0, 1e3, 1e-3),
               (0.5, 0.0, 2.0), (0.5, 2.0, 0.0), ("1e-6", "1", "1"), (0.3, 1.0, 1e60)]


def _closed_form_stop_time(mu, u0, v0):
    """The derivation's τ* (₂F₁ closed form of similarity.stop_time) at 45 digits."""
    import sympy as sp

    from contensou_sym.derive import similarity
    from contensou_sym.derive.symbols import mu as MU, u_0, v_0

    if float(u0) == 0:
        return 3 * mp.pi * mp.mpf(v0) / 7
    if float(v0) == 0:
        return 16 * mp.mpf(u0) / (5 * mp.mpf(mu))
    expr = similarity.stop_time().subs({MU: sp.Rational(str(mu)) if isinstance(mu, str) else sp.Rational(mu),
                                        u_0: sp.Rational(str(u0)) if isinstance(u0, str) else sp.Rational(u0),
                                        v_0: sp.Rational(str(v0)) if isinstance(v0, str) else sp.Rational(v0)})
    return mp.mpf(str(sp.N(expr, 45)))


@pytest.mark.parametrize("mu, u0, v0", STOP_POINTS)
def test_pade_stop_time_ball_contains_the_closed_form_and_the_taylor_solver(mu, u0, v0):
    b = ref.stop_time(mu, u0, v0, law="pade", dps=30, ball=True)
    assert b.rad() <= abs(b).lower() * arb(10) ** -27
    with mp.workdps(50):
        assert _contains(b, _closed_form_stop_time(mu, u0, v0))
    assert _contains(b, ref.stop_time(mu, u0, v0, law="pade", dps=35))


def test_stop_time_ball_of_the_exact_law_raises():
    with pytest.raises(QuadratureError, match="exact-law"):
        ref.stop_time(0.3, 1, 1, law="exact", ball=True)


def test_stop_time_ball_checks_its_arguments():
    with pytest.raises(ValueError, match="mu"):
        ref.stop_time(0, 1, 1, law="pade", ball=True)
    with pytest.raises(ValueError, match="ball"):
        ref.stop_time(0.3, 1, 1, law="pade", ball="yes")
