"""The generated code is not stale, and every rewrite equals the derived expression."""

from __future__ import annotations

import io

import pytest
import sympy as sp

from contensou_sym import codegen, verify, contact, stable_forms
from contensou_sym.generate import ladder_laws

NAMES = ("force", "moment", "moment_about_ic")


def test_generated_code_is_up_to_date():
    """Every committed generated file equals a fresh derivation.  A full ``contensou-sym verify``
    of this very source has made the same comparison when its records are cached under this
    source's hash (:func:`contensou_sym.verify.cached_records`); its verdict is used, else the
    comparison is made here."""
    cached = verify.cached_records()
    if cached is not None:
        found = [r for r in cached if r.subject == "generated numeric code is up to date"]
        assert len(found) == 1 and found[0].status == "confirmed", found
        return
    buf = io.StringIO()
    status = codegen.regenerate(check=True, stream=buf)
    assert status == 0, buf.getvalue()


def test_check_reports_a_stale_file(tmp_path, monkeypatch):
    target = tmp_path / "numeric" / "_generated.py"
    target.parent.mkdir()
    target.write_text("# edited by hand\n")
    monkeypatch.setattr(codegen, "PACKAGE_DIR", tmp_path)
    monkeypatch.setattr(codegen, "ARTIFACTS", (codegen.Artifact("numeric/_generated.py", "symbols", "__doc__"),))
    monkeypatch.setattr(codegen.Artifact, "text", lambda self: "# generated\n")
    buf = io.StringIO()
    assert codegen.regenerate(check=True, stream=buf) == 1
    assert "contensou-sym regenerate" in buf.getvalue() and "-# edited by hand" in buf.getvalue()


def test_every_generated_file_is_registered():
    package = codegen.PACKAGE_DIR
    found = {str(p.relative_to(package)) for pattern in ("*_generated.py", "*_data.py", "*_measured.py", "c/*.[ch]")
             for p in package.rglob(pattern)}
    assert found == {a.path for a in codegen.ARTIFACTS}
    for a in codegen.ARTIFACTS:  # each names a derivation module that has the builder
        assert callable(a._function(a.builder)) and (a.recertify is None or callable(a._function(a.recertify)))


def test_a_changed_digit_of_the_ladder_data_fails_its_check(monkeypatch):
    """The fitted ladder is checked by re-certifying the committed numbers: one digit changed in a
    free coefficient, or in a certified maximum, is reported (and so fails regenerate --check)."""
    from contensou_sym import rational
    from contensou_sym.generate import _ladder_data

    def bump(text: str, position: int) -> str:  # the digit at ``position`` from the end, changed
        i = len(text) - position
        return text[:i] + ("1" if text[i] != "1" else "2") + text[i + 1:]

    minimax = dict(_ladder_data.MINIMAX)
    conds, free, num, den = minimax["force:3"]
    minimax["force:3"] = (conds, (bump(free[0], 12),) + tuple(free[1:]), num, den)
    certified = dict(_ladder_data.CERTIFIED)
    val, kmax = certified["moment:pade:2"]
    certified["moment:pade:2"] = (bump(val, 3), kmax)
    monkeypatch.setattr(_ladder_data, "MINIMAX", minimax)
    monkeypatch.setattr(_ladder_data, "CERTIFIED", certified)
    problems = ladder_laws.ladder_data_problems()
    assert any("MINIMAX['force:3']" in p for p in problems), problems
    assert any("CERTIFIED['moment:pade:2']" in p for p in problems), problems
    assert len(problems) == 2, problems


@pytest.mark.parametrize("name", NAMES)
def test_inner_rewrite_equals_branch(name):
    assert sp.simplify(stable_forms.inner_form(name).expr() - contact.branches(name)[0]) == 0


@pytest.mark.parametrize("name", ["moment", "moment_about_ic"])
def test_compensated_inner_form(name):
    assert stable_forms.has_compensated_form(name) and stable_forms.compensated_rewrite_holds(name)


def test_compensated_form_check_can_fail(monkeypatch):
    """The force (c·k·E(v)) has no compensated form; a moment form with a wrong coefficient is
    refused (it is not the branch)."""
    assert not stable_forms.has_compensated_form("force")
    assert not stable_forms.compensated_rewrite_holds("force")
    good = stable_forms.inner_form("moment")
    bad = stable_forms.PolyForm(good.const, good.j, good.var, (3, 2, 4), good.cond)
    monkeypatch.setattr(stable_forms, "inner_form", lambda name: bad)
    assert not stable_forms.compensated_rewrite_holds("moment")


def test_pade_far_bound():
    from contensou_sym import pade

    L, C = stable_forms.pade_far_bound(pade.force_pade())
    assert L == 1 and sp.simplify(C - 8 / (3 * sp.pi)) == 0
