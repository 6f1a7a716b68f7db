"""The errata: what the paper prints, compared with what is derived."""

import sympy as sp
import pytest

from contensou_sym import paper
from contensou_sym.symbols import k


def _by_equation():
    return {e.equation: e for e in paper.errata()}


def test_every_record_has_a_known_status_and_a_note_when_not_confirmed():
    for e in paper.errata():
        assert e.status in paper.ERRATA_STATUSES
        if e.status != "confirmed":
            assert e.detail, e.equation


def test_confirmed_means_printed_minus_derived_simplifies_to_zero():
    for e in paper.errata():
        if e.status == "confirmed" and isinstance(e.printed, sp.Basic):
            diff = sp.simplify(sp.sympify(e.printed) - sp.sympify(e.derived))
            assert diff == 0 or (isinstance(diff, sp.MatrixBase) and diff.is_zero_matrix), e.equation


def test_corrected_means_printed_and_derived_differ():
    for e in paper.errata():
        if e.status == "corrected" and isinstance(e.printed, sp.Basic):
            assert sp.simplify(sp.sympify(e.printed) - sp.sympify(e.derived)) != 0, e.equation


def test_the_printed_force_integrands_lack_cos_theta():
    rec = _by_equation()
    for eq in ("(1.2) F integrand k > 1", "(1.2') F integrand k <= 1"):
        assert rec[eq].status == "corrected"
        ratio = sp.simplify(rec[eq].derived / rec[eq].printed)
        assert sp.simplify(ratio - sp.cos(sp.Symbol("theta", real=True))) == 0


def test_1_3_is_confirmed_on_both_branches_and_1_5_is_the_moment_about_the_centre():
    rec = _by_equation()
    for eq in ("(1.3) k <= 1", "(1.3) k > 1", "(1.5) k <= 1", "(1.5) k > 1"):
        assert rec[eq].status == "confirmed", eq
    assert "CENTRE" in rec["(1.5) k <= 1"].detail


def test_the_garbled_moment_integrals_are_reconstructed():
    rec = _by_equation()
    assert rec["M_h integrals k <= 1"].status == "reconstructed"
    assert rec["M_h integrals k > 1"].status == "reconstructed"


def test_compare_catches_a_wrong_formula():
    # a mutant of (1.3): coefficient 3/32 replaced by 3/31
    wrong = sp.Rational(3, 31) * sp.pi * k * (4 - k**2)
    from contensou_sym import contact

    e = paper.compare("mutant", wrong, contact.branches("force")[0], "differs")
    assert e.status == "corrected"
