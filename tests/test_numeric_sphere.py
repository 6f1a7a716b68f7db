"""numeric.sphere under the Padé law (its closed form) against the first-principles mpmath
reference under the same law (Taylor integration of (2.6)).

Tolerances: 1e-13 relative, or 4κε where the value is ill-conditioned, κ = Σ |d ln value/d ln input|
over (μ, u0, v0, τ) (estimated by central differences of the numeric solution itself; κ is a
property of the problem, and only enters the bound where it exceeds 1e-13/(4ε) ≈ 113).
"""

import subprocess
import sys
from functools import partial
from types import SimpleNamespace

import mpmath as mp
import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from contensou_sym import reference as _reference
from contensou_sym import similarity
from contensou_sym.numeric import sphere as _ns
from contensou_sym.symbols import mu as mu_s

# every call below is under the Padé law (1.4)/(1.6): the closed-form path of numeric.sphere
ns = SimpleNamespace(_Orbit=_ns._Orbit, **{name: partial(getattr(_ns, name), law="pade")
                                           for name in ("stop_time", "trajectory", "slip_distance", "motion")})
reference = SimpleNamespace(**{name: partial(getattr(_reference, name), law="pade")
                               for name in ("stop_time", "trajectory", "slip_distance")})

EPS = np.finfo(float).eps
TOL = 1e-13


def test_orbit_constants_match_the_derivation():
    c = similarity.orbit_constants()
    for m in (1e-4, 0.01, 0.3, 1.0):
        orb = ns._Orbit(np.array(m))
        for name in ("a", "b", "s", "n_b", "n_q", "e"):
            exact = float(c[name].subs(mu_s, sp.Float(m, 30)))
            assert abs(float(getattr(orb, name)) - exact) <= 4 * EPS * abs(exact), (name, m)


STOP_CASES = [
    (0.05, 1.0, 1.0), (1e-4, 3.0, 0.2), (1.0, 1e3, 1e3), (0.3, 1e-3, 500.0), (2e-3, 700.0, 1e-5),
    (0.02, 0.0, 3.0), (0.02, 3.0, 0.0), (0.7, 0.0, 0.0),
]


@pytest.mark.parametrize("mu, u0, v0", STOP_CASES)
def test_stop_time_against_reference(mu, u0, v0):
    got = ns.stop_time(mu, u0, v0)
    ref = reference.stop_time(mu, u0, v0, dps=30)
    if ref == 0:
        assert got == 0
    else:
        assert abs(got - ref) <= TOL * ref, (got, ref)


def test_stop_time_against_closed_form_wide_sweep():
    # the ₂F₁ closed form of similarity.stop_time, at 30 digits, over the whole domain incl. tiny speeds
    expr = similarity.stop_time()
    syms = sorted(expr.free_symbols, key=str)
    f = sp.lambdify(syms, expr, "mpmath")
    names = [str(s_) for s_ in syms]
    rng = np.random.default_rng(7)
    n = 120
    mus = 10 ** rng.uniform(-4, 0, n)
    u0 = 10 ** rng.uniform(-300, 3, n)
    v0 = 10 ** rng.uniform(-300, 3, n)
    got = ns.stop_time(mus, u0, v0)
    with mp.workdps(30):
        for i in range(n):
            args = {"mu": mp.mpf(mus[i]), "u_0": mp.mpf(u0[i]), "v_0": mp.mpf(v0[i])}
            ref = f(*[args[k] for k in names])
            assert abs(got[i] - ref) <= TOL * ref, (mus[i], u0[i], v0[i], got[i], ref)


def _kappa(mu, u0, v0, tau, which):
    h = 1e-6
    k = 0.0
    for i in range(4):
        a, b = [mu, u0, v0, tau], [mu, u0, v0, tau]
        if a[i] == 0:
            continue
        a[i] *= 1 + h
        b[i] *= 1 - h
        if i == 0 and a[0] > 1:
            a[0], b[0] = mu, mu * (1 - 2 * h)
            fa, fb = ns.trajectory(*a)[which], ns.trajectory(*b)[which]
            k += abs((np.log(fa) - np.log(fb)) / (2 * h)) if fa > 0 and fb > 0 else 0
            continue
        fa, fb = ns.trajectory(*a)[which], ns.trajectory(*b)[which]
        if fa > 0 and fb > 0:
            k += abs((np.log(fa) - np.log(fb)) / (2 * h))
    return k


ORBITS = [(0.02, 1.0, 1.0), (0.6, 7.0, 0.3), (1e-3, 0.05, 80.0)]


@pytest.mark.parametrize("mu, u0, v0", ORBITS)
def test_trajectory_against_reference(mu, u0, v0):
    tstar = ns.stop_time(mu, u0, v0)
    taus = tstar * np.array([1e-6, 0.1, 0.5, 0.9, 0.99, 0.999])
    U, V = ns.trajectory(mu, u0, v0, taus)
    for t, uu, vv in zip(taus, U, V):
        ru, rv = reference.trajectory(mu, u0, v0, float(t), dps=30)
        for which, (num, ref) in enumerate(((uu, ru), (vv, rv))):
            if ref < 1e-300:  # below the normal range: only require underflow to 0 or agreement
                assert num == 0 or abs(num - ref) <= 1e-6 * ref
                continue
            bound = max(TOL, 4 * _kappa(mu, u0, v0, float(t), which) * EPS)
            assert abs(num - ref) <= bound * ref, (t / tstar, "uv"[which], num, ref, bound)


def test_trajectory_special_values():
    assert ns.trajectory(0.1, 2.0, 3.0, 0.0) == (2.0, 3.0)
    T = ns.stop_time(0.1, 2.0, 3.0)
    assert ns.trajectory(0.1, 2.0, 3.0, T) == (0.0, 0.0)
    assert ns.trajectory(0.1, 2.0, 3.0, 2 * T) == (0.0, 0.0)
    # axes: elementary motions
    u, v = ns.trajectory(0.1, 0.0, 3.0, 1.0)
    assert u == 0 and abs(v - (3.0 - 7 / (3 * np.pi))) <= 4 * EPS * 3
    u, v = ns.trajectory(0.1, 3.0, 0.0, 1.0)
    assert v == 0 and abs(u - (3.0 - 0.5 / 16)) <= 4 * EPS * 3


def test_trajectory_monotone_and_broadcasting():
    taus = np.linspace(0, 1.2, 200) * ns.stop_time(0.05, 1.0, 1.0)
    U, V = ns.trajectory(0.05, 1.0, 1.0, taus)
    assert U.shape == V.shape == (200,)
    assert np.all(np.diff(U) <= 0) and np.all(np.diff(V) <= 0)
    U2, V2 = ns.trajectory(np.array([[0.05], [0.1]]), 1.0, 1.0, taus[:5])
    assert U2.shape == (2, 5)
    assert np.array_equal(U2[0], U[:5])


def test_scaling_symmetry_is_exact():
    # (u, v, τ) → (2u, 2v, 2τ): the implementation rescales by powers of two exactly
    assert ns.stop_time(0.1, 2.0, 6.0) == 2 * ns.stop_time(0.1, 1.0, 3.0)


def test_slip_distance_and_motion():
    mu, state0 = 0.05, np.array([0.3, -0.2, 1.5, 0.4, 0.1, 0.0, 0.0])
    T = ns.stop_time(mu, 1.5, np.hypot(0.4 + 0.2, 0.1 + 0.3))
    taus = np.linspace(0, 1.5 * T, 7)
    mo = ns.motion(mu, state0, taus)
    # initial state reproduced
    for j, name in enumerate(("omega_x", "omega_y", "omega_z", "xdot", "ydot", "x", "y")):
        assert abs(getattr(mo, name)[0] - state0[j]) <= 1e-15 * max(1, abs(state0[j])), name
    # after the stop: rolling without slipping (contact point at rest), ω_z = 0
    after = taus > T
    assert np.allclose(mo.xdot[after] - mo.omega_y[after], 0, atol=1e-15)
    assert np.allclose(mo.ydot[after] + mo.omega_x[after], 0, atol=1e-15)
    assert np.all(mo.omega_z[after] == 0)
    # dx/dτ = ẋ: central differences of the position
    t0, h = 0.3 * T, 1e-5 * T
    m1, m2 = ns.motion(mu, state0, t0 - h), ns.motion(mu, state0, t0 + h)
    mid = ns.motion(mu, state0, t0)
    assert abs((m2.x - m1.x) / (2 * h) - mid.xdot) <= 1e-8
    assert abs((m2.y - m1.y) / (2 * h) - mid.ydot) <= 1e-8
    # slip distance on the slip axis: ∫ v dτ = 3πv0²/14 in total
    assert abs(ns.slip_distance(0.1, 0.0, 2.0, 10.0) - 3 * np.pi * 4 / 14) <= 4 * EPS * 3


def test_slip_distance_against_quadrature_of_reference():
    mu, u0, v0 = 0.3, 1.0, 1.0
    T = ns.stop_time(mu, u0, v0)
    t = 0.4 * T
    with mp.workdps(20):
        ref = mp.quad(lambda s: reference.trajectory(mu, u0, v0, s, dps=20)[1], [0, t / 4, t])
    assert abs(ns.slip_distance(mu, u0, v0, t) - ref) <= 1e-13 * ref


def _slip_distance_grid(T):
    """τ over [0, 1.1 τ*]: uniform, and geometric towards 0 and towards τ* (the slip and pivot ends)."""
    g = np.geomspace(1e-12, 1, 300)
    return np.unique(np.concatenate([np.linspace(0, 1.1, 1500), g, 1 - g]) * T)


def _check_slip_distance(mu, u0, v0):
    """S(τ) nondecreasing on a dense grid, its total and a few interior values within 1e-12 of the reference."""
    T = float(ns.stop_time(mu, u0, v0))
    taus = _slip_distance_grid(T)
    S = ns.slip_distance(mu, u0, v0, taus)
    drops = np.flatnonzero(np.diff(S) < 0)
    assert drops.size == 0, (mu, u0, v0, taus[drops[:3]], S[drops[:3]], S[drops[:3] + 1])
    total = reference.slip_distance(mu, u0, v0, 2 * T, dps=30)
    assert abs(S[-1] - total) <= 1e-12 * total, (mu, u0, v0, float((S[-1] - total) / total))
    for f in (1e-3, 0.3, 0.7, 0.999):
        ref = reference.slip_distance(mu, u0, v0, f * T, dps=30)
        assert abs(ns.slip_distance(mu, u0, v0, f * T) - ref) <= 1e-12 * ref, (mu, u0, v0, f)


def test_slip_distance_is_nondecreasing_through_the_pivot_stage():
    """S(0.3τ*) > S(0.46τ*) > S(0.9τ*) by 6e-9 here: the middle quadrature's width, clipped from a
    length ln ζ_0 − ln ζ of 4e8, came out of a cancellation of that length."""
    _check_slip_distance(1.8e-4, 1.0, 6.6e-4)


@pytest.mark.slow
@settings(max_examples=30, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(st.sampled_from([1e-4, 1.8e-4, 0.05, 1.0]), st.floats(-4.0, 0.0).map(lambda e: 10.0**e)),
       st.floats(-3.0, 3.0), st.one_of(st.floats(-30.0, 20.0), st.floats(-4.0, 2.0)))
def test_slip_distance_is_nondecreasing_and_reaches_the_reference_total(mu, log_u0, log_q):
    u0 = 10.0**log_u0
    _check_slip_distance(mu, u0, u0 * 10.0**log_q)


@pytest.mark.parametrize("kwargs, name", [
    (dict(mu=-0.1, u0=1, v0=1), "mu"), (dict(mu=0.0, u0=1, v0=1), "mu"), (dict(mu=2.0, u0=1, v0=1), "mu"),
    (dict(mu=0.1, u0=-1, v0=1), "u0"), (dict(mu=0.1, u0=1, v0=np.nan), "v0"),
    (dict(mu=0.1, u0=np.inf, v0=1), "u0"), (dict(mu="x", u0=1, v0=1), "mu"),
])
def test_bad_input(kwargs, name):
    with pytest.raises(ValueError, match=name):
        ns.stop_time(**kwargs)
    with pytest.raises(ValueError, match=name):
        ns.trajectory(tau=1.0, **kwargs)


def test_bad_tau_and_state():
    with pytest.raises(ValueError, match="tau"):
        ns.trajectory(0.1, 1, 1, -1.0)
    with pytest.raises(ValueError, match="state0"):
        ns.motion(0.1, [1, 2, 3], 1.0)
    with pytest.raises(ValueError, match="shapes"):
        ns.trajectory(0.1, [1, 2], [1, 2, 3], 1.0)


def test_reference_bad_input():
    with pytest.raises(ValueError, match="u0"):
        reference.stop_time(0.1, -1, 1)
    with pytest.raises(ValueError, match="dps"):
        reference.stop_time(0.1, 1, 1, dps=5)


def test_numeric_sphere_imports_no_sympy_or_mpmath():
    code = ("import sys, contensou_sym.numeric.sphere as s; s.stop_time(0.1, 1, 1); s.stop_time(0.1, 1, 1, law='pade'); "
            "print('sympy' in sys.modules or 'mpmath' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"
