"""The sliding–spinning disk's motion (numeric.disk_motion) against the mpmath reference."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from mpmath import mp, mpf

from contensou_sym import analysis, contact, numeric, reference, uniform
from contensou_sym.symbols import k, kappa2

LEVEL, DPS = 4, 20   # tanh-sinh step 1/16: 19 digits (checked against 1/32 below)


def test_orbit_rates_are_derived():
    psi, H = uniform.disk_orbit_rates()
    F, M = sp.Function("F")(k), sp.Function("M")(k)
    # at a fixed point κ²F = kM the orbit does not move, and H is then the time per unit N
    assert sp.simplify(psi.subs(F, k * M / kappa2)) == 0
    assert sp.simplify(H - kappa2 / (kappa2 * F + M)) == 0


def test_reference_converges():
    s4, _ = uniform.disk_motion_reference(0.4, 5.0, None, "hertz", dps=DPS, level=LEVEL)
    s5, _ = uniform.disk_motion_reference(0.4, 5.0, None, "hertz", dps=DPS, level=LEVEL + 1)
    assert abs(s4 / s5 - 1) < mpf("1e-18")


@pytest.mark.parametrize("pressure, kap, k0", [("hertz", 0.4, 5.0), ("uniform", 0.5, 1.0),
                                               ("uniform", 0.3, 0.02)])
def test_stop_time_against_the_reference(pressure, kap, k0):
    """Interior terminal ratio: the whole time to the stop (the tail of the quadrature included)."""
    s_ref, _ = uniform.disk_motion_reference(kap, k0, None, pressure, dps=DPS, level=LEVEL)
    got = numeric.disk_motion(kap, k0, 1.0, pressure=pressure)   # v0 = k0, u0 = aω0 = 1
    assert abs(mpf(got.stop_time) / s_ref - 1) < mpf("2e-15")
    assert got.terminal_ratio == numeric.disk_terminal_ratio(kap, pressure)


@pytest.mark.parametrize("pressure, kap, k0", [("hertz", 0.7, 3.0), ("hertz", 0.1, 0.5),
                                               ("uniform", 0.2, 0.5)])
def test_trajectory_against_the_reference(pressure, kap, k0):
    """At t = s*/4 and s*/2: the reference's time to reach the computed k, and its u there.

    (Measured this way, not as k at a given t: near the stop k(t) is ill-conditioned.)"""
    full = numeric.disk_motion(kap, k0, 1.0, pressure=pressure)
    times = np.array([0.25, 0.5]) * full.stop_time
    got = numeric.disk_motion(kap, k0, 1.0, times, pressure=pressure)
    for t, v, w in zip(times, got.v, got.omega):
        s_ref, u_ref = uniform.disk_motion_reference(kap, k0, float(v / w), pressure, dps=DPS, level=LEVEL)
        assert abs(s_ref - mpf(t)) < mpf("1e-14") * full.stop_time
        assert abs(u_ref - mpf(w)) < mpf("1e-14")


def test_the_axes_decelerate_uniformly():
    slide = numeric.disk_motion(0.5, 2.0, 0.0, [0.0, 1.0, 5.0], fg=0.5)   # F(∞) = 1: v = 2 − 0.5 t
    assert slide.stop_time == 4.0 and np.array_equal(slide.v, [2.0, 1.5, 0.0])
    assert np.array_equal(slide.omega, [0.0, 0.0, 0.0]) and slide.terminal_ratio == np.inf
    spin = numeric.disk_motion(0.5, 0.0, 3.0, [0.5], radius=2.0, pressure="hertz")
    M0 = float(uniform.limits("hertz")["M0"])
    assert abs(spin.stop_time - 0.5 * 2.0 * 3.0 / M0) < 1e-15 * spin.stop_time
    assert abs(spin.omega[0] - (3.0 - 0.5 * M0 / (0.5 * 2.0))) < 1e-15 and spin.v[0] == 0.0


def test_units_scale_exactly_like_the_equations():
    """With u = aω and s = f g t, the radius a and f g only rescale ω and t."""
    base = numeric.disk_motion(0.45, 1.5, 2.0, [0.3], pressure="uniform")
    other = numeric.disk_motion(0.45, 1.5, 1.0, [0.3 / 4.0], radius=2.0, fg=4.0, pressure="uniform")
    assert abs(other.stop_time * 4.0 / base.stop_time - 1) < 1e-15
    assert abs(other.omega[0] * 2.0 / base.omega[0] - 1) < 1e-14 and abs(other.v[0] / base.v[0] - 1) < 1e-14


def test_motion_is_consistent_from_a_later_state():
    """Restarted from its own state at t, the disk stops at the same instant."""
    t = np.array([0.2, 0.6])
    got = numeric.disk_motion(0.35, 4.0, 1.0, t, pressure="hertz")
    for ti, v, w in zip(t, got.v, got.omega):
        later = numeric.disk_motion(0.35, v, w, pressure="hertz")
        assert abs(later.stop_time + ti - got.stop_time) < 1e-14 * got.stop_time
    after = numeric.disk_motion(0.35, 4.0, 1.0, [got.stop_time, 2 * got.stop_time], pressure="hertz")
    assert np.array_equal(after.v, [0.0, 0.0]) and np.array_equal(after.omega, [0.0, 0.0])


@pytest.mark.parametrize("kap", [0.21, 0.3, 0.4, 0.49])
def test_hertz_terminal_ratio(kap):
    with mp.workdps(30):
        exact = uniform.disk_terminal_ratio(kap, "hertz", dps=25)
        exact = mpf(sp.N(exact, 30)) if isinstance(exact, sp.Basic) else exact
        assert abs(mpf(numeric.disk_terminal_ratio(kap, "hertz")) / exact - 1) < mpf("1e-14")
    assert numeric.disk_terminal_ratio(0.5, "hertz") == 0.0 and numeric.disk_terminal_ratio(0.2, "hertz") == np.inf


def test_hertz_terminal_ratio_is_exact_on_the_polynomial_branch():
    """κ² = 3/10: k* solves κ²F(k) = kM(k) on k ≤ 1, where the Hertz F and M are polynomials."""
    kap = sp.Rational(3, 10)
    got = analysis.disk_terminal_ratio(kap, "hertz")
    assert isinstance(got, sp.Expr), type(got)
    F_in, M_in = contact.branches("force", "hertz")[0], contact.branches("moment", "hertz")[0]
    roots = [r for r in sp.solve(sp.Eq(kap * F_in, k * M_in), k) if r.is_positive and r <= 1]
    assert len(roots) == 1
    assert sp.simplify(got - roots[0]) == 0
    assert sp.simplify(got - sp.sqrt(6) / 3) == 0
    # the first-principles reference vanishes there too: κ²F(k*) − k*M(k*) = 0 to its digits
    with mp.workdps(30):
        ks = mpf(sp.N(got, 40))
        g = mpf(3) / 10 * reference.force(ks, dps=30) - ks * reference.moment(ks, dps=30)
        assert abs(g) < mpf("1e-28")


def test_terminal_ratio_is_exact_or_mpf_as_documented():
    """0 and ∞ (the end regimes) are exact; Hertz k* ≤ 1 (κ² ≥ 1/4) is algebraic, also for a float κ²
    (its binary value, exactly); Hertz k* > 1 (1/5 < κ² < 1/4) and uniform pressure: an mpf."""
    assert analysis.disk_terminal_ratio(sp.Rational(1, 2), "hertz") is sp.S.Zero
    assert analysis.disk_terminal_ratio(sp.Rational(1, 5), "hertz") is sp.oo
    assert analysis.disk_terminal_ratio(1, "uniform") is sp.S.Zero
    quarter = analysis.disk_terminal_ratio(sp.Rational(1, 4), "hertz")
    assert isinstance(quarter, sp.Expr) and quarter == 1   # κ²F(1) = M(1): 9π/128 = 9π/128
    half_float = analysis.disk_terminal_ratio(0.3, "hertz")
    assert isinstance(half_float, sp.Expr)
    F_in, M_in = contact.branches("force", "hertz")[0], contact.branches("moment", "hertz")[0]
    assert sp.simplify((sp.Rational(0.3) * F_in - k * M_in).subs(k, half_float)) == 0
    assert isinstance(analysis.disk_terminal_ratio(0.22, "hertz"), type(mpf(1)))
    assert isinstance(analysis.disk_terminal_ratio(sp.Rational(1, 2), "uniform"), type(mpf(1)))


@pytest.mark.parametrize("kwargs, match", [
    (dict(kappa2=-1.0), "kappa2"), (dict(kappa2=[0.5]), "kappa2"), (dict(v0=-1.0), "v0"),
    (dict(v0=float("nan")), "v0"), (dict(omega0=-2.0), "omega0"), (dict(omega0=float("inf")), "omega0"),
    (dict(v0=0.0, omega0=0.0), "both be 0"), (dict(radius=0.0), "radius"), (dict(fg=-1.0), "fg"),
    (dict(t=[-1.0]), "t"), (dict(pressure="flat"), "pressure"),
])
def test_bad_input(kwargs, match):
    args = dict(kappa2=0.5, v0=1.0, omega0=1.0, t=[0.1])
    args.update(kwargs)
    with pytest.raises(ValueError, match=match):
        numeric.disk_motion(**args)


@pytest.mark.parametrize("v0, omega0, limit", [(1.0, 1e-300, "slide"), (1e-300, 1.0, "spin")])
def test_extreme_ratios_tend_to_the_axes(v0, omega0, limit):
    """k0 = 1e±300: the stop time is the axis's (v0/F(∞) or κ²aω0/M(0)) to O(1e−300); no warning."""
    kap = 0.4
    got = numeric.disk_motion(kap, v0, omega0, [0.1], pressure="hertz")
    L = uniform.limits("hertz")
    axis = v0 / float(L["F_inf"]) if limit == "slide" else kap * omega0 / float(L["M0"])
    assert abs(got.stop_time / axis - 1) < 1e-15


@pytest.mark.parametrize("kap", [1e-6, 1e6])
def test_extreme_inertia(kap):
    """κ² → 0: the spin dies at once and the disk slides to rest (t* → v0/F(∞) = 1);
    κ² → ∞: the slip dies at once and the spin decays over κ²aω0/M(0)."""
    got = numeric.disk_motion(kap, 1.0, 1.0, [0.5], pressure="hertz")
    M0 = float(uniform.limits("hertz")["M0"])
    if kap < 1:
        assert abs(got.stop_time - 1.0) < 1e-5 and got.terminal_ratio == np.inf
    else:
        assert abs(got.stop_time / (kap / M0) - 1) < 1e-5 and got.terminal_ratio == 0.0


@pytest.mark.parametrize("kap, terminal", [(0.7, 0.0), (0.15, np.inf)])
def test_the_end_regimes_stop_together(kap, terminal):
    """k → 0 or ∞, yet v and ω vanish at the same instant: both positive just before the stop,
    and k = v/(aω) moving toward its terminal value."""
    full = numeric.disk_motion(kap, 1.0, 1.0, pressure="hertz")
    assert full.terminal_ratio == terminal
    got = numeric.disk_motion(kap, 1.0, 1.0, full.stop_time * np.array([0.5, 0.9, 0.99]), pressure="hertz")
    assert np.all(got.v > 0) and np.all(got.omega > 0)
    ratio = got.v / got.omega
    assert np.all(np.diff(ratio) < 0) if terminal == 0.0 else np.all(np.diff(ratio) > 0)
