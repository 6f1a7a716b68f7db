"""The similarity reduction: exact orbits, closed-form slip time, rays of (2.7), end of slip."""

import mpmath as mp
import pytest
import sympy as sp

from contensou_sym import reference, similarity
from contensou_sym.calculus import is_zero
from contensou_sym.symbols import beta, mu, q_0, q_ratio as q, u_0, up, v, v_0


def test_group_symmetry():
    assert similarity.scaling_residuals() == (0, 0)


def test_canonical_equation_is_separable_and_exact():
    ce = similarity.canonical_equation()
    assert not ce.has(up) and not ce.has(v)
    c = similarity.orbit_constants()
    assert is_zero(c["a"] - 8 * mu * (14 - 5 * mu**2))
    assert is_zero(c["b"] - 15 * sp.pi * (7 - mu**2))
    assert is_zero(c["n_q"] - 14 / (14 - 5 * mu**2))
    assert is_zero(c["n_b"] + 21 * mu**2 / ((7 - mu**2) * (14 - 5 * mu**2)))
    assert is_zero(c["e"] - mu**2 / (7 - mu**2))
    assert is_zero(ce - 7 * (16 * mu + 15 * sp.pi * q) / (q * (c["a"] + c["b"] * q)))


def test_orbit_solves_the_integral_curve_equation():
    u_q, v_q = similarity.orbit()
    du, dv = similarity.planar_rates()
    # along the orbit, (dv/dq)/(du/dq) = (dv/dτ)/(du/dτ) at (u(q), v(q))
    lhs = sp.diff(v_q, q) / sp.diff(u_q, q)
    rhs = (dv / du).subs({v: q * up}).subs(up, u_q)
    assert sp.simplify(sp.powsimp(sp.cancel(sp.powsimp(lhs - rhs, force=True)), force=True)) == 0
    assert is_zero(v_q.subs(q, q_0) - v_0)


def test_stop_time_closed_form_satisfies_the_slip_time_equation():
    r1, r2 = similarity.stop_time_rate_residual()
    assert r1 == 0 and r2 == 0
    assert similarity.hypergeometric_identity_residual() == 0


def test_stop_time_parts_are_exact():
    c = similarity.stop_time_parts()
    assert is_zero(c["T0"] - 16 / (5 * mu))
    assert is_zero(c["T1"] - 3 * sp.pi / 7)
    assert is_zero(c["K"] + 24 / (5 * mu))


@pytest.mark.parametrize("mu_, u0_, v0_", [(0.05, 1.0, 1.0), (0.7, 0.3, 2.5)])
def test_closed_form_against_first_principles_reference(mu_, u0_, v0_):
    expr = similarity.stop_time()
    f = sp.lambdify((mu, u_0, v_0), expr, "mpmath")
    with mp.workdps(30):
        closed = f(mp.mpf(mu_), mp.mpf(u0_), mp.mpf(v0_))
        ref = reference.stop_time(mu_, u0_, v0_, law="pade", dps=30)
        assert abs(closed - ref) <= mp.mpf(10) ** -26 * ref


def test_rays_of_2_7():
    rays = set(similarity.ray_solutions())
    expected = {(0, 1 / (105 * sp.pi)), (1 / (40 * mu**3), 0),
                ((7 - mu**2) / (168 * mu**3), (5 * mu**2 - 14) / (315 * sp.pi * mu**2))}
    assert len(rays) == 3
    for A, B in expected:
        assert any(is_zero(A - a) and is_zero(B - b) for a, b in rays)
    # the interior ray has B < 0 exactly for μ² < 14/5
    interior = [r for r in rays if r[0] != 0 and r[1] != 0][0]
    assert sp.solve(sp.Eq(interior[1], 0), mu) == [sp.sqrt(sp.Rational(14, 5))]


def test_end_of_slip_exponents():
    es = similarity.end_of_slip()
    assert is_zero(es["v_beta_exponent"] - 14 / (5 * mu**2))
    assert is_zero(es["v_tau_exponent"] - 14 / (5 * mu**2))
    assert is_zero(es["u_tau_slope"] - 5 * mu / 16)
    assert is_zero(es["u_beta"] - 1 / (40 * mu**3 * beta))


def test_axis_limits():
    al = similarity.axis_limits()
    assert is_zero(al["pure_slip"] - 3 * sp.pi * v_0 / 7)
    assert is_zero(al["pure_pivot"] - 16 * u_0 / (5 * mu))
    assert is_zero(al["T(0)"] - 16 / (5 * mu))
    assert is_zero(al["slope_inf"] - 3 * sp.pi / 7)
    assert al["u_rate_on_slip_axis"] == 0
    assert is_zero(al["slope_at_v0=0"] - 15 * sp.pi / 14)
    assert is_zero(al["slope_at_u0=0"] - 8 / mu)


def test_general_law_reduces_to_pade():
    from contensou_sym import pade
    from contensou_sym.symbols import k

    du, dv = similarity.general_rates()
    sub = {sp.Function("Fhat")(v / (mu * up)): pade.force_pade().subs(k, v / (mu * up)),
           sp.Function("Mhat")(v / (mu * up)): pade.moment_pade().subs(k, v / (mu * up))}
    pu, pv = similarity.planar_rates()
    assert is_zero(du.subs(sub) - pu) and is_zero(dv.subs(sub) - pv)


def test_law_quadrature_reproduces_closed_form_for_pade():
    # the quadrature route of the exact-law computation, run on the Padé law, against the ₂F₁ closed form
    from contensou_sym.numeric import sphere as ns

    got = similarity.law_stop_time(0.2, 1.0, 0.1, "pade", dps=15)
    assert abs(got - ns.stop_time(0.2, 1.0, 0.1, law="pade")) <= 1e-13 * got
