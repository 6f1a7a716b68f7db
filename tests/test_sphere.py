"""Section 2: Newton–Euler → (2.1)–(2.6), first integrals, quadratures (symbolic, exact)."""

import sympy as sp

from contensou_sym import paper, sphere
from contensou_sym.calculus import is_zero
from contensou_sym.symbols import R, alpha, m, mu, omega_x, omega_y, omega_z, u, v, xdot, ydot


def test_inertia_of_homogeneous_ball():
    assert sp.simplify(sphere.inertia() - sp.Rational(2, 5) * m * R**2) == 0


def test_contact_velocity_is_2_1():
    cv = sphere.contact_velocity()
    assert cv.shape == (2, 1)
    assert sp.simplify(cv[0] - (xdot - R * omega_y)) == 0
    assert sp.simplify(cv[1] - (ydot + R * omega_x)) == 0


def test_friction_opposes_slip_and_spin():
    F = sphere.friction_force()
    # F is antiparallel to (cos α, sin α) with magnitude 3πNfv/(8ε|ω_z| + 3πv) > 0
    assert is_zero(F[0] * sp.sin(alpha) - F[1] * sp.cos(alpha))
    Mz = sphere.pivot_moment()
    assert Mz.subs(omega_z, 1).is_negative
    assert is_zero(Mz.subs(omega_z, -omega_z) + Mz)  # odd in ω_z


def test_reduced_system_matches_the_rates_stated_in_the_brief():
    rs = sphere.reduced_system()
    assert is_zero(rs[alpha])
    # the u and v equations, checked on u > 0 against the combination ratios of (2.6)
    up = sp.Symbol("u_", positive=True)
    du = rs[u].subs(u, up)
    dv = rs[v].subs(u, up)
    assert is_zero(du + 5 * mu**2 * up / (16 * mu * up + 15 * sp.pi * v))
    assert is_zero(dv + 7 * v / (8 * mu * up + 3 * sp.pi * v))
    # u enters through |u| only (besides the factor u of du/dτ): spin sign symmetry
    assert is_zero(rs[u].subs(u, -u) + rs[u])
    assert is_zero(rs[v].subs(u, -u) - rs[v])


def test_first_integrals_have_zero_derivative():
    for name, (_, d) in sphere.first_integrals().items():
        assert is_zero(d), name


def test_quadratures_reproduce_the_equations_of_motion():
    for name, res in sphere.quadrature_rates_check().items():
        assert res == 0, name


def test_section2_errata_records():
    recs = {e.equation: e for e in paper.section2_errata()}
    for eq in ("(2.1)", "(2.3)", "(2.4) M_x, M_y", "(2.4) M_z", "(2.5)", "tau", "(2.6)", "first integrals",
               "quadrature omega_y", "quadrature x", "quadrature y", "integral curves dv/du", "(2.7)", "(2.8)"):
        assert recs[eq].status == "confirmed", (eq, recs[eq])
    assert recs["(2.2)"].status == "corrected"
    assert recs["(2.7) particular solution"].status == "corrected"
    assert recs["(2.7) v ~ 1/beta"].status == "corrected"


def test_printed_2_6_would_be_caught_if_wrong():
    # a wrong factor in the printed v-equation must not compare as confirmed
    P = paper.printed_section2()["(2.6)"].copy()
    P[3] = P[3] * 2
    rs = sphere.reduced_system()
    e = paper.compare("(2.6) altered", P, sp.Matrix([rs[s] for s in sphere.STATE]), "differs")
    assert e.status == "corrected"
