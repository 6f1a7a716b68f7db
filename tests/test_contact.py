"""Section 1: the inner integrals Q_n and the closed forms F(k), M(k), M_h(k), derived from the model."""

import mpmath as mp
import pytest
import sympy as sp

from contensou_sym import contact, paper
from contensou_sym.calculus import DerivationError, antiderivative, is_zero
from contensou_sym.symbols import N, k, q, theta


def _quad_Q(n, th, kk):
    """Q_n by tanh-sinh quadrature of its definition (1.2), at 40 digits."""
    with mp.workdps(40):
        th, kk = mp.mpf(th), mp.mpf(kk)
        a = mp.sqrt(1 - kk**2 * mp.sin(th) ** 2)
        lo, hi = kk * mp.cos(th) - a, kk * mp.cos(th) + a
        val = mp.quad(lambda x: mp.sqrt(max(-x**2 + 2 * x * kk * mp.cos(th) + 1 - kk**2, 0)) * x**n, [lo, hi])
        return val


@pytest.mark.parametrize("n", [0, 1, 2, 3])
@pytest.mark.parametrize("th,kk", [(0.3, 0.5), (1.2, 0.9), (0.05, 3.0), (2.5, 0.2), (0.0, 1.0), (0.4, 2.0)])
def test_Q_closed_form_matches_quadrature_of_its_definition(n, th, kk):
    closed = sp.lambdify((theta, k), contact.Q(n), "mpmath")
    with mp.workdps(40):
        ref = _quad_Q(n, th, kk)
        got = closed(mp.mpf(th), mp.mpf(kk))
        assert abs(got - ref) <= mp.mpf(10) ** -30 * max(1, abs(ref))


def test_Q0_is_the_area_of_a_half_disk_of_radius_a():
    # ∫ sqrt(a² − t²) dt over [−a, a] = π a²/2
    assert is_zero(contact.Q(0) - sp.pi / 2 * (1 - k**2 * sp.sin(theta) ** 2))


def test_radicand_is_one_minus_rho_squared():
    # ρ² = q² + k² − 2qk cos θ (law of cosines in units of ε)
    assert is_zero(contact.radicand() - (1 - (q**2 + k**2 - 2 * q * k * sp.cos(theta))))


def test_chord_ends_are_the_roots_of_the_radicand():
    for end in contact.chord_ends():
        assert is_zero(contact.radicand().subs(q, end))


def test_hertz_pressure_carries_the_load():
    assert is_zero(contact.normal_load() - N)


@pytest.mark.parametrize("name,printed", [("force", paper.printed_force), ("moment", paper.printed_moment)])
def test_closed_forms_equal_the_printed_1_3_and_1_5(name, printed):
    for derived, typed in zip(contact.branches(name), printed()):
        assert sp.simplify(derived - typed) == 0


def test_moment_about_ic_exceeds_moment_about_centre_by_k_F():
    for mh, m, f_ in zip(contact.branches("moment_about_ic"), contact.branches("moment"), contact.branches("force")):
        assert sp.simplify(mh - m - k * f_) == 0


def test_pure_pivoting_moment_is_3pi_over_16():
    # classical result for a Hertz contact spinning in place: M = (3π/16) N f ε
    inner = contact.branches("moment")[0]
    assert inner.subs(k, 0) == 3 * sp.pi / 16
    assert contact.branches("moment_about_ic")[0].subs(k, 0) == 3 * sp.pi / 16
    assert contact.branches("force")[0].subs(k, 0) == 0


def test_pure_sliding_limits():
    F_out, M_out = contact.branches("force")[1], contact.branches("moment")[1]
    assert sp.limit(F_out, k, sp.oo) == 1
    assert sp.limit(M_out, k, sp.oo) == 0


def test_transverse_force_vanishes_on_both_branches():
    assert contact.transverse_force() == 0


def test_force_density_is_nonnegative_where_the_ray_meets_the_disk():
    dens = sp.lambdify((theta, k), contact.force_density(), "math")
    for kk in (0.2, 0.9, 1.5, 4.0):
        for j in range(50):
            th = j / 50 * (3.14159 if kk <= 1 else float(sp.asin(1 / sp.Float(kk))))
            assert dens(th, kk) >= -1e-15


def test_Q_rejects_bad_order():
    with pytest.raises(ValueError, match="n must be"):
        contact.Q(-1)
    with pytest.raises(ValueError, match="n must be"):
        contact.Q(1.5)


def test_antiderivative_refuses_what_sympy_cannot_integrate():
    x = sp.Symbol("x")
    with pytest.raises(DerivationError):
        antiderivative(sp.exp(sp.exp(sp.exp(x))) * sp.sin(sp.log(x)), x)


def test_quantity_rejects_unknown_names():
    with pytest.raises(ValueError, match="quantity must be one of"):
        contact.quantity("torque")
