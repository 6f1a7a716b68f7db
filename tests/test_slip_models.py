"""slip_model(tol, mu_max): the cheapest slip-phase model, its bound kept on an independent sweep,
and Ψ(k0), the exact-law O(μu0) term it uses, against mpmath."""

import mpmath as mp
import numpy as np
import pytest

import contensou_sym.numeric as cn
from contensou_sym import asymptotics as A
from contensou_sym.numeric import asymptotics as NA
from contensou_sym.numeric import slip_models as sm


# ------------------------------------------------------------ Ψ(k0) in float64

@pytest.mark.parametrize("k0", ["0.01", "0.5", "1", "1.5", "30", "4000"])
def test_psi_against_mpmath_quadrature(k0):
    ref = A.psi(k0, "exact", dps=20)
    assert abs(NA.psi(float(k0)) - ref) <= 2e-15 * max(1, abs(ref))


def test_psi_ends():
    # Ψ ~ Ψ'(0) k0 = −(3π/7) k0 at 0; Ψ = −(16/35) ln k0 + B + o(1) at ∞ (B from psi_large_k0)
    assert abs(NA.psi(1e-9) / (-3 * np.pi / 7 * 1e-9) - 1) <= 1e-8
    A_, B = A.psi_large_k0("exact", dps=20)
    assert A_ == -mp.mpf(16) / 35 or float(A_) == -16 / 35
    rest = {k0: NA.psi(k0) - (float(A_) * np.log(k0) + float(B)) for k0 in (1e6, 1e8, 1e150)}
    assert abs(rest[1e150]) <= 1e-15 * abs(NA.psi(1e150))
    # the remainder is c/k0 + O(1/k0²) (Ψ' − A/k = O(1/k²)): k0 · rest is the same c at 1e6 and 1e8
    assert abs(1e6 * rest[1e6] / (1e8 * rest[1e8]) - 1) <= 1e-5
    # continuous at k0 = 1, where the closed form hands over to the Chebyshev series
    assert abs(NA.psi(1.0) - NA.psi(np.nextafter(1.0, 2))) <= 1e-15


def test_order_one_is_the_mu_to_zero_limit_of_the_exact_quadrature():
    # (τ* − τ*_0)/(μ u0) → Ψ(k0) as μ → 0 at fixed k0, with an O(μ²) remainder
    for k0 in (0.3, 3.0, 300.0):
        d = [abs((cn.stop_time(m, 1.0, k0 * m) - 16 / (5 * m) - 3 * np.pi * k0 * m / 7) / m - NA.psi(k0))
             for m in (1e-2, 1e-3)]
        assert d[1] <= d[0] / 30


# ------------------------------------------------------------ slip_model

def test_bound_holds_on_an_independent_sweep():
    rng = np.random.default_rng(2024)
    for mu_max in (1e-3, 0.05, 0.3, 1.0):
        n = 1500
        mu = mu_max * 10 ** rng.uniform(-3, 0, n)        # also below the swept μ = 1e-4
        u0 = 10 ** rng.uniform(-3, 3, n)
        v0 = u0 * 10 ** rng.uniform(-12, 14, n)
        exact = cn.stop_time(mu, u0, v0)
        for key, name, stop, _traj, _cost in sm.candidates():
            if key == "exact":
                continue
            j = int(np.searchsorted(sm.MU_GRID, mu_max * (1 - 1e-12)))
            bound = sm.bound(key, "stop_time", j)
            err = np.max(np.abs(np.asarray(stop(mu, u0, v0)) / exact - 1))
            assert err <= bound, (key, mu_max, err, bound)


def test_models_kept_below_their_tolerance_and_cheapest():
    rng = np.random.default_rng(7)
    for tol in (1e-1, 1e-3, 1e-6, 1e-9, 1e-12):
        m = cn.slip_model(tol, mu_max=0.05)
        assert m.max_error <= tol
        mu = 0.05 * 10 ** rng.uniform(-2, 0, 300)
        u0, v0 = 10 ** rng.uniform(-3, 3, 300), 10 ** rng.uniform(-3, 3, 300)
        err = np.max(np.abs(m.stop_time(mu, u0, v0) / cn.stop_time(mu, u0, v0) - 1))
        assert err <= m.max_error
        # nothing cheaper qualifies
        for key, _n, _s, _t, cost in sm.candidates():
            if cost < m.cost and key != "exact":
                j = int(np.searchsorted(sm.MU_GRID, 0.05 * (1 - 1e-12)))
                assert sm.bound(key, "stop_time", j) > tol


def test_at_least_three_methods_from_1e_1_to_1e_12():
    names = {cn.slip_model(10.0**-e, mu_max=0.05).key for e in range(1, 13)}
    assert len(names) >= 3, names
    assert cn.slip_model(1e-12, 0.05).key == "exact"
    assert cn.slip_model(1e-1, 0.05).key == "order0"


def test_costs_are_deterministic_operation_counts():
    costs = {key: cost for key, _n, _s, _t, cost in sm.candidates()}
    assert all(isinstance(c, int) and c > 0 for c in costs.values())
    assert costs["order0"] < costs["order1"] < costs["pade"] < costs["exact"]
    assert cn.slip_model(1e-3, 0.3).cost == cn.slip_model(1e-3, 0.3).cost


def test_trajectory_of_the_chosen_model():
    for tol in (1e-2, 1e-12):
        m = cn.slip_model(tol, mu_max=0.05)
        u, v = m.trajectory(0.05, 1.0, 1.0, 10.0)
        ue, ve = cn.trajectory(0.05, 1.0, 1.0, 10.0)
        assert abs(u - ue) <= 0.01 and abs(v - ve) <= 0.01


@pytest.mark.parametrize("tol, mu_max, name", [
    (1e-14, 0.1, "tol"), (float("nan"), 0.1, "tol"), ("1e-3", 0.1, "tol"), (1e-3, 0.0, "mu_max"),
    (1e-3, 1.5, "mu_max"), (1e-3, float("nan"), "mu_max"),
])
def test_bad_arguments(tol, mu_max, name):
    with pytest.raises(ValueError, match=name):
        cn.slip_model(tol, mu_max)


def test_mu_above_the_models_range_is_refused():
    m = cn.slip_model(1e-2, mu_max=0.05)
    with pytest.raises(ValueError, match="mu_max"):
        m.stop_time(0.1, 1.0, 1.0)


# ------------------------------------------------------------ the trajectory meets the tolerance too

def test_exact_trajectory_within_its_bound_against_the_reference():
    # max(|Δu|, |Δv|)/max(u0, v0) of the float64 exact-law trajectory against mpmath (20 digits)
    from contensou_sym import reference

    worst = 0.0
    for mu, u0, v0 in ((0.05, 1.0, 1.0), (1e-4, 1.0, 1e3), (1.0, 1.0, 1e-3), (0.3, 1.0, 30.0)):
        tstar = cn.stop_time(mu, u0, v0)
        for s in (1e-3, 0.03125, 0.3, 0.6, 0.97):
            u, v = cn.trajectory(mu, u0, v0, s * tstar)
            ru, rv = reference.trajectory(mu, u0, v0, float(s * tstar), law="exact", dps=20)
            worst = max(worst, float(max(abs(u - ru), abs(v - rv)) / max(u0, v0)))
    assert worst <= sm.EXACT_TRAJECTORY_BOUND


def _trajectory_error(model, mu, u0, v0, fractions):
    tau = cn.stop_time(mu, u0, v0) * fractions
    u, v = model.trajectory(mu, u0, v0, tau)
    ue, ve = cn.trajectory(mu, u0, v0, tau)
    return float(np.max(np.maximum(np.abs(u - ue), np.abs(v - ve))) / max(u0, v0))


@pytest.mark.parametrize("tol", [1e-2, 1e-5, 1e-8, 1e-12])
def test_trajectory_of_the_chosen_model_meets_its_bound_off_the_sweep(tol):
    rng = np.random.default_rng(int(-np.log10(tol)))
    m = cn.slip_model(tol, mu_max=0.05)
    assert m.trajectory_error <= max(tol, sm.EXACT_TRAJECTORY_BOUND)
    fractions = np.sort(rng.uniform(0, 1.2, 40))
    for _ in range(6):   # (μ, k0) off the sweep's grid; the small-μ models take scalars
        mu = 0.05 * 10 ** rng.uniform(-2, 0)
        u0 = 10 ** rng.uniform(-2, 2)
        v0 = mu * u0 * 10 ** rng.uniform(-5, 12)
        assert _trajectory_error(m, mu, u0, v0, fractions) <= m.trajectory_error, (tol, m.trajectory_key, mu, u0, v0)


def test_a_tight_tolerance_draws_the_trajectory_from_a_quadrature():
    m = cn.slip_model(1e-5, mu_max=0.05)
    assert m.key == "order1"                          # τ* to O(μ^4): within 1e-5 at μ ≤ 0.05 ...
    assert m.trajectory_key not in ("order0", "order1")   # ... but the order-0 composite is O(μ²) off
    assert m.trajectory_error <= 1e-5 < sm.bound("order1", "trajectory", 22)
    loose = cn.slip_model(0.2, mu_max=0.05)
    assert loose.trajectory_key == "order0"


# ------------------------------------------------------------ the measured bounds, as a property

def test_a_bound_below_the_error_or_too_loose_fails_the_property_check(monkeypatch):
    from contensou_sym import model_choice
    from contensou_sym.numeric import _slip_model_measured as data

    row = list(data.STOP_TIME["pade"])
    row[5] *= 0.5    # below the fresh sweep's error
    row[20] *= 3.0   # looser than 1.5 x (1.25 e + 1e-13)
    monkeypatch.setattr(data, "STOP_TIME", dict(data.STOP_TIME, pade=tuple(row)))
    problems = model_choice.data_problems()
    assert len(problems) == 2, problems
    assert "STOP_TIME['pade'][5]" in problems[0] and "STOP_TIME['pade'][20]" in problems[1]


def test_the_grid_is_decimal_powers_rounded_once():
    from fractions import Fraction

    from contensou_sym import model_choice

    assert sm.MU_GRID == model_choice.MU_GRID
    for j, mu in enumerate(model_choice.MU_GRID):
        with mp.workdps(60):
            exact = mp.power(10, mp.mpf(j - 32) / 8)
            # the nearest float: no other float is closer to the 60-digit value
            for other in (np.nextafter(mu, 0), np.nextafter(mu, 1)):
                assert abs(mp.mpf(mu) - exact) <= abs(mp.mpf(float(other)) - exact)
    assert model_choice.MU_GRID[-1] == 1.0 and Fraction(model_choice.MU_GRID[0]) == Fraction(1e-4)
