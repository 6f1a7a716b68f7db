"""The sphere under the exact law (1.3)/(1.5) in float64 (numeric.similarity via numeric.sphere).

Claims: the float64 τ* is within 1e−12 of the independent mpmath reference (which shares no code
with the derivation or with numeric), u(τ), v(τ) within 1e−11 where the problem is
well-conditioned (else within a few κε, κ the condition number of the value in τ); the quadrature
machinery, run on the Padé law, reproduces the independently verified ₂F₁ closed form; and the
hard places (k₀ → 0, k₀ near 1, k₀ → ∞ and past the cap at cosh 40, μ → 0 and μ = 1, the axes,
underflow of v) are all covered.
"""

import os
import subprocess
import sys

import mpmath as mp
import numpy as np
import pytest

import contensou_sym.numeric as cn
from contensou_sym import reference
from contensou_sym.numeric import laws
from contensou_sym.numeric import similarity as sim
from contensou_sym.numeric import sphere

EPS = np.finfo(float).eps
PADE_LAW = laws.Law("pade (1.4)/(1.6)", 0.5, None, laws.ladder("force")[0], laws.ladder("moment")[0])


def _sweep(n, seed, q_range=(-12, 22)):
    rng = np.random.default_rng(seed)
    mu = 10 ** rng.uniform(-4, 0, n)
    q = 10 ** rng.uniform(*q_range, n)          # v0/u0
    u0 = np.where(q < 1, 1.0, 1.0 / q) * 10 ** rng.uniform(-3, 3, n)
    return mu, u0, u0 * q


# ------------------------------------------------------------ against the mpmath reference

STOP_CASES = [
    (0.1, 1.0, 1.0), (1e-4, 1.0, 1e3), (1e-4, 1e3, 1e-3), (1.0, 1e-3, 1e3), (1.0, 1e3, 1e-3),
    (0.3, 1.0, 0.3), (0.5, 2.0, 1.0),   # k0 = 1, 4: on and near the break of the law at k = 1
    (0.02, 1.0, 0.0), (0.02, 0.0, 1.0), (0.05, 1e-20, 1.0),   # the axes and k0 = 2e21 > cosh 40
]


@pytest.mark.parametrize("mu, u0, v0", STOP_CASES)
def test_stop_time_against_the_reference(mu, u0, v0):
    got = cn.stop_time(mu, u0, v0)
    ref = reference.stop_time(mu, u0, v0, law="exact", dps=20)
    assert abs(got - ref) <= 1e-12 * ref, (got, ref, float(abs(got - ref) / ref))


def test_done_when_example():
    # the example: microseconds, and 1e-12 of the reference
    ref = reference.stop_time(0.1, 1, 1, law="exact", dps=30)
    assert abs(cn.stop_time(0.1, 1, 1) - ref) <= 1e-12 * ref


def _kappa(mu, u0, v0, tau, which):
    """|d ln(value)/d ln τ| from the rates (du/dτ = −(5μ/3π)M, dv/dτ = −(7/3π)F) times τ*/τ-ish:
    the error in the time left τ* − τ is ~ε τ*, so the relative error of the value is κ ε with
    κ = τ* |d value/dτ| / value."""
    u, v = cn.trajectory(mu, u0, v0, tau)
    k = v / (mu * u)
    F, M = cn.friction(k)
    rate = (5 * mu / (3 * np.pi)) * M if which == 0 else (7 / (3 * np.pi)) * F
    value = u if which == 0 else v
    return cn.stop_time(mu, u0, v0) * rate / value


ORBITS = [(0.05, 1.0, 1.0), (1e-4, 1.0, 1e3), (1.0, 1.0, 1e-3), (0.3, 1.0, 0.3)]


@pytest.mark.parametrize("mu, u0, v0", ORBITS)
def test_trajectory_against_the_reference(mu, u0, v0):
    tstar = cn.stop_time(mu, u0, v0)
    taus = tstar * np.array([1e-9, 1e-3, 0.3, 0.5, 0.7, 0.99])
    U, V = cn.trajectory(mu, u0, v0, taus)
    for t, uu, vv in zip(taus, U, V):
        ru, rv = reference.trajectory(mu, u0, v0, float(t), law="exact", dps=20)
        for which, (num, ref) in enumerate(((uu, ru), (vv, rv))):
            if ref < 1e-290:   # v below the normal range: underflow to 0 or agreement
                assert num == 0 or abs(num - ref) <= 1e-6 * ref
                continue
            bound = max(1e-11, 8 * _kappa(mu, u0, v0, t, which) * EPS)
            assert abs(num - ref) <= bound * ref, (t / tstar, "uv"[which], num, ref, bound)


# ------------------------------------------------------------ the machinery on the Padé law

def test_quadrature_reproduces_the_pade_closed_form():
    # the same quadrature with the fits (1.4)/(1.6) as a law object, against the ₂F₁ closed form
    # (itself within 1e-13 of the Padé reference: test_numeric_sphere)
    mu, u0, v0 = _sweep(3000, 11)
    got = cn.stop_time(mu, u0, v0, law=PADE_LAW)
    ref = cn.stop_time(mu, u0, v0, law="pade")
    assert np.max(np.abs(got / ref - 1)) <= 5e-14


def test_trajectory_on_the_pade_law_against_the_closed_form():
    mu, u0, v0 = _sweep(1500, 12)
    frac = np.random.default_rng(13).uniform(0, 1, mu.size) ** 2
    for f in (frac, 1 - frac):
        tau = f * cn.stop_time(mu, u0, v0, law="pade")
        u, v = cn.trajectory(mu, u0, v0, tau, law=PADE_LAW)
        uc, vc = cn.trajectory(mu, u0, v0, tau, law="pade")
        # near the end u ≈ (5μ/16)(τ* − τ): the two τ* (each within 5e-14) set the error of the time
        # left, amplified by κ = τ*/(τ* − τ)
        kap = 1 / np.maximum(1 - f, 1e-300)
        ok = vc > 1e-290
        assert np.all(np.abs(u / uc - 1) <= 1e-12 + 5e-14 * kap)
        # v ∝ (τ* − τ)^(1/α0): its conditioning is 1/α0 ≈ 14/(5μ²) times that of u
        kv = kap * np.maximum(1, 14 / (5 * mu**2))
        assert np.all(np.abs(v[ok] / vc[ok] - 1) <= 1e-11 + 5e-14 * kv[ok])


def test_slip_distance_against_the_closed_form_and_total():
    # over the whole slip phase, the pivot stage included (where v ≪ v0 and S is nearly its total)
    mu, u0, v0 = _sweep(1500, 14)
    tstar = cn.stop_time(mu, u0, v0, law="pade")
    tau = np.random.default_rng(15).uniform(0, 1, mu.size) * tstar
    S = cn.slip_distance(mu, u0, v0, tau, law=PADE_LAW)
    Sc = cn.slip_distance(mu, u0, v0, tau, law="pade")
    assert np.max(np.abs(S / Sc - 1)) <= 1e-13
    tot = cn.slip_distance(mu, u0, v0, 2 * tstar, law=PADE_LAW)
    assert np.max(np.abs(tot / cn.slip_distance(mu, u0, v0, 2 * tstar, law="pade") - 1)) <= 1e-13
    assert np.all(S <= tot)


def test_slip_distance_against_a_quadrature_of_the_reference():
    # S(t) = ∫_0^t v dτ over the slip stage (t = half its length 3πv0/7, where v is smooth in τ):
    # 14-point Gauss–Legendre of the reference
    mu, u0, v0 = 0.3, 1.0, 1.0
    t = 0.5 * 3 * np.pi * v0 / 7
    x, w = np.polynomial.legendre.leggauss(14)
    with mp.workdps(20):
        ref = mp.fsum(mp.mpf(wi) * reference.trajectory(mu, u0, v0, float(t * (xi + 1) / 2), law="exact", dps=20)[1]
                      for xi, wi in zip(x, w)) * t / 2
    assert abs(cn.slip_distance(mu, u0, v0, t) - ref) <= 1e-12 * ref


# ------------------------------------------------------------ structure and special values

def test_self_convergence_in_the_number_of_nodes(monkeypatch):
    mu, u0, v0 = _sweep(2000, 16)
    t20 = cn.stop_time(mu, u0, v0)
    monkeypatch.setattr(sim, "_N", 32)
    t32 = cn.stop_time(mu, u0, v0)
    assert np.max(np.abs(t20 / t32 - 1)) <= 5e-14


def test_scaling_symmetry_is_exact():
    for law in ("exact", PADE_LAW):
        assert cn.stop_time(0.1, 2.0, 6.0, law=law) == 2 * cn.stop_time(0.1, 1.0, 3.0, law=law)
        u1, v1 = cn.trajectory(0.1, 1.0, 3.0, 5.0, law=law)
        u2, v2 = cn.trajectory(0.1, 4.0, 12.0, 20.0, law=law)
        assert (u2, v2) == (4 * u1, 4 * v1)


def test_special_values_and_axes():
    T = cn.stop_time(0.1, 2.0, 3.0)
    assert cn.trajectory(0.1, 2.0, 3.0, 0.0) == (2.0, 3.0)
    assert cn.trajectory(0.1, 2.0, 3.0, T) == (0.0, 0.0) == cn.trajectory(0.1, 2.0, 3.0, 3 * T)
    # axes: M(0) = 3π/16, F(∞) = 1 give the elementary motions of the fits
    assert abs(cn.stop_time(0.1, 0.0, 3.0) - 9 * np.pi / 7) <= 4 * EPS * 4
    assert abs(cn.stop_time(0.1, 3.0, 0.0) - 96.0) <= 4 * EPS * 96
    u, v = cn.trajectory(0.1, 0.0, 3.0, 1.0)
    assert u == 0 and abs(v - (3.0 - 7 / (3 * np.pi))) <= 4 * EPS * 3
    assert cn.stop_time(0.1, 0.0, 0.0) == 0.0
    # the axes are the limits of the interior: continuity in u0 → 0 and v0 → 0
    assert abs(cn.stop_time(0.1, 1e-300, 3.0) / (9 * np.pi / 7) - 1) <= 1e-14
    assert abs(cn.stop_time(0.1, 3.0, 1e-300) / 96.0 - 1) <= 1e-14


def test_monotone_and_broadcasting():
    taus = np.linspace(0, 1.2, 300) * cn.stop_time(0.05, 1.0, 1.0)
    U, V = cn.trajectory(0.05, 1.0, 1.0, taus)
    assert np.all(np.diff(U) <= 0) and np.all(np.diff(V) <= 0)
    S = cn.slip_distance(0.05, 1.0, 1.0, taus)
    assert np.all(np.diff(S) >= 0)
    U2, V2 = cn.trajectory(np.array([[0.05], [0.1]]), 1.0, 1.0, taus[:5])
    assert U2.shape == (2, 5) and np.array_equal(U2[0], U[:5])


def test_remaining_time_is_consistent_along_the_trajectory():
    # τ*(u(τ), v(τ)) = τ* − τ: the orbit and the clock agree
    mu, u0, v0 = 0.2, 1.0, 2.0
    T = cn.stop_time(mu, u0, v0)
    for f in (0.1, 0.4, 0.6, 0.9):
        u, v = cn.trajectory(mu, u0, v0, f * T)
        assert abs(cn.stop_time(mu, u, v) - (1 - f) * T) <= 1e-13 * T


def test_motion_after_stop_rolls_without_slipping():
    state0 = np.array([0.3, -0.2, 1.5, 0.4, 0.1, 0.0, 0.0])
    mu = 0.05
    T = cn.stop_time(mu, 1.5, np.hypot(0.4 + 0.2, 0.1 + 0.3))
    mo = cn.motion(mu, state0, np.linspace(0, 1.5 * T, 7))
    after = np.linspace(0, 1.5 * T, 7) > T
    assert np.allclose(mo.xdot[after] - mo.omega_y[after], 0, atol=1e-15)
    assert np.all(mo.omega_z[after] == 0)
    t0, h = 0.3 * T, 1e-5 * T
    m1, m2, mid = cn.motion(mu, state0, t0 - h), cn.motion(mu, state0, t0 + h), cn.motion(mu, state0, t0)
    assert abs((m2.x - m1.x) / (2 * h) - mid.xdot) <= 1e-8


def test_a_ladder_law_through_the_quadrature_is_close_to_the_exact_law():
    L = cn.law(1e-2)
    mu, u0, v0 = _sweep(500, 17)
    got, ref = cn.stop_time(mu, u0, v0, law=L), cn.stop_time(mu, u0, v0)
    # the law's error enters τ* only through μu0Ψ(k0) (the leading terms need only M(0), F(∞)):
    # O(μ² ln k0) relative
    k0 = v0 / (mu * u0)
    assert np.all(np.abs(got / ref - 1) <= 10 * L.max_error * mu**2 * (1 + np.log1p(k0)) + 1e-13)


def test_numpy_fallback_gives_the_same_numbers():
    code = ("import numpy as np, contensou_sym.numeric as cn; "
            "print(repr(float(cn.stop_time(0.07, 1.0, 2.0))), repr(float(cn.trajectory(0.07, 1.0, 2.0, 3.0)[1])))")
    env = dict(os.environ, CONTENSOU_SYM_NO_NUMBA="1")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True, env=env).stdout.split()
    assert abs(float(out[0]) / cn.stop_time(0.07, 1.0, 2.0) - 1) <= 1e-14
    assert abs(float(out[1]) / cn.trajectory(0.07, 1.0, 2.0, 3.0)[1] - 1) <= 1e-13


HARD_STOP_CASES = [
    (1.0, 1.0, 5e-320), (0.01, 5e-324, 1e-300),   # k0 subnormal; u0 the least subnormal (scaled: k0 ~ 1e21)
    (1e-4, 1e-310, 1.0), (0.2, 1.0, 0.2 * np.cosh(39.9)),   # above the cap; the last z-panel nearly whole
    (0.7, 1.0, 0.7 * np.cosh(1.0)), (1e-8, 1.0, 1.0), (0.9, 1e200, 3e199),   # a z-panel edge; μ → 0; huge speeds
]


@pytest.mark.parametrize("mu, u0, v0", HARD_STOP_CASES)
def test_stop_time_at_hard_points_against_the_reference(mu, u0, v0):
    # the backend's path: the compiled loop under numba, else the NumPy quadrature
    got = cn.stop_time(mu, u0, v0)
    ref = reference.stop_time(mu, u0, v0, law="exact", dps=20)
    assert abs(got - ref) <= 1e-12 * ref, (got, ref, float(abs(got - ref) / ref))


@pytest.mark.skipif(not sim._compiled(), reason="the compiled path needs numba")
def test_compiled_stop_time_agrees_with_the_numpy_quadrature(monkeypatch):
    # k0 from 1e-300 to 1e300 (both sides of every z-panel and of the cap), μ down to 1e-8, the
    # z-panel edges themselves and the hard points
    rng = np.random.default_rng(23)
    n = 4000
    mu = 10 ** rng.uniform(-8, 0, n)
    q = 10 ** rng.uniform(-300, 300, n)
    u0 = np.where(q < 1, 1.0, 1.0 / q) * 10 ** rng.uniform(-3, 3, n)
    edges = np.array(sim._Z_EDGES)
    mu = np.concatenate([mu, np.full(edges.size, 0.3), [c[0] for c in HARD_STOP_CASES]])
    u0 = np.concatenate([u0, np.ones(edges.size), [c[1] for c in HARD_STOP_CASES]])
    v0 = np.concatenate([u0[:n] * q, 0.3 * np.cosh(edges), [c[2] for c in HARD_STOP_CASES]])
    fast = cn.stop_time(mu, u0, v0)
    monkeypatch.setattr(sim, "_compiled", lambda: False)
    slow = cn.stop_time(mu, u0, v0)
    assert np.all(np.isfinite(fast)) and np.max(np.abs(fast / slow - 1)) <= 1e-13


@pytest.mark.parametrize("law", ["euler", 3, None])
def test_bad_law(law):
    with pytest.raises(ValueError, match="law"):
        cn.stop_time(0.1, 1, 1, law=law)


@pytest.mark.parametrize("kwargs, name", [
    (dict(mu=-0.1, u0=1, v0=1), "mu"), (dict(mu=2.0, u0=1, v0=1), "mu"), (dict(mu=0.1, u0=-1, v0=1), "u0"),
    (dict(mu=0.1, u0=1, v0=np.nan), "v0"), (dict(mu=0.1, u0=np.inf, v0=1), "u0"),
])
def test_bad_input(kwargs, name):
    with pytest.raises(ValueError, match=name):
        cn.stop_time(**kwargs)
    with pytest.raises(ValueError, match=name):
        cn.trajectory(tau=1.0, **kwargs)
    with pytest.raises(ValueError, match="tau"):
        cn.trajectory(0.1, 1, 1, -1.0)


def test_quadrature_refuses_mu_whose_square_is_subnormal():
    """Below 2^-500 the rates' μ² would be subnormal (μ = 1e-160 gave τ* wrong in the 4th digit):
    the quadrature laws raise, the Padé closed form still answers; at 2^-500 τ* holds to 1e-14."""
    mu = sphere.MU_MIN_QUADRATURE
    for u0, v0 in ((1.0, 1.0), (1e-3, 1e3)):
        tau = sphere.stop_time(mu, u0, v0)
        ref = reference.stop_time(mu, u0, v0, dps=20)
        assert abs(tau - ref) < 1e-14 * ref
    for fn, args in ((sphere.stop_time, ()), (sphere.trajectory, (1.0,)), (sphere.slip_distance, (1.0,))):
        with pytest.raises(ValueError, match=r"mu must be at least 2\*\*-500"):
            fn(np.array([0.1, 1e-160]), 1.0, 1.0, *args)
    assert np.isfinite(sphere.stop_time(1e-160, 1.0, 1.0, law="pade"))
