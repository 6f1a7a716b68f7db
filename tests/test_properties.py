"""Property-based tests (hypothesis) of the float64 layer ``contensou_sym.numeric``.

Each property is a fact of the mathematics, stated as it must hold in float64:

* exact facts that survive rounding (bounds F ∈ [0, 1], M ∈ (0, M(0)], equalities of code paths,
  power-of-two scalings, the first integrals of ``motion`` which it builds from its own output)
  are asserted exactly or to the rounding of the few operations involved;
* monotonicity, which a few-ulp (not correctly rounded) evaluation does not preserve between
  neighbouring floats, is asserted up to the accuracy each value carries: 3 ulp per value for the
  friction law (``test_numeric_friction.MAX_ULP``), and for τ* the measured float accuracy
  (``TAU_REL``; the documented bound is 1e−12 for the exact law, 1e−13 for the Padé one).
  The strict violations seen (neighbouring k with F down by 1–2 ulp, τ* down by ≤ 1.3e−14
  relative for the exact law) are of that size.

Strategies aim at the hard places: k near 1, subnormal, tiny and huge k up to the largest float
and inf; μ from 1e−4 to 1; k0 = v0/(μu0) from 1e−300 to 1e300, near 1 and past the cap cosh 40;
speeds from 1e−100 to 1e100 and beyond (a smaller speed below 2^−1075 of the larger).
Settings are derandomized (reproducible) and small: the whole file runs in well under a minute.
"""

from __future__ import annotations

import math

import mpmath as mp
import numpy as np
import pytest
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

import contensou_sym.numeric as cn

FAST = settings(max_examples=120, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow])
SLOW = settings(max_examples=50, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow])

MAX_FLOAT = 1.7976931348623157e308
TINY = 5e-324
MAX_ULP = 3.0                                   # per value, the friction law's documented accuracy
LAWS = ("exact", "pade")
TAU_REL = {"exact": 1e-14, "pade": 1e-15}       # measured relative accuracy of float64 τ*
with mp.workdps(40):
    M_AT_0 = float(3 * mp.pi / 16)              # 3π/16 rounded once


# ------------------------------------------------------------------ strategies ----------------

def _log_uniform(lo: float, hi: float) -> st.SearchStrategy[float]:
    return st.floats(lo, hi).map(lambda e: float(10.0**e))


EDGES_K = [0.0, TINY, 2.2250738585072014e-308, 1e-300, 1e-154, 1e-8, 0.5, float(np.nextafter(1.0, 0.0)), 1.0,
           float(np.nextafter(1.0, 2.0)), math.sqrt(2.0), 2.0, 1e8, 1.34e154, 1e300, 3.6e307, 1e308, MAX_FLOAT,
           math.inf]

k_values = st.one_of(
    st.sampled_from(EDGES_K),
    st.floats(0.0, MAX_FLOAT, allow_subnormal=True),                  # anywhere, subnormals included
    _log_uniform(-323.3, 308.25),                                      # every binade
    st.floats(1 - 1e-3, 1 + 1e-3),                                     # near the break at k = 1
    st.integers(-60, 60).map(lambda n: float(1.0 + n * 2.0**-52)),     # a few ulp from 1
    st.floats(0.0, 4.0),
    st.floats(TINY, 1e-300, allow_subnormal=True),
)
k_arrays = st.lists(k_values, min_size=1, max_size=40).map(lambda ks: np.array(ks, dtype=np.float64))

mus = st.one_of(st.sampled_from([1e-4, 1e-3, 0.05, 0.5, 1.0]), _log_uniform(-4.0, 0.0))
log_k0 = st.one_of(st.floats(-300.0, 300.0), st.floats(-20.0, 20.0), st.floats(-0.01, 0.01),
                   st.floats(16.5, 18.5))            # everywhere; near 1; around the cap cosh 40 ≈ 1.2e17
log_scale = st.one_of(st.floats(-100.0, 100.0), st.floats(-3.0, 3.0))


@st.composite
def sphere_points(draw, axes: bool = True):
    """(μ, u0, v0): interior points over the whole range of k0 and of sizes, sometimes the axes."""
    mu = draw(mus)
    if axes and draw(st.integers(0, 9)) == 0:
        s = 10.0 ** draw(log_scale)
        return (mu, s, 0.0) if draw(st.booleans()) else (mu, 0.0, s)
    lk, ls = draw(log_k0), draw(log_scale)
    # log10(v0/u0) = log10 μ + log10 k0; the larger speed is 10^ls, the smaller ≥ 1e-290
    span = lk + math.log10(mu)
    ls = min(max(ls, -290.0 + abs(span)), 290.0)
    if span >= 0:
        v0 = 10.0**ls
        u0 = v0 / (mu * 10.0**lk)
    else:
        u0 = 10.0**ls
        v0 = mu * 10.0**lk * u0 if lk > -150 else mu * 10.0**(lk / 2) * (10.0**(lk / 2) * u0)
    assume(0 < u0 < 1e300 and 0 < v0 < 1e300)
    return mu, u0, v0


def _ulps(x):
    """ulp(x): the gap to the next float up (down, at the largest float)."""
    a = np.abs(np.asarray(x, dtype=np.float64))
    with np.errstate(over="ignore"):
        up = np.nextafter(a, np.inf) - a
    return np.where(np.isfinite(up), up, a - np.nextafter(a, 0.0))


# ------------------------------------------------------------------ the friction law ----------

@FAST
@given(k_arrays)
def test_force_is_in_0_1_and_moment_in_0_to_3pi_over_16(k):
    F, M = cn.force(k), cn.moment(k)
    assert np.all((F >= 0) & (F <= 1)), k[~((F >= 0) & (F <= 1))]
    assert np.all(M <= M_AT_0), k[M > M_AT_0]
    # M = 1/(5k) + … > 0 for every finite k: 1/(5·1.797e308) ≈ 1.1e-309 is far above the smallest
    # subnormal 4.9e-324, so M never underflows before k = ∞, where it is exactly 0
    fin = np.isfinite(k)
    assert np.all(M[fin] > 0), k[fin][M[fin] <= 0]
    assert np.all(M[~fin] == 0) and np.all(F[~fin] == 1)


@FAST
@given(k_arrays)
def test_friction_is_force_and_moment_bit_for_bit(k):
    F, M = cn.friction(k)
    assert np.array_equal(F, cn.force(k)) and np.array_equal(M, cn.moment(k))
    for i in range(min(k.size, 5)):   # scalar input, same numbers
        f, m = cn.friction(k[i])
        assert np.float64(f) == F[i] and np.float64(m) == M[i]


@FAST
@given(k_arrays, k_arrays)
def test_force_nondecreasing_and_moment_nonincreasing(a, b):
    n = min(a.size, b.size)
    k1, k2 = np.minimum(a[:n], b[:n]), np.maximum(a[:n], b[:n])
    F1, F2, M1, M2 = cn.force(k1), cn.force(k2), cn.moment(k1), cn.moment(k2)
    tolF = MAX_ULP * (_ulps(F1) + _ulps(F2))
    tolM = MAX_ULP * (_ulps(M1) + _ulps(M2))
    assert np.all(F2 >= F1 - tolF), (k1[F2 < F1 - tolF], k2[F2 < F1 - tolF])
    assert np.all(M2 <= M1 + tolM), (k1[M2 > M1 + tolM], k2[M2 > M1 + tolM])


@FAST
@given(k_values, st.integers(1, 50))
def test_monotone_beyond_rounding_at_neighbouring_floats(k, steps):
    """k and the float ``steps`` ulp above it: F(k2) ≥ F(k1) and M(k2) ≤ M(k1) to 3 ulp each."""
    k2 = k
    for _ in range(steps):
        k2 = math.nextafter(k2, math.inf)
    assume(math.isfinite(k2))
    F1, F2, M1, M2 = (float(f(x)) for f, x in ((cn.force, k), (cn.force, k2), (cn.moment, k), (cn.moment, k2)))
    assert F2 >= F1 - MAX_ULP * (_ulps(F1) + _ulps(F2))
    assert M2 <= M1 + MAX_ULP * (_ulps(M1) + _ulps(M2))


@FAST
@given(k_arrays)
def test_moment_about_ic_is_moment_plus_k_force(k):
    """M_h = M + kF: all three terms ≥ 0, so the sum has no cancellation; each value is within
    3 ulp and the product and sum add one rounding each: |M_h − (M + kF)| ≤ 10 ulp(M_h)."""
    Mh, M, F = cn.moment_about_ic(k), cn.moment(k), cn.force(k)
    total = M + k * F
    inf = np.isinf(k)
    assert np.all(np.isinf(Mh[inf])) and np.all(Mh[inf] > 0)
    err = np.abs(Mh[~inf] - total[~inf])
    assert np.all(err <= 10 * _ulps(Mh[~inf])), (k[~inf][err > 10 * _ulps(Mh[~inf])])


# ------------------------------------------------------------------ the dimensional law -------

speeds = _log_uniform(-100.0, 100.0)
signs = st.sampled_from([-1.0, 1.0])
angles = st.floats(0.0, 2 * math.pi)
pow2 = st.integers(-60, 60).map(lambda j: 2.0**j)


@st.composite
def contacts(draw):
    """(v (2,), ω, ε, N, f): sliding and spinning, pure sliding (ω = 0) or pure pivoting (v = 0)."""
    kind = draw(st.integers(0, 7))
    sp, th = draw(speeds), draw(angles)
    v = np.array([sp * math.cos(th), sp * math.sin(th)]) if kind != 1 else np.zeros(2)
    w = 0.0 if kind == 2 else draw(signs) * draw(speeds)
    eps = draw(_log_uniform(-10.0, 10.0))
    N = draw(_log_uniform(-10.0, 10.0))
    f = draw(st.one_of(_log_uniform(-4.0, 1.0), st.just(0.0)))
    return v, w, eps, N, f


NORMAL = 2.2250738585072014e-308


def _same_to_scaling(got, ref, lam, c=1.0):
    """got == lam·ref exactly where both are normal floats (a power-of-two scaling is exact);
    a subnormal component (a slip nearly along an axis) is rounded on the subnormal grid: there
    |got − lam·ref| ≤ (1 + lam)(1 + c)·2^−1074, c the factor that multiplied a rounded subnormal."""
    got, ref = np.asarray(got), np.asarray(ref)
    normal = (np.abs(got) >= NORMAL) & (np.abs(ref) >= NORMAL)
    ok = np.where(normal, got == lam * ref, np.abs(got - lam * ref) <= (1 + lam) * (1 + c) * TINY)
    return bool(np.all(ok))


@FAST
@given(contacts(), pow2)
def test_force_and_moment_invariant_under_scaling_of_v_and_omega(c, lam):
    """(v, ω) → (λv, λω) leaves k = |v|/(ε|ω|), hence force and moment, unchanged (λ = 2^j: exact)."""
    v, w, eps, N, f = c
    F1, M1 = cn.contact_friction(v, w, eps, N, f)
    F2, M2 = cn.contact_friction(lam * v, lam * w, eps, N, f)
    assume(np.all((v == 0) | (np.abs(lam * v) >= NORMAL)) and (w == 0 or abs(lam * w) >= NORMAL))
    assert _same_to_scaling(F2, F1, 1.0, N * f) and M1 == M2


@FAST
@given(contacts(), pow2)
def test_moment_proportional_to_eps_at_fixed_k(c, lam):
    """(ε, ω) → (λε, ω/λ) keeps k; the moment −N f ε M(k) sign ω scales by λ, the force not at all."""
    v, w, eps, N, f = c
    F1, M1 = cn.contact_friction(v, w, eps, N, f)
    F2, M2 = cn.contact_friction(v, w / lam, lam * eps, N, f)
    assert np.array_equal(F1, F2)
    assert _same_to_scaling(M2, M1, lam)


@FAST
@given(contacts(), pow2, pow2)
def test_force_and_moment_proportional_to_N_f(c, a, b):
    v, w, eps, N, f = c
    F1, M1 = cn.contact_friction(v, w, eps, N, f)
    F2, M2 = cn.contact_friction(v, w, eps, a * N, b * f)
    assert _same_to_scaling(F2, F1, a * b, N * f) and _same_to_scaling(M2, M1, a * b)


@FAST
@given(contacts())
def test_force_and_moment_are_the_law_at_k(c):
    """force = −N f F(k) v/|v|, moment = −N f ε M(k) sign ω with k = |v|/(ε|ω|), to a few roundings."""
    v, w, eps, N, f = c
    Fv, Mo = cn.contact_friction(v, w, eps, N, f)
    speed = math.hypot(*v)
    k = math.inf if w == 0 else speed / (eps * abs(w))
    F, M = (float(x) for x in cn.friction(k))
    with mp.workdps(30):
        # with the float F(k), M(k): the rest is a hypot, a division and three products
        want_F = [-mp.mpf(N) * f * F * vi / mp.hypot(*v) if speed else mp.mpf(0) for vi in v]
        want_M = -mp.mpf(N) * f * eps * M * (0 if w == 0 else math.copysign(1, w))
        for got, want in list(zip(Fv, want_F)) + [(Mo, want_M)]:
            assert abs(mp.mpf(float(got)) - want) <= 8 * 2.0**-53 * abs(want) or abs(want) < 1e-290
    # opposite to the slip
    assert Fv @ v <= 0


@FAST
@given(st.lists(contacts(), min_size=1, max_size=12))
def test_batch_is_the_scalar_results_stacked(cs):
    v = np.array([c[0] for c in cs])
    w, eps, N, f = (np.array([c[i] for c in cs]) for i in range(1, 5))
    Fb, Mb = cn.contact_friction(v, w, eps, N, f)
    assert Fb.shape == (len(cs), 2) and Mb.shape == (len(cs),)
    for i, c in enumerate(cs):
        Fs, Ms = cn.contact_friction(*c)
        assert np.array_equal(Fb[i], Fs) and Mb[i] == Ms


# ------------------------------------------------------------------ the rolling sphere --------

def _energy(mo, R):
    """Kinetic energy for m = 1: ½(ẋ² + ẏ²) + ½ (2/5) R² |ω|²."""
    trans = 0.5 * (mo.xdot**2 + mo.ydot**2)
    rot = 0.2 * R**2 * (mo.omega_x**2 + mo.omega_y**2 + mo.omega_z**2)
    return trans + rot


@st.composite
def states(draw):
    """(μ, state0, R): any direction of slip, either sense of spin, rolling or not."""
    mu, u0, v0 = draw(sphere_points())
    assume(u0 < 1e150 and v0 < 1e150)
    R = draw(_log_uniform(-2.0, 2.0))
    th = draw(angles)
    vx, vy = v0 * math.cos(th), v0 * math.sin(th)
    roll = draw(st.floats(-3.0, 3.0)) * max(v0, u0, 1e-300)     # K: the rolling part of the motion
    wy = draw(st.floats(-1.0, 1.0)) * roll / R
    wx = draw(st.floats(-1.0, 1.0)) * roll / R
    xd, yd = vx + R * wy, vy - R * wx
    wz = draw(signs) * u0 / R
    x0, y0 = draw(st.floats(-10.0, 10.0)), draw(st.floats(-10.0, 10.0))
    return mu, np.array([wx, wy, wz, xd, yd, x0, y0]), R


@SLOW
@given(states(), st.sampled_from(LAWS))
def test_motion_keeps_the_first_integrals_and_energy_does_not_increase(s, law):
    mu, st0, R = s
    eps = np.finfo(float).eps
    wx, wy, wz, xd, yd = st0[:5]
    Kx, Ky = 2 * R * wy + 5 * xd, 2 * R * wx - 5 * yd
    u0, v0 = R * abs(wz), float(np.hypot(xd - R * wy, yd + R * wx))
    tstar = float(cn.stop_time(mu, u0, v0, law=law))
    tau = np.concatenate([[0.0], np.linspace(0, 1.2, 13)[1:] * tstar, [1.5 * tstar, 2 * tstar]])
    mo = cn.motion(mu, st0, tau, R=R, law=law)
    # K_x = 2Rω_y + 5ẋ and K_y = 2Rω_x − 5ẏ: constant, to the rounding of terms of size ≤ 5(|K| + v0)
    size = 5 * (abs(Kx) + abs(Ky) + v0)
    assert np.all(np.abs(2 * R * mo.omega_y + 5 * mo.xdot - Kx) <= 8 * eps * size)
    assert np.all(np.abs(2 * R * mo.omega_x - 5 * mo.ydot - Ky) <= 8 * eps * size)
    E = _energy(mo, R)
    # E = (K_x² + K_y²)/70 + v²/7 + u²/5 exactly, so it only falls (u, v fall); each velocity is
    # within ~3ε of |K| + v0, so E within ~8ε (K_x² + K_y² + v0² + u0²) of its value
    tol = 8 * eps * (Kx * Kx + Ky * Ky + v0 * v0 + u0 * u0)
    assert np.all(np.diff(E) <= tol), (np.diff(E), tol, tau)
    assert abs(E[0] - ((Kx * Kx + Ky * Ky) / 70 + v0 * v0 / 7 + u0 * u0 / 5)) <= tol
    # after τ* the sphere rolls: energy and velocities constant
    after = tau > 1.01 * tstar
    assert np.all(E[after] == E[after][0]) and np.all(mo.xdot[after] == mo.xdot[after][0])


@SLOW
@given(sphere_points(axes=False), st.floats(0.0, 1.0), st.sampled_from(LAWS))
def test_stop_time_is_additive_along_the_orbit(p, frac, law):
    """τ*(u0, v0) = τ + τ*(u(τ), v(τ)), relative 1e-12, wherever the time left is not tiny."""
    mu, u0, v0 = p
    T = float(cn.stop_time(mu, u0, v0, law=law))
    tau = frac * T
    assume(T - tau > 1e-6 * T)
    u, v = cn.trajectory(mu, u0, v0, tau, law=law)
    rest = float(cn.stop_time(mu, u, v, law=law))
    assert abs(tau + rest - T) <= 1e-12 * T, (mu, u0, v0, tau, u, v, rest, T)


@SLOW
@given(sphere_points(), st.floats(0.0, 1.3), st.integers(-40, 40), st.sampled_from(LAWS))
def test_power_of_two_scaling_is_exact(p, frac, j, law):
    """(u0, v0, τ) → λ(u0, v0, τ), λ = 2^j: τ*, u, v scale by λ and the slip distance by λ², exactly."""
    mu, u0, v0 = p
    lam = 2.0**j
    assume(max(u0, v0) * lam < 1e300 and min(x for x in (u0, v0, 1e300) if x > 0) * lam > 1e-280)
    T = float(cn.stop_time(mu, u0, v0, law=law))
    tau = frac * T
    assert cn.stop_time(mu, lam * u0, lam * v0, law=law) == lam * T
    u, v = cn.trajectory(mu, u0, v0, tau, law=law)
    us, vs = cn.trajectory(mu, lam * u0, lam * v0, lam * tau, law=law)
    assert us == lam * u and vs == lam * v
    assert cn.slip_distance(mu, lam * u0, lam * v0, lam * tau, law=law) == \
        lam * lam * cn.slip_distance(mu, u0, v0, tau, law=law)


@SLOW
@given(sphere_points(), st.floats(1.0, 4.0), st.sampled_from(LAWS), st.booleans())
def test_stop_time_is_monotone_in_u0_and_in_v0(p, factor, law, on_u):
    mu, u0, v0 = p
    if on_u:
        a, b = cn.stop_time(mu, u0, v0, law=law), cn.stop_time(mu, u0 * factor, v0, law=law)
    else:
        a, b = cn.stop_time(mu, u0, v0, law=law), cn.stop_time(mu, u0, v0 * factor, law=law)
    assert b >= a * (1 - 2 * TAU_REL[law]), (mu, u0, v0, factor, on_u, float((a - b) / a))


@SLOW
@given(sphere_points(), st.integers(1, 64), st.sampled_from(LAWS), st.booleans())
def test_stop_time_is_monotone_at_neighbouring_speeds(p, steps, law, on_u):
    mu, u0, v0 = p
    x = u0 if on_u else v0
    for _ in range(steps):
        x = math.nextafter(x, math.inf)
    a = cn.stop_time(mu, u0, v0, law=law)
    b = cn.stop_time(mu, x, v0, law=law) if on_u else cn.stop_time(mu, u0, x, law=law)
    assert b >= a * (1 - 2 * TAU_REL[law]), (mu, u0, v0, steps, on_u, float((a - b) / a))


@pytest.mark.parametrize("law", LAWS)
@pytest.mark.parametrize("u0, v0", [(1e300, 1e-30), (1e100, 1e-250), (1.0, TINY), (1e-30, 1e300)])
def test_a_speed_below_2_to_the_minus_1075_of_the_other_is_on_the_axis(law, u0, v0):
    """Found by the properties: the exact rescaling of numeric.sphere flushed the smaller speed to 0
    and then returned τ* = NaN (exact law) and u = v = S = 0 (both laws) at such points."""
    mu, tau = 0.05, 1.0
    T = cn.stop_time(mu, u0, v0, law=law)
    axis = 16 * u0 / (5 * mu) if u0 > v0 else 3 * math.pi * v0 / 7
    assert abs(T - axis) <= 4 * np.finfo(float).eps * axis
    u, v = cn.trajectory(mu, u0, v0, tau, law=law)
    if u0 > v0:
        assert abs(u - (u0 - 5 * mu / 16 * tau)) <= 4 * np.finfo(float).eps * u0
    else:
        assert abs(v - (v0 - 7 / (3 * math.pi) * tau)) <= 4 * np.finfo(float).eps * v0
        S = cn.slip_distance(mu, u0, v0, tau, law=law)
        assert abs(S - v0 * tau) <= 1e-15 * v0 * tau + 1


@pytest.mark.parametrize("mu", [1.0, 0.3, 0.023347911815071298])
@pytest.mark.parametrize("v0", [1e-10, 1e-100, 1e-300, 1e-315, 1e-320, 1e-323, TINY])
def test_exact_law_at_tiny_k0_is_the_pivot_axis(mu, v0):
    """Found by the properties: at k0 ≪ 1 the exact-law τ* multiplied e^(−α0 ln k0) (up to e^400) by
    k_L^α0 with k_L = k0 subnormal: τ*(0.3, 1, 1e-323) came out 1.6e-3 too large; the slip distance
    overflowed to NaN (μ = 1, v0 = 1e-300) or 0.  τ* = 16u0/(5μ) + 3πv0/7 + O(μu0k0²), and
    S = ∫ v dτ ≤ v0 τ*, from the Padé closed form (the same F'(0), M(0))."""
    T = cn.stop_time(mu, 1.0, v0)
    pivot = 16 / (5 * mu)
    assert abs(T - pivot) <= 1e-15 * pivot + 3 * math.pi * v0 / 7
    for tau in (0.5, 0.5 * pivot):
        S = cn.slip_distance(mu, 1.0, v0, tau)
        S_pade = cn.slip_distance(mu, 1.0, v0, tau, law="pade")
        assert math.isfinite(S) and 0 <= S <= v0 * tau
        if S_pade > 1e-290 and v0 <= 1e-100:   # the laws differ by O(k0) there
            assert abs(S - S_pade) <= 1e-12 * S_pade
