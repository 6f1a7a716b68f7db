"""The generated code is not stale, and every rewrite equals the derived expression."""

from __future__ import annotations

import io
from fractions import Fraction

import pytest
import sympy as sp

from contensou_sym import codegen, contact
from contensou_sym.symbols import k

NAMES = ("force", "moment", "moment_about_ic")


def test_generated_code_is_up_to_date():
    buf = io.StringIO()
    status = codegen.regenerate(check=True, stream=buf)
    assert status == 0, buf.getvalue()


def test_check_reports_a_stale_file(tmp_path, monkeypatch):
    target = tmp_path / "numeric" / "_generated.py"
    target.parent.mkdir()
    target.write_text("# edited by hand\n")
    monkeypatch.setattr(codegen, "PACKAGE_DIR", tmp_path)
    monkeypatch.setattr(codegen, "TARGETS", {"numeric/_generated.py": lambda: "# generated\n"})
    buf = io.StringIO()
    assert codegen.regenerate(check=True, stream=buf) == 1
    assert "contensou-sym regenerate" in buf.getvalue() and "-# edited by hand" in buf.getvalue()


@pytest.mark.parametrize("name", NAMES)
def test_inner_rewrite_equals_branch(name):
    assert sp.simplify(codegen.inner_form(name).expr() - contact.branches(name)[0]) == 0


@pytest.mark.parametrize("name", NAMES)
def test_near_rewrite_equals_branch(name):
    nf = codegen.near_form(name)
    th = sp.asin(1 / k)
    rebuilt = nf.A.expr() * th + nf.B.expr() * sp.sqrt(k**2 - 1)
    assert sp.simplify(rebuilt - contact.branches(name)[1]) == 0
    # no cancellation on (1, k_c]: A and B keep one sign there
    for kk in (sp.Rational(101, 100), (1 + nf.k_c) / 2, nf.k_c - sp.Rational(1, 1000)):
        assert nf.A.expr().subs(k, kk) >= 0 and nf.B.expr().subs(k, kk) >= 0


@pytest.mark.parametrize("name", NAMES)
def test_compensated_inner_form(name):
    assert codegen.compensated_rewrite_holds(name)


def test_pade_far_bound():
    from contensou_sym import pade

    L, C = codegen.pade_far_bound(pade.force_pade())
    assert L == 1 and sp.simplify(C - 8 / (3 * sp.pi)) == 0


def test_theta_star_rewrite():
    assert codegen.theta_star_rewrite_holds()


def test_thresholds_are_the_sign_changes():
    assert codegen.near_form("force").k_c == 2
    assert codegen.near_form("moment").k_c == sp.sqrt(2)
    kc = codegen.near_form("moment_about_ic").k_c
    assert sp.simplify(kc**2 - (4 + 2 * sp.sqrt(6))) == 0


@pytest.mark.parametrize("name", NAMES)
def test_series_coefficients_are_exact(name):
    """The truncated series equals the series of the closed form coefficient by coefficient,
    also beyond the coefficients used to derive the general term."""
    assert codegen.series_rewrite_holds(name, N=16)


@pytest.mark.parametrize("name", NAMES)
def test_tail_bound_holds(name):
    """The bound |c_N| z^N/(1−z) dominates the actual tail (summed far enough to tell)."""
    ser = codegen.large_k_series(name)
    for k_lo, N in codegen.series_segments(name):
        z = codegen._zmax(k_lo)
        tail = sum(abs(Fraction(str(ser.coeff(i)))) * z**i for i in range(N, N + 200))
        assert tail <= codegen.tail_bound(name, N, z)
        assert codegen.tail_bound(name, N, z) < Fraction(1, 2**55)


@pytest.mark.parametrize("name", NAMES)
def test_economized_series_within_its_bound(name):
    """On each series piece the economized polynomial differs from the Taylor polynomial it
    came from by no more than the stated bound (exact rational arithmetic on a grid)."""
    ser = codegen.large_k_series(name)
    segs = codegen.series_segments(name)
    for i, (k_lo, _) in enumerate(segs):
        k_hi = segs[i + 1][0] if i + 1 < len(segs) else sp.oo
        coeffs, err, NT = codegen.economized(name, k_lo, k_hi)
        c = [Fraction(str(ser.coeff(j))) for j in range(NT)]
        zb = codegen._zmax(k_lo)
        za = Fraction(0) if k_hi == sp.oo else 1 / Fraction(str(sp.Rational(sp.ceiling(sp.N(k_hi**2, 40) * 10**30), 10**30)))
        for m in range(41):
            zz = za + (zb - za) * Fraction(m, 40)
            taylor = sum(c[j] * zz**j for j in range(NT))
            econ = c[0] * (1 + zz * sum(a * zz**j for j, a in enumerate(coeffs)))
            assert abs(taylor - econ) <= err
        assert err < Fraction(1, 2**56)
