"""Successive-precision torture tests of ``contensou_sym.reference`` (mpmath's own habit).

The same first-principles quadrature run at two working precisions must agree to the lower one:
an error of the quadrature (a missed endpoint singularity, a too-early convergence test, a
catastrophic cancellation) does not shrink with the precision the way rounding does.  The k are
the hard places of the law, as exact decimal strings (so that every precision sees the same k):
1 ± 10^−j (the branch point at k = 1, where F and M are only C²), tiny k (F ~ 3πk/8) and huge
k (F → 1, M ~ 1/(5k), M_h ~ k).  Every public call leaves ``mp.dps`` and ``mp.prec`` as it found
them, also when it raises.
"""

from __future__ import annotations

import pytest
from mpmath import mp

from contensou_sym import reference as ref

NEAR_ONE = [s for j in (3, 8, 15) for s in (f"1.{'0' * (j - 1)}1", f"0.{'9' * j}")]
HARD_K = NEAR_ONE + ["1e-30", "1e30"]
QUANTITIES = ("force", "moment", "moment_about_ic")
LADDER = (20, 30, 50)


def _agree(lo, hi, digits):
    """|lo − hi| ≤ 10^(1 − digits)·|hi|: equal to ``digits`` digits up to the rounding of the last."""
    with mp.workdps(max(digits, 15) + 20):
        return abs(mp.mpf(lo) - mp.mpf(hi)) <= mp.mpf(10) ** (1 - digits) * abs(mp.mpf(hi))


@pytest.fixture(scope="module")
def values():
    """{(k, dps): (F, M, M_h)}, one 2-D quadrature per (k, dps) (reference caches the triple)."""
    return {(k, d): tuple(getattr(ref, q)(k, dps=d) for q in QUANTITIES) for k in HARD_K for d in LADDER}


@pytest.mark.slow
@pytest.mark.parametrize("k", HARD_K)
def test_friction_law_agrees_with_itself_at_higher_precision(values, k):
    for lo, hi in ((20, 30), (30, 50), (20, 50)):
        for name, a, b in zip(QUANTITIES, values[k, lo], values[k, hi]):
            assert _agree(a, b, lo), (name, k, lo, hi, a, b)


def test_the_ladder_is_not_trivially_equal(values):
    """The values at dps 50 carry more digits than at dps 20 (no silent rounding to 15 digits)."""
    k = "1.001"
    with mp.workdps(60):
        assert values[k, 50][0] != values[k, 20][0]
        assert not _agree(values[k, 20][0], values[k, 50][0], 30)


@pytest.mark.slow
@pytest.mark.parametrize("k", ["1.001", "1e30"])
def test_friction_law_at_dps_80(values, k):
    top = tuple(getattr(ref, q)(k, dps=80) for q in QUANTITIES)
    for name, a, b in zip(QUANTITIES, values[k, 50], top):
        assert _agree(a, b, 50), (name, k, a, b)


def test_limits_at_the_ends_are_reached():
    """At the ends the ladder converges to the known limits (F → 3πk/8, M → 3π/16; F → 1, kM → 1/5),
    with remainders O(k³) and O(1/k²) that are far below the precision used."""
    with mp.workdps(40):
        assert _agree(ref.force("1e-30", dps=30), 3 * mp.pi / 8 * mp.mpf("1e-30"), 30)
        assert _agree(ref.moment("1e-30", dps=30), 3 * mp.pi / 16, 30)
        assert _agree(ref.force("1e30", dps=30), 1, 30)
        assert _agree(ref.moment("1e30", dps=30) * mp.mpf("1e30"), mp.mpf(1) / 5, 30)


STOP_POINTS = [("0.05", "1", "1"),          # k0 = 20
               ("0.3", "1", "0.3")]         # k0 = 1: the break of the exact law


@pytest.mark.slow
@pytest.mark.parametrize("law", ["exact", "pade"])
@pytest.mark.parametrize("mu, u0, v0", STOP_POINTS)
def test_stop_time_agrees_with_itself_at_higher_precision(mu, u0, v0, law):
    a = ref.stop_time(mu, u0, v0, law=law, dps=20)
    b = ref.stop_time(mu, u0, v0, law=law, dps=30)
    with mp.workdps(40):
        assert abs(a - b) <= mp.mpf("1e-19") * b, (law, mu, u0, v0, a, b)


# ------------------------------------------------------------ the caller's precision is kept

def _calls():
    """(name, thunk, raises): every public function, with good and with bad input."""
    good = [
        ("force", lambda: ref.force("0.5", dps=20), None),
        ("transverse_force", lambda: ref.transverse_force("2", dps=20), None),
        ("moment", lambda: ref.moment("0.5", dps=20), None),
        ("moment_about_ic", lambda: ref.moment_about_ic("0.5", dps=20), None),
        ("normal_load", lambda: ref.normal_load(dps=20), None),
        ("force inf", lambda: ref.force("inf", dps=20), None),
        ("stop_time pade", lambda: ref.stop_time("0.05", "1", "1", law="pade", dps=20), None),
        ("stop_time axis", lambda: ref.stop_time("0.05", "1", "0", law="exact", dps=20), None),
        ("trajectory pade", lambda: ref.trajectory("0.05", "1", "1", "1", law="pade", dps=20), None),
        ("sphere_stop_time", lambda: ref.sphere_stop_time("0.05", "0", "1", law="pade", dps=20), None),
        ("sphere_trajectory", lambda: ref.sphere_trajectory("0.05", "0", "1", "0.5", law="exact", dps=20), None),
    ]
    bad = [
        ("force k < 0", lambda: ref.force("-1", dps=20), ValueError),
        ("force NaN", lambda: ref.force(float("nan"), dps=20), ValueError),
        ("force text", lambda: ref.force("one", dps=20), ValueError),
        ("moment dps", lambda: ref.moment("0.5", dps=10), ValueError),
        ("moment_about_ic dps type", lambda: ref.moment_about_ic("0.5", dps=20.5), ValueError),
        ("normal_load dps", lambda: ref.normal_load(dps="50"), ValueError),
        ("transverse_force type", lambda: ref.transverse_force([1], dps=20), ValueError),
        ("stop_time law", lambda: ref.stop_time("0.05", "1", "1", law="coulomb", dps=20), ValueError),
        ("stop_time mu > 1", lambda: ref.stop_time("2", "1", "1", law="exact", dps=20), ValueError),
        ("stop_time u0 < 0", lambda: ref.stop_time("0.05", "-1", "1", law="pade", dps=20), ValueError),
        ("stop_time v0 inf", lambda: ref.stop_time("0.05", "1", "inf", law="exact", dps=20), ValueError),
        ("trajectory tau < 0", lambda: ref.trajectory("0.05", "1", "1", "-1", law="exact", dps=20), ValueError),
        ("trajectory dps", lambda: ref.trajectory("0.05", "1", "1", "1", law="pade", dps=3), ValueError),
        ("sphere_trajectory mu", lambda: ref.sphere_trajectory("0", "1", "1", "1", law="pade", dps=20), ValueError),
    ]
    return good + bad


@pytest.mark.parametrize("outer", [15, 23, 61])
def test_public_calls_leave_dps_and_prec_alone(outer):
    with mp.workdps(outer):
        prec = mp.prec
        for name, call, raises in _calls():
            if raises is None:
                call()
            else:
                with pytest.raises(raises):
                    call()
            assert (mp.dps, mp.prec) == (outer, prec), name
